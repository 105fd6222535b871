/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "polygonTriangulation.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::polygonTriangulation::hasCentre
(
    const polygonTreatment polygons,
    const label n
)
{
    switch (polygons)
    {
        case polygonTreatment::centroid: return n > 4;
        case polygonTreatment::centroidQuads: return n > 3;
        case polygonTreatment::fanAverage: return false;
        case polygonTreatment::validFans: return false;
    }
    return false;
}


void Foam::polygonTriangulation::addFanTriangles
(
    const face& f,
    const label facei,
    DynamicList<triFace>& triangles,
    DynamicList<scalar>& weights,
    DynamicList<label>& triangleFace,
    DynamicList<label>& degeneratePoints,
    labelListList* fans
)
{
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


void Foam::polygonTriangulation::addCentreTriangles
(
    const face& f,
    const label facei,
    const label nPoints,
    DynamicList<triFace>& triangles,
    DynamicList<scalar>& weights,
    DynamicList<label>& triangleFace,
    DynamicList<label>& degeneratePoints
)
{
    const label n = f.size();
    const label centre = nPoints + virtualFace_.size();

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


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::polygonTriangulation::polygonTriangulation
(
    const faceList& faces,
    const label nPoints,
    const polygonTreatment polygons
)
{
    DynamicList<triFace> triangles(2*faces.size());
    DynamicList<scalar> weights(2*faces.size());
    DynamicList<label> triangleFace(2*faces.size());
    DynamicList<label> degeneratePoints;
    DynamicList<label> weightedFaces;
    DynamicList<labelListList> faceFans;

    forAll(faces, facei)
    {
        const label n = faces[facei].size();

        if (n < 3)
        {
            degeneratePoints.append(faces[facei]);
        }
        else if (hasCentre(polygons, n))
        {
            addCentreTriangles
            (
                faces[facei], facei, nPoints, triangles, weights,
                triangleFace, degeneratePoints
            );
        }
        else if (polygons == polygonTreatment::validFans && n > 4)
        {
            weightedFaces.append(facei);
            faceFans.append(labelListList());
            addFanTriangles
            (
                faces[facei], facei, triangles, weights, triangleFace,
                degeneratePoints, &faceFans.last()
            );
        }
        else
        {
            addFanTriangles
            (
                faces[facei], facei, triangles, weights, triangleFace,
                degeneratePoints
            );
        }
    }

    triangles_.transfer(triangles);
    triangleWeights_.transfer(weights);
    triangleFace_.transfer(triangleFace);
    degeneratePoints_.transfer(degeneratePoints);

    weightedFaces_.transfer(weightedFaces);
    faceFans_.transfer(faceFans);

    extraNeighbours_.setSize(nPoints);
    extraNeighbours_ = 0;
    for (const label facei : virtualFace_)
    {
        for (const label pointi : faces[facei])
        {
            ++extraNeighbours_[pointi];
        }
    }
    for (const label facei : weightedFaces_)
    {
        // The other points of the face but the two along its edges
        for (const label pointi : faces[facei])
        {
            extraNeighbours_[pointi] += faces[facei].size() - 3;
        }
    }
}


// ************************************************************************* //
