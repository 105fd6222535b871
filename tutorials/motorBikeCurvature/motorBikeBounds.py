#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The motorBike optimised for drag several ways, with libcurvatureAdjoint's
activeSetSQP and v1912's equality SQP (Allrun drives it).

    motorBikeBounds.py setup CASE METHOD [MINRADIUS]
        edits CASE/system/optimisationDict: the update method and the
        curvature constraint's minRadius
    motorBikeBounds.py report ROOT
        per run in ROOT (drag, above, below, aboveSQP, belowSQP): the drag,
        the constraint value C (the L^3 mean of the face total curvature of
        the constrained walls, as the objective computed it), its bound
        kappa_max = 1/r^2, J = C - kappa_max and the largest face total
        curvature per cycle;
        per cycle of the bounded runs, the change of C against the change
        dC/db . (b_next - b) its derivative predicted; the walls' total
        curvature at the start and at the end of the run "below".  Writes
        ROOT/boundsComparison.txt, boundsComparison.png and
        totalCurvature_below.png
"""

import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(
    os.environ.get("LIBCURVATURE_DIR",
                   os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..")),
    "tutorials", "scripts"))
from boundsStudy import (  # noqa: E402
    comparison, min_radius, per_cycle, series)
from boundsStudy import setup  # noqa: E402

RUNS = ("drag", "above", "below", "aboveSQP", "belowSQP")
LABELS = {
    "drag": "drag alone (activeSetSQP, the constraint inactive)",
    "above": "bound above the start, activeSetSQP",
    "below": "bound below the start, activeSetSQP",
    "aboveSQP": "bound above, v1912 SQP (equality)",
    "belowSQP": "bound below, v1912 SQP (equality)",
}
STYLES = {"drag": "k-", "above": "b-", "below": "r-", "aboveSQP": "b--",
          "belowSQP": "r--"}
#: The result name of the patchCurvature utility's runs (Allrun: the
#: pictures' fields)
RESULT = "patchCurvature"


def control_points(case, cycle):
    """The control points of the design of a cycle (the first cycle's are
    boxcpsBsplines0, those after cycle c's update boxcpsBsplines<c+1>)."""
    name = "boxcpsBsplines" + str(0 if cycle == 1 else cycle)
    with open(os.path.join(case, "constant", "controlPoints", name)) as f:
        text = f.read()
    body = text[text.index("controlPoints"):]
    return np.array(re.findall(r"\(\s*(\S+)\s+(\S+)\s+(\S+)\s*\)", body),
                    dtype=float)


def derivatives(case, cycle, drag=False):
    """dC/db (or, drag, the drag's dJ/db) of a cycle's design, a row per
    control point, or None."""
    if drag:
        path = os.path.join(case, "optimisation",
                            "volumetricBSplinesFIDerivatives",
                            f"volumetricBSplinesFIadjS1{cycle}")
    else:
        path = os.path.join(case, "optimisation",
                            "adjointCurvatureDerivatives", f"curvature{cycle}")
    if not os.path.exists(path):
        return None
    rows = np.loadtxt(path, comments="#", ndmin=2)
    # The flow's file has the active control points only, and the parts
    # of the derivative after the total
    result = np.zeros((len(control_points(case, cycle)), 3))
    result[rows[:, 0].astype(int)] = rows[:, 1:4]
    return result


def predicted_changes(case, cycles, values, drag=False):
    """Per step from a cycle's design to the next: the change of the
    values (C, or the drag) and the change their derivative predicted,
    dJ/db . (b_next - b), as rows (actual, predicted)."""
    changes = []
    for k in range(len(cycles) - 1):
        dJdb = derivatives(case, cycles[k], drag)
        if dJdb is None:
            return None
        step = control_points(case, cycles[k + 1]) - \
            control_points(case, cycles[k])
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


def drag_per_cycle(case):
    """The drag of each completed cycle's design (a run that failed stops
    at the last cycle that wrote its sensitivities): the force objective's
    mean over the cycle's averaged iterations, its last value in the
    cycle's log (the objective file has the last iterate's value in some
    runs and the mean in others, by v1912's update path)."""
    return np.array([float(re.findall(r"\nforce : (\S+)", block)[-1])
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


def run_data(case):
    drag = drag_per_cycle(case)
    constraint = constraint_per_cycle(case)
    n = min(len(drag), len(constraint))
    cycles = np.arange(1, n + 1)
    drag, C = drag[:n], constraint[:n, 0]
    J = series(case, "curvaturecurvature")
    r = min_radius(case)
    return dict(cycles=cycles, objective=drag, C=C,
                largest=constraint[:n, 1],
                J=None if J is None else per_cycle(J)[:n, 1],
                kappa_max=None if r is None else 1 / r**2,
                changes=predicted_changes(case, cycles, C),
                dragChanges=predicted_changes(case, cycles, drag, True))


def surface(case, time):
    """Points, faces and face total curvature of the constrained walls at a
    time (the utility's VTK polydata)."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(case, "postProcessing", RESULT,
                                    str(time), RESULT + ".vtp"))
    reader.Update()
    data = reader.GetOutput()
    points = vtk_to_numpy(data.GetPoints().GetData())
    faces = [[data.GetCell(i).GetPointId(j)
              for j in range(data.GetCell(i).GetNumberOfPoints())]
             for i in range(data.GetNumberOfCells())]
    values = vtk_to_numpy(data.GetCellData().GetArray("totalCurvature"))
    return points, faces, values


def plot_walls(case, first, last, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    p0, faces, v0 = surface(case, first)
    p1, _, v1 = surface(case, last)
    moved = np.linalg.norm(p1 - p0, axis=1)
    panels = ((p0, v0, f"total curvature, cycle {first}", "viridis"),
              (p1, v1, f"total curvature, cycle {last}", "viridis"),
              (p1, v1 - v0, "change", "coolwarm"))
    fig = plt.figure(figsize=(15, 5.5))
    vmax = max(v0.max(), v1.max())
    change = np.abs(v1 - v0).max() or 1
    for k, (points, values, title, cmap) in enumerate(panels):
        ax = fig.add_subplot(1, 3, k + 1, projection="3d")
        norm = (matplotlib.colors.Normalize(0, vmax) if k < 2 else
                matplotlib.colors.Normalize(-change, change))
        colours = plt.get_cmap(cmap)(norm(values))
        ax.add_collection3d(Poly3DCollection(
            [points[f] for f in faces], facecolors=colours,
            edgecolors="0.3", linewidths=0.2))
        lo, hi = points.min(axis=0), points.max(axis=0)
        centre, half = (lo + hi) / 2, (hi - lo).max() / 2
        for axis, c in zip("xyz", centre):
            getattr(ax, f"set_{axis}lim")(c - half, c + half)
            getattr(ax, f"set_{axis}label")(axis)
        ax.view_init(elev=20, azim=-150)
        ax.set_title(title, fontsize=10)
        fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax,
                     shrink=0.6, label="k1^2 + k2^2 [1/m^2]")
    fig.suptitle(f"{os.path.basename(case)}: the constrained walls, largest "
                 f"point displacement {moved.max() * 1e3:.2f} mm")
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def report(root):
    data = {name: run_data(os.path.join(root, name)) for name in RUNS
            if os.path.isdir(os.path.join(root, name, "optimisation"))}
    summary, lines = comparison(
        data, "drag", bounded="C", bounded_label="C",
        extra=(("largest", "max(kappa_f)"),))
    for name, d in data.items():
        if d["dragChanges"] is not None:
            summary.append(
                f"{name}: change of the drag / predicted per step "
                + changes_text(d["dragChanges"]))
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
    with open(os.path.join(root, "boundsComparison.txt"), "w") as f:
        f.write("\n".join(summary) + "\n\n" + "\n".join(lines) + "\n")
    print("\n".join(summary))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    widths = {"drag": dict(lw=6, alpha=0.3)}
    fig, ax = plt.subplots(3, 1, figsize=(8, 10), sharex=True)
    for name, d in data.items():
        style = dict(marker="o", label=LABELS[name], **widths.get(name, {}))
        ax[0].plot(d["cycles"], d["objective"], STYLES[name], **style)
        ax[1].plot(d["cycles"], d["C"], STYLES[name], **style)
        ax[2].plot(d["cycles"], d["largest"], STYLES[name], **style)
    for name in ("above", "below"):
        if name in data:
            ax[1].axhline(data[name]["kappa_max"], color=STYLES[name][0],
                          lw=0.8, ls="-.",
                          label=f"kappa_max = 1/minRadius^2 ({name})")
    ax[0].set_ylabel("drag coefficient")
    ax[1].set_ylabel("C: L^3 mean of k1^2 + k2^2 [1/m^2]")
    ax[2].set_ylabel("largest face k1^2 + k2^2 [1/m^2]")
    ax[2].set_xlabel("cycle")
    for a in ax:
        a.grid(True)
        a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(root, "boundsComparison.png"), dpi=110)
    if "below" in data:
        cycles = data["below"]["cycles"]
        plot_walls(os.path.join(root, "below"), cycles[0], cycles[-1],
                   os.path.join(root, "totalCurvature_below.png"))
    print("Wrote boundsComparison.png, boundsComparison.txt"
          + (", totalCurvature_below.png" if "below" in data else ""))


if __name__ == "__main__":
    command = sys.argv[1] if len(sys.argv) > 1 else ""
    if command == "setup":
        setup(sys.argv[2], sys.argv[3],
              float(sys.argv[4]) if len(sys.argv) > 4 else None)
    elif command == "report":
        report(sys.argv[2])
    else:
        raise SystemExit(__doc__)
