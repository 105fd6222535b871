/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureInclusion.H"
#include "curvatureFlags.H"
#include "faceInterpolation.H"
#include <sstream>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureInclusion::curvatureInclusion()
:
    excludedMask_(curvatureFlags::alwaysExcluded),
    nPoints_(0),
    nIncludedPoints_(0),
    nIncludedFaces_(0),
    flagCounts_(curvatureFlags::nFlags, Zero)
{}


Foam::curvatureInclusion::curvatureInclusion
(
    const UList<face>& faces,
    const labelUList& pointFlags,
    const boolUList& counted,
    const label excludedMask,
    const labelUList& groupStarts
)
:
    excludedMask_(excludedMask),
    pointUsable_(pointFlags.size()),
    pointIncluded_(pointFlags.size()),
    pointIncludedOnce_(pointFlags.size()),
    faceIncluded_(),
    faceFlags_(faces.size()),
    groupStarts_(groupStarts),
    nPoints_(0),
    nIncludedPoints_(0),
    nIncludedFaces_(0),
    flagCounts_(curvatureFlags::nFlags, Zero),
    groupFaces_(groupStarts.size() - 1, Zero),
    groupIncludedFaces_(groupStarts.size() - 1, Zero)
{
    forAll(pointFlags, pointi)
    {
        pointUsable_[pointi] = !(pointFlags[pointi] & excludedMask_);
        // A hanging node enters its faces' values, not the point
        // aggregates: it is not a vertex of the wall's shape
        pointIncluded_[pointi] =
            pointUsable_[pointi]
        && !(pointFlags[pointi] & curvatureFlags::hangingNode);
        pointIncludedOnce_[pointi] = counted[pointi] && pointIncluded_[pointi];
        if (counted[pointi])
        {
            ++nPoints_;
            nIncludedPoints_ += pointIncluded_[pointi];
            // Over the set bits only: most points have none
            for
            (
                unsigned bits =
                    unsigned(pointFlags[pointi])
                  & ((1u << curvatureFlags::nFlags) - 1u);
                bits;
                bits &= bits - 1u
            )
            {
                ++flagCounts_[__builtin_ctz(bits)];
            }
        }
    }

    curvatureKernels::includedFaces
    (
        faces, pointUsable_, pointFlags, faceIncluded_, faceFlags_
    );

    forAll(groupFaces_, groupi)
    {
        for (label facei = groupStarts_[groupi]; facei < groupStarts_[groupi + 1]; ++facei)
        {
            ++groupFaces_[groupi];
            groupIncludedFaces_[groupi] += faceIncluded_[facei];
        }
        nIncludedFaces_ += groupIncludedFaces_[groupi];
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalarList Foam::curvatureInclusion::localCounts() const
{
    scalarList counts;
    counts.append(nPoints_);
    counts.append(nIncludedPoints_);
    counts.append(nIncludedFaces_);
    for (const label n : flagCounts_)
    {
        counts.append(n);
    }
    forAll(groupFaces_, groupi)
    {
        counts.append(groupFaces_[groupi]);
        counts.append(groupIncludedFaces_[groupi]);
    }
    return counts;
}


void Foam::curvatureInclusion::setCounts(const UList<scalar>& totals)
{
    // Counts are integers below 2^53: exact as sums of scalars
    label i = 0;
    nPoints_ = label(totals[i++]);
    nIncludedPoints_ = label(totals[i++]);
    nIncludedFaces_ = label(totals[i++]);
    for (label& n : flagCounts_)
    {
        n = label(totals[i++]);
    }
    forAll(groupFaces_, groupi)
    {
        groupFaces_[groupi] = label(totals[i++]);
        groupIncludedFaces_[groupi] = label(totals[i++]);
    }
}


Foam::label Foam::curvatureInclusion::nAlwaysExcluded() const
{
    label n = 0;
    forAll(flagCounts_, bit)
    {
        if (curvatureFlags::alwaysExcluded & (1 << bit))
        {
            n += flagCounts_[bit];
        }
    }
    return n;
}


Foam::string Foam::curvatureInclusion::exclusionReasons() const
{
    // Hanging nodes are out of the point aggregates whatever the mask
    // (they enter through their faces' values)
    const label reasonMask = excludedMask_ | curvatureFlags::hangingNode;
    std::ostringstream os;
    forAll(flagCounts_, bit)
    {
        if (flagCounts_[bit] && (reasonMask & (1 << bit)))
        {
            os  << ' ' << curvatureFlags::names()[bit] << ' '
                << flagCounts_[bit];
        }
    }
    return os.str();
}

// ************************************************************************* //
