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
    The cotangent Laplace-Beltrami operator of the position, integrated over
    each node's finite volume (thesis section 2.4.2), and the mean curvature
    it gives.

    Each triangle adds to its vertex i the flux of eq. 2.35,
        1/2 (cot(k) (r_j - r_i) + cot(j) (r_k - r_i)),
    so that a node sums eq. 2.36 over its triangles, which is eq. 2.37 over
    its edges.  Then (eq. 2.38)
        H = (lap(r) . n_M)/(2 A_M),
    n_M the unit node normal.  With n_M out of the fluid this is H > 0 where
    the wall is convex seen from the fluid.

SourceFiles
    laplaceBeltrami.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureKernels_laplaceBeltrami_H
#define curvatureKernels_laplaceBeltrami_H

#include "surfaceTopology.H"
#include "triangleGeometry.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureKernels
{

//- Eqs. 2.35-2.37: add every valid triangle's flux to its points'
//  Laplacian (zeroed first); points and the result over the topology's
//  extended points (surfaceTopology::extendPoints, restrictSums)
void accumulateLaplacian
(
    const surfaceTopology& topology,
    const pointField& points,
    const triangleGeometry& geometry,
    vectorField& laplacian
);

//- Eq. 2.38 at one point: the unit normal and A_M > 0 given
inline scalar meanCurvature
(
    const vector& laplacian,
    const vector& unitNormal,
    const scalar area
)
{
    return (laplacian & unitNormal)/(2*area);
}

} // End namespace curvatureKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
