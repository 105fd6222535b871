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
    Foam::curvatureAggregates::integral

Description
    The surface integral of the face total curvature over the included
    faces of all processors:
    \f[
        C = \sum_f S_f \kappa_f \approx \int (k_1^2 + k_2^2)\, dA
    \f]
    what pyGeo's curvature constraint (used with MDOLab's and DAFoam's
    optimisers) imposes on a structured surface: the bending energy of the
    surface (4 int H^2 dA - 2 int K dA, with Gauss-Bonnet fixing the second
    part of a closed surface), in units of kappa times area.  It bounds no
    maximum (a sharp bend of small area costs little), so a physical bound
    (minRadius, maxTotalCurvature) takes its scaling by C/M (biasCorrection
    maxRatio in the curvature objective).

Usage
    \verbatim
    aggregate   integral;
    \endverbatim

SourceFiles
    integral.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureAggregates_integral_H
#define curvatureAggregates_integral_H

#include "curvatureAggregate.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureAggregates
{

/*---------------------------------------------------------------------------*\
                          Class integral Declaration
\*---------------------------------------------------------------------------*/

class integral
:
    public curvatureAggregate
{
public:

    //- Runtime type information
    TypeName("integral");


    // Constructors

        explicit integral(const dictionary& dict);


    //- Destructor
    virtual ~integral() = default;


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
