# SPDX-License-Identifier: GPL-3.0-or-later
"""The meshes of the accuracy benchmark: families of four resolutions.

Each family makes, for a level 0 (coarsest) to 3, either a surface
(`surfaces.Mesh`, written as OBJ with the normals on the fluid's side, so
that every estimator reads the same file) or an OpenFOAM case whose wall is
a 2D or wedge section (only libcurvature, through patchCurvature, and
faMesh apply there).  The exact curvature of every family follows the
project's sign convention (doc/theory.md, "Sign"): H > 0 where the surface bends
away from the side its normals point to (a sphere with outward normals has
H = +1/R, the inside of a pipe H = -1/(2R)).

Open surfaces are measured at their interior points, and a separate row
takes their boundary points alone (`Family.boundary_row`).

The walls snapped to an STL (an ellipsoid, a torus) keep the points where
snappyHexMesh put them, on the STL's facets, off the analytic surface by
the facets' sag (below 1e-5, 1e-4 to 3e-4 of the edge; `STL_GRID`) but at
the few points snappyHexMesh leaves short of the surface; their exact
curvature is that of the closest point on the analytic surface
(`ellipsoid_closest`, `torus_closest`), with noise too.

The families are split into a tuning half and a held-out half (`TUNING`,
`HELD_OUT`, at the end: which and why).
"""

import os
import sys
from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TESTS_DIR = os.path.dirname(os.path.dirname(HERE))
for path in (TESTS_DIR, os.path.join(TESTS_DIR, "meshes")):
    if path not in sys.path:
        sys.path.insert(0, path)

import surfaces  # noqa: E402

LEVELS = (0, 1, 2, 3)

#: Seed of the noise added to the points (reproducible meshes)
NOISE_SEED = 12


@dataclass
class Level:
    """One mesh of a family: a surface, or a case with its wall patch."""
    mesh: Optional[surfaces.Mesh] = None
    case: Optional[str] = None
    patch: Optional[str] = None
    #: Points of the wall in the order the estimators report them
    points: Optional[np.ndarray] = None
    #: Faces of the wall (for the aggregate and the edge length)
    faces: Optional[list] = None
    #: Mesh point labels of the wall's points (cases only)
    labels: Optional[np.ndarray] = None


@dataclass
class Family:
    """A surface meshed one way at four resolutions."""
    key: str
    title: str
    make: Callable      # (level, workdir) -> Level
    exact: Callable     # points (n, 3) -> dict H, K, k1, k2, total
    closed: bool = True
    section: bool = False
    boundary_row: bool = False
    #: Quantities whose exact value is zero somewhere on the surface (their
    #: errors are absolute, the others' relative)
    zero: tuple = ()


# ----------------------------------------------------------------------------
# Exact curvature of the surfaces that tests/surfaces does not cover
# ----------------------------------------------------------------------------

def _from_principal(k1, k2):
    """The curvature dict of surfaces from principal curvatures."""
    k1, k2 = np.maximum(k1, k2), np.minimum(k1, k2)
    return {"H": 0.5 * (k1 + k2), "K": k1 * k2, "k1": k1, "k2": k2,
            "total": k1 ** 2 + k2 ** 2}


def cylinder_curvature(points, R=1.0, inward=False):
    """Cylinder of radius R: k = 1/R around, 0 along; normals outward
    (H = +1/(2R)) or inward (H = -1/(2R), the inside of a pipe)."""
    n = len(np.asarray(points).reshape(-1, 3))
    k = np.full(n, (-1.0 if inward else 1.0) / R)
    return _from_principal(k, np.zeros(n))


def pipe_curvature(points):
    """The inside of a pipe of radius 1 (normals towards the axis)."""
    return cylinder_curvature(points, 1.0, inward=True)


def section_cylinder_curvature(points, R=0.5):
    """The 2D cylinder obstacle of radius R (fluid outside)."""
    return cylinder_curvature(points, R)


def section_sphere_curvature(points, R=0.5):
    """The sphere of radius R in a wedge (fluid outside)."""
    return surfaces.sphere_curvature(points, R)


# ----------------------------------------------------------------------------
# Helpers
# ----------------------------------------------------------------------------

def surface_level(mesh):
    """A Level of a surface mesh."""
    return Level(mesh=mesh, points=mesh.points, faces=mesh.faces)


