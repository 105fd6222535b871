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
    Foam::optimisationKernels

Description
    The dense linear algebra of the activeSetSQP update method, free of
    OpenFOAM's optimisation plumbing:
    - the Cholesky factorisation B = L L^T of a symmetric matrix, which
      reports (instead of aborting, as LLTMatrix does) a matrix that is not
      positive definite, and the solve with its factor;
    - the bound-constrained convex quadratic program
      \f[
          \min_x \tfrac12 x^T M x - r^T x,  \quad 0 \le x_i \le u_i
      \f]
      of a few variables (the multipliers of the dual of an SQP subproblem),
      solved exactly by the primal active-set method for bounds (Nocedal
      and Wright, Numerical Optimization, 2nd ed., 2006, section 16.5, with
      the bounds as the only constraints): the free variables solve their
      equality-constrained subproblem, a step that leaves the box stops at
      the first bound it meets and fixes that variable there, and at a
      subproblem's minimum the fixed variable whose bound multiplier has
      the wrong sign is freed.  Each step lowers the objective, so the
      method ends after finitely many steps with the exact minimiser and
      an exact active set (complementarity to round-off, unlike an
      interior-point method, which stops at a small barrier parameter).
      A positive semi-definite M (dependent constraint gradients) is
      regularised by 1e-13 of its largest diagonal entry.

SourceFiles
    boundedQP.C

\*---------------------------------------------------------------------------*/

#ifndef optimisationKernels_boundedQP_H
#define optimisationKernels_boundedQP_H

#include "scalarMatrices.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace optimisationKernels
{

//- Replace the symmetric matrix A by its lower Cholesky factor L
//  (A = L L^T, upper triangle zeroed); false, with A undefined, where A is
//  not positive definite
bool choleskyDecompose(scalarSquareMatrix& A);

//- x = (L L^T)^-1 b for the factor L of choleskyDecompose
tmp<scalarField> choleskySolve
(
    const scalarSquareMatrix& L,
    const scalarUList& b
);

//- The minimiser x of 1/2 x^T M x - r^T x over 0 <= x <= upper (M
//  symmetric positive semi-definite, upper > 0, GREAT for none); returns
//  the number of active-set steps taken, or -1 if maxSteps were not enough
//  (x is then the last feasible iterate)
label boundedQP
(
    const scalarSquareMatrix& M,
    const scalarUList& r,
    const scalarUList& upper,
    scalarField& x,
    const label maxSteps = 1000
);

} // End namespace optimisationKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
