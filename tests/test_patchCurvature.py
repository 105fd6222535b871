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
import subprocess
import sys

import numpy as np
import pytest

TESTS_DIR = os.path.dirname(os.path.abspath(__file__))
REPO_DIR = os.path.dirname(TESTS_DIR)
if TESTS_DIR not in sys.path:
    sys.path.insert(0, TESTS_DIR)

import surfaces  # noqa: E402

#: Seconds any one command may take
TIMEOUT = 120

#: Agreement required between serial and parallel results
PARALLEL_RTOL = 1e-10

QUANTITIES = ("H", "K", "k1", "k2", "totalCurvature")
FACE_FIELDS = ("curvatureH", "curvatureK", "curvatureK1", "curvatureK2",
               "totalCurvature", "normalisedTotalCurvature",
               "curvatureFlags", "curvatureIncluded")
POINT_FIELDS = ("pointCurvatureH", "pointCurvatureK", "pointCurvatureK1",
                "pointCurvatureK2", "pointTotalCurvature",
                "pointCurvatureFlags")

FOAM_HEADER = ("FoamFile {{ version 2.0; format ascii; class dictionary; "
               "object {}; }}\n")


# ----------------------------------------------------------------------------
# Environment and commands
# ----------------------------------------------------------------------------

@pytest.fixture(scope="module")
def env():
    """The environment of etc/bashrc, with the etc/caseDicts templates of
    the repository found by #includeFunc and postProcess -func."""
    if shutil.which("patchCurvature") and os.environ.get("WM_PROJECT_DIR"):
        result = dict(os.environ)
    else:
        out = subprocess.run(
            ["bash", "-c",
             f"source '{REPO_DIR}/etc/bashrc' >/dev/null 2>&1; env -0"],
            check=True, capture_output=True, timeout=TIMEOUT).stdout
        result = dict(item.split("=", 1)
                      for item in out.decode().split("\0") if "=" in item)
    # OpenFOAM searches $WM_PROJECT_SITE/etc/caseDicts/postProcessing
    result.setdefault("WM_PROJECT_SITE", REPO_DIR)
    for exe in ("patchCurvature", "surfaceCurvature", "extrudeMesh"):
        assert shutil.which(exe, path=result["PATH"]), (
            f"{exe} is not on PATH: run ./Allwmake after source etc/bashrc")
    return result


def run(args, cwd, env, check=True):
    """Run a command; return (returncode, stdout + stderr)."""
    proc = subprocess.run(args, cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=TIMEOUT)
    output = proc.stdout + proc.stderr
    if check and proc.returncode != 0:
        raise AssertionError(f"{' '.join(args)} failed "
                             f"({proc.returncode}):\n{output[-3000:]}")
    return proc.returncode, output


def mpirun(n):
    """The mpirun prefix for n processes (oversubscribed)."""
    return ["mpirun", "-np", str(n), "--oversubscribe"]


# ----------------------------------------------------------------------------
# Cases
# ----------------------------------------------------------------------------

def write_dict(path, name, body):
    """Write an OpenFOAM dictionary file."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(FOAM_HEADER.format(name) + body + "\n")


def make_case(root, name, mesh, functions="", layers=1):
    """A one-layer case extruded from the mesh; its patch originalPatch is
    the surface.  The OBJ is kept in the case directory as surface.obj."""
    case = os.path.join(str(root), name)
    os.makedirs(os.path.join(case, "constant"))
    os.makedirs(os.path.join(case, "0"))
    mesh.write_obj(os.path.join(case, "surface.obj"))
    write_dict(os.path.join(case, "system", "controlDict"), "controlDict", f"""
application     icoFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         1;
deltaT          1;
writeControl    timeStep;
writeInterval   1;
writeFormat     ascii;
writePrecision  17;
timePrecision   6;
runTimeModifiable false;
functions
{{
{functions}
}}
""")
    write_dict(os.path.join(case, "system", "fvSchemes"), "fvSchemes", """
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    write_dict(os.path.join(case, "system", "fvSolution"), "fvSolution", "")
    write_dict(os.path.join(case, "system", "extrudeMeshDict"),
               "extrudeMeshDict", f"""
constructFrom   surface;
surface         "surface.obj";
flipNormals     false;
extrudeModel    linearNormal;
nLayers         {layers};
expansionRatio  1.0;
linearNormalCoeffs {{ thickness 0.02; }}
mergeFaces      false;
mergeTol        0;
""")
    return case


