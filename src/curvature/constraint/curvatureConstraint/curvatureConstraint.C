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
#include "boundaryEstimate.H"
#include "unitConversion.H"
#include "PstreamReduceOps.H"
#include "BitOps.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureConstraint::curvatureConstraint(const dictionary& dict)
:
    estimator_(curvatureEstimator::New(dict)),
    aggregate_(curvatureAggregate::New(dict)),
    includeBoundary_(dict.getOrDefault<bool>("includeBoundary", true)),
    polygons_
    (
        surfaceTopology::polygonTreatmentNames.getOrDefault
        (
            "polygons", dict, surfaceTopology::defaultPolygons
        )
    ),
    sensitivities_(dict.getOrDefault<bool>("sensitivities", false)),
    featureAngle_(dict.getOrDefault<scalar>("featureAngle", 30)),
    excludeFeatures_(dict.getOrDefault<bool>("excludeFeatures", false)),
    topology_(nullptr),
    value_(0),
    flagCounts_(curvatureFlags::nFlags, Zero),
    nIncludedPoints_(0),
    nIncludedFaces_(0)
{
    if (!(featureAngle_ > 0 && featureAngle_ < 180))
    {
        FatalIOErrorInFunction(dict)
            << "The featureAngle " << featureAngle_ << " must lie between 0"
            << " and 180 degrees (default 30, as snappyHexMesh's)"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::curvatureConstraint::keywords() const
{
    wordList names(estimator_->keywords());
    names.append(aggregate_->keywords());
    names.append
    (
        wordList
        ({
            "includeBoundary", "polygons", "sensitivities",
            "featureAngle", "excludeFeatures"
        })
    );
    return names;
}


void Foam::curvatureConstraint::evaluate
(
    const surfaceTopology& topology,
    const pointField& points,
    const pointSynchroniser& synchroniser,
    const bool normalsIntoFluid,
    const bool gradient
)
{
    using namespace curvatureKernels;

    if (topology.polygons() != polygons_)
    {
        FatalErrorInFunction
            << "The topology triangulates polygons by "
            << surfaceTopology::polygonTreatmentNames[topology.polygons()]
            << ", the entry polygons says "
            << surfaceTopology::polygonTreatmentNames[polygons_]
            << ": build it with polygons()" << exit(FatalError);
    }

    topology_ = &topology;
    estimator_->estimate
    (
        topology, points, synchroniser, normalsIntoFluid, pointFields_
    );
    estimateBoundary(topology, synchroniser);
    // Estimator-neutral: from H and K (eqs. 5.5, 5.7)
    principalCurvatures(pointFields_);
    flagFeatures(topology, points, synchroniser);
    synchroniser.useCountedCopyFlags(pointFields_.flags);

    const labelList& flags = pointFields_.flags;
    const label excluded = excludedMask();
    const boolList& counted = synchroniser.counted();

    pointIncluded_.setSize(flags.size());
    labelList countedFlags(flags.size(), Zero);
    forAll(flags, pointi)
    {
        pointIncluded_[pointi] = counted[pointi] && !(flags[pointi] & excluded);
        if (counted[pointi])
        {
            countedFlags[pointi] = flags[pointi];
        }
    }
    flagCounts_ = curvatureFlags::count(countedFlags);
    // The one version-specific call of the library (renamed in v2206)
#if OPENFOAM >= 2206
    Pstream::listCombineReduce(flagCounts_, plusEqOp<label>());
#else
    Pstream::listCombineGather(flagCounts_, plusEqOp<label>());
    Pstream::listCombineScatter(flagCounts_);
#endif
    nIncludedPoints_ = returnReduce(label(BitOps::count(pointIncluded_)), sumOp<label>());

    const faceList& faces = topology.faces();
    faceFlags_.setSize(faces.size());
    forAll(faces, facei)
    {
        label faceFlags = 0;
        for (const label pointi : faces[facei])
        {
            faceFlags |= flags[pointi];
        }
        faceFlags_[facei] = faceFlags;
    }
    faceIncluded_ = includedFaces(faces, flags, excluded);
    nIncludedFaces_ = returnReduce(label(BitOps::count(faceIncluded_)), sumOp<label>());

    faceAreas_.setSize(faces.size());
    forAll(faces, facei)
    {
        const scalar area = faces[facei].mag(points);
        faceAreas_[facei] = std::isfinite(area) ? area : 0;
    }
    const scalar totalArea = gSum(faceAreas_);

    const scalarField faceTotal(faceValues(pointFields_.totalCurvature));
    normalisedTotalCurvature_ = areaNormalise(faceTotal, faceAreas_, totalArea);

    value_ = aggregate_->value
    (
        {faceTotal, faceAreas_, faceIncluded_},
        {pointFields_.totalCurvature, pointFields_.area, pointIncluded_}
    );

    if (!std::isfinite(value_))
    {
        // Unreachable by construction (non-finite points are excluded);
        // kept so that no NaN can reach an optimiser
        value_ = 0;
    }

    if (sensitivities_ || gradient)
    {
        computeGradient(topology, points, synchroniser, normalsIntoFluid);
    }
    else
    {
        pointGradient_.clear();
    }
}


void Foam::curvatureConstraint::computeGradient
(
    const surfaceTopology& topology,
    const pointField& points,
    const pointSynchroniser& synchroniser,
    const bool normalsIntoFluid
)
{
    using namespace curvatureKernels;

    const faceList& faces = topology.faces();
    const labelList& flags = pointFields_.flags;
    const label excluded = excludedMask();

    // The aggregate back to the nodal total curvature, the face areas and
    // the vertex areas
    curvatureAggregate::adjoints dCd;
    aggregate_->gradient
    (
        {faceValues(pointFields_.totalCurvature)(), faceAreas_, faceIncluded_},
        {pointFields_.totalCurvature, pointFields_.area, pointIncluded_},
        value_,
        dCd
    );
    scalarField dCdTotal(dCd.pointValues);
    pointToFaceAdjoint(faces, dCd.faceValues, flags, excluded, dCdTotal);
    const scalarField& dCdFaceAreas = dCd.faceAreas;

    // Eqs. 5.5, 5.7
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
            !sectionPrincipals(flags[pointi])
        );
    }

    estimateBoundaryAdjoint(topology, synchroniser, dCdH, dCdK);

    estimator_->gradient
    (
        topology,
        synchroniser,
        normalsIntoFluid,
        pointFields_,
        dCdH,
        dCdK,
        dCd.pointAreas,
        pointGradient_
    );

    // The face areas' part: this processor's faces, completed over copies
    vectorField areaPart(topology.nPoints(), Zero);
    addFaceAreaGradient(faces, points, dCdFaceAreas, areaPart);
    synchroniser.sumCopies(areaPart);
    pointGradient_ += areaPart;
}


