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
    evaluate_integrals_many,
    n0_against_beta_max,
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