def mean_edge_length(points, faces):
    """Mean length of the unique edges."""
    edges = set()
    for face in faces:
        for a, b in zip(face, face[1:] + face[:1]):
            edges.add((a, b) if a < b else (b, a))
    e = np.array(sorted(edges))
    return float(np.mean(np.linalg.norm(points[e[:, 0]] - points[e[:, 1]],
                                        axis=1)))


def with_noise(mesh, fraction, seed=NOISE_SEED):
    """The mesh with every point moved by a random vector of RMS length
    `fraction` of the mean edge length (independent normal components)."""
    h = mean_edge_length(mesh.points, mesh.faces)
    rng = np.random.default_rng(seed)
    shift = rng.normal(0.0, fraction * h / np.sqrt(3.0), mesh.points.shape)
    return surfaces.Mesh(mesh.points + shift, mesh.faces)


# ----------------------------------------------------------------------------
# gmsh (tests/meshes/make_meshes.py)
# ----------------------------------------------------------------------------

def gmsh_torus(level, algorithm, R=2.0, r=1.0):
    """Unstructured torus triangles: mesh size 0.4 / 2^level (about 600 to
    38,000 points), points projected onto the torus, outward faces."""
    import make_meshes
    points, tris = make_meshes.gmsh_triangles(
        lambda: make_meshes.occ_torus(R, r), 0.4 / 2 ** level, algorithm)
    points = make_meshes.torus_closest(points, R, r)
    tris = make_meshes.orient_outward(
        points, tris, lambda p: make_meshes.torus_outward(p, R))
    return surfaces.Mesh(points, tris)


def gmsh_sphere(level):
    """Unstructured unit sphere (eight octant patches, Frontal-Delaunay):
    mesh size 0.36 / 2^level, points projected onto the sphere."""
    import make_meshes
    points, tris = make_meshes.gmsh_triangles(make_meshes.octant_sphere,
                                              0.36 / 2 ** level)
    points /= np.linalg.norm(points, axis=1, keepdims=True)
    tris = make_meshes.orient_outward(points, tris, lambda p: p)
    return surfaces.Mesh(points, tris)


# ----------------------------------------------------------------------------
# OpenFOAM meshers
# ----------------------------------------------------------------------------

def _foam_run(args, cwd):
    """Run an OpenFOAM command in a case; raise with its output's tail."""
    import subprocess
    proc = subprocess.run(args, cwd=cwd, capture_output=True, text=True,
                          timeout=1200)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(args)} failed in {cwd}:\n"
                           + (proc.stdout + proc.stderr)[-3000:])


def cube_sphere(level, workdir):
    """blockMesh's projected cube-sphere: the stock tutorial
    mesh/blockMesh/sphere7 (unit sphere, seven blocks, faces projected onto
    a searchableSphere) with n = 4 2^level cells per block edge, its wall
    extracted by surfaceMeshExtract (normals outward, out of the ball)."""
    import shutil
    source = os.path.join(os.environ["WM_PROJECT_DIR"], "tutorials", "mesh",
                          "blockMesh", "sphere7")
    case = os.path.join(workdir, f"cubeSphere{level}")
    shutil.copytree(source, case)
    path = os.path.join(case, "system", "blockMeshDict")
    with open(path) as f:
        text = f.read()
    with open(path, "w") as f:
        f.write(text.replace("n    10;", f"n    {4 * 2 ** level};"))
    _foam_run(["blockMesh"], case)
    _foam_run(["surfaceMeshExtract", "-patches", "(walls)", "walls.obj"],
              case)
    return surfaces.read_obj(os.path.join(case, "walls.obj"))


#: Background cells per side of the snappyHexMesh cases, by level
SNAPPY_CELLS = (4, 6, 8, 12)


def snapped_cylinder_edit(case):
    """Turn the copied snappedSphere dictionaries into a cylinder of radius
    1 along z through the whole box (patch 'cylinder', fluid outside; its
    wall ends on the box's top and bottom: boundary points)."""
    path = os.path.join(case, "system", "snappyHexMeshDict")
    with open(path) as f:
        text = f.read()
    start = text.index("geometry")
    end = text.index("castellatedMeshControls")
    geometry = """geometry
{
    cylinder
    {
        type    searchableCylinder;
        point1  (0 0 -3);
        point2  (0 0 3);
        radius  1;
    }
}

"""
    text = text[:start] + geometry + text[end:]
    text = text.replace("        sphere\n        {\n            level",
                        "        cylinder\n        {\n            level")
    with open(path, "w") as f:
        f.write(text)


