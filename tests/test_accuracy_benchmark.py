# SPDX-License-Identifier: GPL-3.0-or-later
"""The accuracy benchmark (tests/benchmarks/accuracy) in short form.

The benchmark compares libcurvature with its peers on the same meshes;
its numbers mean something only if every peer is wired with the project's
sign convention and units, every row asked for is there, and the
constraint value it compares is the library's aggregate.  Checked here on
the smallest meshes that show it (about 20 s):

- on the unit icosphere of 2562 points, every estimator's RMS relative
  error of H is below 6 % (the worst peer measured there, trimesh's
  measures over a ball of radius 2h, is 4.1 % off, libigl's quadric over
  5 rings 2.7 %; a flipped sign is 200 % off, a 2H 100 %, an H/2 50 %),
  and of K below 15 % where it gives K (trimesh 10.8 %, libigl's quadric
  5.5 %; K without its area normalisation is off by orders of magnitude);
- on a gmsh torus of 2423 points, where the curvature varies from point
  to point, every estimator's RMS error of H is below 0.1 and of K below
  0.15 (the worst, libigl's quadric, 0.070 and 0.100; the jet fitting
  written in the order of first use in the faces instead of the file's
  was 0.27 in H): each estimator's values are those of the file's points
  in the file's order;
- the table has a row per (mesh, estimator) asked for, the open saddle a
  row of its boundary points alone, a section only libcurvature and faMesh;
- the aggregate of the benchmark gives the constraint value the utility
  prints from the same point values (to 1e-12, relative: the same eqs. 6.1
  and 6.2 summed in another order), and the exact constraint of a regular
  icosahedron inscribed in a sphere of radius R, whose 20 faces are equal,
  is 2/R^2 20^(-2/3) (1e-12);
- the sections, where libcurvature is exact through points on the circle
  and the meridian (tests/test_patchEdges.py), read back H = 1/(2R) and
  1/R to 1e-9, so their fields are the wall's points in order;
- the split (meshes.TUNING, meshes.HELD_OUT) is a partition of the
  families with a mesh of each kind in each half, --split runs one half,
  the held-out targets divide by the best 2- or 3-ring jet configuration
  per measure, and doc/accuracy.md's held-out table is what the stored
  results give;
- the ellipsoid's exact curvature is that of its level sets' normal, and
  its closest point brings points moved off it back;
- the families added with the split build at their coarsest level (the
  snapped ones within the STL's sag of the analytic surface, the CAD-like
  ones closed, outward, with the aspect ratios their titles give), and
  the default and the jet fitting give finite errors on them, that of H
  below 0.3 (a flipped sign is off by twice |H|: RMS 0.96 on the CAD-like
  torus, 2.4 on the snapped one, 2 relative on the ellipsoids); these
  take another minute, most of it snappyHexMesh on the STLs.
"""

import os
import sys

import numpy as np
import pytest

TESTS_DIR = os.path.dirname(os.path.abspath(__file__))
BENCHMARK_DIR = os.path.join(TESTS_DIR, "benchmarks", "accuracy")
for path in (TESTS_DIR, BENCHMARK_DIR):
    if path not in sys.path:
        sys.path.insert(0, path)

import surfaces  # noqa: E402
import meshes  # noqa: E402
import metrics  # noqa: E402
import estimators  # noqa: E402
import run as benchmark  # noqa: E402

#: RMS relative error of H every estimator must meet on the 2562-point
#: unit icosphere
H_TOLERANCE = 0.06
#: The same of K where an estimator gives K
K_TOLERANCE = 0.15

#: RMS errors of H and K every estimator must meet on the torus
TORUS_H_TOLERANCE = 0.1
TORUS_K_TOLERANCE = 0.15

#: The estimators the sphere run asks for: every libcurvature option set
#: and one of each peer's kinds
SPHERE_ESTIMATORS = ("libcurvature *,VTK*,libigl*,trimesh*,MeshLab*,"
                     "CGAL*,OpenFOAM faMesh")


