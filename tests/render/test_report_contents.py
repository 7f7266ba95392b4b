"""The report as a certification deliverable: document control, the case's own units,
typeset symbols (a scan of the PDF text for raw markers), a tagged PDF/A-3a with an
alternative text for every chart, text written for the airplane at hand, the summary and
compliance matrix, and the envelope chapter.

Three reports are rendered once each (``SOURCE_DATE_EPOCH`` set): the paper's sample (SI,
no document block), the US single (US units, document control, mission analysis) and the
light twin (an envelope block). Poppler's tools are installed by ``.ci/run``.
"""

from __future__ import annotations

import dataclasses
import html as html_lib
import os
import re
import subprocess
from pathlib import Path

import pytest

from gustreport.analysis import analyze
from gustreport.analysis.envelope import COLUMNS, evaluate_envelope
from gustreport.case import load_case
from gustreport.case.model import ReportSettings
from gustreport.case.schema import known_keys
from gustreport.charts.units import fmt
from gustreport.commands.pipeline import run_case
from gustreport.output.serialize import csv_table
from gustreport.render.document import report_datetime
from gustreport.render.report import render_documents
from tests.conftest import CASES, need_tool, sample_doc, write_case

EPOCH = "1765000000"
LBF = 0.45359237 * 9.80665  # N, exact
FT = 0.3048


def _need(tool: str) -> str:
    return need_tool(tool, "poppler-utils")


def _pages_text(pdf: Path) -> list[str]:
    out = subprocess.run(
        [_need("pdftotext"), "-enc", "UTF-8", str(pdf), "-"],
        check=True, capture_output=True, text=True,
    ).stdout  # fmt: skip
    return out.split("\f")[:-1]


def _run(name: str, out: Path) -> dict:
    saved = os.environ.get("SOURCE_DATE_EPOCH")
    os.environ["SOURCE_DATE_EPOCH"] = EPOCH
    try:
        run = run_case(load_case(CASES / f"{name}.yaml"), out, pdf=True)
    finally:
        if saved is None:
            os.environ.pop("SOURCE_DATE_EPOCH")
        else:
            os.environ["SOURCE_DATE_EPOCH"] = saved
    pdf = run.folder / "report.pdf"
    return {
        "case": run.case,
        "results": run.results,
        "pdf": pdf,
        "html": (run.folder / "report.html").read_text(encoding="utf-8"),
        "pages": _pages_text(pdf),
    }


@pytest.fixture(scope="module")
def sample(tmp_path_factory):
    return _run("paper-sample", tmp_path_factory.mktemp("sample"))


@pytest.fixture(scope="module")
def us(tmp_path_factory):
    return _run("utility-single-us", tmp_path_factory.mktemp("us"))


@pytest.fixture(scope="module")
def twin(tmp_path_factory):
    return _run("light-twin-dive", tmp_path_factory.mktemp("twin"))


def _visible_text(html: str) -> str:
    """The HTML's text without charts, tags and runs of white space."""
    text = re.sub(r"<svg.*?</svg>|<style.*?</style>|<head>.*?</head>", " ", html, flags=re.S)
    return " ".join(html_lib.unescape(re.sub(r"<[^>]+>", " ", text)).split())


# --------------------------------------------------------------------------------------
# Document control
# --------------------------------------------------------------------------------------


def test_document_control_on_the_title_page_and_in_every_header(us):
    d = us["case"].document
    cover = " ".join(us["pages"][0].split())
    for text in (
        "Document control", "GR-0042", "Signatures", "prepared A. Engineer Loads",
        "checked B. Engineer Stress", "approved C. Engineer Chief of Structures",
        "Revision history", "A 2026-10-02 first issue", d.distribution,
    ):  # fmt: skip
        assert text in cover, text
    for n, page in enumerate(us["pages"], start=1):
        flat = " ".join(page.split())
        assert "GR-0042 revision B · utility-single-us" in flat, n
        assert "Proprietary. Example document control" in flat, n
        assert "UNCONTROLLED DRAFT" not in flat, n


