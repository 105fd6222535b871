/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    Test-curvatureDerivatives

Description
    Each kernel's derivative on its own against central differences of its
    forward function: dualNumber's functions, the triangle shape, every area
    scheme's fractions (acute, obtuse, inside SGAC's band), the element
    kernel, the per-point adjoints (eqs. 2.38, 3.7, the unit normal, eqs.
    5.5/5.7), the p-norm, eq. 6.1, the face values and areas, the virtual
    centres' prolongation and restriction, the validFans weights, the
    section sums; consistentGAC inside and beyond its blend, and its
    derivative on both sides of 90 degrees; every aggregate's derivatives
    with respect to the face and point values and areas
    (curvatureAggregate).

    Prints one line per check and closes with "N passed, M failed"; exits
    non-zero if any check failed.  Tolerance: |analytic - FD| <= 1e-6 times
    the largest |analytic| (at least 1): central differences with h = 1e-6
    on data of unit size have errors near 1e-10.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "areaScheme.H"
#include "cotangentElement.H"
#include "principalCurvatures.H"
#include "pNormAggregate.H"
#include "curvatureAggregate.H"
#include "faceInterpolation.H"
#include "fanWeights.H"
#include "sectionCurvature.H"
#include "surfaceTopology.H"
#include "surfaceGeometry.H"
#include "edgeCompletion.H"
#include "boundaryEstimate.H"
#include "blendWeights.H"
#include "curvatureFlags.H"
#include "unitVector.H"
#include "Random.H"
#include <functional>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

static label nPassed = 0;
static label nFailed = 0;
static const scalar h = 1e-6;

static void check(const string& what, const scalarList& a, const scalarList& b)
{
    scalar scale = 1;
    scalar error = 0;
    if (a.size() != b.size())
    {
        ++nFailed;
        Info<< "FAIL " << what.c_str() << ": sizes " << a.size() << " and "
            << b.size() << nl;
        return;
    }
    forAll(a, i)
    {
        scale = max(scale, mag(a[i]));
        error = max(error, mag(a[i] - b[i]));
    }
    const bool ok = error <= 1e-6*scale;
    (ok ? nPassed : nFailed)++;
    Info<< (ok ? "PASS " : "FAIL ") << what.c_str() << ": max difference "
        << error << " (scale " << scale << ')' << nl;
}


//- Central differences of f: R^n -> R at x
static scalarList gradientFD
(
    const std::function<scalar(const scalarList&)>& f,
    const scalarList& x
)
{
    scalarList g(x.size());
    forAll(x, i)
    {
        scalarList plus(x), minus(x);
        plus[i] += h;
        minus[i] -= h;
        g[i] = (f(plus) - f(minus))/(2*h);
    }
    return g;
}


//- A triangle's corners from nine numbers
template<class Type>
static triple<triple<Type>> cornersOf(const scalarList& x)
{
    triple<triple<Type>> c;
    for (label k = 0; k < 3; ++k)
    {
        for (label m = 0; m < 3; ++m)
        {
            c[k][m] = Type(x[3*k + m]);
        }
    }
    return c;
}

static triple<triple<dualNumber<9>>> seededCorners(const scalarList& x)
{
    triple<triple<dualNumber<9>>> c;
    for (label k = 0; k < 3; ++k)
    {
        for (label m = 0; m < 3; ++m)
        {
            c[k][m] = dualNumber<9>::variable(x[3*k + m], 3*k + m);
        }
    }
    return c;
}

//- Corners of a triangle with the angle apexDeg at vertex 2, tilted
static scalarList tiltedTriangle(const scalar apexDeg)
{
    const scalar half = 0.5*apexDeg*constant::mathematical::pi/180;
    return scalarList
    ({
        0, 0, 0.1,
        2*::sin(half), 0, 0,
        ::sin(half) + 0.07, ::cos(half), 0.2
    });
}

//- The derivatives of a dual-valued function of nine inputs
static scalarList derivatives(const dualNumber<9>& y)
{
    scalarList d(9);
    forAll(d, i)
    {
        d[i] = y.d[i];
    }
    return d;
}


namespace Foam
{
//- A function of each of dualNumber's functions (in namespace Foam, as the
//  library's kernels, so that the overloads are found the same way)
template<class Type>
static Type everyFunction(const Type& x)
{
    return atan2(sqrt(x), cos(x))*exp(x)/x;
}
}


