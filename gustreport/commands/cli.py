"""The command line: ``gustreport COMMAND ...``; one module per command, this one only
dispatches. Exit statuses: :mod:`gustreport.commands.common`."""

from __future__ import annotations

import argparse
import gc
import importlib
import sys
from collections.abc import Sequence

from gustreport.version import __version__

COMMANDS = ("run", "validate", "envelope", "verify", "diff", "review", "charts", "new", "schema")
"""The subcommands, in the order ``--help`` lists them; each is the module
``gustreport.commands.<name>`` with its ``add_parser``."""


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """The parser of every subcommand, or of the subcommand ``only`` alone.

    A subcommand's module is imported when its parser is built, and some import what they
    compute with (``diff`` the analysis, ``verify`` its defaults): building the one that
    was typed keeps a command from paying for the others' imports.
    """
    parser = argparse.ArgumentParser(
        prog="gustreport",
        description="Gust loads of small rigid airplanes: continuous turbulence by the "
        "two-plane power-spectral method, beside the discrete K_g method.",
    )
    parser.add_argument("--version", action="version", version=f"gustreport {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in COMMANDS if only is None else (only,):
        importlib.import_module(f"gustreport.commands.{name}").add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run one command; ``argv`` None: the program's own arguments, and the process ends
    after the command (``args.ends_process``), as with ``gustreport`` and
    ``python -m gustreport``."""
    ends_process = argv is None
    if ends_process:
        from gustreport.commands.startup import defer_unused_imports

        defer_unused_imports()
    argv = sys.argv[1:] if argv is None else list(argv)
    # The typed subcommand alone (its help and errors are the same); anything else, such
    # as --help, --version or an unknown command, gets the whole parser.
    only = argv[0] if argv and argv[0] in COMMANDS else None
    args = build_parser(only).parse_args(argv)
    args.ends_process = ends_process
    status = int(args.func(args))
    if ends_process:
        # Python collects every cycle once more when it exits (a tenth of a second and
        # more after a report): memory the operating system takes back anyway.
        gc.freeze()
    return status


if __name__ == "__main__":
    sys.exit(main())
