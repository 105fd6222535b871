# SPDX-License-Identifier: GPL-3.0-or-later
"""Walls that end on cyclicAMI seams.

The case is the stock pipeCyclic (simpleFoam): a 90 degree sector of a
pipe of radius 0.5 and length 10 whose sides side1 and side2 are a
rotational cyclicAMI pair, meshed as its Allrun does (blockMesh, topoSet,
refineHexMesh of the cells along side1 away from the wall, so the two
sides' faces differ), with writePrecision 17 so that the points are
written as blockMesh makes them.  The wall (306 points, 5 x 50 faces)
meets each side along a seam of 51 points.  OpenFOAM couples an AMI pair's
faces, not its points, so before this change the 102 seam points (and the
8 other rim points) were 110 boundary points with one-sided estimates.
Where the seam points of the two sides coincide after the rotation, the
rings are now completed across the seam as across a cyclic
(cyclicAMISeams): a seam point's ring is then congruent to an interior
point's (the sector is uniform in angle), so its H is the interior
points' at the same x to round-off (1e-12 relative), and each seam point
is counted once.
"""

import math
import os
import re
import shutil

import numpy as np
import pytest

from foamcase import (PARALLEL_RTOL, dat_file, decompose, mpirun, read_dat,
                      read_internal_field, read_points, run)
from test_collectives import DEBUG, assert_bounded
from test_patchEdges import patch_points, set_patch_type
from test_sensitivities import FD_RTOL, STEP, point_vectors, write_points

WALL = "(walls)"
BOUNDARY = 1 << 0
#: One warning for the seams that do not coincide
UNMATCHED = "do not coincide with its points on the neighbour patch"
#: An area scheme smooth in the points (for finite differences)
SMOOTH = ["-scheme", "voronoi"]


def set_write_precision(case, old, new):
    """Replace the controlDict's writePrecision old by new."""
    path = os.path.join(case, "system", "controlDict")
    with open(path) as f:
        text = f.read()
    assert f"writePrecision  {old};" in text
    with open(path, "w") as f:
        f.write(text.replace(f"writePrecision  {old};",
                             f"writePrecision  {new};"))


def pipe_case(root, env, grading=None, mesh_precision=17):
    """The stock pipeCyclic meshed as its Allrun does; grading replaces
    its simpleGrading (1 1 1).  Its points are written with
    mesh_precision digits (the tutorial's own 6, or 17), the fields with
    17."""
    case = os.path.join(str(root), "pipeCyclic")
    shutil.copytree(os.path.join(env["FOAM_TUTORIALS"], "incompressible",
                                 "simpleFoam", "pipeCyclic"), case)
    set_write_precision(case, 6, mesh_precision)
    edits = []
    if grading:
        edits.append((os.path.join("system", "blockMeshDict"),
                      "simpleGrading (1 1 1)", grading))
    for name, old, new in edits:
        path = os.path.join(case, name)
        with open(path) as f:
            text = f.read()
        assert old in text, (name, old)
        with open(path, "w") as f:
            f.write(text.replace(old, new))
    for args in (["blockMesh"], ["topoSet"],
                 ["refineHexMesh", "c0", "-overwrite"]):
        run(args, case, env)
    if mesh_precision != 17:
        set_write_precision(case, mesh_precision, 17)
    # No flow fields (0.orig's inlet is coded): the curvature needs none
    os.makedirs(os.path.join(case, "0"))
    return case


@pytest.fixture(scope="module")
def pipe(tmp_path_factory, env):
    return pipe_case(tmp_path_factory.mktemp("pipeCyclic"), env)


def last_row(case, env, *options, parallel=0):
    shutil.rmtree(os.path.join(case, "postProcessing"), ignore_errors=True)
    args = ["patchCurvature", "-patches", WALL, *options]
    if parallel:
        _, out = run(mpirun(parallel) + args + ["-parallel"], case, env)
    else:
        _, out = run(args, case, env)
    rows, names = read_dat(dat_file(case))
    return rows[-1], names, out


def wall_geometry(case):
    """The wall's mesh points, their angle about the axis [deg], and
    which lie on a seam (+-45 degrees) away from the inlet and outlet."""
    wall, _ = patch_points(case, "walls")
    xyz = read_points(case)[wall]
    angle = np.degrees(np.arctan2(xyz[:, 1], xyz[:, 2]))
    seam = ((np.abs(np.abs(angle) - 45) < 1e-9) & (xyz[:, 0] > 1e-9)
            & (xyz[:, 0] < 10 - 1e-9))
    return wall, xyz, angle, seam


