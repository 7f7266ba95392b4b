"""The case review: what a new revision of a case changed, as HTML for the browser and
as an archival PDF (PDF/A through :func:`gustreport.render.pdf.render_archival_pdf`) with
both case revisions and both results files attached.

- Templates: ``base.html.j2`` extended by ``review.html.j2``; the report stylesheet with
  ``review.css`` after it. Every string from a case file or from git (titles, notes, keys,
  values as written, warnings, commit subjects) reaches the page through autoescaping; the
  only markup inserted unescaped is the packaged CSS and the chart SVG drawn by matplotlib
  from numbers.
- Reproducible: with ``SOURCE_DATE_EPOCH`` set, the review date and the PDF dates come
  from it; two reviews of the same files give the same bytes.
"""

from __future__ import annotations

import datetime as dt
from typing import Any

from markupsafe import Markup

from gustreport.analysis.review import NO_CHANGE, Flag, Review, Revision, ValueRow
from gustreport.charts.review import REVIEW_FIGURES, review_figures
from gustreport.output.folder import REVIEW_HTML, REVIEW_PDF
from gustreport.output.serialize import results_yaml
from gustreport.render.document import (
    environment,
    fmt,
    page_head,
    report_datetime,
    stylesheet,
    svg_image,
    templates_folder,
)
from gustreport.render.pdf import YAML_MIME, render_archival_pdf, weasyprint_version

SECTIONS = (
    ("identification", "Identification of the two revisions"),
    ("conclusion", "Conclusion"),
    ("inputs", "Input changes"),
    ("design", "Effect on the design values"),
    ("results", "Other results that changed"),
    ("charts", "Old and new revision overlaid"),
    ("messages", "Warnings and notices that appeared or disappeared"),
)
"""Section ids and titles, in order."""

REVIEW_CSS = "review.css"
"""The review's additions to the report stylesheet (its flags, its running header)."""

KEYWORDS = ["gust loads", "case review", "revision change", "gustreport"]

FLAG_KINDS = {
    "method": "governing method",
    "limit": "limit load",
    "manoeuvre": "manoeuvre limit",
    "sign": "0 g crossed",
    "chart-range": "chart range",
}

VALUE_DIGITS = 6
"""Significant digits of the old and new values (enough to show a change of 1e-5)."""


# --------------------------------------------------------------------------------------
# View: plain rows for the template
# --------------------------------------------------------------------------------------


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _value(x: Any, digits: int = VALUE_DIGITS, none: str = "null") -> str:
    """A value for a table cell: numbers with ``digits`` significant digits, lists one
    item after another, text as it is (escaped by the template)."""
    if x is None:
        return none
    if isinstance(x, bool):
        return "true" if x else "false"
    if _is_number(x):
        return fmt(x, digits)
    if isinstance(x, (list, tuple)):
        return "; ".join(_value(v, digits) for v in x) if x else "(none)"
    return " ".join(str(x).split())


def percent(rel: float | None) -> str:
    """A relative change in percent, signed, four significant digits.

    >>> percent(0.1262135922330097), percent(-0.0010173435), percent(0.0), percent(None)
    ('+12.62 %', '−0.1017 %', '0 %', '—')
    """
    if rel is None:
        return "—"
    if rel == 0:
        return "0 %"
    text = fmt(100 * rel, 4)
    return (text if text.startswith("−") else "+" + text) + " %"


def _change(row: ValueRow) -> str:
    if row.change is None:
        return "—"
    if row.change == 0:
        return "0"
    text = fmt(row.change, 4)
    return text if text.startswith("−") else "+" + text


def _value_rows(rows: tuple[ValueRow, ...], none: str) -> list[dict]:
    out = []
    for row in rows:
        out.append(
            {
                "key": row.key,
                "label": row.label,
                "unit": row.unit,
                "old": "(absent)" if row.kind == "added" else _value(row.old, none=none),
                "new": "(absent)" if row.kind == "removed" else _value(row.new, none=none),
                "change": _change(row) if row.kind in ("changed", "same") else row.kind,
                "rel": percent(row.rel_change) if row.kind in ("changed", "same") else "—",
                "kind": row.kind,
                "flags": row.flags,
            }
        )
    return out


