# SPDX-License-Identifier: GPL-3.0-or-later
"""The curvature constraint inside adjointOptimisationFoam (v1912):
libcurvatureAdjoint's adjoint solver adjointCurvature and objective
curvature on the stock laminar sbend case (tutorials/sbendCurvature/
Allrun.pre builds it from the OpenFOAM tree).

The control-point derivatives the optimisation writes
(optimisation/adjointCurvatureDerivatives/<solver><time>) are compared with
central differences of the constraint under the same mesh movement: the
control points are moved by +-h (Test-moveControlPoints, which moves the
mesh as volumetricBSplinesMotionSolver does) and the constraint of each
moved mesh is computed by the patchCurvature utility.
"""

import os
import re
import shutil

import numpy as np
import pytest

from adjointcase import (adjoint_solver_entry, constraint_values,
                         read_derivatives, replace_block)
from foamcase import REPO_DIR, mpirun, run

TUTORIAL = os.path.join(REPO_DIR, "tutorials", "sbendCurvature")

#: Relative agreement of dJ/db with the differences, on the dominant
#: components (the issue's bound).  The differences in b are converged to
#: about 1e-8 at h = 1e-7 (h = 1e-6 gives the same digits); measured with
#: the analytic dC/dx: 3e-10 to 1.8e-8, serial and np 2 alike.
RTOL = 1e-5

#: Step of the control points [m] (points move by at most h)
STEP = 1e-7

#: Components at least this fraction of the largest are "dominant"
DOMINANT = 0.1

#: The two uses: an objective on both walls, a constraint with a bound on
#: one wall with other settings.  Same entries as the function object.
SOLVERS = {
    "curv": dict(isConstraint="false", patches="(lower upper)", p=3,
                 bound=0),
    "curvCons": dict(isConstraint="true", patches="(lower)", p=4,
                     bound=0.03),
}


def solver_entry(name, isConstraint, patches, p, bound):
    return adjoint_solver_entry(
        name, isConstraint,
        f"""patches         {patches};
                            scheme          SGAC;
                            p               {p};
                            aggregate       faces;
                            includeBoundary yes;
                            bound           {bound};""")


