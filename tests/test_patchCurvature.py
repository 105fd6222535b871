# SPDX-License-Identifier: GPL-3.0-or-later
"""The patchCurvature function object and utility on OpenFOAM cases.

Each case is a one-layer mesh extruded (extrudeMesh) from an OBJ surface of
tests/surfaces, so that its patch ``originalPatch`` is exactly the surface,
with the fluid on the side the file's normals point to.  The patch normals
point out of the fluid, so the patch convention gives the same H as
surfaceCurvature on the OBJ file.

Checked here:
- the utility gives the numbers of surfaceCurvature on the same surface
  (constraint value and nodal fields);
- decomposed runs (mpirun -np 2 and -np 3, simple decomposition) give the
  serial constraint value, statistics, face and point fields (relative
  difference <= 1e-10);
- the function object through postProcess -func (the etc/caseDicts
  template) and through a controlDict functions entry;
- bad configurations stop with a message listing the valid choices.

Runs with the environment of etc/bashrc (sourced here if patchCurvature is
not on PATH) after ./Allwmake.
"""

import os
import re
import shutil
import sys

import numpy as np
import pytest

TESTS_DIR = os.path.dirname(os.path.abspath(__file__))
REPO_DIR = os.path.dirname(TESTS_DIR)
if TESTS_DIR not in sys.path:
    sys.path.insert(0, TESTS_DIR)

import surfaces  # noqa: E402
from foamcase import (  # noqa: E402
    FOAM_HEADER, PARALLEL_RTOL, assert_rows_agree, dat_file, decompose,
    decompose_by_hand, extruded_case, make_case, mpirun, read_boundary, read_dat,
    read_internal_field, read_label_list, read_patch_field, read_points,
    rel_diff, run, surface_curvature, write_dict, write_flow_fields)

QUANTITIES = ("H", "K", "k1", "k2", "totalCurvature")
#: Fields of the patchCurvature utility (its function object's name
#: scopes them: <name>:<quantity>)
FACE_FIELDS = tuple("patchCurvature:" + q for q in (
    "H", "K", "k1", "k2", "totalCurvature", "normalisedTotalCurvature",
    "flags", "included"))
POINT_FIELDS = tuple("patchCurvature:" + q for q in (
    "pointH", "pointK", "pointK1", "pointK2", "pointTotalCurvature",
    "pointFlags"))

# ----------------------------------------------------------------------------
# Tests
# ----------------------------------------------------------------------------

SURFACES = {
    "sphere": lambda: surfaces.icosphere(2),
    "torusQuads": lambda: surfaces.torus_quads(16, 10),
    "saddle": lambda: surfaces.saddle(8),
}


@pytest.mark.parametrize("surface", sorted(SURFACES))
def test_utility_matches_surfaceCurvature(tmp_path, env, surface):
    """Same constraint value and nodal fields as surfaceCurvature."""
    mesh = SURFACES[surface]()
    case = extruded_case(tmp_path, surface, mesh, env)
    run(["patchCurvature", "-patches", "(originalPatch)"], case, env)

    rows, _ = read_dat(dat_file(case))
    value, csv = surface_curvature(case, env)
    assert len(rows) == 1
    # surfaceCurvature prints 12 significant digits
    assert rows[0]["constraint"] == pytest.approx(value, rel=1e-10)

    # Nodal values, matched by coordinates
    points = read_points(case)
    key = {tuple(np.round(p, 9)): i for i, p in enumerate(points)}
    index = np.array([key[tuple(np.round(p, 9))] for p in csv[:, :3]])
    for column, field in enumerate(POINT_FIELDS[:5], start=3):
        values = read_internal_field(os.path.join(case, "0", field),
                                     len(points))
        assert rel_diff(values[index], csv[:, column]) <= 1e-12, field

    if surface == "sphere":
        assert rows[0]["mean(H)"] == pytest.approx(1.0, rel=1e-2)
    if surface == "saddle":
        assert rows[0]["n(boundary)"] > 0


