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
    Foam::curvatureFlags

Description
    Bits that mark a point whose curvature is not an ordinary interior
    estimate.  A point may carry several.

    \table
        Flag            | Meaning                                | Excluded
        boundary        | on an edge used by one face only       | option
        nonManifold     | on an edge used by more than two faces | yes
        isolated        | used by no valid triangle              | yes
        degenerate      | touches a zero-area or invalid face    | yes
        nonFinite       | its coordinates are NaN or infinite    | yes
        nonPositiveArea | its finite-volume area A_M <= 0        | yes
        lowValence      | three or fewer neighbours              | no
        umbilicClamped  | K > H^2 beyond the estimate's accuracy: k1 = k2 = H | no
        symmetry        | on a symmetry plane: ring mirrored     | no
        section2D       | on an empty patch: 2D section curve    | no
        axisymmetric    | on a wedge patch: surface of revolution | no
        feature         | on a sharp edge (featureAngle)         | option (excludeFeatures)
        misoriented     | on an edge its two faces run along in the same direction (a flipped face) | yes
        hangingNode     | a collinear hanging node (T-junction): interpolated along its chord | from points
        obtuse          | a face of it has a corner 40 degrees wider than a regular polygon's (100 in a triangle, 130 in a quad) | no
        stretched       | a face of it has edges of lengths in a ratio above 4 | no
        folded          | its faces' area vectors cancel: \|N_M\| <= 1e-8 A_M (a wall folded back on itself, as at the edge of a zero-thickness blade) | yes
    \endtable

    symmetry, section2D and axisymmetric say how a point on the edge of a
    patch was completed (edgeCompletion); such a point is not a boundary
    point.  misoriented marks the points of an edge where the orientation
    of the surface flips (surfaceTopology): the normals there are
    meaningless, so is the curvature (such an edge is not taken for a
    feature edge); surfaceCurvature -orient orients the faces.  folded
    marks a point where the wall turns back on itself (the two sides of
    a zero-thickness blade meeting at its edge): the sum of its faces'
    area vectors is round-off, its direction arbitrary (H of either sign
    and any size, changing as the wall turns), so the point is left out.
    hangingNode marks a point on the straight edge of a coarse face
    (hangingNodes): no estimator sees it, its values are interpolated
    along its chord (with the flags of its chord ends that may exclude
    a point: boundary, feature and those always excluded), and it enters
    its faces' values but not the point aggregates and statistics (it has
    no area of its own: counting it would count its chord's points
    twice).  obtuse and stretched are the
    face shapes behind the cotangent estimator's outliers (section 5.3 of
    the thesis; faceShape::countAtPoints), judged on the faces the
    estimators see (the conforming ones) at every evaluation, over every
    processor's faces of the point, and not at section points (whose
    curvature is the section curve's, whatever the faces' shapes): they
    say why a value may be less reliable, and change nothing.

    "Excluded" means the point does not enter the constraint value (and its
    curvature is set to zero where it cannot be computed); boundary points
    enter only when asked for.  Flags never stop a run: they are counted and
    reported.

SourceFiles
    curvatureFlags.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureFlags_H
#define curvatureFlags_H

#include "label.H"
#include "scalar.H"
#include "labelList.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureFlags
{

enum flag : label
{
    boundary        = 1 << 0,
    nonManifold     = 1 << 1,
    isolated        = 1 << 2,
    degenerate      = 1 << 3,
    nonFinite       = 1 << 4,
    nonPositiveArea = 1 << 5,
    lowValence      = 1 << 6,
    umbilicClamped  = 1 << 7,
    symmetry        = 1 << 8,
    section2D       = 1 << 9,
    axisymmetric    = 1 << 10,
    feature         = 1 << 11,
    misoriented     = 1 << 12,
    hangingNode     = 1 << 13,
    obtuse          = 1 << 14,
    stretched       = 1 << 15,
    folded          = 1 << 16
};

//- Number of distinct flags
constexpr label nFlags = 17;

//- Points with these flags never enter the constraint value
constexpr label alwaysExcluded =
    nonManifold | isolated | degenerate | nonFinite | nonPositiveArea
  | misoriented | folded;

//- The flags of a value that a point interpolated from flagged points
//  (a hanging node) carries too: those that may keep it out of the
//  constraint value
constexpr label inheritedByInterpolation =
    alwaysExcluded | boundary | feature;

//- Points whose curvature is that of a section curve (edgeCompletion)
constexpr label section = section2D | axisymmetric;

//- Points with these flags have no curvature (reported as zero)
constexpr label noCurvature =
    isolated | nonFinite | nonPositiveArea | folded;

//- |N_M|/A_M at or below which a point's faces are folded back on each
//  other (flag folded): their normals cancel to round-off, whose
//  direction is no normal (on a smooth wall the ratio is about 1; a cone
//  of half-angle a has sin a)
constexpr scalar foldTolerance = 1e-8;

//- The bit number of a flag: the position of its name and count
constexpr label bit(const label f, const label from = 0)
{
    return (f & (label(1) << from)) ? from : bit(f, from + 1);
}

//- The flags' names, in bit order
const wordList& names();

//- Number of points carrying each flag, in bit order
labelList count(const labelUList& pointFlags);

//- The mask of flags that keep a point out of the constraint value
inline label excludedMask(const bool includeBoundary)
{
    return includeBoundary ? alwaysExcluded : (alwaysExcluded | boundary);
}

} // End namespace curvatureFlags
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
