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
    curvature; the thesis's p-norm is aggregate faces), during a run (serial or decomposed, on a moving
    mesh) or afterwards (postProcess, the patchCurvature utility).

    The selected patches form one surface: a point shared by two selected
    patches uses the faces of both.  The curvature itself is computed by
    Foam::curvatureConstraint (see there for the estimator, the schemes and
    the aggregate); this function object only gathers the patch, passes it
    on and writes the results.

    Sign: the normals are the patch normals (out of the fluid); H > 0 where
    the wall is convex seen from the fluid (a sphere in an external flow:
    H = +1/R).

    Points on the edge of the selected surface (a wall meeting an inlet)
    carry the flag 'boundary' and take a one-sided estimate from the
    interior points of their faces (boundaryEstimate); they enter the
    constraint value unless includeBoundary is no.  Geometry trouble during a run (degenerate faces,
    non-finite points, ...) never stops the run: the points are flagged,
    excluded and counted, and a warning is printed the first time.

    At every execution:
    - the log line with the constraint value,
    - a row of postProcessing/\<name\>/\<startTime\>/patchCurvature.dat:
      time, constraint value, min/max/mean over the included points of H,
      K, k1, k2 and totalCurvature, the numbers of included points and
      faces, and the number of points carrying each flag,
    - the function object results (for other function objects and
      scripts): constraint, min(H), max(H), mean(H), ... ,
      nIncludedPoints, nIncludedFaces.

    Fields: at every execution the selected quantities (entry fields,
    see Foam::curvatureQuantity for the table) are stored in the mesh's
    object registry, where other function objects (fieldMinMax, coded,
    surfaceFieldValue, ...) find them during the run, and at write times
    (writeFields yes) written into the time directory.  Each is named
        \<result\>:\<quantity\>
    with result defaulting to the function object's name (OpenFOAM's
    scopedName convention), so any number of instances coexist: the
    instance 'curvature' writes curvature:H, curvature:pointH, ...
    \table
        Quantity                 | Field type        | Contents
        H, K                     | volScalarField    | face mean [1/m] and Gauss [1/m^2] curvature
        k1, k2                   | volScalarField    | face principal curvatures [1/m]
        totalCurvature           | volScalarField    | face k1^2 + k2^2 [1/m^2]
        normalisedTotalCurvature | volScalarField    | eq. 6.1 of the face values
        flags                    | volScalarField    | bitwise or of the face's point flags
        included                 | volScalarField    | 1 where the face enters the constraint
        pointH, pointK           | pointScalarField  | nodal H, K
        pointK1, pointK2         | pointScalarField  | nodal principal curvatures
        pointTotalCurvature      | pointScalarField  | nodal k1^2 + k2^2
        pointFlags               | pointScalarField  | nodal curvatureFlags bits
        pointIncluded (off)      | pointScalarField  | 1 where the point enters the constraint
        pointArea (off)          | pointScalarField  | finite-volume area A_M [m^2]
        pointNormal (off)        | pointVectorField  | unit node normal, out of the fluid
    \endtable
    (off: not in the default selection.)  The volume fields are zero in
    the cells and on the other patches: the values are those on the
    selected patches (calculated patch type), as foamToVTK and ParaView
    show them.  The point fields are zero on the points not on the
    selected patches.  With writeVtk, the surface with the selected
    quantities is also written as
    postProcessing/\<name\>/\<time\>/patchCurvature.vtp
    (patchCurvature_processorN.vtp for each processor of a parallel run).

