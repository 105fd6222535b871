/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    Test-jetFit

Description
    Checks of the jet-fitting kernels on neighbourhoods sampled from
    analytic surfaces (sampling.H), one group per run, driven by
    tests/test_jetFit.py:

        Test-jetFit -check <name>

    Checks (-check <name>):
        adjoint          dC/dx of one fit against central differences
        convergence      errors at h = 0.1 ... 0.0125 per degree and ring
        noise            adaptive blend and every fixed fit, with noise
        adaptiveAdjoint  dC/dx of the blend against central differences
        exactness        polynomial surfaces of the fit's degree
        invariance       rigid motions of the input
        sign             the orientation convention on a sphere
        describe         a fit solved without its principal frame and
                         condition number, then described: the same fit

    Prints one line per measurement; the Python test reads them and states
    the tolerances.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "jetFit.H"
#include "adaptiveJetFit.H"
#include "sampling.H"

using namespace Foam;
using namespace Foam::jetFitTest;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Central differences of C at the points' coordinates
static List<vector> gradientFD
(
    const std::function<scalar(const pointField&)>& C,
    const pointField& points,
    const scalar step
)
{
    List<vector> g(points.size(), Zero);
    pointField moved(points);
    forAll(points, i)
    {
        for (direction c = 0; c < 3; ++c)
        {
            moved[i][c] = points[i][c] + step;
            const scalar plus = C(moved);
            moved[i][c] = points[i][c] - step;
            const scalar minus = C(moved);
            moved[i][c] = points[i][c];
            g[i][c] = (plus - minus)/(2*step);
        }
    }
    return g;
}


//- max |a - b| / max |a|
static scalar relativeDifference(const List<vector>& a, const List<vector>& b)
{
    scalar scale = 0;
    scalar error = 0;
    forAll(a, i)
    {
        scale = max(scale, cmptMax(cmptMag(a[i])));
        error = max(error, cmptMax(cmptMag(a[i] - b[i])));
    }
    return error/max(scale, VSMALL);
}


//- dC/dx of C = alpha H + beta K + gamma score of one fit against central
//  differences, over random neighbourhoods of every surface, every degree
//  and ring with enough samples
static void checkAdjoint()
{
    const List<analyticSurface> surfaces(testSurfaces());
    label pattern = 0;
    for (const analyticSurface& surface : surfaces)
    {
        for (label degree = 2; degree <= 4; ++degree)
        {
            for (label ring = 1; ring <= 4; ++ring)
            {
                for (label repeat = 0; repeat < 3; ++repeat, ++pattern)
                {
                    List<vector2D> offsets;
                    labelList rings;
                    latticePattern(pattern, 0.3, offsets, rings);
                    const scalar h = 0.1;
                    const pointField points
                    (
                        sampleNeighbourhood(surface, offsets, h, 1e-3, pattern)
                    );
                    scalar H0, K0;
                    vector n;
                    exactCurvature
                    (
                        surface.derivatives(surface.a0, surface.b0), H0, K0, n
                    );
                    const vector orientation(n + vector(0.1, -0.05, 0.02));

                    Random rng(1000 + pattern);
                    const scalar alpha = rng.position<scalar>(-1, 1);
                    const scalar beta = rng.position<scalar>(-1, 1);
                    const scalar gamma = rng.position<scalar>(-1, 1);

                    jetFit fit;
                    jetFitResult result;
                    if
                    (
                        !fit.build(points, rings, orientation, ring, degree)
                     || !fit.solve(degree, result)
                    )
                    {
                        Info<< "ADJOINT " << surface.name << " degree "
                            << degree << " ring " << ring << " rejected"
                            << " samples " << fit.nSamples() << nl;
                        continue;
                    }
                    // The score has units 1/m^2; its weight makes its part
                    // of C of the order of H's
                    const scalar scoreWeight = gamma/max(result.score, VSMALL)
                       *mag(result.H);

                    const auto C = [&](const pointField& x)
                    {
                        jetFit f;
                        jetFitResult r;
                        f.build(x, rings, orientation, ring, degree);
                        f.solve(degree, r);
                        return alpha*r.H + beta*r.K + scoreWeight*r.score;
                    };
                    List<vector> analytic(points.size(), Zero);
                    fit.adjoint
                    (
                        result, alpha, beta, scoreWeight, points, analytic
                    );
                    const scalar error = relativeDifference
                    (
                        analytic, gradientFD(C, points, 1e-6*h)
                    );
                    Info<< "ADJOINT " << surface.name << " degree " << degree
                        << " ring " << ring << " samples " << result.nSamples
                        << " relativeError " << error << nl;
                }
            }
        }
    }
}


