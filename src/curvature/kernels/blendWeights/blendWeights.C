/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "blendWeights.H"
#include "fanWeights.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::scalar Foam::curvatureKernels::ringIndicator::flatness = 1e-4;
const Foam::scalar
    Foam::curvatureKernels::ringIndicator::resolutionFloor = 1e-12;


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::curvatureKernels::linearStep
(
    const scalar x,
    const scalar lower,
    const scalar upper,
    scalar& dSdx
)
{
    const scalar span = upper - lower;
    const scalar t = (x - lower)/span;
    dSdx = (t > 0 && t < 1) ? 6*t*(1 - t)/span : 0;
    return smoothStep(t);
}


Foam::scalar Foam::curvatureKernels::logStep
(
    const scalar x,
    const scalar lower,
    const scalar upper,
    scalar& dSdx
)
{
    const scalar span = log(upper/lower);
    const scalar t = log(x/lower)/span;
    dSdx = (t > 0 && t < 1) ? 6*t*(1 - t)/(span*x) : 0;
    return smoothStep(t);
}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::scalar Foam::curvatureKernels::ringIndicator::lattice
(
    const label n1,
    const label n2
)
{
    // mean xi xi^T over ring 2 / over ring 1 of the lattice
    if (n1 == 6 && n2 == 12)
    {
        return 3.5;
    }
    if (n1 == 8 && n2 == 16)
    {
        return 11.0/3.0;
    }
    return 3.6;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureKernels::ringIndicator::ringIndicator
(
    const UList<point>& y,
    const label end1,
    const vector& normal,
    const scalar H,
    const scalar K
)
:
    y_(y),
    end1_(end1),
    normal_(normal),
    H_(H),
    K_(K),
    valid_(false),
    r_(0),
    c_(0)
{
    const label n1 = end1 - 1;
    const label n2 = y.size() - end1;
    if (n1 < 1 || n2 < 1)
    {
        return;
    }
    // Not over a point with non-finite coordinates (flagged nonFinite):
    // no arithmetic may meet a NaN, which traps where OpenFOAM traps
    for (const point& p : y)
    {
        if
        (
            !std::isfinite(p.x()) || !std::isfinite(p.y())
         || !std::isfinite(p.z())
        )
        {
            return;
        }
    }

    // The ring centroids' offsets and the ring 2 radius
    const point& x = y[0];
    vector a(Zero);
    for (label e = 1; e < end1; ++e)
    {
        a += y[e] - x;
    }
    a /= n1;
    vector b(Zero);
    s2_ = 0;
    for (label e = end1; e < y.size(); ++e)
    {
        b += y[e] - x;
        s2_ += magSqr(y[e] - x);
    }
    b /= n2;
    s2_ /= n2;
    if (!(s2_ > 0))
    {
        return;
    }

    // The non-smooth asymmetry, the anisotropy
    alpha_ = lattice(n1, n2);
    d_ = b - alpha_*a;
    dn_ = d_ & normal;
    dt_ = d_ - dn_*normal;
    I2_ = magSqr(dt_)/s2_;
    u_ = H*H - K;
    v_ = H*H;
    e_ = flatness/s2_;
    D_ = u_*u_ + v_*v_ + e_*e_;
    rho_ = u_*u_/D_;
    g_ = I2_*rho_;

    // The resolution: c = s^2 (k1^2 + k2^2)
    c_ = s2_*(4*H*H - 2*K);
    Q_ = pow4(c_) + resolutionFloor;
    r_ = g_/Q_;
    valid_ = true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::curvatureKernels::ringIndicator::adjoint
(
    const scalar dCdr,
    const scalar dCdc,
    scalar& dCdH,
    scalar& dCdK,
    vector& dCdNormal,
    UList<vector>* dCdy
) const
{
    if (!valid_ || (dCdr == 0 && dCdc == 0))
    {
        return;
    }
    const scalar H = H_;
    const scalar K = K_;
    const scalar dCdg = dCdr/Q_;
    const scalar dCdC = -dCdr*g_*4*pow3(c_)/sqr(Q_) + dCdc;
    dCdH += dCdC*8*H*s2_;
    dCdK -= dCdC*2*s2_;

    const scalar dCdI2 = dCdg*rho_;
    const scalar dCdrho = dCdg*I2_;
    const scalar dCdu = dCdrho*2*u_*(D_ - u_*u_)/sqr(D_);
    const scalar dCdv = -dCdrho*2*v_*u_*u_/sqr(D_);
    const scalar dCde = -dCdrho*2*e_*u_*u_/sqr(D_);
    dCdH += (dCdu + dCdv)*2*H;
    dCdK -= dCdu;

    const vector dCddt = dCdI2*2*dt_/s2_;
    const scalar dCds2 =
        -dCdI2*I2_/s2_ - dCde*e_/s2_ + dCdC*(4*H*H - 2*K);
    const vector dCdd = dCddt - (dCddt & normal_)*normal_;
    dCdNormal -= (dCddt & normal_)*d_ + dn_*dCddt;

    if (dCdy)
    {
        UList<vector>& dCdEntries = *dCdy;
        const point& x = y_[0];
        const label n1 = end1_ - 1;
        const label n2 = y_.size() - end1_;
        vector dCdx(Zero);
        const vector dCda = -alpha_*dCdd/n1;
        for (label e = 1; e < end1_; ++e)
        {
            dCdEntries[e] += dCda;
            dCdx -= dCda;
        }
        for (label e = end1_; e < y_.size(); ++e)
        {
            const vector dCdye = dCdd/n2 + dCds2*2*(y_[e] - x)/n2;
            dCdEntries[e] += dCdye;
            dCdx -= dCdye;
        }
        dCdEntries[0] += dCdx;
    }
}

// ************************************************************************* //
