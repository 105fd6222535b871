/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "voronoi.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace areaSchemes
{
    defineTypeNameAndDebug(voronoi, 0);
    addToRunTimeSelectionTable(areaScheme, voronoi, dictionary);
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::areaSchemes::voronoi::voronoi(const dictionary& coeffs)
:
    areaSchemeOf<voronoi>(coeffs)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
Foam::triple<Type> Foam::areaSchemes::voronoi::sharesOf
(
    const triangleShapeOf<Type>& shape
) const
{
    return voronoiShares(shape);
}


Foam::vertexShares Foam::areaSchemes::voronoi::sharesAdjoint
(
    const triangleShape& shape,
    const vertexShares& dCdShares,
    triangleShapeAdjoint& dCdShape
) const
{
    return voronoiSharesAdjoint(shape, dCdShares, dCdShape);
}

// ************************************************************************* //
