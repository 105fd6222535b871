# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared fixtures for the surfaceCurvature test suite.

The suite runs the utility as a user would.  It sources nothing itself: run
it from a shell where ``source etc/bashrc`` was done and ``./Allwmake`` built
the project, e.g.

    cd /work/main && source etc/bashrc && python3 -m pytest -q tests

If ``surfaceCurvature`` is not on PATH every test that needs it fails (it is
never skipped) with a message that says what to do.
"""

import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np
import pytest

TESTS_DIR = os.path.dirname(os.path.abspath(__file__))
MESH_DIR = os.path.join(TESTS_DIR, "meshes")
if TESTS_DIR not in sys.path:
    sys.path.insert(0, TESTS_DIR)

import surfaces  # noqa: E402  (needs TESTS_DIR on sys.path)

SCHEMES = ("barycentric", "voronoi", "correctedVoronoi", "GAC", "SGAC")
#: Schemes that are not the thesis's (its schemes stay as written)
NEW_SCHEMES = ("consistentGAC",)
CSV_COLUMNS = ("x", "y", "z", "H", "K", "k1", "k2", "totalCurvature")

#: Seconds one run of the utility may take before the test fails.
#: curvatureFlags obtuse and stretched: what the mesh is like at a point,
#: not how its value was made (tests/test_face_shapes.py)
FACE_SHAPE_FLAGS = (1 << 14) | (1 << 15)
TIMEOUT = 120


class UtilityMissing(RuntimeError):
    """surfaceCurvature is not on PATH."""


def utility_path():
    """Absolute path of surfaceCurvature, or raise UtilityMissing."""
    exe = shutil.which("surfaceCurvature")
    if exe is None:
        raise UtilityMissing(
            "surfaceCurvature is not on PATH: run the tests as "
            "'source etc/bashrc && ./Allwmake && python3 -m pytest -q tests' "
            "from the repository root")
    return exe


def read_csv(path):
    """Read a surfaceCurvature csv into a dict of float arrays by column."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, k] for k, name in enumerate(header)}


def run_surface_curvature(surface_path, *options, csv=True, cwd=None):
    """Run surfaceCurvature on a surface file.

    Returns (returncode, stdout + stderr, csv) where csv is a dict of numpy
    arrays keyed by the csv header (x, y, z, H, K, k1, k2, totalCurvature),
    one entry per point in file order, or None if no csv was written (for
    example on a failed run).  With csv=False no -csv option is passed.
    The csv goes to a private temporary directory (never next to the
    surface, which may be a committed mesh), which is also the working
    directory unless `cwd` is given.
    """
    exe = utility_path()
    surface_path = os.path.abspath(os.fspath(surface_path))
    with tempfile.TemporaryDirectory(prefix="surfaceCurvature.") as work:
        args = [exe, surface_path] + [str(o) for o in options]
        csv_path = os.path.join(work, "curvature.csv") if csv else None
        if csv_path:
            args += ["-csv", csv_path]
        cwd = os.path.abspath(cwd or work)
        env = dict(os.environ, PWD=cwd)   # else OpenFOAM warns "PWD is not cwd"
        proc = subprocess.run(args, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True,
                              errors="replace", timeout=TIMEOUT, cwd=cwd,
                              env=env)
        table = None
        if csv_path and os.path.exists(csv_path) and proc.returncode == 0:
            table = read_csv(csv_path)
    return proc.returncode, proc.stdout, table


def constraint_value(output):
    """The value of the 'Constraint value (...): <v>' summary line."""
    m = re.search(r"Constraint value \([^)]*\):\s*(\S+)", output)
    assert m, "no 'Constraint value' line in the output:\n" + output
    return float(m.group(1))


def flagged_counts(output):
    """Dict of the 'Flagged points: name N ...' summary line."""
    m = re.search(r"Flagged points:(.*)", output)
    assert m, "no 'Flagged points' line in the output:\n" + output
    tokens = m.group(1).split()
    return {tokens[k]: int(tokens[k + 1]) for k in range(0, len(tokens) - 1, 2)}


def write_obj(mesh, path, precision=17):
    """Write a surfaces.Mesh and return the path as str."""
    mesh.write_obj(os.fspath(path), precision=precision)
    return os.fspath(path)


@pytest.fixture(scope="session")
def surface_curvature():
    """The run_surface_curvature helper; fails clearly if the build is missing."""
    try:
        utility_path()
    except UtilityMissing as err:
        pytest.fail(str(err), pytrace=False)
    return run_surface_curvature


@pytest.fixture(scope="session")
def session_dir(tmp_path_factory):
    """A temporary directory shared by the whole session."""
    return tmp_path_factory.mktemp("surfaceCurvature")


