# SPDX-License-Identifier: GPL-3.0-or-later
"""Polygons of CFD walls: hanging nodes, non-convex faces.

- a flat wall of a 2:1 refined quad grid (pentagons and hexagons with
  hanging nodes, collinear and off-line, dented faces), tilted in space;
- a sphere of radius 1 snapped by snappyHexMesh from the dictionaries in
  tests/cases/snappedSphere (surface level 2-3: 4- 5- and 6-point faces);
- a cylinder of radius 1 with one hanging node (on the chord, and snapped
  onto the cylinder).
"""

import os
import pathlib
import shutil

import numpy as np
import pytest

import surfaces
import foamcase as pc
from conftest import write_obj


# ---------------------------------------------------------------------------
# A flat wall of hanging-node polygons
# ---------------------------------------------------------------------------

def quadtree_wall(cells):
    """Flat quadtree mesh in the z = 0 plane from cells (x, y, size), in
    units of the fine cell: (points, faces, index of each corner).  A
    face's points are every cell corner on its boundary, counter-clockwise,
    so a cell next to smaller ones gets hanging nodes."""
    corners = sorted({(x + dx, y + dy) for x, y, s in cells
                      for dx in (0, s) for dy in (0, s)})
    index = {c: i for i, c in enumerate(corners)}
    faces = []
    for x, y, s in cells:
        ring = []
        # bottom, right, top, left edges, each without its end point
        for (x0, y0), (dx, dy) in (((x, y), (1, 0)), ((x + s, y), (0, 1)),
                                   ((x + s, y + s), (-1, 0)),
                                   ((x, y + s), (0, -1))):
            for t in range(s):
                c = (x0 + t * dx, y0 + t * dy)
                if c in index:
                    ring.append(index[c])
        faces.append(ring)
    return np.array([[x, y, 0.0] for x, y in corners]), faces, index


def refined_grid(coarse, fine):
    """Flat quadtree mesh of 2x2 cells at `coarse` and 1x1 cells at `fine`
    (lower-left corners): a coarse cell next to fine ones gets hanging
    nodes (5 or 6 points)."""
    cells = [(x, y, 2) for x, y in coarse] + [(x, y, 1) for x, y in fine]
    points, faces, _ = quadtree_wall(cells)
    return surfaces.Mesh(points, faces)


def flat_polygon_wall():
    """8 x 8 fine units: coarse cells left, a fine column at x = 6..8 and
    two refined coarse cells, so there are pentagons and hexagons with
    hanging nodes on one side, on opposite sides and on adjacent sides.
    Some hanging nodes are moved in the plane: one off the line outwards
    (a convex pentagon), three inwards (a dented pentagon, hexagon and
    heptagon: non-convex).  Then the plane is tilted."""
    coarse = [(x, y) for x in (0, 2, 4) for y in (0, 2, 4, 6)
              if (x, y) not in ((2, 2), (4, 4))]
    fine = [(x, y) for x in (6, 7) for y in range(8)]
    fine += [(x + dx, y + dy) for x, y in ((2, 2), (4, 4))
             for dx in (0, 1) for dy in (0, 1)]
    mesh = refined_grid(coarse, fine)
    P = mesh.points
    moves = {(6, 1): (0.1, 0.0),     # off the line, pentagon stays convex
             (3, 2): (0.0, -0.1),    # into its pentagon: dented pentagon
             (6, 7): (-0.15, 0.0),   # into its hexagon: dented hexagon
             (6, 3): (-0.1, 0.0)}    # into its heptagon: dented heptagon
    for (x, y), d in moves.items():
        i = int(np.flatnonzero((P[:, 0] == x) & (P[:, 1] == y))[0])
        P[i, :2] += d
    # A generic plane, so that no coordinate is exactly zero
    a, b = 0.4, 0.7
    rot = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0],
                    [0, 0, 1]]) @ np.array([[1, 0, 0],
                                            [0, np.cos(b), -np.sin(b)],
                                            [0, np.sin(b), np.cos(b)]])
    return surfaces.Mesh(P @ rot.T + [0.3, -0.2, 0.1], mesh.faces)


