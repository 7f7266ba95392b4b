"""The charts of a case review: the old revision drawn over the new one, from the curves
:func:`gustreport.analysis.review.overlay_curves` computes (arrays in, figures out).

Conventions (beside the report's): the colour tells the plane or the method, the line
tells the revision — the new revision solid, the old one dashed and thinner; in the bar
chart the old revision is a light hatched bar left of the new one.

:func:`review_figures` gives the review's figures, in order, as ``{name: svg text}``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from matplotlib.axes import Axes
from matplotlib.figure import Figure

from gustreport.analysis.review import DesignBar, OverlayCurves, Review, overlay_curves
from gustreport.charts.style import OKABE_ITO, figure, styled
from gustreport.charts.svg import figure_svg

OLD = {"ls": (0, (4, 2)), "lw": 0.9}
NEW = {"ls": "-", "lw": 1.4}
"""Line styles of the old and the new revision."""

PLANE_COLOURS = {"longitudinal": OKABE_ITO[0], "lateral": OKABE_ITO[1]}
METHOD_COLOURS = {"continuous": OKABE_ITO[0], "discrete": OKABE_ITO[1], "tuned": OKABE_ITO[2]}
METHOD_TICKS = {
    "continuous": "continuous\nĀ·$U_\\sigma$ (rms-based)",
    "discrete": "Pratt discrete gust\n$K_g$, $K_{gt}$ (peak)",
    "tuned": "tuned discrete gust\n25.341(a) (peak)",
}


@styled
def spectra_overlay_figure(c: OverlayCurves) -> Figure:
    """The response PSDs Φ_n and Φ_YVT (Eq. 2 with Eqs. 12 and 15, σ_g = 1 m/s) of both
    revisions against ω, each revision's ω0 marked."""
    # legends in the right margin: the curves of both revisions fill the axes' width
    fig, axes = figure(3.9, 2, 1, sharex=True, left=0.72, right=1.75, hgap=0.3)
    old, new = c.spectra
    for ax, plane, unit, title in (
        (axes[0, 0], "longitudinal", "g²/(rad/s)", "Φₙ, normal load factor (Eq. 2 with Eq. 12)"),
        (
            axes[1, 0],
            "lateral",
            "N²/(rad/s)",
            r"$\Phi_{Y_\mathrm{VT}}$, vertical-tail side load (Eq. 2 with Eq. 15)",
        ),
    ):
        colour = PLANE_COLOURS[plane]
        top = 0.0
        for name, s, style in (("old", old, OLD), ("new", new, NEW)):
            phi = s.phi_n if plane == "longitudinal" else s.phi_y
            w0 = s.omega0_n if plane == "longitudinal" else s.omega0_y
            ax.loglog(s.omega, phi, color=colour, label=f"{name} revision", **style)
            ax.axvline(w0, color="0.3", ls=style["ls"], lw=0.7, label=f"{name} ω₀ = {w0:.4g} rad/s")
            top = max(top, float(phi.max()))
        ax.set_ylim(top * 1e-6, top * 3)
        ax.set_ylabel(f"[{unit}]")
        ax.set_title(title)
        ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
    axes[1, 0].set_xlabel("circular frequency ω [rad/s]")
    return fig


@styled
def n0_overlay_figure(c: OverlayCurves) -> Figure:
    """N0 of both planes (Eqs. 21, 23) against the R_6 truncation β_max, both revisions;
    each revision's own β_max and N0 marked (open circle old, filled new)."""
    fig, axes = figure(2.8, left=0.5)
    ax = axes[0, 0]
    for (name, n0, at, style), fill in zip(
        (("old", c.n0[0], c.n0_at_beta_max[0], OLD), ("new", c.n0[1], c.n0_at_beta_max[1], NEW)),
        ("white", None),
        strict=True,
    ):
        for plane, symbol in (("longitudinal", "N₀ₙ"), ("lateral", r"$N_{0,\mathrm{VT}}$")):
            colour = PLANE_COLOURS[plane]
            ax.semilogx(
                n0.beta_max_grid,
                n0.N0_per_s[plane],
                color=colour,
                label=f"{symbol}, {name} revision",
                **style,
            )
            if n0.beta_max is not None:
                ax.plot([n0.beta_max], [at[plane]], "o", color=colour, mfc=fill or colour, ms=4.5)
    ax.set_xlabel("truncation of Rᵦ₆, βₘₐₓ [–]")
    ax.set_ylabel("N₀ [1/s]")
    ax.set_ylim(0, ax.get_ylim()[1] * 1.12)
    ax.set_title("Characteristic frequency against the Rᵦ₆ truncation, old and new revision")
    ax.legend(loc="upper left", ncols=2)
    return fig


