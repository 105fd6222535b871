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
    The values of collinear hanging nodes (hangingNodes), interpolated
    linearly along their chords from the chord ends' final values:
        v_h = (1 - t) v_a + t v_b,   t = (x_h - x_a).(x_b - x_a)/|x_b - x_a|^2
    for H and K; k1, k2 and the total curvature follow from those (eqs.
    5.5, 5.7), the normal is the normalised interpolation and the area the
    interpolated one (only the scale of the umbilic round-off test, eq.
    5.5: a node is kept out of the point aggregates, curvatureInclusion).
    Nodes on one chord are taken in the reverse order they were found, so
    that every end is final before it is read.  A node takes the ends'
    flags that may keep a value out of the constraint (curvatureFlags::
    inheritedByInterpolation: feature, boundary, the always excluded):
    interpolated from a crease's value, with excludeFeatures, it is out
    with the crease, and so are its faces.

    The adjoint hands dC/dH_h and dC/dK_h to the ends with the weights
    1 - t and t (in the order the nodes were found), and adds the part of
    t, dC/dt = dC/dH_h (H_b - H_a) + dC/dK_h (K_b - K_a), to dC/dx of the
    node and the ends.  Everything is local: every processor that has a
    copy of a node has its chord ends (they are points of its faces there)
    and interpolates it from their values, the same on every copy; in the
    adjoint each copy hands on its own part of dC/dH_h and dC/dK_h, which
    the estimator's reverse sweep sums over the copies of the ends.

SourceFiles
    hangingNodeInterpolation.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureKernels_hangingNodeInterpolation_H
#define curvatureKernels_hangingNodeInterpolation_H

#include "hangingNodes.H"
#include "nodalCurvature.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureKernels
{

//- The parameter t of h on the chord from a to b
scalar chordParameter(const point& a, const point& h, const point& b);

//- The nodes' values from their chords' ends (the nodes' flags kept, the
//  ends' inheritedByInterpolation added, umbilicClamped set again from
//  the interpolated H and K)
void interpolateHangingNodes
(
    const hangingNodes& nodes,
    const pointField& points,
    nodalCurvature& fields
);

//- The adjoint: dC/dH, dC/dK of the nodes to their ends (the nodes' own
//  set to zero), and the part of each t added to dCdx
void interpolateHangingNodesAdjoint
(
    const hangingNodes& nodes,
    const pointField& points,
    const nodalCurvature& fields,
    scalarField& dCdH,
    scalarField& dCdK,
    vectorField& dCdx
);

} // End namespace curvatureKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
