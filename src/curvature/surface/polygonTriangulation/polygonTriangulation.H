/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

Class
    Foam::polygonTriangulation

Description
    The weighted triangles of a surface's faces, which every estimator sums
    over, with the virtual centres and the fans some treatments make, and
    the neighbours they add to the points (surfaceTopology holds one, made
    of its conforming faces).

    How a face of n points becomes weighted triangles (entry 'polygons'):
    \table
        Name          | Triangles                                  | n
        validFans     | its fan triangulations, weighted by shape  | > 4
        centroid      | n triangles around a virtual centre point   | > 4
        centroidQuads | as centroid, quadrilaterals too             | > 3
        fanAverage    | average over the n fan triangulations       | > 3
    \endtable
    Triangles are always themselves, and except under centroidQuads a
    quadrilateral is the two-triangulation average of the thesis, ch. 4
    (its four corner triangles, weight 1/2, eqs. 4.2, 4.13, 4.16), so the
    thesis's results stay reproducible.  validFans is the default.

    fanAverage is the thesis's generalisation of ch. 4: for each apex a the
    n-2 triangles (a, a+k, a+k+1), each distinct triangle kept once with
    weight (number of fans containing it)/n.  It folds triangles over a
    non-convex polygon and makes zero-area ones at a hanging node collinear
    with its neighbours, so a flat wall of snappyHexMesh faces gets K != 0.

    validFans keeps the same triangles but weights each fan by its shape
    (triangleGeometry: a fan with a folded or zero-area triangle gets no
    weight, fans without obtuse triangles are preferred; C1 in the
    points).  Every fan with weight is a valid triangulation of the face,
    so a flat wall gives H = K = 0 to round-off, and the triangles have
    only real points, which lie on the wall: on a sphere snapped by
    snappyHexMesh points of polygons are as accurate as points of quads
    (doc/estimators.md).  A face that no point
    of it sees whole has no valid fan: its points are flagged degenerate.
    The diagonals count in the valence, so a hanging node is a regular
    point.  The angles of any fan sum to (n-2) pi, so Gauss-Bonnet is
    kept.  For the sensitivities: the weights depend on the points (C1
    ramps), so the reverse pass has their derivative too, nonzero only
    where a fan is near-degenerate or near-obtuse.

    centroid follows "Polygon Laplacian made simple" (Bunge, Herholz,
    Kazhdan, Botsch, Comput. Graph. Forum 39(2), 2020): a face gets a
    virtual point c = sum_i w_i x_i (here the point average, w_i = 1/n),
    local index nPoints + v, and the n triangles (c, x_i, x_i+1) of
    weight 1, which inherit the face's orientation.  The estimators run
    their per-triangle kernels on the points followed by the virtual ones
    (surfaceTopology::extendPoints) and then eliminate the virtual points
    with the transpose P^T of the prolongation x -> (x, c)
    (surfaceTopology::restrictSums): each face point i gets w_i times what
    the virtual point accumulated.  A star-shaped face seen from c (any
    convex face, a hanging node collinear or not, a mildly dented face)
    then has no folded and no zero-area triangle, a flat wall gives
    H = K = 0 to round-off, and a hanging node is a regular point with a
    full ring (the valence counts each virtual centre as a neighbour).  c
    is linear in the points, so everything stays as smooth in the points
    as the triangle kernels are (the reverse pass is the triangle kernels'
    one on the extended points followed by P^T); the angle defect of the
    centre is taken against 2 pi, so the defects still sum to 2 pi chi
    (Gauss-Bonnet).

    Limits of centroid: a face that is not star-shaped from its point
    average folds a centre triangle, which is not detected; on a curved
    wall the centre lies inside the surface, and the cotangent Laplacian
    sees it, so on the snapped sphere the points of polygons have many
    times the H error of points of quads, if fewer than with fanAverage
    (doc/estimators.md, tests/test_polygons.py).  A
    dented quadrilateral folds one diagonal of the thesis's average under
    every treatment but centroidQuads, which changes the thesis's values
    of every quadrilateral, hence is not the default.

SourceFiles
    polygonTriangulation.C

\*---------------------------------------------------------------------------*/

#ifndef polygonTriangulation_H
#define polygonTriangulation_H

#include "faceList.H"
#include "triFaceList.H"
#include "scalarList.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class polygonTriangulation Declaration
\*---------------------------------------------------------------------------*/

class polygonTriangulation
{
public:

    // Public Data Types

        //- How faces of more than three points become triangles
        enum class polygonTreatment
        {
            centroid,
            centroidQuads,
            fanAverage,
            validFans
        };


private:

    // Private Data

        //- Triangles of all faces, each once (virtual centres included)
        triFaceList triangles_;

        //- Weight of each triangle in its face's average
        scalarList triangleWeights_;

        //- Face of each triangle
        labelList triangleFace_;

        //- Face of each virtual centre point
        labelList virtualFace_;

        //- Weights w_i of the face's points (face order) in each centre
        List<scalarList> virtualWeights_;

        //- Faces whose fans are weighted by their shape (validFans)
        labelList weightedFaces_;

        //- Of each weighted face, its fans' triangles (n fans of n-2)
        List<labelListList> faceFans_;

        //- Neighbours of each point not along an edge: virtual centres,
        //  the diagonals of weighted faces
        labelList extraNeighbours_;

        //- Points of faces with fewer than three distinct points
        labelList degeneratePoints_;


    // Private Member Functions

        //- True if a face of n points gets a virtual centre
        static bool hasCentre(const polygonTreatment polygons, const label n);

        //- Append the distinct fan triangles of face f (facei); the
        //  triangles of each fan (indices into triangles) to fans if given
        static void addFanTriangles
        (
            const face& f,
            const label facei,
            DynamicList<triFace>& triangles,
            DynamicList<scalar>& weights,
            DynamicList<label>& triangleFace,
            DynamicList<label>& degeneratePoints,
            labelListList* fans = nullptr
        );

        //- Append a virtual centre of face f (facei), numbered after the
        //  nPoints points and the centres before it, and its n triangles
        void addCentreTriangles
        (
            const face& f,
            const label facei,
            const label nPoints,
            DynamicList<triFace>& triangles,
            DynamicList<scalar>& weights,
            DynamicList<label>& triangleFace,
            DynamicList<label>& degeneratePoints
        );


public:

    // Constructors

        //- None: no faces
        polygonTriangulation() = default;

        //- The triangles of faces over points 0 .. nPoints-1 by a
        //  treatment of polygons
        polygonTriangulation
        (
            const faceList& faces,
            const label nPoints,
            const polygonTreatment polygons
        );


    // Member Functions

        const triFaceList& triangles() const { return triangles_; }
        const scalarList& triangleWeights() const { return triangleWeights_; }
        const labelList& triangleFace() const { return triangleFace_; }

        const labelList& virtualFace() const { return virtualFace_; }
        const List<scalarList>& virtualWeights() const
        {
            return virtualWeights_;
        }

        const labelList& weightedFaces() const { return weightedFaces_; }
        const List<labelListList>& faceFans() const { return faceFans_; }

        const labelList& extraNeighbours() const
        {
            return extraNeighbours_;
        }

        const labelList& degeneratePoints() const
        {
            return degeneratePoints_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
