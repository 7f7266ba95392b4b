"""Eqs. (13) and (15) of gustreport.core.model by hand, and the derivatives a refused mode
names (the case stage maps them to its keys): what `make mutation` found unchecked by the
fast tests of the core (docs/testing.md)."""

from __future__ import annotations

import pytest

from gustreport.core.model import (
    LateralDerivatives,
    LongitudinalDerivatives,
    Mode,
    ModeError,
    flat_yaw,
    lateral_derivatives,
    short_period,
    tail_load_parameter,
)


def test_lateral_derivatives_are_eq_13():
    """Y_v = ρUS C_Yβ/(2m), N_v = ρUSb C_nβ/(2 I_zz), N_r = ρUSb² C_nr/(4 I_zz);
    ρUS = 1.2 · 50 · 16 = 960, b = 10 m, m = 1200 kg, I_zz = 4000 kg m²."""
    d = lateral_derivatives(1.2, 50.0, 16.0, 10.0, 1200.0, 4000.0, -0.5, 0.08, -0.12)
    assert d.Y_v == pytest.approx(960 * -0.5 / 2400, rel=1e-15)  # -0.2 1/s
    assert d.N_v == pytest.approx(960 * 10 * 0.08 / 8000, rel=1e-15)  # 0.096 1/(m s)
    assert d.N_r == pytest.approx(960 * 100 * -0.12 / 16000, rel=1e-15)  # -0.72 1/s


def test_tail_load_parameter_is_eq_15():
    """C_2 = −2ζ(1 − 1/γ) + k0 (b/c̄)(C_yr/C_yβ)_VT [4(ζ²/γ)(1 − 1/γ) − 1] with ζ = 0.3,
    γ = 1.5, k0 = 0.02, b/c̄ = 12/1.5 = 8, C_yr/C_yβ = 0.2/0.5 = 0.4:
    −0.6/3 + 0.064 (4 · 0.06/3 − 1) = −0.2 − 0.064 · 0.92 = −0.25888."""
    mode = Mode(omega0=3.0, zeta=0.3, gamma=1.5, k0=0.02, sk0=10.0, ak0=0.01)
    assert tail_load_parameter(mode, 12.0, 1.5, 0.2, 0.5) == pytest.approx(-0.25888, rel=1e-14)


def test_an_unstable_short_period_names_cm_alpha_first():
    """ω0² = Z_w M_q − U M_w ≤ 0 (M_w > 0: nose-up moment with incidence)."""
    d = LongitudinalDerivatives(Z_w=-1.0, M_w=0.05, M_wdot=-0.001, M_q=-2.0)
    with pytest.raises(ModeError, match="short period is statically unstable") as info:
        short_period(d, 50.0, 1.5, 762.0, 0.0)
    assert info.value.derivatives == ("Cm_alpha", "CL_alpha", "Cm_q")


def test_an_unstable_flat_yaw_names_cn_beta_first():
    """ω0β² = N_r Y_v + U N_v ≤ 0 (N_v < 0: weathercock instability)."""
    d = LateralDerivatives(Y_v=-0.2, N_v=-0.01, N_r=-0.7)
    with pytest.raises(ModeError, match="flat-yaw mode is statically unstable") as info:
        flat_yaw(d, 50.0, 1.5, 762.0, 0.0)
    assert info.value.derivatives == ("Cn_beta", "CY_beta", "Cn_r")


def test_an_undamped_flat_yaw_names_its_damping_derivatives():
    """N_r + Y_v ≥ 0: ζ ≤ 0, refused, naming the damping sum and its derivatives."""
    d = LateralDerivatives(Y_v=0.2, N_v=0.05, N_r=-0.1)
    with pytest.raises(ModeError, match=r"flat-yaw mode is not damped: N_r \+ Y_v") as info:
        flat_yaw(d, 50.0, 1.5, 762.0, 0.0)
    assert info.value.derivatives == ("Cn_r", "CY_beta")


def test_a_neutral_mode_omega0_squared_zero_is_refused():
    """ω0² = 0 exactly (dyadic numbers): neutral static stability is refused too."""
    d = LongitudinalDerivatives(Z_w=-1.25, M_w=0.0625, M_wdot=-0.001, M_q=-2.5)
    with pytest.raises(ModeError, match="statically unstable"):
        short_period(d, 50.0, 1.5, 762.0, 0.0)
    lat = LateralDerivatives(Y_v=-0.25, N_v=-0.001953125, N_r=-0.5)
    with pytest.raises(ModeError, match="statically unstable"):
        flat_yaw(lat, 64.0, 1.5, 762.0, 0.0)
