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
    Foam::curvatureEstimator

Description
    Abstract base of the nodal curvature estimators: from the positions of a
    surface whose topology is built once, the nodal H, K, principal and
    total curvature with flags (curvatureFields).  Selected by the entry
    'estimator' through a run-time selection table; the thesis's family is
    'cotangent' (the default), which takes an area scheme.

    An estimator accumulates local sums, completes them across processors
    through a pointSynchroniser, and keeps its intermediate quantities after
    estimate() so that a backward (sensitivity) pass can reach them.

Usage
    \verbatim
    estimator   cotangent;     // optional, the default
    scheme      SGAC;          // the cotangent estimator's area scheme
    \endverbatim

SourceFiles
    curvatureEstimator.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureEstimator_H
#define curvatureEstimator_H

#include "surfaceTopology.H"
#include "pointSynchroniser.H"
#include "curvatureFields.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class curvatureEstimator Declaration
\*---------------------------------------------------------------------------*/

class curvatureEstimator
{
public:

    //- Runtime type information
    TypeName("curvatureEstimator");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            curvatureEstimator,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        explicit curvatureEstimator(const dictionary&) {}


    // Selectors

        //- The estimator named by 'estimator' (default: cotangent);
        //  an unknown name is a FatalIOError listing the valid ones
        static autoPtr<curvatureEstimator> New(const dictionary& dict);

        //- The names of all estimators
        static wordList names();


    //- Destructor
    virtual ~curvatureEstimator() = default;


    // Member Functions

        //- The dictionary keywords this estimator reads
        virtual wordList keywords() const = 0;

        //- One line saying what estimates, for logs
        virtual string description() const = 0;

        //- Nodal curvature of the points.
        //  normalsIntoFluid: the faces' normals point into the fluid (a
        //  surface file whose normals point away from a body); false for
        //  an OpenFOAM patch, whose normals point out of the fluid.
        virtual void estimate
        (
            const surfaceTopology& topology,
            const pointField& points,
            const pointSynchroniser& synchroniser,
            const bool normalsIntoFluid,
            curvatureFields& result
        ) = 0;

        //- The derivative dC/dx of a function C of the nodal H and K, from
        //  dC/dH and dC/dK (each processor's part at its copies of a
        //  point; zero where C does not depend on it), after estimate()
        //  with the same topology, synchroniser and orientation.  dC/dx is
        //  complete and the same on every copy of a point.  At a switch
        //  (an area scheme's branch, a clamp) it is the derivative of the
        //  branch taken.
        virtual void gradient
        (
            const surfaceTopology& topology,
            const pointSynchroniser& synchroniser,
            const bool normalsIntoFluid,
            const curvatureFields& result,
            const scalarField& dCdH,
            const scalarField& dCdK,
            vectorField& dCdx
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
