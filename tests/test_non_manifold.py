# SPDX-License-Identifier: GPL-3.0-or-later
"""Sheets that touch at one point.

A point whose faces form more than one fan (its one-ring is two disks,
not one) has no curvature of one surface: it is flagged nonManifold
(decided from its link, gathered at its owner over all processors:
curvatureSurface::flagMultipleFans), kept out of the constraint, and the
warning gives the position of the first such point, in surfaceCurvature
and in the function object (the patchCurvature utility, postProcess),
serial = parallel.

- Two unit icospheres (level 2) sharing a vertex of valence 6 in one OBJ:
  without the flag that vertex entered with K = -39.9 and total curvature
  79.8 (true 2) and the constraint was 0.102 against 0.027 for the same
  spheres apart; now it is flagged and the constraint is the apart one.
- A patch of two cubes touching at a corner (two cells cut out of a
  blockMesh block by subsetMesh): the corner is flagged, serial and
  mpirun -np 2 with the two cubes on different processors.
- A wall baffle (createBaffles) whose two sides lie on different
  processors: its points are one point of the undecomposed mesh, joined
  by no processor face but at its free edge.  Each processor's copies
  made a surface of their own (a 2D channel with a baffle, simple (2 1 1):
  constraint 174.7 against 0 in serial, 98 included points against 82,
  the baffle's junction with the floor included as a crease); now the
  copies are one point (decomposePar's pointProcAddressing), as in serial.
"""

import os
import re
import shutil
import sys

import numpy as np
import pytest

TESTS_DIR = os.path.dirname(os.path.abspath(__file__))
if TESTS_DIR not in sys.path:
    sys.path.insert(0, TESTS_DIR)

import surfaces  # noqa: E402
from conftest import constraint_value, flagged_counts, write_obj  # noqa: E402
from foamcase import (  # noqa: E402
    assert_rows_agree, dat_file, make_case, mpirun, read_dat,
    read_internal_field, read_points, run, write_dict, write_system)

NON_MANIFOLD = 1 << 1
#: curvatureFlags folded
FOLDED = 1 << 16
WARNING = re.compile(r"the first \(in x, y, z\) is at \(([^)]*)\)")


def touching_spheres(vertex, apart=False):
    """Two unit icospheres (level 2), the second the first moved by twice
    the given vertex, so that its antipode lands on that vertex: one point
    of both (or, apart, moved three times as far: no common point)."""
    one = surfaces.icosphere(2)
    points = one.points
    n = len(points)
    antipode = int(np.argmin(np.linalg.norm(points + points[vertex], axis=1)))
    other = points + (3 if apart else 2) * points[vertex]
    if apart:
        return surfaces.Mesh(
            np.vstack([points, other]),
            one.faces + [[i + n for i in f] for f in one.faces])
    renumber, kept = {}, []
    for i in range(n):
        if i == antipode:
            renumber[i] = vertex
        else:
            renumber[i] = n + len(kept)
            kept.append(i)
    return surfaces.Mesh(np.vstack([points, other[kept]]),
                         one.faces + [[renumber[i] for i in f]
                                      for f in one.faces])


THESIS_AGGREGATE = ("-aggregate", "faces")


def test_touching_spheres(surface_curvature, tmp_path):
    """The common vertex (valence 6) is flagged nonManifold, and folded
    (the spheres' normals cancel: its K and total curvature, -39.9 and
    79.8 of a round-off normal as the issue measured, are 0); it is out: the constraint is that of the spheres apart
    to 1e-5 relative (the faces at the vertex take the mean of their two
    other points) instead of 0.102; the warning names the point and its
    position (1e-6)."""
    vertex = 12
    mesh = touching_spheres(vertex)
    assert len(mesh.points) == 2 * 162 - 1
    path = os.path.join(str(tmp_path), "touching.obj")
    mesh.write_obj(path)
    # The thesis's aggregate, by name: the numbers are its
    code, out, csv = surface_curvature(path, *THESIS_AGGREGATE)
    assert code == 0, out
    assert csv["flags"][vertex].astype(int) & NON_MANIFOLD
    assert flagged_counts(out)["nonManifold"] == 1
    # The two spheres' normals cancel there: no normal, no curvature (K
    # and the total curvature were -39.9 and 79.8 of a round-off normal)
    assert csv["flags"][vertex].astype(int) & FOLDED
    assert csv["K"][vertex] == 0
    assert csv["totalCurvature"][vertex] == 0
    others = np.delete(csv["flags"].astype(int), vertex)
    assert not np.any(others & NON_MANIFOLD)

    where = np.array([float(w) for w in WARNING.search(out).group(1).split()])
    assert np.allclose(where, mesh.points[vertex], atol=1e-6)

    apart_path = os.path.join(str(tmp_path), "apart.obj")
    touching_spheres(vertex, apart=True).write_obj(apart_path)
    _, apart_out, _ = surface_curvature(apart_path, *THESIS_AGGREGATE)
    assert constraint_value(apart_out) == pytest.approx(0.02713, abs=1e-5)
    assert constraint_value(out) == pytest.approx(
        constraint_value(apart_out), rel=1e-5)


