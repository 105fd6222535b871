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
    Foam::unmergedPoints

Description
    The copies of one vertex in a surface file whose faces were not joined
    at it: points on free edges (edges of one face) that lie on another
    free-edge point, within a fraction (default 1e-3) of the shortest edge
    of such points.  An OBJ or VTK file written as a triangle soup (each
    triangle with its own three vertices) is all such points: every point
    is then on the surface's edge, each triangle a surface of its own, and
    the curvature is nothing of the surface's (H = 0 on a sphere); parts
    exported apart have them along their seams, where the estimates are
    one-sided.  OpenFOAM's STL reader merges exact copies, not copies
    moved by round-off.  surfacePointMerge joins them.

    The tolerance is one for all points (Foam::mergePoints), the fraction
    of the least shortest edge: on a graded surface copies further apart
    than that are not found, so the count is a lower bound.

Usage
    \verbatim
    const labelList copies(unmergedPoints::find(faces, points));
    \endverbatim

SourceFiles
    unmergedPoints.C

\*---------------------------------------------------------------------------*/

#ifndef unmergedPoints_H
#define unmergedPoints_H

#include "faceList.H"
#include "pointField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace unmergedPoints
{

//- The points on free edges that lie on another such point (within
//  fraction times the least of their shortest edges), in increasing order;
//  the tolerance used, in the points' units, in tolerance
labelList find
(
    const faceList& faces,
    const pointField& points,
    scalar& tolerance,
    const scalar fraction = 1e-3
);

} // End namespace unmergedPoints
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
