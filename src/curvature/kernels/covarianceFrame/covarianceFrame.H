/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

Class
    Foam::covarianceFrame

Description
    The local frame of a set of weighted samples from their covariance
    (principal component analysis, as CGAL's Monge_via_jet_fitting takes
    its fitting frame): with c = sum w_i p_i/sum w_i and
    C = sum w_i (p_i - c)(p_i - c)^T, the normal n is the eigenvector of the
    smallest eigenvalue, turned so that n . orientation > 0; the tangents
    t1, t2 complete it to a right-handed orthonormal frame (t1 x t2 = n).

    n is a smooth function of the points while the smallest eigenvalue is
    simple.  Its derivative (Magnus, "On differentiating eigenvalues and
    eigenvectors", Econometric Theory 1 (1985), thm. 1):
    dn = -(C - l_0 I)^+ dC n = -sum_k e_k (e_k . dC n)/(l_k - l_0), k = 1, 2;
    the reverse sweep turns dC/dn into dC/dp_i = w_i (G + G^T)(p_i - c),
    G = -sum_k (e_k . dC/dn)/(l_k - l_0) e_k n^T (the centroid's own
    derivative drops out, sum w_i (p_i - c) = 0).  The tangents' choice is
    not differentiated: the callers' results do not depend on it (a fit
    over the full polynomial space of a degree is invariant to rotations
    about n).

    The frame is rejected (valid() false) where the samples do not span a
    plane (l_1 <= 1e-12 l_2), where no plane dominates (l_0 > l_1/2: n is
    ill-defined) or where n is nearly perpendicular to the orientation
    (|n . o| < 0.1 |o|).

SourceFiles
    covarianceFrame.C

\*---------------------------------------------------------------------------*/

#ifndef covarianceFrame_H
#define covarianceFrame_H

#include "tensor.H"
#include "point.H"
#include "UList.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class covarianceFrame Declaration
\*---------------------------------------------------------------------------*/

class covarianceFrame
{
    // Private Data

        //- Rows t1, t2, n
        tensor axes_;

        //- Eigenvalues, ascending
        vector eigenvalues_;

        //- Their eigenvectors, as rows
        tensor eigenvectors_;

        //- The weighted centroid
        point centroid_;

        bool valid_;


public:

    // Constructors

        covarianceFrame();


    // Member Functions

        //- The frame of the samples points[indices[i]] with weights
        //  weights[i]; false if rejected
        bool build
        (
            const UList<point>& points,
            const labelUList& indices,
            const UList<scalar>& weights,
            const vector& orientation
        );

        //- The frame with this normal (turned towards the orientation),
        //  without a covariance (its adjoint is the caller's)
        bool build(const vector& normal, const vector& orientation);

        //- Add dC/dp of the samples to dCdx[indices[i]] from dC/dn
        void adjoint
        (
            const UList<point>& points,
            const labelUList& indices,
            const UList<scalar>& weights,
            const vector& dCdNormal,
            UList<vector>& dCdx
        ) const;

        //- Rows t1, t2, n: local coordinates are axes() & (p - origin)
        const tensor& axes() const { return axes_; }

        //- The unit normal
        vector normal() const { return axes_.z(); }

        //- Eigenvalues of the covariance, ascending
        const vector& eigenvalues() const { return eigenvalues_; }

        bool valid() const { return valid_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
