"""The size of each figure of a case's report, known before it is drawn (and without
matplotlib): the PDF's layout places a chart by its size alone, so the chart itself is
needed only when the pages are painted (:mod:`gustreport.render.pdf`)."""

from __future__ import annotations

FIG_WIDTH_IN = 6.7
"""The width of every chart [in]: the report's text width."""

FIGURE_HEIGHT_IN = {
    "design_values": 2.4,
    "operating_point": 4.5,
    "spectra": 4.7,
    "frequency_response": 3.0,
    "cumulative": 3.0,
    "n0_beta_max": 2.5,
    "tuned_gradient": 2.6,
    "tuned_history": 2.7,
    "vn_diagram": 4.2,
}
"""The height of each figure of a case's report [in] (the figures of
:mod:`gustreport.charts.plan`)."""


def svg_size(name: str) -> tuple[str, str] | None:
    """The ``width`` and ``height`` attributes of figure ``name``'s SVG (in points, as
    matplotlib's SVG writer spells them: 72 per inch, trailing zeros dropped), or None
    for a figure of unknown size."""
    height_in = FIGURE_HEIGHT_IN.get(name)
    if height_in is None:
        return None
    return f"{_points(FIG_WIDTH_IN)}pt", f"{_points(height_in)}pt"


def _points(inches: float) -> str:
    return f"{inches * 72:f}".rstrip("0").rstrip(".")
