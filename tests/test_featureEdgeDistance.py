# SPDX-License-Identifier: GPL-3.0-or-later
"""Features from the geometry's .eMesh: the kernel
featureEdgeDistance (src/curvature/surface/featureEdgeDistance), which
flags the points within a tolerance of the edges surfaceFeatureExtract
writes, against the mesh's own criterion (normals more than 30 degrees
apart) on stock snapped cases (tests/snapped_walls.py features prints
the table).
"""

import os
import shutil
import subprocess

import pytest

import snapped_walls
from foamcase import TESTS_DIR


def test_unit_cube():
    """Every check of Test-featureEdgeDistance on the hand-made .eMesh of a
    cube's 12 edges passes: the grid points on the edges flagged and no
    other, a point at 0.9, 1 and 1.1 tolerances, segment ends, the
    octree's distance = a brute-force one on 500 random points (1e-12:
    closed forms), per-point tolerances, no edges, two files, a missing
    file."""
    exe = shutil.which("Test-featureEdgeDistance")
    assert exe, "Test-featureEdgeDistance is not built: run ./Allwmake"
    cube = os.path.join(TESTS_DIR, "unit", "Test-featureEdgeDistance",
                        "cube.eMesh")
    run = subprocess.run([exe, cube], capture_output=True, text=True,
                         timeout=120)
    failures = [l for l in run.stdout.splitlines() if l.startswith("FAIL")]
    assert run.returncode == 0 and not failures, \
        "\n".join(failures) or run.stdout + run.stderr
    assert " passed, 0 failed" in run.stdout
    assert int(run.stdout.split(" passed")[0].split()[-1]) >= 26


@pytest.fixture(scope="module")
def counts(tmp_path_factory, env):
    """The four rows of tests/snapped_walls.py features (motorBike at
    (3 4) and the flange, each with its stock .eMesh and with creases
    only)."""
    return dict(snapped_walls.cases(
        str(tmp_path_factory.mktemp("features")), env))


def test_same_points_both_ways(counts):
    """The patchCurvature utility on the case and surfaceCurvature on the
    extracted wall flag the same number of feature points, so the two
    criteria are compared on the same points; the library's entry features
    (the default featureDistance 0.75) flags exactly the points the
    kernel's measurement finds within 0.75 h."""
    for name, c in counts.items():
        assert c["mesh"] == c["patchCurvature"], name
        assert 0 < c["mesh"] < c["points"], name
        assert c["library"] == c["eMesh"][snapped_walls.DEFAULT_FRACTION], \
            name


def test_coarse_motorbike(counts):
    """motorBike at (3 4): the geometry has more feature edges than the
    wall has points (20867 for 2459), which the mesh cannot resolve.  The
    mesh criterion floods the wall (1857 points, 76 %); the .eMesh one
    flags fewer than half as many at 0.1 h (914), but its count has no
    plateau: it doubles at least from 0.01 h to 0.2 h (351 to 1152), so on
    such a wall any tolerance is a choice, not a measurement."""
    c = counts["motorBike (3 4), stock .eMesh"]
    assert c["edges"] > 5 * c["points"]
    assert c["mesh"] > 0.6 * c["points"]
    assert c["eMesh"][0.1] < 0.5 * c["mesh"]
    assert c["eMesh"][0.2] > 2 * c["eMesh"][0.01]


def test_resolved_flange(counts):
    """The flange at its stock level (2 2), creases only: 676 edges for
    10266 points.  The .eMesh count barely depends on the tolerance (1206
    at 0.01 h, 1259 at 0.2 h: within 5 %), and the two criteria agree:
    at 0.1 h, 1249 points flagged by both, against 1253 by the .eMesh and
    1271 by the mesh (each within 5 %).  With the stock .eMesh the edges
    between the STL's regions that are no creases (90 'flat' edges) add
    points the mesh rightly does not flag."""
    c = counts["flange (2 2), creases only"]
    assert c["edges"] < 0.1 * c["points"]
    assert c["eMesh"][0.2] <= 1.05 * c["eMesh"][0.01]
    assert c["both"][0.1] >= 0.95 * c["eMesh"][0.1]
    assert c["both"][0.1] >= 0.95 * c["mesh"]
    stock = counts["flange (2 2), stock .eMesh"]
    assert stock["eMesh"][0.1] > 1.1 * c["eMesh"][0.1]
