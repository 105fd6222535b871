# SPDX-License-Identifier: GPL-3.0-or-later
"""The commit message convention, .githooks/commit-msg: a subject of at
most 72 characters, then a blank line, then the body; bin/setup makes it
git's hook (core.hooksPath)."""

import os
import subprocess

import pytest

from foamcase import REPO_DIR

HOOK = os.path.join(REPO_DIR, ".githooks", "commit-msg")


def hook(tmp_path, message):
    path = tmp_path / "COMMIT_EDITMSG"
    path.write_text(message)
    proc = subprocess.run([HOOK, str(path)], capture_output=True, text=True)
    return proc.returncode, proc.stderr


@pytest.mark.parametrize("message", [
    "Say what changed\n\nWhy, with the numbers.\n",
    "x" * 72 + "\n",
    "Subject only\n",
    "Merge branch 'readme-manual'\n" + "x" * 100 + "\n",
    "# a comment git strips\nShort subject\n\nbody\n",
], ids=["subject and body", "72 characters", "subject only", "merge",
        "comment first"])
def test_accepted(tmp_path, message):
    code, err = hook(tmp_path, message)
    assert code == 0, err


@pytest.mark.parametrize("message, words", [
    ("x" * 73 + "\n\nbody\n", "73 characters, at most 72"),
    ("A subject\nand a second line at once\n", "second line must be blank"),
    ("\n\nbody only\n", "subject is empty"),
], ids=["73 characters", "no blank line", "no subject"])
def test_refused(tmp_path, message, words):
    code, err = hook(tmp_path, message)
    assert code == 1 and words in err, err


def test_setup_installs_it():
    with open(os.path.join(REPO_DIR, "bin", "setup")) as f:
        assert "config core.hooksPath .githooks" in f.read()
