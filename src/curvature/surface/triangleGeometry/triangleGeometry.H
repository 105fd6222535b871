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
    The geometry of one triangle that every area scheme and the
    Laplace-Beltrami operator read: its area and, for each vertex, the
    squared opposite edge, the cotangent and the angle; and its area vector.
    Written once as templates on the scalar type (scalar for values,
    dualNumber for the element's derivatives).

    For the vertex i of a triangle (i = 0, 1, 2):
    \vartable
        sqrEdge[i] | squared length of the edge opposite vertex i
        cot[i]     | cotangent of the interior angle at vertex i
        angle[i]   | interior angle at vertex i [rad]
    \endvartable

    The angle is atan2(|e1 x e2|, e1 . e2), the same value as the arccos of
    eq. 3.10 but accurate near 0 and pi.  The cotangent is
    (e1 . e2)/(2 A) (Appendix B).  A triangle whose area is zero to
    round-off, or whose points are not finite, is invalid (isValid); the
    estimators skip it and flag its points.

SourceFiles
    triangleGeometryTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef triangleGeometry_H
#define triangleGeometry_H

#include "pointField.H"
#include "FixedList.H"
#include "dualNumber.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Three coordinates (or three per-vertex values) of scalar type Type
template<class Type>
using triple = FixedList<Type, 3>;


/*---------------------------------------------------------------------------*\
                      Struct triangleShapeOf Declaration
\*---------------------------------------------------------------------------*/

//- What an area scheme needs to know of one triangle, in the scalar type
//  Type (scalar; or dualNumber for the element's derivatives)
template<class Type>
struct triangleShapeOf
{
    Type area;
    //- 1/2 (b - a) x (c - a) (eq. 2.21)
    triple<Type> areaVector;
    triple<Type> sqrEdge;
    triple<Type> cot;
    triple<Type> angle;

    //- Index of the largest interior angle
    label largestAngle() const
    {
        label i = 0;
        if (angle[1] > angle[i]) i = 1;
        if (angle[2] > angle[i]) i = 2;
        return i;
    }

    //- The shape of the triangle with these corners
    static triangleShapeOf of
    (
        const triple<Type>& a,
        const triple<Type>& b,
        const triple<Type>& c
    );

    //- The same from points
    static triangleShapeOf of(const point& a, const point& b, const point& c);
};

typedef triangleShapeOf<scalar> triangleShape;


/*---------------------------------------------------------------------------*\
                    Struct triangleShapeAdjoint Declaration
\*---------------------------------------------------------------------------*/

//- dC/d of the quantities of a triangleShape that the area schemes read:
//  what the reverse sweep of an element gathers from its shares before it
//  takes them to the corners (cotangentElement::vectorJacobianProduct)
struct triangleShapeAdjoint
{
    scalar area;
    triple<scalar> sqrEdge;
    triple<scalar> cot;
    triple<scalar> angle;

    triangleShapeAdjoint()
    :
        area(0),
        sqrEdge(Zero),
        cot(Zero),
        angle(Zero)
    {}
};


// Vector algebra on triples, for the templated kernels

template<class Type>
inline triple<Type> operator-(const triple<Type>& a, const triple<Type>& b)
{
    return triple<Type>({a[0] - b[0], a[1] - b[1], a[2] - b[2]});
}

template<class Type>
inline Type dot(const triple<Type>& a, const triple<Type>& b)
{
    return a[0]*b[0] + a[1]*b[1] + a[2]*b[2];
}

template<class Type>
inline triple<Type> cross(const triple<Type>& a, const triple<Type>& b)
{
    return triple<Type>
    ({
        a[1]*b[2] - a[2]*b[1],
        a[2]*b[0] - a[0]*b[2],
        a[0]*b[1] - a[1]*b[0]
    });
}

//- A point as a triple of its scalar type
template<class Type = scalar>
inline triple<Type> asTriple(const vector& v)
{
    return triple<Type>({Type(v.x()), Type(v.y()), Type(v.z())});
}

//- A triangle whose area is zero to round-off, or whose points are not
//  finite, is invalid: its cotangents are meaningless, so the estimators
//  skip it and flag its points
template<class Type>
inline bool isValid(const triangleShapeOf<Type>& shape)
{
    const scalar area = valueOf(shape.area);
    const scalar perimeterSqr =
        valueOf(shape.sqrEdge[0] + shape.sqrEdge[1] + shape.sqrEdge[2]);
    return
        std::isfinite(area)
     && std::isfinite(perimeterSqr)
     && std::isgreater(area, 1e-12*perimeterSqr);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "triangleGeometryTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
