/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "jetFit.H"

#include <Eigen/Core>

#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Foam::label;
using Foam::scalar;

//- The monomials u^(g-q) v^q (degree g = 0..d, q = 0..g) at (u, v),
//  each passed to store(k, value) in turn.  Written out degree by degree
//  and the values kept in registers: it runs for every sample of every
//  fit; a loop over the degrees made the default's value 8-10 % slower,
//  and monomials stored to an array and read back as pairs for the fit's
//  matrix (before the stores had landed) cost a tenth of its assembly.
template<class Store>
inline void forEachMonomial
(
    const label degree,
    const scalar u,
    const scalar v,
    const Store& store
)
{
    const scalar uu = u*u;
    const scalar uv = u*v;
    const scalar vv = v*v;
    store(0, scalar(1));
    store(1, u);
    store(2, v);
    store(3, uu);
    store(4, uv);
    store(5, vv);
    if (degree < 3)
    {
        return;
    }
    const scalar uuu = uu*u;
    const scalar uuv = uu*v;
    const scalar uvv = uv*v;
    const scalar vvv = vv*v;
    store(6, uuu);
    store(7, uuv);
    store(8, uvv);
    store(9, vvv);
    if (degree < 4)
    {
        return;
    }
    const scalar u4 = uuu*u;
    const scalar u3v = uuu*v;
    const scalar u2v2 = uuv*v;
    const scalar uv3 = uvv*v;
    const scalar v4 = vvv*v;
    store(10, u4);
    store(11, u3v);
    store(12, u2v2);
    store(13, uv3);
    store(14, v4);
    if (degree < 5)
    {
        return;
    }
    store(15, u4*u);
    store(16, u4*v);
    store(17, u3v*v);
    store(18, u2v2*v);
    store(19, uv3*v);
    store(20, v4*v);
}


//- The exponents (p, q) of coefficient k's monomial u^p v^q, in
//  forEachMonomial's order
constexpr label powerOfU[21] =
    {0, 1, 0, 2, 1, 0, 3, 2, 1, 0, 4, 3, 2, 1, 0, 5, 4, 3, 2, 1, 0};
constexpr label powerOfV[21] =
    {0, 0, 1, 0, 1, 2, 0, 1, 2, 3, 0, 1, 2, 3, 4, 0, 1, 2, 3, 4, 5};


//- Where entry (j, k) of the normal equations is among the moments
//  mu[p][q] (flat, rows of 2 maxDegree + 1): the moment of
//  u^(p_j + p_k) v^(q_j + q_k), looked up rather than computed from the
//  powers for each of the 120 entries of every fit
struct normalMomentOffsets
{
    static constexpr label size =
        Foam::jetFit::nCoefficients(Foam::jetFit::maxDegree);

    label offset[size][size];

    normalMomentOffsets()
    {
        for (label k = 0; k < size; ++k)
        {
            for (label j = 0; j < size; ++j)
            {
                offset[k][j] =
                    (powerOfU[j] + powerOfU[k])*(2*Foam::jetFit::maxDegree + 1)
                  + powerOfV[j] + powerOfV[k];
            }
        }
    }
};

const normalMomentOffsets normalMoments;


//- The samples' weighted moments mu_pq = sum_i w_i u_i^p v_i^q
//  (p + q <= 2d) and height moments sum_i w_i z_i u_i^p v_i^q (p + q <= d)
//  added to moments and heightMoments.  Two samples at a time, one in each
//  lane of a pair (Eigen::Array2d: packed arithmetic wherever Eigen
//  vectorises), the even and the odd samples' sums added at the end: a
//  sample at a time, each of the 60 sums was read and stored back per
//  sample.  The degree is a template argument and the loops unrolled
//  (GCC does not unroll the triangular ones by itself) so that the powers
//  stay in registers.
template<label Degree>
void addMoments
(
    const label n,
    const scalar* weights,
    const scalar* u,
    const scalar* v,
    const scalar* z,
    scalar moments[][2*Foam::jetFit::maxDegree + 1],
    scalar heightMoments[][Foam::jetFit::maxDegree + 1]
)
{
    typedef Eigen::Array2d pair;
    constexpr label momentDegree = 2*Degree;
    pair sums[momentDegree + 1][momentDegree + 1];
    pair heightSums[Degree + 1][Degree + 1];
    for (label p = 0; p <= momentDegree; ++p)
    {
        for (label q = 0; q <= momentDegree - p; ++q)
        {
            sums[p][q].setZero();
        }
    }
    for (label p = 0; p <= Degree; ++p)
    {
        for (label q = 0; q <= Degree - p; ++q)
        {
            heightSums[p][q].setZero();
        }
    }

    for (label i = 0; i < n; i += 2)
    {
        // An odd last sample pairs with one of weight 0
        const label j = i + 1 < n ? i + 1 : i;
        const scalar secondWeight = i + 1 < n ? weights[j] : 0;
        pair weightedPowersU[momentDegree + 1];
        pair powersV[momentDegree + 1];
        const pair ui(u[i], u[j]);
        const pair vi(v[i], v[j]);
        weightedPowersU[0] = pair(weights[i], secondWeight);
        powersV[0].setOnes();
        #pragma GCC unroll 10
        for (label p = 1; p <= momentDegree; ++p)
        {
            weightedPowersU[p] = weightedPowersU[p - 1]*ui;
            powersV[p] = powersV[p - 1]*vi;
        }
        #pragma GCC unroll 11
        for (label p = 0; p <= momentDegree; ++p)
        {
            const pair wu = weightedPowersU[p];
            pair* row = sums[p];
            #pragma GCC unroll 11
            for (label q = 0; q <= momentDegree - p; ++q)
            {
                row[q] += wu*powersV[q];
            }
        }
        const pair zi(z[i], z[j]);
        #pragma GCC unroll 6
        for (label p = 0; p <= Degree; ++p)
        {
            const pair wzu = zi*weightedPowersU[p];
            pair* row = heightSums[p];
            #pragma GCC unroll 6
            for (label q = 0; q <= Degree - p; ++q)
            {
                row[q] += wzu*powersV[q];
            }
        }
    }

    for (label p = 0; p <= momentDegree; ++p)
    {
        for (label q = 0; q <= momentDegree - p; ++q)
        {
            moments[p][q] += sums[p][q].sum();
        }
    }
    for (label p = 0; p <= Degree; ++p)
    {
        for (label q = 0; q <= Degree - p; ++q)
        {
            heightMoments[p][q] += heightSums[p][q].sum();
        }
    }
}


