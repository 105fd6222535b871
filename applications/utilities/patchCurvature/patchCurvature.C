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
    patchCurvature

Group
    grpPostProcessingUtilities

Description
    Discrete curvature of wall patches and the p-norm constraint value, at
    the times selected by the usual time options, in serial or parallel.
    It runs the patchCurvature function object
    (Foam::functionObjects::patchCurvature) at each time, an instance named
    patchCurvature or by -result: its fields (patchCurvature:H,
    patchCurvature:pointH, ...; with -result NAME, NAME:H, ...) are written
    into the time directories and its rows to
    postProcessing/\<name\>/\<time\>/patchCurvature.dat.  A run's
    #includeFunc patchCurvature is named patchCurvature too: where its
    fields were written by another configuration (other patches, scheme,
    ...), one warning says so before they are replaced; -result keeps
    both.

    A time whose mesh has another topology (a new polyMesh in the time
    directory) rebuilds the patch addressing, and the rows go on in the same
    file; moved points are read and used at every time.

Usage
    \b patchCurvature [OPTION]

    Options:
      - \par -patches \<list\>
        Patches: names, regular expressions, groups, e.g. '(wall ".*Body")',
        default all wall patches

      - \par -scheme, -p, -aggregate, -polygons, -excludeBoundary, -fields
        The options every libcurvature utility shares (curvatureOptions.H);
        -fields selects the fields (curvatureQuantity.H)

      - \par -result \<name\>
        The name of the instance: the first part of the field names (the
        function object's entry result) and the folder of its rows in
        postProcessing, default patchCurvature

      - \par -noWriteFields
        Do not write the fields

      - \par -writeVtk
        Also write the surface with fields as VTK polydata

      - \par -time, -latestTime, -noZero, -region, -parallel
        As for every OpenFOAM utility

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "timeSelector.H"
#include "patchCurvature.H"
#include "curvatureOptions.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Curvature of wall patches and the p-norm constraint value,"
        " by the patchCurvature function object"
    );
    argList::noFunctionObjects();
    timeSelector::addOptions();
    #include "addRegionOption.H"

    argList::addOption
    (
        "patches",
        "list",
        "Patches (names, regular expressions, groups),"
        " e.g. '(wall \".*Body\")'"
        " (default all wall patches)"
    );
    curvatureOptions::addOptions();
    argList::addOption
    (
        "result",
        "name",
        "The instance's name: fields <name>:H, ..., rows in"
        " postProcessing/<name> (with -region: postProcessing/<region>/<name>;"
        " default patchCurvature)"
    );
    argList::addBoolOption("noWriteFields", "Do not write the fields");
    argList::addBoolOption
    (
        "writeVtk",
        "Also write the surface with fields (.vtp)"
    );

    #include "setRootCase.H"
    #include "createTime.H"

    instantList timeDirs = timeSelector::select0(runTime, args);

    #include "createNamedMesh.H"

    // The options as the function object's dictionary, so that bad values
    // get the same checks and messages as in a controlDict
    dictionary dict;
    dict.name() = "patchCurvature-options";
    dict.add("type", functionObjects::patchCurvature::typeName);
    if (args.found("patches"))
    {
        dict.add("patches", args.getList<wordRe>("patches"));
    }
    curvatureOptions::addEntries(args, dict);
    dict.add("writeFields", Switch(!args.found("noWriteFields")));
    dict.add("writeVtk", Switch(args.found("writeVtk")));
    if (regionName != polyMesh::defaultRegion)
    {
        dict.add("region", regionName);
    }

    const word result
    (
        args.getOrDefault<word>
        (
            "result", functionObjects::patchCurvature::typeName
        )
    );

    autoPtr<functionObjects::patchCurvature> curvature;

    forAll(timeDirs, timei)
    {
        runTime.setTime(timeDirs[timei], timei);

        Info<< "Time = " << runTime.timeName() << endl;

        const polyMesh::readUpdateState state = mesh.readUpdate();

        if (!curvature)
        {
            curvature.reset
            (
                new functionObjects::patchCurvature(result, runTime, dict)
            );
        }
        else if
        (
            state == polyMesh::TOPO_CHANGE
         || state == polyMesh::TOPO_PATCH_CHANGE
        )
        {
            // The same .dat file goes on
            curvature->topologyChanged();
        }

        curvature->execute();
        curvature->write();

        Info<< endl;
    }

    Info<< "End\n" << endl;

    return 0;
}

// ************************************************************************* //
