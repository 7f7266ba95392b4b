"""The V-n diagram formulas (gustreport.core.vn) against hand computations from the
regulation texts: 14 CFR 23.333, 23.335, 23.337, 23.341(c), 23.345 and 25.335, 25.337."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from gustreport.core import vn
from gustreport.core.constants import FT, G0, KT, RHO0
from gustreport.core.discrete import normal_load_factor_increment
from gustreport.regulations import CATEGORIES, load_category_rules

LB = 0.45359237 * G0  # one pound-force [N]
PSF = LB / FT**2


# 14 CFR 23.337(a)-(b) and 25.337(b)-(c), evaluated by hand for the weights below:
#   normal, commuter: n1 = 2.1 + 24000/(W + 10000), at most 3.8; n2 = -0.4 n1
#   utility 4.4, n2 = -0.4 n1 = -1.76; acrobatic 6.0, n2 = -0.5 n1 = -3.0
#   transport: the same formula, at least 2.5, at most 3.8; n2 = -1.0
@pytest.mark.parametrize(
    ("category", "W_lb", "n1", "n2"),
    [
        ("normal", 2950.0, 3.8, -1.52),  # 2.1 + 24000/12950 = 3.953 -> 3.8
        ("normal", 10000.0, 3.3, -1.32),  # 2.1 + 24000/20000 = 3.3
        ("commuter", 19000.0, 2.1 + 24000 / 29000, -0.4 * (2.1 + 24000 / 29000)),
        ("utility", 2950.0, 4.4, -1.76),
        ("acrobatic", 1800.0, 6.0, -3.0),
        ("transport", 200000.0, 2.5, -1.0),  # 2.1 + 24000/210000 = 2.214 -> 2.5
        ("transport", 5000.0, 3.7, -1.0),  # 2.1 + 24000/15000 = 3.7
        ("transport", 2000.0, 3.8, -1.0),  # 2.1 + 24000/12000 = 4.1 -> 3.8
    ],
)
def test_limit_manoeuvre_load_factors(category, W_lb, n1, n2):
    rule = load_category_rules(category).manoeuvre
    got1, got2 = vn.limit_manoeuvre_load_factors(rule, W_lb * LB)
    assert got1 == pytest.approx(n1, rel=1e-12)
    assert got2 == pytest.approx(n2, rel=1e-12)


def test_negative_load_factor_at_VD_by_category():
    # 23.333(b)(3): 0.0 at V_D for normal and commuter, -1.0 for acrobatic and utility;
    # 25.337(c)(2): zero at V_D
    expected = {"normal": 0.0, "commuter": 0.0, "utility": -1.0, "acrobatic": -1.0,
                "transport": 0.0}  # fmt: skip
    for category in CATEGORIES:
        assert load_category_rules(category).manoeuvre.negative_at_VD.value == expected[category]


@pytest.mark.parametrize(
    ("category", "ws_psf", "k"),
    [
        ("normal", 16.95, 33.0),  # 23.335(a)(1)(i)
        ("acrobatic", 16.95, 36.0),  # 23.335(a)(1)(ii)
        ("normal", 60.0, 33.0 + (60 - 20) / 80 * (28.6 - 33.0)),  # (a)(2): linear to 28.6
        ("commuter", 100.0, 28.6),
        ("acrobatic", 60.0, 36.0 + (60 - 20) / 80 * (28.6 - 36.0)),
    ],
)
def test_minimum_cruise_speed(category, ws_psf, k):
    rules = load_category_rules(category).design_speeds
    V = vn.minimum_cruise_speed(rules, ws_psf * PSF)
    assert pytest.approx(k * math.sqrt(ws_psf), rel=1e-12) == V / KT


def test_transport_has_no_cruise_speed_minimum_but_a_dive_margin():
    rules = load_category_rules("transport").design_speeds
    assert vn.minimum_cruise_speed(rules, 80 * PSF) is None
    # 25.335(b): V_C not greater than 0.8 V_D
    assert vn.minimum_dive_speed(rules, 250 * KT, None, 80 * PSF) == pytest.approx(312.5 * KT)


@pytest.mark.parametrize(
    ("category", "factor"), [("normal", 1.40), ("commuter", 1.40), ("utility", 1.50),
                             ("acrobatic", 1.55)],
)  # fmt: skip
def test_minimum_dive_speed(category, factor):
    rules = load_category_rules(category).design_speeds
    ws = 16.95 * PSF
    VC_min = 33 * math.sqrt(16.95) * KT if category != "acrobatic" else 36 * math.sqrt(16.95) * KT
    # 23.335(b)(1)-(2): the greater of 1.25 V_C and factor V_C,min
    VC = VC_min * 1.01
    assert vn.minimum_dive_speed(rules, VC, VC_min, ws) == pytest.approx(
        max(1.25 * VC, factor * VC_min), rel=1e-12
    )
    # (b)(3): above 20 psf the factor decreases linearly to 1.35 at 100 psf
    ws_60 = 60 * PSF
    k60 = factor + (60 - 20) / 80 * (1.35 - factor)
    assert vn.minimum_dive_speed(rules, 1.0, VC_min, ws_60) == pytest.approx(k60 * VC_min)


def test_stall_speed_and_stall_line():
    ws, CN = 812.0, 1.5
    VS = vn.stall_speed(ws, CN)
    # at V_S the stall line gives n = 1; n grows with V^2
    assert float(vn.stall_load_factor(VS, ws, CN)) == pytest.approx(1.0, rel=1e-14)
    assert float(vn.stall_load_factor(2 * VS, ws, CN)) == pytest.approx(4.0, rel=1e-14)
    assert pytest.approx(math.sqrt(2 * ws / (RHO0 * CN)), rel=1e-15) == VS


def test_gust_line_is_the_pratt_formula():
    """23.341(c): Δn = K_g U_de V a/(498 W/S), V in kt, U_de in fps, W/S in psf; the exact
    constant is 2/(ρ0 · 1.6878) = 498.53 (slug/ft³, ft/s per kt), so the printed 498 differs
    by 1.07e-3; and the same as the single-point Pratt value of core.discrete."""
    K_g, U, a, ws = 0.72, 50 * FT, 4.41, 16.95 * PSF
    V = 140 * KT
    english = K_g * 50 * 140 * a / (498 * 16.95)
    got = float(vn.gust_load_factor_increment(V, U, K_g, a, ws))
    assert got == pytest.approx(english * 498 / 498.53, rel=1e-4)
    assert got == pytest.approx(english, rel=1.2e-3)
    assert got == pytest.approx(normal_load_factor_increment(K_g, U, V, a, ws), rel=1e-14)


def test_intersection_of_stall_and_gust_lines():
    ws, CN, U, K_g, a = 812.0, 1.5, 66 * FT, 0.72, 4.41
    V = vn.gust_line_intersection(CN, ws, U, K_g, a)
    lhs = float(vn.stall_load_factor(V, ws, CN))
    rhs = 1 + float(vn.gust_load_factor_increment(V, U, K_g, a, ws))
    assert lhs == pytest.approx(rhs, rel=1e-13)
    # above V_S (n = 1 there) and the only positive root
    assert vn.stall_speed(ws, CN) < V


def test_minimum_gust_speed_is_the_lesser_and_at_most_VC():
    ws, CN, K_g, a = 812.0, 1.5, 0.72, 4.41
    VS = vn.stall_speed(ws, CN)
    V_cross = vn.gust_line_intersection(CN, ws, 66 * FT, K_g, a)
    n_g = 3.6
    expected = min(V_cross, VS * math.sqrt(n_g))
    assert vn.minimum_gust_speed(VS, CN, ws, 66 * FT, K_g, a, n_g, 1e3) == pytest.approx(expected)
    assert vn.minimum_gust_speed(VS, CN, ws, 66 * FT, K_g, a, n_g, 10.0) == 10.0  # (d)(2)


def test_minimum_flap_speed():
    rule = load_category_rules("normal").flaps
    # 23.345(b): the greater of 1.4 V_S and 1.8 V_SF
    assert vn.minimum_flap_speed(rule, 30.0, 25.0) == pytest.approx(max(42.0, 45.0))
    assert vn.minimum_flap_speed(rule, 40.0, 25.0) == pytest.approx(56.0)
    assert rule.load_factor.value == 2.0 and rule.U_de_mps.value == pytest.approx(25 * FT)


def test_manoeuvre_envelope_shape():
    ws, CN, CN_min = 812.0, 1.5, -0.9
    n1, n2, nD, VC, VD = 3.8, -1.52, 0.0, 72.0, 100.0
    VA = vn.stall_speed(ws, CN) * math.sqrt(n1)
    V = np.array([0.0, VA, 80.0, (VC + VD) / 2, VD, 101.0])
    up, lo = vn.manoeuvre_envelope(V, ws, CN, CN_min, n1, n2, nD, VC, VD)
    assert up[0] == 0.0 and up[1] == pytest.approx(n1, rel=1e-12)  # stall line meets n1 at V_A
    assert up[2] == n1 and up[4] == n1
    assert lo[3] == pytest.approx((n2 + nD) / 2, rel=1e-12)  # linear from V_C to V_D
    assert lo[4] == pytest.approx(nD, abs=1e-15)
    assert math.isnan(up[5]) and math.isnan(lo[5])  # nothing beyond V_D
    # without C_N,min the negative boundary is undefined below V_S
    _, lo2 = vn.manoeuvre_envelope(np.array([1.0, 50.0]), ws, CN, None, n1, n2, nD, VC, VD)
    assert math.isnan(lo2[0]) and lo2[1] == n2


def test_gust_envelope_linear_between_speed_points_and_cut_at_CN_max():
    ws, CN = 812.0, 1.5
    points = [(72.0, 2.6), (100.0, 1.8)]
    V = np.array([36.0, 72.0, 86.0, 100.0, 120.0])
    up, lo = vn.gust_envelope(V, points, ws, 10.0, None)
    assert up[0] == pytest.approx(1 + 1.3)  # on the V_C gust line, half way
    assert up[2] == pytest.approx(1 + (2.6 + 1.8) / 2)  # 23.333(c)(2)(ii)
    assert lo[3] == pytest.approx(1 - 1.8) and math.isnan(up[4])
    up_cut, _ = vn.gust_envelope(V, points, ws, CN, None)
    stall = vn.stall_load_factor(V[:1], ws, CN)[0]
    assert up_cut[0] == pytest.approx(min(2.3, stall))
    assert stall < 2.3  # the cut-off is active at 36 m/s


@pytest.mark.parametrize("bad", [0.0, -1.0, math.inf, math.nan])
def test_physical_inputs_must_be_finite_and_positive(bad):
    """Each checked input in turn (a zero, a negative, an infinite or a NaN value), the
    others valid; values below 1 are valid (a weight of 0.5 N, K_g = 0.5)."""
    calls = [
        lambda x: vn.limit_manoeuvre_load_factors(load_category_rules("normal").manoeuvre, x),
        lambda x: vn.stall_speed(x, 1.5),
        lambda x: vn.stall_speed(812.0, x),
        lambda x: vn.gust_load_factor_increment(50.0, 15.0, x, 4.4, 812.0),
        lambda x: vn.gust_load_factor_increment(50.0, 15.0, 0.7, x, 812.0),
        lambda x: vn.gust_load_factor_increment(50.0, 15.0, 0.7, 4.4, x),
        lambda x: vn.gust_line_intersection(x, 812.0, 15.0, 0.7, 4.4),
        lambda x: vn.gust_line_intersection(1.5, x, 15.0, 0.7, 4.4),
    ]
    for call in calls:
        with pytest.raises(ValueError, match="must be finite and > 0"):
            call(bad)
        call(0.5)


def test_design_speed_rule_source_by_speed():
    rule = vn.DesignSpeedRule(33.0, 28.6, 1.4, 1.35, 1.25,
                              (("VC", "23.335(a)", "V"), ("VD", "23.335(b)", "C")))  # fmt: skip
    assert rule.source("VC") == ("23.335(a)", "V")
    assert rule.source("VD") == ("23.335(b)", "C")
    assert rule.source("VA") is None


def test_speed_minima_by_hand():
    # 23.335(a)(2): k linear from 20 psf (k = 33) to 100 psf (28.6), kept above 100 psf
    rule = vn.DesignSpeedRule(33.0, 28.6, 1.4, 1.35, 1.25, ())
    for ws, k in ((20.0, 33.0), (20.5, 33.0 - 0.5 / 80 * 4.4), (150.0, 28.6)):
        expected = k * math.sqrt(ws) * KT
        assert vn.minimum_cruise_speed(rule, ws * PSF) == pytest.approx(expected, rel=1e-13)
    # 23.335(b): V_D the greater of 1.25 V_C and 1.4 V_C,min; either term alone
    assert vn.minimum_dive_speed(rule, 60.0, 60.0, 15 * PSF) == pytest.approx(84.0, rel=1e-15)
    assert vn.minimum_dive_speed(rule, 60.0, None, 15 * PSF) == pytest.approx(75.0, rel=1e-15)
    only_min = vn.DesignSpeedRule(None, None, 1.4, None, None, ())
    assert vn.minimum_dive_speed(only_min, 60.0, 50.0, 15 * PSF) == pytest.approx(70.0)
    none = vn.DesignSpeedRule(None, None, None, None, None, ())
    assert vn.minimum_dive_speed(none, 60.0, 50.0, 15 * PSF) is None
    assert vn.minimum_dive_speed(vn.DesignSpeedRule(None, None, None, None, 1.25, ()), 60.0,
                                 50.0, 15 * PSF) == pytest.approx(75.0)  # fmt: skip
    # V_A = V_S sqrt(n) (23.335(c)(1)), at most V_C
    assert vn.minimum_manoeuvring_speed(30.0, 4.0, 100.0) == pytest.approx(60.0, rel=1e-15)
    assert vn.minimum_manoeuvring_speed(30.0, 4.0, 50.0) == 50.0
    # V_F: 1.4 V_S and 1.8 V_SF (23.345(b)), either alone, or none
    flaps = load_category_rules("normal").flaps
    assert vn.minimum_flap_speed(flaps, 30.0, None) == pytest.approx(42.0, rel=1e-15)
    only_vsf = dataclasses.replace(flaps, VF_factor_of_VS=None)
    assert vn.minimum_flap_speed(only_vsf, 30.0, 25.0) == pytest.approx(45.0, rel=1e-15)
    assert vn.minimum_flap_speed(only_vsf, 30.0, None) is None


def test_minimum_gust_speed_at_the_stall_and_gust_line_crossing():
    """23.335(d)(1): V_B is the crossing when that is the least of the three."""
    ws, CN, K_g, a = 812.0, 1.5, 0.72, 4.41
    VS = vn.stall_speed(ws, CN)
    V_cross = vn.gust_line_intersection(CN, ws, 66 * FT, K_g, a)
    n_g = 9.0  # VS * 3 is well above the crossing
    assert V_cross < VS * 3 < 1e3
    assert vn.minimum_gust_speed(VS, CN, ws, 66 * FT, K_g, a, n_g, 1e3) == V_cross


def test_manoeuvre_envelope_at_its_speed_limits():
    """Exactly at V_S (no C_N,min) the negative boundary is defined; at V_D, and within
    the 1e-12 tolerance above it, the negative line ends at n_negative_at_VD exactly."""
    ws, CN, n1, n2, nD, VC, VD = 812.0, 1.5, 3.8, -1.52, -1.0, 72.0, 100.0
    VS = vn.stall_speed(ws, CN)
    V = np.array([VS, VD, VD * (1 + 5e-13), VD * (1 + 1e-12)])
    up, lo = vn.manoeuvre_envelope(V, ws, CN, None, n1, n2, nD, VC, VD)
    assert lo[0] == n2
    assert np.all(lo[1:] == nD) and np.all(up[1:] == n1)


def test_gust_envelope_speed_points_and_negative_stall_line():
    ws = 812.0
    for points in ([(72.0, 2.6), (72.0, 1.8)], [(72.0, 2.6), (60.0, 1.8)], [(0.0, 1.0)]):
        with pytest.raises(ValueError, match="ascending"):
            vn.gust_envelope([50.0], points, ws, 1.5, None)
    with pytest.raises(ValueError, match="at least one"):
        vn.gust_envelope([50.0], [], ws, 1.5, None)
    # 0.5 m/s apart is ascending; C_N,min cuts the negative gust line at 36 m/s
    V = np.array([36.0, 72.25])
    up, lo = vn.gust_envelope(V, [(72.0, 2.6), (72.5, 1.8)], ws, 10.0, -0.2)
    neg_stall = RHO0 * 36.0**2 * -0.2 / (2 * ws)  # -0.196, above 1 - 1.3
    assert lo[0] == pytest.approx(neg_stall, rel=1e-14) and neg_stall > 1 - 1.3
    assert up[1] == pytest.approx(1 + 2.2, rel=1e-14)  # half way between the speed points
    assert lo[1] == pytest.approx(RHO0 * 72.25**2 * -0.2 / (2 * ws), rel=1e-14)  # > 1 - 2.2
