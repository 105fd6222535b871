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
    Foam::functionObjects::patchCurvature

Group
    grpFieldFunctionObjects

Description
    Discrete curvature of wall patches and the curvature constraint value
    (an aggregate, by default the area-weighted L^3 mean of the face total
    curvature; the thesis's p-norm is aggregate faces), during a run (serial or decomposed, on a moving mesh) or
    afterwards (postProcess, the patchCurvature utility).  The selected
    patches form one surface (patchSurface): a point shared by two of them
    uses the faces of both.  Foam::curvatureConstraint computes everything
    (estimator, schemes, boundary estimate, features, aggregate); this
    function object gathers the patches, passes them on and writes.

    Sign: H > 0 where the wall is convex seen from the fluid (a sphere in
    an external flow: H = +1/R).  Geometry trouble during a run (degenerate
    faces, non-finite points, ...) never stops the run: the points are
    flagged, excluded and counted, and one warning is printed
    (curvatureReport).

    The wall is evaluated at an execution where its points differ from
    those of the last evaluation (the first execution, every execution on
    a moving mesh, the first after a topology change or a new read of the
    settings); on a static wall the results of the last evaluation stand
    and are reported again, at the cost of comparing the points.

    At every execution: the log line with the constraint value (and, with
    a bound, the bound, the margin C - b and the faces above a physical
    limit); a row of
    postProcessing/\<name\>/\<startTime\>/patchCurvature.dat (time, the
    constraint value with 17 digits, with a bound the bound and the
    margin, with a physical bound the numbers of faces and points above
    it, min/max/mean over the included points
    of H, K, k1, k2 and totalCurvature, the numbers of included points and
    faces, the number of points with each flag); the function object
    results constraint, min(H), max(H), mean(H), ..., nIncludedPoints,
    nIncludedFaces; and the selected quantities (entry fields, the table of
    Foam::curvatureQuantity) as fields \<result\>:\<quantity\> in the mesh's
    registry (registeredCurvatureFields), written with the configuration
    that made them as their header's note (at write times with
    writeControl writeTime, as below and in the template; without it
    OpenFOAM's default, every time step); before replacing
    files of the same names that another configuration wrote (the
    patchCurvature utility run after a run with other patches) or that
    carry no configuration (decomposePar, reconstructPar, mapFields and
    refineHexMesh write fields again without their notes), one warning
    says which, and what.  With
    writeVtk the surface with the quantities is written as
    postProcessing/\<name\>/\<time\>/patchCurvature.vtp, one file merged
    over the processors of a parallel run.

    An edit of the entries during a run (runTimeModifiable) is read at the
    end of the step: a bad entry is a warning and the running entries stay
    (at construction it is a FatalIOError); where the .dat header changes,
    the rows go to a new file in postProcessing/\<name\>/\<time\>/, as a
    restart's do.  relativeBound's C_0 is kept in the function object's
    state (\<time\>/uniform/functionObjects/functionObjectProperties, with
    the configuration it is of): a restart or an edit that keeps the
    configuration keeps the bound.

Usage
    \verbatim
    curvature
    {
        type            patchCurvature;
        libs            (curvature);
        patches         (wall ".*Body");
        estimator       blended;    // the default; scheme SGAC: the thesis's
        aggregate       mean;
        p               3;
        writeFields     yes;
        executeControl  timeStep;
        writeControl    writeTime;
    }
    \endverbatim

    \table
        Property        | Description                          | Required | Default
        type            | type name: patchCurvature            | yes |
        libs            | (curvature)                          | yes |
        patches         | patch names, regular expressions, groups | no | all wall patches
        fields          | output quantities (curvatureQuantity) | no | the defaults of curvatureQuantity
        result          | first part of the field names        | no  | the function object's name
        writeFields     | write the fields at write times      | no  | yes
        writeVtk        | also write the surface as .vtp       | no  | no
    \endtable
    and the entries of Foam::curvatureConstraint (the same table):
    \table
        Property        | Description                         | Required | Default
        estimator       | curvature estimator                 | no  | blended
        scheme          | area scheme of the cotangent estimator (selects it) | no | SGAC
        aggregate       | mean pointMean integral KS faces points (curvatureAggregate) | no | mean
        p               | exponent of mean, pointMean, faces, points, > 0 | no | 3
        rho             | sharpness of KS [1/kappa], > 0      | KS  |
        includeBoundary | boundary points (one-sided estimates) enter the constraint | no | yes
        polygons        | triangulation of polygons (surfaceTopology) | no | validFans
        sensitivities   | also dC/dx (the reverse sweep)      | no  | no
        featureAngle    | crease angle [deg] of a feature point (featureEdges) | no | 30
        features        | .eMesh files of the geometry's feature edges (relative: in constant/triSurface), instead of featureAngle | no | ()
        featureDistance | with features: tolerance, a fraction of the point's mean edge length | no | 0.75
        excludeFeatures | feature points stay out of the constraint | no | no
    \endtable
    and the function object entries of OpenFOAM (executeControl,
    writeControl, ...).  A misspelt entry, an empty or unmatched patches
    entry, patches without a face, an unknown quantity, scheme or
    aggregate, a switch that is not yes/no, or p <= 0 is a FatalIOError at
    construction, listing the valid choices (curvatureEntries).

    With the template etc/caseDicts/postProcessing/patchCurvature:
    \verbatim
    functions
    {
        #includeFunc patchCurvature                      // every wall
        #includeFunc patchCurvature(floor)               // one patch
        #includeFunc patchCurvature(floor,bump)          // several
        #includeFunc patchCurvature(patches=(wall),p=4)  // a group
    }
    \endverbatim
    v1912 reads an #includeFunc argument up to the first blank or quote,
    so lists are written without blanks, and regular expressions need the
    dictionary form or postProcess -func 'patchCurvature(patches=(wall
    "b.*"))'.  Positional arguments are the patches; a 'fields' entry whose
    words are all quantities selects the outputs.

