/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

Namespace
    Foam::curvatureKernels

Description
    Nodal values to faces, and the area normalisation of the thesis
    (section 6.2).  A face takes the arithmetic mean of its points' values
    over the points that are not excluded (curvatureFlags); a face with no
    such point takes zero and is reported as excluded.  The area-normalised
    face value is
        kappa_fn = kappa_f S_f/sum(S_f)                      (eq. 6.1)
    with the sum over all faces of the surface (all processors).

SourceFiles
    faceInterpolation.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureKernels_faceInterpolation_H
#define curvatureKernels_faceInterpolation_H

#include "faceList.H"
#include "scalarField.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureKernels
{

//- True for the faces with at least one point without excluded flags
boolList includedFaces
(
    const UList<face>& faces,
    const labelUList& pointFlags,
    const label excludedMask
);

//- Mean over each face of the values of its points without excluded
//  flags (zero on a face with none)
tmp<scalarField> pointToFace
(
    const UList<face>& faces,
    const scalarUList& pointValues,
    const labelUList& pointFlags,
    const label excludedMask
);

//- Eq. 6.1, totalArea being sum(S_f) over the whole surface
tmp<scalarField> areaNormalise
(
    const scalarUList& faceValues,
    const scalarUList& faceAreas,
    const scalar totalArea
);

} // End namespace curvatureKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
