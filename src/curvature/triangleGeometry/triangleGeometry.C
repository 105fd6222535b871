/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "triangleGeometry.H"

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
}

// ************************************************************************* //
