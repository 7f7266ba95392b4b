"""Inputs of the tuned discrete gust (25.341(a)): the regulation's small formulas by hand,
the U_ref table at and just outside its ends, the sources cited, and what is refused.

Expected values are the regulation's text (REGULATIONS.md, in feet and ft/s EAS, converted
here) or hand formulas written here; none comes from the code under test.
"""

from __future__ import annotations

import dataclasses
import math

import mpmath
import numpy as np
import pytest

from gustreport.core import tuned_gust as tg
from gustreport.core.design import FlightProfile
from gustreport.core.discrete import SourcedValue
from gustreport.core.model import LateralDerivatives, LongitudinalDerivatives
from gustreport.core.tuned_gust import (
    ReferenceGustBreakpoint,
    attenuation_filter,
    gust_spectrum,
    lateral_gust_response,
    longitudinal_gust_response,
    reference_gust_velocity,
    true_gust_velocity,
    tuned_gradient,
    tuned_gust_flight_profile_factor,
    tuned_gust_intensity,
)
from gustreport.regulations import load_tuned_gust_basis

FOOT = 0.3048  # exact
RHO0 = 1.225  # kg/m³, ISA sea level
LON = LongitudinalDerivatives(Z_w=-1.6, M_w=-0.05, M_wdot=-0.003, M_q=-2.4)
LAT = LateralDerivatives(Y_v=-0.2, N_v=0.01, N_r=-0.4)


def _basis():
    return load_tuned_gust_basis("far25-341a")


def _custom_basis():
    """A basis of three made-up breakpoints that do not start at sea level, each with its
    own source, to see which rows a value and its citation come from."""
    rows = (
        ReferenceGustBreakpoint(1000.0, 7.7, "row A", "V"),
        ReferenceGustBreakpoint(3000.0, 5.0, "row B", "C"),
        ReferenceGustBreakpoint(5000.0, 1.1, "row C", "R"),
    )
    return dataclasses.replace(_basis(), breakpoints=rows)


# --------------------------------------------------------------------------------------
# Small formulas by hand
# --------------------------------------------------------------------------------------


def test_true_gust_velocity_is_the_eas_to_tas_conversion():
    """U_TAS = U_EAS (ρ0/ρ)^½ (module docstring, "EAS and TAS"): 56 ft/s EAS at the ISA
    densities of 20,000 ft (0.6527 kg/m³) and at ρ0/4 (twice the EAS), a float and an
    array of densities; tolerance: rounding only."""
    U_eas = 56.0 * FOOT
    assert float(true_gust_velocity(U_eas, 0.6527)) == pytest.approx(
        U_eas * math.sqrt(1.225 / 0.6527), rel=1e-15
    )
    got = true_gust_velocity(U_eas, np.array([RHO0, RHO0 / 4]))
    assert got == pytest.approx([U_eas, 2 * U_eas], rel=1e-15)
    for bad in (0.0, -1.0, math.nan, math.inf):
        with pytest.raises(ValueError, match="rho must be finite and > 0"):
            true_gust_velocity(U_eas, bad)


def test_tuned_gradient_is_pi_U_over_omega_and_refuses_zero():
    """H = πU/ω (half the gust lasts half the natural period π/ω), by hand for U and ω
    below and above 1; U or ω zero or negative refused."""
    assert tuned_gradient(100.0, 2.0) == pytest.approx(50.0 * math.pi, rel=1e-15)
    assert tuned_gradient(0.5, 0.25) == pytest.approx(2.0 * math.pi, rel=1e-15)
    for U, omega in ((0.0, 1.0), (1.0, 0.0), (-1.0, 1.0), (1.0, -2.0)):
        with pytest.raises(ValueError, match="must be > 0"):
            tuned_gradient(U, omega)


def test_attenuation_filter_is_eq17_and_refuses_bad_arguments():
    """|φ| = e^(−ak/2), k = ωc̄/(2U) (Eq. 17, zero phase) by hand at U = 0.5 m/s and at a
    negative frequency (even in ω); a < 0, c̄ ≤ 0 and U ≤ 0 refused."""
    a, c, U = 0.8, 2.0, 0.5
    for omega in (0.1, -0.1):
        k = abs(omega) * c / (2 * U)
        assert float(attenuation_filter(omega, a, c, U)) == pytest.approx(
            math.exp(-a * k / 2), rel=1e-15
        )
    for args in ((-0.1, c, U), (a, 0.0, U), (a, -1.0, U), (a, c, 0.0), (a, c, -5.0)):
        with pytest.raises(ValueError, match="need a >= 0, c > 0 and U > 0"):
            attenuation_filter(1.0, *args)


