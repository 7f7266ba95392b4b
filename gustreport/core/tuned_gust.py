r"""Tuned discrete gust of 14 CFR 25.341(a): the 2-DOF response to single 1−cos gusts.

Pure numerics (numpy, scipy), SI units inside, units in the names. The airplane is the
paper's rigid airplane, one plane at a time: plunge and pitch under a vertical gust
(Eq. 5, output Δn) and flat yaw under a lateral gust (Eq. 13, output the vertical-tail
load Y_VT of Eq. 14). The same frequency responses and state-space models as
:mod:`gustreport.core.verification` are used; only the input differs (one tuned gust
instead of continuous turbulence).

The regulation (25.341(a), Amdt. 25-86 and 25-141; CS 25.341(a) the same)
--------------------------------------------------------------------------------
- (a)(2) gust shape :math:`U = \tfrac{U_{ds}}{2}\,[1 - \cos(\pi s/H)]` for
  :math:`0 \le s \le 2H`, s the distance penetrated into the gust, H the gust gradient
  (distance to the peak velocity);
- (a)(3) "a sufficient number" of H between 30 ft and 350 ft to find the critical response
  of each load quantity;
- (a)(4) :math:`U_{ds} = U_{ref}\,F_g\,(H/350\ \mathrm{ft})^{1/6}`, an **equivalent** airspeed;
- (a)(5) U_ref (EAS) against altitude at speeds between V_B and V_C; at V_D half of it;
- (a)(6) the flight profile alleviation factor F_g, which rises linearly from its sea-level
  value to 1 at Z_mo (computed by :func:`gustreport.core.design.flight_profile_factor`).

The tables are data (``gustreport/regulations/far25-341a.yaml``, each value tagged V/C/R);
:func:`gustreport.regulations.load_tuned_gust_basis` builds the :class:`TunedGustBasis`
defined here, so this module never imports YAML.

Conventions
-----------
**EAS and TAS.** U_ds is an equivalent airspeed. The equations of motion carry the true
density (Z_w = −qS C_Lα/(mU) with q = ½ρU², U true airspeed), so they are driven by the
true gust velocity :math:`w_{g} = U_{ds}\sqrt{\rho_0/\rho}` (ρ0 = 1.225 kg/m³).
With that conversion the sharp-edge limit of the dynamic response is
:math:`\Delta n = \rho U S C_{L\alpha} w_g/(2W) = \rho_0 U_e S C_{L\alpha} U_{ds}/(2W)`,
the Pratt form with K_g = 1, the same at every altitude for the same EAS.

**Distance and time.** s = U t (U true airspeed, frozen gust): the gust lasts
:math:`T_0 = 2H/U`; its peak is reached at t = H/U.

**Unsteady lift.** The paper defines only :math:`|\phi(k)|^2 = e^{-ak}` (Eq. 17),
k = ωc̄/(2U). As in :mod:`gustreport.core.verification` it is applied as a zero-phase
filter, :math:`|\phi| = e^{-ak/2} = e^{-a\bar c\,|\omega|/(4U)}`, to the gust. Its impulse
response is the Poisson kernel :math:`\tau/(\pi(\tau^2 + t^2))`, τ = a c̄/(4U): it is
non-causal, so the filtered gust (and the response) begins slightly before the airplane
reaches the gust. With a = 0 the gust acts unfiltered (quasi-steady lift).

**Both signs.** The system is linear: the response to the negative gust −w_g is −y(t).
For the positive gust this module reports max_t y and min_t y; the design magnitude is
max(|max_t y|, |min_t y|), which covers both signs, and n = 1 ± Δn_max.

Numerical methods
-----------------
1. **FFT** (default). The 1−cos pulse has the closed-form Fourier transform
   :math:`W(\omega) = w_g\,(H/U)\,e^{-i\omega H/U}\,\mathrm{sinc}(x)/(1 - x^2/\pi^2)`,
   x = ωH/U. At the lines of a periodic record (length T, step dt) the response spectrum is
   :math:`Y = W\,|\phi|\,H_y(\omega)`, H_y from
   :func:`~gustreport.core.verification.longitudinal_frequency_response` or
   :func:`~gustreport.core.verification.lateral_frequency_response` (the 2×2 solution of
   Eqs. 5 or 13); one batched inverse real FFT gives y(t) for every H at once. The only
   errors are the truncation at the Nyquist frequency (dt = shortest gust duration /
   ``samples_per_gust``) and the overlap of neighbouring periods (T covers the longest gust
   plus ln(1/``decay_tolerance``)/σ, σ the slowest decay rate of the modes the gust
   excites, and is long enough that the 1/t² tails of the filter kernel left by the other
   periods stay below 1e-5 of the gust). Peaks are refined by a parabola through the three
   samples around each extreme. With the defaults the peaks on the 30-350 ft grid change
   by 1e-7 to 5e-6 of the design peak against 4× finer steps and a doubled record (tests
   require 2e-5); an extreme right at a gust end with a = 0, where dw_g/dt has a kink, is
   the least accurate (7e-5 measured).
2. **Time integration** (independent check). The gust is sampled in time, filtered by
   :math:`e^{-a\bar c|\omega|/(4U)}` on its DFT (skipped when a = 0), and drives the state
   space of :func:`~gustreport.core.verification.longitudinal_state_space` or
   :func:`~gustreport.core.verification.lateral_state_space`, integrated with the
   first-order-hold discretisation of :func:`~gustreport.core.verification.simulate`
   over two periods (the first one brings the periodic record to its steady state).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import fft

from gustreport.core.constants import FT, RHO0
from gustreport.core.design import FlightProfile, flight_profile_factor
from gustreport.core.discrete import VALID_STATUSES, SourcedValue, normalise_speed_point
from gustreport.core.model import LateralDerivatives, LongitudinalDerivatives
from gustreport.core.verification import (
    StateSpace,
    lateral_frequency_response,
    lateral_state_space,
    longitudinal_frequency_response,
    longitudinal_state_space,
    simulate,
)

__all__ = [
    "DEFAULT_GRID_POINTS",
    "H_MAX_FT",
    "H_MIN_FT",
    "H_REFERENCE_FT",
    "ReferenceGustBreakpoint",
    "TunedGustBasis",
    "TunedGustDesignValues",
    "TunedGustHistory",
    "TunedGustIntensity",
    "TunedGustPlaneResponse",
    "TunedGustResult",
    "attenuation_filter",
    "design_gust_velocity",
    "gradient_grids",
    "gust_gradient_grid",
    "gust_spectrum",
    "lateral_gust_response",
    "longitudinal_gust_response",
    "one_minus_cosine_gust",
    "reference_gust_velocity",
    "reference_gust_velocity_array",
    "true_gust_velocity",
    "tuned_gradient",
    "tuned_gust_design_values",
    "tuned_gust_flight_profile_factor",
    "tuned_gust_intensity",
    "tuned_gust_response",
]

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

H_MIN_FT = 30.0
"""Shortest gust gradient distance of 25.341(a)(3) [ft]."""

H_MAX_FT = 350.0
"""Longest gust gradient distance of 25.341(a)(3) [ft]."""

H_REFERENCE_FT = 350.0
"""Reference gradient of U_ds = U_ref F_g (H/350 ft)^(1/6), 25.341(a)(4) [ft]."""

DEFAULT_GRID_POINTS = 40
"""Log-spaced points of the default H grid (before the tuned clusters are added)."""

_METHODS = ("fft", "time")


# --------------------------------------------------------------------------------------
# Regulation basis (built by gustreport.regulations.load_tuned_gust_basis)
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ReferenceGustBreakpoint:
    """One breakpoint of the piecewise-linear U_ref(altitude) law of 25.341(a)(5)(i).

    Attributes
    ----------
    altitude_m : float
        Altitude [m].
    U_ref_mps : float
        Reference gust velocity at that altitude [m/s EAS].
    source : str
        Paragraph cited.
    status : str
        ``"V"``, ``"C"`` or ``"R"`` (REGULATIONS.md).
    """

    altitude_m: float
    U_ref_mps: float
    source: str
    status: str

    def __post_init__(self) -> None:
        if self.status not in VALID_STATUSES:
            raise ValueError(f"status must be one of {VALID_STATUSES}, got {self.status!r}")
        if not (math.isfinite(self.altitude_m) and math.isfinite(self.U_ref_mps)):
            raise ValueError(f"breakpoint values must be finite ({self.source})")
        if self.U_ref_mps <= 0.0:
            raise ValueError(f"U_ref must be > 0, got {self.U_ref_mps!r} ({self.source})")


@dataclass(frozen=True)
class TunedGustBasis:
    """The tuned discrete gust criteria of 25.341(a) in SI.

    Attributes
    ----------
    name : str
        Basis name, ``"far25-341a"``.
    citation : str
        Edition and paragraphs to cite.
    breakpoints : tuple of ReferenceGustBreakpoint
        U_ref [m/s EAS] against altitude for speeds between V_B and V_C, ascending;
        linear in between; undefined outside the first and last altitude.
    factor_VB : SourcedValue
        U_ref(V_B)/U_ref(V_C) [-] (the same U_ref from V_B to V_C: 1).
    factor_VD : SourcedValue
        U_ref(V_D)/U_ref(V_C) [-] (0.5, 25.341(a)(5)(ii)).
    H_min_m, H_max_m : SourcedValue
        Range of the gust gradient distance H [m] (30 ft and 350 ft, 25.341(a)(3)).
    H_reference_m : SourcedValue
        Reference gradient of (H/H_ref)^(1/6) [m] (350 ft, 25.341(a)(4)).
    H_exponent : SourcedValue
        Exponent of (H/H_ref) [-] (1/6, 25.341(a)(4)).
    F_gz_altitude_m : SourcedValue
        Altitude constant of F_gz = 1 − Z_mo/this [m] (250,000 ft, 25.341(a)(6)).
    gust_shape : str
        The gust shape as text (25.341(a)(2)).
    gust_shape_source, gust_shape_status : str
        Its paragraph and V/C/R tag.
    superseded_breakpoints : tuple of ReferenceGustBreakpoint
        U_ref law of the superseded edition (Amdt. 25-86), for the record only.
    superseded_citation : str
        What the superseded law was and where it comes from.
    """

    name: str
    citation: str
    breakpoints: tuple[ReferenceGustBreakpoint, ...]
    factor_VB: SourcedValue
    factor_VD: SourcedValue
    H_min_m: SourcedValue
    H_max_m: SourcedValue
    H_reference_m: SourcedValue
    H_exponent: SourcedValue
    F_gz_altitude_m: SourcedValue
    gust_shape: str
    gust_shape_source: str
    gust_shape_status: str
    superseded_breakpoints: tuple[ReferenceGustBreakpoint, ...] = field(default_factory=tuple)
    superseded_citation: str = ""

    def __post_init__(self) -> None:
        altitudes = [bp.altitude_m for bp in self.breakpoints]
        if len(altitudes) < 2 or any(b <= a for a, b in itertools.pairwise(altitudes)):
            raise ValueError(f"{self.name}: needs >= 2 breakpoints with ascending altitude")
        if not 0.0 < self.H_min_m.value < self.H_max_m.value:
            raise ValueError(f"{self.name}: needs 0 < H_min < H_max")
        if self.gust_shape_status not in VALID_STATUSES:
            raise ValueError(f"{self.name}: gust shape status {self.gust_shape_status!r}")


def reference_gust_velocity(basis: TunedGustBasis, speed_point: str, altitude_m: float) -> float:
    """Reference gust velocity U_ref [m/s EAS], 25.341(a)(5).

    (a)(5)(i): between V_B and V_C the tabulated U_ref, linear in altitude between the
    breakpoints (56 ft/s at sea level, 44 ft/s at 15,000 ft, 20.86 ft/s at 60,000 ft,
    Amdt. 25-141); (a)(5)(ii): at V_D half of it.

    Parameters
    ----------
    basis : TunedGustBasis
        From :func:`gustreport.regulations.load_tuned_gust_basis`.
    speed_point : str
        ``"VB"``, ``"VC"`` or ``"VD"`` (``"V_C"``, ``"vc"`` accepted). Between V_C and V_D
        the text is silent; interpolating is the caller's decision.
    altitude_m : float
        Altitude [m], within the table (sea level to 60,000 ft).

    Returns
    -------
    float
        U_ref [m/s EAS].

    Raises
    ------
    ValueError
        Unknown speed point, or an altitude outside the table.
    """
    key = normalise_speed_point(speed_point)
    if not math.isfinite(altitude_m):
        raise ValueError(f"altitude_m must be finite, got {altitude_m!r}")
    U_ref = float(reference_gust_velocity_array(basis, key, altitude_m))
    if math.isnan(U_ref):
        first, last = basis.breakpoints[0], basis.breakpoints[-1]
        raise ValueError(
            f"altitude {altitude_m:.1f} m ({altitude_m / FT:.0f} ft) is outside the U_ref table "
            f"of {basis.name} ({first.altitude_m / FT:.0f} ft to {last.altitude_m / FT:.0f} ft)"
        )
    return U_ref


def reference_gust_velocity_array(
    basis: TunedGustBasis, speed_point: str, altitude_m: ArrayLike
) -> FloatArray:
    """U_ref [m/s EAS] of one speed point at many altitudes [m]: the law of
    :func:`reference_gust_velocity` (25.341(a)(5)), NaN where that function refuses
    (outside the table, or not finite).

    >>> from gustreport.regulations import load_tuned_gust_basis
    >>> basis = load_tuned_gust_basis("far25-341a")
    >>> U = reference_gust_velocity_array(basis, "VD", [0.0, 20000.0])
    >>> bool(U[0] == 0.5 * 56.0 * 0.3048 and np.isnan(U[1]))
    True
    """
    key = normalise_speed_point(speed_point)
    factor = {"VB": basis.factor_VB.value, "VC": 1.0, "VD": basis.factor_VD.value}[key]
    U_table, inside = _interpolate_reference(basis, np.asarray(altitude_m, dtype=float))
    return np.where(inside, U_table * factor, np.nan)


def _interpolate_reference(
    basis: TunedGustBasis, altitude_m: FloatArray
) -> tuple[FloatArray, NDArray[np.bool_]]:
    """(U_ref of the table, inside the table) at each altitude: linear between the
    breakpoints that bracket it (the lower segment at a breakpoint)."""
    bp = basis.breakpoints
    h_bp = np.array([b.altitude_m for b in bp])
    U_bp = np.array([b.U_ref_mps for b in bp])
    span = h_bp[-1] - h_bp[0]
    # a tolerance of 1e-9 of the span so that the end altitudes given in metres are accepted
    with np.errstate(invalid="ignore"):
        inside = (altitude_m >= h_bp[0] - 1e-9 * span) & (altitude_m <= h_bp[-1] + 1e-9 * span)
    h = np.clip(np.where(inside, altitude_m, h_bp[0]), h_bp[0], h_bp[-1])
    hi = np.clip(np.searchsorted(h_bp, h, side="left"), 1, h_bp.size - 1)
    lo = hi - 1
    fraction = (h - h_bp[lo]) / (h_bp[hi] - h_bp[lo])
    return U_bp[lo] + fraction * (U_bp[hi] - U_bp[lo]), inside


def tuned_gust_flight_profile_factor(
    basis: TunedGustBasis, profile: FlightProfile, altitude_m: float
) -> float:
    """Flight profile alleviation factor F_g at the case altitude [-], 25.341(a)(6).

    F_g at sea level is ½(F_gz + F_gm), F_gz = 1 − Z_mo/250,000 ft,
    F_gm = (R2 tan(π R1/4))^½, and rises linearly to 1 at Z_mo; this is
    :func:`gustreport.core.design.flight_profile_factor` with the basis' 250,000 ft
    constant. The tuned gust always needs Z_mo: a bare F_g without Z_mo is refused.

    Parameters
    ----------
    basis : TunedGustBasis
    profile : FlightProfile
        R1, R2 and Z_mo_m, or a sea-level F_g with Z_mo_m.
    altitude_m : float
        Altitude [m].

    Returns
    -------
    float
        F_g [-] in (0, 1].
    """
    if profile.Z_mo_m is None:
        raise ValueError(
            "the tuned gust of 25.341(a)(6) needs Z_mo (maximum operating altitude): F_g "
            "rises linearly from its sea-level value to 1.0 at Z_mo"
        )
    return flight_profile_factor(profile, altitude_m, basis.F_gz_altitude_m.value)


def design_gust_velocity(
    U_ref_mps: ArrayLike,
    F_g: ArrayLike,
    H_m: ArrayLike,
    H_reference_m: float = H_REFERENCE_FT * FT,
    exponent: float = 1.0 / 6.0,
) -> FloatArray:
    """Design gust velocity U_ds = U_ref F_g (H/350 ft)^(1/6) [m/s EAS], 25.341(a)(4).

    Parameters
    ----------
    U_ref_mps : float or array_like
        Reference gust velocity [m/s EAS] (:func:`reference_gust_velocity`).
    F_g : float or array_like
        Flight profile alleviation factor [-].
    H_m : array_like
        Gust gradient distance(s) [m], > 0 (broadcast with U_ref and F_g: one row per
        condition).
    H_reference_m, exponent : float
        350 ft [m] and 1/6.

    Returns
    -------
    numpy.ndarray
        U_ds [m/s EAS], the shape of ``H_m``.

    >>> bool(abs(design_gust_velocity(17.0688, 1.0, 106.68) - 17.0688) < 1e-12)
    True
    """
    H = np.asarray(H_m, dtype=float)
    if not (np.all(np.isfinite(H)) and np.all(H > 0)):
        raise ValueError("H_m must be finite and > 0")
    for name, value in (("U_ref_mps", U_ref_mps), ("F_g", F_g)):
        if not np.all(np.isfinite(value) & (np.asarray(value) > 0)):
            raise ValueError(f"{name} must be finite and > 0, got {value!r}")
    return U_ref_mps * F_g * (H / H_reference_m) ** exponent


@dataclass(frozen=True)
class TunedGustIntensity:
    """U_ref, F_g and U_ds of one condition, with the sources behind them.

    Attributes
    ----------
    speed_point : str
        ``"VB"``, ``"VC"`` or ``"VD"``.
    altitude_m : float
        Altitude [m].
    U_ref_mps : float
        Reference gust velocity [m/s EAS] (with the V_D factor applied).
    F_g : float
        Flight profile alleviation factor at the altitude [-].
    H_m : numpy.ndarray
        Gust gradient distances [m].
    U_ds_mps : numpy.ndarray
        Design gust velocities at ``H_m`` [m/s EAS].
    H_reference_m, H_exponent : float
        Constants of (H/H_ref)^exponent [m], [-].
    sources : tuple of (str, str)
        (paragraph, status) pairs behind the numbers.
    """

    speed_point: str
    altitude_m: float
    U_ref_mps: float
    F_g: float
    H_m: FloatArray
    U_ds_mps: FloatArray
    H_reference_m: float
    H_exponent: float
    sources: tuple[tuple[str, str], ...]


def tuned_gust_intensity(
    basis: TunedGustBasis,
    speed_point: str,
    altitude_m: float,
    profile: FlightProfile,
    H_m: ArrayLike | None = None,
) -> TunedGustIntensity:
    """U_ref, F_g and U_ds(H) of a condition, 25.341(a)(4)-(6).

    Parameters
    ----------
    basis : TunedGustBasis
    speed_point : str
        ``"VB"``, ``"VC"`` or ``"VD"``.
    altitude_m : float
        Altitude [m].
    profile : FlightProfile
        Must carry Z_mo_m (see :func:`tuned_gust_flight_profile_factor`).
    H_m : array_like, optional
        Gust gradients [m] within the basis range; default
        :func:`gust_gradient_grid` over it.

    Returns
    -------
    TunedGustIntensity
    """
    key = normalise_speed_point(speed_point)
    U_ref = reference_gust_velocity(basis, key, altitude_m)
    F_g = tuned_gust_flight_profile_factor(basis, profile, altitude_m)
    lo, hi = basis.H_min_m.value, basis.H_max_m.value
    H = gust_gradient_grid(lo, hi) if H_m is None else np.asarray(H_m, dtype=float)
    if H.ndim != 1 or H.size == 0:
        raise ValueError("H_m must be a non-empty one-dimensional array")
    if H.min() < lo * (1 - 1e-9) or H.max() > hi * (1 + 1e-9):
        raise ValueError(
            f"H_m must lie within {lo / FT:.0f} ft to {hi / FT:.0f} ft (25.341(a)(3)), "
            f"got {H.min():.3f} m to {H.max():.3f} m"
        )
    sources = _table_sources(basis, altitude_m)
    if key == "VD":
        sources.append((basis.factor_VD.source, basis.factor_VD.status))
    elif key == "VB":
        sources.append((basis.factor_VB.source, basis.factor_VB.status))
    sources += [
        (basis.F_gz_altitude_m.source, basis.F_gz_altitude_m.status),
        (basis.H_reference_m.source, basis.H_reference_m.status),
        (basis.H_exponent.source, basis.H_exponent.status),
    ]
    return TunedGustIntensity(
        speed_point=key,
        altitude_m=float(altitude_m),
        U_ref_mps=U_ref,
        F_g=F_g,
        H_m=_frozen(H),
        U_ds_mps=_frozen(
            design_gust_velocity(U_ref, F_g, H, basis.H_reference_m.value, basis.H_exponent.value)
        ),
        H_reference_m=basis.H_reference_m.value,
        H_exponent=basis.H_exponent.value,
        sources=tuple(sources),
    )


def _table_sources(basis: TunedGustBasis, altitude_m: float) -> list[tuple[str, str]]:
    """(source, status) of the breakpoints that bracket ``altitude_m``."""
    for lo, hi in itertools.pairwise(basis.breakpoints):
        if altitude_m <= hi.altitude_m:
            return [(lo.source, lo.status), (hi.source, hi.status)]
    last = basis.breakpoints[-1]
    return [(last.source, last.status)]


# --------------------------------------------------------------------------------------
# Gust gradient grid
# --------------------------------------------------------------------------------------


def tuned_gradient(U_mps: float, omega_rad_s: float) -> float:
    """Gust gradient that "tunes" a mode of natural frequency ω: H = πU/ω [m].

    Half the gust (t = H/U, from zero to peak) then lasts half the natural period
    π/ω: the 1−cos pulse then feeds the mode most. A heuristic for placing grid points,
    not a regulatory quantity.

    >>> round(tuned_gradient(100.0, math.pi), 12)
    100.0
    """
    if not (U_mps > 0 and omega_rad_s > 0):
        raise ValueError("U_mps and omega_rad_s must be > 0")
    return math.pi * U_mps / omega_rad_s


def gust_gradient_grid(
    H_min_m: float = H_MIN_FT * FT,
    H_max_m: float = H_MAX_FT * FT,
    points: int = DEFAULT_GRID_POINTS,
    tuned_H_m: Sequence[float] = (),
    cluster_points: int = 9,
    cluster_width: float = 0.15,
) -> FloatArray:
    """Gust gradient distances for the search of 25.341(a)(3) [m].

    ``points`` log-spaced values from H_min to H_max (the response changes with H about
    uniformly in ln H: log spacing puts more points at the short gusts, whose duration
    changes fastest relative to the modal periods), plus, for each "tuned" gradient
    (:func:`tuned_gradient` of the short-period and flat-yaw modes) inside the range, a
    cluster of ``cluster_points`` log-spaced values within ±``cluster_width`` (relative)
    of it, where the peak response usually lies. The maximum over the grid is refined
    further by :func:`tuned_gust_response`.

    Parameters
    ----------
    H_min_m, H_max_m : float
        Range [m]; default 30 ft to 350 ft.
    points : int
        Log-spaced base points, ≥ 2 (default 40).
    tuned_H_m : sequence of float
        Tuned gradients [m]; those outside the range only add nothing.
    cluster_points : int
        Points per cluster.
    cluster_width : float
        Half width of a cluster, relative to its centre.

    Returns
    -------
    numpy.ndarray
        Sorted, unique H [m], both ends included.

    >>> g = gust_gradient_grid()
    >>> bool(g.size == 40 and abs(g[0] - 9.144) < 1e-12 and abs(g[-1] - 106.68) < 1e-12)
    True
    """
    tuned = np.array([list(tuned_H_m)], dtype=float).reshape(1, -1)
    H = gradient_grids(H_min_m, H_max_m, tuned, points, cluster_points, cluster_width)[0]
    return H[np.isfinite(H)]


def gradient_grids(
    H_min_m: float,
    H_max_m: float,
    tuned_H_m: ArrayLike,
    points: int = DEFAULT_GRID_POINTS,
    cluster_points: int = 9,
    cluster_width: float = 0.15,
) -> FloatArray:
    """The grids of :func:`gust_gradient_grid` for many conditions at once [m].

    ``tuned_H_m`` has one row per condition (NaN: no tuned gradient); the result has one
    row per condition: its grid ascending, then NaN to the common width.

    >>> g = gradient_grids(9.144, 106.68, [[np.nan], [50.0]])
    >>> [int(np.isfinite(row).sum()) for row in g]
    [40, 49]
    """
    if not (math.isfinite(H_min_m) and math.isfinite(H_max_m) and 0 < H_min_m < H_max_m):
        raise ValueError("need 0 < H_min_m < H_max_m")
    if points < 2:
        raise ValueError("points must be >= 2")
    tuned = np.asarray(tuned_H_m, dtype=float)
    k = tuned.shape[0]
    parts = [np.broadcast_to(np.geomspace(H_min_m, H_max_m, points), (k, points))]
    for Ht in tuned.T:  # one column of tuned gradients at a time, every condition
        lo, hi = Ht * (1 - cluster_width), Ht * (1 + cluster_width)
        lo, hi = np.maximum(lo, H_min_m), np.minimum(hi, H_max_m)
        cluster = np.full((k, cluster_points), np.nan)
        inside = lo < hi  # False for NaN
        if inside.any():
            cluster[inside] = np.geomspace(lo[inside], hi[inside], cluster_points, axis=1)
        parts.append(cluster)
    H = np.sort(np.concatenate(parts, axis=1), axis=1)  # NaN last
    repeated = np.zeros(H.shape, dtype=bool)
    repeated[:, 1:] = H[:, 1:] == H[:, :-1]  # np.unique of each row
    H = np.sort(np.where(repeated, np.nan, H), axis=1)
    count = np.isfinite(H).sum(axis=1)
    H = H[:, : count.max()]
    rows = np.arange(k)
    H[:, 0], H[rows, count - 1] = H_min_m, H_max_m  # exact ends
    return H


# --------------------------------------------------------------------------------------
# Gust and attenuation
# --------------------------------------------------------------------------------------


def true_gust_velocity(U_eas_mps: ArrayLike, rho: ArrayLike) -> FloatArray:
    """True gust velocity from an equivalent one, U_ds·(ρ0/ρ)^½ [m/s TAS] (ρ a float, or
    an array broadcast with U_ds).

    >>> float(true_gust_velocity(10.0, 1.225 / 4))
    20.0
    """
    rho = np.asarray(rho, dtype=float)
    if not np.all(np.isfinite(rho) & (rho > 0)):
        raise ValueError(f"rho must be finite and > 0, got {rho!r}")
    return np.asarray(U_eas_mps, dtype=float) * np.sqrt(RHO0 / rho)


def one_minus_cosine_gust(x_m: ArrayLike, H_m: float, U_ds: float) -> FloatArray:
    """Gust velocity U_ds/2 (1 − cos(πx/H)) for 0 ≤ x ≤ 2H, zero elsewhere, 25.341(a)(2).

    Parameters
    ----------
    x_m : array_like
        Distance penetrated into the gust [m] (x = U t, U true airspeed).
    H_m : float
        Gust gradient [m].
    U_ds : float
        Amplitude (unit of the result).

    >>> one_minus_cosine_gust([-1.0, 0.0, 50.0, 100.0, 201.0], 50.0, 2.0).tolist()
    [0.0, 0.0, 2.0, 0.0, 0.0]
    """
    x = np.asarray(x_m, dtype=float)
    inside = (x >= 0) & (x <= 2 * H_m)
    return np.where(inside, 0.5 * U_ds * (1 - np.cos(np.pi * x / H_m)), 0.0)


def gust_spectrum(
    omega: ArrayLike,
    H_m: ArrayLike,
    U_mps: float,
    amplitude: ArrayLike,
    delay_s: float = 0.0,
) -> ComplexArray:
    r"""Fourier transform of the 1−cos gust in time, :math:`\int w_g(t)e^{-i\omega t}dt`.

    .. math::

        W(\omega) = A\,\frac{H}{U}\,e^{-ix}\,\frac{\sin x / x}{1 - x^2/\pi^2},
        \qquad x = \omega H/U,

    for :math:`w_g(t) = \tfrac{A}{2}(1-\cos(\pi U t/H))`, 0 ≤ t ≤ 2H/U (removable
    singularities: W = A H/U at x = 0, the limit ½ of the fraction at x = ±π); a gust
    that starts at ``delay_s`` instead of 0 multiplies W by :math:`e^{-i\omega\,delay}`.
    Broadcasts over ``omega``, ``H_m`` and ``amplitude``.

    Parameters
    ----------
    omega : array_like
        Circular frequency [rad/s].
    H_m : array_like
        Gust gradient [m].
    U_mps : float
        True airspeed [m/s].
    amplitude : array_like
        A, the peak gust velocity [m/s].
    delay_s : float
        Time at which the airplane enters the gust [s].

    Returns
    -------
    numpy.ndarray
        Complex W [m/s · s].

    >>> bool(abs(gust_spectrum(0.0, 50.0, 100.0, 2.0) - 1.0) < 1e-15)
    True
    >>> bool(abs(gust_spectrum(math.pi * 2.0, 50.0, 100.0, 2.0) - (-0.5)) < 1e-15)
    True
    """
    w = np.asarray(omega, dtype=float)
    H = np.asarray(H_m, dtype=float)
    A = np.asarray(amplitude, dtype=float)
    x = np.array(w * H / U_mps, dtype=float, ndmin=1)
    den = x * (1.0 - (x / np.pi) ** 2)  # x (1 - x²/π²): zero at x = 0 and x = ±π
    small = np.abs(den) < 1e-9 * np.maximum(1.0, np.abs(x))
    ratio = np.sin(x)
    np.divide(ratio, den, out=ratio, where=~small)
    ratio[small] = np.where(np.abs(x[small]) < 1.0, 1.0, 0.5)
    shape = np.broadcast_shapes(w.shape, H.shape)
    out = (A * (H / U_mps)) * ratio.reshape(shape) * np.exp(-1j * (x.reshape(shape) + w * delay_s))
    return out


def attenuation_filter(omega: ArrayLike, a: float, c: float, U_mps: ArrayLike) -> FloatArray:
    r"""Zero-phase unsteady-lift filter :math:`|\phi| = e^{-ak/2}`, k = ωc̄/(2U) (Eq. 17).

    :math:`|\phi|^2 = e^{-ak}` is the paper's attenuation; the phase is not defined there,
    so it is taken as zero (as :func:`gustreport.core.verification.synthesize_gust` does).

    >>> float(attenuation_filter(100.0, 0.8, 2.0, 200.0)) == math.exp(-0.2)
    True
    """
    if not (a >= 0 and c > 0 and np.all(np.asarray(U_mps) > 0)):
        raise ValueError("need a >= 0, c > 0 and U > 0")
    return np.exp(-a * c * np.abs(np.asarray(omega, dtype=float)) / (4.0 * U_mps))


# --------------------------------------------------------------------------------------
# Response of one plane to single gusts
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class TunedGustHistory:
    """Response history to one gust, for charts.

    Attributes
    ----------
    H_m : float
        Gust gradient [m].
    U_ds_mps : float
        Design gust velocity [m/s EAS].
    t_s : numpy.ndarray
        Time from the airplane's entry into the gust [s] (negative: the precursor of the
        zero-phase unsteady-lift filter): the record's samples from −min(T0/4, lead)
        to T0 + 8/σ, both ends included (T0 = 2H/U the gust's duration, lead the
        record's start before the gust, σ the slowest decay rate: the response has
        decayed to e⁻⁸; T0 + T0 for a pure gain), every k-th sample so that at most 4001
        are kept (k as small as that allows).
    gust_mps : numpy.ndarray
        Filtered gust φ∗w_g driving the equations [m/s TAS].
    response : numpy.ndarray
        Δn [g] or Y_VT [N] for the positive gust (the negative gust gives −response).
    """

    H_m: float
    U_ds_mps: float
    t_s: FloatArray
    gust_mps: FloatArray
    response: FloatArray


@dataclass(frozen=True)
class TunedGustPlaneResponse:
    """Peak responses of one plane over a set of gust gradients.

    All arrays are read-only and indexed like ``H_m`` (ascending).

    Attributes
    ----------
    plane : str
        ``"longitudinal"`` (vertical gust, Eq. 5) or ``"lateral"`` (lateral gust, Eq. 13).
    quantity, unit : str
        ``"delta_n"``, ``"g"`` or ``"Y_vt"``, ``"N"``.
    method : str
        ``"fft"`` or ``"time"``.
    H_m : numpy.ndarray
        Gust gradients [m].
    U_ds_mps : numpy.ndarray
        Design gust velocities [m/s EAS].
    gust_tas_mps : numpy.ndarray
        Peak true gust velocities U_ds (ρ0/ρ)^½ [m/s TAS].
    peak_max, peak_min : numpy.ndarray
        max_t y(t) and min_t y(t) for the positive gust (the negative gust gives
        −peak_min and −peak_max).
    time_max_s, time_min_s : numpy.ndarray
        Times of those extremes from the entry into the gust [s].
    peak_abs : numpy.ndarray
        max(|peak_max|, |peak_min|): the design magnitude per H, both signs.
    critical_index : int
        Index of the largest ``peak_abs``.
    critical_H_m : float
        The critical gust gradient [m].
    design_value : float
        ``peak_abs`` at the critical H (Δn_max [g] or Y_VT,max [N]).
    time_step_s, record_s : float
        Time step and record length of the periodic record [s].
    histories : tuple of TunedGustHistory
        Histories at the gradients asked for.
    """

    plane: str
    quantity: str
    unit: str
    method: str
    H_m: FloatArray
    U_ds_mps: FloatArray
    gust_tas_mps: FloatArray
    peak_max: FloatArray
    peak_min: FloatArray
    time_max_s: FloatArray
    time_min_s: FloatArray
    peak_abs: FloatArray
    critical_index: int
    critical_H_m: float
    design_value: float
    time_step_s: float
    record_s: float
    histories: tuple[TunedGustHistory, ...] = ()


def longitudinal_gust_response(
    d: LongitudinalDerivatives,
    U: float,
    rho: float,
    c: float,
    a: float,
    H_m: ArrayLike,
    U_ds_mps: ArrayLike,
    *,
    Z_w_gust: float | None = None,
    M_w_gust: float | None = None,
    method: str = "fft",
    history_H_m: Sequence[float] = (),
    history_U_ds_mps: ArrayLike | None = None,
    samples_per_gust: int = 128,
    decay_tolerance: float = 1e-7,
    min_record_s: float = 0.0,
) -> TunedGustPlaneResponse:
    """Δn [g] of the plunge-pitch airplane (Eq. 5) to single vertical 1−cos gusts.

    Parameters
    ----------
    d : LongitudinalDerivatives
        Z_w [1/s], M_w [1/(m s)], M_ẇ [1/m], M_q [1/s] at this condition.
    U : float
        True airspeed [m/s].
    rho : float
        Air density at altitude [kg/m³] (EAS → TAS of the gust).
    c : float
        Wing mean chord c̄ [m] (reduced frequency k = ωc̄/2U).
    a : float
        Attenuation factor of Eq. 17 [-] (0: no unsteady lift).
    H_m : array_like
        Gust gradients [m], > 0.
    U_ds_mps : array_like
        Design gust velocity for each H [m/s EAS] (:func:`design_gust_velocity`).
    Z_w_gust, M_w_gust : float, optional
        Gust derivatives Z_w' [1/s], M_w' [1/(m s)]; default Z_w, M_w (Eq. 9).
    method : str
        ``"fft"`` (default) or ``"time"`` (state-space integration, the check).
    history_H_m : sequence of float
        Gradients [m] whose histories are returned (computed in the same batch).
    history_U_ds_mps : array_like, optional
        Their U_ds [m/s EAS]; default interpolated on the grid linearly in ln U_ds
        against ln H (exact for the (H/350 ft)^(1/6) law, inside the grid only).
    samples_per_gust : int
        Samples over the shortest gust duration 2H/U (sets the time step).
    decay_tolerance : float
        Relative amplitude to which the slowest excited mode decays within the record.
    min_record_s : float
        Lower bound of the record length [s] (for convergence studies).

    Returns
    -------
    TunedGustPlaneResponse
    """
    model = _longitudinal_model(d, U, rho, c, a, Z_w_gust, M_w_gust)
    settings = _Settings(samples_per_gust, decay_tolerance, min_record_s)
    return _plane_response(model, H_m, U_ds_mps, method, history_H_m, history_U_ds_mps, settings)


def lateral_gust_response(
    d: LateralDerivatives,
    U: float,
    rho: float,
    c: float,
    a: float,
    q: float,
    S: float,
    b: float,
    CY_beta_vt: float,
    CY_r_vt: float,
    H_m: ArrayLike,
    U_ds_mps: ArrayLike,
    *,
    Y_v_gust: float | None = None,
    N_v_gust: float | None = None,
    method: str = "fft",
    history_H_m: Sequence[float] = (),
    history_U_ds_mps: ArrayLike | None = None,
    samples_per_gust: int = 128,
    decay_tolerance: float = 1e-7,
    min_record_s: float = 0.0,
) -> TunedGustPlaneResponse:
    """Y_VT [N] of the flat-yaw airplane (Eqs. 13, 14) to single lateral 1−cos gusts.

    The lateral gust has the same U_ds as the vertical one (25.341(a) applies the same
    criteria to vertical and lateral gusts).

    Parameters
    ----------
    d : LateralDerivatives
        Y_v [1/s], N_v [1/(m s)], N_r [1/s].
    U, rho, c, a : float
        True airspeed [m/s], density [kg/m³], wing chord c̄ [m] (the paper's reduced
        frequency uses the wing chord in both planes), lateral attenuation factor [-].
    q, S, b : float
        Dynamic pressure [Pa], wing area [m²], span [m].
    CY_beta_vt, CY_r_vt : float
        (C_yβ)_VT [1/rad] and (C_yr)_VT [per rb/2U].
    H_m, U_ds_mps : array_like
        Gust gradients [m] and design gust velocities [m/s EAS].
    Y_v_gust, N_v_gust : float, optional
        Gust derivatives Y_v' [1/s], N_v' [1/(m s)]; default Y_v, N_v.
    method, history_H_m, history_U_ds_mps, samples_per_gust, decay_tolerance, min_record_s
        As :func:`longitudinal_gust_response`.

    Returns
    -------
    TunedGustPlaneResponse
    """
    model = _lateral_model(d, U, rho, c, a, q, S, b, CY_beta_vt, CY_r_vt, Y_v_gust, N_v_gust)
    settings = _Settings(samples_per_gust, decay_tolerance, min_record_s)
    return _plane_response(model, H_m, U_ds_mps, method, history_H_m, history_U_ds_mps, settings)


def _plane_response(
    model: _PlaneModel,
    H_m: ArrayLike,
    U_ds_mps: ArrayLike,
    method: str,
    history_H_m: Sequence[float],
    history_U_ds_mps: ArrayLike | None,
    settings: _Settings,
) -> TunedGustPlaneResponse:
    """One plane at one condition (``model`` of size 1): input checks, the solve (the
    engine :func:`_peaks`, or the time integration), peaks and histories."""
    if method not in _METHODS:
        raise ValueError(f"method must be one of {_METHODS}, got {method!r}")
    H = np.asarray(H_m, dtype=float).ravel()
    Uds = np.broadcast_to(np.asarray(U_ds_mps, dtype=float), H.shape).copy()
    if H.size == 0 or not (np.all(np.isfinite(H)) and np.all(H > 0)):
        raise ValueError("H_m must be non-empty, finite and > 0")
    if not (np.all(np.isfinite(Uds)) and np.all(Uds > 0)):
        raise ValueError("U_ds_mps must be finite and > 0")
    order = np.argsort(H, kind="stable")
    H, Uds = H[order], Uds[order]
    hist_H = np.asarray(list(history_H_m), dtype=float)
    if hist_H.size and not (np.all(np.isfinite(hist_H)) and np.all(hist_H > 0)):
        raise ValueError("history_H_m must be finite and > 0")
    if history_U_ds_mps is not None:
        hist_Uds = np.broadcast_to(np.asarray(history_U_ds_mps, dtype=float), hist_H.shape)
    elif hist_H.size:
        # linear in ln U_ds against ln H: exact for U_ds ∝ H^(1/6) within the grid
        if hist_H.min() < H[0] or hist_H.max() > H[-1]:
            raise ValueError("history_H_m outside the grid needs history_U_ds_mps")
        hist_Uds = np.exp(np.interp(np.log(hist_H), np.log(H), np.log(Uds)))
    else:
        hist_Uds = hist_H
    _require_decay(model)
    all_H = np.concatenate([H, hist_H])[None, :]
    all_U = np.concatenate([Uds, hist_Uds])[None, :]
    _require_record(model, all_H, settings)
    keep = np.zeros(all_H.shape, dtype=bool)
    keep[0, H.size :] = True
    with np.errstate(over="ignore", invalid="ignore"):  # a response not finite: refused next
        if method == "fft":
            peaks, records = _peaks(model, all_H, all_U, settings, keep)
        else:
            peaks, records = _peaks_by_integration(model, all_H, all_U, settings, keep)
    dt, lead, sigma = float(records.dt[0]), float(records.lead[0]), float(model.sigma[0])
    U = float(model.U[0])
    first = slice(0, H.size)
    peak_abs = peaks.peak_abs[0, first]
    if not np.all(np.isfinite(peak_abs)):
        raise ValueError(_too_large(model.plane, "response"))
    i = int(np.argmax(peak_abs))
    histories = tuple(
        _history(Hh, Ud, *records.kept[(0, H.size + j)], dt, lead, U, sigma)
        for j, (Hh, Ud) in enumerate(zip(hist_H, hist_Uds, strict=True))
    )
    return TunedGustPlaneResponse(
        plane=model.plane,
        quantity=model.quantity,
        unit=model.unit,
        method=method,
        H_m=_frozen(H),
        U_ds_mps=_frozen(Uds),
        gust_tas_mps=_frozen(peaks.w[0, first]),
        peak_max=_frozen(peaks.peak_max[0, first]),
        peak_min=_frozen(peaks.peak_min[0, first]),
        time_max_s=_frozen(peaks.time_max[0, first]),
        time_min_s=_frozen(peaks.time_min[0, first]),
        peak_abs=_frozen(peak_abs),
        critical_index=i,
        critical_H_m=float(H[i]),
        design_value=float(peak_abs[i]),
        time_step_s=dt,
        record_s=float(records.n[0] * dt),
        histories=histories,
    )


def _history(
    H: float,
    U_ds: float,
    y: FloatArray,
    u: FloatArray,
    dt: float,
    lead: float,
    U: float,
    sigma: float,
    max_points: int = 4001,
) -> TunedGustHistory:
    """Cut the periodic record to the gust and the decay that follows it."""
    T0 = 2 * H / U
    tail = 8.0 / sigma if math.isfinite(sigma) else T0
    t = np.arange(y.size) * dt - lead
    keep = (t >= -min(0.25 * T0, lead)) & (t <= T0 + tail)
    idx = np.flatnonzero(keep)
    step = max(1, math.ceil(idx.size / max_points))
    idx = idx[::step]
    return TunedGustHistory(
        H_m=float(H),
        U_ds_mps=float(U_ds),
        t_s=_frozen(t[idx]),
        gust_mps=_frozen(u[idx]),
        response=_frozen(y[idx]),
    )


def _frozen(x: ArrayLike) -> FloatArray:
    arr = np.array(x, dtype=float)
    arr.setflags(write=False)
    return arr


# --------------------------------------------------------------------------------------
# The engine: one plane at many conditions (a single case is one condition)
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Settings:
    """Numerical settings of the record (see :func:`longitudinal_gust_response`)."""

    samples_per_gust: int = 128
    decay_tolerance: float = 1e-7
    min_record_s: float = 0.0

    def __post_init__(self) -> None:
        if self.samples_per_gust < 16:
            raise ValueError("samples_per_gust must be >= 16")
        if not 0 < self.decay_tolerance < 1:
            raise ValueError("decay_tolerance must be in (0, 1)")


@dataclass(frozen=True)
class _PlaneModel:
    """One plane of the rigid airplane at k conditions; every array has shape (k,).

    ``params`` are the inputs of the plane's frequency response (the 2×2 solution of
    :mod:`gustreport.core.verification`), ``system`` its state space as stacks of
    matrices; ``sigma`` the slowest decay rate of the poles the gust excites and the
    output sees (≤ 0: a mode that does not decay, whose pole is ``slowest_pole``),
    ``fastest`` the largest pole magnitude, ``tuned_H_m`` the tuned gradients πU/|p| of
    the oscillatory poles (k, 2), NaN where there is none.
    """

    plane: str
    quantity: str
    unit: str
    U: FloatArray
    rho: FloatArray
    c: float
    a: float
    params: dict[str, FloatArray | None]
    system: StateSpace
    sigma: FloatArray
    slowest_pole: ComplexArray
    fastest: FloatArray
    tuned_H_m: FloatArray

    @property
    def size(self) -> int:
        return int(self.U.size)

    def take(self, idx: NDArray[np.intp]) -> _PlaneModel:
        """The model at the conditions ``idx``."""
        s = self.system
        return _PlaneModel(
            self.plane, self.quantity, self.unit, self.U[idx], self.rho[idx], self.c, self.a,
            {k: None if v is None else v[idx] for k, v in self.params.items()},
            StateSpace(s.A[idx], s.B[idx], s.C[idx], s.D[idx]),
            self.sigma[idx], self.slowest_pole[idx], self.fastest[idx], self.tuned_H_m[idx],
        )  # fmt: skip

    def frequency_response(self, omega: FloatArray, idx: NDArray[np.intp]) -> ComplexArray:
        """Response per unit gust, quasi-steady (φ = 1), at ``omega`` (j, lines) of the
        conditions ``idx`` (j,): Δn [g per m/s] or Y_VT [N per m/s]."""
        p = {k: None if v is None else v[idx, None] for k, v in self.params.items()}
        U = self.U[idx, None]
        if self.plane == "longitudinal":
            d = LongitudinalDerivatives(p["Z_w"], p["M_w"], p["M_wdot"], p["M_q"])  # type: ignore[arg-type]
            return longitudinal_frequency_response(
                omega,
                d,
                U,
                Z_w_gust=p["Z_w_gust"],
                M_w_gust=p["M_w_gust"],  # type: ignore[arg-type]
            )["delta_n"]
        d_lat = LateralDerivatives(p["Y_v"], p["N_v"], p["N_r"])  # type: ignore[arg-type]
        return lateral_frequency_response(
            omega, d_lat, U, p["q"], p["S"], p["b"], p["CY_beta_vt"], p["CY_r_vt"],  # type: ignore[arg-type]
            Y_v_gust=p["Y_v_gust"], N_v_gust=p["N_v_gust"],  # type: ignore[arg-type]
        )["Y_vt"]  # fmt: skip


def _conditions(size: int = 1, **values: ArrayLike | None) -> dict[str, FloatArray | None]:
    """The values as float arrays of one shape (k,), k at least ``size``, scalars
    repeated; None stays None."""
    given = {k: np.atleast_1d(np.asarray(v, dtype=float)) for k, v in values.items()
             if v is not None}  # fmt: skip
    shape = np.broadcast_shapes((size,), *(v.shape for v in given.values()))
    if len(shape) != 1:
        raise ValueError(f"condition values must be numbers or one-dimensional arrays, got {shape}")
    return {k: None if v is None else np.broadcast_to(given[k], shape).copy()
            for k, v in values.items()}  # fmt: skip


def _check_flight(U: FloatArray, rho: FloatArray, c: float, a: float) -> None:
    for name, value in (("U", U), ("rho", rho), ("c", c)):
        if not np.all(np.isfinite(value) & (np.asarray(value) > 0)):
            raise ValueError(f"{name} must be finite and > 0, got {value!r}")
    if not (math.isfinite(a) and a >= 0):
        raise ValueError(f"a must be finite and >= 0, got {a!r}")


def _longitudinal_model(
    d: LongitudinalDerivatives,
    U: ArrayLike,
    rho: ArrayLike,
    c: float,
    a: float,
    Z_w_gust: ArrayLike | None = None,
    M_w_gust: ArrayLike | None = None,
    size: int = 1,
) -> _PlaneModel:
    """The plunge-pitch plane (Eq. 5, output Δn) at each condition."""
    p = _conditions(
        size, Z_w=d.Z_w, M_w=d.M_w, M_wdot=d.M_wdot, M_q=d.M_q, U=U, rho=rho,
        Z_w_gust=Z_w_gust, M_w_gust=M_w_gust,
    )  # fmt: skip
    U_, rho_ = p.pop("U"), p.pop("rho")
    assert U_ is not None and rho_ is not None
    _check_flight(U_, rho_, c, a)
    lon = LongitudinalDerivatives(p["Z_w"], p["M_w"], p["M_wdot"], p["M_q"])  # type: ignore[arg-type]
    with np.errstate(over="ignore", invalid="ignore"):  # not finite: see _require_decay
        system = longitudinal_state_space(
            lon,
            U_,
            Z_w_gust=p["Z_w_gust"],
            M_w_gust=p["M_w_gust"],  # type: ignore[arg-type]
        )
    return _model("longitudinal", "delta_n", "g", U_, rho_, c, a, p, system)


def _lateral_model(
    d: LateralDerivatives,
    U: ArrayLike,
    rho: ArrayLike,
    c: float,
    a: float,
    q: ArrayLike,
    S: float,
    b: float,
    CY_beta_vt: float,
    CY_r_vt: float,
    Y_v_gust: ArrayLike | None = None,
    N_v_gust: ArrayLike | None = None,
    size: int = 1,
) -> _PlaneModel:
    """The flat-yaw plane (Eqs. 13, 14, output Y_VT) at each condition."""
    p = _conditions(
        size, Y_v=d.Y_v, N_v=d.N_v, N_r=d.N_r, U=U, rho=rho, q=q, S=S, b=b, CY_beta_vt=CY_beta_vt,
        CY_r_vt=CY_r_vt, Y_v_gust=Y_v_gust, N_v_gust=N_v_gust,
    )  # fmt: skip
    U_, rho_ = p.pop("U"), p.pop("rho")
    assert U_ is not None and rho_ is not None
    _check_flight(U_, rho_, c, a)
    lat = LateralDerivatives(p["Y_v"], p["N_v"], p["N_r"])  # type: ignore[arg-type]
    with np.errstate(over="ignore", invalid="ignore"):  # not finite: see _require_decay
        system = lateral_state_space(
            lat, U_, p["q"], p["S"], p["b"], p["CY_beta_vt"], p["CY_r_vt"],  # type: ignore[arg-type]
            Y_v_gust=p["Y_v_gust"], N_v_gust=p["N_v_gust"],  # type: ignore[arg-type]
        )  # fmt: skip
    return _model("lateral", "Y_vt", "N", U_, rho_, c, a, p, system)


def _model(
    plane: str,
    quantity: str,
    unit: str,
    U: FloatArray,
    rho: FloatArray,
    c: float,
    a: float,
    params: dict[str, FloatArray | None],
    system: StateSpace,
) -> _PlaneModel:
    with np.errstate(all="ignore"):  # non-finite derivatives: NaN rates, refused below
        sigma, slowest = _decay_rates(system)
        poles = np.linalg.eigvals(np.where(np.isfinite(system.A), system.A, 0.0))
        fastest = np.max(np.abs(poles), axis=-1, initial=0.0)
        # H = πU/|p| tunes a mode: half the gust lasts half its natural period
        tuned = np.where(poles.imag > 0, np.pi * U[:, None] / np.abs(poles), np.nan)
    return _PlaneModel(
        plane, quantity, unit, U, rho, c, a, params, system, sigma, slowest, fastest, tuned
    )


def _too_large(plane: str, what: str) -> str:
    return f"the {plane} {what} is not finite: its derivatives are too large for floating point"


def _require_record(model: _PlaneModel, H: FloatArray, settings: _Settings) -> None:
    """The single run's refusal of a record longer than ``_MAX_RECORD_SAMPLES``."""
    dt, n, _lead = _records(H, model, settings)
    if n[0] > _MAX_RECORD_SAMPLES:
        raise ValueError(
            f"the {model.plane} record would need more than {_MAX_RECORD_SAMPLES} samples "
            f"(time step {dt[0]:.3g} s for the fastest pole, {model.fastest[0]:.4g} 1/s, "
            f"record for the slowest decay, {model.sigma[0]:.4g} 1/s): the modes are too "
            "far apart for the tuned-gust solver"
        )


