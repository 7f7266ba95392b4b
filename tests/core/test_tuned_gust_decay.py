r"""The slowest decay rate of the modes a gust excites and the output sees
(``tuned_gust._decay_rates``), against transfer functions built by hand.

Each system is written as G(s) = N(s)/D(s) with its poles and zeros chosen here, realised
in the controllable canonical form and then moved to a general basis x' = T x (T full, so
every entry of A, B and C is non-zero and the numerator formula of the code meets all its
terms). The expected rate is read off the factors: a pole that a zero cancels (a mode
that is not excited or not seen) does not count; the others' slowest −Re p is the rate;
no pole left is a pure gain, rate ∞. The record length of the tuned gust depends on this
rate (ln(1/ε)/σ), so a wrong cancellation makes the record far too short or too long.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from gustreport.core import tuned_gust as tg
from gustreport.core.model import LongitudinalDerivatives
from gustreport.core.verification import StateSpace, longitudinal_state_space

T = np.array([[1.3, -0.7], [0.4, 2.1]])  # a general change of state basis


def realise(num, poles):
    """(A, B, C, D) of G(s) = (n2 s² + n1 s + n0)/((s − p1)(s − p2)) in the basis T x.

    Controllable canonical form: A = [[0, 1], [−a0, −a1]], B = (0, 1), then
    (sI − A)⁻¹B = (1, s)/den, so C = (n0 − a0 n2, n1 − a1 n2), D = n2 give
    D + (C1 + C2 s)/den = N/den. The similarity T leaves G unchanged.
    """
    n2, n1, n0 = num
    a1, a0 = -(poles[0] + poles[1]).real, (poles[0] * poles[1]).real
    A = np.array([[0.0, 1.0], [-a0, -a1]])
    B = np.array([[0.0], [1.0]])
    C = np.array([[n0 - a0 * n2, n1 - a1 * n2]])
    Ti = np.linalg.inv(T)
    return T @ A @ Ti, T @ B, C @ Ti, np.array([[n2]])


def stack(systems):
    """A stack of systems, shape (k, …), as the plane models hold them."""
    return StateSpace(*(np.stack([s[i] for s in systems]) for i in range(4)))


def poly(*roots, gain=1.0):
    """(n2, n1, n0) of gain·Π(s − r) for up to two roots (a constant without roots)."""
    c = gain * np.poly(roots) if roots else np.array([gain])
    return tuple(np.r_[np.zeros(3 - c.size), c.real])


# (numerator, poles, expected rate [1/s], expected slowest pole) — by hand from the factors
CASES = {
    # D ≠ 0 (numerator of degree 2): a zero on the slow pole hides it
    "quadratic, slow pole hidden": (poly(-1.0, -7.0, gain=2.0), (-1.0, -5.0), 5.0, -5.0),
    "quadratic, fast pole hidden": (poly(-5.0, -7.0, gain=2.0), (-1.0, -5.0), 1.0, -1.0),
    "quadratic, gain 0.5": (poly(-7.0, -1.0, gain=0.5), (-5.0, -1.0), 5.0, -5.0),
    # a zero at +1 (non-minimum phase) is no pole at −1's mirror: only −5 is cancelled
    "right-half-plane zero": (poly(1.0, -5.0, gain=2.0), (-1.0, -5.0), 1.0, -1.0),
    # complex zeros −1 ± 2i cancel nothing, though their real part is a pole's
    "complex zeros": (poly(-1 + 2j, -1 - 2j), (-1.0, -5.0), 1.0, -1.0),
    # D = 0, CB ≠ 0 (numerator of degree 1, leading coefficient below 1)
    "linear, slow pole hidden": (poly(-1.0, gain=0.3), (-1.0, -5.0), 5.0, -5.0),
    "linear, fast pole hidden": (poly(-5.0, gain=0.3), (-5.0, -1.0), 1.0, -1.0),
    # D = 0, CB = 0: a constant numerator, no zero
    "no zero": (poly(gain=4.0), (-1.0, -5.0), 1.0, -1.0),
    # lightly damped oscillatory poles, a real zero elsewhere
    "complex poles": (poly(-3.0, gain=1.5), (-0.4 + 3j, -0.4 - 3j), 0.4, -0.4 + 3j),
    # a double pole: one zero cancels one of the pair, the other stays
    "double pole, one zero on it": (poly(-2.0, -9.0, gain=3.0), (-2.0, -2.0), 2.0, -2.0),
    # a pure gain: both poles cancelled (B = 0 in another basis), nothing decays
    "pure gain": (poly(-1.0, -5.0, gain=2.0), (-1.0, -5.0), math.inf, None),
    # the tolerance: within 1e-6 relative (|p| > 1) or 1e-6 absolute (|p| < 1) cancels
    "|p| = 10, zero 3e-7 relative off": (
        poly(-10.0 - 3e-6, -7.0, gain=2.0), (-10.0, -40.0), 40.0, -40.0,
    ),
    "|p| = 10, zero 3e-6 relative off": (
        poly(-10.0 - 3e-5, -7.0, gain=2.0), (-10.0, -40.0), 10.0, -10.0,
    ),
    "|p| = 0.5, zero 5e-7 off": (poly(-0.5 - 5e-7, -7.0, gain=2.0), (-0.5, -4.0), 4.0, -4.0),
    "|p| = 0.5, zero 1.5e-6 off": (poly(-0.5 - 1.5e-6, -7.0, gain=2.0), (-0.5, -4.0), 0.5, -0.5),
}  # fmt: skip


def test_decay_rate_of_hand_built_systems():
    """σ and the slowest remaining pole of each hand-built G(s), the whole stack at once.

    Tolerance: the poles are eigenvalues of a 2×2 matrix, good to ~1e-15 relative (1e-8
    for the defective double pole), far inside the 1e-6 cancellation tolerance and the
    1e-7 asked of the rate here.
    """
    names = list(CASES)
    systems = [realise(CASES[n][0], CASES[n][1]) for n in names]
    sigma, pole = tg._decay_rates(stack(systems))
    for i, name in enumerate(names):
        _, _, rate, slowest = CASES[name]
        if math.isinf(rate):
            assert sigma[i] == math.inf, name
        else:
            assert sigma[i] == pytest.approx(rate, rel=1e-7), name
            assert abs(pole[i] - slowest) < 1e-7 * abs(slowest), name


@pytest.mark.parametrize("name", list(CASES))
def test_decay_rate_of_each_system_alone_and_swapped(name):
    """Each case alone, and with the order of its two poles reversed (the companion and
    eigenvalue orders then change): the rate is a property of G(s), not of the order
    in which the poles and zeros are found. Tolerance as above."""
    num, poles, rate, _ = CASES[name]
    for p in (poles, poles[::-1]):
        sigma, _ = tg._decay_rates(stack([realise(num, p), realise(num, p)]))
        if math.isinf(rate):
            assert np.all(sigma == math.inf), name
        else:
            assert sigma == pytest.approx([rate, rate], rel=1e-7), name


def test_non_finite_matrix_gives_nan_for_its_condition_only():
    """A condition whose A is not finite (a derivative NaN or inf) has no decay rate
    (NaN, refused by the callers); its neighbours in the stack keep theirs (5 and 1,
    by hand as above)."""
    good1 = realise(poly(-1.0, -7.0, gain=2.0), (-1.0, -5.0))
    good2 = realise(poly(gain=4.0), (-1.0, -5.0))
    bad = (np.array([[np.nan, 1.0], [-5.0, -6.0]]), *good1[1:])
    sigma, _ = tg._decay_rates(stack([good1, bad, good2]))
    assert sigma[0] == pytest.approx(5.0, rel=1e-12)
    assert np.isnan(sigma[1])
    assert sigma[2] == pytest.approx(1.0, rel=1e-12)


def test_pitch_locked_airplane_decays_at_the_plunge_rate():
    """Eq. 5 with the M terms zero: ẇ = Z_w w + U q + Z_w u, q̇ = 0, Δn = −(Z_w w + Z_w u)/g.

    The pole q̇ = 0 at s = 0 is neither excited (no gust term in q̇) nor seen: G(s) =
    −(Z_w/g) s/(s − Z_w), so the rate is −Z_w exactly (the first-order lag of the plunge),
    and the same in a stack with a condition that has pitch (ω0² = Z_w M_q − U M_w > 0,
    2ζω0 = −(M_q + Z_w + U M_ẇ): rate ζω0 of the complex pair, Eq. 9)."""
    Zw = np.array([-1.6, -2.2])
    Mw, Mwd, Mq, U = np.array([0.0, -0.05]), np.array([0.0, -0.003]), np.array([0.0, -2.4]), 120.0
    d = LongitudinalDerivatives(Zw, Mw, Mwd, Mq)
    sigma, _ = tg._decay_rates(longitudinal_state_space(d, U))
    assert sigma[0] == pytest.approx(1.6, rel=1e-12)
    w0 = math.sqrt(Zw[1] * Mq[1] - U * Mw[1])
    zeta_w0 = -(Mq[1] + Zw[1] + U * Mwd[1]) / 2
    assert zeta_w0 < w0  # oscillatory: both poles at −ζω0 ± iω0(1 − ζ²)^½
    assert sigma[1] == pytest.approx(zeta_w0, rel=1e-12)


@pytest.mark.parametrize(
    ("poles", "rate"),
    [((-2.0, -1.0), 2.0), ((0.0, -1.0), 0.0)],
    ids=["zero on the slow pole", "zero on the decaying pole of an integrator"],
)
def test_a_companion_beyond_the_float_range_keeps_its_finite_zero(poles, rate):
    """N(s) = 1e-13 s² + 1e300 s + 1e300: D = 1e-13 keeps the numerator quadratic
    (above the 1e-14 of scipy.signal.normalize), but its companion −n1/n2 = −1e313
    overflows. Its zeros are −1 (to 1e-15: the linear root −n0/n1) and about −1e313,
    which cancels no pole. So the pole at −1 is hidden and the rate is the other
    pole's: 2 (poles −2, −1), or 0 (poles 0, −1: an integrator, not damped), by hand.
    A zero made 0 by the overflow would hide the wrong pole (rate 1 in both)."""
    sigma, pole = tg._decay_rates(stack([realise((1e-13, 1e300, 1e300), poles)] * 2))
    assert sigma == pytest.approx([rate, rate], rel=1e-12, abs=1e-12)
    assert pole == pytest.approx([poles[0]] * 2, rel=1e-12, abs=1e-12)


@pytest.mark.parametrize("matrix", ["B", "C", "D"])
def test_a_gust_or_output_matrix_not_finite_gives_nan_for_its_condition_only(matrix):
    """A condition whose B (a gust derivative inf), C or D is not finite has no decay
    rate either, even though its A, and so its poles, are finite; its neighbours keep
    theirs (5 and 1, as above)."""
    good1 = realise(poly(-1.0, -7.0, gain=2.0), (-1.0, -5.0))
    good2 = realise(poly(gain=4.0), (-1.0, -5.0))
    i = "ABCD".index(matrix)
    broken = good1[i].copy()
    broken[0, 0] = np.inf
    bad = (*good1[:i], broken, *good1[i + 1 :])
    with np.errstate(invalid="ignore"):  # inf − inf in the numerator of that condition
        sigma, _ = tg._decay_rates(stack([good1, bad, good2]))
    assert sigma[0] == pytest.approx(5.0, rel=1e-12)
    assert np.isnan(sigma[1])
    assert sigma[2] == pytest.approx(1.0, rel=1e-12)