@pytest.mark.parametrize("n", [2, 3])
@pytest.mark.parametrize("surface", ["torusQuads", "saddle"])
def test_parallel_matches_serial(tmp_path, env, surface, n):
    """mpirun -np 2/3 after decomposePar gives the serial results."""
    case = extruded_case(tmp_path, surface, SURFACES[surface](), env)
    options = ["-patches", "(originalPatch)"]
    if surface == "torusQuads":
        # The saddle's boundary points enter by default; the torus has none
        options.append("-excludeBoundary")
    run(["patchCurvature", *options], case, env)
    serial_rows, names = read_dat(dat_file(case))
    serial = {f: read_patch_field(os.path.join(case, "0", f))
              for f in FACE_FIELDS}
    nPoints = len(read_points(case))
    serial_points = {f: read_internal_field(os.path.join(case, "0", f),
                                            nPoints)
                     for f in POINT_FIELDS}

    shutil.rmtree(os.path.join(case, "postProcessing"))
    decompose(case, n, env)
    # Only what the parallel run writes may be reconstructed
    for proc in range(n):
        for f in FACE_FIELDS + POINT_FIELDS:
            path = os.path.join(case, f"processor{proc}", "0", f)
            if os.path.exists(path):
                os.remove(path)
    _, out = run(mpirun(n) + ["patchCurvature", *options, "-parallel"],
                 case, env)
    # Every processor has faces of the patch (else the test is weak)
    for proc in range(n):
        size = len(read_patch_field(
            os.path.join(case, f"processor{proc}", "0",
                         "patchCurvature:H")))
        assert size > 0
    parallel_rows, parallel_names = read_dat(dat_file(case))
    assert parallel_names == names
    assert_rows_agree(serial_rows[0], parallel_rows[0], names)

    run(["reconstructPar", "-withZero"], case, env)
    for f in FACE_FIELDS:
        values = read_patch_field(os.path.join(case, "0", f))
        assert rel_diff(values, serial[f]) <= PARALLEL_RTOL, f
    for f in POINT_FIELDS:
        values = read_internal_field(os.path.join(case, "0", f), nPoints)
        assert rel_diff(values, serial_points[f]) <= PARALLEL_RTOL, f








def patch_points(case, patch="originalPatch"):
    """The mesh point labels of a patch (of a case or a processor
    directory)."""
    nFaces, start = read_boundary(case)[patch]
    with open(os.path.join(case, "constant", "polyMesh", "faces")) as f:
        text = f.read()
    body = text[text.index("}", text.index("FoamFile")) + 1:]
    faces = re.findall(r"\d+\(([^()]*)\)", body)[start:start + nFaces]
    return sorted({int(i) for face in faces for i in face.split()})


def test_parallel_point_marks_on_every_copy(tmp_path, env):
    """pointIncluded and pointAboveLimit are 1 on every processor's copy
    of a point (they were 0 on the copies another processor counts, a
    seam of zeros along the processor boundary after reconstructPar),
    and the counts in the .dat file count each point once."""
    case = extruded_case(tmp_path, "torusQuads", SURFACES["torusQuads"](),
                         env)
    # Every point of the torus is included and above a tiny limit
    options = ["-patches", "(originalPatch)", "-maxTotalCurvature", "1e-6",
               "-fields", "(pointIncluded pointAboveLimit pointH)"]
    run(["patchCurvature", *options], case, env)
    serial_rows, names = read_dat(dat_file(case))
    shutil.rmtree(os.path.join(case, "postProcessing"))
    decompose(case, 2, env)
    run(mpirun(2) + ["patchCurvature", *options, "-parallel"], case, env)
    parallel_rows, _ = read_dat(dat_file(case))
    assert_rows_agree(serial_rows[0], parallel_rows[0], names)

    points = []
    for proc in range(2):
        directory = os.path.join(case, f"processor{proc}")
        wall = patch_points(directory)
        points.append({tuple(np.round(p, 9))
                       for p in read_points(directory)[wall]})
        n = len(read_points(directory))
        for q in ("pointIncluded", "pointAboveLimit"):
            values = read_internal_field(
                os.path.join(directory, "0", f"patchCurvature:{q}"), n)
            assert np.all(values[wall] == 1), (proc, q, values[wall])
    shared = len(points[0] & points[1])
    assert shared > 0       # else the test is weak


