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
    Foam::jetFit

Description
    Curvature of a surface at a point from a local polynomial (jet) fit of
    its neighbourhood (Cazals and Pouget, "Estimating differential
    quantities using polynomial fitting of osculating jets", CAGD 22
    (2005) 121-146), with the exact reverse sweep of the fit.

    Input, plain arrays: the positions of the neighbourhood's points, the
    centre first; the ring of each (0 for the centre, 1-4 for its k-rings);
    an orientation vector, the side the normal must point to (the caller
    passes e.g. the cotangent area-vector sum turned out of the fluid, as
    curvatureFields' normal).  Every point is a sample as it is: a snapped
    hanging node or a polygon's point is just another sample.

    The fit:
    -# the samples of ring <= maxRing, with a weight per ring (default 1);
    -# the frame: the covariance normal of the samples (covarianceFrame),
       or a given normal (buildInFrame); where build() finds no
       covariance frame, the orientation's: on a ring stretched across
       the surface's bend (a 12:1 triangle strip around a tube) the
       samples spread less across the strip than the surface rises along
       it, so the smallest spread is a tangent's and the frame is
       rejected, while a graph of degree >= 2 over the orientation's
       tangent plane fits as well as over the covariance's (without it
       points of the accuracy benchmark's stretched tori had no fit over
       3 rings: doc/estimators.md);
    -# local coordinates (u, v, z) = R (p - p_0)/s, s the weighted RMS
       distance of the samples from the centre p_0 (preconditioning; the
       result does not depend on s);
    -# the weighted least-squares fit of z = sum_{i+j<=d} a_ij u^i v^j
       (d = 2, 3 or 4; (d + 1)(d + 2)/2 coefficients) by the normal
       equations B^T B a = B^T y (B the weighted monomials, y the weighted
       heights) and their Cholesky factor R; one factorisation of degree d
       gives every lower degree too (its leading block).  In the scaled
       coordinates the monomials are well conditioned (Test-jetFit
       -check exactness prints the condition number and the error:
       doc/estimators.md), so the squared condition of the normal
       equations costs only a few of sixteen digits; the
       residuals are taken explicitly (not as y^T y - g^T a, which
       cancels);
    -# the shape operator of the fitted graph above p_0's foot,
       f_u = a_10, f_v = a_01, f_uu = 2 a_20, f_uv = a_11, f_vv = 2 a_02
       (curvatureKernels::graphCurvature): H, K, k1 >= k2, the principal
       directions and the unit normal of the fit, which replaces the
       frame's.

    Sign: H > 0 where the surface bends towards the orientation (is convex
    seen from the side opposite to it): a sphere with the orientation
    towards its centre (out of the fluid for a sphere obstacle) has
    H = +1/R, as curvatureFields.

    Besides the curvature, each fit reports its residual (weighted RMS of
    the height residuals [m]), the condition number of the solve (of the
    triangular factor R in the 1-norm, ||R||_1 ||R^-1||_1, within a factor
    of the number of coefficients of the 2-norm one of B), and an error
    score: the estimated variance of the second fundamental form
    [1/m^2],
    \verbatim
        score = RSS/(n - m) (4 V(a_20) + 2 V(a_11) + 4 V(a_02)) + 1e-20/s^2
    \endverbatim
    with V the diagonal of (B^T B)^-1 (the coefficients' covariance per
    unit noise).  Misfit of a low degree shows in RSS as noise does, so
    the score grows with noise, with model error and with poor
    conditioning (stretched or too few samples); adaptiveJetFit weights
    fits by it.  It needs n > m; the floor keeps exact fits finite.

    The reverse sweep (adjoint) takes dC/dH, dC/dK (and dC/dscore) of a fit
    to dC/dx of every neighbourhood point, exactly: the adjoint of the
    least-squares solve (for a = B^+ y with residual r = y - B a and
    lambda = (B^T B)^-1 dC/da: dC/dB = r lambda^T - B lambda a^T,
    dC/dy = B lambda; Golub and Pereyra, SIAM J. Numer. Anal. 10 (1973);
    with dC/d(RSS) and dC/d(variance) by the envelope theorem and
    d(B^T B)^-1 = -(B^T B)^-1 (dB^T B + B^T dB)(B^T B)^-1),
    through the monomials to the local coordinates, through R to the
    frame's normal (a rotation by omega moves the local coordinates q_i by
    q_i x omega, so dC/domega = -sum q_i x dC/dq_i, and a rotation about
    the normal has no effect) and through covarianceFrame to the points.
    All the seeds of one build are swept together: dC/dq_i is w_i times
    the gradient at q_i of one polynomial, the least-squares problem's
    Lagrangian in the local coordinates (jetFit.C, sweepPolynomials).
    The scale s (but in the score's floor) and the tangents' choice are
    not differentiated: the results do not depend on them.  It is the
    derivative of the smooth function the fit is while the covariance's
    smallest eigenvalue is simple and the samples' selection fixed (it
    depends on the rings only, not on positions).

    Rejected (valid false, values zero): fewer samples than coefficients,
    no frame (neither the covariance's nor the orientation's, which is
    rejected only where zero or not finite), a rank-deficient system (a
    diagonal entry of R below 1e-7 of the largest: the normal equations
    resolve R to the root of the machine epsilon), non-finite input.

