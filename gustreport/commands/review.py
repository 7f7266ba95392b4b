"""``gustreport review OLD NEW`` and ``gustreport review CASE --since REV``: a review
document of what a revision of a case changed, ``DIR/<id>/review.html`` and
``review.pdf`` (the comparison is :mod:`gustreport.analysis.review`).

With ``--since REV`` the old revision is the file as committed at REV
(``git show REV:path``), the new one the file in the working tree.

Exit status as ``diff``: 0 nothing changed, 1 changed, 2 invalid input (including a
revision that does not exist, a file git does not track, git missing), 3 internal error
(see :mod:`gustreport.commands.common`).
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

from gustreport.analysis.review import GitOrigin, Review, review_cases
from gustreport.case.yaml_strict import MAX_CASE_BYTES
from gustreport.commands.common import (
    EXIT_CHANGED,
    EXIT_DIFF_INTERNAL,
    EXIT_SAME,
    Subparsers,
    command,
    out_option,
    print_messages,
    shown_path,
)
from gustreport.errors import CaseError
from gustreport.output.folder import MANIFEST_FILE, REVIEW_HTML, REVIEW_PDF, OutputFolder

REVIEWS_OUT = Path("out", "reviews")
"""The default output folder of reviews: a folder of its own, because an output folder
holds one revision of a case, and out/<id>/ holds the reports a run issued (often of the
old revision under review)."""

GIT_TIMEOUT_S = 60.0
"""A git command that takes longer than this is taken for a hung one (a network file
system, a lock): an input problem to report, not a wait forever."""


def add_parser(subparsers: Subparsers) -> argparse.ArgumentParser:
    """Register ``review OLD NEW [--out DIR]`` / ``review CASE --since REV [--out DIR]``."""
    parser = subparsers.add_parser(
        "review",
        help="write a review document of what a revision of a case changed",
        description="Review a revision of a case: two case files (OLD NEW), or one case "
        "file and an earlier git revision of it (CASE --since REV, read with "
        "'git show REV:path'). Writes DIR/<id>/review.html and review.pdf (PDF/A, both "
        "revisions and their results attached) and prints a one-line summary. Exit "
        "status: 0 no change, 1 changed, 2 invalid input, 3 internal error.",
    )
    parser.add_argument(
        "files",
        nargs="+",
        type=Path,
        metavar="FILE",
        help="OLD NEW (two case files), or CASE with --since",
    )
    parser.add_argument(
        "--since",
        metavar="REV",
        help="review CASE against its git revision REV (a commit, tag or branch, HEAD~1)",
    )
    out_option(parser, default=REVIEWS_OUT)  # beside the runs' out/<id>/ folders
    parser.set_defaults(func=cmd_review)
    return parser


@command(lambda args: f"reviewing {' '.join(map(str, args.files))}", EXIT_DIFF_INTERNAL)
def cmd_review(args: argparse.Namespace) -> int:
    """Handler of ``gustreport review``: write the review, print the summary.

    Returns
    -------
    int
        0 no change, 1 changed, 2 invalid input, 3 internal error.
    """
    review = _review(args.files, args.since)
    from gustreport.render.review import render_review  # WeasyPrint only when it is used

    folder = OutputFolder(args.out, review.new.case.id)
    _refuse_other_revisions_outputs(folder, review.new.case.sha256)
    files = render_review(review)
    written = folder.write(files, revision=review.new.case.sha256)
    print(review.summary())
    for path in written:
        print(f"  wrote {shown_path(path)}")
    old_id, new_id = review.old.case.id, review.new.case.id
    if old_id != new_id:  # a renamed case, or two different airplanes: say which
        notice = (
            f"the revisions have different case ids ({old_id!r} → {new_id!r}): the review "
            "is filed under the new one; check that both files are revisions of one case"
        )
        print_messages(new_id, (), (notice,), quiet=False)
    return EXIT_CHANGED if review.changed else EXIT_SAME


def _refuse_other_revisions_outputs(folder: OutputFolder, revision: str) -> None:
    """A review is written into a folder of the new revision; files the program wrote
    there for another revision (a run's reports) would be removed: refuse instead."""
    current = folder.manifest()
    if current is None or current.revision == revision:
        return
    others = sorted(set(current.files) - {REVIEW_HTML, REVIEW_PDF, MANIFEST_FILE})
    if others:
        raise CaseError(
            f"{folder.path} holds {', '.join(others)} of another revision of the case "
            f"(sha256 {(current.revision or '?')[:12]}…); writing the review there would "
            "remove them",
            key="--out",
            value=str(folder.path.parent),
            expected=f"an output folder for reviews (the default, {REVIEWS_OUT})",
        )


def _review(files: list[Path], since: str | None) -> Review:
    if since is None:
        if len(files) != 2:
            raise CaseError(
                f"review takes two case files (OLD NEW), got {len(files)}",
                expected="'gustreport review OLD NEW' or 'gustreport review CASE --since REV'",
            )
        return review_cases(files[0], files[1])
    if len(files) != 1:
        raise CaseError(
            f"with --since, review takes one case file, got {len(files)}",
            key="--since",
            expected="'gustreport review CASE --since REV'",
        )
    case = files[0]
    data, origin = read_git_revision(case, since)
    with tempfile.TemporaryDirectory(prefix="gustreport-review-") as tmp:
        old = Path(tmp) / case.name
        old.write_bytes(data)
        return review_cases(
            old,
            case,
            old_label=f"{origin.revision}:{origin.path}",
            old_origin="git",
            old_git=origin,
            new_origin="working tree",
        )


# --------------------------------------------------------------------------------------
# git
# --------------------------------------------------------------------------------------


def read_git_revision(case: Path, revision: str) -> tuple[bytes, GitOrigin]:
    """The bytes of ``case`` as committed at ``revision`` (``git show REV:path``) and
    where they come from.

    Raises
    ------
    CaseError
        git is not installed; the file does not exist or is not in a git repository;
        the revision does not exist; the file is not tracked by git, or did not exist at
        that revision; it is larger than a case file may be.
    """
    if shutil.which("git") is None:
        raise CaseError(
            "git is not installed (or not on PATH): --since reads the old revision with git",
            key="--since",
            expected="git on PATH, or two case files: 'gustreport review OLD NEW'",
        )
    if revision.strip() == "" or revision.startswith("-"):
        # Never let a revision be read as an option of git.
        raise CaseError(
            "not a git revision",
            file=str(case),
            key="--since",
            value=revision,
            expected="a commit, tag or branch",
        )
    if not case.is_file():
        raise CaseError("cannot read the case file: no such file", file=str(case))
    resolved = case.resolve()
    found = _run_git(resolved.parent, "rev-parse", "--show-toplevel")
    if found.returncode != 0:
        said = " ".join(found.stderr.decode("utf-8", "replace").split())
        raise CaseError(
            f"not in a git repository, or git refuses it ({said}): --since needs the case "
            "file's git history",
            file=str(case),
            key="--since",
        )
    top = Path(found.stdout.decode("utf-8", "replace").strip()).resolve()
    path = resolved.relative_to(top).as_posix()
    commit_text = _git(top, "rev-parse", "--verify", "--quiet", f"{revision}^{{commit}}")
    if commit_text is None:
        raise CaseError(
            "the revision does not exist in the case file's repository",
            file=str(case),
            key="--since",
            value=revision,
            expected="a commit, tag or branch of that repository",
        )
    commit = commit_text.decode("ascii").strip()
    if _git(top, "cat-file", "-e", f"{commit}:{path}") is None:
        tracked = _git(top, "ls-files", "--error-unmatch", "--", path) is not None
        raise CaseError(
            f"the file did not exist at revision {revision} (commit {commit[:12]})"
            if tracked
            else "the file is not tracked by git, so it has no earlier revision",
            file=str(case),
            key="--since",
            value=revision,
            expected=f"a revision that holds {path}" if tracked else "a file committed to git",
        )
    size = int(_git_bytes(top, "cat-file", "-s", f"{commit}:{path}"))
    if size > MAX_CASE_BYTES:
        raise CaseError(
            f"the file at revision {revision} is larger than {MAX_CASE_BYTES} bytes",
            file=f"{revision}:{path}",
            expected="a YAML case file of a few kilobytes",
        )
    # The blob as committed: no textconv filter between the repository and the review.
    data = _git_bytes(top, "show", "--no-textconv", f"{commit}:{path}")
    # %cI: committer date, strict ISO 8601; %s: the subject line.
    info = _git_bytes(top, "show", "-s", "--format=%cI%n%s", commit).decode("utf-8", "replace")
    date, _, subject = info.partition("\n")
    return data, GitOrigin(revision, commit, date.strip(), subject.strip(), path)


def _run_git(cwd: Path, *args: str) -> subprocess.CompletedProcess[bytes]:
    """``git -C cwd ARGS``, never prompting, never waiting forever."""
    env = {**os.environ, "GIT_TERMINAL_PROMPT": "0", "GIT_OPTIONAL_LOCKS": "0"}
    try:
        return subprocess.run(
            ["git", "-C", str(cwd), *args],
            capture_output=True,
            timeout=GIT_TIMEOUT_S,
            env=env,
            check=False,
        )
    except subprocess.TimeoutExpired:
        raise CaseError(
            f"git did not answer within {GIT_TIMEOUT_S:g} s (git {' '.join(args)})",
            key="--since",
        ) from None
    except OSError as exc:
        raise CaseError(f"cannot run git: {exc.strerror}", key="--since") from None


def _git(cwd: Path, *args: str) -> bytes | None:
    """stdout of ``git -C cwd ARGS``, or None when git says no (exit status not 0)."""
    done = _run_git(cwd, *args)
    return done.stdout if done.returncode == 0 else None


def _git_bytes(cwd: Path, *args: str) -> bytes:
    """stdout of a git command that cannot fail once the checks above have passed."""
    done = _run_git(cwd, *args)
    if done.returncode != 0:
        message = " ".join(done.stderr.decode("utf-8", "replace").split())
        raise CaseError(f"git {' '.join(args)} failed: {message}", key="--since")
    return done.stdout
