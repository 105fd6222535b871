/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    Benchmark-neighbourhoods

Description
    Cost of the k-ring neighbourhoods (surfaceNeighbourhoods) side by side
    with one evaluation of the constraint value (the cotangent estimator,
    SGAC) on the same surface, in one run: for k = 1 .. 4 the entries per
    point, the halo points, and the median wall-clock time of building the
    neighbourhoods (once per topology), of positions() (one exchange) and
    of positionsAdjoint() (two), with their ratios to the evaluation.  In
    parallel each repetition takes the slowest processor's time.  Not a
    test: it asserts nothing.  Run by tests/benchmarks/neighbourhoods.py.

Usage
    Benchmark-neighbourhoods -surface torus.obj [-repeat 7]
    mpirun -np 2 Benchmark-neighbourhoods -patches '(originalPatch)' -parallel

\*---------------------------------------------------------------------------*/

#include "programSurface.H"
#include "curvatureConstraint.H"
#include "IOmanip.H"
#include <chrono>
#include <algorithm>
#include <functional>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- The median over repetitions of the slowest processor's seconds
static scalar medianSeconds
(
    const label repeat,
    const std::function<void()>& before,
    const std::function<void()>& f
)
{
    List<scalar> seconds(repeat);
    for (scalar& s : seconds)
    {
        before();
        // All processors start together
        returnReduce(label(0), sumOp<label>());
        const auto start = std::chrono::steady_clock::now();
        f();
        s = std::chrono::duration<scalar>
        (
            std::chrono::steady_clock::now() - start
        ).count();
        reduce(s, maxOp<scalar>());
    }
    std::sort(seconds.begin(), seconds.end());
    return seconds[repeat/2];
}


int main(int argc, char *argv[])
{
    argList::addNote("Cost of the k-ring neighbourhoods");
    argList::noBanner();
    argList::noFunctionObjects();
    programSurface::addOptions();
    argList::addOption("repeat", "label", "Repetitions, median taken (7)");

    #include "setRootCase.H"

    const label repeat = args.getOrDefault<label>("repeat", 7);
    const programSurface input(args);
    const auto newSurface = [&]() { return input.build(); };

    autoPtr<curvatureSurface> surface(newSurface());
    const pointField points(input.points(*surface));
    const label nTotal = surface->numbering().ownedIndex().size();

    // A case's writePrecision would set every digit
    Sout.precision(4);

    // One evaluation of the constraint value, the reference
    curvatureConstraint constraint(dictionary::null);
    const scalar evaluationSeconds = medianSeconds
    (
        repeat,
        [](){},
        [&]() { constraint.evaluate(*surface, points, input.isFile()); }
    );
    const scalar surfaceSeconds = medianSeconds
    (
        repeat, [](){}, [&]() { newSurface(); }
    );

    Info<< "Surface: " << nTotal << " points on " << Pstream::nProcs()
        << " processor(s); median of " << repeat << " runs" << nl
        << "Building the surface (once): " << 1e3*surfaceSeconds << " ms;"
        << " one evaluation of the constraint value (cotangent, SGAC): "
        << 1e3*evaluationSeconds << " ms" << nl << nl
        << setw(6) << "rings" << setw(16) << "entries/point"
        << setw(12) << "halo" << setw(14) << "build [ms]"
        << setw(16) << "positions [ms]" << setw(14) << "adjoint [ms]"
        << setw(16) << "build/eval" << setw(16) << "positions/eval"
        << setw(16) << "adjoint/eval" << nl;

    for (label k = 1; k <= 4; ++k)
    {
        autoPtr<curvatureSurface> fresh;
        const scalar buildSeconds = medianSeconds
        (
            repeat,
            [&]() { fresh = newSurface(); },
            [&]() { fresh->neighbourhoods(k, points); }
        );
        const surfaceNeighbourhoods& rings = surface->neighbourhoods(k, points);

        pointField y;
        const scalar positionsSeconds = medianSeconds
        (
            repeat, [](){}, [&]() { rings.positions(points, y); }
        );
        const vectorField g(y.size(), vector(1, 2, 3));
        const scalar adjointSeconds = medianSeconds
        (
            repeat, [](){}, [&]() { rings.positionsAdjoint(g); }
        );

        const label nEntries = returnReduce(rings.nEntries(), sumOp<label>());
        const label nLocal = returnReduce(surface->nPoints(), sumOp<label>());
        Info<< setw(6) << k
            << setw(16) << scalar(nEntries)/nLocal
            << setw(12) << returnReduce(rings.nHaloPoints(), sumOp<label>())
            << setw(14) << 1e3*buildSeconds
            << setw(16) << 1e3*positionsSeconds
            << setw(14) << 1e3*adjointSeconds
            << setw(16) << buildSeconds/evaluationSeconds
            << setw(16) << positionsSeconds/evaluationSeconds
            << setw(16) << adjointSeconds/evaluationSeconds << nl;
    }

    return 0;
}

// ************************************************************************* //