def test_seam_rings_completed(pipe, env):
    """No warning; the seams are not boundaries: the 10 boundary points
    left are the inlet's and outlet's rims (6 each, the seams' ends
    counted once); 255 points counted (the 51 seam pairs once each);
    every seam point is unflagged and has the H of the interior points at
    its x (1e-12), which is the cylinder's -1/(2R) = -1 to the
    discretisation (5 faces per 90 degrees: 0.8 %)."""
    row, _, out = last_row(pipe, env)
    assert UNMATCHED not in out
    assert row["n(boundary)"] == 10
    assert row["nIncludedPoints"] == 255
    wall, xyz, angle, seam = wall_geometry(pipe)
    assert np.count_nonzero(seam) == 2 * 49
    n = len(read_points(pipe))
    H = read_internal_field(os.path.join(pipe, "0", "patchCurvature:pointH"),
                            n)[wall]
    flags = read_internal_field(
        os.path.join(pipe, "0", "patchCurvature:pointFlags"),
        n)[wall].astype(int)
    assert np.all(flags[seam] == 0)
    for i in np.flatnonzero(seam):
        ring = (np.abs(xyz[:, 0] - xyz[i, 0]) < 1e-9) & ~seam
        assert np.count_nonzero(ring) == 4
        np.testing.assert_allclose(H[ring], H[i], rtol=1e-12)
    assert H[seam] == pytest.approx(-1, rel=0.01)


def test_seams_as_open_edges_before(pipe, env, tmp_path):
    """The reference: the same wall with the two sides as plain patches
    (what an AMI pair was to the library before) has the issue's 110
    boundary points, the 102 seam points among them."""
    case = os.path.join(str(tmp_path), "plain")
    shutil.copytree(pipe, case)
    for side in ("side1", "side2"):
        set_patch_type(case, side, "patch")
    row, _, _ = last_row(case, env)
    assert row["n(boundary)"] == 110
    assert row["nIncludedPoints"] == 306


@pytest.mark.parametrize("pieces", ["(2 1 1)", "(1 2 1)", "(3 1 1)"],
                         ids=["along the axis", "one side each",
                              "three along the axis"])
def test_seams_in_parallel(pipe, env, tmp_path, pieces):
    """mpirun -np 2, cut along the pipe (each seam on both processors) or
    across (side1 on one processor, side2 on the other: every partner on
    the other processor), and -np 3 along it (the middle processor has two
    processor patches, the others one: the seams' counts by patch, summed
    over processors, were once lists of each one's number of patches, and
    the sum stopped with MPI_ERR_TRUNCATE): the serial .dat row (1e-10
    relative, 1e-12 absolute for the statistics that are round-off),
    within the collective budget (the partners' values travel in the
    exchanges of their bundles)."""
    serial, names, _ = last_row(pipe, env)
    case = os.path.join(str(tmp_path), "decomposed")
    shutil.copytree(pipe, case)
    n = int(np.prod([int(k) for k in pieces.strip("()").split()]))
    decompose(case, n, env)
    path = os.path.join(case, "system", "decomposeParDict")
    with open(path) as f:
        text = f.read()
    with open(path, "w") as f:
        f.write(re.sub(r"n \(\d 1 1\)", f"n {pieces}", text))
    run(["decomposePar", "-force"], case, env)
    for proc in range(n):
        os.makedirs(os.path.join(case, f"processor{proc}", "0"),
                    exist_ok=True)
    row, _, out = last_row(case, env, *DEBUG, parallel=n)
    assert UNMATCHED not in out
    assert_bounded(out)
    # K and k1 vanish on the cylinder: their statistics are round-off
    # (1e-14 of the curvature's scale, H = -1), so every column is compared
    # to PARALLEL_RTOL relative and 1e-12 absolute
    for n in names[1:]:
        a, b = serial[n], row[n]
        assert abs(a - b) <= PARALLEL_RTOL * max(abs(a), abs(b)) + 1e-12, \
            (n, a, b)


