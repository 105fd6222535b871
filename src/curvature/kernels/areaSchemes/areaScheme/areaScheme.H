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
    Foam::areaScheme

Description
    Abstract base of the vertex-centred finite volume definitions (VCFV,
    thesis sections 2.3 and 2.5.2): how a triangle's area A is shared among
    its three vertices.  A scheme gives the fractions A_i/A; the node's area
    A_M is the weighted sum of its triangles' parts (eq. 2.11) and its normal
    N_M the sum of the parts N_i = (A_i/A) N of the triangles' area vectors
    (eqs. 2.13, 2.16).

    Selected by name through a run-time selection table:
    \table
        Name             | Definition                         | Equations
        barycentric      | A/3 to each vertex                 | 2.10
        voronoi          | signed cotangent Voronoi area      | 2.39-2.41
        correctedVoronoi | obtuse: 1/2 to the obtuse vertex   | 2.17
        GAC              | obtuse: geometry-adaptive portions | 2.51, 2.62-2.64
        SGAC             | sigmoid blend of the two near 90 deg | 2.5.2
        consistentGAC    | Voronoi, blended into normalised GAC parts above 90 deg (exact partition) | 2.41, 2.51, 2.62-2.64
    \endtable

    A scheme's optional coefficients are read from the sub-dictionary
    \<scheme\>Coeffs (SGAC and consistentGAC have some).

SourceFiles
    areaScheme.C
    areaSchemeNew.C

\*---------------------------------------------------------------------------*/

#ifndef areaScheme_H
#define areaScheme_H

#include "triangleGeometry.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- A scalar with its derivatives with respect to the six coordinates of
//  a triangle's two edge vectors from its first corner (the kernels are
//  invariant to translation)
typedef dualNumber<6> triangleDual;

typedef triangleShapeOf<triangleDual> dualTriangleShape;

//- A scalar with its derivatives with respect to a triangle's three
//  squared edges: a scheme's shares are intrinsic, so the other quantities
//  of the shape they read (area, cotangents, angles) are functions of the
//  edges, and three derivatives carry all of them (the reverse sweep of
//  the element)
typedef dualNumber<3> shapeDual;

typedef triangleShapeOf<shapeDual> shapeDualTriangle;

//- Fractions of a triangle's area given to its vertices 0, 1, 2
typedef triple<scalar> vertexShares;

//- The same with their derivatives
typedef triple<triangleDual> dualVertexShares;
typedef triple<shapeDual> shapeDualShares;

/*---------------------------------------------------------------------------*\
                         Class areaScheme Declaration
\*---------------------------------------------------------------------------*/

class areaScheme
{
public:

    //- Runtime type information
    TypeName("areaScheme");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            areaScheme,
            dictionary,
            (const dictionary& coeffs),
            (coeffs)
        );


    // Constructors

        explicit areaScheme(const dictionary&) {}


    // Selectors

        //- The scheme of this name, with its coefficients from
        //  dict.subOrEmptyDict(name + "Coeffs"); an unknown name is a
        //  FatalIOError on dict that lists the valid names
        static autoPtr<areaScheme> New
        (
            const word& schemeName,
            const dictionary& dict
        );

        //- The names of all schemes
        static wordList names();


    //- Destructor
    virtual ~areaScheme() = default;


    // Member Functions

        //- Fractions A_i/A of the area of one triangle
        virtual vertexShares shares(const triangleShape& shape) const = 0;

        //- The same, with their derivatives (the branch taken at a switch)
        virtual dualVertexShares shares(const dualTriangleShape& shape)
            const = 0;

        //- The same, with their derivatives with respect to the shape's
        //  quantities (the reverse sweep of the element)
        virtual shapeDualShares shares(const shapeDualTriangle& shape)
            const = 0;

        //- The shares' part of the element's reverse sweep: the shares
        //  (as shares()), and sum_i dCdShares[i] d(share_i)/d(shape) added
        //  to dCdShape, in one pass (dC/d(shares) does not depend on the
        //  shares, so the element asks for both at once).  Here through
        //  shares(shapeDualTriangle), by the three squared edges; the
        //  schemes whose formulas are cheap to reverse by hand
        //  (barycentric, voronoi, correctedVoronoi, GAC, SGAC) write their
        //  own, checked through the element against central differences
        //  (tests/unit/Test-curvatureDerivatives): in dual numbers the
        //  parts are a large share of an SGAC gradient
        //  (doc/performance.md)
        virtual vertexShares sharesAdjoint
        (
            const triangleShape& shape,
            const vertexShares& dCdShares,
            triangleShapeAdjoint& dCdShape
        ) const;


    // The literature's partitions, shared by the schemes

        //- Signed Voronoi part of each vertex, eq. 2.41:
        //  A_i = 1/8 (|r_ij|^2 cot(k) + |r_ik|^2 cot(j))
        template<class Type>
        static triple<Type> voronoiShares(const triangleShapeOf<Type>& shape);

        //- voronoiShares with its part of the reverse sweep (as
        //  sharesAdjoint)
        static vertexShares voronoiSharesAdjoint
        (
            const triangleShape& shape,
            const vertexShares& dCdShares,
            triangleShapeAdjoint& dCdShape
        );

        //- True if the largest angle is above 90 degrees
        template<class Type>
        static bool isObtuse(const triangleShapeOf<Type>& shape);
};


/*---------------------------------------------------------------------------*\
                        Class areaSchemeOf Declaration
\*---------------------------------------------------------------------------*/

//- The base of a scheme whose member template
//      template<class Type>
//      triple<Type> sharesOf(const triangleShapeOf<Type>&) const
//  writes its formula once, for values and for derivatives alike
template<class Scheme>
class areaSchemeOf
:
    public areaScheme
{
public:

    explicit areaSchemeOf(const dictionary& coeffs)
    :
        areaScheme(coeffs)
    {}

    virtual vertexShares shares(const triangleShape& shape) const
    {
        return static_cast<const Scheme&>(*this).sharesOf(shape);
    }

    virtual dualVertexShares shares(const dualTriangleShape& shape) const
    {
        return static_cast<const Scheme&>(*this).sharesOf(shape);
    }

    virtual shapeDualShares shares(const shapeDualTriangle& shape) const
    {
        return static_cast<const Scheme&>(*this).sharesOf(shape);
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
