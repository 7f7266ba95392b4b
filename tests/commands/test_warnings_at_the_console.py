"""Warnings and notices reach the console: ``<id>: warning: <text>`` and
``<id>: notice: <text>`` on stderr, one line each, after the case's own lines, for
``run`` (single and batch), ``envelope`` and ``verify``; ``--quiet`` silences them;
``--strict`` refuses a case with warnings (exit 2, nothing written, the warnings as the
reasons) and never one with notices only."""

from __future__ import annotations

import csv
import subprocess
import sys

import yaml

from tests.conftest import CASES, ROOT, files_under, sample_doc, write_case


def questionable_doc() -> dict:
    """The issue's examples of silent assumptions: beta_max 2, a density 43% off ISA at
    the given altitude, a 1750 ft scale; yaw radius of gyration not given."""
    doc = sample_doc()
    doc["id"] = "questionable"
    doc["turbulence"]["beta_max"] = 2
    doc["turbulence"]["scale"] = "1750 ft"
    doc["flight"]["density"] = "0.675 kg/m^3"
    doc["flight"]["altitude"] = "10000 m"  # ISA 0.4135 kg/m^3: +63%
    return doc


def clean_doc() -> dict:
    """utility-single-us with the radius of gyration given: no warning left, one notice
    (the longitudinal ζ = 0.84 is outside the paper's charts)."""
    doc = yaml.safe_load((CASES / "utility-single-us.yaml").read_text())
    doc["aircraft"]["vertical_tail"]["yaw_radius_of_gyration"] = "4.65 ft"
    return doc


# Fragments of the warnings the questionable case must carry, by the key they name.
EXPECTED_WARNINGS = ("turbulence.beta_max", "turbulence.scale", "flight.density",
                     "aircraft.vertical_tail.yaw_radius_of_gyration")  # fmt: skip


def _analyzed(path):
    from gustreport import analyze, load_case

    return analyze(load_case(path))


def _results(out, case_id):
    return yaml.safe_load((out / case_id / "results.yaml").read_text())


def test_run_prints_every_warning_and_notice_of_the_results(tmp_path, run_cli):
    out = tmp_path / "out"
    path = write_case(tmp_path, questionable_doc())
    status, stdout, stderr = run_cli("run", path, "--out", out, "--no-pdf")
    assert status == 0
    assert stdout.startswith("questionable: Ā_n = ")
    results = _results(out, "questionable")
    expected = [f"questionable: warning: {w}" for w in results["warnings"]]
    expected += [f"questionable: notice: {n}" for n in results["notices"]]
    assert stderr.splitlines() == expected
    for key in EXPECTED_WARNINGS:
        assert any(line.startswith(f"questionable: warning: {key}") for line in expected), key
    assert len(results["warnings"]) == len(EXPECTED_WARNINGS)


def test_notices_are_printed_as_notices(tmp_path, run_cli):
    path = write_case(tmp_path, clean_doc())
    status, _, stderr = run_cli("run", path, "--out", tmp_path / "out", "--no-pdf")
    assert status == 0
    results = _results(tmp_path / "out", "utility-single-us")
    assert results["warnings"] == []
    assert stderr.splitlines() == [f"utility-single-us: notice: {n}" for n in results["notices"]]
    assert (
        "utility-single-us: notice: longitudinal: zeta = 0.8367 is outside the paper's "
        "charts (0.005 to 0.5); the integrals are computed exactly all the same"
    ) in stderr.splitlines()


def test_warnings_come_after_the_case_lines(tmp_path):
    """Seen as a user sees it, stdout and stderr in one stream (2>&1)."""
    path = write_case(tmp_path, questionable_doc())
    merged = subprocess.run(
        [sys.executable, "-m", "gustreport", "run", str(path), "--out", str(tmp_path / "o"),
         "--no-pdf"],
        cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, check=False,
    ).stdout.splitlines()  # fmt: skip
    assert merged[0].startswith("questionable: Ā_n = ")
    assert merged[1] == "  wrote o/questionable/results.yaml"
    kinds = [line.split(": ")[1] for line in merged[2:]]
    assert kinds and set(kinds) <= {"warning", "notice"}, merged
    assert kinds == sorted(kinds, key=lambda k: k != "warning")  # the warnings first