Usage
    Example of function object specification:
    \verbatim
    curvature
    {
        type            patchCurvature;
        libs            (curvature);
        patches         (wall ".*Body");
        scheme          SGAC;
        aggregate       mean;
        p               3;
        writeFields     yes;
        executeControl  timeStep;
        writeControl    writeTime;
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property        | Description                          | Required | Default
        type            | type name: patchCurvature            | yes |
        libs            | (curvature)                          | yes |
        patches         | patch names, regular expressions, groups | no | all wall patches
        fields          | output quantities (curvatureQuantity) | no | H K k1 k2 totalCurvature normalisedTotalCurvature flags included pointH pointK pointK1 pointK2 pointTotalCurvature pointFlags
        result          | first part of the field names        | no  | the function object's name
        estimator       | curvature estimator                  | no  | cotangent
        scheme          | area scheme (barycentric voronoi correctedVoronoi GAC SGAC) | no | SGAC
        aggregate       | mean pointMean integral KS faces points (curvatureAggregate) | no | mean
        p               | exponent of mean, pointMean, faces, points, > 0 | no | 3
        rho             | sharpness of KS [1/kappa], > 0       | KS  |
        includeBoundary | boundary points (one-sided estimates) enter the constraint | no | yes
        polygons        | validFans centroid centroidQuads fanAverage (surfaceTopology) | no | validFans
        sensitivities   | also dC/dx: pointSensitivity, normalSensitivity | no | no
        featureAngle    | crease angle [deg] that flags a point feature | no | 30
        excludeFeatures | feature points stay out of the constraint | no | no
        writeFields     | write the fields at write times      | no  | yes
        writeVtk        | also write the surface as .vtp       | no  | no
    \endtable
    and the usual function object entries (log, executeControl,
    executeInterval, writeControl, writeInterval, timeStart, timeEnd,
    region, enabled, writePrecision, writeToFile, useUserTime).

    An entry that is not one of these, a patches entry that is empty or
    matches no patch, patches without a face, an unknown quantity, scheme
    or aggregate, or p <= 0 is a FatalIOError at construction, listing the
    valid choices.

    With the template etc/caseDicts/postProcessing/patchCurvature, in
    controlDict:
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
    dictionary form above or postProcess:
    postProcess -func 'patchCurvature(patches=(wall "b.*"))'.  Positional
    arguments (which v1912 passes as the entries field and fields) are the
    patches; a 'fields' entry whose words are all quantities selects the
    outputs.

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
#include "curvatureQuantity.H"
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

        //- The quantities kept as fields in the registry
        curvatureQuantity::selection fields_;

        //- First part of the field names: \<result\>:\<quantity\>
        word resultName_;

        //- Write the fields at write times
        bool writeFields_;

        //- Also write the surface as VTK polydata
        bool writeVtk_;

        autoPtr<curvatureConstraint> constraint_;


    // Patch addressing, built on first use and after topology changes

        autoPtr<patchSurface> surface_;

        //- A warning about excluded points has been given
        bool warned_;

        //- Number of evaluations so far
        label nEvaluations_;


    // Private Member Functions

        //- The entries of every function object
        static const wordList& functionObjectKeywords();

        //- The entries of this one (with those of the constraint)
        wordList ownKeywords() const;

        //- True where the 'fields' entry names patches (the positional
        //  form of #includeFunc) rather than output quantities
        static bool fieldsArePatches(const dictionary& dict);

        //- The patches selected by the patches entry (or the positional
        //  form); no face on them is a FatalIOError
        labelList selectPatches(const dictionary& dict) const;

        //- Build the surface of the selected patches
        void buildTopology();

        //- Write the file header
        void writeFileHeader(Ostream& os);

        //- Warn once, with the reasons, when points are excluded for bad
        //  geometry, when more than a tenth of the points are out of the
        //  constraint, or when a patch has no point in it
        void checkFlags();

        //- The name of a quantity's field in the registry
        word fieldName(const curvatureQuantity& q) const;

        //- The quantity's field in the registry, made on first use
        template<class FieldType, class MeshType>
        FieldType& registeredField
        (
            const curvatureQuantity& q,
            const MeshType& fieldMesh,
            const word& patchFieldType
        );

        //- Face values into a volField on the selected patches
        template<class Type>
        void storeFaceField
        (
            const curvatureQuantity& q,
            const Field<Type>& faceValues
        );

        //- Nodal values into a pointField
        template<class Type>
        void storePointField
        (
            const curvatureQuantity& q,
            const Field<Type>& pointValues
        );

        template<class Type>
        void storeField(const curvatureQuantity& q, const Field<Type>& values);

        //- The selected quantities of the last evaluation into the registry
        void storeFields();

        //- Remove every field of this function object from the registry
        void clearFields();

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


    //- Destructor: the fields leave the registry
    virtual ~patchCurvature();


    // Member Functions

        //- Read the settings; bad entries are a FatalIOError
        virtual bool read(const dictionary& dict);

        //- Evaluate the curvature and the constraint value
        virtual bool execute();

        //- Write the fields
        virtual bool write();

        //- The mesh topology changed: select the patches again and
        //  rebuild the patch addressing on the next execution
        void topologyChanged();

        //- topologyChanged()
        virtual void updateMesh(const mapPolyMesh& mpm);

        //- Nothing to do: the geometry is recomputed at every execution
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
