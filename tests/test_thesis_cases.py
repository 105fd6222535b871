# SPDX-License-Identifier: GPL-3.0-or-later
"""The thesis's test cases through surfaceCurvature.

Pinned values ("ours") were measured with this build and are compared with a
relative tolerance of 1e-9: the computation is deterministic, so anything
larger than round-off is a change of the kernels.  Thesis values are compared
to the digits they reproduce (see tests/README.md, which also gives the
command printing each number).
"""

import numpy as np
import pytest

import surfaces
from conftest import SCHEMES, write_obj, constraint_value, flagged_counts
import thesis_reference as ref

PIN = 1e-9          # relative tolerance of pinned values (round-off only)
VORONOI_FAMILY = ("voronoi", "correctedVoronoi", "GAC", "SGAC")


def centre(run, mesh, path, scheme, precision=17, *options):
    """(H, K, output) of point 0 of `mesh` written to `path`."""
    write_obj(mesh, path, precision)
    rc, out, csv = run(path, "-scheme", scheme, *options)
    assert rc == 0, out
    return csv["H"][0], csv["K"][0], out


def rmse(a, b):
    """Root mean square of a - b."""
    return float(np.sqrt(np.mean((np.asarray(a) - np.asarray(b)) ** 2)))


# ---------------------------------------------------------------------------
# uv star, Tables 2.1, 2.2 (eqs. 2.42-2.43)
# ---------------------------------------------------------------------------

#: Our H at the centre of the N_t = 6, r = 0.1 star, exact coordinates.
#: No triangle of the star is obtuse, so the four Voronoi-type schemes agree.
UV_STAR_OURS = {"barycentric": 0.0882296850589992,
                "voronoi": 0.0881926601593607}


@pytest.mark.parametrize("scheme", SCHEMES)
def test_uv_star_exact_coordinates(surface_curvature, tmp_dir, scheme):
    """Nt = 6, r = 0.1, exact points: pinned (rel 1e-9), near 1/(8 sqrt 2).

    Our value differs from Table 2.2 in the 4th digit (barycentric
    0.0882297 vs 0.0882727); the thesis's points were rounded (next test).
    Against the exact H the error is 0.18 % (barycentric) and 0.22 %
    (Voronoi) where the thesis has 0.131 % and 0.173 %; we require < 0.25 %.
    K must be within 0.1 % of -1/16 and negative (a saddle-like point).
    """
    H, K, _ = centre(surface_curvature, surfaces.uv_star(6, 0.1),
                     tmp_dir / "star.obj", scheme)
    key = "barycentric" if scheme == "barycentric" else "voronoi"
    assert H == pytest.approx(UV_STAR_OURS[key], rel=PIN)
    assert abs(H - ref.H_UV) / ref.H_UV < 2.5e-3
    assert K < 0 and abs(K - ref.K_UV) / abs(ref.K_UV) < 1e-3


@pytest.mark.parametrize("scheme", ["barycentric", "voronoi",
                                    "correctedVoronoi"])
def test_uv_star_tables_2_1_2_2(surface_curvature, tmp_dir, scheme):
    """Tables 2.1/2.2 reproduced with points rounded to 6 significant digits.

    Writing the star with '%.6g' (as a C++ stream does by default) gives the
    thesis's numbers: Voronoi H = 0.088235571259 vs Table 2.1's
    0.088235571286 (9 digits) and Table 2.2's 0.088235588150 (6 digits; the
    thesis's 2nd approach appears to take |Laplacian| / 2, we project on the
    vertex normal as eq. 2.38 says); barycentric 0.088272715626 vs Table
    2.2's 0.088272728665 (6 digits).  Tolerance: rel 5e-7 to Table 2.2, and
    rel 1e-9 to Table 2.1 for the Voronoi schemes.
    """
    H, _, _ = centre(surface_curvature, surfaces.uv_star(6, 0.1),
                     tmp_dir / "star6.obj", scheme, ref.THESIS_PRECISION)
    assert H == pytest.approx(ref.TABLE_2_2[scheme], rel=5e-7)
    if scheme != "barycentric":
        assert H == pytest.approx(ref.TABLE_2_1[scheme], rel=1e-9)


