"""gustreport.core.model.mode_parameters on degenerate coefficients: it is unchecked, and
its docstring promises NaN or infinite values, without an exception, where omega0^2 <= 0 or
the force derivative is zero, for floats (plain math) and arrays (numpy) alike.

Expected values: IEEE 754 arithmetic written out by hand (sqrt(0) = 0, sqrt(x < 0) = NaN,
x/0 = +-inf with the product of the signs, 0/0 = NaN/0 = NaN), which is also what numpy's
array path gives; Eqs. (9) and (15) for the ordinary values. Exact comparisons: these are
single IEEE operations, correctly rounded.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from gustreport.core.model import mode_parameters

INF, NAN = math.inf, math.nan
U, C, L, A = 100.0, 2.0, 500.0, 0.5

# (omega0^2, damping, force derivative) -> (omega0, zeta, gamma), Eq. (9):
# omega0 = sqrt(omega0^2), zeta = -damping/(2 omega0), gamma = damping/force
DEGENERATE = [
    ((4.0, -2.0, 1.0), (2.0, 0.5, -2.0)),  # ordinary: a force derivative of exactly 1
    ((4.0, -2.0, -0.5), (2.0, 0.5, 4.0)),  # ordinary
    ((0.0, -2.0, -1.0), (0.0, INF, 2.0)),  # neutral stability: zeta = 2/0
    ((0.0, 2.0, -1.0), (0.0, -INF, -2.0)),  # and -2/0
    ((0.0, 0.0, -1.0), (0.0, NAN, -0.0)),  # 0/0
    ((-1.0, -2.0, -1.0), (NAN, NAN, 2.0)),  # statically unstable: sqrt(-1)
    ((4.0, -2.0, 0.0), (2.0, 0.5, -INF)),  # no force derivative: -2/(+0)
    ((4.0, -2.0, -0.0), (2.0, 0.5, INF)),  # -2/(-0)
    ((4.0, 2.0, 0.0), (2.0, -0.5, INF)),  # 2/(+0)
    ((4.0, 2.0, -0.0), (2.0, -0.5, -INF)),  # 2/(-0)
    ((4.0, 0.0, 0.0), (2.0, -0.0, NAN)),  # 0/0
    ((4.0, NAN, 0.0), (2.0, NAN, NAN)),  # NaN/0
    ((4.0, -INF, 0.0), (2.0, INF, -INF)),  # -inf/0
]


@pytest.mark.parametrize(("coefficients", "expected"), DEGENERATE)
def test_degenerate_modes_give_ieee_values_for_floats_and_arrays(coefficients, expected):
    """Floats (math, with a division that returns numpy's inf or NaN instead of raising) and
    1-element arrays (numpy) both give the IEEE values, sign of infinity included; no
    exception, no warning. k0 = c omega0/(2U), s k0 = L omega0/U, a k0 follow omega0."""
    omega0, zeta, gamma = expected
    scalar = mode_parameters(*coefficients, U, C, L, A)
    array = mode_parameters(*(np.array([x]) for x in coefficients), U, C, L, A)
    for got in (scalar, array):
        values = [float(np.ravel(getattr(got, k))[0]) for k in ("omega0", "zeta", "gamma")]
        np.testing.assert_array_equal(values, [omega0, zeta, gamma])
        for v, e in zip(values, expected, strict=True):
            assert math.copysign(1, v) == math.copysign(1, e) or math.isnan(e)
        k0 = float(np.ravel(got.k0)[0])
        np.testing.assert_array_equal(k0, C * omega0 / (2 * U))
    assert all(type(getattr(scalar, k)) is float for k in ("omega0", "zeta", "gamma"))


def test_one_float_coefficient_with_arrays_broadcasts():
    """A float omega0^2 (or damping) beside arrays of the others takes the array path and
    broadcasts, as numpy does: each element is the scalar mode (Eq. 9) of its own values."""
    damping = np.array([-2.0, -3.0])
    force = np.array([-1.0, -0.5])
    for omega0_sq, damp in ((4.0, damping), (np.array([4.0, 9.0]), -2.0)):
        got = mode_parameters(omega0_sq, damp, force, U, C, L, A)
        for i in range(2):
            w2 = float(np.broadcast_to(omega0_sq, 2)[i])
            d = float(np.broadcast_to(damp, 2)[i])
            assert np.broadcast_to(got.omega0, 2)[i] == math.sqrt(w2)
            assert got.zeta[i] == pytest.approx(-d / (2 * math.sqrt(w2)), rel=1e-15)
            assert got.gamma[i] == pytest.approx(d / force[i], rel=1e-15)
