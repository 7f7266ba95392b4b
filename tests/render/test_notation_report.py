"""Notation and numbers of the report as a certification reviewer reads them (issue 14):
inputs with the digits they were given and the airspeed they are (TAS, EAS), powers of
ten and not ``2e-05``, one precision per quantity, subscripts that hold the whole
symbol (C_N,max, g_0, C_2 squared), the report's unit symbols, and the shipped case files'
titles and notes written as report text. The HTML is rendered without the PDF."""

from __future__ import annotations

import html as html_lib
import re
from functools import cache

import pytest

from gustreport.analysis import analyze
from gustreport.case import load_case
from gustreport.render.document import report_datetime
from gustreport.render.report import render_documents
from tests.conftest import CASES

SHIPPED = sorted(p.stem for p in CASES.glob("*.yaml"))


@cache
def _html(name: str) -> str:
    case = load_case(CASES / f"{name}.yaml")
    when = report_datetime({"SOURCE_DATE_EPOCH": "1765000000"})
    return render_documents(case, analyze(case), None, when, for_pdf=(False,))[0]


def _text(fragment: str) -> str:
    return " ".join(html_lib.unescape(re.sub(r"<[^>]+>", " ", fragment)).split())


def _input_rows(html: str) -> dict[str, tuple[str, str, str]]:
    """The case-values table: key → (as given, value used, unit), as read."""
    table = html.split("<caption>Case values</caption>", 1)[1].split("</table>", 1)[0]
    rows = {}
    for row in re.findall(r"<tr>(.*?)</tr>", table, flags=re.S)[1:]:
        cells = [_text(c) for c in re.findall(r"<td[^>]*>(.*?)</td>", row, flags=re.S)]
        rows[cells[0]] = tuple(cells[1:4])
    return rows


def test_inputs_have_the_digits_they_were_given():
    rows = _input_rows(_html("utility-single-us"))
    # the case file: attenuation 0.8, beta_max 10, P2 0.002, b2 10 ft/s, P1 1.0, CN_min -0.9
    assert rows["turbulence.attenuation.vertical"][1] == "0.8"
    assert rows["turbulence.beta_max"][1] == "10"
    assert rows["mission.segments.0.P2"][1] == "0.002"
    assert rows["mission.segments.0.b2"][1] == "10"
    assert rows["mission.segments.0.P1"][1] == "1.0"
    assert rows["flight_envelope.CN_min"][:2] == ("−0.9", "−0.9")
    for key, (_, used, _) in rows.items():
        assert not re.search(r"\.\d*000\b", used), (key, used)


def test_a_converted_input_has_at_most_six_digits():
    rows = _input_rows(_html("paper-sample"))
    for key, (_, used, _) in rows.items():
        digits = re.sub(r"\D", "", used.split("×")[0]).lstrip("0")
        assert len(digits) <= 6, (key, used)


def test_input_speeds_say_true_or_equivalent_airspeed():
    rows = _input_rows(_html("utility-single-us"))
    assert rows["flight.speed"] == ("151 kt", "151", "kt TAS")  # schema: true airspeed
    assert rows["mission.segments.1.speed"][2] == "kt TAS"  # schema: true airspeed
    for key in ("VC", "VD", "VF", "stall_speed", "flap_stall_speed"):  # 23.335: EAS
        assert rows[f"flight_envelope.{key}"][2] == "kt EAS", key


def test_a_power_of_ten_is_typeset_as_given():
    rows = _input_rows(_html("utility-single-us"))
    assert rows["mission.rate_per_hour"][:2] == ("2 × 10⁻⁵", "2 × 10⁻⁵")  # 2.0e-5 in the file
    assert "2e-05" not in _text(_html("utility-single-us"))


def test_the_mission_rate_reads_as_in_the_inputs():
    """The mission section and the compliance matrix state the rate with the digits of
    the inputs table (2 × 10⁻⁵, the case's 2.0e-5), not a rounding of it (2.00 × 10⁻⁵)."""
    text = _text(_html("utility-single-us"))
    assert "2 × 10⁻⁵ exceedances per hour" in text
    assert "exceeded 2 × 10⁻⁵ times per hour" in text
    assert "2.00 × 10⁻⁵" not in text


def test_one_precision_per_quantity():
    text = _text(_html("utility-single-us"))
    # W/S = 2950 lbf / 174 ft² = 16.954 lbf/ft²: the V-n table and the V_C minimum alike
    assert "16.95" in text and "16.954" not in text
    assert "altitude 5000 ft" in text and "5000.0 ft" not in text
    assert "altitude 6100 m" in _text(_html("paper-sample"))


@pytest.mark.parametrize(
    "markup",
    [
        "C<sub>N,max</sub>",  # not C<sub>N</sub>,max
        "V<sub>C</sub>",  # the gust-lines table's speed point
        "n<sub>2</sub> (to\u00a0V<sub>C</sub>)",  # one line: no break before V_C
        "Y<sub>VT</sub> = K<sub>gt</sub> ρ<sub>0</sub> U<sub>de</sub> V<sub>e</sub> "
        "a<sub>t</sub> S<sub>t</sub>/2",  # Table 2's symbols, not L_vt, a_vt, S_vt
        "≥ 1.25 V<sub>C</sub>",
    ],
)
def test_the_v_n_tables_typeset_their_symbols(markup):
    assert markup in _html("utility-single-us")


def test_the_v_n_tables_use_the_reports_unit_symbols():
    text = _text(_html("utility-single-us"))
    for raw in (">=", " psf", " fps", "Lvt", "avt", "Svt", "VC )"):
        assert raw not in text, raw
    assert "in lbf/ft²" in text and "25 ft/s" in text


def test_g0_and_c2_squared_are_typeset():
    html = _html("paper-sample")
    assert "W = m g<sub>0</sub> = 77276 N" in html  # 7880 kg × 9.80665 m/s²
    assert "C<sub>2</sub>²" in html and "<sub>2²" not in html


@pytest.mark.parametrize("name", SHIPPED)
def test_the_shipped_case_texts_read_as_report_text(name):
    """A shipped case's title and notes are printed as written: plain report language,
    no case keys, underscores or repository paths."""
    case = load_case(CASES / f"{name}.yaml")
    for text in (case.title, case.notes):
        for raw in ("_", "^", "*", "docs/", "cases/", ".md", ".yaml", ">=", "fps", "psf"):
            assert raw not in text, (name, raw)
    # no hard line breaks inside a paragraph (a folded block keeps only paragraph breaks)
    assert case.notes.strip().count("\n") <= 2, name
