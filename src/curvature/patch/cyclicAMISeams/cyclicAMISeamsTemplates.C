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

// ************************************************************************* //
