/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureConstraint.H"
#include "curvatureFlags.H"
#include "faceInterpolation.H"
#include "principalCurvatures.H"
#include "featureEdges.H"
#include "unitConversion.H"
#include "curvatureEntries.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(curvatureConstraint, 0);
}

const Foam::wordList Foam::curvatureConstraint::statisticsNames
({
    "H", "K", "k1", "k2", "totalCurvature"
});

constexpr Foam::scalar Foam::curvatureConstraint::defaultFeatureAngle;


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- The nodal quantities of the statistics, in statisticsNames' order
static FixedList<const scalarField*, 5> statisticsFields
(
    const nodalCurvature& fields
)
{
    return FixedList<const scalarField*, 5>
    ({
        &fields.H, &fields.K, &fields.k1, &fields.k2, &fields.totalCurvature
    });
}

} // End namespace Foam


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureConstraint::curvatureConstraint(const dictionary& dict)
:
    estimator_(curvatureEstimator::New(dict)),
    aggregate_(curvatureAggregate::New(dict)),
    includeBoundary_(curvatureEntries::getSwitch(dict, "includeBoundary", true)),
    polygons_
    (
        surfaceTopology::polygonTreatmentNames.getOrDefault
        (
            "polygons", dict, surfaceTopology::defaultPolygons
        )
    ),
    sensitivities_(curvatureEntries::getSwitch(dict, "sensitivities", false)),
    featureAngle_
    (
        dict.getOrDefault<scalar>("featureAngle", defaultFeatureAngle)
    ),
    excludeFeatures_(curvatureEntries::getSwitch(dict, "excludeFeatures", false)),
    surface_(nullptr),
    totalArea_(0),
    value_(0),
    maximum_(0)
{
    if (!(featureAngle_ > 0 && featureAngle_ < 180))
    {
        FatalIOErrorInFunction(dict)
            << "The featureAngle " << featureAngle_ << " must lie between 0"
            << " and 180 degrees (default " << defaultFeatureAngle
            << ", as snappyHexMesh's)" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::curvatureConstraint::flagFeatures(const curvatureSurface& surface)
{
    using namespace curvatureKernels;

    const surfaceTopology& topology = surface.topology();
    vectorField sums;
    scalarField nFaces;
    edgeNormalSums(topology, geometry_, sums, nFaces);
    fieldBundle edgeSums;
    surface.synchroniser().sumEdgeCopies(edgeSums.add(sums).add(nFaces));

    const boolList feature
    (
        featureEdges(sums, nFaces, degToRad(featureAngle_))
    );
    const edgeList& edges = topology.edges();
    labelList& flags = pointFields_.flags;
    forAll(edges, edgei)
    {
        if (feature[edgei])
        {
            flags[edges[edgei].first()] |= curvatureFlags::feature;
            flags[edges[edgei].second()] |= curvatureFlags::feature;
        }
    }
}


void Foam::curvatureConstraint::estimateBoundary
(
    const curvatureSurface& surface
)
{
    using namespace curvatureKernels;

    const faceList& faces = surface.faces();
    const pointSynchroniser& synchroniser = surface.synchroniser();
    const boolList& counted = synchroniser.counted();
    nodalCurvature& fields = pointFields_;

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

    // The first pass, and every copy takes the flags of the counting copy
    scalarField countedFlags(fields.size(), Zero);
    forAll(countedFlags, pointi)
    {
        if (counted[pointi])
        {
            countedFlags[pointi] = fields.flags[pointi];
        }
    }
    fieldBundle sums;
    boundary_.accumulate
    (
        boundaryEstimate::fromInterior, faces, fields.flags, fields.H,
        fields.K, sums
    );
    synchroniser.sumCopies(sums.add(countedFlags));
    forAll(countedFlags, pointi)
    {
        // Integers below 2^53: exact
        fields.flags[pointi] = label(countedFlags[pointi]);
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


void Foam::curvatureConstraint::aggregate(const curvatureSurface& surface)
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
        pointFields_.flags,
        synchroniser.counted(),
        excluded,
        surface.faceGroupStarts()
    );
    const boolList& pointIncluded = inclusion_.pointIncluded();

    // The statistics' local parts
    const FixedList<const scalarField*, 5> quantities
    (
        statisticsFields(pointFields_)
    );
    FixedList<scalar, 5> localMin(GREAT);
    FixedList<scalar, 5> localMax(-GREAT);
    FixedList<scalar, 5> localSum(Zero);
    forAll(pointIncluded, pointi)
    {
        if (pointIncluded[pointi])
        {
            forAll(quantities, q)
            {
                const scalar v = (*quantities[q])[pointi];
                localMin[q] = min(localMin[q], v);
                localMax[q] = max(localMax[q], v);
                localSum[q] += v;
            }
        }
    }

    // Sums: the counts, the total area, the statistics' sums
    scalarList sums(inclusion_.localCounts());
    const label areaSlot = sums.size();
    sums.append(sum(geometry_.areas()));
    const label statisticsSlot = sums.size();
    for (const scalar s : localSum)
    {
        sums.append(s);
    }
    synchroniser.sumReduce(sums);
    inclusion_.setCounts(sums);
    totalArea_ = sums[areaSlot];

    normalisedTotalCurvature_ = areaNormalise
    (
        faceValues(pointFields_.totalCurvature), geometry_.areas(), totalArea_
    );

    const scalarField faceTotal(faceValues(pointFields_.totalCurvature));
    const curvatureAggregate::samples faceSamples
    {
        faceTotal, geometry_.areas(), inclusion_.faceIncluded(), totalArea_
    };
    const curvatureAggregate::samples pointSamples
    {
        pointFields_.totalCurvature, pointFields_.area, pointIncluded, 0
    };

    // Maxima: the aggregate's, the largest value it stands for, the
    // statistics' maxima and minima
    DynamicList<scalar> aggregateMaxima;
    aggregate_->localMaxima(faceSamples, pointSamples, aggregateMaxima);
    const label nAggregate = aggregateMaxima.size();
    scalarList maxima(aggregateMaxima);
    maxima.append(aggregate_->localMaximum(faceSamples, pointSamples));
    for (label q = 0; q < 5; ++q)
    {
        maxima.append(localMax[q]);
        maxima.append(-localMin[q]);
    }
    synchroniser.maxReduce(maxima);
    aggregateMaxima_ = SubList<scalar>(maxima, nAggregate);
    maximum_ = maxima[nAggregate];

    DynamicList<scalar> aggregateSums;
    aggregate_->localSums
    (
        faceSamples, pointSamples, aggregateMaxima_, aggregateSums
    );
    aggregateSums_.transfer(aggregateSums);
    synchroniser.sumReduce(aggregateSums_);
    value_ = aggregate_->value(aggregateMaxima_, aggregateSums_);
    if (!std::isfinite(value_))
    {
        // Unreachable by construction (non-finite points are excluded);
        // kept so that no NaN can reach an optimiser
        value_ = 0;
    }

    const label nIncluded = inclusion_.nIncludedPoints();
    for (label q = 0; q < 5; ++q)
    {
        statistics& s = statistics_[q];
        s = statistics();
        if (nIncluded)
        {
            s.min = -maxima[nAggregate + 2 + 2*q];
            s.max = maxima[nAggregate + 1 + 2*q];
            s.mean = sums[statisticsSlot + q]/nIncluded;
        }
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
    const labelList& flags = pointFields_.flags;
    const boolList& usable = inclusion_.pointUsable();

    // The aggregate back to the nodal total curvature, the face areas and
    // the vertex areas
    const scalarField faceTotal(faceValues(pointFields_.totalCurvature));
    curvatureAggregate::adjoints dCd;
    aggregate_->gradient
    (
        {faceTotal, geometry_.areas(), inclusion_.faceIncluded(), totalArea_},
        {
            pointFields_.totalCurvature, pointFields_.area,
            inclusion_.pointIncluded(), 0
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
            pointFields_.H[pointi],
            pointFields_.K[pointi],
            dCdTotal[pointi],
            dCdH[pointi],
            dCdK[pointi],
            pointFields_.area[pointi],
            // A section point's k1, k2 are its own (4 H^2 - 2 K holds)
            !hasSectionPrincipals(flags[pointi])
        );
    }

    // The boundary estimate's targets take their values from others: what
    // is left at the estimator's values
    boundary_.adjoint(faces, flags, synchroniser, dCdH, dCdK);

    estimator_->gradient
    (
        surface, geometry_, points, dCdH, dCdK, dCd.pointAreas,
        pointGradient_
    );

    // The face areas' part: this processor's faces, completed over copies
    vectorField areaPart(surface.nPoints(), Zero);
    geometry_.addAreaGradient(faces, points, dCdFaceAreas, areaPart);
    synchroniser.sumCopies(areaPart);
    pointGradient_ += areaPart;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::curvatureConstraint::keywords() const
{
    wordList names(estimator_->keywords());
    names.append
    (
        wordList
        ({
            "aggregate", "p", "rho", "includeBoundary", "polygons",
            "sensitivities", "featureAngle", "excludeFeatures"
        })
    );
    return names;
}


void Foam::curvatureConstraint::evaluate
(
    const curvatureSurface& surface,
    const pointField& points,
    const bool normalsIntoFluid,
    const bool gradient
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
    surface.synchroniser().resetCounts();

    geometry_ = surfaceGeometry(topology.faces(), points);
    estimator_->estimate(surface, geometry_, points, normalsIntoFluid);
    pointFields_ = estimator_->result();
    flagFeatures(surface);
    estimateBoundary(surface);
    aggregate(surface);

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


Foam::tmp<Foam::scalarField> Foam::curvatureConstraint::faceValues
(
    const scalarUList& pointValues
) const
{
    return curvatureKernels::pointToFace
    (
        surface_->faces(), pointValues, inclusion_.pointUsable()
    );
}


Foam::tmp<Foam::scalarField>
Foam::curvatureConstraint::normalSensitivity() const
{
    const faceList& faces = surface_->faces();
    auto tresult = tmp<scalarField>::New(faces.size(), Zero);
    if (pointGradient_.size() != pointFields_.size())
    {
        return tresult;
    }

    scalarField pointDensity(pointFields_.size(), Zero);
    forAll(pointDensity, pointi)
    {
        const scalar A = pointFields_.area[pointi];
        if (A > 0)
        {
            pointDensity[pointi] =
                (pointGradient_[pointi] & pointFields_.normal[pointi])/A;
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


const Foam::curvatureConstraint::statistics&
Foam::curvatureConstraint::pointStatistics(const word& name) const
{
    const label q = statisticsNames.find(name);
    if (q < 0)
    {
        FatalErrorInFunction
            << "No statistics of " << name << "; there are "
            << flatOutput(statisticsNames) << abort(FatalError);
    }
    return statistics_[q];
}

// ************************************************************************* //
