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
    The curvature constraint value as an objective of OpenFOAM's adjoint
    optimisation (adjointOptimisationFoam):
    \f[
        J = C - b
    \f]
    with C the aggregate (curvatureAggregate; by default the area-weighted
    L^p mean of the face total curvature kappa = k1^2 + k2^2) of the
    selected patches, computed by Foam::curvatureConstraint on the surface
    of the patches (Foam::patchSurface), and b its bound
    (Foam::curvatureBound): bound (b itself), relativeBound (b = beta C_0,
    C_0 the value at the first evaluation, stored in
    \<time\>/uniform/curvatureBound\<name\> for a continued run),
    maxTotalCurvature or minRadius (the physical limit kappa <= kappa_max
    on every face, with biasCorrection maxRatio b = kappa_max C/M, so that
    J = C (1 - kappa_max/M) <= 0 exactly where no face exceeds kappa_max;
    the gradient holds the ratio fixed, dJ/dx = dC/dx).  The
    patchCurvature function object takes the same entries and reports
    the same margin C - b.

    As a constraint (an adjoint solver with isConstraint true) J <= 0;
    with the activeSetSQP update method it is held as the inequality it is,
    v1912's SQP and constraintProjection drive J to 0 (an equality).  As
    an objective (no bound) J = C is minimised.

    Its sensitivities do not go through the face multipliers of v1912's
    objectives (they stay zero): the adjoint solver adjointCurvature takes
    the exact point gradient dJ/dx of this objective and turns it into the
    control points' derivatives.  So this objective belongs in an
    adjointCurvature solver, which refuses other objective types, and it
    refuses a solver of another type (a flow's adjointSimple would count
    its J and leave its dJ/db zero).

    The framework asks for the value after each primal iteration and
    before the sensitivities; it is recomputed only where the mesh points
    moved since the last computation, so it follows the mesh movement at
    the cost of one evaluation per design.  Each computation of the
    sensitivities logs C (with a physical bound M and b) and its CPU time.
    With features, the feature points are those of the first design
    (curvatureFeatures::keepFirst): the creases are the start geometry's,
    and the constraint does not jump where a moved point crosses the
    featureDistance band.  A continued run reads them, and the C_0 of
    relativeBound, from \<time\>/uniform/curvatureFeatures\<name\> and
    curvatureBound\<name\>.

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
                aggregate       mean;
                p               3;
                includeBoundary yes;
                minRadius       0.1;    // or maxTotalCurvature, relativeBound, bound
            }
        }
    }
    \endverbatim

    \table
        Property        | Description                          | Required | Default
        type            | curvature                            | yes |
        weight          | weight of the objective              | yes |
        patches         | patch names, regular expressions, groups | no | all wall patches
        bound           | b: J = C - bound                     | no  | 0
        relativeBound   | b = relativeBound C_0, > 0           | no  |
        maxTotalCurvature | kappa_max [1/m^2], > 0             | no  |
        minRadius       | r [m]: kappa_max = 1/r^2, > 0        | no  |
        biasCorrection  | maxRatio or none (with kappa_max)    | no  | maxRatio
    \endtable
    At most one of bound, relativeBound, maxTotalCurvature and minRadius;
    and the entries of Foam::curvatureConstraint (the same table):
    \table
        Property        | Description                         | Required | Default
        estimator       | curvature estimator                 | no  | blended
        scheme          | area scheme of the cotangent estimator (selects it) | no | SGAC
        aggregate       | mean pointMean integral KS faces points (curvatureAggregate) | no | mean
        p               | exponent of mean, pointMean, faces, points, > 0 | no | 3
        rho             | sharpness of KS [1/kappa], > 0      | KS  |
        includeBoundary | boundary points (one-sided estimates) enter the constraint | no | yes
        polygons        | triangulation of polygons (surfaceTopology) | no | validFans
        sensitivities   | also dC/dx (the reverse sweep)      | no  | no
        featureAngle    | crease angle [deg] of a feature point (featureEdges) | no | 30
        features        | .eMesh files of the geometry's feature edges (relative: in constant/triSurface), instead of featureAngle | no | ()
        featureDistance | with features: tolerance, a fraction of the point's mean edge length | no | 0.75
        excludeFeatures | feature points stay out of the constraint | no | no
    \endtable
    The other entries of an objective (type, weight, integrationStartTime,
    integrationEndTime) are the adjoint framework's; any other entry is a
    FatalIOError (curvatureEntries::objectiveKeywords).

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

        patchSurface surface_;

        //- The points of the last evaluation
        pointField evaluatedPoints_;

        //- What the last evaluation computed: nothing yet, the value, the
        //  value and dC/dx
        enum class evaluated { none, value, gradient } evaluated_;


    // Private Member Functions

        //- A file of a continued run's state in <time>/uniform:
        //  <name><objective name>
        IOobject continuationFile
        (
            const word& name,
            const IOobject::readOption r = IOobject::READ_IF_PRESENT
        ) const;

        //- Of a continued run: the initial value of relativeBound, and
        //  the feature points of the first design
        void readEarlierRun();

        //- Evaluate the constraint on the current mesh points, unless
        //  the last evaluation was on the same points and computed what
        //  is asked: the framework asks for J at every primal iteration,
        //  where the wall does not move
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

        //- J = C - b on the current mesh points
        virtual scalar J();

        //- The objective's files, and for restarts C_0 of relativeBound
        //  and the first design's feature points (per processor: a run
        //  continues in the same decomposition)
        virtual void writeMeanValue() const;

        //- dJ/dx of each local point of surface() on the current mesh
        //  points (complete on every copy of a point shared by processors)
        const vectorField& pointGradient();

        //- The surface of the selected patches
        const patchSurface& surface() const { return surface_; }

        //- The evaluator, with the results of the last evaluation
        const curvatureConstraint& constraint() const { return constraint_; }

        //- b of the last evaluation
        scalar bound() const { return constraint_.bound().value(); }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace objectives
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
