# SPDX-License-Identifier: GPL-3.0-or-later
"""Walls whose edges lie on symmetry, empty (2D), wedge and cyclic patches.

Such an edge does not end the wall (src/curvature/patch/edgeCompletion): a symmetry
plane mirrors it, an empty patch extrudes it (a 2D case: the curvature of
the section curve), a wedge revolves it (an axisymmetric case), a cyclic
continues it on the other side.  Checked here on OpenFOAM meshes made in
the test (blockMesh, extrudeMesh, mirrorMesh from the dictionaries below)
and on the stock airFoil2D mesh, copied at run time from the OpenFOAM tree
($FOAM_TUTORIALS):

- a half sphere on a symmetryPlane gives the values of the full sphere
  (mirrorMesh of the half) on every common point;
- a 2D cylinder gives k1 = 1/R, k2 = K = 0 at every wall point, included;
- the 2D airfoil gives the curvature of a periodic cubic spline through
  its section points;
- a sphere in a wedge gives H = 1/R, K = 1/R^2;
- a wall cut by a cyclic pair gives the values of the uncut wall;
- serial = mpirun -np 2 for the 2D and symmetry cases.

The helpers (environment, commands, case set-up, field readers) are those
of test_patchCurvature.py.
"""

import os
import re
import shutil
import sys

import numpy as np
import pytest

TESTS_DIR = os.path.dirname(os.path.abspath(__file__))
if TESTS_DIR not in sys.path:
    sys.path.insert(0, TESTS_DIR)

import surfaces  # noqa: E402
from foamcase import (  # noqa: E402
    PARALLEL_RTOL, assert_rows_agree, dat_file, make_case, mpirun,
    read_boundary, read_dat, read_internal_field, read_points, rel_diff, run,
    write_dict)

#: The nodal quantities of the patchCurvature utility; their fields are
#: named patchCurvature:<quantity>
QUANTITY_FIELDS = ("pointH", "pointK", "pointK1", "pointK2",
                   "pointTotalCurvature")
POINT_FIELDS = QUANTITY_FIELDS + ("pointFlags",)

#: Bits of curvatureFlags (src/curvature/core/curvatureFlags)
BOUNDARY = 1 << 0
SYMMETRY = 1 << 8
SECTION_2D = 1 << 9
AXISYMMETRIC = 1 << 10
FEATURE = 1 << 11


# ----------------------------------------------------------------------------
# Reading a case
# ----------------------------------------------------------------------------

def read_faces(case):
    """The faces of a case's polyMesh as lists of point labels."""
    with open(os.path.join(case, "constant", "polyMesh", "faces")) as f:
        text = f.read()
    body = text[text.index("}", text.index("FoamFile")) + 1:]
    return [[int(i) for i in m.split()]
            for m in re.findall(r"\d+\(([^()]*)\)", body)]


def patch_points(case, patch):
    """The mesh points of a patch (sorted) and its faces."""
    nFaces, start = read_boundary(case)[patch]
    faces = read_faces(case)[start:start + nFaces]
    return np.unique(np.concatenate(faces)), faces


def point_fields(case, time="0", names=POINT_FIELDS):
    """Point fields written by patchCurvature, over all mesh points."""
    nPoints = len(read_points(case))
    return {name: read_internal_field(
                os.path.join(case, time, "patchCurvature:" + name), nPoints)
            for name in names}


def set_patch_type(case, patch, patch_type):
    """Change the type of a patch in constant/polyMesh/boundary."""
    path = os.path.join(case, "constant", "polyMesh", "boundary")
    with open(path) as f:
        text = f.read()
    start = re.search(r"\b" + patch + r"\s*\{", text)
    end = text.index("}", start.end())
    block = re.sub(r"type\s+\w+;", f"type {patch_type};",
                   text[start.end():end])
    block = re.sub(r"inGroups[^;]*;", "", block)
    with open(path, "w") as f:
        f.write(text[:start.end()] + block + text[end:])


def by_coordinates(points, digits=9):
    """Map rounded coordinates to the index of a point."""
    return {tuple(np.round(p, digits)): i for i, p in enumerate(points)}


def decompose_simple(case, env, n=(2, 1, 1)):
    """decomposePar with the simple method into n pieces."""
    write_dict(os.path.join(case, "system", "decomposeParDict"),
               "decomposeParDict", f"""
numberOfSubdomains {int(np.prod(n))};
method          simple;
simpleCoeffs {{ n ({n[0]} {n[1]} {n[2]}); delta 0.001; }}
""")
    run(["decomposePar", "-force"], case, env)


def assert_parallel_matches(case, env, options, n=(2, 1, 1)):
    """mpirun -np 2 after decomposePar gives the serial .dat row and point
    fields (relative PARALLEL_RTOL, serial and parallel both run here)."""
    shutil.rmtree(os.path.join(case, "postProcessing"), ignore_errors=True)
    run(["patchCurvature", *options], case, env)
    serial_rows, names = read_dat(dat_file(case))
    serial = point_fields(case, names=POINT_FIELDS)
    shutil.rmtree(os.path.join(case, "postProcessing"))
    decompose_simple(case, env, n)
    for proc in range(int(np.prod(n))):
        for f in POINT_FIELDS:
            path = os.path.join(case, f"processor{proc}", "0",
                                "patchCurvature:" + f)
            if os.path.exists(path):
                os.remove(path)
    run(mpirun(int(np.prod(n))) + ["patchCurvature", *options, "-parallel"],
        case, env)
    rows, parallel_names = read_dat(dat_file(case))
    assert parallel_names == names
    assert_rows_agree(serial_rows[0], rows[0], names)
    run(["reconstructPar", "-withZero"], case, env)
    parallel = point_fields(case, names=POINT_FIELDS)
    for f in POINT_FIELDS:
        assert rel_diff(parallel[f], serial[f]) <= PARALLEL_RTOL, f


