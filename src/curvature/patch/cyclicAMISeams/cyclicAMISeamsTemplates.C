/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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
            top(s.rotation[i], value);
            cop(itemValues[i], value);
        }
    }
}


template<class Type, class CombineOp, class TransformOp>
void Foam::cyclicAMISeams::combineTransformedPartners
(
    List<Type>& itemValues,
    const CombineOp& cop,
    const TransformOp& transformOp
) const
{
    const seamItems& s = points_;
    if (!s.map)
    {
        return;
    }

    List<Type> distributed(itemValues);
    s.map->distribute(distributed);

    List<Type> value(1);
    forAll(s.local, i)
    {
        if (s.partner[i] >= 0)
        {
            value[0] = distributed[s.partner[i]];
            const bool rotates =
                cmptMax(cmptMag(s.rotation[i] - tensor::I)) > SMALL;
            transformOp
            (
                vectorTensorTransform(s.translation[i], s.rotation[i], rotates),
                true,
                value
            );
            cop(itemValues[i], value[0]);
        }
    }
}


// ************************************************************************* //
