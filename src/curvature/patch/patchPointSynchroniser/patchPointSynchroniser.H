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
    meshPoints: sums and flags are completed over processors and coupled
    patches on the mesh's coupled patch (globalMeshData), as syncTools
    does, but with the surface's coupled points and edges looked up once
    (not hashed at every call) and every field of a bundle in one exchange.
    A master copy combines the values of a point and hands the total back,
    so every copy of a point holds the same total, to the bit; a rotational
    cyclic rotates the vectors of a bundle.  Where the surface meets
    cyclicAMI or cyclicACMI patches (which OpenFOAM does not couple point
    by point) the points that coincide after the transform are coupled
    too (cyclicAMISeams, setSeams()): their values are combined within
    the same exchange, after the sums over processors.  No whole-mesh
    addressing (mesh edges, point-edges) is built: the surface's edges are
    matched to the coupled patch's.

    A point is counted by exactly one of its copies: the one with the
    smallest global mesh-point index among the copies that belong to the
    surface (the two sides of a matched cyclicAMI seam are copies, of
    which those on the patch of the smaller index count, in every
    decomposition).  A
    copy on a processor that has the mesh point but no face of the surface
    never counts, so a point is neither lost nor counted twice,
    whatever the decomposition (a processor with no face of the surface is
    fine).  An edge is counted likewise by one copy (countedEdges()).

    In serial (or without shared points) everything reduces to the
    pointSynchroniser base.

SourceFiles
    patchPointSynchroniser.C

\*---------------------------------------------------------------------------*/

#ifndef patchPointSynchroniser_H
#define patchPointSynchroniser_H

#include "pointSynchroniser.H"
#include "cyclicAMISeams.H"
#include "decomposedCopies.H"
#include "polyMesh.H"
#include "edgeList.H"
#include "mapDistribute.H"
#include "labelPair.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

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

        //- The local points on the coupled patch, and their indices there
        labelList coupledPoints_;
        labelList coupledPatchPoints_;

        //- The local edges on the coupled patch, and their indices there
        labelList coupledEdges_;
        labelList coupledPatchEdges_;

        //- True for the copy of each edge that counts it
        boolList countedEdges_;

        //- The local edges with copies elsewhere (sorted), and the row
        //  among them of each coupled edge and of each seam edge
        labelList exchangedEdges_;
        labelList coupledEdgeRows_;
        labelList seamEdgeRows_;

        //- The matched points and edges of cyclicAMI seams (none without)
        cyclicAMISeams seams_;


    // Private Member Functions

        //- How the local points (or edges) lie on the mesh's coupled patch,
        //  and how globalMeshData couples that patch's items
        struct coupling
        {
            const labelList& local;
            const labelList& shared;
            const label nShared;
            const labelListList& slaves;
            const labelListList& transformedSlaves;
            const mapDistribute& slavesMap;
        };

        coupling couplingOf(const bool edges) const;

        //- True for the copy of each point that counts it
        static boolList countedPoints
        (
            const polyMesh& mesh,
            const labelList& meshPoints
        );

        //- Elect the copy that counts each point (or each of nEdges
        //  edges), with the coupling as it is (collective): of the copies
        //  on the smallest side (if given: a value per item, the same on
        //  the copies over processors), the one of the smallest global
        //  index
        boolList electCopies
        (
            const bool edges,
            const label nEdges,
            const labelUList& side = labelUList()
        ) const;

        //- The edges with copies elsewhere, from the coupled and the seam
        //  edges, and their rows
        void setExchangedEdges();

        //- The partners of the points and edges with decomposed copies
        //  (decomposedCopies; after setEdges), but of the points on a
        //  cyclicAMI patch (pointPatch >= 0), and whether any processor
        //  has one (collective)
        bool findDecomposedCopies
        (
            const edgeList& edges,
            const labelList& pointPatch,
            decomposedCopies::itemCopies& pointCopies,
            decomposedCopies::itemCopies& edgeCopies
        ) const;


public:

    // Constructors

        //- For the surface whose local points are these mesh points
        patchPointSynchroniser
        (
            const polyMesh& mesh,
            const labelList& meshPoints
        );


    //- Destructor
    virtual ~patchPointSynchroniser() = default;


    // Member Functions

        const polyMesh& mesh() const { return mesh_; }

        const labelList& meshPoints() const { return meshPoints_; }

        //- The local points on the coupled patch: those that may have
        //  copies on other processors or across a cyclic
        const labelList& coupledPoints() const { return coupledPoints_; }

        //- The matched points and edges of cyclicAMI seams (after
        //  setSeams)
        const cyclicAMISeams& seams() const { return seams_; }

        //- Match the surface's edges (over its local points) with the
        //  coupled patch's, for sumEdgeCopies, and elect their counting
        //  copies (collective)
        void setEdges(const edgeList& edges);

        //- Couple the points and edges of the surface on cyclicAMI
        //  patches with their partners on the neighbour patches, and the
        //  decomposed copies of a point or an edge (decomposedCopies)
        //  with each other (cyclicAMISeams; after setEdges, collective),
        //  and elect the counting copies again
        void setSeams(const edgeList& edges);

        //- True for the copy of each edge that counts it (after setEdges)
        const boolList& countedEdges() const { return countedEdges_; }

        virtual bool countsEdge(const label edgei) const
        {
            return countedEdges_[edgei];
        }

        //- The local edges on the coupled patch, and their indices there
        //  (after setEdges)
        const labelList& coupledEdges() const { return coupledEdges_; }
        const labelList& coupledPatchEdges() const
        {
            return coupledPatchEdges_;
        }

        virtual void sumCopies(fieldBundle& fields) const;

        virtual const labelList& exchangedEdges() const
        {
            return exchangedEdges_;
        }

        virtual void sumEdgeCopies(fieldBundle& fields) const;

        virtual void combineFlags(labelList& flags) const;

        //- Combine integer values of the copies of each point (or, with
        //  edges, of each edge) by the given operation, whose null value
        //  a copy off the surface takes part with (collective)
        template<class CombineOp>
        void combineCopies
        (
            labelList& values,
            const CombineOp& cop,
            const label nullValue,
            const bool edges = false
        ) const;

        //- Combine values of any type of the copies of each point by the
        //  given operation, a copy's value carried into the frame of
        //  another copy by transformOp where a coupling transforms
        //  (globalMeshData::syncData's transform operation), then across
        //  cyclicAMI seams with the seam's transform, a copy off the
        //  surface taking part with nullValue (collective)
        template<class Type, class CombineOp, class TransformOp>
        void combineTransformedCopies
        (
            List<Type>& values,
            const CombineOp& cop,
            const TransformOp& transformOp,
            const Type& nullValue
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "patchPointSynchroniserTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
