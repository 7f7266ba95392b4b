"""The damping range of the rigid-body modes (gustreport.core.model._mode via short_period
and flat_yaw): any damped mode 0 < zeta <= 10 is accepted, as the response integrals are;
zeta <= 0 and zeta > 10 are refused with the derivatives to check.

The derivatives below are chosen by hand so that zeta comes out as wanted: with
M_w = M_wdot = 0 the short period has omega0^2 = Z_w M_q and 2 zeta omega0 = -(M_q + Z_w).
"""

from __future__ import annotations

import math

import pytest

from gustreport.core.integrals import ZETA_MAX
from gustreport.core.model import (
    LateralDerivatives,
    LongitudinalDerivatives,
    ModeError,
    flat_yaw,
    short_period,
)

U, C, L, A = 100.0, 2.0, 762.0, 0.8


def plunge_pitch(Z_w: float, M_q: float) -> LongitudinalDerivatives:
    return LongitudinalDerivatives(Z_w=Z_w, M_w=0.0, M_wdot=0.0, M_q=M_q)


@pytest.mark.parametrize(("Z_w", "M_q"), [(-1.0, -1.0), (-1.0, -4.0), (-0.1, -20.0)])
def test_critically_and_overdamped_short_period_accepted(Z_w, M_q):
    """omega0 = sqrt(Z_w M_q), zeta = -(M_q + Z_w)/(2 omega0): 1 (critical), 1.25, 7.1."""
    mode = short_period(plunge_pitch(Z_w, M_q), U, C, L, A)
    omega0 = math.sqrt(Z_w * M_q)
    assert mode.omega0 == pytest.approx(omega0, rel=1e-15)
    assert mode.zeta == pytest.approx(-(M_q + Z_w) / (2 * omega0), rel=1e-15)
    assert 1.0 <= mode.zeta <= ZETA_MAX


def test_overdamped_flat_yaw_accepted():
    # omega0^2 = N_r Y_v + U N_v = 4 * 0.5 + 0 = 2; zeta = 4.5/(2 sqrt 2) = 1.59
    mode = flat_yaw(LateralDerivatives(Y_v=-0.5, N_v=0.0, N_r=-4.0), U, C, L, A)
    assert mode.zeta == pytest.approx(4.5 / (2 * math.sqrt(2.0)), rel=1e-15)


def test_zeta_above_ten_refused_naming_the_derivatives():
    # Z_w = -0.01, M_q = -900: omega0 = 3, zeta = 900.01/6 = 150
    with pytest.raises(ModeError) as err:
        short_period(plunge_pitch(-0.01, -900.0), U, C, L, A)
    msg = str(err.value)
    assert "ζ = 150" in msg and "> 10" in msg
    for name in ("Cm_q", "Cm_alphadot", "CL_alpha"):
        assert name in msg
    assert err.value.derivatives == (
        "Cm_q",
        "Cm_alphadot",
        "CL_alpha",
    )
    with pytest.raises(ModeError, match="Cn_r, CY_beta") as err:
        flat_yaw(LateralDerivatives(Y_v=-0.01, N_v=0.0, N_r=-900.0), U, C, L, A)
    assert err.value.derivatives == ("Cn_r", "CY_beta")


def test_zeta_just_above_the_limit_refused_and_at_the_limit_accepted():
    """The model's limit is the integrals' ZETA_MAX. Z_w = -1, M_q = -k: omega0 = sqrt k,
    zeta = (k + 1)/(2 sqrt k) = 10 at sqrt k = 10 + sqrt 99."""
    k = (ZETA_MAX + math.sqrt(ZETA_MAX**2 - 1)) ** 2
    at = short_period(plunge_pitch(-1.0, -k * (1 - 1e-9)), U, C, L, A)  # rounding below 10
    assert at.zeta == pytest.approx(ZETA_MAX, rel=1e-9) and at.zeta <= ZETA_MAX
    with pytest.raises(ModeError, match="> 10"):
        short_period(plunge_pitch(-1.0, -k * 1.001), U, C, L, A)


def test_undamped_message_unchanged():
    """zeta <= 0 keeps exactly today's message (the text of the refusal before issue 13)."""
    d = LongitudinalDerivatives(Z_w=-1.0, M_w=-0.04, M_wdot=0.0, M_q=1.0)
    # omega0^2 = Z_w M_q - U M_w = -1 + 4 = 3; damping M_q + Z_w + U M_wdot = 0: zeta = 0
    with pytest.raises(ModeError) as err:
        short_period(d, U, C, L, A)
    assert str(err.value) == (
        "the short period is not damped: M_q + Z_w + U·M_ẇ = 0 1/s ≥ 0 gives ζ = -0; "
        "the stationary response does not exist"
    )


def test_zeta_exactly_ten_accepted():
    """The limit itself belongs to the accepted range (0 < zeta <= 10, the domain of the
    response integrals). Flat yaw with Y_v = -1, N_r = -39, N_v = -0.5, U = 70 (all exact
    in binary): omega0^2 = N_r Y_v + U N_v = 39 - 35 = 4, 2 zeta omega0 = -(N_r + Y_v) = 40,
    so zeta = 40/4 = 10 exactly (Eq. 15)."""
    mode = flat_yaw(LateralDerivatives(Y_v=-1.0, N_v=-0.5, N_r=-39.0), 70.0, C, L, A)
    assert (mode.omega0, mode.zeta, mode.gamma) == (2.0, ZETA_MAX, 40.0)


def test_no_force_derivative_refused_naming_the_damping_derivatives():
    """Z_w = 0 (no lift slope) leaves gamma = (M_q + Z_w + U M_wdot)/Z_w of Eq. (9)
    undefined although the mode is stable and damped: omega0^2 = -U M_w = 4,
    zeta = 2/(2 * 2) = 0.5. Refused with the derivatives of the damping sum."""
    d = LongitudinalDerivatives(Z_w=0.0, M_w=-0.04, M_wdot=0.0, M_q=-2.0)
    with pytest.raises(ModeError, match=r"no aerodynamic force derivative \(γ undefined\)") as err:
        short_period(d, U, C, L, A)
    assert err.value.derivatives == ("Cm_q", "Cm_alphadot", "CL_alpha")
    with pytest.raises(ModeError, match="flat-yaw mode has no aerodynamic force") as err:
        flat_yaw(LateralDerivatives(Y_v=0.0, N_v=0.04, N_r=-2.0), U, C, L, A)
    assert err.value.derivatives == ("Cn_r", "CY_beta")
