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
#include "indirectPrimitivePatch.H"
#include "wallPolyPatch.H"
#include "processorPolyPatch.H"
#include "addToRunTimeSelectionTable.H"
#include "OStringStream.H"
#include "BitOps.H"
#include <cctype>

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
    wordList names({"patches", "writeFields", "writeVtk"});
    names.append(constraint_->keywords());
    return names;
}


Foam::labelList Foam::functionObjects::patchCurvature::selectPatches
(
    const dictionary& dict
) const
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

    labelHashSet selected;

    wordRes patchNames;
    if (dict.readIfPresent("patches", patchNames))
    {
        for (const wordRe& name : patchNames)
        {
            const labelHashSet matched
            (
                pbm.patchSet(wordRes(one(), name), false, true)
            );
            if (matched.empty())
            {
                FatalIOErrorInFunction(dict)
                    << "No patch matches " << name << " in the patches entry"
                    << nl << "Valid patch names: "
                    << flatOutput(pbm.names()) << nl
                    << "Valid patch groups: "
                    << flatOutput(pbm.groupPatchIDs().sortedToc()) << nl
                    << exit(FatalIOError);
            }
            selected |= matched;
        }
    }
    else
    {
        forAll(pbm, patchi)
        {
            if (isA<wallPolyPatch>(pbm[patchi]))
            {
                selected.insert(patchi);
            }
        }
        if (selected.empty())
        {
            FatalIOErrorInFunction(dict)
                << "There is no wall patch; select the patches with a"
                << " patches entry" << nl << "Valid patch names: "
                << flatOutput(pbm.names()) << nl
                << exit(FatalIOError);
        }
    }

    // Never the processor patches
    DynamicList<label> patchIDs(selected.size());
    for (const label patchi : selected.sortedToc())
    {
        if (!isA<processorPolyPatch>(pbm[patchi]))
        {
            patchIDs.append(patchi);
        }
    }
    return labelList(std::move(patchIDs));
}


void Foam::functionObjects::patchCurvature::buildTopology()
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

    DynamicList<label> faceLabels;
    for (const label patchi : patchIDs_)
    {
        const polyPatch& pp = pbm[patchi];
        forAll(pp, i)
        {
            faceLabels.append(pp.start() + i);
        }
    }
    faceLabels_.transfer(faceLabels);

    const indirectPrimitivePatch surface
    (
        IndirectList<face>(mesh_.faces(), faceLabels_),
        mesh_.points()
    );

    topology_.reset
    (
        new surfaceTopology(surface.localFaces(), surface.nPoints())
    );
    synchroniser_.reset
    (
        new patchPointSynchroniser(mesh_, surface.meshPoints(), patchIDs_)
    );
    synchroniser_->syncTopology(*topology_);

    Log << type() << ' ' << name() << ": "
        << returnReduce(faceLabels_.size(), sumOp<label>())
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
    writeHeaderValue(os, "p", constraint_->p());
    writeHeaderValue
    (
        os,
        "aggregate",
        curvatureConstraint::aggregateTypeNames[constraint_->aggregate()]
    );
    writeHeaderValue
    (
        os, "includeBoundary", Switch(constraint_->includeBoundary())
    );
    writeCommented(os, "Time");
    writeTabbed(os, "constraint");
    for (const word& quantity : curvatureFields::quantityNames())
    {
        writeTabbed(os, "min(" + quantity + ')');
        writeTabbed(os, "max(" + quantity + ')');
        writeTabbed(os, "mean(" + quantity + ')');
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
    const wordList& names = curvatureFlags::names();
    const label excludedMask =
        curvatureFlags::excludedMask(c.includeBoundary());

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
        label(BitOps::count(synchroniser_->counted())), sumOp<label>()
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

    OStringStream reasons;
    OStringStream hints;
    forAll(counts, flagi)
    {
        if (counts[flagi] && (excludedMask & (1 << flagi)))
        {
            reasons << ' ' << names[flagi] << ' ' << counts[flagi];
            if ((1 << flagi) == curvatureFlags::boundary)
            {
                hints << "  Boundary points (where the surface ends on a"
                    << " patch that is not symmetry, empty, wedge or cyclic)"
                    << " enter with includeBoundary yes.";
            }
        }
    }
    if (silentPatches.size())
    {
        hints << "  No point of the patches " << flatOutput(silentPatches)
            << " enters it.";
    }

    WarningInFunction
        << type() << ' ' << name() << " at time " << time_.timeName()
        << ": " << nOut << " of " << nPoints << " points excluded from the"
        << " curvature constraint (flagged points:" << reasons.str().c_str()
        << ")." << hints.str().c_str()
        << "  The run goes on; the counts of every execution are in the"
        << " .dat file; this warning is not repeated." << endl;
}


Foam::word Foam::functionObjects::patchCurvature::fieldName
(
    const word& quantity
)
{
    if (quantity == "totalCurvature")
    {
        return quantity;
    }
    return "curvature" + capitalise(quantity);
}


Foam::word Foam::functionObjects::patchCurvature::capitalise
(
    const word& name
)
{
    word result(name);
    if (!result.empty())
    {
        result[0] = std::toupper(result[0]);
    }
    return result;
}


