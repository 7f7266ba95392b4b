"""The V-n diagram of one case (14 CFR 23.333(d), 25.333): ``results.flight_envelope``.

At the case's weight and altitude: the manoeuvre envelope (the category's limit load
factors of 23.337 / 25.337, or those the case gives, cut off at C_N,max and C_N,min), the
gust lines of the discrete basis (Pratt K_g, 23.341(c)) at the speed points the category
requires, linear between V_C and V_D (23.333(c)(2)(ii)) and cut off at C_N,max, the flap
envelope (23.345, 25.345), the design speeds against their minima (23.335, 23.345(b);
25.335) and, at each design speed, whether gust or manoeuvre sets the limit load factor.
The arrays the chart draws are kept in ``curves`` (not written to results.yaml).
"""

from __future__ import annotations

import math

import numpy as np

from gustreport import regulations
from gustreport.analysis.results import (
    DesignResults,
    DiscreteResults,
    EnvelopeCurves,
    EnvelopeSpeed,
    FlightEnvelopeResults,
    GoverningCase,
    GustLine,
    LoadFactorResults,
    SpeedCheck,
    TailGustLoad,
)
from gustreport.case import Case, FlightEnvelope
from gustreport.core import discrete, vn
from gustreport.core.constants import FT, KT

POINTS = 400
"""Speeds of the chart's curves (with the design speeds added exactly)."""

DEFAULT_FLAP_LOAD_FACTOR = 2.0
"""23.345(a)(1), 25.345(a)(1); used when no category says it."""


def flight_envelope_values(
    case: Case, disc: DiscreteResults, des: DesignResults
) -> tuple[FlightEnvelopeResults, list[str], list[str]]:
    """The V-n block, with warnings (speeds below their minima, load factors below the
    category's) and notices (values assumed at their minimum)."""
    fe, ac, fl = case.flight_envelope, case.aircraft, case.flight
    assert fe is not None
    warnings: list[str] = []
    notices: list[str] = []
    rules = None if ac.category is None else regulations.load_category_rules(ac.category)
    ws = ac.weight_N / ac.wing_area_m2
    W_limit, W_source = _limit_weight(case, rules is not None, notices)
    loads = _load_factors(fe, rules, W_limit, warnings)
    VS = vn.stall_speed(ws, fe.CN_max)
    VSF = None if fe.CN_max_flaps is None else vn.stall_speed(ws, fe.CN_max_flaps)
    VA = fe.VA
    if VA is None:
        VA = vn.minimum_manoeuvring_speed(VS, loads.positive, fe.VC)
        notices.append(
            f"flight_envelope.VA not given: V_A = V_S sqrt(n_1) = {VA / KT:.1f} kt EAS, its "
            f"minimum (23.335(c), 25.335(c))"
        )
    basis = regulations.load_discrete_basis(case.regulation.discrete)
    lines = _gust_lines(case, disc, rules, basis, _gust_speed_points(fe), ws)
    upper_lower = [(ln.V_eas_mps, ln.delta_n) for ln in lines if ln.speed_point != "VF"]
    V = _speed_grid(fe.VD, [VS, VA, fe.VB, fe.VC, fe.VD])
    m_up, m_lo = vn.manoeuvre_envelope(
        V, ws, fe.CN_max, fe.CN_min, loads.positive, loads.negative, loads.negative_at_VD,
        fe.VC, fe.VD,
    )  # fmt: skip
    g_up, g_lo = vn.gust_envelope(V, upper_lower, ws, fe.CN_max, fe.CN_min)
    curves = _curves(case, disc, rules, V, m_up, m_lo, g_up, g_lo, ws, loads.flaps)
    speeds = _speeds(fe, VS, VSF, VA)
    governing = _governing(speeds, ws, fe, loads, upper_lower)
    checks = _speed_checks(case, disc, rules, basis, fe, VS, VSF, VA, loads, W_limit, ws)
    for c in checks:
        if not c.meets:
            warnings.append(
                f"flight_envelope.{c.speed} = {c.V_eas_mps / KT:.1f} kt EAS is below its "
                f"minimum {c.minimum_mps / KT:.1f} kt ({c.rule}; {c.source})"
            )
    n_disc = None if disc.delta_n is None else (disc.n_limit_pos, disc.n_limit_neg)
    V_case = disc.equivalent_airspeed_mps
    notices.extend(_condition_off_design_speed(fe, fl.speed_point, V_case))
    result = FlightEnvelopeResults(
        category=ac.category,
        discrete_basis=basis.name,
        citation="14 CFR 23.333, 23.335, 23.337, 23.341(c), 23.345 (Part 23 before 2017); "
        "14 CFR 25.333, 25.335, 25.337, 25.345 (transport)",
        altitude_m=fl.altitude_m,
        mass_kg=ac.mass_kg,
        wing_loading_pa=ws,
        limit_weight_N=W_limit,
        limit_weight_source=W_source,
        CN_max=fe.CN_max,
        CN_max_source=fe.CN_max_source,
        CN_min=fe.CN_min,
        CN_max_flaps=fe.CN_max_flaps,
        lift_slope_per_rad=case.derivatives.CL_alpha,
        K_g=disc.K_g,
        speeds=speeds,
        load_factors=loads,
        gust_lines=tuple(lines),
        tail_loads=_tail_loads(case, disc, rules, basis),
        minimum_speeds=tuple(checks),
        governing=tuple(governing),
        condition_V_eas_mps=V_case,
        condition_n_discrete=n_disc,  # type: ignore[arg-type]
        condition_n_continuous=(des.n_limit_pos, des.n_limit_neg),
        curves=curves,
    )
    return result, warnings, notices


