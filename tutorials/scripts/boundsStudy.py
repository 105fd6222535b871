# SPDX-License-Identifier: GPL-3.0-or-later
"""What the bound studies of the tutorials share (sbendCurvature's
compareBounds.py, motorBikeCurvature's motorBikeBounds.py,
bendCurvature's bendBounds.py): an optimisationDict set up for one run
(update method, the curvature bound or no curvature constraint), the
objective files and the log of adjointOptimisationFoam, when a run reached
its bound, the changes against the derivatives' predictions, the table of
every run and cycle, and the pictures.
"""

import glob
import os
import re
import sys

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


def control_points(case, cycle, box):
    """The control points of the design of a cycle of the B-spline box
    named box (the first cycle's are <box>cpsBsplines0, those after cycle
    c's update <box>cpsBsplines<c+1>)."""
    name = box + "cpsBsplines" + str(0 if cycle == 1 else cycle)
    with open(os.path.join(case, "constant", "controlPoints", name)) as f:
        text = f.read()
    body = text[text.index("controlPoints"):]
    return np.array(re.findall(r"\(\s*(\S+)\s+(\S+)\s+(\S+)\s*\)", body),
                    dtype=float)


def derivatives(case, cycle, box, flow=None):
    """dC/db of a cycle's design, a row per control point of the box, or
    with flow (the flow adjoint solver's name) the flow objective's dJ/db;
    None where the cycle wrote none."""
    if flow:
        path = os.path.join(case, "optimisation",
                            "volumetricBSplinesFIDerivatives",
                            f"volumetricBSplinesFI{flow}{cycle}")
    else:
        path = os.path.join(case, "optimisation",
                            "adjointCurvatureDerivatives", f"curvature{cycle}")
    if not os.path.exists(path):
        return None
    rows = np.loadtxt(path, comments="#", ndmin=2)
    # The flow's file has the active control points only, and the parts
    # of the derivative after the total
    result = np.zeros((len(control_points(case, cycle, box)), 3))
    result[rows[:, 0].astype(int)] = rows[:, 1:4]
    return result


def predicted_changes(case, cycles, values, box, flow=None):
    """Per step from a cycle's design to the next: the change of the
    values (C, or with flow the flow objective) and the change their
    derivative predicted, dJ/db . (b_next - b), as rows (actual,
    predicted)."""
    changes = []
    for k in range(len(cycles) - 1):
        dJdb = derivatives(case, cycles[k], box, flow)
        if dJdb is None:
            return None
        step = control_points(case, cycles[k + 1], box) - \
            control_points(case, cycles[k], box)
        changes.append((values[k + 1] - values[k], float(np.sum(dJdb * step))))
    return np.array(changes)


def changes_text(changes):
    """Actual/predicted per step, and their ratio where the prediction is
    at least a tenth of the largest (a step along the bound predicts no
    change, and its ratio is round-off over round-off)."""
    largest = np.abs(changes[:, 1]).max()
    return " ".join(
        f"{a:+.3g}/{p:+.3g}" + (f" ({a / p:.3f})" if abs(p) >= 0.1 * largest
                                else "")
        for a, p in changes)


def cycle_blocks(case):
    """The text of each optimisation cycle in CASE/log.adjointOptimisationFoam
    (the first block: what comes before cycle 1)."""
    with open(os.path.join(case, "log.adjointOptimisationFoam")) as f:
        return re.split(r"\nOptimisation cycle \d+", f.read())


def objective_per_cycle(case, label):
    """The flow objective of each completed cycle's design (a run that
    failed stops at the last cycle that wrote its sensitivities): the last
    value of the log's line "<label> : <value>" in the cycle (the mean
    over the cycle's averaged iterations where the primal averages; the
    objective file has the last iterate's value in some runs and the mean
    in others, by v1912's update path)."""
    return np.array([float(re.findall(r"\n" + label + r" : (\S+)", block)[-1])
                     for block in cycle_blocks(case)[1:]
                     if "Writing control point sensitivities" in block])


