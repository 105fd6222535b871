/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

Class
    Foam::triangleGeometry

Description
    Geometry of the weighted triangles of a surfaceTopology, recomputed when
    the points move: for each triangle its area vector, and the shape
    quantities every area scheme and the Laplace-Beltrami operator read.

    For the vertex i of a triangle (i = 0, 1, 2):
    \vartable
        sqrEdge[i] | squared length of the edge opposite vertex i
        cot[i]     | cotangent of the interior angle at vertex i
        angle[i]   | interior angle at vertex i [rad]
    \endvartable

    The angle is atan2(|e1 x e2|, e1 . e2), the same value as the arccos of
    eq. 3.10 but accurate near 0 and pi.  The cotangent is
    (e1 . e2)/(2 A) (Appendix B).  A triangle whose area is zero to
    round-off, or whose points are not finite, is marked invalid; the
    estimators skip it and flag its points.

    Triangle weights: the topology's, except for the faces it weights by
    shape (polygons validFans, faces of 5 or more points).  There each fan
    triangulation T of the face gets
        omega_T = prod_t s(q_t/q0) (prod_t s((theta_lim - theta_t)/dtheta)
                  + epsilon)
    over its triangles t, with s(x) = 3x^2 - 2x^3 on [0, 1] (0 below, 1
    above: C1), q_t = 4 sqrt(3) (a_t . n_f)/(sum of squared edges) the
    signed shape quality of t against the face's unit normal n_f (1 for an
    equilateral triangle, 0 for a zero-area one, negative if folded),
    q0 = 0.2, theta_t the largest angle of t, theta_lim = 100 deg,
    dtheta = 10 deg, epsilon = 1e-3.  A triangle's weight is the sum of
    omega_T over the fans containing it over the sum of all omega_T.  So
    a fan with a folded or zero-area triangle (a collinear hanging node,
    a non-convex face) has no weight, fans without obtuse triangles are
    preferred (the mixed area schemes handle obtuse triangles worst), a
    well-shaped convex face is the plain fan average of the thesis's
    generalisation, and the weights are C1 in the points.  A face with no
    fan of positive weight (no point sees the whole face) keeps the fan
    average and its triangles are marked invalid, so its points are
    flagged degenerate.

SourceFiles
    triangleGeometry.C

\*---------------------------------------------------------------------------*/

#ifndef triangleGeometry_H
#define triangleGeometry_H

#include "surfaceTopology.H"
#include "pointField.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Struct triangleShape Declaration
\*---------------------------------------------------------------------------*/

//- What an area scheme needs to know of one triangle
struct triangleShape
{
    scalar area;
    FixedList<scalar, 3> sqrEdge;
    FixedList<scalar, 3> cot;
    FixedList<scalar, 3> angle;

    //- Index of the largest interior angle
    label largestAngle() const
    {
        label i = 0;
        if (angle[1] > angle[i]) i = 1;
        if (angle[2] > angle[i]) i = 2;
        return i;
    }

    //- The shape of the triangle with these corners
    static triangleShape of(const point& a, const point& b, const point& c);
};


/*---------------------------------------------------------------------------*\
                      Class triangleGeometry Declaration
\*---------------------------------------------------------------------------*/

class triangleGeometry
{
    // Private Data

        List<triangleShape> shapes_;

        //- Area vector (1/2 (r1 - r0) x (r2 - r0)), eq. 2.21
        vectorField areaVectors_;

        //- False for zero-area or non-finite triangles, and for the
        //  triangles of a weighted face without a valid fan
        boolList valid_;

        //- Weight of each triangle in its face's average: the topology's,
        //  or for weighted faces (validFans) from their fans' shapes
        scalarList weights_;


    // Private Member Functions

        //- The weights of the fans of the weighted faces
        void weighFans
        (
            const surfaceTopology& topology,
            const pointField& points
        );


public:

    // Constructors

        //- Empty, for update()
        triangleGeometry() = default;


    // Member Functions

        //- Recompute from the points
        void update(const surfaceTopology& topology, const pointField& points);

        const List<triangleShape>& shapes() const { return shapes_; }
        const vectorField& areaVectors() const { return areaVectors_; }
        const boolList& valid() const { return valid_; }
        const scalarList& weights() const { return weights_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
