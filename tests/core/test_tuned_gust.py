r"""Response of the 2-DOF planes to the tuned 1−cos gusts of 25.341(a).

What each test pins, and where its expected values come from (never from the code under
test):

- FFT against state-space time integration over the regulatory H grid, paper sample and
  light single, both planes (two independent solutions of the same equations);
- convergence of the FFT peaks against 4× finer steps and a 1000× longer decay;
- long gusts → the quasi-steady response Δn ≈ K dw_g/dt, K the low-frequency asymptote of
  Eq. 12 / Eq. 15 derived here;
- short gusts with a = 0 → the sharp-edge bound ρUSC_Lα w_g/(2W) (the high-frequency
  asymptote of Eq. 12), and with U_ds in EAS the Pratt form ρ0 U_e S C_Lα U_ds/(2W) at any
  altitude;
- plunge only (M terms zero) → the analytic first-order-lag solution written here;
- the zero-phase filter against a direct Poisson-kernel quadrature of the 1−cos gust;
- refinement of the critical H against a brute-force dense scan; design values;
- overridden gust derivatives against the state space of gustreport.core.verification,
  conditions that differ only in U_ref against linearity (Δn ∝ U_ref), the record length
  against ln(1/decay_tolerance)/σ of Eq. 9 / Eq. 15, repeated gradients against a stable
  sort.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import time

import numpy as np
import pytest
from scipy import integrate

from gustreport.core import tuned_gust as tg
from gustreport.core.model import (
    LateralDerivatives,
    LongitudinalDerivatives,
    lateral_derivatives,
    longitudinal_derivatives,
)
from gustreport.core.tuned_gust import (
    attenuation_filter,
    design_gust_velocity,
    gust_gradient_grid,
    gust_spectrum,
    lateral_gust_response,
    longitudinal_gust_response,
    one_minus_cosine_gust,
    true_gust_velocity,
    tuned_gust_response,
)
from gustreport.core.verification import (
    lateral_state_space,
    longitudinal_state_space,
    simulate,
)

G = 9.80665
RHO0 = 1.225
FOOT = 0.3048
U_REF_SL = 56.0 * FOOT  # 25.341(a)(5)(i), sea level [m/s EAS]


class Case:
    """One flight condition in SI with the derivatives of Eqs. 5 and 13."""

    def __init__(self, name, *, U, rho, m, S, c, b, Iyy, Izz, coeffs, CYb_vt, CYr_vt, a):
        self.name, self.U, self.rho, self.m, self.S, self.c, self.b = name, U, rho, m, S, c, b
        self.q = 0.5 * rho * U**2
        self.CLa = coeffs["CL_alpha"]
        self.CYb_vt, self.CYr_vt, self.a = CYb_vt, CYr_vt, a
        self.lon = longitudinal_derivatives(
            self.q, S, c, m, Iyy, U, coeffs["CL_alpha"], coeffs["Cm_alpha"],
            coeffs["Cm_alphadot"], coeffs["Cm_q"],
        )  # fmt: skip
        self.lat = lateral_derivatives(
            rho, U, S, b, m, Izz, coeffs["CY_beta"], coeffs["Cn_beta"], coeffs["Cn_r"]
        )

    def longitudinal(self, H, U_ds, **kw):
        a = kw.pop("a", self.a)
        return longitudinal_gust_response(self.lon, self.U, self.rho, self.c, a, H, U_ds, **kw)

    def lateral(self, H, U_ds, **kw):
        a = kw.pop("a", self.a)
        return lateral_gust_response(
            self.lat, self.U, self.rho, self.c, a, self.q, self.S, self.b, self.CYb_vt,
            self.CYr_vt, H, U_ds, **kw,
        )  # fmt: skip


def paper_sample() -> Case:
    """The paper's Table 1 airplane (METHOD.md; cases/paper-sample.yaml)."""
    return Case(
        "paper-sample", U=244.0, rho=0.675, m=7880.0, S=31.8, c=2.6, b=13.6,
        Iyy=39600.0, Izz=69800.0,
        coeffs=dict(CL_alpha=5.17, Cm_alpha=-1.03, Cm_alphadot=-3.2, Cm_q=-6.8,
                    CY_beta=-0.7918, Cn_beta=0.11699, Cn_r=-0.14049),
        CYb_vt=-0.50539, CYr_vt=0.418, a=0.8,
    )  # fmt: skip


def utility_single() -> Case:
    """cases/utility-single-us.yaml: 2950 lbf, 140 kt TAS at 5,000 ft ISA."""
    lb, slugft2 = 0.45359237, 14.59390294 * FOOT**2
    h = 5000 * FOOT
    rho = 1.225 * ((288.15 - 0.0065 * h) / 288.15) ** 4.255876  # ISA troposphere
    return Case(
        "utility-single", U=140 * 1852 / 3600, rho=rho, m=2950 * lb, S=174 * FOOT**2,
        c=4.9 * FOOT, b=36 * FOOT, Iyy=1346 * slugft2, Izz=1967 * slugft2,
        coeffs=dict(CL_alpha=4.41, Cm_alpha=-0.613, Cm_alphadot=-7.27, Cm_q=-12.4,
                    CY_beta=-0.393, Cn_beta=0.0587, Cn_r=-0.0937),
        CYb_vt=-0.25, CYr_vt=0.214, a=0.8,
    )  # fmt: skip


CASES = {"paper-sample": paper_sample(), "utility-single": utility_single()}
GRID = gust_gradient_grid()  # 40 log-spaced H, 30 ft to 350 ft
U_DS = U_REF_SL * (GRID / (350 * FOOT)) ** (1 / 6)  # 25.341(a)(4), F_g = 1


def short_period_constants(d: LongitudinalDerivatives, U: float):
    """ω0, ζ, γ of Eq. 9, written out from the derivatives."""
    w0 = math.sqrt(d.Z_w * d.M_q - U * d.M_w)
    damping = d.M_q + d.Z_w + U * d.M_wdot
    return w0, -damping / (2 * w0), damping / d.Z_w


def flat_yaw_constants(d: LateralDerivatives, U: float):
    """ω0β, ζβ, γβ of Eq. 15, written out from the derivatives."""
    w0 = math.sqrt(d.N_r * d.Y_v + U * d.N_v)
    damping = d.N_r + d.Y_v
    return w0, -damping / (2 * w0), damping / d.Y_v