def corner_turns(mesh, face):
    """sin of the turn at each corner of a planar face (< 0: reflex,
    0: collinear), seen from the face's normal."""
    P = mesh.points[face]
    normal = sum(np.cross(P[i], P[(i + 1) % len(P)]) for i in range(len(P)))
    normal /= np.linalg.norm(normal)
    turns = []
    for i in range(len(P)):
        u = P[i] - P[i - 1]
        v = P[(i + 1) % len(P)] - P[i]
        turns.append(np.dot(np.cross(u, v), normal)
                     / np.linalg.norm(u) / np.linalg.norm(v))
    return np.array(turns)


def test_flat_wall_generator():
    """The wall has the faces it is meant to have: pentagons and hexagons,
    collinear hanging nodes, one off-line, a dented pentagon and hexagon."""
    mesh = flat_polygon_wall()
    sizes = [len(f) for f in mesh.faces]
    assert sizes.count(5) == 3 and sizes.count(6) == 2, sizes
    turns = [corner_turns(mesh, f) for f in mesh.faces]
    dented = [len(f) for f, t in zip(mesh.faces, turns) if t.min() < -1e-3]
    assert sorted(dented) == [5, 6, 7], dented
    assert sum(np.sum(np.abs(t) < 1e-12) for t in turns) >= 6


@pytest.mark.parametrize("polygons", ["default", "centroid"])
@pytest.mark.parametrize("scheme", ["SGAC", "voronoi", "correctedVoronoi",
                                    "barycentric"])
def test_flat_wall_is_flat(surface_curvature, tmp_dir, scheme, polygons):
    """validFans (the default) and centroid: H = K = 0 and constraint 0 on
    the interior points, nothing degenerate.  Tolerance 1e-12: the fine
    cell is 1, so H and K are round-off of O(1) sums (1e-15 each) over a
    few dozen triangles."""
    path = write_obj(flat_polygon_wall(), tmp_dir / "flat.obj")
    options = [] if polygons == "default" else ["-polygons", polygons]
    rc, out, csv = surface_curvature(path, "-scheme", scheme, *options)
    assert rc == 0, out
    name = "validFans" if polygons == "default" else polygons
    assert f"Polygons: {name}" in out, out
    interior = ~flat_polygon_wall().boundary_points()
    assert np.abs(csv["H"][interior]).max() < 1e-12
    assert np.abs(csv["K"][interior]).max() < 1e-12
    assert _constraint(out) < 1e-12, out
    assert " degenerate 0 " in out, out


def test_flat_wall_fan_average_fails(surface_curvature, tmp_dir):
    """The old fan average on the same wall (the thesis's cotangent
    estimator, which triangulates the polygons; a fit of the points would
    be flat whatever the triangulation): folded triangles over the
    dented faces give K far from 0 (> 1e-3), zero-area fan triangles at
    the collinear hanging nodes flag points degenerate, and the constraint
    is not 0, so the test above can fail."""
    path = write_obj(flat_polygon_wall(), tmp_dir / "flat.obj")
    rc, out, csv = surface_curvature(path, "-polygons", "fanAverage",
                                     "-scheme", "SGAC")
    assert rc == 0, out
    interior = ~flat_polygon_wall().boundary_points()
    assert np.abs(csv["K"][interior]).max() > 1e-3
    assert " degenerate 0 " not in out, out
    assert _constraint(out) > 1e-4, out


def _constraint(out):
    line = [l for l in out.splitlines() if l.startswith("Constraint value")]
    assert line, out
    return float(line[0].rsplit(":", 1)[1])


def dented_quad_wall(dent=0.1):
    """A flat 4 x 4 grid of unit quads whose point (2, 2) is moved by
    (0.5 + dent)(1, 1): past the diagonal of the quad above-right of it,
    which becomes non-convex (a dart); the other quads stay convex."""
    mesh = refined_grid([], [(x, y) for x in range(4) for y in range(4)])
    P = mesh.points
    i = int(np.flatnonzero((P[:, 0] == 2) & (P[:, 1] == 2))[0])
    P[i, :2] += 0.5 + dent
    return mesh


@pytest.mark.parametrize("polygons, flat", [("validFans", False),
                                            ("centroid", False),
                                            ("centroidQuads", True)])