@pytest.fixture(scope="module")
def sphere_run(tmp_path_factory, env):  # env: fails unless sourced
    """The benchmark on sphere-ico level 2 (2562 points), one repetition."""
    out = tmp_path_factory.mktemp("accuracy-sphere")
    return benchmark.main(["--levels", "2", "--meshes", "sphere-ico",
                           "--estimators", SPHERE_ESTIMATORS, "--repeat", "1",
                           "--no-plot", "--out", str(out)]), out


@pytest.fixture(scope="module")
def torus_run(tmp_path_factory, env):
    """The benchmark on torus-frontal level 1 (2423 points)."""
    out = tmp_path_factory.mktemp("accuracy-torus")
    return benchmark.main(["--levels", "1", "--meshes", "torus-frontal",
                           "--estimators", SPHERE_ESTIMATORS, "--repeat", "1",
                           "--no-plot", "--out", str(out)]), out


@pytest.fixture(scope="module")
def open_run(tmp_path_factory, env):
    """The short form on the open saddle and the two sections."""
    out = tmp_path_factory.mktemp("accuracy-open")
    return benchmark.main(["--short", "--meshes",
                           "saddle,section-2D,section-wedge",
                           "--estimators", "libcurvature voronoi,VTK*,"
                           "OpenFOAM faMesh", "--no-plot",
                           "--out", str(out)]), out


def records(data, **match):
    return [r for r in data["records"]
            if all(r[k] == v for k, v in match.items())]


def test_every_estimator_ran(sphere_run):
    """Nothing asked for is missing or failed: libcurvature's option sets
    (estimators.conf and the schemes its help lists), each peer, and the
    jet fitting's 12 configurations with the best and the best per
    degree."""
    data, _ = sphere_run
    assert not data["unavailable"], data["unavailable"]
    assert not data["failures"], data["failures"]
    names = {r["estimator"] for r in data["records"]}
    for scheme in ("barycentric", "voronoi", "correctedVoronoi", "GAC",
                   "SGAC", "default"):
        assert f"libcurvature {scheme}" in names
    for peer in ("VTK vtkCurvatures", "libigl cotangent", "libigl quadric",
                 "trimesh measures (r = 2h)", "MeshLab quadric fitting",
                 "MeshLab discrete", "OpenFOAM faMesh",
                 "CGAL jet fitting, best", "CGAL jet fitting, degree 2",
                 "CGAL jet fitting, degree 4"):
        assert peer in names, peer
    jets = [r for r in data["records"] if r["estimator"].startswith("CGAL "
                                                                   "jet d")]
    assert len(jets) == 12
    best = records(data, estimator="CGAL jet fitting, best")[0]
    assert best["total"]["rmse"] == min(r["total"]["rmse"] for r in jets
                                        if r["n_failed"] == 0)


def test_peers_sign_and_units(sphere_run):
    """Every estimator's H on the unit sphere (outward normals, H = +1):
    RMS relative error below H_TOLERANCE; its K, where it gives one,
    below K_TOLERANCE.  The jet fitting by its best configuration and its
    best per degree (over 1 ring, degrees 3 and 4 have too few points)."""
    data, _ = sphere_run
    rows = [r for r in records(data, family="sphere-ico", row="interior")
            if not r["estimator"].startswith("CGAL jet d")]
    # libcurvature's option sets (the help's schemes and estimators), six
    # Python peers, four CGAL rows, faMesh
    n_libcurvature = len(estimators.libcurvature_option_sets())
    assert n_libcurvature >= 6
    assert len(rows) == n_libcurvature + 6 + 4 + 1
    for r in rows:
        assert r["H"]["norm"] == "r"
        assert r["H"]["rmse"] < H_TOLERANCE, (r["estimator"], r["H"])
        if "K" in r:
            assert r["K"]["rmse"] < K_TOLERANCE, (r["estimator"], r["K"])


