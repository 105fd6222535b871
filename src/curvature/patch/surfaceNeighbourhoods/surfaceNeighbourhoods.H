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
    Foam::surfaceNeighbourhoods

Description
    The k-ring neighbourhood of every local point of a surface, the same in
    serial and in any decomposition: the point itself (ring 0), then the
    points that share a face with it (ring 1), then those that share a
    face with a point of ring 1 and are in no earlier ring (ring 2), and
    so on to ring k.  Where sheets meet (a point flagged nonManifold: an
    edge of more than two faces, or faces in more than one fan) the rings
    stay on one sheet: the point's faces are joined into sheets across its
    edges of two faces (its owner gathers them), it is an entry of the
    rings that reach it, and a ring goes on through it only into the
    sheets of the points it came from (none if those are such points too:
    a ring does not run along a non-manifold edge).  So touching sheets
    are each the surface they would be apart, and a fin on a wall is a
    surface of its own, as is the wall on either side of it, each ending
    at the joint.  Built once per topology (curvatureSurface::
    neighbourhoods(k)); the positions of its entries come from the current
    points at each evaluation.

    Each entry is a position source with a map:
    \table
        Source      | Where its position comes from
        local point | this processor's point
        halo point  | a point owned by another processor, brought by the
                      one exchange of positions()
    \endtable
    and the map from the source's frame to the centre's: none (the
    position as it is), a cyclic's transform (the other side, rotated and
    translated into this side's frame), or the mirror image across the
    symmetry plane(s) through a point of the ring on such a plane, as
    edgeCompletion's mirror completes ring sums: at a point a with plane
    normal m the ring goes on with the images of a's neighbours,
    y = x + 2 m m.(x_a - x) (for two planes through a their product).  The
    image depends on the current x_a, which makes the entry's position
    affine in the points: y = R x_source + t + sum_a B_a x_a.  A ring that
    crosses a plane away from its centre is completed the same way, so a
    half model on a symmetry plane has the rings of the whole model.  A
    point and its image are the same entry where they coincide (on the
    plane), and an image is never added twice (entries of one point are
    compared by position when built, relative 1e-3 of the centre's
    largest ring-1 distance).

    How it is built (collective; k + 1 exchange rounds, once, and one
    more where sheets meet): the global
    number of every point (surfacePointNumbering: its owner and its frame
    there); each owner gathers the ring-1 neighbours of its points from
    all their copies, in its own frame (surfacePointNumbering::
    gatherAtOwners); each processor fetches the neighbour lists of the
    points within k - 1 rings of its own from their owners, and walks the
    rings of each point.  Where the points' numbering has no locality (a
    mesh generator's: the mean distance of an edge's two points in it
    larger than in a breadth-first order over the edges) they are walked
    in the breadth-first order, so that consecutive walks share most of
    their nodes while these are in the cache (on the performance
    benchmark's unstructured torus of 1e6 triangles the first evaluation
    then takes 1.8 repeated ones, 2.25 in gmsh's order); the entries are
    stored in the points' order either way.  Only surface-sized lists and the coupled patch are used: no
    whole-mesh addressing.

    Per evaluation, positions() brings the halo points' positions from
    their owners in one exchange (OpenFOAM's mapDistributeBase over the
    owners' globalIndex), counted as a point exchange by the synchroniser
    (pointSynchroniser::countHaloExchange).  Its adjoint,
    addPositionsAdjoint(), takes dC/d(entry position) back to the sources
    (R^T and B_a^T) and the halo's part to the owners (the reverse of the
    same map, summed): each processor's part, which the caller completes
    with its own pointSynchroniser::sumCopies, as every reverse sweep
    does; positionsAdjoint() does both.  A surface file (serial) has no
    halo and moves no data.

Usage
    \verbatim
    const surfaceNeighbourhoods& rings = surface.neighbourhoods(3, points);
    pointField y;
    rings.positions(points, y);              // one exchange
    for (label e = rings.start(i); e < rings.ringEnd(i, 2); ++e)
    {
        // y[e]: point i (e = start(i)) and its rings 1 and 2
    }
    \endverbatim

SourceFiles
    surfaceNeighbourhoods.C

\*---------------------------------------------------------------------------*/

#ifndef surfaceNeighbourhoods_H
#define surfaceNeighbourhoods_H

#include "surfaceTopology.H"
#include "surfacePointNumbering.H"
#include "pointSynchroniser.H"
#include "edgeCompletion.H"
#include "mapDistributeBase.H"
#include "autoPtr.H"
#include "DynamicList.H"
#include "Map.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

// Forward Declarations (the builder's steps, surfaceNeighbourhoods.C)
struct ringNeighbour;
struct ringNode;
class ringPointIndex;
class entrySources;

/*---------------------------------------------------------------------------*\
                    Class surfaceNeighbourhoods Declaration
\*---------------------------------------------------------------------------*/

class surfaceNeighbourhoods
{
    // Private Data

        const pointSynchroniser& synchroniser_;

        const surfacePointNumbering& numbering_;

        label nRings_;

        label nPoints_;

        //- The entries of point i are offsets_[i] .. offsets_[i+1]-1,
        //  ring by ring, the point itself first
        labelList offsets_;

        //- The end of ring l of point i: ringEnds_[i*(nRings_ + 1) + l]
        labelList ringEnds_;

        //- Source of each entry: a local point (< nPoints) or the halo
        //  point sources_[e] - nPoints
        labelList sources_;

        //- Map of each entry (-1: the source's position as it is)
        labelList maps_;

        //- Whether each entry's point is on an open boundary (flag
        //  boundary): a ring that reaches one is cut by it
        boolList boundaryEntries_;

        //- The maps: y = R x_source + t + sum over the map's anchors of
        //  B x_anchor, anchorStarts_[m] .. anchorStarts_[m+1]-1
        tensorField rotations_;
        vectorField translations_;
        labelList anchorStarts_;
        labelList anchorSources_;
        tensorField anchorTensors_;

        //- Number of halo points
        label nHalo_;

        //- The slot of each halo point in the exchanged list
        labelList haloSlots_;

        //- The exchange of the owned points' positions to the halos
        autoPtr<mapDistributeBase> haloMap_;


    // Private Member Functions

        //- The position of a source from the points and halo positions
        const point& sourcePosition
        (
            const label source,
            const UList<point>& points,
            const UList<point>& halo
        ) const
        {
            return source < nPoints_ ? points[source] : halo[source - nPoints_];
        }

        //- The halo points' values from their owners' (one exchange,
        //  not counted here)
        template<class Type>
        List<Type> haloValues(const UList<Type>& pointValues) const
        {
            List<Type> halo;
            if (haloMap_.valid())
            {
                List<Type> owned
                (
                    UIndirectList<Type>(pointValues, numbering_.ownedPoints())
                );
                haloMap_->distribute(owned);
                halo.setSize(nHalo_);
                forAll(haloSlots_, h)
                {
                    halo[h] = owned[haloSlots_[h]];
                }
            }
            return halo;
        }


        // Building: the constructor's steps, in order

            //- The ring-1 neighbours of each local point from the local
            //  faces, in the frame of its owner, and the faces of the
            //  points where sheets meet (their points' global numbers,
            //  each after its size); true where there is such a point here
            bool ringOneInOwnerFrames
            (
                const surfaceTopology& topology,
                const edgeCompletion& completion,
                const pointField& points,
                List<List<ringNeighbour>>& localNeighbours,
                List<labelList>& localSheetFaces
            ) const;

            //- The unit normals of the mirror planes of each local point
            List<DynamicList<vector>> mirrorPlanes
            (
                const edgeCompletion& completion
            ) const;

            //- Each owner's knowledge of its points, gathered from all
            //  their copies: position, mirror planes and the distinct
            //  ring-1 neighbours, with their sheets where sheets meet
            //  anywhere (anyBarrier on some processor; collective)
            List<ringNode> ownedNodes
            (
                const surfaceTopology& topology,
                const edgeCompletion& completion,
                const pointField& points,
                const List<List<ringNeighbour>>& localNeighbours,
                const List<labelList>& localSheetFaces,
                const bool anyBarrier
            ) const;

            //- After the owned nodes, the nodes of every point within
            //  nRings - 1 rings of a local point, fetched round by round
            //  from their owners (the same number of rounds on every
            //  processor; collective), and the node of each global number
            void fetchNodes
            (
                DynamicList<ringNode>& nodes,
                Map<label>& nodeIndex
            ) const;

            //- Walk the rings of every local point and set the entries:
            //  offsets_, ringEnds_, their sources, maps and anchors
            void walkRings
            (
                const surfaceTopology& topology,
                const edgeCompletion& completion,
                const pointField& points,
                const UList<ringNode>& nodes,
                const ringPointIndex& index,
                entrySources& positionSources
            );

            //- The one exchange of positions: the owners' points to the
            //  halo points (collective)
            void buildHaloMap(const labelUList& haloIds);


public:

    // Constructors

        //- The rings 0 .. nRings of every point of the topology's
        //  surface, whose points the numbering numbers and the
        //  synchroniser shares; the completion's mirror planes continue
        //  the rings; points are the current positions (collective)
        surfaceNeighbourhoods
        (
            const surfaceTopology& topology,
            const surfacePointNumbering& numbering,
            const pointSynchroniser& synchroniser,
            const edgeCompletion& completion,
            const label nRings,
            const pointField& points
        );


    // Member Functions

        label nRings() const { return nRings_; }

        //- Number of entries over all local points
        label nEntries() const { return sources_.size(); }

        //- Number of halo points (copies of other processors' points)
        label nHaloPoints() const { return nHalo_; }

        //- The first entry of point i (the point itself); its entries
        //  end at start(i + 1)
        label start(const label pointi) const { return offsets_[pointi]; }

        //- One past the last entry of ring l of point i: rings 0 .. l
        //  are the entries start(i) .. ringEnd(i, l)-1
        label ringEnd(const label pointi, const label ring) const
        {
            return ringEnds_[pointi*(nRings_ + 1) + ring];
        }

        //- The ring of entry e of point i
        label ring(const label pointi, const label entryi) const
        {
            label l = 0;
            while (entryi >= ringEnd(pointi, l))
            {
                ++l;
            }
            return l;
        }

        //- The source of an entry: a local point, or nPoints() + the
        //  index of a halo point
        label source(const label entryi) const { return sources_[entryi]; }

        bool isHalo(const label entryi) const
        {
            return sources_[entryi] >= nPoints_;
        }

        //- True where the entry's position is a map of its source's: a
        //  cyclic's transform or a mirror image
        bool isMapped(const label entryi) const { return maps_[entryi] >= 0; }

        //- Whether the entry's point is on an open boundary
        bool onBoundary(const label entryi) const
        {
            return boundaryEntries_[entryi];
        }

        //- True where the entry is a mirror image
        bool isMirrored(const label entryi) const
        {
            const label m = maps_[entryi];
            return m >= 0 && anchorStarts_[m + 1] > anchorStarts_[m];
        }

        //- The positions of all entries from the current points
        //  (collective: one exchange)
        void positions(const pointField& points, pointField& entryPositions)
            const;

        //- A value of every entry's point (a mirror image's or a cyclic
        //  transform's the source's) from the values at the local points
        //  (collective: one exchange; the values of a point must be the
        //  same on every copy of it)
        void entryValues
        (
            const scalarField& pointValues,
            scalarField& values
        ) const;

        //- Add to dCdx (the local points) this processor's part of dC/dx
        //  from dC/d(entry position): the sources' parts here and the
        //  halo's at the owners, not yet summed over the copies of a
        //  point (collective: one exchange)
        void addPositionsAdjoint
        (
            const vectorField& dCdEntry,
            vectorField& dCdx
        ) const;

        //- dC/dx complete on every copy of a point (collective: two
        //  exchanges, the second the synchroniser's sumCopies)
        tmp<vectorField> positionsAdjoint(const vectorField& dCdEntry) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
