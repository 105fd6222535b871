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
    Foam::boundaryEstimate

Description
    A one-sided estimate at the points on the edge of the surface (a wall
    meeting an inlet, the rim of an open surface file), where the ring is
    incomplete: eq. 2.38 there measures the boundary's own bending, not the
    surface's, and the angle defect against pi assumes a geodesic boundary,
    so neither converges.  Instead a boundary point b takes the mean H and
    K of the interior points of its faces,
        H_b = sum_{f at b} sum_{i in f interior} H_i / n_b,
    and its principal and total curvature from those (eqs. 5.5, 5.7): an
    extrapolation of first order in the edge length, which converges
    (tests/test_boundary.py measures it).  The sums run over this
    processor's faces and are completed over processors like the others;
    the estimate is linear in the interior values, so its adjoint hands
    dC/dH_b and dC/dK_b back to them with the same weights.

    A boundary point whose faces have no interior point (the corner of a
    quadrilateral grid, where the ring estimate's defect is the corner's
    turning angle) takes, in a second pass, the mean of the boundary points
    of its faces that have one; one with neither (a strip one face wide)
    keeps its ring estimate.

    Feature points (curvatureFlags::feature) are not sources: a crease's
    value (its turning angle over the edge length) would be averaged into
    the flat wall beside it, where the crease reaches the boundary (a
    duct's corner at its inlet).  They are targets like any boundary point.

    Hanging nodes (curvatureFlags::hangingNode) are neither targets nor
    sources: the caller gives the conforming faces (no node is in one) and
    interpolates the nodes afterwards from their chords' final values, so
    a boundary point next to a T-junction gets the estimate of the
    conforming mesh.

    The estimate is a field of its own (H(), K() at its targets): the
    estimator's values it reads are not changed.  Each pass is
    accumulate() (this processor's sums, added to a bundle that the caller
    completes over processors, with any other fields that travel in the
    same exchange) then finish(); its adjoint, in the reverse order of the
    passes, is adjointTargets() (the targets' dC/dH and dC/dK, this
    processor's part, into a bundle the caller completes) then
    adjointFinish().  The kernel does no collective.

SourceFiles
    boundaryEstimate.C

\*---------------------------------------------------------------------------*/

#ifndef boundaryEstimate_H
#define boundaryEstimate_H

#include "faceList.H"
#include "scalarField.H"
#include "FixedList.H"
#include "fieldBundle.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class boundaryEstimate Declaration
\*---------------------------------------------------------------------------*/

class boundaryEstimate
{
public:

    // Public Data Types

        //- The two passes: from the interior points, then from the
        //  boundary points the first pass estimated
        enum pass : label { fromInterior = 0, fromBoundary = 1 };


private:

    // Private Data

        //- Of each point, the number of values its estimate averages in
        //  each pass (zero: not a target of the pass)
        FixedList<scalarField, 2> count_;

        //- The sums of the pass being accumulated
        scalarField sumH_;
        scalarField sumK_;

        //- The estimate at the targets of either pass
        scalarField H_;
        scalarField K_;

        //- The targets' dC/dH and dC/dK of the pass being reversed
        mutable scalarField dCdHTarget_;
        mutable scalarField dCdKTarget_;


    // Private Member Functions

        //- A point whose values the targets of the pass take
        bool isSource(const pass p, const label flags, const label pointi)
            const;

        //- A point that takes its values in the pass
        bool isTarget(const pass p, const label flags, const label pointi)
            const;


public:

    // Constructors

        boundaryEstimate() = default;


    // Member Functions

        //- This processor's sums of the pass over its faces, from the
        //  current values H and K (the estimator's; after the first pass
        //  with its estimate in), added to sums for the caller to complete
        void accumulate
        (
            const pass p,
            const UList<face>& faces,
            const labelUList& flags,
            const scalarUList& H,
            const scalarUList& K,
            fieldBundle& sums
        );

        //- The estimate at the targets of the pass, from the completed sums
        void finish(const pass p);

        //- No target in either pass (a closed wall): nothing kept
        void clear();

        //- True where the pass set the estimate
        bool estimatedBy(const pass p, const label pointi) const
        {
            return count_[p][pointi] > 0;
        }

        //- The estimate at the targets (zero elsewhere)
        const scalarField& H() const { return H_; }
        const scalarField& K() const { return K_; }

        //- The adjoint of a pass, first step: dC/dH and dC/dK of its
        //  targets (this processor's part) moved from dCdH, dCdK into
        //  fields of the estimate, added to targets for the caller to
        //  complete over copies
        void adjointTargets
        (
            const pass p,
            scalarField& dCdH,
            scalarField& dCdK,
            fieldBundle& targets
        ) const;

        //- The adjoint of a pass, second step: the completed dC/dH and
        //  dC/dK of its targets handed to the points their estimate took
        //  its values from
        void adjointFinish
        (
            const pass p,
            const UList<face>& faces,
            const labelUList& flags,
            scalarField& dCdH,
            scalarField& dCdK
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
