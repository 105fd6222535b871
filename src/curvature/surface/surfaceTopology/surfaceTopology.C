/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "surfaceTopology.H"
#include "curvatureFlags.H"
#include "EdgeMap.H"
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

bool Foam::surfaceTopology::hasCentre(const label n) const
{
    switch (polygons_)
    {
        case polygonTreatment::centroid: return n > 4;
        case polygonTreatment::centroidQuads: return n > 3;
        case polygonTreatment::fanAverage: return false;
        case polygonTreatment::validFans: return false;
    }
    return false;
}


void Foam::surfaceTopology::addFanTriangles
(
    const label facei,
    DynamicList<triFace>& triangles,
    DynamicList<scalar>& weights,
    DynamicList<label>& triangleFace,
    DynamicList<label>& degeneratePoints,
    labelListList* fans
) const
{
    const face& f = faces_[facei];
    const label n = f.size();

    if (n == 3 && f[0] != f[1] && f[1] != f[2] && f[0] != f[2])
    {
        // Its only fan: itself
        triangles.append(triFace(f[0], f[1], f[2]));
        weights.append(1);
        triangleFace.append(facei);
        return;
    }

    // Distinct fan triangles of this face, with the number of fans using each
    DynamicList<triFace> fanTriangles(n*(n - 2));
    DynamicList<label> nFans(n*(n - 2));
    const label offset = triangles.size();
    if (fans)
    {
        fans->setSize(n);
    }

    for (label apex = 0; apex < n; ++apex)
    {
        for (label k = 1; k < n - 1; ++k)
        {
            const triFace tri
            (
                f[apex],
                f[(apex + k) % n],
                f[(apex + k + 1) % n]
            );

            if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
            {
                // A repeated point: no triangle, the face is degenerate
                degeneratePoints.append(tri[0]);
                degeneratePoints.append(tri[1]);
                degeneratePoints.append(tri[2]);
                continue;
            }

            label found = -1;
            forAll(fanTriangles, i)
            {
                // Same vertex set; fans of one face share its orientation
                if (triFace::compare(fanTriangles[i], tri) != 0)
                {
                    found = i;
                    break;
                }
            }

            if (found < 0)
            {
                found = fanTriangles.size();
                fanTriangles.append(tri);
                nFans.append(1);
            }
            else
            {
                ++nFans[found];
            }
            if (fans)
            {
                (*fans)[apex].append(offset + found);
            }
        }
    }

    forAll(fanTriangles, i)
    {
        triangles.append(fanTriangles[i]);
        weights.append(scalar(nFans[i])/n);
        triangleFace.append(facei);
    }
}


void Foam::surfaceTopology::addCentreTriangles
(
    const label facei,
    DynamicList<triFace>& triangles,
    DynamicList<scalar>& weights,
    DynamicList<label>& triangleFace,
    DynamicList<label>& degeneratePoints
)
{
    const face& f = faces_[facei];
    const label n = f.size();
    const label centre = nPoints_ + virtualFace_.size();

    // The point average; weights minimising the triangles' squared areas
    // (Bunge et al. 2020) would depend on the positions
    virtualFace_.append(facei);
    virtualWeights_.append(scalarList(n, scalar(1)/n));

    forAll(f, i)
    {
        if (f[i] == f.nextLabel(i))
        {
            // A repeated point: no triangle, the face is degenerate
            degeneratePoints.append(f[i]);
            continue;
        }
        triangles.append(triFace(centre, f[i], f.nextLabel(i)));
        weights.append(1);
        triangleFace.append(facei);
    }
}


void Foam::surfaceTopology::findEdges()
{
    EdgeMap<label> edgeIndex(2*faces_.size());
    DynamicList<edge> edges(2*faces_.size());
    faceEdges_.setSize(faces_.size());

    forAll(faces_, facei)
    {
        const face& f = faces_[facei];
        labelList& sides = faceEdges_[facei];
        sides.setSize(f.size());
        sides = -1;

        forAll(f, i)
        {
            const edge e(f[i], f.nextLabel(i));
            if (e.first() == e.second())
            {
                continue;
            }

            auto iter = edgeIndex.cfind(e);
            if (iter.found())
            {
                sides[i] = *iter;
            }
            else
            {
                sides[i] = edges.size();
                edgeIndex.insert(e, edges.size());
                edges.append(e);
            }
        }
    }

    edges_.transfer(edges);
}


