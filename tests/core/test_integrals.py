"""Tests of gustreport.core.integrals (the response integrals of Eq. (19)).

Tolerance: the stored 30-digit references are checked at RTOL = 1e-11 relative. The
quadrature reaches 5.6e-13 (resonant scheme, zeta < 0.95) and 8e-14 (heavily damped
scheme, 0.95 <= zeta <= 10) on them (module docstring); 1e-11 keeps a margin of about 20
for a different libm or summation order, and still fails when a segment is under-resolved
(D1 with 8 nodes instead of 14: 5e-9; the resonant scheme's knee rule off at sk0 = 0.01:
1e-9; the old tail start at sk0 = 1e-5: 1e-6).
"""

from __future__ import annotations

import math
import tracemalloc

import mpmath
import numpy as np
import pytest
from scipy import integrate

from gustreport.core import integrals
from gustreport.core.integrals import (
    SPECTRA,
    ZETA_MAX,
    IntegralDomainError,
    cumulative_response_integrals,
    response_integrals,
)

from .reference_data import load_integral_references

RTOL = 1e-11


def mp_reference(ak0, sk0, zeta, beta_max=None, dps=30, spectrum="von-karman"):
    """Independent 30-digit R0..R6 by mpmath.quad (tanh-sinh) on a graded split of the axis.

    Split points: geometric (ratio 4) from the knee (1/(1.339 sk0) von Karman, 1/sk0
    Dryden) and, for zeta < 1, from the resonance sqrt(1 - zeta^2) both ways; for
    zeta >= 1 (poles at i p1, i p2 on the imaginary axis, p1 = zeta - sqrt(zeta^2 - 1))
    geometric from min(knee, p1)/4; and every 4/ak0 in the exponential tail, then to
    infinity.
    """
    with mpmath.workdps(dps):
        a, s, z = mpmath.mpf(ak0), mpmath.mpf(sk0), mpmath.mpf(zeta)
        vk = spectrum == "von-karman"
        c = mpmath.mpf("1.339") * s if vk else s

        def f(b, j):
            x2 = (c * b) ** 2
            den = (1 - b * b) ** 2 + 4 * z * z * b * b
            if vk:
                shape = (1 + mpmath.mpf(8) / 3 * x2) / (1 + x2) ** (mpmath.mpf(11) / 6)
            else:
                shape = (1 + 3 * x2) / (1 + x2) ** 2
            return s / mpmath.pi * b**j * mpmath.exp(-a * b) * shape / den

        pts = {mpmath.mpf(0)}
        if z < 1:
            br = mpmath.sqrt(1 - z * z)
            pts.add(br)
            d = z / 2
            while d < 1e7:
                pts.add(br + d)
                if br - d > 0:
                    pts.add(br - d)
                d *= 4
            x = 1 / c / 4
        else:
            x = min(1 / c, z - mpmath.sqrt(z * z - 1)) / 4
        while x < 1e7:
            pts.add(x)
            x *= 4
        if a > 0:
            pts.update(k * 4 / a for k in range(1, 40))
        out = []
        for j in (0, 2, 4, 6):
            end = mpmath.mpf(beta_max) if (j == 6 and beta_max is not None) else mpmath.inf
            split = [p for p in sorted(pts) if p < end] + [end]
            out.append(float(mpmath.quad(lambda b, j=j: f(b, j), split)))
        return np.array(out)


# (a) stored 30-digit references ------------------------------------------------------
def test_stored_references():
    pts, ref = load_integral_references()
    assert len(pts) >= 650
    got = response_integrals(*pts.T)
    err = np.abs(got / ref - 1.0)
    assert err.max() < RTOL, f"worst relative error {err.max():.2e} at row {err.argmax() // 4}"


