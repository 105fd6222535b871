/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "patchCurvature.H"
#include "curvatureFlags.H"
#include "curvatureOutput.H"
#include "volFields.H"
#include "pointFields.H"
#include "pointMesh.H"
#include "calculatedFvPatchFields.H"
#include "calculatedPointPatchFields.H"
#include "addToRunTimeSelectionTable.H"
#include "OStringStream.H"
#include "BitOps.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(patchCurvature, 0);
    addToRunTimeSelectionTable(functionObject, patchCurvature, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::wordList&
Foam::functionObjects::patchCurvature::functionObjectKeywords()
{
    // Entries of every function object (functionObject, timeControl,
    // regionFunctionObject, writeFile)
    static const wordList names
    ({
        "type", "libs", "functionObjectLibs", "enabled", "log",
        "executeControl", "executeInterval", "writeControl", "writeInterval",
        "outputControl", "outputInterval", "timeStart", "timeEnd",
        "controlMode", "triggerStart", "triggerEnd", "deltaTCoeff",
        "nStepsToStartTimeChange", "region", "subRegion",
        "writePrecision", "writeToFile", "useUserTime"
    });
    return names;
}


Foam::wordList Foam::functionObjects::patchCurvature::ownKeywords() const
{
    wordList names({"patches", "fields", "result", "writeFields", "writeVtk"});
    names.append(constraint_->keywords());
    return names;
}


bool Foam::functionObjects::patchCurvature::fieldsArePatches
(
    const dictionary& dict
)
{
    if (dict.found("patches") || !dict.found("fields"))
    {
        return false;
    }
    if (dict.found("field"))
    {
        // #includeFunc patchCurvature(wall) adds field and fields
        return true;
    }

    // #includeFunc patchCurvature(floor,bump) adds fields only: they are
    // patches unless every one is an output quantity
    const wordList quantities(curvatureQuantity::names());
    for (const wordRe& name : dict.get<wordRes>("fields"))
    {
        if (name.isPattern() || !quantities.found(name))
        {
            return true;
        }
    }
    return false;
}


Foam::labelList Foam::functionObjects::patchCurvature::selectPatches
(
    const dictionary& dict
) const
{
    const bool positional = fieldsArePatches(dict);
    OStringStream note;
    if (positional)
    {
        note
            << "(read as patches, the positional form of #includeFunc,"
            << " since not all of its words are output quantities: "
            << flatOutput(curvatureQuantity::names()) << ')';
    }
    return patchSurface::selectPatches
    (
        mesh_.boundaryMesh(),
        dict,
        positional ? "fields" : "patches",
        type() + ' ' + name(),
        note.str()
    );
}


void Foam::functionObjects::patchCurvature::buildTopology()
{
    surface_.reset
    (
        new patchSurface(mesh_, patchIDs_, constraint_->polygons())
    );

    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    Log << type() << ' ' << name() << ": "
        << returnReduce(surface_->faceLabels().size(), sumOp<label>())
        << " faces on the patches";
    for (const label patchi : patchIDs_)
    {
        Log << ' ' << pbm[patchi].name();
    }
    Log << endl;
}


void Foam::functionObjects::patchCurvature::writeFileHeader(Ostream& os)
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

    wordList patchNames(patchIDs_.size());
    forAll(patchIDs_, i)
    {
        patchNames[i] = pbm[patchIDs_[i]].name();
    }

    writeHeader(os, "Patch curvature and the p-norm constraint value");
    writeHeaderValue(os, "Patches", flatOutput(patchNames));
    writeHeaderValue
    (
        os, "aggregate", constraint_->aggregate().description()
    );
    writeHeaderValue
    (
        os, "includeBoundary", Switch(constraint_->includeBoundary())
    );
    writeHeaderValue
    (
        os,
        "polygons",
        surfaceTopology::polygonTreatmentNames[constraint_->polygons()]
    );
    writeCommented(os, "Time");
    writeTabbed(os, "constraint");
    for (const curvatureQuantity& q : curvatureQuantity::statisticsQuantities())
    {
        writeTabbed(os, "min(" + q.shortName + ')');
        writeTabbed(os, "max(" + q.shortName + ')');
        writeTabbed(os, "mean(" + q.shortName + ')');
    }
    writeTabbed(os, "nIncludedPoints");
    writeTabbed(os, "nIncludedFaces");
    for (const word& flag : curvatureFlags::names())
    {
        writeTabbed(os, "n(" + flag + ')');
    }
    os  << endl;
}


