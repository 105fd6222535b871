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
    Points on sharp edges inside a surface (a step, a trailing edge, the
    corner of pitzDaily's step): an edge of two faces whose unit normals
    differ by more than the feature angle (as snappyHexMesh's
    resolveFeatureAngle, default 30 degrees) is a feature edge, and its
    points are flagged.  The angle comes from the sum S of the two faces'
    unit normals, |S|^2 = 2 + 2 cos(angle), a sum over the edge's faces
    that is completed over processors like any other (so an edge on a
    processor boundary is judged as in serial).  There the discrete curvature is finite but grows
    without bound under refinement (a crease has infinite curvature), so
    section 6.2 of the thesis recommends keeping such points out of the
    constraint: the entry excludeFeatures does.

SourceFiles
    featureEdges.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureKernels_featureEdges_H
#define curvatureKernels_featureEdges_H

#include "surfaceTopology.H"
#include "surfaceGeometry.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureKernels
{

//- True for the edges of two faces whose unit normals differ by more than
//  featureAngle [rad], each edge judged on all its faces over processors.
//  An edge whose faces are all here (every edge but the exchangedEdges,
//  pointSynchroniser::exchangedEdges) is judged in the one pass over the
//  faces: edgeState (a work list the caller keeps) holds the first face
//  met on it, and the second decides.  Only the exchanged edges keep the
//  sum of their faces' unit normals and their number (this processor's
//  part), which the caller completes over the copies (one edge exchange)
//  before featureEdgesFinish judges them: 4 bytes an edge, where a sum and
//  a count on every edge were 32.  A face of zero or non-finite area is
//  on no edge.  No collective here.
void featureEdges
(
    const surfaceTopology& topology,
    const surfaceGeometry& geometry,
    const labelUList& exchangedEdges,
    const scalar featureAngle,
    labelList& edgeState,
    boolList& feature,
    vectorField& exchangedNormalSums,
    scalarField& exchangedFaceCounts
);

//- The exchanged edges judged from their completed sums
void featureEdgesFinish
(
    const labelUList& exchangedEdges,
    const scalar featureAngle,
    const vectorField& exchangedNormalSums,
    const scalarField& exchangedFaceCounts,
    boolList& feature
);

} // End namespace curvatureKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
