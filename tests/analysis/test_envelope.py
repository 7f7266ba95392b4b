"""Envelope sweeps: every condition equals a single run of it, built from the case
file's own inputs; a condition the method refuses is a row with the single run's reason;
the critical condition is the maximum of the single runs."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest
import yaml

from gustreport import analyze, load_case
from gustreport.analysis import envelope
from gustreport.analysis.envelope import COLUMNS, CRITICAL, evaluate_envelope
from gustreport.errors import CaseError
from tests.analysis.independent import isa_density as isa_troposphere_density
from tests.analysis.independent import quantity
from tests.conftest import CASES, write_case

SMALL_ENVELOPE = {
    "altitudes": ["0 ft", "10000 ft", "20000 ft", "25000 ft"],
    "speeds": [
        {"speed_point": "VB", "equivalent_airspeed": "150 kt"},
        {"speed_point": "VC", "speed": "100 m/s"},
        {"speed_point": "VD", "equivalent_airspeed": "245 kt"},
    ],
    "masses": ["1900 kg", "2495 kg"],
    "loadings": [
        {"name": "forward", "Cm_alpha": -1.25, "Cm_q": -14.5},
        {"name": "aft", "Cm_alpha": -0.55},
    ],
}


def condition_inputs(block: dict, index: int) -> dict:
    """The case-file inputs of condition ``index``: altitude, then speed, mass, loading
    (the documented order of docs/case-format.md)."""
    loadings = block.get("loadings") or [{"name": "as given"}]
    masses = block.get("masses") or [None]
    index, il = divmod(index, len(loadings))
    index, im = divmod(index, len(masses))
    ih, isp = divmod(index, len(block["speeds"]))
    return {
        "altitude": block["altitudes"][ih],
        "speed": block["speeds"][isp],
        "mass": masses[im],
        "loading": loadings[il],
    }


def single_run_doc(doc: dict, index: int, density=isa_troposphere_density) -> dict:
    """The same aircraft as an ordinary case file at one envelope condition, from the
    envelope block of the case file (an EAS becomes TAS with ``density``, the ISA density
    above by default; flight.max_operating_altitude is kept)."""
    inputs = condition_inputs(doc["envelope"], index)
    single = copy.deepcopy(doc)
    del single["envelope"]
    single["id"] = f"cond-{index}"
    if inputs["mass"] is not None:
        single["aircraft"]["mass"] = inputs["mass"]
    speed = inputs["speed"]
    if "speed" in speed:
        tas = speed["speed"]
    else:
        rho = density(quantity(inputs["altitude"]))
        tas = f"{quantity(speed['equivalent_airspeed']) * math.sqrt(1.225 / rho)!r} m/s"
    single["flight"] = {
        "speed": tas,
        "altitude": inputs["altitude"],
        "speed_point": speed["speed_point"],
    }
    if "max_operating_altitude" in doc["flight"]:  # Z_mo of F_g (25.341(a)(6))
        single["flight"]["max_operating_altitude"] = doc["flight"]["max_operating_altitude"]
    single["derivatives"].update({k: v for k, v in inputs["loading"].items() if k != "name"})
    return single


def single_values(r) -> dict:
    """The envelope's columns from a single run's results."""
    lo, la, d, x = r.longitudinal, r.lateral, r.design, r.discrete
    return {
        "density_kgm3": r.flight.density_kgm3,
        "omega0_long_rad_s": lo.omega0_rad_s, "zeta_long": lo.zeta, "ak0_long": lo.ak0,
        "sk0_long": lo.sk0, "K_phi": lo.K_phi, "A_bar_g_per_mps": lo.A_bar_g_per_mps,
        "N0_n_per_s": lo.N0_per_s,
        "omega0_lat_rad_s": la.omega0_rad_s, "zeta_lat": la.zeta, "ak0_lat": la.ak0,
        "sk0_lat": la.sk0, "K_vt": la.K_vt, "A_bar_N_per_mps": la.A_bar_N_per_mps,
        "N0_vt_per_s": la.N0_per_s,
        "U_sigma_mps": d.U_sigma_mps, "design_delta_n": d.delta_n,
        "design_n_limit_pos": d.n_limit_pos, "design_n_limit_neg": d.n_limit_neg,
        "design_Y_vt_N": d.Y_vt_N, "discrete_K_g": x.K_g, "discrete_U_de_mps": x.U_de_mps,
        "discrete_delta_n": x.delta_n, "discrete_Y_vt_N": x.Y_vt_N,
        "outside_charts": sum("outside the paper's charts" in n for n in r.notices),
    }  # fmt: skip


@pytest.fixture
def envelope_case(tmp_path):
    doc = yaml.safe_load((CASES / "light-twin-dive.yaml").read_text())
    doc["envelope"] = copy.deepcopy(SMALL_ENVELOPE)
    return write_case(tmp_path, doc, "env.yaml"), doc


def compare_with_single_runs(tmp_path, doc, result) -> dict[int, str]:
    """Every row against a single run of its condition; returns the reasons of the
    single runs that fail (index → str(CaseError))."""
    refused = {}
    for row in result.rows:
        i = row["index"]
        try:
            r = analyze(load_case(write_case(tmp_path, single_run_doc(doc, i), "one.yaml")))
        except CaseError as exc:
            refused[i] = str(exc)
            assert row["reason"] == str(exc), i
            assert all(row[k] is None for k in envelope.RESULT_COLUMNS), i
            continue
        assert row["reason"] is None, (i, row["reason"])
        inputs = condition_inputs(doc["envelope"], i)
        assert row["altitude_m"] == pytest.approx(quantity(inputs["altitude"]), rel=1e-15)
        assert row["speed_point"] == inputs["speed"]["speed_point"]
        assert row["loading"] == inputs["loading"]["name"]
        for key, value in single_values(r).items():
            if value is None:  # not required for the category (normal: no V_B gust)
                assert row[key] is None, (key, i)
                continue
            assert row[key] == pytest.approx(value, rel=1e-12, abs=0), (key, i)
    return refused


def test_every_condition_equals_its_single_run(envelope_case, tmp_path):
    path, doc = envelope_case
    result = evaluate_envelope(load_case(path))
    assert len(result.rows) == 4 * 3 * 2 * 2
    assert compare_with_single_runs(tmp_path, doc, result) == {}
    assert result.rows.reasons == {}


def test_critical_conditions_equal_brute_force(envelope_case, tmp_path):
    path, doc = envelope_case
    result = evaluate_envelope(load_case(path))
    best = {key: (-1.0, None) for key, _ in CRITICAL}
    for i in range(len(result.rows)):
        r = analyze(load_case(write_case(tmp_path, single_run_doc(doc, i), "one.yaml")))
        values = single_values(r)
        for key in best:
            if values[key] is not None and values[key] > best[key][0]:
                best[key] = (values[key], i)
    for key, (value, index) in best.items():
        assert result.critical[key]["index"] == index
        assert result.critical[key][key] == pytest.approx(value, rel=1e-12)


FAILING_ENVELOPE = {
    "altitudes": ["0 ft", "30000 ft", "52000 ft"],  # far23 defines U_de to 50,000 ft
    "speeds": [{"speed_point": "VC", "speed": "110 m/s"}],
    "masses": ["1900 kg"],
    "loadings": [
        {"name": "mid"},
        {"name": "unstable", "Cm_alpha": 2.0},  # ω0² < 0 everywhere
        {"name": "heavily damped", "Cm_q": -60.0, "Cm_alphadot": -30.0},  # ζ > 1
    ],
}


@pytest.fixture
def failing_case(tmp_path):
    doc = yaml.safe_load((CASES / "light-twin-dive.yaml").read_text())
    doc["envelope"] = copy.deepcopy(FAILING_ENVELOPE)
    return write_case(tmp_path, doc, "failing.yaml"), doc


def test_refused_conditions_are_rows_with_the_single_run_reason(failing_case, tmp_path):
    path, doc = failing_case
    result = evaluate_envelope(load_case(path))
    refused = compare_with_single_runs(tmp_path, doc, result)
    assert result.rows.reasons == refused
    # what the test's inputs make sure of: the unstable loading fails at every altitude,
    # 52,000 ft fails for every loading, the 'mid' loading is computed below it
    rows = list(result.rows)
    assert all("statically unstable" in rows[i]["reason"] for i in (1, 4, 7))
    assert "above 50000 ft" in rows[6]["reason"] and rows[6]["loading"] == "mid"
    assert rows[0]["reason"] is None and rows[3]["reason"] is None
    assert f"{len(refused)} of 9 conditions could not be evaluated" in " ".join(result.warnings)
    assert {r["index"] for r in result.failed_rows} == set(refused)
    for key in result.critical:  # the critical rows are computed ones
        assert result.critical[key]["reason"] is None


def test_envelope_command_writes_csv_and_critical(envelope_case, tmp_path, run_cli):
    path, _ = envelope_case
    out = tmp_path / "out"
    status, stdout, _ = run_cli("envelope", path, "--out", out)
    assert status == 0
    lines = (out / "light-twin-dive" / "envelope.csv").read_text().splitlines()
    assert len(lines) == 1 + 48 and lines[0] == ",".join(COLUMNS)
    assert not (out / "light-twin-dive" / "envelope.parquet").exists()  # a small envelope
    critical = yaml.safe_load((out / "light-twin-dive" / "envelope.yaml").read_text())
    assert set(critical["critical"]) == {k for k, _ in CRITICAL}
    assert critical["failed"] == 0 and critical["failed_conditions"] == []
    assert "48 conditions; critical" in stdout
    html = (out / "light-twin-dive" / "envelope.html").read_text()
    assert "Critical conditions" in html and "<svg" in html
    assert "http:" not in html and "https:" not in html and "file:" not in html
    assert html.count("<tr>") == 1 + len(CRITICAL)
    from pypdf import PdfReader

    pdf = PdfReader(out / "light-twin-dive" / "envelope.pdf")
    assert "Critical conditions" in pdf.pages[0].extract_text()
    assert sorted(pdf.attachments) == ["env.yaml", "envelope.csv"]
    assert pdf.attachments["envelope.csv"][0].decode().splitlines() == lines


def test_envelope_command_lists_failed_conditions(failing_case, tmp_path, run_cli):
    path, _ = failing_case
    out = tmp_path / "out"
    status, stdout, _ = run_cli("envelope", path, "--out", out)
    assert status == 0  # the other conditions are computed and written
    table = (out / "light-twin-dive" / "envelope.csv").read_text().splitlines()
    failed = [line for line in table[1:] if "statically unstable" in line]
    assert len(failed) == 3
    cells = failed[0].split(",")
    assert cells[len(envelope.CONDITION_COLUMNS)] == ""  # no numbers
    assert "failed); critical" in stdout and "failed: condition 1 " in stdout
    doc = yaml.safe_load((out / "light-twin-dive" / "envelope.yaml").read_text())
    assert doc["failed"] == len(doc["failed_conditions"]) >= 5
    html = (out / "light-twin-dive" / "envelope.html").read_text()
    assert "Failed conditions" in html and "statically unstable" in html
    assert "could not be evaluated" in html  # the warning


def test_large_envelope_writes_parquet_and_attaches_the_summary(
    envelope_case, tmp_path, run_cli, monkeypatch
):
    import hashlib

    import pyarrow.parquet as pq
    from pypdf import PdfReader

    from gustreport.commands import envelope as command

    monkeypatch.setattr(command, "LARGE_TABLE_ROWS", 40)  # 48 conditions: "large"
    path, _ = envelope_case
    out = tmp_path / "out"
    assert run_cli("envelope", path, "--out", out)[0] == 0
    folder = out / "light-twin-dive"
    table = pq.read_table(folder / "envelope.parquet")
    assert table.column_names == list(COLUMNS) and table.num_rows == 48
    rows = list(evaluate_envelope(load_case(path)).rows)
    assert table.to_pylist() == rows
    pdf = PdfReader(folder / "envelope.pdf")
    assert sorted(pdf.attachments) == ["env.yaml", "envelope.yaml"]
    text = " ".join(p.extract_text() for p in pdf.pages)
    assert "only the summary" in " ".join(text.split())
    html = (folder / "envelope.html").read_text()
    for name in ("envelope.csv", "envelope.parquet"):
        sha = hashlib.sha256((folder / name).read_bytes()).hexdigest()
        assert sha in html
        assert yaml.safe_load((folder / "envelope.yaml").read_text())["tables"][name] == {
            "sha256": sha
        }


def test_chunks_and_progress(envelope_case, monkeypatch):
    """Chunk boundaries do not change a value beyond the integrals' rounding, and the
    progress callback counts up to the total."""
    path, _ = envelope_case
    case = load_case(path)
    whole = evaluate_envelope(case)
    monkeypatch.setattr(envelope, "CHUNK", 7)
    seen = []
    chunked = evaluate_envelope(case, lambda done, total: seen.append((done, total)))
    assert seen == [(min(k * 7, 48), 48) for k in range(1, 8)]
    for key in envelope.RESULT_COLUMNS:
        np.testing.assert_allclose(chunked.rows.column(key), whole.rows.column(key), rtol=1e-12)


def test_envelope_rows_view(envelope_case):
    path, _ = envelope_case
    rows = evaluate_envelope(load_case(path)).rows
    assert list(rows[-1]) == list(COLUMNS) and rows[-1]["index"] == 47
    assert rows[2:4] == [rows[2], rows[3]]
    with pytest.raises(IndexError):
        rows[48]
    assert rows.column("speed_point")[:5].tolist() == ["VB"] * 4 + ["VC"]


@pytest.mark.parametrize(
    "edit, fragment",
    [
        (
            lambda e: e.update(altitude_range={"from": "0 ft", "to": "1000 ft", "step": "100 ft"}),
            "exactly one of altitudes and altitude_range",
        ),
        (lambda e: e["speeds"][0].update(speed="80 m/s"), "exactly one of speed"),
        (lambda e: e["loadings"][0].update(Cm_alfa=-1.0), "did you mean 'Cm_alpha'"),
        (
            lambda e: e.update(altitudes=["0 ft", "1000 ft", "300000 ft", "400000 ft"]),
            "envelope.altitudes.2: altitude outside the standard atmosphere",
        ),
    ],
)
def test_envelope_block_validation(tmp_path, edit, fragment):
    doc = yaml.safe_load((CASES / "light-twin-dive.yaml").read_text())
    doc["envelope"] = copy.deepcopy(SMALL_ENVELOPE)
    edit(doc["envelope"])
    with pytest.raises(CaseError, match=fragment.replace("(", r"\(")):
        load_case(write_case(tmp_path, doc))


def test_case_without_envelope(run_cli, tmp_path):
    status, _, stderr = run_cli("envelope", CASES / "paper-sample.yaml", "--out", tmp_path)
    assert status == 2 and "no envelope block" in stderr


def test_progress_bar_on_a_terminal(envelope_case, tmp_path, run_cli, monkeypatch, capsys):
    """A long envelope (more than one chunk) shows a tqdm bar on a terminal's stderr."""
    import io
    import sys

    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    path, _ = envelope_case
    monkeypatch.setattr(envelope, "CHUNK", 10)
    terminal = Terminal()
    monkeypatch.setattr(sys, "stderr", terminal)
    from gustreport.commands.cli import main

    assert main(["envelope", str(path), "--out", str(tmp_path / "out")]) == 0
    import re

    assert re.search(r"100%.*48(\.0)?/48(\.0)? .*condition/s", terminal.getvalue())
    assert "48 conditions; critical" in capsys.readouterr().out


def test_every_condition_failed(tmp_path, run_cli):
    doc = yaml.safe_load((CASES / "light-twin-dive.yaml").read_text())
    doc["envelope"] = {
        "altitudes": ["0 ft", "1000 ft"],
        "speeds": [{"speed_point": "VC", "speed": "110 m/s"}],
        "loadings": [{"name": "unstable", "Cm_alpha": 2.0}],
    }
    status, stdout, stderr = run_cli("envelope", write_case(tmp_path, doc), "--out", tmp_path, "-q")
    assert status == 0 and stderr == ""
    assert "2 conditions (2 failed); none could be evaluated" in stdout
    summary = yaml.safe_load((tmp_path / "light-twin-dive" / "envelope.yaml").read_text())
    assert summary["critical"] == {} and summary["failed"] == 2