@pytest.mark.parametrize("patches", ["(processor)", "(procBoundary0to1)",
                                     "(originalPatc)"])
def test_parallel_patch_errors_list_no_processor_patch(tmp_path, env,
                                                       patches):
    """In parallel a selection of processor patches is "No patch
    matches", as in serial (it was "... have no face"), and the valid
    choices an error lists are those of the serial case: no processor
    patch or group."""
    case = extruded_case(tmp_path, "torusQuads", SURFACES["torusQuads"](),
                         env)
    decompose(case, 2, env)
    code, out = run(mpirun(2) + ["patchCurvature", "-patches", patches,
                                 "-parallel"], case, env, check=False)
    assert code != 0
    assert "No patch matches " + patches[1:-1] in out, out
    valid = [line for line in out.splitlines() if line.startswith("Valid")]
    assert valid and not any("proc" in line for line in valid), valid
    assert any("originalPatch" in line for line in valid), valid


def test_processor_without_patch_faces(tmp_path, env):
    """A processor that holds no face of the selected patches is fine, and
    so is a selected patch with no face anywhere."""
    case = make_case(tmp_path, "torus", surfaces.torus_quads(12, 8),
                     layers=2)
    run(["extrudeMesh"], case, env)
    run(["patchCurvature", "-patches", "(originalPatch)"], case, env)
    serial_rows, _ = read_dat(dat_file(case))
    shutil.rmtree(os.path.join(case, "postProcessing"))

    # Processor 1 gets the cells of the outer layer that touch no face of
    # originalPatch: its part of the patch is empty
    owner = read_label_list(os.path.join(case, "constant", "polyMesh",
                                         "owner"))
    nFaces, start = read_boundary(case)["originalPatch"]
    nCells = owner.max() + 1
    decomposition = np.ones(nCells, dtype=int)
    decomposition[owner[start:start + nFaces]] = 0
    assert 0 < decomposition.sum() < nCells
    decompose_by_hand(case, decomposition, env)

    # 'sides' is a wall patch with no face at all
    run(mpirun(2) + ["patchCurvature", "-patches", "(originalPatch sides)",
                     "-parallel"], case, env)
    assert len(read_patch_field(os.path.join(
        case, "processor1", "0", "patchCurvature:H"))) == 0
    rows, names = read_dat(dat_file(case))
    assert_rows_agree(serial_rows[0], rows[0], names)


@pytest.mark.parametrize("argument, options", [
    ("", []), (",scheme=SGAC", ["-scheme", "SGAC"])])
def test_postProcess_func_template(tmp_path, env, argument, options):
    """postProcess -func 'patchCurvature(patches=(...))' finds the
    template of etc/caseDicts/postProcessing and gives the utility's
    numbers; scheme=SGAC selects the thesis's cotangent, as a scheme entry
    alone does (the template once named the default estimator, and the
    entry was then refused as unknown)."""
    case = extruded_case(tmp_path, "sphere", surfaces.icosphere(2), env)
    run(["patchCurvature", "-patches", "(originalPatch)", *options], case,
        env)
    reference, _ = read_dat(dat_file(case))
    shutil.rmtree(os.path.join(case, "postProcessing"))

    function = f"patchCurvature(patches=(originalPatch){argument})"
    _, out = run(["postProcess", "-func", function], case, env)
    assert "Cannot find functionObject file" not in out
    rows, _ = read_dat(dat_file(case, function))
    assert rows[0]["constraint"] == pytest.approx(
        reference[0]["constraint"], rel=1e-14)
    assert os.path.isfile(os.path.join(case, "0", f"{function}:H"))


