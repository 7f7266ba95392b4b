"""The quadrature design of gustreport.core.integrals (its module docstring): where the
segments lie, how many panels and nodes they get, how the points are chunked, and the
accuracy at parameters that stress one segment at a time.

The expectations are the docstring's design tables worked by hand, the roots of the
denominator of Eq. (19) by numpy.roots, scipy's adaptive quadrature written here, and
30-digit mpmath quadratures (test_integrals.mp_reference) stored below so that `make
mutation` checks them in milliseconds (recomputed by test_segment_references_mpmath).
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from scipy import integrate

from gustreport.core import integrals
from gustreport.core.constants import VON_KARMAN_A
from gustreport.core.integrals import cumulative_response_integrals, response_integrals

from .reference_data import load_integral_references
from .test_integrals import RTOL, _scipy_integrals, mp_reference

# --- stored 30-digit references at points that stress one segment ----------------------
# (ak0, sk0, zeta, beta_max), spectrum -> R0, R2, R4, R6 by mp_reference (30 digits).
SEGMENT_REFERENCES = {
    # the knee far out (sk0 = 1e-5: beta ~ 7e4): the asymptotic tail starts at 1e4 knees
    ((0.0, 1e-5, 0.3, 10.0), "von-karman"): (
        8.3333333345784e-06, 8.333333334130156e-06, 0.9999943393566941, 0.0011131101010282173,
    ),
    ((0.0, 1e-5, 0.3, 10.0), "dryden"): (
        8.333333334166658e-06, 8.333333333866651e-06, 1.0000053333333334, 0.0011131100977942862,
    ),
    # a knee above beta = 2.5 (sk0 = 0.02: beta ~ 37) inside segment 6: panels of 2 in log beta
    ((0.0, 0.02, 0.9, 1.0), "von-karman"): (
        0.005558585169442415, 0.005548484766483376, 0.9875502997434789, 0.00036398234941072567,
    ),
    ((0.0, 0.02, 0.9, 1.0), "dryden"): (
        0.005557623595509988, 0.005550771506345241, 0.9875594197366219, 0.0003639293790624135,
    ),
    ((0.001, 0.02, 0.3, None), "von-karman"): (
        0.016662219515809977, 0.016631018301835773, 0.8049620875056993, 61573.173669529206,
    ),
    # zeta = 1e-4 (below the charts' 0.005): segments 3 and 5 span more than one panel
    ((0.03, 0.3, 1e-4, 1.0), "von-karman"): (
        791.3127733431809, 791.2956446507798, 791.9829331403095, 394.63656273316394,
    ),
    ((0.03, 21.2, 1e-4, None), "von-karman"): (
        519.1979537368786, 518.2648269665364, 518.3074988290723, 524.8742332914968,
    ),
}  # fmt: skip


@pytest.mark.parametrize("key", sorted(SEGMENT_REFERENCES, key=str))
def test_segments_reach_the_stored_references(key):
    """Each point needs one feature of the design (comments above) to reach RTOL = 1e-11,
    the tolerance of the stored references (measured here: 2e-16 to 4.3e-13). Moving the
    tail start back to 1e6 costs 1e-6 at sk0 = 1e-5; the knee's panels given to segment 7
    instead of 6, 3e-9 at sk0 = 0.02; one panel for segments 3 or 5 at zeta = 1e-4, 1e-11
    to 4e-11."""
    point, spectrum = key
    got = response_integrals(*point, spectrum=spectrum)
    np.testing.assert_allclose(got, SEGMENT_REFERENCES[key], rtol=RTOL, atol=0)


@pytest.mark.parametrize("key", sorted(SEGMENT_REFERENCES, key=str))
def test_segment_references_mpmath(key):
    """The stored values are mp_reference's (slow: seconds per point)."""
    point, spectrum = key
    ref = mp_reference(*point, spectrum=spectrum)
    np.testing.assert_allclose(ref, SEGMENT_REFERENCES[key], rtol=1e-15, atol=0)


def test_heavily_damped_rows_one_call_per_row_at_the_stated_accuracy():
    """The stored references with zeta >= 0.95 (the heavily damped scheme), one call per
    row as a user makes it (a call of many points takes the panels of its largest span,
    which hides a short segment), at 1e-12: the accuracy response_integrals states
    ("about 1e-12"); measured 1.9e-13 (8e-14 in one call). The knee's kappa doubled in the
    segment ends costs 3e-12; the feature segment ending at 2 / max(kappa, p2) instead of
    2 max(kappa, p2), 1e-9."""
    pts, ref = load_integral_references()
    sel = pts[:, 2] >= 0.95
    assert sel.sum() >= 300
    worst = 0.0
    for p, r in zip(pts[sel], ref[sel], strict=True):
        worst = max(worst, float(np.max(np.abs(response_integrals(*p) / r - 1.0))))
    assert worst < 1e-12, f"worst {worst:.2e}"


