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
    Foam::curvatureAggregates::points

Description
    The thesis's aggregate over points: the p-norm (eq. 5.14) of the nodal
    total curvature of the included points, each point once over
    processors:
    \f[
        C = \Big(\sum_M \kappa_M^p\Big)^{1/p}
    \f]
    It depends on the mesh: for a fixed shape C grows with the number of
    points as N^(1/p) (a unit icosphere: 10.90, 17.25, 27.37 at levels 2
    to 4).  Kept under its name to reproduce the thesis.

Usage
    \verbatim
    aggregate   points;
    p           3;
    \endverbatim

SourceFiles
    points.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureAggregates_points_H
#define curvatureAggregates_points_H

#include "curvatureAggregate.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureAggregates
{

/*---------------------------------------------------------------------------*\
                           Class points Declaration
\*---------------------------------------------------------------------------*/

class points
:
    public curvatureAggregate
{
    // Private Data

        scalar p_;


public:

    //- Runtime type information
    TypeName("points");


    // Constructors

        explicit points(const dictionary& dict);


    //- Destructor
    virtual ~points() = default;


    // Member Functions

        virtual string description() const;

        virtual bool overPoints() const { return true; }

        virtual bool inCurvatureUnits() const { return false; }

        virtual void localMaxima
        (
            const samples& faces,
            const samples& points,
            DynamicList<scalar>& maxima
        ) const;

        virtual void localSums
        (
            const samples& faces,
            const samples& points,
            const scalarUList& maxima,
            DynamicList<scalar>& sums
        ) const;

        virtual scalar value
        (
            const scalarUList& maxima,
            const scalarUList& sums
        ) const;

        virtual void gradient
        (
            const samples& faces,
            const samples& points,
            const scalarUList& maxima,
            const scalarUList& sums,
            const scalar value,
            const pointSynchroniser& synchroniser,
            adjoints& result
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace curvatureAggregates
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
