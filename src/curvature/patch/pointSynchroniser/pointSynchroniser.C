/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "pointSynchroniser.H"
#include "edgeCompletion.H"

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

void Foam::pointSynchroniser::useCountedCopyFlags(labelList& flags) const
{
    forAll(flags, pointi)
    {
        if (!counted_[pointi])
        {
            flags[pointi] = 0;
        }
    }
    combineFlags(flags);
}


void Foam::pointSynchroniser::sum(scalarField& values) const
{
    sumCopies(values);
    edges().mirror(values);
}


void Foam::pointSynchroniser::sum(vectorField& values) const
{
    sumCopies(values);
    edges().mirror(values);
}


const Foam::edgeCompletion& Foam::pointSynchroniser::edges() const
{
    static const edgeCompletion none;
    return none;
}

// ************************************************************************* //
