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
    Gauss curvature from the angle defect (thesis section 3.2):
        K = (2 pi - sum_j theta_j)/A_M                        (eq. 3.7)
    with theta_j the interior angles at the node of its triangles, weighted
    by their fan weights, which for a quadrilateral is the two-triangulation
    average of eq. 4.15-4.16.  At a point on the surface's boundary the
    defect is taken against pi (Gauss-Bonnet with a straight boundary), so
    a flat open surface has K = 0 there too; such points are flagged.

    The triangle's angles come from triangleGeometry (a template on the
    scalar type, for the element kernel's two sweeps); eq. 3.7 has its
    vector-Jacobian product beside it for the reverse sweep.
    A virtual centre of a polygon (surfaceTopology, polygons centroid) is
    never on the boundary: its defect is taken against 2 pi and handed to
    the face's points by the weights of the centre (restrictAngleSums).

SourceFiles
    angleDefect.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureKernels_angleDefect_H
#define curvatureKernels_angleDefect_H

#include "surfaceTopology.H"
#include "triangleGeometry.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureKernels
{

//- Eliminate the virtual centres from angle sums over the extended
//  points: each face point i takes w_i of its centre's angle defect
//  2 pi - sum theta_c, so the total defect, and Gauss-Bonnet, is kept
void restrictAngleSums
(
    const surfaceTopology& topology,
    scalarField& angleSum
);

//- Eq. 3.7 at one point, A_M > 0 given
scalar gaussCurvature
(
    const scalar angleSum,
    const scalar area,
    const bool onBoundary
);

//- The adjoint of eq. 3.7: dC/d(angle sum) and dC/dA_M from dC/dK
void gaussCurvatureAdjoint
(
    const scalar gaussCurvature,
    const scalar area,
    const scalar dCdK,
    scalar& dCdAngleSum,
    scalar& dCdArea
);

} // End namespace curvatureKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
