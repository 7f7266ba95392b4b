"""The loads report of one case: the view (plain rows for the template, which does no
computing), the HTML for the browser and for the PDF, and the tagged PDF/A-3a.

- Templates: ``base.html.j2`` extended by ``report.html.j2``, which includes one template
  per part (``report/*.html.j2``). Every string from the case reaches the page through
  autoescaping; the only markup inserted unescaped is the packaged stylesheet and the
  chart SVG drawn by matplotlib from numbers.
- Units: every quantity in the case's presentation units (``report.units``: SI, US or
  both; :mod:`gustreport.charts.units`), one unit per quantity in tables and charts alike.
- Document control: the case's ``document`` block (number, revision, signatories,
  history, distribution, notice) on the title page and in every page's header; without
  it every page says "uncontrolled draft".
- Reproducible: with ``SOURCE_DATE_EPOCH`` set, the report date, the PDF dates and the
  attachment dates come from it; two runs give the same bytes.
"""

from __future__ import annotations

import datetime as dt
import re
from collections.abc import Callable
from pathlib import Path
from typing import Any

from gustreport.analysis.notices import CHART_BOX
from gustreport.analysis.results import Results
from gustreport.case import Case
from gustreport.charts.plan import CASE_FIGURES, report_drawings
from gustreport.charts.sizes import svg_size
from gustreport.charts.units import SI, Presentation, fmt
from gustreport.core.constants import FT, G0, RHO0
from gustreport.output.folder import (
    ENVELOPE_CSV,
    REPORT_HTML,
    REPORT_PDF,
    RESULTS_FILE,
    Verification,
)
from gustreport.output.serialize import results_yaml
from gustreport.render import summary
from gustreport.render.beside import Drawings
from gustreport.render.document import (
    DRAFT,
    chart,
    document_control,
    document_revision,
    environment,
    page_head,
    report_datetime,
)
from gustreport.render.figures import figure_texts
from gustreport.render.inputs import exact_number, input_row
from gustreport.render.paper import paper_sample, references
from gustreport.render.pdf import (
    YAML_MIME,
    case_file_bytes,
    render_archival_pdf,
    weasyprint_version,
)
from gustreport.render.tuned_gust import tuned_gust_view
from gustreport.render.vn import vn_view

SECTIONS = (
    ("identification", "Identification"),
    ("summary", "Summary: compliance matrix and design values"),
    ("inputs", "Inputs"),
    ("coefficients", "Intermediate coefficients"),
    ("response", "Response: Ā and N0"),
    ("discrete", "Discrete-gust comparison (Table 2)"),
    ("vn", "V-n diagram"),
    ("mission", "Mission analysis"),
    ("envelope", "Envelope of flight conditions"),
    ("paper", "Comparison with the paper's sample calculation"),
    ("method", "Method and assumptions"),
    ("verification", "Verification"),
    ("references", "References"),
)
"""Section ids and titles, in order; the optional ones (see :data:`OPTIONAL`) only when
there is something to show."""

OPTIONAL: dict[str, Callable[[Case, Results, Any], bool]] = {
    "vn": lambda case, results, verification: results.flight_envelope is not None,
    "mission": lambda case, results, verification: results.mission is not None,
    "envelope": lambda case, results, verification: case.envelope is not None,
    "paper": lambda case, results, verification: case.report.paper_sample,
    "verification": lambda case, results, verification: verification is not None,
}
"""When an optional section is shown: ``(case, results, verification) -> bool``."""

NOT_COMPUTED = "not computed"

KEYWORDS = [
    "gust loads",
    "continuous turbulence",
    "power spectral density",
    "von Karman",
    "discrete gust",
    "gustreport",
]


def shown_sections(case: Case, results: Results, verification: Any = None) -> list[tuple]:
    """``(id, title)`` of the sections this report shows, in order."""
    return [
        (sid, title)
        for sid, title in SECTIONS
        if sid not in OPTIONAL or OPTIONAL[sid](case, results, verification)
    ]


# --------------------------------------------------------------------------------------
# View: plain rows for the template
# --------------------------------------------------------------------------------------


def _row(symbol: str, lon: Any, lat: Any, unit: str, eq: str, digits: int = 4) -> dict:
    return {
        "symbol": symbol,
        "lon": lon if isinstance(lon, str) else fmt(lon, digits),
        "lat": lat if isinstance(lat, str) else fmt(lat, digits),
        "unit": unit,
        "eq": eq,
    }


