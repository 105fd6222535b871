# SPDX-License-Identifier: GPL-3.0-or-later
"""Numerical self-check of the `surfaces` package.

Run from the tests directory:  python3 -m surfaces.selfcheck

Checks, raising AssertionError on failure:

* every analytic curvature formula against finite differences of the first
  and second fundamental forms of the surface's parametrisation, with the
  normal oriented as the package documents;
* the sign convention by finite-difference divergences: H = +(1/2) div(n)
  for the outward sphere and torus normal fields, and
  H = -(1/2) div(grad f / W) for height fields;
* every generator: points on the surface, face normals agreeing with the
  analytic oriented normal, the expected boundary, an OBJ round trip;
* the sign and size of H on triangle meshes (including the committed gmsh
  meshes, if present) by the cotangent Laplacian, H = -(Delta x . n) / 2.
"""

import os
import tempfile

import numpy as np

import surfaces as s

MESH_DIR = os.path.join(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))), "meshes")


# ----------------------------------------------------------------------------
# Parametrisations x(u, v) and oriented unit normals n(points)
# ----------------------------------------------------------------------------

def _unit(vectors):
    """Normalise vectors along the last axis."""
    return vectors / np.linalg.norm(vectors, axis=-1, keepdims=True)


def _sphere_x(R):
    """Sphere of radius R, (polar angle, longitude)."""
    return lambda u, v: R * np.stack([np.sin(u) * np.cos(v),
                                      np.sin(u) * np.sin(v), np.cos(u)], -1)


def _torus_x(R, r):
    """Torus, (big-circle angle, tube angle)."""
    def x(u, v):
        rho = R + r * np.cos(v)
        return np.stack([rho * np.cos(u), rho * np.sin(u), r * np.sin(v)], -1)
    return x


def _graph_x(f):
    """Height field (x, y, f(x, y))."""
    return lambda u, v: np.stack([u, v, f(u, v)], -1)


def _catenoid_x(u, v):
    """Catenoid, (u, t)."""
    return np.stack([np.cosh(u) * np.cos(v), np.cosh(u) * np.sin(v), u], -1)


def _sphere_n(p):
    """Outward sphere normal."""
    return _unit(p)


def _torus_n(R):
    """Outward torus normal: away from the nearest centre-circle point."""
    def n(p):
        ring = p.copy()
        ring[..., 2] = 0.0
        return _unit(p - R * _unit(ring))
    return n


def _graph_n(fx, fy):
    """Upward height-field normal from the gradient functions of f."""
    def n(p):
        x, y = p[..., 0], p[..., 1]
        return _unit(np.stack([-fx(x, y), -fy(x, y), np.ones_like(x)], -1))
    return n


def _catenoid_n(p):
    """Catenoid normal pointing away from the z axis."""
    c = np.cosh(p[..., 2])
    return np.stack([p[..., 0] / c ** 2, p[..., 1] / c ** 2,
                     -np.tanh(p[..., 2])], -1)


# ----------------------------------------------------------------------------
# Finite-difference curvature
# ----------------------------------------------------------------------------

def fd_curvature(x, normal, u, v, h=1e-4):
    """H, K of x(u, v) by central differences of the fundamental forms.

    The unit normal x_u x x_v / |.| is flipped where it disagrees with
    normal(points); then H = -(EN - 2FM + GL) / (2(EG - F^2)).
    """
    x0 = x(u, v)
    xu = (x(u + h, v) - x(u - h, v)) / (2 * h)
    xv = (x(u, v + h) - x(u, v - h)) / (2 * h)
    xuu = (x(u + h, v) - 2 * x0 + x(u - h, v)) / h ** 2
    xvv = (x(u, v + h) - 2 * x0 + x(u, v - h)) / h ** 2
    xuv = (x(u + h, v + h) - x(u + h, v - h)
           - x(u - h, v + h) + x(u - h, v - h)) / (4 * h * h)
    n = _unit(np.cross(xu, xv))
    n *= np.sign((n * normal(x0)).sum(-1))[..., None]

    def dot(a, b):
        """Row-wise dot product."""
        return (a * b).sum(-1)

    E, F, G = dot(xu, xu), dot(xu, xv), dot(xv, xv)
    L, M, N = dot(xuu, n), dot(xuv, n), dot(xvv, n)
    det = E * G - F * F
    return -(E * N - 2 * F * M + G * L) / (2 * det), (L * N - M * M) / det


