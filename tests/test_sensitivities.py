# SPDX-License-Identifier: GPL-3.0-or-later
"""dC/dx of the constraint value (the reverse sweep) against central
differences of the value itself, as a user would take them from outside:
surfaceCurvature prints the constraint value with 17 digits.

Checked on random points of jittered meshes of each kind (triangles,
quadrilaterals, polygons with hanging nodes, open surfaces with and without
their boundary points), for every area scheme and both aggregates; through
the function object: the pointSensitivity field of patchCurvature equals
surfaceCurvature's gradient, and decomposed runs give the serial field; and
on walls that end on other patches (a half sphere on a symmetryPlane, a 2D
cylinder, a sphere in a wedge) against central differences of the
function object's value over moved meshes.

Tolerance: |FD - dC/dx| <= 1e-6 max|dC/dx| (the issue's "relative 1e-6
where smooth").  Central differences with h = 1e-6 (the meshes are of unit
size) have a truncation error ~h^2 and a round-off error ~1e-16 C/h, both
far below it (measured: 1e-9 to 2e-8).  The meshes are jittered (2 % of an
edge, fixed seed) so that no triangle sits on the 90 degree switch of
correctedVoronoi, GAC and SGAC, where the derivative is that of the branch
taken and central differences straddle the branches.
"""

import os
import re

import numpy as np
import pytest

from foamcase import (
    PARALLEL_RTOL, decompose, extruded_case, mpirun, read_points, rel_diff,
    run)
import surfaces
from conftest import SCHEMES

#: Agreement required with central differences, relative to max |dC/dx|
FD_RTOL = 1e-6
#: The finite-difference step (meshes of unit size)
STEP = 1e-6


def jittered(mesh, amount=0.02, seed=7):
    """The mesh with every point moved at random by about amount times its
    shortest edge (fixed seed)."""
    rng = np.random.default_rng(seed)
    points = np.array(mesh.points, dtype=float)
    shortest = np.full(len(points), np.inf)
    for f in mesh.faces:
        for a, b in zip(f, list(f[1:]) + [f[0]]):
            length = np.linalg.norm(points[a] - points[b])
            shortest[a] = min(shortest[a], length)
            shortest[b] = min(shortest[b], length)
    points += amount * shortest[:, None] * rng.standard_normal(points.shape)
    return surfaces.Mesh(points, mesh.faces)


def polygon_cylinder():
    """A cylinder with hanging nodes snapped onto it (test_polygons)."""
    from test_polygons import hanging_cylinder
    return hanging_cylinder(True)[0]


MESHES = {
    "triangles": lambda: jittered(surfaces.icosphere(2)),
    "quads": lambda: jittered(surfaces.torus_quads(10, 7)),
    "polygons": lambda: jittered(polygon_cylinder()),
    "open": lambda: jittered(surfaces.saddle(6)),
}


def constraint(surface_curvature, path, options, csv=False):
    code, out, table = surface_curvature(path, *options, csv=csv)
    assert code == 0, out
    value = float(re.search(r"Constraint value[^:]*:\s*(\S+)", out).group(1))
    return value, table


def check_gradient(surface_curvature, tmp_path, mesh, options, n_points=3,
                   seed=3, candidates=None, step=STEP):
    """Central differences of the printed value at n_points random points
    (of candidates, default every point), each direction, against the
    csv's dCdx, dCdy, dCdz."""
    path = os.path.join(str(tmp_path), "surface.obj")
    mesh.write_obj(path, precision=17)
    _, table = constraint(surface_curvature, path,
                          options + ["-sensitivities"], csv=True)
    gradient = np.stack([table["dCdx"], table["dCdy"], table["dCdz"]],
                        axis=1)
    scale = np.abs(gradient).max()
    assert scale > 0
    rng = np.random.default_rng(seed)
    worst = 0.0
    if candidates is None:
        candidates = len(mesh.points)
    for k in rng.choice(candidates, n_points, replace=False):
        for c in range(3):
            values = []
            for sign in (1, -1):
                points = np.array(mesh.points, dtype=float)
                points[k, c] += sign * step
                surfaces.Mesh(points, mesh.faces).write_obj(path,
                                                            precision=17)
                values.append(constraint(surface_curvature, path,
                                         options)[0])
            fd = (values[0] - values[1]) / (2 * step)
            worst = max(worst, abs(fd - gradient[k, c]) / scale)
    return worst


