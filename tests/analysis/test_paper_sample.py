"""The paper's sample calculation (Table 1 aircraft) against its published numbers.

The paper read R_β2, R_β4, R_β6 off hand-drawn charts by visual interpolation and
rounded its inputs (q ≈ 20 000 N/m² for 20 093) and intermediate results, so its numbers
differ from the exact chain by the amounts METHOD.md tabulates ("exact from Table 1").

How each tolerance is set: it is the difference between the paper's printed value and
the exact value of METHOD.md's table (both in the test's docstring), rounded up to the
next 0.5 %. A tolerance therefore says "the exact chain reproduces the paper as closely
as METHOD.md states, and no worse"; it is never an accuracy claim. The exact values
themselves are pinned to 1e-10 against an independent mpmath chain in
test_exact_chain.py, which is where a wrong digit is caught.
"""

from __future__ import annotations

import pytest

from gustreport import analyze, load_case
from tests.conftest import SAMPLE


@pytest.fixture(scope="module")
def results():
    return analyze(load_case(SAMPLE))


def rel(x: float, ref: float) -> float:
    return abs(x / ref - 1)


def test_sample_short_period_eq9(results):
    """k0α = 0.035, ζα = 0.29, γα = 2.25, sk0 = 20.8 (paper); exact 0.03607, 0.2920,
    2.301, 21.20: +3.0 %, +0.7 %, +2.3 %, +1.9 % (the paper's rounded q and ω0), hence
    3.5 %, 1.0 %, 2.5 %, 2.0 %."""
    lo = results.longitudinal
    assert rel(lo.k0, 0.035) < 0.035
    assert rel(lo.zeta, 0.29) < 0.010
    assert rel(lo.gamma, 2.25) < 0.025
    assert rel(lo.sk0, 20.8) < 0.020


def test_sample_longitudinal_integrals_fig1_fig2(results):
    """R_β2 = 0.155, R_β4 = 0.185 (read from Figs. 1, 2 "by interpolating between
    ζ = 0 and ζ = 0.5"); exact 0.1598, 0.1953: +3.1 %, +5.6 % (chart reading between
    curves a decade apart), hence 3.5 % and 6.0 %."""
    R = results.longitudinal.response_integrals
    assert rel(R.R2, 0.155) < 0.035
    assert rel(R.R4, 0.185) < 0.060


def test_sample_normal_load_factor_eq20(results):
    """Ā_n = 0.079 g/(m/s) (paper); exact 0.08081: +2.3 % (the chart-read R_β4 is 5.6 %
    low, and K_Φ goes with its square root), hence 2.5 %. The second line is the README's
    0.0808 to its four digits (a half unit: 5e-5)."""
    assert rel(results.longitudinal.A_bar_g_per_mps, 0.079) < 0.025
    assert results.longitudinal.A_bar_g_per_mps == pytest.approx(0.0808, abs=5e-5)


def test_sample_normal_load_factor_N0_eq21(results):
    """N0_n = 2.4 /s with R_β6 = 1.0 read from Fig. 3 (paper). Convention here: R_6 to
    β_max = 10 gives 1.085 (+8.5 %; METHOD.md: "within about 10 %"), hence 9.0 %, and
    N0_n = 2.457 /s (+2.4 %), hence 2.5 %. The last line: the README's 2.46 to its
    digits."""
    lo = results.longitudinal
    assert lo.response_integrals.beta_max == 10
    assert rel(lo.response_integrals.R6, 1.0) < 0.090
    assert rel(lo.N0_per_s, 2.4) < 0.025
    assert lo.N0_per_s == pytest.approx(2.46, abs=0.005)


def test_sample_flat_yaw_eq15(results):
    """k0β = 0.02, ζβ = 0.098, γβ = 2.83, sk0 = 12.0 (paper; "k0α" there is a
    misprint for k0β); exact 0.02042, 0.09791, 2.853, 12.00: +2.1 %, −0.1 %, +0.8 %,
    +0.02 %, hence 2.5 %, 0.5 %, 1.0 %, 0.5 %."""
    la = results.lateral
    assert rel(la.k0, 0.02) < 0.025
    assert rel(la.zeta, 0.098) < 0.005
    assert rel(la.gamma, 2.83) < 0.010
    assert rel(la.sk0, 12.0) < 0.005


def test_sample_lateral_integrals(results):
    """R_β2 = 0.78, R_β4 = 0.82, R_β6 = 2.4 (charts); exact 0.7488, 0.8184 and, to
    β_max = 10 (the paper's own truncation is not stated), 2.285: −4.0 %, −0.2 %,
    −4.8 %, hence 4.5 %, 0.5 %, 5.0 %."""
    R = results.lateral.response_integrals
    assert rel(R.R2, 0.78) < 0.045
    assert rel(R.R4, 0.82) < 0.005
    assert rel(R.R6, 2.4) < 0.050


def test_sample_tail_load_parameter_C2(results):
    """C_2 = −0.0395 (paper); exact −0.03958: +0.2 %, hence 0.5 %."""
    assert rel(results.lateral.C2, -0.0395) < 0.005


def test_sample_tail_load_eq22_units_slip(results):
    """Ā_yVT: the paper prints "369 N/m/sec". The exact value is 1198 N/(m/s); the
    same result expressed in newtons per ft/s is 1198 × 0.3048 = 365, within the
    chart-reading error of 369: a slip in the paper's metric conversion, not in the
    method. Both facts are pinned: 1198 to its digits, and 365.2 against 369 (−1.0 %,
    hence 1.5 %)."""
    A = results.lateral.A_bar_N_per_mps
    assert pytest.approx(1198, abs=0.5) == A
    assert rel(A * 0.3048, 369) < 0.015


def test_sample_tail_load_N0_eq23(results):
    """N0_VT = 1.04 /s (paper); exact 1.019 /s with β_max = 10: −2.0 %, hence 2.5 %.
    The last line: the README's 1.02 to its digits."""
    assert rel(results.lateral.N0_per_s, 1.04) < 0.025
    assert results.lateral.N0_per_s == pytest.approx(1.02, abs=0.005)


def test_sample_untruncated_R6_shows_truncation_matters(results):
    """Untruncated R_6 is 7.04 (longitudinal) and 22.3 (lateral), about 7 and 10
    times the β_max = 10 values, so N0 depends strongly on the truncation.

    (METHOD.md quotes ≈7.4 and ≈22.9; a 30-digit mpmath evaluation gives 7.0376 and
    22.292, pinned in test_exact_chain.py.)"""
    lo, la = results.longitudinal.response_integrals, results.lateral.response_integrals
    assert lo.R6_untruncated == pytest.approx(7.0376, rel=1e-4)
    assert la.R6_untruncated == pytest.approx(22.292, rel=1e-4)
