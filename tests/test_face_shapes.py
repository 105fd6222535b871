# SPDX-License-Identifier: GPL-3.0-or-later
"""The mesh-quality diagnostics: the point flags
obtuse and stretched (faceShape::countAtPoints) and the quantity
pointValence.

A point is obtuse where a corner of one of its faces is 40 degrees wider
than the corner of the regular polygon of as many corners (100 degrees in a
triangle, 130 in a quad; at most 175), stretched where one of its faces has a longest edge more than 4
times its shortest; its valence is its number of neighbours along the
edges.  The reference below computes the same from the surface file with
angles (arccos) and lengths (sqrt), where the kernel compares squares: the
two agree exactly away from the thresholds, and no face of these meshes is
within 1e-6 of one.  Each mesh is chosen so that the flag it tests is set
at some points and not at others (the test fails on a flag that is
always, or never, set): the saddle of eq. 5.1 on a square grid (its
triangles' 116.6 degree corners), a 16 x 10 torus of triangles (101.25
degrees), a stretched 9 x 36 torus (edge ratios 8-12 at every point, and
obtuse corners at some), a saddle of quads sheared in a zigzag that grows
across it (corners from 90 to 144 degrees: obtuse only past 130, where a
triangle's 100 would flag nearly every point), and an icosphere (neither).  In parallel each processor counts its own faces and
the counts travel with the ring sums, so a point on the processor boundary
is flagged as in serial: mpirun -np 2 gives the serial flags and valences.
"""

import os

import numpy as np
import pytest

import surfaces

OBTUSE_EXCESS_DEG = 40.0
MAX_OBTUSE_DEG = 175.0
STRETCHED_RATIO = 4.0
from conftest import FACE_SHAPE_FLAGS, flagged_counts

# Bits of curvatureFlags
OBTUSE = 1 << 14
STRETCHED = 1 << 15
assert OBTUSE | STRETCHED == FACE_SHAPE_FLAGS
# Margin of a face's shape from a threshold within which the reference
# does not judge (none of these meshes has such a face)
MARGIN = 1e-6

def sheared_quad_saddle(n=13, most=0.7):
    """The quad saddle with its points shifted along y in a zigzag along x
    (up and down by turns) whose amplitude grows from 0 to `most`
    spacings across y."""
    mesh = surfaces.saddle(n, triangulate=False)
    spacing = 2.0 / (n - 1)
    points = mesh.points.copy()
    for i in range(n):
        for j in range(n):
            amplitude = most * spacing * j / (n - 1)
            points[i * n + j, 1] += amplitude * (-1) ** i
    points[:, 2] = 0.5 * points[:, 0] ** 2 - 0.5 * points[:, 1] ** 2
    return surfaces.Mesh(points, mesh.faces)


def obtuse_threshold(n_corners):
    """The corner [deg] above which a face of n corners is obtuse."""
    return min(180.0 * (n_corners - 2) / n_corners + OBTUSE_EXCESS_DEG,
               MAX_OBTUSE_DEG)


MESHES = {
    "shearedQuads": sheared_quad_saddle,
    "saddle": lambda: surfaces.saddle(21),
    "torus16x10": lambda: surfaces.torus_triangles(16, 10),
    "stretchedTorus": lambda: surfaces.torus_triangles(9, 36),
    "icosphere": lambda: surfaces.icosphere(3),
}

#: Which flags each mesh has at some of its points (the others: none)
EXPECTED = {
    "saddle": {OBTUSE},
    "shearedQuads": {OBTUSE},
    "torus16x10": {OBTUSE},
    "stretchedTorus": {OBTUSE, STRETCHED},
    "icosphere": set(),
}


def face_shapes(points, faces):
    """Per face: its widest corner [deg] and longest over shortest edge."""
    widest, ratio = [], []
    for f in faces:
        x = points[list(f)]
        out = np.roll(x, -1, axis=0) - x          # the edge out of a corner
        length = np.linalg.norm(out, axis=1)
        back = -np.roll(out, 1, axis=0)           # and back along the one in
        cosine = (np.sum(back * out, axis=1)
                  / (np.roll(length, 1) * length))
        widest.append(np.degrees(np.arccos(np.clip(cosine, -1, 1))).max())
        ratio.append(length.max() / length.min())
    return np.array(widest), np.array(ratio)


def reference_flags(mesh):
    points = np.asarray(mesh.points, dtype=float)
    widest, ratio = face_shapes(points, mesh.faces)
    threshold = np.array([obtuse_threshold(len(f)) for f in mesh.faces])
    assert np.abs(widest - threshold).min() > MARGIN
    assert np.abs(ratio - STRETCHED_RATIO).min() > MARGIN
    flags = np.zeros(len(points), dtype=int)
    for f, angle, limit, r in zip(mesh.faces, widest, threshold, ratio):
        for p in f:
            if angle > limit:
                flags[p] |= OBTUSE
            if r > STRETCHED_RATIO:
                flags[p] |= STRETCHED
    return flags


def reference_valence(mesh):
    neighbours = [set() for _ in range(len(mesh.points))]
    for f in mesh.faces:
        for a, b in zip(f, list(f[1:]) + [f[0]]):
            neighbours[a].add(b)
            neighbours[b].add(a)
    return np.array([len(n) for n in neighbours])


