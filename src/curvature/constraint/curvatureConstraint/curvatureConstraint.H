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
    Foam::curvatureConstraint

Description
    From the points of a surface to the single constraint value, and every
    field on the way: nodal curvature by an estimator, the one-sided
    estimate at boundary points, feature points, one inclusion decision
    (curvatureInclusion), face values, area normalisation (eq. 6.1) and an
    aggregate (curvatureAggregate) of the total curvature k1^2 + k2^2.  The
    patchCurvature function object, the utilities, the adjoint objective
    and the tests all go through this class.  A caller's own parts of the
    reductions (the output statistics: curvatureStatistics) travel in the
    evaluation's (curvatureReductionSlots).

    The aggregate (entry aggregate, curvatureAggregate) runs over the face
    total curvature of the faces with at least one included point, or the
    nodal total curvature of the included points, each point counted once
    over processors.  The default, mean, is the area-weighted L^p mean over
    faces, which does not depend on the mesh; the thesis's p-norms are
    faces (of eq. 6.1) and points.  Its two reductions travel with the
    statistics' (localMaxima with the maxima, localSums alone).

    Feature points are those on sharp edges, judged by the mesh
    (featureAngle) or by the geometry's .eMesh files (features,
    featureDistance): curvatureFeatures.

    One evaluation, and its collectives (pointSynchroniser counts them):
    \table
        Step                                          | Exchanges | Reductions
        per-face geometry (surfaceGeometry)           |           |
        estimator: ring sums completed (one bundle)   | 1         |
        features: the edges' normals (featureAngle) or the points' edge lengths (features) | 1 |
        boundary estimate, first pass, with the flags of each point's counting copy | 1 |
        boundary estimate, second pass                | 1         |
        inclusion, statistics, eq. 6.1, aggregate     |           | 4
        the first nonManifold point, if there is one  |           | 1
    \endtable
    The flags of a point are decided once: every copy of a point computes
    them from the same completed sums, and the first pass of the boundary
    estimate gives every copy those of its counting copy (where a rotation
    of a cyclic could make round-off differ), so every decomposition
    agrees.  Each later step reads the estimator's result, never changing
    it: the boundary estimate and the features make fields of their own,
    merged into pointFields().

    Collinear hanging nodes (T-junctions: surfaceTopology::hanging()) are
    no samples: the estimator and the boundary estimate run on the
    conforming faces, and each node then takes the values interpolated
    along its chord (curvatureKernels::interpolateHangingNodes), so the
    points of a mesh with T-junctions get the values of the conforming
    mesh.  Features, face values, eq. 6.1 and the aggregate stay on the
    faces as given; a node enters its faces' values but not the point
    aggregates or the statistics (curvatureInclusion).  The reverse sweep
    runs the interpolation's adjoint before the boundary estimate's.

    The outputs (nodal and face quantities) are listed, with their
    accessors, in the one table of curvatureQuantity.

Usage
    \verbatim
    estimator       blended;    // optional, the default
    // scheme       SGAC;       // the thesis's cotangent estimator instead
    aggregate       mean;
    p               3;
    includeBoundary yes;
    polygons        validFans;
    sensitivities   no;
    featureAngle    30;     // or, from the geometry:
    // features     (motorBike.eMesh);
    // featureDistance 0.75;
    excludeFeatures no;
    \endverbatim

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
    and the bound b of C <= b (Foam::curvatureBound: bound,
    relativeBound, maxTotalCurvature, minRadius, biasCorrection), whose
    margin C - b, and with a physical bound the faces and points above it,
    come with every evaluation.

SourceFiles
    curvatureConstraint.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureConstraint_H
#define curvatureConstraint_H

#include "curvatureEstimator.H"
#include "curvatureInclusion.H"
#include "boundaryEstimate.H"
#include "curvatureAggregate.H"
#include "curvatureBound.H"
#include "curvatureFeatures.H"
#include "curvatureReductionSlots.H"
#include "Enum.H"
#include "FixedList.H"
#include "className.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class curvatureConstraint Declaration
\*---------------------------------------------------------------------------*/

class curvatureConstraint
{
public:

    //- Name and debug switch (debug 1: the collectives of each evaluation)
    ClassName("curvatureConstraint");


private:

    // Private Data

        autoPtr<curvatureEstimator> estimator_;