# --- the segment ends of the docstring's tables -----------------------------------------
def _ends(segs):
    return [(float(lo[0]), float(hi[0])) for _, lo, hi, *_ in segs]


def _check_cover(ends, top):
    """Contiguous, nondecreasing, from 0 to top."""
    assert ends[0][0] == 0.0
    for (lo, hi), (lo2, _) in itertools.pairwise(ends):
        assert lo <= hi and hi == lo2
    assert ends[-1][1] == pytest.approx(top, rel=1e-15)


@pytest.mark.parametrize(
    ("ak0", "sk0", "zeta"),
    [(0.029, 21.2, 0.292), (0.4, 3.0, 0.05), (0.001, 5000.0, 0.7), (5.0, 21.2, 0.3)],
)
def test_resonant_segment_ends_are_the_docstring_table(ak0, sk0, zeta):
    """Resonant scheme (zeta < 0.95), module docstring: kappa = 1/(1.339 sk0),
    beta_r = sqrt(1 - zeta^2), w = min(zeta, beta_r/2), b0 = min(kappa, beta_r/4); segments
    [0, b0], [b0, beta_r/2], [beta_r/2, beta_r - w], [beta_r - w, beta_r + w],
    [beta_r + w, 2], [2, 2/ak0], [2/ak0, 60/ak0], the ends clipped to [2, T] above beta = 2
    (T = 1e6 here); no asymptotic tail since 60/ak0 < T."""
    a, c, z = np.array([ak0]), np.array([VON_KARMAN_A * sk0]), np.array([zeta])
    br = np.sqrt(1 - z * z)
    segs, b7, has_tail = integrals._segments(a, c, br, z)
    kappa, r = 1 / (VON_KARMAN_A * sk0), math.sqrt(1 - zeta * zeta)
    w, b0 = min(zeta, r / 2), min(kappa, r / 4)
    b6 = min(max(2 / ak0, 2.0), 1e6)
    b7_hand = min(max(60 / ak0, b6), 1e6)
    hand = [
        (0, b0),
        (b0, r / 2),
        (r / 2, r - w),
        (r - w, r + w),
        (r + w, 2),
        (2, b6),
        (b6, b7_hand),
    ]
    np.testing.assert_allclose(_ends(segs), hand, rtol=1e-14)
    _check_cover(_ends(segs), b7_hand)
    assert float(b7[0]) == pytest.approx(b7_hand, rel=1e-15)
    assert not has_tail[0]


def test_resonant_segments_without_attenuation_reach_the_tail_start():
    """ak0 = 0: 2/ak0 = 60/ak0 = inf, so segment 6 runs from 2 to the tail start T = 1e6
    (sk0 >= 0.0075), segment 7 is empty and the asymptotic tail (segment 8) follows."""
    a, c, z = np.array([0.0]), np.array([VON_KARMAN_A * 21.2]), np.array([0.292])
    segs, b7, has_tail = integrals._segments(a, c, np.sqrt(1 - z * z), z)
    ends = _ends(segs)
    assert ends[5] == (2.0, 1e6) and ends[6] == (1e6, 1e6)
    assert float(b7[0]) == 1e6 and has_tail[0]


@pytest.mark.parametrize(
    ("ak0", "sk0", "zeta"),
    [(0.029, 21.2, 2.0), (0.001, 5000.0, 10.0), (0.2, 1.0, 0.97), (0.03, 0.3, 1.5),
     (50.0, 2.0, 4.0)],
)  # fmt: skip
def test_heavily_damped_segment_ends_are_the_docstring_table(ak0, sk0, zeta):
    """Heavily damped scheme (zeta >= 0.95), module docstring: D1 [0, d0],
    d0 = min(kappa, p1, 1/ak0); D2 [d0, d1], d1 = 2 max(kappa, p2); D3 [d1, 2/ak0];
    D4 [2/ak0, 60/ak0]; all ends clipped to 60/ak0 (ak0 = 50: every end beyond 60/ak0 = 1.2
    is 1.2). p1, p2 = zeta -+ sqrt(zeta^2 - 1) for zeta >= 1, 1 and 1 below."""
    a, c, z = np.array([ak0]), np.array([VON_KARMAN_A * sk0]), np.array([zeta])
    segs, b7, has_tail = integrals._segments_damped(a, c, z)
    kappa = 1 / (VON_KARMAN_A * sk0)
    q = math.sqrt(zeta * zeta - 1) if zeta >= 1 else 0.0
    p1, p2 = (zeta - q, zeta + q) if zeta >= 1 else (1.0, 1.0)
    top = 60 / ak0
    d0 = min(kappa, p1, 1 / ak0, top)
    d1 = min(max(2 * max(kappa, p2), d0), top)
    b6 = min(max(2 / ak0, d1), top)
    hand = [(0, d0), (d0, d1), (d1, b6), (b6, top)]
    np.testing.assert_allclose(_ends(segs), hand, rtol=1e-13)
    _check_cover(_ends(segs), top)
    assert float(b7[0]) == pytest.approx(top, rel=1e-15) and not has_tail[0]


