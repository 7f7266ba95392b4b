"""The core's refusals say what was wrong, in words a user can act on: each message is
written out here in full, as the user reads it (the name of the value, the value, the
limit and the paragraph), so a message that loses its text, its value or the right unit
conversion of a number in it fails. The case stage passes these messages on with the
key of the case file (tests/case)."""

from __future__ import annotations

import dataclasses
import re

import numpy as np
import pytest

from gustreport.core import integrals
from gustreport.core.constants import FT
from gustreport.core.design import (
    FlightProfile,
    design_values,
    flight_profile_factor,
    flight_profile_factor_parts,
    turbulence_intensity,
)
from gustreport.core.discrete import (
    SourcedValue,
    derived_gust_velocity,
    mass_ratio,
    normal_load_factor_increment,
    normalise_speed_point,
    tail_load,
)
from gustreport.core.integrals import cumulative_response_integrals, response_integrals
from gustreport.core.mission import MissionSegment, design_load_at_rate, exceedance_rate
from gustreport.core.model import (
    LateralDerivatives,
    LongitudinalDerivatives,
    flat_yaw,
    short_period,
)
from gustreport.core.spectra import gust_psd
from gustreport.core.vn import (
    ManoeuvreRule,
    gust_envelope,
    limit_manoeuvre_load_factors,
    stall_speed,
)
from gustreport.regulations import load_continuous_basis, load_discrete_basis


def refused(call, *args, **kwargs) -> str:
    """The message of the ValueError ``call(*args, **kwargs)`` raises."""
    with pytest.raises(ValueError) as raised:
        call(*args, **kwargs)
    return str(raised.value)


@pytest.fixture(scope="module")
def app_g():
    return load_continuous_basis("far25-appendix-g")


@pytest.fixture(scope="module")
def amdt141():
    return load_continuous_basis("far25-amdt-25-141")


# --- design.py: U_σ of Appendix G and 25.341(b), F_g of 25.341(a)(6) ------------------


def test_u_sigma_refusals_name_the_altitude_in_metres_and_feet(app_g, amdt141):
    """81,000 ft = 24,688.8 m is above Appendix G's table, which ends at 80,000 ft."""
    assert refused(turbulence_intensity, app_g, "VC", float("nan")) == (
        "altitude_m must be finite, got nan"
    )
    assert refused(turbulence_intensity, app_g, "VC", 81_000 * FT) == (
        "altitude 24688.8 m (81000 ft) is above 80000 ft, where far25-appendix-g defines no U_sigma"
    )
    assert refused(turbulence_intensity, amdt141, "VC", 0.0, supplementary=True) == (
        "basis 'far25-amdt-25-141' has no supplementary design envelope"
    )


def test_the_flight_profile_factor_says_what_it_needs(amdt141):
    assert refused(turbulence_intensity, amdt141, "VC", 0.0) == (
        "basis 'far25-amdt-25-141' needs a FlightProfile: Z_mo_m (maximum operating "
        "altitude) with a sea-level F_g, or with R1 (MLW/MTOW) and R2 (MZFW/MTOW)"
    )
    assert refused(flight_profile_factor, FlightProfile(F_g=0.8), 3000.0) == (
        "the flight profile alleviation factor needs Z_mo (maximum operating altitude): "
        "F_g rises linearly from its sea-level value to 1.0 at Z_mo (25.341(a)(6))"
    )
    needs = (
        "the flight profile alleviation factor needs a sea-level F_g, or R1 (MLW/MTOW) and "
        "R2 (MZFW/MTOW); missing: "
    )
    assert refused(flight_profile_factor, FlightProfile(R1=0.9, Z_mo_m=1e4), 0.0) == needs + "R2"
    assert refused(flight_profile_factor, FlightProfile(Z_mo_m=1e4), 0.0) == needs + "R1, R2"
    assert refused(flight_profile_factor, FlightProfile(F_g=0.8, Z_mo_m=-5.0), 0.0) == (
        "Z_mo_m must be finite and > 0, got -5.0"
    )


