"""Charts: reproducible, self-contained SVG with modest paths; Figs. 1-3 regenerated."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure

from gustreport.analysis import analyze
from gustreport.case import load_case
from gustreport.charts import case as charts
from gustreport.charts import paper, style
from gustreport.charts.svg import figure_svg
from gustreport.core.integrals import response_integrals

SAMPLE = Path(__file__).resolve().parents[2] / "cases" / "paper-sample.yaml"


@pytest.fixture(scope="module")
def results():
    return analyze(load_case(SAMPLE))


@pytest.fixture(scope="module")
def svgs(results) -> dict[str, str]:
    return charts.report_figures(results)


def test_report_figures_are_the_issue_list(svgs: dict[str, str]) -> None:
    assert list(svgs) == [
        "design_values",
        "operating_point",
        "spectra",
        "frequency_response",
        "cumulative",
        "n0_beta_max",
    ]


def test_svg_is_inline_ready_and_self_contained(svgs: dict[str, str]) -> None:
    for name, svg in svgs.items():
        assert svg.startswith("<svg ") and svg.rstrip().endswith("</svg>"), name
        for forbidden in (
            "<?xml",
            "<!DOCTYPE",
            "<metadata",
            "<!--",
            "http",
            "file:",
            "xlink:",
            "<image",
            "<script",
            "Date",
        ):
            assert forbidden not in svg, (name, forbidden)
        assert all(u.startswith("#") for u in re.findall(r'href="([^"]*)"', svg))


def test_svg_ids_are_prefixed_and_unique_across_figures(svgs: dict[str, str]) -> None:
    ids = [i for svg in svgs.values() for i in re.findall(r'\bid="([^"]+)"', svg)]
    assert len(ids) == len(set(ids))
    for name, svg in svgs.items():
        prefix = "fig-" + name.replace("_", "-") + "-"
        assert all(i.startswith(prefix) for i in re.findall(r'\bid="([^"]+)"', svg))
        targets = set(re.findall(r'\bid="([^"]+)"', svg))
        refs = re.findall(r'(?:href="#|url\(#)([^")]+)', svg)
        assert refs and set(refs) <= targets, name


def test_svg_is_reproducible(results, svgs: dict[str, str]) -> None:
    again = charts.report_figures(results)
    assert again == svgs


def test_paths_have_modest_point_counts(svgs: dict[str, str]) -> None:
    for name, svg in svgs.items():
        for d in re.findall(r'\bd="([^"]*)"', svg):
            assert d.count("L") <= 450, (name, d.count("L"))
            assert not re.search(r"\d\.\d{3,}", d), "coordinates beyond 0.01 pt"
        assert len(svg) < 120_000, (name, len(svg))


def test_palette_is_colour_blind_safe(svgs: dict[str, str]) -> None:
    allowed = {c.lower() for c in style.OKABE_ITO}
    for name, svg in svgs.items():
        for colour in set(re.findall(r"(?:stroke|fill): (#[0-9a-fA-F]{6})", svg)):
            c = colour.lower()
            r, g, b = (int(c[i : i + 2], 16) for i in (1, 3, 5))
            grey = max(r, g, b) - min(r, g, b) <= 2
            assert c in allowed or grey, (name, colour)


def test_axes_are_labelled_with_units(results) -> None:
    for name, make in charts.REPORT_FIGURES:
        fig = make(results)
        for ax in fig.axes:
            if not ax.get_visible():
                continue
            assert "[" in ax.get_ylabel() or ax.get_ylabel() == "", (name, ax.get_ylabel())
        if name == "design_values":  # categorical x axis: continuous | discrete
            continue
        labelled = [ax for ax in fig.axes if ax.get_xlabel()]
        assert labelled and all("[" in ax.get_xlabel() for ax in labelled), name


def test_response_integral_figures_regenerate_figs_1_to_3() -> None:
    figs = paper.response_integral_figures(points=[("sample", 0.0289, 21.2, 0.292)])
    assert len(figs) == 3 and all(isinstance(f, Figure) for f in figs)
    titles = [f.axes[0].get_title() for f in figs]
    assert titles[0].startswith("Fig. 1") and "integrated to" in titles[2] and "= 10" in titles[2]
    ax = figs[1].axes[0]
    assert ax.get_xscale() == "log" and ax.get_xlim() == pytest.approx((1.0, 1000.0))
    # The curves are the core's values: ζ = 0.005, ak0 = 0.004 is the first line.
    line = ax.get_lines()[0]
    x, y = line.get_data()
    assert y[0] == pytest.approx(response_integrals(0.004, x[0], 0.005, 10.0)[2], rel=1e-12)
    untruncated = paper.response_integral_figures(beta_max=None)[2]
    assert "untruncated" in untruncated.axes[0].get_title()
    assert all(figure_svg(f, f"t{i}") for i, f in enumerate(figs))


def test_operating_point_sits_on_its_curve(results) -> None:
    fig = charts.operating_point_figure(results)
    ax = fig.axes[0]  # R_β2, longitudinal
    marker = next(ln for ln in ax.get_lines() if ln.get_marker() == "o")
    (sk0,), (value,) = marker.get_data()
    assert sk0 == results.longitudinal.sk0
    assert value == pytest.approx(results.longitudinal.response_integrals.R2, rel=1e-12)


def test_design_chart_says_not_computed_without_a_tail_load(results) -> None:
    no_tail = dataclasses.replace(results.discrete, mu_gt=None, K_gt=None, Y_vt_N=None)
    fig = charts.design_values_figure(dataclasses.replace(results, discrete=no_tail))
    texts = [t.get_text() for ax in fig.axes for t in ax.texts]
    assert sum("not\ncomputed" in t for t in texts) == 1


def test_power_of_ten_labels_are_plain_text() -> None:
    assert [style._power_of_ten(v) for v in (1e-3, 1.0, 100.0, 1e4, 3.0)] == [
        "10⁻³",
        "1",
        "100",
        "10⁴",
        "",
    ]


def test_spectra_integrate_to_a_bar_squared(results) -> None:
    """The plotted Φ_n integrates to Ā_n² (Eq. 1): the chart shows the report's numbers."""
    fig = charts.spectra_figure(results)
    omega, phi_n = fig.axes[1].get_lines()[0].get_data()
    area = np.trapezoid(phi_n, omega)
    assert area == pytest.approx(results.longitudinal.A_bar_g_per_mps**2, rel=0.03)