def test_fitted_rings_across_seams(pipe, env, tmp_path):
    """estimator fitted: the 3-ring neighbourhoods continue across the
    seams (rotated by the seam's transform), so every seam point has the
    H of the interior points at its x (1e-10: the same samples, rotated)
    and no point lacks a fit (within 1 % of the cylinder's H away from
    the rims); mpirun -np 2 with every partner on the other
    processor gives the serial .dat row (PARALLEL_RTOL, 1e-12 absolute)."""
    fitted = ["-estimator", "fitted"]
    serial, names, out = last_row(pipe, env, *fitted)
    assert UNMATCHED not in out
    assert serial["nIncludedPoints"] == 255
    wall, xyz, _, seam = wall_geometry(pipe)
    n = len(read_points(pipe))
    H = read_internal_field(os.path.join(pipe, "0", "patchCurvature:pointH"),
                            n)[wall]
    for i in np.flatnonzero(seam):
        ring = (np.abs(xyz[:, 0] - xyz[i, 0]) < 1e-9) & ~seam
        np.testing.assert_allclose(H[ring], H[i], rtol=1e-10)
    # One-sided fits at the rims are less accurate (-0.93 next to them)
    inner = seam & (xyz[:, 0] > 1) & (xyz[:, 0] < 9)
    assert H[inner] == pytest.approx(-1, rel=0.01)

    case = os.path.join(str(tmp_path), "decomposed")
    shutil.copytree(pipe, case)
    decompose(case, 2, env)
    path = os.path.join(case, "system", "decomposeParDict")
    with open(path) as f:
        text = f.read()
    with open(path, "w") as f:
        f.write(re.sub(r"n \(2 1 1\)", "n (1 2 1)", text))
    run(["decomposePar", "-force"], case, env)
    for proc in ("processor0", "processor1"):
        os.makedirs(os.path.join(case, proc, "0"), exist_ok=True)
    row, _, _ = last_row(case, env, *fitted, parallel=2)
    for name in names[1:]:
        a, b = serial[name], row[name]
        assert abs(a - b) <= PARALLEL_RTOL * max(abs(a), abs(b)) + 1e-12, \
            (name, a, b)


def test_seam_sensitivities(pipe, env, tmp_path):
    """dC/dx at seam points against central differences of the constraint
    value, each seam point moved together with its partner (the same
    displacement rotated to the other side, as a periodic shape moves):
    radially and along the axis, at 3 seam points of side1 and their
    partners; both copies carry the complete derivative (FD_RTOL of
    tests/test_sensitivities.py, relative to max |dC/dx|).  With voronoi:
    the split quads' right angles sit on the switch of correctedVoronoi
    (in SGAC's blend), where the value has a kink and the derivative is
    the branch's."""
    case = os.path.join(str(tmp_path), "gradient")
    shutil.copytree(pipe, case)
    run(["patchCurvature", "-patches", WALL, *SMOOTH, "-sensitivities"],
        case, env)
    points = read_points(case)
    gradient = point_vectors(
        os.path.join(case, "0", "patchCurvature:pointSensitivity"),
        len(points))
    shutil.rmtree(os.path.join(case, "postProcessing"))

    wall, xyz, angle, seam = wall_geometry(case)
    side1 = [i for i in np.flatnonzero(seam & (angle < 0))
             if 2 < xyz[i, 0] < 8][::10][:3]
    pairs = []
    for i in side1:
        j = np.flatnonzero(seam & (angle > 0)
                           & (np.abs(xyz[:, 0] - xyz[i, 0]) < 1e-9))
        assert len(j) == 1
        pairs.append((wall[i], wall[j[0]]))

    def radial(p):
        r = np.array([0.0, p[1], p[2]])
        return r / np.linalg.norm(r)

    moves = []
    for a, b in pairs:
        for direction in ("radial", "axial"):
            da = radial(points[a]) if direction == "radial" else [1, 0, 0]
            db = radial(points[b]) if direction == "radial" else [1, 0, 0]
            for s in (1, -1):
                moves.append((a, b, np.array(da), np.array(db), s))
    for t, (a, b, da, db, s) in enumerate(moves, start=1):
        moved = points.copy()
        moved[a] += s * STEP * da
        moved[b] += s * STEP * db
        write_points(case, str(t), moved)
    run(["patchCurvature", "-patches", WALL, *SMOOTH, "-noZero",
         "-noWriteFields"], case, env)
    values = [r["constraint"] for r in read_dat(dat_file(case))[0]]
    assert len(values) == len(moves)
    scale = np.abs(gradient).max()
    for k in range(0, len(moves), 2):
        a, b, da, db, _ = moves[k]
        fd = (values[k] - values[k + 1]) / (2 * STEP)
        assert abs(fd - gradient[a] @ da) <= FD_RTOL * scale, (a, fd)
        assert abs(fd - gradient[b] @ db) <= FD_RTOL * scale, (b, fd)


