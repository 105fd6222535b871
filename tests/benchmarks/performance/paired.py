#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Paired before/after timing of two builds on a machine whose speed drifts.

    python3 tests/benchmarks/performance/paired.py BASE_TREE [--method M]
        [--rounds 5] [--kind tri] [--nu 1000 --nv 500]

Runs Benchmark-performance -method M (default cotangent-value) of the
build in BASE_TREE (a worktree of an earlier commit, built with its own
etc/bashrc) and of this tree's build one after the other, ROUNDS times,
and prints each round's ratio this/base, their median, the medians of the
times and the peak RSS of each.  A ratio of two runs a few seconds apart
is what holds on this machine, whose speed drifts up to 2 times within
minutes (doc/performance.md).
"""

import argparse
import json
import os
import statistics
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))


def run(tree, args):
    command = (f"source {tree}/etc/bashrc > /dev/null && "
               f"Benchmark-performance -method {args.method} "
               f"-torus {args.kind} -nu {args.nu} -nv {args.nv} "
               f"-repeat 3 -minSeconds 1")
    out = subprocess.run(["bash", "-c", command], check=True, text=True,
                         stdout=subprocess.PIPE,
                         stderr=subprocess.DEVNULL).stdout
    return json.loads(out.strip().splitlines()[-1])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("base", help="the tree of the earlier build")
    parser.add_argument("--method", default="cotangent-value")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--kind", default="tri")
    parser.add_argument("--nu", type=int, default=1000)
    parser.add_argument("--nv", type=int, default=500)
    args = parser.parse_args()

    rows = {"base": [], "this": []}
    for _ in range(args.rounds):
        for name, tree in (("base", os.path.abspath(args.base)),
                           ("this", REPO)):
            rows[name].append(run(tree, args))
    times = {k: [r["seconds"] for r in v] for k, v in rows.items()}
    ratios = [a / b for a, b in zip(times["this"], times["base"])]
    print(f"{args.method}, {rows['this'][0]['case']}, {args.rounds} rounds")
    print("this/base per round:", " ".join(f"{r:.3f}" for r in ratios))
    print(f"median this/base {statistics.median(ratios):.3f}; median ms "
          f"base {1e3 * statistics.median(times['base']):.1f}, this "
          f"{1e3 * statistics.median(times['this']):.1f}; peak RSS MiB base "
          f"{rows['base'][-1]['peak_rss_bytes'] // 2 ** 20}, this "
          f"{rows['this'][-1]['peak_rss_bytes'] // 2 ** 20}; value base "
          f"{rows['base'][-1]['value']!r}, this {rows['this'][-1]['value']!r}")


if __name__ == "__main__":
    main()
