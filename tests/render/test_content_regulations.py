"""The report's regulation content against the regulations' text (REGULATIONS.md): the
regulation-values table (each row's speed point, altitude band and value as the
regulation prints it, the report's units beside), the compliance status of Part 25
criteria in a Part 23 report, the V-n diagram as its own section, the two speeds of the
discrete gust (flight condition and flight envelope), revisions dated after the report,
and what the HTML file says rendered it.

The HTML is rendered with blank charts (charts have their own tests) to keep this fast.
"""

from __future__ import annotations

import dataclasses
import datetime as dt
import html as html_lib
import re

import pytest

from gustreport.analysis import analyze
from gustreport.case import load_case
from gustreport.commands import batch
from gustreport.render import report
from gustreport.render.report import (
    late_revisions,
    regulation_value_text,
    render_documents,
)
from gustreport.render.vn import speed_note
from tests.conftest import CASES, sample_doc, set_key, write_case

FT = 0.3048  # m, exact
KT = 1852 / 3600  # m/s, exact
WHEN = dt.datetime(2025, 12, 6, 5, 46, 40, tzinfo=dt.UTC)  # SOURCE_DATE_EPOCH 1765000000

# REGULATIONS.md, "Derived gust velocities U_de (14 CFR 23.333(c) before the 2017
# rewrite)" and FAR 25 of 1965 "the same 66/50/25 fps values and altitude law": fps EAS.
U_DE_FPS = {
    ("B", "sea level to 20,000 ft"): 66, ("B", "50,000 ft"): 38,
    ("C", "sea level to 20,000 ft"): 50, ("C", "50,000 ft"): 25,
    ("D", "sea level to 20,000 ft"): 25, ("D", "50,000 ft"): 12.5,
}  # fmt: skip
# REGULATIONS.md, FAR 25 Appendix G: U_σ (TAS) at V_C 85 fps from 0 to 30,000 ft, then
# linear to 30 fps at 80,000 ft; at V_B 1.32 ×, at V_D 0.5 × the V_C value.
U_SIGMA_FPS = {"sea level": 85, "30,000 ft": 85, "80,000 ft": 30}
U_SIGMA_FACTOR = {"B": 1.32, "D": 0.5}

U_DE_ROW = re.compile(r"U_de at V_([BCD]), (sea level to 20,000 ft|50,000 ft) = ([\d.]+) ft/s")
U_SIGMA_ROW = re.compile(r"U_σ at V_C, (sea level|[\d,]+ ft) = ([\d.]+) ft/s")
FACTOR_ROW = re.compile(r"U_σ factor at V_([BD]) = ([\d.]+)$")


def _case(tmp_path, name: str, **keys):
    doc = sample_doc()
    for key, value in keys.items():
        set_key(doc, key.replace("__", "."), value)
    return load_case(write_case(tmp_path, doc, f"{name}.yaml"))


VARIANTS = {
    "sample-VC-20013ft": {},
    "sample-VD": {"flight__speed_point": "VD"},
    "sample-VB-low": {"flight__speed_point": "VB", "flight__altitude": "3000 m"},
    "sample-far23-VD": {"flight__speed_point": "VD", "regulation__discrete": "far23"},
    "sample-VC-sea-level": {"flight__altitude": "0 m"},
    "sample-VC-35000ft": {"flight__altitude": "10668 m"},
}


def _cases(tmp_path):
    found = [load_case(p) for p in sorted(CASES.glob("*.yaml"))]
    return found + [_case(tmp_path, name, **keys) for name, keys in VARIANTS.items()]


