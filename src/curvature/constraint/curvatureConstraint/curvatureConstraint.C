/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureConstraint.H"
#include "hangingNodeInterpolation.H"
#include "curvatureFlags.H"
#include "faceInterpolation.H"
#include "principalCurvatures.H"
#include "curvatureEntries.H"
#include "resetList.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(curvatureConstraint, 0);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureConstraint::curvatureConstraint
(
    const dictionary& dict,
    const fileName& featureDirectory
)
:
    estimator_(curvatureEstimator::New(dict)),
    estimatorByDefault_(!dict.found("estimator", keyType::LITERAL)),
    aggregate_(curvatureAggregate::New(dict)),
    bound_(dict, *aggregate_),
    includeBoundary_(curvatureEntries::getSwitch(dict, "includeBoundary", true)),
    polygons_
    (
        surfaceTopology::polygonTreatmentNames.getOrDefault
        (
            "polygons", dict, surfaceTopology::defaultPolygons
        )
    ),
    sensitivities_(curvatureEntries::getSwitch(dict, "sensitivities", false)),
    excludeFeatures_(curvatureEntries::getSwitch(dict, "excludeFeatures", false)),
    features_(dict, featureDirectory),
    surface_(nullptr),
    totalArea_(0),
    nodalFaceValuesCurrent_(false),
    value_(0),
    maximum_(0),
    nFacesAboveLimit_(0),
    nPointsAboveLimit_(0),
    firstNonManifold_(point::max)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::curvatureConstraint::estimateBoundary
(
    const curvatureSurface& surface
)
{
    using namespace curvatureKernels;

    // The conforming faces: next to a T-junction the estimate is that of
    // the conforming mesh (the nodes are interpolated afterwards)
    const faceList& faces = surface.topology().conformingFaces();
    const pointSynchroniser& synchroniser = surface.synchroniser();
    const boolList& counted = synchroniser.counted();
    nodalCurvature& fields = estimator_->resultToMerge();

    // The estimate at the targets of a pass, into the merged fields
    const auto merge = [this, &fields](const boundaryEstimate::pass p)
    {
        forAll(fields.H, pointi)
        {
            if (!boundary_.estimatedBy(p, pointi))
            {
                continue;
            }
            const scalar H = boundary_.H()[pointi];
            const scalar K = boundary_.K()[pointi];
            scalar& k1 = fields.k1[pointi];
            scalar& k2 = fields.k2[pointi];
            label& flags = fields.flags[pointi];
            flags &= ~curvatureFlags::umbilicClamped;
            if (principalCurvatures(H, K, fields.area[pointi], k1, k2))
            {
                flags |= curvatureFlags::umbilicClamped;
            }
            fields.H[pointi] = H;
            fields.K[pointi] = K;
            fields.totalCurvature[pointi] = totalCurvature(k1, k2);
        }
    };

    // The first pass, and every copy takes the flags and the values of
    // the counting copy: the copies of a point are one point (on a
    // cyclicAMI seam the copies' positions differ by the mesh's written
    // precision, and each copy's estimate by what that does to it)
    scalarField countedFlags(fields.size(), Zero);
    FixedList<scalarField*, 6> values
    ({
        &fields.H, &fields.K, &fields.k1, &fields.k2,
        &fields.totalCurvature, &fields.area
    });
    FixedList<scalarField, 6> countedValues;
    for (scalarField& v : countedValues)
    {
        v.setSize(fields.size(), Zero);
    }
    forAll(countedFlags, pointi)
    {
        if (counted[pointi])
        {
            countedFlags[pointi] = fields.flags[pointi];
            forAll(values, q)
            {
                countedValues[q][pointi] = (*values[q])[pointi];
            }
        }
    }
    fieldBundle sums;
    const bool anyBoundary = surface.hasBoundary();
    if (anyBoundary)
    {
        boundary_.accumulate
        (
            boundaryEstimate::fromInterior, faces, fields.flags, fields.H,
            fields.K, sums
        );
    }
    else
    {
        // A closed wall (the common case): no target on any processor
        boundary_.clear();
    }
    sums.add(countedFlags);
    for (scalarField& v : countedValues)
    {
        sums.add(v);
    }
    synchroniser.sumCopies(sums);
    forAll(countedFlags, pointi)
    {
        // Integers below 2^53: exact
        fields.flags[pointi] = label(countedFlags[pointi]);
    }
    forAll(values, q)
    {
        *values[q] = countedValues[q];
    }
    if (!anyBoundary)
    {
        return;
    }
    boundary_.finish(boundaryEstimate::fromInterior);
    merge(boundaryEstimate::fromInterior);

    // The second pass (grid corners), from the first's estimates
    fieldBundle cornerSums;
    boundary_.accumulate
    (
        boundaryEstimate::fromBoundary, faces, fields.flags, fields.H,
        fields.K, cornerSums
    );
    synchroniser.sumCopies(cornerSums);
    boundary_.finish(boundaryEstimate::fromBoundary);
    merge(boundaryEstimate::fromBoundary);
}


