"""Envelope throughput and memory, side by side with single runs in the same process.

Sweeps the light-twin case over dense envelopes (about 10^4 and 10^5 conditions: the
case's 3 speeds x 3 masses x 2 loadings at 556 or 5,556 altitudes from 0 to 6,937.5 m),
read from a case file written here (so reading the block is timed too), and times:

- reading the case file (``load_case``, which checks every altitude against the ISA);
- the vectorised envelope (``evaluate_envelope``), beside a sample of the same conditions
  run one by one through ``analyze`` (the path a loop over single cases would take), and
  their ratio;
- the peak memory of the evaluation (tracemalloc, in a second run), per condition;
- streaming envelope.csv and writing envelope.parquet;
- the whole ``gustreport envelope`` (all files, the PDF report included).

The memory figure that matters is the growth per condition between the two sizes (the
chunk's intermediate arrays are a constant).

Then the tuned discrete gust of 25.341(a) (``regulation.tuned_gust``), on the executive
jet of cases/executive-jet-envelope.yaml at 132 and 528 conditions (132 with
``--quick``): the envelope with and without the tuned gust, their difference per
condition (the tuned gust's cost), beside a sample of the same conditions run one by one
through the single run's tuned-gust stage (``tuned_gust_values``: its search,
``tuned_gust_response``, timed inside it, and the whole stage, which also computes the
report's histories), and the peak memory of the evaluation at both sizes.

    .venv/bin/python benchmarks/envelope.py [--quick] [--tuned]   (--tuned: that part only)
"""

from __future__ import annotations

import copy
import platform
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

import numpy as np
import yaml

from gustreport import analysis, load_case
from gustreport.analysis.envelope import COLUMNS, condition_case, conditions, evaluate_envelope
from gustreport.commands.envelope import write_envelope
from gustreport.output.folder import write_stream
from gustreport.output.serialize import csv_stream, write_parquet

ROOT = Path(__file__).resolve().parent.parent
SAMPLE = 500  # single runs timed per envelope


def case_file(folder: Path, altitudes: int) -> Path:
    """The light twin with ``altitudes`` altitudes from 0 to 6,937.5 m (18 conditions each)."""
    doc = yaml.safe_load((ROOT / "cases" / "light-twin-dive.yaml").read_text())
    doc = copy.deepcopy(doc)
    step = 6937.5 / (altitudes - 1)
    doc["envelope"]["altitude_range"] = {"from": "0 m", "to": "6937.5 m", "step": f"{step!r} m"}
    path = folder / f"envelope-{altitudes}.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def best_of(n: int, fn) -> tuple[float, float, object]:
    """Best wall and CPU time of ``n`` runs (this machine is shared: the best is the
    least disturbed), and the last result."""
    wall = cpu = float("inf")
    out = None
    for _ in range(n):
        w, c = time.perf_counter(), time.process_time()
        out = fn()
        wall = min(wall, time.perf_counter() - w)
        cpu = min(cpu, time.process_time() - c)
    return wall, cpu, out


