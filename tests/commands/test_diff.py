"""``gustreport diff``: inputs and results that changed between two revisions of a case."""

from __future__ import annotations

import argparse
import csv
import io
from pathlib import Path

import pytest

from gustreport import analyze, load_case
from gustreport.analysis.compare import DESIGN_KEYS, diff_cases
from gustreport.commands import diff
from gustreport.commands.diff import format_diff
from gustreport.commands.pipeline import run_file
from gustreport.version import __version__
from tests.conftest import SAMPLE

KT_EXACT = "474.29805615550754 kt"  # 244 m/s * 3600 / 1852


@pytest.fixture
def diff_cli(capsys):
    """Run the handler registered by ``diff.add_parser``; returns (status, out, err)."""
    parser = argparse.ArgumentParser(prog="gustreport")
    sub = parser.add_subparsers(dest="command", required=True)
    diff.add_parser(sub)

    def run(*args: object) -> tuple[int, str, str]:
        ns = parser.parse_args(["diff", *(str(a) for a in args)])
        status = ns.func(ns)
        out, err = capsys.readouterr()
        return status, out, err

    return run


def edited(folder: Path, name: str, *replacements: tuple[str, str]) -> Path:
    """A copy of the sample case with text replacements (each must apply once)."""
    text = SAMPLE.read_text()
    for old, new in replacements:
        assert text.count(old) == 1, old
        text = text.replace(old, new)
    path = folder / name
    path.write_text(text)
    return path


def csv_rows(text: str) -> list[dict[str, str]]:
    return list(csv.DictReader(io.StringIO(text)))


def test_case_against_itself_is_no_change(diff_cli):
    status, out, err = diff_cli(SAMPLE, SAMPLE)
    assert status == 0, err
    assert "no changes" in out
    assert err == ""


def test_changed_derivative_shows_input_and_design_values(diff_cli, tmp_path):
    new = edited(tmp_path, "new.yaml", ("Cm_alpha: -1.03", "Cm_alpha: -0.9"))
    status, out, err = diff_cli(SAMPLE, new)
    assert status == 1, err
    assert "Inputs that changed" in out and "Design values that changed" in out
    line = next(ln for ln in out.splitlines() if "derivatives.Cm_alpha" in ln)
    assert "-1.03" in line and "-0.9" in line and "+12.62%" in line

    status, out, _ = diff_cli(SAMPLE, new, "--format", "csv")
    assert status == 1
    rows = {(r["section"], r["key"]): r for r in csv_rows(out)}
    cm = rows[("input", "derivatives.Cm_alpha")]
    assert (cm["old"], cm["new"]) == ("-1.03", "-0.9")
    assert float(cm["rel_change"]) == pytest.approx(0.13 / 1.03, rel=1e-12)
    # Design values: the relative change of analyze() of both cases, listed first.
    a = analyze(load_case(SAMPLE)).to_dict()
    b = analyze(load_case(new)).to_dict()
    for key in ("design.delta_n", "design.n_limit_pos", "longitudinal.A_bar_g_per_mps"):
        section, name = key.split(".")
        row = rows[("result", key)]
        expected = (b[section][name] - a[section][name]) / abs(a[section][name])
        assert float(row["rel_change"]) == pytest.approx(expected, rel=1e-12)
        assert float(row["old"]) == a[section][name] and float(row["new"]) == b[section][name]
    result_keys = [r["key"] for r in csv_rows(out) if r["section"] == "result"]
    design = [k for k in result_keys if k in DESIGN_KEYS]
    assert result_keys[: len(design)] == design == [k for k in DESIGN_KEYS if k in design]
    assert "longitudinal.omega0_rad_s" in result_keys[len(design) :]
    assert "case.sha256" not in result_keys and "case.source" not in result_keys