def _compare(name, analytic, H, K, tol=1e-6):
    """Assert analytic H, K, k1, k2, total agree with the given H, K."""
    root = np.sqrt(np.maximum(H * H - K, 0.0))
    k1, k2 = H + root, H - root
    reference = {"H": H, "K": K, "k1": k1, "k2": k2,
                 "total": k1 ** 2 + k2 ** 2}
    scale = np.abs(k1).max() + np.abs(k2).max()
    for key, value in reference.items():
        err = np.abs(np.asarray(analytic[key]) - value).max()
        # k1, k2 lose accuracy as sqrt(.) near umbilics: compare loosely
        limit = tol * scale ** (2 if key in ("K", "total") else 1)
        if key in ("k1", "k2"):
            limit = max(limit, np.sqrt(tol) * scale)
        assert err <= limit, f"{name}: {key} error {err:.3e} > {limit:.3e}"
    print(f"  {name:34s} max |H - H_fd| = "
          f"{np.abs(analytic['H'] - H).max():.1e}")


def check_formulas(rng):
    """Compare each analytic curvature formula with finite differences."""
    print("analytic formulas vs finite differences of fundamental forms")
    m = 200
    u, v = rng.uniform(0.2, np.pi - 0.2, m), rng.uniform(0, 2 * np.pi, m)
    for R in (1.0, 2.5):
        H, K = fd_curvature(_sphere_x(R), _sphere_n, u, v)
        _compare(f"sphere R={R}", s.sphere_curvature(_sphere_x(R)(u, v), R),
                 H, K)

    u, v = rng.uniform(0, 2 * np.pi, m), rng.uniform(0, 2 * np.pi, m)
    for R, r in ((2.0, 1.0), (3.0, 0.5)):
        x = _torus_x(R, r)
        H, K = fd_curvature(x, _torus_n(R), u, v)
        _compare(f"torus R={R} r={r}", s.torus_curvature(x(u, v), R, r), H, K)
    p = np.array([[3.0, 0, 0], [1.0, 0, 0], [0, 2.0, 1.0]])
    t = s.torus_curvature(p, 2.0, 1.0)
    assert np.allclose(t["H"], [(1 + 1 / 3) / 2, (1 - 1) / 2, 0.5])
    assert t["K"][1] < 0 and t["K"][0] > 0

    x, y = rng.uniform(-1.5, 1.5, m), rng.uniform(-1.5, 1.5, m)
    for a, b in ((0.5, 0.5), (1.0, 0.25), (0.5, -0.5)):
        fx, fy = (lambda x, y, a=a: 2 * a * x), (lambda x, y, b=b: -2 * b * y)
        surf = _graph_x(lambda x, y, a=a, b=b: a * x ** 2 - b * y ** 2)
        H, K = fd_curvature(surf, _graph_n(fx, fy), x, y)
        _compare(f"saddle a={a} b={b}",
                 s.saddle_curvature(surf(x, y), a, b), H, K)
    bowl = s.saddle_curvature(np.zeros((1, 3)), 1.0, -1.0)
    assert bowl["H"][0] == -2.0 and bowl["K"][0] == 4.0, "bowl z=x^2+y^2"

    u, v = rng.uniform(-1.5, 1.5, m), rng.uniform(0, 2 * np.pi, m)
    H, K = fd_curvature(_catenoid_x, _catenoid_n, u, v)
    _compare("catenoid", s.catenoid_curvature(_catenoid_x(u, v)), H, K)

    u, v = rng.uniform(-2, 2, m), rng.uniform(-2, 2, m)
    H, K = fd_curvature(s.uv_surface, _uv_n, u, v)
    _compare("uv surface (u+v, u-v, uv)", s.uv_surface_curvature(u, v), H, K)
    c = s.uv_surface_curvature(1.0, 1.0)
    assert np.isclose(c["H"], 1 / (8 * np.sqrt(2)), rtol=1e-14)
    assert np.isclose(c["K"], -1 / 16, rtol=1e-14)
    uu, vv = s.uv_surface_parameters(s.uv_surface(u, v))
    assert np.allclose(uu, u) and np.allclose(vv, v)