def _coefficients(results: Results, units: Presentation) -> dict[str, list[dict]]:
    lo, la = results.longitudinal, results.lateral
    d, e = lo.derivatives, la.derivatives
    Rl, Rt = lo.response_integrals, la.response_integrals
    bmax = "∞" if Rl.beta_max is None else f"{Rl.beta_max:g}"
    plt, pl = "per_length_time", "per_length"

    def u(kind: str, value: float) -> str:
        return units.number(kind, value)

    derivatives = [
        _row("Z_w = −(qS/(mU)) C_Lα", d.Z_w, "", "1/s", "Eq. (5)"),
        _row("M_w = (qSc̄/(I_yy U)) C_mα", u(plt, d.M_w), "", units.label(plt), "Eq. (5)"),
        _row("M_ẇ = (qSc̄²/(2 I_yy U²)) C_mα̇", u(pl, d.M_wdot), "", units.label(pl), "Eq. (5)"),
        _row("M_q = (qSc̄²/(2 I_yy U)) C_mq", d.M_q, "", "1/s", "Eq. (5)"),
        _row("Y_v = ρUS C_yβ/(2m)", "", e.Y_v, "1/s", "Eq. (13)"),
        _row("N_v = ρUSb C_nβ/(2 I_zz)", "", u(plt, e.N_v), units.label(plt), "Eq. (13)"),
        _row("N_r = ρUSb² C_nr/(4 I_zz)", "", e.N_r, "1/s", "Eq. (13)"),
    ]
    modes = [
        _row("ω0 (undamped natural frequency)", lo.omega0_rad_s, la.omega0_rad_s, "rad/s",
             "Eq. (9); Eq. (15)"),
        _row("ζ (damping ratio)", lo.zeta, la.zeta, "–", "Eq. (9); Eq. (15)"),
        _row("ω_d = ω0 (1 − ζ²)^½ (damped frequency)", _damped(lo), _damped(la), "rad/s",
             "free oscillation"),
        _row("γ", lo.gamma, la.gamma, "–", "Eq. (9); Eq. (15)"),
        _row("k0 = c̄ω0/(2U) (reduced frequency)", lo.k0, la.k0, "–", "Eq. (16)"),
        _row("s k0 = Lω0/U (gust scale parameter)", lo.sk0, la.sk0, "–", "Eq. (16)"),
        _row("a k0 (unsteady-lift attenuation)", lo.ak0, la.ak0, "–", "Eq. (17)"),
        _row("e_n = 4ζ²(1 − 1/γ)²", lo.e_n, "", "–", "Eq. (20) (Eq. 18 misprint)"),
        _row("C_2 (tail load parameter)", "", la.C2, "–", "Eq. (22)"),
        _row("C_2²", "", la.C2**2, "–", "Eq. (22)"),
        _row("gain 2ζω0/(gγ) = ρUSC_Lα/(2W)", u("load_factor_per_gust", lo.gain_g_per_mps), "",
             units.label("load_factor_per_gust"), "Eq. (12)"),
        _row("gain qS(C_yβ)_VT/U", "", u("force_per_gust", la.gain_N_per_mps),
             units.label("force_per_gust"), "Eq. (15)"),
    ]  # fmt: skip
    integrals = [
        _row("R_β0", Rl.R0, Rt.R0, "–", "Eq. (19), to ∞"),
        _row("R_β2", Rl.R2, Rt.R2, "–", "Eq. (19), to ∞"),
        _row("R_β4", Rl.R4, Rt.R4, "–", "Eq. (19), to ∞"),
        _row(f"R_β6, truncated at β_max = {bmax}", Rl.R6, Rt.R6, "–", "Eq. (19), to β_max"),
        _row(
            "R_β6, untruncated",
            Rl.R6_untruncated if Rl.R6_untruncated is not None else "diverges",
            Rt.R6_untruncated if Rt.R6_untruncated is not None else "diverges",
            "–",
            "Eq. (19), to ∞",
        ),
        _row("K_Φ = (R_β4 + e_n R_β2)^½", lo.K_phi, "", "–", "Eq. (20); Table 2"),
        _row("K_VT = (R_β4 + C_2² R_β2)^½", "", la.K_vt, "–", "Eq. (22); Table 2"),
    ]
    return {"derivatives": derivatives, "modes": modes, "integrals": integrals}


