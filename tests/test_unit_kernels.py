# SPDX-License-Identifier: GPL-3.0-or-later
"""The C++ unit tests of the kernels (tests/unit), run through pytest."""

import shutil
import subprocess


def test_kernels_on_hand_worked_cases():
    """Every check of Test-curvatureKernels passes (tolerance 1e-12 there:
    the expected values are exact fractions or closed forms)."""
    exe = shutil.which("Test-curvatureKernels")
    assert exe, "Test-curvatureKernels is not built: run ./Allwmake"
    run = subprocess.run([exe], capture_output=True, text=True, timeout=120)
    failures = [l for l in run.stdout.splitlines() if l.startswith("FAIL")]
    assert run.returncode == 0 and not failures, "\n".join(failures) or run.stderr
    assert " passed, 0 failed" in run.stdout


def test_kernel_derivatives_against_finite_differences():
    """Every check of Test-curvatureDerivatives passes: each kernel's
    derivative (the element, each scheme's fractions at 60, 89.3, 100 and
    120 degrees, the per-point adjoints, every aggregate's derivatives
    with respect to the face and point values and areas, the virtual
    centres, the validFans weights, the section sums) against central
    differences, 1e-6 relative (their error is near 1e-10 there)."""
    exe = shutil.which("Test-curvatureDerivatives")
    assert exe, "Test-curvatureDerivatives is not built: run ./Allwmake"
    run = subprocess.run([exe], capture_output=True, text=True, timeout=120)
    failures = [l for l in run.stdout.splitlines() if l.startswith("FAIL")]
    assert run.returncode == 0 and not failures, "\n".join(failures) or run.stderr
    assert " passed, 0 failed" in run.stdout
    assert int(run.stdout.split(" passed")[0].split()[-1]) > 400