def test_each_regulation_value_row_is_the_regulations_value_at_the_cases_speed_point(tmp_path):
    """D12: every row names the speed point the case is at and the altitude band of the
    table it comes from, and its value is the regulation's for that point and band."""
    seen = set()
    for case in _cases(tmp_path):
        results = analyze(case)
        point = case.flight.speed_point[1]
        above = case.flight.altitude_m > 20000 * FT
        rows = [regulation_value_text(s.value) for s in results.discrete.sources]
        bands = []
        for text in rows:
            m = U_DE_ROW.search(text)
            assert m, (case.id, text)
            assert m[1] == point, (case.id, text)  # the case's speed point, never another
            assert float(m[3]) == U_DE_FPS[(m[1], m[2])], (case.id, text)
            bands.append(m[2])
            seen.add((m[1], m[2]))
        # the 50,000 ft value only when the case is above 20,000 ft (linear between)
        expected = ["sea level to 20,000 ft", *(["50,000 ft"] if above else [])]
        assert bands == expected, (case.id, rows)
        for src in results.design.sources:
            text = regulation_value_text(src.value)
            if m := U_SIGMA_ROW.search(text):
                assert float(m[2]) == U_SIGMA_FPS[m[1]], (case.id, text)
            elif m := FACTOR_ROW.search(text):
                assert m[1] == point and float(m[2]) == U_SIGMA_FACTOR[point], (case.id, text)
            else:
                pytest.fail(f"{case.id}: a U_σ row without its value: {text!r}")
    assert {("C", "50,000 ft"), ("D", "sea level to 20,000 ft")} <= seen


def test_every_regulation_value_row_shows_a_number(tmp_path):
    """D13: no row is a bare symbol (the App. G U_σ row had no number)."""
    for case in _cases(tmp_path):
        results = analyze(case)
        for block in (results.discrete, results.design):
            for src in block.sources:
                text = regulation_value_text(src.value)
                assert re.search(r" = [\d.]+", text), (case.id, block.basis, text)


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    """The browser HTML and the PDF's HTML of the sample (SI) and the US single, charts
    blank."""
    blank = '<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"></svg>'
    original = report.report_drawings
    report.report_drawings = lambda results, units: {
        name: (lambda: blank) for name in original(results, units)
    }
    try:
        out = {}
        for name in ("paper-sample", "utility-single-us"):
            case = load_case(CASES / f"{name}.yaml")
            results = analyze(case)
            html, for_pdf = render_documents(case, results, None, WHEN, for_pdf=(False, True))
            out[name] = {"case": case, "results": results, "html": html, "for_pdf": for_pdf}
        return out
    finally:
        report.report_drawings = original


def _text(html: str) -> str:
    """The visible text, tags dropped (so V<sub>C</sub> reads VC)."""
    return " ".join(html_lib.unescape(re.sub(r"<[^>]+>", "", html)).split())


def _table(html: str, caption_start: str) -> str:
    m = re.search(r"<table[^>]*>\s*<caption>" + re.escape(caption_start) + r".*?</table>",
                  html, re.S)  # fmt: skip
    assert m, caption_start
    return m[0]


def _section(html: str, key: str) -> str:
    m = re.search(rf'<h2 id="sec-{key}">.*?(?=<h2 id=|</body>)', html, re.S)
    assert m, key
    return m[0]


def test_an_si_report_gives_each_regulation_value_in_si_beside_it(rendered):
    """D14: 50 ft/s (15.24 m/s) in an SI report; the US report keeps ft/s alone."""
    si = _text(_table(rendered["paper-sample"]["html"], "Regulation values used"))
    pairs = re.findall(r"([\d.]+) ft/s \(([\d.]+) m/s\)", si)
    assert len(pairs) == si.count("ft/s") >= 4, si
    for fps, mps in pairs:
        assert float(mps) == pytest.approx(float(fps) * FT, abs=0.006), (fps, mps)
    us = _text(_table(rendered["utility-single-us"]["html"], "Regulation values used"))
    assert "ft/s" in us and "m/s" not in us


def test_the_v_n_diagram_is_a_section_of_its_own(rendered):
    """D20: with a flight envelope, the V-n material is a numbered section in the contents;
    without, neither."""
    html = rendered["utility-single-us"]["html"]
    assert re.search(r'<h2 id="sec-vn"><span class="num">\d+</span> V-n diagram</h2>', html)
    assert 'href="#sec-vn"' in html  # the contents
    vn, discrete = _section(html, "vn"), _section(html, "discrete")
    for caption in ("Design speeds (EAS)", "Gust lines", "Gust or manoeuvre"):
        assert caption in vn and caption not in discrete
    assert 'id="sec-vn"' not in rendered["paper-sample"]["html"]


