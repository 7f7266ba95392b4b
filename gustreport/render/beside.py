"""Work done beside the main process: the report's charts drawn in a forked child while
the main process prepares the rest of the document (WeasyPrint's import, the tables,
the page head), so that a single report uses a second processor core.

Only where the program allows it (:func:`allow`: ``gustreport run`` of one case, whose
process ends with it; a batch already runs one case per core) and where the system can
fork. The child computes exactly what the main process would (the same function of the
same objects), so the output is byte for byte the same; should the child fail in any
way, the main process computes it itself.
"""

from __future__ import annotations

import contextlib
import os
import pickle
import signal
import sys
from collections.abc import Callable
from typing import Generic, TypeVar

T = TypeVar("T")

_ALLOWED = [False]


def allow(allowed: bool = True) -> None:
    """Let :func:`start` fork (the program's own process, one case)."""
    _ALLOWED[0] = allowed


class Beside(Generic[T]):
    """``make()``, computed in a forked child when allowed, else on :meth:`result`."""

    def __init__(self, make: Callable[[], T]) -> None:
        self.make = make
        self.pid: int | None = None
        self.fd: int | None = None
        # macOS: its system libraries do not survive a fork of a process that uses them
        if _ALLOWED[0] and hasattr(os, "fork") and sys.platform != "darwin":
            self._fork()

    def _fork(self) -> None:
        read, write = os.pipe()
        try:
            pid = os.fork()
        except OSError:  # no more processes: compute it here
            os.close(read)
            os.close(write)
            return
        if pid == 0:  # the child: compute, send, and end without any clean-up of its own
            os.close(read)
            status = 1
            try:
                data = pickle.dumps(self.make(), protocol=pickle.HIGHEST_PROTOCOL)
                with os.fdopen(write, "wb") as out:
                    out.write(data)
                status = 0
            finally:
                os._exit(status)
        os.close(write)
        self.pid, self.fd = pid, read

    def result(self) -> T:
        """The value: the child's, or computed here if there is no child or it failed."""
        if self.pid is None or self.fd is None:
            return self.make()
        pid, fd = self.pid, self.fd
        self.pid = self.fd = None
        with os.fdopen(fd, "rb") as pipe:
            data = pipe.read()
        _, status = os.waitpid(pid, 0)
        if status == 0 and data:
            try:
                return pickle.loads(data)
            except Exception:  # a damaged message: compute it here
                pass
        return self.make()

    def close(self) -> None:
        """End the child if its value is no longer wanted (an error in the main process)."""
        if self.pid is None or self.fd is None:
            return
        pid, fd = self.pid, self.fd
        self.pid = self.fd = None
        os.close(fd)
        with contextlib.suppress(ProcessLookupError):  # it has ended already
            os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)


def start(make: Callable[[], T]) -> Beside[T]:
    """Begin ``make()`` beside the main process (see the module)."""
    return Beside(make)