void Foam::functionObjects::patchCurvature::writeFaceField
(
    const word& name,
    const dimensionSet& dims,
    const scalarField& faceValues
) const
{
    volScalarField field
    (
        IOobject
        (
            name,
            time_.timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh_,
        dimensionedScalar(dims, Zero),
        calculatedFvPatchScalarField::typeName
    );

    volScalarField::Boundary& bf = field.boundaryFieldRef();
    label facei = 0;
    for (const label patchi : patchIDs_)
    {
        scalarField& values = bf[patchi];
        forAll(values, i)
        {
            values[i] = faceValues[facei++];
        }
    }

    Log << "    writing field " << name << endl;
    field.write();
}


void Foam::functionObjects::patchCurvature::writePointField
(
    const word& name,
    const dimensionSet& dims,
    const scalarField& pointValues
) const
{
    pointScalarField field
    (
        IOobject
        (
            name,
            time_.timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        pointMesh::New(mesh_),
        dimensionedScalar(dims, Zero),
        calculatedPointPatchScalarField::typeName
    );

    scalarField& values = field.primitiveFieldRef();
    const labelList& meshPoints = synchroniser_->meshPoints();
    forAll(meshPoints, pointi)
    {
        values[meshPoints[pointi]] = pointValues[pointi];
    }

    Log << "    writing field " << name << endl;
    field.write();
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
    writeFields_(true),
    writeVtk_(false),
    constraint_(),
    faceLabels_(),
    topology_(),
    synchroniser_(),
    warned_(false),
    nEvaluations_(0)
{
    read(dict);

    if (writeToFile())
    {
        writeFileHeader(file());
    }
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
    if (patchIDs != patchIDs_)
    {
        patchIDs_ = patchIDs;
        topology_.clear();
        synchroniser_.clear();
    }

    writeFields_ = dict.getOrDefault<bool>("writeFields", true);
    writeVtk_ = dict.getOrDefault<bool>("writeVtk", false);

    return true;
}


bool Foam::functionObjects::patchCurvature::execute()
{
    if (!topology_)
    {
        buildTopology();
    }

    const pointField points(mesh_.points(), synchroniser_->meshPoints());

    constraint_->evaluate(*topology_, points, *synchroniser_, false);
    ++nEvaluations_;

    checkFlags();

    const curvatureConstraint& c = *constraint_;

    Log << type() << ' ' << name() << " execute:" << nl
        << "    constraint value = " << c.value()
        << "  (p = " << c.p() << ", "
        << curvatureConstraint::aggregateTypeNames[c.aggregate()] << ", "
        << c.nIncludedPoints() << " points, " << c.nIncludedFaces()
        << " faces included)" << endl;

    // Collective: every processor computes them
    const wordList& quantities = curvatureFields::quantityNames();
    List<curvatureConstraint::statistics> stats(quantities.size());
    forAll(quantities, quantityi)
    {
        stats[quantityi] = c.pointStatistics(quantities[quantityi]);
    }

    setResult("constraint", c.value());
    setResult("nIncludedPoints", c.nIncludedPoints());
    setResult("nIncludedFaces", c.nIncludedFaces());
    forAll(quantities, quantityi)
    {
        const word& q = quantities[quantityi];
        setResult("min(" + q + ')', stats[quantityi][0]);
        setResult("max(" + q + ')', stats[quantityi][1]);
        setResult("mean(" + q + ')', stats[quantityi][2]);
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
    if (!nEvaluations_ || !topology_)
    {
        // Nothing evaluated since the last read or topology change
        execute();
    }

    const curvatureConstraint& c = *constraint_;
    const curvatureFields& pointFields = c.pointFields();

    if (writeFields_)
    {
        Log << type() << ' ' << name() << " write:" << nl;

        const dimensionSet perLength(dimless/dimLength);
        const dimensionSet perArea(dimless/sqr(dimLength));

        for (const word& quantity : curvatureFields::quantityNames())
        {
            const dimensionSet& dims =
                (quantity == "K" || quantity == "totalCurvature")
              ? perArea
              : perLength;

            writeFaceField(fieldName(quantity), dims, c.faceField(quantity));
            writePointField
            (
                "point" + capitalise(fieldName(quantity)),
                dims,
                pointFields.quantity(quantity)
            );
        }

        writeFaceField
        (
            "normalisedTotalCurvature",
            perArea,
            c.normalisedTotalCurvature()
        );

        // Face flags: every flag of the face's points
        const faceList& faces = topology_->faces();
        scalarField faceFlags(faces.size(), Zero);
        scalarField faceIncluded(faces.size(), Zero);
        forAll(faces, facei)
        {
            label flags = 0;
            for (const label pointi : faces[facei])
            {
                flags |= pointFields.flags[pointi];
            }
            faceFlags[facei] = flags;
            faceIncluded[facei] = c.faceIncluded()[facei] ? 1 : 0;
        }
        writeFaceField("curvatureFlags", dimless, faceFlags);
        writeFaceField("curvatureIncluded", dimless, faceIncluded);

        scalarField pointFlags(pointFields.flags.size());
        forAll(pointFlags, pointi)
        {
            pointFlags[pointi] = pointFields.flags[pointi];
        }
        writePointField("pointCurvatureFlags", dimless, pointFlags);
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

        const pointField points(mesh_.points(), synchroniser_->meshPoints());
        curvatureOutput::writeVtk(file, points, topology_->faces(), c);
        Log << "    writing " << file.name() << ".vtp" << endl;
    }

    return true;
}


void Foam::functionObjects::patchCurvature::topologyChanged()
{
    // Patches may have been added or removed
    patchIDs_ = selectPatches(dict_);
    topology_.clear();
    synchroniser_.clear();
}


void Foam::functionObjects::patchCurvature::updateMesh(const mapPolyMesh&)
{
    topologyChanged();
}


void Foam::functionObjects::patchCurvature::movePoints(const polyMesh&)
{}

// ************************************************************************* //
