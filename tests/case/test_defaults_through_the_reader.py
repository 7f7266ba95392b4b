"""Defaults that the case reader applies when a key is left out, tested through the
reader (a case file without the key), not through the core's constants: a wrong default
in the schema changes every case that omits the key (issue 17: beta_max 10 -> 12
survived because only ``core.constants.DEFAULT_BETA_MAX`` was tested)."""

from __future__ import annotations

import math

import pytest

from gustreport import analyze, load_case
from tests.conftest import del_key, sample_doc, write_case

# METHOD.md, "Response integrals (Eq. 19)": "R_6 is integrated to beta_max, a case
# setting with default 10". Written here, not imported from the package.
BETA_MAX_DEFAULT = 10


def test_beta_max_defaults_to_10_through_the_case_reader(tmp_path):
    """The sample without ``turbulence.beta_max`` reads as beta_max = 10, and its results
    are those of the same file with ``beta_max: 10`` written out (R_6 and N0 of both
    planes), which differ from those at 12."""
    doc = sample_doc()
    assert doc["turbulence"]["beta_max"] == BETA_MAX_DEFAULT  # the shipped file says 10
    explicit = analyze(load_case(write_case(tmp_path, doc, "explicit.yaml")))
    omitted = load_case(write_case(tmp_path, del_key(sample_doc(), "turbulence.beta_max")))
    assert omitted.turbulence.beta_max == BETA_MAX_DEFAULT
    r = analyze(omitted)
    for plane in ("longitudinal", "lateral"):
        got, want = getattr(r, plane), getattr(explicit, plane)
        assert got.response_integrals.beta_max == BETA_MAX_DEFAULT
        assert got.response_integrals.R6 == want.response_integrals.R6
        assert got.N0_per_s == want.N0_per_s
    # N0_n at the default is the paper's 2.4 /s within its two digits (METHOD.md: 2.46
    # with beta_max = 10); at beta_max = 12 it is 2.69 (N0 grows with the truncation).
    assert 2.35 <= r.longitudinal.N0_per_s <= 2.47


def test_an_explicit_null_beta_max_is_untruncated_not_the_default(tmp_path):
    """``beta_max: null`` means "integrate to infinity" (CONTRACT.md), not "use the
    default": R_6 then equals R6_untruncated."""
    doc = sample_doc()
    doc["turbulence"]["beta_max"] = None
    r = analyze(load_case(write_case(tmp_path, doc)))
    R = r.longitudinal.response_integrals
    assert R.beta_max is None
    assert pytest.approx(R.R6_untruncated, rel=1e-15) == R.R6
    assert R.R6 > 6.0  # about 7.04 untruncated against 1.08 at 10 (METHOD.md)


def test_spectrum_defaults_to_von_karman_through_the_case_reader(tmp_path):
    """Without ``turbulence.spectrum`` the case is von Kármán (Eq. 4): R_0 of the sample's
    longitudinal point is the von Kármán value (an mpmath check of it is in
    tests/analysis/test_exact_chain.py); Dryden's differs by several per cent."""
    doc = sample_doc()
    doc["turbulence"].pop("spectrum", None)
    case = load_case(write_case(tmp_path, doc))
    assert case.turbulence.spectrum == "von-karman"
    dryden = sample_doc()
    dryden["turbulence"]["spectrum"] = "dryden"
    r_vk = analyze(case).longitudinal.response_integrals.R4
    r_dr = analyze(load_case(write_case(tmp_path, dryden, "dr.yaml"))).longitudinal
    assert not math.isclose(r_vk, r_dr.response_integrals.R4, rel_tol=1e-3)
