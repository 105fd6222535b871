# SPDX-License-Identifier: GPL-3.0-or-later
"""The function object across an edit of a running case's controlDict
(runTimeModifiable) and across a restart.

The case is the stock pitzDaily (simpleFoam, 8 iterations).  The edit is
made by the run itself, so that it comes at a known step: OpenFOAM's
timeActivatedFileUpdate copies system/controlDict.edited over
system/controlDict at time 3, and the run reads the changed file at the
next step (the controlDict's modification time is set an hour back
before the run, beyond v1912's fileModificationSkew of 10 s; a
systemCall would not do: CI runs as root, for whom v1912 refuses it).  A helper made the same
edits by hand during bumpChannel runs: a new bound and other patches left
the .dat header of the old configuration over rows of 40 columns where
it names 36 (curvaturePlot history then failed), and a misspelt entry
stopped the solver 245 iterations after its last write.  relativeBound's
C_0 was taken again at a restart (movingSphere: the bound 0.02719 of the
restart's first value against 0.02123 of the run's, and the margin's sign
turned).
"""

import glob
import os
import shutil
import subprocess
import time

import numpy as np
import pytest

from foamcase import REPO_DIR, read_boundary, read_dat, run

END = 8
EDIT_AT = 3
PLOT = os.path.join(REPO_DIR, "bin", "curvaturePlot")

CURVATURE = """
    curvature
    {{
        type            patchCurvature;
        libs            (curvature);
        patches         {patches};
        {extra}
        executeControl  timeStep;
        writeControl    writeTime;
    }}
"""

EDIT = f"""
    edit
    {{
        type            timeActivatedFileUpdate;
        libs            (utilityFunctionObjects);
        fileToUpdate    "<system>/controlDict";
        timeVsFile      (({EDIT_AT} "<system>/controlDict.edited"));
    }}
"""


def control_dict(text, patches, extra="", end=END, write=END, edit=True):
    """pitzDaily's controlDict with the curvature function object (and
    the edit) in place of its functions."""
    head = text[:text.index("functions")]
    for old, new in (("endTime         2000;", f"endTime         {end};"),
                     ("writeInterval   100;", f"writeInterval   {write};")):
        assert old in head, old
        head = head.replace(old, new)
    return (head + "functions\n{" + CURVATURE.format(patches=patches,
                                                     extra=extra)
            + (EDIT if edit else "") + "}\n")


@pytest.fixture(scope="module")
def pitzDaily(tmp_path_factory, env):
    """The stock pitzDaily's mesh."""
    case = str(tmp_path_factory.mktemp("liveEdits") / "pitzDaily")
    shutil.copytree(os.path.join(env["FOAM_TUTORIALS"], "incompressible",
                                 "simpleFoam", "pitzDaily"), case)
    run(["blockMesh"], case, env)
    return case


def edited_run(pitzDaily, tmp_path, env, before, after):
    """A copy of the case run to END with the entries `before`, edited to
    `after` at EDIT_AT: (case, log)."""
    case = str(tmp_path / "case")
    shutil.copytree(pitzDaily, case)
    control = os.path.join(case, "system", "controlDict")
    with open(control) as f:
        text = f.read()
    with open(control + ".edited", "w") as f:
        f.write(control_dict(text, *after))
    with open(control, "w") as f:
        f.write(control_dict(text, *before))
    past = time.time() - 3600
    os.utime(control, (past, past))
    _, log = run(["simpleFoam"], case, env, timeout=300)
    return case, log


def dat_files(case):
    return sorted(glob.glob(os.path.join(case, "postProcessing", "curvature",
                                         "*", "patchCurvature*.dat")),
                  key=lambda f: float(os.path.basename(os.path.dirname(f))))


def header(path):
    with open(path) as f:
        return [line for line in f if line.startswith("#")]


