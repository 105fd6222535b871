/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "integral.H"
#include "PstreamReduceOps.H"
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


Foam::scalar Foam::curvatureAggregates::integral::value
(
    const samples& faces,
    const samples&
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
    return returnReduce(sum, sumOp<scalar>());
}


void Foam::curvatureAggregates::integral::gradient
(
    const samples& faces,
    const samples& points,
    const scalar,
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
