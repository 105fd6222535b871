#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Side-by-side accuracy benchmark of libcurvature and its peers.

    tests/benchmarks/accuracy/run                      # everything
    tests/benchmarks/accuracy/run --short              # coarsest meshes only
    tests/benchmarks/accuracy/run --meshes 'torus-*' --estimators 'lib*,CGAL*'
    tests/benchmarks/accuracy/run --libcurvature 'fitted=-estimator fitted'
    tests/benchmarks/accuracy/run --meshes 'torus-noise*' \
        --libcurvature "fitted d2 r4=-estimator fitted -estimatorCoeffs '{rings 4; degree 2;}'"
    tests/benchmarks/accuracy/run --meshes 'torus-*' --estimators 'lib*' \
        --merge tests/benchmarks/accuracy/results/results.json
    tests/benchmarks/accuracy/run --split heldout \
        --merge tests/benchmarks/accuracy/results/results.json
    tests/benchmarks/accuracy/run --split heldout --levels 3 \
        --estimators 'libcurvature d5,CGAL*' \
        --libcurvature "d5=-estimatorCoeffs '{maxDegree 5;}'" \
        --judge 'libcurvature d5'                 # an option set's targets

(`run` sources etc/bashrc and builds; `python3 run.py` does neither.)
Every estimator (estimators.py) runs on the same meshes (meshes.py, four
resolutions each) in the same run.  Writes to --out (default results/ next
to this script, results/partial/ for a subset): table.md (also printed:
the table, who wins per mesh, the ratios of the benchmark's targets),
results.json (every number, every level and every jet-fitting
configuration), convergence_H.png and convergence_total.png.  The errors,
order and constraint value are those of metrics.py.

CGAL's jet fitting runs at every degree (2-4) and ring count (1-4); the
table shows, per mesh and level, its best configuration (the lowest RMSE of
total curvature among those that fit every measured point) and the best
ring count at each degree.

The families are split into a tuning half and a held-out half
(meshes.TUNING, meshes.HELD_OUT; --split runs one): the report gives each
half its own tables, and for the held-out half the targets of issue 30
(`heldout_targets`).
"""

import argparse
import datetime
import fnmatch
import json
import os
import platform
import shlex
import shutil
import sys
import tempfile
import traceback

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
if HERE not in sys.path:
    sys.path.insert(0, HERE)

import meshes  # noqa: E402  (puts tests/ on sys.path)
import estimators  # noqa: E402
import metrics  # noqa: E402

#: The peers of the short form (the tests): fast, and each wired its own way
SHORT_ESTIMATORS = ("libcurvature *", "VTK*", "libigl*", "trimesh*",
                    "MeshLab quadric*", "CGAL*", "OpenFOAM faMesh")


def machine():
    """CPU model, cores, OS and Python of this run."""
    model = platform.processor() or "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return (f"{model}, {os.cpu_count()} cores, {platform.system()} "
            f"{platform.release()}, Python {platform.python_version()}")


def matches(name, patterns):
    """Whether the name matches one of the comma-separated fnmatch
    patterns (case-insensitive); None or empty matches everything."""
    if not patterns:
        return True
    return any(fnmatch.fnmatch(name.lower(), p.strip().lower())
               for p in patterns.split(",") if p.strip())


# ----------------------------------------------------------------------------
# Measuring
# ----------------------------------------------------------------------------

def row_masks(family, level):
    """(row name, point mask) of the rows a mesh gets: its interior points
    (all on a closed surface) and, if the family asks, its boundary points
    alone."""
    n = len(level.points)
    if family.closed or level.mesh is None:
        return [("interior", np.ones(n, bool))]
    boundary = level.mesh.boundary_points()
    rows = [("interior", ~boundary)]
    if family.boundary_row:
        rows.append(("boundary", boundary))
    return rows


def measure(family, level, result, row, mask, h):
    """The record of one result on one row of one mesh."""
    record = {"family": family.key, "estimator": result.name,
              "group": result.group or result.name, "row": row,
              "config": result.config, "h": h, "seconds": result.seconds}
    if result.at == "faces":
        # Faces of measured points only: interior faces touch no boundary
        # point, a boundary row's faces touch one
        if row == "interior":
            keep = np.array([mask[f].all() for f in level.faces])
        else:
            keep = np.array([mask[f].any() for f in level.faces])
        exact = family.exact(result.centres[keep])
        values = {"H": result.H[keep]}
        record["n"] = int(keep.sum())
        record["at"] = "faces"
        n_items = len(level.faces)
    else:
        ok = result.ok if result.ok is not None else np.ones(len(mask), bool)
        use = mask & ok
        exact = family.exact(level.points[use])
        values = {"H": result.H[use]}
        if result.K is not None:
            values["K"] = result.K[use]
        if result.total is not None:
            values["total"] = result.total[use]
        record["n"] = int(use.sum())
        record["n_failed"] = int((mask & ~ok).sum())
        record["at"] = "points"
        n_items = len(level.points)
    for q in metrics.QUANTITIES:
        if q in values:
            record[q] = metrics.error_stats(values[q], exact[q],
                                            q not in family.zero)
    record["us_per_point"] = 1e6 * result.seconds / n_items
    if result.at == "points" and result.total is not None \
            and not family.section and row == "interior":
        value = metrics.constraint_value(level.points, level.faces,
                                         result.total)
        record["constraint"] = value
        record["exact_constraint"] = metrics.constraint_value(
            level.points, level.faces, family.exact(level.points)["total"])
        record["printed_constraint"] = result.printed_constraint
    return record


def best_of(records, group):
    """Per (family, row, level), the group's best record: the lowest RMSE
    of total curvature among those that measured every point; and the
    best at each degree.  Returns new records named after the choice."""
    chosen = []
    keys = {(r["family"], r["row"], r["level"]) for r in records
            if r["group"] == group}
    for key in sorted(keys):
        candidates = [r for r in records if r["group"] == group
                      and (r["family"], r["row"], r["level"]) == key
                      and r.get("n_failed", 0) == 0 and r["n"] > 0
                      and np.isfinite(r["total"]["rmse"])]
        by_degree = {}
        for r in candidates:
            by_degree.setdefault(r["config"]["degree"], []).append(r)
        picks = [(f"{group}, best", candidates)]
        picks += [(f"{group}, degree {d}", rs)
                  for d, rs in sorted(by_degree.items())]
        for name, rs in picks:
            if rs:
                best = dict(min(rs, key=lambda r: r["total"]["rmse"]))
                best["estimator"] = name
                best["chosen"] = (f"d{best['config']['degree']} "
                                  f"r{best['config']['rings']}")
                chosen.append(best)
    return chosen


def selected_families(patterns, split=None):
    """The families matching the patterns (matches) in one half of the
    split (meshes.SPLIT), or in both with split None."""
    return [f for f in meshes.FAMILIES if matches(f.key, patterns)
            and (split is None or f.key in meshes.SPLIT[split])]


def run_benchmark(args):
    """Every selected estimator on every selected mesh and level."""
    extra = []
    for item in args.libcurvature or []:
        name, _, options = item.partition("=")
        # Quoted as a shell would: a dictionary is one option value
        extra.append((f"libcurvature {name.strip()}", shlex.split(options)))
    selected = [e for e in estimators.all_estimators(extra)
                if matches(e.name, args.estimators)]
    families = selected_families(args.meshes, args.split)
    unavailable = {}
    for e in selected:
        why = e.available()
        if why:
            unavailable[e.name] = why
    runnable = [e for e in selected if e.name not in unavailable]

    records, failures, mesh_info = [], [], {}
    with tempfile.TemporaryDirectory(prefix="accuracy.") as scratch:
        work = args.workdir or scratch
        os.makedirs(work, exist_ok=True)
        for family in families:
            mesh_info[family.key] = {"title": family.title, "levels": []}
            for n in args.levels:
                # A kept --workdir's level is made again: the case-made
                # meshes copy their dictionaries into a new directory
                level_dir = os.path.join(work, f"{family.key}-{n}")
                shutil.rmtree(level_dir, ignore_errors=True)
                os.makedirs(level_dir)
                try:
                    level = family.make(n, level_dir)
                except Exception as err:  # a mesher failed: say so, go on
                    failures.append({"family": family.key, "level": n,
                                     "estimator": None, "error": repr(err)})
                    print(f"# {family.key} level {n}: mesh failed: {err}",
                          file=sys.stderr)
                    continue
                obj = None
                if level.mesh is not None:
                    obj = os.path.join(level_dir, "surface.obj")
                    level.mesh.write_obj(obj)
                h = meshes.mean_edge_length(level.points, level.faces)
                mesh_info[family.key]["levels"].append(
                    {"level": n, "points": len(level.points),
                     "faces": len(level.faces), "h": h})
                print(f"# {family.key} level {n}: {len(level.points)} "
                      f"points, h = {h:.4g}", file=sys.stderr, flush=True)
                for e in runnable:
                    if not e.applies(family):
                        continue
                    est_dir = os.path.join(
                        level_dir, "".join(c if c.isalnum() else "_"
                                           for c in e.name))
                    os.makedirs(est_dir, exist_ok=True)
                    try:
                        results = e.run(level, obj, est_dir, args.repeat)
                    except Exception as err:
                        failures.append({"family": family.key, "level": n,
                                         "estimator": e.name,
                                         "error": str(err)[-2000:]})
                        lines = str(err).splitlines() or [repr(err)]
                        print(f"#   {e.name} failed: {lines[0]}",
                              file=sys.stderr)
                        if args.debug:
                            traceback.print_exc()
                        continue
                    for result in results:
                        for row, mask in row_masks(family, level):
                            record = measure(family, level, result, row,
                                             mask, h)
                            record["level"] = n
                            record["points"] = len(level.points)
                            records.append(record)
        for group in {r["group"] for r in records
                      if r["group"] != r["estimator"]}:
            records += best_of(records, group)
    return {"machine": machine(),
            "date": datetime.datetime.now().isoformat(timespec="seconds"),
            "command": " ".join(["tests/benchmarks/accuracy/run"]
                                + sys.argv[1:]),
            "levels": list(args.levels), "meshes": mesh_info,
            "unavailable": unavailable, "failures": failures,
            "records": records}


# ----------------------------------------------------------------------------
# Reporting
# ----------------------------------------------------------------------------

def fmt(x, digits=3):
    """A number for the table; '-' for none."""
    if x is None or (isinstance(x, float) and not np.isfinite(x)):
        return "-"
    return f"{x:.{digits}g}"


def table_rows(data):
    """(family, row, estimator) -> its records by level, in the order of
    the families, then of the estimators as run."""
    order, rows = [], {}
    for r in data["records"]:
        if r["group"] != r["estimator"] and ", " not in r["estimator"]:
            continue    # a single jet configuration: results.json only
        key = (r["family"], r["row"], r["estimator"])
        if key not in rows:
            order.append(key)
            rows[key] = {}
        rows[key][r["level"]] = r
    family_order = list(data["meshes"])
    order.sort(key=lambda k: (family_order.index(k[0]),
                              0 if k[1] == "interior" else 1))
    return [(key, rows[key]) for key in order]


def markdown(data):
    """The table of the finest level run, the order over all levels."""
    lines = [
        f"Machine: {data['machine']}; {data['date']}; command: "
        f"`{data['command']}`.",
        "",
        "Errors at the finest level run (points: its size) over interior "
        "points (a `boundary` row: the surface's boundary points alone); "
        "per quantity relative to the exact value where that is nowhere "
        "zero on the surface (`r`), else absolute (`a`), in the "
        "order H K κ (κ = k1² + k2²). Order: slope of log RMSE over "
        "log h across the levels. Time: per point, of the computation "
        "(surfaceCurvature: its run less that of OpenFOAM's surfaceMeshInfo "
        "reading the same file; none on sections). Constraint: relative "
        "error of f_3 (eqs. 6.1, 6.2) "
        "against the same aggregate of the exact curvature. faMesh: face "
        "values of H at face centres. CGAL jet: the best degree d and ring "
        "count r at that level (lowest RMSE κ fitting every point).",
        "",
        "| Mesh | Estimator | points | norm | RMSE H | max H | RMSE K "
        "| max K | RMSE κ | max κ | order H | order κ | RMSE κ by level "
        "| µs/point | constraint err. |",
        "|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---:"
        "|---:|",
    ]
    for (family, row, name), by_level in table_rows(data):
        finest = by_level[max(by_level)]
        levels = sorted(by_level)
        hs = [by_level[n]["h"] for n in levels]
        order = {q: metrics.observed_order(
            hs, [by_level[n].get(q, {}).get("rmse", np.nan)
                 for n in levels]) for q in ("H", "total")}
        title = data["meshes"][family]["title"]
        mesh = f"{title}{', boundary points' if row == 'boundary' else ''}"
        label = name + (f" ({finest['chosen']})" if "chosen" in finest
                        else "")
        failed = finest.get("n_failed", 0)
        if failed:
            label += f" [{failed} points not fitted]"
        norm = " ".join(finest.get(q, {}).get("norm", "-")
                        for q in metrics.QUANTITIES)
        by = " / ".join(fmt(by_level[n].get("total", {}).get("rmse"))
                        for n in levels) if "total" in finest else "-"
        constraint = "-"
        if finest.get("constraint") is not None:
            constraint = fmt(abs(finest["constraint"]
                                 / finest["exact_constraint"] - 1), 2)
        lines.append(
            f"| {mesh} | {label} | {finest['n']} {finest['at']} | {norm} | "
            + " | ".join(fmt(finest.get(q, {}).get(s))
                         for q in metrics.QUANTITIES for s in ("rmse", "max"))
            + f" | {fmt(order['H'], 2)} | {fmt(order['total'], 2)} | {by} "
            f"| {fmt(finest['us_per_point'], 2)} | {constraint} |")
    if data["unavailable"]:
        lines += ["", "Not run (not available here): " + "; ".join(
            f"{k}: {v}" for k, v in data["unavailable"].items())]
    if data["failures"]:
        lines += ["", "Failed runs:"]
        for f in data["failures"]:
            first = f["error"].strip().splitlines()
            lines.append(f"- {f['family']} level {f['level']}, "
                         f"{f['estimator'] or 'mesh'}: "
                         f"{first[0][:200] if first else ''}")
    return "\n".join(lines) + "\n"


def winners(data):
    """Per mesh (interior points, finest level), the lowest RMSE of H and
    of total curvature, the best libcurvature option set, and every peer
    ahead of all of libcurvature's option sets (markdown).  The jet fitting
    takes part with its best configuration; errors below round-off
    (metrics.ROUNDOFF) are equal."""
    lines = [
        "| Mesh | lowest RMSE H | lowest RMSE κ | best libcurvature (RMSE H, "
        "κ) | peers ahead of every libcurvature option set (H; κ), "
        "with the ratio of their RMSE to libcurvature's best |",
        "|---|---|---|---|---|"]
    by_family = {}
    for (family, row, name), by_level in table_rows(data):
        if row == "interior" and ", degree " not in name:
            by_family.setdefault(family, []).append(
                (name, by_level[max(by_level)]))
    for family, entries in by_family.items():
        def rmse(entry, q):
            value = entry[1].get(q, {}).get("rmse")
            if value is None or not np.isfinite(value):
                return None
            return max(value, metrics.ROUNDOFF)

        def best(q, pool):
            pool = [e for e in pool if rmse(e, q) is not None]
            return min(pool, key=lambda e: rmse(e, q)) if pool else None

        ours = [e for e in entries if e[0].startswith("libcurvature")]
        peers = [e for e in entries if not e[0].startswith("libcurvature")]
        cells = []
        for q in ("H", "total"):
            b = best(q, entries)
            tied = [e[0] for e in entries if b and rmse(e, q) == rmse(b, q)]
            if not b:
                cells.append("-")
            elif rmse(b, q) <= metrics.ROUNDOFF:
                cells.append("round-off: " + ", ".join(tied))
            else:
                cells.append(f"{b[0]} {fmt(rmse(b, q))}")
        ours_best = {q: best(q, ours) for q in ("H", "total")}
        cells.append("; ".join(
            f"{ours_best[q][0].replace('libcurvature ', '')} "
            f"{fmt(rmse(ours_best[q], q))}" if ours_best[q] else "-"
            for q in ("H", "total")))
        ahead = []
        for q in ("H", "total"):
            if ours_best[q] is None:
                ahead.append("-")
                continue
            limit = rmse(ours_best[q], q)
            names = [f"{e[0]} ({rmse(e, q) / limit:.2g})" for e in peers
                     if rmse(e, q) is not None and rmse(e, q) < limit]
            ahead.append(", ".join(names) or "none")
        cells.append("; ".join(ahead))
        lines.append(f"| {data['meshes'][family]['title']} | "
                     + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def matrix(data, quantity):
    """RMSE of one quantity at the finest level, a row per mesh (interior
    points), a column per estimator: libcurvature's default and its best
    option set there (named), each peer, the jet fitting by its best
    configuration (markdown)."""
    columns, cells = [DEFAULT, "libcurvature, best"], {}
    for (family, row, name), by_level in table_rows(data):
        if row != "interior" or ", degree " in name:
            continue
        record = by_level[max(by_level)]
        value = record.get(quantity, {}).get("rmse")
        if value is None or not np.isfinite(value):
            continue
        if name.startswith("libcurvature"):
            if name == DEFAULT:
                cells[(family, DEFAULT)] = fmt(value)
            best = cells.get((family, "best value"))
            if best is None or value < best:
                cells[(family, "best value")] = value
                cells[(family, "libcurvature, best")] = (
                    f"{fmt(value)} ({name.replace('libcurvature ', '')})")
            continue
        if name not in columns:
            columns.append(name)
        cells[(family, name)] = fmt(value)
    lines = ["| Mesh | " + " | ".join(columns) + " |",
             "|---|" + "---:|" * len(columns)]
    for family, info in data["meshes"].items():
        lines.append(f"| {info['title']} | " + " | ".join(
            cells.get((family, c), "-") for c in columns) + " |")
    return "\n".join(lines) + "\n"


#: The estimator the benchmark's targets judge (--judge)
DEFAULT = "libcurvature default"
CGAL_BEST = "CGAL jet fitting, best"
#: The columns of the default's summary: the thesis's scheme, the
#: default, the fit alone, CGAL at its best configuration
SUMMARY = ("libcurvature SGAC", DEFAULT, "libcurvature fitted", CGAL_BEST)


def judge(name):
    """Make `name` (an option set of the run, e.g. one of --libcurvature)
    the estimator that the tables of targets, the summary and the peers
    ahead judge in place of the default."""
    global DEFAULT, SUMMARY
    SUMMARY = tuple(name if s == DEFAULT else s for s in SUMMARY)
    DEFAULT = name


def summary(data):
    """RMSE of k1^2 + k2^2 at the finest level (interior points), a row per
    mesh: the thesis's SGAC, the default, fitted, CGAL's best
    configuration, and the default's over CGAL's best (markdown)."""
    index = {(r["family"], r["estimator"], r["level"]): r
             for r in data["records"] if r["row"] == "interior"}
    lines = ["| Mesh (finest level) | SGAC | default | fitted | CGAL, best "
             "| default / CGAL |", "|---|---:|---:|---:|---:|---:|"]
    for family, info in data["meshes"].items():
        if not info["levels"]:      # every level's mesh failed (failures)
            continue
        finest = max(level["level"] for level in info["levels"])
        values = [index.get((family, name, finest), {}).get("total", {})
                  .get("rmse") for name in SUMMARY]
        if values[1] is None:
            continue
        ratio = (values[1] / max(values[3], metrics.ROUNDOFF)
                 if values[3] is not None else None)
        lines.append(f"| {info['title']} | "
                     + " | ".join(fmt(v) for v in values) + " | "
                     + fmt(ratio, 2) + " |")
    return "\n".join(lines) + "\n"


#: The measures of the table of peers ahead of the default
BEHIND_MEASURES = (("H", "rmse"), ("H", "max"), ("total", "rmse"),
                   ("total", "max"))


def behind(data):
    """Every peer ahead of the default somewhere (interior points, markdown):
    per mesh and peer, the measures in which it is ahead at the finest
    level with the ratio of its error to the default's, and the levels
    above the coarsest at which it is ahead in any measure.  The jet
    fitting takes part with its best configuration per level; errors below
    round-off (metrics.ROUNDOFF) are equal; the coarsest level counts only
    where it is the one level run (the benchmark's targets start above
    it)."""
    index = {(r["family"], r["estimator"], r["level"]): r
             for r in data["records"] if r["row"] == "interior"}

    def error(record, q, stat):
        value = record.get(q, {}).get(stat) if record else None
        if value is None or not np.isfinite(value):
            return None
        return max(value, metrics.ROUNDOFF)

    def ahead(peer, ours):
        return {(q, stat): error(peer, q, stat) / error(ours, q, stat)
                for q, stat in BEHIND_MEASURES
                if error(peer, q, stat) is not None
                and error(ours, q, stat) is not None
                and error(peer, q, stat) < error(ours, q, stat)}

    names = {"H": "H", "total": "κ"}
    lines = ["| Mesh | peer | ahead at the finest level (its error / the "
             "default's) | levels ahead |", "|---|---|---|---|"]
    for family, info in data["meshes"].items():
        levels = sorted(level["level"] for level in info["levels"])
        counted = levels[1:] or levels
        peers = [name for (f, row, name), _ in table_rows(data)
                 if f == family and row == "interior"
                 and not name.startswith("libcurvature")
                 and ", degree " not in name]
        for peer in peers:
            at = [n for n in counted
                  if ahead(index.get((family, peer, n)),
                           index.get((family, DEFAULT, n)))]
            if not at:
                continue
            finest = ahead(index.get((family, peer, counted[-1])),
                           index.get((family, DEFAULT, counted[-1])))
            cells = ", ".join(f"{names[q]} {stat} {fmt(r, 2)}"
                              for (q, stat), r in finest.items()) or "-"
            lines.append(f"| {info['title']} | {peer} | {cells} | "
                         + ", ".join(str(n) for n in at) + " |")
    return "\n".join(lines) + "\n"


def targets(data):
    """The ratios the benchmark's targets name, per level (markdown): the
    default's RMSE and max of total curvature over CGAL's best
    configuration's on the unstructured meshes (target <= 0.8 above the
    coarsest), its H error over CGAL's best on the snapped sphere (<= 0.8)
    and over faMesh's on the cube-sphere (<= 1), and its max relative H
    error on the T-junction pipes (<= 0.02)."""
    index = {(r["family"], r["row"], r["estimator"], r["level"]): r
             for r in data["records"]}

    def ratio(family, other, q, stat, level):
        a = index.get((family, "interior", DEFAULT, level))
        b = index.get((family, "interior", other, level))
        if not a or not b or q not in a or q not in b:
            return None
        return a[q][stat] / max(b[q][stat], metrics.ROUNDOFF)

    levels = data["levels"]
    lines = ["| Target | Mesh | " + " | ".join(f"level {n}" for n in levels)
             + " |", "|---|---|" + "---:|" * len(levels)]
    checks = [(f"κ {stat} / CGAL best's (<= 0.8)", family, CGAL_BEST,
               "total", stat)
              for family in ("sphere-gmsh", "torus-frontal", "torus-delaunay",
                             "torus-noise0.1", "torus-noise1")
              for stat in ("rmse", "max")]
    checks += [(f"H {stat} / CGAL best's (<= 0.8)", "snapped-sphere",
                CGAL_BEST, "H", stat) for stat in ("rmse", "max")]
    checks += [("H rmse / faMesh's (<= 1)", "sphere-cube",
                "OpenFOAM faMesh", "H", "rmse")]
    for name, family, other, q, stat in checks:
        if family not in data["meshes"]:
            continue
        cells = [fmt(ratio(family, other, q, stat, n), 2) for n in levels]
        lines.append(f"| {name} | {data['meshes'][family]['title']} | "
                     + " | ".join(cells) + " |")
    for family in ("tjunction-collinear", "tjunction-snapped"):
        if family in data["meshes"]:
            cells = [fmt(index[(family, "interior", DEFAULT, n)]["H"]["max"],
                         2) if (family, "interior", DEFAULT, n) in index
                     else "-" for n in levels]
            lines.append(f"| max rel. error H (<= 0.02) | "
                         f"{data['meshes'][family]['title']} | "
                         + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


#: The jet fitting configurations the targets of issue 30 compare with:
#: 2 and 3 rings, degrees 2-4
TARGET_RINGS = (2, 3)
TARGET_DEGREES = (2, 3, 4)
#: The target: the default's error at most this times the best of those
TARGET_RATIO = 0.8
#: The measures of the held-out targets
TARGET_MEASURES = (("H", "rmse"), ("H", "max"), ("total", "rmse"),
                   ("total", "max"))


def best_jet(data, family, level, q, stat):
    """(error, "dD rR") of the jet configuration of TARGET_RINGS and
    TARGET_DEGREES with the lowest error in one measure (interior points,
    configurations that fit every point), or None."""
    best = None
    for r in data["records"]:
        config = r.get("config") or {}
        if (r["family"], r["level"], r["row"]) != (family, level, "interior") \
                or r["group"] != estimators.CgalJet.name \
                or config.get("rings") not in TARGET_RINGS \
                or config.get("degree") not in TARGET_DEGREES \
                or r.get("n_failed", 0) or not r["n"] or q not in r:
            continue
        value = r[q][stat]
        if np.isfinite(value) and (best is None or value < best[0]):
            best = (value, f"d{config['degree']} r{config['rings']}")
    return best


def heldout_ratios(data, family, level):
    """{(q, stat): (the default's error over the best jet's in it, that
    jet's configuration)} at one level; {} without both."""
    index = {(r["family"], r["level"], r["row"], r["estimator"]): r
             for r in data["records"]}
    ours = index.get((family, level, "interior", DEFAULT))
    ratios = {}
    for q, stat in TARGET_MEASURES:
        best = best_jet(data, family, level, q, stat)
        if ours is None or best is None or q not in ours:
            continue
        ratios[(q, stat)] = (ours[q][stat] / max(best[0], metrics.ROUNDOFF),
                             best[1])
    return ratios


def heldout_targets(data):
    """The targets of issue 30 on the held-out meshes (markdown): the
    default's RMSE and maximum error of H and of k1^2 + k2^2 over the best
    CGAL jet configuration's in the same measure (2 or 3 rings, degree
    2-4, chosen afterwards per measure, mesh and level) at the finest
    level, each with that configuration; met where all four are at most
    TARGET_RATIO; and the levels above the coarsest where one is above it
    (the coarsest counts only where it is the one level run)."""
    names = {"H": "H", "total": "κ"}
    lines = ["| Mesh (finest level) | " + " | ".join(
        f"{names[q]} {stat} / CGAL's" for q, stat in TARGET_MEASURES)
        + f" | target (<= {TARGET_RATIO}) | levels missed |",
        "|---|" + "---:|" * len(TARGET_MEASURES) + "---|---|"]
    for family, info in data["meshes"].items():
        if family not in meshes.HELD_OUT:
            continue
        levels = sorted(level["level"] for level in info["levels"])
        if not levels:
            continue
        finest = heldout_ratios(data, family, levels[-1])
        cells = [f"{fmt(finest[m][0], 2)} ({finest[m][1]})" if m in finest
                 else "-" for m in TARGET_MEASURES]
        if not finest:
            verdict = "no CGAL (section)" if meshes.BY_KEY[family].section \
                else "not run"
        else:
            worst = max(finest, key=lambda m: finest[m][0])
            verdict = ("met" if finest[worst][0] <= TARGET_RATIO
                       else "missed") + (f" ({names[worst[0]]} {worst[1]} "
                                         f"{fmt(finest[worst][0])})")
        missed = [str(n) for n in (levels[1:] or levels)
                  if any(value > TARGET_RATIO for value, _
                         in heldout_ratios(data, family, n).values())]
        lines.append(f"| {info['title']} | " + " | ".join(cells)
                     + f" | {verdict} | {', '.join(missed) or '-'} |")
    return "\n".join(lines) + "\n"


def subset(data, keys):
    """The data of the families `keys` alone."""
    part = dict(data)
    part["meshes"] = {k: v for k, v in data["meshes"].items() if k in keys}
    part["records"] = [r for r in data["records"] if r["family"] in keys]
    part["failures"] = [f for f in data["failures"] if f["family"] in keys]
    return part


def sections(data):
    """Every table of the report on the meshes of `data`."""
    return (markdown(data)
            + "\nRMSE of κ at the finest level (interior points):\n\n"
            + matrix(data, "total")
            + "\nRMSE of H at the finest level (interior points):\n\n"
            + matrix(data, "H")
            + "\nWho wins (finest level):\n\n"
            + winners(data)
            + "\nThe default against the thesis's scheme and CGAL's best "
            "(RMSE of κ, finest level):\n\n" + summary(data)
            + "\nThe benchmark's targets (`"
            + DEFAULT + "`; ratios in this run):\n\n" + targets(data)
            + "\nPeers ahead of the default (above the coarsest level):"
            "\n\n" + behind(data))


#: The headings of the halves in the report
HALF_TITLES = {"tuning": "The tuning half (meshes.TUNING)",
               "heldout": "The held-out half (meshes.HELD_OUT)"}
HELDOUT_HEADING = ("## The targets of issue 30 on the held-out half "
                   "(`heldout_targets`)")


def report(data):
    """The report: each half's tables under its heading, then the
    held-out targets."""
    text = ""
    for name, keys in meshes.SPLIT.items():
        half = subset(data, keys)
        if half["meshes"]:
            text += f"## {HALF_TITLES[name]}\n\n" + sections(half) + "\n"
    held_out = subset(data, meshes.HELD_OUT)
    if held_out["meshes"]:
        text += (HELDOUT_HEADING + "\n\nThe default's error over the best "
                 "CGAL jet configuration's (2 or 3 rings, degree 2-4, the "
                 "best per measure, mesh and level, chosen afterwards; its "
                 "configuration in brackets), interior points, finest level; "
                 f"target <= {TARGET_RATIO} in all four; levels missed: those "
                 "above the coarsest where one of the four is above it.\n\n"
                 + heldout_targets(held_out))
    return text


def plot(data, quantity, path):
    """RMSE of one quantity over h, a panel per mesh family (PNG)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import NullFormatter
    rows = [(k, v) for k, v in table_rows(data)
            if k[1] == "interior" and quantity in v[max(v)]
            and ", degree " not in k[2]]
    families = list(dict.fromkeys(k[0] for k, _ in rows))
    if not families:
        return
    columns = 4
    nrows = (len(families) + columns - 1) // columns
    fig, axes = plt.subplots(nrows, columns, figsize=(4.2 * columns,
                                                      3.4 * nrows),
                             squeeze=False)
    names = list(dict.fromkeys(k[2] for k, _ in rows))
    cmap = plt.get_cmap("tab20")
    markers = "osD^v<>ph*"
    styles = {n: dict(color=cmap(i % 20), marker=markers[i % len(markers)],
                      ls="-" if n.startswith("libcurvature") else "--",
                      ms=3, lw=1) for i, n in enumerate(names)}
    if DEFAULT in styles:
        styles[DEFAULT].update(color="black", ls=":", lw=2, marker="")
    for ax, family in zip(axes.flat, families):
        for (fam, _, name), by_level in rows:
            if fam != family:
                continue
            levels = sorted(by_level)
            h = [by_level[n]["h"] for n in levels]
            e = [by_level[n][quantity]["rmse"] for n in levels]
            ax.loglog(h, e, label=name, **styles[name])
        ax.set_title(data["meshes"][family]["title"], fontsize=7)
        ax.set_xlabel("mean edge length h", fontsize=7)
        ax.tick_params(labelsize=6)
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.grid(True, which="both", lw=0.3)
    for ax in list(axes.flat)[len(families):]:
        ax.axis("off")
    label = {"H": "H", "total": "total curvature k1^2 + k2^2"}[quantity]
    fig.suptitle(f"RMSE of {label} (relative where the exact value is "
                 f"nowhere zero), interior points", fontsize=9)
    handles, labels = [], []
    for ax in axes.flat:
        for hnd, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(hnd)
                labels.append(lab)
    fig.legend(handles, labels, loc="lower center", ncol=5, fontsize=8)
    fig.tight_layout(rect=(0, 0.02 + 0.012 * (len(labels) // 5 + 1), 1,
                           0.97))
    fig.savefig(path, dpi=80)
    plt.close(fig)


def record_key(r):
    return (r["family"], r["level"], r["row"], r["estimator"])


def merged(earlier, later):
    """The earlier run's data with the later run's records in place of
    the same (mesh, level, row, estimator), its failures in place of the
    earlier failures of what it ran, and both commands."""
    replaced = {record_key(r) for r in later["records"]}
    ran = {(f["family"], f["level"], f["estimator"])
           for f in later["failures"]}
    ran |= {(r["family"], r["level"], r["estimator"])
            for r in later["records"]}
    data = dict(earlier)
    data["records"] = [r for r in earlier["records"]
                       if record_key(r) not in replaced] + later["records"]
    data["failures"] = [f for f in earlier["failures"]
                        if (f["family"], f["level"], f["estimator"])
                        not in ran] + later["failures"]
    data["meshes"] = {**earlier["meshes"], **later["meshes"]}
    data["command"] = (f"{earlier['command']}; then {later['command']} "
                       f"({later['date']})")
    return data


def parse(argv):
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("--short", action="store_true",
                        help="coarsest level only, one repetition, the "
                        "peers of SHORT_ESTIMATORS")
    parser.add_argument("--levels", default=None,
                        help="comma-separated levels 0-3 (default all)")
    parser.add_argument("--meshes", default=None,
                        help="mesh families (fnmatch patterns, commas): "
                        + " ".join(f.key for f in meshes.FAMILIES))
    parser.add_argument("--split", choices=sorted(meshes.SPLIT),
                        default=None,
                        help="one half of the families: tuning "
                        "(meshes.TUNING) or heldout (meshes.HELD_OUT)")
    parser.add_argument("--estimators", default=None,
                        help="estimators by name (fnmatch patterns, commas)")
    parser.add_argument("--libcurvature", action="append",
                        metavar="NAME=OPTIONS",
                        help="one more libcurvature option set (repeatable)")
    parser.add_argument("--repeat", type=int, default=None,
                        help="timing repetitions, median (default 3, "
                        "short 1)")
    parser.add_argument("--out", default=None,
                        help="output directory (default results/ next to "
                        "this script for a complete run, results/partial/ "
                        "for any subset)")
    parser.add_argument("--workdir", default=None,
                        help="keep the meshes and cases here")
    parser.add_argument("--no-plot", action="store_true")
    parser.add_argument("--report", metavar="JSON", default=None,
                        help="write the table and plots of an earlier "
                        "run's results.json, running nothing")
    parser.add_argument("--merge", metavar="JSON", default=None,
                        help="put this run's records in place of the same "
                        "(mesh, level, row, estimator) of an earlier run's "
                        "results.json, keeping the rest (a rerun of some "
                        "estimators after a change); output next to it "
                        "unless --out")
    parser.add_argument("--judge", metavar="NAME", default=DEFAULT,
                        help="the estimator the tables of targets judge "
                        "(default: %(default)s), e.g. an option set of "
                        "--libcurvature, with --report too")
    parser.add_argument("--debug", action="store_true")
    args = parser.parse_args(argv)
    if args.levels is None:
        args.levels = [0] if args.short else list(meshes.LEVELS)
    else:
        args.levels = [int(n) for n in args.levels.split(",")]
    if args.repeat is None:
        args.repeat = 1 if args.short else 3
    if args.out is None and args.merge:
        args.out = os.path.dirname(os.path.abspath(args.merge))
    if args.out is None:
        subset = (args.short or args.levels != list(meshes.LEVELS)
                  or args.meshes or args.split or args.estimators
                  or args.libcurvature)
        args.out = os.path.join(HERE, "results",
                                *(["partial"] if subset else []))
    if args.short and args.estimators is None:
        args.estimators = ",".join(SHORT_ESTIMATORS)
    return args


def main(argv=None):
    args = parse(sys.argv[1:] if argv is None else argv)
    judge(args.judge)
    if args.report:
        with open(args.report) as f:
            data = json.load(f)
    else:
        data = run_benchmark(args)
        if args.merge:
            with open(args.merge) as f:
                data = merged(json.load(f), data)
    os.makedirs(args.out, exist_ok=True)
    # A merged run reports (and keeps) everything; --report --split one
    # half of the stored numbers
    table = report(subset(data, meshes.SPLIT[args.split])
                   if args.split and args.report else data)
    with open(os.path.join(args.out, "table.md"), "w") as f:
        f.write(table)
    if not args.report:
        with open(os.path.join(args.out, "results.json"), "w") as f:
            json.dump(data, f, indent=1, default=float)
    if not args.no_plot:
        for q in ("H", "total"):
            plot(data, q, os.path.join(args.out, f"convergence_{q}.png"))
    print(table)
    return data


if __name__ == "__main__":
    main()