def _require_decay(model: _PlaneModel) -> None:
    """The single run's refusal of a derivative that is not finite, of a state space that
    overflows, and of a mode whose response to a gust does not decay."""
    for name, value in model.params.items():
        if value is not None and not np.all(np.isfinite(value)):
            raise ValueError(f"{name} must be finite, got {float(value[~np.isfinite(value)][0])}")
    if np.any(np.isnan(model.sigma)):
        raise ValueError(_too_large(model.plane, "state space"))
    for rate, pole in zip(model.sigma, model.slowest_pole, strict=True):
        if not rate > 0:
            raise ValueError(
                f"the mode with pole {pole:.4g} 1/s is not damped: the response to a "
                "single gust does not decay"
            )


def _decay_rates(system: StateSpace) -> tuple[FloatArray, ComplexArray]:
    """Slowest decay rate [1/s] of the poles the gust excites and the output sees, for a
    stack of two-state systems; and that pole (rate ≤ 0: not damped; inf: no pole left,
    a pure gain whose response is the filtered gust itself; NaN: A, B, C or D not
    finite).

    Poles: the eigenvalues of A. Zeros: the roots of the numerator of
    G(s) = C(sI − A)⁻¹B + D, D s² + (CB − D tr A) s + (D det A + k0) with
    k0 = c1(a12 b2 − a22 b1) + c2(a21 b1 − a11 b2) (the numerator scipy.signal.ss2tf
    forms, leading coefficients below 1e-14 dropped as scipy.signal.normalize does; a
    quadratic whose companion overflows has the linear root as its one finite zero).
    A pole within 1e-6 (relative) of a zero is cancelled, one pole per zero: with the
    pitch locked (M terms zero) the pitch-rate pole at 0 is neither excited nor seen.
    """
    A, B, C, D = system.A, system.B, system.C, system.D
    k = A.shape[:-2]
    poles = np.linalg.eigvals(np.where(np.isfinite(A), A, 0.0))
    a11, a12, a21, a22 = A[..., 0, 0], A[..., 0, 1], A[..., 1, 0], A[..., 1, 1]
    b1, b2, c1, c2, d = B[..., 0, 0], B[..., 1, 0], C[..., 0, 0], C[..., 0, 1], D[..., 0, 0]
    n2 = d
    n1 = c1 * b1 + c2 * b2 - d * (a11 + a22)
    n0 = d * (a11 * a22 - a12 * a21) + c1 * (a12 * b2 - a22 * b1) + c2 * (a21 * b1 - a11 * b2)
    quadratic = np.abs(n2) > 1e-14
    with np.errstate(over="ignore"):
        top = np.stack([-n1[quadratic], -n0[quadratic]], axis=-1) / n2[quadratic, None]
    # a companion that overflows (n2 tiny against n1, n0): one zero lies beyond the range
    # of floats and cancels no pole; the other is the linear root −n0/n1
    fits = np.all(np.isfinite(top), axis=-1)
    quadratic[quadratic] = fits
    companion = np.zeros((int(fits.sum()), 2, 2))
    companion[:, 0] = top[fits]
    companion[:, 1, 0] = 1.0
    zeros = np.full((*k, 2), np.nan, dtype=complex)
    zeros[quadratic] = np.linalg.eigvals(companion)
    linear = ~quadratic & (np.abs(n1) > 1e-14)
    zeros[linear, 0] = -n0[linear] / n1[linear]
    alive = np.ones(poles.shape, dtype=bool)
    tolerance = 1e-6 * np.maximum(1.0, np.abs(poles))
    for z in np.moveaxis(zeros, -1, 0):  # each zero cancels at most one pole, the first
        close = alive & (np.abs(poles - z[..., None]) <= tolerance)
        first = close[..., 0]
        alive[..., 0] &= ~first
        alive[..., 1] &= ~(close[..., 1] & ~first)
    rates = np.where(alive, -poles.real, np.inf)
    j = np.argmin(rates, axis=-1)
    rate = np.take_along_axis(rates, j[..., None], axis=-1)[..., 0]
    pole = np.take_along_axis(poles, j[..., None], axis=-1)[..., 0]
    finite = [np.all(np.isfinite(M), axis=(-2, -1)) for M in (A, B, C, D)]
    return np.where(np.logical_and.reduce(finite), rate, np.nan), pole


