"""The domain of the response integrals (gustreport.core.integrals): a k0 = 0 or
1e-30 <= a k0 <= 100, 1e-6 <= s k0 <= 1e6, 1e-6 <= zeta <= 10, 0 < beta_max <= 1e100 or
infinite. At each limit the integrals are finite and agree with an independent 30-digit
mpmath evaluation of Eq. (19) (written out below, stored in LIMIT_REFERENCES and
recomputed by the slow ``..._mpmath`` test); just beyond each limit they are refused with
IntegralDomainError, its message naming the parameter, the value and the accepted range.
The inputs that once failed with an OverflowError or a FloatingPointError ("please report
this input") are refused the same way.

Measured against the references: at most 1.6e-13 (R_0 of the resonant scheme at zeta =
0.3), the cumulative integrals alike; RTOL = 1e-11 keeps a margin of 60.
"""

from __future__ import annotations

import itertools

import mpmath
import numpy as np
import pytest

from gustreport.core import integrals
from gustreport.core.integrals import (
    IntegralDomainError,
    cumulative_response_integrals,
    outside_domain,
    response_integrals,
)

RTOL = 1e-11


def mp_reference(ak0, sk0, zeta, beta_max, spectrum, dps=30):
    """R_0, R_2, R_4, R_6 of Eq. (19) by mpmath.quad (tanh-sinh) at ``dps`` digits, with
    the knee 1/c (c = 1.339 sk0 von Karman, sk0 Dryden), the resonance peak beta_r and
    beta_r -+ zeta (beta_r = sqrt(1 - zeta^2), zeta < 1) and the cut-off 1/ak0 (where it
    is within reach, ak0 > 1e-3) as break points; R_6 to beta_max (None: infinity)."""
    with mpmath.workdps(dps):
        a, s, z = mpmath.mpf(ak0), mpmath.mpf(sk0), mpmath.mpf(zeta)
        vk = spectrum == "von-karman"
        c = mpmath.mpf("1.339") * s if vk else s
        memo = {}  # the four R_j share the nodes below beta_max: one evaluation each

        def g(b):
            if b not in memo:
                x2 = (c * b) ** 2
                if vk:
                    shape = (1 + mpmath.mpf(8) / 3 * x2) / (1 + x2) ** (mpmath.mpf(11) / 6)
                else:
                    shape = (1 + 3 * x2) / (1 + x2) ** 2
                memo[b] = mpmath.exp(-a * b) * shape / ((1 - b * b) ** 2 + 4 * z * z * b * b)
            return memo[b]

        pts = {mpmath.mpf(0), 1 / c}
        if z < 1:
            br = mpmath.sqrt(1 - z * z)
            pts |= {br - z, br, br + z}
        if a > 1e-3:
            pts.add(1 / a)
        out = []
        for j in (0, 2, 4, 6):
            end = mpmath.mpf(beta_max) if (j == 6 and beta_max is not None) else mpmath.inf
            split = [*sorted(p for p in pts if p < end), end]
            out.append(float(s / mpmath.pi * mpmath.quad(lambda b, j=j: b**j * g(b), split)))
        return tuple(out)


# One point at each limit, (ak0, sk0, zeta, beta_max, spectrum): R_0, R_2, R_4, R_6 by
# mp_reference (the same at 45 digits; the same with decade and graded peak break points).
# SK0_MIN with Dryden at zeta = 1 (coincident poles: the quadrature, not the closed form).
LIMIT_REFERENCES = {
    "SK0_MIN": (
        (0.03, 1e-6, 1.0, 10.0, "dryden"),
        (
            2.453317212029855e-07,
            2.1692766301254592e-07,
            9.93114251581012e-06,
            8.046760141450366e-05,
        ),
    ),
    "SK0_MAX": (
        (0.03, 1e6, 0.3, 10.0, "von-karman"),
        (1.0000201889584657, 0.00012013405574308049, 0.00014563977540911371, 0.0008209101624690825),
    ),
    "ZETA_MIN": (
        (0.03, 20.0, 1e-6, 10.0, "von-karman"),
        (53870.440716177465, 53869.510314388746, 53869.55482041466, 53870.54716431512),
    ),
    "AK0_MIN": (
        (1e-30, 20.0, 0.3, 10.0, "von-karman"),
        (1.0489199189830056, 0.16553727096533657, 0.22255021142350695, 1.3041192861118323),
    ),
    "BETA_FINITE_MAX": (
        (0.0, 20.0, 0.3, 1e100, "von-karman"),
        (1.0489199189830056, 0.16553727096533657, 0.22255021142350695, 1.144350764726648e132),
    ),
}


