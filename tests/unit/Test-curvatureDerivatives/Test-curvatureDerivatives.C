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
    section sums, and every aggregate's derivatives with respect to the
    face and point values and areas (curvatureAggregate).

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
    forAll(a, i)
    {
        scale = max(scale, mag(a[i]));
        error = max(error, mag(a[i] - b[i]));
    }
    const bool ok = error <= 1e-6*scale && a.size() == b.size();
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
                    check
                    (
                        "element output " + Foam::name(q) + ", " + at,
                        scalarList(std::initializer_list<scalar>
                        ({d.d[0], d.d[1], d.d[2], d.d[3], d.d[4], d.d[5]})),
                        SubList<scalar>(fd, 6, 3)
                    );
                }
            }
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
        const vector dN = unitNormalAdjoint(N, dUnit, -1);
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
                        curvatureFields f;
                        f.resize(1);
                        f.H[0] = y[0];
                        f.K[0] = y[1];
                        f.area[0] = 1;
                        principalCurvatures(f);
                        return f.totalCurvature[0];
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
        const labelList flags(points.size(), Zero);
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
                pointToFace(faces, SubList<scalar>(y, 7), flags, 0)
            );
            return pNorm
            (
                areaNormalise(faceValues, areas, sum(areas))(),
                boolList(faces.size(), true),
                p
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
        const scalarField faceValues(pointToFace(faces, total, flags, 0));
        const scalarField normalised
        (
            areaNormalise(faceValues, areas, sum(areas))
        );
        const boolList all(faces.size(), true);
        const scalar value = pNorm(normalised, all, p);
        scalarField dFaceValues, dAreas;
        areaNormaliseAdjoint
        (
            pNormGradient(normalised, all, p, value)(),
            faceValues, areas, sum(areas), dFaceValues, dAreas
        );
        scalarField dTotal(total.size(), Zero);
        pointToFaceAdjoint(faces, dFaceValues, flags, 0, dTotal);
        vectorField dx(points.size(), Zero);
        addFaceAreaGradient(faces, points, dAreas, dx);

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
            fanWeights(topology, moved, w, none);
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
        fanWeightsAdjoint(topology, points, c, dx);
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

    // Every aggregate: dC/d(face values, face areas, point values, point
    // areas) on random samples, one face and one point left out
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

        for (const word& name : curvatureAggregate::names())
        {
            dictionary dict;
            dict.add("aggregate", name);
            dict.add("p", 3.5);
            dict.add("rho", 2.0);
            autoPtr<curvatureAggregate> aggregate(curvatureAggregate::New(dict));

            auto valueOf = [&](const scalarList& y)
            {
                const scalarField faceValues(SubList<scalar>(y, nFaces, 0));
                const scalarField faceAreas(SubList<scalar>(y, nFaces, nFaces));
                const scalarField pointValues
                (
                    SubList<scalar>(y, nPoints, 2*nFaces)
                );
                const scalarField pointAreas
                (
                    SubList<scalar>(y, nPoints, 2*nFaces + nPoints)
                );
                return aggregate->value
                (
                    {faceValues, faceAreas, facesIn},
                    {pointValues, pointAreas, pointsIn}
                );
            };

            const scalarField faceValues(SubList<scalar>(x, nFaces, 0));
            const scalarField faceAreas(SubList<scalar>(x, nFaces, nFaces));
            const scalarField pointValues(SubList<scalar>(x, nPoints, 2*nFaces));
            const scalarField pointAreas
            (
                SubList<scalar>(x, nPoints, 2*nFaces + nPoints)
            );
            curvatureAggregate::adjoints dC;
            aggregate->gradient
            (
                {faceValues, faceAreas, facesIn},
                {pointValues, pointAreas, pointsIn},
                valueOf(x),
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
