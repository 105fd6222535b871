#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The sbend optimised three ways, with the inequality update method
activeSetSQP and v1912's equality SQP (Allrun.bounds drives it).

    compareBounds.py setup CASE METHOD [MINRADIUS]
        edits CASE/system/optimisationDict: the update method (activeSetSQP
        or SQP, the stock coefficients), and the curvature constraint as the
        physical bound minRadius (aggregate mean, the default L^3 mean,
        with its maxRatio correction), or no curvature constraint at all
    compareBounds.py refine CASE ORIGINAL
        after refineMesh: moves the new points of the walls onto the cubic
        splines through the original wall points (ORIGINAL/constant/
        polyMesh), so that the refined walls sample the same smooth curves
        instead of the polygon through the original points (whose curvature
        sits at its corners)
    compareBounds.py report ROOT
        per run in ROOT (losses, above, below, aboveSQP, belowSQP,
        belowRefined): the losses, the largest face total curvature of the
        walls and the constraint per cycle, the walls' total curvature
        before and after; writes ROOT/boundsComparison.txt and
        boundsComparison.png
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
    comparison, min_radius, per_cycle, series)
from boundsStudy import setup as setup_run  # noqa: E402
from curvaturePlots import (  # noqa: E402
    polyMesh_dir, read_boundary, read_faces, read_patch_values, read_points)

WALLS = ("lower", "upper")
FIELD = "patchCurvature:totalCurvature"
RUNS = ("losses", "above", "below", "aboveSQP", "belowSQP", "belowRefined")
LABELS = {
    "losses": "losses alone (activeSetSQP)",
    "above": "bound above the start, activeSetSQP",
    "below": "bound below the start, activeSetSQP",
    "aboveSQP": "bound above, v1912 SQP (equality)",
    "belowSQP": "bound below, v1912 SQP (equality)",
    "belowRefined": "bound below, activeSetSQP, refined mesh",
}


# ----------------------------------------------------------------------------
# setup
# ----------------------------------------------------------------------------

def setup(case, method, min_radius=None):
    """The run's method and bound; the default aggregate (the L^3 mean)
    instead of the tutorial's faces where the bound is physical."""
    setup_run(case, method, min_radius,
              edits=[(r"aggregate\s+faces;", "aggregate       mean;")])


# ----------------------------------------------------------------------------
# refine
# ----------------------------------------------------------------------------

def natural_cubic_spline(x, y):
    """A function evaluating the natural cubic spline through (x, y), x
    increasing."""
    n = len(x)
    h = np.diff(x)
    A = np.zeros((n, n))
    rhs = np.zeros(n)
    A[0, 0] = A[-1, -1] = 1
    for i in range(1, n - 1):
        A[i, i - 1], A[i, i], A[i, i + 1] = h[i - 1], 2 * (h[i - 1] + h[i]), h[i]
        rhs[i] = 6 * ((y[i + 1] - y[i]) / h[i] - (y[i] - y[i - 1]) / h[i - 1])
    m = np.linalg.solve(A, rhs)

    def evaluate(t):
        k = np.clip(np.searchsorted(x, t) - 1, 0, n - 2)
        a, b = x[k + 1] - t, t - x[k]
        return (m[k] * a**3 + m[k + 1] * b**3) / (6 * h[k]) + \
            (y[k] / h[k] - m[k] * h[k] / 6) * a + \
            (y[k + 1] / h[k] - m[k + 1] * h[k] / 6) * b
    return evaluate


def wall_points(polyMesh, patch):
    faces = read_faces(polyMesh)
    nFaces, start = read_boundary(polyMesh)[patch]
    return sorted({i for f in faces[start:start + nFaces] for i in f})


def refine(case, original, band=0.01):
    """Move the refined walls' new points onto the splines y(x) through the
    original wall points, plane by plane (the sbend's walls are graphs over
    x); the original points stay where they are.  The near-wall cells are
    thinner than the moves (aspect ratios up to 3000), so the points within
    band [m] of a wall move with it, by its displacement at their x times
    1 - distance/band."""
    mesh = os.path.join(case, "constant", "polyMesh")
    old = os.path.join(original, "constant", "polyMesh")
    points, old_points = read_points(mesh), read_points(old)
    new = points.copy()
    moved = 0
    largest = 0.0
    for patch in WALLS:
        old_wall = old_points[wall_points(old, patch)]
        wall = np.array(wall_points(mesh, patch))
        for z in np.unique(np.round(old_wall[:, 2], 9)):
            plane = old_wall[np.abs(old_wall[:, 2] - z) < 1e-9]
            order = np.argsort(plane[:, 0])
            spline = natural_cubic_spline(plane[order, 0], plane[order, 1])
            known = {tuple(np.round(p, 9)) for p in plane}
            here = wall[np.abs(points[wall, 2] - z) < 1e-9]
            here = here[np.argsort(points[here, 0])]
            shift = np.zeros(len(here))
            for k, i in enumerate(here):
                if tuple(np.round(points[i], 9)) not in known:
                    shift[k] = float(spline(points[i, 0])) - points[i, 1]
                    moved += 1
            largest = max(largest, np.abs(shift).max())
            x, y = points[here, 0], points[here, 1]
            inPlane = np.flatnonzero(np.abs(points[:, 2] - z) < 1e-9)
            px = points[inPlane, 0]
            distance = np.abs(points[inPlane, 1] - np.interp(px, x, y))
            weight = np.clip(1 - distance / band, 0, 1)
            weight[(px < x[0]) | (px > x[-1])] = 0
            new[inPlane, 1] += weight * np.interp(px, x, shift)
    write_points(os.path.join(mesh, "points"), new)
    print(f"moved {moved} new wall points onto the splines (by at most "
          f"{largest:.3g} m), and the points within {band} m with them")


