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
    Principal and total curvature from H and K (thesis section 5.2):
        k1 = H + sqrt(H^2 - K),  k2 = H - sqrt(H^2 - K)      (eq. 5.5)
        kappa = k1^2 + k2^2                                  (eq. 5.7)
    Where H^2 < K (discrete estimates near umbilics) the root is taken as
    zero: k1 = k2 = H and the total curvature is 2 H^2 instead of the
    4 H^2 - 2 K of the formula, a relative change of (K - H^2)/H^2.  On a
    sphere that is discretisation error, not round-off, at every point of
    an icosphere and the larger the coarser the mesh (doc/theory.md,
    umbilicClamped).  So the point is flagged curvatureFlags::
    umbilicClamped only where the clamp changes the total curvature by
    more than umbilicTolerance (10 %), or where K A_M exceeds H^2 A_M by more than
    round-off of the angle sum at a flat point (H = 0); a point so flagged
    has H and K that disagree beyond the estimate's accuracy.  Where
    |H^2 - K| A_M is itself round-off (a flat point) the root is taken as
    zero too (rootIsNoise): its root would turn 1e-14 into 1e-7, different
    in every decomposition.
    Points of 2D and axisymmetric sections (curvatureFlags::section) come
    with k1 and k2 already (only eq. 5.7).

SourceFiles
    principalCurvatures.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureKernels_principalCurvatures_H
#define curvatureKernels_principalCurvatures_H

#include "curvatureFlags.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureKernels
{

//- Largest relative change of the total curvature by the clamp that is
//  not flagged
constexpr scalar umbilicTolerance = 0.1;

//- Angle-sum round-off [rad] below which (K - H^2) A_M is not flagged
constexpr scalar umbilicAngleRoundOff = 1e-10;

//- True for the points whose k1 and k2 come from the section
//  (curvatureEstimator), not from H and K: section points, but for those
//  on the surface's edge, which take the one-sided estimate of H and K
//  (boundaryEstimate)
inline bool hasSectionPrincipals(const label flags)
{
    return
        (flags & curvatureFlags::section)
    && !(flags & curvatureFlags::boundary);
}

//- True where H^2 - K is round-off of the angle sum (|H^2 - K| A_M below
//  umbilicAngleRoundOff, as at a flat point): its root would be the root
//  of round-off (1e-7 from 1e-14), so k1 = k2 = H there
inline bool rootIsNoise(const scalar discriminant, const scalar area)
{
    return mag(discriminant)*area < umbilicAngleRoundOff;
}

//- The adjoint of eq. 5.7 through eq. 5.5: dC/dH and dC/dK from
//  dC/d(total curvature); total = 4 H^2 - 2 K, or 2 H^2 where clamped
//  (H^2 < K, or H^2 - K round-off: the derivative of that branch)
void totalCurvatureAdjoint
(
    const scalar H,
    const scalar K,
    const scalar dCdTotal,
    scalar& dCdH,
    scalar& dCdK,
    const scalar area,
    const bool clampable = true
);

//- Eq. 5.5 at one point: k1 >= k2 from H, K and A_M; true where the root
//  was clamped beyond the estimate's accuracy (umbilicClamped)
bool principalCurvatures
(
    const scalar H,
    const scalar K,
    const scalar area,
    scalar& k1,
    scalar& k2
);

//- Eq. 5.7
inline scalar totalCurvature(const scalar k1, const scalar k2)
{
    return sqr(k1) + sqr(k2);
}

//- Eq. 5.7 through eq. 5.5 from H and K, the root clamped where H^2 < K:
//  2 H^2 + 2 max(H^2 - K, 0), with its derivatives dT/dH and dT/dK (of
//  that branch).  Without the area's round-off test (rootIsNoise): for
//  comparing estimates, not for the point's output
inline scalar totalCurvature
(
    const scalar H,
    const scalar K,
    scalar& dTdH,
    scalar& dTdK
)
{
    const scalar discriminant = sqr(H) - K;
    const bool clamped = discriminant < 0;
    dTdH = (clamped ? 4 : 8)*H;
    dTdK = clamped ? 0 : -2;
    return 2*sqr(H) + (clamped ? 0 : 2*discriminant);
}

//- The measures by which two estimates of one point are compared (the
//  spread of adaptiveJetFit, the difference of blendedCurvature)
typedef FixedList<scalar, 2> comparedCurvatureList;

//- The compared measures of H and K: the clamped total curvature above
//  and H^2, with their derivatives by H and K.  The total curvature alone
//  misses an error of the principal curvature that is nil (a straight
//  line of the surface), which moves it only to second order: in the row
//  next to the rim of a snapped open cylinder the cotangent's H is off
//  where its total curvature is nearly exact, and the fit's H is closer
//  (doc/estimators.md).  H^2, not 4 H^2:
//  an error of H counts a quarter as much as in the total curvature, and
//  the coarsest quad torus keeps the cotangent where it is the better one
inline comparedCurvatureList comparedCurvatures
(
    const scalar H,
    const scalar K,
    comparedCurvatureList& dXdH,
    comparedCurvatureList& dXdK
)
{
    comparedCurvatureList X;
    X[0] = totalCurvature(H, K, dXdH[0], dXdK[0]);
    X[1] = sqr(H);
    dXdH[1] = 2*H;
    dXdK[1] = 0;
    return X;
}

} // End namespace curvatureKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
