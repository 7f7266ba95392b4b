"""Frequency domain: the 2×2 systems of Eqs. (5) and (13) solved numerically at each
frequency, and the closed forms (Eqs. 11, 12, 15) they are compared with."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gustreport.core.constants import G0
from gustreport.core.model import LateralDerivatives, LongitudinalDerivatives, Mode

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]


# --------------------------------------------------------------------------------------
# 1. Frequency domain: Eqs. (5) and (13) solved numerically
# --------------------------------------------------------------------------------------


def _solve_2x2(M: ComplexArray, rhs: ComplexArray) -> ComplexArray:
    """Solve M x = rhs for a stack of 2×2 systems by Cramer's rule, which is forward
    stable for n = 2 (Higham, Accuracy and Stability of Numerical Algorithms, 2nd ed.,
    §1.10.1) and, as arrays, an order of magnitude faster than numpy.linalg.solve's LAPACK
    call per matrix (the tuned gust solves one per frequency line of every condition)."""
    a, b, c, d = M[..., 0, 0], M[..., 0, 1], M[..., 1, 0], M[..., 1, 1]
    det = a * d - b * c
    x = np.empty((*np.broadcast_shapes(det.shape, rhs.shape[:-1]), 2), dtype=complex)
    x[..., 0] = (d * rhs[..., 0] - b * rhs[..., 1]) / det
    x[..., 1] = (a * rhs[..., 1] - c * rhs[..., 0]) / det
    return x


def longitudinal_frequency_response(
    omega: ArrayLike,
    d: LongitudinalDerivatives,
    U: float,
    *,
    Z_w_gust: float | None = None,
    M_w_gust: float | None = None,
) -> dict[str, ComplexArray]:
    r"""Solve Eq. (5) numerically at each frequency, per unit gust (quasi-steady, φ = 1).

    .. math::

        \begin{bmatrix} i\omega - Z_w & -i\omega U \\
                        -i\omega M_{\dot w} - M_w & -\omega^2 - i\omega M_q \end{bmatrix}
        \begin{Bmatrix} w \\ \theta \end{Bmatrix}
        = \begin{Bmatrix} Z_w' \\ M_w' \end{Bmatrix} w_g

    Parameters
    ----------
    omega : array_like
        Circular frequency [rad/s], > 0.
    d : LongitudinalDerivatives
        Motion derivatives Z_w [1/s], M_w [1/(m s)], M_ẇ [1/m], M_q [1/s].
    U : float
        Airspeed [m/s].
    Z_w_gust, M_w_gust : float, optional
        Gust derivatives Z_w' [1/s], M_w' [1/(m s)]; default equal to Z_w, M_w (Eq. 9).

    Returns
    -------
    dict
        Complex responses per unit w_g: ``w`` [-], ``theta`` [rad per m/s] and
        ``delta_n`` = iω(−w + Uθ)/g [g per m/s]. Multiply by φ(ω) for the unsteady lift.
    """
    w = np.asarray(omega, dtype=float)
    iw = 1j * w
    Zg = d.Z_w if Z_w_gust is None else Z_w_gust
    Mg = d.M_w if M_w_gust is None else M_w_gust
    M = np.empty((*w.shape, 2, 2), dtype=complex)
    M[..., 0, 0] = iw - d.Z_w
    M[..., 0, 1] = -iw * U
    M[..., 1, 0] = -iw * d.M_wdot - d.M_w
    M[..., 1, 1] = -(w**2) - iw * d.M_q
    rhs = np.empty((*w.shape, 2), dtype=complex)
    rhs[..., 0] = Zg
    rhs[..., 1] = Mg
    x = _solve_2x2(M, rhs)
    wv, th = x[..., 0], x[..., 1]
    return {"w": wv, "theta": th, "delta_n": iw * (-wv + U * th) / G0}


def lateral_frequency_response(
    omega: ArrayLike,
    d: LateralDerivatives,
    U: float,
    q: float,
    S: float,
    b: float,
    CY_beta_vt: float,
    CY_r_vt: float,
    *,
    Y_v_gust: float | None = None,
    N_v_gust: float | None = None,
    yaw_rate_factor: float = 0.5,
) -> dict[str, ComplexArray]:
    r"""Solve Eq. (13) numerically at each frequency and form the tail load of Eq. (14).

    .. math::

        \begin{bmatrix} i\omega - Y_v & i\omega U \\ -N_v & -\omega^2 - i\omega N_r
        \end{bmatrix}\begin{Bmatrix} v \\ \psi \end{Bmatrix}
        = \Psi\begin{Bmatrix} -Y_v' \\ -N_v' \end{Bmatrix} v_g, \qquad
        Y_{VT} = \frac{qS}{U}(C_{y\beta})_{VT}(v - v_g\Psi)
               + qS (C_{yr})_{VT}\frac{b}{2U}\dot\psi

    Parameters
    ----------
    omega : array_like
        Circular frequency [rad/s], > 0.
    d : LateralDerivatives
        Y_v [1/s], N_v [1/(m s)], N_r [1/s].
    U, q, S, b : float
        Airspeed [m/s], dynamic pressure [Pa], wing area [m^2], span [m].
    CY_beta_vt, CY_r_vt : float
        Vertical-tail side-force derivatives (C_yβ)_VT [1/rad] and (C_yr)_VT [per rb/2U].
    Y_v_gust, N_v_gust : float, optional
        Gust derivatives Y_v' [1/s], N_v' [1/(m s)]; default equal to Y_v, N_v.
    yaw_rate_factor : float, optional
        Factor of b/U in the yaw-rate term of Eq. (14): 0.5 (b/2U, the corrected Eq. 14,
        default) or 1.0 (Eq. 14 as printed; for the test that shows the difference).

    Returns
    -------
    dict
        Complex responses per unit v_g with Ψ = 1: ``v`` [-], ``psi`` [rad per m/s] and
        ``Y_vt`` [N per m/s].
    """
    w = np.asarray(omega, dtype=float)
    iw = 1j * w
    Yg = d.Y_v if Y_v_gust is None else Y_v_gust
    Ng = d.N_v if N_v_gust is None else N_v_gust
    M = np.empty((*w.shape, 2, 2), dtype=complex)
    M[..., 0, 0] = iw - d.Y_v
    M[..., 0, 1] = iw * U
    M[..., 1, 0] = -d.N_v
    M[..., 1, 1] = -(w**2) - iw * d.N_r
    rhs = np.empty((*w.shape, 2), dtype=complex)
    rhs[..., 0] = -Yg
    rhs[..., 1] = -Ng
    x = _solve_2x2(M, rhs)
    v, psi = x[..., 0], x[..., 1]
    Y_vt = q * S / U * CY_beta_vt * (v - 1.0) + q * S * CY_r_vt * yaw_rate_factor * b / U * (
        iw * psi
    )
    return {"v": v, "psi": psi, "Y_vt": Y_vt}


def load_factor_closed_form(beta: ArrayLike, mode: Mode, weight: float | None = None) -> FloatArray:
    r"""|H_n(β)|² of Eq. (12) with |φ|² = e^(−a k0 β) (Eq. 17) [g² per (m/s)²].

    .. math::

        |H_n|^2 = \Big(\frac{2\zeta\omega_0}{g\gamma}\Big)^2
                  \frac{\beta^4 + e\,\beta^2}{(1-\beta^2)^2 + 4\zeta^2\beta^2}\,e^{-ak_0\beta}

    ``weight`` is e; default 4ζ²(1 − 1/γ)² (Eq. 12). Passing 4ζ²(1 + 1/γ)² gives the Eq. 18
    misprint, which the frequency-domain check must reject.
    """
    z, g = mode.zeta, mode.gamma
    e = 4 * z**2 * (1 - 1 / g) ** 2 if weight is None else weight
    gain = 2 * z * mode.omega0 / (G0 * g)
    return gain**2 * _normalised(beta, z, e, mode.ak0)


def pitch_closed_form(beta: ArrayLike, mode: Mode, U: float) -> FloatArray:
    r"""|H_θ(β)|² of Eq. (11) with |φ|² = e^(−a k0 β) [rad² per (m/s)²].

    .. math::

        |H_\theta|^2 = \frac{1}{U^2}\Big\{4\frac{\zeta^2}{\gamma}\Big(1-\frac1\gamma\Big)-1\Big\}^2
                       \frac{e^{-ak_0\beta}}{(1-\beta^2)^2 + 4\zeta^2\beta^2}
    """
    z, g = mode.zeta, mode.gamma
    b2 = np.asarray(beta, dtype=float) ** 2
    k = (4 * z**2 / g * (1 - 1 / g) - 1) / U
    return k**2 * np.exp(-mode.ak0 * np.sqrt(b2)) / ((1 - b2) ** 2 + 4 * z**2 * b2)


def tail_load_closed_form(beta: ArrayLike, mode: Mode, gain: float, C2: float) -> FloatArray:
    r"""|H_YVT(β)|² of Eq. (15) with |Ψ|² = e^(−a k0β β) [N² per (m/s)²].

    .. math::

        |H_{Y_{VT}}|^2 = \Big(\frac{qS(C_{y\beta})_{VT}}{U}\Big)^2
            \frac{\beta^4 + C_2^2\beta^2}{(1-\beta^2)^2 + 4\zeta_\beta^2\beta^2}
            e^{-ak_{0\beta}\beta}

    ``gain`` = qS(C_yβ)_VT/U [N per m/s], ``C2`` the tail-load parameter of Eq. (15).
    """
    return gain**2 * _normalised(beta, mode.zeta, C2**2, mode.ak0)


def _normalised(beta: ArrayLike, zeta: float, e: float, ak0: float) -> FloatArray:
    # written out here (not imported from spectra) so that the check shares no formula code
    b = np.asarray(beta, dtype=float)
    b2 = b * b
    return (b2 * b2 + e * b2) / ((1 - b2) ** 2 + 4 * zeta**2 * b2) * np.exp(-ak0 * b)


def frequency_grid(
    zeta: float, beta_min: float = 1e-3, beta_max: float = 1e3, points: int = 20001
) -> FloatArray:
    """Dense grid of β = ω/ω0 [-]: log-spaced, plus 4001 points across the resonance (±5ζ).

    >>> frequency_grid(0.3, points=11).size
    4011
    """
    base = np.geomspace(beta_min, beta_max, points)
    peak = np.linspace(max(beta_min, 1 - 5 * zeta), 1 + 5 * zeta, 4001)
    return np.unique(np.concatenate([base, peak]))


def max_relative_deviation(numeric: ArrayLike, closed: ArrayLike) -> float:
    """max |numeric − closed| / |closed| over the grid [-].

    >>> max_relative_deviation([1.0, 2.0], [1.0, 2.0 + 2e-12]) < 1.1e-12
    True
    """
    n = np.asarray(numeric, dtype=float)
    c = np.asarray(closed, dtype=float)
    return float(np.max(np.abs(n - c) / np.abs(c)))
