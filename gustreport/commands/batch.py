"""Many cases: parallel runs on local worker processes or a Dask cluster.

Every case is validated in the parent first (cheap), so invalid files are reported at
once; the valid ones are submitted to a ``concurrent.futures``-style executor — a local
process pool (imports paid once per worker by its initializer), a Dask cluster's
executor (``--scheduler``), or an in-process one for ``--jobs 1``: the same code path for
all three. Outputs are written atomically by the pipeline, so an interrupted batch leaves
every finished report intact and no partial file; a rerun skips cases whose case file
and software version are unchanged.
"""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import os
import sys
import traceback
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from gustreport.case import load_case
from gustreport.commands import pool
from gustreport.commands.common import paused_collection
from gustreport.commands.pipeline import run_case, strict_refusal
from gustreport.errors import CaseError
from gustreport.output.folder import (
    INDEX_HTML,
    REPORT_HTML,
    REPORT_PDF,
    RESULTS_FILE,
    SUMMARY_CSV,
    OutputFolder,
    write_file_atomically,
)
from gustreport.output.serialize import csv_table
from gustreport.version import __version__

SUMMARY_COLUMNS = (
    "id", "status", "title", "case_file", "speed_point", "altitude_m",
    "A_bar_g_per_mps", "N0_n_per_s", "A_bar_N_per_mps", "N0_vt_per_s",
    "design_delta_n", "design_n_limit_pos", "design_n_limit_neg", "design_Y_vt_N",
    "discrete_delta_n", "discrete_Y_vt_N", "warnings", "message",
)  # fmt: skip


@dataclass
class CaseOutcome:
    """What happened to one case of a batch."""

    path: str
    status: str  # "ok", "skipped" (up to date), "invalid", "error", "not run"
    case_id: str | None = None
    row: dict[str, Any] = field(default_factory=dict)
    message: str = ""  # whole, possibly several lines (an error and its "also" lines)
    files: tuple[str, ...] = ()
    warnings: tuple[str, ...] = ()  # of the results (ok and skipped cases)
    notices: tuple[str, ...] = ()


# --------------------------------------------------------------------------------------
# Work done in the workers (module-level functions: picklable for processes and Dask)
# --------------------------------------------------------------------------------------


def local_worker_init() -> None:
    """Initializer of local worker processes: ignore SIGINT, then :func:`warm_up`.

    On Ctrl-C the parent stops submitting and each worker finishes (and writes) the case
    it has started, so nothing is left half done.
    """
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    warm_up()


def warm_up() -> None:
    """Pay the heavy imports once per worker, not once per case."""
    import matplotlib

    matplotlib.use("Agg")
    from gustreport.render import report  # noqa: F401  (matplotlib, jinja2, weasyprint)


def run_one(path: str, out_dir: str, pdf: bool, strict: bool = False) -> CaseOutcome:
    """Run one case file end to end; never raises (the outcome says what happened).
    With ``strict`` a case with warnings is invalid and nothing of it is written."""
    case = None
    try:
        with paused_collection():
            case = load_case(path)
            run = run_case(case, out_dir, pdf=pdf, strict=strict)
    except CaseError as exc:
        # a case refused after it was read (--strict, an unstable mode) keeps its id
        return CaseOutcome(path, "invalid", case.id if case is not None else None, message=str(exc))
    except Exception:  # an internal error: keep the traceback for the bug report
        return CaseOutcome(path, "error", message=traceback.format_exc())
    return CaseOutcome(
        path,
        "ok",
        case.id,
        summary_row(run.results.to_dict(), path),
        files=tuple(str(f) for f in run.files),
        warnings=run.results.warnings + _report_warnings(case, pdf),
        notices=run.results.notices,
    )


def _report_warnings(case: Any, pdf: bool) -> tuple[str, ...]:
    """The rendered report's own warnings (revisions dated after the report date)."""
    if not pdf:
        return ()
    from gustreport.render.report import document_date_warnings  # imported by the render

    return document_date_warnings(case)


def _run_one_in_worker(path: str, out_dir: str, pdf: bool, strict: bool = False) -> CaseOutcome:
    """:func:`run_one`, looked up when called (a module-level name: the pool pickles
    the function by reference)."""
    return run_one(path, out_dir, pdf, strict)


