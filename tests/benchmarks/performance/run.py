# SPDX-License-Identifier: GPL-3.0-or-later
"""The performance benchmark (run it as
tests/benchmarks/performance/run, which sources etc/bashrc and builds).

On tori of 10^4 to 10^7 faces (structured triangles and quadrilaterals made
in memory from (nu, nv); gmsh's unstructured triangles up to 10^6 faces,
cached as OBJ) it runs every method side by side, one method per process so
that each process's peak memory is its method's:

| method | program | what is timed |
| --- | --- | --- |
| cotangent-value, -gradient | Benchmark-performance | curvatureConstraint::evaluate, SGAC (and dC/dx) |
| cotangent-first | Benchmark-performance | a surface's first evaluation: building curvatureSurface, then the value (the k-rings and features are built there) |
| fitted-*, default-* | Benchmark-performance | the same with `estimator fitted;` / no estimator entry (the library's default) |
| probe | Benchmark-performance | cotangentProbe, the fused pass: the cotangent limit |
| topology | Benchmark-performance | building curvatureSurface |
| vtk-mean-gauss, libigl-cot | peers.py | vtkCurvatures mean + Gauss; libigl's cotmatrix, massmatrix, gaussian_curvature |
| cgal-jet | Benchmark-jetFitting | CGAL's jet fitting, degree 4 over 2 rings, once per point (cases up to --cgal-max-faces) |
| functionObject, -np2 | Benchmark-functionObject | patchCurvature's execute() on the extruded case, points moved before each call, serial and mpirun -np 2 (cases up to --fo-max-faces) |
| concurrency | Benchmark-performance | two cotangent-value processes at once, each on the whole torus: 2 cotangent-value / this is the speed-up two processes can reach on this machine, the bound of -np 2's |

Checks (the run exits 1 if one fails): the driver's cotangent value equals
surfaceCurvature's on the same mesh (its OBJ) to 1e-12 relative, per point
(H, K, total curvature, relative to their largest magnitude) and for the
constraint value; the probe's H, K equal the cotangent estimator's with
the barycentric scheme to 1e-10 relative (round-off: K is a difference of
angle sums near 2 pi); the function object's constraint value equals the
kernel's on the same points to 1e-12 relative.

It writes results.json (the rows: case, faces, method, seconds, peak_rss_bytes
and what the program also said) and results.md (the tables it prints:
medians, memory, the ratios of the issue's targets with whether each is
met, the checks, the machine).
"""

import argparse
import concurrent.futures
import json
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TESTS_DIR = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, TESTS_DIR)

import foamcase  # noqa: E402
import torus  # noqa: E402

#: Every method of results.json, in the order of the tables
METHODS = ("cotangent-value", "cotangent-gradient", "cotangent-first",
           "fitted-value", "fitted-gradient", "fitted-first",
           "default-value", "default-gradient", "default-first",
           "vtk-mean-gauss", "libigl-cot", "cgal-jet", "probe", "topology",
           "functionObject", "functionObject-np2", "concurrency")

#: The libcurvature estimators the benchmark times, by the name the
#: estimator table (Benchmark-performance -estimators) gives them; default
#: is the library's default estimator (no estimator entry)
FAMILIES = ("cotangent", "fitted", "default")

DEFAULT_SIZES = (10 ** 4, 10 ** 5, 10 ** 6, 10 ** 7)

#: The issue's targets
TARGETS = {
    "value/probe": 1.5, "value/VTK": 0.35, "gradient/value": 2.5,
    "CGAL/estimator per point": 10.0, "functionObject/kernel": 1.2,
    "topology/evaluation": 1.0, "first/repeated": 2.0,
    "10^7/10^6": 11.0, "np2 speed-up": 1.7,
    "bytes per face": 250.0,
}

#: Agreement of the fast paths with the reference path
CHECK_RTOL = 1e-12
#: The probe against the barycentric estimator: round-off of K's angle sums
PROBE_RTOL = 1e-10

#: Seconds one process may take
TIMEOUT = 3600


# ----------------------------------------------------------------------------
# Processes
# ----------------------------------------------------------------------------

