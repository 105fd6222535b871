/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "boundaryEstimate.H"
#include "curvatureFlags.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

bool Foam::curvatureKernels::isSource
(
    const label pass,
    const label flags,
    const scalar firstCount
)
{
    if (flags & curvatureFlags::alwaysExcluded)
    {
        return false;
    }
    const bool onBoundary = flags & curvatureFlags::boundary;
    return pass == 0 ? !onBoundary : (onBoundary && firstCount > 0);
}


bool Foam::curvatureKernels::isTarget
(
    const label pass,
    const label flags,
    const scalar firstCount
)
{
    return
        (flags & curvatureFlags::boundary)
     && !(flags & curvatureFlags::alwaysExcluded)
     && (pass == 0 || !(firstCount > 0));
}


void Foam::curvatureKernels::neighbourSums
(
    const label pass,
    const UList<face>& faces,
    const labelUList& flags,
    const scalarUList& firstCount,
    const scalarUList& H,
    const scalarUList& K,
    scalarField& sumH,
    scalarField& sumK,
    scalarField& count
)
{
    sumH.setSize(flags.size());
    sumK.setSize(flags.size());
    count.setSize(flags.size());
    sumH = Zero;
    sumK = Zero;
    count = Zero;

    for (const face& f : faces)
    {
        for (const label b : f)
        {
            if (!isTarget(pass, flags[b], firstCount[b]))
            {
                continue;
            }
            for (const label i : f)
            {
                if (isSource(pass, flags[i], firstCount[i]))
                {
                    sumH[b] += H[i];
                    sumK[b] += K[i];
                    count[b] += 1;
                }
            }
        }
    }
}


void Foam::curvatureKernels::neighbourSumsAdjoint
(
    const label pass,
    const UList<face>& faces,
    const labelUList& flags,
    const scalarUList& firstCount,
    const scalarUList& count,
    const scalarUList& dCdHTarget,
    const scalarUList& dCdKTarget,
    scalarField& dCdH,
    scalarField& dCdK
)
{
    for (const face& f : faces)
    {
        for (const label b : f)
        {
            if (!isTarget(pass, flags[b], firstCount[b]) || !(count[b] > 0))
            {
                continue;
            }
            for (const label i : f)
            {
                if (isSource(pass, flags[i], firstCount[i]))
                {
                    dCdH[i] += dCdHTarget[b]/count[b];
                    dCdK[i] += dCdKTarget[b]/count[b];
                }
            }
        }
    }
}

// ************************************************************************* //