# ----------------------------------------------------------------------------
# Symmetry plane
# ----------------------------------------------------------------------------

def hemisphere(n_lat, n_lon):
    """The upper half (z >= 0) of surfaces.uv_sphere(n_lat, n_lon), n_lat
    even, its equator exactly at z = 0; normals outward."""
    full = surfaces.uv_sphere(n_lat, n_lon)
    points = full.points.copy()
    points[np.abs(points[:, 2]) < 1e-12, 2] = 0.0
    upper = points[:, 2] >= 0
    index = -np.ones(len(points), dtype=int)
    index[upper] = np.arange(upper.sum())
    faces = [[index[i] for i in face] for face in full.faces
             if upper[face].all()]
    return surfaces.Mesh(points[upper], faces)


def half_sphere_case(root, env, name="half", patch_type="symmetryPlane"):
    """A one-layer shell outside a unit half sphere (the fluid outside),
    extruded radially so that its side faces lie in the plane z = 0, which
    is the patch 'sides' of type patch_type."""
    case = make_case(root, name, hemisphere(12, 24))
    write_dict(os.path.join(case, "system", "extrudeMeshDict"),
               "extrudeMeshDict", """
constructFrom   surface;
surface         "surface.obj";
flipNormals     false;
extrudeModel    linearRadial;
nLayers         1;
expansionRatio  1.0;
linearRadialCoeffs { R 1.5; }
mergeFaces      false;
mergeTol        0;
""")
    run(["extrudeMesh"], case, env)
    set_patch_type(case, "sides", patch_type)
    return case


def whole_sphere_case(half, root, env, name="full"):
    """The half sphere case mirrored by mirrorMesh across z = 0: the whole
    sphere, its patch 'sides' empty."""
    full = os.path.join(str(root), name)
    shutil.copytree(half, full)
    write_dict(os.path.join(full, "system", "mirrorMeshDict"),
               "mirrorMeshDict", """
planeType       pointAndNormal;
pointAndNormalDict { point (0 0 0); normal (0 0 -1); }
planeTolerance  1e-6;
""")
    run(["mirrorMesh", "-overwrite"], full, env)
    return full


@pytest.mark.parametrize("patch_type", ["symmetryPlane", "symmetry"])
def test_half_sphere_symmetry_plane(tmp_path, env, patch_type):
    """The half sphere on a symmetryPlane (or a symmetry patch, whose
    normal is taken point by point) has the values of the full sphere (the
    half mirrored by mirrorMesh) at every point of the half, equator
    included (relative 1e-10 of each quantity's largest magnitude: the two
    sums differ in order only); its equator points are flagged symmetry,
    not boundary, and included."""
    half = half_sphere_case(tmp_path, env, patch_type=patch_type)
    full = whole_sphere_case(half, tmp_path, env)
    assert read_boundary(full)["sides"][0] == 0

    options = ["-patches", "(originalPatch)", "-aggregate", "points"]
    run(["patchCurvature", *options], half, env)
    run(["patchCurvature", *options], full, env)

    half_points, _ = patch_points(half, "originalPatch")
    full_points, _ = patch_points(full, "originalPatch")
    full_index = by_coordinates(read_points(full)[full_points])
    half_xyz = read_points(half)[half_points]
    common = np.array([full_points[full_index[tuple(np.round(p, 9))]]
                       for p in half_xyz])
    half_fields = point_fields(half)
    full_fields = point_fields(full)
    for name in QUANTITY_FIELDS:
        a = half_fields[name][half_points]
        b = full_fields[name][common]
        assert rel_diff(a, b) <= 1e-10, (name, rel_diff(a, b))

    equator = half_points[half_xyz[:, 2] == 0]
    assert len(equator) == 24
    flags = half_fields["pointFlags"].astype(int)
    assert np.all(flags[equator] & SYMMETRY)
    assert not np.any(flags[half_points] & BOUNDARY)
    rows, _ = read_dat(dat_file(half))
    assert rows[0]["nIncludedPoints"] == len(half_points)
    # The sphere is an obstacle: H = +1/R (SGAC on this uv sphere: within
    # 2.1 %, the same at the equator as elsewhere)
    assert np.allclose(half_fields["pointH"][half_points], 1.0,
                       rtol=3e-2)


def test_half_sphere_parallel(tmp_path, env):
    """Serial = mpirun -np 2, cut across the symmetry plane's points."""
    case = half_sphere_case(tmp_path, env)
    assert_parallel_matches(case, env, ["-patches", "(originalPatch)"],
                            n=(2, 1, 1))


def test_open_rim_on_one_processor(tmp_path, env):
    """The half sphere with its rim open (sides a plain patch: the rim's
    points are boundary points), cut across z so that the cap's processor
    has no boundary point: every processor makes the boundary estimate
    (curvatureSurface::hasBoundary is one decision for all of them), and
    mpirun -np 2 gives the serial values, the rim's one-sided estimates
    included."""
    case = half_sphere_case(tmp_path, env, name="open", patch_type="patch")
    run(["patchCurvature", "-patches", "(originalPatch)"], case, env)
    points, _ = patch_points(case, "originalPatch")
    flags = point_fields(case)["pointFlags"][points].astype(int)
    rim = (flags & BOUNDARY) != 0
    z = read_points(case)[points][:, 2]
    assert rim.any() and np.all(np.abs(z[rim]) < 1e-9)
    assert_parallel_matches(case, env, ["-patches", "(originalPatch)"],
                            n=(1, 1, 2))
    # The cap's processor holds no rim point
    cap = read_points(os.path.join(case, "processor1"))
    assert cap[:, 2].min() > 1e-3


