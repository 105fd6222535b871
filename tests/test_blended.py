# SPDX-License-Identifier: GPL-3.0-or-later
"""The blended estimator (estimator blended: per point w H_fit + (1 - w)
H_cot, K likewise, the cotangent with the Voronoi areas; w a C1 function
of the ring's non-smooth asymmetry, the fit's anisotropy and the
resolution, blendedCurvature.H) on
analytic surfaces, against its two parts, its dC/dx against finite
differences, its coefficients, and serial = mpirun -np 2.

Accuracy limits are the values measured with the default coefficients
(3 rings, degree auto, scheme voronoi, lower 1e-2, upper 1e-1) times
about 1.5, stated per test.  The blend must follow the better of its two
parts where the benchmark says which one that is: the cotangent on the
structured torus of quads (36 x 36: total-curvature RMSE 8.32e-3 for
both, fitted 5.0e-2) and on spheres (every inscribed mesh: gmsh 1.88e-4,
fitted 5.46e-3), the fit on the gmsh torus (1.10e-2, fitted 1.01e-2,
voronoi 6.63e-2).  On the structured saddle and catenoid the ring
asymmetry is smooth, and the fit is taken where the two estimates differ
by more than the fits' spread (w_s).
"""

import os
import sys

import numpy as np
import pytest

import surfaces
from conftest import MESH_DIR, flagged_counts
from test_fitted import (
    TORUS, check_serial_equals_parallel, errors,
)
from test_sensitivities import (
    FD_RTOL, MESHES, check_case_gradient, check_gradient, constraint,
)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "benchmarks", "accuracy"))
import meshes  # noqa: E402  (the accuracy benchmark's snapped cylinder)

BLENDED = ["-estimator", "blended"]
VORONOI = ["-scheme", "voronoi"]
FITTED = ["-estimator", "fitted"]
#: a transition over every point (0 < w < 1 nearly everywhere), so that
#: the weight's derivative enters the gradient: of the indicator r, of
#: the area ratio q (about 1 on these meshes, so w_q about 1/2) and of
#: the estimates' difference against the fits' spread (D/E within 1e12
#: of 1, w_s near 1/2, and the resolution's share of the spread's 3-ring
#: part)
SMOOTH = BLENDED + ["-estimatorCoeffs",
                    "{lower 1e-12; upper 1e12; areaLower 0.5; areaUpper 1.5;"
                    " spreadLower 1e-12; spreadUpper 1e12;"
                    " resolutionLower 1e-12; resolutionUpper 1e12;}"]
#: the transition with the fit's degree-5 candidates (maxDegree 5,
#: forwarded to the fit): the spread's 3-ring fit is then of degree 5
SMOOTH_DEGREE_FIVE = SMOOTH[:-1] + [SMOOTH[-1][:-1] + " maxDegree 5;}"]
#: the blend without its spread term (w_s = 0 at every point)
NO_SPREAD = BLENDED + ["-estimatorCoeffs",
                       "{spreadLower 1e100; spreadUpper 1e101;}"]


def test_structured_torus_follows_cotangent(surface_curvature, tmp_path):
    """36 x 36 quads: measured total-curvature RMSE 8.32e-3, the same as
    voronoi's to 3 digits (fitted 5.0e-2)."""
    path = str(tmp_path / "torus.obj")
    surfaces.torus_quads(36, 36).write_obj(path, precision=17)
    h, total, out = errors(surface_curvature, path,
                           surfaces.torus_curvature, BLENDED)
    _, voronoi, _ = errors(surface_curvature, path,
                           surfaces.torus_curvature, VORONOI)
    _, fitted, _ = errors(surface_curvature, path,
                          surfaces.torus_curvature, FITTED)
    assert total < 1.05 * voronoi, (total, voronoi)
    assert total < 0.3 * fitted, (total, fitted)
    assert h < 2.7e-3 and total < 1.25e-2, (h, total)
    assert "blend of jet fits over 3 rings" in out
    assert "area scheme voronoi" in out