def snapped(level, workdir, cylinder):
    """A sphere or a cylinder (R = 1) snapped by snappyHexMesh from the
    dictionaries of tests/cases/snappedSphere (surface level 2-3: hanging
    nodes, polygons) on SNAPPY_CELLS[level] background cells per side."""
    name = "snappedCylinder" if cylinder else "snappedSphere"
    case = os.path.join(workdir, f"{name}{level}")
    if cylinder:
        return surfaces.snapped_sphere(case, SNAPPY_CELLS[level],
                                       snapped_cylinder_edit, "cylinder")
    return surfaces.snapped_sphere(case, SNAPPY_CELLS[level])


# ----------------------------------------------------------------------------
# Snapped from an STL: walls that are not umbilic
# ----------------------------------------------------------------------------

#: Semi-axes (x, y, z) of the snapped and the CAD-like ellipsoid
ELLIPSOID_AXES = (1.25, 1.0, 0.75)
#: Radii (R, r) of the snapped torus (around z, inside the box of
#: tests/cases/snappedSphere, +-1.6)
SNAPPED_TORUS = (1.0, 0.4)
#: Triangles of the STL files, (n_a, n_b) of their grids (the ellipsoid's
#: rings of latitude and points around, the torus's points around the tube
#: and around the axis): 1.44 and 1.57 million triangles, so that the
#: facets' sag, which the snapped points keep, is below 1e-5 (measured
#: with ellipsoid_closest and torus_closest: RMS 4-6e-6 at every level;
#: snappyHexMesh leaves 104 points of the ellipsoid's level 3 up to 1.1e-4
#: off, 192 of the torus's level 1 up to 3.6e-4, 0.6 % of the edge)
STL_GRID = {"ellipsoid": (600, 1200), "torus": (560, 1400)}
#: The coarse STL of the faceted torus (facetedTorus): 36 facets around the
#: tube and 90 around the axis, 10 and 4 degrees (edges 0.070 around the
#: tube, 0.042-0.098 around the axis), its sag up to 1.5e-3: 0.85, 1.2, 1.6
#: and 2.3 cells of the snapped levels 0-3 (median edges 0.082 to 0.030),
#: as the flange tutorial's STL meets its mesh (facets of 8-12 degrees,
#: 1.7-2.5 cells).  The mesh resolves the facets more as it refines, so no
#: estimator converges to the torus the STL stands for: what is measured
#: is how each estimator reads a faceted wall at each level
FACETED_GRID = (36, 90)


def ellipsoid_points(theta, phi, axes=ELLIPSOID_AXES):
    """Points of the ellipsoid at polar angle theta (from +z) and
    longitude phi."""
    a, b, c = axes
    return np.stack([a * np.sin(theta) * np.cos(phi),
                     b * np.sin(theta) * np.sin(phi),
                     c * np.cos(theta)], axis=-1)


def ellipsoid_closest(points, axes=ELLIPSOID_AXES, iterations=50):
    """The closest points on the ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1:
    x_i = p_i a_i^2 / (a_i^2 + t), t the root of sum (p_i a_i / (a_i^2 +
    t))^2 = 1 nearest 0 (Newton from t = 0; the points here are within
    a few 1e-3 of the surface, where that root is the closest point's)."""
    p = np.asarray(points, float).reshape(-1, 3)
    a2 = np.asarray(axes, float) ** 2
    t = np.zeros(len(p))
    for _ in range(iterations):
        q = p * np.sqrt(a2) / (a2 + t[:, None])
        f = (q ** 2).sum(1) - 1.0
        df = -2.0 * (q ** 2 / (a2 + t[:, None])).sum(1)
        step = f / df
        t -= step
        if np.all(np.abs(step) < 1e-15 * (1.0 + np.abs(t))):
            break
    return p * a2 / (a2 + t[:, None])


