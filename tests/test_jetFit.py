# SPDX-License-Identifier: GPL-3.0-or-later
"""The jet-fitting kernels (src/curvature/kernels/jetFit, adaptiveJetFit)
on neighbourhoods sampled from analytic surfaces, through
tests/unit/Test-jetFit (one run per check; this file states the
tolerances).

The neighbourhoods (tests/unit/Test-jetFit/sampling.H): a hexagonal
lattice of spacing h, rings 1-4 (61 points), each point moved by up to
0.3 h (irregular samples), lifted onto the surface isometrically at the
centre.  Surfaces: a unit sphere, the torus R = 2, r = 1 at points of
K > 0 (outer equator), K < 0 (inner equator) and K = 0 (top), the saddle
z = (x^2 - y^2)/2, the catenoid and the thesis's uv surface (u + v, u - v,
u v) at (1, 1).
"""

import collections
import math
import shutil
import subprocess

import pytest

SURFACES = ("sphere", "torusOuter", "torusInner", "torusTop", "saddle",
            "catenoid", "uvSurface")
DEGREES = (2, 3, 4)
NOISES = ("0", "0.001", "0.01")


def run_check(name):
    """The lines of `Test-jetFit -check name`, split into words."""
    exe = shutil.which("Test-jetFit")
    assert exe, "Test-jetFit is not built: run ./Allwmake"
    run = subprocess.run([exe, "-check", name], capture_output=True,
                         text=True, timeout=300)
    assert run.returncode == 0, run.stdout + run.stderr
    return [line.split() for line in run.stdout.splitlines() if line.strip()]


def fields(words, start):
    """Dict of the name-value pairs from words[start:]."""
    return {words[k]: words[k + 1] for k in range(start, len(words) - 1, 2)}


@pytest.fixture(scope="module")
def adjoint_lines():
    return [w for w in run_check("adjoint") if w[0] == "ADJOINT"]


@pytest.fixture(scope="module")
def convergence():
    """(surface, degree, ring) -> list of (h, eH, eK, eTotal)."""
    table = collections.defaultdict(list)
    for w in run_check("convergence"):
        if w[0] != "CONVERGENCE":
            continue
        f = fields(w, 2)
        table[(w[1], int(f["degree"]), int(f["ring"]))].append(
            (float(f["h"]), float(f["H"]), float(f["K"]), float(f["total"])))
    return table


@pytest.fixture(scope="module")
def noise_table():
    """(noise, surface) -> {config: (eH, eK, eTotal, extra fields)}."""
    table = collections.defaultdict(dict)
    for w in run_check("noise"):
        if w[0] != "NOISE":
            continue
        f = fields(w, 4)
        table[(w[1], w[2])][w[3]] = (float(f["H"]), float(f["K"]),
                                     float(f["total"]), f)
    return table


