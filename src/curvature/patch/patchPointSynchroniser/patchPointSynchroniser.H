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
    Foam::patchPointSynchroniser

Description
    The pointSynchroniser of a surface made of boundary faces of a polyMesh
    (one patch or several), whose local points are the mesh points
    meshPoints: point sums and flags are completed over processors (and
    coupled patches) with syncTools on those mesh points.

    A point is counted by exactly one of its copies: the one with the
    smallest global index among the copies that belong to the surface.  A
    copy on a processor that has the mesh point but no face of the surface
    never counts, so a point is neither lost nor counted twice, whatever
    the decomposition (a processor with no face of the surface is fine).

    syncTopology() replaces the edge face counts and valences of a
    surfaceTopology by their totals over processors, so that an edge on a
    processor boundary is not taken as open: the face count of an edge is
    the sum over processors; the valence of a point is the number of
    distinct edges of the surface at it, each edge counted by one copy
    chosen as for points, plus the virtual centres or fan diagonals of its
    polygons (surfaceTopology::extraNeighbours, each on the one processor
    that has its face).

    syncTopology() also finds how the surface's open edges lie on the other
    patches (edgeCompletion): edges on symmetry, empty and wedge patches are not
    open, and after the processor sums the rings of points on symmetry
    planes are completed by their mirror images (edgeCompletion::mirror), so
    that the rest of a point's ring enters like another processor's part.

    In serial (or without shared points and such patches) everything
    reduces to the pointSynchroniser base.

SourceFiles
    patchPointSynchroniser.C

\*---------------------------------------------------------------------------*/

#ifndef patchPointSynchroniser_H
#define patchPointSynchroniser_H

#include "pointSynchroniser.H"
#include "edgeCompletion.H"
#include "polyMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class surfaceTopology;

/*---------------------------------------------------------------------------*\
                   Class patchPointSynchroniser Declaration
\*---------------------------------------------------------------------------*/

class patchPointSynchroniser
:
    public pointSynchroniser
{
    // Private Data

        const polyMesh& mesh_;

        //- Mesh point of each local point of the surface
        const labelList meshPoints_;

        //- The patches the surface is made of
        const labelList patchIDs_;

        //- How its edges lie on the other patches (from syncTopology)
        edgeCompletion edges_;

        //- Mesh edge of each edge of the topology (from syncTopology)
        mutable labelList edgeLabels_;


    // Private Member Functions

        //- True for the copy of each point that counts it
        static boolList countedPoints
        (
            const polyMesh& mesh,
            const labelList& meshPoints
        );

        //- Mesh edge of each edge of the topology
        labelList meshEdges(const surfaceTopology& topology) const;


public:

    // Constructors

        //- For the surface of the patches patchIDs whose local points are
        //  these mesh points
        patchPointSynchroniser
        (
            const polyMesh& mesh,
            const labelList& meshPoints,
            const labelList& patchIDs
        );


    //- Destructor
    virtual ~patchPointSynchroniser() = default;


    // Member Functions

        const labelList& meshPoints() const { return meshPoints_; }

        //- Add the contributions of the other copies of each point
        //  (processors, coupled patches)
        virtual void sumCopies(scalarField& values) const;
        virtual void sumCopies(vectorField& values) const;

        //- Add the contributions of the other copies of each edge
        virtual void sumEdgeCopies(scalarField& edgeValues) const;
        virtual void sumEdgeCopies(vectorField& edgeValues) const;

        //- Bitwise-or the flags of the other copies of each point
        virtual void combineFlags(labelList& flags) const;

        virtual const edgeCompletion& edges() const { return edges_; }

        //- Find the patch edges, then set the edge face counts and
        //  valences of the topology (built from the local faces over the
        //  local points) to their totals over processors, with edges on
        //  symmetry, empty and wedge patches not open and the neighbours
        //  beyond those planes in the valence
        void syncTopology(surfaceTopology& topology);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
