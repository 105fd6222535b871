/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "patchCurvature.H"
#include "curvatureFlags.H"
#include "curvatureEntries.H"
#include "curvatureOutput.H"
#include "curvatureReport.H"
#include "curvatureBound.H"
#include "addToRunTimeSelectionTable.H"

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

Foam::labelList Foam::functionObjects::patchCurvature::selectPatches
(
    const dictionary& dict
) const
{
    return patchSurface::selectPatches
    (
        mesh_.boundaryMesh(), dict, curvatureQuantity::names(),
        type() + ' ' + name()
    );
}


bool Foam::functionObjects::patchCurvature::selectsEveryWall
(
    const dictionary& dict
)
{
    return
        !dict.found("patches", keyType::LITERAL)
     && !patchSurface::fieldsArePatches(dict, curvatureQuantity::names());
}


const Foam::dictionary& Foam::functionObjects::patchCurvature::checkedRegion
(
    const Time& runTime,
    const dictionary& dict
)
{
    word region;
    if
    (
        dict.readIfPresent("region", region)
     && !runTime.foundObject<fvMesh>(region)
    )
    {
        FatalIOErrorInFunction(dict)
            << "region " << region << " is not a mesh of this case: valid"
            << " regions " << flatOutput(runTime.sortedNames<fvMesh>())
            << exit(FatalIOError);
    }
    return dict;
}


