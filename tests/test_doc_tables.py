# SPDX-License-Identifier: GPL-3.0-or-later
"""One source for each documentation table.

Headers are the manual (users read them and Doxygen), so a table is shown
where a user looks for it, but it has one source, and every copy must say
the same: a copy that drifts from its source fails here, and so does a
source that drifts from the code it documents.
- curvatureConstraint's entries table (the source) is copied into the
  patchCurvature function object's and the curvature objective's headers;
  its properties are the keywords the constraint reads
  (curvatureConstraint::keywords and the cotangent estimator's).
- curvatureQuantity's table lists exactly the quantities of its code.
- curvatureFlags' table lists exactly the flags of its code.
- the README's table of entries and options lists, in its column of each
  utility, exactly the options of that utility's -help.
"""

import os
import re

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SRC = os.path.join(REPO, "src")


def read(path):
    with open(os.path.join(SRC, path)) as f:
        return f.read()


def tables(text, heading):
    """The doxygen tables of a text whose first column is headed heading:
    a list of {first column: the row, normalised}."""
    found = []
    for body in re.findall(r"\\table\n(.*?)\\endtable", text, re.S):
        lines = body.strip().splitlines()
        if lines[0].split("|")[0].strip() != heading:
            continue
        rows = {}
        for line in lines[1:]:
            cells = [c.strip() for c in line.split("|")]
            if cells and cells[0]:
                rows[cells[0]] = " | ".join(cells)
        found.append(rows)
    return found


CONSTRAINT = "curvature/constraint/curvatureConstraint/curvatureConstraint.H"
COPIES = [
    "curvature/functionObjects/patchCurvature/patchCurvature.H",
    "curvatureAdjoint/objectiveCurvature/objectiveCurvature.H",
]


def constraint_table():
    [source] = [t for t in tables(read(CONSTRAINT), "Property") if "p" in t]
    return source


def test_constraint_table_is_what_the_constraint_reads():
    code = read("curvature/constraint/curvatureConstraint/curvatureConstraint.C")
    body = code[code.index("Foam::curvatureConstraint::keywords()"):]
    body = body[:body.index("return names;")]
    keywords = set(re.findall(r'"(\w+)"', body))
    cotangent = read("curvature/estimators/cotangent/cotangent.C")
    body = cotangent[cotangent.index("cotangent::keywords()"):]
    body = body[:body.index("}")]
    keywords |= set(re.findall(r'"(\w+)"', body)) - {"Coeffs"}
    assert keywords == set(constraint_table()), (
        keywords ^ set(constraint_table()))


def test_copies_of_the_constraint_table_are_the_same():
    source = constraint_table()
    for copy in COPIES:
        candidates = [t for t in tables(read(copy), "Property")
                      if "scheme" in t]
        assert candidates, f"{copy} has no copy of the entries table"
        copied = candidates[0]
        for keyword, row in source.items():
            assert copied.get(keyword) == row, (copy, keyword, copied.get(keyword))


def test_quantity_table_is_the_code():
    header = read("curvature/io/curvatureQuantity/curvatureQuantity.H")
    [table] = tables(header, "Name")
    documented = set()
    for names in table:
        documented |= {n.strip() for n in names.split(",")}
    code = read("curvature/io/curvatureQuantity/curvatureQuantity.C")
    defined = set(re.findall(r'^\s*\{\s*\n\s*"(\w+)", "', code, re.M))
    assert len(defined) > 10
    assert documented == defined, documented ^ defined


def test_flags_table_is_the_code():
    header = read("curvature/core/curvatureFlags/curvatureFlags.H")
    [table] = tables(header, "Flag")
    documented = set(table)
    code = read("curvature/core/curvatureFlags/curvatureFlags.C")
    names = code[code.index("flagNames"):code.index("});")]
    defined = set(re.findall(r'"(\w+)"', names))
    assert len(defined) >= 12
    assert documented == defined, documented ^ defined


#: OpenFOAM's own options, which the README names as OpenFOAM's
OPENFOAM_OPTIONS = {"case", "doc", "help", "help-compat", "help-full",
                    "decomposeParDict", "parallel", "region", "constant",
                    "latestTime", "noZero", "time"}


def utility_options(name, env):
    """The options of a utility's -help, OpenFOAM's left out."""
    import subprocess
    out = subprocess.run([name, "-help"], env=env, capture_output=True,
                         text=True).stdout
    options = set(re.findall(r"^  -([\w-]+)", out, re.M))
    assert len(options) > 10, out
    return options - OPENFOAM_OPTIONS


def readme():
    with open(os.path.join(REPO, "README.md")) as f:
        return f.read()


def options_table():
    """The README's one table of entries and options (section "## Entries
    and options"): a list of rows, each {column heading: cell}.  Its
    columns surfaceCurvature and patchCurvature hold the options of each
    utility, as `-name` (or "-" where it takes none)."""
    text = readme()
    section = text[text.index("## Entries and options"):]
    section = section[:section.index("\n## ")]
    lines = [line for line in section.splitlines() if line.startswith("|")]
    split = [[c.strip() for c in line.strip().strip("|").split("|")]
             for line in lines]
    heading, rows = split[0], split[2:]
    assert {"surfaceCurvature", "patchCurvature"} <= set(heading), heading
    assert all(len(row) == len(heading) for row in rows), rows
    return [dict(zip(heading, row)) for row in rows]


def documented_options(utility):
    """The options the README's table gives for one utility."""
    documented = set()
    for row in options_table():
        documented |= set(re.findall(r"`-([\w-]+)", row[utility]))
    return documented


def test_readme_lists_the_options_of_surfaceCurvature(env):
    """The README's table of entries and options has, in its column
    surfaceCurvature, every option the utility takes, and no other."""
    documented = documented_options("surfaceCurvature")
    options = utility_options("surfaceCurvature", env)
    assert documented == options, documented ^ options


def test_readme_lists_the_options_of_patchCurvature(env):
    """The README's table of entries and options has, in its column
    patchCurvature, every option the utility takes, and no other."""
    documented = documented_options("patchCurvature")
    options = utility_options("patchCurvature", env)
    assert documented == options, documented ^ options
