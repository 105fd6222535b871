# SPDX-License-Identifier: GPL-3.0-or-later
"""Test surfaces for libcurvature: small meshes and their analytic curvature.

Mesh
    `Mesh` holds points and polygonal faces and reads/writes Wavefront OBJ.

Generators
    Each returns a `Mesh`.  Faces are oriented so that the right-hand-rule
    normal of their vertex order points outward on closed surfaces (away from
    the sphere centre, away from the torus tube's centre circle), away from the
    axis on the catenoid, and towards +z on height fields (saddle, uv stars).

Analytic curvature
    Each ``*_curvature`` function returns a dict of arrays with keys ``H``,
    ``K``, ``k1``, ``k2`` and ``total`` (= k1^2 + k2^2), with k1 >= k2.
    Sign convention: a principal curvature is positive where the surface bends
    away from the normal (towards the side opposite to the normal), so
    H = +(1/2) div(n) for the unit normal field n extended off the surface
    (n = x / |x| on a sphere).  With the orientations above a sphere of
    radius R has H = +1/R, a torus has H = (1/r + 1/(R + r)) / 2 on its outer
    equator and (1/r - 1/(R - r)) / 2 on its inner one, and a height field
    z = f(x, y) with upward normals has
    H = -(1/2) div(grad f / sqrt(1 + |grad f|^2)) (a bowl z = x^2 + y^2 has
    H < 0).  In terms of the fundamental forms of a parametrisation x(u, v)
    whose normal n = x_u x x_v / |x_u x x_v| is the oriented one,
    H = -(E N - 2 F M + G L) / (2 (E G - F^2)), K = (L N - M^2) / (E G - F^2).

The formulas are checked numerically by ``surfaces.selfcheck``.
"""

import os
import shutil
import subprocess

import numpy as np

__all__ = [
    "Mesh", "read_obj",
    "uv_surface", "uv_surface_parameters",
    "uv_star", "uv_quad_star", "sphere_quad_star",
    "torus_quads", "torus_triangles", "saddle", "catenoid",
    "uv_sphere", "icosphere", "snapped_sphere", "point_kinds",
    "wall_with_fin",
    "sphere_curvature", "torus_curvature", "saddle_curvature",
    "catenoid_curvature", "uv_surface_curvature",
]


# ----------------------------------------------------------------------------
# Mesh container
# ----------------------------------------------------------------------------

class Mesh:
    """Points (n, 3) and polygonal faces (lists of 0-based point indices)."""

    def __init__(self, points, faces):
        """Store the points as a float array and the faces as lists of int."""
        self.points = np.asarray(points, dtype=float).reshape(-1, 3)
        self.faces = [[int(i) for i in face] for face in faces]

    def __repr__(self):
        """Summarise the mesh size."""
        return f"Mesh({len(self.points)} points, {len(self.faces)} faces)"

    def write_obj(self, path, precision=17, comment=None):
        """Write the mesh as OBJ (1-based, faces kept as polygons)."""
        lines = []
        if comment:
            lines += ["# " + line for line in comment.splitlines()]
        fmt = f"v %.{precision}g %.{precision}g %.{precision}g"
        lines += [fmt % tuple(p) for p in self.points]
        lines += ["f " + " ".join(str(i + 1) for i in face)
                  for face in self.faces]
        with open(path, "w") as f:
            f.write("\n".join(lines) + "\n")

    def edge_face_counts(self):
        """Map each undirected edge (i, j), i < j, to its number of faces."""
        counts = {}
        for face in self.faces:
            for a, b in zip(face, face[1:] + face[:1]):
                edge = (a, b) if a < b else (b, a)
                counts[edge] = counts.get(edge, 0) + 1
        return counts

    def boundary_points(self):
        """Bool array: True for points on an edge used by exactly one face."""
        mask = np.zeros(len(self.points), dtype=bool)
        for edge, count in self.edge_face_counts().items():
            if count == 1:
                mask[list(edge)] = True
        return mask

    def face_centres(self):
        """Array (n_faces, 3) of face vertex averages."""
        return np.array([self.points[face].mean(axis=0)
                         for face in self.faces])

    def face_normals(self):
        """Array (n_faces, 3) of unit right-hand-rule normals (Newell)."""
        normals = np.empty((len(self.faces), 3))
        for k, face in enumerate(self.faces):
            p = self.points[face]
            normals[k] = np.cross(p, np.roll(p, -1, axis=0)).sum(axis=0)
        return normals / np.linalg.norm(normals, axis=1, keepdims=True)