def measure(path: Path, repeat: int) -> tuple[int, int]:
    t_read, _, case = best_of(repeat, lambda: load_case(path))
    n = case.envelope.size
    sample = list(conditions(case))[:: max(1, n // SAMPLE)]

    def loop() -> None:
        for c in sample:
            analysis.analyze(condition_case(case, c))

    # Interleaved, so that both see the same load: vectorised, loop, vectorised, ...
    t_env = c_env = t_one = c_one = float("inf")
    result = None
    for _ in range(repeat):
        w, c, result = best_of(1, lambda: evaluate_envelope(case))
        t_env, c_env = min(t_env, w), min(c_env, c)
        w, c, _ = best_of(1, loop)
        t_one, c_one = min(t_one, w / len(sample)), min(c_one, c / len(sample))

    tracemalloc.start()
    evaluate_envelope(case)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()

    with tempfile.TemporaryDirectory() as tmp:
        t_csv, _, _ = best_of(1, lambda: write_stream(
            Path(tmp) / "e.csv", csv_stream(COLUMNS, result.rows.blocks())))  # fmt: skip
        size_csv = (Path(tmp) / "e.csv").stat().st_size
        t_pq, _, _ = best_of(1, lambda: write_parquet(
            Path(tmp) / "e.parquet", COLUMNS, result.rows.blocks()))  # fmt: skip
        size_pq = (Path(tmp) / "e.parquet").stat().st_size
        t_all, _, _ = best_of(1, lambda: write_envelope(case, tmp))

    failed = int(np.count_nonzero(result.rows.failed))
    print(f"\n{n:,} conditions ({failed} failed)")
    print(f"  reading the case file:       {t_read * 1e3:8.1f} ms")
    print(f"  vectorised envelope:         {t_env:8.3f} s  ({n / t_env:,.0f} conditions/s; "
          f"CPU {c_env:.3f} s)")  # fmt: skip
    print(f"  one analyze() per condition: {t_one * 1e3:8.3f} ms ({1 / t_one:,.0f} conditions/s; "
          f"CPU {c_one * 1e3:.3f} ms; {len(sample)} sampled; "
          f"{t_one * n:.1f} s for all)")  # fmt: skip
    print(f"  ratio (single runs / vectorised): {t_one * n / t_env:.1f}x "
          f"(CPU time: {c_one * n / c_env:.1f}x)")  # fmt: skip
    print(f"  peak memory of the evaluation: {peak / 2**20:.1f} MB "
          f"({peak / n:,.0f} bytes per condition, tracemalloc)")  # fmt: skip
    print(f"  envelope.csv streamed:       {t_csv:8.3f} s  ({size_csv / 2**20:.1f} MB)")
    print(f"  envelope.parquet:            {t_pq:8.3f} s  ({size_pq / 2**20:.1f} MB)")
    print(f"  gustreport envelope, all files and the PDF: {t_all:.2f} s")
    return n, peak


def jet_file(folder: Path, altitudes: int, tuned: bool = True) -> Path:
    """The jet with ``altitudes`` altitudes from 0 to 20,000 ft (12 conditions each)."""
    doc = yaml.safe_load((ROOT / "cases" / "executive-jet-envelope.yaml").read_text())
    step = 20000 / (altitudes - 1)
    doc["envelope"]["altitude_range"] = {"from": "0 ft", "to": "20000 ft", "step": f"{step!r} ft"}
    if not tuned:
        del doc["regulation"]["tuned_gust"]
    path = folder / f"jet-{altitudes}-{'tuned' if tuned else 'plain'}.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def measure_tuned(folder: Path, altitudes: int, sampled: int = 6) -> tuple[int, int]:
    """The tuned gust's cost per condition in the envelope beside the single run's."""
    from gustreport.analysis.single import setup_planes
    from gustreport.analysis.tuned_gust import tuned_gust_values

    case = load_case(jet_file(folder, altitudes))
    plain = load_case(jet_file(folder, altitudes, tuned=False))
    n = case.envelope.size
    t_tuned, c_tuned, result = best_of(1, lambda: evaluate_envelope(case))
    t_plain, c_plain, _ = best_of(2, lambda: evaluate_envelope(plain))
    sample = list(conditions(case))[:: max(1, n // sampled)]

    from gustreport.core import tuned_gust as tg

    search = [0.0, 0.0]  # wall, CPU inside the single run's search (no histories)
    response = tg.tuned_gust_response

    def timed(*args: object, **kwargs: object) -> object:
        w, c = time.perf_counter(), time.process_time()
        try:
            return response(*args, **kwargs)
        finally:
            search[0] += time.perf_counter() - w
            search[1] += time.process_time() - c

    def loop() -> None:
        for c in sample:
            cc = condition_case(case, c)
            s = setup_planes(cc, cc.flight)
            tuned_gust_values(cc, s.long_d, s.lat_d)

    tg.tuned_gust_response = timed  # type: ignore[assignment]
    try:
        t_one, c_one, _ = best_of(1, loop)
    finally:
        tg.tuned_gust_response = response  # type: ignore[assignment]
    t_one, c_one = t_one / len(sample), c_one / len(sample)
    t_search, c_search = search[0] / len(sample), search[1] / len(sample)
    tracemalloc.start()
    evaluate_envelope(case)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    per, c_per = (t_tuned - t_plain) / n, (c_tuned - c_plain) / n
    computed = int(np.count_nonzero(np.isfinite(result.rows.column("tuned_delta_n"))))
    print(f"\ntuned gust, {n:,} conditions ({computed} with values)")
    print(f"  envelope with the tuned gust: {t_tuned:8.2f} s  (CPU {c_tuned:.2f} s); "
          f"without: {t_plain:.3f} s (CPU {c_plain:.3f} s)")  # fmt: skip
    print(f"  tuned gust per condition, envelope:      {per * 1e3:7.1f} ms "
          f"(CPU {c_per * 1e3:.1f} ms)")  # fmt: skip
    print(f"  single run's search (tuned_gust_response): {t_search * 1e3:5.1f} ms (CPU "
          f"{c_search * 1e3:.1f} ms; {len(sample)} sampled)")  # fmt: skip
    print(f"  single run's whole tuned-gust stage:     {t_one * 1e3:7.1f} ms (CPU "
          f"{c_one * 1e3:.1f} ms; with the report's histories)")  # fmt: skip
    print(f"  ratio (single-run search / envelope): {t_search / per:.2f}x "
          f"(CPU time: {c_search / c_per:.2f}x)")  # fmt: skip
    print(f"  peak memory of the evaluation: {peak / 2**20:.1f} MB (tracemalloc)")
    return n, peak


def main() -> None:
    quick = "--quick" in sys.argv
    print(f"machine: {platform.processor() or platform.machine()}; Python "
          f"{platform.python_version()}; numpy {np.__version__}")  # fmt: skip
    load_case(ROOT / "cases" / "light-twin-dive.yaml")  # imports, regulation tables
    import pyarrow.parquet  # noqa: F401  (its import, half a second, is not the writing)

    peaks = []
    with tempfile.TemporaryDirectory() as tmp:
        for altitudes in () if "--tuned" in sys.argv else (556,) if quick else (556, 5556):
            peaks.append(measure(case_file(Path(tmp), altitudes), repeat=3))
    if len(peaks) == 2:
        (n1, p1), (n2, p2) = peaks
        print(f"\nmemory growth: {(p2 - p1) / (n2 - n1):,.0f} bytes per condition "
              f"(peak {p1 / 2**20:.1f} MB at {n1:,}, {p2 / 2**20:.1f} MB at {n2:,})")  # fmt: skip
    tuned = []
    with tempfile.TemporaryDirectory() as tmp:
        for altitudes in (11,) if quick else (11, 44):
            tuned.append(measure_tuned(Path(tmp), altitudes))
    if len(tuned) == 2:
        (n1, p1), (n2, p2) = tuned
        print(f"\ntuned gust memory growth: {(p2 - p1) / (n2 - n1):,.0f} bytes per condition "
              f"(peak {p1 / 2**20:.1f} MB at {n1:,}, {p2 / 2**20:.1f} MB at {n2:,})")  # fmt: skip


if __name__ == "__main__":
    main()
