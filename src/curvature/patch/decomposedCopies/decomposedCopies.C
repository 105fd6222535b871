/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "decomposedCopies.H"
#include "labelIOList.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- The processor a key's copies meet on
static label meetingProcessor(const labelPair& key)
{
    const uint64_t a = uint64_t(key.first());
    const uint64_t b = uint64_t(key.second() + 1);
    return label((a*2654435761u + b*40503u) % uint64_t(Pstream::nProcs()));
}

} // End namespace Foam


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::labelList Foam::decomposedCopies::undecomposedPoints
(
    const polyMesh& mesh
)
{
    // Read once, kept by the mesh: a surface is built again whenever a
    // rotor's cyclicAMI seam has turned
    labelList addressing;
    if (Pstream::parRun())
    {
        const word name("pointProcAddressing");
        const labelIOList* kept = mesh.cfindObject<labelIOList>(name);
        if (!kept)
        {
            IOobject io
            (
                name,
                mesh.facesInstance(),
                polyMesh::meshSubDir,
                mesh,
                IOobject::READ_IF_PRESENT,
                IOobject::NO_WRITE,
                true
            );
            if (io.typeHeaderOk<labelIOList>(true))
            {
                labelIOList* read = new labelIOList(io);
                read->store();
                kept = read;
            }
        }
        if (kept)
        {
            addressing = *kept;
        }
    }
    if
    (
        !returnReduce
        (
            Pstream::parRun() && addressing.size() == mesh.nPoints(),
            andOp<bool>()
        )
    )
    {
        addressing.clear();
    }
    return addressing;
}


Foam::decomposedCopies::itemCopies Foam::decomposedCopies::partners
(
    const List<labelPair>& keys,
    const labelUList& groups,
    const boolList& counted
)
{
    typedef FixedList<label, 5> copyRecord;   // key, group, counted, item

    itemCopies result;
    result.partners.setSize(keys.size());
    result.ownRank.setSize(keys.size(), 0);

    // Every copy to the processor its key meets on
    const label nProcs = Pstream::nProcs();
    List<DynamicList<copyRecord>> toMeet(nProcs);
    forAll(keys, itemi)
    {
        if (keys[itemi].first() >= 0)
        {
            const labelPair& key = keys[itemi];
            toMeet[meetingProcessor(key)].append
            (
                copyRecord
                ({
                    key.first(), key.second(), groups[itemi],
                    label(counted[itemi]), itemi
                })
            );
        }
    }
    const List<List<copyRecord>> met(exchanged(toMeet));

    // The copies of each key together, by group
    DynamicList<copyRecord> copies;
    DynamicList<label> copyProcessor;
    forAll(met, proci)
    {
        for (const copyRecord& r : met[proci])
        {
            copies.append(r);
            copyProcessor.append(proci);
        }
    }
    List<FixedList<label, 4>> order(copies.size());
    forAll(copies, i)
    {
        order[i] =
            FixedList<label, 4>({copies[i][0], copies[i][1], copies[i][2], i});
    }
    Foam::sort(order);

    // To each copy: its group's rank, the other groups' counting copies
    // (processor, item) in the groups' order, as a run of labels
    List<DynamicList<label>> toReturn(nProcs);
    DynamicList<label> countingCopies;
    for (label first = 0; first < order.size();)
    {
        label last = first + 1;
        while
        (
            last < order.size()
         && order[last][0] == order[first][0]
         && order[last][1] == order[first][1]
        )
        {
            ++last;
        }

        countingCopies.clear();
        bool everyGroupCounted = true;
        for (label k = first; k < last;)
        {
            label next = k + 1;
            while (next < last && order[next][2] == order[k][2])
            {
                ++next;
            }
            label counting = -1;
            for (label c = k; c < next; ++c)
            {
                if (copies[order[c][3]][3])
                {
                    counting = order[c][3];
                }
            }
            everyGroupCounted = everyGroupCounted && counting >= 0;
            countingCopies.append(counting);
            k = next;
        }

        if (countingCopies.size() > 1 && everyGroupCounted)
        {
            for (label k = first, rank = 0; k < last; ++k)
            {
                if (k > first && order[k][2] != order[k - 1][2])
                {
                    ++rank;
                }
                const label c = order[k][3];
                DynamicList<label>& to = toReturn[copyProcessor[c]];
                to.append(copies[c][4]);
                to.append(rank);
                to.append(countingCopies.size() - 1);
                forAll(countingCopies, g)
                {
                    if (g != rank)
                    {
                        to.append(copyProcessor[countingCopies[g]]);
                        to.append(copies[countingCopies[g]][4]);
                    }
                }
            }
        }
        first = last;
    }

    // Back to each copy's processor
    for (const labelList& runs : exchanged(toReturn))
    {
        for (label i = 0; i < runs.size();)
        {
            const label itemi = runs[i++];
            result.ownRank[itemi] = runs[i++];
            labelPairList& partners = result.partners[itemi];
            partners.setSize(runs[i++]);
            for (labelPair& partner : partners)
            {
                partner = labelPair(runs[i], runs[i + 1]);
                i += 2;
            }
        }
    }
    return result;
}


// ************************************************************************* //
