/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "GAC.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace areaSchemes
{
    defineTypeNameAndDebug(GAC, 0);
    addToRunTimeSelectionTable(areaScheme, GAC, dictionary);
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::areaSchemes::GAC::GAC(const dictionary& coeffs)
:
    areaSchemeOf<GAC>(coeffs)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
Foam::triple<Type> Foam::areaSchemes::GAC::geometryAdaptiveShares
(
    const triangleShapeOf<Type>& shape
)
{
    // The thesis's naming: C the largest angle, a, b, c opposite A, B, C
    const label C = shape.largestAngle();
    const label A = (C + 1) % 3;
    const label B = (C + 2) % 3;

    const Type& a2 = shape.sqrEdge[A];
    const Type& b2 = shape.sqrEdge[B];
    const Type& c2 = shape.sqrEdge[C];

    // cos^2(C - pi/2) of eqs. 2.62-2.64 is sin^2 C = (2 A/(a b))^2, the
    // triangle's area over its sides at C: rational in the squared edges
    // and the area (no cosine of the angle, and cheap to differentiate)
    const Type cos2 = 4*sqr(shape.area)/(a2*b2);

    // Eq. 2.62
    const Type pA = a2/(c2 - b2*cos2) + (a2 + c2 - b2)/(64*a2*cos2);
    // Eq. 2.63
    const Type pB = b2/(c2 - a2*cos2) + (b2 + c2 - a2)/(64*b2*cos2);
    // Eq. 2.64
    const Type pC = c2/((a2 + b2)*cos2) - (a2 + b2 - c2)/(64*c2*cos2);

    // Eq. 2.51
    triple<Type> share;
    share[A] = 0.25*pA;
    share[B] = 0.25*pB;
    share[C] = 0.5*pC;
    return share;
}


template<class Type>
Foam::triple<Type> Foam::areaSchemes::GAC::sharesOf
(
    const triangleShapeOf<Type>& shape
) const
{
    return
        isObtuse(shape)
      ? geometryAdaptiveShares(shape)
      : voronoiShares(shape);
}


Foam::vertexShares Foam::areaSchemes::GAC::geometryAdaptiveSharesAdjoint
(
    const triangleShape& shape,
    const vertexShares& dCdShares,
    triangleShapeAdjoint& dCdShape
)
{
    // geometryAdaptiveShares reversed, in its naming: x = a^2, y = b^2,
    // z = c^2, s = cos^2(C - pi/2) = 4 A^2/(x y), and
    //     pA = x/u + (x + z - y)/(64 x s),   u = z - y s
    //     pB = y/v + (y + z - x)/(64 y s),   v = z - x s
    //     pC = z/(m s) - (m - z)/(64 z s),   m = x + y
    const label C = shape.largestAngle();
    const label A = (C + 1) % 3;
    const label B = (C + 2) % 3;

    const scalar x = shape.sqrEdge[A];
    const scalar y = shape.sqrEdge[B];
    const scalar z = shape.sqrEdge[C];
    const scalar m = x + y;

    // Eight divisions, not two dozen (this was 7 % of a gradient)
    const scalar invX = 1/x;
    const scalar invY = 1/y;
    const scalar invZ = 1/z;
    const scalar invM = 1/m;
    const scalar invArea = 1/shape.area;
    const scalar s = 4*sqr(shape.area)*invX*invY;
    const scalar invS = 1/s;
    const scalar u = z - y*s;
    const scalar v = z - x*s;
    const scalar invU = 1/u;
    const scalar invV = 1/v;

    // Eq. 2.51: the shares are pA/4, pB/4, pC/2
    const scalar gpA = 0.25*dCdShares[A];
    const scalar gpB = 0.25*dCdShares[B];
    const scalar gpC = 0.5*dCdShares[C];

    const scalar fA = invX*invS/64;
    const scalar fB = invY*invS/64;
    const scalar fC = invZ*invS/64;
    const scalar qA = (x + z - y)*fA;
    const scalar qB = (y + z - x)*fB;
    const scalar qC = (m - z)*fC;
    const scalar rC = z*invM*invS;
    const scalar xOverU2 = x*sqr(invU);
    const scalar yOverV2 = y*sqr(invV);

    // Eq. 2.62
    scalar gx = gpA*(invU + fA - qA*invX);
    scalar gy = gpA*(s*xOverU2 - fA);
    scalar gz = gpA*(fA - xOverU2);
    scalar gs = gpA*(y*xOverU2 - qA*invS);

    // Eq. 2.63
    gx += gpB*(s*yOverV2 - fB);
    gy += gpB*(invV + fB - qB*invY);
    gz += gpB*(fB - yOverV2);
    gs += gpB*(x*yOverV2 - qB*invS);

    // Eq. 2.64
    gx -= gpC*(rC*invM + fC);
    gy -= gpC*(rC*invM + fC);
    gz += gpC*(invM*invS + fC + qC*invZ);
    gs += gpC*(qC - rC)*invS;

    // s = 4 A^2/(x y)
    dCdShape.sqrEdge[A] += gx - gs*s*invX;
    dCdShape.sqrEdge[B] += gy - gs*s*invY;
    dCdShape.sqrEdge[C] += gz;
    dCdShape.area += 2*gs*s*invArea;

    vertexShares share;
    share[A] = 0.25*(x*invU + qA);
    share[B] = 0.25*(y*invV + qB);
    share[C] = 0.5*(rC - qC);
    return share;
}


Foam::vertexShares Foam::areaSchemes::GAC::sharesAdjoint
(
    const triangleShape& shape,
    const vertexShares& dCdShares,
    triangleShapeAdjoint& dCdShape
) const
{
    return
        isObtuse(shape)
      ? geometryAdaptiveSharesAdjoint(shape, dCdShares, dCdShape)
      : voronoiSharesAdjoint(shape, dCdShares, dCdShape);
}


// SGAC blends these parts too
template Foam::vertexShares
Foam::areaSchemes::GAC::geometryAdaptiveShares(const triangleShape&);
template Foam::dualVertexShares
Foam::areaSchemes::GAC::geometryAdaptiveShares(const dualTriangleShape&);
template Foam::shapeDualShares
Foam::areaSchemes::GAC::geometryAdaptiveShares(const shapeDualTriangle&);

// ************************************************************************* //
