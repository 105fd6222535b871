/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "KS.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureAggregates
{
    defineTypeNameAndDebug(KS, 0);
    addToRunTimeSelectionTable(curvatureAggregate, KS, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureAggregates::KS::KS(const dictionary& dict)
:
    curvatureAggregate(dict),
    rho_(0)
{
    const bool given = dict.readIfPresent("rho", rho_);
    if (!given || !(rho_ > 0) || !std::isfinite(rho_))
    {
        FatalIOErrorInFunction(dict)
            << "The KS aggregate needs rho, a finite number > 0 in units of"
            << " 1/kappa (for example 20/kappa_max); ";
        if (given)
        {
            FatalIOError << "rho = " << rho_;
        }
        else
        {
            FatalIOError << "no rho given";
        }
        FatalIOError << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::string Foam::curvatureAggregates::KS::description() const
{
    return "area-weighted KS over faces, rho = " + Foam::name(rho_);
}


void Foam::curvatureAggregates::KS::localMaxima
(
    const samples& faces,
    const samples&,
    DynamicList<scalar>& maxima
) const
{
    maxima.append(largest(faces));
}


void Foam::curvatureAggregates::KS::localSums
(
    const samples& faces,
    const samples&,
    const scalarUList& maxima,
    DynamicList<scalar>& sums
) const
{
    // Shifted by the largest value, which cannot overflow
    scalar sum = 0;
    forAll(faces.values, facei)
    {
        if (faces.included[facei])
        {
            sum += faces.areas[facei]*exp(rho_*(faces.values[facei] - maxima[0]));
        }
    }
    sums.append(includedArea(faces));
    sums.append(sum);
}


Foam::scalar Foam::curvatureAggregates::KS::value
(
    const scalarUList& maxima,
    const scalarUList& sums
) const
{
    const scalar area = sums[0];
    if (!(area > 0) || !(sums[1] > 0))
    {
        return 0;
    }
    return maxima[0] + log(sums[1]/area)/rho_;
}


void Foam::curvatureAggregates::KS::gradient
(
    const samples& faces,
    const samples& points,
    const scalarUList& maxima,
    const scalarUList& sums,
    const scalar,
    const pointSynchroniser&,
    adjoints& result
) const
{
    zeroAdjoints(faces, points, result);
    const scalar area = sums[0];
    if (!(area > 0) || !(sums[1] > 0))
    {
        return;
    }

    // w_f = exp(rho (kappa_f - M)), E = sum S w: dC/dkappa_f = S_f w_f/E,
    // dC/dS_f = (w_f/E - 1/A)/rho
    forAll(faces.values, facei)
    {
        if (faces.included[facei])
        {
            const scalar w = exp(rho_*(faces.values[facei] - maxima[0]));
            result.faceValues[facei] = faces.areas[facei]*w/sums[1];
            result.faceAreas[facei] = (w/sums[1] - 1/area)/rho_;
        }
    }
}

// ************************************************************************* //