def test_dented_quad(surface_curvature, tmp_dir, polygons, flat):
    """A non-convex quad on a flat wall, the thesis's cotangent estimator
    (SGAC).  The thesis's two-triangulation
    average (quads under validFans and centroid) folds one diagonal:
    K != 0 (> 1e-3) at its points.  centroidQuads triangulates quads
    around their centre too: K = 0 to 1e-12 (round-off, unit cells).
    Quads keep the thesis's average by default so that its results stay
    reproducible."""
    mesh = dented_quad_wall()
    assert sum(corner_turns(mesh, f).min() < 0 for f in mesh.faces) == 1
    path = write_obj(mesh, tmp_dir / "dart.obj")
    rc, out, csv = surface_curvature(path, "-polygons", polygons,
                                     "-scheme", "SGAC")
    assert rc == 0, out
    K = np.abs(csv["K"][~mesh.boundary_points()]).max()
    assert (K < 1e-12) if flat else (K > 1e-3), K


# ---------------------------------------------------------------------------
# A sphere of radius 1 snapped by snappyHexMesh
# ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def snapped_sphere(tmp_path_factory):
    """The wall of surfaces.snapped_sphere as an OBJ with outward normals
    (fluid outside: H = +1), in the directory of its case."""
    for exe in ("blockMesh", "snappyHexMesh", "surfaceMeshExtract"):
        assert shutil.which(exe), f"{exe} not on PATH: source etc/bashrc"
    case = tmp_path_factory.mktemp("snappedSphere") / "case"
    mesh = surfaces.snapped_sphere(case)
    return pathlib.Path(write_obj(mesh, case / "sphere.obj"))


def rms(e):
    return float(np.sqrt(np.mean(np.square(e))))


def sphere_errors(surface_curvature, path, *options):
    rc, out, csv = surface_curvature(path, *options)
    assert rc == 0, out
    mesh = surfaces.read_obj(path)
    of_polygon, quads_only = surfaces.point_kinds(mesh)
    error = csv["H"] - 1.0
    return rms(error[of_polygon]), rms(error[quads_only]), csv, out


def test_snapped_sphere_mesh(snapped_sphere):
    """The snapped wall has what the test is about: many 5- and 6-point
    faces, points exactly on the sphere (to 1e-6)."""
    mesh = surfaces.read_obj(snapped_sphere)
    sizes = np.array([len(f) for f in mesh.faces])
    assert np.sum(sizes > 4) > 0.2 * len(sizes), np.bincount(sizes)
    assert np.all(sizes <= 6) and np.all(sizes >= 4)
    r = np.linalg.norm(mesh.points, axis=1)
    assert np.abs(r - 1).max() < 1e-6
    of_polygon, quads_only = surfaces.point_kinds(mesh)
    assert quads_only.sum() > 500


#: Required RMS H error on the snapped sphere: (polygons, scheme) ->
#: (bound on points of polygons, bound on polygons/quads-only ratio).
#: Measured (polygons RMS, quads RMS): validFans voronoi 2.5e-5, 3.1e-5
#: (as accurate as quads: voronoi is nearly exact on points on a sphere);
#: validFans SGAC 0.074, 0.0051 (an area error, K's RMS error is the same
#: 0.074, at the points of 3 faces with angles near 120 degrees, where the
#: GAC parts overshoot; 0.010 at the hanging nodes); centroid SGAC
#: 0.083 and voronoi 0.077 (the centre lies inside the sphere); fanAverage
#: SGAC 0.40 (fails every bound here).
SPHERE_BOUNDS = {
    ("validFans", "voronoi"): (1e-4, 2.0),
    ("validFans", "SGAC"): (0.08, 20),
    ("centroid", "SGAC"): (0.1, 20),
}


@pytest.mark.parametrize("polygons, scheme", sorted(SPHERE_BOUNDS))
def test_snapped_sphere_polygons(surface_curvature, snapped_sphere,
                                 polygons, scheme):
    """RMS H error (exact 1) on points of polygons and of quads only,
    against SPHERE_BOUNDS; at most a quarter of the fan average's error on
    points of polygons; points of quads only identical to the fan
    average's to 1e-12 (their rings have no polygon)."""
    poly, quads, csv, out = sphere_errors(surface_curvature, snapped_sphere,
                                          "-polygons", polygons,
                                          "-scheme", scheme)
    assert f"Polygons: {polygons}" in out, out
    poly_f, _, csv_f, _ = sphere_errors(surface_curvature, snapped_sphere,
                                        "-polygons", "fanAverage",
                                        "-scheme", scheme)
    bound, ratio = SPHERE_BOUNDS[(polygons, scheme)]
    assert poly < bound and poly < ratio * quads, (poly, quads)
    assert poly < poly_f / 4, (poly, poly_f)
    _, quads_only = surfaces.point_kinds(surfaces.read_obj(snapped_sphere))
    assert np.abs(csv["H"] - csv_f["H"])[quads_only].max() < 1e-12


