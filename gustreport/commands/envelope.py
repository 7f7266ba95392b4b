"""``gustreport envelope CASE``: evaluate every condition of a case's envelope block and
write envelope.csv (streamed; with envelope.parquet beside it for a large envelope),
envelope.yaml (the critical and the failed conditions) and the envelope report."""

from __future__ import annotations

import argparse
import contextlib
import sys
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from gustreport.commands.common import (
    EXIT_OK,
    Subparsers,
    command,
    message_options,
    out_option,
    print_messages,
    shown_path,
)
from gustreport.commands.pipeline import case_messages, strict_refusal

LARGE_TABLE_ROWS = 10_000
"""Above this many conditions, envelope.parquet is written beside envelope.csv and the
PDF attaches the summary (envelope.yaml) instead of the whole table (its sha256 is in
the report)."""

FAILURES_PRINTED = 5
"""Failed conditions printed by the command (all are in envelope.csv and the report)."""


def add_parser(sub: Subparsers) -> None:
    """Register ``envelope CASE [--out DIR] [--scheduler ADDRESS] [--strict] [--quiet]``."""
    env = sub.add_parser("envelope", help="evaluate every condition of a case's envelope")
    env.add_argument("case", type=Path, metavar="CASE")
    out_option(env)
    env.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="evaluate the conditions on a Dask distributed cluster (needs gustreport[dask])",
    )
    message_options(env)
    env.set_defaults(func=cmd_envelope)


@command(lambda args: f"evaluating the envelope of {args.case}")
def cmd_envelope(args: argparse.Namespace) -> int:
    """Evaluate, write, and print the critical conditions, then the case's warnings and
    notices (``--strict`` refuses the case before any condition is evaluated)."""
    from gustreport.case import load_case

    case = load_case(args.case)
    # --strict: a case with warnings of its own is refused before any condition is
    # evaluated; an envelope with warnings of its conditions before anything is written.
    case_messages(case, strict=args.strict)
    with _progress_bar() as progress, _executor(getattr(args, "scheduler", None)) as executor:
        written, summary, doc = write_envelope(
            case, args.out, progress, executor=executor, strict=args.strict
        )
    print(summary)
    for f in written:
        print(f"  wrote {shown_path(f)}")
    # The envelope's warnings and notices: the case's, the regulation departures at each
    # speed point, the conditions refused or outside the charts (envelope.yaml has them).
    print_messages(case.id, doc["warnings"], doc["notices"], quiet=args.quiet)
    return EXIT_OK


def write_envelope(
    case: Any,
    out_dir: str | Path,
    progress: Callable[[int, int], None] | None = None,
    *,
    executor: Any = None,
    strict: bool = False,
) -> tuple[tuple[Path, ...], str, dict[str, Any]]:
    """Evaluate the envelope and write its files; returns (files, summary text,
    envelope.yaml's document). With ``strict`` an envelope with warnings is refused
    before anything is written.

    The tables are streamed to scratch files first (their sha256 goes into envelope.yaml
    and the report), then staged and renamed in with the rest, so nothing is half
    written and no table is ever held in memory as text.
    """
    from gustreport.analysis.envelope import critical_document, evaluate_envelope
    from gustreport.output.folder import (
        ENVELOPE_CSV,
        ENVELOPE_YAML,
        OutputFolder,
        file_chunks,
    )
    from gustreport.output.serialize import dump_yaml
    from gustreport.render.envelope import render_envelope

    folder = OutputFolder(out_dir, case.id)
    result = evaluate_envelope(case, progress, executor=executor)
    if strict and result.warnings:  # e.g. conditions the method refused: nothing written
        raise strict_refusal(case.source, result.warnings)
    large = len(result.rows) > LARGE_TABLE_ROWS
    with tempfile.TemporaryDirectory(prefix="gustreport-envelope-") as scratch:
        tables = _write_tables(result, Path(scratch), parquet=large)
        doc = critical_document(case, result, {name: sha for name, (_, sha) in tables.items()})
        summary = dump_yaml(doc).encode("utf-8")
        if large:  # the PDF carries the summary; the report names the tables and sha256
            attachment = (summary, ENVELOPE_YAML)
        else:
            attachment = (tables[ENVELOPE_CSV][0].read_bytes(), ENVELOPE_CSV)
        files: dict[str, Any] = render_envelope(case, result, doc, *attachment)
        files.update({name: file_chunks(path) for name, (path, _) in tables.items()})
        files[ENVELOPE_YAML] = summary
        return folder.write(files, revision=case.sha256), summary_text(doc), doc


