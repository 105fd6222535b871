/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "areaScheme.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::areaScheme> Foam::areaScheme::New
(
    const word& schemeName,
    const dictionary& dict
)
{
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(schemeName);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "area scheme",
            schemeName,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return cstrIter()(dict.subOrEmptyDict(schemeName + "Coeffs"));
}


Foam::wordList Foam::areaScheme::names()
{
    return dictionaryConstructorTablePtr_->sortedToc();
}

// ************************************************************************* //