def extruded_case(root, name, mesh, env, functions=""):
    """make_case, then extrudeMesh."""
    case = make_case(root, name, mesh, functions)
    run(["extrudeMesh"], case, env)
    return case


def decompose(case, n, env):
    """decomposePar with the simple method into n pieces along x."""
    write_dict(os.path.join(case, "system", "decomposeParDict"),
               "decomposeParDict", f"""
numberOfSubdomains {n};
method          simple;
simpleCoeffs {{ n ({n} 1 1); delta 0.001; }}
""")
    run(["decomposePar", "-force"], case, env)


# ----------------------------------------------------------------------------
# Reading results
# ----------------------------------------------------------------------------

def read_dat(path):
    """The rows of a patchCurvature.dat as a list of dicts (column name ->
    float), and the header column names."""
    names = None
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("# Time"):
                names = [c.strip() for c in line[1:].split("\t")
                         if c.strip()]
            elif line.strip() and not line.startswith("#"):
                values = [float(v) for v in line.split()]
                rows.append(dict(zip(names, values)))
    assert names is not None, f"no header in {path}"
    return rows, names


def dat_file(case, name="patchCurvature"):
    """The .dat file of the function object of this name (v1912 names a
    function object of #includeFunc or -func with its arguments:
    patchCurvature(patches=(wall)))."""
    found = [d for d in os.listdir(os.path.join(case, "postProcessing"))
             if d == name or d.startswith(name + "(")]
    assert len(found) == 1, found
    base = os.path.join(case, "postProcessing", found[0])
    times = sorted(os.listdir(base), key=float)
    return os.path.join(base, times[0], "patchCurvature.dat")


_LIST = re.compile(r"nonuniform\s+(?:List<scalar>\s*)?(\d+)\s*\((.*?)\)",
                   re.S)
_UNIFORM = re.compile(r"uniform\s+([-+0-9.eE]+)")


def _parse_values(text, size=None):
    """The first scalar list of the text, or its uniform value repeated."""
    match = _LIST.search(text)
    if match:
        values = np.array(match.group(2).split(), dtype=float)
        assert len(values) == int(match.group(1))
        return values
    match = _UNIFORM.search(text)
    assert match, text[:200]
    return np.full(1 if size is None else size, float(match.group(1)))


def _block(text, keyword):
    """The text of the brace block after keyword."""
    start = re.search(r"\b" + re.escape(keyword) + r"\s*\{", text)
    assert start, f"no {keyword} block"
    depth, i = 0, start.end() - 1
    for j in range(i, len(text)):
        depth += {"{": 1, "}": -1}.get(text[j], 0)
        if depth == 0:
            return text[i + 1:j]
    raise AssertionError(f"unclosed {keyword} block")


def read_patch_field(path, patch="originalPatch", size=None):
    """The values of a volScalarField on a patch."""
    with open(path) as f:
        text = f.read()
    block = _block(_block(text, "boundaryField"), patch)
    return _parse_values(block, size)


def read_internal_field(path, size=None):
    """The internal values of a (point) field."""
    with open(path) as f:
        text = f.read()
    text = text[text.index("internalField"):]
    head = text[:text.index(";")]
    if "nonuniform" not in head:
        return _parse_values(head, size)
    return _parse_values(text, size)


def read_points(case):
    """The mesh points of a case."""
    with open(os.path.join(case, "constant", "polyMesh", "points")) as f:
        text = f.read()
    body = text[text.index("(", text.index("FoamFile") + 80):]
    numbers = re.findall(r"\(([^()]*)\)", body)
    return np.array([n.split() for n in numbers], dtype=float)


