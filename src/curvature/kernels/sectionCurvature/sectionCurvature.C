/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sectionCurvature.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::curvatureKernels::accumulateSection
(
    const edgeList& sectionEdges,
    const pointField& points,
    vectorField& laplacian,
    scalarField& length,
    vectorField& tangent
)
{
    laplacian.setSize(points.size());
    length.setSize(points.size());
    tangent.setSize(points.size());
    laplacian = Zero;
    length = Zero;
    tangent = Zero;

    for (const edge& e : sectionEdges)
    {
        const vector d = points[e.second()] - points[e.first()];
        const scalar magD = mag(d);
        if (!(magD > 0))
        {
            continue;
        }

        // The 1D analogue of eq. 2.35: the unit vector towards each end
        laplacian[e.first()] += d/magD;
        laplacian[e.second()] -= d/magD;
        length[e.first()] += 0.5*magD;
        length[e.second()] += 0.5*magD;

        // The circle's tangent (see the header), into and out of the edge
        tangent[e.first()] += d/sqr(magD);
        tangent[e.second()] += d/sqr(magD);
    }
}


void Foam::curvatureKernels::accumulateSectionAdjoint
(
    const edgeList& sectionEdges,
    const pointField& points,
    const vectorField& dCdLaplacian,
    const scalarField& dCdLength,
    const vectorField& dCdTangent,
    vectorField& dCdx
)
{
    for (const edge& e : sectionEdges)
    {
        const label a = e.first();
        const label b = e.second();
        const vector d = points[b] - points[a];
        const scalar magD = mag(d);
        if (!(magD > 0))
        {
            continue;
        }
        const vector unitD = d/magD;

        // d/dd of d/|d|, |d|/2 and d/|d|^2, each symmetric
        const vector dLap = dCdLaplacian[a] - dCdLaplacian[b];
        const vector dTan = dCdTangent[a] + dCdTangent[b];
        const vector dCdd =
            (dLap - (dLap & unitD)*unitD)/magD
          + 0.5*(dCdLength[a] + dCdLength[b])*unitD
          + (dTan - 2*(dTan & unitD)*unitD)/sqr(magD);

        dCdx[b] += dCdd;
        dCdx[a] -= dCdd;
    }
}


// ************************************************************************* //
