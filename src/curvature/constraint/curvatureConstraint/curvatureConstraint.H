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
    field on the way: nodal curvature by an estimator, face values by
    interpolation, area normalisation (eq. 6.1) and an aggregate
    (curvatureAggregate) of the total curvature k1^2 + k2^2.  The
    patchCurvature function object, the utilities and the tests all go
    through this class.

    The aggregate (entry aggregate, curvatureAggregate) runs over the face
    total curvature of the faces with at least one included point, or the
    nodal total curvature of the included points, each point counted once
    over processors.  The default, mean, is the area-weighted L^p mean over
    faces, which does not depend on the mesh; the thesis's p-norms are
    faces (of eq. 6.1) and points.
    A point is included unless it carries an excluding flag
    (curvatureFlags); boundary points of an open surface (a wall meeting an
    inlet) take a one-sided estimate (boundaryEstimate) and are included
    unless includeBoundary is no.  The flags of a point shared by processors are
    those its counting copy decided (pointSynchroniser::counted), so every
    copy and every decomposition agree.

    The outputs (nodal and face quantities) are listed, with their
    accessors, in the one table of curvatureQuantity.

Usage
    \verbatim
    estimator       cotangent;  // optional
    scheme          SGAC;
    aggregate       mean;
    p               3;
    includeBoundary yes;
    polygons        validFans;
    sensitivities   no;
    featureAngle    30;
    excludeFeatures no;
    \endverbatim

    \table
        Property        | Description                         | Required | Default
        estimator       | curvature estimator                 | no  | cotangent
        scheme          | area scheme of the cotangent estimator | no | SGAC
        aggregate       | mean pointMean integral KS faces points (curvatureAggregate) | no | mean
        p               | exponent of mean, pointMean, faces, points, > 0 | no | 3
        includeBoundary | boundary points (one-sided estimates) enter the constraint | no | yes
        polygons        | triangulation of polygons (surfaceTopology) | no | validFans
        sensitivities   | also dC/dx (the reverse sweep)      | no  | no
        featureAngle    | crease angle [deg] of a feature point (featureEdges) | no | 30
        excludeFeatures | feature points stay out of the constraint | no | no
    \endtable

SourceFiles
    curvatureConstraint.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureConstraint_H
#define curvatureConstraint_H

#include "curvatureEstimator.H"
#include "curvatureAggregate.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class curvatureConstraint Declaration
\*---------------------------------------------------------------------------*/

class curvatureConstraint
{
public:

    // Public Data Types

        //- Minimum, maximum and mean of a quantity
        typedef FixedList<scalar, 3> statistics;


private:

    // Private Data

        autoPtr<curvatureEstimator> estimator_;

        autoPtr<curvatureAggregate> aggregate_;

        bool includeBoundary_;

        //- How the callers' surfaceTopology is to triangulate polygons
        surfaceTopology::polygonTreatment polygons_;

        //- Compute dC/dx at every evaluation
        bool sensitivities_;

        //- Crease angle [deg] above which points are flagged feature
        scalar featureAngle_;

        //- Feature points stay out of the constraint value
        bool excludeFeatures_;


    // Results of the last evaluate()

        //- The topology of the last evaluate(), which the caller keeps
        const surfaceTopology* topology_;

        curvatureFields pointFields_;

        //- Eq. 6.1 of the face total curvature
        scalarField normalisedTotalCurvature_;

        //- Bitwise or of the flags of each face's points
        labelList faceFlags_;

        //- dC/dx of each point (with sensitivities)
        vectorField pointGradient_;

        //- Of each boundary point, the number of values its one-sided
        //  estimate averages, in each of the two passes (boundaryEstimate)
        FixedList<scalarField, 2> boundaryCount_;

        scalarField faceAreas_;

        boolList faceIncluded_;

        //- Points counted here and not excluded
        boolList pointIncluded_;

        scalar value_;

        //- Number of points with each flag, over all processors
        labelList flagCounts_;