def test_peers_in_file_order(torus_run):
    """Every estimator's H and K on the torus within TORUS_H_TOLERANCE
    and TORUS_K_TOLERANCE (absolute: both vanish somewhere on it)."""
    data, _ = torus_run
    assert not data["failures"], data["failures"]
    rows = [r for r in records(data, family="torus-frontal", row="interior")
            if not r["estimator"].startswith("CGAL jet d")]
    # libcurvature's option sets (the help's schemes and estimators), six
    # Python peers, four CGAL rows, faMesh
    n_libcurvature = len(estimators.libcurvature_option_sets())
    assert n_libcurvature >= 6
    assert len(rows) == n_libcurvature + 6 + 4 + 1
    for r in rows:
        assert r["H"]["norm"] == "a"
        assert r["H"]["rmse"] < TORUS_H_TOLERANCE, (r["estimator"], r["H"])
        if "K" in r:
            assert r["K"]["rmse"] < TORUS_K_TOLERANCE, (r["estimator"],
                                                        r["K"])


def test_table_rows(sphere_run, open_run):
    """The markdown has a row per (mesh, estimator) asked for, the saddle
    a boundary row, the sections only libcurvature and faMesh."""
    for data, out in (sphere_run, open_run):
        with open(os.path.join(out, "table.md")) as f:
            table = f.read()
        assert os.path.exists(os.path.join(out, "results.json"))
        for family, row, name in {(r["family"], r["row"], r["estimator"])
                                  for r in data["records"]
                                  if ", " in r["estimator"]
                                  or r["group"] == r["estimator"]}:
            title = data["meshes"][family]["title"]
            if row == "boundary":
                title += ", boundary points"
            assert f"| {title} | {name}" in table, (title, name)
    data, _ = open_run
    saddle = {r["estimator"] for r in records(data, family="saddle",
                                              row="boundary")}
    assert saddle == {"libcurvature voronoi", "VTK vtkCurvatures",
                      "OpenFOAM faMesh"}
    for section in ("section-2D", "section-wedge"):
        assert {r["estimator"] for r in records(data, family=section)} == {
            "libcurvature voronoi", "OpenFOAM faMesh"}


def test_aggregate_is_the_library_s(sphere_run):
    """The benchmark's aggregate of libcurvature's point values equals the
    constraint value the utility prints (1e-12 relative)."""
    data, _ = sphere_run
    rows = [r for r in data["records"]
            if r["estimator"].startswith("libcurvature")]
    assert rows
    for r in rows:
        assert r["constraint"] == pytest.approx(r["printed_constraint"],
                                                rel=1e-12)


@pytest.mark.parametrize("R", [1.0, 2.5])
def test_exact_constraint_of_a_sphere(R):
    """The regular icosahedron inscribed in a sphere of radius R: 20 equal
    faces, total curvature 2/R^2 at every point, so each face value is
    2/R^2 / 20 and f_3 = 2/R^2 20^(-2/3)."""
    mesh = surfaces.icosphere(0, R)
    total = meshes.BY_KEY["sphere-ico"].exact(mesh.points)["total"]
    assert np.allclose(total, 2.0), "the family's sphere has R = 1"
    total = surfaces.sphere_curvature(mesh.points, R)["total"]
    value = metrics.constraint_value(mesh.points, mesh.faces, total)
    assert value == pytest.approx(2.0 / R ** 2 * 20 ** (-2.0 / 3.0),
                                  rel=1e-12)


def test_sections_read_back(open_run):
    """patchCurvature's fields on the sections are the wall's points:
    H = 1/(2R) on the 2D cylinder and 1/R on the wedge sphere to 1e-9."""
    data, _ = open_run
    for family in ("section-2D", "section-wedge"):
        r = records(data, family=family, estimator="libcurvature voronoi")[0]
        assert r["H"]["norm"] == "r"
        assert r["H"]["max"] < 1e-9, (family, r["H"])


