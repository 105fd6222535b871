/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "barycentric.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace areaSchemes
{
    defineTypeNameAndDebug(barycentric, 0);
    addToRunTimeSelectionTable(areaScheme, barycentric, dictionary);
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::areaSchemes::barycentric::barycentric(const dictionary& coeffs)
:
    areaSchemeOf<barycentric>(coeffs)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
Foam::triple<Type> Foam::areaSchemes::barycentric::sharesOf
(
    const triangleShapeOf<Type>&
) const
{
    // Eq. 2.10
    return triple<Type>(Type(1.0/3.0));
}

// ************************************************************************* //
