"""The loads report (HTML + tagged PDF/A-3a): contents, archival properties, safety,
reproducibility. (Document control, units, typesetting, tags and the text written for
each airplane: ``test_report_contents.py``.)

The sample case is rendered once per module through the pipeline (``run_case`` with
``render_report``), twice with the same ``SOURCE_DATE_EPOCH`` to check byte identity.
Tools that are not Python packages (poppler's pdftotext/pdfinfo/pdffonts, Debian's
chromium) are installed by ``.ci/run``; a test that needs one skips with the reason when
it is missing on a developer machine.
"""

from __future__ import annotations

import dataclasses
import datetime as dt
import io
import os
import re
import shutil
import subprocess
from html.parser import HTMLParser
from pathlib import Path

import pytest

from gustreport.analysis import analyze
from gustreport.case import load_case
from gustreport.charts import case as charts
from gustreport.charts.plan import CASE_FIGURES, report_drawings
from gustreport.commands.pipeline import run_case
from gustreport.output.folder import OutputFolder
from gustreport.render.document import fmt, report_datetime, sym, templates_folder
from gustreport.render.pdf import RefusedURLError, make_url_fetcher, render_archival_pdf
from gustreport.render.report import render_documents, render_report, shown_sections
from tests.conftest import need_chromium, need_module, need_tool

TEMPLATES = templates_folder()

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = ROOT / "cases" / "paper-sample.yaml"
EPOCH = "1765000000"  # 2025-12-06T05:46:40Z
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")

MARKUP_TITLE = (
    '<script>alert("x")</script><img src="file:///etc/passwd"> '
    "<link rel=stylesheet href=http://example.com/a.css> {{ 7 * 7 }} & 'q'"
)


def render_html(case, results, folder: Path, when) -> str:
    """The browser HTML of a report whose output folder is ``folder``."""
    found = OutputFolder(folder.parent, folder.name).verification(case.sha256)
    return render_documents(case, results, found, when, for_pdf=(False,))[0]


def _section_titles(case, results, verification: bool = False) -> list[str]:
    return [t for _, t in shown_sections(case, results, verification or None)]


def _need(tool: str) -> str:
    return need_tool(tool, "poppler-utils")


class _Env:
    """Set SOURCE_DATE_EPOCH for a block (module fixtures cannot use monkeypatch)."""

    def __init__(self, value: str | None) -> None:
        self.value, self.saved = value, None

    def __enter__(self) -> None:
        self.saved = os.environ.get("SOURCE_DATE_EPOCH")
        if self.value is None:
            os.environ.pop("SOURCE_DATE_EPOCH", None)
        else:
            os.environ["SOURCE_DATE_EPOCH"] = self.value

    def __exit__(self, *exc: object) -> None:
        if self.saved is None:
            os.environ.pop("SOURCE_DATE_EPOCH", None)
        else:
            os.environ["SOURCE_DATE_EPOCH"] = self.saved


@pytest.fixture(scope="module")
def sample(tmp_path_factory: pytest.TempPathFactory) -> dict:
    """The sample case rendered twice (same SOURCE_DATE_EPOCH) into two output folders."""
    runs = []
    with _Env(EPOCH):
        for name in ("a", "b"):
            out = tmp_path_factory.mktemp(f"out-{name}")
            runs.append(run_case(load_case(SAMPLE), out, pdf=True))
    folder = runs[0].folder
    return {
        "run": runs[0],
        "folder": folder,
        "other": runs[1].folder,
        "html": (folder / "report.html").read_text(encoding="utf-8"),
        "pdf": folder / "report.pdf",
    }


@pytest.fixture(scope="module")
def sample_figures(sample: dict) -> dict[str, str]:
    return charts.report_figures(sample["run"].results)