def ellipsoid_curvature(points, axes=ELLIPSOID_AXES):
    """The ellipsoid with outward normals at the closest points on it
    (ellipsoid_closest): with g = (x/a^2, y/b^2, z/c^2),
    K = 1 / (a^2 b^2 c^2 |g|^4) and
    H = (a^2 + b^2 + c^2 - |x|^2) / (2 a^2 b^2 c^2 |g|^3)
    (H = 1/R, K = 1/R^2 on a sphere)."""
    x = ellipsoid_closest(points, axes)
    a2 = np.asarray(axes, float) ** 2
    g = np.linalg.norm(x / a2, axis=1)
    abc = a2.prod()
    H = (a2.sum() - (x ** 2).sum(1)) / (2.0 * abc * g ** 3)
    K = 1.0 / (abc * g ** 4)
    root = np.sqrt(np.maximum(H * H - K, 0.0))
    return _from_principal(H + root, H - root)


def torus_closest(points, R, r):
    """The closest points on the torus around z of radii R, r."""
    import make_meshes
    return make_meshes.torus_closest(np.asarray(points, float).reshape(-1, 3),
                                     R, r)


def snapped_torus_curvature(points):
    """The torus SNAPPED_TORUS with outward normals at the closest points
    on it."""
    R, r = SNAPPED_TORUS
    return surfaces.torus_curvature(torus_closest(points, R, r), R, r)


def stl_surface(kind):
    """(points, triangles) of the STL of the ellipsoid or the torus: a grid
    of STL_GRID, its points on the surface, the triangles outward."""
    n_a, n_b = FACETED_GRID if kind == "facetedTorus" else STL_GRID[kind]
    if kind in ("torus", "facetedTorus"):
        R, r = SNAPPED_TORUS
        mesh = surfaces.torus_triangles(n_b, n_a, R, r)
        return mesh.points, np.array(mesh.faces)
    # The ellipsoid: n_a - 1 rings of latitude, n_b points each, poles
    theta = np.pi * np.arange(1, n_a) / n_a
    phi = 2.0 * np.pi * np.arange(n_b) / n_b
    return fans_and_strips(
        ellipsoid_points(*np.meshgrid(theta, phi, indexing="ij")),
        ellipsoid_points(0.0, 0.0), ellipsoid_points(np.pi, 0.0))


def fans_and_strips(rings, north, south):
    """(points, triangles) of a closed surface of rings of latitude
    (rings[i, j], the same count around each, north to south): a fan of
    triangles around each pole and a strip of two triangles per quad
    between rings, outward where the rings run counter-clockwise seen
    from the north."""
    n_rings, n = rings.shape[:2]
    points = np.vstack([rings.reshape(-1, 3), north, south])
    top, bottom = len(points) - 2, len(points) - 1
    j = np.arange(n)
    k = (j + 1) % n
    tris = [np.column_stack([np.full(n, top), j, k])]
    for i in range(n_rings - 1):
        a, b = i * n + j, i * n + k
        c, d = (i + 1) * n + k, (i + 1) * n + j
        tris += [np.column_stack([a, d, c]), np.column_stack([a, c, b])]
    last = (n_rings - 1) * n
    tris.append(np.column_stack([np.full(n, bottom), last + k, last + j]))
    return points, np.vstack(tris)


def write_stl(path, points, triangles, name="surface"):
    """A binary STL of the triangles."""
    p = points[triangles]
    normals = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    record = np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)),
                       ("attr", "<u2")])
    data = np.zeros(len(triangles), record)
    data["n"], data["v"] = normals, p
    with open(path, "wb") as f:
        f.write(name.encode().ljust(80, b"\0"))
        f.write(np.uint32(len(triangles)).tobytes())
        f.write(data.tobytes())


def snapped_stl_edit(kind):
    """An edit of the copied snappedSphere dictionaries (as
    snapped_cylinder_edit) that writes the STL of the ellipsoid or the
    torus (stl_surface) into constant/triSurface and snaps to it (surface
    `kind`, its patch `kind`; refinement level 2-3 as the sphere's)."""
    def edit(case):
        directory = os.path.join(case, "constant", "triSurface")
        os.makedirs(directory, exist_ok=True)
        # Single precision, as STL files are: the vertices move by < 1e-7
        write_stl(os.path.join(directory, f"{kind}.stl"), *stl_surface(kind),
                  kind)
        path = os.path.join(case, "system", "snappyHexMeshDict")
        with open(path) as f:
            text = f.read()
        start = text.index("geometry")
        end = text.index("castellatedMeshControls")
        geometry = (f"geometry\n{{\n    {kind}.stl\n    {{\n        type    "
                    f"triSurfaceMesh;\n        name    {kind};\n    }}\n}}\n\n")
        text = text[:start] + geometry + text[end:]
        text = text.replace("        sphere\n        {\n            level",
                            f"        {kind}\n        {{\n            level")
        with open(path, "w") as f:
            f.write(text)
    return edit


