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


//- An open boundary's point, as the estimators flag it
static bool isOpenBoundary
(
    const surfaceTopology& topology,
    const edgeCompletion& completion,
    const label pointi
)
{
    return bool
    (
        (topology.pointFlags()[pointi] | completion.kind(pointi))
      & curvatureFlags::boundary
    );
}


//- A point where sheets meet (flagged nonManifold: an edge of more than
//  two faces, or faces in more than one fan; the sheets are its faces
//  joined across its edges of two faces).  It is on each of its sheets,
//  so it is an entry of the rings that reach it, but a ring goes on
//  through it only into the sheets it came from, so that every ring, and
//  the fit over it, stays on one sheet
static bool isBarrier(const surfaceTopology& topology, const label pointi)
{
    return bool(topology.pointFlags()[pointi] & curvatureFlags::nonManifold);
}


//- Every point met (the nodes and their neighbours) by a dense index, so
//  that the walk hashes nothing
class ringPointIndex
{
    //- The index of each global number
    Map<label> indexOf_;

    //- The node of each index (-1: not fetched, a neighbour only) and its
    //  global number
    DynamicList<label> nodes_;
    DynamicList<label> globalIds_;

    //- The indices of each node's neighbours
    labelListList neighbours_;

    //- The index of a global number, a new one where it has none yet
    label insert(const label globalId)
    {
        const auto iter = indexOf_.cfind(globalId);
        if (iter.found())
        {
            return *iter;
        }
        indexOf_.insert(globalId, nodes_.size());
        nodes_.append(-1);
        globalIds_.append(globalId);
        return nodes_.size() - 1;
    }

public:

    //- The nodes, and the node of each global number fetched
    ringPointIndex(const UList<ringNode>& nodes, const Map<label>& nodeIndex)
    :
        indexOf_(4*nodes.size()),
        nodes_(nodes.size()),
        globalIds_(nodes.size()),
        neighbours_(nodes.size())
    {
        forAllConstIters(nodeIndex, iter)
        {
            nodes_[insert(iter.key())] = iter.val();
        }
        forAll(nodes, nodei)
        {
            const List<ringNeighbour>& neighbours = nodes[nodei].neighbours;
            labelList& indices = neighbours_[nodei];
            indices.setSize(neighbours.size());
            forAll(neighbours, i)
            {
                indices[i] = insert(neighbours[i].globalId);
            }
        }
    }

    label size() const { return nodes_.size(); }

    label of(const label globalId) const { return indexOf_[globalId]; }

    label node(const label index) const { return nodes_[index]; }

    label globalId(const label index) const { return globalIds_[index]; }

    //- The indices of a node's neighbours, in the order of its list
    const labelList& neighbours(const label nodei) const
    {
        return neighbours_[nodei];
    }
};


//- Where an entry's position comes from: a local point, or a halo point
//  (numbered here as they are first asked for) that the owner sends
class entrySources
{
    const surfacePointNumbering& numbering_;

    const ringPointIndex& index_;

    const label nPoints_;

    //- The local copies of each point held here, the owner's first
    labelListList copies_;

    //- The halo point of each index (-1: none) and the global number of
    //  each halo point
    labelList haloOf_;
    DynamicList<label> haloIds_;

public:

    //- The sources of the points of the index, nPoints of them local
    entrySources
    (
        const surfacePointNumbering& numbering,
        const ringPointIndex& index,
        const label nPoints
    )
    :
        numbering_(numbering),
        index_(index),
        nPoints_(nPoints),
        copies_(index.size()),
        haloOf_(index.size(), -1)
    {
        const labelList& globalIds = numbering.globalIds();
        for (const label pointi : numbering.ownedPoints())
        {
            copies_[index.of(globalIds[pointi])].append(pointi);
        }
        forAll(globalIds, pointi)
        {
            labelList& pointCopies = copies_[index.of(globalIds[pointi])];
            if (!pointCopies.found(pointi))
            {
                pointCopies.append(pointi);
            }
        }
    }

