/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

Namespace
    Foam::curvatureKernels

Description
    The p-norm aggregate of the thesis, the single constraint value:
        f_p(x) = (sum_i |x_i|^p)^(1/p)                       (eq. 5.14)
    (eqs. 6.2-6.3 with p = 3), over the entries marked included, summed over
    all processors.  It is evaluated as m (sum (|x_i|/m)^p)^(1/p) with
    m = max |x_i|, which is the same number without overflow for large p.
    Non-finite entries never reach it: the estimators flag and exclude them.

SourceFiles
    pNormAggregate.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureKernels_pNormAggregate_H
#define curvatureKernels_pNormAggregate_H

#include "scalarField.H"
#include "tmp.H"
#include "boolList.H"
#include "Field.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureKernels
{

// Eq. 5.14 over the included entries of all processors (p > 0), in the
// three steps that let a caller batch its reductions: f_p = m S^(1/p)
// with m the largest |x_i| of all processors (scaled so that no power
// overflows) and S = sum (|x_i|/m)^p over all processors

//- x^p for x >= 0; by repeated squaring where p is a whole number up to
//  64 (p = 2, 3, 4, ... of eq. 5.14 are the usual choices), which is about
//  ten times cheaper than pow and differs from it by a few ulp at most
inline scalar ratioPower(const scalar x, const scalar p)
{
    if (p >= 1 && p <= 64 && p == ::floor(p))
    {
        unsigned n = static_cast<unsigned>(p);
        scalar result = 1;
        scalar base = x;
        while (n)
        {
            if (n & 1u)
            {
                result *= base;
            }
            base *= base;
            n >>= 1;
        }
        return result;
    }
    return ::pow(x, p);
}

//- This processor's largest |x_i| (0 if none)
scalar pNormLargest(const scalarUList& values, const boolUList& included);

//- This processor's sum of (|x_i|/largest)^p (0 if largest is not > 0)
scalar pNormSum
(
    const scalarUList& values,
    const boolUList& included,
    const scalar p,
    const scalar largest
);

//- f_p from the global largest and sum
inline scalar pNormValue
(
    const scalar largest,
    const scalar sum,
    const scalar p
)
{
    return largest > 0 ? largest*::pow(sum, 1/p) : 0;
}

//- Its derivative at the value f_p: sign(x_i) (|x_i|/f_p)^(p-1) at the
//  included entries, zero elsewhere and where f_p = 0
tmp<scalarField> pNormGradient
(
    const scalarUList& values,
    const boolUList& included,
    const scalar p,
    const scalar value
);

} // End namespace curvatureKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
