"""What every command shares: exit statuses, error reporting, common options.

Exit statuses (CONTRACT.md): 0 success; 2 invalid input (``error: ...`` on stderr naming
the file, the key and the problem; nothing half-written); 1 internal error (with a
traceback, for a bug report); 130 interrupted. ``diff`` (and ``review``) follow
``diff(1)`` instead, because their 1 means "changed": 0 same, 1 changed, 2 invalid input,
3 internal error.
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import gc
import sys
import traceback
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import Any

from gustreport.errors import CaseError

EXIT_OK = 0
EXIT_INTERNAL = 1
EXIT_INVALID = 2
EXIT_INTERRUPTED = 130

EXIT_SAME, EXIT_CHANGED, EXIT_DIFF_INTERNAL = 0, 1, 3
"""``diff``'s statuses, as ``diff(1)``: its 1 means "changed", so a crash is 3."""

Handler = Callable[[argparse.Namespace], int]


def command(
    doing: Callable[[argparse.Namespace], str], internal_status: int = EXIT_INTERNAL
) -> Callable[[Handler], Handler]:
    """Decorate a command handler ``fn(args) -> exit status``: an input error is printed
    as ``error: ...`` without a traceback (status 2); any other exception is an internal
    error, printed with its traceback for a bug report (``internal_status``).

    ``doing(args)`` says what the command was doing, for the internal-error message.
    """

    def decorate(handler: Handler) -> Handler:
        @functools.wraps(handler)
        def run(args: argparse.Namespace) -> int:
            try:
                return handler(args)
            except CaseError as exc:
                print(f"error: {exc}", file=sys.stderr)
                return EXIT_INVALID
            except Exception:
                print(f"internal error while {doing(args)}:", file=sys.stderr)
                traceback.print_exc()
                return internal_status

        return run

    return decorate


def out_option(parser: argparse.ArgumentParser, default: Path = Path("out")) -> None:
    """``--out DIR``, the output folder of every command that writes."""
    parser.add_argument(
        "--out",
        type=Path,
        default=default,
        metavar="DIR",
        help=f"output folder (default: {default})",
    )


def shown_path(path: str | Path) -> str:
    """A path as the console shows it: relative to the working folder when inside it
    (``out/paper-sample/report.pdf``, as the user typed ``--out``), else absolute."""
    absolute = Path(path).absolute()
    try:
        return str(absolute.relative_to(Path.cwd()))
    except ValueError:
        return str(absolute)


def positive_int(text: str) -> int:
    """An argparse type: an integer of at least 1."""
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError("must be at least 1")
    return value


Subparsers = Any
"""The object ``ArgumentParser.add_subparsers()`` returns (argparse has no public type)."""


@contextlib.contextmanager
def paused_collection() -> Iterator[None]:
    """Python's cyclic garbage collector paused for one case (restored as it was after).

    A report makes about a million objects that live until it is written (the layout of
    every page, the charts' artists, the imported libraries); each full collection in
    between walks all of them, and together they took an eighth of a cold run. Memory is
    still freed by reference counting; only cycles wait until the collector runs again
    after the case (about 15 MB for one report). Nested pauses keep the outer one.
    """
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


# --------------------------------------------------------------------------------------
# Warnings and notices at the console; --strict and --quiet
# --------------------------------------------------------------------------------------

STRICT_HELP = (
    "refuse a case with warnings (an assumption made, or a value that is probably a "
    "mistake): exit 2, nothing written, the warnings listed as the reasons; notices "
    "are never refused"
)
QUIET_HELP = "do not print the warnings and notices (they stay in the output files)"


def message_options(parser: argparse.ArgumentParser, *, writes: bool = True) -> None:
    """``--strict`` and ``--quiet``, for every command that reads cases (``writes``:
    whether the command writes output files, for the help texts)."""
    strict_help = STRICT_HELP if writes else STRICT_HELP.replace(", nothing written", "")
    quiet_help = QUIET_HELP if writes else QUIET_HELP.split(" (")[0]
    parser.add_argument("--strict", action="store_true", help=strict_help)
    parser.add_argument("--quiet", "-q", action="store_true", help=quiet_help)


def message_lines(case_id: str, warnings: Sequence[str], notices: Sequence[str]) -> list[str]:
    """``<id>: warning: <text>`` and ``<id>: notice: <text>``, one line each (a message
    that spans lines is joined: one line per message, for grep and for editors).

    >>> message_lines("c1", ["beta_max small"], ["outside the charts"])
    ['c1: warning: beta_max small', 'c1: notice: outside the charts']
    """
    return [
        f"{case_id}: {kind}: {' '.join(text.split())}"
        for kind, texts in (("warning", warnings), ("notice", notices))
        for text in texts
    ]


def print_messages(
    case_id: str, warnings: Sequence[str], notices: Sequence[str], *, quiet: bool
) -> None:
    """The warnings and notices of a case on stderr (after the case's own lines), unless
    ``quiet``. stdout is flushed first, so that ``2>&1`` keeps the order."""
    if quiet:
        return
    sys.stdout.flush()
    for line in message_lines(case_id, warnings, notices):
        print(line, file=sys.stderr, flush=True)
