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
    Foam::activeSetSQP

Description
    An SQP update method for v1912's optimisationManager that treats every
    constraint as the inequality c_i <= 0 it is (v1912's SQP and
    constraintProjection hold each constraint as the equality c_i = 0).

    Each cycle solves the quadratic subproblem with the constraints
    linearised as inequalities
    \f[
        \min_d \; g^T d + \tfrac12 d^T B d
        \quad \text{subject to} \quad c_i + a_i^T d \le 0
    \f]
    (g = objectiveDerivatives_, a_i = constraintDerivatives_[i],
    c_i = cValues_[i], B the damped BFGS approximation of the Hessian of the
    Lagrangian L = f + sum_i lambda_i c_i), exactly, through its dual: with
    W = B^-1 the step is d = -W (g + A^T lambda), where the multipliers
    minimise
    \f[
        \tfrac12 \lambda^T (A W A^T) \lambda - \lambda^T (c - A W g),
        \quad 0 \le \lambda_i \le u_i
    \f]
    a bound-constrained program in as many variables as there are
    constraints, which the primal active-set method solves exactly in a few
    steps (optimisationKernels::boundedQP).  So lambda_i >= 0, complementary
    slackness holds to round-off (lambda_i > 0 only where c_i + a_i^T d = 0),
    and a constraint that is inactive in the subproblem has lambda_i = 0 and
    does not steer: the step, the Hessian update and the merit function are
    those of the problem without it.  The multipliers are bounded above
    only where the linearised constraints contradict each other (the
    subproblem's solution then violates them) and in the trust region's
    shifted subproblems: with u_i = elasticFactor |g|/|a_i| the step
    minimises the l1-penalised subproblem
    g^T d + 1/2 d^T B d + sum_i u_i max(0, c_i + a_i^T d) (the elastic mode
    of Fletcher's Sl1QP; Nocedal and Wright, Numerical Optimization, 2nd
    ed., 2006, section 18.5).

    The Hessian is updated by BFGS with Powell's damping (Nocedal and
    Wright, procedure 18.2), from the step s applied in the last cycle
    (after the framework's eta and any line search) and
    y = grad L(x_k+1, lambda) - grad L(x_k, lambda) with the newest
    multipliers (eq. 18.13); with scaleFirstHessian the initial B_0 = I is
    replaced before the first update by (y^T y/y^T s) I (eq. 6.20), which
    makes the Newton steps independent of the design variables' units.
    The merit function of line searches is the l1 merit
    f + mu sum_i max(0, c_i), mu >= (1 + meritMargin) max lambda_i (eq.
    18.32); without violated constraints it is the objective.

    Why this method (read from the literature and from ESI's newer ISQP,
    MMA and nullSpace update methods, for v1912's interfaces):
    - It keeps v1912 SQP's model, Hessian and eta conventions, and changes
      only what is wrong for inequalities, the multipliers: a comparison
      with the equality SQP is a comparison of that alone, and an inactive
      constraint gives exactly the unconstrained quasi-Newton iterates.
    - With a handful of constraints (the curvature and the volume) the
      dual is a tiny dense problem that an active-set method solves
      exactly; ISQP's interior-point solve of the same subproblem suits
      many constraints and bounds, but leaves lambda_i c_i at the size of
      its barrier parameter.
    - MMA (Svanberg 1987) needs bounds of every design variable (v1912 has
      no designVariables layer to give them), and its separable, convex
      first-order approximations take many cycles; the null-space method
      (Feppon, Allaire and Dapogny 2020) is first order too, and closes a
      violation only by a fraction per cycle (targetConstraintReduction):
      with a few cycles of an adjoint CFD run, the superlinear SQP holds a
      bound from the cycle it becomes active, where these approach it.

    Steps.  As in v1912's SQP, the framework scales the first cycle's step
    to maxAllowedDisplacement, and later steps are etaHessian times the
    subproblem's solution, which is kept within a trust region: no design
    variable changes by more than maxStepRatio times the first step's
    largest change, by the smallest shift B + nu I that achieves it
    (Levenberg-Marquardt; the subproblem's constraints are still met, so a
    violated constraint is still restored, unless its restoration alone is
    longer, which is then shortened to fit).  So maxAllowedDisplacement
    bounds every cycle's step, not the first alone: the Newton step of an
    objective that is nearly linear over the allowed displacements (the
    sbend's losses: doc/adjoint-optimisation.md) would otherwise leave the
    region where its model holds.  Since any positive factor multiplies the first
    step, it is a direction: the steepest descent of the objective with
    the violated constraints held from growing (a_i^T d <= 0), the
    satisfied ones left out; the restoration of a violated constraint
    starts in the second cycle, when B carries the units of the step.  (A
    step of B = I subject to c_i + a_i^T d <= 0, as v1912's SQP takes it,
    would see a constraint active or inactive according to the units of
    the design variables, and restore a violation by whatever factor the
    framework then applies.)  With eta given, the first B is I/eta and
    the first step is the subproblem's solution.  Constraint values are the framework's: for a
    volume that must not shrink, give partialVolume the weight -1.

    The constraints are counted once per cycle as they come: their number
    must stay the same over the run (and on restart).

Usage
    In optimisationDict:
    \verbatim
    optimisation
    {
        updateMethod
        {
            method  activeSetSQP;
            activeSetSQP
            {
                etaHessian          1;
                scaleFirstHessian   true;
                dampingThreshold    0.2;
                elasticFactor       1e4;
                meritMargin         0.1;
                maxStepRatio        1;
            }
        }
        meshMovement
        {
            type                   volumetricBSplines;
            maxAllowedDisplacement 2e-3;
        }
    }
    \endverbatim
    and libcurvatureAdjoint in the controlDict's libs.

    \table
        Property          | Description                            | Required | Default
        etaHessian        | factor of the steps after the first    | no  | 1
        scaleFirstHessian | B_0 = (y^T y/y^T s) I at the first update | no | true
        dampingThreshold  | Powell's damping: s^T y >= t s^T B s   | no  | 0.2
        elasticFactor     | u_i/(|g|/|a_i|), the multipliers' bounds of an infeasible subproblem | no | 1e4
        meritMargin       | mu = (1 + margin) max lambda at least  | no  | 0.1
        maxStepRatio      | largest change of a step / the first step's (0: none) | no | 1
        activeDesignVariables | the design variables that move     | no  | all
    \endtable
    The optimisationDict's updateMethod entries eta and globalSum are read
    as by every v1912 update method.  Each cycle appends the multipliers,
    constraint values, active set and merit to
    optimisation/objective/\<startTime\>/activeSetSQP; the Hessian,
    multipliers and the last step go to \<time\>/uniform/updateMethodDict,
    from which a continued run restarts.

See also
    Foam::SQP (v1912)
    Foam::optimisationKernels::boundedQP

SourceFiles
    activeSetSQP.C

\*---------------------------------------------------------------------------*/

#ifndef activeSetSQP_H
#define activeSetSQP_H

#include "constrainedOptimisationMethod.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class activeSetSQP Declaration
\*---------------------------------------------------------------------------*/

class activeSetSQP
:
    public constrainedOptimisationMethod
{
    // Private Data

        // Coefficients

            scalar etaHessian_;

            bool scaleFirstHessian_;

            scalar dampingThreshold_;

            scalar elasticFactor_;

            scalar meritMargin_;

            //- Largest change of a step relative to the first step's
            scalar maxStepRatio_;

            //- The design variables that move (all if empty)
            labelList activeDesignVars_;


        // State, written for restarts

            //- B over the active design variables
            SquareMatrix<scalar> Hessian_;

            scalarField objectiveDerivativesOld_;

            List<scalarField> constraintDerivativesOld_;

            //- The step applied in the last cycle
            scalarField correctionOld_;

            //- Multipliers of the last subproblem, >= 0
            scalarField lamdas_;

            //- Penalty of the l1 merit function
            scalar mu_;

            //- Largest change of a design variable in a step (negative
            //  until the first step is known)
            scalar maxStep_;

            //- Shift of the Hessian that kept the last step within it
            scalar shift_;

            //- Whether the last subproblem took the elastic bounds
            bool elasticMode_;

            //- Subproblems solved
            label counter_;


        //- Folder of the history file
        fileName historyFolder_;

        autoPtr<OFstream> historyFile_;


    // Private Member Functions

        //- The coefficients' names; others are a FatalIOError
        void checkCoefficients() const;

        //- Sizes from the first derivatives; B_0 = I, or I/eta with eta
        void allocate();

        //- Damped BFGS update of the Lagrangian's Hessian
        void updateHessian();

        //- The subproblem through its dual, within the trust region:
        //  lamdas_ and correction_
        void solveSubproblem();

        //- max |step_i| over all design variables
        scalar largestChange(const scalarField& step) const;

        //- sum_i max(0, c_i)
        scalar violation() const;

        //- Read the state of a previous run, if any
        void readFromDict();

        //- No copy construct
        activeSetSQP(const activeSetSQP&) = delete;

        //- No copy assignment
        void operator=(const activeSetSQP&) = delete;


public:

    //- Runtime type information
    TypeName("activeSetSQP");


    // Constructors

        activeSetSQP(const fvMesh& mesh, const dictionary& dict);


    //- Destructor
    virtual ~activeSetSQP() = default;


    // Member Functions

        //- The step of the current cycle
        virtual void computeCorrection();

        //- f + mu sum_i max(0, c_i)
        virtual scalar computeMeritFunction();

        //- Its derivative along the correction: g^T d - mu sum_i max(0, c_i)
        virtual scalar meritFunctionDirectionalDerivative();

        //- The state for restarts, and a line of the history file
        virtual void write();

        //- Multipliers of the last subproblem
        const scalarField& multipliers() const { return lamdas_; }

        //- Subproblems solved
        label nCycles() const { return counter_; }

        //- Whether the last subproblem's linearised constraints
        //  contradicted each other (its multipliers took the elastic
        //  bounds)
        bool elasticMode() const { return elasticMode_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