def test_gust_spectrum_broadcasts_and_delays():
    """W(ω) of the 1−cos gust (the closed form of the module docstring, written here) for
    an array of frequencies with one H, an array of H at one frequency, and a gust that
    starts at t = 0.3 s: W e^(−iω·0.3)."""
    U, A = 120.0, 3.0

    def W(omega, H, delay=0.0):
        x = omega * H / U
        ratio = np.sin(x) / (x * (1 - x**2 / np.pi**2))
        return A * H / U * np.exp(-1j * (x + omega * delay)) * ratio

    omega = np.array([0.7, 1.7, 5.0, 55.0])
    np.testing.assert_allclose(gust_spectrum(omega, 40.0, U, A), W(omega, 40.0), rtol=1e-13)
    H = np.array([10.0, 40.0, 90.0])
    np.testing.assert_allclose(gust_spectrum(1.7, H, U, A), W(1.7, H), rtol=1e-13)
    np.testing.assert_allclose(
        gust_spectrum(omega, 40.0, U, A, delay_s=0.3), W(omega, 40.0, 0.3), rtol=1e-13
    )


def test_gust_spectrum_next_to_its_removable_singularity():
    """At x = ωH/U = π(1 + 3e-10), next to the removable singularity x = π, W against the
    fraction sin x/(x(1 − x²/π²)) evaluated with 40 digits (mpmath, written here): the
    limit ½ is used there; computed by the fraction in floats it would lose 7 digits.
    Tolerance 1e-9 relative: the limit differs from the fraction by O(x − π)."""
    H, U, A = 40.0, 120.0, 3.0
    for x in (math.pi * (1 + 3e-10), math.pi * (1 - 3e-10), 1.5e-9):
        omega = x * U / H
        with mpmath.workdps(40):
            xm = mpmath.mpf(omega) * H / U
            ratio = mpmath.sin(xm) / (xm * (1 - (xm / mpmath.pi) ** 2))
            exact = A * H / U * complex(ratio * mpmath.exp(-1j * xm))
        assert complex(gust_spectrum(omega, H, U, A)) == pytest.approx(exact, rel=1e-9)


def test_gust_lines_next_to_the_removable_singularity():
    """The gust's lines W_k/i of the periodic record (_gust_lines) where line 7 falls at
    x = π(1 ± 4e-10): against A H/U e^(−ix) sin x/(x(1 − x²/π²))/i with 40 digits
    (mpmath, written here). There the limit ½ of the fraction is used, exact to O(x − π):
    6e-10 measured, tolerance 1.5e-9 (the fraction in floats would lose 7 digits, the
    phase e^(+ix) would be 2.5e-9 off)."""
    k, scale = 7, 2.5
    for eps in (4e-10, -4e-10):
        theta = math.pi * (1 + eps) / k
        W = tg._gust_lines(np.array([theta]), np.array([scale]), 40)[0]
        with mpmath.workdps(40):
            x = mpmath.mpf(k * theta)
            exact = complex(
                scale * mpmath.exp(-1j * x) * mpmath.sin(x) / (x * (1 - (x / mpmath.pi) ** 2)) / 1j
            )
        assert abs(W[k] - exact) < 1.5e-9 * abs(exact)
        assert W[0] == pytest.approx(-1j * scale, rel=1e-15)  # x = 0: A H/U, divided by i


# --------------------------------------------------------------------------------------
# The U_ref table at and just outside its ends; the sources cited
# --------------------------------------------------------------------------------------


