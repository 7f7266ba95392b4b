"""What every document shares: the packaged templates, the Jinja2 environment
(autoescape, StrictUndefined), the date, number formatting and symbol typesetting, the
page head, and charts as images for the PDF."""

from __future__ import annotations

import base64
import datetime as dt
import os
import re
from collections.abc import Callable, Mapping
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

import jinja2
import markupsafe
from markupsafe import Markup

from gustreport.charts.marks import standalone_svg
from gustreport.charts.units import fmt
from gustreport.errors import CaseError


@cache
def templates_folder() -> Path:
    """The packaged templates: the repository's top-level ``templates/``, installed as the
    package ``gustreport.templates`` (so a wheel carries them)."""
    return Path(str(resources.files("gustreport.templates"))).resolve()


def stylesheet() -> Markup:
    """The report stylesheet, inlined into every page (one self-contained file)."""
    return Markup((templates_folder() / "report.css").read_text(encoding="utf-8"))


# Dates
# --------------------------------------------------------------------------------------


def report_datetime(environ: Mapping[str, str] | None = None) -> dt.datetime:
    """The report's date: ``SOURCE_DATE_EPOCH`` (seconds, UTC) when set, else now (UTC).

    An empty value counts as unset. Anything but an integer number of seconds that
    makes a date (``abc``, ``1.5e9``, ``99999999999999``) is an input error naming the
    variable (reproducible-builds.org: a malformed value must fail the build).
    """
    environ = os.environ if environ is None else environ
    text = environ.get("SOURCE_DATE_EPOCH")
    if text is None or text.strip() == "":
        return dt.datetime.now(dt.UTC).replace(microsecond=0)
    try:
        return dt.datetime.fromtimestamp(int(text.strip()), dt.UTC)
    except (ValueError, OverflowError, OSError):
        raise CaseError(
            "not a date for the report",
            key="SOURCE_DATE_EPOCH",
            value=text,
            expected="an integer number of seconds since 1970-01-01 UTC, e.g. 1765000000 "
            "(as `date +%s` prints), or the variable unset",
        ) from None


# --------------------------------------------------------------------------------------
# Number formatting (plain text: the template escapes it like everything else)
# --------------------------------------------------------------------------------------

# A subscript: letters (Greek, ẇ), digits, a combining dot, and a ``,max``/``,min`` of its
# own (C_N,max, V_C,min); a superscript digit after it squares the symbol (C_2² is C₂ squared).
_SUB = re.compile(r"_((?:(?![¹²³])[^\W_]|\u0307)+(?:,(?:max|min)\b)?)")
_SUP = re.compile(r"\^(\([^)]*\)|½|[0-9]+)")
_SPEED = re.compile(r"\bV([ABCDF])\b")  # a design speed written VC: V_C
_ZERO = re.compile(r"(?<=[ωkN])0(?![.\d])")


def sym(text: Any) -> Markup:
    """Escape, then typeset the report's own symbols: ``R_β4`` → R<sub>β4</sub>,
    ``(…)^½`` → <sup>½</sup>, ``ω0`` → ω<sub>0</sub>. For the report's formula
    strings only (never case text, which could contain underscores of its own).

    >>> str(sym("N0_n = (ω0/2π) [R_β6]^½ <x>"))
    'N<sub>0n</sub> = (ω<sub>0</sub>/2π) [R<sub>β6</sub>]<sup>½</sup> &lt;x&gt;'
    >>> str(sym("C_2² + C_N,max, VC")), str(sym("V_C,min >= 1.25 V_C"))
    ('C<sub>2</sub>² + C<sub>N,max</sub>, V<sub>C</sub>', 'V<sub>C,min</sub> ≥ 1.25 V<sub>C</sub>')
    """
    plain = str(text).replace(">=", "≥").replace("<=", "≤")
    out = str(markupsafe.escape(_SPEED.sub(r"V_\1", plain))).replace("N0_", "N_0")
    out = _SUB.sub(lambda m: f"<sub>{m[1]}</sub>", out)
    out = _SUP.sub(lambda m: f"<sup>{m[1].removeprefix('(').removesuffix(')')}</sup>", out)
    return Markup(_ZERO.sub("<sub>0</sub>", out))


