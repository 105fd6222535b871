/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

\*---------------------------------------------------------------------------*/

#include "cotangentProbe.H"
#include "mathematicalConstants.H"
#include "error.H"

#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The ring sums of one point
struct ringSums
{
    double laplacian[3] = {0, 0, 0};
    double normal[3] = {0, 0, 0};
    double area = 0;
    double angles = 0;
};


//- The corner triangle (i, j, k) of weight w at point i (the formulas of
//  cotangentProbe.H)
inline void addCorner
(
    const double* xi,
    const double* xj,
    const double* xk,
    const double w,
    ringSums& sums
)
{
    const double a[3] = {xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2]};
    const double b[3] = {xk[0] - xi[0], xk[1] - xi[1], xk[2] - xi[2]};
    const double c[3] = {xk[0] - xj[0], xk[1] - xj[1], xk[2] - xj[2]};
    const double n[3] =
    {
        a[1]*b[2] - a[2]*b[1],
        a[2]*b[0] - a[0]*b[2],
        a[0]*b[1] - a[1]*b[0]
    };
    const double T = std::sqrt(n[0]*n[0] + n[1]*n[1] + n[2]*n[2]);
    const double ab = a[0]*b[0] + a[1]*b[1] + a[2]*b[2];
    const double halfCotJ = -0.5*(a[0]*c[0] + a[1]*c[1] + a[2]*c[2])/T;
    const double halfCotK = 0.5*(b[0]*c[0] + b[1]*c[1] + b[2]*c[2])/T;
    for (int d = 0; d < 3; ++d)
    {
        sums.laplacian[d] += w*(halfCotK*a[d] + halfCotJ*b[d]);
        sums.normal[d] += w*n[d]/6;
    }
    sums.area += w*T/6;
    sums.angles += w*std::atan2(T, ab);
}


//- The ring sums of one point over its faces of FaceSize points
template<int FaceSize>
inline void addRing
(
    const double* x,
    const Foam::label pointi,
    const Foam::label* corners,
    const Foam::label nFaces,
    ringSums& sums
)
{
    const double* xi = x + 3*pointi;
    for (Foam::label facei = 0; facei < nFaces; ++facei)
    {
        const Foam::label* c = corners + (FaceSize - 1)*facei;
        if (FaceSize == 3)
        {
            addCorner(xi, x + 3*c[0], x + 3*c[1], 1, sums);
        }
        else
        {
            // The two triangulations of the quad (i, a, b, c): (i, a, b)
            // and (i, b, c) of diagonal i-b, (i, a, c) of diagonal a-c
            addCorner(xi, x + 3*c[0], x + 3*c[1], 0.5, sums);
            addCorner(xi, x + 3*c[1], x + 3*c[2], 0.5, sums);
            addCorner(xi, x + 3*c[0], x + 3*c[2], 0.5, sums);
        }
    }
}


template<int FaceSize>
void evaluateRings
(
    const double* x,
    const Foam::labelList& ringStarts,
    const Foam::labelList& ringCorners,
    double* H,
    double* K,
    double* totalCurvature
)
{
    // principalCurvatures' round-off bound of (H^2 - K) A_M
    constexpr double rootRoundOff = 1e-10;
    const double fullAngle = Foam::constant::mathematical::twoPi;

    const Foam::label nPoints = ringStarts.size() - 1;
    const Foam::label* corners = ringCorners.cdata();
    for (Foam::label pointi = 0; pointi < nPoints; ++pointi)
    {
        ringSums sums;
        const Foam::label start = ringStarts[pointi];
        addRing<FaceSize>
        (
            x, pointi, corners + start,
            (ringStarts[pointi + 1] - start)/(FaceSize - 1), sums
        );

        const double* N = sums.normal;
        const double* L = sums.laplacian;
        const double magN = std::sqrt(N[0]*N[0] + N[1]*N[1] + N[2]*N[2]);
        const double h =
            -(L[0]*N[0] + L[1]*N[1] + L[2]*N[2])/(2*magN*sums.area);
        const double k = (fullAngle - sums.angles)/sums.area;
        const double discriminant = h*h - k;
        const double sqrRoot =
            std::abs(discriminant)*sums.area < rootRoundOff
          ? 0
          : std::max(discriminant, 0.0);
        H[pointi] = h;
        K[pointi] = k;
        totalCurvature[pointi] = 2*h*h + 2*sqrRoot;
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cotangentProbe::cotangentProbe
(
    const UList<face>& faces,
    const label nPoints
)
:
    faceSize_(faces.empty() ? 3 : faces.first().size()),
    ringStarts_(nPoints + 1, 0),
    ringCorners_()
{
    if (faceSize_ != 3 && faceSize_ != 4)
    {
        FatalErrorInFunction
            << "The probe takes triangles or quadrilaterals, not faces of "
            << faceSize_ << " points" << exit(FatalError);
    }
    const label perFace = faceSize_ - 1;
    for (const face& f : faces)
    {
        if (f.size() != faceSize_)
        {
            FatalErrorInFunction
                << "The probe takes faces of one size: " << faceSize_
                << " and " << f.size() << exit(FatalError);
        }
        for (const label pointi : f)
        {
            ringStarts_[pointi + 1] += perFace;
        }
    }
    for (label pointi = 0; pointi < nPoints; ++pointi)
    {
        ringStarts_[pointi + 1] += ringStarts_[pointi];
    }

    ringCorners_.setSize(ringStarts_.last());
    labelList next(SubList<label>(ringStarts_, nPoints));
    for (const face& f : faces)
    {
        forAll(f, corneri)
        {
            label& at = next[f[corneri]];
            for (label k = 1; k < faceSize_; ++k)
            {
                ringCorners_[at++] = f[(corneri + k) % faceSize_];
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cotangentProbe::evaluate
(
    const UList<point>& points,
    scalarField& H,
    scalarField& K,
    scalarField& totalCurvature
) const
{
    const double* x = points.cdata()->cdata();
    if (faceSize_ == 3)
    {
        evaluateRings<3>
        (
            x, ringStarts_, ringCorners_,
            H.data(), K.data(), totalCurvature.data()
        );
    }
    else
    {
        evaluateRings<4>
        (
            x, ringStarts_, ringCorners_,
            H.data(), K.data(), totalCurvature.data()
        );
    }
}


// ************************************************************************* //