def _response_rows(results: Results, units: Presentation) -> list[dict]:
    lo, la = results.longitudinal, results.lateral

    def untruncated(x: float | None) -> str:
        return "diverges (a = 0)" if x is None else fmt(x)

    rows = [
        {"symbol": "Ā_n", "value": units.number("load_factor_per_gust", lo.A_bar_g_per_mps),
         "unit": units.label("load_factor_per_gust"), "eq": "Eq. (20)",
         "formula": "Ā_n = |2ζω0/(gγ)| · K_Φ"},
        {"symbol": "N0_n", "value": fmt(lo.N0_per_s), "unit": "1/s", "eq": "Eq. (21)",
         "formula": "N0_n = (ω0/2π) [(R_β6 + e_n R_β4)/(R_β4 + e_n R_β2)]^½"},
        {"symbol": "N0_n with R_β6 untruncated", "value": untruncated(lo.N0_untruncated_per_s),
         "unit": "1/s", "eq": "Eq. (21)", "formula": "as above, R_β6 to ∞"},
        {"symbol": "Ā_yVT", "value": units.number("force_per_gust", la.A_bar_N_per_mps),
         "unit": units.label("force_per_gust"), "eq": "Eq. (22)",
         "formula": "Ā_yVT = |qS(C_yβ)_VT/U| · K_VT"},
        {"symbol": "N0_VT", "value": fmt(la.N0_per_s), "unit": "1/s", "eq": "Eq. (23)",
         "formula": "N0_VT = (ω0/2π) [(R_β6 + C_2² R_β4)/(R_β4 + C_2² R_β2)]^½"},
        {"symbol": "N0_VT with R_β6 untruncated", "value": untruncated(la.N0_untruncated_per_s),
         "unit": "1/s", "eq": "Eq. (23)", "formula": "as above, R_β6 to ∞"},
    ]  # fmt: skip
    return rows + _von_karman_rows(results, units)


def _damped(plane: Any) -> float | str:
    """The damped frequency, or why there is none (a mode at or beyond critical damping
    does not oscillate)."""
    w = plane.damped_frequency_rad_s
    return "none: ζ ≥ 1, no oscillation" if w is None else w


def _von_karman_rows(results: Results, units: Presentation) -> list[dict]:
    """For a Dryden case, the same quantities with the von Kármán spectrum (Eq. 4), which
    the regulations' U_σ assumes."""
    ref = results.von_karman_reference
    if ref is None:
        return []
    eq = "Eqs. (19)-(23) with Eq. (4)"
    return [
        {"symbol": "Ā_n, von Kármán spectrum", "eq": eq, "formula": "for comparison",
         "value": units.number("load_factor_per_gust", ref.A_bar_g_per_mps),
         "unit": units.label("load_factor_per_gust")},
        {"symbol": "N0_n, von Kármán spectrum", "value": fmt(ref.N0_n_per_s), "unit": "1/s",
         "eq": eq, "formula": "for comparison"},
        {"symbol": "Ā_yVT, von Kármán spectrum", "eq": eq, "formula": "for comparison",
         "value": units.number("force_per_gust", ref.A_bar_N_per_mps),
         "unit": units.label("force_per_gust")},
        {"symbol": "N0_VT, von Kármán spectrum", "value": fmt(ref.N0_vt_per_s), "unit": "1/s",
         "eq": eq, "formula": "for comparison"},
    ]  # fmt: skip


def _sources(results: Results, units: Presentation) -> list[dict]:
    """Regulation values used, with where they come from and their [V]/[C]/[R] tag (the
    value as the regulation prints it, with the report's units beside it)."""
    rows = []
    for block in (results.discrete, results.design):
        for src in block.sources:
            rows.append(
                {
                    "basis": block.basis,
                    "value": regulation_value_text(src.value, units),
                    "source": src.source,
                    "status": f"[{src.status}]",
                }
            )
    return rows


_SPEED_POINT = re.compile(r"\b(U_de|U_sigma) (V[BCD])\b")
_AT_POINT = re.compile(r"\bat (V[BCD])\b")
_FPS = re.compile(r"(\d+(?:\.\d+)?) fps\b")


