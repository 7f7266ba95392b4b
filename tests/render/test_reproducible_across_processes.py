"""Two runs in two processes give the same bytes (README: "With SOURCE_DATE_EPOCH set, two
runs give byte-identical HTML and PDF"; results.yaml always). The other reproducibility
tests render twice in one process, which cannot see what differs between processes:
hash randomisation (set and dict orders of strings), font and cache state, object ids in
generated names. Here two ``gustreport run`` processes with different PYTHONHASHSEED
write the same case from two folders, at the same time."""

from __future__ import annotations

import os
import subprocess
import sys

from tests.conftest import ROOT, SAMPLE

EPOCH = "1765000000"
FILES = ("results.yaml", "report.html", "report.pdf", "manifest.yaml")


def test_two_processes_write_identical_results_and_reports(tmp_path):
    runs = []
    for seed in ("0", "4242"):
        folder = tmp_path / f"seed-{seed}"
        folder.mkdir()
        (folder / "case.yaml").write_bytes(SAMPLE.read_bytes())
        env = {**os.environ, "SOURCE_DATE_EPOCH": EPOCH, "PYTHONHASHSEED": seed,
               "PYTHONPATH": str(ROOT)}  # fmt: skip
        runs.append((folder, subprocess.Popen(
            [sys.executable, "-m", "gustreport", "run", "case.yaml", "--out", "out"],
            cwd=folder, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        )))  # fmt: skip
    for _, proc in runs:
        _, stderr = proc.communicate(timeout=300)
        assert proc.returncode == 0, stderr
    (a, _), (b, _) = runs
    for name in FILES:
        first = (a / "out" / "paper-sample" / name).read_bytes()
        second = (b / "out" / "paper-sample" / name).read_bytes()
        assert first == second, name
    assert (a / "out" / "paper-sample" / "report.pdf").read_bytes().startswith(b"%PDF")
