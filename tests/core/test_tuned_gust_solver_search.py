r"""The search of the critical gust gradient (``tuned_gust._search``) with a solve written
here: a smooth bump in ln H whose maximum H* is known, so the gradients the search
evaluates can be listed by hand from its documented rule (tuned_gust_response: the
maximum refined twice by 9 log-spaced gradients between the neighbours of the current
maximum, when it is not at an end of the range; gradients already evaluated are left
out), and the refined maximum compared with the bump's.
"""

from __future__ import annotations

import numpy as np
import pytest

from gustreport.core import tuned_gust as tg


def bump(H, H_star):
    """Peak response of a made-up plane: exp(−ln²(H/H*)/(2·0.3²)), maximum 1 at H*."""
    return np.exp(-(np.log(H / H_star) ** 2) / (2 * 0.3**2))


def make_solve(H_stars, calls):
    """solve(H, rows) of _search: the bump of each condition's H* at its gradients."""

    def solve(H, rows):
        calls.append((H.copy(), rows.copy()))
        f = bump(H, np.asarray(H_stars)[rows, None])
        k = H.shape[0]
        return tg._Peaks(H, H, H, f, H, -0.5 * f, H, np.full(k, 1e-3), np.full(k, 10.0))

    return solve


def by_hand(grid, H_star, passes=2, points=9):
    """The gradients the documented rule evaluates on one condition's grid, in order."""
    H = list(grid)
    for _ in range(passes):
        Hs = np.array(sorted(H))
        i = int(np.argmax(bump(Hs, H_star)))
        if i == 0 or i == Hs.size - 1:
            break
        new = np.geomspace(Hs[i - 1], Hs[i + 1], points + 2)[1:-1]
        new = [h for h in new if not np.any(np.abs(h - Hs) <= 1e-12 * np.abs(Hs))]
        H += new
    return np.array(sorted(H))


GRID = np.geomspace(9.144, 106.68, 40)


@pytest.mark.parametrize(
    ("H_star", "where"),
    [(31.0, "interior"), (5.0, "below the range"), (300.0, "above the range")],
)
def test_search_evaluates_the_documented_gradients(H_star, where):
    """Interior: 40 + 8 + 8 gradients (the middle of each 9 is the maximum itself, left
    out), the refined maximum within 1e-4 of the bump's 1 (spacing ~0.5 % in H near
    H*); at an end of the range: the grid only, and its end is the critical gradient."""
    calls = []
    merged = tg._search(make_solve([H_star], calls), GRID[None, :], refine=True)
    got = merged.H[0][np.isfinite(merged.H[0])]
    expected = by_hand(GRID, H_star)
    assert got == pytest.approx(expected, rel=1e-12)
    assert np.all(np.diff(got) > 0)  # no gradient twice
    _, H_crit, value = merged.critical()
    if where == "interior":
        assert got.size == 56
        assert value[0] == pytest.approx(1.0, abs=1e-4)
        assert H_crit[0] == pytest.approx(H_star, rel=0.01)
    else:
        assert got.size == 40 and len(calls) == 1
        assert H_crit[0] == (GRID[0] if H_star < GRID[0] else GRID[-1])


def test_maximum_next_to_an_end_is_refined():
    """A maximum at the second or second-to-last grid point is interior: it is refined
    (between the end and the third point)."""
    grid = np.geomspace(10.0, 100.0, 6)
    for H_star in (grid[1], grid[-2]):
        merged = tg._search(make_solve([H_star], []), grid[None, :], refine=True)
        got = merged.H[0][np.isfinite(merged.H[0])]
        assert got == pytest.approx(by_hand(grid, H_star), rel=1e-12)
        assert got.size == 6 + 8 + 8


def test_search_of_many_conditions_is_each_condition_alone():
    """Three conditions at once (NaN-padded grids of different lengths; maxima interior,
    at the lower end, interior): each gets the gradients of its own search, and only
    the conditions still refining are solved again."""
    grids = [GRID, GRID[:25], np.geomspace(15.0, 90.0, 30)]
    stars = [31.0, 5.0, 50.0]
    width = max(g.size for g in grids)
    padded = np.full((3, width), np.nan)
    for i, g in enumerate(grids):
        padded[i, : g.size] = g
    calls = []
    merged = tg._search(make_solve(stars, calls), padded, refine=True)
    for i, (g, h) in enumerate(zip(grids, stars, strict=True)):
        got = merged.H[i][np.isfinite(merged.H[i])]
        assert got == pytest.approx(by_hand(g, h), rel=1e-12), i
    assert [list(rows) for _, rows in calls] == [[0, 1, 2], [0, 2], [0, 2]]
    _, H_crit, _ = merged.critical()
    assert H_crit[1] == GRID[0]


def test_without_refinement_the_grid_is_all():
    """refine=False: one solve of the grid as given, nothing added."""
    calls = []
    merged = tg._search(make_solve([31.0], calls), GRID[None, :], refine=False)
    assert len(calls) == 1 and np.array_equal(merged.H[0], GRID)


@pytest.mark.parametrize("gap", [5e-6, 1e-10])
def test_a_gradient_near_but_not_on_an_evaluated_one_is_evaluated(gap):
    """Only gradients evaluated already to rounding (1e-12 relative: geomspace's last
    bits) are left out: on the grid (10, 20(1 + gap), 40) m the first pass's middle
    gradient √(10·40) = 20 m lies ``gap`` (relative) from the grid's second point, far
    above rounding (1e-10 of 20 m is 2e-9 m: an absolute tolerance such as isclose's
    default 1e-8 would drop it): it is new and evaluated (and, H* = 20 m, it becomes
    the maximum)."""
    grid = np.array([10.0, 20.0 * (1 + gap), 40.0])
    merged = tg._search(make_solve([20.0], []), grid[None, :], refine=True)
    got = merged.H[0][np.isfinite(merged.H[0])]
    assert np.any(np.abs(got - 20.0) < 1e-12)
    assert got == pytest.approx(by_hand(grid, 20.0), rel=1e-12)
    assert got.size == 3 + 9 + 9
    _, H_crit, _ = merged.critical()
    assert H_crit[0] == pytest.approx(20.0, rel=1e-14)


def test_a_gradient_on_an_evaluated_one_to_rounding_is_left_out():
    """The other side of the rule: a second pass's gradient that equals an evaluated
    one to a few units in the last place is not solved again. Grid (10, 20(1 + 4u), 40)
    m, u = 2^-52: the first pass's middle √(10·40) = 20 m is within 4u·20 m of the
    grid's second point, so the first pass adds 8 gradients, not 9."""
    grid = np.array([10.0, 20.0 * (1 + 4 * 2.0**-52), 40.0])
    merged = tg._search(make_solve([20.0], []), grid[None, :], refine=True)
    got = merged.H[0][np.isfinite(merged.H[0])]
    assert got == pytest.approx(by_hand(grid, 20.0), rel=1e-12)
    assert got.size == 3 + 8 + 8
