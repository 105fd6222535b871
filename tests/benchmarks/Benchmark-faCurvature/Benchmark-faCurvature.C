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
    Benchmark-faCurvature

Description
    A peer of the accuracy benchmark (tests/benchmarks/accuracy):
    OpenFOAM's own finite-area curvature, faMesh::faceCurvatures()
    (src/finiteArea/faMesh: the edge integral of Le edgeLengthCorrection,
    signed by the face normal; thesis eqs. 5.11-5.13), which is 2H per
    face, negative where the wall is concave seen from the fluid, so that
    H = faceCurvatures/2 has libcurvature's sign.

    The finite-area mesh is built from constant/faMesh/faMeshDefinition of
    the case (the patches and their edges' faPatches, as makeFaMesh reads
    it), with system/faSchemes and system/faSolution.  Writes one row per
    area face, in the order of the patch faces: x,y,z of the face centre
    and H; prints "faCurvature faces n seconds s": the wall-clock time of
    building the finite-area mesh and its curvature, the polyMesh's reading
    excluded.  Not a test: it asserts nothing.

Usage
    \b Benchmark-faCurvature -case \<case\> -csv \<file\>

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "faMesh.H"
#include "areaFields.H"
#include "OFstream.H"
#include "IOmanip.H"

#include <chrono>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote("OpenFOAM's finite-area curvature of a patch");
    argList::noParallel();
    argList::noBanner();
    argList::noFunctionObjects();
    argList::addOption("csv", "file", "Write x,y,z,H per area face");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createPolyMesh.H"

    const auto start = std::chrono::steady_clock::now();
    const faMesh areaMesh(mesh, fileName("faMeshDefinition"));
    const scalarField& curvature = areaMesh.faceCurvatures().primitiveField();
    const scalar seconds = std::chrono::duration<scalar>
    (
        std::chrono::steady_clock::now() - start
    ).count();

    const vectorField& centres = areaMesh.areaCentres().primitiveField();
    OFstream os(args.get<fileName>("csv"));
    os.precision(17);
    os  << "x,y,z,H" << nl;
    forAll(curvature, facei)
    {
        const vector& c = centres[facei];
        os  << c.x() << ',' << c.y() << ',' << c.z() << ','
            << 0.5*curvature[facei] << nl;
    }
    Info<< "faCurvature faces " << curvature.size()
        << " seconds " << setprecision(6) << seconds << nl;

    return 0;
}

// ************************************************************************* //
