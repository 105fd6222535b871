# SPDX-License-Identifier: GPL-3.0-or-later
"""Sharp edges inside a wall: points where the wall
creases by more than featureAngle (default 30 degrees, as snappyHexMesh's)
are flagged 'feature', and excludeFeatures keeps them out of the
constraint value (the thesis's section 6.2 recommends such a filter: at a
crease the discrete curvature grows without bound under refinement).

Cases: tutorials/bumpChannel's floor and bump, which meet at x = 1 and
x = 2 at a crease of asin(0.5/R) = 33.4 degrees (R = 0.908); the stock
pitzDaily, whose step has two right-angled corners.

Features from the geometry: the stock motorBike
snapped at surface level (3 4) (foamcase.snapped_motorbike), whose wall
(2459 points) is coarser than its geometry (20867 .eMesh edges): the
mesh's 30-degree test flags most of it, the entry features
(motorBike.eMesh) the points within featureDistance (default 0.75) of the
mean length of their edges of an edge, counted as Test-featureEdgeDistance
counts them on the extracted wall (an implementation of its own: its
mean edge lengths from OpenFOAM's meshedSurface edges, the library's from
the surface's edges completed over processors).
"""

import os
import re
import shutil

import numpy as np
import pytest

from foamcase import (REPO_DIR, dat_file, read_boundary, read_dat,
                      read_internal_field, read_points, run, write_dict)

FEATURE = 1 << 11
#: the thesis's estimator, where a test counts points
THESIS = ["-scheme", "SGAC"]


@pytest.fixture(scope="module")
def channel(tmp_path_factory, env):
    case = os.path.join(str(tmp_path_factory.mktemp("features")), "channel")
    shutil.copytree(os.path.join(REPO_DIR, "tutorials", "bumpChannel"), case)
    os.makedirs(os.path.join(case, "0"))
    run(["blockMesh"], case, env)
    return case


def last_row(case, env, *options):
    shutil.rmtree(os.path.join(case, "postProcessing"), ignore_errors=True)
    run(["patchCurvature", *options], case, env)
    return read_dat(dat_file(case))[0][-1]


def test_bump_creases_are_features(channel, env):
    """The points of the two crease lines (x = 1, x = 2: 2 x 6) and only
    they are flagged; excluded, the constraint value drops from the creases'
    0.45 to the smooth bump's (below 0.05).  The numbers are those of the
    thesis's aggregate, selected by name (faces)."""
    row = last_row(channel, env, "-patches", "(floor bump)",
                   "-aggregate", "faces")
    assert row["n(feature)"] == 12
    points = read_points(channel)
    flags = read_internal_field(
        os.path.join(channel, "0", "patchCurvature:pointFlags"),
        len(points)).astype(int)
    feature = np.flatnonzero(flags & FEATURE)
    assert np.allclose(np.minimum(np.abs(points[feature, 0] - 1),
                                  np.abs(points[feature, 0] - 2)), 0,
                       atol=1e-12)
    assert row["constraint"] > 0.4

    excluded = last_row(channel, env, "-patches", "(floor bump)",
                        "-excludeFeatures", "-aggregate", "faces")
    assert excluded["nIncludedPoints"] == row["nIncludedPoints"] - 12
    assert excluded["constraint"] < 0.05


def test_feature_angle(channel, env):
    """Above the crease angle (40 degrees) nothing is flagged; a bad angle
    is an error at construction."""
    row = last_row(channel, env, "-patches", "(floor bump)",
                   "-featureAngle", "40")
    assert row["n(feature)"] == 0
    code, out = run(["patchCurvature", "-featureAngle", "0"], channel, env,
                    check=False)
    assert code != 0 and "featureAngle" in out


def test_pitzDaily_step_corners(tmp_path, env):
    """The stock pitzDaily: the step's two corners (on both empty planes,
    4 points) are features, and without them the constraint falls from
    3670 to 6.4 (the step's corners carried it; the thesis's aggregate
    faces, selected by name)."""
    tutorial = os.path.join(os.environ.get(
        "FOAM_TUTORIALS", os.path.join(env["WM_PROJECT_DIR"], "tutorials")),
        "incompressible", "simpleFoam", "pitzDaily")
    case = os.path.join(str(tmp_path), "pitzDaily")
    shutil.copytree(tutorial, case)
    run(["blockMesh"], case, env)
    row = last_row(case, env, "-aggregate", "faces")
    assert row["n(feature)"] == 4
    excluded = last_row(case, env, "-excludeFeatures", "-aggregate", "faces")
    assert excluded["constraint"] < 0.01 * row["constraint"]
    assert read_boundary(case)["upperWall"][0] > 0


