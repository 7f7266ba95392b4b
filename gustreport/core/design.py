"""Continuous-turbulence design values: U_σ by regulation basis, and Ā·U_σ.

Pure functions on plain floats, SI units (m, s, N). Two bases:

- ``far25-appendix-g``: FAR 25 Appendix G (b)(3) design envelope analysis
  (removed in 2014). U_σ [TAS] at V_C 85 fps to 30,000 ft, linear to 30 fps at
  80,000 ft; V_B × 1.32, V_D × 0.5. Optional supplementary envelope of (d)(1).
- ``far25-amdt-25-141``: 14 CFR 25.341(b) as amended by Amdt. 25-141 (2015).
  U_σ = U_σref · F_g; U_σref 90 fps at sea level, linear to 79 fps at
  24,000 ft, constant to 60,000 ft; V_D half; V_B as V_C.

The tables are data (``gustreport/regulations/*.yaml``); the loader builds the
frozen :class:`ContinuousBasis` defined here. Limit load = 1-g load ± U_σ Ā;
these are rms-based design values, whereas discrete-gust values are peaks.

For many conditions at once (an envelope), :func:`turbulence_intensity_array` gives U_σ
at an array of altitudes by the same piecewise laws (NaN where the scalar function
refuses), and :func:`flight_profile_factor` and :func:`design_values` take arrays.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gustreport.core.constants import FT
from gustreport.core.discrete import (
    SourcedValue,
    linear_between,
    normalise_speed_point,
    outside_table,
    require_non_negative,
)
from gustreport.core.model import FloatOrArray

F_GZ_ALTITUDE_FT_DEFAULT = 250_000.0
"""Altitude constant of F_gz = 1 − Z_mo/250,000 ft, 14 CFR 25.341(a)(6) [C]."""


@dataclass(frozen=True)
class IntensityBreakpoint:
    """One breakpoint of a piecewise-linear U_σ(altitude) law.

    Attributes
    ----------
    altitude_m : float
        Altitude [m].
    U_sigma_mps : float
        U_σ (or U_σref) at that altitude [m/s TAS].
    source : str
        Paragraph cited.
    status : str
        ``"V"``, ``"C"`` or ``"R"`` as REGULATIONS.md tags it.
    """

    altitude_m: float
    U_sigma_mps: float
    source: str
    status: str


@dataclass(frozen=True)
class ContinuousBasis:
    """A continuous-turbulence regulation basis, values in SI.

    Attributes
    ----------
    name : str
        ``"far25-appendix-g"`` or ``"far25-amdt-25-141"``.
    citation : str
        Edition and paragraphs to cite.
    breakpoints : tuple of IntensityBreakpoint
        U_σ at V_C (Appendix G) or U_σref (Amdt. 25-141) vs altitude, ascending;
        linear in between, constant below the first; undefined above the last.
    factor_VB : SourcedValue
        U_σ(V_B)/U_σ(V_C) [-].
    factor_VD : SourcedValue
        U_σ(V_D)/U_σ(V_C) [-].
    scale_length_m : SourcedValue
        Turbulence scale length L of the von Kármán spectrum [m] (2,500 ft).
    F_gz_altitude_m : SourcedValue or None
        Altitude constant of F_gz = 1 − Z_mo/this [m]; None when the basis has no
        flight profile alleviation factor.
    supplementary : tuple of IntensityBreakpoint
        Supplementary design envelope at V_C (Appendix G (d)(1)); empty if none.
    mission_rate_per_hour : SourcedValue or None
        Limit-load frequency of exceedance of mission analysis [1/h]
        (Appendix G (c)(3)); None when the basis has no mission analysis.
    """

    name: str
    citation: str
    breakpoints: tuple[IntensityBreakpoint, ...]
    factor_VB: SourcedValue
    factor_VD: SourcedValue
    scale_length_m: SourcedValue
    F_gz_altitude_m: SourcedValue | None = None
    supplementary: tuple[IntensityBreakpoint, ...] = field(default_factory=tuple)
    mission_rate_per_hour: SourcedValue | None = None

    @property
    def uses_flight_profile(self) -> bool:
        """True when U_σ is multiplied by the flight profile alleviation factor F_g."""
        return self.F_gz_altitude_m is not None


@dataclass(frozen=True)
class FlightProfile:
    """Data for the flight profile alleviation factor F_g, 14 CFR 25.341(a)(6).

    ``Z_mo_m`` with either ``F_g`` (its sea-level value) or ``R1`` and ``R2``.

    Attributes
    ----------
    R1 : float, optional
        MLW/MTOW [-], in (0, 1].
    R2 : float, optional
        MZFW/MTOW [-], in (0, 1].
    Z_mo_m : float, optional
        Maximum operating altitude [m].
    F_g : float, optional
        Sea-level F_g given directly [-], in (0, 1]; it increases linearly to 1.0 at
        Z_mo, so ``Z_mo_m`` is required with it too (25.341(a)(6)): a sea-level value
        applied at every altitude would be unconservative above sea level.
    """

    R1: float | None = None
    R2: float | None = None
    Z_mo_m: float | None = None
    F_g: float | None = None


@dataclass(frozen=True)
class DesignValues:
    """Continuous-turbulence design values (Ā·U_σ); arrays of them from arrays.

    Attributes
    ----------
    U_sigma_mps : float
        Design turbulence intensity U_σ [m/s TAS].
    delta_n : float
        Ā_n U_σ [g].
    n_limit_pos, n_limit_neg : float
        1 ± Δn [g].
    Y_vt_N : float or None
        Ā_yVT U_σ [N]; None when Ā_yVT is not given.
    """

    U_sigma_mps: float
    delta_n: float
    n_limit_pos: float
    n_limit_neg: float
    Y_vt_N: float | None


def _interpolate(breakpoints: tuple[IntensityBreakpoint, ...], altitude_m: float, name: str):
    """Piecewise-linear U_σ at ``altitude_m``; returns (value, breakpoints used)."""
    if not math.isfinite(altitude_m):
        raise ValueError(f"altitude_m must be finite, got {altitude_m!r}")
    first, last = breakpoints[0], breakpoints[-1]
    if altitude_m <= first.altitude_m:
        return first.U_sigma_mps, (first,)
    if outside_table(altitude_m, last.altitude_m):
        raise ValueError(
            f"altitude {altitude_m:.1f} m ({altitude_m / FT:.0f} ft) is above "
            f"{last.altitude_m / FT:.0f} ft, where {name} defines no U_sigma"
        )
    for lo, hi in itertools.pairwise(breakpoints):
        if altitude_m <= hi.altitude_m:
            fraction = (altitude_m - lo.altitude_m) / (hi.altitude_m - lo.altitude_m)
            return linear_between(lo.U_sigma_mps, hi.U_sigma_mps, fraction), (lo, hi)
    return last.U_sigma_mps, (last,)  # within the rounding tolerance above the top


def _interpolate_array(
    breakpoints: tuple[IntensityBreakpoint, ...], altitude_m: ArrayLike
) -> NDArray[np.float64]:
    """The law of :func:`_interpolate` at each altitude, NaN where it refuses: the first
    value at or below the first breakpoint, linear on (breakpoint j−1, breakpoint j], the
    last value within the tolerance above the top."""
    h = np.asarray(altitude_m, dtype=float)
    alt = np.array([bp.altitude_m for bp in breakpoints])
    U = np.array([bp.U_sigma_mps for bp in breakpoints])
    j = np.searchsorted(alt, h, side="left")  # first breakpoint at or above h
    lo = np.clip(j - 1, 0, len(alt) - 1)
    hi = np.clip(j, 0, len(alt) - 1)
    with np.errstate(divide="ignore", invalid="ignore"):
        fraction = (h - alt[lo]) / (alt[hi] - alt[lo])
        value = linear_between(U[lo], U[hi], fraction)
    value = np.where(j == 0, U[0], np.where(j == len(alt), U[-1], value))
    return np.where(outside_table(h, alt[-1]), np.nan, value)


def flight_profile_factor(
    profile: FlightProfile,
    altitude_m: FloatOrArray,
    F_gz_altitude_m: float = F_GZ_ALTITUDE_FT_DEFAULT * FT,
) -> FloatOrArray:
    """Flight profile alleviation factor F_g at an altitude [-], 14 CFR 25.341(a)(6).

    At sea level F_g = ½(F_gz + F_gm), F_gz = 1 − Z_mo/250,000 ft,
    F_gm = √(R2 tan(π R1/4)) (the formulas are an image in the copies read: [C]); F_g
    "must be increased linearly from the sea level value to a value of 1.0 at the
    maximum operating altitude" Z_mo ([V], 25.341(a)(6)) and is 1.0 above it. Z_mo is
    therefore always needed, also with a sea-level F_g given directly: used at every
    altitude it would be unconservative above sea level.

    Parameters
    ----------
    profile : FlightProfile
        Z_mo_m with R1 and R2, or with a sea-level F_g.
    altitude_m : float or array
        Altitude [m]; negative altitudes get the sea-level value.
    F_gz_altitude_m : float
        The 250,000 ft constant [m].

    Returns
    -------
    float or array
        F_g [-] in (0, 1], at each altitude.

    Raises
    ------
    ValueError
        Without Z_mo, without F_g or R1 and R2, or with values out of range.

    >>> round(flight_profile_factor(FlightProfile(F_g=0.8, Z_mo_m=10000.0), 5000.0), 12)
    0.9
    """
    Z_mo = profile.Z_mo_m
    if Z_mo is None:
        raise ValueError(
            "the flight profile alleviation factor needs Z_mo (maximum operating altitude): "
            "F_g rises linearly from its sea-level value to 1.0 at Z_mo (25.341(a)(6))"
        )
    if not (math.isfinite(Z_mo) and Z_mo > 0.0):
        raise ValueError(f"Z_mo_m must be finite and > 0, got {Z_mo!r}")
    if profile.F_g is not None:
        F_g0 = _check_fraction("F_g", profile.F_g)
    else:
        missing = [n for n in ("R1", "R2") if getattr(profile, n) is None]
        if missing:
            raise ValueError(
                "the flight profile alleviation factor needs a sea-level F_g, or R1 "
                f"(MLW/MTOW) and R2 (MZFW/MTOW); missing: {', '.join(missing)}"
            )
        F_g0 = sea_level_flight_profile_factor(profile.R1, profile.R2, Z_mo, F_gz_altitude_m)
    scalar = isinstance(altitude_m, float | int)  # the single run: no numpy overhead
    h = max(altitude_m, 0.0) if scalar else np.maximum(altitude_m, 0.0)
    F_g = F_g0 + (1.0 - F_g0) * h / Z_mo
    if scalar:
        return 1.0 if h >= Z_mo else F_g
    return np.where(h >= Z_mo, 1.0, F_g)


def sea_level_flight_profile_factor(
    R1: float, R2: float, Z_mo_m: float, F_gz_altitude_m: float = F_GZ_ALTITUDE_FT_DEFAULT * FT
) -> float:
    """Sea-level F_g = ½(F_gz + F_gm) [-], 14 CFR 25.341(a)(6) [C].

    Parameters
    ----------
    R1 : float
        MLW/MTOW [-].
    R2 : float
        MZFW/MTOW [-].
    Z_mo_m : float
        Maximum operating altitude [m].
    F_gz_altitude_m : float
        The 250,000 ft constant [m].

    Returns
    -------
    float
        F_g at sea level [-].

    >>> round(sea_level_flight_profile_factor(1.0, 1.0, 25000 * FT), 12)
    0.95
    """
    F_gz, F_gm = flight_profile_factor_parts(R1, R2, Z_mo_m, F_gz_altitude_m)
    return 0.5 * (F_gz + F_gm)


def flight_profile_factor_parts(
    R1: float, R2: float, Z_mo_m: float, F_gz_altitude_m: float = F_GZ_ALTITUDE_FT_DEFAULT * FT
) -> tuple[float, float]:
    """The two parts of the sea-level F_g, 14 CFR 25.341(a)(6) [C].

    F_gz = 1 − Z_mo/250,000 ft (the altitude part) and F_gm = √(R2 tan(π R1/4)) (the
    weight part), R1 = MLW/MTOW, R2 = MZFW/MTOW.

    Parameters
    ----------
    R1, R2 : float
        MLW/MTOW and MZFW/MTOW [-], in (0, 1].
    Z_mo_m : float
        Maximum operating altitude [m], below the 250,000 ft constant.
    F_gz_altitude_m : float
        The 250,000 ft constant [m].

    Returns
    -------
    (float, float)
        F_gz and F_gm [-].

    >>> F_gz, F_gm = flight_profile_factor_parts(1.0, 1.0, 25000 * FT)
    >>> round(F_gz, 12), round(F_gm, 12)
    (0.9, 1.0)
    """
    R1 = _check_fraction("R1", R1)
    R2 = _check_fraction("R2", R2)
    if not (math.isfinite(Z_mo_m) and 0.0 < Z_mo_m < F_gz_altitude_m):
        raise ValueError(f"Z_mo_m must be in (0, {F_gz_altitude_m:.0f}) m, got {Z_mo_m!r}")
    F_gz = 1.0 - Z_mo_m / F_gz_altitude_m
    F_gm = math.sqrt(R2 * math.tan(math.pi * R1 / 4.0))
    return F_gz, F_gm


def _check_fraction(name: str, value: float) -> float:
    """Return ``value`` if it lies in (0, 1], else raise ValueError."""
    if not (math.isfinite(value) and 0.0 < value <= 1.0):
        raise ValueError(f"{name} must be in (0, 1], got {value!r}")
    return float(value)


def turbulence_intensity(
    basis: ContinuousBasis,
    speed_point: str,
    altitude_m: float,
    flight_profile: FlightProfile | None = None,
    supplementary: bool = False,
) -> tuple[float, dict[str, Any]]:
    """Design turbulence intensity U_σ [m/s TAS] for a basis, speed point and altitude.

    FAR 25 Appendix G (b)(3) or 14 CFR 25.341(b) (Amdt. 25-141).

    Parameters
    ----------
    basis : ContinuousBasis
        From :func:`gustreport.regulations.load_continuous_basis`.
    speed_point : str
        ``"VB"``, ``"VC"`` or ``"VD"``.
    altitude_m : float
        Altitude [m]; negative altitudes get the sea-level value.
    flight_profile : FlightProfile, optional
        Required by bases with F_g (Amdt. 25-141); recorded as unused otherwise.
    supplementary : bool
        Use the supplementary design envelope (Appendix G (d)(1)) instead.

    Returns
    -------
    U_sigma : float
        U_σ [m/s TAS].
    details : dict
        ``U_sigma_table_mps`` (V_C or reference value from the table),
        ``speed_factor``, ``F_g`` (None if not used), ``envelope``
        (``"design"``/``"supplementary"``), ``sources`` (list of
        (source, status) pairs behind the number), ``breakpoints`` (the table's
        breakpoints used), ``notes`` (list of str).

    Raises
    ------
    ValueError
        Above the table's top altitude, without the flight profile the basis
        needs, or for a supplementary envelope the basis does not have.
    """
    key = normalise_speed_point(speed_point)
    notes: list[str] = []
    U_table, used = _interpolate(_table(basis, supplementary), altitude_m, basis.name)
    sources = [(bp.source, bp.status) for bp in used]
    factor, factor_source = _speed_factor(basis, key)
    if factor_source is not None:
        sources.append((factor_source.source, factor_source.status))
    F_g = _profile_factor(basis, flight_profile, altitude_m)
    if F_g is not None:
        sources.append((basis.F_gz_altitude_m.source, basis.F_gz_altitude_m.status))  # type: ignore[union-attr]
    elif flight_profile is not None:
        notes.append(f"flight profile given but not used: {basis.name} has no F_g")
    details: dict[str, Any] = {
        "U_sigma_table_mps": U_table,
        "speed_factor": factor,
        "F_g": F_g,
        "envelope": "supplementary" if supplementary else "design",
        "sources": sources,
        "breakpoints": used,
        "notes": notes,
    }
    return _intensity(U_table, factor, F_g), details


def turbulence_intensity_array(
    basis: ContinuousBasis,
    speed_point: str,
    altitude_m: ArrayLike,
    flight_profile: FlightProfile | None = None,
    supplementary: bool = False,
) -> NDArray[np.float64]:
    """U_σ [m/s TAS] at many altitudes [m] of one speed point: the laws of
    :func:`turbulence_intensity` (FAR 25 Appendix G (b)(3); 14 CFR 25.341(b), Amdt.
    25-141), NaN where that function refuses the altitude (above the table's top, or not
    finite).

    Raises
    ------
    ValueError
        As :func:`turbulence_intensity` for what does not depend on the altitude (a
        missing flight profile, a supplementary envelope the basis does not have).

    >>> from gustreport.regulations import load_continuous_basis
    >>> basis = load_continuous_basis("far25-appendix-g")
    >>> (turbulence_intensity_array(basis, "VC", [0.0, 16764.0, 30000.0]) / FT).round(6)
    array([85. , 57.5,  nan])
    """
    h = np.asarray(altitude_m, dtype=float)
    U_table = _interpolate_array(_table(basis, supplementary), h)
    factor, _ = _speed_factor(basis, normalise_speed_point(speed_point))
    return _intensity(U_table, factor, _profile_factor(basis, flight_profile, h))  # type: ignore[return-value]


def _table(basis: ContinuousBasis, supplementary: bool) -> tuple[IntensityBreakpoint, ...]:
    if not supplementary:
        return basis.breakpoints
    if not basis.supplementary:
        raise ValueError(f"basis {basis.name!r} has no supplementary design envelope")
    return basis.supplementary


def _speed_factor(basis: ContinuousBasis, key: str) -> tuple[float, SourcedValue | None]:
    """U_σ(speed point)/U_σ(V_C) and its source (None at V_C)."""
    if key == "VB":
        return basis.factor_VB.value, basis.factor_VB
    if key == "VD":
        return basis.factor_VD.value, basis.factor_VD
    return 1.0, None


def _profile_factor(
    basis: ContinuousBasis, profile: FlightProfile | None, altitude_m: FloatOrArray
) -> FloatOrArray | None:
    """F_g at the altitude(s) for a basis that uses it, None otherwise."""
    if not basis.uses_flight_profile:
        return None
    if profile is None:
        raise ValueError(
            f"basis {basis.name!r} needs a FlightProfile: Z_mo_m (maximum operating "
            "altitude) with a sea-level F_g, or with R1 (MLW/MTOW) and R2 (MZFW/MTOW)"
        )
    return flight_profile_factor(profile, altitude_m, basis.F_gz_altitude_m.value)  # type: ignore[union-attr]


def _intensity(U_table: FloatOrArray, factor: float, F_g: FloatOrArray | None) -> FloatOrArray:
    """U_σ = (table value) × (speed-point factor) × F_g."""
    return U_table * factor * (1.0 if F_g is None else F_g)


def design_values(
    U_sigma: FloatOrArray, A_bar_n: FloatOrArray, A_bar_yvt: FloatOrArray | None = None
) -> DesignValues:
    """Continuous design values Δn = Ā_n U_σ and Y_VT = Ā_yVT U_σ.

    Limit load = 1-g load ± U_σ Ā (FAR 25 Appendix G (b)(3); 25.341(b)).

    Parameters
    ----------
    U_sigma : float or array
        U_σ [m/s TAS].
    A_bar_n : float or array
        Ā of the normal load factor [g per (m/s)].
    A_bar_yvt : float or array, optional
        Ā of the vertical-tail side load [N per (m/s)].

    Returns
    -------
    DesignValues
        Of arrays, for arrays (one value per condition).

    >>> design_values(25.0, 0.08, 1200.0).delta_n
    2.0
    """
    require_non_negative("U_sigma", U_sigma)
    require_non_negative("A_bar_n", A_bar_n)
    delta_n = A_bar_n * U_sigma
    Y_vt = None
    if A_bar_yvt is not None:
        require_non_negative("A_bar_yvt", A_bar_yvt)
        Y_vt = A_bar_yvt * U_sigma
    return DesignValues(
        U_sigma_mps=U_sigma,
        delta_n=delta_n,
        n_limit_pos=1.0 + delta_n,
        n_limit_neg=1.0 - delta_n,
        Y_vt_N=Y_vt,
    )
