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
    Foam::curvatureEstimators::barycentricRing

Description
    A second estimator written against curvatureEstimator's contract only,
    in a library of its own (tests/unit), to show that one needs no change
    of the constraint, io or the function object: the cotangent Laplacian
    and the angle defect over barycentric areas (A/3 to each corner), its
    own element loop, and a reverse sweep by dualNumber<9> on each
    triangle's nine coordinates.  It must give the numbers of the cotangent
    estimator with the barycentric scheme, and its dC/dx must pass the
    finite-difference tests (tests/test_second_estimator.py).  Triangles
    and quadrilaterals only (no polygon treatment of its own).

Usage
    \verbatim
    surfaceCurvature surface.obj -lib curvatureTestEstimators \
        -estimator barycentricRing
    \endverbatim

SourceFiles
    barycentricRing.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureEstimators_barycentricRing_H
#define curvatureEstimators_barycentricRing_H

#include "curvatureEstimator.H"
#include "triangleGeometry.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureEstimators
{

/*---------------------------------------------------------------------------*\
                       Class barycentricRing Declaration
\*---------------------------------------------------------------------------*/

class barycentricRing
:
    public curvatureEstimator
{
    // Private Data

        //- The points of the last estimate()
        pointField points_;

        //- Its ring sums: the Laplacian and the angle sum
        vectorField laplacian_;
        scalarField angleSum_;

        mutable vectorField dCdLaplacian_;
        mutable scalarField dCdAngleSum_;


protected:

        virtual void accumulate
        (
            const curvatureSurface& surface,
            const surfaceGeometry& geometry,
            const pointField& points,
            fieldBundle& ownSums
        );

        virtual void curvatures
        (
            const boolList& wanted,
            scalarField& H,
            scalarField& K
        ) const;

        virtual void curvaturesAdjoint
        (
            const boolList& wanted,
            const scalarField& dCdH,
            const scalarField& dCdK,
            vectorField& dCdUnitNormal,
            scalarField& dCdArea,
            fieldBundle& dCdOwnSums
        ) const;

        virtual void accumulateAdjoint
        (
            const curvatureSurface& surface,
            const surfaceGeometry& geometry,
            const pointField& points,
            const scalarField& dCdArea,
            const vectorField& dCdNormalSum,
            vectorField& dCdx
        ) const;


public:

    TypeName("barycentricRing");

    explicit barycentricRing(const dictionary& dict);

    virtual wordList keywords() const;

    virtual string description() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace curvatureEstimators
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