def test_postProcess_constant_writes_each_time(tmp_path, env):
    """postProcess -constant: the fields of each time go to that time's
    directory (they were made at the constant time and then all written
    to constant/, each time over the last), and those of a time whose
    mesh moved are that mesh's (the sphere scaled by 2: H halved)."""
    case = extruded_case(tmp_path, "sphere", surfaces.icosphere(2), env)
    points = read_points(case)
    moved = os.path.join(case, "1", "polyMesh")
    os.makedirs(moved)
    with open(os.path.join(moved, "points"), "w") as f:
        f.write("FoamFile\n{\n    version 2.0;\n    format ascii;\n"
                "    class vectorField;\n    location \"1/polyMesh\";\n"
                "    object points;\n}\n\n" + f"{len(points)}\n(\n"
                + "".join("({:.17g} {:.17g} {:.17g})\n".format(*p)
                          for p in 2 * points)
                + ")\n")
    function = "patchCurvature(patches=(originalPatch))"
    run(["postProcess", "-constant", "-func", function], case, env)
    H = {time: read_patch_field(os.path.join(case, time, f"{function}:H"))
         for time in ("constant", "0", "1")}
    assert np.array_equal(H["0"], H["constant"])
    assert np.abs(H["0"]).min() > 0.9
    assert H["1"] == pytest.approx(0.5 * H["0"], rel=1e-12)


def test_controlDict_function_and_results(tmp_path, env):
    """A functions entry of controlDict (the issue's dictionary) run by
    postProcess; the constraint value is a function object result."""
    functions = """
    curvature
    {
        type            patchCurvature;
        libs            (curvature);
        patches         (originalPatch);
        scheme          SGAC;
        p               3;
        aggregate       faces;
        writeFields     yes;
        writeVtk        yes;
        executeControl  timeStep;
        writeControl    writeTime;
    }
"""
    case = extruded_case(tmp_path, "torus", surfaces.torus_quads(16, 10),
                         env, functions)
    _, out = run(["postProcess"], case, env)
    rows, names = read_dat(dat_file(case, "curvature"))
    # The dictionary's scheme and aggregate, the thesis's, selected by name
    value, _ = surface_curvature(case, env, "-scheme", "SGAC",
                                 "-aggregate", "faces")
    assert rows[0]["constraint"] == pytest.approx(value, rel=1e-10)
    assert "constraint value" in out
    assert os.path.isfile(os.path.join(case, "postProcessing", "curvature",
                                       "0", "patchCurvature.vtp"))


BAD = [
    (["-patches", "(noSuchPatch)"], ["noSuchPatch", "originalPatch",
                                     "otherSide"]),
    (["-patches", "(originalPatch)", "-scheme", "noSuchScheme"],
     ["noSuchScheme", "SGAC", "voronoi"]),
    (["-patches", "(originalPatch)", "-p", "0"], ["p"]),
    (["-patches", "(originalPatch)", "-p", "-1"], ["p"]),
    (["-patches", "(originalPatch)", "-aggregate", "edges"],
     ["edges", "faces", "points"]),
    (["-patches", "(originalPatch)", "-estimator", "blended", "-scheme",
      "SGAC"], ["scheme (SGAC)", "estimator is blended", "cotangent",
                "blendedCoeffs"]),
]


@pytest.fixture(scope="module")
def bad_case(tmp_path_factory, env):
    """One extruded case for the configuration errors."""
    return extruded_case(tmp_path_factory.mktemp("bad"), "sphere",
                         surfaces.icosphere(1), env)


@pytest.mark.parametrize("options, words", BAD)
def test_bad_options(bad_case, env, options, words):
    """Bad options stop with a message listing the valid choices."""
    code, out = run(["patchCurvature", *options], bad_case, env, check=False)
    assert code != 0
    assert "FOAM FATAL" in out
    for word in words:
        assert word in out, (word, out[-2000:])


