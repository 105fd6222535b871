# SPDX-License-Identifier: GPL-3.0-or-later
"""bin/curvaturePlot: pictures of a run's constraint
and flag counts per time, and of the wall coloured by total curvature.

The run is tutorials/movingSphere in a short form (n = 4, the wall's
radius changes in time, so the constraint does), with writeVtk yes, in
two pieces as a restart makes them: 0 to 0.6, then from 0.5 to 1 with p = 4
instead of 3, so postProcessing/curvature has the folders 0 and 0.5 and
their rows overlap at 0.55 and 0.6.  (v1912's timeVaryingMappedFixedValue
cannot re-read the pointDisplacement it wrote, so the second piece starts
from 0.orig at time 0.5; the wall's points are prescribed, so its
geometry is the restart's.)  The numbers a picture shows are read back
from the command's --data file and compared with the .dat files, the
fields and the .vtp read by the tests' own readers (foamcase).  The .vtp
holds 17 significant digits (Float64), as the csv does: values from a .vtp
agree with the csv exactly, with the fields to their 12 digits
(writePrecision 12 of the tutorial: FIELD_DIGITS relative) and with the
.dat's statistics to their 7 (DAT_DIGITS); the others exactly.
"""

import os
import shutil
import struct
import subprocess

import numpy as np
import pytest

import surfaces
from foamcase import REPO_DIR, read_dat, read_patch_field, run

PLOT = os.path.join(REPO_DIR, "bin", "curvaturePlot")
#: The relative rounding of the tutorial's fields (writePrecision 12)
FIELD_DIGITS = 1e-11
#: The relative rounding of the .dat's statistics (7 significant digits)
DAT_DIGITS = 5e-7

TIMES = [f"{0.05 * k:.2f}".rstrip("0").rstrip(".") for k in range(22)]


def curvature_plot(*args, cwd=None):
    proc = subprocess.run([PLOT, *map(str, args)], capture_output=True,
                          text=True, timeout=120, cwd=cwd)
    return proc.returncode, proc.stdout + proc.stderr


def png_size(path):
    """Width and height from the PNG's IHDR chunk."""
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n" and head[12:16] == b"IHDR"
    return struct.unpack(">II", head[16:24])


def read_data(path):
    with open(path) as f:
        names = f.readline().strip().split(",")
    return names, np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


@pytest.fixture(scope="module")
def moving_run(tmp_path_factory, env):
    case = str(tmp_path_factory.mktemp("curvaturePlot") / "movingSphere")
    shutil.copytree(os.path.join(REPO_DIR, "tutorials", "movingSphere"), case)
    with open(os.path.join(REPO_DIR, "tutorials", "sphere", "system",
                           "blockMeshDict")) as f:
        mesh = f.read()
    with open(os.path.join(case, "system", "blockMeshDict"), "w") as f:
        f.write(mesh.replace("n    10;", "n    4;"))
    control = os.path.join(case, "system", "controlDict")
    with open(control) as f:
        text = f.read()
    assert "writeFields     yes;" in text and "endTime         1;" in text
    text = text.replace("writeFields     yes;",
                        "writeFields     yes;\n        writeVtk yes;")

    def set_control(**entries):
        body = text
        for key, value in entries.items():
            body = body.replace(f"{key:16s}", f"{key:16s}{value}; //", 1)
        with open(control, "w") as f:
            f.write(body)

    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    run(["blockMesh"], case, env)
    run(["python3", "movingSphere.py", "boundaryData", ".", *TIMES], case,
        env)
    set_control(endTime="0.6")
    run(["moveDynamicMesh"], case, env)
    assert os.path.isfile(os.path.join(
        case, "postProcessing", "curvature", "0.5", "patchCurvature.vtp"))

    # The second piece, from 0.5 (see the module's docstring)
    shutil.rmtree(os.path.join(case, "0.5"))
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0.5"))
    text = text.replace("p               3;", "p               4;")
    set_control(startTime="0.5")
    run(["moveDynamicMesh"], case, env)
    return case