@pytest.mark.parametrize("name", sorted(MESHES))
def test_flags_and_valence_are_the_meshs(surface_curvature, tmp_path, name):
    mesh = MESHES[name]()
    path = str(tmp_path / (name + ".obj"))
    mesh.write_obj(path, precision=17)
    code, out, csv = surface_curvature(
        path, "-fields", "(pointFlags pointValence)")
    assert code == 0, out

    flags = csv["flags"].astype(int)
    expected = reference_flags(mesh)
    for bit in (OBTUSE, STRETCHED):
        got = (flags & bit) != 0
        want = (expected & bit) != 0
        assert np.array_equal(got, want), (bit, np.flatnonzero(got != want))
        # A flag this mesh has is set (obtuse: not at every point)
        assert want.any() == (bit in EXPECTED[name])
        if bit == OBTUSE:
            assert not want.all()

    assert np.array_equal(csv["valence"].astype(int),
                          reference_valence(mesh))

    # The summary counts them; they never keep a point out
    counts = flagged_counts(out)
    assert counts["obtuse"] == np.count_nonzero(expected & OBTUSE)
    assert counts["stretched"] == np.count_nonzero(expected & STRETCHED)


def test_serial_equals_parallel(tmp_path, env):
    """patchCurvature -fields (pointFlags pointValence) on a quad torus
    jittered by 0.08 (corners of 70-110 degrees at random), decomposed
    along x: the same obtuse points and valences in serial and mpirun -np
    2.  Some points on the cut x = 0 have obtuse faces on one side of it
    only, so a processor that judged its own faces alone would differ."""
    from foamcase import decompose, extruded_case, mpirun, read_points, run

    mesh = surfaces.torus_quads(16, 10)
    rng = np.random.default_rng(3)
    mesh = surfaces.Mesh(mesh.points + 0.08 * rng.standard_normal(
        mesh.points.shape), mesh.faces)
    points = np.asarray(mesh.points)
    widest, _ = face_shapes(points, mesh.faces)
    one_sided = 0
    for p in np.flatnonzero(np.abs(points[:, 0]) < 0.3):
        sides = {np.sign(points[list(f), 0].mean()) for f, angle
                 in zip(mesh.faces, widest) if p in f and angle > obtuse_threshold(len(f))}
        one_sided += len(sides) == 1
    assert one_sided > 0
    case = extruded_case(tmp_path, "torus", mesh, env)
    arguments = ["patchCurvature", "-patches", "(originalPatch)",
                 "-fields", "(pointFlags pointValence)"]
    run(arguments, case, env)
    n = len(read_points(case))
    names = ("pointFlags", "pointValence")
    fields = [os.path.join(case, "0", "patchCurvature:" + name)
              for name in names]

    def values(path):
        with open(path) as f:
            text = f.read()
        body = text[text.index("internalField"):]
        body = body[body.index("(", body.index("nonuniform")) + 1:]
        return np.array(body[:body.index(")")].split(),
                        dtype=float)[:n].astype(int)

    serial_flags, serial_valence = (values(f) for f in fields)
    # The fields hold every mesh point: the wall's 16 x 10 have neighbours
    wall = serial_valence > 0
    assert wall.sum() == 160 and np.all(serial_valence[wall] == 4)
    obtuse = (serial_flags & OBTUSE) != 0
    # extrudeMesh renumbers the surface's points: match them by position
    case_points = np.asarray(read_points(case))[wall]
    distance = np.linalg.norm(case_points[:, None, :] - points[None],
                              axis=2)
    assert distance.min(axis=1).max() < 1e-12
    reference = (reference_flags(mesh) & OBTUSE != 0)[distance.argmin(axis=1)]
    assert 0 < reference.sum() < reference.size
    assert np.array_equal(obtuse[wall], reference)

    decompose(case, 2, env)
    for field in fields:
        os.remove(field)
    run(mpirun(2) + arguments + ["-parallel"], case, env)
    run(["reconstructPar", "-withZero", "-fields",
         "(" + " ".join("patchCurvature:" + name for name in names) + ")"],
        case, env)
    flags, valence = (values(f) for f in fields)
    shapes = OBTUSE | STRETCHED
    assert np.array_equal(flags & shapes, serial_flags & shapes)
    assert np.array_equal(valence, serial_valence)


def test_not_at_section_points(tmp_path, env):
    """A 2D cylinder (16 wall faces, each 0.196 long and 0.02 deep: edge
    ratio 9.8): its wall points are section points, whose curvature is the
    section curve's whatever the faces' shapes, so none is flagged
    stretched (the faces are, by the reference)."""
    from foamcase import read_points, run
    from test_patchEdges import (SECTION_2D, annulus_blockMeshDict,
                                 blockMesh_case, patch_points, point_fields)

    case = blockMesh_case(tmp_path, "strips", annulus_blockMeshDict(
        0.5, 2.0, 4, 2, 0.02, "empty"), env)
    points, faces = patch_points(case, "cylinder")
    mesh_points = read_points(case)
    _, ratio = face_shapes(mesh_points, faces)
    assert len(faces) == 16 and ratio.min() > STRETCHED_RATIO, ratio

    run(["patchCurvature", "-patches", "(cylinder)"], case, env)
    flags = point_fields(case, names=("pointFlags",))["pointFlags"]
    flags = flags[points].astype(int)
    assert np.all(flags & SECTION_2D)
    assert not np.any(flags & FACE_SHAPE_FLAGS)
