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
    Foam::curvatureAggregates::pointMean

Description
    The L^p mean of mean (curvatureAggregates::mean) over the included
    points, weighted by their vertex areas A_M (the area scheme's, eqs.
    2.10-2.17), each point once over processors:
    \f[
        C = \Big(\frac{\sum_M A_M \kappa_M^p}{\sum_M A_M}\Big)^{1/p}
    \f]
    Its nodal values are those the estimator computes (no face averaging,
    which smooths a peak), but its weights are the scheme's vertex areas:
    where they do not sum to the surface's area (the literal GAC and SGAC
    parts on obtuse triangles, up to 1.26 times the triangle) the weights
    and so the mean are biased; with barycentric, voronoi and
    correctedVoronoi the areas partition the surface.  Its derivative
    needs dC/dA_M, which the estimator's reverse sweep takes back to the
    points.  Bias with respect to the maximum as for mean.

Usage
    \verbatim
    aggregate   pointMean;
    p           3;
    \endverbatim

SourceFiles
    pointMean.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureAggregates_pointMean_H
#define curvatureAggregates_pointMean_H

#include "mean.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureAggregates
{

/*---------------------------------------------------------------------------*\
                          Class pointMean Declaration
\*---------------------------------------------------------------------------*/

class pointMean
:
    public mean
{
public:

    //- Runtime type information
    TypeName("pointMean");


    // Constructors

        explicit pointMean(const dictionary& dict);


    //- Destructor
    virtual ~pointMean() = default;


    // Member Functions

        virtual string description() const;

        virtual bool overPoints() const { return true; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace curvatureAggregates
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
