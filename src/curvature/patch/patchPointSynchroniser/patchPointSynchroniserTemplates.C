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

    // Across cyclicAMI seams, after the processors
    if (!seams_.empty(edges))
    {
        const labelList& seamItems = seams_.items(edges).local;
        labelList seamValues(labelUIndList(values, seamItems));
        seams_.combinePartners
        (
            edges, seamValues, cop, [](const tensor&, label&) {}
        );
        forAll(seamItems, i)
        {
            values[seamItems[i]] = seamValues[i];
        }
    }
}


template<class Type, class CombineOp, class TransformOp>
void Foam::patchPointSynchroniser::combineTransformedCopies
(
    List<Type>& values,
    const CombineOp& cop,
    const TransformOp& transformOp,
    const Type& nullValue
) const
{
    countPointExchange();
    const coupling c(couplingOf(false));

    List<Type> cppValues(c.nShared, nullValue);
    forAll(c.local, i)
    {
        cppValues[c.shared[i]] = values[c.local[i]];
    }

    globalMeshData::syncData
    (
        cppValues,
        c.slaves,
        c.transformedSlaves,
        c.slavesMap,
        mesh_.globalData().globalTransforms(),
        cop,
        transformOp
    );

    forAll(c.local, i)
    {
        values[c.local[i]] = cppValues[c.shared[i]];
    }

    // Across cyclicAMI seams, after the processors
    if (!seams_.empty(false))
    {
        const labelList& seamPoints = seams_.items(false).local;
        List<Type> seamValues(UIndirectList<Type>(values, seamPoints));
        seams_.combineTransformedPartners(seamValues, cop, transformOp);
        forAll(seamPoints, i)
        {
            values[seamPoints[i]] = seamValues[i];
        }
    }
}

// ************************************************************************* //
