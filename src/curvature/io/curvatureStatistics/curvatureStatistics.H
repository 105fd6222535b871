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
    Foam::curvatureStatistics

Description
    The minimum, maximum and mean over the included points of every nodal
    quantity that curvatureQuantity marks for statistics (the .dat columns,
    the function object's results, the summary), in that table's order: the
    one list of those quantities.  Given to curvatureConstraint::evaluate,
    its parts travel in the evaluation's own sum and maximum reductions
    (curvatureReductionSlots): no reduction of their own.  Zeros where no
    point is included.

SourceFiles
    curvatureStatistics.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureStatistics_H
#define curvatureStatistics_H

#include "curvatureReductionSlots.H"
#include "curvatureQuantity.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class curvatureStatistics Declaration
\*---------------------------------------------------------------------------*/

class curvatureStatistics
:
    public curvatureReductionSlots
{
public:

    // Public Data Types

        //- Minimum, maximum and mean of a quantity over the included points
        struct minMaxMean
        {
            scalar min = 0;
            scalar max = 0;
            scalar mean = 0;
        };


private:

    // Private Data

        //- The point quantities with statistics (curvatureQuantity::
        //  statisticsQuantities)
        curvatureQuantity::selection quantities_;

        //- Their statistics at the last evaluation
        List<minMaxMean> values_;


public:

    // Constructors

        //- Zeros, until an evaluation
        curvatureStatistics();


    //- Destructor
    virtual ~curvatureStatistics() = default;


    // Member Functions

        //- The quantities, in table order
        const curvatureQuantity::selection& quantities() const
        {
            return quantities_;
        }

        //- The statistics of quantities()[i]
        const minMaxMean& operator[](const label i) const
        {
            return values_[i];
        }

        //- The local minimum and maximum (as a maximum of -min and max)
        //  and sum of each quantity over the included points
        virtual void addLocalParts
        (
            const curvatureConstraint& constraint,
            scalarList& sums,
            scalarList& maxima
        ) const;

        //- The statistics from the reduced parts
        virtual void setReduced
        (
            const curvatureConstraint& constraint,
            const UList<scalar>& sums,
            const UList<scalar>& maxima
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
