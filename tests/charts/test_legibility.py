"""Charts a reviewer can read: no legend or label over a curve, no text over text, all of
it inside the figure, symbols typeset, one unit per quantity (the report's units).

The geometry is matplotlib's own: every chart is drawn, then the bounding boxes of its
legends and texts (in display units) are compared with each other and with the drawn
data: the points of every line, densified along its segments (an axvline has only two
vertices, and a label can sit on the segment between them), and the bars.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.transforms import Bbox

from gustreport.analysis import analyze
from gustreport.analysis.envelope import evaluate_envelope
from gustreport.case import load_case
from gustreport.charts import case as charts
from gustreport.charts.envelope import envelope_figure
from gustreport.charts.style import SUB_CLOSE, SUB_OPEN, chart_style, finish
from gustreport.charts.units import Presentation
from gustreport.charts.vn import vn_figure

CASES = Path(__file__).resolve().parents[2] / "cases"
TOLERANCE_PX = 0.5


@pytest.fixture(scope="module", params=["paper-sample", "utility-single-us", "light-twin-dive"])
def case_results(request):
    case = load_case(CASES / f"{request.param}.yaml")
    return case, analyze(case)


def _drawn(fig):
    canvas = FigureCanvasAgg(fig)
    with chart_style():
        finish(fig)
        canvas.draw()
    return canvas.get_renderer()


def _shrunk(box: Bbox) -> Bbox:
    return Bbox.from_extents(
        box.x0 + TOLERANCE_PX, box.y0 + TOLERANCE_PX, box.x1 - TOLERANCE_PX, box.y1 - TOLERANCE_PX
    )


def _line_points(ax) -> np.ndarray:
    """Display coordinates of what each line draws, one point per pixel along it,
    limited to the axes (matplotlib clips the rest)."""
    out = []
    box = ax.bbox
    for line in ax.get_lines():
        if not line.get_visible():
            continue
        xy = line.get_transform().transform(line.get_xydata())
        xy = xy[np.all(np.isfinite(xy), axis=1)]
        for (x0, y0), (x1, y1) in itertools.pairwise(xy):
            n = max(2, int(np.hypot(x1 - x0, y1 - y0)) + 1)
            t = np.linspace(0.0, 1.0, n)[:, None]
            out.append((1 - t) * (x0, y0) + t * (x1, y1))
        if len(xy) == 1:
            out.append(xy)
    if not out:
        return np.empty((0, 2))
    pts = np.concatenate(out)
    inside = (pts[:, 0] >= box.x0) & (pts[:, 0] <= box.x1) & (pts[:, 1] >= box.y0)
    return pts[inside & (pts[:, 1] <= box.y1)]


def _drawn_tick_labels(axis) -> list:
    """The tick labels matplotlib draws: those of ticks inside the view interval."""
    lo, hi = sorted(axis.get_view_interval())
    span = 1e-9 * max(abs(lo), abs(hi), 1.0)
    locs = axis.get_majorticklocs()
    ticks = axis.get_major_ticks(len(locs))
    return [t.label1 for t, loc in zip(ticks, locs, strict=True) if lo - span <= loc <= hi + span]


def _texts(fig, renderer) -> list[tuple[str, Bbox, object]]:
    """(text, box, axes or None) of every visible, non-empty text of the figure outside
    legends."""
    out = []
    for ax in fig.axes:
        artists = [ax.title, ax._left_title, ax._right_title, ax.xaxis.label, ax.yaxis.label,
                   *_drawn_tick_labels(ax.xaxis), *_drawn_tick_labels(ax.yaxis)]  # fmt: skip
        for t in artists:
            if t.get_visible() and t.get_text().strip():
                out.append((t.get_text(), t.get_window_extent(renderer), None))
        for t in ax.texts:
            if t.get_visible() and t.get_text().strip():
                out.append((t.get_text(), t.get_window_extent(renderer), ax))
    return out


def _legends(fig) -> list:
    return [a.get_legend() for a in fig.axes if a.get_legend() is not None] + list(fig.legends)


def _clear_of_lines(ax, box: Bbox) -> bool:
    """No point any line of ``ax`` draws lies inside ``box`` (shrunk by the tolerance)."""
    inner = _shrunk(box)
    pts = _line_points(ax)
    hit = (
        (pts[:, 0] > inner.x0) & (pts[:, 0] < inner.x1)
        & (pts[:, 1] > inner.y0) & (pts[:, 1] < inner.y1)
    )  # fmt: skip
    return not hit.any()


def check_legible(name: str, fig, legend_inside=()) -> None:
    """``legend_inside``: the axes whose legend stands inside them by design (the V-n
    diagram's, in the room below the envelope): it is checked against their lines."""
    renderer = _drawn(fig)
    figure_box = fig.bbox
    texts = _texts(fig, renderer)
    legends = [(lg, lg.get_window_extent(renderer)) for lg in _legends(fig)]
    for text, box, _ in texts:
        assert figure_box.contains(box.x0 + 1, box.y0 + 1) and figure_box.contains(
            box.x1 - 1, box.y1 - 1
        ), f"{name}: {text!r} runs off the figure"
    for (t1, b1, _), (t2, b2, _) in itertools.combinations(texts, 2):
        assert not _shrunk(b1).overlaps(_shrunk(b2)), f"{name}: {t1!r} overlaps {t2!r}"
    for legend, box in legends:
        first = legend.get_texts()[0].get_text() if legend.get_texts() else ""
        assert figure_box.contains(box.x0 + 1, box.y0 + 1) and figure_box.contains(
            box.x1 - 1, box.y1 - 1
        ), f"{name}: legend {first!r} runs off the figure"
        for ax in fig.axes:
            if ax in legend_inside and legend is ax.get_legend():
                assert _clear_of_lines(ax, box), f"{name}: legend {first!r} over a line"
                continue
            assert not _shrunk(box).overlaps(ax.bbox), f"{name}: legend {first!r} over an axes"
        for text, tbox, _ in texts:
            assert not _shrunk(box).overlaps(_shrunk(tbox)), f"{name}: legend over {text!r}"
    for (_, b1), (_, b2) in itertools.combinations(legends, 2):
        assert not _shrunk(b1).overlaps(_shrunk(b2)), f"{name}: two legends overlap"
    # Labels inside an axes (bar values, "not computed") stay clear of the lines and bars.
    for text, box, ax in texts:
        if ax is None:
            continue
        inner = _shrunk(box)
        assert _clear_of_lines(ax, box), f"{name}: {text!r} lies on a line"
        for patch in ax.patches:
            assert not inner.overlaps(patch.get_window_extent(renderer)), f"{name}: {text!r}"


@pytest.mark.parametrize("mode", ["SI", "US", "both"])
def test_report_charts_keep_legends_and_labels_clear(case_results, mode) -> None:
    _, results = case_results
    units = Presentation(mode)
    for name, make in charts.REPORT_FIGURES:
        check_legible(name, make(results, units))


def test_the_checker_finds_a_legend_on_the_curves(case_results) -> None:
    """The check itself: a legend placed inside the data (as the charts once had it) fails."""
    _, results = case_results
    fig = charts.n0_beta_max_figure(results)
    ax = fig.axes[0]
    ax.get_legend().remove()
    ax.legend(loc="center")
    with pytest.raises(AssertionError, match="legend"):
        check_legible("n0_beta_max", fig)


def test_the_checker_finds_a_label_crossed_by_a_line(case_results) -> None:
    _, results = case_results
    fig = charts.spectra_figure(results)
    ax = fig.axes[0]
    knee = ax.get_lines()[1].get_xdata()[0]
    ax.text(knee, float(np.sqrt(np.prod(ax.get_ylim()))), "knee", ha="center")
    with pytest.raises(AssertionError, match="lies on a line"):
        check_legible("spectra", fig)


def test_envelope_chart_is_legible() -> None:
    case = load_case(CASES / "light-twin-dive.yaml")
    rows = evaluate_envelope(case).rows
    for mode in ("SI", "US"):
        check_legible("envelope", envelope_figure(rows, Presentation(mode)))


def _all_text(fig) -> list[str]:
    renderer = _drawn(fig)
    texts = [t for t, _, _ in _texts(fig, renderer)]
    for legend in _legends(fig):
        texts += [t.get_text() for t in legend.get_texts()]
        if legend.get_title().get_text():
            texts.append(legend.get_title().get_text())
    return texts


def test_chart_text_is_typeset_and_in_the_reports_units(case_results) -> None:
    """No raw markers (``_``, ``^``, ``$``, ``sqrt``, ``*`` between units); subscript marks
    balanced; in a US report no SI unit, in an SI report no US unit, no kN anywhere."""
    _, results = case_results
    for mode, forbidden in (
        ("SI", (" ft", "lbf", "kt", "slug")),
        ("US", ("[N]", "N²", " m/s", "(m/s)", " m,", "kg")),
    ):
        units = Presentation(mode)
        for name, make in charts.REPORT_FIGURES:
            for text in _all_text(make(results, units)):
                assert text.count(SUB_OPEN) == text.count(SUB_CLOSE), (name, text)
                plain = text.replace(SUB_OPEN, "").replace(SUB_CLOSE, "")
                for marker in ("_", "^", "$", "sqrt", "*", "kN"):
                    assert marker not in plain, (name, mode, text)
                for unit in forbidden:
                    assert unit not in plain, (name, mode, unit, text)


def test_no_chart_label_uses_mathtext_accents():
    r"""mathtext writes an accent (``\bar``, ``\hat``, ...) as a glyph of its own placed by
    per-glyph positions, which the PDF renderer drew over the wrong letters ("Ā" of the
    V-n legend): chart labels write the accented letter itself (Ā, ...)."""
    import re

    package = Path(__file__).resolve().parents[2] / "gustreport" / "charts"
    accents = re.compile(r"\\(bar|hat|tilde|dot|ddot|vec|overline)\b")
    found = [
        f"{p.name}:{n}"
        for p in sorted(package.glob("*.py"))
        for n, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1)
        if accents.search(line)
    ]
    assert found == []


