# SPDX-License-Identifier: GPL-3.0-or-later
"""Where the cotangent value and gradient spend their time (run it as
tests/benchmarks/performance/profile, which sources etc/bashrc, builds and
installs perf and valgrind where they are missing).

For cotangent-value and cotangent-gradient (SGAC) of Benchmark-performance
on a structured torus:

- perf (cpu-clock samples, the timed runs only: the driver enables and
  disables the recording through perf's control fifo, benchmarkRuns.H):
  the share of the samples of each function, itself (no callees: OpenFOAM
  and the library are built without frame pointers);
- valgrind's callgrind (instructions, exact; collected inside
  curvatureConstraint::evaluate only): the steps of the evaluation with
  their callees (inclusive), then the functions themselves (exclusive).

It prints markdown tables and writes them to profile.md beside this file.

    python3 profile_cotangent.py [--faces 1e6] [--callgrind-faces 1e5]
"""

import argparse
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import torus  # noqa: E402

METHODS = ("cotangent-value", "cotangent-gradient")

#: The steps of curvatureConstraint::evaluate (curvatureConstraint.H's
#: table) and of the reverse sweep, as callgrind names them
STEPS = (
    "Foam::curvatureConstraint::evaluate",
    "Foam::surfaceGeometry::surfaceGeometry",
    "Foam::curvatureEstimator::estimate",
    "Foam::curvatureEstimators::cotangent::accumulate",
    "Foam::curvatureEstimators::cotangent::curvatures",
    "Foam::curvatureConstraint::flagFeatures",
    "Foam::curvatureConstraint::estimateBoundary",
    "Foam::curvatureConstraint::aggregate",
    "Foam::curvatureConstraint::computeGradient",
    "Foam::curvatureEstimator::gradient",
    "Foam::curvatureEstimators::cotangent::accumulateAdjoint",
    "Foam::curvatureKernels::fanWeightsAdjoint",
)


def driver_args(method, kind, faces, repeat):
    nu, nv = torus.structured_size(kind, faces)
    return ["Benchmark-performance", "-method", method, "-torus", kind,
            "-nu", str(nu), "-nv", str(nv), "-repeat", str(repeat),
            "-minSeconds", "0"]


def short(name):
    """A function's name without its file, arguments and library."""
    # callgrind's "file:" and perf's trailing columns
    name = re.sub(r"^(\?\?\?|\S*?\.(c|cc|cpp|C|h|H|S)):(?!:)", "",
                  name.strip())
    name = re.sub(r"(\s+-)+$", "", name)
    name = re.sub(r" \[[^\]]*\]$", "", name)
    depth, out = 0, []
    for ch in name:
        if ch == "(" and depth == 0 and out and not "".join(out).endswith(
                "operator"):
            break
        depth += ch == "<"
        depth -= ch == ">"
        out.append(ch)
    return "".join(out)


def perf_profile(method, kind, faces, repeat, top):
    """[(share %, function)] of the perf samples of the timed runs."""
    with tempfile.TemporaryDirectory() as work:
        fifo = os.path.join(work, "control")
        data = os.path.join(work, "perf.data")
        os.mkfifo(fifo)
        env = dict(os.environ, BENCHMARK_PERF_CONTROL=fifo)
        subprocess.run(["perf", "record", "-e", "cpu-clock", "-F", "2000",
                        "--control", f"fifo:{fifo}", "-D", "-1", "-o", data,
                        "--", *driver_args(method, kind, faces, repeat)],
                       env=env, check=True, capture_output=True)
        report = subprocess.run(
            ["perf", "report", "-i", data, "--stdio", "--no-children",
             "--sort", "symbol", "--percent-limit", "0.5"],
            check=True, capture_output=True, text=True).stdout
    rows = []
    for line in report.splitlines():
        m = re.match(r"\s+([\d.]+)%\s+\[[.k]\]\s+(.+?)\s*$", line)
        if m:
            rows.append((float(m.group(1)), short(m.group(2))))
    return merged(rows)[:top]


