# SPDX-License-Identifier: GPL-3.0-or-later
"""One-sided estimates at the boundary points of open surfaces: a
boundary point takes the mean H and K of the interior points of
its faces (src/curvature/kernels/boundaryEstimate), which converges at first order
in the edge length; the points enter the constraint by default and
-excludeBoundary keeps them out.

Surface: the saddle z = (x^2 - y^2)/2 on [-1, 1]^2, triangles, n = 10, 20,
40, 80 per side (analytic H, K in tests/surfaces).  Measured, largest error
over the boundary points (H; K): correctedVoronoi 0.071, 0.033, 0.016,
0.0076; 0.13, 0.059, 0.028, 0.013 (first order; the interior error is
0.0047 to 6.9e-5, second order); SGAC 0.072 to 0.014 (H) and 0.13 to 0.020
(K), its interior error stalling near 0.005 on these right-angled
triangles (see the accuracy table of doc/accuracy.md).  Required: correctedVoronoi
and voronoi fall by at least 1.8 per halving of the edge; SGAC below 0.025
on the finest mesh (|H|, |K| <= 1 there).  The corners of the grid have no
interior point in their faces: the second pass gives them their
neighbours' estimates (without it K there grew as 1/h^2, 1934 at n = 80).
"""

import os

import numpy as np
import pytest

import surfaces
from conftest import constraint_value


def boundary_errors(surface_curvature, tmp_path, n, scheme):
    mesh = surfaces.saddle(n)
    path = os.path.join(str(tmp_path), f"saddle{n}.obj")
    mesh.write_obj(path)
    code, out, csv = surface_curvature(path, "-scheme", scheme)
    assert code == 0, out
    exact = surfaces.saddle_curvature(mesh.points)
    rim = mesh.boundary_points()
    return (np.abs(csv["H"] - exact["H"])[rim].max(),
            np.abs(csv["K"] - exact["K"])[rim].max())


@pytest.mark.parametrize("scheme", ["SGAC", "correctedVoronoi", "voronoi"])
def test_boundary_estimate_converges(surface_curvature, tmp_path, scheme):
    errors = np.array([boundary_errors(surface_curvature, tmp_path, n,
                                       scheme) for n in (10, 20, 40, 80)])
    if scheme == "SGAC":
        assert np.all(errors[-1] < 0.025), errors
    else:
        ratios = errors[:-1] / errors[1:]
        assert np.all(ratios >= 1.8), (errors, ratios)


def test_boundary_points_enter_by_default(surface_curvature, tmp_path):
    """By default the boundary points are included (the flag 'boundary'
    stays); -excludeBoundary changes the count by exactly their number."""
    mesh = surfaces.saddle(10)
    path = os.path.join(str(tmp_path), "saddle.obj")
    mesh.write_obj(path)
    import re
    counts = []
    for options in ([], ["-excludeBoundary"]):
        code, out, _ = surface_curvature(path, *options)
        assert code == 0, out
        counts.append(int(re.search(r"Included: (\d+) points", out).group(1)))
    assert counts[0] - counts[1] == mesh.boundary_points().sum()


def test_boundary_next_to_a_crease(surface_curvature, tmp_path):
    """An open square duct (flat walls, four 90-degree creases that reach
    the open ends; tutorials/bendCurvature's inlet and outlet): with
    -excludeFeatures every point off the creases has zero curvature, the
    boundary points next to a crease too.  The crease points are not
    sources of the one-sided estimate: their values are the crease's
    (about the turning angle over the edge length), and the boundary
    point next to a corner took a quarter of it (measured before the fix:
    H = -1.41 here, -21.2 with total curvature 1800 on the bend's walls).
    Flat: zero to round-off (1e-9 of n)."""
    n = 8
    mesh = surfaces.square_duct(n, 16)
    path = os.path.join(str(tmp_path), "duct.obj")
    mesh.write_obj(path)
    code, out, csv = surface_curvature(path, "-excludeFeatures")
    assert code == 0, out
    x, y = mesh.points[:, 0], mesh.points[:, 1]
    on_crease = (np.isclose(x, 0) | np.isclose(x, 1)) & \
        (np.isclose(y, 0) | np.isclose(y, 1))
    flat = ~on_crease
    rim = mesh.boundary_points()
    assert (rim & flat).sum() == 2 * 4 * (n - 1)
    for name in ("H", "K", "totalCurvature"):
        assert np.abs(csv[name][flat]).max() < 1e-9 * n, \
            (name, np.abs(csv[name][flat & rim]).max())
    assert abs(constraint_value(out)) < 1e-9 * n**2, out