void Foam::functionObjects::patchCurvature::checkFlags()
{
    const curvatureConstraint& c = *constraint_;
    const labelList& counts = c.flagCounts();
    const label excludedMask = c.excludedMask();

    label nExcluded = 0;
    forAll(counts, flagi)
    {
        if (curvatureFlags::alwaysExcluded & (1 << flagi))
        {
            nExcluded += counts[flagi];
        }
    }

    // Out of the constraint for any reason, boundary points included
    const label nPoints = returnReduce
    (
        label(BitOps::count(surface_->synchroniser().counted())),
        sumOp<label>()
    );
    const label nOut = nPoints - c.nIncludedPoints();

    // Patches with faces but no included face (no included point)
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    const boolList& faceIncluded = c.faceIncluded();
    DynamicList<word> silentPatches;
    label facei = 0;
    for (const label patchi : patchIDs_)
    {
        const label nFaces = pbm[patchi].size();
        label nIncluded = 0;
        for (label i = 0; i < nFaces; ++i)
        {
            nIncluded += faceIncluded[facei++];
        }
        if
        (
            returnReduce(nFaces, sumOp<label>())
         && !returnReduce(nIncluded, sumOp<label>())
        )
        {
            silentPatches.append(pbm[patchi].name());
        }
    }

    if (warned_ || !(nExcluded || 10*nOut > nPoints || silentPatches.size()))
    {
        return;
    }
    warned_ = true;

    OStringStream hints;
    // curvatureFlags::boundary is bit 0
    if (counts[0] && (excludedMask & curvatureFlags::boundary))
    {
        hints << "  Boundary points (where the surface ends on a patch that"
            << " is not symmetry, empty, wedge or cyclic) enter with"
            << " includeBoundary yes.";
    }
    if (silentPatches.size())
    {
        hints << "  No point of the patches " << flatOutput(silentPatches)
            << " enters it.";
    }

    WarningInFunction
        << type() << ' ' << name() << " at time " << time_.timeName()
        << ": " << nOut << " of " << nPoints << " points excluded from the"
        << " curvature constraint (flagged points:"
        << curvatureOutput::exclusionReasons(c).c_str()
        << ")." << hints.str().c_str()
        << "  The run goes on; the counts of every execution are in the"
        << " .dat file; this warning is not repeated." << endl;
}


Foam::word Foam::functionObjects::patchCurvature::fieldName
(
    const curvatureQuantity& q
) const
{
    return resultName_ + ':' + q.name;
}