def run_process(args, cwd=None, timeout=TIMEOUT):
    """Run a command; (stdout, its own peak resident bytes).  Raises with
    the end of its output if it fails."""
    with tempfile.TemporaryFile("w+") as out, \
            tempfile.TemporaryFile("w+") as err:
        proc = subprocess.Popen(args, cwd=cwd, stdout=out, stderr=err,
                                text=True)
        deadline = time.monotonic() + timeout
        while True:
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                break
            if time.monotonic() > deadline:
                proc.kill()
                os.wait4(proc.pid, 0)
                raise RuntimeError(f"{' '.join(args)}: more than {timeout} s")
            time.sleep(0.02)
        proc.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0)
        err.seek(0)
        stdout, stderr = out.read(), err.read()
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, args))} failed "
                           f"({proc.returncode}):\n{(stdout + stderr)[-3000:]}")
    return stdout, 1024 * usage.ru_maxrss


def json_line(stdout):
    """The last JSON line a driver printed."""
    lines = [line for line in stdout.splitlines() if line.startswith("{")]
    return json.loads(lines[-1])


def estimator_names():
    """The estimator table of this build."""
    out, _ = run_process(["Benchmark-performance", "-estimators"])
    return out.split()


# ----------------------------------------------------------------------------
# Cases
# ----------------------------------------------------------------------------

class Case:
    """One torus: structured from (nu, nv) or an OBJ file."""

    def __init__(self, kind, work, nominal, nu=None, nv=None, surface=None,
                 faces=None):
        self.kind, self.work, self.nominal = kind, work, nominal
        self.nu, self.nv, self.surface = nu, nv, surface
        self.faces = faces if faces is not None else \
            torus.structured_faces(kind, nu, nv)
        self.name = f"torus-{kind}-{self.faces}"
        self.dir = os.path.join(work, self.name)
        os.makedirs(self.dir, exist_ok=True)

    @classmethod
    def make(cls, kind, faces, work):
        if kind == "unstructured":
            path, n = torus.unstructured_obj(work, faces)
            return cls(kind, work, faces, surface=path, faces=n)
        nu, nv = torus.structured_size(kind, faces)
        return cls(kind, work, faces, nu=nu, nv=nv)

    @property
    def obj(self):
        return self.surface or os.path.join(self.dir, "surface.obj")

    def driver_args(self):
        if self.surface:
            return ["-surface", self.surface, "-kind", self.kind]
        return ["-torus", self.kind, "-nu", str(self.nu), "-nv", str(self.nv)]

    def peer_args(self):
        if self.surface:
            return ["--surface", self.surface, "--kind", self.kind]
        return ["--torus", self.kind, "--nu", str(self.nu),
                "--nv", str(self.nv)]


def missing(case, method, reason):
    return {"case": case.name, "faces": case.faces, "method": method,
            "seconds": None, "peak_rss_bytes": None, "missing": reason}


# ----------------------------------------------------------------------------
# The methods
# ----------------------------------------------------------------------------