def test_misspelt_entry(tmp_path, env):
    """A misspelt entry in controlDict stops with the valid entries."""
    functions = """
    curvature
    {
        type            patchCurvature;
        libs            (curvature);
        patches         (originalPatch);
        sheme           GAC;
    }
"""
    case = extruded_case(tmp_path, "sphere", surfaces.icosphere(1), env,
                         functions)
    code, out = run(["postProcess"], case, env, check=False)
    assert code != 0
    for word in ("sheme", "scheme", "patches", "writeFields", "p"):
        assert word in out, (word, out[-2000:])
    # and no .dat left behind (the file was once made before the checks)
    assert not os.path.exists(os.path.join(case, "postProcessing",
                                           "curvature")), out[-2000:]


def test_misspelt_scheme_coefficient(tmp_path, env):
    """A misspelt entry of SGACCoeffs stops with the valid entries."""
    functions = """
    curvature
    {
        type            patchCurvature;
        libs            (curvature);
        patches         (originalPatch);
        scheme          SGAC;
        SGACCoeffs      { steepnes 4; }
    }
"""
    case = extruded_case(tmp_path, "sphere", surfaces.icosphere(1), env,
                         functions)
    code, out = run(["postProcess"], case, env, check=False)
    assert code != 0
    for word in ("steepnes", "steepness", "threshold", "band"):
        assert word in out, (word, out[-2000:])


STATIC_MESH = "dynamicFvMesh staticFvMesh;"
ROTATING_MESH = """dynamicFvMesh dynamicMotionSolverFvMesh;
motionSolver solidBody;
solidBodyMotionFunction rotatingMotion;
origin (0 0 0); axis (0 0 1); omega 0.1;"""


@pytest.mark.parametrize("motion", ["static", "rotating"])
def test_evaluated_when_the_wall_moves(tmp_path, env, motion):
    """moveDynamicMesh over 4 steps with the function object in
    controlDict: on a static mesh the wall is evaluated at the first
    execution only and the others report its values (a static mesh gave
    the same curvature at a full evaluation every step: the default cost
    62-80 ms per step on the snapped motorBike, more than a simpleFoam
    iteration); a rotating wall (solid body, 0.1 rad per step) is
    evaluated at every step, and its constraint is the same to round-off
    (1e-13: a rotation changes no curvature)."""
    functions = """
    curvature
    {
        type            patchCurvature;
        libs            (curvature);
        patches         (originalPatch);
        executeControl  timeStep;
        writeControl    writeTime;
    }
"""
    case = extruded_case(tmp_path, "torus", surfaces.torus_quads(16, 10),
                         env, functions)
    control = os.path.join(case, "system", "controlDict")
    with open(control) as f:
        text = f.read()
    with open(control, "w") as f:
        f.write(text.replace("endTime         1;", "endTime         4;"))
    write_dict(os.path.join(case, "constant", "dynamicMeshDict"),
               "dynamicMeshDict",
               STATIC_MESH if motion == "static" else ROTATING_MESH)
    write_dict(os.path.join(case, "system", "fvSolution"), "fvSolution",
               "PIMPLE {}")
    _, out = run(["moveDynamicMesh"], case, env)
    rows, _ = read_dat(dat_file(case, "curvature"))
    assert len(rows) == 4
    unchanged = out.count("(the wall has not moved: the values of time 1)")
    assert unchanged == (3 if motion == "static" else 0), out[-3000:]
    values = [row["constraint"] for row in rows]
    assert max(values) - min(values) <= 1e-13 * values[0]
    for t in range(1, 5):
        assert os.path.isfile(os.path.join(case, str(t),
                                           "curvature:pointH"))


