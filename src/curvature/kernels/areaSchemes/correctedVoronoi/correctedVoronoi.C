/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "correctedVoronoi.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace areaSchemes
{
    defineTypeNameAndDebug(correctedVoronoi, 0);
    addToRunTimeSelectionTable(areaScheme, correctedVoronoi, dictionary);
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::areaSchemes::correctedVoronoi::correctedVoronoi(const dictionary& coeffs)
:
    areaSchemeOf<correctedVoronoi>(coeffs)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
Foam::triple<Type> Foam::areaSchemes::correctedVoronoi::correctedShares
(
    const triangleShapeOf<Type>& shape
)
{
    if (!isObtuse(shape))
    {
        return voronoiShares(shape);
    }

    // Eq. 2.17
    triple<Type> share(Type(0.25));
    share[shape.largestAngle()] = 0.5;
    return share;
}


template<class Type>
Foam::triple<Type> Foam::areaSchemes::correctedVoronoi::sharesOf
(
    const triangleShapeOf<Type>& shape
) const
{
    return correctedShares(shape);
}


Foam::vertexShares Foam::areaSchemes::correctedVoronoi::correctedSharesAdjoint
(
    const triangleShape& shape,
    const vertexShares& dCdShares,
    triangleShapeAdjoint& dCdShape
)
{
    // Eq. 2.17's parts are constants
    if (!isObtuse(shape))
    {
        return voronoiSharesAdjoint(shape, dCdShares, dCdShape);
    }
    return correctedShares(shape);
}


Foam::vertexShares Foam::areaSchemes::correctedVoronoi::sharesAdjoint
(
    const triangleShape& shape,
    const vertexShares& dCdShares,
    triangleShapeAdjoint& dCdShape
) const
{
    return correctedSharesAdjoint(shape, dCdShares, dCdShape);
}


// SGAC blends these parts too
template Foam::vertexShares
Foam::areaSchemes::correctedVoronoi::correctedShares(const triangleShape&);
template Foam::dualVertexShares
Foam::areaSchemes::correctedVoronoi::correctedShares(const dualTriangleShape&);
template Foam::shapeDualShares
Foam::areaSchemes::correctedVoronoi::correctedShares(const shapeDualTriangle&);

// ************************************************************************* //