def merged(rows):
    """[(share, name)] with the shares of equal names added, largest
    first (callgrind names a function once per source file it inlines)."""
    shares = {}
    for share, name in rows:
        shares[name] = shares.get(name, 0.0) + share
    return sorted(((p, n) for n, p in shares.items()), reverse=True)


def callgrind_profile(method, kind, faces, top):
    """(steps, functions): [(share %, function)] of the instructions inside
    curvatureConstraint::evaluate, inclusive for the steps, exclusive for
    the functions."""
    with tempfile.TemporaryDirectory() as work:
        out = os.path.join(work, "callgrind.out")
        subprocess.run(["valgrind", "--tool=callgrind",
                        f"--callgrind-out-file={out}",
                        "--toggle-collect=Foam::curvatureConstraint::"
                        "evaluate*",
                        *driver_args(method, kind, faces, 2)],
                       check=True, capture_output=True)
        tables = {}
        for inclusive in ("yes", "no"):
            tables[inclusive] = subprocess.run(
                ["callgrind_annotate", f"--inclusive={inclusive}",
                 "--threshold=100", out],
                check=True, capture_output=True, text=True).stdout

    def parse(text):
        total, rows = None, []
        for line in text.splitlines():
            m = re.match(r"\s*([\d,]+)\s+\(\s*([\d.]+)%\)\s+(.+)$", line)
            if not m:
                continue
            if "PROGRAM TOTALS" in m.group(3):
                total = int(m.group(1).replace(",", ""))
                continue
            rows.append((float(m.group(2)), short(m.group(3))))
        return total, rows

    total, inclusive = parse(tables["yes"])
    evaluate = next(p for p, name in inclusive
                    if name == "Foam::curvatureConstraint::evaluate")
    steps = []
    for step in STEPS:
        share = sum(p for p, name in inclusive if name == step)
        if share:
            steps.append((100 * share / evaluate, step))
    _, exclusive = parse(tables["no"])
    functions = [(100 * p / evaluate, name)
                 for p, name in merged(exclusive)[:top]]
    return total, steps, functions


def table(rows, header):
    lines = [f"| {header} | share |", "|---|---:|"]
    lines += [f"| `{name}` | {share:.1f} % |" for share, name in rows]
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--kind", choices=("tri", "quad"), default="tri")
    parser.add_argument("--faces", type=lambda s: int(float(s)),
                        default=10 ** 6, help="perf's torus (1e6)")
    parser.add_argument("--callgrind-faces", type=lambda s: int(float(s)),
                        default=10 ** 5, help="callgrind's torus (1e5)")
    parser.add_argument("--repeat", type=int, default=10)
    parser.add_argument("--top", type=int, default=20)
    parser.add_argument("--out", default=os.path.join(HERE, "profile.md"))
    args = parser.parse_args(argv)

    parts = []
    for method in METHODS:
        nu, nv = torus.structured_size(args.kind, args.faces)
        faces = torus.structured_faces(args.kind, nu, nv)
        parts.append(f"### {method}, torus-{args.kind}-{faces}: perf "
                     f"cpu-clock samples of {args.repeat} timed runs, "
                     "each function itself")
        parts.append(table(perf_profile(method, args.kind, args.faces,
                                        args.repeat, args.top), "function"))
        nu, nv = torus.structured_size(args.kind, args.callgrind_faces)
        faces = torus.structured_faces(args.kind, nu, nv)
        total, steps, functions = callgrind_profile(
            method, args.kind, args.callgrind_faces, args.top)
        parts.append(f"### {method}, torus-{args.kind}-{faces}: callgrind, "
                     f"instructions inside curvatureConstraint::evaluate "
                     f"(3 evaluations, {total / 3 / faces:.0f} instructions "
                     "per face and evaluation)")
        parts.append("Steps, with what they call:")
        parts.append(table(steps, "step"))
        parts.append("Functions themselves:")
        parts.append(table(functions, "function"))
    text = "\n\n".join(parts)
    print(text)
    with open(args.out, "w") as f:
        f.write(text + "\n")


if __name__ == "__main__":
    main()
