"""The same aircraft in SI and in US units gives the same results (relative 1e-9)."""

from __future__ import annotations

import math

import pytest

from gustreport import analyze, load_case
from gustreport.analysis.results import leaves as iter_leaves
from tests.conftest import SAMPLE, sample_doc, write_case

FT, LBF, SLUG = 0.3048, 4.4482216152605, 14.593902937206364
KT = 1852 / 3600


def us_units_doc():
    """cases/paper-sample.yaml with every quantity rewritten in US units (17 digits)."""
    doc = sample_doc()
    ac, vt, fl, tb = (
        doc["aircraft"],
        doc["aircraft"]["vertical_tail"],
        doc["flight"],
        doc["turbulence"],
    )
    del ac["mass"]
    ac["weight"] = f"{7880 * 9.80665 / LBF!r} lbf"
    ac["wing_area"] = f"{31.8 / FT**2!r} ft^2"
    ac["mean_chord"] = f"{2.6 / FT!r} ft"
    ac["span"] = f"{13.6 / FT!r} ft"
    ac["pitch_inertia"] = f"{39600 / (SLUG * FT**2)!r} slug*ft^2"
    ac["yaw_inertia"] = f"{69800 / (SLUG * FT**2)!r} slug*ft^2"
    vt["area"] = f"{5.4 / FT**2!r} ft^2"
    vt["mean_chord"] = f"{1.8 / FT!r} ft"
    vt["arm"] = f"{5.4 / FT!r} ft"
    fl["speed"] = f"{244 / KT!r} kt"
    fl["density"] = f"{0.675 / (SLUG / FT**3)!r} slug/ft^3"
    fl["altitude"] = f"{6100 / FT!r} ft"
    tb["scale"] = f"{764 / FT!r} ft"
    return doc


def test_si_and_us_units_agree(tmp_path):
    si = analyze(load_case(SAMPLE)).to_dict()
    us = analyze(load_case(write_case(tmp_path, us_units_doc()))).to_dict()
    compared = 0
    for (key, a), (key_b, b) in zip(iter_leaves(si), iter_leaves(us), strict=True):
        assert key == key_b
        if key in ("case.sha256", "case.source") or isinstance(a, str) or a is None:
            continue
        if isinstance(a, list):
            continue
        assert math.isclose(a, b, rel_tol=1e-9, abs_tol=0.0), (key, a, b)
        compared += 1
    assert compared >= 45


@pytest.mark.parametrize(
    "text, si",
    [
        ("474.3 kt", 474.3 * KT),
        ("800 ft/s", 800 * FT),
        ("878.4 km/h", 244.0),
        ("17370 lbf", 17370 * LBF),
        ("3000 slug*ft^2", 3000 * SLUG * FT**2),
        ("0.00131 slug/ft^3", 0.00131 * SLUG / FT**3),
        ("1.5e3 m", 1500.0),
    ],
)
def test_unit_conversions(text, si):
    from gustreport.case.units import (
        DENSITY,
        FORCE,
        INERTIA,
        LENGTH,
        SPEED,
        parse_quantity,
    )  # fmt: skip

    dim = {
        "kt": SPEED,
        "ft/s": SPEED,
        "km/h": SPEED,
        "lbf": FORCE,
        "slug*ft^2": INERTIA,
        "slug/ft^3": DENSITY,
        "m": LENGTH,
    }[text.split(" ", 1)[1]]
    assert parse_quantity(text, dim) == pytest.approx(si, rel=1e-12)


def test_isa_altitude_is_geopotential():
    """20 000 ft pressure altitude: ISA density 0.65269 kg/m³ (ICAO table); reading the
    altitude as geometric height would give 0.65312 (0.07% off)."""
    from gustreport.case import isa_density, isa_pressure_altitude

    rho = isa_density(20000 * FT)
    assert rho == pytest.approx(0.652694, rel=2e-6)
    assert isa_pressure_altitude(rho) == pytest.approx(20000 * FT, abs=1e-3)
    assert isa_density(0.0) == pytest.approx(1.225, rel=1e-6)


