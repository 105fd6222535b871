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
    Foam::adjointCurvature

Description
    An adjoint solver of adjointOptimisationFoam (v1912) for the purely
    geometric curvature objective (objectives::objectiveCurvature): it
    solves no flow adjoint equation, and its sensitivities are the exact
    derivatives of the objectives with respect to the control points b of
    the volumetric B-splines parameterisation:
    \f[
        \frac{dJ}{db} = \sum_i w \frac{dJ}{dx_i} \cdot \frac{dx_i}{db}
    \f]
    over the points x_i of the selected patches (each point once, also when
    two patches or two processors share it), with dJ/dx_i from
    curvatureConstraint::pointGradient() and dx_i/db from
    NURBS3DVolume::patchDxDb.  Directions the parameterisation holds fixed
    (confineX*movement, bound*CPs) get zero derivatives, as in v1912's own
    volumetricBSplines sensitivities.

    The value the optimiser sees is that of the objective manager (the
    weighted sum of the objectives' J), as for every v1912 adjoint solver.
    Each computation of the sensitivities writes them to
    optimisation/adjointCurvatureDerivatives/\<solver name\>\<time\>:
    control point, then the x, y, z derivatives (17 digits).

Usage
    In optimisationDict, as a constraint (J = C - bound <= 0: an inequality
    with the activeSetSQP update method, an equality with v1912's SQP)
    or, with isConstraint false, as an objective:
    \verbatim
    adjointSolvers
    {
        curvature
        {
            active          true;
            type            incompressible;
            solver          adjointCurvature;
            isConstraint    true;
            objectives
            {
                type            incompressible;
                objectiveNames
                {
                    curvature
                    {
                        type            curvature;
                        weight          1;
                        patches         (lower upper);
                        includeBoundary yes;
                        bound           40;
                    }
                }
            }
        }
    }
    \endverbatim
    with libs ("libcurvatureAdjoint.so"); in system/controlDict (Time loads
    the controlDict libs when it is constructed, before optimisationDict is
    read).

    \table
        Property             | Description                       | Required | Default
        type                 | incompressible                    | yes |
        solver               | adjointCurvature                  | yes |
        isConstraint         | a constraint rather than an objective | no | false
        computeSensitivities | compute the derivatives           | no  | true
        objectives           | curvature objectives only         | yes |
    \endtable
    The parameterisation must be volumetric B-splines
    (constant/dynamicMeshDict, volumetricBSplinesMotionSolverCoeffs).

See also
    Foam::objectives::objectiveCurvature
    Foam::NURBS3DVolume

SourceFiles
    adjointCurvature.C

\*---------------------------------------------------------------------------*/

#ifndef adjointCurvature_H
#define adjointCurvature_H

#include "incompressibleAdjointSolver.H"
#include "objectiveCurvature.H"
#include "volBSplinesBase.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class adjointCurvature Declaration
\*---------------------------------------------------------------------------*/

class adjointCurvature
:
    public incompressibleAdjointSolver
{
    // Private Data

        //- The parameterisation
        volBSplinesBase& volBSplinesBase_;

        //- The objectives, all of type curvature
        UPtrList<objectives::objectiveCurvature> objectives_;

        //- Folder of the derivatives files
        const fileName derivativesFolder_;


    // Private Member Functions

        //- dJ/db of one objective, one vector per control point
        vectorField controlPointDerivatives
        (
            objectives::objectiveCurvature& objective
        ) const;

        //- The derivatives file of this time
        void write(const vectorField& derivatives) const;

        //- No copy construct
        adjointCurvature(const adjointCurvature&) = delete;

        //- No copy assignment
        void operator=(const adjointCurvature&) = delete;


public:

    //- Runtime type information
    TypeName("adjointCurvature");


    // Constructors

        //- From components; objectives of another type are a FatalIOError
        adjointCurvature
        (
            fvMesh& mesh,
            const word& managerType,
            const dictionary& dict,
            const word& primalSolverName
        );


    //- Destructor
    virtual ~adjointCurvature() = default;


    // Member Functions

        //- True: there are no adjoint fields to name, and the framework
        //  requires it of every solver when there are several
        virtual bool useSolverNameForFields() const { return true; }

        //- There are no adjoint variables: a FatalError
        virtual const incompressibleAdjointVars& getAdjointVars() const;

        //- There are no adjoint variables: a FatalError
        virtual incompressibleAdjointVars& getAdjointVars();

        //- Nothing to iterate
        virtual void solveIter() {}

        //- No adjoint equation: update and write the objectives
        virtual void solve();

        //- Nothing to iterate
        virtual bool loop() { return false; }

        //- dJ/db of the weighted objectives, written to file
        virtual void computeObjectiveSensitivities();

        //- The derivatives, computed if needed: 3 per control point
        virtual const scalarField& getObjectiveSensitivities();

        //- There is no sensitivity object (v1912 uses it only inside
        //  adjointSimple): a FatalError
        virtual sensitivity& getSensitivityBase();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
