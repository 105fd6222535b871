/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureConstraint.H"
#include "curvatureFlags.H"
#include "faceInterpolation.H"
#include "pNormAggregate.H"
#include "PstreamReduceOps.H"
#include "BitOps.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::curvatureConstraint::aggregateType>
Foam::curvatureConstraint::aggregateTypeNames
({
    { aggregateType::faces, "faces" },
    { aggregateType::points, "points" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureConstraint::curvatureConstraint(const dictionary& dict)
:
    estimator_(curvatureEstimator::New(dict)),
    p_(dict.getOrDefault<scalar>("p", 3)),
    aggregate_
    (
        aggregateTypeNames.getOrDefault("aggregate", dict, aggregateType::faces)
    ),
    includeBoundary_(dict.getOrDefault<bool>("includeBoundary", false)),
    topology_(nullptr),
    value_(0),
    flagCounts_(curvatureFlags::nFlags, Zero),
    nIncludedPoints_(0),
    nIncludedFaces_(0)
{
    if (!(p_ > 0) || !std::isfinite(p_))
    {
        FatalIOErrorInFunction(dict)
            << "The p-norm exponent p = " << p_ << " must be a finite"
            << " number > 0 (the thesis uses p = 3)"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::curvatureConstraint::keywords() const
{
    wordList names(estimator_->keywords());
    names.append(wordList({"p", "aggregate", "includeBoundary"}));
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

    // Before the results below, which the gradient's evaluations overwrite
    vectorField pointGradient;
    if (gradient)
    {
        pointGradient = finiteDifferenceGradient
        (
            topology, points, synchroniser, normalsIntoFluid
        );
    }

    topology_ = &topology;
    estimator_->estimate
    (
        topology, points, synchroniser, normalsIntoFluid, pointFields_
    );
    synchroniser.useCountedCopyFlags(pointFields_.flags);

    const labelList& flags = pointFields_.flags;
    const label excluded = curvatureFlags::excludedMask(includeBoundary_);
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

    normalisedTotalCurvature_ = areaNormalise
    (
        faceValues(pointFields_.totalCurvature), faceAreas_, totalArea
    );

    value_ =
        aggregate_ == aggregateType::faces
      ? pNorm(normalisedTotalCurvature_, faceIncluded_, p_)
      : pNorm(pointFields_.totalCurvature, pointIncluded_, p_);

    if (!std::isfinite(value_))
    {
        // Unreachable by construction (non-finite points are excluded);
        // kept so that no NaN can reach an optimiser
        value_ = 0;
    }

    pointGradient_.transfer(pointGradient);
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
        curvatureFlags::excludedMask(includeBoundary_)
    );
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
