/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "adjointCurvature.H"
#include "OFstream.H"
#include "listReduce.H"
#include "IOmanip.H"
#include "cpuTime.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(adjointCurvature, 0);
    addToRunTimeSelectionTable
    (
        incompressibleAdjointSolver,
        adjointCurvature,
        dictionary
    );
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vectorField Foam::adjointCurvature::controlPointDerivatives
(
    objectives::objectiveCurvature& objective
) const
{
    const patchSurface& surface = objective.surface();
    const vectorField& dJdx = objective.pointGradient();
    const boolList& counted = surface.synchroniser().counted();

    const Map<label>& localPoint = surface.patch().meshPointMap();

    // Each point once: by its counting copy, through its first patch
    // (a copy, not a size: GCC 12 warns of a negative size otherwise)
    boolList taken(counted);
    taken = false;
    List<labelPairList> patchPoints(surface.patchIDs().size());
    forAll(surface.patchIDs(), i)
    {
        const labelList& meshPoints =
            mesh_.boundaryMesh()[surface.patchIDs()[i]].meshPoints();
        DynamicList<labelPair> pairs(meshPoints.size());
        forAll(meshPoints, patchPointi)
        {
            const label pointi = localPoint[meshPoints[patchPointi]];
            if (counted[pointi] && !taken[pointi])
            {
                taken[pointi] = true;
                pairs.append(labelPair(patchPointi, pointi));
            }
        }
        patchPoints[i].transfer(pairs);
    }

    vectorField dJdb(volBSplinesBase_.getTotalControlPointsNumber(), Zero);
    label passedCPs = 0;
    for (NURBS3DVolume& box : volBSplinesBase_.boxesRef())
    {
        const label nCPs = box.getControlPoints().size();
        for (label cpi = 0; cpi < nCPs; ++cpi)
        {
            forAll(surface.patchIDs(), i)
            {
                // Every processor asks, also without points on the patch
                const tmp<tensorField> tdxdb
                (
                    box.patchDxDb(surface.patchIDs()[i], cpi)
                );
                const tensorField& dxdb = tdxdb();
                for (const labelPair& pair : patchPoints[i])
                {
                    dJdb[passedCPs + cpi] +=
                        dJdx[pair.second()] & dxdb[pair.first()];
                }
            }
        }
        passedCPs += nCPs;
    }

    listReduce(dJdb, plusEqOp<vector>());

    return objective.weight()*dJdb;
}


void Foam::adjointCurvature::write(const vectorField& derivatives) const
{
    if (!Pstream::master())
    {
        return;
    }
    mkDir(derivativesFolder_);
    OFstream os(derivativesFolder_/solverName_ + mesh_.time().timeName());
    os.precision(17);
    os  << "# dJ/db of the control points of the volumetric B-splines"
        << nl << "# cp dJ/dbx dJ/dby dJ/dbz" << nl;
    forAll(derivatives, cpi)
    {
        os  << cpi << ' ' << derivatives[cpi].x() << ' '
            << derivatives[cpi].y() << ' ' << derivatives[cpi].z() << nl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::adjointCurvature::adjointCurvature
(
    fvMesh& mesh,
    const word& managerType,
    const dictionary& dict,
    const word& primalSolverName
)
:
    incompressibleAdjointSolver(mesh, managerType, dict, primalSolverName),
    volBSplinesBase_
    (
        const_cast<volBSplinesBase&>(volBSplinesBase::New(mesh))
    ),
    objectives_(),
    derivativesFolder_
    (
        mesh.time().globalPath()/"optimisation"/(typeName + "Derivatives")
    )
{
    PtrList<objective>& objectives =
        objectiveManagerPtr_->getObjectiveFunctions();
    objectives_.setSize(objectives.size());
    forAll(objectives, i)
    {
        if (!isA<objectives::objectiveCurvature>(objectives[i]))
        {
            FatalIOErrorInFunction(dict)
                << "The " << typeName << " adjoint solver " << solverName_
                << " solves no flow adjoint equation: its objectives must"
                << " be of type " << objectives::objectiveCurvature::typeName
                << ", not " << objectives[i].type() << " ("
                << objectives[i].objectiveName() << ")." << nl
                << "Put flow objectives in an adjointSimple solver."
                << exit(FatalIOError);
        }
        objectives_.set
        (
            i, &refCast<objectives::objectiveCurvature>(objectives[i])
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::incompressibleAdjointVars&
Foam::adjointCurvature::getAdjointVars() const
{
    FatalErrorInFunction
        << "The " << typeName << " adjoint solver " << solverName_
        << " has no adjoint variables" << exit(FatalError);
    return incompressibleAdjointSolver::getAdjointVars();
}


Foam::incompressibleAdjointVars& Foam::adjointCurvature::getAdjointVars()
{
    FatalErrorInFunction
        << "The " << typeName << " adjoint solver " << solverName_
        << " has no adjoint variables" << exit(FatalError);
    return incompressibleAdjointSolver::getAdjointVars();
}


void Foam::adjointCurvature::solve()
{
    if (active_)
    {
        objectiveManagerPtr_->updateAndWrite();
    }
}


void Foam::adjointCurvature::computeObjectiveSensitivities()
{
    if (!computeSensitivities_)
    {
        sensitivities_.reset(new scalarField());
        return;
    }

    const cpuTime timer;
    vectorField dJdb(volBSplinesBase_.getTotalControlPointsNumber(), Zero);
    for (objectives::objectiveCurvature& objective : objectives_)
    {
        dJdb += controlPointDerivatives(objective);
    }
    volBSplinesBase_.boundControlPointMovement(dJdb);
    write(dJdb);
    // With the objectives' own log lines (value and dC/dx): the cost of
    // the constraint per cycle
    Info<< type() << ' ' << solverName_ << ": dJ/db of "
        << dJdb.size() << " control points from dJ/dx in "
        << timer.cpuTimeIncrement() << " s" << endl;

    // The layout of v1912's volumetric B-splines sensitivities
    scalarField sens(3*dJdb.size());
    forAll(dJdb, cpi)
    {
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            sens[3*cpi + d] = dJdb[cpi].component(d);
        }
    }
    sensitivities_.reset(new scalarField(std::move(sens)));
}


const Foam::scalarField& Foam::adjointCurvature::getObjectiveSensitivities()
{
    if (!sensitivities_.valid())
    {
        computeObjectiveSensitivities();
    }
    return sensitivities_();
}


Foam::sensitivity& Foam::adjointCurvature::getSensitivityBase()
{
    FatalErrorInFunction
        << "The " << typeName << " adjoint solver " << solverName_
        << " has no sensitivity object: its derivatives are those of"
        << " getObjectiveSensitivities()" << exit(FatalError);
    return const_cast<sensitivity&>(NullObjectRef<sensitivity>());
}

// ************************************************************************* //
