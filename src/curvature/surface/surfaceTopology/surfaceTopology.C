/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "surfaceTopology.H"
#include "curvatureFlags.H"
#include "SubList.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::surfaceTopology::polygonTreatment>
Foam::surfaceTopology::polygonTreatmentNames
({
    { polygonTreatment::centroid, "centroid" },
    { polygonTreatment::centroidQuads, "centroidQuads" },
    { polygonTreatment::fanAverage, "fanAverage" },
    { polygonTreatment::validFans, "validFans" },
});


constexpr Foam::surfaceTopology::polygonTreatment
Foam::surfaceTopology::defaultPolygons;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::surfaceTopology::findEdges()
{
    // Each side (a, b), a != b, filed under its smaller point (compressed
    // rows: no hashing, no allocation per edge), then numbered in the order
    // of that point and, within it, of the side's first appearance
    labelList nSides(nPoints_ + 1, Zero);
    for (const face& f : faces_)
    {
        forAll(f, i)
        {
            const label a = f[i];
            const label b = f.nextLabel(i);
            if (a != b)
            {
                ++nSides[min(a, b) + 1];
            }
        }
    }
    for (label pointi = 0; pointi < nPoints_; ++pointi)
    {
        nSides[pointi + 1] += nSides[pointi];
    }
    labelList otherPoint(nSides[nPoints_]);
    labelList sideOf(nSides[nPoints_]);
    labelList fill(SubList<label>(nSides, nPoints_));

    // One block for all faces' edges (a list per face would cost a heap
    // block each, 28 bytes a triangle where the labels are 12)
    {
        labelList faceSizes(faces_.size());
        forAll(faces_, facei)
        {
            faceSizes[facei] = faces_[facei].size();
        }
        CompactListList<label> sized(faceSizes, label(-1));
        faceEdges_.transfer(sized);
    }
    label nAllSides = 0;
    forAll(faces_, facei)
    {
        const face& f = faces_[facei];
        forAll(f, i)
        {
            const label a = f[i];
            const label b = f.nextLabel(i);
            if (a != b)
            {
                const label slot = fill[min(a, b)]++;
                otherPoint[slot] = max(a, b);
                sideOf[slot] = nAllSides + i;
            }
        }
        nAllSides += f.size();
    }

    // The edge of every side, by its global side index
    labelList sideEdge(nAllSides, -1);
    DynamicList<edge> edges(nSides[nPoints_]/2 + 1);
    for (label a = 0; a < nPoints_; ++a)
    {
        for (label s = nSides[a]; s < nSides[a + 1]; ++s)
        {
            label edgei = -1;
            for (label t = nSides[a]; t < s; ++t)
            {
                if (otherPoint[t] == otherPoint[s])
                {
                    edgei = sideEdge[sideOf[t]];
                    break;
                }
            }
            if (edgei < 0)
            {
                edgei = edges.size();
                edges.append(edge(a, otherPoint[s]));
            }
            sideEdge[sideOf[s]] = edgei;
        }
    }

    nAllSides = 0;
    forAll(faces_, facei)
    {
        labelUList sides = faceEdges_[facei];
        forAll(sides, i)
        {
            sides[i] = sideEdge[nAllSides + i];
        }
        nAllSides += sides.size();
    }
    edges_.transfer(edges);
}


