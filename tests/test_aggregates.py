# SPDX-License-Identifier: GPL-3.0-or-later
"""The aggregates (curvatureAggregate) against the continuous functionals
of the analytic total curvature kappa = k1^2 + k2^2, under refinement.

The mesh-independent aggregates converge to
- mean:      (1/A int kappa^p dA)^(1/p)           (p = 3)
- pointMean: the same, over points weighted by their vertex areas
- integral:  int kappa dA
- KS:        1/rho ln(1/A int exp(rho kappa) dA)   (rho = 10)
computed here by the periodic trapezoidal rule in the torus's tube angle
(spectrally accurate: 20000 samples give 1e-15).  The thesis's aggregates
faces and points keep the numbers they had (the issue's icosphere values)
and scale with the mesh.

Tolerances and orders (measured values in parentheses).  On the unit
icosphere (points on the sphere, kappa = 2) the error falls at least 3.0
times per level, i.e. order >= 1.6 in the edge length (5.0 to 7.4 for the
means and KS, 3.95 to 3.99 for the integral, whose error is the
polyhedron's area deficit), and at level 5 is below 1e-5 relative for the
means and KS (4.3e-7) and 1e-3 for the integral (3.0e-4).  On the
structured tori (quads 18 to 144 per side, the same split into triangles
18 to 72) with correctedVoronoi, which converges there at second order
(test_convergence.py), the errors fall at least 2.5 times per halving of
the edge (2.7 to 4.0) and are below 4e-3 relative at the finest (quads at
144: 2.7e-5 pointMean, 8.7e-5 mean, 2.1e-4 integral, 8.6e-4 KS; KS at 72
triangles 3.2e-3: its exp(10 kappa) weights, of face values that average
the nodal peak, converge last).  The scheme is named because the literal
SGAC and GAC parts do not converge on these right-ish triangles: the L^3
mean drifts from 1.2229 to 1.1984 over 36 to 144 (the exact 1.2079), a
property of the thesis's parts, not of the aggregate.  On the committed
unstructured gmsh meshes (one size each, default scheme SGAC) they are
within 1 % of the continuous value (0.03 % to 0.18 %; the integral on the
546-point sphere 0.52 %, its area deficit), although the nodal total
curvature of the unstructured torus has an RMS error of 0.066: its errors
cancel in the means.
"""

import math
import os
import re

import numpy as np
import pytest

import surfaces
from conftest import MESH_DIR, constraint_value

R, r = 2.0, 1.0
P = 3.0
RHO = 10.0

#: Per aggregate: the surfaceCurvature options
OPTIONS = {
    "mean": ["-aggregate", "mean", "-p", "3"],
    "pointMean": ["-aggregate", "pointMean", "-p", "3"],
    "integral": ["-aggregate", "integral"],
    "KS": ["-aggregate", "KS", "-rho", str(RHO)],
}


def torus_exact():
    """The continuous functionals of the torus R = 2, r = 1: kappa =
    1/r^2 + cos^2 v/(R + r cos v)^2, dA = r (R + r cos v) du dv."""
    v = np.linspace(0, 2 * np.pi, 20000, endpoint=False)
    kappa = 1 / r**2 + np.cos(v)**2 / (R + r * np.cos(v))**2
    weight = r * (R + r * np.cos(v)) * (2 * np.pi) * (2 * np.pi / len(v))
    area = weight.sum()
    mean = (np.sum(weight * kappa**P) / area)**(1 / P)
    return {"mean": mean, "pointMean": mean,
            "integral": np.sum(weight * kappa),
            "KS": math.log(np.sum(weight * np.exp(RHO * kappa)) / area) / RHO}


#: The unit sphere: kappa = 2 everywhere, area 4 pi
SPHERE_EXACT = {"mean": 2.0, "pointMean": 2.0, "integral": 8 * math.pi,
                "KS": 2.0}


def value(surface_curvature, tmp_path, mesh, options):
    path = os.path.join(str(tmp_path), "surface.obj")
    mesh.write_obj(path, precision=17)
    return file_value(surface_curvature, path, options)


def file_value(surface_curvature, path, options):
    code, out, _ = surface_curvature(path, *options, csv=False)
    assert code == 0, out
    return constraint_value(out)


@pytest.mark.parametrize("aggregate", sorted(OPTIONS))
def test_icosphere_levels_converge(surface_curvature, tmp_path, aggregate):
    """Levels 2 to 5: the error falls at least 3 times per level and is
    small at level 5 (1e-5 relative; the integral 1e-3)."""
    exact = SPHERE_EXACT[aggregate]
    errors = [abs(value(surface_curvature, tmp_path, surfaces.icosphere(l),
                        OPTIONS[aggregate]) - exact) / exact
              for l in (2, 3, 4, 5)]
    assert all(a >= 3.0 * b for a, b in zip(errors, errors[1:])), errors
    assert errors[-1] <= (1e-3 if aggregate == "integral" else 1e-5), errors


@pytest.mark.parametrize("aggregate", sorted(OPTIONS))
@pytest.mark.parametrize("kind", ["quads", "triangles"])
def test_structured_torus_converges(surface_curvature, tmp_path, kind,
                                    aggregate):
    """18, 36, 72, 144 per side (correctedVoronoi; triangles up to 72, to
    keep the run short): the error falls at least 2.5 times per halving of
    the edge (second order), and is below 4e-3 relative at the finest."""
    exact = torus_exact()[aggregate]
    make = surfaces.torus_quads if kind == "quads" else \
        surfaces.torus_triangles
    sizes = (18, 36, 72, 144) if kind == "quads" else (18, 36, 72)
    options = OPTIONS[aggregate] + ["-scheme", "correctedVoronoi"]
    errors = [abs(value(surface_curvature, tmp_path, make(n, n), options)
                  - exact) / exact for n in sizes]
    assert all(a >= 2.5 * b for a, b in zip(errors, errors[1:])), errors
    assert errors[-1] <= 4e-3, errors