# Offset left by the Poisson-kernel tails of the neighbouring periods, relative to the gust.
_FILTER_TAIL_TOLERANCE = 1e-5

# Record lengths: 2^e × {8, 9, 10, 11, 12, 14, 15}/8 samples, even and fast for pocketfft
# (factors 2, 3, 5, 7, 11). Steps of at most 17 % (10 to 12, 12 to 14) let the conditions
# of an envelope share record lengths, so that one FFT call serves many of them, while
# costing at most 17 % more samples than the length needed (6 % on average).
_FFT_SIZES = np.unique([f << e for e in range(1, 48) for f in (8, 9, 10, 11, 12, 14, 15)])


def _fft_sizes(samples: ArrayLike) -> NDArray[np.int64]:
    """The record length [samples] of at least ``samples`` (see ``_FFT_SIZES``); the
    largest size beyond it (a record longer than ``_MAX_RECORD_SAMPLES``, never solved).

    >>> _fft_sizes([1, 17, 4097, 1e300]).tolist() == [16, 18, 4608, int(_FFT_SIZES[-1])]
    True
    """
    i = np.searchsorted(_FFT_SIZES, np.asarray(samples), side="left")
    return _FFT_SIZES[np.minimum(i, _FFT_SIZES.size - 1)]


@dataclass(frozen=True)
class _Records:
    """The periodic record of each condition: time step [s], samples, gust start [s];
    ``kept``: (condition, column) → (y, filtered gust) of the rows asked for."""

    dt: FloatArray
    n: NDArray[np.int64]
    lead: FloatArray
    kept: dict[tuple[int, int], tuple[FloatArray, FloatArray]]