# --------------------------------------------------------------------------------------
# FFT against time integration; convergence
# --------------------------------------------------------------------------------------


@functools.cache
def both_methods(name: str, plane: str):
    """FFT and time integration over the grid (once per case and plane, in the test that
    needs it: a mutation run that stops at one test does not pay for the others)."""
    solve = getattr(CASES[name], plane)
    return solve(GRID, U_DS, method="fft"), solve(GRID, U_DS, method="time")


@pytest.mark.parametrize("name", list(CASES))
@pytest.mark.parametrize("plane", ["longitudinal", "lateral"])
def test_fft_and_time_integration_agree_over_the_grid(name, plane):
    case = CASES[name]
    fft_r, time_r = both_methods(name, plane)
    assert fft_r.method == "fft" and time_r.method == "time"
    assert fft_r.H_m.size == 40 and np.array_equal(fft_r.H_m, time_r.H_m)
    scale = fft_r.peak_abs
    # first-order-hold integration of a sampled gust vs the exact spectrum: ~1e-6 measured
    for key in ("peak_max", "peak_min", "peak_abs"):
        diff = np.abs(getattr(fft_r, key) - getattr(time_r, key)) / scale
        assert diff.max() < 1e-4, (case.name, plane, key, diff.max())
    assert np.abs(fft_r.time_max_s - time_r.time_max_s).max() < 2 * fft_r.time_step_s
    assert fft_r.critical_H_m == time_r.critical_H_m
    # a peak response exists and is not trivially zero or the gust itself
    assert np.all(fft_r.peak_max > 0) and np.all(fft_r.peak_min < 0)


@pytest.mark.parametrize("name", list(CASES))
def test_fft_peaks_are_converged(name):
    case = CASES[name]
    for solve in (case.longitudinal, case.lateral):
        base = solve(GRID, U_DS)
        fine = solve(
            GRID, U_DS, samples_per_gust=512, decay_tolerance=1e-10,
            min_record_s=2 * base.record_s,
        )  # fmt: skip
        assert fine.time_step_s < base.time_step_s / 3.9
        assert fine.record_s >= 2 * base.record_s
        for key in ("peak_max", "peak_min"):
            diff = np.abs(getattr(base, key) - getattr(fine, key)) / fine.peak_abs
            assert diff.max() < 2e-5, (name, key, diff.max())


def test_time_per_condition_is_reported(capsys):
    """Not a pass/fail on speed (shared machine): prints the cost of a 40-H condition."""
    for case in CASES.values():
        t0 = time.perf_counter()
        case.longitudinal(GRID, U_DS)
        case.lateral(GRID, U_DS)
        elapsed = time.perf_counter() - t0
        print(f"{case.name}: 40 H, both planes, FFT: {elapsed:.3f} s")
        assert elapsed < 30.0


# --------------------------------------------------------------------------------------
# Limits: long gust (quasi-steady), short gust (sharp edge), plunge only
# --------------------------------------------------------------------------------------


def test_long_gust_approaches_the_quasi_steady_response():
    r"""Δn → K dw_g/dt for H → ∞, K from the low-frequency asymptote of Eq. 12.

    Eq. 12: H_n(β) = (2ζω0/gγ)(−β² + i2ζ(1−1/γ)β)/(1 − β² + i2ζβ) ≈ iω·(2ζω0/gγ)·2ζ(1−1/γ)/ω0
    for β → 0, so Δn(t) ≈ K ẇ_g(t) with K = (2ζω0/gγ)·2ζ(1−1/γ)/ω0; for the 1−cos gust
    max|ẇ_g| = w_g πU/(2H). The next term is in quadrature (a cos beside a sin), so with
    a = 0 the ratio approaches 1 as 1/H²; with a > 0 the zero-phase factor e^(−τ|ω|)
    adds a first-order term.
    """
    for case in CASES.values():
        d, U = case.lon, case.U
        w0, z, g = short_period_constants(d, U)
        K = (2 * z * w0 / (G * g)) * 2 * z * (1 - 1 / g) / w0  # [g per m/s²]
        assert 2 * z * w0 / (G * g) == pytest.approx(
            case.rho * U * case.S * case.CLa / (2 * case.m * G), rel=1e-12
        )  # METHOD.md: 2ζω0/(gγ) = ρUSC_Lα/(2W)
        errors = {}
        for a in (0.0, case.a):
            H = np.array([2000.0, 4000.0, 8000.0])
            r = case.longitudinal(H, np.full(3, 10.0), a=a)
            quasi = K * r.gust_tas_mps * math.pi * U / (2 * H)
            errors[a] = np.abs(r.peak_abs / quasi - 1)
        e0 = errors[0.0]
        assert e0[-1] < 2e-3, (case.name, e0)
        assert 3.2 < e0[0] / e0[1] < 4.8 and 3.2 < e0[1] / e0[2] < 4.8  # ∝ 1/H²
        assert errors[case.a][-1] < 2e-3 and np.all(np.diff(errors[case.a]) < 0)


def test_long_lateral_gust_approaches_the_quasi_steady_tail_load():
    r"""Y_VT → K_Y dv_g/dt, K_Y = (qS(C_yβ)_VT/U)·C_2/ω0β from Eq. 15 at β → 0.

    C_2 = −2ζβ(1 − 1/γβ) + k0β (b/c̄)(C_yr/C_yβ)_VT [4(ζβ²/γβ)(1 − 1/γβ) − 1] (METHOD.md).
    The asymptote needs β ≪ |C_2|; for the light single |C_2| = 0.18 (the paper sample's
    0.04 would need gusts of tens of kilometres).
    """
    case = CASES["utility-single"]
    w0, z, g = flat_yaw_constants(case.lat, case.U)
    k0 = case.c * w0 / (2 * case.U)
    C2 = -2 * z * (1 - 1 / g) + k0 * (case.b / case.c) * (case.CYr_vt / case.CYb_vt) * (
        4 * (z**2 / g) * (1 - 1 / g) - 1
    )
    K = case.q * case.S * case.CYb_vt / case.U * C2 / w0  # [N per m/s²]
    H = np.array([2000.0, 4000.0, 8000.0])
    r = case.lateral(H, np.full(3, 10.0), a=0.0)
    err = np.abs(r.peak_abs / (abs(K) * r.gust_tas_mps * math.pi * case.U / (2 * H)) - 1)
    assert err[-1] < 2e-3, err
    assert 3.2 < err[0] / err[1] < 4.8 and 3.2 < err[1] / err[2] < 4.8