@pytest.mark.parametrize(
    ("lo", "hi"),
    [
        (0.0, 0.95),  # resonant scheme (the original box and zeta = 0.7)
        (0.95, 0.9999),  # heavily damped scheme, underdamped
        (0.9999, 1.0001),  # critical damping and its neighbourhood (the double pole at i)
        (1.0001, 1.1),  # just overdamped: p1, p2 close to 1
        (1.1, ZETA_MAX),  # overdamped up to zeta = 10
    ],
)
def test_stored_references_by_damping(lo, hi):
    """No accuracy hole anywhere in zeta, in particular none across zeta = 0.95 and 1."""
    pts, ref = load_integral_references()
    sel = (pts[:, 2] >= lo) & (pts[:, 2] <= hi)
    assert sel.sum() >= 24
    got = response_integrals(*pts[sel].T)
    err = np.abs(got / ref[sel] - 1.0)
    assert err.max() < RTOL, f"worst {err.max():.2e} at {pts[sel][err.max(1).argmax()]}"


def test_stored_references_cover_the_extended_range():
    """The appended rows: zeta = 0.7, 1, 1.5, 3, 10 over the (ak0, sk0) box, truncated at
    10 and elsewhere and untruncated, and the critical-damping block."""
    pts, _ = load_integral_references()
    new = pts[300:]
    for zeta in (0.7, 1.0, 1.5, 3.0, 10.0):
        at = new[new[:, 2] == zeta]
        assert len(at) >= 40
        assert at[:, 0].min() == 0.001 and at[:, 0].max() == 1.0
        assert at[:, 1].min() == 0.3 and at[:, 1].max() == 5000.0
        bm = at[:, 3]
        assert np.any(np.isinf(bm)) and np.any(bm == 10.0)
        assert np.any(np.isfinite(bm) & (bm != 10.0))
    for zeta in (0.97, 0.99, 0.999, 1.001, 1.01, 1.03):
        assert np.sum(new[:, 2] == zeta) >= 12


def test_stored_references_one_by_one_scalar_calls():
    pts, ref = load_integral_references()
    for p, r in zip(pts[:20], ref[:20], strict=True):
        np.testing.assert_allclose(response_integrals(*p), r, rtol=RTOL, atol=0)


# (b) independent in-test mpmath evaluations -------------------------------------------
INDEPENDENT = [
    (0.8 * 0.0362, 21.2, 0.292, 10.0),  # paper sample, longitudinal, beta_max = 10
    (0.029, 21.2, 0.292, None),  # longitudinal, untruncated
    (0.0163, 12.0, 0.0979, 10.0),  # paper sample, lateral
    (0.0163, 12.0, 0.0979, None),
    (0.001, 5000.0, 0.002, None),  # corner: sharpest peak, lowest knee, longest tail
    (1.0, 0.3, 0.95, 3.0),  # opposite corner
    (0.001, 0.3, 0.002, 1000.0),
    (0.0, 21.2, 0.292, 10.0),  # ak0 = 0 is allowed with a finite beta_max
    (0.029, 21.2, 0.949999, 10.0),  # both sides of the scheme switch at zeta = 0.95
    (0.029, 21.2, 0.95, 10.0),
    (0.029, 21.2, 0.98, None),
    (0.029, 21.2, 1.0, 10.0),  # critical damping: double pole at beta = i
    (0.029, 21.2, 1.0 + 1e-9, None),
    (0.029, 21.2, 1.02, 10.0),
    (0.01, 5.0, 3.0, None),  # overdamped
    (0.001, 5000.0, 10.0, None),  # corner: p1 = 0.05, p2 = 20, lowest knee, longest tail
    (1.0, 0.3, 10.0, 3.0),
    (0.0, 21.2, 2.0, 10.0),  # overdamped without attenuation
    (50.0, 2.0, 4.0, None),  # large ak0: the integrand lives below the poles
]


@pytest.mark.parametrize("point", INDEPENDENT)
def test_independent_mpmath(point):
    ref = mp_reference(*point)
    got = response_integrals(*point)
    np.testing.assert_allclose(got, ref, rtol=RTOL, atol=0)


