"""``gustreport run CASE...``: analyze case files, write results and reports; one line
per case (a progress bar on a terminal) followed by its warnings and notices, a summary
table for a batch."""

from __future__ import annotations

import argparse
import gc
import sys
from pathlib import Path
from typing import TYPE_CHECKING, TextIO

from gustreport.commands.common import (
    EXIT_INTERNAL,
    EXIT_INTERRUPTED,
    EXIT_INVALID,
    EXIT_OK,
    Subparsers,
    message_lines,
    message_options,
    out_option,
    paused_collection,
    positive_int,
    shown_path,
)
from gustreport.errors import CaseError

if TYPE_CHECKING:
    from gustreport.commands.batch import CaseOutcome


def add_parser(sub: Subparsers) -> None:
    """Register ``run CASE... [--out DIR] [--no-pdf] [--jobs N] [--scheduler A] [--force]
    [--strict] [--quiet]``."""
    run = sub.add_parser("run", help="analyze case files; write results and reports")
    run.add_argument("cases", nargs="+", type=Path, metavar="CASE", help="case YAML file(s)")
    out_option(run)
    run.add_argument("--no-pdf", action="store_true", help="write results.yaml only")
    run.add_argument(
        "--jobs",
        "-j",
        type=positive_int,
        default=None,
        metavar="N",
        help="worker processes (default: the number of cores)",
    )
    run.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="run on a Dask distributed cluster (needs gustreport[dask])",
    )
    run.add_argument("--force", action="store_true", help="redo cases whose outputs are up to date")
    message_options(run)
    run.set_defaults(func=cmd_run)


def cmd_run(args: argparse.Namespace) -> int:
    """Run the cases; exit 0, 2 if any case was invalid, 1 on an internal error, 130 on
    Ctrl-C."""
    if len(args.cases) > 1:  # the collector is paused for each case (batch.run_one)
        return _run(args)
    # One case: the collector stays paused to the end, imports included. When the
    # process ends with it, the case's objects are frozen before the collector resumes:
    # collecting them would only free memory the operating system takes back; and its
    # report's charts are drawn on a second core (a batch already uses one per case).
    ends_process = getattr(args, "ends_process", False)
    if not ends_process:
        with paused_collection():
            return _run(args)
    from gustreport.render import beside

    beside.allow()
    if not args.no_pdf:
        beside.start()  # matplotlib imported beside, while this process reads the case
    try:
        with paused_collection():
            status = _run(args)
            gc.freeze()
    finally:
        beside.stop()
    return status


def _run(args: argparse.Namespace) -> int:
    from gustreport.commands import batch

    jobs = args.jobs or batch.default_jobs()
    show = _Progress(len(args.cases), quiet=args.quiet)
    try:
        outcomes = batch.run_batch(
            args.cases, args.out, pdf=not args.no_pdf, jobs=jobs, scheduler=args.scheduler,
            force=args.force, strict=args.strict, progress=show,
        )  # fmt: skip
    except KeyboardInterrupt:
        show.close()
        print("interrupted: finished reports are intact; rerun to complete the rest",
              file=sys.stderr)  # fmt: skip
        return EXIT_INTERRUPTED
    except CaseError as exc:  # e.g. the Dask extra missing
        show.close()
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_INVALID
    show.close()
    if len(outcomes) > 1:
        print(batch.summary_table(outcomes))
        print(f"summary: {args.out / 'summary.csv'}, {args.out / 'index.html'}")
    statuses = {o.status for o in outcomes}
    if "error" in statuses:
        return EXIT_INTERNAL
    return EXIT_INVALID if "invalid" in statuses else EXIT_OK


class _Progress:
    """A progress bar on a terminal; one plain line per case otherwise."""

    def __init__(self, total: int, *, quiet: bool = False) -> None:
        self.quiet = quiet
        self.bar = None
        if sys.stderr.isatty() and total > 1:
            from tqdm import tqdm

            self.bar = tqdm(total=total, unit="case", file=sys.stderr)

    def __call__(self, outcome: CaseOutcome, done: int, total: int) -> None:
        if self.bar is not None:
            self.bar.update(1)
        for stream, line in _outcome_lines(outcome, quiet=self.quiet):
            if self.bar is not None:
                self.bar.write(line, file=stream)
            else:
                print(line, file=stream, flush=True)  # flushed: 2>&1 keeps the order

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _outcome_lines(o: CaseOutcome, *, quiet: bool = False) -> list[tuple[TextIO, str]]:
    """What the console shows of one case: its line and the files written (stdout), then
    its warnings and notices (stderr, unless ``quiet``); errors on stderr."""
    if o.status == "invalid":
        return [(sys.stderr, f"error: {o.message}")]
    if o.status == "error":
        return [(sys.stderr, f"internal error while running {o.path}:\n{o.message.rstrip()}")]
    r = o.row
    head = (
        f"{o.case_id}: Ā_n = {r['A_bar_g_per_mps']:.4g} g/(m/s), N0_n = {r['N0_n_per_s']:.3g} /s, "
        f"Ā_yVT = {r['A_bar_N_per_mps']:.4g} N/(m/s), N0_VT = {r['N0_vt_per_s']:.3g} /s"
    )
    said = [] if quiet else message_lines(o.case_id or o.path, o.warnings, o.notices)
    messages = [(sys.stderr, m) for m in said]
    if o.status == "skipped":
        return [(sys.stdout, f"{head}\n  up to date (case file and version unchanged); "
                             f"--force to redo"), *messages]  # fmt: skip
    wrote = [(sys.stdout, f"  wrote {shown_path(f)}") for f in o.files]
    return [(sys.stdout, head), *wrote, *messages]
