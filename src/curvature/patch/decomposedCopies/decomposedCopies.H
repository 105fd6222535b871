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
    of them) fall into groups, each the copies the mesh couples (two for
    a baffle, more where crossing baffles meet); each copy is given the
    counting copies of the other groups as its partners, in the groups'
    order, and the rank of its own group in it: cyclicAMISeams combines
    the groups' sums in that order, so every copy holds the same total to
    the bit.  The copies meet on the processor the key hashes to: one
    exchange there and one back, whatever the decomposition.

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

    //- The copies of each item elsewhere
    struct itemCopies
    {
        //- Of each item, the processor and index there of the counting
        //  copy of each other group of copies of its key, in the groups'
        //  order (empty: none)
        List<labelPairList> partners;

        //- Of each item, the rank of its own group in that order
        labelList ownRank;
    };

    //- What every processor sent this one, from toEach (the list for each
    //  processor, this one's too) (collective)
    template<class Type>
    static List<List<Type>> exchanged(const UList<DynamicList<Type>>& toEach);

    //- The undecomposed mesh point of each mesh point (pointProcAddressing,
    //  read once and kept by the mesh); empty on every processor unless
    //  each has it, of its points' size (collective)
    static labelList undecomposedPoints(const polyMesh& mesh);

    //- The copies of each item (keyed by its undecomposed identity; a
    //  negative first component: no key) in other groups: group is the
    //  same on the copies the mesh couples, and unique to them (the
    //  groups' order is that of these numbers); counted, the copy that
    //  counts its group (collective)
    static itemCopies partners
    (
        const List<labelPair>& keys,
        const labelUList& groups,
        const boolList& counted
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