# ----------------------------------------------------------------------------
# 2D (empty patches)
# ----------------------------------------------------------------------------

def annulus_blockMeshDict(R, R_outer, n_arc, n_radial, depth, front_back,
                          grading=1, n_blocks=4, ends_type="cyclic",
                          n_depth=1):
    """Four blocks between a circle of radius R (patch 'cylinder', a wall)
    and one of radius R_outer (patch 'outer'), n_depth cells thick in z
    (one: a 2D case) with the patch type front_back on both faces; the
    arcs carry n_arc cells each (graded by 'grading' along the arc).  With n_blocks < 4 a sector of
    n_blocks quarters from 45 degrees, its ends the patches 'start' and
    'end': a rotational cyclic pair or of type ends_type."""
    c = np.cos(np.radians([45, 135, 225, 315]))
    s = np.sin(np.radians([45, 135, 225, 315]))
    vertices = []
    for z in (0.0, depth):
        for r in (R, R_outer):
            vertices += [(r * c[k], r * s[k], z) for k in range(4)]
    # vertex index: 8 z-layer + 4 (outer) + k
    def v(k, outer, top):
        return 8 * top + 4 * outer + k % 4
    blocks, edges, walls, outers, sides = [], [], [], [], []
    mid = np.radians([90, 180, 270, 0])
    for k in range(n_blocks):
        blocks.append(
            f"hex ({v(k, 0, 0)} {v(k, 1, 0)} {v(k + 1, 1, 0)} "
            f"{v(k + 1, 0, 0)} {v(k, 0, 1)} {v(k, 1, 1)} {v(k + 1, 1, 1)} "
            f"{v(k + 1, 0, 1)}) ({n_radial} {n_arc} {n_depth}) "
            f"simpleGrading (1 {grading} 1)")
        for top in (0, 1):
            z = depth * top
            for outer, r in ((0, R), (1, R_outer)):
                edges.append(
                    f"arc {v(k, outer, top)} {v(k + 1, outer, top)} "
                    f"({r * np.cos(mid[k]):.17g} {r * np.sin(mid[k]):.17g} "
                    f"{z:.17g})")
        walls.append(f"({v(k, 0, 0)} {v(k + 1, 0, 0)} {v(k + 1, 0, 1)} "
                     f"{v(k, 0, 1)})")
        outers.append(f"({v(k, 1, 0)} {v(k, 1, 1)} {v(k + 1, 1, 1)} "
                      f"{v(k + 1, 1, 0)})")
        sides.append(f"({v(k, 0, 0)} {v(k, 1, 0)} {v(k + 1, 1, 0)} "
                     f"{v(k + 1, 0, 0)})")
        sides.append(f"({v(k, 0, 1)} {v(k + 1, 0, 1)} {v(k + 1, 1, 1)} "
                     f"{v(k, 1, 1)})")
    ends = ""
    if n_blocks < 4:
        n = n_blocks
        start_type = end_type = f"type {ends_type};"
        if ends_type == "cyclic":
            rotation = ("transform rotational; rotationAxis (0 0 1); "
                        "rotationCentre (0 0 0);")
            start_type += f" neighbourPatch end; {rotation}"
            end_type += f" neighbourPatch start; {rotation}"
        ends = f"""
    start {{ {start_type}
        faces (({v(0, 0, 0)} {v(0, 0, 1)} {v(0, 1, 1)} {v(0, 1, 0)})); }}
    end {{ {end_type}
        faces (({v(n, 0, 0)} {v(n, 1, 0)} {v(n, 1, 1)} {v(n, 0, 1)})); }}"""
    return f"""
scale 1;
vertices
(
{chr(10).join("    ({:.17g} {:.17g} {:.17g})".format(*p) for p in vertices)}
);
blocks
(
{chr(10).join("    " + b for b in blocks)}
);
edges
(
{chr(10).join("    " + e for e in edges)}
);
boundary
(
    cylinder {{ type wall; faces ({" ".join(walls)}); }}
    outer {{ type patch; faces ({" ".join(outers)}); }}
    frontAndBack {{ type {front_back}; faces ({" ".join(sides)}); }}{ends}
);
"""


def blockMesh_case(root, name, blockMeshDict, env):
    """A case (make_case's controlDict and schemes) meshed by blockMesh."""
    case = make_case(root, name, surfaces.icosphere(0))
    write_dict(os.path.join(case, "system", "blockMeshDict"),
               "blockMeshDict", blockMeshDict)
    run(["blockMesh"], case, env)
    return case


@pytest.mark.parametrize("grading", [1, 3])
def test_2D_cylinder(tmp_path, env, grading):
    """A 2D cylinder of radius R = 0.5 (64 wall faces): every wall point is
    flagged section2D, not boundary, and included; K = k2 = 0 exactly;
    k1 = 1/R, H = 1/(2R) > 0 (an obstacle).  The section curvature is
    exact through points on a circle, equally spaced or graded 1:3 (with
    the node normal of the two unequal faces too): 1e-9, the round-off of
    blockMesh's arc points."""
    R = 0.5
    case = blockMesh_case(
        tmp_path, "cylinder",
        annulus_blockMeshDict(R, 2.0, 16, 8, 0.1, "empty", grading), env)
    run(["patchCurvature", "-patches", "(cylinder)"], case, env)
    points, _ = patch_points(case, "cylinder")
    fields = point_fields(case)
    flags = fields["pointFlags"][points].astype(int)
    assert len(points) == 2 * 64
    assert np.all(flags & SECTION_2D)
    assert not np.any(flags & BOUNDARY)
    rows, _ = read_dat(dat_file(case))
    assert rows[0]["nIncludedPoints"] == len(points)
    assert rows[0]["n(section2D)"] == len(points)
    assert np.all(fields["pointK"][points] == 0)
    assert np.all(fields["pointK2"][points] == 0)
    tolerance = 1e-9
    k1 = fields["pointK1"][points]
    assert np.max(np.abs(k1 * R - 1)) <= tolerance, np.max(np.abs(k1 * R - 1))
    assert np.allclose(fields["pointH"][points], 0.5 / R,
                       rtol=tolerance)
    assert np.allclose(np.sqrt(fields["pointTotalCurvature"][points]),
                       1 / R, rtol=tolerance)