def test_short_gust_approaches_the_sharp_edge_bound():
    """a = 0: Δn_max → ρUSC_Lα w_g/(2W) as H → 0, from below, the error ∝ H.

    At t = 0+ of a step gust Eq. 5 gives ẇ = Z_w w_g (w, θ not yet changed), so
    Δn = −ẇ/g = (qSC_Lα/(mU)) w_g/g = ρUSC_Lα w_g/(2W), the high-frequency limit of Eq. 12.
    """
    for case in CASES.values():
        bound = case.rho * case.U * case.S * case.CLa / (2 * case.m * G)  # g per m/s TAS
        H = np.array([0.03, 0.1, 0.3, 1.0])  # ascending, as the results are ordered
        r = case.longitudinal(H, np.full(H.size, 10.0), a=0.0, decay_tolerance=1e-4)
        assert np.array_equal(r.H_m, H)
        ratio = r.peak_max / (bound * r.gust_tas_mps)
        assert np.all(ratio < 1) and np.all(np.diff(ratio) < 0)  # from below, monotone
        err = 1 - ratio
        assert err[0] < 1e-3, (case.name, err)
        assert err[3] / err[1] == pytest.approx(10.0, rel=0.1)  # ∝ H
        # the peak comes at the gust peak t = H/U
        assert r.time_max_s == pytest.approx(H / case.U, rel=0.05)
    # with unsteady lift (a > 0) the short gust is attenuated well below the bound
    case = CASES["paper-sample"]
    r = case.longitudinal([0.1], [10.0])
    bound = case.rho * case.U * case.S * case.CLa / (2 * case.m * G)
    assert r.peak_max[0] < 0.5 * bound * r.gust_tas_mps[0]


@pytest.mark.parametrize("altitude_density", [1.225, 0.9046, 0.675, 0.3639])
def test_equivalent_gust_gives_the_pratt_sharp_edge_load_at_any_altitude(altitude_density):
    """The same EAS gust and EAS speed give the same sharp-edge Δn at every altitude.

    Pratt form with K_g = 1 (14 CFR 23.341(c), SI): Δn = ρ0 U_de V_e a/(2 W/S), V_e and
    U_de in EAS. The dynamic model uses the true density and the true gust
    U_ds (ρ0/ρ)^½; both must agree. Without the EAS → TAS conversion of the gust the
    dynamic Δn would be off by (ρ/ρ0)^½ (18 % at 0.9 kg/m³).
    """
    paper = CASES["paper-sample"]
    V_e = 150.0  # m/s EAS
    rho = altitude_density
    U = V_e * math.sqrt(RHO0 / rho)
    coeffs = (5.17, -1.03, -3.2, -6.8)
    d = longitudinal_derivatives(0.5 * rho * U**2, paper.S, paper.c, paper.m, 39600.0, U, *coeffs)
    U_de = 15.0  # m/s EAS
    # the peak comes at t = H/U; the tail after so short a gust is ∝ H: a loose decay
    # tolerance costs nothing here and keeps the record short
    r = longitudinal_gust_response(d, U, rho, paper.c, 0.0, [0.05], [U_de], decay_tolerance=1e-4)
    pratt = RHO0 * U_de * V_e * paper.CLa / (2 * paper.m * G / paper.S)
    assert r.peak_max[0] / pratt == pytest.approx(1.0, abs=1e-3)
    assert r.gust_tas_mps[0] == pytest.approx(U_de * math.sqrt(RHO0 / rho), rel=1e-14)


def first_order_lag(t, lam, w, H, U):
    """Δn(t) of the plunge-only airplane (pitch locked, M terms zero), written out.

    ẇ = −λ(w + u) with λ = −Z_w, u = w/2 (1 − cos Ωt), Ω = πU/H, and Δn = −ẇ/g = λe/g with
    e = w + u; so ė = −λe + u̇: e is u̇ through a first-order lag,
    e(t) = (wΩ/2)[λ sin Ωt − Ω cos Ωt + Ω e^(−λt)]/(λ² + Ω²) for 0 ≤ t ≤ 2H/U and
    e(T0) e^(−λ(t − T0)) afterwards.
    """
    Om, T0 = math.pi * U / H, 2 * H / U
    amp = w * Om / 2 / (lam**2 + Om**2)
    inside = amp * (lam * np.sin(Om * t) - Om * np.cos(Om * t) + Om * np.exp(-lam * t))
    e_T0 = amp * (-Om + Om * math.exp(-lam * T0))
    after = e_T0 * np.exp(-lam * (t - T0))
    e = np.where(t < 0, 0.0, np.where(t <= T0, inside, after))
    return lam * e / G


@pytest.mark.parametrize("name", list(CASES))
@pytest.mark.parametrize("method", ["fft", "time"])
def test_plunge_only_is_a_first_order_lag(name, method):
    case = CASES[name]
    plunge = LongitudinalDerivatives(Z_w=case.lon.Z_w, M_w=0.0, M_wdot=0.0, M_q=0.0)
    H = np.array([9.144, 30.0, 106.68])  # 30 ft, ~100 ft, 350 ft
    r = longitudinal_gust_response(
        plunge, case.U, case.rho, case.c, 0.0, H, np.full(3, 10.0), method=method,
        history_H_m=[30.0],
    )  # fmt: skip
    lam = -case.lon.Z_w
    for j, Hj in enumerate(H):
        w = r.gust_tas_mps[j]
        T0 = 2 * Hj / case.U
        t = np.linspace(0, 3 * T0, 600_001)
        dn = first_order_lag(t, lam, w, Hj, case.U)
        assert r.peak_max[j] == pytest.approx(dn.max(), rel=1e-5)
        assert r.time_max_s[j] == pytest.approx(t[dn.argmax()], abs=2 * r.time_step_s)
        # the minimum lies next to the gust end, where du/dt has a kink: looser
        assert r.peak_min[j] == pytest.approx(dn.min(), rel=1e-3)
    hist = r.histories[0]
    exact = first_order_lag(hist.t_s, lam, w=10.0 * math.sqrt(RHO0 / case.rho), H=30.0, U=case.U)
    assert np.abs(hist.response - exact).max() < 1e-4 * np.abs(exact).max()
    # without pitch the response is a first-order lag: the pole at 0 is not excited, and
    # the plunge decay λ sets the record (no oscillation, no overshoot after the gust)
    after = hist.t_s > 2 * 30.0 / case.U
    assert np.all(np.diff(hist.response[after]) > -1e-12)  # monotone return to zero