def test_document_control_in_the_pdf_metadata(us):
    from pypdf import PdfReader

    reader = PdfReader(us["pdf"])
    meta = reader.metadata
    assert meta["/Author"] == "A. Engineer"
    assert meta.title.startswith("Gust loads report GR-0042 revision B: Four-seat utility")
    assert "GR-0042" in meta["/Keywords"] and "revision B" in meta["/Keywords"]
    xmp = reader.trailer["/Root"]["/Metadata"].get_object().get_data().decode()
    assert "<xmpMM:VersionID>B</xmpMM:VersionID>" in xmp
    assert "<rdf:li>A. Engineer</rdf:li>" in xmp


def test_without_document_control_every_page_says_uncontrolled_draft(sample):
    assert len(sample["pages"]) >= 8
    for n, page in enumerate(sample["pages"], start=1):
        assert "UNCONTROLLED DRAFT" in page, f"page {n}"
    cover = " ".join(sample["pages"][0].split())
    assert "is not a controlled document" in cover and "Signatures" not in cover


# --------------------------------------------------------------------------------------
# Units: SI, US, both; one unit per quantity
# --------------------------------------------------------------------------------------

SI_UNITS = {"m", "m²", "kg", "N", "kg·m²", "kg/m³", "Pa", "m/s", "m/s EAS", "m/s TAS",
            "1/m", "1/(m·s)", "g/(m/s)", "N/(m/s)"}  # fmt: skip
US_UNITS = {"ft", "ft²", "lb", "lbf", "slug·ft²", "slug/ft³", "lbf/ft²", "kt", "kt EAS", "kt TAS",
            "ft/s", "ft/s EAS", "ft/s TAS", "1/ft", "1/(ft·s)", "g/(ft/s)",
            "lbf/(ft/s)"}  # fmt: skip
NEUTRAL = {"", "–", "g", "1/s", "rad/s", "1/rad"}  # 1/rad: C_Lα of the V-n diagram


def _in_units(case, mode: str) -> str:
    case = dataclasses.replace(case, report=ReportSettings(mode, "given (report.units)"))
    when = report_datetime({"SOURCE_DATE_EPOCH": EPOCH})
    return render_documents(case, analyze(case), None, when, for_pdf=(False,))[0]


@pytest.mark.parametrize("mode", ["SI", "US", "both"])
def test_every_unit_column_is_in_the_reports_units(sample, mode):
    html = _in_units(sample["case"], mode)
    units = {html_lib.unescape(u) for u in re.findall(r'<td class="u">([^<]*)</td>', html)}
    assert units, "no unit columns"
    if mode == "SI":
        assert units <= SI_UNITS | NEUTRAL, units - SI_UNITS - NEUTRAL
    elif mode == "US":
        assert units <= US_UNITS | NEUTRAL, units - US_UNITS - NEUTRAL
    else:
        units = {u.removesuffix(" EAS").removesuffix(" TAS") for u in units}
        both = {f"{si} ({us})" for si in SI_UNITS for us in US_UNITS}
        assert units <= both | NEUTRAL and units & both, units - both - NEUTRAL
    assert "kN" not in _visible_text(html)


def test_a_us_report_converts_each_quantity(sample):
    r = sample["results"]
    html = _in_units(sample["case"], "US")
    text = _visible_text(html)
    assert fmt(r.design.Y_vt_N / LBF) in text  # the continuous tail load in lbf
    assert fmt(r.design.U_sigma_mps / FT) in text  # U_σ in ft/s: 85.00
    assert "85.00" in text  # Appendix G's U_σ at V_C in ft/s
    assert fmt(r.flight.speed_mps / (1852 / 3600)) in text  # 474.3 kt
    assert fmt(r.lateral.A_bar_N_per_mps * FT / LBF) in text  # Ā_yVT in lbf/(ft/s)
    assert fmt(r.design.Y_vt_N) not in text  # not also in N


