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
    Foam::curvatureAggregate

Description
    Abstract base of the aggregates: the single constraint value C of the
    total curvature kappa = k1^2 + k2^2 of a surface, and its exact
    derivatives with respect to what it reads.  Selected by the entry
    'aggregate':

    \table
        Name      | Value                                   | Mesh-independent
        mean      | (sum_f S_f kappa_f^p / sum_f S_f)^(1/p), the area-weighted L^p mean over faces | yes
        pointMean | (sum_M A_M kappa_M^p / sum_M A_M)^(1/p) over points, vertex areas | yes
        integral  | sum_f S_f kappa_f, the surface integral | yes
        KS        | 1/rho ln(sum_f S_f exp(rho kappa_f) / sum_f S_f), area-weighted Kreisselmeier-Steinhauser | yes
        faces     | (sum_f (kappa_f S_f/sum S)^p)^(1/p), the thesis (eqs. 6.1, 6.2) | no
        points    | (sum_M kappa_M^p)^(1/p), the thesis's over points (eq. 5.14) | no
    \endtable

    The mesh-independent ones converge under refinement to the
    corresponding functional of the continuous kappa: the L^p mean
    (1/A int kappa^p dA)^(1/p), int kappa dA, 1/rho ln(1/A int exp(rho
    kappa) dA).  The thesis's scale with the number of faces (4^(-2/3) per
    icosphere level over faces, 4^(1/3) over points), and stay selectable
    by name with their numbers unchanged.

    What an aggregate reads are plain arrays: of the local faces their
    total curvature (the mean over each face's included points, section
    6.2), area and whether they enter; of the local points their total
    curvature, vertex area A_M and whether they enter (a point shared by
    processors on its counting copy only).  The value takes two
    reductions over processors, which the caller batches with its own
    (curvatureConstraint::aggregate): localMaxima(), reduced by their
    maximum, then localSums() given those maxima, reduced by their sum,
    then value() of both; evaluate() does the same for a caller with no
    reductions of its own.  So any decomposition gives the serial value.
    gradient() returns dC/d of each of the four arrays from the same
    reduced maxima and sums, and the caller takes them back to the points
    (faceInterpolation, the estimator's reverse sweep).

Usage
    \verbatim
    aggregate   mean;   // mean pointMean integral KS faces points
    p           3;      // exponent of mean, pointMean, faces, points
    rho         20;     // KS only
    \endverbatim

SourceFiles
    curvatureAggregate.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureAggregate_H
#define curvatureAggregate_H

#include "scalarField.H"
#include "boolList.H"
#include "DynamicList.H"
#include "pointSynchroniser.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class curvatureAggregate Declaration
\*---------------------------------------------------------------------------*/

class curvatureAggregate
{
public:

    // Public Data Types

        //- The local faces or points an aggregate runs over
        struct samples
        {
            //- Total curvature of each face or point
            const scalarUList& values;

            //- Face areas S_f, or vertex areas A_M
            const scalarUList& areas;

            //- Whether each enters the aggregate
            const boolUList& included;

            //- Faces: sum(S_f) over every face of all processors (eq.
            //  6.1's normalisation); points: unused
            const scalar totalArea;
        };

        //- dC/d of each input (zero where C does not depend on it)
        struct adjoints
        {
            scalarField faceValues;
            scalarField faceAreas;
            scalarField pointValues;
            scalarField pointAreas;
        };


protected:

    // Protected Member Functions

        //- The exponent p (default 3) of dict; p <= 0 is a FatalIOError
        static scalar readExponent(const dictionary& dict);

        //- This processor's max |value| over the included samples
        static scalar largest(const samples& s);

        //- This processor's sum of the included samples' areas
        static scalar includedArea(const samples& s);

        //- The four adjoints sized as the samples, zero
        static void zeroAdjoints
        (
            const samples& faces,
            const samples& points,
            adjoints& result
        );


public:

    //- Runtime type information
    TypeName("curvatureAggregate");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            curvatureAggregate,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Static Data

        //- The aggregate without an 'aggregate' entry: mean
        static const word defaultType;


    // Constructors

        explicit curvatureAggregate(const dictionary&) {}


    // Selectors

        //- The aggregate named by 'aggregate' (default mean); an unknown
        //  name is a FatalIOError listing the valid ones
        static autoPtr<curvatureAggregate> New(const dictionary& dict);

        //- The names of all aggregates
        static wordList names();


    //- Destructor
    virtual ~curvatureAggregate() = default;


    // Member Functions

        //- One line saying what is aggregated, for logs (no parentheses)
        virtual string description() const = 0;

        //- Whether it runs over the points (else over the faces)
        virtual bool overPoints() const = 0;

        //- Whether the value is a curvature (a mean of kappa, <= the
        //  maximum), so that a bound on the maximum bounds it directly
        virtual bool inCurvatureUnits() const = 0;

        //- This processor's parts of the maxima the value needs,
        //  appended (the caller reduces them by their maximum)
        virtual void localMaxima
        (
            const samples& faces,
            const samples& points,
            DynamicList<scalar>& maxima
        ) const = 0;

        //- Given those maxima over all processors (in the same order),
        //  this processor's parts of the sums, appended (the caller
        //  reduces them by their sum)
        virtual void localSums
        (
            const samples& faces,
            const samples& points,
            const scalarUList& maxima,
            DynamicList<scalar>& sums
        ) const = 0;

        //- The constraint value from the reduced maxima and sums; 0 where
        //  nothing is included
        virtual scalar value
        (
            const scalarUList& maxima,
            const scalarUList& sums
        ) const = 0;

        //- dC/d(faces' values, areas, points' values, areas) at value C,
        //  from the same reduced maxima and sums (collective only where
        //  the aggregate's own adjoint sums over processors: faces)
        virtual void gradient
        (
            const samples& faces,
            const samples& points,
            const scalarUList& maxima,
            const scalarUList& sums,
            const scalar value,
            const pointSynchroniser& synchroniser,
            adjoints& result
        ) const = 0;

        //- The value with the two reductions done here (collective), for
        //  callers with no reductions to batch; maxima and sums are set
        //  for gradient()
        scalar evaluate
        (
            const samples& faces,
            const samples& points,
            const pointSynchroniser& synchroniser,
            scalarList& maxima,
            scalarList& sums
        ) const;

        //- This processor's largest included value of the samples it runs
        //  over: the maximum it stands for (to be reduced by the caller)
        scalar localMaximum(const samples& faces, const samples& points) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