def test_an_edit_of_the_columns_starts_a_new_file(pitzDaily, tmp_path, env):
    """Edited from both walls without a bound to lowerWall with minRadius
    (two columns of the bound, two of the faces and points above it): the
    rows before the edit stay in 0/ under their header, those after it go
    to a file of their own in the folder of the edit's time, under the
    new header; curvaturePlot history joins them (one row per time, the
    bound from the edit on) and curvaturePlot wall draws lowerWall, the
    latest fields' patch, not the first header's two."""
    case, log = edited_run(pitzDaily, tmp_path, env,
                           ("(lowerWall upperWall)",),
                           ("(lowerWall)", "minRadius 0.01;"))
    assert "the entries changed at time" in log, log[-3000:]
    first, second = dat_files(case)
    assert os.path.dirname(first).endswith(os.sep + "0")
    edit_time = float(os.path.basename(os.path.dirname(second)))
    assert edit_time == EDIT_AT
    assert any("Patches" in h and "2(upperWall lowerWall)" in h
               for h in header(first))
    assert any('"none"' in h for h in header(first) if "bound" in h)
    assert any("1(lowerWall)" in h for h in header(second))
    rows_before, names_before = read_dat(first)
    rows_after, names_after = read_dat(second)
    assert "bound" not in names_before and "bound" in names_after
    assert len(names_after) == len(names_before) + 4
    # (read at the end of the step, so the folder is that step's, as a
    # restart's: the new rows begin with the next)
    edit = int(edit_time)
    assert [r["Time"] for r in rows_before] == list(range(1, edit + 1))
    assert [r["Time"] for r in rows_after] == list(range(edit + 1, END + 1))

    data = tmp_path / "history.csv"
    proc = subprocess.run([PLOT, "history", case, "-o", tmp_path / "h.png",
                           "--data", data], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    with open(data) as f:
        names = f.readline().strip().split(",")
    rows = np.loadtxt(data, delimiter=",", skiprows=1, ndmin=2)
    assert list(rows[:, 0]) == list(range(1, END + 1))
    bound = rows[:, names.index("bound")]
    assert np.all(np.isnan(bound[:edit]))
    assert np.all(np.isfinite(bound[edit:]))

    data = tmp_path / "wall.csv"
    proc = subprocess.run([PLOT, "wall", case, "-o", tmp_path / "w.png",
                           "--data", data], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    faces = np.loadtxt(data, delimiter=",", skiprows=1, ndmin=2)
    assert len(faces) == read_boundary(case)["lowerWall"][0]


def test_a_misspelt_entry_keeps_the_running_configuration(pitzDaily,
                                                          tmp_path, env):
    """estimatr for estimator, written during the run: one warning that
    names it and the entry it is close to, and the solver runs on to its
    end with the entries it had; no new .dat file, the same constraint
    value at every step (the wall does not move)."""
    case, log = edited_run(pitzDaily, tmp_path, env,
                           ("(lowerWall upperWall)",),
                           ("(lowerWall upperWall)", "estimatr cotangent;"))
    assert log.count("the edited entries are not valid") == 1, log[-3000:]
    assert "did you mean estimator?" in log
    assert log.rstrip().endswith("End")
    files = dat_files(case)
    assert len(files) == 1
    rows, _ = read_dat(files[0])
    assert [r["Time"] for r in rows] == list(range(1, END + 1))
    values = {r["constraint"] for r in rows}
    assert len(values) == 1, values


def test_relativeBound_keeps_its_initial_value_across_a_restart(
        pitzDaily, tmp_path, env):
    """Run to 3 with relativeBound 2: the state at 3 holds C_0, the first
    value.  That C_0 is set to half of it, as if the wall had been another
    at the first evaluation, and the run continued to 6 (startFrom
    latestTime): the bound is 2 C_0 of the state, not twice the restart's
    first value.  Continued again to 9 on lowerWall alone, another
    configuration: there C_0 is taken anew."""
    case = str(tmp_path / "case")
    shutil.copytree(pitzDaily, case)
    control = os.path.join(case, "system", "controlDict")
    with open(control) as f:
        stock = f.read()

    def continue_to(end, patches):
        with open(control, "w") as f:
            text = control_dict(stock, patches, "relativeBound 2;", end=end,
                                write=3, edit=False)
            f.write(text.replace("startFrom       startTime;",
                                 "startFrom       latestTime;"))
        return run(["simpleFoam"], case, env, timeout=300)[1]

    continue_to(3, "(lowerWall upperWall)")
    state = os.path.join(case, "3", "uniform", "functionObjects",
                         "functionObjectProperties")
    with open(state) as f:
        text = f.read()
    rows, _ = read_dat(dat_files(case)[0])
    first = rows[0]["constraint"]
    assert rows[0]["bound"] == pytest.approx(2 * first, rel=1e-14)
    entry = next(line for line in text.split("\n")
                 if line.strip().startswith("initialValue "))
    assert float(entry.split()[1].rstrip(";")) == pytest.approx(first,
                                                                rel=1e-14)
    with open(state, "w") as f:
        f.write(text.replace(entry, f"    initialValue {first / 2!r};"))

    log = continue_to(6, "(lowerWall upperWall)")
    assert "relativeBound of the initial value" in log
    rows, _ = read_dat(dat_files(case)[-1])
    assert [r["Time"] for r in rows] == [4, 5, 6]
    for r in rows:
        assert r["bound"] == pytest.approx(first, rel=1e-14)

    continue_to(9, "(lowerWall)")
    rows, _ = read_dat(dat_files(case)[-1])
    assert [r["Time"] for r in rows] == [7, 8, 9]
    assert rows[0]["bound"] == pytest.approx(2 * rows[0]["constraint"],
                                             rel=1e-14)
    assert rows[0]["constraint"] != pytest.approx(first, rel=1e-6)