class Benchmark:
    def __init__(self, args):
        self.args = args
        self.env = foamcase.foam_environment()
        self.estimators = estimator_names()
        self.rows = []
        self.checks = []
        self.policy = ["-repeat", str(args.repeat), "-minSeconds",
                       str(args.min_seconds)]

    def log(self, text):
        print(text, file=sys.stderr, flush=True)

    def add(self, row):
        self.rows.append(row)
        seconds = row["seconds"]
        self.log(f"  {row['case']:28s} {row['method']:20s} "
                 + (f"{1e3 * seconds:12.3f} ms" if seconds is not None
                    else f"missing: {row['missing']}"))
        return row

    def driver(self, case, method, *extra):
        out, _ = run_process(["Benchmark-performance", "-method", method,
                              *case.driver_args(), *self.policy, *extra])
        return self.add(json_line(out))

    def kernels(self, case, check, wanted):
        obj_needed = case.nominal <= max(self.args.cgal_max_faces,
                                       self.args.fo_max_faces) or check
        for family in FAMILIES:
            for step in ("value", "gradient", "first"):
                method = f"{family}-{step}"
                if method not in wanted:
                    continue
                extra = []
                if method == "cotangent-value":
                    if obj_needed and not os.path.exists(case.obj):
                        extra += ["-write", case.obj]
                    if check:
                        extra += ["-csv", os.path.join(case.dir, "value.csv")]
                self.driver(case, method, *extra)
        for method in ("probe", "topology"):
            if method in wanted:
                self.driver(case, method)

    def peers(self, case, wanted):
        for method in ("vtk-mean-gauss", "libigl-cot"):
            if method not in wanted:
                continue
            out, _ = run_process([sys.executable,
                                  os.path.join(HERE, "peers.py"),
                                  "--method", method, *case.peer_args(),
                                  "--repeat", str(self.args.repeat),
                                  "--min-seconds", str(self.args.min_seconds)])
            self.add(json_line(out))

    def ensure_obj(self, case):
        """The case's OBJ, written by the driver if no method wrote it."""
        if not os.path.exists(case.obj):
            run_process(["Benchmark-performance", "-method", "probe",
                         *case.driver_args(), "-repeat", "1", "-minSeconds",
                         "0", "-write", case.obj])

    def cgal(self, case):
        if case.nominal > self.args.cgal_max_faces:
            self.add(missing(case, "cgal-jet", "not run above "
                             f"{self.args.cgal_max_faces} faces (its time "
                             "per point is that of the smaller cases)"))
            return
        self.ensure_obj(case)
        seconds, peaks = [], []
        while not seconds or (sum(seconds) < self.args.min_seconds
                              and len(seconds) < self.args.repeat):
            out, peak = run_process(
                ["Benchmark-jetFitting", case.obj, "-csv",
                 os.path.join(case.dir, "cgal"), "-degrees", "(4)",
                 "-rings", "(2)"])
            seconds.append(float(re.search(r"seconds (\S+)", out).group(1)))
            peaks.append(peak)
        points = self.points(case)
        median = float(np.median(seconds))
        self.add({"case": case.name, "faces": case.faces, "points": points,
                  "method": "cgal-jet", "seconds": median,
                  "repeat": len(seconds), "peak_rss_bytes": max(peaks),
                  "per_point_seconds": median / points,
                  "degree": 4, "rings": 2})

    def points(self, case):
        for row in self.rows:
            if row["case"] == case.name and row.get("points"):
                return row["points"]
        with open(case.obj) as f:
            return sum(1 for line in f if line.startswith("v "))

    def function_object(self, case):
        if case.nominal > self.args.fo_max_faces:
            for method in ("functionObject", "functionObject-np2"):
                self.add(missing(case, method, "not run above "
                                 f"{self.args.fo_max_faces} faces (the "
                                 "extruded case's mesh)"))
            return
        self.ensure_obj(case)
        root = os.path.join(case.dir, "case")
        timeout = self.args.case_timeout
        if not os.path.exists(os.path.join(root, "torus", "constant",
                                           "polyMesh", "faces")):
            shutil.rmtree(root, ignore_errors=True)
            foamcase.extruded_case(root, "torus", _ObjFile(case.obj),
                                   self.env, timeout=timeout)
        foam = os.path.join(root, "torus")
        if not os.path.exists(os.path.join(foam, "processor1")):
            foamcase.decompose(foam, 2, self.env, timeout=timeout)
        for prefix, method in (([], "functionObject"),
                               (foamcase.mpirun(2), "functionObject-np2")):
            shutil.rmtree(os.path.join(foam, "postProcessing"),
                          ignore_errors=True)
            out, _ = run_process(
                [*prefix, "Benchmark-functionObject", "-label", case.name,
                 *(["-parallel"] if prefix else []), *self.policy],
                cwd=foam)
            row = json_line(out)
            row["method"] = method
            self.add(row)
            self.check(case, f"{method}: constraint value = kernel's",
                       row["relative_difference"], CHECK_RTOL)

    def concurrency(self, case):
        """Two cotangent-value processes started together: the median of
        each, and their mean as the row's seconds."""
        args = ["Benchmark-performance", "-method", "cotangent-value",
                *case.driver_args(), *self.policy]
        with concurrent.futures.ThreadPoolExecutor(2) as pool:
            outs = list(pool.map(lambda _: run_process(args), range(2)))
        rows = [json_line(out) for out, _ in outs]
        each = [row["seconds"] for row in rows]
        self.add({"case": case.name, "faces": case.faces,
                  "method": "concurrency", "seconds": float(np.mean(each)),
                  "seconds_each": each,
                  "repeat": min(row["repeat"] for row in rows),
                  "peak_rss_bytes": max(peak for _, peak in outs)})

    # ------------------------------------------------------------------
    # Checks
    # ------------------------------------------------------------------

    def check(self, case, what, difference, tolerance):
        self.checks.append({"case": case.name, "check": what,
                            "difference": difference,
                            "tolerance": tolerance,
                            "passed": bool(difference <= tolerance)})

    def reference_checks(self, case):
        """The driver's cotangent value against surfaceCurvature's; the
        probe against the barycentric estimator."""
        csv = os.path.join(case.dir, "surfaceCurvature.csv")
        out, _ = run_process(["surfaceCurvature", case.obj, "-scheme", "SGAC",
                              "-csv", csv])
        printed = float(re.search(r"Constraint value[^:]*:\s*(\S+)",
                                  out).group(1))
        reference = read_csv(csv)
        driver = read_csv(os.path.join(case.dir, "value.csv"))
        for name in ("H", "K", "totalCurvature"):
            self.check(case, f"cotangent-value {name} = surfaceCurvature's",
                       relative(driver[name], reference[name]), CHECK_RTOL)
        value = next(row["value"] for row in self.rows
                     if row["case"] == case.name
                     and row["method"] == "cotangent-value")
        self.check(case, "cotangent-value constraint = surfaceCurvature's",
                   abs(value - printed) / abs(printed), CHECK_RTOL)

        csvs = {}
        for method, options in (("probe", []),
                                ("cotangent-value", ["-scheme",
                                                     "barycentric"])):
            csvs[method] = os.path.join(case.dir, f"{method}-check.csv")
            run_process(["Benchmark-performance", "-method", method,
                         *case.driver_args(), *options, "-repeat", "1",
                         "-minSeconds", "0", "-csv", csvs[method]])
        probe, barycentric = (read_csv(csvs[m]) for m in
                              ("probe", "cotangent-value"))
        for name in ("H", "K", "totalCurvature"):
            self.check(case, f"probe {name} = barycentric estimator's",
                       relative(probe[name], barycentric[name]), PROBE_RTOL)

    # ------------------------------------------------------------------

    def run_case(self, case, first_round=True):
        self.log(f"{case.name}:")
        check = first_round and case.nominal <= self.args.check_max_faces
        wanted = set(self.args.methods or METHODS)
        if wanted & {m for m in METHODS if m.split("-")[0] in FAMILIES
                     or m in ("probe", "topology")}:
            self.kernels(case, check, wanted)
        if wanted & {"vtk-mean-gauss", "libigl-cot"}:
            self.peers(case, wanted)
        if "cgal-jet" in wanted:
            self.cgal(case)
        if wanted & {"functionObject", "functionObject-np2"}:
            self.function_object(case)
        if "concurrency" in wanted:
            self.concurrency(case)
        if check and "cotangent-value" in wanted:
            self.reference_checks(case)


