/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "surfaceNeighbourhoods.H"
#include "HashSet.H"
#include "Map.H"
#include "flipOp.H"
#include "ops.H"
#include "curvatureFlags.H"
#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- Relative size below which a map's rotation and translation are the
//  identity's round-off (a coupling's transform is far from it)
static const scalar identityTolerance = 1e-12;

//- Entries of one point closer than this, relative to the point's
//  largest ring-1 distance, are the same point.  The images of a point
//  that are distinct (across a symmetry plane, around a cyclic) lie an
//  edge or more apart; the copies of a point on the two sides of a
//  cyclicAMI seam, which coincide only to the precision the points were
//  written with (6 digits: a few 1e-6 of an edge of the stock
//  pipeCyclic), are one.  At 1e-8 they were two entries, the ring
//  lopsided by one point and the default's ring indicator 0.455 where it
//  is 0 with 17 digits.
static const scalar imageTolerance = 1e-3;


//- A total order of scalars, NaN last; no ordered comparison with a NaN
//  (which raises FE_INVALID, a signal under FOAM_SIGFPE, and breaks
//  std::sort's strict weak order)
static bool scalarBefore(const scalar a, const scalar b)
{
    const bool aNaN = std::isnan(a);
    const bool bNaN = std::isnan(b);
    if (aNaN || bNaN)
    {
        return !aNaN && bNaN;
    }
    return a < b;
}


//- Positions in the order of their projections on a direction that no
//  mesh is aligned with, then lexicographic (x, y, z) among equal ones:
//  structured meshes have many points of one x (mirror images), and a
//  perturbation of a point (a finite difference, a moving mesh) would
//  swap such a tie one way or the other, changing the round-off of an
//  ill-conditioned fit from one evaluation to the next
static bool positionBefore(const point& x, const point& y)
{
    // Components in ratios 1 : sqrt 2 : sqrt 3
    static const vector generic(1, 1.4142135623730951, 1.7320508075688772);
    const scalar px = generic & x;
    const scalar py = generic & y;
    if (scalarBefore(px, py))
    {
        return true;
    }
    if (scalarBefore(py, px))
    {
        return false;
    }
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (scalarBefore(x[d], y[d]))
        {
            return true;
        }
        if (scalarBefore(y[d], x[d]))
        {
            return false;
        }
    }
    return false;
}


static bool nearIdentity(const tensor& R, const vector& t)
{
    return
        cmptMax(cmptMag(R - tensor::I)) <= identityTolerance
     && mag(t) <= identityTolerance;
}


//- A ring-1 neighbour b of a point a as a's owner sees it: b's global
//  number, the map from b's owner's frame to a's owner's
//  (x = R x_b + t; the identity where not transformed), b's position
//  in a's owner's frame, whether b is on an open boundary, whether b is
//  where sheets meet (flagged nonManifold), and where a is such a point,
//  the sheets of a's faces that b is a point of (bit s: sheet s)
struct ringNeighbour
{
    label globalId = -1;
    bool transformed = false;
    bool boundary = false;
    bool barrier = false;
    label sheets = 0;
    tensor R = tensor::I;
    vector t = Zero;
    point position = Zero;
};


//- What the owner of a point knows of it: its position, the unit normals
//  of the symmetry planes through it and its ring-1 neighbours, all in
//  its frame
struct ringNode
{
    point position = Zero;
    vectorList planes;
    List<ringNeighbour> neighbours;
};


// Equality (for the List IO's uniform lists): all members equal

bool operator==(const ringNeighbour& a, const ringNeighbour& b)
{
    return
        a.globalId == b.globalId && a.transformed == b.transformed
     && a.boundary == b.boundary && a.barrier == b.barrier
     && a.sheets == b.sheets && a.R == b.R && a.t == b.t && a.position == b.position;
}


bool operator!=(const ringNeighbour& a, const ringNeighbour& b)
{
    return !(a == b);
}


bool operator==(const ringNode& a, const ringNode& b)
{
    return
        a.position == b.position && a.planes == b.planes
     && a.neighbours == b.neighbours;
}


bool operator!=(const ringNode& a, const ringNode& b)
{
    return !(a == b);
}


