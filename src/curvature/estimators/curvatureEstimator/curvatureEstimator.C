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


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- What both sweeps know of a section point
struct sectionPoint
{
    bool valid;
    vector normal;          // the section normal, not normalised
    vector unitNormal;      // times the orientation
    scalar k1;              // of the section curve
    scalar k2;              // of the revolution (k1 on the axis, 0 in 2D)
    bool revolution;        // k2 from the revolution (off the axis)
    scalar r;               // distance to the wedge's axis
    vector unitRadial;
};


static sectionPoint sectionOf
(
    const edgeCompletion& edges,
    const label pointi,
    const point& p,
    const vector& normalSum,
    const vector& laplacian,
    const scalar length,
    const vector& tangent,
    const scalar orientation
)
{
    using namespace curvatureKernels;

    sectionPoint s;
    s.valid = false;
    s.k1 = s.k2 = s.r = 0;
    s.revolution = false;
    s.unitRadial = s.unitNormal = Zero;

    // The normal of the section curve: in the section (and mirror) planes
    s.normal = edges.sectionNormal(pointi, normalSum, tangent);
    const scalar magN = mag(s.normal);
    if (!(length > 0) || !(magN > 0))
    {
        return s;
    }
    s.valid = true;
    s.unitNormal = orientation*s.normal/magN;
    s.k1 = sectionCurvature(laplacian, s.unitNormal, length);

    if (edges.kind(pointi) & curvatureFlags::axisymmetric)
    {
        s.r = edges.radial(p, s.unitRadial);

        // On the axis both directions are meridians; the threshold only
        // keeps 1/r finite (not differentiable there)
        s.revolution = s.r > 1e-6*length;
        s.k2 =
            s.revolution
          ? revolutionCurvature(s.unitNormal, s.unitRadial, s.r)
          : s.k1;
    }
    return s;
}

} // End namespace Foam


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

bool Foam::curvatureEstimator::sectionCurvatures
(
    const edgeCompletion& edges,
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
    const sectionPoint s
    (
        sectionOf
        (
            edges, pointi, p, normalSum, laplacian, length, tangent,
            orientation
        )
    );
    if (!s.valid)
    {
        return false;
    }
    unitNormal = s.unitNormal;
    H = 0.5*(s.k1 + s.k2);
    K = s.k1*s.k2;

    // Known here: eq. 5.5 would take them back from H and K through a root
    // that amplifies round-off to its square root at an umbilic (a sphere)
    principal1 = max(s.k1, s.k2);
    principal2 = min(s.k1, s.k2);
    return true;
}


void Foam::curvatureEstimator::sectionCurvaturesAdjoint
(
    const edgeCompletion& edges,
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

    const sectionPoint s
    (
        sectionOf
        (
            edges, pointi, p, normalSum, laplacian, length, tangent,
            orientation
        )
    );
    if (!s.valid)
    {
        return;
    }

    // H = (k1 + k2)/2, K = k1 k2
    scalar dCdk1 = 0.5*dCdH + dCdK*s.k2;
    const scalar dCdk2 = 0.5*dCdH + dCdK*s.k1;

    vector dCdUnitNormal(Zero);
    if (s.revolution)
    {
        // k2 = -(n . e_r)/r
        dCdUnitNormal -= dCdk2*s.unitRadial/s.r;
        dCdPoint = edges.radialAdjoint
        (
            p,
            dCdk2*(s.unitNormal & s.unitRadial)/sqr(s.r),
            -dCdk2*s.unitNormal/s.r
        );
    }
    else if (edges.kind(pointi) & curvatureFlags::axisymmetric)
    {
        // On the axis k2 = k1
        dCdk1 += dCdk2;
    }

    // k1 = (kappa . n)/L
    dCdLaplacian = dCdk1*s.unitNormal/length;
    dCdUnitNormal += dCdk1*laplacian/length;
    dCdLength = -dCdk1*s.k1/length;

    const vector dCdn = unitNormalAdjoint(s.normal, dCdUnitNormal, orientation);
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
