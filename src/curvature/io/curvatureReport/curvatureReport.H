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
    Foam::curvatureReport

Description
    What a user is told of an evaluation, in one place for the function
    object, the utilities and the adjoint objective: numbers with all their
    digits, the one rule of when the exclusions deserve a warning and its
    text, the rows of the function object's .dat file and the summary table
    the utilities print, and the one-line configuration that the written
    fields carry as their note.

    The warning rule: some point carries a flag that always excludes it
    (curvatureFlags::alwaysExcluded), or more than a tenth of the points
    are out of the constraint value for any reason, or a face group (a
    patch) with faces has no included face.  A caller prints it once.

SourceFiles
    curvatureReport.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureReport_H
#define curvatureReport_H

#include "curvatureConstraint.H"
#include "curvatureStatistics.H"
#include "patchSurface.H"
#include "wordList.H"
#include "Ostream.H"
#include "writeFile.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureReport
{

//- A value with all 17 significant digits, so that finite differences
//  can be taken from printed values
string fullPrecision(const scalar value);

//- The exclusion warning of the last evaluation of the constraint (empty
//  if the rule above does not call for one): how many points are out and
//  why, with hints.  groupNames names the surface's face groups (patches).
string exclusionWarning
(
    const curvatureConstraint& constraint,
    const UList<word>& groupNames
);

//- The longest list of patches a configuration spells out
constexpr std::size_t maxPatchesLength = 256;

//- What made an evaluation's numbers, in one line: the patches (more
//  than maxPatchesLength characters of them by their number, the first,
//  the last and a digest), the estimator (with its scheme), p, the
//  aggregate, includeBoundary, polygons, how features are found and
//  excludeFeatures.  The note of the fields a function object writes, so
//  that a later run can tell whether it is replacing another
//  configuration's fields.
string configuration
(
    const curvatureConstraint& constraint,
    const UList<word>& patchNames
);

//- Words in parentheses, at most maxShortList of them: (a b ... z)
//  with the number of the others left out
string shortList(const UList<word>& words);

//- The header of a function object's .dat file: the settings (the
//  patches by name, and by group: patchSurface::compactNames), then the
//  columns (time, constraint, with a bound the bound and the margin, with
//  a physical bound the faces and points above it, min/max/mean of each
//  statistics quantity, the included points and faces, the points of each
//  flag)
void writeDatHeader
(
    const functionObjects::writeFile& file,
    Ostream& os,
    const curvatureConstraint& constraint,
    const polyBoundaryMesh& pbm,
    const labelUList& patchIDs
);

//- The row of the last evaluation (the constraint value with all its
//  digits) and its statistics
void writeDatRow
(
    const functionObjects::writeFile& file,
    Ostream& os,
    const curvatureConstraint& constraint,
    const curvatureStatistics& statistics
);

//- Print the counts, min/max/mean of each quantity (the statistics of
//  the evaluation), the constraint value, the exclusion warning and the
//  flag counts
void printSummary
(
    Ostream& os,
    const curvatureSurface& surface,
    const curvatureConstraint& constraint,
    const curvatureStatistics& statistics
);

} // End namespace curvatureReport
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
