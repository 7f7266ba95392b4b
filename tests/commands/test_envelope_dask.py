"""``gustreport envelope CASE --scheduler ADDRESS``: the conditions' chunks evaluated on a
Dask cluster of worker processes (real serialization of the case and of the results),
with outputs identical to the run on this machine."""

from __future__ import annotations

import copy

import yaml

from gustreport.analysis import envelope
from tests.conftest import CASES, need_module, write_case


def require(module: str):
    """Import ``module``, or skip the test where it is missing: never under CI=true,
    where a missing test dependency must fail instead of passing silently."""
    return need_module(module)


def test_dask_cluster_of_processes_gives_identical_outputs(tmp_path, run_cli, monkeypatch):
    distributed = require("distributed")
    doc = yaml.safe_load((CASES / "light-twin-dive.yaml").read_text())
    env = copy.deepcopy(doc["envelope"])
    env["loadings"].append({"name": "unstable", "Cm_alpha": 1.5})  # failed rows travel too
    doc["envelope"] = env
    path = write_case(tmp_path, doc, "env.yaml")
    monkeypatch.setattr(envelope, "CHUNK", 100)  # 567 conditions: 6 chunks, 2 workers
    assert run_cli("envelope", path, "--out", tmp_path / "local")[0] == 0
    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        with distributed.get_task_stream(client) as stream:
            status, stdout, stderr = run_cli(
                "envelope", path, "--out", tmp_path / "dask", "--scheduler",
                cluster.scheduler_address,
            )  # fmt: skip
        assert status == 0, stderr
        chunk_tasks = [t for t in stream.data if "evaluate_chunk" in str(t["key"])]
        assert len(chunk_tasks) == 6
        assert len({t["worker"] for t in chunk_tasks}) == 2
    for name in ("envelope.csv", "envelope.yaml"):
        local = (tmp_path / "local" / "light-twin-dive" / name).read_bytes()
        remote = (tmp_path / "dask" / "light-twin-dive" / name).read_bytes()
        assert local == remote, name
    assert "567 conditions (189 failed)" in stdout  # 21 altitudes x 3 x 3 x 3; 1 in 3 unstable


def test_scheduler_without_the_dask_extra_is_an_input_error(tmp_path, run_cli, monkeypatch):
    import builtins

    real_import = builtins.__import__

    def no_distributed(name, *args, **kwargs):
        if name == "distributed" or name.startswith("distributed."):
            raise ImportError(name)
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_distributed)
    status, _, stderr = run_cli(
        "envelope", CASES / "light-twin-dive.yaml", "--out", tmp_path, "--scheduler", "tcp://x:1"
    )
    assert status == 2 and "gustreport[dask]" in stderr
    assert not (tmp_path / "light-twin-dive").exists()
