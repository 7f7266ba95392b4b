"""The mutants of issue 17 (small bugs that once survived the whole suite), each applied
alone to a copy of the checkout, with the tests that must now kill it.

    .venv/bin/python scripts/known_mutants.py            # every mutant
    .venv/bin/python scripts/known_mutants.py beta_max   # those whose name contains it
    .venv/bin/python scripts/known_mutants.py --list

The named tests are run first, all together, on the unmutated copy (they must pass: a
test that fails anyway kills nothing), then each mutant's tests on the mutant (they must
fail). The checkout itself is never modified. Exit status 0 when every mutant is
killed, 1 otherwise.
"""

from __future__ import annotations

import dataclasses
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


@dataclasses.dataclass(frozen=True)
class Mutant:
    name: str
    what: str  # the bug, as the table says it
    path: str
    old: str  # must occur exactly once in the file
    new: str
    tests: tuple[str, ...]  # node ids; every one must pass unmutated, and one must fail


SCHEMA_BETA_MAX = "    beta_max: Positive | None = Field(\n        DEFAULT_BETA_MAX,"
SWAP_TWO_RENAMES = "            os.rename(folder, previous)\n            os.rename(staging, folder)"
SWAP_EXCHANGE = "        elif _exchange(staging, folder):"
INDEX_HEAD = '<!DOCTYPE html>\n<html lang="en"><head>'

T_DEFAULTS = "tests/case/test_defaults_through_the_reader.py"
T_MISSION = "tests/analysis/test_mission_against_single_runs.py"
T_ESCAPE = "tests/render/test_escaping_every_channel.py"
T_SWAP = "tests/output/test_folder_swap_faults.py"
T_ENV = "tests/analysis/test_envelope_from_the_case_file.py"
T_REG = "tests/regulations/test_values_from_the_text.py"
T_CHART = "tests/analysis/test_outside_chart_notices.py"
T_DIFF = "tests/commands/test_diff_internal_error.py"

