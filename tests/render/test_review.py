"""The review document (HTML + PDF/A): contents, attachments, escaping, reproducibility,
and the HTML in a real browser.

Tools that are not Python packages (poppler's pdftotext, Debian's chromium) are installed
by ``.ci/run``; a test that needs one skips when it is missing on a developer machine, and
fails when ``CI=true``.
"""

from __future__ import annotations

import io
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from gustreport import analyze, load_case
from gustreport.analysis.review import NO_CHANGE, review_cases
from gustreport.output.serialize import results_yaml
from gustreport.render.document import report_datetime
from gustreport.render.review import SECTIONS, percent, render_review, render_review_documents
from tests.conftest import SAMPLE, edited_sample, missing, need_module

EPOCH = "1765000000"  # 2025-12-06T05:46:40Z
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
MARKUP_TITLE = '<script>alert("x")</script><img src="file:///etc/passwd"> {{ 7 * 7 }} & \'q\''


def need(tool: str | None, what: str) -> str:
    """The tool's path; a skip without it, a failure on CI (``CI=true``)."""
    if tool is None:
        missing(what, ".ci/run installs it")
    return tool


@pytest.fixture(scope="module")
def changed(tmp_path_factory) -> dict:
    """A flagged review (a larger tail lift slope swaps the governing tail load), rendered
    twice with the same SOURCE_DATE_EPOCH."""
    folder = tmp_path_factory.mktemp("review")
    new = edited_sample(
        folder / "paper-sample-rev2.yaml",
        ("Cm_alpha: -1.03", "Cm_alpha: -0.9"),
        ("lift_curve_slope: 3.0", "lift_curve_slope: 5.0"),
    )
    with pytest.MonkeyPatch.context() as env:
        env.setenv("SOURCE_DATE_EPOCH", EPOCH)
        review = review_cases(SAMPLE, new)
        first, second = render_review(review), render_review(review_cases(SAMPLE, new))
    html = folder / "review.html"
    html.write_bytes(first["review.html"])
    (folder / "review.pdf").write_bytes(first["review.pdf"])
    return {"review": review, "files": first, "again": second, "new": new, "folder": folder}


def pdf_text(path: Path) -> str:
    exe = need(shutil.which("pdftotext"), "pdftotext (poppler-utils)")
    out = subprocess.run([exe, "-enc", "UTF-8", str(path), "-"], check=True, capture_output=True)
    return " ".join(out.stdout.decode("utf-8").split())


def test_two_reviews_with_source_date_epoch_are_byte_identical(changed):
    assert set(changed["files"]) == {"review.html", "review.pdf"}
    for name in ("review.html", "review.pdf"):
        assert changed["files"][name] == changed["again"][name], name
    assert changed["files"]["review.pdf"].startswith(b"%PDF-1.7")


def test_pdf_names_both_revisions_the_changes_and_the_flags(changed):
    review = changed["review"]
    text = pdf_text(changed["folder"] / "review.pdf")
    for _, title in SECTIONS:
        assert title in text, title
    squeezed = text.replace(" ", "")
    assert review.old.sha256 in squeezed and review.new.sha256 in squeezed
    assert "Case review · paper-sample" in text  # running header
    assert "2025-12-06" in text
    assert "derivatives.Cm_alpha" in text and "+12.62 %" in text  # 0.13/1.03
    assert "aircraft.vertical_tail.lift_curve_slope" in text and "+66.67 %" in text  # 2/3
    assert "governing method" in text and "limit load" in text  # the two flags' kinds
    assert f"{review.new.results.discrete.Y_vt_N:.1f}" in text  # 38754.6, six digits
    for figure in ("Figure 1.", "Figure 2.", "Figure 3."):
        assert figure in text
    assert NO_CHANGE not in text.lower()


def test_pdf_is_pdfa3_with_both_revisions_and_both_results_attached(changed):
    from pypdf import PdfReader

    reader = PdfReader(changed["folder"] / "review.pdf")
    attachments = {name: data[0] for name, data in reader.attachments.items()}
    new = changed["new"]
    expected = {
        new.name: new.read_bytes(),
        f"old-{SAMPLE.name}": SAMPLE.read_bytes(),
        "old-results.yaml": results_yaml(analyze(load_case(SAMPLE))).encode(),
        "new-results.yaml": results_yaml(analyze(load_case(new))).encode(),
    }
    assert attachments == expected
    root = reader.trailer["/Root"]
    xmp = root["/Metadata"].get_object().get_data().decode()
    assert 'pdfaid:part="3"' in xmp
    names = root["/Names"]["/EmbeddedFiles"]["/Names"]
    specs = {str(names[i]): names[i + 1].get_object() for i in range(0, len(names), 2)}
    assert specs[new.name]["/AFRelationship"] == "/Source"
    assert {specs[n]["/AFRelationship"] for n in specs if n != new.name} == {"/Data"}
    assert all(
        s["/EF"]["/F"].get_object()["/Subtype"] == "/application/yaml" for s in specs.values()
    )
    assert "Case review" in reader.metadata.title and "paper-sample" in reader.metadata["/Keywords"]
    assert reader.metadata["/CreationDate"].startswith("D:20251206054640")


