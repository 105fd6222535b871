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

const Foam::scalar Foam::curvatureEstimators::blendedCurvature::flatness = 1e-4;
const Foam::scalar
    Foam::curvatureEstimators::blendedCurvature::resolutionFloor = 1e-12;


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
        wordList({"scheme", "rings", "degree", "lower", "upper"}),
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


Foam::dictionary Foam::curvatureEstimators::blendedCurvature::fittedDict
(
    const dictionary& coeffs
)
{
    dictionary fitCoeffs;
    fitCoeffs.add("rings", coeffs.getOrDefault<label>("rings", 3));
    const entry* degree = coeffs.findEntry("degree", keyType::LITERAL);
    if (degree)
    {
        fitCoeffs.add(degree->clone(fitCoeffs).ptr());
    }
    dictionary dict;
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


Foam::scalar Foam::curvatureEstimators::blendedCurvature::lattice
(
    const label n1,
    const label n2
)
{
    // mean xi xi^T over ring 2 / over ring 1 of the lattice
    if (n1 == 6 && n2 == 12)
    {
        return 3.5;
    }
    if (n1 == 8 && n2 == 16)
    {
        return 11.0/3.0;
    }
    return 3.6;
}


Foam::scalar Foam::curvatureEstimators::blendedCurvature::weight
(
    const scalar r,
    scalar& dwdr
) const
{
    // S of log r between log lower and log upper
    const scalar span = log(upper_/lower_);
    const scalar t = log((r + VSMALL)/lower_)/span;
    dwdr = (t > 0 && t < 1) ? 6*t*(1 - t)/(span*(r + VSMALL)) : 0;
    return curvatureKernels::smoothStep(t);
}


bool Foam::curvatureEstimators::blendedCurvature::indicator
(
    const label pointi,
    const vector& normal,
    const scalar H,
    const scalar K,
    scalar& r,
    const scalar dCdr,
    scalar* dCdH,
    scalar* dCdK,
    vector* dCdNormal,
    vectorField* dCdEntries
) const
{
    const surfaceNeighbourhoods& rings = fit_.neighbourhoods();
    const pointField& y = fit_.entryPositions();
    const label e0 = rings.start(pointi);
    const label e1 = rings.ringEnd(pointi, 1);
    const label e2 = rings.ringEnd(pointi, 2);
    const label n1 = e1 - e0 - 1;
    const label n2 = e2 - e1;
    if (n1 < 1 || n2 < 1)
    {
        return false;
    }

    // The ring centroids' offsets and the ring 2 radius
    const point& x = y[e0];
    vector a(Zero);
    for (label e = e0 + 1; e < e1; ++e)
    {
        a += y[e] - x;
    }
    a /= n1;
    vector b(Zero);
    scalar s2 = 0;
    for (label e = e1; e < e2; ++e)
    {
        b += y[e] - x;
        s2 += magSqr(y[e] - x);
    }
    b /= n2;
    s2 /= n2;
    if (!(s2 > 0))
    {
        return false;
    }

    // The non-smooth asymmetry, the anisotropy
    const vector d = b - lattice(n1, n2)*a;
    const scalar dn = d & normal;
    const vector dt = d - dn*normal;
    const scalar I2 = magSqr(dt)/s2;
    const scalar u = H*H - K;
    const scalar v = H*H;
    const scalar e = flatness/s2;
    const scalar D = u*u + v*v + e*e;
    const scalar rho = u*u/D;
    const scalar g = I2*rho;

    // The resolution: c = s^2 (k1^2 + k2^2)
    const scalar c = s2*(4*H*H - 2*K);
    const scalar Q = pow4(c) + resolutionFloor;
    r = g/Q;

    if (dCdr == 0)
    {
        return true;
    }

    // The reverse sweep
    const scalar dCdg = dCdr/Q;
    const scalar dCdc = -dCdr*g*4*pow3(c)/sqr(Q);
    *dCdH += dCdc*8*H*s2;
    *dCdK -= dCdc*2*s2;

    const scalar dCdI2 = dCdg*rho;
    const scalar dCdrho = dCdg*I2;
    const scalar dCdu = dCdrho*2*u*(D - u*u)/sqr(D);
    const scalar dCdv = -dCdrho*2*v*u*u/sqr(D);
    const scalar dCde = -dCdrho*2*e*u*u/sqr(D);
    *dCdH += (dCdu + dCdv)*2*H;
    *dCdK -= dCdu;

    const vector dCddt = dCdI2*2*dt/s2;
    const scalar dCds2 =
        -dCdI2*I2/s2 - dCde*e/s2 + dCdc*(4*H*H - 2*K);
    const vector dCdd = dCddt - (dCddt & normal)*normal;
    *dCdNormal -= (dCddt & normal)*d + dn*dCddt;

    if (dCdEntries)
    {
        vectorField& dCdy = *dCdEntries;
        vector dCdx(Zero);
        const vector dCda = -lattice(n1, n2)*dCdd/n1;
        for (label e = e0 + 1; e < e1; ++e)
        {
            dCdy[e] += dCda;
            dCdx -= dCda;
        }
        for (label e = e1; e < e2; ++e)
        {
            const vector dCdye = dCdd/n2 + dCds2*2*(y[e] - x)/n2;
            dCdy[e] += dCdye;
            dCdx -= dCdye;
        }
        dCdy[e0] += dCdx;
    }
    return true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureEstimators::blendedCurvature::blendedCurvature
(
    const dictionary& dict
)
:
    curvatureEstimator(dict),
    coeffs_(checkedCoeffs(dict)),
    lower_(coeffs_.getOrDefault<scalar>("lower", 1e-2)),
    upper_(coeffs_.getOrDefault<scalar>("upper", 1e-1)),
    fit_(fittedDict(coeffs_)),
    cot_(cotangentDict(coeffs_)),
    surface_(nullptr)
{
    if (!(lower_ > 0) || !(upper_ > lower_))
    {
        FatalIOErrorInFunction(coeffs_)
            << "lower " << lower_ << " and upper " << upper_
            << " must be 0 < lower < upper" << exit(FatalIOError);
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
      + " upper " + Foam::name(upper_);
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

    // The cotangent's ring sums are this estimator's (A_M, N_M pair with
    // its Laplacian); the fit's A_M and N_M are not used
    accumulateOf(cot_, surface, geometry, points, ownSums);
    area_ = areaOf(cot_);
    normalSum_ = normalSumOf(cot_);
    degenerate_ = degenerateOf(cot_);

    accumulateOf(fit_, surface, geometry, points, ownSums);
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
    curvaturesOf(cot_, wanted, Hcot_, Kcot_);
    curvaturesOf(fit_, wanted, Hfit_, Kfit_);

    // The weights, from the fit's curvature (the cotangent's is the one
    // in doubt); w = 0 without a fit
    const nodalCurvature& estimate = partialResult();
    withFit_.setSize(nPoints);
    withFit_ = false;
    forAll(wanted, pointi)
    {
        if (!wanted[pointi])
        {
            continue;
        }
        scalar r;
        withFit_[pointi] =
            std::isfinite(Hfit_[pointi]) && std::isfinite(Kfit_[pointi])
         && indicator
            (
                pointi, estimate.normal[pointi],
                Hfit_[pointi], Kfit_[pointi], r
            );
        if (withFit_[pointi])
        {
            scalar dwdr;
            const scalar w = weight(r, dwdr);
            w_[pointi] = w;
            H[pointi] = w*Hfit_[pointi] + (1 - w)*Hcot_[pointi];
            K[pointi] = w*Kfit_[pointi] + (1 - w)*Kcot_[pointi];
        }
        else
        {
            H[pointi] = Hcot_[pointi];
            K[pointi] = Kcot_[pointi];
        }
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
    // to H_fit, K_fit (the fits' seeds) and n_M (every copy)
    const nodalCurvature& estimate = result();
    const boolList& counted = surface_->synchroniser().counted();
    vectorField dCdEntries(fit_.entryPositions().size(), Zero);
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
        dCdHcot[pointi] = (1 - w)*dCdH[pointi];
        dCdKcot[pointi] = (1 - w)*dCdK[pointi];

        const vector& n = estimate.normal[pointi];
        scalar r, dwdr;
        indicator(pointi, n, Hfit_[pointi], Kfit_[pointi], r);
        weight(r, dwdr);
        const scalar dCdw =
            dCdH[pointi]*(Hfit_[pointi] - Hcot_[pointi])
          + dCdK[pointi]*(Kfit_[pointi] - Kcot_[pointi]);
        if (dwdr*dCdw != 0)
        {
            indicator
            (
                pointi, n, Hfit_[pointi], Kfit_[pointi], r, dCdw*dwdr,
                &dCdHfit[pointi], &dCdKfit[pointi], &dCdUnitNormal[pointi],
                counted[pointi] ? &dCdEntries : nullptr
            );
        }
    }

    // The fits (their entries' adjoint reset and filled), then the
    // weights' part of it
    curvaturesAdjointOf
    (
        fit_, withFit_, dCdHfit, dCdKfit, dCdUnitNormal, dCdArea, dCdOwnSums
    );
    fit_.entryAdjoint() += dCdEntries;

    curvaturesAdjointOf
    (
        cot_, wanted, dCdHcot, dCdKcot, dCdUnitNormal, dCdArea, dCdOwnSums
    );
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
    // A_M and N_M are the cotangent's; the fit's entries
    accumulateAdjointOf
    (
        cot_, surface, geometry, points, dCdArea, dCdNormalSum, dCdx
    );
    const label nPoints = surface.nPoints();
    accumulateAdjointOf
    (
        fit_, surface, geometry, points,
        scalarField(nPoints, Zero), vectorField(nPoints, Zero), dCdx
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
