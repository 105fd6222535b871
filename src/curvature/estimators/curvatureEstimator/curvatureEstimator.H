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
    Foam::curvatureEstimator

Description
    Abstract base of the nodal curvature estimators: from the positions of a
    surface whose topology is built once, the nodal H, K, principal and
    total curvature with flags (curvatureFields).  Selected by the entry
    'estimator' through a run-time selection table; the thesis's family is
    'cotangent' (the default), which takes an area scheme.

    An estimator accumulates local sums, completes them across processors
    through a pointSynchroniser, and keeps its intermediate quantities after
    estimate() so that a backward (sensitivity) pass can reach them.

    Points on empty and wedge patches (curvatureFlags::section) take the
    curvature of the section curve and of the revolution
    (sectionCurvatures(), curvatureKernels::sectionCurvature), whatever the
    estimator: the mesh does not resolve the other direction.

Usage
    \verbatim
    estimator   cotangent;     // optional, the default
    scheme      SGAC;          // the cotangent estimator's area scheme
    \endverbatim

SourceFiles
    curvatureEstimator.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureEstimator_H
#define curvatureEstimator_H

#include "surfaceTopology.H"
#include "pointSynchroniser.H"
#include "curvatureFields.H"
#include "patchEdges.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class curvatureEstimator Declaration
\*---------------------------------------------------------------------------*/

class curvatureEstimator
{
protected:

    // Protected Member Functions

        //- H and K of a section point from its sums over the section
        //  edges (curvatureKernels::accumulateSection, completed over
        //  processors): k1 of the section curve; k2 = 0 (2D) or of the
        //  revolution (axisymmetric), k2 = k1 on the axis; H = (k1 + k2)/2,
        //  K = k1 k2, and the principal curvatures (principal1 >=
        //  principal2).  The unit normal is the section's
        //  (patchEdges::sectionNormal of normalSum), times orientation.
        //  False where the section or the normal vanishes.
        static bool sectionCurvatures
        (
            const patchEdges& edges,
            const label pointi,
            const point& p,
            const vector& normalSum,
            const vector& laplacian,
            const scalar length,
            const vector& tangent,
            const scalar orientation,
            vector& unitNormal,
            scalar& H,
            scalar& K,
            scalar& principal1,
            scalar& principal2
        );

        //- The adjoint of sectionCurvatures: from dC/dH and dC/dK of the
        //  point to dC/d(normalSum) and dC/d(the section sums) (to be
        //  completed like the sums), and dC/dp of the point's own position
        //  (the distance to a wedge's axis)
        static void sectionCurvaturesAdjoint
        (
            const patchEdges& edges,
            const label pointi,
            const point& p,
            const vector& normalSum,
            const vector& laplacian,
            const scalar length,
            const vector& tangent,
            const scalar orientation,
            const scalar dCdH,
            const scalar dCdK,
            vector& dCdNormalSum,
            vector& dCdLaplacian,
            scalar& dCdLength,
            vector& dCdTangent,
            vector& dCdPoint
        );


public:

    //- Runtime type information
    TypeName("curvatureEstimator");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            curvatureEstimator,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        explicit curvatureEstimator(const dictionary&) {}


    // Selectors

        //- The estimator named by 'estimator' (default: cotangent);
        //  an unknown name is a FatalIOError listing the valid ones
        static autoPtr<curvatureEstimator> New(const dictionary& dict);

        //- The names of all estimators
        static wordList names();


    //- Destructor
    virtual ~curvatureEstimator() = default;


    // Member Functions

        //- The dictionary keywords this estimator reads
        virtual wordList keywords() const = 0;

        //- One line saying what estimates, for logs
        virtual string description() const = 0;

        //- Nodal curvature of the points: H, K (and k1, k2 where they
        //  come from a section), flags, normals and areas; the principal
        //  and total curvature follow from H and K in curvatureConstraint,
        //  whatever the estimator.
        //  normalsIntoFluid: the faces' normals point into the fluid (a
        //  surface file whose normals point away from a body); false for
        //  an OpenFOAM patch, whose normals point out of the fluid.
        virtual void estimate
        (
            const surfaceTopology& topology,
            const pointField& points,
            const pointSynchroniser& synchroniser,
            const bool normalsIntoFluid,
            curvatureFields& result
        ) = 0;

        //- The derivative dC/dx of a function C of the nodal H, K and
        //  areas A_M, from dC/dH, dC/dK and dC/dA (each processor's part
        //  at its copies of a point; zero where C does not depend on it),
        //  after estimate()
        //  with the same topology, synchroniser and orientation.  dC/dx is
        //  complete and the same on every copy of a point.  At a switch
        //  (an area scheme's branch, a clamp) it is the derivative of the
        //  branch taken.
        virtual void gradient
        (
            const surfaceTopology& topology,
            const pointSynchroniser& synchroniser,
            const bool normalsIntoFluid,
            const curvatureFields& result,
            const scalarField& dCdH,
            const scalarField& dCdK,
            const scalarField& dCdArea,
            vectorField& dCdx
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
