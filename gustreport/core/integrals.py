r"""Response integrals :math:`R_j` of Eq. (19), computed exactly and fast.

.. math::

    R_j(ak_0, sk_0, \zeta) = \frac{sk_0}{\pi}\int_0^\infty
        \frac{\beta^j e^{-ak_0\beta}\,[1 + \tfrac83 (1.339\,sk_0\beta)^2]}
             {[(1-\beta^2)^2 + 4\zeta^2\beta^2]\,[1 + (1.339\,sk_0\beta)^2]^{11/6}}\,d\beta,
    \qquad j = 0, 2, 4, 6.

All quantities are nondimensional [-]. ``R_0``, ``R_2`` and ``R_4`` are always integrated to
infinity; ``R_6`` to ``beta_max`` (a truncation, METHOD.md) or to infinity. Any damped mode
is accepted, 1e-6 <= zeta <= 10 (the paper's charts stop at 0.5). With
``spectrum="dryden"`` the von Karman factor (Eq. 4) is replaced by the Dryden one,
:math:`[1 + 3(sk_0\beta)^2] / [1 + (sk_0\beta)^2]^2`, with the same attenuation (Eq. 17)
and the same R_6 convention.

The domain: ak0 = 0 or 1e-30 <= ak0 <= 100, 1e-6 <= sk0 <= 1e6, 1e-6 <= zeta <= 10,
0 < beta_max <= 1e100 or infinite (the constants ``AK0_MIN``, ``AK0_MAX``, ``SK0_MIN``,
``SK0_MAX``, ``ZETA_MIN``, ``constants.ZETA_MAX`` and ``BETA_FINITE_MAX``, each with why
and its accuracy there). Every input inside gives finite integrals; any other is refused
with :class:`IntegralDomainError`, naming the parameter, its value and its range.

Quadrature design
-----------------
The integrand is analytic on the real axis; its features are its complex singularities:

* the knee: von Karman branch points at :math:`\beta = \pm i\kappa`,
  :math:`\kappa = 1/(1.339\,sk_0)`; Dryden double poles at :math:`\pm i\kappa`,
  :math:`\kappa = 1/sk_0`;
* the resonance, the zeros of :math:`(1-\beta^2)^2 + 4\zeta^2\beta^2`: for
  :math:`\zeta < 1` poles at :math:`\beta = \pm\beta_r \pm i\zeta`,
  :math:`\beta_r = \sqrt{1-\zeta^2}` (exactly, the denominator is
  :math:`[(\beta-\beta_r)^2+\zeta^2]\,[(\beta+\beta_r)^2+\zeta^2]`), on the unit circle at the
  angle :math:`\theta = \arcsin\zeta` from the real axis; for :math:`\zeta \ge 1` poles on
  the imaginary axis, :math:`(\beta^2 + p_1^2)(\beta^2 + p_2^2)`,
  :math:`p_{1,2} = \zeta \mp \sqrt{\zeta^2-1}`, :math:`p_1 p_2 = 1` (a double pole at
  :math:`\pm i` for :math:`\zeta = 1`);
* the exponential cut-off of scale :math:`1/ak_0` and the algebraic tail
  :math:`\beta^{j-4-\nu}` at infinity (:math:`\nu` = 5/3 von Karman, 2 Dryden).

The axis is split into segments, each integrated by Gauss-Legendre on a variable in which
the integrand is smooth (its nearest singularity is at a distance comparable to the segment
in that variable, so one high-order panel converges geometrically; GL nodes cluster at the
segment ends, where the singularities sit). Two schemes share this machinery.

*Resonant scheme*, :math:`\zeta < 0.95`: a peak of width ~zeta at :math:`\beta_r`, mapped
out:

====  =====================================  ==========================================  =====
seg   range in beta                          variable                                    nodes
====  =====================================  ==========================================  =====
1     [0, b0],  b0 = min(kappa, beta_r/4)     beta                                        10
2     [b0, beta_r/2]                         log beta (the knee, at any sk0)             26
3     [beta_r/2, beta_r - w], w=min(z,br/2)  log(beta_r - beta) (graded to the peak)     20
4     [beta_r - w, beta_r + w]               t, beta = beta_r + zeta tan t (flat peak)   16
5     [beta_r + w, 2]                        log(beta - beta_r)                          20
6     [2, 2/ak0]                             log beta                                    24
7     [2/ak0, 60/ak0]                        log beta (exponential region)               22
8     [T, inf) if 60/ak0 > T (T below)       closed form: two-term asymptotic            --
                                             integrand with incomplete gamma functions
====  =====================================  ==========================================  =====

That is 138 integrand evaluations per point for all four R_j (about 5 us per point). The
segment spans (in their variables) are bounded over the accuracy box; outside it (smaller
``zeta`` or ``ak0``, larger ``sk0`` or ``ak0``) a segment is cut into more panels, chosen
per chunk of points from the largest span; a knee above beta = 2.5 (sk0 < 0.3 von Karman,
< 0.4 Dryden), which falls inside segment 6, gives that segment panels of 2 in log beta.
The Lorentzian factor :math:`(\beta-\beta_r)^2+\zeta^2` is formed from the mapped variable
(no cancellation near the peak); in segment 4 it cancels exactly against the Jacobian.

*Heavily damped scheme*, :math:`0.95 \le \zeta \le 10`: there is no sharp peak to map
(:math:`\beta_r \to 0` at critical damping, and the poles then move apart along the
imaginary axis). Every singularity lies at an angle of at least :math:`\arcsin 0.95 = 1.25`
from the real axis, and in :math:`s = \log\beta` a singularity :math:`r e^{i\phi}` sits at
:math:`\log r + i\phi`: at a distance >= 1.25 from the real line whatever its modulus. So
uniform panels in log beta resolve the knee and all four poles at once, on both sides of
critical damping alike (with :math:`p_1 = p_2 = 1` for :math:`\zeta < 1`, the moduli of the
poles, the segment ends are continuous through :math:`\zeta = 1`):

====  =====================================  ==========================================  =====
seg   range in beta                          variable                                    nodes
====  =====================================  ==========================================  =====
D1    [0, d0], d0 = min(kappa, p1, 1/ak0)     beta (integrand nearly constant)            14
D2    [d0, d1], d1 = 2 max(kappa, p2)         log beta (knee and poles), panels of 3      18
D3    [d1, 2/ak0]                            log beta, as segment 6                      24
D4    [2/ak0, 60/ak0]                        log beta, as segment 7                      22
D5    [T, inf) if 60/ak0 > T                 as segment 8                                --
====  =====================================  ==========================================  =====

(all ends clipped to 60/ak0). D2 spans at most log(40/1.5e-4) = 12.5 over the box, five
panels: at most 150 evaluations per point (about 5 us). The denominator is formed directly as
:math:`(1-\beta^2)^2 + 4\zeta^2\beta^2` (both terms positive, :math:`4\zeta^2\beta^2 \ge
3.6` near :math:`\beta = 1`: no cancellation), so nothing changes at :math:`\zeta = 1`. The
panel rules were tuned against the references and against a converged version of the same
scheme (all rules refined to 30 nodes, itself within 4e-15 of the references) on 4000
random points of the box and 4000 beyond it (ak0 from 1e-6 to 100 and 0, sk0 from 0.01 to
1e5): worst 8e-15 and 2.4e-14 (von Karman), 6e-15 and 8e-15 (Dryden). Cheaper rules cost
accuracy: D1 with 10 nodes 1e-11 on the references, D2 with 16 nodes 6e-12.

Both schemes: ``beta_max`` cuts the one segment that contains it; the remainder of that
segment (needed by ``R_0, R_2, R_4`` only) is integrated separately with the same rule.
Contributions beyond 60/ak0 are dropped (e^-60 ~ 1e-26). Beyond T = max(1e6, 1e4 kappa)
(1e6 unless sk0 < 0.0075) the integrand is
:math:`\beta^j e^{-a\beta} f_0 (c\beta)^{-\nu}[1 + (f_1/f_0)(c\beta)^{-2}]\,
\beta^{-4}[1 + (2-4\zeta^2)\beta^{-2}]` to O((c beta)^-4, zeta^4 beta^-4) relative (below
1e-16 there), with :math:`c = 1/\kappa`, :math:`f_0, f_1` = 8/3, -35/9 (von Karman) or
3, -5 (Dryden).

Dryden spectrum: :func:`response_integrals` uses the closed form of
:mod:`gustreport.core.dryden` (partial fractions; elementary for ak0 = 0, the exponential
integral :math:`E_1` of complex argument for ak0 > 0, truncated R_6 included) wherever its
condition number is at most ``dryden.COND_MAX`` = 100, and the quadrature above (with the
Dryden factor) elsewhere: at and near coincident poles (zeta = 1; a resonance pole on the
Dryden pole) and where a large ak0 makes the partial fractions cancel. The closed form is
2 to 3 times faster than the quadrature and, where used, more accurate (3e-14 against
5e-13 on the references). :func:`cumulative_response_integrals` uses the quadrature for
both spectra.

Measured accuracy
-----------------
Worst relative error over R_0..R_6 against 30-digit mpmath references
(``tests/data/integral_references.csv`` and ``dryden_references.csv``, checked by
``tests/test_integrals.py`` and ``tests/core/test_dryden.py``) over 0.001 <= ak0 <= 1,
0.3 <= sk0 <= 5000, truncated (beta_max = 10 and log-uniform in [2, 1000]) and untruncated:

=========================================  =======  ========  =======  ========  ==========
points                                     vK rows  vK worst  Dr rows  Dr worst  Dr quadr.
=========================================  =======  ========  =======  ========  ==========
random 0.002 <= zeta <= 0.95                   300   5.6e-13      150   1.1e-15     5.1e-13
zeta = 0.7                                      44   2.2e-13       32   7.3e-15     4.3e-13
0.95 <= zeta < 1                                72   3.3e-15       24   5.0e-15     6.7e-16
zeta = 1                                        44   3.3e-15       32   1.3e-15     1.3e-15
1 < zeta <= 1.03                                60   3.6e-15       24   1.1e-14     2.0e-15
zeta = 1.5, 3                                   88   3.3e-15       64   1.4e-14     3.7e-15
zeta = 10                                       44   8.0e-14       32   2.9e-14     2.9e-14
coincident and nearly coincident poles          --        --       38   6.7e-16     6.7e-16
ak0 = 0 (R_6 truncated)                         --        --       38   5.8e-15     4.1e-13
=========================================  =======  ========  =======  ========  ==========

(vK: von Karman; Dr worst: Dryden by the default path, closed form where well conditioned;
Dr quadr.: Dryden by the quadrature alone, the fallback path.)

On 4000 random points of the box (checked against the same schemes refined to 30 nodes
per panel) the resonant scheme reaches 9.5e-13 (von Karman) and 1.4e-12 (Dryden
quadrature), in R_0 near zeta = 0.45, where segment 3 vanishes (w = beta_r/2).
Outside the box (4000 random points per scheme, ak0 from 1e-6 to 100 and 0, sk0 from 0.01
to 1e5, zeta from 1e-4) the worst error found is 1.4e-11 (resonant scheme, R_6 at ak0 near
100) and 2.4e-14 (heavily damped); single points with ak0 > 80 and zeta < 1e-3 reach 2e-10
in R_6 (resonant scheme, the panels below beta = 2 that follow the steep cut-off).
Single points checked later against scipy's adaptive quadrature (issue 17, not yet
against mpmath) differ more in R_6 far outside the box: up to 1.5e-10 in the resonant
scheme at ak0 from 30 to 90 with zeta = 0.3, and 6.6e-11 in the heavily damped one at
ak0 = 90, sk0 = 1e5, zeta = 1.5, beta_max = 1; a single point also takes the panel counts
of its own span, so it can be less accurate than the same point in a batch.

At the limits of the domain (tests/core/test_integrals_domain.py; the references are
mpmath.quad at 30 digits with the peak, the knee and 1/ak0 as break points), over both
spectra, zeta from 1e-6 to 10 and ak0 from 0 to 0.03: sk0 = 1e-6, 9.3e-15; sk0 = 1e6,
1.6e-13; zeta = 1e-6, 3.3e-15; ak0 = 1e-30, 1.6e-13; beta_max = 1e100 with ak0 = 0,
1.8e-14. The worst at ak0 = 100 is independent of those limits: 7.2e-10 in the untruncated
R_6 at zeta = 0.3 and any sk0 <= 1 (both spectra; 1.6e-11 at zeta = 1e-6, 6e-12 at sk0 =
1e6).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import special

from gustreport.core.constants import SPECTRA, VON_KARMAN_A, ZETA_MAX
from gustreport.core.dryden import COND_MAX, closed_form_integrals

__all__ = [
    "SPECTRA",
    "IntegralDomainError",
    "cumulative_response_integrals",
    "response_integrals",
]


_ZETA_DAMPED = 0.95  # zeta >= this: the heavily damped scheme (no sharp peak to map)
_X_LO = 2.0  # ak0*beta where the exponential region starts
_X_HI = 60.0  # ak0*beta where the integrals are cut (e^-60 ~ 1e-26)
_BETA_CAP = 1.0e6  # beyond this, the closed-form asymptotic tail (segment 8) ...
_CAP_KNEES = 1.0e4  # ... or beyond this many knees 1/c, whichever is further (tiny sk0)
_B5 = 2.0  # end of the resonance segments
_X_PANEL = 8.0  # largest decay ak0*(length) of one panel below beta = 2
_K_CORE = 1.0  # half-width of the tan-mapped core, in units of zeta

# per segment 1..7: (maximum panel length in the segment's variable, nodes per panel);
# the number of panels is ceil(largest span in the chunk / length), at least 1.
_SEG_RULES = [
    (np.inf, 10),  # 1: [0, b0], beta
    (8.2, 26),  # 2: log beta through the knee (span <= 8.1 for sk0 <= 5000)
    (5.6, 20),  # 3: log(beta_r - beta) (span <= 5.5 for zeta >= 0.002)
    (1.6, 16),  # 4: tan core (span <= pi/2)
    (6.3, 20),  # 5: log(beta - beta_r) (span <= 6.2 for zeta >= 0.002)
    (7.0, 24),  # 6: log beta (span <= 6.9 for ak0 >= 0.001)
    (3.5, 22),  # 7: log beta, exponential region (span log 30 = 3.4)
]

# heavily damped scheme (zeta >= _ZETA_DAMPED), segments D1..D4: same meaning
_D_FEATURE_SPAN = 2.0  # the feature segment ends at this factor beyond the highest feature
_D_RULES = [
    (np.inf, 14),  # D1: [0, d0], beta
    (3.0, 18),  # D2: log beta over the knee and the poles (span <= 12.5 in the box)
    (7.0, 24),  # D3: log beta, as segment 6
    (3.5, 22),  # D4: log beta, exponential region, as segment 7
]

_KNEE_HIGH = 2.5  # a knee 1/c above this lies inside segment 6 ...
_KNEE_PANEL = 2.0  # ... which then gets panels of this length in log beta

_CHUNK_ELEMENTS = 500_000  # points x 400 per chunk: bounds memory, and 1250 points keep the
# node arrays in cache (measured: neutral for the resonant scheme, +15% heavily damped)

_KIND_LIN, _KIND_LOGB, _KIND_LOGDL, _KIND_TAN, _KIND_LOGDR = range(5)


def _vk_shape(weff, beta, a, c):
    """weff * von Karman factor of Eq. (4) * e^(-ak0 beta) (Eq. 17), at nodes beta (P, m)."""
    x2 = (c[:, None] * beta) ** 2
    return (
        weff * (1.0 + (8.0 / 3.0) * x2) * np.exp(-a[:, None] * beta - (11.0 / 6.0) * np.log1p(x2))
    )


def _dryden_shape(weff, beta, a, c):
    """weff * Dryden factor (1 + 3x^2)/(1 + x^2)^2 * e^(-ak0 beta), x = sk0 beta."""
    x2 = (c[:, None] * beta) ** 2
    d = 1.0 + x2
    return weff * (1.0 + 3.0 * x2) * np.exp(-a[:, None] * beta) / (d * d)


@dataclass(frozen=True)
class _Spectrum:
    """What the quadrature needs of a spectrum: its scale factor and its shape function.

    At large x = c beta the shape is f0 x^(-nu) (1 + f1/f0 x^(-2) + O(x^-4)) (the tail).
    """

    c_factor: float  # c = c_factor * sk0; the knee is at beta = i/c
    shape: object  # _vk_shape or _dryden_shape
    nu: float
    f0: float
    f1: float


_SPECTRA = {
    # (1 + 8/3 x^2)(1 + x^2)^(-11/6) = 8/3 x^(-5/3) (1 - 35/24 x^-2 + ...)
    "von-karman": _Spectrum(VON_KARMAN_A, _vk_shape, 5.0 / 3.0, 8.0 / 3.0, -35.0 / 9.0),
    # (1 + 3x^2)(1 + x^2)^(-2) = 3 x^-2 (1 - 5/3 x^-2 + ...)
    "dryden": _Spectrum(1.0, _dryden_shape, 2.0, 3.0, -5.0),
}


_RULE_CACHE: dict[tuple[int, int], tuple[np.ndarray, np.ndarray]] = {}


def _rule(npan: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Composite Gauss-Legendre nodes and weights on [0, 1]: ``npan`` equal panels of ``n``."""
    key = (npan, n)
    if key not in _RULE_CACHE:
        x, w = np.polynomial.legendre.leggauss(n)
        k = np.arange(npan)[:, None]
        u = ((k + 0.5 * (x[None, :] + 1.0)) / npan).ravel()
        wt = np.broadcast_to(w[None, :] / (2.0 * npan), (npan, n)).ravel()
        _RULE_CACHE[key] = (u, np.ascontiguousarray(wt))
    return _RULE_CACHE[key]


