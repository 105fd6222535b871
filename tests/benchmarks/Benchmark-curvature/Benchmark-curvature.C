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
    Benchmark-curvature [-n 300] [-repeat 7]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "curvatureConstraint.H"
#include "areaScheme.H"
#include "curvatureSurface.H"
#include "mathematicalConstants.H"
#include "IOmanip.H"
#include <chrono>
#include <algorithm>
#include <functional>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

static scalar medianSeconds(const label repeat, const std::function<void()>& f)
{
    List<scalar> seconds(repeat);
    for (scalar& s : seconds)
    {
        const auto start = std::chrono::steady_clock::now();
        f();
        s = std::chrono::duration<scalar>
        (
            std::chrono::steady_clock::now() - start
        ).count();
    }
    std::sort(seconds.begin(), seconds.end());
    return seconds[repeat/2];
}


int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::noBanner();
    argList::addOption("n", "label", "Quads per side of the torus (300)");
    argList::addOption("repeat", "label", "Repetitions, median taken (7)");
    argList args(argc, argv);

    const label n = args.getOrDefault<label>("n", 300);
    const label repeat = args.getOrDefault<label>("repeat", 7);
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
        for (const word& scheme : areaScheme::names())
        {
            scalar valueSeconds = 0;
            for (const bool sensitivities : {false, true})
            {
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
