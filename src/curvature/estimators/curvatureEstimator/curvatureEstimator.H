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
    Foam::curvatureEstimator

Description
    Abstract base of the nodal curvature estimators, selected by the entry
    'estimator' through a run-time selection table.  The default is
    'blended' (per point a jet fit or the cotangent estimator, blended by
    how irregular the ring is; the cotangent next to features); the
    thesis's family is 'cotangent', which takes an area scheme: a
    'scheme' entry alone selects it, whatever the default.

    The contract.  estimate() and gradient() are the base's; an estimator
    provides the four steps in the middle:
    \table
        Step                     | Who     | What
        flags                    | base    | topology, patch-edge kinds, non-finite points, face shapes (obtuse, stretched)
        accumulate()             | derived | this processor's part of the ring sums: A_M, N_M (base fields area_, normalSum_), the number of invalid elements at each point (degenerate_), and its own sums (in the bundle it returns)
        completion               | base    | every ring sum of the point over processors and mirrors, and whether a copy lies on a feature, in one exchange (curvatureSurface::completeRingSums)
        orientation, checks      | base    | n_M = s N_M/|N_M|; A_M <= 0 or N_M = 0 is nonPositiveArea, an invalid element degenerate
        curvatures()             | derived | H and K of the points it is asked for, from its completed sums and n_M
        sections                 | base    | points on empty and wedge patches: the section curve and the revolution (curvatureKernels::sectionCurvature)
        checks, principal        | base    | non-finite H or K is degenerate; k1, k2 (eq. 5.5) and the total curvature (eq. 5.7)
    \endtable
    and for the reverse sweep (dC/dx from dC/dH, dC/dK and dC/dA_M):
    \table
        Step                     | Who     | What
        copies                   | base    | each copy's part summed (every copy computed its values from the same sums)
        sections, orientation    | base    | the section's adjoint; dC/dN_M from dC/dn_M
        curvaturesAdjoint()      | derived | dC/d(its sums), dC/dn_M and dC/dA_M of curvatures()
        mirrors                  | base    | the mirror images' adjoint of every ring sum
        accumulateAdjoint()      | derived | dC/dx of this processor's elements from dC/d(every ring sum)
        copies                   | base    | the processors' parts of dC/dx summed
    \endtable
    The result (result()) is the estimator's; curvatureConstraint merges
    its later steps into it (resultToMerge(): the boundary estimate, the
    hanging nodes, the counting copies' flags), and the reverse sweep
    reads only what this estimate() kept apart from it.  estimated() marks the points that have a curvature
    value: the reverse sweep differentiates those and only those.

    Sign: normalsIntoFluid says the faces' normals point into the fluid (a
    surface file whose normals point away from a body); false for an
    OpenFOAM patch, whose normals point out of the fluid.  The unit normal
    n_M then points out of the fluid and H > 0 where the wall is convex
    seen from the fluid.

Usage
    \verbatim
    estimator   cotangent;     // optional, default blended
    scheme      SGAC;          // the cotangent's area scheme (selects it)
    \endverbatim

SourceFiles
    curvatureEstimator.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureEstimator_H
#define curvatureEstimator_H

#include "curvatureSurface.H"
#include "surfaceGeometry.H"
#include "nodalCurvature.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class curvatureEstimator Declaration
\*---------------------------------------------------------------------------*/

class curvatureEstimator
{
public:

    // Public Classes

        //- Why a point's value is what it is, for the user (written with the
        //  fields on request, never read by the constraint): the share of a
        //  jet fit in the value (0 for the cotangent estimator, 1 for fitted,
        //  the weight for blended), the fit's degree and largest ring (the
        //  candidates' weighted means under degree auto), its RMS height
        //  residual [m], the condition number of its solve (the dominant
        //  candidate's under degree auto), and the unit principal
        //  directions of k1 >= k2 where
        //  the estimator has a shape operator (zero elsewhere)
        struct pointDiagnostics
        {
            scalarField fittedShare;
            scalarField fitDegree;
            scalarField fitRings;
            scalarField fitResidual;
            scalarField fitCondition;
            vectorField direction1;
            vectorField direction2;

            //- n points of zeros
            void reset(const label n);
        };


protected:

    // Protected Data: the base's ring sums, which accumulate() fills with
    // this processor's parts over the local points

        //- A_M (eq. 2.11)
        scalarField area_;

        //- N_M, not normalised (eq. 2.13)
        vectorField normalSum_;

        //- Number of invalid elements of the point (> 0: degenerate): the
        //  estimator's, and the point's faces with a collapsed edge
        scalarField degenerate_;

        //- Number of copies (and mirror images) of the point that lie on
        //  a feature: completed with the ring sums, so > 0 on every copy
        //  of a point that any processor's edges put on a feature
        scalarField featureCount_;


private:

    // Private Data

        //- +1 if n_M = N_M/|N_M| points out of the fluid, -1 if into it
        scalar orientation_;

