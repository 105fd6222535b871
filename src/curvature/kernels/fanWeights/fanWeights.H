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
    The triangle weights of one evaluation: the topology's, except for the
    faces it weights by shape (polygons validFans, faces of 5 or more
    points).  There each fan triangulation T of the face gets
        omega_T = prod_t s(q_t/q0) (prod_t s((theta_lim - theta_t)/dtheta)
                  + epsilon)
    over its triangles t, with s(x) = 3x^2 - 2x^3 on [0, 1] (0 below, 1
    above: C1), q_t = 4 sqrt(3) (a_t . n_f)/(sum of squared edges) the
    signed shape quality of t against the face's unit normal n_f (1 for an
    equilateral triangle, 0 for a zero-area one, negative if folded),
    q0 = 0.2, theta_t the largest angle of t, theta_lim = 100 deg,
    dtheta = 10 deg, epsilon = 1e-3.  A triangle's weight is the sum of
    omega_T over the fans containing it over the sum of all omega_T.  So
    a fan with a folded or zero-area triangle (a collinear hanging node,
    a non-convex face) has no weight, fans without obtuse triangles are
    preferred (the mixed area schemes handle obtuse triangles worst), a
    well-shaped convex face is the plain fan average of the thesis's
    generalisation, and the weights are C1 in the points.  A face with no
    fan of positive weight (no point sees the whole face) keeps the fan
    average and its triangles are marked as without a valid fan, so its
    points are flagged degenerate.

    The per-triangle factors s(q_t/q0) and s((theta_lim - theta_t)/dtheta)
    are a template on the scalar type: with fanDual (the triangle's nine
    coordinates and the three of n_f seeded) they give their derivatives,
    and fanWeightsAdjoint takes the reverse sweep through the fans' products
    and the normalisation by hand.

SourceFiles
    fanWeights.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureKernels_fanWeights_H
#define curvatureKernels_fanWeights_H

#include "surfaceTopology.H"
#include "triangleGeometry.H"
#include "surfaceGeometry.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Derivatives with respect to a triangle's nine coordinates and the
//  three components of its face's unit normal
typedef dualNumber<12> fanDual;

namespace curvatureKernels
{

//- The C1 step 3x^2 - 2x^3 of x clamped to [0, 1]; 0 for NaN
template<class Type>
inline Type smoothStep(const Type& x)
{
    if (!(valueOf(x) > 0))
    {
        return Type(0);
    }
    if (valueOf(x) >= 1)
    {
        return Type(1);
    }
    return x*x*(3 - 2*x);
}

//- A triangle's two factors in the weights of the fans containing it:
//  s(q/q0) (zero for an invalid triangle) and s((theta_lim - theta)/dtheta)
template<class Type>
void fanFactors
(
    const triple<triple<Type>>& corners,
    const triple<Type>& unitFaceNormal,
    Type& validity,
    Type& acuteness
);

//- The weights of every triangle of the topology for these points (over
//  the extended points; the faces' unit normals from their geometry), and
//  true for the triangles of weighted faces without a valid fan
void fanWeights
(
    const surfaceTopology& topology,
    const surfaceGeometry& geometry,
    const pointField& points,
    scalarList& weights,
    boolList& withoutValidFan
);

//- Add (dw/dx)^T dC/dw of the weighted faces' triangle weights to dCdx
//  (over the extended points)
void fanWeightsAdjoint
(
    const surfaceTopology& topology,
    const surfaceGeometry& geometry,
    const pointField& points,
    const scalarUList& dCdWeights,
    vectorField& dCdx
);

} // End namespace curvatureKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