def _gust_speed_points(fe: FlightEnvelope) -> dict[str, float | None]:
    """The design speeds [m/s EAS] of the discrete gusts' speed points (V_B may be absent)."""
    return {"VB": fe.VB, "VC": fe.VC, "VD": fe.VD}


def _limit_weight(case: Case, category_given: bool, notices: list[str]) -> tuple[float, str]:
    """The design maximum take-off weight W of 23.337 / 25.337 and 23.335(a) [N], and
    where it comes from (the case's weight when aircraft.design_weights is not given)."""
    ac = case.aircraft
    if ac.design_weights is not None:
        W = ac.design_weights.maximum_takeoff_kg * ac.weight_N / ac.mass_kg
        return W, "aircraft.design_weights.maximum_takeoff"
    if category_given:
        notices.append(
            "flight_envelope: the design maximum take-off weight of 23.337 / 25.337 and "
            "23.335(a) is taken as the case's weight (aircraft.design_weights not given)"
        )
    return ac.weight_N, "the case's weight (aircraft.design_weights not given)"


def _condition_off_design_speed(
    fe: FlightEnvelope, speed_point: str, V_case_mps: float
) -> list[str]:
    """A notice when the case flies its speed point at another speed than the envelope's
    design speed of that name (more than 1 % apart, EAS)."""
    design_speed = _gust_speed_points(fe).get(speed_point)
    if design_speed is None or abs(V_case_mps / design_speed - 1) <= 0.01:
        return []
    return [
        f"the case's condition ({speed_point}, {V_case_mps / KT:.1f} kt EAS) is not at the "
        f"envelope's {speed_point} = {design_speed / KT:.1f} kt EAS"
    ]