        //- Number of the point's faces with an obtuse corner, and of its
        //  stretched faces (faceShape::countAtPoints), completed
        //  with the ring sums
        scalarField obtuseFaces_;
        scalarField stretchedFaces_;

        //- Sums over the section edges (curvatureKernels::accumulateSection)
        vectorField sectionLaplacian_;
        scalarField sectionLength_;
        vectorField sectionTangent_;

        nodalCurvature result_;

        //- Points with a curvature value
        boolList estimated_;

        //- Those of them whose value curvatures() gave (not sections)
        boolList estimatedFromRings_;

        //- curvatures()'s arguments, kept between evaluations so that an
        //  evaluation allocates none of them
        boolList wanted_;
        scalarField wantedH_;
        scalarField wantedK_;

        //- The last estimate()'s diagnostics, made on the first request
        mutable pointDiagnostics diagnostics_;
        mutable bool diagnosed_ = false;


    // Private Member Functions

        //- H, K, k1, k2 and the unit normal of a section point from its
        //  sums; false where the section or the normal vanishes
        bool sectionPoint
        (
            const edgeCompletion& completion,
            const label pointi,
            const point& p,
            vector& unitNormal,
            scalar& H,
            scalar& K,
            scalar& k1,
            scalar& k2
        ) const;

        //- The adjoint of sectionPoint: dC/dN_M, dC/d(the section sums)
        //  and dC/dp of the point's own position (a wedge's radius)
        void sectionPointAdjoint
        (
            const edgeCompletion& completion,
            const label pointi,
            const point& p,
            const scalar dCdH,
            const scalar dCdK,
            vector& dCdNormalSum,
            vector& dCdLaplacian,
            scalar& dCdLength,
            vector& dCdTangent,
            vector& dCdPoint
        ) const;


protected:

    // Protected Member Functions

        scalar orientation() const { return orientation_; }

        //- The estimate so far (flags, the unit normals and areas are set
        //  when curvatures() is called)
        const nodalCurvature& partialResult() const { return result_; }

        //- The points whose value curvatures() gave
        const boolList& estimatedFromRings() const
        {
            return estimatedFromRings_;
        }

        //- > 0 at the points on a feature (on every copy of them)
        const scalarField& featureCounts() const { return featureCount_; }

        //- Fill the diagnostics of the last estimate() (sized, zero)
        virtual void diagnose(pointDiagnostics&) const {}


    // For an estimator made of others (curvatureEstimators::blended): the
    // steps of a member estimator, which it holds

        //- The member's accumulate(); its own sums added to ownSums
        static void accumulateOf
        (
            curvatureEstimator& member,
            const curvatureSurface& surface,
            const surfaceGeometry& geometry,
            const pointField& points,
            fieldBundle& ownSums
        )
        {
            member.accumulate(surface, geometry, points, ownSums);
        }

        //- The member's part of the ring sums from its accumulate()
        static const scalarField& areaOf(const curvatureEstimator& member)
        {
            return member.area_;
        }
        static const vectorField& normalSumOf
        (
            const curvatureEstimator& member
        )
        {
            return member.normalSum_;
        }
        static const scalarField& degenerateOf
        (
            const curvatureEstimator& member
        )
        {
            return member.degenerate_;
        }

        //- The member's curvatures() with this estimator's completed A_M
        //  and N_M, orientation and partial result (the member's A_M and
        //  N_M must be these, or unused by it), its H and K kept in its
        //  result for its curvaturesAdjoint()
        void curvaturesOf
        (
            curvatureEstimator& member,
            const boolList& wanted,
            scalarField& H,
            scalarField& K
        ) const;

        //- The same with the member's own completed A_M and N_M (its
        //  unit normals made from them at the wanted points, which must
        //  have A_M > 0 and N_M nonzero)
        void curvaturesOf
        (
            curvatureEstimator& member,
            const boolList& wanted,
            const scalarField& memberArea,
            const vectorField& memberNormalSum,
            scalarField& H,
            scalarField& K
        ) const;

        //- The member's curvaturesAdjoint() after curvaturesOf()
        static void curvaturesAdjointOf
        (
            const curvatureEstimator& member,
            const boolList& wanted,
            const scalarField& dCdH,
            const scalarField& dCdK,
            vectorField& dCdUnitNormal,
            scalarField& dCdArea,
            fieldBundle& dCdOwnSums
        )
        {
            member.curvaturesAdjoint
            (
                wanted, dCdH, dCdK, dCdUnitNormal, dCdArea, dCdOwnSums
            );
        }

        //- The member's accumulateAdjoint()
        static void accumulateAdjointOf
        (
            const curvatureEstimator& member,
            const curvatureSurface& surface,
            const surfaceGeometry& geometry,
            const pointField& points,
            const scalarField& dCdArea,
            const vectorField& dCdNormalSum,
            vectorField& dCdx
        )
        {
            member.accumulateAdjoint
            (
                surface, geometry, points, dCdArea, dCdNormalSum, dCdx
            );
        }


    // What an estimator provides