def read_obj(path):
    """Read the vertices and faces of an OBJ file into a `Mesh`."""
    points, faces = [], []
    with open(path) as f:
        for line in f:
            tokens = line.split()
            if not tokens:
                continue
            if tokens[0] == "v":
                points.append([float(t) for t in tokens[1:4]])
            elif tokens[0] == "f":
                ids = [int(t.split("/")[0]) for t in tokens[1:]]
                faces.append([i - 1 if i > 0 else len(points) + i
                              for i in ids])
    return Mesh(points, faces)


# ----------------------------------------------------------------------------
# Helpers for structured meshes
# ----------------------------------------------------------------------------

def _grid_quads(n_a, n_b, periodic_a=False, periodic_b=False):
    """Quads of an n_a x n_b grid with point index i_a * n_b + i_b.

    The vertex order follows +a then +b, so the face normal is x_a x x_b.
    """
    faces = []
    for i in range(n_a if periodic_a else n_a - 1):
        for j in range(n_b if periodic_b else n_b - 1):
            i1, j1 = (i + 1) % n_a, (j + 1) % n_b
            faces.append([i * n_b + j, i1 * n_b + j,
                          i1 * n_b + j1, i * n_b + j1])
    return faces


def _split_quads(faces):
    """Split each quad (a, b, c, d) along its a-c diagonal."""
    return [tri for a, b, c, d in faces for tri in ([a, b, c], [a, c, d])]


def _quad_star_pattern(n_quads, r_inner, r_outer):
    """Planar quad star: (2n+1, 2) points and quads counter-clockwise.

    Point 0 is the origin, points 1..n the inner ring at angles 2 pi i / n,
    points n+1..2n the outer ring at the half angles 2 pi (i + 1/2) / n; quad
    i is (centre, inner_i, outer_i, inner_{i+1}).
    """
    theta = 2.0 * np.pi * np.arange(n_quads) / n_quads
    half = theta + np.pi / n_quads
    xy = np.vstack([[0.0, 0.0],
                    r_inner * np.column_stack([np.cos(theta), np.sin(theta)]),
                    r_outer * np.column_stack([np.cos(half), np.sin(half)])])
    faces = [[0, 1 + i, 1 + n_quads + i, 1 + (i + 1) % n_quads]
             for i in range(n_quads)]
    return xy, faces


# ----------------------------------------------------------------------------
# The thesis's parametric surface x(u, v) = (u + v, u - v, u v)
# ----------------------------------------------------------------------------

def uv_surface(u, v):
    """Points x(u, v) = (u + v, u - v, u v), i.e. z = (x^2 - y^2) / 4."""
    u, v = np.broadcast_arrays(np.asarray(u, float), np.asarray(v, float))
    return np.stack([u + v, u - v, u * v], axis=-1)


def uv_surface_parameters(points):
    """Parameters of points on the uv surface: ((x + y) / 2, (x - y) / 2)."""
    p = np.asarray(points, dtype=float)
    return 0.5 * (p[..., 0] + p[..., 1]), 0.5 * (p[..., 0] - p[..., 1])


