# SPDX-License-Identifier: GPL-3.0-or-later
"""The fitted estimator (estimator fitted: jet fits over k-ring
neighbourhoods, degree auto) on analytic surfaces, its dC/dx against
finite differences, and serial = mpirun -np 2.

Accuracy limits are the values measured with the default coefficients
(3 rings, degree auto) times about 1.5, stated per surface, so a change of
the fit that loses accuracy fails.  The unstructured torus is where the
fit is meant to win: its total-curvature RMSE must also stay below 0.3
times that of the cotangent estimator with the Voronoi areas (measured
0.0101 against 0.0663), the ratio the accuracy benchmark reports.  On
coarse structured tori the cotangent schemes are ahead (their errors
cancel on a regular grid); that is measured by the benchmark, not here.
"""

import os
import re
import sys

import numpy as np
import pytest

import surfaces
from conftest import FACE_SHAPE_FLAGS, MESH_DIR, flagged_counts, write_obj
from foamcase import (
    PARALLEL_RTOL, dat_file, decompose, extruded_case, mpirun, read_dat,
    read_points, rel_diff, run,
)
from test_sensitivities import (
    FD_RTOL, MESHES, check_case_gradient, check_gradient, jittered,
    point_vectors,
)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "benchmarks", "accuracy"))
import meshes  # noqa: E402  (the accuracy benchmark's families)

FITTED = ["-estimator", "fitted"]
TORUS = os.path.join(MESH_DIR, "torus_unstructured.obj")


def rmse(a, b):
    return float(np.sqrt(np.mean((a - b) ** 2)))


def errors(surface_curvature, path, exact_of, options):
    """RMSE of H and of the total curvature over the points without a flag
    (but the face shapes', which say what the mesh is like there)."""
    code, out, csv = surface_curvature(path, *options)
    assert code == 0, out
    points = np.column_stack([csv["x"], csv["y"], csv["z"]])
    exact = exact_of(points)
    kept = (csv["flags"].astype(int) & ~FACE_SHAPE_FLAGS) == 0
    assert kept.sum() > 0.7 * len(kept)
    return (rmse(csv["H"][kept], exact["H"][kept]),
            rmse(csv["totalCurvature"][kept], exact["total"][kept]), out)


def test_too_few_samples_are_explained(surface_curvature, tmp_path):
    """An open saddle of valid triangles with a fit of degree 4 over 1
    ring (7 samples, 15 coefficients): no point gets a fit, each is
    flagged degenerate, and the warning says that with fitted that means
    too few samples (it explained degenerate as a zero-area face only);
    over 3 rings only points near the edge are left out.  The cotangent
    on the same file flags none."""
    path = write_obj(surfaces.saddle(8), tmp_path / "saddle.obj")
    code, out, _ = surface_curvature(
        path, *FITTED, "-estimatorCoeffs", "{rings 1; degree 4;}")
    assert code == 0, out
    text = " ".join(out.split())
    nPoints = int(re.search(r"Surface: (\d+) points", text).group(1))
    assert flagged_counts(out)["degenerate"] == nPoints
    assert "1 rings hold too few samples (or too few rows of them) for a" \
        " fit of degree 4" in text, text
    code, out, _ = surface_curvature(
        path, *FITTED, "-estimatorCoeffs", "{rings 3; degree 4;}")
    assert 0 < flagged_counts(out)["degenerate"] < nPoints / 2
    code, out, _ = surface_curvature(path, "-scheme", "SGAC")
    assert flagged_counts(out)["degenerate"] == 0
    assert "With the estimator fitted" not in out


def test_unstructured_torus_ahead_of_cotangent(surface_curvature):
    """gmsh torus (2160 points): measured RMSE of H 3.27e-3 and of the
    total curvature 1.01e-2 (voronoi 1.16e-2 and 6.63e-2)."""
    h, total, out = errors(surface_curvature, TORUS,
                           surfaces.torus_curvature, FITTED)
    _, voronoi, _ = errors(surface_curvature, TORUS,
                           surfaces.torus_curvature, ["-scheme", "voronoi"])
    assert h < 5e-3 and total < 1.5e-2, (h, total)
    assert total < 0.3 * voronoi, (total, voronoi)
    assert flagged_counts(out)["degenerate"] == 0
    assert "jet fits over 3 rings" in out


