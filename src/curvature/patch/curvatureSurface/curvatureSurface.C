/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureSurface.H"
#include "curvatureFlags.H"
#include "SubList.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- A count at each point summed over its copies (the synchroniser sums
//  scalars, which hold counts exactly)
static labelList totalOverCopies
(
    const pointSynchroniser& copies,
    const labelUList& local
)
{
    scalarField total(local.size());
    forAll(total, pointi)
    {
        total[pointi] = local[pointi];
    }
    copies.sumCopies(total);
    labelList result(local.size());
    forAll(result, pointi)
    {
        result[pointi] = label(round(total[pointi]));
    }
    return result;
}

} // End namespace Foam


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureSurface::curvatureSurface
(
    const UList<face>& faces,
    const label nPoints,
    const surfaceTopology::polygonTreatment polygons
)
:
    topology_(new surfaceTopology(faces, nPoints, polygons)),
    synchroniser_(new pointSynchroniser(nPoints)),
    numbering_(new surfacePointNumbering(nPoints)),
    completion_(),
    faceGroupStarts_({0, faces.size()})
{
    flagMultipleFans();
}


Foam::curvatureSurface::curvatureSurface
(
    const UList<face>& faces,
    const pointField& points,
    const surfaceTopology::polygonTreatment polygons
)
:
    curvatureSurface(faces, points.size(), polygons)
{
    findHangingNodes(points);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::curvatureSurface::hasBoundary() const
{
    if (hasBoundary_ < 0)
    {
        bool any = false;
        for (const label flags : topology_->pointFlags())
        {
            any = any || (flags & curvatureFlags::boundary);
        }
        hasBoundary_ = returnReduce(any, orOp<bool>());
    }
    return hasBoundary_;
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::curvatureSurface::findHangingNodes(const pointField& points)
{
    const surfacePointNumbering& numbering = *numbering_;
    const pointSynchroniser& synchroniser = *synchroniser_;
    const faceList& faces = topology_->faces();
    const label nPoints = points.size();

    bool decomposed = false;
    for (label pointi = 0; pointi < nPoints && !decomposed; ++pointi)
    {
        decomposed = numbering.shared(pointi);
    }
    reduce(decomposed, orOp<bool>());

    hangingNodes::otherParts elsewhere;
    boolList fineEverywhere;
    if (decomposed)
    {
        // The faces of each point here, and those it is on no chord of
        labelList nFaces(nPoints, Zero);
        labelList nFine(nPoints, Zero);
        for (const face& f : faces)
        {
            forAll(f, i)
            {
                const label h = f[i];
                nFaces[h] += 1;
                if (!hangingNodes::onChord(f, i, points))
                {
                    nFine[h] += 1;
                }
            }
        }
        elsewhere.faces = totalOverCopies(synchroniser, nFaces) - nFaces;
        elsewhere.fineFaces = totalOverCopies(synchroniser, nFine) - nFine;
        elsewhere.nodes.setSize(nPoints, false);
        fineEverywhere.setSize(nPoints);
        forAll(points, pointi)
        {
            fineEverywhere[pointi] =
                nFine[pointi] > 0 && elsewhere.fineFaces[pointi] > 0;
        }
    }

    // Every processor decides from its own faces; the decisions are then
    // agreed at each shared point, and the search is made again until they
    // are.  A point refused on one processor is left alone on all; but a
    // refusal may follow from another point's treatment that another
    // processor refused in the same round (a face that lost a node it
    // should have kept), so the points whose fine faces do not merge, which
    // fail whatever was done before, go first, the others only in a round
    // with none of those.  Then a point taken on one processor and kept on
    // another is taken on that one too (a node it could not see) or, where
    // it was already known, left alone.
    const label taken = 1;
    const label refused = 2;
    const label kept = 4;
    const label unmerged = 8;
    boolList allowed(nPoints, true);
    autoPtr<hangingNodes> nodesPtr;
    while (true)
    {
        nodesPtr.reset(new hangingNodes(faces, points, allowed, elsewhere));
        if (!decomposed)
        {
            break;
        }
        const hangingNodes& nodes = *nodesPtr;

        labelList state(nPoints, Zero);
        for (const face& f : nodes.empty() ? faces : nodes.conformingFaces())
        {
            for (const label pointi : f)
            {
                state[pointi] = kept;
            }
        }
        for (const label pointi : nodes.nodes())
        {
            state[pointi] = taken;
        }
        for (const label pointi : nodes.failed())
        {
            state[pointi] |= refused;
        }
        for (const label pointi : nodes.unmerged())
        {
            state[pointi] |= unmerged;
        }
        synchroniser.combineFlags(state);

        // The strongest kind of change any processor has
        label kind = 0;
        forAll(state, pointi)
        {
            if (numbering.shared(pointi) && allowed[pointi])
            {
                const label s = state[pointi];
                kind = max
                (
                    kind,
                    (s & unmerged) ? 3
                  : (s & refused) ? 2
                  : ((s & taken) && (s & kept)) ? 1
                  : 0
                );
            }
        }
        reduce(kind, maxOp<label>());
        if (!kind)
        {
            break;
        }
        forAll(state, pointi)
        {
            if (!numbering.shared(pointi) || !allowed[pointi])
            {
                continue;
            }
            const label s = state[pointi];
            if (kind == 3 && (s & unmerged))
            {
                allowed[pointi] = false;
            }
            else if (kind == 2 && (s & refused))
            {
                allowed[pointi] = false;
            }
            else if (kind == 1 && (s & taken) && (s & kept))
            {
                if (elsewhere.nodes[pointi])
                {
                    allowed[pointi] = false;
                }
                else
                {
                    elsewhere.nodes[pointi] = true;
                }
            }
        }
    }
    const hangingNodes& nodes = *nodesPtr;

    // The nodes left alone, each counted once over its copies, by cause:
    // fine faces on more than one processor (their union would span
    // them), or faces that do not merge
    const label acrossProcessors = 1;
    const label notMergeable = 2;
    labelList rejected(nPoints, Zero);
    for (const label pointi : nodes.rejected())
    {
        rejected[pointi] =
            fineEverywhere.size() && fineEverywhere[pointi]
          ? acrossProcessors : notMergeable;
    }
    synchroniser_->combineFlags(rejected);
    const boolList& counted = synchroniser_->counted();
    label nRejected[2] = {0, 0};
    forAll(rejected, pointi)
    {
        if (counted[pointi] && rejected[pointi])
        {
            ++nRejected[(rejected[pointi] & acrossProcessors) ? 0 : 1];
        }
    }
    reduce(nRejected[0], sumOp<label>());
    reduce(nRejected[1], sumOp<label>());
    if (nRejected[0])
    {
        WarningInFunction
            << nRejected[0] << " collinear hanging node(s) left regular"
            << " points of their faces: their fine faces lie on more than"
            << " one processor (their values are not those of the"
            << " conforming mesh; a decomposition that keeps the faces of"
            << " each refined face on one processor treats them)" << endl;
    }
    if (nRejected[1])
    {
        WarningInFunction
            << nRejected[1] << " collinear hanging node(s) left regular"
            << " points of their faces: their faces do not merge into one"
            << " convex polygon (their values are not those of the"
            << " conforming mesh)" << endl;
    }

    // Collective where any processor has nodes: each copy of a point
    // adds every processor's diagonals to its valence
    if (returnReduce(!nodes.empty(), orOp<bool>()))
    {
        const labelList change(topology_->setHangingNodes(nodes));
        topology_->addValence(totalOverCopies(synchroniser, change));
    }
}


void Foam::curvatureSurface::flagMultipleFans()
{
    const surfacePointNumbering& numbering = *numbering_;
    const labelList& globalIds = numbering.globalIds();
    const label nPoints = globalIds.size();

    labelList starts;
    List<labelPair> corners;
    topology_->pointLinks(starts, corners);
    const auto link = [&](const label pointi)
    {
        return SubList<labelPair>
        (
            corners, starts[pointi + 1] - starts[pointi], starts[pointi]
        );
    };

    // A point with all its faces here: its link is here
    labelList flags(nPoints, Zero);
    DynamicList<label> neighbours(32);
    DynamicList<label> parent(32);
    bool anyShared = false;
    for (label pointi = 0; pointi < nPoints; ++pointi)
    {
        if (numbering.shared(pointi))
        {
            anyShared = true;
        }
        else if (surfaceTopology::nFans(link(pointi), neighbours, parent) > 1)
        {
            flags[pointi] = curvatureFlags::nonManifold;
        }
    }

    // A point with copies elsewhere has its faces on several processors:
    // its link is assembled at its owner, in global numbers
    if (anyShared || Pstream::parRun())
    {
        List<labelPairList> sharedLinks(nPoints);
        for (label pointi = 0; pointi < nPoints; ++pointi)
        {
            if (numbering.shared(pointi))
            {
                labelPairList& shared = sharedLinks[pointi];
                shared = link(pointi);
                for (labelPair& corner : shared)
                {
                    corner = labelPair
                    (
                        globalIds[corner.first()], globalIds[corner.second()]
                    );
                }
            }
        }
        const List<labelPairList> ownedLinks
        (
            numbering.gatherAtOwners(sharedLinks)
        );
        const labelList& ownedPoints = numbering.ownedPoints();
        forAll(ownedPoints, i)
        {
            if
            (
                numbering.shared(ownedPoints[i])
             && surfaceTopology::nFans(ownedLinks[i]) > 1
            )
            {
                flags[ownedPoints[i]] = curvatureFlags::nonManifold;
            }
        }
    }
    synchroniser_->combineFlags(flags);

    boolList multipleFans(nPoints);
    forAll(flags, pointi)
    {
        multipleFans[pointi] = flags[pointi];
    }
    topology_->setMultipleFans(multipleFans);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::curvatureSurface::completeRingSums(fieldBundle& fields) const
{
    synchroniser_->sumCopies(fields);
    for (scalarField& values : fields.scalars)
    {
        completion_.mirror(values);
    }
    for (vectorField& values : fields.vectors)
    {
        completion_.mirror(values);
    }
}


const Foam::surfaceNeighbourhoods& Foam::curvatureSurface::neighbourhoods
(
    const label nRings,
    const pointField& points
) const
{
    if (nRings >= neighbourhoods_.size())
    {
        neighbourhoods_.setSize(nRings + 1);
    }
    if (!neighbourhoods_.set(nRings))
    {
        neighbourhoods_.set
        (
            nRings,
            new surfaceNeighbourhoods
            (
                *topology_, *numbering_, *synchroniser_, completion_,
                nRings, points
            )
        );
    }
    return neighbourhoods_[nRings];
}

// ************************************************************************* //
