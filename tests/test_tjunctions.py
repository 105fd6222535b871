# SPDX-License-Identifier: GPL-3.0-or-later
"""T-junctions: a collinear hanging node is not a vertex
of the wall's shape.  Its faces are treated as the conforming faces they
refine (surface/hangingNodes) and its values are interpolated along its
chord (kernels/hangingNodeInterpolation), so a mesh with T-junctions gives
the values of the conforming mesh, whatever the estimator.

The mesh is the accuracy benchmark's t_junction_pipe (R = 1, normals
towards the axis, H = -1/2): 24 quads around, one pentagon whose fifth
point is a hanging node on the chord of its top edge, above it two fine
quads that share it and a second collinear node ('top') on the open end.
The conforming pipe is the same pipe without the split (the same points
but those two).  Before this treatment every estimator gave H = 0 at the
hanging node and about -0.66 at its two chord ends.
"""

import os
import re
import sys

import numpy as np
import pytest

import surfaces
from test_polygons import quadtree_wall

TESTS_DIR = os.path.dirname(os.path.abspath(__file__))
BENCHMARK_DIR = os.path.join(TESTS_DIR, "benchmarks", "accuracy")
if BENCHMARK_DIR not in sys.path:
    sys.path.insert(0, BENCHMARK_DIR)

import meshes  # noqa: E402

#: The issue's target: every interior point within 2 % of -1/(2R)
H_EXACT = -0.5
H_RTOL = 0.02

#: The estimators of the issue's target (the default is cotangent SGAC)
ESTIMATORS = {
    "SGAC": [],
    "voronoi": ["-scheme", "voronoi"],
    "fitted": ["-estimator", "fitted"],
    "blended": ["-estimator", "blended"],
}

#: Equality with the conforming mesh at the points both have: the same
#: points and the same (conforming) faces, only the order of the faces and
#: so of the sums differs (round-off, measured below 1e-13 for the
#: cotangent; the fits solve the same least-squares problems with their
#: samples in another order: measured below 1e-11)
CONFORMING_ATOL = 1e-9


def pipes(level=0, snap=False):
    """(T-junction pipe, conforming pipe, hanging, top) for one level."""
    mesh = meshes.t_junction_pipe(level, snap)
    n_points = len(mesh.points)
    hanging, top = n_points - 2, n_points - 1
    faces, merged = [], []
    for f in mesh.faces:
        f = list(f)
        if hanging in f and top in f:
            merged.append(f)
        elif hanging in f:
            faces.append([p for p in f if p != hanging])
        else:
            faces.append(f)
    # The two fine quads' union without the two nodes: the coarse quad
    faces.append(_union_quad(*merged, hanging, top))
    conforming = surfaces.Mesh(mesh.points[:hanging], faces)
    return mesh, conforming, hanging, top


def chord_ends(mesh, hanging, top):
    """The hanging node's neighbours in the pentagon (its chord's ends)."""
    coarse = [f for f in mesh.faces if hanging in f and top not in f][0]
    k = list(coarse).index(hanging)
    return [coarse[k - 1], coarse[(k + 1) % len(coarse)]]


def _union_quad(a, b, hanging, top):
    """The quad both fine faces refine, oriented as they are: walk the
    union's boundary (half-edges that are not shared), the nodes dropped."""
    half = set()
    for f in (a, b):
        for i in range(len(f)):
            e = (f[i], f[(i + 1) % len(f)])
            if (e[1], e[0]) in half:
                half.remove((e[1], e[0]))
            else:
                half.add(e)
    nxt = dict(half)
    start = next(p for p in nxt if p not in (hanging, top))
    cycle, p = [], start
    while True:
        if p not in (hanging, top):
            cycle.append(p)
        p = nxt[p]
        if p == start:
            break
    assert len(cycle) == 4
    return cycle


def run(surface_curvature, tmp_path, mesh, name, options):
    path = os.path.join(str(tmp_path), name + ".obj")
    mesh.write_obj(path, precision=17)
    code, out, table = surface_curvature(path, *options)
    assert code == 0, out
    return out, table


