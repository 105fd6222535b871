# SPDX-License-Identifier: GPL-3.0-or-later
"""What the bound studies of the tutorials share (sbendCurvature's
compareBounds.py, motorBikeCurvature's motorBikeBounds.py): an
optimisationDict set up for one run (update method, the curvature bound or
no curvature constraint), the objective files of adjointOptimisationFoam,
when a run reached its bound, and the table of every run and cycle.
"""

import glob
import os
import re

import numpy as np

#: The update methods a run chooses between: libcurvatureAdjoint's
#: inequality SQP, and v1912's SQP (equalities) with its stock coefficients
UPDATE_METHODS = {
    "activeSetSQP": """
    updateMethod
    {
        method  activeSetSQP;
    }""",
    "SQP": """
    updateMethod
    {
        method  SQP;
        SQP
        {
            etaHessian        0.8;
            nSteepestDescent  1;
            scaleFirstHessian true;
        }
    }""",
}


def block_span(text, keyword):
    """(start, end) of the first dictionary block 'keyword { ... }' in
    text."""
    start = re.search(r"\n\s*" + keyword + r"\s*\n\s*\{", text).start()
    i = text.index("{", start)
    depth = 0
    for j in range(i, len(text)):
        depth += {"{": 1, "}": -1}.get(text[j], 0)
        if depth == 0:
            return start, j + 1
    raise ValueError(f"unbalanced block {keyword}")


def setup(case, method, min_radius=None, solver="curvature", edits=()):
    """Edits case/system/optimisationDict for one run: the update method
    (UPDATE_METHODS), and the adjoint solver named solver (the curvature
    constraint) bounded by minRadius min_radius, its bound entry replaced
    and the regular-expression edits applied; without min_radius the
    solver goes (the objective alone)."""
    if method not in UPDATE_METHODS:
        raise SystemExit(f"unknown method {method}: one of "
                         f"{' '.join(UPDATE_METHODS)}")
    path = os.path.join(case, "system", "optimisationDict")
    with open(path) as f:
        text = f.read()
    if min_radius is None:
        start, end = block_span(text, solver)
        text = text[:start] + text[end:]
    else:
        for pattern, replacement in edits:
            text = re.sub(pattern, replacement, text)
        text = re.sub(r"\b(bound|minRadius)\s+\S+;",
                      f"minRadius       {min_radius};", text)
    start, end = block_span(text, "updateMethod")
    text = text[:start] + UPDATE_METHODS[method] + text[end:]
    with open(path, "w") as f:
        f.write(text)


def min_radius(case):
    """The minRadius of case's optimisationDict, or None."""
    with open(os.path.join(case, "system", "optimisationDict")) as f:
        m = re.search(r"minRadius\s+(\S+);", f.read())
    return float(m.group(1)) if m else None


def series(case, pattern):
    """The rows (time, value) of the objective file matching pattern, or
    None."""
    paths = glob.glob(os.path.join(case, "optimisation", "objective", "0",
                                   pattern))
    return np.loadtxt(paths[0], ndmin=2) if paths else None


def per_cycle(rows):
    """The value at the end of each cycle of an objective file that has a
    row per primal iteration too (times between the cycles'): the rows of
    whole times."""
    whole = np.abs(rows[:, 0] - np.round(rows[:, 0])) < 1e-9
    return rows[whole]


def reached(over, tolerance=0.01):
    """The first cycle at the bound (to tolerance), over = largest /
    kappa_max - 1 per cycle: from above, the first at most 1 % over it;
    from below, the first within 1 % under it."""
    if over[0] > tolerance:
        hits = np.flatnonzero(over <= tolerance)
    else:
        hits = np.flatnonzero(over >= -tolerance)
    return hits[0] if hits.size else None


def comparison(data, objective, bounded="largest",
               bounded_label="max(kappa_f)", extra=()):
    """The summary (a line per run) and the table (a row per run and
    cycle) of runs data = {name: dict(cycles, objective, J, kappa_max and
    the bounded quantity under the key bounded)}: the objective named
    objective, the quantity the bound kappa_max holds (bounded_label), and
    the columns extra, (key, label) pairs of more per-cycle values."""
    lines = [f"# run cycle {objective} {bounded_label} kappa_max J"
             + "".join(f" {label}" for _, label in extra)]
    summary = []
    for name, d in data.items():
        values = d[bounded]
        for k, c in enumerate(d["cycles"]):
            lines.append(
                f"{name} {c} {d['objective'][k]:.10g} {values[k]:.6g} "
                + (f"{d['kappa_max']:.6g} {d['J'][k]:.4g}"
                   if d["kappa_max"] else "- -")
                + "".join(f" {d[key][k]:.6g}" for key, _ in extra))
        change = d["objective"][-1] / d["objective"][0] - 1
        text = (f"{name}: {objective} {d['objective'][0]:.6e} -> "
                f"{d['objective'][-1]:.6e} ({100 * change:+.2f} %), "
                f"{bounded_label} {values[0]:.4f} -> {values[-1]:.4f}")
        if d["kappa_max"]:
            over = values / d["kappa_max"] - 1
            first = reached(over)
            text += f", kappa_max {d['kappa_max']:.4f}"
            if first is None:
                text += ", never reached"
            else:
                text += (f", reached at cycle {d['cycles'][first]}, from "
                         f"then {bounded_label}/kappa_max - 1 in "
                         f"[{over[first:].min():+.4f}, "
                         f"{over[first:].max():+.4f}]")
        summary.append(text)
    return summary, lines
