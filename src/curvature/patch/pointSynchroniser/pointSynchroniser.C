/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "pointSynchroniser.H"
#include "listReduce.H"
#include "ops.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::pointSynchroniser::pointSynchroniser(const label nPoints)
:
    counted_(nPoints, true)
{}


Foam::pointSynchroniser::pointSynchroniser(const boolList& counted)
:
    counted_(counted)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::pointSynchroniser::sumCopies(fieldBundle&) const
{
    countPointExchange();
}


void Foam::pointSynchroniser::sumCopies(scalarField& values) const
{
    fieldBundle fields;
    sumCopies(fields.add(values));
}


void Foam::pointSynchroniser::sumCopies(vectorField& values) const
{
    fieldBundle fields;
    sumCopies(fields.add(values));
}


void Foam::pointSynchroniser::sumEdgeCopies(fieldBundle&) const
{
    countEdgeExchange();
}


void Foam::pointSynchroniser::combineFlags(labelList&) const
{
    countPointExchange();
}


void Foam::pointSynchroniser::sumReduce(List<scalar>& values) const
{
    ++counts_.reductions;
    listReduce(values, plusEqOp<scalar>());
}


void Foam::pointSynchroniser::maxReduce(List<scalar>& values) const
{
    ++counts_.reductions;
    listReduce(values, maxEqOp<scalar>());
}


void Foam::pointSynchroniser::firstPointReduce(point& p) const
{
    ++counts_.reductions;
    reduce(p, [](const point& a, const point& b) { return first(a, b); });
}


const Foam::point& Foam::pointSynchroniser::first
(
    const point& a,
    const point& b
)
{
    for (direction c = 0; c < point::nComponents; ++c)
    {
        if (a[c] != b[c])
        {
            return a[c] < b[c] ? a : b;
        }
    }
    return a;
}

// ************************************************************************* //