def test_merge_replaces_what_was_rerun():
    """--merge: a rerun's records replace the earlier ones of the same
    mesh, level, row and estimator, its failures those of what it ran;
    every other record and failure stays."""
    def record(family, level, estimator, rmse):
        return {"family": family, "level": level, "row": "interior",
                "estimator": estimator, "group": estimator,
                "total": {"rmse": rmse}}
    earlier = {
        "command": "run", "date": "d0", "meshes": {"a": {}, "b": {}},
        "records": [record("a", 0, "x", 1.0), record("a", 1, "x", 2.0),
                    record("a", 0, "y", 3.0), record("b", 0, "x", 4.0)],
        "failures": [{"family": "b", "level": 1, "estimator": "x"},
                     {"family": "b", "level": 1, "estimator": "y"}]}
    later = {
        "command": "run --estimators x", "date": "d1", "meshes": {"b": {}},
        "records": [record("a", 1, "x", 5.0), record("b", 1, "x", 6.0)],
        "failures": []}
    data = benchmark.merged(earlier, later)
    rmse = {(r["family"], r["level"], r["estimator"]): r["total"]["rmse"]
            for r in data["records"]}
    assert rmse == {("a", 0, "x"): 1.0, ("a", 1, "x"): 5.0,
                    ("a", 0, "y"): 3.0, ("b", 0, "x"): 4.0,
                    ("b", 1, "x"): 6.0}
    assert data["failures"] == [{"family": "b", "level": 1,
                                 "estimator": "y"}]
    assert "run --estimators x" in data["command"]
    assert set(data["meshes"]) == {"a", "b"}


def test_peers_ahead_of_the_default():
    """behind(): a peer is listed where it is ahead of the default in any
    error at a level above the coarsest, with its ratio at the finest;
    a lead at the coarsest level alone, a single jet configuration and
    libcurvature's own option sets are not listed, and errors below
    round-off are equal."""
    def record(family, level, estimator, H, total):
        return {"family": family, "level": level, "row": "interior",
                "estimator": estimator, "group": estimator,
                "H": {"rmse": H, "max": 2 * H},
                "total": {"rmse": total, "max": 2 * total}}
    levels = [{"level": n} for n in (0, 1, 2)]
    data = {"meshes": {"a": {"title": "mesh a", "levels": levels},
                       "b": {"title": "mesh b", "levels": levels}},
            "records": []}
    for n in (0, 1, 2):
        data["records"] += [
            record("a", n, benchmark.DEFAULT, 1.0, 1.0),
            record("a", n, "peer ahead in H", 0.5, 2.0),
            record("a", n, "libcurvature fitted", 0.1, 0.1),
            record("b", n, benchmark.DEFAULT, 1e-14, 1.0),
            record("b", n, "peer at round-off", 1e-15, 2.0),
            record("b", n, "peer ahead at level 1", 1.0,
                   0.5 if n == 1 else 2.0),
            record("b", n, "peer ahead at level 0", 1.0,
                   0.5 if n == 0 else 2.0)]
    single = record("a", 2, "CGAL jet d2 r1", 0.1, 0.1)
    single["group"] = "CGAL jet fitting"
    data["records"].append(single)
    rows = [line for line in benchmark.behind(data).splitlines()[2:]]
    assert rows == [
        "| mesh a | peer ahead in H | H rmse 0.5, H max 0.5 | 1, 2 |",
        "| mesh b | peer ahead at level 1 | - | 1 |"]


# ----------------------------------------------------------------------------
# The split and the families added with it (issue 30)
# ----------------------------------------------------------------------------

#: The families added with the split
NEW_FAMILIES = ("snapped-ellipsoid", "snapped-torus", "snapped-torus-noise0.1",
                "snapped-torus-noise1", "torus-cad", "ellipsoid-cad",
                "snapped-torus-faceted")


def test_workdir_is_reusable(tmp_path, env):
    """A second run into the same --workdir makes its meshes again: the
    case-made ones (blockMesh's cube-sphere copies the stock tutorial into
    the level's directory) failed there with "File exists"."""
    work = str(tmp_path / "work")
    for run in ("first", "second"):
        data = benchmark.main(["--short", "--meshes", "sphere-cube",
                               "--estimators", "libcurvature default",
                               "--no-plot", "--workdir", work,
                               "--out", str(tmp_path / run)])
        assert not data["failures"], (run, data["failures"])
        assert records(data, family="sphere-cube",
                       estimator=benchmark.DEFAULT), run