//- RMS errors of H, K and k1^2 + k2^2 over 20 irregular patterns (jitter
//  0.3 h, fixed across h) at h = 0.1, 0.05, 0.025, 0.0125, per surface,
//  degree and ring
static void checkConvergence()
{
    const List<analyticSurface> surfaces(testSurfaces());
    const label nPatterns = 20;
    for (const analyticSurface& surface : surfaces)
    {
        scalar H0, K0;
        vector n;
        exactCurvature(surface.derivatives(surface.a0, surface.b0), H0, K0, n);
        const scalar total0 = 4*H0*H0 - 2*K0;
        for (label degree = 2; degree <= 4; ++degree)
        {
            for (label ring = 2; ring <= 3; ++ring)
            {
                for (const scalar h : {0.1, 0.05, 0.025, 0.0125})
                {
                    scalar eH = 0, eK = 0, eTotal = 0;
                    label nFits = 0;
                    for (label pattern = 0; pattern < nPatterns; ++pattern)
                    {
                        List<vector2D> offsets;
                        labelList rings;
                        latticePattern(pattern, 0.3, offsets, rings);
                        const pointField points
                        (
                            sampleNeighbourhood(surface, offsets, h)
                        );
                        jetFit fit;
                        jetFitResult r;
                        if
                        (
                            fit.build(points, rings, n, ring, degree)
                         && fit.solve(degree, r)
                        )
                        {
                            eH += sqr(r.H - H0);
                            eK += sqr(r.K - K0);
                            eTotal += sqr(sqr(r.k1) + sqr(r.k2) - total0);
                            ++nFits;
                        }
                    }
                    Info<< "CONVERGENCE " << surface.name << " degree "
                        << degree << " ring " << ring << " h " << h
                        << " fits " << nFits
                        << " H " << ::sqrt(eH/max(nFits, 1))
                        << " K " << ::sqrt(eK/max(nFits, 1))
                        << " total " << ::sqrt(eTotal/max(nFits, 1)) << nl;
                }
            }
        }
    }
}