def interior(mesh):
    z = mesh.points[:, 2]
    return (z > 1e-9) & (z < z.max() - 1e-9)


def flag_counts(out):
    line = [l for l in out.splitlines() if l.startswith("Flagged points:")]
    if not line:
        return {}
    words = line[0].split(":", 1)[1].split()
    return {name: int(n) for name, n in zip(words[::2], words[1::2])}


@pytest.mark.parametrize("estimator", sorted(ESTIMATORS))
def test_collinear_pipe_is_the_conforming_pipe(surface_curvature, tmp_path,
                                               estimator):
    """Every interior point as close to H = -1/2 as the conforming pipe's
    worst, and within 2 % with the cotangent (before: 0 at the node, -0.66
    at its chord ends: 100 % and 32 % off), the values those of the
    conforming pipe at every point both have (CONFORMING_ATOL), the hanging
    node's the interpolation of its chord ends (t = 1/2 here: their
    mean, to round-off), and both nodes flagged hangingNode."""
    mesh, conforming, hanging, top = pipes()
    options = ESTIMATORS[estimator]
    out, t = run(surface_curvature, tmp_path, mesh, "tjunction", options)
    _, c = run(surface_curvature, tmp_path, conforming, "conforming",
               options)

    # The conforming pipe's own error (24 around: 0.3 % with the
    # cotangent, 3.0 % with the fits, whose 3-rings span 90 degrees of
    # the pipe here; 2 % is met at level 1 by all, test_finer_level)
    inner = interior(mesh)
    error = np.abs(t["H"][inner] / H_EXACT - 1)
    own = np.abs(c["H"][interior(conforming)] / H_EXACT - 1)
    assert error.max() <= own.max() + CONFORMING_ATOL, (estimator,
                                                         error.max())
    if estimator in ("SGAC", "voronoi"):
        assert error.max() < H_RTOL, (estimator, error.max())

    for q in ("H", "K", "k1", "k2", "totalCurvature"):
        assert np.abs(t[q][:hanging] - c[q]).max() < CONFORMING_ATOL, q

    ends = chord_ends(mesh, hanging, top)
    for q in ("H", "K"):
        assert abs(t[q][hanging] - t[q][ends].mean()) < 1e-12, q

    counts = flag_counts(out)
    assert counts.get("hangingNode") == 2, out
    assert counts.get("degenerate", 0) == 0, out


@pytest.mark.parametrize("estimator", ["fitted", "blended"])
def test_snapped_pipe_unchanged(surface_curvature, tmp_path, estimator):
    """A snapped hanging node lies on the cylinder, not on a chord: it is a
    genuine vertex (no hangingNode flag) and fitted and blended keep every
    interior point within 2 % of -1/2 at level 1, as before (at level 0
    the fits' 3-rings give 3.05 % everywhere, on the conforming pipe too)."""
    mesh, _, _, _ = pipes(level=1, snap=True)
    out, t = run(surface_curvature, tmp_path, mesh, "snapped",
                 ESTIMATORS[estimator])
    error = np.abs(t["H"][interior(mesh)] / H_EXACT - 1)
    assert error.max() < H_RTOL, error.max()
    assert flag_counts(out)["hangingNode"] == 0, out


@pytest.mark.parametrize("estimator", sorted(ESTIMATORS))
def test_finer_level(surface_curvature, tmp_path, estimator):
    """Level 1 (48 around): every interior point within 2 % of -1/2 with
    every estimator (before: 100 % at the node, whatever the level)."""
    mesh, _, _, _ = pipes(level=1)
    out, t = run(surface_curvature, tmp_path, mesh, "tjunction1",
                 ESTIMATORS[estimator])
    error = np.abs(t["H"][interior(mesh)] / H_EXACT - 1)
    assert error.max() < H_RTOL, error.max()
    assert flag_counts(out).get("hangingNode") == 2, out


#: dC/dx against central differences: the tolerance and step of
#: tests/test_sensitivities.py (1e-6 of max |dC/dx|, h = 1e-6)
FD_RTOL = 1e-6
STEP = 1e-6