def _load_factors(
    fe: FlightEnvelope, rules: vn.CategoryRules | None, W_limit: float, warnings: list[str]
) -> LoadFactorResults:
    """The design's limit load factors: as given (checked against the category's minima),
    else the minima of 23.337 / 25.337."""
    if rules is None:
        assert fe.n_positive is not None and fe.n_negative is not None  # case/build.py
        return LoadFactorResults(
            fe.n_positive, "given", fe.n_negative, "given",
            0.0, "assumed 0 at V_D (aircraft.category not given)",
            fe.n_flaps or DEFAULT_FLAP_LOAD_FACTOR,
            "given" if fe.n_flaps else "assumed 2.0 (23.345(a)(1), 25.345(a)(1))",
        )  # fmt: skip
    m = rules.manoeuvre
    n1_min, n2_min = vn.limit_manoeuvre_load_factors(m, W_limit)
    n1, n2 = fe.n_positive, fe.n_negative
    if n1 is not None and n1 < n1_min - 1e-12:
        warnings.append(
            f"flight_envelope.load_factors.positive = {n1:g} is below the {rules.name} "
            f"category's minimum {n1_min:.4g} ({m.positive_source})"
        )
    if n2 is not None and n2 > n2_min + 1e-12:
        warnings.append(
            f"flight_envelope.load_factors.negative = {n2:g} is above the {rules.name} "
            f"category's minimum {n2_min:.4g} ({m.negative_source})"
        )
    flaps = rules.flaps.load_factor
    return LoadFactorResults(
        positive=n1 if n1 is not None else n1_min,
        positive_source="given" if n1 is not None else f"minimum, {m.positive_source}",
        negative=n2 if n2 is not None else n2_min,
        negative_source="given" if n2 is not None else f"minimum, {m.negative_source}",
        negative_at_VD=m.negative_at_VD.value,
        negative_at_VD_source=m.negative_at_VD.source,
        flaps=fe.n_flaps if fe.n_flaps is not None else flaps.value,
        flaps_source="given" if fe.n_flaps is not None else flaps.source,
    )


def _gust_lines(
    case: Case,
    disc: DiscreteResults,
    rules: vn.CategoryRules | None,
    basis: discrete.DiscreteBasis,
    speeds: dict[str, float | None],
    ws: float,
) -> list[GustLine]:
    """The gust lines of the discrete basis at the speed points the category requires."""
    fe = case.flight_envelope
    assert fe is not None
    a = case.derivatives.CL_alpha
    lines = []
    for sp, V in speeds.items():
        if V is None or (rules is not None and not rules.discrete_gust.requires(sp)):
            continue
        U = discrete.derived_gust_velocity(basis, sp, case.flight.altitude_m)
        lines.append(_line(sp, V, U, disc.K_g, a, ws, fe.CN_max, fe.CN_min, basis.name))
    if fe.VF is not None and fe.CN_max_flaps is not None:
        U_f = rules.flaps.U_de_mps.value if rules is not None else 25 * FT
        src = rules.flaps.U_de_mps.source if rules is not None else "23.345(a)(2), 25 fps"
        lines.append(_line("VF", fe.VF, U_f, disc.K_g, a, ws, fe.CN_max_flaps, None, src))
    return lines


def _tail_loads(
    case: Case,
    disc: DiscreteResults,
    rules: vn.CategoryRules | None,
    basis: discrete.DiscreteBasis,
) -> tuple[TailGustLoad, ...]:
    """23.443(c) at the category's tail-gust speed points the envelope gives: V_C (23.443(a));
    commuters also V_B, V_D and V_F with the flap gust of 23.345 (23.443(b))."""
    fe, tail = case.flight_envelope, case.aircraft.vertical_tail
    assert fe is not None
    if tail is None or disc.K_gt is None:
        return ()
    points = ("VC",) if rules is None else rules.tail_gust.speed_points
    source = "23.443(a)" if rules is None else rules.tail_gust.source
    out = []
    for sp in points:
        V = getattr(fe, sp)
        if V is None:
            continue
        if sp == "VF":
            U = rules.flaps.U_de_mps.value if rules is not None else 25 * FT
        else:
            U = discrete.derived_gust_velocity(basis, sp, case.flight.altitude_m)
        Y = discrete.tail_load(disc.K_gt, U, V, tail.lift_curve_slope, tail.area_m2)
        out.append(TailGustLoad(sp, V, U, Y, source))
    return tuple(out)


