/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    Benchmark-curvature

Description
    Speed of the kernels, side by side in one run: on a structured torus of
    n x n quadrilaterals (and the same points split into triangles), the
    median wall-clock time of building the topology once and of one full
    evaluation (geometry, parts, sums, curvature, face values, constraint)
    per area scheme, with ratios to the barycentric evaluation.  Not a test:
    it asserts nothing.  Run by tests/benchmarks/run.sh.

Usage
    Benchmark-curvature [-n 300] [-repeat 7] [-schemes '(barycentric SGAC)']
        [-kinds '(triangles)'] [-valueOnly]

    -schemes, -kinds and -valueOnly narrow the run (to profile one row, or
    to alternate two builds quickly); the ratio to barycentric needs the
    barycentric row.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "curvatureConstraint.H"
#include "areaScheme.H"
#include "curvatureSurface.H"
#include "mathematicalConstants.H"
#include "IOmanip.H"
#include <chrono>
#include <ctime>
#include <algorithm>
#include <functional>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

// The process's CPU time instead of the wall clock (-cpuTime): on a busy
// machine the time a process waits for a core is not its cost
static bool cpuClock = false;

// The fastest run instead of the median (-fastest): what other jobs on a
// busy machine add is never negative, so the minimum compares builds best
static bool fastest = false;

static scalar now()
{
    if (cpuClock)
    {
        timespec t;
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
        return t.tv_sec + 1e-9*t.tv_nsec;
    }
    return std::chrono::duration<scalar>
    (
        std::chrono::steady_clock::now().time_since_epoch()
    ).count();
}


static scalar medianSeconds(const label repeat, const std::function<void()>& f)
{
    List<scalar> seconds(repeat);
    for (scalar& s : seconds)
    {
        const scalar start = now();
        f();
        s = now() - start;
    }
    std::sort(seconds.begin(), seconds.end());
    return fastest ? seconds[0] : seconds[repeat/2];
}


int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::noBanner();
    argList::addOption("n", "label", "Quads per side of the torus (300)");
    argList::addOption("repeat", "label", "Repetitions, median taken (7)");
    argList::addOption("schemes", "wordList", "Area schemes to run (all)");
    argList::addOption
    (
        "kinds", "wordList", "Faces to run: triangles, quads (both)"
    );
    argList::addBoolOption("valueOnly", "Without the dC/dx rows");
    argList::addBoolOption
    (
        "cpuTime", "The process's CPU time, not the wall clock"
    );
    argList::addBoolOption("fastest", "The fastest run, not the median");
    argList args(argc, argv);

    const label n = args.getOrDefault<label>("n", 300);
    const label repeat = args.getOrDefault<label>("repeat", 7);
    const wordList schemes
    (
        args.getOrDefault<wordList>("schemes", areaScheme::names())
    );
    const wordList kinds
    (
        args.getOrDefault<wordList>("kinds", wordList({"triangles", "quads"}))
    );
    const bool valueOnly = args.found("valueOnly");
    cpuClock = args.found("cpuTime");
    fastest = args.found("fastest");
    using constant::mathematical::twoPi;

    pointField points(n*n);
    faceList quads(n*n);
    faceList triangles(2*n*n);
    for (label i = 0; i < n; ++i)
    {
        for (label j = 0; j < n; ++j)
        {
            const scalar u = twoPi*i/n;
            const scalar v = twoPi*j/n;
            points[i*n + j] =
                point((2 + ::cos(v))*::cos(u), (2 + ::cos(v))*::sin(u), ::sin(v));

            const label a = i*n + j;
            const label b = ((i + 1) % n)*n + j;
            const label c = ((i + 1) % n)*n + (j + 1) % n;
            const label d = i*n + (j + 1) % n;
            quads[a] = face({a, b, c, d});
            triangles[2*a] = face({a, b, c});
            triangles[2*a + 1] = face({a, c, d});
        }
    }

    Info<< "Torus " << n << " x " << n << ": " << points.size()
        << " points; median of " << repeat << " runs" << nl << nl
        << setw(12) << "faces" << setw(22) << "step"
        << setw(14) << "median [ms]" << setw(14) << "ns/face"
        << setw(18) << "ratio to bary" << setw(16) << "ratio to value"
        << nl;

    for (const faceList* facesPtr : {&triangles, &quads})
    {
        const faceList& faces = *facesPtr;
        const word kind(facesPtr == &quads ? "quads" : "triangles");
        if (!kinds.found(kind))
        {
            continue;
        }
        const scalar topologySeconds = medianSeconds
        (
            repeat,
            [&]() { curvatureSurface surface(faces, points.size()); }
        );
        const curvatureSurface surface(faces, points.size());

        // Value alone, then value and dC/dx (the reverse sweep)
        scalar barycentricSeconds = 0;
        List<Tuple2<word, scalar>> rows;
        List<scalar> gradientRatios;
        for (const word& scheme : schemes)
        {
            scalar valueSeconds = 0;
            for (const bool sensitivities : {false, true})
            {
                if (sensitivities && valueOnly)
                {
                    continue;
                }
                dictionary dict;
                dict.add("scheme", scheme);
                dict.add("sensitivities", Switch(sensitivities));
                curvatureConstraint constraint(dict);
                const scalar seconds = medianSeconds
                (
                    repeat,
                    [&]()
                    {
                        constraint.evaluate(surface, points, false);
                    }
                );
                if (!sensitivities)
                {
                    valueSeconds = seconds;
                    if (scheme == "barycentric")
                    {
                        barycentricSeconds = seconds;
                    }
                }
                rows.append
                (
                    Tuple2<word, scalar>
                    (
                        sensitivities ? word(scheme + "+dC/dx") : scheme,
                        seconds
                    )
                );
                gradientRatios.append(seconds/valueSeconds);
            }
        }

        const auto line = [&]
        (
            const word& step,
            const scalar seconds,
            const scalar toValue
        )
        {
            Info<< setw(12) << kind << setw(22) << step
                << setw(14) << 1e3*seconds
                << setw(14) << 1e9*seconds/faces.size()
                << setw(18) << seconds/barycentricSeconds
                << setw(16) << toValue << nl;
        };
        line("topology (once)", topologySeconds, 0);
        forAll(rows, rowi)
        {
            line(rows[rowi].first(), rows[rowi].second(), gradientRatios[rowi]);
        }
    }

    return 0;
}

// ************************************************************************* //