def _records(
    H: FloatArray, model: _PlaneModel, settings: _Settings
) -> tuple[FloatArray, NDArray[np.int64], FloatArray]:
    """Time step, number of samples and gust start time of each condition's record (its
    gradients ``H``, one row per condition, NaN padding).

    dt: ``samples_per_gust`` steps over the shortest gust 2H/U, and at least 64 steps per
    radian of the fastest pole. Length: the gust start ``lead`` (room for the filter's
    precursor), the longest gust, and ln(1/``decay_tolerance``)/σ for the slowest decay;
    and at least (π τ T0/(6 ε))^½, τ = a c̄/(4U), ε = 1e-5: the zero-phase filter's
    kernel τ/(π(τ² + t²)) decays only as 1/t², and the periodic record adds the tails of
    all other periods, an offset of about (w_g T0/2)·πτ/(3T²) in the filtered gust.
    """
    valid = np.isfinite(H)
    T0 = 2 * np.where(valid, H, 1.0) / model.U[:, None]
    T0_min = np.min(np.where(valid, T0, np.inf), axis=1)
    T0_max = np.max(np.where(valid, T0, -np.inf), axis=1)
    fastest, sigma = model.fastest, model.sigma
    dt = T0_min / settings.samples_per_gust
    dt = np.where(fastest > 0, np.minimum(dt, 1.0 / (64.0 * np.where(fastest > 0, fastest, 1))), dt)
    finite = np.isfinite(sigma) & (sigma > 0)
    decay = np.where(finite, math.log(1 / settings.decay_tolerance) / np.where(finite, sigma, 1), 0)
    lead = 0.25 * T0_max + 0.05 * decay
    tau = model.a * model.c / (4 * model.U)
    length = np.maximum(
        lead + T0_max + decay, np.sqrt(math.pi * tau * T0_max / (6 * _FILTER_TAIL_TOLERANCE))
    )
    n = _fft_sizes(np.ceil(length / dt) + 16)
    short = n * dt < settings.min_record_s
    if short.any():
        n = np.where(short, _fft_sizes(np.ceil(settings.min_record_s / dt)), n)
    return dt, n, lead