def summary_row(results: dict[str, Any], path: str) -> dict[str, Any]:
    """One line of the batch summary from a results dict (results.yaml)."""
    d, x = results["design"], results["discrete"]
    return {
        "id": results["case"]["id"],
        "title": results["case"]["title"],
        "case_file": path,
        "speed_point": results["flight"]["speed_point"],
        "altitude_m": results["flight"]["altitude_m"],
        "A_bar_g_per_mps": results["longitudinal"]["A_bar_g_per_mps"],
        "N0_n_per_s": results["longitudinal"]["N0_per_s"],
        "A_bar_N_per_mps": results["lateral"]["A_bar_N_per_mps"],
        "N0_vt_per_s": results["lateral"]["N0_per_s"],
        "design_delta_n": d["delta_n"],
        "design_n_limit_pos": d["n_limit_pos"],
        "design_n_limit_neg": d["n_limit_neg"],
        "design_Y_vt_N": d["Y_vt_N"],
        "discrete_delta_n": x["delta_n"],
        "discrete_Y_vt_N": x["Y_vt_N"],
        "warnings": len(results["warnings"]),
    }


# --------------------------------------------------------------------------------------
# Executors
# --------------------------------------------------------------------------------------


class InlineExecutor(cf.Executor):
    """Runs each task at submission, in this process (``--jobs 1``)."""

    def submit(self, fn: Callable[..., Any], /, *args: Any, **kwargs: Any) -> cf.Future[Any]:
        future: cf.Future[Any] = cf.Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except BaseException as exc:  # KeyboardInterrupt must reach the batch loop
            future.set_exception(exc)
            if not isinstance(exc, Exception):
                raise
        return future


class DaskExecutor(cf.Executor):
    """A Dask cluster as a ``concurrent.futures`` executor that closes its client."""

    def __init__(self, client: Any) -> None:
        self.client = client
        client.run(warm_up)
        self._executor = client.get_executor()

    def submit(self, fn: Callable[..., Any], /, *args: Any, **kwargs: Any) -> cf.Future[Any]:
        return self._executor.submit(fn, *args, **kwargs)

    def shutdown(self, wait: bool = True, *, cancel_futures: bool = False) -> None:
        self._executor.shutdown(wait=wait)
        self.client.close()


def make_executor(jobs: int, scheduler: str | None) -> cf.Executor:
    """A Dask cluster's executor, a local process pool, or an in-process one (jobs ≤ 1)."""
    if scheduler:
        try:
            from distributed import Client
        except ImportError:
            raise CaseError(
                "--scheduler needs the Dask extra: pip install 'gustreport[dask]'"
            ) from None
        return DaskExecutor(Client(scheduler))
    if jobs <= 1:
        return InlineExecutor()
    return cf.ProcessPoolExecutor(max_workers=jobs, initializer=local_worker_init)


# --------------------------------------------------------------------------------------
# The batch
# --------------------------------------------------------------------------------------


def run_batch(
    paths: Sequence[str | Path],
    out_dir: str | Path = "out",
    *,
    pdf: bool = True,
    jobs: int = 1,
    scheduler: str | None = None,
    force: bool = False,
    strict: bool = False,
    executor: cf.Executor | None = None,
    progress: Callable[[CaseOutcome, int, int], None] | None = None,
) -> list[CaseOutcome]:
    """Run case files; returns one outcome per path, in the order given.

    Files that share an ``id`` are all invalid (each would write the same folder). With
    ``strict`` a case with warnings is invalid.

    Faults (README, "Reliability"): a worker process that dies (SIGKILL, as the
    out-of-memory killer sends) fails the case it was running, with the reason; the
    pool is restarted for the others. KeyboardInterrupt stops submitting and lets the
    running cases finish writing; a second one abandons them (their workers are ended
    at once, nothing of them is written). Either way the rest is marked "not run", the
    summary of every case is written and KeyboardInterrupt is re-raised. An OS error
    while the summary is written (a full disk) is a CaseError.
    """
    if pdf:  # the reports' date: a bad SOURCE_DATE_EPOCH is said once, before any work
        from gustreport.render.document import report_datetime

        report_datetime()
    out = Path(out_dir)
    outcomes: dict[int, CaseOutcome] = {}
    todo: list[tuple[int, str]] = []

    def record(i: int, outcome: CaseOutcome) -> None:
        outcomes[i] = outcome
        if progress:
            progress(outcome, len(outcomes), len(paths))

    prepared = _prepare_all(list(map(str, paths)), out, pdf, force, strict)
    ids = {path: case_id for path, _, case_id in prepared if case_id is not None}
    for i, (path, outcome, _) in enumerate(prepared):
        if outcome is None:
            todo.append((i, path))
        else:
            record(i, outcome)
    tasks = [(i, (path, str(out), pdf, strict)) for i, path in todo]

    def fail(i: int, reason: str) -> CaseOutcome:
        path = str(paths[i])
        abandoned([i])  # a worker that died mid-case left its staging folder and lock
        return CaseOutcome(path, "error", ids.get(path), message=reason)

    def abandoned(indices: list[int]) -> None:  # workers ended mid-case: their leftovers
        for i in indices:
            if str(paths[i]) in ids:
                OutputFolder(out, ids[str(paths[i])]).remove_stale_staging()

    interrupted = False
    try:
        if executor is not None:
            pool.run_on(executor, tasks, run_one, record, fail, outcomes)
        elif scheduler and todo:
            with contextlib.closing(_Closing(make_executor(1, scheduler))) as dask:
                pool.run_on(dask.executor, tasks, run_one, record, fail, outcomes)
        elif jobs <= 1 or len(todo) <= 1:
            pool.run_on(InlineExecutor(), tasks, run_one, record, fail, outcomes)
        else:
            workers = min(jobs, len(todo))
            pool.run_on_local_pool(
                tasks, _run_one_in_worker, workers, local_worker_init,
                record, fail, outcomes, abandoned,
            )  # fmt: skip
    except KeyboardInterrupt:
        interrupted = True
    for i, path in enumerate(map(str, paths)):
        if i not in outcomes:
            outcomes[i] = CaseOutcome(path, "not run", ids.get(path), message="interrupted")
    ordered = [outcomes[i] for i in sorted(outcomes)]
    if len(paths) > 1:  # a batch: the summary and index of all its cases
        try:
            _write_summary_or_fail(out, ordered)
        except CaseError as exc:
            if not interrupted:
                raise
            print(f"error: {exc}", file=sys.stderr)  # the interruption is what is reported
    if interrupted:
        raise KeyboardInterrupt
    return ordered