@pytest.mark.parametrize("name, mesh, exact_of, h_limit, total_limit", [
    # measured 6.6e-4 / 1.0e-3 (interior points; boundary points flagged)
    ("saddle", lambda: surfaces.saddle(16), surfaces.saddle_curvature,
     1e-3, 1.5e-3),
    # measured 2.8e-3 / 3.4e-3
    ("catenoid", lambda: surfaces.catenoid(24, 32),
     surfaces.catenoid_curvature, 4.2e-3, 5.2e-3),
    # measured 1.4e-3 / 5.5e-3
    ("sphere", lambda: surfaces.read_obj(
        os.path.join(MESH_DIR, "sphere_unstructured.obj")),
     surfaces.sphere_curvature, 2e-3, 8e-3),
])
def test_analytic_surfaces(surface_curvature, tmp_path, name, mesh,
                           exact_of, h_limit, total_limit):
    path = str(tmp_path / f"{name}.obj")
    mesh().write_obj(path, precision=17)
    h, total, _ = errors(surface_curvature, path, exact_of, FITTED)
    assert h < h_limit and total < total_limit, (h, total)


@pytest.mark.parametrize("degree", ["auto", "2", "4"])
def test_coefficients(surface_curvature, tmp_path, degree):
    """fittedCoeffs through -estimatorCoeffs: each degree runs and says
    itself; a ring count outside 1-4 stops at construction naming the
    range, and an unknown coefficient is named."""
    path = str(tmp_path / "torus.obj")
    surfaces.torus_triangles(30, 15).write_obj(path, precision=17)
    code, out, csv = surface_curvature(
        path, *FITTED, "-estimatorCoeffs", f"{{rings 2; degree {degree};}}")
    assert code == 0, out
    assert "jet fits over 2 rings, degree " + (
        "auto" if degree == "auto" else degree) in out
    assert np.all(np.isfinite(csv["H"]))

    for bad, named in (("{rings 7;}", "rings 7 must be 1 to 4"),
                       ("{degree 5;}", "degree 5 must be one of"),
                       ("{degree best;}", "degree best must be one of"),
                       ("{ring 2;}", "ring"),
                       ("{beta 0;}", "beta 0 must be > 0"),
                       ("{threshold -1;}", "threshold -1 must be >= 0"),
                       ("{redundancy 0;}", "redundancy 0 must be >= 1"),
                       ("{maxDegree 6;}", "maxDegree 6 must be 2 to 5"),
                       ("{maxDegree 1;}", "maxDegree 1 must be 2 to 5"),
                       ("{degree 4; beta 3;}",
                        "beta applies to degree auto only"),
                       ("{degree 4; maxDegree 5;}",
                        "maxDegree applies to degree auto only")):
        code, out, _ = surface_curvature(path, *FITTED, "-estimatorCoeffs",
                                         bad, csv=False)
        assert code != 0 and named in out, out


def test_blend_coefficients_reach_the_blend(surface_curvature, tmp_path):
    """beta, threshold, redundancy and maxDegree (degree auto) are the
    blend's: the description says them, and each one changed moves H on an
    irregular torus (the candidates' weights, which of them is a candidate)
    by more than round-off, where the defaults written out change
    nothing."""
    path = TORUS
    runs = {}
    for name, coeffs in (("default", None),
                         ("written", "{beta 2; threshold 1; redundancy 3;"
                                     " maxDegree 4;}"),
                         ("beta", "{beta 4;}"),
                         ("threshold", "{threshold 0.25;}"),
                         ("redundancy", "{redundancy 6;}"),
                         ("maxDegree", "{maxDegree 5;}")):
        options = list(FITTED) + (["-estimatorCoeffs", coeffs]
                                  if coeffs else [])
        code, out, csv = surface_curvature(path, *options)
        assert code == 0, out
        runs[name] = (out, csv["H"])
    assert "blend of 2-4, beta 2, threshold 1, redundancy 3" in \
        runs["default"][0]
    assert "beta 4, threshold 1, redundancy 3" in runs["beta"][0]
    assert "blend of 2-5," in runs["maxDegree"][0]
    H = runs["default"][1]
    scale = np.max(np.abs(H))
    assert np.array_equal(runs["written"][1], H)
    for name in ("beta", "threshold", "redundancy", "maxDegree"):
        moved = np.max(np.abs(runs[name][1] - H)) / scale
        assert moved > 1e-8, (name, moved)