def uv_star(n_triangles, radius, centre=(1.0, 1.0), rotation=0.0):
    """Triangle nodal star on the uv surface, point 0 = centre (uc, vc).

    Neighbour i (point i + 1) sits at parameters
    (uc + r cos(theta_i + rotation), vc + r sin(theta_i + rotation)),
    theta_i = 2 pi i / n.  The map (u, v) -> (x, y) reverses orientation, so
    the fan triangles are (0, i + 2, i + 1) to give normals towards +z.
    """
    uc, vc = centre
    theta = 2.0 * np.pi * np.arange(n_triangles) / n_triangles + rotation
    u = np.concatenate([[uc], uc + radius * np.cos(theta)])
    v = np.concatenate([[vc], vc + radius * np.sin(theta)])
    faces = [[0, 1 + (i + 1) % n_triangles, 1 + i]
             for i in range(n_triangles)]
    return Mesh(uv_surface(u, v), faces)


def uv_quad_star(n_quads, r_inner, r_outer, centre=(1.0, 1.0)):
    """Quad nodal star on the uv surface around parameters `centre`.

    Point 0 is the centre, points 1..n the inner ring (radius r_inner, angles
    2 pi i / n), points n+1..2n the outer ring (radius r_outer, half angles).
    Quad i joins centre, inner_i, outer_i, inner_{i+1}, listed in reverse
    order so that the normals point towards +z.
    """
    xy, faces = _quad_star_pattern(n_quads, r_inner, r_outer)
    points = uv_surface(centre[0] + xy[:, 0], centre[1] + xy[:, 1])
    return Mesh(points, [face[::-1] for face in faces])


def sphere_quad_star(n_quads, r_inner, r_outer, R=1.0):
    """Quad nodal star on a sphere of radius R around the north pole.

    The planar pattern of `uv_quad_star` is laid out in (x, y) and lifted to
    z = sqrt(R^2 - x^2 - y^2); point 0 is the pole, normals point outward.
    """
    xy, faces = _quad_star_pattern(n_quads, r_inner, r_outer)
    z = np.sqrt(R * R - (xy ** 2).sum(axis=1))
    return Mesh(np.column_stack([xy, z]), faces)


# ----------------------------------------------------------------------------
# Closed and open structured surfaces
# ----------------------------------------------------------------------------

def torus_quads(n_u, n_v, R=2.0, r=1.0):
    """Structured quad torus around the z axis, outward normals.

    Point i * n_v + j is ((R + r cos v_j) cos u_i, (R + r cos v_j) sin u_i,
    r sin v_j) with u_i = 2 pi i / n_u (big circle), v_j = 2 pi j / n_v (tube).
    """
    u = 2.0 * np.pi * np.arange(n_u) / n_u
    v = 2.0 * np.pi * np.arange(n_v) / n_v
    uu, vv = np.meshgrid(u, v, indexing="ij")
    rho = R + r * np.cos(vv)
    points = np.stack([rho * np.cos(uu), rho * np.sin(uu), r * np.sin(vv)],
                      axis=-1).reshape(-1, 3)
    return Mesh(points, _grid_quads(n_u, n_v, True, True))


def torus_triangles(n_u, n_v, R=2.0, r=1.0):
    """The points of `torus_quads`, each quad split along the same diagonal."""
    mesh = torus_quads(n_u, n_v, R, r)
    return Mesh(mesh.points, _split_quads(mesh.faces))


def square_duct(n, n_length, side=1.0, length=2.0):
    """The open duct of square section side x side along z in [0, length]:
    quads, n per side of the section and n_length along z; the four
    corner lines are 90-degree creases that reach the open ends."""
    t = np.arange(n) / n
    corners = np.array([[0, 0], [side, 0], [side, side], [0, side]], float)
    section = np.concatenate([corners[k] + np.outer(t, corners[(k + 1) % 4]
                                                    - corners[k])
                              for k in range(4)])
    z = np.linspace(0.0, length, n_length + 1)
    points = [[x, y, zi] for zi in z for x, y in section]
    return Mesh(points, _grid_quads(n_length + 1, 4 * n, periodic_b=True))


