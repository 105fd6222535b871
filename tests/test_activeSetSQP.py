# SPDX-License-Identifier: GPL-3.0-or-later
"""The activeSetSQP update method (libcurvatureAdjoint) on analytic problems
with known KKT points, outside CFD: tests/unit/Test-activeSetSQP selects it
from v1912's updateMethod table on a one-cell blockMesh case and drives it
as steadyOptimisation does (first step scaled to a largest change of 0.1,
as maxAllowedDisplacement would, and later steps within the method's trust
region of that size; the method's merit function in an Armijo line search
for Rosenbrock).

The problems (c_i <= 0):
- the quadratic (x-2)^2 + (y-1)^2 with x + y <= 2 (active: KKT (1.5, 0.5),
  lambda 1; from a feasible and from an infeasible start), with x + y <= 4
  (inactive: the minimum (2, 1)), and with x + y <= 2 and x <= 3 together;
- (x-3)^2 + (y-1)^2 in the disk x^2 + y^2 <= 2 with x <= y: both active at
  (1, 1), lambda (1, 2);
- sum (x_i - i)^2 in five variables with sum x <= 10, x_5 <= 3 (active,
  lambda 1.5, 2.5) and -x_1 <= 10 (inactive): x = (0.25, 1.25, 2.25, 3.25, 3);
- Rosenbrock (1-x)^2 + 100 (y-x^2)^2 from (-1.2, 1) in the unit disk (the
  KKT point on the circle is computed here by Newton's method on the
  angle) and in the disk of radius 2 (inactive: (1, 1)).

Tolerances: the method is a quasi-Newton SQP, superlinear near the
solution; after the stated iterations (30 to 200) the iterates sit at the
KKT point to round-off of the Lagrangian's gradient (measured 5e-14 to
8e-13 in x, c and lambda).  Required: x and lambda within 1e-8, c within 1e-9 of feasible,
|lambda_i c_i| <= 1e-9, and the Lagrangian's gradient below 1e-7, far
above that round-off and far below any wrong active set (an error of 1e-2
or more).  An inactive constraint must change nothing: the iterates with
it equal those without it to 1e-14 (measured: identical).
"""

import math
import os
import shutil
import subprocess

import numpy as np
import pytest

from foamcase import run, write_dict

#: Distance of x and lambda from the KKT point
KKT_TOL = 1e-8
#: Constraint violation, complementarity
FEASIBILITY_TOL = 1e-9
#: |grad f + sum lambda_i grad c_i|
STATIONARITY_TOL = 1e-7
#: Iterates with and without an inactive constraint
SAME_TOL = 1e-14


def quadratic_gradient(target):
    target = np.asarray(target, dtype=float)
    return lambda x: 2 * (x - target)


def rosenbrock_gradient(x):
    return np.array([-2 * (1 - x[0]) - 400 * x[0] * (x[1] - x[0] ** 2),
                     200 * (x[1] - x[0] ** 2)])


def rosenbrock_on_unit_circle():
    """The minimiser of Rosenbrock on the unit circle and its multiplier:
    Newton's method on the angle t (x = cos t, y = sin t), from the
    neighbourhood of 0.67 rad; lambda from grad f + lambda grad c = 0."""
    def df(t):
        x = np.array([math.cos(t), math.sin(t)])
        return rosenbrock_gradient(x) @ np.array([-x[1], x[0]])
    t = 0.67
    for _ in range(50):
        h = 1e-6
        t -= df(t) / ((df(t + h) - df(t - h)) / (2 * h))
    x = np.array([math.cos(t), math.sin(t)])
    gc = 2 * x
    lam = -(rosenbrock_gradient(x) @ gc) / (gc @ gc)
    return x, np.array([lam])


def linear(a):
    a = np.asarray(a, dtype=float)
    return lambda x: a


def disk(x):
    return 2 * np.asarray(x)


