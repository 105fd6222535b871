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
    Foam::curvatureSurface

Description
    The one surface an evaluation runs on: its topology (surfaceTopology,
    built once), how its points and edges are shared with other processors
    (pointSynchroniser) and how its open edges are completed by symmetry,
    2D and wedge patches (edgeCompletion).  A surface file is serial and
    has no completion (this class); the surface of patches of a polyMesh is
    a patchSurface.  Estimators, the constraint and the writers all take
    it, so each concern has one owner:
    \table
        Concern                            | Owner
        faces, triangles, edges, valences  | topology()
        sums and flags over processors     | synchroniser()
        one global number per point        | numbering()
        mirrors, sections (patch edges)    | completion()
        k-ring neighbourhoods              | neighbourhoods(k, points)
    \endtable

    completeRingSums() is what every ring sum of an estimator needs: the
    other processors' parts (sumCopies), then the mirror images of the
    rings on symmetry planes (edgeCompletion::mirror), for all the fields
    of one bundle in one exchange.

    Points whose faces form more than one fan (two sheets touching at a
    vertex: their one-ring is two disks, not one) are flagged
    nonManifold when the surface is built, from the link of each point
    gathered at its owner over all processors (flagMultipleFans()), as
    the points of an edge with more than two faces are.

    Collinear hanging nodes (T-junctions, hangingNodes) are found once,
    from the points the surface is built with, and kept while the points
    move, as the topology: the estimators then sum over the conforming
    faces (surfaceTopology::conformingFaces) and the constraint
    interpolates the nodes.  A node on a processor boundary is decided
    by every processor from its own faces (hangingNodes::otherParts: what
    the others hold at the point; the candidates in the order of their
    positions, as in serial), and the decisions agreed over the copies
    until they are one: the processor with all its fine faces
    merges them, each drops the node and interpolates it from its own
    copies of the chord ends, as serial does.  Where its fine faces lie
    on more than one processor (their union would span them), or where
    one processor's faces do not merge, the node is left a regular point
    on all of them (so serial and parallel runs differ near a node of the
    first kind, and only there); the number of such nodes is warned of
    once, when the surface is built.
    The k-ring neighbourhoods (surfaceNeighbourhoods) are built on the
    first request for k rings (collective: every processor asks) and kept
    with the topology.

SourceFiles
    curvatureSurface.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureSurface_H
#define curvatureSurface_H

#include "surfaceTopology.H"
#include "pointSynchroniser.H"
#include "edgeCompletion.H"
#include "surfacePointNumbering.H"
#include "surfaceNeighbourhoods.H"
#include "autoPtr.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class curvatureSurface Declaration
\*---------------------------------------------------------------------------*/

class curvatureSurface
{
protected:

    // Protected Data

        autoPtr<surfaceTopology> topology_;

        autoPtr<pointSynchroniser> synchroniser_;

        autoPtr<surfacePointNumbering> numbering_;

        edgeCompletion completion_;

        //- The faces of group g (a patch) are faceGroupStarts_[g] to
        //  faceGroupStarts_[g+1]-1
        labelList faceGroupStarts_;

        //- The neighbourhoods of k rings, built on request
        mutable PtrList<surfaceNeighbourhoods> neighbourhoods_;

        //- Whether a point of any processor's surface is on an open edge:
        //  -1 until hasBoundary() is first asked
        mutable label hasBoundary_ = -1;


    // Protected Constructors

        //- For a derived surface that sets the members
        curvatureSurface() = default;


    // Protected Member Functions

        //- Find the collinear hanging nodes from these points (the
        //  surface's points when it is built) and hand them to the
        //  topology; a node shared with another processor is left alone,
        //  and such nodes are counted over processors and warned of once
        //  (collective)
        void findHangingNodes(const pointField& points);

        //- Flag nonManifold the points whose faces form more than one fan
        //  over all processors (the topology, synchroniser and numbering
        //  set; collective)
        void flagMultipleFans();


public:

    // Constructors

        //- A serial surface of these faces over points 0 .. nPoints-1
        //  (no hanging nodes looked for: there are no points)
        curvatureSurface
        (
            const UList<face>& faces,
            const label nPoints,
            const surfaceTopology::polygonTreatment polygons
              = surfaceTopology::defaultPolygons
        );

        //- A serial surface of these faces over these points, its
        //  collinear hanging nodes found from them (kept while the points
        //  move)
        curvatureSurface
        (
            const UList<face>& faces,
            const pointField& points,
            const surfaceTopology::polygonTreatment polygons
              = surfaceTopology::defaultPolygons
        );


    //- Destructor
    virtual ~curvatureSurface() = default;


    // Member Functions

        const surfaceTopology& topology() const { return *topology_; }

        const pointSynchroniser& synchroniser() const
        {
            return *synchroniser_;
        }

        const surfacePointNumbering& numbering() const { return *numbering_; }

        const edgeCompletion& completion() const { return completion_; }

        //- Whether a point of any processor's surface is flagged boundary
        //  (an edge of one face): false for a closed wall, whose boundary
        //  estimate is then not made.  Collective on the first call, which
        //  every processor makes in the same evaluation
        bool hasBoundary() const;

        label nPoints() const { return topology_->nPoints(); }

        const faceList& faces() const { return topology_->faces(); }

        //- The faces of group g (a patch; a surface file is one group)
        //  are faceGroupStarts()[g] to faceGroupStarts()[g+1]-1
        const labelList& faceGroupStarts() const { return faceGroupStarts_; }

        //- Complete ring sums: the other copies' parts, then the mirror
        //  images of the rings (one exchange)
        void completeRingSums(fieldBundle& fields) const;

        //- The neighbourhoods of nRings rings of every point, built from
        //  the current points on the first request (collective: every
        //  processor must ask) and kept with the topology
        const surfaceNeighbourhoods& neighbourhoods
        (
            const label nRings,
            const pointField& points
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
