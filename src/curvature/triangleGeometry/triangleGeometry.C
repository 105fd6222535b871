/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "triangleGeometry.H"
#include "mathematicalConstants.H"
#include "unitConversion.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

// The C1 step 3x^2 - 2x^3 of x clamped to [0, 1]; 0 for NaN
Foam::scalar smoothStep(const Foam::scalar x)
{
    if (!(x > 0))
    {
        return 0;
    }
    if (x >= 1)
    {
        return 1;
    }
    return x*x*(3 - 2*x);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::triangleShape Foam::triangleShape::of
(
    const point& a,
    const point& b,
    const point& c
)
{
    const FixedList<point, 3> corners({a, b, c});

    triangleShape shape;
    const scalar twiceArea = mag((b - a) ^ (c - a));
    shape.area = 0.5*twiceArea;

    for (label i = 0; i < 3; ++i)
    {
        const point& here = corners[i];
        const vector toNext = corners[(i + 1) % 3] - here;
        const vector toPrev = corners[(i + 2) % 3] - here;
        const scalar cosine = toNext & toPrev;

        shape.sqrEdge[(i + 2) % 3] = magSqr(toNext);
        // No division by zero: solvers trap floating-point exceptions, and
        // a zero-area triangle is marked invalid and skipped anyway
        shape.cot[i] =
            std::isgreater(twiceArea, scalar(0)) ? cosine/twiceArea : 0;
        shape.angle[i] = ::atan2(twiceArea, cosine);
    }

    return shape;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::triangleGeometry::weighFans
(
    const surfaceTopology& topology,
    const pointField& points
)
{
    // Constants of the fan weights (see the header)
    const scalar q0 = 0.2;
    const scalar thetaLim = degToRad(100);
    const scalar dTheta = degToRad(10);
    const scalar epsilon = 1e-3;

    const labelList& weightedFaces = topology.weightedFaces();
    const List<labelListList>& faceFans = topology.faceFans();

    forAll(weightedFaces, facei)
    {
        const face& f = topology.faces()[weightedFaces[facei]];
        const labelListList& fans = faceFans[facei];
        const vector areaNormal = f.areaNormal(points);
        const scalar areaMag = mag(areaNormal);
        const vector unitNormal =
            std::isgreater(areaMag, scalar(0)) ? areaNormal/areaMag : Zero;

        scalarList omega(fans.size());
        scalar omegaSum = 0;
        forAll(fans, fani)
        {
            scalar validity = 1;
            scalar acuteness = 1;
            for (const label trii : fans[fani])
            {
                const triangleShape& shape = shapes_[trii];
                const scalar perimeterSqr =
                    shape.sqrEdge[0] + shape.sqrEdge[1] + shape.sqrEdge[2];
                const scalar quality =
                    perimeterSqr > 0
                  ? 4*::sqrt(3.0)*(areaVectors_[trii] & unitNormal)
                   /perimeterSqr
                  : 0;
                // An invalid (zero-area) triangle removes its fan: its
                // s(q/q0) < 1e-20 there, so the step is not felt
                validity *= valid_[trii] ? smoothStep(quality/q0) : 0;
                acuteness *= smoothStep
                (
                    (thetaLim - shape.angle[shape.largestAngle()])/dTheta
                );
            }
            omega[fani] = validity*(acuteness + epsilon);
            omegaSum += omega[fani];
        }

        if (!(omegaSum > 0))
        {
            // No point sees the whole face: the fan average, flagged
            for (const labelList& fan : fans)
            {
                for (const label trii : fan)
                {
                    valid_[trii] = false;
                }
            }
            continue;
        }

        for (const labelList& fan : fans)
        {
            for (const label trii : fan)
            {
                weights_[trii] = 0;
            }
        }
        forAll(fans, fani)
        {
            for (const label trii : fans[fani])
            {
                weights_[trii] += omega[fani]/omegaSum;
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::triangleGeometry::update
(
    const surfaceTopology& topology,
    const pointField& points
)
{
    const triFaceList& triangles = topology.triangles();

    shapes_.setSize(triangles.size());
    areaVectors_.setSize(triangles.size());
    valid_.setSize(triangles.size());

    forAll(triangles, trii)
    {
        const triFace& tri = triangles[trii];
        const point& a = points[tri[0]];
        const point& b = points[tri[1]];
        const point& c = points[tri[2]];

        triangleShape& shape = shapes_[trii];
        shape = triangleShape::of(a, b, c);
        areaVectors_[trii] = 0.5*((b - a) ^ (c - a));

        const scalar perimeterSqr =
            shape.sqrEdge[0] + shape.sqrEdge[1] + shape.sqrEdge[2];

        // Zero area to round-off: the cotangents are meaningless
        valid_[trii] =
            std::isfinite(shape.area)
         && std::isfinite(perimeterSqr)
         && shape.area > 1e-12*perimeterSqr;
    }

    weights_ = topology.triangleWeights();
    weighFans(topology, points);
}

// ************************************************************************* //