def saddle(n, half_width=1.0, a=0.5, b=0.5, triangulate=True):
    """Height field z = a x^2 - b y^2 on [-w, w]^2, n x n points, +z normals.

    Point i * n + j has x = x_i, y = y_j; quads are split along one diagonal
    if `triangulate`.
    """
    s = np.linspace(-half_width, half_width, n)
    x, y = np.meshgrid(s, s, indexing="ij")
    points = np.stack([x, y, a * x ** 2 - b * y ** 2], axis=-1).reshape(-1, 3)
    faces = _grid_quads(n, n)
    return Mesh(points, _split_quads(faces) if triangulate else faces)


def catenoid(n_u, n_theta, u_range=(-1.0, 1.0), triangulate=False):
    """Catenoid (cosh u cos t, cosh u sin t, u), normals away from the axis.

    Point k * n_u + i has t_k = 2 pi k / n_theta and u_i evenly spaced over
    `u_range` (ends included); quads, or split quads if `triangulate`.
    """
    u = np.linspace(u_range[0], u_range[1], n_u)
    t = 2.0 * np.pi * np.arange(n_theta) / n_theta
    tt, uu = np.meshgrid(t, u, indexing="ij")
    points = np.stack([np.cosh(uu) * np.cos(tt), np.cosh(uu) * np.sin(tt), uu],
                      axis=-1).reshape(-1, 3)
    faces = _grid_quads(n_theta, n_u, periodic_a=True)
    return Mesh(points, _split_quads(faces) if triangulate else faces)