@pytest.mark.parametrize("polygons", ["validFans", "centroid", "fanAverage"])
def test_snapped_sphere_gauss_bonnet(surface_curvature, snapped_sphere,
                                     polygons):
    """Closed wall: sum of K A_M over the points = 4 pi (the angle defects
    of a sphere's triangulation: the cotangent estimator's K, here with
    the thesis's SGAC; a fit's K has no such sum).  Any fan's angles sum to (n - 2) pi, and
    the centres' defects are handed to the face points, so the total is
    kept under every treatment.  Tolerance 1e-10 relative: the csv has 17
    digits, and the sum of the defects is exact but for round-off."""
    rc, out, csv = surface_curvature(snapped_sphere, "-scheme", "SGAC",
                                     "-polygons", polygons,
                                     "-fields", "(pointK pointArea)")
    assert rc == 0, out
    assert " degenerate 0 " in out and " nonPositiveArea 0 " in out, out
    assert np.sum(csv["K"] * csv["area"]) == pytest.approx(4 * np.pi,
                                                            rel=1e-10)


# ---------------------------------------------------------------------------
# A cylinder of radius 1 with hanging nodes
# ---------------------------------------------------------------------------

def hanging_cylinder(snapped, n_coarse=16, rows_coarse=3, rows_fine=6,
                     dz=0.4):
    """Cylinder x^2 + y^2 = 1, normals outward (fluid outside: H = +1/2).
    Below z1 = rows_coarse dz a grid of n_coarse x rows_coarse quads, above
    it one of 2 n_coarse x rows_fine (refined once, as hexRef8 does): the
    top row of coarse faces are pentagons with a hanging node at the
    middle of their top edge, on the chord (as hexRef8 leaves it) or
    snapped onto the cylinder.  Returns (mesh, hanging node labels)."""
    points, index = [], {}

    def add(key, p):
        index[key] = len(points)
        points.append(p)

    def on_cylinder(t, z):
        return [np.cos(t), np.sin(t), z]

    z1 = rows_coarse * dz
    for k in range(rows_coarse + 1):
        for j in range(n_coarse):
            add(("c", k, j), on_cylinder(2 * np.pi * j / n_coarse, k * dz))
    for j in range(n_coarse):
        if snapped:
            p = on_cylinder(2 * np.pi * (j + 0.5) / n_coarse, z1)
        else:
            a = np.array(points[index[("c", rows_coarse, j)]])
            b = np.array(points[index[("c", rows_coarse,
                                       (j + 1) % n_coarse)]])
            p = list((a + b) / 2)
        add(("h", j), p)
    n_fine = 2 * n_coarse
    for k in range(1, rows_fine + 1):
        for i in range(n_fine):
            add(("f", k, i), on_cylinder(2 * np.pi * i / n_fine,
                                         z1 + k * dz / 2))

    def fine(k, i):
        if k == 0:
            return index[("c", rows_coarse, i // 2) if i % 2 == 0
                         else ("h", i // 2)]
        return index[("f", k, i)]

    faces = []
    for k in range(rows_coarse):
        for j in range(n_coarse):
            jn = (j + 1) % n_coarse
            top = [index[("c", k + 1, jn)], index[("c", k + 1, j)]]
            if k == rows_coarse - 1:
                top.insert(1, index[("h", j)])
            faces.append([index[("c", k, j)], index[("c", k, jn)]] + top)
    for k in range(rows_fine):
        for i in range(n_fine):
            i_next = (i + 1) % n_fine
            faces.append([fine(k, i), fine(k, i_next),
                          fine(k + 1, i_next), fine(k + 1, i)])
    hanging = [index[("h", j)] for j in range(n_coarse)]
    return surfaces.Mesh(np.array(points), faces), np.array(hanging)


def cylinder_values(surface_curvature, tmp_dir, snapped, *options):
    mesh, hanging = hanging_cylinder(snapped)
    path = write_obj(mesh, tmp_dir / "cylinder.obj")
    rc, out, csv = surface_curvature(path, *options)
    assert rc == 0, out
    z = mesh.points[:, 2]
    of_polygon, _ = surfaces.point_kinds(mesh)
    interior = (z > 1e-9) & (z < z.max() - 1e-9)
    return csv, of_polygon & interior, hanging, out


def flag_counts(out):
    line = [l for l in out.splitlines() if l.startswith("Flagged points:")]
    words = line[0].split(":", 1)[1].split()
    return {name: int(n) for name, n in zip(words[::2], words[1::2])}


def assert_regular_hanging_nodes(out):
    """Nothing degenerate; low valence only at the open ends' points (3
    neighbours there), not at the hanging nodes (2 edge neighbours on the
    coarse face's side, a fine one, and the face's centre)."""
    counts = flag_counts(out)
    assert counts["degenerate"] == 0, out
    assert counts["lowValence"] == counts["boundary"] == 48, out


#: Measured on the pentagons' points of the snapped cylinder (SGAC):
#: polygons -> (max |H - 1/2|, max |K|).  Quads-only points have K = 0 to
#: 1e-13 here; the fan average gives H from -0.04 to 0.89, K up to 1.0.
CYLINDER_SNAPPED = {"validFans": (0.034, 0.074), "centroid": (0.037, 0.34)}


@pytest.mark.parametrize("polygons", sorted(CYLINDER_SNAPPED))
def test_cylinder_snapped_hanging_node(surface_curvature, tmp_dir,
                                       polygons):
    """Hanging nodes snapped onto the cylinder.  Points of the pentagons:
    H within 0.05 of 1/2 and |K| below 1.2 times the measured maximum
    (CYLINDER_SNAPPED; the fan average fails the H bound).  No point is
    flagged degenerate, no hanging node low-valence: it is a regular
    point.  The fan average fails the H bound with the cotangent (SGAC),
    whose fans it shapes; the default blend takes the fit at those points
    (the estimates differ by more than the fits' spread) and is within
    0.012 of 1/2 there whatever the polygons."""
    csv, sel, hanging, out = cylinder_values(surface_curvature, tmp_dir,
                                             True, "-polygons", polygons)
    assert np.abs(csv["H"][sel] - 0.5).max() < 0.05
    assert np.abs(csv["K"][sel]).max() < 1.2 * CYLINDER_SNAPPED[polygons][1]
    assert_regular_hanging_nodes(out)
    csv_f, _, _, _ = cylinder_values(surface_curvature, tmp_dir, True,
                                     "-polygons", "fanAverage",
                                     "-scheme", "SGAC")
    assert np.abs(csv_f["H"][sel] - 0.5).max() > 0.3
    csv_b, _, _, _ = cylinder_values(surface_curvature, tmp_dir, True,
                                     "-polygons", "fanAverage")
    assert np.abs(csv_b["H"][sel] - 0.5).max() < 0.018


#: Measured on the collinear cylinder (SGAC): polygons -> max |H - 1/2| at
#: the hanging nodes, treated as T-junctions.  Left regular points of their
#: pentagons (before the treatment) they had H = -0.15 (validFans), -0.19
#: (centroid), -0.17 (fan average): off by 0.65-0.69.
CYLINDER_COLLINEAR = {"validFans": 0.046, "centroid": 0.061,
                      "fanAverage": 0.037}


@pytest.mark.parametrize("polygons", sorted(CYLINDER_COLLINEAR))
def test_cylinder_collinear_hanging_node(surface_curvature, tmp_dir,
                                         polygons):
    """Hanging nodes on the chord (hexRef8 before snapping) are T-junctions
    (hangingNodes): all 16 found and flagged hangingNode, their coarse faces
    quadrilaterals again and their fine faces merged, so whatever the
    polygon treatment no zero-area triangle is made (nothing degenerate;
    the fan average gave K up to 28 at the pentagons' points when the
    nodes were regular points), |K| < 0.2 at the points of the pentagons,
    and each node's H is the mean of its chord ends' (t = 1/2), within
    1.2 times CYLINDER_COLLINEAR of 1/2 (0.65 off without the treatment,
    the groove of depth 1 - cos(pi/16) that the node's faces make)."""
    csv, sel, hanging, out = cylinder_values(surface_curvature, tmp_dir,
                                             False, "-polygons", polygons)
    assert_regular_hanging_nodes(out)
    assert flag_counts(out)["hangingNode"] == len(hanging), out
    flags = csv["flags"].astype(int)
    assert np.all(flags[hanging] & (1 << 13)), flags[hanging]
    assert np.abs(csv["K"][sel]).max() < 0.2
    mesh, _ = hanging_cylinder(False)
    P = mesh.points
    H = csv["H"]
    z1 = P[hanging[0], 2]
    coarse = np.flatnonzero(np.isclose(P[:, 2], z1))
    coarse = np.setdiff1d(coarse, hanging)
    for h in hanging:
        ends = coarse[np.argsort(np.linalg.norm(P[coarse] - P[h], axis=1))[:2]]
        assert np.allclose(P[ends].mean(axis=0), P[h], atol=1e-12)
        assert H[h] == pytest.approx(H[ends].mean(), abs=1e-12)
    assert np.abs(H[hanging] - 0.5).max() \
        < 1.2 * CYLINDER_COLLINEAR[polygons]


# ---------------------------------------------------------------------------
# Serial and decomposed on the snapped sphere
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("polygons", ["validFans", "centroid"])
def test_snapped_sphere_parallel(snapped_sphere, env, tmp_path, polygons):
    """The patchCurvature utility on the snapped wall, serial and
    mpirun -np 2 (simple decomposition through polygons): the .dat rows
    agree to PARALLEL_RTOL (1e-10).  A face is on one processor: its fan
    weights and its centre's elimination are local, before the sums over
    processors."""
    case = os.fspath(tmp_path / "parallel")
    serial_case = os.fspath(tmp_path / "serial")
    shutil.copytree(snapped_sphere.parent, case)
    shutil.copytree(snapped_sphere.parent, serial_case)
    options = ["-patches", "(sphere)", "-noWriteFields", "-polygons",
               polygons]
    pc.run(["patchCurvature"] + options, serial_case, env)
    pc.decompose(case, 2, env)
    pc.run(pc.mpirun(2) + ["patchCurvature", "-parallel"] + options, case,
           env)
    serial, names = pc.read_dat(pc.dat_file(serial_case))
    parallel, _ = pc.read_dat(pc.dat_file(case))
    assert len(serial) == len(parallel) == 1
    pc.assert_rows_agree(serial[0], parallel[0], names)
    assert serial[0]["constraint"] > 0


# ---------------------------------------------------------------------------
# The stock motorBike case, meshed coarsely
# ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def motorbike(tmp_path_factory, env):
    """simpleFoam/motorBike of the OpenFOAM tutorials, snappyHexMesh at
    surface level (3 4), features at 4, the box at 2, no layers (about
    6 s): its floor lowerWall (z = 0) has 942 faces, 149 of 5-7 points
    (hanging nodes), some non-convex."""
    return pathlib.Path(pc.snapped_motorbike(
        str(tmp_path_factory.mktemp("motorBike") / "case"), env))


@pytest.mark.parametrize("polygons, flat", [("validFans", True),
                                            ("centroid", True),
                                            ("fanAverage", False)])
def test_motorbike_floor_is_flat(motorbike, env, polygons, flat):
    """The motorBike floor through the patchCurvature utility (the
    cotangent estimator, which the polygon treatments are for): K = 0 to
    1e-11 (round-off of defects of 1e-15 over point areas of about 1e-4
    m^2; measured 5.6e-13) and constraint < 1e-14 with validFans and
    centroid, nothing degenerate; the fan average gives K from -5.5 to 2.2
    and a constraint of 4.2e-4 (the issue's numbers)."""
    case = motorbike
    pc.run(["patchCurvature", "-patches", "(lowerWall)", "-noWriteFields",
            "-scheme", "SGAC", "-polygons", polygons], case, env)
    rows, _ = pc.read_dat(pc.dat_file(case))
    row = rows[-1]
    K = max(abs(row["min(K)"]), abs(row["max(K)"]))
    if flat:
        assert K < 1e-11 and row["constraint"] < 1e-14, row
        assert row["n(degenerate)"] == 0, row
    else:
        assert K > 1 and row["constraint"] > 1e-4, row
    shutil.rmtree(os.path.join(case, "postProcessing"))