def test_the_two_speeds_of_the_discrete_gust_are_explained(rendered):
    """D19: U_e of the flight condition (140.17 kt) is not the envelope's V_C (140.0 kt);
    the V-n section says so, with both loads, where its second value appears."""
    us = rendered["utility-single-us"]
    r = us["results"]
    vc = next(s.V_eas_mps for s in r.flight_envelope.speeds if s.name == "VC")
    assert abs(r.flight.equivalent_airspeed_mps - vc) > 0.01  # the case's two speeds differ
    vn = _text(_section(us["html"], "vn"))
    note = vn[vn.index("Two speeds.") : vn.index("Gust lines (Pratt")]
    assert f"VC = {vc / KT:.2f} kt EAS" in note
    assert f"Ue = {r.flight.equivalent_airspeed_mps / KT:.2f} kt EAS" in note
    line = next(g for g in r.flight_envelope.gust_lines if g.speed_point == "VC")
    assert f"n = {r.discrete.n_limit_pos:.3f}" in note and f"n = {line.n_pos:.3f}" in note
    LBF = 0.45359237 * 9.80665
    tail = next(t for t in r.flight_envelope.tail_loads if t.speed_point == "VC")
    assert f"{r.discrete.Y_vt_N / LBF:.1f} lbf" in note and f"{tail.Y_vt_N / LBF:.1f} lbf" in note


def test_no_speed_note_when_the_flight_is_at_the_design_speed(rendered):
    r = rendered["utility-single-us"]["results"]
    vc = next(s.V_eas_mps for s in r.flight_envelope.speeds if s.name == "VC")
    same = dataclasses.replace(r, flight=dataclasses.replace(r.flight, equivalent_airspeed_mps=vc))
    assert speed_note(same) is None and speed_note(r) is not None


def _matrix_rows(html: str) -> list[str]:
    body = re.search(r'<table class="num-table compliance">(.*?)</table>', html, re.S)[1]
    return [_text(row) for row in re.findall(r"<tr>(.*?)</tr>", body, re.S)[1:]]


def test_part_25_continuous_rows_are_supplementary_in_a_part_23_report(rendered):
    """D30: App. G is not a Part 23 requirement: its rows say supplementary, not shown."""
    us = _matrix_rows(rendered["utility-single-us"]["html"])
    continuous = [row for row in us if row.startswith("Continuous turbulence")]
    assert len(continuous) == 3  # design envelope (n, Y_VT) and the mission analysis
    assert all("supplementary: not a requirement of the case's basis" in r for r in continuous)
    discrete = [row for row in us if not row.startswith("Continuous turbulence")]
    assert discrete and not any("supplementary" in r for r in discrete)
    sample = _matrix_rows(rendered["paper-sample"]["html"])  # a transport airplane
    assert not any("supplementary" in row for row in sample if row.startswith("Continuous"))


def test_revisions_dated_after_the_report_are_noted(rendered, tmp_path, monkeypatch):
    """D17: the US single's revisions (2026-10-02, 2026-12-01) postdate a report of
    2025-12-06: a note in the document control and a warning on the console."""
    case = rendered["utility-single-us"]["case"]
    (note,) = late_revisions(case, WHEN)
    assert "revision A (2026-10-02)" in note and "revision B (2026-12-01)" in note
    assert "2025-12-06" in note
    assert late_revisions(case, dt.datetime(2026, 12, 1, tzinfo=dt.UTC)) == []
    (only_b,) = late_revisions(case, dt.datetime(2026, 11, 1, tzinfo=dt.UTC))
    assert "revision B" in only_b and "revision A" not in only_b and " is dated " in only_b
    control = _table(rendered["utility-single-us"]["html"], "Document control")
    assert "date note" in control and "revision A (2026-10-02)" in _text(control)
    assert late_revisions(rendered["paper-sample"]["case"], WHEN) == []  # no document block
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1765000000")
    assert batch._report_warnings(case, True) == (note,)
    assert batch._report_warnings(case, False) == ()


def test_only_the_pdf_says_it_was_rendered_with_weasyprint(rendered):
    for name in ("paper-sample", "utility-single-us"):
        html, for_pdf = rendered[name]["html"], rendered[name]["for_pdf"]
        ident = _text(_section(html, "identification"))
        assert re.search(r"rendered with WeasyPrint \d", _text(_section(for_pdf, "identification")))
        assert not re.search(r"rendered with WeasyPrint", ident)
        assert "the PDF by WeasyPrint" in ident
