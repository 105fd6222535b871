# SPDX-License-Identifier: GPL-3.0-or-later
"""The tori of the performance benchmark (R = 2, r = 1, outward normals).

- Structured (`tri`, `quad`): nu x nv quadrilaterals, nu = 2 nv, each split
  along its a-c diagonal for `tri`; made from (nu, nv) by the C++ driver
  (Benchmark-performance -torus) and, for the Python peers, by `structured`
  here with the same numbering (tests/surfaces torus_quads and
  torus_triangles, vectorised).
- Unstructured: gmsh's Frontal-Delaunay triangles (tests/meshes/
  make_meshes.py), points projected onto the torus, written as OBJ with 17
  digits and cached.

A size is a number of faces; the case is named torus-<kind>-<faces> with the
faces the mesh really has.
"""

import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TESTS_DIR = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(TESTS_DIR, "meshes"))

R, r = 2.0, 1.0

KINDS = ("tri", "quad", "unstructured")


def structured_size(kind, faces):
    """(nu, nv) with nu = 2 nv whose torus has about `faces` faces."""
    per_quad = 2 if kind == "tri" else 1
    nv = max(3, round(math.sqrt(faces / (2 * per_quad))))
    return 2 * nv, nv


def structured_faces(kind, nu, nv):
    return (2 if kind == "tri" else 1) * nu * nv


def structured(kind, nu, nv):
    """(points, faces) of the structured torus, as the C++ driver makes it:
    point i nv + j at u = 2 pi i/nu, v = 2 pi j/nv; quads (i, j), (i+1, j),
    (i+1, j+1), (i, j+1); triangles (a, b, c), (a, c, d)."""
    u = 2.0 * np.pi * np.arange(nu) / nu
    v = 2.0 * np.pi * np.arange(nv) / nv
    uu, vv = np.meshgrid(u, v, indexing="ij")
    rho = R + r * np.cos(vv)
    points = np.stack([rho * np.cos(uu), rho * np.sin(uu), r * np.sin(vv)],
                      axis=-1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    i1, j1 = (i + 1) % nu, (j + 1) % nv
    a, b, c, d = (x.ravel() for x in
                  (i * nv + j, i1 * nv + j, i1 * nv + j1, i * nv + j1))
    if kind == "quad":
        faces = np.stack([a, b, c, d], axis=1)
    else:
        faces = np.stack([np.stack([a, b, c], axis=1),
                          np.stack([a, c, d], axis=1)], axis=1).reshape(-1, 3)
    return points, faces


def triangles(faces):
    """Quads split along their a-c diagonal (the peers take triangles)."""
    if faces.shape[1] == 3:
        return faces
    return np.stack([faces[:, [0, 1, 2]], faces[:, [0, 2, 3]]],
                    axis=1).reshape(-1, 3)


def unstructured(faces):
    """(points, triangles) of gmsh's Frontal-Delaunay torus with about
    `faces` triangles: the edge h of equilateral triangles that tile the
    torus's area 4 pi^2 R r in that many."""
    import make_meshes
    h = math.sqrt(4.0 * 4.0 * math.pi ** 2 * R * r / (math.sqrt(3.0) * faces))
    points, tris = make_meshes.gmsh_triangles(
        lambda: make_meshes.occ_torus(R, r), h, 6)
    points = make_meshes.torus_closest(points, R, r)
    tris = make_meshes.orient_outward(
        points, tris, lambda p: make_meshes.torus_outward(p, R))
    return points, tris


def write_obj(path, points, faces):
    """An OBJ with 17 significant digits (the same points when read)."""
    tmp = path + ".part"
    with open(tmp, "w") as f:
        np.savetxt(f, points, fmt="v %.17g %.17g %.17g")
        np.savetxt(f, faces + 1, fmt="f" + " %d" * faces.shape[1])
    os.replace(tmp, path)


def read_obj(path):
    """(points, faces) of an OBJ of 'v x y z' and 'f i j k ...' lines with
    faces of one size."""
    with open(path) as f:
        lines = f.read().splitlines()
    vs = [line[2:] for line in lines if line.startswith("v ")]
    fs = [line[2:] for line in lines if line.startswith("f ")]
    points = np.array(" ".join(vs).split(), dtype=float).reshape(-1, 3)
    size = len(fs[0].split())
    faces = np.array(" ".join(fs).split(), dtype=np.int64).reshape(-1, size)
    return points, faces - 1


def unstructured_obj(work, faces):
    """The cached OBJ of the unstructured torus of about `faces` triangles
    (made by gmsh on the first call) and its real number of faces."""
    os.makedirs(work, exist_ok=True)
    path = os.path.join(work, f"torus-unstructured-about-{faces}.obj")
    if not os.path.exists(path):
        points, tris = unstructured(faces)
        write_obj(path, points, tris)
    with open(path) as f:
        n = sum(1 for line in f if line.startswith("f "))
    return path, n