def _write_summary_or_fail(out: Path, outcomes: list[CaseOutcome]) -> None:
    try:
        write_summary(out, outcomes)
    except OSError as exc:
        raise CaseError(
            f"cannot write the batch summary in {out}: {exc.strerror or exc}", key="--out"
        ) from None


class _Closing:
    """An executor shut down (without waiting for cancelled work) by ``closing``."""

    def __init__(self, executor: cf.Executor) -> None:
        self.executor = executor

    def close(self) -> None:
        self.executor.shutdown(wait=True, cancel_futures=True)


def _prepare_all(
    paths: list[str], out: Path, pdf: bool, force: bool, strict: bool
) -> list[tuple[str, CaseOutcome | None, str | None]]:
    """Validate every case in the parent: (path, outcome, case id) with an outcome for
    each case that need not (or cannot) run. Files sharing an id are all refused, each
    naming the others: which of them the output folder should describe is the user's
    decision."""
    prepared = [_prepare(path, out, pdf, force, strict) for path in paths]
    files_of: dict[str, list[str]] = {}
    for path, (_, case_id) in zip(paths, prepared, strict=True):
        if case_id is not None:
            files_of.setdefault(case_id, []).append(path)
    result: list[tuple[str, CaseOutcome | None, str | None]] = []
    for path, (outcome, case_id) in zip(paths, prepared, strict=True):
        files = files_of.get(case_id or "", [])
        if len(files) > 1:
            outcome = _duplicate_id(path, case_id, files)  # type: ignore[arg-type]
        result.append((path, outcome, case_id))
    return result


def _duplicate_id(path: str, case_id: str, files: list[str]) -> CaseOutcome:
    error = CaseError(
        f"the id {case_id!r} is used by {len(files)} files in this run ({', '.join(files)}): "
        f"they would all write the same output folder, so none of them is run",
        file=path,
        key="id",
        expected="a different id in each case file",
    )
    return CaseOutcome(path, "invalid", case_id, message=str(error))


def _prepare(
    path: str, out: Path, pdf: bool, force: bool, strict: bool
) -> tuple[CaseOutcome | None, str | None]:
    """Validate a case in the parent: (an outcome when it need not or cannot run, the
    case id when the file could be read)."""
    try:
        case = load_case(path)
        folder = OutputFolder(out, case.id)
    except CaseError as exc:
        return CaseOutcome(path, "invalid", message=str(exc)), None
    except Exception:  # an internal error in one case must not stop the batch
        return CaseOutcome(path, "error", message=traceback.format_exc()), None
    folder.remove_stale_staging()
    if not force:
        results = folder.up_to_date(case.sha256, __version__, reports=pdf)
        if results is not None:
            warnings = tuple(results.get("warnings") or ())
            if strict and warnings:
                error = strict_refusal(path, warnings)
                return CaseOutcome(path, "invalid", case.id, message=str(error)), case.id
            return CaseOutcome(
                path, "skipped", case.id, summary_row(results, path), message="up to date",
                warnings=warnings, notices=tuple(results.get("notices") or ()),
            ), case.id  # fmt: skip
    return None, case.id