_POWER = re.compile(r"\s*(?:\^|\*\*)\s*(-?[0-9])")
_UNIT_PRODUCT = re.compile(r"(?<=[A-Za-z²³])\s*\*\s*(?=[A-Za-z])")
_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def unit_text(text: str) -> str:
    """A quantity as a case file writes it, with its unit typeset: powers as superscripts
    and products as a centred dot (``'1346 slug*ft^2'`` → ``'1346 slug·ft²'``).

    >>> unit_text("1346 slug*ft^2"), unit_text("0.00131 slug/ft**3"), unit_text("140 kt")
    ('1346 slug·ft²', '0.00131 slug/ft³', '140 kt')
    """
    out = _POWER.sub(lambda m: m[1].translate(_SUPERSCRIPT), text)
    return _UNIT_PRODUCT.sub("·", out)


@cache
def _case_key() -> re.Pattern[str]:
    """A dotted case key (its first part a top-level key of the case schema) or a
    back-quoted text."""
    from gustreport.case.schema import known_keys

    tops = "|".join(sorted(map(re.escape, known_keys(())), key=len, reverse=True))
    return re.compile(rf"\b(?:{tops})(?:\.[A-Za-z0-9_]+)+|`[^`]+`")


_MESSAGE_WORDS = (
    (re.compile(r"sqrt\(([^()]*)\)"), r"(\1)^½"),
    (re.compile(r"\bak0\b"), "a k0"),
    (re.compile(r"\bsk0\b"), "s k0"),
    (re.compile(r"\bzeta\b"), "ζ"),
    (re.compile(r"\bU_sigma\b"), "U_σ"),
    (re.compile(r"\bbeta_max\b"), "β_max"),
    # the regulation's abbreviations in the report's unit symbols (Presentation's)
    (re.compile(r"\bfps\b"), "ft/s"),
    (re.compile(r"\bpsf\b"), "lbf/ft²"),
)


def message(text: Any) -> Markup:
    """A warning or notice (plain sentences written by the program) typeset for the
    report: the case keys it names (``aircraft.vertical_tail.area``) and quoted commands
    as code, kept as written; everything else escaped and typeset like the report's
    formulas (``sqrt(I_zz/m)`` → (I<sub>zz</sub>/m)<sup>½</sup>, ``kg/m^3`` → kg/m³).

    >>> str(message("aircraft.span_x not given: sqrt(I_zz/m) <used>, 3 kg/m^3"))
    '<code>aircraft.span_x</code> not given: (I<sub>zz</sub>/m)<sup>½</sup> &lt;used&gt;, 3 kg/m³'
    >>> str(message("flight_envelope.VA not given"))
    '<code>flight_envelope.VA</code> not given'
    """
    text = str(text)
    out, pos = [], 0
    for m in _case_key().finditer(text):
        out.append(_prose(text[pos : m.start()]))
        out.append(Markup("<code>{}</code>").format(m[0].strip("`")))
        pos = m.end()
    out.append(_prose(text[pos:]))
    return Markup("").join(out)


def _prose(text: str) -> Markup:
    text = unit_text(text)
    for pattern, replacement in _MESSAGE_WORDS:
        text = pattern.sub(replacement, text)
    return sym(text)


class _CompiledTemplates(jinja2.FileSystemBytecodeCache):
    """The templates as Jinja2 compiled them, kept between runs in the user's cache
    directory (Jinja2 compiles the report's 24 templates in a tenth of a second; it keys
    each by the template file's path and checks it against the source and its own
    version). Only a speed-up: a cache that cannot be read or written is left alone and
    the templates are compiled as before."""

    def load_bytecode(self, bucket: Any) -> None:
        try:
            super().load_bytecode(bucket)
        except Exception:  # a damaged or unreadable file: compile the template
            bucket.reset()

    def dump_bytecode(self, bucket: Any) -> None:
        try:
            Path(self.directory).mkdir(parents=True, exist_ok=True)
            super().dump_bytecode(bucket)
        except Exception:  # a cache that cannot be written
            pass


def template_cache_folder() -> Path:
    """Where :func:`environment` keeps the compiled templates: the user's cache
    directory, one folder per Jinja2 version."""
    import platformdirs  # a dependency of pint as well

    base = platformdirs.user_cache_path("gustreport", appauthor=False)
    return base / f"templates-jinja2-{jinja2.__version__}"


def environment() -> jinja2.Environment:
    """The Jinja2 environment of every document: packaged templates, autoescape,
    ``StrictUndefined``; compiled templates kept between runs (:class:`_CompiledTemplates`)."""
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(templates_folder())),
        bytecode_cache=_CompiledTemplates(str(template_cache_folder())),
        autoescape=True,
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
    )
    env.filters["fmt"] = fmt
    env.filters["sym"] = sym
    env.filters["message"] = message
    return env