def _si(given: str | None, value: Any, unit: str) -> str:
    """The SI value under the text as written, where the two read differently."""
    if given is None or not _is_number(value):
        return ""
    try:
        if float(given) == value:  # a plain number: already its SI value
            return ""
    except ValueError:
        pass
    return f"= {_value(value)} {unit}".rstrip()


def _input_rows(review: Review) -> list[dict]:
    out = []
    for row in (*review.inputs, *review.rewritten):
        out.append(
            {
                "key": row.key,
                "old": "(absent)" if row.old is None else _value(row.old),
                "new": "(absent)" if row.new is None else _value(row.new),
                "old_si": _si(row.old, row.old_si, row.unit),
                "new_si": _si(row.new, row.new_si, row.unit),
                "unit": row.unit or ("–" if _is_number(row.new_si or row.old_si) else ""),
                "rel": "same in SI"
                if row.kind == "rewritten"
                else (percent(row.rel_change) if row.kind == "changed" else row.kind),
                "kind": row.kind,
            }
        )
    return out


def _identification(review: Review) -> list[dict]:
    """Rows of the identification table: (what, old, new)."""

    def git(r: Revision, name: str) -> str:
        return getattr(r.git, name) if r.git else "—"

    def origin(r: Revision) -> str:
        if r.git:
            return f"git revision {r.git.revision}"
        return {"working tree": "the working tree (checked-out file)"}.get(r.origin, "file")

    old, new = review.old, review.new
    rows = [
        ("case file", old.label, new.label, "mono"),
        ("read from", origin(old), origin(new), ""),
        ("git commit", git(old, "commit"), git(new, "commit"), "mono sha"),
        ("commit date", git(old, "date"), git(new, "date"), ""),
        ("commit subject", git(old, "subject"), git(new, "subject"), ""),
        ("case file sha256", old.sha256, new.sha256, "mono sha"),
        ("case id", old.case.id, new.case.id, "mono"),
        ("case title", old.case.title, new.case.title, ""),
        (
            "analyzed by",
            f"{old.results.software.name} {old.results.software.version}",
            f"{new.results.software.name} {new.results.software.version}",
            "",
        ),
        ("discrete-gust basis", old.results.discrete.basis, new.results.discrete.basis, "mono"),
        (
            "continuous-turbulence basis",
            old.results.design.basis,
            new.results.design.basis,
            "mono",
        ),
    ]
    return [{"what": w, "old": a, "new": b, "cls": c} for w, a, b, c in rows]


def _governing(review: Review) -> list[dict]:
    def side(method: Any, value: float | None, unit: str) -> str:
        if method is None or value is None:
            return "not computed"
        return f"{method.label}: {fmt(value, VALUE_DIGITS)} {unit}"

    return [
        {
            "symbol": g.symbol,
            "old": side(g.old_method, g.old_value, g.unit),
            "new": side(g.new_method, g.new_value, g.unit),
            "swapped": g.old_method is not None
            and g.new_method is not None
            and g.old_method != g.new_method,
        }
        for g in review.governing
    ]


def _flags(flags: tuple[Flag, ...]) -> list[dict]:
    return [
        {"number": i, "kind": FLAG_KINDS[f.kind], "message": f.message, "about": f.keys}
        for i, f in enumerate(flags, start=1)
    ]


def _attachment_names(review: Review) -> dict[str, str]:
    """File names inside the PDF: the new case under its own name (the PDF's source),
    the old one prefixed ``old-``, and both results files."""
    new = review.new.file_name
    old = f"old-{review.old.file_name}"
    if old == new:
        old = f"old-revision-{review.old.file_name}"
    return {"new": new, "old": old, "old_results": "old-results.yaml",
            "new_results": "new-results.yaml"}  # fmt: skip


