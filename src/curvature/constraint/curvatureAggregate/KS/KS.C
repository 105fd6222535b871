/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "KS.H"
#include "PstreamReduceOps.H"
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
    if (!dict.readIfPresent("rho", rho_) || !(rho_ > 0) || !std::isfinite(rho_))
    {
        FatalIOErrorInFunction(dict)
            << "The KS aggregate needs rho, a finite number > 0 in units of"
            << " 1/kappa (for example 20/kappa_max); rho = " << rho_
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::curvatureAggregates::KS::keywords() const
{
    wordList names(curvatureAggregate::keywords());
    names.append("rho");
    return names;
}


Foam::string Foam::curvatureAggregates::KS::description() const
{
    return "area-weighted KS over faces, rho = " + Foam::name(rho_);
}


Foam::scalar Foam::curvatureAggregates::KS::value
(
    const samples& faces,
    const samples&
) const
{
    const scalar area = includedArea(faces);
    if (!(area > 0))
    {
        return 0;
    }
    const scalar shift = largest(faces);

    scalar sum = 0;
    forAll(faces.values, facei)
    {
        if (faces.included[facei])
        {
            sum += faces.areas[facei]*exp(rho_*(faces.values[facei] - shift));
        }
    }
    reduce(sum, sumOp<scalar>());

    return shift + log(sum/area)/rho_;
}


void Foam::curvatureAggregates::KS::gradient
(
    const samples& faces,
    const samples& points,
    const scalar,
    adjoints& result
) const
{
    zeroAdjoints(faces, points, result);

    const scalar area = includedArea(faces);
    if (!(area > 0))
    {
        return;
    }
    const scalar shift = largest(faces);
    scalarField weights(faces.values.size(), Zero);
    forAll(faces.values, facei)
    {
        if (faces.included[facei])
        {
            weights[facei] = exp(rho_*(faces.values[facei] - shift));
        }
    }
    const scalar sum = gSum(scalarField(faces.areas*weights));

    // dC/dkappa_f = S_f w_f/sum, dC/dS_f = (w_f/sum - 1/A)/rho
    forAll(faces.values, facei)
    {
        if (faces.included[facei])
        {
            result.faceValues[facei] = faces.areas[facei]*weights[facei]/sum;
            result.faceAreas[facei] = (weights[facei]/sum - 1/area)/rho_;
        }
    }
}

// ************************************************************************* //