def test_failed_mesh_keeps_the_run(tmp_path, env, monkeypatch):
    """A family whose every mesh fails is a failure of the run's results,
    and the report of the others is still written (the summary took the
    largest of no levels)."""
    def fails(level, workdir):
        raise RuntimeError("mesher failed")
    monkeypatch.setattr(meshes.BY_KEY["sphere-cube"], "make", fails)
    data = benchmark.main(["--short", "--meshes", "sphere-cube,sphere-ico",
                           "--estimators", "libcurvature default",
                           "--no-plot", "--out", str(tmp_path)])
    assert {f["family"] for f in data["failures"]} == {"sphere-cube"}
    assert records(data, family="sphere-ico", estimator=benchmark.DEFAULT)
    assert (tmp_path / "table.md").exists()


@pytest.mark.unit
def test_split_is_a_partition():
    """Every family is in exactly one half, each half names only
    families, and each half has a snapped wall, an open surface, a noisy
    mesh, a sphere and a torus, a CAD-like tessellation and a section;
    --split selects its half."""
    keys = [f.key for f in meshes.FAMILIES]
    assert len(set(keys)) == len(keys)
    tuning, held_out = meshes.TUNING, meshes.HELD_OUT
    assert len(set(tuning)) == len(tuning)
    assert len(set(held_out)) == len(held_out)
    assert not set(tuning) & set(held_out), set(tuning) & set(held_out)
    assert set(tuning) | set(held_out) == set(keys), (
        set(keys) ^ (set(tuning) | set(held_out)))
    assert set(meshes.SPLIT) == {"tuning", "heldout"}
    for half in (tuning, held_out):
        families = [meshes.BY_KEY[k] for k in half]
        assert any(not f.closed and not f.section for f in families), half
        assert any(f.section for f in families), half
        for kind in ("snapped", "noise", "sphere", "torus", "cad"):
            assert any(kind in f.key for f in families), (kind, half)
    for name, half in meshes.SPLIT.items():
        assert [f.key for f in benchmark.selected_families(None, name)] == [
            k for k in keys if k in half]
    assert [f.key for f in benchmark.selected_families("torus-*",
                                                       "heldout")] == [
        k for k in keys if k.startswith("torus-") and k in held_out]
    assert set(NEW_FAMILIES) <= set(keys)


@pytest.mark.unit
def test_heldout_targets_divide_by_the_best_jet():
    """heldout_targets: each measure over the lowest of the 2- and 3-ring
    jet configurations of degree 2-4 that fit every point (not 1 or 4
    rings, not one that failed somewhere), at the finest level; met where
    all four are at most 0.8; the levels above the coarsest where one is
    above it."""
    def record(level, estimator, error, config=None, failed=0):
        r = {"family": "torus-delaunay", "level": level, "row": "interior",
             "estimator": estimator, "group": estimator, "n": 10,
             "n_failed": failed,
             "H": {"rmse": error, "max": 2 * error},
             "total": {"rmse": error, "max": 4 * error}}
        if config:
            r["group"] = estimators.CgalJet.name
            r["config"] = {"degree": config[0], "rings": config[1]}
        return r
    data = {"meshes": {"torus-delaunay": {
        "title": "mesh", "levels": [{"level": n} for n in (0, 1, 2)]}},
        "records": []}
    for n in (0, 1, 2):
        data["records"] += [
            record(n, benchmark.DEFAULT, 1.0),
            record(n, "CGAL jet d2 r2", 2.0, (2, 2)),
            record(n, "CGAL jet d4 r3", 1.0 if n == 1 else 1.5, (4, 3)),
            # Lower, but not among the targets' configurations
            record(n, "CGAL jet d2 r1", 0.1, (2, 1)),
            record(n, "CGAL jet d4 r4", 0.1, (4, 4)),
            record(n, "CGAL jet d3 r2", 0.1, (3, 2), failed=1)]
    rows = benchmark.heldout_targets(data).splitlines()[2:]
    cell = "0.67 (d4 r3)"
    assert rows == [f"| mesh | {cell} | {cell} | {cell} | {cell} | met "
                    "(H rmse 0.667) | 1 |"]
    data["records"][0]["H"]["max"] = 5.0    # the coarsest level: not counted
    assert benchmark.heldout_targets(data).splitlines()[2:] == rows

    # --judge: another option set's records, the default's ignored
    default = benchmark.DEFAULT
    for r in data["records"]:
        if r["estimator"] == default:
            r.update(estimator="libcurvature d5", group="libcurvature d5")
    assert "| - | - | - | - | not run |" in benchmark.heldout_targets(data)
    try:
        benchmark.judge("libcurvature d5")
        assert benchmark.DEFAULT == "libcurvature d5" \
            and "libcurvature d5" in benchmark.SUMMARY
        judged = benchmark.heldout_targets(data).splitlines()[2:]
    finally:
        benchmark.judge(default)
    assert judged == rows, judged


