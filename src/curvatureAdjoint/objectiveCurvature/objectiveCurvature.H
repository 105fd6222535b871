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
    Foam::objectives::objectiveCurvature

Description
    The curvature constraint value of the thesis as an objective of
    OpenFOAM's adjoint optimisation (adjointOptimisationFoam):
    \f[
        J = f_p - \kappa_{max}
    \f]
    with f_p the p-norm of the total curvature of the selected patches
    (eqs. 5.14, 6.2, computed by Foam::curvatureConstraint on the surface of
    the patches, Foam::patchSurface) and kappa_max the entry bound.  As a
    constraint (an adjoint solver with isConstraint true) v1912's SQP and
    constraintProjection drive J to 0 (they treat every constraint as an
    equality), so f_p <= kappa_max is held as an active constraint; as an
    objective (bound 0) J = f_p is minimised.

    Its sensitivities do not go through the face multipliers of v1912's
    objectives (they stay zero): the adjoint solver adjointCurvature takes
    the exact point gradient dJ/dx of this objective and turns it into the
    control points' derivatives.  So this objective belongs in an
    adjointCurvature solver, which refuses other objective types.

    The value is recomputed from the mesh points whenever the framework
    asks (after each primal iteration, and before the sensitivities), so it
    follows the mesh movement.

Usage
    In an adjointCurvature solver of optimisationDict:
    \verbatim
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
                scheme          SGAC;
                p               3;
                aggregate       faces;
                includeBoundary yes;
                bound           40;
            }
        }
    }
    \endverbatim

    \table
        Property        | Description                          | Required | Default
        type            | curvature                            | yes |
        weight          | weight of the objective              | yes |
        patches         | patch names, regular expressions, groups | no | all wall patches
        bound           | kappa_max: J = f_p - bound           | no  | 0
    \endtable
    and the entries of Foam::curvatureConstraint (the same table):
    \table
        Property        | Description                         | Required | Default
        estimator       | curvature estimator                 | no  | cotangent
        scheme          | area scheme of the cotangent estimator | no | SGAC
        p               | p-norm exponent, > 0                | no  | 3
        aggregate       | faces or points                     | no  | faces
        includeBoundary | boundary points (one-sided estimates) enter the constraint | no | yes
        polygons        | triangulation of polygons (surfaceTopology) | no | validFans
        sensitivities   | also dC/dx (the reverse sweep)      | no  | no
        featureAngle    | crease angle [deg] of a feature point (featureEdges) | no | 30
        features        | .eMesh files of the geometry's feature edges (relative: in constant/triSurface), instead of featureAngle | no | ()
        featureDistance | with features: tolerance, a fraction of the point's mean edge length | no | 0.1
        excludeFeatures | feature points stay out of the constraint | no | no
    \endtable
    The other entries of an objective (integrationStartTime, ...) are the
    adjoint framework's; a misspelt entry is a FatalIOError
    (curvatureEntries).

See also
    Foam::adjointCurvature
    Foam::curvatureConstraint
    Foam::functionObjects::patchCurvature

SourceFiles
    objectiveCurvature.C

\*---------------------------------------------------------------------------*/

#ifndef objectiveCurvature_H
#define objectiveCurvature_H

#include "objectiveIncompressible.H"
#include "curvatureConstraint.H"
#include "patchSurface.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace objectives
{

/*---------------------------------------------------------------------------*\
                     Class objectiveCurvature Declaration
\*---------------------------------------------------------------------------*/

class objectiveCurvature
:
    public objectiveIncompressible
{
    // Private Data

        curvatureConstraint constraint_;

        //- kappa_max
        scalar bound_;

        patchSurface surface_;


    // Private Member Functions

        //- Evaluate the constraint on the current mesh points
        void evaluate(const bool gradient);

        //- Unknown entries are a FatalIOError
        void checkEntries(const dictionary& dict) const;


public:

    //- Runtime type information
    TypeName("curvature");


    // Constructors

        //- From components
        objectiveCurvature
        (
            const fvMesh& mesh,
            const dictionary& dict,
            const word& adjointSolverName,
            const word& primalSolverName
        );


    //- Destructor
    virtual ~objectiveCurvature() = default;


    // Member Functions

        //- J = f_p - bound on the current mesh points
        virtual scalar J();

        //- dJ/dx of each local point of surface() on the current mesh
        //  points (complete on every copy of a point shared by processors)
        const vectorField& pointGradient();

        //- The surface of the selected patches
        const patchSurface& surface() const { return surface_; }

        //- The evaluator, with the results of the last evaluation
        const curvatureConstraint& constraint() const { return constraint_; }

        scalar bound() const { return bound_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace objectives
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
