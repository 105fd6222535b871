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
    Vertex-centred finite volumes from an area scheme's parts: the node
    area A_M = sum over its triangles of w A_i (eq. 2.11) and the
    area-partitioned node normal N_M = sum of w (A_i/A) N (eqs. 2.13, 2.16),
    w being the triangle's weight in its face's fan average (eq. 4.2), and
    the unit node normal n_M = N_M/|N_M|.

    The triangle's parts are a template on the scalar type (the element
    kernel of the cotangent estimator); the unit normal has its
    vector-Jacobian product beside it for the reverse sweep.

SourceFiles
    vertexAreas.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureKernels_vertexAreas_H
#define curvatureKernels_vertexAreas_H

#include "triangleGeometry.H"
#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureKernels
{

//- One triangle's parts for its vertices: A_i (eq. 2.11) and (A_i/A) N
//  (eqs. 2.13, 2.16), from the fractions A_i/A (the assembly multiplies
//  by the triangle's weight w)
template<class Type>
inline void vertexAreaParts
(
    const triple<Type>& fractions,
    const Type& area,
    const triple<Type>& areaVector,
    triple<Type>& areaPart,
    triple<triple<Type>>& normalPart
)
{
    for (label i = 0; i < 3; ++i)
    {
        const Type& part = fractions[i];
        areaPart[i] = part*area;
        for (label cmpt = 0; cmpt < 3; ++cmpt)
        {
            normalPart[i][cmpt] = part*areaVector[cmpt];
        }
    }
}

//- The adjoint of n = s N/|N| (s = +-1, |N| > 0): dC/dN from dC/dn
vector unitNormalAdjoint
(
    const vector& normalSum,
    const vector& dCdUnitNormal,
    const scalar orientation
);

} // End namespace curvatureKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
