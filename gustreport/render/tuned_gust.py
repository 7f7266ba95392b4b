"""The tuned discrete gust section of the loads report (14 CFR 25.341(a)): the view, as
plain rows for ``templates/_tuned_gust.html.j2``, and its figures.

Called from :func:`gustreport.render.report.report_context` by one line; the figures are
added to the report's figure table after those already there, so they are numbered on.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

from gustreport.analysis.results import Results
from gustreport.charts.plan import TUNED_GUST_FIGURES
from gustreport.charts.units import SI, Presentation
from gustreport.render.document import chart, fmt

FIGURE_TEXTS = {
    "tuned_gradient": (
        "Tuned discrete gust: the design gust velocity U_ds(H) = U_ref F_g (H/350 ft)^(1/6), "
        "and the peak |Δn| and |Y_VT| for each gust gradient H evaluated (dots), both gust "
        "signs; the critical H is circled.",
        "Chart of the tuned discrete gust against the gust gradient H from 30 to 350 ft: the "
        "design gust velocity and the peak normal load factor increment and tail load for "
        "each gradient, the critical gradient marked.",
    ),
    "tuned_history": (
        "Responses to the positive tuned gust at the critical H (black) and two other "
        "gradients: Δn(t) under the vertical gust and Y_VT(t) under the lateral gust; time "
        "from the entry into the gust (the zero-phase unsteady-lift filter starts the "
        "response slightly before). The negative gust gives the mirror image.",
        "Time histories of the normal load factor increment and the vertical-tail side load "
        "under single 1 − cos gusts at the critical and two other gust gradients.",
    ),
    "vn_diagram": (
        "V-n diagram: manoeuvre envelope (solid), gust lines from n = 1 (thin) and the gust "
        "envelope (dashed) cut off at C_N,max, the flap envelope where V_F is given (dotted), "
        "the design speeds, and the case's condition with its discrete (squares) and "
        "continuous (circles) load factors.",
        "V-n diagram of load factor against equivalent airspeed: the manoeuvre envelope, the "
        "gust lines and gust envelope of the discrete basis, the design speeds and the "
        "case's condition.",
    ),
}
"""Caption and alternative text of each figure of these sections (the alternative text
says what the chart shows, for the tagged PDF)."""


def register_figures(
    figures: dict[str, dict[str, Any]], drawings: Mapping[str, Callable[[], str]]
) -> None:
    """Add ``drawings`` (``{name: draw}``) to the report's ``figures`` table, numbered
    after the last one, as :func:`gustreport.render.document.chart` makes them (inline
    SVG with its alternative text, and the same SVG as an ``<img alt>`` for the PDF)."""
    for name, draw in drawings.items():
        caption, alt = FIGURE_TEXTS[name]
        figures[name] = chart(draw, name, len(figures) + 1, caption, alt)


def tuned_gust_view(
    results: Results,
    figures: dict[str, dict[str, Any]],
    drawings: Mapping[str, Callable[[], str]],
    units: Presentation = SI,
) -> dict[str, Any] | None:
    """The rows of the tuned-gust section in the report's ``units``, or None when the case
    does not ask for it; its figures (``drawings``, by name) added to ``figures``."""
    t = results.tuned_gust
    if t is None:
        return None
    register_figures(figures, {name: drawings[name] for name in TUNED_GUST_FIGURES})
    fp = t.flight_profile
    speed = units.label("gust_velocity") + " EAS"
    profile = []
    if fp.R1 is not None and fp.R2 is not None:
        if fp.maximum_takeoff_kg is not None:
            weights = (fp.maximum_takeoff_kg, fp.maximum_landing_kg, fp.maximum_zero_fuel_kg)
            profile += [
                ("MTOW, MLW, MZFW", "the case's design weights",
                 ", ".join(units.number("mass", w, 6) for w in weights), units.label("mass")),
            ]  # fmt: skip
        profile += [
            ("R1", "MLW/MTOW", fmt(fp.R1, 6), "–"),
            ("R2", "MZFW/MTOW", fmt(fp.R2, 6), "–"),
            ("F_gz", "1 − Z_mo/250,000 ft", fmt(fp.F_gz, 6), "–"),
            ("F_gm", "(R2 tan(π R1/4))^½", fmt(fp.F_gm, 6), "–"),
            ("F_g at sea level", "½(F_gz + F_gm)", fmt(fp.F_g_sea_level, 6), "–"),
        ]
    else:
        profile.append(("F_g at sea level", "given in the case (flight profile alleviation)",
                        fmt(fp.F_g_sea_level, 6), "–"))  # fmt: skip
    profile += [
        ("Z_mo", "maximum operating altitude", units.number("length", fp.Z_mo_m, 6),
         units.label("length")),
        ("F_g at the case altitude h", "F_g0 + (1 − F_g0) h/Z_mo, 1 above Z_mo (25.341(a)(6))",
         fmt(fp.F_g, 6), "–"),
    ]  # fmt: skip
    U_ds = t.longitudinal.U_ds_mps
    intensity = [
        ("U_ref (table, V_B to V_C)", "25.341(a)(5)(i), linear in altitude",
         units.number("gust_velocity", t.U_ref_table_mps, 6), speed),
        (f"speed-point factor ({t.speed_point})", "1 from V_B to V_C, ½ at V_D (25.341(a)(5)(ii))",
         fmt(t.speed_factor, 3), "–"),
        ("U_ref", "", units.number("gust_velocity", t.U_ref_mps, 6), speed),
        ("U_ds(H)", "U_ref F_g (H/350 ft)^(1/6) (25.341(a)(4))",
         f"{units.number('gust_velocity', U_ds[0])} to {units.number('gust_velocity', U_ds[-1])}",
         speed),
        ("gust gradients H", f"{len(t.longitudinal.H_m)} (vertical), {len(t.lateral.H_m)} "
         f"(lateral) from {units.quantity('length', t.H_min_m)} to "
         f"{units.quantity('length', t.H_max_m)} (30 to 350 ft, 25.341(a)(3))", "", ""),
    ]  # fmt: skip
    design = [
        ("Δn_max (largest |Δn| over H, both signs)", fmt(t.delta_n), "g",
         f"H = {units.quantity('length', t.critical_H_longitudinal_m)}"),
        ("n = 1 + Δn_max", fmt(t.n_limit_pos), "g", ""),
        ("n = 1 − Δn_max", fmt(t.n_limit_neg), "g", ""),
        ("Y_VT,max (largest |Y_VT| over H, both signs)", units.number("force", t.Y_vt_N),
         units.label("force"), f"H = {units.quantity('length', t.critical_H_lateral_m)}"),
    ]  # fmt: skip
    return {
        "basis": t.basis,
        "citation": t.citation,
        "applicability": t.applicability,
        "method": t.method,
        "profile": [
            dict(zip(("symbol", "formula", "value", "unit"), r, strict=True)) for r in profile
        ],
        "intensity": [
            dict(zip(("symbol", "formula", "value", "unit"), r, strict=True)) for r in intensity
        ],
        "design": [
            dict(zip(("quantity", "value", "unit", "where"), r, strict=True)) for r in design
        ],
        "sources": [
            {"value": s.value, "source": s.source, "status": f"[{s.status}]"} for s in t.sources
        ],
    }
