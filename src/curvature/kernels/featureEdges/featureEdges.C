/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "featureEdges.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::curvatureKernels::edgeNormalSums
(
    const surfaceTopology& topology,
    const surfaceGeometry& geometry,
    vectorField& sums,
    scalarField& nFaces
)
{
    const label nEdges = topology.edges().size();
    sums.setSize(nEdges);
    nFaces.setSize(nEdges);
    sums = Zero;
    nFaces = Zero;

    const CompactListList<label>& faceEdges = topology.faceEdges();
    const scalarField& areas = geometry.areas();
    forAll(faceEdges, facei)
    {
        // Zero where not finite
        const scalar areaMag = areas[facei];
        if (!(areaMag > 0))
        {
            continue;
        }
        const vector unitNormal = geometry.areaVectors()[facei]/areaMag;
        for (const label edgei : faceEdges[facei])
        {
            if (edgei >= 0)
            {
                sums[edgei] += unitNormal;
                nFaces[edgei] += 1;
            }
        }
    }
}


Foam::boolList Foam::curvatureKernels::featureEdges
(
    const vectorField& sums,
    const scalarField& nFaces,
    const scalar featureAngle
)
{
    // |n1 + n2|^2 = 2 + 2 cos(angle)
    const scalar limit = 2 + 2*::cos(featureAngle);
    boolList result(sums.size(), false);
    forAll(result, edgei)
    {
        result[edgei] = nFaces[edgei] == 2 && magSqr(sums[edgei]) < limit;
    }
    return result;
}

// ************************************************************************* //
