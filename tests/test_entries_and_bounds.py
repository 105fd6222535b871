# SPDX-License-Identifier: GPL-3.0-or-later
"""Every entry of the function object's dictionary is read, and a bound is
what users monitor.

- An entry that is neither the function object's own (its entries, the
  constraint's, the bound's) nor one of OpenFOAM v1912's function-object
  entries (type, libs, log, enabled, executeControl, writeControl, their
  intervals, timeStart, timeEnd, writePrecision, region, ...) is a
  FatalIOError naming it and listing the valid ones; a bound's value is
  checked.  Before, ``fooBar 1;`` and ``minRadius -0.5;`` were accepted
  without a word and changed nothing; ``region foo;`` was a warning, and
  the run went on without the function object.
- With a bound the log line and the .dat row carry the bound and the
  margin C - b; with a physical bound (minRadius, maxTotalCurvature) the
  faces and points above the limit are counted and marked by the fields
  aboveLimit and pointAboveLimit: the manufacturability check of a wall.
"""

import os
import re
import shutil

import numpy as np
import pytest

import surfaces
from foamcase import (dat_file, extruded_case, read_boundary, read_dat,
                      read_internal_field, read_patch_field, read_points, run)

R, r = 2.0, 1.0


@pytest.fixture(scope="module")
def torus(tmp_path_factory, env):
    """A 48 x 24 quad torus (R 2, r 1: k1 = 1, k2 from -1 on the inner
    equator to 1/3 on the outer one, so k1^2 + k2^2 from 1 to 2)."""
    return extruded_case(tmp_path_factory.mktemp("bounds"), "torus",
                         surfaces.torus_quads(48, 24, R, r), env)


def post_process(case, env, entries, check=True):
    """postProcess -func patchCurvature with these entries (a=b,c=d),
    after the outputs of the runs before are removed."""
    shutil.rmtree(os.path.join(case, "postProcessing"), ignore_errors=True)
    for name in os.listdir(os.path.join(case, "0")):
        if name.startswith("patchCurvature"):
            os.remove(os.path.join(case, "0", name))
    func = "patchCurvature(patches=(originalPatch)" + \
        "".join("," + e for e in entries) + ")"
    return run(["postProcess", "-func", func], case, env, check=check)


@pytest.mark.parametrize("entry, words", [
    ("fooBar=1", ["Unknown entry fooBar", "minRadius", "executeControl",
                  "writeInterval", "timeStart"]),
    ("minRadius=-0.5", ["minRadius -0.5 must be a finite number > 0"]),
    ("minRadius=0", ["minRadius 0 must be a finite number > 0"]),
    ("maxTotalCurvature=-1", ["maxTotalCurvature -1 must be a finite number > 0"]),
    ("relativeBound=-1", ["relativeBound -1 must be a finite number > 0"]),
    ("bound=-1", ["bound -1 must be a finite number >= 0",
                  "every aggregate is >= 0"]),
    ("biasCorrection=none", ["biasCorrection applies to the physical"]),
    ("minRadius=0.5,bound=1", ["takes one bound", "bound", "minRadius"]),
    # v1912's base class fails with a FatalError, which its
    # functionObjectList turned into a warning and a run without it
    ("region=foo", ["region foo is not a mesh of this case",
                    "valid regions", "region0"]),
])
def test_bad_entries_stop(torus, env, entry, words):
    """Each stops at construction with a FatalIOError that says what is
    wrong, and no constraint value is reported."""
    code, out = post_process(torus, env, [entry], check=False)
    assert code != 0
    assert "FOAM FATAL IO ERROR" in out, out[-2000:]
    assert "constraint value" not in out
    for word in words:
        assert word in out, (word, out[-2000:])


def test_openfoam_entries_are_accepted(torus, env):
    """The function-object entries of OpenFOAM v1912's base classes are
    not the function object's, and are not errors."""
    entries = ["log=yes", "enabled=yes", "executeControl=timeStep",
               "executeInterval=1", "writeControl=timeStep",
               "writeInterval=1", "timeStart=0", "timeEnd=10",
               "writePrecision=8", "writeToFile=yes", "useUserTime=yes",
               "region=region0"]
    _, out = post_process(torus, env, entries)
    assert "constraint value" in out


def dat_row(case):
    rows, _ = read_dat(dat_file(case))
    return rows[-1]