@pytest.fixture
def quick_charts(sample_figures: dict[str, str], monkeypatch: pytest.MonkeyPatch) -> None:
    """Reuse the sample's chart SVG (charts have their own tests) to keep this file fast."""
    from gustreport.render import report

    def drawings(results, units):
        plan = report_drawings(results, units)
        return {name: (lambda svg=sample_figures[name]: svg) for name in CASE_FIGURES} | {
            name: draw for name, draw in plan.items() if name not in CASE_FIGURES
        }

    monkeypatch.setattr(report, "report_drawings", drawings)


@pytest.fixture(scope="module")
def pdf_text(sample: dict) -> str:
    exe = _need("pdftotext")
    return subprocess.run(
        [exe, "-enc", "UTF-8", str(sample["pdf"]), "-"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout


# --------------------------------------------------------------------------------------
# Files and pipeline
# --------------------------------------------------------------------------------------


def test_renderer_returns_both_files_beside_results(sample: dict) -> None:
    names = sorted(p.name for p in sample["run"].files)
    assert names == ["report.html", "report.pdf", "results.yaml"]
    assert sample["pdf"].read_bytes().startswith(b"%PDF-1.7")


def test_two_runs_with_source_date_epoch_are_byte_identical(sample: dict) -> None:
    for name in ("report.html", "report.pdf"):
        a = (sample["folder"] / name).read_bytes()
        b = (sample["other"] / name).read_bytes()
        assert a == b, f"{name} differs between two runs with SOURCE_DATE_EPOCH"


def test_date_comes_from_source_date_epoch_or_today() -> None:
    assert report_datetime({"SOURCE_DATE_EPOCH": EPOCH}) == dt.datetime(
        2025, 12, 6, 5, 46, 40, tzinfo=dt.UTC
    )
    now = report_datetime({})
    assert now.date() == dt.datetime.now(dt.UTC).date() or (
        dt.datetime.now(dt.UTC) - now < dt.timedelta(minutes=1)
    )
    with pytest.raises(ValueError, match="SOURCE_DATE_EPOCH"):
        report_datetime({"SOURCE_DATE_EPOCH": "yesterday"})


# --------------------------------------------------------------------------------------
# PDF contents and archival properties
# --------------------------------------------------------------------------------------


def test_pdf_text_has_key_numbers_sha256_and_every_section(sample: dict, pdf_text: str) -> None:
    r = sample["run"].results
    text = " ".join(pdf_text.split())
    assert r.case.sha256 in text.replace(" ", "")
    for title in _section_titles(sample["run"].case, r):
        assert title.replace("N0", "N 0") in text or title in text, title
    for value in (
        r.longitudinal.A_bar_g_per_mps,
        r.longitudinal.N0_per_s,
        r.longitudinal.K_phi,
        r.lateral.A_bar_N_per_mps,
        r.lateral.N0_per_s,
        r.lateral.K_vt,
        r.lateral.C2,
        r.longitudinal.response_integrals.R6,
        r.longitudinal.response_integrals.R6_untruncated,
        r.design.delta_n,
        r.discrete.delta_n,
        r.discrete.K_g,
    ):
        assert fmt(value) in text, fmt(value)
    assert "0.08080" in text and "1198" in text  # METHOD.md: Ā_n ≈ 0.081, Ā_yVT ≈ 1198
    assert "peak" in text and "rms" in text
    assert "2025-12-06" in text


def test_pdf_pages_are_numbered_n_of_total(sample: dict, pdf_text: str) -> None:
    info = subprocess.run(
        [_need("pdfinfo"), str(sample["pdf"])], check=True, capture_output=True, text=True
    ).stdout
    pages = int(re.search(r"^Pages:\s+(\d+)", info, re.M)[1])
    assert 8 <= pages <= 20
    assert f"page 1 of {pages}" in pdf_text and f"page {pages} of {pages}" in pdf_text
    assert "Gust loads report · paper-sample" in pdf_text  # running header
    assert pdf_text.count("UNCONTROLLED DRAFT") >= pages  # no document block
    # The table of contents carries page numbers (leader dots, then the number).
    assert re.search(r"Inputs[ .]+\d+", " ".join(pdf_text.split()))


def test_pdf_fonts_are_all_embedded(sample: dict) -> None:
    out = subprocess.run(
        [_need("pdffonts"), str(sample["pdf"])], check=True, capture_output=True, text=True
    ).stdout
    rows = out.splitlines()[2:]
    assert rows, "no fonts listed"
    for row in rows:
        emb = row.split()[-5]  # columns: name type encoding emb sub uni object ID
        assert emb == "yes", row
    from pypdf import PdfReader

    reader = PdfReader(sample["pdf"])
    for page in reader.pages:
        for font in (page["/Resources"].get_object().get("/Font") or {}).values():
            font = font.get_object()
            for desc in font.get("/DescendantFonts", [font]):
                fd = desc.get_object()["/FontDescriptor"].get_object()
                assert any(k in fd for k in ("/FontFile", "/FontFile2", "/FontFile3")), fd


def test_pdf_is_pdfa3a_with_attachments_and_metadata(sample: dict) -> None:
    from pypdf import PdfReader

    reader = PdfReader(sample["pdf"])
    attachments = reader.attachments
    assert SAMPLE.name in attachments and "results.yaml" in attachments
    assert attachments[SAMPLE.name][0] == SAMPLE.read_bytes()
    assert attachments["results.yaml"][0] == (sample["folder"] / "results.yaml").read_bytes()
    meta = reader.metadata
    assert "Executive jet" in meta.title and "uncontrolled draft" in meta.title
    assert "/Author" not in meta  # no document block: nobody to name
    assert meta.subject and "power-spectral" in meta.subject
    assert "gust loads" in meta["/Keywords"] and "paper-sample" in meta["/Keywords"]
    xmp = reader.trailer["/Root"]["/Metadata"].get_object().get_data().decode()
    assert 'pdfaid:part="3"' in xmp and 'pdfaid:conformance="A"' in xmp
    assert "/OutputIntents" in reader.trailer["/Root"]
    assert meta["/CreationDate"].startswith("D:20251206054640")
    root = reader.trailer["/Root"]
    names = root["/Names"]["/EmbeddedFiles"]["/Names"]
    specs = [names[i + 1].get_object() for i in range(0, len(names), 2)]
    assert {s["/AFRelationship"] for s in specs} == {"/Source", "/Data"}
    assert all(s["/EF"]["/F"].get_object()["/Subtype"] == "/application/yaml" for s in specs)
    af = [ref.idnum for ref in root["/AF"]]
    assert len(af) == len(set(af)) == 2


# --------------------------------------------------------------------------------------
# HTML: parses, self-contained, escaped
# --------------------------------------------------------------------------------------


class _Collector(HTMLParser):
    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.tags: list[str] = []
        self.refs: list[str] = []
        self.ids: list[str] = []
        self.stack: list[str] = []
        self.text: list[str] = []

    def handle_starttag(self, tag: str, attrs: list) -> None:
        self.tags.append(tag)
        for name, value in attrs:
            if name in ("src", "href", "xlink:href", "action", "data", "srcset", "poster"):
                self.refs.append(value or "")
            if name == "id":
                self.ids.append(value)

    def handle_data(self, data: str) -> None:
        self.text.append(data)


def _parse(html: str) -> _Collector:
    c = _Collector()
    c.feed(html)
    c.close()
    return c


def test_html_parses_and_is_self_contained(sample: dict) -> None:
    import tinyhtml5

    html = sample["html"]
    root = tinyhtml5.parse(html)
    assert root.find(".//{http://www.w3.org/1999/xhtml}body") is not None
    svgs = root.findall(".//{http://www.w3.org/2000/svg}svg")
    assert len(svgs) >= 6  # the charts, inline
    c = _parse(html)
    for tag in ("script", "link", "img", "iframe", "object", "embed", "base"):
        assert tag not in c.tags, tag
    assert all(ref.startswith("#") for ref in c.refs), [r for r in c.refs if r[:1] != "#"]
    assert len(c.ids) == len(set(c.ids)), "duplicate ids"
    for needle in ("http:", "https:", "file:", "@import", "//www."):
        assert needle not in html, needle
    assert all(u.startswith("#") for u in re.findall(r"url\(\s*['\"]?([^)'\"]*)", html))
    for title in _section_titles(sample["run"].case, sample["run"].results):
        assert str(sym(title)) in html, title
    assert "default-src 'none'" in html  # a browser loads nothing either


def test_case_text_full_of_markup_is_escaped(
    sample: dict, tmp_path: Path, quick_charts: None
) -> None:
    text = SAMPLE.read_text(encoding="utf-8")
    evil_title = MARKUP_TITLE.replace("'", "''")
    text = re.sub(r"^title: .*$", f"title: '{evil_title}'", text, count=1, flags=re.M)
    text = text.replace("notes: >\n", 'notes: >\n  </div><iframe src="http://x/"></iframe>\n', 1)
    path = tmp_path / "evil.yaml"
    path.write_text(text, encoding="utf-8")
    case = load_case(path)
    assert case.title == MARKUP_TITLE
    with _Env(EPOCH):
        files = render_report(case, analyze(case))
    html = files["report.html"].decode()
    assert "<script" not in html and "<iframe" not in html and "<img" not in html
    assert "&lt;script&gt;" in html and "&lt;iframe" in html
    assert "{{ 7 * 7 }}" in html  # shown as written, not evaluated
    c = _parse(html)
    assert all(ref.startswith("#") for ref in c.refs)
    assert MARKUP_TITLE in "".join(c.text)
    assert files["report.pdf"].startswith(b"%PDF")


def test_url_fetcher_serves_only_packaged_assets() -> None:
    fetcher = make_url_fetcher()
    css = fetcher.fetch((TEMPLATES / "report.css").as_uri())
    assert b"@page" in css.read()
    assert fetcher.fetch("data:text/plain,hello").read() == b"hello"
    for url in (
        "http://example.com/a.png",
        "https://example.com/a.css",
        "ftp://example.com/x",
        "file:///etc/passwd",
        (TEMPLATES / ".." / "pyproject.toml").as_uri(),
        "file://remote-host" + str(TEMPLATES / "report.css"),
    ):
        with pytest.raises(RefusedURLError):
            fetcher.fetch(url)
    assert len(fetcher.refused) == 6


def test_a_remote_or_local_resource_fails_the_render(sample: dict) -> None:
    case = sample["run"].case
    when = report_datetime({"SOURCE_DATE_EPOCH": EPOCH})
    for html in (
        '<html><body><img src="file:///etc/passwd"></body></html>',
        '<html><head><link rel="stylesheet" href="http://127.0.0.1:9/x.css"></head></html>',
    ):
        with pytest.raises(RefusedURLError):
            render_archival_pdf(html, case, SAMPLE.read_bytes(), [], when)


# --------------------------------------------------------------------------------------
# Optional blocks
# --------------------------------------------------------------------------------------


def test_verification_section_only_when_the_file_exists(
    sample: dict, tmp_path: Path, quick_charts: None
) -> None:
    case, results = sample["run"].case, sample["run"].results
    when = report_datetime({"SOURCE_DATE_EPOCH": EPOCH})
    html = render_html(case, results, tmp_path, when)
    assert 'id="sec-verification"' not in html
    (tmp_path / "verification.yaml").write_text(
        f"case: {{id: {case.id}, sha256: {case.sha256}}}\n"
        "frequency_response: {longitudinal_max_rel_dev: 1.5e-14, lateral_max_rel_dev: 2.0e-13}\n"
        "monte_carlo:\n"
        "  longitudinal: {sigma_ratio: 1.003, sigma_ratio_stderr: 0.004, N0_ratio: 0.998,"
        " N0_ratio_stderr: 0.006, duration_s: 36000}\n"
        "  lateral: {sigma_ratio: 0.997, sigma_ratio_stderr: 0.005, N0_ratio: 1.01,"
        " N0_ratio_stderr: 0.007, duration_s: 36000}\n",
        encoding="utf-8",
    )
    html = render_html(case, results, tmp_path, when)
    number = len(shown_sections(case, results, True)) - 1  # references come last
    assert 'id="sec-verification"' in html and f"{number}</span> Verification" in html
    assert "1.003" in html and "1.500 × 10⁻¹⁴" in html
    (tmp_path / "verification.yaml").write_text("monte_carlo: [unclosed\n", encoding="utf-8")
    html = render_html(case, results, tmp_path, when)
    assert 'id="sec-verification"' in html and "could not be read" in html
    # The checks of another revision of the case are never shown as this one's.
    (tmp_path / "verification.yaml").write_text(
        "case: {id: x, sha256: 0123abcd}\nmonte_carlo: {longitudinal: {sigma_ratio: 1.003}}\n",
        encoding="utf-8",
    )
    html = render_html(case, results, tmp_path, when)
    assert "another revision of the case file" in html and "1.003" not in html


def test_values_not_computed_are_said_so(sample: dict, tmp_path: Path, quick_charts: None) -> None:
    """Without tail geometry there is no discrete tail load, without a mission block no
    mission analysis: the report says so instead of printing a number."""
    results = sample["run"].results
    no_tail = dataclasses.replace(results.discrete, mu_gt=None, K_gt=None, Y_vt_N=None)
    bare = dataclasses.replace(results, discrete=no_tail, mission=None)
    html = render_html(
        sample["run"].case, bare, tmp_path, report_datetime({"SOURCE_DATE_EPOCH": EPOCH})
    )
    assert "Mission analysis: not computed" in html
    text = re.sub(r"<svg.*?</svg>", "", html, flags=re.S)  # the charts are the sample's here
    assert f"{fmt(results.discrete.Y_vt_N)}" not in text
    assert "not computed: the case has no <code>aircraft.vertical_tail</code> geometry" in text


# --------------------------------------------------------------------------------------
# A real browser
# --------------------------------------------------------------------------------------


def test_html_in_headless_chromium_has_no_errors_and_shows_the_charts(sample: dict) -> None:
    need_chromium()
    sync_api = need_module("playwright.sync_api")
    from PIL import Image

    problems: list[str] = []
    requests: list[str] = []
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(
            executable_path=CHROMIUM,
            args=[
                "--no-sandbox",
                "--disable-gpu",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--no-first-run",
            ],
        )
        try:
            page = browser.new_page(viewport={"width": 1100, "height": 900})
            page.on("console", lambda m: problems.append(m.text) if m.type == "error" else None)
            page.on("pageerror", lambda e: problems.append(str(e)))
            page.on("request", lambda r: requests.append(r.url))
            page.goto(sample["pdf"].with_name("report.html").as_uri(), wait_until="load")
            charts = page.locator("svg.chart")
            assert charts.count() >= 6
            boxes = [charts.nth(i).bounding_box() for i in range(charts.count())]
            assert all(b and b["width"] > 300 and b["height"] > 100 for b in boxes), boxes
            shot = charts.nth(1).screenshot()  # the operating points on Figs. 1-3
            full = page.screenshot(full_page=True)
        finally:
            browser.close()
    assert problems == []
    assert requests == [sample["pdf"].with_name("report.html").as_uri()]
    img = Image.open(io.BytesIO(shot)).convert("RGB")
    w, h = img.size
    colours = img.getcolors(maxcolors=w * h)
    non_white = sum(n for n, c in colours if min(c) < 235)
    assert non_white > 0.03 * w * h, "chart screenshot is (nearly) blank"
    assert len(colours) > 20, "chart screenshot has too few colours to hold curves"
    blue = sum(n for n, (r, g, b) in colours if b - r > 80 and b > 120)
    vermillion = sum(n for n, (r, g, b) in colours if r - b > 80 and r > 150)
    assert blue > 200 and vermillion > 200, "the Okabe-Ito curves are not visible"
    assert Image.open(io.BytesIO(full)).size[1] > 3000


# --------------------------------------------------------------------------------------
# Category rules, tuned gust, V-n diagram (issue 12)
# --------------------------------------------------------------------------------------


def test_category_tuned_gust_and_vn_in_the_report(sample: dict, tmp_path: Path) -> None:
    """A normal-category twin at V_B with the tuned gust and a V-n block: the report says
    "not required for this category" instead of a number, Table 2 has its third column, the
    tuned-gust and V-n sections carry their figures, numbered on after the others."""
    import yaml

    doc = yaml.safe_load(SAMPLE.read_text())
    doc["aircraft"]["category"] = "normal"
    doc["flight"].update({"speed_point": "VB", "max_operating_altitude": "41000 ft"})
    doc["regulation"].update({"discrete": "far23", "tuned_gust": "far25-341a",
                              "flight_profile_alleviation": 0.9})  # fmt: skip
    doc["flight_envelope"] = {"CN_max": 1.4, "VC": "350 kt", "VD": "440 kt"}
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    case = load_case(path)
    results = analyze(case)
    html = render_html(case, results, tmp_path, report_datetime({"SOURCE_DATE_EPOCH": EPOCH}))
    assert html.count("not required for this category") >= 2  # summary and Table 2
    assert "tuned discrete gust (25.341(a))" in html
    assert "Tuned discrete gust (14 CFR 25.341(a))" in html and "V-n diagram" in html
    assert fmt(results.tuned_gust.delta_n) in html
    assert "informative: not a Part 23 requirement" in html
    numbers = [int(n) for n in re.findall(r"<strong>Figure (\d+)\.</strong>", html)]
    assert numbers == list(range(1, len(charts.REPORT_FIGURES) + 4))  # + 2 tuned, + 1 V-n
    for fig_id in ("fig-tuned-gradient", "fig-tuned-history", "fig-vn-diagram"):
        assert f'id="{fig_id}"' in html


def test_without_tuned_gust_the_compliance_matrix_says_so(sample: dict, tmp_path: Path,
                                                       quick_charts: None) -> None:  # fmt: skip
    run = sample["run"]
    html = render_html(
        run.case, run.results, tmp_path, report_datetime({"SOURCE_DATE_EPOCH": EPOCH})
    )
    # A transport airplane without the tuned gust: the compliance matrix says so, and no
    # empty section or Table 2 column stands in the report.
    assert "not computed: not requested (<code>regulation.tuned_gust</code>)" in html
    assert 'id="sec-tuned-gust"' not in html and 'id="sec-vn-diagram"' not in html
    assert "tuned discrete gust (25.341(a))" not in html


def test_a_dryden_report_says_which_spectrum_and_shows_von_karman_beside_it(tmp_path: Path) -> None:
    """turbulence.spectrum: dryden: the method section names the Dryden spectrum, the
    spectra caption and chart show both, the response table has von Kármán rows."""
    import yaml

    doc = yaml.safe_load(SAMPLE.read_text())
    doc["turbulence"]["spectrum"] = "dryden"
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    case = load_case(path)
    results = analyze(case)
    html = render_html(case, results, tmp_path, report_datetime({"SOURCE_DATE_EPOCH": EPOCH}))
    assert 'Dryden (<span class="mono">turbulence.spectrum: dryden</span>)' in html
    assert "One-sided von Kármán in circular frequency (Eq. 4)" not in html
    assert "the Dryden gust PSD (its knee U/L dotted)" in html
    ref = results.von_karman_reference
    assert "von Kármán spectrum" in html and fmt(ref.N0_n_per_s) in html
    plain = render_html(load_case(SAMPLE), analyze(load_case(SAMPLE)), tmp_path,
                        report_datetime({"SOURCE_DATE_EPOCH": EPOCH}))  # fmt: skip
    assert "One-sided von Kármán in circular frequency (Eq. 4)" in plain and "Dryden" not in plain
