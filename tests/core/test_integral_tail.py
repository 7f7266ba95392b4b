"""The asymptotic tail of the response integrals (integrals._tail) against 30-digit
quadratures: the points of the stored table never reach it (see below)."""

from __future__ import annotations

import numpy as np
import pytest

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
