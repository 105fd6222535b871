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
    Foam::surfaceOrientation

Description
    Consistent orientation of the faces of a surface file, as OpenFOAM's
    surfaceOrient does for triangulated surfaces (orientedSurface), for
    faces of any number of points: a face whose neighbour runs along their
    common edge in the same direction (a flipped face) makes the normals,
    and so the curvature, meaningless at that edge's points, which
    surfaceTopology flags misoriented.

    Each connected part (faces joined through edges of exactly two faces)
    keeps the orientation of its first face in the list and is walked from
    it, each neighbour flipped where it disagrees with the face it is
    reached from.  A closed part (no edge of one face) is then turned
    outward: its signed volume sum_f (c_f . S_f)/3 (face centre c_f, area
    vector S_f; the divergence theorem) must be positive, as for a body
    whose fluid is outside (surfaceCurvature's convention).  A part that
    cannot be oriented (a Moebius strip) keeps what the walk gives, and
    surfaceTopology still flags its flipped edge.

Usage
    \verbatim
    faceList faces(surface.surfFaces());
    const surfaceOrientation::result r
    (
        surfaceOrientation::orient(faces, surface.points())
    );
    \endverbatim

SourceFiles
    surfaceOrientation.C

\*---------------------------------------------------------------------------*/

#ifndef surfaceOrientation_H
#define surfaceOrientation_H

#include "faceList.H"
#include "pointField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace surfaceOrientation
{

//- What orient() did
struct result
{
    //- Faces flipped
    label nFlipped = 0;

    //- Connected parts, and how many of them are closed
    label nParts = 0;
    label nClosedParts = 0;
};


//- Orient the faces consistently (each part from its first face), closed
//  parts outward
result orient(faceList& faces, const pointField& points);

} // End namespace surfaceOrientation
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