    //- The source of a point's owner-frame position: a local copy in the
    //  owner's frame (the owner, or a copy of it on a processor boundary:
    //  the same position to the bit), else the owner's position brought as
    //  a halo point.  Never a copy across a cyclic: the two sides of a
    //  cyclicAMI seam coincide only to the precision the points were
    //  written with, and which side were local would change the samples
    //  with the decomposition (a fit 8.7e-8 off its serial value on the
    //  6-digit pipeCyclic cut along y).  The map R, t to the source's
    //  frame is therefore left as it is.
    label of(const label index, tensor& R, vector& t)
    {
        for (const label c : copies_[index])
        {
            if (!numbering_.transformed(c))
            {
                return c;
            }
        }
        if (haloOf_[index] < 0)
        {
            haloOf_[index] = haloIds_.size();
            haloIds_.append(index_.globalId(index));
        }
        return nPoints_ + haloOf_[index];
    }

    //- The global numbers of the halo points, in the order of their slots
    const labelUList& haloIds() const { return haloIds_; }
};


//- The walk of the rings of one centre after another: the entries of a
//  centre, ring by ring, each point once per image (those of a point
//  met at this centre, marked by the stamp, chained by entry), and their
//  anchors one after the other
class ringWalker
{
    const UList<ringNode>& nodes_;

    const ringPointIndex& index_;

    const label nRings_;

    //- The local point whose rings are walked, and the distance below
    //  which two images of a point are one
    label centre_;
    scalar tolerance_;

    DynamicList<ringEntry> entries_;
    DynamicList<label> anchors_;
    DynamicList<tensor> anchorTensors_;

    //- The centre at which each index was last met, and its last image
    labelList stamp_;
    labelList lastImage_;

    //- One past the last entry of each ring
    labelList ringEnds_;

    //- The entries in the order of their positions within each ring
    DynamicList<label> order_;


    //- Whether an image of the point at this position is an entry
    bool known(const label index, const point& position) const
    {
        if (stamp_[index] != centre_)
        {
            return false;
        }
        for (label e = lastImage_[index]; e >= 0; e = entries_[e].previousImage)
        {
            // Non-finite positions (a point flagged nonFinite) cannot be
            // told apart: one image, and no comparison that traps
            const scalar distance = mag(entries_[e].position - position);
            if (!std::isfinite(distance) || distance <= tolerance_)
            {
                return true;
            }
        }
        return false;
    }

    //- Whether a point is an entry of ring l at this centre, other than
    //  one where sheets meet: what a ring went on from
    bool reachedFrom(const label index, const label l) const
    {
        if (stamp_[index] != centre_)
        {
            return false;
        }
        for (label e = lastImage_[index]; e >= 0; e = entries_[e].previousImage)
        {
            if (entries_[e].ring == l && (l == 0 || !entries_[e].barrier))
            {
                return true;
            }
        }
        return false;
    }

    //- An entry of the ring for the neighbour nb of a point, at index,
    //  at a position (nb's own or an image's), not yet mapped
    static ringEntry entryOf
    (
        const ringNeighbour& nb,
        const label index,
        const label ring,
        const point& position
    )
    {
        ringEntry entry;
        entry.index = index;
        entry.boundary = nb.boundary;
        entry.barrier = nb.barrier;
        entry.ring = ring;
        entry.position = position;
        return entry;
    }

    void add(ringEntry& entry)
    {
        entry.previousImage =
            stamp_[entry.index] == centre_ ? lastImage_[entry.index] : -1;
        stamp_[entry.index] = centre_;
        lastImage_[entry.index] = entries_.size();
        entries_.append(entry);
    }

