"""Independent paths for the tests of the analysis: the ISA and the unit texts of the
shipped cases, written here from their definitions (not the package's ambiance or pint),
so that single runs built from a case file's own text do not share the code under test."""

from __future__ import annotations

import math

FT = 0.3048  # international foot, exact
KT = 1852.0 / 3600.0  # knot: one nautical mile (1852 m) per hour, exact
LB = 0.45359237  # international avoirdupois pound, exact
G0 = 9.80665  # standard gravity, exact

UNITS = {"ft": FT, "kt": KT, "ft/s": FT, "m/s": 1.0, "m": 1.0, "kg": 1.0}


def isa_density(h_m: float) -> float:
    """ISA density [kg/m^3] to 20 km from the ICAO formulas: the troposphere's lapse
    rate, then the isothermal layer above 11 km."""
    T0, p0, lapse, R = 288.15, 101325.0, 0.0065, 287.05287
    T11 = T0 - lapse * 11000.0
    if h_m <= 11000.0:
        T = T0 - lapse * h_m
        return p0 * (T / T0) ** (G0 / (R * lapse)) / (R * T)
    p11 = p0 * (T11 / T0) ** (G0 / (R * lapse))
    return p11 * math.exp(-G0 * (h_m - 11000.0) / (R * T11)) / (R * T11)


def quantity(text: str) -> float:
    """'150 kt', '10000 ft', '1900 kg', '100 m/s' in SI, parsed here."""
    value, unit = text.split()
    return float(value) * UNITS[unit]
