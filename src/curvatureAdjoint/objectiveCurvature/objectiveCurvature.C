/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "objectiveCurvature.H"
#include "curvatureReport.H"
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
    wordList own
    ({
        "patches", "bound", "relativeBound", "maxTotalCurvature", "minRadius",
        "biasCorrection"
    });
    own.append(constraint_.keywords());
    curvatureEntries::check
    (
        dict, own, type() + " objective " + objectiveName(), false
    );
}


void Foam::objectives::objectiveCurvature::readBound(const dictionary& dict)
{
    const wordList kinds
    ({
        "bound", "relativeBound", "maxTotalCurvature", "minRadius"
    });
    wordList given;
    for (const word& kind : kinds)
    {
        if (dict.found(kind))
        {
            given.append(kind);
        }
    }
    if (given.size() > 1)
    {
        FatalIOErrorInFunction(dict)
            << "The " << type() << " objective " << objectiveName()
            << " takes one bound, not " << flatOutput(given) << nl
            << "Give one of " << flatOutput(kinds) << exit(FatalIOError);
    }

    const word kind(given.size() ? given[0] : word("bound"));
    boundEntry_ = dict.getOrDefault<scalar>(kind, 0);
    if (kind != "bound" && !(boundEntry_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << kind << ' ' << boundEntry_ << " must be > 0" << exit(FatalIOError);
    }

    kind_ =
        kind == "bound" ? boundKind::fixed
      : kind == "relativeBound" ? boundKind::relative
      : boundKind::physical;
    if (kind == "minRadius")
    {
        boundEntry_ = 1/sqr(boundEntry_);
    }

    const wordList corrections({"maxRatio", "none"});
    const word correction
    (
        dict.getOrDefault<word>("biasCorrection", corrections[0])
    );
    if (!corrections.found(correction))
    {
        FatalIOErrorInFunction(dict)
            << "Unknown biasCorrection " << correction << nl
            << "Valid: " << flatOutput(corrections) << exit(FatalIOError);
    }
    maxRatio_ = correction == "maxRatio";
    if (dict.found("biasCorrection") && kind_ != boundKind::physical)
    {
        FatalIOErrorInFunction(dict)
            << "biasCorrection applies to the physical bounds"
            << " maxTotalCurvature and minRadius, not to " << kind
            << exit(FatalIOError);
    }
    if
    (
        kind_ == boundKind::physical
     && !maxRatio_
     && !constraint_.aggregator().inCurvatureUnits()
    )
    {
        FatalIOErrorInFunction(dict)
            << "The aggregate " << constraint_.aggregator().type()
            << " is not a curvature: a bound " << kind
            << " needs biasCorrection maxRatio (or the aggregates mean,"
            << " pointMean, KS)" << exit(FatalIOError);
    }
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
        initialValue_ = IOdictionary(header).get<scalar>("initialValue");
        Info<< type() << " objective " << objectiveName()
            << ": relativeBound of the initial value "
            << curvatureReport::fullPrecision(initialValue_).c_str()
            << " (read from " << header.objectPath() << ")" << endl;
    }
}


void Foam::objectives::objectiveCurvature::evaluate(const bool gradient)
{
    constraint_.evaluate(surface_, surface_.points(), false, gradient);

    const scalar value = constraint_.value();
    switch (kind_)
    {
        case boundKind::fixed:
        {
            bound_ = boundEntry_;
            break;
        }
        case boundKind::relative:
        {
            if (initialValue_ < 0)
            {
                initialValue_ = value;
            }
            bound_ = boundEntry_*initialValue_;
            break;
        }
        case boundKind::physical:
        {
            const scalar largest = constraint_.maximum();
            bound_ =
                maxRatio_ && largest > 0
              ? boundEntry_*value/largest
              : boundEntry_;
            if (gradient)
            {
                Info<< type() << " objective " << objectiveName()
                    << ": C = " << curvatureReport::fullPrecision(value).c_str()
                    << ", max kappa_f = "
                    << curvatureReport::fullPrecision(largest).c_str()
                    << ", kappa_max = " << boundEntry_ << ", bound "
                    << curvatureReport::fullPrecision(bound_).c_str() << endl;
            }
            break;
        }
    }
    J_ = value - bound_;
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
    constraint_(dict, curvatureConstraint::triSurfaceDirectory(mesh.time())),
    kind_(boundKind::fixed),
    boundEntry_(0),
    maxRatio_(true),
    initialValue_(-1),
    bound_(0),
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
    )
{
    checkEntries(dict);
    readBound(dict);
    if (kind_ == boundKind::relative)
    {
        readInitialValue();
    }

    // A geometric value: no averaging over primal iterations
    computeMeanFields_ = false;

    evaluate(false);
    Info<< type() << " objective " << objectiveName() << ": C = "
        << curvatureReport::fullPrecision(constraint_.value()).c_str()
        << ", bound " << bound_ << " ("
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

    if (kind_ == boundKind::relative)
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
        dict.add<scalar>("initialValue", initialValue_);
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
