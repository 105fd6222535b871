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

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::surfaceTopology::addFanTriangles
(
    const label facei,
    DynamicList<triFace>& triangles,
    DynamicList<scalar>& weights,
    DynamicList<label>& triangleFace,
    DynamicList<label>& degeneratePoints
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
                fanTriangles.append(tri);
                nFans.append(1);
            }
            else
            {
                ++nFans[found];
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


void Foam::surfaceTopology::countEdges()
{
    EdgeMap<label> edgeIndex(2*faces_.size());
    DynamicList<edge> edges(2*faces_.size());
    DynamicList<label> counts(2*faces_.size());

    for (const face& f : faces_)
    {
        // A face counts once on an edge even if it runs along it twice
        DynamicList<label> seen(f.size());

        forAll(f, i)
        {
            const edge e(f[i], f.nextLabel(i));
            if (e.first() == e.second())
            {
                continue;
            }

            auto iter = edgeIndex.cfind(e);
            label edgei;
            if (iter.found())
            {
                edgei = *iter;
            }
            else
            {
                edgei = edges.size();
                edgeIndex.insert(e, edgei);
                edges.append(e);
                counts.append(0);
            }

            if (!seen.found(edgei))
            {
                seen.append(edgei);
                ++counts[edgei];
            }
        }
    }

    edges_.transfer(edges);
    edgeFaceCount_.transfer(counts);

    valence_.setSize(nPoints_);
    valence_ = 0;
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
    const label nPoints
)
:
    nPoints_(nPoints),
    faces_(faces),
    nTriangleFaces_(0),
    nQuadFaces_(0),
    nPolygonFaces_(0)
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
            continue;
        }
        addFanTriangles
        (
            facei, triangles, weights, triangleFace, degeneratePoints
        );
    }

    triangles_.transfer(triangles);
    triangleWeights_.transfer(weights);
    triangleFace_.transfer(triangleFace);
    degeneratePoints_.transfer(degeneratePoints);

    countEdges();
    setGlobalCounts(edgeFaceCount_, valence_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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

    // Points of no triangle at all
    boolList used(nPoints_, false);
    for (const triFace& tri : triangles_)
    {
        used[tri[0]] = used[tri[1]] = used[tri[2]] = true;
    }

    forAll(pointFlags_, pointi)
    {
        if (!used[pointi])
        {
            pointFlags_[pointi] |= curvatureFlags::isolated;
        }
        else if (valence_[pointi] <= 3)
        {
            pointFlags_[pointi] |= curvatureFlags::lowValence;
        }
    }
}

// ************************************************************************* //