def test_unstructured_torus_follows_fit(surface_curvature):
    """gmsh torus (2160 points): measured RMSE of H 3.36e-3 and of the
    total curvature 1.10e-2 (fitted 3.27e-3 and 1.01e-2, voronoi 1.16e-2
    and 6.63e-2)."""
    h, total, out = errors(surface_curvature, TORUS,
                           surfaces.torus_curvature, BLENDED)
    _, fitted, _ = errors(surface_curvature, TORUS,
                          surfaces.torus_curvature, FITTED)
    _, voronoi, _ = errors(surface_curvature, TORUS,
                           surfaces.torus_curvature, VORONOI)
    assert total < 1.2 * fitted, (total, fitted)
    assert total < 0.3 * voronoi, (total, voronoi)
    assert h < 5e-3 and total < 1.65e-2, (h, total)
    assert flagged_counts(out)["degenerate"] == 0


@pytest.mark.parametrize("name, mesh, exact_of, h_limit, total_limit", [
    # measured 4.75e-5 / 1.90e-4 (voronoi the same, fitted 1.37e-3 /
    # 5.46e-3)
    ("sphere", lambda: surfaces.read_obj(
        os.path.join(MESH_DIR, "sphere_unstructured.obj")),
     surfaces.sphere_curvature, 7e-5, 2.8e-4),
    # measured 1.67e-5 / 6.67e-5 (voronoi the same, fitted 9.1e-4 /
    # 3.64e-3)
    ("icosphere", lambda: surfaces.icosphere(3), surfaces.sphere_curvature,
     2.5e-5, 1e-4),
    # measured 5.93e-4 / 2.11e-3 (interior points; voronoi 1.11e-3 /
    # 1.15e-2, fitted 6.6e-4 / 1.14e-3)
    ("saddle", lambda: surfaces.saddle(16), surfaces.saddle_curvature,
     9e-4, 3.2e-3),
    # measured 3.12e-3 / 8.46e-3 (voronoi 3.07e-3 / 8.93e-3, fitted
    # 2.81e-3 / 3.43e-3)
    ("catenoid", lambda: surfaces.catenoid(24, 32),
     surfaces.catenoid_curvature, 4.7e-3, 1.35e-2),
])
def test_analytic_surfaces(surface_curvature, tmp_path, name, mesh,
                           exact_of, h_limit, total_limit):
    path = str(tmp_path / f"{name}.obj")
    mesh().write_obj(path, precision=17)
    h, total, _ = errors(surface_curvature, path, exact_of, BLENDED)
    assert h < h_limit and total < total_limit, (h, total)


@pytest.mark.parametrize("name, mesh, exact_of, to_cotangent, to_fit", [
    # measured total-curvature RMSE 9.72e-5 (voronoi 1.57e-3, fitted
    # 3.65e-5; without w_s the cotangent's to 3 digits)
    ("saddle", lambda: surfaces.saddle(41), surfaces.saddle_curvature,
     0.1, 4.0),
    # measured 3.46e-3 (voronoi 8.72e-3, fitted 5.0e-3)
    ("catenoid", lambda: surfaces.catenoid(21, 36),
     surfaces.catenoid_curvature, 0.6, 1.0),
])
def test_structured_rings_follow_the_spread(surface_curvature, tmp_path, name,
                                            mesh, exact_of, to_cotangent,
                                            to_fit):
    """On structured rings the ring asymmetry is smooth (w_r = 0); where
    the two estimates differ by more than the fits' spread (D > 3 E) the
    blend is the fit: on the saddle (41 x 41, eq. 5.1) and the catenoid
    (21 x 36) it is well ahead of the cotangent, within 4 times the fit on
    the saddle and ahead of it on the catenoid (limits about 1.5 times the
    measured ratios); without w_s it is the cotangent's."""
    path = str(tmp_path / f"{name}.obj")
    mesh().write_obj(path, precision=17)
    _, total, _ = errors(surface_curvature, path, exact_of, BLENDED)
    _, without, _ = errors(surface_curvature, path, exact_of, NO_SPREAD)
    _, voronoi, _ = errors(surface_curvature, path, exact_of, VORONOI)
    _, fitted, _ = errors(surface_curvature, path, exact_of, FITTED)
    assert total < to_cotangent * voronoi, (total, voronoi)
    assert total < to_fit * fitted, (total, fitted)
    assert abs(without - voronoi) < 0.01 * voronoi, (without, voronoi)


