"""Mission analysis, FAR 25 Appendix G (c)(3)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gustreport.core.mission import (
    MissionDesignLoad,
    MissionSegment,
    design_load_at_rate,
    exceedance_rate,
)


def seg(name="cruise", t=1.0, n0=2.0, a_bar=0.08, p1=1.0, b1=2.5, p2=0.0, b2=6.0):
    return MissionSegment(name, t, n0, a_bar, p1, b1, p2, b2)


def test_one_segment_closed_form():
    # P2 = 0: 3600 t N0 P1 exp(-dy/(b1 A)) = rate -> dy = b1 A ln(3600 t N0 P1 / rate).
    s = seg(t=0.6, n0=2.4, a_bar=0.079, p1=2e-3, b1=3.0)
    expected = 3.0 * 0.079 * math.log(3600 * 0.6 * 2.4 * 2e-3 / 2e-5)
    res = design_load_at_rate([s], y_1g=1.0)
    assert isinstance(res, MissionDesignLoad)
    assert res.increment == pytest.approx(expected, rel=1e-12)
    assert res.y_limit_pos == pytest.approx(1.0 + expected, rel=1e-12)
    assert res.y_limit_neg == pytest.approx(1.0 - expected, rel=1e-12)
    assert exceedance_rate(1.0 + expected, [s], y_1g=1.0) == pytest.approx(2e-5, rel=1e-9)


def test_exceedance_rate_per_hour_and_vectorised():
    s1 = seg(t=0.5, n0=2.0, a_bar=0.1, p1=0.5, b1=2.0, p2=0.1, b2=5.0)
    s2 = seg("climb", t=0.3, n0=1.0, a_bar=0.05, p1=1.0, b1=1.0, p2=0.0, b2=1.0)
    y = np.array([0.0, 0.3, -0.3, 1.5])
    got = exceedance_rate(y, [s1, s2])
    by_hand = 3600 * 0.5 * 2.0 * (
        0.5 * np.exp(-np.abs(y) / 0.2) + 0.1 * np.exp(-np.abs(y) / 0.5)
    ) + 3600 * 0.3 * 1.0 * np.exp(-np.abs(y) / 0.05)
    np.testing.assert_allclose(got, by_hand, rtol=1e-13)
    assert got.shape == y.shape
    assert got[1] == got[2]  # both signs
    assert isinstance(exceedance_rate(0.1, [s1]), float)


def test_two_segments_root_and_monotone():
    segs = [seg(t=0.7, p1=1e-2, b1=2.0, p2=1e-4, b2=6.0), seg("desc", t=0.3, n0=1.5, a_bar=0.1)]
    res = design_load_at_rate(segs)
    assert exceedance_rate(res.increment, segs) == pytest.approx(2e-5, rel=1e-9)
    rates = exceedance_rate(np.linspace(0, 5, 50), segs)
    assert np.all(np.diff(rates) < 0)


def test_rate_never_reached_gives_zero():
    s = seg(t=1e-6, n0=1e-3, p1=1e-6, p2=0.0)
    assert design_load_at_rate([s]).increment == 0.0


@pytest.mark.parametrize(
    "kwargs",
    [
        dict(t=0.0),
        dict(t=1.1),
        dict(b1=0.0),
        dict(b2=-1.0),
        dict(p1=1.5),
        dict(p2=-0.1),
        dict(n0=0.0),
        dict(a_bar=float("nan")),
    ],
)
def test_segment_validation(kwargs):
    with pytest.raises(ValueError):
        seg(**kwargs)


def test_mission_validation():
    with pytest.raises(ValueError, match="sum"):
        exceedance_rate(0.0, [seg(t=0.6), seg(t=0.5)])
    exceedance_rate(0.0, [seg(t=0.5), seg(t=0.5 + 5e-10)])  # within 1e-9
    with pytest.raises(ValueError):
        design_load_at_rate([])
    with pytest.raises(ValueError):
        design_load_at_rate([seg()], rate_per_hour=0.0)


def test_one_term_missions_always_solve():
    """With one nonzero term the solver's first bracket is the root itself (found in
    review: rounding put it on the wrong side for about one mission in six)."""
    import random

    from gustreport.core.mission import MissionSegment, design_load_at_rate, exceedance_rate

    rng = random.Random(7)
    for _ in range(2000):
        seg = MissionSegment("s", rng.uniform(0.01, 1.0), rng.uniform(0.5, 5.0),
                             rng.uniform(0.01, 2.0), rng.uniform(0.1, 1.0),
                             rng.uniform(0.5, 5.0), 0.0, 3.0)  # fmt: skip
        load = design_load_at_rate([seg], 2e-5)
        assert abs(exceedance_rate(load.increment, [seg]) / 2e-5 - 1) < 1e-9


def test_one_segment_closed_form_where_the_bracket_must_grow():
    """A one-term mission whose closed-form bound b Ā ln(n A/rate) falls, by rounding, just
    below the root (found by a search over random missions): the bracket is widened and
    the root is still the hand solution; the 1-g response defaults to 0."""
    t, n0, a_bar, p1, b1 = (0.18127732756326043, 2.7891139308019497, 0.21388182099903313,
                            0.674518381919277, 2.1861635922573814)  # fmt: skip
    res = design_load_at_rate([seg(t=t, n0=n0, a_bar=a_bar, p1=p1, b1=b1)])
    expected = b1 * a_bar * math.log(3600 * t * n0 * p1 / 2e-5)
    assert res.increment == pytest.approx(expected, rel=1e-13)
    assert res.y_limit_pos == res.increment and res.y_limit_neg == -res.increment
    assert res.rate_per_hour == 2e-5


def test_small_increments_and_a_rate_near_the_zero_level_rate():
    """Roots below 1 (a small Ā), and N(0) only twice the rate: the increment is the hand
    solution, not 0; N(0) at most the rate gives 0."""
    s = seg(t=1.0, n0=1.0, a_bar=0.01, p1=1.0, b1=2.0)  # N(y) = 3600 exp(-y/0.02)
    res = design_load_at_rate([s], rate_per_hour=1800.0)
    assert res.increment == pytest.approx(0.02 * math.log(2.0), rel=1e-13)
    res = design_load_at_rate([s], rate_per_hour=3.6)
    assert res.increment == pytest.approx(0.02 * math.log(1000.0), rel=1e-13)
    assert design_load_at_rate([s], rate_per_hour=3600.0).increment == 0.0
    assert design_load_at_rate([s], rate_per_hour=7200.0).increment == 0.0


@pytest.mark.parametrize("rate", [0.0, -1e-5, math.inf, math.nan])
def test_rate_must_be_finite_and_positive(rate):
    with pytest.raises(ValueError, match="rate_per_hour"):
        design_load_at_rate([seg()], rate_per_hour=rate)


def test_a_mission_without_patches_is_never_exceeded():
    s = seg(p1=0.0, p2=0.0)
    assert exceedance_rate(0.5, [s]) == 0.0 and type(exceedance_rate(0.5, [s])) is float
    assert exceedance_rate(np.array([0.0, 1.0]), [s]).tolist() == [0.0, 0.0]
    assert design_load_at_rate([s]).increment == 0.0
    assert type(exceedance_rate(0.5, [seg()])) is float


def test_time_fractions_whole_and_the_sum_tolerance():
    """A segment may take the whole mission; fractions may sum to 1 + 1e-9 (rounding of
    fractions written in a case file), not beyond."""
    assert design_load_at_rate([seg(t=1.0)]).increment > 0
    design_load_at_rate([seg(t=1.0), seg("b", t=1e-9)])
    with pytest.raises(ValueError, match="sum"):
        design_load_at_rate([seg(t=1.0), seg("b", t=2e-9)])
