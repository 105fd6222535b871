/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    Test-curvatureKernels

Description
    Unit tests of the kernels on cases worked by hand from the thesis's
    equations: each area scheme's parts on single triangles (equilateral,
    right, obtuse at 100 and 120 degrees), the fan average of quadrilaterals
    and pentagons, the virtual centres of polygons (prolongation,
    restriction, Gauss-Bonnet on a cube with a hanging node), the shape
    weights of the fans of a pentagon with a hanging node, and eqs. 2.38
    and 3.7 on a regular tetrahedron; consistentGAC's parts (Voronoi below
    90 degrees, the blend at 100, the normalised GAC parts at 120 and 150,
    the sum A at every angle).

    Prints one line per check and closes with "N passed, M failed"; exits
    non-zero if any check failed.  Tolerance 1e-12 (relative to 1): the
    expected values are exact fractions or closed forms, so only round-off
    separates them from the kernels'.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "areaScheme.H"
#include "GAC.H"
#include "consistentGAC.H"
#include "surfaceTopology.H"
#include "triangleGeometry.H"
#include "fanWeights.H"
#include "curvatureConstraint.H"
#include "curvatureFlags.H"
#include "curvatureSurface.H"
#include "mathematicalConstants.H"
#include "unitConversion.H"

using namespace Foam;
using constant::mathematical::pi;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

static label nPassed = 0;
static label nFailed = 0;

static void check
(
    const string& what,
    const scalar expected,
    const scalar actual,
    const scalar tolerance = 1e-12
)
{
    const bool ok = mag(expected - actual) <= tolerance*max(1, mag(expected));
    (ok ? nPassed : nFailed)++;
    Info<< (ok ? "PASS " : "FAIL ") << what.c_str()
        << ": expected " << expected << ", got " << actual << nl;
}


static void checkShares
(
    const word& schemeName,
    const string& triangleName,
    const triangleShape& shape,
    const vertexShares& expected
)
{
    const autoPtr<areaScheme> scheme(areaScheme::New(schemeName, dictionary()));
    const vertexShares actual(scheme->shares(shape));
    for (label i = 0; i < 3; ++i)
    {
        check
        (
            schemeName + ", " + triangleName + ", vertex " + Foam::name(i),
            expected[i],
            actual[i]
        );
    }
}


//- A face of all the points, in order: the number of its triangles, the
//  weight of one, and the weights' sums (n - 2, and the face's area when
//  weighting the triangles' areas)
static void checkWeightedFace
(
    const string& name,
    const pointField& points,
    const surfaceTopology::polygonTreatment polygons,
    const label nTriangles,
    const triFace& triangle,
    const scalar triangleWeight
)
{
    labelList labels(points.size());
    forAll(labels, i)
    {
        labels[i] = i;
    }
    const faceList faces({face(labels)});
    const surfaceTopology topology(faces, points.size(), polygons);
    scalarList weights;
    boolList withoutValidFan;
    curvatureKernels::fanWeights
    (
        topology, surfaceGeometry(faces, points), points, weights,
        withoutValidFan
    );

    check(name + ": triangles", nTriangles, topology.triangles().size());
    scalar weightSum = 0;
    scalar area = 0;
    scalar weight = -1;
    forAll(topology.triangles(), trii)
    {
        const triFace& tri = topology.triangles()[trii];
        const scalar w = weights[trii];
        weightSum += w;
        area +=
            w*triangleShape::of
            (
                points[tri[0]], points[tri[1]], points[tri[2]]
            ).area;
        if (triFace::compare(topology.triangles()[trii], triangle))
        {
            weight = w;
        }
    }
    check(name + ": weights sum", points.size() - 2, weightSum);
    check(name + ": weighted area", faces[0].mag(points), area);
    check(name + ": weight of the triangle", triangleWeight, weight);
}


//- Isosceles triangle with unit legs and the angle apexDeg at vertex 2
static triangleShape isosceles(const scalar apexDeg)
{
    const scalar half = 0.5*degToRad(apexDeg);
    return triangleShape::of
    (
        point(::sin(half), ::cos(half), 0),
        point(-::sin(half), ::cos(half), 0),
        point(0, 0, 0)
    );
}


