# SPDX-License-Identifier: GPL-3.0-or-later
"""The sweep of the default estimator's constants
(tests/benchmarks/accuracy/sweep.py, doc/sweep.md): its ratios on records
whose answer is known, the page against the stored results, and that it
moves every numeric coefficient the estimator accepts."""

import importlib.util
import json
import math
import os
import re

import pytest

import surfaces

TESTS_DIR = os.path.dirname(os.path.abspath(__file__))
_spec = importlib.util.spec_from_file_location(
    "constant_sweep",
    os.path.join(TESTS_DIR, "benchmarks", "accuracy", "sweep.py"))
sweep = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(sweep)


def record(estimator, family, scale, half="tuning"):
    """One record of every measure at scale times 1e-3."""
    error = {"rmse": 1e-3 * scale, "max": 2e-3 * scale}
    return {"estimator": estimator, "family": family, "level": 1,
            "row": "interior", "half": half, "H": dict(error),
            "total": dict(error)}


@pytest.mark.unit
def test_ratios_of_known_records():
    """beta 4 doubling every error of one family and leaving another's:
    that family's ratio is 2, the other's 1, the ratio over all of them
    sqrt(2) (four measures each), the largest change 100 %; a set with no
    record is missing, not 1."""
    moved = sweep.set_name("beta", 4)
    records = [record(sweep.DEFAULT, "a", 1), record(sweep.DEFAULT, "b", 1),
               record(moved, "a", 2), record(moved, "b", 1)]
    rows = {(key, value): (overall, hi, lo)
            for key, _, value, overall, hi, lo in sweep.summary(records)}
    overall, hi, lo = rows[("beta", 4)]
    assert math.isclose(overall, math.sqrt(2), rel_tol=1e-6), overall
    assert hi[0] == "a" and math.isclose(hi[1], 2, rel_tol=1e-6), hi
    assert lo[0] == "b" and math.isclose(lo[1], 1, rel_tol=1e-12), lo
    assert rows[("beta", 1)] == (None, None, None)
    assert math.isclose(sweep.largest_change(sweep.summary(records), "beta"),
                        1, rel_tol=1e-6)


@pytest.mark.unit
def test_page_is_the_stored_sweep():
    """doc/sweep.md is what sweep.py --report writes from the stored
    results/sweep.json (regenerated, not edited), and that has, in each
    half, a record of every moved value and a ratio for each."""
    with open(sweep.RESULTS) as f:
        data = json.load(f)
    with open(sweep.PAGE) as f:
        assert f.read() == sweep.page(data)
    for half in sweep.HALVES:
        records = sweep.of_half(data["records"], half)
        names = {r["estimator"] for r in records}
        for key, _, values in sweep.SWEEP:
            for value in values:
                assert sweep.set_name(key, value) in names, (half, key, value)
        rows = sweep.summary(records)
        assert all(overall is not None for _, _, _, overall, _, _ in rows)


def test_sweep_moves_every_coefficient(surface_curvature, tmp_path):
    """The sweep's coefficients are every entry of blendedCoeffs that
    surfaceCurvature lists as valid but the four that choose methods
    (scheme, rings, degree, maxDegree); each default the sweep states is the
    estimator's (written out, it changes nothing); each moved value is
    accepted."""
    path = str(tmp_path / "torus.obj")
    surfaces.torus_triangles(24, 12).write_obj(path, precision=17)
    code, out, _ = surface_curvature(path, "-estimatorCoeffs", "{bogus 1;}",
                                     csv=False)
    assert code != 0
    listed = re.search(r"Valid entries of \S*blendedCoeffs: \d*\(([^)]*)\)",
                       out)
    assert listed, out
    valid = set(listed.group(1).split())
    swept = {key for key, _, _ in sweep.SWEEP}
    assert swept == valid - {"scheme", "rings", "degree", "maxDegree"}, \
        (swept, valid)

    _, _, reference = surface_curvature(path)
    written = " ".join(f"{key} {default:g};" for key, default, _
                       in sweep.SWEEP)
    code, out, csv = surface_curvature(path, "-estimatorCoeffs",
                                       f"{{{written}}}")
    assert code == 0, out
    assert (csv["H"] == reference["H"]).all()
    # All values down together, then all up: each pair stays ordered
    for end in (0, 1):
        moved = " ".join(f"{key} {values[end]:g};" for key, _, values
                         in sweep.SWEEP)
        code, out, _ = surface_curvature(path, "-estimatorCoeffs",
                                         f"{{{moved}}}", csv=False)
        assert code == 0, (moved, out)