def _write_tables(result: Any, scratch: Path, parquet: bool) -> dict[str, tuple[Path, str]]:
    """envelope.csv (and envelope.parquet) in ``scratch``: name → (path, sha256)."""
    from gustreport.output.folder import ENVELOPE_CSV, ENVELOPE_PARQUET, file_sha256, write_stream
    from gustreport.output.serialize import csv_stream, write_parquet

    columns = result.rows.columns  # with the tuned-gust columns when the case asks for them
    path = scratch / ENVELOPE_CSV
    tables = {ENVELOPE_CSV: (path, write_stream(path, csv_stream(columns, result.rows.blocks())))}
    if parquet:
        path = scratch / ENVELOPE_PARQUET
        write_parquet(path, columns, result.rows.blocks())
        tables[ENVELOPE_PARQUET] = (path, file_sha256(path))
    return tables


def summary_text(doc: dict[str, Any]) -> str:
    failed = doc.get("failed", 0)
    head = f"{doc['case']['id']}: {doc['conditions']} conditions"
    head += f" ({failed} failed)" if failed else ""
    lines = [head + ("; critical:" if doc["critical"] else "; none could be evaluated")]
    for item in doc["critical"].values():
        c = item["condition"]
        lines.append(
            f"  {item['description']:<34} {item['value']:>10.4g}  at {c['altitude_ft']:7.0f} ft, "
            f"{c['speed_point']} {c['speed_eas_mps']:.1f} m/s EAS, {c['mass_kg']:.0f} kg, "
            f"{c['loading']}"
        )
    for row in doc.get("failed_conditions", [])[:FAILURES_PRINTED]:
        lines.append(
            f"  failed: condition {row['index']} ({row['altitude_ft']:.0f} ft, "
            f"{row['speed_point']}, {row['mass_kg']:.0f} kg, {row['loading']}): {row['reason']}"
        )
    if failed > FAILURES_PRINTED:
        lines.append(f"  ... and {failed - FAILURES_PRINTED} more failed (envelope.csv, reason)")
    return "\n".join(lines)


@contextlib.contextmanager
def _progress_bar() -> Iterator[Callable[[int, int], None] | None]:
    """A progress bar on a terminal for an envelope of more than one chunk; nothing
    otherwise (a log or a pipe gets the summary only)."""
    if not sys.stderr.isatty():
        yield None
        return
    from gustreport.analysis.envelope import CHUNK

    bar: Any = None

    def update(done: int, total: int) -> None:
        nonlocal bar
        if bar is None and total > CHUNK:
            from tqdm import tqdm

            bar = tqdm(total=total, unit="condition", unit_scale=True, file=sys.stderr)
        if bar is not None:
            bar.update(done - bar.n)

    try:
        yield update
    finally:
        if bar is not None:
            bar.close()


@contextlib.contextmanager
def _executor(scheduler: str | None) -> Iterator[Any]:
    """A Dask cluster's executor for ``--scheduler`` (the batch's, see
    :func:`gustreport.commands.batch.make_executor`), else None: evaluated here."""
    if not scheduler:
        yield None
        return
    from gustreport.commands.batch import make_executor

    executor = make_executor(1, scheduler)
    try:
        yield executor
    finally:
        executor.shutdown(wait=True)
