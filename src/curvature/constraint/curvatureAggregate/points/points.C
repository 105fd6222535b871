/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "points.H"
#include "pNormAggregate.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureAggregates
{
    defineTypeNameAndDebug(points, 0);
    addToRunTimeSelectionTable(curvatureAggregate, points, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureAggregates::points::points(const dictionary& dict)
:
    curvatureAggregate(dict),
    p_(readExponent(dict))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::string Foam::curvatureAggregates::points::description() const
{
    return "p-norm, p = " + Foam::name(p_) + ", over points";
}


Foam::scalar Foam::curvatureAggregates::points::value
(
    const samples&,
    const samples& points
) const
{
    return curvatureKernels::pNorm(points.values, points.included, p_);
}


void Foam::curvatureAggregates::points::gradient
(
    const samples& faces,
    const samples& points,
    const scalar value,
    adjoints& result
) const
{
    zeroAdjoints(faces, points, result);
    result.pointValues =
        curvatureKernels::pNormGradient
        (
            points.values, points.included, p_, value
        );
}

// ************************************************************************* //