# --------------------------------------------------------------------------------------
# The gust, the filter, the histories
# --------------------------------------------------------------------------------------


def test_gust_spectrum_is_the_fourier_transform_of_the_pulse():
    H, U, A = 40.0, 120.0, 3.0
    T0 = 2 * H / U
    for omega in (0.0, 1.7, math.pi * U / H, 2 * math.pi * U / H, 55.0):
        re = integrate.quad(
            lambda t, om=omega: one_minus_cosine_gust(U * t, H, A) * math.cos(om * t), 0, T0
        )[0]
        im = -integrate.quad(
            lambda t, om=omega: one_minus_cosine_gust(U * t, H, A) * math.sin(om * t), 0, T0
        )[0]
        assert complex(gust_spectrum(omega, H, U, A)) == pytest.approx(complex(re, im), abs=1e-12)


def test_zero_phase_filter_is_the_poisson_kernel_convolution():
    """The filtered gust of a history against τ/(π(τ² + t²)) ∗ w_g by quadrature.

    |φ| = e^(−τ|ω|), τ = a c̄/(4U), is the Fourier transform of the Poisson kernel; the
    convolution is non-causal: the filtered gust is positive before t = 0. The periodic
    record adds the 1/t² tails of the other periods, kept below 1e-5 of the gust.
    """
    case = CASES["utility-single"]
    H = 30.0
    r = case.longitudinal([H], [10.0], history_H_m=[H])
    hist = r.histories[0]
    tau = case.a * case.c / (4 * case.U)
    w = 10.0 * math.sqrt(RHO0 / case.rho)
    T0 = 2 * H / case.U

    def filtered(t):
        def f(s):
            kernel = tau / (math.pi * (tau**2 + (t - s) ** 2))
            return one_minus_cosine_gust(case.U * s, H, w) * kernel

        return integrate.quad(f, 0, T0, points=[t] if 0 < t < T0 else None, limit=200)[0]

    for t in (-0.05, -0.005, 0.0, 0.1 * T0, 0.5 * T0, T0, T0 + 0.01):
        j = int(np.argmin(np.abs(hist.t_s - t)))
        assert hist.gust_mps[j] == pytest.approx(filtered(hist.t_s[j]), abs=1.5e-5 * w)
    assert hist.gust_mps[hist.t_s < 0].max() > 1e-4 * w  # the precursor is there
    assert float(attenuation_filter(0.0, 0.8, 1.0, 50.0)) == 1.0


@pytest.mark.parametrize("plane", ["longitudinal", "lateral"])
def test_histories_drive_the_state_space_and_the_negative_gust_mirrors(plane):
    """A history's filtered gust, fed to the state space, gives its response; −gust gives −y."""
    case = CASES["utility-single"]
    H = GRID[20]
    r = getattr(case, plane)(GRID, U_DS, history_H_m=[H])
    hist = r.histories[0]
    assert hist.H_m == H and hist.U_ds_mps == pytest.approx(U_DS[20], rel=1e-12)
    assert hist.t_s[0] < 0 < hist.t_s[-1]
    dt = hist.t_s[1] - hist.t_s[0]  # the record's step, or a multiple (≤ 4001 points kept)
    assert dt / r.time_step_s == pytest.approx(round(dt / r.time_step_s), rel=1e-9)
    assert hist.t_s.size <= 4001
    if plane == "longitudinal":
        system = longitudinal_state_space(case.lon, case.U)
    else:
        system = lateral_state_space(
            case.lat, case.U, case.q, case.S, case.b, case.CYb_vt, case.CYr_vt
        )
    # the record before the window holds only the filter's tiny precursor: start at rest
    y = simulate(system, np.asarray(hist.gust_mps), dt)
    ym = simulate(system, -np.asarray(hist.gust_mps), dt)
    scale = np.abs(hist.response).max()
    assert np.abs(y - hist.response).max() < 2e-3 * scale
    assert np.abs(ym + hist.response).max() < 2e-3 * scale
    # the history holds the grid point's extremes
    assert hist.response.max() == pytest.approx(r.peak_max[20], rel=1e-4)
    assert hist.response.min() == pytest.approx(r.peak_min[20], rel=1e-4)


# --------------------------------------------------------------------------------------
# Both planes, refinement, design values
# --------------------------------------------------------------------------------------


def test_tuned_gust_response_refines_the_critical_gradient():
    case = CASES["utility-single"]
    kw = dict(
        U=case.U, rho=case.rho, c=case.c, b=case.b, q=case.q, S=case.S,
        CY_beta_vt=case.CYb_vt, CY_r_vt=case.CYr_vt, a_vertical=case.a, a_lateral=case.a,
        U_ref_mps=U_REF_SL, F_g=0.85,
    )  # fmt: skip
    res = tuned_gust_response(case.lon, case.lat, **kw, history_H_m=[350 * FOOT])
    plain = tuned_gust_response(case.lon, case.lat, **kw, refine=False)
    dense = np.geomspace(30 * FOOT, 350 * FOOT, 801)
    U_ds = design_gust_velocity(U_REF_SL, 0.85, dense)
    for plane in ("longitudinal", "lateral"):
        got, base = getattr(res, plane), getattr(plain, plane)
        assert base.H_m.size >= 40  # the default grid with its tuned clusters
        assert got.H_m.size > base.H_m.size  # refinement added points
        brute = getattr(case, plane)(dense, U_ds)
        assert got.design_value >= base.design_value
        assert got.design_value == pytest.approx(brute.design_value, rel=2e-6)
        assert got.critical_H_m == pytest.approx(brute.critical_H_m, rel=0.01)
        assert 30 * FOOT < got.critical_H_m < 350 * FOOT  # interior for this airplane
        assert got.U_ds_mps == pytest.approx(design_gust_velocity(U_REF_SL, 0.85, got.H_m))
        assert len(got.histories) == 1 and got.histories[0].H_m == pytest.approx(350 * FOOT)
    assert res.delta_n_max == res.longitudinal.design_value
    assert res.n_limit_pos == 1 + res.delta_n_max and res.n_limit_neg == 1 - res.delta_n_max
    assert res.Y_vt_max_N == res.lateral.design_value
    assert res.critical_H_lateral_m == res.lateral.critical_H_m
    # results are frozen
    with pytest.raises(ValueError):
        res.longitudinal.peak_abs[0] = 0.0


