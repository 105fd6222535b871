# SPDX-License-Identifier: GPL-3.0-or-later
"""Where the benchmark's methods spend their time and memory (run it as
tests/benchmarks/performance/profile, which sources etc/bashrc, builds and
installs perf and valgrind where they are missing).  What bounds each of
the benchmark's missed targets, measured:

- time, for each method of Benchmark-performance asked for (default
  cotangent-value and cotangent-gradient, SGAC) on a structured torus:
  perf (cpu-clock samples of the timed runs only: the driver enables and
  disables the recording through perf's control fifo, benchmarkRuns.H), the
  share of the samples of each function itself (no callees: OpenFOAM and
  the library are built without frame pointers); and valgrind's callgrind
  (instructions, exact; collected inside curvatureConstraint::evaluate
  only): the steps of the evaluation with their callees (inclusive), then
  the functions themselves (exclusive);
- the function object against the kernel (--function-object): perf of
  Benchmark-functionObject's two phases on the performance benchmark's
  extruded case, each function's milliseconds per execution in each, so
  the difference is what execute() does beyond evaluate();
- memory (--memory): valgrind's massif at the peak of a cotangent-value
  run, the heap's bytes per face by the library function that allocated
  them (the first caller outside OpenFOAM's containers).

It prints markdown tables and writes them to profile.md beside this file.

    python3 profile.py [--methods cotangent-value ...] [--faces 1e6]
        [--callgrind-faces 1e5] [--callgrind-methods ...]
        [--function-object] [--memory] [--memory-faces 1e6]
"""

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import torus  # noqa: E402

METHODS = ("cotangent-value", "cotangent-gradient", "cotangent-first",
           "fitted-value", "fitted-gradient", "fitted-first",
           "default-value", "default-gradient", "default-first")

#: The steps of curvatureConstraint::evaluate (curvatureConstraint.H's
#: table) and of the reverse sweep, as callgrind names them
STEPS = re.compile(
    r"Foam::curvatureConstraint::(evaluate|estimateBoundary"
    r"|aggregate|computeGradient)$"
    r"|Foam::curvatureFeatures::find$"
    r"|Foam::curvatureEstimator::(estimate|gradient)$"
    r"|Foam::curvatureEstimators::\w+::(accumulate|curvatures"
    r"|accumulateAdjoint|curvaturesAdjoint)$"
    r"|Foam::curvatureKernels::fanWeightsAdjoint$")

#: Sampling frequency of perf [Hz]
FREQUENCY = 2000

#: Functions of OpenFOAM's and the standard library's containers: memory
#: is charged to their first caller outside them
CONTAINER = re.compile(
    r"^(operator new|malloc|calloc|realloc|std::|__gnu_cxx::"
    r"|Foam::(UList|List|FixedList|Field|DynamicList|DynamicField|tmp"
    r"|HashTable|HashSet|Map|PtrList|UPtrList|autoPtr|refPtr|IndirectList"
    r"|CompactListList|face|labelList|ListOps|Detail::)\b)")


#: The performance benchmark's meshes and cases (its --work)
WORK = os.path.join(HERE, "..", "..", "output", "performance")


def surface_of(kind, faces, work=WORK):
    """(Benchmark-performance's surface options, the case's name): a
    structured torus made in memory, or gmsh's unstructured one (the
    performance benchmark's cached OBJ, made on the first call)."""
    if kind == "unstructured":
        path, n = torus.unstructured_obj(work, faces)
        return ["-surface", path, "-kind", kind], f"torus-{kind}-{n}"
    nu, nv = torus.structured_size(kind, faces)
    return (["-torus", kind, "-nu", str(nu), "-nv", str(nv)],
            f"torus-{kind}-{torus.structured_faces(kind, nu, nv)}")