template<class FieldType, class MeshType>
FieldType& Foam::functionObjects::patchCurvature::registeredField
(
    const curvatureQuantity& q,
    const MeshType& fieldMesh,
    const word& patchFieldType
)
{
    const word name(fieldName(q));
    FieldType* fieldPtr = mesh_.getObjectPtr<FieldType>(name);
    if (!fieldPtr)
    {
        fieldPtr = new FieldType
        (
            IOobject
            (
                name,
                time_.timeName(),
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
        mesh_.objectRegistry::store(fieldPtr);
    }
    return *fieldPtr;
}


template<class Type>
void Foam::functionObjects::patchCurvature::storeFaceField
(
    const curvatureQuantity& q,
    const Field<Type>& faceValues
)
{
    typedef GeometricField<Type, fvPatchField, volMesh> fieldType;

    typename fieldType::Boundary& bf = registeredField<fieldType>
    (
        q, mesh_, calculatedFvPatchField<Type>::typeName
    ).boundaryFieldRef();

    label facei = 0;
    for (const label patchi : patchIDs_)
    {
        Field<Type>& values = bf[patchi];
        forAll(values, i)
        {
            values[i] = faceValues[facei++];
        }
    }
}


template<class Type>
void Foam::functionObjects::patchCurvature::storePointField
(
    const curvatureQuantity& q,
    const Field<Type>& pointValues
)
{
    typedef GeometricField<Type, pointPatchField, pointMesh> fieldType;

    Field<Type>& values = registeredField<fieldType>
    (
        q, pointMesh::New(mesh_), calculatedPointPatchField<Type>::typeName
    ).primitiveFieldRef();

    const labelList& meshPoints = surface_->meshPoints();
    forAll(meshPoints, pointi)
    {
        values[meshPoints[pointi]] = pointValues[pointi];
    }
}


template<class Type>
void Foam::functionObjects::patchCurvature::storeField
(
    const curvatureQuantity& q,
    const Field<Type>& values
)
{
    if (q.onPoints())
    {
        storePointField(q, values);
    }
    else
    {
        storeFaceField(q, values);
    }
}


void Foam::functionObjects::patchCurvature::storeFields()
{
    for (const curvatureQuantity& q : fields_)
    {
        if (q.isVector())
        {
            storeField(q, q.vectorValues(*constraint_)());
        }
        else
        {
            storeField(q, q.scalarValues(*constraint_)());
        }
    }
}


void Foam::functionObjects::patchCurvature::clearFields()
{
    for (const curvatureQuantity& q : curvatureQuantity::table())
    {
        clearObject(fieldName(q));
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::patchCurvature::patchCurvature
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    dict_(),
    patchIDs_(),
    fields_(),
    resultName_(name),
    writeFields_(true),
    writeVtk_(false),
    constraint_(),
    surface_(),
    warned_(false),
    nEvaluations_(0)
{
    read(dict);

    if (writeToFile())
    {
        writeFileHeader(file());
    }
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::functionObjects::patchCurvature::~patchCurvature()
{
    clearFields();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::patchCurvature::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    // Checks scheme, p, aggregate, ...; no results until the next execute
    constraint_.reset(new curvatureConstraint(dict));
    nEvaluations_ = 0;

    const wordList own(ownKeywords());
    wordHashSet valid(own);
    valid.insert(functionObjectKeywords());
    // The positional form of #includeFunc adds 'field' to 'fields'
    valid.insert("field");
    for (const entry& e : dict)
    {
        if (!valid.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown entry " << e.keyword() << " in the "
                << type() << " function object " << name() << nl
                << "Valid entries of " << type() << ": "
                << flatOutput(own) << nl
                << "and of every function object: "
                << flatOutput(functionObjectKeywords()) << nl
                << exit(FatalIOError);
        }
    }

    dict_ = dict;

    const labelList patchIDs(selectPatches(dict));
    if
    (
        patchIDs != patchIDs_
     || (surface_ && surface_->topology().polygons() != constraint_->polygons())
    )
    {
        patchIDs_ = patchIDs;
        surface_.clear();
    }

    // Fields of an earlier selection or name must not linger
    clearFields();
    fields_ =
        fieldsArePatches(dict)
      ? curvatureQuantity::defaults()
      : curvatureQuantity::select(dict, "fields");
    resultName_ = dict.getOrDefault<word>("result", name());

    writeFields_ = dict.getOrDefault<bool>("writeFields", true);
    writeVtk_ = dict.getOrDefault<bool>("writeVtk", false);

    return true;
}


bool Foam::functionObjects::patchCurvature::execute()
{
    if (!surface_)
    {
        buildTopology();
    }

    constraint_->evaluate
    (
        surface_->topology(), surface_->points(), surface_->synchroniser(),
        false
    );
    ++nEvaluations_;

    checkFlags();
    storeFields();

    const curvatureConstraint& c = *constraint_;

    Log << type() << ' ' << name() << " execute:" << nl
        << "    constraint value = " << curvatureOutput::exact(c.value()).c_str()
        << "  (" << c.aggregate().description().c_str() << ", "
        << c.nIncludedPoints() << " points, " << c.nIncludedFaces()
        << " faces included)" << endl;

    // Collective: every processor computes them
    const curvatureQuantity::selection quantities
    (
        curvatureQuantity::statisticsQuantities()
    );
    List<curvatureConstraint::statistics> stats(quantities.size());
    forAll(quantities, i)
    {
        stats[i] = c.pointStatistics(quantities[i].scalarValues(c)());
    }

    setResult("constraint", c.value());
    setResult("nIncludedPoints", c.nIncludedPoints());
    setResult("nIncludedFaces", c.nIncludedFaces());
    forAll(quantities, i)
    {
        const word& shortName = quantities[i].shortName;
        setResult("min(" + shortName + ')', stats[i][0]);
        setResult("max(" + shortName + ')', stats[i][1]);
        setResult("mean(" + shortName + ')', stats[i][2]);
    }

    if (writeToFile())
    {
        OFstream& os = file();
        writeCurrentTime(os);
        os  << token::TAB << c.value();
        for (const curvatureConstraint::statistics& s : stats)
        {
            os  << token::TAB << s[0] << token::TAB << s[1]
                << token::TAB << s[2];
        }
        os  << token::TAB << c.nIncludedPoints()
            << token::TAB << c.nIncludedFaces();
        for (const label count : c.flagCounts())
        {
            os  << token::TAB << count;
        }
        os  << endl;
    }

    return true;
}


bool Foam::functionObjects::patchCurvature::write()
{
    if (!nEvaluations_ || !surface_)
    {
        // Nothing evaluated since the last read or topology change
        execute();
    }

    if (writeFields_)
    {
        Log << type() << ' ' << name() << " write:" << nl;
        for (const curvatureQuantity& q : fields_)
        {
            writeObject(fieldName(q));
        }
    }

    if (writeVtk_)
    {
        fileName file
        (
            baseFileDir()/name()/time_.timeName()/"patchCurvature"
        );
        if (Pstream::parRun())
        {
            file += "_processor" + Foam::name(Pstream::myProcNo());
        }
        mkDir(file.path());

        curvatureOutput::writeVtk
        (
            file, surface_->points(), surface_->topology().faces(),
            *constraint_, fields_
        );
        Log << "    writing " << file.name() << ".vtp" << endl;
    }

    return true;
}


void Foam::functionObjects::patchCurvature::topologyChanged()
{
    // Patches may have been added or removed, the fields' sizes changed
    patchIDs_ = selectPatches(dict_);
    surface_.clear();
    clearFields();
}


void Foam::functionObjects::patchCurvature::updateMesh(const mapPolyMesh&)
{
    topologyChanged();
}


void Foam::functionObjects::patchCurvature::movePoints(const polyMesh&)
{}

// ************************************************************************* //