def test_reference_gust_velocity_at_the_ends_of_the_table():
    """Within 1e-9 of the table's span outside an end (the end altitude given in metres
    with rounding), U_ref is the end value of 25.341(a)(5)(i) exactly (56 ft/s EAS at sea
    level, 20.86 ft/s EAS at 60,000 ft), not extrapolated; beyond, refused."""
    basis = _basis()
    span = 60000 * FOOT
    assert reference_gust_velocity(basis, "VC", 0.0) == 56.0 * FOOT
    assert reference_gust_velocity(basis, "VC", 0.0 - 1e-9 * span) == 56.0 * FOOT
    assert reference_gust_velocity(basis, "VC", -1.5e-5) == 56.0 * FOOT
    top = 60000 * FOOT
    assert reference_gust_velocity(basis, "VC", top + 1e-9 * span) == 20.86 * FOOT
    assert reference_gust_velocity(basis, "VC", top + 1.5e-5) == 20.86 * FOOT
    for outside in (-2.5e-5, top + 2.5e-5):
        with pytest.raises(ValueError, match="outside the U_ref table"):
            reference_gust_velocity(basis, "VC", outside)


def test_reference_gust_velocity_of_a_table_above_sea_level():
    """A table from 1000 m to 5000 m (span 4000 m): its end values exactly at the ends and
    within 1e-9 of the span (4e-6 m) outside them, refused at 5e-6 m; halfway in each
    segment the mean of its ends (linear, 25.341(a)(5)(i))."""
    basis = _custom_basis()
    tol = 1e-9 * 4000.0
    assert reference_gust_velocity(basis, "VC", 1000.0) == 7.7
    assert reference_gust_velocity(basis, "VC", 1000.0 - tol) == 7.7
    assert reference_gust_velocity(basis, "VC", 5000.0) == 1.1
    assert reference_gust_velocity(basis, "VC", 5000.0 + tol) == 1.1
    assert reference_gust_velocity(basis, "VC", 2000.0) == pytest.approx(6.35, rel=1e-14)
    assert reference_gust_velocity(basis, "VC", 4000.0) == pytest.approx(3.05, rel=1e-14)
    for outside in (1000.0 - 5e-6, 5000.0 + 5e-6, 0.0):
        with pytest.raises(ValueError, match="outside the U_ref table"):
            reference_gust_velocity(basis, "VC", outside)


def test_intensity_cites_the_rows_it_interpolates():
    """The sources of U_ref are the two rows of the segment used (the lower segment at a
    breakpoint, as the interpolation), or the top row alone just above the table."""
    basis = _custom_basis()
    profile = FlightProfile(F_g=0.9, Z_mo_m=6000.0)
    H = [10.0, 50.0]
    rows = {"row A": "V", "row B": "C", "row C": "R"}

    def cited(altitude):
        sources = tuned_gust_intensity(basis, "VC", altitude, profile, H).sources
        return [s for s in sources if s[0] in rows]

    assert cited(2000.0) == [("row A", "V"), ("row B", "C")]
    assert cited(3000.0) == [("row A", "V"), ("row B", "C")]
    assert cited(3500.0) == [("row B", "C"), ("row C", "R")]
    assert cited(5000.0 + 4e-6) == [("row C", "R")]


def test_intensity_uses_the_constants_of_its_basis():
    """With a basis whose H range ends at 200 ft, whose exponent is 1/4 and whose F_gz
    constant is 100,000 ft: the default grid ends at 200 ft, U_ds = U_ref F_g (H/350 ft)^¼
    and F_gz = 1 − Z_mo/100,000 ft, by hand (25.341(a)(4), (a)(6) with other constants)."""
    base = _basis()
    basis = dataclasses.replace(
        base,
        H_max_m=SourcedValue(200 * FOOT, "test", "V"),
        H_exponent=SourcedValue(0.25, "test", "V"),
        F_gz_altitude_m=SourcedValue(100000 * FOOT, "test", "V"),
    )
    profile = FlightProfile(R1=0.85, R2=0.78, Z_mo_m=41000 * FOOT)
    F_gz = 1 - 41000 / 100000
    F_gm = math.sqrt(0.78 * math.tan(math.pi * 0.85 / 4))
    F_g = 0.5 * (F_gz + F_gm)
    assert tuned_gust_flight_profile_factor(basis, profile, 0.0) == pytest.approx(F_g, rel=1e-13)
    cond = tuned_gust_intensity(basis, "VC", 0.0, profile)
    assert cond.H_m[0] == pytest.approx(30 * FOOT, rel=1e-15)
    assert cond.H_m[-1] == pytest.approx(200 * FOOT, rel=1e-15)
    expected = 56.0 * FOOT * F_g * (cond.H_m / (350 * FOOT)) ** 0.25
    np.testing.assert_allclose(cond.U_ds_mps, expected, rtol=1e-13)