def test_the_flight_profile_factor_names_each_fraction_and_z_mo_limit():
    """R1, R2 and F_g in (0, 1]; Z_mo below the 250,000 ft (76,200 m) of 25.341(a)(6)."""
    assert refused(flight_profile_factor, FlightProfile(F_g=1.5, Z_mo_m=1e4), 0.0) == (
        "F_g must be in (0, 1], got 1.5"
    )
    assert refused(flight_profile_factor_parts, 1.2, 0.7, 1e4) == "R1 must be in (0, 1], got 1.2"
    assert refused(flight_profile_factor_parts, 0.8, 0.0, 1e4) == "R2 must be in (0, 1], got 0.0"
    assert refused(flight_profile_factor_parts, 0.8, 0.7, -1.0) == (
        "Z_mo_m must be in (0, 76200) m, got -1.0"
    )


def test_a_flight_profile_the_basis_does_not_use_is_noted(app_g):
    details = turbulence_intensity(app_g, "VC", 0.0, FlightProfile(F_g=0.8, Z_mo_m=1e4))[1]
    assert "flight profile given but not used: far25-appendix-g has no F_g" in details["notes"]


def test_design_values_name_the_negative_input():
    assert refused(design_values, -1.0, 0.08) == "U_sigma must be finite and >= 0, got -1.0"
    assert refused(design_values, 25.0, -0.08) == "A_bar_n must be finite and >= 0, got -0.08"
    assert refused(design_values, 25.0, 0.08, -3.0) == (
        "A_bar_yvt must be finite and >= 0, got -3.0"
    )
    assert refused(design_values, np.array([1.0, -2.0]), 0.08) == (
        "U_sigma must be finite and >= 0, got -2.0"
    )
    assert re.fullmatch(r"A_bar_n must be finite and >= 0, got nan", refused(
        design_values, 25.0, np.array([0.08, np.nan])))  # fmt: skip


# --- integrals.py: the response integrals R_0..R_6 of Eq. (19) -------------------------


def test_response_integrals_name_the_parameter_its_domain_and_the_value():
    """Each parameter's domain as documented: a k0 = 0 or 1e-30 <= a k0 <= 100,
    1e-6 <= s k0 <= 1e6, 1e-6 <= zeta <= 10, 0 < beta_max <= 1e100 or infinite; R_6
    untruncated with a k0 = 0 diverges. Each limit's own tests (just inside and just
    outside): tests/core/test_integrals_domain.py."""
    ak0 = "ak0 must be 0 or in [1e-30, 100]; got ak0="
    assert refused(response_integrals, -1.0, 1.0, 0.3) == ak0 + "-1.0"
    assert refused(response_integrals, [0.1, 101.0], 1.0, 0.3) == ak0 + "101.0"
    assert refused(response_integrals, 0.1, 0.0, 0.3) == (
        "sk0 must be in [1e-06, 1e+06]; got sk0=0.0"
    )
    zeta = "zeta must be in [1e-06, 10] (a damped mode); got zeta="
    assert refused(response_integrals, 0.1, 1.0, 0.0) == zeta + "0.0"
    assert refused(response_integrals, 0.1, 1.0, 11.0) == zeta + "11.0"
    assert refused(response_integrals, 0.1, 1.0, 0.3, -1.0) == (
        "beta_max must be in (0, 1e+100], or np.inf or None for untruncated; got beta_max=-1.0"
    )
    assert refused(response_integrals, 0.0, 1.0, 0.3) == (
        "R6 diverges with ak0=0 and no beta_max (the integrand grows like beta^(1/3) with "
        "the von Karman spectrum and tends to a constant with Dryden); give a finite "
        "beta_max or ak0 > 0"
    )
    spectrum = "spectrum must be one of 'von-karman', 'dryden'; got spectrum="
    assert refused(response_integrals, 0.1, 1.0, 0.3, spectrum="kaimal") == spectrum + "'kaimal'"
    assert refused(response_integrals, 0.1, 1.0, 0.3, spectrum=[1]) == spectrum + "[1]"


