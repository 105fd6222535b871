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
    Foam::areaSchemes::barycentricArea

Description
    The barycentric VCFV, scheme name barycentric (thesis section 2.3.1): the medians' intersection
    shares every triangle equally, A_i = A/3 (eq. 2.10).

Usage
    \verbatim
    scheme  barycentric;
    \endverbatim

SourceFiles
    barycentricArea.C

\*---------------------------------------------------------------------------*/

#ifndef areaSchemes_barycentricArea_H
#define areaSchemes_barycentricArea_H

#include "areaScheme.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace areaSchemes
{

/*---------------------------------------------------------------------------*\
                       Class barycentricArea Declaration
\*---------------------------------------------------------------------------*/

class barycentricArea
:
    public areaSchemeOf<barycentricArea>
{

public:

    //- Runtime type information
    TypeName("barycentric");


    // Constructors

        explicit barycentricArea(const dictionary& coeffs);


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