# --------------------------------------------------------------------------------------
# Summary: table, out/summary.csv, out/index.html
# --------------------------------------------------------------------------------------


def summary_rows(outcomes: Iterable[CaseOutcome]) -> list[dict[str, Any]]:
    """One row per case in SUMMARY_COLUMNS, naming its source file, with the whole
    message (every line of an error; csv quotes the embedded newlines)."""
    rows = []
    for o in outcomes:
        row = {c: "" for c in SUMMARY_COLUMNS}
        row.update(o.row)
        row.update(status=o.status, case_file=o.path, id=o.case_id or row["id"])
        row["message"] = o.message.strip() if o.status != "ok" else ""
        rows.append(row)
    return rows


def write_summary(out: Path, outcomes: list[CaseOutcome]) -> None:
    """``out/summary.csv`` and ``out/index.html``, each written atomically."""
    if not outcomes:
        return
    from gustreport.render.index import render_index

    rows = summary_rows(outcomes)
    out.mkdir(parents=True, exist_ok=True)
    write_file_atomically(out / SUMMARY_CSV, csv_table(SUMMARY_COLUMNS, rows).encode("utf-8"))
    for row in rows:
        row["links"] = _links(out, row["id"]) if row["status"] in LINKED else []
    write_file_atomically(out / INDEX_HTML, render_index(rows).encode("utf-8"))


LINKED = ("ok", "skipped")
"""Statuses whose outputs describe the case file of this run (an invalid case's folder,
if any, holds an earlier revision: the index does not link it)."""


def _links(out: Path, case_id: str) -> list[tuple[str, str]]:
    """(name, relative href) of the outputs a case's folder holds, for the index page."""
    if not case_id:
        return []
    folder = out / case_id
    return [
        (name, f"{case_id}/{name}")
        for name in (REPORT_HTML, REPORT_PDF, RESULTS_FILE)
        if (folder / name).is_file()
    ]


def summary_table(outcomes: list[CaseOutcome]) -> str:
    """The summary as a plain-text table (printed at the end of a batch): one row per
    case naming its file, and under the row of a case that did not run its whole
    message, indented (an internal error: the last line of its traceback, which was
    printed in full when it happened)."""
    import pandas as pd

    columns = ["id", "case_file", "status", "design_delta_n", "discrete_delta_n",
               "design_Y_vt_N", "discrete_Y_vt_N", "N0_n_per_s", "N0_vt_per_s"]  # fmt: skip
    rows = summary_rows(outcomes)
    frame = pd.DataFrame(rows, columns=list(SUMMARY_COLUMNS))[columns]
    frame = frame.rename(columns={
        "case_file": "file", "design_delta_n": "Δn cont.", "discrete_delta_n": "Δn disc.",
        "design_Y_vt_N": "Y_VT cont. [N]", "discrete_Y_vt_N": "Y_VT disc. [N]",
        "N0_n_per_s": "N0_n [1/s]", "N0_vt_per_s": "N0_VT [1/s]",
    })  # fmt: skip
    for name in ("id", "file", "status"):  # text left-aligned: pad cells and header alike
        width = max([len(name), *map(len, frame[name].astype(str))])
        frame[name] = frame[name].astype(str).str.ljust(width)
        frame = frame.rename(columns={name: name.ljust(width)})
    header, *lines = frame.to_string(
        index=False, float_format=_table_number, na_rep=""
    ).splitlines()
    table = [header]
    for line, row in zip(lines, rows, strict=True):
        table.append(line)
        table += [f"    {m}" for m in _table_message(row)]
    return "\n".join(table)


def _table_message(row: dict[str, Any]) -> list[str]:
    """The lines shown under a case's row of the console table."""
    message = row["message"]
    if row["status"] in ("ok", "skipped") or not message:
        return []
    if row["status"] == "error" and message.startswith("Traceback"):
        return [message.splitlines()[-1] + "  (traceback above)"]
    return message.splitlines()


def _table_number(value: float) -> str:
    """Four significant digits, without exponents for loads in newtons."""
    return f"{value:.0f}" if abs(value) >= 1000 else f"{value:.4g}"


def default_jobs() -> int:
    return os.cpu_count() or 1
