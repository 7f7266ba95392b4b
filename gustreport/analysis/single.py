"""One case through the calculation core: ``analyze(case) -> Results``.

Maps the validated case (SI) onto the pure core functions, stage by stage
(model → integrals → responses → discrete/design → mission), and collects the results
object. Physical impossibilities found by the core are turned into input errors that
name the case-file keys responsible.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from gustreport import regulations
from gustreport.analysis.notices import (
    category_notes,
    continuous_applicability,
    damping_notices,
    outside_charts,
    regulation_notes,
    spectrum_notices,
    tuned_gust_notes,
)
from gustreport.analysis.results import (
    NOT_REQUIRED,
    CaseInfo,
    Comparison,
    DesignResults,
    DiscreteRequirement,
    DiscreteResults,
    FlightResults,
    GustRequirement,
    Lateral,
    Longitudinal,
    MissionResults,
    MissionSensitivity,
    Model,
    Results,
    SegmentResults,
    Software,
    Source,
    SpectrumReference,
    TunedGustResults,
    TurbulenceResults,
)
from gustreport.case import Case, Flight, plausibility
from gustreport.core import design, discrete, mission, model, responses, vn
from gustreport.core.constants import FT, RHO0
from gustreport.core.integrals import IntegralDomainError
from gustreport.core.model import Mode, ModeError
from gustreport.errors import CaseError
from gustreport.version import __version__

PEAK_VERSUS_RMS = (
    "Discrete-gust values are peak loads for one design gust; continuous values are "
    "Ā·U_σ, the rms response per rms gust velocity times the design intensity U_σ. "
    "Their ratio compares two criteria, not two estimates of the same quantity."
)


def analyze(case: Case) -> Results:
    """Compute every result of the two-plane method, the discrete-gust comparison
    and the design values for one case.

    Raises
    ------
    CaseError
        When the inputs describe an airplane for which the method has no answer
        (an unstable or undamped mode, a divergent R_6, an altitude outside the
        regulation's tables).
    """
    # Long only because it spells the Results out in results.yaml's key order; each step
    # is a named function of its own.
    _check_convergence(case)
    fl = case.flight
    with extreme_inputs_as_case_errors(case):
        setup = setup_planes(case, fl)
        tb = case.turbulence
        longitudinal, lateral = planes_from_integrals(
            setup, *integrals(setup, tb.beta_max, tb.spectrum)
        )
        _require_finite_responses(case, longitudinal, lateral)
        disc = discrete_values(case)
        des = design_values(case, longitudinal, lateral)
        reference = von_karman_reference(case, setup, des.U_sigma_mps)
        tuned = None
        if case.regulation.tuned_gust is not None:
            from gustreport.analysis.tuned_gust import tuned_gust_values  # scipy.signal

            tuned = tuned_gust_values(case, setup.long_d, setup.lat_d)
    warnings = [*case.warnings, *regulation_notes(case)]
    notices = [*case.notices, *category_notes(case), *spectrum_notices(case)]
    for name, plane in (("longitudinal", longitudinal), ("lateral", lateral)):
        notices += outside_charts(name, plane) + damping_notices(name, plane)
    if tuned is not None:
        notices += tuned_gust_notes(tuned)
    envelope = None
    if case.flight_envelope is not None:
        from gustreport.analysis.flight_envelope import flight_envelope_values

        envelope, envelope_warnings, envelope_notices = flight_envelope_values(case, disc, des)
        warnings += envelope_warnings
        notices += envelope_notices
    return Results(
        case=CaseInfo(case.id, case.title, case.sha256, Path(case.source).name),
        software=Software("gustreport", __version__),
        flight=FlightResults(
            speed_mps=fl.speed_mps,
            density_kgm3=fl.density_kgm3,
            dynamic_pressure_pa=fl.dynamic_pressure_pa,
            mass_kg=case.aircraft.mass_kg,
            weight_N=case.aircraft.weight_N,
            altitude_m=fl.altitude_m,
            equivalent_airspeed_mps=fl.speed_mps * math.sqrt(fl.density_kgm3 / RHO0),
            density_source=fl.density_source,
            altitude_source=fl.altitude_source,
            speed_point=fl.speed_point,
        ),
        turbulence=TurbulenceResults(
            spectrum=tb.spectrum,
            scale_m=tb.scale_m,
            attenuation_vertical=tb.attenuation_vertical,
            attenuation_lateral=tb.attenuation_lateral,
            beta_max=tb.beta_max,
        ),
        longitudinal=longitudinal,
        lateral=lateral,
        discrete=disc,
        design=des,
        comparison=_comparison(longitudinal, lateral, disc, des, tuned),
        mission=_mission(case),
        von_karman_reference=reference,
        tuned_gust=tuned,
        flight_envelope=envelope,
        warnings=tuple(warnings),
        notices=tuple(notices),
        model=Model(
            short_period=setup.short_period,
            flat_yaw=setup.flat_yaw,
            speed_mps=fl.speed_mps,
            scale_m=tb.scale_m,
            beta_max=tb.beta_max,
            spectrum=tb.spectrum,
        ),
    )


@dataclass(frozen=True)
class PlaneSetup:
    """Everything of both planes that precedes the response integrals."""

    long_d: model.LongitudinalDerivatives
    lat_d: model.LateralDerivatives
    short_period: Mode
    flat_yaw: Mode
    C2: float
    gain_n: float  # g per m/s
    gain_y: float  # N per m/s


def setup_planes(case: Case, fl: Flight) -> PlaneSetup:
    """Dimensional derivatives, modes, C_2 and gains (Eqs. 5, 9, 13, 15) at one condition."""
    ac, d, tb = case.aircraft, case.derivatives, case.turbulence
    U, rho, q, c = fl.speed_mps, fl.density_kgm3, fl.dynamic_pressure_pa, ac.mean_chord_m
    long_d = model.longitudinal_derivatives(
        q, ac.wing_area_m2, c, ac.mass_kg, ac.pitch_inertia_kgm2, U,
        d.CL_alpha, d.Cm_alpha, d.Cm_alphadot, d.Cm_q,
    )  # fmt: skip
    lat_d = model.lateral_derivatives(
        rho, U, ac.wing_area_m2, ac.span_m, ac.mass_kg, ac.yaw_inertia_kgm2,
        d.CY_beta, d.Cn_beta, d.Cn_r,
    )  # fmt: skip
    _require_finite_modes(case, long_d, lat_d, U)
    try:
        sp = model.short_period(long_d, U, c, tb.scale_m, tb.attenuation_vertical)
        fy = model.flat_yaw(lat_d, U, c, tb.scale_m, tb.attenuation_lateral)
    except ModeError as exc:
        keys = ", ".join(f"derivatives.{name}" for name in exc.derivatives)
        plane = LONGITUDINAL_KEYS if set(exc.derivatives) & {"Cm_alpha", "Cm_q"} else LATERAL_KEYS
        raise CaseError(str(exc) + _unusual_note(case, plane), key=keys) from None
    setup = PlaneSetup(
        long_d,
        lat_d,
        sp,
        fy,
        model.tail_load_parameter(fy, ac.span_m, c, d.CY_r_vt, d.CY_beta_vt),
        responses.load_factor_gain(sp),
        responses.tail_load_gain(q, ac.wing_area_m2, U, d.CY_beta_vt),
    )
    _require_finite(case, "the short period", sp, LONGITUDINAL_KEYS)
    _require_finite(case, "the flat-yaw mode", fy, LATERAL_KEYS)
    _require_finite(case, "the gain 2ζω0/(gγ) of Eq. 12", setup.gain_n, LONGITUDINAL_KEYS)
    _require_finite(case, "C_2 of Eq. 15", setup.C2, (*LATERAL_KEYS, *TAIL_KEYS))
    _require_finite(case, "the gain qS(C_Yβ)_VT/U of Eq. 15", setup.gain_y, TAIL_KEYS[:1])
    return setup


LONGITUDINAL_KEYS = ("CL_alpha", "Cm_alpha", "Cm_alphadot", "Cm_q")
LATERAL_KEYS = ("CY_beta", "Cn_beta", "Cn_r")
TAIL_KEYS = ("vertical_tail.CY_beta", "vertical_tail.CY_r")
"""The derivatives (under ``derivatives.``) that set each plane's numbers."""


def _require_finite_modes(
    case: Case, long_d: model.LongitudinalDerivatives, lat_d: model.LateralDerivatives, U: float
) -> None:
    """ω0² and the damping sums of Eqs. 9 and 15 must be finite numbers: a derivative
    of 1e308 overflows them, and the core would then read ζ = −damping/(2·∞) = 0 as an
    undamped mode. The two sums are those of :func:`gustreport.core.model.short_period`
    and :func:`~gustreport.core.model.flat_yaw`."""
    planes = (
        ("the short period (Eq. 9)", "ω0² = Z_w·M_q − U·M_w",
         long_d.Z_w * long_d.M_q - U * long_d.M_w,
         "M_q + Z_w + U·M_ẇ", long_d.M_q + long_d.Z_w + U * long_d.M_wdot, LONGITUDINAL_KEYS),
        ("the flat-yaw mode (Eq. 15)", "ω0β² = N_r·Y_v + U·N_v",
         lat_d.N_r * lat_d.Y_v + U * lat_d.N_v,
         "N_r + Y_v", lat_d.N_r + lat_d.Y_v, LATERAL_KEYS),
    )  # fmt: skip
    for name, square_text, square, damping_text, damping, keys in planes:
        for text, value in ((square_text, square), (damping_text, damping)):
            _require_finite(case, f"{name}, {text},", value, keys)


def _require_finite(case: Case, what: str, value: object, keys: tuple[str, ...]) -> None:
    """A number (or every number of a dataclass) must be finite, else an input error
    naming ``what`` and the derivatives that set it: those outside their usual range
    when there are any (the likely culprits), otherwise all of them."""
    for name, x in _numbers(value):
        if math.isfinite(x):
            continue
        shown = f"{name} = {x:.4g}" if name else f"{x:.4g}"
        unusual = [k for k in keys if not _usual(case, k)]
        culprit = (
            "; " + ", ".join(f"derivatives.{k} = {_derivative(case, k)!r}" for k in unusual)
            + " outside the usual range"
            if unusual
            else "; a derivative or a flight value is far from any airplane"
        )  # fmt: skip
        raise CaseError(
            f"the inputs give no finite answer: {what} has {shown}{culprit}",
            key=_keys(tuple(unusual) or keys),
        )


def _require_finite_responses(case: Case, longitudinal: Longitudinal, lateral: Lateral) -> None:
    _require_finite(case, "the longitudinal response", longitudinal, LONGITUDINAL_KEYS)
    _require_finite(case, "the lateral response", lateral, (*LATERAL_KEYS, *TAIL_KEYS))


def _unusual_note(case: Case, keys: tuple[str, ...]) -> str:
    """The plausibility warnings about ``keys``, which may well be why a mode fails (a
    per-degree C_mα makes the short period overdamped)."""
    found = plausibility.check({f"derivatives.{k}": _derivative(case, k) for k in keys})
    return "".join(f"; note: {w}" for w in found)


def _derivative(case: Case, key: str) -> float:
    name = key.replace("vertical_tail.", "") + ("_vt" if key.startswith("vertical_tail.") else "")
    return float(getattr(case.derivatives, name))


def _usual(case: Case, key: str) -> bool:
    return _derivative(case, key) in plausibility.USUAL_RANGES[key]


def _numbers(value: object, prefix: str = "") -> Iterator[tuple[str, float]]:
    if isinstance(value, bool):
        return
    if isinstance(value, (int, float)):
        yield prefix, float(value)
    elif dataclasses.is_dataclass(value):
        for f in dataclasses.fields(value):
            yield from _numbers(getattr(value, f.name), f"{prefix}.{f.name}".lstrip("."))


def _keys(names: tuple[str, ...]) -> str:
    return ", ".join(f"derivatives.{n}" for n in names)


@contextmanager
def extreme_inputs_as_case_errors(case: Case | None = None) -> Iterator[None]:
    """Overflow, division by zero or integrals outside their domain, met only with
    inputs far from any airplane: an input error, not a crash. With ``case``, the error
    names the keys whose values are suspect (:func:`extreme_input_keys`)."""
    try:
        yield
    except (ArithmeticError, IntegralDomainError) as exc:
        raise CaseError(
            f"the inputs give no finite answer ({exc}); check the magnitudes and units of "
            f"the aircraft, flight and derivative values",
            key=None if case is None else extreme_input_keys(case) or None,
        ) from None


SI_MAGNITUDES = (1e-4, 1e10)
"""Dimensional inputs in SI (m, m², kg, kg·m²) outside this window are far from any
airplane (a 0.1 mm chord, a 10⁷ t mass): named as suspects when the method overflows."""

MAX_SENSIBLE_ATTENUATION = 10.0
"""The paper's a is 0.8; beyond 10 the unsteady-lift attenuation e^(−a k) is a typo."""


def extreme_input_keys(case: Case) -> str:
    """The case keys whose values can make the method overflow: derivatives outside
    their usual range, attenuation factors above 10, and aircraft dimensions outside
    ``SI_MAGNITUDES``."""
    keys = [f"derivatives.{k}" for k in (*LONGITUDINAL_KEYS, *LATERAL_KEYS, *TAIL_KEYS)
            if not _usual(case, k)]  # fmt: skip
    tb = case.turbulence
    keys += [f"turbulence.attenuation.{plane}"
             for plane, a in (("vertical", tb.attenuation_vertical),
                              ("lateral", tb.attenuation_lateral))
             if a > MAX_SENSIBLE_ATTENUATION]  # fmt: skip
    ac = case.aircraft
    sized = [("aircraft", ac, ("mass_kg", "wing_area_m2", "mean_chord_m", "span_m",
                                "pitch_inertia_kgm2", "yaw_inertia_kgm2"))]  # fmt: skip
    if ac.vertical_tail is not None:
        tail = ("area_m2", "mean_chord_m", "arm_m", "yaw_radius_of_gyration_m")
        sized.append(("aircraft.vertical_tail", ac.vertical_tail, tail))
    lo, hi = SI_MAGNITUDES
    for prefix, block, names in sized:
        for name in names:
            if not lo <= abs(getattr(block, name)) <= hi:
                keys.append(f"{prefix}.{name.rsplit('_', 1)[0]}")  # the unit suffix off
    return ", ".join(keys)


def planes(case: Case, fl: Flight) -> tuple[Longitudinal, Lateral]:
    """Both planes of the method (Eqs. 5-23) at one flight condition."""
    s = setup_planes(case, fl)
    tb = case.turbulence
    longitudinal, lateral = planes_from_integrals(s, *integrals(s, tb.beta_max, tb.spectrum))
    _require_finite_responses(case, longitudinal, lateral)
    return longitudinal, lateral


def integrals(
    s: PlaneSetup, beta_max: float | None, spectrum: str = "von-karman"
) -> tuple[responses.ResponseIntegrals, responses.ResponseIntegrals]:
    """Eq. (19) for both modes of one condition, in one vectorised call."""
    R_n, R_y = responses.evaluate_integrals_many([s.short_period, s.flat_yaw], beta_max, spectrum)
    return R_n, R_y


def von_karman_reference(case: Case, s: PlaneSetup, U_sigma_mps: float) -> SpectrumReference | None:
    """For a Dryden case, the same condition with the von Kármán spectrum (Eq. 4), which
    the regulations' U_σ assumes; None for a von Kármán case."""
    if case.turbulence.spectrum == "von-karman":
        return None
    lo, la = planes_from_integrals(s, *integrals(s, case.turbulence.beta_max, "von-karman"))
    return SpectrumReference(
        spectrum="von-karman",
        A_bar_g_per_mps=lo.A_bar_g_per_mps,
        N0_n_per_s=lo.N0_per_s,
        A_bar_N_per_mps=la.A_bar_N_per_mps,
        N0_vt_per_s=la.N0_per_s,
        design_delta_n=lo.A_bar_g_per_mps * U_sigma_mps,
        design_Y_vt_N=la.A_bar_N_per_mps * U_sigma_mps,
    )


def planes_from_integrals(
    s: PlaneSetup, R_n: responses.ResponseIntegrals, R_y: responses.ResponseIntegrals
) -> tuple[Longitudinal, Lateral]:
    """Eqs. (20)-(23) for both planes, from integrals evaluated beforehand."""
    sp, fy = s.short_period, s.flat_yaw
    n = responses.response_from_integrals(sp, responses.load_factor_weight(sp), s.gain_n, R_n)
    y = responses.response_from_integrals(fy, s.C2**2, s.gain_y, R_y)
    longitudinal = Longitudinal(
        derivatives=s.long_d,
        **_mode_fields(sp),
        response_integrals=n.integrals,
        e_n=n.weight,
        gain_g_per_mps=n.gain,
        K_phi=n.K,
        A_bar_g_per_mps=n.A_bar,
        N0_per_s=n.N0_per_s,
        N0_untruncated_per_s=n.N0_untruncated_per_s,
        damped_frequency_rad_s=damped_frequency(sp),
    )
    lateral = Lateral(
        derivatives=s.lat_d,
        **_mode_fields(fy),
        C2=s.C2,
        response_integrals=y.integrals,
        gain_N_per_mps=y.gain,
        K_vt=y.K,
        A_bar_N_per_mps=y.A_bar,
        N0_per_s=y.N0_per_s,
        N0_untruncated_per_s=y.N0_untruncated_per_s,
        damped_frequency_rad_s=damped_frequency(fy),
    )
    return longitudinal, lateral


def damped_frequency(m: Mode) -> float | None:
    """ω_d = ω0 (1 − ζ²)^½ [rad/s], the frequency of the free oscillation; None for ζ ≥ 1,
    where the mode does not oscillate (the response integrals hold for any ζ ≤ 10)."""
    return m.omega0 * math.sqrt(1.0 - m.zeta**2) if m.zeta < 1.0 else None


# --------------------------------------------------------------------------------------
# Discrete gust, design values, Table 2, mission analysis
# --------------------------------------------------------------------------------------


def discrete_tail(case: Case) -> discrete.VerticalTail | None:
    """The vertical tail of the lateral discrete gust (14 CFR 23.443(c)); None without one."""
    vt = case.aircraft.vertical_tail
    if vt is None:
        return None
    return discrete.VerticalTail(
        vt.area_m2, vt.lift_curve_slope, vt.mean_chord_m, vt.arm_m, vt.yaw_radius_of_gyration_m
    )


def flight_profile(case: Case) -> design.FlightProfile | None:
    """The flight profile alleviation data of a basis that uses F_g (25.341(b)), else None."""
    reg = case.regulation
    basis = regulations.load_continuous_basis(reg.continuous)
    if not basis.uses_flight_profile:
        return None
    return design.FlightProfile(reg.R1, reg.R2, reg.Z_mo_m, reg.F_g)


def discrete_requirement(case: Case) -> DiscreteRequirement:
    """Whether the category requires the vertical and the tail gust at the speed point.

    14 CFR 23.333(c)(1): 50 fps at V_C and 25 fps at V_D for every Part 23 category, the
    66 fps at V_B for commuters only; 23.443: the tail gust at V_C, commuters also at V_B,
    V_D and V_F; Part 25 (far25-1965): V_B, V_C, V_D (categories.yaml). Without a category
    the gust is computed as the basis gives it.
    """
    sp, category = case.flight.speed_point, case.aircraft.category
    has_tail = case.aircraft.vertical_tail is not None
    if category is None:
        unknown = GustRequirement(
            None, "category not given", "aircraft.category not given: the basis' gust is used"
        )
        return DiscreteRequirement(None, unknown, unknown if has_tail else None)
    rules = regulations.load_category_rules(category)

    def requirement(rule: vn.SpeedPointRule) -> GustRequirement:
        ok = rule.requires(sp)
        return GustRequirement(ok, "required" if ok else NOT_REQUIRED, rule.source)

    tail = requirement(rules.tail_gust) if has_tail else None
    return DiscreteRequirement(category, requirement(rules.discrete_gust), tail)


def discrete_values(case: Case) -> DiscreteResults:
    """Pratt K_g values (Table 2) at the case's condition; the gusts the category does not
    require at this speed point are None ("not required for this category")."""
    ac, fl = case.aircraft, case.flight
    basis = regulations.load_discrete_basis(case.regulation.discrete)
    vt = ac.vertical_tail
    tail = discrete_tail(case)
    try:  # the regulation's altitude range: the one thing here the altitude decides
        discrete.derived_gust_velocity(basis, fl.speed_point, fl.altitude_m)
    except ValueError as exc:
        raise CaseError(str(exc), key="flight.altitude", value=f"{fl.altitude_m:.0f} m") from None
    try:
        g = discrete.discrete_gust(
            basis, fl.speed_point, fl.altitude_m, ac.mass_kg, ac.wing_area_m2,
            ac.mean_chord_m, case.derivatives.CL_alpha, fl.density_kgm3, fl.speed_mps, tail,
        )  # fmt: skip
    except ValueError as exc:  # a mass ratio or load that overflows
        raise CaseError(
            f"the inputs give no finite discrete-gust answer ({exc})",
            key="derivatives.CL_alpha, aircraft",
        ) from None
    requirement = discrete_requirement(case)
    vertical = requirement.delta_n.required is not False
    lateral = requirement.Y_vt is not None and requirement.Y_vt.required is not False
    row = basis.row(fl.speed_point)
    used = [row.U_de_low_mps]
    if fl.altitude_m > basis.altitude_low_m.value:
        used.append(row.U_de_high_mps)
    return DiscreteResults(
        basis=basis.name,
        citation=basis.citation,
        equivalent_airspeed_mps=discrete.equivalent_airspeed(fl.speed_mps, fl.density_kgm3),
        wing_loading_pa=ac.weight_N / ac.wing_area_m2,
        mu_g=g.mu_g,
        K_g=g.K_g,
        U_de_mps=g.U_de_mps if vertical or lateral else None,
        delta_n=g.delta_n if vertical else None,
        n_limit_pos=g.n_pos if vertical else None,
        n_limit_neg=g.n_neg if vertical else None,
        mu_gt=g.mu_gt,
        K_gt=g.K_gt,
        Y_vt_N=g.Y_vt_N if lateral else None,
        yaw_radius_of_gyration_m=None if vt is None else vt.yaw_radius_of_gyration_m,
        sources=_discrete_sources(basis, fl.speed_point, used) if vertical or lateral else (),
        requirement=requirement,
    )


def _discrete_sources(basis: discrete.DiscreteBasis, point: str, used: list) -> tuple[Source, ...]:
    """The U_de table values used, as the regulation prints them, each with its altitude
    band (a case above the constant band interpolates towards the 50,000 ft value)."""
    low_ft = basis.altitude_low_m.value / FT
    high_ft = basis.altitude_high_m.value / FT
    bands = (f"sea level to {low_ft:,.0f} ft", f"{high_ft:,.0f} ft")
    return tuple(
        Source(f"U_de {point}, {band} = {v.value / FT:.4g} fps EAS", v.source, v.status)
        for band, v in zip(bands, used, strict=False)
    )


def _altitude(altitude_m: float) -> str:
    """A table breakpoint's altitude as the regulation states it."""
    return "sea level" if altitude_m == 0 else f"{altitude_m / FT:,.0f} ft"


def _continuous_sources(point: str, details: dict) -> tuple[Source, ...]:
    """The U_σ table breakpoints used (U_σ at V_C against altitude), then the speed-point
    factor and the flight profile alleviation factor, as the regulation prints them."""
    used = details["breakpoints"]
    rows = [
        (f"U_sigma VC, {_altitude(bp.altitude_m)} = {bp.U_sigma_mps / FT:.4g} fps TAS",
         bp.source, bp.status)
        for bp in used
    ]  # fmt: skip
    rest = details["sources"][len(used) :]  # the factor's source, then F_g's (if used)
    if details["F_g"] is not None:
        rows.append(("F_g from Z_mo (F_gz = 1 − Z_mo/250,000 ft)", *rest.pop()))
    if rest:
        rows.append((f"U_sigma factor at {point} = {details['speed_factor']:g}", *rest.pop()))
    return tuple(Source(*row) for row in dict.fromkeys(rows))


def design_values(case: Case, lo: Longitudinal, la: Lateral) -> DesignResults:
    reg, fl = case.regulation, case.flight
    basis = regulations.load_continuous_basis(reg.continuous)
    try:
        U_sigma, details = design.turbulence_intensity(
            basis, fl.speed_point, fl.altitude_m, flight_profile(case), reg.supplementary_envelope
        )
    except ValueError as exc:
        raise CaseError(str(exc), key="flight.altitude", value=f"{fl.altitude_m:.0f} m") from None
    values = design.design_values(U_sigma, lo.A_bar_g_per_mps, la.A_bar_N_per_mps)
    return DesignResults(
        basis=basis.name,
        citation=basis.citation,
        envelope=details["envelope"],
        U_sigma_mps=values.U_sigma_mps,
        U_sigma_table_mps=details["U_sigma_table_mps"],
        speed_factor=details["speed_factor"],
        F_g=details["F_g"],
        delta_n=values.delta_n,
        n_limit_pos=values.n_limit_pos,
        n_limit_neg=values.n_limit_neg,
        Y_vt_N=values.Y_vt_N,  # type: ignore[arg-type]  (Ā_yVT is always given here)
        sources=_continuous_sources(fl.speed_point, details),
        applicability=continuous_applicability(case),
    )


def _ratio(a: float | None, b: float | None) -> float | None:
    return None if a is None or b is None else a / b


def _comparison(
    lo: Longitudinal,
    la: Lateral,
    disc: DiscreteResults,
    des: DesignResults,
    tuned: TunedGustResults | None,
) -> Comparison:
    return Comparison(
        K_phi=lo.K_phi,
        K_g=disc.K_g,
        K_vt=la.K_vt,
        K_gt=disc.K_gt,
        delta_n_continuous=des.delta_n,
        delta_n_discrete=disc.delta_n,
        delta_n_ratio=_ratio(des.delta_n, disc.delta_n),
        Y_vt_continuous_N=des.Y_vt_N,
        Y_vt_discrete_N=disc.Y_vt_N,
        Y_vt_ratio=_ratio(des.Y_vt_N, disc.Y_vt_N),
        remark=PEAK_VERSUS_RMS,
        delta_n_tuned=None if tuned is None else tuned.delta_n,
        delta_n_ratio_tuned=None if tuned is None else _ratio(des.delta_n, tuned.delta_n),
        Y_vt_tuned_N=None if tuned is None else tuned.Y_vt_N,
        Y_vt_ratio_tuned=None if tuned is None else _ratio(des.Y_vt_N, tuned.Y_vt_N),
    )


MISSION_BETA_MAX = (5.0, 10.0, 20.0, 50.0)
"""Truncations of R_6 at which the mission result is shown as well: N0 enters it."""


def segment_case(case: Case, i: int) -> Case:
    """The case as mission segment ``i`` flies it: its altitude (ISA), speed, and its own
    mass, inertias and derivatives where it gives them (Appendix G (c)(1))."""
    s = case.mission.segments[i]  # type: ignore[union-attr]
    ac = case.aircraft
    mass = ac.mass_kg if s.mass_kg is None else s.mass_kg
    Iyy = ac.pitch_inertia_kgm2 if s.pitch_inertia_kgm2 is None else s.pitch_inertia_kgm2
    Izz = ac.yaw_inertia_kgm2 if s.yaw_inertia_kgm2 is None else s.yaw_inertia_kgm2
    aircraft = dataclasses.replace(ac, mass_kg=mass, pitch_inertia_kgm2=Iyy, yaw_inertia_kgm2=Izz)
    flight = dataclasses.replace(
        case.flight, speed_mps=s.speed_mps, density_kgm3=s.density_kgm3,
        altitude_m=s.altitude_m, density_source="ISA", altitude_source="given",
    )  # fmt: skip
    derivatives = dataclasses.replace(case.derivatives, **dict(s.derivatives))
    return dataclasses.replace(case, aircraft=aircraft, flight=flight, derivatives=derivatives)


def _mission(case: Case) -> MissionResults | None:
    if case.mission is None:
        return None
    rows, setups = [], []
    for i, s in enumerate(case.mission.segments):
        seg = segment_case(case, i)
        try:
            setups.append(setup_planes(seg, seg.flight))
            lo, la = planes_from_integrals(
                setups[-1], *integrals(setups[-1], seg.turbulence.beta_max)
            )
        except CaseError as exc:
            raise CaseError(
                f"mission segment {s.name!r}: {exc.message}", key=f"mission.segments.{i}"
            ) from None
        rows.append(SegmentResults(
            s.name, s.time_fraction, s.altitude_m, s.speed_mps, s.density_kgm3,
            s.P1, s.b1_mps, s.P2, s.b2_mps,
            lo.A_bar_g_per_mps, lo.N0_per_s, la.A_bar_N_per_mps, la.N0_per_s,
            seg.aircraft.mass_kg, dict(s.derivatives),
        ))  # fmt: skip
    rate = case.mission.rate_per_hour
    dn, dy = _mission_loads(case, rows)
    return MissionResults(
        rate_per_hour=rate,
        segments=tuple(rows),
        delta_n=dn,
        n_limit_pos=1 + dn,
        n_limit_neg=1 - dn,
        Y_vt_N=dy,
        source="14 CFR 25 Appendix G (c); P1, b1, P2, b2 as given in the case file",
        beta_max_sensitivity=_mission_sensitivity(case, setups),
    )


def _mission_loads(case: Case, rows: list[SegmentResults]) -> tuple[float, float]:
    """Δn and Y_VT exceeded ``rate_per_hour`` times per hour (Appendix G (c)(3))."""
    assert case.mission is not None
    n_segments, y_segments = [], []
    for r in rows:
        for out, A, N0 in (
            (n_segments, r.A_bar_g_per_mps, r.N0_n_per_s),
            (y_segments, r.A_bar_N_per_mps, r.N0_vt_per_s),
        ):
            out.append(mission.MissionSegment(
                r.name, r.time_fraction, N0, A, r.P1, r.b1_mps, r.P2, r.b2_mps
            ))  # fmt: skip
    rate = case.mission.rate_per_hour
    return (
        mission.design_load_at_rate(n_segments, rate).increment,
        mission.design_load_at_rate(y_segments, rate).increment,
    )


def _mission_sensitivity(case: Case, setups: list[PlaneSetup]) -> tuple[MissionSensitivity, ...]:
    """The mission result with R_6 truncated at each of ``MISSION_BETA_MAX`` and untruncated
    (when the attenuation makes R_6 converge): Ā does not depend on β_max, N0 does."""
    tb = case.turbulence
    limits: list[float | None] = list(MISSION_BETA_MAX)
    if tb.attenuation_vertical > 0 and tb.attenuation_lateral > 0:
        limits.append(None)
    out = []
    for beta_max in limits:
        rows = []
        for s, setup in zip(case.mission.segments, setups, strict=True):  # type: ignore[union-attr]
            lo, la = planes_from_integrals(setup, *integrals(setup, beta_max))
            rows.append(SegmentResults(
                s.name, s.time_fraction, s.altitude_m, s.speed_mps, s.density_kgm3,
                s.P1, s.b1_mps, s.P2, s.b2_mps,
                lo.A_bar_g_per_mps, lo.N0_per_s, la.A_bar_N_per_mps, la.N0_per_s,
            ))  # fmt: skip
        dn, dy = _mission_loads(case, rows)
        out.append(MissionSensitivity(beta_max, dn, dy))
    return tuple(out)


def _check_convergence(case: Case) -> None:
    tb = case.turbulence
    if tb.beta_max is not None:
        return
    for plane, a in (("vertical", tb.attenuation_vertical), ("lateral", tb.attenuation_lateral)):
        if a == 0:
            raise CaseError(
                "R_6 diverges: with no attenuation (a = 0) and no truncation the integrand "
                "grows like β^(1/3), so N0 does not exist",
                key=f"turbulence.attenuation.{plane}, turbulence.beta_max",
                value={"attenuation": a, "beta_max": None},
                expected="attenuation > 0, or a finite beta_max",
            )


def _mode_fields(m: Mode) -> dict[str, float]:
    return {
        "omega0_rad_s": m.omega0,
        "zeta": m.zeta,
        "gamma": m.gamma,
        "k0": m.k0,
        "sk0": m.sk0,
        "ak0": m.ak0,
    }
