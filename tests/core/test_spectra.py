"""The gust spectra and the response frequency functions of gustreport.core.spectra, and
N0 against the truncation (core.responses.n0_against_beta_max), against the paper's
formulas written out here in mpmath (Eqs. 4, 12, 15, 17, 21), not against the code.

These functions feed the report's curves and the verification of the core; ``make
mutation`` found that no fast test of the core checked them (docs/testing.md).
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest

from gustreport.core.model import Mode
from gustreport.core.responses import n0_against_beta_max
from gustreport.core.spectra import attenuation, gust_psd, response_gain_squared

from .reference_data import load_integral_references

OMEGAS = [0.0, 0.05, 0.4, 3.0, 40.0]  # rad/s: below, at and far beyond the knee


def mp_von_karman(omega, L, U, sigma):
    """Eq. (4): σ² L/(πU) [1 + 8/3 (1.339 Lω/U)²] / [1 + (1.339 Lω/U)²]^(11/6)."""
    x2 = (mpmath.mpf("1.339") * L * omega / U) ** 2
    return (
        sigma**2
        * L
        / (mpmath.pi * U)
        * (1 + mpmath.mpf(8) / 3 * x2)
        / (1 + x2) ** (mpmath.mpf(11) / 6)
    )


def mp_dryden(omega, L, U, sigma):
    """Dryden: σ² L/(πU) [1 + 3 (Lω/U)²] / [1 + (Lω/U)²]²."""
    x2 = (mpmath.mpf(L) * omega / U) ** 2
    return sigma**2 * L / (mpmath.pi * U) * (1 + 3 * x2) / (1 + x2) ** 2


@pytest.mark.parametrize(
    ("spectrum", "formula"), [("von-karman", mp_von_karman), ("dryden", mp_dryden)]
)
def test_gust_psd_is_the_formula_of_its_spectrum(spectrum, formula):
    L, U, sigma = 762.0, 95.0, 1.7
    got = gust_psd(np.array(OMEGAS), L, U, sigma=sigma, spectrum=spectrum)
    with mpmath.workdps(30):
        expected = [float(formula(mpmath.mpf(w), L, U, sigma)) for w in OMEGAS]
    np.testing.assert_allclose(got, expected, rtol=1e-14, atol=0)


def test_gust_psd_default_is_von_karman_with_unit_sigma():
    with mpmath.workdps(30):
        expected = float(mp_von_karman(mpmath.mpf("0.4"), 762.0, 95.0, 1))
    assert gust_psd(0.4, 762.0, 95.0) == pytest.approx(expected, rel=1e-14)


def test_gust_psd_names_the_spectra_for_an_unknown_one():
    with pytest.raises(ValueError, match=r"von-karman, dryden; got 'kaimal'"):
        gust_psd(0.4, 762.0, 95.0, spectrum="kaimal")


def test_attenuation_is_exp_of_minus_a_k0_beta():
    """Eq. (17): |φ|² = e^(−a k0 β); e^(−1) at a k0 β = 1, 1 at β = 0."""
    got = attenuation(np.array([0.0, 2.0, 10.0]), 0.5)
    np.testing.assert_allclose(got, [1.0, float(mpmath.exp(-1)), float(mpmath.exp(-5))],
                               rtol=1e-15)  # fmt: skip


@pytest.mark.parametrize("beta", [0.0, 0.3, 1.0, 1.7, 12.0])
def test_response_gain_squared_is_eq_12(beta):
    """[β⁴ + e β²] / [(1 − β²)² + 4ζ²β²] · e^(−a k0 β), written out in mpmath; at β = 1
    with no attenuation it is (1 + e)/(4ζ²)."""
    zeta, weight, ak0 = 0.292, 0.10903, 0.029
    with mpmath.workdps(30):
        b, z = mpmath.mpf(beta), mpmath.mpf(zeta)
        expected = float(
            (b**4 + weight * b**2) / ((1 - b**2) ** 2 + 4 * z**2 * b**2) * mpmath.exp(-ak0 * b)
        )
    assert response_gain_squared(beta, zeta, weight, ak0) == pytest.approx(expected, rel=1e-14)
    assert response_gain_squared(1.0, zeta, weight, 0.0) == pytest.approx(
        (1 + weight) / (4 * zeta**2), rel=1e-15
    )


@pytest.mark.parametrize(("ak0", "sk0", "zeta"), [(0.001, 5000.0, 0.7), (1.0, 0.3, 1.5)])
def test_n0_against_beta_max_is_eq_21_with_r6_truncated_there(ak0, sk0, zeta):
    """N0 = (ω0/2π) [(R_6 + e R_4)/(R_4 + e R_2)]^½ with R_2, R_4 to infinity and R_6 to
    β_max (10, and untruncated), the R from the stored 30-digit mpmath references."""
    points, refs = load_integral_references()
    rows = {bm: refs[i] for i, (a, s, z, bm) in enumerate(points) if (a, s, z) == (ak0, sk0, zeta)}
    assert sorted(rows) == [10.0, math.inf]
    mode = Mode(omega0=6.7692, zeta=zeta, gamma=1.2, k0=0.0362, sk0=sk0, ak0=ak0)
    weight = 0.10903
    got = n0_against_beta_max(mode, weight, [10.0, math.inf])
    expected = []
    for beta_max in (10.0, math.inf):
        _, r2, r4, r6 = rows[beta_max]
        ratio = (r6 + weight * r4) / (r4 + weight * r2)
        expected.append(mode.omega0 / (2 * math.pi) * math.sqrt(ratio))
    np.testing.assert_allclose(got, expected, rtol=1e-11, atol=0)
    assert got[0] < got[1]  # the R_6 tail beyond 10 counted: a higher N0
