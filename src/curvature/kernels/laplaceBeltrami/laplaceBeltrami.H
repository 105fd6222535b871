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
    The cotangent Laplace-Beltrami operator of the position, integrated over
    each node's finite volume (thesis section 2.4.2), and the mean curvature
    it gives.

    Each triangle adds to its vertex i the flux of eq. 2.35,
        1/2 (cot(k) (r_j - r_i) + cot(j) (r_k - r_i)),
    so that a node sums eq. 2.36 over its triangles, which is eq. 2.37 over
    its edges.  Then (eq. 2.38)
        H = (lap(r) . n_M)/(2 A_M),
    n_M the unit node normal.  With n_M out of the fluid this is H > 0 where
    the wall is convex seen from the fluid.

    The triangle's fluxes are a template on the scalar type (the element
    kernel of the cotangent estimator); eq. 2.38 has its vector-Jacobian
    product beside it for the reverse sweep.

SourceFiles
    laplaceBeltrami.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureKernels_laplaceBeltrami_H
#define curvatureKernels_laplaceBeltrami_H

#include "triangleGeometry.H"
#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureKernels
{

//- Eq. 2.35: the flux of one triangle to each of its vertices (the
//  assembly multiplies by the triangle's weight w)
template<class Type>
inline void laplacianFluxes
(
    const triple<triple<Type>>& corners,
    const triangleShapeOf<Type>& shape,
    triple<triple<Type>>& flux
)
{
    for (label i = 0; i < 3; ++i)
    {
        const label j = (i + 1) % 3;
        const label k = (i + 2) % 3;

        // Edge ij lies opposite vertex k, edge ik opposite j
        const Type toJ = 0.5*shape.cot[k];
        const Type toK = 0.5*shape.cot[j];
        for (label cmpt = 0; cmpt < 3; ++cmpt)
        {
            flux[i][cmpt] =
                toJ*(corners[j][cmpt] - corners[i][cmpt])
              + toK*(corners[k][cmpt] - corners[i][cmpt]);
        }
    }
}

//- Eq. 2.38 at one point: the unit normal and A_M > 0 given
inline scalar meanCurvature
(
    const vector& laplacian,
    const vector& unitNormal,
    const scalar area
)
{
    return (laplacian & unitNormal)/(2*area);
}

//- The adjoint of eq. 2.38: dC/d(lap), dC/dn and dC/dA_M from dC/dH
void meanCurvatureAdjoint
(
    const vector& laplacian,
    const vector& unitNormal,
    const scalar area,
    const scalar dCdH,
    vector& dCdLaplacian,
    vector& dCdUnitNormal,
    scalar& dCdArea
);

} // End namespace curvatureKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