def test_critical_gradient_at_the_end_of_the_range_is_not_refined():
    case = CASES["paper-sample"]  # flat-yaw tuned gradient ~650 ft: Y_VT peaks at 350 ft
    res = tuned_gust_response(
        case.lon, case.lat, U=case.U, rho=case.rho, c=case.c, b=case.b, q=case.q, S=case.S,
        CY_beta_vt=case.CYb_vt, CY_r_vt=case.CYr_vt, a_vertical=0.8, a_lateral=0.8,
        U_ref_mps=U_REF_SL, F_g=1.0,
    )  # fmt: skip
    assert res.critical_H_lateral_m == pytest.approx(350 * FOOT, rel=1e-15)
    assert 30 * FOOT < res.critical_H_longitudinal_m < 350 * FOOT
    # longitudinal only
    lon_only = tuned_gust_response(
        case.lon, None, U=case.U, rho=case.rho, c=case.c, b=case.b, q=case.q, S=case.S,
        CY_beta_vt=None, CY_r_vt=None, a_vertical=0.8, a_lateral=0.8, U_ref_mps=U_REF_SL,
        F_g=1.0,
    )  # fmt: skip
    assert lon_only.lateral is None and lon_only.Y_vt_max_N is None
    assert lon_only.delta_n_max == pytest.approx(res.delta_n_max, rel=1e-12)


def test_gust_derivative_overrides_reach_the_response():
    case = CASES["paper-sample"]
    base = case.longitudinal(GRID[:3], U_DS[:3])
    same = case.longitudinal(GRID[:3], U_DS[:3], Z_w_gust=case.lon.Z_w, M_w_gust=case.lon.M_w)
    weaker = case.longitudinal(GRID[:3], U_DS[:3], Z_w_gust=0.5 * case.lon.Z_w)
    assert np.array_equal(base.peak_max, same.peak_max)
    assert np.all(weaker.peak_max < 0.75 * base.peak_max)
    t_weaker = case.longitudinal(GRID[:3], U_DS[:3], Z_w_gust=0.5 * case.lon.Z_w, method="time")
    assert t_weaker.peak_max == pytest.approx(weaker.peak_max, rel=1e-4)
    lat_w = case.lateral(GRID[:3], U_DS[:3], Y_v_gust=0.0, N_v_gust=0.5 * case.lat.N_v)
    lat_t = case.lateral(
        GRID[:3], U_DS[:3], Y_v_gust=0.0, N_v_gust=0.5 * case.lat.N_v, method="time"
    )
    assert lat_t.peak_abs == pytest.approx(lat_w.peak_abs, rel=1e-4)


def test_single_plane_results_describe_themselves():
    """Names, units, the critical index and the record of a single-plane result; gusts and
    histories below 1 m and below 1 m/s are valid inputs; two histories, each its own."""
    case = CASES["utility-single"]
    H, U_ds = np.array([0.5, 3.0, 9.0]), np.array([0.5, 6.0, 9.0])
    kw = dict(decay_tolerance=1e-3, history_H_m=[0.5, 9.0], history_U_ds_mps=[0.5, 9.0])
    for plane, quantity, unit in (("longitudinal", "delta_n", "g"), ("lateral", "Y_vt", "N")):
        r = getattr(case, plane)(H, U_ds, **kw)
        assert (r.plane, r.quantity, r.unit) == (plane, quantity, unit)
        assert r.critical_index == int(np.argmax(r.peak_abs)) and type(r.critical_index) is int
        assert r.critical_H_m == H[r.critical_index]
        samples = r.record_s / r.time_step_s  # a whole number of samples of the record
        assert samples == pytest.approx(round(samples), abs=1e-6) and 1000 < samples < 1e7
        assert r.time_step_s == pytest.approx(2 * 0.5 / case.U / 128, rel=1e-12)
        assert [h.H_m for h in r.histories] == [0.5, 9.0]
        for h, j in zip(r.histories, (0, 2), strict=True):  # each holds its own extremes
            assert h.U_ds_mps == U_ds[j]
            assert h.response.max() == pytest.approx(r.peak_max[j], rel=1e-3)


def test_design_gust_velocity_by_hand_and_its_refusals():
    """U_ds = U_ref F_g (H/350 ft)^(1/6), 25.341(a)(4): at H = 0.5 m too."""
    H = 0.5
    expected = 17.0 * 0.9 * (H / (350 * FOOT)) ** (1 / 6)
    assert float(design_gust_velocity(17.0, 0.9, H)) == pytest.approx(expected, rel=1e-15)
    for bad, name in (((-17.0, 0.9), "U_ref_mps"), ((17.0, 0.0), "F_g"), ((math.inf, 1.0),
                      "U_ref_mps")):  # fmt: skip
        with pytest.raises(ValueError, match=name):
            design_gust_velocity(*bad, 20.0)
    with pytest.raises(ValueError, match="H_m"):
        design_gust_velocity(17.0, 0.9, 0.0)


def test_input_errors():
    case = CASES["paper-sample"]
    with pytest.raises(ValueError, match="U_ds"):
        case.longitudinal([10.0], [0.0])
    with pytest.raises(ValueError, match="history_H_m must be finite and > 0"):
        case.longitudinal(GRID, U_DS, history_H_m=[-1.0])
    with pytest.raises(ValueError, match="method"):
        case.longitudinal(GRID, U_DS, method="euler")
    with pytest.raises(ValueError, match="H_m"):
        case.longitudinal([0.0], [10.0])
    with pytest.raises(ValueError, match="U_ds"):
        case.longitudinal([10.0], [-1.0])
    with pytest.raises(ValueError, match="rho"):
        longitudinal_gust_response(case.lon, case.U, 0.0, case.c, 0.8, [10.0], [10.0])
    unstable = LongitudinalDerivatives(Z_w=-1.7, M_w=+0.05, M_wdot=0.0, M_q=-1.5)  # ω0² < 0
    with pytest.raises(ValueError, match="not damped"):
        longitudinal_gust_response(unstable, 244.0, 0.675, 2.6, 0.8, [10.0], [10.0])
    with pytest.raises(ValueError, match="history_U_ds_mps"):
        case.longitudinal(GRID, U_DS, history_H_m=[500.0])
    with pytest.raises(ValueError):
        true_gust_velocity(10.0, -1.0)