@pytest.mark.parametrize("aggregate", sorted(OPTIONS))
@pytest.mark.parametrize("mesh", ["torus", "sphere"])
def test_unstructured_meshes(surface_curvature, mesh, aggregate):
    """The gmsh meshes of tests/meshes (scheme SGAC, the thesis's, which
    these limits were set with; the aggregates are under test here):
    within 1 % of the continuous value."""
    exact = (torus_exact() if mesh == "torus" else SPHERE_EXACT)[aggregate]
    path = os.path.join(MESH_DIR, f"{mesh}_unstructured.obj")
    got = file_value(surface_curvature, path,
                     OPTIONS[aggregate] + ["-scheme", "SGAC"])
    assert got == pytest.approx(exact, rel=1e-2)


@pytest.mark.parametrize("aggregate", sorted(OPTIONS))
def test_mesh_independent_within_one_percent(surface_curvature, tmp_path,
                                              aggregate):
    """A resolved shape's constraint stays within 1 % across three
    refinements: the torus at 36, 72, 144 per side (correctedVoronoi;
    measured spread 0.04 % pointMean, 0.12 % mean, 0.32 % integral), KS
    (rho = 10, sharper weights) at 72, 144, 288 (0.32 %).  The thesis's faces
    aggregate changes by a factor 4^(2/3) = 2.52 per refinement on the same
    meshes (to 2 %)."""
    sizes = (72, 144, 288) if aggregate == "KS" else (36, 72, 144)
    options = OPTIONS[aggregate] + ["-scheme", "correctedVoronoi"]
    values = [value(surface_curvature, tmp_path, surfaces.torus_quads(n, n),
                    options) for n in sizes]
    assert max(values) <= 1.01 * min(values), values
    thesis = [value(surface_curvature, tmp_path, surfaces.torus_quads(n, n),
                    ["-aggregate", "faces", "-scheme", "correctedVoronoi"])
              for n in sizes]
    for a, b in zip(thesis, thesis[1:]):
        assert a / b == pytest.approx(4 ** (2 / 3), rel=0.02)


@pytest.mark.parametrize("aggregate,expected,decimals", [
    ("faces", (0.04307, 0.01709, 0.00678), 5),
    ("points", (10.90, 17.25, 27.37), 2),
])
def test_thesis_aggregates_keep_their_numbers(surface_curvature, tmp_path,
                                              aggregate, expected, decimals):
    """faces and points, selected by name, give the issue's icosphere
    numbers at levels 2, 3, 4 to the digits the issue states (the
    library's previous build gives the same 17 digits)."""
    for level, e in zip((2, 3, 4), expected):
        got = value(surface_curvature, tmp_path, surfaces.icosphere(level),
                    ["-aggregate", aggregate])
        assert got == pytest.approx(e, abs=0.5 * 10.0**-decimals), (level,
                                                                  got)


def test_default_is_the_mean(surface_curvature, tmp_path):
    """Without an aggregate entry the constraint is the area-weighted L^3
    mean over faces."""
    mesh = surfaces.torus_quads(12, 8)
    assert value(surface_curvature, tmp_path, mesh, []) == value(
        surface_curvature, tmp_path, mesh, OPTIONS["mean"])


@pytest.mark.parametrize("options,message", [
    (["-aggregate", "maximum"], "Unknown aggregate"),
    (["-aggregate", "KS"], "The KS aggregate needs rho"),
    (["-aggregate", "KS"], "no rho given"),
    (["-aggregate", "KS", "-rho", "-2"], "rho = -2"),
    (["-aggregate", "mean", "-p", "0"], "must be a finite number > 0"),
    (["-rho", "2"], "rho is the sharpness of the aggregate KS, not of mean"),
    (["-aggregate", "faces", "-rho", "2"], "not of faces"),
])
def test_bad_aggregate_entries(surface_curvature, tmp_path, options,
                               message):
    """An unknown aggregate lists the valid ones; KS without rho (which
    read as rho = 0), p <= 0 and rho with another aggregate (ignored
    before) are FatalIOErrors."""
    path = os.path.join(str(tmp_path), "surface.obj")
    surfaces.icosphere(1).write_obj(path)
    code, out, _ = surface_curvature(path, *options, csv=False)
    assert code != 0 and message in out, out
    if options[1] == "maximum":
        for name in ("mean", "pointMean", "integral", "KS", "faces",
                     "points"):
            assert name in out


def test_summary_of_a_tiny_sphere(surface_curvature, tmp_path):
    """A sphere of radius 2e-9 m (K = 2.5e17): the summary's min and max
    of each quantity are the csv's (to the 6 digits it prints; the min
    started from OpenFOAM's GREAT, 1e15, and printed that), and the
    constraint value the total curvature's 2/R^2."""
    R = 2e-9
    path = os.path.join(str(tmp_path), "tiny.obj")
    surfaces.icosphere(3, R).write_obj(path, precision=17)
    code, out, csv = surface_curvature(path)
    assert code == 0, out
    for name in ("H", "K", "k1", "k2", "totalCurvature"):
        row = re.search(rf"^\s*{name}\s+(\S+)\s+(\S+)\s+(\S+)\s*$", out,
                        re.MULTILINE)
        assert row, (name, out)
        assert float(row.group(1)) == pytest.approx(csv[name].min(),
                                                    rel=1e-5), name
        assert float(row.group(2)) == pytest.approx(csv[name].max(),
                                                    rel=1e-5), name
    assert constraint_value(out) == pytest.approx(2 / R**2, rel=1e-2)
