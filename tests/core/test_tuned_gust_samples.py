"""Two rules of the tuned gust's sampled records written out by hand: the parabolic
refinement of an extreme (``_extremes``) at a flat top, and the window and thinning of
a chart's history (``_history``, as TunedGustHistory documents it). Every time and
value below is exact in binary, so the ends of a window fall on samples."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gustreport.core import tuned_gust as tg


def test_a_flat_extreme_is_its_own_peak_and_a_sharp_one_is_the_parabola_vertex():
    """Row (2, 2, 1, −1, 0, 2), periodic: its maximum at sample 0 has neighbours 2 and 2
    (the last sample wraps round): a flat top, no parabola (zero curvature), so the peak
    is 2 at t = 0. Its minimum −1 at sample 3 has neighbours 1 and 0: the parabola
    through (−1, 1), (0, −1), (1, 0) is −1 − x/2 + 3x²/2, vertex x = 1/6, value
    −1 − 1/24; with dt = 0.5 s at t = (3 + 1/6) 0.5 s."""
    y = np.array([[2.0, 2.0, 1.0, -1.0, 0.0, 2.0]])
    pmax, tmax, pmin, tmin = tg._extremes(y, 0.5)
    assert pmax.tolist() == [2.0] and tmax.tolist() == [0.0]
    assert pmin == pytest.approx([-1 - 1 / 24], rel=1e-15)
    assert tmin == pytest.approx([(3 + 1 / 6) * 0.5], rel=1e-15)


def history(samples, H, lead, sigma, dt=1.0, U=1.0):
    """_history of a record of ``samples`` samples whose value is the sample's index."""
    y = np.arange(samples, dtype=float)
    return tg._history(H, 10.0, y, -y, dt, lead, U, sigma)


def test_the_history_window_runs_from_the_precursor_to_eight_decay_times():
    """dt = 1 s, U = 1 m/s, H = 5 m: T0 = 2H/U = 10 s. lead = 2.5 s = T0/4, σ = 1/64
    1/s: the window is t = −2.5 s (sample 0, kept) to T0 + 8/σ = 522 s (t = k − 2.5 ≤
    522: samples 0 to 524), 525 points, no thinning."""
    h = history(2000, H=5.0, lead=2.5, sigma=1 / 64)
    assert h.t_s[0] == -2.5 and h.t_s[-1] == 522.0 - 0.5  # t = k − 2.5 ≤ 522
    assert h.t_s.size == 525 and np.all(np.diff(h.t_s) == 1.0)
    assert h.response.tolist() == list(range(525)) and h.gust_mps[-1] == -524.0
    # an end exactly on a sample: lead 2 s (< T0/4), σ = 8/510: T0 + 8/σ = 520 s = k − 2
    h = history(2000, H=5.0, lead=2.0, sigma=8 / 510)
    assert h.t_s[0] == -2.0 and h.t_s[-1] == 520.0 and h.t_s.size == 523
    # a pure gain (σ = ∞): the tail is T0 itself, the window −2 s to 20 s
    h = history(2000, H=5.0, lead=2.0, sigma=math.inf)
    assert h.t_s[0] == -2.0 and h.t_s[-1] == 20.0


@pytest.mark.parametrize(("window", "step"), [(4001, 1), (4002, 2), (8002, 2), (8003, 3)])
def test_a_history_keeps_at_most_4001_points_thinned_by_the_smallest_step(window, step):
    """A window of ``window`` samples (lead 0, σ = ∞: t = 0 to 2T0, T0 = (window − 1)/2
    s) keeps every ``step``-th: the smallest k with ⌈window/k⌉ ≤ 4001."""
    h = history(window + 50, H=(window - 1) / 4, lead=0.0, sigma=math.inf)
    assert h.t_s.size == len(range(0, window, step)) <= 4001
    assert np.all(np.diff(h.t_s) == step) and h.t_s[0] == 0.0