//- RMS errors of H, K and k1^2 + k2^2 of the adaptive blend and of every
//  fixed degree and ring, over 40 irregular neighbourhoods (jitter 0.3 h,
//  h = 0.1) of each surface, with noise of 0, 0.1 % and 1 % of h
static void checkNoise()
{
    const List<analyticSurface> surfaces(testSurfaces());
    const label nPatterns = 40;
    const scalar h = 0.1;
    for (const scalar noise : {0.0, 0.001, 0.01})
    {
        for (const analyticSurface& surface : surfaces)
        {
            scalar H0, K0;
            vector n;
            exactCurvature
            (
                surface.derivatives(surface.a0, surface.b0), H0, K0, n
            );
            const scalar total0 = 4*H0*H0 - 2*K0;

            // Index 0: adaptive; 1 + 4 (degree - 2) + ring - 1: fixed
            const label nConfigs = 1 + 3*4;
            List<vector> errors(nConfigs, Zero);
            labelList nFits(nConfigs, Zero);
            scalarList meanDegree(1, Zero), meanRing(1, Zero);

            for (label pattern = 0; pattern < nPatterns; ++pattern)
            {
                List<vector2D> offsets;
                labelList rings;
                latticePattern(pattern, 0.3, offsets, rings);
                const pointField points
                (
                    sampleNeighbourhood
                    (
                        surface, offsets, h, noise, 7919*pattern + 1
                    )
                );
                const auto add = [&](const label config, const scalar H,
                    const scalar K, const scalar k1, const scalar k2)
                {
                    errors[config][0] += sqr(H - H0);
                    errors[config][1] += sqr(K - K0);
                    errors[config][2] += sqr(sqr(k1) + sqr(k2) - total0);
                    ++nFits[config];
                };

                adaptiveJetFit adaptive;
                adaptiveJetFitResult a;
                if (adaptive.estimate(points, rings, n, a))
                {
                    add(0, a.fit.H, a.fit.K, a.fit.k1, a.fit.k2);
                    meanDegree[0] += a.meanDegree;
                    meanRing[0] += a.meanRing;
                }
                for (label degree = 2; degree <= 4; ++degree)
                {
                    for (label ring = 1; ring <= 4; ++ring)
                    {
                        jetFit fit;
                        jetFitResult r;
                        if
                        (
                            fit.build(points, rings, n, ring, degree)
                         && fit.solve(degree, r)
                        )
                        {
                            add
                            (
                                1 + 4*(degree - 2) + ring - 1,
                                r.H, r.K, r.k1, r.k2
                            );
                        }
                    }
                }
            }

            forAll(errors, config)
            {
                if (nFits[config] < nPatterns)
                {
                    continue;
                }
                Info<< "NOISE " << noise << ' ' << surface.name << ' ';
                if (config == 0)
                {
                    Info<< "adaptive";
                }
                else
                {
                    Info<< "degree" << 2 + (config - 1)/4
                        << "ring" << 1 + (config - 1) % 4;
                }
                Info<< " H " << ::sqrt(errors[config][0]/nFits[config])
                    << " K " << ::sqrt(errors[config][1]/nFits[config])
                    << " total " << ::sqrt(errors[config][2]/nFits[config]);
                if (config == 0)
                {
                    Info<< " meanDegree " << meanDegree[0]/nFits[0]
                        << " meanRing " << meanRing[0]/nFits[0];
                }
                Info<< nl;
            }
        }
    }
}


//- dC/dx of C = alpha H + beta K of the adaptive blend against central
//  differences (step 1e-8 h: where the fits are nearly exact the blend's
//  weights turn over displacements of order 1e-6 h, so larger steps
//  measure their curvature, not the gradient): three neighbourhoods of
//  each surface, clean and with noise of 0.1 % and 1 % of h
static void checkAdaptiveAdjoint()
{
    label pattern = 0;
    for (const analyticSurface& surface : testSurfaces())
    {
        for (const scalar noise : {0.0, 0.001, 0.01})
        {
            for (label repeat = 0; repeat < 3; ++repeat, ++pattern)
            {
                List<vector2D> offsets;
                labelList rings;
                latticePattern(500 + pattern, 0.3, offsets, rings);
                const scalar h = 0.1;
                const pointField points
                (
                    sampleNeighbourhood(surface, offsets, h, noise, pattern)
                );
                scalar H0, K0;
                vector n;
                exactCurvature
                (
                    surface.derivatives(surface.a0, surface.b0), H0, K0, n
                );
                Random rng(2000 + pattern);
                const scalar alpha = rng.position<scalar>(-1, 1);
                const scalar beta = rng.position<scalar>(-1, 1);

                adaptiveJetFit adaptive;
                adaptiveJetFitResult result;
                if (!adaptive.estimate(points, rings, n, result))
                {
                    Info<< "ADAPTIVEADJOINT " << surface.name << " noise "
                        << noise << " rejected" << nl;
                    continue;
                }
                const auto C = [&](const pointField& x)
                {
                    adaptiveJetFit a;
                    adaptiveJetFitResult r;
                    a.estimate(x, rings, n, r);
                    return alpha*r.fit.H + beta*r.fit.K;
                };
                List<vector> analytic(points.size(), Zero);
                adaptive.adjoint(alpha, beta, points, analytic);
                Info<< "ADAPTIVEADJOINT " << surface.name << " noise "
                    << noise << " candidates " << result.nCandidates
                    << " relativeError "
                    << relativeDifference
                       (
                           analytic, gradientFD(C, points, 1e-8*h)
                       )
                    << nl;
            }
        }
    }
}


