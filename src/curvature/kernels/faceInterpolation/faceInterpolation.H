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
    over its usable points (those that are not excluded: curvatureInclusion
    decides which); a face with no such point takes zero and is excluded.  The area-normalised
    face value is
        kappa_fn = kappa_f S_f/sum(S_f)                      (eq. 6.1)
    with the sum over all faces of the surface (all processors).

SourceFiles
    faceInterpolation.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureKernels_faceInterpolation_H
#define curvatureKernels_faceInterpolation_H

#include "faceList.H"
#include "FixedList.H"
#include "scalarField.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureKernels
{

//- True for the faces with at least one usable point, and each face's
//  flags (the union of its points'), in one pass over the faces
void includedFaces
(
    const UList<face>& faces,
    const boolUList& pointUsable,
    const labelUList& pointFlags,
    boolList& included,
    labelList& faceFlags
);

//- Mean over each face of the values of its usable points (zero on a
//  face with none)
tmp<scalarField> pointToFace
(
    const UList<face>& faces,
    const scalarUList& pointValues,
    const boolUList& pointUsable
);

//- The same of N nodal fields in one pass over the faces (each face's
//  points and their usability read once): faceValues[i] is resized to the
//  faces and set from pointValues[i].  Instantiated for N = 1 and 4.
template<int N>
void pointToFace
(
    const UList<face>& faces,
    const FixedList<const scalarUList*, N>& pointValues,
    const boolUList& pointUsable,
    const FixedList<scalarField*, N>& faceValues
);

//- Eq. 6.1, totalArea being sum(S_f) over the whole surface
tmp<scalarField> areaNormalise
(
    const scalarUList& faceValues,
    const scalarUList& faceAreas,
    const scalar totalArea
);

//- The same into normalised (resized to the faces; its storage is kept
//  where the size is: an evaluation's fields of 10^7 faces get no fresh
//  pages)
void areaNormalise
(
    const scalarUList& faceValues,
    const scalarUList& faceAreas,
    const scalar totalArea,
    scalarField& normalised
);


// Adjoints for the reverse sweep

//- The adjoint of pointToFace: each face's dC/d(face value) shared
//  equally among its included points, added to dCdPoint
void pointToFaceAdjoint
(
    const UList<face>& faces,
    const scalarUList& dCdFace,
    const boolUList& pointUsable,
    scalarField& dCdPoint
);

//- The adjoint of eq. 6.1: dC/d(face value) and dC/dS_f from dC/d(the
//  normalised values).  S_f enters directly and through the total over
//  all faces of all processors: the return value is this processor's
//  part of that second term, which the caller sums over processors and
//  adds to every dC/dS_f (a kernel does no collective)
scalar areaNormaliseAdjoint
(
    const scalarUList& dCdNormalised,
    const scalarUList& faceValues,
    const scalarUList& faceAreas,
    const scalar totalArea,
    scalarField& dCdFaceValues,
    scalarField& dCdFaceAreas
);

} // End namespace curvatureKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
