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
    Foam::areaSchemes::SGAC

Description
    The Smoothed Geometry-Adaptive Corrected Voronoi VCFV of the thesis
    (section 2.5.2, end): where the largest angle theta of a triangle lies in
    the band [lower, upper] (default 88-92 deg) the parts blend the
    corrected Voronoi and the geometry-adaptive ones,
    \verbatim
        t   = 1/(1 + exp(-k (theta - threshold)))
        A_i = (1 - t) A_i^correctedVoronoi + t A_i^GAC
    \endverbatim
    below the band they are correctedVoronoi's (Voronoi's), above it GAC's.

Usage
    \verbatim
    scheme  SGAC;
    SGACCoeffs                 // optional
    {
        steepness   2;         // k [1/deg]
        threshold   90;        // [deg]
        band        (88 92);   // [deg]
    }
    \endverbatim

    \table
        Property  | Description                        | Required | Default
        steepness | k of the sigmoid [1/deg], > 0      | no       | 2
        threshold | centre of the sigmoid [deg]        | no       | 90
        band      | angles where the blend applies [deg] | no     | (88 92)
    \endtable

SourceFiles
    SGAC.C

\*---------------------------------------------------------------------------*/

#ifndef areaSchemes_SGAC_H
#define areaSchemes_SGAC_H

#include "areaScheme.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace areaSchemes
{

/*---------------------------------------------------------------------------*\
                          Class SGAC Declaration
\*---------------------------------------------------------------------------*/

class SGAC
:
    public areaSchemeOf<SGAC>
{
    // Private Data

        scalar steepness_;
        scalar threshold_;
        scalar lowerAngle_;
        scalar upperAngle_;


public:

    //- Runtime type information
    TypeName("SGAC");


    // Constructors

        explicit SGAC(const dictionary& coeffs);


    // Member Functions

        //- The sigmoid weight t of the GAC parts at this angle [deg]
        template<class Type>
        Type blendWeight(const Type& angleDeg) const;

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