//- Seeds of one fit swept together (a fit of each degree 2 to 5)
constexpr label maxSweepTables = 4;

constexpr label maxCoefficients =
    Foam::jetFit::nCoefficients(Foam::jetFit::maxDegree);

//- Index of the monomial u^p v^q in forEachMonomial's order (by
//  degree, then power of v)
constexpr label monomialIndex(const label p, const label q)
{
    return (p + q)*(p + q + 1)/2 + q;
}

//- Where the product of monomials j and k is: the index of
//  u^(p_j + p_k) v^(q_j + q_k)
struct monomialProducts
{
    label index[maxCoefficients][maxCoefficients];

    monomialProducts()
    {
        for (label j = 0; j < maxCoefficients; ++j)
        {
            for (label k = 0; k < maxCoefficients; ++k)
            {
                index[j][k] = monomialIndex
                (
                    powerOfU[j] + powerOfU[k], powerOfV[j] + powerOfV[k]
                );
            }
        }
    }
};

const monomialProducts monomialProduct;


//- The reverse sweep's polynomials: the least-squares problem's
//  Lagrangian.  By the envelope theorem, dC/d(u_i, v_i, z_i) of sample i
//  (scaled local coordinates) is w_i times the gradient at (u_i, v_i, z_i)
//  of
//      L = S(u, v) + z Lambda(u, v) + 1/2 sum_t rho_t (z - a_t(u, v))^2,
//      S = -sum_t (a_t lambda_t + f_t/2 sum_c mu_tc^2),
//  summed over the seeds t of a fit: a_t the fit's polynomial, lambda_t
//  = (B^T B)^-1 dC/da_t, Lambda their sum, mu_tc = (B^T B)^-1 g_c (the
//  variance sum), f_t = 2 dC/d(variance_t), rho_t = 2 dC/dRSS_t (from
//  dC/dB = r lambda^T - B lambda a^T, dC/dy = B lambda, dRSS = 2 r^T dy
//  - 2 r^T dB a and d(variance) = -2 sum_c (B mu_c)^T dB mu_c).  S is one
//  polynomial, of degree 2d: its gradient is evaluated once per sample,
//  where each seed's five polynomials and ten derivatives were.  The
//  residuals z - a_t (only the seeds of an RSS have them) are computed
//  from the heights, not expanded into polynomials: they are round-off of
//  them.
struct sweepPolynomials
{
    typedef Eigen::Array2d pair;

    static constexpr label maxGradient =
        Foam::jetFit::nCoefficients(2*Foam::jetFit::maxDegree - 1);
    static constexpr label maxLambdaGradient =
        Foam::jetFit::nCoefficients(Foam::jetFit::maxDegree - 1);

    //- (dS/du, dS/dv) by monomial (degree <= 2d - 1)
    pair gradientS[maxGradient];

    //- Lambda, and (dLambda/du, dLambda/dv) (degree <= d - 1)
    scalar lambda[maxCoefficients];
    pair gradientLambda[maxLambdaGradient];

    //- The seeds with rho_t: their a_t, (da_t/du, da_t/dv) and rho_t
    label nResiduals = 0;
    label residualM[maxSweepTables];
    label residualMGradient[maxSweepTables];
    scalar residualA[maxSweepTables][maxCoefficients];
    pair residualGradient[maxSweepTables][maxLambdaGradient];
    scalar rho[maxSweepTables];

