/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

Application
    Benchmark-functionObject

Description
    The function object of the performance benchmark inside an
    OpenFOAM run, serial or decomposed (-parallel): the patchCurvature
    function object (scheme SGAC, the cotangent rows' estimator, or the
    one of -estimator; its defaults otherwise: the .dat row and the fields
    in the registry at every execution) on one patch (or group) of the
    case,
    the points of the mesh moved a little before every execute() as a
    moving mesh does (fvMesh::movePoints, not timed), so the topology is
    cached and the geometry changes at each call.  Then, in the same
    process, the kernel alone on the same patch: a patchSurface and a
    curvatureConstraint of the same entries, evaluate() timed on the same
    moved points (gathered from the mesh outside the timing).

    Phase 1 times execute() (its first call, which builds the surface, is
    the untimed warm-up); its peak memory is read before phase 2 builds
    the kernel's own surface.  In parallel each run's time is the slowest
    processor's, and memory is summed over the processors.  The last
    point set is evaluated by both and the constraint values compared
    (relative_difference: they must agree to round-off).

    Output, one JSON line (benchmarkRuns):
    \verbatim
    {"case": <-label>, "faces": <patch faces>, "method": "functionObject"
     (or "functionObject-np<n>"), "seconds": <median execute()>, "repeat",
     "peak_rss_bytes", "input_rss_bytes" (the mesh read), "processors",
     "kernel_seconds", "kernel_repeat", "value", "kernel_value",
     "relative_difference", "mesh_edges_built"}
    \endverbatim
    mesh_edges_built says whether whole-mesh edge addressing (the mesh's
    edges or pointEdges) exists after both phases: a patch computation
    must not build it.
    Run by tests/benchmarks/performance/run.py on cases it extrudes from
    the benchmark's surfaces.  Not a test: it asserts nothing.

Usage
    \b Benchmark-functionObject [-case \<dir\>] [-parallel] -label \<case\>
        [-patch originalPatch] [-estimator blended] [-repeat 5]
        [-maxRepeat 51] [-minSeconds 1]
        [-profile functionObject|kernel]
    -profile: perf records only that phase's timed runs
    (tests/benchmarks/performance/profile).

SourceFiles
    Benchmark-functionObject.C

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "fvMesh.H"
#include "patchCurvature.H"
#include "patchSurface.H"
#include "curvatureConstraint.H"
#include "benchmarkRuns.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- The k-th moved point set: a small wave on the original points
static tmp<pointField> movedPoints(const pointField& points0, const label k)
{
    tmp<pointField> tpoints(new pointField(points0.size()));
    pointField& points = tpoints.ref();
    forAll(points0, pointi)
    {
        const point& p = points0[pointi];
        points[pointi] = p*(1 + 1e-3*::sin(p.x() + p.y() + k));
    }
    return tpoints;
}