int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::noBanner();
    argList args(argc, argv);

    // Equilateral: every scheme gives A/3 (eqs. 2.10, 2.41)
    {
        const triangleShape shape = triangleShape::of
        (
            point(0, 0, 0), point(1, 0, 0), point(0.5, ::sqrt(3.0)/2, 0)
        );
        for (const word& scheme : areaScheme::names())
        {
            checkShares(scheme, "equilateral", shape, vertexShares(1.0/3));
        }
        check("equilateral, area", ::sqrt(3.0)/4, shape.area);
        check("equilateral, cot", 1/::sqrt(3.0), shape.cot[0]);
    }

    // Right angle at vertex 2, unit legs: Voronoi gives A/2 to the right
    // angle and A/4 to the others (eq. 2.41 with cot 45 = 1, cot 90 = 0).
    // GAC formulas at dC = 0, c^2 = a^2 + b^2: p_A = p_B = 1 + 1/32,
    // p_C = 1 (eqs. 2.62-2.64); SGAC at theta = 90 blends with t = 1/2.
    {
        const triangleShape shape = isosceles(90);
        checkShares("barycentric", "right", shape, vertexShares(1.0/3));
        checkShares("voronoi", "right", shape, vertexShares({0.25, 0.25, 0.5}));
        checkShares
        (
            "correctedVoronoi", "right", shape, vertexShares({0.25, 0.25, 0.5})
        );
        checkShares("GAC", "right", shape, vertexShares({0.25, 0.25, 0.5}));
        const scalar blended = 0.5*(0.25 + 0.25*(1 + 1.0/32));
        checkShares
        (
            "SGAC", "right", shape, vertexShares({blended, blended, 0.5})
        );
    }

    // Obtuse, 120 degrees at vertex 2 between unit edges: a = b = 1,
    // c^2 = 3, dC = 30 deg, cos^2 dC = 3/4, cot 30 = sqrt 3, cot 120 =
    // -1/sqrt 3.  Voronoi: A_C = 1/8 (cot 30 + cot 30) = A, A_A = A_B = 0.
    // GAC: p_A = p_B = 4/9 + 1/16, p_C = 2 + 1/144; parts sum to 1.2569 A.
    {
        const triangleShape shape = isosceles(120);
        checkShares("voronoi", "obtuse 120", shape, vertexShares({0, 0, 1}));
        checkShares
        (
            "correctedVoronoi", "obtuse 120", shape,
            vertexShares({0.25, 0.25, 0.5})
        );
        const scalar pA = 4.0/9 + 1.0/16;
        const scalar pC = 2 + 1.0/144;
        const vertexShares gac({0.25*pA, 0.25*pA, 0.5*pC});
        checkShares("GAC", "obtuse 120", shape, gac);
        checkShares("SGAC", "obtuse 120", shape, gac);
    }

    // Obtuse, 100 degrees at vertex 2 between unit edges: cot 40, cot 100
    // and c^2 = 2 - 2 cos 100 in eq. 2.41; in eqs. 2.62-2.64
    // cos^2 dC = cos^2 10 deg (values evaluated separately in Python)
    {
        const triangleShape shape = isosceles(100);
        const scalar voronoiA = 0.19746542181734927;
        checkShares
        (
            "voronoi", "obtuse 100", shape,
            vertexShares({voronoiA, voronoiA, 1 - 2*voronoiA})
        );
        checkShares
        (
            "correctedVoronoi", "obtuse 100", shape,
            vertexShares({0.25, 0.25, 0.5})
        );
        const vertexShares gac
        ({
            0.19094899074622504, 0.19094899074622504, 0.6062610003630113
        });
        checkShares("GAC", "obtuse 100", shape, gac);
        checkShares("SGAC", "obtuse 100", shape, gac);
    }

    // SGAC inside its band: theta = 89 deg, t = 1/(1 + e^2), blending
    // Voronoi parts (acute) with the GAC formulas
    {
        const triangleShape shape = isosceles(89);
        const vertexShares voronoi(areaScheme::voronoiShares(shape));
        const autoPtr<areaScheme> gacScheme
        (
            areaScheme::New("GAC", dictionary())
        );
        const autoPtr<areaScheme> sgac(areaScheme::New("SGAC", dictionary()));
        // GAC of an acute triangle is Voronoi; its formulas come from 120
        // and 100 deg above, so only the blend weight is checked here
        const scalar t = 1/(1 + ::exp(2.0));
        const vertexShares blended(sgac->shares(shape));
        check("GAC, acute 89 = voronoi", voronoi[2], gacScheme->shares(shape)[2]);
        check
        (
            "SGAC, 89: blend weight from the apex part",
            t,
            (blended[2] - voronoi[2])
           /(
                0.5*(  // eq. 2.64 at 89 deg, a = b = 1
                    (2 - 2*::cos(degToRad(89)))/(2*sqr(::cos(degToRad(-1))))
                  - (2 - (2 - 2*::cos(degToRad(89))))
                   /(64*(2 - 2*::cos(degToRad(89)))*sqr(::cos(degToRad(-1))))
                )
              - voronoi[2]
            ),
            1e-10
        );
    }

    // SGACCoeffs: steepness 4 and a wider band make t = 1/(1 + e^4) at
    // 89 deg; at 86 deg (inside (85 95), outside the default band) the
    // parts are no longer correctedVoronoi's
    {
        dictionary coeffs;
        coeffs.add("steepness", 4);
        coeffs.add("band", Pair<scalar>(85, 95));
        dictionary dict;
        dict.add("SGACCoeffs", coeffs);
        const autoPtr<areaScheme> sgac(areaScheme::New("SGAC", dict));
        const autoPtr<areaScheme> gacScheme(areaScheme::New("GAC", dict));

        const triangleShape shape = isosceles(89);
        const vertexShares voronoi(areaScheme::voronoiShares(shape));
        const vertexShares adaptive(areaSchemes::GAC::geometryAdaptiveShares(shape));
        const vertexShares blended(sgac->shares(shape));
        check
        (
            "SGAC steepness 4, 89: blend weight",
            1/(1 + ::exp(4.0)),
            (blended[2] - voronoi[2])/(adaptive[2] - voronoi[2]),
            1e-10
        );

        const triangleShape wide = isosceles(86);
        const scalar t = 1/(1 + ::exp(16.0));
        check
        (
            "SGAC band (85 95), 86: blended",
            (1 - t)*areaScheme::voronoiShares(wide)[2]
          + t*areaSchemes::GAC::geometryAdaptiveShares(wide)[2],
            sgac->shares(wide)[2]
        );
    }

    // consistentGAC (width 30 deg): t = s^3 (10 - 15 s + 6 s^2), s =
    // (theta - 90)/30; parts (1 - t) Voronoi + t GAC/sum(GAC).  Isosceles
    // triangles with unit legs and the apex angle at vertex 2; the GAC
    // parts are those checked above (100, 120 deg) or eqs. 2.62-2.64 by
    // hand (150 deg: c^2 = 2 + sqrt 3, cos^2 dC = 1/4, p_A = 1/(c^2 - 1/4)
    // + c^2/16, p_C = 2 c^2 + sqrt 3/(16 c^2)).  Every part sums to A.
    {
        const autoPtr<areaScheme> consistent
        (
            areaScheme::New("consistentGAC", dictionary())
        );
        const auto checkSum =
            [&consistent](const string& name, const triangleShape& shape)
        {
            const vertexShares share(consistent->shares(shape));
            check
            (
                "consistentGAC, " + name + ": parts sum to A",
                1,
                share[0] + share[1] + share[2]
            );
        };

        // Below 90 deg: Voronoi's parts (80 deg: every part differs from
        // A/3 and from the GAC formulas)
        const triangleShape acute = isosceles(80);
        checkShares
        (
            "consistentGAC", "acute 80", acute,
            areaScheme::voronoiShares(acute)
        );
        checkShares
        (
            "consistentGAC", "right", isosceles(90),
            vertexShares({0.25, 0.25, 0.5})
        );

        // 100 deg: s = 1/3, t = 17/81
        {
            const scalar t = 17.0/81;
            const scalar voronoiA = 0.19746542181734927;
            const scalar gacA = 0.19094899074622504;
            const scalar gacC = 0.6062610003630113;
            const scalar adaptiveA = gacA/(2*gacA + gacC);
            const scalar partA = (1 - t)*voronoiA + t*adaptiveA;
            checkShares
            (
                "consistentGAC", "obtuse 100", isosceles(100),
                vertexShares({partA, partA, 1 - 2*partA})
            );
        }

        // 120 deg: t = 1; GAC parts 73/576, 73/576, 289/288 (sum 724/576)
        checkShares
        (
            "consistentGAC", "obtuse 120", isosceles(120),
            vertexShares({73.0/724, 73.0/724, 289.0/362})
        );

        // 150 deg: t = 1
        {
            const scalar c2 = 2 + ::sqrt(3.0);
            const scalar gacA = 0.25*(1/(c2 - 0.25) + c2/16);
            const scalar gacC = 0.5*(2*c2 + ::sqrt(3.0)/(16*c2));
            const scalar partA = gacA/(2*gacA + gacC);
            checkShares
            (
                "consistentGAC", "obtuse 150", isosceles(150),
                vertexShares({partA, partA, gacC/(2*gacA + gacC)})
            );
        }

        for (const scalar apex : {90.0, 95.0, 100.0, 105.0, 120.0, 150.0})
        {
            checkSum("apex " + Foam::name(apex), isosceles(apex));
        }
        // Scalene, 110 deg between legs 1 and 2 (t = 0.79)
        const scalar angle = degToRad(110);
        checkSum
        (
            "scalene 110",
            triangleShape::of
            (
                point(1, 0, 0),
                point(2*::cos(angle), 2*::sin(angle), 0),
                point(0, 0, 0)
            )
        );

        // The blend weight: 0 up to 90 deg, 1/2 at 90 + width/2, 1 from
        // 90 + width on; width 10 makes 100 deg the normalised GAC parts
        const areaSchemes::consistentGAC blend{dictionary()};
        check("consistentGAC: t(89)", 0, blend.blendWeight(scalar(89)));
        check("consistentGAC: t(105)", 0.5, blend.blendWeight(scalar(105)));
        check("consistentGAC: t(120)", 1, blend.blendWeight(scalar(120)));
        dictionary coeffs;
        coeffs.add("width", 10);
        dictionary dict;
        dict.add("consistentGACCoeffs", coeffs);
        const autoPtr<areaScheme> narrow
        (
            areaScheme::New("consistentGAC", dict)
        );
        const scalar gacA = 0.19094899074622504;
        const scalar gacC = 0.6062610003630113;
        check
        (
            "consistentGAC width 10, obtuse 100: the normalised GAC part",
            gacC/(2*gacA + gacC),
            narrow->shares(isosceles(100))[2]
        );
    }

    // The topology's faces: the given ones, their labels in one block (a
    // face's storage follows the face before it, whatever the heap)
    {
        const faceList faces
        ({
            face({0, 1, 2}), face({0, 2, 3, 4}), face({4, 3, 5, 6, 7}),
            face({7, 6, 8})
        });
        const surfaceTopology topology(faces, 9);
        const faceList& stored = topology.faces();
        label sameLabels = (stored == faces);
        label adjacent = 0;
        for (label facei = 1; facei < stored.size(); ++facei)
        {
            adjacent +=
                stored[facei].cdata()
             == stored[facei - 1].cdata() + stored[facei - 1].size();
        }
        check("topology faces: the given ones", 1, sameLabels);
        check("topology faces: each after the one before", 3, adjacent);
    }

    // Unit square: four corner triangles of weight 1/2 (ch. 4); Voronoi
    // area of each corner = 1/2 (1/8 + 1/8 + 1/4) = 1/4, angle = 90 deg
    {
        const faceList faces({face({0, 1, 2, 3})});
        const pointField points
        ({
            point(0, 0, 0), point(1, 0, 0), point(1, 1, 0), point(0, 1, 0)
        });
        const curvatureSurface surface(faces, points.size());
        const surfaceTopology& topology = surface.topology();
        check("square: fan triangles", 4, topology.triangles().size());
        check("square: weight", 0.5, topology.triangleWeights()[0]);

        dictionary dict;
        dict.add("scheme", "voronoi");
        dict.add("includeBoundary", Switch(true));
        curvatureConstraint constraint(dict);
        constraint.evaluate(surface, points, false);
        check("square: corner area", 0.25, constraint.pointFields().area[0]);
        check
        (
            "square: boundary K = (pi - pi/2)/A",
            (pi - 0.5*pi)/0.25,
            constraint.pointFields().K[0]
        );
        check
        (
            "square: corners flagged boundary",
            4,
            constraint.inclusion().flagCounts()
            [
                curvatureFlags::bit(curvatureFlags::boundary)
            ]
        );
    }

    // Regular pentagon: each apex's fan has two ears and one middle
    // triangle; an ear is in two fans (weight 2/5), a middle one in one
    // (1/5); weights sum to n - 2 = 3 and weighted areas to the pentagon's
    {
        pointField points(5);
        forAll(points, i)
        {
            const scalar angle = 2*pi*i/5;
            points[i] = point(::cos(angle), ::sin(angle), 0);
        }
        checkWeightedFace
        (
            "pentagon, fanAverage",
            points,
            surfaceTopology::polygonTreatment::fanAverage,
            10,
            triFace(0, 1, 2),
            0.4
        );
    }

    // Unit cube with a hanging node h at the middle of the edge from
    // (1 0 0) to (1 1 0), pushed out by 0.1 along (1 0 -1)/sqrt 2, so its
    // two faces are pentagons.  Centroid: one virtual centre per pentagon
    // at the average of its points, restricted by w = 1/5; the angle
    // defects sum to 4 pi (Gauss-Bonnet, closed surface of genus 0) and
    // the hanging node has 2 edge neighbours + 2 centres.
    {
        const scalar d = 0.1/::sqrt(2.0);
        const pointField points
        ({
            point(0, 0, 0), point(1, 0, 0), point(1, 1, 0), point(0, 1, 0),
            point(0, 0, 1), point(1, 0, 1), point(1, 1, 1), point(0, 1, 1),
            point(1 + d, 0.5, -d)
        });
        const faceList faces
        ({
            face({0, 3, 2, 8, 1}), face({4, 5, 6, 7}), face({0, 1, 5, 4}),
            face({2, 3, 7, 6}), face({0, 4, 7, 3}), face({1, 8, 2, 6, 5})
        });
        const surfaceTopology topology
        (
            faces,
            points.size(),
            surfaceTopology::polygonTreatment::centroid
        );
        check("hanging cube: virtual centres", 2, topology.nVirtualPoints());
        check
        (
            "hanging cube: triangles", 4*4 + 2*5, topology.triangles().size()
        );
        check("hanging cube: hanging node valence", 4, topology.valence()[8]);

        pointField extended;
        topology.extendPoints(points, extended);
        point centre(Zero);
        for (const label pointi : faces[0])
        {
            centre += points[pointi]/5;
        }
        check("hanging cube: centre x", centre.x(), extended[9].x());
        check("hanging cube: centre z", centre.z(), extended[9].z());

        // P^T: a unit value at each centre goes w_i = 1/5 to its points
        scalarList values(topology.nExtendedPoints(), Zero);
        values[9] = 1;
        values[10] = 1;
        topology.restrictSums(values);
        check("hanging cube: restricted size", 9, values.size());
        check("hanging cube: P^T at the hanging node", 0.4, values[8]);
        check("hanging cube: P^T at point 0", 0.2, values[0]);
        check("hanging cube: P^T total", 2, sum(values));

        for (const char* polygons : {"validFans", "centroid", "fanAverage"})
        {
            // The angle defects: the cotangent estimator's K
            dictionary dict;
            dict.add("polygons", polygons);
            dict.add("scheme", word("SGAC"));
            curvatureConstraint constraint(dict);
            const curvatureSurface polygonSurface
            (
                faces,
                points.size(),
                surfaceTopology::polygonTreatmentNames[polygons]
            );
            constraint.evaluate(polygonSurface, points, true);
            const nodalCurvature& fields = constraint.pointFields();
            scalar defect = 0;
            forAll(fields.K, pointi)
            {
                defect += fields.K[pointi]*fields.area[pointi];
            }
            check(string(polygons) + ": hanging cube, sum K A = 4 pi",
                4*pi, defect);
        }
    }

    // validFans on the square (0 0) (2 0) (2 2) (0 2) with the collinear
    // hanging node h = (1 0): the fans from 0 and 2 hold the zero-area
    // triangle (0 h 2) and get no weight; the fan from h has only right
    // and acute triangles (weight 1 + eps); the fans from (2 2) and (0 2)
    // each hold a triangle obtuse at h (116.6 deg, weight eps).  The
    // triangle (h (2 0) (2 2)) is in the fans from h and from (2 2), so
    // its weight is (1 + 2 eps)/(1 + 3 eps), eps = 1e-3; the weights still
    // sum to n - 2 = 3 and the weighted areas to the face's, 4.
    {
        const pointField points
        ({
            point(0, 0, 0), point(1, 0, 0), point(2, 0, 0), point(2, 2, 0),
            point(0, 2, 0)
        });
        const scalar eps = 1e-3;
        checkWeightedFace
        (
            "pentagon with a hanging node, validFans",
            points,
            surfaceTopology::polygonTreatment::validFans,
            10,
            triFace(1, 2, 3),
            (1 + 2*eps)/(1 + 3*eps)
        );
    }

    // Regular tetrahedron, vertices (+-1, +-1, +-1) with an even number of
    // minus signs: edge 2 sqrt 2, face area 2 sqrt 3 = A_M (every scheme).
    // Eq. 3.7: K = (2 pi - 3 pi/3)/A_M = pi/(2 sqrt 3).  Eq. 2.37: the
    // Laplacian is cot 60 (sum r_j - 3 r_i) = -(4/sqrt 3) r_i, |r_i| =
    // sqrt 3, so eq. 2.38 gives H = 4/(2 A_M) = 1/sqrt 3, positive seen from
    // outside with outward normals taken as pointing into the fluid.
    {
        const pointField points
        ({
            point(1, 1, 1), point(-1, -1, 1), point(-1, 1, -1), point(1, -1, -1)
        });
        const faceList faces
        ({
            face({0, 1, 3}), face({0, 2, 1}), face({0, 3, 2}), face({1, 2, 3})
        });
        const curvatureSurface surface(faces, points.size());

        for (const word& scheme : areaScheme::names())
        {
            dictionary dict;
            dict.add("scheme", scheme);
            curvatureConstraint constraint(dict);
            constraint.evaluate(surface, points, true);
            const nodalCurvature& fields = constraint.pointFields();
            check(scheme + ": tetrahedron A_M", 2*::sqrt(3.0), fields.area[1]);
            check
            (
                scheme + ": tetrahedron K", pi/(2*::sqrt(3.0)), fields.K[1]
            );
            check(scheme + ": tetrahedron H", 1/::sqrt(3.0), fields.H[2]);
            // Eq. 5.14 over points: (4 kappa^p)^(1/p), kappa = 2 H^2 when
            // clamped (H^2 < K here)
            check
            (
                scheme + ": tetrahedron umbilicClamped",
                4,
                constraint.inclusion().flagCounts()
                [curvatureFlags::bit(curvatureFlags::umbilicClamped)]
            );
        }

        // The same surface with flipped normals: H changes sign only
        dictionary dict;
        dict.add("aggregate", "points");
        dict.add("p", 2);
        curvatureConstraint constraint(dict);
        constraint.evaluate(surface, points, false);
        check("tetrahedron, patch convention H", -1/::sqrt(3.0),
            constraint.pointFields().H[0]);
        check
        (
            "tetrahedron, p-norm over points, p = 2",
            ::sqrt(4*sqr(2*sqr(1/::sqrt(3.0)))),
            constraint.value()
        );
    }

    Info<< nl << nPassed << " passed, " << nFailed << " failed" << nl;
    return nFailed ? 1 : 0;
}

// ************************************************************************* //
