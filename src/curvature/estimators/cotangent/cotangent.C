/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "cotangent.H"
#include "cotangentElement.H"
#include "fanWeights.H"
#include "curvatureFlags.H"
#include "resetList.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureEstimators
{
    defineTypeNameAndDebug(cotangent, 0);
    addToRunTimeSelectionTable(curvatureEstimator, cotangent, dictionary);
}
}

const Foam::word Foam::curvatureEstimators::cotangent::defaultScheme("SGAC");


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureEstimators::cotangent::cotangent(const dictionary& dict)
:
    curvatureEstimator(dict),
    schemeName_(dict.getOrDefault<word>("scheme", defaultScheme)),
    scheme_(areaScheme::New(schemeName_, dict))
{
    // The utilities' -estimatorCoeffs gives every estimator its
    // <estimator>Coeffs: the cotangent has none, and nobody would read it
    const word coeffsName(typeName + "Coeffs");
    if (dict.found(coeffsName))
    {
        FatalIOErrorInFunction(dict)
            << "The cotangent estimator has no coefficients (" << coeffsName
            << ", -estimatorCoeffs): its area scheme is the scheme entry"
            << " (-scheme), the scheme's coefficients " << schemeName_
            << "Coeffs" << nl << "Valid entries: "
            << flatOutput(keywords()) << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::curvatureEstimators::cotangent::keywords() const
{
    return wordList({"estimator", "scheme", schemeName_ + "Coeffs"});
}


Foam::string Foam::curvatureEstimators::cotangent::description() const
{
    return "cotangent Laplace-Beltrami and angle defect, area scheme "
        + schemeName_;
}


Foam::triple<Foam::triple<Foam::scalar>>
Foam::curvatureEstimators::cotangent::corners
(
    const triFace& tri,
    const pointField& cornerPoints
) const
{
    return triple<triple<scalar>>
    ({
        asTriple(cornerPoints[tri[0]]),
        asTriple(cornerPoints[tri[1]]),
        asTriple(cornerPoints[tri[2]])
    });
}


void Foam::curvatureEstimators::cotangent::accumulate
(
    const curvatureSurface& surface,
    const surfaceGeometry& geometry,
    const pointField& points,
    fieldBundle& ownSums
)
{
    using namespace curvatureKernels;

    const surfaceTopology& topology = surface.topology();

    // The triangles run over the points and the polygons' virtual centres
    if (topology.nVirtualPoints())
    {
        topology.extendPoints(points, extendedPoints_);
    }
    else
    {
        extendedPoints_.clear();
    }
    const pointField& cornerPoints = this->cornerPoints(topology, points);
    if (topology.weightedFaces().empty())
    {
        weights_.clear();
        withoutValidFan_.clear();
    }
    else
    {
        fanWeights
        (
            topology, geometry, cornerPoints, weights_, withoutValidFan_
        );
    }
    const scalarList& weights = triangleWeights(topology);

    const triFaceList& triangles = topology.triangles();
    const label nExtended = topology.nExtendedPoints();
    resetList(area_, nExtended);
    resetList(normalSum_, nExtended);
    resetList(laplacian_, nExtended);
    resetList(angleSum_, nExtended);
    resetList(degenerate_, nExtended);
    validTriangles_.setSize(triangles.size());

    forAll(triangles, trii)
    {
        const triFace& tri = triangles[trii];
        const cotangentElement<scalar> element
        (
            corners(tri, cornerPoints), *scheme_
        );
        validTriangles_[trii] =
            element.valid
         && !(withoutValidFan_.size() && withoutValidFan_[trii]);
        if (!validTriangles_[trii])
        {
            // A point of an invalid triangle is degenerate (not if the
            // triangle has no weight: a fan that validFans leaves out)
            if (weights[trii] > 0)
            {
                for (const label pointi : tri)
                {
                    degenerate_[pointi] += 1;
                }
            }
            continue;
        }

        const scalar w = weights[trii];
        for (label i = 0; i < 3; ++i)
        {
            const label pointi = tri[i];
            area_[pointi] += w*element.area[i];
            angleSum_[pointi] += w*element.angle[i];
            for (direction cmpt = 0; cmpt < 3; ++cmpt)
            {
                normalSum_[pointi][cmpt] += w*element.normal[i][cmpt];
                laplacian_[pointi][cmpt] += w*element.laplacian[i][cmpt];
            }
        }
    }

    // A centre belongs to one face on one processor: eliminated here, so
    // the sums over processors see only real points (a centre's invalid
    // triangle makes its whole face degenerate)
    topology.restrictSums(area_);
    topology.restrictSums(normalSum_);
    topology.restrictSums(laplacian_);
    restrictAngleSums(topology, angleSum_);
    topology.restrictSums(degenerate_);

    ownSums.add(laplacian_).add(angleSum_);
}


void Foam::curvatureEstimators::cotangent::curvatures
(
    const boolList& wanted,
    scalarField& H,
    scalarField& K
) const
{
    using namespace curvatureKernels;

    const nodalCurvature& result = partialResult();
    forAll(wanted, pointi)
    {
        if (wanted[pointi])
        {
            H[pointi] = meanCurvature
            (
                laplacian_[pointi], result.normal[pointi], area_[pointi]
            );
            K[pointi] = gaussCurvature
            (
                angleSum_[pointi],
                area_[pointi],
                result.flags[pointi] & curvatureFlags::boundary
            );
        }
    }
}


void Foam::curvatureEstimators::cotangent::curvaturesAdjoint
(
    const boolList& wanted,
    const scalarField& dCdH,
    const scalarField& dCdK,
    vectorField& dCdUnitNormal,
    scalarField& dCdArea,
    fieldBundle& dCdOwnSums
) const
{
    using namespace curvatureKernels;

    const nodalCurvature& estimate = result();
    resetList(dCdLaplacian_, wanted.size());
    resetList(dCdAngleSum_, wanted.size());
    forAll(wanted, pointi)
    {
        if (!wanted[pointi])
        {
            continue;
        }
        const scalar A = area_[pointi];

        // Added to, as the contract says (an owner estimator, blended,
        // has its own part of dC/dn_M there)
        scalar dCdAreaOfH;
        vector dCdUnitNormalOfH;
        meanCurvatureAdjoint
        (
            laplacian_[pointi],
            estimate.normal[pointi],
            A,
            dCdH[pointi],
            dCdLaplacian_[pointi],
            dCdUnitNormalOfH,
            dCdAreaOfH
        );
        dCdUnitNormal[pointi] += dCdUnitNormalOfH;

        scalar dCdAreaOfK;
        gaussCurvatureAdjoint
        (
            estimate.K[pointi],
            A,
            dCdK[pointi],
            dCdAngleSum_[pointi],
            dCdAreaOfK
        );
        dCdArea[pointi] += dCdAreaOfH + dCdAreaOfK;
    }
    dCdOwnSums.add(dCdLaplacian_).add(dCdAngleSum_);
}


void Foam::curvatureEstimators::cotangent::accumulateAdjoint
(
    const curvatureSurface& surface,
    const surfaceGeometry& geometry,
    const pointField& points,
    const scalarField& dCdArea,
    const vectorField& dCdNormalSum,
    vectorField& dCdx
) const
{
    using namespace curvatureKernels;

    const surfaceTopology& topology = surface.topology();

    // The virtual centres: restrictSums' adjoint is the prolongation (the
    // angle sums' shift by 2 pi is a constant); without centres (the
    // common case) the adjoints as they are, no copies
    const bool withCentres = topology.nVirtualPoints();
    scalarField dCdAreaExt;
    vectorField dCdNormalExt;
    vectorField dCdLaplacianExt;
    scalarField dCdAngleExt;
    vectorField dCdxExt;
    if (withCentres)
    {
        topology.prolong(dCdArea, dCdAreaExt);
        topology.prolong(dCdNormalSum, dCdNormalExt);
        topology.prolong(dCdLaplacian_, dCdLaplacianExt);
        topology.prolong(dCdAngleSum_, dCdAngleExt);
        dCdxExt.setSize(topology.nExtendedPoints(), Zero);
    }
    const scalarField& dCdA = withCentres ? dCdAreaExt : dCdArea;
    const vectorField& dCdN = withCentres ? dCdNormalExt : dCdNormalSum;
    const vectorField& dCdL = withCentres ? dCdLaplacianExt : dCdLaplacian_;
    const scalarField& dCdTheta = withCentres ? dCdAngleExt : dCdAngleSum_;
    vectorField& dCdCornerPoints = withCentres ? dCdxExt : dCdx;

    // Each element's vector-Jacobian product, and dC/dw of its weight
    // where the weights depend on the points (shape-weighted faces)
    const triFaceList& triangles = topology.triangles();
    const pointField& cornerPoints = this->cornerPoints(topology, points);
    const scalarList& weights = triangleWeights(topology);
    const bool pointWeights = !topology.weightedFaces().empty();
    scalarList dCdWeights(pointWeights ? triangles.size() : 0, Zero);
    triple<vector> dCdCorners;

    forAll(triangles, trii)
    {
        if (!validTriangles_[trii])
        {
            continue;
        }
        const triFace& tri = triangles[trii];
        const scalar dCdw = cotangentElement<scalar>::vectorJacobianProduct
        (
            corners(tri, cornerPoints),
            *scheme_,
            weights[trii],
            triple<scalar>({dCdA[tri[0]], dCdA[tri[1]], dCdA[tri[2]]}),
            triple<vector>({dCdN[tri[0]], dCdN[tri[1]], dCdN[tri[2]]}),
            triple<vector>({dCdL[tri[0]], dCdL[tri[1]], dCdL[tri[2]]}),
            triple<scalar>
            ({dCdTheta[tri[0]], dCdTheta[tri[1]], dCdTheta[tri[2]]}),
            dCdCorners
        );
        if (pointWeights)
        {
            dCdWeights[trii] = dCdw;
        }
        for (label i = 0; i < 3; ++i)
        {
            dCdCornerPoints[tri[i]] += dCdCorners[i];
        }
    }

    // The shape-weighted faces' weights depend on the points too
    if (pointWeights)
    {
        fanWeightsAdjoint
        (
            topology, geometry, cornerPoints, dCdWeights, dCdCornerPoints
        );
    }

    // The centres' positions are the prolongation of the points: its
    // adjoint is the restriction
    if (withCentres)
    {
        topology.restrictSums(dCdxExt);
        dCdx += dCdxExt;
    }
}

// ************************************************************************* //
