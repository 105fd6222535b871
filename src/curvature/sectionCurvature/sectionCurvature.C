/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sectionCurvature.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::curvatureKernels::accumulateSectionTangents
(
    const edgeList& edges,
    const labelUList& sectionEdges,
    const pointField& points,
    vectorField& tangentSum,
    scalarField& length
)
{
    tangentSum.setSize(points.size());
    length.setSize(points.size());
    tangentSum = Zero;
    length = Zero;

    for (const label edgei : sectionEdges)
    {
        const edge& e = edges[edgei];
        const vector d = points[e.second()] - points[e.first()];
        const scalar magD = mag(d);
        if (!(magD > 0))
        {
            continue;
        }

        // The 1D analogue of eq. 2.35: the unit tangent towards each end
        tangentSum[e.first()] += d/magD;
        tangentSum[e.second()] -= d/magD;
        length[e.first()] += 0.5*magD;
        length[e.second()] += 0.5*magD;
    }
}

// ************************************************************************* //
