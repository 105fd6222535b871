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
    Vertex-centred finite volumes from an area scheme's parts: the node
    area A_M = sum over its triangles of w A_i (eq. 2.11) and the
    area-partitioned node normal N_M = sum of w (A_i/A) N (eqs. 2.13, 2.16),
    w being the triangle's weight in its face's average (eq. 4.2 for
    quadrilaterals; triangleGeometry::weights).

SourceFiles
    vertexAreas.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureKernels_vertexAreas_H
#define curvatureKernels_vertexAreas_H

#include "surfaceTopology.H"
#include "triangleGeometry.H"
#include "areaScheme.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureKernels
{

//- Add every valid triangle's parts to its points' area and normal
//  (both zeroed first), over the topology's extended points
//  (surfaceTopology::restrictSums eliminates the virtual ones)
void accumulateVertexAreas
(
    const surfaceTopology& topology,
    const triangleGeometry& geometry,
    const UList<vertexShares>& triangleShares,
    scalarField& area,
    vectorField& normal
);

} // End namespace curvatureKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
