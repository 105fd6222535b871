#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Jet fitting: libcurvature's jetFit against CGAL's Monge_via_jet_fitting.

    source etc/bashrc && python3 tests/benchmarks/jetFit/run.py [--repeat 5]
    source etc/bashrc && python3 tests/benchmarks/jetFit/run.py --smoke

On the same neighbourhoods (the 2- and 3-ring of every point) of three
torus meshes (R = 2, r = 1, 174 x 58 points, about 10^4: structured
triangles; the same with every point moved along the surface by up to 0.3
of a cell in each parameter, so that the samples are irregular, every point
on the exact torus; and that one with Gaussian noise of 0.1 % of the mean
edge length per coordinate, the analytic values taken where the noisy
point's distance to the axis says), the median time per point of CGAL's fit and of ours at
the same degree and rings, value only and (ours) value and gradient, with
the ratios from the same run, and the RMSE of k1^2 + k2^2 and of H against
the analytic values, and the largest difference of the two H.  Also the
adaptive blend (adaptiveJetFit over the 1-3 rings).  Prints a markdown
table and the machine.  Builds tests/benchmarks/jetFit/Benchmark-jetFit
with wmake (CGAL, Debian's libcgal-dev; about 40 s once) if needed.
--smoke: a 24 x 8 torus, one round of 0.01 s blocks (seconds once
built).
"""

import argparse
import os
import platform
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TESTS = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, TESTS)
import surfaces  # noqa: E402

PROGRAM = os.path.join(HERE, "Benchmark-jetFit")


def torus_points(n_u, n_v, jitter, seed=1, R=2.0, r=1.0):
    """Points i * n_v + j of surfaces.torus_quads, parameters jittered."""
    rng = np.random.default_rng(seed)
    u = 2 * np.pi * np.arange(n_u) / n_u
    v = 2 * np.pi * np.arange(n_v) / n_v
    uu, vv = np.meshgrid(u, v, indexing="ij")
    uu = uu + jitter * (2 * np.pi / n_u) * rng.uniform(-1, 1, uu.shape)
    vv = vv + jitter * (2 * np.pi / n_v) * rng.uniform(-1, 1, vv.shape)
    rho = R + r * np.cos(vv)
    return np.stack([rho * np.cos(uu), rho * np.sin(uu), r * np.sin(vv)],
                    axis=-1).reshape(-1, 3)


def rings_of(faces, n_points, depth):
    """For each point: (indices, ring) of its rings 0..depth, centre first."""
    neighbours = [set() for _ in range(n_points)]
    for face in faces:
        for a, b in zip(face, face[1:] + face[:1]):
            neighbours[a].add(b)
            neighbours[b].add(a)
    result = []
    for p in range(n_points):
        ring = {p: 0}
        front = [p]
        for level in range(1, depth + 1):
            nxt = []
            for q in front:
                for s in sorted(neighbours[q]):
                    if s not in ring:
                        ring[s] = level
                        nxt.append(s)
            front = nxt
        result.append(list(ring.items()))
    return result


def write_input(path, points, faces, depth):
    """The binary input of Benchmark-jetFit (see its header)."""
    exact = surfaces.torus_curvature(points)
    normals = np.zeros_like(points)
    for face in faces:
        p = points[face]
        area = 0.5 * np.cross(p[1] - p[0], p[2] - p[0])
        normals[face] += area
    # The faces' normals point out of the torus (into the fluid of an
    # external flow): the orientation out of the fluid is their opposite
    orientation = -normals
    with open(path, "wb") as f:
        np.array([len(points)], np.int32).tofile(f)
        for p, items in enumerate(rings_of(faces, len(points), depth)):
            index = np.array([i for i, _ in items])
            level = np.array([r for _, r in items], np.int32)
            np.array([len(index)], np.int32).tofile(f)
            np.concatenate([orientation[p], [exact["H"][p], exact["K"][p]]]
                           ).astype(np.float64).tofile(f)
            points[index].astype(np.float64).tofile(f)
            level.tofile(f)


def build():
    """wmake the benchmark program (incremental)."""
    proc = subprocess.run(["wmake", PROGRAM], capture_output=True, text=True)
    if proc.returncode != 0:
        raise SystemExit(proc.stdout[-3000:] + proc.stderr[-3000:])


def run(path, repeat, min_seconds):
    """Parsed RESULT and AGREE lines."""
    proc = subprocess.run(["Benchmark-jetFit", "-input", path, "-repeat",
                           str(repeat), "-minSeconds", str(min_seconds)],
                          capture_output=True, text=True)
    if proc.returncode != 0:
        raise SystemExit(proc.stdout + proc.stderr)
    results, agree = {}, {}
    for line in proc.stdout.splitlines():
        w = line.split()
        if w and w[0] == "RESULT":
            f = {w[k]: float(w[k + 1]) for k in range(4, len(w) - 1, 2)}
            results[(int(w[1]), int(w[2]), w[3])] = f
        elif w and w[0] == "AGREE":
            agree[(int(w[1]), int(w[2]))] = float(w[4])
    return results, agree


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--smoke", action="store_true")
    args = parser.parse_args()
    n_u, n_v = (24, 8) if args.smoke else (174, 58)
    repeat = 1 if args.smoke else args.repeat

    build()
    faces = surfaces.torus_triangles(n_u, n_v).faces
    jittered = torus_points(n_u, n_v, 0.3)
    edges = np.array([np.linalg.norm(jittered[a] - jittered[b])
                      for face in faces for a, b in zip(face, face[1:] + face[:1])])
    noisy = jittered + 1e-3 * edges.mean() * np.random.default_rng(2).normal(
        size=jittered.shape)
    meshes = [(f"torus {n_u}x{n_v} triangles", torus_points(n_u, n_v, 0)),
              ("the same, jittered 0.3 cell", jittered),
              ("jittered, noise 0.1 % of the edge length", noisy)]
    print(f"Machine: {platform.processor() or platform.machine()}, "
          + next((l.split(":", 1)[1].strip() for l in
                  open("/proc/cpuinfo") if l.startswith("model name")), "?")
          + f", {os.cpu_count()} cores, load average "
          + " ".join(open("/proc/loadavg").read().split()[:3])
          + f"; medians of {repeat} rounds, CGAL and ours one after the other"
          " in each round")
    print()
    print("| Mesh | Degree | Rings | CGAL [us/pt] | jetFit [us/pt] "
          "| CGAL/jetFit | jetFit value+gradient [us/pt] | gradient/value "
          "| RMSE k1^2+k2^2 CGAL | RMSE k1^2+k2^2 jetFit | RMSE H CGAL "
          "| RMSE H jetFit | max abs(H_jetFit - H_CGAL) | points fitted "
          "CGAL / jetFit |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:"
          "|---:|")
    with tempfile.TemporaryDirectory() as work:
        for name, points in meshes:
            path = os.path.join(work, "input.bin")
            write_input(path, points, faces, 3)
            results, agree = run(path, repeat, 0.01 if args.smoke else 0.25)
            for ring in (2, 3):
                for degree in (2, 3, 4):
                    c = results[(degree, ring, "CGAL")]
                    o = results[(degree, ring, "jetFit")]
                    g = results[(degree, ring, "jetFitGradient")]
                    print(f"| {name} | {degree} | {ring} "
                          f"| {c['usPerPoint']:.2f} | {o['usPerPoint']:.2f} "
                          f"| {c['usPerPoint'] / o['usPerPoint']:.1f} "
                          f"| {g['usPerPoint']:.2f} "
                          f"| {g['usPerPoint'] / o['usPerPoint']:.2f} "
                          f"| {c['rmseTotal']:.3g} | {o['rmseTotal']:.3g} "
                          f"| {c['rmseH']:.3g} | {o['rmseH']:.3g} "
                          f"| {agree[(degree, ring)]:.2g} "
                          f"| {c['fitted']:.0f} / {o['fitted']:.0f} |")
            a = results[(0, 0, "adaptive")]
            ag = results[(0, 0, "adaptiveGradient")]
            print(f"| {name} | adaptive | 1-3 | | {a['usPerPoint']:.2f} | "
                  f"| {ag['usPerPoint']:.2f} "
                  f"| {ag['usPerPoint'] / a['usPerPoint']:.2f} "
                  f"| | {a['rmseTotal']:.3g} | | {a['rmseH']:.3g} | "
                  f"| - / {a['fitted']:.0f} |")


if __name__ == "__main__":
    main()
