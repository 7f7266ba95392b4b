"""Continuous design values: FAR 25 Appendix G (b)(3), (d)(1) and 25.341(b) (Amdt. 25-141)."""

from __future__ import annotations

import dataclasses
import math

import pytest

from gustreport.core.constants import FT
from gustreport.core.design import (
    DesignValues,
    FlightProfile,
    design_values,
    flight_profile_factor,
    flight_profile_factor_parts,
    sea_level_flight_profile_factor,
    turbulence_intensity,
)
from gustreport.regulations import load_continuous_basis


@pytest.fixture(scope="module")
def app_g():
    return load_continuous_basis("far25-appendix-g")


@pytest.fixture(scope="module")
def amdt141():
    return load_continuous_basis("far25-amdt-25-141")


def u_fps(basis, point, h_ft, **kw):
    return turbulence_intensity(basis, point, h_ft * FT, **kw)[0] / FT


# Appendix G, V_C (fps TAS): 85 to 30,000 ft, linear to 30 at 80,000 ft.
@pytest.mark.parametrize(
    ("h_ft", "vc_fps"),
    [
        (-100.0, 85.0),
        (0.0, 85.0),
        (15_000.0, 85.0),
        (30_000.0, 85.0),
        (55_000.0, (85.0 + 30.0) / 2),
        (80_000.0, 30.0),
    ],
)
def test_appendix_g_breakpoints_and_midpoints(app_g, h_ft, vc_fps):
    assert u_fps(app_g, "VC", h_ft) == pytest.approx(vc_fps, rel=1e-12)
    assert u_fps(app_g, "VB", h_ft) == pytest.approx(1.32 * vc_fps, rel=1e-12)
    assert u_fps(app_g, "VD", h_ft) == pytest.approx(0.5 * vc_fps, rel=1e-12)


def test_appendix_g_supplementary_envelope(app_g):
    assert u_fps(app_g, "VC", 10_000.0, supplementary=True) == pytest.approx(60.0, rel=1e-12)
    assert u_fps(app_g, "VC", 55_000.0, supplementary=True) == pytest.approx(42.5, rel=1e-12)
    assert u_fps(app_g, "VC", 80_000.0, supplementary=True) == pytest.approx(25.0, rel=1e-12)


def test_appendix_g_details_and_limits(app_g):
    _, details = turbulence_intensity(app_g, "VB", 1000.0, FlightProfile(F_g=0.9))
    assert details["F_g"] is None and details["notes"]  # F_g is not part of Appendix G
    assert ("14 CFR 25 App. G (b)(3)(ii)", "R") in details["sources"]
    with pytest.raises(ValueError, match="80000 ft"):
        turbulence_intensity(app_g, "VC", 80_100 * FT)


# Amdt. 25-141 U_sigma_ref (fps TAS): 90 at SL, linear to 79 at 24,000 ft, constant to 60,000 ft.
@pytest.mark.parametrize(
    ("h_ft", "ref_fps"),
    [(0.0, 90.0), (12_000.0, 84.5), (24_000.0, 79.0), (42_000.0, 79.0), (60_000.0, 79.0)],
)
def test_amdt_141_breakpoints_and_midpoints(amdt141, h_ft, ref_fps):
    profile = FlightProfile(F_g=1.0, Z_mo_m=41_000 * FT)  # F_g = 1 at every altitude
    assert u_fps(amdt141, "VC", h_ft, flight_profile=profile) == pytest.approx(ref_fps, rel=1e-12)
    assert u_fps(amdt141, "VB", h_ft, flight_profile=profile) == pytest.approx(ref_fps, rel=1e-12)
    assert u_fps(amdt141, "VD", h_ft, flight_profile=profile) == pytest.approx(
        ref_fps / 2, rel=1e-12
    )


def test_amdt_141_needs_profile_and_has_ceiling(amdt141):
    with pytest.raises(ValueError, match=r"Z_mo.*R1.*R2"):
        turbulence_intensity(amdt141, "VC", 0.0)
    with pytest.raises(ValueError, match="missing: R2"):
        turbulence_intensity(amdt141, "VC", 0.0, FlightProfile(R1=0.9, Z_mo_m=12000.0))
    with pytest.raises(ValueError, match="60000 ft"):
        turbulence_intensity(amdt141, "VC", 61_000 * FT, FlightProfile(F_g=1.0, Z_mo_m=1e4))


