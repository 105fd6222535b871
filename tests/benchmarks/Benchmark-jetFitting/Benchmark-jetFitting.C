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
    Benchmark-jetFitting

Description
    A peer of the accuracy benchmark (tests/benchmarks/accuracy): CGAL's
    jet fitting (CGAL::Monge_via_jet_fitting, Cazals and Pouget 2005) at
    every point of a surface file, for each polynomial degree and
    neighbourhood asked for, over the same points as libcurvature.

    The neighbourhood of a point over k rings is the point itself (first,
    where CGAL takes the Monge form) and every point reached in k steps
    from face to face (points sharing a face; on triangles the usual
    edge rings).  A degree d needs (d + 1)(d + 2)/2 points; a point with
    fewer gets ok = 0 and zero values.  The Monge form is of degree 2 (all
    that the curvatures need) and oriented by the point's normal of the
    file (the mean of its faces' unit normals), so that the signs follow
    libcurvature's convention for a surface file: H > 0 where the surface
    bends away from the normals' side (a sphere with outward normals has
    H = +1/R).  CGAL's Monge coordinates have z along the normal, so its
    principal curvatures are the negatives of ours.

    Each configuration writes \<prefix\>_d\<degree\>_r\<rings\>.csv with
    H,K,k1,k2,totalCurvature,ok per point in the file's order (17 digits) and
    prints one line "jetFitting degree d rings k seconds s fitted n": the
    wall-clock time of gathering the neighbourhoods and fitting, file
    reading and writing excluded.  Not a test: it asserts nothing.

Usage
    \b Benchmark-jetFitting \<surface\> -csv \<prefix\>
        [-degrees '(2 3 4)'] [-rings '(1 2 3 4)']

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "MeshedSurfaces.H"
#include "OFstream.H"
#include "IOmanip.H"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Monge_via_jet_fitting.h>

#include <chrono>

using namespace Foam;

typedef CGAL::Simple_cartesian<double> cgalKernel;
typedef CGAL::Monge_via_jet_fitting<cgalKernel> jetFitting;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- The points sharing a face with each point (itself excluded)
static labelListList faceNeighbours(const meshedSurface& surface)
{
    const labelListList& pointFaces = surface.pointFaces();
    const List<face>& faces = surface.localFaces();
    labelListList neighbours(pointFaces.size());
    forAll(pointFaces, pointi)
    {
        labelHashSet seen;
        for (const label facei : pointFaces[pointi])
        {
            for (const label pj : faces[facei])
            {
                if (pj != pointi && seen.insert(pj))
                {
                    neighbours[pointi].append(pj);
                }
            }
        }
    }
    return neighbours;
}


//- The point and its k rings of face neighbours, the point first
static void gatherRings
(
    const label pointi,
    const label nRings,
    const labelListList& neighbours,
    labelList& mark,
    DynamicList<label>& ring
)
{
    ring.clear();
    ring.append(pointi);
    mark[pointi] = pointi;
    label ringStart = 0;
    for (label k = 0; k < nRings; ++k)
    {
        const label ringEnd = ring.size();
        for (label i = ringStart; i < ringEnd; ++i)
        {
            for (const label pj : neighbours[ring[i]])
            {
                if (mark[pj] != pointi)
                {
                    mark[pj] = pointi;
                    ring.append(pj);
                }
            }
        }
        ringStart = ringEnd;
    }
}


int main(int argc, char *argv[])
{
    argList::addNote("CGAL's jet fitting at every point of a surface file");
    argList::noParallel();
    argList::noBanner();
    argList::noFunctionObjects();
    argList::addArgument("surface", "The surface file (STL, OBJ, VTK, ...)");
    argList::addOption("csv", "prefix", "Write <prefix>_d<d>_r<k>.csv");
    argList::addOption("degrees", "list", "Jet degrees (default (2 3 4))");
    argList::addOption("rings", "list", "Neighbourhoods (default (1 2 3 4))");

    argList args(argc, argv);

    const meshedSurface surface(args.get<fileName>(1));
    const fileName prefix(args.get<fileName>("csv"));
    const labelList degrees
    (
        args.getOrDefault<labelList>("degrees", labelList({2, 3, 4}))
    );
    const labelList ringCounts
    (
        args.getOrDefault<labelList>("rings", labelList({1, 2, 3, 4}))
    );

    // The patch's local points are numbered by first use in the faces;
    // the csv rows follow the file
    const pointField& points = surface.localPoints();
    const vectorField& normals = surface.pointNormals();
    const labelListList neighbours(faceNeighbours(surface));
    if (points.size() != surface.points().size())
    {
        FatalErrorInFunction
            << "The surface has points outside its faces" << exit(FatalError);
    }
    labelList localOf(points.size());
    forAll(surface.meshPoints(), locali)
    {
        localOf[surface.meshPoints()[locali]] = locali;
    }

    labelList mark(points.size(), -1);
    DynamicList<label> ring;
    std::vector<cgalKernel::Point_3> samples;

    for (const label degree : degrees)
    {
        const label nCoefficients = (degree + 1)*(degree + 2)/2;
        for (const label nRings : ringCounts)
        {
            scalarField k1(points.size(), Zero);
            scalarField k2(points.size(), Zero);
            labelList ok(points.size(), 0);
            mark = -1;

            const auto start = std::chrono::steady_clock::now();
            forAll(points, pointi)
            {
                gatherRings(pointi, nRings, neighbours, mark, ring);
                if (ring.size() < nCoefficients)
                {
                    continue;
                }
                samples.clear();
                for (const label pj : ring)
                {
                    const point& p = points[pj];
                    samples.emplace_back(p.x(), p.y(), p.z());
                }
                jetFitting fitting;
                jetFitting::Monge_form monge =
                    fitting(samples.begin(), samples.end(), degree, 2);
                const vector& n = normals[pointi];
                monge.comply_wrt_given_normal
                (
                    cgalKernel::Vector_3(n.x(), n.y(), n.z())
                );
                // CGAL's maximum along +n is our minimum
                k1[pointi] = -monge.principal_curvatures(1);
                k2[pointi] = -monge.principal_curvatures(0);
                ok[pointi] = 1;
            }
            const scalar seconds = std::chrono::duration<scalar>
            (
                std::chrono::steady_clock::now() - start
            ).count();

            const fileName csv
            (
                prefix + "_d" + Foam::name(degree)
              + "_r" + Foam::name(nRings) + ".csv"
            );
            OFstream os(csv);
            os.precision(17);
            os  << "H,K,k1,k2,totalCurvature,ok" << nl;
            for (const label pointi : localOf)
            {
                const scalar a = k1[pointi];
                const scalar b = k2[pointi];
                os  << 0.5*(a + b) << ',' << a*b << ',' << a << ',' << b
                    << ',' << a*a + b*b << ',' << ok[pointi] << nl;
            }
            Info<< "jetFitting degree " << degree << " rings " << nRings
                << " seconds " << setprecision(6) << seconds
                << " fitted " << sum(ok) << nl;
        }
    }

    return 0;
}

// ************************************************************************* //