@pytest.mark.parametrize("cut", ["simple", "creases"])
def test_features_in_parallel(channel, env, tmp_path, cut):
    """mpirun -np 3 gives the serial .dat row, the 12 crease points
    included.  Cut into 3 along x by cell count (simple), the creases lie
    inside the processors (the cuts near x = 1.3 and 2.2); cut by hand at
    the creases themselves (cells by their centres: x < 1, 1 < x < 2,
    x > 2), every crease edge lies on a processor boundary, with one face
    on each side: it is judged from the sums over its copies alone (the
    exchanged edges of curvatureKernels::featureEdges)."""
    from foamcase import (assert_rows_agree, decompose, decompose_by_hand,
                          mpirun)
    case = os.path.join(str(tmp_path), "channel")
    shutil.copytree(channel, case)
    options = ["-patches", "(floor bump)", "-excludeFeatures"]
    serial = last_row(case, env, *options)
    shutil.rmtree(os.path.join(case, "postProcessing"))
    if cut == "simple":
        decompose(case, 3, env)
    else:
        run(["postProcess", "-func", "writeCellCentres"], case, env)
        x = read_internal_field(os.path.join(case, "0", "Cx"))
        for name in ("C", "Cx", "Cy", "Cz"):
            os.remove(os.path.join(case, "0", name))
        piece = (x > 1).astype(int) + (x > 2).astype(int)
        assert set(piece) == {0, 1, 2}
        decompose_by_hand(case, piece, env)
    run(mpirun(3) + ["patchCurvature", *options, "-parallel"], case, env)
    rows, names = read_dat(dat_file(case))
    assert rows[-1]["n(feature)"] == 12
    assert_rows_agree(serial, rows[-1], names)


@pytest.fixture(scope="module")
def motorbike(tmp_path_factory, env):
    """The snapped motorBike (3 4) and its wall extracted to wall.obj."""
    from foamcase import snapped_motorbike
    case = snapped_motorbike(
        os.path.join(str(tmp_path_factory.mktemp("eMesh")), "motorBike"),
        env)
    run(["surfaceMeshExtract", "-patches", MOTORBIKE, "wall.obj"], case,
        env)
    return case


MOTORBIKE = '("motorBike.*")'
EMESH = ["-features", "(motorBike.eMesh)"]


def test_features_from_the_eMesh(motorbike, env):
    """Without the .eMesh most of the wall is flagged (more than 60 %);
    with it (the default featureDistance 0.75) exactly the points
    Test-featureEdgeDistance finds within 0.75 of their mean edge length on
    the extracted wall, also through surfaceCurvature -features, and at
    featureDistance 0.1 fewer than half as many as the mesh's test; the
    constraint value only changes where the features are excluded.  The
    cotangent estimator (SGAC), which excludes no point of this wall, so
    that the counts add up (the default leaves one point without a value,
    a feature point: degenerate).  Which points are features changes the
    one-sided estimates of the boundary points next to them (a feature
    point is not their source), and nothing else where the features are
    not excluded: with -excludeBoundary the two constraints are equal."""
    mesh = last_row(motorbike, env, "-patches", MOTORBIKE, *THESIS)
    geometry = last_row(motorbike, env, "-patches", MOTORBIKE, *EMESH,
                        *THESIS)
    points = mesh["nIncludedPoints"]
    assert mesh["n(feature)"] > 0.6 * points
    assert 0 < geometry["n(feature)"] < points
    # obtuse says something on this wall of polygons (1444 of 2459 points;
    # a 100 degree corner in every polygon marked 2437)
    assert 0.3 * points < mesh["n(obtuse)"] < 0.7 * points
    # Features change the values of the boundary points only: a feature
    # point is no source of their one-sided estimates (boundaryEstimate)
    assert geometry["constraint"] != mesh["constraint"]
    inner = [last_row(motorbike, env, "-patches", MOTORBIKE, *options,
                      *THESIS, "-excludeBoundary")["constraint"]
             for options in ([], EMESH)]
    assert inner[0] == inner[1]
    with open(dat_file(motorbike)) as f:
        assert "features    : within featureDistance 0.75 of the edges of " \
            "(motorBike.eMesh)" in f.read()
    near = last_row(motorbike, env, "-patches", MOTORBIKE, *EMESH, *THESIS,
                    "-featureDistance", "0.1")
    assert 0 < near["n(feature)"] < 0.5 * mesh["n(feature)"]

    eMesh = os.path.join("constant", "triSurface", "motorBike.eMesh")
    _, out = run(["Test-featureEdgeDistance", eMesh, "-surface", "wall.obj",
                  "-relative", "(0.1 0.75)"], motorbike, env)
    for fraction, row in (("0.1", near), ("0.75", geometry)):
        within = re.search(
            rf"within {fraction} x mean edge length: (\d+)", out)
        assert within, out
        assert row["n(feature)"] == int(within.group(1))
    _, out = run(["surfaceCurvature", "wall.obj", "-features", f"({eMesh})"],
                 motorbike, env)
    flagged = out.split("Flagged points:")[1].split()
    assert int(flagged[flagged.index("feature") + 1]) == \
        geometry["n(feature)"]

    excluded = last_row(motorbike, env, "-patches", MOTORBIKE, *EMESH,
                        *THESIS, "-excludeFeatures")
    assert excluded["nIncludedPoints"] == points - geometry["n(feature)"]
    assert excluded["constraint"] != mesh["constraint"]