def _span(kind: int, lo, hi, br, zeta):
    """Length of [lo, hi] in the segment's integration variable."""
    if kind == _KIND_LIN:
        return np.zeros_like(lo)
    if kind == _KIND_LOGB:
        return np.log(hi / lo)
    if kind == _KIND_LOGDL:
        return np.log((br - lo) / (br - hi))
    if kind == _KIND_LOGDR:
        return np.log((hi - br) / (lo - br))
    return np.arctan((hi - br) / zeta) - np.arctan((lo - br) / zeta)


def _nodes(kind: int, lo, hi, br, zeta, npan: int, n: int):
    """Nodes ``beta`` and effective weights ``dbeta / [(beta-br)^2 + zeta^2]`` (shape (P, m))."""
    u, w = _rule(npan, n)
    lo = lo[:, None]
    hi = hi[:, None]
    brc = br[:, None]
    zc = zeta[:, None]
    if kind == _KIND_LIN:
        beta = lo + (hi - lo) * u
        weff = (hi - lo) * w / ((beta - brc) ** 2 + zc * zc)
    elif kind == _KIND_LOGB:
        sl = np.log(lo)
        ds = np.log(hi) - sl
        beta = np.exp(sl + ds * u)
        weff = ds * w * beta / ((beta - brc) ** 2 + zc * zc)
    elif kind in (_KIND_LOGDL, _KIND_LOGDR):
        if kind == _KIND_LOGDL:
            d_lo, d_hi = brc - hi, brc - lo
        else:
            d_lo, d_hi = lo - brc, hi - brc
        sl = np.log(d_lo)
        ds = np.log(d_hi) - sl
        d = np.exp(sl + ds * u)
        beta = brc - d if kind == _KIND_LOGDL else brc + d
        weff = ds * w * d / (d * d + zc * zc)
    else:  # tan map: dbeta / [(beta-br)^2 + zeta^2] = dt / zeta exactly
        tl = np.arctan((lo - brc) / zc)
        dt = np.arctan((hi - brc) / zc) - tl
        beta = brc + zc * np.tan(tl + dt * u)
        weff = dt * w / zc
    return beta, weff