@dataclass(frozen=True)
class _Peaks:
    """Extremes of one plane's response per (condition, gradient): arrays (k, m) indexed
    like ``H`` (NaN where H is NaN or the condition is not computed), with the finest
    time step and the longest record [s] of each condition's solves."""

    H: FloatArray
    U_ds: FloatArray
    w: FloatArray  # peak true gust velocity [m/s TAS]
    peak_max: FloatArray
    time_max: FloatArray
    peak_min: FloatArray
    time_min: FloatArray
    dt_min: FloatArray
    record_max: FloatArray

    @property
    def peak_abs(self) -> FloatArray:
        """The design magnitude per H, both gust signs."""
        return np.maximum(np.abs(self.peak_max), np.abs(self.peak_min))

    def critical(self) -> tuple[NDArray[np.intp], FloatArray, FloatArray]:
        """(index, H, value) of the largest peak of each condition (the first of equal
        ones; NaN for a condition without values)."""
        peak = self.peak_abs
        peak = np.where(np.isfinite(peak), peak, -np.inf)
        i = np.argmax(peak, axis=1)
        rows = np.arange(peak.shape[0])
        found = np.isfinite(peak[rows, i])
        return i, np.where(found, self.H[rows, i], np.nan), np.where(found, peak[rows, i], np.nan)


