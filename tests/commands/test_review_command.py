"""``gustreport review``: file to file and against a git revision, the files it writes,
the summary it prints, its exit statuses and its errors. Every git test builds its own
repository in a temporary folder (never this repository's history)."""

from __future__ import annotations

import hashlib
import os
import subprocess
from pathlib import Path

import pytest

from gustreport.commands import review as review_command
from gustreport.output.folder import MANIFEST_FILE, REVIEW_HTML, REVIEW_PDF
from gustreport.render import review as review_render
from tests.conftest import SAMPLE, files_under, need_tool
from tests.conftest import edited_sample as edited

COMMIT_DATE = "2026-01-02T03:04:05+00:00"


def need_git() -> str:
    return need_tool("git", "git")


@pytest.fixture
def quick_render(monkeypatch):
    """The HTML only (the PDF has its own tests in tests/render): keeps this file fast."""

    def render(review):
        when = review_render.report_datetime()
        [html] = review_render.render_review_documents(review, when, (False,))
        return {REVIEW_HTML: html.encode(), REVIEW_PDF: b"%PDF-1.7 (not rendered in this test)"}

    monkeypatch.setattr(review_render, "render_review", render)


class Repo:
    """A git repository in a temporary folder, isolated from the user's git settings."""

    def __init__(self, root: Path) -> None:
        self.root = root
        self.git("init", "-q")

    def git(self, *args: str) -> str:
        return subprocess.run(
            ["git", *args], cwd=self.root, check=True, capture_output=True, text=True
        ).stdout.strip()

    def commit(self, message: str) -> str:
        self.git("add", "-A")
        self.git("commit", "-q", "-m", message)
        return self.git("rev-parse", "HEAD")


@pytest.fixture
def repo(tmp_path, monkeypatch) -> Repo:
    need_git()
    for name, value in {
        "GIT_CONFIG_GLOBAL": os.devnull,
        "GIT_CONFIG_NOSYSTEM": "1",
        "GIT_AUTHOR_NAME": "A. Engineer",
        "GIT_AUTHOR_EMAIL": "a@example.org",
        "GIT_COMMITTER_NAME": "A. Engineer",
        "GIT_COMMITTER_EMAIL": "a@example.org",
        "GIT_AUTHOR_DATE": COMMIT_DATE,
        "GIT_COMMITTER_DATE": COMMIT_DATE,
    }.items():
        monkeypatch.setenv(name, value)
    root = tmp_path / "repo"
    root.mkdir()
    return Repo(root)


# --------------------------------------------------------------------------------------
# File to file
# --------------------------------------------------------------------------------------


def test_file_to_file_writes_both_files_and_prints_the_summary(run_cli, tmp_path, quick_render):
    new = edited(tmp_path / "new.yaml", ("Cm_alpha: -1.03", "Cm_alpha: -0.9"))
    out = tmp_path / "out"
    status, stdout, err = run_cli("review", SAMPLE, new, "--out", out)
    assert status == 1, err
    lines = stdout.splitlines()
    assert lines[0].startswith("paper-sample: 1 input changed, 5 of 13 design values changed")
    assert lines[0].endswith("no flags")
    folder = out / "paper-sample"
    assert lines[1:] == [f"  wrote {folder / REVIEW_HTML}", f"  wrote {folder / REVIEW_PDF}"]
    assert files_under(out) == [folder / MANIFEST_FILE, folder / REVIEW_HTML, folder / REVIEW_PDF]
    html = (folder / REVIEW_HTML).read_text(encoding="utf-8")
    assert "derivatives.Cm_alpha" in html and str(new) in html
    assert err == ""


def test_no_change_review_exits_0_and_is_still_written(run_cli, tmp_path, quick_render):
    same = tmp_path / "same.yaml"
    same.write_text("# only a comment added\n" + SAMPLE.read_text(encoding="utf-8"))
    status, stdout, _ = run_cli("review", SAMPLE, same, "--out", tmp_path / "out")
    assert status == 0
    assert stdout.splitlines()[0] == "paper-sample: no change in inputs or results"
    html = (tmp_path / "out" / "paper-sample" / REVIEW_HTML).read_text(encoding="utf-8")
    assert "No change in inputs or results" in html


def test_a_flagged_review_names_its_flags_in_the_summary(run_cli, tmp_path, quick_render):
    new = edited(tmp_path / "tail.yaml", ("lift_curve_slope: 3.0", "lift_curve_slope: 5.0"))
    status, stdout, _ = run_cli("review", SAMPLE, new, "--out", tmp_path / "out")
    assert status == 1
    assert "2 flags: Y_VT now governed by the Pratt discrete gust" in stdout.splitlines()[0]


