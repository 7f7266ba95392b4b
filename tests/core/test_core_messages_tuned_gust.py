"""The refusals of the tuned gust of 25.341(a) (core/tuned_gust.py) written out in full,
as the user reads them, like tests/core/test_core_messages.py: a message that loses its
text, its value or the right conversion of a number in it fails. Altitudes and
gradients in feet are converted by hand (1 ft = 0.3048 m)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from gustreport.core import tuned_gust as tg
from gustreport.core.constants import FT
from gustreport.core.design import FlightProfile
from gustreport.core.model import LateralDerivatives, LongitudinalDerivatives
from gustreport.regulations import load_tuned_gust_basis
from tests.core.test_core_messages import refused

CITED = "14 CFR 25.341(a)(5)(i) (Amdt. 25-141); CS 25.341(a)(5)(i)"
LON = LongitudinalDerivatives(Z_w=-1.6, M_w=-0.05, M_wdot=-0.003, M_q=-2.4)
# Z_w = -1.7, M_w = +0.05, M_q = -1.5 at U = 200 m/s: s^2 + 3.2 s + (2.55 - 10) = 0 of
# Eq. (5) has the root (-3.2 + sqrt(3.2^2 + 4 * 7.45)) / 2 = 1.564 1/s, not damped
UNSTABLE = LongitudinalDerivatives(Z_w=-1.7, M_w=0.05, M_wdot=0.0, M_q=-1.5)
NOT_DAMPED = (
    "the mode with pole 1.564 1/s is not damped: the response to a single gust does not decay"
)


@pytest.fixture(scope="module")
def basis():
    return load_tuned_gust_basis("far25-341a")


def test_a_basis_names_its_bad_breakpoint_or_range(basis):
    """U_ref > 0 and finite, status V/C/R, >= 2 breakpoints, 0 < H_min < H_max."""
    point = basis.breakpoints[0]
    assert refused(dataclasses.replace, point, status="X") == (
        "status must be one of ('V', 'C', 'R'), got 'X'"
    )
    assert refused(dataclasses.replace, point, U_ref_mps=float("nan")) == (
        f"breakpoint values must be finite ({CITED})"
    )
    assert refused(dataclasses.replace, point, U_ref_mps=0.0) == (
        f"U_ref must be > 0, got 0.0 ({CITED})"
    )
    assert refused(dataclasses.replace, basis, breakpoints=basis.breakpoints[:1]) == (
        "far25-341a: needs >= 2 breakpoints with ascending altitude"
    )
    assert refused(dataclasses.replace, basis, H_min_m=basis.H_max_m) == (
        "far25-341a: needs 0 < H_min < H_max"
    )
    assert refused(dataclasses.replace, basis, gust_shape_status="X") == (
        "far25-341a: gust shape status 'X'"
    )


def test_the_intensity_names_the_altitude_and_gradients_in_metres_and_feet(basis):
    """61,000 ft = 18,592.8 m is above the U_ref table of 25.341(a)(5)(i), which ends at
    60,000 ft (the table cut to start at 15,000 ft shows its first altitude); 5 m is below
    the 30 ft (9.144 m) of 25.341(a)(3)."""
    assert refused(tg.reference_gust_velocity, basis, "VC", float("nan")) == (
        "altitude_m must be finite, got nan"
    )
    assert refused(tg.reference_gust_velocity, basis, "VC", 61_000 * FT) == (
        "altitude 18592.8 m (61000 ft) is outside the U_ref table of far25-341a (0 ft to 60000 ft)"
    )
    from_15000_ft = dataclasses.replace(basis, breakpoints=basis.breakpoints[1:])
    assert refused(tg.reference_gust_velocity, from_15000_ft, "VC", 0.0) == (
        "altitude 0.0 m (0 ft) is outside the U_ref table of far25-341a (15000 ft to 60000 ft)"
    )
    assert refused(tg.tuned_gust_flight_profile_factor, basis, FlightProfile(F_g=0.8), 0.0) == (
        "the tuned gust of 25.341(a)(6) needs Z_mo (maximum operating altitude): F_g rises "
        "linearly from its sea-level value to 1.0 at Z_mo"
    )
    profile = FlightProfile(F_g=0.8, Z_mo_m=1e4)
    assert refused(tg.tuned_gust_intensity, basis, "VC", 0.0, profile, [[10.0]]) == (
        "H_m must be a non-empty one-dimensional array"
    )
    assert refused(tg.tuned_gust_intensity, basis, "VC", 0.0, profile, [5.0, 50.0]) == (
        "H_m must lie within 30 ft to 350 ft (25.341(a)(3)), got 5.000 m to 50.000 m"
    )


def test_the_gust_helpers_name_the_value_they_need():
    """H, U_ref, F_g, U, ω, ρ, c and the grid's ends and size as each helper documents."""
    assert refused(tg.design_gust_velocity, 17.0, 1.0, [0.0]) == "H_m must be finite and > 0"
    assert refused(tg.design_gust_velocity, -17.0, 1.0, [10.0]) == (
        "U_ref_mps must be finite and > 0, got -17.0"
    )
    assert refused(tg.design_gust_velocity, 17.0, np.nan, [10.0]) == (
        "F_g must be finite and > 0, got nan"
    )
    assert refused(tg.tuned_gradient, 0.0, 1.0) == "U_mps and omega_rad_s must be > 0"
    assert refused(tg.gradient_grids, 10.0, 5.0, [[np.nan]]) == "need 0 < H_min_m < H_max_m"
    assert refused(tg.gradient_grids, 5.0, 10.0, [[np.nan]], points=1) == "points must be >= 2"
    assert refused(tg.true_gust_velocity, 10.0, 0.0) == (
        "rho must be finite and > 0, got array(0.)"
    )
    assert refused(tg.attenuation_filter, 1.0, -1.0, 1.0, 1.0) == "need a >= 0, c > 0 and U > 0"


