"""Batches: bad cases beside good ones, skipping unchanged cases, summaries, executors."""

from __future__ import annotations

import csv

from gustreport.commands.batch import run_batch
from tests.conftest import CASES, files_under, need_module, sample_doc, write_case


def three_cases(folder, bad_middle=False):
    a = write_case(folder, sample_doc(), "a.yaml")
    doc = sample_doc()
    doc["id"] = "middle"
    if bad_middle:
        doc["aircraft"]["span"] = 13.6  # a bare number: invalid
    b = write_case(folder, doc, "b.yaml")
    c = CASES / "utility-single-us.yaml"
    return [a, b, c]


def test_batch_with_a_bad_case_in_the_middle(tmp_path, run_cli):
    out = tmp_path / "out"
    paths = three_cases(tmp_path, bad_middle=True)
    status, stdout, stderr = run_cli("run", *paths, "--out", out, "--no-pdf", "--jobs", "2")
    assert status == 2
    assert (out / "paper-sample" / "results.yaml").is_file()
    assert (out / "utility-single-us" / "results.yaml").is_file()
    assert not (out / "middle").exists()
    assert "b.yaml" in stderr and "aircraft.span" in stderr
    rows = list(csv.DictReader((out / "summary.csv").open()))
    assert [r["status"] for r in rows] == ["ok", "invalid", "ok"]
    index = (out / "index.html").read_text()
    assert 'href="paper-sample/results.yaml"' in index and "invalid" in index
    assert "paper-sample" in stdout and "Δn cont." in stdout


def test_rerun_skips_unchanged_and_force_redoes(tmp_path, run_cli):
    out = tmp_path / "out"
    path = write_case(tmp_path, sample_doc())
    assert run_cli("run", path, "--out", out, "--no-pdf")[0] == 0
    results = out / "paper-sample" / "results.yaml"
    stamp = results.stat().st_mtime_ns
    status, stdout, _ = run_cli("run", path, "--out", out, "--no-pdf")
    assert status == 0 and "up to date" in stdout
    assert results.stat().st_mtime_ns == stamp
    status, stdout, _ = run_cli("run", path, "--out", out, "--no-pdf", "--force")
    assert status == 0 and "wrote" in stdout
    assert results.stat().st_mtime_ns != stamp
    # A changed case file is rerun without --force.
    doc = sample_doc()
    doc["derivatives"]["Cm_q"] = -7.0
    write_case(tmp_path, doc)
    status, stdout, _ = run_cli("run", path, "--out", out, "--no-pdf")
    assert "wrote" in stdout


def test_parallel_and_serial_give_the_same_bytes(tmp_path):
    paths = three_cases(tmp_path)
    serial = run_batch(paths, tmp_path / "serial", pdf=False, jobs=1)
    parallel = run_batch(paths, tmp_path / "parallel", pdf=False, jobs=2)
    assert [o.status for o in serial] == [o.status for o in parallel] == ["ok"] * 3
    for o in serial:
        name = f"{o.case_id}/results.yaml"
        assert (tmp_path / "serial" / name).read_bytes() == (
            tmp_path / "parallel" / name
        ).read_bytes()


def test_dask_local_cluster_gives_the_same_results(tmp_path):
    distributed = need_module("distributed")
    paths = three_cases(tmp_path)
    local = run_batch(paths, tmp_path / "local", pdf=False, jobs=1)
    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None
    ) as cluster:
        remote = run_batch(paths, tmp_path / "dask", pdf=False, scheduler=cluster.scheduler_address)
    assert [o.status for o in remote] == ["ok"] * 3
    for o in local:
        name = f"{o.case_id}/results.yaml"
        assert (tmp_path / "local" / name).read_bytes() == (tmp_path / "dask" / name).read_bytes()


def test_no_staging_left_behind(tmp_path):
    paths = three_cases(tmp_path)
    run_batch(paths, tmp_path / "out", pdf=False, jobs=2)
    hidden = [p for p in files_under(tmp_path / "out") if p.name.startswith(".")]
    assert hidden == []
    assert not list((tmp_path / "out").glob(".*"))