# --------------------------------------------------------------------------------------
# The review of issue 14 (D6-D8, D15, D21): each defect kept fixed
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize("mode", ["SI", "US"])
def test_vn_diagram_labels_stay_clear_of_its_lines(mode) -> None:
    """The design-speed labels above their lines (which stop below them), the gust lines'
    velocities in the legend, and the legend inside the axes clear of every line."""
    results = analyze(load_case(CASES / "utility-single-us.yaml"))
    fig = vn_figure(results.flight_envelope, Presentation(mode))
    check_legible("vn_diagram", fig, legend_inside=fig.axes)
    ax = fig.axes[0]
    labels = [t.get_text().replace(SUB_OPEN, "").replace(SUB_CLOSE, "") for t in ax.texts]
    assert {"VC", "VD"} <= set(labels)
    legend = " ".join(t.get_text() for t in ax.get_legend().get_texts())
    assert ("50 ft/s" if mode == "US" else "15.2 m/s") in legend


def test_vn_diagram_names_the_regulation_in_typeset_text() -> None:
    """The title names the gust envelope's rule (14 CFR 23.333(c)), not the case key
    far23; no mathtext anywhere (its parser costs a tenth of a second)."""
    results = analyze(load_case(CASES / "utility-single-us.yaml"))
    fig = vn_figure(results.flight_envelope, Presentation("US"))
    ax = fig.axes[0]
    assert ax.get_title().endswith("gust lines of 14 CFR 23.333(c)")
    assert "far23" not in ax.get_title()
    texts = [ax.get_title(), ax.get_xlabel(), ax.get_ylabel(), *(t.get_text() for t in ax.texts)]
    texts += [t.get_text() for t in ax.get_legend().get_texts()]
    assert not [t for t in texts if "$" in t]


