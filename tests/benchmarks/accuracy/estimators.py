# SPDX-License-Identifier: GPL-3.0-or-later
"""The estimators of the accuracy benchmark, each run on the same files.

Every estimator returns `Result`s with the curvature in the project's sign
convention (doc/theory.md, "Sign": H > 0 where the surface bends away from the
side its normals point to; the files' normals are on the fluid's side):

- libcurvature: surfaceCurvature (patchCurvature on sections) with each
  option set of estimators.conf, plus every area scheme and estimator that
  `surfaceCurvature -help` lists and the file does not name;
- VTK's vtkCurvatures (mean, Gauss: Meyer et al. 2003, ParaView's filter);
- libigl: `cotangent` (H = |M^-1 L x|/2 signed by the vertex normal, with
  the Voronoi mass matrix; K = gaussian_curvature / the same mass) and
  `quadric` (principal_curvature, its defaults: a quadric over 5 rings);
- trimesh: the discrete mean and Gauss curvature measures of a ball of
  radius twice the mean edge length, divided by the ball's area pi r^2;
- MeshLab (pymeshlab): `quadric` (principal curvature directions filter,
  Quadric Fitting) and `discrete` (the discrete curvature filter);
- CGAL's jet fitting (Benchmark-jetFitting) at degrees 2-4 over 1-4 rings;
- OpenFOAM's faMesh::faceCurvatures() (Benchmark-faCurvature), 2H per
  face, compared at the face centres.

The Python peers take triangles: a polygon is split into the fan of the
point whose fan's worst triangle is the best (the same points).  Times are
of the computation alone where the estimator runs in this process or in a
program of the benchmark (the jet fitting, faMesh); surfaceCurvature's time
is its process's wall-clock time less that of OpenFOAM's surfaceMeshInfo
reading the same file (the topology, the evaluation and the summary
remain); no time is measured on the sections.
"""

import os
import re
import shlex
import shutil
import statistics
import subprocess
import time
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

import meshes

HERE = os.path.dirname(os.path.abspath(__file__))
CONF = os.path.join(HERE, "estimators.conf")

#: Seconds any one estimator run may take
TIMEOUT = 1800

#: Degrees and rings of the jet fitting
JET_DEGREES = (2, 3, 4)
JET_RINGS = (1, 2, 3, 4)


@dataclass
class Result:
    """The curvature one estimator gives on one mesh."""
    name: str
    H: np.ndarray
    K: Optional[np.ndarray] = None
    total: Optional[np.ndarray] = None
    #: "points" (in the order of the mesh points) or "faces"
    at: str = "points"
    #: Where face values sit (at = "faces")
    centres: Optional[np.ndarray] = None
    #: Points (or faces) where the estimator gave a value
    ok: Optional[np.ndarray] = None
    seconds: float = float("nan")
    #: The group of configurations this result belongs to (jet fitting)
    group: str = ""
    config: dict = field(default_factory=dict)
    #: The constraint value the estimator printed itself (libcurvature)
    printed_constraint: Optional[float] = None


def principal_from(H, K):
    """k1, k2 and k1^2 + k2^2 from H and K (eqs. 5.5, 5.7; the root of a
    negative H^2 - K taken as 0, as libcurvature does)."""
    root = np.sqrt(np.maximum(H * H - K, 0.0))
    k1, k2 = H + root, H - root
    return k1, k2, k1 ** 2 + k2 ** 2


def from_principal(name, k1, k2, seconds, **kw):
    """A Result from principal curvatures."""
    k1, k2 = np.asarray(k1, float), np.asarray(k2, float)
    return Result(name, 0.5 * (k1 + k2), k1 * k2, k1 ** 2 + k2 ** 2,
                  seconds=seconds, **kw)


def from_mean_gauss(name, H, K, seconds, **kw):
    """A Result from H and K."""
    H, K = np.asarray(H, float), np.asarray(K, float)
    return Result(name, H, K, principal_from(H, K)[2], seconds=seconds, **kw)


