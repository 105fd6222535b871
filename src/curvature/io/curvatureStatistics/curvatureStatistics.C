/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "curvatureStatistics.H"
#include "curvatureConstraint.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::curvatureStatistics::curvatureStatistics()
:
    quantities_(curvatureQuantity::statisticsQuantities()),
    values_(quantities_.size())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::curvatureStatistics::addLocalParts
(
    const curvatureConstraint& constraint,
    scalarList& sums,
    scalarList& maxima
) const
{
    // Each point once over the processors: the sums and the mean
    const boolList& includedOnce = constraint.inclusion().pointIncludedOnce();
    for (const curvatureQuantity& q : quantities_)
    {
        const tmp<scalarField> tvalues(q.scalarValues(constraint));
        const scalarField& values = tvalues();
        scalar localMin = VGREAT;
        scalar localMax = -VGREAT;
        scalar localSum = 0;
        forAll(includedOnce, pointi)
        {
            if (includedOnce[pointi])
            {
                const scalar v = values[pointi];
                localMin = min(localMin, v);
                localMax = max(localMax, v);
                localSum += v;
            }
        }
        sums.append(localSum);
        maxima.append(localMax);
        maxima.append(-localMin);
    }
}


void Foam::curvatureStatistics::setReduced
(
    const curvatureConstraint& constraint,
    const UList<scalar>& sums,
    const UList<scalar>& maxima
)
{
    const label nIncluded = constraint.inclusion().nIncludedPoints();
    forAll(values_, q)
    {
        minMaxMean& s = values_[q];
        s = minMaxMean();
        if (nIncluded)
        {
            s.min = -maxima[2*q + 1];
            s.max = maxima[2*q];
            s.mean = sums[q]/nIncluded;
        }
    }
}


// ************************************************************************* //
