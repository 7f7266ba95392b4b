"""The whole chain of the paper's sample against an independent evaluation.

Written from docs/method.md in mpmath at 30 digits, sharing no code with the package:
dimensional derivatives (Eqs. 5, 13), modes (Eqs. 9, 15), C_2, the response
integrals (Eq. 19) by mpmath quadrature, and Eqs. 20-23. Tolerances: relative 1e-10 on
the algebraic steps and 1e-11 on the integrals and everything built from them (the
integrals reach 5.6e-13 against 30-digit references, core/integrals.py; measured here:
1.6e-13 worst, on R_0).
"""

from __future__ import annotations

import mpmath as mp
import pytest

from gustreport import analyze, load_case
from tests.conftest import SAMPLE

mp.mp.dps = 30
G0 = mp.mpf("9.80665")


def R(j: int, ak0, sk0, zeta, top=mp.inf):
    """Eq. (19) by mpmath, split at the knee, around the resonance and along the tail."""
    c = mp.mpf("1.339")

    def f(b):
        x = (c * sk0 * b) ** 2
        return (
            b**j
            * mp.exp(-ak0 * b)
            * (1 + mp.mpf(8) / 3 * x)
            / (((1 - b**2) ** 2 + 4 * zeta**2 * b**2) * (1 + x) ** (mp.mpf(11) / 6))
        )

    pts = [
        0,
        1 / (c * sk0),
        1 - 4 * zeta,
        1 - zeta,
        1,
        1 + zeta,
        1 + 4 * zeta,
        3,
        10,
        30,
        100,
        300,
        1000,
        3000,
        10000,
        30000,
    ]
    pts = [*sorted({mp.mpf(p) for p in pts if 0 <= p < top}), top]
    return sk0 / mp.pi * mp.quad(f, pts)


# The response integrals of the chain, R(j, ...) below at 30 digits, kept to 25 digits so
# that the chain runs in milliseconds (`make mutation` runs it for every mutant of the
# core); test_stored_chain_integrals_mpmath recomputes them in every full suite run.
STORED_INTEGRALS = {
    "long": dict(R0="1.04612354710932137690771", R2="0.159750812099014658416348",
                 R4="0.1953002564596802049357175", R6="1.084661968880125645774331",
                 R6_untruncated="7.037632705239211737631351"),
    "lat": dict(R0="1.626857974968123835277045", R2="0.7488024849015163884913704",
                R4="0.818444268411092627260278", R6="2.284661375135337776938253",
                R6_untruncated="22.29203415678680580625521"),
}  # fmt: skip


def reference(stored: bool = True):
    """Independent chain for Table 1 (values as in cases/paper-sample.yaml); the integrals
    from STORED_INTEGRALS, or (``stored=False``) by mpmath quadrature."""
    m, Iyy, Izz = mp.mpf(7880), mp.mpf(39600), mp.mpf(69800)
    S, c, b = mp.mpf("31.8"), mp.mpf("2.6"), mp.mpf("13.6")
    U, rho, L, a = mp.mpf(244), mp.mpf("0.675"), mp.mpf(764), mp.mpf("0.8")
    CLa, Cma, Cmad, Cmq = mp.mpf("5.17"), mp.mpf("-1.03"), mp.mpf("-3.2"), mp.mpf("-6.8")
    Cyb, Cnb, Cnr = mp.mpf("-0.7918"), mp.mpf("0.11699"), mp.mpf("-0.14049")
    Cyb_vt, Cyr_vt = mp.mpf("-0.50539"), mp.mpf("0.418")
    q = rho * U**2 / 2
    out = {}
    Zw = -(q * S / (m * U)) * CLa
    Mw = q * S * c / (Iyy * U) * Cma
    Mwd = q * S * c**2 / (2 * Iyy * U**2) * Cmad
    Mq = q * S * c**2 / (2 * Iyy * U) * Cmq
    w0 = mp.sqrt(Zw * Mq - U * Mw)
    z = -(Mq + Zw + U * Mwd) / (2 * w0)
    g = (Mq + Zw + U * Mwd) / Zw
    k0 = c * w0 / (2 * U)
    out["long"] = dict(
        Z_w=Zw,
        M_w=Mw,
        M_wdot=Mwd,
        M_q=Mq,
        omega0_rad_s=w0,
        zeta=z,
        gamma=g,
        k0=k0,
        sk0=L * w0 / U,
        ak0=a * k0,
    )
    Yv = rho * U * S * Cyb / (2 * m)
    Nv = rho * U * S * b * Cnb / (2 * Izz)
    Nr = rho * U * S * b**2 * Cnr / (4 * Izz)
    w0b = mp.sqrt(Nr * Yv + U * Nv)
    zb = -(Nr + Yv) / (2 * w0b)
    gb = (Nr + Yv) / Yv
    k0b = c * w0b / (2 * U)
    C2 = -2 * zb * (1 - 1 / gb) + k0b * (b / c) * (Cyr_vt / Cyb_vt) * (
        4 * zb**2 / gb * (1 - 1 / gb) - 1
    )
    out["lat"] = dict(
        Y_v=Yv,
        N_v=Nv,
        N_r=Nr,
        omega0_rad_s=w0b,
        zeta=zb,
        gamma=gb,
        k0=k0b,
        sk0=L * w0b / U,
        ak0=a * k0b,
        C2=C2,
    )
    for plane, e, gain in (
        ("long", 4 * z**2 * (1 - 1 / g) ** 2, 2 * z * w0 / (G0 * g)),
        ("lat", C2**2, q * S * Cyb_vt / U),
    ):
        p = out[plane]
        args = (p["ak0"], p["sk0"], p["zeta"])
        if stored:
            kept = STORED_INTEGRALS[plane]
            R0, R2, R4, R6, R6u = (mp.mpf(kept[k]) for k in ("R0", "R2", "R4", "R6",
                                                              "R6_untruncated"))  # fmt: skip
        else:
            R0, R2, R4 = (R(j, *args) for j in (0, 2, 4))
            R6, R6u = R(6, *args, top=mp.mpf(10)), R(6, *args)
        K = mp.sqrt(R4 + e * R2)
        p.update(
            R0=R0,
            R2=R2,
            R4=R4,
            R6=R6,
            R6_untruncated=R6u,
            K=K,
            A_bar=abs(gain) * K,
            N0=p["omega0_rad_s"] / (2 * mp.pi) * mp.sqrt((R6 + e * R4) / (R4 + e * R2)),
            N0u=p["omega0_rad_s"] / (2 * mp.pi) * mp.sqrt((R6u + e * R4) / (R4 + e * R2)),
        )
    return out