def triangle_quality(a, b, c):
    """4 sqrt(3) area / (sum of squared edges): 1 equilateral, 0 flat."""
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=-1)
    edges = (((b - a) ** 2).sum(-1) + ((c - b) ** 2).sum(-1)
             + ((a - c) ** 2).sum(-1))
    return 4.0 * np.sqrt(3.0) * area / np.maximum(edges, 1e-300)


def triangles(points, faces):
    """Triangles of the faces for the peers that take only triangles: a
    polygon becomes the fan of the point whose fan's worst triangle is the
    best (so a collinear hanging node makes no zero-area triangle, as a
    fixed fan would); triangles stay as they are."""
    out = []
    for face in faces:
        n = len(face)
        if n == 3:
            out.append(list(face))
            continue
        p = points[face]
        best, best_quality = 0, -1.0
        for apex in range(n):
            order = [(apex + i) % n for i in range(n)]
            q = triangle_quality(p[order[0]][None], p[order[1:-1]],
                                 p[order[2:]]).min()
            if q > best_quality:
                best, best_quality = apex, q
        order = [face[(best + i) % n] for i in range(n)]
        out += [[order[0], order[i], order[i + 1]] for i in range(1, n - 1)]
    return np.array(out, dtype=np.int64)


def read_csv(path):
    """A csv with a header row as a dict of float arrays."""
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, k] for k, name in enumerate(names)}


def run(args, cwd, env=None):
    """Run a command; (seconds, output); raise on failure."""
    start = time.perf_counter()
    proc = subprocess.run(args, cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=TIMEOUT)
    seconds = time.perf_counter() - start
    output = proc.stdout + proc.stderr
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(args)} failed ({proc.returncode}):\n"
                           + output[-3000:])
    return seconds, output


class Estimator:
    """Base: a name, where it applies, and how it runs on a mesh."""
    name = ""
    #: Runs on 2D and wedge sections (through an OpenFOAM case) too
    sections = False
    #: Python module or program it needs
    needs = ()

    def applies(self, family):
        return self.sections or not family.section

    def available(self):
        """None, or why the estimator cannot run here."""
        import importlib
        for need in self.needs:
            if need.startswith("exe:"):
                if not shutil.which(need[4:]):
                    return f"{need[4:]} not on PATH (./Allwmake)"
            else:
                try:
                    importlib.import_module(need)
                except ImportError as err:
                    return str(err)
        return None

    def run(self, level, obj, work, repeat):
        """Results on one mesh (its OBJ file `obj`, a scratch dir)."""
        raise NotImplementedError


# ----------------------------------------------------------------------------
# libcurvature
# ----------------------------------------------------------------------------

def listed_names(help_text, option):
    """The names an option's help lists: '-scheme <name>  Area scheme: a b
    c (default x)' gives [a, b, c]; [] if there is no such option."""
    lines = help_text.splitlines()
    for k, line in enumerate(lines):
        if re.match(rf"\s+-{option}\s", line):
            text = line
            for more in lines[k + 1:]:
                if re.match(r"\s+-\w", more) or not more.strip():
                    break
                text += " " + more.strip()
            body = text.split(":", 1)[1] if ":" in text else ""
            body = body.split("(default")[0]
            return [w for w in body.split() if re.fullmatch(r"[\w.-]+", w)]
    return []


def read_conf(path=CONF):
    """(name, options) of the lines 'name | options' of estimators.conf."""
    entries = []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                name, options = (s.strip() for s in line.split("|", 1))
                entries.append((name, shlex.split(options)))
    return entries


def libcurvature_option_sets(extra=()):
    """Every option set: estimators.conf's, the `extra` (name, options),
    then a `-scheme X` and an `-estimator Y` for each name the utility's
    help lists that no set names yet."""
    sets = read_conf() + list(extra)
    exe = shutil.which("surfaceCurvature")
    if exe is None:
        return sets
    help_text = subprocess.run([exe, "-help"], capture_output=True,
                               text=True, timeout=60).stdout
    named = {w for _, options in sets for w in options}
    for option in ("scheme", "estimator"):
        for word in listed_names(help_text, option):
            if word not in named:
                sets.append((f"libcurvature {word}", [f"-{option}", word]))
    return sets


