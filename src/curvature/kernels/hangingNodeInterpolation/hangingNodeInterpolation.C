/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "hangingNodeInterpolation.H"
#include "principalCurvatures.H"
#include "curvatureFlags.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::scalar Foam::curvatureKernels::chordParameter
(
    const point& a,
    const point& h,
    const point& b
)
{
    const vector chord = b - a;
    return ((h - a) & chord)/magSqr(chord);
}


void Foam::curvatureKernels::interpolateHangingNodes
(
    const hangingNodes& nodes,
    const pointField& points,
    nodalCurvature& fields
)
{
    const labelList& node = nodes.nodes();
    const List<labelPair>& ends = nodes.chordEnds();
    for (label k = node.size() - 1; k >= 0; --k)
    {
        const label h = node[k];
        const label a = ends[k].first();
        const label b = ends[k].second();
        const scalar t = chordParameter(points[a], points[h], points[b]);
        const auto lerp = [t](const scalar va, const scalar vb)
        {
            return (1 - t)*va + t*vb;
        };

        fields.H[h] = lerp(fields.H[a], fields.H[b]);
        fields.K[h] = lerp(fields.K[a], fields.K[b]);
        fields.area[h] = lerp(fields.area[a], fields.area[b]);
        const vector n = (1 - t)*fields.normal[a] + t*fields.normal[b];
        const scalar nMag = mag(n);
        fields.normal[h] = nMag > 0 ? n/nMag : vector::zero;

        // The value is the chord ends': so is whatever keeps it out of the
        // constraint (a feature's, a boundary's, a non-finite one)
        label& flags = fields.flags[h];
        flags |=
            (fields.flags[a] | fields.flags[b])
          & curvatureFlags::inheritedByInterpolation;
        flags &= ~curvatureFlags::umbilicClamped;
        if
        (
            principalCurvatures
            (
                fields.H[h], fields.K[h], fields.area[h],
                fields.k1[h], fields.k2[h]
            )
        )
        {
            flags |= curvatureFlags::umbilicClamped;
        }
        fields.totalCurvature[h] = totalCurvature(fields.k1[h], fields.k2[h]);
    }
}


void Foam::curvatureKernels::interpolateHangingNodesAdjoint
(
    const hangingNodes& nodes,
    const pointField& points,
    const nodalCurvature& fields,
    scalarField& dCdH,
    scalarField& dCdK,
    vectorField& dCdx
)
{
    const labelList& node = nodes.nodes();
    const List<labelPair>& ends = nodes.chordEnds();
    forAll(node, k)
    {
        const label h = node[k];
        const label a = ends[k].first();
        const label b = ends[k].second();
        const vector chord = points[b] - points[a];
        const scalar length2 = magSqr(chord);
        const vector offset = points[h] - points[a];
        const scalar t = (offset & chord)/length2;

        const scalar gH = dCdH[h];
        const scalar gK = dCdK[h];
        dCdH[a] += (1 - t)*gH;
        dCdH[b] += t*gH;
        dCdK[a] += (1 - t)*gK;
        dCdK[b] += t*gK;
        dCdH[h] = 0;
        dCdK[h] = 0;

        // t = (x_h - x_a).c/|c|^2, c = x_b - x_a
        const scalar dCdt =
            gH*(fields.H[b] - fields.H[a]) + gK*(fields.K[b] - fields.K[a]);
        const vector dtdh = chord/length2;
        const vector dtdb = offset/length2 - 2*t*chord/length2;
        dCdx[h] += dCdt*dtdh;
        dCdx[b] += dCdt*dtdb;
        dCdx[a] -= dCdt*(dtdh + dtdb);
    }
}

// ************************************************************************* //