def test_a_both_report_shows_si_with_us_beside_it(sample):
    r = sample["results"]
    text = _visible_text(_in_units(sample["case"], "both"))
    assert f"{fmt(r.design.Y_vt_N)} ({fmt(r.design.Y_vt_N / LBF)})" in text
    assert "N (lbf)" in text and "m/s (kt)" in text


def test_the_us_case_reports_in_us_units(us):
    text = _visible_text(us["html"])
    assert "altitude 5000 ft" in text and "151.0 kt" in text  # flight.speed, TAS
    units = set(re.findall(r'<td class="u">([^<]*)</td>', us["html"]))
    assert units <= US_UNITS | NEUTRAL, units - US_UNITS - NEUTRAL


# --------------------------------------------------------------------------------------
# Typesetting: no raw markers in the PDF text
# --------------------------------------------------------------------------------------

_TOP_KEYS = "|".join(known_keys(()))
_CASE_KEY = re.compile(rf"\b(?:{_TOP_KEYS})(?:\.[A-Za-z0-9_]+)+")
_UNIT_PRODUCT = re.compile(r"\b(?:kg|m|N|lbf|lb|slug|ft|s)\s?\*\s?(?:m|ft|s|kg|slug)\b")


_PROGRAM_NOTATION = (
    r"[<>]=",  # ASCII for ≥, ≤
    r"\b(?:psf|fps)\b",  # the regulation's abbreviations beside lbf/ft² and ft/s
    r"(?<![\w.])\d+(?:\.\d+)?[eE][-+]?\d+\b",  # 2e-05: the report writes 2 × 10⁻⁵
)


def raw_markers(pages: list[str], case) -> list[str]:
    """What of the PDF text still reads like source: ``_`` and ``^`` outside case keys,
    ``sqrt(``, ``*`` between units, ``U_sigma``, ``>=``, ``psf``/``fps``, ``2e-05``. The
    case's own text (title, notes) is shown as written and left out of the scan, as are
    its keys and file name (the shipped cases' texts are scanned on their own,
    ``test_notation_case_texts.py``)."""
    text = " ".join(" ".join(pages).split())
    for exempt in (case.title, case.notes, case.id, Path(case.source).name):
        text = text.replace(" ".join(exempt.split()), " ")
    text = _CASE_KEY.sub(" ", text)
    found = []
    for pattern in (r"\S*_\S*", r"\S*\^\S*", r"sqrt\(", r"U_sigma", *_PROGRAM_NOTATION):
        found += re.findall(pattern, text)
    found += _UNIT_PRODUCT.findall(text)
    return found


_RAW_MARKUP = (
    r"</sub>,(?:max|min)\b",  # C<sub>N</sub>,max: the whole N,max is the subscript
    r"<sub>[^<]*[¹²³][^<]*</sub>",  # C<sub>2²</sub>: the square is not a subscript
    # a design speed without its subscript (the case file's text, "as given", aside)
    r"<t[dh](?! class=\"given\")[^>]*>V[ABCDF]</t[dh]>",
)


def raw_markup(html: str) -> list[str]:
    """What the PDF text cannot show: a subscript that stops short (``C_N`` + ``,max`` on
    the baseline), a square inside a subscript, a table cell ``VC`` for V_C."""
    return [m for pattern in _RAW_MARKUP for m in re.findall(pattern, html)]


def test_the_pdf_text_has_no_raw_markers(sample, us, twin):
    for run in (sample, us, twin):
        assert raw_markers(run["pages"], run["case"]) == [], run["case"].id
        assert raw_markup(run["html"]) == [], run["case"].id


