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
    wordList own({"patches", "bound"});
    own.append(constraint_.keywords());
    curvatureEntries::check
    (
        dict, own, type() + " objective " + objectiveName(), false
    );
}


void Foam::objectives::objectiveCurvature::evaluate(const bool gradient)
{
    constraint_.evaluate(surface_, surface_.points(), false, gradient);
    J_ = constraint_.value() - bound_;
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
    bound_(dict.getOrDefault<scalar>("bound", 0)),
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

    // A geometric value: no averaging over primal iterations
    computeMeanFields_ = false;

    evaluate(false);
    Info<< type() << " objective " << objectiveName() << ": f_p = "
        << curvatureReport::fullPrecision(constraint_.value()).c_str()
        << ", bound " << bound_ << ", "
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


const Foam::vectorField&
Foam::objectives::objectiveCurvature::pointGradient()
{
    evaluate(true);
    return constraint_.pointGradient();
}

// ************************************************************************* //
