"""The V-n rules of categories.yaml for every category, written here from the regulations'
text in their own units (tests/core/test_vn.py checks the rules at work, mostly for the
normal category; `make mutation` found the other categories' numbers unchecked):

- 23.335(a)(1)-(2): V_C >= 33 sqrt(W/S) kt (normal, utility, commuter), 36 sqrt(W/S)
  (acrobatic), the factor falling linearly to 28.6 at W/S = 100 psf; 23.335(b)(1)-(3):
  V_D >= 1.25 V_C and >= 1.40 V_Cmin (normal, commuter), 1.50 (utility), 1.55 (acrobatic),
  the factor falling linearly to 1.35 at 100 psf.
- 23.337(a)-(b): n = 2.1 + 24,000/(W + 10,000), need not exceed 3.8 (normal, commuter),
  4.4 (utility), 6.0 (acrobatic); negative 0.4 (0.5 acrobatic) times the positive.
- 23.345(a)-(b): with flaps n = 2.0 and the 25 fps gust; V_F >= 1.4 V_S and 1.8 V_SF.
- 25.337(b)-(c): 2.1 + 24,000/(W + 10,000), at least 2.5, need not exceed 3.8; -1.0.
  25.345(a): with flaps n = 2.0 and the 25 fps gust; 25.335(e): V_F >= 1.8 V_SF;
  25.335(b): V_C not greater than 0.8 V_D, V_D >= 1.25 V_C.
"""

from __future__ import annotations

import pytest

from gustreport.regulations import load_raw

PART_23 = {  # category: (V_C factor kt, V_D factor of V_Cmin, n positive)
    "normal": (33, 1.40, "formula"),
    "utility": (33, 1.50, 4.4),
    "acrobatic": (36, 1.55, 6.0),
    "commuter": (33, 1.40, "formula"),
}


@pytest.fixture(scope="module")
def rules() -> dict:
    return load_raw("categories")["categories"]


@pytest.mark.parametrize("category", sorted(PART_23))
def test_part_23_design_speeds_and_flaps_from_the_text(rules, category):
    vc_factor, vd_factor, _ = PART_23[category]
    speeds, flaps = rules[category]["design_speeds"], rules[category]["flaps"]
    assert speeds["VC_factor"]["factor_kt"] == vc_factor
    assert speeds["VC_factor"]["factor_kt_at_100psf"] == 28.6
    assert speeds["VD_factor"]["factor_of_VC_min"] == vd_factor
    assert speeds["VD_factor"]["factor_at_100psf"] == 1.35
    assert speeds["VD_factor"]["factor_of_VC"] == 1.25
    assert flaps["load_factor"]["n"] == 2.0
    assert flaps["gust"]["U_de_fps"] == 25
    assert flaps["VF_min"]["factor_of_VS"] == 1.4
    assert flaps["VF_min"]["factor_of_VSF"] == 1.8


@pytest.mark.parametrize("category", sorted(PART_23))
def test_part_23_manoeuvre_load_factors_from_the_text(rules, category):
    _, _, positive = PART_23[category]
    manoeuvre = rules[category]["manoeuvre"]
    if positive == "formula":
        assert manoeuvre["positive"]["formula"] == {"a": 2.1, "b_lb": 24000, "c_lb": 10000}
        assert manoeuvre["positive"]["maximum"] == 3.8
    else:
        assert manoeuvre["positive"]["constant"] == positive
    factor = 0.5 if category == "acrobatic" else 0.4
    assert manoeuvre["negative"]["factor_of_positive"] == factor


def test_transport_rules_from_the_text(rules):
    transport = rules["transport"]
    positive = transport["manoeuvre"]["positive"]
    assert positive["formula"] == {"a": 2.1, "b_lb": 24000, "c_lb": 10000}
    assert (positive["minimum"], positive["maximum"]) == (2.5, 3.8)
    assert transport["manoeuvre"]["negative"]["constant"] == -1.0
    assert transport["design_speeds"]["VD_factor"]["factor_of_VC"] == 1.25
    assert transport["flaps"]["load_factor"]["n"] == 2.0
    assert transport["flaps"]["gust"]["U_de_fps"] == 25
    assert transport["flaps"]["VF_min"]["factor_of_VSF"] == 1.8