def test_interrupted_batch_leaves_no_partial_files_and_rerun_completes(tmp_path):
    """SIGINT after the first finished report: every finished report intact, nothing
    half-written, exit 130; a rerun skips the finished cases and completes the rest."""
    import os
    import signal
    import subprocess
    import sys
    import time

    import yaml

    from tests.conftest import ROOT, sigint_at_its_default

    paths = []
    for i in range(8):
        doc = sample_doc()
        doc["id"] = f"case-{i}"
        paths.append(str(write_case(tmp_path, doc, f"c{i}.yaml")))
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "gustreport", "run", *paths, "--out", str(out), "--jobs", "2"]
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    # Ctrl-C as at a terminal: SIGINT at its default even where this test runs from a
    # background job (a shell starts those with SIGINT ignored, and a child inherits it)
    proc = subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True,
                            preexec_fn=sigint_at_its_default)  # fmt: skip
    deadline = time.monotonic() + 120
    while not any(out.glob("case-*/results.yaml")):
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "no case finished in time"
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    _, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 130, stderr
    assert "interrupted" in stderr

    finished = sorted(p.parent.name for p in out.glob("case-*/results.yaml"))
    assert 1 <= len(finished) < 8
    assert not [p for p in out.rglob(".*")], "staging or temporary files left behind"
    for name in finished:
        folder = out / name
        names = sorted(p.name for p in folder.iterdir())
        assert names == ["manifest.yaml", "report.html", "report.pdf", "results.yaml"]
        assert yaml.safe_load((folder / "results.yaml").read_text())["case"]["id"] == name
        pdf = (folder / "report.pdf").read_bytes()
        assert pdf.startswith(b"%PDF") and pdf.rstrip().endswith(b"%%EOF")
        assert (folder / "report.html").read_text().rstrip().endswith("</html>")
    for folder in out.glob("case-*"):  # a folder exists only for a finished case
        assert folder.name in finished

    rerun = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300,
                           check=False)  # fmt: skip
    assert rerun.returncode == 0, rerun.stderr
    assert rerun.stdout.count("  up to date (case file") == len(finished)
    assert len(list(out.glob("case-*/report.pdf"))) == 8


def test_a_newer_verification_brings_the_report_up_to_date(tmp_path, run_cli):
    """`verify` after `run`: the next `run` redoes the report so that it shows the
    verification section, although the case file is unchanged."""
    import os

    out = tmp_path / "out"
    path = write_case(tmp_path, sample_doc())
    assert run_cli("run", path, "--out", out)[0] == 0
    assert "up to date" in run_cli("run", path, "--out", out)[1]
    verification = out / "paper-sample" / "verification.yaml"
    verification.write_text("schema: gustreport/verification/v1\n")
    later = (out / "paper-sample" / "report.pdf").stat().st_mtime + 5
    os.utime(verification, (later, later))
    status, stdout, _ = run_cli("run", path, "--out", out)
    assert status == 0 and "wrote" in stdout and "up to date" not in stdout


def test_csv_cells_from_case_text_cannot_run_as_formulas(tmp_path):
    doc = sample_doc()
    doc["title"] = '=HYPERLINK("http://example.invalid/","click")'
    paths = [write_case(tmp_path, doc, "a.yaml"), CASES / "utility-single-us.yaml"]
    run_batch(paths, tmp_path / "out", pdf=False)
    rows = list(csv.DictReader((tmp_path / "out" / "summary.csv").open()))
    assert rows[0]["title"].startswith("'=HYPERLINK")
    assert float(rows[0]["design_n_limit_neg"]) < 0  # numbers are left as numbers


def test_an_internal_error_in_one_case_does_not_stop_the_batch(tmp_path, monkeypatch):
    import gustreport.commands.batch as batch

    real = batch.load_case

    def flaky(path):
        if str(path).endswith("a.yaml"):
            raise RuntimeError("deliberate")
        return real(path)

    monkeypatch.setattr(batch, "load_case", flaky)
    paths = [write_case(tmp_path, sample_doc(), "a.yaml"), CASES / "utility-single-us.yaml"]
    outcomes = run_batch(paths, tmp_path / "out", pdf=False, jobs=1)
    assert [o.status for o in outcomes] == ["error", "ok"]
    assert "deliberate" in outcomes[0].message