class _ObjFile:
    """foamcase.make_case's mesh: an OBJ already written."""

    def __init__(self, path):
        self.path = path

    def write_obj(self, path):
        shutil.copyfile(self.path, path)


def read_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, k] for k, name in enumerate(header)}


def relative(a, b):
    """max |a - b| / max |b|."""
    return float(np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-300))


# ----------------------------------------------------------------------------
# Tables
# ----------------------------------------------------------------------------

def machine():
    cpu = "unknown CPU"
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    with open("/proc/meminfo") as f:
        mem = int(f.readline().split()[1]) / 2 ** 20
    return (f"{cpu}, {os.cpu_count()} cores, {mem:.0f} GiB; "
            f"{platform.system()} {platform.release()}; "
            f"load average {os.getloadavg()[0]:.2f}")


def by_key(rows):
    return {(row["case"], row["method"]): row for row in rows}


def seconds_of(table, case, method):
    row = table.get((case, method))
    return row["seconds"] if row and row["seconds"] is not None else None


def own_bytes_per_face(row):
    """The method's own memory per face: the peak above the process with
    the surface's arrays in memory."""
    if not row or row.get("peak_rss_bytes") is None \
            or row.get("input_rss_bytes") is None:
        return None
    return (row["peak_rss_bytes"] - row["input_rss_bytes"]) / row["faces"]


