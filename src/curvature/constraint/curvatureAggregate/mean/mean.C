/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "mean.H"
#include "PstreamReduceOps.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureAggregates
{
    defineTypeNameAndDebug(mean, 0);
    addToRunTimeSelectionTable(curvatureAggregate, mean, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureAggregates::mean::mean(const dictionary& dict)
:
    curvatureAggregate(dict),
    p_(readExponent(dict))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::string Foam::curvatureAggregates::mean::description() const
{
    return "area-weighted L^" + Foam::name(p_) + " mean over faces";
}


Foam::scalar Foam::curvatureAggregates::mean::value
(
    const samples& faces,
    const samples& points
) const
{
    const samples& s = over(faces, points);
    const scalar area = includedArea(s);
    const scalar largestValue = largest(s);
    if (!(area > 0) || !(largestValue > 0))
    {
        return 0;
    }

    // Scaled by the largest value: the same number without overflow
    scalar sum = 0;
    forAll(s.values, i)
    {
        if (s.included[i])
        {
            sum += s.areas[i]*::pow(mag(s.values[i])/largestValue, p_);
        }
    }
    reduce(sum, sumOp<scalar>());

    return largestValue*::pow(sum/area, 1/p_);
}


void Foam::curvatureAggregates::mean::gradient
(
    const samples& faces,
    const samples& points,
    const scalar value,
    adjoints& result
) const
{
    zeroAdjoints(faces, points, result);
    if (!(value > 0))
    {
        return;
    }

    const samples& s = over(faces, points);
    scalarField& dCdValues =
        overPoints() ? result.pointValues : result.faceValues;
    scalarField& dCdAreas =
        overPoints() ? result.pointAreas : result.faceAreas;

    // C^p = sum S kappa^p/A: dC = S/A (kappa/C)^(p-1) dkappa
    // + C/(p A) ((kappa/C)^p - 1) dS
    const scalar area = includedArea(s);
    forAll(s.values, i)
    {
        if (s.included[i])
        {
            const scalar ratio = mag(s.values[i])/value;
            dCdValues[i] =
                sign(s.values[i])*s.areas[i]/area*::pow(ratio, p_ - 1);
            dCdAreas[i] = value/(p_*area)*(::pow(ratio, p_) - 1);
        }
    }
}

// ************************************************************************* //
