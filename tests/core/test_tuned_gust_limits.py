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
    solve (unbatched) as the whole grid does (1e-4 of the peak). The gusts are 3 U_DS
    here and 2 U_DS in the FFT solve, its peaks scaled by 3/2 (the response is linear in
    U_ds): a row left unset, which holds whatever a freed buffer held (a solve of this
    test or of another with these gusts), cannot hold these values."""
    fft = tg.longitudinal_gust_response(LON, 120.0, 1.0, 1.6, 0.8, H, 2 * U_DS)
    monkeypatch.setattr(tg, "_BATCH_VALUES", 10)
    time = tg.longitudinal_gust_response(
        LON, 120.0, 1.0, 1.6, 0.8, H, 3 * U_DS, method="time"
    )  # fmt: skip
    assert 4 * tg._BATCH_VALUES // round(time.record_s / time.time_step_s) == 0  # 1 row
    for key in ("peak_max", "peak_min"):
        got, expected = getattr(time, key), 1.5 * getattr(fft, key)
        assert np.all(np.abs(got - expected) < 1.5e-4 * fft.peak_abs), key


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


def test_record_sizes_beyond_the_table_are_its_largest():
    """_fft_sizes: the smallest listed size of at least the samples asked for, exactly
    the largest for the largest (not the one below), and the largest beyond it (a
    record never solved, refused by the single run; without the clip, an IndexError)."""
    sizes = tg._FFT_SIZES
    assert sizes[-1] == 15 << 47 and sizes[-2] == 14 << 47
    assert tg._fft_sizes([sizes[-2], sizes[-2] + 1, sizes[-1]]).tolist() == [
        sizes[-2], sizes[-1], sizes[-1]
    ]  # fmt: skip
    assert tg._fft_sizes([sizes[-1] + 1, 1e300]).tolist() == [sizes[-1]] * 2


@pytest.mark.parametrize("method", ["fft", "time"])
def test_a_record_of_exactly_the_largest_size_is_solved(monkeypatch, method):
    """_MAX_RECORD_SAMPLES is the longest record solved, inclusive: made equal to the
    record this condition needs, the single run gives the same peaks; one sample less,
    it is refused. (The limit itself, 2^24, is too large to solve in a test.)"""
    base = tg.longitudinal_gust_response(LON, 120.0, 1.0, 1.6, 0.8, H, U_DS, method=method)
    n = round(base.record_s / base.time_step_s)
    monkeypatch.setattr(tg, "_MAX_RECORD_SAMPLES", n)
    same = tg.longitudinal_gust_response(LON, 120.0, 1.0, 1.6, 0.8, H, U_DS, method=method)
    assert np.array_equal(same.peak_abs, base.peak_abs)
    monkeypatch.setattr(tg, "_MAX_RECORD_SAMPLES", n - 1)
    with pytest.raises(ValueError, match=f"would need more than {n - 1} samples"):
        tg.longitudinal_gust_response(LON, 120.0, 1.0, 1.6, 0.8, H, U_DS, method=method)


def test_many_conditions_solve_a_record_of_exactly_the_largest_size(monkeypatch):
    """As above for the engine of many conditions (_peaks): with the limit equal to the
    record of the grid, every peak is computed; one sample less, none is (NaN)."""
    model = tg._longitudinal_model(LON, 120.0, 1.0, 1.6, 0.8)
    settings = tg._Settings()
    _, n, _ = tg._records(H[None, :], model, settings)
    monkeypatch.setattr(tg, "_MAX_RECORD_SAMPLES", int(n[0]))
    peaks, _ = tg._peaks(model, H[None, :], U_DS[None, :], settings)
    assert np.all(np.isfinite(peaks.peak_abs))
    monkeypatch.setattr(tg, "_MAX_RECORD_SAMPLES", int(n[0]) - 1)
    peaks, _ = tg._peaks(model, H[None, :], U_DS[None, :], settings)
    assert np.all(np.isnan(peaks.peak_abs))
