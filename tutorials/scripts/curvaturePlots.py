#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Pictures of the patchCurvature results of an OpenFOAM case.

    curvaturePlots.py field   CASE TIME PATCH FIELD OUTPUT.png
        the face field FIELD (e.g. patchCurvature:H) on the patch PATCH at TIME,
        read from the case's ascii polyMesh and field files
    curvaturePlots.py history DATFILE OUTPUT.png [COLUMN ...]
        the columns (default: constraint) of a patchCurvature.dat over time
    curvaturePlots.py column  DATFILE COLUMN
        print the last value of a column of a patchCurvature.dat

Needs numpy and matplotlib; writes nothing into the case.
"""

import os
import re
import sys

import numpy as np


def _body(path):
    """The file's text after its FoamFile header."""
    with open(path) as f:
        text = f.read()
    if "FoamFile" in text:
        text = text[text.index("}", text.index("FoamFile")) + 1:]
    return text


def read_points(polyMesh):
    text = _body(os.path.join(polyMesh, "points"))
    text = text[text.index("("):]
    number = r"([^()\s]+)"
    vector = r"\(\s*" + r"\s+".join([number] * 3) + r"\s*\)"
    return np.array(re.findall(vector, text), dtype=float)


def read_faces(polyMesh):
    text = _body(os.path.join(polyMesh, "faces"))
    text = text[text.index("(") + 1:]
    return [[int(i) for i in m.split()]
            for m in re.findall(r"\d+\(([^()]*)\)", text)]


def read_boundary(polyMesh):
    text = _body(os.path.join(polyMesh, "boundary"))
    return {m.group(1): (int(m.group(2)), int(m.group(3))) for m in
            re.finditer(r"(\w+)\s*\{[^}]*?nFaces\s+(\d+);[^}]*?"
                        r"startFace\s+(\d+);", text)}


def read_patch_values(path, patch, size):
    text = _body(path)
    start = re.search(r"\b" + re.escape(patch) + r"\s*\{", text)
    block = text[start.end():text.index("}", start.end())]
    match = re.search(r"nonuniform\s+(?:List<scalar>\s*)?(\d+)\s*\((.*?)\)",
                      block, re.S)
    if match:
        return np.array(match.group(2).split(), dtype=float)
    value = float(re.search(r"uniform\s+(\S+);", block).group(1))
    return np.full(size, value)


def polyMesh_dir(case, time):
    """The polyMesh of that time (a moving mesh) or of constant."""
    moved = os.path.join(case, time, "polyMesh")
    if os.path.isfile(os.path.join(moved, "points")):
        return moved, os.path.join(case, "constant", "polyMesh")
    constant = os.path.join(case, "constant", "polyMesh")
    return constant, constant


def plot_field(case, time, patch, field, output):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    pointsDir, topoDir = polyMesh_dir(case, time)
    points = read_points(pointsDir)
    faces = read_faces(topoDir)
    nFaces, start = read_boundary(topoDir)[patch]
    patchFaces = faces[start:start + nFaces]
    values = read_patch_values(os.path.join(case, time, field), patch,
                               nFaces)

    polygons = [points[f] for f in patchFaces]
    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(projection="3d")
    norm = plt.Normalize(values.min(), values.max())
    if values.max() - values.min() < 1e-12 * max(1.0, abs(values.max())):
        norm = plt.Normalize(values.min() - 1e-6, values.max() + 1e-6)
    colours = plt.cm.viridis(norm(values))
    ax.add_collection3d(Poly3DCollection(polygons, facecolors=colours,
                                         edgecolors="k", linewidths=0.1))
    used = points[sorted({i for f in patchFaces for i in f})]
    lo, hi = used.min(axis=0), used.max(axis=0)
    centre, half = (lo + hi) / 2, (hi - lo).max() / 2
    for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
        setter(c - half, c + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    mappable = plt.cm.ScalarMappable(norm=norm, cmap="viridis")
    fig.colorbar(mappable, ax=ax, shrink=0.7, label=field)
    ax.set_title(f"{field} on {patch}, time {time}")
    fig.savefig(output, dpi=120)
    print(f"Wrote {output}")


def read_dat(path):
    names, rows = None, []
    with open(path) as f:
        for line in f:
            if line.startswith("# Time"):
                names = [c.strip() for c in line[1:].split("\t") if c.strip()]
            elif line.strip() and not line.startswith("#"):
                rows.append([float(v) for v in line.split()])
    return names, np.array(rows)


def plot_history(dat, output, columns):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names, rows = read_dat(dat)
    fig, ax = plt.subplots(figsize=(7, 4))
    for column in columns or ["constraint"]:
        ax.plot(rows[:, 0], rows[:, names.index(column)], "o-",
                label=column)
    ax.set_xlabel("time")
    ax.legend()
    ax.grid(True)
    fig.tight_layout()
    fig.savefig(output, dpi=120)
    print(f"Wrote {output}")


def main(argv):
    if len(argv) >= 6 and argv[0] == "field":
        plot_field(*argv[1:6])
    elif len(argv) >= 3 and argv[0] == "history":
        plot_history(argv[1], argv[2], argv[3:])
    elif len(argv) == 3 and argv[0] == "column":
        names, rows = read_dat(argv[1])
        print(repr(rows[-1, names.index(argv[2])]))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
