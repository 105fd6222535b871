/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "patchPointSynchroniser.H"
#include "surfaceTopology.H"
#include "syncTools.H"
#include "globalIndex.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

namespace Foam
{

//- True for the one copy of each item (point or edge) that counts it: the
//  copy of the smallest global index, found by the given min-sync
template<class MinSync>
static boolList countingCopies
(
    const globalIndex& global,
    const labelUList& labels,
    const MinSync& minSync
)
{
    labelList owner(labels.size());
    forAll(labels, i)
    {
        owner[i] = global.toGlobal(labels[i]);
    }
    const labelList ownId(owner);
    minSync(owner);

    // (A boolList of a size computed here trips GCC 12's
    // -Walloc-size-larger-than; built by appending it does not)
    DynamicList<bool> counted(owner.size());
    forAll(owner, i)
    {
        counted.append(owner[i] == ownId[i]);
    }
    return boolList(std::move(counted));
}

} // End namespace Foam


Foam::boolList Foam::patchPointSynchroniser::countedPoints
(
    const polyMesh& mesh,
    const labelList& meshPoints
)
{
    return countingCopies
    (
        globalIndex(mesh.nPoints()),
        meshPoints,
        [&](labelList& owner)
        {
            syncTools::syncPointList
            (
                mesh, meshPoints, owner, minEqOp<label>(), labelMax
            );
        }
    );
}


Foam::labelList Foam::patchPointSynchroniser::meshEdges
(
    const surfaceTopology& topology
) const
{
    const edgeList& edges = topology.edges();
    const edgeList& allEdges = mesh_.edges();
    const labelListList& pointEdges = mesh_.pointEdges();

    labelList result(edges.size(), -1);
    forAll(edges, edgei)
    {
        const label pointA = meshPoints_[edges[edgei].first()];
        const label pointB = meshPoints_[edges[edgei].second()];
        for (const label meshEdgei : pointEdges[pointA])
        {
            if (allEdges[meshEdgei].otherVertex(pointA) == pointB)
            {
                result[edgei] = meshEdgei;
                break;
            }
        }
        if (result[edgei] < 0)
        {
            // Cannot happen for faces of the mesh
            FatalErrorInFunction
                << "No mesh edge between mesh points " << pointA
                << " and " << pointB << exit(FatalError);
        }
    }
    return result;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::patchPointSynchroniser::patchPointSynchroniser
(
    const polyMesh& mesh,
    const labelList& meshPoints,
    const labelList& patchIDs
)
:
    pointSynchroniser(countedPoints(mesh, meshPoints)),
    mesh_(mesh),
    meshPoints_(meshPoints),
    patchIDs_(patchIDs),
    edges_(),
    edgeLabels_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::patchPointSynchroniser::sumCopies(scalarField& values) const
{
    syncTools::syncPointList
    (
        mesh_, meshPoints_, values, plusEqOp<scalar>(), scalar(0)
    );
}


void Foam::patchPointSynchroniser::sumCopies(vectorField& values) const
{
    syncTools::syncPointList
    (
        mesh_, meshPoints_, values, plusEqOp<vector>(), vector::zero
    );
}


void Foam::patchPointSynchroniser::sumEdgeCopies
(
    scalarField& edgeValues
) const
{
    syncTools::syncEdgeList
    (
        mesh_, edgeLabels_, edgeValues, plusEqOp<scalar>(), scalar(0)
    );
}


void Foam::patchPointSynchroniser::sumEdgeCopies
(
    vectorField& edgeValues
) const
{
    syncTools::syncEdgeList
    (
        mesh_, edgeLabels_, edgeValues, plusEqOp<vector>(), vector::zero
    );
}


void Foam::patchPointSynchroniser::combineFlags(labelList& flags) const
{
    syncTools::syncPointList
    (
        mesh_, meshPoints_, flags, bitOrEqOp<label>(), label(0)
    );
}


void Foam::patchPointSynchroniser::syncTopology
(
    surfaceTopology& topology
)
{
    edgeLabels_ = meshEdges(topology);
    const labelList& edgeLabels = edgeLabels_;
    const edgeList& edges = topology.edges();

    edges_ = edgeCompletion
    (
        mesh_, patchIDs_, meshPoints_, topology.faces(), edges, edgeLabels
    );

    // Faces on each edge, over all processors
    labelList edgeFaceCount(topology.edgeFaceCount());
    syncTools::syncEdgeList
    (
        mesh_, edgeLabels, edgeFaceCount, plusEqOp<label>(), label(0)
    );
    for (const label edgei : edges_.closedEdges())
    {
        // The other half (mirror) or the unresolved direction (section)
        edgeFaceCount[edgei] = 2;
    }

    // One copy of each edge counts it: the smallest global edge index
    const boolList countedEdge
    (
        countingCopies
        (
            globalIndex(mesh_.nEdges()),
            edgeLabels,
            [&](labelList& owner)
            {
                syncTools::syncEdgeList
                (
                    mesh_, edgeLabels, owner, minEqOp<label>(), labelMax
                );
            }
        )
    );

    // A polygon's virtual centre or diagonals are neighbours of its
    // face's points on the one processor that has the face
    labelList valence(topology.extraNeighbours());
    forAll(edges, edgei)
    {
        if (countedEdge[edgei])
        {
            ++valence[edges[edgei].first()];
            ++valence[edges[edgei].second()];
        }
    }
    syncTools::syncPointList
    (
        mesh_, meshPoints_, valence, plusEqOp<label>(), label(0)
    );

    // The other half (mirror) or the next layer (section) doubles the
    // neighbours off the plane
    labelList nOnPlane(topology.nPoints(), Zero);
    for (const label edgei : edges_.closedEdges())
    {
        if (countedEdge[edgei])
        {
            ++nOnPlane[edges[edgei].first()];
            ++nOnPlane[edges[edgei].second()];
        }
    }
    syncTools::syncPointList
    (
        mesh_, meshPoints_, nOnPlane, plusEqOp<label>(), label(0)
    );
    forAll(valence, pointi)
    {
        if (edges_.kind(pointi))
        {
            valence[pointi] = 2*valence[pointi] - nOnPlane[pointi];
        }
    }

    topology.setGlobalCounts(edgeFaceCount, valence);
}

// ************************************************************************* //