# ---------------------------------------------------------------------------
# uv star, Table 2.6
# ---------------------------------------------------------------------------

#: Our Voronoi H at the centre, (N_t, r) -> (exact points, 6-digit points).
TABLE_2_6_OURS = {
    (5, 0.01): (0.069618205306, 0.072618989088),
    (5, 0.1): (0.067496057387, 0.067588826638),
    (5, 1.0): (0.038353731899, 0.038353737553),
    (6, 0.01): (0.088386388283, 0.086071331900),
    (6, 0.1): (0.088192660159, 0.088235571259),
    (6, 1.0): (0.071150281148, 0.071149856571),
    (8, 0.01): (0.109527608979, 0.109777805166),
    (8, 0.1): (0.109319090519, 0.109319931337),
    (8, 1.0): (0.090393283320, 0.090393687659),
    (10, 0.01): (0.120348049428, 0.125813996452),
    (10, 0.1): (0.120091037375, 0.120006693698),
    (10, 1.0): (0.097360367214, 0.097360479702),
    (12, 0.01): (0.126527176902, 0.122861732862),
    (12, 0.1): (0.126260698979, 0.126304136113),
    (12, 1.0): (0.102605154724, 0.102604715556),
}

#: (N_t, r) whose 6-digit value reproduces Table 2.6, with the relative
#: tolerance it meets (measured rel. difference x ~3).
TABLE_2_6_REPRODUCED = {(6, 0.1): 5e-7, (8, 0.01): 5e-9, (8, 0.1): 2e-7}


@pytest.mark.parametrize("n,r", sorted(TABLE_2_6_OURS))
def test_uv_star_table_2_6(surface_curvature, tmp_dir, n, r):
    """Table 2.6 (Voronoi): pin ours (rel 1e-9) both ways; thesis where it
    reproduces (6/0.1, 8/0.01, 8/0.1, tolerance in TABLE_2_6_REPRODUCED).

    The other entries differ from 1e-3 to 50 % and are recorded in
    tests/README.md: their sensitivity to the rounding of the points (r =
    0.01) and, at r = 1, to the projection on the normal vs |Laplacian|
    does not explain all of them (the thesis's 8/1, 10/1, 12/1 match neither).
    """
    mesh = surfaces.uv_star(n, r)
    exact, rounded = TABLE_2_6_OURS[(n, r)]
    H, _, _ = centre(surface_curvature, mesh, tmp_dir / "a.obj", "voronoi")
    assert H == pytest.approx(exact, rel=PIN)
    H6, _, _ = centre(surface_curvature, mesh, tmp_dir / "b.obj", "voronoi",
                      ref.THESIS_PRECISION)
    assert H6 == pytest.approx(rounded, rel=PIN)
    if (n, r) in TABLE_2_6_REPRODUCED:
        assert H6 == pytest.approx(ref.TABLE_2_6[(n, r)],
                                   rel=TABLE_2_6_REPRODUCED[(n, r)])


@pytest.mark.parametrize("r", [0.01, 0.1, 1.0])
def test_uv_star_four_triangles_is_flat(surface_curvature, tmp_dir, r):
    """Table 2.6, N_t = 4: the five points are coplanar, H = 0 (|H| < 1e-10)."""
    H, K, _ = centre(surface_curvature, surfaces.uv_star(4, r),
                     tmp_dir / "s4.obj", "voronoi")
    assert abs(H) < 1e-10 and abs(K) < 1e-8


# ---------------------------------------------------------------------------
# Sphere, H = K = 1
# ---------------------------------------------------------------------------