def jittered_pipe(amount=0.02, seed=7):
    """The T-junction pipe with its points moved by 2 % of an edge (fixed
    seed), as tests/test_sensitivities.py's meshes, so that no triangle
    has a right angle (where SGAC switches branch and central differences
    straddle them), and the two nodes put back on their chords, at
    t = 0.4 and 0.45 (not the midpoints, so that t's part is general)."""
    mesh, _, hanging, top = pipes()
    rng = np.random.default_rng(seed)
    h = 2 * np.pi / 24
    P = mesh.points + amount * h * rng.uniform(-1, 1, mesh.points.shape)
    a, b = chord_ends(mesh, hanging, top)
    P[hanging] = P[a] + 0.4 * (P[b] - P[a])
    fine = [f for f in mesh.faces if hanging in f and top in f]
    d, c = [p for f in fine for p in f if p not in (hanging, top)
            and abs(mesh.points[p, 2] - mesh.points[top, 2]) < 1e-12]
    P[top] = P[d] + 0.45 * (P[c] - P[d])
    return surfaces.Mesh(P, mesh.faces), hanging, top


@pytest.mark.parametrize("estimator", ["voronoi", "SGAC", "fitted"])
def test_gradient_on_the_tjunction(surface_curvature, tmp_path, estimator):
    """dC/dx of the default aggregate on the T-junction pipe against
    central differences of the printed value.  surfaceCurvature finds the
    hanging nodes again at every run (a run in an OpenFOAM case keeps them
    while the points move), so the steps keep them collinear: the nodes
    and their chord ends are moved along their chords (which checks the
    chord parameter's derivative and the interpolation's adjoint), the
    other points of the nodes' faces and two far points in every
    direction."""
    mesh, hanging, top = jittered_pipe()
    P = mesh.points
    options = ESTIMATORS[estimator]
    path = os.path.join(str(tmp_path), "surface.obj")
    mesh.write_obj(path, precision=17)
    code, out, table = surface_curvature(path, *options, "-sensitivities")
    assert code == 0, out
    assert flag_counts(out).get("hangingNode") == 2, out
    gradient = np.stack([table["dCdx"], table["dCdy"], table["dCdz"]],
                        axis=1)
    scale = np.abs(gradient).max()
    assert scale > 0

    fine = [f for f in mesh.faces if hanging in f and top in f]
    ends = chord_ends(mesh, hanging, top)
    top_ends = [p for f in fine for p in f if p not in (hanging, top)
                and abs(pipes()[0].points[p, 2] - pipes()[0].points[top, 2])
                < 1e-12]
    chord = P[ends[1]] - P[ends[0]]
    chord /= np.linalg.norm(chord)
    top_chord = P[top_ends[1]] - P[top_ends[0]]
    top_chord /= np.linalg.norm(top_chord)

    moves = [(hanging, chord), (ends[0], chord), (ends[1], chord),
             (top, top_chord), (top_ends[0], top_chord)]
    for p in (0, 5):
        for c in range(3):
            moves.append((p, np.eye(3)[c]))

    worst = 0.0
    for p, direction in moves:
        values = []
        for sign in (1, -1):
            points = np.array(P, dtype=float)
            points[p] += sign * STEP * direction
            surfaces.Mesh(points, mesh.faces).write_obj(path, precision=17)
            code, out, _ = surface_curvature(path, *options, csv=False)
            assert code == 0, out
            assert flag_counts(out).get("hangingNode") == 2, out
            values.append(float(
                [l for l in out.splitlines()
                 if l.startswith("Constraint value")][0].split(":")[-1]))
        fd = (values[0] - values[1]) / (2 * STEP)
        worst = max(worst, abs(fd - gradient[p] @ direction) / scale)
    assert worst < FD_RTOL, worst


