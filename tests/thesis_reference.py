# SPDX-License-Identifier: GPL-3.0-or-later
"""The thesis's published numbers and the meshes we use to reproduce them.

Shared by the tests and by ``accuracy_table.py --thesis`` (which prints the
reproduction table of tests/README.md).  Every number below is copied from
the thesis (shared/seed, ch. 2-5).
"""

import numpy as np

import surfaces

H_UV = 1.0 / (8.0 * np.sqrt(2.0))   # H at (u, v) = (1, 1) of eq. 2.42
K_UV = -1.0 / 16.0                   # K there (the thesis prints +1/16)

#: Digits the thesis's star coordinates appear to have been written with.
#: With the points of eq. 2.43 rounded to 6 significant digits (C++'s
#: default stream precision) the Voronoi H of Tables 2.1, 2.2 and 2.6
#: (N_t = 6, r = 0.1; N_t = 8, r = 0.01 and 0.1) agree to 7-9 digits; with
#: exact coordinates only to 3.
THESIS_PRECISION = 6

#: Table 2.1 (1st approach) and 2.2 (2nd approach), N_t = 6, r = 0.1.
TABLE_2_1 = {"barycentric": 0.088277175363, "voronoi": 0.088235571286,
             "correctedVoronoi": 0.088235571286}
TABLE_2_2 = {"barycentric": 0.088272728665, "voronoi": 0.088235588150,
             "correctedVoronoi": 0.088235588150}

#: Table 2.6: H at the centre of the uv star for (N_t, r) (Voronoi, 2nd
#: approach).  The N_t = 4 entries are zero: the five points are coplanar.
TABLE_2_6 = {
    (4, 0.01): 0.0, (4, 0.1): 0.0, (4, 1.0): 0.0,
    (5, 0.01): 0.072800299907, (5, 0.1): 0.067947125457,
    (5, 1.0): 0.042823296080,
    (6, 0.01): 0.048223929680, (6, 0.1): 0.088235588150,
    (6, 1.0): 0.071299164710,
    (8, 0.01): 0.109777805277, (8, 0.1): 0.109319938405,
    (8, 1.0): 0.087570226432,
    (10, 0.01): 0.125554136686, (10, 0.1): 0.119588786695,
    (10, 1.0): 0.094460160490,
    (12, 0.01): 0.121375158747, (12, 0.1): 0.124723147891,
    (12, 1.0): 0.097167953030,
}

#: Tables 4.3 / 4.7: uv quad star; we read it as 6 quads, inner radius 1,
#: outer radius 1.2 (the 4.3d values equal the N_t = 6, r = 1 star's).
#: "c" = every diagonal through the centre, "d" = none, "avg" = eq. 4.16.
TABLE_4_3 = {"c": {"H": 0.109720795125, "K": 0.097661200251},
             "d": {"H": 0.071299164710, "K": 0.058407593841}}
TABLE_4_7 = {"c": 0.097661200252, "d": 0.058407593840, "avg": 0.079626581635}

#: Tables 4.1 / 4.6: quad star on the unit sphere (SGAC); geometry unknown.
TABLE_4_1_H_ERROR = {"a": 0.00140, "b": 0.00140, "c": 0.00280, "d": 0.00002}
TABLE_4_6 = {"c": 1.007598423372, "d": 1.007060650620, "avg": 1.007009389981}

#: Table 5.1 (saddle, structured triangles) and 5.2 (torus 36 x 36,
#: R = 2, r = 1): total-curvature RMSE of the "proposed method" (SGAC).
TABLE_5_1_RMSE = 0.0726
TABLE_5_2_RMSE = 0.02977


def split_star(mesh, through_centre, centre=0):
    """Triangulate a quad star: every diagonal through `centre`, or none."""
    faces = []
    for face in mesh.faces:
        k = face.index(centre) if centre in face else 0
        g = face[k:] + face[:k]
        if through_centre:
            faces += [[g[0], g[1], g[2]], [g[0], g[2], g[3]]]
        else:
            faces += [[g[0], g[1], g[3]], [g[1], g[2], g[3]]]
    return surfaces.Mesh(mesh.points, faces)


def digits_agreeing(a, b):
    """Number of significant digits to which a and b agree."""
    if a == b:
        return 12
    if b == 0.0:
        return 0 if abs(a) > 1e-12 else 12
    rel = abs(a - b) / abs(b)
    return max(0, int(np.floor(-np.log10(rel))))