_PEAK_FIELDS = ("H", "U_ds", "w", "peak_max", "time_max", "peak_min", "time_min")

# Frequency lines (complex values) evaluated at once: bounds the memory of a batch to
# about 80 bytes per line, 80 MB, whatever the number of conditions and gradients.
_BATCH_VALUES = 1_000_000

# Longest record solved [samples] (128 MB per row): a realistic airplane needs 1e4 to 1e6;
# more means modes 1e6 times apart (a fastest pole far above the slowest decay rate).
_MAX_RECORD_SAMPLES = 2**24


def _peaks(
    model: _PlaneModel,
    H: FloatArray,
    U_ds: FloatArray,
    settings: _Settings,
    keep: NDArray[np.bool_] | None = None,
) -> tuple[_Peaks, _Records]:
    """Peaks of the responses to 1−cos gusts of gradients ``H`` and design velocities
    ``U_ds`` [m/s EAS] (one row per condition of ``model``, NaN padding), by FFT.

    Each condition has its periodic record (:func:`_records`); the (condition, gradient)
    pairs are sorted by record length and solved in batches of at most ``_BATCH_VALUES``
    frequency lines: one 2×2 frequency response per condition, the gust spectra of all
    its gradients, one batched inverse real FFT, the extremes of each row. A condition's
    values do not depend on the others in its batch. The rows of ``keep`` also return
    their records (y and the filtered gust, for histories). A condition whose response
    does not decay (σ ≤ 0), or whose record would be longer than ``_MAX_RECORD_SAMPLES``,
    is not computed (NaN).
    """
    k, m = H.shape
    w = U_ds * np.sqrt(RHO0 / model.rho)[:, None]
    dt, n, lead = _records(H, model, settings)
    out = {
        name: np.full((k, m), np.nan) for name in ("peak_max", "time_max", "peak_min", "time_min")
    }
    kept: dict[tuple[int, int], tuple[FloatArray, FloatArray]] = {}
    computed = (model.sigma > 0) & (n <= _MAX_RECORD_SAMPLES)
    rc, rj = np.nonzero(np.isfinite(H) & computed[:, None])  # condition-major
    order = np.argsort(n[rc], kind="stable")
    rc, rj = rc[order], rj[order]
    sizes = n[rc]
    # runs of pairs of one record length; none when no condition decays or no H is finite
    edges = [0, *(np.flatnonzero(np.diff(sizes)) + 1), sizes.size] if sizes.size else [0]
    for start, stop in itertools.pairwise(edges):
        size = int(sizes[start])
        for s, e in _batches(rc, start, stop, max(1, _BATCH_VALUES // (size // 2 + 1))):
            c, j = rc[s:e], rj[s:e]
            rows = keep[c, j] if keep is not None else np.zeros(c.size, dtype=bool)
            y, records = _solve_batch(model, c, H[c, j], w[c, j], dt, lead, size, rows)
            pmax, tmax, pmin, tmin = _extremes(y, dt[c])
            out["peak_max"][c, j], out["peak_min"][c, j] = pmax, pmin
            out["time_max"][c, j], out["time_min"][c, j] = tmax - lead[c], tmin - lead[c]
            for r, u in zip(np.flatnonzero(rows), records, strict=True):
                kept[(int(c[r]), int(j[r]))] = (y[r].copy(), u)
    peaks = _Peaks(H, U_ds, w, **out, dt_min=dt, record_max=n * dt)
    return peaks, _Records(dt, n, lead, kept)


def _batches(
    conditions: NDArray[np.intp], start: int, stop: int, limit: int
) -> Iterator[tuple[int, int]]:
    """Consecutive ranges of rows ``start`` to ``stop`` of at most ``limit`` rows, ending
    where a condition ends (each condition's frequency response is then computed once),
    except for a condition of more than ``limit`` rows, which is split."""
    firsts = start + np.flatnonzero(
        np.r_[True, conditions[start + 1 : stop] != conditions[start : stop - 1]]
    )
    s = start
    while s < stop:
        e = min(s + limit, stop)
        if e < stop:
            ends = firsts[(firsts > s) & (firsts <= e)]
            e = int(ends[-1]) if ends.size else e
        yield s, e
        s = e


def _solve_batch(
    model: _PlaneModel,
    c: NDArray[np.intp],
    H: FloatArray,
    w: FloatArray,
    dt: FloatArray,
    lead: FloatArray,
    size: int,
    keep: NDArray[np.bool_],
) -> tuple[FloatArray, list[FloatArray]]:
    """y(t) of the rows (conditions ``c``, gradients ``H``, true gusts ``w``) of one
    record length: Y = W φ H_y at the lines ω_k = 2πk/(n dt), one inverse real FFT.

    W is split into a factor of the gust (:func:`_gust_lines`) and i e^{−iω·lead} (the
    gust start), which goes with φ H_y/dt into one factor per condition. Returns y and,
    for the ``keep`` rows, the filtered gust φ∗w_g.
    """
    lines = size // 2 + 1
    conds, inv = np.unique(c, return_inverse=True)
    val = 1.0 / (size * dt[conds])  # as scipy.fft.rfftfreq
    omega = 2 * np.pi * (np.arange(lines) * val[:, None])
    # the 2×2 solve is singular at ω = 0 when a mode is a free integrator; the DC line is
    # taken at ω = 1e-9 of the line spacing, far below any frequency of the airplane
    om = omega.copy()
    om[:, 0] = omega[:, 1] * 1e-9
    U = model.U[conds, None]
    start = _powers(omega[:, 1] * lead[conds], lines)
    start *= 1j
    factor = model.frequency_response(om, conds) * attenuation_filter(om, model.a, model.c, U)
    factor *= start
    factor /= dt[conds, None]  # irfft(X) = (1/(n dt)) Σ X_k e^{iω_k t}: lines of a continuous FT
    W = _gust_lines(omega[inv, 1] * H / model.U[c], w * (H / model.U[c]), lines)
    gusts = []
    if keep.any():  # the filtered gust itself
        filt = start * (attenuation_filter(omega, model.a, model.c, U) / dt[conds, None])
        rows = np.flatnonzero(keep)
        gusts = list(fft.irfft(W[rows] * filt[inv[rows]], size, axis=-1))
    W *= factor[inv]
    return fft.irfft(W, size, axis=-1), gusts


def _gust_lines(theta: FloatArray, scale: FloatArray, lines: int) -> ComplexArray:
    r"""The 1−cos gust's Fourier transform, without its start delay and divided by i, at
    the lines k = 0 … lines−1 of a record, one row per gust: :func:`gust_spectrum` at
    ω_k = kΔω is i e^{−iω_k·delay} times

    .. math::

        rac{W_k}{i} = rac{A H}{U}\,rac{e^{-ix}\sin x}{i\,x(1 - x^2/\pi^2)}
            = rac{A H}{2U}\,rac{e^{-2ix} - 1}{x(1 - x^2/\pi^2)}, \qquad x = k	heta,

    θ = ΔωH/U, ``scale`` = A H/U; e^{−2ikθ} as products of two short tables of powers
    (a complex product per line instead of three transcendental functions; the test
    compares with :func:`gust_spectrum`). At the removable singularities x = 0 and x = π
    the values of :func:`gust_spectrum`, A H/U e^{−ix} times 1 and ½, divided by i.
    """
    den = theta[:, None] * np.arange(lines)  # x
    x2 = np.square(den)
    x2 *= -1.0 / np.pi**2
    x2 += 1.0
    den *= x2  # x (1 − x²/π²)
    del x2
    W = _powers(2.0 * theta, lines)
    W -= 1.0
    with np.errstate(divide="ignore", invalid="ignore"):  # the singular lines, set below
        np.divide((0.5 * scale)[:, None], den, out=den)
        W *= den
    # only the lines next to x = 0 and x = π can be singular
    near_pi = np.floor(np.pi / theta).astype(np.int64)
    cand = np.stack([np.zeros_like(near_pi), np.ones_like(near_pi), near_pi, near_pi + 1], 1)
    cand = np.clip(cand, 0, lines - 1)
    r = np.broadcast_to(np.arange(theta.size)[:, None], cand.shape)
    xs = theta[:, None] * cand
    small = np.abs(xs * (1.0 - (xs / np.pi) ** 2)) < 1e-9 * np.maximum(1.0, np.abs(xs))
    ratio = np.where(np.abs(xs[small]) < 1.0, 1.0, 0.5)
    W[r[small], cand[small]] = -1j * scale[r[small]] * ratio * np.exp(-1j * xs[small])
    return W


def _powers(phase: FloatArray, count: int, block: int = 128) -> ComplexArray:
    """e^{−ik·phase} for k = 0 … count−1, one row per phase: e^{−imBφ}·e^{−ijφ} (k = mB + j)
    from two short tables of complex exponentials, accurate to a few units of rounding
    of the phase kφ itself (as a direct evaluation)."""
    blocks = -(-count // block)
    small = np.exp(-1j * (phase[:, None] * np.arange(block)))
    big = np.exp(-1j * (phase[:, None] * (np.arange(blocks) * block)))
    out = np.empty((phase.size, blocks, block), dtype=complex)
    np.multiply(big[:, :, None], small[:, None, :], out=out)
    return out.reshape(phase.size, blocks * block)[:, :count]


def _extremes(
    y: FloatArray, dt: FloatArray | float
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Maximum and minimum of each row with their times, refined by a parabola (``dt``
    the time step of each row)."""

    def refine(idx: NDArray[np.intp]) -> tuple[FloatArray, FloatArray]:
        n = y.shape[1]
        rows = np.arange(y.shape[0])
        ym, y0, yp = y[rows, (idx - 1) % n], y[rows, idx], y[rows, (idx + 1) % n]
        curv = ym - 2 * y0 + yp
        ok = curv != 0
        shift = np.where(ok, 0.5 * (ym - yp) / np.where(ok, curv, 1.0), 0.0)
        shift = np.clip(shift, -0.5, 0.5)
        return y0 - 0.25 * (ym - yp) * shift, (idx + shift) * dt

    pmax, tmax = refine(np.argmax(y, axis=1))
    pmin, tmin = refine(np.argmin(y, axis=1))
    return pmax, tmax, pmin, tmin


def _peaks_by_integration(
    model: _PlaneModel,
    H: FloatArray,
    U_ds: FloatArray,
    settings: _Settings,
    keep: NDArray[np.bool_],
) -> tuple[_Peaks, _Records]:
    """:func:`_peaks` by first-order-hold integration of the state space instead of the
    FFT (the independent check; one condition)."""
    dt, n, lead = _records(H, model, settings)
    s = model.system
    system = StateSpace(s.A[0], s.B[0], s.C[0], s.D[0])
    w = U_ds * np.sqrt(RHO0 / model.rho)[:, None]
    U, size, step = float(model.U[0]), int(n[0]), float(dt[0])
    try:
        y, u = _solve_time(system, H[0], w[0], U, model.a, model.c, step, size, float(lead[0]))
    except np.linalg.LinAlgError as error:  # the discretised system overflows
        raise ValueError(_too_large(model.plane, "response")) from error
    pmax, tmax, pmin, tmin = _extremes(y, step)
    rows = np.flatnonzero(keep[0])
    kept = {(0, int(r)): (y[r], u[r]) for r in rows}
    peaks = _Peaks(
        H, U_ds, w, pmax[None], (tmax - lead[0])[None], pmin[None], (tmin - lead[0])[None],
        dt_min=dt, record_max=n * dt,
    )  # fmt: skip
    return peaks, _Records(dt, n, lead, kept)


def _solve_time(
    system: StateSpace,
    H: FloatArray,
    w: FloatArray,
    U: float,
    a: float,
    c: float,
    dt: float,
    n: int,
    lead: float,
) -> tuple[FloatArray, FloatArray]:
    """y(t) and the filtered gust for every H by first-order-hold integration."""
    t = np.arange(n) * dt - lead
    y = np.empty((H.size, n))
    u = np.empty((H.size, n))
    rows = max(1, 4 * _BATCH_VALUES // n)
    filt = attenuation_filter(2 * np.pi * fft.rfftfreq(n, dt), a, c, U) if a > 0 else None
    for s in range(0, H.size, rows):
        g = one_minus_cosine_gust(U * t[None, :], H[s : s + rows, None], w[s : s + rows, None])
        if filt is not None:  # zero-phase filter on the periodic record
            g = fft.irfft(fft.rfft(g, axis=-1) * filt, n, axis=-1)
        u[s : s + rows] = g
        # two periods: the first brings the periodic response to its steady state
        y[s : s + rows] = simulate(system, np.concatenate([g, g], axis=-1), dt)[..., n:]
    return y, u


def _search(
    solve: Callable[[FloatArray, NDArray[np.intp]], _Peaks],
    grid: FloatArray,
    refine: bool,
    passes: int = 2,
    points: int = 9,
) -> _Peaks:
    """Evaluate the grids (one row per condition), then refine around each interior
    maximum ``passes`` times by ``points`` gradients between its neighbours; a condition
    whose maximum is at an end of its grid, or whose new gradients were all evaluated
    already (to rounding), stops refining. ``solve(H, rows)`` gives the peaks at the
    gradients ``H`` of the conditions ``rows``."""
    merged = solve(grid, np.arange(grid.shape[0]))
    if not refine:
        return merged
    active = np.ones(grid.shape[0], dtype=bool)
    for _ in range(passes):
        i, _H, _value = merged.critical()
        count = np.isfinite(merged.H).sum(axis=1)
        active &= (i > 0) & (i < count - 1) & np.isfinite(_value)
        rows = np.flatnonzero(active)
        if not rows.size:
            break
        r_i = i[rows]
        H_new = np.geomspace(merged.H[rows, r_i - 1], merged.H[rows, r_i + 1], points + 2, axis=1)[
            :, 1:-1
        ]
        # leave out gradients already evaluated (to rounding: a second pass can land on
        # the first pass's points up to the last bits)
        seen = np.isclose(H_new[:, :, None], merged.H[rows][:, None, :], rtol=1e-12, atol=0.0)
        H_new = np.sort(np.where(seen.any(axis=2), np.nan, H_new), axis=1)
        fresh = np.isfinite(H_new).any(axis=1)
        active[rows[~fresh]] = False
        rows, H_new = rows[fresh], H_new[fresh]
        if not rows.size:
            break
        H_new = H_new[:, : int(np.isfinite(H_new).sum(axis=1).max())]
        merged = _merge(merged, solve(H_new, rows), rows)
    return merged


def _merge(a: _Peaks, b: _Peaks, rows: NDArray[np.intp]) -> _Peaks:
    """The union of two evaluations (``b`` of the conditions ``rows``), each row sorted
    by H (stable: of equal gradients the earlier evaluation first), NaN last."""
    k, ma = a.H.shape

    def joined(x: FloatArray, y: FloatArray) -> FloatArray:
        out = np.full((k, ma + y.shape[1]), np.nan)
        out[:, :ma] = x
        out[rows, ma:] = y
        return out

    cat = {name: joined(getattr(a, name), getattr(b, name)) for name in _PEAK_FIELDS}
    order = np.argsort(cat["H"], axis=1, kind="stable")
    width = int(np.isfinite(cat["H"]).sum(axis=1).max())
    cat = {name: np.take_along_axis(v, order, axis=1)[:, :width] for name, v in cat.items()}
    dt_min, record_max = a.dt_min.copy(), a.record_max.copy()
    dt_min[rows] = np.minimum(dt_min[rows], b.dt_min)
    record_max[rows] = np.maximum(record_max[rows], b.record_max)
    return _Peaks(**cat, dt_min=dt_min, record_max=record_max)


# --------------------------------------------------------------------------------------
# Both planes, design values
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class TunedGustResult:
    """Tuned discrete gust design values of one condition, both planes.

    Attributes
    ----------
    U_ref_mps : float
        Reference gust velocity [m/s EAS].
    F_g : float
        Flight profile alleviation factor [-].
    longitudinal : TunedGustPlaneResponse
        Δn per H (vertical gusts).
    lateral : TunedGustPlaneResponse or None
        Y_VT per H (lateral gusts); None without lateral data.
    delta_n_max : float
        Largest |Δn| over H and both signs [g].
    n_limit_pos, n_limit_neg : float
        1 ± Δn_max [g].
    critical_H_longitudinal_m : float
        Gust gradient of Δn_max [m].
    Y_vt_max_N : float or None
        Largest |Y_VT| over H and both signs [N].
    critical_H_lateral_m : float or None
        Gust gradient of Y_VT,max [m].
    """

    U_ref_mps: float
    F_g: float
    longitudinal: TunedGustPlaneResponse
    lateral: TunedGustPlaneResponse | None
    delta_n_max: float
    n_limit_pos: float
    n_limit_neg: float
    critical_H_longitudinal_m: float
    Y_vt_max_N: float | None
    critical_H_lateral_m: float | None


def tuned_gust_response(
    lon: LongitudinalDerivatives,
    lat: LateralDerivatives | None,
    *,
    U: float,
    rho: float,
    c: float,
    b: float,
    q: float,
    S: float,
    CY_beta_vt: float | None,
    CY_r_vt: float | None,
    a_vertical: float,
    a_lateral: float,
    U_ref_mps: float,
    F_g: float,
    H_m: ArrayLike | None = None,
    H_range_m: tuple[float, float] = (H_MIN_FT * FT, H_MAX_FT * FT),
    H_reference_m: float = H_REFERENCE_FT * FT,
    H_exponent: float = 1.0 / 6.0,
    Z_w_gust: float | None = None,
    M_w_gust: float | None = None,
    Y_v_gust: float | None = None,
    N_v_gust: float | None = None,
    refine: bool = True,
    method: str = "fft",
    history_H_m: Sequence[float] = (),
    samples_per_gust: int = 128,
    decay_tolerance: float = 1e-7,
) -> TunedGustResult:
    """Tuned gust of 25.341(a) for both planes: peaks per H, critical H, n = 1 ± Δn_max.

    U_ds(H) = U_ref F_g (H/350 ft)^(1/6) (25.341(a)(4)) drives both planes, each by its
    own gust direction. Without ``H_m`` the grid is :func:`gust_gradient_grid` over
    ``H_range_m`` with clusters at the tuned gradients πU/|p| of each plane's modes. With
    ``refine`` the maximum of each plane is refined twice by 9 extra gradients between
    the neighbours of the current maximum (when it is not at an end of the range), which
    brings the critical value to about 1e-6 relative of the continuous maximum. The same
    search as :func:`tuned_gust_design_values` for many conditions, which gives the same
    values.

    Parameters
    ----------
    lon : LongitudinalDerivatives
        Dimensional derivatives of Eq. (5).
    lat : LateralDerivatives or None
        Dimensional derivatives of Eq. (13); None skips the lateral plane.
    U, rho, c, b, q, S : float
        True airspeed [m/s], density [kg/m³], wing chord [m], span [m], dynamic
        pressure [Pa], wing area [m²].
    CY_beta_vt, CY_r_vt : float or None
        Tail side-force derivatives (C_yβ)_VT [1/rad], (C_yr)_VT [per rb/2U] (needed with
        ``lat``).
    a_vertical, a_lateral : float
        Attenuation factors of Eq. 17 [-].
    U_ref_mps, F_g : float
        Reference gust velocity [m/s EAS] and alleviation factor [-]
        (:func:`tuned_gust_intensity`).
    H_m : array_like, optional
        Gust gradients [m]; default the grid described above.
    H_range_m : (float, float)
        Range of H [m] (30 ft, 350 ft); refinement stays inside it.
    H_reference_m, H_exponent : float
        350 ft [m] and 1/6 of 25.341(a)(4).
    Z_w_gust, M_w_gust, Y_v_gust, N_v_gust : float, optional
        Gust derivatives (default the motion derivatives).
    refine : bool
        Refine the critical H (default True).
    method : str
        ``"fft"`` or ``"time"``.
    history_H_m : sequence of float
        Gradients [m] with histories in both planes.
    samples_per_gust, decay_tolerance
        Numerical settings (see :func:`longitudinal_gust_response`).

    Returns
    -------
    TunedGustResult
    """
    lo, hi = H_range_m
    if lat is not None and (CY_beta_vt is None or CY_r_vt is None):
        raise ValueError("the lateral plane needs CY_beta_vt and CY_r_vt")
    models = [_longitudinal_model(lon, U, rho, c, a_vertical, Z_w_gust, M_w_gust)]
    if lat is not None:
        models.append(
            _lateral_model(
                lat, U, rho, c, a_lateral, q, S, b, CY_beta_vt, CY_r_vt,  # type: ignore[arg-type]
                Y_v_gust, N_v_gust,
            )
        )  # fmt: skip
    for model in models:
        _require_decay(model)
    if H_m is None:
        grid = gradient_grids(lo, hi, np.concatenate([m.tuned_H_m for m in models], axis=1))
    else:
        grid = np.sort(np.asarray(H_m, dtype=float).ravel())[None, :]
    settings = _Settings(samples_per_gust, decay_tolerance)

    def U_ds(H: ArrayLike) -> FloatArray:
        return design_gust_velocity(U_ref_mps, F_g, H, H_reference_m, H_exponent)

    def plane(model: _PlaneModel) -> TunedGustPlaneResponse:
        histories: list[tuple[TunedGustHistory, ...]] = []  # of the first solve, the grid's

        def solve(H: FloatArray, rows: NDArray[np.intp]) -> _Peaks:
            row = H[0][np.isfinite(H[0])]
            hist = () if histories else history_H_m
            r = _plane_response(
                model, row, U_ds(row), method, hist, U_ds(hist) if len(hist) else None, settings
            )
            histories.append(r.histories)
            return _Peaks(
                r.H_m[None], r.U_ds_mps[None], r.gust_tas_mps[None], r.peak_max[None],
                r.time_max_s[None], r.peak_min[None], r.time_min_s[None],
                np.array([r.time_step_s]), np.array([r.record_s]),
            )  # fmt: skip

        merged = _search(solve, grid, refine)
        return _plane_result(model, merged, method, histories[0])

    longitudinal = plane(models[0])
    lateral = plane(models[1]) if lat is not None else None
    dn = longitudinal.design_value
    return TunedGustResult(
        U_ref_mps=float(U_ref_mps),
        F_g=float(F_g),
        longitudinal=longitudinal,
        lateral=lateral,
        delta_n_max=dn,
        n_limit_pos=1.0 + dn,
        n_limit_neg=1.0 - dn,
        critical_H_longitudinal_m=longitudinal.critical_H_m,
        Y_vt_max_N=None if lateral is None else lateral.design_value,
        critical_H_lateral_m=None if lateral is None else lateral.critical_H_m,
    )


def _plane_result(
    model: _PlaneModel, p: _Peaks, method: str, histories: tuple[TunedGustHistory, ...]
) -> TunedGustPlaneResponse:
    """The searched peaks of one condition as a :class:`TunedGustPlaneResponse`."""
    keep = np.isfinite(p.H[0])
    peak_abs = p.peak_abs[0, keep]
    i = int(np.argmax(peak_abs))
    return TunedGustPlaneResponse(
        plane=model.plane,
        quantity=model.quantity,
        unit=model.unit,
        method=method,
        H_m=_frozen(p.H[0, keep]),
        U_ds_mps=_frozen(p.U_ds[0, keep]),
        gust_tas_mps=_frozen(p.w[0, keep]),
        peak_max=_frozen(p.peak_max[0, keep]),
        peak_min=_frozen(p.peak_min[0, keep]),
        time_max_s=_frozen(p.time_max[0, keep]),
        time_min_s=_frozen(p.time_min[0, keep]),
        peak_abs=_frozen(peak_abs),
        critical_index=i,
        critical_H_m=float(p.H[0, keep][i]),
        design_value=float(peak_abs[i]),
        time_step_s=float(p.dt_min[0]),
        record_s=float(p.record_max[0]),
        histories=histories,
    )


@dataclass(frozen=True)
class TunedGustDesignValues:
    """Tuned discrete gust design values of many conditions (25.341(a)), one value per
    condition in each array: NaN where the response cannot be computed (a mode that
    does not decay, an input that is not finite).

    Attributes
    ----------
    delta_n_max : numpy.ndarray
        Largest |Δn| over H and both signs [g].
    n_limit_pos, n_limit_neg : numpy.ndarray
        1 ± Δn_max [g].
    critical_H_longitudinal_m : numpy.ndarray
        Gust gradient of Δn_max [m].
    Y_vt_max_N : numpy.ndarray
        Largest |Y_VT| over H and both signs [N].
    critical_H_lateral_m : numpy.ndarray
        Gust gradient of Y_VT,max [m].
    gradients_longitudinal, gradients_lateral : numpy.ndarray
        Number of gradients evaluated (the grid and its refinement).
    """

    delta_n_max: FloatArray
    n_limit_pos: FloatArray
    n_limit_neg: FloatArray
    critical_H_longitudinal_m: FloatArray
    Y_vt_max_N: FloatArray
    critical_H_lateral_m: FloatArray
    gradients_longitudinal: NDArray[np.int64]
    gradients_lateral: NDArray[np.int64]


def tuned_gust_design_values(
    lon: LongitudinalDerivatives,
    lat: LateralDerivatives,
    *,
    U: ArrayLike,
    rho: ArrayLike,
    c: float,
    b: float,
    q: ArrayLike,
    S: float,
    CY_beta_vt: float,
    CY_r_vt: float,
    a_vertical: float,
    a_lateral: float,
    U_ref_mps: ArrayLike,
    F_g: ArrayLike,
    H_range_m: tuple[float, float] = (H_MIN_FT * FT, H_MAX_FT * FT),
    H_reference_m: float = H_REFERENCE_FT * FT,
    H_exponent: float = 1.0 / 6.0,
    Z_w_gust: ArrayLike | None = None,
    M_w_gust: ArrayLike | None = None,
    Y_v_gust: ArrayLike | None = None,
    N_v_gust: ArrayLike | None = None,
    refine: bool = True,
    samples_per_gust: int = 128,
    decay_tolerance: float = 1e-7,
) -> TunedGustDesignValues:
    """:func:`tuned_gust_response`'s design values at many conditions at once.

    Every argument that varies between conditions may be an array of shape (k,): the
    derivatives' fields, U, ρ, q, U_ref, F_g and the gust derivatives. The search is the
    single case's (the same grid with its tuned clusters, the same refinement, the same
    records: :func:`_peaks`), evaluated as arrays over conditions × H × frequency in
    batches of bounded memory, so each condition's values equal those of
    :func:`tuned_gust_response` for it alone (to the last bits of the FFT's rounding).

    Returns
    -------
    TunedGustDesignValues
        NaN for a condition whose response does not decay (:func:`tuned_gust_response`
        says why).

    >>> from gustreport.core.model import LateralDerivatives, LongitudinalDerivatives
    >>> lon = LongitudinalDerivatives(np.array([-1.6, -1.7]), -0.05, -0.003, -2.4)
    >>> lat = LateralDerivatives(-0.2, 0.01, -0.4)
    >>> v = tuned_gust_design_values(
    ...     lon, lat, U=120.0, rho=1.0, c=1.6, b=11.0, q=7200.0, S=16.0, CY_beta_vt=-0.3,
    ...     CY_r_vt=0.2, a_vertical=0.6, a_lateral=0.8, U_ref_mps=17.07, F_g=1.0)
    >>> bool(v.delta_n_max[1] > v.delta_n_max[0] > 0 and np.all(v.gradients_lateral >= 40))
    True
    """
    varying = (*vars(lon).values(), *vars(lat).values(), U, rho, q, U_ref_mps, F_g,
               Z_w_gust, M_w_gust, Y_v_gust, N_v_gust)  # fmt: skip
    (k,) = np.broadcast_shapes((1,), *(np.shape(x) for x in varying if x is not None))
    lon_model = _longitudinal_model(lon, U, rho, c, a_vertical, Z_w_gust, M_w_gust, k)
    lat_model = _lateral_model(
        lat, U, rho, c, a_lateral, q, S, b, CY_beta_vt, CY_r_vt, Y_v_gust, N_v_gust, k
    )
    U_ref = np.broadcast_to(np.asarray(U_ref_mps, dtype=float), (k,))
    F = np.broadcast_to(np.asarray(F_g, dtype=float), (k,))
    design_gust_velocity(U_ref, F, H_range_m[0])  # U_ref and F_g must be > 0
    grid = gradient_grids(
        *H_range_m, np.concatenate([lon_model.tuned_H_m, lat_model.tuned_H_m], axis=1)
    )
    settings = _Settings(samples_per_gust, decay_tolerance)

    def search(model: _PlaneModel) -> tuple[FloatArray, FloatArray, NDArray[np.int64]]:
        def solve(H: FloatArray, rows: NDArray[np.intp]) -> _Peaks:
            valid = np.isfinite(H)
            U_ds = np.full(H.shape, np.nan)
            U_ds[valid] = design_gust_velocity(
                np.broadcast_to(U_ref[rows, None], H.shape)[valid],
                np.broadcast_to(F[rows, None], H.shape)[valid],
                H[valid], H_reference_m, H_exponent,
            )  # fmt: skip
            return _peaks(model.take(rows), H, U_ds, settings)[0]

        merged = _search(solve, grid, refine)
        _, H_crit, value = merged.critical()
        return value, H_crit, np.isfinite(merged.H).sum(axis=1)

    dn, H_n, count_n = search(lon_model)
    Y, H_y, count_y = search(lat_model)
    return TunedGustDesignValues(
        delta_n_max=dn,
        n_limit_pos=1.0 + dn,
        n_limit_neg=1.0 - dn,
        critical_H_longitudinal_m=H_n,
        Y_vt_max_N=Y,
        critical_H_lateral_m=H_y,
        gradients_longitudinal=count_n,
        gradients_lateral=count_y,
    )
