/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "integral.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureAggregates
{
    defineTypeNameAndDebug(integral, 0);
    addToRunTimeSelectionTable(curvatureAggregate, integral, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureAggregates::integral::integral(const dictionary& dict)
:
    curvatureAggregate(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::string Foam::curvatureAggregates::integral::description() const
{
    return "surface integral over faces";
}


void Foam::curvatureAggregates::integral::localMaxima
(
    const samples&,
    const samples&,
    DynamicList<scalar>&
) const
{}


void Foam::curvatureAggregates::integral::localSums
(
    const samples& faces,
    const samples&,
    const scalarUList&,
    DynamicList<scalar>& sums
) const
{
    scalar sum = 0;
    forAll(faces.values, facei)
    {
        if (faces.included[facei])
        {
            sum += faces.areas[facei]*faces.values[facei];
        }
    }
    sums.append(sum);
}


Foam::scalar Foam::curvatureAggregates::integral::value
(
    const scalarUList&,
    const scalarUList& sums
) const
{
    return sums[0];
}


void Foam::curvatureAggregates::integral::gradient
(
    const samples& faces,
    const samples& points,
    const scalarUList&,
    const scalarUList&,
    const scalar,
    const pointSynchroniser&,
    adjoints& result
) const
{
    zeroAdjoints(faces, points, result);
    forAll(faces.values, facei)
    {
        if (faces.included[facei])
        {
            result.faceValues[facei] = faces.areas[facei];
            result.faceAreas[facei] = faces.values[facei];
        }
    }
}

// ************************************************************************* //