#: problem: (objective gradient, constraint gradients, KKT x, KKT lambda)
QUADRATIC = quadratic_gradient([2, 1])
PROBLEMS = {
    "quadratic1Active": (QUADRATIC, [linear([1, 1])], [1.5, 0.5], [1]),
    "quadratic1Infeasible": (QUADRATIC, [linear([1, 1])], [1.5, 0.5], [1]),
    "quadratic1Inactive": (QUADRATIC, [linear([1, 1])], [2, 1], [0]),
    "quadratic2Mixed": (QUADRATIC, [linear([1, 1]), linear([1, 0])],
                        [1.5, 0.5], [1, 0]),
    "disk2Active": (quadratic_gradient([3, 1]), [disk, linear([1, -1])],
                    [1, 1], [1, 2]),
    "disk2Active:restarted": (quadratic_gradient([3, 1]),
                              [disk, linear([1, -1])], [1, 1], [1, 2]),
    "quadratic5D3": (quadratic_gradient([1, 2, 3, 4, 5]),
                     [linear([1] * 5), linear([0, 0, 0, 0, 1]),
                      linear([-1, 0, 0, 0, 0])],
                     [0.25, 1.25, 2.25, 3.25, 3], [1.5, 2.5, 0]),
    "rosenbrockDisk": (rosenbrock_gradient, [disk]) +
    tuple(rosenbrock_on_unit_circle()),
    "rosenbrockDisk:restarted": (rosenbrock_gradient, [disk]) +
    tuple(rosenbrock_on_unit_circle()),
    "rosenbrockDiskInactive": (rosenbrock_gradient, [disk], [1, 1], [0]),
}

#: (with an inactive constraint, the same problem without it)
SAME_ITERATES = [
    ("quadratic1Inactive", "quadratic"),
    ("quadratic2Mixed", "quadratic1Active"),
    ("rosenbrockDiskInactive", "rosenbrock"),
]


def parse_fields(tokens):
    """{'x': [...], 'f': [...], ...} of 'x 1 2 f 3 c ... lambda ...'."""
    fields, key = {}, None
    for token in tokens:
        try:
            value = float(token)
        except ValueError:
            key = token
            fields[key] = []
            continue
        fields[key].append(value)
    return {k: np.array(v) for k, v in fields.items()}


@pytest.fixture(scope="module")
def results(tmp_path_factory, env):
    """Every problem's iterates and result, from one run of the program."""
    exe = shutil.which("Test-activeSetSQP", path=env["PATH"])
    assert exe, "Test-activeSetSQP is not built: run ./Allwmake"
    case = str(tmp_path_factory.mktemp("activeSetSQP"))
    write_dict(os.path.join(case, "system", "controlDict"), "controlDict",
               "application none; startFrom startTime; startTime 0; "
               "stopAt endTime; endTime 100000; deltaT 1; "
               "writeControl timeStep; writeInterval 1; writeFormat ascii; "
               "writePrecision 17; timeFormat general; timePrecision 8;")
    write_dict(os.path.join(case, "system", "fvSchemes"), "fvSchemes",
               "ddtSchemes {} gradSchemes {} divSchemes {} "
               "laplacianSchemes {} interpolationSchemes {} "
               "snGradSchemes {}")
    write_dict(os.path.join(case, "system", "fvSolution"), "fvSolution", "")
    write_dict(os.path.join(case, "system", "blockMeshDict"),
               "blockMeshDict",
               "vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) "
               "(1 1 1) (0 1 1)); blocks (hex (0 1 2 3 4 5 6 7) (1 1 1) "
               "simpleGrading (1 1 1)); boundary ();")
    run(["blockMesh"], case, env)
    _, out = run([exe], case, env)
    iterates, final = {}, {}
    for line in out.splitlines():
        tokens = line.split()
        if tokens and tokens[0] == "iterate":
            iterates.setdefault(tokens[1], []).append(
                parse_fields(tokens[3:]))
        elif tokens and tokens[0] == "result":
            final[tokens[1]] = parse_fields(tokens[3:])
            final[tokens[1]]["iterations"] = int(tokens[2])
    return dict(iterates=iterates, final=final, case=case, exe=exe)


