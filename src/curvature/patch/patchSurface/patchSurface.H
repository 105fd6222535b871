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
    The curvatureSurface made of the faces of some patches of a polyMesh:
    OpenFOAM's PrimitivePatch of those faces (kept: its local faces, mesh
    points, edges and faceEdges are the surface's), its surfaceTopology (a
    point shared by two of the patches uses the faces of both) with the
    edge face counts and valences totalled over processors, its
    patchPointSynchroniser, the global numbering of its points
    (surfacePointNumbering: copies across processors and cyclics one
    point) and the completion of its edges on symmetry, empty and wedge
    patches (edgeCompletion).  It also owns the order of
    its faces: those of each selected patch in turn (patchStarts()).
    Built once, from surface-sized and coupled-patch-sized lists only (no
    whole-mesh edge addressing); the positions are read from the mesh at
    each use, so a moving mesh is followed.  Rebuild it after a topology
    change.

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

#include "curvatureSurface.H"
#include "patchPointSynchroniser.H"
#include "indirectPrimitivePatch.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class patchSurface Declaration
\*---------------------------------------------------------------------------*/

class patchSurface
:
    public curvatureSurface
{
    // Private Data

        const polyMesh& mesh_;

        const labelList patchIDs_;

        //- Mesh face of each face of the surface
        labelList faceLabels_;

        //- The faces as OpenFOAM's patch
        autoPtr<indirectPrimitivePatch> patch_;


    // Private Member Functions

        const patchPointSynchroniser& patchSynchroniser() const
        {
            return static_cast<const patchPointSynchroniser&>(*synchroniser_);
        }

        //- Replace the edge face counts and valences of the topology by
        //  their totals over processors, with the edges on symmetry,
        //  empty and wedge patches not open and the neighbours beyond
        //  those planes in the valence (collective)
        void totalTopologyCounts();


public:

    //- Name and debug switch (debug 1: reports whether whole-mesh edge
    //  addressing exists after building and evaluating: it must not)
    ClassName("patchSurface");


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


        //- True where a function object's 'fields' entry names patches
        //  (the positional form of #includeFunc: patchCurvature(floor))
        //  rather than output quantities, which are the given names
        static bool fieldsArePatches
        (
            const dictionary& dict,
            const wordList& quantities
        );

        //- The patches of a function object's dictionary: its entry
        //  patches, or its 'fields' in the positional form
        static labelList selectPatches
        (
            const polyBoundaryMesh& pbm,
            const dictionary& dict,
            const wordList& quantities,
            const string& owner
        );

        //- The names of these patches
        static wordList patchNames
        (
            const polyBoundaryMesh& pbm,
            const labelUList& patchIDs
        );

        //- The patches in few words: each group whose patches are all
        //  among them in place of its patches (larger groups first), the
        //  other patches by name, in the order of their first patch; the
        //  63 patches of a snapped motorBike and its floor are
        //  (lowerWall motorBikeGroup)
        static wordList compactNames
        (
            const polyBoundaryMesh& pbm,
            const labelUList& patchIDs
        );


    // Member Functions

        const polyMesh& mesh() const { return mesh_; }
        const labelList& patchIDs() const { return patchIDs_; }
        const labelList& faceLabels() const { return faceLabels_; }

        //- The faces of selected patch i are patchStarts()[i] to
        //  patchStarts()[i+1]-1
        const labelList& patchStarts() const { return faceGroupStarts_; }

        //- The names of the selected patches
        wordList patchNames() const;

        const indirectPrimitivePatch& patch() const { return *patch_; }

        //- Mesh point of each local point
        const labelList& meshPoints() const { return patch_->meshPoints(); }

        //- The current positions of the local points
        tmp<pointField> points() const;

        //- Whether the mesh no longer has the planes the surface was
        //  built with (its wedge axis moved): the surface is to be built
        //  again (collective)
        bool axisMoved() const
        {
            return completion_.axisMoved(mesh_, meshPoints());
        }

        //- Whether points matched across a cyclicAMI seam no longer
        //  coincide (a rotating zone): the surface is to be built again
        //  (collective)
        bool seamsMoved() const
        {
            return patchSynchroniser().seams().moved(mesh_, meshPoints());
        }

        //- Whether points differ from those of the last evaluation,
        //  evaluated, or there was none (first): what spares a wall that
        //  does not move its recomputation (collective: the same answer
        //  on every processor)
        static bool moved
        (
            const pointField& points,
            const pointField& evaluated,
            const bool first
        );

        //- With debug: say whether the mesh holds whole-mesh edge
        //  addressing (edges, pointEdges)
        void reportMeshAddressing() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
