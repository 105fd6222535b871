/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

\*---------------------------------------------------------------------------*/

#include "unmergedPoints.H"
#include "EdgeMap.H"
#include "bitSet.H"
#include "boundBox.H"
#include "mergePoints.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::labelList Foam::unmergedPoints::find
(
    const faceList& faces,
    const pointField& points,
    scalar& tolerance,
    const scalar fraction
)
{
    tolerance = 0;

    EdgeMap<label> edgeFaces(2*faces.size());
    scalarField shortest(points.size(), GREAT);
    for (const face& f : faces)
    {
        forAll(f, i)
        {
            const edge e(f[i], f.nextLabel(i));
            ++edgeFaces(e);
            const scalar length = e.mag(points);
            shortest[e.first()] = min(shortest[e.first()], length);
            shortest[e.second()] = min(shortest[e.second()], length);
        }
    }

    bitSet onFreeEdge(points.size());
    forAllConstIters(edgeFaces, iter)
    {
        if (iter.val() == 1)
        {
            onFreeEdge.set(iter.key().first());
            onFreeEdge.set(iter.key().second());
        }
    }

    DynamicList<label> candidates;
    scalar leastEdge = GREAT;
    forAll(points, pointi)
    {
        if (onFreeEdge.test(pointi))
        {
            candidates.append(pointi);
            if (shortest[pointi] > 0)
            {
                leastEdge = min(leastEdge, shortest[pointi]);
            }
        }
    }
    if (candidates.size() < 2 || leastEdge == GREAT)
    {
        return labelList();
    }

    // Sorted by the distance from a corner of their box, so that the sort
    // keys keep their digits however far the file is from the origin
    const pointField candidatePoints(points, candidates);
    tolerance = fraction*leastEdge;
    labelList merged;
    const label nMerged = mergePoints
    (
        candidatePoints,
        tolerance,
        false,
        merged,
        boundBox(candidatePoints).min()
    );
    if (nMerged == candidates.size())
    {
        return labelList();
    }

    labelList nCopies(nMerged, 0);
    for (const label target : merged)
    {
        ++nCopies[target];
    }
    DynamicList<label> copies;
    forAll(candidates, i)
    {
        if (nCopies[merged[i]] > 1)
        {
            copies.append(candidates[i]);
        }
    }
    return labelList(std::move(copies));
}


// ************************************************************************* //