//- A random polynomial surface z = P(x, y) of this degree (coefficients in
//  [-1, 1], up to 1/2 for the linear ones), sampled at the jittered
//  lattice of spacing 0.15 in its own frame, then turned and moved by a
//  random rigid motion; the fit of the same degree in the polynomial's
//  frame (buildInFrame) against P's exact curvature at the centre; and
//  through the covariance frame where P is even (only even degrees, with
//  a centrally symmetric lattice: then the covariance normal is the
//  polynomial's z axis)
static void checkExactness()
{
    for (label degree = 2; degree <= 4; ++degree)
    {
        for (label repeat = 0; repeat < 5; ++repeat)
        {
            Random rng(100*degree + repeat);
            const label m = jetFit::nCoefficients(degree);
            scalarList c(m);
            forAll(c, j)
            {
                c[j] = rng.position<scalar>(-1, 1);
            }
            c[1] *= 0.5;
            c[2] *= 0.5;
            const auto P = [&](const scalar x, const scalar y, const label d)
            {
                scalar z = 0;
                label j = 0;
                for (label g = 0; g <= d; ++g)
                {
                    for (label q = 0; q <= g; ++q, ++j)
                    {
                        z += c[j]*::pow(x, g - q)*::pow(y, q);
                    }
                }
                return z;
            };

            // A random rotation (from a random unit quaternion) and shift
            scalar q[4];
            scalar norm = 0;
            for (label k = 0; k < 4; ++k)
            {
                q[k] = rng.GaussNormal<scalar>();
                norm += q[k]*q[k];
            }
            for (label k = 0; k < 4; ++k)
            {
                q[k] /= ::sqrt(norm);
            }
            const scalar w = q[0], a = q[1], b = q[2], e = q[3];
            const tensor Q
            (
                1 - 2*(b*b + e*e), 2*(a*b - e*w), 2*(a*e + b*w),
                2*(a*b + e*w), 1 - 2*(a*a + e*e), 2*(b*e - a*w),
                2*(a*e - b*w), 2*(b*e + a*w), 1 - 2*(a*a + b*b)
            );
            const vector shift
            (
                rng.position<scalar>(-5, 5),
                rng.position<scalar>(-5, 5),
                rng.position<scalar>(-5, 5)
            );

            for (const bool even : {false, true})
            {
                if (even && degree == 3)
                {
                    continue;
                }
                if (even)
                {
                    // Only the terms of even degree
                    label j = 0;
                    for (label g = 0; g <= degree; ++g)
                    {
                        for (label qq = 0; qq <= g; ++qq, ++j)
                        {
                            if (g % 2)
                            {
                                c[j] = 0;
                            }
                        }
                    }
                }
                List<vector2D> offsets;
                labelList rings;
                latticePattern(7 + repeat, even ? 0 : 0.3, offsets, rings);
                pointField points(offsets.size());
                forAll(offsets, k)
                {
                    const scalar x = 0.15*offsets[k].x();
                    const scalar y = 0.15*offsets[k].y();
                    points[k] = (Q & vector(x, y, P(x, y, degree))) + shift;
                }

                // P's curvature at the centre (0, 0, c_0)
                curvatureKernels::graphJet jet;
                jet.fu = c[1];
                jet.fv = c[2];
                jet.fuu = 2*c[3];
                jet.fuv = c[4];
                jet.fvv = 2*c[5];
                scalar H0, K0;
                curvatureKernels::graphCurvature(jet, H0, K0);

                const vector normal(Q & vector(0, 0, 1));
                jetFit fit;
                jetFitResult r;
                const bool ok =
                    even
                  ? fit.build(points, rings, normal, 4, degree)
                  : fit.buildInFrame(points, rings, normal, normal, 4, degree);
                if (!ok || !fit.solve(degree, r))
                {
                    Info<< "EXACTNESS degree " << degree << " rejected" << nl;
                    continue;
                }
                Info<< "EXACTNESS degree " << degree
                    << (even ? " covarianceFrame" : " givenFrame")
                    << " H " << H0 << " K " << K0
                    << " errorH " << mag(r.H - H0)
                    << " errorK " << mag(r.K - K0)
                    << " residual " << r.residual
                    << " condition " << r.conditionNumber << nl;
            }
        }
    }
}