def test_cumulative_response_integrals_name_what_is_wrong_with_beta():
    """Scalar a k0, s k0, zeta; beta a 1-D increasing array in [0, 1e100], or infinite if
    a k0 > 0."""
    cumulative = cumulative_response_integrals
    assert refused(cumulative, [0.1], 1.0, 0.3, [1.0]) == (
        "ak0, sk0 and zeta must be scalars for cumulative_response_integrals"
    )
    assert refused(cumulative, 0.1, 1.0, 0.3, [[1.0]]) == (
        "beta must be a 1-D array; got shape (1, 1)"
    )
    assert refused(cumulative, -1.0, 1.0, 0.3, [1.0]) == (
        "ak0 must be 0 or in [1e-30, 100]; got ak0=-1.0"
    )
    assert refused(cumulative, 0.1, 1.0, 0.3, [1.0, -1.0]) == (
        "beta must be in [0, 1e+100] (np.inf allowed); got beta=-1.0"
    )
    assert refused(cumulative, 0.1, 1.0, 0.3, [2.0, 1.0]) == "beta must be increasing"
    assert refused(cumulative, 0.0, 1.0, 0.3, [1.0, np.inf]) == (
        "R6 diverges with ak0=0 and beta=inf; use finite beta values"
    )
    assert refused(cumulative, 0.1, 1.0, 0.3, [1.0], spectrum="kaimal") == (
        "spectrum must be one of 'von-karman', 'dryden'; got spectrum='kaimal'"
    )


# --- discrete.py: the derived gust of 23.333(c) and 25.341 (1965), Table 2 --------------


def test_a_discrete_basis_names_its_bad_value_and_speed_point():
    """A sourced value cites its paragraph; a speed point is VB, VC or VD (any case, with
    or without "_" and blanks) and must be a row of the basis."""
    basis = load_discrete_basis("far23")
    top = basis.altitude_high_m
    assert refused(dataclasses.replace, top, status="X") == (
        "status must be one of ('V', 'C', 'R'), got 'X' (14 CFR 23.333(c)(1)(i)-(iii))"
    )
    assert refused(dataclasses.replace, top, value=float("inf")) == (
        "value must be finite, got inf (14 CFR 23.333(c)(1)(i)-(iii))"
    )
    assert normalise_speed_point("v_ d") == "VD"
    assert refused(normalise_speed_point, "V_X") == "unknown speed point 'V_X'; valid: VB, VC, VD"
    assert refused(dataclasses.replace(basis, rows=basis.rows[:2]).row, "v_d") == (
        "basis 'far23' has no speed point 'v_d'; valid: VB, VC"
    )


def test_the_derived_gust_names_the_altitude_in_metres_and_feet():
    """51,000 ft = 15,544.8 m is above the 50,000 ft of 23.333(c)(1)(iii)."""
    basis = load_discrete_basis("far23")
    assert refused(derived_gust_velocity, basis, "VC", float("nan")) == (
        "altitude_m must be finite, got nan"
    )
    assert refused(derived_gust_velocity, basis, "VC", 51_000 * FT) == (
        "altitude 15544.8 m (51000 ft) is above 50000 ft, where far23 defines no derived "
        "gust velocity"
    )


