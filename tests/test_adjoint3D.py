# SPDX-License-Identifier: GPL-3.0-or-later
"""The curvature constraint in a 3D shape optimisation, in a reduced form:
two cycles of a flow of a few iterations (the curvature does not depend on
it), the curvature as the objective and as a bounded constraint, on
- the snapped motorBike of tutorials/motorBikeCurvature (Allrun.pre:
  v1912's adjoint motorBike at surface level (3 4), decomposed in two),
  its walls inside the volumetric B-spline box with the default estimator
  and aggregate and the creases of motorBike.eMesh kept out;
- the 90-degree bend of tutorials/bendCurvature (blockMesh quads,
  decomposed in two across the bend), all its walls with the creases of
  the 30-degree test kept out and the largest face bounded (minRadius with
  the default biasCorrection maxRatio).

dC/db of the decomposed run against central differences of the constraint
under the parameterisation's own mesh movement (Test-moveControlPoints on
the reconstructed case, the patchCurvature utility on each moved mesh:
adjointcase.derivative_study), and the decomposed run against the serial
one along both cycles.  The tutorials' Allrun in a short form.
"""

import os
import re
import shutil

import numpy as np
import pytest

from adjointcase import derivative_study
from foamcase import REPO_DIR, run

TUTORIAL = os.path.join(REPO_DIR, "tutorials", "motorBikeCurvature")
BEND = os.path.join(REPO_DIR, "tutorials", "bendCurvature")

#: The constrained walls and entries of the tutorial's objective
PATCHES = ('("motorBike_(windshield|fairing-inner-plate).*" '
           '"motorBike_frt-fairing%25")')
ENTRIES = f"""patches         {PATCHES};
                            features        (motorBike.eMesh);
                            excludeFeatures yes;"""
BEND_PATCHES = "(innerWall outerWall sideWalls)"
BEND_ENTRIES = f"""patches         {BEND_PATCHES};
                            excludeFeatures yes;"""

#: Per case: its tutorial and the arguments of its Allrun.pre, the flow
#: adjoint's fields, the patchCurvature options of its walls, and the two
#: uses with the aggregate their differences take: the objective, and a
#: constraint bounded by minRadius (the motorBike's on the mean, with the
#: L^3 mean over points instead; the bend's on the largest face, active
#: at the start: 1/0.1^2 = 100 against 102.8)
CASES = {
    "motorBike": dict(
        tutorial=TUTORIAL, pre=["3", "3"],
        flow_fields=("UaadjS1", "paadjS1", "nuaTildaadjS1"),
        patch_options=["-patches", PATCHES, "-features", "(motorBike.eMesh)",
                       "-excludeFeatures"],
        solvers={
            "curv": dict(isConstraint="false", entries=ENTRIES),
            "curvCons": dict(isConstraint="true", entries=ENTRIES + """
                            aggregate       pointMean;
                            biasCorrection  none;
                            minRadius       0.095;"""),
        },
        aggregates={"curv": "mean", "curvCons": "pointMean"},
        kappa_max=1 / 0.095**2),
    "bend": dict(
        tutorial=BEND, pre=["3"], flow_fields=("Ua", "pa"),
        patch_options=["-patches", BEND_PATCHES, "-excludeFeatures"],
        solvers={
            "curv": dict(isConstraint="false", entries=BEND_ENTRIES),
            "curvCons": dict(isConstraint="true", entries=BEND_ENTRIES + """
                            minRadius       0.1;"""),
        },
        aggregates={"curv": "mean", "curvCons": "mean"},
        kappa_max=1 / 0.1**2),
}
SOLVERS = ("curv", "curvCons")

#: Step of the control points [m] and the agreement with the differences
#: on the dominant components: the sbend's (test_adjoint.py)
STEP = 1e-7
RTOL = 1e-5
DOMINANT = 0.1


@pytest.fixture(scope="module", params=list(CASES))
def study(request, tmp_path_factory, env):
    case = CASES[request.param]
    root = str(tmp_path_factory.mktemp("adjoint3D" + request.param))
    parallel = os.path.join(root, "parallel")
    shutil.copytree(case["tutorial"], parallel)
    run(["./Allrun.pre", *case["pre"]], parallel, env, timeout=900)
    result = derivative_study(root, parallel, env, case["solvers"],
                              case["patch_options"], case["aggregates"],
                              case["flow_fields"], STEP, DOMINANT)
    result["case"] = case
    return result


