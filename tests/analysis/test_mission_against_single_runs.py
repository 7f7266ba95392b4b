"""Appendix G (c) mission analysis of the utility case, each segment against a single
case run of its own, built from the case file's inputs (the segment's altitude, speed and
mass as the file writes them), never from the results' own per-segment numbers: issue 17's
"segment altitude converted twice" (mission Δn 2.26 -> 1.95) survived a test that checked
the mission against the results' own Ā and N0.

Tolerances: a segment and its single run go through the same planes and integrals, so
they agree to the last bits (1e-12); the mission load solves Σ t N0 [P1 e^(−y/b1Ā) +
P2 e^(−y/b2Ā)] = 2e-5 /h by brentq here (xtol 1e-14), against the package's own solver:
1e-10.
"""

from __future__ import annotations

import copy
import math

import pytest
import yaml
from scipy import optimize

from gustreport import analyze, load_case
from tests.analysis.independent import LB, isa_density
from tests.analysis.independent import quantity as si
from tests.conftest import CASES, write_case

UTILITY = CASES / "utility-single-us.yaml"


def single_case_doc(doc: dict, i: int) -> dict:
    """The utility case flown as segment i alone: the segment's altitude and speed (as
    written in the file) become the flight block; no mission, no V-n block."""
    seg = doc["mission"]["segments"][i]
    single = copy.deepcopy(doc)
    del single["mission"]
    single.pop("flight_envelope", None)
    single["id"] = f"segment-{i}"
    single["flight"] = {"speed": seg["speed"], "altitude": seg["altitude"], "speed_point": "VC"}
    return single


@pytest.fixture(scope="module")
def utility():
    doc = yaml.safe_load(UTILITY.read_text())
    return doc, analyze(load_case(UTILITY))


def test_each_segment_equals_its_own_single_case_run(utility, tmp_path):
    doc, r = utility
    segments = doc["mission"]["segments"]
    assert len(r.mission.segments) == len(segments) == 3
    terms_n, terms_y = [], []
    for i, (given, got) in enumerate(zip(segments, r.mission.segments, strict=True)):
        single = analyze(load_case(write_case(tmp_path, single_case_doc(doc, i), f"s{i}.yaml")))
        h = si(given["altitude"])
        assert got.name == given["name"]
        assert got.altitude_m == pytest.approx(h, rel=1e-15)
        assert got.speed_mps == pytest.approx(si(given["speed"]), rel=1e-15)
        assert got.density_kgm3 == pytest.approx(isa_density(h), rel=1e-6)  # ISA formula
        assert single.flight.density_kgm3 == pytest.approx(got.density_kgm3, rel=1e-12)
        lo, la = single.longitudinal, single.lateral
        assert got.A_bar_g_per_mps == pytest.approx(lo.A_bar_g_per_mps, rel=1e-12)
        assert got.N0_n_per_s == pytest.approx(lo.N0_per_s, rel=1e-12)
        assert got.A_bar_N_per_mps == pytest.approx(la.A_bar_N_per_mps, rel=1e-12)
        assert got.N0_vt_per_s == pytest.approx(la.N0_per_s, rel=1e-12)
        P = (given["P1"], si(given["b1"]), given["P2"], si(given["b2"]))
        terms_n.append((given["time_fraction"], lo.N0_per_s, lo.A_bar_g_per_mps, *P))
        terms_y.append((given["time_fraction"], la.N0_per_s, la.A_bar_N_per_mps, *P))
    rate = doc["mission"]["rate_per_hour"]
    assert r.mission.delta_n == pytest.approx(exceeded(terms_n, rate), rel=1e-10)
    assert r.mission.Y_vt_N == pytest.approx(exceeded(terms_y, rate), rel=1e-10)
    # The figure for this case (2.26 at beta_max = 10), to its digits.
    assert round(r.mission.delta_n, 2) == 2.26


def exceeded(terms, rate: float) -> float:
    """Appendix G (c)(3): the load y with Σ 3600 t N0 [P1 e^(−y/(b1 Ā)) + P2 e^(−y/(b2 Ā))]
    exceedances per hour equal to ``rate`` (N0 per second, hence 3600)."""

    def N(y: float) -> float:
        return (
            sum(
                3600 * t * N0 * (P1 * math.exp(-y / (b1 * A)) + P2 * math.exp(-y / (b2 * A)))
                for t, N0, A, P1, b1, P2, b2 in terms
            )
            - rate
        )

    return optimize.brentq(N, 1e-9, 1e7, xtol=1e-14, rtol=1e-14)


def test_segment_mass_from_the_case_file(tmp_path):
    """A segment's own weight (lbf in the file) is its mass in the results and in the
    single run with that weight."""
    doc = yaml.safe_load(UTILITY.read_text())
    doc["mission"]["segments"][0]["weight"] = "2300 lbf"
    r = analyze(load_case(write_case(tmp_path, doc)))
    assert r.mission.segments[0].mass_kg == pytest.approx(2300 * LB, rel=1e-12)
    single = single_case_doc(doc, 0)
    single["aircraft"].pop("mass", None)
    single["aircraft"].pop("weight", None)
    single["aircraft"]["weight"] = "2300 lbf"
    one = analyze(load_case(write_case(tmp_path, single, "one.yaml")))
    seg = r.mission.segments[0]
    assert seg.A_bar_g_per_mps == pytest.approx(one.longitudinal.A_bar_g_per_mps, rel=1e-12)
    assert seg.N0_n_per_s == pytest.approx(one.longitudinal.N0_per_s, rel=1e-12)
