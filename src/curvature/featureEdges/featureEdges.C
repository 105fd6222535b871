/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "featureEdges.H"
#include "EdgeMap.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::curvatureKernels::edgeNormalSums
(
    const surfaceTopology& topology,
    const pointField& points,
    vectorField& sums,
    scalarField& nFaces
)
{
    const edgeList& edges = topology.edges();
    EdgeMap<label> edgeIndex(2*edges.size());
    forAll(edges, edgei)
    {
        edgeIndex.insert(edges[edgei], edgei);
    }

    sums.setSize(edges.size());
    nFaces.setSize(edges.size());
    sums = Zero;
    nFaces = Zero;
    for (const face& f : topology.faces())
    {
        const vector areaNormal = f.areaNormal(points);
        const scalar areaMag = mag(areaNormal);
        if (!std::isgreater(areaMag, scalar(0)))
        {
            continue;
        }
        forAll(f, i)
        {
            const auto iter = edgeIndex.cfind(edge(f[i], f.nextLabel(i)));
            if (iter.found())
            {
                sums[*iter] += areaNormal/areaMag;
                nFaces[*iter] += 1;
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