def cost(case):
    """Per cycle of CASE/log.adjointOptimisationFoam: the CPU time of the
    curvature's value and dC/dx (the objective's log line) with dC/db
    (adjointCurvature's), and of the whole cycle (ExecutionTime from one
    cycle's start to the next's)."""
    cycles = cycle_blocks(case)[1:]
    curvature, total = [], []
    previous = None
    for block in cycles:
        times = [float(t) for t in re.findall(r"ExecutionTime = (\S+) s",
                                              block)]
        seconds = re.findall(r"value and dC/dx: (\S+) s", block) + \
            re.findall(r"control points from dJ/dx in (\S+) s", block)
        if times and seconds:
            start = previous if previous is not None else 0.0
            total.append(times[-1] - start)
            curvature.append(sum(float(t) for t in seconds))
        if times:
            previous = times[-1]
    return np.array(curvature), np.array(total)


def constraint_per_cycle(case):
    """C and the largest face total curvature of each completed cycle's
    design, as the objective computed them (its log line with the
    sensitivities: the feature points of the start)."""
    values = []
    for block in cycle_blocks(case)[1:]:
        m = re.search(r"curvature objective curvature: C = (\S+), "
                      r"max kappa_f = (\S+),.*value and dC/dx", block)
        if m and "Writing control point sensitivities" in block:
            values.append((float(m.group(1)), float(m.group(2))))
    return np.array(values)


def run_data(case, box, flow, label):
    """A run's per-cycle data for comparison(): the flow objective (the
    log's label, of the flow adjoint solver flow), C, the largest face,
    J, kappa_max, and the changes of C and of the objective against
    their derivatives' predictions."""
    objective = objective_per_cycle(case, label)
    constraint = constraint_per_cycle(case)
    n = min(len(objective), len(constraint))
    cycles = np.arange(1, n + 1)
    objective, C = objective[:n], constraint[:n, 0]
    J = series(case, "curvaturecurvature")
    r = min_radius(case)
    return dict(cycles=cycles, objective=objective, C=C,
                largest=constraint[:n, 1],
                J=None if J is None else per_cycle(J)[:n, 1],
                kappa_max=None if r is None else 1 / r**2,
                changes=predicted_changes(case, cycles, C, box),
                objectiveChanges=predicted_changes(case, cycles, objective,
                                                   box, flow))


def study_summary(root, data, objective, largest=False):
    """comparison()'s summary and table of the runs data (run_data) in
    root, with per run the changes against their predictions and the
    curvature's share of the cycle's time.  The bound holds C, or with
    largest the largest face (biasCorrection maxRatio)."""
    if largest:
        summary, lines = comparison(
            data, objective, extra=(("C", "C"),))
    else:
        summary, lines = comparison(
            data, objective, bounded="C", bounded_label="C",
            extra=(("largest", "max(kappa_f)"),))
    for name, d in data.items():
        if d["objectiveChanges"] is not None:
            summary.append(
                f"{name}: change of the {objective} / predicted per step "
                + changes_text(d["objectiveChanges"]))
        if d["changes"] is not None:
            summary.append(
                f"{name}: change of C / predicted per step "
                + changes_text(d["changes"]))
            curvature, total = cost(os.path.join(root, name))
            if len(total):
                summary.append(
                    f"{name}: curvature value, dC/dx and dC/db "
                    f"{np.median(curvature):.3g} s of a cycle's "
                    f"{np.median(total):.3g} s (medians, CPU of the master: "
                    f"{100 * np.median(curvature / total):.2f} %)")
    return summary, lines


