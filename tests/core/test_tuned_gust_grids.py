"""The gust gradient grids of the 25.341(a)(3) search (30 ft to 350 ft, "a sufficient
number" of H): log-spaced points, a cluster of points around the tuned gradient πU/ω0 of
each mode, no point twice; and the time step a slow airplane gets.

Expected values are written here: the grid's definition (the union of the log-spaced
points and each cluster, the clusters' centres from ω0 of Eq. 9 and Eq. 15 computed from
the derivatives), not outputs of the code under test.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from gustreport.core.model import LateralDerivatives, LongitudinalDerivatives
from gustreport.core.tuned_gust import (
    gradient_grids,
    gust_gradient_grid,
    longitudinal_gust_response,
    tuned_gust_response,
)

FOOT = 0.3048  # exact
H_MIN, H_MAX = 30 * FOOT, 350 * FOOT  # 25.341(a)(3)
U_REF_SL = 56.0 * FOOT  # 25.341(a)(5)(i), sea level [m/s EAS]
BASE = np.geomspace(H_MIN, H_MAX, 40)  # the 40 log-spaced points


def _union(*parts):
    return np.unique(np.concatenate(parts))


def _contains(grid, points):
    """Every point is in the grid to 1e-12 relative."""
    return all(np.min(np.abs(grid - p)) <= 1e-12 * p for p in points)


def test_a_tuned_gradient_adds_nine_points_within_15_percent():
    """The default cluster: 9 log-spaced points from 0.85 Ht to 1.15 Ht, added to the 40;
    with a width of 0.3, from 0.7 Ht to 1.3 Ht; one row per condition, NaN padding."""
    Ht = 50.0
    expected = _union(BASE, np.geomspace(0.85 * Ht, 1.15 * Ht, 9))
    assert expected.size == 49
    np.testing.assert_allclose(gust_gradient_grid(tuned_H_m=[Ht]), expected, rtol=1e-14)
    wide = gust_gradient_grid(tuned_H_m=[Ht], cluster_width=0.3)
    np.testing.assert_allclose(wide, _union(BASE, np.geomspace(0.7 * Ht, 1.3 * Ht, 9)), rtol=1e-14)
    rows = gradient_grids(H_MIN, H_MAX, [[np.nan], [Ht]])
    assert rows.shape == (2, 49)
    np.testing.assert_allclose(rows[0, :40], BASE, rtol=1e-14)
    assert np.all(np.isnan(rows[0, 40:]))
    np.testing.assert_allclose(rows[1], expected, rtol=1e-14)


def test_a_cluster_cut_by_an_end_of_the_range_repeats_no_point():
    """A cluster cut at 30 ft (Ht = 9.5 m) or at 350 ft (Ht = 100 m) starts or ends at the
    end of the range, which the 40 points hold already: 48 distinct points, ascending."""
    for Ht, cluster in (
        (9.5, np.geomspace(H_MIN, 1.15 * 9.5, 9)),
        (100.0, np.geomspace(85.0, H_MAX, 9)),
    ):
        grid = gust_gradient_grid(tuned_H_m=[Ht])
        assert grid.size == 48 and np.all(np.diff(grid) > 0)
        np.testing.assert_allclose(grid, _union(BASE, cluster), rtol=1e-14)
        assert grid[0] == H_MIN and grid[-1] == H_MAX


def test_a_cluster_that_only_touches_an_end_adds_nothing():
    """A tuned gradient whose cluster [0.85 Ht, 1.15 Ht] meets the range at its end only
    (0.85 Ht = H_max, or 1.15 Ht = H_min) adds no point to the log-spaced ones."""
    Ht = 100.0
    for lo, hi in ((10.0, Ht * (1 - 0.15)), (Ht * (1 + 0.15), 400.0)):
        grid = gust_gradient_grid(lo, hi, tuned_H_m=[Ht])
        np.testing.assert_allclose(grid, np.geomspace(lo, hi, 40), rtol=1e-14)


def test_grid_arguments_and_their_refusals():
    """Two points are the two ends; a range below 1 m is valid; an empty, reversed or
    non-finite range, H_min ≤ 0 or fewer than two points are refused."""
    np.testing.assert_array_equal(gust_gradient_grid(points=2), [H_MIN, H_MAX])
    small = gust_gradient_grid(0.5, 0.9, points=3)
    np.testing.assert_allclose(small, [0.5, math.sqrt(0.45), 0.9], rtol=1e-15)
    for lo, hi in ((10.0, 10.0), (100.0, 10.0), (10.0, math.inf), (math.nan, 10.0), (0.0, 10.0),
                   (-1.0, 10.0)):  # fmt: skip
        with pytest.raises(ValueError, match="need 0 < H_min_m < H_max_m"):
            gust_gradient_grid(lo, hi)
    with pytest.raises(ValueError, match="points must be >= 2"):
        gust_gradient_grid(points=1)


def _omega0_short_period(d: LongitudinalDerivatives, U: float) -> float:
    """ω0 of Eq. 9: ω0² = Z_w M_q − U M_w."""
    return math.sqrt(d.Z_w * d.M_q - U * d.M_w)


def _omega0_flat_yaw(d: LateralDerivatives, U: float) -> float:
    """ω0β of Eq. 15: ω0β² = N_r Y_v + U N_v."""
    return math.sqrt(d.N_r * d.Y_v + U * d.N_v)


def test_default_grid_clusters_at_the_tuned_gradient_of_each_mode():
    """Without H_m the grid of each plane holds the 40 points and the cluster of 9 around
    πU/ω0 of the short period (Eq. 9) and of the flat yaw (Eq. 15), ω0 written here from
    the derivatives (|p| = ω0 for an oscillatory pair)."""
    lon = LongitudinalDerivatives(Z_w=-1.6, M_w=-0.05, M_wdot=-0.003, M_q=-2.4)
    lat = LateralDerivatives(Y_v=-0.2, N_v=0.1, N_r=-0.4)
    U = 60.0
    res = tuned_gust_response(
        lon, lat, U=U, rho=1.0, c=1.6, b=11.0, q=1800.0, S=16.0, CY_beta_vt=-0.3,
        CY_r_vt=0.2, a_vertical=0.6, a_lateral=0.8, U_ref_mps=U_REF_SL, F_g=1.0, refine=False,
    )  # fmt: skip
    H_sp = math.pi * U / _omega0_short_period(lon, U)
    H_fy = math.pi * U / _omega0_flat_yaw(lat, U)
    assert 0.85 * H_sp > H_MIN and 1.15 * H_fy < H_MAX  # both clusters inside the range
    clusters = [np.geomspace(0.85 * H, 1.15 * H, 9) for H in (H_sp, H_fy)]
    for plane in (res.longitudinal, res.lateral):
        assert _contains(plane.H_m, BASE)
        for cluster in clusters:
            assert _contains(plane.H_m, cluster)
        assert plane.H_m.size == 40 + 18


def test_a_slow_airplane_gets_its_cluster_and_the_gust_time_step():
    """A slow, lightly damped short period (poles −0.3 ± 0.4i 1/s, ω0 = 0.5 rad/s, Eq. 9)
    at 20 m/s: its tuned gradient πU/ω0 = 125.7 m gets its cluster in a range to 200 m, and
    the time step is 128 steps over the shortest gust, 2H/U/128 for H = 30 m, the pole
    (1/(64 |p|) = 0.031 s) asking for no finer step."""
    lon = LongitudinalDerivatives(Z_w=-0.3, M_w=-0.008, M_wdot=0.0, M_q=-0.3)
    U = 20.0
    w0 = _omega0_short_period(lon, U)
    assert w0 == pytest.approx(0.5, rel=1e-15)
    H_t = math.pi * U / w0
    res = tuned_gust_response(
        lon, None, U=U, rho=1.0, c=1.6, b=11.0, q=200.0, S=16.0, CY_beta_vt=None,
        CY_r_vt=None, a_vertical=0.6, a_lateral=0.8, U_ref_mps=U_REF_SL, F_g=1.0,
        refine=False, H_range_m=(30.0, 200.0),
    )  # fmt: skip
    assert _contains(res.longitudinal.H_m, np.geomspace(0.85 * H_t, 1.15 * H_t, 9))
    assert res.longitudinal.H_m.size == 49
    r = longitudinal_gust_response(lon, U, 1.0, 1.6, 0.6, [30.0, 60.0], [10.0, 11.0])
    assert r.time_step_s == pytest.approx(2 * 30.0 / U / 128, rel=1e-12)