def test_the_scan_finds_raw_markers(sample):
    pages = [*sample["pages"], "Y_VT [kN] sqrt(I_zz/m) 1346 slug*ft^2 U_sigma",
             "V_C >= 33, 25 fps, W/S in psf, rate 2e-05 per hour"]  # fmt: skip
    found = raw_markers(pages, sample["case"])
    assert {"Y_VT", "sqrt(", "U_sigma", "slug*ft"} <= set(found) | {f[:7] for f in found}
    assert {">=", "fps", "psf", "2e-05"} <= set(found)
    html = "<td>C<sub>N</sub>,max</td><td>C<sub>2²</sub></td><td>VC</td>"
    assert len(raw_markup(sample["html"] + html)) == 3


# --------------------------------------------------------------------------------------
# Tagged PDF/A-3a, alternative texts
# --------------------------------------------------------------------------------------


def _structure(pdf: Path) -> tuple[dict[str, int], list[str]]:
    """Counts of the structure types of the PDF's tag tree, and the /Alt of its Figures."""
    from pypdf import PdfReader

    root = PdfReader(pdf).trailer["/Root"]
    counts: dict[str, int] = {}
    alts: list[str] = []
    stack = [root["/StructTreeRoot"].get_object()["/K"]]
    while stack:
        node = stack.pop()
        node = node.get_object() if hasattr(node, "get_object") else node
        if isinstance(node, list):
            stack.extend(node)
            continue
        if not isinstance(node, dict) or "/S" not in node:
            continue
        kind = str(node["/S"])
        counts[kind] = counts.get(kind, 0) + 1
        if kind == "/Figure":
            alts.append(str(node.get("/Alt", "")))
        if "/K" in node:
            stack.append(node["/K"])
    return counts, alts


@pytest.mark.parametrize("name", ["us", "twin"])
def test_the_pdf_is_tagged_pdfa3a_with_a_language(name, request):
    run = request.getfixturevalue(name)
    info = subprocess.run(
        [_need("pdfinfo"), str(run["pdf"])], check=True, capture_output=True, text=True
    ).stdout
    assert re.search(r"^Tagged:\s+yes$", info, re.M)
    from pypdf import PdfReader

    root = PdfReader(run["pdf"]).trailer["/Root"]
    xmp = root["/Metadata"].get_object().get_data().decode()
    assert 'pdfaid:part="3"' in xmp and 'pdfaid:conformance="A"' in xmp
    assert root["/Lang"] == "en" and root["/MarkInfo"]["/Marked"]
    counts, _ = _structure(run["pdf"])
    for kind in ("/H1", "/H2", "/H3", "/P", "/Table", "/TH", "/TD", "/L", "/LI", "/Caption",
                 "/Figure", "/Sect"):  # fmt: skip
        assert counts.get(kind, 0) > 0, kind


@pytest.mark.parametrize(("name", "charts"), [("us", 7), ("twin", 7)])
def test_every_chart_has_an_alternative_text_that_says_what_it_shows(name, charts, request):
    """us: the six report charts and its V-n diagram; twin: six and its envelope chart."""
    run = request.getfixturevalue(name)
    _, alts = _structure(run["pdf"])
    assert len(alts) == charts
    for alt in alts:
        assert len(alt) > 100 and not alt.startswith("Figure"), alt
    results = run["results"]
    assert any(f"{results.lateral.sk0:.3g}" in a for a in alts)  # the operating point
    assert any("Bar chart" in a and "mission analysis" in a for a in alts) == (name == "us")
    # The browser's HTML carries the same text as each inline chart's <title>.
    titles = re.findall(r"<svg [^>]*><title>([^<]+)</title>", run["html"])
    assert len(titles) == charts and all(len(t) > 100 for t in titles)


# --------------------------------------------------------------------------------------
# Text written for this airplane
# --------------------------------------------------------------------------------------