@pytest.mark.unit
def test_doc_heldout_table_is_the_stored_results():
    """doc/accuracy.md's held-out tables are heldout_targets and the κ
    matrix of the stored results' held-out half (results/results.json),
    row by row, a row for every held-out family."""
    import json
    with open(os.path.join(BENCHMARK_DIR, "results", "results.json")) as f:
        data = json.load(f)
    held_out = benchmark.subset(data, meshes.HELD_OUT)
    rows = []
    for table in (benchmark.heldout_targets(held_out),
                  benchmark.matrix(held_out, "total")):
        lines = [line for line in table.splitlines()
                 if line.startswith("| ")]
        assert len(lines) == len(meshes.HELD_OUT) + 1, lines
        rows += lines
    with open(os.path.join(TESTS_DIR, "..", "doc", "accuracy.md")) as f:
        doc = f.read()
    missing = [row for row in rows if row not in doc]
    assert not missing, "doc/accuracy.md out of date:\n" + "\n".join(missing)


@pytest.mark.unit
def test_ellipsoid_reference():
    """meshes.ellipsoid_curvature against the unit normal n = g / |g| of
    the ellipsoid's level sets (g = (x/a^2, y/b^2, z/c^2)) by central
    differences, at random points on it: H = div(n) / 2 and K the
    determinant of dn on the tangent plane (1e-7); and points moved off
    it along n come back to where they were (ellipsoid_closest, 1e-12)."""
    axes = np.array(meshes.ELLIPSOID_AXES)
    rng = np.random.default_rng(3)
    theta = np.arccos(rng.uniform(-1.0, 1.0, 100))
    x = meshes.ellipsoid_points(theta, rng.uniform(0.0, 2.0 * np.pi, 100))

    def normal(p):
        g = p / axes ** 2
        return g / np.linalg.norm(g, axis=-1, keepdims=True)
    step = 1e-5
    # dn[k, j, i]: d n_j / d x_i at point k
    dn = np.stack([(normal(x + step * e) - normal(x - step * e)) / (2 * step)
                   for e in np.eye(3)], axis=-1)
    exact = meshes.ellipsoid_curvature(x)
    assert np.allclose(0.5 * np.trace(dn, axis1=1, axis2=2), exact["H"],
                       rtol=0, atol=1e-7)
    for k in range(len(x)):
        n = normal(x[k])
        t1 = np.cross(n, [0.3, 0.5, 0.7])
        t1 /= np.linalg.norm(t1)
        t = np.column_stack([t1, np.cross(n, t1)])
        assert np.linalg.det(t.T @ dn[k] @ t) == pytest.approx(
            exact["K"][k], abs=1e-7)
    assert (exact["k1"] > exact["k2"]).all()
    off = x + rng.uniform(-3e-3, 3e-3, (len(x), 1)) * normal(x)
    assert np.abs(meshes.ellipsoid_closest(off) - x).max() < 1e-12