@pytest.mark.parametrize("mesh, h_ratio, total_ratio", [
    # measured 0.75 / 0.76 (H RMSE 1.13e-2 against 1.51e-2)
    (lambda: surfaces.torus_quads(36, 36), 0.87, 0.88),
    # measured 0.66 / 0.73 (5.09e-3 against 7.76e-3)
    (lambda: surfaces.torus_triangles(36, 36), 0.83, 0.87),
], ids=["torusQuads36", "torusTriangles36"])
def test_degree_five_candidates(surface_curvature, tmp_path, mesh, h_ratio,
                                total_ratio):
    """maxDegree 5 adds the degree-5 fits (3 rings and more) to the blend
    and to the reference of the degree-4 ones: on the structured
    tori, where the degree-4 fits' variance overstates their error most
    (adaptiveJetFit), the blend is closer to the analytic curvature; the
    ratios of the RMSEs against maxDegree 4 are the measured ones plus
    about half of the distance to 1."""
    path = str(tmp_path / "torus.obj")
    mesh().write_obj(path, precision=17)
    h4, total4, _ = errors(surface_curvature, path, surfaces.torus_curvature,
                           FITTED)
    h5, total5, out = errors(surface_curvature, path,
                             surfaces.torus_curvature,
                             FITTED + ["-estimatorCoeffs", "{maxDegree 5;}"])
    assert "blend of 2-5" in out
    assert h5 < h_ratio * h4 and total5 < total_ratio * total4, \
        (h5 / h4, total5 / total4)


def max_errors(surface_curvature, path, exact_of, options):
    """RMSE and maximum of the total curvature's error relative to the
    exact value, over the points without a flag (but the face shapes')."""
    code, out, csv = surface_curvature(path, *options)
    assert code == 0, out
    exact = exact_of(np.column_stack([csv["x"], csv["y"], csv["z"]]))
    kept = (csv["flags"].astype(int) & ~FACE_SHAPE_FLAGS) == 0
    error = (csv["totalCurvature"][kept] - exact["total"][kept]) \
        / exact["total"][kept]
    return float(np.sqrt(np.mean(error ** 2))), float(np.max(np.abs(error)))


@pytest.mark.parametrize("family, level, bound", [
    # the 2-rings of quads (25 points) would admit degree 5 with 4 degrees
    # of freedom: measured 1.00 / 1.00, and 1.02 / 1.69 with redundancy 3
    # for degree 5 too
    ("sphere-cube", 1, 1.2),
    # fans and strips, where the 3-ring degree-5 fits' variance factor is
    # 7-40 times the degree-4 fits': measured 1.01 / 1.45, and 8.9 / 15.5
    # without the bound on it
    ("ellipsoid-cad", 1, 1.6),
], ids=["cubeSphere", "cadEllipsoid"])
def test_degree_five_where_determined(surface_curvature, tmp_path, family,
                                      level, bound):
    """maxDegree 5 adds degree 5 only where its samples determine it
    (adaptiveJetFit's two guards: 7 samples beyond its coefficients, a
    variance factor at most 6 times degree 4's): on meshes of the accuracy
    benchmark where they act, the RMSE and the maximum of the total
    curvature's relative error stay within `bound` times maxDegree 4's."""
    mesh = meshes.BY_KEY[family]
    path = str(tmp_path / "surface.obj")
    mesh.make(level, str(tmp_path)).mesh.write_obj(path, precision=17)
    four = max_errors(surface_curvature, path, mesh.exact, FITTED)
    five = max_errors(surface_curvature, path, mesh.exact,
                      FITTED + ["-estimatorCoeffs", "{maxDegree 5;}"])
    assert five[0] < bound * four[0] and five[1] < bound * four[1], \
        (five, four)


@pytest.mark.parametrize("kind", ["triangles", "quads"])
def test_gradient_degree_five(surface_curvature, tmp_path, kind):
    """The reverse sweep through degree-5 candidates (21 coefficients)
    against central differences, as test_gradient_matches_finite_differences
    does for the default degrees."""
    worst = check_gradient(surface_curvature, tmp_path, MESHES[kind](),
                           FITTED + ["-estimatorCoeffs", "{maxDegree 5;}"])
    assert worst <= FD_RTOL, worst


