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
import sys

sys.path.insert(0, os.path.join(
    os.environ.get("LIBCURVATURE_DIR",
                   os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..")),
    "tutorials", "scripts"))
from boundsStudy import (  # noqa: E402
    main, plot_history, plot_walls, run_data, study_summary)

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
#: The B-spline box of constant/dynamicMeshDict, the flow adjoint solver
#: and the label of its objective's value in the log
BOX, FLOW, LABEL = "box", "adjS1", "force"


def report(root):
    data = {name: run_data(os.path.join(root, name), BOX, FLOW, LABEL)
            for name in RUNS
            if os.path.isdir(os.path.join(root, name, "optimisation"))}
    summary, lines = study_summary(root, data, "drag")
    with open(os.path.join(root, "boundsComparison.txt"), "w") as f:
        f.write("\n".join(summary) + "\n\n" + "\n".join(lines) + "\n")
    print("\n".join(summary))
    plot_history(data, os.path.join(root, "boundsComparison.png"), LABELS,
                 STYLES, "drag coefficient", bounded=("above", "below"),
                 widths={"drag": dict(lw=6, alpha=0.3)})
    if "below" in data:
        cycles = data["below"]["cycles"]
        case = os.path.join(root, "below")
        plot_walls([(case, cycles[0], f"total curvature, cycle {cycles[0]}"),
                    (case, cycles[-1],
                     f"total curvature, cycle {cycles[-1]}")],
                   os.path.join(root, "totalCurvature_below.png"),
                   "below: the constrained walls")
    print("Wrote boundsComparison.png, boundsComparison.txt"
          + (", totalCurvature_below.png" if "below" in data else ""))


if __name__ == "__main__":
    main(report, __doc__)
