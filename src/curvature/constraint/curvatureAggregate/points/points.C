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


void Foam::curvatureAggregates::points::localMaxima
(
    const samples&,
    const samples& points,
    DynamicList<scalar>& maxima
) const
{
    maxima.append(curvatureKernels::pNormLargest(points.values, points.included));
}


void Foam::curvatureAggregates::points::localSums
(
    const samples&,
    const samples& points,
    const scalarUList& maxima,
    DynamicList<scalar>& sums
) const
{
    sums.append
    (
        curvatureKernels::pNormSum
        (
            points.values, points.included, p_, maxima[0]
        )
    );
}


Foam::scalar Foam::curvatureAggregates::points::value
(
    const scalarUList& maxima,
    const scalarUList& sums
) const
{
    return curvatureKernels::pNormValue(maxima[0], sums[0], p_);
}


void Foam::curvatureAggregates::points::gradient
(
    const samples& faces,
    const samples& points,
    const scalarUList&,
    const scalarUList&,
    const scalar value,
    const pointSynchroniser&,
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