def review_context(review: Review, when: dt.datetime) -> dict:
    """Everything the template shows, as plain values (case text stays plain text)."""
    old, new = review.old, review.new
    sections = [
        {"id": f"sec-{sid}", "number": i + 1, "title": title}
        for i, (sid, title) in enumerate(SECTIONS)
    ]
    captions = {name: caption for name, _, caption in REVIEW_FIGURES}
    figures = {}
    for n, (name, svg) in enumerate(review_figures(review).items(), start=1):
        # The one place markup enters unescaped: SVG drawn by matplotlib from numbers.
        figures[name] = {
            "svg": Markup(svg),
            "img": Markup(svg_image(svg, n)),
            "number": n,
            "id": f"rev-{name.replace('_', '-')}",
            "caption": captions[name],
        }
    software = f"{new.results.software.name} {new.results.software.version}"
    head = page_head(
        f"Case review: {new.case.title}",
        "Review of a revision of a gust loads case: the input changes, their effect on "
        "every design value, and whether the conclusion changed",
        [*KEYWORDS, new.case.id],
        software,
        weasyprint_version(),
        when,
    )
    css = (templates_folder() / REVIEW_CSS).read_text(encoding="utf-8")
    return {
        **head,
        "css": Markup(str(stylesheet()) + "\n" + css),  # packaged files only
        # The running header of base.html.j2: the case id and both revisions' sha256.
        "case": {"id": new.case.id, "sha256": f"old {old.sha256[:16]}, new {new.sha256[:16]}"},
        "old": old,
        "new": new,
        "changed": review.changed,
        "no_change": NO_CHANGE,
        # Typeset apart from the case id (an id may hold underscores of its own).
        "summary": review.summary().removeprefix(f"{new.case.id}: "),
        "sections": {s["id"].removeprefix("sec-"): s for s in sections},
        "toc": sections,
        "identification": _identification(review),
        "attachments": _attachment_names(review),
        "flags": _flags(review.flags),
        "governing": _governing(review),
        "inputs": _input_rows(review),
        "input_count": len(review.inputs),
        "rewritten_count": len(review.rewritten),
        "notes": review.diff.notes,
        "design": _value_rows(review.design, "not computed"),
        "design_changed": sum(row.kind != "same" for row in review.design),
        "results": _value_rows(review.results, "null"),
        "messages": review.messages,
        "kept_messages": review.kept_messages,
        "figures": figures,
    }


def render_review_documents(
    review: Review, when: dt.datetime, for_pdf: tuple[bool, ...] = (False, True)
) -> list[str]:
    """The review for the browser and/or for the PDF, from one context (charts once).

    ``for_pdf``: the same document with each chart as an ``<img>`` of the same SVG
    (``data:`` URI), the form WeasyPrint renders fastest.
    """
    template = environment().get_template("review.html.j2")
    context = review_context(review, when)
    return [template.render(**context, for_pdf=flag) for flag in for_pdf]


def review_attachments(review: Review) -> list[tuple[bytes, str, str, str]]:
    """The PDF's data files beside the new case file (its source): the old case file and
    the results of both revisions, as ``(bytes, name, description, MIME type)``."""
    old, new = review.old, review.new
    names = _attachment_names(review)
    return [
        (old.data, names["old"],
         f"Old revision of case {old.case.id}: {old.label} (sha256 {old.sha256})", YAML_MIME),
        (results_yaml(old.results).encode("utf-8"), names["old_results"],
         f"Results of the old revision {old.label} (gustreport/results/v1)", YAML_MIME),
        (results_yaml(new.results).encode("utf-8"), names["new_results"],
         f"Results of the new revision {new.label} (gustreport/results/v1)", YAML_MIME),
    ]  # fmt: skip


def render_review(review: Review) -> dict[str, bytes]:
    """``{"review.html": ..., "review.pdf": ...}``; writes nothing."""
    when = report_datetime()
    html, html_for_pdf = render_review_documents(review, when)
    pdf = render_archival_pdf(
        html_for_pdf, review.new.case, review.new.data, review_attachments(review), when
    )
    return {REVIEW_HTML: html.encode("utf-8"), REVIEW_PDF: pdf}