MUTANTS = (
    Mutant(
        "beta_max-default",
        "default turbulence.beta_max in the case reader 10 -> 12",
        "gustreport/case/schema.py",
        SCHEMA_BETA_MAX,
        SCHEMA_BETA_MAX.replace("DEFAULT_BETA_MAX,", "12.0,"),
        (f"{T_DEFAULTS}::test_beta_max_defaults_to_10_through_the_case_reader",),
    ),
    Mutant(
        "mission-altitude-density",
        "mission segment altitude converted twice (density)",
        "gustreport/case/build.py",
        'rho = isa_density(s.altitude, key=f"mission.segments.{i}.altitude")',
        'rho = isa_density(s.altitude / FT, key=f"mission.segments.{i}.altitude")',
        (f"{T_MISSION}::test_each_segment_equals_its_own_single_case_run",),
    ),
    Mutant(
        "mission-altitude-results",
        "mission segment altitude converted twice (as reported)",
        "gustreport/analysis/single.py",
        "s.name, s.time_fraction, s.altitude_m, s.speed_mps, s.density_kgm3,\n            s.P1",
        "s.name, s.time_fraction, s.altitude_m / 0.3048, s.speed_mps, s.density_kgm3,\n"
        "            s.P1",
        (f"{T_MISSION}::test_each_segment_equals_its_own_single_case_run",),
    ),
    Mutant(
        "segment-name-safe",
        "`| safe` on a mission segment name in the template",
        "templates/report_mission.html.j2",
        "<tr><td>{{ sg.name }}</td>",
        "<tr><td>{{ sg.name | safe }}</td>",
        (f"{T_ESCAPE}::test_report_html_escapes_title_notes_segments_and_loadings",),
    ),
    Mutant(
        "loading-name-safe",
        "`| safe` on an envelope loading name in the envelope report",
        "templates/envelope_chapter.html.j2",
        "<td>{{ item.loading }}</td>",
        "<td>{{ item.loading | safe }}</td>",
        (f"{T_ESCAPE}::test_envelope_report_escapes_loading_names",),
    ),
    Mutant(
        "swap-two-renames-rmtree",
        "the old folder removed before the new one is renamed in",
        "gustreport/output/folder.py",
        SWAP_TWO_RENAMES,
        "            shutil.rmtree(folder)\n            os.rename(staging, folder)",
        (
            f"{T_SWAP}::test_every_instant_of_the_swap_holds_one_whole_revision",
            f"{T_SWAP}::test_a_failure_inside_the_swap_leaves_the_previous_folder_whole",
        ),
    ),
    Mutant(
        "swap-copytree",
        "the new folder copied over the old one instead of exchanged",
        "gustreport/output/folder.py",
        SWAP_EXCHANGE,
        "        elif shutil.copytree(staging, folder, dirs_exist_ok=True):",
        (f"{T_SWAP}::test_every_instant_of_the_swap_holds_one_whole_revision",),
    ),
    Mutant(
        "swap-file-by-file",
        "the new files moved in one by one (os.replace per file)",
        "gustreport/output/folder.py",
        SWAP_EXCHANGE,
        "        elif all(os.replace(p, folder / p.name) or True for p in staging.iterdir()):",
        (f"{T_SWAP}::test_every_instant_of_the_swap_holds_one_whole_revision",),
    ),
    Mutant(
        "writer-copyfile",
        "results writer shutil.copyfile instead of os.replace (batch index.html, summary.csv)",
        "gustreport/output/folder.py",
        "        os.replace(tmp, path)\n    except OSError as exc:",
        "        shutil.copyfile(tmp, path)\n    except OSError as exc:",
        (f"{T_SWAP}::test_a_single_file_is_renamed_in_so_a_reader_keeps_the_old_file_whole",),
    ),
    Mutant(
        "envelope-eas-tas",
        "envelope EAS -> TAS factor inverted",
        "gustreport/analysis/envelope.py",
        "root = np.sqrt(RHO0 / rho)",
        "root = np.sqrt(rho / RHO0)",
        (
            f"{T_ENV}::test_light_twin_conditions_equal_single_runs_from_the_case_file",
            "tests/analysis/test_envelope.py::test_every_condition_equals_its_single_run",
        ),
    ),
    Mutant(
        "altitude-range-off-by-one",
        "altitude_range off by one (378 -> 360 conditions)",
        "gustreport/case/build.py",
        "count = math.floor((r.to - r.from_) / r.step * (1 + 1e-12)) + 1",
        "count = math.floor((r.to - r.from_) / r.step * (1 + 1e-12))",
        (f"{T_ENV}::test_the_light_twin_altitude_range_expands_to_378_conditions",),
    ),
    Mutant(
        "outside-chart-notice",
        "outside-chart notice never emitted",
        "gustreport/analysis/single.py",
        "notices += outside_charts(name, plane) + damping_notices(name, plane)",
        "notices += damping_notices(name, plane)",
        (f"{T_CHART}::test_utility_case_zeta_outside_the_charts_is_a_notice",),
    ),
    Mutant(
        "integrals-seg3-12-nodes",
        "integrals: 12 nodes instead of 20 on segment 3",
        "gustreport/core/integrals.py",
        "(5.6, 20),  # 3:",
        "(5.6, 12),  # 3:",
        ("tests/core/test_integrals.py::test_stored_references",),
    ),
    Mutant(
        "integrals-seg5-12-nodes",
        "integrals: 12 nodes instead of 20 on segment 5",
        "gustreport/core/integrals.py",
        "(6.3, 20),  # 5:",
        "(6.3, 12),  # 5:",
        ("tests/core/test_integrals.py::test_stored_references",),
    ),
    Mutant(
        "far25-1965-VB-65",
        "far25-1965 U_de at V_B 66 -> 65 fps",
        "gustreport/regulations/far25-1965.yaml",
        "  VB:\n    sea_level_to_20000ft:\n      U_de_fps: 66",
        "  VB:\n    sea_level_to_20000ft:\n      U_de_fps: 65",
        (f"{T_REG}::test_far25_1965_table_from_the_text",),
    ),
    Mutant(
        "far25-1965-VD-24",
        "far25-1965 U_de at V_D 25 -> 24 fps",
        "gustreport/regulations/far25-1965.yaml",
        "  VD:\n    sea_level_to_20000ft:\n      U_de_fps: 25",
        "  VD:\n    sea_level_to_20000ft:\n      U_de_fps: 24",
        (f"{T_REG}::test_far25_1965_table_from_the_text",),
    ),
    Mutant(
        "diff-exit-1",
        "`diff` exit 1 instead of 3 on an internal error",
        "gustreport/commands/diff.py",
        '@command(lambda args: f"comparing {args.old} and {args.new}", EXIT_DIFF_INTERNAL)',
        '@command(lambda args: f"comparing {args.old} and {args.new}", EXIT_CHANGED)',
        (f"{T_DIFF}::test_an_internal_error_of_diff_is_status_3",),
    ),
    Mutant(
        "index-autoescape-off",
        "batch index.html with autoescape off",
        "templates/index.html.j2",
        INDEX_HEAD,
        "{% autoescape false %}" + INDEX_HEAD,
        (f"{T_ESCAPE}::test_batch_index_and_summary_csv_escape_case_text",),
    ),
)