#: Icosphere level 3 (642 points), max |H - 1| and max |K - 1| per scheme.
#: Measured: barycentric 0.143 / 0.148, Voronoi family 3.2e-5 / 5.5e-3 (no
#: obtuse triangles, so all four agree).  Limits: measured x ~1.4-3.
ICOSPHERE_LIMITS = {"barycentric": (0.2, 0.2)}
ICOSPHERE_LIMITS.update({s: (1e-4, 1e-2) for s in VORONOI_FAMILY})


@pytest.mark.parametrize("scheme", SCHEMES)
def test_icosphere(surface_curvature, tmp_dir, scheme):
    """Icosphere level 3: H, K near 1 per ICOSPHERE_LIMITS, H > 0 (sign)."""
    write_obj(surfaces.icosphere(3), tmp_dir / "ico.obj")
    rc, out, csv = surface_curvature(tmp_dir / "ico.obj", "-scheme", scheme)
    assert rc == 0, out
    h_lim, k_lim = ICOSPHERE_LIMITS[scheme]
    assert np.all(csv["H"] > 0)
    assert np.max(np.abs(csv["H"] - 1)) < h_lim
    assert np.max(np.abs(csv["K"] - 1)) < k_lim
    assert flagged_counts(out)["boundary"] == 0


def test_icosphere_flip_normals(surface_curvature, tmp_dir):
    """-flipNormals: the fluid is inside, H = -1 (to 1e-4), K unchanged."""
    write_obj(surfaces.icosphere(3), tmp_dir / "ico.obj")
    rc, out, csv = surface_curvature(tmp_dir / "ico.obj", "-scheme",
                                     "voronoi", "-flipNormals")
    assert rc == 0, out
    assert np.max(np.abs(csv["H"] + 1)) < 1e-4
    assert np.max(np.abs(csv["K"] - 1)) < 1e-2


def test_icosphere_converges(surface_curvature, tmp_dir):
    """Voronoi on icospheres 2 -> 3 -> 4: H error falls by > 3x per level."""
    errors = []
    for level in (2, 3, 4):
        write_obj(surfaces.icosphere(level), tmp_dir / "i.obj")
        rc, out, csv = surface_curvature(tmp_dir / "i.obj", "-scheme",
                                         "voronoi")
        assert rc == 0, out
        errors.append(np.max(np.abs(csv["H"] - 1)))
    assert errors[0] > 3 * errors[1] > 9 * errors[2]


# ---------------------------------------------------------------------------
# Structured torus 36 x 36, R = 2, r = 1 (section 5.2, Table 5.2)
# ---------------------------------------------------------------------------

#: Total-curvature RMSE over all points, measured (quads; the split-quad
#: triangles agree to 4 digits because each torus quad is a planar
#: isosceles trapezoid, i.e. cyclic, where both diagonals give the same
#: cotangent Laplacian).  Thesis "proposed method": 0.02977 (not reproduced:
#: GAC/SGAC 0.034, correctedVoronoi 0.0062).
TORUS36_RMSE = {"barycentric": 0.011401, "voronoi": 0.0083176,
                "correctedVoronoi": 0.0062405, "GAC": 0.03425,
                "SGAC": 0.034858}


@pytest.mark.parametrize("kind", ["quads", "triangles"])
@pytest.mark.parametrize("scheme", SCHEMES)
def test_torus_36(surface_curvature, tmp_dir, scheme, kind):
    """Torus 36x36: total-curvature RMSE within 1 % of TORUS36_RMSE.

    1 % is far above round-off but catches any change of a partition.  The
    sign is checked on the outer equator, H = (1/r + 1/(R + r))/2 = 2/3
    (within 0.02; measured max |H error| 0.014, GAC/SGAC).
    """
    mesh = (surfaces.torus_quads(36, 36) if kind == "quads"
            else surfaces.torus_triangles(36, 36))
    write_obj(mesh, tmp_dir / "torus.obj")
    rc, out, csv = surface_curvature(tmp_dir / "torus.obj", "-scheme", scheme)
    assert rc == 0, out
    exact = surfaces.torus_curvature(mesh.points)
    assert rmse(csv["totalCurvature"], exact["total"]) == pytest.approx(
        TORUS36_RMSE[scheme], rel=1e-2)
    outer = np.hypot(mesh.points[:, 0], mesh.points[:, 1]) > 2.99
    assert np.all(np.abs(csv["H"][outer] - 2.0 / 3.0) < 0.02)
    if kind == "quads":
        assert f"{36 * 36} quadrilaterals" in out, out


