/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "triangleGeometry.H"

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
