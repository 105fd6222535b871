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
    Foam::curvatureEstimators::fitted

Description
    Nodal curvature from a local polynomial (jet) fit of the surface: at
    each point the positions of its k-ring neighbourhood (surfaceNeighbour-
    hoods: the same points in serial and in any decomposition, mirrored
    across symmetry planes, continued across cyclics) are fitted by a
    graph over the point's covariance frame (jetFit), and H and K are those
    of the fitted graph (graphCurvature).  The points of the patch are
    sampled as they are: a snapped hanging node or a polygon's point is
    just another sample.

    With degree auto (the default) the fit is the blend of every degree
    (2 to maxDegree, 4 by default) and ring set (1 to rings) that has
    enough samples, weighted by each fit's estimated mean squared error
    (adaptiveJetFit, whose header derives beta, threshold and redundancy,
    and what maxDegree 5 changes): high order where the surface is clean,
    many samples where it is noisy.  A fixed degree fits that
    degree over the rings given.

    A_M and N_M (the node's area and the orientation of the fit's normal,
    and what the base class needs for the checks, sections and outputs)
    are the barycentric parts of the faces, S_f/n and |S_f|/n to each of
    a face's n points.  The reverse sweep is exact: the adjoint of the
    fits (jetFit, adaptiveJetFit), of the neighbourhoods' positions (their
    mirrors and transforms) and of the face parts; each point's fit is
    reversed by the copy that counts it.

Usage
    \verbatim
    estimator       fitted;
    fittedCoeffs
    {
        rings       3;      // 1-4
        degree      auto;   // auto, 2, 3 or 4
        beta        2;      // degree auto: w_c ~ mse_c^-beta
        threshold   1;      // degree auto: bias counted beyond t variances
        redundancy  3;      // degree auto: samples a fit needs beyond its
                            // coefficients
        maxDegree   4;      // degree auto: the candidates' highest degree
    }
    \endverbatim

    \table
        Property   | Description                              | Required | Default
        rings      | the largest ring of a neighbourhood (1-4) | no      | 3
        degree     | auto (the blend) or a fixed degree 2-4    | no      | auto
        beta       | the blend's exponent of the MSEs (> 0; degree auto) | no | 2
        threshold  | t, the variances a distance to the reference may be before it counts as bias (>= 0; degree auto) | no | 1
        redundancy | a candidate's samples beyond its coefficients (>= 1; degree auto) | no | 3
        maxDegree  | the candidates' highest degree (2-5; degree auto; 5 only where the samples determine it, adaptiveJetFit) | no | 4
    \endtable

SourceFiles
    fitted.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureEstimators_fitted_H
#define curvatureEstimators_fitted_H