def l_shaped_wall(partial=True):
    """A flat 4 x 4 wall (units of the fine cell) of 2 x 2 coarse quads with
    the upper-left one refined into four fine quads, every one of its four
    edges' midpoints a collinear hanging node of a coarse neighbour but the
    bottom one (moved by 0.1 into its cell when partial, so that it is no
    T-junction): the fine faces at the other three nodes can merge only
    pairwise into rectangles; three of them make an L (a reflex corner at
    the refined quad's centre)."""
    cells = [(2, 2, 2), (0, 0, 2), (2, 0, 2)]
    cells += [(x, y, 1) for x in (0, 1) for y in (2, 3)]
    cells += [(x, y, 2) for x in (-2, 0, 2) for y in (4,)]
    cells += [(-2, y, 2) for y in (0, 2)]
    P, faces, index = quadtree_wall(cells)
    if partial:
        P[index[(1, 2)], 1] += 0.1
    return surfaces.Mesh(P, faces), index


@pytest.mark.parametrize("polygons", ["validFans", "centroid",
                                      "centroidQuads"])
def test_partial_refinement_is_not_merged(surface_curvature, tmp_path,
                                          polygons):
    """Fine faces are merged only into a convex polygon (hangingNodes:
    reflexTolerance): of the three T-junctions of a partly refined quad
    two are taken (two rectangles of two fine faces each) and one left a
    regular point, rather than merging three fine faces into an L, which
    the centroid treatment folds (its point average on the reflex corner:
    K = 6.4 and 6 points degenerate on the flat wall when it was merged).
    The flat wall stays flat to round-off under every treatment but the fan
    average (which makes zero-area triangles at the node left regular, as
    at any collinear point)."""
    mesh, index = l_shaped_wall()
    out, t = run(surface_curvature, tmp_path, mesh, "lwall",
                 ["-polygons", polygons])
    counts = flag_counts(out)
    assert counts["hangingNode"] == 2, out
    assert counts["degenerate"] == 0, out
    inner = (t["flags"].astype(int) & 1) == 0
    assert inner.sum() >= 9
    assert np.abs(t["H"][inner]).max() < 1e-12
    assert np.abs(t["K"][inner]).max() < 1e-12
    # Nothing moved: the bottom node is one too, all four faces would merge
    # around the centre, which stays a vertex: each pair merges, the
    # third node is left
    mesh, _ = l_shaped_wall(partial=False)
    out, t = run(surface_curvature, tmp_path, mesh, "lwall_full",
                 ["-polygons", polygons])
    assert flag_counts(out)["hangingNode"] == 2, out
    inner = (t["flags"].astype(int) & 1) == 0
    assert np.abs(t["K"][inner]).max() < 1e-12


def _top_row(mesh, fine_faces="both"):
    """The cells of the pipe's top row (the extruded case has one cell per
    face, in the faces' order): the two fine faces and the quads beside
    them, or with fine_faces="one" the row but the fine face at the
    pentagon's first chord end."""
    n_points = len(mesh.points)
    hanging, top = n_points - 2, n_points - 1
    row = []
    z_top = mesh.points[:, 2].max()
    for i, f in enumerate(mesh.faces):
        if np.isclose(mesh.points[f, 2].max(), z_top):
            row.append(i)
    if fine_faces == "one":
        fine = [i for i in row if hanging in mesh.faces[i]]
        row.remove(fine[0])
    return row


def _decomposed_run(case, env, decomposition, mesh, patch_options):
    """decomposePar as named, then patchCurvature -parallel on 2
    processors; its output."""
    import foamcase as pc
    from test_patchEdges import decompose_simple
    if decomposition == "simple":
        decompose_simple(case, env, (2, 1, 1))
    else:
        processor = np.zeros(len(mesh.faces), dtype=int)
        processor[_top_row(mesh, "one" if decomposition == "split fine"
                           else "both")] = 1
        pc.decompose_by_hand(case, processor, env)
    for proc in (0, 1):
        sizes = pc.read_boundary(os.path.join(case, f"processor{proc}"))
        assert sizes["originalPatch"][0] > 0, sizes
        # The fields into time 0 (without it, the utility writes constant)
        os.makedirs(os.path.join(case, f"processor{proc}", "0"),
                    exist_ok=True)
    _, out = pc.run(pc.mpirun(2) + ["patchCurvature", *patch_options,
                                    "-parallel"], case, env)
    return out