void Foam::curvatureConstraint::estimateBoundary
(
    const surfaceTopology& topology,
    const pointSynchroniser& synchroniser
)
{
    using namespace curvatureKernels;

    const label nPoints = topology.nPoints();
    for (label pass = 0; pass < 2; ++pass)
    {
        scalarField sumH, sumK;
        scalarField& count = boundaryCount_[pass];
        neighbourSums
        (
            pass, topology.faces(), pointFields_.flags,
            pass ? boundaryCount_[0] : scalarField(nPoints, Zero),
            pointFields_.H, pointFields_.K, sumH, sumK, count
        );
        synchroniser.sumCopies(sumH);
        synchroniser.sumCopies(sumK);
        synchroniser.sumCopies(count);

        forAll(count, pointi)
        {
            if (count[pointi] > 0)
            {
                pointFields_.H[pointi] = sumH[pointi]/count[pointi];
                pointFields_.K[pointi] = sumK[pointi]/count[pointi];
            }
        }
    }
}


void Foam::curvatureConstraint::estimateBoundaryAdjoint
(
    const surfaceTopology& topology,
    const pointSynchroniser& synchroniser,
    scalarField& dCdH,
    scalarField& dCdK
) const
{
    using namespace curvatureKernels;

    // The passes in reverse: a target's dC/dH, dC/dK (complete) go to the
    // points it took its values from
    const label nPoints = topology.nPoints();
    for (label pass = 1; pass >= 0; --pass)
    {
        const scalarField& count = boundaryCount_[pass];
        scalarField dCdHTarget(nPoints, Zero);
        scalarField dCdKTarget(nPoints, Zero);
        forAll(count, pointi)
        {
            if (count[pointi] > 0)
            {
                dCdHTarget[pointi] = dCdH[pointi];
                dCdKTarget[pointi] = dCdK[pointi];
                dCdH[pointi] = 0;
                dCdK[pointi] = 0;
            }
        }
        synchroniser.sumCopies(dCdHTarget);
        synchroniser.sumCopies(dCdKTarget);
        neighbourSumsAdjoint
        (
            pass, topology.faces(), pointFields_.flags,
            pass ? boundaryCount_[0] : scalarField(nPoints, Zero),
            count, dCdHTarget, dCdKTarget, dCdH, dCdK
        );
    }
}