//- Relative changes of a result under a rigid motion Q
static void printInvariance
(
    const string& what,
    const jetFitResult& a,
    const jetFitResult& b,
    const tensor& Q
)
{
    const scalar scale = mag(a.k1) + mag(a.k2);
    Info<< "INVARIANCE " << what.c_str()
        << " H " << mag(a.H - b.H)/scale
        << " K " << mag(a.K - b.K)/sqr(scale)
        << " k1 " << mag(a.k1 - b.k1)/scale
        << " k2 " << mag(a.k2 - b.k2)/scale
        << " residual " << mag(a.residual - b.residual)/a.residual
        << " score " << mag(a.score - b.score)/a.score
        << " normal " << mag((Q & a.normal) - b.normal)
        << " direction1 " << 1 - mag((Q & a.direction1) & b.direction1)
        << nl;
}


//- An irregular neighbourhood of the surface's point (lattice pattern
//  seed, noise 0.1 % of h = 0.1 in pattern noiseSeed) and its exact normal
static pointField irregularNeighbourhood
(
    const analyticSurface& surface,
    const label seed,
    const label noiseSeed,
    labelList& rings,
    vector& normal
)
{
    List<vector2D> offsets;
    latticePattern(seed, 0.3, offsets, rings);
    scalar H0, K0;
    exactCurvature
    (
        surface.derivatives(surface.a0, surface.b0), H0, K0, normal
    );
    return sampleNeighbourhood(surface, offsets, 0.1, 0.001, noiseSeed);
}


//- The same neighbourhood turned and moved by random rigid motions: H, K,
//  k1, k2, the residual and the score unchanged, the normal and the
//  principal directions turned with it, for every degree and for the
//  adaptive blend
static void checkInvariance()
{
    label pattern = 0;
    for (const analyticSurface& surface : testSurfaces())
    {
        labelList rings;
        vector n;
        const pointField points
        (
            irregularNeighbourhood
            (
                surface, 900 + pattern, pattern + 1, rings, n
            )
        );
        ++pattern;

        for (label motion = 0; motion < 3; ++motion)
        {
            Random rng(3000 + 10*pattern + motion);
            const vector axis
            (
                rng.GaussNormal<scalar>(),
                rng.GaussNormal<scalar>(),
                rng.GaussNormal<scalar>()
            );
            const scalar angle = rng.position<scalar>(0, 3);
            // Rodrigues
            const vector k(axis/mag(axis));
            const tensor Kx
            (
                0, -k.z(), k.y(),
                k.z(), 0, -k.x(),
                -k.y(), k.x(), 0
            );
            const tensor Q
            (
                tensor::I + ::sin(angle)*Kx + (1 - ::cos(angle))*(Kx & Kx)
            );
            const vector shift(rng.position<scalar>(-100, 100), 3.3, -17);
            const pointField moved((Q & points) + shift);

            for (label degree = 2; degree <= 4; ++degree)
            {
                jetFit a, b;
                jetFitResult ra, rb;
                a.build(points, rings, n, 3, degree);
                a.solve(degree, ra);
                b.build(moved, rings, Q & n, 3, degree);
                b.solve(degree, rb);
                printInvariance
                (
                    surface.name + " degree " + Foam::name(degree), ra, rb, Q
                );
            }
            adaptiveJetFit a, b;
            adaptiveJetFitResult ra, rb;
            a.estimate(points, rings, n, ra);
            b.estimate(moved, rings, Q & n, rb);
            printInvariance(surface.name + " adaptive", ra.fit, rb.fit, Q);
        }
    }
}


