/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "featureEdges.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureKernels
{

//- |n1 + n2|^2 = 2 + 2 cos(angle): below it, the edge is a crease
static scalar creaseLimit(const scalar featureAngle)
{
    return 2 + 2*::cos(featureAngle);
}

} // End namespace curvatureKernels
} // End namespace Foam


void Foam::curvatureKernels::featureEdges
(
    const surfaceTopology& topology,
    const surfaceGeometry& geometry,
    const labelUList& exchangedEdges,
    const scalar featureAngle,
    labelList& edgeState,
    boolList& feature,
    vectorField& exchangedNormalSums,
    scalarField& exchangedFaceCounts
)
{
    const CompactListList<label>& faceEdges = topology.faceEdges();
    const scalarField& areas = geometry.areas();
    const vectorField& areaVectors = geometry.areaVectors();
    const labelUList& exchanged = exchangedEdges;
    const label nEdges = topology.edges().size();

    // The state of each edge: the one face met so far (>= 0), none (-1),
    // two met (twoFaces) or more (moreFaces); an exchanged edge's row r
    // as -2 - r
    const label none = -1;
    const label twoFaces = faceEdges.size();
    const label moreFaces = twoFaces + 1;
    edgeState.setSize(nEdges);
    edgeState = none;
    forAll(exchanged, row)
    {
        edgeState[exchanged[row]] = -2 - row;
    }
    vectorField& sums = exchangedNormalSums;
    scalarField& nFaces = exchangedFaceCounts;
    sums.setSize(exchanged.size());
    sums = Zero;
    nFaces.setSize(exchanged.size());
    nFaces = Zero;
    feature.setSize(nEdges);
    feature = false;

    const scalar limit = creaseLimit(featureAngle);
    forAll(faceEdges, facei)
    {
        // Zero where not finite
        if (!(areas[facei] > 0))
        {
            continue;
        }
        const vector unitNormal = areaVectors[facei]/areas[facei];
        for (const label edgei : faceEdges[facei])
        {
            if (edgei < 0)
            {
                continue;
            }
            label& state = edgeState[edgei];
            if (state <= -2)
            {
                sums[-2 - state] += unitNormal;
                nFaces[-2 - state] += 1;
            }
            else if (state == none)
            {
                state = facei;
            }
            else if (state < twoFaces)
            {
                const vector first = areaVectors[state]/areas[state];
                feature[edgei] = magSqr(first + unitNormal) < limit;
                state = twoFaces;
            }
            else
            {
                feature[edgei] = false;
                state = moreFaces;
            }
        }
    }
}


void Foam::curvatureKernels::featureEdgesFinish
(
    const labelUList& exchangedEdges,
    const scalar featureAngle,
    const vectorField& exchangedNormalSums,
    const scalarField& exchangedFaceCounts,
    boolList& feature
)
{
    const scalar limit = creaseLimit(featureAngle);
    forAll(exchangedEdges, row)
    {
        feature[exchangedEdges[row]] =
            exchangedFaceCounts[row] == 2
         && magSqr(exchangedNormalSums[row]) < limit;
    }
}


// ************************************************************************* //