@pytest.mark.parametrize("aggregate", ["faces", "points"])
@pytest.mark.parametrize("scheme", SCHEMES)
@pytest.mark.parametrize("kind", sorted(MESHES))
def test_gradient_matches_finite_differences(surface_curvature, tmp_path,
                                             kind, scheme, aggregate):
    options = ["-scheme", scheme, "-aggregate", aggregate]
    worst = check_gradient(surface_curvature, tmp_path, MESHES[kind](),
                           options)
    assert worst <= FD_RTOL, worst


#: The mesh-independent aggregates (curvatureAggregate) and the options
#: they need (KS: rho of units 1/kappa; these meshes have kappa of order 1)
MESH_INDEPENDENT = {"mean": [], "pointMean": [], "integral": [],
                    "KS": ["-rho", "2"]}


@pytest.mark.parametrize("aggregate", ["mean", "integral", "KS"])
@pytest.mark.parametrize("kind", sorted(MESHES))
def test_gradient_of_face_aggregates(surface_curvature, tmp_path, kind,
                                     aggregate):
    """The face aggregates differ from the thesis's only after the face
    values and areas (dC/dkappa_f, dC/dS_f): one scheme suffices."""
    options = ["-aggregate", aggregate] + MESH_INDEPENDENT[aggregate]
    worst = check_gradient(surface_curvature, tmp_path, MESHES[kind](),
                           options)
    assert worst <= FD_RTOL, worst


@pytest.mark.parametrize("scheme", SCHEMES)
@pytest.mark.parametrize("kind", sorted(MESHES))
def test_gradient_of_point_mean(surface_curvature, tmp_path, kind, scheme):
    """pointMean also depends on the vertex areas A_M, whose derivative
    runs through each scheme's parts in the estimator's reverse sweep."""
    options = ["-scheme", scheme, "-aggregate", "pointMean"]
    worst = check_gradient(surface_curvature, tmp_path, MESHES[kind](),
                           options)
    assert worst <= FD_RTOL, worst


@pytest.mark.parametrize("kind", ["open", "polygons"])
def test_gradient_without_boundary_points(surface_curvature, tmp_path, kind):
    """-excludeBoundary: the boundary points' one-sided estimates stay out
    (they enter by default, as in the other tests)."""
    worst = check_gradient(surface_curvature, tmp_path, MESHES[kind](),
                           ["-excludeBoundary"])
    assert worst <= FD_RTOL, worst


def test_gradient_of_flat_wall_is_tangential(surface_curvature, tmp_path):
    """A flat wall has C = 0 and gradient 0 (C >= 0 is at its minimum)."""
    path = os.path.join(str(tmp_path), "flat.obj")
    mesh = surfaces.saddle(5, a=0.0, b=0.0)
    mesh.write_obj(path)
    value, table = constraint(surface_curvature, path, ["-sensitivities"],
                              csv=True)
    assert value <= 1e-12
    assert np.abs(table["dCdz"]).max() <= 1e-9


def point_vectors(path, n):
    """The internal values of a pointVectorField."""
    with open(path) as f:
        text = f.read()
    body = text[text.index("internalField"):]
    if "nonuniform" not in body[:body.index(";")]:
        return np.zeros((n, 3))
    body = body[body.index("(", body.index("nonuniform")) + 1:]
    return np.array([v.split() for v in
                     re.findall(r"\(([^()]*)\)", body)[:n]], dtype=float)


