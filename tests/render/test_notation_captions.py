"""Figure captions say what the figure shows for this airplane (issue 14, D29): Figure 5's
statement of where Ā² builds up is computed per plane, not boilerplate. The fractions
are recomputed here from the core's partial integrals (quadrature) over the results'
untruncated R_β2, R_β4 (closed form), Eqs. (20), (22)."""

from __future__ import annotations

import re

import pytest

from gustreport.analysis import analyze
from gustreport.case import load_case
from gustreport.charts.units import SI
from gustreport.core.integrals import cumulative_response_integrals
from gustreport.render.figures import figure_texts
from tests.conftest import CASES

_VARIANCE = re.compile(
    r"Ā² reaches 90 % of its value at β ≈ ([\d.]+) \(longitudinal; (\d+) % at β = 1\) "
    r"and β ≈ ([\d.]+) \(lateral; (\d+) % at β = 1\)"
)


def _variance_fraction(results, plane: str, beta: float) -> float:
    """(R_β4 + e R_β2) from 0 to β over its value to infinity (e = e_n or C_2²)."""
    mode = results.model.short_period if plane == "longitudinal" else results.model.flat_yaw
    p = getattr(results, plane)
    e = p.e_n if plane == "longitudinal" else p.C2**2
    c = cumulative_response_integrals(mode.ak0, mode.sk0, mode.zeta, [beta])[0]
    R = p.response_integrals
    return float((c[2] + e * c[1]) / (R.R4 + e * R.R2))


@pytest.fixture(scope="module", params=["paper-sample", "utility-single-us"])
def run(request):
    case = load_case(CASES / f"{request.param}.yaml")
    results = analyze(case)
    return results, figure_texts(case, results, SI)["cumulative"]


def test_figure_5_states_this_airplanes_fractions(run):
    results, text = run
    m = _VARIANCE.search(text.caption)
    assert m, text.caption
    for plane, beta90, at_one in (("longitudinal", *m.group(1, 2)), ("lateral", *m.group(3, 4))):
        # the chart's curve ends at a finite β: its percentage within a point of the exact
        assert abs(int(at_one) - 100 * _variance_fraction(results, plane, 1.0)) <= 1, plane
        # β ≈ x to two digits: the fraction there is 90 % within the rounding
        assert 0.86 < _variance_fraction(results, plane, float(beta90)) < 0.94, plane
    assert m.group(0).split(" at ", 1)[1] in text.alt  # the alternative text says the same


def test_figure_5_makes_no_claim_the_chart_contradicts(run):
    _, text = run
    assert "converges near β = 1" not in text.caption
    assert "close to β = 1" not in text.alt


def test_the_heavily_damped_us_airplane_is_far_from_converged_at_beta_one():
    """ζ = 0.84 (the US single's short period): about half of Ā² at β = 1, as the
    reviewer read off the chart."""
    case = load_case(CASES / "utility-single-us.yaml")
    results = analyze(case)
    caption = figure_texts(case, results, SI)["cumulative"].caption
    at_one = int(_VARIANCE.search(caption).group(2))
    assert results.longitudinal.zeta > 0.8 and 35 <= at_one <= 60
