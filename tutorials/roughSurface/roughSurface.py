#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The thesis's roughness example (section 5.4): a rough surface smoothed
by gradient-based optimisation that uses only libcurvature's value and
gradient.

    roughSurface.py [cycles]        default 30

A plane patch [0, 1]^2 of 24 x 24 quads carries random bumps.  Each cycle
runs `surfaceCurvature surface.obj -sensitivities -csv` for the constraint
value C (the p-norm of the area-normalised total curvature, eq. 6.2) and
dC/dx of every point, moves the interior points along -dC/dz (the patch's
boundary points are held, and the points move normal to the plane only,
so the mesh cannot tangle), and takes the step by backtracking (Armijo):
a step is accepted only if C decreases by at least 1e-4 times the step
times |dC/dz|^2, else it is halved; so C decreases at every cycle.

Writes history.csv (cycle, constraint, step), constraintHistory.png and
the total curvature before and after (totalCurvature_before.png,
totalCurvature_after.png), and prints one line per cycle.
"""

import os
import re
import subprocess
import sys

import numpy as np

N = 24
SEED = 3


def rough_plane():
    """Points and quad faces of the bumped plane (normals +z)."""
    x, y = np.meshgrid(np.linspace(0, 1, N + 1), np.linspace(0, 1, N + 1),
                       indexing="ij")
    rng = np.random.default_rng(SEED)
    z = np.zeros_like(x)
    for _ in range(12):
        cx, cy = rng.uniform(0.15, 0.85, 2)
        z += rng.uniform(-0.04, 0.04) * np.exp(
            -((x - cx)**2 + (y - cy)**2) / (2 * 0.06**2))
    points = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    index = np.arange((N + 1)**2).reshape(N + 1, N + 1)
    faces = [[index[i, j], index[i + 1, j], index[i + 1, j + 1],
              index[i, j + 1]] for i in range(N) for j in range(N)]
    boundary = np.zeros(len(points), dtype=bool)
    boundary[index[0, :]] = boundary[index[-1, :]] = True
    boundary[index[:, 0]] = boundary[index[:, -1]] = True
    return points, faces, boundary


def write_obj(path, points, faces):
    with open(path, "w") as f:
        for p in points:
            f.write("v {:.17g} {:.17g} {:.17g}\n".format(*p))
        for face in faces:
            f.write("f " + " ".join(str(i + 1) for i in face) + "\n")


def evaluate(points, faces, gradient=False):
    """(C, dC/dx per point or None, total curvature per point)."""
    write_obj("surface.obj", points, faces)
    # The thesis's aggregate (section 5.4 uses its p-norm over faces)
    args = ["surfaceCurvature", "surface.obj", "-csv", "surface.csv",
            "-aggregate", "faces"]
    if gradient:
        args.append("-sensitivities")
    out = subprocess.run(args, check=True, capture_output=True,
                         text=True).stdout
    value = float(re.search(r"Constraint value[^:]*:\s*(\S+)", out).group(1))
    data = np.genfromtxt("surface.csv", delimiter=",", names=True)
    dCdx = None
    if gradient:
        dCdx = np.stack([data["dCdx"], data["dCdy"], data["dCdz"]], axis=1)
    return value, dCdx, data["totalCurvature"]


def picture(points, faces, values, title, output):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    faceValues = np.array([values[f].mean() for f in faces])
    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(projection="3d")
    norm = plt.Normalize(0, max(faceValues.max(), 1e-12))
    ax.add_collection3d(Poly3DCollection(
        [points[f] for f in faces], facecolors=plt.cm.viridis(norm(faceValues)),
        edgecolors="k", linewidths=0.1))
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_zlim(-0.15, 0.15)
    ax.set_box_aspect((1, 1, 0.4))
    fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap="viridis"), ax=ax,
                 shrink=0.6, label="total curvature k1^2 + k2^2 (face mean)")
    ax.set_title(title)
    fig.savefig(output, dpi=110)
    plt.close(fig)


def main(cycles):
    points, faces, boundary = rough_plane()
    movable = ~boundary
    value, dCdx, total = evaluate(points, faces, gradient=True)
    picture(points, faces, total, f"before: constraint {value:.4g}",
            "totalCurvature_before.png")

    history = [(0, value, 0.0)]
    step = 1e-3
    print(f"cycle   0  constraint {value:.10g}")
    for cycle in range(1, cycles + 1):
        g = np.where(movable, dCdx[:, 2], 0.0)
        gg = float(g @ g)
        if gg == 0:
            break
        step *= 2  # try a larger step again after each accepted one
        while True:
            trial = points.copy()
            trial[:, 2] -= step * g
            trialValue, _, _ = evaluate(trial, faces)
            if trialValue <= value - 1e-4 * step * gg:
                break
            step /= 2
            if step < 1e-12:
                sys.exit("roughSurface: no decrease along -dC/dz")
        points = trial
        value, dCdx, total = evaluate(points, faces, gradient=True)
        history.append((cycle, value, step))
        print(f"cycle {cycle:3d}  constraint {value:.10g}  step {step:.3g}")

    picture(points, faces, total, f"after {cycle} cycles: constraint "
            f"{value:.4g}", "totalCurvature_after.png")
    np.savetxt("history.csv", np.array(history), delimiter=",",
               header="cycle,constraint,step", comments="")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    h = np.array(history)
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.semilogy(h[:, 0], h[:, 1], "o-")
    ax.set_xlabel("cycle")
    ax.set_ylabel("constraint value (p-norm, eq. 6.2)")
    ax.grid(True, which="both")
    fig.tight_layout()
    fig.savefig("constraintHistory.png", dpi=110)
    decreasing = bool(np.all(np.diff(h[:, 1]) < 0))
    print(f"constraint {h[0, 1]:.6g} -> {h[-1, 1]:.6g} in {len(h) - 1} "
          f"cycles, decreasing at every cycle: {decreasing}")
    return 0 if decreasing else 1


if __name__ == "__main__":
    os.chdir(os.path.dirname(os.path.abspath(__file__)))
    sys.exit(main(int(sys.argv[1]) if len(sys.argv) > 1 else 30))
