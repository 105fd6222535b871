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
    Foam::nodalCurvature

Description
    Nodal curvature of a surface, as every estimator returns it.

    \vartable
        H              | mean curvature [1/m]
        K              | Gauss curvature [1/m^2]
        k1, k2         | principal curvatures, k1 >= k2 [1/m] (eq. 5.5; sorted at section points too)
        totalCurvature | k1^2 + k2^2 [1/m^2] (eq. 5.7)
        normal         | unit vertex normal, out of the fluid
        area           | finite-volume area A_M of the point [m^2]
        flags          | curvatureFlags bits
    \endvartable

    Sign: H > 0 where the surface is convex seen from the fluid (a sphere
    obstacle in an external flow: H = +1/R; the inside of a pipe of radius
    R: H = -1/(2R)).  K, totalCurvature and the flags do not depend on it.
    Points flagged with curvatureFlags::noCurvature have all values zero.
    The outputs made of these are listed in curvatureQuantity.

SourceFiles
    nodalCurvature.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureFields_H
#define curvatureFields_H

#include "scalarField.H"
#include "vectorField.H"
#include "labelList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class nodalCurvature Declaration
\*---------------------------------------------------------------------------*/

class nodalCurvature
{
public:

    // Public Data

        scalarField H;
        scalarField K;
        scalarField k1;
        scalarField k2;
        scalarField totalCurvature;
        vectorField normal;
        scalarField area;
        labelList flags;


    // Constructors

        nodalCurvature() = default;


    // Member Functions

        //- Size every field for n points, values zero
        void resize(const label n);

        //- Number of points
        label size() const { return H.size(); }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
