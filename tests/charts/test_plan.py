"""The plan of a report's figures (charts/plan.py): the figures a case's report holds, in
order, each drawn by the chart functions of charts/case.py, and all of it known without
importing matplotlib (the process that lays out the PDF never draws a chart)."""

from __future__ import annotations

import dataclasses
import subprocess
import sys

import pytest

from gustreport.analysis import analyze
from gustreport.case import load_case
from gustreport.charts import case as charts
from gustreport.charts.plan import (
    CASE_FIGURES,
    TUNED_GUST_FIGURES,
    VN_FIGURES,
    report_drawings,
)
from gustreport.charts.units import Presentation
from tests.conftest import CASES


@pytest.fixture(scope="module")
def us_results():
    return analyze(load_case(CASES / "utility-single-us.yaml"))


def test_the_plan_names_the_report_figures_of_the_chart_functions_in_their_order():
    assert tuple(name for name, _ in charts.REPORT_FIGURES) == CASE_FIGURES


def test_a_case_without_tuned_gust_or_flight_envelope_has_the_six_figures(us_results):
    bare = dataclasses.replace(us_results, tuned_gust=None, flight_envelope=None)
    assert list(report_drawings(bare)) == list(CASE_FIGURES)
    tuned = dataclasses.replace(bare, tuned_gust=object())  # only asked whether it is there
    assert list(report_drawings(tuned)) == [*CASE_FIGURES, *TUNED_GUST_FIGURES]


def test_a_flight_envelope_adds_the_vn_diagram_drawn_as_the_chart_functions_draw_it(us_results):
    units = Presentation("US")
    plan = report_drawings(us_results, units)
    assert list(plan) == [*CASE_FIGURES, *VN_FIGURES]
    assert plan["vn_diagram"]() == charts.draw_figure("vn_diagram", us_results, units)
    assert plan["spectra"]() == charts.report_figures(us_results, units)["spectra"]
    assert "fig-vn-diagram" in plan["vn_diagram"]()


def test_every_planned_figure_has_a_chart_function():
    assert set(charts._OF_RESULTS) == {*CASE_FIGURES, *TUNED_GUST_FIGURES, *VN_FIGURES}


def test_the_plan_and_the_report_view_import_no_matplotlib():
    code = (
        "import sys\n"
        "import gustreport.charts.plan, gustreport.render.report, gustreport.render.pdf\n"
        "print('matplotlib' in sys.modules)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "False"
