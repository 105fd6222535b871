/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sectionPlanes.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sectionPlanes::sectionPlanes()
:
    axis_(Zero),
    axisPoint_(Zero)
{}


Foam::sectionPlanes::sectionPlanes
(
    labelList&& kinds,
    List<vectorList>&& planes,
    tensorField&& rotations,
    const vector& axis,
    const point& axisPoint
)
:
    kinds_(std::move(kinds)),
    planes_(std::move(planes)),
    rotations_(std::move(rotations)),
    axis_(axis),
    axisPoint_(axisPoint)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::sectionPlanes::sectionBasis
(
    const label pointi,
    vectorList& basis
) const
{
    // The span of the plane normals (Gram-Schmidt)
    const vectorList& normals = planes_[pointi];
    basis.setSize(normals.size());
    label nBasis = 0;
    for (const vector& m : normals)
    {
        vector b(m);
        for (label i = 0; i < nBasis; ++i)
        {
            b -= (b & basis[i])*basis[i];
        }
        const scalar magB = mag(b);
        if (magB > 1e-12)
        {
            basis[nBasis++] = b/magB;
        }
    }
    basis.setSize(nBasis);
    return nBasis;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::sectionPlanes::sectionNormal
(
    const label pointi,
    const vector& v,
    const vector& t
) const
{
    if (planes_.empty())
    {
        return v;
    }

    vector result(rotations_.empty() ? v : (rotations_[pointi] & v));

    vectorList basis;
    sectionBasis(pointi, basis);
    for (const vector& b : basis)
    {
        result -= (result & b)*b;
    }

    // Within the one section plane: normal to the section's tangent
    if (basis.size() == 1)
    {
        const vector tInPlane = t - (t & basis[0])*basis[0];
        const scalar magT = mag(tInPlane);
        if (magT > VSMALL)
        {
            result -= (result & tInPlane)/sqr(magT)*tInPlane;
        }
    }
    return result;
}


void Foam::sectionPlanes::sectionNormalAdjoint
(
    const label pointi,
    const vector& v,
    const vector& t,
    const vector& dCdNormal,
    vector& dCdv,
    vector& dCdt
) const
{
    dCdt = Zero;
    if (planes_.empty())
    {
        dCdv = dCdNormal;
        return;
    }

    vectorList basis;
    sectionBasis(pointi, basis);
    const auto planeProjection = [&basis](vector u)
    {
        for (const vector& b : basis)
        {
            u -= (u & b)*b;
        }
        return u;
    };

    // n = u - (u . tau^) tau^ with u = P R v and tau = P t (one plane), or
    // n = u (two planes); P symmetric, tau^ in the plane
    vector dCdu(dCdNormal);
    if (basis.size() == 1)
    {
        const vector u(planeProjection(rotations_.empty() ? v : (rotations_[pointi] & v)));
        const vector tau(planeProjection(t));
        const scalar magT = mag(tau);
        if (magT > VSMALL)
        {
            const vector unitTau = tau/magT;
            dCdu = dCdNormal - (dCdNormal & unitTau)*unitTau;
            const vector dCdUnitTau =
                -((dCdNormal & unitTau)*u + (u & unitTau)*dCdNormal);
            dCdt = planeProjection
            (
                (dCdUnitTau - (dCdUnitTau & unitTau)*unitTau)/magT
            );
        }
    }
    dCdv = planeProjection(dCdu);
    if (!rotations_.empty())
    {
        dCdv = dCdv & rotations_[pointi];
    }
}


Foam::scalar Foam::sectionPlanes::radial
(
    const point& p,
    vector& unitRadial
) const
{
    vector d = p - axisPoint_;
    d -= (d & axis_)*axis_;
    const scalar r = mag(d);
    unitRadial = r > VSMALL ? d/r : vector::zero;
    return r;
}


Foam::vector Foam::sectionPlanes::radialAdjoint
(
    const point& p,
    const scalar dCdr,
    const vector& dCdUnitRadial
) const
{
    vector unitRadial;
    const scalar r = radial(p, unitRadial);
    if (!(r > VSMALL))
    {
        return Zero;
    }
    // d = (I - a a)(p - o), r = |d|, e_r = d/r
    vector dCdd =
        dCdr*unitRadial
      + (dCdUnitRadial - (dCdUnitRadial & unitRadial)*unitRadial)/r;
    return dCdd - (dCdd & axis_)*axis_;
}

// ************************************************************************* //
