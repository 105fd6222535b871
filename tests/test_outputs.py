# SPDX-License-Identifier: GPL-3.0-or-later
"""What the patchCurvature function object and the utilities write.

Checked here:
- two instances in one case write their own fields (scoped by the
  instance name, or by its ``result`` entry) with the numbers each would
  give alone, and another function object (fieldMinMax) reads them from
  the registry during the run;
- every form of the case dictionaries that the README and the template
  show runs in v1912: ``#includeFunc`` in controlDict and
  ``postProcess -func``, plain, positional (the patches), keyword, group,
  regular expression, named arguments;
- empty selections are errors naming the entry;
- a ``fields`` selection writes exactly those quantities, vectors
  included, and the same table selects the csv columns of surfaceCurvature;
- the face values are the means of the face's usable points' values,
  each field its own (H, K, k1, k2 and the total curvature);
- the flags mean something: an exact sphere has no umbilicClamped point,
  a 12-point icosahedron has 12, and serial and parallel count the same.
(That the build has no compiler warning is a step of bin/test:
bin/tools/checkBuildLog, tested in test_build_check.py.)
"""

import os
import re
import shutil

import numpy as np
import pytest

from foamcase import (
    REPO_DIR, assert_rows_agree, dat_file, decompose, extruded_case,
    mpirun, read_boundary, read_dat, read_internal_field, read_patch_field,
    read_points, run)
import surfaces

#: The patches of tutorials/bumpChannel and their numbers of faces
BUMP_WALLS = ("floor", "bump", "top")


@pytest.fixture(scope="module")
def channel(tmp_path_factory, env):
    """tutorials/bumpChannel meshed (blockMesh), no flow: walls floor, bump
    (a piece of a cylinder) and top; inlet, outlet; symmetry sides."""
    case = os.path.join(str(tmp_path_factory.mktemp("outputs")), "channel")
    shutil.copytree(os.path.join(REPO_DIR, "tutorials", "bumpChannel"), case)
    os.makedirs(os.path.join(case, "0"))
    run(["blockMesh"], case, env)
    return case


def fresh_copy(case, tmp_path, functions):
    """A copy of the case whose controlDict has these functions."""
    copy = os.path.join(str(tmp_path), os.path.basename(case))
    shutil.copytree(case, copy)
    control = os.path.join(copy, "system", "controlDict")
    with open(control) as f:
        text = f.read()
    start = text.index("functions")
    with open(control, "w") as f:
        f.write(text[:start] + "functions\n{\n" + functions + "\n}\n")
    return copy


def utility_reference(case, env, patches, *options):
    """The last .dat row of the patchCurvature utility on these patches."""
    work = os.path.join(case, "reference")
    if os.path.exists(work):
        shutil.rmtree(work)
    shutil.copytree(case, work,
                    ignore=shutil.ignore_patterns("reference",
                                                  "postProcessing"))
    run(["patchCurvature", "-patches", "(" + " ".join(patches) + ")",
         *options], work, env)
    rows, _ = read_dat(dat_file(work))
    return rows[-1], work


def test_two_instances_separate_fields(channel, tmp_path, env):
    """Two instances (other patches, another scheme) write separate fields
    with the values each gives alone; fieldMinMax reads one of them from
    the registry; the log prints the constraint with 17 digits."""
    functions = """
    floorCurvature
    {
        type patchCurvature; libs (curvature);
        patches (floor bump);
    }
    topCurvature
    {
        type patchCurvature; libs (curvature);
        patches (top); scheme voronoi; result top;
    }
    minMax
    {
        type fieldMinMax; libs (fieldFunctionObjects);
        fields (floorCurvature:H);
    }
"""
    case = fresh_copy(channel, tmp_path, functions)
    _, out = run(["postProcess"], case, env)

    boundary = read_boundary(case)
    for instance, prefix, patches, options in (
            ("floorCurvature", "floorCurvature", ("floor", "bump"), []),
            ("topCurvature", "top", ("top",), ["-scheme", "voronoi"])):
        row = read_dat(dat_file(case, instance))[0][-1]
        reference, work = utility_reference(case, env, patches, *options)
        assert row["constraint"] == pytest.approx(reference["constraint"],
                                                  rel=1e-10)
        for patch in patches:
            nFaces = boundary[patch][0]
            mine = read_patch_field(
                os.path.join(case, "0", f"{prefix}:H"), patch, nFaces)
            alone = read_patch_field(
                os.path.join(work, "0", "patchCurvature:H"), patch, nFaces)
            assert len(mine) == nFaces
            np.testing.assert_allclose(mine, alone, rtol=0, atol=1e-12)
        for other in BUMP_WALLS:
            if other not in patches:
                # Zero off the instance's own patches
                assert np.all(read_patch_field(
                    os.path.join(case, "0", f"{prefix}:H"), other) == 0)

    # fieldMinMax found the field of the first instance in the registry
    minmax = open(dat_file(case, "minMax").replace(
        "patchCurvature.dat", "fieldMinMax.dat")).read()
    maximum = float(re.search(r"floorCurvature:H\s+\S+\s+\([^)]*\)\s+(\S+)",
                              minmax).group(1))
    bump = read_patch_field(os.path.join(case, "0", "floorCurvature:H"),
                            "bump")
    assert maximum == pytest.approx(bump.max(), rel=1e-10)

    # The flat top wall gives exactly 0 (printed "0")
    digits = re.findall(r"constraint value = (\S+)", out)
    assert len(digits) == 2 and float(digits[1]) == 0
    assert len(re.sub(r"e.*|[-.]", "", digits[0]).lstrip("0")) >= 15, digits