@pytest.mark.parametrize("degree", DEGREES)
@pytest.mark.parametrize("surface", SURFACES)
def test_adjoint_against_central_differences(adjoint_lines, surface, degree):
    """dC/dx of C = a H + b K + c score of one fit (random a, b, c; the
    frame's dependence on the points included) against central differences
    with step 1e-6 h, three neighbourhoods per ring (1-4) with noise of
    0.1 % of h: max |analytic - FD| <= 1e-6 max |analytic|.  The FD error
    is truncation (h^2 f''' ~ 1e-12 relative) and round-off (1e-16/1e-7
    times the solve's condition, below 100): measured at most 2.5e-8.  Fits
    with fewer samples than coefficients (degree 3 and 4 on the 1-ring, 7
    samples) are the only ones rejected."""
    lines = [w for w in adjoint_lines
             if w[1] == surface and int(w[3]) == degree]
    checked = [w for w in lines if "relativeError" in w]
    rejected = [w for w in lines if "rejected" in w]
    assert len(checked) == (12 if degree == 2 else 9), lines
    assert all(int(w[5]) == 1 and int(w[w.index("samples") + 1]) < (
        (degree + 1) * (degree + 2) // 2) for w in rejected), rejected
    errors = [float(w[w.index("relativeError") + 1]) for w in checked]
    assert max(errors) <= 1e-6, errors


@pytest.mark.parametrize("degree", DEGREES)
@pytest.mark.parametrize("surface", SURFACES)
def test_convergence_order(convergence, surface, degree):
    """Observed order of H, K and k1^2 + k2^2 (RMS over 20 irregular
    neighbourhoods, h = 0.1, 0.05, 0.025, 0.0125) over the 2- and 3-ring:
    at least d - 1 - 0.1 for degree d at each of the two finest
    refinements.  A degree-d jet's second derivatives on generic samples
    converge as O(h^(d-1)) (Cazals and Pouget 2005, thm. 2); where the
    surface is symmetric about the point (sphere, the torus's equators)
    the odd terms vanish and degrees 2 and 4 gain one order (measured 2.0
    and 4.0).  The 0.1 is the pre-asymptotic spread measured (the
    smallest order, 0.97, is K of degree 2 at the torus's top)."""
    for ring in (2, 3):
        rows = sorted(convergence[(surface, degree, ring)], reverse=True)
        assert len(rows) == 4
        for q, name in ((1, "H"), (2, "K"), (3, "total")):
            errors = [r[q] for r in rows]
            orders = [math.log2(errors[i] / errors[i + 1]) for i in range(3)]
            assert min(orders[1:]) >= degree - 1 - 0.1, (ring, name, orders)


@pytest.mark.parametrize("surface", SURFACES)
def test_higher_degree_is_more_accurate_at_fine_spacing(convergence, surface):
    """At h = 0.0125 over the 2-ring the degree-4 fit's errors of H, K and
    the total curvature are below the degree-2 fit's (by a factor 30 at
    least: the orders differ by 2, 1 on the symmetric points)."""
    fine = {d: min(convergence[(surface, d, 2)]) for d in DEGREES}
    for q in (1, 2, 3):
        assert fine[4][q] * 30 < fine[2][q], fine


@pytest.fixture(scope="module")
def exactness_lines():
    return [w for w in run_check("exactness") if w[0] == "EXACTNESS"]


@pytest.mark.parametrize("degree", DEGREES)
def test_exact_on_polynomials_of_its_degree(exactness_lines, degree):
    """A random polynomial graph of the fit's degree, turned and moved by a
    random rigid motion, sampled irregularly (the fit in its frame) and on
    the symmetric lattice (even polynomials, through the covariance frame,
    which is then the polynomial's): |H - H_e| and |K - K_e| <= 1e-12
    (round-off of a solve whose condition number is at most 61; measured
    at most 1.6e-14)."""
    lines = [w for w in exactness_lines if int(w[2]) == degree]
    assert len(lines) == (5 if degree == 3 else 10), lines
    assert not any("rejected" in w for w in lines), lines
    for w in lines:
        f = fields(w, 4)
        assert float(f["errorH"]) <= 1e-12 * max(1, abs(float(f["H"]))), w
        assert float(f["errorK"]) <= 1e-12 * max(1, abs(float(f["K"]))), w
        assert float(f["residual"]) <= 1e-12, w


@pytest.fixture(scope="module")
def invariance_lines():
    return [w for w in run_check("invariance") if w[0] == "INVARIANCE"]


@pytest.mark.parametrize("surface", SURFACES)
def test_invariant_to_rigid_motions(invariance_lines, surface):
    """Three random rigid motions (translations up to 100 h): H, K, k1, k2
    change by at most 1e-10 relative (measured 7e-14), the residual and the
    score by 1e-9 (measured 4e-12: the translation costs the differences
    p - p_0 three digits), the normal turns with the points (1e-10) and so
    does the first principal direction (1 - |d1' . Q d1| <= 1e-8), for
    every degree and for the adaptive blend."""
    lines = [w for w in invariance_lines if w[1] == surface]
    assert len(lines) == 3 * 4
    for w in lines:
        start = 3 if w[2] == "degree" else 2
        f = {k: abs(float(v)) for k, v in fields(w, start + 1).items()}
        for key in ("H", "K", "k1", "k2"):
            assert f[key] <= 1e-10, w
        assert f["residual"] <= 1e-9 and f["score"] <= 1e-9, w
        assert f["normal"] <= 1e-10, w
        assert f["direction1"] <= 1e-8, w


def test_describe_completes_a_fit_to_the_last_bit():
    """A fit solved for its curvature only (as adaptiveJetFit solves the
    candidates below each ring set's top degree) leaves the residuals
    (rss, residual, score), k1, k2, the normal, the directions and the
    condition number unset, and describe() then gives the very values a
    full solve gives (the same arithmetic: tolerance 0), for degrees 2-4
    over 3 rings on every test surface."""
    lines = [w for w in run_check("describe") if w[0] == "DESCRIBE"]
    assert len(lines) == len(SURFACES) * len(DEGREES), lines
    for w in lines:
        f = fields(w, 4)
        assert f["deferred"] == "1", w
        for key in ("H", "K", "k1", "k2", "normal", "direction1",
                    "direction2", "condition", "score", "rss", "residual",
                    "variance"):
            assert float(f[key]) == 0, w


def test_sign_convention():
    """A sphere of radius 2, degree 4 over 3 rings at h = 0.1: with the
    orientation towards the centre H = +1/2 (convex seen from the side
    opposite to the orientation, as curvatureFields' H with its normal out
    of the fluid), away from it H = -1/2; K = 1/4 either way; the normal
    points to the orientation's side.  Tolerance 1e-4 (the fit's error at
    this spacing, measured 2.5e-5)."""
    lines = {w[2]: fields(w, 3) for w in run_check("sign") if w[0] == "SIGN"}
    assert float(lines["inward"]["H"]) == pytest.approx(0.5, abs=1e-4)
    assert float(lines["outward"]["H"]) == pytest.approx(-0.5, abs=1e-4)
    for side in ("inward", "outward"):
        assert float(lines[side]["K"]) == pytest.approx(0.25, abs=1e-4)
        assert float(lines[side]["normalDotOrientation"]) > 0.99


#: Worst measured ratios adaptive / best fixed over the 21 cases:
#: H 3.12 (catenoid, 0.1 %), K 2.32, total 2.32 (sphere, clean)
ADAPTIVE_FACTOR = {"H": 3.5, "K": 2.5, "total": 2.5}


@pytest.mark.parametrize("surface", SURFACES)
@pytest.mark.parametrize("noise", NOISES)
def test_adaptive_within_a_factor_of_the_best_fixed_fit(noise_table, noise,
                                                       surface):
    """RMS errors over 40 irregular neighbourhoods (h = 0.1) with noise of
    0, 0.1 % and 1 % of h (Gaussian per coordinate): the adaptive blend's
    error of H is at most 3.5 times, of K and of k1^2 + k2^2 at most 2.5
    times the smallest error of any fixed degree (2-4) and ring (1-4) for
    that surface and noise (an oracle's choice).  The factors are the
    worst measured (3.12, 2.32, 2.32) with a margin; the next test shows
    that no fixed choice comes near them on every case."""
    row = dict(noise_table[(noise, surface)])
    adaptive = row.pop("adaptive")
    assert len(row) >= 10
    for q, name in enumerate(("H", "K", "total")):
        best = min(v[q] for v in row.values())
        assert adaptive[q] <= ADAPTIVE_FACTOR[name] * best, (name, adaptive,
                                                              best)


def test_no_fixed_fit_is_as_robust(noise_table):
    """Over the same 21 cases, every fixed degree and ring is more than 5
    times worse than the best fixed one somewhere in k1^2 + k2^2 (measured:
    degree 4 over 3 rings, the most robust, 9.8 times; degree 4 over the
    2-ring, best when clean, 65 times with 1 % noise), where the adaptive
    blend stays within 2.5."""
    worst = collections.defaultdict(float)
    for row in noise_table.values():
        fixed = {k: v for k, v in row.items() if k != "adaptive"}
        best = min(v[2] for v in fixed.values())
        for k, v in fixed.items():
            worst[k] = max(worst[k], v[2] / best)
    assert len(worst) >= 10
    assert min(worst.values()) > 5, dict(worst)


def test_adaptive_degree_and_ring_follow_the_noise(noise_table):
    """The blend's weighted mean degree and ring: high degree on small
    rings where the samples are clean (mean degree >= 3.9, ring <= 2.5 on
    every surface; measured >= 3.95, <= 2.42), lower degrees on larger
    rings with 1 % noise (mean degree <= 2.9, ring >= 3.1; measured
    <= 2.79, >= 3.17)."""
    for surface in SURFACES:
        clean = noise_table[("0", surface)]["adaptive"][3]
        noisy = noise_table[("0.01", surface)]["adaptive"][3]
        assert float(clean["meanDegree"]) >= 3.9, (surface, clean)
        assert float(clean["meanRing"]) <= 2.5, (surface, clean)
        assert float(noisy["meanDegree"]) <= 2.9, (surface, noisy)
        assert float(noisy["meanRing"]) >= 3.1, (surface, noisy)


@pytest.fixture(scope="module")
def adaptive_adjoint_lines():
    return [w for w in run_check("adaptiveAdjoint")
            if w[0] == "ADAPTIVEADJOINT"]


@pytest.mark.parametrize("surface", SURFACES)
def test_adaptive_adjoint_against_central_differences(adaptive_adjoint_lines,
                                                      surface):
    """dC/dx of C = a H + b K of the adaptive blend (every candidate's
    sweep, the weights' derivative through the residuals, variances,
    distances and the reference) against central differences, three
    neighbourhoods each clean and with 0.1 % and 1 % noise: max |analytic -
    FD| <= 1e-4 max |analytic|.  The step is 1e-8 h: where the fits are
    nearly exact the weights turn over displacements of order 1e-6 h (the
    second derivatives grow as 1/bias^2), so larger steps measure that
    curvature (1e-6 h gives up to 0.24 on clean data, converging as the
    step squared); measured at most 1.2e-5, 1e-9 with noise."""
    lines = [w for w in adaptive_adjoint_lines if w[1] == surface]
    assert len(lines) == 9 and not any("rejected" in w for w in lines)
    errors = [float(w[w.index("relativeError") + 1]) for w in lines]
    assert max(errors) <= 1e-4, errors
