# SPDX-License-Identifier: GPL-3.0-or-later
"""What the tests of the curvature constraint in adjointOptimisationFoam
share (test_adjoint.py on the sbend, test_adjoint3D.py on the motorBike):
adjointCurvature solvers for an optimisationDict, and the derivatives and
constraint values the runs and the patchCurvature utility write."""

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
