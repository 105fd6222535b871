/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "adaptiveJetFit.H"
#include "principalCurvatures.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Foam::scalar;
using Foam::label;

//- The spread's fits: the highest degree up to spreadDegree over rings 2
//  and 3
constexpr label spreadRings[2] = {2, 3};
constexpr label spreadDegree = 4;

//- The reference: the ring sets' top fits of this degree and above
constexpr label referenceDegree = 4;

//- Samples in excess of its 21 coefficients a degree-5 fit needs at the
//  least (with redundancy 3 it would come with the 2-rings of 24-30
//  samples of quads and snapped polygons, where its noise estimate of 3-4
//  degrees of freedom falls 10 times below the degree-4 fit's)
constexpr label degreeFiveRedundancy = 7;

//- A degree-5 fit is its ring set's top only where its variance factor
//  (jetFit's variance at unit noise) is at most this multiple of the
//  degree-4 fit's: beyond, its six further coefficients are not
//  determined by the samples (the fans and strips of the accuracy
//  benchmark's CAD exports: a median of 2-30, up to 40-1000, the fit's
//  curvature off by several times the exact one; on regular rings 1-3 at
//  the median and up to 6, up to 9 on stretched triangles)
constexpr scalar degreeFiveInflation = 6;

//- Scale of the smooth positive part, relative to the candidate's
//  variance (at 0 it adds half of that)
constexpr scalar smoothing = 0.1;

//- Smooth max(x, 0) on the scale eps: (x + sqrt(x^2 + eps^2))/2, and its
//  derivatives
inline scalar positivePart(const scalar x, const scalar eps)
{
    return 0.5*(x + ::sqrt(x*x + eps*eps));
}

inline scalar positivePartDx(const scalar x, const scalar eps)
{
    return 0.5*(1 + x/::sqrt(x*x + eps*eps));
}

inline scalar positivePartDeps(const scalar x, const scalar eps)
{
    return 0.5*eps/::sqrt(x*x + eps*eps);
}


//- Squared distance of two second fundamental forms from their H and K
//  (the frames of different ring sets differ): 2 dH^2 + dK^2/den,
//  den = P(T, eps) + eps, T = 2 (H1^2 + H2^2) - (K1 + K2) the mean of
//  k1^2 + k2^2; exact for dk1 = -dk2 at a saddle point, twice it for
//  dk1 = dk2 at an umbilic; and its derivatives
struct curvatureDistance
{
    scalar value;
    scalar dH1, dK1, dH2, dK2, dEps;