# Each form, the patches it selects, and where its fields go
FORMS = [
    ("patchCurvature", BUMP_WALLS, "patchCurvature"),
    ("patchCurvature(floor)", ("floor",), "patchCurvature(floor)"),
    ("patchCurvature(floor,bump)", ("floor", "bump"),
     "patchCurvature(floor,bump)"),
    ("patchCurvature(patches=(wall),p=4)", BUMP_WALLS,
     "patchCurvature(patches=(wall),p=4)"),
    ("patchCurvature(patches=(bump),p=4,result=bumpCurvature)", ("bump",),
     "bumpCurvature"),
    ("patchCurvature(floor,result=floor)", ("floor",), "floor"),
]


@pytest.mark.parametrize("how", ["includeFunc", "postProcess"])
@pytest.mark.parametrize("form, patches, prefix", FORMS,
                         ids=[f[0] for f in FORMS])
def test_case_dictionary_forms(channel, tmp_path, env, how, form, patches,
                               prefix):
    """The forms of the README and the template run, select the patches
    they say, and give the utility's numbers."""
    if how == "includeFunc":
        case = fresh_copy(channel, tmp_path, f"    #includeFunc {form}\n")
        run(["postProcess"], case, env)
    else:
        case = fresh_copy(channel, tmp_path, "")
        _, out = run(["postProcess", "-func", form], case, env)
        # postProcess takes positional arguments for fields as well and
        # warns that it finds none: the log says that this is harmless
        positional = [w for w in form[len("patchCurvature("):-1].split(",")
                      if w and "=" not in w]
        assert ("does not concern the curvature" in out) == bool(positional)
    row = read_dat(dat_file(case))[0][-1]
    boundary = read_boundary(case)
    assert row["nIncludedFaces"] <= sum(boundary[p][0] for p in patches)
    options = ["-p", "4"] if "p=4" in form else []
    reference, _ = utility_reference(case, env, patches, *options)
    assert row["constraint"] == pytest.approx(reference["constraint"],
                                              rel=1e-10)
    assert row["nIncludedFaces"] == reference["nIncludedFaces"]
    assert os.path.isfile(os.path.join(case, "0", f"{prefix}:pointH"))


REGEX_FORM = 'patchCurvature(patches=(wall "b.*"))'


def test_regular_expression_in_postProcess(channel, tmp_path, env):
    """A regular expression reaches the patches through postProcess -func
    (in controlDict, v1912's #includeFunc cannot read a quoted word: the
    README shows the keyword form there)."""
    case = fresh_copy(channel, tmp_path, "")
    run(["postProcess", "-func", REGEX_FORM], case, env)
    row = read_dat(dat_file(case))[0][-1]
    reference, _ = utility_reference(case, env, BUMP_WALLS)
    assert row["constraint"] == pytest.approx(reference["constraint"],
                                              rel=1e-10)