def _line(
    sp: str, V: float, U: float, K_g: float, a: float, ws: float, CN: float,
    CN_min: float | None, source: str,
) -> GustLine:  # fmt: skip
    dn = float(vn.gust_load_factor_increment(V, U, K_g, a, ws))
    stall = float(vn.stall_load_factor(V, ws, CN))
    low = 1 - dn if CN_min is None else max(1 - dn, float(vn.stall_load_factor(V, ws, CN_min)))
    return GustLine(sp, V, U, dn, min(1 + dn, stall), low, source)


def _speed_grid(VD: float, marks: list[float | None]) -> np.ndarray:
    V = np.linspace(0.0, VD, POINTS)
    extra = [m for m in marks if m is not None and 0 < m <= VD]
    return np.unique(np.concatenate([V, extra]))


def _curves(
    case: Case,
    disc: DiscreteResults,
    rules: vn.CategoryRules | None,
    V: np.ndarray,
    m_up: np.ndarray,
    m_lo: np.ndarray,
    g_up: np.ndarray,
    g_lo: np.ndarray,
    ws: float,
    n_flaps: float,
) -> EnvelopeCurves:
    fe = case.flight_envelope
    assert fe is not None
    Vf = np.array([])
    f_up = f_gu = f_gl = np.array([])
    if fe.VF is not None and fe.CN_max_flaps is not None:
        Vf = np.linspace(0.0, fe.VF, POINTS // 2)
        stall = vn.stall_load_factor(Vf, ws, fe.CN_max_flaps)
        f_up = np.minimum(stall, n_flaps)
        U_f = rules.flaps.U_de_mps.value if rules is not None else 25 * FT
        dn = vn.gust_load_factor_increment(Vf, U_f, disc.K_g, case.derivatives.CL_alpha, ws)
        f_gu, f_gl = np.minimum(1 + dn, stall), 1 - dn

    def t(x: np.ndarray) -> tuple[float, ...]:
        return tuple(float(v) for v in x)

    return EnvelopeCurves(
        t(V), t(m_up), t(m_lo), t(g_up), t(g_lo), t(Vf), t(f_up), t(f_gu), t(f_gl)
    )


def _speeds(
    fe: FlightEnvelope, VS: float, VSF: float | None, VA: float
) -> tuple[EnvelopeSpeed, ...]:
    out = [EnvelopeSpeed("VS1", VS, "given" if fe.CN_max_source != "given" else "from CN_max")]
    out.append(EnvelopeSpeed("VA", VA, "given" if fe.VA is not None else "minimum, V_S sqrt(n_1)"))
    for name in ("VB", "VC", "VD", "VF"):
        V = getattr(fe, name)
        if V is not None:
            out.append(EnvelopeSpeed(name, V, "given"))
    if VSF is not None:
        out.append(EnvelopeSpeed("VSF", VSF, "from the flap C_N,max"))
    return tuple(out)


def _governing(
    speeds: tuple[EnvelopeSpeed, ...],
    ws: float,
    fe: FlightEnvelope,
    loads: LoadFactorResults,
    points: list[tuple[float, float]],
) -> list[GoverningCase]:
    """At V_A, V_B, V_C, V_D: the manoeuvre and gust load factors on the envelope and which
    is the larger (in magnitude, each sign)."""
    out = []
    for s in speeds:
        if s.name not in ("VA", "VB", "VC", "VD"):
            continue
        V = np.array([s.V_eas_mps])
        m_up, m_lo = vn.manoeuvre_envelope(
            V, ws, fe.CN_max, fe.CN_min, loads.positive, loads.negative, loads.negative_at_VD,
            fe.VC, fe.VD,
        )  # fmt: skip
        g_up, g_lo = vn.gust_envelope(V, points, ws, fe.CN_max, fe.CN_min)
        mp, gp, gl = float(m_up[0]), float(g_up[0]), float(g_lo[0])
        ml = None if math.isnan(m_lo[0]) else float(m_lo[0])
        out.append(
            GoverningCase(
                s.name, s.V_eas_mps, mp, gp, _which(mp, gp),
                ml, gl, None if ml is None else _which(-ml, -gl),
            )
        )  # fmt: skip
    return out


def _which(manoeuvre: float, gust: float) -> str:
    if math.isclose(manoeuvre, gust, rel_tol=1e-9, abs_tol=1e-12):
        return "both"
    return "gust" if gust > manoeuvre else "manoeuvre"


def _speed_checks(
    case: Case, disc: DiscreteResults, rules: vn.CategoryRules | None,
    basis: discrete.DiscreteBasis, fe: FlightEnvelope, VS: float, VSF: float | None,
    VA: float, loads: LoadFactorResults, W_limit: float, ws: float,
) -> list[SpeedCheck]:  # fmt: skip
    """Each design speed against its minimum (23.335, 23.345(b); 25.335)."""
    if rules is None:
        return []
    ds = rules.design_speeds
    out = []
    ws_limit = W_limit / case.aircraft.wing_area_m2
    VC_min = vn.minimum_cruise_speed(ds, ws_limit)
    if VC_min is not None:
        src = ds.source("VC") or ("", "R")
        out.append(SpeedCheck("VC", fe.VC, VC_min, VC_min * (1 - 1e-12) <= fe.VC,
                              "V_C >= k sqrt(W/S) kt, W/S at the design maximum take-off weight",
                              *src))  # fmt: skip
    VD_min = vn.minimum_dive_speed(ds, fe.VC, VC_min, ws_limit)
    if VD_min is not None:
        src = ds.source("VD") or ("", "R")
        rule = "V_D >= 1.25 V_C" + ("" if VC_min is None else " and >= k V_C,min")
        out.append(SpeedCheck("VD", fe.VD, VD_min, VD_min * (1 - 1e-12) <= fe.VD, rule, *src))
    src = ds.source("VA") or ("", "R")
    VA_min = vn.minimum_manoeuvring_speed(VS, loads.positive, fe.VC)
    out.append(SpeedCheck("VA", VA, VA_min, VA_min * (1 - 1e-12) <= VA,
                          "V_A >= V_S sqrt(n_1), need not exceed V_C", *src))  # fmt: skip
    if fe.VB is not None and ds.source("VB") is not None and rules.discrete_gust.requires("VB"):
        U_B = discrete.derived_gust_velocity(basis, "VB", case.flight.altitude_m)
        a = case.derivatives.CL_alpha
        n_g = 1 + float(vn.gust_load_factor_increment(
            fe.VC, discrete.derived_gust_velocity(basis, "VC", case.flight.altitude_m),
            disc.K_g, a, ws,
        ))  # fmt: skip
        VB_min = vn.minimum_gust_speed(VS, fe.CN_max, ws, U_B, disc.K_g, a, n_g, fe.VC)
        out.append(SpeedCheck("VB", fe.VB, VB_min, VB_min * (1 - 1e-12) <= fe.VB,
                              "V_B >= the lesser of the C_N,max/gust-line intersection and "
                              "V_S1 sqrt(n_g); need not exceed V_C", *ds.source("VB")))  # fmt: skip
    if fe.VF is not None:
        VF_min = vn.minimum_flap_speed(rules.flaps, VS, VSF)
        if VF_min is not None:
            meets = VF_min * (1 - 1e-12) <= fe.VF
            f = rules.flaps
            out.append(
                SpeedCheck("VF", fe.VF, VF_min, meets, "V_F minimum", f.VF_source, f.VF_status)
            )
    return out


__all__ = ["flight_envelope_values"]
