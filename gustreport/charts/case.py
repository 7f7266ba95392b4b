"""The charts of one case's report, drawn from the curves :mod:`gustreport.analysis.curves`
computes (arrays in, figures out; nothing here evaluates physics).

:func:`report_figures` gives the report's figures, in order, as ``{name: svg text}``;
:func:`draw_figure` draws one of those :func:`gustreport.charts.plan.report_drawings` names.

Conventions (checked by ``tests/charts``): legends stand outside the plotting areas (to
the right of an axes or under the figure), so they never cover a curve or a marked point;
values of marked points are given in legends and titles, not as labels among the curves;
every dimensional axis is in the report's presentation units (``units``: one unit per
quantity, as in the tables; SI by default); symbols are typeset (Unicode subscripts, or
:func:`~gustreport.charts.style.sub` where Unicode has none: Y_VT, U_σ, K_g), upright
like the report's text. Text is kept short: the figure's caption in the report says the
rest, and every character of a chart costs the PDF renderer a layout of its own.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import FixedLocator, FuncFormatter, NullLocator

from gustreport.analysis import curves
from gustreport.analysis.results import Results
from gustreport.charts.integrals import INTEGRAL_NAMES, r6_note
from gustreport.charts.sizes import FIGURE_HEIGHT_IN
from gustreport.charts.style import (
    H_N,
    H_Y,
    N0_N,
    N0_VT,
    OKABE_ITO,
    PHI_G,
    PHI_N,
    PHI_Y,
    Y_VT,
    chart_style,
    figure,
    figure_legend_below,
    legend_right,
    styled,
)
from gustreport.charts.svg import figure_svg
from gustreport.charts.tuned_gust import gradient_figure, history_figure
from gustreport.charts.units import SI, Presentation, fmt
from gustreport.charts.vn import vn_figure

SPECTRUM_TITLES = {"von-karman": "von Kármán (Eq. 4)", "dryden": "Dryden"}

# --------------------------------------------------------------------------------------
# Spectra and frequency response functions
# --------------------------------------------------------------------------------------


@styled
def spectra_figure(results: Results, units: Presentation = SI) -> Figure:
    """Gust PSD (Eq. 4) and response PSDs Φ_n, Φ_YVT (Eq. 2) against ω, per unit gust
    variance (σ_g = 1 in the report's gust-velocity unit)."""
    c = curves.spectra_curves(results)
    omega, bmax, knee = c.omega, c.beta_max, c.knee_rad_s
    gust, force = units.unit("gust_velocity"), units.unit("force")

    fig, axes = figure(
        FIGURE_HEIGHT_IN["spectra"], 3, 1, sharex=True, left=0.72, right=1.95, hgap=0.28
    )
    a0, a1, a2 = axes[:, 0]
    a0.loglog(omega, c.phi_g, color=OKABE_ITO[6], label=f"{PHI_G}, {SPECTRUM_TITLES[c.spectrum]}")
    knee_text = "U/(1.339 L)" if c.spectrum == "von-karman" else "U/L"
    a0.axvline(knee, color="0.4", ls=":", lw=0.9, label=f"{knee_text} = {knee:.3g} rad/s")
    if c.reference is not None:  # a Dryden case: the von Kármán spectrum beside it
        a0.loglog(omega, c.reference.phi_g, color="0.45", ls="--", lw=0.9,
                  label=f"{PHI_G}, von Kármán (Eq. 4)")  # fmt: skip
    a0.set_ylabel(f"{PHI_G} [({gust})²/(rad/s)]")
    a0.set_title(
        f"Gust: σ = 1 {gust}, L = {units.quantity('length', c.scale_m, 4)}, "
        f"U = {units.quantity('airspeed', c.speed_mps, 4)}"
    )
    legend_right(a0)
    ref = c.reference
    panels = (
        (a1, c.phi_n, None if ref is None else ref.phi_n, c.omega0_n, OKABE_ITO[0], PHI_N,
         "g²/(rad/s)", "load_factor_gain_squared", "normal load factor"),
        (a2, c.phi_y, None if ref is None else ref.phi_y, c.omega0_y, OKABE_ITO[1], PHI_Y,
         f"{force}²/(rad/s)", "force_gain_squared", "vertical-tail side load"),
    )  # fmt: skip
    for ax, phi, phi_ref, w0, color, symbol, unit, kind, name in panels:
        phi = phi * units.factor(kind)
        ax.loglog(omega, phi, color=color, label=symbol)
        if phi_ref is not None:
            ax.loglog(omega, phi_ref * units.factor(kind), color="0.45", ls="--", lw=0.9,
                      label=f"{symbol}, von Kármán")  # fmt: skip
        ax.axvline(w0, color="0.2", ls="--", lw=0.9, label=f"ω₀ = {w0:.3g} rad/s")
        if bmax is not None:
            ax.axvline(bmax * w0, color="0.2", ls=":", lw=0.9,
                       label=f"βₘₐₓ ω₀ = {bmax * w0:.3g} rad/s")  # fmt: skip
        ax.set_ylabel(f"{symbol} [{unit}]")
        shown = phi if phi_ref is None else np.concatenate([phi, phi_ref * units.factor(kind)])
        ax.set_ylim(_floor(shown), shown.max() * 3)
        ax.set_title(name)
        legend_right(ax)
    a2.set_xlabel("ω [rad/s]")
    return fig


def _floor(phi) -> float:
    """The lower limit of a response PSD's axis: the curve's least value over the plotted
    ω (the whole curve stays inside the axes), rounded down to a decade."""
    return 10.0 ** math.floor(math.log10(float(phi[phi > 0].min())))


@styled
def frequency_response_figure(results: Results, units: Presentation = SI) -> Figure:
    """|H_n(β)|² (Eq. 12) and |H_YVT(β)|² (Eq. 15) with and without the attenuation."""
    c = curves.frequency_response_curves(results)
    beta, bmax = c.beta, c.beta_max
    force, gust = units.unit("force"), units.unit("gust_velocity")
    fig, axes = figure(
        FIGURE_HEIGHT_IN["frequency_response"], 1, 2, left=0.72, wgap=0.85, bottom=0.85
    )
    panels = (
        (axes[0, 0], "longitudinal", OKABE_ITO[0], H_N, "Eq. (12)", f"g²/({gust})²",
         "load_factor_gain_squared"),
        (axes[0, 1], "lateral", OKABE_ITO[1], H_Y, "Eq. (15)", f"{force}²/({gust})²",
         "force_gain_squared"),
    )  # fmt: skip
    for ax, plane, color, symbol, eq, unit, kind in panels:
        gains = c.planes[plane]
        k = units.factor(kind)
        ax.loglog(beta, gains.attenuated * k, color=color)
        ax.loglog(beta, gains.quasi_steady * k, color="0.35", ls="--", lw=1.0)
        ax.axvline(1.0, color="0.2", ls="-.", lw=0.8)
        if bmax is not None:
            ax.axvline(bmax, color="0.2", ls=":", lw=0.9)
        ax.set_title(f"{symbol}, {eq}, a k₀ = {gains.ak0:.3g}")
        ax.set_xlabel("β = ω/ω₀ [–]")
        ax.set_ylabel(f"{symbol} [{unit}]")
    handles = [
        Line2D([], [], color="0.2", label="with attenuation exp(−a k₀ β)"),
        Line2D([], [], color="0.35", ls="--", lw=1.0, label="quasi-steady, a = 0"),
        Line2D([], [], color="0.2", ls="-.", lw=0.8, label="β = 1"),
    ]
    if bmax is not None:
        handles.append(Line2D([], [], color="0.2", ls=":", lw=0.9, label=f"βₘₐₓ = {bmax:g}"))
    figure_legend_below(fig, handles, ncols=2)
    return fig


# --------------------------------------------------------------------------------------
# Where the energy is: cumulative integrals and N0 against beta_max
# --------------------------------------------------------------------------------------


@styled
def cumulative_figure(results: Results, units: Presentation = SI) -> Figure:
    """Partial integrals (0 to β) of Ā² and of the N0² numerator, against β.

    Ā² ∝ R_4 + e R_2 (Eqs. 20, 22); N0² ∝ (R_6 + e R_4)/(R_4 + e R_2) (Eqs. 21, 23).
    Each cumulative curve is divided by its value to infinity (the numerator of N0² by
    its untruncated value, or by its value at β_max when that diverges), so the chart
    shows which frequency band carries the response and what the truncation keeps.
    """
    planes = curves.cumulative_curves(results)
    fig, axes = figure(
        FIGURE_HEIGHT_IN["cumulative"],
        1,
        2,
        sharey=True,
        left=0.55,
        wgap=0.25,
        top=0.4,
        bottom=0.78,
    )
    for ax, plane, title in (
        (axes[0, 0], "longitudinal", "normal load factor"),
        (axes[0, 1], "lateral", "vertical-tail side load"),
    ):
        c = planes[plane]
        ax.semilogx(c.beta, c.variance_fraction, color=OKABE_ITO[0])
        ax.semilogx(c.beta, c.numerator_fraction, color=OKABE_ITO[1], ls="--")
        ax.axvline(1.0, color="0.5", ls="-.", lw=0.7)
        if c.beta_max is not None and c.kept_at_beta_max is not None:
            ax.axvline(c.beta_max, color="0.2", ls=":", lw=0.9)
            if c.ak0 > 0:
                title += f"\nN₀² numerator at βₘₐₓ: {100 * c.kept_at_beta_max:.0f} %"
            else:
                title += "\na = 0: the N₀² numerator diverges"
        ax.set_ylim(0, 1.05)
        ax.set_title(title)
        ax.set_xlabel("β = ω/ω₀ [–]")
    axes[0, 0].set_ylabel("fraction of the total [–]")
    bmax = results.model.beta_max if results.model is not None else None
    handles = [
        Line2D([], [], color=OKABE_ITO[0], label="Ā²: Rᵦ₄ + e Rᵦ₂ to β"),
        Line2D([], [], color=OKABE_ITO[1], ls="--", label="N₀² numerator: Rᵦ₆ + e Rᵦ₄ to β"),
        Line2D([], [], color="0.5", ls="-.", lw=0.7, label="β = 1"),
    ]
    if bmax is not None:
        handles.append(Line2D([], [], color="0.2", ls=":", lw=0.9, label=f"βₘₐₓ = {bmax:g}"))
    figure_legend_below(fig, handles, ncols=2)
    return fig


@styled
def n0_beta_max_figure(results: Results, units: Presentation = SI) -> Figure:
    """N0 of both planes against the R_6 truncation β_max (R_2, R_4 to infinity)."""
    c = curves.n0_curves(results)
    bmax, limits = c.beta_max, c.beta_max_grid
    fig, axes = figure(FIGURE_HEIGHT_IN["n0_beta_max"], left=0.5, right=2.05, top=0.26)
    ax = axes[0, 0]
    for plane, color, ls, symbol in (
        ("longitudinal", OKABE_ITO[0], "-", N0_N),
        ("lateral", OKABE_ITO[1], "--", N0_VT),
    ):
        p = getattr(results, plane)
        ax.semilogx(limits, c.N0_per_s[plane], color=color, ls=ls, label=symbol)
        if bmax is not None:
            ax.plot([bmax], [p.N0_per_s], "o", color=color, ms=4, ls="none",
                    label=f"at βₘₐₓ: {p.N0_per_s:.3g} 1/s")  # fmt: skip
        if p.N0_untruncated_per_s is not None:  # a mark outside the right edge
            ax.plot([1.025], [p.N0_untruncated_per_s], "<", color=color, ms=5, ls="none",
                    transform=ax.get_yaxis_transform(), clip_on=False,
                    label=f"untruncated: {p.N0_untruncated_per_s:.3g} 1/s")  # fmt: skip
    if bmax is not None:
        ax.axvline(bmax, color="0.2", ls=":", lw=0.9, label=f"βₘₐₓ = {bmax:g}")
    ax.set_xlabel("βₘₐₓ, truncation of Rᵦ₆ [–]")
    ax.set_ylabel("N₀ [1/s]")
    ax.set_ylim(0, ax.get_ylim()[1] * 1.05)
    legend_right(ax, x=1.06)
    return fig


# --------------------------------------------------------------------------------------
# The case's operating points on the regenerated Figs. 1-3
# --------------------------------------------------------------------------------------

OPERATING_POINT_SK0 = 40
"""Points per curve of the operating-point chart (42 curves): smooth over three decades
at print size, the curves being smooth in log-log (drawn at 200 dpi, no grey level
differs by more than 25 of 255 from 80 points); every point costs the PDF renderer too."""

PLANE_ROWS = {"longitudinal": ("lon.", "o"), "lateral": ("lat.", "s")}
"""Each plane's row of the operating-point chart: its short name and its point's marker."""

CASE_CURVE = {"color": "black", "ls": (0, (3, 3)), "lw": 0.9}
"""The curve through a plane's exact ζ: black dashes over the family (whose lines are
wider), so that the family curve of the nearest ζ shows between and beside the dashes."""

R6_COMPENSATION = 2 / 3
"""R_β6 is drawn times (s k0)^(2/3): the von Kármán tail, Φ ∝ (L ω/U)^(-5/3) (Eq. 4),
makes every R fall as (s k0)^(-2/3) at large s k0, so that R_β6's ζ family (spread by a
factor 1.6 for ζ = 0.05-0.5) is a thin band across three decades; the product is nearly
flat in s k0 and the family spreads over the panel."""

R6_TICKS = (0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000)


@styled
def operating_point_figure(results: Results, units: Presentation = SI) -> Figure:
    """The case's two operating points on regenerated Figs. 1-3, one row per plane
    (longitudinal, lateral), one column per R_β2, R_β4, R_β6 against s k0.

    Each panel holds the ζ family of the paper's charts at the plane's a k0 (colour: ζ),
    the curve through the plane's exact ζ (black dashes) and the operating point (circle,
    square); its value, as the tables print it, is in the panel's title. R_β6 is drawn
    times (s k0)^(2/3) (:data:`R6_COMPENSATION`).
    """
    bmax = results.model.beta_max if results.model is not None else None
    height, top, bottom, hgap = FIGURE_HEIGHT_IN["operating_point"], 0.24, 1.08, 0.38
    fig, axes = figure(
        height, 2, 3, sharex=True, left=0.62, right=0.42, wgap=0.5, hgap=hgap, bottom=bottom,
        top=top,
    )  # fmt: skip
    points = curves.operating_points(results, points=OPERATING_POINT_SK0)
    for row, point in enumerate(points):
        short, marker = PLANE_ROWS[point.plane]
        for col, family in enumerate(point.families):
            ax, j = axes[row, col], family.j
            scale = family.sk0**R6_COMPENSATION if j == 3 else 1.0
            for iz in range(len(family.zeta_values)):
                ax.loglog(family.sk0, family.R[0, iz] * scale, color=OKABE_ITO[iz % 7], lw=1.3)
            ax.loglog(family.sk0, point.exact[:, j] * scale, **CASE_CURVE)
            value = point.values[col]
            at = point.sk0**R6_COMPENSATION if j == 3 else 1.0
            ax.plot([point.sk0], [value * at], marker, mfc="white", mec="black", mew=1.2, ms=5.5)
            ax.set_xlim(family.sk0[0], family.sk0[-1])
            if j == 3:  # about one decade: 1-2-5 ticks
                ax.yaxis.set_major_locator(FixedLocator(R6_TICKS))
                ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _pos: f"{v:g}"))
                ax.yaxis.set_minor_locator(NullLocator())
            ax.set_title(f"{INTEGRAL_NAMES[j]}, {short}: {fmt(value)}")
        axes[row, 0].set_ylabel(f"{point.plane}: R [–]")
    for ax in axes[1, :]:
        ax.set_xlabel("s k₀ [–]")
    r6 = axes[0, 2].yaxis
    r6.set_label_position("right")
    r6.set_label_text(f"{INTEGRAL_NAMES[3]} · ∛(s k₀)² [–], {r6_note(bmax)}")
    row_in = (height - top - bottom - hgap) / 2
    r6.set_label_coords(1.06, -hgap / 2 / row_in)  # centred on both rows
    zetas = points[0].families[0].zeta_values
    handles = [
        Line2D([], [], color=OKABE_ITO[i % 7], lw=1.3, label=f"ζ = {z:g}")
        for i, z in enumerate(zetas)
    ]
    handles.append(Line2D([], [], **CASE_CURVE, label="the plane's exact ζ"))
    for p in points:
        _, marker = PLANE_ROWS[p.plane]
        label = f"{p.plane}: a k₀ = {fmt(p.ak0)}, ζ = {fmt(p.zeta)}"
        handles.append(Line2D([], [], ls="none", marker=marker, mfc="white", mec="black",
                              mew=1.2, ms=5.5, label=label))  # fmt: skip
    figure_legend_below(fig, handles, ncols=3)
    return fig


