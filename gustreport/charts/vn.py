"""The V-n diagram (14 CFR 23.333(d), 25.333) from ``results.flight_envelope``: the
manoeuvre envelope, the gust lines and their envelope, the flap envelope, the design speeds
and the case's condition with its discrete and continuous load factors (arrays in, figure
out: the curves are those :mod:`gustreport.analysis.flight_envelope` computed).
"""

from __future__ import annotations

import math

from matplotlib.figure import Figure

from gustreport import regulations
from gustreport.analysis.results import FlightEnvelopeResults
from gustreport.charts.sizes import FIGURE_HEIGHT_IN
from gustreport.charts.style import K_G, OKABE_ITO, U_SIGMA, figure, styled, sub
from gustreport.charts.units import SI, Presentation


@styled
def vn_figure(fe: FlightEnvelopeResults, units: Presentation = SI) -> Figure:
    """Manoeuvre envelope (solid), gust lines (thin) and gust envelope (dashed), flap
    envelope (dotted), design speeds (vertical lines), the case's condition (markers);
    speeds in the report's ``units``."""
    to_speed = units.factor("airspeed")
    c = fe.curves
    if c is None:
        raise ValueError("these results carry no V-n curves (read from a file?): analyze the case")
    fig, axes = figure(FIGURE_HEIGHT_IN["vn_diagram"], left=0.6, bottom=0.5, top=0.3, right=0.15)
    ax = axes[0, 0]
    V = [v * to_speed for v in c.V_mps]
    ax.plot(V, c.manoeuvre_upper, color=OKABE_ITO[0], lw=1.5, label="manoeuvre envelope")
    ax.plot(V, c.manoeuvre_lower, color=OKABE_ITO[0], lw=1.5)
    ax.plot(V, c.gust_upper, color=OKABE_ITO[1], ls="--", lw=1.3, label=f"gust envelope ({K_G})")
    ax.plot(V, c.gust_lower, color=OKABE_ITO[1], ls="--", lw=1.3)
    top = max(x for x in c.manoeuvre_upper + c.gust_upper if not math.isnan(x))
    lines = [line for line in fe.gust_lines if line.speed_point != "VF"]
    for line in lines:
        end = line.V_eas_mps * to_speed
        slope = line.delta_n / end
        ax.plot([0, end], [1, 1 + slope * end], color=OKABE_ITO[1], lw=0.5, alpha=0.6)
        ax.plot([0, end], [1, 1 - slope * end], color=OKABE_ITO[1], lw=0.5, alpha=0.6)
    if lines:  # their velocities in the legend: a label among the lines crossed them
        label = _gust_lines_label(lines, units)
        ax.plot([], [], color=OKABE_ITO[1], lw=0.5, alpha=0.6, label=label)
    if c.V_flaps_mps:
        Vf = [v * to_speed for v in c.V_flaps_mps]
        ax.plot(Vf, c.flaps_upper, color=OKABE_ITO[2], ls=":", lw=1.4, label="flaps extended")
        ax.plot(Vf, c.flaps_gust_upper, color=OKABE_ITO[2], ls="-.", lw=0.8, label="flap gust")
        ax.plot(Vf, c.flaps_gust_lower, color=OKABE_ITO[2], ls="-.", lw=0.8)
    bottom = min(-1.0, *(n for n in c.manoeuvre_lower + c.gust_lower if not math.isnan(n)))
    ymin = bottom - 1.4  # room for the legend below the envelope
    ax.axhline(0.0, color="0.4", lw=0.6)
    ax.axhline(1.0, color="0.7", lw=0.5)
    for s in fe.speeds:
        if s.name == "VSF":
            continue
        x = s.V_eas_mps * to_speed
        # The line stops below its label (above the envelope) and above the legend.
        ax.plot([x, x], [bottom - 0.2, top * 1.04], color="0.55", ls=":", lw=0.7)
        ax.text(x, top * 1.06, _speed_name(s.name), ha="center", va="bottom", fontsize=6.5,
                color="0.25")  # fmt: skip
    x = fe.condition_V_eas_mps * to_speed
    if fe.condition_n_discrete is not None:
        ax.plot([x, x], fe.condition_n_discrete, "s", color=OKABE_ITO[1], ms=4.5,
                label="case: discrete 1 ± Δn")  # fmt: skip
    ax.plot([x, x], fe.condition_n_continuous, "o", mfc="white", mec=OKABE_ITO[3], mew=1.2,
            ms=5, label=f"case: continuous 1 ± Āₙ·{U_SIGMA}")  # fmt: skip
    ax.set_xlim(0, max(V) * 1.04)
    ax.set_ylim(ymin, top * 1.15)
    ax.set_xlabel(f"equivalent airspeed V{sub('e')} [{units.unit('airspeed')} EAS]")
    ax.set_ylabel("load factor n [–]")
    who = fe.category or "category not given"
    ax.set_title(
        f"V-n diagram, {who}, {units.quantity('mass', fe.mass_kg, 4)}, "
        f"{units.quantity('length', fe.altitude_m)}; gust lines of "
        f"{_gust_envelope_rule(fe.discrete_basis)}"
    )
    ax.legend(loc="lower left", fontsize=6.0, ncols=3)
    return fig


def _speed_name(name: str) -> str:
    """A design speed's name typeset: ``"VS1"`` as V with S1 below."""
    return "V" + sub(name[1:])


def _gust_lines_label(lines: list, units: Presentation) -> str:
    """The legend entry of the gust lines: each line's U_de at its speed point."""
    gust = units.unit("gust_velocity")
    each = ", ".join(
        f"{units.convert('gust_velocity', ln.U_de_mps):.3g} {gust} to {_speed_name(ln.speed_point)}"
        for ln in lines
    )
    return f"gust lines: U{sub('de')} {each}"


def _gust_envelope_rule(basis: str) -> str:
    """The rule the gust lines come from, as the discrete basis cites it first:
    "14 CFR 23.333(c)" of far23's "14 CFR 23.333(c) (gust envelope; ...) and 23.341(c)"."""
    return regulations.load_discrete_basis(basis).citation.split(" (", 1)[0]