def test_many_conditions_at_once_use_bounded_memory():
    """tuned_gust_design_values over conditions x H x frequency solves in batches of at
    most _BATCH_VALUES values: eight times the conditions need about the same peak memory
    (a search holding all conditions at once would need about eight times as much), and
    each condition's values do not depend on the others evaluated with it."""
    import tracemalloc

    def conditions(k: int):
        s = np.linspace(0.0, 1.0, k)
        return dict(
            lon=LongitudinalDerivatives(-1.6 - 0.4 * s, -0.05 - 0.03 * s, -0.003, -2.4),
            lat=LateralDerivatives(-0.2, 0.01 + 0.005 * s, -0.4),
            U=120.0 + 60.0 * s,
        )

    peaks, values = [], []
    for k in (2, 16):
        c = conditions(k)
        tracemalloc.start()
        v = tg.tuned_gust_design_values(
            c["lon"], c["lat"], U=c["U"], rho=1.0, c=1.6, b=11.0, q=7200.0, S=16.0,
            CY_beta_vt=-0.3, CY_r_vt=0.2, a_vertical=0.6, a_lateral=0.8, U_ref_mps=17.07,
            F_g=1.0,
        )  # fmt: skip
        peaks.append(tracemalloc.get_traced_memory()[1])
        tracemalloc.stop()
        values.append(v)
    assert peaks[1] < 1.5 * peaks[0], peaks
    assert peaks[1] < 40 * 16 * tg._BATCH_VALUES, peaks  # a few batches of complex values
    # the ends of the range are the same conditions in both calls
    for few, many in ((0, 0), (1, 15)):
        for key in ("delta_n_max", "Y_vt_max_N", "critical_H_longitudinal_m"):
            assert getattr(values[0], key)[few] == pytest.approx(
                getattr(values[1], key)[many], rel=1e-12
            ), key


def _tuned_kwargs(case: Case, **kw):
    return dict(
        U=case.U, rho=case.rho, c=case.c, b=case.b, q=case.q, S=case.S,
        CY_beta_vt=case.CYb_vt, CY_r_vt=case.CYr_vt, a_vertical=case.a, a_lateral=0.6,
        U_ref_mps=U_REF_SL, F_g=0.85,
    ) | kw  # fmt: skip


def test_tuned_gust_response_on_a_given_grid_is_the_two_single_plane_solves():
    """tuned_gust_response on an explicit grid (unsorted, refine=False) against the two
    single-plane solves driven by U_ds = U_ref F_g (H/H_ref)^k of 25.341(a)(4) written
    here, with non-default H_ref and k, the gust derivatives overridden, and a history
    outside the grid (its U_ds is the law's, not an interpolation on the grid)."""
    case = CASES["utility-single"]
    H = np.array([60.0, 12.0, 25.0, 40.0])
    H_ref, k = 90.0, 0.25
    gust = dict(Z_w_gust=0.9 * case.lon.Z_w, M_w_gust=1.1 * case.lon.M_w)
    lat_gust = dict(Y_v_gust=0.8 * case.lat.Y_v, N_v_gust=1.2 * case.lat.N_v)
    num = dict(samples_per_gust=100, decay_tolerance=1e-5)
    res = tuned_gust_response(
        case.lon, case.lat, **_tuned_kwargs(case), H_m=H, H_reference_m=H_ref, H_exponent=k,
        refine=False, history_H_m=[80.0], **gust, **lat_gust, **num,
    )  # fmt: skip
    Hs = np.sort(H)

    def U_ds(h):
        return U_REF_SL * 0.85 * (np.asarray(h) / H_ref) ** k

    lon = case.longitudinal(Hs, U_ds(Hs), history_H_m=[80.0], history_U_ds_mps=U_ds([80.0]),
                            **gust, **num)  # fmt: skip
    lat = case.lateral(Hs, U_ds(Hs), a=0.6, history_H_m=[80.0],
                       history_U_ds_mps=U_ds([80.0]), **lat_gust, **num)  # fmt: skip
    assert lon.record_s != case.longitudinal(Hs, U_ds(Hs)).record_s  # the settings matter
    assert res.U_ref_mps == U_REF_SL and res.F_g == 0.85
    for got, ref in ((res.longitudinal, lon), (res.lateral, lat)):
        assert got.method == "fft"
        assert np.array_equal(got.H_m, Hs)
        np.testing.assert_allclose(got.U_ds_mps, U_ds(Hs), rtol=1e-15)
        for field in dataclasses.fields(got):
            if field.name != "histories":
                x, y = getattr(got, field.name), getattr(ref, field.name)
                np.testing.assert_array_equal(x, y, field.name)
                assert type(x) is type(y), field.name
        assert len(got.histories) == 1
        (hg,), (hr,) = got.histories, ref.histories
        assert hg.H_m == 80.0 and hg.U_ds_mps == pytest.approx(float(U_ds(80.0)), rel=1e-15)
        np.testing.assert_array_equal(hg.response, hr.response)
    assert res.delta_n_max == lon.design_value
    assert res.n_limit_pos == 1.0 + lon.design_value
    assert res.n_limit_neg == 1.0 - lon.design_value
    assert res.critical_H_longitudinal_m == lon.critical_H_m
    assert res.Y_vt_max_N == lat.design_value and res.critical_H_lateral_m == lat.critical_H_m


def test_tuned_gust_response_defaults_refine_and_need_both_tail_derivatives():
    """By default the maximum is refined (9 gradients between its neighbours, twice), with
    128 samples over the shortest gust; the lateral plane needs both tail derivatives."""
    case = CASES["utility-single"]
    H = np.array([9.144, 11.0, 14.0, 25.0, 60.0])  # Δn peaks near 11.8 m (an interior grid point)
    res = tuned_gust_response(case.lon, None, **_tuned_kwargs(case), H_m=H)
    plain = tuned_gust_response(case.lon, None, **_tuned_kwargs(case), H_m=H, refine=False)
    assert plain.longitudinal.H_m.size == 5 and res.lateral is None and res.Y_vt_max_N is None
    assert res.longitudinal.H_m.size > 5 + 9  # two passes added points
    assert res.delta_n_max > plain.delta_n_max
    # the refined result keeps the finest step and the longest record of its solves
    assert res.longitudinal.time_step_s == plain.longitudinal.time_step_s
    assert res.longitudinal.record_s >= plain.longitudinal.record_s
    assert plain.longitudinal.time_step_s == pytest.approx(2 * 9.144 / case.U / 128, rel=1e-12)
    for missing in (dict(CY_beta_vt=None), dict(CY_r_vt=None)):
        with pytest.raises(ValueError, match="CY_beta_vt and CY_r_vt"):
            tuned_gust_response(case.lon, case.lat, **_tuned_kwargs(case, **missing), H_m=H)


