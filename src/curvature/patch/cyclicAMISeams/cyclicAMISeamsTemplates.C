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

    // In the order of the item's partners and its own value, the same on
    // every copy: the totals agree to the bit
    forAll(s.local, i)
    {
        const labelList& partners = s.partners[i];
        const label own = s.ownRank[i];
        const auto valueOf = [&](const label k)
        {
            if (k == own)
            {
                return itemValues[i];
            }
            Type value(distributed[partners[k < own ? k : k - 1]]);
            transformOfItem(i, value);
            return value;
        };
        if (partners.size())
        {
            Type total(valueOf(0));
            for (label k = 1; k <= partners.size(); ++k)
            {
                cop(total, valueOf(k));
            }
            itemValues[i] = total;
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