def test_paper_sample_points_regression_guard():
    """Regression guard, not an independent check: R_0..R_6 as this code computed them
    at the paper sample's rounded points (commit of issue 17), to 1e-12. The independent
    checks of the same points are the first four rows of ``INDEPENDENT`` (mpmath, in
    this file); the paper's chart-read values are in tests/analysis/test_paper_sample.py.
    A change here with those still passing is a change of the last digits only."""
    r = response_integrals(0.8 * 0.0362, 21.2, 0.292, 10.0)
    guard = [1.0460951215546892, 0.15971548099351213, 0.19521936184081126, 1.0839145000889445]
    np.testing.assert_allclose(r, guard, rtol=1e-12, atol=0)
    lat = response_integrals(0.0163, 12.0, 0.0979, 10.0)
    guard = [1.6270155566858275, 0.7489701484419238, 0.8186512921550163, 2.2853638592215764]
    np.testing.assert_allclose(lat, guard, rtol=1e-12, atol=0)


# (c) shapes and broadcasting ---------------------------------------------------------
def test_scalar_shape():
    assert response_integrals(0.03, 20.0, 0.3).shape == (4,)
    assert response_integrals(0.03, 20.0, 0.3, 10.0).shape == (4,)


def test_broadcasting_shapes():
    a = np.array([0.01, 0.03, 0.1])[:, None]
    s = np.array([5.0, 20.0])[None, :]
    out = response_integrals(a, s, 0.3)
    assert out.shape == (3, 2, 4)
    np.testing.assert_allclose(out[1, 1], response_integrals(0.03, 20.0, 0.3), rtol=1e-14)
    assert response_integrals([0.03], [[20.0], [30.0]], 0.3, [5.0, 10.0, np.inf]).shape == (
        2,
        3,
        4,
    )


def test_beta_max_array_sensitivity():
    bm = np.array([2.0, 5.0, 10.0, 100.0, np.inf])
    out = response_integrals(0.029, 21.2, 0.292, bm)
    assert out.shape == (5, 4)
    # R0..R4 do not depend on beta_max; R6 increases with it; inf == None
    np.testing.assert_allclose(out[:, :3], out[-1:, :3].repeat(5, 0), rtol=1e-13)
    assert np.all(np.diff(out[:, 3]) > 0)
    np.testing.assert_allclose(out[-1], response_integrals(0.029, 21.2, 0.292), rtol=1e-14)


# (d), (e) domain errors ---------------------------------------------------------------
@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"ak0": -0.1}, "ak0"),
        ({"ak0": np.nan}, "ak0"),
        ({"ak0": np.inf}, "ak0"),
        ({"sk0": 0.0}, "sk0"),
        ({"sk0": -3.0}, "sk0"),
        ({"sk0": np.nan}, "sk0"),
        ({"zeta": 0.0}, "zeta"),
        ({"zeta": -0.5}, "zeta"),
        ({"zeta": 10.000001}, "zeta"),
        ({"zeta": 25.0}, "zeta"),
        ({"zeta": np.inf}, "zeta"),
        ({"zeta": np.nan}, "zeta"),
        ({"zeta": [0.5, 2.0, 11.0]}, "zeta"),
        ({"beta_max": 0.0}, "beta_max"),
        ({"beta_max": -1.0}, "beta_max"),
        ({"beta_max": np.nan}, "beta_max"),
        ({"beta_max": [10.0, -np.inf]}, "beta_max"),
        ({"ak0": [0.01, -1e-3]}, "ak0"),
    ],
)
def test_domain_errors(kwargs, name):
    args = {"ak0": 0.03, "sk0": 20.0, "zeta": 0.3, "beta_max": 10.0}
    args.update(kwargs)
    with pytest.raises(ValueError, match=name):
        response_integrals(**args)


def test_r6_diverges_without_attenuation():
    with pytest.raises(ValueError, match="diverges"):
        response_integrals(0.0, 20.0, 0.3)
    with pytest.raises(ValueError, match="diverges"):
        response_integrals([0.1, 0.0], 20.0, 0.3, np.inf)
    assert np.all(np.isfinite(response_integrals(0.0, 20.0, 0.3, 10.0)))


