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
    surfaceCurvature

Group
    grpSurfaceUtilities

Description
    Nodal curvature of a surface file (any format OpenFOAM reads: STL, OBJ,
    VTK, ...), its polygons kept as they are: mean, Gauss, principal and
    total curvature, and the p-norm constraint value of the thesis.

    The fluid is taken to lie on the side the file's normals point to, as
    for an STL of a body with outward normals used by snappyHexMesh in an
    external flow: a sphere then has H = +1/R.  -flipNormals takes the
    normals as pointing out of the fluid, as an OpenFOAM patch's do.

    Relative names of -features are in constant/triSurface of the case
    (-case, else the working directory), else in the working directory.

    A file whose faces are not joined at their vertices (copies of a vertex
    on the surface's edge, as in a triangle soup; unmergedPoints.H) gets a
    warning with their number and the surfacePointMerge command that joins
    them.

Usage
    \b surfaceCurvature [OPTION] \<surface file\>

    Options:
      - \par -estimator, -scheme, -p, -aggregate, -polygons, ..., -fields
        The options every libcurvature utility shares (curvatureOptions.H);
        -fields selects the csv columns and VTK arrays (curvatureQuantity.H)

      - \par -sensitivities
        dC/dx of the constraint value in the csv columns dCdx,dCdy,dCdz
        and the VTK arrays

      - \par -flipNormals
        The file's normals point out of the fluid

      - \par -orient
        Orient the faces consistently first, as surfaceOrient does: each
        connected part from its first face, a closed part outward
        (surfaceOrientation.H).  Without it, the points of an edge whose
        faces disagree are flagged misoriented and stay out.

      - \par -csv \<file\>
        One row per point: x,y,z and the selected point quantities
        (default H,K,k1,k2,totalCurvature,flags)

      - \par -vtk \<file\>
        The surface with point and face fields (.vtp, ParaView)

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "MeshedSurfaces.H"
#include "sigFpe.H"
#include "curvatureConstraint.H"
#include "curvatureOptions.H"
#include "curvatureOutput.H"
#include "curvatureReport.H"
#include "curvatureStatistics.H"
#include "curvatureFlags.H"
#include "curvatureSurface.H"
#include "unmergedPoints.H"
#include "surfaceOrientation.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Nodal curvature of a surface file and the p-norm constraint value"
    );
    argList::noParallel();
    argList::noBanner();
    argList::noFunctionObjects();
    argList::addArgument("surface", "The surface file (STL, OBJ, VTK, ...)");
    curvatureOptions::addOptions();
    argList::addBoolOption
    (
        "flipNormals",
        "The file's normals point out of the fluid"
    );
    argList::addBoolOption
    (
        "orient",
        "Orient the faces consistently first (each part from its first face,"
        " closed parts outward), as surfaceOrient does"
    );
    argList::addOption("csv", "file", "Write the nodal curvature as csv");
    argList::addOption("vtk", "file", "Write the surface with fields (.vtp)");

    argList args(argc, argv);

    const fileName surfaceFile(args.get<fileName>(1));

    if (!isFile(surfaceFile))
    {
        FatalErrorInFunction
            << "No surface file " << surfaceFile << exit(FatalError);
    }

    // The options as the dictionary the library reads, so that bad values
    // get the same checks and messages as in a controlDict
    dictionary options;
    options.name() = "surfaceCurvature-options";
    curvatureOptions::addEntries(args, options);

    // Relative names of -features in constant/triSurface, as in a case
    curvatureConstraint constraint
    (
        options, args.path()/"constant"/"triSurface"
    );
    const curvatureQuantity::selection quantities
    (
        curvatureQuantity::select(options, "fields")
    );
    // The csv holds point values: chosen quantities are checked before
    // the work, the default selection gives its point quantities
    const curvatureQuantity::selection csvQuantities
    (
        args.found("csv") && args.found("fields")
      ? curvatureQuantity::pointValuesOf(quantities)
      : curvatureQuantity::at(curvatureQuantity::location::point, quantities)
    );

    // OpenFOAM's readers raise SIGFPE on "nan" when trapping is on; read
    // without it so that the check below reports such points instead
    const bool trapping = sigFpe::active();
    if (trapping)
    {
        sigFpe::unset();
    }
    const meshedSurface surface(surfaceFile);
    if (trapping)
    {
        sigFpe::set();
    }
    const pointField& points = surface.points();
    faceList faces(surface.surfFaces());

    if (faces.empty())
    {
        FatalErrorInFunction
            << "The surface " << surfaceFile << " has no faces"
            << exit(FatalError);
    }

    if (args.found("orient"))
    {
        const surfaceOrientation::result r
        (
            surfaceOrientation::orient(faces, points)
        );
        Info<< "Oriented: " << r.nFlipped << " of " << faces.size()
            << " faces flipped (" << r.nParts << " connected parts, "
            << r.nClosedParts << " closed, turned outward)" << nl;
    }

    const curvatureSurface curvedSurface
    (
        faces, points, constraint.polygons()
    );
    curvatureStatistics statistics;
    constraint.evaluate
    (
        curvedSurface, points, !args.found("flipNormals"), false, &statistics
    );

    // A surface file with NaN or infinite coordinates is bad input here,
    // not geometry to flag as in a running solver
    const label nNonFinite = constraint.inclusion().flagCounts()
        [curvatureFlags::bit(curvatureFlags::nonFinite)];
    if (nNonFinite)
    {
        const labelList& flags = constraint.pointFields().flags;
        label first = 0;
        while (!(flags[first] & curvatureFlags::nonFinite))
        {
            ++first;
        }
        FatalErrorInFunction
            << "The surface " << surfaceFile << " has " << nNonFinite
            << " points with non-finite coordinates (the first is point "
            << first << ')' << exit(FatalError);
    }

    // (after the check above: the edges of a NaN point have no length)
    scalar mergeDistance = 0;
    const labelList copies
    (
        unmergedPoints::find(faces, points, mergeDistance)
    );
    if (copies.size())
    {
        WarningInFunction
            << copies.size() << " of " << points.size() << " points of "
            << surfaceFile << " lie on another point of the surface's edge"
            << " (within " << mergeDistance << ", the first is point "
            << copies.first() << "): the faces are not joined at those"
            << " vertices.  Along a seam the estimates are one-sided; where"
            << " the whole file is so (a triangle soup, each face a surface"
            << " of its own) the curvature is none of the surface's.  Merge"
            << " the points first, e.g. surfacePointMerge " << surfaceFile
            << ' ' << mergeDistance << ' '
            << surfaceFile.nameLessExt() << "_merged." << surfaceFile.ext()
            << nl << endl;
    }

    curvatureReport::printSummary(Info, curvedSurface, constraint, statistics);

    fileName outputFile;
    if (args.readIfPresent("csv", outputFile))
    {
        curvatureOutput::writeCsv
        (
            outputFile, points, constraint, csvQuantities
        );
        Info<< "Wrote " << outputFile.c_str() << nl;
    }
    if (args.readIfPresent("vtk", outputFile))
    {
        curvatureOutput::writeVtk
        (
            outputFile, points, faces, constraint, quantities
        );
        Info<< "Wrote " << (outputFile.lessExt() + ".vtp").c_str() << nl;
    }

    return 0;
}

// ************************************************************************* //
