# SPDX-License-Identifier: GPL-3.0-or-later
"""Unstructured gmsh meshes (tests/meshes): sphere (546 points, R = 1) and
torus (2160 points, R = 2, r = 1), closed, outward normals.

Limits are the measured values times ~1.3-2.5 (stated per scheme).
"""

import os

import numpy as np
import pytest

import surfaces
from conftest import MESH_DIR, SCHEMES, flagged_counts

SPHERE = os.path.join(MESH_DIR, "sphere_unstructured.obj")
TORUS = os.path.join(MESH_DIR, "torus_unstructured.obj")

#: Sphere: max |H - 1|, max |K - 1| limits; measured
#: barycentric 0.526 / 0.533, voronoi 1.7e-4 / 7.2e-3,
#: correctedVoronoi 0.120 / 0.125, GAC and SGAC 0.0134 / 0.0181.
#: (voronoi's signed cotangent area is exact-ish for points on a sphere,
#: the obtuse-triangle corrections move away from it.)
SPHERE_LIMITS = {"barycentric": (0.7, 0.7), "voronoi": (5e-4, 1.5e-2),
                 "correctedVoronoi": (0.16, 0.16), "GAC": (0.02, 0.03),
                 "SGAC": (0.02, 0.03)}

#: Torus: total-curvature RMSE and RMSE of H limits; measured
#: barycentric 0.1276 / 0.0309, voronoi 0.0663 / 0.0116,
#: correctedVoronoi 0.0662 / 0.0117, GAC 0.0663 / 0.0116, SGAC 0.0663 / 0.0116.
TORUS_LIMITS = {"barycentric": (0.17, 0.04), "voronoi": (0.09, 0.016),
                "correctedVoronoi": (0.09, 0.016), "GAC": (0.09, 0.016),
                "SGAC": (0.09, 0.016)}


def test_mesh_files_present():
    """The committed meshes exist with the documented point counts."""
    assert len(surfaces.read_obj(SPHERE).points) == 546
    assert len(surfaces.read_obj(TORUS).points) == 2160


@pytest.mark.parametrize("scheme", SCHEMES)
def test_unstructured_sphere(surface_curvature, scheme):
    """Sphere: H > 0 everywhere, |H - 1| and |K - 1| within SPHERE_LIMITS."""
    rc, out, csv = surface_curvature(SPHERE, "-scheme", scheme)
    assert rc == 0, out
    assert len(csv["H"]) == 546
    h_lim, k_lim = SPHERE_LIMITS[scheme]
    assert np.all(csv["H"] > 0)
    assert np.max(np.abs(csv["H"] - 1)) < h_lim
    assert np.max(np.abs(csv["K"] - 1)) < k_lim
    flags = flagged_counts(out)
    assert flags["boundary"] == 0 and flags["nonManifold"] == 0


@pytest.mark.parametrize("scheme", SCHEMES)
def test_unstructured_torus(surface_curvature, scheme):
    """Torus: RMSE of total curvature and of H within TORUS_LIMITS, and the
    outer half (rho > R) has H > 0 as the analytic H does."""
    rc, out, csv = surface_curvature(TORUS, "-scheme", scheme)
    assert rc == 0, out
    points = np.column_stack([csv["x"], csv["y"], csv["z"]])
    exact = surfaces.torus_curvature(points)
    t_lim, h_lim = TORUS_LIMITS[scheme]
    assert np.sqrt(np.mean((csv["totalCurvature"] - exact["total"]) ** 2)) \
        < t_lim
    assert np.sqrt(np.mean((csv["H"] - exact["H"]) ** 2)) < h_lim
    outer = np.hypot(points[:, 0], points[:, 1]) > 2.0
    assert np.all(csv["H"][outer] > 0)