# (f) memory for a large call -----------------------------------------------------------
def test_million_points_memory_bounded():
    """README, Performance: "a 10⁶-point call peaks near 70 MB". The result alone is
    32 MB (10⁶ × 4 float64); the chunks (500,000 node values at a time) add about 28 MB
    (60 MB measured with numpy 2.4): the bound is the README's figure plus 5 MB for
    another numpy's temporaries, well below what one unchunked pass would need (10⁶ ×
    138 nodes × 8 bytes = 1.1 GB per array)."""
    n = 1_000_000
    a = np.full(n, 0.03)
    tracemalloc.start()
    try:
        out = response_integrals(a, 20.0, 0.3, 10.0)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert out.shape == (n, 4)
    assert 32e6 <= peak < 75e6, f"peak {peak / 1e6:.0f} MB"
    np.testing.assert_allclose(out[-1], response_integrals(0.03, 20.0, 0.3, 10.0), rtol=1e-14)


# (g) cumulative integrals ---------------------------------------------------------------
def test_cumulative_monotone_and_limit():
    beta = np.concatenate([[0.0], np.geomspace(1e-4, 1e6, 400), [np.inf]])
    c = cumulative_response_integrals(0.029, 21.2, 0.292, beta)
    assert c.shape == (beta.size, 4)
    assert np.all(c[0] == 0.0)
    assert np.all(np.diff(c, axis=0) >= 0.0)
    full = response_integrals(0.029, 21.2, 0.292)
    np.testing.assert_allclose(c[-1], full, rtol=1e-11)  # sum of 402 pieces
    np.testing.assert_allclose(c[-2], full, rtol=1e-10)  # beta = 1e6 ~ infinity here
    # the R6 column at beta = 10 is the truncated R6
    c10 = cumulative_response_integrals(0.029, 21.2, 0.292, [10.0])
    assert c10[0, 3] == pytest.approx(response_integrals(0.029, 21.2, 0.292, 10.0)[3], rel=1e-13)


def test_cumulative_against_mpmath():
    b = [0.5, 1.0, 3.0]
    c = cumulative_response_integrals(0.0163, 12.0, 0.0979, b)
    for k, bk in enumerate(b):
        with mpmath.workdps(30):
            ref = [
                mp_reference(0.0163, 12.0, 0.0979, beta_max=bk)[3],
            ]
        assert c[k, 3] == pytest.approx(ref[0], rel=RTOL)
    # R0 at 1.0 by a direct mpmath integral
    with mpmath.workdps(30):
        s, z, cc = mpmath.mpf(12), mpmath.mpf("0.0979"), mpmath.mpf("1.339") * 12

        def f(x):
            x2 = (cc * x) ** 2
            return (
                s
                / mpmath.pi
                * mpmath.exp(-mpmath.mpf("0.0163") * x)
                * (1 + 8 * x2 / 3)
                / (((1 - x * x) ** 2 + 4 * z * z * x * x) * (1 + x2) ** (mpmath.mpf(11) / 6))
            )

        r0 = float(mpmath.quad(f, [0, 1 / cc, 0.5, 0.9, 0.99, 1.0]))
    assert c[1, 0] == pytest.approx(r0, rel=RTOL)


def test_cumulative_errors():
    with pytest.raises(ValueError, match="scalars"):
        cumulative_response_integrals([0.1, 0.2], 20.0, 0.3, [1.0])
    for sk0, zeta in (([20.0], 0.3), (20.0, [0.3])):  # any one of the three
        with pytest.raises(ValueError, match="scalars"):
            cumulative_response_integrals(0.1, sk0, zeta, [1.0])
    with pytest.raises(ValueError, match="increasing"):
        cumulative_response_integrals(0.1, 20.0, 0.3, [2.0, 1.0])
    with pytest.raises(ValueError, match="beta"):
        cumulative_response_integrals(0.1, 20.0, 0.3, [-1.0, 1.0])
    with pytest.raises(ValueError, match="diverges"):
        cumulative_response_integrals(0.0, 20.0, 0.3, [1.0, np.inf])


