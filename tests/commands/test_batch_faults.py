"""Batches that survive faults: an interrupted batch lists what finished as finished; a
worker killed outright (SIGKILL, as the out-of-memory killer does) fails only its case,
with the reason, and the others finish; a double Ctrl-C ends a parallel batch within
seconds (exit 130, no process left, a correct summary); a full disk while the summary
is written is an input/OS error (exit 2), not a traceback."""

from __future__ import annotations

import csv
import errno
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import gustreport.commands.batch as batch
import gustreport.output.folder as folder_module
from gustreport.commands.batch import run_batch
from tests.conftest import ROOT, sample_doc, sigint_at_its_default, write_case


def cases(folder: Path, n: int) -> list[Path]:
    paths = []
    for i in range(n):
        doc = sample_doc()
        doc["id"] = f"case-{i}"
        paths.append(write_case(folder, doc, f"c{i}.yaml"))
    return paths


def summary(out: Path) -> list[dict[str, str]]:
    return list(csv.DictReader((out / "summary.csv").open()))


def test_an_interrupted_batch_lists_finished_cases_as_finished(tmp_path, monkeypatch):
    """Once every case, finished or not, was listed "not run" with an empty id."""
    real = batch.run_one

    def interrupted_at_the_third(path, out_dir, pdf, strict=False):
        if path.endswith("c2.yaml"):
            raise KeyboardInterrupt
        return real(path, out_dir, pdf, strict)

    monkeypatch.setattr(batch, "run_one", interrupted_at_the_third)
    out = tmp_path / "out"
    try:
        run_batch(cases(tmp_path, 4), out, pdf=False, jobs=1)
    except KeyboardInterrupt:
        pass
    else:
        raise AssertionError("the interruption was swallowed")
    rows = summary(out)
    assert [(r["id"], r["status"]) for r in rows] == [
        ("case-0", "ok"), ("case-1", "ok"), ("case-2", "not run"), ("case-3", "not run"),
    ]  # fmt: skip
    assert (out / "case-1" / "results.yaml").is_file()
    assert not (out / "case-2").exists()


def test_a_killed_worker_fails_only_its_case_and_the_others_finish(tmp_path, monkeypatch):
    real = batch.run_one

    def killed_on_case_1(path, out_dir, pdf, strict=False):  # runs in the forked workers
        if path.endswith("c1.yaml"):
            os.kill(os.getpid(), signal.SIGKILL)
        return real(path, out_dir, pdf, strict)

    monkeypatch.setattr(batch, "run_one", killed_on_case_1)
    out = tmp_path / "out"
    outcomes = run_batch(cases(tmp_path, 5), out, pdf=False, jobs=2)
    assert [o.status for o in outcomes] == ["ok", "error", "ok", "ok", "ok"]
    assert "killed by SIGKILL" in outcomes[1].message
    assert outcomes[1].case_id == "case-1"
    rows = summary(out)
    assert [r["status"] for r in rows] == ["ok", "error", "ok", "ok", "ok"]
    assert "worker process" in rows[1]["message"]
    for i in (0, 2, 3, 4):
        assert (out / f"case-{i}" / "results.yaml").is_file()
    assert not (out / "case-1").exists()
    assert not [p for p in out.iterdir() if p.name.startswith(".")]


def test_a_worker_killed_while_writing_leaves_nothing_and_is_not_called_a_traceback(
    tmp_path, monkeypatch
):
    """SIGKILL inside the folder swap of case-1 (its lock held, its staging folder
    written): the batch removes both, and the console row gives the reason, not a
    pointer to a traceback that was never printed."""
    real = folder_module._write_synced

    def killed_writing_case_1(path, data):  # runs in the forked workers
        if path.parent.name.startswith(".case-1"):
            os.kill(os.getpid(), signal.SIGKILL)
        return real(path, data)

    monkeypatch.setattr(folder_module, "_write_synced", killed_writing_case_1)
    out = tmp_path / "out"
    outcomes = run_batch(cases(tmp_path, 3), out, pdf=False, jobs=2)
    assert [o.status for o in outcomes] == ["ok", "error", "ok"]
    assert "killed by SIGKILL" in outcomes[1].message
    assert not [p for p in out.iterdir() if p.name.startswith(".")]  # staging, lock
    table = batch.summary_table(outcomes)
    assert "traceback above" not in table and "killed by SIGKILL" in table


def test_a_full_disk_while_the_summary_is_written_is_an_os_error(tmp_path, monkeypatch, run_cli):
    real = folder_module._write_synced

    def full_for_the_summary(path, data):
        if path.name.startswith(".summary.csv"):
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(path))
        return real(path, data)

    monkeypatch.setattr(folder_module, "_write_synced", full_for_the_summary)
    out = tmp_path / "out"
    status, _, stderr = run_cli("run", *cases(tmp_path, 2), "--out", out, "--no-pdf")
    assert status == 2, stderr
    assert "summary.csv" in stderr and "No space left on device" in stderr
    assert "Traceback" not in stderr
    assert not list(out.glob(".summary*"))  # no temporary file left


DRIVER = textwrap.dedent(
    """
    import sys, time
    from pathlib import Path
    import gustreport.commands.batch as batch
    from gustreport.commands.cli import main

    real = batch.run_one
    started = Path(sys.argv[1])

    def slow(path, out_dir, pdf, strict=False):  # a case that takes minutes (all but the first)
        if not path.endswith("c0.yaml"):
            (started / Path(path).stem).touch()
            time.sleep(600)
        return real(path, out_dir, pdf, strict)

    batch.run_one = slow
    sys.exit(main(sys.argv[2:]))
    """
)


def processes_mentioning(text: str) -> list[int]:
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                cmdline = (entry / "cmdline").read_bytes()
            except OSError:
                continue
            if text.encode() in cmdline:
                found.append(int(entry.name))
    return found


def test_a_double_ctrl_c_ends_a_parallel_batch_within_seconds(tmp_path):
    """Ctrl-C at a terminal signals the whole process group (workers too). Eight cases on
    two workers: two running, one queued, the rest cancelled, which is where CPython
    before 3.12 (gh-107219) printed an InvalidStateError traceback."""
    started = tmp_path / "started"
    started.mkdir()
    out = tmp_path / "out"
    paths = [str(p) for p in cases(tmp_path, 8)]
    args = ["run", *paths, "--out", str(out), "--no-pdf", "--jobs", "2"]
    # SIGINT at its default, as at a terminal, even from a background job (started with
    # SIGINT ignored, which a child inherits)
    proc = subprocess.Popen([sys.executable, "-c", DRIVER, str(started), *args], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True,
                            preexec_fn=sigint_at_its_default)  # fmt: skip
    deadline = time.monotonic() + 120
    while len(list(started.iterdir())) < 2 or not (out / "case-0" / "results.yaml").exists():
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "the slow cases did not start"
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGINT)
    time.sleep(0.5)
    os.killpg(proc.pid, signal.SIGINT)
    start = time.monotonic()
    try:
        _, stderr = proc.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        proc.kill()
        raise AssertionError("a double Ctrl-C did not end the batch") from None
    assert time.monotonic() - start < 10
    assert proc.returncode == 130, stderr
    assert "Traceback" not in stderr
    time.sleep(0.5)
    assert processes_mentioning(str(out)) == []  # no worker left behind
    rows = summary(out)
    assert [(r["id"], r["status"]) for r in rows] == [
        ("case-0", "ok"), *((f"case-{i}", "not run") for i in range(1, 8)),
    ]  # fmt: skip
    assert not [p for p in out.iterdir() if p.name.startswith(".")]  # staging, locks
