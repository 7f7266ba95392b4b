"""The shipped light twin's envelope block as written in its case file: the altitude range
expanded (issue 17: an off-by-one, 378 -> 360 conditions, survived as every test replaced
the range by a list) and conditions checked against single runs whose inputs come from
the case file's text (EAS -> TAS by the ISA density written here), not from the
envelope's own altitude and speed columns (issue 17: an inverted EAS -> TAS factor
survived a "brute force" built from ``speed_tas_mps``).

Tolerance 1e-12: an envelope condition and its single run use the same core formulas
(README: "each envelope condition equals a single run of the same condition to 1e-12").
"""

from __future__ import annotations

import copy
import math

import pytest
import yaml

from gustreport import analyze, load_case
from gustreport.analysis.envelope import evaluate_envelope
from tests.analysis.independent import FT, isa_density
from tests.analysis.independent import quantity as si
from tests.conftest import CASES, write_case

LIGHT_TWIN = CASES / "light-twin-dive.yaml"


@pytest.fixture(scope="module")
def light_twin():
    doc = yaml.safe_load(LIGHT_TWIN.read_text())
    return doc, load_case(LIGHT_TWIN)


def expanded_altitudes_ft(block: dict) -> list[float]:
    """The range as the case file writes it: from 0 ft to 20000 ft every 1000 ft."""
    r = block["altitude_range"]
    start, stop, step = (float(r[k].split()[0]) for k in ("from", "to", "step"))
    assert all(r[k].endswith(" ft") for k in ("from", "to", "step"))
    n = round((stop - start) / step)
    return [start + i * step for i in range(n + 1)]


def test_the_light_twin_altitude_range_expands_to_378_conditions(light_twin):
    doc, case = light_twin
    block = doc["envelope"]
    altitudes = expanded_altitudes_ft(block)
    assert len(altitudes) == 21 and altitudes[0] == 0.0 and altitudes[-1] == 20000.0
    count = len(altitudes) * len(block["speeds"]) * len(block["masses"]) * len(block["loadings"])
    assert count == 21 * 3 * 3 * 2 == 378  # the README's "378 conditions"
    assert case.envelope.altitudes_m == pytest.approx([h * FT for h in altitudes], rel=1e-15)
    result = evaluate_envelope(case)
    assert len(result.rows) == 378
    assert sorted(set(result.rows.column("altitude_m").tolist())) == pytest.approx(
        [h * FT for h in altitudes], rel=1e-15
    )


def condition(doc: dict, index: int) -> dict:
    """The inputs of condition ``index`` in the documented order (altitude, then speed,
    mass, loading: docs/case-format.md)."""
    block = doc["envelope"]
    altitudes = expanded_altitudes_ft(block)
    index, il = divmod(index, len(block["loadings"]))
    index, im = divmod(index, len(block["masses"]))
    ih, isp = divmod(index, len(block["speeds"]))
    return {"altitude_ft": altitudes[ih], "speed": block["speeds"][isp],
            "mass": block["masses"][im], "loading": block["loadings"][il]}  # fmt: skip


def single_doc(doc: dict, index: int) -> dict:
    c = condition(doc, index)
    single = copy.deepcopy(doc)
    del single["envelope"]
    single["id"] = f"condition-{index}"
    single["aircraft"]["mass"] = c["mass"]
    h = c["altitude_ft"] * FT
    tas = si(c["speed"]["equivalent_airspeed"]) * math.sqrt(1.225 / isa_density(h))
    single["flight"] = {"speed": f"{tas!r} m/s", "altitude": f"{c['altitude_ft']!r} ft",
                        "speed_point": c["speed"]["speed_point"]}  # fmt: skip
    single["derivatives"].update({k: v for k, v in c["loading"].items() if k != "name"})
    return single


# every 11th condition (11 is prime to 2, 3 and 21: all loadings, masses, speed points
# and altitudes come up), and the last
SAMPLED = [*range(0, 378, 11), 377]


def test_light_twin_conditions_equal_single_runs_from_the_case_file(light_twin, tmp_path):
    doc, case = light_twin
    rows = evaluate_envelope(case).rows
    seen = {"speed": set(), "altitude": set(), "loading": set(), "mass": set()}
    for i in SAMPLED:
        row, c = rows[i], condition(doc, i)
        assert row["altitude_m"] == pytest.approx(c["altitude_ft"] * FT, rel=1e-15)
        assert row["speed_point"] == c["speed"]["speed_point"]
        assert row["loading"] == c["loading"]["name"]
        r = analyze(load_case(write_case(tmp_path, single_doc(doc, i), "one.yaml")))
        assert row["speed_tas_mps"] == pytest.approx(r.flight.speed_mps, rel=1e-12), i
        assert row["density_kgm3"] == pytest.approx(r.flight.density_kgm3, rel=1e-12), i
        pairs = {
            "A_bar_g_per_mps": r.longitudinal.A_bar_g_per_mps,
            "N0_n_per_s": r.longitudinal.N0_per_s,
            "A_bar_N_per_mps": r.lateral.A_bar_N_per_mps,
            "design_delta_n": r.design.delta_n,
            "design_Y_vt_N": r.design.Y_vt_N,
            "discrete_delta_n": r.discrete.delta_n,
        }
        for key, value in pairs.items():
            if value is None:  # a gust the normal category does not require (V_B)
                assert row[key] is None, (key, i)
            else:
                assert row[key] == pytest.approx(value, rel=1e-12), (key, i)
        seen["speed"].add(row["speed_point"])
        seen["altitude"].add(c["altitude_ft"])
        seen["loading"].add(row["loading"])
        seen["mass"].add(c["mass"])
    assert [len(v) for v in seen.values()] == [3, 21, 2, 3]
