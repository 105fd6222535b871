/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "surfaceTopology.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
void Foam::surfaceTopology::restrictSums(List<Type>& values) const
{
    // Bunge et al. 2020: the refined mesh's operators are used as P^T L P
    const labelList& virtualFaces = virtualFace();
    forAll(virtualFaces, v)
    {
        const Type& centreValue = values[nPoints_ + v];
        const face& f = conformingFaces()[virtualFaces[v]];
        const scalarList& w = virtualWeights()[v];
        forAll(f, i)
        {
            values[f[i]] += w[i]*centreValue;
        }
    }
    values.setSize(nPoints_);
}


template<class Type>
void Foam::surfaceTopology::prolong
(
    const UList<Type>& values,
    List<Type>& extended
) const
{
    extended.setSize(nExtendedPoints());
    for (label pointi = 0; pointi < nPoints_; ++pointi)
    {
        extended[pointi] = values[pointi];
    }

    const labelList& virtualFaces = virtualFace();
    forAll(virtualFaces, v)
    {
        const face& f = conformingFaces()[virtualFaces[v]];
        const scalarList& w = virtualWeights()[v];
        Type centre(Zero);
        forAll(f, i)
        {
            centre += w[i]*values[f[i]];
        }
        extended[nPoints_ + v] = centre;
    }
}

// ************************************************************************* //
