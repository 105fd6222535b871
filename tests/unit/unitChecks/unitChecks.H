/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    The checks of the unit-test programs (tests/unit): one line per check,
    "PASS what" or "FAIL what: expected ..., got ...", and at the end
    "N passed, M failed" with the exit code (non-zero if any failed), which
    the pytest drivers read.  Header only: each program has its own counts.

\*---------------------------------------------------------------------------*/

#ifndef unitChecks_H
#define unitChecks_H

#include "messageStream.H"
#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace unitChecks
{

static label nPassed = 0;
static label nFailed = 0;

//- A condition
inline void check(const string& what, const bool ok)
{
    (ok ? nPassed : nFailed)++;
    Info<< (ok ? "PASS " : "FAIL ") << what.c_str() << nl;
}

//- A value, to tolerance relative to max(1, |expected|)
inline void check
(
    const string& what,
    const scalar expected,
    const scalar actual,
    const scalar tolerance = 1e-12
)
{
    const bool ok = mag(expected - actual) <= tolerance*max(1, mag(expected));
    (ok ? nPassed : nFailed)++;
    Info<< (ok ? "PASS " : "FAIL ") << what.c_str()
        << ": expected " << expected << ", got " << actual << nl;
}

//- Print the counts; the program's exit code
inline int summary()
{
    Info<< nPassed << " passed, " << nFailed << " failed" << endl;
    return nFailed ? 1 : 0;
}

} // End namespace unitChecks
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