@pytest.mark.parametrize("zeta", [0.95, 0.99, 1.0, 1.0 + 1e-9, 1.25, 2.0, 10.0])
def test_overdamped_poles_are_the_moduli_of_the_denominator_roots(zeta):
    """(1 - b^2)^2 + 4 zeta^2 b^2 = b^4 + (4 zeta^2 - 2) b^2 + 1 (Eq. 19): its four roots
    by numpy.roots have the moduli p1 <= p2 (p1 p2 = 1; 1 and 1 for zeta < 1, on the unit
    circle), which integrals._overdamped_poles gives. At zeta = 1 + 1e-9 the double root
    at i splits by 4.5e-5: numpy's roots of a nearly double root are good to ~1e-8."""
    roots = np.roots([1.0, 0.0, 4 * zeta * zeta - 2, 0.0, 1.0])
    mod = np.sort(np.abs(roots))
    p_lo, p_hi = integrals._overdamped_poles(np.array([zeta]))
    tol = 1e-7 if abs(zeta - 1) < 1e-6 else 1e-12
    np.testing.assert_allclose([p_lo[0], p_hi[0]], [mod[0], mod[-1]], rtol=tol)
    np.testing.assert_allclose(mod[:2], mod[0], rtol=tol)  # the roots come in pairs
    assert p_lo[0] * p_hi[0] == pytest.approx(1.0, rel=1e-15)


# --- panels and nodes -------------------------------------------------------------------
def _count_nodes(monkeypatch, call):
    """Integrand evaluations per point of one call: every segment's nodes pass through
    integrals._moments (both schemes) as the columns of f."""
    seen = []
    moments = integrals._moments

    def counting(out, f, b2):
        seen.append(f.shape[1])
        return moments(out, f, b2)

    monkeypatch.setattr(integrals, "_moments", counting)
    call()
    return sum(seen)


@pytest.mark.parametrize(
    "point", [(0.029, 21.2, 0.292), (0.4, 21.2, 0.292), (0.004, 100.0, 0.005), (5.0, 21.2, 0.3)]
)
def test_resonant_scheme_evaluations_per_point(monkeypatch, point):
    """Module docstring: "138 integrand evaluations per point" (10 + 26 + 20 + 16 + 20 + 24
    + 22, one panel per segment) inside the charts' box, where every span is below its
    panel length (the knee segment log(beta_r/(2 kappa)) <= 4.2 < 8.2 here, segment 3
    log(0.5/zeta) <= 4.6 < 5.6, segment 5 log(1/zeta) <= 5.3 < 6.3, segment 6
    log(1/ak0) <= 5.5 < 7, segment 7 log 30 < 3.5, the tan core 2 atan(w/zeta) <= pi/2 <
    1.6). Below beta = 2 a panel spans a decay ak0 * length of at most 8: ak0 = 0.4 and
    even 5 (outside the box) need no more, each segment there being shorter than 8/5."""
    n = _count_nodes(monkeypatch, lambda: response_integrals(*point))
    assert n == 138


@pytest.mark.parametrize(
    ("point", "d2_panels"),
    [((0.029, 21.2, 2.0), 2), ((0.029, 21.2, 0.95), 2), ((0.029, 21.2, 1.0), 2),
     ((0.03, 2.0, 1.2), 1)],
)  # fmt: skip
def test_heavily_damped_scheme_evaluations_per_point(monkeypatch, point, d2_panels):
    """Heavily damped scheme from zeta = 0.95 on (docstring): D1 14 nodes, D2 panels of 3 in
    log beta with 18 nodes each, D3 24 and D4 22 (one panel each at these points: D3 spans
    log(2/ak0 / d1) < 3.6 < 7, D4 log 30 < 3.5). (0.029, 21.2, 2.0): D2 from kappa = 0.0352
    to 2 p2 = 7.46, log 212 = 5.4: 2 panels, 96 evaluations; zeta = 0.95 and 1: D2 to 2,
    log 56.8 = 4.0: 2 panels, 96 (the resonant scheme would take 138); (0.03, 2.0, 1.2):
    kappa = 0.373 to 2 p2 = 3.73, log 10 = 2.3: one panel, 78. The cumulative integral to
    infinity evaluates the same nodes once."""
    a, s, z = point
    kappa = 1 / (VON_KARMAN_A * s)
    q = math.sqrt(z * z - 1) if z >= 1 else 0.0
    p1, p2 = (z - q, z + q) if z >= 1 else (1.0, 1.0)
    d0, d1 = min(kappa, p1, 1 / a), 2 * max(kappa, p2)
    assert math.ceil(math.log(d1 / d0) / 3.0) == d2_panels
    expected = 14 + 18 * d2_panels + 24 + 22
    assert _count_nodes(monkeypatch, lambda: response_integrals(a, s, z)) == expected
    got = _count_nodes(monkeypatch, lambda: cumulative_response_integrals(a, s, z, [np.inf]))
    assert got == expected


