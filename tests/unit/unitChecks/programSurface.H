/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    The surface a test or benchmark program runs on, from its options: a
    surface file (-surface file, serial: a curvatureSurface) or the patches
    of the case (-patches '(names)', default the wall patches: a
    patchSurface, serial or parallel).  Header only.

\*---------------------------------------------------------------------------*/

#ifndef programSurface_H
#define programSurface_H

#include "argList.H"
#include "Time.H"
#include "polyMesh.H"
#include "patchSurface.H"
#include "MeshedSurfaces.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class programSurface
{
    autoPtr<Time> runTime_;
    autoPtr<polyMesh> mesh_;
    autoPtr<meshedSurface> file_;
    labelList patchIDs_;

public:

    //- The options -surface and -patches
    static void addOptions()
    {
        argList::addOption("surface", "file", "A surface file (serial)");
        argList::addOption
        (
            "patches", "list", "The case's patches (default: the wall patches)"
        );
    }

    //- Read the surface file or the case's mesh
    explicit programSurface(const argList& args)
    {
        if (args.found("surface"))
        {
            file_.reset(new meshedSurface(args.get<fileName>("surface")));
            return;
        }
        runTime_.reset(new Time(Time::controlDictName, args));
        mesh_.reset
        (
            new polyMesh
            (
                IOobject
                (
                    polyMesh::defaultRegion,
                    runTime_->timeName(),
                    *runTime_,
                    IOobject::MUST_READ
                )
            )
        );
        dictionary dict;
        if (args.found("patches"))
        {
            dict.add("patches", args.get<wordRes>("patches"));
        }
        patchIDs_ = patchSurface::selectPatches
        (
            mesh_->boundaryMesh(), dict, "patches", args.executable()
        );
    }

    //- The mesh of the case (none for a surface file)
    const polyMesh* mesh() const { return mesh_.get(); }

    //- True for a surface file, whose normals point into the fluid
    bool isFile() const { return file_.valid(); }

    //- A new surface (collective for patches)
    autoPtr<curvatureSurface> build() const
    {
        if (file_.valid())
        {
            return autoPtr<curvatureSurface>
            (
                new curvatureSurface(file_->surfFaces(), file_->points().size())
            );
        }
        return autoPtr<curvatureSurface>(new patchSurface(*mesh_, patchIDs_));
    }

    //- The current positions of the surface's points
    tmp<pointField> points(const curvatureSurface& surface) const
    {
        if (file_.valid())
        {
            return tmp<pointField>::New(file_->points());
        }
        return dynamic_cast<const patchSurface&>(surface).points();
    }
};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
