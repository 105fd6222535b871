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
    Foam::surfaceTopology

Description
    Connectivity of a surface mesh, built once and kept while the points
    move: the weighted triangles every estimator sums over, the edges with
    the number of faces on each, and the flags that follow from topology
    alone (boundary, non-manifold, isolated, low valence, degenerate faces).

    Polygons enter as the average over all their fan triangulations, the
    generalisation of the two-triangulation averaging of the thesis, ch. 4:
    a face of n points gives, for each apex a, the n-2 triangles
    (a, a+k, a+k+1); each distinct triangle is kept once with weight
    (number of fans containing it)/n.  So a triangle is itself (weight 1),
    a quadrilateral gives its four corner triangles of both diagonals with
    weight 1/2 (eqs. 4.2, 4.13, 4.16), and any sum over the weighted
    triangles is the average of that sum over the fan triangulations.

    Point indices are local (0 .. nPoints-1); faces keep their orientation,
    which the triangles inherit.

SourceFiles
    surfaceTopology.C

\*---------------------------------------------------------------------------*/

#ifndef surfaceTopology_H
#define surfaceTopology_H

#include "faceList.H"
#include "triFaceList.H"
#include "edgeList.H"
#include "scalarList.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class surfaceTopology Declaration
\*---------------------------------------------------------------------------*/

class surfaceTopology
{
    // Private Data

        label nPoints_;

        //- Faces as given (local point indices)
        faceList faces_;

        //- Fan triangles of all faces, each once
        triFaceList triangles_;

        //- Weight of each triangle in its face's fan average
        scalarList triangleWeights_;

        //- Face of each triangle
        labelList triangleFace_;

        //- Edges (undirected, from consecutive face points)
        edgeList edges_;

        //- Number of faces on each edge, as counted here
        labelList edgeFaceCount_;

        //- Number of distinct neighbours of each point
        labelList valence_;

        //- Points of faces with fewer than three distinct points
        labelList degeneratePoints_;

        //- Flags that follow from topology (curvatureFlags bits)
        labelList pointFlags_;

        //- Faces with 3, 4 and more points
        label nTriangleFaces_;
        label nQuadFaces_;
        label nPolygonFaces_;


    // Private Member Functions

        //- Append the distinct fan triangles of a face
        void addFanTriangles
        (
            const label facei,
            DynamicList<triFace>& triangles,
            DynamicList<scalar>& weights,
            DynamicList<label>& triangleFace,
            DynamicList<label>& degeneratePoints
        ) const;

        void countEdges();


public:

    // Constructors

        //- Construct from faces over local points 0 .. nPoints-1
        surfaceTopology(const UList<face>& faces, const label nPoints);


    // Member Functions

        label nPoints() const { return nPoints_; }
        label nFaces() const { return faces_.size(); }
        const faceList& faces() const { return faces_; }

        const triFaceList& triangles() const { return triangles_; }
        const scalarList& triangleWeights() const { return triangleWeights_; }
        const labelList& triangleFace() const { return triangleFace_; }

        const edgeList& edges() const { return edges_; }
        const labelList& edgeFaceCount() const { return edgeFaceCount_; }
        const labelList& valence() const { return valence_; }

        //- Topological flags of each point (curvatureFlags bits)
        const labelList& pointFlags() const { return pointFlags_; }

        label nTriangleFaces() const { return nTriangleFaces_; }
        label nQuadFaces() const { return nQuadFaces_; }
        label nPolygonFaces() const { return nPolygonFaces_; }

        //- Replace the edge face counts and valences by totals over all
        //  processors (an edge on a processor boundary is open locally)
        //  and derive the point flags again
        void setGlobalCounts
        (
            const labelUList& edgeFaceCount,
            const labelUList& valence
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