def page_head(
    title: str, description: str, keywords: list[str], software: str, renderer: str,
    when: dt.datetime, authors: list[str] | None = None,
) -> dict[str, Any]:  # fmt: skip
    """The context of ``base.html.j2``'s head, shared by every document (``authors``: the
    people who prepared it, for the PDF's Author; none for an uncontrolled draft)."""
    return {
        "title": title,
        "authors": list(authors or ()),
        "description": description,
        "keywords": keywords,
        "software": software,
        "renderer": renderer,
        "date": when.strftime("%Y-%m-%d"),
        "datetime_w3c": when.strftime("%Y-%m-%dT%H:%M:%SZ"),
        "css": stylesheet(),
    }


def svg_image(svg: str, alt: str) -> str:
    """The chart as an ``<img>`` with a ``data:`` URI and its alternative text, for the
    PDF (where the alternative text becomes the tagged Figure's /Alt).

    WeasyPrint cascades the page's CSS over every element of an inline ``<svg>``; as an
    image the same SVG is drawn by its SVG renderer alone, which halves the PDF time.
    A standalone SVG document needs its namespace declaration back (a name, not a fetch).
    """
    data = base64.b64encode(standalone_svg(svg).encode("utf-8")).decode("ascii")
    return (
        f'<img class="chart" alt="{markupsafe.escape(alt)}" src="data:image/svg+xml;base64,{data}">'
    )


DRAFT = "uncontrolled draft"
"""What every page of a report without document control says."""


def document_control(case: Any, when: dt.datetime) -> dict[str, Any]:
    """The case's document control for a page (title page, running header), or the
    draft marking when the case has no ``document`` block."""
    d = case.document
    if d is None:
        return {"controlled": False, "marking": DRAFT.upper(), "header": "Gust loads report"}
    signatories = [
        {"function": function, "name": s.name, "role": s.role}
        for function, s in (("prepared", d.prepared), ("checked", d.checked),
                            ("approved", d.approved))
        if s is not None
    ]  # fmt: skip
    return {
        "controlled": True,
        "number": d.number,
        "revision": d.revision,
        "date": (d.date or when.date()).isoformat(),
        "signatories": signatories,
        "history": [
            {"revision": h.revision, "date": h.date.isoformat(), "description": h.description}
            for h in d.history
        ],
        "distribution": d.distribution,
        "notice": d.notice,
        "marking": d.notice,
        "header": f"{d.number} revision {d.revision}",
    }


def document_revision(case: Any) -> str | None:
    """The revision of a controlled document (for the PDF's XMP), None for a draft."""
    return None if case.document is None else case.document.revision


CHART_URL = "gustreport-chart:"
"""The scheme of a chart drawn on demand, as the PDF's page names it (``<img src=
"gustreport-chart:NAME">``); the PDF renderer is handed the drawing itself
(:func:`gustreport.render.pdf.render_archival_pdf`, ``charts``), never fetches it."""


class _Drawn:
    """A chart's inline SVG with its alternative text as ``<title>``, drawn when the page
    is written (``__html__``: markup the template inserts unescaped)."""

    def __init__(self, draw: Callable[[], str], alt: str) -> None:
        self.draw, self.alt = draw, alt

    def __html__(self) -> str:
        # The one place markup enters unescaped: SVG drawn by matplotlib from numbers.
        return self.draw().replace(">", f"><title>{markupsafe.escape(self.alt)}</title>", 1)

    __str__ = __html__


def chart(
    svg: str | Callable[[], str], name: str, number: int, caption: str, alt: str
) -> dict[str, Any]:
    """A figure of a page: the inline SVG (browser) with its alternative text as the
    SVG's ``<title>``, and the same SVG as an ``<img alt>`` (PDF).

    ``svg``: the SVG text, or a function that draws it. A drawn-on-demand chart's
    ``<img>`` names it (:data:`CHART_URL`) and the figure carries the function as
    ``draw``, for the PDF renderer; its inline SVG is drawn when the page is written.
    """
    if callable(svg):
        img = f'<img class="chart" alt="{markupsafe.escape(alt)}" src="{CHART_URL}{name}">'
        inline, draw = _Drawn(svg, alt), svg
    else:
        img, inline, draw = svg_image(svg, alt), _Drawn(lambda: svg, alt), None
    return {
        "svg": Markup(inline.__html__()) if draw is None else inline,
        "img": Markup(img),
        "draw": draw,
        "number": number,
        "id": f"fig-{name.replace('_', '-')}",
        "caption": caption,
        "alt": alt,
    }