def test_units_rewritten_but_equal_are_no_change(diff_cli, tmp_path):
    new = edited(
        tmp_path, "kt.yaml", ("speed: 244 m/s", f"speed: {KT_EXACT}"), ("arm: 5.4 m", "arm: 540 cm")
    )
    diff = diff_cases(SAMPLE, new)
    assert diff.inputs == () and diff.results == () and not diff.changed
    assert {c.key for c in diff.rewritten} == {"flight.speed", "aircraft.vertical_tail.arm"}
    status, out, err = diff_cli(SAMPLE, new)
    assert status == 0, err
    assert "no changes" in out and "Same value, rewritten" in out and KT_EXACT in out


def test_results_files_of_two_runs(diff_cli, tmp_path):
    new = edited(tmp_path, "new.yaml", ("Cm_alpha: -1.03", "Cm_alpha: -0.9"))
    first = run_file(SAMPLE, tmp_path / "a").folder / "results.yaml"
    again = run_file(SAMPLE, tmp_path / "b").folder / "results.yaml"
    changed = run_file(new, tmp_path / "c").folder / "results.yaml"

    status, out, err = diff_cli(first, again)
    assert (status, err) == (0, "") and "no changes" in out

    status, out, err = diff_cli(first, changed, "--format", "csv")
    assert status == 1, err
    rows = csv_rows(out)
    assert {r["section"] for r in rows} == {"result"}  # results files have no inputs
    assert rows[0]["key"] == "design.delta_n"
    assert float(rows[0]["rel_change"]) == pytest.approx(-0.001017, rel=1e-3)

    # A software version change is a note, not a change.
    bumped = tmp_path / "bumped.yaml"
    text = first.read_text()
    assert f"version: {__version__}\n" in text
    bumped.write_text(text.replace(f"version: {__version__}\n", "version: 9.9.9\n"))
    status, out, _ = diff_cli(first, bumped)
    assert status == 0 and "no changes" in out and "software.version" in out


def test_mixing_a_case_and_a_results_file_is_invalid(diff_cli, tmp_path):
    results = run_file(SAMPLE, tmp_path).folder / "results.yaml"
    status, out, err = diff_cli(SAMPLE, results)
    assert status == 2 and out == ""
    assert err.startswith("error: cannot compare a case file") and "Traceback" not in err


@pytest.mark.parametrize(
    "text", ["a: 1\n", "[1, 2]\n", "schema: [\n", "x: &a 1\ny: *a\n", "\x00"], ids=repr
)
def test_neither_case_nor_results_file_is_invalid(diff_cli, tmp_path, text):
    other = tmp_path / "other.yaml"
    other.write_text(text)
    status, out, err = diff_cli(other, SAMPLE)
    assert status == 2 and out == ""
    assert err.startswith(f"error: {other}") and "Traceback" not in err


def test_invalid_case_is_reported_without_traceback(diff_cli, tmp_path):
    bad = edited(tmp_path, "bad.yaml", ("Cm_alpha: -1.03", "Cm_alpha: 1.03"))  # unstable
    status, out, err = diff_cli(SAMPLE, bad)
    assert status == 2 and out == ""
    assert err.startswith(f"error: {bad}") and "Cm_alpha" in err and "Traceback" not in err


def test_csv_header_and_added_removed_keys(diff_cli, tmp_path):
    new = edited(
        tmp_path,
        "new.yaml",
        ("    arm: 5.4 m\n", "    arm: 5.4 m\n    yaw_radius_of_gyration: 3.1 m\n"),
        ("  beta_max: 10\n", ""),
    )
    status, out, _ = diff_cli(SAMPLE, new, "--format", "csv")
    assert status == 1
    assert out.splitlines()[0] == "section,key,old,new,rel_change"
    rows = {r["key"]: r for r in csv_rows(out) if r["section"] == "input"}
    added = rows["aircraft.vertical_tail.yaw_radius_of_gyration"]
    assert (added["old"], added["new"], added["rel_change"]) == ("", "3.1 m", "")
    removed = rows["turbulence.beta_max"]
    assert (removed["old"], removed["new"]) == ("10", "")
    status, out, _ = diff_cli(SAMPLE, new)
    assert "added" in out and "removed" in out
    assert max(len(line) for line in out.splitlines() if str(new) not in line) <= 100


