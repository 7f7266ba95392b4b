"""The envelope report with the tuned discrete gust of 25.341(a): the critical tuned
conditions (with their critical H) listed beside the continuous and Pratt K_g ones, the
paragraph on the tuned gust, the chart's third line style, the conditions without
tuned-gust values grouped by reason; in the HTML and in the PDF's text."""

from __future__ import annotations

import copy
import datetime as dt
import re

import numpy as np
import pytest
import yaml

from gustreport import load_case
from gustreport.analysis.envelope import critical_document, evaluate_envelope
from gustreport.render.envelope import envelope_html, render_envelope
from tests.analysis.test_envelope_tuned_gust import ENVELOPE, JET
from tests.conftest import write_case
from tests.render.test_report_contents import _pages_text

WHEN = dt.datetime(2026, 12, 1, tzinfo=dt.UTC)


@pytest.fixture(scope="module")
def jet(tmp_path_factory):
    doc = yaml.safe_load(JET.read_text())
    doc["envelope"] = {**copy.deepcopy(ENVELOPE), "altitudes": ["0 ft", "20000 ft"]}
    case = load_case(write_case(tmp_path_factory.mktemp("jet"), doc, "jet.yaml"))
    return case, evaluate_envelope(case)


def _text(html: str) -> str:
    return " ".join(re.sub(r"<[^>]+>", " ", html).split())


def _svg_texts(html: str) -> str:
    start = html.index('<figure id="fig-envelope">')
    svg = html[start : html.index("</figure>", start)]
    texts = re.findall(r"<text[^>]*>.*?</text>", svg, re.S)
    return re.sub(r"\s", "", "".join(re.sub(r"<[^>]+>", "", t) for t in texts))


def test_critical_tuned_conditions_are_listed(jet):
    case, result = jet
    doc = critical_document(case, result)
    (html,) = envelope_html(case, result, doc, WHEN)
    text = _text(html)
    for key in ("tuned_delta_n", "tuned_Y_vt_N"):
        assert key in doc["critical"]
    dn = result.critical["tuned_delta_n"]
    H = dn["tuned_critical_H_longitudinal_m"]
    assert f"tuned discrete gust Δn (25.341(a)), critical H = {H:.3g} m" in text
    assert f"{dn['tuned_delta_n']:.4g}" in text
    assert "tuned discrete gust tail load Y VT (25.341(a)), critical H =" in text
    assert "continuous turbulence Δn" in text and "discrete gust Δn (K g )" in text
    assert "24 conditions have tuned-gust values" in text
    assert "Conditions without tuned-gust values" not in text
    svg = _svg_texts(html)
    assert "tunedgust(25.341(a))" in svg and "critical,tuned" in svg
    assert "dotted" in text and "triangles" in text
    assert "tuned gust dotted; the critical condition of each design value is marked" in html


def test_conditions_without_tuned_values_are_grouped(jet):
    case, result = jet
    result = copy.deepcopy(result)
    rows = result.rows
    for i in (0, 1, 2, 5):
        rows.tuned_reasons[i] = "tuned gust: a reason"
        for name in ("tuned_delta_n", "tuned_Y_vt_N"):
            rows.values[name][i] = np.nan
    (html,) = envelope_html(case, result, critical_document(case, result), WHEN)
    text = _text(html)
    assert "Conditions without tuned-gust values: 4" in text
    assert "0–2, 5 4 0 m tuned gust: a reason" in text


def test_the_pdf_lists_the_critical_tuned_conditions(jet, tmp_path):
    case, result = jet
    doc = critical_document(case, result)
    pdf = tmp_path / "envelope.pdf"
    pdf.write_bytes(render_envelope(case, result, doc, b"csv")["envelope.pdf"])
    text = " ".join(" ".join(_pages_text(pdf)).split())
    assert "tuned discrete gust Δn (25.341(a)), critical H =" in text
    assert "tuned gust (25.341(a))" in text