        //- Whether no estimator entry was given (the default, or the
        //  cotangent by a scheme entry)
        bool estimatorByDefault_;

        autoPtr<curvatureAggregate> aggregate_;

        //- The bound b of C <= b (none: 0)
        curvatureBound bound_;

        bool includeBoundary_;

        //- How the callers' surfaceTopology is to triangulate polygons
        surfaceTopology::polygonTreatment polygons_;

        //- Compute dC/dx at every evaluation
        bool sensitivities_;

        //- Feature points stay out of the constraint value
        bool excludeFeatures_;

        //- How feature points are found, and those of the last evaluation
        curvatureFeatures features_;


    // Results of the last evaluate()

        //- The surface of the last evaluate(), which the caller keeps
        const curvatureSurface* surface_;

        //- The per-face geometry of the last evaluation
        surfaceGeometry geometry_;

        //- The same of the conforming faces, where the surface has
        //  collinear hanging nodes (empty otherwise)
        surfaceGeometry conformingGeometry_;

        boundaryEstimate boundary_;

        curvatureInclusion inclusion_;

        //- sum(S_f) over all processors
        scalar totalArea_;

        //- The face total curvature (the mean of its points'), which the
        //  aggregate and its gradient read
        scalarField faceTotalCurvature_;

        //- The face values of H, K, k1 and k2 (nodalFaceValues), made
        //  together at the first request after an evaluation and kept
        //  (the function object stores all four at every execution)
        mutable FixedList<scalarField, 4> nodalFaceValues_;
        mutable bool nodalFaceValuesCurrent_;

        //- Eq. 6.1 of the face total curvature
        scalarField normalisedTotalCurvature_;

        //- dC/dx of each point (with sensitivities)
        vectorField pointGradient_;

        scalar value_;

        //- The aggregate's maxima and sums over all processors, which its
        //  gradient reuses
        scalarList aggregateMaxima_;
        scalarList aggregateSums_;

        //- The largest value the aggregate runs over
        scalar maximum_;

        //- With a physical bound: 1 where an included face's, or an
        //  included point's, total curvature is above kappa_max, and
        //  their numbers over all processors (each point once)
        scalarField faceAboveLimit_;
        scalarField pointAboveLimit_;
        label nFacesAboveLimit_;
        label nPointsAboveLimit_;

        //- The first nonManifold point in (x, y, z) order (point::max if
        //  there is none)
        point firstNonManifold_;


    // Private Member Functions

        //- The geometry the estimator runs on: of the conforming faces
        //  where there are hanging nodes, else of the faces
        const surfaceGeometry& estimatorGeometry() const;

        //- Both passes of the boundary estimate into the estimator's
        //  result (none on a surface without boundary points); the first
        //  pass's exchange also gives every copy of a point the flags of
        //  its counting copy
        void estimateBoundary(const curvatureSurface& surface);

        //- The inclusion, eq. 6.1, the aggregate and the slots' parts
        //  (none: nullptr), with their reductions batched
        void aggregate
        (
            const curvatureSurface& surface,
            curvatureReductionSlots* slots
        );

        //- Find firstNonManifold_ (one reduction, only where the counts
        //  say there is such a point)
        void findFirstNonManifold
        (
            const curvatureSurface& surface,
            const pointField& points
        );

        //- The reverse sweep after evaluate(): the aggregate, eqs. 6.1,
        //  5.7 and 5.5 back to dC/dH and dC/dK, the boundary estimate's
        //  adjoint, the estimator's sweep to dC/dx, and the face areas'
        //  own part
        void computeGradient
        (
            const curvatureSurface& surface,
            const pointField& points
        );


public:

    // Constructors

        //- From the entries of the table above; a bad entry is a
        //  FatalIOError on dict.  Relative names of features are in
        //  featureDirectory (for a case: curvatureFeatures::
        //  triSurfaceDirectory()).
        explicit curvatureConstraint
        (
            const dictionary& dict,
            const fileName& featureDirectory = fileName::null
        );


    // Member Functions

        //- The dictionary keywords read here and by the estimator
        wordList keywords() const;

        const curvatureEstimator& estimator() const { return *estimator_; }
        const curvatureAggregate& aggregator() const { return *aggregate_; }