@pytest.fixture()
def tmp_dir(tmp_path):
    """A fresh temporary directory per test (alias of tmp_path)."""
    return tmp_path


@pytest.fixture(scope="session")
def env():
    """The environment of etc/bashrc for OpenFOAM commands (foamcase)."""
    import foamcase
    return foamcase.foam_environment()


# ----------------------------------------------------------------------------
# Tiers: bin/test --fast runs the unit and surface tiers (-m "unit or
# surface"); bin/test runs all four
# ----------------------------------------------------------------------------

#: The tiers, from the fastest; every test is in exactly one
TIERS = {
    "unit": "kernels, derivatives, jet fits, layering, documentation: C++ "
            "unit programs and Python, no OpenFOAM case",
    "surface": "surfaceCurvature on small surface files",
    "sweep": "surfaceCurvature over many meshes, schemes or refinements: "
             "finite-difference gradient sweeps, convergence studies",
    "case": "OpenFOAM cases (blockMesh, snappyHexMesh, solvers, mpirun) and "
            "the set-up, the benchmarks and the tutorials",
}

#: Modules in the case tier whatever their fixtures: they run bin/setup,
#: the benchmarks, or surfaces large enough to take more than seconds
CASE_MODULES = {
    "test_setup", "test_performance_benchmark", "test_accuracy_benchmark",
    "test_convergence", "test_readme_table", "test_curvaturePlot",
}


#: Tests in the sweep tier: each runs the utility tens of times (central
#: differences at several points and directions, or a refinement study);
#: the kernels' derivatives are checked one by one in the unit tier
#: (Test-curvatureDerivatives), and one finite-difference test per
#: estimator stays in the surface tier (FIRST_CASE_ONLY)
SWEEP_TESTS = {
    "test_sensitivities::test_gradient_matches_finite_differences",
    "test_sensitivities::test_gradient_of_point_mean",
    "test_sensitivities::test_gradient_of_face_aggregates",
    "test_sensitivities::test_gradient_other_polygon_treatments",
    "test_sensitivities::test_gradient_without_boundary_points",
    "test_fitted::test_gradient_stretched_rings",
    "test_fitted::test_stretched_rings_are_fitted",
    "test_tjunctions::test_gradient_on_the_tjunction",
    "test_aggregates::test_mesh_independent_within_one_percent",
    "test_aggregates::test_icosphere_levels_converge",
    "test_aggregates::test_structured_torus_converges",
    "test_boundary::test_boundary_estimate_converges",
    "test_polygons::test_snapped_sphere_polygons",
    "test_blended::test_rows_next_to_a_snapped_rim",
}


#: Finite-difference tests of which the first parametrization stays in
#: the surface tier (one per estimator) and the others go to sweep
FIRST_CASE_ONLY = {
    "test_blended::test_gradient_matches_finite_differences",
    "test_fitted::test_gradient_matches_finite_differences",
    "test_second_estimator::test_gradient_matches_finite_differences",
}


def pytest_configure(config):
    for name, meaning in TIERS.items():
        config.addinivalue_line("markers", f"{name}: {meaning}")


def tier_of(item):
    """The tier of a test: its own marker, else its module's, else by what
    it runs (an OpenFOAM environment: case; the utility: surface)."""
    own = [name for name in TIERS if item.get_closest_marker(name)]
    if own:
        return own[0]
    module = item.module.__name__.rsplit(".", 1)[-1]
    if module in CASE_MODULES or "env" in item.fixturenames:
        return "case"
    if f"{module}::{item.originalname}" in SWEEP_TESTS:
        return "sweep"
    if "surface_curvature" in item.fixturenames:
        return "surface"
    return "unit"


def pytest_collection_modifyitems(config, items):
    seen = set()
    for item in items:
        if any(item.get_closest_marker(name) for name in TIERS):
            continue
        tier = tier_of(item)
        name = (f"{item.module.__name__.rsplit('.', 1)[-1]}::"
                f"{item.originalname}")
        if tier == "surface" and name in FIRST_CASE_ONLY:
            if name in seen:
                tier = "sweep"
            seen.add(name)
        item.add_marker(getattr(pytest.mark, tier))
    # A name of SWEEP_TESTS that matches no test is a stale entry
    names = {f"{item.module.__name__.rsplit('.', 1)[-1]}::"
             f"{item.originalname}" for item in items}
    collected = {n.split("::")[0] for n in names}
    stale = [t for t in SWEEP_TESTS | FIRST_CASE_ONLY
             if t.split("::")[0] in collected and t not in names]
    if stale:
        raise pytest.UsageError(f"SWEEP_TESTS names no test: {stale}")
