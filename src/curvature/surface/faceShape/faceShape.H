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
    Foam::faceShape

Description
    The two face shapes that section 5.3 of the thesis finds behind the
    cotangent estimator's outliers, for the flags obtuse and stretched
    (curvatureFlags; counted at the points by curvatureEstimator), which
    say why a point's value is less reliable:
    - obtuse: a corner of the face wider than the corner of the regular
      polygon of as many corners by obtuseExcess (40 degrees): 100 degrees
      in a triangle, 130 in a quad, 148 in a pentagon (at most
      maxObtuseAngle, 175).  In a triangle the mixed-area schemes
      (correctedVoronoi, GAC, SGAC) are then in their obtuse branch well
      past SGAC's band, and their parts depart from Voronoi's (the literal
      GAC parts sum to 1.26 A at 120 degrees); a polygon's corners are
      wider by construction (a regular pentagon's are 108 degrees), and
      only a corner well past its regular shape is one the triangulation
      of the polygon turns into a sliver.  The threshold marks few of the
      gmsh triangles of the accuracy benchmark, many of the saddle's and
      none of the structured tori's (doc/estimators.md).
    - stretched: its longest edge over its shortest above stretchedRatio
      (4): "one of the triangle's dimensions significantly larger or
      smaller than the other two".  The threshold lies between the
      structured tori's ratios and the stretched torus's (the same meshes:
      doc/estimators.md).
    Both are tested without a square root or a cosine: a corner between
    edges u and v (from the corner) is wider than the angle a where
    u.v < 0 and (u.v)^2 > cos^2(a) |u|^2 |v|^2 (a > 90 degrees).

SourceFiles
    faceShape.C

\*---------------------------------------------------------------------------*/

#ifndef faceShape_H
#define faceShape_H

#include "faceList.H"
#include "pointField.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace faceShape
{

//- A face corner wider than the regular polygon's by this [deg] is
//  obtuse
constexpr scalar obtuseExcess = 40;

//- The obtuse threshold of a face of many corners [deg]
constexpr scalar maxObtuseAngle = 175;

//- The corner [deg] above which a face of nCorners corners is obtuse
scalar obtuseAngle(const label nCorners);

//- A face whose longest edge exceeds its shortest by this ratio is
//  stretched
constexpr scalar stretchedRatio = 4;

//- A face edge at most this fraction of the face's longest is collapsed
//  (two corners at one position to round-off: a point moved onto its
//  neighbour)
constexpr scalar collapsedRatio = 1e-12;

//- The bits of of()
enum faceShapeBit : unsigned char
{
    obtuseFace = 1,
    stretchedFace = 2,
    collapsedFace = 4
};

//- The shape of a face: obtuseFace, stretchedFace and collapsedFace bits
//  (none where a point is not finite; no stretchedFace where an edge has
//  zero length)
unsigned char of(const face& f, const pointField& points);

//- Per point, this processor's number of its faces with an obtuse corner,
//  of its stretched faces and of its faces with a collapsed edge from the
//  faces' shapes (surfaceGeometry::shapes), added to the counts (sized to
//  the points)
void countAtPoints
(
    const UList<face>& faces,
    const UList<unsigned char>& shapes,
    scalarField& obtuseFaces,
    scalarField& stretchedFaces,
    scalarField& collapsedFaces
);

} // End namespace faceShape
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