# --- chunks --------------------------------------------------------------------------------
def test_points_are_integrated_in_chunks_of_at_most_1250(monkeypatch):
    """Memory (README, Performance; the chunk bound of integrals): 500,000 node values per
    chunk at 400 per point, 1250 points. 2600 points: each quadrature call gets at most
    1250 of them and every point is integrated exactly once (the quadrature is replaced
    here by a stub that records the points it gets)."""
    got = []

    def stub(a, s, z, b, spec):
        got.append(a.copy())
        return np.ones((a.size, 4))

    monkeypatch.setattr(integrals, "_quadrature", stub)
    a = np.linspace(0.01, 0.4, 2600)
    out = response_integrals(a, 21.2, 0.292, 10.0)
    assert out.shape == (2600, 4)
    assert max(x.size for x in got) <= 1250
    np.testing.assert_array_equal(np.sort(np.concatenate(got)), a)


# --- beta_max inside the resonance core ------------------------------------------------------
@pytest.mark.parametrize(("zeta", "beta_max"), [(0.45, 0.5), (0.0979, 1.0), (0.3, 1.05)])
def test_beta_max_inside_the_tan_core_against_adaptive_quadrature(zeta, beta_max):
    """beta_max inside segment 4 ([beta_r - w, beta_r + w], beta_r = sqrt(1 - zeta^2)): R_6
    to beta_max, and the cumulative R_0 to beta_max, against scipy.integrate.quad of Eq. (19)
    (to 1e-13, with the peak and the knee given as break points). sk0 = 12, ak0 = 0.0163
    (the paper's lateral sample); measured agreement 1e-15."""
    a, s = 0.0163, 12.0
    c = VON_KARMAN_A * s
    br = math.sqrt(1 - zeta * zeta)
    assert br - min(zeta, br / 2) < beta_max < br + min(zeta, br / 2)

    def f(b, j):
        x2 = (c * b) ** 2
        shape = (1 + 8 / 3 * x2) / (1 + x2) ** (11 / 6)
        den = (1 - b * b) ** 2 + 4 * zeta**2 * b * b
        return s / math.pi * b**j * math.exp(-a * b) * shape / den

    pts = sorted(p for p in (1 / c, br - zeta, br) if 0 < p < beta_max)

    def quad(j):
        return integrate.quad(
            f, 0, beta_max, args=(j,), points=pts, epsabs=0, epsrel=1e-13, limit=400
        )[0]

    r6 = response_integrals(a, s, zeta, beta_max)[3]
    assert r6 == pytest.approx(quad(6), rel=1e-12)
    cum = cumulative_response_integrals(a, s, zeta, [beta_max])[0]
    np.testing.assert_allclose(cum, [quad(j) for j in (0, 2, 4, 6)], rtol=1e-12, atol=0)


# --- the ak0 limit ---------------------------------------------------------------------------
@pytest.mark.parametrize("spectrum", ["von-karman", "dryden"])
def test_largest_ak0_is_accepted(spectrum):
    """ak0 = AK0_MAX = 100 is inside the domain ("0 <= ak0 <= 100"); the values agree with
    scipy's adaptive quadrature (heavily damped scheme, zeta = 2) to 1e-10, as the other
    large-ak0 points of test_integrals.py (measured 1e-13 here)."""
    point = (integrals.AK0_MAX, 2.0, 2.0, 10.0)
    got = response_integrals(*point, spectrum=spectrum)
    np.testing.assert_allclose(got, _scipy_integrals(*point, spectrum), rtol=1e-10, atol=0)
    with pytest.raises(ValueError, match="ak0"):
        response_integrals(np.nextafter(integrals.AK0_MAX, np.inf), 2.0, 2.0, 10.0)
