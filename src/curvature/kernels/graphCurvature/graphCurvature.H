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
    Curvature of a graph z = f(u, v) at the origin of its (u, v, z) frame
    from the first and second derivatives of f (do Carmo, Differential
    Geometry of Curves and Surfaces, sect. 3-3, ex. 5), with the unit normal
    n = (-f_u, -f_v, 1)/W, W = sqrt(1 + f_u^2 + f_v^2):
    \verbatim
        H = ((1 + f_u^2) f_vv - 2 f_u f_v f_uv + (1 + f_v^2) f_uu)/(2 W^3)
        K = (f_uu f_vv - f_uv^2)/W^4
    \endverbatim
    Sign: H > 0 where the graph bends towards +z (towards n), as
    curvatureFields' H with its normal (out of the fluid): z = (u^2 + v^2)
    /(2R) has H = 1/R.  The principal curvatures k1 >= k2 are the
    eigenvalues of the shape operator I^-1 II; their directions are
    tangent vectors of the graph at the origin, in the (u, v, z) frame.

SourceFiles
    graphCurvature.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureKernels_graphCurvature_H
#define curvatureKernels_graphCurvature_H

#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureKernels
{

//- First and second derivatives of a height function at the origin
struct graphJet
{
    scalar fu = 0;
    scalar fv = 0;
    scalar fuu = 0;
    scalar fuv = 0;
    scalar fvv = 0;
};


//- H and K of the graph at the origin
void graphCurvature(const graphJet& jet, scalar& H, scalar& K);

//- The adjoint of graphCurvature: dC/d(jet) from dC/dH and dC/dK
graphJet graphCurvatureAdjoint
(
    const graphJet& jet,
    const scalar dCdH,
    const scalar dCdK
);

//- The unit normal and the unit principal directions of k1 >= k2 (from
//  H and K of graphCurvature), in the graph's frame; d1 x d2 = normal.
//  At an umbilic (k1 = k2 to round-off) any orthonormal tangent pair.
void graphPrincipalFrame
(
    const graphJet& jet,
    const scalar H,
    const scalar K,
    scalar& k1,
    scalar& k2,
    vector& normal,
    vector& d1,
    vector& d2
);

} // End namespace curvatureKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
