"""gustreport.core.responses: the integrals of many modes in one call, the tail-load gain
and N0 against the R_6 truncation, against response_integrals called point by point and
the formulas of Eqs. (15), (21) written out here."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gustreport.core.integrals import response_integrals
from gustreport.core.model import Mode
from gustreport.core.responses import (
    ResponseIntegrals,
    characteristic_frequency,
    evaluate_integrals_many,
    n0_against_beta_max,
    response_from_integrals,
    tail_load_gain,
)

MODES = [
    Mode(omega0=5.0, zeta=0.3, gamma=1.5, k0=0.03, sk0=21.2, ak0=0.024),
    Mode(omega0=2.0, zeta=0.6, gamma=2.0, k0=0.2, sk0=8.0, ak0=0.5),  # 0 < ak0 < 1
    Mode(omega0=3.0, zeta=1.4, gamma=1.2, k0=0.0, sk0=4.0, ak0=0.0),  # no attenuation
]


@pytest.mark.parametrize("beta_max", [10.0, None])
@pytest.mark.parametrize("spectrum", ["von-karman", "dryden"])
def test_integrals_of_many_modes_are_those_of_each_mode(beta_max, spectrum):
    modes = MODES if beta_max is not None else MODES[:2]  # a = 0 needs a finite beta_max
    got = evaluate_integrals_many(modes, beta_max, spectrum=spectrum)
    for m, r in zip(modes, got, strict=True):
        ref = response_integrals(m.ak0, m.sk0, m.zeta, beta_max, spectrum=spectrum)
        # to rounding: one call over all modes may use more panels than one mode alone
        np.testing.assert_allclose([r.R0, r.R2, r.R4, r.R6], ref, rtol=1e-13, atol=0)
        assert r.beta_max == beta_max
        if m.ak0 > 0:
            full = response_integrals(m.ak0, m.sk0, m.zeta, None, spectrum=spectrum)[3]
            assert r.R6_untruncated == pytest.approx(full, rel=1e-13)
        else:
            assert r.R6_untruncated is None
        assert all(type(x) is float for x in (r.R0, r.R2, r.R4, r.R6))
    if spectrum == "von-karman":  # the default spectrum
        assert evaluate_integrals_many(modes, beta_max) == got


def test_tail_load_gain_by_hand():
    # q S (C_y_beta)_VT / U, Eq. (15): 20 kPa * 30 m^2 * -0.5 / 200 m/s = -1500 N per m/s
    assert tail_load_gain(20_000.0, 30.0, 200.0, -0.5) == pytest.approx(-1500.0, rel=1e-15)


def test_n0_against_beta_max_is_eq_21_at_each_truncation():
    m, e = MODES[0], 0.4
    limits = np.array([5.0, 10.0, 50.0])
    for spectrum in ("von-karman", "dryden"):
        got = n0_against_beta_max(m, e, limits, spectrum=spectrum)
        for n0, b in zip(got, limits, strict=True):
            _, R2, R4, R6 = response_integrals(m.ak0, m.sk0, m.zeta, b, spectrum=spectrum)
            expected = m.omega0 / (2 * math.pi) * math.sqrt((R6 + e * R4) / (R4 + e * R2))
            assert n0 == pytest.approx(expected, rel=1e-14)


# Eq. (21) by hand: omega0 = 2 pi (so omega0/2pi = 1), e = 2, R_2 = 0.5, R_4 = 1, R_6 = 3:
# N0 = [(R_6 + e R_4)/(R_4 + e R_2)]^(1/2) = (5/2)^(1/2); K = (R_4 + e R_2)^(1/2) = 2^(1/2).
TWO_PI = 2 * math.pi


def test_characteristic_frequency_of_floats_is_a_float():
    """Scalars in, float out (its docstring): a plain float, with the value of Eq. (21)."""
    n0 = characteristic_frequency(TWO_PI, 0.5, 1.0, 3.0, 2.0)
    assert type(n0) is float
    assert n0 == pytest.approx(math.sqrt(2.5), rel=1e-15)


def test_characteristic_frequency_broadcasts_floats_with_arrays():
    """Arrays in, array out, each element Eq. (21) of its own values, also where some of
    R_2, R_4, R_6 are floats and the others arrays (numpy broadcasting)."""
    R2, R4, R6 = np.array([0.5, 1.0]), np.array([1.0, 2.0]), np.array([3.0, 4.0])
    # element 1: (4 + 2 * 2)/(2 + 2 * 1) = 2
    expected = np.sqrt([2.5, 2.0])
    for args in ((R2, R4, R6), (R2, R4, 3.0), (0.5, 1.0, R6), (0.5, R4, R6)):
        b = [np.broadcast_to(x, 2) for x in args]
        want = np.sqrt((b[2] + 2 * b[1]) / (b[1] + 2 * b[0]))
        got = characteristic_frequency(TWO_PI, *args, 2.0)
        assert isinstance(got, np.ndarray) and got.shape == (2,)
        np.testing.assert_allclose(got, want, rtol=1e-15)
    np.testing.assert_allclose(characteristic_frequency(TWO_PI, R2, R4, R6, 2.0), expected)


def test_response_from_integrals_by_hand():
    """Eqs. (20), (21) from given integrals: K = 2^(1/2), A = |gain| K, N0 = (5/2)^(1/2), and
    N0 with the untruncated R_6 = 7: [(7 + 2)/(1 + 1)]^(1/2) = 4.5^(1/2), a float; the
    integrals and the weight are kept as given; None where R_6 diverges."""
    mode = Mode(omega0=TWO_PI, zeta=0.3, gamma=1.5, k0=0.03, sk0=21.2, ak0=0.024)
    R = ResponseIntegrals(R0=1.2, R2=0.5, R4=1.0, R6=3.0, R6_untruncated=7.0, beta_max=10.0)
    out = response_from_integrals(mode, 2.0, -0.25, R)
    assert out.integrals is R and out.weight == 2.0 and out.gain == -0.25
    k = out.K
    assert k == pytest.approx(math.sqrt(2.0), rel=1e-15)
    assert out.A_bar == pytest.approx(0.25 * math.sqrt(2.0), rel=1e-15)
    assert out.N0_per_s == pytest.approx(math.sqrt(2.5), rel=1e-15)
    assert type(out.N0_untruncated_per_s) is float
    assert out.N0_untruncated_per_s == pytest.approx(math.sqrt(4.5), rel=1e-15)
    diverging = ResponseIntegrals(1.2, 0.5, 1.0, 3.0, R6_untruncated=None, beta_max=10.0)
    assert response_from_integrals(mode, 2.0, -0.25, diverging).N0_untruncated_per_s is None