def test_markdown_has_pipe_tables(diff_cli, tmp_path):
    new = edited(tmp_path, "new.yaml", ("Cm_alpha: -1.03", "Cm_alpha: -0.9"))
    status, out, _ = diff_cli(SAMPLE, new, "--format", "markdown")
    assert status == 1
    lines = out.splitlines()
    assert "### Inputs that changed" in lines and "### Design values that changed" in lines
    assert "| key | old | new | rel. change |" in lines
    assert "| `derivatives.Cm_alpha` | -1.03 | -0.9 | +12.62% |" in lines
    table = [ln for ln in lines if ln.startswith("|")]
    assert all(ln.endswith("|") and ln.count("|") - ln.count("\\|") == 5 for ln in table)


def test_format_diff_rejects_unknown_format():
    with pytest.raises(ValueError, match="unknown format"):
        format_diff(diff_cases(SAMPLE, SAMPLE), "html")  # type: ignore[arg-type]


def test_mission_segments_are_compared_item_by_item(tmp_path):
    old = SAMPLE.parent / "utility-single-us.yaml"
    text = old.read_text()
    assert text.count("P1: 0.4") == 1
    new = tmp_path / "us.yaml"
    new.write_text(text.replace("P1: 0.4", "P1: 0.5"))
    diff = diff_cases(old, new)
    assert [(c.key, c.old, c.new) for c in diff.inputs] == [("mission.segments.1.P1", "0.4", "0.5")]
    assert diff.inputs[0].rel_change == pytest.approx(0.25)
    assert "mission.segments.1.P1" in {c.key for c in diff.results}


def tuned_case(folder: Path, name: str, speed: str = "244 m/s") -> Path:
    """The sample with the tuned discrete gust of 25.341(a) (lists of 40+ numbers)."""
    return edited(
        folder, name,
        ("  speed: 244 m/s\n", f"  speed: {speed}\n  max_operating_altitude: 41000 ft\n"),
        ("  continuous: far25-appendix-g\n",
         "  continuous: far25-appendix-g\n  tuned_gust: far25-341a\n"
         "  flight_profile_alleviation: 0.85\n"),
    )  # fmt: skip


def test_long_number_lists_are_summarised_with_their_largest_change(diff_cli, tmp_path):
    """The tuned gust's H grid, U_ds and peaks per H (40+ numbers each) must not drown the
    text diff: one line each, "[count] smallest–largest", and the relative change of the
    element that changed most; csv keeps the full lists."""
    old, new = tuned_case(tmp_path, "a.yaml"), tuned_case(tmp_path, "b.yaml", "240 m/s")
    d = diff_cases(old, new)
    keys = [c.key for c in d.results]
    design = keys[: keys.index("tuned_gust.delta_n") + 1]
    assert "longitudinal.A_bar_g_per_mps" in design  # DESIGN_KEYS, then the tuned gust's
    assert keys.index("tuned_gust.delta_n") < keys.index("flight.speed_mps")
    peaks = next(c for c in d.results if c.key == "tuned_gust.longitudinal.peak_delta_n")
    rel = [(b - a) / abs(a) for a, b in zip(peaks.old, peaks.new, strict=True)]
    assert peaks.rel_change == max(rel, key=abs)
    # the grid scales with U/omega0, unchanged here: equal to 1e-12, not listed
    assert "tuned_gust.longitudinal.H_m" not in keys
    status, out, _ = diff_cli(old, new, "--format", "text")
    assert status == 1
    line = next(x for x in out.splitlines() if "tuned_gust.longitudinal.peak_delta_n" in x)
    n = len(peaks.old)
    assert f"[{n}] " in line and len(line) <= 110 and line.count(",") == 0
    _, out_csv, _ = diff_cli(old, new, "--format", "csv")
    row = next(r for r in csv_rows(out_csv) if r["key"] == "tuned_gust.longitudinal.peak_delta_n")
    assert row["old"].startswith("[") and row["old"].count(",") == n - 1
