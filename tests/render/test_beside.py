"""The report's charts drawn beside the main process (render/beside.py): in a forked
child where the program allows it, here otherwise or where the child fails; the same SVG
text either way, and nothing left running."""

from __future__ import annotations

import functools
import os
import time

import pytest

from gustreport.render import beside


def _draw(name: str, main: int, fail_in_child: tuple[str, ...]) -> str:
    if os.getpid() != main and name in fail_in_child:
        os._exit(3)  # the child dies on this figure
    return f"<svg>{name} drawn by {'child' if os.getpid() != main else 'main'}</svg>"


def _plan(*names: str, fail_in_child: tuple[str, ...] = ()) -> dict:
    """A plan the child can be handed: functions of this module, pickled by name."""
    main = os.getpid()
    return {name: functools.partial(_draw, name, main, fail_in_child) for name in names}


def _slow() -> str:
    time.sleep(3600)
    return "<svg/>"


SINGLE_THREADED = beside.single_threaded


@pytest.fixture
def allowed(monkeypatch):
    """Forks allowed, as in ``gustreport run`` of one case. The test process counts as
    single-threaded: threads that earlier tests of the suite leave behind cannot disturb
    a child that only runs these plans (the check itself is tested on its own below)."""
    assert hasattr(os, "fork"), "the platforms gustreport runs on can fork"
    monkeypatch.setattr(beside, "single_threaded", lambda: True)
    beside.allow()
    try:
        yield
    finally:
        beside.allow(False)


def test_allowed_the_figures_are_drawn_in_a_child_in_order(allowed):
    drawings = beside.Drawings(_plan("a", "b", "c"), beside=True)
    assert drawings.pid is not None
    try:
        assert drawings.svg("b") == "<svg>b drawn by child</svg>"  # waits past "a"
        assert list(drawings.drawn) == ["a", "b"]
        assert drawings.source("a")() == "<svg>a drawn by child</svg>"
        assert drawings.svg("c") == "<svg>c drawn by child</svg>"
    finally:
        drawings.close()
    assert drawings.pid is None


def test_not_allowed_or_not_asked_the_figures_are_drawn_here_on_first_use(allowed):
    here = beside.Drawings(_plan("a", "b"))  # beside not asked
    assert here.pid is None
    assert here.svg("b") == "<svg>b drawn by main</svg>"
    assert list(here.drawn) == ["b"]
    beside.allow(False)
    not_allowed = beside.Drawings(_plan("a"), beside=True)
    assert not_allowed.pid is None
    assert not_allowed.svg("a") == "<svg>a drawn by main</svg>"


def test_no_child_while_another_thread_runs(allowed, monkeypatch):
    """A fork copies the locks other threads hold: with a second thread, drawn here."""
    import threading

    monkeypatch.setattr(beside, "single_threaded", SINGLE_THREADED)
    stop = threading.Event()
    thread = threading.Thread(target=stop.wait)
    thread.start()
    try:
        drawings = beside.Drawings(_plan("a"), beside=True)
        assert drawings.pid is None
        assert drawings.svg("a") == "<svg>a drawn by main</svg>"
    finally:
        stop.set()
        thread.join()


def test_a_child_that_dies_leaves_the_rest_to_the_main_process(allowed):
    drawings = beside.Drawings(_plan("a", "b", "c", fail_in_child=("b",)), beside=True)
    pid = drawings.pid
    assert drawings.svg("c") == "<svg>c drawn by main</svg>"
    assert drawings.svg("a") == "<svg>a drawn by child</svg>"  # received before it died
    assert drawings.svg("b") == "<svg>b drawn by main</svg>"
    assert drawings.pid is None
    with pytest.raises(ChildProcessError):  # reaped: no zombie left
        os.waitpid(pid, 0)


def test_drawings_no_longer_wanted_end_the_child(allowed):
    """close() kills a child still drawing (here one that would draw for an hour) and
    reaps it; nothing is left running."""
    drawings = beside.Drawings({"slow": _slow}, beside=True)
    pid = drawings.pid
    assert pid is not None
    drawings.close()
    assert drawings.pid is None
    with pytest.raises(ChildProcessError):  # reaped: no zombie left
        os.waitpid(pid, 0)
    with pytest.raises(ProcessLookupError):  # and gone
        os.kill(pid, 0)


def test_a_child_started_early_draws_the_plan_it_is_handed(allowed):
    """start() forks before the plan exists (the program's start); the first Drawings
    with ``beside`` hands it the plan (pickled) and receives the figures in order."""
    beside.start()
    try:
        ((pid, _, _),) = beside._WAITING
        drawings = beside.Drawings(_plan("a", "b"), beside=True)
        assert drawings.pid == pid and beside._WAITING == []
        assert drawings.svg("b") == "<svg>b drawn by child</svg>"
        assert drawings.svg("a") == "<svg>a drawn by child</svg>"
        drawings.close()
    finally:
        beside.stop()
    with pytest.raises(ChildProcessError):  # reaped
        os.waitpid(pid, 0)


def test_a_plan_that_cannot_be_handed_over_is_drawn_here(allowed):
    """A plan pickle cannot send (here: lambdas) ends the early child; every figure is
    then drawn by the main process."""
    beside.start()
    ((pid, _, _),) = beside._WAITING
    unpicklable = {name: (lambda name=name: f"<svg>{name} drawn here</svg>") for name in "ab"}
    drawings = beside.Drawings(unpicklable, beside=True)
    assert drawings.pid is None
    assert drawings.svg("b") == "<svg>b drawn here</svg>"
    with pytest.raises(ChildProcessError):  # ended and reaped
        os.waitpid(pid, 0)


def test_stop_ends_an_early_child_no_plan_came_to(allowed):
    """A run that draws no chart (an invalid case, outputs up to date) ends its early
    child: nothing is left running, no zombie."""
    beside.start()
    beside.start()  # one child at most
    ((pid, _, _),) = beside._WAITING
    beside.stop()
    assert beside._WAITING == []
    with pytest.raises(ChildProcessError):
        os.waitpid(pid, 0)
    with pytest.raises(ProcessLookupError):
        os.kill(pid, 0)


def test_no_early_child_where_forks_are_not_allowed(allowed):
    beside.allow(False)
    beside.start()
    assert beside._WAITING == []
    beside.stop()  # nothing to stop
