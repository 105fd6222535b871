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
