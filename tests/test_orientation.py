# SPDX-License-Identifier: GPL-3.0-or-later
"""Faces whose orientation disagrees with their neighbours': the flag misoriented and surfaceCurvature -orient.

The flipped-triangle file is the unit icosphere of level 2 (320
triangles, outward normals) with one triangle written in the reverse
order; the unflipped file is the reference.  A flipped triangle's three
edges are each run along in the same direction by its two faces: its 3
points are misoriented (always excluded), not feature (which they were
before: the normals differ by about 180 degrees there).  -orient, as
OpenFOAM's surfaceOrient, orients each connected part from its first face
and turns a closed part outward; the oriented file gives the reference's
numbers (to 1e-12 relative: the flipped-back face starts at another
point, which changes only the order of round-off).
"""

import numpy as np
import pytest

import surfaces
from conftest import constraint_value, flagged_counts, write_obj

#: Bit of misoriented in curvatureFlags (after feature, 1 << 11)
MISORIENTED = 1 << 12

#: The face written reversed (any interior face would do)
FLIPPED = 17


def with_flipped(mesh, faces):
    flipped = [list(f) for f in mesh.faces]
    for facei in faces:
        flipped[facei] = flipped[facei][::-1]
    return surfaces.Mesh(mesh.points, flipped)


def run_ok(surface_curvature, path, *options):
    rc, out, csv = surface_curvature(path, *options)
    assert rc == 0, out
    return out, csv


@pytest.fixture(scope="module")
def sphere():
    return surfaces.icosphere(2)


def test_flipped_triangle_is_misoriented(surface_curvature, tmp_dir, sphere):
    """The flipped triangle's 3 points are misoriented and nothing else is
    flagged (no feature); they stay out, with the warning; the points away
    from the triangle keep the reference's values exactly (their rings do
    not contain it)."""
    path = write_obj(with_flipped(sphere, [FLIPPED]), tmp_dir / "flip.obj")
    out, csv = run_ok(surface_curvature, path)
    flags = flagged_counts(out)
    assert flags["misoriented"] == 3
    assert flags["feature"] == 0
    assert sum(flags.values()) == 3
    assert "misoriented 3" in out and "excluded" in out
    assert "a flipped face) have no one normal; a surface file's faces " \
        "are oriented by surfaceCurvature -orient" in " ".join(out.split())
    bits = csv["flags"].astype(int)
    assert set(np.flatnonzero(bits & MISORIENTED)) == set(
        sphere.faces[FLIPPED])
    assert "Included: 159 points" in out

    _, reference = run_ok(surface_curvature,
                          write_obj(sphere, tmp_dir / "sphere.obj"))
    touching = {p for f in sphere.faces if set(f) & set(sphere.faces[FLIPPED])
                for p in f}
    away = np.array([i not in touching for i in range(len(sphere.points))])
    assert away.sum() > 140
    for q in ("H", "K", "totalCurvature"):
        np.testing.assert_array_equal(csv[q][away], reference[q][away])


@pytest.mark.parametrize("how, faces, flipped", [
    ("one flipped triangle", [FLIPPED], 1),
    ("every face reversed (normals inward)", "all", 320),
])
def test_orient_closed_surface(surface_curvature, tmp_dir, sphere, how,
                               faces, flipped):
    """-orient flips what disagrees and turns the closed sphere outward:
    the reference's values (H = +1 to the discretisation), no flag; the
    inward file without -orient is consistent (no flag) and has H < 0."""
    faces = range(len(sphere.faces)) if faces == "all" else faces
    path = write_obj(with_flipped(sphere, faces), tmp_dir / "f.obj")
    out, csv = run_ok(surface_curvature, path, "-orient")
    assert (f"Oriented: {flipped} of 320 faces flipped (1 connected parts, "
            "1 closed, turned outward)") in out, out
    assert sum(flagged_counts(out).values()) == 0
    ref_out, reference = run_ok(surface_curvature,
                                write_obj(sphere, tmp_dir / "sphere.obj"))
    for q in ("H", "K", "k1", "k2", "totalCurvature"):
        np.testing.assert_allclose(csv[q], reference[q], rtol=1e-12,
                                   atol=1e-12)
    assert constraint_value(out) == pytest.approx(constraint_value(ref_out),
                                                  rel=1e-12)
    if flipped == 320:
        out, csv = run_ok(surface_curvature, path)
        assert sum(flagged_counts(out).values()) == 0
        assert np.all(csv["H"] < -0.9)


def test_orient_open_surface(surface_curvature, tmp_dir):
    """An open saddle (8 x 8 squares split, upward normals) with one
    interior triangle flipped: its 3 points misoriented; -orient keeps the
    orientation of the file's first face (upward) and gives the
    unflipped saddle's values; with the first face flipped instead,
    -orient flips every other face (the saddle's normals then point down:
    H changes sign, K does not)."""
    saddle = surfaces.saddle(8)
    n = len(saddle.faces)
    middle = n // 2 + 3
    out, _ = run_ok(surface_curvature,
                    write_obj(with_flipped(saddle, [middle]),
                              tmp_dir / "s1.obj"))
    assert flagged_counts(out)["misoriented"] == 3
    _, reference = run_ok(surface_curvature,
                          write_obj(saddle, tmp_dir / "saddle.obj"))
    out, csv = run_ok(surface_curvature, tmp_dir / "s1.obj", "-orient")
    assert f"Oriented: 1 of {n} faces flipped (1 connected parts, 0 closed" \
        in out
    assert flagged_counts(out)["misoriented"] == 0
    for q in ("H", "K", "totalCurvature"):
        np.testing.assert_allclose(csv[q], reference[q], rtol=1e-12,
                                   atol=1e-12)

    out, csv = run_ok(surface_curvature,
                      write_obj(with_flipped(saddle, [0]), tmp_dir / "s0.obj"),
                      "-orient")
    assert f"Oriented: {n - 1} of {n} faces flipped" in out
    np.testing.assert_allclose(csv["H"], -reference["H"], rtol=1e-12,
                               atol=1e-12)
    np.testing.assert_allclose(csv["K"], reference["K"], rtol=1e-12,
                               atol=1e-12)
