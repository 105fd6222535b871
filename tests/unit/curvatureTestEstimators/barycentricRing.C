/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "barycentricRing.H"
#include "laplaceBeltrami.H"
#include "angleDefect.H"
#include "curvatureFlags.H"
#include "resetList.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureEstimators
{
    defineTypeNameAndDebug(barycentricRing, 0);
    addToRunTimeSelectionTable(curvatureEstimator, barycentricRing, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

typedef dualNumber<9> cornerDual;

//- One triangle's parts for its corners: A/3, N/3, the Laplacian fluxes
//  (eq. 2.35) and the angles, in the scalar type of the corners
template<class Type>
static bool triangleParts
(
    const triple<triple<Type>>& c,
    triple<Type>& area,
    triple<triple<Type>>& normal,
    triple<triple<Type>>& laplacian,
    triple<Type>& angle
)
{
    const triangleShapeOf<Type> shape
    (
        triangleShapeOf<Type>::of(c[0], c[1], c[2])
    );
    if (!isValid(shape))
    {
        return false;
    }
    curvatureKernels::laplacianFluxes(c, shape, laplacian);
    for (label i = 0; i < 3; ++i)
    {
        area[i] = shape.area/3;
        angle[i] = shape.angle[i];
        for (label m = 0; m < 3; ++m)
        {
            normal[i][m] = shape.areaVector[m]/3;
        }
    }
    return true;
}


template<class Type>
static triple<triple<Type>> cornersOf
(
    const triFace& tri,
    const pointField& points
)
{
    triple<triple<Type>> c;
    for (label k = 0; k < 3; ++k)
    {
        for (label m = 0; m < 3; ++m)
        {
            c[k][m] = Type(points[tri[k]][m]);
        }
    }
    return c;
}

} // End namespace Foam


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureEstimators::barycentricRing::barycentricRing
(
    const dictionary& dict
)
:
    curvatureEstimator(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::curvatureEstimators::barycentricRing::keywords() const
{
    return wordList({"estimator"});
}


Foam::string
Foam::curvatureEstimators::barycentricRing::description() const
{
    return "barycentricRing (a test estimator: cotangent Laplacian and"
        " angle defect over barycentric areas)";
}


void Foam::curvatureEstimators::barycentricRing::accumulate
(
    const curvatureSurface& surface,
    const surfaceGeometry&,
    const pointField& points,
    fieldBundle& ownSums
)
{
    const surfaceTopology& topology = surface.topology();
    if (topology.nVirtualPoints() || topology.weightedFaces().size())
    {
        FatalErrorInFunction
            << "barycentricRing handles triangles and quadrilaterals only"
            << exit(FatalError);
    }
    points_ = points;
    const label nPoints = topology.nPoints();
    resetList(area_, nPoints);
    resetList(normalSum_, nPoints);
    resetList(degenerate_, nPoints);
    resetList(laplacian_, nPoints);
    resetList(angleSum_, nPoints);

    forAll(topology.triangles(), trii)
    {
        const triFace& tri = topology.triangles()[trii];
        const scalar w = topology.triangleWeights()[trii];
        triple<scalar> area, angle;
        triple<triple<scalar>> normal, laplacian;
        if
        (
            !triangleParts
            (
                cornersOf<scalar>(tri, points), area, normal, laplacian, angle
            )
        )
        {
            for (const label pointi : tri)
            {
                degenerate_[pointi] += 1;
            }
            continue;
        }
        for (label i = 0; i < 3; ++i)
        {
            area_[tri[i]] += w*area[i];
            angleSum_[tri[i]] += w*angle[i];
            for (direction m = 0; m < 3; ++m)
            {
                normalSum_[tri[i]][m] += w*normal[i][m];
                laplacian_[tri[i]][m] += w*laplacian[i][m];
            }
        }
    }
    ownSums.add(laplacian_).add(angleSum_);
}


void Foam::curvatureEstimators::barycentricRing::curvatures
(
    const boolList& wanted,
    scalarField& H,
    scalarField& K
) const
{
    const nodalCurvature& result = partialResult();
    forAll(wanted, pointi)
    {
        if (wanted[pointi])
        {
            // Eqs. 2.38, 3.7
            H[pointi] = curvatureKernels::meanCurvature
            (
                laplacian_[pointi], result.normal[pointi], area_[pointi]
            );
            K[pointi] = curvatureKernels::gaussCurvature
            (
                angleSum_[pointi], area_[pointi],
                result.flags[pointi] & curvatureFlags::boundary
            );
        }
    }
}


void Foam::curvatureEstimators::barycentricRing::curvaturesAdjoint
(
    const boolList& wanted,
    const scalarField& dCdH,
    const scalarField& dCdK,
    vectorField& dCdUnitNormal,
    scalarField& dCdArea,
    fieldBundle& dCdOwnSums
) const
{
    resetList(dCdLaplacian_, wanted.size());
    resetList(dCdAngleSum_, wanted.size());
    forAll(wanted, pointi)
    {
        if (!wanted[pointi])
        {
            continue;
        }
        scalar dAreaH, dAreaK;
        curvatureKernels::meanCurvatureAdjoint
        (
            laplacian_[pointi], result().normal[pointi], area_[pointi],
            dCdH[pointi], dCdLaplacian_[pointi], dCdUnitNormal[pointi], dAreaH
        );
        curvatureKernels::gaussCurvatureAdjoint
        (
            result().K[pointi], area_[pointi], dCdK[pointi],
            dCdAngleSum_[pointi], dAreaK
        );
        dCdArea[pointi] += dAreaH + dAreaK;
    }
    dCdOwnSums.add(dCdLaplacian_).add(dCdAngleSum_);
}


void Foam::curvatureEstimators::barycentricRing::accumulateAdjoint
(
    const curvatureSurface& surface,
    const surfaceGeometry&,
    const pointField&,
    const scalarField& dCdArea,
    const vectorField& dCdNormalSum,
    vectorField& dCdx
) const
{
    const surfaceTopology& topology = surface.topology();
    forAll(topology.triangles(), trii)
    {
        const triFace& tri = topology.triangles()[trii];
        const scalar w = topology.triangleWeights()[trii];
        triple<triple<cornerDual>> c;
        for (label k = 0; k < 3; ++k)
        {
            for (label m = 0; m < 3; ++m)
            {
                c[k][m] = cornerDual::variable(points_[tri[k]][m], 3*k + m);
            }
        }
        triple<cornerDual> area, angle;
        triple<triple<cornerDual>> normal, laplacian;
        if (!triangleParts(c, area, normal, laplacian, angle))
        {
            continue;
        }
        for (label i = 0; i < 3; ++i)
        {
            const label pointi = tri[i];
            for (label input = 0; input < 9; ++input)
            {
                scalar d =
                    dCdArea[pointi]*area[i].d[input]
                  + dCdAngleSum_[pointi]*angle[i].d[input];
                for (direction m = 0; m < 3; ++m)
                {
                    d +=
                        dCdNormalSum[pointi][m]*normal[i][m].d[input]
                      + dCdLaplacian_[pointi][m]*laplacian[i][m].d[input];
                }
                dCdx[tri[input/3]][input % 3] += w*d;
            }
        }
    }
}

// ************************************************************************* //
