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
    Foam::curvatureBound

Description
    The bound b of the curvature constraint C <= b, given one of four ways,
    and the margin C - b: what the patchCurvature function object reports
    at every execution and what the adjoint objective (objectiveCurvature)
    hands to the optimiser as J = C - b.

    - bound: b itself, in the aggregate's units;
    - relativeBound beta: b = beta C_0, C_0 the value at the first
      evaluation (setInitialValue() for a continued run);
    - maxTotalCurvature kappa_max, or minRadius r (kappa_max = 1/r^2): the
      physical limit kappa <= kappa_max on every face.  1/r^2 is exactly
      "no principal curvature above 1/r" where one principal curvature
      vanishes (2D sections, cylinders, extrusions) and holds the radius
      to r sqrt 2 where both are equal (k1 = k2: kappa = 2 k^2).  An
      aggregate is not the maximum M = max_f kappa_f it stands for: the L^p
      mean and the KS aggregate fall short of it (the L^3 mean by a factor
      0.63 for a profile falling linearly to zero, see
      curvatureAggregates::mean), the integral has other units.  So with
      biasCorrection maxRatio (the default) the bound is scaled by the
      ratio of the design being evaluated,
          b = kappa_max C/M,   C - b = C (1 - kappa_max/M),
      whose sign is that of M - kappa_max: the margin is <= 0 exactly where
      no face exceeds kappa_max.  The gradient holds the ratio fixed
      (d(C - b)/dx = dC/dx), as the adaptive normalisation of
      stress-constrained topology optimisation does (Le, Norato, Bruns, Ha
      and Tortorelli, Struct. Multidisc. Optim. 41, 2010, 605-620).  With
      biasCorrection none, b = kappa_max bounds the aggregate itself (for
      the aggregates in curvature units: mean, pointMean, KS).

    With a physical bound the faces and points above the limit (kappa >
    kappa_max: a radius below minRadius) are what a manufacturability check
    looks for; curvatureConstraint marks and counts them.

Usage
    \verbatim
    minRadius       0.5;    // or maxTotalCurvature 4; relativeBound 0.9; bound 2;
    biasCorrection  maxRatio;
    \endverbatim

    \table
        Property          | Description                          | Required | Default
        bound             | b, in the aggregate's units, >= 0    | no  |
        relativeBound     | b = relativeBound C_0, > 0           | no  |
        maxTotalCurvature | kappa_max [1/m^2], > 0               | no  |
        minRadius         | r [m]: kappa_max = 1/r^2, > 0        | no  |
        biasCorrection    | maxRatio or none (with kappa_max)    | no  | maxRatio
    \endtable
    At most one of bound, relativeBound, maxTotalCurvature and minRadius;
    without any, no bound (b = 0).

SourceFiles
    curvatureBound.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureBound_H
#define curvatureBound_H

#include "dictionary.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class curvatureAggregate;

/*---------------------------------------------------------------------------*\
                       Class curvatureBound Declaration
\*---------------------------------------------------------------------------*/

class curvatureBound
{
public:

    // Public Data Types

        //- How the bound is given
        enum class kind { none, fixed, relative, physical };


private:

    // Private Data

        kind kind_;

        //- The entry that gave it (minRadius, ...; empty for none)
        word keyword_;

        //- Its value as given
        scalar entry_;

        //- kappa_max of a physical bound (1/r^2 for minRadius)
        scalar limit_;

        //- Scale a physical bound by C/M of the design
        bool maxRatio_;

        //- C_0 of relativeBound (negative until known)
        scalar initialValue_;

        //- b of the last update
        scalar value_;


public:

    // Static Data

        //- The entries read here
        static const wordList keywords;


    // Constructors

        //- No bound
        curvatureBound();

        //- From the entries of the table above; a bad entry (two bounds,
        //  a limit <= 0, a biasCorrection that does not apply) is a
        //  FatalIOError on dict
        curvatureBound
        (
            const dictionary& dict,
            const curvatureAggregate& aggregate
        );


    // Static Member Functions

        //- Whether dict gives a physical bound (maxTotalCurvature or
        //  minRadius)
        static bool physicalIn(const dictionary& dict);


    // Member Functions

        kind type() const { return kind_; }

        //- Whether a bound is given
        bool given() const { return kind_ != kind::none; }

        //- Whether it is the physical limit kappa_max
        bool physical() const { return kind_ == kind::physical; }

        //- kappa_max (physical bounds; 0 otherwise)
        scalar limit() const { return limit_; }

        //- b for the constraint value and the largest face value it
        //  stands for; the first value of a relative bound is its C_0
        scalar update(const scalar value, const scalar maximum);

        //- b of the last update
        scalar value() const { return value_; }

        //- C_0 of a relative bound (negative until known)
        scalar initialValue() const { return initialValue_; }

        //- C_0 of a relative bound from an earlier run
        void setInitialValue(const scalar value) { initialValue_ = value; }

        //- The bound as given, in words: "minRadius 0.5 (kappa_max 4,
        //  scaled by C/M)"; "none"
        string description() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
