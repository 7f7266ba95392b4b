"""The sample console sessions of README.md and docs/case-format.md are what the
commands print: each block (a fenced block without a language whose first line is a
``$ `` command) is run with bash in a fresh folder holding a copy of ``cases/``, stdout
and stderr in one stream as a user sees them, and compared line by line. Only the run
time that ``verify`` prints is left out of the comparison.

A session that cannot be replayed from a copy of ``cases/`` (one that needs an edited case
in a git checkout, say) is marked on the line before its fence with
``<!-- console: not run: <why> -->``; the reason is required and the marked sessions are
counted, so that a marker cannot hide a stale sample silently."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DOCUMENTS = (ROOT / "README.md", ROOT / "docs" / "case-format.md")
MARK = "@@gustreport-readme-test@@"
RUN_TIME = re.compile(r"\(\d+(\.\d+)? s\)$")


NOT_RUN = re.compile(r"^<!-- console: not run: (?P<why>\S.*?) -->$")


def console_blocks(path: Path, *, marked: bool = False) -> list[tuple[int, list[str]]]:
    """(first line number, lines) of each console session in a Markdown file; with
    ``marked``, those marked as not run instead (lines: the reason)."""
    blocks, current, start, fenced, before = [], None, 0, False, ""
    for number, line in enumerate(path.read_text().splitlines(), 1):
        if line.startswith("```"):
            if not fenced:
                fenced, current, start = True, ([] if line == "```" else None), number + 1
                why = NOT_RUN.match(before)
            else:
                if current and current[0].startswith("$ ") and bool(why) == marked:
                    blocks.append((start, [why["why"]] if why else current))
                fenced, current = False, None
        elif fenced and current is not None:
            current.append(line)
        if line.strip():
            before = line.strip()
    return blocks


def sessions() -> list[tuple[str, list[str]]]:
    return [
        (f"{path.relative_to(ROOT)}:{start}", lines)
        for path in DOCUMENTS
        for start, lines in console_blocks(path)
    ]


def split_session(lines: list[str]) -> list[tuple[str, list[str]]]:
    """(command, expected output lines) in order."""
    steps: list[tuple[str, list[str]]] = []
    for line in lines:
        if line.startswith("$ "):
            steps.append((line[2:], []))
        else:
            steps[-1][1].append(line)
    return steps


def test_the_sample_sessions_are_found():
    """The checks below must not pass by finding nothing."""
    found = {name.split(":")[0]: 0 for name, _ in sessions()}
    for name, _ in sessions():
        found[name.split(":")[0]] += 1
    assert found["README.md"] >= 6 and found["docs/case-format.md"] >= 1
    commands = [c for _, lines in sessions() for c, _ in split_session(lines)]
    assert ".venv/bin/gustreport run cases/paper-sample.yaml" in commands


def test_sessions_marked_as_not_run_say_why_and_are_few():
    marked = [(path.name, start, why) for path in DOCUMENTS
              for start, (why,) in console_blocks(path, marked=True)]  # fmt: skip
    assert len(marked) <= 2, marked
    for _, _, why in marked:
        assert len(why) > 20, why


@pytest.mark.parametrize("name, lines", sessions(), ids=[n for n, _ in sessions()])
def test_sample_session_is_what_the_commands_print(name, lines, tmp_path):
    shutil.copytree(ROOT / "cases", tmp_path / "cases")
    steps = split_session(lines)
    # Each command runs with $? of the one before (for `echo $?`), after a marker line.
    script = "status=0\n" + "\n".join(
        f"printf '%s\\n' '{MARK}'; (exit $status); "
        f"{{ {command.removeprefix('.venv/bin/')} ; }} 2>&1; status=$?"
        for command, _ in steps
    )
    bin_dir = os.path.dirname(sys.executable)  # the environment's gustreport script
    assert os.path.exists(os.path.join(bin_dir, "gustreport")), "gustreport is not installed"
    env = {**os.environ, "PATH": f"{bin_dir}{os.pathsep}{os.environ.get('PATH', '')}"}
    env.pop("PYTHONUNBUFFERED", None)  # as a user runs it: the order must hold anyway
    done = subprocess.run(["bash", "-c", script], cwd=tmp_path, env=env, capture_output=True,
                          text=True, timeout=600, check=False)  # fmt: skip
    outputs = done.stdout.split(f"{MARK}\n")[1:]
    assert len(outputs) == len(steps), done.stdout + done.stderr
    for (command, expected), output in zip(steps, outputs, strict=True):
        got = [RUN_TIME.sub("(… s)", line) for line in output.splitlines()]
        want = [RUN_TIME.sub("(… s)", line) for line in expected]
        assert got == want, f"{name}: $ {command}"


@pytest.mark.parametrize("script", sorted(p.name for p in (ROOT / "benchmarks").glob("*.py")))
def test_every_benchmark_script_the_readme_cites_loads(script):
    """The README's performance figures come from benchmarks/: each script must at least
    load (its imports resolve; benchmarks/integrals.py once imported the stored
    references from where the tests no longer keep them). Running them is not a test."""
    assert f"benchmarks/{script}" in (ROOT / "README.md").read_text(encoding="utf-8")
    code = (
        "import runpy, sys; sys.argv = [sys.argv[0]]; "
        f"runpy.run_path({str(ROOT / 'benchmarks' / script)!r}, run_name='loaded')"
    )
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                          text=True, timeout=120)  # fmt: skip
    assert done.returncode == 0, done.stderr