def _accumulate(out, beta, weff, a, c, br, zeta, shape=_vk_shape):
    """Add sum over nodes of weff * g(beta) * beta^j, j = 0, 2, 4, 6, into out (P, 4)."""
    f = shape(weff, beta, a, c) / ((beta + br[:, None]) ** 2 + zeta[:, None] ** 2)
    _moments(out, f, beta * beta)


def _moments(out, f, b2):
    """out[:, k] += sum over nodes of f * beta^(2k), k = 0..3 (f is overwritten)."""
    out[:, 0] += f.sum(axis=1)
    f *= b2
    out[:, 1] += f.sum(axis=1)
    f *= b2
    out[:, 2] += f.sum(axis=1)
    f *= b2
    out[:, 3] += f.sum(axis=1)


def _nodes_damped(kind: int, lo, hi, br, zeta, npan: int, n: int):
    """Nodes ``beta`` and plain weights ``dbeta`` (shape (P, m)); kinds LIN and LOGB only."""
    u, w = _rule(npan, n)
    lo = lo[:, None]
    hi = hi[:, None]
    if kind == _KIND_LIN:
        return lo + (hi - lo) * u, (hi - lo) * w
    sl = np.log(lo)
    ds = np.log(hi) - sl
    beta = np.exp(sl + ds * u)
    return beta, ds * w * beta


