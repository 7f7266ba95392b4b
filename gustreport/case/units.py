"""Units in case files: ``'244 m/s'`` parsed by pint into SI, dimension-checked.

Every dimensional value of a case file is a string with its unit; a bare number where a
unit is needed is an error, and so is a unit of the wrong dimension. Unit texts are
restricted to the forms engineers write, so that no text can make pint work hard.
"""

from __future__ import annotations

import contextlib
import hashlib
import math
import re
import sys
from collections.abc import Iterator
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import pint


@contextlib.contextmanager
def _hidden(name: str) -> Iterator[None]:
    """The module ``name`` looks absent (``importlib.util.find_spec`` says so) unless it
    is imported already; as it was afterwards."""
    if name in sys.modules:
        yield
        return
    sys.modules[name] = None  # type: ignore[assignment]
    try:
        yield
    finally:
        if name in sys.modules and sys.modules[name] is None:
            del sys.modules[name]


def _pint() -> Any:
    """pint, imported when a unit text first needs it (0.15 s; see :data:`SI_FACTORS`).

    pint supports dask arrays as magnitudes and imports dask whenever it is installed
    (0.07 s, with the batch's Dask extra); gustreport gives pint plain floats only."""
    if "pint" not in sys.modules:
        with _hidden("dask"):
            import pint  # noqa: F401
    return sys.modules["pint"]


_QUANTITY_TEXT = re.compile(
    r"^\s*(?P<num>[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?)\s*(?P<unit>[A-Za-z].*?)\s*$"
)
_UNIT_FACTOR = r"[A-Za-z_]+(?:\s*(?:\^|\*\*)\s*-?[1-4])?"
_UNIT_TEXT = re.compile(rf"^{_UNIT_FACTOR}(?:(?:\s*[*/]\s*|\s+){_UNIT_FACTOR})*$")
_UNIT_NAME = re.compile(r"[A-Za-z_]+")
"""Units as engineers write them: ``m/s``, ``kg*m^2``, ``slug/ft**3``, ``lbf``. No
parentheses and only small integer powers, so no unit text can make pint work hard."""
MAX_QUANTITY_CHARS = 64


def _pint_failures() -> tuple[type[BaseException], ...]:
    """What pint raises on unit texts it cannot use (some of them outside its own types)."""
    return (
        _pint().errors.PintError, AttributeError, KeyError, SyntaxError, TypeError,
        ValueError, ArithmeticError,
    )  # fmt: skip


def pint_cache_folder() -> Path:
    """pint's cache folder for this installation of pint: in the user's cache directory,
    named by pint's version and the folder pint is installed in.

    pint names a cached definition file by its content but stores the paths of the
    files it includes, so one folder shared by two installations (two virtual
    environments) fails in the second once the first is gone (pint's own default
    ``:auto:`` does that); one folder per installation cannot."""
    import platformdirs  # pint's own dependency

    pint = _pint()
    installed = str(Path(pint.__file__).resolve().parent)
    digest = hashlib.sha256(installed.encode()).hexdigest()[:16]
    base = platformdirs.user_cache_path("gustreport", appauthor=False)
    return base / f"pint-{pint.__version__}-{digest}"


@lru_cache(maxsize=1)
def unit_registry() -> pint.UnitRegistry:
    """The single pint registry of the program.

    pint parses its definition files into a registry on every start (0.2 s); with its
    cache folder (:func:`pint_cache_folder`) it reads the parsed registry back in
    0.02 s. The cache is only a speed-up: where it cannot be written, or a file in it is
    damaged (pint writes it in place, so two first runs at once can leave it
    half-written), the registry is built from the definitions as before."""
    pint = _pint()
    try:
        return pint.UnitRegistry(cache_folder=pint_cache_folder())
    except Exception:  # any failure of the cache, never of the definitions
        return pint.UnitRegistry()


def _dimensionless(ureg: pint.UnitRegistry, name: str) -> bool:
    """True for a unit name without dimension (``deg``, ``percent``, ``dimensionless``)."""
    try:
        return not ureg.get_dimensionality(name)
    except _pint_failures():  # 'dimensionless' itself has no entry
        return True


@dataclass(frozen=True)
class Dimension:
    name: str  # e.g. "length"
    pint_dim: str  # e.g. "[length]"
    si_unit: str  # e.g. "m"
    example: str  # e.g. "2.6 m"


LENGTH = Dimension("length", "[length]", "m", "'2.6 m' or '8.5 ft'")
AREA = Dimension("area", "[length] ** 2", "m^2", "'31.8 m^2' or '342 ft^2'")
SPEED = Dimension("speed", "[length] / [time]", "m/s", "'244 m/s', '474 kt' or '800 ft/s'")
MASS = Dimension("mass", "[mass]", "kg", "'7880 kg' or '540 slug'")
FORCE = Dimension("force", "[force]", "N", "'77300 N' or '17370 lbf'")
INERTIA = Dimension(
    "moment of inertia", "[mass] * [length] ** 2", "kg*m^2", "'39600 kg*m^2' or '29200 slug*ft^2'"
)
DENSITY = Dimension(
    "density", "[mass] / [length] ** 3", "kg/m^3", "'0.675 kg/m^3' or '0.00131 slug/ft^3'"
)