class Libcurvature(Estimator):
    """surfaceCurvature (patchCurvature on sections) with options."""
    sections = True
    needs = ("exe:surfaceCurvature", "exe:surfaceMeshInfo")

    def __init__(self, name, options):
        self.name = name
        self.options = list(options)

    #: surface file -> the time of reading it, measured once per run
    _reading_times = {}

    @classmethod
    def _reading(cls, obj, work, repeat):
        """Median wall-clock time of OpenFOAM's surfaceMeshInfo on the same
        file: start-up and reading the surface, as the utility does."""
        if obj not in cls._reading_times:
            cls._reading_times[obj] = statistics.median(
                run(["surfaceMeshInfo", obj], work)[0] for _ in range(repeat))
        return cls._reading_times[obj]

    def run(self, level, obj, work, repeat):
        if level.case is not None:
            return [self._run_case(level, work, repeat)]
        csv = os.path.join(work, "libcurvature.csv")
        # The printed constraint is the thesis's aggregate, which the
        # benchmark computes for every peer (metrics.constraint_value)
        _, out = run(["surfaceCurvature", obj, *self.options, "-csv", csv,
                      "-aggregate", "faces"], work)
        data = read_csv(csv)
        seconds = statistics.median(
            run(["surfaceCurvature", obj, *self.options], work)[0]
            for _ in range(repeat)) - self._reading(obj, work, repeat)
        printed = float(re.search(r"Constraint value[^:]*:\s*(\S+)",
                                  out).group(1))
        return [Result(self.name, data["H"], data["K"],
                       data["totalCurvature"], seconds=max(seconds, 0.0),
                       printed_constraint=printed)]

    def _run_case(self, level, work, repeat):
        import foamcase
        import test_patchEdges as edges
        env = foamcase.foam_environment()
        args = ["patchCurvature", "-patches", f"({level.patch})",
                *self.options]
        run(args, level.case, env)
        fields = edges.point_fields(level.case)
        values = {q: fields[f][level.labels] for q, f in
                  (("H", "pointH"), ("K", "pointK"),
                   ("total", "pointTotalCurvature"))}
        # Sections have a few hundred points: no time is measured
        return Result(self.name, values["H"], values["K"], values["total"])


# ----------------------------------------------------------------------------
# Python peers
# ----------------------------------------------------------------------------

class Vtk(Estimator):
    name = "VTK vtkCurvatures"
    needs = ("vtk",)

    def run(self, level, obj, work, repeat):
        import vtk
        from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy
        tris = triangles(level.points, level.faces)
        points = vtk.vtkPoints()
        points.SetData(numpy_to_vtk(np.ascontiguousarray(level.points),
                                    deep=True))
        cells = vtk.vtkCellArray()
        offsets = np.arange(0, 3 * len(tris) + 1, 3, dtype=np.int64)
        cells.SetData(numpy_to_vtk(offsets, deep=True,
                                   array_type=vtk.VTK_ID_TYPE),
                      numpy_to_vtk(tris.ravel(), deep=True,
                                   array_type=vtk.VTK_ID_TYPE))
        poly = vtk.vtkPolyData()
        poly.SetPoints(points)
        poly.SetPolys(cells)
        values, seconds = {}, 0.0
        for kind, setter in (("H", "SetCurvatureTypeToMean"),
                             ("K", "SetCurvatureTypeToGaussian")):
            filt = vtk.vtkCurvatures()
            filt.SetInputData(poly)
            getattr(filt, setter)()
            start = time.perf_counter()
            filt.Update()
            seconds += time.perf_counter() - start
            values[kind] = vtk_to_numpy(
                filt.GetOutput().GetPointData().GetScalars()).copy()
        return [from_mean_gauss(self.name, values["H"], values["K"],
                                seconds)]


