"""The tuned discrete gust charts (14 CFR 25.341(a)): U_ds(H), peak response against H and
the response histories, drawn from ``results.tuned_gust`` (arrays in, figures out; nothing
here evaluates physics: the curves are those :mod:`gustreport.analysis.tuned_gust` kept).

:func:`tuned_gust_figures` gives ``{name: svg text}`` in the order the report shows them.
"""

from __future__ import annotations

from matplotlib.figure import Figure

from gustreport.analysis.results import TunedGustResults
from gustreport.charts.sizes import FIGURE_HEIGHT_IN
from gustreport.charts.style import LINESTYLES, OKABE_ITO, figure, styled
from gustreport.charts.units import SI, Presentation


@styled
def gradient_figure(t: TunedGustResults, units: Presentation = SI) -> Figure:
    """U_ds(H) (25.341(a)(4)) and the peak |Δn| and |Y_VT| per gust gradient H, in the
    report's ``units``."""
    fig, axes = figure(
        FIGURE_HEIGHT_IN["tuned_gradient"], 1, 3, left=0.55, wgap=0.62, bottom=0.48, top=0.3
    )
    a0, a1, a2 = axes[0]
    lon, lat = t.longitudinal, t.lateral
    to_length, length = units.factor("length"), units.unit("length")
    a0.plot([h * to_length for h in lon.H_m], [u * units.factor("gust_velocity")
            for u in lon.U_ds_mps], color=OKABE_ITO[6])  # fmt: skip
    a0.set_title(r"$U_\mathrm{ds} = U_\mathrm{ref}\,F_g\,(H/350\ \mathrm{ft})^{1/6}$")
    a0.set_ylabel(rf"$U_\mathrm{{ds}}$ [{units.unit('gust_velocity')} EAS]")
    force = units.unit("force")
    for ax, H, y, crit, value, color, title, unit, scale in (
        (a1, lon.H_m, lon.peak_delta_n, t.critical_H_longitudinal_m, t.delta_n, OKABE_ITO[0],
         "peak |Δn|, vertical gust", "g", 1.0),
        (a2, lat.H_m, lat.peak_Y_vt_N, t.critical_H_lateral_m, t.Y_vt_N, OKABE_ITO[1],
         r"peak $|Y_\mathrm{VT}|$, lateral gust", force, units.factor("force")),
    ):  # fmt: skip
        H = [h * to_length for h in H]
        crit *= to_length
        ax.plot(H, [v * scale for v in y], color=color, marker="o", ms=2.2, lw=1.0)
        ax.plot([crit], [value * scale], "o", mfc="white", mec="black", mew=1.2, ms=6)
        ax.annotate(
            f"critical H = {crit:.1f} {length}\n{value * scale:.4g} {unit}",
            (crit, value * scale),
            xytext=(0.04, 0.06),
            textcoords="axes fraction",
            fontsize=6.5,
            arrowprops={"arrowstyle": "->", "lw": 0.6},
        )
        ax.set_title(title)
        ax.set_ylabel(f"[{unit}]")
        ax.set_ylim(0, max(v * scale for v in y) * 1.15)
    for ax in axes[0]:
        ax.set_xlabel(f"gust gradient H [{length}]")
        ax.set_xlim(t.H_min_m * to_length * 0.95, t.H_max_m * to_length * 1.02)
    return fig


@styled
def history_figure(t: TunedGustResults, units: Presentation = SI) -> Figure:
    """Δn(t) and Y_VT(t) for the positive gust at the critical H and two others (the
    negative gust gives the mirror image), in the report's ``units``."""
    fig, axes = figure(
        FIGURE_HEIGHT_IN["tuned_history"], 1, 2, left=0.58, wgap=0.75, bottom=0.48, top=0.3
    )
    length = units.unit("length")
    for ax, plane, title, unit, scale in (
        (axes[0, 0], "longitudinal", "Δn(t), vertical gust", "g", 1.0),
        (axes[0, 1], "lateral", r"$Y_\mathrm{VT}(t)$, lateral gust", units.unit("force"),
         units.factor("force")),
    ):  # fmt: skip
        curves = [h for h in t.histories if h.plane == plane]
        for k, h in enumerate(curves):
            label = f"H = {units.convert('length', h.H_m):.1f} {length}" + (
                ", critical" if h.critical else ""
            )
            ax.plot(
                h.t_s,
                [v * scale for v in h.response],
                color="black" if h.critical else OKABE_ITO[k],
                ls="-" if h.critical else LINESTYLES[k + 1],
                lw=1.4 if h.critical else 1.0,
                label=label,
            )
        ax.axhline(0.0, color="0.5", lw=0.6)
        ax.set_title(title)
        ax.set_xlabel("time from the entry into the gust t [s]")
        ax.set_ylabel(f"[{unit}]")
        ax.legend(loc="upper right", fontsize=6.0)
    return fig