    //- (dp/du, dp/dv) of the polynomial c of this degree, by monomial
    static void gradient(const label degree, const scalar* c, pair* result)
    {
        for (label k = 0; k < Foam::jetFit::nCoefficients(degree - 1); ++k)
        {
            result[k].setZero();
        }
        for (label g = 1, k = 1; g <= degree; ++g)
        {
            for (label q = 0; q <= g; ++q, ++k)
            {
                const label p = g - q;
                if (p)
                {
                    result[monomialIndex(p - 1, q)][0] += p*c[k];
                }
                if (q)
                {
                    result[monomialIndex(p, q - 1)][1] += q*c[k];
                }
            }
        }
    }
};


//- dq_i += w_i grad L (sweepPolynomials) at every sample; the degree a
//  template argument so that the monomials and sums are unrolled
template<label Degree>
void sweepSamples
(
    const sweepPolynomials& L,
    const label n,
    const scalar* u,
    const scalar* v,
    const scalar* z,
    const scalar* weights,
    Foam::vector* dq
)
{
    typedef sweepPolynomials::pair pair;
    constexpr label productDegree = 2*Degree - 1;
    constexpr label nProducts = Foam::jetFit::nCoefficients(productDegree);
    constexpr label M = Foam::jetFit::nCoefficients(Degree);
    constexpr label MGradient = Foam::jetFit::nCoefficients(Degree - 1);

    for (label i = 0; i < n; ++i)
    {
        // The monomials of degree <= 2d - 1, each degree's from the last's
        scalar phi[nProducts];
        phi[0] = 1;
        #pragma GCC unroll 10
        for (label g = 1; g <= productDegree; ++g)
        {
            const label k = g*(g + 1)/2;
            const label previous = k - g;
            #pragma GCC unroll 10
            for (label q = 0; q < g; ++q)
            {
                phi[k + q] = phi[previous + q]*u[i];
            }
            phi[k + g] = phi[previous + g - 1]*v[i];
        }

        // grad S, in two sums (each a chain of dependent additions)
        pair gradient[2] = {pair::Zero(), pair::Zero()};
        #pragma GCC unroll 64
        for (label k = 0; k < nProducts; ++k)
        {
            gradient[k % 2] += L.gradientS[k]*phi[k];
        }
        pair heightGradient = pair::Zero();
        #pragma GCC unroll 16
        for (label k = 0; k < MGradient; ++k)
        {
            heightGradient += L.gradientLambda[k]*phi[k];
        }
        scalar dz = 0;
        #pragma GCC unroll 32
        for (label k = 0; k < M; ++k)
        {
            dz += L.lambda[k]*phi[k];
        }
        pair dudv = gradient[0] + gradient[1] + z[i]*heightGradient;

        for (label t = 0; t < L.nResiduals; ++t)
        {
            scalar fitted = 0;
            for (label k = 0; k < L.residualM[t]; ++k)
            {
                fitted += L.residualA[t][k]*phi[k];
            }
            pair fittedGradient = pair::Zero();
            for (label k = 0; k < L.residualMGradient[t]; ++k)
            {
                fittedGradient += L.residualGradient[t][k]*phi[k];
            }
            const scalar rhoResidual = L.rho[t]*(z[i] - fitted);
            dudv -= rhoResidual*fittedGradient;
            dz += rhoResidual;
        }

        const scalar w = weights[i];
        dq[i] += Foam::vector(w*dudv[0], w*dudv[1], w*dz);
    }
}


//- The jet's first and second derivatives from the coefficients
//  (1, u, v, u^2, uv, v^2, ...)
Foam::curvatureKernels::graphJet jetOf(const scalar* a)
{
    Foam::curvatureKernels::graphJet jet;
    jet.fu = a[1];
    jet.fv = a[2];
    jet.fuu = 2*a[3];
    jet.fuv = a[4];
    jet.fvv = 2*a[5];
    return jet;
}


//- Rows of (B^T B)^-1 that the score reads: (a_20, a_11, a_02) weighted so
//  that sum_k g_k^T (B^T B)^-1 g_k = 4 V(a_20) + 2 V(a_11) + 4 V(a_02)
constexpr label scoreIndex[3] = {3, 4, 5};
const scalar scoreWeight[3] = {2, ::sqrt(2.0), 2};

//- Floor of the score, times 1/s^2
constexpr scalar floorCoefficient = 1e-20;

//- Relative size of a diagonal entry of R below which the column is
//  dependent on the previous ones (the normal equations resolve R to
//  sqrt(machine epsilon) of its largest entry)
constexpr scalar rankTolerance = 1e-7;


