# SPDX-License-Identifier: GPL-3.0-or-later
"""OpenFOAM cases for the tests: making them, running commands, reading
what the patchCurvature function object and utility write.

A case is a one-layer mesh extruded (extrudeMesh) from an OBJ surface of
tests/surfaces, so that its patch ``originalPatch`` is exactly the surface,
with the fluid on the side the file's normals point to.  The patch normals
point out of the fluid, so the patch convention gives the same H as
surfaceCurvature on the OBJ file.
"""

import os
import re
import shutil
import subprocess

import numpy as np

TESTS_DIR = os.path.dirname(os.path.abspath(__file__))
REPO_DIR = os.path.dirname(TESTS_DIR)

#: Seconds any one command may take
TIMEOUT = 120

#: Agreement required between serial and parallel results
PARALLEL_RTOL = 1e-10

FOAM_HEADER = ("FoamFile {{ version 2.0; format ascii; class dictionary; "
               "object {}; }}\n")


# ----------------------------------------------------------------------------
# Environment and commands
# ----------------------------------------------------------------------------

def foam_environment():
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


def run(args, cwd, env, check=True, timeout=TIMEOUT):
    """Run a command; return (returncode, stdout + stderr)."""
    proc = subprocess.run(args, cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=timeout)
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


def write_system(case, functions=""):
    """The system dictionaries a utility's run needs: controlDict (one
    step at time 0, 17 digits, these functions), fvSchemes, fvSolution."""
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


def make_case(root, name, mesh, functions="", layers=1):
    """A one-layer case extruded from the mesh; its patch originalPatch is
    the surface.  The OBJ is kept in the case directory as surface.obj."""
    case = os.path.join(str(root), name)
    os.makedirs(os.path.join(case, "constant"))
    os.makedirs(os.path.join(case, "0"))
    mesh.write_obj(os.path.join(case, "surface.obj"))
    write_system(case, functions)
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


def extruded_case(root, name, mesh, env, functions="", timeout=TIMEOUT):
    """make_case, then extrudeMesh."""
    case = make_case(root, name, mesh, functions)
    run(["extrudeMesh"], case, env, timeout=timeout)
    return case


def decompose_by_hand(case, processor_of_cell, env, timeout=TIMEOUT):
    """decomposePar by the manual method: cell i to processor_of_cell[i]
    (as many processors as the largest number + 1)."""
    pieces = [int(p) for p in processor_of_cell]
    with open(os.path.join(case, "constant", "cellDecomposition"), "w") as f:
        f.write(FOAM_HEADER.format("cellDecomposition").replace(
            "class dictionary", "class labelList")
            + f"{len(pieces)}\n(\n" + "\n".join(map(str, pieces))
            + "\n)\n")
    write_dict(os.path.join(case, "system", "decomposeParDict"),
               "decomposeParDict", f"""
numberOfSubdomains {max(pieces) + 1};
method          manual;
manualCoeffs {{ dataFile "cellDecomposition"; }}
""")
    run(["decomposePar", "-force"], case, env, timeout=timeout)


def decompose(case, n, env, timeout=TIMEOUT):
    """decomposePar with the simple method into n pieces along x."""
    write_dict(os.path.join(case, "system", "decomposeParDict"),
               "decomposeParDict", f"""
numberOfSubdomains {n};
method          simple;
simpleCoeffs {{ n ({n} 1 1); delta 0.001; }}
""")
    run(["decomposePar", "-force"], case, env, timeout=timeout)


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


def write_binary_points(case, points):
    """Write the mesh points in OpenFOAM's binary format, which holds any
    double, NaN too (the ascii reader refuses 'nan')."""
    path = os.path.join(case, "constant", "polyMesh", "points")
    header = ("FoamFile\n{\n    version 2.0;\n    format binary;\n"
              "    class vectorField;\n    location \"constant/polyMesh\";\n"
              "    object points;\n}\n\n")
    with open(path, "wb") as f:
        f.write(f"{header}{len(points)}\n(".encode())
        f.write(np.ascontiguousarray(points, dtype="<f8").tobytes())
        f.write(b")\n")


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


