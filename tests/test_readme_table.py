# SPDX-License-Identifier: GPL-3.0-or-later
"""The accuracy table of doc/accuracy.md is what tests/accuracy_table.py
prints."""

import pathlib
import subprocess
import sys

TESTS = pathlib.Path(__file__).resolve().parent


def test_readme_accuracy_table_matches_the_command():
    """Every row printed by the command stands in doc/accuracy.md as
    printed (exact text: the computation is deterministic)."""
    printed = subprocess.run(
        [sys.executable, str(TESTS / "accuracy_table.py")],
        capture_output=True, text=True, check=True, timeout=300,
    ).stdout
    readme = (TESTS.parent / "doc" / "accuracy.md").read_text()
    rows = [line for line in printed.splitlines() if line.startswith("|")]
    assert len(rows) > 10
    missing = [row for row in rows if row not in readme]
    assert not missing, ("doc/accuracy.md rows out of date:\n"
                         + "\n".join(missing))
