"""Every number of the regulation tables against the regulation's text, as
/work/shared/REGULATIONS.md (summarised in docs/regulations.md) gives it, written here
in the regulation's own units and converted with the exact foot: the data files are
the code under test, these values the independent source.

Tolerance: relative 1e-12. The tables hold the printed values (fps, ft) and the loader
multiplies by 0.3048; the law between breakpoints is linear in altitude. Nothing in
the chain is approximate, so any digit changed in a data file fails (issue 17: the
far25-1965 U_de at V_B 66 -> 65 fps survived, as only V_C was checked, to 0.2 fps).
"""

from __future__ import annotations

import itertools
import math

import pytest

from gustreport import analyze, load_case
from gustreport.core.design import FlightProfile, turbulence_intensity
from gustreport.core.discrete import derived_gust_velocity
from gustreport.core.tuned_gust import reference_gust_velocity
from gustreport.regulations import (
    load_continuous_basis,
    load_discrete_basis,
    load_raw,
    load_tuned_gust_basis,
)
from tests.conftest import sample_doc, write_case

FT = 0.3048  # [m], exact
RTOL = 1e-12

# 14 CFR 23.333(c) (pre-2017) and, [R], FAR 25.333(c) of February 1965: U_de [fps EAS]
# from sea level to 20,000 ft, and at 50,000 ft, linear in between.
U_DE_FPS = {"VB": (66.0, 38.0), "VC": (50.0, 25.0), "VD": (25.0, 12.5)}
ALTITUDES_FT = (-1000.0, 0.0, 5000.0, 19999.0, 20000.0, 20013.0, 27500.0, 35000.0, 50000.0)


def pratt_u_de_fps(point: str, h_ft: float) -> float:
    low, high = U_DE_FPS[point]
    if h_ft <= 20000.0:
        return low
    return low + (high - low) * (h_ft - 20000.0) / 30000.0


@pytest.mark.parametrize("point", sorted(U_DE_FPS))
@pytest.mark.parametrize("basis", ["far23", "far25-1965"])
def test_far25_1965_table_from_the_text(basis, point):
    """U_de at V_B, V_C and V_D (66, 50, 25 fps to 20,000 ft; 38, 25, 12.5 fps at
    50,000 ft) for both discrete bases, at and between the breakpoints."""
    table = load_discrete_basis(basis)
    for h_ft in ALTITUDES_FT:
        got = derived_gust_velocity(table, point, h_ft * FT)
        assert got == pytest.approx(pratt_u_de_fps(point, h_ft) * FT, rel=RTOL), (basis, h_ft)
    with pytest.raises(ValueError, match="50000 ft"):
        derived_gust_velocity(table, point, 50001.0 * FT)


@pytest.mark.parametrize(
    ("point", "intercept_fps", "slope_fps_per_ft"),
    [("VB", 84.7, 0.000933), ("VC", 66.67, 0.00083), ("VD", 33.34, 0.000417)],
)
def test_far25_1965_above_20000_ft_matches_the_public_code_law(
    point, intercept_fps, slope_fps_per_ft
):
    """REGULATIONS.md [R]: public code uses U_de = 84.7 − 0.000933 h, 66.67 − 0.00083 h,
    33.34 − 0.000417 h (h in ft) above 20,000 ft. The basis' own law, read off at 20,000
    and 50,000 ft, has the same coefficients to one unit of their last printed digit
    (the public code rounded them: 84.667, 66.667, 33.333; 0.00093333, 0.00083333,
    0.00041667)."""
    table = load_discrete_basis("far25-1965")
    u20, u50 = (derived_gust_velocity(table, point, h * FT) / FT for h in (20000.0, 50000.0))
    slope = (u20 - u50) / 30000.0
    intercept = u20 + slope * 20000.0
    unit = {"VB": (0.1, 1e-6), "VC": (0.01, 1e-5), "VD": (0.01, 1e-6)}[point]
    assert abs(intercept - intercept_fps) <= unit[0] * (1 + 1e-9)
    assert abs(slope - slope_fps_per_ft) <= unit[1] * (1 + 1e-9)


@pytest.mark.parametrize("point", ["VB", "VD"])
def test_sample_discrete_gust_at_VB_and_VD_far25_1965(tmp_path, point):
    """The Pratt Δn of the sample at V_B and V_D (3000 m ISA) on the far25-1965 basis, by
    hand from 23.341(c)/25.341 (SI form): U_de = 66 fps at V_B, 25 fps at V_D below
    20,000 ft."""
    doc = sample_doc()
    doc["flight"].update(speed_point=point, altitude="3000 m")
    del doc["flight"]["density"]
    r = analyze(load_case(write_case(tmp_path, doc)))
    rho = r.flight.density_kgm3  # ISA at 3000 m: checked in tests/case/test_atmosphere.py
    m, S, c, a, U, g0, rho0 = 7880.0, 31.8, 2.6, 5.17, 244.0, 9.80665, 1.225
    ws = m * g0 / S
    mu = 2 * ws / (rho * c * a * g0)
    K_g = 0.88 * mu / (5.3 + mu)
    U_de = {"VB": 66.0, "VD": 25.0}[point] * FT
    V_e = U * math.sqrt(rho / rho0)
    dn = K_g * rho0 * U_de * V_e * a / (2 * ws)
    assert r.discrete.basis == "far25-1965"
    assert r.discrete.U_de_mps == pytest.approx(U_de, rel=RTOL)
    assert r.discrete.delta_n == pytest.approx(dn, rel=1e-11)


