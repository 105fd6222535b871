#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Cost of the k-ring neighbourhoods, serial and decomposed (not a test).

    source etc/bashrc && ./Allwmake && python3 tests/benchmarks/neighbourhoods.py [-n 100] [-np 2] [-repeat 7]

Makes a one-layer case extruded from a torus of n x n quadrilaterals (its
patch originalPatch, n^2 points), runs Benchmark-neighbourhoods on it in
serial and under mpirun -np N (simple decomposition along x), and prints
the machine and both tables: for k = 1 .. 4 the entries per point, the halo
points, the median times of building the neighbourhoods, of their one
exchange of positions and of its adjoint, each against one evaluation of
the constraint value on the same surface.
"""

import argparse
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

import surfaces  # noqa: E402
from foamcase import decompose, extruded_case, foam_environment, mpirun, run  # noqa: E402


def machine():
    with open("/proc/cpuinfo") as f:
        model = next(line.split(":", 1)[1].strip() for line in f
                     if line.startswith("model name"))
    return f"{model}, {os.cpu_count()} cores"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", type=int, default=100)
    parser.add_argument("-np", type=int, default=2, dest="n_procs")
    parser.add_argument("-repeat", type=int, default=7)
    args = parser.parse_args()

    env = foam_environment()
    print("Machine:", machine())
    with tempfile.TemporaryDirectory(prefix="neighbourhoods.") as root:
        case = extruded_case(root, "torus",
                             surfaces.torus_quads(args.n, args.n), env)
        command = ["Benchmark-neighbourhoods", "-patches", "(originalPatch)",
                   "-repeat", str(args.repeat)]
        print(f"\nTorus {args.n} x {args.n} quadrilaterals, serial:")
        print(run(command, case, env, timeout=3600)[1].strip())
        decompose(case, args.n_procs, env)
        print(f"\nThe same, mpirun -np {args.n_procs} (simple along x):")
        out = run(mpirun(args.n_procs) + command + ["-parallel"], case, env,
                  timeout=3600)[1]
        print(out[:out.rfind("Finalising")].strip() if "Finalising" in out
              else out.strip())


if __name__ == "__main__":
    main()
