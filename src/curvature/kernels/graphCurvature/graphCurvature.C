/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "graphCurvature.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::curvatureKernels::graphCurvature
(
    const graphJet& j,
    scalar& H,
    scalar& K
)
{
    const scalar W2 = 1 + j.fu*j.fu + j.fv*j.fv;
    const scalar W = ::sqrt(W2);
    const scalar numerator =
        (1 + j.fu*j.fu)*j.fvv - 2*j.fu*j.fv*j.fuv + (1 + j.fv*j.fv)*j.fuu;
    H = numerator/(2*W2*W);
    K = (j.fuu*j.fvv - j.fuv*j.fuv)/(W2*W2);
}


Foam::curvatureKernels::graphJet Foam::curvatureKernels::graphCurvatureAdjoint
(
    const graphJet& j,
    const scalar dCdH,
    const scalar dCdK
)
{
    const scalar W2 = 1 + j.fu*j.fu + j.fv*j.fv;
    const scalar W = ::sqrt(W2);
    const scalar numerator =
        (1 + j.fu*j.fu)*j.fvv - 2*j.fu*j.fv*j.fuv + (1 + j.fv*j.fv)*j.fuu;
    const scalar determinant = j.fuu*j.fvv - j.fuv*j.fuv;

    // H = numerator W^-3/2, K = determinant W^-4; dW^-p/df_u = -p f_u W^-p-2
    const scalar hScale = dCdH/(2*W2*W);
    const scalar kScale = dCdK/(W2*W2);
    const scalar slopeTerm =
        -3*numerator*hScale/W2 - 4*determinant*kScale/W2;

    graphJet d;
    d.fu = hScale*(2*j.fu*j.fvv - 2*j.fv*j.fuv) + slopeTerm*j.fu;
    d.fv = hScale*(2*j.fv*j.fuu - 2*j.fu*j.fuv) + slopeTerm*j.fv;
    d.fuu = hScale*(1 + j.fv*j.fv) + kScale*j.fvv;
    d.fuv = -hScale*2*j.fu*j.fv - 2*kScale*j.fuv;
    d.fvv = hScale*(1 + j.fu*j.fu) + kScale*j.fuu;
    return d;
}


void Foam::curvatureKernels::graphPrincipalFrame
(
    const graphJet& j,
    const scalar H,
    const scalar K,
    scalar& k1,
    scalar& k2,
    vector& normal,
    vector& d1,
    vector& d2
)
{
    const scalar W = ::sqrt(1 + j.fu*j.fu + j.fv*j.fv);
    const scalar root = ::sqrt(max(H*H - K, scalar(0)));
    k1 = H + root;
    k2 = H - root;
    normal = vector(-j.fu, -j.fv, 1)/W;

    // (II - k1 I) x = 0 in the basis (r_u, r_v), r_u = (1, 0, f_u),
    // r_v = (0, 1, f_v); the row of larger norm gives x
    const scalar E = 1 + j.fu*j.fu;
    const scalar F = j.fu*j.fv;
    const scalar G = 1 + j.fv*j.fv;
    const scalar a = j.fuu/W - k1*E;
    const scalar b = j.fuv/W - k1*F;
    const scalar c = j.fvv/W - k1*G;

    scalar x1 = 0;
    scalar x2 = 0;
    if (a*a + b*b >= b*b + c*c)
    {
        x1 = -b;
        x2 = a;
    }
    else
    {
        x1 = c;
        x2 = -b;
    }

    const vector ru(1, 0, j.fu);
    const vector rv(0, 1, j.fv);
    d1 = x1*ru + x2*rv;
    const scalar d1Mag = mag(d1);
    const scalar scale = mag(k1) + mag(k2) + VSMALL;
    if (d1Mag <= 1e-10*scale)
    {
        // Umbilic: every tangent is principal
        d1 = ru;
    }
    d1 /= mag(d1);
    d2 = normal ^ d1;
}

// ************************************************************************* //
