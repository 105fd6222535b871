# SPDX-License-Identifier: GPL-3.0-or-later
"""Quiet set-up: bin/setup, bin/test and bin/tutorial
print one line per step and keep what apt, dpkg, pip and wmake print in a
log, whose end they show when a step fails.

This machine is set up already, so the idempotent path runs for real; a
fresh machine's noisy installs and a failing one are simulated by a PATH
with stand-ins for dpkg (every package missing) and apt-get (hundreds of
lines of progress, then success or an error), so nothing is installed.
The environment is a clean one (no OpenFOAM sourced), as on a fresh
machine, so bin/setup takes its Debian path.
"""

import os
import re
import stat
import subprocess
import sys

import pytest

from foamcase import REPO_DIR

#: Lines of progress a stand-in apt-get prints, as a real one does
NOISE = 500

#: bin/setup's steps: Debian packages, OpenFOAM's sources, lnInclude, Python
SETUP_STEPS = 4


def debian_packages():
    """The Debian packages bin/setup installs (its debianPackages list)."""
    with open(os.path.join(REPO_DIR, "bin", "setup")) as f:
        text = f.read()
    return re.search(r'debianPackages="([^"]*)"', text).group(1).split()


#: The number of packages a machine without any of them installs
N_DEBIAN_PACKAGES = len(debian_packages())


def write_script(path, text):
    path.write_text("#!/bin/sh\n" + text)
    path.chmod(path.stat().st_mode | stat.S_IEXEC)


def stand_ins(folder, apt_fails_on=None):
    """dpkg that finds no package, apt-get that prints NOISE lines and fails
    (exit 100, with an error line) for the subcommand apt_fails_on, and an
    install that refuses (bin/setup's only other write outside its tree)."""
    folder.mkdir()
    write_script(folder / "dpkg", "exit 1\n")
    fail = (f'[ "$1" = {apt_fails_on} ] && '
            '{ echo "E: simulated failure of apt-get $1" >&2; exit 100; }\n'
            if apt_fails_on else "")
    write_script(folder / "apt-get",
                 f'i=0; while [ $i -lt {NOISE} ]; do i=$((i + 1)); '
                 'echo "Get:$i stand-in progress line $i"; done\n'
                 + fail + "exit 0\n")
    write_script(folder / "install", 'echo "install: refused" >&2; exit 1\n')
    return folder


def clean_environment(tmp_path, fake=None, **extra):
    """HOME, a PATH of the system, this Python and the stand-ins, the setup
    log in tmp_path: no OpenFOAM environment sourced."""
    path = [os.path.dirname(sys.executable), "/usr/local/sbin",
            "/usr/local/bin", "/usr/sbin", "/usr/bin", "/sbin", "/bin"]
    if fake:
        path.insert(0, str(fake))
    env = {"HOME": os.environ.get("HOME", str(tmp_path)),
           "PATH": ":".join(path),
           "LIBCURVATURE_SETUP_LOG": str(tmp_path / "log.setup")}
    env.update(extra)
    return env


def run(command, env, timeout=900):
    proc = subprocess.run(command, cwd=REPO_DIR, env=env, text=True,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          timeout=timeout)
    return proc.returncode, proc.stdout.splitlines()


@pytest.fixture(scope="module")
def prepared():
    """The OpenFOAM tree bin/setup prepared on this machine (bin/test ran
    it before the tests)."""
    of_dir = os.environ.get("LIBCURVATURE_OPENFOAM_DIR",
                            "/opt/libcurvature/openfoam-v1912")
    assert os.path.isfile(os.path.join(of_dir, ".libcurvature-prepared")), (
        f"bin/setup has not prepared {of_dir}: run bin/setup first")
    return of_dir


