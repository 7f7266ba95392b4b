"""One cold report, today's release beside this checkout: `gustreport run CASE --force`
with HTML and PDF, and with `--no-pdf`, each as a fresh process (imports included, as a
user sees it). Prints the median times and the ratios new/release.

The release (default: commit 366c550, the one before the report rework) is exported
with `git archive` into a temporary folder, and this checkout's files (as they are in
the working tree) are copied beside it; each is installed there with pip (no
dependencies: both run on the same interpreter and libraries, so only gustreport's own
code differs). Both are installed alike, so both import from the bytecode pip compiled:
run from the checkout's sources, the new code would be compiled afresh on every run
wherever PYTHONDONTWRITEBYTECODE is set, and the release would not. Each version runs
its own copy of the case file (the release does not know the newer case keys). Runs
alternate release/new, so that a change in the machine's load affects both alike; one
warm-up run of each is discarded (it fills pint's cache folder, the compiled templates
and the page cache). Besides the median, the fastest run of each is shown: another load
on the machine only ever adds time, so on a shared machine the minimum is the steadier
figure. The CPU time counts the child that draws the charts beside the PDF's layout
(render/beside.py): the two cores shorten the wall-clock time, not the CPU time.

    .venv/bin/python benchmarks/report.py [--runs 5] [--release 366c550] [--case CASE]
                                          [--same-case]

``--same-case``: both versions run the release's copy of the case file, so that a case
file that has since grown (cases/utility-single-us.yaml asks for a mission, a V-n diagram
and document control the release's copy does not) compares the same work.
"""

from __future__ import annotations

import argparse
import os
import platform
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RELEASE = "366c550"


def export_release(rev: str, source: Path) -> None:
    """Write the files of commit ``rev`` into ``source``."""
    archive = subprocess.run(
        ["git", "-C", str(ROOT), "archive", "--format=tar", rev],
        check=True,
        capture_output=True,
    ).stdout
    subprocess.run(["tar", "-x", "-C", str(source)], input=archive, check=True)


def export_checkout(source: Path) -> None:
    """Copy this checkout's files (tracked, and new ones git does not ignore), as they are
    in the working tree, to ``source``."""
    listed = subprocess.run(
        ["git", "-C", str(ROOT), "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
        check=True,
        capture_output=True,
    ).stdout.decode()
    for name in filter(None, listed.split("\0")):
        if (ROOT / name).is_file():
            (source / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, source / name)


def install(source: Path, site: Path) -> None:
    """Install the package in ``source`` (without dependencies) into ``site``."""
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "--quiet", "--no-deps",
         "--target", str(site), str(source)],
        check=True,
        capture_output=True,
    )  # fmt: skip


def timed(cmd: list[str], env: dict[str, str], cwd: Path) -> tuple[float, float]:
    """Wall-clock and CPU (user + system) seconds of one run of ``cmd``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True, env=env, cwd=cwd)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=5, help="timed runs of each (default 5)")
    parser.add_argument("--release", default=RELEASE, help=f"the release (default {RELEASE})")
    parser.add_argument("--case", default="cases/paper-sample.yaml", help="case, repo-relative")
    parser.add_argument(
        "--same-case",
        action="store_true",
        help="both run the release's copy of the case (the same inputs, the same sections "
        "asked for), not each its own",
    )
    args = parser.parse_args()

    with tempfile.TemporaryDirectory(prefix="gustreport-bench-") as tmp:
        folder = Path(tmp)
        sources = {name: folder / f"source-{name}" for name in ("release", "new")}
        for source in sources.values():
            source.mkdir()
        export_release(args.release, sources["release"])
        export_checkout(sources["new"])
        for name, source in sources.items():
            install(source, folder / f"site-{name}")
        base_env = {**os.environ, "SOURCE_DATE_EPOCH": "1765000000"}
        base_env.pop("PYTHONPATH", None)
        # Each runs from a folder that holds no other gustreport (python -m puts the
        # working folder first on sys.path), from its own install, on its own copy of
        # the case.
        versions = {
            name: ({**base_env, "PYTHONPATH": str(folder / f"site-{name}")}, source)
            for name, source in sources.items()
        }
        cwd = folder / "run"
        cwd.mkdir()
        modes = {"HTML + PDF": [], "--no-pdf": ["--no-pdf"]}
        times: dict[tuple[str, str], list[tuple[float, float]]] = {}
        for i in range(args.runs + 1):
            for mode, extra in modes.items():
                for name, (env, checkout) in versions.items():
                    out = folder / f"out-{name}"
                    case = (sources["release"] if args.same_case else checkout) / args.case
                    cmd = [sys.executable, "-m", "gustreport", "run", str(case),
                           "--out", str(out), "--force", *extra]  # fmt: skip
                    seconds = timed(cmd, env, cwd)
                    if i > 0:  # the first round warms the caches
                        times.setdefault((mode, name), []).append(seconds)

    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"load average {os.getloadavg()[0]:.1f}; Python {platform.python_version()}")  # fmt: skip
    copy = "the release's copy for both" if args.same_case else "each version's own copy"
    print(f"case {args.case} ({copy}); release {args.release}; {args.runs} cold runs each")
    print("(wall: elapsed time; CPU: user + system time of the process, which another load")
    print(" on the machine disturbs less; median and fastest run)")
    print(f"{'':12s} {'':5s} {'':6s} {'release':>9s} {'new':>9s} {'new/release':>12s}")
    for mode in modes:
        for i, kind in enumerate(("wall", "CPU")):
            for label, pick in (("median", statistics.median), ("min", min)):
                release = pick(t[i] for t in times[(mode, "release")])
                new = pick(t[i] for t in times[(mode, "new")])
                print(f"{mode:12s} {kind:5s} {label:6s} {release:8.2f}s {new:8.2f}s "
                      f"{new / release:11.0%}")  # fmt: skip


if __name__ == "__main__":
    main()