@pytest.mark.parametrize("spectrum", SPECTRA)
@pytest.mark.parametrize(
    "point",
    [
        (0.03, 21.2, 0.6),  # resonant scheme; segment 3 is empty (w = beta_r/2)
        (90.0, 0.5, 0.3),  # ak0 > 4: the panels that follow the cut-off below beta = 2
        (0.03, 21.2, 0.95),  # the first damping of the heavily damped scheme
        (0.03, 21.2, 2.0),
    ],
)
def test_cumulative_to_infinity_is_the_whole_integral(spectrum, point):
    """The pieces of cumulative_response_integrals sum to response_integrals (untruncated)
    at beta = inf, through segments that are empty, the cut-off panels of a large ak0 and
    both schemes; a repeated beta adds an interval of length zero (exactly nothing)."""
    beta = np.array([0.5, 1.0, 1.0, 3.0, np.inf])
    c = cumulative_response_integrals(*point, beta, spectrum=spectrum)
    np.testing.assert_allclose(c[-1], response_integrals(*point, spectrum=spectrum), rtol=1e-11)
    np.testing.assert_array_equal(c[1], c[2])
    assert np.all(np.diff(c, axis=0) >= 0)


def _scipy_integrals(a, s, z, bmax, spectrum):
    """R0..R6 of Eq. (19) by scipy's adaptive quadrature (independent of the code's
    segments), for a large ak0: the integrand is gone long before beta = 80/ak0."""
    c = 1.339 * s if spectrum == "von-karman" else s

    def f(b, j):
        x2 = (c * b) ** 2
        if spectrum == "von-karman":
            shape = (1 + 8 / 3 * x2) / (1 + x2) ** (11 / 6)
        else:
            shape = (1 + 3 * x2) / (1 + x2) ** 2
        return (
            s / math.pi * b**j * math.exp(-a * b) * shape / ((1 - b * b) ** 2 + 4 * z * z * b * b)
        )

    out = []
    for j in (0, 2, 4, 6):
        hi = bmax if j == 6 else 80.0 / a
        pts = sorted({p for p in (1 / c, 1.0, 1 / a, 10 / a) if p < hi})
        quad = integrate.quad(f, 0, hi, args=(j,), points=pts, epsabs=0, epsrel=1e-13, limit=400)
        out.append(quad[0])
    return np.array(out)


@pytest.mark.parametrize("spectrum", SPECTRA)
@pytest.mark.parametrize(
    "point", [(5.0, 21.2, 10.0, 10.0), (30.0, 2.0, 2.0, 10.0), (3.0, 0.5, 1.0, 10.0),
              (40.0, 21.2, 0.97, 10.0)],
)  # fmt: skip
def test_heavily_damped_large_attenuation_against_adaptive_quadrature(spectrum, point):
    """ak0 from 3 to 40 (beyond the stored references): the segments of the heavily damped
    scheme clipped by the cut-off at 60/ak0; measured agreement 1.5e-12."""
    got = response_integrals(*point, spectrum=spectrum)
    np.testing.assert_allclose(got, _scipy_integrals(*point, spectrum), rtol=1e-10, atol=0)


# (h) damping beyond the paper: 0 < zeta <= 10 ------------------------------------------
@pytest.mark.parametrize("bad", [0.0, -1.0, 10.5, 1e3])
def test_zeta_domain_names_the_value(bad):
    with pytest.raises(IntegralDomainError, match=rf"zeta.*got zeta={bad!r}"):
        response_integrals(0.03, 20.0, bad, 10.0)
    with pytest.raises(IntegralDomainError, match=rf"got zeta={bad!r}"):
        cumulative_response_integrals(0.03, 20.0, bad, [1.0])


def test_zeta_limits_accepted():
    for zeta in (1e-4, 0.95, 1.0, ZETA_MAX):
        assert np.all(np.isfinite(response_integrals(0.03, 20.0, zeta, 10.0)))


