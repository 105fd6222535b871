#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""What each constant of the default estimator does to its accuracy: every
numeric coefficient of blendedCoeffs (the blended estimator's and the ones
it forwards to its fit's blend), moved down and up one at a time with the
others at their defaults, on each half of the accuracy benchmark.

    source etc/bashrc && python3 tests/benchmarks/accuracy/sweep.py
    python3 tests/benchmarks/accuracy/sweep.py --halves heldout
    python3 tests/benchmarks/accuracy/sweep.py --report    # the page only

One run of run.py per half (--split, every level, the default and one
libcurvature option set per moved value; about 15 minutes each on 2
cores) writes results/sweep.json next to this script (each record's RMSE
and maximum of H and of the total curvature) and doc/sweep.md from it;
--halves runs the halves given and keeps the stored records of the
other; --report rewrites doc/sweep.md from the stored sweep.json,
running nothing.  Each ratio of the page is a geometric mean over records
of (error of the moved set + floor) / (error of the default + floor):
the families, levels and rows of a half, the four measures; floor FLOOR
keeps the exact families' round-off (1e-13) from counting.  The tuning
half says what a constant does; the held-out half whether a move that
helps there carries over to meshes the constants were not chosen on.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
from collections import defaultdict

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
RESULTS = os.path.join(HERE, "results", "sweep.json")
PAGE = os.path.join(REPO, "doc", "sweep.md")

#: (coefficient, default, the values it is moved to): halved and doubled
#: but where that leaves its range (a lower bound at or above its upper
#: one, a share above 1), moved part of the way to the bound instead
SWEEP = (
    ("lower", 1e-2, (5e-3, 2e-2)),
    ("upper", 1e-1, (5e-2, 2e-1)),
    ("areaLower", 0.5, (0.25, 0.65)),
    ("areaUpper", 0.75, (0.6, 0.9)),
    ("spreadLower", 1, (0.5, 2)),
    ("spreadUpper", 3, (1.5, 6)),
    ("spreadFar", 0.25, (0.125, 0.5)),
    ("resolutionLower", 0.0125, (0.00625, 0.025)),
    ("resolutionUpper", 0.05, (0.025, 0.1)),
    ("boundaryLower", 0.01, (0.005, 0.02)),
    ("boundaryUpper", 0.05, (0.025, 0.1)),
    ("beta", 2, (1, 4)),
    ("threshold", 1, (0.5, 2)),
    ("redundancy", 3, (2, 6)),
)

#: The libcurvature option set of the defaults (run.py's)
DEFAULT = "libcurvature default"

#: Added to both errors of a ratio [1/m and 1/m^2 alike: far below every
#: error but the exact families' round-off]
FLOOR = 1e-10

#: The measures of each record
MEASURES = (("H", "rmse"), ("H", "max"), ("total", "rmse"), ("total", "max"))

#: A family's change below which a constant is said not to move it
NEGLIGIBLE = 0.01


def set_name(key, value):
    return f"libcurvature sweep {key} {value:g}"


def option_sets():
    """run.py's --libcurvature arguments, one per moved value."""
    out = []
    for key, _, values in SWEEP:
        for value in values:
            name = set_name(key, value).replace("libcurvature ", "")
            out += ["--libcurvature",
                    f"{name}=-estimatorCoeffs '{{{key} {value:g};}}'"]
    return out


#: The halves of the accuracy benchmark (run.py --split), in page order
HALVES = ("tuning", "heldout")


def compact(data, half):
    """The records of run.py's results.json that the page needs."""
    keep = []
    for r in data["records"]:
        if r["estimator"] != DEFAULT and \
                not r["estimator"].startswith("libcurvature sweep "):
            continue
        keep.append({k: r.get(k) for k in ("family", "level", "row",
                                            "estimator")}
                    | {"half": half}
                    | {q: {m: (r.get(q) or {}).get(m) for m in
                           ("rmse", "max")} for q in ("H", "total")})
    return keep


def of_half(records, half):
    return [r for r in records if r["half"] == half]


def ratios(records):
    """{set: {family: [log ratios]}} of every moved set against the
    default, record by record and measure by measure."""
    by_set = defaultdict(dict)
    for r in records:
        by_set[r["estimator"]][(r["family"], r["level"], r["row"])] = r
    base = by_set.pop(DEFAULT, {})
    out = {}
    for name, recs in by_set.items():
        logs = defaultdict(list)
        for key, b in base.items():
            r = recs.get(key)
            if r is None:
                continue
            for q, m in MEASURES:
                bv, rv = b[q][m], r[q][m]
                if bv is None or rv is None or not (
                        math.isfinite(bv) and math.isfinite(rv)):
                    continue
                logs[key[0]].append(math.log((rv + FLOOR) / (bv + FLOOR)))
        out[name] = dict(logs)
    return out


def geomean(logs):
    return math.exp(sum(logs) / len(logs)) if logs else float("nan")


def summary(records):
    """(key, default, value, overall ratio, (family, ratio) largest,
    (family, ratio) smallest) per moved value, in SWEEP's order."""
    logs = ratios(records)
    rows = []
    for key, default, values in SWEEP:
        for value in values:
            families = logs.get(set_name(key, value))
            if not families:
                rows.append((key, default, value, None, None, None))
                continue
            per_family = {f: geomean(v) for f, v in families.items()}
            every = [x for v in families.values() for x in v]
            rows.append((key, default, value, geomean(every),
                         max(per_family.items(), key=lambda x: x[1]),
                         min(per_family.items(), key=lambda x: x[1])))
    return rows


def largest_change(rows, key):
    """max |family ratio - 1| over the values of key."""
    changes = [abs(r - 1) for k, _, _, _, hi, lo in rows if k == key and hi
               for r in (hi[1], lo[1])]
    return max(changes) if changes else None


def page(data):
    rows = {half: summary(of_half(data["records"], half)) for half in HALVES}
    families = {half: sorted({r["family"] for r in
                              of_half(data["records"], half)})
                for half in HALVES}
    lines = [
        "# What each constant of the default estimator does",
        "",
        "Written by `tests/benchmarks/accuracy/sweep.py` from "
        "`tests/benchmarks/accuracy/results/sweep.json`; rerun it rather "
        "than edit this page.",
        "",
        "Each numeric coefficient of `blendedCoeffs` (the blended "
        "estimator's, and `beta`, `threshold`, `redundancy` of its fit's "
        "blend, `fitted`'s) is moved down and up with the others at their "
        "defaults, on each half of the accuracy benchmark (every level): "
        "the tuning half, where constants are chosen "
        f"({', '.join(families['tuning'])}), and the held-out half, where "
        "a move that helps on the tuning half is to be confirmed "
        f"({', '.join(families['heldout'])}). A ratio is the geometric "
        "mean over a half's records (family, level, row) and the four "
        "measures (RMSE and maximum of H and of k1^2 + k2^2) of the moved "
        f"set's error over the default's, each plus {FLOOR:g}: below 1 the "
        "moved value is the more accurate. Beside it, the families with "
        "the largest and the smallest ratio, and the largest change of a "
        f"tuning family's ratio over both values: below {NEGLIGIBLE:.0%} "
        "the constant does not move the tuning half's errors.",
        "",
        f"Machine: {data['machine']}; {data['date']}; command: "
        f"`{data['command']}`.",
        "",
        "| coefficient | default | moved to | tuning | largest, smallest "
        "(tuning) | held-out | largest, smallest (held-out) | largest "
        "change of a tuning family |",
        "|---|---:|---:|---:|---|---:|---|---:|",
    ]

    def cells(row):
        _, _, _, overall, hi, lo = row
        if overall is None:
            return ["missing", "-"]
        return [f"{overall:.4f}",
                f"{hi[1]:.3f} ({hi[0]}), {lo[1]:.3f} ({lo[0]})"]

    for tuning, heldout in zip(rows["tuning"], rows["heldout"]):
        key, default, value = tuning[:3]
        change = largest_change(rows["tuning"], key)
        lines.append(
            f"| `{key}` | {default:g} | {value:g} | "
            + " | ".join(cells(tuning) + cells(heldout))
            + f" | {'-' if change is None else f'{change:.1%}'} |")
    quiet = [k for k, _, _ in SWEEP
             if (largest_change(rows["tuning"], k) or 0) < NEGLIGIBLE]
    better = sorted(((max(t[3], h[3]), t[0], t[2], t[3], h[3])
                     for t, h in zip(rows["tuning"], rows["heldout"])
                     if t[3] is not None and h[3] is not None
                     and t[3] < 1 and h[3] < 1))
    lines += ["",
              "Moves below 1 on both halves, the surest first: "
              + ("; ".join(f"`{key}` {value:g} ({t:.4f}, {h:.4f})"
                           for _, key, value, t, h in better)
                 if better else "none") + ".",
              "",
              "Not moving the tuning half's errors by 1 % in any family: "
              + (", ".join(f"`{k}`" for k in quiet) if quiet else "none")
              + ". `areaLower` and `areaUpper` act only where the "
              "cotangent's own area has lost most of the faces' (w_q: "
              "snapped creases), `boundaryLower` and `boundaryUpper` only "
              "where rings 0-2 reach an open boundary: what a half has of "
              "such points is all they can move there. The constants "
              "that are not coefficients are guards of "
              "0/0 and of smoothness, not tuned (`flatness` and "
              "`resolutionFloor` of `curvatureKernels::ringIndicator`, the "
              "positive part's `smoothing` of `adaptiveJetFit`), or derived "
              "(the lattice ratios alpha of `ringIndicator::lattice`).",
              ""]
    return "\n".join(lines)


def run_sweep(args):
    """The records of the halves asked for, run now, and the stored ones
    of the others."""
    work = args.workdir or tempfile.mkdtemp(prefix="sweep-")
    records, data = [], None
    for half in args.halves:
        out = os.path.join(work, f"out-{half}")
        command = [sys.executable, os.path.join(HERE, "run.py"), "--split",
                   half, "--estimators",
                   f"{DEFAULT},libcurvature sweep *", *option_sets(),
                   "--out", out, "--workdir",
                   os.path.join(work, f"meshes-{half}"), "--repeat", "1",
                   "--no-plot"]
        subprocess.run(command, check=True)
        with open(os.path.join(out, "results.json")) as f:
            data = json.load(f)
        records += compact(data, half)
    command = "tests/benchmarks/accuracy/sweep.py"
    if set(args.halves) != set(HALVES):
        with open(RESULTS) as f:
            stored = json.load(f)
        records += [r for r in stored["records"]
                    if r["half"] not in args.halves]
        command = (f"{stored['command']} ({stored['date']}), then "
                   f"{command} --halves {' '.join(args.halves)}")
    return {"machine": data["machine"], "date": data["date"],
            "command": command, "records": records}


def write_results(data):
    """sweep.json, one record a line (a rerun's diff is its records')."""
    head = {k: v for k, v in data.items() if k != "records"}
    with open(RESULTS, "w") as f:
        f.write(json.dumps(head)[:-1] + ', "records": [\n')
        f.write(",\n".join(json.dumps(r, separators=(",", ":"))
                           for r in data["records"]))
        f.write("\n]}\n")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--report", action="store_true",
                        help="write doc/sweep.md from the stored "
                             "sweep.json, running nothing")
    parser.add_argument("--halves", nargs="+", choices=HALVES,
                        default=list(HALVES),
                        help="the halves to run (the others' records are "
                             "kept from the stored sweep.json)")
    parser.add_argument("--workdir", help="meshes and run.py's output "
                                          "(default a new temporary one)")
    args = parser.parse_args(argv)
    if args.report:
        with open(RESULTS) as f:
            data = json.load(f)
    else:
        data = run_sweep(args)
        write_results(data)
    with open(PAGE, "w") as f:
        f.write(page(data))
    print(page(data))


if __name__ == "__main__":
    main()
