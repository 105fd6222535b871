/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "blendedCurvature.H"
#include "fanWeights.H"
#include "jetFit.H"
#include "curvatureEntries.H"
#include "resetList.H"
#include "unitVector.H"
#include "principalCurvatures.H"
#include "blendWeights.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureEstimators
{
    defineTypeNameAndDebug(blendedCurvature, 0);
    addToRunTimeSelectionTable(curvatureEstimator, blendedCurvature, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::dictionary Foam::curvatureEstimators::blendedCurvature::checkedCoeffs
(
    const dictionary& dict
)
{
    const dictionary coeffs(dict.subOrEmptyDict(typeName + "Coeffs"));
    curvatureEntries::check
    (
        coeffs,
        wordList
        (
            {"scheme", "rings", "degree", "lower", "upper", "areaLower",
             "areaUpper", "spreadLower", "spreadUpper", "spreadFar",
             "resolutionLower", "resolutionUpper", "boundaryLower",
             "boundaryUpper", "beta", "threshold", "redundancy",
             "maxDegree"}
        ),
        coeffs.name(),
        true
    );
    const label rings = coeffs.getOrDefault<label>("rings", 3);
    if (rings < 2 || rings > jetFit::maxRing)
    {
        FatalIOErrorInFunction(coeffs)
            << "rings " << rings << " must be 2 to " << jetFit::maxRing
            << " (ring 2 enters the weight)" << exit(FatalIOError);
    }
    return coeffs;
}


void Foam::curvatureEstimators::blendedCurvature::readBounds
(
    const dictionary& coeffs,
    const word& lowerKey,
    const word& upperKey,
    scalar& lower,
    scalar& upper
)
{
    lower = coeffs.getOrDefault<scalar>(lowerKey, lower);
    upper = coeffs.getOrDefault<scalar>(upperKey, upper);
    if (!(lower > 0) || !(upper > lower) || !std::isfinite(upper))
    {
        FatalIOErrorInFunction(coeffs)
            << lowerKey << " " << lower << " and " << upperKey << " "
            << upper << " must be 0 < " << lowerKey << " < " << upperKey
            << exit(FatalIOError);
    }
}


Foam::dictionary Foam::curvatureEstimators::blendedCurvature::fittedDict
(
    const dictionary& coeffs
)
{
    // rings: the fit's default is blended's (3)
    dictionary fitCoeffs;
    wordList forwarded({"rings", "degree"});
    forwarded.append(fitted::blendKeywords());
    for (const word& key : forwarded)
    {
        const entry* e = coeffs.findEntry(key, keyType::LITERAL);
        if (e)
        {
            fitCoeffs.add(e->clone(fitCoeffs).ptr());
        }
    }
    // Named after blendedCoeffs, so that the fit's errors of the entries
    // forwarded point to where the user wrote them
    dictionary dict;
    dict.name() = coeffs.name();
    dict.add("estimator", fitted::typeName);
    dict.add(word(fitted::typeName + "Coeffs"), fitCoeffs);
    return dict;
}


Foam::dictionary Foam::curvatureEstimators::blendedCurvature::cotangentDict
(
    const dictionary& coeffs
)
{
    dictionary dict;
    dict.add("estimator", cotangent::typeName);
    dict.add("scheme", coeffs.getOrDefault<word>("scheme", "voronoi"));
    return dict;
}


Foam::curvatureKernels::ringIndicator
Foam::curvatureEstimators::blendedCurvature::indicatorAt
(
    const label pointi,
    const vector& normal,
    const scalar H,
    const scalar K
) const
{
    const surfaceNeighbourhoods& rings = fit_.neighbourhoods();
    const label e0 = rings.start(pointi);
    const label e2 = rings.ringEnd(pointi, 2);
    return curvatureKernels::ringIndicator
    (
        SubList<point>(fit_.entryPositions(), e2 - e0, e0),
        rings.ringEnd(pointi, 1) - e0, normal, H, K
    );
}


Foam::scalar Foam::curvatureEstimators::blendedCurvature::areaRatio
(
    const label pointi
) const
{
    return cotArea_[pointi]/area_[pointi];
}


Foam::scalar Foam::curvatureEstimators::blendedCurvature::weight
(
    const scalar r,
    scalar& dwdr
) const
{
    // S of log r between log lower and log upper
    return curvatureKernels::logStep(r + VSMALL, lower_, upper_, dwdr);
}


bool Foam::curvatureEstimators::blendedCurvature::cutByBoundary
(
    const label pointi
) const
{
    const surfaceNeighbourhoods& rings = fit_.neighbourhoods();
    const label e2 = rings.ringEnd(pointi, min(label(2), rings.nRings()));
    for (label e = rings.start(pointi); e < e2; ++e)
    {
        if (rings.onBoundary(e))
        {
            return true;
        }
    }
    return false;
}


bool Foam::curvatureEstimators::blendedCurvature::cutByFeature
(
    const label pointi
) const
{
    const surfaceNeighbourhoods& rings = fit_.neighbourhoods();
    const label end = rings.ringEnd(pointi, rings.nRings());
    for (label e = rings.start(pointi); e < end; ++e)
    {
        if (entryFeatures_[e] > 0)
        {
            return true;
        }
    }
    return false;
}


Foam::label Foam::curvatureEstimators::blendedCurvature::firstRingOnFeature
(
    const label pointi
) const
{
    // On the crease no side; where the rings also reach an open boundary
    // (a wedge between the crease and the wall's edge) too few of the
    // side's samples (a boundary point of motorBike's fairing so fitted
    // gave H = -150, -1.5 across the crease)
    const surfaceNeighbourhoods& rings = fit_.neighbourhoods();
    if (entryFeatures_[rings.start(pointi)] > 0 || cutByBoundary(pointi))
    {
        return rings.nRings();
    }
    for (label ring = 1; ring <= rings.nRings(); ++ring)
    {
        for
        (
            label e = rings.ringEnd(pointi, ring - 1);
            e < rings.ringEnd(pointi, ring);
            ++e
        )
        {
            if (entryFeatures_[e] > 0)
            {
                return ring;
            }
        }
    }
    return rings.nRings();
}


Foam::scalar Foam::curvatureEstimators::blendedCurvature::boundaryWeight
(
    const label pointi,
    scalar& dwdq
) const
{
    // 0 for |q - 1| <= boundaryLower, 1 for |q - 1| >= boundaryUpper:
    // S is flat at q = 1, so w stays C1 there
    const scalar q = areaRatio(pointi);
    scalar dSdx;
    const scalar w = curvatureKernels::linearStep
    (
        mag(q - 1), boundaryLower_, boundaryUpper_, dSdx
    );
    dwdq = dSdx*sign(q - 1);
    return w;
}


Foam::scalar Foam::curvatureEstimators::blendedCurvature::ringWeight
(
    const label pointi,
    const vector& normal,
    scalar& r,
    scalar& dwdr,
    scalar& dwdq,
    bool& withIndicator
) const
{
    dwdr = 0;
    dwdq = 0;
    withIndicator = false;
    if (cutByFeature(pointi))
    {
        return 0;
    }
    if (cutByBoundary(pointi))
    {
        return boundaryWeight(pointi, dwdq);
    }
    const curvatureKernels::ringIndicator indicator
    (
        indicatorAt(pointi, normal, Hfit_[pointi], Kfit_[pointi])
    );
    withIndicator = indicator.valid();
    r = indicator.value();
    return withIndicator ? weight(r, dwdr) : 0;
}


Foam::scalar Foam::curvatureEstimators::blendedCurvature::spreadWeight
(
    const label pointi,
    const vector& normal,
    scalar& dwdHfit,
    scalar& dwdKfit,
    scalar& dwdHcot,
    scalar& dwdKcot,
    FixedList<scalar, 2>& dwdSpread,
    scalar& dwdResolution
) const
{
    // S of log(D/E) between log spreadLower and log spreadUpper, D the
    // difference of the two estimates' compared measures (total curvature
    // and H^2), E^2 the fits' spread of the same: the fit where the
    // cotangent departs from it by more than the fits' own error
    dwdHfit = dwdKfit = dwdHcot = dwdKcot = dwdResolution = 0;
    dwdSpread = scalar(0);

    // Not at a point of several sheets: there the fits see the sheets'
    // mean (touching spheres: a plane, every fit alike)
    const FixedList<scalar, 2>& parts = fit_.spreads()[pointi];
    if
    (
        !(parts[0] >= 0)
     || cutByFeature(pointi)
     || (surface_->topology().pointFlags()[pointi] & curvatureFlags::nonManifold)
    )
    {
        return 0;
    }

    // The 3-ring fit's part counts spreadFar where the rings resolve the
    // curvature (c <= resolutionLower): its error is then the larger by a
    // known factor, not a measure of the blend's; all of it where they
    // do not (c >= resolutionUpper), where the larger rings' error is
    // what the blend risks
    scalar share = 1;
    scalar dSharedc = 0;
    const curvatureKernels::ringIndicator indicator
    (
        indicatorAt(pointi, normal, Hfit_[pointi], Kfit_[pointi])
    );
    const scalar c = indicator.resolution();
    if (indicator.valid() && c > 0)
    {
        scalar dSdc;
        const scalar resolved = curvatureKernels::logStep
        (
            c, resolutionLower_, resolutionUpper_, dSdc
        );
        share = spreadFar_ + (1 - spreadFar_)*resolved;
        dSharedc = (1 - spreadFar_)*dSdc;
    }
    // E = 0 where the fits agree exactly: a plane, which they represent,
    // so that a cotangent departing from them is the one in error (w = 1
    // below; a dented quadrilateral's folded diagonal on a flat wall)
    const scalar E2 = parts[0] + share*parts[1];
    if (!(E2 >= 0))
    {
        return 0;
    }

    // D^2 = |X_fit - X_cot|^2 of the compared measures
    curvatureKernels::comparedCurvatureList dXfitdH, dXfitdK, dXcotdH, dXcotdK;
    const curvatureKernels::comparedCurvatureList Xfit =
        curvatureKernels::comparedCurvatures
        (
            Hfit_[pointi], Kfit_[pointi], dXfitdH, dXfitdK
        );
    const curvatureKernels::comparedCurvatureList Xcot =
        curvatureKernels::comparedCurvatures
        (
            Hcot_[pointi], Kcot_[pointi], dXcotdH, dXcotdK
        );
    scalar D2 = 0;
    forAll(Xfit, j)
    {
        D2 += sqr(Xfit[j] - Xcot[j]);
    }
    // Outside the ramp w is 0 or 1 and flat, decided without dividing:
    // on a flat wall D^2 and E^2 are squares of round-off curvatures,
    // down to denormals (heights of 1e-79 give 1e-316), whose quotients
    // and reciprocals overflow, which traps where OpenFOAM traps.  D^2
    // below VSMALL is agreement of the two estimates.
    if (!(D2 > VSMALL) || D2 <= sqr(spreadLower_)*E2)
    {
        return 0;
    }
    if (D2 >= sqr(spreadUpper_)*E2)
    {
        return 1;
    }
    // S of log(D/E) between log spreadLower and log spreadUpper
    const scalar ratio = sqrt(D2/E2);
    scalar dwdRatio;
    const scalar w = curvatureKernels::logStep
    (
        ratio, spreadLower_, spreadUpper_, dwdRatio
    );
    const scalar dwdD2 = dwdRatio*ratio/(2*D2);
    forAll(Xfit, j)
    {
        const scalar dwdX = 2*dwdD2*(Xfit[j] - Xcot[j]);
        dwdHfit += dwdX*dXfitdH[j];
        dwdKfit += dwdX*dXfitdK[j];
        dwdHcot -= dwdX*dXcotdH[j];
        dwdKcot -= dwdX*dXcotdK[j];
    }
    // (E^2 = D^2/ratio^2: D^2 > VSMALL bounds it)
    const scalar dwdE2 = -dwdRatio*pow3(ratio)/(2*D2);
    dwdSpread[0] = dwdE2;
    dwdSpread[1] = dwdE2*share;
    dwdResolution = dwdE2*parts[1]*dSharedc;
    return w;
}


Foam::scalar Foam::curvatureEstimators::blendedCurvature::areaWeight
(
    const label pointi,
    scalar& dwdq
) const
{
    // 1 for q <= areaLower, 0 for q >= areaUpper: the fit where the
    // area scheme's A_M has lost most of the face area it stands for
    scalar dSdx;
    const scalar w = curvatureKernels::linearStep
    (
        -areaRatio(pointi), -areaUpper_, -areaLower_, dSdx
    );
    dwdq = -dSdx;
    return w;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureEstimators::blendedCurvature::blendedCurvature
(
    const dictionary& dict
)
:
    curvatureEstimator(dict),
    coeffs_(checkedCoeffs(dict)),
    lower_(1e-2),
    upper_(1e-1),
    areaLower_(0.5),
    areaUpper_(0.75),
    spreadLower_(1),
    spreadUpper_(3),
    spreadFar_(coeffs_.getOrDefault<scalar>("spreadFar", 0.25)),
    resolutionLower_(0.0125),
    resolutionUpper_(0.05),
    boundaryLower_(0.01),
    boundaryUpper_(0.05),
    fit_(fittedDict(coeffs_)),
    cot_(cotangentDict(coeffs_)),
    surface_(nullptr)
{
    readBounds(coeffs_, "lower", "upper", lower_, upper_);
    readBounds(coeffs_, "areaLower", "areaUpper", areaLower_, areaUpper_);
    readBounds
    (
        coeffs_, "spreadLower", "spreadUpper", spreadLower_, spreadUpper_
    );
    readBounds
    (
        coeffs_, "resolutionLower", "resolutionUpper",
        resolutionLower_, resolutionUpper_
    );
    readBounds
    (
        coeffs_, "boundaryLower", "boundaryUpper",
        boundaryLower_, boundaryUpper_
    );
    if (!(spreadFar_ > 0) || spreadFar_ > 1)
    {
        FatalIOErrorInFunction(coeffs_)
            << "spreadFar " << spreadFar_ << " must be 0 < spreadFar <= 1"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::curvatureEstimators::blendedCurvature::keywords() const
{
    return wordList({"estimator", typeName + "Coeffs"});
}


Foam::string Foam::curvatureEstimators::blendedCurvature::description() const
{
    return
        "blend of " + fit_.description() + " and "
      + cot_.description() + ", weight lower " + Foam::name(lower_)
      + " upper " + Foam::name(upper_) + ", area ratio "
      + Foam::name(areaLower_) + " to " + Foam::name(areaUpper_)
      + ", spread ratio " + Foam::name(spreadLower_) + " to "
      + Foam::name(spreadUpper_) + " (3-ring part " + Foam::name(spreadFar_)
      + " below resolution " + Foam::name(resolutionLower_) + ", 1 above "
      + Foam::name(resolutionUpper_) + ")";
}


void Foam::curvatureEstimators::blendedCurvature::accumulate
(
    const curvatureSurface& surface,
    const surfaceGeometry& geometry,
    const pointField& points,
    fieldBundle& ownSums
)
{
    surface_ = &surface;

    // The node's A_M and N_M are the barycentric ones of the fit
    // (positive wherever its faces are); the cotangent's own (its area
    // scheme's, paired with its Laplacian, which vanish at some obtuse
    // fans and creases) are completed with the own sums, for it alone
    accumulateOf(cot_, surface, geometry, points, ownSums);
    cotArea_ = areaOf(cot_);
    cotNormalSum_ = normalSumOf(cot_);
    cotInvalid_ = degenerateOf(cot_);
    ownSums.add(cotArea_).add(cotNormalSum_).add(cotInvalid_);

    // Degenerate where the faces are (the fit's: a zero-area face); an
    // invalid element of the cotangent only (a quadrilateral with three
    // points on a line: one of its two triangulations has a zero-area
    // triangle) leaves the point to the fit
    accumulateOf(fit_, surface, geometry, points, ownSums);
    area_ = areaOf(fit_);
    normalSum_ = normalSumOf(fit_);
    degenerate_ = degenerateOf(fit_);
}


void Foam::curvatureEstimators::blendedCurvature::curvatures
(
    const boolList& wanted,
    scalarField& H,
    scalarField& K
) const
{
    const label nPoints = wanted.size();
    resetList(Hcot_, nPoints);
    resetList(Kcot_, nPoints);
    resetList(Hfit_, nPoints);
    resetList(Kfit_, nPoints);
    resetList(w_, nPoints);
    fit_.neighbourhoods().entryValues(featureCounts(), entryFeatures_);

    // The cotangent where its elements are valid and its A_M positive.
    // Where the fit may enter for the area ratio (w_q > 0) or for want of
    // the cotangent, and its rings reach a crease (obtuse fans of cells
    // refined next to it, whose signed Voronoi parts cancel), it is the
    // fit of the rings up to the first that reaches the crease: of one
    // side, whose points are the nearer (the other side's lie a ring
    // beyond the crease's)
    cotWanted_.setSize(nPoints);
    labelList& ringLimits = fit_.ringLimits();
    ringLimits.setSize(nPoints);
    ringLimits = fit_.neighbourhoods().nRings();
    forAll(wanted, pointi)
    {
        cotWanted_[pointi] =
            wanted[pointi] && cotArea_[pointi] > 0
         && mag(cotNormalSum_[pointi]) > 0 && !(cotInvalid_[pointi] > 0);
        if
        (
            wanted[pointi]
         && (
                !cotWanted_[pointi]
             || (area_[pointi] > 0 && areaRatio(pointi) < areaUpper_)
            )
        )
        {
            ringLimits[pointi] = firstRingOnFeature(pointi);
        }
    }
    curvaturesOf(cot_, cotWanted_, cotArea_, cotNormalSum_, Hcot_, Kcot_);
    curvaturesOf(fit_, wanted, Hfit_, Kfit_);

    // The weights, from the fit's curvature (the cotangent's is the one
    // in doubt): w = 1 - (1 - w_r)(1 - w_q)(1 - w_s), the fit where the
    // ring (the indicator r, or |q - 1| where a boundary cuts it), the
    // area ratio q or the estimates' difference against the fits' spread
    // asks for it; w_r = w_s = 0 where the fit's rings reach a feature
    // (where w_q > 0 the fit is then of one side), w_r = 0 without ring
    // 2, w_s = 0 without the spread, w = 0 without a fit, w = 1 without
    // the cotangent's A_M
    const scalar notANumber = std::numeric_limits<scalar>::quiet_NaN();
    const nodalCurvature& estimate = partialResult();
    withFit_.setSize(nPoints);
    withFit_ = false;
    forAll(wanted, pointi)
    {
        if (!wanted[pointi])
        {
            continue;
        }
        withFit_[pointi] =
            std::isfinite(Hfit_[pointi]) && std::isfinite(Kfit_[pointi]);
        if (!withFit_[pointi])
        {
            // No estimate without either (flagged degenerate)
            H[pointi] = cotWanted_[pointi] ? Hcot_[pointi] : notANumber;
            K[pointi] = cotWanted_[pointi] ? Kcot_[pointi] : notANumber;
            continue;
        }
        if (!cotWanted_[pointi])
        {
            w_[pointi] = 1;
            H[pointi] = Hfit_[pointi];
            K[pointi] = Kfit_[pointi];
            continue;
        }
        scalar r, dwdr, dwrdq, dwdq;
        bool withIndicator;
        const scalar wr = ringWeight
        (
            pointi, estimate.normal[pointi], r, dwdr, dwrdq, withIndicator
        );
        const scalar wq = areaWeight(pointi, dwdq);
        scalar dwsdHfit, dwsdKfit, dwsdHcot, dwsdKcot, dwsdc;
        FixedList<scalar, 2> dwsdSpread;
        const scalar ws = spreadWeight
        (
            pointi, estimate.normal[pointi], dwsdHfit, dwsdKfit, dwsdHcot,
            dwsdKcot, dwsdSpread, dwsdc
        );
        const scalar w = 1 - (1 - wr)*(1 - wq)*(1 - ws);
        w_[pointi] = w;
        H[pointi] = w*Hfit_[pointi] + (1 - w)*Hcot_[pointi];
        K[pointi] = w*Kfit_[pointi] + (1 - w)*Kcot_[pointi];
    }
}


void Foam::curvatureEstimators::blendedCurvature::curvaturesAdjoint
(
    const boolList& wanted,
    const scalarField& dCdH,
    const scalarField& dCdK,
    vectorField& dCdUnitNormal,
    scalarField& dCdArea,
    fieldBundle& dCdOwnSums
) const
{
    const label nPoints = wanted.size();
    scalarField dCdHfit(nPoints, Zero);
    scalarField dCdKfit(nPoints, Zero);
    scalarField dCdHcot(nPoints, Zero);
    scalarField dCdKcot(nPoints, Zero);

    // The weights: dC/dw to the entries (the counting copy, as the fits),
    // to H_fit, K_fit (the fits' seeds) and n_M (every copy), and through
    // q to the two A_M (every copy)
    const nodalCurvature& estimate = result();
    const boolList& counted = surface_->synchroniser().counted();
    vectorField& dCdEntries = fit_.startEntryAdjoint();
    resetList(dCdCotArea_, nPoints);
    List<FixedList<scalar, 2>>& dCdSpread = fit_.spreadAdjoint();
    dCdSpread.setSize(nPoints);
    dCdSpread = FixedList<scalar, 2>(scalar(0));
    forAll(wanted, pointi)
    {
        if (!wanted[pointi])
        {
            continue;
        }
        if (!withFit_[pointi])
        {
            dCdHcot[pointi] = dCdH[pointi];
            dCdKcot[pointi] = dCdK[pointi];
            continue;
        }
        const scalar w = w_[pointi];
        dCdHfit[pointi] = w*dCdH[pointi];
        dCdKfit[pointi] = w*dCdK[pointi];
        if (!cotWanted_[pointi])
        {
            continue;
        }
        dCdHcot[pointi] = (1 - w)*dCdH[pointi];
        dCdKcot[pointi] = (1 - w)*dCdK[pointi];

        const vector& n = estimate.normal[pointi];
        scalar r, dwdr, dwrdq, dwdq;
        bool withIndicator;
        const scalar wr =
            ringWeight(pointi, n, r, dwdr, dwrdq, withIndicator);
        const scalar wq = areaWeight(pointi, dwdq);
        scalar dwsdHfit, dwsdKfit, dwsdHcot, dwsdKcot, dwsdc;
        FixedList<scalar, 2> dwsdSpread;
        const scalar ws = spreadWeight
        (
            pointi, n, dwsdHfit, dwsdKfit, dwsdHcot, dwsdKcot, dwsdSpread,
            dwsdc
        );
        const scalar dCdw =
            dCdH[pointi]*(Hfit_[pointi] - Hcot_[pointi])
          + dCdK[pointi]*(Kfit_[pointi] - Kcot_[pointi]);
        // w_r through r, the 3-ring part's share of w_s through the
        // resolution c: to H_fit, K_fit, n_M and the entries (the
        // counting copy of the point, as the fits)
        const scalar dCdws = dCdw*(1 - wr)*(1 - wq);
        const scalar dCdr =
            withIndicator ? dCdw*(1 - wq)*(1 - ws)*dwdr : 0;
        if (dCdr != 0 || dCdws*dwsdc != 0)
        {
            const surfaceNeighbourhoods& rings = fit_.neighbourhoods();
            const label e0 = rings.start(pointi);
            SubList<vector> dCdRingEntries
            (
                dCdEntries, rings.ringEnd(pointi, 2) - e0, e0
            );
            indicatorAt(pointi, n, Hfit_[pointi], Kfit_[pointi]).adjoint
            (
                dCdr, dCdws*dwsdc, dCdHfit[pointi], dCdKfit[pointi],
                dCdUnitNormal[pointi],
                counted[pointi] ? &dCdRingEntries : nullptr
            );
        }
        // w_s: through both estimates' H and K and the fits' spread
        dCdHfit[pointi] += dCdws*dwsdHfit;
        dCdKfit[pointi] += dCdws*dwsdKfit;
        dCdHcot[pointi] += dCdws*dwsdHcot;
        dCdKcot[pointi] += dCdws*dwsdKcot;
        dCdSpread[pointi][0] = dCdws*dwsdSpread[0];
        dCdSpread[pointi][1] = dCdws*dwsdSpread[1];
        // q = A_cot/A, in w_q and (cut by a boundary) in w_r
        const scalar dCdq =
            dCdw*(1 - ws)*((1 - wr)*dwdq + (1 - wq)*dwrdq);
        const scalar A = estimate.area[pointi];
        dCdCotArea_[pointi] += dCdq/A;
        dCdArea[pointi] -= dCdq*areaRatio(pointi)/A;
    }

    // The fits, added to the weights' part of their entries' adjoint
    curvaturesAdjointOf
    (
        fit_, withFit_, dCdHfit, dCdKfit, dCdUnitNormal, dCdArea, dCdOwnSums
    );

    // The cotangent on its own A_M and N_M
    vectorField dCdCotUnitNormal(nPoints, Zero);
    curvaturesAdjointOf
    (
        cot_, cotWanted_, dCdHcot, dCdKcot, dCdCotUnitNormal, dCdCotArea_,
        dCdOwnSums
    );
    resetList(dCdCotNormalSum_, nPoints);
    forAll(cotWanted_, pointi)
    {
        if (cotWanted_[pointi])
        {
            dCdCotNormalSum_[pointi] = unitVector::adjoint
            (
                cotNormalSum_[pointi], orientation()*dCdCotUnitNormal[pointi]
            );
        }
    }
    dCdOwnSums.add(dCdCotArea_).add(dCdCotNormalSum_);
}


void Foam::curvatureEstimators::blendedCurvature::accumulateAdjoint
(
    const curvatureSurface& surface,
    const surfaceGeometry& geometry,
    const pointField& points,
    const scalarField& dCdArea,
    const vectorField& dCdNormalSum,
    vectorField& dCdx
) const
{
    // The cotangent's own A_M and N_M; this estimator's are the fit's
    accumulateAdjointOf
    (
        cot_, surface, geometry, points, dCdCotArea_, dCdCotNormalSum_, dCdx
    );
    accumulateAdjointOf
    (
        fit_, surface, geometry, points, dCdArea, dCdNormalSum, dCdx
    );
}


void Foam::curvatureEstimators::blendedCurvature::diagnose
(
    pointDiagnostics& diagnostics
) const
{
    fit_.fitDiagnostics(withFit_, result().normal, diagnostics);
    forAll(withFit_, pointi)
    {
        diagnostics.fittedShare[pointi] = withFit_[pointi] ? w_[pointi] : 0;
    }
}

// ************************************************************************* //