@pytest.mark.parametrize("aggregate", ["faces", "points"])
@pytest.mark.parametrize("kind", sorted(MESHES))
def test_gradient_matches_finite_differences(surface_curvature, tmp_path,
                                             kind, aggregate):
    """The adjoint of the fits, of the neighbourhoods' positions and of
    the faces' parts against central differences (1e-6 of max |dC/dx|,
    as every estimator), on jittered triangles, quads, polygons and an
    open saddle."""
    worst = check_gradient(surface_curvature, tmp_path, MESHES[kind](),
                           FITTED + ["-aggregate", aggregate])
    assert worst <= FD_RTOL, worst


def test_gradient_half_sphere_symmetry(tmp_path, env):
    """Rings mirrored across a symmetryPlane: their adjoint reaches the
    wall's points near the plane."""
    from test_patchEdges import half_sphere_case, patch_points
    case = half_sphere_case(tmp_path, env)
    wall, _ = patch_points(case, "originalPatch")
    points = read_points(case)
    near_plane = wall[points[wall, 2] < 0.3]
    worst = check_case_gradient(case, env, "(originalPatch)", near_plane,
                                options=FITTED)
    assert worst <= FD_RTOL, worst


def test_serial_equals_parallel(tmp_path, env):
    """patchCurvature -estimator fitted: mpirun -np 2 gives the serial
    constraint and dC/dx (3-ring neighbourhoods cross the processor
    boundary) to PARALLEL_RTOL."""
    check_serial_equals_parallel(tmp_path, env, FITTED)


def jittered_torus_case(tmp_path, env, seed):
    """An extruded case of a 16 x 10 quad torus whose points are jittered
    by 0.01 (no symmetry a decomposition could hide behind)."""
    mesh = surfaces.torus_quads(16, 10)
    rng = np.random.default_rng(seed)
    mesh = surfaces.Mesh(mesh.points + 0.01 * rng.standard_normal(
        mesh.points.shape), mesh.faces)
    return extruded_case(tmp_path, "torus", mesh, env)


def check_serial_equals_parallel(tmp_path, env, options, mesh=None):
    """patchCurvature -sensitivities with options on a jittered torus of
    quads (or the mesh given), serial and mpirun -np 2: the same
    constraint and dC/dx to PARALLEL_RTOL."""
    case = (jittered_torus_case(tmp_path, env, seed=11) if mesh is None
            else extruded_case(tmp_path, "wall", mesh, env))
    arguments = ["patchCurvature", "-patches", "(originalPatch)",
                 "-sensitivities", *options]
    run(arguments, case, env)
    points = read_points(case)
    field = os.path.join(case, "0", "patchCurvature:pointSensitivity")
    serial = point_vectors(field, len(points))
    serial_value = read_dat(dat_file(case))[0][-1]["constraint"]
    assert np.abs(serial).max() > 0

    decompose(case, 2, env)
    os.remove(field)
    run(mpirun(2) + arguments + ["-parallel"], case, env)
    run(["reconstructPar", "-withZero", "-fields",
         "(patchCurvature:pointSensitivity)"], case, env)
    parallel = point_vectors(field, len(points))
    parallel_value = read_dat(dat_file(case))[0][-1]["constraint"]
    assert parallel_value == pytest.approx(serial_value, rel=PARALLEL_RTOL)
    assert rel_diff(parallel, serial) <= PARALLEL_RTOL


# ----------------------------------------------------------------------------
# Rings stretched across the surface's bend: the fit in n_M's frame
# ----------------------------------------------------------------------------

def torus_normals(points, R=2.0):
    """The exact outward unit normals of the torus of surfaces.torus_*."""
    rho = np.hypot(points[:, 0], points[:, 1])
    centre = np.column_stack([R * points[:, 0] / rho, R * points[:, 1] / rho,
                              np.zeros(len(points))])
    n = points - centre
    return n / np.linalg.norm(n, axis=1)[:, None]