def copy_checkout(target: Path) -> None:
    """The files git knows (tracked and untracked, not ignored), with the templates also
    reachable as gustreport/templates (what the editable install maps)."""
    listed = subprocess.run(
        ["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=ROOT, check=True,
        capture_output=True,
    ).stdout.decode().split("\0")  # fmt: skip
    for name in filter(None, listed):
        source = ROOT / name
        if source.is_file():
            (target / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, target / name)
    (target / "gustreport" / "templates").symlink_to(Path("..") / "templates")


def run_tests(copy: Path, tests: tuple[str, ...]) -> tuple[int, str]:
    env = {**os.environ, "PYTHONPATH": str(copy), "PYTHONDONTWRITEBYTECODE": "1"}
    done = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-x", "-p", "no:cacheprovider", *tests],
        cwd=copy, env=env, capture_output=True, text=True,
    )  # fmt: skip
    lines = [line for line in done.stdout.splitlines() if line.strip()]
    return done.returncode, lines[-1] if lines else done.stderr.strip()[-200:]


def check_imports_from(copy: Path) -> None:
    code = "import gustreport, gustreport.templates as t; print(gustreport.__file__, t.__file__)"
    env = {**os.environ, "PYTHONPATH": str(copy)}
    where = subprocess.run([sys.executable, "-c", code], cwd=copy, env=env, check=True,
                           capture_output=True, text=True).stdout  # fmt: skip
    assert where.count(str(copy)) == 2, f"not imported from the copy: {where}"


def main(argv: list[str]) -> int:
    if "--list" in argv:
        for m in MUTANTS:
            print(f"{m.name:28} {m.what}\n{'':28} killed by {', '.join(m.tests)}")
        return 0
    chosen = [m for m in MUTANTS if not argv or any(a in m.name for a in argv)]
    survivors = []
    with tempfile.TemporaryDirectory(prefix="gustreport-mutants-") as tmp:
        copy = Path(tmp)
        copy_checkout(copy)
        check_imports_from(copy)
        # the named tests, all at once on the unmutated copy: they must pass
        every = tuple(dict.fromkeys(t for m in chosen for t in m.tests))
        status, summary = run_tests(copy, every)
        if status != 0:
            print(f"the tests fail without a mutant: {summary}")
            return 1
        print(f"unmutated: {summary}")
        for m in chosen:
            target = copy / m.path
            original = target.read_text(encoding="utf-8")
            assert original.count(m.old) == 1, f"{m.name}: {m.old!r} not found once in {m.path}"
            start = time.monotonic()
            target.write_text(original.replace(m.old, m.new), encoding="utf-8")
            try:
                status, summary = run_tests(copy, m.tests)
            finally:
                target.write_text(original, encoding="utf-8")
            killed = status == 1  # tests ran and failed (not a collection or usage error)
            print(f"{m.name}: {'killed' if killed else 'SURVIVED'} ({summary}; "
                  f"{time.monotonic() - start:.0f} s)")  # fmt: skip
            if not killed:
                survivors.append(m.name)
    print(f"{len(chosen) - len(survivors)} of {len(chosen)} mutants killed")
    return 1 if survivors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
