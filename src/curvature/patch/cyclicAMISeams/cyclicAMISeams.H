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
    Foam::cyclicAMISeams

Description
    Where a surface made of patches of a polyMesh meets cyclicAMI (and
    cyclicACMI) patches: its points and edges on each such patch, matched
    with the surface's points and edges on the neighbour patch where they
    coincide after the patch's transform, so that ring sums are completed
    across the seam as across a cyclic patch.  OpenFOAM couples the
    points of a cyclic patch (globalMeshData's coupled patch, which
    patchPointSynchroniser exchanges over); an AMI pair couples face
    values only, so its seams would be open edges with one-sided
    estimates.

    A point (or edge, by its midpoint) of the seam on patch A is matched
    with the counting copy (patchPointSynchroniser) of a point on A's
    neighbour patch B whose position, transformed to A's side
    (cyclicAMIPolyPatch::transformPosition), lies within A's matchTolerance
    times the shortest of the point's edges (the edge's length).  Every
    copy of a point over processors is matched with the same partner.
    combinePartners() then combines each item's value with its partner's,
    the partner's vectors rotated to this side (forwardT): after the sums
    over processors, at both sides of the seam, so every copy of a point
    holds the same total.  The partners' values travel in one
    distribution (a mapDistribute built once), inside the exchange of the
    bundle they belong to.

    The same coupling joins the decomposed copies of a point or an edge
    (decomposedCopies: the two sides of a baffle on different processors,
    one point of the undecomposed mesh that no processor face joins; three
    or more groups where crossing baffles meet), with no transform: the
    copies are one point, and stay matched however the points move.  An
    item's value is combined with its partners' in one order on every
    copy (the groups'), so the totals agree to the bit.

    Points that find no partner (the two sides meshed differently) keep
    their open edges and one-sided estimates: one warning, when the seams
    are built, names each such patch and how many of its points.  A
    transform that varies over the patch's faces is not followed (its
    points count as unmatched).  Where the two sides move against each
    other (a rotating zone's AMI), moved() tells that a matched point no
    longer lies within its tolerance of its partner, and the owner
    (patchCurvature) builds the surface again, so its seams match the
    points that coincide then.

SourceFiles
    cyclicAMISeams.C
    cyclicAMISeamsTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef cyclicAMISeams_H
#define cyclicAMISeams_H

#include "polyMesh.H"
#include "mapDistribute.H"
#include "edgeList.H"
#include "tensorField.H"
#include "vectorField.H"
#include "vectorTensorTransform.H"
#include "decomposedCopies.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class cyclicAMISeams Declaration
\*---------------------------------------------------------------------------*/

class cyclicAMISeams
{
public:

    // Public Data Types

        //- The seam's points, or its edges
        struct seamItems
        {
            //- The surface's point (edge) of each item
            labelList local;

            //- Of each item, where its partners' values are after the
            //  distribution (one across a cyclicAMI seam, one per other
            //  group of decomposed copies; none: empty), in the order they
            //  are combined in
            labelListList partners;

            //- Of each item, where its own value comes in that order
            labelList ownRank;

            //- Of each item, the rotation of its partner's vectors to
            //  this side
            tensorField rotation;

            //- Of each item, the translation that, after the rotation,
            //  carries its partner's position to this side
            //  (cyclicAMIPolyPatch::transformPosition x -> R x + t)
            vectorField translation;

            //- Of each matched item, the distance within which it matched
            //  its partner
            scalarField tolerance;

            //- The distribution of the items' values to the items that
            //  are their partners
            autoPtr<mapDistribute> map;
        };


private:

    // Private Data

        seamItems points_;

        seamItems edges_;


    // Private Member Functions

        //- Match the items (surface points or edges) of each cyclicAMI
        //  patch with those of its neighbour patch, and each item with
        //  decomposed copies (copies) with them (collective); the
        //  unmatched counted items of the cyclicAMI patches, per patch,
        //  are added to nUnmatched
        static void match
        (
            const polyMesh& mesh,
            const labelUList& itemPatch,
            const decomposedCopies::itemCopies& copies,
            const pointField& positions,
            const scalarField& tolerances,
            const boolList& counted,
            seamItems& items,
            labelList& nUnmatched
        );


        //- Combine the value of each item of items(edges) with its
        //  partner's, transformOfItem(i, value) carrying the partner's
        //  value to item i's side first (collective)
        template<class Type, class CombineOp, class ItemTransform>
        void combineWithPartners
        (
            const bool edges,
            List<Type>& itemValues,
            const CombineOp& cop,
            const ItemTransform& transformOfItem
        ) const;


public:

    // Constructors

        //- None
        cyclicAMISeams() = default;

        //- The seams of the surface whose local points are meshPoints and
        //  whose edges (over local points) are edges: pointPatch is the
        //  cyclicAMI patch of each point (-1: none; the same on every
        //  copy), counted and countedEdges the copies that count them
        //  over processors, pointCopies and edgeCopies the decomposed
        //  copies of the items (decomposedCopies::partners).  Warns once
        //  about points of cyclicAMI patches
        //  without a partner (collective).
        cyclicAMISeams
        (
            const polyMesh& mesh,
            const labelList& meshPoints,
            const edgeList& edges,
            const labelList& pointPatch,
            const boolList& counted,
            const boolList& countedEdges,
            const decomposedCopies::itemCopies& pointCopies,
            const decomposedCopies::itemCopies& edgeCopies
        );


    // Member Functions

        //- The seam's points or edges
        const seamItems& items(const bool edges) const
        {
            return edges ? edges_ : points_;
        }

        //- Whether any processor has a matched seam item (of this kind)
        bool empty(const bool edges) const
        {
            return !items(edges).map;
        }

        //- Whether a matched point no longer coincides with its partner
        //  at the mesh's current positions (a zone of the mesh turned
        //  against the other, as a rotor's AMI): the matches are to be
        //  made again (collective)
        bool moved(const polyMesh& mesh, const labelList& meshPoints) const;

        //- Combine the value of each item (itemValues, one per item of
        //  items(edges)) with its partner's, that transformed by top
        //  (top(R, value) rotates a value's vectors) first (collective)
        template<class Type, class CombineOp, class TransformOp>
        void combinePartners
        (
            const bool edges,
            List<Type>& itemValues,
            const CombineOp& cop,
            const TransformOp& top
        ) const;

        //- Combine the value of each point of the seams (one per item of
        //  items(false)) with its partner's, carried to this side by
        //  transformOp(vectorTensorTransform, true, List<Type>&) first, as
        //  globalMeshData::syncData transforms positions (collective)
        template<class Type, class CombineOp, class TransformOp>
        void combineTransformedPartners
        (
            List<Type>& itemValues,
            const CombineOp& cop,
            const TransformOp& transformOp
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "cyclicAMISeamsTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
