/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "objectiveCurvature.H"
#include "adjointCurvature.H"
#include "curvatureReport.H"
#include "cpuTime.H"
#include "ListOps.H"
#include "curvatureEntries.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace objectives
{
    defineTypeNameAndDebug(objectiveCurvature, 0);
    addToRunTimeSelectionTable
    (
        objectiveIncompressible,
        objectiveCurvature,
        dictionary
    );
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::objectives::objectiveCurvature::checkEntries
(
    const dictionary& dict
) const
{
    // With the adjoint framework's entries: any other is an error, where
    // the release's base entries are known
    wordList own({"patches"});
    own.append(constraint_.keywords());
    const wordList& base = curvatureEntries::objectiveKeywords();
    own.append(base);
    curvatureEntries::check
    (
        dict, own, type() + " objective " + objectiveName(), base.size()
    );

    // Only adjointCurvature gives this objective its dJ/dx: under a flow's
    // adjoint solver its J would count and its sensitivities stay zero.
    // The solver is named in the adjointSolvers entry that holds
    // objectives { objectiveNames { <this> } }
    for
    (
        const dictionary* solverDict = &dict.parent();
        solverDict != &dictionary::null;
        solverDict = &solverDict->parent()
    )
    {
        const entry* solver = solverDict->findEntry("solver", keyType::LITERAL);
        if (solver)
        {
            const word name(solver->stream());
            if (name != adjointCurvature::typeName)
            {
                FatalIOErrorInFunction(dict)
                    << type() << " objective " << objectiveName()
                    << " is in an adjoint solver of type " << name
                    << ", which does not differentiate it (its dJ/dx would"
                    << " stay zero): put it in a solver of its own,"
                    << " solver " << adjointCurvature::typeName << ';'
                    << exit(FatalIOError);
            }
            break;
        }
    }
}


Foam::IOobject Foam::objectives::objectiveCurvature::continuationFile
(
    const word& name,
    const IOobject::readOption r
) const
{
    return IOobject
    (
        name + objectiveName(),
        mesh_.time().timeName(),
        "uniform",
        mesh_,
        r,
        IOobject::NO_WRITE,
        false
    );
}


void Foam::objectives::objectiveCurvature::readEarlierRun()
{
    IOobject bound(continuationFile("curvatureBound"));
    if
    (
        constraint_.bound().type() == curvatureBound::kind::relative
     && bound.typeHeaderOk<IOdictionary>(false)
    )
    {
        const scalar initialValue
        (
            IOdictionary(bound).get<scalar>("initialValue")
        );
        constraint_.bound().setInitialValue(initialValue);
        Info<< type() << " objective " << objectiveName()
            << ": relativeBound of the initial value "
            << curvatureReport::fullPrecision(initialValue).c_str()
            << " (read from " << bound.objectPath() << ")" << endl;
    }

    // Per processor: the local points of this decomposition's surface
    IOobject features(continuationFile("curvatureFeatures"));
    if (features.typeHeaderOk<IOdictionary>(false))
    {
        const IOdictionary dict(features);
        const labelList points(dict.get<labelList>("points"));
        constraint_.keepFeatures(points, dict.get<label>("nPoints"));
        Info<< type() << " objective " << objectiveName()
            << ": the feature points of the first design, "
            << returnReduce(points.size(), sumOp<label>())
            << " (read from " << features.objectPath() << ")" << endl;
    }
}


void Foam::objectives::objectiveCurvature::evaluate(const bool gradient)
{
    tmp<pointField> tpoints(surface_.points());
    const bool moved = patchSurface::moved
    (
        tpoints(), evaluatedPoints_, evaluated_ == evaluated::none
    );
    if
    (
        !moved
     && (!gradient || evaluated_ == evaluated::gradient)
    )
    {
        return;
    }

    const cpuTime timer;
    constraint_.evaluate(surface_, tpoints(), false, gradient);
    evaluatedPoints_ = tpoints;
    evaluated_ = gradient ? evaluated::gradient : evaluated::value;
    J_ = constraint_.margin();

    if (gradient)
    {
        const scalar seconds = timer.cpuTimeIncrement();
        Info<< type() << " objective " << objectiveName()
            << ": C = "
            << curvatureReport::fullPrecision(constraint_.value()).c_str();
        const curvatureBound& b = constraint_.bound();
        if (b.physical())
        {
            Info<< ", max kappa_f = "
                << curvatureReport::fullPrecision(constraint_.maximum())
                   .c_str()
                << ", kappa_max = " << b.limit() << ", bound "
                << curvatureReport::fullPrecision(b.value()).c_str();
        }
        Info<< ", " << constraint_.inclusion().nIncludedPoints()
            << " points and " << constraint_.inclusion().nIncludedFaces()
            << " faces included (value and dC/dx: " << seconds << " s)"
            << endl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::objectives::objectiveCurvature::objectiveCurvature
(
    const fvMesh& mesh,
    const dictionary& dict,
    const word& adjointSolverName,
    const word& primalSolverName
)
:
    objectiveIncompressible(mesh, dict, adjointSolverName, primalSolverName),
    constraint_(dict, curvatureFeatures::triSurfaceDirectory(mesh.time())),
    surface_
    (
        mesh,
        patchSurface::selectPatches
        (
            mesh.boundaryMesh(),
            dict,
            "patches",
            type() + " objective " + objectiveName()
        )
    ),
    evaluatedPoints_(),
    evaluated_(evaluated::none)
{
    checkEntries(dict);
    constraint_.keepFirstFeatures();
    readEarlierRun();

    // A geometric value: no averaging over primal iterations
    computeMeanFields_ = false;

    evaluate(false);
    Info<< type() << " objective " << objectiveName() << ": C = "
        << curvatureReport::fullPrecision(constraint_.value()).c_str()
        << ", bound " << constraint_.bound().value() << " ("
        << constraint_.aggregator().description().c_str() << "), "
        << constraint_.inclusion().nIncludedPoints() << " points and "
        << constraint_.inclusion().nIncludedFaces() << " faces included"
        << endl;

    if (constraint_.inclusion().nIncludedFaces() == 0)
    {
        WarningInFunction
            << type() << " objective " << objectiveName()
            << ": no face enters the constraint (its value stays 0);"
            << " the patchCurvature function object's .dat file counts the"
            << " points by flag." << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::objectives::objectiveCurvature::J()
{
    evaluate(false);
    return J_;
}


void Foam::objectives::objectiveCurvature::writeMeanValue() const
{
    objectiveIncompressible::writeMeanValue();

    const curvatureBound& b = constraint_.bound();
    if (b.type() == curvatureBound::kind::relative)
    {
        IOdictionary dict
        (
            continuationFile("curvatureBound", IOobject::NO_READ)
        );
        dict.add<scalar>("initialValue", b.initialValue());
        dict.regIOobject::write();
    }

    const boolList& features = constraint_.featurePoints();
    if (evaluated_ != evaluated::none)
    {
        IOdictionary dict
        (
            continuationFile("curvatureFeatures", IOobject::NO_READ)
        );
        dict.add<label>("nPoints", features.size());
        dict.add<labelList>("points", findIndices(features, true));
        dict.regIOobject::write();
    }
}


const Foam::vectorField&
Foam::objectives::objectiveCurvature::pointGradient()
{
    evaluate(true);
    return constraint_.pointGradient();
}

// ************************************************************************* //