def write_roof(folder, n=20):
    """roof.obj, z = 0.3 |x| on [-1, 1] x [0, 1] in n x n squares of two
    triangles (a crease along x = 0, n + 1 points on it), and its crease
    as constant/triSurface/crease.eMesh."""
    with open(os.path.join(folder, "roof.obj"), "w") as f:
        for j in range(n + 1):
            for i in range(n + 1):
                x = -1 + 2 * i / n
                f.write(f"v {x!r} {j / n!r} {0.3 * abs(x)!r}\n")
        for j in range(n):
            for i in range(n):
                a = j * (n + 1) + i + 1
                f.write(f"f {a} {a + 1} {a + n + 2}\n"
                        f"f {a} {a + n + 2} {a + n + 1}\n")
    write_dict(os.path.join(folder, "constant", "triSurface", "crease.eMesh"),
               "crease", "2\n(\n(0 0 0)\n(0 1 0)\n)\n1\n(\n(0 1)\n)")


def surface_features(cwd, env, *args):
    _, out = run(["surfaceCurvature", *args], cwd, env)
    flagged = out.split("Flagged points:")[1].split()
    return int(flagged[flagged.index("feature") + 1])


def test_surfaceCurvature_finds_features_as_the_case_does(tmp_path, env):
    """surfaceCurvature -features: a relative name is in constant/triSurface
    of the case (the working directory, or -case), as for the function
    object (it looked in the working directory only), else from the
    working directory (constant/triSurface/crease.eMesh); each finds the
    21 points of the crease.  A missing file names both places and the
    edge files there."""
    case = tmp_path / "roof"
    case.mkdir()
    write_roof(str(case))
    forms = [(case, ["roof.obj", "-features", "(crease.eMesh)"]),
             (case, ["roof.obj", "-features",
                     "(constant/triSurface/crease.eMesh)"]),
             (tmp_path, ["-case", str(case), str(case / "roof.obj"),
                         "-features", "(crease.eMesh)"])]
    for cwd, args in forms:
        assert surface_features(str(cwd), env, *args) == 21, args
    code, out = run(["surfaceCurvature", "roof.obj", "-features",
                     "(ridge.eMesh)"], str(case), env, check=False)
    assert code != 0
    assert "No feature edge file" in out and "ridge.eMesh" in out, out
    assert "in the working directory" in out, out
    assert "crease.eMesh" in out.split("Edge files in")[1], out


#: A radius of curvature below half the wall's cell (0.0625 at level 4):
#: 2/r^2, a sphere's total curvature, at r = 0.03125.  No estimate on this
#: mesh resolves such a radius: where it occurs the wall creases
CREASE_TOTAL_CURVATURE = 2 / 0.03125 ** 2


def included_total_curvature(case, env, *options):
    """The default estimator's pointTotalCurvature at the included points
    of the motorBike's wall (its .vtp)."""
    vtk = pytest.importorskip("vtk")
    from vtk.util.numpy_support import vtk_to_numpy
    run(["patchCurvature", "-patches", MOTORBIKE, "-noWriteFields",
         "-writeVtk", "-result", "creases", "-fields",
         "(pointTotalCurvature pointIncluded)", *options], case, env)
    folder = os.path.join(case, "postProcessing", "creases")
    path = os.path.join(folder, "0", "patchCurvature.vtp")
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput().GetPointData()
    total = vtk_to_numpy(data.GetArray("totalCurvature"))
    included = vtk_to_numpy(data.GetArray("included")) > 0.5
    shutil.rmtree(folder)
    return total[included]


def test_eMesh_features_leave_no_crease_in(motorbike, env):
    """Snapping puts points near the .eMesh edges, not on them: with the
    features excluded at the default featureDistance (0.75: on an edge or
    beside it) no included point has a radius of curvature below
    half a cell, as with the mesh's angle test; at 0.1 some do (the
    points beside the creases)."""
    options = ["-features", "(motorBike.eMesh)", "-excludeFeatures"]
    default = included_total_curvature(motorbike, env, *options)
    assert default.size > 0
    assert default.max() < CREASE_TOTAL_CURVATURE
    angle = included_total_curvature(motorbike, env, "-excludeFeatures")
    assert angle.max() < CREASE_TOTAL_CURVATURE
    near = included_total_curvature(motorbike, env, *options,
                                    "-featureDistance", "0.1")
    assert np.count_nonzero(near > CREASE_TOTAL_CURVATURE) > 0