//- solve() of the curvature only, then describe(), against a full solve():
//  the same fit to the last bit, and the deferred parts not set before
static void checkDescribe()
{
    label pattern = 0;
    for (const analyticSurface& surface : testSurfaces())
    {
        labelList rings;
        vector n;
        const pointField points
        (
            irregularNeighbourhood
            (
                surface, 950 + pattern, pattern + 1, rings, n
            )
        );
        ++pattern;

        jetFit fit;
        fit.build(points, rings, n, 3, 4);
        for (label degree = 2; degree <= 4; ++degree)
        {
            jetFitResult full, split;
            fit.solve(degree, full);
            fit.solve(degree, split, jetFit::solution::curvature);
            const bool deferred =
                split.k1 == 0 && split.k2 == 0 && split.conditionNumber == 0
             && split.normal == vector::zero
             && split.direction1 == vector::zero
             && !split.withResiduals && split.rss == 0
             && split.residual == 0 && split.score == 0;
            fit.describe(split);
            Info<< "DESCRIBE " << surface.name.c_str() << " degree " << degree
                << " deferred " << label(deferred)
                << " H " << mag(full.H - split.H)
                << " K " << mag(full.K - split.K)
                << " k1 " << mag(full.k1 - split.k1)
                << " k2 " << mag(full.k2 - split.k2)
                << " normal " << mag(full.normal - split.normal)
                << " direction1 " << mag(full.direction1 - split.direction1)
                << " direction2 " << mag(full.direction2 - split.direction2)
                << " condition "
                << mag(full.conditionNumber - split.conditionNumber)
                << " score " << mag(full.score - split.score)
                << " rss " << mag(full.rss - split.rss)
                << " residual " << mag(full.residual - split.residual)
                << " variance " << mag(full.variance - split.variance)
                << nl;
        }
    }
}


//- Sign convention: a sphere of radius 2 with the orientation towards its
//  centre has H = +1/2, away from it H = -1/2; K = 1/4 either way
static void checkSign()
{
    List<vector2D> offsets;
    labelList rings;
    latticePattern(1, 0.3, offsets, rings);
    pointField points(sampleNeighbourhood(testSurfaces()[0], offsets, 0.05));
    points *= 2;
    const vector outward(points[0]/mag(points[0]));
    for (const scalar side : {-1.0, 1.0})
    {
        jetFit fit;
        jetFitResult r;
        fit.build(points, rings, side*outward, 3, 4);
        fit.solve(4, r);
        Info<< "SIGN orientation " << (side < 0 ? "inward" : "outward")
            << " H " << r.H << " K " << r.K
            << " normalDotOrientation " << (r.normal & (side*outward)) << nl;
    }
}


int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::noBanner();
    argList::addOption("check", "name", "adjoint");
    argList args(argc, argv);

    const word check(args.getOrDefault<word>("check", "adjoint"));
    if (check == "adjoint")
    {
        checkAdjoint();
    }
    else if (check == "convergence")
    {
        checkConvergence();
    }
    else if (check == "noise")
    {
        checkNoise();
    }
    else if (check == "adaptiveAdjoint")
    {
        checkAdaptiveAdjoint();
    }
    else if (check == "exactness")
    {
        checkExactness();
    }
    else if (check == "invariance")
    {
        checkInvariance();
    }
    else if (check == "sign")
    {
        checkSign();
    }
    else if (check == "describe")
    {
        checkDescribe();
    }
    else
    {
        FatalErrorInFunction
            << "Unknown check " << check << nl
            << "Valid checks: (adjoint convergence noise adaptiveAdjoint"
            << " exactness invariance sign describe)" << exit(FatalError);
    }
    return 0;
}

// ************************************************************************* //