def test_the_limits_are_the_documented_ones():
    """The constants hold the limits the messages and the docs state."""
    assert (integrals.AK0_MIN, integrals.AK0_MAX) == (1e-30, 100.0)
    assert (integrals.SK0_MIN, integrals.SK0_MAX) == (1e-6, 1e6)
    assert (integrals.ZETA_MIN, integrals.BETA_FINITE_MAX) == (1e-6, 1e100)


@pytest.mark.parametrize("limit", LIMIT_REFERENCES)
def test_each_limit_is_accepted_and_agrees_with_mpmath(limit):
    """At the limit itself: R_0..R_6 within RTOL of the 30-digit reference, and the
    cumulative integrals to (beta_max, inf) give the same values."""
    (ak0, sk0, zeta, beta_max, spectrum), ref = LIMIT_REFERENCES[limit]
    got = response_integrals(ak0, sk0, zeta, beta_max, spectrum=spectrum)
    np.testing.assert_allclose(got, ref, rtol=RTOL, atol=0)
    beta = [beta_max, np.inf] if ak0 > 0 else [beta_max]
    cum = cumulative_response_integrals(ak0, sk0, zeta, beta, spectrum=spectrum)
    np.testing.assert_allclose([*cum[-1, :3], cum[0, 3]], ref, rtol=RTOL, atol=0)


def test_limit_references_mpmath():
    """The stored references are what mp_reference gives (slow: about 1.2 s)."""
    for point, ref in LIMIT_REFERENCES.values():
        np.testing.assert_allclose(mp_reference(*point), ref, rtol=1e-15, atol=0)


@pytest.mark.parametrize("spectrum", ["von-karman", "dryden"])
def test_the_corners_of_the_domain_give_finite_integrals(spectrum):
    """Every combination of the limits (and of zeta on both sides of the switch between
    the two quadrature schemes, 0.95, and at 1): finite, non-negative integrals, also
    cumulative, in one vectorised call and point by point (a point alone takes the panel
    counts of its own spans)."""
    ak0 = [0.0, 1e-30, 100.0]
    sk0 = [1e-6, 1e6]
    zeta = [1e-6, np.nextafter(0.95, 0), 0.95, 1.0, 10.0]
    beta_max = [10.0, 1e100, np.inf]
    points = [p for p in itertools.product(ak0, sk0, zeta, beta_max) if p[0] > 0 or p[3] < np.inf]
    a, s, z, b = np.array(points).T
    every = response_integrals(a, s, z, b, spectrum=spectrum)
    assert np.all(np.isfinite(every)) and np.all(every >= 0)
    for a, s, z in itertools.product(ak0, sk0, zeta):
        beta = [0.0, 1.0, 1e100] + ([np.inf] if a > 0 else [])
        cum = cumulative_response_integrals(a, s, z, beta, spectrum=spectrum)
        assert np.all(np.isfinite(cum)) and np.all(cum >= 0), (a, s, z)
        alone = response_integrals(a, s, z, 1e100, spectrum=spectrum)
        assert np.all(np.isfinite(alone)) and np.all(alone >= 0), (a, s, z)


def refused(call, *args, **kwargs) -> str:
    """The message of the IntegralDomainError ``call(*args, **kwargs)`` raises."""
    with pytest.raises(IntegralDomainError) as raised:
        call(*args, **kwargs)
    return str(raised.value)


AK0 = "ak0 must be 0 or in [1e-30, 100]; got ak0="
SK0 = "sk0 must be in [1e-06, 1e+06]; got sk0="
ZETA = "zeta must be in [1e-06, 10] (a damped mode); got zeta="
BETA_MAX = "beta_max must be in (0, 1e+100], or np.inf or None for untruncated; got beta_max="
BETA = "beta must be in [0, 1e+100] (np.inf allowed); got beta="


