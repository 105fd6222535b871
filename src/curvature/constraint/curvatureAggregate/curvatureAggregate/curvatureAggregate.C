/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureAggregate.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(curvatureAggregate, 0);
    defineRunTimeSelectionTable(curvatureAggregate, dictionary);
}

const Foam::word Foam::curvatureAggregate::defaultType("mean");


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::scalar Foam::curvatureAggregate::readExponent(const dictionary& dict)
{
    const scalar p = dict.getOrDefault<scalar>("p", 3);
    if (!(p > 0) || !std::isfinite(p))
    {
        FatalIOErrorInFunction(dict)
            << "The exponent p = " << p << " must be a finite number > 0"
            << " (the thesis uses p = 3)" << exit(FatalIOError);
    }
    return p;
}


Foam::scalar Foam::curvatureAggregate::largest(const samples& s)
{
    scalar result = 0;
    forAll(s.values, i)
    {
        if (s.included[i])
        {
            result = max(result, mag(s.values[i]));
        }
    }
    return result;
}


Foam::scalar Foam::curvatureAggregate::includedArea(const samples& s)
{
    scalar sum = 0;
    forAll(s.areas, i)
    {
        if (s.included[i])
        {
            sum += s.areas[i];
        }
    }
    return sum;
}


void Foam::curvatureAggregate::zeroAdjoints
(
    const samples& faces,
    const samples& points,
    adjoints& result
)
{
    result.faceValues = scalarField(faces.values.size(), Zero);
    result.faceAreas = scalarField(faces.values.size(), Zero);
    result.pointValues = scalarField(points.values.size(), Zero);
    result.pointAreas = scalarField(points.values.size(), Zero);
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::curvatureAggregate> Foam::curvatureAggregate::New
(
    const dictionary& dict
)
{
    const word name(dict.getOrDefault<word>("aggregate", defaultType));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "aggregate",
            name,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    // The KS aggregate's sharpness; another aggregate would ignore it
    if (name != "KS" && dict.found("rho", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "rho is the sharpness of the aggregate KS, not of " << name
            << ": give aggregate KS, or no rho" << exit(FatalIOError);
    }

    return cstrIter()(dict);
}


Foam::wordList Foam::curvatureAggregate::names()
{
    return dictionaryConstructorTablePtr_->sortedToc();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::curvatureAggregate::evaluate
(
    const samples& faces,
    const samples& points,
    const pointSynchroniser& synchroniser,
    scalarList& maxima,
    scalarList& sums
) const
{
    DynamicList<scalar> localMaximaList;
    localMaxima(faces, points, localMaximaList);
    maxima.transfer(localMaximaList);
    synchroniser.maxReduce(maxima);

    DynamicList<scalar> localSumsList;
    localSums(faces, points, maxima, localSumsList);
    sums.transfer(localSumsList);
    synchroniser.sumReduce(sums);

    return value(maxima, sums);
}


Foam::scalar Foam::curvatureAggregate::localMaximum
(
    const samples& faces,
    const samples& points
) const
{
    return largest(overPoints() ? points : faces);
}


// ************************************************************************* //