def test_2D_half_cylinder_symmetry(tmp_path, env):
    """Half the 2D cylinder, cut along a diameter by symmetryPlanes: the
    points on the planes (on an empty patch too) are mirrored and take the
    section curvature, k1 = 1/R like the others (1e-9); serial = mpirun
    -np 2."""
    R = 0.5
    case = blockMesh_case(
        tmp_path, "half",
        annulus_blockMeshDict(R, 2.0, 16, 8, 0.1, "empty", 3, n_blocks=2,
                              ends_type="symmetryPlane"), env)
    run(["patchCurvature", "-patches", "(cylinder)"], case, env)
    points, _ = patch_points(case, "cylinder")
    fields = point_fields(case)
    flags = fields["pointFlags"][points].astype(int)
    assert len(points) == 2 * 33
    assert np.sum((flags & SYMMETRY) > 0) == 4
    assert np.all(flags & SECTION_2D) and not np.any(flags & BOUNDARY)
    k1 = fields["pointK1"][points]
    assert np.max(np.abs(k1 * R - 1)) <= 1e-9, np.max(np.abs(k1 * R - 1))
    assert_parallel_matches(case, env, ["-patches", "(cylinder)"])


def test_2D_cylinder_parallel(tmp_path, env):
    """Serial = mpirun -np 2, the cut through the wall's section curves."""
    case = blockMesh_case(
        tmp_path, "cylinder",
        annulus_blockMeshDict(0.5, 2.0, 16, 8, 0.1, "empty", 3), env)
    assert_parallel_matches(case, env, ["-patches", "(cylinder)"])


def periodic_spline_curvature(xy):
    """Signed curvature at the nodes of the periodic cubic spline through
    the closed polygon xy (n x 2), parametrised by chord length."""
    n = len(xy)
    following = np.roll(xy, -1, axis=0)
    h = np.linalg.norm(following - xy, axis=1)   # t[i+1] - t[i]
    # Continuity of the first derivative at every node (second
    # derivatives M as unknowns)
    A = np.zeros((n, n))
    slopes = (following - xy) / h[:, None]
    for i in range(n):
        A[i, i - 1] += h[i - 1]
        A[i, i] += 2 * (h[i - 1] + h[i])
        A[i, (i + 1) % n] += h[i]
    M = np.linalg.solve(A, 6 * (slopes - np.roll(slopes, 1, axis=0)))
    d1 = slopes - h[:, None] * (2 * M + np.roll(M, -1, axis=0)) / 6
    cross = d1[:, 0] * M[:, 1] - d1[:, 1] * M[:, 0]
    return cross / np.linalg.norm(d1, axis=1) ** 3


def section_loop(case, patches):
    """The wall points on the front plane (largest z) of a 2D case, in
    order along the closed section curve."""
    points = read_points(case)
    faces = []
    for patch in patches:
        faces += patch_points(case, patch)[1]
    on_wall = np.unique(np.concatenate(faces))
    front = set(on_wall[points[on_wall, 2] == points[on_wall, 2].max()])
    neighbours = {}
    for f in faces:
        a, b = [p for p in f if p in front]
        neighbours.setdefault(a, []).append(b)
        neighbours.setdefault(b, []).append(a)
    order = [min(front)]
    previous = None
    while True:
        following = [q for q in neighbours[order[-1]] if q != previous][0]
        if following == order[0]:
            break
        previous = order[-1]
        order.append(following)
        assert len(order) <= len(front)
    assert len(order) == len(front)
    return np.array(order), points


def copy_stock_mesh(tutorial_mesh, root, name, env):
    """A case with the polyMesh of a stock tutorial ($FOAM_TUTORIALS),
    uncompressed, and make_case's controlDict."""
    source = os.path.join(env["FOAM_TUTORIALS"], tutorial_mesh)
    assert os.path.isdir(source), f"{source}: the OpenFOAM tree (bin/setup)"
    case = make_case(root, name, surfaces.icosphere(0))
    target = os.path.join(case, "constant", "polyMesh")
    shutil.copytree(source, target)
    for f in os.listdir(target):
        if f.endswith(".gz"):
            run(["gunzip", f], target, env)
    return case


