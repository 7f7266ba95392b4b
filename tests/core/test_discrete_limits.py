"""The edges of the discrete-gust tables and inputs (gustreport.core.discrete): the top
altitude with its rounding tolerance, a gust velocity of zero in an array, and a basis
that lacks a speed point.

Expected values: the regulation's law (REGULATIONS.md; 14 CFR 23.333(c)(1): U_de = 50 fps
at V_C to 20,000 ft, linear to 25 fps at 50,000 ft) and the documented tolerance of
outside_table (a relative 1e-12 above the top is accepted). Exact comparisons where no
arithmetic intervenes, 1e-12 relative (rounding of the ft to m conversion) otherwise.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from gustreport.core.constants import FT
from gustreport.core.discrete import (
    derived_gust_velocity,
    derived_gust_velocity_array,
    normal_load_factor_increment,
    outside_table,
)
from gustreport.regulations import load_discrete_basis


def test_top_altitude_accepted_up_to_its_relative_tolerance():
    """outside_table accepts a relative 1e-12 above the top (inclusive: the top given in
    metres must not be refused by rounding), for a float and in an array; the value there
    is the 50,000 ft value, 25 fps at V_C."""
    basis = load_discrete_basis("far23")
    top = basis.altitude_high_m.value
    edge = top * (1.0 + 1e-12)
    assert not outside_table(edge, top)
    assert not outside_table(np.array([top, edge]), top).any()
    assert derived_gust_velocity(basis, "VC", edge) == pytest.approx(25 * FT, rel=1e-12)
    np.testing.assert_allclose(
        derived_gust_velocity_array(basis, "VC", np.array([edge])), [25 * FT], rtol=1e-12
    )
    assert outside_table(top * (1.0 + 3e-12), top)


def test_gust_velocity_zero_in_an_array_is_accepted():
    """U_de >= 0: a zero gust in an array gives a zero increment, as the float 0.0 does
    (Table 2: the increment is proportional to U_de)."""
    kw = dict(K_g=0.7, V_e=80.0, lift_slope=5.0, wing_loading=1200.0)
    dn = normal_load_factor_increment(U_de=np.array([0.0, 15.0]), **kw)
    assert dn[0] == 0.0
    assert dn[1] == normal_load_factor_increment(U_de=15.0, **kw)


def test_a_basis_without_a_speed_point_says_which_it_has():
    """A basis whose table lacks V_D refuses V_D with a ValueError listing the rows it has."""
    basis = load_discrete_basis("far23")
    short = dataclasses.replace(basis, rows=tuple(r for r in basis.rows if r.speed_point != "VD"))
    with pytest.raises(ValueError, match=r"has no speed point 'VD'; valid: VB, VC$"):
        short.row("VD")
    assert short.row("VC") is basis.row("VC")
