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
    return f"""
            {name}
            {{
                active          true;
                type            incompressible;
                solver          adjointCurvature;
                isConstraint    {isConstraint};
                objectives
                {{
                    type            incompressible;
                    objectiveNames
                    {{
                        {name}Curvature
                        {{
                            type            curvature;
                            weight          1;
                            patches         {patches};
                            scheme          SGAC;
                            p               {p};
                            aggregate       faces;
                            includeBoundary yes;
                            bound           {bound};
                        }}
                    }}
                }}
            }}"""


def replace_block(text, keyword, body):
    """text with the dictionary block 'keyword { ... }' replaced."""
    start = text.index(keyword)
    i = text.index("{", start)
    depth = 0
    for j in range(i, len(text)):
        depth += {"{": 1, "}": -1}.get(text[j], 0)
        if depth == 0:
            return text[:start] + keyword + "\n        {" + body + \
                "\n        }" + text[j + 1:]
    raise ValueError(f"unbalanced block {keyword}")


def read_derivatives(path):
    """(control point, dJ/db) rows of an adjointCurvatureDerivatives file."""
    rows = np.loadtxt(path, comments="#", ndmin=2)
    return rows[:, 1:]


def constraint_values(output):
    """Constraint value of each time of a patchCurvature utility log."""
    values = {}
    for block in re.split(r"\nTime = ", output)[1:]:
        time = int(float(block.split()[0]))
        match = re.search(r"constraint value = (\S+)", block)
        values[time] = float(match.group(1))
    return values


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
        _, pc = run(["patchCurvature", "-patches", settings["patches"],
                     "-p", str(settings["p"]), "-noZero",
                     "-noWriteFields"], fd, env)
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
            r"curvature objective (\w+): f_p = (\S+), bound", log)}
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
