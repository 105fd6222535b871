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

    How a face of n points becomes weighted triangles (entry 'polygons':
    validFans, centroid, centroidQuads, fanAverage) is polygonTriangulation's;
    the virtual centres of centroid and centroidQuads follow the points
    through the prolongation extendPoints() and its transpose
    restrictSums().

    Collinear hanging nodes (T-junctions; hangingNodes, set by the
    surface that has the points: setHangingNodes) are not vertices of the
    wall's shape: the triangles, the virtual centres and the weighted fans
    are made of the conforming faces (conformingFaces(): the coarse face
    without the node, its fine faces merged), so no estimator sees a node
    as a sample.  faces(), edges() and the edge counts stay those of the
    faces as given (face values, features and boundary edges are of the
    real faces); a node is flagged hangingNode, not isolated.

    Point indices are local (0 .. nPoints-1, virtual points after them);
    faces keep their orientation, which the triangles inherit.  Where two
    neighbouring faces disagree (an edge both run along in the same
    direction: a flipped face in a surface file) the edge's points are
    flagged misoriented (surfaceOrientation orients a surface).

Usage
    \verbatim
    polygons    validFans;  // or centroid, centroidQuads, fanAverage
    \endverbatim

SourceFiles
    surfaceTopology.C
    surfaceTopologyTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef surfaceTopology_H
#define surfaceTopology_H

#include "faceList.H"
#include "CompactListList.H"
#include "polygonTriangulation.H"
#include "edgeList.H"
#include "scalarList.H"
#include "DynamicList.H"
#include "pointField.H"
#include "Enum.H"
#include "labelPair.H"
#include "boolList.H"
#include "hangingNodes.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class surfaceTopology Declaration
\*---------------------------------------------------------------------------*/

class surfaceTopology
{
public:

    // Public Data Types

        //- How faces of more than three points become triangles
        typedef polygonTriangulation::polygonTreatment polygonTreatment;

        static const Enum<polygonTreatment> polygonTreatmentNames;

        //- The treatment without a 'polygons' entry
        static constexpr polygonTreatment defaultPolygons =
            polygonTreatment::validFans;


private:

    // Private Data

        polygonTreatment polygons_;

        label nPoints_;

        //- The labels of every face, one after the other
        labelList faceLabels_;

        //- Faces as given (local point indices), each a view of its part
        //  of faceLabels_: the faces' loops read one block, where faces
        //  of their own would lie wherever the heap had room (an OpenFOAM
        //  run that has read its mesh has small free blocks all over it,
        //  and every pass over scattered faces is slower:
        //  doc/performance.md)
        faceList faces_;

        //- The collinear hanging nodes and the conforming faces, which
        //  the triangles are made of (none: the faces as given)
        hangingNodes hangingNodes_;

        //- The weighted triangles of the conforming faces, their virtual
        //  centres and fans
        polygonTriangulation triangulation_;

        //- Edges (undirected, from consecutive face points)
        edgeList edges_;

        //- Number of faces on each edge, as counted here
        labelList edgeFaceCount_;

        //- Of each edge, the sum over its faces here of +1 where a face
        //  runs along it from first() to second(), -1 the other way: 0 on
        //  an edge of two consistently oriented faces, +-2 where they run
        //  the same way (a flipped face)
        labelList edgeDirectionSum_;

        //- Of each face, the edge of each side (point i to i+1; -1 where
        //  the two points are the same)
        CompactListList<label> faceEdges_;

        //- Number of distinct neighbours of each point, centres included
        labelList valence_;

        //- Points whose faces form more than one fan, over all
        //  processors (setMultipleFans; empty: none known)
        boolList multipleFans_;

        //- Flags that follow from topology (curvatureFlags bits)
        labelList pointFlags_;

        //- Faces with 3, 4 and more points
        label nTriangleFaces_;
        label nQuadFaces_;
        label nPolygonFaces_;


    // Private Member Functions

        //- Copy the faces into faceLabels_ and make faces_ view them
        void storeFaces(const UList<face>& faces);

        //- Check and count the faces, and triangulate the conforming ones
        void triangulate();

        //- The edges and faceEdges from the faces (a side whose two
        //  points are the same has no edge)
        void findEdges();

        //- The faces on each edge, their directions along it and the
        //  valences, as counted here
        void countEdges();

        //- The point flags from the edge face counts, the valences, the
        //  degenerate faces and the points of several fans
        void deriveFlags();


public:

    // Constructors

        //- Construct from faces over local points 0 .. nPoints-1
        surfaceTopology
        (
            const UList<face>& faces,
            const label nPoints,
            const polygonTreatment polygons = defaultPolygons
        );

        //- The same with the edges and faceEdges (the edge of side i of
        //  each face, from point i to i+1) given, as a PrimitivePatch has
        //  them
        surfaceTopology
        (
            const UList<face>& faces,
            const label nPoints,
            const edgeList& edges,
            const labelListList& faceEdges,
            const polygonTreatment polygons = defaultPolygons
        );

        //- Not copyable: faces_ views faceLabels_
        surfaceTopology(const surfaceTopology&) = delete;
        void operator=(const surfaceTopology&) = delete;


    //- Destructor: the views let go before faceLabels_ is freed
    ~surfaceTopology();


    // Member Functions

        polygonTreatment polygons() const { return polygons_; }
        label nPoints() const { return nPoints_; }
        label nFaces() const { return faces_.size(); }
        const faceList& faces() const { return faces_; }

