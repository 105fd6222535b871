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
    Foam::decomposedCopies

Description
    The copies of one point (or edge) of the undecomposed mesh that no
    coupled face joins: the two sides of a baffle (createBaffles,
    snappyHexMesh's faceZone baffles) whose cells lie on different
    processors share their points in serial, but a processor's copy of
    such a point is coupled to the other's (globalMeshData) only where a
    processor face holds it, at the baffle's rim.  Along the rest of the
    baffle each side would be a surface of its own in parallel: another
    number of points, ring sums without the other side, an edge of four
    faces seen as two creases, and other values than in serial.

    Which copies are one point comes from decomposePar's
    pointProcAddressing (the undecomposed point of each processor point,
    in the mesh's faces instance): the identity of the undecomposed mesh,
    not of positions (a split baffle, whose two sides have points of their
    own in serial too, keeps them apart).  Where a processor lacks the
    file, or its size is not the mesh's (a mesh made or changed in
    parallel), no copy is found, and such a baffle stays two surfaces.

    The copies of a key (a point's undecomposed index, or an edge's pair
    of them) fall into groups, each the copies the mesh couples; each copy
    of one group is given the counting copy of the other group as its
    partner (cyclicAMISeams combines the two groups' sums).  A key whose
    copies fall into more than two groups (a point where three or more
    sides meet, each on processors of its own) is not matched and counted.
    The copies meet on the processor the key hashes to: one exchange
    there and one back, whatever the decomposition.

SourceFiles
    decomposedCopies.C
    decomposedCopiesTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef decomposedCopies_H
#define decomposedCopies_H

#include "polyMesh.H"
#include "labelPair.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class decomposedCopies Declaration
\*---------------------------------------------------------------------------*/

class decomposedCopies
{
public:

    //- What every processor sent this one, from toEach (the list for each
    //  processor, this one's too) (collective)
    template<class Type>
    static List<List<Type>> exchanged(const UList<DynamicList<Type>>& toEach);

    //- The undecomposed mesh point of each mesh point (pointProcAddressing,
    //  read once and kept by the mesh); empty on every processor unless
    //  each has it, of its points' size (collective)
    static labelList undecomposedPoints(const polyMesh& mesh);

    //- Of each item (keyed by its undecomposed identity; a negative first
    //  component: no key), the processor and the index there of the
    //  counting copy of the other group of copies of its key ((-1, -1):
    //  none).  group: the same on the copies the mesh couples, and unique
    //  to them; counted: the copy that counts its group.  nConflicts is
    //  set to the number of keys, over processors, whose copies fall into
    //  more than two groups (collective)
    static List<labelPair> partners
    (
        const List<labelPair>& keys,
        const labelUList& groups,
        const boolList& counted,
        label& nConflicts
    );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "decomposedCopiesTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
