"""The envelope of flight conditions: its critical conditions and the chart of Δn and
Y_VT over altitude and speed, continuous beside discrete, the failed conditions, the
warnings and notices. One view serves both the envelope chapter of the case report and
the standalone envelope report (HTML and PDF/A-3a with the case file and envelope.csv
attached; for a large envelope the summary, envelope.yaml, instead: the report names the
tables and their sha256)."""

from __future__ import annotations

import datetime as dt
from typing import Any

import numpy as np

from gustreport.analysis.envelope import EnvelopeResult
from gustreport.case import Case
from gustreport.charts.envelope import envelope_figure
from gustreport.charts.svg import figure_svg
from gustreport.charts.units import Presentation
from gustreport.output.folder import ENVELOPE_CSV, ENVELOPE_HTML, ENVELOPE_PDF, ENVELOPE_YAML
from gustreport.render.document import (
    chart,
    document_control,
    document_revision,
    environment,
    page_head,
    report_datetime,
)
from gustreport.render.figures import envelope_figure_text
from gustreport.render.pdf import (
    YAML_MIME,
    case_file_bytes,
    render_archival_pdf,
    weasyprint_version,
)
from gustreport.render.summary import speed_point
from gustreport.version import __version__

FAILED_SHOWN = 50
"""Failed conditions listed in the report (all are rows of envelope.csv)."""

CRITICAL_NAMES = {
    "design_delta_n": ("continuous turbulence Δn = Ā_n U_σ", None),
    "design_Y_vt_N": ("continuous turbulence Y_VT = Ā_yVT U_σ", "force"),
    "discrete_delta_n": ("discrete gust Δn (K_g)", None),
    "discrete_Y_vt_N": ("discrete gust tail load Y_VT (K_gt)", "force"),
    "tuned_delta_n": ("tuned discrete gust Δn (25.341(a))", None),
    "tuned_Y_vt_N": ("tuned discrete gust tail load Y_VT (25.341(a))", "force"),
}
"""The envelope's critical design values (keys of ``analysis.envelope.CRITICAL``): the
report's name and kind of quantity (None: a load factor in g)."""


def _airspeed(case: Case, condition: dict[str, Any], units: Presentation) -> str:
    """The condition's airspeed as the case's envelope gives it (EAS or TAS): one
    reference per row."""
    given = case.envelope.speeds if case.envelope is not None else ()
    tas = any(s.speed_point == condition["speed_point"] and s.speed_tas_mps is not None
              for s in given)  # fmt: skip
    if tas:
        return f"{units.quantity('airspeed', condition['speed_tas_mps'])} TAS"
    return f"{units.quantity('airspeed', condition['speed_eas_mps'])} EAS"


def envelope_view(
    case: Case,
    result: EnvelopeResult,
    doc: dict[str, Any],
    units: Presentation,
    figure_number: int,
    attached: str = ENVELOPE_CSV,
) -> dict[str, Any]:
    """The critical conditions (formatted in ``units``), the chart, the failed conditions,
    warnings and notices, and which table the PDF carries, for a template."""
    critical = []
    for key, item in doc["critical"].items():
        name, kind = CRITICAL_NAMES.get(key, (item["description"], None))
        c = item["condition"]
        if "critical_H_m" in item:  # a tuned gust: its gust gradient
            name += f", critical H = {units.quantity('length', item['critical_H_m'], 3)}"
        critical.append(
            {
                "name": name,
                "value": units.quantity(kind, item["value"]) if kind else f"{item['value']:.4g}",
                "altitude": units.quantity("length", c["altitude_m"], 5),
                "speed_point": speed_point(c["speed_point"]),
                "airspeed": _airspeed(case, c, units),
                "mass": units.quantity("mass", c["mass_kg"]),
                "loading": c["loading"],
            }
        )
    points = sorted(set(result.rows.speed_points))  # the codes name each speed point once
    tuned = doc.get("tuned_gust")
    text = envelope_figure_text(units, points, tuned=bool(tuned and tuned["computed"]))
    svg = figure_svg(envelope_figure(result.rows, units), "fig-envelope", standalone=False)
    return {
        "conditions": doc["conditions"],
        "critical": critical,
        "figure": chart(svg, "envelope", figure_number, text.caption, text.alt),
        "continuous_basis": case.regulation.continuous,
        "discrete_basis": case.regulation.discrete,
        "spectrum": case.turbulence.spectrum,
        "failed": doc.get("failed", 0),
        "failed_rows": [
            {
                "index": row["index"],
                "altitude": units.quantity("length", row["altitude_m"], 5),
                "speed_point": speed_point(row["speed_point"]),
                "mass": units.quantity("mass", row["mass_kg"]),
                "loading": row["loading"],
                "reason": row["reason"],
            }
            for row in result.failed_rows[:FAILED_SHOWN]
        ],
        "failed_shown": FAILED_SHOWN,
        "warnings": list(result.warnings),
        "notices": list(result.notices),
        "tuned_gust": _tuned_gust_view(result, tuned, units),
        "tables": [(name, t["sha256"]) for name, t in doc.get("tables", {}).items()],
        "attached": attached,
        "summary_only": attached == ENVELOPE_YAML,
    }


