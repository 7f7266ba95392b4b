"""The chart style: the palette, figure geometry and log-axis labels of every chart.

The style sheet itself is ``gustreport.mplstyle`` beside this module (fonts, sizes, grid,
the colour cycle, the SVG hash salt); conventions: a colour-blind-safe palette (Okabe-Ito)
with line styles as a second cue, every axis labelled with its unit, text drawn by the
viewer (``svg.fonttype: none``), fixed margins instead of a layout engine.
"""

from __future__ import annotations

import contextlib
import functools
import math
from collections.abc import Callable, Iterator
from importlib import resources
from typing import Any

import matplotlib
from matplotlib.figure import Figure
from matplotlib.legend import Legend
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter, NullLocator

from gustreport.charts.marks import SUB_CLOSE, SUB_OPEN
from gustreport.charts.sizes import FIG_WIDTH_IN

OKABE_ITO = (
    "#0072B2",  # blue
    "#D55E00",  # vermillion
    "#009E73",  # bluish green
    "#CC79A7",  # reddish purple
    "#E69F00",  # orange
    "#56B4E9",  # sky blue
    "#000000",  # black
    "#F0E442",  # yellow (only on dark or as a fill)
)
"""Okabe & Ito (2008) colour-blind-safe palette."""

LINESTYLES = ("-", "--", "-.", ":", (0, (5, 1, 1, 1)), (0, (1, 1)), (0, (8, 2)))


def sub(text: str) -> str:
    """``text`` as a subscript of a chart label: ``"Y" + sub("VT")`` is Y with VT below
    (between :data:`~gustreport.charts.marks.SUB_OPEN` and ``SUB_CLOSE``)."""
    return f"{SUB_OPEN}{text}{SUB_CLOSE}"


Y_VT = "Y" + sub("VT")
U_SIGMA = "U" + sub("σ")
PHI_G, PHI_N, PHI_Y = "Φ" + sub("g"), "Φₙ", "Φ" + sub("YVT")
H_N, H_Y = "|Hₙ|²", "|H" + sub("YVT") + "|²"
N0_N, N0_VT = "N₀ₙ", "N" + sub("0VT")
K_G, K_GT = "K" + sub("g"), "K" + sub("gt")


@functools.cache
def rc() -> dict[str, Any]:
    """The style sheet ``gustreport.mplstyle`` as rc parameters (read once)."""
    path = resources.files(__package__).joinpath("gustreport.mplstyle")
    with resources.as_file(path) as file:
        return dict(matplotlib.rc_params_from_file(file, use_default_template=False))


_ACTIVE = [False]


@contextlib.contextmanager
def chart_style() -> Iterator[None]:
    """The chart style as matplotlib's rc parameters, for a block; nested uses cost
    nothing (setting the parameters validates each of them, a few milliseconds)."""
    if _ACTIVE[0]:
        yield
        return
    with matplotlib.rc_context(rc()):
        _ACTIVE[0] = True
        try:
            yield
        finally:
            _ACTIVE[0] = False


def styled(make: Callable[..., Figure]) -> Callable[..., Figure]:
    """Run a figure function inside the chart style (titles and legends read rcParams
    when they are created, so the whole drawing must happen inside the context)."""

    @functools.wraps(make)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        with chart_style():
            return make(*args, **kwargs)

    return wrapper


def figure(
    height_in: float,
    nrows: int = 1,
    ncols: int = 1,
    *,
    left: float = 0.62,
    right: float = 0.12,
    bottom: float = 0.42,
    top: float = 0.24,
    wgap: float = 0.7,
    hgap: float = 0.5,
    **kw: Any,
) -> tuple[Figure, Any]:
    """A figure of the report's width with fixed margins and gaps [inches].

    Fixed margins rather than matplotlib's constrained layout: the layout engine measured
    every tick label twice and was a third of the chart time; these charts have known
    label sizes, so fixed margins (checked on the rendered pages) serve as well.
    """
    with chart_style():
        fig = Figure(figsize=(FIG_WIDTH_IN, height_in))
        axes = fig.subplots(nrows, ncols, squeeze=False, **kw)
        ax_w = (FIG_WIDTH_IN - left - right - (ncols - 1) * wgap) / ncols
        ax_h = (height_in - top - bottom - (nrows - 1) * hgap) / nrows
        fig.subplots_adjust(
            left=left / FIG_WIDTH_IN,
            right=1 - right / FIG_WIDTH_IN,
            bottom=bottom / height_in,
            top=1 - top / height_in,
            wspace=wgap / ax_w,
            hspace=hgap / ax_h,
        )
    return fig, axes


_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def _power_of_ten(value: float, _pos: Any = None) -> str:
    """'10⁻²' for exact powers of ten, '' otherwise (plain Unicode: no mathtext parsing)."""
    if value <= 0:
        return ""
    exponent = math.log10(value)
    if abs(exponent - round(exponent)) > 1e-9:
        return ""
    n = round(exponent)
    if 0 <= n <= 3:
        return f"{10**n:d}"
    return "10" + str(n).translate(_SUPERSCRIPT)


def finish(fig: Figure) -> Figure:
    """Log axes labelled '10ⁿ' in plain text at the decades, no minor ticks.

    matplotlib's default log labels are mathtext, whose parser is most of the drawing
    time of these charts; plain Unicode superscripts look the same and cost nothing.
    Every tick is a drawn and measured artist (and, in the PDF, laid-out text): the
    decades and the grid through them are enough to read these charts.
    """
    for ax in fig.axes:
        # Grid lines span the axes exactly: clipping them to it draws nothing less and
        # costs the PDF renderer a clip path per line.
        ax.tick_params(which="both", grid_clip_on=False)
        for axis in (ax.xaxis, ax.yaxis):
            # A log axis keeps ticks a chart chose itself (FixedLocator).
            if axis.get_scale() == "log" and isinstance(axis.get_major_locator(), LogLocator):
                axis.set_major_locator(LogLocator(base=10.0, numticks=12))
                axis.set_major_formatter(FuncFormatter(_power_of_ten))
                axis.set_minor_locator(NullLocator())
                axis.set_minor_formatter(NullFormatter())
    return fig


# --------------------------------------------------------------------------------------
# Legends outside the data
# --------------------------------------------------------------------------------------


def legend_right(ax: Any, x: float = 1.02, **kw: Any) -> Legend:
    """A legend beside the axes, to the right of its plotting area (its left edge at
    ``x`` in axes coordinates): it never covers a curve (the figure's right margin must
    leave room for it)."""
    return ax.legend(loc="upper left", bbox_to_anchor=(x, 1.0), **kw)


def legend_below(ax: Any, offset_in: float = 0.42, **kw: Any) -> Legend:
    """A legend under the axes and its x-axis label, ``offset_in`` inches below the
    plotting area (the figure's bottom margin or the gap to the next row must hold it)."""
    height_in = ax.get_position().height * ax.figure.get_figheight()
    return ax.legend(loc="upper left", bbox_to_anchor=(0.0, -offset_in / height_in), **kw)


def figure_legend_below(fig: Figure, handles: list[Any], **kw: Any) -> Legend:
    """One legend for the whole figure, centred under all its axes (the figure's bottom
    margin must hold it)."""
    return fig.legend(handles=handles, loc="lower center", bbox_to_anchor=(0.5, 0.01), **kw)
