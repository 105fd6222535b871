/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "patchPointSynchroniser.H"
#include "globalMeshData.H"
#include "globalIndex.H"
#include "syncTools.H"
#include "FixedList.H"
#include "vectorTensorTransform.H"
#include "cyclicAMIPolyPatch.H"
#include "decomposedCopies.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- One row of a bundle: the fields' values at one item, padded to N
template<unsigned N>
using bundleRow = FixedList<scalar, N>;


//- Sum of two rows
struct rowPlusEq
{
    template<unsigned N>
    void operator()(bundleRow<N>& x, const bundleRow<N>& y) const
    {
        for (unsigned i = 0; i < N; ++i)
        {
            x[i] += y[i];
        }
    }
};


//- A rotation applied to the vector columns of rows: a seam partner's
//  (one row), or a coupling's (globalMeshData::syncData, all its rows)
class rowRotation
{
    //- First column of each vector
    const labelList& vectorColumns_;

public:

    explicit rowRotation(const labelList& vectorColumns)
    :
        vectorColumns_(vectorColumns)
    {}

    template<unsigned N>
    void operator()(const tensor& R, bundleRow<N>& row) const
    {
        for (const label c : vectorColumns_)
        {
            const vector v(R & vector(row[c], row[c + 1], row[c + 2]));
            row[c] = v.x();
            row[c + 1] = v.y();
            row[c + 2] = v.z();
        }
    }

    template<unsigned N>
    void operator()
    (
        const vectorTensorTransform& vt,
        const bool forward,
        List<bundleRow<N>>& rows
    ) const
    {
        if (!vt.hasR())
        {
            return;
        }
        const tensor R(forward ? vt.R() : vt.R().T());
        for (bundleRow<N>& row : rows)
        {
            operator()(R, row);
        }
    }
};


//- The bundle's values at the given local items, summed over copies on
//  the coupled patch (item indices shared), then with the partners'
//  across cyclicAMI seams; the seam items' values in the bundle's rows
//  seamRows (the items themselves, or their rows in a compact bundle)
template<unsigned N, class Coupling>
static void sumRows
(
    fieldBundle& fields,
    const Coupling& coupling,
    const globalIndexAndTransform& transforms,
    const cyclicAMISeams& seams,
    const bool edges,
    const labelList& seamRows
)
{
    labelList vectorColumns(fields.vectors.size());
    forAll(vectorColumns, v)
    {
        vectorColumns[v] = fields.scalars.size() + 3*v;
    }

    // A row of the bundle's values at a point (edge) and back
    const auto toRow = [&fields](const label item, bundleRow<N>& row)
    {
        label c = 0;
        for (const scalarField& f : fields.scalars)
        {
            row[c++] = f[item];
        }
        for (const vectorField& f : fields.vectors)
        {
            const vector& v = f[item];
            row[c++] = v.x();
            row[c++] = v.y();
            row[c++] = v.z();
        }
    };
    const auto fromRow = [&fields](const label item, const bundleRow<N>& row)
    {
        label c = 0;
        for (scalarField& f : fields.scalars)
        {
            f[item] = row[c++];
        }
        for (vectorField& f : fields.vectors)
        {
            f[item] = vector(row[c], row[c + 1], row[c + 2]);
            c += 3;
        }
    };

    const labelList& local = coupling.local;
    List<bundleRow<N>> rows(coupling.nShared, bundleRow<N>(scalar(0)));
    forAll(local, i)
    {
        toRow(local[i], rows[coupling.shared[i]]);
    }

    globalMeshData::syncData
    (
        rows,
        coupling.slaves,
        coupling.transformedSlaves,
        coupling.slavesMap,
        transforms,
        rowPlusEq(),
        rowRotation(vectorColumns)
    );

    forAll(local, i)
    {
        fromRow(local[i], rows[coupling.shared[i]]);
    }

    if (seams.empty(edges))
    {
        return;
    }
    List<bundleRow<N>> seamValues(seamRows.size());
    forAll(seamRows, i)
    {
        toRow(seamRows[i], seamValues[i]);
    }
    seams.combinePartners
    (
        edges, seamValues, rowPlusEq(), rowRotation(vectorColumns)
    );
    forAll(seamRows, i)
    {
        fromRow(seamRows[i], seamValues[i]);
    }
}