def test_html_is_self_contained_and_marks_the_flagged_rows(changed):
    html = changed["files"]["review.html"].decode()
    for tag in ("<script", "<link", "<img", "<iframe"):
        assert tag not in html, tag
    for needle in ("http:", "https:", "file:", "@import"):
        assert needle not in html.replace('xmlns="http://www.w3.org/2000/svg"', ""), needle
    assert "default-src 'none'" in html
    assert html.count('<svg class="chart"') == 3
    ids = re.findall(r'\bid="([^"]+)"', html)
    assert len(ids) == len(set(ids))
    # Both flags listed and their marks on the tail-load rows.
    assert 'id="flag-1"' in html and 'id="flag-2"' in html
    row = re.search(r'<tr class="changed flagged">.*?discrete\.Y_vt_N.*?</tr>', html, re.S)
    assert row and 'href="#flag-1"' in row[0] and 'href="#flag-2"' in row[0]
    assert "Case review · " in html  # the running header of the PDF (review.css)


def test_the_no_change_review_says_so_and_is_still_a_full_document(tmp_path, monkeypatch):
    text = SAMPLE.read_text(encoding="utf-8").replace("speed: 244 m/s", "speed: 244 m/s  # TAS")
    same = tmp_path / "commented.yaml"
    same.write_text("# a comment only\n" + text, encoding="utf-8")
    monkeypatch.setenv("SOURCE_DATE_EPOCH", EPOCH)
    files = render_review(review_cases(SAMPLE, same))
    (tmp_path / "review.pdf").write_bytes(files["review.pdf"])
    text = pdf_text(tmp_path / "review.pdf")
    assert "paper-sample: no change in inputs or results." in text
    assert "No change in inputs or results" in text and "No input changed." in text
    assert "No flags" in text
    for _, title in SECTIONS:
        assert title in text, title


def test_case_text_full_of_markup_is_escaped(tmp_path):
    evil = MARKUP_TITLE.replace("'", "''")
    text = SAMPLE.read_text(encoding="utf-8")
    text = re.sub(r"^title: .*$", f"title: '{evil}'", text, count=1, flags=re.M)
    text = text.replace("notes: >\n", 'notes: >\n  </td><iframe src="http://x/"></iframe>\n', 1)
    text = text.replace("id: paper-sample", "id: my_case_2", 1)  # underscores of its own
    new = tmp_path / "evil.yaml"
    new.write_text(text, encoding="utf-8")
    review = review_cases(SAMPLE, new)
    [html] = render_review_documents(
        review, report_datetime({"SOURCE_DATE_EPOCH": EPOCH}), (False,)
    )
    assert "<script" not in html and "<iframe" not in html and "<img" not in html
    assert "&lt;script&gt;" in html and "&lt;iframe" in html
    assert "{{ 7 * 7 }}" in html  # shown as written, not evaluated
    assert {row.key for row in review.inputs} == {"id", "title", "notes"}
    assert "my_case_2: 3 inputs changed" in html and "my<sub>" not in html


def test_relative_changes_are_signed_percentages():
    assert percent(0.5) == "+50.00 %" and percent(-0.25) == "−25.00 %"


def test_html_in_headless_chromium_has_no_errors_and_shows_the_charts(changed):
    executable = need(CHROMIUM, "chromium (Debian package 'chromium')")
    sync_api = need_module("playwright.sync_api")
    from PIL import Image

    page_url = (changed["folder"] / "review.html").as_uri()
    problems: list[str] = []
    requests: list[str] = []
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(
            executable_path=executable,
            args=["--no-sandbox", "--disable-gpu", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--no-first-run"],
        )  # fmt: skip
        try:
            page = browser.new_page(viewport={"width": 1100, "height": 900})
            page.on("console", lambda m: problems.append(m.text) if m.type == "error" else None)
            page.on("pageerror", lambda e: problems.append(str(e)))
            page.on("request", lambda r: requests.append(r.url))
            page.goto(page_url, wait_until="load")
            charts = page.locator("svg.chart")
            assert charts.count() == 3
            boxes = [charts.nth(i).bounding_box() for i in range(3)]
            assert all(b and b["width"] > 300 and b["height"] > 100 for b in boxes), boxes
            shots = [charts.nth(i).screenshot() for i in range(3)]
            flags = page.locator("ol.flag-list li")
            assert flags.count() == 2 and flags.nth(0).is_visible()
        finally:
            browser.close()
    assert problems == []
    assert requests == [page_url]
    for shot in shots:
        img = Image.open(io.BytesIO(shot)).convert("RGB")
        w, h = img.size
        colours = img.getcolors(maxcolors=w * h)
        blue = sum(n for n, (r, g, b) in colours if b - r > 80 and b > 120)
        vermillion = sum(n for n, (r, g, b) in colours if r - b > 80 and r > 150)
        assert blue > 200 and vermillion > 200, "the curves or bars are not visible"