def test_seams_that_do_not_coincide(tmp_path, env):
    """Graded along side1's wall edge only (edgeGrading: its 4th axial
    edge, vertices 4-5), so the seam points of the two sides lie at other
    x: one warning naming both patches (49 points each: the seams' ends
    at x = 0 and 10 still coincide), and their seam points stay boundary
    points with one-sided estimates (finite and concave: from -0.6 to
    -1.01 on side1's skewed row of faces, where the exact H is -1)."""
    case = pipe_case(tmp_path, env,
                     "edgeGrading (1 1 1 2  1 1 1 1  1 1 1 1)")
    row, _, out = last_row(case, env)
    assert out.count(UNMATCHED) == 1
    warning = " ".join(out[out.index(UNMATCHED):].split())
    assert "side1 (49 points, neighbour side2)" in warning
    assert "side2 (49 points, neighbour side1)" in warning
    wall, xyz, angle, seam = wall_geometry(case)
    n = len(read_points(case))
    flags = read_internal_field(
        os.path.join(case, "0", "patchCurvature:pointFlags"),
        n)[wall].astype(int)
    H = read_internal_field(os.path.join(case, "0", "patchCurvature:pointH"),
                            n)[wall]
    assert np.all(flags[seam] & BOUNDARY)
    assert np.all(np.isfinite(H))
    assert np.all((H[seam] < -0.5) & (H[seam] > -1.1))
    assert row["n(boundary)"] == 108


def rotor_pipe_block_mesh(radius=0.5, n=8, n_radial=6, n_axial=10):
    """blockMeshDict of a pipe (axis z, radius 0.5) in two sections, z in
    [0, 1] and [1, 2], joined by the cyclicAMI pair AMI1, AMI2 at z = 1
    whose points coincide (4 n of them around), walls wall1 and wall2: an
    O-grid of a square core (half-diagonal 0.2 sqrt(2)) and four blocks."""
    core = 0.2
    levels = [0.0, 1.0, 1.0, 2.0]
    vertices = []
    for z in levels:
        for k in range(4):
            angle = math.radians(45 + 90 * k)
            vertices.append((core * math.sqrt(2) * math.cos(angle),
                             core * math.sqrt(2) * math.sin(angle), z))
        for k in range(4):
            angle = math.radians(45 + 90 * k)
            vertices.append((radius * math.cos(angle),
                             radius * math.sin(angle), z))
    base = [8 * i for i in range(4)]
    blocks, arcs = [], []
    for lo, hi in ((base[0], base[1]), (base[2], base[3])):
        blocks.append("hex (%d %d %d %d %d %d %d %d) (%d %d %d) "
                      "simpleGrading (1 1 1)"
                      % (lo + 2, lo + 3, lo, lo + 1, hi + 2, hi + 3, hi,
                         hi + 1, n, n, n_axial))
        for k in range(4):
            i0, i1 = k, (k + 1) % 4
            blocks.append("hex (%d %d %d %d %d %d %d %d) (%d %d %d) "
                          "simpleGrading (1 1 1)"
                          % (lo + i0, lo + 4 + i0, lo + 4 + i1, lo + i1,
                             hi + i0, hi + 4 + i0, hi + 4 + i1, hi + i1,
                             n_radial, n, n_axial))
    for b, z in zip(base, levels):
        for k in range(4):
            angle = math.radians(90 + 90 * k)
            arcs.append("arc %d %d (%.15g %.15g %.15g)"
                        % (b + 4 + k, b + 4 + (k + 1) % 4,
                           radius * math.cos(angle),
                           radius * math.sin(angle), z))

    def cap(b, up):
        quads = [(b, b + 1, b + 2, b + 3)]
        for k in range(4):
            i0, i1 = k, (k + 1) % 4
            quads.append((b + i0, b + 4 + i0, b + 4 + i1, b + i1))
        return [q if up == (j == 0) else q[::-1]
                for j, q in enumerate(quads)]

    def wall(lo, hi):
        return [(lo + 4 + k, lo + 4 + (k + 1) % 4, hi + 4 + (k + 1) % 4,
                 hi + 4 + k) for k in range(4)]

    def patch(name, kind, quads, extra=""):
        return ("    %s { type %s; %s faces (%s); }"
                % (name, kind, extra,
                   " ".join("(%d %d %d %d)" % q for q in quads)))

    ami = "transform noOrdering; neighbourPatch"
    return "\n".join([
        "FoamFile { version 2.0; format ascii; class dictionary;"
        " object blockMeshDict; }",
        "scale 1;",
        "vertices (", *("    (%.15g %.15g %.15g)" % v for v in vertices),
        ");",
        "blocks (", *("    " + b for b in blocks), ");",
        "edges (", *("    " + a for a in arcs), ");",
        "boundary (",
        patch("wall1", "wall", wall(base[0], base[1])),
        patch("wall2", "wall", wall(base[2], base[3])),
        patch("inlet", "patch", cap(base[0], False)),
        patch("outlet", "patch", cap(base[3], True)),
        patch("AMI1", "cyclicAMI", cap(base[1], True), ami + " AMI2;"),
        patch("AMI2", "cyclicAMI", cap(base[2], False), ami + " AMI1;"),
        ");", ""])