@pytest.mark.unit
@pytest.mark.parametrize("key", ["torus-cad", "ellipsoid-cad"])
def test_cad_like_meshes(key):
    """The CAD-like tessellations at their coarsest and finest levels:
    closed, triangles facing outward, points on the surface, the aspect
    ratios of their titles (6-36 and 7-110, to the rounding)."""
    family = meshes.BY_KEY[key]
    low, high = map(float, family.title.split("aspect ")[1].rstrip(")")
                    .split("-"))
    for level in (0, 3):
        mesh = family.make(level, None).mesh
        assert not mesh.boundary_points().any()
        centres, normals = mesh.face_centres(), mesh.face_normals()
        if key == "torus-cad":
            import make_meshes
            outward = make_meshes.torus_outward(centres, 2.0)
            on = meshes.torus_closest(mesh.points, 2.0, 1.0)
        else:
            outward = centres
            on = meshes.ellipsoid_closest(mesh.points)
        assert (np.einsum("ij,ij->i", normals, outward) > 0).all()
        assert np.abs(on - mesh.points).max() < 1e-12
        aspect = meshes.aspect_ratios(mesh)
        assert low - 0.5 <= aspect.min() and aspect.max() <= high + 0.5, (
            level, aspect.min(), aspect.max())
        assert np.median(aspect) > 10


@pytest.fixture(scope="module")
def new_run(tmp_path_factory, env):
    """The short form on the families added with the split: their
    coarsest level, the default and the jet fitting."""
    out = tmp_path_factory.mktemp("accuracy-new")
    return benchmark.main(["--short", "--meshes", ",".join(NEW_FAMILIES),
                           "--estimators", "libcurvature default,CGAL*",
                           "--no-plot", "--out", str(out)]), out


def test_new_families_build(new_run):
    """Each new family builds at level 0; the snapped walls lie within
    the STL's sag (meshes.STL_GRID: below 1.2e-5, 1e-3 of the edge) of the
    analytic surface; the default and every jet configuration that fits
    every point give finite errors of H, K and κ, the default's H RMSE
    below 0.3."""
    data, _ = new_run
    assert not data["failures"], data["failures"]
    assert not data["unavailable"], data["unavailable"]
    for key in NEW_FAMILIES:
        assert [n["level"] for n in data["meshes"][key]["levels"]] == [0]
        rows = records(data, family=key, level=0, row="interior")
        names = {r["estimator"] for r in rows}
        assert {benchmark.DEFAULT, benchmark.CGAL_BEST} <= names, names
        for r in rows:
            if r.get("n_failed", 0):
                continue
            assert r["n"] == data["meshes"][key]["levels"][0]["points"]
            for q in ("H", "K", "total"):
                assert np.isfinite([r[q]["rmse"], r[q]["max"]]).all(), (
                    key, r["estimator"], q, r[q])
        default = records(data, family=key, estimator=benchmark.DEFAULT)[0]
        assert default["H"]["rmse"] < 0.3, (key, default["H"])
    for kind, closest in (("ellipsoid", meshes.ellipsoid_closest),
                          ("torus", lambda p: meshes.torus_closest(
                              p, *meshes.SNAPPED_TORUS))):
        mesh = meshes.snapped_stl(0, None, kind)    # made by the run
        distance = np.linalg.norm(closest(mesh.points) - mesh.points, axis=1)
        h = meshes.mean_edge_length(mesh.points, mesh.faces)
        assert distance.max() < 1e-3 * h, (kind, distance.max(), h)
        # Snapped: polygons of hanging nodes beside the quads
        assert max(len(f) for f in mesh.faces) > 4
    # The faceted torus: its points on the coarse STL's facets, off the
    # torus by up to their sag r (1 - cos(pi/36)) (+1 % for the outer
    # facets' sag around the axis), and well off it somewhere (points on
    # the torus itself would not be a faceted wall)
    mesh = meshes.snapped_stl(0, None, "facetedTorus")
    R, r = meshes.SNAPPED_TORUS
    distance = np.linalg.norm(meshes.torus_closest(mesh.points, R, r)
                              - mesh.points, axis=1)
    n_tube, n_axis = meshes.FACETED_GRID
    sag = r * (1 - np.cos(np.pi / n_tube)) + (R + r) * (
        1 - np.cos(np.pi / n_axis))
    assert distance.max() < 1.01 * sag, (distance.max(), sag)
    assert distance.max() > 0.5 * sag, (distance.max(), sag)