@pytest.mark.parametrize("aggregate", ["mean", "pointMean"])
@pytest.mark.parametrize("n", [2])
def test_function_object_sensitivities(tmp_path, env, n, aggregate):
    """patchCurvature -sensitivities writes dC/dx as a pointVectorField
    equal to surfaceCurvature's gradient (matched by coordinates), and
    mpirun -np 2 gives the serial field to 1e-10 (points on the processor
    boundary included; pointMean: their vertex areas' part summed over the
    copies)."""
    mesh = jittered(surfaces.torus_quads(12, 8))
    case = extruded_case(tmp_path, "torus", mesh, env)
    options = ["-aggregate", aggregate]
    run(["patchCurvature", "-patches", "(originalPatch)", "-sensitivities"]
        + options, case, env)
    points = read_points(case)
    field = os.path.join(case, "0", "patchCurvature:pointSensitivity")
    serial = point_vectors(field, len(points))
    assert os.path.isfile(os.path.join(case, "0",
                                       "patchCurvature:normalSensitivity"))

    csv = os.path.join(case, "gradient.csv")
    run(["surfaceCurvature", "surface.obj", "-sensitivities", "-csv", csv]
        + options, case, env)
    data = np.genfromtxt(csv, delimiter=",", names=True)
    key = {tuple(np.round(p, 9)): i for i, p in enumerate(points)}
    index = [key[tuple(np.round(p, 9))]
             for p in np.stack([data["x"], data["y"], data["z"]], axis=1)]
    gradient = np.stack([data["dCdx"], data["dCdy"], data["dCdz"]], axis=1)
    assert rel_diff(serial[index], gradient) <= 1e-10

    decompose(case, n, env)
    for proc in range(n):
        stale = os.path.join(case, f"processor{proc}", "0",
                             "patchCurvature:pointSensitivity")
        if os.path.exists(stale):
            os.remove(stale)
    run(mpirun(n) + ["patchCurvature", "-patches", "(originalPatch)",
                     "-sensitivities", "-parallel"] + options, case, env)
    os.remove(field)
    run(["reconstructPar", "-withZero", "-fields",
         "(patchCurvature:pointSensitivity)"], case, env)
    parallel = point_vectors(field, len(points))
    assert rel_diff(parallel, serial) <= PARALLEL_RTOL


def test_sensitivity_fields_need_the_entry(tmp_path, surface_curvature):
    """Selecting pointSensitivity without sensitivities is an error that
    says what to set."""
    path = os.path.join(str(tmp_path), "sphere.obj")
    surfaces.icosphere(1).write_obj(path)
    code, out, _ = surface_curvature(path, "-fields", "(pointSensitivity)")
    assert code != 0 and "sensitivities" in out


# ----------------------------------------------------------------------------
# Walls ending on symmetry, empty and wedge patches (patch edges)
# ----------------------------------------------------------------------------