def test_by_default_a_review_leaves_the_issued_reports_alone(
    run_cli, tmp_path, quick_render, monkeypatch
):
    """run A, then review A -> B: out/<id>/ still holds A's run, the review is in
    out/reviews/<id>/."""
    monkeypatch.chdir(tmp_path)
    new = edited(tmp_path / "new.yaml", ("Cm_alpha: -1.03", "Cm_alpha: -0.9"))
    assert run_cli("run", SAMPLE, "--no-pdf", "-q")[0] == 0
    issued = (tmp_path / "out" / "paper-sample" / "results.yaml").read_bytes()
    status, stdout, err = run_cli("review", SAMPLE, new)
    assert status == 1, err
    assert "  wrote out/reviews/paper-sample/review.html" in stdout.splitlines()
    assert (tmp_path / "out" / "reviews" / "paper-sample" / REVIEW_HTML).is_file()
    assert (tmp_path / "out" / "paper-sample" / "results.yaml").read_bytes() == issued


def test_a_review_into_a_folder_of_another_revisions_run_is_refused(run_cli, tmp_path):
    out = tmp_path / "out"
    new = edited(tmp_path / "new.yaml", ("Cm_alpha: -1.03", "Cm_alpha: -0.9"))
    assert run_cli("run", SAMPLE, "--no-pdf", "--out", out)[0] == 0
    before = files_under(out)
    status, _, err = run_cli("review", SAMPLE, new, "--out", out)
    assert status == 2
    assert "holds results.yaml of another revision of the case" in err
    assert "would remove them" in err and "out/reviews" in err
    assert files_under(out) == before
    # the same revision's folder takes the review beside the run's files
    status, _, err = run_cli("review", new, SAMPLE, "--out", out)
    assert status == 1, err
    assert {"results.yaml", REVIEW_HTML, REVIEW_PDF} <= {
        p.name for p in (out / "paper-sample").iterdir()
    }


def test_revisions_with_different_ids_are_named_in_a_notice(run_cli, tmp_path, quick_render):
    new = edited(tmp_path / "renamed.yaml", ("id: paper-sample", "id: sample-rev-b"))
    status, _, err = run_cli("review", SAMPLE, new, "--out", tmp_path / "out")
    assert status == 1
    assert err.startswith(
        "sample-rev-b: notice: the revisions have different case ids "
        "('paper-sample' → 'sample-rev-b')"
    )
    assert (tmp_path / "out" / "sample-rev-b" / REVIEW_HTML).is_file()


