"""The core's refusals say what was wrong, in words a user can act on: each message is
written out here in full, as the user reads it (the name of the value, the value, the
limit and the paragraph), so a message that loses its text, its value or the right unit
conversion of a number in it fails. The case stage passes these messages on with the
key of the case file (tests/case)."""

from __future__ import annotations

import re

import numpy as np
import pytest

from gustreport.core.constants import FT
from gustreport.core.design import (
    FlightProfile,
    design_values,
    flight_profile_factor,
    flight_profile_factor_parts,
    turbulence_intensity,
)
from gustreport.regulations import load_continuous_basis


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
