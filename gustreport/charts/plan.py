"""Which figures a case's report holds, in the order they appear, each as a function
that draws its SVG text, without importing matplotlib: the figures are drawn where and
when they are needed (a forked child beside the PDF's layout, or the page itself,
:mod:`gustreport.render.beside`), and matplotlib is imported there.
"""

from __future__ import annotations

import functools
from collections.abc import Callable

from gustreport.analysis.results import Results
from gustreport.charts.units import SI, Presentation

CASE_FIGURES = (
    "design_values",
    "operating_point",
    "spectra",
    "frequency_response",
    "cumulative",
    "n0_beta_max",
)
"""The figures of every report, in order (:data:`gustreport.charts.case.REPORT_FIGURES`)."""

TUNED_GUST_FIGURES = ("tuned_gradient", "tuned_history")
"""The tuned gust's figures, in order, when the case asks for the tuned gust."""

VN_FIGURES = ("vn_diagram",)
"""The V-n diagram, when the case gives a flight envelope."""


def report_drawings(results: Results, units: Presentation = SI) -> dict[str, Callable[[], str]]:
    """``{name: draw}`` of every figure of the case's report, in order; ``draw()`` gives
    the figure's SVG text in ``units`` (:func:`gustreport.charts.case.draw_figure`)."""
    names = list(CASE_FIGURES)
    if results.tuned_gust is not None:
        names += TUNED_GUST_FIGURES
    if results.flight_envelope is not None:
        names += VN_FIGURES
    return {name: functools.partial(_draw, name, results, units) for name in names}


def _draw(name: str, results: Results, units: Presentation) -> str:
    from gustreport.charts.case import draw_figure  # matplotlib: only where one is drawn

    return draw_figure(name, results, units)
