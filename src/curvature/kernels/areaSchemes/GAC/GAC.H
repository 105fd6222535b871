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
    Foam::areaSchemes::GAC

Description
    The Geometry-Adaptive Corrected Voronoi VCFV of the thesis
    (section 2.5.2, item 4): Voronoi parts in a non-obtuse triangle; in a
    triangle whose largest angle C is obtuse, with a, b, c the edges
    opposite A, B, C and dC = C - 90 deg,
    \verbatim
        A_A = 1/4 p_A A,   A_B = 1/4 p_B A,   A_C = 1/2 p_C A       (2.51)

        p_A = a^2/(c^2 - b^2 cos^2 dC)
            + 1/64 (a^2 + c^2 - b^2)/(a^2 cos^2 dC)                 (2.62)
        p_B = b^2/(c^2 - a^2 cos^2 dC)
            + 1/64 (b^2 + c^2 - a^2)/(b^2 cos^2 dC)                 (2.63)
        p_C = c^2/((a^2 + b^2) cos^2 dC)
            - 1/64 (a^2 + b^2 - c^2)/(c^2 cos^2 dC)                 (2.64)
    \endverbatim
    implemented as written.  The parts do not sum to A: at C = 90 deg they
    sum to (1 + 1/64) A, at C = 120 deg (two unit edges) to about 1.26 A.

Usage
    \verbatim
    scheme  GAC;
    \endverbatim

SourceFiles
    GAC.C

\*---------------------------------------------------------------------------*/

#ifndef areaSchemes_GAC_H
#define areaSchemes_GAC_H

#include "areaScheme.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace areaSchemes
{

/*---------------------------------------------------------------------------*\
                          Class GAC Declaration
\*---------------------------------------------------------------------------*/

class GAC
:
    public areaSchemeOf<GAC>
{

public:

    //- Runtime type information
    TypeName("GAC");


    // Constructors

        explicit GAC(const dictionary& coeffs);


    // Member Functions

        //- Eqs. 2.51, 2.62-2.64 with C the largest angle, whatever it is
        template<class Type>
        static triple<Type> geometryAdaptiveShares
        (
            const triangleShapeOf<Type>& shape
        );

        //- geometryAdaptiveShares with its part of the reverse sweep (as
        //  sharesAdjoint)
        static vertexShares geometryAdaptiveSharesAdjoint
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