def surface(case, time, result="patchCurvature"):
    """Points, faces and face total curvature of the constrained walls at a
    time (the patchCurvature utility's VTK polydata of the result
    name)."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(case, "postProcessing", result,
                                    str(time), result + ".vtp"))
    reader.Update()
    data = reader.GetOutput()
    points = vtk_to_numpy(data.GetPoints().GetData())
    faces = [[data.GetCell(i).GetPointId(j)
              for j in range(data.GetCell(i).GetNumberOfPoints())]
             for i in range(data.GetNumberOfCells())]
    values = vtk_to_numpy(data.GetCellData().GetArray("totalCurvature"))
    return points, faces, values


def plot_walls(panels, path, title, change=True, view=(20, -150)):
    """The walls' total curvature as 3D panels side by side, panels a list
    of (case, time, title) with the same surface (one colour scale), and
    with change the change from the first panel to the last; saved to
    path."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    walls = [(surface(case, time), label) for case, time, label in panels]
    (p0, faces, v0), _ = walls[0]
    (p1, _, v1), _ = walls[-1]
    shown = [(points, values, label, "viridis")
             for (points, _, values), label in walls]
    if change:
        shown.append((p1, v1 - v0, "change", "coolwarm"))
    fig = plt.figure(figsize=(5 * len(shown), 5.5))
    vmax = max(values.max() for (_, _, values), _ in walls)
    largest_change = np.abs(v1 - v0).max() or 1
    for k, (points, values, label, cmap) in enumerate(shown):
        ax = fig.add_subplot(1, len(shown), k + 1, projection="3d")
        norm = (matplotlib.colors.Normalize(0, vmax) if cmap == "viridis"
                else matplotlib.colors.Normalize(-largest_change,
                                                 largest_change))
        colours = plt.get_cmap(cmap)(norm(values))
        ax.add_collection3d(Poly3DCollection(
            [points[f] for f in faces], facecolors=colours,
            edgecolors="0.3", linewidths=0.2))
        lo, hi = points.min(axis=0), points.max(axis=0)
        centre, half = (lo + hi) / 2, (hi - lo).max() / 2
        for axis, c in zip("xyz", centre):
            getattr(ax, f"set_{axis}lim")(c - half, c + half)
            getattr(ax, f"set_{axis}label")(axis)
        ax.view_init(elev=view[0], azim=view[1])
        ax.set_title(label, fontsize=10)
        fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax,
                     shrink=0.6, label="k1^2 + k2^2 [1/m^2]")
    moved = np.linalg.norm(p1 - p0, axis=1)
    fig.suptitle(f"{title}, largest point displacement "
                 f"{moved.max() * 1e3:.2f} mm")
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def plot_history(data, path, labels, styles, objective_label, bounded=(),
                 widths=None, largest=False):
    """Per cycle of each run: the flow objective, C and the largest face,
    with the kappa_max of the runs named in bounded on C's panel (or with
    largest, biasCorrection maxRatio, on the largest face's); saved to
    path."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    widths = widths or {}
    fig, ax = plt.subplots(3, 1, figsize=(8, 10), sharex=True)
    for name, d in data.items():
        style = dict(marker="o", label=labels[name], **widths.get(name, {}))
        ax[0].plot(d["cycles"], d["objective"], styles[name], **style)
        ax[1].plot(d["cycles"], d["C"], styles[name], **style)
        ax[2].plot(d["cycles"], d["largest"], styles[name], **style)
    for name in bounded:
        if name in data:
            ax[2 if largest else 1].axhline(
                data[name]["kappa_max"], color=styles[name][0], lw=0.8,
                ls="-.", label=f"kappa_max = 1/minRadius^2 ({name})")
    ax[0].set_ylabel(objective_label)
    ax[1].set_ylabel("C: L^3 mean of k1^2 + k2^2 [1/m^2]")
    ax[2].set_ylabel("largest face k1^2 + k2^2 [1/m^2]")
    ax[2].set_xlabel("cycle")
    for a in ax:
        a.grid(True)
        a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main(report, usage):
    """The command line of a study's script: setup CASE METHOD
    [MINRADIUS] (setup()) or report ROOT (report(ROOT)); else usage."""
    command = sys.argv[1] if len(sys.argv) > 1 else ""
    if command == "setup":
        setup(sys.argv[2], sys.argv[3],
              float(sys.argv[4]) if len(sys.argv) > 4 else None)
    elif command == "report":
        report(sys.argv[2])
    else:
        raise SystemExit(usage)
