# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad input and hard-but-valid geometry through surfaceCurvature.

Bad input must end with a non-zero exit code (returncode > 0: an exit, not a
signal; a negative returncode is a crash), a message saying what is wrong,
and no core dump.  Hard geometry must run (exit 0) with finite csv values,
a finite constraint value and the expected flag counts.
"""

import os
import re
import shutil
import subprocess

import numpy as np
import pytest

import surfaces
from conftest import (SCHEMES, constraint_value, flagged_counts, write_obj)
from foamcase import (dat_file, extruded_case, read_dat, read_internal_field,
                      read_points, run, write_binary_points)


def assert_clean_failure(rc, out, *phrases):
    """Exit code > 0 (not a signal), no stack trace, message contains one
    of `phrases` (case-insensitive)."""
    assert rc > 0, f"returncode {rc} (negative = killed by signal):\n{out}"
    assert "sigHandler" not in out and "printStack" not in out, out
    assert any(p.lower() in out.lower() for p in phrases), out


def write_text(path, text):
    with open(path, "w") as f:
        f.write(text)
    return str(path)


def star(tmp_dir):
    return write_obj(surfaces.uv_star(6, 0.1), tmp_dir / "star.obj")


def test_missing_file(surface_curvature, tmp_dir):
    rc, out, _ = surface_curvature(tmp_dir / "missing.obj")
    assert_clean_failure(rc, out, "missing.obj")
    assert not os.path.exists(tmp_dir / "core")


def test_garbage_obj(surface_curvature, tmp_dir):
    """Text that is no OBJ: read as an empty surface -> 'no faces'."""
    path = write_text(tmp_dir / "garbage.obj", "this is not a surface\n")
    rc, out, _ = surface_curvature(path)
    assert_clean_failure(rc, out, "no faces", "garbage")


def test_garbage_stl(surface_curvature, tmp_dir):
    """Random bytes with an .stl name: the STL reader's error, exit 1."""
    rng = np.random.default_rng(1)
    path = tmp_dir / "garbage.stl"
    path.write_bytes(rng.integers(0, 256, 300, dtype=np.uint8).tobytes())
    rc, out, _ = surface_curvature(path)
    assert_clean_failure(rc, out, "error")


def test_unknown_extension(surface_curvature, tmp_dir):
    """A readable file of an unknown format: message lists the valid types."""
    path = write_text(tmp_dir / "surface.xyz", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                      "f 1 2 3\n")
    rc, out, _ = surface_curvature(path)
    assert_clean_failure(rc, out, "xyz", "extension")


def test_directory_as_input(surface_curvature, tmp_dir):
    """A directory with a surface's name is not readable as a surface."""
    os.mkdir(tmp_dir / "dir.obj")
    rc, out, _ = surface_curvature(tmp_dir / "dir.obj")
    assert_clean_failure(rc, out, "dir.obj")


def test_unknown_scheme(surface_curvature, tmp_dir):
    """The message names the bad scheme and lists all valid ones."""
    rc, out, _ = surface_curvature(star(tmp_dir), "-scheme", "cotan")
    assert_clean_failure(rc, out, "cotan")
    for scheme in SCHEMES:
        assert scheme in out, out


@pytest.mark.parametrize("p", ["0", "-1", "-0.5"])
def test_p_not_positive(surface_curvature, tmp_dir, p):
    rc, out, _ = surface_curvature(star(tmp_dir), "-p", p)
    assert_clean_failure(rc, out, "p")
    assert "Constraint value" not in out


def test_p_not_a_number(surface_curvature, tmp_dir):
    rc, out, _ = surface_curvature(star(tmp_dir), "-p", "three")
    assert_clean_failure(rc, out, "three", "read")


@pytest.mark.parametrize("option, value", [
    ("-p", "nan"), ("-p", "inf"), ("-p", "-inf"), ("-featureAngle", "nan"),
    ("-minRadius", "inf")])
