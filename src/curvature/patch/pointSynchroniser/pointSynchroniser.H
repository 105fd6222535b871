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
    Foam::pointSynchroniser

Description
    Every collective of a curvature evaluation: the exchanges that complete
    per-point and per-edge sums across processors, and the global
    reductions.  Each estimator and step accumulates from the local faces
    only; a point or edge on a processor boundary then needs the sums of
    all processors that share it.  The quantities of one stage travel
    together (a fieldBundle), so that an evaluation makes few exchanges
    whatever the number of its fields: curvatureConstraint's forward
    evaluation makes at most 4 exchanges and 6 reductions, which
    collectiveCounts counts (and tests/test_collectives.py checks).

    This base class is the serial case (an exchange adds nothing) and says
    which points a processor counts in global sums (all of them).  The
    patch version (patchPointSynchroniser) exchanges over the points and
    edges shared by processors and coupled patches.

SourceFiles
    pointSynchroniser.C

\*---------------------------------------------------------------------------*/

#ifndef pointSynchroniser_H
#define pointSynchroniser_H

#include "scalarField.H"
#include "vectorField.H"
#include "pointField.H"
#include "labelList.H"
#include "boolList.H"
#include "fieldBundle.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class pointSynchroniser Declaration
\*---------------------------------------------------------------------------*/

class pointSynchroniser
{
public:

    // Public Data Types

        //- The collectives made since the last resetCounts()
        struct collectiveCounts
        {
            label pointExchanges = 0;
            label edgeExchanges = 0;
            label reductions = 0;

            //- Of the point exchanges, those of positions to and
            //  derivatives from a halo (surfaceNeighbourhoods)
            label haloExchanges = 0;
        };


private:

    // Private Data

        //- Points this processor counts in global sums
        boolList counted_;

        mutable collectiveCounts counts_;


protected:

    // Protected Member Functions

        //- Another election of the copies that count
        void setCounted(const boolList& counted) { counted_ = counted; }

        void countPointExchange() const { ++counts_.pointExchanges; }
        void countEdgeExchange() const { ++counts_.edgeExchanges; }


public:

    // Constructors

        //- Serial: every one of nPoints points is counted here
        explicit pointSynchroniser(const label nPoints);

        //- With the points this processor counts
        explicit pointSynchroniser(const boolList& counted);


    //- Destructor
    virtual ~pointSynchroniser() = default;


    // Member Functions

        //- True where this processor counts the point in global sums,
        //  so that a shared point is counted once
        const boolList& counted() const { return counted_; }

        //- True where this processor counts the edge of the topology in
        //  sums over a point's edges, so that a shared edge is counted
        //  once (serial: every edge)
        virtual bool countsEdge(const label edgei) const { return true; }


    // Exchanges (each one collective)

        //- Add to every field of the bundle, at each point, the values of
        //  the other copies of the point (processors, coupled patches)
        virtual void sumCopies(fieldBundle& fields) const;

        //- The same for a single field
        void sumCopies(scalarField& values) const;
        void sumCopies(vectorField& values) const;

        //- The local edges of the topology that have copies elsewhere
        //  (other processors, coupled patches, cyclicAMI seams): the rows
        //  of sumEdgeCopies' fields, in this order (serial: none)
        virtual const labelList& exchangedEdges() const
        {
            return labelList::null();
        }

        //- Add to every field of the bundle, one row per entry of
        //  exchangedEdges() (the edge's row), the values of the edge's
        //  other copies: only the edges that have copies take part, so a
        //  per-edge sum needs no field over all the edges
        virtual void sumEdgeCopies(fieldBundle& fields) const;

        //- Bitwise-or the flags of the other copies of each point
        virtual void combineFlags(labelList& flags) const;


    // Reductions over processors (each one collective)

        //- Element-wise sums and maxima
        void sumReduce(List<scalar>& values) const;
        void maxReduce(List<scalar>& values) const;

        //- The first of the points of all processors in the order of
        //  x, then y, then z (a processor without one gives point::max)
        void firstPointReduce(point& p) const;

        //- The first of two points in that order
        static const point& first(const point& a, const point& b);


    // Counts

        const collectiveCounts& counts() const { return counts_; }

        //- Count an exchange with the halo of the k-ring neighbourhoods
        //  (surfaceNeighbourhoods), made by them: a point exchange
        void countHaloExchange() const
        {
            ++counts_.pointExchanges;
            ++counts_.haloExchanges;
        }

        void resetCounts() const { counts_ = collectiveCounts(); }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
