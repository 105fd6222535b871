/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureEstimator.H"
#include "sectionCurvature.H"
#include "faceShape.H"
#include "principalCurvatures.H"
#include "curvatureFlags.H"
#include "unitVector.H"
#include "resetList.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(curvatureEstimator, 0);
    defineRunTimeSelectionTable(curvatureEstimator, dictionary);
}

const Foam::word Foam::curvatureEstimator::defaultName("blended");


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::curvatureEstimator::sectionPoint
(
    const edgeCompletion& completion,
    const label pointi,
    const point& p,
    vector& unitNormal,
    scalar& H,
    scalar& K,
    scalar& k1,
    scalar& k2
) const
{
    return curvatureKernels::sectionPointCurvature
    (
        completion.sections(), pointi, p, normalSum_[pointi],
        sectionLaplacian_[pointi],
        sectionLength_[pointi], sectionTangent_[pointi], orientation_,
        unitNormal, H, K, k1, k2
    );
}


void Foam::curvatureEstimator::sectionPointAdjoint
(
    const edgeCompletion& completion,
    const label pointi,
    const point& p,
    const scalar dCdH,
    const scalar dCdK,
    vector& dCdNormalSum,
    vector& dCdLaplacian,
    scalar& dCdLength,
    vector& dCdTangent,
    vector& dCdPoint
) const
{
    curvatureKernels::sectionPointCurvatureAdjoint
    (
        completion.sections(), pointi, p, normalSum_[pointi],
        sectionLaplacian_[pointi],
        sectionLength_[pointi], sectionTangent_[pointi], orientation_,
        dCdH, dCdK, dCdNormalSum, dCdLaplacian, dCdLength, dCdTangent,
        dCdPoint
    );
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::curvatureEstimator::curvaturesOf
(
    curvatureEstimator& member,
    const boolList& wanted,
    scalarField& H,
    scalarField& K
) const
{
    curvaturesOf(member, wanted, area_, normalSum_, H, K);
}


void Foam::curvatureEstimator::curvaturesOf
(
    curvatureEstimator& member,
    const boolList& wanted,
    const scalarField& memberArea,
    const vectorField& memberNormalSum,
    scalarField& H,
    scalarField& K
) const
{
    member.orientation_ = orientation_;
    member.result_ = result_;
    member.area_ = memberArea;
    member.normalSum_ = memberNormalSum;
    forAll(wanted, pointi)
    {
        if (wanted[pointi])
        {
            member.result_.area[pointi] = memberArea[pointi];
            member.result_.normal[pointi] =
                orientation_*memberNormalSum[pointi]
               /mag(memberNormalSum[pointi]);
        }
    }
    member.curvatures(wanted, H, K);
    forAll(wanted, pointi)
    {
        if (wanted[pointi])
        {
            member.result_.H[pointi] = H[pointi];
            member.result_.K[pointi] = K[pointi];
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureEstimator::curvatureEstimator(const dictionary&)
:
    orientation_(1)
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::curvatureEstimator> Foam::curvatureEstimator::New
(
    const dictionary& dict
)
{
    const word estimatorName(selectedName(dict));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(estimatorName);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "curvature estimator",
            estimatorName,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    // A scheme beside another estimator: the cotangent was meant (a
    // template's estimator entry overridden by scheme=SGAC) or the
    // blend's partner (blendedCoeffs)
    const word cotangentName("cotangent");
    if
    (
        estimatorName != cotangentName
     && dict.found("scheme", keyType::LITERAL)
    )
    {
        FatalIOErrorInFunction(dict)
            << "Entry scheme (" << dict.get<word>("scheme", keyType::LITERAL)
            << ") is the area scheme of the cotangent estimator, which it"
            << " selects where no estimator is given; here estimator is "
            << estimatorName << nl
            << "For the cotangent: estimator " << cotangentName
            << " (or no estimator entry); for the cotangent partner of"
            << " estimator blended: blendedCoeffs { scheme ...; }" << nl
            << exit(FatalIOError);
    }

    return cstrIter()(dict);
}


Foam::word Foam::curvatureEstimator::selectedName(const dictionary& dict)
{
    // The scheme is the cotangent estimator's: a thesis dictionary
    // (scheme SGAC;) keeps the thesis's estimator
    return dict.getOrDefault<word>
    (
        "estimator",
        dict.found("scheme", keyType::LITERAL) ? word("cotangent") : defaultName
    );
}


Foam::wordList Foam::curvatureEstimator::names()
{
    return dictionaryConstructorTablePtr_->sortedToc();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::curvatureEstimator::estimate
(
    const curvatureSurface& surface,
    const surfaceGeometry& geometry,
    const pointField& points,
    const bool normalsIntoFluid,
    const boolList& features
)
{
    using namespace curvatureKernels;

    // Patch convention: the node normal points out of the fluid
    orientation_ = normalsIntoFluid ? -1 : 1;
    diagnosed_ = false;

    const edgeCompletion& completion = surface.completion();
    const label nPoints = surface.nPoints();

    result_.resize(nPoints);
    labelList& flags = result_.flags;
    flags = surface.topology().pointFlags();
    forAll(points, pointi)
    {
        flags[pointi] |= completion.kind(pointi);

        const point& p = points[pointi];
        if
        (
            !std::isfinite(p.x())
         || !std::isfinite(p.y())
         || !std::isfinite(p.z())
        )
        {
            flags[pointi] |= curvatureFlags::nonFinite;
        }
    }

    // Every ring sum of a point, the estimator's and the sections', over
    // processors and mirrors in one exchange
    fieldBundle sums;
    accumulate(surface, geometry, points, sums);
    resetList(featureCount_, nPoints);
    forAll(features, pointi)
    {
        featureCount_[pointi] = features[pointi];
    }
    // A face with a collapsed edge is degenerate whatever the estimator
    // (one of positive area too: the fit would take its points as
    // samples, where the cotangent has a zero-area triangle)
    resetList(obtuseFaces_, nPoints);
    resetList(stretchedFaces_, nPoints);
    faceShape::countAtPoints
    (
        surface.topology().conformingFaces(), geometry.shapes(),
        obtuseFaces_, stretchedFaces_, degenerate_
    );
    sums.add(area_).add(normalSum_).add(degenerate_)
        .add(featureCount_).add(obtuseFaces_).add(stretchedFaces_);
    if (completion.hasSections())
    {
        accumulateSection
        (
            completion.sectionEdges(), points,
            sectionLaplacian_, sectionLength_, sectionTangent_
        );
        sums.add(sectionLaplacian_).add(sectionLength_).add(sectionTangent_);
    }
    else
    {
        // A 3D wall (the common case): no point is a section point
        sectionLaplacian_.clear();
        sectionLength_.clear();
        sectionTangent_.clear();
    }
    surface.completeRingSums(sums);

    // A mirror doubles the count of invalid elements: still > 0
    boolList& wanted = wanted_;
    resetList(wanted, nPoints);
    estimated_.setSize(nPoints);
    estimated_ = false;
    estimatedFromRings_.setSize(nPoints);
    estimatedFromRings_ = false;
    for (label pointi = 0; pointi < nPoints; ++pointi)
    {
        if (degenerate_[pointi] > 0)
        {
            flags[pointi] |= curvatureFlags::degenerate;
        }
        if (featureCount_[pointi] > 0)
        {
            flags[pointi] |= curvatureFlags::feature;
        }
        // A section point's curvature is its section curve's: the shapes
        // of its faces (a 2D case's strips) say nothing of it
        if (!(flags[pointi] & curvatureFlags::section))
        {
            if (obtuseFaces_[pointi] > 0)
            {
                flags[pointi] |= curvatureFlags::obtuse;
            }
            if (stretchedFaces_[pointi] > 0)
            {
                flags[pointi] |= curvatureFlags::stretched;
            }
        }
        // A hanging node is no sample: the constraint interpolates it
        if
        (
            flags[pointi]
          & (curvatureFlags::noCurvature | curvatureFlags::hangingNode)
        )
        {
            continue;
        }
        const scalar A = area_[pointi];
        const scalar normalMag = mag(normalSum_[pointi]);
        if (!(A > 0))
        {
            flags[pointi] |= curvatureFlags::nonPositiveArea;
            continue;
        }
        if (!(normalMag > curvatureFlags::foldTolerance*A))
        {
            flags[pointi] |= curvatureFlags::folded;
            continue;
        }
        result_.area[pointi] = A;
        result_.normal[pointi] = orientation_*normalSum_[pointi]/normalMag;
        wanted[pointi] = !(flags[pointi] & curvatureFlags::section);
    }

    scalarField& H = wantedH_;
    scalarField& K = wantedK_;
    resetList(H, nPoints);
    resetList(K, nPoints);
    curvatures(wanted, H, K);

    for (label pointi = 0; pointi < nPoints; ++pointi)
    {
        if (!(result_.area[pointi] > 0))
        {
            continue;
        }

        scalar k1 = 0;
        scalar k2 = 0;
        bool valid = true;
        if (wanted[pointi])
        {
            valid = std::isfinite(H[pointi]) && std::isfinite(K[pointi]);
            if (valid && principalCurvatures
                (
                    H[pointi], K[pointi], result_.area[pointi], k1, k2
                ))
            {
                flags[pointi] |= curvatureFlags::umbilicClamped;
            }
        }
        else
        {
            // A section swept along a direction the mesh does not resolve
            valid = sectionPoint
            (
                completion, pointi, points[pointi], result_.normal[pointi],
                H[pointi], K[pointi], k1, k2
            );
            valid = valid && std::isfinite(H[pointi]) && std::isfinite(K[pointi]);
        }

        if (!valid)
        {
            flags[pointi] |= curvatureFlags::degenerate;
            result_.area[pointi] = 0;
            result_.normal[pointi] = Zero;
            continue;
        }

        estimated_[pointi] = true;
        estimatedFromRings_[pointi] = wanted[pointi];
        result_.H[pointi] = H[pointi];
        result_.K[pointi] = K[pointi];
        result_.k1[pointi] = k1;
        result_.k2[pointi] = k2;
        result_.totalCurvature[pointi] = totalCurvature(k1, k2);
    }
}


void Foam::curvatureEstimator::pointDiagnostics::reset(const label n)
{
    resetList(fittedShare, n);
    resetList(fitDegree, n);
    resetList(fitRings, n);
    resetList(fitResidual, n);
    resetList(fitCondition, n);
    resetList(direction1, n);
    resetList(direction2, n);
}


const Foam::curvatureEstimator::pointDiagnostics&
Foam::curvatureEstimator::diagnostics() const
{
    if (!diagnosed_)
    {
        diagnostics_.reset(result_.size());
        diagnose(diagnostics_);
        diagnosed_ = true;
    }
    return diagnostics_;
}


void Foam::curvatureEstimator::gradient
(
    const curvatureSurface& surface,
    const surfaceGeometry& geometry,
    const pointField& points,
    const scalarField& dCdH,
    const scalarField& dCdK,
    const scalarField& dCdArea,
    vectorField& dCdx
) const
{
    const label nPoints = surface.nPoints();
    const edgeCompletion& completion = surface.completion();
    const boolList& counted = surface.synchroniser().counted();

    // Every copy of a point computed its values from the same completed
    // sums: their adjoint is the total over the copies
    scalarField dCdHTotal(dCdH);
    scalarField dCdKTotal(dCdK);
    scalarField dCdAreaTotal(dCdArea.size() ? dCdArea : scalarField(nPoints, Zero));
    {
        fieldBundle copies;
        surface.synchroniser().sumCopies
        (
            copies.add(dCdHTotal).add(dCdKTotal).add(dCdAreaTotal)
        );
    }
    forAll(estimated_, pointi)
    {
        if (!estimated_[pointi])
        {
            // No curvature computed there: its values are constants
            dCdHTotal[pointi] = 0;
            dCdKTotal[pointi] = 0;
            dCdAreaTotal[pointi] = 0;
        }
    }

    const boolList& wanted = estimatedFromRings_;

    // The estimator's sums, then the base's: A_M, n_M
    vectorField dCdUnitNormal(nPoints, Zero);
    fieldBundle dCdSums;
    curvaturesAdjoint
    (
        wanted, dCdHTotal, dCdKTotal, dCdUnitNormal, dCdAreaTotal, dCdSums
    );

    vectorField dCdNormalSum(nPoints, Zero);
    const label nSectionPoints = completion.hasSections() ? nPoints : 0;
    vectorField dCdSectionLaplacian(nSectionPoints, Zero);
    scalarField dCdSectionLength(nSectionPoints, Zero);
    vectorField dCdSectionTangent(nSectionPoints, Zero);
    // The dependence on a point's own position, counted by one copy
    vectorField dCdOwnPosition(nSectionPoints, Zero);
    forAll(estimated_, pointi)
    {
        if (wanted[pointi])
        {
            dCdNormalSum[pointi] = unitVector::adjoint
            (
                normalSum_[pointi], orientation_*dCdUnitNormal[pointi]
            );
        }
        else if (estimated_[pointi])
        {
            vector dCdPoint;
            sectionPointAdjoint
            (
                completion, pointi, points[pointi],
                dCdHTotal[pointi], dCdKTotal[pointi],
                dCdNormalSum[pointi], dCdSectionLaplacian[pointi],
                dCdSectionLength[pointi], dCdSectionTangent[pointi], dCdPoint
            );
            if (counted[pointi])
            {
                dCdOwnPosition[pointi] = dCdPoint;
            }
        }
    }

    // The mirror images of the rings: every local part of a sum entered
    // it also mirrored (the copies' parts entered it once: no sum here)
    dCdSums.add(dCdAreaTotal).add(dCdNormalSum);
    if (completion.hasSections())
    {
        dCdSums.add(dCdSectionLaplacian).add(dCdSectionLength)
            .add(dCdSectionTangent);
    }
    for (scalarField& values : dCdSums.scalars)
    {
        completion.mirror(values);
    }
    for (vectorField& values : dCdSums.vectors)
    {
        completion.mirror(values);
    }

    resetList(dCdx, nPoints);
    accumulateAdjoint
    (
        surface, geometry, points, dCdAreaTotal, dCdNormalSum, dCdx
    );

    // The section edges' sums, and the points' own positions
    if (completion.hasSections())
    {
        curvatureKernels::accumulateSectionAdjoint
        (
            completion.sectionEdges(), points,
            dCdSectionLaplacian, dCdSectionLength, dCdSectionTangent, dCdx
        );
        dCdx += dCdOwnPosition;
    }

    // This processor's elements gave its part; the copies add up
    surface.synchroniser().sumCopies(dCdx);
}

// ************************************************************************* //
