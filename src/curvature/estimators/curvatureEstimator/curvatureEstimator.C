/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureEstimator.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(curvatureEstimator, 0);
    defineRunTimeSelectionTable(curvatureEstimator, dictionary);
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::curvatureEstimator> Foam::curvatureEstimator::New
(
    const dictionary& dict
)
{
    const word estimatorName
    (
        dict.getOrDefault<word>("estimator", "cotangent")
    );

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(estimatorName);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "curvature estimator",
            estimatorName,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return cstrIter()(dict);
}


Foam::wordList Foam::curvatureEstimator::names()
{
    return dictionaryConstructorTablePtr_->sortedToc();
}

// ************************************************************************* //