        //- The bound b of C <= b and its value at the last evaluation
        const curvatureBound& bound() const { return bound_; }

        //- The same, to give a relative bound the C_0 of an earlier run
        curvatureBound& bound() { return bound_; }
        bool includeBoundary() const { return includeBoundary_; }
        bool excludeFeatures() const { return excludeFeatures_; }

        //- How feature points are found, in words (for reports)
        string featureCriterion() const { return features_.criterion(); }

        //- Keep the feature points of the first evaluation
        //  (curvatureFeatures::keepFirst)
        void keepFirstFeatures() { features_.keepFirst(); }

        //- The local points that the last evaluation put on a feature
        //  (before their copies on other processors are completed)
        const boolList& featurePoints() const { return features_.points(); }

        //- Keep these feature points, those of an earlier run's first
        //  evaluation (curvatureFeatures::keepFirst)
        void keepFeatures(const labelUList& points, const label nPoints)
        {
            features_.keepFirst(points, nPoints);
        }

        //- The polygon treatment to build the surface with
        surfaceTopology::polygonTreatment polygons() const
        {
            return polygons_;
        }

        //- Compute every field and the constraint value, and dC/dx
        //  (pointGradient()) with sensitivities or gradient; the slots'
        //  parts (the output statistics, if given) in the same reductions
        void evaluate
        (
            const curvatureSurface& surface,
            const pointField& points,
            const bool normalsIntoFluid,
            const bool gradient = false,
            curvatureReductionSlots* slots = nullptr
        );


    // Results of the last evaluate()

        //- The constraint value (the aggregate's); never NaN
        scalar value() const { return value_; }

        //- C - b: <= 0 where the constraint holds
        scalar margin() const { return value_ - bound_.value(); }

        //- With a physical bound, 1 on the included faces and points
        //  whose total curvature is above kappa_max (a radius below
        //  minRadius), and their numbers over all processors; empty and 0
        //  otherwise
        const scalarField& faceAboveLimit() const { return faceAboveLimit_; }
        const scalarField& pointAboveLimit() const
        {
            return pointAboveLimit_;
        }
        label nFacesAboveLimit() const { return nFacesAboveLimit_; }
        label nPointsAboveLimit() const { return nPointsAboveLimit_; }

        //- The largest included face or point value the aggregate runs
        //  over, all processors: the maximum it stands for
        scalar maximum() const { return maximum_; }

        //- The estimator's result with the boundary estimate, the hanging
        //  nodes' values and the counting copies' flags merged in (in the
        //  estimator's storage: no copy)
        const nodalCurvature& pointFields() const
        {
            return estimator_->result();
        }

        //- The surface of the last evaluate()
        const curvatureSurface& surface() const { return *surface_; }

        //- What enters the constraint, and the counts
        const curvatureInclusion& inclusion() const { return inclusion_; }

        //- The first point flagged nonManifold in the order of x, then y,
        //  then z, over all processors (point::max where there is none):
        //  where the warning points a user to
        const point& firstNonManifold() const { return firstNonManifold_; }

        //- The nodal fields of nodalFaceValues
        enum class nodalField { H, K, k1, k2 };

        //- The face values of a nodal field of the last evaluation: the
        //  mean over each face's usable points (section 6.2; zero where
        //  there is none).  The four are made in one pass over the faces at the first request
        //  after an evaluation: one walk where a writer asks for all four.
        const scalarField& nodalFaceValues(const nodalField field) const;

        //- The face values of the total curvature, as the aggregate took
        //  them
        const scalarField& faceTotalCurvature() const
        {
            return faceTotalCurvature_;
        }

        const scalarField& normalisedTotalCurvature() const
        {
            return normalisedTotalCurvature_;
        }

        //- Whether evaluate() computes dC/dx
        bool sensitivities() const { return sensitivities_; }

        //- dC/dx of each local point of the surface (empty unless
        //  sensitivities or evaluate(..., gradient, ...)).  A point shared by
        //  processors carries the complete derivative on every copy: a sum
        //  over the points counts counted() ones only.
        const vectorField& pointGradient() const { return pointGradient_; }

        //- The sensitivity map: per face, the mean over its points of
        //  dC/dx . n_M/A_M, the derivative per unit area of a normal
        //  displacement (zero at points without curvature)
        tmp<scalarField> normalSensitivity() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
