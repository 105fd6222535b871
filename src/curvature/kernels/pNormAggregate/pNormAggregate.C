/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "pNormAggregate.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::scalar Foam::curvatureKernels::pNormLargest
(
    const scalarUList& values,
    const boolUList& included
)
{
    scalar largest = 0;
    forAll(values, i)
    {
        if (included[i])
        {
            largest = max(largest, mag(values[i]));
        }
    }
    return largest;
}


Foam::scalar Foam::curvatureKernels::pNormSum
(
    const scalarUList& values,
    const boolUList& included,
    const scalar p,
    const scalar largest
)
{
    scalar sum = 0;
    if (largest > 0)
    {
        forAll(values, i)
        {
            if (included[i])
            {
                sum += ratioPower(mag(values[i])/largest, p);
            }
        }
    }
    return sum;
}


Foam::tmp<Foam::scalarField> Foam::curvatureKernels::pNormGradient
(
    const scalarUList& values,
    const boolUList& included,
    const scalar p,
    const scalar value
)
{
    auto tgradient = tmp<scalarField>::New(values.size(), Zero);
    if (!(value > 0))
    {
        return tgradient;
    }
    scalarField& gradient = tgradient.ref();
    forAll(values, i)
    {
        if (included[i])
        {
            gradient[i] =
                sign(values[i])*ratioPower(mag(values[i])/value, p - 1);
        }
    }
    return tgradient;
}

// ************************************************************************* //
