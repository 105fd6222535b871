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
    const coupling c(couplingOf(edges));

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
    labelList cppValues(c.nShared, nullValue);
    forAll(c.local, i)
    {
        cppValues[c.shared[i]] = values[c.local[i]];
    }

    globalMeshData::syncData
    (
        cppValues, c.slaves, c.transformedSlaves, c.slavesMap, cop
    );

    forAll(c.local, i)
    {
        values[c.local[i]] = cppValues[c.shared[i]];
    }
}

// ************************************************************************* //