def test_coefficients(surface_curvature, tmp_path):
    """blendedCoeffs through -estimatorCoeffs: the members' coefficients
    reach them (their descriptions say so); a bad value stops at
    construction naming the valid ones, an unknown keyword is named."""
    path = str(tmp_path / "torus.obj")
    surfaces.torus_triangles(30, 15).write_obj(path, precision=17)
    code, out, csv = surface_curvature(
        path, *BLENDED, "-estimatorCoeffs",
        "{scheme consistentGAC; rings 2; degree 4; lower 1e-6; upper 1e-5;}")
    assert code == 0, out
    assert "jet fits over 2 rings, degree 4" in out
    assert "area scheme consistentGAC" in out
    assert "weight lower 1e-06 upper 1e-05" in out
    assert np.all(np.isfinite(csv["H"]))

    for bad, named in (("{rings 1;}", "rings 1 must be 2 to 4"),
                       ("{rings 5;}", "rings 5 must be 2 to 4"),
                       ("{degree 5;}", "degree 5 must be one of"),
                       ("{scheme nearest;}", "voronoi"),
                       ("{lower 1e-4; upper 1e-5;}",
                        "must be 0 < lower < upper"),
                       ("{lower -1;}", "must be 0 < lower < upper"),
                       ("{areaLower 0.8; areaUpper 0.7;}",
                        "must be 0 < areaLower < areaUpper"),
                       ("{areaLower 0;}", "must be 0 < areaLower < areaUpper"),
                       ("{spreadLower 3; spreadUpper 1;}",
                        "must be 0 < spreadLower < spreadUpper"),
                       ("{spreadLower 0;}",
                        "must be 0 < spreadLower < spreadUpper"),
                       ("{spreadFar 1.5;}", "must be 0 < spreadFar <= 1"),
                       ("{resolutionLower 0.1; resolutionUpper 0.01;}",
                        "must be 0 < resolutionLower < resolutionUpper"),
                       ("{boundaryLower 0.05; boundaryUpper 0.01;}",
                        "must be 0 < boundaryLower < boundaryUpper"),
                       # The fit's own error, located in blendedCoeffs
                       ("{beta -1;}", "beta -1 must be > 0"),
                       ("{beta -1;}", "blendedCoeffs.fittedCoeffs at line"),
                       ("{degree 3; redundancy 4;}",
                        "redundancy applies to degree auto only"),
                       ("{weight 1;}", "weight")):
        code, out, _ = surface_curvature(path, *BLENDED, "-estimatorCoeffs",
                                         bad, csv=False)
        assert code != 0 and named in out, (bad, out)


def test_area_ratio_gives_the_fit(surface_curvature, tmp_path):
    """Where the cotangent's A_M is below areaLower times the barycentric
    A_M (the node's area, which the blend reports) the value is the fit's:
    here every point, by areaLower 2 (q is about 1 on this sphere, where
    the indicator alone gives the cotangent's value); with the default
    ratios the value is voronoi's.  The node's area is the fit's
    (barycentric) in both."""
    path = os.path.join(MESH_DIR, "sphere_unstructured.obj")
    values = {}
    for name, options in (
            ("fit", FITTED), ("voronoi", VORONOI), ("blended", BLENDED),
            ("ratio", BLENDED + ["-estimatorCoeffs",
                                 "{areaLower 2; areaUpper 3;}"])):
        code, out, csv = surface_curvature(
            path, *options, "-fields", "(pointH pointK pointArea)")
        assert code == 0, out
        values[name] = csv
    for quantity in ("H", "K"):
        assert np.allclose(values["ratio"][quantity], values["fit"][quantity],
                           rtol=1e-12, atol=1e-12)
        assert np.allclose(values["blended"][quantity],
                           values["voronoi"][quantity], rtol=1e-9, atol=1e-9)
    assert not np.allclose(values["fit"]["H"], values["voronoi"]["H"],
                           rtol=1e-6, atol=0)
    for name in ("blended", "ratio"):
        assert np.allclose(values[name]["area"], values["fit"]["area"],
                           rtol=1e-12, atol=0)


def fit_voronoi_blended(surface_curvature, path):
    """The csv tables of fitted, voronoi and blended on one surface file."""
    values = {}
    for name, options in (("fit", FITTED), ("voronoi", VORONOI),
                          ("blended", BLENDED)):
        code, out, csv = surface_curvature(path, *options)
        assert code == 0, out
        values[name] = csv
    return values


def open_cylinder(n_theta=20, n_x=50, length=5.0):
    """An open cylinder of radius 1, quads, its rims open boundaries."""
    theta = 2 * np.pi * np.arange(n_theta) / n_theta
    x = np.linspace(0.0, length, n_x + 1)
    points = [(xi, np.cos(t), np.sin(t)) for xi in x for t in theta]
    return surfaces.Mesh(points, surfaces._grid_quads(n_x + 1, n_theta,
                                                      periodic_b=True))


