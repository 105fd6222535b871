/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "covarianceFrame.H"
#include <Eigen/Eigenvalues>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Tangents completing the unit normal n to a right-handed frame
Foam::tensor frameOf(const Foam::vector& n)
{
    using namespace Foam;
    // The coordinate axis least aligned with n
    const vector a =
        (mag(n.x()) <= mag(n.y()) && mag(n.x()) <= mag(n.z()))
      ? vector(1, 0, 0)
      : (mag(n.y()) <= mag(n.z()) ? vector(0, 1, 0) : vector(0, 0, 1));
    vector t1 = a - (a & n)*n;
    t1 /= mag(t1);
    const vector t2 = n ^ t1;
    return tensor(t1, t2, n);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::covarianceFrame::covarianceFrame()
:
    axes_(tensor::I),
    eigenvalues_(Zero),
    eigenvectors_(tensor::I),
    centroid_(Zero),
    valid_(false)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::covarianceFrame::build
(
    const UList<point>& points,
    const labelUList& indices,
    const UList<scalar>& weights,
    const vector& orientation
)
{
    valid_ = false;

    // One pass over the samples, relative to the first (no cancellation
    // of the positions' magnitude): C = sum w d d^T - W c_d c_d^T
    if (indices.empty())
    {
        return false;
    }
    const point& shift = points[indices[0]];
    scalar W = 0;
    vector sum(Zero);
    scalar xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
    forAll(indices, i)
    {
        const vector d(points[indices[i]] - shift);
        const scalar w = weights[i];
        W += w;
        sum += w*d;
        xx += w*d.x()*d.x();
        xy += w*d.x()*d.y();
        xz += w*d.x()*d.z();
        yy += w*d.y()*d.y();
        yz += w*d.y()*d.z();
        zz += w*d.z()*d.z();
    }
    if (!(W > 0))
    {
        return false;
    }
    const vector c(sum/W);
    centroid_ = shift + c;

    Eigen::Matrix3d covariance;
    covariance <<
        xx - W*c.x()*c.x(), xy - W*c.x()*c.y(), xz - W*c.x()*c.z(),
        xy - W*c.x()*c.y(), yy - W*c.y()*c.y(), yz - W*c.y()*c.z(),
        xz - W*c.x()*c.z(), yz - W*c.y()*c.z(), zz - W*c.z()*c.z();
    if (!covariance.allFinite())
    {
        return false;
    }

    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(covariance);
    const Eigen::Vector3d& l = solver.eigenvalues();
    const Eigen::Matrix3d& e = solver.eigenvectors();
    eigenvalues_ = vector(l(0), l(1), l(2));
    eigenvectors_ = tensor
    (
        e(0, 0), e(1, 0), e(2, 0),
        e(0, 1), e(1, 1), e(2, 1),
        e(0, 2), e(1, 2), e(2, 2)
    );

    vector n(e(0, 0), e(1, 0), e(2, 0));
    if ((n & orientation) < 0)
    {
        n = -n;
    }
    axes_ = frameOf(n);

    valid_ =
        l(1) > 1e-12*l(2)
     && l(0) <= 0.5*l(1)
     && (n & orientation) >= 0.1*mag(orientation);
    return valid_;
}


bool Foam::covarianceFrame::build
(
    const vector& normal,
    const vector& orientation
)
{
    eigenvalues_ = Zero;
    centroid_ = Zero;
    const scalar normalMag = mag(normal);
    valid_ = normalMag > 0 && std::isfinite(normalMag);
    if (!valid_)
    {
        return false;
    }
    vector n(normal/normalMag);
    if ((n & orientation) < 0)
    {
        n = -n;
    }
    axes_ = frameOf(n);
    valid_ = (n & orientation) >= 0.1*mag(orientation);
    return valid_;
}


void Foam::covarianceFrame::adjoint
(
    const UList<point>& points,
    const labelUList& indices,
    const UList<scalar>& weights,
    const vector& dCdNormal,
    UList<vector>& dCdx
) const
{
    const vector n(normal());
    tensor G(Zero);
    for (label k = 1; k < 3; ++k)
    {
        const vector ek(eigenvectors_.row(k));
        G -=
            ((ek & dCdNormal)/(eigenvalues_[k] - eigenvalues_[0]))*(ek*n);
    }
    const tensor symmetric(G + G.T());

    forAll(indices, i)
    {
        const label pointi = indices[i];
        dCdx[pointi] += weights[i]*(symmetric & (points[pointi] - centroid_));
    }
}

// ************************************************************************* //