def surface_curvature(case, env, *options):
    """surfaceCurvature on the case's OBJ: (constraint value, csv rows)."""
    csv = os.path.join(case, "surface.csv")
    _, out = run(["surfaceCurvature", "surface.obj", "-csv", csv, *options],
                 case, env)
    value = float(re.search(r"Constraint value[^:]*:\s*(\S+)", out).group(1))
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    return value, data


def rel_diff(a, b):
    """Largest relative difference, relative to the largest magnitude."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    scale = max(np.max(np.abs(a)), np.max(np.abs(b)), 1e-300)
    return np.max(np.abs(a - b)) / scale


def assert_rows_agree(serial, parallel, names):
    """Rows of the .dat file agree to PARALLEL_RTOL; a mean is compared
    relative to the range of its quantity (a mean near zero is a sum of
    cancelling terms)."""
    for column in names[1:]:
        a, b = serial[column], parallel[column]
        scale = max(abs(a), abs(b), 1e-300)
        match = re.fullmatch(r"mean\((\w+)\)", column)
        if match:
            q = match.group(1)
            scale = max(scale, abs(serial[f"min({q})"]),
                        abs(serial[f"max({q})"]))
        assert abs(a - b) <= PARALLEL_RTOL * scale, (column, a, b)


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
    for column, field in enumerate(("pointCurvatureH", "pointCurvatureK",
                                    "pointCurvatureK1", "pointCurvatureK2",
                                    "pointTotalCurvature"), start=3):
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
    if surface == "saddle":
        options.append("-includeBoundary")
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
            os.path.join(case, f"processor{proc}", "0", "curvatureH")))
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


def read_label_list(path):
    """A labelList file of polyMesh (owner)."""
    with open(path) as f:
        text = f.read()
    body = text[text.index("}", text.index("FoamFile")) + 1:]
    match = re.search(r"(\d+)\s*\((.*?)\)", body, re.S)
    return np.array(match.group(2).split(), dtype=int)


def read_boundary(case):
    """Patch name -> (nFaces, startFace) of constant/polyMesh/boundary."""
    with open(os.path.join(case, "constant", "polyMesh", "boundary")) as f:
        text = f.read()
    return {m.group(1): (int(m.group(2)), int(m.group(3))) for m in
            re.finditer(r"(\w+)\s*\{[^}]*?nFaces\s+(\d+);[^}]*?"
                        r"startFace\s+(\d+);", text)}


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
    with open(os.path.join(case, "constant", "cellDecomposition"), "w") as f:
        f.write(FOAM_HEADER.format("cellDecomposition").replace(
            "class dictionary", "class labelList")
            + f"{nCells}\n(\n" + "\n".join(map(str, decomposition))
            + "\n)\n")
    write_dict(os.path.join(case, "system", "decomposeParDict"),
               "decomposeParDict", """