@pytest.fixture(scope="module")
def sbend(tmp_path_factory, env):
    """Serial and np 2 runs of one optimisation cycle with both solvers,
    and the finite differences of both constraints."""
    root = str(tmp_path_factory.mktemp("adjoint"))
    case = os.path.join(root, "sbend")
    shutil.copytree(TUTORIAL, case)
    # One cycle; the flow (3 iterations) does not enter the curvature
    run(["./Allrun.pre", "1", "3"], case, env)
    path = os.path.join(case, "system", "optimisationDict")
    with open(path) as f:
        text = f.read()
    text = replace_block(text, "adjointSolvers", "".join(
        solver_entry(name, **settings) for name, settings in SOLVERS.items()))
    with open(path, "w") as f:
        f.write(text)
    # No flow adjoint here (decomposePar cannot read their conditions alone)
    for field in ("Ua", "pa"):
        os.remove(os.path.join(case, "0", field))

    parallel = os.path.join(root, "sbendParallel")
    fd = os.path.join(root, "sbendFD")

    _, out = run(["adjointOptimisationFoam"], case, env)
    serial = {name: read_derivatives(os.path.join(
        case, "optimisation", "adjointCurvatureDerivatives", name + "1"))
        for name in SOLVERS}

    # The parametric coordinates of the mesh points (0/) are reused
    for target in (parallel, fd):
        os.makedirs(target)
        for d in ("0", "constant", "system"):
            shutil.copytree(os.path.join(case, d), os.path.join(target, d))

    with open(os.path.join(parallel, "system", "decomposeParDict"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; "
                "object decomposeParDict; }\nnumberOfSubdomains 2;\n"
                "method hierarchical;\nhierarchicalCoeffs { n (2 1 1); "
                "delta 0.001; order xyz; }\n")
    run(["decomposePar"], parallel, env)
    _, outParallel = run(mpirun(2) + ["adjointOptimisationFoam", "-parallel"],
                         parallel, env)
    decomposed = {name: read_derivatives(os.path.join(
        parallel, "optimisation", "adjointCurvatureDerivatives", name + "1"))
        for name in SOLVERS}

    # The dominant components of both solvers (x, y: z is confined)
    checked = {}
    for name, dJdb in serial.items():
        scale = np.abs(dJdb[:, :2]).max()
        order = np.argsort(-np.abs(dJdb[:, :2]).max(axis=1))
        checked[name] = [cp for cp in order[:3]
                         if np.abs(dJdb[cp, :2]).max() >= DOMINANT * scale]
    cps = sorted({int(cp) for cps in checked.values() for cp in cps})
    run(["Test-moveControlPoints", "-cps", f"({' '.join(map(str, cps))})",
         "-directions", "(0 1)", "-h", repr(STEP)], fd, env)

    differences = {}
    for name, settings in SOLVERS.items():
        # The solvers' aggregate, the thesis's, selected by name
        _, pc = run(["patchCurvature", "-patches", settings["patches"],
                     "-p", str(settings["p"]), "-aggregate", "faces",
                     "-noZero", "-noWriteFields"], fd, env)
        values = constraint_values(pc)
        sample = 0
        result = {}
        for cp in cps:
            for d in (0, 1):
                plus, minus = values[sample + 1], values[sample + 2]
                result[(cp, d)] = (plus - minus) / (2 * STEP)
                sample += 2
        differences[name] = result
    return dict(serial=serial, parallel=decomposed, differences=differences,
                checked=checked, log=out, logParallel=outParallel)


@pytest.mark.parametrize("name", list(SOLVERS))
@pytest.mark.parametrize("run_kind", ["serial", "parallel"])
def test_sensitivities_match_finite_differences(sbend, name, run_kind):
    """dJ/db of adjointCurvature = central differences of the constraint
    under the parameterisation's own mesh movement (RTOL on the dominant
    components)."""
    dJdb = sbend[run_kind][name]
    assert sbend["checked"][name]
    for cp in sbend["checked"][name]:
        for d in (0, 1):
            fd = sbend["differences"][name][(cp, d)]
            if abs(fd) < DOMINANT * np.abs(dJdb[:, :2]).max():
                continue
            assert dJdb[cp, d] == pytest.approx(fd, rel=RTOL), (
                f"{run_kind} {name} cp {cp} direction {d}")


def test_confined_directions_and_values(sbend):
    """z is confined in the stock dynamicMeshDict: its derivatives are 0;
    the objective and the constraint report f_p - bound to the optimiser."""
    for name in SOLVERS:
        assert np.all(sbend["serial"][name][:, 2] == 0)
        assert np.all(sbend["parallel"][name][:, 2] == 0)
    assert "Found 1 adjoint solvers acting as constraints" in sbend["log"]
    for log in (sbend["log"], sbend["logParallel"]):
        fp = {m.group(1): float(m.group(2)) for m in re.finditer(
            r"curvature objective (\w+): C = (\S+), bound", log)}
        assert fp["curvCons" + "Curvature"] > 0
        values = re.findall(r"curvCons" + r"Curvature : (\S+)", log)
        assert float(values[-1]) == pytest.approx(
            fp["curvConsCurvature"] - SOLVERS["curvCons"]["bound"],
            rel=1e-12)


def test_serial_equals_parallel(sbend):
    """np 2 gives the serial derivatives to 1e-10 (relative to the largest
    component), round-off of differently ordered sums."""
    for name in SOLVERS:
        np.testing.assert_allclose(
            sbend["parallel"][name], sbend["serial"][name], rtol=0,
            atol=1e-10 * np.abs(sbend["serial"][name]).max())


def test_bad_objective_in_adjointCurvature(tmp_path, env):
    """A flow objective in adjointCurvature (which solves no adjoint) stops
    with a message naming the type to use."""
    case = os.path.join(str(tmp_path), "sbend")
    shutil.copytree(TUTORIAL, case)
    run(["./Allrun.pre", "1", "1"], case, env)
    path = os.path.join(case, "system", "optimisationDict")
    with open(path) as f:
        text = f.read()
    text = text.replace("solver                 adjointSimple;",
                        "solver                 adjointCurvature;")
    with open(path, "w") as f:
        f.write(text)
    code, out = run(["adjointOptimisationFoam"], case, env, check=False)
    assert code != 0
    assert "objectives must be of type curvature, not PtLosses" in out


def test_tutorial_sbendCurvature(tmp_path, env):
    """tutorials/sbendCurvature in its short form (50 simpleFoam
    iterations, two optimisation cycles of 20 iterations): history, plot
    and pictures written, the constraint's value per cycle is f_p - bound
    of that cycle's walls."""
    case = os.path.join(str(tmp_path), "sbendCurvature")
    shutil.copytree(TUTORIAL, case)
    run(["./Allrun", "2", "20", "50"], case, env)
    history = np.loadtxt(os.path.join(case, "optimisationHistory.txt"),
                         ndmin=2)
    assert history.shape == (2, 3)
    # Each cycle's value is f_p - bound of that cycle's walls, which the
    # patchCurvature utility computes afterwards from the written meshes
    with open(os.path.join(case, "log.patchCurvature")) as f:
        values = constraint_values(f.read())
    with open(os.path.join(case, "system", "optimisationDict")) as f:
        bound = float(re.search(r"bound\s+(\S+);", f.read()).group(1))
    assert history[0, 2] == pytest.approx(values[0] - bound, rel=1e-10)
    assert history[1, 2] == pytest.approx(values[2] - bound, rel=1e-10)
    assert values[2] != values[0]       # the walls moved
    for picture in ("optimisationHistory.png", "totalCurvature_walls.png"):
        assert os.path.getsize(os.path.join(case, picture)) > 1000
    run(["./Allclean"], case, env)
    assert not os.path.exists(os.path.join(case, "optimisation"))


# ----------------------------------------------------------------------------
# Bounds given physically or relative to the start, and activeSetSQP
# ----------------------------------------------------------------------------

#: minRadius of the bounded constraint [m]: kappa_max = 1/r^2 = 2.78 1/m^2,
#: below the walls' largest face total curvature (3.72 1/m^2)
MIN_RADIUS = 0.6
#: relativeBound of the other
RELATIVE = 0.9

BOUND_SOLVERS = {
    "curv": ("false", "patches (lower upper); aggregate mean;"),
    "radius": ("true", "patches (lower upper); aggregate mean; "
               f"minRadius {MIN_RADIUS};"),
    "relative": ("true", "patches (lower upper); aggregate pointMean; "
                 f"relativeBound {RELATIVE};"),
}


def objective_history(case, name):
    """(cycle, J) rows of the objective file of solver name."""
    path = os.path.join(case, "optimisation", "objective", "0",
                        f"{name}Curvature{name}")
    return np.loadtxt(path, ndmin=2)


@pytest.fixture(scope="module")
def bounds(tmp_path_factory, env):
    """Two cycles (one update by activeSetSQP) with a curvature objective
    and two constraints, minRadius and relativeBound; then one more cycle
    continued from the last time."""
    root = str(tmp_path_factory.mktemp("bounds"))
    case = os.path.join(root, "sbend")
    shutil.copytree(TUTORIAL, case)
    run(["./Allrun.pre", "2", "3"], case, env)
    path = os.path.join(case, "system", "optimisationDict")
    with open(path) as f:
        text = f.read()
    text = replace_block(text, "adjointSolvers", "".join(
        adjoint_solver_entry(name, *settings)
        for name, settings in BOUND_SOLVERS.items()))
    text = re.sub(r"method\s+SQP;", "method  activeSetSQP;", text)
    with open(path, "w") as f:
        f.write(text)
    for field in ("Ua", "pa"):
        os.remove(os.path.join(case, "0", field))
    _, log = run(["adjointOptimisationFoam"], case, env)

    # The walls at time 0 by the utility: the mean, the largest face
    # value, the pointMean
    _, out = run(["patchCurvature", "-patches", "(lower upper)", "-time",
                  "0"], case, env)
    mean = constraint_values(out)[0]
    from foamcase import read_boundary, read_patch_field
    boundary = read_boundary(case)
    largest = max(read_patch_field(
        os.path.join(case, "0", "patchCurvature:totalCurvature"), patch,
        boundary[patch][0]).max() for patch in ("lower", "upper"))
    _, out = run(["patchCurvature", "-patches", "(lower upper)", "-time",
                  "0", "-aggregate", "pointMean", "-noWriteFields"], case,
                 env)
    pointMean = constraint_values(out)[0]

    # Continued: one more cycle from the last time
    control = os.path.join(case, "system", "controlDict")
    with open(control) as f:
        text = f.read()
    text = re.sub(r"startFrom\s+\w+;", "startFrom latestTime;", text)
    text = re.sub(r"endTime\s+\S+;", "endTime 3;", text)
    with open(control, "w") as f:
        f.write(text)
    _, continued = run(["adjointOptimisationFoam"], case, env)
    return dict(case=case, log=log, continued=continued, mean=mean,
                largest=largest, pointMean=pointMean)


def test_minRadius_bounds_the_largest_face(bounds):
    """minRadius r: J = C (1 - kappa_max/M) with kappa_max = 1/r^2, C the
    L^3 mean and M the largest face total curvature of the walls (both by
    the patchCurvature utility), to 1e-9: J <= 0 exactly where no face
    exceeds 1/r^2.  The log reports M."""
    kappa_max = 1 / MIN_RADIUS**2
    J = objective_history(bounds["case"], "radius")[0, 1]
    expected = bounds["mean"] * (1 - kappa_max / bounds["largest"])
    assert J == pytest.approx(expected, rel=1e-9)
    assert bounds["largest"] > kappa_max and J > 0
    logged = [float(m) for m in re.findall(
        r"radiusCurvature: C = \S+, max kappa_f = ([^,\s]+)",
        bounds["log"])]
    assert logged and logged[0] == pytest.approx(bounds["largest"],
                                                 rel=1e-12)


def test_relativeBound_and_its_restart(bounds):
    """relativeBound beta: J = C - beta C_0 with C_0 the value at the first
    evaluation (the pointMean at time 0), stored in <time>/uniform and read
    by the continued run, whose J is C - beta C_0 with the same C_0."""
    C0 = bounds["pointMean"]
    history = objective_history(bounds["case"], "relative")
    assert history[0, 1] == pytest.approx((1 - RELATIVE) * C0, rel=1e-9)
    stored = os.path.join(bounds["case"], "2", "uniform",
                          "curvatureBoundrelativeCurvature")
    with open(stored) as f:
        value = float(re.search(r"initialValue\s+(\S+);", f.read()).group(1))
    assert value == pytest.approx(C0, rel=1e-14)
    match = re.search(r"relativeBound of the initial value (\S+) \(read",
                      bounds["continued"])
    assert match and float(match.group(1)) == pytest.approx(C0, rel=1e-14)


def test_activeSetSQP_in_adjointOptimisationFoam(bounds):
    """v1912's optimisationManager selects activeSetSQP from optimisationDict
    (libs curvatureAdjoint), solves a subproblem per update with two
    constraints, multipliers >= 0, and continues from updateMethodDict."""
    for log in (bounds["log"], bounds["continued"]):
        assert "updateMethod type : activeSetSQP" in log
    multipliers = re.findall(r"activeSetSQP: multipliers \((\S+) (\S+)\)",
                             bounds["log"] + bounds["continued"])
    assert len(multipliers) == 2
    assert all(float(m) >= 0 for pair in multipliers for m in pair)
    assert os.path.isfile(os.path.join(bounds["case"], "2", "uniform",
                                       "updateMethodDict"))
    assert "Setting eta value" not in bounds["continued"]


@pytest.mark.parametrize("entries,message", [
    ("minRadius 0.1; bound 1;", "takes one bound"),
    ("minRadius -1;", "minRadius -1 must be a finite number > 0"),
    ("maxTotalCurvature 10; aggregate integral; biasCorrection none;",
     "is not a curvature"),
    ("minRadius 0.1; biasCorrection max;", "Unknown biasCorrection"),
    ("relativeBound 0.9; biasCorrection none;", "biasCorrection applies"),
    # unknown entries that are no misspelling of one were accepted
    ("minimumRadius 0.05;", "Unknown entry minimumRadius"),
    ("bound 0.032; excludeCreases yes;", "Unknown entry excludeCreases"),
    ("bound 0.032; writeVtk yes;", "Unknown entry writeVtk"),
])
def test_bad_bounds(tmp_path, env, entries, message):
    """Contradictory or invalid bounds, and entries no class reads, stop
    at construction."""
    code, out = run_edited(tmp_path, env, lambda text: text.replace(
        "bound           0.032;", entries))
    assert code != 0 and message in out, out[-2000:]


def run_edited(tmp_path, env, edit):
    """adjointOptimisationFoam on the tutorial with optimisationDict
    edited by edit(text)."""
    case = os.path.join(str(tmp_path), "sbend")
    shutil.copytree(TUTORIAL, case)
    run(["./Allrun.pre", "1", "1"], case, env)
    path = os.path.join(case, "system", "optimisationDict")
    with open(path) as f:
        text = f.read()
    with open(path, "w") as f:
        f.write(edit(text))
    return run(["adjointOptimisationFoam"], case, env, check=False)


def test_curvature_objective_in_a_flow_solver(tmp_path, env):
    """A curvature objective among the losses of the flow's adjointSimple
    solver was accepted: its J counted and its dJ/db stayed zero (a
    helper's run: the control points' derivatives equal those of the
    losses alone).  It stops, naming the solver it needs."""
    def edit(text):
        losses = text.index("                        losses")
        return text[:losses] + \
            "                        curv { type curvature; weight 1;" \
            " patches (lower upper); }\n" + text[losses:]
    code, out = run_edited(tmp_path, env, edit)
    text = " ".join(out.split())
    assert code != 0, out[-2000:]
    assert "curvature objective curv is in an adjoint solver of type" \
        " adjointSimple" in text, out[-2000:]
    assert "solver adjointCurvature;" in text


def bounds_report(path):
    """Per run of boundsComparison.txt: cycles, losses, max face total
    curvature, kappa_max."""
    result = {}
    with open(path) as f:
        for line in f:
            tokens = line.split()
            if len(tokens) == 6 and not line.startswith("#") and \
                    tokens[1].isdigit():
                run_ = result.setdefault(tokens[0], dict(
                    cycles=[], losses=[], largest=[], kappa_max=None))
                run_["cycles"].append(int(tokens[1]))
                run_["losses"].append(float(tokens[2]))
                run_["largest"].append(float(tokens[3]))
                if tokens[4] != "-":
                    run_["kappa_max"] = float(tokens[4])
    return result


def test_tutorial_bounds_short(tmp_path, env):
    """tutorials/sbendCurvature/Allrun.bounds in a short form (3 cycles of
    5 iterations from 20, the runs losses, above, below, aboveSQP): the
    bound above the start is never reached and the run is the losses
    alone to 1e-12 (an inactive constraint changes nothing, in
    adjointOptimisationFoam); the bound below is pushed towards (the
    largest face curvature falls); v1912's SQP, an equality, raises the
    curvature of the bound above towards it.  Table and plot written."""
    case = os.path.join(str(tmp_path), "sbendCurvature")
    shutil.copytree(TUTORIAL, case)
    import subprocess
    proc = subprocess.run(
        ["./Allrun.bounds", "3", "5", "20", "losses above below aboveSQP"],
        cwd=case, env=env, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    root = os.path.join(case, "bounds")
    report = bounds_report(os.path.join(root, "boundsComparison.txt"))
    assert sorted(report) == ["above", "aboveSQP", "below", "losses"]
    losses, above = report["losses"], report["above"]
    assert len(losses["cycles"]) == 3
    np.testing.assert_allclose(above["losses"], losses["losses"], rtol=1e-12)
    assert max(above["largest"]) < above["kappa_max"]
    below = report["below"]
    assert below["largest"][0] > below["kappa_max"]
    assert below["largest"][-1] < below["largest"][0]
    sqp = report["aboveSQP"]
    assert sqp["largest"][-1] > sqp["largest"][0]
    assert os.path.getsize(os.path.join(root, "boundsComparison.png")) > 1000
    run(["./Allclean"], case, env)
    assert not os.path.exists(root)


def test_refined_copy_keeps_the_curvature(tmp_path, env):
    """The refined copy of Allrun.bounds (refineMesh in x and y, the new
    wall points on splines through the old ones): a valid mesh, and the
    walls' largest face total curvature and L^3 mean within 1.5 % of the
    stock mesh's (measured 1.1 % and 0.6 %: the finer faces resolve the
    peak better); without the splines the polygon's corners would double
    the nodal curvature."""
    import sys
    sys.path.insert(0, TUTORIAL)
    import compareBounds
    case = os.path.join(str(tmp_path), "sbendCurvature")
    shutil.copytree(TUTORIAL, case)
    run(["./Allrun.pre", "1", "1"], case, env)
    original = os.path.join(str(tmp_path), "original")
    shutil.copytree(case, original)
    run(["refineMesh", "-all", "-overwrite"], case, env)
    run(["python3", os.path.join(case, "compareBounds.py"), "refine", case,
         original], case, env)
    _, check = run(["checkMesh"], case, env, check=False)
    assert "Zero or negative cell volume" not in check
    assert "incorrectly oriented" not in check
    values = {}
    for name, path in (("stock", original), ("refined", case)):
        _, out = run(["patchCurvature", "-patches", "(lower upper)",
                      "-time", "0"], path, env)
        walls = compareBounds.walls_at(path, "0")
        values[name] = (constraint_values(out)[0],
                        max(v.max() for _, v in walls.values()),
                        sum(len(v) for _, v in walls.values()))
    assert values["refined"][2] == 2 * values["stock"][2]
    for k in (0, 1):
        assert values["refined"][k] == pytest.approx(values["stock"][k],
                                                     rel=0.015)