@pytest.mark.parametrize("spectrum", SPECTRA)
@pytest.mark.parametrize("switch", [0.95, 1.0])
def test_continuous_across_scheme_switch_and_critical_damping(spectrum, switch):
    """zeta = 0.95 changes the quadrature scheme; zeta = 1 changes the pole geometry. Just
    below and just above, the values agree to the method's accuracy (the integrals are
    smooth in zeta: a jump would be a scheme error)."""
    pts = [(0.029, 21.2, 10.0), (0.001, 5000.0, None), (1.0, 0.3, 3.0), (0.2, 1.0, None)]
    for a, s, b in pts:
        lo = response_integrals(a, s, switch * (1 - 1e-13), b, spectrum=spectrum)
        hi = response_integrals(a, s, switch * (1 + 1e-13), b, spectrum=spectrum)
        np.testing.assert_allclose(lo, hi, rtol=2e-12, atol=0)


def test_mixed_schemes_in_one_call_match_single_calls():
    zeta = np.array([0.01, 0.3, 0.9499, 0.95, 0.999, 1.0, 1.2, 5.0, 10.0])
    out = response_integrals(0.02, 30.0, zeta, 10.0)
    assert out.shape == (zeta.size, 4)
    for k, z in enumerate(zeta):
        np.testing.assert_allclose(out[k], response_integrals(0.02, 30.0, z, 10.0), rtol=1e-12)


def test_overdamped_limit_against_hand_asymptote():
    """zeta -> large: (1-b^2)^2 + 4 zeta^2 b^2 ~ (b^2 + p1^2)(b^2 + p2^2) with p1 ~ 1/(2 zeta):
    for sk0 -> 0 (flat spectrum, sk0/pi factor aside) and ak0 = 0, R_0 * pi/sk0 tends to
    int_0^inf dbeta / [(b^2 + p1^2)(b^2 + p2^2)] = pi / (2 p1 p2 (p1 + p2)) = pi/(4 zeta)
    (partial fractions, p1 p2 = 1, p1 + p2 = 2 zeta). With sk0 = 1e-6 the von Karman knee
    is at beta ~ 7e5 >> p2, so the flat-spectrum value holds to ~1e-6."""
    zeta = 4.0
    r0 = response_integrals(0.0, 1e-6, zeta, 10.0)[0]
    assert r0 * np.pi / 1e-6 == pytest.approx(np.pi / (4 * zeta), rel=1e-5)


def test_cumulative_overdamped_against_mpmath():
    b = [0.3, 1.0, 4.0]
    c = cumulative_response_integrals(0.02, 8.0, 2.5, b)
    for k, bk in enumerate(b):
        ref = mp_reference(0.02, 8.0, 2.5, beta_max=bk)
        assert c[k, 3] == pytest.approx(ref[3], rel=RTOL)
    full = cumulative_response_integrals(0.02, 8.0, 2.5, np.concatenate([b, [np.inf]]))
    assert np.all(np.diff(full, axis=0) >= 0)
    np.testing.assert_allclose(full[-1], response_integrals(0.02, 8.0, 2.5), rtol=1e-12)


def test_heavily_damped_memory_bounded():
    n = 100_000
    tracemalloc.start()
    try:
        out = response_integrals(np.full(n, 0.03), 20.0, 3.0, 10.0)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    # the result is 3.2 MB; one chunk of the heavily damped scheme adds about 5 MB
    # (8.4 MB measured): bounded by the chunk, not by the 10⁵ points
    assert 3.2e6 <= peak < 15e6, f"peak {peak / 1e6:.0f} MB"
    np.testing.assert_allclose(out[-1], response_integrals(0.03, 20.0, 3.0, 10.0), rtol=1e-14)