def regulation_value_text(value: str, units: Presentation | None = None) -> str:
    """A regulation value as the results record it (``'U_de VC, sea level to 20,000 ft =
    50 fps'``) in the report's formula notation (``'U_de at V_C, ... = 50 ft/s'``, typeset
    by ``sym``); in ``units`` other than the regulation's, the converted value beside it
    (``'50 ft/s (15.24 m/s)'``)."""
    text = _SPEED_POINT.sub(lambda m: f"{m[1]} at V_{m[2][1]}", value)
    text = _AT_POINT.sub(lambda m: f"at V_{m[1][1]}", text)
    text = text.replace("U_sigma", "U_σ")

    def beside(m: re.Match[str]) -> str:
        printed = f"{m[1]} ft/s"
        if units is None or units.mode == "US":
            return printed
        return f"{printed} ({SI.quantity('gust_velocity', float(m[1]) * FT)})"

    return _FPS.sub(beside, text)


def _basis_details(results: Results, units: Presentation) -> list[dict]:
    d, c = results.discrete, results.design
    rows = []
    for label, obj, name, kind, suffix in (
        ("equivalent airspeed U_e (discrete gust)", d, "equivalent_airspeed_mps", "airspeed",
         " EAS"),
        ("wing loading W/S", d, "wing_loading_pa", "pressure", ""),
        ("yaw radius of gyration K (tail mass ratio)", d, "yaw_radius_of_gyration_m", "length",
         ""),
        ("derived gust velocity U_de", d, "U_de_mps", "gust_velocity", " EAS"),
        ("U_σ from the table (V_C)", c, "U_sigma_table_mps", "gust_velocity", " TAS"),
        ("speed-point factor on U_σ", c, "speed_factor", None, ""),
        ("flight profile alleviation factor F_g", c, "F_g", None, ""),
        ("design U_σ", c, "U_sigma_mps", "gust_velocity", " TAS"),
    ):  # fmt: skip
        v = getattr(obj, name)
        value = "not used" if v is None else (units.number(kind, v) if kind else fmt(v))
        unit = (units.label(kind) + suffix) if kind else "–"
        rows.append({"name": label, "value": value, "unit": unit})
    return rows


def _mission(results: Results, units: Presentation) -> dict | None:
    m = results.mission
    if m is None:
        return None
    segments = [
        {
            "name": s.name,
            "time_fraction": fmt(s.time_fraction, 3),
            "altitude": units.number("length", s.altitude_m),
            "speed": units.number("airspeed", s.speed_mps),
            "P1": fmt(s.P1, 3),
            "b1": units.number("gust_velocity", s.b1_mps, 3),
            "P2": fmt(s.P2, 3),
            "b2": units.number("gust_velocity", s.b2_mps, 3),
            "A_n": units.number("load_factor_per_gust", s.A_bar_g_per_mps),
            "N0_n": fmt(s.N0_n_per_s),
            "A_vt": units.number("force_per_gust", s.A_bar_N_per_mps),
            "N0_vt": fmt(s.N0_vt_per_s),
        }
        for s in m.segments
    ]
    return {
        "segments": segments,
        "rate_per_hour": exact_number(m.rate_per_hour),
        "delta_n": fmt(m.delta_n),
        "n_limit_pos": fmt(m.n_limit_pos),
        "n_limit_neg": fmt(m.n_limit_neg),
        "Y_vt": units.number("force", m.Y_vt_N),
        "source": m.source,
    }


INPUT_KINDS = {
    "m": "length",
    "m^2": "area",
    "kg": "mass",
    "N": "force",
    "kg*m^2": "inertia",
    "kg/m^3": "density",
    "m/s": "airspeed",
}
"""The kind of quantity of a case value, by its SI unit (gust velocities by key)."""


def input_kind(key: str, si_unit: str) -> str | None:
    """The kind of a case value: a gust velocity (``mission.segments.0.b1``) is not a
    flight speed, though both are m/s."""
    if si_unit == "m/s" and key.rsplit(".", 1)[-1] in ("b1", "b2"):
        return "gust_velocity"
    return INPUT_KINDS.get(si_unit)


def _inputs(case: Case, units: Presentation) -> list[dict]:
    return [input_row(item, input_kind(item.key, item.si_unit), units) for item in case.inputs]