//- A size of /proc/self/status summed over the processors
static double summedBytes(const std::string& key)
{
    return returnReduce(double(benchmarkRuns::statusBytes(key)), sumOp<double>());
}


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "The patchCurvature function object on a moving patch against the"
        " kernel alone; prints one JSON line"
    );
    argList::noFunctionObjects();
    argList::addOption("label", "name", "The case's name in the row");
    argList::addOption("patch", "name", "The patch, or a group of patches"
        " (default originalPatch)");
    argList::addOption("estimator", "name", "The estimator (default: the"
        " cotangent with scheme SGAC)");
    argList::addOption("repeat", "label", "At least this many timed runs (5)");
    argList::addOption("maxRepeat", "label", "At most this many (51)");
    argList::addOption("minSeconds", "scalar", "Runs until together at least"
        " this long (1)");
    argList::addOption("profile", "phase", "The phase perf records"
        " (BENCHMARK_PERF_CONTROL): functionObject or kernel (default both)");

    #include "setRootCase.H"
    #include "createTime.H"
    fvMesh mesh
    (
        IOobject
        (
            fvMesh::defaultRegion, runTime.timeName(), runTime,
            IOobject::MUST_READ
        )
    );

    benchmarkRuns::repeatPolicy policy;
    policy.minRepeat = args.getOrDefault<label>("repeat", policy.minRepeat);
    policy.maxRepeat = args.getOrDefault<label>("maxRepeat", policy.maxRepeat);
    policy.minSeconds =
        args.getOrDefault<scalar>("minSeconds", policy.minSeconds);

    const word profiledPhase(args.getOrDefault<word>("profile", word::null));
    const wordList phases({"functionObject", "kernel"});
    if (!profiledPhase.empty() && !phases.found(profiledPhase))
    {
        FatalErrorInFunction
            << "Unknown phase " << profiledPhase << " (-profile); valid: "
            << phases << exit(FatalError);
    }
    const auto profiled = [&profiledPhase](const word& phase)
    {
        return profiledPhase.empty() || profiledPhase == phase;
    };

    const word patchName(args.getOrDefault<word>("patch", "originalPatch"));
    dictionary selection;
    selection.add("patches", wordList({patchName}));
    const labelList patchIDs
    (
        patchSurface::selectPatches
        (
            mesh.boundaryMesh(), selection, "patches", "-patch"
        )
    );
    const pointField points0(mesh.points());
    const double inputBytes = summedBytes("VmRSS");

    label k = 0;
    const auto moveMesh = [&]()
    {
        ++runTime;
        mesh.movePoints(movedPoints(points0, ++k));
    };

    // Phase 1: the function object, with the cotangent estimator of the
    // cotangent-value rows (SGAC), which the 1.2 target is about
    dictionary estimatorDict;
    if (args.found("estimator"))
    {
        estimatorDict.add("estimator", args.get<word>("estimator"));
    }
    else
    {
        estimatorDict.add("scheme", word("SGAC"));
    }
    dictionary dict(estimatorDict);
    dict.add("type", functionObjects::patchCurvature::typeName);
    dict.add("patches", wordList({patchName}));
    functionObjects::patchCurvature curvature("curvature", runTime, dict);
    label nRuns = 0;
    const scalar seconds = benchmarkRuns::medianSeconds
    (
        policy, moveMesh, [&]() { curvature.execute(); }, nRuns,
        profiled("functionObject")
    );
    const double peakBytes = summedBytes("VmHWM");

    // Phase 2: the kernel alone on the same patch and entries
    curvatureConstraint constraint(estimatorDict);
    const patchSurface surface(mesh, patchIDs, constraint.polygons());
    pointField points;
    label nKernelRuns = 0;
    const scalar kernelSeconds = benchmarkRuns::medianSeconds
    (
        policy,
        [&]()
        {
            moveMesh();
            points = surface.points();
        },
        [&]() { constraint.evaluate(surface, points, false); },
        nKernelRuns,
        profiled("kernel")
    );

    // Both on the last point set
    curvature.execute();
    const scalar value = curvature.getResult<scalar>("constraint");
    const scalar kernelValue = constraint.value();

    benchmarkRuns::jsonRow row;
    row.add("case", args.getOrDefault<word>("label", "case"))
       .add
        (
            "faces",
            returnReduce(surface.faceLabels().size(), sumOp<label>())
        )
       .add
        (
            "method",
            Pstream::parRun()
          ? "functionObject-np" + std::to_string(Pstream::nProcs())
          : std::string("functionObject")
        )
       .add("seconds", seconds)
       .add("repeat", nRuns)
       .add("peak_rss_bytes", std::int64_t(peakBytes))
       .add("input_rss_bytes", std::int64_t(inputBytes))
       .add("processors", Pstream::nProcs())
       .add("kernel_seconds", kernelSeconds)
       .add("kernel_repeat", nKernelRuns)
       .add("value", value)
       .add("kernel_value", kernelValue)
       .add
        (
            "relative_difference",
            mag(value - kernelValue)/max(mag(kernelValue), VSMALL)
        )
       .add
        (
            "mesh_edges_built",
            returnReduce(mesh.hasEdges() || mesh.hasPointEdges(), orOp<bool>())
        );
    Info<< row.str().c_str() << endl;

    return 0;
}

// ************************************************************************* //