Foam::label Foam::curvatureConstraint::excludedMask() const
{
    return
        curvatureFlags::excludedMask(includeBoundary_)
      | (excludeFeatures_ ? label(curvatureFlags::feature) : label(0));
}


void Foam::curvatureConstraint::flagFeatures
(
    const surfaceTopology& topology,
    const pointField& points,
    const pointSynchroniser& synchroniser
)
{
    using namespace curvatureKernels;

    vectorField sums;
    scalarField nFaces;
    edgeNormalSums(topology, points, sums, nFaces);
    synchroniser.sumEdgeCopies(sums);
    synchroniser.sumEdgeCopies(nFaces);
    const boolList feature
    (
        featureEdges(sums, nFaces, degToRad(featureAngle_))
    );
    const edgeList& edges = topology.edges();
    forAll(edges, edgei)
    {
        if (feature[edgei])
        {
            pointFields_.flags[edges[edgei].first()] |= curvatureFlags::feature;
            pointFields_.flags[edges[edgei].second()] |= curvatureFlags::feature;
        }
    }
}


Foam::tmp<Foam::scalarField> Foam::curvatureConstraint::faceValues
(
    const scalarUList& pointValues
) const
{
    return curvatureKernels::pointToFace
    (
        topology_->faces(),
        pointValues,
        pointFields_.flags,
        excludedMask()
    );
}


Foam::scalar Foam::curvatureConstraint::maximum() const
{
    return aggregate_->maximum
    (
        {faceValues(pointFields_.totalCurvature)(), faceAreas_, faceIncluded_},
        {pointFields_.totalCurvature, pointFields_.area, pointIncluded_}
    );
}


Foam::tmp<Foam::scalarField>
Foam::curvatureConstraint::normalSensitivity() const
{
    const faceList& faces = topology_->faces();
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


Foam::curvatureConstraint::statistics
Foam::curvatureConstraint::pointStatistics(const scalarUList& values) const
{
    scalar minValue = GREAT;
    scalar maxValue = -GREAT;
    scalar sum = 0;
    forAll(values, pointi)
    {
        if (pointIncluded_[pointi])
        {
            minValue = min(minValue, values[pointi]);
            maxValue = max(maxValue, values[pointi]);
            sum += values[pointi];
        }
    }
    reduce(minValue, minOp<scalar>());
    reduce(maxValue, maxOp<scalar>());
    reduce(sum, sumOp<scalar>());

    if (nIncludedPoints_ == 0)
    {
        return statistics(Zero);
    }
    return statistics({minValue, maxValue, sum/nIncludedPoints_});
}

// ************************************************************************* //
