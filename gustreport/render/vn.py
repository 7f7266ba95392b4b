"""The V-n diagram section of the loads report (14 CFR 23.333(d), 25.333): the view, as
plain rows for ``templates/_vn_diagram.html.j2``, and its figure.

Called from :func:`gustreport.render.report.report_context` by one line.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

from gustreport.analysis.results import FlightEnvelopeResults, LoadFactorResults, Results
from gustreport.charts.units import SI, Presentation
from gustreport.render.document import fmt
from gustreport.render.tuned_gust import register_figures

SPEED_NAMES = {
    "VS1": "V_S1, 1-g stall speed, flaps retracted",
    "VA": "V_A, design manoeuvring speed",
    "VB": "V_B, design speed for maximum gust intensity",
    "VC": "V_C, design cruising speed",
    "VD": "V_D, design dive speed",
    "VF": "V_F, design flap speed",
    "VSF": "V_SF, stall speed with flaps extended",
}


def vn_view(
    results: Results,
    figures: dict[str, dict[str, Any]],
    drawings: Mapping[str, Callable[[], str]],
    units: Presentation = SI,
) -> dict[str, Any] | None:
    """The rows of the V-n section in the report's ``units``, or None when the case gives
    no flight_envelope; its figure (``drawings["vn_diagram"]``) added to ``figures``."""
    fe = results.flight_envelope
    if fe is None:
        return None
    register_figures(figures, {"vn_diagram": drawings["vn_diagram"]})
    return {
        "category": fe.category or "not given",
        "basis": fe.discrete_basis,
        "citation": fe.citation,
        "weight": _weight_rows(fe, units),
        "speed_unit": units.label("airspeed"),
        "gust_unit": units.label("gust_velocity"),
        "force_unit": units.label("force"),
        "speeds": _speed_rows(fe, units),
        "load_factors": _load_factor_rows(fe.load_factors),
        "gust_lines": _gust_line_rows(fe, units),
        "tail_loads": _tail_load_rows(fe, units),
        "tail_source": fe.tail_loads[0].source if fe.tail_loads else "",
        "checks": _minimum_speed_rows(fe, units),
        "governing": _governing_rows(fe, units),
        "checked": bool(fe.minimum_speeds),
        "speed_note": speed_note(results, units),
    }


def speed_note(results: Results, units: Presentation = SI) -> str | None:
    """Why the discrete-gust load at the flight's speed point differs from the V-n
    section's at the same point: the flight condition's U_e is not the flight envelope's
    design speed (the V-n tables are at the design speeds). None when they agree."""
    fe, fl, d = results.flight_envelope, results.flight, results.discrete
    if fe is None:
        return None
    point = fl.speed_point
    design = next((s.V_eas_mps for s in fe.speeds if s.name == point), None)
    if design is None or math.isclose(design, fl.equivalent_airspeed_mps, rel_tol=1e-9):
        return None
    name = f"V_{point[1:]}"
    text = (
        f"The tables and the figure of this section are at the flight envelope's design "
        f"speeds, {name} = {units.quantity('airspeed', design, 5)} EAS; the flight "
        f"condition of the summary and Table 2 is at U_e = "
        f"{units.quantity('airspeed', fl.equivalent_airspeed_mps, 5)} EAS (the case's flight "
        f"speed)."
    )
    line = next((g for g in fe.gust_lines if g.speed_point == point), None)
    tail = next((t for t in fe.tail_loads if t.speed_point == point), None)
    there, here = [], []
    if line is not None and d.n_limit_pos is not None:
        there.append(f"n = {fmt(d.n_limit_pos)}")
        here.append(f"n = {fmt(line.n_pos)}")
    if tail is not None and d.Y_vt_N is not None:
        there.append(f"Y_VT = {units.quantity('force', d.Y_vt_N)}")
        here.append(f"Y_VT = {units.quantity('force', tail.Y_vt_N)}")
    if not there:
        return text
    return (
        f"{text} The same discrete gust at {name} therefore gives {' and '.join(there)} "
        f"at U_e, and {' and '.join(here)} at {name} here."
    )


def _weight_rows(fe: FlightEnvelopeResults, units: Presentation) -> list[tuple[str, str, str]]:
    """Weight, wing loading and the coefficients of the gust lines."""
    return [
        ("mass (the case's)", units.number("mass", fe.mass_kg), units.label("mass")),
        (
            "wing loading W/S",
            units.number("pressure", fe.wing_loading_pa),
            units.label("pressure"),
        ),
        (
            f"W of 23.337 / 25.337 ({fe.limit_weight_source})",
            units.number("force", fe.limit_weight_N),
            units.label("force"),
        ),
        (f"C_N,max ({fe.CN_max_source})", fmt(fe.CN_max), "–"),
        (
            "C_N,min",
            "not given: negative stall line not drawn" if fe.CN_min is None else fmt(fe.CN_min),
            "–",
        ),
        ("C_Lα (gust lines)", fmt(fe.lift_slope_per_rad), "1/rad"),
        ("K_g (at the case's altitude)", fmt(fe.K_g), "–"),
    ]


def _speed_rows(fe: FlightEnvelopeResults, units: Presentation) -> list[dict[str, str]]:
    """The design speeds (EAS) with their sources."""
    return [
        {
            "name": SPEED_NAMES.get(s.name, s.name),
            "value": units.number("airspeed", s.V_eas_mps),
            "source": s.source,
        }
        for s in fe.speeds
    ]


def _load_factor_rows(lf: LoadFactorResults) -> list[tuple[str, str, str]]:
    """The category's limit manoeuvring load factors with their sources."""
    return [
        ("positive limit manoeuvring load factor n_1", fmt(lf.positive), lf.positive_source),
        (
            "negative limit manoeuvring load factor n_2 (to\u00a0V_C)",
            fmt(lf.negative),
            lf.negative_source,
        ),
        ("negative load factor at V_D", fmt(lf.negative_at_VD), lf.negative_at_VD_source),
        ("positive load factor, flaps extended", fmt(lf.flaps), lf.flaps_source),
    ]