#include "curvatureEstimator.H"
#include "surfaceNeighbourhoods.H"
#include "adaptiveJetFit.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureEstimators
{

/*---------------------------------------------------------------------------*\
                           Class fitted Declaration
\*---------------------------------------------------------------------------*/

class fitted
:
    public curvatureEstimator
{
    // Private Data

        //- The largest ring of a neighbourhood
        label nRings_;

        //- The fit's degree; 0 for the blend of every degree
        label degree_;

        //- The blend's beta, t, redundancy and highest degree
        //  (adaptiveJetFit)
        scalar exponent_;
        scalar threshold_;
        label redundancy_;
        label maxDegree_;


    // The last estimate()

        //- Its surface and the neighbourhoods (which the surface keeps)
        const curvatureSurface* surface_;
        const surfaceNeighbourhoods* rings_;

        //- The positions of every point's neighbourhood entries
        pointField entryPositions_;

        //- dC/d(entry position) of the last gradient(), and whether an
        //  owner has started it for the next (startEntryAdjoint())
        mutable vectorField dCdEntries_;
        mutable bool entryAdjointStarted_;

        //- The points whose fit is (in part) in the frame of n_M, their
        //  covariance frame rejected (jetFit: stretched rings)
        mutable boolList orientationFramed_;

        //- The entries' adjoint of a copy that does not count its point
        //  (discarded: the counting copy adds it)
        mutable vectorField dCdUncountedEntries_;

        //- The spread's parts E_2^2, E_3^2 of each point's fits
        //  (adaptiveJetFit; -1 without them, and with a fixed degree), and
        //  their adjoint, which an owner that weighs by them sets before
        //  curvaturesAdjoint()
        mutable List<FixedList<scalar, 2>> spread_;
        mutable List<FixedList<scalar, 2>> dCdSpread_;

        //- The largest ring of each point's fit (empty: nRings_), which
        //  an owner sets (ringLimits())
        mutable labelList ringLimits_;


    // Work space of fitAt, kept from point to point (their lists made
    // anew at every point were the value's heap traffic)

        mutable adaptiveJetFit blend_;
        mutable jetFit fit_;
        mutable DynamicList<label> levels_;
        mutable DynamicList<label> kept_;
        mutable DynamicList<point> keptSamples_;
        mutable DynamicList<vector> dCdKeptSamples_;


    // Private Member Functions

        //- The fit at point i; false where it has none; sets
        //  orientationFramed_[pointi] and spread_[pointi].  With dCdH,
        //  dCdK or dCdSpread nonzero its adjoint is added to dCdEntries_
        //  (by the counting copy of the point) and to dCdOrientation;
        //  with diagnostics, the fit's entries of point i are set.
        bool fitAt
        (
            const label pointi,
            const vector& orientation,
            scalar& H,
            scalar& K,
            const scalar dCdH = 0,
            const scalar dCdK = 0,
            vector* dCdOrientation = nullptr,
            pointDiagnostics* diagnostics = nullptr,
            const FixedList<scalar, 2>& dCdSpread = FixedList<scalar, 2>(scalar(0))
        ) const;


protected:

    // What the estimator provides (curvatureEstimator)

        virtual void accumulate
        (
            const curvatureSurface& surface,
            const surfaceGeometry& geometry,
            const pointField& points,
            fieldBundle& ownSums
        );

        virtual void curvatures
        (
            const boolList& wanted,
            scalarField& H,
            scalarField& K
        ) const;

        virtual void curvaturesAdjoint
        (
            const boolList& wanted,
            const scalarField& dCdH,
            const scalarField& dCdK,
            vectorField& dCdUnitNormal,
            scalarField& dCdArea,
            fieldBundle& dCdOwnSums
        ) const;

        virtual void accumulateAdjoint
        (
            const curvatureSurface& surface,
            const surfaceGeometry& geometry,
            const pointField& points,
            const scalarField& dCdArea,
            const vectorField& dCdNormalSum,
            vectorField& dCdx
        ) const;

        //- Share 1, the fit's degree, rings, residual and directions
        virtual void diagnose(pointDiagnostics& diagnostics) const;


public:

    //- Runtime type information
    TypeName("fitted");


    // Static Member Functions

        //- The entries of fittedCoeffs that set the blend (degree auto):
        //  beta, threshold, redundancy
        static wordList blendKeywords();

        //- Every entry of fittedCoeffs
        static wordList keywordsOfCoeffs();


    // Constructors

        explicit fitted(const dictionary& dict);


    // Member Functions

        virtual wordList keywords() const;

        virtual string description() const;

        //- Too few samples in the rings for a fit
        virtual string noEstimateReason() const;

        label nRings() const { return nRings_; }

        //- The fits' diagnostics (share 1) at the fitted points of the
        //  last estimate, each fit oriented as given (the blend's)
        void fitDiagnostics
        (
            const boolList& fittedPoints,
            const vectorField& orientations,
            pointDiagnostics& diagnostics
        ) const;


    // The last estimate(), for an estimator made of this one (blended)

        //- The neighbourhoods and their entries' positions
        const surfaceNeighbourhoods& neighbourhoods() const
        {
            return *rings_;
        }
        const pointField& entryPositions() const { return entryPositions_; }

        //- dC/d(entry position), zeroed, for the next curvaturesAdjoint()
        //  to add to rather than start (accumulateAdjoint() takes it to the
        //  points): where an owner adds the adjoint of what it computed
        //  from the entries (a list of its own as long as the entries,
        //  made and added at every gradient, cost the default's gradient
        //  about a tenth of its time)
        vectorField& startEntryAdjoint() const;

        //- The spread's parts E_2^2, E_3^2 of each point's fits in the
        //  last estimate (adaptiveJetFit: the top-degree fits over rings 2
        //  and 3 and the blend; -1 without both, and with a fixed degree)
        const List<FixedList<scalar, 2>>& spreads() const { return spread_; }

        //- dC/dE_2^2 and dC/dE_3^2 at each point, for the next
        //  curvaturesAdjoint(): set by the owner that weighs by the
        //  spread (zero, or empty, if none does)
        List<FixedList<scalar, 2>>& spreadAdjoint() const
        {
            return dCdSpread_;
        }

        //- The largest ring of each point's fit, for the next
        //  curvatures() and its adjoint: set below rings by an owner that
        //  wants a fit of one side of a crease (blendedCurvature); empty
        //  for rings at every point
        labelList& ringLimits() const { return ringLimits_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace curvatureEstimators
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
