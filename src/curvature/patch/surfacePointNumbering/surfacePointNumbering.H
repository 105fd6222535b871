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
    Foam::surfacePointNumbering

Description
    One global number for each point of a surface, whatever the
    decomposition: the copies of a point (on processors sharing it, on the
    two sides of a cyclic) have the same number.  The copy that counts the
    point (pointSynchroniser::counted()) owns it and numbers it by
    OpenFOAM's globalIndex over the owned points of all processors; the
    other copies learn the number in one exchange over the coupled patch
    (patchPointSynchroniser::combineTransformedCopies), with the frame
    of their owner: a copy across a cyclic sees the owner's coordinates
    through the cyclic's transform, x_copy = R x_owner + t, composed along
    the couplings from OpenFOAM's globalTransforms.

    It also carries per-point lists to the owners and values of owned
    points to whoever asks (PstreamBuffers, a self-send in serial): the
    link of a point (its fans) and the rings of the k-ring neighbourhoods
    (surfaceNeighbourhoods) are assembled there.

    A surface file is serial: every point its own owner, numbered as it
    is, in the frame it is in.

SourceFiles
    surfacePointNumbering.C
    surfacePointNumberingTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef surfacePointNumbering_H
#define surfacePointNumbering_H

#include "globalIndex.H"
#include "tensorField.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class patchPointSynchroniser;

/*---------------------------------------------------------------------------*\
                    Class surfacePointNumbering Declaration
\*---------------------------------------------------------------------------*/

class surfacePointNumbering
{
    // Private Data

        //- Offsets of the owned points of each processor
        globalIndex owned_;

        //- Global number of each local point
        labelList globalIds_;

        //- Local point of each owned point (in the order of owned_)
        labelList ownedPoints_;

        //- True for the local points that may have copies elsewhere (on
        //  the coupled patch or a cyclicAMI seam; empty: none)
        boolList shared_;

        //- True for the local points whose owner's frame is not theirs
        boolList transformed_;

        //- x_copy = R x_owner + t at the transformed points (empty if
        //  none is)
        tensorField rotations_;
        vectorField translations_;


public:

    // Constructors

        //- Serial: points 0 .. nPoints-1, each its own owner
        explicit surfacePointNumbering(const label nPoints);

        //- The points of the synchroniser's surface (collective)
        explicit surfacePointNumbering
        (
            const patchPointSynchroniser& synchroniser
        );


    // Member Functions

        label nPoints() const { return globalIds_.size(); }

        //- The global number of each local point
        const labelList& globalIds() const { return globalIds_; }

        //- The numbering of the owned points over processors
        const globalIndex& ownedIndex() const { return owned_; }

        //- The local point of each owned point
        const labelList& ownedPoints() const { return ownedPoints_; }

        //- True where the point may have copies on other processors or
        //  across a cyclic
        bool shared(const label pointi) const
        {
            return !shared_.empty() && shared_[pointi];
        }

        //- True where the owner's frame is not the local point's
        bool transformed(const label pointi) const
        {
            return !transformed_.empty() && transformed_[pointi];
        }

        //- The rotation and translation from the owner's frame to a
        //  transformed point's
        const tensor& rotation(const label pointi) const
        {
            return rotations_[pointi];
        }
        const vector& translation(const label pointi) const
        {
            return translations_[pointi];
        }


    // Exchanges (collective)

        //- Each owner gets the lists of all copies of its points,
        //  appended: the result has an entry per owned point
        template<class Type>
        List<List<Type>> gatherAtOwners
        (
            const UList<List<Type>>& pointItems
        ) const;

        //- The values of the given global points, from the owners'
        //  values of their owned points
        template<class Type>
        List<Type> fetchFromOwners
        (
            const labelUList& globalIds,
            const UList<Type>& ownedValues
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "surfacePointNumberingTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