# ---------------------------------------------------------------------------
# Saddle z = 0.5 x^2 - 0.5 y^2 (eq. 5.1) and catenoid (eq. 4.1)
# ---------------------------------------------------------------------------

#: Saddle on [-1, 1]^2, 21 x 21 points, split quads: interior RMSE of the
#: total curvature.  Thesis Table 5.1: 0.0726 on an unknown domain/mesh.
SADDLE_RMSE = {"barycentric": 0.0033871, "voronoi": 0.0058212,
               "correctedVoronoi": 0.0044136, "GAC": 0.013014,
               "SGAC": 0.013181}


@pytest.mark.parametrize("scheme", SCHEMES)
def test_saddle(surface_curvature, tmp_dir, scheme):
    """Saddle, interior points: RMSE within 1 % of SADDLE_RMSE, max |H
    error| < 0.006 (measured <= 0.0046), H sign as analytic where |H| > 0.02.
    """
    mesh = surfaces.saddle(21)
    write_obj(mesh, tmp_dir / "saddle.obj")
    rc, out, csv = surface_curvature(tmp_dir / "saddle.obj", "-scheme", scheme)
    assert rc == 0, out
    inner = ~mesh.boundary_points()
    exact = surfaces.saddle_curvature(mesh.points)
    assert rmse(csv["totalCurvature"][inner], exact["total"][inner]) == \
        pytest.approx(SADDLE_RMSE[scheme], rel=1e-2)
    assert np.max(np.abs(csv["H"] - exact["H"])[inner]) < 6e-3
    strong = inner & (np.abs(exact["H"]) > 0.02)
    assert np.all(np.sign(csv["H"][strong]) == np.sign(exact["H"][strong]))
    assert flagged_counts(out)["boundary"] == int((~inner).sum())


@pytest.mark.parametrize("triangulate", [False, True])
@pytest.mark.parametrize("scheme", SCHEMES)
def test_catenoid(surface_curvature, tmp_dir, scheme, triangulate):
    """Catenoid 36 x 21 (u in [-1, 1]), interior: |H| < 0.005 (measured max
    0.0034 for all schemes; H = 0 exactly), K < 0 and within 0.012 of
    -1/cosh^4 u (measured max error 0.011, SGAC).
    """
    mesh = surfaces.catenoid(21, 36, triangulate=triangulate)
    write_obj(mesh, tmp_dir / "cat.obj")
    rc, out, csv = surface_curvature(tmp_dir / "cat.obj", "-scheme", scheme)
    assert rc == 0, out
    inner = ~mesh.boundary_points()
    exact = surfaces.catenoid_curvature(mesh.points)
    assert np.max(np.abs(csv["H"][inner])) < 5e-3
    assert np.all(csv["K"][inner] < 0)
    assert np.max(np.abs(csv["K"] - exact["K"])[inner]) < 1.2e-2


# ---------------------------------------------------------------------------
# Quad stars (Tables 4.1, 4.3, 4.6, 4.7) and the two-triangulation average
# ---------------------------------------------------------------------------

def _tri_area(a, b, c):
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a))


def _cot(o, x, y):
    u, v = x - o, y - o
    return np.dot(u, v) / np.linalg.norm(np.cross(u, v))