# (i) the spectrum keyword ----------------------------------------------------------------
def test_default_spectrum_is_von_karman_exactly():
    pts, _ = load_integral_references()
    a, s, z, b = pts[:50].T
    assert np.array_equal(
        response_integrals(a, s, z, b), response_integrals(a, s, z, b, spectrum="von-karman")
    )
    beta = [0.5, 1.0, np.inf]
    assert np.array_equal(
        cumulative_response_integrals(0.03, 20.0, 0.3, beta),
        cumulative_response_integrals(0.03, 20.0, 0.3, beta, spectrum="von-karman"),
    )


@pytest.mark.parametrize("bad", ["Dryden", "karman", "", None, 3])
def test_unknown_spectrum_names_the_valid_ones(bad):
    with pytest.raises(ValueError, match="'von-karman', 'dryden'"):
        response_integrals(0.03, 20.0, 0.3, 10.0, spectrum=bad)
    with pytest.raises(ValueError, match="'von-karman', 'dryden'"):
        cumulative_response_integrals(0.03, 20.0, 0.3, [1.0], spectrum=bad)


def test_dryden_differs_from_von_karman():
    """Same shapes, a different spectrum: the values must differ (the keyword is used)."""
    vk = response_integrals([0.01, 0.1], 21.2, 0.292, 10.0)
    dr = response_integrals([0.01, 0.1], 21.2, 0.292, 10.0, spectrum="dryden")
    assert dr.shape == vk.shape == (2, 4)
    assert np.all(np.abs(dr / vk - 1) > 1e-3)


@pytest.mark.parametrize(
    "point",
    [
        (0.029, 21.2, 0.292, 10.0),
        (0.0163, 12.0, 0.0979, None),
        (0.029, 21.2, 1.0, 10.0),
        (0.01, 5.0, 3.0, None),
        (0.0, 0.3, 0.5, 20.0),
    ],
)
def test_dryden_independent_mpmath(point):
    ref = mp_reference(*point, spectrum="dryden")
    np.testing.assert_allclose(response_integrals(*point, spectrum="dryden"), ref, rtol=RTOL)


@pytest.mark.parametrize("spectrum", SPECTRA)
@pytest.mark.parametrize(
    "point", [(0.0, 1e-5, 0.3, 10.0), (0.001, 1e-4, 4.0, None), (0.0, 0.02, 0.08, 1e9)]
)
def test_tiny_sk0_knee_far_out(spectrum, point):
    """sk0 << 1 (far outside the charts) puts the knee at beta ~ 1e5: the asymptotic tail
    must start well beyond it (it started at beta = 1e6 regardless: R_4 was 1e-6 off); at
    sk0 = 0.02 the knee (beta ~ 40) lies inside segment 6, which needs shorter panels."""
    ref = mp_reference(*point, spectrum=spectrum)
    np.testing.assert_allclose(response_integrals(*point, spectrum=spectrum), ref, rtol=RTOL)


def test_composite_gauss_legendre_rule_integrates_polynomials_exactly():
    """integrals._rule(npan, n) on [0, 1]: npan panels of n Gauss-Legendre nodes integrate
    every polynomial of degree < 2n exactly on each panel (here x^k, k < 2n: 1/(k+1)).
    A size no segment uses, so the rule is built here, not read from the cache that the
    other tests have filled; and taken out of the cache first, since a mutation run forks
    each mutant from a process that has run this very test."""
    integrals._RULE_CACHE.pop((3, 7), None)
    u, w = integrals._rule(3, 7)
    assert u.shape == w.shape == (21,) and np.all(np.diff(u) > 0) and 0 < u[0] < u[-1] < 1
    for k in range(14):
        assert np.sum(w * u**k) == pytest.approx(1 / (k + 1), rel=1e-14)
    # each panel holds its 7 nodes: x^k on [1/3, 2/3] from the middle panel's nodes alone
    mid = slice(7, 14)
    assert np.all((u[mid] > 1 / 3) & (u[mid] < 2 / 3))
    assert np.sum(w[mid] * u[mid] ** 5) == pytest.approx(
        ((2 / 3) ** 6 - (1 / 3) ** 6) / 6, rel=1e-14
    )
    assert integrals._rule(3, 7)[0] is u  # cached