def test_moving_points_and_time_options(tmp_path, env):
    """Points of a later time directory are read (the topology is kept, the
    geometry recomputed), and -time / -latestTime / -noZero select the
    times as in every OpenFOAM utility."""
    mesh = surfaces.torus_quads(16, 10)
    case = extruded_case(tmp_path, "torus", mesh, env)

    # Time 1: every point scaled by 2 (curvature halves)
    points_file = os.path.join(case, "constant", "polyMesh", "points")
    with open(points_file) as f:
        text = f.read()
    head, body = text.split("\n(\n", 1) if "\n(\n" in text else (None, None)
    assert head is not None
    scaled = re.sub(r"\(([^()]*)\)",
                    lambda m: "(" + " ".join(repr(2 * float(v))
                                             for v in m.group(1).split())
                    + ")", body)
    os.makedirs(os.path.join(case, "1", "polyMesh"))
    with open(os.path.join(case, "1", "polyMesh", "points"), "w") as f:
        f.write(head.replace('location    "constant/polyMesh"',
                             'location    "1/polyMesh"')
                + "\n(\n" + scaled)

    run(["patchCurvature", "-patches", "(originalPatch)"], case, env)
    rows, _ = read_dat(dat_file(case))
    assert len(rows) == 2
    value0, _ = surface_curvature(case, env)
    scaled_mesh = surfaces.Mesh(2 * mesh.points, mesh.faces)
    scaled_mesh.write_obj(os.path.join(case, "surface.obj"))
    value1, _ = surface_curvature(case, env)
    assert rows[0]["constraint"] == pytest.approx(value0, rel=1e-10)
    assert rows[1]["constraint"] == pytest.approx(value1, rel=1e-10)
    assert rows[1]["max(H)"] == pytest.approx(rows[0]["max(H)"] / 2,
                                              rel=1e-10)
    assert os.path.isfile(os.path.join(case, "1", "patchCurvature:H"))

    for options, times in ((["-latestTime"], [1]), (["-time", "0"], [0]),
                           (["-noZero"], [1])):
        shutil.rmtree(os.path.join(case, "postProcessing"))
        run(["patchCurvature", "-patches", "(originalPatch)", *options],
            case, env)
        rows, _ = read_dat(dat_file(case))
        assert [r["Time"] for r in rows] == times, options


def test_topology_change_between_times(tmp_path, env):
    """A time directory with a mesh of another topology (here a finer torus
    in 1/polyMesh) makes the utility rebuild the patch addressing: each time
    gives the numbers of surfaceCurvature on its own surface, and the number
    of included points follows the mesh (tolerance 1e-10 as elsewhere)."""
    coarse = surfaces.torus_quads(16, 10)
    fine = surfaces.torus_quads(24, 14)
    case = extruded_case(tmp_path, "coarse", coarse, env)
    fine_case = extruded_case(tmp_path, "fine", fine, env)
    shutil.copytree(os.path.join(fine_case, "constant", "polyMesh"),
                    os.path.join(case, "1", "polyMesh"))

    run(["patchCurvature", "-patches", "(originalPatch)"], case, env)
    rows, _ = read_dat(dat_file(case))
    assert [r["Time"] for r in rows] == [0, 1]
    assert rows[0]["nIncludedPoints"] == len(coarse.points)
    assert rows[1]["nIncludedPoints"] == len(fine.points)
    coarse_value, _ = surface_curvature(case, env)
    fine_value, _ = surface_curvature(fine_case, env)
    assert rows[0]["constraint"] == pytest.approx(coarse_value, rel=1e-10)
    assert rows[1]["constraint"] == pytest.approx(fine_value, rel=1e-10)
    assert len(read_patch_field(os.path.join(case, "1", "patchCurvature:H"))) \
        == len(fine.faces)