def test_option_not_finite(surface_curvature, tmp_dir, option, value):
    """A number option that spells nan or inf: a clear error, not the
    floating-point exception OpenFOAM v1912's readDouble stops on."""
    rc, out, _ = surface_curvature(star(tmp_dir), option, value)
    assert_clean_failure(rc, out, "not a finite number")
    assert "Constraint value" not in out


@pytest.mark.parametrize("coeffs", ["{foo 3;}", "{rings 2;}"])
def test_cotangent_takes_no_coefficients(surface_curvature, tmp_dir, coeffs):
    """-estimatorCoeffs with the cotangent: an error naming the scheme
    entry (the entries went into a cotangentCoeffs nobody reads)."""
    rc, out, _ = surface_curvature(star(tmp_dir), "-estimator", "cotangent",
                                   "-estimatorCoeffs", coeffs)
    assert_clean_failure(rc, out, "no coefficients")
    assert "scheme" in out and "Constraint value" not in out


def test_bad_aggregate(surface_curvature, tmp_dir):
    rc, out, _ = surface_curvature(star(tmp_dir), "-aggregate", "edges")
    assert_clean_failure(rc, out, "edges")


@pytest.mark.parametrize("text", ["", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"],
                         ids=["emptyFile", "pointsNoFaces"])
def test_empty_surface(surface_curvature, tmp_dir, text):
    rc, out, _ = surface_curvature(write_text(tmp_dir / "empty.obj", text))
    assert_clean_failure(rc, out, "no faces", "empty")


@pytest.mark.parametrize("estimator", ["cotangent", "fitted", "blended"])
@pytest.mark.parametrize("token", ["nan", "inf"])
def test_non_finite_coordinates(surface_curvature, tmp_dir, token, estimator):
    """An OBJ with a 'nan'/'inf' coordinate: clean exit > 0 with a message,
    with every estimator (the k-ring neighbourhoods of the fits compare no
    non-finite distance: that trapped as a floating-point exception).

    The utility checks for non-finite points itself (message 'non-finite
    coordinates'); OpenFOAM's reader may refuse first, also acceptable, but
    a floating-point-exception signal is not.
    """
    path = write_text(tmp_dir / "nan.obj", f"v 0 0 0\nv 1 0 {token}\n"
                      "v 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n")
    rc, out, _ = surface_curvature(path, "-estimator", estimator)
    assert_clean_failure(rc, out, "non-finite", token, "error")


@pytest.mark.parametrize("options", [
    ("-estimator", "blended"), ("-estimator", "fitted"),
    ("-estimator", "fitted", "-estimatorCoeffs", "{degree 3;}"),
    ("-scheme", "voronoi"), ("-estimator", "blended", "-sensitivities")],
    ids=["blended", "fitted", "fittedDegree3", "voronoi",
         "blendedSensitivities"])
def test_non_finite_point_of_a_sphere(surface_curvature, tmp_dir, options):
    """The 642-point icosphere with one NaN coordinate (OBJ 'nan'; its
    reader refuses 'inf'): the utility's message with every estimator.
    The fits of the points around it (their rings hold it) are over the
    other samples: before, the jet fit's assembly trapped as a
    floating-point exception (exit 136) with the default and fitted."""
    mesh = surfaces.icosphere(3)
    mesh.points[100, 1] = np.nan
    path = write_obj(mesh, tmp_dir / "sphere.obj")
    rc, out, _ = surface_curvature(path, *options)
    assert_clean_failure(rc, out, "1 points with non-finite coordinates "
                         "(the first is point 100)")


@pytest.fixture(scope="module")
def sphere_with_a_nan(tmp_path_factory, env):
    """The icosphere(3) case (extruded) with a NaN coordinate at a point
    of its wall, in binary points."""
    case = extruded_case(tmp_path_factory.mktemp("nan"), "sphere",
                         surfaces.icosphere(3), env)
    points = read_points(case)
    points[100, 1] = np.nan
    write_binary_points(case, points)
    return case


@pytest.mark.parametrize("estimator", ["blended", "fitted", "cotangent"])
def test_non_finite_point_in_the_function_object(sphere_with_a_nan, env,
                                                 estimator):
    """The function object (postProcess) on a wall with a NaN point: the
    run ends normally, the point is flagged nonFinite and out, the
    warning says so, and the constraint and every written field are
    finite (the rest of the unit sphere: within 5e-3 of 2, fitted's fits
    beside the hole, over the samples left, giving 1.997).  OpenFOAM's own mesh
    constructor traps the NaN (boundBox) where floating-point errors
    trap, so this runs with FOAM_SIGFPE false, as such a mesh can only
    be read there."""
    case = sphere_with_a_nan
    shutil.rmtree(os.path.join(case, "postProcessing"), ignore_errors=True)
    func = f"patchCurvature(originalPatch,estimator={estimator})"
    _, out = run(["postProcess", "-func", func], case,
                 dict(env, FOAM_SIGFPE="false"))
    assert "nonFinite 1" in out, out
    rows, _ = read_dat(dat_file(case))
    assert rows[-1]["n(nonFinite)"] == 1
    assert rows[-1]["constraint"] == pytest.approx(2, abs=5e-3)
    written = [f for f in os.listdir(os.path.join(case, "0"))
               if f.startswith("patchCurvature")]
    assert len(written) >= 14, written
    for name in written:
        values = read_internal_field(os.path.join(case, "0", name))
        assert np.all(np.isfinite(values)), name


# ---------------------------------------------------------------------------
# Hard but valid geometry
# ---------------------------------------------------------------------------

def check_valid_run(run, path, scheme="SGAC", *options):
    """Run; assert exit 0, finite csv and constraint; return flag counts."""
    rc, out, csv = run(path, "-scheme", scheme, *options)
    assert rc == 0, out
    for name, values in csv.items():
        assert np.all(np.isfinite(values)), (name, out)
    assert np.isfinite(constraint_value(out)), out
    return flagged_counts(out), csv, out


@pytest.mark.parametrize("scheme", SCHEMES)
def test_zero_area_face(surface_curvature, tmp_dir, scheme):
    """A sliver (a, m, b) with m the midpoint of the boundary edge a-b: its
    3 points are 'degenerate'; m, in no other face, has A_M = 0 and is
    'nonPositiveArea'; the constraint value is that of the mesh without it
    (degenerate points are excluded; boundary points too here, a and b
    being boundary points of the mesh without it)."""
    mesh = surfaces.saddle(4)
    a, b = mesh.faces[0][0], mesh.faces[0][1]
    points = np.vstack([mesh.points, 0.5 * (mesh.points[a] + mesh.points[b])])
    sliver = surfaces.Mesh(points, mesh.faces + [[a, len(points) - 1, b]])
    flags, csv, out = check_valid_run(
        surface_curvature, write_obj(sliver, tmp_dir / "z.obj"), scheme,
        "-excludeBoundary")
    assert flags["degenerate"] == 3
    assert flags["nonPositiveArea"] == 1
    assert "Degenerate points touch a face of zero area" in \
        " ".join(out.split())
    assert "which collapseEdges removes" in " ".join(out.split())
    assert csv["H"][-1] == 0 and csv["K"][-1] == 0
    _, _, ref_out = check_valid_run(
        surface_curvature, write_obj(mesh, tmp_dir / "ref.obj"), scheme,
        "-excludeBoundary")
    assert constraint_value(out) == pytest.approx(constraint_value(ref_out),
                                                  rel=1e-12)


def test_non_manifold_edge(surface_curvature, tmp_dir):
    """A third face on an interior edge of a saddle: the edge's 2 points are
    'nonManifold'; boundary counts as in Python (edges with one face)."""
    mesh = surfaces.saddle(4)
    e0, e1 = mesh.faces[4][0], mesh.faces[4][1]
    points = np.vstack([mesh.points, [0.0, 0.0, 1.0]])
    nm = surfaces.Mesh(points, mesh.faces + [[e0, e1, len(points) - 1]])
    assert nm.edge_face_counts()[tuple(sorted((e0, e1)))] == 3
    flags, _, _ = check_valid_run(surface_curvature,
                                  write_obj(nm, tmp_dir / "nm.obj"))
    assert flags["nonManifold"] == 2
    assert flags["boundary"] == int(nm.boundary_points().sum())


def test_duplicate_point_unused(surface_curvature, tmp_dir):
    """A copy of point 0 used by no face: 1 'isolated' point, H = K = 0
    there, the rest as without it."""
    mesh = surfaces.icosphere(2)
    dup = surfaces.Mesh(np.vstack([mesh.points, mesh.points[:1]]), mesh.faces)
    flags, csv, _ = check_valid_run(surface_curvature,
                                    write_obj(dup, tmp_dir / "d.obj"))
    assert flags["isolated"] == 1 and flags["boundary"] == 0
    assert csv["H"][-1] == 0 and csv["K"][-1] == 0
    assert np.all(csv["H"][:-1] > 0.9)


def test_duplicate_point_used(surface_curvature, tmp_dir):
    """One face uses a copy of point 0 (same coordinates): the surface is
    cut there, so both copies and the face's 2 other points are on boundary
    edges (4 boundary points, as Python counts)."""
    mesh = surfaces.icosphere(2)
    faces = [list(f) for f in mesh.faces]
    n = len(mesh.points)
    for f in faces:
        if 0 in f:
            f[f.index(0)] = n
            break
    dup = surfaces.Mesh(np.vstack([mesh.points, mesh.points[:1]]), faces)
    flags, _, _ = check_valid_run(surface_curvature,
                                  write_obj(dup, tmp_dir / "d2.obj"))
    assert flags["boundary"] == int(dup.boundary_points().sum()) == 4


UNMERGED = "lie on another point of the surface's edge"


def unjoined(mesh, faces_apart):
    """The mesh with each face of faces_apart given its own copies of its
    vertices (the points they had stay, used by the other faces or by
    none)."""
    points, faces = [np.asarray(mesh.points)], []
    n = len(mesh.points)
    for i, f in enumerate(mesh.faces):
        if i in faces_apart:
            points.append(np.asarray(mesh.points)[list(f)])
            faces.append(list(range(n, n + len(f))))
            n += len(f)
        else:
            faces.append(list(f))
    return surfaces.Mesh(np.vstack(points), faces)


def test_triangle_soup_warns_and_merges(surface_curvature, tmp_dir, env):
    """A unit icosphere whose every triangle has its own three vertices:
    each face is a surface of its own and the constraint is 0 where the
    sphere's is 2 (k1^2 + k2^2 = 2/R^2).  One warning counts the copies
    (every used point) and gives the surfacePointMerge command; run as
    printed, it joins them and the merged file gives the sphere's value
    (to the 1e-6 of the merge's written digits)."""
    mesh = surfaces.icosphere(3)
    corners = np.asarray(mesh.faces).reshape(-1)
    soup = surfaces.Mesh(np.asarray(mesh.points)[corners],
                         np.arange(len(corners)).reshape(-1, 3).tolist())
    path = write_obj(soup, tmp_dir / "soup.obj")
    rc, out, _ = surface_curvature(path, csv=False)
    assert rc == 0, out
    assert out.count(UNMERGED) == 1, out
    text = " ".join(out.split())
    n = 3 * len(mesh.faces)
    assert f"{n} of {n} points" in text, text
    command = re.search(r'e\.g\. (surfacePointMerge "[^"]+" \S+ \S+)',
                        text).group(1).replace('"', "").split()
    assert abs(constraint_value(out)) < 1e-6
    subprocess.run(command, cwd=tmp_dir, env=env, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    rc, merged_out, _ = surface_curvature(tmp_dir / command[-1], csv=False)
    _, sphere_out, _ = surface_curvature(
        write_obj(mesh, tmp_dir / "sphere.obj"), csv=False)
    assert rc == 0 and UNMERGED not in merged_out and UNMERGED not in \
        sphere_out
    assert constraint_value(merged_out) == pytest.approx(
        constraint_value(sphere_out), rel=1e-6)
    assert constraint_value(sphere_out) == pytest.approx(2, rel=1e-3)


def test_parts_exported_apart_warn_at_their_seam(surface_curvature,
                                                 tmp_dir):
    """The icosphere's upper faces with vertices of their own: the copies
    are the two of each equator point (a point of an upper and a lower
    face), as Python counts them."""
    mesh = surfaces.icosphere(2)
    points = np.asarray(mesh.points)
    upper = {i for i, f in enumerate(mesh.faces)
             if points[list(f)].mean(axis=0)[2] > 0}
    seam = {p for i, f in enumerate(mesh.faces) if i in upper for p in f} \
        & {p for i, f in enumerate(mesh.faces) if i not in upper for p in f}
    # the upper part as one piece (its own vertices shared among its faces)
    apart = unjoined(mesh, upper)
    copy = {}
    faces = []
    for i, f in enumerate(apart.faces):
        if i in upper:
            f = [copy.setdefault(tuple(apart.points[p]), p) for p in f]
        faces.append(f)
    rc, out, _ = surface_curvature(
        write_obj(surfaces.Mesh(apart.points, faces), tmp_dir / "apart.obj"),
        csv=False)
    assert rc == 0 and out.count(UNMERGED) == 1, out
    assert f"{2 * len(seam)} of " in " ".join(out.split())
    _, joined, _ = surface_curvature(write_obj(mesh, tmp_dir / "s.obj"),
                                     csv=False)
    assert UNMERGED not in joined


@pytest.mark.parametrize("include", [False, True])
def test_open_surface(surface_curvature, tmp_dir, include):
    """Open saddle 6x6: 20 boundary points flagged; -excludeBoundary changes
    the constraint value (the boundary points, which enter by default with
    their one-sided estimates, then stay out)."""
    mesh = surfaces.saddle(6)
    path = write_obj(mesh, tmp_dir / "open.obj")
    flags, _, out = check_valid_run(surface_curvature, path)
    assert flags["boundary"] == int(mesh.boundary_points().sum()) == 20
    if include:
        rc, out_b, _ = surface_curvature(path, "-scheme", "SGAC",
                                         "-excludeBoundary")
        assert rc == 0, out_b
        value = constraint_value(out_b)
        assert np.isfinite(value) and value != constraint_value(out)


@pytest.mark.parametrize("scheme", SCHEMES)
def test_valence_three(surface_curvature, tmp_dir, scheme):
    """Regular tetrahedron: every point has 3 neighbours -> 4 'lowValence'
    points, values finite; by symmetry all four points have the same H > 0
    and K = (2 pi - 3 pi/3) / A_M > 0."""
    tet = surfaces.Mesh([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]],
                        [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])
    flags, csv, _ = check_valid_run(surface_curvature,
                                    write_obj(tet, tmp_dir / "tet.obj"),
                                    scheme)
    assert flags["lowValence"] == 4
    assert np.all(csv["H"] > 0) and np.all(csv["K"] > 0)
    assert np.ptp(csv["H"]) < 1e-12 * abs(csv["H"][0])


@pytest.mark.parametrize("estimator", ["blended", "fitted", "cotangent"])
@pytest.mark.parametrize("height", [1e-78, 1e-79, 1e-80, 1e-171])
def test_flat_wall_with_round_off_heights(surface_curvature, tmp_dir,
                                          estimator, height):
    """A flat wall of jittered quads whose heights are round-off, as
    snappyHexMesh leaves them (z of 1e-171 on the ground of the stock
    windAroundBuildings tutorial): the default estimator's weight met
    squares of such curvatures as denormals (heights of 1e-79: D^2 of
    1e-316), and their quotient overflowed, which OpenFOAM traps (exit by
    SIGFPE).  The run must finish, value and gradient, with curvatures
    of the heights' order."""
    rng = np.random.default_rng(1)
    n = 5
    u, v = np.meshgrid(np.arange(n + 1.0), np.arange(n + 1.0))
    points = np.c_[u.ravel() + 0.3 * rng.random(u.size),
                   v.ravel() + 0.3 * rng.random(u.size),
                   height * rng.uniform(-1, 1, u.size)]
    faces = [[j * (n + 1) + i, j * (n + 1) + i + 1,
              (j + 1) * (n + 1) + i + 1, (j + 1) * (n + 1) + i]
             for j in range(n) for i in range(n)]
    path = write_obj(surfaces.Mesh(points, faces), tmp_dir / "flat.obj")
    rc, out, csv = surface_curvature(path, "-estimator", estimator,
                                     "-sensitivities")
    assert rc == 0, out
    for name in ("H", "K", "totalCurvature"):
        assert np.all(np.isfinite(csv[name])), (name, out)
    assert np.abs(csv["H"]).max() < 1e3 * height, out
    assert 0 <= constraint_value(out) <= 1e6 * height**2, out


def zero_thickness_blade(angle, n=8):
    """A plate of zero thickness, as a baffle or a blade's edge meshed on
    both sides: the unit square z = 0 as an upper sheet (normal +z) and a
    lower one (normal -z), n x n quads each, sharing the n + 1 points of
    the edge y = 1 where the wall folds back on itself; turned by angle
    [deg] about the axis (1, 2, 3)."""
    index = {}
    points = []

    def point(side, i, j):
        key = ("edge" if j == n else side, i, j)
        if key not in index:
            index[key] = len(points)
            points.append((i / n, j / n, 0.0))
        return index[key]

    faces = []
    for i in range(n):
        for j in range(n):
            upper = [point("upper", i, j), point("upper", i + 1, j),
                     point("upper", i + 1, j + 1), point("upper", i, j + 1)]
            lower = [point("lower", i, j), point("lower", i + 1, j),
                     point("lower", i + 1, j + 1), point("lower", i, j + 1)]
            faces += [upper, lower[::-1]]
    axis = np.array([1.0, 2.0, 3.0]) / np.sqrt(14.0)
    cross = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]],
                      [-axis[1], axis[0], 0]])
    t = np.radians(angle)
    rotation = np.eye(3) + np.sin(t) * cross + (1 - np.cos(t)) * cross @ cross
    return surfaces.Mesh(np.array(points) @ rotation.T, faces)