    //- The entries of ring l that the neighbours of entry e add
    void addNeighbours(const label e, const label ring)
    {
        const ringEntry parent(entries_[e]);
        const label nodei = index_.node(parent.index);
        const ringNode& a = nodes_[nodei];
        const labelList& indices = index_.neighbours(nodei);

        // Where sheets meet (but at the centre, whose ring 1 is all its
        // neighbours): on only into the sheets of the ring's points that
        // reached it, none if all of those are such points too (a ring
        // along a non-manifold edge)
        label sheets = -1;
        if (e > 0 && parent.barrier)
        {
            sheets = 0;
            forAll(a.neighbours, i)
            {
                if (reachedFrom(indices[i], ring - 2))
                {
                    sheets |= a.neighbours[i].sheets;
                }
            }
            if (!sheets)
            {
                return;
            }
        }
        const auto onSheets = [&](const label i)
        {
            return sheets < 0 || (a.neighbours[i].sheets & sheets);
        };

        if (!parent.mapped)
        {
            // The neighbours as they are, or by their cyclic transform
            forAll(a.neighbours, i)
            {
                const ringNeighbour& nb = a.neighbours[i];
                if (!onSheets(i) || known(indices[i], nb.position))
                {
                    continue;
                }
                ringEntry child(entryOf(nb, indices[i], ring, nb.position));
                child.mapped = nb.transformed;
                child.R = nb.R;
                child.t = nb.t;
                add(child);
            }
        }

        if (!parent.mapped && a.planes.empty())
        {
            return;
        }

        // y = R_a x + c_a maps a's owner's frame to the centre's
        const vector c = parent.position - (parent.R & a.position);

        // Crossing the planes through a: none (unless done above), each,
        // and both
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
                if (known(indices[i], position))
                {
                    continue;
                }

                ringEntry child(entryOf(nb, indices[i], ring, position));
                child.mapped = true;
                child.anchorStart = anchors_.size();
                for (label k = 0; k < parent.nAnchors; ++k)
                {
                    // Copied out first: append may reallocate the list
                    // its argument would refer into
                    const label anchor = anchors_[parent.anchorStart + k];
                    const tensor B(anchorTensors_[parent.anchorStart + k]);
                    anchors_.append(anchor);
                    anchorTensors_.append(B);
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
                    anchors_.append(parent.index);
                    anchorTensors_.append(parent.R & (tensor::I - M));
                    ++child.nAnchors;
                }
                add(child);
            }
        }
    }

    //- Each ring in the order of its entries' positions, not of the walk
    //  (which follows the neighbour lists, gathered from the copies of a
    //  point in the order of the processors): the same samples in the
    //  same order, so the same sums to the last bit, in every
    //  decomposition
    void sortRings()
    {
        order_.setSize(entries_.size());
        order_[0] = 0;
        for (label ring = 1, e0 = 1; ring <= nRings_; ++ring)
        {
            const label e1 = ringEnds_[ring];
            for (label e = e0; e < e1; ++e)
            {
                order_[e] = e;
            }
            std::sort
            (
                order_.begin() + e0, order_.begin() + e1,
                [this](const label a, const label b)
                {
                    return positionBefore
                    (
                        entries_[a].position, entries_[b].position
                    );
                }
            );
            e0 = e1;
        }
    }

public:

    ringWalker
    (
        const UList<ringNode>& nodes,
        const ringPointIndex& index,
        const label nRings
    )
    :
        nodes_(nodes),
        index_(index),
        nRings_(nRings),
        centre_(-1),
        tolerance_(0),
        stamp_(index.size(), -1),
        lastImage_(index.size(), -1),
        ringEnds_(nRings + 1)
    {}

    //- Walk the rings of local point pointi from its own entry, self
    void walk(const label pointi, ringEntry& self)
    {
        centre_ = pointi;
        entries_.clear();
        anchors_.clear();
        anchorTensors_.clear();

        const ringNode& centre = nodes_[index_.node(self.index)];
        scalar scale = 0;
        for (const ringNeighbour& nb : centre.neighbours)
        {
            const scalar distance = mag(nb.position - centre.position);
            if (std::isfinite(distance))
            {
                scale = max(scale, distance);
            }
        }
        tolerance_ = imageTolerance*scale;

        add(self);
        ringEnds_[0] = 1;

        label levelStart = 0;
        for (label ring = 1; ring <= nRings_; ++ring)
        {
            const label levelEnd = entries_.size();
            for (label e = levelStart; e < levelEnd; ++e)
            {
                addNeighbours(e, ring);
            }
            levelStart = levelEnd;
            ringEnds_[ring] = entries_.size();
        }
        sortRings();
    }

    //- The entries of the centre, in the order of the walk
    const UList<ringEntry>& entries() const { return entries_; }

    //- The anchors of the entries (ringEntry::anchorStart, nAnchors)
    const UList<label>& anchors() const { return anchors_; }
    const UList<tensor>& anchorTensors() const { return anchorTensors_; }

    //- One past the last entry of ring l
    label ringEnd(const label ring) const { return ringEnds_[ring]; }

    //- The entries, ring by ring, each ring in the order of its positions
    const UList<label>& order() const { return order_; }
};