def test_sample_remarks_only_in_the_samples_report(sample, us):
    sample_text = " ".join(" ".join(sample["pages"]).split())
    us_text = " ".join(" ".join(us["pages"]).split())
    assert "Comparison with the paper's sample calculation" in sample_text
    assert "369 N/m/sec" in sample_text and "W = 26000 N" in sample_text
    assert "The case's inputs equal the paper's Table 1" in sample_text
    for text in ("369", "26000", "sample calculation", "Table 1 gives"):
        assert text not in us_text, text


def test_the_sample_section_says_when_the_inputs_are_not_table_1(tmp_path):
    doc = sample_doc()
    doc["aircraft"]["mass"] = "8000 kg"
    case = load_case(write_case(tmp_path, doc))
    html = render_documents(
        case, analyze(case), None, report_datetime({"SOURCE_DATE_EPOCH": EPOCH}), (False,)
    )[0]
    text = _visible_text(html)
    assert "differ from the paper's Table 1" in text and "aircraft.mass m 7880.0 8000.0" in text


def test_references_are_full_and_only_for_the_bases_used(sample, us):
    for run in (sample, us):
        refs = " ".join(run["pages"][-1].split())
        assert "Journal of Aircraft, Vol. 7, No. 5, Sept.–Oct. 1970" in refs
        assert "Pratt, K. G. and Walker, W. G." in refs and "NACA Report 1206" in refs
        assert "Houbolt, J. C., Steiner, R. and Pratt, K. G." in refs
    us_refs = " ".join(us["pages"][-1].split())
    assert "23.443" in us_refs and "Transport Category Airplanes" not in us_refs
    assert "Transport Category Airplanes" in " ".join(sample["pages"][-1].split())


def test_figure_captions_match_what_is_computed(sample, tmp_path):
    caption = re.search(r"<strong>Figure 1\.</strong>(.*?)</figcaption>", sample["html"], re.S)[1]
    assert "not computed" not in caption
    doc = sample_doc()
    del doc["aircraft"]["vertical_tail"]
    case = load_case(write_case(tmp_path, doc))
    html = render_documents(
        case, analyze(case), None, report_datetime({"SOURCE_DATE_EPOCH": EPOCH}), (False,)
    )[0]
    caption = re.search(r"<strong>Figure 1\.</strong>(.*?)</figcaption>", html, re.S)[1]
    assert "tail load is not computed" in caption


# --------------------------------------------------------------------------------------
# Summary, compliance matrix, Table 2, the place of the regulation quantities
# --------------------------------------------------------------------------------------


def test_summary_names_each_paragraph_and_keeps_eas_and_tas_apart(us):
    html = us["html"]
    table = re.search(r"<caption>Design values of each criterion</caption>(.*?)</table>",
                      html, re.S)[1]  # fmt: skip
    header = re.search(r"<thead>(.*?)</thead>", table, re.S)[1]
    for para in ("14 CFR 25 App. G (b)", "14 CFR 23.341(c)", "14 CFR 25 App. G (c)"):
        assert para in header, para
    assert "EAS" not in table and "TAS" not in table
    gusts = re.search(r"one airspeed reference per row\)</caption>(.*?)</table>", html, re.S)[1]
    rows = re.findall(r"<tr><td>.*?</tr>", gusts, re.S)
    assert len(rows) == 2
    for row in rows:
        assert (row.count(">EAS<") + row.count(">TAS<")) == 1, row


def test_compliance_matrix_near_the_front(us, sample):
    page = next(i for i, p in enumerate(us["pages"]) if "Compliance matrix" in p)
    assert page <= 2
    matrix = re.search(r'<table class="num-table compliance">(.*?)</table>', us["html"], re.S)[1]
    rows = re.findall(r"<tr><td>(.*?)</td>.*?<td class=\"status\">(.*?)</td></tr>", matrix, re.S)
    # App. G in a Part 23 report: shown as supplementary (the design envelope's two rows
    # and the mission analysis), the discrete gust of 23.341(c) and 23.443 as required
    supplementary = "shown, supplementary: not a requirement of the case&#39;s basis"
    assert [status.split("<")[0] for _, status in rows] == ["shown"] * 2 + [supplementary] * 3
    assert "14 CFR 23.443(c)" in matrix and "14 CFR 25 App. G (c)" in matrix
    sample_matrix = re.search(
        r'<table class="num-table compliance">(.*?)</table>', sample["html"], re.S
    )[1]
    assert "not computed: the case has no mission block" in sample_matrix