# --------------------------------------------------------------------------------------
# Design values
# --------------------------------------------------------------------------------------


def _bar_label(value: float) -> str:
    """A bar's value as the tables print it: four significant digits, no exponent."""
    from gustreport.charts.units import fmt

    return fmt(value)


@styled
def design_values_figure(results: Results, units: Presentation = SI) -> Figure:
    """Bars of Δn [g] and Y_VT: continuous (Ā·U_σ) beside discrete (K_g formula), and
    the mission analysis when the case has one."""
    cont, disc, mission = results.design, results.discrete, results.mission
    # Each bar by its statistic only: its formula is the caption's (a tick label naming
    # K_g and K_gt under both panels repeated it, and held for one panel each).
    bars = [
        ("continuous\n(rms based)", cont.delta_n, cont.Y_vt_N),
        ("discrete\n(peak)", disc.delta_n, disc.Y_vt_N),
    ]
    if mission is not None:
        bars.append(("mission\nanalysis", mission.delta_n, mission.Y_vt_N))
    force = units.unit("force")
    fig, axes = figure(FIGURE_HEIGHT_IN["design_values"], 1, 2, left=0.62, wgap=0.85, bottom=0.5)
    for ax, title, ylabel, kind, index in (
        (axes[0, 0], "incremental normal load factor", "Δn [g]", None, 1),
        (axes[0, 1], "vertical-tail side load", f"{Y_VT} [{force}]", "force", 2),
    ):
        scale = units.factor(kind) if kind else 1.0
        shown = []
        for k, bar in enumerate(bars):
            value = bar[index]
            if value is None:
                why = (
                    "not\ncomputed"
                    if k != 1 or not _not_required(results, kind)
                    else "not required\nfor this\ncategory"
                )
                ax.text(k, 0.0, why, ha="center", va="bottom", color="0.35")
                continue
            v = float(value) * scale
            shown.append(v)
            ax.bar([k], [v], width=0.55, color=OKABE_ITO[k], edgecolor="black", lw=0.6)
            ax.annotate(_bar_label(v), (k, v), xytext=(0, 2), textcoords="offset points",
                        ha="center", va="bottom")  # fmt: skip
        ax.set_xticks(range(len(bars)), [b[0] for b in bars])
        ax.set_xlim(-0.6, len(bars) - 0.4)
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.grid(axis="x", visible=False)
        top = max(shown, default=1.0)
        ax.set_ylim(0, 1.22 * top if top > 0 else 1.0)
    return fig


