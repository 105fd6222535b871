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
    Foam::curvatureAggregates::mean

Description
    The area-weighted L^p mean of the face total curvature, over the
    included faces of all processors (the default aggregate):
    \f[
        C = \Big(\frac{\sum_f S_f \kappa_f^p}{\sum_f S_f}\Big)^{1/p}
    \f]
    a quadrature of the continuous (1/A int kappa^p dA)^(1/p): the same
    number for a shape on any mesh that resolves it, in units of kappa.

    It stands for the maximum M = max_f kappa_f as p grows, and never
    exceeds it: C <= M, with equality only for a uniform kappa.  Where
    kappa reaches M on an area fraction phi only, C >= phi^(1/p) M; a
    profile falling linearly from M to 0 over the surface gives
    C = M (p + 1)^(-1/p) (0.63 M for p = 3, 0.81 M for p = 8).  A bound on
    the maximum is therefore not a bound on C: the curvature objective
    scales it by C/M of the design being evaluated (biasCorrection
    maxRatio, as stress-constrained topology optimisation does).

Usage
    \verbatim
    aggregate   mean;
    p           3;
    \endverbatim

SourceFiles
    mean.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureAggregates_mean_H
#define curvatureAggregates_mean_H

#include "curvatureAggregate.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureAggregates
{

/*---------------------------------------------------------------------------*\
                            Class mean Declaration
\*---------------------------------------------------------------------------*/

class mean
:
    public curvatureAggregate
{
protected:

    // Protected Data

        scalar p_;


    // Protected Member Functions

        //- The samples it runs over
        const samples& over(const samples& faces, const samples& points) const
        {
            return overPoints() ? points : faces;
        }


public:

    //- Runtime type information
    TypeName("mean");


    // Constructors

        explicit mean(const dictionary& dict);


    //- Destructor
    virtual ~mean() = default;


    // Member Functions

        virtual string description() const;

        virtual bool overPoints() const { return false; }

        virtual bool inCurvatureUnits() const { return true; }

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