# ----------------------------------------------------------------------------
# Stock snappyHexMesh cases
# ----------------------------------------------------------------------------

def _edit(path, replacements):
    """Replace each old text (which must be there) by the new one."""
    with open(path) as f:
        text = f.read()
    for old, new in replacements:
        assert old in text, f"{old!r} not in {path}"
        text = text.replace(old, new)
    with open(path, "w") as f:
        f.write(text)


def extract_creases(case, env):
    """surfaceFeatureExtract again, by geometric tests only
    (geometricTestOnly yes: no edges between regions of the surface that
    are not creases), after the mesh was made with the case's own."""
    _edit(os.path.join(case, "system", "surfaceFeatureExtractDict"),
          [("includedAngle       150;",
            "includedAngle       150;\n    geometricTestOnly   yes;")])
    run(["surfaceFeatureExtract"], case, env)


def _copy_tutorial(case, env, tutorial, geometry):
    """A stock tutorial (its path under tutorials/) copied to case, with
    its geometry from tutorials/resources/geometry in constant/triSurface."""
    tutorials = env.get("FOAM_TUTORIALS",
                        os.path.join(env["WM_PROJECT_DIR"], "tutorials"))
    shutil.copytree(os.path.join(tutorials, *tutorial), case, symlinks=False)
    shutil.copy(os.path.join(tutorials, "resources", "geometry", geometry),
                os.path.join(case, "constant", "triSurface"))


def snapped_motorbike(case, env, level=(3, 4), timeout=TIMEOUT):
    """simpleFoam/motorBike of the OpenFOAM tutorials, snappyHexMesh at
    surface level (3 4) (the stock (5 6) less 2), features at the maximum
    level, the refinement box at 2 below it, no layers (about 8 s at (3 4),
    20 s at (4 5)): surfaceFeatureExtract, blockMesh, snappyHexMesh
    -overwrite, each within timeout seconds."""
    _copy_tutorial(case, env, ("incompressible", "simpleFoam", "motorBike"),
                   "motorBike.obj.gz")
    low, high = level
    _edit(os.path.join(case, "system", "snappyHexMeshDict"),
          [("level (5 6);", f"level ({low} {high});"),
           ("            level 6;", f"            level {high};"),
           ("levels ((1E15 4));", f"levels ((1E15 {high - 2}));"),
           ("addLayers       true;", "addLayers       false;")])
    for args in (["surfaceFeatureExtract"], ["blockMesh"],
                 ["snappyHexMesh", "-overwrite"]):
        run(args, case, env, timeout=timeout)
    return case


def snapped_wind_around_buildings(case, env, timeout=TIMEOUT):
    """simpleFoam/windAroundBuildings of the OpenFOAM tutorials as it is
    (snappyHexMesh, about 30 s; walls ground and buildings, the sides
    frontAndBack a symmetry patch), written in ascii: surfaceFeatureExtract,
    blockMesh, snappyHexMesh -overwrite, the initial fields copied to 0."""
    tutorials = env.get("FOAM_TUTORIALS",
                        os.path.join(env["WM_PROJECT_DIR"], "tutorials"))
    shutil.copytree(os.path.join(tutorials, "incompressible", "simpleFoam",
                                 "windAroundBuildings"), case, symlinks=False)
    # ascii, for the tests' readers
    _edit(os.path.join(case, "system", "controlDict"),
          [("writeFormat     binary;", "writeFormat     ascii;")])
    for args in (["surfaceFeatureExtract"], ["blockMesh"],
                 ["snappyHexMesh", "-overwrite"]):
        run(args, case, env, timeout=timeout)
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    return case


def snapped_flange(case, env):
    """mesh/snappyHexMesh/flange of the OpenFOAM tutorials as it is (its
    surface level (2 2), about 6 s)."""
    _copy_tutorial(case, env, ("mesh", "snappyHexMesh", "flange"),
                   "flange.stl.gz")
    for args in (["blockMesh"], ["surfaceFeatureExtract"],
                 ["snappyHexMesh", "-overwrite"]):
        run(args, case, env)
    return case
