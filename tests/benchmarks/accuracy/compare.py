#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Two runs of the accuracy benchmark compared record by record.

    python3 tests/benchmarks/accuracy/compare.py BEFORE.json AFTER.json \\
        [--estimator 'libcurvature default'] [--threshold 0.01]

    # the default against that of an earlier commit
    python3 tests/benchmarks/accuracy/compare.py \\
        <(git show COMMIT:tests/benchmarks/accuracy/results/results.json) \\
        tests/benchmarks/accuracy/results/results.json

Per mesh and level (interior points), every error of the estimator (RMSE
and maximum of H and of k1^2 + k2^2) that changed by more than the
threshold (relative), with both values in units of CGAL's best of the
same run (the issue's targets' unit), and the constraint's relative
error where it changed.
"""

import argparse
import json
import sys

import numpy as np

CGAL_BEST = "CGAL jet fitting, best"
MEASURES = (("H", "rmse"), ("H", "max"), ("total", "rmse"), ("total", "max"))
NAMES = {"H": "H", "total": "κ"}


def index(data):
    return {(r["family"], r["estimator"], r["level"]): r
            for r in data["records"] if r["row"] == "interior"}


def constraint_error(record):
    if record.get("constraint") is None:
        return None
    return abs(record["constraint"] / record["exact_constraint"] - 1)


def changes(before, after, estimator, threshold):
    """(family, level, [text]) of every record of the estimator in both
    runs with an error changed by more than threshold."""
    A, B = index(before), index(after)
    out = []
    for (family, name, level), b in sorted(B.items()):
        a = A.get((family, name, level))
        if name != estimator or a is None:
            continue
        cells = []
        for q, stat in MEASURES:
            x, y = a.get(q, {}).get(stat), b.get(q, {}).get(stat)
            if x is None or y is None or not (np.isfinite(x)
                                              and np.isfinite(y)):
                continue
            if abs(y - x) <= threshold * max(abs(x), 1e-300) \
                    or max(x, y) < 1e-11:
                continue
            text = f"{NAMES[q]} {stat} {x:.3g} -> {y:.3g}"
            ca = A.get((family, CGAL_BEST, level), {}).get(q, {}).get(stat)
            cb = B.get((family, CGAL_BEST, level), {}).get(q, {}).get(stat)
            if ca and cb:
                text += f" ({x / ca:.2g} -> {y / cb:.2g} of CGAL's best)"
            cells.append(text)
        x, y = constraint_error(a), constraint_error(b)
        if x is not None and y is not None and \
                abs(y - x) > threshold * max(x, 1e-300) and max(x, y) > 1e-11:
            cells.append(f"constraint {x:.2g} -> {y:.2g}")
        if cells:
            out.append((family, level, cells))
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("before")
    parser.add_argument("after")
    parser.add_argument("--estimator", default="libcurvature default")
    parser.add_argument("--threshold", type=float, default=0.01)
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)
    with open(args.before) as f:
        before = json.load(f)
    with open(args.after) as f:
        after = json.load(f)
    found = changes(before, after, args.estimator, args.threshold)
    for family, level, cells in found:
        print(f"{family} level {level}: " + "; ".join(cells))
    if not found:
        print("no change above the threshold")
    return found


if __name__ == "__main__":
    main()
