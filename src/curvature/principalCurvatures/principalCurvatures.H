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
    Principal and total curvature from H and K (thesis section 5.2):
        k1 = H + sqrt(H^2 - K),  k2 = H - sqrt(H^2 - K)      (eq. 5.5)
        kappa = k1^2 + k2^2                                  (eq. 5.7)
    Where H^2 < K (possible for discrete estimates near umbilics) the root
    is taken as zero, k1 = k2 = H, and the point is flagged
    curvatureFlags::umbilicClamped.  Points of 2D and axisymmetric sections
    (curvatureFlags::section) come with k1 and k2 already (only eq. 5.7).

SourceFiles
    principalCurvatures.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureKernels_principalCurvatures_H
#define curvatureKernels_principalCurvatures_H

#include "curvatureFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureKernels
{

//- Fill k1, k2 and totalCurvature of every point from its H and K;
//  set the umbilicClamped flag where the root was clamped
void principalCurvatures(curvatureFields& fields);

} // End namespace curvatureKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