def test_quiet_silences_warnings_and_notices(tmp_path, run_cli):
    path = write_case(tmp_path, questionable_doc())
    status, stdout, stderr = run_cli("run", path, "--out", tmp_path / "out", "--no-pdf", "-q")
    assert status == 0 and stderr == ""
    assert stdout.startswith("questionable: Ā_n = ") and "wrote" in stdout
    # Silenced on the console only: the results keep them.
    assert len(_results(tmp_path / "out", "questionable")["warnings"]) == 4


def test_strict_refuses_a_case_with_warnings_and_writes_nothing(tmp_path, run_cli):
    out = tmp_path / "out"
    path = write_case(tmp_path, questionable_doc())
    status, stdout, stderr = run_cli("run", path, "--out", out, "--strict")
    assert status == 2 and stdout == ""
    first, *reasons = stderr.splitlines()
    assert first.startswith(f"error: {path}: refused by --strict: 4 warnings")
    assert len(reasons) == 4 and all(r.startswith("  warning: ") for r in reasons)
    for key in EXPECTED_WARNINGS:
        assert any(r.startswith(f"  warning: {key}") for r in reasons), key
    assert not out.exists() or files_under(out) == []


def test_strict_passes_a_case_with_notices_only(tmp_path, run_cli):
    path = write_case(tmp_path, clean_doc())
    status, _, stderr = run_cli("run", path, "--out", tmp_path / "out", "--no-pdf", "--strict")
    assert status == 0
    assert stderr.startswith("utility-single-us: notice: ")


def test_strict_in_a_batch_refuses_only_the_cases_with_warnings(tmp_path, run_cli):
    out = tmp_path / "out"
    bad = write_case(tmp_path, questionable_doc(), "q.yaml")
    good = write_case(tmp_path, clean_doc(), "u.yaml")
    status, _, stderr = run_cli("run", bad, good, "--out", out, "--no-pdf", "--strict",
                                "--jobs", "2")  # fmt: skip
    assert status == 2
    assert not (out / "questionable").exists()
    assert (out / "utility-single-us" / "results.yaml").is_file()
    assert "refused by --strict: 4 warnings" in stderr
    rows = {r["case_file"]: r for r in csv.DictReader((out / "summary.csv").open())}
    assert rows[str(bad)]["status"] == "invalid" and rows[str(good)]["status"] == "ok"
    assert rows[str(bad)]["message"].count("\n  warning: ") == 4
    assert rows[str(bad)]["id"] == "questionable"  # read before it was refused: named


def test_strict_refuses_an_up_to_date_case_with_warnings(tmp_path, run_cli):
    """Outputs of an earlier run without --strict do not make a strict rerun pass."""
    out = tmp_path / "out"
    path = write_case(tmp_path, questionable_doc())
    assert run_cli("run", path, "--out", out, "--no-pdf")[0] == 0
    before = (out / "questionable" / "results.yaml").read_bytes()
    status, _, stderr = run_cli("run", path, "--out", out, "--no-pdf", "--strict")
    assert status == 2 and "refused by --strict: 4 warnings" in stderr
    assert (out / "questionable" / "results.yaml").read_bytes() == before  # left intact


def test_a_batch_prints_each_case_warnings(tmp_path, run_cli):
    q = write_case(tmp_path, questionable_doc(), "q.yaml")
    u = write_case(tmp_path, clean_doc(), "u.yaml")
    status, _, stderr = run_cli("run", q, u, "--out", tmp_path / "out", "--no-pdf",
                                "--jobs", "2")  # fmt: skip
    assert status == 0
    lines = stderr.splitlines()
    assert sum(line.startswith("questionable: warning: ") for line in lines) == 4
    notices = _analyzed(u).notices
    assert notices  # the longitudinal ζ = 0.84, the supplementary continuous basis, ...
    assert sum(line.startswith("utility-single-us: notice: ") for line in lines) == len(notices)


def test_skipped_cases_still_say_their_warnings(tmp_path, run_cli):
    path = write_case(tmp_path, questionable_doc())
    run_cli("run", path, "--out", tmp_path / "out", "--no-pdf")
    status, stdout, stderr = run_cli("run", path, "--out", tmp_path / "out", "--no-pdf")
    assert status == 0 and "up to date" in stdout
    assert sum(line.startswith("questionable: warning: ") for line in stderr.splitlines()) == 4


