/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "cyclicAMISeams.H"
#include "cyclicAMIPolyPatch.H"
#include "globalIndex.H"
#include "matchPoints.H"
#include "ListOps.H"
#include "OStringStream.H"
#include "decomposedCopies.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- Whether the positions of a cyclicAMI patch's neighbour can be brought
//  to its side as one transform (uniform rotation or translation)
static bool uniformTransform(const cyclicAMIPolyPatch& pp)
{
    return
        (pp.parallel() || pp.forwardT().size() == 1)
     && pp.separation().size() <= 1;
}

} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::cyclicAMISeams::match
(
    const polyMesh& mesh,
    const labelUList& itemPatch,
    const decomposedCopies::itemCopies& copies,
    const pointField& positions,
    const scalarField& tolerances,
    const boolList& counted,
    seamItems& items,
    labelList& nUnmatched
)
{
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();

    // The items here, numbered over processors: on a cyclicAMI patch, or
    // with a decomposed copy
    DynamicList<label> local;
    forAll(itemPatch, i)
    {
        if (itemPatch[i] >= 0 || copies.partners[i].size())
        {
            local.append(i);
        }
    }
    items.local.transfer(local);
    const labelList& seam = items.local;
    const globalIndex globalItems(seam.size());

    // Every processor's counted items: the candidates for partners
    List<pointField> allPositions(Pstream::nProcs());
    List<labelList> allPatches(Pstream::nProcs());
    List<labelList> allItems(Pstream::nProcs());
    {
        DynamicList<point> p;
        DynamicList<label> patches;
        DynamicList<label> ids;
        forAll(seam, i)
        {
            if (counted[seam[i]] && itemPatch[seam[i]] >= 0)
            {
                p.append(positions[seam[i]]);
                patches.append(itemPatch[seam[i]]);
                ids.append(globalItems.toGlobal(i));
            }
        }
        allPositions[Pstream::myProcNo()] = p;
        allPatches[Pstream::myProcNo()] = patches;
        allItems[Pstream::myProcNo()] = ids;
    }
    Pstream::gatherList(allPositions);
    Pstream::scatterList(allPositions);
    Pstream::gatherList(allPatches);
    Pstream::scatterList(allPatches);
    Pstream::gatherList(allItems);
    Pstream::scatterList(allItems);
    const pointField candidates
    (
        ListListOps::combine<pointField>(allPositions, accessOp<pointField>())
    );
    const labelList candidatePatch
    (
        ListListOps::combine<labelList>(allPatches, accessOp<labelList>())
    );
    const labelList candidateItem
    (
        ListListOps::combine<labelList>(allItems, accessOp<labelList>())
    );

    // Each patch's items against its neighbour's candidates, on its side
    labelListList partnerGlobal(seam.size());
    items.ownRank.setSize(seam.size(), 0);
    items.rotation.setSize(seam.size(), tensor::I);
    items.translation.setSize(seam.size(), Zero);
    items.tolerance.setSize(seam.size(), Zero);
    forAll(pbm, patchi)
    {
        if (!isA<cyclicAMIPolyPatch>(pbm[patchi]))
        {
            continue;
        }
        const cyclicAMIPolyPatch& pp =
            refCast<const cyclicAMIPolyPatch>(pbm[patchi]);
        const label nbr = pp.neighbPatchID();

        DynamicList<label> mine;
        forAll(seam, i)
        {
            if (itemPatch[seam[i]] == patchi)
            {
                mine.append(i);
            }
        }

        labelList from0To1(mine.size(), -1);
        scalarField mineTolerances(mine.size());
        if (uniformTransform(pp) && mine.size())
        {
            DynamicList<label> theirs;
            forAll(candidatePatch, c)
            {
                if (candidatePatch[c] == nbr)
                {
                    theirs.append(c);
                }
            }
            pointField nbrPositions(candidates, theirs);
            pp.transformPosition(nbrPositions);

            pointField minePositions(mine.size());
            forAll(mine, k)
            {
                minePositions[k] = positions[seam[mine[k]]];
                mineTolerances[k] =
                    pp.matchTolerance()*tolerances[seam[mine[k]]];
            }
            matchPoints
            (
                minePositions, nbrPositions, mineTolerances, false, from0To1
            );
            forAll(from0To1, k)
            {
                if (from0To1[k] >= 0)
                {
                    from0To1[k] = theirs[from0To1[k]];
                }
            }
        }

        const tensor R
        (
            pp.parallel() || !uniformTransform(pp)
          ? tensor::I
          : pp.forwardT()[0]
        );
        // The transform is affine: its translation is the image of 0
        pointField origin(1, Zero);
        if (uniformTransform(pp))
        {
            pp.transformPosition(origin);
        }
        forAll(mine, k)
        {
            const label i = mine[k];
            if (from0To1[k] >= 0)
            {
                partnerGlobal[i] = labelList(1, candidateItem[from0To1[k]]);
                items.rotation[i] = R;
                items.translation[i] = origin[0];
                items.tolerance[i] = mineTolerances[k];
            }
            else if (counted[seam[i]])
            {
                ++nUnmatched[patchi];
            }
        }
    }

    // Decomposed copies: the partner's item, asked of its processor (an
    // identity, so no transform and no tolerance: never moved apart)
    {
        labelList itemOf(itemPatch.size(), -1);
        forAll(seam, i)
        {
            itemOf[seam[i]] = i;
        }
        typedef FixedList<label, 3> request;   // item there, here, rank
        List<DynamicList<request>> asked(Pstream::nProcs());
        forAll(seam, i)
        {
            const labelPairList& partners = copies.partners[seam[i]];
            if (itemPatch[seam[i]] < 0 && partners.size())
            {
                forAll(partners, k)
                {
                    asked[partners[k].first()].append
                    (
                        request({partners[k].second(), i, k})
                    );
                }
                partnerGlobal[i].setSize(partners.size(), -1);
                items.ownRank[i] = copies.ownRank[seam[i]];
                items.tolerance[i] = GREAT;
            }
        }
        const List<List<request>> questions
        (
            decomposedCopies::exchanged(asked)
        );
        List<DynamicList<request>> answers(Pstream::nProcs());
        forAll(questions, proci)
        {
            for (const request& q : questions[proci])
            {
                const label item = itemOf[q[0]];
                answers[proci].append
                (
                    request
                    ({
                        item < 0 ? -1 : globalItems.toGlobal(item), q[1], q[2]
                    })
                );
            }
        }
        const List<List<request>> replies
        (
            decomposedCopies::exchanged(answers)
        );
        for (const List<request>& fromOne : replies)
        {
            for (const request& r : fromOne)
            {
                partnerGlobal[r[1]][r[2]] = r[0];
            }
        }
        // A partner that is not an item there (none should be): the
        // item's copies are left apart rather than summed unequally
        for (labelList& partners : partnerGlobal)
        {
            if (partners.found(-1))
            {
                partners.clear();
            }
        }
    }

    // The distribution of the partners' values, where any is matched
    bool anyMatched = false;
    for (const labelList& partners : partnerGlobal)
    {
        anyMatched = anyMatched || partners.size();
    }
    if (!returnReduce(anyMatched, orOp<bool>()))
    {
        items.local.clear();
        items.ownRank.clear();
        items.rotation.clear();
        items.translation.clear();
        items.tolerance.clear();
        return;
    }
    labelList compact(ListListOps::combine<labelList>
    (
        partnerGlobal, accessOp<labelList>()
    ));
    List<Map<label>> compactMap;
    items.map.reset(new mapDistribute(globalItems, compact, compactMap));
    items.partners.setSize(seam.size());
    label k = 0;
    forAll(partnerGlobal, i)
    {
        items.partners[i] = SubList<label>(compact, partnerGlobal[i].size(), k);
        k += partnerGlobal[i].size();
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cyclicAMISeams::cyclicAMISeams
(
    const polyMesh& mesh,
    const labelList& meshPoints,
    const edgeList& edges,
    const labelList& pointPatch,
    const boolList& counted,
    const boolList& countedEdges,
    const decomposedCopies::itemCopies& pointCopies,
    const decomposedCopies::itemCopies& edgeCopies
)
{
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    const pointField points(mesh.points(), meshPoints);

    // The shortest edge at each point, and the edges along a seam (both
    // points on the same patch)
    scalarField shortest(points.size(), GREAT);
    labelList edgePatch(edges.size(), -1);
    pointField midpoints(edges.size());
    scalarField lengths(edges.size());
    forAll(edges, edgei)
    {
        const edge& e = edges[edgei];
        lengths[edgei] = e.mag(points);
        midpoints[edgei] = e.centre(points);
        shortest[e.first()] = min(shortest[e.first()], lengths[edgei]);
        shortest[e.second()] = min(shortest[e.second()], lengths[edgei]);
        if
        (
            pointPatch[e.first()] >= 0
         && pointPatch[e.first()] == pointPatch[e.second()]
        )
        {
            edgePatch[edgei] = pointPatch[e.first()];
        }
    }

    // Counts by patch, summed over processors: of the patches every
    // processor numbers alike (its processor patches come after them, as
    // many as it has neighbours: lists of pbm.size() would differ in
    // length, and the sum's messages be cut, MPI_ERR_TRUNCATE)
    labelList nUnmatched(pbm.nNonProcessor(), Zero);
    match
    (
        mesh, pointPatch, pointCopies, points, shortest, counted, points_,
        nUnmatched
    );
    labelList nUnmatchedEdges(pbm.nNonProcessor(), Zero);
    match
    (
        mesh, edgePatch, edgeCopies, midpoints, lengths, countedEdges,
        edges_, nUnmatchedEdges
    );

    Pstream::listCombineGather(nUnmatched, plusEqOp<label>());
    Pstream::listCombineScatter(nUnmatched);
    if (sum(nUnmatched))
    {
        OStringStream patches;
        forAll(nUnmatched, patchi)
        {
            if (nUnmatched[patchi])
            {
                const cyclicAMIPolyPatch& pp =
                    refCast<const cyclicAMIPolyPatch>(pbm[patchi]);
                patches
                    << ' ' << pp.name() << " (" << nUnmatched[patchi]
                    << " points, neighbour " << pp.neighbPatchName();
                if (!uniformTransform(pp))
                {
                    patches << ", a transform varying over its faces";
                }
                patches << ')';
            }
        }
        WarningInFunction
            << "Points of the surface on cyclicAMI patches that do not"
            << " coincide with its points on the neighbour patch after the"
            << " transform: their rings stay open there, and they take the"
            << " one-sided estimates of boundary points:"
            << patches.str().c_str() << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::cyclicAMISeams::moved
(
    const polyMesh& mesh,
    const labelList& meshPoints
) const
{
    if (!points_.map)
    {
        return false;
    }
    // Every item's position where its partners need it, carried to
    // their side as at the match
    const pointField positions
    (
        mesh.points(),
        labelList(UIndirectList<label>(meshPoints, points_.local))
    );
    pointField partners(positions);
    points_.map->distribute(partners);
    bool apart = false;
    forAll(points_.local, i)
    {
        for (const label partner : points_.partners[i])
        {
            const point there
            (
                (points_.rotation[i] & partners[partner])
              + points_.translation[i]
            );
            apart = apart || mag(there - positions[i]) > points_.tolerance[i];
        }
    }
    return returnReduce(apart, orOp<bool>());
}


// ************************************************************************* //
