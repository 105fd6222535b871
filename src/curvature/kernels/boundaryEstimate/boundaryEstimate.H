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
    A one-sided estimate at the points on the edge of the surface (a wall
    meeting an inlet, the rim of an open surface file), where the ring is
    incomplete: eq. 2.38 there measures the boundary's own bending, not the
    surface's, and the angle defect against pi assumes a geodesic boundary,
    so neither converges.  Instead a boundary point b takes the mean H and
    K of the interior points of its faces,
        H_b = sum_{f at b} sum_{i in f interior} H_i / n_b,
    and its principal and total curvature from those (eqs. 5.5, 5.7): an
    extrapolation of first order in the edge length, which converges
    (tests/test_boundary.py measures it).  The sums run over this
    processor's faces and are completed over processors like the others;
    the estimate is linear in the interior values, so its adjoint hands
    dC/dH_b and dC/dK_b back to them with the same weights.

    A boundary point whose faces have no interior point (the corner of a
    quadrilateral grid, where the ring estimate's defect is the corner's
    turning angle) takes, in a second pass, the mean of the boundary points
    of its faces that have one; one with neither (a strip one face wide)
    keeps its ring estimate.

SourceFiles
    boundaryEstimate.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureKernels_boundaryEstimate_H
#define curvatureKernels_boundaryEstimate_H

#include "faceList.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureKernels
{

//- A point of the given pass whose values other points take: in the first
//  pass an interior point with curvature, in the second a boundary point
//  estimated in the first (from: its count of the first pass)
bool isSource(const label pass, const label flags, const scalar firstCount);

//- A point that takes its values in the given pass: a boundary point, in
//  the second pass one that the first gave nothing
bool isTarget(const label pass, const label flags, const scalar firstCount);

//- Over this processor's faces, for each target point of the pass: the
//  sums of H and K of the source points of its faces, and their number
//  (zeroed first)
void neighbourSums
(
    const label pass,
    const UList<face>& faces,
    const labelUList& flags,
    const scalarUList& firstCount,
    const scalarUList& H,
    const scalarUList& K,
    scalarField& sumH,
    scalarField& sumK,
    scalarField& count
);

//- The adjoint of a pass: dC/dH_b/n_b and dC/dK_b/n_b of each target b
//  added to the source points of its (this processor's) faces
void neighbourSumsAdjoint
(
    const label pass,
    const UList<face>& faces,
    const labelUList& flags,
    const scalarUList& firstCount,
    const scalarUList& count,
    const scalarUList& dCdHTarget,
    const scalarUList& dCdKTarget,
    scalarField& dCdH,
    scalarField& dCdK
);

} // End namespace curvatureKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
