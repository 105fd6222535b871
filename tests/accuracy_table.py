#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Measured accuracy of each area scheme on the test surfaces (markdown).

    source etc/bashrc && python3 tests/accuracy_table.py            # accuracy
    source etc/bashrc && python3 tests/accuracy_table.py --thesis   # thesis

The first prints, per surface and scheme (the thesis's, then the new
ones: conftest.NEW_SCHEMES, then the fitted and the blended estimators
with their defaults: ESTIMATES), the RMSE of the total curvature
k1^2 + k2^2 (eq. 5.7-5.8), the max relative error of H (max |H - H_e| /
max |H_e| on surfaces where H_e vanishes somewhere), the RMSE of H and the
max |K - K_e|, over interior points (all points on closed surfaces; on the
snapped sphere the points of quads only, or the points of a face of 5 or 6
points; on the saddle also its boundary points alone).  The second prints the reproduction of the thesis's tables
(tests/README.md).
"""

import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import surfaces  # noqa: E402
from conftest import (MESH_DIR, NEW_SCHEMES, SCHEMES,  # noqa: E402
                      run_surface_curvature, write_obj)
import thesis_reference as ref  # noqa: E402


def cases(workdir):
    """(name, mesh, analytic function, interior only or a point mask)."""
    sphere = surfaces.sphere_curvature
    torus = surfaces.torus_curvature
    snapped = surfaces.snapped_sphere(os.path.join(workdir, "snapped"))
    of_polygon, quads_only = surfaces.point_kinds(snapped)
    n_snapped = f"{len(snapped.points)} pts"
    return [
        ("sphere, icosphere level 3 (642 pts)", surfaces.icosphere(3),
         sphere, False),
        ("sphere, gmsh unstructured (546 pts)",
         surfaces.read_obj(os.path.join(MESH_DIR, "sphere_unstructured.obj")),
         sphere, False),
        ("torus 36x36 quads", surfaces.torus_quads(36, 36), torus, False),
        ("torus 36x36 triangles", surfaces.torus_triangles(36, 36), torus,
         False),
        ("torus, gmsh unstructured (2160 pts)",
         surfaces.read_obj(os.path.join(MESH_DIR, "torus_unstructured.obj")),
         torus, False),
        ("saddle z = (x^2 - y^2)/2, [-1,1]^2, 21x21, triangles",
         surfaces.saddle(21), surfaces.saddle_curvature, True),
        ("saddle, the same, boundary points only (one-sided estimates)",
         surfaces.saddle(21), surfaces.saddle_curvature,
         surfaces.saddle(21).boundary_points()),
        ("catenoid 36x21 quads, u in [-1,1]", surfaces.catenoid(21, 36),
         surfaces.catenoid_curvature, True),
        (f"sphere, snappyHexMesh level 2-3 ({n_snapped}), "
         f"points of quads only ({quads_only.sum()})", snapped, sphere,
         quads_only),
        (f"sphere, snappyHexMesh level 2-3 ({n_snapped}), "
         f"points of polygons ({of_polygon.sum()})", snapped, sphere,
         of_polygon),
    ]


#: The rows of each surface: the cotangent estimator with each area scheme,
#: then the fitted estimator with its defaults (3 rings, degree auto) and
#: the blend of the fit and the cotangent (voronoi) with its defaults
ESTIMATES = ([(scheme, ["-scheme", scheme])
              for scheme in SCHEMES + NEW_SCHEMES]
             + [("fitted", ["-estimator", "fitted"]),
                ("blended", ["-estimator", "blended"])])


def accuracy(workdir):
    """Print the accuracy table."""
    print("| Surface | Scheme | RMSE total curvature | max rel. error H "
          "| RMSE H | max abs. error K |")
    print("|---|---|---:|---:|---:|---:|")
    for k, (name, mesh, exact_fn, interior) in enumerate(cases(workdir)):
        path = write_obj(mesh, os.path.join(workdir, f"case{k}.obj"))
        if isinstance(interior, np.ndarray):
            mask = interior
        else:
            mask = (~mesh.boundary_points() if interior
                    else np.ones(len(mesh.points), bool))
        exact = exact_fn(mesh.points)
        for scheme, options in ESTIMATES:
            rc, out, csv = run_surface_curvature(path, *options)
            if rc != 0:
                raise SystemExit(out)
            e_tot = (csv["totalCurvature"] - exact["total"])[mask]
            e_h = (csv["H"] - exact["H"])[mask]
            e_k = (csv["K"] - exact["K"])[mask]
            scale = np.abs(exact["H"][mask])
            if scale.min() > 1e-12:
                rel_h = np.max(np.abs(e_h) / scale)
                rel = f"{rel_h:.3g}"
            else:
                rel = (f"{np.max(np.abs(e_h)) / max(scale.max(), 1e-300):.3g}"
                       if scale.max() > 1e-12 else
                       f"(abs) {np.max(np.abs(e_h)):.3g}")
            print(f"| {name} | {scheme} | {np.sqrt(np.mean(e_tot ** 2)):.4g} "
                  f"| {rel} | {np.sqrt(np.mean(e_h ** 2)):.3g} "
                  f"| {np.max(np.abs(e_k)):.3g} |")


def centre_value(workdir, mesh, scheme, precision=17, quantity="H"):
    path = write_obj(mesh, os.path.join(workdir, "c.obj"), precision)
    rc, out, csv = run_surface_curvature(path, "-scheme", scheme)
    if rc != 0:
        raise SystemExit(out)
    return csv[quantity][0]


def rmse_total(workdir, mesh, exact, scheme, interior):
    path = write_obj(mesh, os.path.join(workdir, "r.obj"))
    rc, out, csv = run_surface_curvature(path, "-scheme", scheme)
    if rc != 0:
        raise SystemExit(out)
    mask = (~mesh.boundary_points() if interior
            else np.ones(len(mesh.points), bool))
    e = (csv["totalCurvature"] - exact["total"])[mask]
    return np.sqrt(np.mean(e ** 2))


def thesis(workdir):
    """Print the thesis reproduction tables."""
    p6 = ref.THESIS_PRECISION
    print("### Tables 2.1 / 2.2: uv star N_t = 6, r = 0.1, H at (1, 1)\n")
    print("| Scheme | thesis 2.1 | thesis 2.2 | ours, exact points "
          "| ours, 6-digit points | digits vs 2.1 | digits vs 2.2 |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    star = surfaces.uv_star(6, 0.1)
    for scheme in ("barycentric", "voronoi", "correctedVoronoi"):
        h = centre_value(workdir, star, scheme)
        h6 = centre_value(workdir, star, scheme, p6)
        t1, t2 = ref.TABLE_2_1[scheme], ref.TABLE_2_2[scheme]
        print(f"| {scheme} | {t1:.12f} | {t2:.12f} | {h:.12f} | {h6:.12f} "
              f"| {ref.digits_agreeing(h6, t1)} "
              f"| {ref.digits_agreeing(h6, t2)} |")
    print(f"\nExact H = 1/(8 sqrt 2) = {ref.H_UV:.12f}.\n")

    print("### Table 2.6: uv star, voronoi, H at (1, 1)\n")
    print("| N_t | r | thesis | ours, exact points | ours, 6-digit points "
          "| digits (6-digit) |")
    print("|---:|---:|---:|---:|---:|---:|")
    for (n, r), t in ref.TABLE_2_6.items():
        mesh = surfaces.uv_star(n, r)
        h = centre_value(workdir, mesh, "voronoi")
        h6 = centre_value(workdir, mesh, "voronoi", p6)
        print(f"| {n} | {r:g} | {t:.12f} | {h:.12f} | {h6:.12f} "
              f"| {ref.digits_agreeing(h6, t)} |")

    print("\n### Tables 4.3 / 4.7: uv quad star, 6 quads, r = 1, R = 1.2, "
          "6-digit points\n")
    print("| Triangulation | Scheme | H | K | thesis H | thesis K |")
    print("|---|---|---:|---:|---:|---:|")
    qstar = surfaces.uv_quad_star(6, 1.0, 1.2)
    for key, mesh, th_h, th_k in (
            ("c (all diagonals through centre)", ref.split_star(qstar, True),
             ref.TABLE_4_3["c"]["H"], ref.TABLE_4_3["c"]["K"]),
            ("d (no diagonal through centre)", ref.split_star(qstar, False),
             ref.TABLE_4_3["d"]["H"], ref.TABLE_4_3["d"]["K"]),
            ("quads (two-triangulation average)", qstar, None,
             ref.TABLE_4_7["avg"])):
        for scheme in ("voronoi", "SGAC"):
            h = centre_value(workdir, mesh, scheme, p6)
            k = centre_value(workdir, mesh, scheme, p6, "K")
            th = f"{th_h:.12f}" if th_h is not None else "-"
            print(f"| {key} | {scheme} | {h:.12f} | {k:.12f} | {th} "
                  f"| {th_k:.12f} |")

    print("\n### Tables 4.1 / 4.6: quad star on the unit sphere, 3x3 grid "
          "spacing 0.1, SGAC\n")
    print("| Triangulation | H | H error | K | K error |")
    print("|---|---:|---:|---:|---:|")
    sq = surfaces.sphere_quad_star(4, 0.1, 0.1 * np.sqrt(2.0))
    for key, mesh in (("c (8 triangles at p)", ref.split_star(sq, True)),
                      ("d (4 triangles at p)", ref.split_star(sq, False)),
                      ("quads", sq)):
        h = centre_value(workdir, mesh, "SGAC")
        k = centre_value(workdir, mesh, "SGAC", quantity="K")
        print(f"| {key} | {h:.9f} | {abs(h - 1):.3%} | {k:.9f} "
              f"| {abs(k - 1):.3%} |")
    print("\nThesis: H error 0.280 % (c), 0.002 % (d); K 1.007598 (c), "
          "1.007061 (d), 1.007009 (average).\n")

    print("### Tables 5.1 / 5.2: total-curvature RMSE\n")
    print("| Case | thesis | barycentric | voronoi | correctedVoronoi "
          "| GAC | SGAC |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    rows = [("torus 36x36 quads (5.2)", ref.TABLE_5_2_RMSE,
             surfaces.torus_quads(36, 36), surfaces.torus_curvature, False),
            ("torus 36x36 triangles (5.2)", ref.TABLE_5_2_RMSE,
             surfaces.torus_triangles(36, 36), surfaces.torus_curvature,
             False)]
    for w, n in ((1, 21), (1, 41), (2, 21), (3, 11), (5, 21)):
        rows.append((f"saddle [-{w},{w}]^2 {n}x{n} (5.1)", ref.TABLE_5_1_RMSE,
                     surfaces.saddle(n, w), surfaces.saddle_curvature, True))
    for name, th, mesh, fn, interior in rows:
        exact = fn(mesh.points)
        vals = [rmse_total(workdir, mesh, exact, s, interior) for s in SCHEMES]
        print(f"| {name} | {th:g} | " + " | ".join(f"{v:.4g}" for v in vals)
              + " |")


def main():
    with tempfile.TemporaryDirectory() as workdir:
        if "--thesis" in sys.argv[1:]:
            thesis(workdir)
        else:
            accuracy(workdir)


if __name__ == "__main__":
    main()
