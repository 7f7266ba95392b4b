"""The asymptotic tail of the response integrals (integrals._tail) against 30-digit
quadratures: the points of the stored table never reach it (see below)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate

from gustreport.core import integrals
from gustreport.core.integrals import response_integrals

from .test_integrals import RTOL, mp_reference

# Beyond the tail start the integrand is integrated in closed form (integrals._tail: two
# terms of its expansion, incomplete gamma functions under attenuation). The stored table
# starts at ak0 = 0.001, where the exponential ends every integral before the tail, so
# these points need it: no attenuation (R_6 truncated), and so faint an attenuation that
# R_6 runs far into the algebraic tail. The references are mp_reference's 30-digit
# quadratures, recomputed by test_tail_references_mpmath (slow; the values are kept here
# so that `make mutation` runs this check in milliseconds).
TAIL_REFERENCES = {
    (0.0, 21.2, 0.292, 10.0): (
        1.053271116133422, 0.16418853323393304, 0.21909747196717255, 1.2615917140616293,
    ),
    (0.0, 21.2, 2.0, 10.0): (
        0.7203990124978197, 0.016395634541285675, 0.050051109947541576, 0.6800721789182064,
    ),
    (1e-6, 21.2, 0.292, None): (
        1.0532708659879833, 0.16418837576432818, 0.21907016163517207, 6083247.681789432,
    ),
}  # fmt: skip


@pytest.mark.parametrize("point", sorted(TAIL_REFERENCES, key=str))
def test_asymptotic_tail_against_stored_quadratures(point):
    np.testing.assert_allclose(
        response_integrals(*point), TAIL_REFERENCES[point], rtol=RTOL, atol=0
    )


@pytest.mark.parametrize("point", sorted(TAIL_REFERENCES, key=str))
def test_tail_references_mpmath(point):
    np.testing.assert_allclose(mp_reference(*point), TAIL_REFERENCES[point], rtol=1e-15)


# The two-term expansion itself, written out here from the spectra (not read from the code):
# von Karman (1 + 8/3 x^2)(1 + x^2)^(-11/6) = 8/3 x^(-5/3) (1 - 35/24 x^-2 + ...), Dryden
# (1 + 3x^2)(1 + x^2)^-2 = 3 x^-2 (1 - 5/3 x^-2 + ...), and 1/[(1 - b^2)^2 + 4 z^2 b^2]
# = b^-4 (1 + (2 - 4 z^2) b^-2 + ...); to first order the correction terms add.
TAIL_EXPANSIONS = {"von-karman": (5 / 3, 8 / 3, -35 / 9), "dryden": (2.0, 3.0, -5.0)}


@pytest.mark.parametrize("spectrum", sorted(TAIL_EXPANSIONS))
@pytest.mark.parametrize("j", [0, 2, 4, 6])
def test_tail_closed_form_against_quadrature_of_the_expansion(spectrum, j):
    """integrals._tail from beta = 20 (where both correction terms are 1e-4 to 1e-2 of the
    leading one, so each coefficient shows) against scipy's adaptive quadrature of the
    expansion: with and without attenuation (incomplete gamma functions, or powers), to a
    finite end and to infinity, both signs of 2 - 4 zeta^2, and an empty interval."""
    nu, f0, f1 = TAIL_EXPANSIONS[spectrum]
    pts = [
        (a, 0.5, z, 20.0, x1)
        for a in (0.0, 0.05)
        for z in (0.3, 2.0)
        for x1 in (300.0, math.inf)
        if not (a == 0.0 and x1 == math.inf and j == 6)  # diverges
    ]
    pts.append((0.05, 0.5, 0.3, 40.0, 40.0))
    a, c, z, x0, x1 = (np.array(v) for v in zip(*pts, strict=True))
    got = integrals._tail(integrals._SPECTRA[spectrum], j, a, c, z, x0, x1)

    def expected(ak, ck, zk, lo, hi):
        def f(b):
            lead = f0 * (ck * b) ** -nu * b ** (j - 4) * math.exp(-ak * b)
            return lead * (1 + (f1 / f0) * (ck * b) ** -2 + (2 - 4 * zk * zk) * b**-2)

        return integrate.quad(f, lo, hi, epsabs=0, epsrel=1e-13, limit=200)[0] if hi > lo else 0.0

    ref = np.array([expected(*p) for p in pts])
    np.testing.assert_allclose(got, ref, rtol=1e-12, atol=0)
