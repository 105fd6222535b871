#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The 90-degree bend optimised for its total-pressure losses with and
without a curvature bound (Allrun drives it).

    bendBounds.py setup CASE METHOD [MINRADIUS]
        edits CASE/system/optimisationDict: the update method and the
        curvature constraint's minRadius
    bendBounds.py report ROOT
        per run in ROOT (losses, bounded, boundedSQP) and cycle: the
        losses, the constraint value C (the L^3 mean of the face total
        curvature of the walls, as the objective computed it), its bound
        kappa_max = 1/r^2, J and the largest face total curvature; per
        step the changes of C and of the losses against the changes their
        derivatives predicted; the walls of the start and of each run's
        last cycle at mid-height (outline, and the total curvature of the
        inner and outer walls along the duct).  Writes
        ROOT/boundsComparison.txt, boundsComparison.png and bendWalls.png
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(
    os.environ.get("LIBCURVATURE_DIR",
                   os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..")),
    "tutorials", "scripts"))
from boundsStudy import (  # noqa: E402
    main, plot_history, run_data, study_summary, surface)

RUNS = ("losses", "bounded", "boundedSQP")
LABELS = {
    "losses": "losses alone (activeSetSQP, the constraint inactive)",
    "bounded": "minRadius 0.085 m, activeSetSQP",
    "boundedSQP": "minRadius 0.085 m, v1912 SQP (equality)",
}
STYLES = {"losses": "k-", "bounded": "r-", "boundedSQP": "r--"}
#: The B-spline box of constant/dynamicMeshDict, the flow adjoint solver
#: and the label of its objective's value in the log
BOX, FLOW, LABEL = "bend", "as1", "losses"

#: The bend of system/blockMeshDict: its centre is the origin, the walls'
#: radii, the mean radius and the section's height
R_INNER, R_OUTER, R_MEAN, HEIGHT = 0.1, 0.2, 0.15, 0.1


def along(points):
    """Of points of the start's walls: the distance s along the duct's
    centre line (0 where the bend starts, negative in the inlet leg, the
    bend's length 0.15 pi/2 where it ends) and the radius r from the
    bend's axis (R_INNER on the inner wall, R_OUTER on the outer)."""
    x, y = points[:, 0], points[:, 1]
    bend_length = R_MEAN * np.pi / 2
    s = np.where(x < 0, x, np.where(
        y < 0, bend_length - y, R_MEAN * (np.pi / 2 - np.arctan2(y, x))))
    r = np.where(x < 0, y, np.where(y < 0, x, np.hypot(x, y)))
    return s, r


def mid_height(case, time):
    """The walls at a time: the outline of the inner and outer walls at
    mid-height (their points there, in the order along the duct) and
    the total curvature of their faces in the row above mid-height,
    against s; the points and faces identified on the start (time 1)."""
    start, faces, _ = surface(case, 1)
    points, _, values = surface(case, time)
    s, r = along(start)
    centres = np.array([start[f].mean(axis=0) for f in faces])
    s_face, r_face = along(centres)
    h = HEIGHT / 24
    result = {}
    for wall, radius in (("inner", R_INNER), ("outer", R_OUTER)):
        line = np.flatnonzero(np.isclose(r, radius)
                              & np.isclose(start[:, 2], HEIGHT / 2))
        line = line[np.argsort(s[line])]
        # (a face's centre lies inside its arc by the chord's sagitta)
        row = np.flatnonzero((np.abs(r_face - radius) < h)
                             & np.isclose(centres[:, 2], HEIGHT / 2 + h))
        row = row[np.argsort(s_face[row])]
        result[wall] = (points[line], s_face[row], values[row])
    return result


def plot_walls(root, data, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    first = next(iter(data.values()))["cycles"][0]
    designs = [("start", os.path.join(root, next(iter(data))), first, "0.5")]
    designs += [(f"{name}, cycle {d['cycles'][-1]} (losses "
                 f"{100 * (d['objective'][-1] / d['objective'][0] - 1):+.1f}"
                 f" %, largest face {d['largest'][-1]:.0f} 1/m^2)",
                 os.path.join(root, name), d["cycles"][-1], STYLES[name])
                for name, d in data.items()]
    fig, ax = plt.subplots(3, 1, figsize=(8, 12))
    for label, case, time, style in designs:
        walls = mid_height(case, time)
        for k, wall in enumerate(("inner", "outer")):
            line, s, values = walls[wall]
            ax[0].plot(line[:, 0], line[:, 1], style,
                       label=label if k == 0 else None)
            ax[1 + k].plot(s, values, style, marker=".", label=label)
    kappa = [d["kappa_max"] for name, d in data.items() if name != "losses"]
    for a in ax[1:]:
        if kappa:
            a.axhline(kappa[0], color="r", lw=0.8, ls="-.",
                      label="kappa_max = 1/minRadius^2")
        a.axvspan(0, R_MEAN * np.pi / 2, color="0.9")
        a.set_xlim(-0.15, R_MEAN * np.pi / 2 + 0.15)
        a.set_xlabel("s along the centre line [m] (shaded: the bend)")
    ax[0].set_aspect("equal")
    ax[0].set_xlim(-0.15, 0.25)
    ax[0].set_ylim(-0.15, 0.25)
    ax[0].set_xlabel("x [m]")
    ax[0].set_ylabel("y [m]")
    ax[0].set_title("inner and outer wall at mid-height (z = 0.05 m)")
    ax[1].set_ylabel("inner wall k1^2 + k2^2 [1/m^2]")
    ax[2].set_ylabel("outer wall k1^2 + k2^2 [1/m^2]")
    for a in ax:
        a.grid(True)
        a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def report(root):
    data = {name: run_data(os.path.join(root, name), BOX, FLOW, LABEL)
            for name in RUNS
            if os.path.isdir(os.path.join(root, name, "optimisation"))}
    summary, lines = study_summary(root, data, "losses", largest=True)
    with open(os.path.join(root, "boundsComparison.txt"), "w") as f:
        f.write("\n".join(summary) + "\n\n" + "\n".join(lines) + "\n")
    print("\n".join(summary))
    plot_history(data, os.path.join(root, "boundsComparison.png"), LABELS,
                 STYLES, "total-pressure losses (PtLosses) [m^5/s^3]",
                 bounded=("bounded",),
                 widths={"losses": dict(lw=6, alpha=0.3)}, largest=True)
    plot_walls(root, data, os.path.join(root, "bendWalls.png"))
    print("Wrote boundsComparison.png, boundsComparison.txt, bendWalls.png")


if __name__ == "__main__":
    main(report, __doc__)
