# SPDX-License-Identifier: GPL-3.0-or-later
"""The C++ unit tests of the kernels (tests/unit), one pytest item a check.

Test-curvatureKernels checks the kernels on cases worked by hand
(tolerance 1e-12: the expected values are exact fractions or closed
forms); Test-curvatureDerivatives checks each kernel's derivative against
central differences (1e-6 relative to the largest derivative: their error
is near 1e-10 there).  Each program prints one PASS or FAIL line per check;
each line is an item here, so a failure names its check.  A program that
is missing, exits non-zero or runs another number of checks than it has
is a failure too (a run that executes no check cannot pass).
"""

import re
import shutil
import subprocess

import pytest

#: The programs and the number of checks each runs (a check added or lost
#: changes it here too)
PROGRAMS = {"Test-curvatureKernels": 142, "Test-curvatureDerivatives": 869}

LINE = re.compile(r"^(PASS|FAIL) (.*?): (expected|max difference|sizes) ")

_runs = {}


def run_program(program):
    """(returncode, {check: (passed, line)}, output) of one run, cached."""
    if program not in _runs:
        exe = shutil.which(program)
        if exe is None:
            _runs[program] = (None, {}, f"{program} is not built: ./Allwmake")
        else:
            run = subprocess.run([exe], capture_output=True, text=True,
                                 timeout=300)
            checks = {}
            for line in run.stdout.splitlines():
                m = LINE.match(line)
                if m:
                    name, k = m.group(2), 2
                    while name in checks:
                        name = f"{m.group(2)} #{k}"
                        k += 1
                    checks[name] = (m.group(1) == "PASS", line)
            _runs[program] = (run.returncode, checks,
                              run.stdout + run.stderr)
    return _runs[program]


def pytest_generate_tests(metafunc):
    if "check" in metafunc.fixturenames:
        params = []
        for program in PROGRAMS:
            _, checks, _ = run_program(program)
            params += [pytest.param(program, name, id=f"{program}:{name}")
                       for name in checks]
        metafunc.parametrize("program, check", params)


def test_check(program, check):
    passed, line = run_program(program)[1][check]
    assert passed, line


@pytest.mark.parametrize("program", sorted(PROGRAMS))
def test_program_ran_every_check(program):
    code, checks, output = run_program(program)
    assert code == 0, output[-3000:]
    assert len(checks) == PROGRAMS[program], (
        f"{program} ran {len(checks)} checks, not {PROGRAMS[program]}")
    last = output.strip().splitlines()[-1]
    assert last.startswith(f"{len(checks)} passed, 0 failed"), last