def snapped_stl(level, workdir, kind):
    """The ellipsoid or the torus snapped by snappyHexMesh from its STL
    (snapped_stl_edit) on SNAPPY_CELLS[level] background cells per side;
    the points stay where snappyHexMesh put them, on the facets."""
    key = (kind, level)
    if key not in _SNAPPED_STL:
        case = os.path.join(workdir, f"snapped-{kind}{level}")
        _SNAPPED_STL[key] = surfaces.snapped_sphere(
            case, SNAPPY_CELLS[level], snapped_stl_edit(kind), kind)
    mesh = _SNAPPED_STL[key]
    return surfaces.Mesh(mesh.points.copy(), mesh.faces)


#: (kind, level) -> the snapped mesh, made once per process (the noisy
#: families move copies of the same points; snappyHexMesh takes up to a
#: minute on the finest level's 1.4-1.6 million STL triangles)
_SNAPPED_STL = {}


# ----------------------------------------------------------------------------
# CAD-like tessellations: long thin triangles, fans
# ----------------------------------------------------------------------------

def cad_torus(n_u, R=2.0, r=1.0):
    """A torus as an STL export tessellates a surface of revolution: n_u
    rings around the tube (meridian circles at u = 2 pi i / n_u), the even
    rings of 12 n_u points, the odd ones of 6 n_u, and between two rings a
    strip whose triangles span the whole step in u, a fan of three from
    each point of the coarser ring.  A step in u is 2 pi (R + r cos v) /
    n_u long, one in v 2 pi r / (12 n_u) or twice that: aspect ratios
    (longest edge over the height onto it) of about 6 to 36 with R = 2r."""
    fine, coarse = 12 * n_u, 6 * n_u
    rings, start = [], 0
    for i in range(n_u):
        m = fine if i % 2 == 0 else coarse
        rings.append((start, m))
        start += m
    u = 2.0 * np.pi * np.arange(n_u) / n_u
    points = []
    for i, (_, m) in enumerate(rings):
        v = 2.0 * np.pi * np.arange(m) / m
        rho = R + r * np.cos(v)
        points.append(np.column_stack([rho * np.cos(u[i]), rho * np.sin(u[i]),
                                       r * np.sin(v)]))
    points = np.vstack(points)
    faces = []
    for i in range(n_u):
        (sa, ma), (sb, mb) = rings[i], rings[(i + 1) % n_u]
        faces += _strip(sa, ma, sb, mb)
    return surfaces.Mesh(points, faces)


def _strip(sa, ma, sb, mb):
    """Triangles between two closed rings of ma and mb points (starting
    at sa and sb, both at v = 0, v increasing) advancing on the ring whose
    next point has the smaller parameter: a fan where the counts differ.
    Outward on the torus when ring b follows ring a in u."""
    faces, i, j = [], 0, 0
    while i < ma or j < mb:
        a0, a1 = sa + i % ma, sa + (i + 1) % ma
        b0, b1 = sb + j % mb, sb + (j + 1) % mb
        if j >= mb or (i < ma and (i + 1) * mb <= (j + 1) * ma):
            faces.append([a0, b0, a1])
            i += 1
        else:
            faces.append([a0, b0, b1])
            j += 1
    return faces


def cad_ellipsoid(n_lat, axes=ELLIPSOID_AXES):
    """The ellipsoid as an STL export tessellates it: n_lat - 1 rings of
    latitude (equal steps of the polar angle), 24 n_lat points each, a fan
    of 24 n_lat triangles around each pole and strips between: triangles
    long along the meridians (aspect ratios, longest edge over the height
    onto it, from 7 at the equator to 38 beside the poles with n_lat = 8,
    110 with 23; median 13-14)."""
    n_lon = 24 * n_lat
    theta = np.pi * np.arange(1, n_lat) / n_lat
    phi = 2.0 * np.pi * np.arange(n_lon) / n_lon
    points, tris = fans_and_strips(
        ellipsoid_points(*np.meshgrid(theta, phi, indexing="ij"), axes),
        ellipsoid_points(0.0, 0.0, axes), ellipsoid_points(np.pi, 0.0, axes))
    return surfaces.Mesh(points, tris)


