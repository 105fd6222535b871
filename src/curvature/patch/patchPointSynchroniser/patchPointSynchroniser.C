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


//- A coupling's rotation applied to the vector columns of rows
class rowTransform
{
    //- First column of each vector
    const labelList& vectorColumns_;

public:

    explicit rowTransform(const labelList& vectorColumns)
    :
        vectorColumns_(vectorColumns)
    {}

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
            for (const label c : vectorColumns_)
            {
                const vector v(R & vector(row[c], row[c + 1], row[c + 2]));
                row[c] = v.x();
                row[c + 1] = v.y();
                row[c + 2] = v.z();
            }
        }
    }
};


//- The bundle's values at the given local items, summed over copies on
//  the coupled patch (item indices shared)
template<unsigned N, class Coupling>
static void sumRows
(
    fieldBundle& fields,
    const Coupling& c,
    const globalIndexAndTransform& transforms
)
{
    labelList vectorColumns(fields.vectors.size());
    forAll(vectorColumns, v)
    {
        vectorColumns[v] = fields.scalars.size() + 3*v;
    }

    const labelList& local = c.local;
    List<bundleRow<N>> rows(c.nShared, bundleRow<N>(scalar(0)));
    forAll(local, i)
    {
        bundleRow<N>& row = rows[c.shared[i]];
        label c = 0;
        for (const scalarField& f : fields.scalars)
        {
            row[c++] = f[local[i]];
        }
        for (const vectorField& f : fields.vectors)
        {
            const vector& v = f[local[i]];
            row[c++] = v.x();
            row[c++] = v.y();
            row[c++] = v.z();
        }
    }

    globalMeshData::syncData
    (
        rows,
        c.slaves,
        c.transformedSlaves,
        c.slavesMap,
        transforms,
        rowPlusEq(),
        rowTransform(vectorColumns)
    );

    forAll(local, i)
    {
        const bundleRow<N>& row = rows[c.shared[i]];
        label c = 0;
        for (scalarField& f : fields.scalars)
        {
            f[local[i]] = row[c++];
        }
        for (vectorField& f : fields.vectors)
        {
            f[local[i]] = vector(row[c], row[c + 1], row[c + 2]);
            c += 3;
        }
    }
}


//- sumRows with the smallest row that holds the bundle
template<class Coupling>
static void sumBundle
(
    fieldBundle& fields,
    const Coupling& c,
    const globalIndexAndTransform& transforms
)
{
    const label n = fields.nColumns();
    #define sumRowsOf(N) sumRows<N>(fields, c, transforms)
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

    // One copy of each edge counts it: the smallest global edge index
    const globalIndex global(edges.size());
    labelList owner(edges.size());
    forAll(owner, edgei)
    {
        owner[edgei] = global.toGlobal(edgei);
    }
    const labelList ownId(owner);
    combineCopies(owner, minEqOp<label>(), labelMax, true);
    countedEdges_.setSize(edges.size());
    forAll(owner, edgei)
    {
        countedEdges_[edgei] = (owner[edgei] == ownId[edgei]);
    }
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
    sumBundle(fields, couplingOf(false), mesh_.globalData().globalTransforms());
}


void Foam::patchPointSynchroniser::sumEdgeCopies(fieldBundle& fields) const
{
    countEdgeExchange();
    sumBundle(fields, couplingOf(true), mesh_.globalData().globalTransforms());
}


void Foam::patchPointSynchroniser::combineFlags(labelList& flags) const
{
    combineCopies(flags, bitOrEqOp<label>(), label(0));
}

// ************************************************************************* //