def _tuned_gust_view(
    result: EnvelopeResult, tuned: dict[str, Any] | None, units: Presentation
) -> dict[str, Any] | None:
    """The tuned-gust paragraph: basis, applicability, how many conditions have values,
    the range of the critical gust gradients, the conditions without values."""
    if tuned is None:
        return None
    rows = result.rows
    ranges = {}
    for plane, column in (("longitudinal", "tuned_critical_H_longitudinal_m"),
                          ("lateral", "tuned_critical_H_lateral_m")):  # fmt: skip
        H = rows.column(column)
        H = H[np.isfinite(H)]
        ranges[plane] = (
            (
                units.quantity("length", float(H.min()), 3),
                units.quantity("length", float(H.max()), 3),
            )
            if H.size
            else None
        )
    return {
        "basis": tuned["basis"],
        "applicability": tuned["applicability"],
        "computed": tuned["computed"],
        "without_values": tuned["without_values"],
        "H_min": units.quantity("length", tuned["H_min_m"], 3),
        "H_max": units.quantity("length", tuned["H_max_m"], 3),
        "critical_H": ranges,
        "groups": _reason_groups(result, units),
    }


def _reason_groups(result: EnvelopeResult, units: Presentation) -> list[dict[str, Any]]:
    """The conditions without tuned-gust values grouped by their reason (the same reason
    repeats for every condition at an altitude): the conditions as index ranges, their
    altitudes, the reason; at most :data:`FAILED_SHOWN` groups."""
    rows = result.rows
    by_reason: dict[str, list[int]] = {}
    for i in sorted(rows.tuned_reasons):
        by_reason.setdefault(rows.tuned_reasons[i], []).append(i)
    altitude = rows.column("altitude_m")
    groups = []
    for reason, indices in list(by_reason.items())[:FAILED_SHOWN]:
        heights = sorted({float(altitude[i]) for i in indices})
        shown = ", ".join(units.quantity("length", h, 5) for h in heights[:6])
        groups.append(
            {
                "count": len(indices),
                "conditions": _ranges(indices),
                "altitudes": shown + (", …" if len(heights) > 6 else ""),
                "reason": reason,
            }
        )
    return groups


def _ranges(indices: list[int]) -> str:
    """Sorted condition indices as ranges.

    >>> _ranges([0, 1, 2, 5, 7, 8])
    '0–2, 5, 7–8'
    """
    parts, start = [], indices[0]
    for previous, following in zip(indices, [*indices[1:], None], strict=True):
        if following is None or following != previous + 1:  # a range ends at ``previous``
            parts.append(f"{start}–{previous}" if previous > start else f"{start}")
            start = following  # type: ignore[assignment]
    return ", ".join(parts)


def envelope_html(
    case: Case, result: EnvelopeResult, doc: dict[str, Any], when: dt.datetime,
    for_pdf: tuple[bool, ...] = (False,), attached: str = ENVELOPE_CSV,
) -> list[str]:  # fmt: skip
    """Self-contained HTML pages of the critical conditions and the envelope chart: for
    the browser and/or (``for_pdf``) for the PDF, from one view (the chart drawn once)."""
    template = environment().get_template("envelope.html.j2")
    units = Presentation(case.report.units)
    context = {
        **page_head(
            f"Envelope sweep: {case.title}",
            "Envelope of gust design values over altitude, speed, mass and loading",
            ["gust loads", "envelope", "gustreport", case.id],
            f"gustreport {__version__}",
            weasyprint_version(),
            when,
        ),
        "case": case,
        "units": units,
        "document": document_control(case, when),
        "envelope": envelope_view(case, result, doc, units, 1, attached),
    }
    return [template.render(**context, for_pdf=flag) for flag in for_pdf]


def render_envelope(
    case: Case,
    result: EnvelopeResult,
    doc: dict[str, Any],
    table: bytes,
    table_name: str = ENVELOPE_CSV,
) -> dict[str, bytes]:
    """``{"envelope.html": ..., "envelope.pdf": ...}``; ``table`` is the file attached to
    the PDF under ``table_name``: envelope.csv, or for a large envelope the summary
    envelope.yaml. Writes nothing."""
    when = report_datetime()
    html, html_for_pdf = envelope_html(
        case, result, doc, when, for_pdf=(False, True), attached=table_name
    )
    if table_name == ENVELOPE_YAML:
        data = (table, table_name, f"Envelope summary of case {case.id}", YAML_MIME)
    else:
        data = (table, table_name, f"Envelope conditions of case {case.id}", "text/csv")
    pdf = render_archival_pdf(
        html_for_pdf, case, case_file_bytes(case), [data], when,
        revision=document_revision(case),
    )  # fmt: skip
    return {ENVELOPE_HTML: html.encode("utf-8"), ENVELOPE_PDF: pdf}