void Foam::curvatureConstraint::aggregate
(
    const curvatureSurface& surface,
    curvatureReductionSlots* slots
)
{
    using namespace curvatureKernels;

    const pointSynchroniser& synchroniser = surface.synchroniser();
    const faceList& faces = surface.faces();

    label excluded = curvatureFlags::alwaysExcluded;
    if (!includeBoundary_)
    {
        excluded |= curvatureFlags::boundary;
    }
    if (excludeFeatures_)
    {
        excluded |= curvatureFlags::feature;
    }
    inclusion_ = curvatureInclusion
    (
        faces,
        pointFields().flags,
        synchroniser.counted(),
        excluded,
        surface.faceGroupStarts()
    );
    const boolList& pointIncludedOnce = inclusion_.pointIncludedOnce();

    // Sums: the counts, the total area, the slots' sums (their maxima wait
    // for the maxima's reduction)
    scalarList sums(inclusion_.localCounts());
    const label areaSlot = sums.size();
    sums.append(sum(geometry_.areas()));
    const label slotSums = sums.size();
    scalarList slotMaxima;
    if (slots)
    {
        slots->addLocalParts(*this, sums, slotMaxima);
    }
    synchroniser.sumReduce(sums);
    inclusion_.setCounts(sums);
    totalArea_ = sums[areaSlot];

    // In place: a new field of every face each evaluation would be fresh
    // pages from the system at 10^7 faces (and cleared by it)
    pointToFace<1>
    (
        faces, {&pointFields().totalCurvature}, inclusion_.pointUsable(),
        {&faceTotalCurvature_}
    );
    areaNormalise
    (
        faceTotalCurvature_, geometry_.areas(), totalArea_,
        normalisedTotalCurvature_
    );

    const curvatureAggregate::samples faceSamples
    {
        faceTotalCurvature_, geometry_.areas(), inclusion_.faceIncluded(),
        totalArea_
    };
    const curvatureAggregate::samples pointSamples
    {
        pointFields().totalCurvature, pointFields().area, pointIncludedOnce,
        0
    };

    // Maxima: the aggregate's, the largest value it stands for, the
    // slots' maxima
    DynamicList<scalar> aggregateMaxima;
    aggregate_->localMaxima(faceSamples, pointSamples, aggregateMaxima);
    const label nAggregate = aggregateMaxima.size();
    scalarList maxima(aggregateMaxima);
    maxima.append(aggregate_->localMaximum(faceSamples, pointSamples));
    const label slotMaximaStart = maxima.size();
    maxima.append(slotMaxima);
    synchroniser.maxReduce(maxima);
    aggregateMaxima_ = SubList<scalar>(maxima, nAggregate);
    maximum_ = maxima[nAggregate];

    DynamicList<scalar> aggregateSums;
    aggregate_->localSums
    (
        faceSamples, pointSamples, aggregateMaxima_, aggregateSums
    );
    const label nAggregateSums = aggregateSums.size();
    if (bound_.physical())
    {
        // The faces and points above the limit, counted in the same sum
        // (a point marked on each processor's copy, counted once)
        const scalar limit = bound_.limit();
        const auto markAbove = [limit]
        (
            const boolUList& included,
            const boolUList& includedOnce,
            const scalarUList& totalCurvature,
            scalarField& marks
        )
        {
            resetList(marks, included.size());
            scalar n = 0;
            forAll(marks, i)
            {
                if (included[i] && totalCurvature[i] > limit)
                {
                    marks[i] = 1;
                    n += includedOnce[i];
                }
            }
            return n;
        };
        aggregateSums.append
        (
            markAbove
            (
                inclusion_.faceIncluded(), inclusion_.faceIncluded(),
                faceTotalCurvature_, faceAboveLimit_
            )
        );
        aggregateSums.append
        (
            markAbove
            (
                inclusion_.pointIncluded(), pointIncludedOnce,
                pointFields().totalCurvature, pointAboveLimit_
            )
        );
    }
    aggregateSums_.transfer(aggregateSums);
    synchroniser.sumReduce(aggregateSums_);
    if (bound_.physical())
    {
        nFacesAboveLimit_ = label(aggregateSums_[nAggregateSums]);
        nPointsAboveLimit_ = label(aggregateSums_[nAggregateSums + 1]);
        aggregateSums_.resize(nAggregateSums);
    }
    value_ = aggregate_->value(aggregateMaxima_, aggregateSums_);
    if (!std::isfinite(value_))
    {
        // Unreachable by construction (non-finite points are excluded);
        // kept so that no NaN can reach an optimiser
        value_ = 0;
    }
    bound_.update(value_, maximum_);

    if (slots)
    {
        slots->setReduced
        (
            *this,
            SubList<scalar>(sums, sums.size() - slotSums, slotSums),
            SubList<scalar>
            (
                maxima, maxima.size() - slotMaximaStart, slotMaximaStart
            )
        );
    }
}