def test_the_discrete_formulas_name_the_negative_input():
    """Each input of Table 2's formulas is named, with the value (an array's first bad one)."""
    assert refused(mass_ratio, 2000.0, 0.0, 2.0, 5.0) == "density must be finite and > 0, got 0.0"
    assert refused(mass_ratio, 2000.0, np.array([1.0, -1.0]), 2.0, 5.0) == (
        "density must be finite and > 0, got -1.0"
    )
    assert refused(normal_load_factor_increment, 0.8, -1.0, 100.0, 5.0, 2000.0) == (
        "U_de must be finite and >= 0, got -1.0"
    )
    assert refused(normal_load_factor_increment, 0.8, np.array([1.0, np.nan]), 1e2, 5.0, 2e3) == (
        "U_de must be finite and >= 0, got nan"
    )
    assert refused(tail_load, 0.8, -1.0, 100.0, 5.0, 20.0) == (
        "U_de must be finite and >= 0, got -1.0"
    )
    assert refused(tail_load, 0.8, np.array([-2.0]), 100.0, 5.0, 20.0) == (
        "U_de must be finite and >= 0, got -2.0"
    )


# --- model.py: the short period of Eq. (9) and the flat-yaw mode of Eq. (15) ------------


def test_a_mode_outside_the_method_names_its_damping_sum_and_derivatives():
    """By hand at U = 100 m/s. Short period, Eq. (9): Z_w = M_q = -1, M_w = -0.01,
    M_ẇ = 0.03 give ω0² = 1 + 1 = 2 and M_q + Z_w + U M_ẇ = 1 >= 0, ζ = -1/(2√2) =
    -0.3536; Z_w = M_q = -30, M_w = 8.99 give ω0² = 900 - 899 = 1 and ζ = 60/2 = 30 > 10;
    Z_w = 0 leaves γ undefined. Flat yaw, Eq. (15): Y_v = -0.2, N_r = 0.5, N_v = 0.01 give
    ω0β² = -0.1 + 1 = 0.9, N_r + Y_v = 0.3, ζ = -0.3/(2√0.9) = -0.1581."""
    args = (100.0, 3.0, 762.0, 0.8)
    sp = ("M_q + Z_w + U·M_ẇ", "Cm_q, Cm_alphadot, CL_alpha")
    fy = ("N_r + Y_v", "Cn_r, CY_beta")
    for mode, name, (text, _), d in (
        (short_period, "short period", sp, LongitudinalDerivatives(-1.0, -0.01, 0.03, -1.0)),
        (flat_yaw, "flat-yaw mode", fy, LateralDerivatives(-0.2, 0.01, 0.5)),
    ):
        damping, zeta = ("1", "-0.3536") if mode is short_period else ("0.3", "-0.1581")
        assert refused(mode, d, *args) == (
            f"the {name} is not damped: {text} = {damping} 1/s ≥ 0 gives ζ = {zeta}; the "
            "stationary response does not exist"
        )
    for mode, name, (text, keys), d, no_force in (
        (short_period, "short period", sp, LongitudinalDerivatives(-30.0, 8.99, 0.0, -30.0),
         LongitudinalDerivatives(0.0, -0.01, 0.0, -2.0)),
        (flat_yaw, "flat-yaw mode", fy, LateralDerivatives(-30.0, -8.99, -30.0),
         LateralDerivatives(0.0, 0.01, -2.0)),
    ):  # fmt: skip
        assert refused(mode, d, *args) == (
            f"the {name} is damped far beyond critical: ζ = 30 > 10 ({text} = -60 1/s "
            "against ω0 = 1 rad/s); the response integrals are implemented for ζ ≤ 10 "
            f"(check the sign and size of {keys}, and the static stability that sets ω0)"
        )
        assert refused(mode, no_force, *args) == (
            f"the {name} has no aerodynamic force derivative (γ undefined)"
        )


# --- vn.py: the V-n diagram of 23.333 and 25.333 ----------------------------------------


