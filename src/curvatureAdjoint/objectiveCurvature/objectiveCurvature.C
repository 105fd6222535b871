/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "objectiveCurvature.H"
#include "curvatureReport.H"
#include "cpuTime.H"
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
    // The rest of the entries are the adjoint framework's
    wordList own({"patches"});
    own.append(constraint_.keywords());
    curvatureEntries::check
    (
        dict, own, type() + " objective " + objectiveName(), false
    );
}


void Foam::objectives::objectiveCurvature::readInitialValue()
{
    IOobject header
    (
        "curvatureBound" + objectiveName(),
        mesh_.time().timeName(),
        "uniform",
        mesh_,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE
    );
    if (header.typeHeaderOk<IOdictionary>(false))
    {
        const scalar initialValue
        (
            IOdictionary(header).get<scalar>("initialValue")
        );
        constraint_.bound().setInitialValue(initialValue);
        Info<< type() << " objective " << objectiveName()
            << ": relativeBound of the initial value "
            << curvatureReport::fullPrecision(initialValue).c_str()
            << " (read from " << header.objectPath() << ")" << endl;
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
    if (constraint_.bound().type() == curvatureBound::kind::relative)
    {
        readInitialValue();
    }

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
            IOobject
            (
                "curvatureBound" + objectiveName(),
                mesh_.time().timeName(),
                "uniform",
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            )
        );
        dict.add<scalar>("initialValue", b.initialValue());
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