Usage
    \verbatim
    jetFit fit;
    jetFitResult result;
    if (fit.build(points, rings, orientation, 3, 4)) // 3 rings, degree 4
    {
        fit.solve(4, result);                        // or any degree <= 4
        fit.adjoint(result, dCdH, dCdK, 0, points, dCdx);
    }
    \endverbatim

SourceFiles
    jetFit.C

\*---------------------------------------------------------------------------*/

#ifndef jetFit_H
#define jetFit_H

#include "covarianceFrame.H"
#include "graphCurvature.H"
#include "FixedList.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Struct jetFitResult Declaration
\*---------------------------------------------------------------------------*/

//- One fit's values, and what its reverse sweep needs
struct jetFitResult
{
    bool valid = false;
    label degree = 0;
    label nSamples = 0;

    scalar H = 0;
    scalar K = 0;
    scalar k1 = 0;
    scalar k2 = 0;

    //- Unit normal of the fitted surface, towards the orientation
    vector normal = Zero;

    //- Unit principal directions of k1 and k2 (d1 x d2 = normal)
    vector direction1 = Zero;
    vector direction2 = Zero;

    //- Weighted RMS of the height residuals [m]
    scalar residual = 0;

    //- ||R||_1 ||R^-1||_1 of the solve
    scalar conditionNumber = 0;

    //- Estimated variance of the second fundamental form [1/m^2]
    //  (VGREAT where the fit has no redundant sample)
    scalar score = 0;

    //- Residual sum of squares in the scaled coordinates
    scalar rss = 0;

    //- Whether rss, residual and score are set (jetFit::solution)
    bool withResiduals = false;

    //- 4 V(a_20) + 2 V(a_11) + 4 V(a_02), V the diagonal of (B^T B)^-1,
    //  in the scaled coordinates
    scalar variance = 0;

    //- The coefficients in the scaled frame, by degree then power of v
    //  (21: degree 5, jetFit::maxDegree)
    FixedList<scalar, 21> coefficients;
};


/*---------------------------------------------------------------------------*\
                         Struct jetFitSeed Declaration
\*---------------------------------------------------------------------------*/

//- dC/d(the outputs of one solve), the input of the reverse sweep: the
//  coefficients, rss and variance in the scaled coordinates, and the
//  score's floor term 1e-20/s^2
struct jetFitSeed
{
    const jetFitResult* fit = nullptr;
    FixedList<scalar, 21> dCda = FixedList<scalar, 21>(Zero);
    scalar dCdRss = 0;
    scalar dCdVariance = 0;
    scalar dCdFloor = 0;
};


/*---------------------------------------------------------------------------*\
                           Class jetFit Declaration
\*---------------------------------------------------------------------------*/

class jetFit
{
public:

    //- What solve() gives
    enum class solution
    {
        //- H, K, the coefficients and the variance (the candidates of a
        //  blend that takes the noise from another fit)
        curvature,
        //- and the residuals: rss, residual and score
        residuals,
        //- and k1, k2, the normal, the principal directions and the
        //  condition number
        full
    };

    //- The highest degree
    static constexpr label maxDegree = 5;

    //- The highest ring
    static constexpr label maxRing = 4;

    //- Coefficients of a jet of this degree
    static constexpr label nCoefficients(const label degree)
    {
        return (degree + 1)*(degree + 2)/2;
    }


private:

    // Private Data

        //- Weight of the samples of each ring
        FixedList<scalar, maxRing + 1> ringWeights_;

        //- Indices of the samples in the points, their weights and the
        //  weights' roots
        DynamicList<label> samples_;
        DynamicList<scalar> weights_;
        DynamicList<scalar> weightRoots_;

        covarianceFrame frame_;

        //- The frame's normal came from the covariance
        bool covarianceNormal_;

        point origin_;
        scalar scale_;
        scalar weightSum_;

        //- Degree of the factorised system, its columns
        label degree_;
        label nColumns_;

