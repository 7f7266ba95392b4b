"""The envelope chart: Δn and Y_VT over altitude for each speed point, continuous
beside discrete and the tuned gust, drawn from the envelope's rows
(:mod:`gustreport.analysis.envelope`)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from gustreport.charts.style import (
    K_G,
    OKABE_ITO,
    U_SIGMA,
    Y_VT,
    figure,
    figure_legend_below,
    styled,
)
from gustreport.charts.units import SI, Presentation


@styled
def envelope_figure(rows: Sequence[Mapping[str, Any]], units: Presentation = SI) -> Figure:
    """Δn and Y_VT over altitude, one colour per speed point: continuous (Ā·U_σ, solid)
    beside discrete (K_g, dashed) and, where the envelope has it, the tuned discrete gust
    of 25.341(a) (dotted), each the largest over masses and loadings; the critical
    condition of each is marked (circle: continuous, square: discrete, triangle: tuned).
    ``rows`` are the envelope's table (read by column, fast for any size) or a sequence of
    row dicts; axes in the report's ``units``."""
    force, length = units.unit("force"), units.unit("length")
    tuned = any(not np.all(np.isnan(_values(rows, k))) for k in ("tuned_delta_n", "tuned_Y_vt_N")
                if _has(rows, k))  # fmt: skip
    fig, axes = figure(
        3.9 if tuned else 3.6, 1, 2, left=0.62, wgap=0.85, bottom=1.2 if tuned else 0.95, top=0.3
    )
    panels = (
        (axes[0, 0], ("design_delta_n", "discrete_delta_n", "tuned_delta_n"), 1.0, "Δn [g]",
         "Incremental normal load factor"),
        (axes[0, 1], ("design_Y_vt_N", "discrete_Y_vt_N", "tuned_Y_vt_N"), units.factor("force"),
         f"{Y_VT} [{force}]", "Vertical-tail side load"),
    )  # fmt: skip
    styles = (("-", "o"), ("--", "s"), (":", "^"))[: 3 if tuned else 2]
    point = _column(rows, "speed_point").astype(str)
    h = _column(rows, "altitude_m").astype(float) * units.factor("length")
    points = sorted(set(point.tolist()))
    for ax, keys, scale, ylabel, title in panels:
        for i, sp in enumerate(points):
            color = OKABE_ITO[i % 7]
            for key, (ls, _marker) in zip(keys, styles, strict=False):
                hs, best = _largest_by_altitude(h, _values(rows, key) * scale, point == sp)
                if hs.size:
                    ax.plot(hs, best, ls=ls, color=color)
        for key, (_ls, marker) in zip(keys, styles, strict=False):
            values = _values(rows, key)
            if not np.all(np.isnan(values)):
                top = int(np.argmax(np.where(np.isnan(values), -np.inf, values)))
                ax.plot([h[top]], [values[top] * scale], marker, ms=7,
                        mfc="none", mec="0.1", mew=1.2)  # fmt: skip
        ax.set_xlabel(f"pressure altitude [{length}]")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.set_ylim(bottom=0)
    names = [(f"continuous (Ā·{U_SIGMA})", "continuous"), (f"discrete ({K_G})", "discrete"),
             ("tuned gust (25.341(a))", "tuned")][: len(styles)]  # fmt: skip
    handles = [
        *(Line2D([], [], color=OKABE_ITO[i % 7], label=sp) for i, sp in enumerate(points)),
        *(Line2D([], [], color="0.3", ls=ls, label=name)
          for (ls, _), (name, _) in zip(styles, names, strict=True)),
        *(Line2D([], [], marker=marker, ms=7, mfc="none", mec="0.1", ls="none",
                 label=f"critical, {short}")
          for (_, marker), (_, short) in zip(styles, names, strict=True)),
    ]  # fmt: skip
    figure_legend_below(fig, handles, ncols=3 if tuned else 4)
    return fig


def _has(rows: Sequence[Mapping[str, Any]], key: str) -> bool:
    """Whether the rows have the column (an envelope table or row dicts of a case without
    the tuned gust have no tuned-gust columns)."""
    columns = getattr(rows, "columns", None)
    if columns is not None:
        return key in columns
    return bool(rows) and key in rows[0]


def _column(rows: Sequence[Mapping[str, Any]], key: str) -> np.ndarray:
    column = getattr(rows, "column", None)
    if column is not None:
        return np.asarray(column(key))
    return np.array([r[key] for r in rows], dtype=object)


def _values(rows: Sequence[Mapping[str, Any]], key: str) -> np.ndarray:
    """A value column as floats, NaN where a row has none (a failed condition)."""
    raw = _column(rows, key)
    if raw.dtype.kind == "f":
        return raw
    return np.array([np.nan if v is None else float(v) for v in raw], dtype=float)


def _largest_by_altitude(
    h: np.ndarray, values: np.ndarray, select: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """The distinct altitudes of the selected rows with a value, ascending, and the
    largest value at each."""
    keep = select & ~np.isnan(values)
    altitudes, group = np.unique(h[keep], return_inverse=True)
    best = np.full(altitudes.size, -np.inf)
    np.maximum.at(best, group.ravel(), values[keep])
    return altitudes, best
