"""Points outside the paper's charts (0.004 ≤ a k0 ≤ 0.4, 1 ≤ s k0 ≤ 1000,
0.005 ≤ ζ ≤ 0.5, METHOD.md) are said so, as a notice (an informative fact, not a
warning: the integrals are exact there too). Issue 17: a missing notice survived as no
test asked for it on the utility case, whose short period has ζ = 0.84.

The mode parameters are computed here from the case file's inputs (Eqs. 5, 9, 13, 15 as
METHOD.md restates them; ISA density by the ICAO formula), so which parameters lie
outside the box is decided independently of the package.
"""

from __future__ import annotations

import math

import pytest

from gustreport import analyze, load_case
from tests.conftest import CASES, sample_doc, write_case

FT, KT, LB, G0 = 0.3048, 1852.0 / 3600.0, 0.45359237, 9.80665
SLUG_FT2 = 14.59390293720636 * FT**2  # [kg m^2]
BOX = {"ak0": (0.004, 0.4), "sk0": (1.0, 1000.0), "zeta": (0.005, 0.5)}


def isa_density(h_m: float) -> float:
    T0, p0, lapse, R = 288.15, 101325.0, 0.0065, 287.05287
    T = T0 - lapse * h_m
    return p0 * (T / T0) ** (G0 / (R * lapse)) / (R * T)


def utility_modes() -> dict[str, dict[str, float]]:
    """ak0, sk0, ζ of both planes of cases/utility-single-us.yaml, from its values."""
    m = 2950 * LB
    S, c, b = 174 * FT**2, 4.9 * FT, 36 * FT
    Iyy, Izz = 1346 * SLUG_FT2, 1967 * SLUG_FT2
    U, rho, L, a = 151 * KT, isa_density(5000 * FT), 2500 * FT, 0.8
    q = 0.5 * rho * U**2
    CLa, Cma, Cmad, Cmq = 4.41, -0.613, -7.27, -12.4
    CYb, Cnb, Cnr = -0.393, 0.0587, -0.0937
    Zw = -q * S / (m * U) * CLa
    Mw = q * S * c / (Iyy * U) * Cma
    Mwd = q * S * c**2 / (2 * Iyy * U**2) * Cmad
    Mq = q * S * c**2 / (2 * Iyy * U) * Cmq
    w0 = math.sqrt(Zw * Mq - U * Mw)
    zeta = -(Mq + Zw + U * Mwd) / (2 * w0)
    Yv = rho * U * S * CYb / (2 * m)
    Nv = rho * U * S * b * Cnb / (2 * Izz)
    Nr = rho * U * S * b**2 * Cnr / (4 * Izz)
    w0b = math.sqrt(Nr * Yv + U * Nv)
    zeta_b = -(Nr + Yv) / (2 * w0b)

    def plane(w, z):
        k0 = c * w / (2 * U)
        return {"ak0": a * k0, "sk0": L * w / U, "zeta": z}

    return {"longitudinal": plane(w0, zeta), "lateral": plane(w0b, zeta_b)}


def test_utility_case_zeta_outside_the_charts_is_a_notice():
    modes = utility_modes()
    assert modes["longitudinal"]["zeta"] == pytest.approx(0.8367, abs=5e-5)  # the 0.84
    expected = [
        (plane, name, value)
        for plane, values in modes.items()
        for name, value in values.items()
        if not BOX[name][0] <= value <= BOX[name][1]
    ]
    assert ("longitudinal", "zeta", modes["longitudinal"]["zeta"]) in expected
    r = analyze(load_case(CASES / "utility-single-us.yaml"))
    got = [n for n in r.notices if "outside the paper's charts" in n]
    assert len(got) == len(expected), got
    for (plane, name, value), notice in zip(expected, got, strict=True):
        lo, hi = BOX[name]
        assert notice.startswith(f"{plane}: {name} = {value:.4g} is outside the paper's charts")
        assert f"({lo:g} to {hi:g})" in notice and "computed exactly" in notice
    assert not [w for w in r.warnings if "outside the paper's charts" in w]


def test_the_sample_inside_the_charts_has_no_such_notice():
    """The paper's own sample lies inside the box (METHOD.md: k0 0.036, ζ 0.292, sk0 21.2;
    lateral 0.0204, 0.0979, 12.0, with a = 0.8)."""
    r = analyze(load_case(CASES / "paper-sample.yaml"))
    assert not [n for n in r.notices + r.warnings if "outside the paper's charts" in n]


@pytest.mark.parametrize(
    ("key", "value", "named"),
    [
        ("turbulence.attenuation", {"vertical": 12.0, "lateral": 0.8}, ["longitudinal: ak0"]),
        ("turbulence.scale", "20 m", ["longitudinal: sk0", "lateral: sk0"]),
    ],
)
def test_each_parameter_outside_the_box_is_named(tmp_path, key, value, named):
    """a = 12 puts the sample's a k0 at 12 × 0.036 = 0.43 > 0.4; L = 20 m its s k0 at
    21.2 × 20/764 = 0.55 and 12.0 × 20/764 = 0.31, both below 1."""
    doc = sample_doc()
    parent, last = key.split(".")
    doc[parent][last] = value
    r = analyze(load_case(write_case(tmp_path, doc)))
    got = [n for n in r.notices if "outside the paper's charts" in n]
    assert [n.split(" = ")[0] for n in got] == named