def test_the_vn_diagram_names_what_its_rule_or_points_lack():
    """A manoeuvre rule needs a positive and a negative factor (23.337, 25.337); the gust
    lines need ascending speed points; W and W/S are > 0."""
    end = SourcedValue(0.0, "25.337(c)(2)", "V")
    rule = ManoeuvreRule(
        None, None, None, None, "25.337(b)", "V", -1.0, None, "25.337(c)", "V", end
    )
    assert refused(limit_manoeuvre_load_factors, rule, 1e5) == (
        "the manoeuvre rule has no positive load factor"
    )
    only_positive = dataclasses.replace(rule, positive_constant=2.5, negative_constant=None)
    assert refused(limit_manoeuvre_load_factors, only_positive, 1e5) == (
        "the manoeuvre rule has no negative load factor"
    )
    assert refused(limit_manoeuvre_load_factors, rule, 0.0) == (
        "weight_N must be finite and > 0, got 0.0"
    )
    assert refused(stall_speed, 0.0, 2.0) == "wing_loading_pa must be finite and > 0, got 0.0"
    assert refused(gust_envelope, [10.0], [], 2000.0, 1.5, -1.0) == (
        "the gust envelope needs at least one speed point"
    )
    assert refused(gust_envelope, [10.0], [(50.0, 1.0), (40.0, 1.0)], 2000.0, 1.5, -1.0) == (
        "the gust speed points must be ascending and positive"
    )


# --- mission.py, spectra.py: Appendix G's mission analysis, the gust spectra -----------


def test_a_mission_names_the_segment_and_the_bad_value():
    """Each segment's fraction in (0, 1], N0, Ā, b1, b2 > 0, P1, P2 in [0, 1]; the
    fractions 0.5 + 0.5 + 0.25 = 1.25 sum above 1 (Appendix G (c)(3))."""
    seg = MissionSegment("climb", 0.5, 1.0, 0.1, 1.0, 5.0, 0.1, 10.0)
    assert refused(dataclasses.replace, seg, time_fraction=1.5) == (
        "mission segment 'climb': time_fraction must be in (0, 1], got 1.5"
    )
    assert refused(dataclasses.replace, seg, A_bar=0.0) == (
        "mission segment 'climb': A_bar must be finite and > 0, got 0.0"
    )
    assert refused(dataclasses.replace, seg, P2=2.0) == (
        "mission segment 'climb': P2 must be in [0, 1], got 2.0"
    )
    assert refused(exceedance_rate, 1.0, []) == "mission analysis needs at least one segment"
    assert refused(exceedance_rate, 1.0, [seg, "x"]) == "segments must be MissionSegment, got str"
    quarter = dataclasses.replace(seg, time_fraction=0.25)
    assert refused(exceedance_rate, 1.0, [seg, seg, quarter]) == (
        "time fractions of the segments sum to 1.25 > 1"
    )
    assert refused(design_load_at_rate, [seg], 0.0) == (
        "rate_per_hour must be finite and > 0, got 0.0"
    )


def test_the_gust_spectrum_names_the_valid_ones():
    """The spectra are von Karman, Eq. (4), and Dryden; any other name is refused."""
    assert refused(gust_psd, 1.0, 762.0, 100.0, spectrum="kaimal") == (
        "spectrum must be one of von-karman, dryden; got 'kaimal'"
    )


def test_a_non_finite_integral_is_refused_not_returned(monkeypatch):
    """Every input of the domain gives finite integrals (the far corners that overflowed,
    a k0 = 1e-300 with s k0 = 1e300, s k0 = 1e308, are refused by the domain now:
    tests/core/test_integrals_domain.py). Should a quadrature overflow all the same, the
    integrals refuse to return inf or NaN: here the quadrature is made to return inf."""

    def overflowing(a, *args):
        return np.full((a.size, 4), np.inf)

    monkeypatch.setattr(integrals, "_quadrature", overflowing)
    monkeypatch.setattr(integrals, "_between", overflowing)
    with pytest.raises(FloatingPointError) as raised:
        response_integrals(0.1, 1.0, 0.3)
    assert str(raised.value) == "non-finite response integral (please report this input)"
    with pytest.raises(FloatingPointError) as raised:
        cumulative_response_integrals(0.1, 1.0, 0.3, [1.0, np.inf])
    assert str(raised.value) == "non-finite cumulative response integral"