def wall_with_fin(n=10, n_fin=4, height=0.8, radius=None):
    """A wall over [-1, 1]^2 (n x n squares, each split along one
    diagonal, (n + 1)^2 points first, n even) with a flat fin standing on
    it along x = 0: n_fin rows of the same squares up to `height`, sharing
    the wall's points along the joint, whose edges thus have three faces
    (non-manifold).  The wall is the plane z = 0, or with `radius` R the
    cylinder z = R - sqrt(R^2 - x^2) of axis y (k1 = 1/R, k2 = 0, the
    joint a straight line of it); the fin is the plane x = 0.  With
    n_fin 0, the wall alone."""
    s = np.linspace(-1.0, 1.0, n + 1)
    x, y = np.meshgrid(s, s, indexing="xy")
    z = np.zeros_like(x) if radius is None else \
        radius - np.sqrt(radius ** 2 - x ** 2)
    points = list(np.stack([x, y, z], axis=-1).reshape(-1, 3))
    faces = _split_quads([[j * (n + 1) + i, j * (n + 1) + i + 1,
                           (j + 1) * (n + 1) + i + 1, (j + 1) * (n + 1) + i]
                          for j in range(n) for i in range(n)])
    rows = [[j * (n + 1) + n // 2 for j in range(n + 1)]]
    for k in range(1, n_fin + 1):
        rows.append(list(range(len(points), len(points) + n + 1)))
        points += [(0.0, yj, points[rows[0][j]][2] + k * height / n_fin)
                   for j, yj in enumerate(s)]
    faces += _split_quads([[rows[k][j], rows[k][j + 1], rows[k + 1][j + 1],
                            rows[k + 1][j]]
                           for k in range(n_fin) for j in range(n)])
    return Mesh(points, faces)


def uv_sphere(n_lat, n_lon, R=1.0):
    """Latitude-longitude sphere: quads, triangle fans at the poles.

    Point 0 is the north pole, then n_lat - 1 rings of n_lon points at polar
    angles pi k / n_lat, then the south pole.  Normals point outward.
    """
    phi = np.pi * np.arange(1, n_lat) / n_lat
    lam = 2.0 * np.pi * np.arange(n_lon) / n_lon
    pp, ll = np.meshgrid(phi, lam, indexing="ij")
    rings = np.stack([np.sin(pp) * np.cos(ll), np.sin(pp) * np.sin(ll),
                      np.cos(pp)], axis=-1).reshape(-1, 3)
    points = R * np.vstack([[0.0, 0.0, 1.0], rings, [0.0, 0.0, -1.0]])
    south = len(points) - 1
    faces = [[0, 1 + j, 1 + (j + 1) % n_lon] for j in range(n_lon)]
    faces += [[1 + i for i in face] for face in _grid_quads(n_lat - 1, n_lon,
                                                            periodic_b=True)]
    last = 1 + (n_lat - 2) * n_lon
    faces += [[last + j, south, last + (j + 1) % n_lon] for j in range(n_lon)]
    return Mesh(points, faces)


def _subdivide(points, faces):
    """Split each triangle into four at its edge midpoints."""
    points = list(points)
    midpoints = {}

    def midpoint(i, j):
        """Index of the (cached) midpoint of edge (i, j)."""
        key = (min(i, j), max(i, j))
        if key not in midpoints:
            midpoints[key] = len(points)
            points.append(0.5 * (points[i] + points[j]))
        return midpoints[key]

    refined = []
    for a, b, c in faces:
        ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
        refined += [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
    return np.array(points), refined


def icosphere(level, R=1.0):
    """Icosahedron subdivided `level` times, re-projected onto the sphere."""
    g = (1.0 + np.sqrt(5.0)) / 2.0
    points = [[-1, g, 0], [1, g, 0], [-1, -g, 0], [1, -g, 0],
              [0, -1, g], [0, 1, g], [0, -1, -g], [0, 1, -g],
              [g, 0, -1], [g, 0, 1], [-g, 0, -1], [-g, 0, 1]]
    faces = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11],
             [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
             [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9],
             [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]]
    points = np.array(points, dtype=float)
    for _ in range(level):
        points, faces = _subdivide(points, faces)
        points /= np.linalg.norm(points, axis=1, keepdims=True)
    points *= R / np.linalg.norm(points, axis=1, keepdims=True)
    return Mesh(points, faces)


# ----------------------------------------------------------------------------
# Analytic curvature
# ----------------------------------------------------------------------------

def point_kinds(mesh):
    """(points of a face of more than 4 points, points of quads only)."""
    of_polygon = np.zeros(len(mesh.points), bool)
    quads_only = np.ones(len(mesh.points), bool)
    for face in mesh.faces:
        if len(face) > 4:
            of_polygon[face] = True
        if len(face) != 4:
            quads_only[face] = False
    return of_polygon, quads_only


def snapped_sphere(case, cells=8, edit=None, patch="sphere"):
    """Sphere of radius 1 meshed by OpenFOAM's blockMesh and snappyHexMesh
    from the dictionaries of tests/cases/snappedSphere (surface level 2-3,
    so 4-, 5- and 6-point faces), in the new directory `case` (about 2 s;
    OpenFOAM must be on PATH).  Returns the wall patch, its faces reversed
    so that the normals point outward (the patch's point into the sphere,
    out of the fluid).

    `cells` is the number of background cells per side (8 in the
    dictionaries); `edit(case)`, if given, may change the copied
    dictionaries before meshing (another geometry, whose wall patch is then
    named `patch`)."""
    source = os.path.join(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__))), "cases", "snappedSphere")
    shutil.copytree(source, case)
    if cells != 8:
        block_mesh = os.path.join(case, "system", "blockMeshDict")
        with open(block_mesh) as f:
            text = f.read()
        with open(block_mesh, "w") as f:
            f.write(text.replace("(8 8 8)", f"({cells} {cells} {cells})"))
    if edit is not None:
        edit(case)
    for args in (["blockMesh"], ["snappyHexMesh", "-overwrite"],
                 ["surfaceMeshExtract", "-patches", f"({patch})",
                  "patch.obj"]):
        proc = subprocess.run(args, cwd=case, capture_output=True,
                              text=True, timeout=600)
        if proc.returncode != 0:
            raise RuntimeError(f"{args[0]} failed in {case}:\n"
                               + (proc.stdout + proc.stderr)[-3000:])
    patch = read_obj(os.path.join(case, "patch.obj"))
    return Mesh(patch.points, [face[::-1] for face in patch.faces])


