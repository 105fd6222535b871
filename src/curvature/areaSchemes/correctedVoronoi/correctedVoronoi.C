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
    areaScheme(coeffs)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vertexShares Foam::areaSchemes::correctedVoronoi::correctedShares
(
    const triangleShape& shape
)
{
    if (!isObtuse(shape))
    {
        return voronoiShares(shape);
    }

    // Eq. 2.17
    vertexShares share(0.25);
    share[shape.largestAngle()] = 0.5;
    return share;
}


Foam::vertexShares Foam::areaSchemes::correctedVoronoi::shares
(
    const triangleShape& shape
) const
{
    return correctedShares(shape);
}

// ************************************************************************* //