# FAR 25 Appendix G (b)(3) [V]: U_σ (TAS) at V_C 85 fps to 30,000 ft, linear to 30 fps at
# 80,000 ft; V_B 1.32x, V_D 0.5x [R]; supplementary (d) 60 fps, linear to 25 fps; L =
# 2,500 ft; mission analysis at 2e-5 exceedances per hour.
APP_G = ((0.0, 85.0), (30000.0, 85.0), (80000.0, 30.0))
APP_G_SUPPLEMENTARY = ((0.0, 60.0), (30000.0, 60.0), (80000.0, 25.0))
# 14 CFR 25.341(b) (Amdt. 25-141) [V]: U_σref 90 fps at sea level, linear to 79 fps at
# 24,000 ft, constant to 60,000 ft; V_B the same, V_D half.
AMDT_141 = ((0.0, 90.0), (24000.0, 79.0), (60000.0, 79.0))


def linear_fps(table, h_ft: float) -> float:
    for (h0, u0), (h1, u1) in itertools.pairwise(table):
        if h0 <= h_ft <= h1:
            return u0 + (u1 - u0) * (h_ft - h0) / (h1 - h0)
    raise AssertionError(h_ft)


@pytest.mark.parametrize(("point", "factor"), [("VB", 1.32), ("VC", 1.0), ("VD", 0.5)])
def test_appendix_g_table_from_the_text(point, factor):
    basis = load_continuous_basis("far25-appendix-g")
    for h_ft in (0.0, 12000.0, 30000.0, 55000.0, 80000.0):
        U, _ = turbulence_intensity(basis, point, h_ft * FT)
        assert pytest.approx(linear_fps(APP_G, h_ft) * factor * FT, rel=RTOL) == U, h_ft
        U, _ = turbulence_intensity(basis, point, h_ft * FT, supplementary=True)
        want = linear_fps(APP_G_SUPPLEMENTARY, h_ft) * factor * FT
        assert pytest.approx(want, rel=RTOL) == U, h_ft
    assert basis.scale_length_m.value == pytest.approx(2500 * FT, rel=RTOL)
    assert basis.mission_rate_per_hour.value == pytest.approx(2e-5, rel=RTOL)


@pytest.mark.parametrize(("point", "factor"), [("VB", 1.0), ("VC", 1.0), ("VD", 0.5)])
def test_amendment_25_141_table_from_the_text(point, factor):
    """With F_g = 1 (Z_mo at sea level: F_g rises to 1.0 at Z_mo and stays there)."""
    basis = load_continuous_basis("far25-amdt-25-141")
    profile = FlightProfile(F_g=1.0, Z_mo_m=1.0)
    for h_ft in (0.0, 12000.0, 24000.0, 40000.0, 60000.0):
        U, _ = turbulence_intensity(basis, point, h_ft * FT, flight_profile=profile)
        assert pytest.approx(linear_fps(AMDT_141, h_ft) * factor * FT, rel=RTOL) == U, h_ft
    assert basis.scale_length_m.value == pytest.approx(2500 * FT, rel=RTOL)
    assert basis.F_gz_altitude_m.value == pytest.approx(250000 * FT, rel=RTOL)


# 14 CFR 25.341(a) [R]: U_ref 56 fps EAS at sea level, linear to 44 fps at 15,000 ft,
# then to 20.86 fps at 60,000 ft (Amdt. 25-141; 26.0 fps at 50,000 ft in Amdt. 25-86);
# the same from V_B to V_C, half at V_D; H from 30 to 350 ft; U_ds ∝ (H/350 ft)^(1/6);
# F_gz = 1 − Z_mo/250,000 ft.
U_REF = ((0.0, 56.0), (15000.0, 44.0), (60000.0, 20.86))
U_REF_AMDT_25_86 = ((0.0, 56.0), (15000.0, 44.0), (50000.0, 26.0))


@pytest.mark.parametrize(("point", "factor"), [("VB", 1.0), ("VC", 1.0), ("VD", 0.5)])
def test_tuned_gust_table_from_the_text(point, factor):
    basis = load_tuned_gust_basis("far25-341a")
    for h_ft in (0.0, 7500.0, 15000.0, 37500.0, 60000.0):
        got = reference_gust_velocity(basis, point, h_ft * FT)
        assert got == pytest.approx(linear_fps(U_REF, h_ft) * factor * FT, rel=RTOL), h_ft
    assert basis.H_min_m.value == pytest.approx(30 * FT, rel=RTOL)
    assert basis.H_max_m.value == pytest.approx(350 * FT, rel=RTOL)
    assert basis.H_reference_m.value == pytest.approx(350 * FT, rel=RTOL)
    assert basis.H_exponent.value == pytest.approx(1 / 6, rel=RTOL)
    assert basis.F_gz_altitude_m.value == pytest.approx(250000 * FT, rel=RTOL)
    superseded = [(bp.altitude_m / FT, bp.U_ref_mps / FT) for bp in basis.superseded_breakpoints]
    assert len(superseded) == len(U_REF_AMDT_25_86)
    for got, want in zip(superseded, U_REF_AMDT_25_86, strict=True):
        assert got == pytest.approx(want, rel=RTOL, abs=1e-9)


def test_the_data_files_hold_nothing_these_tests_do_not_read():
    """A number added to a discrete, continuous or tuned-gust table must get its check
    above: the counts of numeric values per file are those checked here (categories.yaml
    holds the V-n rules, checked in tests/core/test_vn.py)."""

    def numbers(node):
        if isinstance(node, dict):
            return sum(numbers(v) for v in node.values())
        if isinstance(node, list):
            return sum(numbers(v) for v in node)
        return int(isinstance(node, int | float) and not isinstance(node, bool))

    expected = {"far23": 8, "far25-1965": 8, "far25-appendix-g": 16,
                "far25-amdt-25-141": 10, "far25-341a": 19}  # fmt: skip
    assert {name: numbers(load_raw(name)) for name in expected} == expected