def test_setup_again_is_one_line_per_step(tmp_path, prepared):
    """On a machine set up already: exit 0, exactly one line per step, each
    saying it is there, ready or done; lnInclude's own output only in the
    log, where it was prepared (once per OpenFOAM tree: its stamp)."""
    env = clean_environment(tmp_path)
    code, lines = run(["bin/setup"], env)
    assert code == 0, lines
    assert len(lines) == SETUP_STEPS, lines
    assert all(line.startswith("setup: ") for line in lines), lines
    assert any("all there" in line for line in lines), lines
    assert any(prepared in line for line in lines), lines
    assert "setup: lnInclude: ready" in lines, lines
    # Without the stamp, the step runs, its output in the log only
    stamp = os.path.join(prepared, ".libcurvature-lnInclude")
    with open(stamp) as f:
        kept = f.read()
    os.remove(stamp)
    try:
        code, lines = run(["bin/setup"], env)
    finally:
        if not os.path.exists(stamp):
            with open(stamp, "w") as f:
                f.write(kept)
    assert code == 0, lines
    assert len(lines) == SETUP_STEPS, lines
    assert any(line.startswith("setup: preparing lnInclude ... done")
               for line in lines), lines
    log = (tmp_path / "log.setup").read_text()
    assert "lnInclude" in log and log.count("\n") > len(lines)


def test_noisy_install_stays_in_the_log(tmp_path, prepared):
    """Every Debian package missing: the apt-get step prints one line (not
    its NOISE lines), which the log keeps in full."""
    fake = stand_ins(tmp_path / "bin")
    code, lines = run(["bin/setup"], clean_environment(tmp_path, fake))
    assert code == 0, lines
    assert len(lines) == SETUP_STEPS, lines
    assert any(line.startswith(
        f"setup: installing {N_DEBIAN_PACKAGES} Debian packages")
               and line.endswith(" s)") for line in lines), lines
    log = (tmp_path / "log.setup").read_text()
    # apt-get update and apt-get install
    assert log.count("stand-in progress line") == 2 * NOISE


def assert_failure_shows_log(code, lines, log, step):
    """Non-zero exit, the step named, the end of the log shown (the
    error line), its beginning not, the whole log kept."""
    assert code != 0, lines
    text = "\n".join(lines)
    assert any(line.startswith(f"setup: {step}")
               and line.endswith(" ... failed") for line in lines), text
    assert f"the last 40 lines of {log}" in text, text
    assert "E: simulated failure" in text, text
    assert "stand-in progress line 1\n" not in text + "\n", text
    assert len(lines) < 60, text
    assert "stand-in progress line 1\n" in log.read_text()


def test_failing_install_shows_the_log(tmp_path, prepared):
    """apt-get install fails: the Debian step says so, shows the log's end
    and bin/setup stops with apt-get's exit code."""
    fake = stand_ins(tmp_path / "bin", apt_fails_on="install")
    code, lines = run(["bin/setup"], clean_environment(tmp_path, fake))
    assert code == 100
    assert_failure_shows_log(code, lines, tmp_path / "log.setup",
                             f"installing {N_DEBIAN_PACKAGES} Debian packages")


def test_bogus_openfoam_dir_fails_clearly(tmp_path, prepared):
    """LIBCURVATURE_OPENFOAM_DIR names a tree that does not exist: setup
    goes for Debian's source package, whose download (apt-get source)
    fails; the tree is not created."""
    fake = stand_ins(tmp_path / "bin", apt_fails_on="source")
    (fake / "dpkg").unlink()   # the Debian packages are all there
    bogus = tmp_path / "no" / "openfoam"
    env = clean_environment(tmp_path, fake,
                            LIBCURVATURE_OPENFOAM_DIR=str(bogus))
    code, lines = run(["bin/setup"], env)
    assert lines[0] == "setup: Debian packages: all there", lines
    assert_failure_shows_log(code, lines, tmp_path / "log.setup",
                             "downloading Debian's openfoam source package")
    assert not bogus.exists()


def test_tutorial_prints_about_20_lines(tmp_path, prepared):
    """bin/tutorial as on a fresh machine (every Debian package installed,
    by the stand-in): at most 20 lines, the table of the sphere's curvature
    among them; the tutorial is cleaned after."""
    fake = stand_ins(tmp_path / "bin")
    try:
        code, lines = run(["bin/tutorial"], clean_environment(tmp_path, fake))
    finally:
        subprocess.run(["./Allclean"], cwd=os.path.join(
            REPO_DIR, "tutorials", "sphere"), env=dict(
                os.environ, PWD=os.path.join(REPO_DIR, "tutorials", "sphere")),
            capture_output=True)
    assert code == 0, "\n".join(lines)
    assert len(lines) <= 20, "\n".join(lines)
    assert any(line.startswith("tutorial: building") for line in lines)
    assert any(line.startswith("constraint value") for line in lines), lines