def _uv_n(p):
    """Upward normal of the uv surface, the graph z = (x^2 - y^2) / 4."""
    return _graph_n(lambda x, y: x / 2, lambda x, y: -y / 2)(p)


def check_height_field_sign(rng, h=1e-4):
    """Check H = -(1/2) div(grad f / W) for the saddle and the uv surface."""
    print("height-field sign convention by finite-difference divergence")
    x, y = rng.uniform(-1.5, 1.5, 100), rng.uniform(-1.5, 1.5, 100)
    for name, a, b in (("saddle", 0.5, 0.5), ("uv", 0.25, 0.25),
                       ("bowl", 1.0, -1.0)):
        def flux(x, y):
            """grad f / sqrt(1 + |grad f|^2) for f = a x^2 - b y^2."""
            gx, gy = 2 * a * x, -2 * b * y
            w = np.sqrt(1 + gx ** 2 + gy ** 2)
            return gx / w, gy / w
        div = ((flux(x + h, y)[0] - flux(x - h, y)[0])
               + (flux(x, y + h)[1] - flux(x, y - h)[1])) / (2 * h)
        p = np.column_stack([x, y, a * x ** 2 - b * y ** 2])
        if name == "uv":
            H = s.uv_surface_curvature(*s.uv_surface_parameters(p))["H"]
        else:
            H = s.saddle_curvature(p, a, b)["H"]
        err = np.abs(H + 0.5 * div).max()
        assert err < 1e-7, f"{name}: {err}"
        print(f"  {name:34s} max |H + div/2| = {err:.1e}")


def check_normal_divergence(rng, h=1e-4):
    """Check H = +(1/2) div(n) for the outward sphere and torus normals."""
    print("closed-surface sign convention by divergence of the normal field")
    u, v = rng.uniform(0, 2 * np.pi, 100), rng.uniform(0, 2 * np.pi, 100)
    sphere, torus = _sphere_x(1.5)(u, v), _torus_x(2.0, 1.0)(u, v)
    for name, p, normal, H in (
            ("sphere R=1.5", sphere, _sphere_n,
             s.sphere_curvature(sphere, 1.5)["H"]),
            ("torus R=2 r=1", torus, _torus_n(2.0),
             s.torus_curvature(torus, 2.0, 1.0)["H"])):
        div = sum((normal(p + h * e)[:, k] - normal(p - h * e)[:, k]) / (2 * h)
                  for k, e in enumerate(np.eye(3)))
        err = np.abs(H - 0.5 * div).max()
        assert err < 1e-7, f"{name}: {err}"
        print(f"  {name:34s} max |H - div(n)/2| = {err:.1e}")


# ----------------------------------------------------------------------------
# Mesh checks
# ----------------------------------------------------------------------------

