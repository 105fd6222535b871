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
#include "mathematicalConstants.H"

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
        //  and returns dC/dw, the adjoints contracted with the element.
        //  Written by hand through the parts (eqs. 2.11, 2.13, 2.16), the
        //  fluxes (eq. 2.35) and the shape (triangleGeometry); the scheme's
        //  shares by the scheme (areaScheme::sharesAdjoint: by hand, or in
        //  dual numbers of the three squared edges).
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
            const triple<vector> x
            ({
                vector(corners[0][0], corners[0][1], corners[0][2]),
                vector(corners[1][0], corners[1][1], corners[1][2]),
                vector(corners[2][0], corners[2][1], corners[2][2])
            });

            // The shape, as triangleShapeOf::of computes it (the same
            // values, so the scheme takes the forward's branches), kept
            const vector e1(x[1] - x[0]);
            const vector e2(x[2] - x[0]);
            const vector twiceAreaVector(e1 ^ e2);
            const scalar T = mag(twiceAreaVector);
            const scalar A = 0.5*T;
            const vector S(0.5*twiceAreaVector);
            triple<vector> toNext, toPrev;
            triple<scalar> cosine;
            triangleShape shape;
            shape.area = A;
            for (label i = 0; i < 3; ++i)
            {
                toNext[i] = x[(i + 1) % 3] - x[i];
                toPrev[i] = x[(i + 2) % 3] - x[i];
                cosine[i] = toNext[i] & toPrev[i];
                shape.areaVector[i] = S[i];
                shape.sqrEdge[(i + 2) % 3] = magSqr(toNext[i]);
                shape.cot[i] = cosine[i]/T;
            }
            shape.angle[0] = ::atan2(T, cosine[0]);
            shape.angle[1] = ::atan2(T, cosine[1]);
            shape.angle[2] =
                constant::mathematical::pi - shape.angle[0] - shape.angle[1];
            const triple<scalar>& cot = shape.cot;
            const triple<scalar>& angle = shape.angle;

            // The shares s_i with their part of the reverse: the parts
            // A_i = s_i A and N_i = s_i S take dC/ds_i from the adjoints
            vertexShares gShare;
            for (label i = 0; i < 3; ++i)
            {
                gShare[i] = dCdArea[i]*A + (dCdNormal[i] & S);
            }
            triangleShapeAdjoint gShape;
            const vertexShares share
            (
                scheme.sharesAdjoint(shape, gShare, gShape)
            );

            // dC/dw, the adjoints against the element's values
            scalar dCdw = 0;
            for (label i = 0; i < 3; ++i)
            {
                const label j = (i + 1) % 3;
                const label k = (i + 2) % 3;
                const vector flux
                (
                    0.5*cot[k]*(x[j] - x[i]) + 0.5*cot[j]*(x[k] - x[i])
                );
                dCdw +=
                    dCdArea[i]*share[i]*A
                  + share[i]*(dCdNormal[i] & S)
                  + (dCdLaplacian[i] & flux)
                  + dCdAngle[i]*angle[i];
            }

            // The parts A_i = s_i A and N_i = s_i S
            scalar gA = gShape.area;
            vector gS(Zero);
            for (label i = 0; i < 3; ++i)
            {
                gA += dCdArea[i]*share[i];
                gS += share[i]*dCdNormal[i];
            }
            const triple<scalar>& gSqrEdge = gShape.sqrEdge;
            triple<scalar>& gCot = gShape.cot;
            triple<scalar>& gAngle = gShape.angle;
            for (label k = 0; k < 3; ++k)
            {
                gAngle[k] += dCdAngle[k];
            }

            // The fluxes of eq. 2.35
            triple<vector> gx(vector::zero);
            for (label i = 0; i < 3; ++i)
            {
                const label j = (i + 1) % 3;
                const label k = (i + 2) % 3;
                const vector& gL = dCdLaplacian[i];
                gCot[k] += 0.5*(gL & (x[j] - x[i]));
                gCot[j] += 0.5*(gL & (x[k] - x[i]));
                gx[j] += 0.5*cot[k]*gL;
                gx[k] += 0.5*cot[j]*gL;
                gx[i] -= 0.5*(cot[k] + cot[j])*gL;
            }

            // The shape: cot = c/T, angle = atan2(T, c), A = T/2, S = n/2
            const scalar invT = 1/T;
            scalar gT = 0.5*gA;
            triple<scalar> gCosine;
            for (label i = 0; i < 3; ++i)
            {
                const scalar angleRate = gAngle[i]/(sqr(T) + sqr(cosine[i]));
                gT += (angleRate - gCot[i]*sqr(invT))*cosine[i];
                gCosine[i] = gCot[i]*invT - angleRate*T;
            }
            const vector gTwiceAreaVector
            (
                0.5*gS + (gT*invT)*twiceAreaVector
            );
            for (label i = 0; i < 3; ++i)
            {
                const vector gNext
                (
                    gCosine[i]*toPrev[i]
                  + 2*gSqrEdge[(i + 2) % 3]*toNext[i]
                );
                const vector gPrev(gCosine[i]*toNext[i]);
                gx[(i + 1) % 3] += gNext;
                gx[(i + 2) % 3] += gPrev;
                gx[i] -= gNext + gPrev;
            }
            const vector gE1(e2 ^ gTwiceAreaVector);
            const vector gE2(gTwiceAreaVector ^ e1);
            gx[1] += gE1;
            gx[2] += gE2;
            gx[0] -= gE1 + gE2;

            for (label i = 0; i < 3; ++i)
            {
                dCdCorners[i] = w*gx[i];
            }
            return dCdw;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
