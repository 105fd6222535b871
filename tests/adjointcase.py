# SPDX-License-Identifier: GPL-3.0-or-later
"""What the tests of the curvature constraint in adjointOptimisationFoam
share (test_adjoint.py on the sbend, test_adjoint3D.py on the motorBike
and the bend): adjointCurvature solvers for an optimisationDict, the
derivatives and constraint values the runs and the patchCurvature utility
write, and the study of a decomposed case's dC/db against differences and
its serial run."""

import re

import numpy as np


def adjoint_solver_entry(name, isConstraint, entries):
    """An adjointCurvature solver with one curvature objective, named
    <name>Curvature, of these entries."""
    return f"""
            {name}
            {{
                active          true;
                type            incompressible;
                solver          adjointCurvature;
                isConstraint    {isConstraint};
                objectives
                {{
                    type            incompressible;
                    objectiveNames
                    {{
                        {name}Curvature
                        {{
                            type            curvature;
                            weight          1;
                            {entries}
                        }}
                    }}
                }}
            }}"""


def replace_block(text, keyword, body):
    """text with the dictionary block 'keyword { ... }' replaced."""
    start = text.index(keyword)
    i = text.index("{", start)
    depth = 0
    for j in range(i, len(text)):
        depth += {"{": 1, "}": -1}.get(text[j], 0)
        if depth == 0:
            return text[:start] + keyword + "\n        {" + body + \
                "\n        }" + text[j + 1:]
    raise ValueError(f"unbalanced block {keyword}")


def read_derivatives(path):
    """(control point, dJ/db) rows of an adjointCurvatureDerivatives file."""
    rows = np.loadtxt(path, comments="#", ndmin=2)
    return rows[:, 1:]


def constraint_values(output):
    """Constraint value of each time of a patchCurvature utility log."""
    values = {}
    for block in re.split(r"\nTime = ", output)[1:]:
        time = int(float(block.split()[0]))
        match = re.search(r"constraint value = (\S+)", block)
        values[time] = float(match.group(1))
    return values


def derivative_study(root, parallel, env, solvers, patch_options,
                     aggregates, flow_fields, step, dominant):
    """dC/db of a decomposed case (two processors, prepared by its
    tutorial's Allrun.pre in root/parallel) with the adjointCurvature
    solvers given ({name: dict(isConstraint, entries)}) instead of its
    own, over two cycles, against the serial run of the reconstructed case
    and central differences of the constraint under the parameterisation's
    own mesh movement (Test-moveControlPoints by step at the three most
    dominant control points of each solver, the patchCurvature utility
    with patch_options and the solver's aggregate on each moved mesh).
    flow_fields: the flow adjoint's fields in processor*/0, which go
    (reconstructPar cannot read their conditions without their solver).
    Returns dict(parallel, serial: {(name, cycle): dC/db}, differences:
    {name: {(cp, direction): difference}}, checked: {name: cps}, C:
    {"parallel"|"serial": {time: constraint value}}, log, utility)."""
    import os
    import shutil
    from foamcase import mpirun, run

    path = os.path.join(parallel, "system", "optimisationDict")
    with open(path) as f:
        text = f.read()
    text = replace_block(text, "adjointSolvers", "".join(
        adjoint_solver_entry(name, **settings)
        for name, settings in solvers.items()))
    with open(path, "w") as f:
        f.write(text)
    run(["foamDictionary", "-entry", "endTime", "-set", "2",
         "system/controlDict"], parallel, env)
    for processor in ("processor0", "processor1"):
        for field in flow_fields:
            os.remove(os.path.join(parallel, processor, "0", field))

    # The serial case: the decomposed one reconstructed (binary points, so
    # the same coordinates), before either runs
    serial = os.path.join(root, "serial")
    os.makedirs(serial)
    for d in ("constant", "system", "processor0", "processor1"):
        shutil.copytree(os.path.join(parallel, d), os.path.join(serial, d))
    run(["reconstructParMesh", "-constant"], serial, env)
    run(["reconstructPar", "-withZero"], serial, env)
    for d in ("processor0", "processor1"):
        shutil.rmtree(os.path.join(serial, d))
    fd = os.path.join(root, "fd")
    shutil.copytree(serial, fd)

    _, outParallel = run(mpirun(2) + ["adjointOptimisationFoam",
                                      "-parallel"], parallel, env)
    run(["adjointOptimisationFoam"], serial, env)

    def derivatives(case):
        return {(name, cycle): read_derivatives(os.path.join(
            case, "optimisation", "adjointCurvatureDerivatives",
            f"{name}{cycle}")) for name in solvers for cycle in (1, 2)}
    decomposed, undecomposed = derivatives(parallel), derivatives(serial)

    # Central differences of the constraints at the start, at the
    # dominant components of the decomposed run's first derivatives
    checked = {}
    for name in solvers:
        dCdb = decomposed[(name, 1)]
        scale = np.abs(dCdb).max()
        order = np.argsort(-np.abs(dCdb).max(axis=1))
        checked[name] = [int(cp) for cp in order[:3]
                         if np.abs(dCdb[cp]).max() >= dominant * scale]
    cps = sorted({cp for cps in checked.values() for cp in cps})
    run(["Test-moveControlPoints", "-cps", f"({' '.join(map(str, cps))})",
         "-directions", "(0 1 2)", "-h", repr(step)], fd, env)
    differences = {}
    utility = {}
    for name, aggregate in aggregates.items():
        _, pc = run(["patchCurvature", *patch_options, "-aggregate",
                     aggregate, "-noZero", "-noWriteFields"], fd, env)
        values = constraint_values(pc)
        utility[name] = pc
        sample = 0
        result = {}
        for cp in cps:
            for d in (0, 1, 2):
                plus, minus = values[sample + 1], values[sample + 2]
                result[(cp, d)] = (plus - minus) / (2 * step)
                sample += 2
        differences[name] = result
    # The constraint of the designs of times 1 and 2 (the mesh of time 2
    # moved by the first update), at full precision
    C = {}
    for kind, case, prefix in (("parallel", parallel, mpirun(2)),
                               ("serial", serial, [])):
        _, pc = run(prefix + ["patchCurvature", *patch_options, "-noZero",
                              "-noWriteFields"]
                    + (["-parallel"] if prefix else []), case, env)
        C[kind] = constraint_values(pc)
    return dict(parallel=decomposed, serial=undecomposed,
                differences=differences, checked=checked, C=C,
                log=outParallel, utility=utility)
