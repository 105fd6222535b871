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
#include "sectionCurvature.H"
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


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureEstimators::cotangent::cotangent(const dictionary& dict)
:
    curvatureEstimator(dict),
    schemeName_(dict.getOrDefault<word>("scheme", "SGAC")),
    scheme_(areaScheme::New(schemeName_, dict))
{}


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


void Foam::curvatureEstimators::cotangent::estimate
(
    const surfaceTopology& topology,
    const pointField& points,
    const pointSynchroniser& synchroniser,
    const bool normalsIntoFluid,
    curvatureFields& result
)
{
    using namespace curvatureKernels;

    // The triangles run over the points and the polygons' virtual centres
    topology.extendPoints(points, extendedPoints_);
    fanWeights(topology, extendedPoints_, weights_, withoutValidFan_);
    assemble(topology);

    // A centre belongs to one face on one processor: eliminated here, so
    // the sums over processors see only real points
    topology.restrictSums(area_);
    topology.restrictSums(normalSum_);
    topology.restrictSums(laplacian_);
    restrictAngleSums(topology, angleSum_);

    synchroniser.sum(area_);
    synchroniser.sum(normalSum_);
    synchroniser.sum(laplacian_);
    synchroniser.sum(angleSum_);

    const patchEdges& edges = synchroniser.edges();
    accumulateSection
    (
        edges.sectionEdges(), points,
        sectionLaplacian_, sectionLength_, sectionTangent_
    );
    synchroniser.sum(sectionLaplacian_);
    synchroniser.sum(sectionLength_);
    synchroniser.sum(sectionTangent_);

    const label nPoints = topology.nPoints();
    result.resize(nPoints);
    labelList& flags = result.flags;
    flags = topology.pointFlags();

    forAll(points, pointi)
    {
        flags[pointi] |= edges.kind(pointi);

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

    // A point of an invalid triangle is degenerate (not if the triangle
    // has no weight: a fan that validFans leaves out); a centre's triangle
    // makes its whole face so, since the centre's sums reach every point
    labelList triangleFlags(topology.nExtendedPoints(), Zero);
    const triFaceList& triangles = topology.triangles();
    forAll(triangles, trii)
    {
        if (!validTriangles_[trii] && weights_[trii] > 0)
        {
            for (const label pointi : triangles[trii])
            {
                triangleFlags[pointi] |= curvatureFlags::degenerate;
            }
        }
    }
    topology.restrictFlags(triangleFlags);
    forAll(flags, pointi)
    {
        flags[pointi] |= triangleFlags[pointi];
    }

    synchroniser.combineFlags(flags);

    // Patch convention: the node normal points out of the fluid
    const scalar orientation = normalsIntoFluid ? -1 : 1;

    for (label pointi = 0; pointi < nPoints; ++pointi)
    {
        if (flags[pointi] & curvatureFlags::noCurvature)
        {
            continue;
        }

        const scalar A = area_[pointi];
        const scalar normalMag = mag(normalSum_[pointi]);

        if (!(A > 0) || !(normalMag > 0))
        {
            flags[pointi] |= curvatureFlags::nonPositiveArea;
            continue;
        }

        vector unitNormal = orientation*normalSum_[pointi]/normalMag;
        scalar H = 0;
        scalar K = 0;
        scalar k1 = 0;
        scalar k2 = 0;
        bool valid = true;
        if (flags[pointi] & curvatureFlags::section)
        {
            // A section swept along a direction the mesh does not resolve
            valid = sectionCurvatures
            (
                edges, pointi, points[pointi], normalSum_[pointi],
                sectionLaplacian_[pointi], sectionLength_[pointi],
                sectionTangent_[pointi], orientation, unitNormal,
                H, K, k1, k2
            );
        }
        else
        {
            H = meanCurvature(laplacian_[pointi], unitNormal, A);
            K = gaussCurvature
            (
                angleSum_[pointi],
                A,
                flags[pointi] & curvatureFlags::boundary
            );
        }

        if (!valid || !std::isfinite(H) || !std::isfinite(K))
        {
            flags[pointi] |= curvatureFlags::degenerate;
            continue;
        }

        result.H[pointi] = H;
        result.K[pointi] = K;
        result.k1[pointi] = k1;
        result.k2[pointi] = k2;
        result.normal[pointi] = unitNormal;
        result.area[pointi] = A;
    }
}


Foam::triple<Foam::triple<Foam::scalar>>
Foam::curvatureEstimators::cotangent::corners(const triFace& tri) const
{
    return triple<triple<scalar>>
    ({
        asTriple(extendedPoints_[tri[0]]),
        asTriple(extendedPoints_[tri[1]]),
        asTriple(extendedPoints_[tri[2]])
    });
}


void Foam::curvatureEstimators::cotangent::assemble
(
    const surfaceTopology& topology
)
{
    const triFaceList& triangles = topology.triangles();
    const label nExtended = topology.nExtendedPoints();

    area_.setSize(nExtended);
    normalSum_.setSize(nExtended);
    laplacian_.setSize(nExtended);
    angleSum_.setSize(nExtended);
    area_ = Zero;
    normalSum_ = Zero;
    laplacian_ = Zero;
    angleSum_ = Zero;
    validTriangles_.setSize(triangles.size());

    forAll(triangles, trii)
    {
        const triFace& tri = triangles[trii];
        const cotangentElement<scalar> element(corners(tri), *scheme_);
        validTriangles_[trii] = element.valid && !withoutValidFan_[trii];
        if (!validTriangles_[trii])
        {
            continue;
        }

        const scalar w = weights_[trii];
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
}


void Foam::curvatureEstimators::cotangent::gradient
(
    const surfaceTopology& topology,
    const pointSynchroniser& synchroniser,
    const bool normalsIntoFluid,
    const curvatureFields& result,
    const scalarField& dCdH,
    const scalarField& dCdK,
    const scalarField& dCdArea,
    vectorField& dCdx
) const
{
    using namespace curvatureKernels;

    // Every copy of a point computed H, K and A_M from the same completed
    // sums: the adjoint of those sums is the total over the copies
    scalarField dCdHTotal(dCdH);
    scalarField dCdKTotal(dCdK);
    scalarField dCdAreaTotal(dCdArea);
    synchroniser.sumCopies(dCdHTotal);
    synchroniser.sumCopies(dCdKTotal);
    synchroniser.sumCopies(dCdAreaTotal);

    // Adjoints of the per-point sums (eqs. 2.38, 3.7, n_M = N_M/|N_M|;
    // the section's at the points of 2D and axisymmetric sections)
    const label nPoints = topology.nPoints();
    const scalar orientation = normalsIntoFluid ? -1 : 1;
    const patchEdges& edges = synchroniser.edges();
    // A_M is the completed area sum itself
    scalarField dCdAreaSum(nPoints, Zero);
    vectorField dCdNormalSum(nPoints, Zero);
    vectorField dCdLaplacian(nPoints, Zero);
    scalarField dCdAngleSum(nPoints, Zero);
    vectorField dCdSectionLaplacian(nPoints, Zero);
    scalarField dCdSectionLength(nPoints, Zero);
    vectorField dCdSectionTangent(nPoints, Zero);
    // The dependence on a point's own position, counted by one copy
    vectorField dCdOwnPosition(nPoints, Zero);

    forAll(dCdAreaSum, pointi)
    {
        if (!std::isfinite(result.H[pointi]) || !(result.area[pointi] > 0))
        {
            // No curvature computed there: the point's values are constants
            continue;
        }
        dCdAreaSum[pointi] = dCdAreaTotal[pointi];
        if (result.flags[pointi] & curvatureFlags::section)
        {
            vector dCdPoint;
            sectionCurvaturesAdjoint
            (
                edges, pointi, extendedPoints_[pointi], normalSum_[pointi],
                sectionLaplacian_[pointi], sectionLength_[pointi],
                sectionTangent_[pointi], orientation,
                dCdHTotal[pointi], dCdKTotal[pointi],
                dCdNormalSum[pointi], dCdSectionLaplacian[pointi],
                dCdSectionLength[pointi], dCdSectionTangent[pointi], dCdPoint
            );
            if (synchroniser.counted()[pointi])
            {
                dCdOwnPosition[pointi] = dCdPoint;
            }
            continue;
        }
        const scalar A = area_[pointi];

        vector dCdUnitNormal;
        scalar dCdAreaOfH;
        meanCurvatureAdjoint
        (
            laplacian_[pointi],
            result.normal[pointi],
            A,
            dCdHTotal[pointi],
            dCdLaplacian[pointi],
            dCdUnitNormal,
            dCdAreaOfH
        );
        dCdNormalSum[pointi] =
            unitNormalAdjoint
            (
                normalSum_[pointi], dCdUnitNormal, orientation
            );

        scalar dCdAreaOfK;
        gaussCurvatureAdjoint
        (
            result.K[pointi],
            A,
            dCdKTotal[pointi],
            dCdAngleSum[pointi],
            dCdAreaOfK
        );
        dCdAreaSum[pointi] += dCdAreaOfH + dCdAreaOfK;
    }

    // The mirror images of the rings: every local part of a sum entered
    // it also mirrored (the copies' parts entered it once: no sum here)
    edges.mirror(dCdAreaSum);
    edges.mirror(dCdNormalSum);
    edges.mirror(dCdLaplacian);
    edges.mirror(dCdAngleSum);
    edges.mirror(dCdSectionLaplacian);
    edges.mirror(dCdSectionLength);
    edges.mirror(dCdSectionTangent);

    // The virtual centres: restrictSums' adjoint is the prolongation (the
    // angle sums' shift by 2 pi is a constant)
    scalarField dCdAreaExt;
    vectorField dCdNormalExt;
    vectorField dCdLaplacianExt;
    scalarField dCdAngleExt;
    topology.prolong(dCdAreaSum, dCdAreaExt);
    topology.prolong(dCdNormalSum, dCdNormalExt);
    topology.prolong(dCdLaplacian, dCdLaplacianExt);
    topology.prolong(dCdAngleSum, dCdAngleExt);

    // Each element's vector-Jacobian product, and dC/dw of its weight
    const triFaceList& triangles = topology.triangles();
    vectorField dCdxExt(topology.nExtendedPoints(), Zero);
    scalarList dCdWeights(triangles.size(), Zero);

    forAll(triangles, trii)
    {
        if (!validTriangles_[trii])
        {
            continue;
        }
        const triFace& tri = triangles[trii];

        // The element depends on its edge vectors only: seeded on the two
        // from the first corner, which is then the origin
        const triple<triple<scalar>> x(corners(tri));
        triple<triple<triangleDual>> seeded;
        for (label cmpt = 0; cmpt < 3; ++cmpt)
        {
            seeded[0][cmpt] = 0;
            for (label corner = 1; corner < 3; ++corner)
            {
                seeded[corner][cmpt] = triangleDual::variable
                (
                    x[corner][cmpt] - x[0][cmpt], 3*(corner - 1) + cmpt
                );
            }
        }
        const cotangentElement<triangleDual> element(seeded, *scheme_);
        const scalar w = weights_[trii];

        for (label i = 0; i < 3; ++i)
        {
            const label pointi = tri[i];
            const vector& dN = dCdNormalExt[pointi];
            const vector& dL = dCdLaplacianExt[pointi];

            dCdWeights[trii] +=
                dCdAreaExt[pointi]*element.area[i].v
              + dCdAngleExt[pointi]*element.angle[i].v;
            for (direction cmpt = 0; cmpt < 3; ++cmpt)
            {
                dCdWeights[trii] +=
                    dN[cmpt]*element.normal[i][cmpt].v
                  + dL[cmpt]*element.laplacian[i][cmpt].v;
            }

            for (label input = 0; input < 6; ++input)
            {
                scalar sum =
                    dCdAreaExt[pointi]*element.area[i].d[input]
                  + dCdAngleExt[pointi]*element.angle[i].d[input];
                for (direction cmpt = 0; cmpt < 3; ++cmpt)
                {
                    sum +=
                        dN[cmpt]*element.normal[i][cmpt].d[input]
                      + dL[cmpt]*element.laplacian[i][cmpt].d[input];
                }
                // d/d(x_k - x_0): to x_k, and minus to x_0
                dCdxExt[tri[1 + input/3]][input % 3] += w*sum;
                dCdxExt[tri[0]][input % 3] -= w*sum;
            }
        }
    }

    // The shape-weighted faces' weights depend on the points too
    fanWeightsAdjoint(topology, extendedPoints_, dCdWeights, dCdxExt);

    // The centres' positions are the prolongation of the points: its
    // adjoint is the restriction
    topology.restrictSums(dCdxExt);
    dCdx.transfer(dCdxExt);

    // The section edges' sums, and the points' own positions
    accumulateSectionAdjoint
    (
        edges.sectionEdges(), extendedPoints_,
        dCdSectionLaplacian, dCdSectionLength, dCdSectionTangent, dCdx
    );
    dCdx += dCdOwnPosition;

    // This processor's triangles gave its part; the copies add up
    synchroniser.sumCopies(dCdx);
}

// ************************************************************************* //
