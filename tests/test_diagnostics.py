# SPDX-License-Identifier: GPL-3.0-or-later
"""Per-point diagnostics and principal directions:
the quantities pointFittedShare, pointFitDegree, pointFitRings,
pointFitResidual, pointFitCondition, pointDirection1 and pointDirection2.

On a torus the principal directions are known: the parallel (around the
axis, e_phi) and the meridian (around the tube).  The fitted estimator's
direction of the principal curvature nearer the parallel one must be
e_phi, at every point, to within the angle the fit can resolve at this
resolution (measured: |d . e_phi| >= 0.99961 on the 40 x 20 torus, about
1.6 degrees; limit 0.999, about 2.6 degrees).  The directions are unit, orthogonal to each
other, and orthogonal to the node normal within the angle between the
fit's normal and the node normal (the faces' barycentric parts, O(h^2)
apart: measured 0.011 at most, limit 0.03).  The degrees and rings say what was fitted: exactly the fixed
degree and rings, or weighted means within 2-4 and 1-rings under degree
auto.  The cotangent estimator has no fit: share 0 and zero directions.
"""

import os

import numpy as np
import pytest

import surfaces

FIELDS = ("(pointH pointK1 pointK2 pointNormal pointFittedShare "
          "pointFitDegree pointFitRings pointFitResidual pointFitCondition "
          "pointDirection1 pointDirection2)")


@pytest.fixture(scope="module")
def torus(tmp_path_factory):
    path = str(tmp_path_factory.mktemp("diagnostics") / "torus.obj")
    surfaces.torus_triangles(40, 20).write_obj(path, precision=17)
    return path


def diagnostics(surface_curvature, path, *options):
    code, out, csv = surface_curvature(path, "-fields", FIELDS, *options)
    assert code == 0, out
    return csv


def vectors(csv, name):
    return np.column_stack([csv[f"{name}_{c}"] for c in "xyz"])


def parallel_direction(csv):
    """e_phi of each point: around the torus's z axis."""
    phi = np.arctan2(csv["y"], csv["x"])
    return np.column_stack([-np.sin(phi), np.cos(phi), np.zeros_like(phi)])


def test_fitted_directions_are_the_torus_lines_of_curvature(
        surface_curvature, torus):
    csv = diagnostics(surface_curvature, torus, "-estimator", "fitted")
    d1, d2 = vectors(csv, "direction1"), vectors(csv, "direction2")
    normal = vectors(csv, "normal")
    for d in (d1, d2):
        assert np.allclose(np.linalg.norm(d, axis=1), 1, atol=1e-6)
    assert np.abs(np.sum(d1 * d2, axis=1)).max() < 1e-6
    for d in (d1, d2):
        assert np.abs(np.sum(d * normal, axis=1)).max() < 3e-2

    # Which of k1 >= k2 is the parallel curvature: the one nearer the exact
    # cos v/(R + r cos v) (up to the orientation's sign, taken from H)
    exact = surfaces.torus_curvature(
        np.column_stack([csv["x"], csv["y"], csv["z"]]))
    sign = np.sign(np.sum(csv["H"] * exact["H"]))
    rho = np.hypot(csv["x"], csv["y"])
    parallel = sign * (rho - 2.0) / rho   # cos v/(R + r cos v), R = 2, r = 1
    first_is_parallel = (np.abs(csv["k1"] - parallel)
                         < np.abs(csv["k2"] - parallel))
    e_phi = parallel_direction(csv)
    along = np.where(first_is_parallel,
                     np.abs(np.sum(d1 * e_phi, axis=1)),
                     np.abs(np.sum(d2 * e_phi, axis=1)))
    assert along.min() > 0.999, along.min()
    # The other direction is the meridian's: orthogonal to e_phi
    across = np.where(first_is_parallel,
                      np.abs(np.sum(d2 * e_phi, axis=1)),
                      np.abs(np.sum(d1 * e_phi, axis=1)))
    assert across.max() < 0.03, across.max()


def test_fit_degree_rings_and_residual(surface_curvature, torus):
    fixed = diagnostics(surface_curvature, torus, "-estimator", "fitted",
                        "-estimatorCoeffs", "{rings 2; degree 3;}")
    assert np.all(fixed["fittedShare"] == 1)
    assert np.all(fixed["fitDegree"] == 3)
    assert np.all(fixed["fitRings"] == 2)
    # A smooth torus, h about 0.3: a cubic's residual is O(h^4) small
    assert np.all(fixed["fitResidual"] >= 0)
    assert fixed["fitResidual"].max() < 1e-2

    blend = diagnostics(surface_curvature, torus, "-estimator", "fitted")
    assert np.all((blend["fitDegree"] >= 2) & (blend["fitDegree"] <= 4))
    assert np.all((blend["fitRings"] >= 1) & (blend["fitRings"] <= 3))
    # The blend is not one fixed fit everywhere
    assert np.ptp(blend["fitDegree"]) > 0


