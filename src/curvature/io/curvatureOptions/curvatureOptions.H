/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

    This file is part of libcurvature, which links to OpenFOAM.  It is free
    software: you can redistribute it and/or modify it under the terms of the
    GNU General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.

Namespace
    Foam::curvatureOptions

Description
    The command-line options that every libcurvature utility shares, and
    their translation into the dictionary entries of curvatureConstraint,
    so that a bad value on the command line gets the same check and message
    as in a controlDict:
    \table
        Option           | Entry
        -scheme \<name\>   | scheme
        -p \<value\>       | p
        -aggregate \<name\> | aggregate (curvatureAggregate)
        -rho \<value\>     | rho (of the KS aggregate)
        -estimator \<name\>   | estimator
        -polygons \<name\>    | polygons
        -excludeBoundary | includeBoundary no
        -sensitivities   | sensitivities
        -featureAngle \<deg\> | featureAngle
        -features \<list\>  | features (.eMesh files)
        -featureDistance \<fraction\> | featureDistance
        -excludeFeatures | excludeFeatures
        -fields \<list\>  | fields (curvatureQuantity names)
    \endtable
    The utilities' headers refer here instead of repeating the list.
    Options not given leave the entry out, so the library's defaults apply.
    An estimator of a library of one's own is loaded with OpenFOAM's -lib
    option (-lib curvatureTestEstimators -estimator barycentricRing).

SourceFiles
    curvatureOptions.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureOptions_H
#define curvatureOptions_H

#include "argList.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace curvatureOptions
{

//- Add the options to argList (before it is constructed)
void addOptions();

//- Add the entries of the options that were given
void addEntries(const argList& args, dictionary& dict);

} // End namespace curvatureOptions
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
