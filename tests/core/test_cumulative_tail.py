"""The cumulative response integrals (the report's cumulative curves) through the
asymptotic tail: cumulative_response_integrals integrates it in a loop of its own
(integrals._between), which `make mutation` found reached by no fast test."""

from __future__ import annotations

import numpy as np
import pytest

from gustreport.core.integrals import cumulative_response_integrals

from .test_integral_tail import TAIL_REFERENCES
from .test_integrals import RTOL


@pytest.mark.parametrize("point", [(0.0, 21.2, 0.292, 10.0), (0.0, 21.2, 2.0, 10.0)])
def test_cumulative_r6_without_attenuation_reaches_the_truncated_reference(point):
    """No attenuation: R_6 from 0 to β = 10 is the reference truncated there (the stored
    30-digit quadrature of test_integral_tail.py)."""
    R = cumulative_response_integrals(*point[:3], np.array([2.0, 10.0]))
    assert R[-1, 3] == pytest.approx(TAIL_REFERENCES[point][3], rel=RTOL)
    assert np.all(R[0] < R[1])


def test_cumulative_integrals_with_faint_attenuation_reach_the_references():
    """ak0 = 1e-6: all four reach the untruncated references at β = ∞, R_6 through a tail
    that holds half of it. At 1e-12, the method's accuracy (measured: 5e-15): the tail
    beyond β = 1e6 in R_2 with β^3 in place of β^2 adds 5e-12, and that shows."""
    point = (1e-6, 21.2, 0.292, None)
    R = cumulative_response_integrals(*point[:3], np.array([50.0, np.inf]))
    np.testing.assert_allclose(R[-1], TAIL_REFERENCES[point], rtol=1e-12, atol=0)
    assert R[0, 3] < 0.5 * R[1, 3]
