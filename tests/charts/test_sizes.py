"""The size of each report figure known before it is drawn (charts/sizes.py): the PDF's
layout places a chart by that size and needs the drawing only to paint it, so the size
must be the one the drawn SVG declares, for every figure a report can hold."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest

from gustreport.analysis import analyze
from gustreport.case import load_case
from gustreport.charts.plan import CASE_FIGURES, TUNED_GUST_FIGURES, VN_FIGURES, report_drawings
from gustreport.charts.sizes import FIGURE_HEIGHT_IN, svg_size
from gustreport.charts.units import Presentation
from tests.conftest import CASES


def test_the_size_is_spelled_as_matplotlibs_svg_writer_spells_it():
    """72 points per inch, trailing zeros dropped: 6.7 in = 482.4 pt, 2.4 in = 172.8 pt,
    4.7 in = 338.4 pt (by hand)."""
    assert svg_size("design_values") == ("482.4pt", "172.8pt")
    assert svg_size("spectra") == ("482.4pt", "338.4pt")
    assert svg_size("not a report figure") is None


def test_every_figure_a_report_can_hold_has_its_size():
    assert set(FIGURE_HEIGHT_IN) == {*CASE_FIGURES, *TUNED_GUST_FIGURES, *VN_FIGURES}


@pytest.mark.parametrize(
    ("case", "units"),
    [("executive-jet-envelope.yaml", "SI"), ("utility-single-us.yaml", "US")],
)
def test_each_drawn_figure_declares_the_size_known_before(case, units):
    """The tuned gust's figures (the executive jet) and the V-n diagram (the US single)
    included: the root's width, height and viewBox are those of svg_size."""
    results = analyze(load_case(CASES / case))
    plan = report_drawings(results, Presentation(units))
    assert {*TUNED_GUST_FIGURES, *VN_FIGURES} & set(plan)
    for name, draw in plan.items():
        root = ET.fromstring(draw())
        width, height = svg_size(name)
        assert (root.get("width"), root.get("height")) == (width, height), name
        box = f"0 0 {width.removesuffix('pt')} {height.removesuffix('pt')}"
        assert root.get("viewBox") == box, name
