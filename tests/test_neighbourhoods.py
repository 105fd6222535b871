# SPDX-License-Identifier: GPL-3.0-or-later
"""k-ring neighbourhoods (src/curvature/patch/surfaceNeighbourhoods).

tests/unit/Test-surfaceNeighbourhoods builds the neighbourhoods of k rings
of a surface file or of a case's patches (serial or mpirun -np N), checks
them (every point first in its own list, ring by ring; one exchange for
the positions, two for their adjoint; the adjoint the transpose of the
positions' map, relative 1e-11; central differences of a quadratic
function of the 2-rings, 1e-6 of the largest derivative; no whole-mesh
addressing) and writes every point's rings, which are compared here:

- with a breadth-first search over the faces in Python (surface files:
  closed triangles, closed quads, polygons on an open wall, an open
  triangulated saddle), k = 1 .. 4;
- serial with mpirun -np 2 and -np 3, simple and hierarchical
  decompositions that cut through the rings (each parallel run has halo
  entries), and with a processor that has no face of the patch;
- a half sphere on a symmetryPlane (mirrored rings) with the whole sphere
  (mirrorMesh), serial and -np 2;
- a floor cut by a translational cyclic pair with the uncut floor, and a
  quarter cylinder between a rotational cyclic pair (2D and 3D) with the
  whole cylinder, serial and -np 2.

Rings are compared as sets of positions, point by point and ring by ring:
each position of one list must be within 1e-9 of one of the other's, one
to one.  Copies (serial, halo) are the same coordinates; mapped entries
(a cyclic's transform, a mirror image) carry round-off of order 1e-15,
and the two meshes compared (cut and uncut, half and mirrored) agree to
that of their generators (blockMesh's polyLine interpolation,
mirrorMesh): 1e-9 is far above those and far below any edge (1e-2).
"""

import glob
import os
import re
import sys

import numpy as np
import pytest

TESTS_DIR = os.path.dirname(os.path.abspath(__file__))
if TESTS_DIR not in sys.path:
    sys.path.insert(0, TESTS_DIR)

import surfaces  # noqa: E402
from foamcase import (  # noqa: E402
    decompose_by_hand, extruded_case, make_case, mpirun, read_boundary,
    read_label_list, run, write_dict)
from test_patchEdges import (  # noqa: E402
    annulus_blockMeshDict, blockMesh_case, bumped_channel_blockMeshDict,
    half_sphere_case, whole_sphere_case)
from test_polygons import flat_polygon_wall  # noqa: E402

PROGRAM = "Test-surfaceNeighbourhoods"

#: The checks every run makes (Test-surfaceNeighbourhoods.C)
CHECKS = ("the positions take one exchange",
          "every point's first entry is the point itself",
          "the entries come ring by ring",
          "the adjoint takes two exchanges",
          "<y(x + d) - y(x), g> = <d, positionsAdjoint(g)>",
          "central differences of the squared ring distances")
#: and on patches
PATCH_CHECKS = CHECKS + ("no whole-mesh edge addressing",)

LINE = re.compile(r"^(PASS|FAIL) (.*?)(?::|$)")

#: Positions that are the same point (see the docstring)
ATOL = 1e-9

RINGS = 4


# ----------------------------------------------------------------------------
# Running and reading
# ----------------------------------------------------------------------------

def read_rings(path):
    """The points of a file written by -write: dicts with 'counted',
    'x' (the point), 'rings' (ring -> array of positions), 'kinds' (one
    letter per entry: L local, H halo, T transformed, M mirrored)."""
    points = []
    with open(path) as f:
        for line in f:
            words = line.split()
            if words[0] == "point":
                points.append({"counted": int(words[1]),
                               "x": np.array([float(w) for w in words[2:5]]),
                               "rings": {}, "kinds": ""})
            else:
                ring = int(words[1])
                points[-1]["rings"].setdefault(ring, []).append(
                    [float(w) for w in words[2:5]])
                points[-1]["kinds"] += words[5]
    for p in points:
        p["rings"] = {r: np.array(v) for r, v in p["rings"].items()}
    return points


