# SPDX-License-Identifier: GPL-3.0-or-later
"""The curvature constraint in a 3D shape optimisation: the snapped
motorBike of tutorials/motorBikeCurvature (Allrun.pre: v1912's adjoint
motorBike at surface level (3 4), decomposed in two), its walls inside the
volumetric B-spline box with the default estimator and aggregate and the
creases of motorBike.eMesh kept out, in a reduced form: two cycles of a
flow of a few iterations (the curvature does not depend on it), the
curvature as the objective and as a bounded constraint.

dC/db of the decomposed run against central differences of the constraint
under the parameterisation's own mesh movement (Test-moveControlPoints on
the reconstructed case, the patchCurvature utility on each moved mesh),
and the decomposed run against the serial one along both cycles.
"""

import os
import re
import shutil

import numpy as np
import pytest

from adjointcase import (adjoint_solver_entry, constraint_values,
                         read_derivatives, replace_block)
from foamcase import REPO_DIR, mpirun, run

TUTORIAL = os.path.join(REPO_DIR, "tutorials", "motorBikeCurvature")

#: The constrained walls and entries of the tutorial's objective
PATCHES = ('("motorBike_(windshield|fairing-inner-plate).*" '
           '"motorBike_frt-fairing%25")')
ENTRIES = f"""patches         {PATCHES};
                            features        (motorBike.eMesh);
                            excludeFeatures yes;"""

#: The two uses: the objective, and a constraint bounded by minRadius on
#: the mean (the tutorial's), with the L^3 mean over points instead
SOLVERS = {
    "curv": dict(isConstraint="false", entries=ENTRIES),
    "curvCons": dict(isConstraint="true", entries=ENTRIES + """
                            aggregate       pointMean;
                            biasCorrection  none;
                            minRadius       0.095;"""),
}

#: Step of the control points [m] and the agreement with the differences
#: on the dominant components: the sbend's (test_adjoint.py)
STEP = 1e-7
RTOL = 1e-5
DOMINANT = 0.1


@pytest.fixture(scope="module")
def motorbike(tmp_path_factory, env):
    root = str(tmp_path_factory.mktemp("adjoint3D"))
    parallel = os.path.join(root, "parallel")
    shutil.copytree(TUTORIAL, parallel)
    run(["./Allrun.pre", "3", "3"], parallel, env, timeout=900)
    path = os.path.join(parallel, "system", "optimisationDict")
    with open(path) as f:
        text = f.read()
    text = replace_block(text, "adjointSolvers", "".join(
        adjoint_solver_entry(name, **settings)
        for name, settings in SOLVERS.items()))
    with open(path, "w") as f:
        f.write(text)
    run(["foamDictionary", "-entry", "endTime", "-set", "2",
         "system/controlDict"], parallel, env)
    # No flow adjoint here (reconstructPar cannot read its conditions
    # without its solver)
    for processor in ("processor0", "processor1"):
        for field in ("UaadjS1", "paadjS1", "nuaTildaadjS1"):
            os.remove(os.path.join(parallel, processor, "0", field))

    # The serial case: the decomposed one reconstructed (binary points, so
    # the same coordinates), before either runs
    serial = os.path.join(root, "serial")
    os.makedirs(serial)
    for d in ("constant", "system", "processor0", "processor1"):
        shutil.copytree(os.path.join(parallel, d), os.path.join(serial, d))
    run(["reconstructParMesh", "-constant"], serial, env)
    run(["reconstructPar", "-withZero"], serial, env)
    for d in ("processor0", "processor1"):
        shutil.rmtree(os.path.join(serial, d))
    fd = os.path.join(root, "fd")
    shutil.copytree(serial, fd)

    _, outParallel = run(mpirun(2) + ["adjointOptimisationFoam",
                                      "-parallel"], parallel, env)
    run(["adjointOptimisationFoam"], serial, env)

    def derivatives(case):
        return {(name, cycle): read_derivatives(os.path.join(
            case, "optimisation", "adjointCurvatureDerivatives",
            f"{name}{cycle}")) for name in SOLVERS for cycle in (1, 2)}
    decomposed, undecomposed = derivatives(parallel), derivatives(serial)

    # Central differences of both constraints at the start, at the
    # dominant components of the decomposed run's first derivatives
    checked = {}
    for name in SOLVERS:
        dCdb = decomposed[(name, 1)]
        scale = np.abs(dCdb).max()
        order = np.argsort(-np.abs(dCdb).max(axis=1))
        checked[name] = [int(cp) for cp in order[:3]
                         if np.abs(dCdb[cp]).max() >= DOMINANT * scale]
    cps = sorted({cp for cps in checked.values() for cp in cps})
    run(["Test-moveControlPoints", "-cps", f"({' '.join(map(str, cps))})",
         "-directions", "(0 1 2)", "-h", repr(STEP)], fd, env)
    differences = {}
    utility = {}
    for name, aggregate in (("curv", "mean"), ("curvCons", "pointMean")):
        _, pc = run(["patchCurvature", "-patches", PATCHES,
                     "-features", "(motorBike.eMesh)", "-excludeFeatures",
                     "-aggregate", aggregate, "-noZero", "-noWriteFields"],
                    fd, env)
        values = constraint_values(pc)
        utility[name] = pc
        sample = 0
        result = {}
        for cp in cps:
            for d in (0, 1, 2):
                plus, minus = values[sample + 1], values[sample + 2]
                result[(cp, d)] = (plus - minus) / (2 * STEP)
                sample += 2
        differences[name] = result
    # The constraint of the designs of times 1 and 2 (the mesh of time 2
    # moved by the first update), at full precision
    C = {}
    for kind, case, prefix in (("parallel", parallel, mpirun(2)),
                               ("serial", serial, [])):
        _, pc = run(prefix + ["patchCurvature", "-patches", PATCHES,
                              "-features", "(motorBike.eMesh)",
                              "-excludeFeatures", "-noZero",
                              "-noWriteFields"]
                    + (["-parallel"] if prefix else []), case, env)
        C[kind] = constraint_values(pc)
    return dict(parallel=decomposed, serial=undecomposed,
                differences=differences, checked=checked, C=C,
                log=outParallel, utility=utility)


