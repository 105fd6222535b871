/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "triangleGeometry.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

template<class Type>
Foam::triangleShapeOf<Type> Foam::triangleShapeOf<Type>::of
(
    const triple<Type>& a,
    const triple<Type>& b,
    const triple<Type>& c
)
{
    const triple<const triple<Type>*> corners({&a, &b, &c});

    triangleShapeOf<Type> shape;
    const triple<Type> normal(cross(b - a, c - a));
    for (label cmpt = 0; cmpt < 3; ++cmpt)
    {
        shape.areaVector[cmpt] = 0.5*normal[cmpt];
    }
    const scalar normalSqr = valueOf(dot(normal, normal));
    // No sqrt'(0) for a zero-area triangle (marked invalid and skipped)
    const Type twiceArea =
        std::isgreater(normalSqr, scalar(0))
      ? Type(sqrt(dot(normal, normal))) : Type(0);
    shape.area = 0.5*twiceArea;

    for (label i = 0; i < 3; ++i)
    {
        const triple<Type>& here = *corners[i];
        const triple<Type> toNext(*corners[(i + 1) % 3] - here);
        const triple<Type> toPrev(*corners[(i + 2) % 3] - here);
        const Type cosine = dot(toNext, toPrev);

        shape.sqrEdge[(i + 2) % 3] = dot(toNext, toNext);
        // No division by zero: solvers trap floating-point exceptions, and
        // a zero-area triangle is marked invalid and skipped anyway
        shape.cot[i] =
            std::isgreater(normalSqr, scalar(0))
          ? Type(cosine/twiceArea) : Type(0);
        if (i < 2)
        {
            shape.angle[i] = atan2(twiceArea, cosine);
        }
    }

    // The angles sum to pi: the third without a third atan2 (the three
    // were 17 % of a cotangent value), to the same absolute accuracy,
    // which is what the angle defect (eq. 3.7) sums
    shape.angle[2] =
        constant::mathematical::pi - shape.angle[0] - shape.angle[1];

    return shape;
}


template<class Type>
Foam::triangleShapeOf<Type> Foam::triangleShapeOf<Type>::of
(
    const point& a,
    const point& b,
    const point& c
)
{
    return of(asTriple<Type>(a), asTriple<Type>(b), asTriple<Type>(c));
}

// ************************************************************************* //
