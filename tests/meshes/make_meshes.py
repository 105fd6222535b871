# SPDX-License-Identifier: GPL-3.0-or-later
"""Generate the unstructured triangle test meshes with gmsh.

Usage (from the repository root):  python3 tests/meshes/make_meshes.py

Writes, next to this script,

* sphere_unstructured.obj: unit sphere centred at the origin;
* torus_unstructured.obj: torus around the z axis, R = 2, r = 1.

Both are meshed by gmsh's Frontal-Delaunay 2D algorithm (Mesh.Algorithm = 6),
single-threaded so the result is reproducible.  The sphere is built from eight
octant patches of the built-in kernel (an OpenCASCADE sphere has degenerate
poles, where the mesh is poor); the torus is an OpenCASCADE torus.  The points
are then projected exactly onto the analytic surface and every face is
oriented so that its right-hand-rule normal points outward.
"""

import os
import sys

import gmsh
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

from surfaces import Mesh  # noqa: E402


def gmsh_triangles(add_geometry, mesh_size, algorithm=6):
    """Mesh the surfaces made (and synchronised) by add_geometry() with
    gmsh's 2D algorithm number `algorithm` (6 Frontal-Delaunay, 5 Delaunay,
    1 MeshAdapt).

    Returns (points, triangles) with the used nodes numbered 0..n-1.
    """
    gmsh.initialize(["-noenv"])
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.option.setNumber("General.NumThreads", 1)
        gmsh.option.setNumber("Mesh.Algorithm", algorithm)
        gmsh.option.setNumber("Mesh.MeshSizeMin", mesh_size)
        gmsh.option.setNumber("Mesh.MeshSizeMax", mesh_size)
        add_geometry()
        gmsh.model.mesh.generate(2)
        tags, coords, _ = gmsh.model.mesh.getNodes()
        types, _, nodes = gmsh.model.mesh.getElements(dim=2)
        assert list(types) == [2], f"expected only triangles, got {types}"
    finally:
        gmsh.finalize()
    triangles = np.asarray(nodes[0], dtype=np.int64).reshape(-1, 3)
    # renumber the used nodes 0..n-1 in gmsh's tag order
    used, inverse = np.unique(triangles, return_inverse=True)
    order = np.argsort(tags)
    rows = order[np.searchsorted(tags[order], used)]
    points = np.asarray(coords).reshape(-1, 3)[rows]
    return points, inverse.reshape(-1, 3)


def octant_sphere():
    """Unit sphere at the origin as eight octant patches (built-in kernel)."""
    geo = gmsh.model.geo
    centre = geo.addPoint(0.0, 0.0, 0.0)
    axis = {(k, sign): geo.addPoint(*(sign * np.eye(3)[k]))
            for k in range(3) for sign in (1, -1)}
    arcs = {}

    def arc(p, q):
        """Signed tag of the great-circle arc from axis point p to q."""
        if (q, p) in arcs:
            return -arcs[(q, p)]
        if (p, q) not in arcs:
            arcs[(p, q)] = geo.addCircleArc(axis[p], centre, axis[q])
        return arcs[(p, q)]

    for sx in (1, -1):
        for sy in (1, -1):
            for sz in (1, -1):
                x, y, z = (0, sx), (1, sy), (2, sz)
                loop = geo.addCurveLoop([arc(x, y), arc(y, z), arc(z, x)])
                geo.addSurfaceFilling([loop], sphereCenterTag=centre)
    geo.synchronize()


def occ_torus(R, r):
    """Torus around the z axis (OpenCASCADE)."""
    gmsh.model.occ.addTorus(0.0, 0.0, 0.0, R, r)
    gmsh.model.occ.synchronize()


def orient_outward(points, triangles, outward):
    """Flip triangles whose normal disagrees with outward(face centres)."""
    a, b, c = (points[triangles[:, k]] for k in range(3))
    normals = np.cross(b - a, c - a)
    flip = (normals * outward((a + b + c) / 3.0)).sum(axis=1) < 0.0
    triangles = triangles.copy()
    triangles[flip] = triangles[flip][:, ::-1]
    return triangles


def torus_closest(points, R, r):
    """Closest points on the torus (z axis, radii R, r)."""
    ring = points.copy()
    ring[:, 2] = 0.0
    ring *= R / np.linalg.norm(ring, axis=1, keepdims=True)
    tube = points - ring
    return ring + r * tube / np.linalg.norm(tube, axis=1, keepdims=True)


def torus_outward(points, R):
    """Outward torus directions: from the nearest centre-circle point."""
    ring = points.copy()
    ring[:, 2] = 0.0
    return points - R * ring / np.linalg.norm(ring, axis=1, keepdims=True)


def write(name, points, triangles, description):
    """Write an OBJ file next to this script and report its size."""
    path = os.path.join(HERE, name)
    comment = (f"{description}\n"
               f"gmsh {gmsh.__version__}, Frontal-Delaunay 2D "
               f"(Mesh.Algorithm = 6); points projected onto the surface, "
               f"faces oriented outward\n"
               f"regenerate: python3 tests/meshes/make_meshes.py\n"
               f"{len(points)} points, {len(triangles)} triangles")
    Mesh(points, triangles).write_obj(path, precision=12, comment=comment)
    print(f"{name}: {len(points)} points, {len(triangles)} triangles, "
          f"{os.path.getsize(path) / 1024:.0f} KiB")


def main():
    """Generate and write both meshes."""
    points, tris = gmsh_triangles(octant_sphere, 0.18)
    points /= np.linalg.norm(points, axis=1, keepdims=True)
    tris = orient_outward(points, tris, lambda p: p)
    write("sphere_unstructured.obj", points, tris,
          "unit sphere centred at the origin")

    R, r = 2.0, 1.0
    points, tris = gmsh_triangles(lambda: occ_torus(R, r), 0.21)
    points = torus_closest(points, R, r)
    tris = orient_outward(points, tris, lambda p: torus_outward(p, R))
    write("torus_unstructured.obj", points, tris,
          f"torus around the z axis centred at the origin, R = {R:g}, "
          f"r = {r:g}")


if __name__ == "__main__":
    main()