See also
    Foam::curvatureConstraint
    Foam::patchPointSynchroniser
    Foam::functionObjects::fvMeshFunctionObject
    Foam::functionObjects::writeFile

SourceFiles
    patchCurvature.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_patchCurvature_H
#define functionObjects_patchCurvature_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "curvatureConstraint.H"
#include "curvatureStatistics.H"
#include "registeredCurvatureFields.H"
#include "patchSurface.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class patchCurvature Declaration
\*---------------------------------------------------------------------------*/

class patchCurvature
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private Data

        //- The settings, kept to select the patches again after a
        //  topology change
        dictionary dict_;

        //- The selected patches
        labelList patchIDs_;

        //- Write the fields at write times
        bool writeFields_;

        //- Also write the surface as VTK polydata
        bool writeVtk_;

        autoPtr<curvatureConstraint> constraint_;

        //- The statistics of the last evaluation (results, .dat columns)
        curvatureStatistics statistics_;

        //- The selected quantities as registered fields
        autoPtr<registeredCurvatureFields> fields_;

        //- The surface of the selected patches, built on first use and
        //  after topology changes
        autoPtr<patchSurface> surface_;

        //- A warning about excluded points has been given
        bool warned_;

        //- A warning about replacing another configuration's fields has
        //  been given
        bool warnedReplacing_;

        //- Number of evaluations since the last read
        label nEvaluations_;

        //- The points of the surface at the last evaluation: while they
        //  stay, the results stand
        pointField evaluatedPoints_;

        //- The time of the last evaluation
        word evaluatedTime_;


    // Private Member Functions

        //- The patches selected by the patches entry (or the positional
        //  form); no face on them is a FatalIOError
        labelList selectPatches(const dictionary& dict) const;

        //- Whether dict selects every wall patch (no patches entry, no
        //  patches in the positional form)
        static bool selectsEveryWall(const dictionary& dict);

        //- dict, once its region entry (if any) names a mesh of runTime:
        //  otherwise a FatalIOError listing the meshes (fvMeshFunctionObject
        //  would fail with a FatalError, which v1912's functionObjectList
        //  turns into a warning and a run without the function object)
        static const dictionary& checkedRegion
        (
            const Time& runTime,
            const dictionary& dict
        );

        //- Read the entries; a bad one is a FatalIOError
        void configure(const dictionary& dict);

        //- The .dat file's header of this configuration
        string datHeader() const;

        //- What the fields' notes say (curvatureReport::configuration)
        string configuration() const;

        //- C_0 of relativeBound from the state of an earlier execution
        //  (a restart's start time, or before a live edit) of the same
        //  configuration
        void keepInitialValue();

        //- The surface of the selected patches, made anew (and said so
        //  in the log)
        void buildSurface();

        //- Whether the surface's points differ from those of the last
        //  evaluation, or there was none since the last read or topology
        //  change (collective: the same answer on every processor)
        bool wallMoved(const pointField& points) const;

        //- No copy construct
        patchCurvature(const patchCurvature&) = delete;

        //- No copy assignment
        void operator=(const patchCurvature&) = delete;


public:

    //- Runtime type information
    TypeName("patchCurvature");


    // Constructors

        //- Construct from Time and dictionary
        patchCurvature
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~patchCurvature() = default;


    // Member Functions

        //- Read the settings again (an edit of a running case's
        //  controlDict): a bad entry is a warning, and the previous
        //  settings stay; where the .dat header changes, the rows go to
        //  a new file in postProcessing/\<name\>/\<time\>/
        virtual bool read(const dictionary& dict);

        //- Evaluate the curvature and the constraint value
        virtual bool execute();

        //- Write the fields
        virtual bool write();

        //- The mesh topology changed: select the patches again and
        //  rebuild the surface on the next execution
        void topologyChanged();

        //- topologyChanged()
        virtual void updateMesh(const mapPolyMesh& mpm);

        //- Nothing to do: execute() compares the points with those of
        //  the last evaluation
        virtual void movePoints(const polyMesh& mesh);

        //- The constraint evaluator with the results of the last execution
        const curvatureConstraint& constraint() const { return *constraint_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