def test_regulation_quantities_are_with_the_discrete_comparison(us):
    sections = dict(re.findall(r'<h2 id="sec-([a-z]+)">(.*?)(?=<h2 id=|</body>)', us["html"],
                               re.S))  # fmt: skip
    assert "Quantities of the regulation bases" in sections["discrete"]
    assert "Quantities of the regulation bases" not in sections["mission"]
    assert "Mission segments" in sections["mission"]


# --------------------------------------------------------------------------------------
# The envelope chapter
# --------------------------------------------------------------------------------------


def test_the_envelope_is_a_chapter_of_the_report(twin):
    from pypdf import PdfReader

    assert 'id="sec-envelope"' in twin["html"]
    text = " ".join(" ".join(twin["pages"]).split())
    assert "Envelope of flight conditions" in text and "378 conditions" in text
    assert "Critical conditions" in text
    attached = PdfReader(twin["pdf"]).attachments
    rows = evaluate_envelope(twin["case"]).rows
    assert attached["envelope.csv"][0] == csv_table(COLUMNS, rows).encode("utf-8")
    assert set(attached) == {"light-twin-dive.yaml", "results.yaml", "envelope.csv"}


def _svg_texts(html: str, fig_id: str) -> str:
    """The text of one inline chart, blanks removed (mathtext writes a glyph per <text>)."""
    start = html.index(f'<figure id="{fig_id}">')
    svg = html[start : html.index("</figure>", start)]
    texts = re.findall(r"<text[^>]*>.*?</text>", svg, re.S)
    return re.sub(r"\s", "", "".join(re.sub(r"<[^>]+>", "", t) for t in texts))


def test_tuned_gust_and_vn_sections_in_us_units(tmp_path):
    """The tuned-gust and V-n sections, tables and charts, in a US report: ft, ft/s EAS,
    kt EAS, lb, lbf; no SI unit left (a transport twin of the sample with both)."""
    doc = sample_doc()
    doc["aircraft"]["design_weights"] = {"maximum_takeoff": "7880 kg", "maximum_landing":
                                         "7100 kg", "maximum_zero_fuel": "5900 kg"}  # fmt: skip
    doc["flight"]["max_operating_altitude"] = "41000 ft"
    doc["regulation"]["tuned_gust"] = "far25-341a"
    doc["flight_envelope"] = {"CN_max": 1.4, "VC": "350 kt", "VD": "440 kt"}
    doc["report"] = {"units": "US"}
    case = load_case(write_case(tmp_path, doc))
    html = render_documents(case, analyze(case), None, report_datetime({}), for_pdf=(False,))[0]
    units = set(re.findall(r'<td class="u">([^<]*)</td>', html))
    assert {"ft/s EAS", "lb", "ft"} <= units and units <= US_UNITS | NEUTRAL, units
    gradient = _svg_texts(html, "fig-tuned-gradient")
    assert "[ft/sEAS]" in gradient and "[lbf]" in gradient and "H[ft]" in gradient
    assert "m/s" not in gradient and "[m]" not in gradient and "[N]" not in gradient
    history = _svg_texts(html, "fig-tuned-history")
    assert "[lbf]" in history and "ft,critical" in history and "m,critical" not in history
    vn = _svg_texts(html, "fig-vn-diagram")
    assert "[ktEAS]" in vn and "17372lb" in vn and "ft/s" in vn  # 7880 kg
    assert "kg" not in vn and "m/s" not in vn