ESTIMATORS = {
    "blended (the default)": (),
    "fitted": ("-estimator", "fitted"),
    "voronoi": ("-scheme", "voronoi"),
    "SGAC": ("-scheme", "SGAC"),
}


@pytest.mark.parametrize("name", ESTIMATORS)
def test_plane_with_a_fin(surface_curvature, tmp_path, name):
    """A flat fin standing on a plane, sharing its points along the
    joint (whose edges have three faces): the curvature is 0 everywhere.
    The 11 joint points are flagged nonManifold (and out); every other
    point is estimated from its own sheet: |H| and the constraint below
    1e-12 (round-off) with every estimator.  Before the rings stopped at
    the joint, the fits mixed the two sheets: the default's constraint
    was 0.258 (H 0.495 beside the joint), fitted's 1.68."""
    path = write_obj(surfaces.wall_with_fin(), tmp_path / "fin.obj")
    code, out, csv = surface_curvature(path, *ESTIMATORS[name])
    assert code == 0, out
    assert flagged_counts(out)["nonManifold"] == 11
    joint = (np.abs(csv["x"]) < 1e-12) & (np.abs(csv["z"]) < 1e-12)
    assert np.all(csv["flags"][joint].astype(int) & NON_MANIFOLD)
    assert not np.any(csv["flags"][~joint].astype(int) & NON_MANIFOLD)
    assert np.max(np.abs(csv["H"][~joint])) < 1e-12
    assert np.max(np.abs(csv["totalCurvature"][~joint])) < 1e-12
    assert abs(constraint_value(out)) < 1e-12


def wall_rows(csv, n=10):
    """The wall's interior points (not on its edge, not on the joint) of
    a wall_with_fin csv, and those of them beside the joint."""
    wall = np.arange(len(csv["x"])) < (n + 1) ** 2
    interior = wall & (np.abs(csv["y"]) < 1 - 1e-9) \
        & (np.abs(csv["x"]) < 1 - 1e-9) & (np.abs(csv["x"]) > 1e-9)
    beside = interior & (np.abs(np.abs(csv["x"]) - 2.0 / n) < 1e-9)
    return interior, beside


@pytest.mark.parametrize("name", ESTIMATORS)
def test_fin_on_a_curved_wall(surface_curvature, tmp_path, name):
    """The same fin on a cylinder of radius 3 (joint along its axis):
    beside the joint every estimator gives the wall's curvature, |H| =
    1/6 and k1^2 + k2^2 = 1/9, about as well as it does on the same wall
    without the fin: within twice the largest error over the interior of
    the bare wall plus 1e-5, the order of the fits' own error here
    (fitted's H is 1.7e-5 off on the bare wall; beside the joint the
    rings end there, and the default's one-sided fit is 3.9e-6 off where
    its cotangent is exact).  Rings that crossed into the fin put H 0.18
    (the default) and 0.27 (fitted) off."""
    radius = 3.0
    errors = {}
    for fin in (4, 0):
        path = write_obj(surfaces.wall_with_fin(n_fin=fin, radius=radius),
                         tmp_path / f"wall{fin}.obj")
        code, out, csv = surface_curvature(path, *ESTIMATORS[name])
        assert code == 0, out
        interior, beside = wall_rows(csv)
        rows = beside if fin else interior
        errors[fin] = (
            np.max(np.abs(np.abs(csv["H"][rows]) - 0.5 / radius)),
            np.max(np.abs(csv["totalCurvature"][rows] - radius ** -2)))
    for with_fin, bare in zip(errors[4], errors[0]):
        assert with_fin <= 2 * bare + 1e-5, errors


def touching_cubes_case(root, env):
    """A 6 x 6 x 6 block of unit cells without the cells [2,3]^3 and
    [3,4]^3: its patch 'blocks' is two cubes touching at (3 3 3)."""
    case = make_case(root, "cubes", surfaces.icosphere(0))
    write_dict(os.path.join(case, "system", "blockMeshDict"), "blockMeshDict",
               """
scale 1;
vertices ((0 0 0) (6 0 0) (6 6 0) (0 6 0) (0 0 6) (6 0 6) (6 6 6) (0 6 6));
blocks (hex (0 1 2 3 4 5 6 7) (6 6 6) simpleGrading (1 1 1));
boundary
(
    outside { type patch; faces ((0 3 2 1) (4 5 6 7) (0 4 7 3) (1 2 6 5)
                                 (0 1 5 4) (3 7 6 2)); }
    blocks { type wall; faces (); }
);
""")
    write_dict(os.path.join(case, "system", "topoSetDict"), "topoSetDict", """
actions
(
    { name fluid; type cellSet; action new; source boxToCell;
      box (2 2 2) (3 3 3); }
    { name fluid; type cellSet; action add; source boxToCell;
      box (3 3 3) (4 4 4); }
    { name fluid; type cellSet; action invert; }
);
""")
    run(["blockMesh"], case, env)
    run(["topoSet"], case, env)
    run(["subsetMesh", "fluid", "-patch", "blocks", "-overwrite"], case, env)
    return case