def centre_star_quantities(mesh, scheme, c=0):
    """Python fan average at point c: (A_M, angle sum, Laplacian vector).

    Each polygon of n points enters as the average of its n fan
    triangulations (apex k: triangles (v_k, v_k+i, v_k+i+1)), weight 1/n;
    a quad's four fans are its two diagonal splits twice (eq. 4.2, 4.13,
    4.16).  A_M is the barycentric third (eq. 2.10) or the signed
    cotangent Voronoi part (eq. 2.41); the vector is sum cot(..)(p_j - p_c)
    (eq. 2.37, un-normalised).
    """
    P = mesh.points
    area = angle = 0.0
    lap = np.zeros(3)
    for face in mesh.faces:
        if c not in face:
            continue
        n = len(face)
        fans = [[face[k], face[(k + i) % n], face[(k + i + 1) % n]]
                for k in range(n) for i in range(1, n - 1)] if n > 3 \
            else [list(face)]
        w = 1.0 / n if n > 3 else 1.0
        for tri in fans:
            if c not in tri:
                continue
            k = tri.index(c)
            x, y = tri[(k + 1) % 3], tri[(k + 2) % 3]
            pc, px, py = P[c], P[x], P[y]
            cx, cy = _cot(px, pc, py), _cot(py, pc, px)
            if scheme == "barycentric":
                area += w * _tri_area(pc, px, py) / 3.0
            else:
                area += w * (np.dot(py - pc, py - pc) * cx
                             + np.dot(px - pc, px - pc) * cy) / 8.0
            u, v = px - pc, py - pc
            angle += w * np.arccos(np.dot(u, v) / np.linalg.norm(u)
                                   / np.linalg.norm(v))
            lap += w * (cx * (py - pc) + cy * (px - pc))
    return area, angle, lap


#: sphere_quad_star(4, 0.1, 0.12): non-planar quads, 4-fold symmetric, so
#: the centre's normal is +z in every triangulation.
@pytest.mark.parametrize("scheme", ["barycentric", "voronoi"])
def test_quad_is_average_of_two_triangulations(surface_curvature, tmp_dir,
                                               scheme):
    """K_quad = (K1 A1 + K2 A2)/(A1 + A2), same for H, A_i from Python.

    The angle sum, A_M and the Laplacian vector are linear in the triangles,
    so the quad star's values are the averages of the two triangulations'
    (all diagonals through the centre / none).  A1, A2 are computed here
    from the geometry (eq. 2.10 or 2.41); tolerance rel 1e-10 (round-off).
    H follows the same relation because the normal is +z by symmetry.  The
    Python fan average must also give K and H of all three directly.
    """
    star = surfaces.sphere_quad_star(4, 0.1, 0.12)
    meshes = [star, ref.split_star(star, True), ref.split_star(star, False)]
    values, areas = [], []
    for k, mesh in enumerate(meshes):
        H, K, out = centre(surface_curvature, mesh, tmp_dir / f"q{k}.obj",
                           scheme)
        if k == 0:
            assert "4 quadrilaterals" in out, out
        A, theta, lap = centre_star_quantities(mesh, scheme)
        assert K == pytest.approx((2 * np.pi - theta) / A, rel=1e-10)
        assert H == pytest.approx(-lap[2] / (4 * A), rel=1e-10)
        values.append((H, K))
        areas.append(A)
    (Hq, Kq), (H1, K1), (H2, K2) = values
    _, A1, A2 = areas
    assert Kq == pytest.approx((K1 * A1 + K2 * A2) / (A1 + A2), rel=1e-10)
    assert Hq == pytest.approx((H1 * A1 + H2 * A2) / (A1 + A2), rel=1e-10)
    assert abs(K1 - K2) > 1e-4    # the two triangulations do differ