def aspect_ratios(mesh):
    """Longest edge over the height onto it, of each triangle."""
    tris = np.array([f for f in mesh.faces if len(f) == 3])
    p = mesh.points[tris]
    edges = np.stack([p[:, 1] - p[:, 0], p[:, 2] - p[:, 1],
                      p[:, 0] - p[:, 2]], axis=1)
    longest = np.linalg.norm(edges, axis=2).max(axis=1)
    area2 = np.linalg.norm(np.cross(edges[:, 0], edges[:, 1]), axis=1)
    return longest ** 2 / area2


# ----------------------------------------------------------------------------
# A quad pipe with a T-junction
# ----------------------------------------------------------------------------

def t_junction_pipe(level, snap):
    """The inside of a pipe of radius 1 (normals towards the axis, so
    H = -1/2): n = 24 2^level quads around, n/3 rows of nearly square quads
    along z.  In the top row, the quad of column 0 is split in two by an
    axial edge from the middle of its lower edge to the middle of its upper
    edge, so the quad below it is a pentagon: one hanging node inside the
    surface (a T-junction, as refinement leaves it) and one on the open
    end.  The two new points lie on the chords (collinear), or, with
    `snap`, on the cylinder."""
    n = 24 * 2 ** level
    rows = n // 3
    dz = 2.0 * np.pi / n
    t = 2.0 * np.pi * np.arange(n) / n
    points = [[np.cos(a), np.sin(a), k * dz]
              for k in range(rows + 1) for a in t]

    def index(k, j):
        return k * n + j % n

    def split_point(k):
        if snap:
            a = np.pi / n
            return [np.cos(a), np.sin(a), k * dz]
        return list(0.5 * (np.array(points[index(k, 0)])
                           + np.array(points[index(k, 1)])))

    hanging = len(points)
    points.append(split_point(rows - 1))
    top = len(points)
    points.append(split_point(rows))
    faces = []
    for k in range(rows):
        for j in range(n):
            a, b = index(k, j), index(k, j + 1)
            c, d = index(k + 1, j + 1), index(k + 1, j)
            if j == 0 and k == rows - 2:
                faces.append([a, b, c, hanging, d])
            elif j == 0 and k == rows - 1:
                faces.append([a, hanging, top, d])
                faces.append([hanging, b, c, top])
            else:
                faces.append([a, b, c, d])
    # Normals towards the axis: reverse the counter-clockwise order
    return surfaces.Mesh(np.array(points), [f[::-1] for f in faces])


# ----------------------------------------------------------------------------
# 2D and wedge sections (patchCurvature on a blockMesh case)
# ----------------------------------------------------------------------------

def section_case(level, workdir, wedge):
    """A 2D cylinder of radius 0.5 (patch 'cylinder', frontAndBack empty,
    4 n arc cells, n = 4 2^level) or a sphere of radius 0.5 in a 5 degree
    wedge (patch 'sphere', 2 n faces from pole to pole), both fluid
    outside, from the blockMesh dictionaries of tests/test_patchEdges.py."""
    import foamcase
    import test_patchEdges as edges
    n = 4 * 2 ** level
    if wedge:
        name, patch = f"wedgeSphere{level}", "sphere"
        dictionary = edges.wedge_sphere_blockMeshDict(0.5, 2.0, n, 6)
    else:
        name, patch = f"cylinder2D{level}", "cylinder"
        dictionary = edges.annulus_blockMeshDict(0.5, 2.0, n, 8, 0.1,
                                                 "empty")
    env = foamcase.foam_environment()
    case = edges.blockMesh_case(workdir, name, dictionary, env)
    labels, faces = edges.patch_points(case, patch)
    mesh_points = foamcase.read_points(case)
    local = {p: i for i, p in enumerate(labels)}
    return Level(case=case, patch=patch, points=mesh_points[labels],
                 labels=labels,
                 faces=[[local[p] for p in f] for f in faces])


# ----------------------------------------------------------------------------
# The families
# ----------------------------------------------------------------------------

def _surface(generator):
    """A make function from a generator of level -> Mesh."""
    return lambda level, workdir: surface_level(generator(level))


def _surface_in(generator):
    """A make function from a generator of (level, workdir) -> Mesh."""
    return lambda level, workdir: surface_level(generator(level, workdir))


def _noisy(fraction):
    return _surface(lambda level: with_noise(gmsh_torus(level, 6), fraction))


