/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "cotangent.H"
#include "curvatureFlags.H"
#include "vertexAreas.H"
#include "laplaceBeltrami.H"
#include "angleDefect.H"
#include "principalCurvatures.H"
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

    geometry_.update(topology, points);
    scheme_->shares(geometry_, shares_);

    accumulateVertexAreas(topology, geometry_, shares_, area_, normalSum_);
    accumulateLaplacian(topology, points, geometry_, laplacian_);
    accumulateAngles(topology, geometry_, angleSum_);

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

    const triFaceList& triangles = topology.triangles();
    forAll(triangles, trii)
    {
        if (!geometry_.valid()[trii])
        {
            for (const label pointi : triangles[trii])
            {
                flags[pointi] |= curvatureFlags::degenerate;
            }
        }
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

    principalCurvatures(result);
}

// ************************************************************************* //