def test_fit_condition_shows_poor_conditioning(surface_curvature, torus,
                                              tmp_path):
    """pointFitCondition, the condition number of each point's solve, is at
    least 1 at every point and, in the fits' normalised coordinates,
    moderate on the regular 40 x 20 torus (measured 51-126, median 75;
    limit 200); on the stretched 9 x 36 torus (edge ratios 8-12: the
    rings are strips) its median is several times the regular torus's
    (measured 484, up to 6000).  The fixed fit (rings 2, degree 3) so that
    both solve the same system."""
    fixed = ["-estimator", "fitted", "-estimatorCoeffs",
             "{rings 2; degree 3;}"]
    regular = diagnostics(surface_curvature, torus, *fixed)["fitCondition"]
    path = str(tmp_path / "stretched.obj")
    surfaces.torus_triangles(9, 36).write_obj(path, precision=17)
    stretched = diagnostics(surface_curvature, path, *fixed)["fitCondition"]
    for condition in (regular, stretched):
        assert np.all(condition >= 1)
    assert regular.max() < 200, regular.max()
    assert np.median(stretched) > 3 * np.median(regular), (
        np.median(stretched), np.median(regular))


def test_cotangent_has_no_fit(surface_curvature, torus):
    csv = diagnostics(surface_curvature, torus, "-scheme", "voronoi")
    for name in ("fittedShare", "fitDegree", "fitRings", "fitResidual",
                 "fitCondition"):
        assert np.all(csv[name] == 0), name
    assert np.all(vectors(csv, "direction1") == 0)
    assert np.all(vectors(csv, "direction2") == 0)


def test_blended_share_is_its_weight(surface_curvature, torus):
    """On the structured torus the blend follows the cotangent estimator
    (doc/estimators.md, the blended estimator): shares in [0, 1], and the points with
    a fit have its directions."""
    csv = diagnostics(surface_curvature, torus, "-estimator", "blended")
    share = csv["fittedShare"]
    assert np.all((share >= 0) & (share <= 1))
    d1 = vectors(csv, "direction1")
    has_fit = csv["fitDegree"] > 0
    assert has_fit.any()
    assert np.allclose(np.linalg.norm(d1[has_fit], axis=1), 1, atol=1e-6)
    assert np.all(share[~has_fit] == 0)


def test_serial_equals_parallel(tmp_path, env):
    """patchCurvature -estimator fitted -fields (pointDirection1
    pointFitDegree): the fits' diagnostics are the same in serial and
    mpirun -np 2 (each point's k-rings are), to PARALLEL_RTOL."""
    from foamcase import (PARALLEL_RTOL, decompose, mpirun, read_points,
                          rel_diff, run)
    from test_fitted import jittered_torus_case
    from test_sensitivities import point_vectors

    case = jittered_torus_case(tmp_path, env, seed=5)
    arguments = ["patchCurvature", "-patches", "(originalPatch)",
                 "-estimator", "fitted", "-fields",
                 "(pointDirection1 pointFitDegree)"]
    run(arguments, case, env)
    n = len(read_points(case))
    fields = [os.path.join(case, "0", "patchCurvature:" + name)
              for name in ("pointDirection1", "pointFitDegree")]

    def values():
        direction = point_vectors(fields[0], n)
        with open(fields[1]) as f:
            text = f.read()
        body = text[text.index("internalField"):]
        body = body[body.index("(", body.index("nonuniform")) + 1:]
        degree = np.array(body[:body.index(")")].split(), dtype=float)[:n]
        return direction, degree

    serial_direction, serial_degree = values()
    assert np.linalg.norm(serial_direction, axis=1).max() > 0.99
    assert serial_degree.max() >= 2

    decompose(case, 2, env)
    for field in fields:
        os.remove(field)
    run(mpirun(2) + arguments + ["-parallel"], case, env)
    run(["reconstructPar", "-withZero", "-fields",
         "(patchCurvature:pointDirection1 patchCurvature:pointFitDegree)"],
        case, env)
    direction, degree = values()
    # A direction is a line: its sign is the fit's, the same in both runs
    assert rel_diff(direction, serial_direction) <= PARALLEL_RTOL
    assert rel_diff(degree, serial_degree) <= PARALLEL_RTOL
