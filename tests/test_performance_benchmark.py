# SPDX-License-Identifier: GPL-3.0-or-later
"""The short form of the performance benchmark (tests/benchmarks/performance):
one small structured torus, every method once, no timing asserted.

Speed is never asserted here (doc/performance.md: speed is measured in
benchmarks): these tests check that the benchmark runs, that its rows are what
results.json promises, that its checks of the fast paths pass, and that the
limit probe computes what the cotangent estimator computes.
"""

import importlib.util
import json
import os
import re
import subprocess
import sys

import numpy as np
import pytest

from conftest import read_csv

TESTS_DIR = os.path.dirname(os.path.abspath(__file__))
BENCH_DIR = os.path.join(TESTS_DIR, "benchmarks", "performance")
if BENCH_DIR not in sys.path:
    sys.path.insert(0, BENCH_DIR)

# Under its own name: the accuracy benchmark has a run.py too
_spec = importlib.util.spec_from_file_location(
    "performance_run", os.path.join(BENCH_DIR, "run.py"))
benchmark = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(benchmark)

#: About this many faces: every method, the function object serial and
#: decomposed, in seconds
FACES = 2000

#: The probe against the barycentric cotangent estimator.  Both sum the
#: same triangle terms in a different order; K is (2 pi - sum of angles)/A
#: with the angle sum within about 1e-3 of 2 pi, so its round-off relative
#: to max |K| is about 1e-13 (measured: 3e-14 to 9e-14); 1e-10 leaves room
#: for that and for none of a formula's difference (another area scheme
#: moves H and K by about 1e-3, see test_probe_is_not_another_scheme).
PROBE_RTOL = 1e-10


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    """run.py on one small triangle torus: (exit code, stdout, rows)."""
    work = tmp_path_factory.mktemp("performance")
    out = work / "results.json"
    proc = subprocess.run(
        [sys.executable, os.path.join(BENCH_DIR, "run.py"), "--sizes",
         str(FACES), "--kinds", "tri", "--quick", "--work", str(work),
         "--out", str(out)],
        capture_output=True, text=True, timeout=600)
    rows = json.loads(out.read_text()) if out.exists() else None
    return proc.returncode, proc.stdout + proc.stderr, rows, out


def estimators():
    out = subprocess.run(["Benchmark-performance", "-estimators"],
                         capture_output=True, text=True, check=True,
                         timeout=60).stdout
    return out.split()


def test_every_method_once_in_well_formed_rows(quick_run):
    """results.json is a list of rows with case, faces, method, seconds,
    peak_rss_bytes; every method of the issue appears exactly once on the
    case torus-tri-<faces>; a row has a positive time and memory, or is
    missing with a reason, which only the fitted and default estimators
    may be, and only where this build's estimator table lacks them."""
    code, output, rows, _ = quick_run
    assert rows is not None, output[-3000:]
    assert isinstance(rows, list)
    assert sorted(row["method"] for row in rows) == sorted(benchmark.METHODS)
    built = estimators()
    nu, nv = benchmark.torus.structured_size("tri", FACES)
    faces = 2 * nu * nv
    for row in rows:
        for key in ("case", "faces", "method", "seconds", "peak_rss_bytes"):
            assert key in row, (key, row)
        assert row["case"] == f"torus-tri-{faces}", row
        assert re.fullmatch(r"torus-(tri|quad|unstructured)-\d+", row["case"])
        assert row["faces"] == faces, row
        family = row["method"].split("-")[0]
        if row["seconds"] is None:
            assert family in ("fitted", "default"), row
            assert family not in built, row
            assert row["peak_rss_bytes"] is None and row["missing"], row
        else:
            assert isinstance(row["seconds"], float) and row["seconds"] > 0
            assert isinstance(row["peak_rss_bytes"], int)
            assert row["peak_rss_bytes"] > 0, row


def test_first_evaluation_gives_the_repeated_value(quick_run):
    """<e>-first builds a new surface for each run (its k-rings and
    features included) and evaluates once: its constraint value is the
    repeated evaluations' on the same points, to round-off (the same
    sums in the same order: 1e-12 relative)."""
    _, output, rows, _ = quick_run
    assert rows is not None, output[-3000:]
    values = {row["method"]: row.get("value") for row in rows
              if row["seconds"] is not None}
    compared = 0
    for family in benchmark.FAMILIES:
        if f"{family}-value" not in values:
            continue
        first, repeated = values[f"{family}-first"], values[f"{family}-value"]
        assert first is not None and repeated > 0, (family, first, repeated)
        assert abs(first - repeated) <= 1e-12 * abs(repeated), \
            (family, first, repeated)
        compared += 1
    assert compared >= 1, values


def test_fast_paths_equal_the_reference_path(quick_run):
    """The run's checks pass (exit code 0) and are all there: the driver's
    cotangent value equals surfaceCurvature's on the same mesh (H, K, total
    curvature, constraint value, 1e-12 relative), the function object's
    constraint value equals the kernel's (serial and -np 2), the probe
    equals the barycentric estimator."""
    code, output, _, out = quick_run
    assert code == 0, output[-3000:]
    table = out.with_suffix(".md").read_text()
    checks = [line for line in table.splitlines()
              if line.startswith("| torus-")
              and line.rstrip().endswith(("| yes |", "| NO |"))]
    assert checks and all(line.endswith("| yes |") for line in checks), table
    for what in ("cotangent-value H = surfaceCurvature's",
                 "cotangent-value constraint = surfaceCurvature's",
                 "functionObject: constraint value = kernel's",
                 "functionObject-np2: constraint value = kernel's",
                 "probe K = barycentric estimator's"):
        assert any(what in line for line in checks), what
    # The tables of the targets are printed
    assert "| cotangent value / probe |" in table
    assert "| np2 speed-up, function object |" in table
    assert "| two processes at once: 2 x one alone / each's time |" in table