//- The inverse X = R^-1 of the leading r columns of the Cholesky factor
//  R (upper, column-major, M rows; its diagonal's reciprocals given), in
//  X's upper triangle (column-major, M rows), by back substitution a row
//  at a time from the last:
//  X(i, j) = -sum_{i < k <= j} R(i, k) X(k, j)/R(i, i), each sum in
//  increasing k and in a register.  (Updating the whole row for each k in
//  turn, the same sums, read each pair of the row across two stores still
//  in flight: a fifth of the fit's assembly.)  Two sums at a time: each
//  is a chain of dependent additions, and two side by side keep the adder
//  busy.
inline void upperInverse
(
    const label M,
    const label r,
    const scalar* R,
    const scalar* inverseDiagonal,
    scalar* X
)
{
    for (label i = r - 1; i >= 0; --i)
    {
        const scalar* rowI = R + i;
        const scalar factor = -inverseDiagonal[i];
        label j = i + 1;
        for (; j + 1 < r; j += 2)
        {
            const scalar* columnJ = X + j*M;
            const scalar* columnNext = columnJ + M;
            scalar sum = 0;
            scalar sumNext = 0;
            for (label k = i + 1; k <= j; ++k)
            {
                const scalar Rik = rowI[k*M];
                sum += Rik*columnJ[k];
                sumNext += Rik*columnNext[k];
            }
            sumNext += rowI[(j + 1)*M]*columnNext[j + 1];
            X[j*M + i] = sum*factor;
            X[(j + 1)*M + i] = sumNext*factor;
        }
        if (j < r)
        {
            const scalar* columnJ = X + j*M;
            scalar sum = 0;
            for (label k = i + 1; k <= j; ++k)
            {
                sum += rowI[k*M]*columnJ[k];
            }
            X[j*M + i] = sum*factor;
        }
        X[i*M + i] = inverseDiagonal[i];
    }
}


//- The Cholesky factor N = R^T R of the M x M normal equations in place
//  (R upper, column-major) and X = R^-1 (upperInverse); returns the rank:
//  a column whose pivot is round-off of the previous ones ends it.  By
//  rows, each row of R updating the trailing columns at once: the same
//  products subtracted in the same order as column by column, but
//  independent of each other (no chain of dependent additions).  The
//  diagonal's reciprocals replace divisions in the inner loops.
label choleskyInverse
(
    const label M,
    scalar* N,
    scalar* inverseDiagonal,
    scalar* X
)
{
    scalar rowOfR[Foam::jetFit::nCoefficients(Foam::jetFit::maxDegree)];
    scalar largest = 0;
    label rank = 0;
    for (label j = 0; j < M; ++j)
    {
        const scalar pivot = N[j*M + j];
        const scalar diagonal = pivot > 0 ? ::sqrt(pivot) : 0;
        largest = Foam::max(largest, diagonal);
        if (!(diagonal > rankTolerance*largest) || !std::isfinite(diagonal))
        {
            break;
        }
        N[j*M + j] = diagonal;
        inverseDiagonal[j] = 1/diagonal;
        rank = j + 1;

        for (label k = j + 1; k < M; ++k)
        {
            rowOfR[k] = (N[k*M + j] *= inverseDiagonal[j]);
        }
        for (label k = j + 1; k < M; ++k)
        {
            const scalar Rjk = rowOfR[k];
            scalar* column = N + k*M;
            for (label i = j + 1; i <= k; ++i)
            {
                column[i] -= rowOfR[i]*Rjk;
            }
        }
    }

    upperInverse(M, rank, N, inverseDiagonal, X);
    return rank;
}

