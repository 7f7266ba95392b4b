"""Case text reaches the user through many channels; markup in any of it is shown as
written, never interpreted: the report's HTML and PDF text (title, notes, mission segment
names, envelope loading names, in the report's envelope chapter and in the envelope
report), the batch's index.html (titles, case-file names, error messages) and
summary.csv (quoted cells, no spreadsheet formulas). Issue 17: a ``| safe`` on a mission
segment name and an index.html without autoescape survived, as only the title and notes
of one report were probed.
"""

from __future__ import annotations

import csv
import html
import io
import re
import subprocess

import pytest
import yaml

from gustreport import analyze, load_case
from gustreport.analysis.envelope import critical_document, evaluate_envelope
from gustreport.commands.batch import run_batch
from gustreport.render.document import report_datetime
from gustreport.render.envelope import envelope_html
from gustreport.render.report import render_report
from tests.conftest import CASES, need_tool, write_case

EPOCH = "1765000000"
TITLE = "<script>alert(\"t\")</script><img src=x> {{ 7 * 7 }} & 'q'"
NOTES = '</p><iframe src="http://x/"></iframe> notes'
SEGMENT = "<b>climb</b>"
LOADING = "<i>fwd</i>"
FAILING = "<u>unstable</u>"
RAW_TAGS = ("<script", "<img", "<iframe", "<b>", "<i>", "<u>")


def evil_doc() -> dict:
    """The utility case (it has a mission) with markup in its title, notes, a segment
    name, and an envelope block whose loading names are markup (one loading unstable, so
    that the failed-conditions table shows a name too)."""
    doc = yaml.safe_load((CASES / "utility-single-us.yaml").read_text())
    doc["title"], doc["notes"] = TITLE, NOTES
    doc["mission"]["segments"][0]["name"] = SEGMENT
    doc["envelope"] = {
        "altitudes": ["0 ft", "5000 ft"],
        "speeds": [{"speed_point": "VC", "equivalent_airspeed": "140 kt"}],
        "loadings": [{"name": LOADING, "Cm_alpha": -0.7}, {"name": FAILING, "Cm_alpha": 1.5}],
    }
    return doc


@pytest.fixture(scope="module")
def evil(tmp_path_factory):
    folder = tmp_path_factory.mktemp("evil")
    case = load_case(write_case(folder, evil_doc(), "evil.yaml"))
    with pytest.MonkeyPatch.context() as env:
        env.setenv("SOURCE_DATE_EPOCH", EPOCH)
        files = render_report(case, analyze(case))
    (folder / "report.pdf").write_bytes(files["report.pdf"])
    return {"case": case, "html": files["report.html"].decode(), "pdf": folder / "report.pdf"}


def visible_text(page: str) -> str:
    """The text a browser shows: tags dropped, entities decoded, whitespace collapsed."""
    return " ".join(html.unescape(re.sub(r"<[^>]+>", " ", page)).split())


def assert_escaped(page: str, *texts: str) -> None:
    body = page[page.index("<body") :]
    for tag in RAW_TAGS:
        assert tag not in body, tag
    shown = visible_text(body)
    unquoted = body.replace("&#34;", '"').replace("&#39;", "'")  # quotes need no escape
    for text in texts:
        assert html.escape(text, quote=False) in unquoted, text
        assert text in shown, text


def test_report_html_escapes_title_notes_segments_and_loadings(evil):
    assert evil["case"].title == TITLE
    assert_escaped(evil["html"], TITLE, NOTES.strip(), SEGMENT, LOADING, FAILING)
    assert "{{ 7 * 7 }}" in evil["html"]  # shown as written, not evaluated


def test_report_pdf_text_shows_the_markup_as_written(evil):
    exe = need_tool("pdftotext", "poppler-utils")
    out = subprocess.run([exe, "-enc", "UTF-8", str(evil["pdf"]), "-"], check=True,
                         capture_output=True).stdout.decode("utf-8")  # fmt: skip
    text = " ".join(out.split())
    for shown in ("<script>alert(", "<img src=x>", SEGMENT, LOADING, "<iframe"):
        assert shown in text, shown


def test_envelope_report_escapes_loading_names(evil):
    case = evil["case"]
    result = evaluate_envelope(case)
    assert {row["loading"] for row in result.rows} == {LOADING, FAILING}
    assert result.failed_rows  # the unstable loading: its name is in the failed table
    (page,) = envelope_html(case, result, critical_document(case, result),
                            report_datetime({"SOURCE_DATE_EPOCH": EPOCH}))  # fmt: skip
    assert_escaped(page, TITLE, LOADING, FAILING)


def test_batch_index_and_summary_csv_escape_case_text(tmp_path):
    """Two cases (a markup title; a title that a spreadsheet would run as a formula, with
    a comma and quotes), from files whose names are markup, and an invalid case whose
    error message quotes a markup key."""
    first = evil_doc()
    del first["envelope"]
    second = yaml.safe_load((CASES / "paper-sample.yaml").read_text())
    second["title"] = '=HYPERLINK("http://x/", "a, b")'
    broken = yaml.safe_load((CASES / "paper-sample.yaml").read_text())
    broken["id"] = "broken"
    broken["aircraft"]["<b>wing</b>"] = "1 m^2"
    paths = [write_case(tmp_path, first, "<i>one.yaml"),
             write_case(tmp_path, second, "two&<b>.yaml"),
             write_case(tmp_path, broken, "three.yaml")]  # fmt: skip
    out = tmp_path / "out"
    outcomes = run_batch(paths, out, pdf=False)
    assert [o.status for o in outcomes] == ["ok", "ok", "invalid"]
    index = (out / "index.html").read_text(encoding="utf-8")
    assert_escaped(index, TITLE, str(paths[0]), str(paths[1]), "<b>wing</b>")
    rows = list(csv.DictReader(io.StringIO((out / "summary.csv").read_text(encoding="utf-8"))))
    assert [r["case_file"] for r in rows] == [str(p) for p in paths]
    assert rows[0]["title"] == TITLE  # quoted as needed, read back whole
    assert rows[1]["title"] == "'" + second["title"]  # not a formula for a spreadsheet
    assert "<b>wing</b>" in rows[2]["message"]