@pytest.mark.parametrize("name", list(SOLVERS))
def test_3D_sensitivities_match_finite_differences(study, name):
    """dC/db of the decomposed run = central differences of the constraint
    under the B-splines' own mesh movement, in x, y and z (RTOL on the
    dominant components, as on the sbend)."""
    dCdb = study["parallel"][(name, 1)]
    scale = np.abs(dCdb).max()
    assert scale > 0 and study["checked"][name]
    compared = 0
    for cp in study["checked"][name]:
        for d in (0, 1, 2):
            fd = study["differences"][name][(cp, d)]
            if abs(fd) < DOMINANT * scale:
                continue
            assert dCdb[cp, d] == pytest.approx(fd, rel=RTOL), (
                f"{name} cp {cp} direction {d}")
            compared += 1
    assert compared >= 2


def test_3D_serial_equals_parallel(study):
    """Along both cycles (the second design is the update of the first
    derivatives): the constraint values to 1e-12 relative and the
    derivatives to 1e-10 of the largest component."""
    C = study["C"]
    assert sorted(C["parallel"]) == sorted(C["serial"]) == [1, 2]
    for time in (1, 2):
        assert C["parallel"][time] == pytest.approx(C["serial"][time],
                                                    rel=1e-12)
    for name in SOLVERS:
        for cycle in (1, 2):
            serial = study["serial"][(name, cycle)]
            np.testing.assert_allclose(
                study["parallel"][(name, cycle)], serial, rtol=0,
                atol=1e-10 * np.abs(serial).max())
    # The design moved: the second cycle's constraint is another
    assert C["parallel"][2] < C["parallel"][1]


def test_3D_features_and_bound_reported(study):
    """The creases (of motorBike.eMesh; of the 30-degree test on the bend)
    are out of the constraint and the physical bound is the one given
    (kappa_max = 1/minRadius^2)."""
    log = study["log"]
    included = re.search(r"curvConsCurvature: C = \S+, max kappa_f = \S+, "
                         r"kappa_max = (\S+), bound \S+, (\d+) points and "
                         r"(\d+) faces included", log)
    assert included, log[-3000:]
    assert float(included.group(1)) == pytest.approx(
        study["case"]["kappa_max"], rel=1e-5)
    out = re.search(r"constraint value = .*out: .*feature (\d+)",
                    study["utility"]["curvCons"])
    assert out and int(out.group(1)) > 0


def short_allrun(tutorial, tmp_path, env, *args):
    """The tutorial's Allrun with these arguments in a copy: the text of
    its bounds/boundsComparison.txt, its rows (run cycle and five values)
    per run, and the bounds folder."""
    case = os.path.join(str(tmp_path), os.path.basename(tutorial))
    shutil.copytree(tutorial, case)
    import subprocess
    proc = subprocess.run(["./Allrun", *args], cwd=case, env=env,
                          capture_output=True, text=True, timeout=1800)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    root = os.path.join(case, "bounds")
    rows = {}
    with open(os.path.join(root, "boundsComparison.txt")) as f:
        text = f.read()
    for line in text.splitlines():
        tokens = line.split()
        if len(tokens) == 7 and tokens[1].isdigit():
            rows.setdefault(tokens[0], []).append(tokens)
    return text, rows, root


def test_tutorial_motorBikeCurvature_short(tmp_path, env):
    """tutorials/motorBikeCurvature/Allrun in a short form (3 cycles of 20
    iterations from a flow of 300, the runs drag, above and below): the
    bound above the start is not reached in three cycles and the run is the
    drag alone to 1e-12 (an inactive constraint changes nothing); the
    bound below is pushed towards (C falls); the table, the ratios of the
    changes to their predictions and the pictures are written; the
    objective counts the same included points in every cycle (the feature
    points of the start)."""
    text, rows, root = short_allrun(TUTORIAL, tmp_path, env, "3", "20",
                                    "300", "drag above below")
    assert sorted(rows) == ["above", "below", "drag"]
    drag = [float(t[2]) for t in rows["drag"]]
    above = [float(t[2]) for t in rows["above"]]
    np.testing.assert_allclose(above, drag, rtol=1e-12)
    C = [float(t[3]) for t in rows["above"]]
    assert max(C) < float(rows["above"][0][4])
    below = [float(t[3]) for t in rows["below"]]
    assert below[0] > float(rows["below"][0][4]) and below[-1] < below[0]
    assert re.search(r"below: change of C / predicted per step \S+", text)
    for picture in ("boundsComparison.png", "totalCurvature_below.png"):
        assert os.path.getsize(os.path.join(root, picture)) > 1000
    # The feature points of the start in every cycle: the same points and
    # faces enter the constraint however the wall moved
    for name in ("drag", "above", "below"):
        with open(os.path.join(root, name,
                               "log.adjointOptimisationFoam")) as f:
            counts = re.findall(r"curvature objective curvature: C = .*, "
                                r"(\d+) points and (\d+) faces included "
                                r"\(value", f.read())
        assert len(counts) == 3 and len(set(counts)) == 1, counts