@pytest.fixture(scope="module")
def cubes(tmp_path_factory, env):
    return touching_cubes_case(tmp_path_factory.mktemp("cubes"), env)


def run_utility(case, env, n):
    """The patchCurvature utility on the patch 'blocks' (mpirun -np n
    after decomposePar, simple along x: the cubes on different
    processors, so that each sees one fan of the corner); its output, the
    last .dat row and its columns, the point flags."""
    shutil.rmtree(os.path.join(case, "postProcessing"), ignore_errors=True)
    options = ["-patches", "(blocks)"]
    if n == 1:
        _, out = run(["patchCurvature", *options], case, env)
    else:
        write_dict(os.path.join(case, "system", "decomposeParDict"),
                   "decomposeParDict", """
numberOfSubdomains 2;
method          simple;
simpleCoeffs { n (2 1 1); delta 0.001; }
""")
        run(["decomposePar", "-force"], case, env)
        _, out = run(mpirun(2) + ["patchCurvature", *options, "-parallel"],
                     case, env)
        run(["reconstructPar", "-withZero"], case, env)
    rows, names = read_dat(dat_file(case))
    points = read_points(case)
    flags = read_internal_field(
        os.path.join(case, "0", "patchCurvature:pointFlags"),
        len(points)).astype(int)
    return out, rows[-1], names, flags, points


def test_touching_cubes(cubes, env):
    """The patchCurvature utility (the function object inside): the corner
    the cubes share, and only it, is flagged nonManifold and out, and the
    warning gives (3 3 3), serial and mpirun -np 2; the parallel .dat row
    is the serial one (PARALLEL_RTOL)."""
    results = [run_utility(cubes, env, n) for n in (1, 2)]
    for out, row, _, flags, points in results:
        assert WARNING.search(out).group(1).split() == ["3", "3", "3"], out
        assert row["n(nonManifold)"] == 1
        assert row["nIncludedPoints"] == 2 * 8 - 1 - 1
        corner = int(np.argmin(np.linalg.norm(points - 3.0, axis=1)))
        assert flags[corner] & NON_MANIFOLD
        assert np.count_nonzero(flags & NON_MANIFOLD) == 1
    (_, serial, names, _, _), (_, parallel, _, _, _) = results
    assert_rows_agree(serial, parallel, names)


def test_touching_cubes_post_process(cubes, env):
    """The function object run by postProcess flags and warns the same."""
    _, out = run(["postProcess", "-func", "patchCurvature(blocks)"], cubes,
                 env)
    assert WARNING.search(out).group(1).split() == ["3", "3", "3"], out
    assert "nonManifold 1" in out


# ----------------------------------------------------------------------------
# A wall baffle whose sides lie on different processors
# ----------------------------------------------------------------------------

#: A second baffle in the plane z = 0.5 (x from 0.25 to 0.75, y to 0.5),
#: crossing the first along x = 0.5, z = 0.5: four sides meet there
CROSSING_PLATE = """
    crossing
    {
        type        searchableSurface;
        surface     searchablePlate;
        origin      (0.25 0 0.5);
        span        (0.5 0.5 0);
        patchPairs  { type wall; }
    }
"""


def baffle_case(root, env, crossing=False, section=False):
    """A unit box of 8^3 cells, all walls, with a wall baffle (createBaffles)
    in the plane x = 0.5 from the floor to y = 0.5 across the box (and,
    crossing, CROSSING_PLATE; or, section, a 2D case of 8 x 8 x 1 cells
    between empty patches at z = 0 and 1): in serial its edges are of four
    faces (nonManifold) and its free edge of two opposite ones (folded)."""
    case = os.path.join(str(root), "crossing" if crossing else
                        "section" if section else "baffle")
    walls = ("(0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)" if section else
             "(0 3 2 1) (4 5 6 7) (0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)")
    empty = ("frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }"
             if section else "")
    os.makedirs(os.path.join(case, "constant"))
    os.makedirs(os.path.join(case, "0"))
    write_system(case)
    write_dict(os.path.join(case, "system", "blockMeshDict"), "blockMeshDict",
               f"""
scale 1;
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1));
blocks (hex (0 1 2 3 4 5 6 7) (8 8 {1 if section else 8})
        simpleGrading (1 1 1));
boundary
(
    walls {{ type wall; faces ({walls}); }}
    {empty}
);
""")
    write_dict(os.path.join(case, "system", "createBafflesDict"),
               "createBafflesDict", """
internalFacesOnly true;
baffles
{
    plate
    {
        type        searchableSurface;
        surface     searchablePlate;
        origin      (0.5 0 -0.5);
        span        (0 0.5 2);
        patchPairs  { type wall; }
    }
""" + (CROSSING_PLATE if crossing else "") + """
}
""")
    run(["blockMesh"], case, env)
    run(["createBaffles", "-overwrite"], case, env)
    return case