def test_design_values_of_many_conditions_equal_the_single_condition_search():
    """tuned_gust_design_values over three conditions (the derivatives, speeds, densities,
    U_ref, F_g and gust derivatives differ) against tuned_gust_response for each alone,
    with a non-default H range, H_ref and exponent; the third condition's short period
    does not decay: NaN there, the others unaffected."""
    lon = LongitudinalDerivatives(np.array([-1.6, -2.0, -1.7]), np.array([-0.05, -0.08, 0.05]),
                                  -0.003, np.array([-2.4, -2.4, -1.5]))  # fmt: skip
    lat = LateralDerivatives(np.array([-0.2, -0.25, -0.2]), 0.01, np.array([-0.4, -0.5, -0.4]))
    vary = dict(U=np.array([120.0, 150.0, 120.0]), rho=np.array([1.0, 0.8, 1.0]),
                q=np.array([7200.0, 9000.0, 7200.0]), U_ref_mps=np.array([17.07, 15.0, 17.07]),
                F_g=np.array([1.0, 0.9, 1.0]), Z_w_gust=np.array([-1.5, -1.9, -1.5]),
                M_w_gust=np.array([-0.04, -0.09, 0.05]),
                N_v_gust=np.array([0.012, 0.011, 0.012]))  # fmt: skip
    fixed = dict(c=1.6, b=11.0, S=16.0, CY_beta_vt=-0.3, CY_r_vt=0.2, a_vertical=0.6,
                 a_lateral=0.8, H_range_m=(8.0, 90.0), H_reference_m=100.0,
                 H_exponent=0.2)  # fmt: skip
    v = tg.tuned_gust_design_values(lon, lat, **vary, **fixed)
    for i in range(2):
        one = {key: x[i] for key, x in vary.items()}
        r = tuned_gust_response(
            LongitudinalDerivatives(*(np.broadcast_to(x, 3)[i] for x in vars(lon).values())),
            LateralDerivatives(*(np.broadcast_to(x, 3)[i] for x in vars(lat).values())),
            **one, **fixed,
        )  # fmt: skip
        assert v.delta_n_max[i] == pytest.approx(r.delta_n_max, rel=1e-12)
        assert v.n_limit_pos[i] == pytest.approx(1 + r.delta_n_max, rel=1e-12)
        assert v.n_limit_neg[i] == pytest.approx(1 - r.delta_n_max, rel=1e-12)
        assert v.critical_H_longitudinal_m[i] == pytest.approx(r.critical_H_longitudinal_m,
                                                               rel=1e-12)  # fmt: skip
        assert v.Y_vt_max_N[i] == pytest.approx(r.Y_vt_max_N, rel=1e-12)
        assert v.critical_H_lateral_m[i] == pytest.approx(r.critical_H_lateral_m, rel=1e-12)
        assert v.gradients_longitudinal[i] == r.longitudinal.H_m.size
        assert v.gradients_lateral[i] == r.lateral.H_m.size
        assert 8.0 <= r.critical_H_longitudinal_m <= 90.0
    assert np.isnan(v.delta_n_max[2]) and np.isnan(v.critical_H_longitudinal_m[2])
    # one condition given by scalars only: arrays of one value
    one = {key: float(x[1]) for key, x in vary.items()}
    v1 = tg.tuned_gust_design_values(
        LongitudinalDerivatives(-2.0, -0.08, -0.003, -2.4), LateralDerivatives(-0.25, 0.01, -0.5),
        **one, **fixed,
    )  # fmt: skip
    assert v1.delta_n_max.shape == (1,)
    assert v1.delta_n_max[0] == pytest.approx(v.delta_n_max[1], rel=1e-12)
    assert v.Y_vt_max_N[2] == pytest.approx(v.Y_vt_max_N[0], rel=1e-12)  # same lateral plane


# --------------------------------------------------------------------------------------
# Gust derivatives, many conditions, record length, the order of the gradients
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize("plane", ["longitudinal", "lateral"])
def test_gust_derivatives_drive_the_state_space_of_the_verification(plane):
    """With every gust derivative overridden (M_w' = 1.5 M_w; Y_v' = 0.5 Y_v, N_v' = 1.5 N_v),
    the history's filtered gust fed to the state space built here by
    gustreport.core.verification with the same gust derivatives gives the history's
    response (2e-3, the first-order hold against the FFT, as above), and the time
    integration gives the FFT peaks (1e-4, as above)."""
    case = CASES["utility-single"]
    H = GRID[20]
    if plane == "longitudinal":
        gust = dict(M_w_gust=1.5 * case.lon.M_w)
        system = longitudinal_state_space(case.lon, case.U, **gust)
    else:
        gust = dict(Y_v_gust=0.5 * case.lat.Y_v, N_v_gust=1.5 * case.lat.N_v)
        system = lateral_state_space(
            case.lat, case.U, case.q, case.S, case.b, case.CYb_vt, case.CYr_vt, **gust
        )
    solve = getattr(case, plane)
    r = solve(GRID[18:23], U_DS[18:23], history_H_m=[H], **gust)
    hist = r.histories[0]
    y = simulate(system, np.asarray(hist.gust_mps), hist.t_s[1] - hist.t_s[0])
    scale = np.abs(hist.response).max()
    assert np.abs(y - hist.response).max() < 2e-3 * scale
    t = solve(GRID[18:23], U_DS[18:23], method="time", **gust)
    assert t.peak_abs == pytest.approx(r.peak_abs, rel=1e-4)