@pytest.mark.parametrize("entry, words", [
    ("patches ();", ["patches", "selects no patch", "floor"]),
    ("patches (inlet); fields (H noSuchQuantity);",
     ["noSuchQuantity", "pointNormal", "normalisedTotalCurvature"]),
    # Without patches, fields names the patches (the positional form)
    # unless every word is a quantity: a word that is neither is said to be
    # neither, with both lists
    ("fields (foo);", ["foo in the fields entry", "neither a patch nor an"
                       " output quantity", "Valid patch names", "floor",
                       "Valid quantities", "pointNormal"]),
    ("fields (floor foo);", ["foo in the fields entry", "neither a patch",
                             "bump", "normalisedTotalCurvature"]),
    # the misspelt word is named, not the quantity before it
    ("fields (pointH pointHH);", ["pointHH in the fields entry",
                                  "neither a patch", "Valid quantities"]),
    ("fields (floor pointH);", ["names patches and the quantity pointH",
                                "Valid patch names"]),
])
def test_bad_entries(channel, tmp_path, env, entry, words):
    """Empty selections and unknown quantities stop at construction with a
    FatalIOError naming the entry and the valid choices."""
    functions = f"""
    curvature {{ type patchCurvature; libs (curvature); {entry} }}
"""
    case = fresh_copy(channel, tmp_path, functions)
    code, out = run(["postProcess"], case, env, check=False)
    assert code != 0
    assert "FOAM FATAL IO ERROR" in out
    for word in words:
        assert word in out, (word, out[-2000:])


def test_selection_without_faces(tmp_path, env):
    """Patches that exist but have no face are an error naming them."""
    case = extruded_case(tmp_path, "torus", surfaces.torus_quads(12, 8),
                         env)
    code, out = run(["patchCurvature", "-patches", "(sides)"], case, env,
                    check=False)
    assert code != 0
    assert "have no face" in out and "sides" in out
    assert "originalPatch" in out  # the patches that do have faces


def test_fields_selection_vectors(tmp_path, env):
    """-fields writes exactly the selected quantities; the node normals
    are a pointVectorField of unit vectors along the sphere's radius, and
    the voronoi areas A_M add up to the surface's area (they partition
    it), to round-off."""
    mesh = surfaces.icosphere(2)
    case = extruded_case(tmp_path, "sphere", mesh, env)
    run(["patchCurvature", "-patches", "(originalPatch)", "-scheme",
         "voronoi", "-fields", "(pointNormal pointArea H)"], case, env)
    written = sorted(f for f in os.listdir(os.path.join(case, "0"))
                     if f.startswith("patchCurvature:"))
    assert written == ["patchCurvature:H", "patchCurvature:pointArea",
                       "patchCurvature:pointNormal"]

    points = read_points(case)
    with open(os.path.join(case, "0", "patchCurvature:pointNormal")) as f:
        text = f.read()
    assert "class       pointVectorField" in text or \
        "pointVectorField" in text.split("}", 1)[0]
    body = text[text.index("internalField"):]
    body = body[body.index("(", body.index("nonuniform")) + 1:]
    normals = np.array([v.split() for v in
                        re.findall(r"\(([^()]*)\)", body)[:len(points)]],
                       dtype=float)
    onSurface = np.linalg.norm(normals, axis=1) > 0
    assert onSurface.sum() == len(mesh.points)
    n = normals[onSurface]
    radial = points[onSurface] / np.linalg.norm(points[onSurface], axis=1,
                                                 keepdims=True)
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1, atol=1e-12)
    assert np.all(np.abs(np.sum(n * radial, axis=1)) > 0.999)

    areas = read_internal_field(os.path.join(case, "0",
                                             "patchCurvature:pointArea"),
                                len(points))
    tri = mesh.points[np.array(mesh.faces)]
    total = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0],
                                          tri[:, 2] - tri[:, 0]), axis=1)
    assert areas.sum() == pytest.approx(total.sum(), rel=1e-12)


def test_surfaceCurvature_fields(tmp_path, surface_curvature):
    """The csv columns follow -fields; a vector takes three columns."""
    path = os.path.join(str(tmp_path), "sphere.obj")
    surfaces.icosphere(2).write_obj(path)
    code, out, csv = surface_curvature(path, "-fields",
                                       "(pointK pointNormal)")
    assert code == 0, out
    assert list(csv) == ["x", "y", "z", "K", "normal_x", "normal_y",
                         "normal_z"]
    normal = np.stack([csv["normal_" + c] for c in "xyz"], axis=1)
    np.testing.assert_allclose(np.linalg.norm(normal, axis=1), 1,
                               atol=1e-12)
    code, out, _ = surface_curvature(path, "-fields", "(pointK bad)")
    assert code != 0 and "bad" in out and "pointNormal" in out


