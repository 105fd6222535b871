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
#include "featureEdges.H"
#include "unitConversion.H"
#include "curvatureEntries.H"
#include "resetList.H"
#include "Time.H"
#include "OSspecific.H"
#include "OStringStream.H"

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
constexpr Foam::scalar Foam::curvatureConstraint::defaultFeatureDistance;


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
    featureAngle_
    (
        dict.getOrDefault<scalar>("featureAngle", defaultFeatureAngle)
    ),
    featureDistance_
    (
        dict.getOrDefault<scalar>("featureDistance", defaultFeatureDistance)
    ),
    excludeFeatures_(curvatureEntries::getSwitch(dict, "excludeFeatures", false)),
    surface_(nullptr),
    totalArea_(0),
    nodalFaceValuesCurrent_(false),
    value_(0),
    maximum_(0),
    nFacesAboveLimit_(0),
    nPointsAboveLimit_(0),
    firstNonManifold_(point::max)
{
    if (!(featureAngle_ > 0 && featureAngle_ < 180))
    {
        FatalIOErrorInFunction(dict)
            << "The featureAngle " << featureAngle_ << " must lie between 0"
            << " and 180 degrees (default " << defaultFeatureAngle
            << ", as snappyHexMesh's)" << exit(FatalIOError);
    }
    readFeatures(dict, featureDirectory);
}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::fileName Foam::curvatureConstraint::triSurfaceDirectory
(
    const Time& runTime
)
{
    return runTime.globalPath()/runTime.constant()/"triSurface";
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::curvatureConstraint::readFeatures
(
    const dictionary& dict,
    const fileName& directory
)
{
    dict.readIfPresent("features", featureFiles_);
    if (featureFiles_.empty())
    {
        if (dict.found("featureDistance"))
        {
            FatalIOErrorInFunction(dict)
                << "featureDistance is the tolerance of features (edge"
                << " files), which are not given" << exit(FatalIOError);
        }
        return;
    }
    if (dict.found("featureAngle"))
    {
        FatalIOErrorInFunction(dict)
            << "Both features and featureAngle: feature points are judged"
            << " by one of them (features, the geometry's edges, replaces"
            << " the featureAngle test of the mesh)" << exit(FatalIOError);
    }
    if (!(featureDistance_ > 0) || !std::isfinite(featureDistance_))
    {
        FatalIOErrorInFunction(dict)
            << "The featureDistance " << featureDistance_ << " must be a"
            << " finite number > 0, a fraction of the mean edge length"
            << " (default " << defaultFeatureDistance << ')'
            << exit(FatalIOError);
    }

    fileNameList paths(featureFiles_.size());
    forAll(featureFiles_, i)
    {
        fileName file(featureFiles_[i]);
        file.expand();
        paths[i] =
            (file.isAbsolute() || directory.empty()) ? file : directory/file;
        if (!isFile(paths[i]))
        {
            const fileName where(paths[i].path());
            fileNameList found;
            for (const fileName& f : readDir(where, fileName::FILE))
            {
                if (f.hasExt("eMesh"))
                {
                    found.append(f);
                }
            }
            FatalIOErrorInFunction(dict)
                << "No feature edge file " << paths[i] << " (entry features)"
                << nl << "Edge files in " << where << ": "
                << flatOutput(found) << nl
                << "(surfaceFeatureExtract writes <surface>.eMesh to"
                << " constant/triSurface)" << exit(FatalIOError);
        }
    }
    featureEdges_.reset(new featureEdgeDistance(paths));
}


void Foam::curvatureConstraint::findFeatures
(
    const curvatureSurface& surface,
    const pointField& points
)
{
    using namespace curvatureKernels;

    const surfaceTopology& topology = surface.topology();
    const edgeList& edges = topology.edges();
    boolList& features = featurePoints_;
    features.setSize(topology.nPoints());
    features = false;

    if (featureEdges_)
    {
        // The tolerance: a fraction of the mean length of the point's
        // edges, each edge counted once over processors
        const pointSynchroniser& synchroniser = surface.synchroniser();
        scalarField lengths(topology.nPoints(), Zero);
        scalarField nEdges(topology.nPoints(), Zero);
        forAll(edges, edgei)
        {
            if (synchroniser.countsEdge(edgei))
            {
                const edge& e = edges[edgei];
                const scalar length = e.mag(points);
                for (const label pointi : {e.first(), e.second()})
                {
                    lengths[pointi] += length;
                    nEdges[pointi] += 1;
                }
            }
        }
        fieldBundle edgeLengths;
        synchroniser.sumCopies(edgeLengths.add(lengths).add(nEdges));

        scalarField tolerance(topology.nPoints(), Zero);
        forAll(tolerance, pointi)
        {
            if (nEdges[pointi] > 0)
            {
                tolerance[pointi] =
                    featureDistance_*lengths[pointi]/nEdges[pointi];
            }
        }
        features = featureEdges_->within(points, tolerance);
        return;
    }

    // Edges shared with another processor are judged on all their faces:
    // their partial sums completed over the copies (one edge exchange)
    const pointSynchroniser& synchroniser = surface.synchroniser();
    const labelList& exchanged = synchroniser.exchangedEdges();
    const scalar angle = degToRad(featureAngle_);
    boolList feature;
    vectorField normalSums;
    scalarField faceCounts;
    featureEdges
    (
        topology, geometry_, exchanged, angle, edgeStates_, feature,
        normalSums, faceCounts
    );
    fieldBundle edgeSums;
    synchroniser.sumEdgeCopies(edgeSums.add(normalSums).add(faceCounts));
    featureEdgesFinish(exchanged, angle, normalSums, faceCounts, feature);
    forAll(edges, edgei)
    {
        // Where the orientation flips the normals disagree by about 180
        // degrees: the points are misoriented, not on a crease
        if (feature[edgei] && !topology.misoriented(edgei))
        {
            features[edges[edgei].first()] = true;
            features[edges[edgei].second()] = true;
        }
    }
}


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
        pointFields().flags,
        synchroniser.counted(),
        excluded,
        surface.faceGroupStarts()
    );
    const boolList& pointIncluded = inclusion_.pointIncluded();

    // The statistics' local parts
    const FixedList<const scalarField*, 5> quantities
    (
        statisticsFields(pointFields())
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
        pointFields().totalCurvature, pointFields().area, pointIncluded, 0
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
    const label nAggregateSums = aggregateSums.size();
    if (bound_.physical())
    {
        // The faces and points above the limit, counted in the same sum
        const scalar limit = bound_.limit();
        const auto markAbove = [limit]
        (
            const boolUList& included,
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
                    n += 1;
                }
            }
            return n;
        };
        aggregateSums.append
        (
            markAbove
            (
                inclusion_.faceIncluded(), faceTotalCurvature_, faceAboveLimit_
            )
        );
        aggregateSums.append
        (
            markAbove
            (
                pointIncluded, pointFields().totalCurvature, pointAboveLimit_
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


Foam::string Foam::curvatureConstraint::featureCriterion() const
{
    if (featureEdges_)
    {
        // The names unquoted: the string goes into headers and notes
        OStringStream os;
        os  << "within featureDistance " << featureDistance_
            << " of the edges of (";
        forAll(featureFiles_, i)
        {
            os  << (i ? " " : "") << featureFiles_[i].c_str();
        }
        os  << ')';
        return os.str();
    }
    return "featureAngle " + Foam::name(featureAngle_);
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
    findFeatures(surface, points);
    estimator_->estimate
    (
        surface, estimatorGeometry(), points, normalsIntoFluid,
        featurePoints_
    );
    estimateBoundary(surface);
    curvatureKernels::interpolateHangingNodes
    (
        topology.hanging(), points, estimator_->resultToMerge()
    );
    aggregate(surface);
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