def test_no_legend_title_is_a_bare_unit(case_results) -> None:
    """A unit belongs with its value ("ω₀ = 6.77 rad/s"), not alone over a legend."""
    _, results = case_results
    for name, make in charts.REPORT_FIGURES:
        for legend in _legends(make(results)):
            title = legend.get_title().get_text()
            assert not title.startswith("["), (name, title)


def test_response_psds_stay_inside_their_axes(case_results) -> None:
    """Every plotted value of Φ_g, Φ_n and Φ_YVT within its panel's limits (none leaves
    the frame at low ω)."""
    _, results = case_results
    for mode in ("SI", "US"):
        fig = charts.spectra_figure(results, Presentation(mode))
        for ax in fig.axes:
            lo, hi = ax.get_ylim()
            for line in ax.get_lines():
                y = np.asarray(line.get_ydata(), dtype=float)
                if line.get_xdata()[0] == line.get_xdata()[-1]:  # an axvline
                    continue
                assert lo <= y.min() and y.max() <= hi, (ax.get_title(), line.get_label())


def test_a_dryden_spectra_chart_keeps_both_spectra_inside(tmp_path) -> None:
    """A Dryden case draws the von Kármán spectra beside its own: both inside the axes."""
    text = (CASES / "paper-sample.yaml").read_text(encoding="utf-8")
    assert "  beta_max: 10\n" in text
    path = tmp_path / "dryden.yaml"
    path.write_text(text.replace("  beta_max: 10\n", "  beta_max: 10\n  spectrum: dryden\n"))
    fig = charts.spectra_figure(analyze(load_case(path)))
    for ax in fig.axes[1:]:
        lo, hi = ax.get_ylim()
        curves = [ln for ln in ax.get_lines() if ln.get_xdata()[0] != ln.get_xdata()[-1]]
        assert len(curves) == 2
        for line in curves:
            y = np.asarray(line.get_ydata(), dtype=float)
            assert lo <= y.min() and y.max() <= hi, (ax.get_title(), line.get_label())