def test_surfaceCurvature_csv_takes_short_names(tmp_path, surface_curvature):
    """The csv holds point values: a face quantity of -fields stands for
    its point quantity (H for pointH), with the point quantity's values;
    one without point values (normalisedTotalCurvature) is an error that
    names it and the point quantities, and writes nothing."""
    path = os.path.join(str(tmp_path), "sphere.obj")
    surfaces.icosphere(2).write_obj(path)
    code, out, short = surface_curvature(path, "-fields", "(H K)")
    assert code == 0, out
    assert list(short) == ["x", "y", "z", "H", "K"]
    code, out, full = surface_curvature(path, "-fields", "(pointH pointK)")
    assert code == 0, out
    for name in ("H", "K"):
        np.testing.assert_array_equal(short[name], full[name])
    code, out, csv = surface_curvature(
        path, "-fields", "(H normalisedTotalCurvature)")
    assert code != 0 and csv is None
    assert "normalisedTotalCurvature" in out and "pointTotalCurvature" in out


def test_surfaceCurvature_csv_with_sensitivities(tmp_path, surface_curvature):
    """-sensitivities adds the faces' normalSensitivity to every selection;
    with -csv and -fields it stands for the points' dC/dx (it was an error
    that no face quantity has point values): the columns are the chosen
    ones and dCdx, dCdy, dCdz, the same values as without -fields."""
    path = os.path.join(str(tmp_path), "sphere.obj")
    surfaces.icosphere(2).write_obj(path)
    code, out, chosen = surface_curvature(
        path, "-sensitivities", "-fields", "(pointH)")
    assert code == 0, out
    assert list(chosen) == ["x", "y", "z", "H", "dCdx", "dCdy", "dCdz"]
    code, out, default = surface_curvature(path, "-sensitivities")
    assert code == 0, out
    for name in ("H", "dCdx", "dCdy", "dCdz"):
        np.testing.assert_array_equal(chosen[name], default[name])
    assert np.abs(default["dCdx"]).max() > 0


@pytest.mark.parametrize("level, flagged", [(0, 12), (1, 0), (3, 0)])
def test_umbilic_flag(tmp_path, surface_curvature, level, flagged):
    """On points exactly on a sphere H^2 < K everywhere by discretisation
    (0.4-8 %, not round-off): not flagged.  On the 12-point icosahedron the
    clamp changes the total curvature by 31 %: every point is flagged."""
    path = os.path.join(str(tmp_path), "sphere.obj")
    surfaces.icosphere(level).write_obj(path)
    code, out, csv = surface_curvature(path)
    assert code == 0, out
    counts = dict(re.findall(r"(\w+) (\d+)",
                             re.search(r"Flagged points:(.*)", out).group(1)))
    assert int(counts["umbilicClamped"]) == flagged
    assert np.count_nonzero(csv["flags"].astype(int) & (1 << 7)) == flagged


def test_flags_serial_equals_parallel(tmp_path, env):
    """Every .dat column of serial and mpirun -np 2 agree (flag counts
    exactly) on a sphere, where H^2 - K is near zero at every point."""
    case = extruded_case(tmp_path, "sphere", surfaces.icosphere(3), env)
    run(["patchCurvature", "-patches", "(originalPatch)"], case, env)
    serial, names = read_dat(dat_file(case))
    shutil.rmtree(os.path.join(case, "postProcessing"))
    decompose(case, 2, env)
    run(mpirun(2) + ["patchCurvature", "-patches", "(originalPatch)",
                     "-parallel"], case, env)
    parallel, _ = read_dat(dat_file(case))
    assert_rows_agree(serial[0], parallel[0], names)
    for column in names:
        if column.startswith("n"):
            assert serial[0][column] == parallel[0][column], column
    assert serial[0]["n(umbilicClamped)"] == 0


def test_documented_forms_are_tested():
    """Every #includeFunc and -func form that the template, the README
    and the tutorials' files show is one that test_case_dictionary_forms
    runs (a comment in bumpChannel's controlDict showed a form with a
    blank, which v1912 cannot read)."""
    tested = {form for form, _, _ in FORMS}
    shown = []
    tutorials = [os.path.join(folder, name)
                 for folder, _, names in os.walk(
                     os.path.join(REPO_DIR, "tutorials"))
                 for name in names if name in ("controlDict", "Allrun")]
    assert tutorials
    for path in [os.path.join(REPO_DIR, "etc", "caseDicts", "postProcessing",
                              "curvature", "patchCurvature"),
                 os.path.join(REPO_DIR, "README.md")] + tutorials:
        with open(path) as f:
            text = f.read()
        shown += re.findall(r"#includeFunc\s+([^\s`]+)", text)
        shown += re.findall(r"-func\s+'([^']*)'", text)
    assert shown
    untested = [form for form in shown
                if form not in tested and form != REGEX_FORM]
    assert not untested, untested