def _derived_inputs(case: Case, results: Results, units: Presentation) -> list[dict]:
    f = results.flight
    tail = case.aircraft.vertical_tail
    q = units.quantity
    rows = [
        ("true airspeed U", "airspeed", f.speed_mps, "flight.speed"),
        ("equivalent airspeed U_e = U (ρ/ρ_0)^½", "airspeed", f.equivalent_airspeed_mps,
         f"ρ_0 = {q('density', RHO0)}"),
        ("density ρ", "density", f.density_kgm3, f.density_source),
        ("altitude (ISA pressure altitude)", "length", f.altitude_m, f.altitude_source),
        ("dynamic pressure q = ½ρU²", "pressure", f.dynamic_pressure_pa, "computed"),
        ("mass m", "mass", f.mass_kg, "given or W/g_0"),
        ("weight W = m g_0", "weight", f.weight_N, f"g_0 = {q('acceleration', G0, 6, trim=True)}"),
        ("scale of turbulence L", "length", case.turbulence.scale_m, "turbulence.scale"),
    ]  # fmt: skip
    if tail is not None:
        rows.append(
            (
                "yaw radius of gyration K",
                "length",
                tail.yaw_radius_of_gyration_m,
                "assumed: (I_zz/m)^½" if tail.radius_of_gyration_assumed else "given",
            )
        )
    out = [
        {"name": n, "value": units.number(k, v), "unit": units.label(k), "source": s}
        for n, k, v, s in rows
    ]
    out.insert(7, {"name": "speed point", "value": f.speed_point, "unit": "",
                   "source": "flight.speed_point"})  # fmt: skip
    return out


def _verification(found: Verification | None) -> dict | None:
    """The verification section's rows, or None when ``gustreport verify`` has not run;
    a verification of another revision is never shown (only the reason)."""
    if found is None:
        return None
    data = found.doc or {}
    fr = data.get("frequency_response") if isinstance(data.get("frequency_response"), dict) else {}
    mc = data.get("monte_carlo") if isinstance(data.get("monte_carlo"), dict) else {}
    fr_rows = [
        {"plane": plane, "value": fmt(fr.get(f"{plane}_max_rel_dev"))}
        for plane in ("longitudinal", "lateral")
    ]
    mc_rows = []
    for plane in ("longitudinal", "lateral"):
        m = mc.get(plane) if isinstance(mc.get(plane), dict) else {}
        mc_rows.append(
            {
                "plane": plane,
                "sigma_ratio": fmt(m.get("sigma_ratio")),
                "sigma_ratio_stderr": fmt(m.get("sigma_ratio_stderr"), 2),
                "N0_ratio": fmt(m.get("N0_ratio")),
                "N0_ratio_stderr": fmt(m.get("N0_ratio_stderr"), 2),
                "duration_s": fmt(m.get("duration_s")),
            }
        )
    return {"frequency_response": fr_rows, "monte_carlo": mc_rows, "error": found.error}


def _regulations(case: Case, results: Results) -> list[dict]:
    """The regulation bases used, cited as the results name them (else the case's names)."""
    return [
        {"role": role, "name": block.basis or name, "citation": block.citation}
        for role, block, name in (
            ("discrete gust", results.discrete, case.regulation.discrete),
            ("continuous turbulence", results.design, case.regulation.continuous),
        )
    ]


CHART_BOX_SYMBOLS = {"ak0": "a k0", "sk0": "s k0", "zeta": "ζ"}


def _chart_box(results: Results) -> list[dict]:
    """Whether each operating-point parameter lies inside the paper's charts."""
    out = []
    for plane in ("longitudinal", "lateral"):
        p = getattr(results, plane)
        for name in ("ak0", "sk0", "zeta"):
            lo, hi = CHART_BOX[name]
            v = getattr(p, name)
            out.append(
                {
                    "plane": plane,
                    "symbol": CHART_BOX_SYMBOLS[name],
                    "value": fmt(v),
                    "range": f"{lo:g} to {hi:g}",
                    "inside": lo <= v <= hi,
                }
            )
    return out


def late_revisions(case: Case, when: dt.datetime) -> list[str]:
    """A note for each revision of the document block (its date, its history) dated after
    the report's date ``when``: the report would predate its own revisions (a typing
    error in a date, or ``SOURCE_DATE_EPOCH`` set to an older date)."""
    d = case.document
    if d is None:
        return []
    dates = {h.revision: h.date for h in d.history}
    if d.date is not None:
        dates[d.revision] = d.date
    report = when.date()
    late = [f"revision {rev} ({date.isoformat()})" for rev, date in dates.items() if date > report]
    if not late:
        return []
    return [
        f"{' and '.join(late)} {'is' if len(late) == 1 else 'are'} dated after the report "
        f"date {report.isoformat()} (the rendering date, or the reproducible-build date "
        f"when one is set): check the document's dates"
    ]