def covariance_frame_rejected(mesh, normals, rings=3):
    """Points where the covariance frame of some ring set 1..rings is
    rejected, by covarianceFrame's tests (l_1 > 1e-12 l_2, l_0 <= l_1/2,
    |n . o| >= 0.1): where the fit takes n_M's frame instead."""
    neighbours = [set() for _ in mesh.points]
    for f in mesh.faces:
        for a, b in zip(f, list(f[1:]) + [f[0]]):
            neighbours[a].add(b)
            neighbours[b].add(a)
    rejected = np.zeros(len(mesh.points), bool)
    for i in range(len(mesh.points)):
        seen, front = {i}, {i}
        for _ in range(rings):
            front = set().union(*(neighbours[j] for j in front)) - seen
            seen |= front
            x = mesh.points[sorted(seen)]
            l, e = np.linalg.eigh(np.cov((x - x.mean(0)).T, bias=True))
            if not (l[1] > 1e-12 * l[2] and l[0] <= 0.5 * l[1]
                    and abs(e[:, 0] @ normals[i]) >= 0.1):
                rejected[i] = True
    return rejected


def stretched_torus():
    """8 x 32 triangles, jittered: edges about 6 times longer around the
    axis than around the tube (the benchmark's stretched tori, coarse)."""
    mesh = jittered(surfaces.torus_triangles(8, 32))
    rejected = covariance_frame_rejected(mesh, torus_normals(mesh.points))
    # measured 32 of 256 points; the tests below are about them
    assert rejected.sum() >= 16
    return mesh, np.flatnonzero(rejected)


def test_stretched_rings_are_fitted(surface_curvature, tmp_path):
    """The accuracy benchmark's finest stretched torus (72 x 288): 1224 of
    its 20736 points had no fit over 3 rings (their covariance frames,
    the outer equator's band, rejected: the rings spread less across the
    strip than the surface rises along it); in n_M's frame every point
    has one.  Measured RMSE of the total curvature, relative, 1.44e-3
    (CGAL's best, degree 4 over 2 rings, 2.14e-3; the cotangent with
    Voronoi areas 1.76e-3); the limit is 1.5 times that."""
    path = str(tmp_path / "stretched.obj")
    surfaces.torus_triangles(72, 288).write_obj(path, precision=17)
    code, out, csv = surface_curvature(path, *FITTED)
    assert code == 0, out
    assert flagged_counts(out)["degenerate"] == 0
    points = np.column_stack([csv["x"], csv["y"], csv["z"]])
    exact = surfaces.torus_curvature(points)["total"]
    error = rmse(csv["totalCurvature"] / exact, 1.0)
    assert error < 2.2e-3, error


@pytest.mark.parametrize("options", [FITTED, FITTED + [
    "-estimatorCoeffs", "{rings 2; degree 4;}"], []],
    ids=["auto", "degree4", "default"])
def test_gradient_stretched_rings(surface_curvature, tmp_path, options):
    """dC/dx at points whose fits are in n_M's frame (and so depend on the
    normals of their faces) against central differences (1e-6), for the
    blend of degrees, a fixed degree and the default estimator; without
    the fit's dC/dn_M the blend of degrees is 0.1 off.  The step is 3e-6,
    not 1e-6: degree 4 over 2 rings of these strips has condition numbers
    up to 5e5 (pointFitCondition), which the normal equations square, so
    the value carries round-off of about 1e-12 relative that varies with
    the order of the samples, which over a step of 1e-6 is about 1e-6 of
    the gradient; the blend's differences have an h^2 error instead.
    Measured worst (step 1e-6 / 3e-6 / 1e-5): degree 4 1.3e-6 / 3.9e-7 /
    3.0e-7, the blend of degrees 4.3e-8 / 3.9e-7 / 4.3e-6."""
    mesh, rejected = stretched_torus()
    worst = check_gradient(surface_curvature, tmp_path, mesh, options,
                           n_points=4, candidates=rejected, step=3e-6)
    assert worst <= FD_RTOL, worst


def test_serial_equals_parallel_stretched_rings(tmp_path, env):
    """The fits in n_M's frame in a decomposed run: every copy of a point
    adds its dC/dn_M, the counting copy alone the entries' (serial =
    mpirun -np 2, constraint and dC/dx)."""
    mesh, _ = stretched_torus()
    check_serial_equals_parallel(tmp_path, env, FITTED, mesh)