def test_2D_pitzDaily(tmp_path, env):
    """The stock pitzDaily (blockMesh from its dictionary): every wall
    point is section2D; the 8 where the walls end on the inlet and outlet
    are boundary points (with one-sided estimates: all 950 enter the
    constraint, which was 0; 942 with excludeBoundary); K = 0 everywhere,
    also at those 8 (it was 3.9e6); the straight part of the upper wall has
    H = 0 to round-off.  k1 >= k2 holds at section points too:
    one of them is 0 and the other the section's 2 H, k1 on a
    convex and k2 on a concave section (exactly, but at the 8 boundary
    points, whose one-sided H is round-off on the straight walls): at the
    step's concave corner (0, -0.0254) k1 = 0 and k2 = -1604.6 (to 0.1,
    the issue's value), at its convex corner (0, 0) k1 = 2300.1, k2 = 0."""
    case = make_case(tmp_path, "pitzDaily", surfaces.icosphere(0))
    shutil.copy(os.path.join(env["FOAM_TUTORIALS"], "incompressible",
                             "simpleFoam", "pitzDaily", "system",
                             "blockMeshDict"),
                os.path.join(case, "system"))
    run(["blockMesh"], case, env)
    _, out = run(["patchCurvature"], case, env)
    assert "excluded" not in out
    rows, _ = read_dat(dat_file(case))
    assert rows[0]["n(section2D)"] == 950 and rows[0]["n(boundary)"] == 8
    assert rows[0]["nIncludedPoints"] == 950
    assert rows[0]["constraint"] > 0

    shutil.rmtree(os.path.join(case, "postProcessing"))
    run(["patchCurvature", "-excludeBoundary"], case, env)
    rows, _ = read_dat(dat_file(case))
    assert rows[0]["nIncludedPoints"] == 942
    shutil.rmtree(os.path.join(case, "postProcessing"))
    run(["patchCurvature"], case, env)
    fields = point_fields(case)
    upper, _ = patch_points(case, "upperWall")
    lower, _ = patch_points(case, "lowerWall")
    walls = np.union1d(upper, lower)
    assert np.all(fields["pointK"][walls] == 0)
    x = read_points(case)[upper, 0]
    straight = upper[(x > 0.01) & (x < 0.2)]
    assert len(straight) > 20
    assert np.max(np.abs(fields["pointH"][straight])) < 1e-9

    k1, k2, H = (fields[q][walls] for q in ("pointK1", "pointK2", "pointH"))
    assert np.all(k1 >= k2)
    np.testing.assert_allclose(k1 + k2, 2 * H, rtol=1e-12, atol=1e-9)
    # The 8 boundary points take eq. 5.5 of their one-sided H (round-off
    # there, 2e-12, gives k1 = k2 = H); the others are exact
    ring = (fields["pointFlags"][walls].astype(int) & BOUNDARY) == 0
    assert np.count_nonzero(~ring) == 8
    assert np.all(k1[ring] >= 0) and np.all(k2[ring] <= 0)
    assert np.all(k1[ring] * k2[ring] == 0)
    assert np.any(k1 > 1) and np.any(k2 < -1)
    xy = read_points(case)[walls, :2]
    for corner, convex, value in (((0, 0), True, 2300.1),
                                  ((0, -0.0254), False, -1604.6)):
        at = np.linalg.norm(xy - corner, axis=1) < 1e-12
        assert np.count_nonzero(at) == 2      # front and back
        principal, zero = (k1, k2) if convex else (k2, k1)
        assert np.all(zero[at] == 0)
        np.testing.assert_allclose(principal[at], value, atol=0.1)


def spline_comparison(case, patches, trailing_edge_distance):
    """Relative differences of sqrt(total curvature) to the periodic
    spline's curvature at the section points farther from the trailing edge
    (the point of largest x) than the given fraction of the chord; the
    section points in order and the fields."""
    order, points = section_loop(case, patches)
    fields = point_fields(case)
    xy = points[order, :2]
    spline = np.abs(periodic_spline_curvature(xy))
    kappa = np.sqrt(fields["pointTotalCurvature"][order])
    trailing_edge = xy[np.argmax(xy[:, 0])]
    chord = xy[:, 0].max() - xy[:, 0].min()
    away = (np.linalg.norm(xy - trailing_edge, axis=1)
            > trailing_edge_distance * chord)
    return np.abs(kappa - spline)[away] / spline[away], away, order, fields


def test_2D_airfoil_naca0012(tmp_path, env):
    """The naca0012 mesh of the adjoint tutorials (pressure and suction
    walls, 199 faces each, front and back empty): every wall point is
    included and section2D, H > 0 (convex obstacle) away from the trailing
    edge, K = 0; sqrt(total curvature) agrees with the curvature of a
    periodic cubic spline through the section points to 0.2 % (median) at
    the points farther than 5 % of the chord from the trailing edge (the
    issue's requirement; measured 0.03 %; the largest difference, 2.5 %,
    is at the leading edge where the curvature changes fastest)."""
    case = copy_stock_mesh(
        "incompressible/adjointOptimisationFoam/resources/meshes/naca0012/"
        "polyMesh", tmp_path, "naca0012", env)
    run(["patchCurvature", "-patches", "(pressure suction)"], case, env)
    difference, away, order, fields = spline_comparison(
        case, ("pressure", "suction"), 0.05)
    rows, _ = read_dat(dat_file(case))
    assert rows[0]["nIncludedPoints"] == 2 * len(order)
    assert rows[0]["n(section2D)"] == 2 * len(order)
    assert rows[0]["n(boundary)"] == 0 and rows[0]["n(lowValence)"] == 0
    assert rows[0]["constraint"] > 0
    assert away.sum() > 0.9 * len(order)
    assert np.median(difference) <= 2e-3, np.median(difference)
    assert np.all(fields["pointH"][order][away] > 0)
    assert np.all(fields["pointK"][order] == 0)


def test_2D_airfoil2D_tutorial(tmp_path, env):
    """The stock airFoil2D mesh (simpleFoam): every wall point included,
    none boundary, a positive constraint value (was 0: every point was a
    boundary point).  Its coordinates have 6 significant digits and 78
    points per section, so the spline comparison is looser (measured median
    1.05 % beyond 30 % of the chord from the trailing edge; bound 2 %)."""
    case = copy_stock_mesh("incompressible/simpleFoam/airFoil2D/constant/"
                           "polyMesh", tmp_path, "airFoil2D", env)
    run(["patchCurvature", "-patches", "(walls)"], case, env)
    difference, _, order, _ = spline_comparison(case, ("walls",), 0.3)
    rows, _ = read_dat(dat_file(case))
    assert rows[0]["nIncludedPoints"] == 2 * len(order) == 156
    assert rows[0]["n(boundary)"] == 0
    assert rows[0]["constraint"] > 0
    assert np.median(difference) <= 2e-2, np.median(difference)


