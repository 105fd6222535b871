/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "boundaryEstimate.H"
#include "curvatureFlags.H"
#include "resetList.H"
#include <algorithm>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::boundaryEstimate::isSource
(
    const pass p,
    const label flags,
    const label pointi
) const
{
    // A hanging node is interpolated after the estimate, from its chord;
    // a feature point's value is its crease's (the turning angle over the
    // edge length), not the wall's on either side of it
    if
    (
        flags
      & (
            curvatureFlags::alwaysExcluded | curvatureFlags::hangingNode
          | curvatureFlags::feature
        )
    )
    {
        return false;
    }
    const bool onBoundary = flags & curvatureFlags::boundary;
    return
        p == fromInterior
      ? !onBoundary
      : (onBoundary && estimatedBy(fromInterior, pointi));
}


bool Foam::boundaryEstimate::isTarget
(
    const pass p,
    const label flags,
    const label pointi
) const
{
    return
        (flags & curvatureFlags::boundary)
     && !(
            flags
          & (curvatureFlags::alwaysExcluded | curvatureFlags::hangingNode)
        )
     && (p == fromInterior || !estimatedBy(fromInterior, pointi));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::boundaryEstimate::accumulate
(
    const pass p,
    const UList<face>& faces,
    const labelUList& flags,
    const scalarUList& H,
    const scalarUList& K,
    fieldBundle& sums
)
{
    const label nPoints = flags.size();
    if (p == fromInterior)
    {
        resetList(H_, nPoints);
        resetList(K_, nPoints);
        resetList(count_[fromBoundary], nPoints);
    }
    resetList(sumH_, nPoints);
    resetList(sumK_, nPoints);
    scalarField& count = count_[p];
    resetList(count, nPoints);

    // A closed wall has no target: the faces need not be visited (the
    // sums still go to the caller, whose exchange every processor joins)
    bool anyTarget = false;
    for (label pointi = 0; pointi < nPoints && !anyTarget; ++pointi)
    {
        anyTarget = isTarget(p, flags[pointi], pointi);
    }

    for (const face& f : (anyTarget ? faces : UList<face>()))
    {
        for (const label b : f)
        {
            if (!isTarget(p, flags[b], b))
            {
                continue;
            }
            for (const label i : f)
            {
                if (isSource(p, flags[i], i))
                {
                    sumH_[b] += H[i];
                    sumK_[b] += K[i];
                    count[b] += 1;
                }
            }
        }
    }
    sums.add(sumH_).add(sumK_).add(count);
}


void Foam::boundaryEstimate::finish(const pass p)
{
    const scalarField& count = count_[p];
    forAll(count, pointi)
    {
        if (count[pointi] > 0)
        {
            H_[pointi] = sumH_[pointi]/count[pointi];
            K_[pointi] = sumK_[pointi]/count[pointi];
        }
    }
    sumH_.clear();
    sumK_.clear();
}


void Foam::boundaryEstimate::clear()
{
    for (scalarField& count : count_)
    {
        count.clear();
    }
    sumH_.clear();
    sumK_.clear();
    H_.clear();
    K_.clear();
}


void Foam::boundaryEstimate::adjointTargets
(
    const pass p,
    scalarField& dCdH,
    scalarField& dCdK,
    fieldBundle& targets
) const
{
    const scalarField& count = count_[p];
    const label nPoints = dCdH.size();
    dCdHTarget_.setSize(nPoints);
    dCdKTarget_.setSize(nPoints);
    dCdHTarget_ = Zero;
    dCdKTarget_ = Zero;
    forAll(count, pointi)
    {
        if (count[pointi] > 0)
        {
            dCdHTarget_[pointi] = dCdH[pointi];
            dCdKTarget_[pointi] = dCdK[pointi];
            dCdH[pointi] = 0;
            dCdK[pointi] = 0;
        }
    }
    targets.add(dCdHTarget_).add(dCdKTarget_);
}


void Foam::boundaryEstimate::adjointFinish
(
    const pass p,
    const UList<face>& faces,
    const labelUList& flags,
    scalarField& dCdH,
    scalarField& dCdK
) const
{
    // A target's dC/dH, dC/dK (complete) go to the points it took its
    // values from
    const scalarField& count = count_[p];
    const bool anyTarget =
        std::find_if
        (
            count.begin(), count.end(), [](scalar c) { return c > 0; }
        ) != count.end();
    for (const face& f : (anyTarget ? faces : UList<face>()))
    {
        for (const label b : f)
        {
            if (!isTarget(p, flags[b], b) || !(count[b] > 0))
            {
                continue;
            }
            for (const label i : f)
            {
                if (isSource(p, flags[i], i))
                {
                    dCdH[i] += dCdHTarget_[b]/count[b];
                    dCdK[i] += dCdKTarget_[b]/count[b];
                }
            }
        }
    }
}


// ************************************************************************* //