@pytest.mark.parametrize("n", [1, 2])
def test_in_solver(tmp_path, env, n):
    """The function object in icoFoam: executed every time step, fields at
    write times, the constraint value stored as a result; serial and
    parallel agree."""
    functions = """
    #includeFunc patchCurvature(patches=(originalPatch))
"""
    case = extruded_case(tmp_path, "torus", surfaces.torus_quads(16, 10),
                         env, functions)
    write_flow_fields(case)
    control = os.path.join(case, "system", "controlDict")
    with open(control) as f:
        text = f.read()
    text = (text.replace("endTime         1;", "endTime         0.003;")
            .replace("deltaT          1;", "deltaT          0.001;")
            .replace("writeInterval   1;", "writeInterval   2;"))
    with open(control, "w") as f:
        f.write(text)
    prefix = []
    if n > 1:
        decompose(case, n, env)
        prefix = mpirun(n)
    _, out = run(prefix + ["icoFoam"] + (["-parallel"] if n > 1 else []),
                 case, env)
    assert out.count("constraint value") == 3  # every time step
    rows, _ = read_dat(dat_file(case))
    assert len(rows) == 3
    assert len({r["constraint"] for r in rows}) == 1  # the wall does not move
    value, _ = surface_curvature(case, env)
    assert rows[-1]["constraint"] == pytest.approx(value, rel=1e-10)
    time_dir = os.path.join(case, "processor0" if n > 1 else "", "0.002")
    assert os.path.isfile(os.path.join(
        time_dir, "patchCurvature(patches=(originalPatch)):H"))
    with open(os.path.join(time_dir, "uniform", "functionObjects",
                           "functionObjectProperties")) as f:
        properties = f.read()
    stored = float(re.search(r"\bconstraint\s+(\S+);", properties).group(1))
    assert stored == pytest.approx(rows[-1]["constraint"], rel=1e-14)


def test_tutorial_sphere(tmp_path, env):
    """tutorials/sphere in a short form (n = 6, 218 points): mean H
    within 1 % of -1/R, mean K within 2 % of 1/R^2 (the default's K is
    the Voronoi angle defect here, 1.4 % high at this resolution; 0.52 %
    at the tutorial's n = 10), pictures and VTK files written."""
    case = os.path.join(str(tmp_path), "sphere")
    shutil.copytree(os.path.join(REPO_DIR, "tutorials", "sphere"), case)
    _, out = run(["./Allrun", "6"], case, env)
    rows, _ = read_dat(dat_file(case))
    assert rows[0]["mean(H)"] == pytest.approx(-0.5, rel=1e-2)
    assert rows[0]["mean(K)"] == pytest.approx(0.25, rel=2e-2)
    assert "rel. error of mean" in out
    for picture in ("curvatureH.png", "totalCurvature.png"):
        assert os.path.getsize(os.path.join(case, picture)) > 1000
    assert os.path.isfile(os.path.join(case, "postProcessing",
                                       "patchCurvature", "0",
                                       "patchCurvature.vtp"))
    assert os.path.isdir(os.path.join(case, "VTK"))
    run(["./Allclean"], case, env)
    assert not os.path.exists(os.path.join(case, "postProcessing"))


def test_tutorial_movingSphere(tmp_path, env):
    """tutorials/movingSphere in a short form: on the moving mesh the
    constraint value follows the geometry (checked by its Allrun)."""
    case = os.path.join(str(tmp_path), "movingSphere")
    shutil.copytree(os.path.join(REPO_DIR, "tutorials", "movingSphere"), case)
    _, out = run(["./Allrun", "5"], case, env)
    rows, _ = read_dat(dat_file(case, "curvature"))
    assert len(rows) == 20
    values = [r["constraint"] for r in rows]
    assert max(values) > 2 * min(values)
    assert "largest relative difference" in out
    assert os.path.getsize(os.path.join(case, "constraintHistory.png")) > 1000
    assert os.path.isfile(os.path.join(case, "0.25", "curvature:H"))