//- sumRows with the smallest row that holds the bundle
template<class Coupling>
static void sumBundle
(
    fieldBundle& fields,
    const Coupling& coupling,
    const globalIndexAndTransform& transforms,
    const cyclicAMISeams& seams,
    const bool edges,
    const labelList& seamRows
)
{
    const label n = fields.nColumns();
    #define sumRowsOf(N) \
        sumRows<N>(fields, coupling, transforms, seams, edges, seamRows)
    if (n <= 4) { sumRowsOf(4); }
    else if (n <= 8) { sumRowsOf(8); }
    else if (n <= 16) { sumRowsOf(16); }
    else if (n <= 32) { sumRowsOf(32); }
    else
    {
        FatalErrorInFunction
            << "A bundle of " << n << " columns: at most 32 travel together"
            << abort(FatalError);
    }
    #undef sumRowsOf
}

} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::boolList Foam::patchPointSynchroniser::countedPoints
(
    const polyMesh& mesh,
    const labelList& meshPoints
)
{
    const globalIndex global(mesh.nPoints());
    labelList owner(meshPoints.size());
    forAll(meshPoints, i)
    {
        owner[i] = global.toGlobal(meshPoints[i]);
    }
    const labelList ownId(owner);
    syncTools::syncPointList
    (
        mesh, meshPoints, owner, minEqOp<label>(), labelMax
    );

    boolList counted(owner.size(), false);
    forAll(owner, i)
    {
        counted[i] = (owner[i] == ownId[i]);
    }
    return counted;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::patchPointSynchroniser::patchPointSynchroniser
(
    const polyMesh& mesh,
    const labelList& meshPoints
)
:
    pointSynchroniser(countedPoints(mesh, meshPoints)),
    mesh_(mesh),
    meshPoints_(meshPoints)
{
    const Map<label>& coupled = mesh_.globalData().coupledPatch().meshPointMap();
    DynamicList<label> local(coupled.size());
    DynamicList<label> shared(coupled.size());
    forAll(meshPoints_, pointi)
    {
        const auto iter = coupled.cfind(meshPoints_[pointi]);
        if (iter.found())
        {
            local.append(pointi);
            shared.append(*iter);
        }
    }
    coupledPoints_.transfer(local);
    coupledPatchPoints_.transfer(shared);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::patchPointSynchroniser::setEdges(const edgeList& edges)
{
    const indirectPrimitivePatch& cpp = mesh_.globalData().coupledPatch();
    const edgeList& cppEdges = cpp.edges();
    const labelListList& cppPointEdges = cpp.pointEdges();

    // The coupled patch's local point of each local point (-1 off it)
    labelList cppPoint(meshPoints_.size(), -1);
    forAll(coupledPoints_, i)
    {
        cppPoint[coupledPoints_[i]] = coupledPatchPoints_[i];
    }

    DynamicList<label> local(coupledPoints_.size());
    DynamicList<label> shared(coupledPoints_.size());
    forAll(edges, edgei)
    {
        const label a = cppPoint[edges[edgei].first()];
        const label b = cppPoint[edges[edgei].second()];
        if (a < 0 || b < 0)
        {
            continue;
        }
        for (const label cppEdgei : cppPointEdges[a])
        {
            if (cppEdges[cppEdgei].otherVertex(a) == b)
            {
                local.append(edgei);
                shared.append(cppEdgei);
                break;
            }
        }
    }
    coupledEdges_.transfer(local);
    coupledPatchEdges_.transfer(shared);

    countedEdges_ = electCopies(true, edges.size());
    setExchangedEdges();
}


void Foam::patchPointSynchroniser::setExchangedEdges()
{
    const labelList& seamEdges = seams_.items(true).local;
    exchangedEdges_ = coupledEdges_;
    exchangedEdges_.append(seamEdges);
    inplaceUniqueSort(exchangedEdges_);

    const auto rowsOf = [this](const labelList& items)
    {
        labelList rows(items.size());
        forAll(items, i)
        {
            rows[i] = findSortedIndex(exchangedEdges_, items[i]);
        }
        return rows;
    };
    coupledEdgeRows_ = rowsOf(coupledEdges_);
    seamEdgeRows_ = rowsOf(seamEdges);
}


Foam::boolList Foam::patchPointSynchroniser::electCopies
(
    const bool edges,
    const label nEdges,
    const labelUList& side
) const
{
    // Of the copies on the first side (a point's cyclicAMI patch, the
    // same on its copies over processors: where the seam's two sides
    // coincide only to the precision the points were written with, the
    // side whose positions count is the same in every decomposition), the
    // smallest global index: a point's mesh point, an edge's index on its
    // processor
    const label n = edges ? nEdges : meshPoints_.size();
    labelList firstSide(n, labelMax);
    if (side.size())
    {
        firstSide = side;
        combineCopies(firstSide, minEqOp<label>(), labelMax, edges);
    }
    const globalIndex global(edges ? n : mesh_.nPoints());
    labelList owner(n);
    forAll(owner, i)
    {
        owner[i] =
            side.size() && side[i] != firstSide[i]
          ? labelMax
          : global.toGlobal(edges ? i : meshPoints_[i]);
    }
    const labelList ownId(owner);
    combineCopies(owner, minEqOp<label>(), labelMax, edges);
    boolList counted(n);
    forAll(owner, i)
    {
        counted[i] = (owner[i] == ownId[i]);
    }
    return counted;
}


bool Foam::patchPointSynchroniser::findDecomposedCopies
(
    const edgeList& edges,
    const labelList& pointPatch,
    decomposedCopies::itemCopies& pointCopies,
    decomposedCopies::itemCopies& edgeCopies
) const
{
    const label nPoints = meshPoints_.size();
    pointCopies.partners.setSize(nPoints);
    pointCopies.ownRank.setSize(nPoints, 0);
    edgeCopies.partners.setSize(edges.size());
    edgeCopies.ownRank.setSize(edges.size(), 0);
    // Sized as a copy of a list: from nPoints GCC's -O3 inlining warns
    // (-Walloc-size-larger-than, a size it cannot bound)
    boolList elsewhere(counted());
    elsewhere = false;
    const labelList undecomposed(decomposedCopies::undecomposedPoints(mesh_));
    if (undecomposed.empty())
    {
        return false;
    }

    // The copies the mesh couples are a group: the smallest global index
    // of its items
    const auto groupsOf = [this](const bool edges, const label n)
    {
        const globalIndex global(edges ? n : mesh_.nPoints());
        labelList groups(n);
        forAll(groups, i)
        {
            groups[i] = global.toGlobal(edges ? i : meshPoints_[i]);
        }
        combineCopies(groups, minEqOp<label>(), labelMax, edges);
        return groups;
    };

    // A point of a cyclicAMI seam has its partner there: copies' partners
    // too would leave the sums of some copies short of others'
    List<labelPair> keys(meshPoints_.size(), labelPair(-1, -1));
    forAll(keys, pointi)
    {
        if (pointPatch[pointi] < 0)
        {
            keys[pointi] = labelPair(undecomposed[meshPoints_[pointi]], -1);
        }
    }
    pointCopies = decomposedCopies::partners
    (
        keys, groupsOf(false, meshPoints_.size()), counted()
    );

    // An edge whose points both have copies elsewhere: its key, the pair
    // of its points' undecomposed indices (also where the mesh couples
    // it: a baffle's side cut by a processor face along the edge is one
    // group of its copies, the other side another)
    for (const label pointi : coupledPoints_)
    {
        elsewhere[pointi] = true;
    }
    bool any = false;
    forAll(pointCopies.partners, pointi)
    {
        if (pointCopies.partners[pointi].size())
        {
            elsewhere[pointi] = true;
            any = true;
        }
    }
    keys.setSize(edges.size());
    forAll(edges, edgei)
    {
        const edge& e = edges[edgei];
        keys[edgei] = labelPair(-1, -1);
        if (elsewhere[e.first()] && elsewhere[e.second()])
        {
            const label a = undecomposed[meshPoints_[e.first()]];
            const label b = undecomposed[meshPoints_[e.second()]];
            keys[edgei] = labelPair(min(a, b), max(a, b));
        }
    }
    edgeCopies = decomposedCopies::partners
    (
        keys, groupsOf(true, edges.size()), countedEdges_
    );
    return returnReduce(any, orOp<bool>());
}


void Foam::patchPointSynchroniser::setSeams(const edgeList& edges)
{
    // The cyclicAMI patch of each point, the same on every copy
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    Map<label> localPoint(2*meshPoints_.size());
    forAll(meshPoints_, pointi)
    {
        localPoint.insert(meshPoints_[pointi], pointi);
    }
    labelList pointPatch(meshPoints_.size(), -1);
    bool any = false;
    forAll(pbm, patchi)
    {
        if (!isA<cyclicAMIPolyPatch>(pbm[patchi]))
        {
            continue;
        }
        for (const label meshPointi : pbm[patchi].meshPoints())
        {
            const auto iter = localPoint.cfind(meshPointi);
            if (iter.found())
            {
                pointPatch[*iter] = max(pointPatch[*iter], patchi);
                any = true;
            }
        }
    }
    combineCopies(pointPatch, maxEqOp<label>(), label(-1));
    decomposedCopies::itemCopies pointCopies;
    decomposedCopies::itemCopies edgeCopies;
    const bool anyCopy =
        findDecomposedCopies(edges, pointPatch, pointCopies, edgeCopies);
    if (!returnReduce(any, orOp<bool>()) && !anyCopy)
    {
        return;
    }

    seams_ = cyclicAMISeams
    (
        mesh_, meshPoints_, edges, pointPatch, counted(), countedEdges_,
        pointCopies, edgeCopies
    );

    // The two sides of a seam are copies of one point (edge)
    if (!seams_.empty(false))
    {
        setCounted(electCopies(false, edges.size(), pointPatch));
    }
    if (!seams_.empty(true))
    {
        countedEdges_ = electCopies(true, edges.size());
    }
    setExchangedEdges();
}


Foam::patchPointSynchroniser::coupling
Foam::patchPointSynchroniser::couplingOf(const bool edges) const
{
    const globalMeshData& gd = mesh_.globalData();
    if (edges)
    {
        return coupling
        {
            coupledEdges_, coupledPatchEdges_, gd.coupledPatch().nEdges(),
            gd.globalEdgeSlaves(), gd.globalEdgeTransformedSlaves(),
            gd.globalEdgeSlavesMap()
        };
    }
    return coupling
    {
        coupledPoints_, coupledPatchPoints_, gd.coupledPatch().nPoints(),
        gd.globalPointSlaves(), gd.globalPointTransformedSlaves(),
        gd.globalPointSlavesMap()
    };
}


void Foam::patchPointSynchroniser::sumCopies(fieldBundle& fields) const
{
    countPointExchange();
    sumBundle
    (
        fields, couplingOf(false), mesh_.globalData().globalTransforms(),
        seams_, false, seams_.items(false).local
    );
}


void Foam::patchPointSynchroniser::sumEdgeCopies(fieldBundle& fields) const
{
    // The edges' coupling, with the coupled edges' rows in the compact
    // bundle for the edges themselves
    countEdgeExchange();
    const coupling edges(couplingOf(true));
    const coupling rows
    {
        coupledEdgeRows_, edges.shared, edges.nShared, edges.slaves,
        edges.transformedSlaves, edges.slavesMap
    };
    sumBundle
    (
        fields, rows, mesh_.globalData().globalTransforms(), seams_, true,
        seamEdgeRows_
    );
}


void Foam::patchPointSynchroniser::combineFlags(labelList& flags) const
{
    combineCopies(flags, bitOrEqOp<label>(), label(0));
}

// ************************************************************************* //
