# SPDX-License-Identifier: GPL-3.0-or-later
"""The patchCurvature utility after a run: -result, and
one warning before it replaces fields another configuration wrote.

The case is the stock pitzDaily (simpleFoam, 3 iterations, written at 3)
with two instances in controlDict, as a user writes them:
``#includeFunc patchCurvature`` (every wall: lowerWall and upperWall,
fields patchCurvature:H, ...) and ``#includeFunc patchCurvature(lowerWall)``
(fields patchCurvature(lowerWall):H, ...).  The utility's instance is
named patchCurvature too, so run after with ``-patches '(lowerWall)'`` it
replaces the first instance's fields; before this change it did so
silently.  The fields carry the configuration that made them as their
header's note (curvatureReport::configuration), which the utility reads
before writing.
"""

import os
import re
import shutil

import numpy as np
import pytest

from foamcase import dat_file, decompose, read_dat, read_patch_field, run

TIME = "3"
REPLACING = "replacing the fields"


def note(path):
    """The note of a field file's header."""
    with open(path) as f:
        header = f.read(2000)
    match = re.search(r'note\s+"([^"]*)";', header)
    return match.group(1) if match else None


@pytest.fixture(scope="module")
def pitzDaily(tmp_path_factory, env):
    """The stock pitzDaily run for 3 iterations with the two instances."""
    case = str(tmp_path_factory.mktemp("replacing") / "pitzDaily")
    shutil.copytree(os.path.join(env["FOAM_TUTORIALS"], "incompressible",
                                 "simpleFoam", "pitzDaily"), case)
    control = os.path.join(case, "system", "controlDict")
    with open(control) as f:
        text = f.read()
    for old, new in (("endTime         2000;", f"endTime         {TIME};"),
                     ("writeInterval   100;", f"writeInterval   {TIME};"),
                     ("    #includeFunc streamlines",
                      "    #includeFunc patchCurvature\n"
                      "    #includeFunc patchCurvature(lowerWall)")):
        assert old in text, old
        text = text.replace(old, new)
    with open(control, "w") as f:
        f.write(text)
    run(["blockMesh"], case, env)
    run(["simpleFoam"], case, env, timeout=300)
    return case


def field(case, name, time=TIME):
    return os.path.join(case, time, name)


def test_run_writes_its_configuration(pitzDaily):
    """Each instance's fields say which patches, estimator and aggregate
    made them."""
    both = note(field(pitzDaily, "patchCurvature:H"))
    lower = note(field(pitzDaily, "patchCurvature(lowerWall):pointH"))
    # the template's estimator, the default
    assert both.startswith("patches 2(upperWall lowerWall), blend of jet")
    assert lower.startswith("patches 1(lowerWall), blend of jet")
    for words in ("area scheme voronoi",
                  "aggregate area-weighted L^3 mean over faces",
                  "featureAngle 30"):
        assert words in both and words in lower


def test_utility_with_the_same_configuration_is_quiet(pitzDaily, env,
                                                      tmp_path):
    """The utility with the run's configuration (every wall) writes the
    same fields without a warning."""
    case = str(tmp_path / "same")
    shutil.copytree(pitzDaily, case)
    before = read_patch_field(field(case, "patchCurvature:H"), "lowerWall")
    _, out = run(["patchCurvature", "-latestTime"], case, env)
    assert REPLACING not in out
    after = read_patch_field(field(case, "patchCurvature:H"), "lowerWall")
    np.testing.assert_array_equal(before, after)


