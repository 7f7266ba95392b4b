"""The report's charts drawn beside the main process: in a forked child, in the order
they appear, while the main process lays out the PDF's pages (WeasyPrint asks for a
chart only when the layout reaches it, and draws it only when the pages are painted).
A single report so uses the machine's second processor core.

Only where the program allows it (:func:`allow`: ``gustreport run`` of one case, whose
process ends with it; a batch already runs one case per core), where the system can
fork, and while the process has a single thread (a fork copies the locks other threads
hold, never the threads that would release them).

The child is forked by :func:`start`, as early as the command can (then it imports
matplotlib while the main process imports the rest, reads the case and computes), or
else when :class:`Drawings` first needs it. It waits for its plan, which Drawings sends
it pickled, and runs exactly the functions the main process would, on the same numbers,
so the SVG text is the same byte for byte; should the child fail in any way (a plan
that cannot be pickled included), the main process draws what it has not received
itself.
"""

from __future__ import annotations

import contextlib
import os
import pickle
import signal
import struct
import sys
import threading
from collections.abc import Callable, Iterator
from typing import Any, NoReturn

_ALLOWED = [False]
_HEADER = struct.Struct("<Q")  # the length of the frame that follows [bytes]
_WAITING: list[tuple[int, int, int]] = []  # a child forked early: (pid, plan fd, frames fd)


def allow(allowed: bool = True) -> None:
    """Let :class:`Drawings` fork (the program's own process, one case)."""
    _ALLOWED[0] = allowed


class Drawings:
    """The SVG text of each figure of ``plan`` (``{name: draw}``, in order): with
    ``beside`` (and where allowed) drawn in a child, else here on first use."""

    def __init__(self, plan: dict[str, Callable[[], str]], *, beside: bool = False) -> None:
        self.plan = plan
        self.drawn: dict[str, str] = {}
        self.pid: int | None = None
        self.pipe: Any = None
        if beside and plan:
            start()  # the program forks its child early; else it is forked now
            if _WAITING:
                self._hand_over(*_WAITING.pop())

    def source(self, name: str) -> Callable[[], str]:
        """A function giving the SVG text of figure ``name`` (waits for it if needed)."""
        return lambda: self.svg(name)

    def svg(self, name: str) -> str:
        """The SVG text of figure ``name``."""
        while name not in self.drawn and self.pid is not None:
            self._receive()
        if name not in self.drawn:
            self.drawn[name] = self.plan[name]()
        return self.drawn[name]

    def _hand_over(self, pid: int, plan_fd: int, frames_fd: int) -> None:
        """Send the plan to the child :func:`start` forked; it draws from there on."""
        self.pid, self.pipe = pid, os.fdopen(frames_fd, "rb")
        try:
            with os.fdopen(plan_fd, "wb") as out:
                pickle.dump(self.plan, out, protocol=pickle.HIGHEST_PROTOCOL)
        except Exception:  # a plan that cannot be sent (or a child gone): draw here
            self.close()

    def _receive(self) -> None:
        """Read the child's next figure; at its end (or a damaged frame) stop listening."""
        try:
            header = self.pipe.read(_HEADER.size)
            if len(header) == _HEADER.size:
                (size,) = _HEADER.unpack(header)
                frame = self.pipe.read(size)
                if len(frame) == size:
                    name, svg = pickle.loads(frame)
                    self.drawn[name] = svg
                    return
        except Exception:  # a damaged message: draw the rest here
            pass
        self.close()

    def close(self) -> None:
        """Stop the child (its drawings are no longer wanted, or it has sent them all)."""
        if self.pid is None:
            return
        pid, pipe = self.pid, self.pipe
        self.pid = self.pipe = None
        pipe.close()
        with contextlib.suppress(ProcessLookupError):  # it has ended already
            os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)


def start() -> None:
    """Fork the child that draws the charts now, where :func:`allow` allows it: it
    imports matplotlib and waits for the plan of the first :class:`Drawings` with
    ``beside``; :func:`stop` ends it if none comes."""
    if _WAITING or not _can_fork():
        return
    plan_read, plan_write = os.pipe()
    frames_read, frames_write = os.pipe()
    try:
        pid = os.fork()
    except OSError:  # no more processes: the charts are drawn here
        for fd in (plan_read, plan_write, frames_read, frames_write):
            os.close(fd)
        return
    if pid == 0:
        os.close(plan_write)
        os.close(frames_read)
        _child(plan_read, frames_write)
    os.close(plan_read)
    os.close(frames_write)
    _WAITING.append((pid, plan_write, frames_read))


def stop() -> None:
    """End the child :func:`start` forked, if no plan was handed to it."""
    while _WAITING:
        pid, plan_fd, frames_fd = _WAITING.pop()
        os.close(plan_fd)  # it reads the end of its plan, and ends
        os.close(frames_fd)
        with contextlib.suppress(ProcessLookupError):
            os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)


def _plan_from(fd: int) -> dict[str, Callable[[], str]]:
    """The plan the parent sends on ``fd``, read by a thread while this one imports
    matplotlib (a plan larger than the pipe holds would otherwise hold up the parent)."""
    received: list[bytes] = []

    def receive() -> None:
        with os.fdopen(fd, "rb") as plan:
            received.append(plan.read())

    reader = threading.Thread(target=receive, daemon=True)
    reader.start()
    import gustreport.charts.case  # noqa: F401  matplotlib, while the parent computes

    reader.join()
    return pickle.loads(received[0])


def _child(plan_fd: int, fd: int) -> NoReturn:
    """The child's life: get the plan, draw each figure and send it as soon as it is
    drawn, and end without any clean-up of its own (nor the parent's)."""
    status = 1
    try:
        with os.fdopen(fd, "wb") as out:
            for frame in _frames(_plan_from(plan_fd)):
                out.write(_HEADER.pack(len(frame)) + frame)
                out.flush()
        status = 0
    finally:
        os._exit(status)


def _can_fork() -> bool:
    # macOS: its system libraries do not survive a fork of a process that uses them
    forks = hasattr(os, "fork") and sys.platform != "darwin"
    return _ALLOWED[0] and forks and single_threaded()


def single_threaded() -> bool:
    """True while this process runs one thread only."""
    return threading.active_count() == 1


def _frames(plan: dict[str, Callable[[], str]]) -> Iterator[bytes]:
    for name, draw in plan.items():
        yield pickle.dumps((name, draw()), protocol=pickle.HIGHEST_PROTOCOL)
