"""Benchmark of gustreport.core.integrals against a careful scipy.integrate.quad baseline.

Both methods evaluate R_0, R_2, R_4, R_6 of Eq. (19) on the stored reference points
(``tests/data/integral_references.csv``, 30-digit mpmath values) in one process. The
baseline integrates each point and each j with QUADPACK (``quad``, epsrel=1e-12, epsabs=0,
limit=200) on intervals split at the resonance (zeta < 1; at the pole moduli p1, p2 for
zeta >= 1) and at beta = 2, with QAGI on the infinite tail. Prints the machine, points per
second, their ratio and the worst relative error of each method against the references,
for three sets: the original 300 points (0.002 <= zeta <= 0.95, rows 1-300: the figure to
compare across versions), the heavily damped points (zeta >= 0.95, up to 10) and all of
them; then the Dryden spectrum on ``tests/data/dryden_references.csv``: the default path
(closed form, quadrature where it is ill-conditioned) against quadrature alone.

Run: ``.venv/bin/python benchmarks/integrals.py`` (under a minute).
"""

from __future__ import annotations

import itertools
import math
import platform
import sys
import time
import warnings
from pathlib import Path

import numpy as np
from scipy import integrate

from gustreport.core import integrals
from gustreport.core.constants import VON_KARMAN_A
from gustreport.core.integrals import response_integrals

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # the stored references live with the tests

from tests.core.reference_data import load_dryden_references  # noqa: E402
from tests.core.reference_data import load_integral_references as load_references  # noqa: E402


def quad_response_integrals(ak0, sk0, zeta, beta_max=math.inf):
    """Baseline: scipy.integrate.quad per j, split at the resonance (scalar inputs)."""
    c = VON_KARMAN_A * sk0
    zz4 = 4.0 * zeta * zeta
    pref = sk0 / math.pi
    if zeta < 1.0:
        br = math.sqrt(1.0 - zeta * zeta)
        lo = max(0.0, br - 10.0 * zeta)
        hi = br + 10.0 * zeta
    else:  # poles at i p1, i p2 on the imaginary axis: split at their moduli
        r = math.sqrt(zeta * zeta - 1.0)
        lo, hi = 1.0 / (zeta + r), zeta + r
    out = []
    for j in (0, 2, 4, 6):

        def f(b, j=j):
            x2 = (c * b) ** 2
            return (
                pref
                * b**j
                * math.exp(-ak0 * b)
                * (1.0 + 8.0 / 3.0 * x2)
                / (((1.0 - b * b) ** 2 + zz4 * b * b) * (1.0 + x2) ** (11.0 / 6.0))
            )

        upper = beta_max if j == 6 else math.inf
        edges = [0.0, lo, hi, max(hi, 2.0)]
        edges = [e for e in edges if e < upper] + [upper]
        total = 0.0
        for e0, e1 in itertools.pairwise(edges):
            if e1 <= e0:
                continue
            val, _ = integrate.quad(f, e0, e1, epsabs=0.0, epsrel=1e-12, limit=200)
            total += val
        out.append(total)
    return np.array(out)


def machine() -> str:
    cpu = platform.processor() or ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{cpu or 'unknown cpu'}; {platform.machine()}; Python {platform.python_version()}"


def rate(fn, pts, reps):
    """Points per second of fn(a, s, z, b) on the whole set per call, best of 3 rounds."""
    a, s, z, b = (np.ascontiguousarray(x) for x in pts.T)
    res = fn(a, s, z, b)  # warm-up
    best = math.inf
    for _ in range(3):
        t0 = time.perf_counter()
        for _ in range(reps):
            res = fn(a, s, z, b)
        best = min(best, (time.perf_counter() - t0) / (reps * len(a)))
    return 1.0 / best, res


def worst(res, ref):
    return np.abs(res / ref - 1.0).max()


def main() -> int:
    pts_all, ref_all = load_references()
    print(f"machine: {machine()}")
    print(f"numpy {np.__version__}; von Karman references: {len(pts_all)} points (30-digit)")
    sets = {
        "original 300 (zeta <= 0.95)": np.arange(len(pts_all)) < 300,
        "heavily damped (zeta >= 0.95)": pts_all[:, 2] >= 0.95,
        "all": np.ones(len(pts_all), bool),
    }
    for name, sel in sets.items():
        pts, ref = pts_all[sel], ref_all[sel]
        n = len(pts)
        g_rate, res_g = rate(response_integrals, pts, 200 if n <= 400 else 100)
        big = np.tile(pts, (100, 1))
        a, s, z, b = big.T
        t0 = time.perf_counter()
        response_integrals(a, s, z, b)
        big_rate = big.shape[0] / (time.perf_counter() - t0)
        with warnings.catch_warnings():
            warnings.simplefilter("error", integrate.IntegrationWarning)
            t0 = time.perf_counter()
            res_q = np.array([quad_response_integrals(*p) for p in pts])
            t_q = (time.perf_counter() - t0) / n
        print(f"-- {name}: {n} points")
        print(
            f"gustreport response_integrals: {g_rate:12.0f} points/s ({1e6 / g_rate:8.2f} us/point)"
        )
        print(f"  same, one call on {big.shape[0]} points: {big_rate:12.0f} points/s")
        print(
            f"scipy.integrate.quad baseline: {1 / t_q:12.0f} points/s ({t_q * 1e6:8.2f} us/point)"
        )
        print(f"speed ratio (gustreport / quad): {t_q * g_rate:.0f}x")
        eg, eq = worst(res_g, ref), worst(res_q, ref)
        print(f"worst relative error vs references: gustreport {eg:.2e}, quad {eq:.2e}")
        print("worst relative error per R_j (R0, R2, R4, R6):")
        print("  gustreport " + "  ".join(f"{e:.2e}" for e in np.abs(res_g / ref - 1).max(0)))
        print("  quad       " + "  ".join(f"{e:.2e}" for e in np.abs(res_q / ref - 1).max(0)))

    pts, ref = load_dryden_references()
    spec = integrals._SPECTRA["dryden"]
    d_rate, res_d = rate(
        lambda a, s, z, b: response_integrals(a, s, z, b, spectrum="dryden"), pts, 100
    )
    q_rate, res_q = rate(lambda a, s, z, b: integrals._quadrature(a, s, z, b, spec), pts, 100)
    print(f"-- Dryden references: {len(pts)} points")
    ed, eq = worst(res_d, ref), worst(res_q, ref)
    print(f"default (closed form, quadrature fallback): {d_rate:10.0f} points/s, worst {ed:.2e}")
    print(f"quadrature alone:                           {q_rate:10.0f} points/s, worst {eq:.2e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
