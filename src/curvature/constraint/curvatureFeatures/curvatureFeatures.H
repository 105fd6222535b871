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
    Foam::curvatureFeatures

Description
    The feature points of a surface, those on sharp edges, found before the
    estimate (which flags them) by one of:
    - the mesh (default): an edge whose two faces' normals differ by more
      than featureAngle (curvatureKernels::featureEdges), as snappyHexMesh's
      resolveFeatureAngle;
    - the geometry: the feature edges of its .eMesh files (features, as
      surfaceFeatureExtract writes them and snappyHexMeshDict lists them),
      a point within featureDistance times the mean length of its edges
      (over every processor's edges) of one of them (featureEdgeDistance).
      The default, 0.75, takes every point snapping put on an edge or
      beside it (within the local cell size): snapped points lie near the
      edges, not on them, and carry the crease, while on a wall that
      resolves its edges the next row of points, a whole edge away,
      mostly stays in (the counts: doc/patch-edges-and-parallel.md, from
      tests/snapped_walls.py features).
    Where the orientation flips (surfaceTopology::misoriented) an edge is
    not a feature edge.  Each way takes one exchange: the edges' normals
    (featureAngle) or the points' edge lengths (features).

    The entries featureAngle, features and featureDistance are those of
    curvatureConstraint, which holds one of these.

SourceFiles
    curvatureFeatures.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureFeatures_H
#define curvatureFeatures_H

#include "curvatureSurface.H"
#include "surfaceGeometry.H"
#include "featureEdgeDistance.H"
#include "fileNameList.H"
#include "dictionary.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;

/*---------------------------------------------------------------------------*\
                      Class curvatureFeatures Declaration
\*---------------------------------------------------------------------------*/

class curvatureFeatures
{
public:

    // Defaults of the entries

        static constexpr scalar defaultFeatureAngle = 30;
        static constexpr scalar defaultFeatureDistance = 0.75;


private:

    // Private Data

        //- Crease angle [deg] above which points are flagged feature
        scalar featureAngle_;

        //- The .eMesh files of features, as given, and their edges (none:
        //  the featureAngle test)
        fileNameList featureFiles_;
        autoPtr<featureEdgeDistance> featureEdges_;

        //- With features: the tolerance as a fraction of the mean edge
        //  length
        scalar featureDistance_;

        //- Per edge, the crease test's work list (curvatureKernels::
        //  featureEdges; kept so that an evaluation does not allocate it)
        labelList edgeStates_;

        //- The local points that this processor's edges put on a feature
        //  (the estimator completes them over the copies and flags them)
        boolList featurePoints_;

        //- Keep the feature points of the first find() (keepFirst), and
        //  whether there was one
        bool keepFirst_;
        bool found_;


    // Private Member Functions

        //- Read the features' files (relative names in directory)
        void readFeatures(const dictionary& dict, const fileName& directory);


public:

    // Constructors

        //- From the entries featureAngle, features and featureDistance of
        //  dict; a bad entry is a FatalIOError on dict.  Relative names of
        //  features are in featureDirectory, else from the working
        //  directory (constant/triSurface/<name>.eMesh in a case).
        curvatureFeatures
        (
            const dictionary& dict,
            const fileName& featureDirectory
        );


    // Static Member Functions

        //- A case's constant/triSurface (where snappyHexMesh finds the
        //  .eMesh files; the case's, not a processor directory)
        static fileName triSurfaceDirectory(const Time& runTime);


    // Member Functions

        //- How feature points are found, in words (for reports)
        string criterion() const;

        //- Find the points on sharp edges of the surface at these points,
        //  whose face geometry is given: by the featureAngle test (one
        //  edge exchange) or near the features' edges (one point exchange)
        void find
        (
            const curvatureSurface& surface,
            const surfaceGeometry& geometry,
            const pointField& points
        );

        //- The local points that the last find() put on a feature
        const boolList& points() const { return featurePoints_; }

        //- From now on find() keeps the points of its first call (on a
        //  surface of the same points): an optimisation's creases are
        //  those of its start geometry.  Found again on every moved wall,
        //  the points within featureDistance of an edge change with
        //  displacements far smaller than the tolerance, and the
        //  constraint jumps where a point enters or leaves
        //  (doc/adjoint-optimisation.md, the motorBike)
        void keepFirst() { keepFirst_ = true; }

        //- Keep these points (of a surface of nPoints points) as those of
        //  the first find(): a continued optimisation's, from its earlier
        //  run; find() finds them afresh on a surface of another size
        void keepFirst(const labelUList& points, const label nPoints);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