SI_FACTORS: dict[tuple[str, str], float] = {
    ("length", "m"): 1.0,
    ("length", "ft"): 0.30479999999999996,
    ("length", "in"): 0.0254,
    ("length", "km"): 1000.0,
    ("area", "m^2"): 1.0,
    ("area", "ft^2"): 0.09290303999999999,
    ("speed", "m/s"): 1.0,
    ("speed", "kt"): 0.5144444444444445,
    ("speed", "ft/s"): 0.30479999999999996,
    ("speed", "km/h"): 0.2777777777777778,
    ("speed", "mph"): 0.44704,
    ("mass", "kg"): 1.0,
    ("mass", "lb"): 0.4535923700000001,
    ("mass", "slug"): 14.59390293720637,
    ("force", "N"): 1.0,
    ("force", "kN"): 1000.0,
    ("force", "lbf"): 4.4482216152605005,
    ("moment of inertia", "kg*m^2"): 1.0,
    ("moment of inertia", "slug*ft^2"): 1.3558179483314006,
    ("density", "kg/m^3"): 1.0,
    ("density", "slug/ft^3"): 515.3788183931964,
}
"""pint's factors to SI of the unit texts case files use most, by dimension name and
unit text as written: a case written in them is read without importing pint (0.15 s of
every run). Each is the float pint's own conversion multiplies by (pint converts a
multiplicative unit as number × factor), so the value is pint's to the last bit;
``tests/case/test_units.py`` checks every one against the installed pint. Any other
text goes to pint."""


def parse_quantity(value: Any, dim: Dimension) -> float:
    """Parse ``'244 m/s'`` into SI; a bare number or a wrong dimension is a ValueError."""
    if isinstance(value, bool) or not isinstance(value, (str, int, float)):
        raise ValueError(f"expected a {dim.name} with its unit, e.g. {dim.example}")
    if isinstance(value, (int, float)):
        raise ValueError(
            f"a bare number where a {dim.name} is needed: give the unit, e.g. {dim.example}"
        )
    if len(value) > MAX_QUANTITY_CHARS:
        raise ValueError(f"text too long for a {dim.name}, e.g. {dim.example}")
    m = _QUANTITY_TEXT.match(value)
    if not m or not _UNIT_TEXT.match(m["unit"]):
        raise ValueError(
            f"not a number followed by a unit; expected a {dim.name}, e.g. {dim.example}"
        )
    factor = SI_FACTORS.get((dim.name, m["unit"]))
    if factor is not None:
        si = float(m["num"]) * factor
        if not math.isfinite(si):
            raise ValueError(f"not a finite {dim.name}")
        return si
    return pint_quantity(m["num"], m["unit"], dim)


def pint_quantity(number: str, unit: str, dim: Dimension) -> float:
    """``number`` (the text of a float) in ``unit`` as SI by pint, dimension-checked; a
    ValueError naming what is wrong otherwise."""
    ureg = unit_registry()
    try:
        units = ureg.parse_units(unit)
    except _pint_failures():
        raise ValueError(
            f"unknown unit {unit!r}; expected a {dim.name}, e.g. {dim.example}"
        ) from None
    scaling = [u for u in _UNIT_NAME.findall(unit) if _dimensionless(ureg, u)]
    if scaling:
        # 'm/s/deg' or '2.6 m*percent' would rescale the value silently
        what = (
            "is dimensionless" if scaling == [unit]
            else f"contains the dimensionless {', '.join(scaling)}"
        )  # fmt: skip
        raise ValueError(f"unit {unit!r} {what}; expected a {dim.name}, e.g. {dim.example}")
    try:
        quantity = ureg.Quantity(float(number), units)
        dimensionality = quantity.dimensionality
    except _pint_failures():
        # logarithmic units (dB, dBW, Np) have no dimensionality pint can multiply
        raise ValueError(
            f"unit {unit!r} is not a plain (multiplicative) unit; expected a "
            f"{dim.name}, e.g. {dim.example}"
        ) from None
    if dimensionality != ureg.get_dimensionality(dim.pint_dim):
        raise ValueError(
            f"unit {unit!r} is a {dimensionality}, not a {dim.name}; e.g. {dim.example}"
        )
    try:
        si = float(quantity.to(dim.si_unit).magnitude)
    except _pint_failures():
        raise ValueError(f"unit {unit!r} cannot be converted to {dim.si_unit}") from None
    if not math.isfinite(si):
        raise ValueError(f"not a finite {dim.name}")
    return si