def _snapped_noisy(kind, fraction):
    return _surface_in(lambda level, w: with_noise(snapped_stl(level, w, kind),
                                                   fraction))


#: Rings around the tube of torus-cad (even), and latitude steps of
#: ellipsoid-cad, by level (about 1,300 to 12,000 points; steps of
#: sqrt 2, not 2, to keep the finest level at the size of the others)
CAD_TORUS_RINGS = (12, 18, 26, 36)
CAD_ELLIPSOID_RINGS = (8, 11, 16, 23)


sphere = surfaces.sphere_curvature
torus = surfaces.torus_curvature
#: H vanishes on the inner equator, K on the top and bottom circles
TORUS_ZERO = ("H", "K")

FAMILIES = [
    Family("sphere-ico", "sphere, icosphere (structured triangles)",
           _surface(lambda level: surfaces.icosphere(level + 2)), sphere),
    Family("sphere-cube", "sphere, blockMesh projected cube-sphere (quads)",
           _surface_in(cube_sphere), sphere),
    Family("sphere-gmsh", "sphere, gmsh Frontal-Delaunay",
           _surface(gmsh_sphere), sphere),
    Family("torus-tri", "torus, structured triangles",
           _surface(lambda level: surfaces.torus_triangles(
               18 * 2 ** level, 18 * 2 ** level)), torus, zero=TORUS_ZERO),
    Family("torus-quad", "torus, structured quads",
           _surface(lambda level: surfaces.torus_quads(
               18 * 2 ** level, 18 * 2 ** level)), torus, zero=TORUS_ZERO),
    Family("torus-stretched", "torus, stretched triangles (n x 4n)",
           _surface(lambda level: surfaces.torus_triangles(
               9 * 2 ** level, 36 * 2 ** level)), torus, zero=TORUS_ZERO),
    Family("torus-frontal", "torus, gmsh Frontal-Delaunay",
           _surface(lambda level: gmsh_torus(level, 6)), torus,
           zero=TORUS_ZERO),
    Family("torus-delaunay", "torus, gmsh Delaunay",
           _surface(lambda level: gmsh_torus(level, 5)), torus,
           zero=TORUS_ZERO),
    Family("torus-noise0.1", "torus, gmsh Frontal-Delaunay, noise 0.1 % h",
           _noisy(0.001), torus, zero=TORUS_ZERO),
    Family("torus-noise1", "torus, gmsh Frontal-Delaunay, noise 1 % h",
           _noisy(0.01), torus, zero=TORUS_ZERO),
    Family("saddle", "saddle z = (x^2 - y^2)/2 on [-1,1]^2 (eq. 5.1), "
           "triangles", _surface(lambda level: surfaces.saddle(
               10 * 2 ** level + 1)), surfaces.saddle_curvature,
           closed=False, boundary_row=True, zero=("H",)),
    Family("catenoid", "catenoid (eq. 4.1), u in [-1,1], quads",
           _surface(lambda level: surfaces.catenoid(
               10 * 2 ** level + 1, 18 * 2 ** level)),
           surfaces.catenoid_curvature, closed=False, boundary_row=True,
           zero=("H",)),
    Family("snapped-sphere", "sphere, snappyHexMesh level 2-3",
           _surface_in(lambda level, w: snapped(level, w, False)), sphere),
    Family("snapped-cylinder", "cylinder, snappyHexMesh level 2-3, open",
           _surface_in(lambda level, w: snapped(level, w, True)),
           cylinder_curvature, closed=False, boundary_row=True, zero=("K",)),
    Family("tjunction-collinear", "pipe, quads, T-junction on the chord",
           _surface(lambda level: t_junction_pipe(level, False)),
           pipe_curvature, closed=False, zero=("K",)),
    Family("tjunction-snapped", "pipe, quads, T-junction snapped",
           _surface(lambda level: t_junction_pipe(level, True)),
           pipe_curvature, closed=False, zero=("K",)),
    Family("section-2D", "2D cylinder R = 0.5 (empty sides)",
           lambda level, w: section_case(level, w, False),
           section_cylinder_curvature, section=True,
           zero=("K",)),
    Family("section-wedge", "sphere R = 0.5 in a 5 degree wedge",
           lambda level, w: section_case(level, w, True),
           section_sphere_curvature, section=True),
    # The families added with the split (issue 30): no estimator has been
    # tuned on them
    Family("snapped-ellipsoid", "ellipsoid (1.25, 1, 0.75), snappyHexMesh "
           "level 2-3 from an STL",
           _surface_in(lambda level, w: snapped_stl(level, w, "ellipsoid")),
           ellipsoid_curvature),
    Family("snapped-torus", "torus (1, 0.4), snappyHexMesh level 2-3 from "
           "an STL", _surface_in(lambda level, w: snapped_stl(level, w,
                                                               "torus")),
           snapped_torus_curvature, zero=TORUS_ZERO),
    Family("snapped-torus-noise0.1", "torus (1, 0.4), snapped from an STL, "
           "noise 0.1 % h", _snapped_noisy("torus", 0.001),
           snapped_torus_curvature, zero=TORUS_ZERO),
    Family("snapped-torus-noise1", "torus (1, 0.4), snapped from an STL, "
           "noise 1 % h", _snapped_noisy("torus", 0.01),
           snapped_torus_curvature, zero=TORUS_ZERO),
    Family("snapped-torus-faceted", "torus (1, 0.4), snappyHexMesh level "
           "2-3 from a coarse STL (10-degree facets, 0.85-2.3 cells)",
           _surface_in(lambda level, w: snapped_stl(level, w,
                                                    "facetedTorus")),
           snapped_torus_curvature, zero=TORUS_ZERO),
    Family("torus-cad", "torus, CAD-like strips and fans (aspect 6-36)",
           _surface(lambda level: cad_torus(CAD_TORUS_RINGS[level])), torus,
           zero=TORUS_ZERO),
    Family("ellipsoid-cad", "ellipsoid (1.25, 1, 0.75), CAD-like pole fans "
           "and strips (aspect 7-110)",
           _surface(lambda level: cad_ellipsoid(CAD_ELLIPSOID_RINGS[level])),
           ellipsoid_curvature),
]

