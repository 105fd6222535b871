#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The prescribed motion of the movingSphere tutorial and its check.

The wall of the sphere (radius R0 = 2, patch walls) breathes: every wall
point moves to x0 s(t), s(t) = 1 + A sin(2 pi t / T).  The shape stays a
sphere of radius R(t) = R0 s(t), so the exact values follow the geometry:
H = -1/R(t) (fluid inside), and the constraint value, a p-norm of the total
curvature normalised by area fractions, scales as 1/s(t)^2.

    movingSphere.py boundaryData CASE TIMES...
        writes constant/boundaryData/walls/points and, for each sample time,
        constant/boundaryData/walls/<time>/pointDisplacement
    movingSphere.py check DATFILE PNG
        prints the constraint value and mean(H) against the exact ones,
        plots the history, exits 1 if they disagree by more than the
        discretisation allows (1e-8 for the scaling of the constraint value,
        2% for mean(H) on this coarse mesh)
"""

import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(
    os.environ.get("LIBCURVATURE_DIR",
                   os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..")),
    "tutorials", "scripts"))
from curvaturePlots import (  # noqa: E402
    read_boundary, read_dat, read_faces, read_points)

R0 = 2.0
AMPLITUDE = 0.2
PERIOD = 1.0
PATCH = "walls"


def scale(t):
    return 1.0 + AMPLITUDE * math.sin(2 * math.pi * t / PERIOD)


def write_vectors(path, vectors):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        # boundaryData files are plain lists (no FoamFile header)
        f.write(f"{len(vectors)}\n(\n")
        for v in vectors:
            f.write("({:.15g} {:.15g} {:.15g})\n".format(*v))
        f.write(")\n")


def boundary_data(case, times):
    polyMesh = os.path.join(case, "constant", "polyMesh")
    points = read_points(polyMesh)
    faces = read_faces(polyMesh)
    nFaces, start = read_boundary(polyMesh)[PATCH]
    wallPoints = sorted({i for f in faces[start:start + nFaces] for i in f})
    x0 = points[wallPoints]
    base = os.path.join(case, "constant", "boundaryData", PATCH)
    write_vectors(os.path.join(base, "points"), x0)
    for time in times:
        displacement = (scale(float(time)) - 1.0) * x0
        write_vectors(os.path.join(base, time, "pointDisplacement"),
                      displacement)


def check(dat, png):
    names, rows = read_dat(dat)
    col = {n: i for i, n in enumerate(names)}
    t = rows[:, col["Time"]]
    s = np.array([scale(x) for x in t])
    value = rows[:, col["constraint"]]
    meanH = rows[:, col["mean(H)"]]

    # At s = 1 (times 0, T/2, T) the value of the undeformed sphere
    i = np.argmin(np.abs(s - 1))
    reference = value[i] * s[i]**2
    exactValue = reference / s**2
    exactH = -1 / (R0 * s)

    print(f"{'time':>6} {'R(t)':>8} {'constraint':>14} {'1/s^2 scaling':>14}"
          f" {'mean(H)':>10} {'-1/R(t)':>10}")
    for row in zip(t, R0 * s, value, exactValue, meanH, exactH):
        print("{:6.3f} {:8.4f} {:14.8g} {:14.8g} {:10.6f} {:10.6f}"
              .format(*row))

    valueError = np.max(np.abs(value - exactValue) / exactValue)
    hError = np.max(np.abs(meanH - exactH) / np.abs(exactH))
    print(f"largest relative difference: constraint {valueError:.2e},"
          f" mean(H) {hError:.2e}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    a1.plot(t, value, "o", label="patchCurvature")
    a1.plot(t, exactValue, "-", label="value at R0 scaled by 1/s(t)^2")
    a1.set_ylabel("constraint value")
    a1.legend()
    a1.grid(True)
    a2.plot(t, meanH, "o", label="mean(H)")
    a2.plot(t, exactH, "-", label="-1/R(t)")
    a2.set_xlabel("time")
    a2.set_ylabel("H [1/m]")
    a2.legend()
    a2.grid(True)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print(f"Wrote {png}")

    return valueError <= 1e-8 and hError <= 2e-2


def main(argv):
    if len(argv) >= 2 and argv[0] == "boundaryData":
        boundary_data(argv[1], argv[2:])
    elif len(argv) == 3 and argv[0] == "check":
        sys.exit(0 if check(argv[1], argv[2]) else 1)
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