def polygon_star(m_outer, n_sectors, lift, r_inner=0.1, r_outer=0.15,
                 twist=0.0):
    """Star of n_sectors polygons of m_outer + 3 points around point 0.

    Sector i: (centre, inner_i, m_outer points on the outer ring, inner_i+1),
    counter-clockwise seen from +z; `lift(x, y)` gives z.
    """
    pts = [[0.0, 0.0]]
    th = 2 * np.pi * np.arange(n_sectors) / n_sectors
    pts += [[r_inner * np.cos(t), r_inner * np.sin(t)] for t in th]
    faces = []
    for i in range(n_sectors):
        ids = [0, 1 + i]
        for j in range(m_outer):
            t = th[i] + 2 * np.pi * (j + 1) / ((m_outer + 1) * n_sectors)
            t += twist * (j + 1)
            ids.append(len(pts))
            pts.append([r_outer * np.cos(t), r_outer * np.sin(t)])
        ids.append(1 + (i + 1) % n_sectors)
        faces.append(ids)
    xy = np.array(pts)
    return surfaces.Mesh(np.column_stack([xy, lift(xy[:, 0], xy[:, 1])]),
                         faces)


def sphere_lift(x, y):
    return np.sqrt(1.0 - x * x - y * y)


def bumpy_lift(x, y):
    return 0.3 * x * x + 0.1 * x * y - 0.2 * y * y + 0.05 * x


@pytest.mark.parametrize("m_outer", [1, 2, 3], ids=["quad", "pentagon",
                                                      "hexagon"])
@pytest.mark.parametrize("scheme", ["barycentric", "voronoi"])
def test_polygon_fan_average(surface_curvature, tmp_dir, scheme, m_outer):
    """`-polygons fanAverage`: the average over all fan triangulations.

    K on an asymmetric height field (K needs no normal) and H on a 5-fold
    symmetric sphere star (normal +z), against the Python fan average
    centre_star_quantities; tolerance rel 1e-10 (round-off).  Quads are
    the same under the default `centroid` (tests/test_polygons.py).
    """
    fans = (17, "-polygons", "fanAverage")
    kinds = {1: "quadrilaterals", 2: "other polygons", 3: "other polygons"}
    bumpy = polygon_star(m_outer, 5, bumpy_lift, twist=0.05)
    _, K, out = centre(surface_curvature, bumpy, tmp_dir / "b.obj", scheme,
                       *fans)
    assert f"5 {kinds[m_outer]}" in out, out
    A, theta, _ = centre_star_quantities(bumpy, scheme)
    assert K == pytest.approx((2 * np.pi - theta) / A, rel=1e-10)

    sphere = polygon_star(m_outer, 5, sphere_lift)
    H, K, _ = centre(surface_curvature, sphere, tmp_dir / "s.obj", scheme,
                     *fans)
    A, theta, lap = centre_star_quantities(sphere, scheme)
    assert K == pytest.approx((2 * np.pi - theta) / A, rel=1e-10)
    assert H == pytest.approx(-lap[2] / (4 * A), rel=1e-10)
    assert H > 0


#: Our values at the centre of uv_quad_star(6, 1, 1.2), points rounded to
#: 6 digits: (H, K) for the all-through-centre split ("c"), the no-diagonal-
#: through-centre split ("d") and the quads themselves (eq. 4.13/4.16).
UV_QUAD_STAR_OURS = {
    "voronoi": {"c": (0.119137465233, -0.106394273470),
                "d": (0.071149856571, -0.058407593841),
                "quad": (0.093552230890, -0.080739265330)},
    "SGAC": {"c": (0.127377609483, -0.113779735973),
             "d": (0.071149856571, -0.058407593841),
             "quad": (0.096423791688, -0.083254156708)},
}