@pytest.fixture(scope="module")
def both():
    return analyze(load_case(SAMPLE)), reference()


def test_stored_chain_integrals_mpmath():
    """The stored integrals are the mpmath quadratures of R(j, ...) at the chain's own
    ak0, sk0 and zeta (slow: left out of `make mutation`)."""
    computed = reference(stored=False)
    for plane, kept in STORED_INTEGRALS.items():
        for key, value in kept.items():
            assert abs(computed[plane][key] / mp.mpf(value) - 1) < mp.mpf("1e-22"), (plane, key)


def close(x, ref, tol):
    assert abs(float(x) / float(ref) - 1) <= tol, (float(x), float(ref))


ALGEBRAIC = 1e-10
INTEGRAL = 1e-11


def test_longitudinal_algebraic_steps(both):
    res, ref = both
    lo, r = res.longitudinal, ref["long"]
    for k in ("Z_w", "M_w", "M_wdot", "M_q"):
        close(getattr(lo.derivatives, k), r[k], ALGEBRAIC)
    for k in ("omega0_rad_s", "zeta", "gamma", "k0", "sk0", "ak0"):
        close(getattr(lo, k), r[k], ALGEBRAIC)


def test_lateral_algebraic_steps(both):
    res, ref = both
    la, r = res.lateral, ref["lat"]
    for k in ("Y_v", "N_v", "N_r"):
        close(getattr(la.derivatives, k), r[k], ALGEBRAIC)
    for k in ("omega0_rad_s", "zeta", "gamma", "k0", "sk0", "ak0", "C2"):
        close(getattr(la, k), r[k], ALGEBRAIC)


@pytest.mark.parametrize("plane", ["longitudinal", "lateral"])
def test_response_integrals_eq19(both, plane):
    res, ref = both
    got = getattr(res, plane).response_integrals
    r = ref["long" if plane == "longitudinal" else "lat"]
    for k in ("R0", "R2", "R4", "R6", "R6_untruncated"):
        close(getattr(got, k), r[k], INTEGRAL)


def test_normal_load_factor_eqs20_21(both):
    res, ref = both
    lo, r = res.longitudinal, ref["long"]
    close(lo.K_phi, r["K"], INTEGRAL)
    close(lo.A_bar_g_per_mps, r["A_bar"], INTEGRAL)
    close(lo.N0_per_s, r["N0"], INTEGRAL)
    close(lo.N0_untruncated_per_s, r["N0u"], INTEGRAL)


def test_tail_load_eqs22_23(both):
    res, ref = both
    la, r = res.lateral, ref["lat"]
    close(la.K_vt, r["K"], INTEGRAL)
    close(la.A_bar_N_per_mps, r["A_bar"], INTEGRAL)
    close(la.N0_per_s, r["N0"], INTEGRAL)
    close(la.N0_untruncated_per_s, r["N0u"], INTEGRAL)


def test_algebra_after_the_integrals(both):
    """Given the package's own R_j, Eqs. 20-23 are evaluated to 1e-10."""
    res, _ = both
    lo = res.longitudinal
    Ri = lo.response_integrals
    e = 4 * mp.mpf(lo.zeta) ** 2 * (1 - 1 / mp.mpf(lo.gamma)) ** 2
    K = mp.sqrt(mp.mpf(Ri.R4) + e * mp.mpf(Ri.R2))
    close(lo.K_phi, K, ALGEBRAIC)
    gain = 2 * mp.mpf(lo.zeta) * mp.mpf(lo.omega0_rad_s) / (G0 * mp.mpf(lo.gamma))
    close(lo.A_bar_g_per_mps, gain * K, ALGEBRAIC)
    # 2ζω0/(gγ) = ρUSC_Lα/(2W): the identity quoted under Eq. (20).
    close(
        lo.gain_g_per_mps,
        mp.mpf("0.675") * 244 * mp.mpf("31.8") * mp.mpf("5.17") / (2 * 7880 * G0),
        ALGEBRAIC,
    )
