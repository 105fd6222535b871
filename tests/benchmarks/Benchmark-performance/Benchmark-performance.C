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
    Benchmark-performance

Description
    The kernels of the performance benchmark from arrays in
    memory: one method on one surface per process, so that the process's
    peak memory is the method's.  The surface is a structured torus (R = 2,
    r = 1, outward normals) made here from (nu, nv), so that no file of
    10^7 faces is needed, or a surface file (the unstructured tori).

    Methods:
    \table
        Method              | What is timed
        topology            | building the surface (curvatureSurface)
        \<e\>-value         | curvatureConstraint::evaluate with estimator \<e\>: H, K, principal and total curvature, face values, constraint value
        \<e\>-gradient      | the same with dC/dx (the reverse sweep)
        \<e\>-first         | a surface's first evaluation: building curvatureSurface, then \<e\>-value on it (the k-rings, features and fits are built there), as surfaceCurvature does it
        probe               | cotangentProbe: one fused pass over the points' rings (H, K, total curvature)
    \endtable
    where \<e\> is an estimator of the run-time table (cotangent, with the
    area scheme of -scheme, SGAC by default; fitted, ... where they are
    built: -estimators lists them), or default: no estimator entry, the
    library's default estimator and scheme as a user gets them.  An estimator this build
    cannot construct and whose name is not in the table gives a row with
    seconds and peak_rss_bytes null and the reason under "missing"; a bad
    entry of one that is in the table is an error.

    Each method is run once untimed, then repeated (benchmarkRuns); the
    output is one JSON line:
    \verbatim
    {"case": "torus-tri-1000000", "faces": 1000000, "points": 500000,
     "method": "cotangent-value", "seconds": <median>, "repeat": <runs>,
     "peak_rss_bytes": <VmHWM>, "input_rss_bytes": <VmRSS before the
     method>, "value": <constraint value>}
    \endverbatim
    input_rss_bytes is the process with the surface's points and faces in
    memory (the caller's arrays), before the method built anything.
    Run by tests/benchmarks/performance/run.py.  Not a test: it asserts
    nothing.

Usage
    \b Benchmark-performance -method \<name\>
        (-torus tri|quad -nu \<n\> -nv \<n\> | -surface \<file\> [-kind word])
        [-scheme SGAC] [-entries '\<dictionary entries\>'] [-repeat 5]
        [-maxRepeat 51] [-minSeconds 1] [-write \<file.obj\>] [-csv \<file\>]

    \b Benchmark-performance -estimators

    -write writes the surface as OBJ (17 digits; the same points and faces
    in the same order) for surfaceCurvature, extrudeMesh and the CGAL jet
    fitting; -csv writes H,K,totalCurvature of every point after the last
    run (estimator methods and probe).

SourceFiles
    Benchmark-performance.C
    cotangentProbe.C

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "curvatureConstraint.H"
#include "curvatureSurface.H"
#include "MeshedSurfaces.H"
#include "IStringStream.H"
#include "mathematicalConstants.H"
#include "cotangentProbe.H"
#include "benchmarkRuns.H"

#include <cctype>
#include <fstream>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- The structured torus of nu x nv quadrilaterals (or each split along its
//  a-c diagonal): point i nv + j at u = 2 pi i/nu, v = 2 pi j/nv, faces
//  (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1), outward, as
//  tests/surfaces torus_quads and torus_triangles number them
static void makeTorus
(
    const bool triangles,
    const label nu,
    const label nv,
    pointField& points,
    faceList& faces
)
{
    constexpr scalar R = 2;
    constexpr scalar r = 1;
    using constant::mathematical::twoPi;

    points.setSize(nu*nv);
    faces.setSize((triangles ? 2 : 1)*nu*nv);
    label facei = 0;
    for (label i = 0; i < nu; ++i)
    {
        const scalar u = twoPi*i/nu;
        for (label j = 0; j < nv; ++j)
        {
            const scalar v = twoPi*j/nv;
            const scalar rho = R + r*::cos(v);
            points[i*nv + j] = point(rho*::cos(u), rho*::sin(u), r*::sin(v));

            const label a = i*nv + j;
            const label b = ((i + 1) % nu)*nv + j;
            const label c = ((i + 1) % nu)*nv + (j + 1) % nv;
            const label d = i*nv + (j + 1) % nv;
            if (triangles)
            {
                faces[facei++] = face({a, b, c});
                faces[facei++] = face({a, c, d});
            }
            else
            {
                faces[facei++] = face({a, b, c, d});
            }
        }
    }
}


static void writeObj
(
    const fileName& file,
    const UList<point>& points,
    const UList<face>& faces
)
{
    std::ofstream os(file);
    os.precision(17);
    for (const point& p : points)
    {
        os << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    for (const face& f : faces)
    {
        os << 'f';
        for (const label pointi : f)
        {
            os << ' ' << pointi + 1;
        }
        os << '\n';
    }
}


static void writeCsv
(
    const fileName& file,
    const scalarUList& H,
    const scalarUList& K,
    const scalarUList& totalCurvature
)
{
    std::ofstream os(file);
    os.precision(17);
    os << "H,K,totalCurvature\n";
    forAll(H, pointi)
    {
        os << H[pointi] << ',' << K[pointi] << ','
           << totalCurvature[pointi] << '\n';
    }
}


//- Construct the constraint of these entries; the error's message (on one
//  line, with the estimators of this build) if it cannot be
static std::string constructionError
(
    const dictionary& dict,
    autoPtr<curvatureConstraint>& constraint
)
{
    const bool ioThrows = FatalIOError.throwExceptions();
    const bool throws = FatalError.throwExceptions();
    std::string message;
    try
    {
        constraint.reset(new curvatureConstraint(dict));
    }
    catch (const Foam::error& err)
    {
        message = err.message();
    }
    FatalIOError.throwExceptions(ioThrows);
    FatalError.throwExceptions(throws);
    if (message.empty())
    {
        return message;
    }
    std::string built;
    for (const word& name : curvatureEstimator::names())
    {
        built += (built.empty() ? "" : " ") + name;
    }
    std::string oneLine;
    for (const char c : message)
    {
        const bool blank = std::isspace(static_cast<unsigned char>(c));
        if (!blank || (!oneLine.empty() && oneLine.back() != ' '))
        {
            oneLine += blank ? ' ' : c;
        }
    }
    return oneLine + " (estimators of this build: " + built + ")";
}


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "One method of the performance benchmark on one surface in memory;"
        " prints one JSON line"
    );
    argList::noParallel();
    argList::noBanner();
    argList::noFunctionObjects();
    argList::addBoolOption("estimators", "Print the estimators and stop");
    argList::addOption("method", "name", "topology, <estimator>-value,"
        " <estimator>-gradient, <estimator>-first or probe");
    argList::addOption("torus", "tri|quad", "A structured torus");
    argList::addOption("nu", "label", "Quads around the torus's axis");
    argList::addOption("nv", "label", "Quads around its tube");
    argList::addOption("surface", "file", "A surface file instead");
    argList::addOption("kind", "word", "The case name's kind for -surface"
        " (default unstructured): torus-<kind>-<faces>");
    argList::addOption("scheme", "name", "Area scheme of the cotangent"
        " estimator (default SGAC)");
    argList::addOption("entries", "dict", "More entries of the estimator's"
        " dictionary, e.g. 'degree 4;'");
    argList::addOption("repeat", "label", "At least this many timed runs (5)");
    argList::addOption("maxRepeat", "label", "At most this many (51)");
    argList::addOption("minSeconds", "scalar", "Runs until together at least"
        " this long (1)");
    argList::addOption("write", "file", "Write the surface as OBJ");
    argList::addOption("fragmentHeap", "label", "Before the surface is"
        " built, allocate this many faces' worth of small lists and free"
        " every other one (the heap of an OpenFOAM run that has read a"
        " mesh)");
    argList::addOption("csv", "file", "Write H,K,totalCurvature per point");

    argList args(argc, argv);

    if (args.found("estimators"))
    {
        for (const word& name : curvatureEstimator::names())
        {
            Info<< name << nl;
        }
        return 0;
    }

    const word method(args.get<word>("method"));
    benchmarkRuns::repeatPolicy policy;
    policy.minRepeat = args.getOrDefault<label>("repeat", policy.minRepeat);
    policy.maxRepeat = args.getOrDefault<label>("maxRepeat", policy.maxRepeat);
    policy.minSeconds =
        args.getOrDefault<scalar>("minSeconds", policy.minSeconds);

    // <estimator>-value, -gradient, -first: the constraint is made
    // first, so that a missing estimator costs no surface
    const auto dash = method.rfind('-');
    const bool hasStep = (dash != std::string::npos);
    const word family(hasStep ? method.substr(0, dash) : std::string());
    const word step(hasStep ? method.substr(dash + 1) : std::string());
    const bool estimatorMethod =
        (step == "value" || step == "gradient" || step == "first");
    autoPtr<curvatureConstraint> constraint;
    std::string whyMissing;
    if (estimatorMethod)
    {
        dictionary dict;
        if (args.found("entries"))
        {
            dict = dictionary(IStringStream(args["entries"])());
        }
        // default: the library's default estimator, as a user gets it
        if (family != "default")
        {
            dict.set("estimator", family);
        }
        if (family == "cotangent")
        {
            dict.set("scheme", args.getOrDefault<word>("scheme", "SGAC"));
        }
        whyMissing = constructionError(dict, constraint);
        // Missing is for an estimator this build lacks, not a bad entry
        if (!whyMissing.empty() && curvatureEstimator::names().found(family))
        {
            FatalErrorInFunction
                << whyMissing.c_str() << exit(FatalError);
        }
    }
    else if (method != "topology" && method != "probe")
    {
        FatalErrorInFunction
            << "Unknown method " << method << ": topology, probe, "
            << "<estimator>-value, -gradient or -first with the estimators "
            << curvatureEstimator::names() << exit(FatalError);
    }

    // The surface: the caller's arrays
    pointField points;
    faceList faces;
    word kind;
    label nFaces = 0;
    label nPoints = 0;
    if (args.found("surface"))
    {
        const meshedSurface surface(args.get<fileName>("surface"));
        points = surface.points();
        faces = surface.surfFaces();
        kind = args.getOrDefault<word>("kind", "unstructured");
        nFaces = faces.size();
        nPoints = points.size();
    }
    else
    {
        kind = args.get<word>("torus");
        if (kind != "tri" && kind != "quad")
        {
            FatalErrorInFunction
                << "-torus " << kind << ": tri or quad" << exit(FatalError);
        }
        const label nu = args.get<label>("nu");
        const label nv = args.get<label>("nv");
        if (whyMissing.empty())
        {
            makeTorus(kind == "tri", nu, nv, points, faces);
        }
        nFaces = (kind == "tri" ? 2 : 1)*nu*nv;
        nPoints = nu*nv;
    }

    benchmarkRuns::jsonRow row;
    row.add("case", "torus-" + kind + "-" + std::to_string(nFaces))
       .add("faces", nFaces)
       .add("points", nPoints)
       .add("method", method);
    if (!whyMissing.empty())
    {
        row.addNull("seconds")
           .addNull("peak_rss_bytes")
           .add("missing", whyMissing);
        Info<< row.str().c_str() << endl;
        return 0;
    }
    if (args.found("write"))
    {
        writeObj(args.get<fileName>("write"), points, faces);
    }
    // Small free blocks all over the heap, as reading a mesh leaves them:
    // the surface's lists of one face each then fill them (the kept half
    // stays allocated to the end)
    List<labelList> heapFiller(args.getOrDefault<label>("fragmentHeap", 0));
    forAll(heapFiller, i)
    {
        heapFiller[i].setSize(3 + i % 2);
    }
    for (label i = 0; i < heapFiller.size(); i += 2)
    {
        heapFiller[i].clear();
    }
    const std::int64_t inputBytes = benchmarkRuns::statusBytes("VmRSS");

    scalar seconds = 0;
    label nRuns = 0;
    // The constraint value of the estimator methods
    scalar value = 0;
    bool hasValue = false;
    scalarField H, K, totalCurvature;


    if (method == "topology" || step == "first")
    {
        // Each run: a new surface; for <estimator>-first also evaluated
        // once (its k-rings are built by the first evaluation that needs
        // them)
        const bool evaluate = (step == "first");
        autoPtr<curvatureSurface> surface;
        seconds = benchmarkRuns::medianSeconds
        (
            policy,
            [&]() { surface.clear(); },
            [&]()
            {
                surface.reset(new curvatureSurface(faces, points.size()));
                if (evaluate)
                {
                    constraint->evaluate(*surface, points, true, false);
                }
            },
            nRuns
        );
        if (evaluate)
        {
            value = constraint->value();
            hasValue = true;
        }
    }
    else if (method == "probe")
    {
        const cotangentProbe probe(faces, points.size());
        H.setSize(points.size());
        K.setSize(points.size());
        totalCurvature.setSize(points.size());
        seconds = benchmarkRuns::medianSeconds
        (
            policy,
            []() {},
            [&]() { probe.evaluate(points, H, K, totalCurvature); },
            nRuns
        );
    }
    else
    {
        const curvatureSurface surface(faces, points.size());
        const bool gradient = (step == "gradient");
        seconds = benchmarkRuns::medianSeconds
        (
            policy,
            []() {},
            [&]()
            {
                // A surface file's normals point into the fluid
                constraint->evaluate(surface, points, true, gradient);
            },
            nRuns
        );
        value = constraint->value();
        hasValue = true;
        H = constraint->pointFields().H;
        K = constraint->pointFields().K;
        totalCurvature = constraint->pointFields().totalCurvature;
    }

    if (args.found("csv") && H.size())
    {
        writeCsv(args.get<fileName>("csv"), H, K, totalCurvature);
    }

    row.add("seconds", seconds)
       .add("repeat", nRuns)
       .add("peak_rss_bytes", benchmarkRuns::statusBytes("VmHWM"))
       .add("input_rss_bytes", inputBytes);
    if (hasValue)
    {
        row.add("value", value);
    }
    Info<< row.str().c_str() << endl;

    return 0;
}

// ************************************************************************* //