# ----------------------------------------------------------------------------
# Axisymmetric (wedge patches)
# ----------------------------------------------------------------------------

def wedge_sphere_blockMeshDict(R, R_outer, n_arc, n_radial, angle=5.0):
    """A wedge of 'angle' degrees about the z axis (centre plane y = 0)
    between a sphere of radius R (patch 'sphere', a wall, the fluid
    outside) and one of radius R_outer (patch 'outer'): two blocks from
    pole to equator to pole, their edges on the axis collapsed; the wedge
    planes are the patches 'front' (y > 0) and 'back'."""
    a = np.radians(angle / 2)

    def meridian(r, theta, side):
        return (r * np.sin(theta) * np.cos(a),
                side * r * np.sin(theta) * np.sin(a), r * np.cos(theta))

    vertices = [(0, 0, -R), (0, 0, -R_outer),
                meridian(R_outer, np.pi / 2, -1), meridian(R, np.pi / 2, -1),
                meridian(R_outer, np.pi / 2, 1), meridian(R, np.pi / 2, 1),
                (0, 0, R_outer), (0, 0, R)]
    arcs = [(0, 3, R, 0.75 * np.pi, -1), (0, 5, R, 0.75 * np.pi, 1),
            (1, 2, R_outer, 0.75 * np.pi, -1),
            (1, 4, R_outer, 0.75 * np.pi, 1),
            (3, 7, R, 0.25 * np.pi, -1), (5, 7, R, 0.25 * np.pi, 1),
            (2, 6, R_outer, 0.25 * np.pi, -1),
            (4, 6, R_outer, 0.25 * np.pi, 1)]
    fmt = "({:.17g} {:.17g} {:.17g})"
    return f"""
scale 1;
vertices
(
{chr(10).join("    " + fmt.format(*p) for p in vertices)}
);
blocks
(
    hex (0 1 4 5 0 1 2 3) ({n_radial} {n_arc} 1) simpleGrading (1 1 1)
    hex (5 4 6 7 3 2 6 7) ({n_radial} {n_arc} 1) simpleGrading (1 1 1)
);
edges
(
{chr(10).join(f"    arc {i} {j} " + fmt.format(*meridian(r, t, side))
              for i, j, r, t, side in arcs)}
);
boundary
(
    sphere {{ type wall; faces ((0 0 3 5) (5 3 7 7)); }}
    outer {{ type patch; faces ((1 4 2 1) (4 6 6 2)); }}
    front {{ type wedge; faces ((0 1 4 5) (5 4 6 7)); }}
    back {{ type wedge; faces ((0 1 2 3) (3 2 6 7)); }}
);
"""


def test_wedge_sphere(tmp_path, env):
    """A sphere of radius R = 0.5 in a 5 degree wedge (32 faces from pole
    to pole): every wall point is axisymmetric, not boundary, included;
    H = 1/R, K = 1/R^2, k1 = k2 = 1/R at every point, poles included
    (the section curvature and normal are exact through points of the
    meridian, and so is the revolution curvature: 1e-9, the round-off of
    blockMesh's arc points; k1 and k2 come from the section, not back from
    H and K through eq. 5.5, whose root would turn round-off at this
    umbilic into 1e-8)."""
    R = 0.5
    case = blockMesh_case(tmp_path, "wedge",
                          wedge_sphere_blockMeshDict(R, 2.0, 16, 6), env)
    run(["patchCurvature", "-patches", "(sphere)"], case, env)
    points, _ = patch_points(case, "sphere")
    assert len(points) == 2 * 31 + 2
    fields = point_fields(case)
    flags = fields["pointFlags"][points].astype(int)
    assert np.all(flags & AXISYMMETRIC)
    assert not np.any(flags & BOUNDARY)
    rows, _ = read_dat(dat_file(case))
    assert rows[0]["nIncludedPoints"] == len(points)
    for name, exact in (("pointH", 1 / R),
                        ("pointK", 1 / R**2),
                        ("pointK1", 1 / R),
                        ("pointK2", 1 / R)):
        error = np.max(np.abs(fields[name][points] / exact - 1))
        assert error <= 1e-9, (name, error)


def test_wedge_axis_moved_with_the_mesh(tmp_path, env):
    """The wedge sphere and, at time 1, the whole mesh translated (across
    the axis too): patchCurvature -time 0,1 gives time 1 the exact values,
    as time 1 alone does.  The surface was built once and kept while its
    points moved, with the wedge axis of time 0, and time 1's revolution
    curvature was about it (H off by up to tens of per cent); a moved axis
    now builds the surface again."""
    from test_sensitivities import write_points
    R = 0.5
    case = blockMesh_case(tmp_path, "wedge",
                          wedge_sphere_blockMeshDict(R, 2.0, 16, 6), env)
    write_points(case, "1", read_points(case) + [0.05, 0.07, 0.03])
    _, out = run(["patchCurvature", "-patches", "(sphere)", "-time", "0,1"],
                 case, env)
    assert "wedge axis moved" in out
    points, _ = patch_points(case, "sphere")
    for time in ("0", "1"):
        fields = point_fields(case, time)
        error = np.max(np.abs(fields["pointH"][points] * R - 1))
        assert error <= 1e-9, (time, error)


def test_wedge_sphere_parallel(tmp_path, env):
    """Serial = mpirun -np 2, cut at the equator (z = 0)."""
    case = blockMesh_case(tmp_path, "wedge",
                          wedge_sphere_blockMeshDict(0.5, 2.0, 16, 6), env)
    assert_parallel_matches(case, env, ["-patches", "(sphere)"],
                            n=(1, 1, 2))


# ----------------------------------------------------------------------------
# Cyclic
# ----------------------------------------------------------------------------