class IglCotangent(Estimator):
    name = "libigl cotangent"
    needs = ("igl", "scipy")

    def run(self, level, obj, work, repeat):
        import igl
        V = np.ascontiguousarray(level.points, dtype=float)
        F = triangles(level.points, level.faces)
        start = time.perf_counter()
        L = igl.cotmatrix(V, F)
        M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI)
        area = M.diagonal()
        HN = -(L @ V) / area[:, None]
        normals = igl.per_vertex_normals(V, F)
        H = 0.5 * np.sign(np.einsum("ij,ij->i", HN, normals)) \
            * np.linalg.norm(HN, axis=1)
        K = igl.gaussian_curvature(V, F) / area
        seconds = time.perf_counter() - start
        return [from_mean_gauss(self.name, H, K, seconds)]


class IglQuadric(Estimator):
    name = "libigl quadric"
    needs = ("igl",)

    def run(self, level, obj, work, repeat):
        import igl
        V = np.ascontiguousarray(level.points, dtype=float)
        F = triangles(level.points, level.faces)
        start = time.perf_counter()
        out = igl.principal_curvature(V, F)
        seconds = time.perf_counter() - start
        return [from_principal(self.name, out[2], out[3], seconds)]


class Trimesh(Estimator):
    name = "trimesh measures (r = 2h)"
    needs = ("trimesh", "rtree")

    def run(self, level, obj, work, repeat):
        import trimesh
        from trimesh import curvature
        V = np.asarray(level.points, dtype=float)
        mesh = trimesh.Trimesh(V, triangles(V, level.faces), process=False)
        radius = 2.0 * meshes.mean_edge_length(V, level.faces)
        start = time.perf_counter()
        area = curvature.sphere_ball_intersection(1.0, radius)
        H = curvature.discrete_mean_curvature_measure(mesh, V, radius) / area
        K = curvature.discrete_gaussian_curvature_measure(mesh, V,
                                                          radius) / area
        seconds = time.perf_counter() - start
        return [from_mean_gauss(self.name, H, K, seconds)]


def meshlab_scalars(level, apply, kinds):
    """The vertex scalars a pymeshlab filter leaves, for each kind: a fresh
    MeshSet of the mesh's triangles per kind; (values, seconds of each
    filter call)."""
    import pymeshlab
    tris = triangles(level.points, level.faces)
    values, seconds = {}, []
    for kind in kinds:
        ms = pymeshlab.MeshSet()
        ms.add_mesh(pymeshlab.Mesh(np.asarray(level.points, float), tris))
        start = time.perf_counter()
        apply(ms, kind)
        seconds.append(time.perf_counter() - start)
        values[kind] = ms.current_mesh().vertex_scalar_array().copy()
    return values, seconds


class MeshLabQuadric(Estimator):
    name = "MeshLab quadric fitting"
    needs = ("pymeshlab",)

    def run(self, level, obj, work, repeat):
        kinds = ("Max Curvature", "Min Curvature")
        values, seconds = meshlab_scalars(
            level, lambda ms, kind:
            ms.compute_curvature_principal_directions_per_vertex(
                method="Quadric Fitting", curvcolormethod=kind,
                autoclean=False), kinds)
        # One call fits and gives both; the second only shows the other
        return [from_principal(self.name, *(values[k] for k in kinds),
                               seconds[0])]


class MeshLabDiscrete(Estimator):
    name = "MeshLab discrete"
    needs = ("pymeshlab",)

    def run(self, level, obj, work, repeat):
        kinds = ("Mean Curvature", "Gaussian Curvature")
        values, seconds = meshlab_scalars(
            level, lambda ms, kind:
            ms.compute_scalar_by_discrete_curvature_per_vertex(
                curvaturetype=kind), kinds)
        return [from_mean_gauss(self.name, *(values[k] for k in kinds),
                                sum(seconds))]


# ----------------------------------------------------------------------------
# Programs of the benchmark (tests/benchmarks/Benchmark-*)
# ----------------------------------------------------------------------------

