# SPDX-License-Identifier: GPL-3.0-or-later
"""Right with 6 digits and in every decomposition.

The stock pipeCyclic writes its points with 6 significant digits: every
coordinate is perturbed by up to 5e-7 relative.  The wall (a 90 degree
sector of a cylinder of radius 0.5, H = -1) meets the rotational
cyclicAMI sides along two seams whose points are the same points after
the rotation; with 6 digits the two copies of a seam point differ by
about 1e-6 after it.

- Precision: each estimator's nodal H on the 6-digit mesh is within 1e-4
  of its H on the same mesh written with 17 digits (a 100-fold bound on
  the amplification of the 5e-7 perturbation; before, the default's H was
  2.6e-3 off beside the seams, where duplicate images of one seam point
  entered the rings).
- The copies of a seam point are one point: the same H exactly with every
  estimator (before, fitted gave -0.93473 and -0.99433).
- Serial against parallel: the samples of a point are the same and in the
  same order in every decomposition, so mpirun -np 2 gives the serial
  nodal H and total curvature to 1e-12 (absolute; |H| = 1) at every
  point, with each estimator, on a cut along the axis (through both seams)
  and on a cut that puts one side on each processor (every seam partner on
  the other processor).  Before, fitted differed by 5.9e-8 beside the cut.
"""

import os
import re
import shutil

import numpy as np
import pytest

from foamcase import decompose, mpirun, read_internal_field, read_points, run
from test_cyclicAMI import pipe_case, wall_geometry

ESTIMATORS = {
    "blended": [],
    "fitted": ["-estimator", "fitted"],
    "voronoi": ["-scheme", "voronoi"],
}
#: Nodal values compared per point
FIELDS = ("pointH", "pointTotalCurvature")
#: 100 times the perturbation of 6 digits, on |H| = 1
PRECISION_TOLERANCE = 1e-4
#: Round-off of one evaluation (|H| = 1, totalCurvature = 1)
PARALLEL_TOLERANCE = 1e-12


@pytest.fixture(scope="module")
def pipes(tmp_path_factory, env):
    """The pipe with 6-digit and with 17-digit points."""
    return {digits: pipe_case(tmp_path_factory.mktemp(f"pipe{digits}"), env,
                              mesh_precision=digits)
            for digits in (6, 17)}


def nodal_values(case, env, options, parallel=0):
    """The wall's nodal FIELDS (serial point order)."""
    shutil.rmtree(os.path.join(case, "postProcessing"), ignore_errors=True)
    args = ["patchCurvature", "-patches", "(walls)", "-fields",
            "(" + " ".join(FIELDS) + ")", *options]
    if parallel:
        run(mpirun(parallel) + args + ["-parallel"], case, env)
        run(["reconstructPar", "-withZero", "-fields",
             "(" + " ".join("patchCurvature:" + f for f in FIELDS) + ")"],
            case, env)
    else:
        run(args, case, env)
    wall, _, _, _ = wall_geometry(case)
    n = len(read_points(case))
    return {f: read_internal_field(
        os.path.join(case, "0", "patchCurvature:" + f), n)[wall]
        for f in FIELDS}


def seam_pairs(case):
    """Index pairs (into the wall's points) of the two copies of each seam
    point: one on each seam, at the same x."""
    _, xyz, angle, seam = wall_geometry(case)
    plus = np.flatnonzero(seam & (angle > 0))
    minus = np.flatnonzero(seam & (angle < 0))
    pairs = []
    for i in plus:
        j = minus[np.argmin(np.abs(xyz[minus, 0] - xyz[i, 0]))]
        assert abs(xyz[j, 0] - xyz[i, 0]) < 1e-5
        pairs.append((i, j))
    assert len(pairs) == 49
    return np.array(pairs)


@pytest.mark.parametrize("estimator", sorted(ESTIMATORS))
def test_six_digits(pipes, env, estimator):
    """The 6-digit mesh's H within 1e-4 of the 17-digit mesh's at every
    point; the two copies of each seam point equal exactly."""
    coarse = nodal_values(pipes[6], env, ESTIMATORS[estimator])
    fine = nodal_values(pipes[17], env, ESTIMATORS[estimator])
    # The same mesh: the points agree to the 6 digits
    wall, xyz6, _, _ = wall_geometry(pipes[6])
    _, xyz17, _, _ = wall_geometry(pipes[17])
    assert np.abs(xyz6 - xyz17).max() < 1e-5
    error = np.abs(coarse["pointH"] - fine["pointH"])
    assert error.max() <= PRECISION_TOLERANCE, (
        error.max(), np.argmax(error))
    # The perturbation is seen (the test compares different meshes)
    assert error.max() > 0

    pairs = seam_pairs(pipes[6])
    for values in (coarse, fine):
        for name in FIELDS:
            a, b = values[name][pairs[:, 0]], values[name][pairs[:, 1]]
            assert np.array_equal(a, b), (name, np.abs(a - b).max())


@pytest.mark.parametrize("pieces", ["(2 1 1)", "(1 2 1)"],
                         ids=["along the axis", "one side each"])
@pytest.mark.parametrize("estimator", sorted(ESTIMATORS))
def test_serial_equals_parallel_per_point(pipes, env, tmp_path, estimator,
                                          pieces):
    """mpirun -np 2 gives the serial nodal values at every point to
    1e-12."""
    options = ESTIMATORS[estimator]
    serial = nodal_values(pipes[6], env, options)
    case = os.path.join(str(tmp_path), "decomposed")
    shutil.copytree(pipes[6], case)
    decompose(case, 2, env)
    path = os.path.join(case, "system", "decomposeParDict")
    with open(path) as f:
        text = f.read()
    with open(path, "w") as f:
        f.write(re.sub(r"n \(2 1 1\)", f"n {pieces}", text))
    run(["decomposePar", "-force"], case, env)
    for proc in ("processor0", "processor1"):
        os.makedirs(os.path.join(case, proc, "0"), exist_ok=True)
    parallel = nodal_values(case, env, options, parallel=2)
    for name in FIELDS:
        difference = np.abs(parallel[name] - serial[name])
        assert difference.max() <= PARALLEL_TOLERANCE, (
            name, difference.max(), np.argmax(difference))
