/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sectionCurvature.H"
#include "curvatureFlags.H"
#include "unitVector.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- What both sweeps know of a section point
struct sectionGeometry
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


static sectionGeometry sectionOf
(
    const sectionPlanes& sections,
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

    sectionGeometry s;
    s.valid = false;
    s.k1 = s.k2 = s.r = 0;
    s.revolution = false;
    s.unitRadial = s.unitNormal = Zero;

    // The normal of the section curve: in the section (and mirror) planes
    s.normal = sections.sectionNormal(pointi, normalSum, tangent);
    const scalar magN = mag(s.normal);
    if (!(length > 0) || !(magN > 0))
    {
        return s;
    }
    s.valid = true;
    s.unitNormal = orientation*s.normal/magN;
    s.k1 = sectionCurvature(laplacian, s.unitNormal, length);

    if (sections.kind(pointi) & curvatureFlags::axisymmetric)
    {
        s.r = sections.radial(p, s.unitRadial);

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


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::curvatureKernels::accumulateSection
(
    const edgeList& sectionEdges,
    const pointField& points,
    vectorField& laplacian,
    scalarField& length,
    vectorField& tangent
)
{
    laplacian.setSize(points.size());
    length.setSize(points.size());
    tangent.setSize(points.size());
    laplacian = Zero;
    length = Zero;
    tangent = Zero;

    for (const edge& e : sectionEdges)
    {
        const vector d = points[e.second()] - points[e.first()];
        const scalar magD = mag(d);
        if (!(magD > 0))
        {
            continue;
        }

        // The 1D analogue of eq. 2.35: the unit vector towards each end
        laplacian[e.first()] += d/magD;
        laplacian[e.second()] -= d/magD;
        length[e.first()] += 0.5*magD;
        length[e.second()] += 0.5*magD;

        // The circle's tangent (see the header), into and out of the edge
        tangent[e.first()] += d/sqr(magD);
        tangent[e.second()] += d/sqr(magD);
    }
}


void Foam::curvatureKernels::accumulateSectionAdjoint
(
    const edgeList& sectionEdges,
    const pointField& points,
    const vectorField& dCdLaplacian,
    const scalarField& dCdLength,
    const vectorField& dCdTangent,
    vectorField& dCdx
)
{
    for (const edge& e : sectionEdges)
    {
        const label a = e.first();
        const label b = e.second();
        const vector d = points[b] - points[a];
        const scalar magD = mag(d);
        if (!(magD > 0))
        {
            continue;
        }
        const vector unitD = d/magD;

        // d/dd of d/|d|, |d|/2 and d/|d|^2, each symmetric
        const vector dLap = dCdLaplacian[a] - dCdLaplacian[b];
        const vector dTan = dCdTangent[a] + dCdTangent[b];
        const vector dCdd =
            (dLap - (dLap & unitD)*unitD)/magD
          + 0.5*(dCdLength[a] + dCdLength[b])*unitD
          + (dTan - 2*(dTan & unitD)*unitD)/sqr(magD);

        dCdx[b] += dCdd;
        dCdx[a] -= dCdd;
    }
}


bool Foam::curvatureKernels::sectionPointCurvature
(
    const sectionPlanes& sections,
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
    scalar& k1,
    scalar& k2
)
{
    const sectionGeometry s
    (
        sectionOf
        (
            sections, pointi, p, normalSum, laplacian, length, tangent,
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
    k1 = max(s.k1, s.k2);
    k2 = min(s.k1, s.k2);
    return true;
}


void Foam::curvatureKernels::sectionPointCurvatureAdjoint
(
    const sectionPlanes& sections,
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
    dCdNormalSum = Zero;
    dCdLaplacian = Zero;
    dCdLength = 0;
    dCdTangent = Zero;
    dCdPoint = Zero;

    const sectionGeometry s
    (
        sectionOf
        (
            sections, pointi, p, normalSum, laplacian, length, tangent,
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
        dCdPoint = sections.radialAdjoint
        (
            p,
            dCdk2*(s.unitNormal & s.unitRadial)/sqr(s.r),
            -dCdk2*s.unitNormal/s.r
        );
    }
    else if (sections.kind(pointi) & curvatureFlags::axisymmetric)
    {
        // On the axis k2 = k1
        dCdk1 += dCdk2;
    }

    // k1 = (kappa . n)/L
    dCdLaplacian = dCdk1*s.unitNormal/length;
    dCdUnitNormal += dCdk1*laplacian/length;
    dCdLength = -dCdk1*s.k1/length;

    const vector dCdn =
        unitVector::adjoint(s.normal, orientation*dCdUnitNormal);
    sections.sectionNormalAdjoint
    (
        pointi, normalSum, tangent, dCdn, dCdNormalSum, dCdTangent
    );
}


// ************************************************************************* //
