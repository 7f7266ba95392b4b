"""``gustreport diff`` exits as ``diff(1)`` does: 0 same, 1 different, 2 invalid input,
3 internal error (README, "Command line"). A crash must never read as "changed"
(issue 17: exit 1 on an internal error survived as status 3 was never tested)."""

from __future__ import annotations

import pytest

from gustreport.commands import diff as diff_command
from tests.conftest import SAMPLE, edited_sample


def test_an_internal_error_of_diff_is_status_3(run_cli, tmp_path, monkeypatch):
    def broken(old, new):
        raise RuntimeError("comparison broke")

    monkeypatch.setattr(diff_command, "diff_cases", broken)
    status, out, err = run_cli("diff", SAMPLE, SAMPLE)
    assert status == 3
    assert out == ""
    assert f"internal error while comparing {SAMPLE} and {SAMPLE}" in err
    assert "RuntimeError: comparison broke" in err and "Traceback" in err


def test_a_formatting_crash_is_status_3_too(run_cli, tmp_path, monkeypatch):
    """A crash after the comparison (while printing) is internal as well, not 'changed'."""
    new = edited_sample(tmp_path / "new.yaml", ("Cm_alpha: -1.03", "Cm_alpha: -0.9"))

    def broken(diff, fmt):
        raise KeyError("column")

    monkeypatch.setattr(diff_command, "format_diff", broken)
    status, _, err = run_cli("diff", SAMPLE, new)
    assert status == 3 and "KeyError" in err


@pytest.mark.parametrize(("edit", "status"), [(None, 0), (("Cm_q: -6.8", "Cm_q: -7.0"), 1)])
def test_same_and_changed_are_0_and_1(run_cli, tmp_path, edit, status):
    new = edited_sample(tmp_path / "new.yaml", *([edit] if edit else []))
    assert run_cli("diff", SAMPLE, new)[0] == status


def test_invalid_input_is_status_2(run_cli, tmp_path):
    bad = edited_sample(tmp_path / "bad.yaml", ("wing_area: 31.8 m^2", "wing_aera: 31.8 m^2"))
    status, _, err = run_cli("diff", SAMPLE, bad)
    assert status == 2 and err.startswith(f"error: {bad}: aircraft.wing_aera: unknown key")
