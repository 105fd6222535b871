# SPDX-License-Identifier: GPL-3.0-or-later
"""The layers of src/curvature point one way, and the kernels include only
core, surface and each other (an allow-list with the known exceptions).

Bottom to top: the shared vocabulary (core: flags, nodal curvature, dual
numbers), the mesh-free surface, the patch and parallel layer, the kernels,
the estimators, the constraint, io, the function objects; then the adjoint
library and the applications.  A file may include headers of its own layer
and of the layers below, never above.  lnInclude flattens the tree, so the
build itself enforces nothing: this test does.  It fails with every include
that points up, naming the file, the line and the two layers.
"""

import os
import re

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

#: Folders of the project in order, bottom first
LAYERS = [
    "src/curvature/core",
    "src/curvature/surface",
    "src/curvature/patch",
    "src/curvature/kernels",
    "src/curvature/estimators",
    "src/curvature/constraint",
    "src/curvature/io",
    "src/curvature/functionObjects",
    "src/curvatureAdjoint",
    "applications",
]

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def project_files():
    """Every source file of the layers, as (path relative to REPO, layer)."""
    for rank, layer in enumerate(LAYERS):
        root = os.path.join(REPO, layer)
        for folder, dirs, files in os.walk(root):
            dirs[:] = [d for d in dirs
                       if d != "lnInclude" and not d.startswith("linux64")
                       and d != "Make"]
            for name in files:
                if name.endswith((".H", ".C")):
                    yield os.path.relpath(os.path.join(folder, name), REPO), rank


def header_layers():
    """The layer of each header by file name (lnInclude resolves bare
    names, so a name must be unique in the project)."""
    layers = {}
    for path, rank in project_files():
        name = os.path.basename(path)
        if not name.endswith((".H", "Templates.C")):
            continue     # only headers (and templates) are included
        assert name not in layers or layers[name][1] == path, (
            f"{name} exists twice: {layers[name][1]} and {path}")
        layers[name] = (rank, path)
    return layers


def test_layer_folders_exist():
    """Every layer of the list is a folder of the repository (a renamed
    folder must be renamed here too, or the test would check nothing)."""
    for layer in LAYERS:
        assert os.path.isdir(os.path.join(REPO, layer)), layer


def test_no_include_points_up():
    layers = header_layers()
    assert len(layers) > 30, "the walk found too few headers"
    upward = []
    checked = 0
    for path, rank in project_files():
        with open(os.path.join(REPO, path)) as f:
            for lineno, line in enumerate(f, 1):
                m = INCLUDE.match(line)
                if not m or m.group(1) not in layers:
                    continue     # an OpenFOAM or system header
                checked += 1
                target_rank, target = layers[m.group(1)]
                if target_rank > rank:
                    upward.append(f"{path}:{lineno} ({LAYERS[rank]}) includes"
                                  f" {target} ({LAYERS[target_rank]})")
    assert checked > 100, "too few project includes found"
    assert not upward, "includes that point up:\n" + "\n".join(upward)


def test_no_header_shadows_openfoam():
    """No project header has the name of an OpenFOAM header: lnInclude
    would make one of them unreachable (barycentric.H was one)."""
    foam_src = os.path.join(os.environ.get("WM_PROJECT_DIR", ""), "src")
    if not os.path.isdir(foam_src):
        pytest.fail("WM_PROJECT_DIR/src not found: source etc/bashrc first")
    foam_headers = set()
    for lib in ("OpenFOAM", "finiteVolume", "meshTools", "fileFormats",
                "surfMesh"):
        ln = os.path.join(foam_src, lib, "lnInclude")
        if os.path.isdir(ln):
            foam_headers.update(os.listdir(ln))
    assert len(foam_headers) > 1000
    clashes = sorted(n for n in header_layers() if n in foam_headers)
    assert not clashes, clashes


#: What each layer may include beyond the order above (an allow-list, not
#: only an order): the kernels are functions of arrays, as libigl's are,
#: and include only the vocabulary, the surface and each other
ALLOWED = {
    "src/curvature/kernels": {"src/curvature/core", "src/curvature/surface",
                              "src/curvature/kernels"},
}

#: The kernels that still include a layer outside their allow-list, and
#: the header each includes for it (none left: sectionCurvature takes the
#: planes as sectionPlanes, of the surface layer, not edgeCompletion).  The
#: list may only shrink: a kernel that stops including such a header must
#: leave this list too, or the test fails as stale
KNOWN_EXCEPTIONS = set()


def test_layers_include_only_what_they_may():
    layers = header_layers()
    found = set()
    for path, rank in project_files():
        allowed = ALLOWED.get(LAYERS[rank])
        if allowed is None:
            continue
        with open(os.path.join(REPO, path)) as f:
            for line in f:
                m = INCLUDE.match(line)
                if not m or m.group(1) not in layers:
                    continue
                target_rank, _ = layers[m.group(1)]
                if LAYERS[target_rank] not in allowed:
                    found.add((path, m.group(1)))
    new = sorted(found - KNOWN_EXCEPTIONS)
    stale = sorted(KNOWN_EXCEPTIONS - found)
    assert not new, f"includes outside the layer's allow-list: {new}"
    assert not stale, f"no longer included (remove from the list): {stale}"