def run_rings(cwd, env, k=RINGS, surface=None, patch=None, n=1):
    """Run the program; assert that it ran every check and passed; return
    (checks, points).  Points of a parallel run come from every
    processor."""
    args = [PROGRAM, "-rings", str(k), "-write", "rings.txt"]
    if surface:
        args += ["-surface", surface]
    if patch:
        args += ["-patches", f"({patch})"]
    for old in glob.glob(os.path.join(cwd, "rings.txt*")):
        os.remove(old)
    if n > 1:
        code, out = run(mpirun(n) + args + ["-parallel"], cwd, env,
                        check=False)
        files = sorted(glob.glob(os.path.join(cwd, "rings.txt.[0-9]*")))
        assert len(files) == n, out[-2000:]
    else:
        code, out = run(args, cwd, env, check=False)
        files = [os.path.join(cwd, "rings.txt")]
    checks = {}
    for line in out.splitlines():
        m = LINE.match(line)
        if m:
            checks[m.group(2)] = (m.group(1) == "PASS", line)
    expected = CHECKS if surface else PATCH_CHECKS
    assert sorted(checks) == sorted(expected), out[-3000:]
    failed = [line for ok, line in checks.values() if not ok]
    assert not failed and code == 0, "\n".join(failed) + out[-2000:]
    points = []
    for path in files:
        points += read_rings(path)
    return checks, points


def same_positions(a, b, atol=ATOL):
    """True if the positions a and b are the same set (one to one, to
    atol)."""
    a = np.asarray(a).reshape(-1, 3)
    b = np.asarray(b).reshape(-1, 3)
    if a.shape != b.shape:
        return False
    if a.size == 0:
        return True
    distance = np.linalg.norm(a[:, None, :] - b[None, :, :], axis=2)
    nearest = distance.argmin(axis=1)
    return (distance.min(axis=1).max() <= atol
            and len(set(nearest.tolist())) == len(a))


def key(x):
    return tuple(np.round(x, 7))


def assert_same_rings(points, reference, k=RINGS, shift=None):
    """Every point of points has, ring by ring, the positions of the point
    of reference at its position (plus shift(x), the positions shifted
    back)."""
    by_position = {key(p["x"]): p for p in reference}
    assert len(by_position) == len(reference)
    wrong = []
    for p in points:
        s = np.zeros(3) if shift is None else shift(p["x"])
        q = by_position[key(p["x"] + s)]
        for ring in range(k + 1):
            mine = p["rings"].get(ring, np.zeros((0, 3)))
            theirs = q["rings"].get(ring, np.zeros((0, 3)))
            if not same_positions(mine + s if mine.size else mine, theirs):
                wrong.append((tuple(p["x"]), ring, len(mine), len(theirs)))
    assert not wrong, (len(wrong), wrong[:5])


def counted(points):
    return [p for p in points if p["counted"]]


def kinds(points):
    return "".join(p["kinds"] for p in points)


# ----------------------------------------------------------------------------
# Surface files against a breadth-first search over the faces
# ----------------------------------------------------------------------------

def reference_rings(mesh, k):
    """Rings 0 .. k of every point: ring l + 1 holds the points sharing a
    face with a point of ring l that are in no earlier ring."""
    neighbours = [set() for _ in mesh.points]
    for face in mesh.faces:
        for a in face:
            neighbours[a].update(b for b in face if b != a)
    result = []
    for v in range(len(mesh.points)):
        seen, front, rings = {v}, [v], [[v]]
        for _ in range(k):
            front = sorted({b for a in front for b in neighbours[a]} - seen)
            seen.update(front)
            rings.append(front)
        result.append(rings)
    return result


def shuffled_two_spheres():
    """Two icospheres apart, their points numbered at random: a numbering
    with no locality, so the rings are walked breadth-first over the edges
    (each connected part from its lowest point) and stored back in the
    points' order (surfaceNeighbourhoods::walkRings)."""
    one = surfaces.icosphere(2)
    n = len(one.points)
    points = np.vstack([one.points, one.points + [3.0, 0.0, 0.0]])
    faces = [list(f) for f in one.faces] + [[a + n for a in f]
                                             for f in one.faces]
    new = np.random.default_rng(7).permutation(2 * n)
    shuffled = np.empty_like(points)
    shuffled[new] = points
    return surfaces.Mesh(shuffled, [[int(new[a]) for a in f] for f in faces])


SURFACES = {
    "sphere": lambda: surfaces.icosphere(2),               # closed triangles
    "twoSpheres": shuffled_two_spheres,                    # two parts
    "torusQuads": lambda: surfaces.torus_quads(12, 8),     # closed quads
    "polygonWall": flat_polygon_wall,                      # 5-, 6-gons, open
    "saddle": lambda: surfaces.saddle(6),                  # open triangles
}


@pytest.mark.parametrize("k", [1, 2, 3, 4])
@pytest.mark.parametrize("name", sorted(SURFACES))
def test_rings_match_breadth_first_search(tmp_path, env, name, k):
    """The rings of every point of a surface file are those of a
    breadth-first search over its faces (ATOL: both are the file's
    coordinates)."""
    mesh = SURFACES[name]()
    path = os.path.join(str(tmp_path), name + ".obj")
    mesh.write_obj(path)
    _, points = run_rings(str(tmp_path), env, k, surface=path)
    assert len(points) == len(mesh.points)
    reference = reference_rings(mesh, k)
    for v, p in enumerate(points):
        assert np.array_equal(p["x"], mesh.points[v])
        assert sorted(p["rings"]) == [r for r in range(k + 1)
                                      if reference[v][r]]
        for ring in range(k + 1):
            assert same_positions(p["rings"].get(ring, np.zeros((0, 3))),
                                  mesh.points[reference[v][ring]]), (v, ring)
    if name in ("polygonWall", "saddle"):
        assert any(len(p["rings"][1]) < 6 for p in points)  # open edges


