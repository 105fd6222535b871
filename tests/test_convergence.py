# SPDX-License-Identifier: GPL-3.0-or-later
"""Convergence on the structured quad torus (R = 2, r = 1).

The total-curvature RMSE over all points at 18, 36, 72 and 144 points per
side; the measured order between successive meshes is log2(e_n / e_2n).
"""

import numpy as np
import pytest

import surfaces
from conftest import SCHEMES, write_obj

SIZES = (18, 36, 72, 144)

#: Measured orders (18->36, 36->72, 72->144):
#:   barycentric 1.977 1.994 1.999      voronoi 1.999 1.999 2.000
#:   correctedVoronoi 1.982 1.997 2.000
#:   GAC 0.950 1.201 0.805              SGAC 0.930 1.166 0.495
#: GAC/SGAC as the thesis defines them split the torus's right-ish
#: triangles by a nearly-right-angle rule that does not converge (see
#: tests/README.md); their RMSE only has to decrease.
SECOND_ORDER = ("barycentric", "voronoi", "correctedVoronoi")


@pytest.fixture(scope="module")
def torus_rmse(surface_curvature, session_dir):
    """Dict scheme -> list of RMSE over SIZES (computed once)."""
    result = {}
    for n in SIZES:
        mesh = surfaces.torus_quads(n, n)
        path = write_obj(mesh, session_dir / f"torus_quads_{n}.obj")
        exact = surfaces.torus_curvature(mesh.points)["total"]
        for scheme in SCHEMES:
            rc, out, csv = surface_curvature(path, "-scheme", scheme)
            assert rc == 0, out
            assert f"{n * n} quadrilaterals" in out, out
            err = np.sqrt(np.mean((csv["totalCurvature"] - exact) ** 2))
            result.setdefault(scheme, []).append(err)
    return result


def orders(errors):
    """log2 of successive error ratios."""
    e = np.asarray(errors)
    return np.log2(e[:-1] / e[1:])


def test_corrected_voronoi_second_order(torus_rmse):
    """correctedVoronoi: every measured order >= 1.9 (the issue's bound;
    measured 1.982, 1.997, 2.000)."""
    assert np.all(orders(torus_rmse["correctedVoronoi"]) >= 1.9), \
        torus_rmse["correctedVoronoi"]


@pytest.mark.parametrize("scheme", SECOND_ORDER)
def test_second_order_schemes(torus_rmse, scheme):
    """barycentric/voronoi/correctedVoronoi: orders >= 1.9 (measured >= 1.977)."""
    assert np.all(orders(torus_rmse[scheme]) >= 1.9), torus_rmse[scheme]


@pytest.mark.parametrize("scheme", ["GAC", "SGAC"])
def test_gac_decreases(torus_rmse, scheme):
    """GAC/SGAC: RMSE decreases with refinement (orders > 0.3, measured
    >= 0.495) but is below first order at 144: pins the known limitation."""
    o = orders(torus_rmse[scheme])
    assert np.all(o > 0.3), torus_rmse[scheme]
    assert o[-1] < 1.5, torus_rmse[scheme]