#: Flags that keep a point's values out of its faces' with
#: -excludeBoundary (curvatureFlags: alwaysExcluded | boundary)
UNUSABLE_FLAGS = 1 | 2 | 4 | 8 | 16 | 32 | 4096


@pytest.mark.parametrize("estimator", ["blended", "cotangent"])
def test_face_values_are_the_means_of_usable_points(
        surface_curvature, tmp_path, estimator):
    """surfaceCurvature -excludeBoundary -vtk of an open saddle of quads
    (its 36 boundary points unusable): each face's H, K, k1, k2 and total curvature is the
    mean of the point values of its usable points (zero where there is
    none), to the .vtp's 17 digits (1e-12 relative to the field's largest
    value).  The four nodal fields' face values are made together in one
    pass over the faces: a field given another's values, or a point's
    usability ignored, fails here (H and K, k1 and k2 differ on a saddle;
    a face on the rim has unusable points)."""
    vtk = pytest.importorskip("vtk")
    from vtk.util.numpy_support import vtk_to_numpy
    path = tmp_path / "saddle.obj"
    surfaces.saddle(10, triangulate=False).write_obj(str(path),
                                                     precision=17)
    vtp = tmp_path / "saddle.vtp"
    code, out, _ = surface_curvature(path, "-estimator", estimator,
                                     "-excludeBoundary", "-vtk", vtp)
    assert code == 0, out
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(vtp))
    reader.Update()
    data = reader.GetOutput()
    faces = [[data.GetCell(i).GetPointId(j)
              for j in range(data.GetCell(i).GetNumberOfPoints())]
             for i in range(data.GetNumberOfCells())]
    flags = vtk_to_numpy(data.GetPointData().GetArray("flags")).astype(int)
    usable = (flags & UNUSABLE_FLAGS) == 0
    assert 0 < usable.sum() < len(usable)
    rim = [f for f in faces if not all(usable[f])]
    assert rim and any(usable[f].any() for f in rim)
    for name in ("H", "K", "k1", "k2", "totalCurvature"):
        point = vtk_to_numpy(data.GetPointData().GetArray(name))
        face = vtk_to_numpy(data.GetCellData().GetArray(name))
        expected = np.array([point[f][usable[f]].mean()
                             if usable[f].any() else 0.0 for f in faces])
        scale = np.abs(expected).max()
        assert scale > 0, name
        np.testing.assert_allclose(face, expected, rtol=0,
                                   atol=1e-12 * scale, err_msg=name)


def test_log_and_header_say_what_was_taken(channel, tmp_path, env):
    """The log names the patches by their groups where a group is taken
    whole, and says when every wall was taken for want of a patches
    entry; the .dat header has the estimator, so that the default's and
    SGAC's headers differ, and the groups."""
    case = fresh_copy(channel, tmp_path, "")
    _, every = run(["patchCurvature", "-result", "every"], case, env)
    assert "500 faces on 3 patches (wall) (every wall: no patches entry)" \
        in every, every
    _, two = run(["patchCurvature", "-patches", "(floor bump)", "-result",
                  "two"], case, env)
    assert "250 faces on 2 patches (floor bump)\n" in two, two
    _, _ = run(["patchCurvature", "-scheme", "SGAC", "-result", "sgac"],
               case, env)

    def header(name):
        with open(dat_file(case, name)) as f:
            return dict(re.findall(r"^# (\w+)\s*: (.*)$", f.read(), re.M))

    default, sgac = header("every"), header("sgac")
    assert default["patchGroups"] == "1(wall)"
    assert header("two")["patchGroups"] == "2(floor bump)"
    assert "blend of jet fits" in default["estimator"]
    assert sgac["estimator"] == \
        '"cotangent Laplace-Beltrami and angle defect, area scheme SGAC"'
    assert {k: v for k, v in default.items() if k != "estimator"} == \
        {k: v for k, v in sgac.items() if k != "estimator"}