def _hanging_on(case, proc):
    """The number of points flagged hangingNode on a processor's part."""
    import foamcase as pc
    flags = pc.read_internal_field(os.path.join(
        case, f"processor{proc}", "0", "patchCurvature:pointFlags"))
    return int(np.sum(flags.astype(int) & (1 << 13) != 0))


@pytest.mark.parametrize("decomposition", ["simple", "chord on the cut"])
@pytest.mark.parametrize("options", [[], ["-estimator", "fitted"]],
                         ids=["default", "fitted"])
def test_parallel_equals_serial(tmp_path, env, options, decomposition):
    """patchCurvature on a one-layer case extruded from the collinear pipe
    (level 1), serial and mpirun -np 2, decomposed two ways: simple along
    x (the cut runs through x = 0, the T-junction's faces at x = 1 are all
    on one processor), and by hand with the top row on processor 1, so
    that the cut runs along the hanging node's chord: the pentagon on one
    processor, the two fine faces on the other, the node on both (before,
    it was left a regular point there, with a warning, and the values
    near it were not serial's).  The .dat row and the point fields
    (pointFlags included: hangingNode on the same points) agree to
    PARALLEL_RTOL (1e-10), relative to the curvature scale 1/R = 1 at
    least (K is 0 on the pipe: its values are round-off of 1e-15, which
    no relative comparison can hold)."""
    import shutil
    import foamcase as pc
    from test_patchEdges import POINT_FIELDS, point_fields
    mesh = meshes.t_junction_pipe(1, False)
    case = pc.extruded_case(tmp_path, "tjunction", mesh, env)
    patch_options = ["-patches", "(originalPatch)", *options]

    def agree(a, b, what):
        a, b = np.asarray(a, float), np.asarray(b, float)
        scale = max(np.max(np.abs(a)), np.max(np.abs(b)), 1.0)
        assert np.max(np.abs(a - b)) <= pc.PARALLEL_RTOL * scale, \
            (what, np.max(np.abs(a - b)))

    pc.run(["patchCurvature", *patch_options], case, env)
    serial_rows, names = pc.read_dat(pc.dat_file(case))
    serial = point_fields(case, names=POINT_FIELDS)
    counts = [c for c in names if "hangingNode" in c]
    assert counts and serial_rows[-1][counts[0]] == 2, (names, serial_rows)
    shutil.rmtree(os.path.join(case, "postProcessing"))
    for f in POINT_FIELDS:
        os.remove(os.path.join(case, "0", "patchCurvature:" + f))
    out = _decomposed_run(case, env, decomposition, mesh, patch_options)
    assert "collinear hanging node" not in out, out
    if decomposition == "chord on the cut":
        # The node on both processors, 'top' on the fine faces' one
        assert [_hanging_on(case, proc) for proc in (0, 1)] == [1, 2]
    rows, parallel_names = pc.read_dat(pc.dat_file(case))
    assert parallel_names == names
    for column in names[1:]:
        agree(serial_rows[-1][column], rows[-1][column], column)
    pc.run(["reconstructPar", "-withZero"], case, env)
    parallel = point_fields(case, names=POINT_FIELDS)
    for f in POINT_FIELDS:
        agree(serial[f], parallel[f], f)
    flags = serial["pointFlags"].astype(int)
    assert np.sum(flags & (1 << 13) != 0) == 2