def test_a_plane_response_names_the_bad_input():
    """Each input check of longitudinal_gust_response, and a mode that does not decay."""

    def response(H=(50.0,), U_ds=15.0, U=200.0, rho=1.0, a=0.8, d=LON, **kwargs):
        return refused(tg.longitudinal_gust_response, d, U, rho, 3.0, a, H, U_ds, **kwargs)

    assert response(method="x") == "method must be one of ('fft', 'time'), got 'x'"
    assert response(H=()) == "H_m must be non-empty, finite and > 0"
    assert response(U_ds=0.0) == "U_ds_mps must be finite and > 0"
    assert response(history_H_m=[-1.0]) == "history_H_m must be finite and > 0"
    assert response(history_H_m=[60.0]) == "history_H_m outside the grid needs history_U_ds_mps"
    assert response(samples_per_gust=8) == "samples_per_gust must be >= 16"
    assert response(decay_tolerance=1.0) == "decay_tolerance must be in (0, 1)"
    assert response(U=0.0) == "U must be finite and > 0, got array([0.])"
    assert response(rho=-1.0) == "rho must be finite and > 0, got array([-1.])"
    assert response(a=-0.8) == "a must be finite and >= 0, got -0.8"
    assert response(U=[[200.0]]) == (
        "condition values must be numbers or one-dimensional arrays, got (1, 1)"
    )
    assert response(d=UNSTABLE) == NOT_DAMPED


def test_the_tuned_gust_response_needs_the_tail_and_a_damped_mode():
    """The lateral plane needs the tail's side-force derivatives; the unstable short
    period of UNSTABLE (pole 1.564 1/s by hand, above) is refused before any solve."""
    flight = dict(U=200.0, rho=1.0, c=3.0, b=30.0, q=2e4, S=100.0, a_vertical=0.8,
                  a_lateral=0.8, U_ref_mps=17.0, F_g=1.0)  # fmt: skip
    lat = LateralDerivatives(Y_v=-0.2, N_v=0.01, N_r=-0.4)
    assert (
        refused(tg.tuned_gust_response, LON, lat, CY_beta_vt=None, CY_r_vt=0.1, **flight)
        == "the lateral plane needs CY_beta_vt and CY_r_vt"
    )
    assert (
        refused(tg.tuned_gust_response, UNSTABLE, None, CY_beta_vt=None, CY_r_vt=None, **flight)
        == NOT_DAMPED
    )


def test_a_derivative_that_is_not_finite_or_too_large_is_named_before_any_solve():
    """A NaN or infinite derivative is named with its value; a finite one too large for
    floating point gives a state space (M_ẇ U = 1e307 × 200 overflows in A) or a
    response (gust derivatives 1e300: the frequency response overflows) that is not
    finite, refused by both methods, never NaN peaks or a linear-algebra error."""

    def lon(d=LON, method="fft", **kwargs):
        return refused(
            tg.longitudinal_gust_response, d, 200.0, 1.0, 3.0, 0.8, [50.0], 15.0,
            method=method, **kwargs,
        )  # fmt: skip

    assert lon(Z_w_gust=np.inf) == "Z_w_gust must be finite, got inf"
    assert lon(M_w_gust=-np.inf, method="time") == "M_w_gust must be finite, got -inf"
    assert lon(dataclasses.replace(LON, Z_w=np.nan)) == "Z_w must be finite, got nan"
    overflow = dataclasses.replace(LON, M_wdot=1e307)
    too_large = "is not finite: its derivatives are too large for floating point"
    assert lon(overflow) == f"the longitudinal state space {too_large}"
    for method in ("fft", "time"):
        assert lon(Z_w_gust=1e300, M_w_gust=1e300, method=method) == (
            f"the longitudinal response {too_large}"
        )
    lat = LateralDerivatives(Y_v=-0.2, N_v=0.01, N_r=-0.4)
    assert refused(
        tg.lateral_gust_response, lat, 200.0, 1.0, 3.0, 0.8, 2e4, 100.0, 30.0, -0.3, 0.1,
        [50.0], 15.0, N_v_gust=np.nan,
    ) == "N_v_gust must be finite, got nan"  # fmt: skip


def test_a_record_too_long_for_the_solver_is_refused_with_its_modes():
    """M_q = −1e5 1/s: Eq. (5)'s poles are the roots of s² + 100001.9 s + 160005.0 (sum
    Z_w + M_q + U M_ẇ = −1.6 − 1e5 − 0.3, product Z_w (M_q + U M_ẇ) − U (M_w + M_ẇ Z_w)
    = 160000.48 + 4.52), about −1e5 and −160005.0/100001.9 = −1.600 1/s. A time step of
    1/(64 × 1e5) = 1.5625e-7 s over ln(1e7)/1.6 = 10 s of decay is 6.4e7 samples, more
    than 2^24 = 16777216: refused by both methods."""
    stiff = dataclasses.replace(LON, M_q=-1e5)
    for method in ("fft", "time"):
        assert refused(
            tg.longitudinal_gust_response, stiff, 200.0, 1.0, 3.0, 0.8, [50.0], 15.0,
            method=method,
        ) == (
            "the longitudinal record would need more than 16777216 samples (time step "
            "1.56e-07 s for the fastest pole, 1e+05 1/s, record for the slowest decay, "
            "1.6 1/s): the modes are too far apart for the tuned-gust solver"
        )  # fmt: skip