def test_history_joins_a_restart(moving_run, tmp_path):
    """The PNG has the size asked for; the rows plotted are those of the
    folder 0 up to 0.5 and of the folder 0.5 after it (its p = 4 values
    replace the p = 3 ones at 0.55 and 0.6), each time once, every column
    exactly the .dat's (--data writes 17 digits)."""
    png, data = tmp_path / "run.png", tmp_path / "run.csv"
    code, out = curvature_plot("history", moving_run, "-o", png,
                               "--size", "900x600", "--data", data)
    assert code == 0, out
    assert png_size(png) == (900, 600)

    base = os.path.join(moving_run, "postProcessing", "curvature")
    first, names = read_dat(os.path.join(base, "0", "patchCurvature.dat"))
    second, _ = read_dat(os.path.join(base, "0.5", "patchCurvature.dat"))
    assert [r["Time"] for r in first][-1] == pytest.approx(0.6)
    assert second[0]["Time"] == pytest.approx(0.55)
    assert second[0]["constraint"] != pytest.approx(first[10]["constraint"],
                                                    rel=1e-3)
    expected = [r for r in first if r["Time"] <= 0.5 + 1e-9] + second

    columns, rows = read_data(data)
    assert columns == names
    assert len(rows) == len(expected) == 20
    assert np.all(np.diff(rows[:, 0]) > 0)
    for row, reference in zip(rows, expected):
        assert list(row) == [reference[n] for n in names]


def test_restart_with_another_time_step(moving_run, tmp_path):
    """A restart at 0.5 whose rows are 0.55, 0.65, ... (every other row of
    the real one, as a restart with twice the time step makes them): the
    earlier run's rows after 0.5 (0.6) are dropped although the restart
    has no row at their time."""
    base = os.path.join(moving_run, "postProcessing", "curvature")
    copy = tmp_path / "curvature"
    for time in ("0", "0.5"):
        os.makedirs(copy / time)
        with open(os.path.join(base, time, "patchCurvature.dat")) as f:
            lines = f.readlines()
        header = [l for l in lines if l.startswith("#")]
        rows = [l for l in lines if not l.startswith("#")]
        with open(copy / time / "patchCurvature.dat", "w") as f:
            f.writelines(header + (rows[::2] if time == "0.5" else rows))
    data = tmp_path / "run.csv"
    code, out = curvature_plot("history", copy, "-o", tmp_path / "run.png",
                               "--data", data)
    assert code == 0, out
    times = read_data(data)[1][:, 0]
    expected = [0.05 * k for k in range(1, 11)] + [0.55, 0.65, 0.75, 0.85,
                                                    0.95]
    np.testing.assert_allclose(times, expected, rtol=1e-12)


def test_history_sources(moving_run, tmp_path):
    """The function object's folder gives what the case gives; one .dat
    file gives its own rows only; --name picks the function object."""
    def rows(source, *options):
        data = tmp_path / "data.csv"
        code, out = curvature_plot("history", source, "-o",
                                   tmp_path / "p.png", "--data", data,
                                   *options)
        assert code == 0, out
        return read_data(data)[1]

    base = os.path.join(moving_run, "postProcessing", "curvature")
    whole = rows(moving_run)
    assert np.array_equal(rows(base), whole)
    assert np.array_equal(rows(moving_run, "--name", "curvature"), whole)
    first = rows(os.path.join(base, "0", "patchCurvature.dat"))
    assert len(first) == 12 and first[-1, 0] == pytest.approx(0.6)


def test_second_run_from_the_same_time(moving_run, tmp_path):
    """A second run from time 0 (the utility after a run, or a run done
    again) writes patchCurvature_0.dat beside patchCurvature.dat, as
    OpenFOAM's writeFile does: its rows replace the first file's, and
    the rows of the restart at 0.5 follow."""
    base = os.path.join(moving_run, "postProcessing", "curvature")
    copy = tmp_path / "curvature"
    shutil.copytree(base, copy)
    first = os.path.join(copy, "0", "patchCurvature.dat")
    with open(first) as f:
        lines = f.readlines()
    header = [line for line in lines if line.startswith("#")]
    rows = [line.split() for line in lines if not line.startswith("#")]
    again = [[r[0], repr(2 * float(r[1]))] + r[2:] for r in rows[:4]]
    second = os.path.join(copy, "0", "patchCurvature_0.dat")
    with open(second, "w") as f:
        f.writelines(header + ["\t".join(r) + "\n" for r in again])
    stamp = os.path.getmtime(first) + 10
    os.utime(second, (stamp, stamp))
    data = tmp_path / "run.csv"
    code, out = curvature_plot("history", copy, "-o", tmp_path / "run.png",
                               "--data", data)
    assert code == 0, out
    names, plotted = read_data(data)
    restart, _ = read_dat(os.path.join(copy, "0.5", "patchCurvature.dat"))
    assert len(plotted) == len(again) + len(restart)
    constraint = plotted[:, names.index("constraint")]
    np.testing.assert_array_equal(constraint[:len(again)],
                                  [float(r[1]) for r in again])
    np.testing.assert_array_equal(constraint[len(again):],
                                  [r["constraint"] for r in restart])