BY_KEY = {f.key: f for f in FAMILIES}

# ----------------------------------------------------------------------------
# The split: a tuning half and a held-out half (issue 30)
# ----------------------------------------------------------------------------
#
# An estimator's constants are chosen on TUNING alone; HELD_OUT judges them
# (tests/benchmarks/accuracy/run --split heldout; doc/accuracy.md quotes
# that half).  Each half has structured and unstructured meshes, umbilic
# (spheres) and non-umbilic walls, snapped walls, open surfaces, noise, long
# thin triangles and a section, so that neither half lacks a kind of mesh
# the other has:
#
#                TUNING                        HELD_OUT
# structured     sphere-ico, torus-quad,       sphere-cube, torus-tri
#                torus-stretched
# unstructured   sphere-gmsh, torus-frontal    torus-delaunay
# noise          torus-noise0.1                torus-noise1,
#                                              snapped-torus-noise0.1,
#                                              snapped-torus-noise1
# snapped        snapped-sphere (umbilic)      snapped-cylinder (open),
#                                              snapped-ellipsoid,
#                                              snapped-torus (from STLs),
#                                              snapped-torus-faceted
# open           saddle, tjunction-collinear   catenoid, tjunction-snapped,
#                                              snapped-cylinder
# CAD-like       ellipsoid-cad                 torus-cad
# section        section-2D                    section-wedge
#
# Today's default (blended) was tuned on every family that existed before
# this split, those of HELD_OUT included: for it, only the families added
# with the split (the snapped ellipsoid and tori, the CAD-like tessellations)
# are unseen meshes.  They go to HELD_OUT but for ellipsoid-cad, which
# gives TUNING a CAD-like tessellation of its own.  snapped-torus-faceted
# came later (the snapped flange tutorial's coarse STL): held out too.

TUNING = ("sphere-ico", "sphere-gmsh", "torus-quad", "torus-stretched",
          "torus-frontal", "torus-noise0.1", "saddle", "snapped-sphere",
          "tjunction-collinear", "section-2D", "ellipsoid-cad")
HELD_OUT = ("sphere-cube", "torus-tri", "torus-delaunay", "torus-noise1",
            "catenoid", "snapped-cylinder", "tjunction-snapped",
            "section-wedge", "snapped-ellipsoid", "snapped-torus",
            "snapped-torus-noise0.1", "snapped-torus-noise1",
            "snapped-torus-faceted", "torus-cad")
#: The halves by the name run.py's --split takes
SPLIT = {"tuning": TUNING, "heldout": HELD_OUT}
