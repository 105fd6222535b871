/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureEntries.H"
#include "Switch.H"
#include "ListOps.H"
#include <cctype>

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::label Foam::curvatureEntries::editDistance(const word& a, const word& b)
{
    // Optimal string alignment distance
    const label n = a.size();
    const label m = b.size();
    List<labelList> d(n + 1, labelList(m + 1, Zero));
    for (label i = 0; i <= n; ++i)
    {
        d[i][0] = i;
    }
    for (label j = 0; j <= m; ++j)
    {
        d[0][j] = j;
    }
    for (label i = 1; i <= n; ++i)
    {
        for (label j = 1; j <= m; ++j)
        {
            const label cost = (a[i - 1] == b[j - 1]) ? 0 : 1;
            d[i][j] = min
            (
                min(d[i - 1][j] + 1, d[i][j - 1] + 1),
                d[i - 1][j - 1] + cost
            );
            if
            (
                i > 1 && j > 1
             && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]
            )
            {
                d[i][j] = min(d[i][j], d[i - 2][j - 2] + 1);
            }
        }
    }
    return d[n][m];
}


Foam::word Foam::curvatureEntries::misspeltKeyword
(
    const word& w,
    const UList<word>& own
)
{
    std::string lower(w);
    for (char& c : lower)
    {
        c = std::tolower(c);
    }
    for (const word& keyword : own)
    {
        std::string ownLower(keyword);
        for (char& c : ownLower)
        {
            c = std::tolower(c);
        }
        const label allowed = keyword.size() > 4 ? 2 : 1;
        if (lower == ownLower || editDistance(w, keyword) <= allowed)
        {
            return keyword;
        }
    }
    return word::null;
}


void Foam::curvatureEntries::check
(
    const dictionary& dict,
    const UList<word>& own,
    const string& owner,
    const bool strict
)
{
    for (const entry& e : dict)
    {
        const word& keyword = e.keyword();
        if (own.found(keyword))
        {
            continue;
        }
        const word like(misspeltKeyword(keyword, own));
        if (strict || !like.empty())
        {
            FatalIOErrorInFunction(dict)
                << "Unknown entry " << keyword << " in " << owner.c_str();
            if (!like.empty())
            {
                FatalIOError << " (did you mean " << like << "?)";
            }
            FatalIOError
                << nl << "Valid entries of " << owner.c_str() << ": "
                << flatOutput(own) << nl << exit(FatalIOError);
        }
    }
}


const Foam::wordList& Foam::curvatureEntries::functionObjectKeywords()
{
    #if OPENFOAM == 1912
    // functionObject (type, libs and its old name, log), functionObjectList
    // (enabled), timeControl and timeControlFunctionObject (the controls,
    // their intervals and the old outputControl, the time and trigger
    // window), writeFile, regionFunctionObject
    static const wordList keywords
    ({
        "type", "libs", "functionObjectLibs", "log", "enabled",
        "executeControl", "executeInterval", "writeControl", "writeInterval",
        "outputControl", "outputInterval", "timeStart", "timeEnd",
        "triggerStart", "triggerEnd", "controlMode", "deltaTCoeff",
        "nStepsToStartTimeChange", "writePrecision", "writeToFile",
        "useUserTime", "region", "subRegion"
    });
    #else
    // Newer releases' base classes read entries v1912 lacks: not listed
    static const wordList keywords;
    #endif
    return keywords;
}


const Foam::wordList& Foam::curvatureEntries::objectiveKeywords()
{
    #if OPENFOAM == 1912
    // objective (the integration window of unsteady runs),
    // objectiveIncompressible (type, weight)
    static const wordList keywords
    ({
        "type", "weight", "integrationStartTime", "integrationEndTime"
    });
    #else
    static const wordList keywords;
    #endif
    return keywords;
}


bool Foam::curvatureEntries::getSwitch
(
    const dictionary& dict,
    const word& keyword,
    const bool deflt
)
{
    const entry* ePtr = dict.findEntry(keyword, keyType::LITERAL);
    if (!ePtr)
    {
        return deflt;
    }
    ITstream& is = ePtr->stream();
    is.rewind();
    const token t(is);
    const bool extra = is.nRemainingTokens() > 0;
    is.rewind();
    if (t.isBool() && !extra)
    {
        // Added by a program (dict.add(keyword, bool)), not typed
        return t.boolToken();
    }
    const Switch sw(t.isWord() ? Switch(t.wordToken(), true) : Switch());
    if (!t.isWord() || !sw.valid() || extra)
    {
        FatalIOErrorInFunction(dict)
            << "The entry " << keyword << " must be a switch: yes, no, on,"
            << " off, true or false (got " << ePtr->stream() << ')'
            << exit(FatalIOError);
    }
    return bool(sw);
}

// ************************************************************************* //