bool Foam::functionObjects::patchCurvature::wallMoved
(
    const pointField& points
) const
{
    return patchSurface::moved(points, evaluatedPoints_, !nEvaluations_);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::patchCurvature::patchCurvature
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, checkedRegion(runTime, dict)),
    // The .dat file once the entries have passed read()'s checks: a
    // configuration error leaves no empty file behind
    writeFile(mesh_, name, typeName),
    writeFields_(true),
    writeVtk_(false),
    warned_(false),
    warnedReplacing_(false),
    nEvaluations_(0)
{
    configure(dict);

    if (writeToFile())
    {
        resetFile(typeName);
        curvatureReport::writeDatHeader
        (
            *this, file(), *constraint_, mesh_.boundaryMesh(), patchIDs_
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::string Foam::functionObjects::patchCurvature::datHeader() const
{
    OStringStream os;
    curvatureReport::writeDatHeader
    (
        *this, os, *constraint_, mesh_.boundaryMesh(), patchIDs_
    );
    return os.str();
}


Foam::string Foam::functionObjects::patchCurvature::configuration() const
{
    return curvatureReport::configuration
    (
        *constraint_,
        patchSurface::patchNames(mesh_.boundaryMesh(), patchIDs_)
    );
}


void Foam::functionObjects::patchCurvature::keepInitialValue()
{
    curvatureBound& bound = constraint_->bound();
    if (bound.type() != curvatureBound::kind::relative)
    {
        return;
    }
    string of;
    scalar initialValue = -1;
    if
    (
        getProperty("initialValueOf", of)
     && of == configuration()
     && getProperty("initialValue", initialValue)
    )
    {
        bound.setInitialValue(initialValue);
        Log << type() << ' ' << name() << ": relativeBound of the initial"
            << " value " << curvatureReport::fullPrecision(initialValue).c_str()
            << " (of the same configuration, before this read)" << endl;
    }
}


void Foam::functionObjects::patchCurvature::configure(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    // Checks scheme, p, aggregate, ...; no results until the next execute
    constraint_.reset
    (
        new curvatureConstraint
        (
            dict, curvatureFeatures::triSurfaceDirectory(time_)
        )
    );
    nEvaluations_ = 0;
    evaluatedPoints_.clear();

    // With the function object base classes' entries (the positional
    // form of #includeFunc adds 'field' to 'fields'): any other is an
    // error, where the release's base entries are known
    wordList own
    ({
        "patches", "fields", "field", "result", "writeFields", "writeVtk"
    });
    own.append(constraint_->keywords());
    const wordList& base = curvatureEntries::functionObjectKeywords();
    own.append(base);
    curvatureEntries::check(dict, own, type() + ' ' + name(), base.size());

    const labelList patchIDs(selectPatches(dict));
    const bool positionalPatches =
        patchSurface::fieldsArePatches(dict, curvatureQuantity::names());
    if (functionObject::postProcess && positionalPatches)
    {
        // OpenFOAM's postProcess also looks for fields of these names
        Info<< type() << ' ' << name() << ": postProcess reads the"
            << " arguments " << dict.get<wordRes>("fields")
            << " as fields too; its warning 'Field ... not found' does not"
            << " concern the curvature (patches=(...) avoids it)" << endl;
    }
    if
    (
        patchIDs != patchIDs_
     || (surface_ && surface_->topology().polygons() != constraint_->polygons())
    )
    {
        patchIDs_ = patchIDs;
        surface_.clear();
    }
    dict_ = dict;

    // Fields of an earlier selection or name must not linger
    fields_.reset
    (
        new registeredCurvatureFields
        (
            mesh_,
            dict.getOrDefault<word>("result", name()),
            positionalPatches
          ? curvatureQuantity::defaults()
          : curvatureQuantity::select(dict, "fields"),
            curvatureReport::configuration
            (
                *constraint_,
                patchSurface::patchNames(mesh_.boundaryMesh(), patchIDs_)
            )
        )
    );
    warnedReplacing_ = false;

    writeFields_ = curvatureEntries::getSwitch(dict, "writeFields", true);
    writeVtk_ = curvatureEntries::getSwitch(dict, "writeVtk", false);

    keepInitialValue();
}


bool Foam::functionObjects::patchCurvature::read(const dictionary& dict)
{
    if (!constraint_)
    {
        // At construction: a bad entry stops the run before it starts
        configure(dict);
        return true;
    }

    // A live edit (runTimeModifiable): a bad entry would stop the solver
    // where it stands, so the running configuration stays instead
    const dictionary previous(dict_);
    const string header(datHeader());
    const bool throwingIO = FatalIOError.throwExceptions();
    const bool throwing = FatalError.throwExceptions();
    string failure;
    try
    {
        configure(dict);
    }
    catch (const Foam::error& err)
    {
        failure = err.message();
    }
    FatalIOError.throwExceptions(throwingIO);
    FatalError.throwExceptions(throwing);

    if (!failure.empty())
    {
        WarningInFunction
            << type() << ' ' << name() << " at time " << time_.timeName()
            << ": the edited entries are not valid, the previous ones"
            << " stay:" << nl << "    " << failure.c_str() << endl;
        configure(previous);
    }
    else if
    (
        writeToFile() && (!filePtr_.valid() || datHeader() != header)
    )
    {
        // Rows of other columns or of another configuration go to a
        // file of their own, as a restart's do (writeToFile turned on:
        // the first)
        filePtr_ = createFile(typeName, time_.value());
        curvatureReport::writeDatHeader
        (
            *this, file(), *constraint_, mesh_.boundaryMesh(), patchIDs_
        );
        Log << type() << ' ' << name() << ": the entries changed at time "
            << time_.timeName() << ", their rows go to "
            << (Pstream::master() ? file().name() : fileName()) << endl;
    }
    return true;
}


void Foam::functionObjects::patchCurvature::buildSurface()
{
    surface_.reset
    (
        new patchSurface(mesh_, patchIDs_, constraint_->polygons())
    );
    fields_->surfaceChanged();
    Log << type() << ' ' << name() << ": "
        << returnReduce(surface_->faceLabels().size(), sumOp<label>())
        << " faces on " << patchIDs_.size() << " patches "
        << curvatureReport::shortList
           (
               patchSurface::compactNames(mesh_.boundaryMesh(), patchIDs_)
           ).c_str()
        << (selectsEveryWall(dict_) ? " (every wall: no patches entry)" : "")
        << endl;
}


bool Foam::functionObjects::patchCurvature::execute()
{
    if (!surface_)
    {
        buildSurface();
    }

    const curvatureConstraint& c = *constraint_;
    tmp<pointField> tpoints(surface_->points());
    const bool evaluate = wallMoved(tpoints());

    // A mesh moved as a whole across its wedge axis (saved times of two
    // positions), or a zone turned at a cyclicAMI seam (a rotor): the
    // surface's completion is the old axis' or matches, so it is built
    // again (the same points, in the same order)
    if (evaluate && nEvaluations_)
    {
        const bool axis = surface_->axisMoved();
        const bool seams = surface_->seamsMoved();
        if (axis || seams)
        {
            Log << type() << ' ' << name() << ": the mesh's "
                << (axis ? "wedge axis" : "cyclicAMI seams")
                << " moved, the surface is built again" << endl;
            buildSurface();
        }
    }
    if (evaluate)
    {
        constraint_->evaluate
        (
            *surface_, tpoints(), false, false, &statistics_
        );
        evaluatedPoints_ = tpoints;
        evaluatedTime_ = time_.timeName();
        ++nEvaluations_;
        surface_->reportMeshAddressing();
        fields_->store(*surface_, c);

        // C_0 of relativeBound for a restart (the state written at write
        // times, read from the start time's) and for live edits
        if (c.bound().type() == curvatureBound::kind::relative)
        {
            setProperty("initialValue", c.bound().initialValue());
            setProperty("initialValueOf", configuration());
        }
    }

    const string warning
    (
        curvatureReport::exclusionWarning(c, surface_->patchNames())
    );
    if (!warned_ && !warning.empty())
    {
        warned_ = true;
        WarningInFunction
            << type() << ' ' << name() << " at time " << time_.timeName()
            << ": " << warning.c_str() << "  The run goes on; the counts of"
            << " every execution are in the .dat file; this warning is not"
            << " repeated." << endl;
    }

    const curvatureInclusion& inclusion = c.inclusion();
    Log << type() << ' ' << name() << " execute:" << nl
        << "    constraint value = "
        << curvatureReport::fullPrecision(c.value()).c_str()
        << "  (" << c.aggregator().description().c_str() << ", "
        << inclusion.nIncludedPoints() << " points, "
        << inclusion.nIncludedFaces() << " faces included";
    if (inclusion.nExcludedPoints())
    {
        Log << "; out:" << inclusion.exclusionReasons().c_str();
    }
    Log << ')' << endl;
    if (!evaluate)
    {
        Log << "    (the wall has not moved: the values of time "
            << evaluatedTime_.c_str() << ')' << endl;
    }
    const curvatureBound& bound = c.bound();
    if (bound.given())
    {
        Log << "    bound = "
            << curvatureReport::fullPrecision(bound.value()).c_str()
            << ", margin = "
            << curvatureReport::fullPrecision(c.margin()).c_str()
            << "  (" << bound.description().c_str() << ')' << endl;
    }
    if (bound.physical())
    {
        Log << "    above the limit: " << c.nFacesAboveLimit() << " faces, "
            << c.nPointsAboveLimit() << " points (largest face total"
            << " curvature " << c.maximum() << ", kappa_max "
            << bound.limit() << ')' << endl;
    }

    setResult("constraint", c.value());
    if (bound.given())
    {
        setResult("bound", bound.value());
        setResult("margin", c.margin());
    }
    if (bound.physical())
    {
        setResult("nFacesAboveLimit", c.nFacesAboveLimit());
        setResult("nPointsAboveLimit", c.nPointsAboveLimit());
    }
    setResult("nIncludedPoints", inclusion.nIncludedPoints());
    setResult("nIncludedFaces", inclusion.nIncludedFaces());
    forAll(statistics_.quantities(), i)
    {
        const word& name = statistics_.quantities()[i].shortName;
        const curvatureStatistics::minMaxMean& s = statistics_[i];
        setResult("min(" + name + ')', s.min);
        setResult("max(" + name + ')', s.max);
        setResult("mean(" + name + ')', s.mean);
    }

    if (writeToFile())
    {
        curvatureReport::writeDatRow(*this, file(), c, statistics_);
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

    if (writeFields_ && !warnedReplacing_)
    {
        word fieldName;
        const string other(fields_->replacedConfiguration(fieldName));
        if (!other.empty())
        {
            warnedReplacing_ = true;
            // decomposePar, reconstructPar, mapFields and refineHexMesh
            // write a field's file again without its note
            const string writer
            (
                other == "none"
              ? "whose files carry no configuration (" + fieldName
              + " has no note: a utility that rewrites fields, as"
                " decomposePar, reconstructPar, mapFields and refineHexMesh"
                " do, wrote it, or it is not libcurvature's)"
              : "which another configuration wrote (" + fieldName
              + " has the note: " + other + ')'
            );
            WarningInFunction
                << type() << ' ' << name() << " at time "
                << time_.timeName() << ": replacing the fields "
                << fields_->name(fields_->quantities().first()) << ", ... in "
                << time_.timeName() << ", " << writer.c_str()
                << "; these are of: "
                << curvatureReport::configuration
                   (
                       *constraint_,
                       patchSurface::patchNames
                       (
                           mesh_.boundaryMesh(), patchIDs_
                       )
                   ).c_str()
                << ".  To keep both, give this one another result"
                << " (the utility: -result <name>).  Not repeated." << endl;
        }
    }

    if (writeFields_)
    {
        Log << type() << ' ' << name() << " write:" << nl;
        fields_->toCurrentTime();
        for (const curvatureQuantity& q : fields_->quantities())
        {
            writeObject(fields_->name(q));
        }
    }

    if (writeVtk_)
    {
        const fileName file
        (
            baseFileDir()/name()/time_.timeName()/"patchCurvature.vtp"
        );
        mkDir(file.path());
        curvatureOutput::writeVtk
        (
            file, *surface_, *constraint_, fields_->quantities()
        );
        Log << "    writing " << file.name() << endl;
    }

    return true;
}


void Foam::functionObjects::patchCurvature::topologyChanged()
{
    // Patches may have been added or removed, the fields' sizes changed
    patchIDs_ = selectPatches(dict_);
    surface_.clear();
    fields_->clear();
    nEvaluations_ = 0;
    evaluatedPoints_.clear();
}


void Foam::functionObjects::patchCurvature::updateMesh(const mapPolyMesh&)
{
    topologyChanged();
}


void Foam::functionObjects::patchCurvature::movePoints(const polyMesh&)
{}

// ************************************************************************* //