@styled
def design_overlay_figure(c: OverlayCurves) -> Figure:
    """Bars of Δn [g] and Y_VT [kN] of every method, the old revision beside the new."""
    fig, axes = figure(2.6, 1, 2, left=0.55, wgap=0.8, bottom=0.55)
    for ax, key, title, unit, scale in (
        (axes[0, 0], "delta_n", "Incremental normal load factor Δn", "g", 1.0),
        (axes[0, 1], "Y_vt_N", r"Vertical-tail side load $Y_\mathrm{VT}$", "kN", 1e-3),
    ):
        bars = [b for b in c.design if b.key == key]
        _bars(ax, bars, scale)
        ax.set_title(title)
        ax.set_ylabel(f"{title.split()[-1]} [{unit}]")
    return fig


def _bars(ax: Axes, bars: Sequence[DesignBar], scale: float) -> None:
    """Old (light, hatched) and new (solid) bars of each method, values written on top."""
    top = 0.0
    for k, bar in enumerate(bars):
        colour = METHOD_COLOURS.get(bar.method.name, OKABE_ITO[3])
        for dx, value, kw in (
            (-0.2, bar.old, {"color": "white", "edgecolor": colour, "hatch": "////"}),
            (0.2, bar.new, {"color": colour, "edgecolor": "black"}),
        ):
            if value is None:
                ax.text(k + dx, 0.0, "not\ncomputed", ha="center", va="bottom", fontsize=6,
                        color="0.35")  # fmt: skip
                continue
            v = value * scale
            top = max(top, v)
            ax.bar([k + dx], [v], width=0.38, lw=0.6, **kw)
            ax.annotate(f"{v:.4g}", (k + dx, v), xytext=(0, 2), textcoords="offset points",
                        ha="center", va="bottom", fontsize=6.5)  # fmt: skip
    labels = [METHOD_TICKS.get(bar.method.name, bar.method.label) for bar in bars]
    ax.set_xticks(range(len(bars)), labels, fontsize=6.5)
    ax.set_xlim(-0.6, len(bars) - 0.4)
    ax.set_ylim(0, 1.22 * top if top > 0 else 1.0)
    ax.grid(axis="x", visible=False)
    ax.text(0.01, 0.98, "left: old, right: new", transform=ax.transAxes, ha="left", va="top",
            fontsize=6.5, color="0.3")  # fmt: skip


REVIEW_FIGURES: tuple[tuple[str, Callable[[OverlayCurves], Figure], str], ...] = (
    (
        "design_values",
        design_overlay_figure,
        "Design values of every method, old revision (hatched, left) beside the new one "
        "(solid, right): continuous turbulence (Ā·U_σ, rms-based), the Pratt discrete gust "
        "(peak), and the tuned discrete gust where the results hold it.",
    ),
    (
        "spectra",
        spectra_overlay_figure,
        "Response PSDs per unit gust variance of both planes, old revision dashed, new solid; "
        "vertical lines at each revision's ω0.",
    ),
    (
        "n0_beta_max",
        n0_overlay_figure,
        "N0 of both planes against the truncation β_max of R_β6 (R_β2, R_β4 to infinity), "
        "old revision dashed, new solid; circles at each revision's own β_max.",
    ),
)
"""(name, figure function, caption) of the review's figures, in the order they appear."""


def review_figures(review: Review) -> dict[str, str]:
    """``{name: svg text}`` of every figure of the review, in order."""
    overlay = overlay_curves(review)
    return {
        name: figure_svg(make(overlay), f"rev-{name.replace('_', '-')}", standalone=False)
        for name, make, _ in REVIEW_FIGURES
    }