def document_date_warnings(case: Case) -> tuple[str, ...]:
    """The console's warnings for a rendered report (see :func:`late_revisions`)."""
    return tuple(late_revisions(case, report_datetime()))


def _metadata(case: Case, results: Results, document: dict) -> dict:
    """Title, author and keywords of the page head and the PDF (document control, when
    the case has it)."""
    if document["controlled"]:
        title = (
            f"Gust loads report {document['number']} revision {document['revision']}: {case.title}"
        )
        authors = [s["name"] for s in document["signatories"] if s["function"] == "prepared"]
        keywords = [*KEYWORDS, case.id, document["number"], f"revision {document['revision']}"]
    else:
        title = f"Gust loads report ({DRAFT}): {case.title}"
        authors = []
        keywords = [*KEYWORDS, case.id, DRAFT]
    return {"title": title, "authors": authors, "keywords": keywords}


def _figures(
    case: Case, results: Results, units: Presentation, drawings: Drawings
) -> dict[str, dict]:
    texts = figure_texts(case, results, units)
    figures = {}
    for n, name in enumerate(CASE_FIGURES, start=1):
        text = texts[name]
        figures[name] = chart(drawings.source(name), name, n, text.caption, text.alt)
    return figures


def _envelope(case: Case, units: Presentation, first_figure: int) -> dict | None:
    """The envelope chapter (when the case has an envelope block), with its conditions
    as envelope.csv for the PDF's attachments."""
    if case.envelope is None:
        return None
    from gustreport.analysis.envelope import critical_document, evaluate_envelope
    from gustreport.output.serialize import csv_table
    from gustreport.render.envelope import envelope_view

    result = evaluate_envelope(case)
    view = envelope_view(case, result, critical_document(case, result), units, first_figure)
    return {**view, "csv": csv_table(result.rows.columns, result.rows).encode("utf-8")}


# --------------------------------------------------------------------------------------
# Rendering
# --------------------------------------------------------------------------------------


def report_context(
    case: Case,
    results: Results,
    verification: Verification | None,
    when: dt.datetime,
    drawings: Drawings | None = None,
) -> dict:
    """Everything the template shows, as plain values (case text stays plain text).

    ``drawings``: the charts (:func:`gustreport.charts.case.report_drawings` in the
    case's units, perhaps drawn beside, :mod:`gustreport.render.beside`); by default
    each is drawn here when the page first needs it.
    """
    units = Presentation(case.report.units)
    if drawings is None:
        drawings = Drawings(report_drawings(results, units))
    sources = {name: drawings.source(name) for name in drawings.plan}
    shown = _verification(verification)
    sections = [
        {"id": f"sec-{sid}", "key": sid, "number": i + 1, "title": title}
        for i, (sid, title) in enumerate(shown_sections(case, results, shown))
    ]
    figures = _figures(case, results, units, drawings)
    document = {**document_control(case, when), "date_notes": late_revisions(case, when)}
    meta = _metadata(case, results, document)
    found = summary.criteria(case, results)
    head = page_head(
        meta["title"],
        "Gust loads of a rigid airplane in continuous turbulence by the two-plane "
        "power-spectral method, with the discrete-gust comparison",
        meta["keywords"],
        f"{results.software.name} {results.software.version}",
        weasyprint_version(),
        when,
        authors=meta["authors"],
    )
    return {
        **head,
        "case": case,
        "r": results,
        "units": units,
        "document": document,
        "sections": {s["key"]: s for s in sections},
        "toc": sections,
        "figures": figures,
        "regulations": _regulations(case, results),
        "criteria": found,
        "summary_rows": summary.summary_rows(found, units),
        "gust_rows": summary.gust_rows(found, units),
        "compliance": summary.compliance_matrix(case, results, units),
        "table2": summary.table2(case, results, units),
        "coefficients": _coefficients(results, units),
        "response_rows": _response_rows(results, units),
        "comparison": {
            "delta_n_ratio": fmt(results.comparison.delta_n_ratio),
            "Y_vt_ratio": fmt(results.comparison.Y_vt_ratio),
            "remark": results.comparison.remark,
        },
        "sources": _sources(results, units),
        "basis_details": _basis_details(results, units),
        "mission": _mission(results, units),
        "tuned_gust": tuned_gust_view(results, figures, sources, units),  # adds its figures
        "vn": vn_view(results, figures, sources, units),  # adds its figure, numbered on
        "envelope": _envelope(case, units, len(figures) + 1),
        "paper": paper_sample(case, results),
        "references": references(case, results),
        "inputs": _inputs(case, units),
        "derived_inputs": _derived_inputs(case, results, units),
        "verification": shown,
        "chart_box": _chart_box(results),
        "beta_max": f"{results.longitudinal.response_integrals.beta_max:g}"
        if results.longitudinal.response_integrals.beta_max is not None
        else "∞ (no truncation)",
        "case_file": Path(case.source).name,
        "not_computed": NOT_COMPUTED,
        "speed_point": summary.speed_point,
        "g0": units.quantity("acceleration", G0, 6, trim=True),
        "rho0": units.quantity("density", RHO0, 4),
    }