def fmt(x, digits=3):
    if x is None:
        return "missing"
    if isinstance(x, str):
        return x
    return f"{x:.{digits}g}"


def medians_table(rows, cases):
    table = by_key(rows)
    methods = [m for m in METHODS if any((c, m) in table for c in cases)]
    lines = ["| case | " + " | ".join(methods) + " |",
             "|---|" + "---:|" * len(methods)]
    for case in cases:
        cells = []
        for method in methods:
            s = seconds_of(table, case, method)
            cells.append("-" if s is None else f"{1e3 * s:.4g}")
        lines.append(f"| {case} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def memory_table(rows, cases):
    table = by_key(rows)
    methods = [m for m in ("cotangent-value", "cotangent-gradient",
                           "fitted-value", "fitted-gradient", "default-value",
                           "default-gradient", "probe", "topology",
                           "vtk-mean-gauss", "libigl-cot")
               if any(seconds_of(table, c, m) is not None for c in cases)]
    lines = ["| case | " + " | ".join(methods) + " |",
             "|---|" + "---:|" * len(methods)]
    for case in cases:
        cells = []
        for method in methods:
            row = table.get((case, method))
            own = own_bytes_per_face(row)
            cells.append("-" if own is None else
                         f"{own:.0f} ({row['peak_rss_bytes'] / row['faces']:.0f})")
        lines.append(f"| {case} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def largest(cases, kind, limit=None):
    """Names of the kind's cases, largest first (up to limit faces)."""
    chosen = [c for c in cases if c.kind == kind
              and (limit is None or c.faces <= limit)]
    return sorted(chosen, key=lambda c: -c.faces)


def target_rows(rows, cases):
    """(quantity, case, measured, target, met, note) of every target the
    run can say something about, at each kind's largest case that has the
    numbers."""
    table = by_key(rows)
    out = []

    def s(case, method):
        return seconds_of(table, case.name, method)

    def per_point(case, method):
        row = table.get((case.name, method))
        if not row or row["seconds"] is None or not row.get("points"):
            return None
        return row["seconds"] / row["points"]

    def first(kind, need):
        for case in largest(cases, kind):
            if all(s(case, m) is not None for m in need):
                return case
        return None

    def add(quantity, case, measured, target, at_most=True, note=""):
        if measured is None:
            out.append((quantity, case.name if case else "-", None,
                     f"{'<=' if at_most else '>='} {target:g}", "missing",
                     note))
            return
        met = measured <= target if at_most else measured >= target
        bound = f"{'<=' if at_most else '>='} {target:g}"
        out.append((quantity, case.name, measured, bound,
                    "yes" if met else
                    f"no ({measured / target:.2f} x the target)"
                    if at_most else
                    f"no ({target / measured:.2f} x short)", note))

    kinds = [k for k in torus.KINDS if any(c.kind == k for c in cases)]
    for kind in kinds:
        case = first(kind, ["cotangent-value", "probe"])
        if case:
            add("cotangent value / probe", case,
                s(case, "cotangent-value") / s(case, "probe"),
                TARGETS["value/probe"],
                note="quads: the probe averages both triangulations"
                if kind == "quad" else "")
        case = first(kind, ["cotangent-value", "vtk-mean-gauss"])
        if case:
            add("cotangent value / VTK", case,
                s(case, "cotangent-value") / s(case, "vtk-mean-gauss"),
                TARGETS["value/VTK"],
                note="VTK on the triangulated quads" if kind == "quad" else "")
    built = {f for f in FAMILIES
             if any(r["method"] == f"{f}-value" and r["seconds"] is not None
                    for r in rows)}
    # Not in the build: a row says so; not asked for (--methods): no row
    absent = {f for f in FAMILIES
              if any(r["method"].startswith(f"{f}-") and r.get("missing")
                     for r in rows)}
    for family in FAMILIES:
        if family not in built and family not in absent:
            continue
        if family not in built:
            add(f"{family} gradient / value", None, None,
                TARGETS["gradient/value"],
                note=f"no estimator {family} in this build")
            continue
        for kind in kinds:
            case = first(kind, [f"{family}-value", f"{family}-gradient"])
            if case:
                add(f"{family} gradient / value", case,
                    s(case, f"{family}-gradient") / s(case, f"{family}-value"),
                    TARGETS["gradient/value"])
    for family in ("fitted", "default"):
        if family not in built and family not in absent:
            continue
        if family not in built:
            add(f"CGAL per point / {family} per point", None, None,
                TARGETS["CGAL/estimator per point"], at_most=False,
                note=f"no estimator {family} in this build")
            continue
        for kind in kinds:
            case = first(kind, ["cgal-jet", f"{family}-value"])
            if case:
                add(f"CGAL per point / {family} per point", case,
                    per_point(case, "cgal-jet")
                    / per_point(case, f"{family}-value"),
                    TARGETS["CGAL/estimator per point"], at_most=False,
                    note="CGAL: degree 4, 2 rings")
    for family in sorted(built, key=FAMILIES.index):
        for kind in kinds:
            case = first(kind, [f"{family}-first", f"{family}-value"])
            if case:
                add(f"{family} first / repeated evaluation", case,
                    s(case, f"{family}-first") / s(case, f"{family}-value"),
                    TARGETS["first/repeated"],
                    note="first: building the surface, its k-rings and "
                         "features, then the value")
    for kind in kinds:
        case = first(kind, ["functionObject"])
        if case:
            row = table[(case.name, "functionObject")]
            add("functionObject / kernel (serial)", case,
                row["seconds"] / row["kernel_seconds"],
                TARGETS["functionObject/kernel"],
                note="moving points; the kernel on the same patch in the "
                     "same process")
            edges_built = row.get("mesh_edges_built")
            out.append(("whole-mesh edges or pointEdges built", case.name,
                        "yes" if edges_built else "no", "no",
                        "no" if edges_built else "yes",
                        "after the function object and the kernel"))
    for kind in kinds:
        case = first(kind, ["topology", "cotangent-value"])
        if case:
            add("topology / cotangent value", case,
                s(case, "topology") / s(case, "cotangent-value"),
                TARGETS["topology/evaluation"])
    for kind in kinds:
        for method in ("cotangent-value", "cotangent-gradient"):
            big = [c for c in largest(cases, kind) if s(c, method)]
            pair = next(((a, b) for a in big for b in big
                         if 8 <= a.faces / b.faces <= 12), None)
            if pair:
                a, b = pair
                add(f"{method}, {decade(a.nominal)} / {decade(b.nominal)} "
                    "faces", a, s(a, method) / s(b, method),
                    TARGETS["10^7/10^6"],
                    note=f"faces ratio {a.faces / b.faces:.3f}")
    for kind in kinds:
        case = first(kind, ["functionObject", "functionObject-np2"])
        if case:
            serial = table[(case.name, "functionObject")]
            parallel = table[(case.name, "functionObject-np2")]
            add("np2 speed-up, function object", case,
                serial["seconds"] / parallel["seconds"],
                TARGETS["np2 speed-up"], at_most=False,
                note="the target's case is 10^7 faces" if case.faces < 5e6
                else "")
            add("np2 speed-up, kernel alone", case,
                serial["kernel_seconds"] / parallel["kernel_seconds"],
                TARGETS["np2 speed-up"], at_most=False,
                note="the patchSurface kernel in the same processes")
    for kind in kinds:
        case = first(kind, ["cotangent-value", "concurrency"])
        if case:
            add("two processes at once: 2 x one alone / each's time", case,
                2 * s(case, "cotangent-value") / s(case, "concurrency"),
                TARGETS["np2 speed-up"], at_most=False,
                note="the machine's bound on the np2 speed-up (two "
                     "cotangent-value processes on this case)")
    for kind in kinds:
        for method in ("cotangent-value", "cotangent-gradient"):
            case = first(kind, [method])
            if case:
                add(f"bytes per face, {method}", case,
                    own_bytes_per_face(table[(case.name, method)]),
                    TARGETS["bytes per face"],
                    note="peak above the surface's arrays (topology and "
                         "evaluation)")
    return out


def decade(n):
    """10^k for a power of ten, else the number."""
    k = round(math.log10(n))
    return f"10^{k}" if 10 ** k == n else str(n)


def targets_table(rows, cases):
    lines = ["| ratio | case | measured | target | met | note |",
             "|---|---|---:|---|---|---|"]
    for quantity, case, measured, target, met, note in target_rows(rows,
                                                                   cases):
        lines.append(f"| {quantity} | {case} | {fmt(measured)} | {target} "
                     f"| {met} | {note} |")
    return "\n".join(lines)


def checks_table(checks):
    lines = ["| case | check | relative difference | tolerance | passed |",
             "|---|---|---:|---:|---|"]
    for c in checks:
        lines.append(f"| {c['case']} | {c['check']} | {c['difference']:.2e} "
                     f"| {c['tolerance']:.0e} | "
                     f"{'yes' if c['passed'] else 'NO'} |")
    return "\n".join(lines)


def per_point_table(rows, cases):
    """The fitting methods' and the cotangent value's time per point."""
    table = by_key(rows)
    methods = ("cgal-jet", "fitted-value", "default-value", "cotangent-value")
    lines = ["| case | " + " | ".join(f"{m} [us/point]" for m in methods)
             + " |", "|---|" + "---:|" * len(methods)]
    for case in cases:
        cells = []
        for method in methods:
            row = table.get((case, method))
            if not row or row["seconds"] is None or not row.get("points"):
                cells.append("-")
            else:
                cells.append(f"{1e6 * row['seconds'] / row['points']:.3g}")
        lines.append(f"| {case} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


# ----------------------------------------------------------------------------

def parse_size(text):
    return int(float(text))


class RecordedCase:
    """A case of an earlier run, known by its rows only."""

    def __init__(self, name, faces):
        self.name, self.faces = name, faces
        self.kind = name.split("-")[1]
        self.nominal = 10 ** round(math.log10(faces))


def merge_earlier_rows(bench, cases, path):
    """The rows of path whose (case, method) this run did not remake go
    before this run's, and their cases into cases (smallest first)."""
    with open(path) as f:
        earlier = json.load(f)
    remade = {(r["case"], r["method"]) for r in bench.rows}
    kept = [r for r in earlier if (r["case"], r["method"]) not in remade]
    bench.rows[:0] = kept
    known = {c.name for c in cases}
    for row in kept:
        if row["case"] not in known:
            known.add(row["case"])
            cases.append(RecordedCase(row["case"], row["faces"]))
    order = {kind: i for i, kind in enumerate(torus.KINDS)}
    cases.sort(key=lambda c: (c.nominal, order.get(c.kind, 99), c.faces))


def median_over_rounds(rows):
    """One row per case and method: of the rounds' rows, the one with the
    median time (the lower of the two middle ones), with every round's
    time in round_seconds."""
    groups = {}
    for row in rows:
        groups.setdefault((row["case"], row["method"]), []).append(row)
    merged = []
    for group in groups.values():
        timed = sorted((r for r in group if r["seconds"] is not None),
                       key=lambda r: r["seconds"])
        if not timed:
            merged.append(group[0])
            continue
        row = dict(timed[(len(timed) - 1) // 2])
        row["round_seconds"] = [r["seconds"] for r in group
                                if r["seconds"] is not None]
        merged.append(row)
    return merged


def main(argv=None):
    parser = argparse.ArgumentParser(
        description="The performance benchmark")
    parser.add_argument("--sizes", nargs="+", type=parse_size,
                        default=list(DEFAULT_SIZES),
                        help="faces of the tori (default 1e4 1e5 1e6 1e7)")
    parser.add_argument("--kinds", nargs="+", choices=torus.KINDS,
                        default=list(torus.KINDS))
    parser.add_argument("--methods", nargs="+", choices=METHODS,
                        help="only these (default: all)")
    parser.add_argument("--quick", action="store_true",
                        help="sizes 1e4 and 1e5, 3 runs of at least 0.1 s")
    parser.add_argument("--repeat", type=int, default=5,
                        help="at least this many timed runs (5)")
    parser.add_argument("--min-seconds", type=float, default=1.0,
                        help="runs until together this long (1 s)")
    parser.add_argument("--rounds", type=int, default=1,
                        help="run each case's methods this many times in "
                             "turn and keep each method's median over the "
                             "rounds: a ratio of two methods then compares "
                             "runs made minutes apart at most, while the "
                             "machine's speed drifts (1)")
    # The limits are on the sizes asked for (a gmsh torus of about 10^6
    # faces has a few more)
    parser.add_argument("--unstructured-max-faces", type=parse_size,
                        default=10 ** 6, help="gmsh's tori (1e6)")
    parser.add_argument("--cgal-max-faces", type=parse_size, default=10 ** 6,
                        help="CGAL's jet fitting (1e6)")
    parser.add_argument("--fo-max-faces", type=parse_size, default=10 ** 6,
                        help="the function object's cases (1e6)")
    parser.add_argument("--check-max-faces", type=parse_size,
                        default=10 ** 6,
                        help="the checks against surfaceCurvature (1e6)")
    parser.add_argument("--case-timeout", type=float, default=TIMEOUT,
                        help="seconds for extrudeMesh, decomposePar")
    parser.add_argument("--work", default=os.path.join(TESTS_DIR, "output",
                                                       "performance"),
                        help="meshes and cases (kept between runs)")
    parser.add_argument("--out", default=os.path.join(HERE, "results.json"))
    parser.add_argument("--merge", action="store_true",
                        help="keep the rows of --out that this run does not "
                             "remake (a size run on its own, e.g. --sizes "
                             "1e7, added to the earlier sizes' rows)")
    args = parser.parse_args(argv)
    if args.quick:
        if args.sizes == list(DEFAULT_SIZES):
            args.sizes = [10 ** 4, 10 ** 5]
        args.repeat, args.min_seconds = 3, 0.1

    start_machine = machine()
    bench = Benchmark(args)
    cases = []
    for size in sorted(set(args.sizes)):
        for kind in args.kinds:
            if kind == "unstructured" and size > args.unstructured_max_faces:
                bench.log(f"torus-unstructured about {size}: not made (gmsh "
                          f"above {args.unstructured_max_faces} faces)")
                continue
            cases.append(Case.make(kind, size, args.work))
    for round_index in range(max(args.rounds, 1)):
        if args.rounds > 1:
            bench.log(f"round {round_index + 1} of {args.rounds}")
        for case in cases:
            bench.run_case(case, first_round=round_index == 0)
    if args.rounds > 1:
        bench.rows = median_over_rounds(bench.rows)

    if args.merge and os.path.exists(args.out):
        merge_earlier_rows(bench, cases, args.out)
    names = [c.name for c in cases]
    with open(args.out, "w") as f:
        json.dump(bench.rows, f, indent=1)
        f.write("\n")
    end_machine = machine()
    text = "\n\n".join([
        f"Machine: {start_machine} (at the start), "
        f"{end_machine.rsplit('; ', 1)[1]} (at the end)",
        "Estimators in this build: " + " ".join(bench.estimators),
        "Median seconds of each method [ms]:",
        medians_table(bench.rows, names),
        "Memory: the method's own bytes per face (the process's peak above "
        "the surface's arrays in memory), and in parentheses the process's "
        "peak per face:",
        memory_table(bench.rows, names),
        "Time per point of the fitting methods:",
        per_point_table(bench.rows, names),
        "The issue's targets:",
        targets_table(bench.rows, cases),
        "Checks (fast paths against the reference path):",
        checks_table(bench.checks),
    ])
    print(text)
    with open(os.path.splitext(args.out)[0] + ".md", "w") as f:
        f.write(text + "\n")
    failed = [c for c in bench.checks if not c["passed"]]
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