        label nIncludedPoints_;
        label nIncludedFaces_;


    // Private Member Functions

        //- The one-sided estimate at boundary points (boundaryEstimate)
        void estimateBoundary
        (
            const surfaceTopology& topology,
            const pointSynchroniser& synchroniser
        );

        //- Its adjoint: dC/dH, dC/dK of the estimated points handed to
        //  the points they took their values from
        void estimateBoundaryAdjoint
        (
            const surfaceTopology& topology,
            const pointSynchroniser& synchroniser,
            scalarField& dCdH,
            scalarField& dCdK
        ) const;

        //- Flag the points on sharp edges (featureEdges)
        void flagFeatures
        (
            const surfaceTopology& topology,
            const pointField& points,
            const pointSynchroniser& synchroniser
        );

        //- The reverse sweep after evaluate(): the aggregate, eqs. 6.1,
        //  5.7 and 5.5 back to dC/dH and dC/dK, the estimator's sweep to
        //  dC/dx, and the face areas' own part
        void computeGradient
        (
            const surfaceTopology& topology,
            const pointField& points,
            const pointSynchroniser& synchroniser,
            const bool normalsIntoFluid
        );


public:

    // Constructors

        //- From the entries of the table above; a bad entry is a
        //  FatalIOError on dict
        explicit curvatureConstraint(const dictionary& dict);


    // Member Functions

        //- The dictionary keywords read here and by the estimator
        wordList keywords() const;

        const curvatureEstimator& estimator() const { return *estimator_; }
        const curvatureAggregate& aggregate() const { return *aggregate_; }
        bool includeBoundary() const { return includeBoundary_; }

        //- The polygon treatment to build the surfaceTopology with
        surfaceTopology::polygonTreatment polygons() const
        {
            return polygons_;
        }

        //- Compute every field and the constraint value, and dC/dx
        //  (pointGradient()) with sensitivities or gradient
        void evaluate
        (
            const surfaceTopology& topology,
            const pointField& points,
            const pointSynchroniser& synchroniser,
            const bool normalsIntoFluid,
            const bool gradient = false
        );


    // Results of the last evaluate()

        //- The constraint value (the aggregate's); never NaN
        scalar value() const { return value_; }

        //- The largest included face or point value the aggregate runs
        //  over (collective): the maximum it stands for
        scalar maximum() const;

        const curvatureFields& pointFields() const { return pointFields_; }

        //- Face values of nodal values: the mean over each face's
        //  included points (section 6.2; zero where there is none)
        tmp<scalarField> faceValues(const scalarUList& pointValues) const;

        const scalarField& normalisedTotalCurvature() const
        {
            return normalisedTotalCurvature_;
        }

        const labelList& faceFlags() const { return faceFlags_; }

        //- The flags that keep a point out of the constraint value
        label excludedMask() const;

        //- Whether evaluate() computes dC/dx
        bool sensitivities() const { return sensitivities_; }

        //- dC/dx of each local point of the surface (empty unless
        //  sensitivities or evaluate(..., gradient)).  A point shared by
        //  processors carries the complete derivative on every copy: a sum
        //  over the points counts counted() ones only.
        const vectorField& pointGradient() const { return pointGradient_; }

        //- The sensitivity map: per face, the mean over its points of
        //  dC/dx . n_M/A_M, the derivative per unit area of a normal
        //  displacement (zero at points without curvature)
        tmp<scalarField> normalSensitivity() const;

        const boolList& faceIncluded() const { return faceIncluded_; }
        const boolList& pointIncluded() const { return pointIncluded_; }

        const labelList& flagCounts() const { return flagCounts_; }
        label nIncludedPoints() const { return nIncludedPoints_; }
        label nIncludedFaces() const { return nIncludedFaces_; }

        //- Min, max, mean of nodal values over the included points of
        //  all processors (zeros where there is none)
        statistics pointStatistics(const scalarUList& values) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