def _gust_line_rows(fe: FlightEnvelopeResults, units: Presentation) -> list[dict[str, str]]:
    """Gust load factors n = 1 ± Δn at each speed point of the basis."""
    return [
        {
            "speed": g.speed_point,
            "V": units.number("airspeed", g.V_eas_mps),
            "U_de": units.number("gust_velocity", g.U_de_mps),
            "delta_n": fmt(g.delta_n),
            "n_pos": fmt(g.n_pos),
            "n_neg": fmt(g.n_neg),
            "source": g.source,
        }
        for g in fe.gust_lines
    ]


def _tail_load_rows(fe: FlightEnvelopeResults, units: Presentation) -> list[dict[str, str]]:
    """The vertical-tail gust loads at the basis's speed points."""
    return [
        {
            "speed": t.speed_point,
            "V": units.number("airspeed", t.V_eas_mps),
            "U_de": units.number("gust_velocity", t.U_de_mps),
            "Y_vt": units.number("force", t.Y_vt_N),
        }
        for t in fe.tail_loads
    ]


def _minimum_speed_rows(fe: FlightEnvelopeResults, units: Presentation) -> list[dict[str, str]]:
    """The design speeds against the minima of 23.335."""
    return [
        {
            "speed": c.speed,
            "V": units.number("airspeed", c.V_eas_mps),
            "minimum": units.number("airspeed", c.minimum_mps),
            "meets": "meets" if c.meets else "BELOW THE MINIMUM",
            "rule": c.rule,
            "source": c.source,
            "status": f"[{c.status}]",
        }
        for c in fe.minimum_speeds
    ]


def _governing_rows(fe: FlightEnvelopeResults, units: Presentation) -> list[dict[str, str]]:
    """Gust or manoeuvre: which governs at each speed, both signs."""
    return [
        {
            "speed": g.speed,
            "V": units.number("airspeed", g.V_eas_mps),
            "m_pos": fmt(g.manoeuvre_pos),
            "g_pos": fmt(g.gust_pos),
            "pos": g.governs_pos,
            "m_neg": "—" if g.manoeuvre_neg is None else fmt(g.manoeuvre_neg),
            "g_neg": fmt(g.gust_neg),
            "neg": g.governs_neg or "—",
        }
        for g in fe.governing
    ]
