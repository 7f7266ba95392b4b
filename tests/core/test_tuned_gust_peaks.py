r"""Peaks, times, records and histories of the tuned gust engine against hand solutions.

- the parabolic refinement of a sampled extreme (``_extremes``) against a cosine whose
  peak lies between samples (value and time known exactly);
- the plunge-only airplane (pitch locked): a first-order lag solved by hand
  (``first_order_lag`` of test_tuned_gust.py), now for the time of the minimum too;
- a pure gain (the lateral plane with no gust derivatives, B = 0): Y_VT = −(qS/U)(C_yβ)_VT u,
  the gust itself scaled, so the peaks are |kv| w_g and 0, by both methods;
- the documented record rules (time step from the shortest gust and the fastest pole,
  poles by hand from the characteristic polynomial; the lower bound ``min_record_s``);
- a condition solved in a stack equals the condition alone (an independent path);
- a condition that does not decay (a free integrator) is NaN in the design values.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from gustreport.core import tuned_gust as tg
from gustreport.core.model import LateralDerivatives, LongitudinalDerivatives
from gustreport.core.tuned_gust import (
    lateral_gust_response,
    longitudinal_gust_response,
    tuned_gust_design_values,
)
from tests.core.test_tuned_gust import CASES, RHO0, first_order_lag

U, RHO, C, B, S = 120.0, 1.0, 1.6, 11.0, 16.0
Q = 0.5 * RHO * U**2
LON = LongitudinalDerivatives(-1.6, -0.05, -0.003, -2.4)
LAT = LateralDerivatives(-0.2, 0.01, -0.4)
CYB_VT, CYR_VT = -0.3, 0.2


def lateral(H, U_ds, d=LAT, a=0.0, **kw):
    return lateral_gust_response(d, U, RHO, C, a, Q, S, B, CYB_VT, CYR_VT, H, U_ds, **kw)


# --------------------------------------------------------------------------------------
# The parabolic refinement
# --------------------------------------------------------------------------------------


def test_parabola_refines_a_sampled_cosine_peak():
    """y = A cos(Ω(t − t0)) sampled at dt, t0 between samples: max A at t0, min −A at
    t0 + π/Ω. The parabola through the three samples at an extreme errs by O((Ω dt)²)
    in time and O((Ω dt)⁴) in value: with Ω dt = 2π/200, ~1e-3 dt and ~1e-7 A; a time
    off by the sign of the shift would be ~0.3 dt off, a value unrefined ~1e-4 A."""
    dt, n = 0.01, 200
    Om = 2 * math.pi / (n * dt)
    t = np.arange(n) * dt
    t0 = np.array([0.3 * dt + 0.5, 0.77 * dt + 0.9, 0.5 * dt + 0.2])
    A = np.array([1.0, 2.5, 0.7])
    y = A[:, None] * np.cos(Om * (t[None, :] - t0[:, None]))
    pmax, tmax, pmin, tmin = tg._extremes(y, dt)
    assert pmax == pytest.approx(A, rel=1e-6)
    assert pmin == pytest.approx(-A, rel=1e-6)
    assert np.abs(tmax - t0).max() < 0.01 * dt
    assert np.abs(tmin - (t0 + math.pi / Om)).max() < 0.01 * dt


# --------------------------------------------------------------------------------------
# Plunge only: the time of the minimum
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize("method", ["fft", "time"])
def test_plunge_only_minimum_and_its_time(method):
    """Pitch locked: Δn of the first-order lag written by hand. The minimum follows the
    gust end (t = 2H/U, where du/dt has a kink), so its time is good to a couple of
    steps (the kink is between samples), its value to 1e-3 (as test_tuned_gust.py)."""
    case = CASES["utility-single"]
    plunge = LongitudinalDerivatives(Z_w=case.lon.Z_w, M_w=0.0, M_wdot=0.0, M_q=0.0)
    H = np.array([9.144, 30.0, 106.68])
    r = longitudinal_gust_response(
        plunge, case.U, case.rho, case.c, 0.0, H, np.full(3, 10.0), method=method
    )
    lam = -case.lon.Z_w
    for j, Hj in enumerate(H):
        T0 = 2 * Hj / case.U
        t = np.linspace(0, 3 * T0, 300_001)
        dn = first_order_lag(t, lam, r.gust_tas_mps[j], Hj, case.U)
        assert r.time_min_s[j] == pytest.approx(t[dn.argmin()], abs=2 * r.time_step_s)
        assert r.time_max_s[j] == pytest.approx(t[dn.argmax()], abs=2 * r.time_step_s)
        assert r.peak_min[j] == pytest.approx(dn.min(), rel=1e-3)


# --------------------------------------------------------------------------------------
# A pure gain
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize("method", ["fft", "time"])
def test_pure_gain_response_is_the_scaled_gust(method):
    """With Y_v' = N_v' = 0 the lateral gust enters no equation of motion (B = 0): v = r = 0
    and Eq. 14 leaves Y_VT = (qS/U)(C_yβ)_VT (v − u) = −kv u, kv = qS(C_yβ)_VT/U < 0 here:
    Y_VT = |kv| w_g (1 − cos)/2, max |kv| w_g at t = H/U, min 0 (outside the gust).

    Nothing decays (σ = ∞): the record is the lead ¼T0 and the gust T0 (a = 0, no filter
    tails), plus 16 samples, rounded up to the next FFT size (≤ 20 % more, _FFT_SIZES).
    Tolerances: the parabola at the cosine's peak with 128 samples per gust, ~1e-6; the
    minimum sits next to a gust end, where du/dt has a kink: the FFT's band limit rings
    there, ~5e-6 of the peak (the module notes up to 7e-5 at such an extreme with a = 0)."""
    H = np.array([12.0, 40.0, 90.0])
    Uds = np.array([9.0, 10.0, 11.0])
    r = lateral(H, Uds, method=method, Y_v_gust=0.0, N_v_gust=0.0, history_H_m=[40.0])
    kv = Q * S * CYB_VT / U
    w = Uds * math.sqrt(RHO0 / RHO)
    assert r.gust_tas_mps == pytest.approx(w, rel=1e-14)
    assert r.peak_max == pytest.approx(abs(kv) * w, rel=2e-6)
    assert r.time_max_s == pytest.approx(H / U, abs=0.01 * r.time_step_s)
    assert np.all(np.abs(r.peak_min) <= 7e-5 * r.peak_max)
    T0 = 2 * H.max() / U
    assert r.record_s >= 1.25 * T0
    assert r.record_s < 1.2 * (1.25 * T0 + 17 * r.time_step_s)
    hist = r.histories[0]
    assert hist.t_s[0] < 0 and hist.t_s[-1] > 2 * 40.0 / U  # the whole gust
    scale = abs(kv) * w[1]
    assert np.abs(hist.response - abs(kv) * np.asarray(hist.gust_mps)).max() < 1e-9 * scale


# --------------------------------------------------------------------------------------
# The record
# --------------------------------------------------------------------------------------


def lateral_poles(d, U):
    """Roots of the flat-yaw characteristic polynomial s² − (Y_v + N_r)s + (Y_v N_r + U N_v)
    (Eq. 13: ω0β² = N_r Y_v + U N_v, 2ζβω0β = −(N_r + Y_v))."""
    return np.roots([1.0, -(d.Y_v + d.N_r), d.Y_v * d.N_r + U * d.N_v])


@pytest.mark.parametrize(
    ("d", "H_min"),
    [
        (LAT, 9.0),  # |p| ≈ 1.1 rad/s: the gust sets the step
        (LateralDerivatives(-0.2, 0.4, -0.4), 40.0),  # |p| ≈ 6.9: the pole sets it
        (LateralDerivatives(-0.05, 0.0015, -0.1), 300.0),  # |p| ≈ 0.43 < 1: the pole
    ],
)
def test_time_step_is_set_by_the_shortest_gust_or_the_fastest_pole(d, H_min):
    """dt = min(T0_min/samples_per_gust, 1/(64 |p|max)) (longitudinal_gust_response's
    record rule: samples over the shortest gust 2H/U and 64 steps per radian of the
    fastest pole), |p|max from the roots of the characteristic polynomial written here."""
    H = np.array([H_min, 1.5 * H_min, 3 * H_min])
    r = lateral(H, np.full(3, 10.0), d=d, decay_tolerance=1e-3)
    p_max = np.abs(lateral_poles(d, U)).max()
    by_gust, by_pole = 2 * H_min / U / 128, 1 / (64 * p_max)
    assert r.time_step_s == pytest.approx(min(by_gust, by_pole), rel=1e-12)


def test_min_record_s_lengthens_the_record_only():
    """min_record_s is a lower bound of the record (for convergence studies): the
    record is at least that long, the step and (the response having decayed) the peaks
    stay; the peaks to 1e-9 (the residual decay_tolerance 1e-10 of the short record)."""
    H, Uds = np.array([12.0, 40.0]), np.array([9.0, 10.0])
    base = lateral(H, Uds, decay_tolerance=1e-10)
    assert base.record_s < 100.0
    longer = lateral(H, Uds, decay_tolerance=1e-10, min_record_s=100.0)
    assert longer.record_s >= 100.0
    assert longer.record_s < 1.2 * (100.0 + longer.time_step_s)
    assert longer.time_step_s == base.time_step_s
    assert longer.peak_max == pytest.approx(base.peak_max, rel=1e-9)
    assert longer.peak_min == pytest.approx(base.peak_min, rel=1e-9)


# --------------------------------------------------------------------------------------
# Many conditions, histories
# --------------------------------------------------------------------------------------


def test_conditions_in_a_stack_equal_each_condition_alone():
    """_peaks of two conditions at once (different speeds, so different steps and record
    lengths; different damping; different grids, one padded with NaN) against each
    condition alone, the single-condition path of lateral_gust_response: the same step
    and record exactly,
    the same peaks to the FFT's rounding (1e-12). Again with a min_record_s between the
    two records: it lengthens only the shorter one."""
    Us, Yv, Nr = np.array([120.0, 70.0]), np.array([-0.2, -0.6]), np.array([-0.4, -0.9])
    model = tg._lateral_model(LateralDerivatives(Yv, 0.01, Nr), Us, RHO, C, 0.6,
                              0.5 * RHO * Us**2, S, B, CYB_VT, CYR_VT, size=2)  # fmt: skip
    H = np.array([[12.0, 30.0, 80.0], [20.0, 50.0, np.nan]])
    Uds = np.where(np.isfinite(H), 10.0, np.nan)

    def alone(i, **kw):
        Hi = H[i][np.isfinite(H[i])]
        return lateral_gust_response(
            LateralDerivatives(Yv[i], 0.01, Nr[i]), Us[i], RHO, C, 0.6, 0.5 * RHO * Us[i] ** 2,
            S, B, CYB_VT, CYR_VT, Hi, np.full(Hi.size, 10.0), **kw,
        )  # fmt: skip

    records = sorted(alone(i).record_s for i in range(2))
    for min_record_s in (0.0, math.sqrt(records[0] * records[1])):
        peaks, _ = tg._peaks(model, H, Uds, tg._Settings(min_record_s=min_record_s))
        for i in range(2):
            one = alone(i, min_record_s=min_record_s)
            m = one.H_m.size
            assert peaks.dt_min[i] == one.time_step_s
            assert peaks.record_max[i] == pytest.approx(one.record_s, rel=1e-15)
            assert peaks.peak_max[i, :m] == pytest.approx(one.peak_max, rel=1e-12)
            assert peaks.peak_min[i, :m] == pytest.approx(one.peak_min, rel=1e-12)
            assert peaks.time_min[i, :m] == pytest.approx(one.time_min_s, abs=1e-12)
        assert np.isnan(peaks.peak_max[1, 2])
        assert peaks.dt_min[0] != peaks.dt_min[1]
    assert min(peaks.record_max) >= min_record_s > records[0]


# the airplane of the design-value tests below, as tuned_gust_design_values takes it
DESIGN = dict(
    U=U, rho=RHO, c=C, b=B, q=Q, S=S, CY_beta_vt=CYB_VT, CY_r_vt=CYR_VT,
    a_vertical=0.6, a_lateral=0.8, U_ref_mps=17.07, F_g=1.0,
)  # fmt: skip


def test_condition_that_does_not_decay_is_nan_in_the_design_values():
    """Y_v = N_v = 0 with a gust term Y_v' = −0.2: v̇ = −U r + 0.2 u, ṙ = N_r r, the pole
    s = 0 of v is excited and seen (Y_VT ∝ v): the response to one gust never decays,
    so that condition is NaN; the other condition keeps its value, which is that of the
    single search (tuned_gust_response, the same grid and refinement), to 1e-12."""
    # Y_v = −0.0: the pole comes out as −0.0, σ = +0.0, the very edge of "not damped"
    lat = LateralDerivatives(np.array([-0.2, -0.0]), np.array([0.01, 0.0]), -0.4)
    v = tuned_gust_design_values(LON, lat, **DESIGN, Y_v_gust=-0.2)
    assert np.isnan(v.Y_vt_max_N[1]) and np.isnan(v.critical_H_lateral_m[1])
    single = tg.tuned_gust_response(LON, LAT, **DESIGN, Y_v_gust=-0.2)
    assert v.Y_vt_max_N[0] == pytest.approx(single.Y_vt_max_N, rel=1e-12)
    assert v.delta_n_max == pytest.approx([single.delta_n_max] * 2, rel=1e-12)


def test_design_values_of_conditions_none_of_which_decays_are_nan():
    """Every condition undamped (the lateral plane of the test above, alone): no pair is
    solved and each value is NaN, as the docstring says (this once raised: the runs of
    equal record length were built from an empty list)."""
    lat = LateralDerivatives(np.array([-0.0, -0.0]), np.array([0.0, 0.0]), -0.4)
    v = tuned_gust_design_values(LON, lat, **DESIGN, Y_v_gust=-0.2)
    assert np.isnan(v.Y_vt_max_N).all() and np.isnan(v.critical_H_lateral_m).all()
    single = tg.tuned_gust_response(LON, LAT, **DESIGN, Y_v_gust=-0.2)
    assert v.delta_n_max == pytest.approx([single.delta_n_max] * 2, rel=1e-12)


def test_history_keeps_every_step_and_the_decay():
    """A history shorter than 4001 points keeps the record's step (no thinning), and it
    runs past the gust until the response has decayed: 8/σ after the gust end leaves
    e^(−8) ≈ 3e-4 of the response; σ = ζβω0β = −(Y_v + N_r)/2 here (oscillatory pair,
    Eq. 15)."""
    d = LateralDerivatives(-1.0, 0.05, -1.0)  # a well damped mode: a short history
    r = lateral(np.array([40.0, 60.0]), np.array([9.0, 10.0]), d=d, history_H_m=[40.0])
    hist = r.histories[0]
    assert hist.t_s.size < 4001
    assert np.diff(hist.t_s) == pytest.approx(np.full(hist.t_s.size - 1, r.time_step_s))
    sigma = -(d.Y_v + d.N_r) / 2
    assert hist.t_s[-1] >= 2 * 40.0 / U + 8 / sigma - 2 * r.time_step_s
    assert abs(hist.response[-1]) < 1e-3 * np.abs(hist.response).max()


def test_tuned_gust_response_reports_the_single_plane_record():
    """tuned_gust_response on a given grid without refinement reports each plane's time
    step and record length as the single-plane solve does (the same rule), exactly."""
    H = np.array([12.0, 30.0, 80.0])
    res = tg.tuned_gust_response(
        LON, LAT, U=U, rho=RHO, c=C, b=B, q=Q, S=S, CY_beta_vt=CYB_VT, CY_r_vt=CYR_VT,
        a_vertical=0.6, a_lateral=0.0, U_ref_mps=17.07, F_g=1.0, H_m=H, refine=False,
    )  # fmt: skip
    alone = lateral(H, tg.design_gust_velocity(17.07, 1.0, H))
    assert res.lateral.record_s == pytest.approx(alone.record_s, rel=1e-15)
    assert res.lateral.time_step_s == alone.time_step_s
    assert res.lateral.peak_max == pytest.approx(alone.peak_max, rel=1e-12)
