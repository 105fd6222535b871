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
    Curvature of a wall that is a section curve swept along a direction the
    mesh does not resolve: a 2D planar case (the wall between two empty
    patches, an extruded curve) or an axisymmetric case (the wall between
    two wedge patches, a surface of revolution).

    Section curvature, the 1D analogue of eqs. 2.35-2.38 (the discrete
    Laplace-Beltrami of the position along the curve): at point i with
    section edges (i, j),
        kappa_i = sum_j (x_j - x_i)/|x_j - x_i|,
        L_i     = sum_j |x_j - x_i|/2,
        k       = (kappa_i . n_i)/L_i,
    n_i the unit normal out of the fluid, so that k > 0 where the wall is
    convex seen from the fluid (the sign of H).  Through three points of a
    circle of radius R it is exact, 1/R, whatever their spacing, when n_i
    is the circle's normal.

    Section tangent: with the edges oriented along the curve (a -> b),
        t_i = sum over the edges at i of (x_b - x_a)/|x_b - x_a|^2,
    which is (d_1/|d_1|^2 + d_2/|d_2|^2) for the edges d_1 into and d_2 out
    of i: the tangent of the circle through the three points, exactly.  The
    node normal of the faces (an area-weighted mean) tilts where the faces
    differ in size, the more so near a wedge's axis, where the revolution
    curvature divides its radial part by the distance to the axis; its
    part normal to t_i is the circle's normal.

    Revolution curvature (the parallels of a surface of revolution about an
    axis): at distance r from the axis, e_r the unit vector from the axis
    to the point,
        k = -(n . e_r)/r,
    the normal curvature of the parallel circle, whose curvature vector is
    -e_r/r (Meusnier).

    The sums are of per-edge terms, smooth functions of the positions away
    from zero-length edges and the axis, so their reverse pass is a sum of
    per-edge vector-Jacobian products.

SourceFiles
    sectionCurvature.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureKernels_sectionCurvature_H
#define curvatureKernels_sectionCurvature_H

#include "edgeList.H"
#include "pointField.H"
#include "scalarField.H"
#include "sectionPlanes.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureKernels
{

//- The sums kappa_i, L_i and t_i above over the oriented section edges
//  (zeroed first); a zero-length edge adds nothing
void accumulateSection
(
    const edgeList& sectionEdges,
    const pointField& points,
    vectorField& laplacian,
    scalarField& length,
    vectorField& tangent
);

//- The adjoint of accumulateSection: dC/dx of the edges' points added to
//  dCdx from dC/d(the three sums)
void accumulateSectionAdjoint
(
    const edgeList& sectionEdges,
    const pointField& points,
    const vectorField& dCdLaplacian,
    const scalarField& dCdLength,
    const vectorField& dCdTangent,
    vectorField& dCdx
);

//- The section curvature of one point, L_i > 0 given
inline scalar sectionCurvature
(
    const vector& laplacian,
    const vector& unitNormal,
    const scalar length
)
{
    return (laplacian & unitNormal)/length;
}

//- H, K, k1 >= k2 and the unit normal of a point of a 2D or axisymmetric
//  section from its completed sums (the node normal sum N_M, the section
//  sums kappa, L, t) and the orientation (+-1).  The two principal
//  curvatures are the section curve's k_s and, across it, 0 (2D) or the
//  revolution's k_r (axisymmetric; k_s on the axis); H = (k_s + k_r)/2,
//  K = k_s k_r, and k1 = max(k_s, k_r), k2 = min(k_s, k_r) as everywhere:
//  a concave 2D section (k_s < 0, pitzDaily's step corner) has k1 = 0 and
//  k2 = k_s.  The normal is the section's (sectionPlanes::sectionNormal
//  of N_M).  False where the section or the normal vanishes.
bool sectionPointCurvature
(
    const sectionPlanes& sections,
    const label pointi,
    const point& p,
    const vector& normalSum,
    const vector& laplacian,
    const scalar length,
    const vector& tangent,
    const scalar orientation,
    vector& unitNormal,
    scalar& H,
    scalar& K,
    scalar& k1,
    scalar& k2
);

//- Its adjoint: dC/dN_M, dC/d(the section sums) and dC/dp of the point's
//  own position (the distance to a wedge's axis), from dC/dH and dC/dK
void sectionPointCurvatureAdjoint
(
    const sectionPlanes& sections,
    const label pointi,
    const point& p,
    const vector& normalSum,
    const vector& laplacian,
    const scalar length,
    const vector& tangent,
    const scalar orientation,
    const scalar dCdH,
    const scalar dCdK,
    vector& dCdNormalSum,
    vector& dCdLaplacian,
    scalar& dCdLength,
    vector& dCdTangent,
    vector& dCdPoint
);

//- The curvature of the parallel at distance r > 0 from the axis
inline scalar revolutionCurvature
(
    const vector& unitNormal,
    const vector& unitRadial,
    const scalar r
)
{
    return -(unitNormal & unitRadial)/r;
}

} // End namespace curvatureKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
