# SPDX-License-Identifier: GPL-3.0-or-later
"""Errors, observed order and the constraint value of the benchmark.

Errors of a quantity q (H, K, total curvature k1^2 + k2^2) over the
measured points (interior points, or a surface's boundary points alone):
relative, (q - q_exact) / |q_exact|, where the exact value is nowhere zero
on the surface (each mesh family says where it vanishes), absolute
elsewhere; the table marks which ("r" or "a").  RMSE is the root
mean square of these errors (eq. 5.8), "max" their largest magnitude.

The observed order is the least-squares slope of log(RMSE) against
log(h), h the mean edge length, over the levels run (none where the errors
are round-off).

The constraint value is the thesis's aggregate (aggregate faces;
doc/theory.md): the face value is the mean of the face's points' total
curvature (section 6.2), normalised by the face's share of the area (eq.
6.1), and f_p = (sum |v_f|^p)^(1/p) with p = 3 (eqs. 5.14, 6.2), every
point and face included.  The exact value is the same aggregate of the
analytic total curvature at the same points.
"""

import numpy as np

#: The p of the aggregate (the project's default p)
P = 3.0

QUANTITIES = ("H", "K", "total")


def error_stats(estimate, exact, relative):
    """RMSE and max of the errors (relative to |exact| or absolute), and
    "r" or "a"."""
    estimate, exact = np.asarray(estimate, float), np.asarray(exact, float)
    e = estimate - exact
    if relative:
        e = e / np.abs(exact)
    if e.size == 0:
        return {"rmse": float("nan"), "max": float("nan"), "norm": "-"}
    return {"rmse": float(np.sqrt(np.mean(e ** 2))),
            "max": float(np.max(np.abs(e))), "norm": "r" if relative else "a"}


def face_areas(points, faces):
    """|area vector| of each face (Newell; OpenFOAM's face::mag)."""
    areas = np.empty(len(faces))
    for n, ids in _by_size(faces).items():
        p = points[np.array([faces[i] for i in ids])]
        cross = np.cross(p, np.roll(p, -1, axis=1)).sum(axis=1)
        areas[ids] = 0.5 * np.linalg.norm(cross, axis=1)
    return areas


def _by_size(faces):
    """Face indices grouped by their number of points."""
    groups = {}
    for i, face in enumerate(faces):
        groups.setdefault(len(face), []).append(i)
    return groups


def face_means(faces, values):
    """Mean of each face's point values (section 6.2)."""
    out = np.empty(len(faces))
    for n, ids in _by_size(faces).items():
        out[ids] = values[np.array([faces[i] for i in ids])].mean(axis=1)
    return out


def constraint_value(points, faces, total, p=P):
    """The p-norm of the area-normalised face values (eqs. 6.1, 6.2)."""
    areas = face_areas(points, faces)
    values = np.abs(face_means(faces, np.asarray(total, float))
                    * areas / areas.sum())
    largest = values.max()
    if largest <= 0:
        return 0.0
    return float(largest * np.sum((values / largest) ** p) ** (1.0 / p))


#: Errors below this are round-off: they give no order
ROUNDOFF = 1e-12


def observed_order(h, errors):
    """Least-squares slope of log(error) over log(h); None with fewer than
    two finite errors above round-off."""
    h, errors = np.asarray(h, float), np.asarray(errors, float)
    good = np.isfinite(errors) & (errors > ROUNDOFF)
    if good.sum() < 2:
        return None
    return float(np.polyfit(np.log(h[good]), np.log(errors[good]), 1)[0])
