/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

Class
    Foam::curvatureInclusion

Description
    The one decision of an evaluation on what enters the constraint value,
    made once from the points' final flags (the same on every copy of a
    point) and read by every consumer: face values, the aggregate, the
    reverse sweep, the warnings, the statistics and the summary.
    \table
        Item           | Meaning
        excludedMask   | flags that keep a point out (curvatureFlags::alwaysExcluded, boundary with includeBoundary no, feature with excludeFeatures yes)
        pointUsable    | no excluded flag: its values enter its faces'
        pointIncluded  | usable and no hangingNode (interpolated: it enters its faces only), on every processor's copy of the point
        pointIncludedOnce | included and counted here: each point once over the processors (the sums: point aggregates, statistics, counts)
        faceIncluded   | at least one usable point
        faceFlags      | bitwise or of the face's points' flags
        counts         | over all processors: points (each once), included points and faces, points with each flag, and faces and included faces of each face group (patch)
    \endtable
    The counts over processors are completed by the caller's one sum
    reduction (localCounts(), setCounts()), together with its other sums.

SourceFiles
    curvatureInclusion.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureInclusion_H
#define curvatureInclusion_H

#include "faceList.H"
#include "boolList.H"
#include "labelList.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class curvatureInclusion Declaration
\*---------------------------------------------------------------------------*/

class curvatureInclusion
{
    // Private Data

        label excludedMask_;

        boolList pointUsable_;
        boolList pointIncluded_;
        boolList pointIncludedOnce_;
        boolList faceIncluded_;
        labelList faceFlags_;

        //- The faces of group g are groupStarts_[g] .. groupStarts_[g+1]-1
        labelList groupStarts_;


    // Counts over all processors

        label nPoints_;
        label nIncludedPoints_;
        label nIncludedFaces_;
        labelList flagCounts_;
        labelList groupFaces_;
        labelList groupIncludedFaces_;


public:

    // Constructors

        //- Nothing included
        curvatureInclusion();

        //- From the points' final flags, the points this processor counts
        //  and the mask of excluded flags; faces in groups (the patches)
        //  as the surface orders them.  The counts are local until
        //  setCounts().
        curvatureInclusion
        (
            const UList<face>& faces,
            const labelUList& pointFlags,
            const boolUList& counted,
            const label excludedMask,
            const labelUList& groupStarts
        );


    // Member Functions

        label excludedMask() const { return excludedMask_; }

        const boolList& pointUsable() const { return pointUsable_; }
        const boolList& pointIncluded() const { return pointIncluded_; }
        const boolList& pointIncludedOnce() const
        {
            return pointIncludedOnce_;
        }
        const boolList& faceIncluded() const { return faceIncluded_; }
        const labelList& faceFlags() const { return faceFlags_; }

        //- This processor's counts, in the order setCounts() takes them:
        //  nPoints, nIncludedPoints, nIncludedFaces, the flags' counts,
        //  then per group its faces and included faces
        scalarList localCounts() const;

        //- Set the counts from their sums over processors
        void setCounts(const UList<scalar>& totals);

        label nPoints() const { return nPoints_; }
        label nIncludedPoints() const { return nIncludedPoints_; }
        label nIncludedFaces() const { return nIncludedFaces_; }

        //- Points with each flag, in bit order
        const labelList& flagCounts() const { return flagCounts_; }

        const labelList& groupFaces() const { return groupFaces_; }
        const labelList& groupIncludedFaces() const
        {
            return groupIncludedFaces_;
        }

        //- Points kept out, any reason (boundary points too)
        label nExcludedPoints() const { return nPoints_ - nIncludedPoints_; }

        //- Points with a flag that always excludes them
        label nAlwaysExcluded() const;

        //- " flag count" of every flag that keeps points out
        string exclusionReasons() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
