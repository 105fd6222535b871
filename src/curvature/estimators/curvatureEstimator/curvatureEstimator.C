/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureEstimator.H"
#include "sectionCurvature.H"
#include "curvatureFlags.H"
#include "vertexAreas.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(curvatureEstimator, 0);
    defineRunTimeSelectionTable(curvatureEstimator, dictionary);
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

bool Foam::curvatureEstimator::sectionCurvatures
(
    const patchEdges& edges,
    const label pointi,
    const point& p,
    const vector& normalSum,
    const vector& laplacian,
    const scalar length,
    const vector& tangent,
    const scalar orientation,
    vector& unitNormal,
    scalar& H,
    scalar& K,
    scalar& principal1,
    scalar& principal2
)
{
    using namespace curvatureKernels;

    // The normal of the section curve: in the section (and mirror) planes
    const vector n = edges.sectionNormal(pointi, normalSum, tangent);
    const scalar magN = mag(n);
    if (!(length > 0) || !(magN > 0))
    {
        return false;
    }
    unitNormal = orientation*n/magN;

    const scalar k1 = sectionCurvature(laplacian, unitNormal, length);
    scalar k2 = 0;
    if (edges.kind(pointi) & curvatureFlags::axisymmetric)
    {
        vector unitRadial;
        const scalar r = edges.radial(p, unitRadial);

        // On the axis both directions are meridians; the threshold only
        // keeps 1/r finite (not differentiable there)
        k2 =
            r > 1e-6*length
          ? revolutionCurvature(unitNormal, unitRadial, r)
          : k1;
    }

    H = 0.5*(k1 + k2);
    K = k1*k2;

    // Known here: eq. 5.5 would take them back from H and K through a root
    // that amplifies round-off to its square root at an umbilic (a sphere)
    principal1 = max(k1, k2);
    principal2 = min(k1, k2);
    return true;
}


void Foam::curvatureEstimator::sectionCurvaturesAdjoint
(
    const patchEdges& edges,
    const label pointi,
    const point& p,
    const vector& normalSum,
    const vector& laplacian,
    const scalar length,
    const vector& tangent,
    const scalar orientation,
    const scalar dCdH,
    const scalar dCdK,
    vector& dCdNormalSum,
    vector& dCdLaplacian,
    scalar& dCdLength,
    vector& dCdTangent,
    vector& dCdPoint
)
{
    using namespace curvatureKernels;

    dCdNormalSum = Zero;
    dCdLaplacian = Zero;
    dCdLength = 0;
    dCdTangent = Zero;
    dCdPoint = Zero;

    const vector n = edges.sectionNormal(pointi, normalSum, tangent);
    const scalar magN = mag(n);
    if (!(length > 0) || !(magN > 0))
    {
        return;
    }
    const vector unitNormal = orientation*n/magN;
    const scalar k1 = sectionCurvature(laplacian, unitNormal, length);

    // H = (k1 + k2)/2, K = k1 k2
    scalar k2 = 0;
    vector unitRadial(Zero);
    scalar r = 0;
    const bool axisymmetric = edges.kind(pointi) & curvatureFlags::axisymmetric;
    if (axisymmetric)
    {
        r = edges.radial(p, unitRadial);
        k2 = r > 1e-6*length ? revolutionCurvature(unitNormal, unitRadial, r) : k1;
    }
    scalar dCdk1 = 0.5*dCdH + dCdK*k2;
    const scalar dCdk2 = 0.5*dCdH + dCdK*k1;

    vector dCdUnitNormal(Zero);
    if (axisymmetric)
    {
        if (r > 1e-6*length)
        {
            // k2 = -(n . e_r)/r
            dCdUnitNormal -= dCdk2*unitRadial/r;
            dCdPoint = edges.radialAdjoint
            (
                p,
                dCdk2*(unitNormal & unitRadial)/sqr(r),
                -dCdk2*unitNormal/r
            );
        }
        else
        {
            dCdk1 += dCdk2;
        }
    }

    // k1 = (kappa . n)/L
    dCdLaplacian = dCdk1*unitNormal/length;
    dCdUnitNormal += dCdk1*laplacian/length;
    dCdLength = -dCdk1*k1/length;

    const vector dCdn = unitNormalAdjoint(n, dCdUnitNormal, orientation);
    edges.sectionNormalAdjoint
    (
        pointi, normalSum, tangent, dCdn, dCdNormalSum, dCdTangent
    );
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::curvatureEstimator> Foam::curvatureEstimator::New
(
    const dictionary& dict
)
{
    const word estimatorName
    (
        dict.getOrDefault<word>("estimator", "cotangent")
    );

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

    return cstrIter()(dict);
}


Foam::wordList Foam::curvatureEstimator::names()
{
    return dictionaryConstructorTablePtr_->sortedToc();
}

// ************************************************************************* //