def _not_required(results: Results, kind: str | None) -> bool:
    """True when the category requires no discrete gust here (Δn: ``kind`` None; the
    tail load: "force")."""
    req = results.discrete.requirement
    rule = None if req is None else (req.delta_n if kind is None else req.Y_vt)
    return rule is not None and rule.required is False


REPORT_FIGURES: tuple[tuple[str, Callable[..., Figure]], ...] = (
    ("design_values", design_values_figure),
    ("operating_point", operating_point_figure),
    ("spectra", spectra_figure),
    ("frequency_response", frequency_response_figure),
    ("cumulative", cumulative_figure),
    ("n0_beta_max", n0_beta_max_figure),
)
"""The report's figures, in the order they appear (the names of
:data:`gustreport.charts.plan.CASE_FIGURES`); each ``make(results, units)``."""

_OF_RESULTS: dict[str, tuple[Callable[..., Figure], Callable[[Results], object]]] = {
    **{name: (make, lambda r: r) for name, make in REPORT_FIGURES},
    "tuned_gradient": (gradient_figure, lambda r: r.tuned_gust),
    "tuned_history": (history_figure, lambda r: r.tuned_gust),
    "vn_diagram": (vn_figure, lambda r: r.flight_envelope),
}
"""Each figure of :func:`gustreport.charts.plan.report_drawings`: its function, and the
part of the results it draws."""


def draw_figure(name: str, results: Results, units: Presentation = SI) -> str:
    """The SVG text (inline in the report) of figure ``name`` of the case's report."""
    make, part = _OF_RESULTS[name]
    return figure_svg(make(part(results), units), f"fig-{name.replace('_', '-')}", standalone=False)


def report_figures(results: Results, units: Presentation = SI) -> dict[str, str]:
    """``{name: svg text}`` of every figure of the report, in order, in ``units``."""
    with chart_style():  # one style context for all figures
        return {name: draw_figure(name, results, units) for name, _ in REPORT_FIGURES}