def test_untruncated_n0_is_marked_off_the_curves(case_results) -> None:
    """The untruncated N0 of each plane is a mark beyond the axes' right edge, not a line
    over the plateau of the curve it is the limit of."""
    _, results = case_results
    ax = charts.n0_beta_max_figure(results).axes[0]
    marks = [ln for ln in ax.get_lines() if ln.get_label().startswith("untruncated")]
    assert len(marks) == 2
    for mark in marks:
        assert mark.get_transform() == ax.get_yaxis_transform()
        assert min(mark.get_xdata()) > 1.0 and not mark.get_clip_on()


def test_operating_points_each_plane_on_its_own_row(case_results) -> None:
    """Longitudinal above lateral, each panel's title naming the plane and printing the
    integral to four significant digits as the tables do; the case's curve drawn in a
    style no family curve has; the R_β6 note beside its panels, not over the legend."""
    _, results = case_results
    fig = charts.operating_point_figure(results)
    axes = np.array(fig.axes).reshape(2, 3)
    for row, (plane, short) in enumerate((("longitudinal", "lon."), ("lateral", "lat."))):
        R = getattr(results, plane).response_integrals
        for col, (name, value) in enumerate((("Rᵦ₂", R.R2), ("Rᵦ₄", R.R4), ("Rᵦ₆", R.R6))):
            ax = axes[row, col]
            assert ax.get_title() == f"{name}, {short}: {value:#.4g}"
            lines = [ln for ln in ax.get_lines() if ln.get_marker() == "None"]  # no point
            family = [ln for ln in lines if ln.get_color() != "black"]
            case = [ln for ln in lines if ln.get_color() == "black"]
            assert len(case) == 1 and family
            assert all(ln.get_linestyle() == "-" for ln in family)
            assert case[0].get_linestyle() != "-"
            assert case[0].get_linewidth() < min(ln.get_linewidth() for ln in family)
    assert "βₘₐₓ" in axes[0, 2].get_ylabel()
    assert not fig.legends[0].get_title().get_text()


def test_design_value_ticks_do_not_repeat_the_caption(case_results) -> None:
    """The bars are named by their statistic; the K_g/K_gt formulas are the caption's."""
    _, results = case_results
    fig = charts.design_values_figure(results)
    for ax in fig.axes:
        ticks = [t.get_text() for t in ax.get_xticklabels()]
        assert ticks[:2] == ["continuous\n(rms based)", "discrete\n(peak)"]
        assert not [t for t in ticks if SUB_OPEN in t or "K" in t]


def test_the_checker_finds_the_old_gust_line_label_on_the_envelope() -> None:
    """The check itself: "50 ft/s" where the V-n diagram once printed it (at the end of
    the V_C gust line, on the manoeuvre envelope) fails."""
    results = analyze(load_case(CASES / "utility-single-us.yaml"))
    fe = results.flight_envelope
    fig = vn_figure(fe, Presentation("US"))
    line = next(g for g in fe.gust_lines if g.speed_point == "VC")
    end = line.V_eas_mps * Presentation("US").factor("airspeed")
    fig.axes[0].annotate("50 ft/s", (end, 1 + line.delta_n), xytext=(2, 2),
                         textcoords="offset points", fontsize=6)  # fmt: skip
    with pytest.raises(AssertionError, match="lies on a line"):
        check_legible("vn_diagram", fig, legend_inside=fig.axes)
