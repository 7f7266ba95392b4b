"""The output-folder swap (``OutputFolder._swap_in``: renameat2 exchange, or two renames)
observed at every file-system operation it makes, and failed at each of them.

Issue 17: "results writer with ``shutil.copyfile`` instead of ``os.replace``: not atomic"
survived, as the atomic test failed the writer only while staging. Here every call the
swap makes to ``os.rename``, ``os.replace``, ``os.link``, ``os.unlink``, ``os.rmdir``,
``shutil.rmtree``, ``shutil.copyfile``, ``shutil.copytree``, ``shutil.move`` and the
exchange is (1) followed by a look at ``out/case``: it holds one whole revision (every
file listed in its manifest with its sha256, every file of the manifest's revision), or
it is briefly absent with the previous folder moved aside whole (the two-rename scheme,
which the next writer restores); and (2) made to fail in turn (an EIO instead of the call):
the write is refused, and the folder, after the next writer's clean-up, is the previous
revision whole (or the new one, when the failure hit the removal of the old folder after
the swap was done), never a mix and never lost.
"""

from __future__ import annotations

import errno
import hashlib
import os
import shutil

import pytest
import yaml

import gustreport.output.folder as folder_module
from gustreport.errors import CaseError
from gustreport.output.folder import (
    MANIFEST_FILE,
    PREVIOUS_MARK,
    OutputFolder,
    write_file_atomically,
)

CALLS = [(os, "rename"), (os, "replace"), (os, "link"), (os, "unlink"), (os, "rmdir"),
         (shutil, "rmtree"), (shutil, "copyfile"), (shutil, "copytree"), (shutil, "move"),
         (folder_module, "_exchange")]  # fmt: skip


def revision_files(tag: str) -> dict[str, bytes]:
    return {"report.html": f"html {tag}".encode(), "report.pdf": f"pdf {tag}".encode(),
            "results.yaml": f"results: {tag}".encode()}  # fmt: skip


def whole_revision(path) -> str | None:
    """The revision ``path`` holds whole, or None (missing, partial or mixed)."""
    try:
        manifest = yaml.safe_load((path / MANIFEST_FILE).read_text())
        names = sorted(p.name for p in path.iterdir())
        if names != sorted([*manifest["files"], MANIFEST_FILE]):
            return None
        tags = set()
        for name, entry in manifest["files"].items():
            data = (path / name).read_bytes()
            if hashlib.sha256(data).hexdigest() != entry["sha256"]:
                return None
            tags.add(data.split()[-1].decode())
    except (OSError, TypeError, KeyError, yaml.YAMLError):
        return None
    return manifest["case"]["sha256"] if tags == {manifest["case"]["sha256"]} else None


class Swap:
    """Counts, observes and fails the file-system calls made inside ``_swap_in``."""

    def __init__(self, monkeypatch, out_dir, exchange: bool) -> None:
        self.out_dir, self.active, self.looking = out_dir, False, False
        self.count, self.fail_at, self.seen = 0, None, []
        if not exchange:  # where renameat2 is missing: the two-rename scheme
            monkeypatch.setattr(folder_module, "_exchange", lambda a, b: False)
        for module, name in CALLS:
            monkeypatch.setattr(module, name, self.wrap(getattr(module, name), name))
        real_swap = OutputFolder._swap_in

        def swap_in(folder, staging):
            self.active = True
            try:
                return real_swap(folder, staging)
            finally:
                self.active = False

        monkeypatch.setattr(OutputFolder, "_swap_in", swap_in)

    def wrap(self, real, name):
        def call(*args, **kwargs):
            if not self.active or self.looking:
                return real(*args, **kwargs)
            self.count += 1
            if self.count == self.fail_at:
                raise OSError(errno.EIO, f"injected failure of {name}", str(args[0]))
            result = real(*args, **kwargs)
            self.look(name)
            return result

        return call

    def look(self, after: str) -> None:
        self.looking = True
        try:
            folder = self.out_dir / "case"
            state = whole_revision(folder) if folder.exists() else None
            if state is None and not os.path.lexists(folder):
                aside = list(self.out_dir.glob(f".case{PREVIOUS_MARK}*"))
                if len(aside) == 1 and whole_revision(aside[0]) == "A":
                    state = "A (moved aside)"
            self.seen.append((after, state))
        finally:
            self.looking = False


