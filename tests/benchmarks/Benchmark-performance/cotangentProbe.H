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
    Foam::cotangentProbe

Description
    The limit probe of the performance benchmark: one fused pass
    that reads the one-ring of every point once and writes its H, K and
    total curvature k1^2 + k2^2, atan2 included.  It computes what the
    cotangent estimator computes with the barycentric scheme on a closed
    surface of triangles or of quadrilaterals (the two-triangulation average
    of the thesis, ch. 4: the point's three of the quad's four corner
    triangles, weight 1/2), with no flags, no boundary, no processors and
    no face values: the practical lower bound of the cotangent value on
    this machine.  tests/test_performance_benchmark.py checks its H and K
    against the estimator's to round-off.

    Per point i and corner triangle (i, j, k) of weight w, in the face's
    orientation, with a = x_j - x_i, b = x_k - x_i and T = |a x b|:
    \verbatim
        lap(r)_i += w/2 (cot_k a + cot_j b),  cot_j = -a.(x_k - x_j)/T,
                                               cot_k =  b.(x_k - x_j)/T
        A_M      += w T/6,                    N_M += w (a x b)/6
        angles   += w atan2(T, a.b)
    \endverbatim
    then H = lap(r).n_M/(2 A_M) with n_M = -N_M/|N_M| (a surface file's
    normals point into the fluid; eqs. 2.35-2.38), K = (2 pi - angles)/A_M
    (eq. 3.7), and k1^2 + k2^2 = 2 H^2 + 2 max(H^2 - K, 0) (eqs. 5.5, 5.7;
    the root of a discriminant below round-off taken as 0, as
    principalCurvatures does).

    The rings (the other corners of each face at each point, in the face's
    order) are built once at construction, as a topology is.

SourceFiles
    cotangentProbe.C

\*---------------------------------------------------------------------------*/

#ifndef cotangentProbe_H
#define cotangentProbe_H

#include "faceList.H"
#include "pointField.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class cotangentProbe Declaration
\*---------------------------------------------------------------------------*/

class cotangentProbe
{
    // Private Data

        //- Points per face: 3 or 4
        label faceSize_;

        //- The corners of point i's faces are
        //  ringCorners_[ringStarts_[i] .. ringStarts_[i + 1]), faceSize_ - 1
        //  per face, starting after the point in the face's order
        labelList ringStarts_;
        labelList ringCorners_;


public:

    // Constructors

        //- The rings of a surface of triangles only or quadrilaterals only
        //  over points 0 .. nPoints-1; other faces are a FatalError
        cotangentProbe(const UList<face>& faces, const label nPoints);


    // Member Functions

        //- H, K and k1^2 + k2^2 of every point (sized by the caller)
        void evaluate
        (
            const UList<point>& points,
            scalarField& H,
            scalarField& K,
            scalarField& totalCurvature
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
