"""Running a batch's tasks on an executor so that faults stay local (README,
"Reliability"): an exception in place of a result fails that task only; on the local
process pool, a worker that dies (SIGKILL, as the out-of-memory killer sends) fails the
task it ran, with the reason, and the pool is restarted for the others; Ctrl-C lets the
running tasks finish, a second Ctrl-C ends their workers at once.

Tasks are ``(index, args)``; ``record(index, outcome)`` receives each outcome as it
comes, ``fail(index, reason)`` makes the outcome of a task that could not be run, and
``done`` holds the indices already recorded. The outcomes themselves are the batch's
business (:mod:`gustreport.commands.batch`).
"""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import os
import signal
import tempfile
import threading
import time
from collections.abc import Callable, Collection, Iterator, Mapping, Sequence
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import Any

Task = tuple[int, tuple[Any, ...]]
Record = Callable[[int, Any], None]
Fail = Callable[[int, str], Any]

MAX_FRUITLESS_RESTARTS = 2
"""Pool restarts in a row that finish nothing before the remaining tasks are failed (a
worker that dies before it starts any task would otherwise restart for ever)."""

WORKER_STOP_S = 2.0
"""How long abandoned workers get to end after SIGTERM before SIGKILL."""


def run_on(
    executor: cf.Executor,
    tasks: Sequence[Task],
    fn: Callable[..., Any],
    record: Record,
    fail: Fail,
    done: Collection[int],
) -> None:
    """``fn(*args)`` for every task on ``executor`` (in-process, Dask, or one a caller
    gives). On KeyboardInterrupt the tasks not started are cancelled, those finished
    are recorded, and the interruption propagates."""
    futures = {}
    try:
        for i, args in tasks:
            futures[executor.submit(fn, *args)] = i
        for future in cf.as_completed(futures):
            i = futures[future]
            try:
                record(i, future.result())
            except Exception as exc:  # the executor lost the task (a Dask worker died)
                record(i, fail(i, f"the case could not be run: {exc!r}"))
    except KeyboardInterrupt:
        for future in futures:
            future.cancel()
        _record_finished(futures, record, done)
        raise


def run_tracked(marker_dir: str, index: int, fn: Callable[..., Any], *args: Any) -> Any:
    """``fn(*args)`` in a local worker, which first notes in ``marker_dir/<pid>`` the
    task it runs: if the worker dies, the parent knows which task died with it."""
    marker = Path(marker_dir) / str(os.getpid())
    staged = marker.with_suffix(".tmp")
    staged.write_text(str(index))
    os.replace(staged, marker)
    try:
        return fn(*args)
    finally:
        marker.unlink(missing_ok=True)


def run_on_local_pool(
    tasks: Sequence[Task],
    fn: Callable[..., Any],
    workers: int,
    initializer: Callable[[], None],
    record: Record,
    fail: Fail,
    done: Collection[int],
    abandoned: Callable[[list[int]], None] = lambda indices: None,
) -> None:
    """``fn(*args)`` for every task on local worker processes (``fn`` must be picklable
    by reference). When a worker dies, its task fails with the reason, the pool is
    restarted and the unfinished tasks are submitted again (a task whose worker the
    broken pool ended itself, caught up in two such breaks, fails too). ``abandoned``
    gets the tasks whose workers a second Ctrl-C ended (to clean what they left)."""
    pending = list(tasks)
    strikes = dict.fromkeys((i for i, _ in tasks), 0)
    fruitless = 0
    while pending:
        with tempfile.TemporaryDirectory(prefix="gustreport-workers-") as markers:
            pool = cf.ProcessPoolExecutor(max_workers=min(workers, len(pending)),
                                          initializer=initializer)  # fmt: skip
            futures = {pool.submit(run_tracked, markers, i, fn, *args): i for i, args in pending}
            try:
                broken = _record_until_broken(futures, record, fail)
            except KeyboardInterrupt:
                _stop(pool, futures, record, done, abandoned)
                raise
            processes = dict(getattr(pool, "_processes", None) or {})
            pool.shutdown(wait=True, cancel_futures=True)
            if not broken:
                return
            _record_finished(futures, record, done)
            died = _tasks_of_dead_workers(Path(markers), processes)
        before = len(done)
        for i, _ in pending:
            if i in done or i not in died:
                continue  # finished, or not started: submitted again
            if died[i] is not None:
                record(i, fail(i, died[i]))
            else:  # ended by the broken pool, or how it ended is unknown
                strikes[i] += 1
                if strikes[i] >= 2:
                    record(i, fail(i, "its worker process died twice"))
        fruitless = 0 if len(done) > before else fruitless + 1
        pending = [(i, args) for i, args in pending if i not in done]
        if fruitless > MAX_FRUITLESS_RESTARTS:
            for i, _ in pending:
                record(i, fail(i, "the worker processes keep dying before they finish a case"))
            return