def cotan_mean_curvature(mesh):
    """Discrete H at each point of a triangle mesh: -(Delta x . n) / 2.

    Delta x uses cotangent weights and the mixed Voronoi areas of Meyer et
    al. (2003); n is the normalised area-weighted vertex normal.  Boundary
    points get NaN.
    """
    p = mesh.points
    lap = np.zeros_like(p)
    area = np.zeros(len(p))
    normal = np.zeros_like(p)
    for tri in mesh.faces:
        corners = p[tri]
        cross = np.cross(corners[1] - corners[0], corners[2] - corners[0])
        double_area = np.linalg.norm(cross)
        normal[tri] += cross
        # cot[k]: cotangent of the angle at corner k, opposite edge (k+1, k+2)
        cot = np.empty(3)
        for k in range(3):
            e1 = corners[(k + 1) % 3] - corners[k]
            e2 = corners[(k + 2) % 3] - corners[k]
            cot[k] = (e1 @ e2) / double_area
        for k in range(3):
            i, j, o = (k + 1) % 3, (k + 2) % 3, k
            lap[tri[i]] += 0.5 * cot[o] * (corners[j] - corners[i])
            lap[tri[j]] += 0.5 * cot[o] * (corners[i] - corners[j])
        if cot.min() >= 0.0:
            for k in range(3):
                i, j = (k + 1) % 3, (k + 2) % 3
                d_i = np.sum((corners[i] - corners[k]) ** 2)
                d_j = np.sum((corners[j] - corners[k]) ** 2)
                area[tri[k]] += (cot[j] * d_i + cot[i] * d_j) / 8.0
        else:
            area[tri] += np.where(cot < 0.0, 0.25, 0.125) * double_area
    H = -0.5 * (lap / area[:, None] * _unit(normal)).sum(-1)
    H[mesh.boundary_points()] = np.nan
    return H


def _check_mesh(name, mesh, on_surface, normal, n_boundary, exact=None,
                h_tol=None, off_tol=1e-12):
    """Check points, orientation, boundary, OBJ round trip and discrete H.

    `exact` is the analytic H at the points, `h_tol` the allowed absolute
    error of the cotangent H at interior points.
    """
    off = np.abs(on_surface(mesh.points)).max()
    assert off < off_tol, f"{name}: points off the surface by {off}"
    n_ref = normal(mesh.face_centres())
    cosine = (mesh.face_normals() * n_ref).sum(-1)
    assert cosine.min() > 0.5, f"{name}: orientation, min cos {cosine.min()}"
    counts = mesh.edge_face_counts()
    assert max(counts.values()) == 2, f"{name}: non-manifold edge"
    assert mesh.boundary_points().sum() == n_boundary, f"{name}: boundary"
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "m.obj")
        mesh.write_obj(path, comment="self-check")
        back = s.read_obj(path)
    assert back.faces == mesh.faces and np.array_equal(back.points,
                                                       mesh.points)
    line = f"  {name:34s} {len(mesh.points):5d} points, min cos(n) " \
           f"{cosine.min():.3f}"
    if exact is not None:
        H = cotan_mean_curvature(mesh)
        inner = ~np.isnan(H)
        err = np.abs(H[inner] - exact[inner]).max()
        assert err <= h_tol, f"{name}: cotan H error {err}"
        line += f", cotan max |H - H_exact| {err:.1e}"
    print(line)


