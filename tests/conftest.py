"""Shared helpers: case files written on the fly, the command line run in-process, and
the one way a test says that a tool it needs is missing (skip on a developer machine,
fail under ``CI=true``)."""

from __future__ import annotations

import copy
import importlib
import os
import shutil
from pathlib import Path
from types import ModuleType
from typing import Any, NoReturn

import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
CASES = ROOT / "cases"
SAMPLE = CASES / "paper-sample.yaml"


def sample_doc() -> dict[str, Any]:
    """The paper-sample case as a fresh, mutable mapping."""
    return copy.deepcopy(yaml.safe_load(SAMPLE.read_text()))


def write_case(folder: Path, doc: Any, name: str = "case.yaml") -> Path:
    path = folder / name
    path.write_text(doc if isinstance(doc, str) else yaml.safe_dump(doc, sort_keys=False))
    return path


def edited_sample(path: Path, *replacements: tuple[str, str]) -> Path:
    """A copy of the sample case at ``path`` with text replacements, each applied exactly
    once (the file stays as written: comments, order and units as in the sample)."""
    text = SAMPLE.read_text(encoding="utf-8")
    for old, new in replacements:
        assert text.count(old) == 1, old
        text = text.replace(old, new)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


def set_key(doc: dict[str, Any], dotted: str, value: Any) -> dict[str, Any]:
    *parents, last = dotted.split(".")
    node = doc
    for p in parents:
        node = node[p]
    node[last] = value
    return doc


def del_key(doc: dict[str, Any], dotted: str) -> dict[str, Any]:
    *parents, last = dotted.split(".")
    node = doc
    for p in parents:
        node = node[p]
    del node[last]
    return doc


@pytest.fixture
def run_cli(capsys):
    """Run ``gustreport ARGS`` in-process; returns (exit status, stdout, stderr)."""
    from gustreport.commands.cli import main

    def run(*args: str) -> tuple[int, str, str]:
        status = main([str(a) for a in args])
        out, err = capsys.readouterr()
        return status, out, err

    return run


def files_under(folder: Path) -> list[Path]:
    return sorted(p for p in folder.rglob("*") if p.is_file())


# --------------------------------------------------------------------------------------
# Tools a test needs: never a silent skip on CI
# --------------------------------------------------------------------------------------


def missing(what: str, how: str) -> NoReturn:
    """A tool or package this test needs is missing: the test is skipped on a developer
    machine and fails when ``CI=true`` (CI installs everything, so a green CI means every
    test ran). Every skip for a missing tool goes through here."""
    if os.environ.get("CI") == "true":
        pytest.fail(f"{what} is missing and CI=true: {how}", pytrace=False)
    pytest.skip(f"{what} is not installed ({how})")


def need_tool(name: str, package: str) -> str:
    """The path of the executable ``name`` (Debian package ``package``)."""
    path = shutil.which(name)
    if path is None:
        missing(name, f"apt-get install {package}; .ci/run installs it")
    return path


def need_chromium() -> str:
    """Debian's chromium, for the tests that open the HTML in a real browser."""
    path = shutil.which("chromium") or shutil.which("chromium-browser")
    if path is None:
        missing("chromium", "apt-get install chromium; .ci/run installs it")
    return path


def need_module(name: str) -> ModuleType:
    """Import a test dependency (playwright, distributed, pyarrow...): a missing one is
    an incomplete ``pip install -e '.[test]'``."""
    try:
        return importlib.import_module(name)
    except ImportError:
        missing(f"the Python package {name.split('.')[0]}", "pip install -e '.[test]'")


def sigint_at_its_default() -> None:
    """For ``subprocess.Popen(preexec_fn=...)``: SIGINT at its default in the child, as at
    a terminal, even when the tests run from a background job (a shell starts those with
    SIGINT ignored, and a child inherits that)."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_DFL)
