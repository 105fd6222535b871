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
    Foam::curvatureReductionSlots

Description
    What a caller of curvatureConstraint::evaluate adds to the evaluation's
    reductions over processors (the output statistics of the io layer,
    curvatureStatistics), so that its parts travel in the same bundled sum
    and maximum reductions as the constraint's own, with no reduction of
    their own.  The constraint calls addLocalParts() once the inclusion is
    decided and setReduced() at the end of the evaluation's reductions.

\*---------------------------------------------------------------------------*/

#ifndef curvatureReductionSlots_H
#define curvatureReductionSlots_H

#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class curvatureConstraint;

/*---------------------------------------------------------------------------*\
                   Class curvatureReductionSlots Declaration
\*---------------------------------------------------------------------------*/

class curvatureReductionSlots
{
public:

    //- Destructor
    virtual ~curvatureReductionSlots() = default;


    // Member Functions

        //- Append this processor's parts to the sums and the maxima to be
        //  reduced, from the constraint's point fields and inclusion
        virtual void addLocalParts
        (
            const curvatureConstraint& constraint,
            scalarList& sums,
            scalarList& maxima
        ) const = 0;

        //- The same parts reduced over all processors: the sums and
        //  maxima from the first of those addLocalParts appended on
        virtual void setReduced
        (
            const curvatureConstraint& constraint,
            const UList<scalar>& sums,
            const UList<scalar>& maxima
        ) = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
