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
    Foam::featureEdgeDistance

Description
    Which points of a surface lie on the true feature edges of its geometry:
    the edges surfaceFeatureExtract writes to constant/triSurface/<name>.eMesh
    (the files snappyHexMeshDict's 'features' lists, snapped to by
    snappyHexMesh).  A point is on a feature when its distance to the nearest
    edge segment (clamped at the segment's ends) is at most its tolerance.

    The judgement from the mesh (featureEdges: the angle between the normals
    of neighbouring faces) also flags the facets of a coarse snapped wall;
    the geometry's edges do not move with the mesh's resolution.

    Several files form one set of edges.  The edges are held in an octree
    (indexedOctree of treeDataEdge, as snappyHexMesh's refinementFeatures),
    built once; a query costs O(log nEdges) per point.  Every processor holds
    all the edges, so a point is judged the same in serial and in parallel.

Usage
    \verbatim
    const featureEdgeDistance features
    (
        fileNameList({runTime.constant()/"triSurface"/"motorBike.eMesh"})
    );
    boolList onFeature(features.within(points, 1e-3));
    \endverbatim

SourceFiles
    featureEdgeDistance.C

\*---------------------------------------------------------------------------*/

#ifndef featureEdgeDistance_H
#define featureEdgeDistance_H

#include "edgeMesh.H"
#include "indexedOctree.H"
#include "treeDataEdge.H"
#include "fileNameList.H"
#include "boolList.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class featureEdgeDistance Declaration
\*---------------------------------------------------------------------------*/

class featureEdgeDistance
{
    // Private Data

        //- The points and edges of every feature file; the tree refers to
        //  them
        pointField points_;
        edgeList edges_;

        //- Search tree of the edges (none when there are no edges)
        autoPtr<indexedOctree<treeDataEdge>> tree_;


    // Private Member Functions

        void buildTree();


public:

    // Constructors

        //- From feature edges in memory
        explicit featureEdgeDistance(const edgeMesh& features);

        //- Read from edge files (.eMesh, or any format edgeMesh reads);
        //  FatalError for a file that does not exist
        explicit featureEdgeDistance(const UList<fileName>& files);

        //- No copy (the tree refers to the members)
        featureEdgeDistance(const featureEdgeDistance&) = delete;
        void operator=(const featureEdgeDistance&) = delete;


    // Member Functions

        label nEdges() const
        {
            return edges_.size();
        }

        //- The distance from each point to the nearest feature edge, or
        //  GREAT beyond maxDistance (or with no edges)
        scalarField distances
        (
            const pointField& points,
            const scalar maxDistance
        ) const;

        //- True for the points within tolerance[pointi] of a feature edge
        //  (nothing is within a tolerance <= 0)
        boolList within
        (
            const pointField& points,
            const scalarField& tolerance
        ) const;

        //- True for the points within the tolerance of a feature edge
        boolList within
        (
            const pointField& points,
            const scalar tolerance
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