def test_title_names_groups_or_a_count():
    """The history's title: the header's patch groups where they cover
    whole groups (the 63 motorBike patches are motorBikeGroup), at most
    four names and a count otherwise, the names of a few patches as
    they are."""
    import importlib.util
    spec = importlib.util.spec_from_file_location(
        "curvaturePlots", os.path.join(REPO_DIR, "tutorials", "scripts",
                                       "curvaturePlots.py"))
    plots = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(plots)
    bike = " ".join(f"motorBike_part{i}" for i in range(63))
    assert plots.short_patch_list(
        {"Patches": f"63({bike})", "patchGroups": "1(motorBikeGroup)"}) \
        == "motorBikeGroup (63 patches)"
    assert plots.short_patch_list({"Patches": f"63({bike})"}) == \
        "motorBike_part0 motorBike_part1 motorBike_part2 motorBike_part3" \
        " ... (63 patches)"
    assert plots.short_patch_list({"Patches": "2(floor bump)",
                                   "patchGroups": "2(floor bump)"}) == \
        "patches floor bump"
    assert plots.short_patch_list({"Patches": "1(bump)"}) == "patch bump"


def test_title_of_a_run(moving_run):
    """The history's title from a run's .dat header: the patch and the
    aggregate as the header describes it, with its p (the header has no
    entry of its own for p: the title read one and showed 'p nan')."""
    import importlib.util
    spec = importlib.util.spec_from_file_location(
        "curvaturePlots", os.path.join(REPO_DIR, "tutorials", "scripts",
                                       "curvaturePlots.py"))
    plots = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(plots)
    header = plots.read_dat_header(os.path.join(
        moving_run, "postProcessing", "curvature", "0", "patchCurvature.dat"))
    assert plots.history_title(header) == \
        "patch walls, p-norm, p = 3, over faces"


def test_wall_from_vtp_and_fields(moving_run, tmp_path, env):
    """At time 0.25 the case's field curvature:totalCurvature, plotted, is
    the field's values read by foamcase (exactly), and so are the .vtp's
    face values (to the field's 12 digits: the .vtp has 17); the largest
    point value of the .vtp is the .dat's max(totalCurvature) at 0.25 (to
    its 7 digits); the face centres of both are the moved wall's."""
    vtp = os.path.join(moving_run, "postProcessing", "curvature", "0.25",
                       "patchCurvature.vtp")
    field = read_patch_field(os.path.join(moving_run, "0.25",
                                          "curvature:totalCurvature"),
                             "walls")
    results = {}
    for source, options, rtol in ((vtp, [], FIELD_DIGITS),
                                  (moving_run, ["--time", "0.25"], 0)):
        png, data = tmp_path / "wall.png", tmp_path / "wall.csv"
        code, out = curvature_plot("wall", source, "-o", png, "--data", data,
                                   "--size", "640x480", *options)
        assert code == 0, out
        assert png_size(png) == (640, 480)
        names, rows = read_data(data)
        assert names[:3] == ["x", "y", "z"]
        assert names[3].endswith("totalCurvature")
        np.testing.assert_allclose(rows[:, 3], field, rtol=rtol, atol=0)
        results[source] = rows
    np.testing.assert_allclose(results[vtp][:, :3], results[moving_run][:, :3],
                               rtol=0, atol=3 * FIELD_DIGITS)
    radius = np.linalg.norm(results[vtp][:, :3], axis=1)
    assert radius.max() > 2.3   # R(0.25) = 2.4: the moved wall

    data = tmp_path / "points.csv"
    code, out = curvature_plot("wall", vtp, "--points", "-o",
                               tmp_path / "points.png", "--data", data)
    assert code == 0, out
    dat, _ = read_dat(os.path.join(moving_run, "postProcessing", "curvature",
                                   "0", "patchCurvature.dat"))
    row = next(r for r in dat if r["Time"] == pytest.approx(0.25))
    assert read_data(data)[1][:, 3].max() == pytest.approx(
        row["max(totalCurvature)"], rel=DAT_DIGITS)