@pytest.mark.parametrize("spectrum", ["von-karman", "dryden"])
def test_just_beyond_each_limit_is_refused(spectrum):
    """One floating-point step outside each limit (np.nextafter), each parameter named
    with its value and the accepted range."""
    below, above = (lambda x: np.nextafter(x, 0)), (lambda x: np.nextafter(x, np.inf))

    def ri(*args):
        return refused(response_integrals, *args, spectrum=spectrum)

    assert ri(below(1e-30), 1.0, 0.3) == AK0 + "9.999999999999999e-31"
    assert ri(above(100.0), 1.0, 0.3) == AK0 + "100.00000000000001"
    assert ri(0.1, below(1e-6), 0.3) == SK0 + "9.999999999999997e-07"
    assert ri(0.1, above(1e6), 0.3) == SK0 + "1000000.0000000001"
    assert ri(0.1, 1.0, below(1e-6)) == ZETA + "9.999999999999997e-07"
    assert ri(0.1, 1.0, above(10.0)) == ZETA + "10.000000000000002"
    assert ri(0.0, 1.0, 0.3, above(1e100)) == BETA_MAX + "1.0000000000000002e+100"
    assert ri(0.1, 1.0, 0.3, [10.0, above(1e100)]) == BETA_MAX + "1.0000000000000002e+100"

    def cumulative(*args):
        return refused(cumulative_response_integrals, *args, spectrum=spectrum)

    assert cumulative(below(1e-30), 1.0, 0.3, [1.0]) == AK0 + "9.999999999999999e-31"
    assert cumulative(0.1, below(1e-6), 0.3, [1.0]) == SK0 + "9.999999999999997e-07"
    assert cumulative(0.1, above(1e6), 0.3, [1.0]) == SK0 + "1000000.0000000001"
    assert cumulative(0.1, 1.0, below(1e-6), [1.0]) == ZETA + "9.999999999999997e-07"
    assert cumulative(0.0, 1.0, 0.3, [1.0, above(1e100)]) == BETA + "1.0000000000000002e+100"


def test_outside_domain_marks_what_response_integrals_refuses():
    """The mask the envelope flags its conditions with: at each limit and one step
    beyond it, NaN, and a k0 = 0, it is True exactly where response_integrals refuses
    the point (by hand: the limits of the module docstring)."""
    below, above = (lambda x: np.nextafter(x, 0)), (lambda x: np.nextafter(x, np.inf))
    points = [  # (ak0, sk0, zeta, outside)
        (0.0, 1.0, 0.3, False), (1e-30, 1e-6, 1e-6, False), (100.0, 1e6, 10.0, False),
        (below(1e-30), 1.0, 0.3, True), (above(100.0), 1.0, 0.3, True),
        (0.1, below(1e-6), 0.3, True), (0.1, above(1e6), 0.3, True),
        (0.1, 1.0, below(1e-6), True), (0.1, 1.0, above(10.0), True),
        (np.nan, 1.0, 0.3, True), (0.1, np.nan, 0.3, True), (0.1, 1.0, np.nan, True),
    ]  # fmt: skip
    a, s_, z, outside = (np.array(column) for column in zip(*points, strict=True))
    assert outside_domain(a, s_, z).tolist() == outside.tolist()
    for ak0, sk0, zeta, out in points:
        if out:
            with pytest.raises(IntegralDomainError):
                response_integrals(ak0, sk0, zeta, 10.0)
        else:
            assert np.all(np.isfinite(response_integrals(ak0, sk0, zeta, 10.0)))


def test_the_inputs_that_overflowed_are_refused():
    """Accepted before the limits, these failed with an OverflowError (zeta = 1e-300:
    'cannot convert float infinity to integer') or a FloatingPointError ('non-finite
    response integral (please report this input)'); now the domain refuses them."""
    assert refused(response_integrals, 0.1, 20.0, 1e-300) == ZETA + "1e-300"
    assert refused(response_integrals, 0.1, 1e308, 0.3) == SK0 + "1e+308"
    assert refused(response_integrals, 100.0, 1e308, 0.3) == SK0 + "1e+308"
    assert refused(response_integrals, 0.1, 1e200, 0.3) == SK0 + "1e+200"
    assert refused(response_integrals, 0.0, 1e-300, 0.3, 10.0) == SK0 + "1e-300"
    assert refused(response_integrals, 1e-300, 1e300, 10.0) == AK0 + "1e-300"
    assert refused(response_integrals, 1e-60, 1.0, 0.3, 10.0) == AK0 + "1e-60"
    assert refused(response_integrals, 0.0, 1.0, 0.3, 1e300) == BETA_MAX + "1e+300"
    dryden = {"spectrum": "dryden"}
    assert refused(response_integrals, 0.1, 1e308, 0.3, **dryden) == SK0 + "1e+308"
    assert refused(response_integrals, 0.0, 1e-300, 0.3, 10.0, **dryden) == SK0 + "1e-300"
    cumulative = cumulative_response_integrals
    assert refused(cumulative, 0.1, 1e308, 0.3, [1e300, np.inf]) == SK0 + "1e+308"
    assert refused(cumulative, 0.1, 20.0, 1e-300, [1.0]) == ZETA + "1e-300"
    assert refused(cumulative, 0.0, 1.0, 0.3, [1.0, 1e300]) == BETA + "1e+300"
