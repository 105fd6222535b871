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
    Foam::curvatureAggregates::faces

Description
    The thesis's aggregate: the p-norm (eqs. 5.14, 6.2) of the
    area-normalised face total curvature (eq. 6.1)
    \f[
        C = \Big(\sum_f \big(\kappa_f S_f / \textstyle\sum_g S_g\big)^p
            \Big)^{1/p}
    \f]
    over the included faces, the normalising sum over all faces of the
    surface.  It depends on the mesh: for a fixed shape C scales with the
    number of faces as N^(1/p - 1) (a unit icosphere: 0.0431, 0.0171,
    0.00678, 0.00269 at levels 2 to 5), so a bound holds for one mesh only.
    Kept under its name to reproduce the thesis.

Usage
    \verbatim
    aggregate   faces;
    p           3;
    \endverbatim

SourceFiles
    faces.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureAggregates_faces_H
#define curvatureAggregates_faces_H

#include "curvatureAggregate.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureAggregates
{

/*---------------------------------------------------------------------------*\
                            Class faces Declaration
\*---------------------------------------------------------------------------*/

class faces
:
    public curvatureAggregate
{
    // Private Data

        scalar p_;


public:

    //- Runtime type information
    TypeName("faces");


    // Constructors

        explicit faces(const dictionary& dict);


    //- Destructor
    virtual ~faces() = default;


    // Member Functions

        virtual string description() const;

        virtual bool overPoints() const { return false; }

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