def test_tutorial_bumpChannel(tmp_path, env):
    """tutorials/bumpChannel in a short form: the function object in
    simpleFoam at every iteration, fields at write times, the bump's
    curvature checked by its Allrun."""
    case = os.path.join(str(tmp_path), "bumpChannel")
    shutil.copytree(os.path.join(REPO_DIR, "tutorials", "bumpChannel"), case)
    _, out = run(["./Allrun", "6"], case, env)
    rows, _ = read_dat(dat_file(case, "curvature"))
    assert len(rows) == 6
    assert len({r["constraint"] for r in rows}) == 1
    assert "curvature:k1 median" in out
    for picture in ("constraintHistory.png", "curvatureK1_bump.png"):
        assert os.path.getsize(os.path.join(case, picture)) > 1000
    for time in ("3", "6"):
        assert os.path.isfile(os.path.join(case, time, "curvature:k1"))
        assert os.path.isfile(os.path.join(case, "postProcessing",
                                           "curvature", time,
                                           "patchCurvature.vtp"))
    run(["./Allclean"], case, env)
    with open(os.path.join(case, "system", "controlDict")) as f:
        assert "endTime         200;" in f.read()


def test_degenerate_geometry_warns_once(tmp_path, env):
    """Points that collapse a face during a run: the run goes on, the points
    are flagged and counted, the value stays finite, one warning."""
    mesh = surfaces.torus_quads(16, 10)
    case = extruded_case(tmp_path, "torus", mesh, env)
    points = read_points(case)
    nFaces, start = read_boundary(case)["originalPatch"]
    with open(os.path.join(case, "constant", "polyMesh", "faces")) as f:
        text = f.read()
    body = text[text.index("}", text.index("FoamFile")) + 1:]
    faces = [[int(i) for i in m.split()]
             for m in re.findall(r"\d+\(([^()]*)\)", body)]
    a, b = faces[start][:2]
    moved = points.copy()
    moved[b] = moved[a]   # the face's first edge has zero length
    for time in ("1", "2"):
        os.makedirs(os.path.join(case, time, "polyMesh"))
        with open(os.path.join(case, time, "polyMesh", "points"), "w") as f:
            f.write(FOAM_HEADER.format("points").replace(
                "class dictionary", "class vectorField")
                + f"{len(moved)}\n(\n"
                + "\n".join("({:.17g} {:.17g} {:.17g})".format(*p)
                            for p in moved)
                + "\n)\n")
    code, out = run(["patchCurvature", "-patches", "(originalPatch)"],
                    case, env)
    assert out.count("points excluded from the curvature") == 1
    rows, _ = read_dat(dat_file(case))
    assert len(rows) == 3
    assert rows[0]["n(degenerate)"] == 0
    assert rows[1]["n(degenerate)"] > 0 and rows[2]["n(degenerate)"] > 0
    assert all(np.isfinite(r["constraint"]) for r in rows)
    assert rows[1]["nIncludedPoints"] < rows[0]["nIncludedPoints"]


def test_patch_selection(tmp_path, env):
    """Names, regular expressions and groups select the same surface; the
    selected patches form one surface (their common edges are not open);
    without -patches every wall patch is taken."""
    case = os.path.join(str(tmp_path), "channel")
    shutil.copytree(os.path.join(REPO_DIR, "tutorials", "bumpChannel"), case)
    os.makedirs(os.path.join(case, "0"))
    run(["blockMesh"], case, env)

    def last_row(*options):
        shutil.rmtree(os.path.join(case, "postProcessing"),
                      ignore_errors=True)
        run(["patchCurvature", "-noWriteFields", *options], case, env)
        return read_dat(dat_file(case))[0][-1]

    union = last_row("-patches", "(floor bump)")
    assert last_row("-patches", '("fl.*" bump)') == union
    walls = last_row("-patches", "(wall)")
    assert last_row() == walls
    assert last_row("-patches", "(top floor bump)") == walls

    floor = last_row("-patches", "(floor)")
    bump = last_row("-patches", "(bump)")
    # floor + bump: the lines x = 1 and x = 2 (nz + 1 points each, counted
    # by floor and by bump) are inside the surface, their ends too (they lie
    # on the symmetry patch sides, which mirrors the surface)
    nz = 5
    assert (floor["n(boundary)"] + bump["n(boundary)"]
            - union["n(boundary)"]) == 2 * 2 * (nz + 1)
