/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "globalMeshData.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CombineOp>
void Foam::patchPointSynchroniser::combineCopies
(
    labelList& values,
    const CombineOp& cop,
    const label nullValue,
    const bool edges
) const
{
    const globalMeshData& gd = mesh_.globalData();
    const indirectPrimitivePatch& cpp = gd.coupledPatch();
    const labelList& local = edges ? coupledEdges_ : coupledPoints_;
    const labelList& shared = edges ? coupledPatchEdges_ : coupledPatchPoints_;

    if (edges)
    {
        countEdgeExchange();
    }
    else
    {
        countPointExchange();
    }

    // A copy of an item that is not on the surface here takes part with
    // the null value of the operation
    labelList cppValues(edges ? cpp.nEdges() : cpp.nPoints(), nullValue);
    forAll(local, i)
    {
        cppValues[shared[i]] = values[local[i]];
    }

    globalMeshData::syncData
    (
        cppValues,
        edges ? gd.globalEdgeSlaves() : gd.globalPointSlaves(),
        edges
      ? gd.globalEdgeTransformedSlaves()
      : gd.globalPointTransformedSlaves(),
        edges ? gd.globalEdgeSlavesMap() : gd.globalPointSlavesMap(),
        cop
    );

    forAll(local, i)
    {
        values[local[i]] = cppValues[shared[i]];
    }
}

// ************************************************************************* //
