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
    Foam::areaSchemes::voronoi

Description
    The Voronoi VCFV in its signed cotangent form (thesis eqs. 2.39-2.41):
    A_i = 1/8 (|r_ij|^2 cot(k) + |r_ik|^2 cot(j)).  In an obtuse triangle the
    circumcentre lies outside and the parts of the acute vertices can be
    negative; they are kept as they are (that is what makes the parts of a
    closed star sum to the Voronoi cell's area exactly).

Usage
    \verbatim
    scheme  voronoi;
    \endverbatim

SourceFiles
    voronoi.C

\*---------------------------------------------------------------------------*/

#ifndef areaSchemes_voronoi_H
#define areaSchemes_voronoi_H

#include "areaScheme.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace areaSchemes
{

/*---------------------------------------------------------------------------*\
                          Class voronoi Declaration
\*---------------------------------------------------------------------------*/

class voronoi
:
    public areaSchemeOf<voronoi>
{

public:

    //- Runtime type information
    TypeName("voronoi");


    // Constructors

        explicit voronoi(const dictionary& coeffs);


    // Member Functions


        //- Fractions A_i/A of the area of one triangle
        template<class Type>
        triple<Type> sharesOf(const triangleShapeOf<Type>& shape) const;

        //- The shares' part of the element's reverse sweep (by hand)
        virtual vertexShares sharesAdjoint
        (
            const triangleShape& shape,
            const vertexShares& dCdShares,
            triangleShapeAdjoint& dCdShape
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace areaSchemes
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
