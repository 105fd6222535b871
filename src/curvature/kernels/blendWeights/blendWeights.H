/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

Namespace
    Foam::curvatureKernels

Description
    The weights of the blended estimator (blendedCurvature, whose header
    gives what each measures and why) as pure functions of their inputs,
    each with its derivatives, so that they can be checked on their own
    (Test-curvatureDerivatives) and the estimator keeps only how they
    combine:
    -# linearStep, logStep: the C1 step S(t) = 3 t^2 - 2 t^3 on [0, 1]
       of t = (x - lower)/(upper - lower) and of t = log(x/lower)/
       log(upper/lower);
    -# ringIndicator: the ring's asymmetry that is not smooth, weighed by
       the anisotropy and the resolution,
       \verbatim
           a   = mean_{ring 1} y_j - x,   b = mean_{ring 2} y_j - x
           s^2 = mean_{ring 2} |y_j - x|^2
           I^2 = |(1 - n n).(b - alpha a)|^2/s^2
           u   = H^2 - K,   v = H^2,   e = flatness/s^2
           rho = u^2/(u^2 + v^2 + e^2)
           c   = s^2 (4 H^2 - 2 K)
           r   = I^2 rho/(c^4 + resolutionFloor)
       \endverbatim
       with alpha of the lattice whose rings 1 and 2 have the ring's
       sizes (ringIndicator::lattice), its value (r, c) and, split from
       it, its adjoint.

SourceFiles
    blendWeights.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureKernels_blendWeights_H
#define curvatureKernels_blendWeights_H

#include "pointField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureKernels
{

//- S((x - lower)/(upper - lower)), 0 below lower, 1 above upper, and dS/dx
scalar linearStep
(
    const scalar x,
    const scalar lower,
    const scalar upper,
    scalar& dSdx
);

//- S(log(x/lower)/log(upper/lower)) for x > 0, and dS/dx
scalar logStep
(
    const scalar x,
    const scalar lower,
    const scalar upper,
    scalar& dSdx
);


/*---------------------------------------------------------------------------*\
                        Class ringIndicator Declaration
\*---------------------------------------------------------------------------*/

class ringIndicator
{
    // Private Data

        //- The entries of rings 0-2 (the point first; a view of the
        //  caller's, which must outlive the adjoint) and the end of ring
        //  1 in them
        const UList<point> y_;
        const label end1_;

        //- The inputs
        const vector normal_;
        const scalar H_;
        const scalar K_;

        //- Intermediate values of the reverse sweep
        scalar alpha_;
        vector d_;
        scalar dn_;
        vector dt_;
        scalar s2_;
        scalar I2_;
        scalar u_;
        scalar v_;
        scalar e_;
        scalar D_;
        scalar rho_;
        scalar g_;
        scalar Q_;

        //- The results
        bool valid_;
        scalar r_;
        scalar c_;


public:

    //- The anisotropy's curvature floor times s^2
    static const scalar flatness;

    //- Added to c^4 (the flat surface's)
    static const scalar resolutionFloor;

    //- alpha: the ratio of mean xi xi^T over ring 2 and over ring 1 of the
    //  lattice whose rings 1 and 2 have n1 and n2 points (3.5 for the
    //  triangular, 11/3 for the square, 3.6 otherwise)
    static scalar lattice(const label n1, const label n2);


    // Constructors

        //- From the entries y of rings 0-2 (y[0] the point, ring 1 from 1
        //  to end1), the unit normal and H, K
        ringIndicator
        (
            const UList<point>& y,
            const label end1,
            const vector& normal,
            const scalar H,
            const scalar K
        );


    // Member Functions

        //- False without ring 1 or 2, with a zero ring radius or a
        //  non-finite entry
        bool valid() const
        {
            return valid_;
        }

        //- r
        scalar value() const
        {
            return r_;
        }

        //- c, the resolution
        scalar resolution() const
        {
            return c_;
        }

        //- Add the adjoint of dCdr r + dCdc c to dCdH, dCdK, dCdNormal
        //  and, with dCdy non-null, to the entries' adjoint (the same
        //  size as y)
        void adjoint
        (
            const scalar dCdr,
            const scalar dCdc,
            scalar& dCdH,
            scalar& dCdK,
            vector& dCdNormal,
            UList<vector>* dCdy
        ) const;
};


} // End namespace curvatureKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