def _accumulate_damped(out, beta, wt, a, c, br, zeta, shape=_vk_shape):
    """As :func:`_accumulate`, dividing by the whole (1 - beta^2)^2 + 4 zeta^2 beta^2.

    With zeta >= 0.95 both terms are positive and 4 zeta^2 beta^2 >= 3.6 near beta = 1, so
    the denominator is formed directly, with no cancellation, on both sides of zeta = 1.
    """
    b2 = beta * beta
    z2 = zeta[:, None] ** 2
    f = shape(wt, beta, a, c) / ((1.0 - b2) ** 2 + 4.0 * z2 * b2)
    _moments(out, f, b2)


def _upper_gamma(s: float, x: np.ndarray) -> np.ndarray:
    """Upper incomplete gamma function Gamma(s, x) for s in {4/3, 1/3 - k} or integer s <= 1."""
    if s > 0:
        return special.gamma(s) * special.gammaincc(s, x)
    if s == 0:
        return special.exp1(x)
    g = _upper_gamma(s + 1.0, x)
    return (g - x**s * np.exp(-x)) / s


def _tail_power(p: float, a: np.ndarray, x0: np.ndarray, x1: np.ndarray) -> np.ndarray:
    """Integral of beta^p exp(-a beta) from x0 to x1 (x1 may be inf; a >= 0; p != -1)."""
    res = np.zeros_like(x0)
    live = (x1 > x0) & np.isfinite(x0)
    if not np.all(live):
        res[live] = _tail_power(p, a[live], x0[live], x1[live])
        return res
    pos = a > 0
    if np.any(pos):
        ap, y0, y1 = a[pos], a[pos] * x0[pos], a[pos] * x1[pos]
        s = p + 1.0
        g1 = np.where(np.isinf(y1), 0.0, _upper_gamma(s, np.where(np.isinf(y1), 1.0, y1)))
        res[pos] = ap ** (-s) * (_upper_gamma(s, y0) - g1)
    zero = ~pos
    if np.any(zero):
        s = p + 1.0
        x0z, x1z = x0[zero], x1[zero]
        with np.errstate(over="ignore"):
            res[zero] = (np.where(np.isinf(x1z), 0.0, x1z**s) - x0z**s) / s
    return res


def _tail(spec: _Spectrum, j: int, a, c, zeta, x0, x1):
    """Integral over [x0, x1] (beyond the tail start) of the two-term asymptotic integrand.

    beta^j e^(-a beta) f(c beta) / D(beta) with f = f0 x^-nu (1 + f1/f0 x^-2) and
    1/D = beta^-4 (1 + (2 - 4 zeta^2) beta^-2): the neglected terms are O((c beta)^-4)
    and O(zeta^4 beta^-4) relative, below 1e-16 beyond :func:`_tail_start`.
    """
    p = j - 4.0 - spec.nu
    c0 = spec.f0 * c ** (-spec.nu)
    c1 = spec.f1 * c ** (-spec.nu - 2.0) + c0 * (2.0 - 4.0 * zeta * zeta)
    return c0 * _tail_power(p, a, x0, x1) + c1 * _tail_power(p - 2.0, a, x0, x1)


