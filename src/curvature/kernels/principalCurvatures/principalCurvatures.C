/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "principalCurvatures.H"
#include "curvatureFlags.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

bool Foam::curvatureKernels::principalCurvatures
(
    const scalar H,
    const scalar K,
    const scalar area,
    scalar& k1,
    scalar& k2
)
{
    const scalar discriminant = sqr(H) - K;
    const scalar root =
        rootIsNoise(discriminant, area)
      ? 0
      : ::sqrt(max(discriminant, scalar(0)));

    // Eq. 5.5
    k1 = H + root;
    k2 = H - root;

    const scalar excess = -discriminant*area;
    return excess > umbilicTolerance*sqr(H)*area + umbilicAngleRoundOff;
}


void Foam::curvatureKernels::totalCurvatureAdjoint
(
    const scalar H,
    const scalar K,
    const scalar dCdTotal,
    scalar& dCdH,
    scalar& dCdK,
    const scalar area,
    const bool clampable
)
{
    // (H + r)^2 + (H - r)^2 = 2 H^2 + 2 r^2, r^2 = max(H^2 - K, 0)
    const scalar discriminant = sqr(H) - K;
    const bool clamped =
        clampable && (discriminant < 0 || rootIsNoise(discriminant, area));
    dCdH = dCdTotal*(clamped ? 4 : 8)*H;
    dCdK = clamped ? 0 : -2*dCdTotal;
}

// ************************************************************************* //