def write_points(case, time, points):
    """A polyMesh/points file of a later time (moved points)."""
    os.makedirs(os.path.join(case, time, "polyMesh"), exist_ok=True)
    with open(os.path.join(case, time, "polyMesh", "points"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class vectorField; "
                f'location "{time}/polyMesh"; object points; }}\n'
                f"{len(points)}\n(\n"
                + "\n".join("({:.17g} {:.17g} {:.17g})".format(*p)
                            for p in points)
                + "\n)\n")


def check_case_gradient(case, env, patches, candidates, n_points=3,
                        seed=5, options=(), step=STEP):
    """The pointSensitivity of patchCurvature at time 0 against central
    differences of its .dat constraint over moved copies of the mesh (one
    time directory each, one run of the utility); options are added to
    both runs."""
    from foamcase import dat_file, read_dat
    options = list(options)
    run(["patchCurvature", "-patches", patches, "-sensitivities"] + options,
        case, env)
    points = read_points(case)
    gradient = point_vectors(
        os.path.join(case, "0", "patchCurvature:pointSensitivity"),
        len(points))
    shutil_rm(os.path.join(case, "postProcessing"))

    rng = np.random.default_rng(seed)
    chosen = rng.choice(candidates, n_points, replace=False)
    moves = [(k, c, s) for k in chosen for c in range(3) for s in (1, -1)]
    for t, (k, c, s) in enumerate(moves, start=1):
        moved = points.copy()
        moved[k, c] += s * step
        write_points(case, str(t), moved)
    run(["patchCurvature", "-patches", patches, "-noZero",
         "-noWriteFields"] + options, case, env)
    values = [r["constraint"] for r in read_dat(dat_file(case))[0]]
    assert len(values) == len(moves)
    scale = np.abs(gradient).max()
    worst = 0.0
    for i in range(0, len(moves), 2):
        k, c, _ = moves[i]
        fd = (values[i] - values[i + 1]) / (2 * step)
        worst = max(worst, abs(fd - gradient[k, c]) / scale)
    return worst


def shutil_rm(path):
    import shutil
    shutil.rmtree(path, ignore_errors=True)


@pytest.mark.parametrize("aggregate", ["mean", "pointMean"])
def test_gradient_half_sphere_symmetry(tmp_path, env, aggregate):
    """The mirrored ring of points on a symmetryPlane, and its neighbours
    (pointMean: the mirrored vertex areas too)."""
    from test_patchEdges import half_sphere_case, patch_points
    case = half_sphere_case(tmp_path, env)
    wall, _ = patch_points(case, "originalPatch")
    points = read_points(case)
    near_plane = wall[points[wall, 2] < 0.3]
    worst = check_case_gradient(case, env, "(originalPatch)", near_plane,
                                options=["-aggregate", aggregate])
    assert worst <= FD_RTOL, worst


@pytest.mark.parametrize("aggregate", ["mean", "pointMean"])
def test_gradient_2D_cylinder(tmp_path, env, aggregate):
    """Section points of a 2D case (graded, so the spacing is uneven).
    pointMean reads their vertex areas, of the strip's rectangles split
    into right triangles: exactly on the 90 degree switch of SGAC, where
    the parts are not twice differentiable and central differences have an
    error of order h (measured 2.4e-5 at h = 1e-6, 2.4e-6 at 1e-7), so it
    is checked with voronoi's smooth parts, and h = 1e-7 (the strip's
    large third derivatives: 7.7e-6 at 1e-6, 8.7e-8 at 1e-7)."""
    from test_patchEdges import (annulus_blockMeshDict, blockMesh_case,
                                 patch_points)
    case = blockMesh_case(
        tmp_path, "cylinder",
        annulus_blockMeshDict(0.5, 2.0, 8, 4, 0.1, "empty", 3), env)
    wall, _ = patch_points(case, "cylinder")
    options = ["-aggregate", aggregate]
    step = STEP
    if aggregate == "pointMean":
        options += ["-scheme", "voronoi"]
        step = 1e-7
    worst = check_case_gradient(case, env, "(cylinder)", wall,
                                options=options, step=step)
    assert worst <= FD_RTOL, worst


def test_gradient_wedge_sphere(tmp_path, env):
    """Axisymmetric section points away from the axis (at the axis k2 = k1
    is a switch, not differentiable)."""
    from test_patchEdges import (blockMesh_case, patch_points,
                                 wedge_sphere_blockMeshDict)
    case = blockMesh_case(tmp_path, "wedge",
                          wedge_sphere_blockMeshDict(0.5, 2.0, 8, 3), env)
    wall, _ = patch_points(case, "sphere")
    points = read_points(case)
    off_axis = wall[np.hypot(points[wall, 0], points[wall, 1]) > 0.1]
    worst = check_case_gradient(case, env, "(sphere)", off_axis)
    assert worst <= FD_RTOL, worst


def test_tutorial_roughSurface(tmp_path, env):
    """tutorials/roughSurface in a short form (8 cycles): the constraint
    falls at every cycle (the backtracking step guarantees it) and to less
    than 0.6 of its start (measured 0.3007 -> 0.0827 in 8 cycles), the
    pictures are written."""
    import shutil
    from foamcase import REPO_DIR
    case = os.path.join(str(tmp_path), "roughSurface")
    shutil.copytree(os.path.join(REPO_DIR, "tutorials", "roughSurface"), case)
    _, out = run(["./Allrun", "8"], case, env)
    history = np.loadtxt(os.path.join(case, "history.csv"), delimiter=",",
                         skiprows=1)
    assert len(history) == 9
    assert np.all(np.diff(history[:, 1]) < 0)
    assert history[-1, 1] < 0.6 * history[0, 1]
    assert "decreasing at every cycle: True" in out
    for picture in ("constraintHistory.png", "totalCurvature_before.png",
                    "totalCurvature_after.png"):
        assert os.path.getsize(os.path.join(case, picture)) > 1000


def test_sensitivity_fields_reach_paraview(tmp_path, env):
    """foamToVTK writes pointSensitivity (3 components) and
    normalSensitivity onto the patch's .vtp, which ParaView opens: the XML
    is read here and the point array has the field's values."""
    import xml.etree.ElementTree as ElementTree
    mesh = jittered(surfaces.torus_quads(8, 6))
    case = extruded_case(tmp_path, "torus", mesh, env)
    run(["patchCurvature", "-patches", "(originalPatch)", "-sensitivities"],
        case, env)
    run(["foamToVTK", "-time", "0"], case, env)
    vtp = [os.path.join(root, f) for root, _, files in os.walk(
        os.path.join(case, "VTK")) for f in files
        if f == "originalPatch.vtp"]
    assert len(vtp) == 1, vtp
    tree = ElementTree.parse(vtp[0])
    arrays = {a.get("Name"): a for a in tree.iter("DataArray")}
    vector = arrays["patchCurvature:pointSensitivity"]
    assert vector.get("NumberOfComponents") == "3"
    assert "patchCurvature:normalSensitivity" in arrays
    if vector.get("format") == "binary":
        # base64 of a byte-count header and the values
        import base64
        header = 8 if tree.getroot().get("header_type") == "UInt64" else 4
        dtype = {"Float32": np.float32, "Float64": np.float64}[
            vector.get("type")]
        values = np.frombuffer(base64.b64decode(vector.text.strip())[header:],
                               dtype=dtype)
    else:
        values = np.array(vector.text.split(), dtype=float)
    points = read_points(case)
    field = point_vectors(
        os.path.join(case, "0", "patchCurvature:pointSensitivity"),
        len(points))
    assert values.size == 3 * len(mesh.points)
    assert np.isclose(np.abs(values).max(), np.abs(field).max(), rtol=1e-6)


@pytest.mark.parametrize("scheme", SCHEMES)
def test_gradient_finite_on_bad_geometry(surface_curvature, tmp_path, scheme):
    """A zero-area sliver, a duplicate point and a non-manifold fin: the
    gradient is finite everywhere (bad geometry never puts NaN into dC/dx
    any more than into C)."""
    mesh = surfaces.saddle(5)
    a, b = mesh.faces[0][0], mesh.faces[0][1]
    points = np.vstack([mesh.points, 0.5 * (mesh.points[a] + mesh.points[b]),
                        mesh.points[b] + [0, 0, 0.3]])
    n = len(mesh.points)
    faces = mesh.faces + [[a, n, b], [a, b, n + 1]]
    path = os.path.join(str(tmp_path), "bad.obj")
    surfaces.Mesh(points, faces).write_obj(path)
    code, out, csv = surface_curvature(path, "-scheme", scheme, "-sensitivities")
    assert code == 0, out
    for column in ("dCdx", "dCdy", "dCdz"):
        assert np.all(np.isfinite(csv[column])), column
    assert np.isfinite(float(re.search(r"Constraint value[^:]*:\s*(\S+)",
                                       out).group(1)))


@pytest.mark.parametrize("polygons", ["centroid", "centroidQuads",
                                      "fanAverage"])
def test_gradient_other_polygon_treatments(surface_curvature, tmp_path,
                                           polygons):
    """The virtual centres (prolonged, restricted) and the plain fan
    average; validFans, the default, is in the tests above."""
    worst = check_gradient(surface_curvature, tmp_path, MESHES["polygons"](),
                           ["-polygons", polygons])
    assert worst <= FD_RTOL, worst