def test_the_real_renderer_writes_a_pdf(run_cli, tmp_path, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1765000000")
    new = edited(tmp_path / "new.yaml", ("Cm_alpha: -1.03", "Cm_alpha: -0.9"))
    status, _, err = run_cli("review", SAMPLE, new, "--out", tmp_path / "out")
    assert status == 1, err
    assert (tmp_path / "out" / "paper-sample" / REVIEW_PDF).read_bytes().startswith(b"%PDF-1.7")


# --------------------------------------------------------------------------------------
# Against a git revision
# --------------------------------------------------------------------------------------


def test_since_a_git_revision_reads_the_committed_file(run_cli, repo, tmp_path, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1765000000")
    case = edited(repo.root / "cases" / "paper-sample.yaml")
    first = repo.commit("first issue <of the case>")
    edited(case, ("Cm_alpha: -1.03", "Cm_alpha: -0.9"))
    second = repo.commit("Cm_alpha from the wind-tunnel test")
    # The working tree moves on again: the review is HEAD~1 -> the file as it is now.
    edited(case, ("Cm_alpha: -1.03", "Cm_alpha: -0.95"))
    out = tmp_path / "out"
    monkeypatch.chdir(repo.root)
    status, stdout, err = run_cli(
        "review", "cases/paper-sample.yaml", "--since", "HEAD~1", "--out", out
    )
    assert status == 1, err
    assert stdout.startswith("paper-sample: 1 input changed")
    html = (out / "paper-sample" / REVIEW_HTML).read_text(encoding="utf-8")
    assert "HEAD~1:cases/paper-sample.yaml" in html and first in html and second not in html
    assert COMMIT_DATE in html and "git revision HEAD~1" in html
    assert "first issue &lt;of the case&gt;" in html  # the commit subject, escaped
    assert "−1.03" in html or "-1.03" in html
    assert "-0.95" in html and "-0.9<" not in html

    from pypdf import PdfReader

    attachments = PdfReader(out / "paper-sample" / REVIEW_PDF).attachments
    committed = subprocess.run(
        ["git", "show", f"{first}:cases/paper-sample.yaml"],
        cwd=repo.root, check=True, capture_output=True,
    ).stdout  # fmt: skip
    assert attachments["old-paper-sample.yaml"][0] == committed == SAMPLE.read_bytes()
    assert attachments["paper-sample.yaml"][0] == case.read_bytes()
    old_results = attachments["old-results.yaml"][0].decode()
    assert "Cm_alpha" not in old_results and "source: paper-sample.yaml" in old_results
    assert hashlib.sha256(committed).hexdigest() in html

    # The old revision went through a temporary file: nothing of it reaches the output,
    # and a second review gives the same bytes.
    again = tmp_path / "again"
    assert run_cli("review", "cases/paper-sample.yaml", "--since", "HEAD~1", "--out", again)[0] == 1
    for name in (REVIEW_HTML, REVIEW_PDF):
        assert (again / "paper-sample" / name).read_bytes() == (
            out / "paper-sample" / name
        ).read_bytes()
    assert "gustreport-review-" not in html


def test_since_head_of_an_unchanged_file_is_no_change(run_cli, repo, tmp_path, quick_render):
    case = edited(repo.root / "case.yaml")
    repo.commit("case")
    status, stdout, err = run_cli("review", case, "--since", "HEAD", "--out", tmp_path / "out")
    assert status == 0, err
    assert stdout.splitlines()[0] == "paper-sample: no change in inputs or results"


@pytest.mark.parametrize(
    ("setup", "since", "message"),
    [
        ("untracked", "HEAD", "the file is not tracked by git"),
        ("committed", "no-such-branch", "the revision does not exist"),
        ("committed", "-p", "not a git revision"),
        ("committed", "HEAD~1", "the file did not exist at revision HEAD~1"),
    ],
)
def test_git_revisions_that_cannot_be_read_are_input_errors(
    run_cli, repo, tmp_path, setup, since, message
):
    edited(repo.root / "other.yaml")
    repo.commit("other")
    case = edited(repo.root / "case.yaml")
    if setup == "committed":  # in HEAD, not in HEAD~1
        repo.commit("case")
    out = tmp_path / "out"
    status, stdout, err = run_cli("review", case, f"--since={since}", "--out", out)
    assert status == 2
    assert err.startswith(f"error: {case}: --since: {message}"), err
    assert "Traceback" not in err and stdout == "" and not out.exists()


def test_a_file_outside_any_repository_is_an_input_error(run_cli, tmp_path, monkeypatch):
    need_git()
    monkeypatch.setenv("GIT_CEILING_DIRECTORIES", str(tmp_path))
    case = edited(tmp_path / "loose" / "case.yaml")
    status, _, err = run_cli("review", case, "--since", "HEAD", "--out", tmp_path / "out")
    assert status == 2
    assert "not in a git repository" in err and "Traceback" not in err


def test_git_missing_is_an_input_error(run_cli, tmp_path, monkeypatch):
    monkeypatch.setattr(review_command.shutil, "which", lambda name: None)
    status, _, err = run_cli("review", SAMPLE, "--since", "HEAD", "--out", tmp_path / "out")
    assert status == 2
    assert "git is not installed" in err


# --------------------------------------------------------------------------------------
# Invalid input and internal errors
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("only.yaml",), "review takes two case files (OLD NEW), got 1"),
        (("a.yaml", "b.yaml", "c.yaml"), "review takes two case files (OLD NEW), got 3"),
        (("a.yaml", "b.yaml", "--since", "HEAD"), "with --since, review takes one case file"),
    ],
)
def test_wrong_number_of_files_is_an_input_error(run_cli, tmp_path, args, message):
    status, _, err = run_cli("review", *args, "--out", tmp_path / "out")
    assert status == 2 and message in err


def test_an_invalid_case_is_an_input_error_and_nothing_is_written(run_cli, tmp_path):
    bad = edited(tmp_path / "bad.yaml", ("wing_area: 31.8 m^2", "wing_aera: 31.8 m^2"))
    out = tmp_path / "out"
    status, stdout, err = run_cli("review", SAMPLE, bad, "--out", out)
    assert status == 2 and stdout == ""
    assert err.startswith(f"error: {bad}: aircraft.wing_aera: unknown key")
    assert not out.exists()


def test_an_internal_error_is_status_3_with_a_traceback(run_cli, tmp_path, monkeypatch):
    def broken(review):
        raise RuntimeError("renderer broke")

    monkeypatch.setattr(review_render, "render_review", broken)
    status, _, err = run_cli("review", SAMPLE, SAMPLE, "--out", tmp_path / "out")
    assert status == 3
    assert "internal error while reviewing" in err and "RuntimeError: renderer broke" in err
    assert not (tmp_path / "out").exists()


def test_the_command_line_dispatches_review():
    from gustreport.commands.cli import build_parser

    args = build_parser().parse_args(["review", "case.yaml", "--since", "HEAD~2"])
    assert args.func is review_command.cmd_review
    assert (args.files, args.since) == ([Path("case.yaml")], "HEAD~2")
    assert args.out == Path("out", "reviews")  # beside the runs' out/<id>/, not in them
