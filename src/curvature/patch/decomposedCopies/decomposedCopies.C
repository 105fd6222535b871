/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "decomposedCopies.H"
#include "labelIOList.H"
#include "SortableList.H"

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


Foam::List<Foam::labelPair> Foam::decomposedCopies::partners
(
    const List<labelPair>& keys,
    const labelUList& groups,
    const boolList& counted,
    label& nConflicts
)
{
    typedef FixedList<label, 5> copyRecord;   // key, group, counted, item
    typedef FixedList<label, 3> partnerRecord;   // item, processor, item

    List<labelPair> result(keys.size(), labelPair(-1, -1));
    nConflicts = 0;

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

    // The copies of each key together: its groups and their counting copies
    DynamicList<copyRecord> copies;
    DynamicList<label> copyProcessor;
    for (label proci = 0; proci < nProcs; ++proci)
    {
        for (const copyRecord& r : met[proci])
        {
            copies.append(r);
            copyProcessor.append(proci);
        }
    }
    List<FixedList<label, 3>> order(copies.size());
    forAll(copies, i)
    {
        order[i] = FixedList<label, 3>({copies[i][0], copies[i][1], i});
    }
    Foam::sort(order);

    List<DynamicList<partnerRecord>> toReturn(nProcs);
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

        // The groups' counting copies, at most two groups
        label nGroups = 0;
        FixedList<label, 2> group({-1, -1});
        FixedList<label, 2> countingCopy({-1, -1});
        for (label k = first; k < last; ++k)
        {
            const copyRecord& r = copies[order[k][2]];
            label g = 0;
            while (g < nGroups && group[g] != r[2])
            {
                ++g;
            }
            if (g == nGroups)
            {
                if (nGroups == 2)
                {
                    nGroups = 3;
                    break;
                }
                group[nGroups++] = r[2];
            }
            if (r[3])
            {
                countingCopy[g] = order[k][2];
            }
        }
        if (nGroups == 3)
        {
            ++nConflicts;
        }
        else if
        (
            nGroups == 2 && countingCopy[0] >= 0 && countingCopy[1] >= 0
        )
        {
            for (label k = first; k < last; ++k)
            {
                const label c = order[k][2];
                const label other =
                    countingCopy[copies[c][2] == group[0] ? 1 : 0];
                toReturn[copyProcessor[c]].append
                (
                    partnerRecord({copies[c][4], copyProcessor[other],
                                   copies[other][4]})
                );
            }
        }
        first = last;
    }

    // Back to each copy's processor
    for (const List<partnerRecord>& records : exchanged(toReturn))
    {
        for (const partnerRecord& r : records)
        {
            result[r[0]] = labelPair(r[1], r[2]);
        }
    }
    reduce(nConflicts, sumOp<label>());
    return result;
}


// ************************************************************************* //