def _principal(k1, k2):
    """Curvature dict from principal curvatures (sorted so that k1 >= k2)."""
    k1, k2 = np.maximum(k1, k2), np.minimum(k1, k2)
    return {"H": 0.5 * (k1 + k2), "K": k1 * k2, "k1": k1, "k2": k2,
            "total": k1 ** 2 + k2 ** 2}


def _mean_gauss(H, K):
    """Curvature dict from H and K: k1,2 = H +- sqrt(H^2 - K)."""
    root = np.sqrt(np.maximum(H * H - K, 0.0))
    k1, k2 = H + root, H - root
    return {"H": H, "K": K, "k1": k1, "k2": k2, "total": k1 ** 2 + k2 ** 2}


def _height_field_curvature(fx, fy, fxx, fxy, fyy):
    """H and K of z = f(x, y) with upward normals from derivatives of f."""
    w2 = 1.0 + fx ** 2 + fy ** 2
    H = -((1.0 + fy ** 2) * fxx - 2.0 * fx * fy * fxy
          + (1.0 + fx ** 2) * fyy) / (2.0 * w2 ** 1.5)
    K = (fxx * fyy - fxy ** 2) / w2 ** 2
    return _mean_gauss(H, K)


def sphere_curvature(points, R=1.0):
    """Sphere of radius R, outward normals: k1 = k2 = 1/R."""
    k = np.full(len(np.asarray(points).reshape(-1, 3)), 1.0 / R)
    return _principal(k, k)


def torus_curvature(points, R=2.0, r=1.0):
    """Torus around the z axis, outward normals.

    k1 = 1/r (tube), k2 = cos v / (R + r cos v) with cos v = (rho - R) / r,
    rho the distance from the z axis.
    """
    p = np.asarray(points, dtype=float).reshape(-1, 3)
    cos_v = np.clip((np.hypot(p[:, 0], p[:, 1]) - R) / r, -1.0, 1.0)
    return _principal(np.full(len(p), 1.0 / r), cos_v / (R + r * cos_v))


def saddle_curvature(points, a=0.5, b=0.5):
    """Height field z = a x^2 - b y^2 with upward normals, at (x, y)."""
    p = np.asarray(points, dtype=float).reshape(-1, 3)
    x, y = p[:, 0], p[:, 1]
    zero = np.zeros_like(x)
    return _height_field_curvature(2.0 * a * x, -2.0 * b * y,
                                   2.0 * a + zero, zero, -2.0 * b + zero)


def catenoid_curvature(points):
    """Catenoid (cosh u cos t, cosh u sin t, u): k1,2 = +-1/cosh^2 u, u = z."""
    p = np.asarray(points, dtype=float).reshape(-1, 3)
    k = 1.0 / np.cosh(p[:, 2]) ** 2
    return _principal(k, -k)


def uv_surface_curvature(u, v):
    """Surface (u + v, u - v, u v) with +z normals, at parameters (u, v).

    With W^2 = 4 + 2 u^2 + 2 v^2: H = 2 u v / W^3, K = -4 / W^4
    (H = 1/(8 sqrt 2), K = -1/16 at (1, 1)).
    """
    u, v = np.broadcast_arrays(np.asarray(u, float), np.asarray(v, float))
    w2 = 4.0 + 2.0 * u ** 2 + 2.0 * v ** 2
    return _mean_gauss(2.0 * u * v / w2 ** 1.5, -4.0 / w2 ** 2)