class CgalJet(Estimator):
    """CGAL's jet fitting, every degree and ring count in one run."""
    name = "CGAL jet fitting"
    needs = ("exe:Benchmark-jetFitting",)

    def __init__(self, degrees=JET_DEGREES, rings=JET_RINGS):
        self.degrees, self.rings = tuple(degrees), tuple(rings)

    def run(self, level, obj, work, repeat):
        prefix = os.path.join(work, "jet")
        _, out = run(["Benchmark-jetFitting", obj, "-csv", prefix,
                      "-degrees", "(" + " ".join(map(str, self.degrees)) + ")",
                      "-rings", "(" + " ".join(map(str, self.rings)) + ")"],
                     work)
        seconds = {(int(d), int(r)): float(s) for d, r, s in re.findall(
            r"jetFitting degree (\d+) rings (\d+) seconds (\S+)", out)}
        results = []
        for d in self.degrees:
            for r in self.rings:
                data = read_csv(f"{prefix}_d{d}_r{r}.csv")
                results.append(Result(
                    f"CGAL jet d{d} r{r}", data["H"], data["K"],
                    data["totalCurvature"], ok=data["ok"] > 0,
                    seconds=seconds[(d, r)], group=self.name,
                    config={"degree": d, "rings": r}))
        return results


class FaMesh(Estimator):
    """OpenFOAM's finite-area curvature on the same patch."""
    name = "OpenFOAM faMesh"
    sections = True
    needs = ("exe:Benchmark-faCurvature", "exe:extrudeMesh")

    def _case(self, level, work):
        """The case and the faMesh boundary of its patch's edges."""
        import foamcase
        if level.case is not None:
            if level.patch == "sphere":     # the wedge
                edges = {name: ("wedge", name) for name in ("front", "back")}
            else:
                edges = {"frontAndBack": ("empty", "frontAndBack")}
            return level.case, level.patch, edges
        env = foamcase.foam_environment()
        case = foamcase.extruded_case(work, "faMesh", level.mesh, env)
        edges = {}
        if level.mesh.boundary_points().any():
            edges = {"sides": ("patch", "sides")}
        return case, "originalPatch", edges

    def run(self, level, obj, work, repeat):
        import foamcase
        case, patch, edges = self._case(level, work)
        boundary = "\n".join(
            f"    {name} {{ type {kind}; ownerPolyPatch {patch}; "
            f"neighbourPolyPatch {neighbour}; }}"
            for name, (kind, neighbour) in edges.items())
        foamcase.write_dict(
            os.path.join(case, "constant", "faMesh", "faMeshDefinition"),
            "faMeshDefinition",
            f"polyMeshPatches 1({patch});\nboundary\n{{\n{boundary}\n}}")
        # The finite-area schemes: those of the case (foamcase.make_case)
        shutil.copy(os.path.join(case, "system", "fvSchemes"),
                    os.path.join(case, "system", "faSchemes"))
        foamcase.write_dict(os.path.join(case, "system", "faSolution"),
                            "faSolution", "")
        csv = os.path.join(work, "faMesh.csv")
        env = foamcase.foam_environment()
        times = []
        for _ in range(repeat):
            _, out = run(["Benchmark-faCurvature", "-csv", csv], case, env)
            times.append(float(re.search(r"faCurvature faces \d+ seconds "
                                         r"(\S+)", out).group(1)))
        data = read_csv(csv)
        centres = np.column_stack([data["x"], data["y"], data["z"]])
        return [Result(self.name, data["H"], at="faces", centres=centres,
                       seconds=statistics.median(times))]


PEERS = {
    "vtk": Vtk, "igl-cotangent": IglCotangent, "igl-quadric": IglQuadric,
    "trimesh": Trimesh, "meshlab-quadric": MeshLabQuadric,
    "meshlab-discrete": MeshLabDiscrete, "cgal": CgalJet, "famesh": FaMesh,
}


def all_estimators(extra_libcurvature=()):
    """libcurvature's option sets, then every peer."""
    return ([Libcurvature(name, options) for name, options
             in libcurvature_option_sets(extra_libcurvature)]
            + [cls() for cls in PEERS.values()])
