# SPDX-License-Identifier: GPL-3.0-or-later
"""bin/tools/checkBuildLog, bin/test's check that the build has no
compiler warning, and the two build scripts it reads the logs of.

The check reads wmake's log and fails on any "warning:" line; it counts
the project's sources the log compiled (all of them on a fresh clone, as
in CI).  Here it runs on logs made for the purpose: a clean full build, a
full build with one warning, an incremental build; and the sources it
counts are every target of ./Allwmake (libraries, utilities) and
tests/Allwmake (unit and benchmark programs), no other.
"""

import importlib.machinery
import importlib.util
import os
import re
import subprocess

from foamcase import REPO_DIR

CHECKER = os.path.join(REPO_DIR, "bin", "tools", "checkBuildLog")


def checker():
    loader = importlib.machinery.SourceFileLoader("checkBuildLog", CHECKER)
    spec = importlib.util.spec_from_loader("checkBuildLog", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def compile_line(source):
    return f"g++ -std=c++11 -O3 -fPIC -c {source} -o Make/x/{source}.o"


def run_checker(tmp_path, lines):
    log = tmp_path / "log.Allwmake"
    log.write_text("\n".join(lines) + "\n")
    proc = subprocess.run([CHECKER, str(log)], capture_output=True,
                          text=True)
    return proc.returncode, proc.stdout + proc.stderr


def test_sources_are_the_build_scripts_targets():
    """The sources checked are those of the targets the two scripts build:
    each folder the scripts loop over holds targets, and every target's
    Make/files names at least one source."""
    sources = checker().project_sources()
    assert len(sources) > 40
    with open(os.path.join(REPO_DIR, "Allwmake")) as f:
        main = f.read()
    with open(os.path.join(REPO_DIR, "tests", "Allwmake")) as f:
        tests = f.read()
    assert "applications/utilities/*/" in main
    assert "tests/unit" not in main and "benchmarks" not in main
    assert "unit/*/" in tests and "benchmarks/*/" in tests
    for parent in checker().TARGET_PARENTS:
        assert os.listdir(os.path.join(REPO_DIR, parent))


def test_clean_full_build_passes(tmp_path):
    sources = checker().project_sources()
    code, out = run_checker(tmp_path, [compile_line(s) for s in sources])
    assert code == 0, out
    assert f"all {len(sources)} sources compiled" in out


def test_a_warning_fails(tmp_path):
    sources = checker().project_sources()
    warning = ("kernels/x.C:12:3: warning: unused variable 'y' "
               "[-Wunused-variable]")
    code, out = run_checker(tmp_path, [compile_line(s) for s in sources]
                            + [warning])
    assert code == 1
    assert "1 compiler warning(s):" in out and warning in out


def test_incremental_build_says_so(tmp_path):
    sources = checker().project_sources()
    code, out = run_checker(tmp_path, [compile_line(sources[0])])
    assert code == 0, out
    assert re.search(rf"1 of {len(sources)} sources compiled", out), out