def test_result_keeps_the_run_fields(pitzDaily, env, tmp_path):
    """-result lowerOnly: fields lowerOnly:H, ... and the rows in
    postProcessing/lowerOnly; the run's fields untouched (the same bytes),
    no warning; its lowerWall values are those of the run's own lowerWall
    instance (the same mesh and settings: the same written digits)."""
    case = str(tmp_path / "result")
    shutil.copytree(pitzDaily, case)
    with open(field(case, "patchCurvature:H")) as f:
        before = f.read()
    _, out = run(["patchCurvature", "-patches", "(lowerWall)", "-latestTime",
                  "-result", "lowerOnly"], case, env)
    assert REPLACING not in out
    with open(field(case, "patchCurvature:H")) as f:
        assert f.read() == before
    assert note(field(case, "lowerOnly:H")).startswith("patches 1(lowerWall)")
    np.testing.assert_array_equal(
        read_patch_field(field(case, "lowerOnly:H"), "lowerWall"),
        read_patch_field(field(case, "patchCurvature(lowerWall):H"),
                         "lowerWall"))
    rows, _ = read_dat(dat_file(case, "lowerOnly"))
    assert [r["Time"] for r in rows] == [float(TIME)]


def test_replacing_another_configuration_warns_once(pitzDaily, env,
                                                    tmp_path):
    """The issue's case: the utility on lowerWall only, named as the run's
    instance, over every time (0, where nothing was written, and 3):
    one warning, at 3, naming the field, the run's configuration (both
    walls) and its own; the fields are then the utility's (upperWall
    zero, the note its own)."""
    case = str(tmp_path / "replace")
    shutil.copytree(pitzDaily, case)
    _, out = run(["patchCurvature", "-patches", "(lowerWall)"], case, env)
    assert out.count(REPLACING) == 1, out[-3000:]
    warning = out[out.index(REPLACING) - 200:]
    warning = " ".join(warning[:warning.index("Not repeated")].split())
    assert f"at time {TIME}" in warning
    assert "patchCurvature:H, ... in 3, which another configuration wrote" \
        in warning
    assert "has the note: patches 2(upperWall lowerWall)" in warning
    assert "these are of: patches 1(lowerWall)" in warning
    assert "-result" in warning
    assert note(field(case, "patchCurvature:H")).startswith(
        "patches 1(lowerWall)")
    upper = read_patch_field(field(case, "patchCurvature:H"), "upperWall",
                             size=1)
    assert np.all(upper == 0)


def test_file_without_a_note(pitzDaily, env, tmp_path):
    """A field file without a note (decomposePar, reconstructPar,
    mapFields and refineHexMesh write fields again without their notes;
    or an older libcurvature, or written by hand) warns once, and says
    that it has no note rather than that another configuration wrote
    it."""
    case = str(tmp_path / "noNote")
    shutil.copytree(pitzDaily, case)
    path = field(case, "patchCurvature:H")
    with open(path) as f:
        text = f.read()
    with open(path, "w") as f:
        f.write(re.sub(r'\n\s*note\s+"[^"]*";', "", text, count=1))
    assert note(path) is None
    _, out = run(["patchCurvature", "-latestTime"], case, env)
    assert out.count(REPLACING) == 1
    warning = " ".join(out.split())
    assert "whose files carry no configuration (patchCurvature:H has no" \
        " note: a utility that rewrites fields" in warning
    assert "reconstructPar" in warning
    assert "another configuration wrote" not in warning


def test_fields_reconstructPar_wrote(pitzDaily, env, tmp_path):
    """decomposePar and reconstructPar write the run's fields again
    without their notes: the utility with the run's own configuration
    then warns that the files carry none, not that another configuration
    wrote them, and writes the values the files had."""
    case = str(tmp_path / "reconstructed")
    shutil.copytree(pitzDaily, case)
    path = field(case, "patchCurvature:H")
    before = read_patch_field(path, "lowerWall")
    decompose(case, 2, env)      # the dictionary, and time 0
    run(["decomposePar", "-force", "-time", TIME], case, env)
    shutil.rmtree(os.path.join(case, TIME))
    run(["reconstructPar", "-time", TIME], case, env)
    assert note(path) is None
    _, out = run(["patchCurvature", "-time", TIME], case, env)
    assert out.count(REPLACING) == 1, out[-3000:]
    warning = " ".join(out.split())
    assert "whose files carry no configuration" in warning
    assert "another configuration wrote" not in warning
    assert note(path).startswith("patches 2(upperWall lowerWall)")
    np.testing.assert_allclose(read_patch_field(path, "lowerWall"), before,
                               rtol=1e-12, atol=0)