Ostream& operator<<(Ostream& os, const ringNeighbour& nb)
{
    os  << nb.globalId << token::SPACE << label(nb.transformed)
        << token::SPACE << label(nb.boundary) << token::SPACE
        << label(nb.barrier) << token::SPACE << nb.sheets << token::SPACE
        << nb.R << token::SPACE << nb.t << token::SPACE << nb.position;
    return os;
}


Istream& operator>>(Istream& is, ringNeighbour& nb)
{
    label transformed, boundary, barrier;
    is  >> nb.globalId >> transformed >> boundary >> barrier >> nb.sheets
        >> nb.R >> nb.t >> nb.position;
    nb.transformed = transformed;
    nb.boundary = boundary;
    nb.barrier = barrier;
    return is;
}


Ostream& operator<<(Ostream& os, const ringNode& node)
{
    os  << node.position << token::SPACE << node.planes << token::SPACE
        << node.neighbours;
    return os;
}


Istream& operator>>(Istream& is, ringNode& node)
{
    is  >> node.position >> node.planes >> node.neighbours;
    return is;
}


//- The neighbours of a point without repetitions (the copies of the point
//  on several processors all report their faces' points): a point once
//  per image, images closer than imageTolerance of the largest distance
//  being one
static List<ringNeighbour> distinctNeighbours
(
    const UList<ringNeighbour>& neighbours,
    const point& centre
)
{
    // Non-finite positions (points flagged nonFinite) enter no
    // comparison, which would trap: such images are one
    scalar scale = 0;
    for (const ringNeighbour& nb : neighbours)
    {
        const scalar distance = mag(nb.position - centre);
        if (std::isfinite(distance))
        {
            scale = max(scale, distance);
        }
    }
    DynamicList<ringNeighbour> distinct(neighbours.size());
    for (const ringNeighbour& nb : neighbours)
    {
        bool repeated = false;
        for (const ringNeighbour& other : distinct)
        {
            const scalar distance = mag(other.position - nb.position);
            if
            (
                other.globalId == nb.globalId
             && (!std::isfinite(distance) || distance <= imageTolerance*scale)
            )
            {
                repeated = true;
                break;
            }
        }
        if (!repeated)
        {
            distinct.append(nb);
        }
    }
    return List<ringNeighbour>(std::move(distinct));
}


//- The sheets of the faces of a point where sheets meet: its faces
//  (each as its points' global numbers, one after the other, each after
//  its size) joined across the edges of the point that have two faces,
//  and on the point's neighbours the bits of the sheets of their faces
//  there (at most 31 sheets are told apart: the 31st takes the rest)
static void setSheets
(
    const label centre,
    const labelUList& faceLists,
    List<ringNeighbour>& neighbours
)
{
    // The faces, and the centre's two neighbours in each
    DynamicList<label> starts;
    DynamicList<labelPair> sides;
    for (label i = 0; i < faceLists.size(); i += faceLists[i] + 1)
    {
        const label n = faceLists[i];
        const SubList<label> f(faceLists, n, i + 1);
        const label c = f.find(centre);
        if (c < 0)
        {
            continue;
        }
        starts.append(i);
        sides.append(labelPair(f[(c + n - 1) % n], f[(c + 1) % n]));
    }

    // Edges of the centre with two faces join them
    const label nFaces = starts.size();
    labelList sheet(identity(nFaces));
    const auto root = [&](label f)
    {
        while (sheet[f] != f)
        {
            f = sheet[f] = sheet[sheet[f]];
        }
        return f;
    };
    Map<labelList> edgeFaces(2*nFaces);
    for (label f = 0; f < nFaces; ++f)
    {
        for (const label b : {sides[f].first(), sides[f].second()})
        {
            edgeFaces(b).append(f);
        }
    }
    forAllConstIters(edgeFaces, iter)
    {
        if (iter.val().size() == 2)
        {
            sheet[root(iter.val()[0])] = root(iter.val()[1]);
        }
    }

    // Sheets numbered in the order of their smallest face: the faces come
    // in the order of the copies, the same in every decomposition only up
    // to that numbering, which is used only within this point's rings
    Map<label> bitOf(2*nFaces);
    Map<label> mask(4*nFaces);
    for (label f = 0; f < nFaces; ++f)
    {
        const label r = root(f);
        if (!bitOf.found(r))
        {
            bitOf.insert(r, min(bitOf.size(), label(30)));
        }
        const label i = starts[f];
        for (const label b : SubList<label>(faceLists, faceLists[i], i + 1))
        {
            mask(b) |= label(1) << bitOf[r];
        }
    }
    for (ringNeighbour& nb : neighbours)
    {
        nb.sheets = mask.lookup(nb.globalId, 0);
    }
}


