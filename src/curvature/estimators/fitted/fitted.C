/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fitted.H"
#include "jetFit.H"
#include "adaptiveJetFit.H"
#include "curvatureEntries.H"
#include "resetList.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureEstimators
{
    defineTypeNameAndDebug(fitted, 0);
    addToRunTimeSelectionTable(curvatureEstimator, fitted, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureEstimators::fitted::fitted(const dictionary& dict)
:
    curvatureEstimator(dict),
    nRings_(3),
    degree_(0),
    exponent_(adaptiveJetFit::defaultExponent),
    threshold_(adaptiveJetFit::defaultThreshold),
    redundancy_(adaptiveJetFit::defaultRedundancy),
    maxDegree_(adaptiveJetFit::defaultMaxDegree),
    surface_(nullptr),
    rings_(nullptr),
    entryAdjointStarted_(false)
{
    const dictionary& coeffs = dict.subOrEmptyDict(typeName + "Coeffs");
    curvatureEntries::check
    (
        coeffs, keywordsOfCoeffs(), coeffs.name(), true
    );
    nRings_ = coeffs.getOrDefault<label>("rings", nRings_);
    if (nRings_ < 1 || nRings_ > jetFit::maxRing)
    {
        FatalIOErrorInFunction(coeffs)
            << "rings " << nRings_ << " must be 1 to " << jetFit::maxRing
            << exit(FatalIOError);
    }
    // degree is the word auto or a number (a label token, as written)
    token degree(word("auto"));
    if (coeffs.found("degree"))
    {
        coeffs.lookup("degree") >> degree;
    }
    const bool isAuto = degree.isWord() && degree.wordToken() == "auto";
    if (!isAuto)
    {
        if
        (
            !degree.isLabel()
         || degree.labelToken() < 2
         || degree.labelToken() > 4
        )
        {
            FatalIOErrorInFunction(coeffs)
                << "degree " << degree << " must be one of "
                << flatOutput(wordList({"auto", "2", "3", "4"}))
                << exit(FatalIOError);
        }
        degree_ = degree.labelToken();
    }

    // The blend's constants: an entry with a fixed degree would do nothing
    for (const word& key : blendKeywords())
    {
        if (!isAuto && coeffs.found(key, keyType::LITERAL))
        {
            FatalIOErrorInFunction(coeffs)
                << key << " applies to degree auto only (the blend), not to"
                << " degree " << degree_ << exit(FatalIOError);
        }
    }
    exponent_ = coeffs.getOrDefault<scalar>("beta", exponent_);
    threshold_ = coeffs.getOrDefault<scalar>("threshold", threshold_);
    redundancy_ = coeffs.getOrDefault<label>("redundancy", redundancy_);
    maxDegree_ = coeffs.getOrDefault<label>("maxDegree", maxDegree_);
    if (!(exponent_ > 0) || !std::isfinite(exponent_))
    {
        FatalIOErrorInFunction(coeffs)
            << "beta " << exponent_ << " must be > 0" << exit(FatalIOError);
    }
    if (!(threshold_ >= 0) || !std::isfinite(threshold_))
    {
        FatalIOErrorInFunction(coeffs)
            << "threshold " << threshold_ << " must be >= 0"
            << exit(FatalIOError);
    }
    if (redundancy_ < 1)
    {
        FatalIOErrorInFunction(coeffs)
            << "redundancy " << redundancy_ << " must be >= 1 (the noise"
            << " estimate RSS/(n - m) needs n > m)" << exit(FatalIOError);
    }
    if (maxDegree_ < 2 || maxDegree_ > jetFit::maxDegree)
    {
        FatalIOErrorInFunction(coeffs)
            << "maxDegree " << maxDegree_ << " must be 2 to "
            << jetFit::maxDegree << exit(FatalIOError);
    }
    blend_ = adaptiveJetFit(exponent_, threshold_, redundancy_, maxDegree_);
}


// * * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * //

Foam::wordList Foam::curvatureEstimators::fitted::blendKeywords()
{
    return wordList({"beta", "threshold", "redundancy", "maxDegree"});
}


Foam::wordList Foam::curvatureEstimators::fitted::keywordsOfCoeffs()
{
    wordList keys({"rings", "degree"});
    keys.append(blendKeywords());
    return keys;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

namespace Foam
{

//- Whether a position is finite (comparisons with a NaN trap)
static bool isFinite(const point& p)
{
    return
        std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}


//- A fit's entries of the diagnostics of point i
static void setDiagnostics
(
    const label pointi,
    const jetFitResult& fit,
    const scalar degree,
    const scalar rings,
    curvatureEstimator::pointDiagnostics& diagnostics
)
{
    diagnostics.fittedShare[pointi] = 1;
    diagnostics.fitDegree[pointi] = degree;
    diagnostics.fitRings[pointi] = rings;
    diagnostics.fitResidual[pointi] = fit.residual;
    diagnostics.fitCondition[pointi] = fit.conditionNumber;
    diagnostics.direction1[pointi] = fit.direction1;
    diagnostics.direction2[pointi] = fit.direction2;
}

} // End namespace Foam


bool Foam::curvatureEstimators::fitted::fitAt
(
    const label pointi,
    const vector& orientation,
    scalar& H,
    scalar& K,
    const scalar dCdH,
    const scalar dCdK,
    vector* dCdOrientation,
    pointDiagnostics* diagnostics,
    const FixedList<scalar, 2>& dCdSpread
) const
{
    const surfaceNeighbourhoods& rings = *rings_;
    const label first = rings.start(pointi);
    const label n = rings.start(pointi + 1) - first;
    DynamicList<label>& levels = levels_;
    levels.setSize(n);
    for (label l = 0, e = 0; l <= nRings_; ++l)
    {
        for (; e < rings.ringEnd(pointi, l) - first; ++e)
        {
            levels[e] = l;
        }
    }

    // A point with non-finite coordinates (flagged nonFinite) is no
    // sample: the fit is over the others (none of its arithmetic may
    // meet a NaN, which traps where OpenFOAM traps floating-point
    // errors); nor is one beyond the point's ring limit
    const label ringLimit =
        ringLimits_.size() ? ringLimits_[pointi] : nRings_;
    const SubList<point> entries(entryPositions_, n, first);
    const auto isSample = [&](const label e)
    {
        return levels[e] <= ringLimit && isFinite(entries[e]);
    };
    label nKept = 0;
    for (label e = 0; e < n; ++e)
    {
        nKept += isSample(e);
    }
    DynamicList<label>& kept = kept_;
    kept.clear();
    DynamicList<point>& keptSamples = keptSamples_;
    keptSamples.clear();
    if (nKept < n)
    {
        if (!isFinite(entries[0]))
        {
            return false;
        }
        for (label e = 0; e < n; ++e)
        {
            if (isSample(e))
            {
                levels[kept.size()] = levels[e];
                kept.append(e);
                keptSamples.append(entries[e]);
            }
        }
        levels.setSize(nKept);
    }
    const UList<point>& samples =
        kept.size() ? keptSamples : static_cast<const UList<point>&>(entries);

    const bool reverse =
        dCdH != 0 || dCdK != 0 || dCdSpread[0] != 0 || dCdSpread[1] != 0;
    UList<vector> dCdSamples;
    if (reverse && surface_->synchroniser().counted()[pointi])
    {
        dCdSamples.shallowCopy(SubList<vector>(dCdEntries_, n, first));
    }
    else if (reverse)
    {
        dCdUncountedEntries_.setSize(n);
        dCdUncountedEntries_ = Zero;
        dCdSamples.shallowCopy(dCdUncountedEntries_);
    }
    DynamicList<vector>& dCdKeptSamples = dCdKeptSamples_;
    dCdKeptSamples.clear();
    if (reverse && kept.size())
    {
        dCdKeptSamples.setSize(kept.size(), Zero);
    }
    UList<vector>& dCdFitSamples =
        kept.size() ? dCdKeptSamples : dCdSamples;

    // The compact samples' adjoint back to the entries, on leaving
    const auto scatter = [&]()
    {
        forAll(dCdKeptSamples, i)
        {
            dCdSamples[kept[i]] += dCdKeptSamples[i];
        }
    };

    if (degree_ == 0)
    {
        adaptiveJetFit& blend = blend_;
        adaptiveJetFitResult result;
        if (!blend.estimate(samples, levels, orientation, result))
        {
            return false;
        }
        H = result.fit.H;
        K = result.fit.K;
        orientationFramed_[pointi] = blend.usesOrientation();
        spread_[pointi] = result.spread;
        if (reverse)
        {
            blend.adjoint
            (
                dCdH, dCdK, samples, dCdFitSamples, dCdOrientation,
                &dCdSpread
            );
            scatter();
        }
        if (diagnostics)
        {
            setDiagnostics
            (
                pointi, result.fit, result.meanDegree, result.meanRing,
                *diagnostics
            );
        }
        return true;
    }

    jetFit& fit = fit_;
    jetFitResult result;
    if
    (
        !fit.build(samples, levels, orientation, nRings_, degree_)
     || !fit.solve(degree_, result)
    )
    {
        return false;
    }
    H = result.H;
    K = result.K;
    orientationFramed_[pointi] = !fit.inCovarianceFrame();
    if (reverse)
    {
        fit.adjoint
        (
            result, dCdH, dCdK, 0, samples, dCdFitSamples, dCdOrientation
        );
        scatter();
    }
    if (diagnostics)
    {
        setDiagnostics(pointi, result, degree_, nRings_, *diagnostics);
    }
    return true;
}


void Foam::curvatureEstimators::fitted::diagnose
(
    pointDiagnostics& diagnostics
) const
{
    fitDiagnostics(estimatedFromRings(), result().normal, diagnostics);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::curvatureEstimators::fitted::keywords() const
{
    return wordList({"estimator", typeName + "Coeffs"});
}


Foam::string Foam::curvatureEstimators::fitted::description() const
{
    if (degree_)
    {
        return
            "jet fits over " + Foam::name(nRings_) + " rings, degree "
          + Foam::name(degree_);
    }
    return
        "jet fits over " + Foam::name(nRings_) + " rings, degree auto (the"
        " blend of 2-" + Foam::name(maxDegree_) + ", beta "
      + Foam::name(exponent_) + ", threshold "
      + Foam::name(threshold_) + ", redundancy " + Foam::name(redundancy_)
      + ")";
}


Foam::string Foam::curvatureEstimators::fitted::noEstimateReason() const
{
    // Where the rings end (a boundary, a feature) they hold fewer points
    return
        "With the estimator fitted, a point is also degenerate where its "
      + Foam::name(nRings_) + " rings hold too few samples (or too few"
        " rows of them) for a fit of "
      + (degree_ ? "degree " + Foam::name(degree_) : word("degree 2"))
      + " (more rings"
      + (degree_ ? ", a lower degree, degree auto" : "")
      + " or the default estimator blended, which takes the cotangent"
        " there).";
}


void Foam::curvatureEstimators::fitted::accumulate
(
    const curvatureSurface& surface,
    const surfaceGeometry& geometry,
    const pointField& points,
    fieldBundle&
)
{
    surface_ = &surface;
    // The conforming faces: no hanging node is a sample
    const faceList& faces = surface.topology().conformingFaces();
    const label nPoints = surface.nPoints();
    resetList(area_, nPoints);
    resetList(normalSum_, nPoints);
    resetList(degenerate_, nPoints);

    // The barycentric parts of each face
    forAll(faces, facei)
    {
        const face& f = faces[facei];
        const scalar share = 1.0/f.size();
        const scalar A = geometry.areas()[facei];
        for (const label pointi : f)
        {
            if (!(A > 0))
            {
                degenerate_[pointi] += 1;
                continue;
            }
            area_[pointi] += share*A;
            normalSum_[pointi] += share*geometry.areaVectors()[facei];
        }
    }

    // The neighbourhoods' positions: one exchange
    rings_ = &surface.neighbourhoods(nRings_, points);
    rings_->positions(points, entryPositions_);
}


void Foam::curvatureEstimators::fitted::curvatures
(
    const boolList& wanted,
    scalarField& H,
    scalarField& K
) const
{
    const nodalCurvature& estimate = partialResult();
    resetList(orientationFramed_, wanted.size());
    spread_.setSize(wanted.size());
    spread_ = FixedList<scalar, 2>(scalar(-1));
    forAll(wanted, pointi)
    {
        if
        (
            wanted[pointi]
        && !fitAt(pointi, estimate.normal[pointi], H[pointi], K[pointi])
        )
        {
            // No fit: the base flags the point degenerate
            H[pointi] = K[pointi] = std::numeric_limits<scalar>::quiet_NaN();
        }
    }
}


void Foam::curvatureEstimators::fitted::curvaturesAdjoint
(
    const boolList& wanted,
    const scalarField& dCdH,
    const scalarField& dCdK,
    vectorField& dCdUnitNormal,
    scalarField&,
    fieldBundle&
) const
{
    // Every copy of a point has its total dC/dH and dC/dK: the counting
    // copy reverses the fit to its entries, once.  n_M picks the fit's
    // side, and is the frame of the fits whose covariance frame is
    // rejected: there every copy adds its total dC/dn_M, as the base
    // expects (the copies' fits are the same).
    if (!entryAdjointStarted_)
    {
        resetList(dCdEntries_, entryPositions_.size());
    }
    entryAdjointStarted_ = false;
    const boolList& counted = surface_->synchroniser().counted();
    const nodalCurvature& estimate = result();
    const bool withSpread = dCdSpread_.size() == wanted.size();
    forAll(wanted, pointi)
    {
        const FixedList<scalar, 2> dCdSpread
        (
            withSpread ? dCdSpread_[pointi] : FixedList<scalar, 2>(scalar(0))
        );
        if
        (
            wanted[pointi]
         && (counted[pointi] || orientationFramed_[pointi])
         && (
                dCdH[pointi] != 0 || dCdK[pointi] != 0
             || dCdSpread[0] != 0 || dCdSpread[1] != 0
            )
        )
        {
            scalar H, K;
            fitAt
            (
                pointi, estimate.normal[pointi], H, K,
                dCdH[pointi], dCdK[pointi], &dCdUnitNormal[pointi],
                nullptr, dCdSpread
            );
        }
    }
}


Foam::vectorField&
Foam::curvatureEstimators::fitted::startEntryAdjoint() const
{
    resetList(dCdEntries_, entryPositions_.size());
    entryAdjointStarted_ = true;
    return dCdEntries_;
}


void Foam::curvatureEstimators::fitted::accumulateAdjoint
(
    const curvatureSurface& surface,
    const surfaceGeometry& geometry,
    const pointField& points,
    const scalarField& dCdArea,
    const vectorField& dCdNormalSum,
    vectorField& dCdx
) const
{
    // The faces' parts: A_M += |S_f|/n, N_M += S_f/n
    const faceList& faces = surface.topology().conformingFaces();
    forAll(faces, facei)
    {
        const face& f = faces[facei];
        const scalar A = geometry.areas()[facei];
        if (!(A > 0))
        {
            continue;
        }
        const vector& S = geometry.areaVectors()[facei];
        vector dCdS(Zero);
        for (const label pointi : f)
        {
            dCdS += dCdArea[pointi]*S/A + dCdNormalSum[pointi];
        }
        surfaceGeometry::areaVectorAdjoint(f, points, dCdS/f.size(), dCdx);
    }

    // The fits, through the neighbourhoods' positions
    rings_->addPositionsAdjoint(dCdEntries_, dCdx);
}


void Foam::curvatureEstimators::fitted::fitDiagnostics
(
    const boolList& fittedPoints,
    const vectorField& orientations,
    pointDiagnostics& diagnostics
) const
{
    forAll(fittedPoints, pointi)
    {
        scalar H, K;
        if (fittedPoints[pointi])
        {
            fitAt
            (
                pointi, orientations[pointi], H, K, 0, 0, nullptr,
                &diagnostics
            );
        }
    }
}

// ************************************************************************* //
