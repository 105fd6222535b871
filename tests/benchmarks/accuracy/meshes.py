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
]

BY_KEY = {f.key: f for f in FAMILIES}