def test_features_from_the_eMesh_in_parallel(motorbike, env, tmp_path):
    """mpirun -np 2 (simple along x, which cuts the wall) gives the serial
    .dat row, the flags counted and excluded, and keeps the collective
    budget (tests/test_collectives.py: the edge lengths travel in the
    exchange the featureAngle test's edge sums would take)."""
    from foamcase import assert_rows_agree, decompose, mpirun
    from test_collectives import DEBUG, assert_bounded
    case = os.path.join(str(tmp_path), "motorBike")
    shutil.copytree(motorbike, case)
    options = ["-patches", MOTORBIKE, *EMESH, "-excludeFeatures"]
    serial = last_row(case, env, *options)
    shutil.rmtree(os.path.join(case, "postProcessing"))
    decompose(case, 2, env)
    _, out = run(mpirun(2) + ["patchCurvature", *options, *DEBUG,
                              "-parallel"], case, env)
    assert_bounded(out)
    rows, names = read_dat(dat_file(case))
    assert rows[-1]["n(feature)"] == serial["n(feature)"] > 0
    assert_rows_agree(serial, rows[-1], names)


@pytest.mark.parametrize("options, words", [
    (EMESH + ["-featureAngle", "40"], ["Both features and featureAngle"]),
    (["-features", "(noSuch.eMesh)"], ["noSuch.eMesh", "motorBike.eMesh",
                                       "surfaceFeatureExtract"]),
    (["-featureDistance", "0.2"], ["featureDistance", "not given"]),
    (EMESH + ["-featureDistance", "0"], ["featureDistance 0", "> 0"]),
])
def test_bad_feature_entries(motorbike, env, options, words):
    """One criterion at a time, a missing file (the edge files there
    listed), a tolerance without files or not positive: a FatalIOError at
    construction."""
    code, out = run(["patchCurvature", "-patches", MOTORBIKE, "-noWriteFields",
                     *options], motorbike, env, check=False)
    assert code != 0 and "FOAM FATAL IO ERROR" in out
    for word in words:
        assert word in out, (word, out[-1500:])


@pytest.mark.parametrize("estimator", [[], ["-estimator", "fitted"]],
                         ids=["blended", "fitted"])
def test_snapped_wall_per_point_in_parallel(motorbike, env, tmp_path,
                                            estimator):
    """mpirun -np 2 cut across the snapped motorBike (simple along x):
    every wall point's H and total curvature equal the serial ones to
    1e-12 of their magnitude (at least 1), the same samples in the same
    order on either side of the cut (the .eMesh features excluded), and
    reconstructPar gives every wall point its value (a point on the cut
    whose wall faces are all on the other processor has it on both)."""
    from foamcase import decompose, mpirun
    fields = ("pointH", "pointTotalCurvature")
    options = ["-patches", MOTORBIKE, *EMESH, "-excludeFeatures",
               "-fields", "(" + " ".join(fields) + ")", *estimator]
    case = os.path.join(str(tmp_path), "motorBike")
    shutil.copytree(motorbike, case)
    shutil.rmtree(os.path.join(case, "postProcessing"), ignore_errors=True)
    # The tutorial writes 6 digits in binary: the fields in full here
    control = os.path.join(case, "system", "controlDict")
    with open(control) as f:
        text = f.read()
    with open(control, "w") as f:
        f.write(re.sub(r"writeFormat\s+binary;", "writeFormat ascii;",
                       re.sub(r"writePrecision\s+6;", "writePrecision 17;",
                              text)))
    run(["patchCurvature", *options], case, env)
    n = None
    paths = [os.path.join(case, "0", "patchCurvature:" + f) for f in fields]
    serial = [read_internal_field(path, n) for path in paths]
    for path in paths:
        os.remove(path)
    decompose(case, 2, env)
    run(mpirun(2) + ["patchCurvature", *options, "-parallel"], case, env)
    run(["reconstructPar", "-withZero", "-fields",
         "(" + " ".join("patchCurvature:" + f for f in fields) + ")"],
        case, env)
    for name, path, before in zip(fields, paths, serial):
        after = read_internal_field(path, n)
        assert np.count_nonzero(before) > 2000
        scale = np.maximum(np.abs(before), 1.0)
        difference = np.abs(after - before) / scale
        worst = int(np.argmax(difference))
        assert difference.max() <= 1e-12, (name, worst, before[worst],
                                           after[worst])
