"""Captions and alternative texts of the report's figures, written for this airplane.

A caption names what the figure shows and how (line styles, marks) and only what it
shows: a remark about a value that is not computed appears only when one is not. The
alternative text (``<img alt>``, the PDF's /Alt of the Figure; read aloud by a screen
reader) states what a reader sees: the kind of chart, its axes and the values it
marks. Captions use the report's formula notation (typeset by the ``sym`` filter);
alternative texts are plain words.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gustreport.analysis import curves
from gustreport.analysis.results import Results
from gustreport.case import Case
from gustreport.charts.units import Presentation, fmt
from gustreport.render.summary import continuous_paragraph, criteria, paragraph


@dataclass(frozen=True)
class FigureText:
    caption: str  # formula notation, typeset by the template's ``sym`` filter
    alt: str  # plain text


def _n(x: float) -> str:
    return f"{x:.3g}"


def _design_values(case: Case, results: Results, units: Presentation) -> FigureText:
    found = [c for c in criteria(case, results) if c.key in ("continuous", "discrete", "mission")]
    names = {"continuous": "continuous", "discrete": "discrete", "mission": "mission analysis"}
    parts = [
        f"continuous turbulence (Ā·U_σ, rms-based, {continuous_paragraph(results)})",
        f"the discrete gust (K_g and K_gt formulas, peak, "
        f"{paragraph(results.discrete.basis, 'load_factor')})",
    ]
    if results.mission is not None:
        parts.append(f"the mission analysis ({paragraph(results.design.basis, 'mission')})")
    caption = "Design values: " + ", ".join(parts[:-1]) + " and " + parts[-1] + "."
    if results.discrete.Y_vt_N is None:
        caption += (
            " The discrete tail load is not computed (the case gives no vertical-tail "
            "geometry): its bar says so."
        )
    force = units.unit("force")

    def values(key: str, kind: str | None) -> str:
        out = []
        for c in found:
            v = c.values.get(key)
            shown = c.absent.get(key, "not computed") if v is None else (
                f"{_n(units.convert(kind, v))} {force}" if kind else _n(v)
            )  # fmt: skip
            out.append(f"{names[c.key]} {shown}")
        return ", ".join(out)

    alt = (
        "Bar chart of the design values, one bar per criterion. Incremental normal load "
        f"factor Δn: {values('delta_n', None)}. Vertical-tail side load: "
        f"{values('Y_vt', 'force')}."
    )
    return FigureText(caption, alt)


def _operating_point(case: Case, results: Results, units: Presentation) -> FigureText:
    bmax = results.model.beta_max if results.model is not None else None
    r6 = f"integrated to β_max = {bmax:g}" if bmax is not None else "untruncated"
    lo, hi = curves.ZETA_FAMILY[0], curves.ZETA_FAMILY[-1]
    caption = (
        "The case's operating points on the regenerated response-integral charts (the "
        "paper's Figs. 1-3): R_β2, R_β4 and R_β6 against s k0, one row per plane (top: "
        f"longitudinal, bottom: lateral), with the charts' ζ family ({lo:g} to {hi:g}) at "
        "the plane's a k0 and, in black dashes, the curve through the plane's own ζ; "
        f"circle: longitudinal, square: lateral operating point. R_β6 is {r6} and drawn "
        "times (s k0)^(2/3), which removes the common fall of the von Kármán tail and "
        "spreads its ζ family."
    )
    points = []
    outside = []
    for plane in ("longitudinal", "lateral"):
        p = getattr(results, plane)
        R = p.response_integrals
        points.append(
            f"{plane} at s k0 = {_n(p.sk0)}: R β2 = {_n(R.R2)}, R β4 = {_n(R.R4)}, "
            f"R β6 = {_n(R.R6)}"
        )
        if not lo <= p.zeta <= hi:
            outside.append(f"the {plane} ζ = {_n(p.zeta)}")
    if outside:
        caption += (
            f" {' and '.join(outside).capitalize()} lies outside the charts' ζ family: its "
            f"black curve is not one of the family's."
        )
    alt = (
        "Six log-log panels in two rows (longitudinal, lateral) of the response integrals "
        "R β2, R β4 and R β6 (R β6 multiplied by (s k0)^(2/3)) against the gust scale "
        "parameter s k0 from 1 to 1000. Each holds one plane's coloured curves for the "
        "damping ratios of the paper's charts at its a k0, a black dashed curve for its own "
        "damping ratio, and its operating point, a circle (longitudinal) or a square "
        "(lateral): " + "; ".join(points) + "."
    )
    return FigureText(caption, alt)


def _spectra(case: Case, results: Results, units: Presentation) -> FigureText:
    c = curves.spectra_curves(results)
    bmax = c.beta_max
    marks = "ω0 of each mode dashed" + (", β_max ω0 dotted" if bmax is not None else "")
    if c.spectrum == "dryden":
        gust_psd = (
            "the Dryden gust PSD (its knee U/L dotted), the von Kármán one (Eq. 4) dashed grey "
            "for comparison, as are the response PSDs under it"
        )
    else:
        gust_psd = "the von Kármán gust PSD (Eq. 4, its knee U/(1.339 L) dotted)"
    caption = (
        "Input and response power spectral densities against circular frequency, per unit "
        f"gust variance (σ_g = 1 {units.unit('gust_velocity')}): {gust_psd}; Φ = |H|² Φ_g "
        f"for the normal load factor and the vertical-tail side load; {marks}."
    )
    peak_n = float(c.omega[int(np.argmax(c.phi_n))])
    peak_y = float(c.omega[int(np.argmax(c.phi_y))])
    alt = (
        "Three log-log panels against circular frequency in rad/s. Top: the gust spectrum, "
        f"flat below the knee at {_n(c.knee_rad_s)} rad/s and falling above it. Middle: the "
        f"normal-load-factor spectrum, highest near {_n(peak_n)} rad/s, with the short-period "
        f"frequency {_n(c.omega0_n)} rad/s marked. Bottom: the tail-load spectrum, highest "
        f"near {_n(peak_y)} rad/s, with the flat-yaw frequency {_n(c.omega0_y)} rad/s marked."
    )
    return FigureText(caption, alt)


def _peak_words(beta: np.ndarray, gain: np.ndarray) -> str:
    """Where a squared gain is highest: a resonant peak at β ≈ x, or none (a heavily
    damped mode's gain falls from its low-frequency level)."""
    i = int(np.argmax(gain))
    if i == 0 or gain[i] < 1.05 * gain[0]:
        return "no resonant peak (the gain falls from its low-frequency level)"
    return f"a peak at β ≈ {fmt(float(beta[i]), 2)}"


def _frequency_response(case: Case, results: Results, units: Presentation) -> FigureText:
    bmax = results.model.beta_max if results.model is not None else None
    caption = (
        "Squared frequency response functions |H_n|² (Eq. 12) and |H_YVT|² (Eq. 15) against "
        "β = ω/ω0, with the unsteady-lift attenuation |φ|² = exp(−a k0 β) (Eq. 17, solid) "
        "and without it (quasi-steady, dashed); β = 1 dash-dotted"
        + (f", β_max = {bmax:g} dotted." if bmax is not None else ".")
    )
    c = curves.frequency_response_curves(results)
    peaks = {plane: _peak_words(c.beta, g.attenuated) for plane, g in c.planes.items()}
    alt = (
        "Two log-log panels of the squared gain against the frequency ratio from 0.01 to "
        "100 or more: normal load factor (left) and vertical-tail side load (right). "
        f"With the attenuation the normal load factor has {peaks['longitudinal']} and the "
        f"tail load {peaks['lateral']}; the gain then falls, without the attenuation "
        "(dashed) it stays at its high-frequency level. "
        f"Attenuation parameters a k0: longitudinal {_n(results.longitudinal.ak0)}, "
        f"lateral {_n(results.lateral.ak0)}."
    )
    return FigureText(caption, alt)


FRACTION = 0.9
"""The share of an integral the Figure 5 texts locate (where 90 % of it is reached)."""


def beta_reaching(beta: np.ndarray, fraction: np.ndarray, share: float = FRACTION) -> float:
    """The smallest β at which a cumulative fraction reaches ``share`` (log-linear between
    grid points); infinity when it never does on the grid."""
    above = np.flatnonzero(fraction >= share)
    if above.size == 0:
        return float("inf")
    i = int(above[0])
    if i == 0:
        return float(beta[0])
    lo, hi = np.log(beta[i - 1]), np.log(beta[i])
    t = (share - fraction[i - 1]) / (fraction[i] - fraction[i - 1])
    return float(np.exp(lo + t * (hi - lo)))


def _beta_text(b: float) -> str:
    """``'β ≈ 170'``: two significant digits, as read off the chart."""
    return f"β ≈ {fmt(float(f'{b:.2g}'), 2)}" if np.isfinite(b) else "beyond the chart"


def _cumulative(case: Case, results: Results, units: Presentation) -> FigureText:
    planes = curves.cumulative_curves(results)
    pct = f"{100 * FRACTION:.0f} %"
    bmax = results.model.beta_max if results.model is not None else None
    variance, numerator, late = [], [], []
    for plane in ("longitudinal", "lateral"):
        c = planes[plane]
        at_one = float(np.interp(0.0, np.log(c.beta), c.variance_fraction))
        variance.append(
            f"{_beta_text(beta_reaching(c.beta, c.variance_fraction))} ({plane}; "
            f"{100 * at_one:.0f} % at β = 1)"
        )
        b = beta_reaching(c.beta, c.numerator_fraction)
        numerator.append(_beta_text(b))
        late.append(bmax is None or b > bmax)
    consequence = (
        "so N0 depends on the truncation β_max" if any(late)
        else f"so N0 hardly depends on the truncation β_max = {bmax:g}"
    )  # fmt: skip
    caption = (
        "Where the response comes from: partial integrals from 0 to β of Ā² (R_β4 + e R_β2, "
        "solid) and of the numerator of N0² (R_β6 + e R_β4, dashed), each divided by its "
        f"value to infinity; e = e_n or C_2². Ā² reaches {pct} of its value at "
        f"{' and '.join(variance)}; the N0² numerator at {' and '.join(numerator)} "
        f"(longitudinal and lateral), {consequence}."
    )
    kept = []
    for plane in ("longitudinal", "lateral"):
        c = planes[plane]
        if c.kept_at_beta_max is not None and c.ak0 > 0:
            kept.append(f"{plane} {100 * c.kept_at_beta_max:.0f} %")
    alt = (
        "Two panels, fraction of each integral (0 to 1) against the upper limit β on a "
        "log axis, normal load factor (left) and vertical-tail side load (right). The "
        f"variance curve reaches {pct} at {' and '.join(variance)}; the N0 numerator "
        f"curve at {' and '.join(numerator)}."
    )
    if kept and results.model is not None and results.model.beta_max is not None:
        alt += (
            f" At the case's β max = {results.model.beta_max:g} the numerator has "
            f"reached {' and '.join(kept)} of its untruncated value."
        )
    return FigureText(caption, alt)


def _n0_beta_max(case: Case, results: Results, units: Presentation) -> FigureText:
    c = curves.n0_curves(results)
    bmax = c.beta_max
    caption = (
        "N0 of both responses against the truncation β_max of R_β6 (R_β2 and R_β4 to "
        "infinity)"
        + (f"; the case's β_max = {bmax:g} marked (dotted line, circles)" if bmax else "")
        + "; the untruncated values marked by triangles beyond the right edge."
    )
    parts = []
    for plane, name in (("longitudinal", "normal load factor"), ("lateral", "tail load")):
        p = getattr(results, plane)
        curve = c.N0_per_s[plane]
        text = f"{name} from {_n(float(curve[0]))} to {_n(float(curve[-1]))} per second"
        if bmax is not None:
            text += f" ({_n(p.N0_per_s)} at the case's β max)"
        if p.N0_untruncated_per_s is not None:
            text += f", untruncated {_n(p.N0_untruncated_per_s)}"
        parts.append(text)
    alt = (
        "Line chart of the characteristic frequency N0 in 1/s against β max on a log "
        f"axis from {_n(float(c.beta_max_grid[0]))} to {_n(float(c.beta_max_grid[-1]))}: "
        + "; ".join(parts)
        + "."
    )
    return FigureText(caption, alt)


FIGURE_TEXTS = {
    "design_values": _design_values,
    "operating_point": _operating_point,
    "spectra": _spectra,
    "frequency_response": _frequency_response,
    "cumulative": _cumulative,
    "n0_beta_max": _n0_beta_max,
}
"""Caption and alternative text of each report figure (the names of
:data:`gustreport.charts.case.REPORT_FIGURES`)."""


def figure_texts(case: Case, results: Results, units: Presentation) -> dict[str, FigureText]:
    texts = {name: make(case, results, units) for name, make in FIGURE_TEXTS.items()}
    if units.mode == "both":  # the tables give SI and US, a chart one of them
        texts = {
            name: FigureText(t.caption + " The chart is in SI units.", t.alt)
            for name, t in texts.items()
        }
    return texts


def envelope_figure_text(
    units: Presentation, speed_points: list[str], tuned: bool = False
) -> FigureText:
    """The envelope chart's caption and alternative text (``tuned``: with the tuned
    discrete gust of 25.341(a))."""
    if tuned:
        caption = (
            "Δn and Y_VT over pressure altitude for each speed point, the largest over "
            "masses and loadings: continuous turbulence (solid), the Pratt discrete gust "
            "(dashed) and the tuned discrete gust of 25.341(a) (dotted); circles, squares "
            "and triangles mark the critical conditions."
        )
        styles = "continuous solid, Pratt discrete dashed and tuned gust dotted"
        marked = "marked (circle, square, triangle)"
    else:
        caption = (
            "Δn and Y_VT over pressure altitude for each speed point, the largest over "
            "masses and loadings: continuous turbulence (solid) beside the discrete gust "
            "(dashed); circles and squares mark the critical conditions."
        )
        styles = "continuous solid and discrete dashed"
        marked = "circled"
    alt = (
        "Two line charts against pressure altitude in "
        f"{units.unit('length')}: incremental normal load factor (left) and vertical-tail "
        f"side load in {units.unit('force')} (right), one colour per speed point "
        f"({', '.join(speed_points)}), {styles}; the critical "
        f"condition of each design value is {marked}."
    )
    return FigureText(caption, alt)
