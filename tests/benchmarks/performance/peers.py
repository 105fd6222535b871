# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python peers of the performance benchmark, one method on one surface
per process (so that the process's peak memory is the method's), printing
one JSON line with the keys of Benchmark-performance's:

- vtk-mean-gauss: VTK's vtkCurvatures, mean then Gauss (Meyer et al. 2003,
  ParaView's Curvature filter), each Update() on the polydata made once
  from the arrays;
- libigl-cot: libigl's cotangent route, as the accuracy benchmark takes it
  (tests/benchmarks/accuracy/estimators.py): cotmatrix, massmatrix
  (Voronoi), H = |M^-1 L x|/2 signed by per_vertex_normals, K =
  gaussian_curvature / the mass.

Both take triangles: a quad torus is given as its triangulated equivalent
(each quad split along its a-c diagonal, the same points); the row keeps
the case's name and number of faces and says how many triangles were used.
The timing is benchmarkRuns's: one untimed run, then runs until at least
--repeat of them and together --min-seconds, or --max-repeat.

    python3 peers.py --method vtk-mean-gauss --torus tri --nu 200 --nv 100
    python3 peers.py --method libigl-cot --surface torus.obj
"""

import argparse
import json
import resource
import statistics
import time

import numpy as np

import torus

METHODS = ("vtk-mean-gauss", "libigl-cot")


def status_bytes(key):
    """A size of /proc/self/status in bytes (VmRSS, VmHWM)."""
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(key + ":"):
                return 1024 * int(line.split()[1])
    return -1


def median_seconds(run, min_repeat, max_repeat, min_seconds):
    """benchmarkRuns::medianSeconds: (median, number of timed runs)."""
    run()
    seconds = []
    while (len(seconds) < min_repeat
           or (sum(seconds) < min_seconds and len(seconds) < max_repeat)):
        start = time.perf_counter()
        run()
        seconds.append(time.perf_counter() - start)
    return statistics.median(seconds), len(seconds)


def vtk_mean_gauss(points, tris):
    """A run of vtkCurvatures' mean and Gauss filters on the polydata."""
    import vtk
    from vtk.util.numpy_support import numpy_to_vtk
    vtk_points = vtk.vtkPoints()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points), deep=True))
    cells = vtk.vtkCellArray()
    offsets = np.arange(0, 3 * len(tris) + 1, 3, dtype=np.int64)
    cells.SetData(numpy_to_vtk(offsets, deep=True, array_type=vtk.VTK_ID_TYPE),
                  numpy_to_vtk(np.ascontiguousarray(tris).ravel(), deep=True,
                               array_type=vtk.VTK_ID_TYPE))
    poly = vtk.vtkPolyData()
    poly.SetPoints(vtk_points)
    poly.SetPolys(cells)

    def run():
        for setter in ("SetCurvatureTypeToMean", "SetCurvatureTypeToGaussian"):
            curvatures = vtk.vtkCurvatures()
            curvatures.SetInputData(poly)
            getattr(curvatures, setter)()
            curvatures.Update()
    return run


def libigl_cot(points, tris):
    """A run of libigl's cotangent route to H and K."""
    import igl
    V = np.ascontiguousarray(points, dtype=float)
    F = np.ascontiguousarray(tris, dtype=np.int64)

    def run():
        L = igl.cotmatrix(V, F)
        M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI)
        area = M.diagonal()
        HN = -(L @ V) / area[:, None]
        normals = igl.per_vertex_normals(V, F)
        H = 0.5 * np.sign(np.einsum("ij,ij->i", HN, normals)) \
            * np.linalg.norm(HN, axis=1)
        K = igl.gaussian_curvature(V, F) / area
        return H, K
    return run


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--method", choices=METHODS, required=True)
    parser.add_argument("--torus", choices=("tri", "quad"))
    parser.add_argument("--nu", type=int)
    parser.add_argument("--nv", type=int)
    parser.add_argument("--surface")
    parser.add_argument("--kind", default="unstructured")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--max-repeat", type=int, default=51)
    parser.add_argument("--min-seconds", type=float, default=1.0)
    args = parser.parse_args(argv)

    if args.surface:
        points, faces = torus.read_obj(args.surface)
        kind = args.kind
    else:
        points, faces = torus.structured(args.torus, args.nu, args.nv)
        kind = args.torus
    tris = torus.triangles(faces)
    # The library loaded, the arrays in memory
    make = vtk_mean_gauss if args.method == "vtk-mean-gauss" else libigl_cot
    run = make(points, tris)
    input_bytes = status_bytes("VmRSS")
    seconds, repeat = median_seconds(run, args.repeat, args.max_repeat,
                                     args.min_seconds)
    print(json.dumps({
        "case": f"torus-{kind}-{len(faces)}", "faces": len(faces),
        "points": len(points), "method": args.method, "seconds": seconds,
        "repeat": repeat,
        "peak_rss_bytes": 1024 * resource.getrusage(
            resource.RUSAGE_SELF).ru_maxrss,
        "input_rss_bytes": input_bytes, "triangles": len(tris)}))


if __name__ == "__main__":
    main()
