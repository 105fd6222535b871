# SPDX-License-Identifier: GPL-3.0-or-later
"""A second estimator written against curvatureEstimator's contract only.

tests/unit/curvatureTestEstimators is a library of its own, loaded with
OpenFOAM's -lib option; its estimator barycentricRing has its own element
loop and its own reverse sweep (dualNumber on each triangle's corners), and
no change anywhere in the constraint, io or the function object.  The base
class gives it orientation, flags, sections, the checks, the principal
curvatures, the boundary estimate and the aggregate, so:
- its values are those of the cotangent estimator with the barycentric
  scheme (the same formulas), to 1e-12 relative (round-off: the sums are
  added in another order);
- its dC/dx passes the finite-difference test of test_sensitivities.py
  (|FD - dC/dx| <= 1e-6 max |dC/dx|), on closed and open surfaces, for
  both aggregates.
"""

import numpy as np
import pytest

import surfaces
from test_sensitivities import FD_RTOL, MESHES, check_gradient, constraint

SECOND = ["-lib", "curvatureTestEstimators", "-estimator", "barycentricRing"]
KINDS = ["triangles", "quads", "open"]   # no polygon treatment of its own


@pytest.mark.parametrize("kind", KINDS)
def test_same_values_as_cotangent_barycentric(surface_curvature, tmp_path,
                                              kind):
    path = str(tmp_path / "surface.obj")
    MESHES[kind]().write_obj(path, precision=17)
    value, second = constraint(surface_curvature, path, SECOND, csv=True)
    reference_value, reference = constraint(
        surface_curvature, path, ["-scheme", "barycentric"], csv=True)
    assert value == pytest.approx(reference_value, rel=1e-12)
    for column in ("H", "K", "k1", "k2", "totalCurvature", "flags"):
        scale = max(np.abs(reference[column]).max(), 1e-300)
        assert np.abs(second[column] - reference[column]).max() \
            <= 1e-12 * scale, column


@pytest.mark.parametrize("aggregate", ["faces", "points"])
@pytest.mark.parametrize("kind", KINDS)
def test_gradient_matches_finite_differences(surface_curvature, tmp_path,
                                             kind, aggregate):
    worst = check_gradient(surface_curvature, tmp_path, MESHES[kind](),
                           SECOND + ["-aggregate", aggregate])
    assert worst <= FD_RTOL, worst


def test_unknown_estimator_lists_the_valid_ones(surface_curvature, tmp_path):
    path = str(tmp_path / "surface.obj")
    surfaces.icosphere(1).write_obj(path)
    code, out, _ = surface_curvature(path, *SECOND[:2], "-estimator",
                                     "noSuchEstimator", csv=False)
    assert code != 0
    for word in ("noSuchEstimator", "cotangent", "barycentricRing"):
        assert word in out