def _segments(a, c, br, zeta):
    """The (kind, lo, hi, hmax, n, exp) segments up to the tail start, resonant scheme.

    ``exp``: the segment lies below beta = 2, where a large ak0 needs extra panels.
    """
    kappa = 1.0 / c
    w = np.minimum(_K_CORE * zeta, 0.5 * br)
    b0 = np.minimum(kappa, 0.25 * br)
    with np.errstate(divide="ignore"):
        x_lo = np.where(a > 0, _X_LO / np.where(a > 0, a, 1.0), np.inf)
        x_hi = np.where(a > 0, _X_HI / np.where(a > 0, a, 1.0), np.inf)
    cap = _tail_start(c)
    b6 = np.clip(x_lo, _B5, cap)
    b7 = np.clip(x_hi, b6, cap)
    two = np.full_like(a, _B5)
    bounds = [
        (_KIND_LIN, np.zeros_like(a), b0),
        (_KIND_LOGB, b0, 0.5 * br),
        (_KIND_LOGDL, 0.5 * br, br - w),
        (_KIND_TAN, br - w, br + w),
        (_KIND_LOGDR, br + w, two),
        (_KIND_LOGB, two, b6),
        (_KIND_LOGB, b6, b7),
    ]
    rules = list(_SEG_RULES)
    if np.max(kappa, initial=0.0) > _KNEE_HIGH:
        # the knee lies inside segment 6 (sk0 < 0.3 von Karman, < 0.4 Dryden): shorter panels
        rules[5] = (_KNEE_PANEL, rules[5][1])
    segs = [
        (k, lo, hi, *rule, i < 5)
        for i, ((k, lo, hi), rule) in enumerate(zip(bounds, rules, strict=True))
    ]
    return segs, b7, x_hi > cap


def _tail_start(c):
    """Where the asymptotic tail takes over: 1e6, or 1e4 knees (c beta = 1e4) if further.

    The two-term expansion neglects O((c beta)^-4) relative: below 1e-16 from there. Only
    sk0 < 0.0075 (far outside the charts) moves it beyond 1e6.
    """
    return np.maximum(_BETA_CAP, _CAP_KNEES / c)


def _overdamped_poles(zeta):
    """Moduli (p_lo, p_hi) of the resonance poles: p1,2 = zeta -+ sqrt(zeta^2 - 1) for
    zeta >= 1 (poles at beta = +-i p1, +-i p2, p1 p2 = 1), and 1, 1 for zeta < 1 (poles at
    +-sqrt(1 - zeta^2) +- i zeta, on the unit circle); continuous at zeta = 1."""
    r = np.sqrt(np.maximum(zeta - 1.0, 0.0) * (zeta + 1.0))
    p_hi = np.where(zeta >= 1.0, zeta + r, 1.0)
    return 1.0 / p_hi, p_hi  # p1 = 1/p2 without the cancellation of zeta - r


def _segments_damped(a, c, zeta):
    """The (kind, lo, hi, hmax, n, exp) segments up to the tail start, heavily damped scheme.

    Every singularity (knee +-i/c; poles +-i p1, +-i p2, or e^(+-i theta), theta = asin zeta
    >= 1.25) sits at an angle >= 1.25 from the real axis, i.e. at distance >= 1.25 from the
    real line in log beta: uniform log-beta panels resolve them all, whatever their moduli.
    """
    kappa = 1.0 / c
    p_lo, p_hi = _overdamped_poles(zeta)
    with np.errstate(divide="ignore"):
        inv_a = np.where(a > 0, 1.0 / np.where(a > 0, a, 1.0), np.inf)
    # D1 ends below every feature and below 1/ak0 (the integrand is nearly constant there)
    d0 = np.minimum(np.minimum(kappa, p_lo), inv_a)
    cap = _tail_start(c)
    b7 = np.minimum(_X_HI * inv_a, cap)
    d1 = np.clip(_D_FEATURE_SPAN * np.maximum(kappa, p_hi), d0, b7)
    b6 = np.clip(_X_LO * inv_a, d1, b7)
    bounds = [
        (_KIND_LIN, np.zeros_like(a), d0),
        (_KIND_LOGB, d0, d1),
        (_KIND_LOGB, d1, b6),
        (_KIND_LOGB, b6, b7),
    ]
    segs = [(k, lo, hi, *rule, False) for (k, lo, hi), rule in zip(bounds, _D_RULES, strict=True)]
    return segs, b7, _X_HI * inv_a > cap


def _plan(a, sk0, zeta, spec: _Spectrum, damped: bool):
    """Segments and the node/accumulation functions of one scheme, for arrays of points."""
    c = spec.c_factor * sk0
    if damped:
        segs, b7, has_tail = _segments_damped(a, c, zeta)
        return c, None, segs, b7, has_tail, _nodes_damped, _accumulate_damped
    br = np.sqrt((1.0 - zeta) * (1.0 + zeta))
    segs, b7, has_tail = _segments(a, c, br, zeta)
    return c, br, segs, b7, has_tail, _nodes, _accumulate


def _npan(kind, lo, hi, br, zeta, a, hmax, exp_rule):
    """Number of panels of a segment for a chunk: from its largest span (and decay)."""
    span = _span(kind, lo, hi, br, zeta)
    smax = float(np.max(span)) if span.size else 0.0
    npan = max(1, math.ceil(smax / hmax)) if np.isfinite(hmax) else 1
    if exp_rule:  # below beta = 2 a large ak0 (> 4, outside the charts) needs panels too
        npan = max(npan, math.ceil(float(np.max(a * (hi - lo))) / _X_PANEL))
    return npan


