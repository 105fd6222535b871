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
    Foam::registeredCurvatureFields

Description
    The selected quantities (curvatureQuantity) of an evaluation on the
    patches of a patchSurface as fields in the mesh's object registry,
    where other function objects (fieldMinMax, coded, surfaceFieldValue,
    ...) find them during a run, and from where they are written.  Each is
    named \<result\>:\<quantity\> (OpenFOAM's scopedName convention), so any
    number of instances coexist.  Face quantities are volFields whose
    values are on the selected patches (calculated patch type; zero in the
    cells and on the other patches, as foamToVTK and ParaView show them);
    point quantities are pointFields (zero off the selected patches).

    The fields carry a note in their header: the configuration that made
    them (curvatureReport::configuration: patches, estimator, aggregate,
    ...).  Before a caller writes them into a time directory,
    replacedConfiguration() says whether files of the same names there
    were written by another configuration (the patchCurvature utility run
    after a run whose function object has the same name), so that it can
    warn before replacing them.

SourceFiles
    registeredCurvatureFields.C

\*---------------------------------------------------------------------------*/

#ifndef registeredCurvatureFields_H
#define registeredCurvatureFields_H

#include "curvatureQuantity.H"
#include "curvatureConstraint.H"
#include "patchSurface.H"
#include "fvMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                  Class registeredCurvatureFields Declaration
\*---------------------------------------------------------------------------*/

class registeredCurvatureFields
{
    // Private Data Types

        //- The mesh points on processor boundaries (the coupled patch's),
        //  and of them those that are wall points of another processor
        //  only: a point on a processor boundary whose wall faces are all
        //  across it, which reconstructPar would otherwise read as zero
        //  where it takes this processor's copy
        struct coupledWallPoints
        {
            labelList meshPoints;
            //- Its index in the wall's points (-1: not a wall point here)
            labelList wallPoint;
            labelList elsewhere;
            //- Whether any processor has such a point
            bool any = false;
        };


    // Private Data

        const fvMesh& mesh_;

        //- First part of the names
        word result_;

        //- The configuration that makes the fields: their header's note
        string note_;

        curvatureQuantity::selection quantities_;

        //- The coupled points of the surface the fields were last stored
        //  from (parallel runs), until surfaceChanged()
        mutable autoPtr<coupledWallPoints> coupled_;


    // Private Member Functions

        //- The quantity's field in the registry, made on first use
        template<class FieldType, class MeshType>
        FieldType& field
        (
            const curvatureQuantity& q,
            const MeshType& fieldMesh,
            const word& patchFieldType
        ) const;

        template<class Type>
        void storeFaceValues
        (
            const curvatureQuantity& q,
            const patchSurface& surface,
            const Field<Type>& faceValues
        ) const;


        //- The point values on the wall points of this processor, and
        //  those of the wall copies on the points of coupled.elsewhere
        //  (one exchange over the processor boundaries' points)
        template<class Type>
        void storePointValues
        (
            const curvatureQuantity& q,
            const patchSurface& surface,
            const Field<Type>& pointValues,
            const coupledWallPoints& coupled
        ) const;

        //- The coupled points and which are wall points elsewhere (empty
        //  in serial; one exchange and one reduction in parallel)
        coupledWallPoints wallPointsElsewhere
        (
            const patchSurface& surface
        ) const;


public:

    // Constructors

        //- The quantities of the selection under result:, made by the
        //  configuration note
        registeredCurvatureFields
        (
            const fvMesh& mesh,
            const word& result,
            const curvatureQuantity::selection& quantities,
            const string& note
        );


    //- Destructor: the fields leave the registry
    ~registeredCurvatureFields();


    // Member Functions

        //- The name of a quantity's field
        word name(const curvatureQuantity& q) const;

        //- The quantities of the constraint's last evaluation on the
        //  surface into their fields
        void store
        (
            const patchSurface& surface,
            const curvatureConstraint& constraint
        ) const;

        //- The surface was built anew (a new selection, a topology
        //  change): its processor-boundary points are found again
        void surfaceChanged() const
        {
            coupled_.clear();
        }

        const curvatureQuantity::selection& quantities() const
        {
            return quantities_;
        }

        //- The note of the first of the fields' files in the current time
        //  directory that another configuration wrote (a note that is not
        //  this one's, or "none" for a file without a note), with the
        //  field's name; empty if there is none (collective)
        string replacedConfiguration(word& fieldName) const;

        //- The selection's fields are to be written into the current
        //  time's directory: one made at the constant time (postProcess
        //  -constant) would otherwise be written into constant/ at every
        //  later time, each time over the last (regIOobject keeps an
        //  instance that is constant)
        void toCurrentTime() const;

        //- Remove every field of every quantity under result: from the
        //  registry (the selection's and any other)
        void clear() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