//- x = X X^T b over the leading m coefficients, X = R^-1 (upper,
//  column-major, M rows): w = X^T b, w_i = sum_{k <= i} X(k, i) b_k, then
//  x = X w, x_i = sum_{k >= i} X(i, k) w_k.  Sparse: b is zero outside
//  first to last, whose terms are skipped (the same sums: w is zero below
//  first); a template argument so that the dense solve of every fit keeps
//  its plain loops.
template<bool Sparse>
inline void solveNormalEquations
(
    const scalar* X,
    const label M,
    const label m,
    const scalar* b,
    scalar* x,
    const label first,
    const label last
)
{
    scalar w[Foam::jetFit::nCoefficients(Foam::jetFit::maxDegree)];
    for (label i = Sparse ? first : 0; i < m; ++i)
    {
        const label kLast = Sparse ? Foam::min(i, last) : i;
        scalar s = 0;
        for (label k = Sparse ? first : 0; k <= kLast; ++k)
        {
            s += X[i*M + k]*b[k];
        }
        w[i] = s;
    }
    for (label i = 0; i < m; ++i)
    {
        scalar s = 0;
        for (label k = Sparse ? Foam::max(i, first) : i; k < m; ++k)
        {
            s += X[k*M + i]*w[k];
        }
        x[i] = s;
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::jetFit::jetFit()
:
    ringWeights_(1),
    covarianceNormal_(true),
    origin_(Zero),
    scale_(1),
    weightSum_(0),
    degree_(0),
    nColumns_(0),
    rank_(0)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::jetFit::factorise
(
    const UList<point>& points,
    const labelUList& rings,
    const label maxRing,
    const label degree
)
{
    FixedList<scalar, jetFit::maxRing + 1> roots;
    forAll(roots, ring)
    {
        roots[ring] = ::sqrt(ringWeights_[ring]);
    }
    samples_.setSize(points.size());
    weights_.setSize(points.size());
    weightRoots_.setSize(points.size());
    label n = 0;
    forAll(points, i)
    {
        const label ring = rings[i];
        if (ring <= maxRing && ringWeights_[ring] > 0)
        {
            samples_[n] = i;
            weights_[n] = ringWeights_[ring];
            weightRoots_[n] = roots[ring];
            ++n;
        }
    }
    samples_.setSize(n);
    weights_.setSize(n);
    weightRoots_.setSize(n);
    return label(samples_.size()) >= nCoefficients(degree);
}


bool Foam::jetFit::assemble(const UList<point>& points, const label degree)
{
    const label n = samples_.size();
    const label M = nCoefficients(degree);
    degree_ = degree;
    nColumns_ = M;
    rank_ = 0;
    origin_ = points[0];

    u_.setSize(n);
    v_.setSize(n);
    z_.setSize(n);
    heights_.setSize(n);
    monomials_.setSize(n*M);
    upper_.setSize(M*M);
    rhs_.setSize(M);
    inverseR_.setSize(M*M);

    // Local coordinates R (p - p_0), and the preconditioning scale s: the
    // weighted RMS distance from the centre (a rotation keeps distances)
    const tensor& R = frame_.axes();
    // (the sums in locals: a member is stored back at every sample)
    scalar weightSum = 0;
    scalar sumSqr = 0;
    for (label i = 0; i < n; ++i)
    {
        const vector q(R & (points[samples_[i]] - origin_));
        u_[i] = q.x();
        v_[i] = q.y();
        z_[i] = q.z();
        weightSum += weights_[i];
        sumSqr += weights_[i]*magSqr(q);
    }
    weightSum_ = weightSum;
    scale_ = ::sqrt(sumSqr/weightSum_);
    if (!(scale_ > 0) || !std::isfinite(scale_))
    {
        return false;
    }

    // Scaled by 1/s, the weighted monomials B (column-major, n x M), and
    // the samples' weighted moments: a product of two monomials is a
    // monomial, so N = B^T B has only the distinct entries
    // mu_pq = sum_i w_i u_i^p v_i^q, p + q <= 2d (45 at degree 4, where N
    // has 120), and g = B^T y those of w_i z_i, p + q <= d
    const scalar inverseScale = 1/scale_;
    scalar* B = monomials_.data();
    for (label i = 0; i < n; ++i)
    {
        const scalar u = (u_[i] *= inverseScale);
        const scalar v = (v_[i] *= inverseScale);
        const scalar z = (z_[i] *= inverseScale);
        const scalar root = weightRoots_[i];
        scalar* Bi = B + i;
        forEachMonomial
        (
            degree, u, v, [Bi, n, root](const label k, const scalar value)
            {
                Bi[k*n] = root*value;
            }
        );
        heights_[i] = root*z;
    }
    scalar moments[2*maxDegree + 1][2*maxDegree + 1] = {};
    scalar heightMoments[maxDegree + 1][maxDegree + 1] = {};
    const auto addMomentsOfDegree =
        degree <= 2 ? &addMoments<2>
      : degree == 3 ? &addMoments<3>
      : degree == 4 ? &addMoments<4>
      : &addMoments<5>;
    static_assert(maxDegree == 5, "addMoments instantiated for 2 to 5");
    addMomentsOfDegree
    (
        n, weights_.cdata(), u_.cdata(), v_.cdata(), z_.cdata(),
        moments, heightMoments
    );

    // The normal equations N a = g (N's upper triangle, by columns)
    scalar* N = upper_.data();
    const scalar* flatMoments = moments[0];
    for (label k = 0; k < M; ++k)
    {
        const label* offsets = normalMoments.offset[k];
        scalar* column = N + k*M;
        for (label j = 0; j <= k; ++j)
        {
            column[j] = flatMoments[offsets[j]];
        }
        rhs_[k] = heightMoments[powerOfU[k]][powerOfV[k]];
    }

    scalar inverseDiagonal[nCoefficients(maxDegree)];
    rank_ = choleskyInverse(M, N, inverseDiagonal, inverseR_.data());

    return rank_ >= nCoefficients(2);
}


void Foam::jetFit::normalSolve
(
    const label m,
    const scalar* b,
    scalar* x,
    const label firstNonzero,
    const label lastNonzero
) const
{
    if (firstNonzero == 0 && lastNonzero >= m - 1)
    {
        solveNormalEquations<false>
        (
            inverseR_.cdata(), nColumns_, m, b, x, 0, m - 1
        );
    }
    else
    {
        solveNormalEquations<true>
        (
            inverseR_.cdata(), nColumns_, m, b, x, firstNonzero,
            min(lastNonzero, m - 1)
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::jetFit::build
(
    const UList<point>& points,
    const labelUList& rings,
    const vector& orientation,
    const label maxRing,
    const label degree
)
{
    covarianceNormal_ = true;
    rank_ = 0;
    if (!factorise(points, rings, maxRing, degree))
    {
        return false;
    }
    if (!frame_.build(points, samples_, weights_, orientation))
    {
        // A ring stretched across the bend: the orientation's frame
        covarianceNormal_ = false;
        if (!frame_.build(orientation, orientation))
        {
            return false;
        }
    }
    return assemble(points, degree);
}


bool Foam::jetFit::buildInFrame
(
    const UList<point>& points,
    const labelUList& rings,
    const vector& frameNormal,
    const vector& orientation,
    const label maxRing,
    const label degree
)
{
    covarianceNormal_ = false;
    rank_ = 0;
    if (!factorise(points, rings, maxRing, degree))
    {
        return false;
    }
    if (!frame_.build(frameNormal, orientation))
    {
        return false;
    }
    return assemble(points, degree);
}


void Foam::jetFit::solveResiduals(jetFitResult& result) const
{
    const label n = samples_.size();
    const label m = nCoefficients(result.degree);
    const scalar* a = result.coefficients.cdata();

    // B a by columns (contiguous, the samples independent), four at a
    // time: each sample's sum read and stored once for the four, its
    // products still added a column at a time, in order
    fittedHeights_.setSize(n);
    fittedHeights_ = 0;
    scalar* fitted = fittedHeights_.data();
    const scalar* B = monomials_.cdata();
    label j = 0;
    for (; j + 3 < m; j += 4)
    {
        const scalar* c0 = B + j*n;
        const scalar* c1 = c0 + n;
        const scalar* c2 = c1 + n;
        const scalar* c3 = c2 + n;
        const scalar a0 = a[j];
        const scalar a1 = a[j + 1];
        const scalar a2 = a[j + 2];
        const scalar a3 = a[j + 3];
        for (label i = 0; i < n; ++i)
        {
            scalar f = fitted[i];
            f += c0[i]*a0;
            f += c1[i]*a1;
            f += c2[i]*a2;
            f += c3[i]*a3;
            fitted[i] = f;
        }
    }
    for (; j < m; ++j)
    {
        const scalar* column = B + j*n;
        const scalar aj = a[j];
        for (label i = 0; i < n; ++i)
        {
            fitted[i] += column[i]*aj;
        }
    }
    scalar rss = 0;
    for (label i = 0; i < n; ++i)
    {
        rss += sqr(heights_[i] - fitted[i]);
    }
    result.rss = rss;
    result.withResiduals = true;

    const scalar s = scale_;
    result.residual = s*::sqrt(rss/weightSum_);
    result.score =
        n > m ? rss/(n - m)*result.variance/sqr(s) + scoreFloor() : VGREAT;
    result.valid = result.valid && std::isfinite(result.score);
}


bool Foam::jetFit::solve
(
    const label degree,
    jetFitResult& result,
    const solution parts
) const
{
    result = jetFitResult();
    result.degree = degree;
    result.nSamples = samples_.size();
    result.coefficients = scalar(0);

    const label n = samples_.size();
    const label m = nCoefficients(degree);
    const label M = nColumns_;
    if (degree < 2 || degree > degree_ || m > rank_)
    {
        return false;
    }

    // a = R^-1 R^-T g
    scalar* a = result.coefficients.data();
    normalSolve(m, rhs_.cdata(), a);

    const curvatureKernels::graphJet jet(jetOf(a));
    scalar H = 0;
    scalar K = 0;
    curvatureKernels::graphCurvature(jet, H, K);
    const scalar s = scale_;
    result.H = H/s;
    result.K = K/sqr(s);

    // The variance sum_k g_k^T (B^T B)^-1 g_k (of the score, times RSS/(n -
    // m)/s^2): g_k^T (B^T B)^-1 g_k = |R^-T g_k|^2 = w_k^2 |row k of R^-1|^2
    if (n > m)
    {
        scalar variance = 0;
        for (label c = 0; c < 3; ++c)
        {
            const label k = scoreIndex[c];
            scalar rowSqr = 0;
            for (label j = k; j < m; ++j)
            {
                rowSqr += sqr(inverseR_[j*M + k]);
            }
            variance += sqr(scoreWeight[c])*rowSqr;
        }
        result.variance = variance;
    }

    result.valid =
        std::isfinite(result.H) && std::isfinite(result.K)
     && std::isfinite(result.variance);
    if (parts != solution::curvature)
    {
        solveResiduals(result);
    }
    if (parts == solution::full)
    {
        describe(result);
    }
    return result.valid;
}


void Foam::jetFit::describe(jetFitResult& result) const
{
    if (!result.withResiduals)
    {
        solveResiduals(result);
    }
    const label m = nCoefficients(result.degree);
    const label M = nColumns_;
    const curvatureKernels::graphJet jet(jetOf(result.coefficients.cdata()));
    scalar H = 0;
    scalar K = 0;
    curvatureKernels::graphCurvature(jet, H, K);
    scalar k1 = 0;
    scalar k2 = 0;
    vector normal, d1, d2;
    curvatureKernels::graphPrincipalFrame(jet, H, K, k1, k2, normal, d1, d2);

    const tensor& R = frame_.axes();
    const scalar s = scale_;
    result.k1 = k1/s;
    result.k2 = k2/s;
    result.normal = R.T() & normal;
    result.direction1 = R.T() & d1;
    result.direction2 = R.T() & d2;

    // ||R||_1 ||R^-1||_1 over the leading m columns
    scalar normR = 0;
    scalar normInverse = 0;
    for (label j = 0; j < m; ++j)
    {
        scalar columnR = 0;
        scalar columnInverse = 0;
        for (label i = 0; i <= j; ++i)
        {
            columnR += mag(upper_[j*M + i]);
            columnInverse += mag(inverseR_[j*M + i]);
        }
        normR = max(normR, columnR);
        normInverse = max(normInverse, columnInverse);
    }
    result.conditionNumber = normR*normInverse;
}


Foam::scalar Foam::jetFit::scoreFloor() const
{
    return floorCoefficient/sqr(scale_);
}


Foam::jetFitSeed Foam::jetFit::seed
(
    const jetFitResult& result,
    const scalar dCdH,
    const scalar dCdK,
    const scalar dCdScore
) const
{
    jetFitSeed seed;
    seed.fit = &result;
    if (!result.valid)
    {
        return seed;
    }

    // H = H_s/s, K = K_s/s^2 through the shape operator
    const scalar s = scale_;
    const curvatureKernels::graphJet dJet
    (
        curvatureKernels::graphCurvatureAdjoint
        (
            jetOf(result.coefficients.cdata()), dCdH/s, dCdK/sqr(s)
        )
    );
    seed.dCda[1] = dJet.fu;
    seed.dCda[2] = dJet.fv;
    seed.dCda[3] = 2*dJet.fuu;
    seed.dCda[4] = dJet.fuv;
    seed.dCda[5] = 2*dJet.fvv;

    // score = rss/(n - m) variance/s^2 + floor
    const label redundant = result.nSamples - nCoefficients(result.degree);
    if (dCdScore != 0 && redundant > 0)
    {
        seed.dCdRss = dCdScore*result.variance/(redundant*sqr(s));
        seed.dCdVariance = dCdScore*result.rss/(redundant*sqr(s));
        seed.dCdFloor = dCdScore;
    }
    return seed;
}


void Foam::jetFit::adjoint
(
    const jetFitResult& result,
    const scalar dCdH,
    const scalar dCdK,
    const scalar dCdScore,
    const UList<point>& points,
    UList<vector>& dCdx,
    vector* dCdFrameNormal
) const
{
    jetFitSeed one(seed(result, dCdH, dCdK, dCdScore));
    adjoint(UList<jetFitSeed>(&one, 1), points, dCdx, dCdFrameNormal);
}


void Foam::jetFit::adjoint
(
    const UList<jetFitSeed>& seeds,
    const UList<point>& points,
    UList<vector>& dCdx,
    vector* dCdFrameNormal
) const
{
    const label n = samples_.size();

    // dC/d(scaled local coordinates) of each sample
    dq_.setSize(n);
    dq_ = Zero;
    scalar dCdFloor = 0;

    // The seeds a few at a time, each few's polynomials of L
    // (sweepPolynomials) on the stack
    sweepPolynomials L;
    for (label first = 0; first < seeds.size(); first += maxSweepTables)
    {
        const label last = min(first + maxSweepTables, seeds.size());
        label topDegree = 0;
        for (label si = first; si < last; ++si)
        {
            const jetFitSeed& seed = seeds[si];
            if (seed.fit && seed.fit->valid)
            {
                topDegree = max(topDegree, seed.fit->degree);
            }
        }
        if (!topDegree)
        {
            continue;
        }

        // S's terms a_j lambda_k + a_k lambda_j + f sum_c mu_cj mu_ck
        // (k >= j, by rows) summed over the seeds, then moved to their
        // monomials; and Lambda
        const label M = nCoefficients(topDegree);
        scalar products[maxCoefficients*maxCoefficients];
        for (label j = 0; j < M; ++j)
        {
            std::fill_n(products + j*M + j, M - j, scalar(0));
        }
        std::fill_n(L.lambda, M, scalar(0));
        L.nResiduals = 0;
        for (label si = first; si < last; ++si)
        {
            const jetFitSeed& seed = seeds[si];
            if (!seed.fit || !seed.fit->valid)
            {
                continue;
            }
            const jetFitResult& result = *seed.fit;
            const label m = nCoefficients(result.degree);
            const scalar* a = result.coefficients.cdata();
            dCdFloor += seed.dCdFloor;

            // lambda = (B^T B)^-1 dC/da (dC/da is zero but for a few
            // coefficients: those of the curvature)
            label firstNonzero = 0;
            label lastNonzero = -1;
            for (label j = m - 1; j >= 0; --j)
            {
                if (seed.dCda[j] != 0)
                {
                    firstNonzero = j;
                    lastNonzero = max(lastNonzero, j);
                }
            }
            scalar lambda[maxCoefficients] = {};
            if (lastNonzero >= 0)
            {
                normalSolve
                (
                    m, seed.dCda.cdata(), lambda, firstNonzero, lastNonzero
                );
            }

            // mu_c of the variance sum
            scalar mu[3][maxCoefficients] = {};
            const scalar f = 2*seed.dCdVariance;
            if (f != 0)
            {
                for (label c = 0; c < 3; ++c)
                {
                    scalar g[maxCoefficients];
                    const label k = scoreIndex[c];
                    g[k] = scoreWeight[c];
                    normalSolve(m, g, mu[c], k, k);
                }
            }

            for (label j = 0; j < m; ++j)
            {
                L.lambda[j] += lambda[j];
                scalar* row = products + j*M;
                const scalar aj = a[j];
                const scalar lambdaj = lambda[j];
                const scalar fMu0 = f*mu[0][j];
                const scalar fMu1 = f*mu[1][j];
                const scalar fMu2 = f*mu[2][j];
                for (label k = j; k < m; ++k)
                {
                    row[k] +=
                        aj*lambda[k] + lambdaj*a[k]
                      + fMu0*mu[0][k] + fMu1*mu[1][k] + fMu2*mu[2][k];
                }
            }

            if (seed.dCdRss != 0)
            {
                const label t = L.nResiduals++;
                L.residualM[t] = m;
                L.residualMGradient[t] = nCoefficients(result.degree - 1);
                std::copy_n(a, m, L.residualA[t]);
                sweepPolynomials::gradient
                (
                    result.degree, a, L.residualGradient[t]
                );
                L.rho[t] = 2*seed.dCdRss;
            }
        }

        // S = -sum_jk (terms)_jk phi_j phi_k/2 (each pair j < k once)
        scalar S[nCoefficients(2*maxDegree)];
        std::fill_n(S, nCoefficients(2*topDegree), scalar(0));
        for (label j = 0; j < M; ++j)
        {
            const scalar* row = products + j*M;
            const label* index = monomialProduct.index[j];
            S[index[j]] -= 0.5*row[j];
            for (label k = j + 1; k < M; ++k)
            {
                S[index[k]] -= row[k];
            }
        }
        sweepPolynomials::gradient(2*topDegree, S, L.gradientS);
        sweepPolynomials::gradient(topDegree, L.lambda, L.gradientLambda);

        const auto sweep =
            topDegree == 2 ? &sweepSamples<2>
          : topDegree == 3 ? &sweepSamples<3>
          : topDegree == 4 ? &sweepSamples<4>
          : &sweepSamples<5>;
        static_assert(maxDegree == 5, "sweepSamples instantiated for 2 to 5");
        sweep
        (
            L, n, u_.cdata(), v_.cdata(), z_.cdata(), weights_.cdata(),
            dq_.data()
        );
    }

    // To the points: q_i = R (p_i - p_0)/s; a rotation omega of the frame
    // (local components) moves q_i by q_i x omega
    const scalar s = scale_;
    const tensor RT(frame_.axes().T());
    vector torque(Zero);
    vector dCdOrigin(Zero);
    for (label i = 0; i < n; ++i)
    {
        torque -= vector(u_[i], v_[i], z_[i]) ^ dq_[i];
        const vector dp((RT & dq_[i])/s);
        dCdx[samples_[i]] += dp;
        dCdOrigin -= dp;
    }

    // The floor 1e-20/s^2, s^2 = sum w_i |p_i - p_0|^2/sum w_i
    if (dCdFloor != 0)
    {
        const scalar factor =
            -dCdFloor*floorCoefficient/sqr(sqr(s))/weightSum_;
        for (label i = 0; i < n; ++i)
        {
            const vector dp
            (
                factor*2*weights_[i]*(points[samples_[i]] - origin_)
            );
            dCdx[samples_[i]] += dp;
            dCdOrigin -= dp;
        }
    }

    dCdx[0] += dCdOrigin;

    // The frame's normal turns by omega x e_z: dC/dn (local) = torque x e_z
    const vector dCdNormal(RT & (torque ^ vector(0, 0, 1)));
    if (covarianceNormal_)
    {
        frame_.adjoint(points, samples_, weights_, dCdNormal, dCdx);
    }
    else if (dCdFrameNormal)
    {
        *dCdFrameNormal += dCdNormal;
    }
    else if (magSqr(dCdNormal) > 0)
    {
        FatalErrorInFunction
            << "The fit is in a given frame: its adjoint needs dCdFrameNormal"
            << abort(FatalError);
    }
}

// ************************************************************************* //