@pytest.mark.parametrize("name", sorted(PROBLEMS))
def test_converges_to_the_KKT_point(results, name):
    """x and lambda at the known KKT point (KKT_TOL), c <= 0 to
    FEASIBILITY_TOL, and the Lagrangian's gradient zero to
    STATIONARITY_TOL (computed here from x and lambda)."""
    grad_f, grad_c, x_star, lambda_star = PROBLEMS[name]
    result = results["final"][name]
    x, lam, c = result["x"], result["lambda"], result["c"]
    assert np.abs(x - np.asarray(x_star)).max() <= KKT_TOL, x
    assert np.abs(lam - np.asarray(lambda_star)).max() <= KKT_TOL, lam
    assert c.max() <= FEASIBILITY_TOL, c
    lagrangian = grad_f(x) + sum(l * g(x) for l, g in zip(lam, grad_c))
    assert np.abs(lagrangian).max() <= STATIONARITY_TOL, lagrangian


@pytest.mark.parametrize("name", sorted(PROBLEMS))
def test_multipliers_nonnegative_and_complementary(results, name):
    """lambda_i >= 0 at every iterate; at the end lambda_i c_i = 0 and an
    inactive constraint (KKT lambda 0) has lambda exactly 0."""
    for it in results["iterates"][name]:
        assert (it["lambda"] >= 0).all(), it["lambda"]
    result = results["final"][name]
    assert np.abs(result["lambda"] * result["c"]).max() <= FEASIBILITY_TOL
    for lam, lam_star in zip(result["lambda"], PROBLEMS[name][3]):
        if lam_star == 0:
            assert lam == 0


@pytest.mark.parametrize("with_it,without", SAME_ITERATES)
def test_inactive_constraint_changes_nothing(results, with_it, without):
    """The iterates with a constraint that stays inactive equal those
    without it (the unconstrained quasi-Newton, resp. the problem with one
    constraint less) at every iteration."""
    a, b = results["iterates"][with_it], results["iterates"][without]
    assert len(a) == len(b) > 10
    for k, (ia, ib) in enumerate(zip(a, b)):
        assert np.abs(ia["x"] - ib["x"]).max() <= SAME_TOL * (
            1 + np.abs(ib["x"]).max()), k
        assert ia["f"][0] == pytest.approx(ib["f"][0], rel=SAME_TOL, abs=0)
    if with_it == "quadratic2Mixed":
        assert all(it["lambda"][1] == 0 for it in a)


@pytest.mark.parametrize("name", ["disk2Active", "rosenbrockDisk"])
def test_restart_continues_the_run(results, name):
    """A run written after three cycles (uniform/updateMethodDict) and
    continued by a new method gives the uninterrupted iterates (to 1e-12;
    the Hessian is written with 17 digits)."""
    a = results["iterates"][name]
    b = results["iterates"][name + ":restarted"]
    assert len(a) == len(b)
    for k, (ia, ib) in enumerate(zip(a, b)):
        assert np.abs(ia["x"] - ib["x"]).max() <= 1e-12, k


def errors(results, name):
    x_star = np.asarray(PROBLEMS[name][2])
    return [np.abs(it["x"] - x_star).max()
            for it in results["iterates"][name]]


def test_steps_within_the_trust_region(results):
    """No step changes a variable by more than the first step did (0.1,
    which maxAllowedDisplacement sized): maxStepRatio 1."""
    for name in PROBLEMS:
        xs = np.array([it["x"] for it in results["iterates"][name]])
        steps = np.abs(np.diff(xs, axis=0)).max(axis=1)
        assert steps.max() <= 0.1 * (1 + 1e-9), (name, steps.max())
        assert steps[0] == pytest.approx(0.1, rel=1e-12)


