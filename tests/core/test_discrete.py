"""Discrete-gust (Pratt) values: 14 CFR 23.333(c), 23.341(c), 23.443(c); the paper's Table 2."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gustreport.core.constants import FT, G0, KT, RHO0
from gustreport.core.discrete import (
    DiscreteGust,
    VerticalTail,
    derived_gust_velocity,
    discrete_gust,
    discrete_gust_values,
    equivalent_airspeed,
    gust_alleviation_factor,
    mass_ratio,
    normal_load_factor_increment,
    tail_load,
    tail_mass_ratio,
)
from gustreport.regulations import load_discrete_basis

LBF = 4.4482216152605  # [N], exact by definition
SLUG = LBF / FT  # [kg]
PSF = LBF / FT**2  # [Pa]
RHO0_SLUG = RHO0 * FT**3 / SLUG  # [slug/ft^3], 0.0023769
G_FPS2 = G0 / FT  # [ft/s^2], 32.174
FPS_PER_KT = KT / FT  # 1.6878


@pytest.fixture(scope="module")
def far23():
    return load_discrete_basis("far23")


def test_498_is_the_rounded_si_constant():
    """The package's constants are their definitions (exact foot and knot, ISA sea-level
    density, standard gravity), and with them the Pratt formula's 498 [kt ft^3/(s slug)]
    of 23.341(c) is 2/(ρ0 [slug/ft^3] · 1.6878 [ft/s per kt]) = 498.54, which the
    regulation prints truncated."""
    assert (FT, KT, RHO0, G0) == (0.3048, 1852 / 3600, 1.225, 9.80665)
    rho0_slug_ft3 = RHO0 * FT**3 / SLUG
    assert rho0_slug_ft3 == pytest.approx(0.0023769, abs=5e-8)  # the textbook value
    assert abs(FPS_PER_KT - 1.68781) < 5e-6
    exact = 2.0 / (rho0_slug_ft3 * FPS_PER_KT)
    assert exact == pytest.approx(498.5365, abs=1e-4)
    assert math.floor(exact) == 498 and exact - 498 > 0.5  # truncated, not rounded


def test_pratt_hand_worked_english_units_equal_si():
    # Hand-worked: W/S = 50 psf, cbar = 5 ft, a = 5 /rad, sea level, V = 150 kt EAS, U_de = 50 fps.
    ws_psf, chord_ft, a, v_kt, ude_fps = 50.0, 5.0, 5.0, 150.0, 50.0
    mu_english = 2 * ws_psf / (RHO0_SLUG * chord_ft * a * G_FPS2)  # = 52.305
    k_english = 0.88 * mu_english / (5.3 + mu_english)  # = 0.79904
    dn_498 = k_english * ude_fps * v_kt * a / (498.0 * ws_psf)  # = 1.2034
    assert mu_english == pytest.approx(52.305, abs=1e-3)
    assert k_english == pytest.approx(0.79904, abs=1e-5)
    assert dn_498 == pytest.approx(1.2034, abs=1e-4)

    mu_si = mass_ratio(ws_psf * PSF, RHO0, chord_ft * FT, a)
    k_si = gust_alleviation_factor(mu_si)
    dn_si = normal_load_factor_increment(k_si, ude_fps * FT, v_kt * KT, a, ws_psf * PSF)
    # The mass ratio is dimensionless: identical in both unit systems.
    assert mu_si == pytest.approx(mu_english, rel=1e-12)
    # 498 is a rounded 498.54, so the printed formula is 1.08e-3 high: tolerance 1.5e-3
    # (the brief's 1e-4 cannot hold with the rounded constant).
    assert dn_si == pytest.approx(dn_498, rel=1.5e-3)
    dn_unrounded = k_english * ude_fps * v_kt * a / (2.0 / (RHO0_SLUG * FPS_PER_KT) * ws_psf)
    assert dn_si == pytest.approx(dn_unrounded, rel=1e-12)


def test_tail_load_english_units_equal_si():
    # 14 CFR 23.443(c): L_vt = K_gt U_de V a_vt S_vt / 498 [lb], V in kt EAS.
    k_gt, ude_fps, v_kt, a_vt, s_ft2 = 0.7, 50.0, 150.0, 3.0, 20.0
    l_lb = k_gt * ude_fps * v_kt * a_vt * s_ft2 / (2.0 / (RHO0_SLUG * FPS_PER_KT))
    l_si = tail_load(k_gt, ude_fps * FT, v_kt * KT, a_vt, s_ft2 * FT**2)
    assert l_si == pytest.approx(l_lb * LBF, rel=1e-12)


def test_tail_mass_ratio_formula():
    # mu_gt = 2W/(rho cbar_t g a_t S_t) (K/l_t)^2, by hand: W = 10000 N, rho = 1, cbar_t = 1,
    # a_t = 2, S_t = 2, K = 2, l_t = 4 -> 2e4/(1*1*g*2*2) * 0.25
    expected = 2e4 / (G0 * 4.0) * 0.25
    assert tail_mass_ratio(1e4, 1.0, 1.0, 2.0, 2.0, 2.0, 4.0) == pytest.approx(expected, rel=1e-14)


def test_kg_bounds_and_monotone_over_mu_sweep():
    mus = np.logspace(-3, 4, 400)
    kg = np.array([gust_alleviation_factor(float(m)) for m in mus])
    assert np.all(kg > 0.0)
    assert np.all(kg < 0.88)
    assert np.all(np.diff(kg) > 0.0)
    assert gust_alleviation_factor(5.3) == pytest.approx(0.44, rel=1e-14)


@pytest.mark.parametrize(
    ("point", "low_fps", "high_fps"), [("VB", 66.0, 38.0), ("VC", 50.0, 25.0), ("VD", 25.0, 12.5)]
)
def test_derived_gust_velocity_breakpoints_and_midpoints(far23, point, low_fps, high_fps):
    def ude_fps(h_ft):
        return derived_gust_velocity(far23, point, h_ft * FT) / FT

    assert ude_fps(0.0) == pytest.approx(low_fps, rel=1e-12)
    assert ude_fps(10_000.0) == pytest.approx(low_fps, rel=1e-12)  # constant to 20,000 ft
    assert ude_fps(20_000.0) == pytest.approx(low_fps, rel=1e-12)
    assert ude_fps(35_000.0) == pytest.approx((low_fps + high_fps) / 2, rel=1e-12)
    assert ude_fps(50_000.0) == pytest.approx(high_fps, rel=1e-12)
    assert ude_fps(-500.0) == pytest.approx(low_fps, rel=1e-12)  # below sea level: SL value


def test_far25_1965_matches_public_code_law():
    # [R] U_de(V_C) = 66.67 - 0.00083 h above 20,000 ft (public code), h in ft.
    basis = load_discrete_basis("far25-1965")
    for h in (25_000.0, 40_000.0):
        ude = derived_gust_velocity(basis, "VC", h * FT) / FT
        # The public code's coefficients are rounded: 0.14 fps off at 40,000 ft.
        assert ude == pytest.approx(66.67 - 0.00083 * h, abs=0.2)


def test_above_50000_ft_raises(far23):
    with pytest.raises(ValueError, match="50000 ft"):
        derived_gust_velocity(far23, "VC", 50_001 * FT)


def test_unknown_speed_point(far23):
    with pytest.raises(ValueError, match="VB, VC, VD"):
        derived_gust_velocity(far23, "VA", 0.0)
    assert derived_gust_velocity(far23, "v_c", 0.0) == derived_gust_velocity(far23, "VC", 0.0)


def test_discrete_gust_consistent_with_parts(far23):
    # Paper's Table 1 airplane at 0.675 kg/m^3, 244 m/s TAS; an assumed tail.
    tail = VerticalTail(
        area=2.5,
        lift_curve_slope=3.0,
        mean_chord=1.2,
        arm=5.0,
        yaw_radius_of_gyration=math.sqrt(69800 / 7880),
    )
    res = discrete_gust(far23, "VC", 7000.0, 7880.0, 31.8, 2.6, 5.17, 0.675, 244.0, tail=tail)
    assert isinstance(res, DiscreteGust)
    # Every expected value by hand from 23.341(c) and 23.443(c) (SI form), none from res.
    W = 7880.0 * G0
    ws = W / 31.8
    h_ft = 7000.0 / 0.3048
    U_de = (50.0 + (25.0 - 50.0) * (h_ft - 20000.0) / 30000.0) * 0.3048  # V_C, 23.333(c)
    v_e = 244.0 * math.sqrt(0.675 / 1.225)
    mu = 2 * ws / (0.675 * 2.6 * 5.17 * G0)
    K_g = 0.88 * mu / (5.3 + mu)
    dn = K_g * 1.225 * U_de * v_e * 5.17 / (2 * ws)
    mu_t = 2 * W / (0.675 * 1.2 * G0 * 3.0 * 2.5) * (math.sqrt(69800 / 7880) / 5.0) ** 2
    K_gt = 0.88 * mu_t / (5.3 + mu_t)
    assert res.U_de_mps == pytest.approx(U_de, rel=1e-12)
    assert res.mu_g == pytest.approx(mu, rel=1e-12)
    assert res.K_g == pytest.approx(K_g, rel=1e-12)
    assert res.delta_n == pytest.approx(dn, rel=1e-12)
    assert (res.n_pos, res.n_neg) == pytest.approx((1 + dn, 1 - dn), rel=1e-12)
    assert res.mu_gt == pytest.approx(mu_t, rel=1e-12)
    assert res.K_gt == pytest.approx(K_gt, rel=1e-12)
    assert res.Y_vt_N == pytest.approx(K_gt * 1.225 * U_de * v_e * 3.0 * 2.5 / 2, rel=1e-12)

    no_tail = discrete_gust(far23, "VC", 7000.0, 7880.0, 31.8, 2.6, 5.17, 0.675, 244.0)
    assert no_tail.mu_gt is None and no_tail.K_gt is None and no_tail.Y_vt_N is None
    assert no_tail.delta_n == res.delta_n


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf")])
def test_invalid_inputs_raise(bad):
    with pytest.raises(ValueError):
        mass_ratio(bad, 1.0, 1.0, 1.0)
    with pytest.raises(ValueError):
        gust_alleviation_factor(bad)


def test_equivalent_airspeed_by_hand_and_its_refusals():
    """V_e = V (ρ/ρ0)^½: at ρ = ρ0/4 half the true airspeed; floats, arrays and a mix."""
    assert equivalent_airspeed(100.0, RHO0 / 4) == pytest.approx(50.0, rel=1e-15)
    got = equivalent_airspeed(100.0, np.array([RHO0, RHO0 / 4]))
    np.testing.assert_allclose(got, [100.0, 50.0], rtol=1e-15)
    np.testing.assert_allclose(equivalent_airspeed(np.array([100.0, 60.0]), RHO0 / 4), [50, 30])
    for speed, density, name in ((-1.0, 1.0, "speed_tas"), (100.0, 0.0, "density")):
        with pytest.raises(ValueError, match=name):
            equivalent_airspeed(speed, density)


POSITIVE_INPUTS = {
    mass_ratio: dict(wing_loading_Pa=1200.0, density=1.0, mean_chord=1.5, lift_slope=5.0),
    normal_load_factor_increment: dict(
        K_g=0.7, U_de=15.0, V_e=80.0, lift_slope=5.0, wing_loading=1200.0
    ),
    tail_mass_ratio: dict(
        weight_N=1e4,
        density=1.0,
        tail_chord=1.0,
        tail_lift_slope=3.0,
        tail_area=1.5,
        yaw_radius_of_gyration=1.2,
        tail_arm=4.0,
    ),
    tail_load: dict(K_gt=0.7, U_de=15.0, V_e=80.0, tail_lift_slope=3.0, tail_area=1.5),
    discrete_gust_values: dict(
        U_de=15.0,
        mass_kg=1000.0,
        wing_area=16.0,
        mean_chord=1.5,
        CL_alpha=5.0,
        density=1.0,
        speed_tas=80.0,
    ),
}
CHECKED = [(f, name) for f, kw in POSITIVE_INPUTS.items() for name in kw if name != "U_de"]


@pytest.mark.parametrize(
    ("function", "name"), CHECKED, ids=[f"{f.__name__}-{n}" for f, n in CHECKED]
)
@pytest.mark.parametrize("bad", [0.0, -1.0, math.inf, math.nan])
def test_each_physical_input_must_be_finite_and_positive(function, name, bad):
    """Each input in turn (the others valid), as a float and in an array; the message
    names it and shows the value."""
    kw = POSITIVE_INPUTS[function]
    function(**kw)
    shown = {"CL_alpha": "lift_slope"}.get(name, name)  # checked by mass_ratio under its name
    with pytest.raises(ValueError, match=f"{shown} must be finite and > 0, got"):
        function(**(kw | {name: bad}))
    with pytest.raises(ValueError, match=f"{shown} must be finite and > 0, got"):
        function(**(kw | {name: np.array([kw[name], bad])}))


@pytest.mark.parametrize("function", [normal_load_factor_increment, tail_load])
def test_gust_velocity_may_be_zero_but_not_negative(function):
    kw = POSITIVE_INPUTS[function]
    assert function(**(kw | {"U_de": 0.0})) == 0.0
    for bad in (-1.0, math.nan, np.array([1.0, -1.0])):
        with pytest.raises(ValueError, match="U_de"):
            function(**(kw | {"U_de": bad}))