def check_meshes():
    """Check every generator and the committed gmsh meshes."""
    print("generated meshes")

    def sphere_dist(R):
        """Signed distance to the sphere of radius R."""
        return lambda p: np.linalg.norm(p, axis=1) - R

    def torus_dist(R, r):
        """Signed distance to the torus."""
        return lambda p: np.hypot(np.hypot(p[:, 0], p[:, 1]) - R,
                                  p[:, 2]) - r

    def uv_dist(p):
        """Residual of z = (x^2 - y^2) / 4."""
        return p[:, 2] - (p[:, 0] ** 2 - p[:, 1] ** 2) / 4

    def saddle_dist(a, b):
        """Residual of z = a x^2 - b y^2."""
        return lambda p: p[:, 2] - a * p[:, 0] ** 2 + b * p[:, 1] ** 2

    def catenoid_dist(p):
        """Residual of rho = cosh z."""
        return np.hypot(p[:, 0], p[:, 1]) - np.cosh(p[:, 2])

    star = s.uv_star(6, 0.1, rotation=0.3)
    _check_mesh("uv_star(6, 0.1, rotation=0.3)", star, uv_dist, _uv_n, 6)
    assert np.allclose(star.points[0], s.uv_surface(1.0, 1.0))
    # the cotangent formula is consistent on this (anisotropic) star for n = 6
    H = cotan_mean_curvature(s.uv_star(6, 1e-3, rotation=0.3))[0]
    assert abs(H / s.uv_surface_curvature(1.0, 1.0)["H"] - 1) < 1e-5, H
    _check_mesh("uv_quad_star(6, 0.1, 0.15)", s.uv_quad_star(6, 0.1, 0.15),
                uv_dist, _uv_n, 12)
    _check_mesh("sphere_quad_star(5, 0.1, 0.15)",
                s.sphere_quad_star(5, 0.1, 0.15), sphere_dist(1.0),
                _sphere_n, 10)
    _check_mesh("sphere_quad_star(4, 0.3, 0.4, R=2)",
                s.sphere_quad_star(4, 0.3, 0.4, R=2.0), sphere_dist(2.0),
                _sphere_n, 8)
    _check_mesh("torus_quads(24, 12)", s.torus_quads(24, 12),
                torus_dist(2.0, 1.0), _torus_n(2.0), 0)
    mesh = s.torus_triangles(96, 48, 3.0, 0.5)
    _check_mesh("torus_triangles(96, 48, 3, 0.5)", mesh,
                torus_dist(3.0, 0.5), _torus_n(3.0), 0,
                s.torus_curvature(mesh.points, 3.0, 0.5)["H"], 0.02)
    _check_mesh("saddle(11, triangulate=False)",
                s.saddle(11, triangulate=False), saddle_dist(0.5, 0.5),
                _graph_n(lambda x, y: x, lambda x, y: -y), 40)
    mesh = s.saddle(41, 1.0, 0.7, 0.3)
    _check_mesh("saddle(41, 1, 0.7, 0.3)", mesh, saddle_dist(0.7, 0.3),
                _graph_n(lambda x, y: 1.4 * x, lambda x, y: -0.6 * y), 160,
                s.saddle_curvature(mesh.points, 0.7, 0.3)["H"], 0.02)
    _check_mesh("catenoid(12, 16)", s.catenoid(12, 16), catenoid_dist,
                _catenoid_n, 32)
    mesh = s.catenoid(41, 64, (-1.2, 0.8), triangulate=True)
    _check_mesh("catenoid(41, 64, tri)", mesh, catenoid_dist, _catenoid_n,
                128, s.catenoid_curvature(mesh.points)["H"], 0.02)
    _check_mesh("uv_sphere(12, 24)", s.uv_sphere(12, 24), sphere_dist(1.0),
                _sphere_n, 0)
    _check_mesh("uv_sphere(2, 3, R=0.5)", s.uv_sphere(2, 3, 0.5),
                sphere_dist(0.5), _sphere_n, 0)
    mesh = s.icosphere(3, 2.0)
    _check_mesh("icosphere(3, 2)", mesh, sphere_dist(2.0), _sphere_n, 0,
                s.sphere_curvature(mesh.points, 2.0)["H"], 0.005)
    assert len(s.icosphere(2).points) == 162

    files = [("sphere_unstructured.obj", sphere_dist(1.0), _sphere_n,
              lambda p: s.sphere_curvature(p)["H"], 0.2),
             ("torus_unstructured.obj", torus_dist(2.0, 1.0), _torus_n(2.0),
              lambda p: s.torus_curvature(p, 2.0, 1.0)["H"], 0.15)]
    for name, dist, normal, H, tol in files:
        path = os.path.join(MESH_DIR, name)
        if os.path.exists(path):
            mesh = s.read_obj(path)
            _check_mesh(name, mesh, dist, normal, 0, H(mesh.points), tol,
                        off_tol=1e-10)


def selfcheck():
    """Run all checks (raises AssertionError on failure)."""
    rng = np.random.default_rng(12345)
    check_formulas(rng)
    check_height_field_sign(rng)
    check_normal_divergence(rng)
    check_meshes()
    print("surfaces self-check passed")


if __name__ == "__main__":
    selfcheck()