# ----------------------------------------------------------------------------
# Serial = parallel
# ----------------------------------------------------------------------------

def decompose_with(case, env, method, n):
    """decomposePar by the simple or hierarchical method into n[0] n[1]
    n[2] pieces."""
    write_dict(os.path.join(case, "system", "decomposeParDict"),
               "decomposeParDict", f"""
numberOfSubdomains {int(np.prod(n))};
method          {method};
{method}Coeffs {{ n ({n[0]} {n[1]} {n[2]}); delta 0.001; order xyz; }}
""")
    run(["decomposePar", "-force"], case, env)


@pytest.fixture(scope="module", params=["torusQuads", "saddle", "polygonWall"])
def serial_case(request, tmp_path_factory, env):
    """An extruded case of the surface and its serial rings (4 rings)."""
    root = tmp_path_factory.mktemp(request.param)
    case = extruded_case(root, request.param, SURFACES[request.param](), env)
    _, points = run_rings(case, env, patch="originalPatch")
    return case, points


@pytest.mark.parametrize("method, n", [
    ("simple", (2, 1, 1)),
    ("simple", (3, 1, 1)),
    ("hierarchical", (1, 3, 1)),
])
def test_serial_equals_parallel(serial_case, env, method, n, request):
    """mpirun -np 2 and -np 3 give every point (each once: its counting
    copy) the serial rings; the cuts go through the rings (halo
    entries).

    The polygon wall has collinear hanging nodes, which the rings skip
    (they are built on the conforming faces); the cut of simple (3 1 1)
    runs along the chord of one of them (its fine faces on one processor:
    treated there as in serial).  Known limitation: the cut of
    hierarchical (1 3 1) runs between the fine faces of one, whose
    conforming face would then span two processors; it is left a regular
    point in parallel (warned of), so the rings near it differ from the
    serial ones.  Strict xfail: it fails as soon as such nodes are
    treated, and the mark must go."""
    if (request.node.callspec.id.startswith("polygonWall")
            and (method, n) == ("hierarchical", (1, 3, 1))):
        request.applymarker(pytest.mark.xfail(
            strict=True, reason="T-junction whose fine faces are on two "
            "processors: a regular point in parallel, skipped in serial"))
    case, serial = serial_case
    decompose_with(case, env, method, n)
    _, parallel = run_rings(case, env, patch="originalPatch",
                            n=int(np.prod(n)))
    assert len(counted(parallel)) == len(serial)
    assert "H" in kinds(parallel)
    assert_same_rings(counted(parallel), serial)


def test_processor_without_faces(tmp_path, env):
    """A processor that holds no face of the patch (the outer layer of a
    two-layer extrusion, decomposed by hand) takes part in every exchange
    with nothing: the other one has the serial rings."""
    case = make_case(tmp_path, "torus", surfaces.torus_quads(12, 8),
                     layers=2)
    run(["extrudeMesh"], case, env)
    _, serial = run_rings(case, env, patch="originalPatch")
    owner = read_label_list(os.path.join(case, "constant", "polyMesh",
                                         "owner"))
    nFaces, start = read_boundary(case)["originalPatch"]
    decomposition = np.ones(owner.max() + 1, dtype=int)
    decomposition[owner[start:start + nFaces]] = 0
    decompose_by_hand(case, decomposition, env)
    _, parallel = run_rings(case, env, patch="originalPatch", n=2)
    assert len(parallel) == len(serial)
    assert_same_rings(counted(parallel), serial)


# ----------------------------------------------------------------------------
# Symmetry planes and cyclics
# ----------------------------------------------------------------------------

@pytest.fixture(scope="module")
def half_and_whole_sphere(tmp_path_factory, env):
    """The half sphere of test_patchEdges on a symmetryPlane and the whole
    sphere mirrorMesh makes of it, with the whole one's rings."""
    root = tmp_path_factory.mktemp("sphere")
    half = half_sphere_case(root, env)
    whole = whole_sphere_case(half, root, env, "whole")
    _, whole_points = run_rings(whole, env, patch="originalPatch")
    return half, whole_points


