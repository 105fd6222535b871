/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    Test-featureEdgeDistance

Description
    Unit tests of featureEdgeDistance on a hand-made .eMesh, the 12 edges of
    the unit cube (tests/unit/Test-featureEdgeDistance/cube.eMesh):

        Test-featureEdgeDistance cube.eMesh

    the points of a grid on the cube's faces that lie on its edges are
    flagged and the others not; the tolerance is respected (a point at 0.9,
    1 and 1.1 tolerances from an edge), distances are to segments (clamped
    at the corners, not to the edges' lines); distances equal a brute-force
    point-to-segment distance on random points; per-point tolerances, no
    edges, two files, a missing file.  Prints one line per check and closes
    with "N passed, M failed"; exits non-zero if any check failed.
    Tolerance 1e-12: the distances are closed forms.

    With -surface, a measurement instead of the tests:

        Test-featureEdgeDistance motorBike.eMesh -surface wall.obj \
            -distances '(1e-4 1e-3)' -relative '(0.05 0.1)'

    prints, for each absolute distance and each fraction of the point's mean
    edge length, how many of the surface's points lie within it of the
    feature edges, and quantiles of the distance over the mean edge length;
    -csv writes each point's distance and mean edge length.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "featureEdgeDistance.H"
#include "MeshedSurfaces.H"
#include "Random.H"
#include "SortableList.H"
#include "OFstream.H"
#include "unitChecks.H"

using namespace Foam;
using namespace Foam::unitChecks;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- The distance from p to the segment (a, b), written out independently of
//  the octree: the foot of the perpendicular, clamped to the segment
static scalar segmentDistance(const point& p, const point& a, const point& b)
{
    const vector ab = b - a;
    const scalar t = min(max(((p - a) & ab)/magSqr(ab), 0), 1);
    return mag(p - (a + t*ab));
}


static scalar bruteForceDistance(const point& p, const edgeMesh& features)
{
    scalar d = GREAT;
    for (const edge& e : features.edges())
    {
        d = min
        (
            d,
            segmentDistance(p, features.points()[e[0]], features.points()[e[1]])
        );
    }
    return d;
}


//- The points of an n x n grid on each face of the unit cube, each once
static pointField cubeSurfacePoints(const label n)
{
    DynamicList<point> points;
    for (label i = 0; i <= n; ++i)
    {
        for (label j = 0; j <= n; ++j)
        {
            for (label k = 0; k <= n; ++k)
            {
                if (i == 0 || i == n || j == 0 || j == n || k == 0 || k == n)
                {
                    points.append(point(i, j, k)/scalar(n));
                }
            }
        }
    }
    return pointField(std::move(points));
}


static bool onCubeEdge(const point& p)
{
    label nOnFaces = 0;
    for (direction d = 0; d < 3; ++d)
    {
        nOnFaces += (p[d] == 0 || p[d] == 1);
    }
    return nOnFaces >= 2;
}


static void testCube(const fileName& cubeFile)
{
    const edgeMesh cube(cubeFile);
    const featureEdgeDistance features(fileNameList({cubeFile}));
    check("cube: 12 edges read", 12, features.nEdges());

    // Grid spacing 1/4, tolerance 1/20: the points on the edges only
    {
        const pointField points(cubeSurfacePoints(4));
        const boolList flagged(features.within(points, 0.05));
        label nWrong = 0;
        label nFlagged = 0;
        forAll(points, i)
        {
            nWrong += (flagged[i] != onCubeEdge(points[i]));
            nFlagged += flagged[i];
        }
        check("cube grid: 98 points", 98, points.size());
        check("cube grid: edge points flagged (8 corners + 12 x 3)", 44,
            nFlagged);
        check("cube grid: edge points and only they", 0, nWrong);
        // The 6 face centres are 0.5 from the edges, the rest within 0.25
        const boolList wide(features.within(points, 0.3));
        check("cube grid: at tolerance 0.3 all but the 6 face centres",
            points.size() - 6,
            label(std::count(wide.begin(), wide.end(), true)));
    }

    // The tolerance: at 0.9, 1 and 1.1 tolerances from the edge y = z = 0
    {
        const pointField points
        ({
            point(0.5, 0.09, 0), point(0.5, 0.1, 0), point(0.5, 0.11, 0),
            point(0.3, 0.06, 0.08)      // at 0.1 from the edge, off a face
        });
        const boolList flagged(features.within(points, 0.1));
        check("tolerance: at 0.9 of it", flagged[0]);
        check("tolerance: at exactly it", flagged[1]);
        check("tolerance: at 1.1 of it, not", !flagged[2]);
        check("tolerance: at it, in a diagonal direction", flagged[3]);
        const scalarField d(features.distances(points, 1));
        check("distance 0.09", 0.09, d[0]);
        check("distance 0.1 diagonal", 0.1, d[3]);
    }

    // Segments, not lines: beyond a corner along the edge's line
    {
        const pointField points
        ({
            point(1.05, 0, 0),          // 0.05 from the corner (1 0 0)
            point(1.2, 0, 0),           // 0.2 from it, 0 from the line
            point(1.06, -0.08, 0)       // 0.1 from the corner
        });
        const boolList flagged(features.within(points, 0.1));
        check("segment: 0.05 beyond the corner", flagged[0]);
        check("segment: on the line, 0.2 beyond the corner, not", !flagged[1]);
        const scalarField d(features.distances(points, 1));
        check("segment: distance to the corner", 0.2, d[1]);
        check("segment: distance to the corner, oblique", 0.1, d[2]);
        check("segment: beyond maxDistance is GREAT", GREAT,
            features.distances(points, 0.15)[1]);
    }

    // Random points in and around the cube: the octree's distance is the
    // brute-force one
    {
        Random rnd(1234);
        pointField points(500);
        for (point& p : points)
        {
            p = point
            (
                rnd.sample01<scalar>(), rnd.sample01<scalar>(),
                rnd.sample01<scalar>()
            )*1.6 - point::uniform(0.3);
        }
        const scalarField d(features.distances(points, 10));
        scalar worst = 0;
        forAll(points, i)
        {
            worst = max(worst, mag(d[i] - bruteForceDistance(points[i], cube)));
        }
        check("random points: octree = brute force", 0, worst);

        const scalarField tolerance(points.size(), 0.2);
        const boolList flagged(features.within(points, tolerance));
        label nWrong = 0;
        forAll(points, i)
        {
            nWrong +=
                (flagged[i] != (bruteForceDistance(points[i], cube) <= 0.2));
        }
        check("random points: within 0.2 = brute force", 0, nWrong);
    }

    // Per-point tolerances; none <= 0
    {
        const pointField points(3, point(0.5, 0.1, 0));
        const boolList flagged
        (
            features.within(points, scalarField({0.05, 0.2, 0}))
        );
        check("per point: below the distance, not", !flagged[0]);
        check("per point: above the distance", flagged[1]);
        check("per point: zero tolerance, not", !flagged[2]);
    }

    // No edges: nothing is near
    {
        const featureEdgeDistance none((edgeMesh()));
        const pointField points(1, point::zero);
        check("no edges: not flagged", !none.within(points, 1)[0]);
        check("no edges: distance GREAT", GREAT, none.distances(points, 1)[0]);
    }

    // Two files form one set: the cube and the cube again
    {
        const featureEdgeDistance twice(fileNameList({cubeFile, cubeFile}));
        check("two files: 24 edges", 24, twice.nEdges());
        const pointField points(1, point(0.5, 1.02, 1));
        check("two files: distance", 0.02, twice.distances(points, 1)[0]);
    }

    // A missing file stops with its name
    {
        FatalError.throwExceptions();
        string message;
        try
        {
            const featureEdgeDistance missing
            (
                fileNameList({cubeFile.path()/"missing.eMesh"})
            );
        }
        catch (const Foam::error& err)
        {
            message = err.message();
        }
        FatalError.dontThrowExceptions();
        check
        (
            "missing file: FatalError naming it",
            message.find("missing.eMesh") != string::npos
        );
    }
}


//- The mean length of each point's edges
static scalarField meanEdgeLengths(const meshedSurface& surface)
{
    const pointField& points = surface.localPoints();
    const edgeList& edges = surface.edges();
    scalarField sum(points.size(), 0);
    scalarField n(points.size(), 0);
    for (const edge& e : edges)
    {
        const scalar l = e.mag(points);
        for (const label pointi : {e.first(), e.second()})
        {
            sum[pointi] += l;
            n[pointi] += 1;
        }
    }
    return sum/max(n, scalar(1));
}


static void measure
(
    const fileName& featureFile,
    const fileName& surfaceFile,
    const scalarList& distances,
    const scalarList& fractions,
    const fileName& csvFile
)
{
    const meshedSurface surface(surfaceFile);
    const pointField& points = surface.localPoints();
    if (points.empty())
    {
        FatalErrorInFunction
            << "The surface " << surfaceFile << " has no points"
            << exit(FatalError);
    }
    const featureEdgeDistance features(fileNameList({featureFile}));
    const scalarField lengths(meanEdgeLengths(surface));

    Info<< surfaceFile.name() << ": " << points.size() << " points, "
        << surface.size() << " faces, mean edge length from "
        << min(lengths) << " to " << max(lengths) << nl
        << featureFile.name() << ": " << features.nEdges() << " edges" << nl;

    for (const scalar d : distances)
    {
        const boolList flagged(features.within(points, d));
        Info<< "within " << d << ": "
            << std::count(flagged.begin(), flagged.end(), true) << " of "
            << points.size() << " points" << nl;
    }
    for (const scalar f : fractions)
    {
        const boolList flagged(features.within(points, f*lengths));
        Info<< "within " << f << " x mean edge length: "
            << std::count(flagged.begin(), flagged.end(), true) << " of "
            << points.size() << " points" << nl;
    }

    const scalarField distance(features.distances(points, GREAT));
    if (!csvFile.empty())
    {
        OFstream os(csvFile);
        os.precision(17);
        os  << "x,y,z,distance,meanEdgeLength" << nl;
        forAll(points, pointi)
        {
            const point& p = points[pointi];
            os  << p.x() << ',' << p.y() << ',' << p.z() << ','
                << distance[pointi] << ',' << lengths[pointi] << nl;
        }
    }

    SortableList<scalar> relative(distance/max(lengths, VSMALL));
    Info<< "distance / mean edge length, quantiles 0.1 0.25 0.5 0.75 0.9:";
    for (const scalar q : {0.1, 0.25, 0.5, 0.75, 0.9})
    {
        Info<< ' ' << relative[label(q*(relative.size() - 1))];
    }
    Info<< nl;
}


int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::noBanner();
    argList::noFunctionObjects();
    argList::addArgument("features", "An edge file (.eMesh)");
    argList::addOption
    (
        "surface", "file", "Measure on this surface instead of the tests"
    );
    argList::addOption
    (
        "distances", "list", "With -surface: absolute tolerances"
    );
    argList::addOption
    (
        "relative", "list", "With -surface: fractions of the mean edge length"
    );
    argList::addOption
    (
        "csv", "file", "With -surface: x,y,z, distance, mean edge length"
    );
    argList args(argc, argv);

    const fileName featureFile(args.get<fileName>(1).expand());
    if (args.found("surface"))
    {
        measure
        (
            featureFile,
            args.get<fileName>("surface").expand(),
            args.getOrDefault<scalarList>("distances", scalarList()),
            args.getOrDefault<scalarList>("relative", scalarList()),
            args.getOrDefault<fileName>("csv", fileName::null)
        );
        return 0;
    }

    testCube(featureFile);
    return summary();
}


// ************************************************************************* //
