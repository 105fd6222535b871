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
    Foam::edgeCompletion

Description
    Where the edge of a surface made of patches of a polyMesh lies on a
    patch that does not end the wall but stands for more of it.  Built once
    per topology (by patchSurface); the serial surface files have
    none (the default constructor).

    Each open edge of the surface lies on exactly one other boundary patch
    (the other boundary face at that mesh edge); its type decides:
    \table
        Patch type              | The surface there is       | Point flag
        symmetryPlane, symmetry | half of its mirror image   | symmetry
        empty                   | an extruded curve (2D)     | section2D
        wedge                   | a surface of revolution    | axisymmetric
        cyclic                  | continued on the other side | -
        cyclicAMI, cyclicACMI   | continued where the sides' points coincide | -
        anything else           | ended: a real boundary     | boundary
    \endtable
    Edges on symmetry, empty and wedge patches are not open: their points
    are not boundary points.  Cyclic patches need nothing here: syncTools
    already couples their points and edges (translations and rotations);
    the points of cyclicAMI seams are coupled by patchPointSynchroniser
    (cyclicAMISeams) where they coincide after the transform.

    Mirror: at a point on a symmetry plane of unit normal m (the plane's
    normal, or for a curved symmetry patch the normal of its faces at the
    point) the rest of the ring is the mirror image of the ring, so every
    point sum completes as a scalar s -> 2 s and a vector
    v -> v + (I - 2 m m) v.  Linear and symmetric: its own adjoint.  A point
    on two symmetry planes takes both in turn, which is exact for
    perpendicular planes (a quarter model).  Where no processor holding the
    point has a face of a curved symmetry patch at it, its normal is
    unknown: the point is not mirrored and its edges there stay open.

    Sections: the section edges (on empty and wedge patches) carry the
    section curve's curvature (curvatureKernels::sectionCurvature); the
    normal of a point lies in every symmetry, empty and wedge plane through
    it, which sections() keeps with the wedge rotations (sectionPlanes).  A
    wedge point gets the revolution curvature about the axis of the mesh's
    wedge patches (the line where two of their planes meet).

    Up to two such patches per point are kept (a point on three is rare).

SourceFiles
    edgeCompletion.C

\*---------------------------------------------------------------------------*/

#ifndef patchEdges_H
#define patchEdges_H

#include "polyMesh.H"
#include "patchPointSynchroniser.H"
#include "edgeList.H"
#include "vectorList.H"
#include "sectionPlanes.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class edgeCompletion Declaration
\*---------------------------------------------------------------------------*/

class edgeCompletion
{
    // Private Data

        //- Each point's kind and planes, the wedge rotations and axis
        sectionPlanes sections_;

        //- Mirror planes: a point and the unit normal of one of its planes
        labelList mirrorPoints_;
        vectorField mirrorNormals_;

        //- Surface edges on empty and wedge patches, oriented as their
        //  face runs along them (consistently along a section curve)
        edgeList sectionEdges_;

        //- Surface edges that are not open (mirror and section edges)
        labelList closedEdges_;

        //- Whether any processor's surface may have section edges (the
        //  mesh has an empty or a wedge patch that completes it): the
        //  same on every processor, so that every processor's ring-sum
        //  bundle holds the same fields
        bool hasSections_;

        //- The wedge axis from the planes' faces that have no point of the
        //  wall (zero: none), which axisMoved compares with the mesh's
        vector wallFreeAxis_;
        point wallFreeAxisPoint_;


public:

    // Constructors

        //- None: a surface without such edges
        edgeCompletion();

        //- From its parts, without a mesh (the kernel tests): each point's
        //  kind (curvatureFlags bits) and plane normals, the rotations of
        //  wedge points (or none), the mirror planes, the wedge axis (a
        //  zero direction: none)
        edgeCompletion
        (
            const labelList& kinds,
            const List<vectorList>& planes,
            const tensorField& rotations,
            const labelList& mirrorPoints,
            const vectorField& mirrorNormals,
            const vector& axis,
            const point& axisPoint
        );

        //- The surface of the patches patchIDs of the synchroniser's mesh,
        //  whose local points are the synchroniser's meshPoints and whose
        //  faces and edges (local points) are faces and edges, the
        //  synchroniser's edges set (collective).  Only surface-sized
        //  and coupled-patch-sized lists are built.
        edgeCompletion
        (
            const patchPointSynchroniser& synchroniser,
            const labelUList& patchIDs,
            const faceList& faces,
            const edgeList& edges
        );


    // Member Functions

        //- The curvatureFlags bits of a point (symmetry, section2D,
        //  axisymmetric)
        label kind(const label pointi) const
        {
            return sections_.kind(pointi);
        }

        //- The planes of the points, which turn a node normal into a
        //  section normal, and the wedge axis
        const sectionPlanes& sections() const { return sections_; }

        //- The points on symmetry planes, a point once per plane, and
        //  the unit normal of each one's plane
        const labelList& mirrorPoints() const { return mirrorPoints_; }
        const vectorField& mirrorNormals() const { return mirrorNormals_; }
        const edgeList& sectionEdges() const { return sectionEdges_; }
        const labelList& closedEdges() const { return closedEdges_; }

        //- False where no processor has a section edge: the section sums
        //  are then neither made nor exchanged
        bool hasSections() const { return hasSections_; }

        //- Whether the mesh's wedge axis is no longer the one the surface
        //  was built with (a mesh moved as a whole across it): its points'
        //  revolution curvature would be about the old one.  Both from the
        //  wedge faces without a point of the wall (its mesh points), so
        //  that the wall's own motion does not count (collective)
        bool axisMoved
        (
            const polyMesh& mesh,
            const labelUList& wallPoints
        ) const;

        //- Complete point sums by the mirror images of the rings
        void mirror(scalarField& values) const;
        void mirror(vectorField& values) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
