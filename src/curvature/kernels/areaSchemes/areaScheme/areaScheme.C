/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "areaScheme.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(areaScheme, 0);
    defineRunTimeSelectionTable(areaScheme, dictionary);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
Foam::triple<Type> Foam::areaScheme::voronoiShares
(
    const triangleShapeOf<Type>& shape
)
{
    triple<Type> share;
    for (label i = 0; i < 3; ++i)
    {
        const label j = (i + 1) % 3;
        const label k = (i + 2) % 3;

        // Eq. 2.41: edge ij lies opposite vertex k, edge ik opposite j
        share[i] =
            0.125
           *(shape.sqrEdge[k]*shape.cot[k] + shape.sqrEdge[j]*shape.cot[j])
           /shape.area;
    }
    return share;
}


template<class Type>
bool Foam::areaScheme::isObtuse(const triangleShapeOf<Type>& shape)
{
    return
        shape.angle[shape.largestAngle()]
      > 0.5*constant::mathematical::pi;
}


Foam::vertexShares Foam::areaScheme::voronoiSharesAdjoint
(
    const triangleShape& shape,
    const vertexShares& dCdShares,
    triangleShapeAdjoint& dCdShape
)
{
    // Eq. 2.41 as voronoiShares writes it: s_i = (l_k^2 cot_k +
    // l_j^2 cot_j)/(8 A)
    const scalar eighthOverArea = 0.125/shape.area;
    vertexShares share;
    for (label i = 0; i < 3; ++i)
    {
        const label j = (i + 1) % 3;
        const label k = (i + 2) % 3;
        share[i] =
            eighthOverArea
           *(shape.sqrEdge[k]*shape.cot[k] + shape.sqrEdge[j]*shape.cot[j]);
        const scalar g = dCdShares[i]*eighthOverArea;
        dCdShape.sqrEdge[k] += g*shape.cot[k];
        dCdShape.sqrEdge[j] += g*shape.cot[j];
        dCdShape.cot[k] += g*shape.sqrEdge[k];
        dCdShape.cot[j] += g*shape.sqrEdge[j];
        dCdShape.area -= dCdShares[i]*share[i]/shape.area;
    }
    return share;
}


Foam::vertexShares Foam::areaScheme::sharesAdjoint
(
    const triangleShape& shape,
    const vertexShares& dCdShares,
    triangleShapeAdjoint& dCdShape
) const
{
    // The shape as a function of its three squared edges l_m^2
    // (sqrEdge[m] lies opposite corner m): 16 A^2 is Heron's polynomial in
    // the l^2, so dA/dl_m^2 = cot_m/4; cot_k = (l_i^2 + l_j^2 - l_k^2)/(4 A);
    // theta_k = acot(cot_k).  Three derivatives carry every quantity the
    // scheme reads.
    const scalar A = shape.area;
    shapeDualTriangle dualShape;
    dualShape.area.v = A;
    for (label m = 0; m < 3; ++m)
    {
        dualShape.areaVector[m] = shape.areaVector[m];
        dualShape.sqrEdge[m] = shapeDual::variable(shape.sqrEdge[m], m);
        dualShape.area.d[m] = 0.25*shape.cot[m];
    }
    for (label k = 0; k < 3; ++k)
    {
        shapeDual& cotangent = dualShape.cot[k];
        cotangent.v = shape.cot[k];
        for (label m = 0; m < 3; ++m)
        {
            cotangent.d[m] =
                ((m == k ? -1 : 1) - shape.cot[k]*shape.cot[m])/(4*A);
        }
        // dtheta = -sin^2(theta) dcot
        dualShape.angle[k] = shapeDual::chain
        (
            cotangent, shape.angle[k], -1/(1 + sqr(shape.cot[k]))
        );
    }

    const shapeDualShares share(shares(dualShape));
    vertexShares values;
    for (label i = 0; i < 3; ++i)
    {
        values[i] = share[i].v;
        for (label m = 0; m < 3; ++m)
        {
            dCdShape.sqrEdge[m] += dCdShares[i]*share[i].d[m];
        }
    }
    return values;
}


// The two scalar types of the kernels
template Foam::vertexShares Foam::areaScheme::voronoiShares
(
    const triangleShape&
);
template Foam::dualVertexShares Foam::areaScheme::voronoiShares
(
    const dualTriangleShape&
);
template Foam::shapeDualShares Foam::areaScheme::voronoiShares
(
    const shapeDualTriangle&
);
template bool Foam::areaScheme::isObtuse(const triangleShape&);
template bool Foam::areaScheme::isObtuse(const dualTriangleShape&);
template bool Foam::areaScheme::isObtuse(const shapeDualTriangle&);


// ************************************************************************* //