def _lower_upper(a, sk0, zeta, bmax, spec: _Spectrum = _SPECTRA["von-karman"], damped=False):
    """Integrals split at bmax: lower = over [0, bmax] (j = 0..6), upper = over [bmax, inf).

    All arrays 1-D of equal length; returns (lower, upper), each (P, 4), including the
    sk0/pi prefactor.
    """
    c, br, segs, b7, has_tail, nodes, accumulate = _plan(a, sk0, zeta, spec, damped)
    lower = np.zeros((a.size, 4))
    upper = np.zeros((a.size, 4))
    for kind, lo, hi, hmax, nq, exp_rule in segs:
        npan = _npan(kind, lo, hi, br, zeta, a, hmax, exp_rule)
        below = bmax > lo  # this segment (or a part of it) lies below bmax
        e = np.where(below, np.minimum(bmax, hi), hi)
        beta, weff = nodes(kind, lo, e, br, zeta, npan, nq)
        part = np.zeros((a.size, 4))
        accumulate(part, beta, weff, a, c, br, zeta, spec.shape)
        lower += np.where(below[:, None], part, 0.0)
        upper += np.where(below[:, None], 0.0, part)
        split = below & (bmax < hi)
        if np.any(split):
            idx = np.nonzero(split)[0]
            bri = None if br is None else br[idx]
            beta, weff = nodes(kind, bmax[idx], hi[idx], bri, zeta[idx], npan, nq)
            part = np.zeros((idx.size, 4))
            accumulate(part, beta, weff, a[idx], c[idx], bri, zeta[idx], spec.shape)
            upper[idx] += part
    if np.any(has_tail):
        # segment 8: beyond b7 (the tail start), the asymptotic integrand in closed form
        idx = np.nonzero(has_tail)[0]
        at, ct, zt, bt = a[idx], c[idx], zeta[idx], bmax[idx]
        x0 = b7[idx]
        xm = np.maximum(bt, x0)
        inf = np.full_like(xm, np.inf)
        for k, j in enumerate((0, 2, 4, 6)):
            lower[idx, k] += _tail(spec, j, at, ct, zt, x0, xm)
            if j < 6:
                upper[idx, k] += _tail(spec, j, at, ct, zt, xm, inf)
    fac = (sk0 / math.pi)[:, None]
    return lower * fac, upper * fac


def _between(a, sk0, zeta, x0, x1, spec: _Spectrum = _SPECTRA["von-karman"], damped=False):
    """Integrals (j = 0, 2, 4, 6) over [x0, x1] (0 <= x0 <= x1 <= inf), shape (P, 4).

    Same rule as :func:`_lower_upper`, with each segment clipped to [x0, x1]; every piece is
    a positive-weight quadrature of a positive integrand, so the result is >= 0.
    """
    c, br, segs, b7, has_tail, nodes, accumulate = _plan(a, sk0, zeta, spec, damped)
    res = np.zeros((a.size, 4))
    for kind, lo, hi, hmax, nq, exp_rule in segs:
        npan = _npan(kind, lo, hi, br, zeta, a, hmax, exp_rule)
        e0 = np.clip(x0, lo, hi)
        e1 = np.clip(x1, lo, hi)
        if np.all(e1 <= e0):
            continue
        beta, weff = nodes(kind, e0, e1, br, zeta, npan, nq)
        accumulate(res, beta, weff, a, c, br, zeta, spec.shape)
    if np.any(has_tail):
        idx = np.nonzero(has_tail)[0]
        t0 = np.maximum(x0[idx], b7[idx])
        t1 = np.maximum(x1[idx], b7[idx])
        for k, j in enumerate((0, 2, 4, 6)):
            res[idx, k] += _tail(spec, j, a[idx], c[idx], zeta[idx], t0, t1)
    return res * (sk0 / math.pi)[:, None]


AK0_MAX = 100.0
"""Largest a k0 accepted: beyond it the attenuation removes the response well below the
resonance (e^(-a k0 beta) < e^(-100) at beta = 1), and the panels that resolve the cut-off
below beta = 2 would grow without bound."""

AK0_MIN = 1.0e-30
"""Smallest positive a k0 accepted (a k0 = 0, no attenuation, is accepted too); physically
a k0 is 0.004 to 0.4. Below about 1e-50 the closed-form tail (segment 8) multiplies an
underflowed (a k0)^(-s) by an overflowed incomplete gamma function (NaN), and an
untruncated R_6, which grows like (a k0)^(-4/3), overflows below about 1e-230. At 1e-30 the
integrals are within 1.6e-13 of 30-digit mpmath references."""

SK0_MIN = 1.0e-6
"""Smallest s k0 = L omega0/U accepted [-] (physically about 0.1 to 1000). The integrals
stay finite down to about 1e-76 (with a k0 = 0; below, the tail's coefficient
(1.339 s k0)^(-11/3) overflows), but the spectrum is flat long before: at 1e-6 (the knee
at beta = 7e5) they are within 1e-14 of 30-digit mpmath references for a k0 <= 0.03."""

SK0_MAX = 1.0e6
"""Largest s k0 accepted [-]: beyond about 1e145, (1.339 s k0 beta)^2 overflows at the
nodes (inf or NaN). At 1e6 (the knee at beta = 7e-7) the integrals are within 2e-13 of
30-digit mpmath references (1e-11 at a k0 = 100)."""

ZETA_MIN = 1.0e-6
"""Smallest damping ratio accepted [-] (physically 0.01 to 5; the paper's charts start at
0.005). Below about 1e-16, beta_r - zeta rounds to beta_r and the segment before the peak
has no length in log(beta_r - beta) (a division by zero). At 1e-6 the integrals, of order
1/zeta, are within 4e-15 of 30-digit mpmath references (2e-11 at a k0 = 100)."""

BETA_FINITE_MAX = 1.0e100
"""Largest finite upper limit of integration accepted [-]: ``beta_max`` of R_6 and each
``beta`` of :func:`cumulative_response_integrals` (``np.inf`` stays accepted with a k0 > 0).
With a k0 = 0, R_6 grows like beta_max^(4/3) (von Karman) and overflows beyond about
1e220; at 1e100 it is within 2e-14 of 30-digit mpmath references."""


class IntegralDomainError(ValueError):
    """Parameters outside the domain where the integrals are defined or supported."""