void Foam::surfaceTopology::countEdges()
{
    edgeFaceCount_.setSize(edges_.size());
    edgeFaceCount_ = 0;
    edgeDirectionSum_.setSize(edges_.size());
    edgeDirectionSum_ = 0;

    forAll(faceEdges_, facei)
    {
        // A face counts once on an edge even if it runs along it twice
        const face& f = faces_[facei];
        const labelUList sides = faceEdges_[facei];
        forAll(sides, i)
        {
            const label edgei = sides[i];
            if (edgei >= 0 && !SubList<label>(sides, i).found(edgei))
            {
                ++edgeFaceCount_[edgei];
                edgeDirectionSum_[edgei] +=
                    (f[i] == edges_[edgei].first()) ? 1 : -1;
            }
        }
    }

    valence_ = extraNeighbours();
    for (const edge& e : edges_)
    {
        ++valence_[e.first()];
        ++valence_[e.second()];
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::surfaceTopology::surfaceTopology
(
    const UList<face>& faces,
    const label nPoints,
    const polygonTreatment polygons
)
:
    polygons_(polygons),
    nPoints_(nPoints),
    nTriangleFaces_(0),
    nQuadFaces_(0),
    nPolygonFaces_(0)
{
    storeFaces(faces);
    triangulate();
    findEdges();
    countEdges();
    setGlobalCounts(edgeFaceCount_, valence_);
}


Foam::surfaceTopology::surfaceTopology
(
    const UList<face>& faces,
    const label nPoints,
    const edgeList& edges,
    const labelListList& faceEdges,
    const polygonTreatment polygons
)
:
    polygons_(polygons),
    nPoints_(nPoints),
    edges_(edges),
    faceEdges_(faceEdges),
    nTriangleFaces_(0),
    nQuadFaces_(0),
    nPolygonFaces_(0)
{
    storeFaces(faces);
    triangulate();
    countEdges();
    setGlobalCounts(edgeFaceCount_, valence_);
}


Foam::surfaceTopology::~surfaceTopology()
{
    // Each face's storage is faceLabels_'s: none of the faces frees any
    for (face& f : faces_)
    {
        static_cast<UList<label>&>(f).shallowCopy(UList<label>());
    }
}


void Foam::surfaceTopology::storeFaces(const UList<face>& faces)
{
    label nLabels = 0;
    for (const face& f : faces)
    {
        nLabels += f.size();
    }
    faceLabels_.setSize(nLabels);
    faces_.setSize(faces.size());
    label start = 0;
    forAll(faces, facei)
    {
        const face& f = faces[facei];
        SubList<label> labels(faceLabels_, f.size(), start);
        labels = f;
        // (List hides shallowCopy: a List owns its storage, which these
        // views do not; the destructor lets go of them)
        static_cast<UList<label>&>(faces_[facei]).shallowCopy(labels);
        start += f.size();
    }
}


void Foam::surfaceTopology::triangulate()
{
    for (const face& f : faces_)
    {
        for (const label pointi : f)
        {
            if (pointi < 0 || pointi >= nPoints_)
            {
                FatalErrorInFunction
                    << "Face " << f << " refers to point " << pointi
                    << " outside the range 0.." << nPoints_ - 1
                    << exit(FatalError);
            }
        }
    }

    // The faces as given are counted; the estimators' triangles are those
    // of the conforming faces (the faces themselves without hanging nodes)
    nTriangleFaces_ = nQuadFaces_ = nPolygonFaces_ = 0;
    for (const face& f : faces_)
    {
        const label n = f.size();
        if (n == 3)
        {
            ++nTriangleFaces_;
        }
        else if (n == 4)
        {
            ++nQuadFaces_;
        }
        else
        {
            ++nPolygonFaces_;
        }
    }

    triangulation_ = polygonTriangulation
    (
        conformingFaces(), nPoints_, polygons_
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::surfaceTopology::extendPoints
(
    const pointField& points,
    pointField& extended
) const
{
    prolong(points, extended);
}


void Foam::surfaceTopology::restrictFlags(labelList& flags) const
{
    const labelList& virtualFaces = virtualFace();
    forAll(virtualFaces, v)
    {
        for (const label pointi : conformingFaces()[virtualFaces[v]])
        {
            flags[pointi] |= flags[nPoints_ + v];
        }
    }
    flags.setSize(nPoints_);
}


void Foam::surfaceTopology::setGlobalCounts
(
    const labelUList& edgeFaceCount,
    const labelUList& valence
)
{
    if (&edgeFaceCount != &edgeFaceCount_)
    {
        edgeFaceCount_ = edgeFaceCount;
    }
    if (&valence != &valence_)
    {
        valence_ = valence;
    }
    deriveFlags();
}


Foam::label Foam::surfaceTopology::nFans
(
    const UList<labelPair>& corners,
    DynamicList<label>& neighbours,
    DynamicList<label>& parent
)
{
    // Union-find over the neighbours (any labels), each corner joining its
    // two; a point has few neighbours, so they are found by a linear
    // search rather than hashed
    neighbours.clear();
    parent.clear();
    const auto nodeOf = [&](const label neighbour)
    {
        label i = neighbours.find(neighbour);
        if (i < 0)
        {
            i = neighbours.size();
            neighbours.append(neighbour);
            parent.append(i);
        }
        return i;
    };
    const auto root = [&](label i)
    {
        while (parent[i] != i)
        {
            i = parent[i] = parent[parent[i]];
        }
        return i;
    };

    label nJoined = 0;
    for (const labelPair& corner : corners)
    {
        const label a = root(nodeOf(corner.first()));
        const label b = root(nodeOf(corner.second()));
        if (a != b)
        {
            parent[max(a, b)] = min(a, b);
            ++nJoined;
        }
    }
    return neighbours.size() - nJoined;
}


void Foam::surfaceTopology::pointLinks
(
    labelList& starts,
    List<labelPair>& corners
) const
{
    starts.setSize(nPoints_ + 1);
    starts = 0;
    for (const face& f : faces_)
    {
        forAll(f, i)
        {
            if (f.prevLabel(i) != f[i] && f.nextLabel(i) != f[i])
            {
                ++starts[f[i] + 1];
            }
        }
    }
    for (label pointi = 0; pointi < nPoints_; ++pointi)
    {
        starts[pointi + 1] += starts[pointi];
    }
    corners.setSize(starts.last());
    labelList next(SubList<label>(starts, nPoints_));
    for (const face& f : faces_)
    {
        forAll(f, i)
        {
            const label prev = f.prevLabel(i);
            const label after = f.nextLabel(i);
            if (prev != f[i] && after != f[i])
            {
                corners[next[f[i]]++] = labelPair(prev, after);
            }
        }
    }
}


Foam::label Foam::surfaceTopology::nFans(const UList<labelPair>& link)
{
    DynamicList<label> neighbours(2*link.size());
    DynamicList<label> parent(2*link.size());
    return nFans(link, neighbours, parent);
}


Foam::labelList Foam::surfaceTopology::setHangingNodes
(
    const hangingNodes& nodes
)
{
    const labelList extraBefore(extraNeighbours());
    if (!nodes.empty() || !hangingNodes_.empty())
    {
        hangingNodes_ = nodes;
        triangulate();
    }

    // The valences change only by the diagonals of the conforming faces
    // (extraNeighbours); the edge counts, totals over processors where
    // they were set so, are those of the faces as given (a hanging node
    // stays a neighbour along its edges in the count of lowValence)
    labelList change(extraNeighbours());
    forAll(change, pointi)
    {
        change[pointi] -= extraBefore[pointi];
    }
    return change;
}


void Foam::surfaceTopology::addValence(const labelUList& change)
{
    forAll(valence_, pointi)
    {
        valence_[pointi] += change[pointi];
    }
    deriveFlags();
}


void Foam::surfaceTopology::setMultipleFans(const boolUList& multipleFans)
{
    multipleFans_ = multipleFans;
    forAll(multipleFans_, pointi)
    {
        if (multipleFans_[pointi])
        {
            pointFlags_[pointi] |= curvatureFlags::nonManifold;
        }
    }

    // A hanging node is in no triangle by design: it is not isolated
    for (const label pointi : hangingNodes_.nodes())
    {
        pointFlags_[pointi] &= ~curvatureFlags::isolated;
        pointFlags_[pointi] |= curvatureFlags::hangingNode;
    }
}


void Foam::surfaceTopology::deriveFlags()
{
    pointFlags_.setSize(nPoints_);
    pointFlags_ = 0;

    forAll(edges_, edgei)
    {
        const edge& e = edges_[edgei];
        label flag = 0;
        if (edgeFaceCount_[edgei] == 1)
        {
            flag = curvatureFlags::boundary;
        }
        else if (edgeFaceCount_[edgei] > 2)
        {
            flag = curvatureFlags::nonManifold;
        }
        else if (misoriented(edgei))
        {
            flag = curvatureFlags::misoriented;
        }
        pointFlags_[e.first()] |= flag;
        pointFlags_[e.second()] |= flag;
    }

    for (const label pointi : triangulation_.degeneratePoints())
    {
        pointFlags_[pointi] |= curvatureFlags::degenerate;
    }

    // Points of no triangle at all: marked first, cleared where used
    // (in place, no list sized by a label the compiler cannot bound)
    for (label& flag : pointFlags_)
    {
        flag |= curvatureFlags::isolated;
    }
    for (const triFace& tri : triangles())
    {
        for (const label pointi : tri)
        {
            if (pointi < nPoints_)
            {
                pointFlags_[pointi] &= ~curvatureFlags::isolated;
            }
        }
    }

    forAll(multipleFans_, pointi)
    {
        if (multipleFans_[pointi])
        {
            pointFlags_[pointi] |= curvatureFlags::nonManifold;
        }
    }

    // A hanging node is in no triangle by design: it is not isolated
    for (const label pointi : hangingNodes_.nodes())
    {
        pointFlags_[pointi] &= ~curvatureFlags::isolated;
        pointFlags_[pointi] |= curvatureFlags::hangingNode;
    }

    forAll(pointFlags_, pointi)
    {
        if
        (
            !(pointFlags_[pointi] & (curvatureFlags::isolated | curvatureFlags::hangingNode))
         && valence_[pointi] <= 3
        )
        {
            pointFlags_[pointi] |= curvatureFlags::lowValence;
        }
    }
}

// ************************************************************************* //
