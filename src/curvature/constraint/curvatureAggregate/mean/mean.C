/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "mean.H"
#include "addToRunTimeSelectionTable.H"
#include "pNormAggregate.H"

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


void Foam::curvatureAggregates::mean::localMaxima
(
    const samples& faces,
    const samples& points,
    DynamicList<scalar>& maxima
) const
{
    maxima.append(largest(over(faces, points)));
}


void Foam::curvatureAggregates::mean::localSums
(
    const samples& faces,
    const samples& points,
    const scalarUList& maxima,
    DynamicList<scalar>& sums
) const
{
    // The area, and sum S (kappa/M)^p: scaled by the largest value, the
    // same number without overflow
    const samples& s = over(faces, points);
    const scalar largestValue = maxima[0];
    scalar sum = 0;
    if (largestValue > 0)
    {
        forAll(s.values, i)
        {
            if (s.included[i])
            {
                sum +=
                    s.areas[i]
                   *curvatureKernels::ratioPower
                    (
                        mag(s.values[i])/largestValue, p_
                    );
            }
        }
    }
    sums.append(includedArea(s));
    sums.append(sum);
}


Foam::scalar Foam::curvatureAggregates::mean::value
(
    const scalarUList& maxima,
    const scalarUList& sums
) const
{
    const scalar area = sums[0];
    if (!(area > 0) || !(maxima[0] > 0))
    {
        return 0;
    }
    return maxima[0]*::pow(sums[1]/area, 1/p_);
}


void Foam::curvatureAggregates::mean::gradient
(
    const samples& faces,
    const samples& points,
    const scalarUList&,
    const scalarUList& sums,
    const scalar value,
    const pointSynchroniser&,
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
    using curvatureKernels::ratioPower;
    const scalar area = sums[0];
    forAll(s.values, i)
    {
        if (s.included[i])
        {
            const scalar ratio = mag(s.values[i])/value;
            dCdValues[i] =
                sign(s.values[i])*s.areas[i]/area*ratioPower(ratio, p_ - 1);
            dCdAreas[i] = value/(p_*area)*(ratioPower(ratio, p_) - 1);
        }
    }
}

// ************************************************************************* //
