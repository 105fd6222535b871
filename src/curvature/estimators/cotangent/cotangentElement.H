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
    two edge vectors from the first corner seeded) every entry carries its derivatives, whose contraction with the
    adjoints of the vertex sums is the element's vector-Jacobian product
    in the reverse sweep.  The formulas themselves stay in triangleGeometry,
    the area schemes, vertexAreas, laplaceBeltrami and angleDefect.

SourceFiles
    cotangentElement.H

\*---------------------------------------------------------------------------*/

#ifndef cotangentElement_H
#define cotangentElement_H

#include "areaScheme.H"
#include "vertexAreas.H"
#include "laplaceBeltrami.H"
#include "angleDefect.H"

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
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