def driver_args(method, kind, faces, repeat, work=WORK):
    return ["Benchmark-performance", "-method", method,
            *surface_of(kind, faces, work)[0], "-repeat", str(repeat),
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


def perf_samples(args, cwd=None):
    """({function: samples}, stdout) of the recorded (timed) runs of the
    command args."""
    with tempfile.TemporaryDirectory() as work:
        fifo = os.path.join(work, "control")
        data = os.path.join(work, "perf.data")
        os.mkfifo(fifo)
        env = dict(os.environ, BENCHMARK_PERF_CONTROL=fifo)
        run = subprocess.run(["perf", "record", "-e", "cpu-clock", "-F",
                              str(FREQUENCY), "--control", f"fifo:{fifo}",
                              "-D", "-1", "-o", data, "--", *args],
                             env=env, cwd=cwd, check=True,
                             capture_output=True, text=True)
        report = subprocess.run(
            ["perf", "report", "-i", data, "--stdio", "--no-children", "-n",
             "--sort", "symbol"],
            check=True, capture_output=True, text=True).stdout
    samples = {}
    for line in report.splitlines():
        m = re.match(r"\s+[\d.]+%\s+(\d+)\s+\[[.k]\]\s+(.+?)\s*$", line)
        if m:
            name = short(m.group(2))
            samples[name] = samples.get(name, 0) + int(m.group(1))
    return samples, run.stdout


def perf_profile(method, kind, faces, repeat, top, work=WORK):
    """[(share %, function)] of the perf samples of the timed runs."""
    samples, _ = perf_samples(driver_args(method, kind, faces, repeat, work))
    total = sum(samples.values())
    return merged([(100 * n / total, name)
                   for name, n in samples.items()])[:top]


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
    shares = {}
    for p, name in inclusive:
        if STEPS.match(name):
            shares[name] = shares.get(name, 0.0) + p
    steps = [(100 * p / evaluate, name) for name, p in shares.items()]
    steps.sort(key=lambda s: -s[0])
    _, exclusive = parse(tables["no"])
    functions = [(100 * p / evaluate, name)
                 for p, name in merged(exclusive)[:top]]
    return total, steps, functions


def table(rows, header):
    lines = [f"| {header} | share |", "|---|---:|"]
    lines += [f"| `{name}` | {share:.1f} % |" for share, name in rows]
    return "\n".join(lines)


# ----------------------------------------------------------------------------
# The function object against the kernel
# ----------------------------------------------------------------------------

def function_object_profile(case, repeat, top):
    """(markdown, row): each function's milliseconds per execution in the
    function object's phase and in the kernel's, from perf runs of each
    phase of Benchmark-functionObject in the case."""
    per_run, row = {}, None
    for phase in ("functionObject", "kernel"):
        samples, out = perf_samples(
            ["Benchmark-functionObject", "-label", os.path.basename(
                os.path.dirname(os.path.dirname(case))),
             "-repeat", str(repeat), "-maxRepeat", str(repeat),
             "-minSeconds", "0", "-profile", phase], cwd=case)
        row = json.loads(next(line for line in out.splitlines()
                              if line.startswith("{")))
        runs = row["repeat" if phase == "functionObject" else
                   "kernel_repeat"]
        per_run[phase] = {name: 1000 * n / FREQUENCY / runs
                          for name, n in samples.items()}
    fo, kernel = per_run["functionObject"], per_run["kernel"]
    names = sorted(set(fo) | set(kernel),
                   key=lambda n: -abs(fo.get(n, 0) - kernel.get(n, 0)))
    lines = ["| function | function object [ms] | kernel [ms] | "
             "difference [ms] |", "|---|---:|---:|---:|"]
    for name in names[:top]:
        a, b = fo.get(name, 0.0), kernel.get(name, 0.0)
        lines.append(f"| `{name}` | {a:.1f} | {b:.1f} | {a - b:+.1f} |")
    lines.append(f"| all samples | {sum(fo.values()):.1f} | "
                 f"{sum(kernel.values()):.1f} | "
                 f"{sum(fo.values()) - sum(kernel.values()):+.1f} |")
    return "\n".join(lines), row


# ----------------------------------------------------------------------------
# Memory
# ----------------------------------------------------------------------------

def massif_peak(path):
    """The heap tree of massif's peak snapshot: (bytes, function,
    children) nodes."""
    with open(path) as f:
        lines = f.read().splitlines()
    snapshots, i = [], 0
    while i < len(lines):
        if lines[i].startswith("snapshot="):
            kind = None
            j = i + 1
            while j < len(lines) and not lines[j].startswith("snapshot="):
                if lines[j].startswith("heap_tree="):
                    kind = lines[j].split("=", 1)[1]
                    if kind in ("detailed", "peak"):
                        tree, _ = parse_tree(lines, j + 1)
                        snapshots.append((kind, tree))
                    break
                j += 1
            i = j
        else:
            i += 1
    peaks = [tree for kind, tree in snapshots if kind == "peak"]
    if peaks:
        return peaks[-1]
    return max((tree for _, tree in snapshots), key=lambda t: t[0])


def parse_tree(lines, i):
    """The node at lines[i] with its children, and the next line's
    index."""
    m = re.match(r"\s*n(\d+): (\d+) (.*)$", lines[i])
    n, size, rest = int(m.group(1)), int(m.group(2)), m.group(3)
    name = re.sub(r"^0x[0-9A-Fa-f]+: ", "", rest)
    name = re.sub(r" \((in|at) [^)]*\)$", "", name)
    i += 1
    children = []
    for _ in range(n):
        child, i = parse_tree(lines, i)
        children.append(child)
    return (size, short(name), children), i


def charge(node, sites, depth=0):
    """Add each allocation's bytes to the first caller outside the
    containers (or to the deepest function, where there is none)."""
    size, name, children = node
    if depth > 0 and not CONTAINER.match(name):
        sites[name] = sites.get(name, 0) + size
        return
    if not children:
        sites[name] = sites.get(name, 0) + size
        return
    for child in children:
        charge(child, sites, depth + 1)


def memory_profile(kind, faces, top):
    """(markdown, peak heap bytes per face)"""
    nu, nv = torus.structured_size(kind, faces)
    n = torus.structured_faces(kind, nu, nv)
    with tempfile.TemporaryDirectory() as work:
        out = os.path.join(work, "massif.out")
        subprocess.run(["valgrind", "--tool=massif", "--threshold=0.1",
                        "--depth=40", f"--massif-out-file={out}",
                        *driver_args("cotangent-value", kind, faces, 1)],
                       check=True, capture_output=True)
        tree = massif_peak(out)
    sites = {}
    charge(tree, sites)
    total = tree[0]
    lines = ["| allocated by | bytes per face | share |", "|---|---:|---:|"]
    for name, size in sorted(sites.items(), key=lambda s: -s[1])[:top]:
        lines.append(f"| `{name}` | {size / n:.1f} | "
                     f"{100 * size / total:.1f} % |")
    lines.append(f"| the heap at its peak | {total / n:.1f} | 100 % |")
    return "\n".join(lines), n, total / n


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--methods", nargs="+", choices=METHODS,
                        default=["cotangent-value", "cotangent-gradient"])
    parser.add_argument("--kind", choices=("tri", "quad", "unstructured"),
                        default="tri",
                        help="the torus (unstructured: perf of --methods "
                             "only)")
    parser.add_argument("--faces", type=lambda s: int(float(s)),
                        default=10 ** 6, help="perf's torus (1e6)")
    parser.add_argument("--callgrind-faces", type=lambda s: int(float(s)),
                        default=10 ** 5, help="callgrind's torus (1e5)")
    parser.add_argument("--callgrind-methods", nargs="*", choices=METHODS,
                        default=["cotangent-value", "cotangent-gradient"],
                        help="the methods callgrind runs too (a fit under "
                             "callgrind takes many minutes)")
    parser.add_argument("--repeat", type=int, default=10)
    parser.add_argument("--top", type=int, default=20)
    parser.add_argument("--function-object", action="store_true",
                        help="the function object's phases against the "
                             "kernel's, on the performance benchmark's "
                             "extruded case of --faces triangles")
    parser.add_argument("--work", default=WORK,
        help="the performance benchmark's cases (run --methods "
             "functionObject first)")
    parser.add_argument("--memory", action="store_true",
                        help="massif at the peak of cotangent-value")
    parser.add_argument("--memory-faces", type=lambda s: int(float(s)),
                        default=10 ** 6, help="massif's torus (1e6)")
    parser.add_argument("--out", default=os.path.join(HERE, "profile.md"))
    args = parser.parse_args(argv)

    parts = []
    if args.kind == "unstructured" and (
            args.callgrind_methods or args.function_object or args.memory):
        parser.error("--kind unstructured: perf of --methods only (give "
                     "--callgrind-methods with no method)")
    for method in args.methods:
        name = surface_of(args.kind, args.faces, args.work)[1]
        parts.append(f"### {method}, {name}: perf "
                     f"cpu-clock samples of {args.repeat} timed runs, "
                     "each function itself")
        parts.append(table(perf_profile(method, args.kind, args.faces,
                                        args.repeat, args.top, args.work),
                           "function"))
        if method not in args.callgrind_methods:
            continue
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
    if args.function_object:
        nu, nv = torus.structured_size(args.kind, args.faces)
        faces = torus.structured_faces(args.kind, nu, nv)
        case = os.path.join(args.work, f"torus-{args.kind}-{faces}", "case",
                            "torus")
        if not os.path.isdir(case):
            sys.exit(f"no case {case}: run tests/benchmarks/performance/run "
                     f"--sizes {args.faces:g} --kinds {args.kind} --methods "
                     "functionObject first")
        text, row = function_object_profile(case, args.repeat, args.top)
        parts.append(f"### functionObject against the kernel, "
                     f"torus-{args.kind}-{faces}: perf cpu-clock samples of "
                     f"{args.repeat} timed runs of each phase of "
                     "Benchmark-functionObject, milliseconds per execution "
                     f"(this run's medians: execute() "
                     f"{1000 * row['seconds']:.0f} ms, evaluate() "
                     f"{1000 * row['kernel_seconds']:.0f} ms), largest "
                     "differences first; the samples include the untimed "
                     "fvMesh::movePoints before each run (the face::sweptVol, "
                     "face::centre and primitiveMesh rows)")
        parts.append(text)
    if args.memory:
        text, faces, per_face = memory_profile(args.kind, args.memory_faces,
                                               args.top)
        parts.append(f"### cotangent-value, torus-{args.kind}-{faces}: "
                     "massif, the heap at its peak "
                     f"({per_face:.0f} bytes per face, the driver's surface "
                     "arrays included), by the first caller outside "
                     "OpenFOAM's containers")
        parts.append(text)
    text = "\n\n".join(parts)
    print(text)
    with open(args.out, "w") as f:
        f.write(text + "\n")


if __name__ == "__main__":
    main()
