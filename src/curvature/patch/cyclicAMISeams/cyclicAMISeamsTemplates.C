/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type, class CombineOp, class ItemTransform>
void Foam::cyclicAMISeams::combineWithPartners
(
    const bool edges,
    List<Type>& itemValues,
    const CombineOp& cop,
    const ItemTransform& transformOfItem
) const
{
    const seamItems& s = items(edges);
    if (!s.map)
    {
        return;
    }

    // Every item's value where its partners need it (the values before
    // any is combined)
    List<Type> distributed(itemValues);
    s.map->distribute(distributed);

    forAll(s.local, i)
    {
        if (s.partner[i] >= 0)
        {
            Type value(distributed[s.partner[i]]);
            transformOfItem(i, value);
            cop(itemValues[i], value);
        }
    }
}


template<class Type, class CombineOp, class TransformOp>
void Foam::cyclicAMISeams::combinePartners
(
    const bool edges,
    List<Type>& itemValues,
    const CombineOp& cop,
    const TransformOp& top
) const
{
    const seamItems& s = items(edges);
    combineWithPartners
    (
        edges, itemValues, cop,
        [&](const label i, Type& value) { top(s.rotation[i], value); }
    );
}


template<class Type, class CombineOp, class TransformOp>
void Foam::cyclicAMISeams::combineTransformedPartners
(
    List<Type>& itemValues,
    const CombineOp& cop,
    const TransformOp& transformOp
) const
{
    // transformOp takes lists, as globalMeshData::syncData's does
    List<Type> one(1);
    combineWithPartners
    (
        false, itemValues, cop,
        [&](const label i, Type& value)
        {
            const tensor& R = points_.rotation[i];
            const bool rotates = cmptMax(cmptMag(R - tensor::I)) > SMALL;
            one[0] = value;
            transformOp
            (
                vectorTensorTransform(points_.translation[i], R, rotates),
                true,
                one
            );
            value = one[0];
        }
    );
}


// ************************************************************************* //
