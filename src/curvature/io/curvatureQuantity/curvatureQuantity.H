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
    Foam::curvatureQuantity

Description
    One output quantity of a curvature evaluation, and the table of all of
    them.  Every writer (the function object's fields, the .dat columns and
    results, the csv columns and VTK arrays of the utilities, the summary)
    iterates this one table, so a new output is one table entry (in
    curvatureQuantity.C) plus its computation.

    \table
        Name                     | Where | Type   | Default | Contents
        H                        | face  | scalar | yes | face mean of the points' H [1/m]
        K                        | face  | scalar | yes | Gauss curvature [1/m^2]
        k1, k2                   | face  | scalar | yes | principal curvatures [1/m]
        totalCurvature           | face  | scalar | yes | k1^2 + k2^2 [1/m^2]
        normalisedTotalCurvature | face  | scalar | yes | eq. 6.1 of the face values
        flags                    | face  | scalar | yes | bitwise or of its points' flags
        included                 | face  | scalar | yes | 1 where the face enters the constraint
        pointH, pointK           | point | scalar | yes | nodal H, K
        pointK1, pointK2         | point | scalar | yes | nodal principal curvatures
        pointTotalCurvature      | point | scalar | yes | nodal k1^2 + k2^2
        pointFlags               | point | scalar | yes | nodal curvatureFlags bits
        pointIncluded            | point | scalar | no  | 1 where the point enters the constraint
        pointArea                | point | scalar | no  | finite-volume area A_M [m^2]
        pointNormal              | point | vector | no  | unit node normal, out of the fluid
        pointValence             | point | scalar | no  | number of neighbours, over all processors (lowValence: 3 or fewer)
        pointFittedShare         | point | scalar | no  | share of a jet fit in the value: 0 cotangent, 1 fitted, w blended
        pointFitDegree           | point | scalar | no  | the fit's degree (weighted mean under degree auto; 0 without a fit)
        pointFitRings            | point | scalar | no  | the fit's largest ring (weighted mean under degree auto)
        pointFitResidual         | point | scalar | no  | RMS height residual of the fit [m]
        pointFitCondition        | point | scalar | no  | condition number of the fit's solve, the dominant candidate's under degree auto (jetFit: below 70 at degree 4 on a regular ring; larger where the ring is stretched or the samples few, where columns below the rank tolerance are dropped: a lower degree)
        pointDirection1, pointDirection2 | point | vector | no | unit principal directions of k1 >= k2 (fitted, blended; zero elsewhere)
        pointSensitivity         | point | vector | sensitivities | dC/dx of the constraint value [1/m^3]
        normalSensitivity        | face  | scalar | sensitivities | mean over the face's points of dC/dx . n_M/A_M [1/m^5]
        aboveLimit               | face  | scalar | physical bound | 1 where the face's total curvature is above kappa_max (a radius below minRadius)
        pointAboveLimit          | point | scalar | physical bound | 1 where the point's total curvature is above kappa_max
    \endtable
    pointSensitivity and normalSensitivity come from the reverse sweep:
    they are written when the entry sensitivities is on (and only then
    may they be selected).  aboveLimit and pointAboveLimit are written
    with a physical bound (maxTotalCurvature or minRadius: Foam::
    curvatureBound), and only then may they be selected: a
    manufacturability check of the wall during a run.  The
    fit's diagnostics and directions are the estimator's (curvatureEstimator
    ::pointDiagnostics), made only when selected: at write times, a fitted
    estimator fits once more.  They are zero where no fit gave the value
    (the cotangent estimator, hanging nodes, section points of 2D and
    wedge walls).
    Face values are the mean over the face's included points (section 6.2);
    a face with no included point has zero.  The short name of a quantity is
    its short name in files that say the location otherwise (csv columns,
    VTK point and cell arrays, .dat statistics): H for both H and pointH.

SourceFiles
    curvatureQuantity.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureQuantity_H
#define curvatureQuantity_H

#include "scalarField.H"
#include "vectorField.H"
#include "dimensionSet.H"
#include "dictionary.H"
#include "tmp.H"
#include "UPtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class curvatureConstraint;

/*---------------------------------------------------------------------------*\
                      Class curvatureQuantity Declaration
\*---------------------------------------------------------------------------*/

class curvatureQuantity
{
public:

    // Public Data Types

        enum class location { point, face };

        typedef tmp<scalarField> (*scalarAccessor)(const curvatureConstraint&);
        typedef tmp<vectorField> (*vectorAccessor)(const curvatureConstraint&);

        //- Selected quantities, in table order
        typedef UPtrList<const curvatureQuantity> selection;


    // Public Data

        //- Unique name: the entry of 'fields', the field name's last part
        word name;

        //- Short name where the location is said otherwise (csv, VTK, .dat)
        word shortName;

        location where;

        //- Every quantity has the dimensions of a power of length
        //  (a dimensionSet member would make the table unassignable)
        label lengthExponent;

        //- Part of the default selection
        bool writtenByDefault;

        //- Min, max and mean over the included points are reported
        //  (.dat columns, function object results, summary)
        bool statistics;

        //- One line for the header and the list of valid names
        const char* description;

        //- Exactly one of the two is set
        scalarAccessor scalarValues;
        vectorAccessor vectorValues;

        //- Computed by the reverse sweep: only with sensitivities
        bool needsGradient;

        //- A vector's csv column names ("a b c"), or nullptr for
        //  \<shortName\>_x, _y, _z
        const char* componentNames;

        //- Marks the wall above a physical bound: only with one
        //  (maxTotalCurvature, minRadius)
        bool needsLimit;


    // Member Functions

        bool isVector() const { return vectorValues != nullptr; }

        dimensionSet dimensions() const
        {
            return dimensionSet(0, lengthExponent, 0, 0, 0, 0, 0);
        }

        bool onPoints() const { return where == location::point; }


    // Table

        //- Every quantity, in output order
        static const UList<curvatureQuantity>& table();

        //- The names of the table, in order
        static wordList names();

        //- The default selection
        static selection defaults();

        //- The quantities of a selection at this location
        static selection at
        (
            const location where,
            const selection& quantities
        );

        //- The quantities named by the list entry 'keyword' of dict (the
        //  defaults without it), in table order, with those of the reverse
        //  sweep when dict has 'sensitivities yes' and those of the limit
        //  with a physical bound; an unknown name, or a quantity of the
        //  reverse sweep without sensitivities (of the limit without a
        //  physical bound), is a FatalIOError listing the valid names
        static selection select(const dictionary& dict, const word& keyword);

        //- The point quantities of a selection for a table of points (the
        //  csv of surfaceCurvature): a face quantity stands for the point
        //  quantity of its short name (H for pointH), normalSensitivity
        //  for pointSensitivity; one without a point counterpart is a
        //  FatalError naming the point quantities
        static selection pointValuesOf(const selection& quantities);

        //- The csv column names of this quantity
        wordList columnNames() const;

        //- The quantities of these names, in table order; false (and
        //  badName set) if a name is not in the table
        static bool select
        (
            const wordList& names,
            selection& result,
            word& badName
        );

        //- The point quantities whose statistics are reported
        static selection statisticsQuantities();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