@pytest.mark.parametrize(
    ("old", "new", "expect"),
    [
        (
            "attenuation: {vertical: 0.8, lateral: 0.8}",
            "attenuation: {vertical: 0.0, lateral: 0.0}",
            "diverges",
        ),
        ("beta_max: 10", "beta_max: null", "untruncated"),
    ],
)
def test_charts_of_untruncated_and_unattenuated_cases(tmp_path, old, new, expect) -> None:
    text = SAMPLE.read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / "variant.yaml"
    path.write_text(text.replace(old, new), encoding="utf-8")
    results = analyze(load_case(path))
    svgs = charts.report_figures(results)
    assert len(svgs) == 6
    titles = [ax.get_title() for ax in charts.cumulative_figure(results).axes]
    labels = [ax.get_ylabel() for ax in charts.operating_point_figure(results).axes]
    assert any(expect in t for t in titles + labels)


def test_standalone_svg_declares_its_namespace(results) -> None:
    """An .svg file (``gustreport charts``) must carry xmlns; inline SVG must not."""
    import xml.etree.ElementTree as ET

    fig = charts.n0_beta_max_figure(results)
    standalone = figure_svg(fig, "x")
    root = ET.fromstring(standalone)
    assert root.tag == "{http://www.w3.org/2000/svg}svg"
    inline = figure_svg(fig, "x", standalone=False)
    assert "xmlns" not in inline and 'class="chart"' in inline