def write_points(path, points):
    with open(path, "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class vectorField; "
                'location "constant/polyMesh"; object points; }\n'
                f"{len(points)}\n(\n")
        for p in points:
            f.write("({:.17g} {:.17g} {:.17g})\n".format(*p))
        f.write(")\n")


# ----------------------------------------------------------------------------
# report
# ----------------------------------------------------------------------------

def walls_at(case, time):
    """Per wall: face centres and face total curvature at a time (the
    fields the patchCurvature utility wrote)."""
    pointsDir, topoDir = polyMesh_dir(case, time)
    points, faces = read_points(pointsDir), read_faces(topoDir)
    result = {}
    for patch, (nFaces, start) in read_boundary(topoDir).items():
        if patch in WALLS:
            centres = np.array([points[f].mean(axis=0)
                                for f in faces[start:start + nFaces]])
            values = read_patch_values(os.path.join(case, time, FIELD),
                                       patch, nFaces)
            result[patch] = (centres, values)
    return result


def run_data(case):
    losses = per_cycle(series(case, "lossesas1"))
    J = series(case, "curvaturecurvature")
    J = None if J is None else per_cycle(J)
    cycles = losses[:, 0].astype(int)
    # The design of cycle c is the mesh of time c (time 1: the start)
    largest = [max(v.max() for _, v in walls_at(case, str(c)).values())
               for c in cycles]
    r = min_radius(case)
    return dict(cycles=cycles, objective=losses[:, 1], J=None if J is None
                else J[:, 1], largest=np.array(largest),
                kappa_max=None if r is None else 1 / r**2,
                before=walls_at(case, "0"),
                after=walls_at(case, str(cycles[-1])))


def report(root):
    data = {name: run_data(os.path.join(root, name)) for name in RUNS
            if os.path.isdir(os.path.join(root, name, "optimisation"))}
    summary, lines = comparison(data, "losses")
    with open(os.path.join(root, "boundsComparison.txt"), "w") as f:
        f.write("\n".join(summary) + "\n\n" + "\n".join(lines) + "\n")
    print("\n".join(summary))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    styles = {"losses": "k-", "above": "b-", "below": "r-",
              "aboveSQP": "b--", "belowSQP": "r--", "belowRefined": "m:"}
    # The losses alone drawn wide and light: "above" runs on top of it
    widths = {"losses": dict(lw=6, alpha=0.3)}
    fig, ax = plt.subplots(3, 1, figsize=(8, 11))
    for name, d in data.items():
        ax[0].plot(d["cycles"], d["objective"], styles[name], marker="o",
                   label=LABELS[name], **widths.get(name, {}))
        ax[1].plot(d["cycles"], d["largest"], styles[name], marker="o",
                   label=LABELS[name], **widths.get(name, {}))
    for name in ("above", "below"):
        if name in data:
            ax[1].axhline(data[name]["kappa_max"], color=styles[name][0],
                          lw=0.8, ls="-.",
                          label=f"kappa_max = 1/minRadius^2 ({name})")
    ax[0].set_ylabel("PtLosses")
    ax[1].set_ylabel("largest face total curvature [1/m^2]")
    ax[1].set_xlabel("cycle")
    for name, d in data.items():
        if name == "belowRefined":
            continue
        (c0, v0) = d["before"]["lower"]
        (c1, v1) = d["after"]["lower"]
        order = np.argsort(c1[:, 0])
        if name == "losses":
            o0 = np.argsort(c0[:, 0])
            ax[2].plot(c0[o0, 0], v0[o0], color="0.6", lw=3,
                       label="start")
        ax[2].plot(c1[order, 0], v1[order], styles[name],
                   label=f"{LABELS[name]}, after", **widths.get(name, {}))
    ax[2].set_xlabel("x (lower wall)")
    ax[2].set_ylabel("total curvature k1^2 + k2^2")
    for a in ax:
        a.grid(True)
        a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(root, "boundsComparison.png"), dpi=110)
    print("Wrote boundsComparison.png, boundsComparison.txt")


if __name__ == "__main__":
    command = sys.argv[1] if len(sys.argv) > 1 else ""
    if command == "setup":
        setup(sys.argv[2], sys.argv[3],
              float(sys.argv[4]) if len(sys.argv) > 4 else None)
    elif command == "refine":
        refine(sys.argv[2], sys.argv[3])
    elif command == "report":
        report(sys.argv[2])
    else:
        raise SystemExit(__doc__)