def test_fg_by_hand():
    # R1 = 1, R2 = 1, Z_mo = 25,000 ft: tan(pi/4) = 1 -> F_gm = 1; F_gz = 1 - 25,000/250,000 = 0.9.
    z_mo = 25_000 * FT
    assert sea_level_flight_profile_factor(1.0, 1.0, z_mo) == pytest.approx(0.95, rel=1e-12)
    # R1 = 0.8, R2 = 0.7, Z_mo = 41,000 ft:
    # F_gz = 1 - 41000/250000 = 0.836; F_gm = sqrt(0.7 tan(0.2 pi)) = sqrt(0.7 * 0.7265425)
    # = sqrt(0.5085798) = 0.7131478; F_g(0) = (0.836 + 0.7131478)/2 = 0.7745739.
    fgm = math.sqrt(0.7 * 0.7265425280053609)
    fg0 = 0.5 * (0.836 + fgm)
    assert fgm == pytest.approx(0.7131478, abs=1e-7)
    assert fg0 == pytest.approx(0.7745739, abs=1e-7)
    prof = FlightProfile(R1=0.8, R2=0.7, Z_mo_m=41_000 * FT)
    assert flight_profile_factor(prof, 0.0) == pytest.approx(fg0, rel=1e-12)
    assert flight_profile_factor(prof, -10.0) == pytest.approx(fg0, rel=1e-12)
    # Linear to 1.0 at Z_mo: half-way up it is the mean of F_g0 and 1.
    assert flight_profile_factor(prof, 20_500 * FT) == pytest.approx((fg0 + 1) / 2, rel=1e-12)
    assert flight_profile_factor(prof, 41_000 * FT) == pytest.approx(1.0)
    assert flight_profile_factor(prof, 50_000 * FT) == 1.0


def test_amdt_141_with_fg(amdt141):
    prof = FlightProfile(R1=0.8, R2=0.7, Z_mo_m=41_000 * FT)
    fg0 = 0.5 * (0.836 + math.sqrt(0.7 * math.tan(0.2 * math.pi)))
    u, details = turbulence_intensity(amdt141, "VC", 0.0, prof)
    assert u / FT == pytest.approx(90.0 * fg0, rel=1e-12)
    assert details["F_g"] == pytest.approx(fg0, rel=1e-12)
    # A sea-level F_g given directly rises to 1 at Z_mo too (25.341(a)(6)): at 30,000 ft
    # with Z_mo = 40,000 ft it is 0.8 + 0.2 * 3/4 = 0.95.
    profile = FlightProfile(F_g=0.8, Z_mo_m=40_000 * FT)
    assert u_fps(amdt141, "VD", 30_000.0, flight_profile=profile) == pytest.approx(
        79.0 * 0.95 / 2, rel=1e-12
    )


def test_fg_without_z_mo_is_refused(amdt141):
    """Applied at every altitude, a sea-level F_g would be unconservative above sea level:
    25.341(a)(6) has it rise to 1.0 at Z_mo, so Z_mo is required (issue 12)."""
    with pytest.raises(ValueError, match="needs Z_mo"):
        flight_profile_factor(FlightProfile(F_g=0.8), 3000.0)
    with pytest.raises(ValueError, match="needs Z_mo"):
        turbulence_intensity(amdt141, "VC", 0.0, FlightProfile(R1=0.9, R2=0.8))


def test_fg_parts_by_hand():
    # R1 = 0.8, R2 = 0.7, Z_mo = 41,000 ft: F_gz = 1 - 41000/250000 = 0.836,
    # F_gm = sqrt(0.7 tan(0.2 pi)) = 0.7131478 (as in test_fg_by_hand)
    F_gz, F_gm = flight_profile_factor_parts(0.8, 0.7, 41_000 * FT)
    assert F_gz == pytest.approx(0.836, rel=1e-12)
    assert F_gm == pytest.approx(math.sqrt(0.7 * 0.7265425280053609), rel=1e-12)


def test_fg_validation():
    with pytest.raises(ValueError):
        flight_profile_factor(FlightProfile(R1=1.2, R2=0.8, Z_mo_m=1e4), 0.0)
    with pytest.raises(ValueError):
        flight_profile_factor(FlightProfile(F_g=0.0, Z_mo_m=1e4), 0.0)


@pytest.mark.parametrize("Z_mo", [0.0, -1.0, math.inf, math.nan])
def test_fg_refuses_a_z_mo_that_is_not_a_positive_altitude(Z_mo):
    profiles = (FlightProfile(F_g=0.8, Z_mo_m=Z_mo), FlightProfile(R1=0.8, R2=0.7, Z_mo_m=Z_mo))
    for profile in profiles:
        with pytest.raises(ValueError, match="Z_mo"):
            flight_profile_factor(profile, 0.0)
    with pytest.raises(ValueError, match="Z_mo"):
        flight_profile_factor_parts(0.8, 0.7, Z_mo)


