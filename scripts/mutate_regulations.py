"""Mutation testing of the regulation data (gustreport/regulations/*.yaml): every number
of every table is changed in turn (an integer by +1, any other number by +1 %, a zero to
0.1) and the tests that read the tables are run against it; a mutant survives when they
all pass. Run by ``make mutation`` beside mutmut (which mutates the code of the core);
see docs/testing.md.

    .venv/bin/python scripts/mutate_regulations.py [WORD ...]   # files whose name has WORD

The tables are swapped in memory (the package's YAML reader ``regulations._read`` and the
loaders' caches), and the tests run in this process, one pytest session per mutant:
nothing on disk changes. Exit status 0 when every mutant is killed, 1 otherwise.
"""

from __future__ import annotations

import copy
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from gustreport import regulations  # noqa: E402

TESTS = [
    "tests/regulations",
    "tests/core/test_discrete.py",
    "tests/core/test_design.py",
    "tests/core/test_tuned_gust_basis.py",
    "tests/core/test_vn.py",
    "tests/analysis/test_table2_case.py",
    "tests/analysis/test_category_rules.py",
    "tests/analysis/test_flight_envelope_case.py",
]
LOADERS = ("load_discrete_basis", "load_continuous_basis", "load_tuned_gust_basis",
           "load_category_rules")  # fmt: skip


def numbers(node: Any, path: tuple = ()) -> Iterator[tuple[tuple, float]]:
    if isinstance(node, dict):
        for key, value in node.items():
            yield from numbers(value, (*path, key))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from numbers(value, (*path, i))
    elif isinstance(node, int | float) and not isinstance(node, bool):
        yield path, node


def mutated(value: float) -> float:
    if isinstance(value, int):
        return value + 1
    return 0.1 if value == 0 else value * 1.01


def with_value(data: dict, path: tuple, value: float) -> dict:
    out = copy.deepcopy(data)
    node = out
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    return out


class SwapTable:
    """A pytest plugin: the table ``name`` reads as ``data`` for one session."""

    def __init__(self, name: str, data: dict) -> None:
        self.name, self.data, self.real = name, data, regulations._read

    def clear(self) -> None:
        for loader in LOADERS:
            getattr(regulations, loader).cache_clear()

    def pytest_sessionstart(self, session: Any) -> None:
        real = self.real
        regulations._read = lambda n: self.data if n == self.name else real(n)
        self.clear()

    def pytest_sessionfinish(self, session: Any, exitstatus: int) -> None:
        regulations._read = self.real
        self.clear()


def run(plugin: object | None) -> int:
    args = ["-q", "-x", "-p", "no:cacheprovider", "--no-header", "-o", "addopts=", *TESTS]
    return int(pytest.main(args, plugins=[plugin] if plugin else []))


def main(argv: list[str]) -> int:
    names = sorted(p.stem for p in (ROOT / "gustreport" / "regulations").glob("*.yaml"))
    names = [n for n in names if not argv or any(a in n for a in argv)]
    if run(None) != 0:
        print("the tests fail without a mutant: nothing to measure")
        return 1
    survivors, total, start = [], 0, time.monotonic()
    for name in names:
        data = regulations._read(name)
        for path, value in numbers(data):
            total += 1
            new = mutated(value)
            status = run(SwapTable(name, with_value(data, path, new)))
            where = f"{name}.yaml: {'.'.join(map(str, path))} {value!r} -> {new!r}"
            if status == 0:
                survivors.append(where)
            elif status != 1:
                print(f"error ({status}) with {where}")
                survivors.append(where)
    print(f"\n{total - len(survivors)} of {total} regulation-data mutants killed "
          f"({time.monotonic() - start:.0f} s)")  # fmt: skip
    for where in survivors:
        print(f"survived: {where}")
    return 1 if survivors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