def test_envelope_strict_refuses_before_evaluating(tmp_path, run_cli):
    out = tmp_path / "out"
    status, stdout, stderr = run_cli("envelope", CASES / "light-twin-dive.yaml", "--out", out,
                                     "--strict")  # fmt: skip
    assert status == 2 and stdout == ""
    # a normal-category twin: the tail gust at V_D is not required, no warning about it
    assert _analyzed(CASES / "light-twin-dive.yaml").warnings == (
        "aircraft.vertical_tail.yaw_radius_of_gyration not given: sqrt(I_zz/m) used",
    )
    assert "refused by --strict: 1 warning " in stderr
    assert "  warning: aircraft.vertical_tail.yaw_radius_of_gyration not given" in stderr
    assert not out.exists()


def test_envelope_prints_the_case_warnings_after_its_summary(tmp_path, run_cli, monkeypatch):
    """The envelope report is not what this test is about: rendering is replaced by an
    empty document set, the evaluation and the console are real."""
    import gustreport.render.envelope as render

    monkeypatch.setattr(render, "render_envelope", lambda *a, **k: {})
    case = CASES / "light-twin-dive.yaml"
    status, stdout, stderr = run_cli("envelope", case, "--out", tmp_path / "out")
    assert status == 0
    assert stdout.startswith("light-twin-dive: 378 conditions; critical:")
    # the envelope's warnings and notices, as envelope.yaml records them
    summary = yaml.safe_load((tmp_path / "out" / "light-twin-dive" / "envelope.yaml").read_text())
    expected = [f"light-twin-dive: warning: {w}" for w in summary["warnings"]]
    expected += [f"light-twin-dive: notice: {n}" for n in summary["notices"]]
    assert stderr.splitlines() == expected
    assert any("conditions have parameters outside the paper's charts" in n
               for n in summary["notices"])  # fmt: skip
    assert expected[0] == (
        "light-twin-dive: warning: aircraft.vertical_tail.yaw_radius_of_gyration not given: "
        "sqrt(I_zz/m) used"
    )


def test_verify_strict_refuses_before_simulating(tmp_path, run_cli, monkeypatch):
    import gustreport.analysis.verification as verification

    def never(*args, **kwargs):
        raise AssertionError("the simulation must not start")

    monkeypatch.setattr(verification, "verify_case", never)
    path = write_case(tmp_path, questionable_doc())
    status, _, stderr = run_cli("verify", path, "--out", tmp_path / "out", "--strict")
    assert status == 2 and "refused by --strict: 4 warnings" in stderr
    assert not (tmp_path / "out").exists()


def test_verify_prints_warnings_after_its_lines(tmp_path, run_cli):
    status, stdout, stderr = run_cli("verify", ROOT / "cases" / "paper-sample.yaml",
                                     "--out", tmp_path / "out", "--duration", "240")  # fmt: skip
    assert status == 0 and "Monte Carlo" in stdout
    results = _analyzed(ROOT / "cases" / "paper-sample.yaml")
    expected = [f"paper-sample: warning: {w}" for w in results.warnings]
    expected += [f"paper-sample: notice: {n}" for n in results.notices]
    assert stderr.splitlines() == expected
    assert expected[0] == (
        "paper-sample: warning: aircraft.vertical_tail.yaw_radius_of_gyration not given: "
        "sqrt(I_zz/m) used"
    )
    status, _, stderr = run_cli("verify", ROOT / "cases" / "paper-sample.yaml", "--out",
                                tmp_path / "out", "--duration", "240", "--quiet")  # fmt: skip
    assert status == 0 and stderr == ""


def test_every_case_command_has_strict_and_quiet():
    from gustreport.commands.cli import build_parser

    parser = build_parser()
    for command in ("run", "envelope", "verify", "validate"):
        args = parser.parse_args([command, "x.yaml", "--strict", "--quiet"])
        assert args.strict and args.quiet, command
        assert not parser.parse_args([command, "x.yaml"]).strict, command
