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
    Foam::adaptiveJetFit

Description
    The degree (2-4, or 2-5 with maxDegree 5) and neighbourhood (1-4
    rings) of a jet fit chosen per point from the data: a blend of the
    fits (jetFit) of every degree and ring set that has enough samples,
    each weighted by an estimate of its mean squared error (MSE) of the
    second fundamental form,
    \verbatim
        w_c = mse_c^-beta / sum_c' mse_c'^-beta              (beta = 2)
        H   = sum_c w_c H_c,   K = sum_c w_c K_c
        mse_c  = V_c + P(D_c - t (V_ref + V_c), 0.1 V_c)     (t = 1)
    \endverbatim
    -# V_c, the variance: sigma^2 (4 V(a_20) + 2 V(a_11) + 4 V(a_02))
       (jetFit's variance), with the noise estimate sigma^2 = RSS/(n - m)
       of the ring set's top degree (the least model error of its fits);
       it grows with noise, with poor conditioning (stretched or few
       samples) and with the top degree's misfit;
    -# the bias: D_c, the squared distance of the fit's second fundamental
       form to a reference, 2 dH^2 + dK^2/(k1^2 + k2^2 + V_ref) (from H
       and K: the ring sets' frames differ), the reference being the
       inverse-variance mean of the highest degree's fits (the least
       bias), less t times the variance of that distance;
       P(x, e) = (x + sqrt(x^2 + e^2))/2 is a smooth positive part.
    Where the surface is clean, the fits of a low degree are far from the
    reference and those of the highest degree on the smallest rings have
    the least residual: they win; where it is noisy, the distances are
    within the variances, and the low degrees over many samples win by
    their variance.  So the blend stays near the best fixed degree and
    ring set of each case without being told the noise, where every fixed
    choice is far off somewhere (doc/estimators.md, tests/test_jetFit.py).

    A fit is a candidate where its samples exceed its coefficients by at
    least `redundancy` (default 3: the noise estimate needs a few degrees
    of freedom): degree 2 needs 9 samples, 3 needs 13, 4 needs 18 (a
    1-ring of valence 8, a 2-ring of valence 6 for degree 4); degree 5
    needs 28, below.

    The reference is the inverse-variance mean of the ring sets' top
    fits of degree 4 and above (of the highest degree where none reaches
    4).  With maxDegree 4 (the default) these are the degree-4 fits.
    With 5, they are the 3-ring degree-5 fit and the 2-ring degree-4
    fit (2 rings seldom have the samples of degree 5): either is the less
    biased, depending on the surface (on a sphere the 2-ring degree-4
    fit is 4 times closer than the 3-ring degree-5 one, on the tori the
    degree-5 fit shows the degree-4 fits' bias), so neither is left out.
    The variance of the top degree, from its residual as if that were
    noise, overstates its error on clean surfaces by orders of magnitude
    (on symmetric stencils the degree-5 truncation does not alias into
    a_20, a_11, a_02), so that against a reference of their own degree
    the 2- and 3-ring degree-4 fits are blended as if equally good;
    against degree 5 the 3-ring fit's bias shows (tests/test_fitted.py,
    and the benchmark numbers in the commit that added it).  Degree 5
    comes in only where the samples determine it: it needs 7 samples
    beyond its 21 coefficients (with 3, the 2-rings of 24-30 points of
    quads and snapped polygons admit it, and its noise estimate of 3-4
    degrees of freedom falls 10 times below the degree-4 fit's), and its
    variance factor (jetFit's variance at unit noise) may be at most 6
    times the degree-4 fit's, else the degree-4 fit is the ring set's top
    (on the fans and strips of a CAD export the ratio reaches 40-1000 and
    the degree-5 curvature is several times off; on regular rings it is
    1-3 at the median and up to 6, up to 9 on stretched triangles).
    Which candidates there are depends on the rings' sizes (valence) and,
    through that bound, on the positions.  Every ring set is fitted once
    at its highest candidate degree; the lower degrees come from the same
    factorisation.

    The blend is a smooth function of the points wherever each candidate
    is (jetFit: a simple smallest covariance eigenvalue), so its exact
    reverse sweep is the sum of the candidates' sweeps, seeded with dC/dH
    and dC/dK through the weights, the variances (residuals and
    conditioning), the distances and the reference; a ring set whose
    covariance frame is rejected is fitted in the orientation's frame
    (jetFit), and the blend then depends on the orientation too
    (usesOrientation(); its adjoint adds dC/d(orientation)).  It is not
    differentiable where a candidate appears or disappears (a solve
    turning rank-deficient, a degree-5 fit's variance factor crossing 6
    times the degree-4 fit's) or a ring set's frame switches between the
    covariance's and the orientation's (covarianceFrame: no dominant
    plane, or a normal nearly perpendicular to the orientation).
    Where the fits are nearly exact the weights turn over displacements of
    order 1e-6 of the spacing (the MSEs are squares of tiny biases): the
    derivative is exact there but changes fast.  k1, k2 follow from the
    blended H and K; the normal and principal directions, residual,
    condition number, degree and samples are the dominant candidate's
    (largest weight), the score its MSE.

    The spread, a measure of the blend's own error for an estimator that
    weighs it against another (blendedCurvature), comes in two parts,
    \verbatim
        E_2^2 = |X - X_2|^2,    E_3^2 = |X_2 - X_3|^2 + |X - X_3|^2
    \endverbatim
    with X_2, X_3 the compared measures (curvatureKernels::
    comparedCurvatures: the total curvature k1^2 + k2^2 of eq. 5.7, the
    root clamped where H^2 < K, and H^2) of the fits of the highest
    degree up to 4 over rings 2 and 3 (degree 4 where their samples
    allow it, also with maxDegree 5) and X the blend's: where the surface is resolved the two fits differ by about
    the larger one's truncation error, so E is of the order of the
    fits' error or above it (and of the noise where that dominates); -1
    without both fits; the caller weighs the two (the 3-ring fit's error
    is the larger one, by more where the rings are coarse).  Their adjoint
    (dC/dE_2^2, dC/dE_3^2 in adjoint) is the fits' sweeps seeded through
    X_2, X_3 and the blend's H and K.

Usage
    \verbatim
    adaptiveJetFit fit;
    adaptiveJetFitResult result;
    if (fit.estimate(points, rings, orientation, result))
    {
        fit.adjoint(dCdH, dCdK, points, dCdx, &dCdOrientation);
    }
    \endverbatim

SourceFiles
    adaptiveJetFit.C

\*---------------------------------------------------------------------------*/

#ifndef adaptiveJetFit_H
#define adaptiveJetFit_H

#include "jetFit.H"
#include "principalCurvatures.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Struct adaptiveJetFitResult Declaration
\*---------------------------------------------------------------------------*/

struct adaptiveJetFitResult
{
    //- The blended H, K, k1, k2; the dominant candidate's other values
    jetFitResult fit;

    //- Weighted means of the candidates' degrees and rings
    scalar meanDegree = 0;
    scalar meanRing = 0;

    //- Ring of the dominant candidate, and the candidates' number
    label ring = 0;
    label nCandidates = 0;

    //- The spread's parts E_2^2, E_3^2 of the fits (degree up to 4) over rings
    //  2 and 3 and the blend (adaptiveJetFit); -1 without both fits
    FixedList<scalar, 2> spread = FixedList<scalar, 2>(scalar(-1));
};


/*---------------------------------------------------------------------------*\
                        Class adaptiveJetFit Declaration
\*---------------------------------------------------------------------------*/

class adaptiveJetFit
{
public:

    //- One fit in the blend
    struct candidate
    {
        label ring = 0;
        jetFitResult fit;

        //- Index of its ring set's top-degree candidate
        label top = 0;

        //- Part of the reference (of the highest degree)
        bool reference = false;

        //- The ring set's noise estimate rss_top/(n - m_top) (scaled)
        scalar noise = 0;

        //- Variance, squared distance to the reference, mean squared
        //  error estimate [1/m^2]
        scalar variance = 0;
        scalar distance = 0;
        scalar mse = 0;

        scalar weight = 0;
    };


private:

    // Private Data

        //- Exponent beta of the mean squared errors in the weights
        scalar exponent_;

        //- A distance to the reference counts as bias beyond this
        //  multiple of the variances
        scalar threshold_;

        //- Samples in excess of the coefficients a candidate needs
        label redundancy_;

        //- The candidates' highest degree
        label maxDegree_;

        //- The fits of rings 1-4
        FixedList<jetFit, jetFit::maxRing> fits_;

        DynamicList<candidate> candidates_;

        //- The blended values
        scalar H_;
        scalar K_;

        //- The spread's parts (-1 without them) and its two candidates
        FixedList<scalar, 2> spread_;
        FixedList<label, 2> spreadCandidates_;

        //- The reference's H, K and variance
        scalar referenceH_;
        scalar referenceK_;
        scalar referenceVariance_;

        //- Work space of adjoint(), kept from call to call (a blend
        //  reused from point to point allocates nothing)
        struct sweepSpace
        {
            DynamicList<scalar> candidateH;
            DynamicList<scalar> candidateK;
            DynamicList<scalar> dCdVariance;
            DynamicList<jetFitSeed> seeds;
            DynamicList<jetFitSeed> ringSeeds;
        };
        mutable sweepSpace sweep_;


    // Private Member Functions

        //- The compared measures X (curvatureKernels::comparedCurvatures)
        //  of the blend and of the spread's two fits, and dX/dH, dX/dK
        void spreadCurvatures
        (
            FixedList<curvatureKernels::comparedCurvatureList, 3>& X,
            FixedList<curvatureKernels::comparedCurvatureList, 3>& dXdH,
            FixedList<curvatureKernels::comparedCurvatureList, 3>& dXdK
        ) const;


public:

    // Static Data Members

        //- The defaults: beta = 2, t = 1, redundancy 3, candidates up to
        //  degree 4 (the estimators' coefficients beta, threshold,
        //  redundancy and maxDegree)
        static constexpr scalar defaultExponent = 2;
        static constexpr scalar defaultThreshold = 1;
        static constexpr label defaultRedundancy = 3;
        static constexpr label defaultMaxDegree = 4;


    // Constructors

        //- From beta, t, the redundancy and the candidates' highest degree
        //  (2 to jetFit::maxDegree)
        explicit adaptiveJetFit
        (
            const scalar exponent = defaultExponent,
            const scalar threshold = defaultThreshold,
            const label redundancy = defaultRedundancy,
            const label maxDegree = defaultMaxDegree
        );


    // Member Functions

        //- The blend at the centre points[0]; false if no candidate
        bool estimate
        (
            const UList<point>& points,
            const labelUList& rings,
            const vector& orientation,
            adaptiveJetFitResult& result
        );

        //- Add dC/dx to dCdx from dC/dH, dC/dK and dC/d(the spread's
        //  parts), after estimate; and dC/d(orientation) to
        //  dCdOrientation, which must be given if usesOrientation() (a fit
        //  in the orientation's frame: jetFit)
        void adjoint
        (
            const scalar dCdH,
            const scalar dCdK,
            const UList<point>& points,
            UList<vector>& dCdx,
            vector* dCdOrientation = nullptr,
            const FixedList<scalar, 2>* dCdSpread = nullptr
        ) const;

        //- Whether a candidate of the last estimate is fitted in the
        //  orientation's frame (its covariance frame rejected: jetFit),
        //  so that the blend depends on the orientation's direction
        bool usesOrientation() const;

        //- The candidates of the last estimate, with their weights
        const DynamicList<candidate>& candidates() const
        {
            return candidates_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