numberOfSubdomains 2;
method          manual;
manualCoeffs { dataFile "cellDecomposition"; }
""")
    run(["decomposePar", "-force"], case, env)

    # 'sides' is a wall patch with no face at all
    run(mpirun(2) + ["patchCurvature", "-patches", "(originalPatch sides)",
                     "-parallel"], case, env)
    assert len(read_patch_field(os.path.join(
        case, "processor1", "0", "curvatureH"))) == 0
    rows, names = read_dat(dat_file(case))
    assert_rows_agree(serial_rows[0], rows[0], names)


def test_postProcess_func_template(tmp_path, env):
    """postProcess -func 'patchCurvature(patches=(...))' finds the
    template of etc/caseDicts/postProcessing and gives the utility's
    numbers."""
    case = extruded_case(tmp_path, "sphere", surfaces.icosphere(2), env)
    run(["patchCurvature", "-patches", "(originalPatch)"], case, env)
    reference, _ = read_dat(dat_file(case))
    shutil.rmtree(os.path.join(case, "postProcessing"))

    _, out = run(["postProcess", "-func",
                  "patchCurvature(patches=(originalPatch))"], case, env)
    assert "Cannot find functionObject file" not in out
    rows, _ = read_dat(dat_file(case))
    assert rows[0]["constraint"] == pytest.approx(
        reference[0]["constraint"], rel=1e-14)
    assert os.path.isfile(os.path.join(case, "0", "curvatureH"))


def test_controlDict_function_and_results(tmp_path, env):
    """A functions entry of controlDict (the issue's dictionary) run by
    postProcess; the constraint value is a function object result."""
    functions = """
    curvature
    {
        type            patchCurvature;
        libs            ("libcurvature.so");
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
    value, _ = surface_curvature(case, env)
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
        libs            ("libcurvature.so");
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


def test_misspelt_scheme_coefficient(tmp_path, env):
    """A misspelt entry of SGACCoeffs stops with the valid entries."""
    functions = """
    curvature
    {
        type            patchCurvature;
        libs            ("libcurvature.so");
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
    assert os.path.isfile(os.path.join(case, "1", "curvatureH"))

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
    assert len(read_patch_field(os.path.join(case, "1", "curvatureH"))) \
        == len(fine.faces)


def write_flow_fields(case):
    """U, p, transportProperties and PISO settings for icoFoam."""
    patches = {"originalPatch": ("noSlip", "zeroGradient"),
               "sides": ("noSlip", "zeroGradient"),
               "otherSide": ("fixedValue; value uniform (1 0 0)",
                             "fixedValue; value uniform 0")}
    for field, cls, dims, internal, column in (
            ("U", "volVectorField", "[0 1 -1 0 0 0 0]", "(0 0 0)", 0),
            ("p", "volScalarField", "[0 2 -2 0 0 0 0]", "0", 1)):
        bcs = "\n".join(f"    {name} {{ type {types[column]}; }}"
                        for name, types in patches.items())
        with open(os.path.join(case, "0", field), "w") as f:
            f.write(FOAM_HEADER.format(field).replace(
                "class dictionary", f"class {cls}")
                + f"dimensions {dims};\ninternalField uniform {internal};\n"
                f"boundaryField\n{{\n{bcs}\n}}\n")
    write_dict(os.path.join(case, "constant", "transportProperties"),
               "transportProperties", "nu [0 2 -1 0 0 0 0] 0.01;")
    write_dict(os.path.join(case, "system", "fvSolution"), "fvSolution", """
solvers
{
    p { solver PCG; preconditioner DIC; tolerance 1e-6; relTol 0.05; }
    pFinal { $p; relTol 0; }
    U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-6;
        relTol 0; }
}
PISO { nCorrectors 2; nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }
""")
    write_dict(os.path.join(case, "system", "fvSchemes"), "fvSchemes", """
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss upwind; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")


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
    assert os.path.isfile(os.path.join(time_dir, "curvatureH"))
    with open(os.path.join(time_dir, "uniform", "functionObjects",
                           "functionObjectProperties")) as f:
        properties = f.read()
    stored = float(re.search(r"\bconstraint\s+(\S+);", properties).group(1))
    assert stored == pytest.approx(rows[-1]["constraint"], rel=1e-14)


def test_tutorial_sphere(tmp_path, env):
    """tutorials/sphere in a short form: H close to -1/R, pictures and VTK
    files written."""
    case = os.path.join(str(tmp_path), "sphere")
    shutil.copytree(os.path.join(REPO_DIR, "tutorials", "sphere"), case)
    _, out = run(["./Allrun", "6"], case, env)
    rows, _ = read_dat(dat_file(case))
    assert rows[0]["mean(H)"] == pytest.approx(-0.5, rel=1e-2)
    assert rows[0]["mean(K)"] == pytest.approx(0.25, rel=1e-2)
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
    assert os.path.isfile(os.path.join(case, "0.25", "curvatureH"))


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
    assert "curvatureK1  median" in out
    for picture in ("constraintHistory.png", "curvatureK1_bump.png"):
        assert os.path.getsize(os.path.join(case, picture)) > 1000
    for time in ("3", "6"):
        assert os.path.isfile(os.path.join(case, time, "curvatureK1"))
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
