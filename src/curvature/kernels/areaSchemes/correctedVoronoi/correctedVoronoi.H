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
    Foam::areaSchemes::correctedVoronoi

Description
    The corrected (mixed) Voronoi VCFV of Meyer et al. (thesis section
    2.3.3): Voronoi parts in a non-obtuse triangle; in an obtuse triangle
    the circumcentre moves to the midpoint of the edge opposite the obtuse
    angle, which gives A/2 to the obtuse vertex and A/4 to the others
    (eq. 2.17).

Usage
    \verbatim
    scheme  correctedVoronoi;
    \endverbatim

SourceFiles
    correctedVoronoi.C

\*---------------------------------------------------------------------------*/

#ifndef areaSchemes_correctedVoronoi_H
#define areaSchemes_correctedVoronoi_H

#include "areaScheme.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace areaSchemes
{

/*---------------------------------------------------------------------------*\
                          Class correctedVoronoi Declaration
\*---------------------------------------------------------------------------*/

class correctedVoronoi
:
    public areaSchemeOf<correctedVoronoi>
{

public:

    //- Runtime type information
    TypeName("correctedVoronoi");


    // Constructors

        explicit correctedVoronoi(const dictionary& coeffs);


    // Member Functions

        //- Eq. 2.17 in an obtuse triangle, Voronoi otherwise
        template<class Type>
        static triple<Type> correctedShares
        (
            const triangleShapeOf<Type>& shape
        );

        //- correctedShares with its part of the reverse sweep (as
        //  sharesAdjoint)
        static vertexShares correctedSharesAdjoint
        (
            const triangleShape& shape,
            const vertexShares& dCdShares,
            triangleShapeAdjoint& dCdShape
        );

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