@pytest.mark.parametrize("scheme", ["voronoi", "SGAC"])
def test_uv_quad_star_tables_4_3_4_7(surface_curvature, tmp_dir, scheme):
    """uv quad star, 6 quads, r = 1, R = 1.2 (Tables 4.3, 4.7).

    Reproduced: the 4.3d K, |K| = 0.058407593841 (all 12 digits, the thesis
    prints |K|).  Not reproduced: 4.3d H (ours 0.0711499, thesis 0.0712992,
    the |Laplacian| vs normal projection difference at this large r), 4.3c
    (ours K = -0.1064, thesis 0.0977: the thesis's "similar to 4.3c" mesh is
    not all-diagonals-through-centre) and the average (0.0807 vs 0.0796).
    Ours pinned to rel 1e-9; the quad value must lie between c and d.
    """
    star = surfaces.uv_quad_star(6, 1.0, 1.2)
    got = {}
    for key, mesh in (("c", ref.split_star(star, True)),
                      ("d", ref.split_star(star, False)), ("quad", star)):
        H, K, out = centre(surface_curvature, mesh, tmp_dir / f"{key}.obj",
                           scheme, ref.THESIS_PRECISION)
        got[key] = (H, K)
        assert H == pytest.approx(UV_QUAD_STAR_OURS[scheme][key][0], rel=PIN)
        assert K == pytest.approx(UV_QUAD_STAR_OURS[scheme][key][1], rel=PIN)
    assert abs(got["d"][1]) == pytest.approx(ref.TABLE_4_3["d"]["K"],
                                             rel=1e-10)
    lo, hi = sorted([got["c"][1], got["d"][1]])
    assert lo < got["quad"][1] < hi


#: Our values at the pole of sphere_quad_star(4, 0.1, 0.1 sqrt 2) (a 3x3
#: grid projected on the unit sphere), SGAC: (H, K) for "c" (8 triangles at
#: the pole), "d" (4 triangles) and the quads.
SPHERE_QUAD_STAR_OURS = {"c": (0.982694394, 0.985161365),
                         "d": (1.000016873, 1.002527394),
                         "quad": (0.991280017, 0.993768573)}


def test_sphere_quad_star_tables_4_1_4_6(surface_curvature, tmp_dir):
    """Quad star on the unit sphere (Tables 4.1, 4.6), SGAC; pinned (1e-8).

    The thesis's star geometry is not given; ours is the 3x3 grid of
    spacing 0.1.  Qualitatively as in Table 4.1: the triangulation keeping
    4 triangles at p ("d") is the most accurate (H error 2e-5, thesis
    0.002 %), the 8-triangle one ("c") the least, and the quad average lies
    between them for H and K.  Table 4.6's average (1.007009) lies outside
    its own c/d values (1.007598, 1.007061), which eq. 4.16 cannot give.
    """
    star = surfaces.sphere_quad_star(4, 0.1, 0.1 * np.sqrt(2.0))
    got = {}
    for key, mesh in (("c", ref.split_star(star, True)),
                      ("d", ref.split_star(star, False)), ("quad", star)):
        H, K, _ = centre(surface_curvature, mesh, tmp_dir / f"{key}.obj",
                         "SGAC")
        got[key] = (H, K)
        assert H == pytest.approx(SPHERE_QUAD_STAR_OURS[key][0], rel=1e-8)
        assert K == pytest.approx(SPHERE_QUAD_STAR_OURS[key][1], rel=1e-8)
    assert abs(got["d"][0] - 1) < 1e-4 < abs(got["c"][0] - 1)
    for q in (0, 1):
        lo, hi = sorted([got["c"][q], got["d"][q]])
        assert lo < got["quad"][q] < hi


def test_constraint_value_is_reported(surface_curvature, tmp_dir):
    """The p-norm constraint value is printed, finite and > 0 (icosphere)."""
    write_obj(surfaces.icosphere(2), tmp_dir / "ico.obj")
    rc, out, _ = surface_curvature(tmp_dir / "ico.obj")
    assert rc == 0, out
    value = constraint_value(out)
    assert np.isfinite(value) and value > 0