def bumped_channel_blockMeshDict(n_periods, cyclic, L=1.0, W=1.0, n=(12, 3,
                                                                     4)):
    """A channel of n_periods periods of length L in x, from x = 0, width W
    in z, height 1: the wall 'floor' y = A(z) cos(2 pi x/L) with A = 0.05 at
    z = 0, W and 0.15 at z = W/2 (two blocks in z, polyLine edges; the
    interpolation between them bends the floor across too), 'top' and
    'sides' patches, the ends 'left' and 'right' a cyclic pair or
    patches."""
    xs = L * np.arange(n_periods + 1)
    zs = (0.0, W / 2, W)
    amplitude = (0.05, 0.15, 0.05)

    def floor(x, k):
        return amplitude[k] * np.cos(2 * np.pi * x / L)

    index = {}
    vertices = []
    for k, z in enumerate(zs):
        for j in (0, 1):
            for i, x in enumerate(xs):
                index[i, j, k] = len(vertices)
                vertices.append((x, floor(x, k) if j == 0 else 1.0, z))

    def hexa(i, k):
        return [index[i, 0, k], index[i + 1, 0, k], index[i + 1, 1, k],
                index[i, 1, k], index[i, 0, k + 1], index[i + 1, 0, k + 1],
                index[i + 1, 1, k + 1], index[i, 1, k + 1]]

    blocks, edges = [], []
    faces = {name: [] for name in ("floor", "top", "sides", "left",
                                   "right")}
    fmt = "({:.17g} {:.17g} {:.17g})"
    for i in range(n_periods):
        for k in range(2):
            v = hexa(i, k)
            blocks.append(f"hex ({' '.join(map(str, v))}) "
                          f"({n[0]} {n[1]} {n[2]}) simpleGrading (1 1 1)")
            faces["floor"].append((v[0], v[1], v[5], v[4]))
            faces["top"].append((v[3], v[7], v[6], v[2]))
            if k == 0:
                faces["sides"].append((v[0], v[3], v[2], v[1]))
            else:
                faces["sides"].append((v[4], v[5], v[6], v[7]))
            if i == 0:
                faces["left"].append((v[0], v[4], v[7], v[3]))
            if i == n_periods - 1:
                faces["right"].append((v[1], v[2], v[6], v[5]))
        for k in range(3):
            x = np.linspace(xs[i], xs[i + 1], 41)[1:-1]
            samples = " ".join(fmt.format(xx, floor(xx, k), zs[k])
                               for xx in x)
            edges.append(f"polyLine {index[i, 0, k]} {index[i + 1, 0, k]} "
                         f"({samples})")

    def patch(name, patch_type, extra=""):
        listed = " ".join("(" + " ".join(map(str, f)) + ")"
                          for f in faces[name])
        return f"    {name} {{ type {patch_type}; {extra} faces ({listed}); }}"

    if cyclic:
        ends = [patch("left", "cyclic", "neighbourPatch right;"),
                patch("right", "cyclic", "neighbourPatch left;")]
    else:
        ends = [patch("left", "patch"), patch("right", "patch")]
    return f"""
scale 1;
vertices
(
{chr(10).join("    " + fmt.format(*p) for p in vertices)}
);
blocks
(
{chr(10).join("    " + b for b in blocks)}
);
edges
(
{chr(10).join("    " + e for e in edges)}
);
boundary
(
{patch("floor", "wall")}
{patch("top", "patch")}
{patch("sides", "patch")}
{chr(10).join(ends)}
);
"""


def test_rotational_cyclic_2D(tmp_path, env):
    """A quarter of the 2D cylinder between a rotational cyclic pair: the
    points on the cyclic ends (their neighbours' sums rotated by syncTools)
    have k1 = 1/R like the others (1e-9), none is a boundary point."""
    R = 0.5
    case = blockMesh_case(
        tmp_path, "sector",
        annulus_blockMeshDict(R, 2.0, 16, 8, 0.1, "empty", 3, n_blocks=1),
        env)
    run(["patchCurvature", "-patches", "(cylinder)"], case, env)
    points, _ = patch_points(case, "cylinder")
    fields = point_fields(case)
    assert len(points) == 2 * 17
    assert not np.any(fields["pointFlags"][points].astype(int)
                      & BOUNDARY)
    k1 = fields["pointK1"][points]
    assert np.max(np.abs(k1 * R - 1)) <= 1e-9, np.max(np.abs(k1 * R - 1))


def test_cyclic_matches_uncut_wall(tmp_path, env):
    """A floor of one period with the cyclic pair left/right: at its points
    on x = 0 and x = L (coupled copies) the values of the same floor two
    periods long, uncut at x = L (relative 1e-10 of each quantity's largest
    magnitude: the copies differ by a translation's round-off); those
    points are not boundary points but where they meet the sides."""
    cut = blockMesh_case(tmp_path, "cyclic",
                         bumped_channel_blockMeshDict(1, True), env)
    uncut = blockMesh_case(tmp_path, "uncut",
                           bumped_channel_blockMeshDict(2, False), env)
    for case in (cut, uncut):
        run(["patchCurvature", "-patches", "(floor)"], case, env)

    cut_points, _ = patch_points(cut, "floor")
    uncut_points, _ = patch_points(uncut, "floor")
    cut_xyz = read_points(cut)[cut_points]
    uncut_xyz = read_points(uncut)[uncut_points]
    index = by_coordinates(uncut_xyz)
    cut_fields = point_fields(cut)
    uncut_fields = point_fields(uncut)
    for x in (0.0, 1.0):
        on_end = np.isclose(cut_xyz[:, 0], x, atol=1e-12)
        assert on_end.sum() == 2 * 4 + 1
        # The uncut floor's points at x = L (interior there)
        match = [uncut_points[index[tuple(np.round(p + [1.0 - x, 0, 0],
                                                   9))]]
                 for p in cut_xyz[on_end]]
        for name in QUANTITY_FIELDS:
            a = cut_fields[name][cut_points[on_end]]
            b = uncut_fields[name][match]
            scale = np.max(np.abs(uncut_fields[name][uncut_points]))
            assert np.max(np.abs(a - b)) <= 1e-10 * scale, (x, name)
        flags = cut_fields["pointFlags"][
            cut_points[on_end]].astype(int)
        inner = (cut_xyz[on_end, 2] > 0) & (cut_xyz[on_end, 2] < 1)
        assert not np.any(flags[inner] & BOUNDARY)
        assert np.all(flags[~inner] & BOUNDARY)
    # The floor is curved both ways: the test sees K
    assert np.max(np.abs(cut_fields["pointK"][cut_points])) > 0.1


