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
    Foam::curvatureEstimators::cotangent

Description
    The thesis's estimator: nodal mean curvature from the cotangent
    Laplace-Beltrami of the position (eqs. 2.35-2.38), Gauss curvature from
    the angle defect (eq. 3.7), both over the vertex-centred finite volumes
    of an area scheme (areaScheme); the principal and total curvature from
    them (eqs. 5.5, 5.7) follow in curvatureConstraint.  Polygons enter as
    surfaceTopology triangulates them (ch. 4 for quadrilaterals; for larger
    polygons shape-weighted fans, whose weights fanWeights computes, or
    virtual centres): the
    per-triangle kernels run over the points extended by the centres, and
    the centres are eliminated from the per-point sums by P^T before those
    are completed over processors.  Points on empty and wedge patches take
    the section curvature instead (curvatureEstimator).

    estimate() keeps what its reverse sweep reads: the extended points, the
    triangle weights and validity, and the per-point sums (Laplacian, angle
    sum) restricted to the points and completed over processors; the
    reverse sweep recomputes each element from its corners.

Usage
    \verbatim
    estimator   cotangent;
    scheme      SGAC;
    \endverbatim

    \table
        Property   | Description                            | Required | Default
        estimator  | cotangent                              | no       | cotangent
        scheme     | area scheme: barycentric voronoi correctedVoronoi GAC SGAC | no | SGAC
        \<scheme\>Coeffs | the scheme's coefficients (SGAC)   | no       |
    \endtable

SourceFiles
    cotangent.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureEstimators_cotangent_H
#define curvatureEstimators_cotangent_H

#include "curvatureEstimator.H"
#include "areaScheme.H"
#include "triangleGeometry.H"
#include "triFace.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureEstimators
{

/*---------------------------------------------------------------------------*\
                          Class cotangent Declaration
\*---------------------------------------------------------------------------*/

class cotangent
:
    public curvatureEstimator
{
    // Private Data

        word schemeName_;

        autoPtr<areaScheme> scheme_;


    // Intermediate quantities of the last estimate()

        //- The points followed by the polygons' virtual centres (empty
        //  where the surface has no centre: the points themselves)
        pointField extendedPoints_;

        //- Each triangle's weight in its face's average (fanWeights;
        //  empty where no face is shape-weighted: the topology's weights)
        scalarList weights_;

        //- The triangles of shape-weighted faces without a valid fan
        //  (empty where no face is shape-weighted)
        boolList withoutValidFan_;

        //- False for the zero-area or non-finite triangles (skipped)
        boolList validTriangles_;

        //- Integrated Laplace-Beltrami of the position (eq. 2.37)
        vectorField laplacian_;

        //- Weighted interior angles (eq. 3.2)
        scalarField angleSum_;


    // Adjoints of the last gradient()

        mutable vectorField dCdLaplacian_;
        mutable scalarField dCdAngleSum_;


    // Private Member Functions

        //- The corners of a triangle, from the extended points
        triple<triple<scalar>> corners
        (
            const triFace& tri,
            const pointField& cornerPoints
        ) const;

        //- The points the triangles run over: the points, or with the
        //  virtual centres extendedPoints_ (no copy of a surface without
        //  them, the common case)
        const pointField& cornerPoints
        (
            const surfaceTopology& topology,
            const pointField& points
        ) const
        {
            return topology.nVirtualPoints() ? extendedPoints_ : points;
        }

        //- The triangles' weights: the topology's, or with shape-weighted
        //  faces weights_
        const scalarList& triangleWeights
        (
            const surfaceTopology& topology
        ) const
        {
            return
                topology.weightedFaces().empty()
              ? topology.triangleWeights()
              : weights_;
        }


protected:

    // What the estimator provides (curvatureEstimator)

        virtual void accumulate
        (
            const curvatureSurface& surface,
            const surfaceGeometry& geometry,
            const pointField& points,
            fieldBundle& ownSums
        );

        //- Eqs. 2.38 and 3.7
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

        //- The sums' adjoints prolonged to the virtual centres, each
        //  element's vector-Jacobian product, the fan weights' adjoint,
        //  the centres restricted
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

    //- Runtime type information
    TypeName("cotangent");

    //- The area scheme without a 'scheme' entry
    static const word defaultScheme;


    // Constructors

        explicit cotangent(const dictionary& dict);


    // Member Functions

        virtual wordList keywords() const;

        virtual string description() const;

        const areaScheme& scheme() const { return *scheme_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace curvatureEstimators
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
