/*---------------------------------------------------------------------------*\
    libcurvature: curvature of wall patches for OpenFOAM
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    Test-moveControlPoints

Description
    Finite-difference samples for tests/test_adjoint.py: moves one control
    point of the volumetric B-splines parameterisation (constant/
    dynamicMeshDict) at a time by +h and -h in one direction, moves the
    mesh the way v1912's volumetricBSplinesMotionSolver does (each box's
    computeNewPoints), and writes the moved points as time 1, 2, ...:
    for each control point of -cps, each direction of -directions, the +h
    then the -h sample.  Each sample starts from the original control
    points.  The constraint at each time is then computed by the
    patchCurvature utility.

Usage
    Test-moveControlPoints -cps '(49 85)' -directions '(0 1)' -h 1e-5

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "volBSplinesBase.H"
#include "pointIOField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote("Moved meshes of control point steps +-h, as times");
    argList::addOption("cps", "list", "global control point numbers");
    argList::addOption("directions", "list", "0 1 2 for x y z");
    argList::addOption("h", "scalar", "step of the control points");
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const labelList cps(args.getList<label>("cps"));
    const labelList directions(args.getList<label>("directions"));
    const scalar h = args.get<scalar>("h");

    volBSplinesBase& morpher =
        const_cast<volBSplinesBase&>(volBSplinesBase::New(mesh));
    PtrList<NURBS3DVolume>& boxes = morpher.boxesRef();

    List<vectorField> original(boxes.size());
    forAll(boxes, boxi)
    {
        original[boxi] = boxes[boxi].getControlPoints();
    }
    const pointField points0(mesh.points());
    const label nCPs = morpher.getTotalControlPointsNumber();

    label sample = 0;
    for (const label cp : cps)
    {
        for (const label d : directions)
        {
            for (const scalar sign : {1.0, -1.0})
            {
                vectorField movement(nCPs, Zero);
                movement[cp].component(d) = sign*h;

                pointField points(points0);
                label passed = 0;
                forAll(boxes, boxi)
                {
                    const label nb = original[boxi].size();
                    const vectorField boxMovement
                    (
                        SubList<vector>(movement, nb, passed)
                    );
                    points += boxes[boxi].computeNewPoints(boxMovement)
                      - points0;
                    boxes[boxi].setControlPoints(original[boxi]);
                    passed += nb;
                }

                ++sample;
                runTime.setTime(scalar(sample), sample);
                pointIOField
                (
                    IOobject
                    (
                        "points",
                        runTime.timeName(),
                        polyMesh::meshSubDir,
                        mesh,
                        IOobject::NO_READ,
                        IOobject::NO_WRITE,
                        false
                    ),
                    points
                ).write();
                Info<< "sample " << sample << " cp " << cp << " direction "
                    << d << " step " << sign*h << endl;
            }
        }
    }

    Info<< "End" << endl;
    return 0;
}

// ************************************************************************* //