//- The local points in the order of a breadth-first walk over the
//  surface's edges, each connected part from its lowest unvisited point,
//  and the mean distance of an edge's two points in it
static labelList breadthFirstOrder
(
    const edgeList& edges,
    const label nPoints,
    scalar& meanSpan
)
{
    labelList offsets(nPoints + 1, Zero);
    for (const edge& e : edges)
    {
        ++offsets[e[0] + 1];
        ++offsets[e[1] + 1];
    }
    for (label pointi = 0; pointi < nPoints; ++pointi)
    {
        offsets[pointi + 1] += offsets[pointi];
    }
    labelList adjacent(offsets[nPoints]);
    labelList next(SubList<label>(offsets, nPoints));
    for (const edge& e : edges)
    {
        adjacent[next[e[0]]++] = e[1];
        adjacent[next[e[1]]++] = e[0];
    }

    labelList order(nPoints);
    boolList visited(nPoints, false);
    label head = 0;
    label tail = 0;
    for (label seed = 0; seed < nPoints; ++seed)
    {
        if (visited[seed])
        {
            continue;
        }
        visited[seed] = true;
        order[tail++] = seed;
        while (head < tail)
        {
            const label pointi = order[head++];
            for (label k = offsets[pointi]; k < offsets[pointi + 1]; ++k)
            {
                const label neighbour = adjacent[k];
                if (!visited[neighbour])
                {
                    visited[neighbour] = true;
                    order[tail++] = neighbour;
                }
            }
        }
    }

    labelList& rank = next;
    forAll(order, i)
    {
        rank[order[i]] = i;
    }
    meanSpan = 0;
    for (const edge& e : edges)
    {
        meanSpan += mag(rank[e[0]] - rank[e[1]]);
    }
    meanSpan /= max(edges.size(), label(1));
    return order;
}


//- The order to walk the local points in: their own, unless a
//  breadth-first walk over the edges keeps neighbours closer together
//  (the smaller mean distance of an edge's two points in the order, the
//  band that bandCompression narrows).  Consecutive centres then share
//  most of their rings, and the walk of one finds the nodes the previous
//  one read still in the cache.  A mesh generator can number points with
//  no locality (gmsh's unstructured tori), where a structured mesh's rows
//  are local already, more so than a breadth-first order.  The rings of a
//  centre do not depend on when it is walked; an empty list is the
//  points' own order.
static labelList walkOrder(const edgeList& edges, const label nPoints)
{
    scalar ownSpan = 0;
    for (const edge& e : edges)
    {
        ownSpan += mag(e[0] - e[1]);
    }
    ownSpan /= max(edges.size(), label(1));

    scalar breadthFirstSpan = 0;
    labelList order(breadthFirstOrder(edges, nPoints, breadthFirstSpan));
    if (breadthFirstSpan < ownSpan)
    {
        return order;
    }
    return labelList();
}


