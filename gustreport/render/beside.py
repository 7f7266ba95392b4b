"""The report's charts drawn beside the main process: in a forked child, in the order
they appear, while the main process lays out the PDF's pages (WeasyPrint asks for a
chart only when the layout reaches it, and draws it only when the pages are painted).
A single report so uses the machine's second processor core.

Only where the program allows it (:func:`allow`: ``gustreport run`` of one case, whose
process ends with it; a batch already runs one case per core), where the system can
fork, and while the process has a single thread (a fork copies the locks other threads
hold, never the threads that would release them). The child runs exactly the functions
the main process would, on the same objects, so the SVG text is the same byte for byte;
should the child fail in any way, the main process draws what it has not received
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
from typing import Any

_ALLOWED = [False]
_HEADER = struct.Struct("<Q")  # the length of the frame that follows [bytes]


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
        if beside and plan and _can_fork():
            self._fork()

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

    def _fork(self) -> None:
        read, write = os.pipe()
        try:
            pid = os.fork()
        except OSError:  # no more processes: draw here
            os.close(read)
            os.close(write)
            return
        if pid == 0:  # the child: draw, send, and end without any clean-up of its own
            os.close(read)
            status = 1
            try:
                with os.fdopen(write, "wb") as out:
                    for frame in _frames(self.plan):
                        out.write(_HEADER.pack(len(frame)) + frame)
                        out.flush()  # each figure as soon as it is drawn
                status = 0
            finally:
                os._exit(status)
        os.close(write)
        self.pid, self.pipe = pid, os.fdopen(read, "rb")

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
