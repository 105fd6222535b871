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
    Foam::hangingNodes

Description
    The collinear hanging nodes of a surface (T-junctions, as refinement
    leaves them) and the conforming faces they refine.  A collinear hanging
    node is not a vertex of the wall's shape: it lies on the straight edge
    (the chord) of a coarse face.  Every estimator is to see the conforming
    faces instead, and the node takes its values interpolated along its
    chord (curvatureKernels::interpolateHangingNodes).

    A point h is a collinear hanging node where, in a face, it lies on the
    segment between its two neighbours a and b in that face: its distance
    to the line ab below collinearTolerance times |b - a|, and its
    parameter t = (h - a).(b - a)/|b - a|^2 strictly between
    collinearTolerance and 1 - collinearTolerance.  Then
    - h is dropped from that face (the coarse face becomes the conforming
      face it is);
    - its other faces (the fine faces, which share the edges from h) are
      merged into their union, h dropped: the half-edges of the faces
      cancel in pairs, and what is left must be one simple cycle through
      every point of the faces but h, without a reflex corner (convex);
    and the search goes on on the faces so changed, so that a point that
    becomes collinear in a merged face is found too: the second hanging
    node of a split quad on an open end ('top' of t_junction_pipe) has two
    fine faces with right angles at it and lies on the chord of their
    union.  A point of a straight patch edge of a structured mesh has two
    right-angled corners in two faces and no face whose chord it is on,
    so it is never taken.  Nodes on one chord (1:4 refinement) are found
    one after the other: each node's chord ends are points of the faces at
    the time it is found, so they are either kept points or nodes found
    later, and the interpolation runs in the reverse order of nodes().

    Where the faces do not merge into one simple convex polygon (a point of
    the fine faces would vanish inside the union: a quad refined 2 x 2
    whose four edges all have hanging nodes; or the union has a reflex
    corner, sine of its turn below -reflexTolerance: three of the four
    fine faces of such a quad, an L, which is no face of any conforming
    mesh and which the centroid treatment folds, its point average on the
    reflex corner), where a face would keep fewer than 3 points, or where
    the caller does not allow the point, the point is not treated
    (rejected(); failed() those the search refused, unmerged() those of
    them whose fine faces did not merge): it stays a regular point of its
    faces, as before (validFans handles it as a polygon's point).

    The candidates (points on a chord of a face) are taken in the order of
    their positions, x, then y, then z, not in that of the faces: where two
    compete for a fine face (the one taken first merges it, the other then
    no longer lies on a chord, or fails), the same one wins whatever the
    order of the faces and on every processor.

    On a processor's part of a decomposed surface the faces of a point on
    a processor boundary are not all here; what the other parts hold at
    each point comes in as otherParts (their faces, their fine faces, and
    whether the point is a node there).  Every processor drops the node
    from the faces it has, and the one that has every fine face merges
    them; a node whose fine faces lie on more than one processor fails
    (its merged face would span them).  A node taken by another part (one
    with its chord) is taken here too, in its turn, from a fine face; its
    chord ends are then its neighbours in the face it lies straight in
    once its fine faces are merged.  curvatureSurface::findHangingNodes
    agrees the decisions over the processors.

    Decided once, from the points the surface is built with, and kept while
    the points move, as the topology is: the sensitivities stay those of
    one smooth function of the points (a moving mesh keeps its T-junctions
    as it keeps its faces).

SourceFiles
    hangingNodes.C

\*---------------------------------------------------------------------------*/

#ifndef hangingNodes_H
#define hangingNodes_H

#include "faceList.H"
#include "pointField.H"
#include "labelPair.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class hangingNodes Declaration
\*---------------------------------------------------------------------------*/

class hangingNodes
{
public:

    // Public Data Types

        //- What the other processors' parts of a decomposed surface hold
        //  at each point of this one (empty lists: a whole surface)
        struct otherParts
        {
            //- The number of faces of the point there
            labelList faces;

            //- Of those, the faces the point is not on a chord of
            labelList fineFaces;

            //- True where the point is a node there
            boolList nodes;
        };


private:

    // Private Data

        //- The nodes in the order they were found
        labelList nodes_;

        //- The chord ends (a, b) of each node
        List<labelPair> chordEnds_;

        //- The faces with the nodes dropped and the fine faces merged
        //  (empty where there is no node)
        faceList conformingFaces_;

        //- Collinear points not treated (not allowed, or not mergeable)
        labelList rejected_;

        //- The points the search refused, in the order found
        labelList failed_;

        //- Of those, the points whose fine faces' union is not one simple
        //  convex polygon
        labelList unmerged_;


    // Private Member Functions

        //- One search over the faces with the points of excluded left
        //  alone; false (and the point to exclude in failed) where a
        //  node's faces do not merge (unmergeable: where its fine faces'
        //  union is not one simple convex polygon)
        bool search
        (
            const UList<face>& faces,
            const pointField& points,
            const boolUList& excluded,
            const otherParts& elsewhere,
            label& failed,
            bool& unmergeable
        );


public:

    // Static Data

        //- Relative distance to the chord of a collinear point
        static const scalar collinearTolerance;

        //- Sine of the turn against the face's area vector above which a
        //  corner of merged fine faces is reflex (the merge refused)
        static const scalar reflexTolerance;


    // Constructors

        //- None
        hangingNodes() = default;

        //- Find the nodes among the points with allowed true
        hangingNodes
        (
            const UList<face>& faces,
            const pointField& points,
            const boolUList& allowed,
            const otherParts& elsewhere = otherParts()
        );


    // Static Member Functions

        //- True where h lies on the segment from a to b (tolerances above)
        static bool collinear(const point& a, const point& h, const point& b);

        //- True where the point at position i of a polygon lies on the
        //  chord between its two neighbours there
        static bool onChord
        (
            const UList<label>& poly,
            const label i,
            const pointField& points
        );


    // Member Functions

        bool empty() const { return nodes_.empty(); }
        const labelList& nodes() const { return nodes_; }
        const List<labelPair>& chordEnds() const { return chordEnds_; }
        const faceList& conformingFaces() const { return conformingFaces_; }
        const labelList& rejected() const { return rejected_; }
        const labelList& failed() const { return failed_; }
        const labelList& unmerged() const { return unmerged_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
