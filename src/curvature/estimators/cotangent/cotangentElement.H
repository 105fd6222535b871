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
    Foam::cotangentElement

Description
    The element kernel of the cotangent estimator: everything one triangle
    adds to the sums of its three vertices, per unit weight (the assembly
    multiplies by the triangle's weight w in its face's average, eq. 4.2,
    which for validFans faces depends on the points: fanWeights),
    \vartable
        area[i]      | A_i                          (eq. 2.11)
        normal[i]    | (A_i/A) N                    (eqs. 2.13, 2.16)
        laplacian[i] | the flux of eq. 2.35
        angle[i]     | theta_i                      (eq. 3.2)
    \endvartable
    from the triangle's corners and the area scheme's fractions A_i/A.

    One template on the scalar type serves both sweeps: with scalar it is
    the forward assembly; with triangleDual (the six coordinates of the
    two edge vectors from the first corner seeded) every entry carries its
    derivatives, whose contraction with the adjoints of the vertex sums is
    the element's vector-Jacobian product in the reverse sweep
    (vectorJacobianProduct(), beside the constructor).  The formulas
    themselves stay in triangleGeometry, the area schemes, vertexAreas,
    laplaceBeltrami and angleDefect.

SourceFiles
    cotangentElement.H

\*---------------------------------------------------------------------------*/

#ifndef cotangentElement_H
#define cotangentElement_H

#include "areaScheme.H"
#include "vertexAreas.H"
#include "laplaceBeltrami.H"
#include "angleDefect.H"
#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class cotangentElement Declaration
\*---------------------------------------------------------------------------*/

template<class Type>
class cotangentElement
{
public:

    // Public Data

        //- False for a zero-area or non-finite triangle, which adds nothing
        bool valid;

        triple<Type> area;
        triple<triple<Type>> normal;
        triple<triple<Type>> laplacian;
        triple<Type> angle;


    // Constructors

        //- The contributions of the triangle with these corners
        cotangentElement
        (
            const triple<triple<Type>>& corners,
            const areaScheme& scheme
        )
        {
            using namespace curvatureKernels;

            const triangleShapeOf<Type> shape
            (
                triangleShapeOf<Type>::of(corners[0], corners[1], corners[2])
            );
            valid = isValid(shape);
            if (!valid)
            {
                return;
            }

            vertexAreaParts
            (
                scheme.shares(shape),
                shape.area,
                shape.areaVector,
                area,
                normal
            );
            laplacianFluxes(corners, shape, laplacian);
            // The terms of the angle sums of eq. 3.2
            angle = shape.angle;
        }


    // Member Functions

        //- The reverse sweep of one element of weight w at these corners:
        //  from the adjoints of its vertices' sums (area, normal, Laplacian,
        //  angle) adds w (d element/dx)^T (adjoints) to dCdx of its corners
        //  and returns dC/dw, the adjoints contracted with the element
        static scalar vectorJacobianProduct
        (
            const triple<triple<scalar>>& corners,
            const areaScheme& scheme,
            const scalar w,
            const triple<scalar>& dCdArea,
            const triple<vector>& dCdNormal,
            const triple<vector>& dCdLaplacian,
            const triple<scalar>& dCdAngle,
            triple<vector>& dCdCorners
        )
        {
            // The element depends on its edge vectors only: seeded on the
            // two from the first corner, which is then the origin
            triple<triple<triangleDual>> seeded;
            for (label cmpt = 0; cmpt < 3; ++cmpt)
            {
                seeded[0][cmpt] = 0;
                for (label corner = 1; corner < 3; ++corner)
                {
                    seeded[corner][cmpt] = triangleDual::variable
                    (
                        corners[corner][cmpt] - corners[0][cmpt],
                        3*(corner - 1) + cmpt
                    );
                }
            }
            const cotangentElement<triangleDual> element(seeded, scheme);

            scalar dCdw = 0;
            dCdCorners = triple<vector>(Zero);
            for (label i = 0; i < 3; ++i)
            {
                const vector& dN = dCdNormal[i];
                const vector& dL = dCdLaplacian[i];

                dCdw +=
                    dCdArea[i]*element.area[i].v
                  + dCdAngle[i]*element.angle[i].v;
                for (direction cmpt = 0; cmpt < 3; ++cmpt)
                {
                    dCdw +=
                        dN[cmpt]*element.normal[i][cmpt].v
                      + dL[cmpt]*element.laplacian[i][cmpt].v;
                }

                for (label input = 0; input < 6; ++input)
                {
                    scalar sum =
                        dCdArea[i]*element.area[i].d[input]
                      + dCdAngle[i]*element.angle[i].d[input];
                    for (direction cmpt = 0; cmpt < 3; ++cmpt)
                    {
                        sum +=
                            dN[cmpt]*element.normal[i][cmpt].d[input]
                          + dL[cmpt]*element.laplacian[i][cmpt].d[input];
                    }
                    // d/d(x_k - x_0): to x_k, and minus to x_0
                    dCdCorners[1 + input/3][input % 3] += w*sum;
                    dCdCorners[0][input % 3] -= w*sum;
                }
            }
            return dCdw;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
