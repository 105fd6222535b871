/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "barycentricArea.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace areaSchemes
{
    defineTypeNameAndDebug(barycentricArea, 0);
    addToRunTimeSelectionTable(areaScheme, barycentricArea, dictionary);
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::areaSchemes::barycentricArea::barycentricArea(const dictionary& coeffs)
:
    areaSchemeOf<barycentricArea>(coeffs)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
Foam::triple<Type> Foam::areaSchemes::barycentricArea::sharesOf
(
    const triangleShapeOf<Type>&
) const
{
    // Eq. 2.10
    return triple<Type>(Type(1.0/3.0));
}

Foam::vertexShares Foam::areaSchemes::barycentricArea::sharesAdjoint
(
    const triangleShape& shape,
    const vertexShares&,
    triangleShapeAdjoint&
) const
{
    // Constant shares: no adjoint
    return sharesOf(shape);
}


// ************************************************************************* //