def test_seams_of_a_rotating_zone(tmp_path, env):
    """A rotor: the pipe's second section turns about the axis (solidBody
    rotatingMotion, as mixerVesselAMI2D's rotor) by one cell, 11.25
    degrees, per step of moveDynamicMesh, the function object on both
    walls at every step.  The seam's points coincide at every step, each
    with the next partner: the matches are made again when they no
    longer hold, and every point has the cylinder's H = -1/(2R) = -1 and
    total curvature 4 (1e-12).  Before, the matches of the first
    execution stayed: max(H) went from -0.9958 to -0.63 and the seam's
    total curvature fell to 1.6 (flagged feature), with no warning."""
    case = str(tmp_path / "rotor")
    os.makedirs(os.path.join(case, "system"))
    os.makedirs(os.path.join(case, "constant"))
    os.makedirs(os.path.join(case, "0"))
    mixer = os.path.join(env["FOAM_TUTORIALS"], "incompressible",
                         "pimpleFoam", "laminar", "mixerVesselAMI2D", "system")
    for name in ("fvSchemes", "fvSolution"):
        shutil.copy(os.path.join(mixer, name),
                    os.path.join(case, "system", name))
    header = ("FoamFile { version 2.0; format ascii; class dictionary;"
              " object %s; }\n")
    files = {
        "system/blockMeshDict": rotor_pipe_block_mesh(),
        "system/controlDict": header % "controlDict" + """
application moveDynamicMesh; startFrom startTime; startTime 0;
stopAt endTime; endTime 0.5; deltaT 0.1; writeControl timeStep;
writeInterval 5; writeFormat ascii; writePrecision 16;
functions
{
    walls { type patchCurvature; libs (curvature); patches (wall1 wall2);
            writeControl writeTime; }
}
""",
        "system/topoSetDict": header % "topoSetDict" + """
actions
(
    { name rotor; type cellSet; action new; source boxToCell;
      box (-1 -1 1) (1 1 3); }
    { name rotor; type cellZoneSet; action new; source setToCellZone;
      set rotor; }
);
""",
        "constant/dynamicMeshDict": header % "dynamicMeshDict" + """
dynamicFvMesh dynamicMotionSolverFvMesh; motionSolver solidBody;
cellZone rotor; solidBodyMotionFunction rotatingMotion;
origin (0 0 0); axis (0 0 1); omega %.17g;
""" % (math.radians(11.25) / 0.1),
    }
    for name, text in files.items():
        with open(os.path.join(case, name), "w") as f:
            f.write(text)
    for args in (["blockMesh"], ["topoSet"]):
        run(args, case, env)
    _, out = run(["moveDynamicMesh"], case, env)
    assert UNMATCHED not in out
    rows, _ = read_dat(os.path.join(case, "postProcessing", "walls", "0",
                                    "patchCurvature.dat"))
    assert len(rows) == 5
    for row in rows:
        assert abs(row["min(H)"] + 1) < 1e-12, row
        assert abs(row["max(H)"] + 1) < 1e-12, row
        assert abs(row["min(totalCurvature)"] - 4) < 1e-12, row
        assert row["n(feature)"] == 0, row
    assert out.count("cyclicAMI seams moved, the surface is built again") \
        == 4