@pytest.mark.parametrize("n", [1, 2])
def test_half_sphere_mirrored_rings(half_and_whole_sphere, env, n):
    """Every point of the half sphere (on the plane or near it) has the
    4-rings of the whole sphere: the images across the plane complete
    them (mirrored entries present); serial and mpirun -np 2 cut across
    the plane."""
    half, whole = half_and_whole_sphere
    if n > 1:
        decompose_with(half, env, "simple", (2, 1, 1))
    _, points = run_rings(half, env, patch="originalPatch", n=n)
    assert "M" in kinds(points)
    assert len(counted(points)) == 12 // 2 * 24 + 1
    assert_same_rings(points, whole)


@pytest.fixture(scope="module")
def cyclic_floor(tmp_path_factory, env):
    """The floor of test_patchEdges cut by a translational cyclic pair at
    x = 0 and 1 (12 faces a period along x), and the rings of the same
    floor two periods long, uncut."""
    root = tmp_path_factory.mktemp("floor")
    cut = blockMesh_case(root, "cyclic",
                         bumped_channel_blockMeshDict(1, True), env)
    uncut = blockMesh_case(root, "uncut",
                           bumped_channel_blockMeshDict(2, False), env)
    _, uncut_points = run_rings(uncut, env, patch="floor")
    return cut, uncut_points


def period_shift(x):
    """Where a point of the cut floor lies on the uncut one with its
    4-rings (a third of a period) inside: x + 1 for x <= 2/3, else x."""
    return np.array([1.0 if x[0] <= 2 / 3 + 1e-9 else 0.0, 0.0, 0.0])


@pytest.mark.parametrize("n", [1, 2])
def test_cyclic_floor_rings(cyclic_floor, env, n):
    """Every point of the cut floor, both copies of those on the cyclic
    pair included, has the rings of the uncut floor at its place: across
    the pair the other side, translated into this side's frame
    (transformed entries present); serial and mpirun -np 2 (the pair's
    sides on different processors)."""
    cut, uncut = cyclic_floor
    if n > 1:
        decompose_with(cut, env, "simple", (2, 1, 1))
    _, points = run_rings(cut, env, patch="floor", n=n)
    assert "T" in kinds(points)
    assert len(counted(points)) == 12 * 9
    assert_same_rings(points, uncut, shift=period_shift)


@pytest.mark.parametrize("n_depth, front_back", [(1, "empty"), (6, "patch")])
@pytest.mark.parametrize("n", [1, 2])
def test_rotational_cyclic_rings(tmp_path, env, n_depth, front_back, n):
    """A quarter cylinder (R = 0.5, 8 faces along the arc) between a
    rotational cyclic pair, in 2D (one cell deep, empty front and back)
    and in 3D (6 cells deep, open ends): every point has the 4-rings of
    the whole cylinder at its place, the other end rotated into this
    end's frame; serial and mpirun -np 2."""
    quarter = blockMesh_case(
        tmp_path, "quarter",
        annulus_blockMeshDict(0.5, 2.0, 8, 3, 0.6, front_back, 1,
                              n_blocks=1, n_depth=n_depth), env)
    whole = blockMesh_case(
        tmp_path, "whole",
        annulus_blockMeshDict(0.5, 2.0, 8, 3, 0.6, front_back, 1,
                              n_blocks=4, n_depth=n_depth), env)
    _, reference = run_rings(whole, env, patch="cylinder")
    if n > 1:
        decompose_with(quarter, env, "simple", (2, 1, 1))
    _, points = run_rings(quarter, env, patch="cylinder", n=n)
    assert "T" in kinds(points)
    assert len(counted(points)) == 8 * (n_depth + 1)
    assert_same_rings(points, reference)


# ----------------------------------------------------------------------------
# The adjoint and the exchange counts, serial and parallel
# ----------------------------------------------------------------------------

@pytest.mark.parametrize("n", [1, 2])
def test_positions_adjoint_and_exchanges(tmp_path, env, n):
    """On the extruded saddle: <y(x + d) - y(x), g> = <d, reverse(g)>
    (1e-11) and central differences of the sum of squared 2-ring
    distances (1e-6 of the largest derivative); the positions of an
    evaluation take one exchange and their adjoint two (halo, then the
    copies' sum), in serial (where no data moves) and mpirun -np 2."""
    case = extruded_case(tmp_path, "saddle", surfaces.saddle(8), env)
    if n > 1:
        decompose_with(case, env, "simple", (2, 1, 1))
    checks, points = run_rings(case, env, patch="originalPatch", n=n)
    for name in ("<y(x + d) - y(x), g> = <d, positionsAdjoint(g)>",
                 "central differences of the squared ring distances",
                 "the positions take one exchange",
                 "the adjoint takes two exchanges"):
        assert checks[name][0], checks[name][1]
    assert ("H" in kinds(points)) == (n > 1)