def test_rings_cut_by_a_boundary(surface_curvature, tmp_path):
    """Next to a rim the rings are one-sided by construction, which the
    indicator would read as irregularity: where rings 0-2 reach an open
    boundary w_r = 0.  On an open cylinder of 20 quads around the cotangent
    (voronoi) is exact (|H| = 1/2 to round-off) and the fit 2.5 % off in
    the row next to the rim (measured 0.51254): the blend is voronoi's
    value at every point, rims included (1e-12)."""
    path = str(tmp_path / "cylinder.obj")
    open_cylinder().write_obj(path, precision=17)
    values = fit_voronoi_blended(surface_curvature, path)
    x = values["blended"]["x"]
    next_to_rim = np.isclose(x, 0.1)
    assert np.abs(np.abs(values["fit"]["H"][next_to_rim]) - 0.5).max() > 0.01
    np.testing.assert_allclose(values["blended"]["H"], values["voronoi"]["H"],
                               rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(np.abs(values["blended"]["H"]), 0.5,
                               rtol=1e-12)


def test_rows_next_to_a_snapped_rim(surface_curvature, tmp_path):
    """In the rows next to the rims of a snapped open cylinder (R = 1, the
    accuracy benchmark's level 1, 4312 points) the cotangent's error lies
    in the curvature along the axis: k2 = 0 is off, k1 is not, so its H
    is off (measured 0.25 % at most) while k1^2 + k2^2 is exact to 1e-5,
    and so it was the value of the blend when the estimates were compared
    by their total curvature alone.  They are compared by H^2 too
    (curvatureKernels::comparedCurvatures): the blend's H is within
    1.2e-3 of 1/2 at every interior point (measured 8.6e-4; the fit's
    2.0e-4), and its total curvature within 6e-4 of 1 (measured 2.5e-4;
    the fit's 4.0e-4, voronoi's 9e-6), so the larger tolerance of each
    says the blend is not worse than its worse part."""
    path = str(tmp_path / "cylinder.obj")
    meshes.snapped(1, str(tmp_path), True).write_obj(path, precision=17)
    values = fit_voronoi_blended(surface_curvature, path)
    z = values["blended"]["z"]
    interior = np.abs(z) < np.abs(z).max() - 1e-9
    H = {name: np.abs(csv["H"][interior]) for name, csv in values.items()}
    assert np.abs(H["voronoi"] - 0.5).max() > 2e-3 * 0.5, \
        "the cotangent's H is no longer off next to the rim"
    assert np.abs(H["blended"] - 0.5).max() < 1.2e-3 * 0.5
    total = values["blended"]["totalCurvature"][interior]
    assert np.abs(total - 1).max() < 6e-4


def bump_sheet(n_floor=12, n_bump=24, n_span=8, radius=0.908):
    """bumpChannel's floor and bump, finer: flat from x = 0 to 1 and 2 to
    3, between them the arc of radius R through (1, 0) and (2, 0) (creases
    of asin(0.5/R) = 33.4 degrees at x = 1 and 2), z from 0 to 1; quads
    (n_floor, n_bump, n_floor cells along x, n_span along z)."""
    half = np.arcsin(0.5 / radius)
    centre = -np.sqrt(radius**2 - 0.25)
    angles = np.linspace(-half, half, n_bump + 1)
    xs = np.concatenate([np.linspace(0, 1, n_floor + 1)[:-1],
                         1.5 + radius * np.sin(angles),
                         np.linspace(2, 3, n_floor + 1)[1:]])
    ys = np.concatenate([np.zeros(n_floor),
                         centre + radius * np.cos(angles),
                         np.zeros(n_floor)])
    zs = np.linspace(0, 1, n_span + 1)
    points = [(x, y, z) for x, y in zip(xs, ys) for z in zs]
    return surfaces.Mesh(points, surfaces._grid_quads(len(xs), n_span + 1))


def test_rings_reaching_a_crease(surface_curvature, tmp_path):
    """Where the fit's rings reach a feature (the creases of a bump on a
    floor, 33.4 degrees) the fit spans the crease and its ring is bent,
    not irregular: there the blend is the cotangent's (voronoi's) value,
    which is exact on the bump's side (k1^2 + k2^2 = 1/R^2, one row from
    the crease, off the rims: its faces lie on one side), where the fit
    is off by more
    than 30 % (measured: up to 4 times 1/R^2 on bumpChannel).  The
    points 3 rings and more from a crease are the blend's own (w_r from
    the indicator)."""
    radius = 0.908
    path = str(tmp_path / "bump.obj")
    bump_sheet(radius=radius).write_obj(path, precision=17)
    values = fit_voronoi_blended(surface_curvature, path)
    x = values["blended"]["x"]
    xs = np.unique(np.round(x, 12))
    crease = np.flatnonzero(np.isclose(xs, 1.0))[0]
    within = np.isin(np.round(x, 12), xs[crease - 3:crease + 4])
    z = values["blended"]["z"]
    bump_row = np.isclose(x, xs[crease + 1]) & (z > 1e-9) & (z < 1 - 1e-9)
    exact = 1 / radius**2
    assert np.abs(values["fit"]["totalCurvature"][bump_row] / exact
                  - 1).max() > 0.3
    np.testing.assert_allclose(
        values["voronoi"]["totalCurvature"][bump_row], exact, rtol=1e-3)
    np.testing.assert_allclose(values["blended"]["H"][within],
                               values["voronoi"]["H"][within],
                               rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(values["blended"]["K"][within],
                               values["voronoi"]["K"][within],
                               rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("options", [BLENDED, SMOOTH, SMOOTH_DEGREE_FIVE],
                         ids=["default", "transition", "degree5"])
@pytest.mark.parametrize("kind", sorted(MESHES))
def test_gradient_matches_finite_differences(surface_curvature, tmp_path,
                                             kind, options):
    """The reverse sweep (the fit's and the cotangent's seeded by w and
    1 - w, and dC/dw through the ring entries, H_cot, K_cot and n_M)
    against central differences (1e-6 of max |dC/dx|, as every
    estimator), with the default weight and with a transition over every
    point, on jittered triangles, quads, polygons and an open saddle."""
    # With degree 5 on the triangles (an icosphere of 162 points, whose 3
    # rings span much of it) the weights turn over faster still: the
    # differences' truncation error goes with the step squared (measured
    # 1.8e-5 at 1e-6, 1.8e-7 at 1e-7, 2.3e-7 at 3e-8, where round-off
    # takes over; the other meshes pass at 1e-6 and reach their round-off
    # below it), so they take 1e-7
    small = options is SMOOTH_DEGREE_FIVE and kind == "triangles"
    step = {"step": 1e-7} if small else {}
    worst = check_gradient(surface_curvature, tmp_path, MESHES[kind](),
                           options, **step)
    assert worst <= FD_RTOL, worst


def test_gradient_half_sphere_symmetry(tmp_path, env):
    """Rings mirrored across a symmetryPlane enter the weight: their
    adjoint reaches the wall's points near the plane."""
    from test_patchEdges import half_sphere_case, patch_points
    from foamcase import read_points
    case = half_sphere_case(tmp_path, env)
    wall, _ = patch_points(case, "originalPatch")
    points = read_points(case)
    near_plane = wall[points[wall, 2] < 0.3]
    worst = check_case_gradient(case, env, "(originalPatch)", near_plane,
                                options=SMOOTH)
    assert worst <= FD_RTOL, worst


def test_serial_equals_parallel(tmp_path, env):
    """patchCurvature -estimator blended (with a transition over every
    point): mpirun -np 2 gives the serial constraint and dC/dx to
    PARALLEL_RTOL."""
    check_serial_equals_parallel(tmp_path, env, SMOOTH)


def bent_refined_crease():
    """tests/meshes/refined_crease.obj (the planes z = 0 and y = 0 meeting
    along the x axis, cells refined twice next to the crease) bent by
    y, z += f(x), f = 0.16 cos(2.5 (x - 0.6)): two cylinders over the
    curve (x, f(x)) (not a polynomial, which the fits would represent
    exactly), K = 0 and k1^2 + k2^2 = kappa^2, kappa = f''/(1 + f'^2)^1.5,
    meeting at a crease of about 90 degrees; and the curvature."""
    mesh = surfaces.read_obj(os.path.join(MESH_DIR, "refined_crease.obj"))
    points = np.array(mesh.points, dtype=float)
    phase = 2.5 * (points[:, 0] - 0.6)
    points[:, 1] += 0.16 * np.cos(phase)
    points[:, 2] += 0.16 * np.cos(phase)
    return mesh, surfaces.Mesh(points, mesh.faces)


def bent_refined_crease_curvature(x):
    """kappa of bent_refined_crease at x."""
    phase = 2.5 * (x - 0.6)
    return -np.cos(phase) / (1 + (0.4 * np.sin(phase))**2)**1.5


def test_fit_of_one_side_next_to_a_crease(surface_curvature, tmp_path):
    """Where the cotangent's area has shrunk (q < areaUpper) or gone
    (obtuse fans of cells refined next to a crease, as dynamicRefineFvMesh
    leaves them) and the fit's rings reach the crease, the fit is of the
    rings up to the first on the crease: of one side.  On the planes every
    point off the crease has H = K = 0 to round-off (across the crease the fit
    gave total curvature 48.7 at (0.59375, 0, 0.0625) and the constraint
    without creases 2.17).  Bent into cylinders the points off the
    crease, its hanging nodes and the cut edges are within 0.75 of
    kappa^2 (about 1: the cotangent's error at the obtuse fans that keep
    it, 0.707 measured; the point above within 5e-3, 0.99797 against
    0.99964, where the fit across the crease gave 55.2) and their RMSE
    below 0.2 (0.136; before 2.84)."""
    planar, bent = bent_refined_crease()
    planar_path = os.path.join(MESH_DIR, "refined_crease.obj")
    code, out, table = surface_curvature(planar_path, *BLENDED,
                                         "-excludeFeatures")
    assert code == 0, out
    flags = table["flags"].astype(int)
    off_crease = flags & ((1 << 11) | (1 << 13)) == 0
    # Round-off: of the fits at the cut edges' points (H 5e-37), of K's
    # angle defect there (2e-13 to 9e-12)
    assert np.abs(table["H"][off_crease]).max() < 1e-12
    assert np.abs(table["K"][off_crease]).max() < 1e-10

    path = str(tmp_path / "bent.obj")
    bent.write_obj(path, precision=17)
    code, out, table = surface_curvature(path, *BLENDED)
    assert code == 0, out
    flags = table["flags"].astype(int)
    interior = flags & ((1 << 0) | (1 << 11) | (1 << 13)) == 0
    kappa = bent_refined_crease_curvature(table["x"])
    error = np.abs(table["totalCurvature"] - kappa**2)[interior]
    assert error.max() < 0.75, error.max()
    assert np.sqrt(np.mean(error**2)) < 0.2
    point = np.flatnonzero(np.all(np.isclose(
        np.array(planar.points), [0.59375, 0, 0.0625]), axis=1))
    assert abs(table["totalCurvature"][point[0]]
               - kappa[point[0]]**2) < 5e-3


def test_gradient_of_a_fit_of_one_side(surface_curvature, tmp_path):
    """The reverse sweep of a fit of one side (fitted::ringLimits) against
    central differences (step 1e-7, within 1e-5 of the derivative), at
    the points next to the crease of the bent refined walls where the
    blend takes it: (0.59375, 0, 0.0625), whose cotangent area is
    negative, along z, and (0.59375, 0.0625, 0), whose area ratio is
    below areaUpper, along y.  Along x (the chords of the hanging nodes)
    the file's topology changes within 1e-7 (surfaceCurvature finds the
    hanging nodes again in each perturbed file; a run keeps its
    surface's), and at x itself the value has a kink (measured: the
    forward difference is the adjoint's 14.6307, the backward one
    14.570)."""
    planar, bent = bent_refined_crease()
    path = str(tmp_path / "bent.obj")
    bent.write_obj(path, precision=17)
    _, table = constraint(surface_curvature, path,
                          BLENDED + ["-sensitivities"], csv=True)
    step = 1e-7
    for position, c in (([0.59375, 0, 0.0625], 2), ([0.59375, 0.0625, 0], 1)):
        k = np.flatnonzero(np.all(np.isclose(np.array(planar.points),
                                             position), axis=1))[0]
        values = []
        for sign in (1, -1):
            points = np.array(bent.points, dtype=float)
            points[k, c] += sign * step
            surfaces.Mesh(points, bent.faces).write_obj(path, precision=17)
            values.append(constraint(surface_curvature, path, BLENDED)[0])
        difference = (values[0] - values[1]) / (2 * step)
        adjoint = table["dCd" + "xyz"[c]][k]
        assert abs(difference - adjoint) <= 1e-5 * abs(adjoint), \
            (position, difference, adjoint)