void Foam::surfaceTopology::countEdges()
{
    edgeFaceCount_.setSize(edges_.size());
    edgeFaceCount_ = 0;

    forAll(faceEdges_, facei)
    {
        // A face counts once on an edge even if it runs along it twice
        const labelList& sides = faceEdges_[facei];
        forAll(sides, i)
        {
            const label edgei = sides[i];
            if (edgei >= 0 && !SubList<label>(sides, i).found(edgei))
            {
                ++edgeFaceCount_[edgei];
            }
        }
    }

    valence_ = extraNeighbours_;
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
    faces_(faces),
    nTriangleFaces_(0),
    nQuadFaces_(0),
    nPolygonFaces_(0)
{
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
    faces_(faces),
    edges_(edges),
    faceEdges_(faceEdges),
    nTriangleFaces_(0),
    nQuadFaces_(0),
    nPolygonFaces_(0)
{
    triangulate();
    countEdges();
    setGlobalCounts(edgeFaceCount_, valence_);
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

    DynamicList<triFace> triangles(2*faces_.size());
    DynamicList<scalar> weights(2*faces_.size());
    DynamicList<label> triangleFace(2*faces_.size());
    DynamicList<label> degeneratePoints;
    DynamicList<label> weightedFaces;
    DynamicList<labelListList> faceFans;

    forAll(faces_, facei)
    {
        const label n = faces_[facei].size();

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

        if (n < 3)
        {
            degeneratePoints.append(faces_[facei]);
        }
        else if (hasCentre(n))
        {
            addCentreTriangles
            (
                facei, triangles, weights, triangleFace, degeneratePoints
            );
        }
        else if (polygons_ == polygonTreatment::validFans && n > 4)
        {
            weightedFaces.append(facei);
            faceFans.append(labelListList());
            addFanTriangles
            (
                facei, triangles, weights, triangleFace, degeneratePoints,
                &faceFans.last()
            );
        }
        else
        {
            addFanTriangles
            (
                facei, triangles, weights, triangleFace, degeneratePoints
            );
        }
    }

    triangles_.transfer(triangles);
    triangleWeights_.transfer(weights);
    triangleFace_.transfer(triangleFace);
    degeneratePoints_.transfer(degeneratePoints);

    weightedFaces_.transfer(weightedFaces);
    faceFans_.transfer(faceFans);

    extraNeighbours_.setSize(nPoints_);
    extraNeighbours_ = 0;
    for (const label facei : virtualFace_)
    {
        for (const label pointi : faces_[facei])
        {
            ++extraNeighbours_[pointi];
        }
    }
    for (const label facei : weightedFaces_)
    {
        // The other points of the face but the two along its edges
        for (const label pointi : faces_[facei])
        {
            extraNeighbours_[pointi] += faces_[facei].size() - 3;
        }
    }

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
    forAll(virtualFace_, v)
    {
        for (const label pointi : faces_[virtualFace_[v]])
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
        pointFlags_[e.first()] |= flag;
        pointFlags_[e.second()] |= flag;
    }

    for (const label pointi : degeneratePoints_)
    {
        pointFlags_[pointi] |= curvatureFlags::degenerate;
    }

    // Points of no triangle at all: marked first, cleared where used
    // (in place, no list sized by a label the compiler cannot bound)
    for (label& flag : pointFlags_)
    {
        flag |= curvatureFlags::isolated;
    }
    for (const triFace& tri : triangles_)
    {
        for (const label pointi : tri)
        {
            if (pointi < nPoints_)
            {
                pointFlags_[pointi] &= ~curvatureFlags::isolated;
            }
        }
    }

    forAll(pointFlags_, pointi)
    {
        if
        (
            !(pointFlags_[pointi] & curvatureFlags::isolated)
         && valence_[pointi] <= 3
        )
        {
            pointFlags_[pointi] |= curvatureFlags::lowValence;
        }
    }
}

// ************************************************************************* //