def test_tutorial_bendCurvature_short(tmp_path, env):
    """tutorials/bendCurvature/Allrun in a short form (3 cycles, the runs
    losses and bounded): the bound (the largest face at most 1/0.085^2 =
    138.4 against the start's 102.8) is not reached in three cycles, and
    the bounded run is the losses alone to 1e-12 (an inactive constraint
    changes nothing); the losses fall and the largest face rises (the
    inner wall's bend tightens where it meets the outlet leg); the table,
    the ratios of the changes to their predictions and the picture are
    written."""
    text, rows, root = short_allrun(BEND, tmp_path, env, "3", "300",
                                    "losses bounded")
    assert sorted(rows) == ["bounded", "losses"]
    losses = [float(t[2]) for t in rows["losses"]]
    bounded = [float(t[2]) for t in rows["bounded"]]
    np.testing.assert_allclose(bounded, losses, rtol=1e-12)
    assert len(losses) == 3 and losses[-1] < losses[0]
    largest = [float(t[3]) for t in rows["bounded"]]
    # The start's largest face: the inner wall, a cylinder of radius 0.1
    # (exactly 100), within 5 % where the bend's 18 facets meet the leg
    assert 100 <= largest[0] < 105
    assert largest[0] < largest[-1] < float(rows["bounded"][0][4])
    assert re.search(r"bounded: change of C / predicted per step \S+", text)
    for picture in ("boundsComparison.png", "bendWalls.png"):
        assert os.path.getsize(os.path.join(root, picture)) > 1000


def included_counts(log):
    """(C, included points, included faces) of each evaluation of the
    curvature objective with the sensitivities, in a log."""
    return re.findall(r"Curvature: C = (\S+), .*?(\d+) points and (\d+) "
                      r"faces included \(value", log)


def test_continued_run_keeps_the_first_features(tmp_path, env):
    """The first design's feature points are stored per processor in
    <time>/uniform/curvatureFeatures<name> and a continued run keeps them.
    The bend with featureAngle 4.5 degrees: its arcs' facets turn by 5
    degrees, so the 30-degree creases and the arcs' points are features,
    and as the wall moves some arc points leave or enter.  Three cycles
    in one run, against two and a continued third, which evaluates the
    second design again first: its C and included counts are the
    uninterrupted run's, and so are the third design's (to 1e-9: the
    points and control points of the time directory; the box's control
    points come from constant/controlPoints, fromFile, as Allrun.pre sets);
    continued without the stored file (the features found on the second
    design: 1952 points and 2108 faces entered instead of 1870 and 2016,
    C 16.96 instead of 0.8027 when this test was written) they are not,
    so the file is what keeps them."""
    case = os.path.join(str(tmp_path), "bend")
    shutil.copytree(BEND, case)
    run(["./Allrun.pre", "3"], case, env, timeout=900)
    from adjointcase import adjoint_solver_entry, replace_block
    path = os.path.join(case, "system", "optimisationDict")
    with open(path) as f:
        text = f.read()
    text = replace_block(text, "adjointSolvers", adjoint_solver_entry(
        "curv", "false", BEND_ENTRIES + """
                            featureAngle    4.5;"""))
    with open(path, "w") as f:
        f.write(text)
    for d in ("processor0", "processor1"):
        shutil.rmtree(os.path.join(case, d))
    for field in ("Ua", "pa"):
        os.remove(os.path.join(case, "0", field))
    whole = os.path.join(str(tmp_path), "whole")
    shutil.copytree(case, whole)

    def cycles(directory, end):
        run(["foamDictionary", "-entry", "endTime", "-set", str(end),
             "system/controlDict"], directory, env)
        return run(["adjointOptimisationFoam"], directory, env)[1]

    in_one = included_counts(cycles(whole, 3))
    first_two = included_counts(cycles(case, 2))
    assert len(in_one) == 3 and in_one[:2] == first_two
    stored = os.path.join(case, "2", "uniform",
                          "curvatureFeaturescurvCurvature")
    assert os.path.isfile(stored)
    again = os.path.join(str(tmp_path), "again")
    shutil.copytree(case, again)
    os.remove(os.path.join(again, "2", "uniform",
                           "curvatureFeaturescurvCurvature"))

    continued = cycles(case, 3)
    assert "the feature points of the first design" in continued
    evaluations = included_counts(continued)
    assert len(evaluations) == 2
    for (C, *counts), expected in zip(evaluations, in_one[1:]):
        assert counts == list(expected[1:])
        assert float(C) == pytest.approx(float(expected[0]), rel=1e-9)
    (C, *counts), = included_counts(cycles(again, 3))[:1]
    assert counts != list(in_one[1][1:])