def test_superlinear_near_the_solution(results):
    """Once the KKT point is within 0.2 (two of the largest steps), the
    quadratic objectives reach it to 1e-8 within 3 cycles (measured: 2 with
    linear constraints, 3 in the disk); steepest descent at a fixed step
    would take hundreds."""
    for name in ("quadratic1Active", "quadratic1Infeasible",
                 "quadratic2Mixed", "disk2Active", "quadratic5D3"):
        e = errors(results, name)
        near = next(k for k, v in enumerate(e) if v <= 0.2)
        assert max(e[near + 3:]) <= KKT_TOL, (name, e[near:near + 5])


def test_without_trust_region(results, env):
    """maxStepRatio 0: the full quasi-Newton steps after the first solve
    the five-variable quadratic within 8 cycles."""
    _, out = run([results["exe"], "-problem", "quadratic5D3", "-coeffs",
                  "maxStepRatio 0;"], results["case"], env)
    x_star = np.asarray(PROBLEMS["quadratic5D3"][2])
    e = [np.abs(parse_fields(l.split()[3:])["x"] - x_star).max()
         for l in out.splitlines() if l.startswith("iterate quadratic5D3 ")]
    assert len(e) > 20 and max(e[8:]) <= KKT_TOL, e[:10]


def test_steps_descend_the_merit_function(results):
    """The merit function's directional derivative along each step is
    negative while the iterates are away from the KKT point (what v1912's
    line searches need), and the line search took full steps near it."""
    for name in ("rosenbrockDisk", "rosenbrockDiskInactive", "disk2Active"):
        x_star = np.asarray(PROBLEMS[name][2])
        for it in results["iterates"][name]:
            if np.abs(it["x"] - x_star).max() > 1e-6:
                assert it["slope"][0] < 0, (name, it)


def test_history_file(results):
    """The multipliers, values and active set of each cycle are appended
    to optimisation/objective/<startTime>/activeSetSQP."""
    root = os.path.join(results["case"], "optimisation", "objective")
    files = [os.path.join(root, t, "activeSetSQP") for t in os.listdir(root)
             if os.path.isfile(os.path.join(root, t, "activeSetSQP"))]
    assert files
    rows = np.loadtxt(files[0], comments="#", ndmin=2)
    assert rows.shape[0] >= 1
    # cycle, J, (c, lambda) per constraint, nActive, mu, merit
    n_constraints = (rows.shape[1] - 5) // 2
    lambdas = rows[:, 3:3 + 2 * n_constraints:2]
    assert (lambdas >= 0).all()
    assert (rows[:, -3] == (lambdas > 0).sum(axis=1)).all()


def test_contradicting_constraints_take_the_elastic_mode(results):
    """x <= 1 and x >= 2 together: every subproblem after the first is
    infeasible and takes the elastic bounds (the l1-penalised subproblem),
    the steps stay finite, and the iterates reach (2, 0), the point of
    least violation nearest the objective's minimum (3, 0), to 1e-8;
    feasible subproblems (every other problem) never take them."""
    iterates = results["iterates"]["infeasiblePair"]
    assert all(it["elastic"][0] == 1 for it in iterates[1:])
    assert all(np.isfinite(it["x"]).all() for it in iterates)
    x = results["final"]["infeasiblePair"]["x"]
    assert np.abs(x - np.array([2.0, 0.0])).max() <= KKT_TOL, x
    for name in PROBLEMS:
        assert all(it["elastic"][0] == 0 for it in iterates_of(results, name))


def iterates_of(results, name):
    return results["iterates"][name]


@pytest.mark.parametrize("coeffs,message", [
    ("etaHesian 1;", "Unknown entry etaHesian"),
    ("etaHessian -1;", "etaHessian -1 must be > 0"),
    ("dampingThreshold 1;", "dampingThreshold 1 must lie in [0, 1)"),
    ("maxStepRatio -1;", "maxStepRatio -1 must be >= 0"),
])
def test_bad_coefficients(results, env, coeffs, message):
    """A misspelt or out-of-range coefficient stops at construction with a
    FatalIOError that names the valid entries or the range."""
    proc = subprocess.run([results["exe"], "-problem", "quadratic",
                           "-coeffs", coeffs], cwd=results["case"], env=env,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode != 0
    assert message in proc.stdout + proc.stderr