def _check(name: str, arr: np.ndarray, bad: np.ndarray, what: str) -> None:
    if np.any(bad):
        val = float(arr[bad].flat[0] if arr.ndim else arr)  # a plain float in the message
        raise IntegralDomainError(f"{name} must be {what}; got {name}={val!r}")


def _outside(a, s, z) -> list[tuple[str, np.ndarray, np.ndarray, str]]:
    """(name, values, where outside its range, the range) of ak0, sk0 and zeta (the limits
    above; NaN is outside every one)."""
    return [
        ("ak0", a, ~((a == 0) | ((a >= AK0_MIN) & (a <= AK0_MAX))),
         f"0 or in [{AK0_MIN:g}, {AK0_MAX:g}]"),
        ("sk0", s, ~((s >= SK0_MIN) & (s <= SK0_MAX)), f"in [{SK0_MIN:g}, {SK0_MAX:g}]"),
        ("zeta", z, ~((z >= ZETA_MIN) & (z <= ZETA_MAX)),
         f"in [{ZETA_MIN:g}, {ZETA_MAX:g}] (a damped mode)"),
    ]  # fmt: skip


def outside_domain(ak0: ArrayLike, sk0: ArrayLike, zeta: ArrayLike) -> NDArray[np.bool_]:
    """Where (ak0, sk0, zeta), broadcast together, lie outside the domain of
    :func:`response_integrals` (which would refuse them)."""
    a, s, z = (np.asarray(x, dtype=float) for x in (ak0, sk0, zeta))
    return np.logical_or.reduce([bad for _, _, bad, _ in _outside(a, s, z)])


def _validate(a, s, z, b) -> None:
    """Refuse parameters outside the domain."""
    for name, values, bad, what in _outside(a, s, z):
        _check(name, values, bad, what)
    _check(
        "beta_max",
        b,
        ~(((b > 0) & (b <= BETA_FINITE_MAX)) | (b == np.inf)),
        f"in (0, {BETA_FINITE_MAX:g}], or np.inf or None for untruncated",
    )


def _spectrum(name) -> _Spectrum:
    try:
        return _SPECTRA[name]
    except (KeyError, TypeError):
        valid = ", ".join(repr(k) for k in SPECTRA)
        raise ValueError(f"spectrum must be one of {valid}; got spectrum={name!r}") from None


def _by_scheme(fn, z, *arrays):
    """Apply fn(*arrays, damped) to the points of each quadrature scheme; (P, 4).

    The resonant scheme serves zeta < _ZETA_DAMPED, the heavily damped one the rest; a call
    whose points all use one scheme runs it once on the whole arrays.
    """
    damped = z >= _ZETA_DAMPED
    if not np.any(damped):
        return fn(*arrays, False)
    if np.all(damped):
        return fn(*arrays, True)
    out = np.empty((z.size, 4))
    for flag in (False, True):
        sel = damped == flag
        out[sel] = fn(*(x[sel] for x in arrays), flag)
    return out


def _quadrature(a, s, z, b, spec: _Spectrum):
    """R_0..R_6 by quadrature for 1-D arrays of points (R_6 to b, the others to infinity)."""

    def fn(a, s, z, b, damped):
        lower, upper = _lower_upper(a, s, z, b, spec, damped)
        res = lower + upper
        res[:, 3] = lower[:, 3]
        return res

    return _by_scheme(fn, z, a, s, z, b)


