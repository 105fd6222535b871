/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "principalCurvatures.H"
#include "curvatureFlags.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::curvatureKernels::principalCurvatures(nodalCurvature& fields)
{
    forAll(fields.H, pointi)
    {
        if (!sectionPrincipals(fields.flags[pointi]))
        {
            const scalar H = fields.H[pointi];
            const scalar discriminant = sqr(H) - fields.K[pointi];

            const scalar excess = -discriminant*fields.area[pointi];
            if
            (
                excess
              > umbilicTolerance*sqr(H)*fields.area[pointi]
              + umbilicAngleRoundOff
            )
            {
                fields.flags[pointi] |= curvatureFlags::umbilicClamped;
            }
            const scalar root =
                rootIsNoise(discriminant, fields.area[pointi])
              ? 0
              : ::sqrt(max(discriminant, scalar(0)));

            // Eq. 5.5
            fields.k1[pointi] = H + root;
            fields.k2[pointi] = H - root;
        }

        // Eq. 5.7
        fields.totalCurvature[pointi] =
            sqr(fields.k1[pointi]) + sqr(fields.k2[pointi]);
    }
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
