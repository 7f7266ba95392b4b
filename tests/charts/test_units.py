"""Presentation units: SI, US and both; one unit per kind of quantity. The expected
factors are built here from the exact definitions of the units (not from pint)."""

from __future__ import annotations

import pytest

from gustreport.charts.units import KINDS, Presentation, fmt, us_factor

FT = 0.3048  # m, exact
LB = 0.45359237  # kg, exact
LBF = LB * 9.80665  # N, exact
SLUG = LBF / FT  # kg
KT = 1852.0 / 3600.0  # m/s, exact

EXPECTED = {
    "length": 1 / FT,
    "area": 1 / FT**2,
    "mass": 1 / LB,
    "force": 1 / LBF,
    "weight": 1 / LBF,
    "inertia": 1 / (SLUG * FT**2),
    "density": FT**3 / SLUG,
    "pressure": FT**2 / LBF,
    "airspeed": 1 / KT,
    "gust_velocity": 1 / FT,
    "acceleration": 1 / FT,
    "per_length": FT,
    "per_length_time": FT,
    "load_factor_per_gust": FT,
    "force_per_gust": FT / LBF,
    "load_factor_gain_squared": FT**2,
    "force_gain_squared": (FT / LBF) ** 2,
}


def test_every_kind_has_its_us_factor():
    assert set(KINDS) == set(EXPECTED)
    for kind, factor in EXPECTED.items():
        assert us_factor(kind) == pytest.approx(factor, rel=1e-12), kind


def test_si_shows_si():
    p = Presentation("SI")
    assert p.unit("airspeed") == "m/s" and p.label("inertia") == "kg·m²"
    assert p.number("force", 1712.3) == "1712" and p.quantity("length", 762.0) == "762.0 m"
    assert p.factor("force") == 1.0


def test_us_shows_us_units():
    p = Presentation("US")
    kinds = ("force", "mass", "length", "gust_velocity", "airspeed", "inertia")
    assert [p.unit(k) for k in kinds] == ["lbf", "lb", "ft", "ft/s", "kt", "slug·ft²"]
    assert p.quantity("airspeed", 140 * KT) == "140.0 kt"
    assert p.quantity("gust_velocity", 50 * FT) == "50.00 ft/s"
    assert p.number("mass", 997.9) == fmt(997.9 / LB)  # 2200 lb
    assert p.number("mass", 997.9) == "2200"


def test_both_shows_si_with_us_beside_it():
    p = Presentation("both")
    assert p.label("force") == "N (lbf)"
    assert p.number("force", 4448.2216152605) == "4448 (1000)"
    assert p.quantity("airspeed", 100 * KT) == "51.44 m/s (100.0 kt)"
    assert p.factor("force") == 1.0  # charts of a "both" report are SI


def test_unknown_mode_is_refused():
    with pytest.raises(ValueError, match="SI"):
        Presentation("imperial")


def test_missing_values_are_a_dash():
    assert Presentation("US").number("force", None) == "—"
    assert Presentation("both").quantity("force", None) == "—"


def test_the_us_factors_written_out_are_pints_to_the_last_bit():
    """US_FACTORS spare a US report pint's import; they are the floats pint computes."""
    from gustreport.case.units import unit_registry
    from gustreport.charts.units import US_FACTORS

    assert set(US_FACTORS) == set(KINDS)
    for kind, factor in US_FACTORS.items():
        k = KINDS[kind]
        assert factor == unit_registry().Quantity(1.0, k.si_pint).to(k.us_pint).magnitude, kind