        //- This processor's part of the ring sums over the local points
        //  (the local faces only): area_, normalSum_ and degenerate_ sized
        //  to the points and filled; its own sums added to ownSums, which
        //  the base completes in the same exchange
        virtual void accumulate
        (
            const curvatureSurface& surface,
            const surfaceGeometry& geometry,
            const pointField& points,
            fieldBundle& ownSums
        ) = 0;

        //- H and K at the points where wanted (not section points, A_M
        //  and |N_M| > 0), from the completed sums and the unit normals of
        //  partialResult()
        virtual void curvatures
        (
            const boolList& wanted,
            scalarField& H,
            scalarField& K
        ) const = 0;

        //- The adjoint of curvatures() at the wanted points: dC/dn_M and
        //  dC/dA_M added to (zero elsewhere), and dC/d(its own sums) as a
        //  bundle of its own fields, sized and set here, which the base
        //  completes through the mirrors' adjoint
        virtual void curvaturesAdjoint
        (
            const boolList& wanted,
            const scalarField& dCdH,
            const scalarField& dCdK,
            vectorField& dCdUnitNormal,
            scalarField& dCdArea,
            fieldBundle& dCdOwnSums
        ) const = 0;

        //- dC/dx of this processor's part of the sums (added to dCdx over
        //  the local points) from dC/dA_M, dC/dN_M, dC/d(degenerate: none)
        //  and dC/d(its own sums) as curvaturesAdjoint returned them
        virtual void accumulateAdjoint
        (
            const curvatureSurface& surface,
            const surfaceGeometry& geometry,
            const pointField& points,
            const scalarField& dCdArea,
            const vectorField& dCdNormalSum,
            vectorField& dCdx
        ) const = 0;


public:

    //- Runtime type information
    TypeName("curvatureEstimator");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            curvatureEstimator,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    //- The estimator without an 'estimator' or a 'scheme' entry
    static const word defaultName;

    //- The estimator a dictionary selects: its 'estimator', else the
    //  cotangent estimator where it gives a 'scheme', else the default
    static word selectedName(const dictionary& dict);


    // Constructors

        explicit curvatureEstimator(const dictionary&);


    // Selectors

        //- The estimator named by 'estimator' (default: blended);
        //  an unknown name is a FatalIOError listing the valid ones
        static autoPtr<curvatureEstimator> New(const dictionary& dict);

        //- The names of all estimators
        static wordList names();


    //- Destructor
    virtual ~curvatureEstimator() = default;


    // Member Functions

        //- The dictionary keywords this estimator reads
        virtual wordList keywords() const = 0;

        //- One line saying what estimates, for logs
        virtual string description() const = 0;

        //- Why a point of valid faces may get no value from this estimator
        //  (flagged degenerate), for the exclusion warning; empty where
        //  it always gives one
        virtual string noEstimateReason() const { return string::null; }

        //- Nodal curvature of the points: H, K, k1, k2, total curvature,
        //  unit normals, areas, flags (result()).  features marks the
        //  local points that this processor's edges put on a feature
        //  (empty: none); the result flags every copy of such a point
        //  feature, and an estimator may treat them apart (blended)
        void estimate
        (
            const curvatureSurface& surface,
            const surfaceGeometry& geometry,
            const pointField& points,
            const bool normalsIntoFluid,
            const boolList& features = boolList()
        );

        //- The result of the last estimate()
        const nodalCurvature& result() const { return result_; }

        //- The result, for the constraint to merge its later steps into
        //  (the boundary estimate, the hanging nodes, the counting copies'
        //  flags) in place, where a copy would cost 76 bytes per point.
        //  What the reverse sweep and the diagnostics read of it is
        //  unchanged or multiplies zero: the normals and areas of the
        //  estimated points no merge changes; the cotangent's adjoint reads
        //  K, which the boundary estimate replaces at its targets only,
        //  where its own adjoint has zeroed dC/dK first; the hanging nodes
        //  are not estimated.  The next estimate() makes it anew
        nodalCurvature& resultToMerge() { return result_; }

        //- The points of the last estimate() with a curvature value
        const boolList& estimated() const { return estimated_; }

        //- The diagnostics of the last estimate(); the first request after
        //  it makes them (a fitted estimator fits again: write time only)
        const pointDiagnostics& diagnostics() const;

        //- dC/dx of a function C of the result's H, K and A_M, from dC/dH,
        //  dC/dK and dC/dA_M (each processor's part at its copies of a
        //  point; zero where C does not depend on it; dCdArea may be
        //  empty), after estimate() with the same surface, geometry and
        //  points.  dC/dx is complete and the same on every copy of a
        //  point.  At a switch (an area scheme's branch, a clamp) it is
        //  the derivative of the branch taken.
        void gradient
        (
            const curvatureSurface& surface,
            const surfaceGeometry& geometry,
            const pointField& points,
            const scalarField& dCdH,
            const scalarField& dCdK,
            const scalarField& dCdArea,
            vectorField& dCdx
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
