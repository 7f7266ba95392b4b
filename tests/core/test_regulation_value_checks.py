"""What the regulation values and the tuned-gust basis refuse, and what a tuned-gust
condition cites (the validation mutants that `make mutation` found untested)."""

from __future__ import annotations

import dataclasses
import math

import pytest

from gustreport.core.design import FlightProfile
from gustreport.core.discrete import SourcedValue
from gustreport.core.tuned_gust import (
    ReferenceGustBreakpoint,
    TunedGustBasis,
    tuned_gust_intensity,
)
from gustreport.regulations import load_tuned_gust_basis

FOOT = 0.3048  # exact


@pytest.fixture(scope="module")
def basis() -> TunedGustBasis:
    return load_tuned_gust_basis("far25-341a")


@pytest.mark.parametrize("status", ["V", "C", "R"])
def test_sourced_value_keeps_a_tagged_finite_value(status):
    """The three tags of REGULATIONS.md are accepted, and the value is kept as given."""
    value = SourcedValue(15.24, "14 CFR 23.333(c)(1)(i)", status)
    assert (value.value, value.source, value.status) == (15.24, "14 CFR 23.333(c)(1)(i)", status)


@pytest.mark.parametrize(
    ("value", "status", "message"),
    [
        (15.24, "v", r"status must be one of \('V', 'C', 'R'\), got 'v' \(14 CFR 23\.333"),
        (math.nan, "V", r"value must be finite, got nan \(14 CFR 23\.333\(c\)\(1\)\(i\)\)"),
        (math.inf, "C", r"value must be finite, got inf \(14 CFR 23\.333"),
    ],
)
def test_sourced_value_refuses_an_untagged_or_infinite_value_naming_its_source(
    value, status, message
):
    with pytest.raises(ValueError, match=message):
        SourcedValue(value, "14 CFR 23.333(c)(1)(i)", status)


SRC = "14 CFR 25.341(a)(5)(i)"


def test_a_breakpoint_refuses_an_untagged_infinite_or_non_positive_value():
    assert ReferenceGustBreakpoint(0.0, 0.5, SRC, "V").U_ref_mps == 0.5  # small but > 0
    with pytest.raises(ValueError, match=r"status must be one of \('V', 'C', 'R'\), got 'v'"):
        ReferenceGustBreakpoint(0.0, 17.07, SRC, "v")
    for altitude, U_ref in ((math.nan, 17.07), (0.0, math.inf)):
        with pytest.raises(ValueError, match=r"breakpoint values must be finite \(14 CFR"):
            ReferenceGustBreakpoint(altitude, U_ref, SRC, "V")
    for U_ref in (0.0, -1.0):
        with pytest.raises(ValueError, match=rf"U_ref must be > 0, got {U_ref!r} \(14 CFR"):
            ReferenceGustBreakpoint(0.0, U_ref, SRC, "V")


def test_a_basis_needs_two_ascending_breakpoints_and_0_lt_h_min_lt_h_max(basis):
    first, second = basis.breakpoints[:2]
    two = dataclasses.replace(basis, breakpoints=(first, second))  # two are enough
    assert two.breakpoints == (first, second)
    for points in ((first,), (first, first), (second, first)):
        with pytest.raises(ValueError, match="far25-341a: needs >= 2 breakpoints with ascend"):
            dataclasses.replace(basis, breakpoints=points)
    H_max = basis.H_max_m
    small = dataclasses.replace(basis, H_min_m=dataclasses.replace(H_max, value=0.5))
    assert small.H_min_m.value == 0.5  # any positive H_min below H_max
    for H_min in (0.0, H_max.value):
        with pytest.raises(ValueError, match="far25-341a: needs 0 < H_min < H_max"):
            dataclasses.replace(basis, H_min_m=dataclasses.replace(H_max, value=H_min))
    with pytest.raises(ValueError, match="far25-341a: gust shape status 'x'"):
        dataclasses.replace(basis, gust_shape_status="x")


def test_gradients_must_be_a_non_empty_vector_inside_30_to_350_ft(basis):
    profile = FlightProfile(F_g=0.9, Z_mo_m=40000 * FOOT)
    ends = tuned_gust_intensity(basis, "VC", 0.0, profile, [30 * FOOT, 350 * FOOT])
    assert ends.H_m.tolist() == [30 * FOOT, 350 * FOOT]  # both ends belong to the range
    for bad in ([], [[30 * FOOT, 350 * FOOT]]):
        with pytest.raises(ValueError, match="H_m must be a non-empty one-dimensional array"):
            tuned_gust_intensity(basis, "VC", 0.0, profile, bad)
    with pytest.raises(ValueError, match=r"within 30 ft to 350 ft .*got 9\.144 m to 106\.71"):
        tuned_gust_intensity(basis, "VC", 0.0, profile, [30 * FOOT, 350.1 * FOOT])


@pytest.mark.parametrize(
    ("point", "factor"), [("VB", "factor_VB"), ("VC", None), ("VD", "factor_VD")]
)
def test_a_condition_cites_its_speed_point_factor(basis, point, factor):
    """V_B cites the factor of (a)(5)(i) (U_ref the same as at V_C), V_D the half of
    (a)(5)(ii), V_C neither; then F_gz, H_ref and the exponent, after the two bracketing
    breakpoints."""
    profile = FlightProfile(F_g=0.9, Z_mo_m=40000 * FOOT)
    cond = tuned_gust_intensity(basis, point, 10000 * FOOT, profile, [100 * FOOT])
    assert cond.speed_point == point and cond.altitude_m == 10000 * FOOT
    assert cond.H_reference_m == basis.H_reference_m.value
    assert cond.H_exponent == basis.H_exponent.value
    first, second = basis.breakpoints[:2]  # 10,000 ft lies between sea level and 15,000 ft
    expected = [(first.source, first.status), (second.source, second.status)]
    if factor:
        expected.append((getattr(basis, factor).source, getattr(basis, factor).status))
    expected += [(v.source, v.status) for v in
                 (basis.F_gz_altitude_m, basis.H_reference_m, basis.H_exponent)]  # fmt: skip
    assert list(cond.sources) == expected