# ----------------------------------------------------------------------------
# Warnings
# ----------------------------------------------------------------------------

def test_warning_when_a_patch_gives_nothing(tmp_path, env):
    """A strip one face wide (the sides of an extruded open saddle) has
    boundary points only: with excludeBoundary one warning says how many
    points are out, by flag, which patch gives none, and that
    includeBoundary lets them in; by default (included) there is no
    warning.  A 2D case whose points all enter has none either."""
    case = make_case(tmp_path, "saddle", surfaces.saddle(8))
    run(["extrudeMesh"], case, env)
    _, out = run(["patchCurvature", "-patches", "(sides)",
                  "-excludeBoundary"], case, env)
    assert out.count("points excluded from the curvature constraint") == 1
    assert "No point of the patches 1(sides) enters it" in out
    assert "includeBoundary yes" in out
    rows, _ = read_dat(dat_file(case))
    assert rows[0]["nIncludedPoints"] == 0

    shutil.rmtree(os.path.join(case, "postProcessing"))
    _, out = run(["patchCurvature", "-patches", "(sides)"], case, env)
    assert "excluded" not in out

    cylinder = blockMesh_case(
        tmp_path, "cylinder",
        annulus_blockMeshDict(0.5, 2.0, 8, 4, 0.1, "empty"), env)
    _, out = run(["patchCurvature", "-patches", "(cylinder)"], cylinder, env)
    assert "excluded" not in out


# ----------------------------------------------------------------------------
# A stock snappyHexMesh case with a symmetry patch
# ----------------------------------------------------------------------------

@pytest.fixture(scope="module")
def wind_around_buildings(tmp_path_factory, env):
    """simpleFoam/windAroundBuildings of the OpenFOAM tutorials, meshed as
    it is (foamcase.snapped_wind_around_buildings)."""
    from foamcase import snapped_wind_around_buildings
    return snapped_wind_around_buildings(
        str(tmp_path_factory.mktemp("wind") / "windAroundBuildings"), env)


def test_windAroundBuildings_parallel(wind_around_buildings, env):
    """The stock tutorial's walls (ground and buildings, cut by the
    symmetry patch frontAndBack) with the default estimator: serial =
    mpirun -np 2 cut along x.  Walking the 3-ring neighbourhoods across the
    symmetry plane once appended an element of the anchor list to the list
    itself; where the append reallocated, the element was read after it was
    freed, and processor 1 of this decomposition died (segfault in
    surfaceNeighbourhoods::walkRings)."""
    assert_parallel_matches(wind_around_buildings, env, [], n=(2, 1, 1))


def test_windAroundBuildings_ground(wind_around_buildings, env):
    """The ground alone: snappyHexMesh leaves heights of round-off on it
    (z of 1e-171), where the default's weight trapped (SIGFPE); it is flat,
    H = K = 0 at its points away from the buildings' creases (those of the
    angle test, which the blend leaves to the cotangent).  At one point
    next to a dented quadrilateral the cotangent's K is 0.025 (its folded
    diagonal), the fits' 0: the blend takes the fit where the fits agree
    exactly (their spread E = 0), as where the cotangent departs from them
    by more than their spread."""
    case = wind_around_buildings
    shutil.rmtree(os.path.join(case, "postProcessing"), ignore_errors=True)
    run(["patchCurvature", "-patches", "(ground)"], case, env)
    rows, _ = read_dat(dat_file(case))
    assert np.isfinite(rows[0]["constraint"])
    fields = point_fields(case)
    ground, _ = patch_points(case, "ground")
    creases = (fields["pointFlags"][ground].astype(int) & FEATURE) != 0
    flat = ground[~creases]
    assert len(flat) > 0.9 * len(ground)
    assert np.abs(fields["pointH"][flat]).max() < 1e-10
    assert np.abs(fields["pointK"][flat]).max() < 1e-10


def test_windAroundBuildings_collinear_corners(wind_around_buildings, env):
    """At the buildings' corners snappyHexMesh leaves quadrilaterals with
    three points on a line: one of the thesis's two triangulations has a
    zero-area triangle, and the cotangent flags their points degenerate
    (23 here) and leaves them out.  The default takes the fit there (it
    needs no triangle): no point is degenerate and all but the hanging
    nodes are in the constraint."""
    case = wind_around_buildings
    counts = {}
    for options in ([], ["-scheme", "voronoi"]):
        shutil.rmtree(os.path.join(case, "postProcessing"),
                      ignore_errors=True)
        run(["patchCurvature", "-noWriteFields", *options], case, env)
        rows, _ = read_dat(dat_file(case))
        counts[bool(options)] = rows[0]
    assert counts[True]["n(degenerate)"] > 0
    assert counts[False]["n(degenerate)"] == 0
    assert counts[False]["nIncludedPoints"] > counts[True]["nIncludedPoints"]
    assert np.isfinite(counts[False]["constraint"])