@pytest.mark.parametrize("exchange", [True, False], ids=["renameat2", "two-renames"])
def test_every_instant_of_the_swap_holds_one_whole_revision(exchange, tmp_path, monkeypatch):
    folder = OutputFolder(tmp_path, "case")
    folder.write(revision_files("A"), revision="A")
    swap = Swap(monkeypatch, tmp_path, exchange)
    folder.write(revision_files("B"), revision="B")
    assert swap.seen, "the swap made no file-system call that could be observed"
    bad = [(after, state) for after, state in swap.seen if state is None]
    assert not bad, f"a mixed or missing folder after {bad[0][0]}: {swap.seen}"
    assert whole_revision(tmp_path / "case") == "B"
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".case")]


@pytest.mark.parametrize("exchange", [True, False], ids=["renameat2", "two-renames"])
def test_a_failure_inside_the_swap_leaves_the_previous_folder_whole(
    exchange, tmp_path, monkeypatch
):
    # How many calls an undisturbed swap makes, then a failure of each in turn.
    dry = Swap(monkeypatch, tmp_path / "dry", exchange)
    dry_folder = OutputFolder(tmp_path / "dry", "case")
    dry_folder.write(revision_files("A"), revision="A")
    dry.count = 0
    dry_folder.write(revision_files("B"), revision="B")
    calls = dry.count
    assert calls >= 1
    monkeypatch.undo()
    outcomes = []
    for k in range(1, calls + 1):
        out = tmp_path / f"fail-{k}"
        folder = OutputFolder(out, "case")
        folder.write(revision_files("A"), revision="A")
        with pytest.MonkeyPatch.context() as mp:
            swap = Swap(mp, out, exchange)
            swap.fail_at = k
            try:
                folder.write(revision_files("B"), revision="B")
                refused = False
            except CaseError as error:
                refused = True
                assert "Input/output error" in str(error) or "injected" in str(error), error
        OutputFolder(out, "case").remove_stale_staging()  # what the next writer does first
        state = whole_revision(out / "case")
        # A failure the swap ignores (removing the old folder after the swap) leaves B.
        assert state in (("A", "B") if refused else ("B",)), (k, state, refused)
        assert not [p for p in out.iterdir() if p.name.startswith(".case")], k
        outcomes.append(state)
    assert outcomes[0] == "A"  # the first operation failed: nothing of B is in place


def test_a_single_file_is_renamed_in_so_a_reader_keeps_the_old_file_whole(tmp_path):
    """``write_file_atomically`` (the batch's index.html and summary.csv) writes a new file
    and renames it over the old one: a reader that opened the old file reads the old
    bytes to the end, and the path names a new file. Copying over it (``shutil.copyfile``:
    the same file truncated, then written) would hand that reader the new bytes."""
    path = tmp_path / "index.html"
    path.write_bytes(b"old " * 4096)
    before = path.stat().st_ino
    with path.open("rb") as reader:
        write_file_atomically(path, b"new " * 8)
        assert reader.read() == b"old " * 4096
    assert path.read_bytes() == b"new " * 8
    assert path.stat().st_ino != before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["index.html"]


def test_a_failure_of_the_rename_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    """The rename made to fail (EIO): a CaseError naming the file, the old file whole,
    no temporary file left beside it."""
    path = tmp_path / "summary.csv"
    path.write_bytes(b"old,table\n")

    def failing_replace(src, dst):
        raise OSError(errno.EIO, "injected", str(dst))

    monkeypatch.setattr(os, "replace", failing_replace)
    with pytest.raises(CaseError, match=r"summary\.csv"):
        write_file_atomically(path, b"new,table\n")
    assert path.read_bytes() == b"old,table\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["summary.csv"]