@pytest.fixture(scope="module")
def baffle(tmp_path_factory, env):
    return baffle_case(tmp_path_factory.mktemp("baffle"), env)


@pytest.fixture(scope="module")
def crossing(tmp_path_factory, env):
    return baffle_case(tmp_path_factory.mktemp("crossing"), env, True)


@pytest.fixture(scope="module")
def section_baffle(tmp_path_factory, env):
    return baffle_case(tmp_path_factory.mktemp("section"), env,
                       section=True)


def run_on_baffle(case, env, pieces):
    """The patchCurvature utility on every wall, serial (pieces None) or
    mpirun on a simple decomposition into pieces (nx ny nz) then
    reconstructPar: the last .dat row and its columns, the point flags
    and H."""
    shutil.rmtree(os.path.join(case, "postProcessing"), ignore_errors=True)
    for name in os.listdir(os.path.join(case, "0")):
        if name.startswith("patchCurvature:"):
            os.remove(os.path.join(case, "0", name))
    if pieces is None:
        run(["patchCurvature"], case, env)
    else:
        n = int(np.prod(pieces))
        write_dict(os.path.join(case, "system", "decomposeParDict"),
                   "decomposeParDict", f"""
numberOfSubdomains {n};
method          simple;
simpleCoeffs {{ n ({" ".join(map(str, pieces))}); delta 0.001; }}
""")
        run(["decomposePar", "-force"], case, env)
        # The case has no field: decomposePar makes no time directory
        for proci in range(n):
            os.makedirs(os.path.join(case, f"processor{proci}", "0"),
                        exist_ok=True)
        run(mpirun(n) + ["patchCurvature", "-parallel"], case, env)
        run(["reconstructPar", "-withZero"], case, env)
    rows, names = read_dat(dat_file(case))
    n_points = len(read_points(case))
    fields = {q: read_internal_field(
        os.path.join(case, "0", f"patchCurvature:{q}"), n_points)
        for q in ("pointFlags", "pointH")}
    return rows[-1], names, fields


def assert_baffle_is_serial(case, env, pieces):
    """The .dat row is the serial one (PARALLEL_RTOL), every point has the
    serial flags, H to round-off of its largest; the baffle is out
    (nonManifold, folded) as in serial."""
    serial, names, serial_fields = run_on_baffle(case, env, None)
    assert serial["n(nonManifold)"] > 0 and serial["n(folded)"] > 0
    parallel, _, fields = run_on_baffle(case, env, pieces)
    assert_rows_agree(serial, parallel, names)
    flags = fields["pointFlags"].astype(int)
    assert (flags == serial_fields["pointFlags"].astype(int)).all(), (
        np.count_nonzero(flags != serial_fields["pointFlags"]))
    H, H0 = fields["pointH"], serial_fields["pointH"]
    assert np.abs(H - H0).max() <= 1e-10 * np.abs(H0).max(), (
        np.abs(H - H0).max())


@pytest.mark.parametrize("pieces", [(2, 1, 1), (2, 2, 1), (2, 1, 2)])
def test_baffle_sides_on_two_processors(baffle, env, pieces):
    """A cut along the baffle (2 1 1; 2 2 1 cuts its free edge's row too,
    2 1 2 its side along an edge: a group of two copies the mesh
    couples, against the other side's)."""
    assert_baffle_is_serial(baffle, env, pieces)


@pytest.mark.parametrize("pieces", [(2, 1, 2), (2, 2, 2)])
def test_crossing_baffles_on_four_processors(crossing, env, pieces):
    """Two baffles crossing, cut along both: four groups of copies meet
    on the crossing line, each summed with the three others in one order
    (before, two groups only: a warning, 136.8 against 106.7 in serial
    on a 12^3 box)."""
    assert_baffle_is_serial(crossing, env, pieces)


def test_baffle_in_a_2d_case(section_baffle, env):
    """A 2D case (empty sides) cut along its baffle, simple (2 1 1): the
    baffle's foot on the floor, a section point, took the baffle's section
    edge once from each side's processor (H -6.0 against -3.58 in serial
    on a 12 x 12 x 1 channel; out, nonManifold, either way)."""
    assert_baffle_is_serial(section_baffle, env, (2, 1, 1))
