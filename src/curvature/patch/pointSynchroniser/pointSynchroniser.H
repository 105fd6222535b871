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
    How per-point sums are completed across processors.  Every estimator
    accumulates its point quantities from the local faces only; a point on a
    processor boundary then needs the sums of all processors that share it.
    This base class is the serial case (nothing to add) and tells which
    points a processor counts in global sums (all of them).  The patch
    version (patchPointSynchroniser) does it for points shared by processors,
    and completes the rings of points on symmetry planes (edgeCompletion).

SourceFiles
    pointSynchroniser.C

\*---------------------------------------------------------------------------*/

#ifndef pointSynchroniser_H
#define pointSynchroniser_H

#include "scalarField.H"
#include "vectorField.H"
#include "labelList.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class edgeCompletion;

/*---------------------------------------------------------------------------*\
                      Class pointSynchroniser Declaration
\*---------------------------------------------------------------------------*/

class pointSynchroniser
{
    // Private Data

        //- Points this processor counts in global sums
        boolList counted_;


public:

    // Constructors

        //- Serial: every one of nPoints points is counted here
        explicit pointSynchroniser(const label nPoints);

        //- With the points this processor counts
        explicit pointSynchroniser(const boolList& counted);


    //- Destructor
    virtual ~pointSynchroniser() = default;


    // Member Functions

        //- Add the contributions of the other processors sharing a point
        virtual void sumCopies(scalarField& values) const {}
        virtual void sumCopies(vectorField& values) const {}

        //- Add the contributions of the other copies of each edge of the
        //  topology (after syncTopology)
        virtual void sumEdgeCopies(scalarField& edgeValues) const {}
        virtual void sumEdgeCopies(vectorField& edgeValues) const {}

        //- Complete a per-point ring sum: the other processors' parts
        //  (sumCopies), then the mirror images of the rings on symmetry
        //  planes (edgeCompletion::mirror).  Both are linear and symmetric, so
        //  the reverse sweep takes the same operations; it uses them apart
        //  where an adjoint is a copy's part (sumCopies only) or a ring's
        //  (mirror only).
        void sum(scalarField& values) const;
        void sum(vectorField& values) const;

        //- Bitwise-or the flags of the other processors sharing a point
        virtual void combineFlags(labelList& flags) const {}

        //- True where this processor counts the point in global sums,
        //  so that a shared point is counted once
        const boolList& counted() const { return counted_; }

        //- Give every copy of a point the flags of the copy that counts
        //  it.  Flags decided from completed sums can still differ between
        //  copies by round-off; this makes one decision per point, the
        //  same in every decomposition.
        void useCountedCopyFlags(labelList& flags) const;


        //- How the surface's edges lie on other patches (none here)
        virtual const edgeCompletion& edges() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
