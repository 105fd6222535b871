/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "registeredCurvatureFields.H"
#include "volFields.H"
#include "pointFields.H"
#include "pointMesh.H"
#include "calculatedFvPatchFields.H"
#include "calculatedPointPatchFields.H"
#include "syncTools.H"
#include "globalMeshData.H"
#include "Map.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class FieldType, class MeshType>
FieldType& Foam::registeredCurvatureFields::field
(
    const curvatureQuantity& q,
    const MeshType& fieldMesh,
    const word& patchFieldType
) const
{
    const word fieldName(name(q));
    FieldType* fieldPtr = mesh_.getObjectPtr<FieldType>(fieldName);
    if (!fieldPtr)
    {
        fieldPtr = new FieldType
        (
            IOobject
            (
                fieldName,
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            fieldMesh,
            dimensioned<typename FieldType::value_type>
            (
                q.dimensions(), Zero
            ),
            patchFieldType
        );
        fieldPtr->note() = note_;
        mesh_.objectRegistry::store(fieldPtr);
    }
    return *fieldPtr;
}


template<class Type>
void Foam::registeredCurvatureFields::storeFaceValues
(
    const curvatureQuantity& q,
    const patchSurface& surface,
    const Field<Type>& faceValues
) const
{
    typedef GeometricField<Type, fvPatchField, volMesh> fieldType;

    typename fieldType::Boundary& bf = field<fieldType>
    (
        q, mesh_, calculatedFvPatchField<Type>::typeName
    ).boundaryFieldRef();

    const labelList& starts = surface.patchStarts();
    forAll(surface.patchIDs(), i)
    {
        bf[surface.patchIDs()[i]] =
            SubField<Type>(faceValues, starts[i + 1] - starts[i], starts[i]);
    }
}


namespace Foam
{

//- Keeps the value of larger magnitude: a wall copy's value against the
//  zero of a copy off the wall (the wall copies hold the same value)
struct largerMagnitudeEqOp
{
    template<class Type>
    void operator()(Type& x, const Type& y) const
    {
        if (magSqr(y) > magSqr(x))
        {
            x = y;
        }
    }
};

} // End namespace Foam


template<class Type>
void Foam::registeredCurvatureFields::storePointValues
(
    const curvatureQuantity& q,
    const patchSurface& surface,
    const Field<Type>& pointValues,
    const coupledWallPoints& coupled
) const
{
    typedef GeometricField<Type, pointPatchField, pointMesh> fieldType;

    Field<Type>& values = field<fieldType>
    (
        q, pointMesh::New(mesh_), calculatedPointPatchField<Type>::typeName
    ).primitiveFieldRef();

    UIndirectList<Type>(values, surface.meshPoints()) = pointValues;

    if (coupled.any)
    {
        // The wall copies' values over the processor boundaries only
        List<Type> shared(coupled.meshPoints.size(), Zero);
        forAll(shared, i)
        {
            if (coupled.wallPoint[i] >= 0)
            {
                shared[i] = pointValues[coupled.wallPoint[i]];
            }
        }
        syncTools::syncPointList
        (
            mesh_, coupled.meshPoints, shared, largerMagnitudeEqOp(),
            pTraits<Type>::zero
        );
        forAll(shared, i)
        {
            if (coupled.elsewhere[i])
            {
                values[coupled.meshPoints[i]] = shared[i];
            }
        }
    }
}


Foam::registeredCurvatureFields::coupledWallPoints
Foam::registeredCurvatureFields::wallPointsElsewhere
(
    const patchSurface& surface
) const
{
    coupledWallPoints coupled;
    if (!Pstream::parRun())
    {
        return coupled;
    }
    coupled.meshPoints = mesh_.globalData().coupledPatch().meshPoints();
    const labelList& wallMeshPoints = surface.meshPoints();
    Map<label> wallIndex(2*wallMeshPoints.size());
    forAll(wallMeshPoints, pointi)
    {
        wallIndex.insert(wallMeshPoints[pointi], pointi);
    }
    coupled.wallPoint.setSize(coupled.meshPoints.size());
    labelList anywhere(coupled.meshPoints.size(), Zero);
    forAll(coupled.meshPoints, i)
    {
        coupled.wallPoint[i] = wallIndex.lookup(coupled.meshPoints[i], -1);
        anywhere[i] = coupled.wallPoint[i] >= 0;
    }
    syncTools::syncPointList
    (
        mesh_, coupled.meshPoints, anywhere, maxEqOp<label>(), label(0)
    );
    coupled.elsewhere.setSize(coupled.meshPoints.size());
    label nElsewhere = 0;
    forAll(anywhere, i)
    {
        coupled.elsewhere[i] = anywhere[i] && coupled.wallPoint[i] < 0;
        nElsewhere += coupled.elsewhere[i];
    }
    coupled.any = returnReduce(nElsewhere > 0, orOp<bool>());
    return coupled;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::registeredCurvatureFields::registeredCurvatureFields
(
    const fvMesh& mesh,
    const word& result,
    const curvatureQuantity::selection& quantities,
    const string& note
)
:
    mesh_(mesh),
    result_(result),
    note_(note),
    quantities_(quantities)
{}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::registeredCurvatureFields::~registeredCurvatureFields()
{
    clear();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::word Foam::registeredCurvatureFields::name
(
    const curvatureQuantity& q
) const
{
    return result_ + ':' + q.name;
}


void Foam::registeredCurvatureFields::store
(
    const patchSurface& surface,
    const curvatureConstraint& constraint
) const
{
    if (!coupled_)
    {
        coupled_.reset(new coupledWallPoints(wallPointsElsewhere(surface)));
    }
    const coupledWallPoints& coupled = coupled_();
    for (const curvatureQuantity& q : quantities_)
    {
        if (q.isVector())
        {
            const tmp<vectorField> values(q.vectorValues(constraint));
            q.onPoints()
          ? storePointValues(q, surface, values(), coupled)
          : storeFaceValues(q, surface, values());
        }
        else
        {
            const tmp<scalarField> values(q.scalarValues(constraint));
            q.onPoints()
          ? storePointValues(q, surface, values(), coupled)
          : storeFaceValues(q, surface, values());
        }
    }
}


Foam::string Foam::registeredCurvatureFields::replacedConfiguration
(
    word& fieldName
) const
{
    // Each processor reads the headers of its own files
    string other;
    for (const curvatureQuantity& q : quantities_)
    {
        IOobject io
        (
            name(q),
            mesh_.time().timeName(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        );
        if
        (
            isFile(io.objectPath())
         && io.typeHeaderOk<regIOobject>(false, false, false)
         && io.note() != note_
        )
        {
            other = io.note().empty() ? string("none") : io.note();
            fieldName = io.name();
            break;
        }
    }

    // What the master found, or the first processor that found one
    List<string> found(Pstream::nProcs());
    found[Pstream::myProcNo()] = other;
    Pstream::gatherList(found);
    Pstream::scatterList(found);
    List<word> names(Pstream::nProcs());
    names[Pstream::myProcNo()] = fieldName;
    Pstream::gatherList(names);
    Pstream::scatterList(names);
    forAll(found, proci)
    {
        if (!found[proci].empty())
        {
            fieldName = names[proci];
            return found[proci];
        }
    }
    return string::null;
}


void Foam::registeredCurvatureFields::toCurrentTime() const
{
    for (const curvatureQuantity& q : quantities_)
    {
        regIOobject* fieldPtr = mesh_.getObjectPtr<regIOobject>(name(q));
        if (fieldPtr)
        {
            fieldPtr->instance() = mesh_.time().timeName();
        }
    }
}


void Foam::registeredCurvatureFields::clear() const
{
    for (const curvatureQuantity& q : curvatureQuantity::table())
    {
        regIOobject* fieldPtr = mesh_.getObjectPtr<regIOobject>(name(q));
        if (fieldPtr && fieldPtr->ownedByRegistry())
        {
            fieldPtr->checkOut();
        }
    }
}

// ************************************************************************* //