def test_fixed_and_relative_bounds(torus, env):
    """bound b: the .dat row has b and C - b; relativeBound 0.9: b is 0.9
    times the first value (here the only one), the margin 0.1 C.  Without
    a bound the columns are not there."""
    post_process(torus, env, [])
    plain = dat_row(torus)
    assert "bound" not in plain and "margin" not in plain
    value = plain["constraint"]

    _, out = post_process(torus, env, ["bound=1.25"])
    row = dat_row(torus)
    assert row["bound"] == 1.25
    assert row["margin"] == pytest.approx(value - 1.25, rel=1e-12)
    assert "bound = 1.25, margin = " in out

    post_process(torus, env, ["relativeBound=0.9"])
    row = dat_row(torus)
    assert row["bound"] == pytest.approx(0.9 * value, rel=1e-12)
    assert row["margin"] == pytest.approx(0.1 * value, rel=1e-12)


def patch_faces(case, patch="originalPatch"):
    """The point labels of the faces of a patch, in the patch's order."""
    n, start = read_boundary(case)[patch]
    with open(os.path.join(case, "constant", "polyMesh", "faces")) as f:
        text = f.read()
    body = text[text.index("(", text.index("}", text.index("FoamFile"))):]
    faces = re.findall(r"\d+\(([^()]*)\)", body)
    return [np.array(f.split(), dtype=int) for f in faces[start:start + n]]


def exact_total_curvature(points):
    c = surfaces.torus_curvature(points, R, r)
    return c["total"]


def test_physical_bound_marks_the_wall_above_it(torus, env):
    """minRadius 1/sqrt(1.5): kappa_max = 1.5, which the torus exceeds on
    its inner side (|k2| > 0.707).  The fields mark every face and point
    whose exact total curvature is above 1.5 by more than 0.02, twice the
    estimate's error there (the default's largest total-curvature error
    over the points of exact value 1.3 to 1.7 is 9.4e-3 on this torus),
    and none below it by as much; the .dat row counts them
    and has the margin C (1 - kappa_max/M), > 0.  minRadius 0.5 (kappa_max
    4): nothing is above, the margin is C (1 - 4/M) < 0."""
    _, out = post_process(torus, env, [f"minRadius={1 / 1.5 ** 0.5!r}"])
    row = dat_row(torus)
    assert row["margin"] > 0
    assert row["margin"] == pytest.approx(row["constraint"] - row["bound"],
                                          rel=1e-12)
    assert "above the limit:" in out

    points = read_points(torus)
    n = len(surfaces.torus_quads(48, 24).points)
    written = os.listdir(os.path.join(torus, "0"))
    face_name = [f for f in written if f.endswith(":aboveLimit")]
    point_name = [f for f in written if f.endswith(":pointAboveLimit")]
    assert len(face_name) == 1 and len(point_name) == 1, written
    face_marks = read_patch_field(os.path.join(torus, "0", face_name[0]))
    point_marks = read_internal_field(
        os.path.join(torus, "0", point_name[0]), len(points))[:n]
    exact = exact_total_curvature(points[:n])
    assert np.all(point_marks[exact > 1.52] == 1)
    assert np.all(point_marks[exact < 1.48] == 0)
    assert row["nPointsAboveLimit"] == np.count_nonzero(point_marks)

    # The face value is the mean of its points' (section 6.2)
    faces = patch_faces(torus)
    face_exact = np.array([exact_total_curvature(points[f]).mean()
                           for f in faces])
    assert len(face_marks) == len(faces)
    assert np.all(face_marks[face_exact > 1.52] == 1)
    assert np.all(face_marks[face_exact < 1.48] == 0)
    assert row["nFacesAboveLimit"] == np.count_nonzero(face_marks)
    assert 0 < row["nFacesAboveLimit"] < len(faces)

    post_process(torus, env, ["minRadius=0.5"])
    row = dat_row(torus)
    assert row["nFacesAboveLimit"] == 0 and row["nPointsAboveLimit"] == 0
    assert row["margin"] < 0


def test_limit_fields_need_a_physical_bound(torus, env):
    """aboveLimit selected without minRadius or maxTotalCurvature is an
    error that says what to give."""
    code, out = post_process(torus, env, ["fields=(H aboveLimit)"],
                             check=False)
    assert code != 0
    assert "give minRadius or maxTotalCurvature" in out, out[-2000:]
