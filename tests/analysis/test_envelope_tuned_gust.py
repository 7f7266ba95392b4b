"""The tuned discrete gust of 25.341(a) in an envelope (regulation.tuned_gust): every
condition's tuned-gust values equal a single run of it built from the case file's own
inputs (the single run's tuned gust, analysis/tuned_gust.py, is tested against
independent references in tests/analysis/test_tuned_gust_case.py and tests/core/); the
critical condition is the largest of them; the columns are appended to envelope.csv; a
case without the tuned gust writes the table as before."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest
import yaml

from gustreport import analyze, load_case
from gustreport.analysis.envelope import (
    COLUMNS,
    TUNED_COLUMNS,
    TUNED_GUST_COLUMNS,
    critical_document,
    evaluate_envelope,
)
from gustreport.errors import CaseError
from gustreport.output.serialize import csv_table
from tests.analysis.independent import isa_density
from tests.analysis.test_envelope import single_run_doc as envelope_single_run_doc
from tests.conftest import CASES, write_case

JET = CASES / "executive-jet-envelope.yaml"

ENVELOPE = {
    # 45,000 ft is above Z_mo = 41,000 ft (F_g = 1 there) and in the stratosphere
    "altitudes": ["0 ft", "20000 ft", "45000 ft"],
    "speeds": [
        {"speed_point": "VB", "equivalent_airspeed": "270 kt"},
        {"speed_point": "VC", "equivalent_airspeed": "350 kt"},
        {"speed_point": "VD", "speed": "230 m/s"},
    ],
    "masses": ["5900 kg", "7880 kg"],
    "loadings": [
        {"name": "forward c.g.", "Cm_alpha": -1.30, "Cm_q": -7.2},
        {"name": "aft c.g.", "Cm_alpha": -0.70, "Cm_q": -6.4},
    ],
}
# altitude x speed x mass x loading = 3 x 3 x 2 x 2: conditions of every speed point, both
# masses and loadings, below and above Z_mo
COMPARED = (0, 7, 14, 17, 22, 35)


def single_run_doc(doc: dict, index: int) -> dict:
    """The case file at one envelope condition as an ordinary case file
    (tests/analysis/test_envelope.py: its altitude, TAS from an EAS with the ISA above,
    mass and loading); the design weights, Z_mo and the tuned-gust basis as given."""
    return envelope_single_run_doc(doc, index, density=isa_density)


def tuned_values(r) -> dict[str, float]:
    """The envelope's tuned-gust columns from a single run's results."""
    t = r.tuned_gust
    return {
        "tuned_U_ref_mps": t.U_ref_mps, "tuned_F_g": t.flight_profile.F_g,
        "tuned_delta_n": t.delta_n, "tuned_n_limit_pos": t.n_limit_pos,
        "tuned_n_limit_neg": t.n_limit_neg,
        "tuned_critical_H_longitudinal_m": t.critical_H_longitudinal_m,
        "tuned_Y_vt_N": t.Y_vt_N, "tuned_critical_H_lateral_m": t.critical_H_lateral_m,
    }  # fmt: skip


@pytest.fixture(scope="module")
def jet(tmp_path_factory):
    """The shipped jet with the small envelope above: (case document, case, result)."""
    doc = yaml.safe_load(JET.read_text())
    doc["envelope"] = copy.deepcopy(ENVELOPE)
    case = load_case(write_case(tmp_path_factory.mktemp("jet"), doc, "jet.yaml"))
    return doc, case, evaluate_envelope(case)


@pytest.fixture(scope="module")
def singles(jet, tmp_path_factory):
    """Single runs of the compared conditions: index → Results."""
    doc, _, _ = jet
    folder = tmp_path_factory.mktemp("singles")
    return {
        i: analyze(load_case(write_case(folder, single_run_doc(doc, i), f"c{i}.yaml")))
        for i in COMPARED
    }


def test_tuned_values_equal_single_runs(jet, singles):
    """The vectorised search over conditions x H x frequency gives each condition the
    values of the single run's search (the same grid, refinement and records): to the
    rounding of the FFTs and of the EAS → TAS conversion written here."""
    _, _, result = jet
    for i, r in singles.items():
        row = result.rows[i]
        assert row["reason"] is None and row["tuned_reason"] is None, i
        for key, expected in tuned_values(r).items():
            assert row[key] == pytest.approx(expected, rel=1e-9, abs=0.0), (i, key)


def test_flight_profile_and_reference_gust_by_hand(jet):
    """25.341(a)(5)-(6) written here: U_ref 56 ft/s EAS at sea level, 44 at 15,000 ft,
    20.86 at 60,000 ft, half at V_D; F_g from R1 = 7100/7880, R2 = 5900/7880 and
    Z_mo = 41,000 ft, linear to 1 at Z_mo and 1 above it."""
    _, _, result = jet
    F_gz = 1 - 41000 / 250000
    F_gm = math.sqrt(5900 / 7880 * math.tan(math.pi * (7100 / 7880) / 4))
    F0 = (F_gz + F_gm) / 2
    for row in result.rows:
        h_ft = row["altitude_ft"]
        if h_ft <= 15000:
            U_ref = 56.0 - 12.0 * h_ft / 15000
        else:
            U_ref = 44.0 - (44.0 - 20.86) * (h_ft - 15000) / 45000
        U_ref *= 0.3048 * (0.5 if row["speed_point"] == "VD" else 1.0)
        F_g = F0 + (1 - F0) * h_ft / 41000 if h_ft < 41000 else 1.0
        assert row["tuned_U_ref_mps"] == pytest.approx(U_ref, rel=1e-12), row["index"]
        assert row["tuned_F_g"] == pytest.approx(F_g, rel=1e-12), row["index"]
        assert row["tuned_n_limit_pos"] == 1 + row["tuned_delta_n"]
        assert row["tuned_n_limit_neg"] == 1 - row["tuned_delta_n"]
        for H in (row["tuned_critical_H_longitudinal_m"], row["tuned_critical_H_lateral_m"]):
            assert 30 * 0.3048 * (1 - 1e-12) <= H <= 350 * 0.3048 * (1 + 1e-12)


def test_critical_tuned_condition_is_the_largest(jet, singles):
    """The critical tuned condition of each design value is the largest over every
    condition (the first of equal values), and its value is its single run's where the
    single run was made; no compared single run exceeds it."""
    _, case, result = jet
    doc = critical_document(case, result)
    for key, H_column in (("tuned_delta_n", "tuned_critical_H_longitudinal_m"),
                          ("tuned_Y_vt_N", "tuned_critical_H_lateral_m")):  # fmt: skip
        values = [row[key] for row in result.rows]
        top = max(range(len(values)), key=lambda i: (values[i], -i))
        critical = result.critical[key]
        assert critical["index"] == top
        assert doc["critical"][key]["value"] == values[top]
        assert doc["critical"][key]["critical_H_m"] == critical[H_column]
        assert all(tuned_values(r)[key] <= values[top] * (1 + 1e-9) for r in singles.values())
        if top in singles:
            assert values[top] == pytest.approx(tuned_values(singles[top])[key], rel=1e-9)


def test_tuned_columns_are_appended_to_the_table(jet):
    """envelope.csv: the columns of a case without the tuned gust first, in their order,
    then the tuned-gust columns; envelope.yaml names the basis and the counts."""
    _, case, result = jet
    assert result.rows.columns == TUNED_GUST_COLUMNS
    assert TUNED_GUST_COLUMNS[: len(COLUMNS)] == COLUMNS
    header = csv_table(result.rows.columns, result.rows[:1]).splitlines()[0]
    assert header == ",".join((*COLUMNS, *TUNED_COLUMNS, "tuned_reason"))
    tuned = critical_document(case, result)["tuned_gust"]
    assert (tuned["basis"], tuned["computed"], tuned["without_values"]) == ("far25-341a", 36, 0)
    assert any("above the maximum operating altitude" in w for w in result.warnings)


def test_without_the_tuned_gust_the_table_is_as_before(tmp_path):
    """A case without regulation.tuned_gust: no tuned-gust column, key, critical value or
    message (the shipped light twin's outputs stay byte-identical)."""
    doc = yaml.safe_load(JET.read_text())
    del doc["regulation"]["tuned_gust"], doc["aircraft"]["design_weights"]
    del doc["flight"]["max_operating_altitude"]
    doc["envelope"] = {**copy.deepcopy(ENVELOPE), "altitudes": ["0 ft"]}
    case = load_case(write_case(tmp_path, doc, "jet.yaml"))
    result = evaluate_envelope(case)
    assert result.rows.columns == COLUMNS and list(result.rows[0]) == list(COLUMNS)
    assert not any(k.startswith("tuned") for k in result.critical)
    assert "tuned_gust" not in critical_document(case, result)
    assert not any("tuned" in m for m in (*result.warnings, *result.notices))


def test_a_condition_the_single_run_refuses_keeps_its_other_values(jet, monkeypatch):
    """Where the vectorised search gives no value, the single run's tuned-gust stage
    decides: its values, or its CaseError as the row's ``tuned_reason`` (the other
    columns kept, a warning counting such conditions)."""
    from gustreport.analysis import tuned_gust as single_tuned
    from gustreport.core import tuned_gust as tg

    _, case, reference = jet
    vectorised = tg.tuned_gust_design_values

    def without_two(*args, **kwargs):  # the first two conditions of the chunk: no value
        v = vectorised(*args, **kwargs)
        for a in (v.delta_n_max, v.Y_vt_max_N):
            a[:2] = np.nan
        return v

    refused = CaseError("tuned gust: a test refusal", key="regulation.tuned_gust")
    single = single_tuned.tuned_gust_values
    calls = []

    def refuse_the_first(cc, long_d, lat_d):
        calls.append(cc.flight.altitude_m)
        if len(calls) == 1:
            raise refused
        return single(cc, long_d, lat_d)

    monkeypatch.setattr(tg, "tuned_gust_design_values", without_two)
    monkeypatch.setattr(single_tuned, "tuned_gust_values", refuse_the_first)
    result = evaluate_envelope(case)
    assert len(calls) == 2
    first, second = result.rows[0], result.rows[1]
    assert first["tuned_reason"] == str(refused) and first["reason"] is None
    assert all(first[k] is None for k in TUNED_COLUMNS)
    assert all(first[k] == reference.rows[0][k] for k in COLUMNS)
    assert second["tuned_reason"] is None
    assert all(second[k] == pytest.approx(reference.rows[1][k], rel=1e-12) for k in TUNED_COLUMNS)
    assert result.rows.tuned_reasons == {0: str(refused)}
    assert any("1 of 36 conditions have no tuned-gust values" in w for w in result.warnings)
    doc = critical_document(case, result)["tuned_gust"]
    assert doc["without_values"] == 1 and doc["conditions_without_values"][0]["index"] == 0


def test_gust_derivatives_reach_every_condition(tmp_path):
    """derivatives.gust (the gust-input slopes of Eqs. 5 and 13) with loadings: a given
    slope is the same at every condition, a defaulted one follows the loading's
    derivative, as in the single run of each condition."""
    doc = yaml.safe_load(JET.read_text())
    doc["derivatives"]["gust"] = {"CL_alpha": 4.9, "CY_beta": -0.75}  # Cm_α, C_nβ: defaults
    doc["envelope"] = {
        **copy.deepcopy(ENVELOPE), "altitudes": ["10000 ft"], "speeds": ENVELOPE["speeds"][1:2]
    }  # fmt: skip
    result = evaluate_envelope(load_case(write_case(tmp_path, doc, "jet.yaml")))
    plain = copy.deepcopy(doc)
    del plain["derivatives"]["gust"]
    without = evaluate_envelope(load_case(write_case(tmp_path, plain, "plain.yaml")))
    for i in (0, 3):
        r = analyze(load_case(write_case(tmp_path, single_run_doc(doc, i), f"c{i}.yaml")))
        for key, expected in tuned_values(r).items():
            assert result.rows[i][key] == pytest.approx(expected, rel=1e-9, abs=0.0), (i, key)
        assert result.rows[i]["tuned_delta_n"] != without.rows[i]["tuned_delta_n"]


def test_chunks_on_worker_processes_give_the_same_table(jet, monkeypatch):
    """The tuned gust's chunks evaluated by worker processes (the case and the chunk
    results pickled, as for --scheduler) fill the same table as the serial run."""
    import concurrent.futures as cf

    from gustreport.analysis import envelope

    _, case, serial = jet
    monkeypatch.setattr(envelope, "TUNED_CHUNK", 10)  # 36 conditions: 4 chunks
    with cf.ProcessPoolExecutor(max_workers=2) as pool:
        result = evaluate_envelope(case, executor=pool)
    assert result.rows.columns == serial.rows.columns
    assert list(result.rows) == list(serial.rows)
    assert result.critical == serial.critical
