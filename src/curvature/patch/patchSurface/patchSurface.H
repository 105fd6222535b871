/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

Class
    Foam::patchSurface

Description
    The surface made of the faces of some patches of a polyMesh, as
    curvatureConstraint takes it: its surfaceTopology (a point shared by two
    of the patches uses the faces of both) and its patchPointSynchroniser,
    with the processor sharing of edges and points already completed.
    Built once; the positions are read from the mesh at each use, so a
    moving mesh is followed.  Rebuild it after a topology change.

    selectPatches() is the one patch selection of every caller (the
    patchCurvature function object, the adjoint objective): names, regular
    expressions and groups; without the entry every wall patch; processor
    patches never; an empty selection, a name that matches nothing or
    patches without a face are a FatalIOError listing the valid choices.

Usage
    \verbatim
    patches         (lower upper);
    \endverbatim

    \table
        Property | Description                              | Required | Default
        patches  | patch names, regular expressions, groups | no | all wall patches
    \endtable

SourceFiles
    patchSurface.C

\*---------------------------------------------------------------------------*/

#ifndef patchSurface_H
#define patchSurface_H

#include "surfaceTopology.H"
#include "patchPointSynchroniser.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class patchSurface Declaration
\*---------------------------------------------------------------------------*/

class patchSurface
{
    // Private Data

        const polyMesh& mesh_;

        const labelList patchIDs_;

        //- Mesh face of each face of the surface
        labelList faceLabels_;

        autoPtr<surfaceTopology> topology_;

        autoPtr<patchPointSynchroniser> synchroniser_;


public:

    // Constructors

        //- The surface of the given (non-processor) patches
        patchSurface
        (
            const polyMesh& mesh,
            const labelList& patchIDs,
            const surfaceTopology::polygonTreatment polygons
              = surfaceTopology::defaultPolygons
        );


    // Static Member Functions

        //- The patches selected by the entry keyword of dict (all wall
        //  patches without it).  owner names the caller in the messages
        //  ("patchCurvature curvature"); note is added to the message of
        //  a name that matches nothing.
        static labelList selectPatches
        (
            const polyBoundaryMesh& pbm,
            const dictionary& dict,
            const word& keyword,
            const string& owner,
            const string& note = string::null
        );


    // Member Functions

        const labelList& patchIDs() const { return patchIDs_; }
        const labelList& faceLabels() const { return faceLabels_; }
        const surfaceTopology& topology() const { return *topology_; }

        const patchPointSynchroniser& synchroniser() const
        {
            return *synchroniser_;
        }

        //- Mesh point of each local point
        const labelList& meshPoints() const
        {
            return synchroniser_->meshPoints();
        }

        //- The current positions of the local points
        tmp<pointField> points() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
