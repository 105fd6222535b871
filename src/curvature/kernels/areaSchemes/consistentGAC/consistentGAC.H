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
    Foam::areaSchemes::consistentGAC

Description
    A geometry-adaptive VCFV whose parts partition each triangle's area
    exactly: SGAC's idea (thesis section 2.5.2: an obtuse triangle's area
    shared by its shape, smooth across 90 degrees), not the thesis's
    formulas, whose parts sum to (1 + 1/64) A at a right angle and to about
    1.26 A at 120 degrees.

    With theta the largest angle, v_i the signed Voronoi parts (eq. 2.41)
    and g_i the GAC parts (eqs. 2.51, 2.62-2.64),
    \verbatim
        s   = (theta - 90 deg)/width, clamped to [0, 1]
        t   = s^3 (10 - 15 s + 6 s^2)            (quintic smoothstep)
        A_i = (1 - t) v_i + t g_i/(g_0 + g_1 + g_2)
    \endverbatim
    Both v and the normalised g sum to 1, so the parts sum to A whatever
    the angle.  Where no angle is obtuse (t = 0) they are Voronoi's; from
    90 + width degrees on, the normalised GAC parts.  t and its first two
    derivatives vanish at both ends of the blend, and Voronoi is smooth
    across 90 degrees, so the parts are twice differentiable in the
    points (the largest angle changes vertex only where two angles are
    equal and below 90 degrees, inside the Voronoi range).

    The normalised GAC parts are positive (the denominators of eqs.
    2.62-2.64 are, and the subtracted term of 2.64 is negative for an
    obtuse C), so every part is positive from 90 + width degrees on.
    Inside the blend a needle triangle's Voronoi part can be negative, as
    in voronoi: a wider blend keeps more of Voronoi's accuracy (the signed
    parts are exact for points on a sphere) and more of its negative
    parts; the default 30 degrees reaches the normalised GAC parts at 120
    degrees, the angles of hanging-node polygons' fans.

Usage
    \verbatim
    scheme  consistentGAC;
    consistentGACCoeffs          // optional
    {
        width   30;              // [deg]
    }
    \endverbatim

    \table
        Property | Description                               | Required | Default
        width    | obtuse angles [deg] over which the parts go from Voronoi's to the normalised GAC ones, in (0, 90] | no | 30
    \endtable

SourceFiles
    consistentGAC.C

\*---------------------------------------------------------------------------*/

#ifndef areaSchemes_consistentGAC_H
#define areaSchemes_consistentGAC_H

#include "areaScheme.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace areaSchemes
{

/*---------------------------------------------------------------------------*\
                       Class consistentGAC Declaration
\*---------------------------------------------------------------------------*/

class consistentGAC
:
    public areaSchemeOf<consistentGAC>
{
    // Private Data

        //- Width of the blend above 90 degrees [deg]
        scalar width_;


public:

    //- Runtime type information
    TypeName("consistentGAC");


    // Constructors

        explicit consistentGAC(const dictionary& coeffs);


    // Member Functions

        //- The weight t of the normalised GAC parts at this largest
        //  angle [deg]
        template<class Type>
        Type blendWeight(const Type& angleDeg) const;

        //- Fractions A_i/A of the area of one triangle
        template<class Type>
        triple<Type> sharesOf(const triangleShapeOf<Type>& shape) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace areaSchemes
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