def test_parallel_fine_faces_on_two_processors(tmp_path, env):
    """The pipe decomposed so that the cut runs between the two fine
    faces (one of them with the pentagon): their union, the conforming
    face, would span two processors, so the node is left a regular point
    on both (flagged on neither, counted once in the warning, which names
    the cause), and 'top', which only that union makes collinear, is not
    found; the run goes on to a finite constraint value."""
    import foamcase as pc
    mesh = meshes.t_junction_pipe(1, False)
    case = pc.extruded_case(tmp_path, "tjunction", mesh, env)
    out = _decomposed_run(case, env, "split fine", mesh,
                          ["-patches", "(originalPatch)"])
    assert ("1 collinear hanging node(s) left regular points of their"
            " faces: their fine faces lie on more than one processor") \
        in out, out
    assert [_hanging_on(case, proc) for proc in (0, 1)] == [0, 0]
    rows, names = pc.read_dat(pc.dat_file(case))
    assert np.isfinite(rows[-1]["constraint"]), rows
    assert rows[-1]["n(hangingNode)"] == 0, rows


#: Part of windAroundBuildings' walls at a roof corner (tests/meshes/
#: README.md): 3 collinear hanging nodes treated, 5 that do not merge
ROOF_CORNER = os.path.join(TESTS_DIR, "meshes", "roof_corner_tjunctions.obj")

#: Its faces (from 0) on processor 1: the fine faces of two treated nodes
ROOF_CORNER_FINE_FACES = [1, 2, 3, 14]


def test_parallel_refusal_does_not_spoil_a_node(tmp_path, env):
    """The roof corner decomposed with the fine faces of two nodes on
    processor 1 and their coarse faces on processor 0.  Point 42 of the
    file lies on the chord of one of those fine faces, and its own fine
    faces, on processor 0, do not merge: processor 1, which cannot see
    that, drops it from the fine face in the same round as processor 0
    refuses it, and the fine face, left a triangle, then failed the node
    of point 16 too (left a regular point, 2 nodes against serial's 3).
    The points whose fine faces do not merge are now left alone first,
    the search made again, and the parallel run has serial's 3 nodes and
    its constraint value to PARALLEL_RTOL.  (The counts of the points
    left alone, in the warnings, may differ: which collinear points a
    search meets before they stop being collinear depends on the faces
    each processor has.)"""
    import foamcase as pc
    mesh = surfaces.read_obj(ROOF_CORNER)
    case = pc.extruded_case(tmp_path, "roofCorner", mesh, env)
    options = ["-patches", "(originalPatch)"]

    def counts(out):
        value = float(re.search(r"constraint value = (\S+)", out).group(1))
        nodes = re.search(r"out: hangingNode (\d+)\)", out)
        left = sum(int(n) for n in re.findall(
            r"(\d+) collinear hanging node\(s\) left regular", out))
        return value, int(nodes.group(1)) if nodes else 0, left

    _, out = pc.run(["patchCurvature", *options], case, env)
    serial = counts(out)
    assert serial[1] == 3 and serial[2] > 0, out
    processor = np.zeros(len(mesh.faces), dtype=int)
    processor[ROOF_CORNER_FINE_FACES] = 1
    pc.decompose_by_hand(case, processor, env)
    _, out = pc.run(pc.mpirun(2) + ["patchCurvature", *options,
                                    "-parallel"], case, env)
    parallel = counts(out)
    assert parallel[1] == serial[1], out
    assert abs(parallel[0] - serial[0]) <= pc.PARALLEL_RTOL * serial[0], \
        (serial, parallel)


#: Another roof corner of windAroundBuildings, where two candidate nodes
#: compete for a fine face (tests/meshes/README.md)
ROOF_CORNER_COMPETING = os.path.join(TESTS_DIR, "meshes",
                                     "roof_corner_competing.obj")


@pytest.mark.parametrize("options", [[], ["-estimator", "cotangent"]],
                         ids=["default", "cotangent"])