def test_fg_parts_z_mo_limits_and_the_250000_ft_constant():
    """Z_mo anywhere in (0, 250,000 ft): 0.5 m is accepted, the constant itself is not; the
    constant is a parameter (F_gz = 1 - Z_mo/constant) and reaches every function."""
    F_gz, _ = flight_profile_factor_parts(1.0, 1.0, 0.5)
    assert F_gz == 1.0 - 0.5 / (250_000 * FT)
    with pytest.raises(ValueError, match="Z_mo"):
        flight_profile_factor_parts(1.0, 1.0, 250_000 * FT)
    # a constant of 100,000 ft with Z_mo = 25,000 ft: F_gz = 0.75, F_gm = 1 (R1 = R2 = 1)
    k = 100_000 * FT
    assert flight_profile_factor_parts(1.0, 1.0, 25_000 * FT, k)[0] == pytest.approx(0.75)
    assert sea_level_flight_profile_factor(1.0, 1.0, 25_000 * FT, k) == pytest.approx(0.875)
    prof = FlightProfile(R1=1.0, R2=1.0, Z_mo_m=25_000 * FT)
    assert flight_profile_factor(prof, 0.0, k) == pytest.approx(0.875, rel=1e-15)


def test_fg_of_a_float_altitude_is_a_float():
    prof = FlightProfile(F_g=0.8, Z_mo_m=10_000.0)
    for h in (0.0, 5000.0, 10_000.0, 12_000.0, 5000):
        assert type(flight_profile_factor(prof, h)) is float
    assert flight_profile_factor(prof, 5000.0) == pytest.approx(0.9, rel=1e-15)


def test_design_values():
    dv = design_values(25.91, 0.081, 1198.0)
    assert isinstance(dv, DesignValues)
    assert dv.delta_n == pytest.approx(0.081 * 25.91)
    assert dv.n_limit_pos == pytest.approx(1 + 0.081 * 25.91)
    assert dv.n_limit_neg == pytest.approx(1 - 0.081 * 25.91)
    assert dv.Y_vt_N == pytest.approx(1198.0 * 25.91)
    assert design_values(25.91, 0.081).Y_vt_N is None
    with pytest.raises(ValueError):
        design_values(-1.0, 0.08)


def test_details_name_the_envelope_and_the_table_entries_used(app_g):
    """details["envelope"] is "design" or "supplementary" (the docstring); the sources are
    the table entries behind the number: at sea level, the first breakpoint of (b)(3)(i)
    alone (constant below it); between two breakpoints, both."""
    for supplementary, envelope in ((False, "design"), (True, "supplementary")):
        _, details = turbulence_intensity(app_g, "VC", 0.0, supplementary=supplementary)
        assert details["envelope"] == envelope
    _, sea_level = turbulence_intensity(app_g, "VC", 0.0)
    assert sea_level["sources"] == [("14 CFR 25 App. G (b)(3)(i)", "V")]
    _, between = turbulence_intensity(app_g, "VC", 55_000 * FT)
    assert between["sources"] == [("14 CFR 25 App. G (b)(3)(i)", "V")] * 2


def test_above_the_table_the_message_names_the_basis(app_g):
    with pytest.raises(ValueError, match="where far25-appendix-g defines no U_sigma"):
        turbulence_intensity(app_g, "VC", 80_100 * FT)


def test_fg_constant_of_the_basis_reaches_turbulence_intensity(amdt141):
    """The 250,000 ft of F_gz = 1 - Z_mo/250,000 ft is the basis' value (25.341(a)(6)), read
    by turbulence_intensity: a basis with 100,000 ft, R1 = R2 = 1 (F_gm = 1) and
    Z_mo = 25,000 ft gives F_gz = 0.75, F_g = (0.75 + 1)/2 = 0.875 at sea level, so
    U_sigma = U_sigma_ref F_g = 90 * 0.875 = 78.75 fps at V_C (25.341(b)(3)(i))."""
    constant = dataclasses.replace(amdt141.F_gz_altitude_m, value=100_000 * FT)
    basis = dataclasses.replace(amdt141, F_gz_altitude_m=constant)
    prof = FlightProfile(R1=1.0, R2=1.0, Z_mo_m=25_000 * FT)
    u_sigma, details = turbulence_intensity(basis, "VC", 0.0, prof)
    assert details["F_g"] == pytest.approx(0.875, rel=1e-15)
    assert u_sigma / FT == pytest.approx(78.75, rel=1e-12)
