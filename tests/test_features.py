# SPDX-License-Identifier: GPL-3.0-or-later
"""Sharp edges inside a wall (issue 7, part 6): points where the wall
creases by more than featureAngle (default 30 degrees, as snappyHexMesh's)
are flagged 'feature', and excludeFeatures keeps them out of the
constraint value (the thesis's section 6.2 recommends such a filter: at a
crease the discrete curvature grows without bound under refinement).

Cases: tutorials/bumpChannel's floor and bump, which meet at x = 1 and
x = 2 at a crease of asin(0.5/R) = 33.4 degrees (R = 0.908); the stock
pitzDaily, whose step has two right-angled corners.

Features from the geometry (issue 15, item 3): the stock motorBike
snapped at surface level (3 4) (foamcase.snapped_motorbike), whose wall
(2459 points) is coarser than its geometry (20867 .eMesh edges): the
mesh's 30-degree test flags most of it, the entry features
(motorBike.eMesh) the points within featureDistance (0.1) of the mean
length of their edges of an edge, counted as Test-featureEdgeDistance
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
                      read_internal_field, read_points, run)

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
    with it, fewer than half as many, exactly the points
    Test-featureEdgeDistance finds within 0.1 of their mean edge length on
    the extracted wall, also through surfaceCurvature -features; the
    constraint value only changes where the features are excluded.  The
    cotangent estimator (SGAC), which excludes no point of this wall, so
    that the counts add up (the default leaves one point without a value,
    a feature point: degenerate)."""
    mesh = last_row(motorbike, env, "-patches", MOTORBIKE, *THESIS)
    geometry = last_row(motorbike, env, "-patches", MOTORBIKE, *EMESH,
                        *THESIS)
    points = mesh["nIncludedPoints"]
    assert mesh["n(feature)"] > 0.6 * points
    assert 0 < geometry["n(feature)"] < 0.5 * mesh["n(feature)"]
    assert geometry["constraint"] == mesh["constraint"]
    with open(dat_file(motorbike)) as f:
        assert "features    : within featureDistance 0.1 of the edges of " \
            "(motorBike.eMesh)" in f.read()

    eMesh = os.path.join("constant", "triSurface", "motorBike.eMesh")
    _, out = run(["Test-featureEdgeDistance", eMesh, "-surface", "wall.obj",
                  "-relative", "(0.1)"], motorbike, env)
    within = re.search(r"within 0.1 x mean edge length: (\d+)", out)
    assert within, out
    assert geometry["n(feature)"] == int(within.group(1))
    _, out = run(["surfaceCurvature", "wall.obj", "-features", f"({eMesh})"],
                 motorbike, env)
    flagged = out.split("Flagged points:")[1].split()
    assert int(flagged[flagged.index("feature") + 1]) == \
        geometry["n(feature)"]

    excluded = last_row(motorbike, env, "-patches", MOTORBIKE, *EMESH,
                        *THESIS, "-excludeFeatures")
    assert excluded["nIncludedPoints"] == points - geometry["n(feature)"]
    assert excluded["constraint"] != mesh["constraint"]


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
