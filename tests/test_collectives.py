# SPDX-License-Identifier: GPL-3.0-or-later
"""How many collectives one forward evaluation makes, and that a patch
computation builds no whole-mesh addressing.

The quantities of one stage travel together (pointSynchroniser's bundles)
and the reductions are batched (curvatureConstraint::aggregate), so a
forward evaluation makes at most 4 point/edge exchanges with the cotangent
estimator, 6 with the blended one, the default (the k-ring positions, and whether the
fit's entries lie on a feature), and at most 6 reductions,
whatever the number of patches, in serial and in parallel.
curvatureConstraint's debug switch prints the counts of every evaluation
(pointSynchroniser counts each call, also in serial where it moves no
data); the test reads them from the utilities' output.
"""

import os
import re
import sys

import pytest

TESTS_DIR = os.path.dirname(os.path.abspath(__file__))
if TESTS_DIR not in sys.path:
    sys.path.insert(0, TESTS_DIR)

import surfaces  # noqa: E402
from foamcase import decompose, extruded_case, mpirun, run  # noqa: E402

#: exchanges per estimator: the cotangent's, and the blended one's (the
#: k-ring positions and the entries' features too)
MAX_EXCHANGES = {"cotangent": 4, "blended": 6}
MAX_REDUCTIONS = 6
ESTIMATORS = {"cotangent": ["-estimator", "cotangent"],
              "blended": ["-estimator", "blended"]}
DEBUG = ["-debug-switch", "curvatureConstraint=1"]
#: patchSurface's debug switch says whether whole-mesh edges were built
ADDRESSING = ["-debug-switch", "patchSurface=1"]
COUNTS = re.compile(r"collectives of the evaluation: (\d+) point exchanges,"
                    r" (\d+) edge exchanges, (\d+) reductions")


def counts(output):
    """The (exchanges, reductions) of every evaluation in the output."""
    found = [(int(p) + int(e), int(r)) for p, e, r in COUNTS.findall(output)]
    assert found, "no count printed:\n" + output[-2000:]
    return found


#: the estimator without an estimator entry
DEFAULT_ESTIMATOR = "blended"


def assert_bounded(output, estimator=DEFAULT_ESTIMATOR):
    for exchanges, reductions in counts(output):
        assert exchanges <= MAX_EXCHANGES[estimator], exchanges
        assert reductions <= MAX_REDUCTIONS, reductions


@pytest.mark.parametrize("name, mesh", [
    ("sphere", surfaces.icosphere(2)),
    ("saddle", surfaces.saddle(8)),            # boundary points: both passes
    ("torusQuads", surfaces.torus_quads(12, 8)),
])
@pytest.mark.parametrize("estimator", sorted(ESTIMATORS))
def test_surface_file(tmp_path, env, name, mesh, estimator):
    """surfaceCurvature: a closed and an open surface, also with the
    sensitivities (the forward part is counted before the reverse)."""
    path = os.path.join(tmp_path, name + ".obj")
    mesh.write_obj(path)
    for options in ([], ["-sensitivities"], ["-aggregate", "points"]):
        _, out = run(["surfaceCurvature", path, *DEBUG,
                      *ESTIMATORS[estimator], *options], tmp_path, env)
        assert_bounded(out, estimator)


@pytest.mark.parametrize("n", [1, 2])
def test_function_object_on_three_patches(tmp_path, env, n):
    """The function object on the three patches of an extruded open saddle
    (originalPatch, otherSide and the sides), serial and mpirun -np 2: the
    bound holds whatever the number of patches and processors."""
    case = extruded_case(tmp_path, "saddle", surfaces.saddle(10), env)
    options = ["-patches", "(originalPatch otherSide sides)", *DEBUG,
               *ADDRESSING]
    if n == 1:
        _, out = run(["patchCurvature", *options], case, env)
    else:
        decompose(case, n, env)
        _, out = run(mpirun(n) + ["patchCurvature", *options, "-parallel"],
                     case, env)
    assert_bounded(out)
    assert len(counts(out)) == 1
    # A patch computation builds no whole-mesh edge addressing
    assert "whole-mesh edge addressing built: no" in out, out[-2000:]
