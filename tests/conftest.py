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