    curvatureDistance
    (
        const scalar H1, const scalar K1,
        const scalar H2, const scalar K2,
        const scalar eps
    )
    {
        const scalar T = 2*(H1*H1 + H2*H2) - (K1 + K2);
        const scalar den = positivePart(T, eps) + eps;
        const scalar dH = H1 - H2;
        const scalar dK = K1 - K2;
        value = 2*dH*dH + dK*dK/den;

        const scalar dDen = -dK*dK/(den*den);
        const scalar dT = dDen*positivePartDx(T, eps);
        dH1 = 4*dH + 4*H1*dT;
        dH2 = -4*dH + 4*H2*dT;
        dK1 = 2*dK/den - dT;
        dK2 = -2*dK/den - dT;
        dEps = dDen*(positivePartDeps(T, eps) + 1);
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

constexpr Foam::scalar Foam::adaptiveJetFit::defaultExponent;
constexpr Foam::scalar Foam::adaptiveJetFit::defaultThreshold;
constexpr Foam::label Foam::adaptiveJetFit::defaultRedundancy;
constexpr Foam::label Foam::adaptiveJetFit::defaultMaxDegree;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::adaptiveJetFit::adaptiveJetFit
(
    const scalar exponent,
    const scalar threshold,
    const label redundancy,
    const label maxDegree
)
:
    exponent_(exponent),
    threshold_(threshold),
    redundancy_(redundancy),
    maxDegree_(min(max(maxDegree, label(2)), jetFit::maxDegree)),
    H_(0),
    K_(0),
    spread_(scalar(-1)),
    spreadCandidates_(-1),
    referenceH_(0),
    referenceK_(0),
    referenceVariance_(0)
{}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::adaptiveJetFit::spreadCurvatures
(
    FixedList<curvatureKernels::comparedCurvatureList, 3>& X,
    FixedList<curvatureKernels::comparedCurvatureList, 3>& dXdH,
    FixedList<curvatureKernels::comparedCurvatureList, 3>& dXdK
) const
{
    X[0] = curvatureKernels::comparedCurvatures(H_, K_, dXdH[0], dXdK[0]);
    for (label i = 0; i < 2; ++i)
    {
        const jetFitResult& fit = candidates_[spreadCandidates_[i]].fit;
        X[i + 1] = curvatureKernels::comparedCurvatures
        (
            fit.H, fit.K, dXdH[i + 1], dXdK[i + 1]
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::adaptiveJetFit::estimate
(
    const UList<point>& points,
    const labelUList& rings,
    const vector& orientation,
    adaptiveJetFitResult& result
)
{
    result = adaptiveJetFitResult();
    candidates_.clear();
    spread_ = scalar(-1);
    spreadCandidates_ = -1;

    // Samples of each ring set (they depend on the rings only)
    FixedList<label, jetFit::maxRing + 1> perRing(0);
    forAll(rings, i)
    {
        if (rings[i] >= 0 && rings[i] <= jetFit::maxRing)
        {
            ++perRing[rings[i]];
        }
    }

    label nSamples = perRing[0];
    label highestDegree = 0;
    for (label ring = 1; ring <= jetFit::maxRing; ++ring)
    {
        nSamples += perRing[ring];
        if (!perRing[ring])
        {
            break;
        }

        label degree = maxDegree_;
        while
        (
            degree >= 2
         && nSamples
          < jetFit::nCoefficients(degree)
          + (degree == 5 ? max(redundancy_, degreeFiveRedundancy) : redundancy_)
        )
        {
            --degree;
        }
        jetFit& fit = fits_[ring - 1];
        if (degree < 2 || !fit.build(points, rings, orientation, ring, degree))
        {
            continue;
        }

        // The top degree first: its residual is the ring set's noise
        // estimate (the least model error of its degrees).  Where the
        // samples do not determine it (a rim's points on a few lines
        // across it) the next lower degree of the same factorisation is
        // the top.
        candidate top;
        top.ring = ring;
        top.top = candidates_.size();
        while
        (
            degree >= 2
         && !fit.solve(degree, top.fit, jetFit::solution::residuals)
        )
        {
            --degree;
        }
        if (degree < 2)
        {
            continue;
        }
        jetFitResult four;
        const bool solvedFour =
            degree == 5 && fit.solve(4, four, jetFit::solution::residuals);
        if
        (
            solvedFour
         && top.fit.variance > degreeFiveInflation*four.variance
        )
        {
            top.fit = four;
            degree = 4;
        }
        const scalar s2 = sqr(fit.scale());
        top.noise =
            top.fit.rss/(top.fit.nSamples - jetFit::nCoefficients(degree));
        top.variance = top.noise*top.fit.variance/s2 + fit.scoreFloor();
        candidates_.append(top);
        highestDegree = max(highestDegree, degree);

        for (label d = 2; d < degree; ++d)
        {
            candidate c;
            c.ring = ring;
            c.top = top.top;
            c.noise = top.noise;
            // (the degree-4 fit of a degree-5 top is solved above)
            const bool reused = d == 4 && solvedFour;
            if (reused)
            {
                c.fit = four;
            }
            if (reused || fit.solve(d, c.fit, jetFit::solution::curvature))
            {
                c.variance = c.noise*c.fit.variance/s2 + fit.scoreFloor();
                candidates_.append(c);
            }
        }
    }

    if (candidates_.empty())
    {
        return false;
    }

    // The reference: the inverse-variance mean of the ring sets' top fits
    // of degree 4 and above, or of the highest degree's below that (the
    // least bias; a 2-ring degree-4 fit and a 3-ring degree-5 one are
    // either the less biased, depending on the surface)
    const label lowestReference = min(referenceDegree, highestDegree);
    scalar inverseSum = 0;
    forAll(candidates_, ci)
    {
        candidate& c = candidates_[ci];
        c.reference = c.top == ci && c.fit.degree >= lowestReference;
        if (c.reference)
        {
            inverseSum += 1/c.variance;
        }
    }
    referenceVariance_ = 1/inverseSum;
    referenceH_ = 0;
    referenceK_ = 0;
    for (const candidate& c : candidates_)
    {
        if (c.reference)
        {
            referenceH_ += referenceVariance_/c.variance*c.fit.H;
            referenceK_ += referenceVariance_/c.variance*c.fit.K;
        }
    }

    // mse = V + bias^2, bias^2 = P(D - threshold (V_ref + V), 0.1 V)
    for (candidate& c : candidates_)
    {
        const curvatureDistance D
        (
            c.fit.H, c.fit.K, referenceH_, referenceK_, referenceVariance_
        );
        c.distance = D.value;
        c.mse =
            c.variance
          + positivePart
            (
                c.distance - threshold_*(referenceVariance_ + c.variance),
                smoothing*c.variance
            );
    }

    // w_c ~ mse_c^-beta, taken in logarithms
    scalar largest = -VGREAT;
    for (const candidate& c : candidates_)
    {
        largest = max(largest, -exponent_*::log(c.mse));
    }
    scalar weightSum = 0;
    for (candidate& c : candidates_)
    {
        c.weight = ::exp(-exponent_*::log(c.mse) - largest);
        weightSum += c.weight;
    }

    H_ = 0;
    K_ = 0;
    label dominant = 0;
    forAll(candidates_, ci)
    {
        candidate& c = candidates_[ci];
        c.weight /= weightSum;
        H_ += c.weight*c.fit.H;
        K_ += c.weight*c.fit.K;
        result.meanDegree += c.weight*c.fit.degree;
        result.meanRing += c.weight*c.ring;
        if (c.weight > candidates_[dominant].weight)
        {
            dominant = ci;
        }
    }

    // The candidates were solved without their principal frames and
    // condition numbers, which only the reported fit needs; its ring
    // set's fit is still built
    result.fit = candidates_[dominant].fit;
    fits_[candidates_[dominant].ring - 1].describe(result.fit);
    result.fit.score = candidates_[dominant].mse;
    result.ring = candidates_[dominant].ring;
    result.nCandidates = candidates_.size();
    result.fit.H = H_;
    result.fit.K = K_;
    const scalar root = ::sqrt(max(H_*H_ - K_, scalar(0)));
    result.fit.k1 = H_ + root;
    result.fit.k2 = H_ - root;

    // The spread E^2 of the fits of the highest degree up to 4 over rings
    // 2 and 3 and the blend (with maxDegree 5 too: blendedCurvature's
    // constants were chosen on those)
    forAll(candidates_, ci)
    {
        const candidate& c = candidates_[ci];
        for (label i = 0; i < 2; ++i)
        {
            const label best = spreadCandidates_[i];
            if
            (
                c.ring == spreadRings[i]
             && c.fit.degree <= spreadDegree
             && (best < 0 || c.fit.degree > candidates_[best].fit.degree)
            )
            {
                spreadCandidates_[i] = ci;
            }
        }
    }
    if (spreadCandidates_[0] >= 0 && spreadCandidates_[1] >= 0)
    {
        FixedList<curvatureKernels::comparedCurvatureList, 3> X, dXdH, dXdK;
        spreadCurvatures(X, dXdH, dXdK);
        spread_ = scalar(0);
        forAll(X[0], j)
        {
            spread_[0] += sqr(X[0][j] - X[1][j]);
            spread_[1] += sqr(X[1][j] - X[2][j]) + sqr(X[0][j] - X[2][j]);
        }
    }
    result.spread = spread_;
    return true;
}


void Foam::adaptiveJetFit::adjoint
(
    const scalar dCdH,
    const scalar dCdK,
    const UList<point>& points,
    UList<vector>& dCdx,
    vector* dCdOrientation,
    const FixedList<scalar, 2>* dCdSpread
) const
{
    const label nCandidates = candidates_.size();

    // dC/d(each candidate's H, K and variance V)
    DynamicList<scalar>& candidateH = sweep_.candidateH;
    DynamicList<scalar>& candidateK = sweep_.candidateK;
    DynamicList<scalar>& dCdVariance = sweep_.dCdVariance;
    for (DynamicList<scalar>* list : {&candidateH, &candidateK, &dCdVariance})
    {
        list->setSize(nCandidates);
        *list = Zero;
    }

    // The spread: through the two fits' and the blend's compared measures
    scalar dCdBlendH = dCdH;
    scalar dCdBlendK = dCdK;
    if (dCdSpread && spread_[0] >= 0)
    {
        // E_2^2 = |X - X_2|^2, E_3^2 = |X_2 - X_3|^2 + |X - X_3|^2
        FixedList<curvatureKernels::comparedCurvatureList, 3> X, dXdH, dXdK;
        spreadCurvatures(X, dXdH, dXdK);
        const scalar d2 = (*dCdSpread)[0];
        const scalar d3 = (*dCdSpread)[1];
        forAll(X[0], j)
        {
            const scalar d01 = X[0][j] - X[1][j];
            const scalar d02 = X[0][j] - X[2][j];
            const scalar d12 = X[1][j] - X[2][j];
            const FixedList<scalar, 3> dCdX
            ({
                2*d2*d01 + 2*d3*d02,
                -2*d2*d01 + 2*d3*d12,
                -2*d3*(d12 + d02)
            });
            dCdBlendH += dCdX[0]*dXdH[0][j];
            dCdBlendK += dCdX[0]*dXdK[0][j];
            for (label i = 0; i < 2; ++i)
            {
                candidateH[spreadCandidates_[i]] += dCdX[i + 1]*dXdH[i + 1][j];
                candidateK[spreadCandidates_[i]] += dCdX[i + 1]*dXdK[i + 1][j];
            }
        }
    }
    scalar dCdRefH = 0;
    scalar dCdRefK = 0;
    scalar dCdRefVariance = 0;

    forAll(candidates_, ci)
    {
        const candidate& c = candidates_[ci];

        // H = sum w_c H_c with w_c = e^(l_c)/sum e^(l), l_c = -beta log
        // mse_c: dw_c = w_c (dl_c - sum_j w_j dl_j), so
        // dC/dl_c = w_c (dC/dH (H_c - H) + dC/dK (K_c - K))
        candidateH[ci] += c.weight*dCdBlendH;
        candidateK[ci] += c.weight*dCdBlendK;
        const scalar dCdl =
            c.weight
           *(dCdBlendH*(c.fit.H - H_) + dCdBlendK*(c.fit.K - K_));
        const scalar dCdMse = -exponent_*dCdl/c.mse;

        // mse = V + P(x, 0.1 V), x = D - threshold (V_ref + V)
        const scalar x =
            c.distance - threshold_*(referenceVariance_ + c.variance);
        const scalar Px = positivePartDx(x, smoothing*c.variance);
        const scalar Peps = positivePartDeps(x, smoothing*c.variance);
        dCdVariance[ci] +=
            dCdMse*(1 - threshold_*Px + smoothing*Peps);
        dCdRefVariance -= dCdMse*threshold_*Px;

        const curvatureDistance D
        (
            c.fit.H, c.fit.K, referenceH_, referenceK_, referenceVariance_
        );
        const scalar dCdD = dCdMse*Px;
        candidateH[ci] += dCdD*D.dH1;
        candidateK[ci] += dCdD*D.dK1;
        dCdRefH += dCdD*D.dH2;
        dCdRefK += dCdD*D.dK2;
        dCdRefVariance += dCdD*D.dEps;
    }

    // The reference: H_ref = sum (V_ref/V_r) H_r, V_ref = 1/sum (1/V_r);
    // dV_ref/dV_r = (V_ref/V_r)^2,
    // dH_ref/dV_r = (V_ref/V_r^2)(V_ref (H_ref/V_ref) ... ) = (V_ref/V_r^2)
    // (H_ref - H_r)
    forAll(candidates_, ri)
    {
        const candidate& r = candidates_[ri];
        if (!r.reference)
        {
            continue;
        }
        const scalar share = referenceVariance_/r.variance;
        candidateH[ri] += dCdRefH*share;
        candidateK[ri] += dCdRefK*share;
        dCdVariance[ri] +=
            dCdRefVariance*sqr(share)
          + (dCdRefH*(referenceH_ - r.fit.H) + dCdRefK*(referenceK_ - r.fit.K))
           *share/r.variance;
    }

    // V_c = noise variance_c/s^2 + floor, noise = rss_top/(n - m_top);
    // the seeds of each solve
    DynamicList<jetFitSeed>& seeds = sweep_.seeds;
    seeds.setSize(nCandidates);
    seeds = jetFitSeed();
    forAll(candidates_, ci)
    {
        const candidate& c = candidates_[ci];
        const candidate& top = candidates_[c.top];
        const jetFit& fit = fits_[c.ring - 1];
        const scalar s2 = sqr(fit.scale());
        const label redundant =
            top.fit.nSamples - jetFit::nCoefficients(top.fit.degree);

        jetFitSeed& seed = seeds[ci];
        const jetFitSeed curvature
        (
            fit.seed(c.fit, candidateH[ci], candidateK[ci], 0)
        );
        seed.fit = &c.fit;
        for (label j = 0; j < seed.dCda.size(); ++j)
        {
            seed.dCda[j] += curvature.dCda[j];
        }
        seed.dCdVariance += dCdVariance[ci]*c.noise/s2;
        seeds[c.top].dCdRss += dCdVariance[ci]*c.fit.variance/(s2*redundant);
        seed.dCdFloor += dCdVariance[ci];
    }

    // Each ring set's sweep once, with the seeds of its degrees
    for (label ring = 1; ring <= jetFit::maxRing; ++ring)
    {
        DynamicList<jetFitSeed>& ringSeeds = sweep_.ringSeeds;
        ringSeeds.clear();
        forAll(candidates_, ci)
        {
            if (candidates_[ci].ring == ring)
            {
                ringSeeds.append(seeds[ci]);
            }
        }
        if (ringSeeds.size())
        {
            fits_[ring - 1].adjoint
            (
                ringSeeds, points, dCdx, dCdOrientation
            );
        }
    }
}


bool Foam::adaptiveJetFit::usesOrientation() const
{
    for (const candidate& c : candidates_)
    {
        if (!fits_[c.ring - 1].inCovarianceFrame())
        {
            return true;
        }
    }
    return false;
}

// ************************************************************************* //
