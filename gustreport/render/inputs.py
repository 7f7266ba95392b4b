"""How the inputs table shows a case value: the airspeed a speed is (TAS or EAS) and a
number as the case file writes it, typeset (``2e-05`` → 2 × 10⁻⁵)."""

from __future__ import annotations

import re
from typing import Any

from gustreport.charts.units import Presentation, fmt
from gustreport.render.document import unit_text

_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")
_E_NUMBER = re.compile(r"(?<![\w.])([-+]?\d+(?:\.\d*)?|\.\d+)[eE]([-+]?\d+)\b")
_MINUS = re.compile(r"^-(?=[\d.])")
_NUMBER = re.compile(r"[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?=\s|$)")

EAS_BLOCKS = ("flight_envelope.",)
"""Blocks whose speeds are all equivalent airspeeds (the design speeds of 23.335, 25.335)."""


def airspeed_reference(key: str) -> str:
    """``'EAS'`` or ``'TAS'`` for a case value that is an airspeed, by the case format's
    definitions: ``equivalent_airspeed`` and the V-n block's speeds are EAS, every other
    ``speed`` (``flight.speed``, a mission segment's) is true airspeed."""
    last = key.rsplit(".", 1)[-1]
    if last == "equivalent_airspeed" or key.startswith(EAS_BLOCKS):
        return "EAS"
    return "TAS"


def input_unit(units: Presentation, kind: str, key: str) -> str:
    """The unit column of a case value: ``'kt TAS'``, ``'m/s EAS (kt EAS)'``, ``'ft'``."""
    if kind != "airspeed":
        return units.label(kind)
    ref = airspeed_reference(key)
    if units.mode == "both":
        return f"{Presentation('SI').unit(kind)} {ref} ({Presentation('US').unit(kind)} {ref})"
    return f"{units.unit(kind)} {ref}"


def given_number(text: str) -> str:
    """A number as written, in the report's notation (Unicode minus, ×10ⁿ):
    ``'2e-05'`` → ``'2 × 10⁻⁵'``, ``'-0.9'`` → ``'−0.9'``; other text as is.

    >>> given_number("2e-05"), given_number("2.0E+3 kg"), given_number("-0.9"), given_number("VC")
    ('2 × 10⁻⁵', '2.0 × 10³ kg', '−0.9', 'VC')
    """

    def power(m: re.Match[str]) -> str:
        return f"{m[1]} × 10{str(int(m[2])).translate(_SUPERSCRIPT)}"

    return _MINUS.sub("−", _E_NUMBER.sub(power, text))


def exact_number(value: float) -> str:
    """An input used as it is (a rate, a probability) with its shortest exact digits, in
    the notation of :func:`given_number`, as the inputs table shows it.

    >>> exact_number(2e-05), exact_number(0.25), exact_number(1.0)
    ('2 × 10⁻⁵', '0.25', '1.0')
    """
    return given_number(repr(float(value)))


def used_number(given: str, used: str) -> str:
    """The value used, with the digits of the value given when it is the same number
    (``'1.0'`` given, 1 used: ``'1.0'``); a converted value as formatted (``used``).

    >>> used_number("1.0", "1"), used_number("3.0 ft/s", "3"), used_number("3.0 ft/s", "0.9144")
    ('1.0', '3.0', '0.9144')
    """
    m = _NUMBER.match(given.replace("−", "-"))
    if m is None:
        return used
    try:
        same = float(m[0]) == float(used.replace("−", "-"))
    except ValueError:
        return used
    return m[0].replace("-", "−", 1) if same else used


def input_row(item: Any, kind: str | None, units: Presentation) -> dict[str, str]:
    """A row of the case-values table (``item``: a case's :class:`InputValue`, ``kind``:
    its kind of quantity or None). The value used has the digits it was given (0.8, not
    0.800000; 6 significant digits at most when converted); the value as given has its
    unit typeset (ft^2 as ft²) and its power of ten (2e-05 as 2 × 10⁻⁵); names as
    written."""
    si = item.si
    if not isinstance(si, (int, float)) or isinstance(si, bool):
        value = "—" if si is None else str(si)
        # a speed point (VC) is typeset as the report writes it (V_C); other names as written
        typeset = item.key.endswith("speed_point")
        return {"key": item.key, "given": item.given, "value": value, "unit": "",
                "typeset": typeset}  # fmt: skip
    if kind is None:
        value, unit, given = fmt(si, 6, trim=True), "–", given_number(item.given)
    else:
        value = units.number(kind, float(si), 6, trim=True)
        unit, given = input_unit(units, kind, item.key), unit_text(given_number(item.given))
    return {"key": item.key, "given": given, "value": used_number(item.given, value),
            "unit": unit, "typeset": False}  # fmt: skip