        //- Leading columns of full rank
        label rank_;

        //- Scaled local coordinates of the samples
        DynamicList<scalar> u_;
        DynamicList<scalar> v_;
        DynamicList<scalar> z_;

        //- The weighted heights y and monomials B (n x nColumns,
        //  column-major)
        DynamicList<scalar> heights_;
        DynamicList<scalar> monomials_;

        //- The normal matrix's Cholesky factor R (B^T B = R^T R, upper
        //  triangular, column-major)
        DynamicList<scalar> upper_;

        //- B^T y = sum w phi z
        DynamicList<scalar> rhs_;

        //- R^-1 (nColumns x nColumns, column-major): the upper triangle of
        //  its leading rank columns (the rest is not set)
        DynamicList<scalar> inverseR_;

        //- Work space of solve(): the fitted heights
        mutable DynamicList<scalar> fittedHeights_;

        //- Work space of the reverse sweep: dC/d(local coordinates)
        mutable DynamicList<vector> dq_;


    // Private Member Functions

        //- Select the samples, frame them and factorise
        bool factorise
        (
            const UList<point>& points,
            const labelUList& rings,
            const label maxRing,
            const label degree
        );

        //- Local coordinates, monomials, normal equations, Cholesky, R^-1
        bool assemble(const UList<point>& points, const label degree);

        //- The residuals of the fit of these coefficients: rss, residual,
        //  score, and whether valid
        void solveResiduals(jetFitResult& result) const;

        //- x = R^-1 R^-T b over the leading m coefficients; b's entries
        //  outside firstNonzero to lastNonzero are zero (and not read)
        void normalSolve
        (
            const label m,
            const scalar* b,
            scalar* x,
            const label firstNonzero = 0,
            const label lastNonzero = labelMax
        ) const;


public:

    // Constructors

        //- Uniform ring weights
        jetFit();


    // Member Functions

        //- Select the samples of ring <= maxRing, take their covariance
        //  frame (the orientation's where it is rejected: then the
        //  adjoint needs dCdFrameNormal) and factorise the system of
        //  this degree; false if the fit is rejected
        bool build
        (
            const UList<point>& points,
            const labelUList& rings,
            const vector& orientation,
            const label maxRing,
            const label degree
        );

        //- The same in the frame of a given normal (not differentiated
        //  here: the adjoint returns dC/d(frameNormal))
        bool buildInFrame
        (
            const UList<point>& points,
            const labelUList& rings,
            const vector& frameNormal,
            const vector& orientation,
            const label maxRing,
            const label degree
        );

        //- The fit of this degree (at most the built one); false if
        //  rejected.  In part, only what a blend of fits weighs them by
        //  (the rest is describe()'s)
        bool solve
        (
            const label degree,
            jetFitResult& result,
            const solution parts = solution::full
        ) const;

        //- The rest of a fit solve() gave in part, from its coefficients
        //  (of this build)
        void describe(jetFitResult& result) const;

        //- The seed of a solve's result from dC/dH, dC/dK and dC/dscore
        //  (the scale s is not differentiated but in the floor: the rest
        //  does not depend on it)
        jetFitSeed seed
        (
            const jetFitResult& result,
            const scalar dCdH,
            const scalar dCdK,
            const scalar dCdScore
        ) const;

        //- Add dC/dx to dCdx (the size of points, as given to build) from
        //  the seeds of solves of this build; with buildInFrame, or a
        //  build in the orientation's frame (inCovarianceFrame() false),
        //  dC/d(the unit frame normal) (its tangential part) is added to
        //  dCdFrameNormal instead, which must then be given
        void adjoint
        (
            const UList<jetFitSeed>& seeds,
            const UList<point>& points,
            UList<vector>& dCdx,
            vector* dCdFrameNormal = nullptr
        ) const;

        //- The same for one result from dC/dH, dC/dK and dC/dscore
        void adjoint
        (
            const jetFitResult& result,
            const scalar dCdH,
            const scalar dCdK,
            const scalar dCdScore,
            const UList<point>& points,
            UList<vector>& dCdx,
            vector* dCdFrameNormal = nullptr
        ) const;

        //- The score's floor: 1e-20/s^2 [1/m^2]
        scalar scoreFloor() const;

        //- Whether the frame is the samples' covariance frame (false
        //  after buildInFrame, or build's fallback to the orientation)
        bool inCovarianceFrame() const { return covarianceNormal_; }

        //- Number of selected samples
        label nSamples() const { return samples_.size(); }

        //- The frame
        const covarianceFrame& frame() const { return frame_; }

        //- The weighted RMS distance of the samples from the centre
        scalar scale() const { return scale_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