int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::noBanner();
    argList args(argc, argv);
    using namespace curvatureKernels;

    // dualNumber's functions: d/dx of atan2(sqrt(x), cos(x)) exp(x)/x
    {
        const scalar x0 = 0.7;
        const dualNumber<1> y = everyFunction(dualNumber<1>::variable(x0, 0));
        check
        (
            "dualNumber atan2 sqrt cos exp /",
            scalarList({y.d[0]}),
            gradientFD
            (
                [](const scalarList& x) { return everyFunction(x[0]); },
                scalarList({x0})
            )
        );
    }

    // The triangle's shape and every scheme's fractions
    const wordList schemes(areaScheme::names());
    for (const scalar apex : {60.0, 89.3, 100.0, 120.0})
    {
        const scalarList x(tiltedTriangle(apex));
        const triple<triple<dualNumber<9>>> c(seededCorners(x));
        const triangleShapeOf<dualNumber<9>> shape
        (
            triangleShapeOf<dualNumber<9>>::of(c[0], c[1], c[2])
        );
        for (label i = 0; i < 3; ++i)
        {
            const string at =
                "apex " + Foam::name(apex) + " vertex " + Foam::name(i);
            check
            (
                "shape angle, " + at, derivatives(shape.angle[i]),
                gradientFD
                (
                    [i](const scalarList& y)
                    {
                        const auto s = cornersOf<scalar>(y);
                        return triangleShape::of(s[0], s[1], s[2]).angle[i];
                    },
                    x
                )
            );
            check
            (
                "shape cot, " + at, derivatives(shape.cot[i]),
                gradientFD
                (
                    [i](const scalarList& y)
                    {
                        const auto s = cornersOf<scalar>(y);
                        return triangleShape::of(s[0], s[1], s[2]).cot[i];
                    },
                    x
                )
            );
        }

        for (const word& name : schemes)
        {
            const autoPtr<areaScheme> scheme
            (
                areaScheme::New(name, dictionary())
            );
            // The element with these fractions, every output, derived
            // with respect to corners 1 and 2 (triangleDual's six inputs;
            // the element depends on the edge vectors from corner 0 only)
            triple<triple<triangleDual>> c6;
            for (label m = 0; m < 3; ++m)
            {
                c6[0][m] = x[m];
                c6[1][m] = triangleDual::variable(x[3 + m], m);
                c6[2][m] = triangleDual::variable(x[6 + m], 3 + m);
            }
            const cotangentElement<triangleDual> element(c6, *scheme);
            for (label i = 0; i < 3; ++i)
            {
                const auto value = [&scheme, i](const scalarList& y, label q)
                {
                    const cotangentElement<scalar> e
                    (
                        cornersOf<scalar>(y), *scheme
                    );
                    return q == 0 ? e.area[i]
                         : q == 1 ? e.angle[i]
                         : q < 5 ? e.normal[i][q - 2]
                         : e.laplacian[i][q - 5];
                };
                const string at =
                    name + ", apex " + Foam::name(apex) + ", vertex "
                  + Foam::name(i);
                for (label q = 0; q < 8; ++q)
                {
                    const triangleDual& d =
                        q == 0 ? element.area[i]
                      : q == 1 ? element.angle[i]
                      : q < 5 ? element.normal[i][q - 2]
                      : element.laplacian[i][q - 5];
                    const scalarList fd
                    (
                        gradientFD
                        (
                            [&value, q](const scalarList& y)
                            {
                                return value(y, q);
                            },
                            x
                        )
                    );
                    // Corner 0 is the origin of the seeded edge vectors:
                    // its derivative is minus the sum of the others'
                    // (translation invariance, which the reverse sweep
                    // relies on), compared here with its own differences
                    check
                    (
                        "element output " + Foam::name(q) + ", " + at,
                        scalarList(std::initializer_list<scalar>
                        ({
                            -d.d[0] - d.d[3], -d.d[1] - d.d[4],
                            -d.d[2] - d.d[5],
                            d.d[0], d.d[1], d.d[2], d.d[3], d.d[4], d.d[5]
                        })),
                        fd
                    );
                }
            }
        }
    }

    // consistentGAC's parts inside its blend (95-119 deg) and beyond it,
    // against central differences; and their derivative across 90 deg,
    // where the blend starts: it changes from 90 - 1e-3 to 90 + 1e-3 deg
    // by what Voronoi's does (correctedVoronoi's jumps by order 1 there)
    {
        const autoPtr<areaScheme> scheme
        (
            areaScheme::New("consistentGAC", dictionary())
        );
        // The parts' derivatives with respect to corners 1 and 2
        const auto dualShares = [&scheme](const scalarList& x)
        {
            triple<triple<triangleDual>> c6;
            for (label m = 0; m < 3; ++m)
            {
                c6[0][m] = x[m];
                c6[1][m] = triangleDual::variable(x[3 + m], m);
                c6[2][m] = triangleDual::variable(x[6 + m], 3 + m);
            }
            return scheme->shares
            (
                dualTriangleShape::of(c6[0], c6[1], c6[2])
            );
        };
        const auto derivativesOf = [](const triangleDual& y)
        {
            return scalarList(std::initializer_list<scalar>
                ({y.d[0], y.d[1], y.d[2], y.d[3], y.d[4], y.d[5]}));
        };

        for (const scalar apex : {95.0, 105.0, 119.0, 135.0, 160.0})
        {
            const scalarList x(tiltedTriangle(apex));
            const dualVertexShares shares(dualShares(x));
            for (label i = 0; i < 3; ++i)
            {
                const scalarList fd
                (
                    gradientFD
                    (
                        [&scheme, i](const scalarList& y)
                        {
                            const auto s = cornersOf<scalar>(y);
                            return scheme->shares
                            (
                                triangleShape::of(s[0], s[1], s[2])
                            )[i];
                        },
                        x
                    )
                );
                check
                (
                    "consistentGAC part, apex " + Foam::name(apex)
                  + ", vertex " + Foam::name(i),
                    derivativesOf(shares[i]),
                    SubList<scalar>(fd, 6, 3)
                );
            }
        }

        // Across 90 deg the derivative changes as much as Voronoi's does
        // (the blend adds no kink)
        const autoPtr<areaScheme> voronoi
        (
            areaScheme::New("voronoi", dictionary())
        );
        const auto jump = [&](const areaScheme& sch, const label i)
        {
            scalarList change(6);
            const scalarList x0(tiltedTriangle(90 - 1e-3));
            const scalarList x1(tiltedTriangle(90 + 1e-3));
            for (label k = 0; k < 6; ++k)
            {
                triple<triple<triangleDual>> c6;
                for (label m = 0; m < 3; ++m)
                {
                    c6[0][m] = x0[m];
                }
                change[k] = 0;
                for (const label side : {0, 1})
                {
                    const scalarList& x = side ? x1 : x0;
                    for (label m = 0; m < 3; ++m)
                    {
                        c6[1][m] = triangleDual::variable(x[3 + m], m);
                        c6[2][m] = triangleDual::variable(x[6 + m], 3 + m);
                    }
                    const triangleDual y
                    (
                        sch.shares
                        (
                            dualTriangleShape::of(c6[0], c6[1], c6[2])
                        )[i]
                    );
                    change[k] += (side ? 1 : -1)*y.d[k];
                }
            }
            return change;
        };
        for (label i = 0; i < 3; ++i)
        {
            check
            (
                "consistentGAC across 90 deg: derivative change = Voronoi's"
                ", vertex " + Foam::name(i),
                jump(*scheme, i),
                jump(*voronoi, i)
            );
        }
    }

    // Per-point adjoints: H (eq. 2.38) of (lap, N, A), K (eq. 3.7) of
    // (angle sum, A), the total curvature of (H, K) both branches
    {
        const scalarList x({0.3, -0.2, 1.1, 0.1, 0.2, 0.9, 0.8, 2.9});
        const auto H = [](const scalarList& y)
        {
            const vector N(y[3], y[4], y[5]);
            return meanCurvature
            (
                vector(y[0], y[1], y[2]), -N/mag(N), y[6]
            );
        };
        const vector N(x[3], x[4], x[5]);
        vector dLap, dUnit;
        scalar dA;
        meanCurvatureAdjoint
        (
            vector(x[0], x[1], x[2]), -N/mag(N), x[6], 1, dLap, dUnit, dA
        );
        const vector dN = unitVector::adjoint(N, -dUnit);
        check
        (
            "eq. 2.38 with the unit normal",
            scalarList({dLap.x(), dLap.y(), dLap.z(), dN.x(), dN.y(), dN.z(),
                        dA}),
            SubList<scalar>(gradientFD(H, x), 7)
        );

        scalar dAngle, dAreaK;
        const scalar K = gaussCurvature(x[7], x[6], false);
        gaussCurvatureAdjoint(K, x[6], 1, dAngle, dAreaK);
        check
        (
            "eq. 3.7",
            scalarList({dAreaK, dAngle}),
            gradientFD
            (
                [](const scalarList& y)
                {
                    return gaussCurvature(y[1], y[0], false);
                },
                scalarList({x[6], x[7]})
            )
        );

        for (const scalar K0 : {0.2, 1.5})
        {
            const scalar H0 = 1.1;
            scalar dH, dK;
            totalCurvatureAdjoint(H0, K0, 1, dH, dK, 1);
            check
            (
                "eqs. 5.5, 5.7 at H^2 - K = " + Foam::name(sqr(H0) - K0),
                scalarList({dH, dK}),
                gradientFD
                (
                    [](const scalarList& y)
                    {
                        scalar k1, k2;
                        principalCurvatures(y[0], y[1], 1, k1, k2);
                        return totalCurvature(k1, k2);
                    },
                    scalarList({H0, K0})
                )
            );
        }
    }

    // The aggregate: p-norm, eq. 6.1 and the face values of two faces
    // sharing an edge; face areas of a quad and a pentagon
    {
        const faceList faces({face({0, 1, 2, 3}), face({1, 4, 5, 6, 2})});
        const pointField points
        ({
            point(0, 0, 0), point(1, 0, 0.1), point(1, 1, 0), point(0, 1, 0.2),
            point(2, 0, 0.3), point(2.2, 0.6, 0), point(1.8, 1.1, 0.1)
        });
        const boolList usable(points.size(), true);
        const scalarList total({1.0, 2.0, 0.5, 3.0, 1.5, 0.7, 2.2});
        const scalar p = 3;

        const auto C = [&](const scalarList& y)
        {
            // y: the seven nodal values, then the 21 coordinates
            pointField moved(points.size());
            forAll(moved, i)
            {
                moved[i] = point(y[7 + 3*i], y[8 + 3*i], y[9 + 3*i]);
            }
            scalarField areas(faces.size());
            forAll(faces, f)
            {
                areas[f] = faces[f].mag(moved);
            }
            const scalarField faceValues
            (
                pointToFace(faces, SubList<scalar>(y, 7), usable)
            );
            const scalarField normalised
            (
                areaNormalise(faceValues, areas, sum(areas))
            );
            const boolList all(faces.size(), true);
            const scalar largest = pNormLargest(normalised, all);
            return pNormValue
            (
                largest, pNormSum(normalised, all, p, largest), p
            );
        };

        scalarList x(7 + 3*points.size());
        forAll(total, i)
        {
            x[i] = total[i];
        }
        forAll(points, i)
        {
            for (label m = 0; m < 3; ++m)
            {
                x[7 + 3*i + m] = points[i][m];
            }
        }

        scalarField areas(faces.size());
        forAll(faces, f)
        {
            areas[f] = faces[f].mag(points);
        }
        const scalarField faceValues(pointToFace(faces, total, usable));
        const scalarField normalised
        (
            areaNormalise(faceValues, areas, sum(areas))
        );
        const boolList all(faces.size(), true);
        const scalar largest = pNormLargest(normalised, all);
        const scalar value =
            pNormValue(largest, pNormSum(normalised, all, p, largest), p);
        scalarField dFaceValues, dAreas;
        // Serial: this processor's part through the total is all of it
        const scalar throughTotal = areaNormaliseAdjoint
        (
            pNormGradient(normalised, all, p, value)(),
            faceValues, areas, sum(areas), dFaceValues, dAreas
        );
        dAreas += throughTotal;
        scalarField dTotal(total.size(), Zero);
        pointToFaceAdjoint(faces, dFaceValues, usable, dTotal);
        vectorField dx(points.size(), Zero);
        surfaceGeometry(faces, points).addAreaGradient(faces, points, dAreas, dx);

        scalarList analytic(x.size());
        forAll(dTotal, i)
        {
            analytic[i] = dTotal[i];
        }
        forAll(dx, i)
        {
            for (label m = 0; m < 3; ++m)
            {
                analytic[7 + 3*i + m] = dx[i][m];
            }
        }
        check
        (
            "p-norm, eq. 6.1, face values and areas",
            analytic,
            gradientFD(C, x)
        );
    }

    // Virtual centres: prolongation and restriction are each other's
    // transpose (<P u, v> = <u, P^T v>), so the reverse sweep may use them
    // the other way round
    {
        const faceList faces({face({0, 1, 2, 3, 4})});
        const surfaceTopology topology
        (
            faces, 5, surfaceTopology::polygonTreatment::centroid
        );
        const scalarList u({0.3, -1.2, 0.7, 2.0, 0.4});
        scalarList v({1.0, 0.5, -0.3, 0.8, 1.7, -2.1});
        scalarList Pu;
        topology.prolong(u, Pu);
        scalar PuV = 0;
        forAll(Pu, i)
        {
            PuV += Pu[i]*v[i];
        }
        topology.restrictSums(v);
        scalar uPtv = 0;
        forAll(u, i)
        {
            uPtv += u[i]*v[i];
        }
        check("prolong and restrictSums transposed", {PuV}, {uPtv});
    }

    // validFans: d/dx of sum_t c_t w_t over a pentagon with a hanging node
    // near its edge (fans in the smooth steps) and a tilted point
    {
        const pointField points
        ({
            point(0, 0, 0), point(1, 0.03, 0), point(2, 0, 0.1),
            point(2, 2, 0), point(0, 2, 0.05)
        });
        const faceList faces({face({0, 1, 2, 3, 4})});
        const surfaceTopology topology
        (
            faces, 5, surfaceTopology::polygonTreatment::validFans
        );
        const label nTri = topology.triangles().size();
        scalarList c(nTri);
        forAll(c, t)
        {
            c[t] = 1 + 0.37*t - 0.05*t*t;
        }
        const auto weighted = [&](const scalarList& y)
        {
            pointField moved(points.size());
            forAll(moved, i)
            {
                moved[i] = point(y[3*i], y[3*i + 1], y[3*i + 2]);
            }
            scalarList w;
            boolList none;
            fanWeights(topology, surfaceGeometry(faces, moved), moved, w, none);
            scalar s = 0;
            forAll(w, t)
            {
                s += c[t]*w[t];
            }
            return s;
        };
        scalarList x(3*points.size());
        forAll(points, i)
        {
            for (label m = 0; m < 3; ++m)
            {
                x[3*i + m] = points[i][m];
            }
        }
        vectorField dx(points.size(), Zero);
        fanWeightsAdjoint(topology, surfaceGeometry(faces, points), points, c, dx);
        scalarList analytic(x.size());
        forAll(dx, i)
        {
            for (label m = 0; m < 3; ++m)
            {
                analytic[3*i + m] = dx[i][m];
            }
        }
        check("validFans weights", analytic, gradientFD(weighted, x));
    }

    // Section sums: d/dx of a . kappa + b L + c . t at each point
    {
        const pointField points
        ({
            point(0, 0, 0), point(1, 0.2, 0), point(1.8, 0.9, 0),
            point(2.1, 2.0, 0)
        });
        const edgeList edges({edge(0, 1), edge(1, 2), edge(2, 3)});
        const vectorField a({vector(1, 0.2, 0), vector(-0.3, 1, 0.1),
                             vector(0.5, 0.5, 1), vector(0, -1, 0.2)});
        const scalarField b({0.3, -0.7, 1.1, 0.2});
        const vectorField c({vector(0.2, 0.1, 0), vector(1, -1, 0),
                             vector(0.3, 0.8, 0.1), vector(-0.4, 0, 1)});
        const auto f = [&](const scalarList& y)
        {
            pointField moved(points.size());
            forAll(moved, i)
            {
                moved[i] = point(y[3*i], y[3*i + 1], y[3*i + 2]);
            }
            vectorField kappa, tangent;
            scalarField length;
            accumulateSection(edges, moved, kappa, length, tangent);
            return sum(a & kappa) + sum(b*length) + sum(c & tangent);
        };
        scalarList x(3*points.size());
        forAll(points, i)
        {
            for (label m = 0; m < 3; ++m)
            {
                x[3*i + m] = points[i][m];
            }
        }
        vectorField dx(points.size(), Zero);
        accumulateSectionAdjoint(edges, points, a, b, c, dx);
        scalarList analytic(x.size());
        forAll(dx, i)
        {
            for (label m = 0; m < 3; ++m)
            {
                analytic[3*i + m] = dx[i][m];
            }
        }
        check("section sums", analytic, gradientFD(f, x));
    }


    // The element's vector-Jacobian product (cotangentElement) against
    // central differences of the adjoints contracted with the element: the
    // schemes' shares reversed by hand (areaScheme::sharesAdjoint) on both
    // sides of each branch (SGAC's band 88-92 deg, GAC's 90), with the
    // largest angle at each corner in turn
    {
        for (const scalar apex : {60.0, 89.3, 91.0, 100.0, 120.0, 135.0})
        for (const label turn : {0, 1, 2})
        for (const word& name : schemes)
        {
            const autoPtr<areaScheme> scheme
            (
                areaScheme::New(name, dictionary())
            );
            const scalarList apexLast(tiltedTriangle(apex));
            scalarList x(9);
            forAll(x, k)
            {
                x[k] = apexLast[(k + 3*turn) % 9];
            }
            const triple<scalar> dA({0.3, -1.1, 0.7});
            const triple<vector> dN
            ({vector(0.1, 0.2, -0.3), vector(-1, 0.5, 0.2), vector(0.4, 0, 1)});
            const triple<vector> dL
            ({vector(1, -0.3, 0.2), vector(0.2, 0.8, -0.5), vector(-0.6, 0.1, 0.3)});
            const triple<scalar> dTheta({-0.4, 0.9, 0.25});
            const scalar w = 0.7;
            const auto contracted = [&](const scalarList& y)
            {
                const cotangentElement<scalar> e(cornersOf<scalar>(y), *scheme);
                scalar c = 0;
                if (!e.valid)
                {
                    return c;
                }
                for (label i = 0; i < 3; ++i)
                {
                    c += dA[i]*e.area[i] + dTheta[i]*e.angle[i];
                    for (label m = 0; m < 3; ++m)
                    {
                        c += dN[i][m]*e.normal[i][m] + dL[i][m]*e.laplacian[i][m];
                    }
                }
                return w*c;
            };
            triple<vector> dCorners;
            const scalar dW = cotangentElement<scalar>::vectorJacobianProduct
            (
                cornersOf<scalar>(x), *scheme, w, dA, dN, dL, dTheta, dCorners
            );
            scalarList analytic(9);
            for (label k = 0; k < 3; ++k)
            {
                for (label m = 0; m < 3; ++m)
                {
                    analytic[3*k + m] = dCorners[k][m];
                }
            }
            check
            (
                "element vector-Jacobian product, " + name + ", apex "
              + Foam::name(apex) + " turn " + Foam::name(turn),
                analytic, gradientFD(contracted, x)
            );
            check
            (
                "element dC/dw, " + name + ", apex " + Foam::name(apex)
              + " turn " + Foam::name(turn),
                {dW}, {contracted(x)/w}
            );
        }
    }

    // The unit vector's adjoint alone (every normal of the library)
    {
        const scalarList x({0.3, -1.2, 0.8});
        const vector g(0.7, 0.1, -0.4);
        const vector d(unitVector::adjoint(vector(x[0], x[1], x[2]), g));
        check
        (
            "unit vector", {d.x(), d.y(), d.z()},
            gradientFD
            (
                [&g](const scalarList& y)
                {
                    return g & unitVector::of(vector(y[0], y[1], y[2]));
                },
                x
            )
        );
    }

    // Edge completion (without a mesh): a point 0 on one plane (normal z)
    // with a wedge rotation, a point 1 on two planes, a point 2 on a mirror
    // plane; the wedge axis along x through (0 0 -1)
    const tensor rotation(Foam::cos(0.05), 0, Foam::sin(0.05), 0, 1, 0,
                          -Foam::sin(0.05), 0, Foam::cos(0.05));
    const edgeCompletion completion
    (
        labelList
        ({
            curvatureFlags::axisymmetric, curvatureFlags::section2D,
            curvatureFlags::symmetry
        }),
        List<vectorList>
        ({
            vectorList({vector(0, 0, 1)}),
            vectorList({vector(0, 0, 1), vector(0.6, 0.8, 0)}),
            vectorList({vector(0, 1, 0)})
        }),
        tensorField({rotation, tensor::I, tensor::I}),
        labelList({2}),
        vectorField({vector(0, 1, 0)}),
        vector(1, 0, 0),
        point(0, 0, -1)
    );
    {
        for (const label pointi : {0, 1})
        {
            const scalarList x({0.3, 1.2, -0.5, 0.9, 0.2, 0.4});
            const vector g(0.5, -0.2, 1.3);
            vector dv, dt;
            completion.sections().sectionNormalAdjoint
            (
                pointi, vector(x[0], x[1], x[2]), vector(x[3], x[4], x[5]),
                g, dv, dt
            );
            check
            (
                "section normal, " + Foam::name(label(pointi + 1)) + " plane(s)",
                {dv.x(), dv.y(), dv.z(), dt.x(), dt.y(), dt.z()},
                gradientFD
                (
                    [&](const scalarList& y)
                    {
                        return g & completion.sections().sectionNormal
                        (
                            pointi, vector(y[0], y[1], y[2]),
                            vector(y[3], y[4], y[5])
                        );
                    },
                    x
                )
            );
        }

        const scalarList x({0.4, 0.7, 0.9});
        const scalar gr = 0.8;
        const vector gu(0.3, -0.6, 0.2);
        const vector d
        (
            completion.sections().radialAdjoint(point(x[0], x[1], x[2]), gr, gu)
        );
        check
        (
            "wedge radius and radial direction", {d.x(), d.y(), d.z()},
            gradientFD
            (
                [&](const scalarList& y)
                {
                    vector u;
                    const scalar r =
                        completion.sections().radial(point(y[0], y[1], y[2]), u);
                    return gr*r + (gu & u);
                },
                x
            )
        );

        // The mirror is its own adjoint: <M u, v> = <u, M v>
        vectorField u({vector(1, 2, 3), vector(-1, 0.5, 2), vector(0.3, 0.9, -0.7)});
        vectorField v({vector(0.2, -1, 1), vector(2, 1, 0), vector(-0.5, 0.4, 1.1)});
        scalarField a({1.5, -0.3, 0.8});
        scalarField b({0.2, 0.7, -1.4});
        const scalar uv0 = sum(u & v);
        const scalar ab0 = sum(a*b);
        vectorField Mu(u), Mv(v);
        scalarField Ma(a), Mb(b);
        completion.mirror(Mu);
        completion.mirror(Mv);
        completion.mirror(Ma);
        completion.mirror(Mb);
        check("mirror of vectors, symmetric", {sum(Mu & v)}, {sum(u & Mv)});
        check("mirror of scalars, symmetric", {sum(Ma*b)}, {sum(a*Mb)});
        check("mirror changes the plane's point", {scalar(uv0 != sum(Mu & v))}, {1});
        check("mirror keeps the other points", {Mu[0].x(), Ma[1]}, {u[0].x(), a[1]});
        (void)ab0;

        // Section curvature of points 0 (axisymmetric) and 1 (2D): H and K
        // as functions of N_M, kappa, L, t and the point
        for (const label pointi : {0, 1})
        {
            const scalarList x
            ({
                0.1, 0.3, 0.2,     // N_M
                -0.8, 0.2, 0.1,    // kappa
                0.6,               // L
                1.0, -0.4, 0.3,    // t
                0.2, 0.9, 0.5      // p
            });
            const auto HK = [&](const scalarList& y, const label which)
            {
                vector n;
                scalar H, K, k1, k2;
                sectionPointCurvature
                (
                    completion.sections(), pointi, point(y[10], y[11], y[12]),
                    vector(y[0], y[1], y[2]), vector(y[3], y[4], y[5]),
                    y[6], vector(y[7], y[8], y[9]), 1, n, H, K, k1, k2
                );
                return which ? K : H;
            };
            for (const label which : {0, 1})
            {
                vector dN, dLap, dT, dP;
                scalar dLength;
                sectionPointCurvatureAdjoint
                (
                    completion.sections(), pointi, point(x[10], x[11], x[12]),
                    vector(x[0], x[1], x[2]), vector(x[3], x[4], x[5]), x[6],
                    vector(x[7], x[8], x[9]), 1,
                    which ? 0 : 1, which ? 1 : 0,
                    dN, dLap, dLength, dT, dP
                );
                check
                (
                    string(which ? "K" : "H") + " of a section point, "
                  + (pointi ? "2D" : "axisymmetric"),
                    {
                        dN.x(), dN.y(), dN.z(), dLap.x(), dLap.y(), dLap.z(),
                        dLength, dT.x(), dT.y(), dT.z(), dP.x(), dP.y(), dP.z()
                    },
                    gradientFD
                    (
                        [&HK, which](const scalarList& y)
                        {
                            return HK(y, which);
                        },
                        x
                    )
                );
            }
        }
    }

    // The boundary estimate's two passes on a strip of quads whose corner
    // point 0 has no interior point in its face: C = sum a_i H_i + b_i K_i
    // of the estimate against the interior points' H and K
    {
        // 3 x 2 quads: interior points are 5 and 6 (of a 4 x 3 grid)
        const faceList faces
        ({
            face({0, 1, 5, 4}), face({1, 2, 6, 5}), face({2, 3, 7, 6}),
            face({4, 5, 9, 8}), face({5, 6, 10, 9}), face({6, 7, 11, 10})
        });
        labelList flags(12, label(curvatureFlags::boundary));
        flags[5] = 0;
        flags[6] = 0;
        scalarList x(24);
        forAll(x, i)
        {
            x[i] = 0.3 + 0.17*i - 0.01*i*i;
        }
        scalarList a(12), b(12);
        forAll(a, i)
        {
            a[i] = 1 + 0.1*i;
            b[i] = 0.5 - 0.07*i;
        }
        const auto C = [&](const scalarList& y)
        {
            boundaryEstimate estimate;
            const scalarField H(SubList<scalar>(y, 12));
            const scalarField K(SubList<scalar>(y, 12, 12));
            scalarField finalH(H), finalK(K);
            for (const auto pass :
                {boundaryEstimate::fromInterior, boundaryEstimate::fromBoundary})
            {
                fieldBundle sums;
                estimate.accumulate(pass, faces, flags, finalH, finalK, sums);
                estimate.finish(pass);
                forAll(finalH, i)
                {
                    if (estimate.estimatedBy(pass, i))
                    {
                        finalH[i] = estimate.H()[i];
                        finalK[i] = estimate.K()[i];
                    }
                }
            }
            return sum(a*finalH) + sum(b*finalK);
        };
        boundaryEstimate estimate;
        scalarField finalH(SubList<scalar>(x, 12));
        scalarField finalK(SubList<scalar>(x, 12, 12));
        for (const auto pass :
            {boundaryEstimate::fromInterior, boundaryEstimate::fromBoundary})
        {
            fieldBundle sums;
            estimate.accumulate(pass, faces, flags, finalH, finalK, sums);
            estimate.finish(pass);
            forAll(finalH, i)
            {
                if (estimate.estimatedBy(pass, i))
                {
                    finalH[i] = estimate.H()[i];
                    finalK[i] = estimate.K()[i];
                }
            }
        }
        scalarField dH(a), dK(b);
        // Serial: the targets' derivatives are complete as they are
        for (const auto pass :
            {boundaryEstimate::fromBoundary, boundaryEstimate::fromInterior})
        {
            fieldBundle targets;
            estimate.adjointTargets(pass, dH, dK, targets);
            estimate.adjointFinish(pass, faces, flags, dH, dK);
        }
        scalarList analytic(24);
        forAll(dH, i)
        {
            analytic[i] = dH[i];
            analytic[12 + i] = dK[i];
        }
        check("boundary estimate, both passes", analytic, gradientFD(C, x));
    }

    // The blended estimator's weights (blendWeights): the steps inside
    // their span, and the ring indicator's r and c together, C = 1e-3 r
    // + c, by the 19 entries of a perturbed triangular lattice's rings 0-2
    // on z = (0.9 x^2 + 0.3 y^2)/2, the normal and H, K
    {
        for (const scalar x0 : {0.3, 0.55, 0.8})
        {
            scalar dSdx;
            curvatureKernels::linearStep(x0, 0.2, 0.9, dSdx);
            const auto linear = [](const scalarList& x)
            {
                scalar d;
                return curvatureKernels::linearStep(x[0], 0.2, 0.9, d);
            };
            check("linearStep", {dSdx}, gradientFD(linear, {x0}));
            curvatureKernels::logStep(x0/10, 0.02, 0.09, dSdx);
            const auto logarithmic = [](const scalarList& x)
            {
                scalar d;
                return curvatureKernels::logStep(x[0], 0.02, 0.09, d);
            };
            check("logStep", {dSdx}, gradientFD(logarithmic, {x0/10}));
        }

        Random rnd(5);
        const label nEntries = 19;
        scalarList x(3*nEntries + 5);
        label e = 0;
        const auto place = [&](const scalar px, const scalar py)
        {
            const scalar qx = px + 0.03*(rnd.sample01<scalar>() - 0.5);
            const scalar qy = py + 0.03*(rnd.sample01<scalar>() - 0.5);
            x[3*e] = qx;
            x[3*e + 1] = qy;
            x[3*e + 2] = 0.5*(0.9*qx*qx + 0.3*qy*qy);
            ++e;
        };
        place(0, 0);
        const scalar a = 0.2;
        for (label k = 0; k < 6; ++k)
        {
            const scalar t = k*constant::mathematical::pi/3;
            place(a*Foam::cos(t), a*Foam::sin(t));
        }
        for (label k = 0; k < 6; ++k)
        {
            const scalar t = k*constant::mathematical::pi/3;
            const scalar t1 = (k + 1)*constant::mathematical::pi/3;
            place(2*a*Foam::cos(t), 2*a*Foam::sin(t));
            place(a*(Foam::cos(t) + Foam::cos(t1)), a*(Foam::sin(t) + Foam::sin(t1)));
        }
        x[3*nEntries] = 0.05;
        x[3*nEntries + 1] = -0.03;
        x[3*nEntries + 2] = 1;
        x[3*nEntries + 3] = 0.6;
        x[3*nEntries + 4] = 0.27;
        const auto entries = [](const scalarList& x)
        {
            pointField y(nEntries);
            forAll(y, i)
            {
                y[i] = point(x[3*i], x[3*i + 1], x[3*i + 2]);
            }
            return y;
        };
        const auto C = [&](const scalarList& x)
        {
            const pointField y(entries(x));
            const curvatureKernels::ringIndicator indicator
            (
                y, 7,
                vector(x[3*nEntries], x[3*nEntries + 1], x[3*nEntries + 2]),
                x[3*nEntries + 3], x[3*nEntries + 4]
            );
            return 1e-3*indicator.value() + indicator.resolution();
        };
        const pointField y(entries(x));
        const curvatureKernels::ringIndicator indicator
        (
            y, 7, vector(x[3*nEntries], x[3*nEntries + 1], x[3*nEntries + 2]),
            x[3*nEntries + 3], x[3*nEntries + 4]
        );
        vectorField dCdy(nEntries, Zero);
        vector dCdNormal(Zero);
        scalar dCdH = 0;
        scalar dCdK = 0;
        indicator.adjoint(1e-3, 1, dCdH, dCdK, dCdNormal, &dCdy);
        scalarList analytic(x.size());
        forAll(dCdy, i)
        {
            for (direction j = 0; j < 3; ++j)
            {
                analytic[3*i + j] = dCdy[i][j];
            }
        }
        for (direction j = 0; j < 3; ++j)
        {
            analytic[3*nEntries + j] = dCdNormal[j];
        }
        analytic[3*nEntries + 3] = dCdH;
        analytic[3*nEntries + 4] = dCdK;
        Info<< "ring indicator r " << indicator.value() << ", c "
            << indicator.resolution() << nl;
        check("ring indicator r and c", analytic, gradientFD(C, x));
    }

    // Every aggregate: dC/d(face values, face areas, point values, point
    // areas) on random samples, one face and one point left out; the face
    // areas also enter eq. 6.1's total (of the faces aggregate)
    {
        Random rnd(17);
        const label nFaces = 7;
        const label nPoints = 6;
        scalarList x(2*nFaces + 2*nPoints);
        forAll(x, i)
        {
            x[i] = 0.2 + rnd.sample01<scalar>();
        }
        boolList facesIn(nFaces, true);
        boolList pointsIn(nPoints, true);
        facesIn[2] = false;
        pointsIn[4] = false;
        const pointSynchroniser serial(nPoints);

        for (const word& name : curvatureAggregate::names())
        {
            dictionary dict;
            dict.add("aggregate", name);
            dict.add("p", 3.5);
            if (name == "KS")
            {
                dict.add("rho", 2.0);
            }
            autoPtr<curvatureAggregate> aggregate
            (
                curvatureAggregate::New(dict)
            );

            // The samples of y: face values, face areas, point values,
            // point areas
            auto part = [&](const scalarList& y, const label k)
            {
                const label n = k < 2 ? nFaces : nPoints;
                const label start = k < 2 ? k*nFaces : 2*nFaces + (k - 2)*n;
                return scalarField(SubList<scalar>(y, n, start));
            };
            scalarList maxima, sums;
            auto valueOf = [&](const scalarList& y)
            {
                const scalarField faceValues(part(y, 0));
                const scalarField faceAreas(part(y, 1));
                const scalarField pointValues(part(y, 2));
                const scalarField pointAreas(part(y, 3));
                return aggregate->evaluate
                (
                    {faceValues, faceAreas, facesIn, sum(faceAreas)},
                    {pointValues, pointAreas, pointsIn, 0},
                    serial,
                    maxima,
                    sums
                );
            };

            const scalar value = valueOf(x);
            const scalarField faceValues(part(x, 0));
            const scalarField faceAreas(part(x, 1));
            const scalarField pointValues(part(x, 2));
            const scalarField pointAreas(part(x, 3));
            curvatureAggregate::adjoints dC;
            aggregate->gradient
            (
                {faceValues, faceAreas, facesIn, sum(faceAreas)},
                {pointValues, pointAreas, pointsIn, 0},
                maxima,
                sums,
                value,
                serial,
                dC
            );
            scalarList analytic(x.size());
            forAll(dC.faceValues, i)
            {
                analytic[i] = dC.faceValues[i];
                analytic[nFaces + i] = dC.faceAreas[i];
            }
            forAll(dC.pointValues, i)
            {
                analytic[2*nFaces + i] = dC.pointValues[i];
                analytic[2*nFaces + nPoints + i] = dC.pointAreas[i];
            }
            check("aggregate " + name, analytic, gradientFD(valueOf, x));
        }
    }

    Info<< nl << nPassed << " passed, " << nFailed << " failed" << endl;
    return nFailed ? 1 : 0;
}

// ************************************************************************* //