void Foam::curvatureConstraint::computeGradient
(
    const curvatureSurface& surface,
    const pointField& points
)
{
    using namespace curvatureKernels;

    const faceList& faces = surface.faces();
    const pointSynchroniser& synchroniser = surface.synchroniser();
    const labelList& flags = pointFields().flags;
    const boolList& usable = inclusion_.pointUsable();

    // The aggregate back to the nodal total curvature, the face areas and
    // the vertex areas
    curvatureAggregate::adjoints dCd;
    aggregate_->gradient
    (
        {
            faceTotalCurvature_, geometry_.areas(), inclusion_.faceIncluded(),
            totalArea_
        },
        {
            pointFields().totalCurvature, pointFields().area,
            inclusion_.pointIncludedOnce(), 0
        },
        aggregateMaxima_,
        aggregateSums_,
        value_,
        synchroniser,
        dCd
    );
    scalarField dCdTotal(dCd.pointValues);
    pointToFaceAdjoint(faces, dCd.faceValues, usable, dCdTotal);
    const scalarField& dCdFaceAreas = dCd.faceAreas;

    // Eqs. 5.5, 5.7 at the merged values
    scalarField dCdH(dCdTotal.size(), Zero);
    scalarField dCdK(dCdTotal.size(), Zero);
    forAll(dCdTotal, pointi)
    {
        totalCurvatureAdjoint
        (
            pointFields().H[pointi],
            pointFields().K[pointi],
            dCdTotal[pointi],
            dCdH[pointi],
            dCdK[pointi],
            pointFields().area[pointi],
            // A section point's k1, k2 are its own (4 H^2 - 2 K holds)
            !hasSectionPrincipals(flags[pointi])
        );
    }

    // The hanging nodes' values come from their chords' ends (the part
    // of the chord parameters is local, completed with the areas' below)
    vectorField localPart(surface.nPoints(), Zero);
    interpolateHangingNodesAdjoint
    (
        surface.topology().hanging(), points, pointFields(), dCdH, dCdK,
        localPart
    );

    // The boundary estimate's targets take their values from others: what
    // is left at the estimator's values
    if (surface.hasBoundary())
    {
        // The passes in reverse, each target's derivatives completed over
        // its copies (one exchange per pass)
        const faceList& faces = surface.topology().conformingFaces();
        for
        (
            const boundaryEstimate::pass p
          : {boundaryEstimate::fromBoundary, boundaryEstimate::fromInterior}
        )
        {
            fieldBundle targets;
            boundary_.adjointTargets(p, dCdH, dCdK, targets);
            synchroniser.sumCopies(targets);
            boundary_.adjointFinish(p, faces, flags, dCdH, dCdK);
        }
    }

    estimator_->gradient
    (
        surface, estimatorGeometry(), points, dCdH, dCdK, dCd.pointAreas,
        pointGradient_
    );

    // The face areas' part: this processor's faces, completed over copies
    vectorField& areaPart = localPart;
    geometry_.addAreaGradient(faces, points, dCdFaceAreas, areaPart);
    synchroniser.sumCopies(areaPart);
    pointGradient_ += areaPart;
}