@pytest.mark.parametrize("options", [[], ["-scheme", "SGAC"]],
                         ids=["default", "SGAC"])
def test_folded_wall_is_flagged(surface_curvature, tmp_dir, options):
    """Where the wall folds back on itself (a zero-thickness blade's edge)
    the faces' area vectors cancel: their sum is round-off, whose direction
    is no normal.  The edge's 9 points are flagged folded and left out, so
    the constraint of the (planar) blade is 0 to round-off at every
    orientation; before, it was 0, 0.131, 7.10 and 20.2 at 0, 10, 23 and
    45 degrees (SGAC: 0, 23.1, 5.57, 7.95), the edge's points taking H of
    either sign from the round-off, or flagged nonPositiveArea where the
    sum was exactly zero (mixerVesselAMI2D's blade tips as its rotor
    turned)."""
    for angle in (0, 10, 23, 45):
        path = write_obj(zero_thickness_blade(angle),
                         tmp_dir / f"blade{angle}.obj")
        code, out, _ = surface_curvature(path, *options, csv=False)
        assert code == 0, out
        assert constraint_value(out) < 1e-20, (angle, out)
        counts = flagged_counts(out)
        assert counts["folded"] == 9, (angle, counts)
        assert counts["nonPositiveArea"] == 0, (angle, counts)
