"""The Dryden spectrum and its response integrals (gustreport.core.spectra,
gustreport.core.dryden, and gustreport.core.integrals with ``spectrum="dryden"``).

Expected values: the 30-digit mpmath references of ``tests/data/dryden_references.csv``
(scripts/make_integral_references.py, composite Gauss-Legendre in mpmath, independent of
the code), hand derivations written out below, and mpmath for the exponential integral.

Tolerances: RTOL = 1e-11 for the integrals, as in tests/test_integrals.py (the closed form
reaches 3e-13 where it is used, the quadrature 5e-13). The closed form alone is checked
against its own error estimate: error <= 2e-14 * condition number (measured ratio 3.3e-15;
a factor 6 of margin), which is what the choice between closed form and quadrature relies
on.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from scipy import integrate

from gustreport.core import integrals
from gustreport.core.dryden import COND_MAX, closed_form_integrals, e1_scaled
from gustreport.core.integrals import cumulative_response_integrals, response_integrals
from gustreport.core.spectra import dryden_psd, von_karman_psd

from .reference_data import load_dryden_references

RTOL = 1e-11


def dryden_quadrature(pts):
    """The quadrature path alone (the fallback of response_integrals), on rows of points."""
    a, s, z, b = (np.ascontiguousarray(x) for x in pts.T)
    return integrals._quadrature(a, s, z, b, integrals._SPECTRA["dryden"])


# (a) the spectrum -----------------------------------------------------------------------
def test_psd_integrates_to_sigma_squared():
    """Hand derivation: with x = L omega/U, int_0^inf (1 + 3x^2)/(1 + x^2)^2 dx
    = int 1/(1+x^2) + 2 int x^2/(1+x^2)^2 = pi/2 + 2 (pi/4) = pi, so int Phi domega
    = sigma^2 L/(pi U) * (U/L) * pi = sigma^2."""
    L, U, sigma = 533.4, 85.0, 1.7
    total = integrate.quad(lambda w: dryden_psd(w, L, U, sigma), 0, np.inf, epsrel=1e-12)[0]
    assert total == pytest.approx(sigma**2, rel=1e-10)


def test_psd_values_by_hand():
    L, U, sigma = 762.0, 100.0, 2.0
    base = sigma**2 * L / (np.pi * U)
    # x = L omega/U = 1: (1 + 3)/(1 + 1)^2 = 1
    assert dryden_psd(U / L, L, U, sigma) == pytest.approx(base, rel=1e-15)
    # x = 3: (1 + 27)/(10)^2 = 0.28
    assert dryden_psd(3 * U / L, L, U, sigma) == pytest.approx(0.28 * base, rel=1e-15)
    # high frequency: 3/x^2 (slope -2, von Karman -5/3)
    w = 1e4 * U / L
    assert dryden_psd(w, L, U, sigma) == pytest.approx(3e-8 * base, rel=1e-7)
    assert dryden_psd(np.array([0.0, 1.0]), L, U).shape == (2,)


def test_psd_same_low_frequency_level_as_von_karman():
    assert dryden_psd(0.0, 762.0, 100.0) == von_karman_psd(0.0, 762.0, 100.0)


# (b) stored 30-digit references ---------------------------------------------------------
def test_stored_references_default_path():
    pts, ref = load_dryden_references()
    assert len(pts) >= 400
    got = response_integrals(*pts.T, spectrum="dryden")
    err = np.abs(got / ref - 1.0)
    assert err.max() < RTOL, f"worst {err.max():.2e} at {pts[err.max(1).argmax()]}"


def test_stored_references_quadrature_path():
    pts, ref = load_dryden_references()
    err = np.abs(dryden_quadrature(pts) / ref - 1.0)
    assert err.max() < RTOL, f"worst {err.max():.2e} at {pts[err.max(1).argmax()]}"


def test_closed_form_error_within_its_condition_number():
    pts, ref = load_dryden_references()
    with np.errstate(all="ignore"):
        got, cond = closed_form_integrals(*(np.ascontiguousarray(x) for x in pts.T))
        err = np.abs(got / ref - 1.0).max(axis=1)
    finite = np.isfinite(cond)
    assert np.all(err[finite] <= 2e-14 * cond[finite])
    used = cond <= COND_MAX
    assert used.mean() > 0.6  # the closed form serves most points ...
    assert err[used].max() < 1e-12  # ... and there it is at least this accurate
    # all of the original box (zeta < 0.95, ak0 <= 1) is served by the closed form
    box = (pts[:, 2] < 0.95) & (pts[:, 0] > 0)
    assert np.all(used[box])


def test_condition_number_is_at_least_one():
    """The condition number is a sum of moduli over the modulus of the sum: >= 1 (to
    rounding) wherever it is finite, and large where the terms cancel (the coincident
    poles below)."""
    pts, _ = load_dryden_references()
    with np.errstate(all="ignore"):
        _, cond = closed_form_integrals(*(np.ascontiguousarray(x) for x in pts.T))
    finite = np.isfinite(cond)
    assert finite.mean() > 0.8 and np.all(cond[finite] >= 1 - 1e-12)


def _condition_by_definition(ak0, sk0, zeta, beta_max):
    """R_j and the condition number of each (j = 0, 2, 4, 6) from the definition in the
    docstring of gustreport.core.dryden, worked out here independently in mpmath (30
    digits): the partial fractions in t = beta^2 (the residues at the resonance poles tau,
    roots of t^2 + (4 zeta^2 - 2) t + 1; at the double Dryden pole t = -q^2, q = 1/sk0,
    the value and the derivative of h = (t + q^2)^2 f by mpmath.diff), each term integrated
    with E_1 (a > 0: int_0^B e^(-a beta)/(beta - z) = g(-az) - e^(-aB) g(a(B - z)),
    g = e^w E_1; 1/(beta^2 - u^2) split into 1/(beta - u) and 1/(beta + u)) or with arctan
    (a = 0). The condition number: the sum of the moduli of the coefficients times the moduli
    of the pieces (each E_1 value, or the elementary integral), over the modulus of the
    result."""
    with mpmath.workdps(30):
        a, s, z = (mpmath.mpf(x) for x in (ak0, sk0, zeta))
        big = mpmath.inf if math.isinf(beta_max) else mpmath.mpf(beta_max)
        q = 1 / s
        q2 = q * q
        c = 1 - 2 * z * z
        root = mpmath.sqrt(mpmath.mpc(c * c - 1))
        ta, tb = c + root, c - root
        poles = []
        for t in (ta, tb):
            u = mpmath.sqrt(mpmath.mpc(t))
            poles.append(u if mpmath.im(u) > 0 else -u)

        def g(w):
            return mpmath.exp(w) * mpmath.e1(w)

        def j_and_moduli(w, b):  # int_0^b e^(-a beta)/(beta - w) d beta
            head = g(-a * w)
            if b == mpmath.inf:
                return head, abs(head)
            tail = mpmath.exp(-a * b) * g(a * (b - w))
            return head - tail, abs(head) + abs(tail)

        def k1(u, b):  # int_0^b e^(-a beta)/(beta^2 - u^2) d beta
            if a == 0:
                v = -1j * u
                val = (mpmath.pi / 2 if b == mpmath.inf else mpmath.atan(b / v)) / v
                return val, abs(val)
            jp, mp_ = j_and_moduli(u, b)
            jm, mm = j_and_moduli(-u, b)
            return (jp - jm) / (2 * u), (mp_ + mm) / (2 * abs(u))

        def k2(b):  # int_0^b e^(-a beta)/(beta^2 + q^2)^2 d beta, by parts
            bq = 0 if b == mpmath.inf else b / (b * b + q2)
            if a == 0:
                val = (bq + (mpmath.pi / 2 if b == mpmath.inf else mpmath.atan(b / q)) / q) / 2 / q2
                return val, val
            j, mod = j_and_moduli(1j * q, b)
            e = 0 if b == mpmath.inf else mpmath.exp(-a * b) * bq
            val = (e + a * mpmath.re(j) + mpmath.im(j) / q) / (2 * q2)
            return val, (e + a * mod + mod / q) / (2 * q2)

        out = []
        for m in range(4):  # j = 2m
            b = big if m == 3 else mpmath.inf

            def p(t, m=m):  # the numerator of the rational part
                return t**m * q2 * (q2 + 3 * t)

            def h(t):
                return p(t) / ((t - ta) * (t - tb))

            coefficients = [
                p(ta) / ((ta - tb) * (ta + q2) ** 2),  # residues at tau_a, tau_b
                p(tb) / ((tb - ta) * (tb + q2) ** 2),
                mpmath.diff(h, -q2),
                h(-q2),
            ]
            terms = [k1(poles[0], b), k1(poles[1], b), k1(1j * q, b), k2(b)]
            val = sum(cf * kk[0] for cf, kk in zip(coefficients, terms, strict=True))
            mag = sum(abs(cf) * kk[1] for cf, kk in zip(coefficients, terms, strict=True))
            if m == 3:  # the constant 3 q^2 the integrand tends to
                e0 = b if a == 0 else -mpmath.expm1(-a * b) / a
                val, mag = val + 3 * q2 * e0, mag + 3 * q2 * e0
            out.append((float(mpmath.re(val) * s / mpmath.pi), float(mag / abs(mpmath.re(val)))))
        return out


# under- and overdamped, a > 0 and a = 0, R_6 to infinity or to a beta_max small enough
# that R_6 has the largest condition number (its terms cancel: R_6 ~ B^7 for small B)
CONDITION_POINTS = [
    (0.03, 21.2, 0.292, 10.0),  # the paper's sample: R_0 the worst conditioned
    (0.03, 5.0, 2.0, 10.0),  # overdamped, cond 81
    (0.5, 2.0, 0.6, 1.0),  # R_6 to 1 the worst
    (0.2, 1.5, 3.0, 0.7),  # overdamped, R_6 to 0.7: cond 1.2e4
    (1.0, 0.5, 1.5, np.inf),  # overdamped, R_6 untruncated the worst
    (0.0, 1.0, 1.25, 10.0),  # the hand derivation below: cond 14 (of R_2)
    (0.0, 3.0, 0.4, 1.0),  # no attenuation, underdamped, R_6 to 1 the worst
]


@pytest.mark.parametrize("point", CONDITION_POINTS)
def test_condition_number_by_its_definition(point):
    """closed_form_integrals' condition number (which chooses between the closed form and
    the quadrature) is the largest of the four of _condition_by_definition, to 1e-10
    relative (both are ratios of sums of moduli evaluated in double precision; measured
    agreement 1e-13 at cond 1.2e4). The independent R_j check the decomposition against
    the quadrature path at 1e-11. At (0, 1, 1.25, 10) by hand, with the terms of R_2 in
    test_no_attenuation_hand_derivation: (4 + 44 + 90 + 30)/135 over 4/45 = 14."""
    by_definition = _condition_by_definition(*point)
    with np.errstate(all="ignore"):
        _, cond = closed_form_integrals(*(np.array([x]) for x in point))
    expected = max(c for _, c in by_definition)
    assert cond[0] == pytest.approx(expected, rel=1e-10)
    quad = dryden_quadrature(np.array([point]))[0]
    np.testing.assert_allclose([r for r, _ in by_definition], quad, rtol=RTOL, atol=0)
    if point == (0.0, 1.0, 1.25, 10.0):
        assert cond[0] == pytest.approx(14.0, rel=1e-13)


def test_closed_form_and_quadrature_agree():
    pts, _ = load_dryden_references()
    cf, cond = closed_form_integrals(*(np.ascontiguousarray(x) for x in pts.T))
    used = cond <= COND_MAX
    quad = dryden_quadrature(pts[used])
    np.testing.assert_allclose(cf[used], quad, rtol=RTOL, atol=0)


def test_references_cover_the_special_cases():
    pts, _ = load_dryden_references()
    a, s, z, _ = pts.T
    assert np.sum(a == 0) >= 30
    assert np.sum((z == 1.0) & (s == 1.0)) >= 2  # all four poles at beta = i
    for zeta in (1.5, 3.0, 10.0):  # resonance pole i p = Dryden pole i/sk0
        r = math.sqrt(zeta * zeta - 1)
        for p in (1 / (zeta + r), zeta + r):
            assert np.any((z == zeta) & (np.abs(s * p - 1) < 1e-12))
    for zeta in (0.7, 1.0, 1.5, 3.0, 10.0):
        assert np.sum(z == zeta) >= 30


# (c) coincident poles: the closed form declines, the result stays exact ------------------
COINCIDENT = [
    (1.0, 20.0),  # critical damping: double resonance pole at i
    (1.0, 1.0),  # and the Dryden double pole there too
    (3.0, 1 / (3.0 - math.sqrt(8.0))),  # resonance pole i p1 = Dryden pole i/sk0
    (3.0, 1 / (3.0 + math.sqrt(8.0))),  # resonance pole i p2 = Dryden pole i/sk0
]
# _mp_dryden(0.03, sk0, zeta, 10.0) (30 digits) at those points, recomputed by
# test_coincident_pole_references_mpmath (slow; kept here so that `make mutation`, which
# runs this check for every mutant of the integrals, takes milliseconds over it)
COINCIDENT_REFERENCES = {
    COINCIDENT[0]: (0.8936581582021572, 0.03224731543468084, 0.0324029939748804,
                    0.3149456108060181),
    COINCIDENT[1]: (0.24607655688968746, 0.1196377091295332, 0.4107627350618591,
                    5.65069835500104),
    COINCIDENT[2]: (0.3728762518067926, 0.016764469882916667, 0.03076614532070878,
                    0.5228473782252298),
    COINCIDENT[3]: (0.01422858027999118, 0.009201840743846116, 0.3403087512218125,
                    6.977559204662875),
}  # fmt: skip


@pytest.mark.parametrize(("zeta", "sk0"), COINCIDENT)
def test_coincident_poles_fall_back_to_quadrature(zeta, sk0):
    pt = [np.array([x]) for x in (0.03, sk0, zeta, 10.0)]
    with np.errstate(all="ignore"):
        _, cond = closed_form_integrals(*pt)
    assert not cond[0] <= COND_MAX
    got = response_integrals(0.03, sk0, zeta, 10.0, spectrum="dryden")
    np.testing.assert_allclose(got, COINCIDENT_REFERENCES[zeta, sk0], rtol=RTOL)


@pytest.mark.parametrize(("zeta", "sk0"), COINCIDENT)
def test_coincident_pole_references_mpmath(zeta, sk0):
    ref = [float(x) for x in _mp_dryden(0.03, sk0, zeta, 10.0)]
    np.testing.assert_allclose(ref, COINCIDENT_REFERENCES[zeta, sk0], rtol=1e-15)


def _mp_dryden(ak0, sk0, zeta, beta_max):
    """R0..R6 by mpmath.quad (tanh-sinh), split at the pole moduli, 30 digits."""
    with mpmath.workdps(30):
        a, s, z = mpmath.mpf(ak0), mpmath.mpf(sk0), mpmath.mpf(zeta)

        def f(b, j):
            x2 = (s * b) ** 2
            den = (1 - b * b) ** 2 + 4 * z * z * b * b
            return s / mpmath.pi * b**j * mpmath.exp(-a * b) * (1 + 3 * x2) / (den * (1 + x2) ** 2)

        r = mpmath.sqrt(abs(z * z - 1))
        marks = sorted({1 / s, z - r if z >= 1 else 1, z + r if z >= 1 else 1})
        split = [mpmath.mpf(0)] + [m * k for m in marks for k in (0.25, 1, 4)]
        split = sorted(set(split))
        out = []
        for j in (0, 2, 4, 6):
            end = mpmath.mpf(beta_max) if j == 6 else mpmath.inf
            pts = [p for p in split if p < end] + [end]
            out.append(mpmath.quad(lambda b, j=j: f(b, j), pts))
        return out


# (d) a = 0: elementary closed form, against a hand derivation -----------------------------
def test_no_attenuation_hand_derivation():
    """zeta = 5/4, sk0 = 1, ak0 = 0. Then sqrt(zeta^2 - 1) = 3/4, p1 = 1/2, p2 = 2, q = 1:
    the integrand of R_j is t^m (1 + 3t) / [(t + 1/4)(t + 4)(t + 1)^2] / pi, t = beta^2.
    Partial fractions (m = 0): 16/135 /(t + 1/4) + 44/135 /(t + 4) - 4/9 /(t + 1)
    + 8/9 /(t + 1)^2; with int_0^inf dbeta/(beta^2 + v^2) = pi/(2v) and
    int_0^inf dbeta/(beta^2 + 1)^2 = pi/4:
    R_0 = 16/135 + 11/135 - 2/9 + 2/9 = 1/5. Likewise (residues times t^m, the double-pole
    derivative gets -m - 1/2 in place of -1/2): R_2 = -4/135 - 44/135 + 2/3 - 2/9 = 4/45,
    R_4 = 1/135 + 176/135 - 10/9 + 2/9 = 19/45."""
    expected = [1 / 5, 4 / 45, 19 / 45]
    got = response_integrals(0.0, 1.0, 1.25, 10.0, spectrum="dryden")
    np.testing.assert_allclose(got[:3], expected, rtol=1e-14)
    cf, cond = closed_form_integrals(*(np.array([x]) for x in (0.0, 1.0, 1.25, 10.0)))
    assert cond[0] <= COND_MAX
    np.testing.assert_allclose(cf[0, :3], expected, rtol=1e-14)
    quad = dryden_quadrature(np.array([[0.0, 1.0, 1.25, 10.0]]))
    np.testing.assert_allclose(quad[0, :3], expected, rtol=1e-12)


def test_r6_truncated_no_attenuation_hand_derivation():
    """Same point, R_6 to B. The integrand tends to 3/pi, and the partial fractions (m = 3:
    residues times tau^3, c_inf = 3) are -1/540 /(t + 1/4) - 2816/135 /(t + 4)
    + 28/9 /(t + 1) - 8/9 /(t + 1)^2 (the double-pole derivative: (-8/9)(-3 - 1/2)).
    With int_0^B dbeta/(beta^2 + v^2) = pi/(2v) - 1/B + O(B^-3):
    pi R_6 = 3B + pi (-1/540 - 704/135 + 14/9 - 2/9) + 17.75/B + O(B^-3)
    (17.75 = -(sum of the simple-pole residues), from f = 3 - 17.75/t + ... at infinity),
    i.e. R_6 = 3B/pi - 2097/540 + 17.75/(pi B); at B = 1e4 the rest is ~1e-11 absolute."""
    big = 1e4
    r6 = response_integrals(0.0, 1.0, 1.25, big, spectrum="dryden")[3]
    expected = 3 * big / math.pi - 2097 / 540 + 17.75 / (math.pi * big)
    assert r6 == pytest.approx(expected, rel=1e-13)


# (e) E1 of complex argument ---------------------------------------------------------------
def test_e1_scaled_against_mpmath():
    """Over the arguments the closed form uses: lower half-plane, moduli 1e-4 ... 3000,
    real part >= -200 (it is -ak0 Re(pole) >= -100)."""
    mods = np.geomspace(1e-4, 3000.0, 40)
    angs = np.linspace(-np.pi + 0.01, -0.01, 25)
    w = (mods[:, None] * np.exp(1j * angs[None, :])).ravel()
    w = w[w.real >= -200.0]
    got = e1_scaled(w)
    with mpmath.workdps(25):
        ref = np.array([complex(mpmath.exp(mpmath.mpc(x)) * mpmath.e1(mpmath.mpc(x))) for x in w])
    err = np.abs(got / ref - 1)
    assert err.max() < 3e-14, f"worst {err.max():.1e} at {w[err.argmax()]}"


def test_e1_scaled_where_scipy_exp1_is_inaccurate():
    """Near |w| = 5 close to the positive real axis scipy's exp1 loses digits (1e-12); the
    continued fraction used there is exact to ~1e-15."""
    w = np.array([4.95 * np.exp(-0.209j), 3.6 * np.exp(-0.26j), 4.76 * np.exp(-0.314j)])
    with mpmath.workdps(25):
        ref = np.array([complex(mpmath.exp(mpmath.mpc(x)) * mpmath.e1(mpmath.mpc(x))) for x in w])
    assert np.max(np.abs(e1_scaled(w) / ref - 1)) < 2e-15


def test_e1_scaled_at_the_bounds_of_the_continued_fraction_region():
    """The continued fraction serves Re w > 0 with |w| >= 2 and |arg w| <= 1.2 (or
    |w| >= 40), scipy's exp1 the rest. Just inside the region near its corners (|w| 2.1
    to 2.3, Re w < 1; |w| < 3 close to the real axis) exp1 is 3e-15 to 1.2e-14 off, the
    continued fraction within 2e-15 (measured); just beyond |arg w| = 1.2 near |w| = 2 the
    60-term fraction is 5e-14 to 2e-13 off, exp1 within 1e-14. References: mpmath, 25
    digits."""
    inside = np.array([2.3 * np.exp(-1.15j), 2.1 * np.exp(-1.1j), 2.5 * np.exp(-0.1j),
                       2.1 * np.exp(-0.31j)])  # fmt: skip
    beyond = np.array([2.0 * np.exp(-1.52j), 2.05 * np.exp(-1.45j), 2.0 * np.exp(-1.56j)])
    for w, tol in ((inside, 2e-15), (beyond, 1e-14)):
        with mpmath.workdps(25):
            ref = np.array(
                [complex(mpmath.exp(mpmath.mpc(x)) * mpmath.e1(mpmath.mpc(x))) for x in w]
            )
        err = np.abs(e1_scaled(w) / ref - 1)
        assert err.max() < tol, f"worst {err.max():.1e} at {w[err.argmax()]}"


# (f) cumulative ---------------------------------------------------------------------------
@pytest.mark.parametrize("zeta", [0.292, 2.0])
def test_cumulative_dryden(zeta):
    beta = np.concatenate([[0.0], np.geomspace(1e-3, 1e5, 200), [np.inf]])
    c = cumulative_response_integrals(0.029, 21.2, zeta, beta, spectrum="dryden")
    assert np.all(c[0] == 0.0) and np.all(np.diff(c, axis=0) >= 0.0)
    full = response_integrals(0.029, 21.2, zeta, spectrum="dryden")
    np.testing.assert_allclose(c[-1], full, rtol=1e-11)
    c10 = cumulative_response_integrals(0.029, 21.2, zeta, [10.0], spectrum="dryden")
    r10 = response_integrals(0.029, 21.2, zeta, 10.0, spectrum="dryden")
    assert c10[0, 3] == pytest.approx(r10[3], rel=1e-11)


# (g) domain ---------------------------------------------------------------------------------
def test_dryden_r6_diverges_without_attenuation():
    with pytest.raises(ValueError, match="diverges"):
        response_integrals(0.0, 20.0, 0.3, spectrum="dryden")
    with pytest.raises(ValueError, match="zeta"):
        response_integrals(0.01, 20.0, 11.0, 10.0, spectrum="dryden")


def test_dryden_broadcasting():
    out = response_integrals([[0.01], [0.1]], [5.0, 20.0, 80.0], 0.3, 10.0, spectrum="dryden")
    assert out.shape == (2, 3, 4)
    one = response_integrals(0.1, 80.0, 0.3, 10.0, spectrum="dryden")
    np.testing.assert_allclose(out[1, 2], one, rtol=1e-14)
