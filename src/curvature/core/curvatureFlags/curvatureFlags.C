/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureFlags.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

const Foam::wordList& Foam::curvatureFlags::names()
{
    static const wordList flagNames
    ({
        "boundary",
        "nonManifold",
        "isolated",
        "degenerate",
        "nonFinite",
        "nonPositiveArea",
        "lowValence",
        "umbilicClamped",
        "symmetry",
        "section2D",
        "axisymmetric",
        "feature",
        "misoriented",
        "hangingNode",
        "obtuse",
        "stretched",
        "folded"
    });
    return flagNames;
}


Foam::labelList Foam::curvatureFlags::count(const labelUList& pointFlags)
{
    labelList counts(nFlags, Zero);
    for (const label flags : pointFlags)
    {
        for (label bit = 0; bit < nFlags; ++bit)
        {
            if (flags & (1 << bit))
            {
                ++counts[bit];
            }
        }
    }
    return counts;
}

// ************************************************************************* //
