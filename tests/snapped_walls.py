#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Measurements on the walls of stock snapped cases (markdown tables).

    source etc/bashrc && python3 tests/snapped_walls.py features
    source etc/bashrc && python3 tests/snapped_walls.py schemes
    ... [--motorbike-level 4 5]

Cases: the stock motorBike snapped at surface level (3 4) (or the levels
given; the stock (5 6) takes minutes), and the stock flange
(mesh/snappyHexMesh/flange).  The wall: every patch of the geometry,
extracted by surfaceMeshExtract to wall.obj (the same points).

features: points flagged as features by the mesh's criterion (the angle
between neighbouring faces' normals above featureAngle, 30 degrees)
against the geometry's feature edges (surfaceFeatureExtract's .eMesh: a
point within a fraction f of its mean edge length h of an edge,
featureEdgeDistance), each case with the tutorial's own .eMesh (which
snappyHexMesh snapped to) and, on the same mesh, with one extracted again
by geometric tests only (geometricTestOnly yes: creases only, no edges
between regions of the surface).  The mesh criterion is counted by the
patchCurvature utility on the case and, per point, by surfaceCurvature on
wall.obj; "both" counts the points flagged by the two criteria.

"features 0.75" is the library's count with the entry features
(<geometry>.eMesh) and the default featureDistance 0.75 (the
patchCurvature utility's -features), which must equal the .eMesh column
at 0.75 h.

schemes: the constraint value (p = 3, faces) of wall.obj with each area
scheme of the cotangent estimator and with the fitted and the blended
estimator, with and without the feature points, and the points each
finds without a positive area.
"""

import argparse
import os
import shutil
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import foamcase  # noqa: E402
from conftest import SCHEMES  # noqa: E402

#: Tolerances, as fractions of the point's mean edge length
FRACTIONS = (0.01, 0.05, 0.1, 0.2, 0.5, 0.75, 1.0)
#: The library's default featureDistance
DEFAULT_FRACTION = 0.75


def feature_bit(names):
    """The bit of the flag 'feature', from the order of the .dat's n(...)
    columns (the order of curvatureFlags)."""
    flags = [n[2:-1] for n in names if n.startswith("n(") and n != "n()"]
    return 1 << flags.index("feature")


def mesh_features(case, geometry, env):
    """The wall of the patches geometry.* of a snapped case, extracted to
    wall.obj: its points and which of them the mesh criterion flags (per
    point by surfaceCurvature; the count also by the patchCurvature
    utility on the case)."""
    patches = f'("{geometry}.*")'
    foamcase.run(["patchCurvature", "-patches", patches, "-noWriteFields"],
                 case, env)
    rows, names = foamcase.read_dat(foamcase.dat_file(case))
    foamcase.run(["surfaceMeshExtract", "-patches", patches, "wall.obj"],
                 case, env)
    foamcase.run(["surfaceCurvature", "wall.obj", "-csv", "wall.csv"], case,
                 env)
    header, curvature = _table(os.path.join(case, "wall.csv"))
    flags = curvature[:, header.index("flags")].astype(int)
    return {"points": curvature[:, :3],
            "mesh": (flags & feature_bit(names)) != 0,
            "patchCurvature": int(rows[-1]["n(feature)"])}


def _table(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    return header, np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


def feature_counts(case, geometry, env, wall):
    """The points of the wall near the edges of constant/triSurface/
    <geometry>.eMesh, at each of FRACTIONS, alone and with the mesh
    criterion."""
    eMesh = os.path.join("constant", "triSurface", f"{geometry}.eMesh")
    _, out = foamcase.run(["Test-featureEdgeDistance", eMesh, "-surface",
                           "wall.obj", "-csv", "distance.csv"], case, env)
    _, distance = _table(os.path.join(case, "distance.csv"))
    # The same points (both read wall.obj): match them by coordinates
    index = {tuple(p): i for i, p in enumerate(wall["points"])}
    mesh = wall["mesh"][[index[tuple(p)] for p in distance[:, :3]]]
    relative = distance[:, 3] / distance[:, 4]
    near = {f: relative <= f for f in FRACTIONS}
    # The library's own criterion (entry features, default featureDistance)
    foamcase.run(["patchCurvature", "-patches", f'("{geometry}.*")',
                  "-noWriteFields", "-features", f"({geometry}.eMesh)",
                  "-result", "eMeshFeatures"], case, env)
    rows, _ = foamcase.read_dat(foamcase.dat_file(case, "eMeshFeatures"))
    shutil.rmtree(os.path.join(case, "postProcessing", "eMeshFeatures"))
    return {"points": len(distance),
            "library": int(rows[-1]["n(feature)"]),
            "edges": int(out.split(".eMesh: ")[1].split()[0]),
            "mesh": int(mesh.sum()), "patchCurvature": wall["patchCurvature"],
            "eMesh": {f: int(n.sum()) for f, n in near.items()},
            "both": {f: int((n & mesh).sum()) for f, n in near.items()},
            "median distance": float(np.median(relative))}


def cases(work, env, motorbike_level=(3, 4)):
    """(name, counts): each case with its own .eMesh (the one
    snappyHexMesh used), then with creases only, on the same mesh."""
    result = []
    for name, case, geometry in walls(work, env, motorbike_level):
        wall = mesh_features(case, geometry, env)
        result.append((f"{name}, stock .eMesh",
                       feature_counts(case, geometry, env, wall)))
        foamcase.extract_creases(case, env)
        result.append((f"{name}, creases only",
                       feature_counts(case, geometry, env, wall)))
    return result


def walls(work, env, motorbike_level=(3, 4)):
    """(name, case, geometry) of the snapped cases, meshed."""
    result = []
    for name, geometry in ((f"motorBike ({motorbike_level[0]} "
                            f"{motorbike_level[1]})", "motorBike"),
                           ("flange (2 2)", "flange")):
        case = os.path.join(work, geometry)
        if geometry == "motorBike":
            foamcase.snapped_motorbike(case, env, motorbike_level,
                                       timeout=3600)
        else:
            foamcase.snapped_flange(case, env)
        result.append((name, case, geometry))
    return result


def scheme_values(case, env):
    """Per scheme: the constraint value of wall.obj, without the feature
    points, and the count of nonPositiveArea points."""
    result = {}
    choices = [(scheme, ["-scheme", scheme]) for scheme in SCHEMES]
    choices += [(estimator, ["-estimator", estimator])
                for estimator in ("fitted", "blended")]
    for name, choice in choices:
        row = {}
        for label, options in (("all", []), ("no features",
                                             ["-excludeFeatures"])):
            _, out = foamcase.run(["surfaceCurvature", "wall.obj", *choice,
                                   *options], case, env)
            row[label] = float(out.split("Constraint value")[1]
                               .split(":")[1].split()[0])
            flagged = out.split("Flagged points:")[1].split()
            row["nonPositiveArea"] = int(
                flagged[flagged.index("nonPositiveArea") + 1])
        result[name] = row
    return result


def features_table(rows):
    head = ("| Wall | points | .eMesh edges | mesh 30 deg | "
            + " | ".join(f".eMesh {f} h" for f in FRACTIONS)
            + " | both at 0.1 h | median distance / h | features 0.75 |")
    lines = [head, "|---" + "|---:" * (len(FRACTIONS) + 6) + "|"]
    for label, c in rows:
        lines.append(
            f"| {label} | {c['points']} | {c['edges']} | {c['mesh']} | "
            + " | ".join(str(c["eMesh"][f]) for f in FRACTIONS)
            + f" | {c['both'][0.1]} | {c['median distance']:.3g}"
            f" | {c['library']} |")
    return "\n".join(lines)


def schemes_table(rows):
    lines = ["| Wall | scheme or estimator | constraint | without features | "
             "nonPositiveArea points |", "|---|---|---:|---:|---:|"]
    for label, values in rows:
        for scheme, v in values.items():
            lines.append(f"| {label} | {scheme} | {v['all']:.4g} | "
                         f"{v['no features']:.4g} | {v['nonPositiveArea']} |")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("table", choices=("features", "schemes"))
    parser.add_argument("--motorbike-level", nargs=2, type=int,
                        default=(3, 4), metavar=("MIN", "MAX"))
    args = parser.parse_args()
    env = foamcase.foam_environment()
    with tempfile.TemporaryDirectory(prefix="snappedWalls.") as work:
        level = tuple(args.motorbike_level)
        if args.table == "features":
            print(features_table(cases(work, env, level)))
        else:
            rows = []
            for name, case, geometry in walls(work, env, level):
                mesh_features(case, geometry, env)
                rows.append((name, scheme_values(case, env)))
            print(schemes_table(rows))


if __name__ == "__main__":
    main()