def driver_csv(tmp_path, name, *options, kind="tri"):
    nu, nv = benchmark.torus.structured_size(kind, FACES)
    csv = tmp_path / f"{name}.csv"
    subprocess.run(["Benchmark-performance", *options, "-torus", kind,
                    "-nu", str(nu), "-nv", str(nv), "-repeat", "1",
                    "-minSeconds", "0", "-csv", str(csv)],
                   check=True, capture_output=True, timeout=120)
    return read_csv(str(csv))


def relative(a, b):
    return np.max(np.abs(a - b)) / np.max(np.abs(b))


@pytest.mark.parametrize("kind", ["tri", "quad"])
def test_probe_equals_the_barycentric_estimator(tmp_path, kind):
    """The probe's H, K and total curvature are the cotangent estimator's
    with the barycentric scheme on the same torus (quads: the thesis's
    two-triangulation average), to round-off (PROBE_RTOL)."""
    probe = driver_csv(tmp_path, "probe", "-method", "probe", kind=kind)
    estimator = driver_csv(tmp_path, "estimator", "-method",
                           "cotangent-value", "-scheme", "barycentric",
                           kind=kind)
    for name in ("H", "K", "totalCurvature"):
        assert relative(probe[name], estimator[name]) < PROBE_RTOL, name


def test_probe_is_not_another_scheme(tmp_path):
    """The comparison above tells schemes apart: the probe and the SGAC
    estimator differ by far more than PROBE_RTOL on the same torus."""
    probe = driver_csv(tmp_path, "probe", "-method", "probe")
    sgac = driver_csv(tmp_path, "sgac", "-method", "cotangent-value",
                      "-scheme", "SGAC")
    assert relative(probe["H"], sgac["H"]) > 1e3 * PROBE_RTOL


def test_merge_keeps_the_earlier_rows(quick_run, tmp_path):
    """--merge: a second size run on its own (two methods) is added to the
    earlier run's rows, which are kept as they were, and the tables show
    both cases; without --merge the file holds the new run alone."""
    _, output, rows, out = quick_run
    assert rows is not None, output[-3000:]
    merged = tmp_path / "results.json"
    merged.write_text(out.read_text())
    command = [sys.executable, os.path.join(BENCH_DIR, "run.py"), "--sizes",
               str(2 * FACES), "--kinds", "tri", "--quick", "--methods",
               "probe", "topology", "--work", str(tmp_path / "work"),
               "--out", str(merged)]
    proc = subprocess.run(command + ["--merge"], capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    after = json.loads(merged.read_text())
    new = [r for r in after if r["case"] != rows[0]["case"]]
    assert sorted(r["method"] for r in new) == ["probe", "topology"]
    assert [r for r in after if r["case"] == rows[0]["case"]] == rows
    table = merged.with_suffix(".md").read_text()
    assert rows[0]["case"] in table and new[0]["case"] in table

    proc = subprocess.run(command, capture_output=True, text=True,
                          timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:]
    alone = json.loads(merged.read_text())
    assert {r["case"] for r in alone} == {new[0]["case"]}


def test_rounds_keep_each_methods_median(tmp_path):
    """--rounds 3: every method runs in each of three rounds in turn; one
    row per method is kept, the round whose time is the median of the
    three (round_seconds lists them), so a ratio of two methods compares
    runs made close together."""
    out = tmp_path / "results.json"
    proc = subprocess.run(
        [sys.executable, os.path.join(BENCH_DIR, "run.py"), "--sizes",
         str(FACES), "--kinds", "tri", "--quick", "--methods", "probe",
         "topology", "--rounds", "3", "--work", str(tmp_path / "work"),
         "--out", str(out)],
        capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert proc.stderr.count("round ") == 3
    rows = json.loads(out.read_text())
    assert sorted(r["method"] for r in rows) == ["probe", "topology"]
    for row in rows:
        assert len(row["round_seconds"]) == 3
        assert row["seconds"] == sorted(row["round_seconds"])[1]


def test_median_over_rounds_picks_the_middle_row():
    """The kept row is the median round's, whole (its memory too); a
    method that is missing in every round keeps its one row."""
    rows = [{"case": "c", "method": "m", "seconds": s, "peak_rss_bytes": b}
            for s, b in ((3.0, 30), (1.0, 10), (2.0, 20), (4.0, 40))]
    rows.append({"case": "c", "method": "x", "seconds": None,
                 "missing": "no"})
    merged = benchmark.median_over_rounds(rows)
    assert len(merged) == 2
    assert merged[0]["seconds"] == 2.0 and merged[0]["peak_rss_bytes"] == 20
    assert merged[0]["round_seconds"] == [3.0, 1.0, 2.0, 4.0]
    assert merged[1] == rows[-1]
