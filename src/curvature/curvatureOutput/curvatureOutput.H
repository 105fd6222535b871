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
    Foam::curvatureOutput

Description
    Files of a curvature evaluation, shared by the utilities and the
    function object:
    - csv: one row per point, in point order, header
      x,y,z,H,K,k1,k2,totalCurvature
    - VTK (.vtp): the surface with point fields (H, K, k1, k2,
      totalCurvature, area, flags) and face fields (the same quantities
      interpolated, normalisedTotalCurvature, included), for ParaView
    - the summary table printed by the utilities

SourceFiles
    curvatureOutput.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureOutput_H
#define curvatureOutput_H

#include "curvatureConstraint.H"
#include "surfaceTopology.H"
#include "pointField.H"
#include "fileName.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureOutput
{

//- Write the nodal curvature as csv
void writeCsv
(
    const fileName& file,
    const pointField& points,
    const curvatureFields& fields
);

//- Write the surface with point and face fields as VTK polydata (serial)
void writeVtk
(
    const fileName& file,
    const pointField& points,
    const faceList& faces,
    const curvatureConstraint& constraint
);

//- Print the counts, min/max/mean of each quantity, the constraint value
//  and the flag counts
void printSummary
(
    Ostream& os,
    const surfaceTopology& topology,
    const curvatureConstraint& constraint
);

} // End namespace curvatureOutput
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