def test_wall_from_surfaceCurvature(tmp_path, env):
    """surfaceCurvature's -vtk and -csv of a torus: the .vtp's point values
    plotted are the csv's, exactly: both hold 17 significant digits (the
    .vtp had the stream's default 6 and Float32 before),
    and the csv plot shows every point."""
    obj = tmp_path / "torus.obj"
    surfaces.torus_quads(16, 8).write_obj(str(obj))
    run(["surfaceCurvature", str(obj), "-vtk", "torus.vtp", "-csv",
         "torus.csv"], str(tmp_path), env)
    values = {}
    for source, options in (("torus.vtp", ["--points"]), ("torus.csv", [])):
        code, out = curvature_plot("wall", source, *options, "-o", "t.png",
                                   "--data", "t.csv", cwd=tmp_path)
        assert code == 0, out
        values[source] = read_data(tmp_path / "t.csv")[1]
    assert len(values["torus.csv"]) == 16 * 8
    scale = np.abs(values["torus.csv"][:, 3]).max()
    np.testing.assert_array_equal(values["torus.vtp"], values["torus.csv"])
    assert values["torus.csv"][:, 3].std() > 0.1 * scale


def test_bad_input(moving_run, tmp_path):
    """A missing path, an unknown quantity, a bad size, a binary mesh, a
    case with two function objects and no --name: one line saying what,
    exit != 0, no traceback, no picture."""
    png = tmp_path / "bad.png"
    missing = tmp_path / "no" / "such" / "case"
    for args, message in (
            (["history", missing], f"{missing}: no such file or directory"),
            (["wall", missing], f"{missing}: no such file or directory"),
            (["history", tmp_path], "no patchCurvature.dat in"),
            (["wall", moving_run, "-q", "curliness"],
             "no field <name>:curliness"),
            (["wall", os.path.join(moving_run, "postProcessing", "curvature",
                                   "0.25"), "-q", "curliness"],
             "arrays: H K k1 k2 totalCurvature"),
            (["history", moving_run, "--size", "big"],
             "expected WIDTHxHEIGHT")):
        code, out = curvature_plot(*args, "-o", png)
        assert code != 0 and message in out, (args, out)
        assert "Traceback" not in out and not png.exists(), out

    binary = tmp_path / "binary"
    shutil.copytree(os.path.join(moving_run, "constant"), binary / "constant")
    shutil.copytree(os.path.join(moving_run, "0.25"), binary / "0.25")
    points = binary / "0.25" / "polyMesh" / "points"
    points.write_text(points.read_text().replace("format      ascii;",
                                                 "format      binary;"))
    code, out = curvature_plot("wall", binary, "-o", png)
    assert code != 0 and "points is binary: convert the case with " \
        "foamFormatConvert" in out, out
    assert "Traceback" not in out and not png.exists(), out

    case = tmp_path / "twoObjects"
    base = os.path.join(moving_run, "postProcessing", "curvature")
    for name in ("a", "b"):
        shutil.copytree(base, case / "postProcessing" / name)
    code, out = curvature_plot("history", case, "-o", png)
    assert code != 0 and "choose one with --name (a b)" in out, out
    assert curvature_plot("history", case, "--name", "b", "-o", png)[0] == 0

    # Rows of two column counts in one file, as libcurvature wrote them
    # before it began a new file at an edit of the entries during a run
    ragged = tmp_path / "ragged.dat"
    with open(os.path.join(base, "0", "patchCurvature.dat")) as f:
        lines = f.read().splitlines()
    lines[-1] += " 1 2"
    ragged.write_text("\n".join(lines) + "\n")
    png = tmp_path / "ragged.png"
    code, out = curvature_plot("history", ragged, "-o", png)
    assert code != 0 and f"ragged.dat, line {len(lines)}:" in out, out
    assert "Traceback" not in out and not png.exists(), out


def test_help():
    """--help says what each command reads and writes."""
    code, out = curvature_plot("--help")
    assert code == 0
    for word in ("history", "wall", "patchCurvature.dat", ".vtp", "--data",
                 "Restarts"):
        assert word in out, word
    code, out = curvature_plot("wall", "--help")
    assert code == 0 and "--quantity" in out and "--points" in out
