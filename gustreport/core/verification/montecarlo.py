"""Time domain: the equations of motion as a state space, Gaussian gust histories with
the von Kármán spectrum (Eq. 4) and the attenuation as a zero-phase filter, and the
Monte Carlo measurement of σ and N0."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import fft, signal

from gustreport.core.constants import G0
from gustreport.core.model import LateralDerivatives, LongitudinalDerivatives
from gustreport.core.spectra import gust_psd

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]


# --------------------------------------------------------------------------------------
# 2. Time domain: state space, gust synthesis, Monte Carlo
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class StateSpace:
    """dx/dt = A x + B u, y = C x + D u, one input (the attenuated gust) and one output."""

    A: FloatArray
    B: FloatArray
    C: FloatArray
    D: FloatArray


def longitudinal_state_space(
    d: LongitudinalDerivatives,
    U: float,
    *,
    Z_w_gust: float | None = None,
    M_w_gust: float | None = None,
) -> StateSpace:
    r"""Eq. (5) in the time domain, state x = (w, q), input φ∗w_g [m/s], output Δn [g].

    Derivatives and U may be arrays of one shape (one value per condition): the matrices
    are then stacks, shape (..., 2, 2) (the tuned gust of an envelope).

    .. math::

        \dot w = Z_w w + U q + Z_w' u, \quad
        \dot q = M_w w + M_{\dot w}\dot w + M_q q + M_w' u, \quad
        \Delta n = (-\dot w + U q)/g = -(Z_w w + Z_w' u)/g

    (θ itself does not feed back: no gravity terms in Eq. 5, so it is not a state here.)
    """
    Zg = d.Z_w if Z_w_gust is None else Z_w_gust
    Mg = d.M_w if M_w_gust is None else M_w_gust
    A = _matrix([d.Z_w, U], [d.M_w + d.M_wdot * d.Z_w, d.M_q + d.M_wdot * U])
    B = _matrix([Zg], [Mg + d.M_wdot * Zg])
    C = _matrix([-d.Z_w / G0, 0.0])
    D = _matrix([-Zg / G0])
    return StateSpace(A, B, C, D)


def lateral_state_space(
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
) -> StateSpace:
    r"""Eq. (13) in the time domain, state x = (v, r), input Ψ∗v_g [m/s], output Y_VT [N].

    Arrays of one shape give stacks of matrices, as :func:`longitudinal_state_space`.

    .. math::

        \dot v = Y_v v - U r - Y_v' u, \quad \dot r = N_v v + N_r r - N_v' u, \quad
        Y_{VT} = \frac{qS}{U}(C_{y\beta})_{VT}(v - u) + qS(C_{yr})_{VT}\frac{b}{2U} r
    """
    Yg = d.Y_v if Y_v_gust is None else Y_v_gust
    Ng = d.N_v if N_v_gust is None else N_v_gust
    kv = q * S / U * CY_beta_vt
    A = _matrix([d.Y_v, -U], [d.N_v, d.N_r])
    B = _matrix([-Yg], [-Ng])
    C = _matrix([kv, q * S * CY_r_vt * b / (2 * U)])
    D = _matrix([-kv])
    return StateSpace(A, B, C, D)


def _matrix(*rows: list) -> FloatArray:
    """A matrix from its rows of entries: floats give shape (rows, columns); arrays of
    one shape (one value per condition) give a stack of matrices, shape (..., rows,
    columns), with the same values as the matrix of each condition alone."""
    entries = np.broadcast_arrays(*(np.asarray(x, dtype=float) for row in rows for x in row))
    stacked = np.stack(entries, axis=-1)
    return stacked.reshape(*entries[0].shape, len(rows), len(rows[0]))


def synthesize_gust(
    rng: np.random.Generator,
    n: int,
    dt: float,
    L: float,
    U: float,
    a: float,
    c: float,
    omega_band: float,
    sigma: float = 1.0,
    spectrum: str = "von-karman",
) -> FloatArray:
    r"""One periodic record of the attenuated gust φ∗w_g [m/s], n samples at dt [s].

    Spectral (FFT) synthesis of a stationary Gaussian process: at the lines
    :math:`\omega_k = 2\pi k/(n\,dt)`, 0 < ω_k ≤ ω_band, the cosine and sine amplitudes are
    independent normal variables of variance :math:`\Phi_g(\omega_k)\,e^{-a\bar c\omega_k/2U}
    \Delta\omega` (Eq. 4 times |φ|² of Eq. 17); other lines are zero. The attenuation is
    thereby a zero-phase filter: the paper defines only |φ|², not its phase.

    Parameters
    ----------
    rng : numpy.random.Generator
    n : int
        Number of samples (one period).
    dt : float
        Time step [s]; π/dt must exceed ``omega_band``.
    L, U : float
        Scale of turbulence [m], airspeed [m/s].
    a, c : float
        Attenuation factor a [-] and wing chord c̄ [m] (k = c̄ω/2U).
    omega_band : float
        Upper band limit [rad/s].
    sigma : float
        rms of the unattenuated, unlimited gust σ_g [m/s].
    spectrum : {"von-karman", "dryden"}
        The gust spectrum Φ_g (Eq. 4, or Dryden).
    """
    if not omega_band < math.pi / dt:
        raise ValueError("the band must lie below the Nyquist frequency pi/dt")
    k = np.arange(n // 2 + 1)
    dw = 2 * math.pi / (n * dt)
    om = k * dw
    P = gust_psd(om, L, U, sigma, spectrum) * np.exp(-a * c * om / (2 * U)) * dw
    P[(k == 0) | (om > omega_band)] = 0.0
    # x = sum_k 2 Re(X_k e^{i w_k t}): Re X_k, Im X_k ~ N(0, P_k/4) give cos and sin amplitudes
    # of variance P_k each
    X = 0.5 * np.sqrt(P) * (rng.standard_normal(k.size) + 1j * rng.standard_normal(k.size))
    return fft.irfft(X * n, n)


def simulate(system: StateSpace, u: FloatArray, dt: float) -> FloatArray:
    """Integrate the state space in time from rest, input samples u at dt [s] → output y.

    First-order-hold discretisation (input linear between samples; exact for such input,
    no half-step delay), scipy.signal.cont2discrete; the discrete recursion
    x[k+1] = Ad x[k] + Bd u[k], y[k] = Cd x[k] + Dd u[k] is run as its equivalent
    difference equation (scipy.signal.lfilter, compiled) for speed.
    """
    Ad, Bd, Cd, Dd, _ = signal.cont2discrete(
        (system.A, system.B, system.C, system.D), dt, method="foh"
    )
    num, den = signal.ss2tf(Ad, Bd, Cd, Dd)
    return signal.lfilter(num[0], den, u)


@dataclass(frozen=True)
class MonteCarloResult:
    """Measured σ and N0 of one response over independent segments.

    ``sigma`` [response unit] pooled rms over all segments, ``sigma_stderr`` its standard error
    from the scatter of the segments' mean squares; ``N0_per_s`` [1/s] total zero up-crossings
    over total time, ``N0_stderr_per_s`` from the segments' rates.
    """

    sigma: float
    sigma_stderr: float
    N0_per_s: float
    N0_stderr_per_s: float
    segments: int
    segment_duration_s: float
    warmup_s: float
    time_step_s: float
    duration_s: float


def monte_carlo(
    system: StateSpace,
    *,
    L: float,
    U: float,
    a: float,
    c: float,
    omega_band: float,
    duration_s: float,
    segments: int,
    rng: np.random.Generator,
    omega_dt: float = 0.1,
    warmup_decays: float = 15.0,
    spectrum: str = "von-karman",
) -> MonteCarloResult:
    r"""Simulate the response to synthetic turbulence (σ_g = 1 m/s), segment by segment.

    Each of ``segments`` independent segments is one periodic gust record
    (:func:`synthesize_gust`) of duration ``duration_s/segments``; its last ``warmup_s``
    seconds are prepended so that the start-up transient has decayed by
    e^(−``warmup_decays``) (slowest pole) before the measured period begins. Over the
    measured period the response is stationary and periodic; σ is its rms and N0 the number
    of zero up-crossings (cyclic) per second (Eq. 3). Memory stays bounded by one segment.

    Parameters
    ----------
    system : StateSpace
        Input: the attenuated gust [m/s]; output: the response.
    L, U, a, c : float
        Scale [m], airspeed [m/s], attenuation factor [-], chord c̄ [m].
    omega_band : float
        Band limit [rad/s]; the time step is ``omega_dt/omega_band``.
    duration_s : float
        Total measured duration [s] (warm-up not counted).
    segments : int
        Number of independent segments (≥ 2) for the standard errors.
    rng : numpy.random.Generator
    omega_dt : float
        ω_band·dt [-]; 0.1 keeps the first-order-hold error near 1e-3 at the band edge.
    warmup_decays : float
        Warm-up length in time constants of the slowest pole [-].
    spectrum : {"von-karman", "dryden"}
        The gust spectrum (Eq. 4, or Dryden).
    """
    if segments < 2:
        raise ValueError("at least two segments are needed for a standard error")
    dt = omega_dt / omega_band
    n = fft.next_fast_len(max(16, math.ceil(duration_s / segments / dt)), real=True)
    decay = float(np.min(-np.linalg.eigvals(system.A).real))
    if not decay > 0:
        raise ValueError("the state space is not asymptotically stable")
    n_warm = min(n, math.ceil(warmup_decays / decay / dt))
    ms = np.empty(segments)
    rate = np.empty(segments)
    for i in range(segments):
        u = synthesize_gust(rng, n, dt, L, U, a, c, omega_band, spectrum=spectrum)
        y = simulate(system, np.concatenate([u[n - n_warm :], u]), dt)[n_warm:]
        ms[i] = np.mean(y * y)
        up = np.count_nonzero((y < 0) & (np.roll(y, -1) >= 0))
        rate[i] = up / (n * dt)
    sigma = math.sqrt(ms.mean())
    sigma_se = 0.5 * sigma * ms.std(ddof=1) / math.sqrt(segments) / ms.mean()
    return MonteCarloResult(
        sigma=sigma,
        sigma_stderr=sigma_se,
        N0_per_s=float(rate.mean()),
        N0_stderr_per_s=float(rate.std(ddof=1) / math.sqrt(segments)),
        segments=segments,
        segment_duration_s=n * dt,
        warmup_s=n_warm * dt,
        time_step_s=dt,
        duration_s=segments * n * dt,
    )
