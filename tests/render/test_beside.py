"""Work beside the main process (render/beside.py): computed in a forked child where
allowed, here otherwise or when the child fails; the same value either way."""

from __future__ import annotations

import os
import sys

import pytest

from gustreport.render import beside

needs_fork = pytest.mark.skipif(
    not hasattr(os, "fork") or sys.platform == "darwin", reason="no fork here"
)


@pytest.fixture
def allowed():
    beside.allow()
    try:
        yield
    finally:
        beside.allow(False)


@needs_fork
def test_allowed_the_value_is_computed_in_a_child(allowed):
    main = os.getpid()
    work = beside.start(lambda: (os.getpid(), [1.5, "Φ", {"x": 2}]))
    pid, value = work.result()
    assert pid != main
    assert value == [1.5, "Φ", {"x": 2}]


def test_not_allowed_the_value_is_computed_here():
    main = os.getpid()
    assert beside.start(os.getpid).result() == main


@needs_fork
def test_a_failing_child_leaves_the_work_to_the_main_process(allowed):
    main = os.getpid()

    def make() -> int:
        if os.getpid() != main:
            raise RuntimeError("fails in the child only")
        return 42

    assert beside.start(make).result() == 42


@needs_fork
def test_a_value_no_longer_wanted_ends_the_child(allowed):
    import time

    work = beside.start(lambda: time.sleep(30))
    pid = work.pid
    assert pid is not None
    started = time.monotonic()
    work.close()
    assert time.monotonic() - started < 10
    with pytest.raises(ChildProcessError):  # reaped: no zombie left
        os.waitpid(pid, 0)