def _record_until_broken(futures: Mapping[cf.Future[Any], int], record: Record, fail: Fail) -> bool:
    """Record outcomes as they come; True when the pool broke (a worker died)."""
    for future in cf.as_completed(futures):
        i = futures[future]
        try:
            record(i, future.result())
        except BrokenProcessPool:
            return True
        except Exception as exc:  # an outcome that could not be returned
            record(i, fail(i, f"the case could not be run: {exc!r}"))
    return False


def _record_finished(
    futures: Mapping[cf.Future[Any], int], record: Record, done: Collection[int]
) -> None:
    """Record every task that finished but was not collected yet (a finished case is
    written: it must not be listed as "not run")."""
    for future, i in futures.items():
        finished = future.done() and not future.cancelled() and future.exception() is None
        if finished and i not in done:
            record(i, future.result())


def _tasks_of_dead_workers(markers: Path, processes: Mapping[int, Any]) -> dict[int, str | None]:
    """The tasks workers were running when the pool broke: index -> why the worker died,
    or None for a worker the broken pool ended itself (SIGTERM) or whose end is unknown."""
    died: dict[int, str | None] = {}
    for marker in markers.iterdir():
        if not marker.name.isdigit():
            continue
        try:
            index = int(marker.read_text())
        except (OSError, ValueError):
            continue
        pid = int(marker.name)
        process = processes.get(pid)
        code = None if process is None else process.exitcode
        died[index] = None if code in (None, -signal.SIGTERM) else _death(pid, code)
    return died


def _death(pid: int, code: int) -> str:
    if code < 0:
        name = signal.Signals(-code).name if -code in signal.valid_signals() else str(-code)
        why = " (as the out-of-memory killer sends)" if -code == signal.SIGKILL else ""
        return f"its worker process (pid {pid}) was killed by {name}{why}; the others ran on"
    return f"its worker process (pid {pid}) exited with status {code}; the others ran on"


def _stop(
    pool: cf.ProcessPoolExecutor,
    futures: Mapping[cf.Future[Any], int],
    record: Record,
    done: Collection[int],
    abandoned: Callable[[list[int]], None],
) -> None:
    """Ctrl-C: cancel what has not started and let the running tasks finish writing; a
    second Ctrl-C while they do ends their workers at once (what they were writing is
    staged, so nothing of it appears)."""
    for future in futures:
        future.cancel()
    try:
        cf.wait(futures)
    except KeyboardInterrupt:
        with _sigint_ignored(), _cancelled_futures_race_ignored():
            _end_workers(pool)
            pool.shutdown(wait=True, cancel_futures=True)  # joins the manager thread
            _record_finished(futures, record, done)
            abandoned([i for i in futures.values() if i not in done])
        return
    _record_finished(futures, record, done)
    pool.shutdown(wait=True, cancel_futures=True)


def _end_workers(pool: cf.ProcessPoolExecutor) -> None:
    """SIGTERM to every worker, SIGKILL to those still there after WORKER_STOP_S."""
    processes = list((getattr(pool, "_processes", None) or {}).values())
    for p in processes:
        with contextlib.suppress(OSError, AttributeError):
            p.terminate()
    deadline = time.monotonic() + WORKER_STOP_S
    for p in processes:
        p.join(max(deadline - time.monotonic(), 0.0))
        if p.exitcode is None:
            with contextlib.suppress(OSError, AttributeError):
                p.kill()
            p.join(WORKER_STOP_S)


@contextlib.contextmanager
def _cancelled_futures_race_ignored() -> Iterator[None]:
    """Silence CPython's gh-107219 while the workers are ended: before 3.12 the pool's
    manager thread, finding its workers gone, sets BrokenProcessPool on futures this
    module has cancelled and dies printing a traceback of InvalidStateError. Any other
    exception of any thread is reported as usual."""
    previous = threading.excepthook

    def hook(args: threading.ExceptHookArgs) -> None:
        if not issubclass(args.exc_type, cf.InvalidStateError):
            previous(args)

    threading.excepthook = hook
    try:
        yield
    finally:
        threading.excepthook = previous


@contextlib.contextmanager
def _sigint_ignored() -> Iterator[None]:
    """Ignore further Ctrl-C while the workers are ended (main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