def _light_twin():
    """Derivatives and flight data of a light twin (those of the docstring of
    tuned_gust_design_values)."""
    lon = LongitudinalDerivatives(-1.6, -0.05, -0.003, -2.4)
    lat = LateralDerivatives(-0.2, 0.01, -0.4)
    kw = dict(U=120.0, rho=1.0, c=1.6, b=11.0, q=7200.0, S=16.0, CY_beta_vt=-0.3,
              CY_r_vt=0.2, a_vertical=0.6, a_lateral=0.8)  # fmt: skip
    return lon, lat, kw


def test_design_values_of_conditions_that_differ_only_in_U_ref_scale_with_it():
    """Two conditions that differ only in U_ref (every other argument a scalar): the system
    is linear and U_ds ∝ U_ref (25.341(a)(4)), so Δn_max and Y_VT,max scale with U_ref
    and the critical gradients are the same (1e-12: rounding); each equals the single
    condition's search with the same overridden Y_v' and decay tolerance (1e-12; on the
    grid, without refinement, for speed)."""
    lon, lat, kw = _light_twin()
    U_ref = np.array([17.07, 11.0])
    num = dict(Y_v_gust=-0.1, decay_tolerance=1e-4, F_g=0.9)
    v = tg.tuned_gust_design_values(lon, lat, **kw, U_ref_mps=U_ref, **num, refine=False)
    assert v.delta_n_max.shape == (2,)
    ratio = U_ref[1] / U_ref[0]
    assert v.delta_n_max[1] == pytest.approx(ratio * v.delta_n_max[0], rel=1e-12)
    assert v.Y_vt_max_N[1] == pytest.approx(ratio * v.Y_vt_max_N[0], rel=1e-12)
    assert v.critical_H_lateral_m[1] == pytest.approx(v.critical_H_lateral_m[0], rel=1e-12)
    one = tuned_gust_response(lon, lat, **kw, U_ref_mps=17.07, **num, refine=False)
    assert v.delta_n_max[0] == pytest.approx(one.delta_n_max, rel=1e-12)
    assert v.Y_vt_max_N[0] == pytest.approx(one.Y_vt_max_N, rel=1e-12)
    assert v.critical_H_longitudinal_m[0] == pytest.approx(one.critical_H_longitudinal_m, rel=1e-12)


def test_design_values_of_conditions_with_grids_of_different_widths():
    """Two speeds whose grids differ in size (at 120 m/s both tuned gradients lie in the
    range, at 40 m/s the flat-yaw one, πU/ω0β, does not): each condition equals its single
    search (1e-12; without refinement, for speed)."""
    lon, lat, kw = _light_twin()
    U = np.array([120.0, 40.0])
    kw = kw | dict(U=U, q=0.5 * U**2)
    v = tg.tuned_gust_design_values(lon, lat, **kw, U_ref_mps=17.07, F_g=1.0, refine=False)
    assert v.gradients_longitudinal[0] != v.gradients_longitudinal[1]
    for i in range(2):
        one = tuned_gust_response(lon, lat, **kw | dict(U=U[i], q=0.5 * U[i] ** 2),
                                  U_ref_mps=17.07, F_g=1.0, refine=False)  # fmt: skip
        assert v.delta_n_max[i] == pytest.approx(one.delta_n_max, rel=1e-12)
        assert v.Y_vt_max_N[i] == pytest.approx(one.Y_vt_max_N, rel=1e-12)


@pytest.mark.parametrize("plane", ["longitudinal", "lateral"])
def test_record_length_is_the_decay_of_the_slowest_mode_or_the_minimum_asked(plane):
    """A heavily damped airplane (Eq. 9 / Eq. 15, complex poles whose decay rate σ is
    written here from the characteristic equation, 40 1/s), a = 0, gusts of 30 and 40 ft:
    the record covers the gust and the decay to 1e-7, ln(1e7)/σ, with room (at most 1.5×
    that): below 1 s; with min_record_s = 3 s at least 3 s, and the peaks the same (1e-6:
    the periodic record has decayed to 1e-7 either way)."""
    U, H = 200.0, np.array([30 * FOOT, 40 * FOOT])
    U_ds = U_REF_SL * (H / (350 * FOOT)) ** (1 / 6)
    if plane == "longitudinal":
        d = LongitudinalDerivatives(Z_w=-40.0, M_w=-1.0, M_wdot=0.0, M_q=-40.0)
        damping, w0sq = d.M_q + d.Z_w + U * d.M_wdot, d.Z_w * d.M_q - U * d.M_w

        def solve(**kw):
            return longitudinal_gust_response(d, U, 1.0, 1.6, 0.0, H, U_ds, **kw)
    else:
        d = LateralDerivatives(Y_v=-40.0, N_v=1.0, N_r=-40.0)
        damping, w0sq = d.N_r + d.Y_v, d.N_r * d.Y_v + U * d.N_v

        def solve(**kw):
            return lateral_gust_response(
                d, U, 1.0, 1.6, 0.0, 7200.0, 16.0, 11.0, -0.3, 0.2, H, U_ds, **kw
            )

    # s² − damping s + ω0² = 0: complex roots, decay rate σ = −damping/2
    assert damping**2 < 4 * w0sq
    sigma = -damping / 2
    needed = 2 * H[-1] / U + math.log(1e7) / sigma
    r = solve()
    assert needed <= r.record_s <= 1.5 * needed < 1.0
    longer = solve(min_record_s=3.0)
    assert longer.record_s >= 3.0
    assert longer.peak_abs == pytest.approx(r.peak_abs, rel=1e-6)


def test_gradients_given_twice_keep_their_order():
    """Gradients given unsorted, some several times with different U_ds: each (H, U_ds)
    pair stays together, sorted by H with equal H in the order given (a stable sort,
    written here with Python's sorted); the peak per unit U_ds is the same for equal H
    (linearity, 1e-12)."""
    case = CASES["utility-single"]
    H = np.array([20.0, 10.0, 20.0, 20.0, 10.0, 15.0] * 4)
    U_ds = np.linspace(5.0, 16.5, H.size)
    r = case.longitudinal(H, U_ds)
    pairs = sorted(zip(H.tolist(), U_ds.tolist(), strict=True), key=lambda p: p[0])
    assert r.H_m.tolist() == [p[0] for p in pairs]
    assert r.U_ds_mps.tolist() == [p[1] for p in pairs]
    per_unit = r.peak_max / r.U_ds_mps
    for h in (10.0, 15.0, 20.0):
        same = per_unit[r.H_m == h]
        assert same == pytest.approx(np.full(same.size, same[0]), rel=1e-12)