def test_the_faces_order_does_not_decide(surface_curvature, tmp_path,
                                         options):
    """The competing roof corner with its faces as cut out, in reverse
    and shuffled: the same hanging nodes (flag hangingNode on the same
    points) and the same constraint value to round-off (1e-12 relative:
    the same faces summed in another order).  Before, the search took
    the candidates in the faces' order, and the file as cut out gave 2
    nodes and constraint 0.2353, the others 3 nodes and 0.2304 (the
    numbering of a mesh, renumberMesh's or a decomposition's, decided
    which T-junction is one)."""
    mesh = surfaces.read_obj(ROOF_CORNER_COMPETING)
    order = np.arange(len(mesh.faces))
    orders = {"asCut": order, "reversed": order[::-1],
              "shuffled": np.random.default_rng(0).permutation(order)}
    results = {}
    for name, o in orders.items():
        permuted = surfaces.Mesh(mesh.points, [mesh.faces[i] for i in o])
        out, table = run(surface_curvature, tmp_path, permuted, name,
                         options)
        value = float(re.search(r"Constraint value[^:]*:\s*(\S+)",
                                out).group(1))
        hanging = (table["flags"].astype(int) & (1 << 13)) != 0
        results[name] = (value, hanging)
    value, hanging = results["asCut"]
    assert hanging.sum() == 3
    for name, (v, h) in results.items():
        assert np.array_equal(h, hanging), name
        assert abs(v - value) <= 1e-12 * abs(value), (name, v, value)


def test_hanging_nodes_named_in_the_warnings(tmp_path, env):
    """A flat 8 x 8 wall of coarse cells with every other one refined 2 x
    2 (a checkerboard: hanging nodes on most coarse edges), extruded, by
    the function object in serial: the exclusion warning names the
    hangingNode count as the cause (it printed "(flagged points: )" when
    hanging nodes were the only one), and the warning about nodes left
    regular gives their cause, which in serial is never a processor
    boundary."""
    import foamcase as pc
    from test_polygons import quadtree_wall
    cells = []
    for i in range(4):
        for j in range(4):
            if (i + j) % 2:
                cells += [(2 * i + a, 2 * j + b, 1)
                          for a in (0, 1) for b in (0, 1)]
            else:
                cells.append((2 * i, 2 * j, 2))
    corners, faces, _ = quadtree_wall(cells)
    points = 0.1 * np.asarray(corners, dtype=float)
    case = pc.extruded_case(tmp_path, "checkerboard",
                            surfaces.Mesh(points, faces), env)
    _, out = pc.run(["patchCurvature", "-patches", "(originalPatch)"], case,
                    env)
    rows, _ = pc.read_dat(pc.dat_file(case))
    nodes = int(rows[-1]["n(hangingNode)"])
    assert nodes > 0.1 * (nodes + rows[-1]["nIncludedPoints"])
    assert f"(flagged points: hangingNode {nodes})" in out, out
    assert "processor boundary" not in out
    assert "do not merge into one convex polygon" in out


#: Two planes meeting at a right angle, cells refined twice next to the
#: crease (tests/meshes/README.md)
REFINED_CREASE = os.path.join(TESTS_DIR, "meshes", "refined_crease.obj")


@pytest.mark.parametrize("options", [["-scheme", "SGAC"],
                                     ["-scheme", "voronoi"], []],
                         ids=["SGAC", "voronoi", "default"])
def test_hanging_nodes_excluded_with_their_chord_ends(surface_curvature,
                                                      options):
    """A hanging node's value is its chord ends': where an end is a
    crease's point, left out by excludeFeatures, the node is left out too
    (it carries the end's feature flag), and with it the crease's value.
    Every point off the crease lies in a plane, so with the creases out
    the constraint is 0 to round-off; before, nodes one chord from the crease
    carried up to half its total curvature into their faces (597 at a
    node; constraint 67.7 with SGAC, 69.2 with voronoi and the
    default)."""
    code, out, table = surface_curvature(REFINED_CREASE, *options,
                                         "-excludeFeatures")
    assert code == 0, out
    # (the fits' round-off on the planes: 2e-74)
    assert float(re.search(r"Constraint value[^:]*:\s*(\S+)", out)
                 .group(1)) < 1e-20
    flags = table["flags"].astype(int)
    hanging = flags & (1 << 13) != 0
    feature = flags & (1 << 11) != 0
    curved = table["totalCurvature"] > 1e-9
    assert np.any(hanging & curved)
    assert np.all(feature[hanging & curved])