        //- The faces every estimator sums over: the faces as given, but
        //  where there are collinear hanging nodes (setHangingNodes) the
        //  conforming faces they refine (fewer faces, none with a node)
        const faceList& conformingFaces() const
        {
            return
                hangingNodes_.empty()
              ? faces_ : hangingNodes_.conformingFaces();
        }

        //- The collinear hanging nodes (setHangingNodes; none by default)
        const hangingNodes& hanging() const { return hangingNodes_; }

        //- Number of virtual centre points
        label nVirtualPoints() const { return virtualFace().size(); }

        //- The points followed by the virtual ones, the index range of
        //  the triangles
        label nExtendedPoints() const { return nPoints_ + nVirtualPoints(); }

        //- The conforming face and the weights of each virtual centre
        const labelList& virtualFace() const
        {
            return triangulation_.virtualFace();
        }
        const List<scalarList>& virtualWeights() const
        {
            return triangulation_.virtualWeights();
        }

        //- The triangles of the conforming faces, their weights and faces
        const triFaceList& triangles() const
        {
            return triangulation_.triangles();
        }
        const scalarList& triangleWeights() const
        {
            return triangulation_.triangleWeights();
        }
        const labelList& triangleFace() const
        {
            return triangulation_.triangleFace();
        }

        const edgeList& edges() const { return edges_; }
        const labelList& edgeFaceCount() const { return edgeFaceCount_; }
        const CompactListList<label>& faceEdges() const
        {
            return faceEdges_;
        }
        const labelList& valence() const { return valence_; }

        //- True for an edge of two faces that run along it in the same
        //  direction: the orientation flips there (its points are flagged
        //  misoriented).  Judged from the faces a processor holds: the
        //  faces of patches are oriented out of the mesh, so this happens
        //  in surface files.
        bool misoriented(const label edgei) const
        {
            // Both faces here: an edge on a processor boundary (one face
            // here) is not judged
            return
                edgeFaceCount_[edgei] == 2
             && mag(edgeDirectionSum_[edgei]) == 2;
        }

        //- Faces whose fan weights follow their shape (validFans)
        const labelList& weightedFaces() const
        {
            return triangulation_.weightedFaces();
        }

        //- Of each weighted face, the triangles of each of its fans
        const List<labelListList>& faceFans() const
        {
            return triangulation_.faceFans();
        }

        //- Neighbours of each point not along an edge: the virtual
        //  centres and the diagonals of weighted faces it is a corner of
        //  (local: a face is on one processor)
        const labelList& extraNeighbours() const
        {
            return triangulation_.extraNeighbours();
        }

        //- Topological flags of each point (curvatureFlags bits)
        const labelList& pointFlags() const { return pointFlags_; }

        label nTriangleFaces() const { return nTriangleFaces_; }
        label nQuadFaces() const { return nQuadFaces_; }
        label nPolygonFaces() const { return nPolygonFaces_; }

        //- The prolongation P: the points followed by the virtual centres
        //  c = sum_i w_i x_i, linear in the points
        void extendPoints
        (
            const pointField& points,
            pointField& extended
        ) const;

        //- The prolongation P of any per-point values: each virtual centre
        //  takes sum_i w_i v_i of its face's points.  It is also the
        //  adjoint of restrictSums (and restrictSums the adjoint of P), so
        //  the reverse sweep uses the pair the other way round.
        template<class Type>
        void prolong(const UList<Type>& values, List<Type>& extended) const;

        //- The restriction P^T of per-point sums over the extended points:
        //  each face point gets w_i times its centre's value, and the list
        //  is cut to nPoints().  Local to the faces, so it comes before
        //  the sums over processors.
        template<class Type>
        void restrictSums(List<Type>& values) const;

        //- Flags over the extended points to flags of the points: a
        //  centre's flags go to all points of its face
        void restrictFlags(labelList& flags) const;

        //- Replace the edge face counts and valences by totals over all
        //  processors (an edge on a processor boundary is open locally)
        //  and derive the point flags again
        void setGlobalCounts
        (
            const labelUList& edgeFaceCount,
            const labelUList& valence
        );

        //- The link of each point, its corners starts[i] ..
        //  starts[i+1]-1: for each corner of a face at the point, its two
        //  neighbours along the face (previous, next).  The faces around
        //  a point form fans (disks or open fans), joined where two
        //  corners share a neighbour.
        void pointLinks(labelList& starts, List<labelPair>& corners) const;

        //- The number of fans of a point from its link (over all the
        //  processors' faces at it): the connected components of the
        //  graph whose nodes are the neighbours and whose edges the
        //  corners.  One for a manifold point; two where two sheets
        //  touch at the point.
        static label nFans(const UList<labelPair>& link);

        //- The same with workspaces, for many points in turn
        static label nFans
        (
            const UList<labelPair>& link,
            DynamicList<label>& neighbours,
            DynamicList<label>& parent
        );

        //- Treat these collinear hanging nodes: the triangles (and
        //  weights, centres, fans) are made again of the conforming faces.
        //  The faces, edges and edge counts stay those of the faces as
        //  given; the valences change by the conforming faces' diagonals,
        //  returned (this processor's part) for addValence, which flags
        //  the nodes hangingNode
        labelList setHangingNodes(const hangingNodes& nodes);

        //- Add to the valences (the change of setHangingNodes, summed
        //  over the copies of each point) and derive the flags again
        void addValence(const labelUList& change);

        //- Mark the points whose faces form more than one fan (decided
        //  over all processors by the caller): they are flagged
        //  nonManifold, as the points of an edge with more than two faces
        void setMultipleFans(const boolUList& multipleFans);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "surfaceTopologyTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
