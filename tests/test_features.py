# SPDX-License-Identifier: GPL-3.0-or-later
"""Sharp edges inside a wall (issue 7, part 6): points where the wall
creases by more than featureAngle (default 30 degrees, as snappyHexMesh's)
are flagged 'feature', and excludeFeatures keeps them out of the
constraint value (the thesis's section 6.2 recommends such a filter: at a
crease the discrete curvature grows without bound under refinement).

Cases: tutorials/bumpChannel's floor and bump, which meet at x = 1 and
x = 2 at a crease of asin(0.5/R) = 33.4 degrees (R = 0.908); the stock
pitzDaily, whose step has two right-angled corners.
"""

import os
import shutil

import numpy as np
import pytest

from foamcase import (REPO_DIR, dat_file, read_boundary, read_dat,
                      read_internal_field, read_points, run)

FEATURE = 1 << 11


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


def test_features_in_parallel(channel, env, tmp_path):
    """Cut into 3 along x (simple), the crease lines x = 1 and x = 2 lie on
    the processor boundaries: their edges are judged from both faces
    (the sums over the edge's copies) and the .dat row is the serial one."""
    from foamcase import assert_rows_agree, decompose, mpirun
    case = os.path.join(str(tmp_path), "channel")
    shutil.copytree(channel, case)
    options = ["-patches", "(floor bump)", "-excludeFeatures"]
    serial = last_row(case, env, *options)
    shutil.rmtree(os.path.join(case, "postProcessing"))
    decompose(case, 3, env)
    run(mpirun(3) + ["patchCurvature", *options, "-parallel"], case, env)
    rows, names = read_dat(dat_file(case))
    assert rows[-1]["n(feature)"] == 12
    assert_rows_agree(serial, rows[-1], names)