def test_intensity_accepts_the_ends_of_the_range_with_rounding():
    """H at 30 ft and 350 ft within 1e-9 relative (feet converted with rounding) are inside
    the range of 25.341(a)(3); 2e-9 outside is refused."""
    basis = _basis()
    profile = FlightProfile(F_g=0.9, Z_mo_m=40000 * FOOT)
    lo, hi = 30 * FOOT, 350 * FOOT
    cond = tuned_gust_intensity(basis, "VC", 0.0, profile, [lo * (1 - 1e-9), hi * (1 + 1e-9)])
    assert cond.H_m.size == 2
    for H in ([lo * (1 - 2e-9)], [hi * (1 + 2e-9)]):
        with pytest.raises(ValueError, match="30 ft to 350 ft"):
            tuned_gust_intensity(basis, "VC", 0.0, profile, H)


# --------------------------------------------------------------------------------------
# Refusals of the single-plane solves and their settings
# --------------------------------------------------------------------------------------


def test_single_plane_solves_refuse_a_negative_attenuation_factor():
    """a of Eq. 17 must be ≥ 0 (a < 0 would amplify the high frequencies)."""
    with pytest.raises(ValueError, match="a must be finite and >= 0"):
        longitudinal_gust_response(LON, 120.0, 1.0, 1.6, -0.1, [10.0], [10.0])
    with pytest.raises(ValueError, match="a must be finite and >= 0"):
        lateral_gust_response(
            LAT, 120.0, 1.0, 1.6, -0.1, 7200.0, 16.0, 11.0, -0.3, 0.2, [10.0], [10.0]
        )


def test_numerical_settings_bounds():
    """16 samples over the shortest gust are accepted (time step 2H/U/16 for H = 2 m, the
    poles, about 3.1 rad/s, being slower than 1/(64 dt)); a decay tolerance must lie
    strictly between 0 and 1; a history gradient of zero is refused."""
    r = longitudinal_gust_response(LON, 120.0, 1.0, 1.6, 0.6, [2.0], [10.0], samples_per_gust=16)
    assert r.time_step_s == pytest.approx(2 * 2.0 / 120.0 / 16, rel=1e-12)
    with pytest.raises(ValueError, match="samples_per_gust"):
        longitudinal_gust_response(LON, 120.0, 1.0, 1.6, 0.6, [10.0], [10.0], samples_per_gust=15)
    for bad in (0.0, 1.0, 1.5):
        with pytest.raises(ValueError, match="decay_tolerance"):
            longitudinal_gust_response(
                LON, 120.0, 1.0, 1.6, 0.6, [10.0], [10.0], decay_tolerance=bad
            )
    with pytest.raises(ValueError, match="history_H_m must be finite and > 0"):
        longitudinal_gust_response(
            LON, 120.0, 1.0, 1.6, 0.6, [10.0], [10.0], history_H_m=[0.0], history_U_ds_mps=[1.0]
        )


def test_a_neutral_mode_is_refused():
    """No pitch (yaw) stiffness nor damping (M_w = M_ẇ = M_q = 0; N_v = N_r = 0) but a gust
    moment: the pitch (yaw) rate pole is at 0 exactly, excited and seen, so the response to
    a single gust never decays: refused, both planes."""
    neutral = LongitudinalDerivatives(Z_w=-1.6, M_w=0.0, M_wdot=0.0, M_q=0.0)
    with pytest.raises(ValueError, match="not damped"):
        longitudinal_gust_response(neutral, 120.0, 1.0, 1.6, 0.6, [10.0], [10.0], M_w_gust=-0.01)
    neutral_lat = LateralDerivatives(Y_v=-0.2, N_v=0.0, N_r=0.0)
    with pytest.raises(ValueError, match="not damped"):
        lateral_gust_response(
            neutral_lat, 120.0, 1.0, 1.6, 0.6, 7200.0, 16.0, 11.0, -0.3, 0.2, [10.0], [10.0],
            N_v_gust=0.01,
        )  # fmt: skip