def render_documents(
    case: Case,
    results: Results,
    verification: Verification | None,
    when: dt.datetime,
    for_pdf: tuple[bool, ...] = (False, True),
) -> list[str]:
    """The HTML report for the browser and/or for the PDF, from one context (charts once).

    ``for_pdf``: the same document with each chart as an ``<img>`` of the same SVG
    (``data:`` URI), the form WeasyPrint renders fastest.
    """
    return _pages(report_context(case, results, verification, when), for_pdf)


def _pages(context: dict, for_pdf: tuple[bool, ...]) -> list[str]:
    template = environment().get_template("report.html.j2")
    return [template.render(**_for(context, flag), for_pdf=flag) for flag in for_pdf]


def _for(context: dict, for_pdf: bool) -> dict:
    """The context of the PDF's page, or of the browser's: the HTML file is written by
    the templates alone, so only the PDF says it was rendered with WeasyPrint."""
    if for_pdf:
        return context
    return {
        **context,
        "renderer": f"its HTML templates (this file); the PDF by {context['renderer']}",
    }


def render_report(
    case: Case, results: Results, verification: Verification | None = None
) -> dict[str, bytes]:
    """``{"report.html": ..., "report.pdf": ...}`` for one case; writes nothing.

    ``verification``: the case folder's verification.yaml (see
    :meth:`gustreport.output.folder.OutputFolder.verification`); with it the report has a
    Verification section. The PDF carries the case file, results.yaml and, when the
    case has an envelope block, envelope.csv.
    """
    when = report_datetime()
    units = Presentation(case.report.units)
    # The charts drawn beside the PDF's layout where allowed (render/beside.py); the
    # browser's page, which holds them inline, is written once the PDF is done.
    drawings = Drawings(report_drawings(results, units), beside=True)
    try:
        return _report_files(case, results, verification, when, drawings)
    finally:
        drawings.close()


def _report_files(
    case: Case,
    results: Results,
    verification: Verification | None,
    when: dt.datetime,
    drawings: Drawings,
) -> dict[str, bytes]:
    context = report_context(case, results, verification, when, drawings)
    template = environment().get_template("report.html.j2")  # loaded once for both pages
    html_for_pdf = template.render(**context, for_pdf=True)
    data = [(results_yaml(results).encode("utf-8"), RESULTS_FILE,
             f"Results of case {case.id} (gustreport/results/v1)", YAML_MIME)]  # fmt: skip
    if context["envelope"] is not None:
        data.append((context["envelope"]["csv"], ENVELOPE_CSV,
                     f"Envelope conditions of case {case.id}", "text/csv"))  # fmt: skip
    pdf = render_archival_pdf(
        html_for_pdf,
        case,
        case_file_bytes(case),
        data,
        when,
        revision=document_revision(case),
        charts={name: f["draw"] for name, f in context["figures"].items() if f["draw"]},
        chart_sizes={name: size for name in drawings.plan if (size := svg_size(name))},
    )
    html = template.render(**_for(context, False), for_pdf=False)  # charts inline, all drawn
    return {REPORT_HTML: html.encode("utf-8"), REPORT_PDF: pdf}