@pytest.mark.parametrize("name", list(SOLVERS))
def test_3D_sensitivities_match_finite_differences(motorbike, name):
    """dC/db of the decomposed run = central differences of the constraint
    under the B-splines' own mesh movement, in x, y and z (RTOL on the
    dominant components, as on the sbend)."""
    dCdb = motorbike["parallel"][(name, 1)]
    scale = np.abs(dCdb).max()
    assert scale > 0 and motorbike["checked"][name]
    compared = 0
    for cp in motorbike["checked"][name]:
        for d in (0, 1, 2):
            fd = motorbike["differences"][name][(cp, d)]
            if abs(fd) < DOMINANT * scale:
                continue
            assert dCdb[cp, d] == pytest.approx(fd, rel=RTOL), (
                f"{name} cp {cp} direction {d}")
            compared += 1
    assert compared >= 2


def test_3D_serial_equals_parallel(motorbike):
    """Along both cycles (the second design is the update of the first
    derivatives): the constraint values to 1e-12 relative and the
    derivatives to 1e-10 of the largest component."""
    C = motorbike["C"]
    assert sorted(C["parallel"]) == sorted(C["serial"]) == [1, 2]
    for time in (1, 2):
        assert C["parallel"][time] == pytest.approx(C["serial"][time],
                                                    rel=1e-12)
    for name in SOLVERS:
        for cycle in (1, 2):
            serial = motorbike["serial"][(name, cycle)]
            np.testing.assert_allclose(
                motorbike["parallel"][(name, cycle)], serial, rtol=0,
                atol=1e-10 * np.abs(serial).max())
    # The design moved: the second cycle's constraint is another
    assert C["parallel"][2] < C["parallel"][1]


def test_3D_features_and_bound_reported(motorbike):
    """The creases of motorBike.eMesh are out of the constraint and the
    physical bound is the one given (kappa_max = 1/0.095^2)."""
    log = motorbike["log"]
    included = re.search(r"curvConsCurvature: C = \S+, bound (\S+) .*?"
                         r"(\d+) points and (\d+) faces included", log)
    assert included, log[-3000:]
    assert float(included.group(1)) == pytest.approx(1 / 0.095**2,
                                                      rel=1e-5)
    out = re.search(r"constraint value = .*out: .*feature (\d+)",
                    motorbike["utility"]["curvCons"])
    assert out and int(out.group(1)) > 0


def test_tutorial_motorBikeCurvature_short(tmp_path, env):
    """tutorials/motorBikeCurvature/Allrun in a short form (3 cycles of 20
    iterations from a flow of 300, the runs drag, above and below): the
    bound above the start is not reached in three cycles and the run is the
    drag alone to 1e-12 (an inactive constraint changes nothing); the
    bound below is pushed towards (C falls); the table, the ratios of the
    changes to their predictions and the pictures are written; the
    objective counts the same included points in every cycle (the feature
    points of the start)."""
    case = os.path.join(str(tmp_path), "motorBikeCurvature")
    shutil.copytree(TUTORIAL, case)
    import subprocess
    proc = subprocess.run(["./Allrun", "3", "20", "300", "drag above below"],
                          cwd=case, env=env, capture_output=True, text=True,
                          timeout=1800)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    root = os.path.join(case, "bounds")
    rows = {}
    with open(os.path.join(root, "boundsComparison.txt")) as f:
        text = f.read()
    for line in text.splitlines():
        tokens = line.split()
        if len(tokens) == 7 and tokens[1].isdigit():
            rows.setdefault(tokens[0], []).append(tokens)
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