def _chunked(fn, a, s, z, b, ncols_nodes=400):
    """Apply fn on 1-D arrays in chunks bounded by _CHUNK_ELEMENTS."""
    n = a.size
    out = np.empty((n, 4))
    step = max(1, _CHUNK_ELEMENTS // ncols_nodes)
    for i in range(0, n, step):
        sl = slice(i, min(n, i + step))
        out[sl] = fn(a[sl], s[sl], z[sl], b[sl])
    return out


def response_integrals(ak0, sk0, zeta, beta_max=None, *, spectrum: str = "von-karman"):
    r"""Response integrals R_0, R_2, R_4, R_6 of Eq. (19).

    .. math::

        R_j = \frac{sk_0}{\pi}\int_0^{\beta_{j,\max}} \frac{\beta^j e^{-ak_0\beta}
              [1 + \tfrac83(1.339 sk_0\beta)^2]}{[(1-\beta^2)^2 + 4\zeta^2\beta^2]
              [1 + (1.339 sk_0\beta)^2]^{11/6}}\,d\beta

    with :math:`\beta_{j,\max} = \infty` for j = 0, 2, 4 and ``beta_max`` for j = 6. With
    ``spectrum="dryden"`` the von Karman factor of Eq. (4) is replaced by the Dryden one,
    :math:`[1 + 3(sk_0\beta)^2]/[1 + (sk_0\beta)^2]^2` (same attenuation, Eq. 17, same
    truncation of R_6).

    Parameters
    ----------
    ak0 : array_like
        Attenuation parameter a*k0 of Eq. (17) [-], 0 or 1e-30 <= ak0 <= 100
        (:data:`AK0_MIN`, :data:`AK0_MAX`). Zero is allowed unless R_6 is untruncated (it
        then diverges).
    sk0 : array_like
        Scale parameter s*k0 = L*omega0/U [-], 1e-6 <= sk0 <= 1e6 (:data:`SK0_MIN`,
        :data:`SK0_MAX`).
    zeta : array_like
        Damping ratio of the mode [-], 1e-6 <= zeta <= 10 (under-, critically or
        overdamped; :data:`ZETA_MIN`).
    beta_max : array_like or None, optional
        Upper limit of R_6 in beta = omega/omega0 [-], 0 < beta_max <= 1e100
        (:data:`BETA_FINITE_MAX`). ``None`` or ``np.inf``: untruncated (requires
        ak0 > 0). May be an array broadcasting with the others.
    spectrum : {"von-karman", "dryden"}, optional
        Gust spectrum: von Karman, Eq. (4) (default), or Dryden
        (:func:`gustreport.core.spectra.dryden_psd`). Dryden: closed form
        (:mod:`gustreport.core.dryden`) where well conditioned, quadrature elsewhere.

    Returns
    -------
    numpy.ndarray
        Shape ``np.broadcast(ak0, sk0, zeta, beta_max).shape + (4,)``: R_0, R_2, R_4, R_6
        (nondimensional [-]). Relative accuracy about 1e-12 (module docstring).

    Raises
    ------
    ValueError
        If a parameter is outside its domain (the message names it and the bad value), if
        R_6 is untruncated with ak0 = 0, or if ``spectrum`` is not one of :data:`SPECTRA`.

    Examples
    --------
    The paper's sample longitudinal point (k0 = 0.0362, a = 0.8):

    >>> r = response_integrals(0.8 * 0.0362, 21.2, 0.292, beta_max=10.0)
    >>> r.round(4)
    array([1.0461, 0.1597, 0.1952, 1.0839])
    >>> response_integrals([0.01, 0.1], 21.2, 0.292).shape
    (2, 4)

    An overdamped mode (zeta = 5/4: poles at beta = i/2 and 2i) with the Dryden spectrum
    and no attenuation, where partial fractions give R_0 = 1/5, R_2 = 4/45 and R_4 = 19/45
    by hand (derivation in tests/core/test_dryden.py):

    >>> r = response_integrals(0.0, 1.0, 1.25, 10.0, spectrum="dryden")
    >>> bool(np.allclose(r[:3], [1 / 5, 4 / 45, 19 / 45], rtol=1e-14, atol=0))
    True
    """
    spec = _spectrum(spectrum)
    a = np.asarray(ak0, dtype=float)
    s = np.asarray(sk0, dtype=float)
    z = np.asarray(zeta, dtype=float)
    b = np.asarray(np.inf if beta_max is None else beta_max, dtype=float)
    _validate(a, s, z, b)
    shape = np.broadcast(a, s, z, b).shape
    a, s, z, b = (np.broadcast_to(x, shape).ravel() for x in (a, s, z, b))
    if np.any((a == 0) & np.isinf(b)):
        raise IntegralDomainError(
            "R6 diverges with ak0=0 and no beta_max (the integrand grows like beta^(1/3)"
            " with the von Karman spectrum and tends to a constant with Dryden); "
            "give a finite beta_max or ak0 > 0"
        )

    if spec is _SPECTRA["dryden"]:
        fn = _dryden
    else:

        def fn(a, s, z, b):
            return _quadrature(a, s, z, b, spec)

    out = _chunked(fn, a, s, z, b)
    if not np.all(np.isfinite(out)):
        raise FloatingPointError("non-finite response integral (please report this input)")
    return out.reshape((*shape, 4))


def _dryden(a, s, z, b):
    """Dryden R_0..R_6: closed form where its condition number allows, else quadrature."""
    out, cond = closed_form_integrals(a, s, z, b)
    bad = ~(cond <= COND_MAX)
    if np.any(bad):
        out[bad] = _quadrature(a[bad], s[bad], z[bad], b[bad], _SPECTRA["dryden"])
    return out


def cumulative_response_integrals(ak0, sk0, zeta, beta, *, spectrum: str = "von-karman"):
    r"""Partial response integrals of Eq. (19) from 0 to each value of ``beta``.

    For plotting where the energy of each R_j lies: row k holds the four integrals
    :math:`\frac{sk_0}{\pi}\int_0^{\beta_k}\dots\beta^j\dots d\beta`, j = 0, 2, 4, 6, with the
    integrand of :func:`response_integrals`. Computed by quadrature for both spectra.
    Relative accuracy about 1e-12.

    Parameters
    ----------
    ak0, sk0, zeta : float
        Scalar parameters as in :func:`response_integrals` [-].
    beta : array_like
        1-D increasing array of upper limits beta = omega/omega0 [-], 0 <= beta <= 1e100
        (:data:`BETA_FINITE_MAX`; np.inf allowed when ak0 > 0).
    spectrum : {"von-karman", "dryden"}, optional
        As in :func:`response_integrals`.

    Returns
    -------
    numpy.ndarray
        Shape ``(len(beta), 4)``: cumulative R_0, R_2, R_4, R_6 [-], nondecreasing down
        each column.

    Examples
    --------
    >>> import numpy as np
    >>> c = cumulative_response_integrals(0.029, 21.2, 0.292, [1.0, 10.0, np.inf])
    >>> c[:, 3].round(3)
    array([0.035, 1.084, 6.99 ])
    """
    spec = _spectrum(spectrum)
    a = np.asarray(ak0, dtype=float)
    s = np.asarray(sk0, dtype=float)
    z = np.asarray(zeta, dtype=float)
    if a.ndim or s.ndim or z.ndim:
        raise ValueError("ak0, sk0 and zeta must be scalars for cumulative_response_integrals")
    bet = np.asarray(beta, dtype=float)
    if bet.ndim != 1:
        raise ValueError(f"beta must be a 1-D array; got shape {bet.shape}")
    _validate(a, s, z, np.ones(1))
    _check(
        "beta",
        bet,
        ~(((bet >= 0) & (bet <= BETA_FINITE_MAX)) | (bet == np.inf)),
        f"in [0, {BETA_FINITE_MAX:g}] (np.inf allowed)",
    )
    if bet.size > 1 and np.any(np.diff(bet) < 0):
        raise ValueError("beta must be increasing")
    if a == 0 and np.any(np.isinf(bet)):
        raise ValueError("R6 diverges with ak0=0 and beta=inf; use finite beta values")
    n = bet.size
    aa, ss, zz = (np.full(n, float(x)) for x in (a, s, z))
    damped = bool(z >= _ZETA_DAMPED)
    # integrate each interval [beta_{k-1}, beta_k] (beta_{-1} = 0) and sum: monotone by
    # construction, and no cancellation from differencing nearly equal totals
    x0 = np.concatenate([[0.0], bet[:-1]]) if n else bet
    parts = np.empty((n, 4))
    step = max(1, _CHUNK_ELEMENTS // 400)
    for i in range(0, n, step):
        sl = slice(i, min(n, i + step))
        parts[sl] = _between(aa[sl], ss[sl], zz[sl], x0[sl], bet[sl], spec, damped)
    out = np.cumsum(parts, axis=0)
    if not np.all(np.isfinite(out)):
        raise FloatingPointError("non-finite cumulative response integral")
    return out
