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

    After estimate() the intermediate quantities stay available: the
    extended points, triangle geometry and parts (over the extended
    points), and the per-point sums (area, normal, Laplacian, angle sum)
    restricted to the points and completed over processors.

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

        //- The points followed by the polygons' virtual centres
        pointField extendedPoints_;

        //- Each triangle's weight in its face's average (fanWeights)
        scalarList weights_;

        //- The triangles of shape-weighted faces without a valid fan
        boolList withoutValidFan_;

        //- False for the zero-area or non-finite triangles (skipped)
        boolList validTriangles_;

        //- A_M (eq. 2.11)
        scalarField area_;

        //- N_M, not normalised (eq. 2.13)
        vectorField normalSum_;

        //- Integrated Laplace-Beltrami of the position (eq. 2.37)
        vectorField laplacian_;

        //- Weighted interior angles (eq. 3.2)
        scalarField angleSum_;

        //- Sums over the section edges (curvatureKernels::accumulateSection)
        vectorField sectionLaplacian_;
        scalarField sectionLength_;
        vectorField sectionTangent_;


    // Private Member Functions

        //- The corners of a triangle, from the extended points
        triple<triple<scalar>> corners(const triFace& tri) const;

        //- The forward sweep: every element's contributions added to the
        //  sums over the extended points
        void assemble(const surfaceTopology& topology);


public:

    //- Runtime type information
    TypeName("cotangent");


    // Constructors

        explicit cotangent(const dictionary& dict);


    // Member Functions

        virtual wordList keywords() const;

        virtual string description() const;

        virtual void estimate
        (
            const surfaceTopology& topology,
            const pointField& points,
            const pointSynchroniser& synchroniser,
            const bool normalsIntoFluid,
            curvatureFields& result
        );

        //- The reverse sweep: the adjoints of the point sums (eqs. 2.38,
        //  3.7), prolonged to the virtual centres, each element's
        //  vector-Jacobian product, the centres restricted, the copies
        //  over processors added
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
        ) const;


    // Access to the intermediate quantities

        const areaScheme& scheme() const { return *scheme_; }
        const pointField& extendedPoints() const { return extendedPoints_; }
        const boolList& validTriangles() const { return validTriangles_; }
        const scalarField& area() const { return area_; }
        const vectorField& normalSum() const { return normalSum_; }
        const vectorField& laplacian() const { return laplacian_; }
        const scalarField& angleSum() const { return angleSum_; }
        const vectorField& sectionLaplacian() const
        {
            return sectionLaplacian_;
        }
        const scalarField& sectionLength() const { return sectionLength_; }
        const vectorField& sectionTangent() const { return sectionTangent_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace curvatureEstimators
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