def test_altitude_only_case_uses_isa_and_density_only_case_gets_altitude(tmp_path):
    doc = sample_doc()
    del doc["flight"]["density"]
    case = load_case(write_case(tmp_path, doc, "alt.yaml"))
    assert case.flight.density_source == "ISA"
    assert case.flight.density_kgm3 == pytest.approx(0.65238, rel=1e-4)
    doc = sample_doc()
    del doc["flight"]["altitude"]
    case = load_case(write_case(tmp_path, doc, "rho.yaml"))
    assert case.flight.altitude_source.startswith("ISA")
    assert any("altitude not given" in n for n in case.warnings)


def test_density_far_from_isa_is_noted(tmp_path):
    doc = sample_doc()
    doc["flight"]["density"] = "0.9 kg/m^3"
    case = load_case(write_case(tmp_path, doc))
    assert any("differs from ISA" in n for n in case.warnings)
    assert not any("differs from ISA" in n for n in load_case(SAMPLE).warnings)


@pytest.mark.parametrize(
    "text, fragment",
    [
        ("7880 dimensionless", "is dimensionless"),
        ("7880 kg*dBW", "not a plain (multiplicative) unit"),
        ("7880 kg*Np", "dimensionless Np"),
        ("7880 kg*dB", "dimensionless dB"),
        ("7880 degC", "not a mass"),
    ],
)
def test_units_pint_cannot_use_are_input_errors(text, fragment, tmp_path, run_cli):
    """These once escaped as pint's KeyError / AttributeError (a traceback, exit 1)."""
    doc = sample_doc()
    doc["aircraft"]["mass"] = text
    path = write_case(tmp_path, doc)
    status, _, stderr = run_cli("run", path, "--out", tmp_path / "out", "--no-pdf")
    assert status == 2, stderr
    assert "aircraft.mass" in stderr and fragment in stderr, stderr
    assert "Traceback" not in stderr


# The unit texts read without pint (units.SI_FACTORS): the same floats pint gives, and
# the units' exact definitions (NIST SP 811: ft 0.3048 m, lb 0.45359237 kg, lbf = lb·g0,
# slug = lbf·s²/ft, kt 1852 m/h, in 0.0254 m, mph 0.44704 m/s).
EXACT_SI = {
    "m": 1.0, "ft": FT, "in": 0.0254, "km": 1000.0, "m^2": 1.0, "ft^2": FT**2,
    "m/s": 1.0, "kt": KT, "ft/s": FT, "km/h": 1 / 3.6, "mph": 0.44704, "kg": 1.0,
    "lb": 0.45359237, "slug": 0.45359237 * 9.80665 / FT, "N": 1.0, "kN": 1000.0,
    "lbf": 0.45359237 * 9.80665, "kg*m^2": 1.0, "slug*ft^2": 0.45359237 * 9.80665 * FT,
    "kg/m^3": 1.0, "slug/ft^3": 0.45359237 * 9.80665 / FT**4,
}  # fmt: skip


def test_every_unit_read_without_pint_gives_pints_value_to_the_last_bit():
    from gustreport.case import units

    dims = {d.name: d for d in (units.LENGTH, units.AREA, units.SPEED, units.MASS,
                                units.FORCE, units.INERTIA, units.DENSITY)}  # fmt: skip
    numbers = ["1", "2.6", "-0.75", "1500", "7880.125", "3.3e-4", "1e5", "123456.789"]
    for (dim_name, unit), factor in units.SI_FACTORS.items():
        assert factor == pytest.approx(EXACT_SI[unit], rel=1e-15), unit
        for number in numbers:
            fast = units.parse_quantity(f"{number} {unit}", dims[dim_name])
            assert fast == units.pint_quantity(number, unit, dims[dim_name]), (number, unit)


def test_a_unit_of_the_wrong_dimension_is_refused_although_it_is_read_without_pint():
    from gustreport.case import units

    with pytest.raises(ValueError, match="is a \\[length\\]"):
        units.parse_quantity("2.6 m", units.SPEED)
    assert units.parse_quantity("2.6 m", units.LENGTH) == 2.6