//- The blocks of a list, block i at starts[i] .. starts[i] + sizes[i] - 1,
//  one after the other in the order of i
template<class Type>
static void gatherBlocks
(
    DynamicList<Type>& values,
    const labelUList& starts,
    const labelUList& sizes
)
{
    List<Type> gathered(values.size());
    label k = 0;
    forAll(starts, i)
    {
        for (label j = starts[i]; j < starts[i] + sizes[i]; ++j)
        {
            gathered[k++] = values[j];
        }
    }
    values.clearStorage();
    values.transfer(gathered);
}

} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::surfaceNeighbourhoods::ringOneInOwnerFrames
(
    const surfaceTopology& topology,
    const edgeCompletion& completion,
    const pointField& points,
    List<List<ringNeighbour>>& localNeighbours,
    List<labelList>& localSheetFaces
) const
{
    // The conforming faces: a hanging node is in no ring
    const faceList& faces = topology.conformingFaces();
    const labelList& globalIds = numbering_.globalIds();

    localNeighbours.setSize(nPoints_);
    localSheetFaces.setSize(nPoints_);
    bool anyBarrier = false;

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
        if (isBarrier(topology, a))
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

        const bool aMoved = numbering_.transformed(a);
        List<ringNeighbour>& list = localNeighbours[a];
        list.setSize(neighbours.size());
        forAll(neighbours, i)
        {
            const label b = neighbours[i];
            ringNeighbour& nb = list[i];
            nb.globalId = globalIds[b];
            nb.boundary = isOpenBoundary(topology, completion, b);
            nb.barrier = isBarrier(topology, b);
            nb.position = points[b];
            if (!aMoved && !numbering_.transformed(b))
            {
                continue;
            }

            // From b's owner's frame to the local one, then to a's owner's:
            // x = R_a^T (R_b x_b + t_b - t_a)
            tensor Rb(tensor::I);
            vector tb(Zero);
            if (numbering_.transformed(b))
            {
                Rb = numbering_.rotation(b);
                tb = numbering_.translation(b);
            }
            tensor RaT(tensor::I);
            vector ta(Zero);
            if (aMoved)
            {
                RaT = numbering_.rotation(a).T();
                ta = numbering_.translation(a);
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
    return anyBarrier;
}


Foam::List<Foam::DynamicList<Foam::vector>>
Foam::surfaceNeighbourhoods::mirrorPlanes
(
    const edgeCompletion& completion
) const
{
    List<DynamicList<vector>> planes(nPoints_);
    forAll(completion.mirrorPoints(), i)
    {
        planes[completion.mirrorPoints()[i]].append
        (
            completion.mirrorNormals()[i]
        );
    }
    return planes;
}


Foam::List<Foam::ringNode> Foam::surfaceNeighbourhoods::ownedNodes
(
    const surfaceTopology& topology,
    const edgeCompletion& completion,
    const pointField& points,
    const List<List<ringNeighbour>>& localNeighbours,
    const List<labelList>& localSheetFaces,
    const bool anyBarrier
) const
{
    const labelList& ownedPoints = numbering_.ownedPoints();
    const List<DynamicList<vector>> planes(mirrorPlanes(completion));

    List<ringNode> nodes(ownedPoints.size());
    {
        const List<List<ringNeighbour>> gathered
        (
            numbering_.gatherAtOwners(localNeighbours)
        );
        forAll(nodes, i)
        {
            const label pointi = ownedPoints[i];
            ringNode& node = nodes[i];
            node.position = points[pointi];
            node.planes = planes[pointi];
            node.neighbours = distinctNeighbours(gathered[i], node.position);
        }
    }
    if (returnReduce(anyBarrier, orOp<bool>()))
    {
        const labelList& globalIds = numbering_.globalIds();
        const List<labelList> sheetFaces
        (
            numbering_.gatherAtOwners(localSheetFaces)
        );
        forAll(nodes, i)
        {
            if (isBarrier(topology, ownedPoints[i]))
            {
                setSheets
                (
                    globalIds[ownedPoints[i]], sheetFaces[i],
                    nodes[i].neighbours
                );
            }
        }
    }
    return nodes;
}


void Foam::surfaceNeighbourhoods::fetchNodes
(
    DynamicList<ringNode>& nodes,
    Map<label>& nodeIndex
) const
{
    // The owned ones first, in their order: the owners' answers
    const label nOwned = nodes.size();
    for (label i = 0; i < nOwned; ++i)
    {
        nodeIndex.insert(numbering_.ownedIndex().toGlobal(i), i);
    }

    labelHashSet seen(4*nPoints_);
    DynamicList<label> frontier(nPoints_);
    for (const label globalId : numbering_.globalIds())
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
            numbering_.fetchFromOwners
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


void Foam::surfaceNeighbourhoods::walkRings
(
    const surfaceTopology& topology,
    const edgeCompletion& completion,
    const pointField& points,
    const UList<ringNode>& nodes,
    const ringPointIndex& index,
    entrySources& positionSources
)
{
    const labelList& globalIds = numbering_.globalIds();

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

    // Walked in walkOrder, the entries stored in it, then gathered in the
    // order of the points
    const labelList order(walkOrder(topology.edges(), nPoints_));
    labelList walkStarts(nPoints_);
    ringWalker walker(nodes, index, nRings_);
    for (label walked = 0; walked < nPoints_; ++walked)
    {
        const label pointi = order.empty() ? walked : order[walked];
        walkStarts[pointi] = sources.size();

        ringEntry self;
        self.index = index.of(globalIds[pointi]);
        if (numbering_.transformed(pointi))
        {
            self.mapped = true;
            self.R = numbering_.rotation(pointi);
            self.t = numbering_.translation(pointi);
        }
        self.position = points[pointi];
        self.boundary = isOpenBoundary(topology, completion, pointi);
        self.barrier = isBarrier(topology, pointi);
        walker.walk(pointi, self);
        for (label ring = 0; ring <= nRings_; ++ring)
        {
            ringEnds_[pointi*(nRings_ + 1) + ring] =
                walkStarts[pointi] + walker.ringEnd(ring);
        }

        // Where each entry's position comes from
        const UList<ringEntry>& entries = walker.entries();
        for (const label e : walker.order())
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
            sources.append(positionSources.of(entry.index, R, t));
            if (!entry.mapped && R == tensor::I && t == vector::zero)
            {
                maps.append(-1);
                continue;
            }
            for (label k = 0; k < entry.nAnchors; ++k)
            {
                // B x_a = B R_c^T x_c - B R_c^T t_c at a transformed copy
                tensor B(walker.anchorTensors()[entry.anchorStart + k]);
                vector shift(Zero);
                anchorSources.append
                (
                    positionSources.of
                    (
                        walker.anchors()[entry.anchorStart + k], B, shift
                    )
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
    labelList sizes(nPoints_);
    label start = 0;
    for (label pointi = 0; pointi < nPoints_; ++pointi)
    {
        sizes[pointi] =
            ringEnds_[pointi*(nRings_ + 1) + nRings_] - walkStarts[pointi];
        offsets_[pointi] = start;
        for (label ring = 0; ring <= nRings_; ++ring)
        {
            ringEnds_[pointi*(nRings_ + 1) + ring] +=
                start - walkStarts[pointi];
        }
        start += sizes[pointi];
    }
    offsets_[nPoints_] = start;
    if (order.size())
    {
        gatherBlocks(sources, walkStarts, sizes);
        gatherBlocks(maps, walkStarts, sizes);
        gatherBlocks(boundaryEntries, walkStarts, sizes);
    }

    sources_.transfer(sources);
    maps_.transfer(maps);
    boundaryEntries_.transfer(boundaryEntries);
    rotations_.transfer(rotations);
    translations_.transfer(translations);
    anchorStarts_.transfer(anchorStarts);
    anchorSources_.transfer(anchorSources);
    anchorTensors_.transfer(anchorTensors);
}


void Foam::surfaceNeighbourhoods::buildHaloMap(const labelUList& haloIds)
{
    nHalo_ = haloIds.size();
    if (Pstream::parRun())
    {
        labelList elements(haloIds);
        List<Map<label>> compactMap;
        haloMap_.reset
        (
            new mapDistributeBase(numbering_.ownedIndex(), elements, compactMap)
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

    // Each owner's knowledge of its points, from all their copies
    DynamicList<ringNode> nodes;
    {
        List<List<ringNeighbour>> localNeighbours;
        List<labelList> localSheetFaces;
        const bool anyBarrier = ringOneInOwnerFrames
        (
            topology, completion, points, localNeighbours, localSheetFaces
        );
        nodes = ownedNodes
        (
            topology, completion, points, localNeighbours, localSheetFaces,
            anyBarrier
        );
    }

    // The nodes of every point within nRings - 1 rings of a local point
    Map<label> nodeIndex(4*nPoints_);
    fetchNodes(nodes, nodeIndex);

    // Every point met by a dense index, the local points or halo points
    // the entries' positions will come from, and the walk of the rings
    const ringPointIndex index(nodes, nodeIndex);
    entrySources positionSources(numbering, index, nPoints_);
    walkRings(topology, completion, points, nodes, index, positionSources);

    buildHaloMap(positionSources.haloIds());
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
