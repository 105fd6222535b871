/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

Namespace
    Foam::curvatureEntries

Description
    The one validation of the library's dictionary entries, used by the
    function object, the adjoint objective and the area schemes' coefficient
    dictionaries.

    check(): an entry that is not one of the class's own keywords is a
    FatalIOError listing them, where the dictionary is the class's alone
    (strict: a scheme's \<scheme\>Coeffs) or shared with base classes
    whose entries are known (a function object's: functionObjectKeywords(),
    appended to the class's own).  Where the base classes' entries are not
    listed here (an objective's weight, ...; a function object of a newer
    OpenFOAM than v1912, whose base classes read entries v1912 lacks), an
    entry is an error only if it looks like a misspelling of one of the
    class's keywords (the same word but for case, or one edit away, two for
    words longer than four letters), which is what a user gets wrong.

    functionObjectKeywords(): the entries OpenFOAM's function-object base
    classes read (functionObject, timeControl, writeFile,
    regionFunctionObject, functionObjectList) in the release built
    against; empty where that release's list is not known here, which
    check()'s caller takes for "not strict".  objectiveKeywords(): the
    same for an adjoint objective (objective, objectiveIncompressible).

    getSwitch(): a yes/no entry takes only OpenFOAM's switch words; a
    number (includeBoundary 3;) is an error rather than a silent 'true'.

SourceFiles
    curvatureEntries.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureEntries_H
#define curvatureEntries_H

#include "dictionary.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureEntries
{

//- The edit distance (insertions, deletions, substitutions, adjacent
//  transpositions) of two words
label editDistance(const word& a, const word& b);

//- The keyword of own that word looks like a misspelling of (empty if
//  none)
word misspeltKeyword(const word& w, const UList<word>& own);

//- Stop with a FatalIOError at the first entry of dict that is unknown
//  (strict) or a misspelling of one of own (not strict); owner names the
//  class in the message
void check
(
    const dictionary& dict,
    const UList<word>& own,
    const string& owner,
    const bool strict
);

//- The entries of a function object's dictionary that OpenFOAM's base
//  classes read (type, libs, region, enabled, log, executeControl,
//  writeControl, their intervals, timeStart, timeEnd, ...), in the
//  OpenFOAM release built against; empty where it is not known
const wordList& functionObjectKeywords();

//- The entries of an adjoint objective's dictionary that OpenFOAM's base
//  classes read (objective, objectiveIncompressible: type, weight, the
//  integration window), in the release built against; empty where it is
//  not known
const wordList& objectiveKeywords();

//- A yes/no entry (the default without it); anything but a switch word
//  is a FatalIOError
bool getSwitch
(
    const dictionary& dict,
    const word& keyword,
    const bool deflt
);

} // End namespace curvatureEntries
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
