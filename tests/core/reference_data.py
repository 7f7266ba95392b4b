"""The stored 30-digit references of the response integrals (tests/data), for the tests
and for benchmarks/integrals.py. Written by scripts/make_integral_references.py."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

DATA = Path(__file__).parent.parent / "data"
INTEGRAL_REFERENCES = DATA / "integral_references.csv"
DRYDEN_REFERENCES = DATA / "dryden_references.csv"


def load_references(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Points (n, 4): ak0, sk0, zeta, beta_max (inf = untruncated); references (n, 4)
    R0, R2, R4, R6 of one stored reference file."""
    with path.open() as fh:
        rows = list(csv.DictReader(fh))
    pts = np.array(
        [
            [
                float(r["ak0"]),
                float(r["sk0"]),
                float(r["zeta"]),
                float(r["beta_max"]) if r["beta_max"] else math.inf,
            ]
            for r in rows
        ]
    )
    ref = np.array([[float(r[k]) for k in ("R0", "R2", "R4", "R6")] for r in rows])
    return pts, ref


def load_integral_references() -> tuple[np.ndarray, np.ndarray]:
    """The von Kármán references (:func:`load_references`)."""
    return load_references(INTEGRAL_REFERENCES)


def load_dryden_references() -> tuple[np.ndarray, np.ndarray]:
    """The Dryden references (:func:`load_references`)."""
    return load_references(DRYDEN_REFERENCES)