const Foam::surfaceGeometry&
Foam::curvatureConstraint::estimatorGeometry() const
{
    return
        surface_->topology().hanging().empty()
      ? geometry_ : conformingGeometry_;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::curvatureConstraint::keywords() const
{
    wordList names(estimator_->keywords());

    // Without an estimator entry a scheme entry would have selected the
    // cotangent: under the default a misspelt scheme is an error too
    if (estimatorByDefault_ && !names.found("scheme"))
    {
        names.append("scheme");
    }
    names.append
    (
        wordList
        ({
            "aggregate", "p", "rho", "includeBoundary", "polygons",
            "sensitivities", "featureAngle", "features", "featureDistance",
            "excludeFeatures"
        })
    );
    names.append(curvatureBound::keywords);
    return names;
}


void Foam::curvatureConstraint::evaluate
(
    const curvatureSurface& surface,
    const pointField& points,
    const bool normalsIntoFluid,
    const bool gradient,
    curvatureReductionSlots* slots
)
{
    const surfaceTopology& topology = surface.topology();
    if (topology.polygons() != polygons_)
    {
        FatalErrorInFunction
            << "The topology triangulates polygons by "
            << surfaceTopology::polygonTreatmentNames[topology.polygons()]
            << ", the entry polygons says "
            << surfaceTopology::polygonTreatmentNames[polygons_]
            << ": build it with polygons()" << exit(FatalError);
    }

    surface_ = &surface;
    nodalFaceValuesCurrent_ = false;
    surface.synchroniser().resetCounts();

    geometry_.update(topology.faces(), points);
    if (topology.hanging().empty())
    {
        conformingGeometry_ = surfaceGeometry();
    }
    else
    {
        conformingGeometry_.update(topology.conformingFaces(), points);
    }
    features_.find(surface, geometry_, points);
    estimator_->estimate
    (
        surface, estimatorGeometry(), points, normalsIntoFluid,
        features_.points()
    );
    estimateBoundary(surface);
    curvatureKernels::interpolateHangingNodes
    (
        topology.hanging(), points, estimator_->resultToMerge()
    );
    aggregate(surface, slots);
    findFirstNonManifold(surface, points);

    if (debug)
    {
        const pointSynchroniser::collectiveCounts& n =
            surface.synchroniser().counts();
        Info<< "curvatureConstraint: collectives of the evaluation: "
            << n.pointExchanges << " point exchanges, "
            << n.edgeExchanges << " edge exchanges, "
            << n.reductions << " reductions" << endl;
    }

    if (sensitivities_ || gradient)
    {
        computeGradient(surface, points);
    }
    else
    {
        pointGradient_.clear();
    }
}


void Foam::curvatureConstraint::findFirstNonManifold
(
    const curvatureSurface& surface,
    const pointField& points
)
{
    firstNonManifold_ = point::max;
    if (!inclusion_.flagCounts()[curvatureFlags::bit(curvatureFlags::nonManifold)])
    {
        return;
    }

    // Among the counting copies, so that each point is seen once, in the
    // frame of the copy every decomposition elects
    const boolList& counted = surface.synchroniser().counted();
    forAll(counted, pointi)
    {
        if
        (
            counted[pointi]
         && (pointFields().flags[pointi] & curvatureFlags::nonManifold)
        )
        {
            firstNonManifold_ =
                pointSynchroniser::first(firstNonManifold_, points[pointi]);
        }
    }
    surface.synchroniser().firstPointReduce(firstNonManifold_);
}


const Foam::scalarField& Foam::curvatureConstraint::nodalFaceValues
(
    const nodalField field
) const
{
    if (!nodalFaceValuesCurrent_)
    {
        curvatureKernels::pointToFace<4>
        (
            surface_->faces(),
            {
                &pointFields().H, &pointFields().K,
                &pointFields().k1, &pointFields().k2
            },
            inclusion_.pointUsable(),
            {
                &nodalFaceValues_[0], &nodalFaceValues_[1],
                &nodalFaceValues_[2], &nodalFaceValues_[3]
            }
        );
        nodalFaceValuesCurrent_ = true;
    }
    return nodalFaceValues_[label(field)];
}


Foam::tmp<Foam::scalarField>
Foam::curvatureConstraint::normalSensitivity() const
{
    const faceList& faces = surface_->faces();
    auto tresult = tmp<scalarField>::New(faces.size(), Zero);
    if (pointGradient_.size() != pointFields().size())
    {
        return tresult;
    }

    scalarField pointDensity(pointFields().size(), Zero);
    forAll(pointDensity, pointi)
    {
        const scalar A = pointFields().area[pointi];
        if (A > 0)
        {
            pointDensity[pointi] =
                (pointGradient_[pointi] & pointFields().normal[pointi])/A;
        }
    }
    forAll(faces, facei)
    {
        scalar sum = 0;
        for (const label pointi : faces[facei])
        {
            sum += pointDensity[pointi];
        }
        tresult.ref()[facei] = sum/faces[facei].size();
    }
    return tresult;
}


// ************************************************************************* //