//- An entry while the rings are walked: its point (by a dense index), the
//  map from the point's owner's frame to the centre's, y = R x + t +
//  sum_a B_a x_a over its anchors (points of mirror planes, in their
//  owners' frames; mapped false: the identity), its position when built,
//  its ring, and the previous image of the same point at this centre
//  (-1: none)
struct ringEntry
{
    label index = -1;
    bool mapped = false;
    bool boundary = false;
    bool barrier = false;
    label ring = 0;
    tensor R = tensor::I;
    vector t = Zero;
    point position = Zero;
    label anchorStart = 0;
    label nAnchors = 0;
    label previousImage = -1;
};

} // End namespace Foam


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::surfaceNeighbourhoods::surfaceNeighbourhoods
(
    const surfaceTopology& topology,
    const surfacePointNumbering& numbering,
    const pointSynchroniser& synchroniser,
    const edgeCompletion& completion,
    const label nRings,
    const pointField& points
)
:
    synchroniser_(synchroniser),
    numbering_(numbering),
    nRings_(nRings),
    nPoints_(topology.nPoints()),
    nHalo_(0)
{
    if (nRings_ < 1)
    {
        FatalErrorInFunction
            << "Neighbourhoods of " << nRings_ << " rings: at least one"
            << abort(FatalError);
    }
    // The conforming faces: a hanging node is in no ring
    const faceList& faces = topology.conformingFaces();
    const labelList& globalIds = numbering.globalIds();

    // An open boundary's point, as the estimators flag it
    const labelList& topologyFlags = topology.pointFlags();
    const auto onBoundary = [&](const label pointi)
    {
        return bool
        (
            (topologyFlags[pointi] | completion.kind(pointi))
          & curvatureFlags::boundary
        );
    };
    // A point where sheets meet (flagged nonManifold: an edge of more
    // than two faces, or faces in more than one fan; the sheets are its
    // faces joined across its edges of two faces).  It is on each of its
    // sheets, so it is an entry of the rings that reach it, but a ring
    // goes on through it only into the sheets it came from, so that
    // every ring, and the fit over it, stays on one sheet
    const auto onBarrier = [&](const label pointi)
    {
        return bool(topologyFlags[pointi] & curvatureFlags::nonManifold);
    };
    const labelList& ownedPoints = numbering.ownedPoints();

    // The ring-1 neighbours of each local point from the local faces, in
    // the frame of its owner, and the faces of the points where sheets
    // meet (their points' global numbers, each after its size)
    List<List<ringNeighbour>> localNeighbours(nPoints_);
    List<labelList> localSheetFaces(nPoints_);
    bool anyBarrier = false;
    {
        labelListList pointFaces(nPoints_);
        {
            labelList nFaces(nPoints_, Zero);
            for (const face& f : faces)
            {
                for (const label pointi : f)
                {
                    ++nFaces[pointi];
                }
            }
            forAll(pointFaces, pointi)
            {
                pointFaces[pointi].setSize(nFaces[pointi]);
            }
            nFaces = 0;
            forAll(faces, facei)
            {
                for (const label pointi : faces[facei])
                {
                    pointFaces[pointi][nFaces[pointi]++] = facei;
                }
            }
        }

        DynamicList<label> neighbours;
        forAll(pointFaces, a)
        {
            neighbours.clear();
            for (const label facei : pointFaces[a])
            {
                for (const label b : faces[facei])
                {
                    if (b != a && !neighbours.found(b))
                    {
                        neighbours.append(b);
                    }
                }
            }
            if (onBarrier(a))
            {
                anyBarrier = true;
                DynamicList<label> sheetFaces;
                for (const label facei : pointFaces[a])
                {
                    sheetFaces.append(faces[facei].size());
                    for (const label b : faces[facei])
                    {
                        sheetFaces.append(globalIds[b]);
                    }
                }
                localSheetFaces[a].transfer(sheetFaces);
            }

            const bool aMoved = numbering.transformed(a);
            List<ringNeighbour>& list = localNeighbours[a];
            list.setSize(neighbours.size());
            forAll(neighbours, i)
            {
                const label b = neighbours[i];
                ringNeighbour& nb = list[i];
                nb.globalId = globalIds[b];
                nb.boundary = onBoundary(b);
                nb.barrier = onBarrier(b);
                nb.position = points[b];
                if (!aMoved && !numbering.transformed(b))
                {
                    continue;
                }

                // From b's owner's frame to the local one, then to a's
                // owner's: x = R_a^T (R_b x_b + t_b - t_a)
                tensor Rb(tensor::I);
                vector tb(Zero);
                if (numbering.transformed(b))
                {
                    Rb = numbering.rotation(b);
                    tb = numbering.translation(b);
                }
                tensor RaT(tensor::I);
                vector ta(Zero);
                if (aMoved)
                {
                    RaT = numbering.rotation(a).T();
                    ta = numbering.translation(a);
                }
                nb.R = RaT & Rb;
                nb.t = RaT & (tb - ta);
                nb.position = RaT & (points[b] - ta);
                nb.transformed = !nearIdentity(nb.R, nb.t);
                if (!nb.transformed)
                {
                    nb.R = tensor::I;
                    nb.t = Zero;
                }
            }
        }
    }

    // The mirror planes of each local point
    List<DynamicList<vector>> planes(nPoints_);
    forAll(completion.mirrorPoints(), i)
    {
        planes[completion.mirrorPoints()[i]].append
        (
            completion.mirrorNormals()[i]
        );
    }

    // Each owner's knowledge of its points
    List<ringNode> ownedNodes(ownedPoints.size());
    {
        const List<List<ringNeighbour>> gathered
        (
            numbering.gatherAtOwners(localNeighbours)
        );
        forAll(ownedNodes, i)
        {
            const label pointi = ownedPoints[i];
            ringNode& node = ownedNodes[i];
            node.position = points[pointi];
            node.planes = planes[pointi];
            node.neighbours = distinctNeighbours(gathered[i], node.position);
        }
    }
    if (returnReduce(anyBarrier, orOp<bool>()))
    {
        const List<labelList> sheetFaces
        (
            numbering.gatherAtOwners(localSheetFaces)
        );
        forAll(ownedNodes, i)
        {
            if (onBarrier(ownedPoints[i]))
            {
                setSheets
                (
                    globalIds[ownedPoints[i]], sheetFaces[i],
                    ownedNodes[i].neighbours
                );
            }
        }
    }
    localSheetFaces.clear();

    // The nodes of every point within nRings - 1 rings of a local point,
    // fetched round by round from their owners (the same number of
    // rounds on every processor)
    // (the owned ones first, in their order: the owners' answers)
    const label nOwned = ownedNodes.size();
    Map<label> nodeIndex(4*nPoints_);
    DynamicList<ringNode> nodes(std::move(ownedNodes));
    for (label i = 0; i < nOwned; ++i)
    {
        nodeIndex.insert(numbering.ownedIndex().toGlobal(i), i);
    }
    {
        labelHashSet seen(4*nPoints_);
        DynamicList<label> frontier(nPoints_);
        for (const label globalId : globalIds)
        {
            if (seen.insert(globalId))
            {
                frontier.append(globalId);
            }
        }
        for (label round = 0; round < nRings_; ++round)
        {
            DynamicList<label> missing(frontier.size());
            for (const label globalId : frontier)
            {
                if (!nodeIndex.found(globalId))
                {
                    missing.append(globalId);
                }
            }
            const List<ringNode> fetched
            (
                numbering.fetchFromOwners
                (
                    missing, SubList<ringNode>(nodes, nOwned)
                )
            );
            forAll(missing, i)
            {
                nodeIndex.insert(missing[i], nodes.size());
                nodes.append(fetched[i]);
            }
            if (round == nRings_ - 1)
            {
                break;
            }

            DynamicList<label> next(frontier.size());
            for (const label globalId : frontier)
            {
                for (const ringNeighbour& nb : nodes[nodeIndex[globalId]].neighbours)
                {
                    if (seen.insert(nb.globalId))
                    {
                        next.append(nb.globalId);
                    }
                }
            }
            frontier.transfer(next);
        }
    }

    // Every point met (the nodes and their neighbours) by a dense index,
    // so that the walk below hashes nothing
    Map<label> indexOf(4*nodes.size());
    DynamicList<label> indexNode(nodes.size());
    DynamicList<label> indexGlobalId(nodes.size());
    const auto indexOfId = [&](const label globalId)
    {
        const auto iter = indexOf.cfind(globalId);
        if (iter.found())
        {
            return *iter;
        }
        indexOf.insert(globalId, indexNode.size());
        indexNode.append(-1);
        indexGlobalId.append(globalId);
        return indexNode.size() - 1;
    };
    forAllConstIters(nodeIndex, iter)
    {
        indexNode[indexOfId(iter.key())] = iter.val();
    }
    labelListList neighbourIndices(nodes.size());
    forAll(nodes, nodei)
    {
        const List<ringNeighbour>& neighbours = nodes[nodei].neighbours;
        labelList& indices = neighbourIndices[nodei];
        indices.setSize(neighbours.size());
        forAll(neighbours, i)
        {
            indices[i] = indexOfId(neighbours[i].globalId);
        }
    }
    const label nIndices = indexNode.size();

    // The local copies of each point held here, the owner's first
    labelListList copies(nIndices);
    for (const label pointi : ownedPoints)
    {
        copies[indexOf[globalIds[pointi]]].append(pointi);
    }
    forAll(globalIds, pointi)
    {
        labelList& pointCopies = copies[indexOf[globalIds[pointi]]];
        if (!pointCopies.found(pointi))
        {
            pointCopies.append(pointi);
        }
    }

    // Where an entry's position comes from
    labelList haloOf(nIndices, -1);
    DynamicList<label> haloIds;
    const auto sourceOf = [&](const label index, tensor& R, vector& t)
    {
        // The source of a point's owner-frame position: a local copy in
        // the owner's frame (the owner, or a copy of it on a processor
        // boundary: the same position to the bit), else the owner's
        // position brought as a halo point.  Never a copy across a cyclic:
        // the two sides of a cyclicAMI seam coincide only to the precision
        // the points were written with, and which side were local would
        // change the samples with the decomposition (a fit 8.7e-8 off its
        // serial value on the 6-digit pipeCyclic cut along y)
        for (const label c : copies[index])
        {
            if (!numbering.transformed(c))
            {
                return c;
            }
        }
        if (haloOf[index] < 0)
        {
            haloOf[index] = haloIds.size();
            haloIds.append(indexGlobalId[index]);
        }
        return nPoints_ + haloOf[index];
    };

    offsets_.setSize(nPoints_ + 1);
    ringEnds_.setSize(nPoints_*(nRings_ + 1));
    // A triangulated surface has 3 l(l + 1) + 1 points within l rings
    DynamicList<label> sources(nPoints_*(1 + 3*nRings_*(nRings_ + 1)));
    DynamicList<label> maps(sources.capacity());
    DynamicList<bool> boundaryEntries(sources.capacity());
    DynamicList<tensor> rotations;
    DynamicList<vector> translations;
    DynamicList<label> anchorStarts;
    DynamicList<label> anchorSources;
    DynamicList<tensor> anchorTensors;
    anchorStarts.append(0);

    // The walk: entries of one point, their anchors one after the other;
    // the images of a point met at this centre (stamp) chained by entry
    DynamicList<ringEntry> entries;
    DynamicList<label> entryAnchors;
    DynamicList<tensor> entryAnchorTensors;
    labelList stamp(nIndices, -1);
    labelList lastImage(nIndices, -1);
    DynamicList<label> order;
    const auto known = [&]
    (
        const label pointi,
        const label index,
        const point& position,
        const scalar tolerance
    )
    {
        if (stamp[index] != pointi)
        {
            return false;
        }
        for (label e = lastImage[index]; e >= 0; e = entries[e].previousImage)
        {
            // Non-finite positions (a point flagged nonFinite) cannot be
            // told apart: one image, and no comparison that traps
            const scalar distance = mag(entries[e].position - position);
            if (!std::isfinite(distance) || distance <= tolerance)
            {
                return true;
            }
        }
        return false;
    };
    // Whether a point is an entry of ring l at this centre, other than
    // one where sheets meet: what a ring went on from
    const auto reachedFrom = [&]
    (
        const label pointi,
        const label index,
        const label l
    )
    {
        if (stamp[index] != pointi)
        {
            return false;
        }
        for (label e = lastImage[index]; e >= 0; e = entries[e].previousImage)
        {
            if (entries[e].ring == l && (l == 0 || !entries[e].barrier))
            {
                return true;
            }
        }
        return false;
    };
    const auto add = [&](const label pointi, ringEntry& entry)
    {
        entry.previousImage =
            stamp[entry.index] == pointi ? lastImage[entry.index] : -1;
        stamp[entry.index] = pointi;
        lastImage[entry.index] = entries.size();
        entries.append(entry);
    };

    for (label pointi = 0; pointi < nPoints_; ++pointi)
    {
        offsets_[pointi] = sources.size();
        entries.clear();
        entryAnchors.clear();
        entryAnchorTensors.clear();

        const label centreIndex = indexOf[globalIds[pointi]];
        const ringNode& centre = nodes[indexNode[centreIndex]];
        scalar scale = 0;
        for (const ringNeighbour& nb : centre.neighbours)
        {
            const scalar distance = mag(nb.position - centre.position);
            if (std::isfinite(distance))
            {
                scale = max(scale, distance);
            }
        }
        const scalar tolerance = imageTolerance*scale;

        {
            ringEntry self;
            self.index = centreIndex;
            if (numbering.transformed(pointi))
            {
                self.mapped = true;
                self.R = numbering.rotation(pointi);
                self.t = numbering.translation(pointi);
            }
            self.position = points[pointi];
            self.boundary = onBoundary(pointi);
            self.barrier = onBarrier(pointi);
            add(pointi, self);
        }
        ringEnds_[pointi*(nRings_ + 1)] = offsets_[pointi] + 1;

        label levelStart = 0;
        for (label ring = 1; ring <= nRings_; ++ring)
        {
            const label levelEnd = entries.size();
            for (label e = levelStart; e < levelEnd; ++e)
            {
                const ringEntry parent(entries[e]);
                const label nodei = indexNode[parent.index];
                const ringNode& a = nodes[nodei];
                const labelList& indices = neighbourIndices[nodei];

                // Where sheets meet (but at the centre, whose ring 1 is
                // all its neighbours): on only into the sheets of the
                // ring's points that reached it, none if all of those are
                // such points too (a ring along a non-manifold edge)
                label sheets = -1;
                if (e > 0 && parent.barrier)
                {
                    sheets = 0;
                    forAll(a.neighbours, i)
                    {
                        if (reachedFrom(pointi, indices[i], ring - 2))
                        {
                            sheets |= a.neighbours[i].sheets;
                        }
                    }
                    if (!sheets)
                    {
                        continue;
                    }
                }
                const auto onSheets = [&](const label i)
                {
                    return sheets < 0 || (a.neighbours[i].sheets & sheets);
                };

                if (!parent.mapped)
                {
                    // The neighbours as they are, or by their cyclic
                    // transform
                    forAll(a.neighbours, i)
                    {
                        const ringNeighbour& nb = a.neighbours[i];
                        if
                        (
                            !onSheets(i)
                         || known(pointi, indices[i], nb.position, tolerance)
                        )
                        {
                            continue;
                        }
                        ringEntry child;
                        child.index = indices[i];
                        child.boundary = nb.boundary;
                        child.barrier = nb.barrier;
                        child.ring = ring;
                        child.mapped = nb.transformed;
                        child.R = nb.R;
                        child.t = nb.t;
                        child.position = nb.position;
                        add(pointi, child);
                    }
                }

                if (!parent.mapped && a.planes.empty())
                {
                    continue;
                }

                // y = R_a x + c_a maps a's owner's frame to the centre's
                const vector c = parent.position - (parent.R & a.position);

                // Crossing the planes through a: none (unless done above),
                // each, and both
                FixedList<tensor, 4> mirrors;
                mirrors[0] = tensor::I;
                const label nPlanes = min(a.planes.size(), label(2));
                for (label p = 0; p < nPlanes; ++p)
                {
                    mirrors[1 + p] = tensor::I - 2*sqr(a.planes[p]);
                }
                label nMirrors = 1 + nPlanes;
                if (nPlanes == 2)
                {
                    mirrors[nMirrors++] = mirrors[1] & mirrors[2];
                }

                for (label m = parent.mapped ? 0 : 1; m < nMirrors; ++m)
                {
                    // The image z -> M z + (I - M) x_a through a
                    const tensor& M = mirrors[m];
                    forAll(a.neighbours, i)
                    {
                        if (!onSheets(i))
                        {
                            continue;
                        }
                        const ringNeighbour& nb = a.neighbours[i];
                        const point position =
                            m == 0
                          ? (parent.R & nb.position) + c
                          : (
                                parent.R
                              & ((M & nb.position) + ((tensor::I - M) & a.position))
                            )
                          + c;
                        if (known(pointi, indices[i], position, tolerance))
                        {
                            continue;
                        }

                        ringEntry child;
                        child.index = indices[i];
                        child.boundary = nb.boundary;
                        child.barrier = nb.barrier;
                        child.ring = ring;
                        child.mapped = true;
                        child.position = position;
                        child.anchorStart = entryAnchors.size();
                        for (label k = 0; k < parent.nAnchors; ++k)
                        {
                            entryAnchors.append
                            (
                                entryAnchors[parent.anchorStart + k]
                            );
                            entryAnchorTensors.append
                            (
                                entryAnchorTensors[parent.anchorStart + k]
                            );
                        }
                        child.nAnchors = parent.nAnchors;
                        if (m == 0)
                        {
                            child.R = parent.R & nb.R;
                            child.t = (parent.R & nb.t) + parent.t;
                        }
                        else
                        {
                            child.R = parent.R & M & nb.R;
                            child.t = parent.t + (parent.R & M & nb.t);
                            entryAnchors.append(parent.index);
                            entryAnchorTensors.append
                            (
                                parent.R & (tensor::I - M)
                            );
                            ++child.nAnchors;
                        }
                        add(pointi, child);
                    }
                }
            }
            levelStart = levelEnd;
            ringEnds_[pointi*(nRings_ + 1) + ring] =
                offsets_[pointi] + entries.size();
        }

        // Each ring in the order of its entries' positions, not of the
        // walk (which follows the neighbour lists, gathered from the
        // copies of a point in the order of the processors): the same
        // samples in the same order, so the same sums to the last bit,
        // in every decomposition
        order.setSize(entries.size());
        order[0] = 0;
        for (label ring = 1, e0 = 1; ring <= nRings_; ++ring)
        {
            const label e1 = ringEnds_[pointi*(nRings_ + 1) + ring] - offsets_[pointi];
            for (label e = e0; e < e1; ++e)
            {
                order[e] = e;
            }
            std::sort
            (
                order.begin() + e0, order.begin() + e1,
                [&entries](const label a, const label b)
                {
                    return positionBefore
                    (
                        entries[a].position, entries[b].position
                    );
                }
            );
            e0 = e1;
        }

        // Where each entry's position comes from
        for (const label e : order)
        {
            const ringEntry& entry = entries[e];
            boundaryEntries.append(entry.boundary);
            if (e == 0)
            {
                // The point itself, exactly
                sources.append(pointi);
                maps.append(-1);
                continue;
            }

            tensor R(entry.R);
            vector t(entry.t);
            sources.append(sourceOf(entry.index, R, t));
            if (!entry.mapped && R == tensor::I && t == vector::zero)
            {
                maps.append(-1);
                continue;
            }
            for (label k = 0; k < entry.nAnchors; ++k)
            {
                // B x_a = B R_c^T x_c - B R_c^T t_c at a transformed copy
                tensor B(entryAnchorTensors[entry.anchorStart + k]);
                vector shift(Zero);
                anchorSources.append
                (
                    sourceOf(entryAnchors[entry.anchorStart + k], B, shift)
                );
                anchorTensors.append(B);
                t += shift;
            }

            if (!entry.nAnchors && nearIdentity(R, t))
            {
                maps.append(-1);
                continue;
            }
            maps.append(rotations.size());
            rotations.append(R);
            translations.append(t);
            anchorStarts.append(anchorSources.size());
        }
    }
    offsets_[nPoints_] = sources.size();

    sources_.transfer(sources);
    maps_.transfer(maps);
    boundaryEntries_.transfer(boundaryEntries);
    rotations_.transfer(rotations);
    translations_.transfer(translations);
    anchorStarts_.transfer(anchorStarts);
    anchorSources_.transfer(anchorSources);
    anchorTensors_.transfer(anchorTensors);

    // The one exchange of positions: the owners' points to the halos
    nHalo_ = haloIds.size();
    if (Pstream::parRun())
    {
        labelList elements(haloIds);
        List<Map<label>> compactMap;
        haloMap_.reset
        (
            new mapDistributeBase(numbering.ownedIndex(), elements, compactMap)
        );
        haloSlots_.transfer(elements);
    }
    else if (nHalo_)
    {
        FatalErrorInFunction
            << "A serial surface with " << nHalo_ << " halo points"
            << abort(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::surfaceNeighbourhoods::positions
(
    const pointField& points,
    pointField& entryPositions
) const
{
    synchroniser_.countHaloExchange();
    const List<point> halo(haloValues<point>(points));

    entryPositions.setSize(nEntries());
    forAll(sources_, e)
    {
        const point& x = sourcePosition(sources_[e], points, halo);
        const label m = maps_[e];
        if (m < 0)
        {
            entryPositions[e] = x;
            continue;
        }
        point y = (rotations_[m] & x) + translations_[m];
        for (label a = anchorStarts_[m]; a < anchorStarts_[m + 1]; ++a)
        {
            y +=
                anchorTensors_[a]
              & sourcePosition(anchorSources_[a], points, halo);
        }
        entryPositions[e] = y;
    }
}


void Foam::surfaceNeighbourhoods::entryValues
(
    const scalarField& pointValues,
    scalarField& values
) const
{
    synchroniser_.countHaloExchange();
    const List<scalar> halo(haloValues<scalar>(pointValues));

    values.setSize(nEntries());
    forAll(sources_, e)
    {
        const label source = sources_[e];
        values[e] =
            source < nPoints_ ? pointValues[source] : halo[source - nPoints_];
    }
}


void Foam::surfaceNeighbourhoods::addPositionsAdjoint
(
    const vectorField& dCdEntry,
    vectorField& dCdx
) const
{
    synchroniser_.countHaloExchange();

    // The transposes of the maps, onto the local and halo sources
    vectorField dCdSource(nPoints_ + nHalo_, Zero);
    forAll(sources_, e)
    {
        const label m = maps_[e];
        if (m < 0)
        {
            dCdSource[sources_[e]] += dCdEntry[e];
            continue;
        }
        dCdSource[sources_[e]] += rotations_[m].T() & dCdEntry[e];
        for (label a = anchorStarts_[m]; a < anchorStarts_[m + 1]; ++a)
        {
            dCdSource[anchorSources_[a]] += anchorTensors_[a].T() & dCdEntry[e];
        }
    }
    for (label pointi = 0; pointi < nPoints_; ++pointi)
    {
        dCdx[pointi] += dCdSource[pointi];
    }

    if (haloMap_.valid())
    {
        // The reverse of the positions' exchange, summing at the owners
        const mapDistributeBase& map = *haloMap_;
        List<vector> field(map.constructSize(), Zero);
        forAll(haloSlots_, h)
        {
            field[haloSlots_[h]] = dCdSource[nPoints_ + h];
        }
        const labelList& ownedPoints = numbering_.ownedPoints();
        mapDistributeBase::distribute
        (
            Pstream::commsTypes::nonBlocking,
            map.schedule(),
            ownedPoints.size(),
            map.constructMap(),
            map.constructHasFlip(),
            map.subMap(),
            map.subHasFlip(),
            field,
            plusEqOp<vector>(),
            flipOp(),
            vector(Zero)
        );
        forAll(ownedPoints, i)
        {
            dCdx[ownedPoints[i]] += field[i];
        }
    }
}


Foam::tmp<Foam::vectorField> Foam::surfaceNeighbourhoods::positionsAdjoint
(
    const vectorField& dCdEntry
) const
{
    auto tdCdx = tmp<vectorField>::New(nPoints_, Zero);
    addPositionsAdjoint(dCdEntry, tdCdx.ref());
    synchroniser_.sumCopies(tdCdx.ref());
    return tdCdx;
}

// ************************************************************************* //
