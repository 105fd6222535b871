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


// SGAC blends these parts too
template Foam::vertexShares
Foam::areaSchemes::GAC::geometryAdaptiveShares(const triangleShape&);
template Foam::dualVertexShares
Foam::areaSchemes::GAC::geometryAdaptiveShares(const dualTriangleShape&);
template Foam::shapeDualShares
Foam::areaSchemes::GAC::geometryAdaptiveShares(const shapeDualTriangle&);

// ************************************************************************* //
