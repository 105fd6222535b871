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
    Foam::curvatureAggregates::KS

Description
    The Kreisselmeier-Steinhauser aggregate of the face total curvature,
    in its area-weighted form (the smooth maximum of stress-constrained
    topology optimisation, weighted so that it does not depend on the
    mesh), over the included faces of all processors:
    \f[
        C = \frac{1}{\rho} \ln\Big(\frac{\sum_f S_f e^{\rho \kappa_f}}
            {\sum_f S_f}\Big)
          = M + \frac{1}{\rho} \ln\Big(\frac{\sum_f S_f
            e^{\rho (\kappa_f - M)}}{\sum_f S_f}\Big)
    \f]
    (evaluated in the second form, M = max kappa_f, which cannot overflow).
    It converges to 1/rho ln(1/A int exp(rho kappa) dA) under refinement.
    The unweighted KS, 1/rho ln sum_f exp(rho kappa_f), exceeds the maximum
    by up to ln(N)/rho and so grows with the number of faces N; the
    weighted one never exceeds M and falls short of it by at most
    ln(1/phi)/rho, phi the area fraction where kappa_f is within
    1/rho of M.  rho has the units of 1/kappa (kappa in 1/m^2: rho in m^2):
    with rho = 20/kappa_max, C falls short of a peak that covers a
    twentieth of the surface by at most ln(20)/20 = 0.15 kappa_max.

Usage
    \verbatim
    aggregate   KS;
    rho         20;     // [1/kappa]
    \endverbatim

    \table
        Property | Description                          | Required | Default
        rho      | sharpness, > 0, in units of 1/kappa  | yes |
    \endtable

SourceFiles
    KS.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureAggregates_KS_H
#define curvatureAggregates_KS_H

#include "curvatureAggregate.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureAggregates
{

/*---------------------------------------------------------------------------*\
                             Class KS Declaration
\*---------------------------------------------------------------------------*/

class KS
:
    public curvatureAggregate
{
    // Private Data

        scalar rho_;


public:

    //- Runtime type information
    TypeName("KS");


    // Constructors

        explicit KS(const dictionary& dict);


    //- Destructor
    virtual ~KS() = default;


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
