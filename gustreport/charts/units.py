"""Presentation units of a report: SI, US or both, one unit per quantity.

Everything inside gustreport, and results.yaml, is SI; a report shows its numbers in the
units a case asks for (case key ``report.units``): ``SI``, ``US`` (lbf, lb, ft, ft/s, kt,
slug·ft²) or ``both`` (SI, with the US value beside it). Each *kind* of quantity has one
unit per system, so that a quantity reads the same in every table and chart of a report:
a flight speed is in kt and a gust velocity in ft/s in a US report, a force always in lbf
(never kN in one place and N in another). The conversion factors come from pint (the
case files' units library), once per kind.

It lives with the charts because they are the lowest stage that presents numbers; the
report's tables (``gustreport.render``) use the same :class:`Presentation`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache
from typing import Any

from gustreport.case.units import unit_registry

MODES = ("SI", "US", "both")

_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def fmt(value: Any, digits: int = 4, trim: bool = False) -> str:
    """A number with ``digits`` significant digits, Unicode minus and ×10ⁿ; text as is.
    ``trim``: without trailing zeros, for a value as a case file gives it (0.8, not
    0.800000: a given number has the digits it was written with).

    >>> fmt(0.080797), fmt(-1323.48), fmt(1.5e-7), fmt(None), fmt(20093.4, 6)
    ('0.08080', '−1323', '1.500 × 10⁻⁷', '—', '20093.4')
    >>> fmt(0.8, 6, trim=True), fmt(10.0, 6, True), fmt(2e-5, 6, True), fmt(77.68111, 6, True)
    ('0.8', '10', '2 × 10⁻⁵', '77.6811')
    """
    if value is None:
        return "—"
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return str(value)
    x = float(value)
    if not math.isfinite(x):
        return str(x)
    if x == 0:
        return "0"
    exponent = math.floor(math.log10(abs(x)))
    if -4 <= exponent < max(digits, 6):
        decimals = max(digits - 1 - exponent, 0)
        text = _trimmed(f"{x:.{decimals}f}", trim)
    else:
        mantissa, exp = f"{x:.{digits - 1}e}".split("e")
        text = f"{_trimmed(mantissa, trim)} × 10{str(int(exp)).translate(_SUPERSCRIPT)}"
    return text.replace("-", "−", 1) if text.startswith("-") else text


def _trimmed(digits: str, trim: bool) -> str:
    """``'0.800000'`` → ``'0.8'`` and ``'10.0000'`` → ``'10'`` when ``trim``."""
    return digits.rstrip("0").rstrip(".") if trim and "." in digits else digits


@dataclass(frozen=True)
class Kind:
    """A kind of quantity: its unit label in SI and in US units (typeset, Unicode), and
    the pint expressions of the two units."""

    si: str
    us: str
    si_pint: str
    us_pint: str


KINDS: dict[str, Kind] = {
    "length": Kind("m", "ft", "m", "ft"),
    "area": Kind("m²", "ft²", "m**2", "ft**2"),
    "mass": Kind("kg", "lb", "kg", "lb"),
    "force": Kind("N", "lbf", "N", "lbf"),
    "weight": Kind("N", "lbf", "N", "lbf"),
    "inertia": Kind("kg·m²", "slug·ft²", "kg*m**2", "slug*ft**2"),
    "density": Kind("kg/m³", "slug/ft³", "kg/m**3", "slug/ft**3"),
    "pressure": Kind("Pa", "lbf/ft²", "Pa", "lbf/ft**2"),
    "airspeed": Kind("m/s", "kt", "m/s", "knot"),  # flight speeds, TAS and EAS
    "gust_velocity": Kind("m/s", "ft/s", "m/s", "ft/s"),  # U_de, U_σ, b1, b2
    "acceleration": Kind("m/s²", "ft/s²", "m/s**2", "ft/s**2"),
    "per_length": Kind("1/m", "1/ft", "1/m", "1/ft"),  # M_ẇ
    "per_length_time": Kind("1/(m·s)", "1/(ft·s)", "1/(m*s)", "1/(ft*s)"),  # M_w, N_v
    # Ā_n: load factor (g, a number) per unit gust velocity
    "load_factor_per_gust": Kind("g/(m/s)", "g/(ft/s)", "s/m", "s/ft"),
    "force_per_gust": Kind("N/(m/s)", "lbf/(ft/s)", "N*s/m", "lbf*s/ft"),  # Ā_yVT
    "load_factor_gain_squared": Kind("g²/(m/s)²", "g²/(ft/s)²", "s**2/m**2", "s**2/ft**2"),
    "force_gain_squared": Kind("N²/(m/s)²", "lbf²/(ft/s)²", "N**2*s**2/m**2", "lbf**2*s**2/ft**2"),
}
"""Every kind of dimensional quantity a report shows. Dimensionless numbers, load
factors [g], frequencies [rad/s] and rates [1/s] are the same in both systems."""


US_FACTORS: dict[str, float] = {
    "length": 3.2808398950131235,
    "area": 10.763910416709724,
    "mass": 2.2046226218487757,
    "force": 0.22480894309971053,
    "weight": 0.22480894309971053,
    "inertia": 0.7375621492772655,
    "density": 0.0019403203319797151,
    "pressure": 0.02088543423315013,
    "airspeed": 1.9438444924406049,
    "gust_velocity": 3.2808398950131235,
    "acceleration": 3.2808398950131235,
    "per_length": 0.30479999999999996,
    "per_length_time": 0.30479999999999996,
    "load_factor_per_gust": 0.30479999999999996,
    "force_per_gust": 0.06852176585679173,
    "load_factor_gain_squared": 0.09290303999999999,
    "force_gain_squared": 0.0046952323961329916,
}
"""pint's value of one SI unit of each kind in its US unit, as floats: a report in US
units is written without importing pint (0.15 s). ``tests/charts/test_units.py``
checks each against the installed pint; a kind missing here is asked of pint."""


@cache
def us_factor(kind: str) -> float:
    """The US value of one SI unit of ``kind`` (pint's, :data:`US_FACTORS`)."""
    if kind in US_FACTORS:
        return US_FACTORS[kind]
    k = KINDS[kind]
    return float(unit_registry().Quantity(1.0, k.si_pint).to(k.us_pint).magnitude)


@dataclass(frozen=True)
class Presentation:
    """How a report shows quantities: ``mode`` SI, US or both (SI with US beside it).

    The primary system is the one charts use: US for ``US``, SI otherwise (a chart of a
    ``both`` report is in SI; its caption gives the US unit)."""

    mode: str = "SI"

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise ValueError(f"presentation units must be one of {MODES}, got {self.mode!r}")

    @property
    def us(self) -> bool:
        """True when the primary system is US."""
        return self.mode == "US"

    def factor(self, kind: str) -> float:
        """Multiplier from the SI value to the primary system's value."""
        return us_factor(kind) if self.us else 1.0

    def unit(self, kind: str) -> str:
        """The primary unit of ``kind``, e.g. ``'kt'``."""
        k = KINDS[kind]
        return k.us if self.us else k.si

    def label(self, kind: str) -> str:
        """The unit as a table shows it: ``'m/s'``, ``'kt'`` or ``'m/s (kt)'``."""
        k = KINDS[kind]
        return {"SI": k.si, "US": k.us, "both": f"{k.si} ({k.us})"}[self.mode]

    def convert(self, kind: str, si_value: float) -> float:
        """The value in the primary system."""
        return si_value * self.factor(kind)

    def number(self, kind: str, si_value: float | None, digits: int = 4, trim: bool = False) -> str:
        """The number alone, for a table with the unit in its own column:
        ``'140.0'``, or ``'72.02 (140.0)'`` in a ``both`` report (``trim``: see :func:`fmt`)."""
        if si_value is None:
            return fmt(None)
        if self.mode == "both":
            us = si_value * us_factor(kind)
            return f"{fmt(si_value, digits, trim)} ({fmt(us, digits, trim)})"
        return fmt(self.convert(kind, si_value), digits, trim)

    def quantity(
        self, kind: str, si_value: float | None, digits: int = 4, trim: bool = False
    ) -> str:
        """Number and unit, for running text: ``'140.0 kt'`` or
        ``'72.02 m/s (140.0 kt)'`` (``trim``: see :func:`fmt`)."""
        if si_value is None:
            return fmt(None)
        k = KINDS[kind]
        if self.mode == "both":
            us = si_value * us_factor(kind)
            return f"{fmt(si_value, digits, trim)} {k.si} ({fmt(us, digits, trim)} {k.us})"
        return f"{fmt(self.convert(kind, si_value), digits, trim)} {self.unit(kind)}"

    @property
    def description(self) -> str:
        """What the mode means, for the report's identification table."""
        return {
            "SI": "SI (N, kg, m, m/s, kg·m²)",
            "US": "US customary (lbf, lb, ft, ft/s for gusts, kt for flight speeds, slug·ft²)",
            "both": "SI, with the US customary value beside it in parentheses "
            "(lbf, lb, ft, ft/s, kt, slug·ft²)",
        }[self.mode]


SI = Presentation("SI")
"""The default presentation: SI throughout (results.yaml's units)."""
