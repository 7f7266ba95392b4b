"""The tuned-gust solver at the limits of its memory: the time integration split into
batches of rows, and a condition whose record would be too long for the solver among
conditions that are solved.

The expected values come from another path each time: the FFT solve for the time
integration (they agree to about 1e-6, test_tuned_gust.py), and each condition's own
single run for the design values of many conditions.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from gustreport.core import tuned_gust as tg
from gustreport.core.model import LateralDerivatives, LongitudinalDerivatives

LON = LongitudinalDerivatives(Z_w=-1.6, M_w=-0.05, M_wdot=-0.003, M_q=-2.4)
LAT = LateralDerivatives(Y_v=-0.2, N_v=0.01, N_r=-0.4)
H = np.array([12.0, 30.0, 55.0, 80.0, 106.0])  # gradients [m]
U_DS = 15.0 * (H / 106.68) ** (1 / 6)  # 25.341(a)(4) shape, U_ref 15 m/s EAS


def test_time_integration_in_batches_of_one_row_solves_every_row(monkeypatch):
    """_solve_time integrates 4·_BATCH_VALUES/n rows at a time. With _BATCH_VALUES made
    small every gradient is a batch of its own (1 row), the path a record of millions of
    samples takes: each of the five rows must still be solved, and agree with the FFT
    solve (computed first, unbatched) as the whole grid does (1e-4 of the peak)."""
    fft = tg.longitudinal_gust_response(LON, 120.0, 1.0, 1.6, 0.8, H, U_DS)
    monkeypatch.setattr(tg, "_BATCH_VALUES", 10)
    time = tg.longitudinal_gust_response(LON, 120.0, 1.0, 1.6, 0.8, H, U_DS, method="time")
    assert 4 * tg._BATCH_VALUES // round(time.record_s / time.time_step_s) == 0  # 1 row
    for key in ("peak_max", "peak_min"):
        got, expected = getattr(time, key), getattr(fft, key)
        assert np.all(np.abs(got - expected) < 1e-4 * fft.peak_abs), key


def test_a_condition_whose_record_is_too_long_is_nan_and_the_others_are_solved():
    """Of three conditions, the second has M_q = −1e5 1/s: a pole near −1e5 1/s beside
    one near −1.6 1/s, a record of about 6.4e7 samples (by hand in
    test_core_messages_tuned_gust.py), more than _MAX_RECORD_SAMPLES = 2^24. Its
    longitudinal values are NaN, as for a mode that does not decay (the single run
    says why); its lateral values, and the other two conditions, are those of their own
    single-condition runs, to the FFT's rounding."""
    M_q = np.array([-2.4, -1e5, -3.0])
    lon = dataclasses.replace(LON, M_q=M_q)
    flight = dict(
        U=120.0, rho=1.0, c=1.6, b=11.0, q=7200.0, S=16.0, CY_beta_vt=-0.3, CY_r_vt=0.2,
        a_vertical=0.6, a_lateral=0.8, U_ref_mps=17.07, F_g=1.0,
    )  # fmt: skip
    many = tg.tuned_gust_design_values(lon, LAT, **flight)
    assert np.isnan(many.delta_n_max[1]) and np.isnan(many.critical_H_longitudinal_m[1])
    for i in (0, 2):
        alone = tg.tuned_gust_design_values(dataclasses.replace(LON, M_q=M_q[i]), LAT, **flight)
        assert many.delta_n_max[i] == pytest.approx(alone.delta_n_max[0], rel=1e-12)
        assert many.critical_H_longitudinal_m[i] == alone.critical_H_longitudinal_m[0]
    alone = tg.tuned_gust_design_values(LON, LAT, **flight)
    assert many.Y_vt_max_N == pytest.approx(np.full(3, alone.Y_vt_max_N[0]), rel=1e-12)
