"""What a new revision of a case changed, as a review document shows it
(``gustreport review``).

The comparison itself is :func:`gustreport.analysis.compare.diff_cases` (inputs and
results that changed, with its conventions: relative change (new − old)/|old|, two
numbers equal to 1e-12, a unit rewrite not a change). A review adds what a design review
asks of it:

- every design value old beside new (changed or not), design values first;
- **flags** where the conclusion may have changed (docs/review.md):

  - ``method``: the method that governs Δn or Y_VT swapped — continuous turbulence
    (Ā·U_σ), discrete gust (Pratt K_g), tuned discrete gust (25.341(a), when the results
    hold it);
  - ``limit``: the governing Δn (so the limit load factors n = 1 ± Δn) or Y_VT rose
    beyond the previous revision's: the earlier substantiation does not cover it;
  - ``manoeuvre``: a gust load factor n = 1 ± Δn of any method crossed the limit
    manoeuvring load factor of the V-n block (n_1 or n_2, 23.337 / 25.337), either way:
    which of gust and manoeuvre sets the limit load changed;
  - ``sign``: a negative limit load factor crossed 0 g;
  - ``chart-range``: an operating point (a k0, s k0, ζ of either plane) crossed the
    limits of the paper's charts;

- the warnings and notices that appeared or disappeared;
- the curves to overlay (:func:`overlay_curves`), from :mod:`gustreport.analysis.curves`.

Both revisions are analyzed by the running software: a review shows what the change of
the case file does, not what another software version did.
"""

from __future__ import annotations

import dataclasses
import hashlib
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from gustreport.analysis import curves
from gustreport.analysis.compare import Change, Diff, diff_cases, relative_change, same
from gustreport.analysis.notices import CHART_BOX
from gustreport.analysis.results import RESULTS_SCHEMA, Results, leaves
from gustreport.analysis.single import analyze
from gustreport.case import SCHEMA as CASE_SCHEMA
from gustreport.case import Case, load_case
from gustreport.errors import CaseError

NO_CHANGE = "no change in inputs or results"
"""What a review of two revisions that differ only in form (comments, key order, units
rewritten to the same value) says."""


# --------------------------------------------------------------------------------------
# The methods and the design values
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Method:
    """A way of finding the design loads; its values are ``<block>.delta_n``,
    ``<block>.n_limit_pos``, ``<block>.n_limit_neg`` and ``<block>.Y_vt_N`` of the
    results (absent or null where the results do not hold them)."""

    name: str
    label: str
    block: str


METHODS = (
    Method("continuous", "continuous turbulence (Ā·U_σ)", "design"),
    Method("discrete", "Pratt discrete gust (K_g, K_gt)", "discrete"),
    # The tuned gust block (issue 12) is read with the same keys as the other two.
    Method("tuned", "tuned discrete gust (25.341(a))", "tuned_gust"),
)
"""The methods compared for the governing load, in the order of preference on a tie."""

GOVERNED = (("delta_n", "Δn", "g"), ("Y_vt_N", "Y_VT", "N"))
"""(key suffix, symbol, unit) of the loads whose governing method a review follows."""

DESIGN_VALUES: tuple[tuple[str, str, str], ...] = (
    ("design.delta_n", "Δn, continuous (Ā_n U_σ)", "g"),
    ("design.n_limit_pos", "n = 1 + Δn, continuous", "g"),
    ("design.n_limit_neg", "n = 1 − Δn, continuous", "g"),
    ("design.Y_vt_N", "Y_VT, continuous (Ā_yVT U_σ)", "N"),
    ("design.U_sigma_mps", "U_σ, design gust velocity (TAS)", "m/s"),
    ("discrete.delta_n", "Δn, discrete (Pratt K_g)", "g"),
    ("discrete.n_limit_pos", "n = 1 + Δn, discrete", "g"),
    ("discrete.n_limit_neg", "n = 1 − Δn, discrete", "g"),
    ("discrete.Y_vt_N", "Y_VT, discrete (K_gt)", "N"),
    ("tuned_gust.delta_n", "Δn, tuned discrete gust", "g"),
    ("tuned_gust.n_limit_pos", "n = 1 + Δn, tuned discrete gust", "g"),
    ("tuned_gust.n_limit_neg", "n = 1 − Δn, tuned discrete gust", "g"),
    ("tuned_gust.Y_vt_N", "Y_VT, tuned discrete gust", "N"),
    ("mission.delta_n", "Δn, mission analysis (App. G (c))", "g"),
    ("mission.n_limit_pos", "n = 1 + Δn, mission analysis", "g"),
    ("mission.n_limit_neg", "n = 1 − Δn, mission analysis", "g"),
    ("mission.Y_vt_N", "Y_VT, mission analysis", "N"),
    ("longitudinal.A_bar_g_per_mps", "Ā_n", "g/(m/s)"),
    ("longitudinal.N0_per_s", "N0_n", "1/s"),
    ("lateral.A_bar_N_per_mps", "Ā_yVT", "N/(m/s)"),
    ("lateral.N0_per_s", "N0_VT", "1/s"),
)
"""(results key, label, unit) of the design values a review always shows, in order: the
keys of ``diff``'s DESIGN_KEYS, the other limit load factors, and the tuned gust and
mission values where the results of either revision hold them."""

OPTIONAL_BLOCKS = ("tuned_gust.", "mission.")
"""Design values shown only when either revision's results hold them."""

_UNIT_SUFFIXES = (
    ("_g_per_mps", "g/(m/s)"),
    ("_N_per_mps", "N/(m/s)"),
    ("_rad_s", "rad/s"),
    ("_per_s", "1/s"),
    ("_mps", "m/s"),
    ("_kgm3", "kg/m³"),
    ("_pa", "Pa"),
    ("_kg", "kg"),
    ("_N", "N"),
    ("_m", "m"),
    ("delta_n", "g"),
    ("n_limit_pos", "g"),
    ("n_limit_neg", "g"),
)
_DERIVATIVE_UNITS = {
    "Z_w": "1/s",
    "M_w": "1/(m·s)",
    "M_wdot": "1/m",
    "M_q": "1/s",
    "Y_v": "1/s",
    "N_v": "1/(m·s)",
    "N_r": "1/s",
}


def result_unit(key: str) -> str:
    """The unit of a results key where its name says it (the results' naming
    convention); empty where it does not.

    >>> result_unit("flight.speed_mps"), result_unit("lateral.derivatives.N_v")
    ('m/s', '1/(m·s)')
    >>> result_unit("longitudinal.zeta"), result_unit("mission.segments.0.b1_mps")
    ('', 'm/s')
    """
    last = key.rsplit(".", 1)[-1]
    if ".derivatives." in key and last in _DERIVATIVE_UNITS:
        return _DERIVATIVE_UNITS[last]
    return next((unit for suffix, unit in _UNIT_SUFFIXES if last.endswith(suffix)), "")


# --------------------------------------------------------------------------------------
# The review
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class GitOrigin:
    """Where a revision read from git came from."""

    revision: str  # as given (``HEAD~1``, a tag, a commit)
    commit: str  # the full object name of the commit
    date: str  # committer date, ISO 8601
    subject: str  # first line of the commit message
    path: str  # the file's path in the repository (POSIX)


@dataclass(frozen=True)
class Revision:
    """One side of a review: the case file's bytes, the case and its results.

    ``label`` is what the review calls the file: the path as given, or ``REV:path`` for
    a revision read from git (the case's ``source``, and so ``results.case.source``).
    ``origin`` says how it was read: ``file``, ``git`` or ``working tree`` (the
    checked-out file of a ``--since`` review).
    """

    label: str
    origin: str
    data: bytes
    case: Case
    results: Results
    git: GitOrigin | None = None

    @property
    def sha256(self) -> str:
        return self.case.sha256

    @property
    def file_name(self) -> str:
        """The file's name (for the PDF attachment)."""
        return Path(self.git.path if self.git else self.label).name or f"{self.case.id}.yaml"


@dataclass(frozen=True)
class InputRow:
    """An input that changed (or was rewritten to the same value): as written in each
    revision, in SI, and its relative change."""

    key: str
    old: str | None  # as written; None where absent
    new: str | None
    old_si: Any
    new_si: Any
    unit: str  # SI unit of the SI values
    rel_change: float | None
    kind: str  # changed | added | removed | rewritten


@dataclass(frozen=True)
class ValueRow:
    """A result old beside new; ``flags`` are the 1-based numbers of the flags about it."""

    key: str
    label: str
    unit: str
    old: Any
    new: Any
    change: float | None  # new − old, both numbers
    rel_change: float | None
    kind: str  # changed | added | removed | same
    flags: tuple[int, ...] = ()


@dataclass(frozen=True)
class Flag:
    """A change that may change the conclusion (kinds in the module docstring)."""

    kind: Literal["method", "limit", "manoeuvre", "sign", "chart-range"]
    keys: tuple[str, ...]  # the results keys it is about
    short: str  # a few words, for the console summary
    message: str


@dataclass(frozen=True)
class Governing:
    """Which method gives the largest value of one load, in each revision."""

    key: str  # suffix: delta_n or Y_vt_N
    symbol: str
    unit: str
    old_method: Method | None
    old_value: float | None
    new_method: Method | None
    new_value: float | None


@dataclass(frozen=True)
class MessageChange:
    """A warning or notice present in one revision's results only."""

    kind: Literal["warning", "notice"]
    status: Literal["appeared", "disappeared"]
    text: str


@dataclass(frozen=True)
class Review:
    """Everything a review document shows (plain data; the rendering is elsewhere)."""

    old: Revision
    new: Revision
    diff: Diff
    inputs: tuple[InputRow, ...]
    rewritten: tuple[InputRow, ...]
    design: tuple[ValueRow, ...]
    results: tuple[ValueRow, ...]  # other results that changed
    governing: tuple[Governing, ...]
    flags: tuple[Flag, ...]
    messages: tuple[MessageChange, ...]
    kept_messages: tuple[tuple[str, str], ...]  # (kind, text) in both revisions

    @property
    def changed(self) -> bool:
        """An input or a result changed (``diff``'s meaning)."""
        return self.diff.changed

    def summary(self) -> str:
        """The one-line summary the command prints."""
        head = f"{self.new.case.id}: "
        if not self.changed:
            return head + NO_CHANGE
        changed = sum(row.kind != "same" for row in self.design)
        parts = [
            _count(len(self.inputs), "input") + " changed",
            f"{changed} of {len(self.design)} design values changed",
        ]
        for g in self.governing:
            if g.old_value is None or g.new_value is None or same(g.old_value, g.new_value):
                continue
            rel = relative_change(g.old_value, g.new_value)
            change = "" if rel is None else f" ({100 * rel:+.3g}%)"
            parts.append(
                f"governing {g.symbol} {_num(g.old_value)} → {_num(g.new_value)} {g.unit}{change}"
            )
        flags = "no flags"
        if self.flags:
            flags = _count(len(self.flags), "flag") + ": " + "; ".join(f.short for f in self.flags)
        return head + ", ".join(parts) + "; " + flags


def _num(x: float) -> str:
    """Four significant digits; whole numbers from 10 000 up (loads in newtons).

    >>> _num(2.8847217), _num(38754.6), _num(-1.0913)
    ('2.885', '38755', '-1.091')
    """
    return f"{x:.0f}" if abs(x) >= 1e4 else f"{x:.4g}"


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}" + ("" if n == 1 else "s")


def review_cases(
    old_path: str | Path,
    new_path: str | Path,
    *,
    old_label: str | None = None,
    old_origin: str = "file",
    old_git: GitOrigin | None = None,
    new_origin: str = "file",
) -> Review:
    """Review the change from one case file to another.

    Parameters
    ----------
    old_path, new_path : str or Path
        The two case files to read (for a git revision, a temporary copy of it).
    old_label : str, optional
        What to call the old file (``REV:path`` for a git revision); default the path.
    old_origin, new_origin : str
        ``file``, ``git`` or ``working tree``.
    old_git : GitOrigin, optional
        Where the old revision came from, when from git.

    Raises
    ------
    CaseError
        A file unreadable or invalid (named by its label), a results file given, or a
        file changed while it was being reviewed.
    """
    old_label = old_label or str(old_path)
    old = read_revision(old_path, old_label, old_origin, old_git)
    new = read_revision(new_path, str(new_path), new_origin)
    try:
        diff = diff_cases(old_path, new_path)
    except CaseError as exc:
        raise _relabel(exc, old_path, old_label) from None
    for revision, path in ((old, old_path), (new, new_path)):
        _check_unchanged(revision, Path(path))
    return build_review(old, new, diff)


def read_revision(
    path: str | Path, label: str, origin: str = "file", git: GitOrigin | None = None
) -> Revision:
    """Read, validate and analyze one revision; the case's ``source`` becomes ``label``."""
    try:
        case = load_case(path)
    except CaseError as exc:
        if exc.key == "schema" and exc.value == RESULTS_SCHEMA:
            raise CaseError(
                "a results file: a review compares two case files (`gustreport diff` "
                "compares results files)",
                file=label,
                expected=f"a case file ('schema: {CASE_SCHEMA}')",
            ) from None
        raise _relabel(exc, path, label) from None
    case = dataclasses.replace(case, source=label)
    data = _read_bytes(Path(path), label)
    if hashlib.sha256(data).hexdigest() != case.sha256:
        raise _changed_while_reviewed(label)
    try:
        results = analyze(case)
    except CaseError as exc:
        raise (exc if exc.file else exc.with_file(label)) from None
    return Revision(label, origin, data, case, results, git)


def _read_bytes(path: Path, label: str) -> bytes:
    try:
        return path.read_bytes()
    except OSError as exc:
        raise CaseError(f"cannot read the case file: {exc.strerror}", file=label) from None


def _check_unchanged(revision: Revision, path: Path) -> None:
    """The file still holds the bytes the review read (``diff_cases`` read it again)."""
    if hashlib.sha256(_read_bytes(path, revision.label)).hexdigest() != revision.sha256:
        raise _changed_while_reviewed(revision.label)


def _changed_while_reviewed(label: str) -> CaseError:
    return CaseError(
        "the case file changed while it was being reviewed (its sha256 differs from the "
        "one read); review it again",
        file=label,
    )


def _relabel(exc: CaseError, path: str | Path, label: str) -> CaseError:
    """An error about the temporary copy of a git revision names the revision instead."""
    if exc.file == str(path) and label != str(path):
        return exc.with_file(label)
    return exc


def build_review(old: Revision, new: Revision, diff: Diff) -> Review:
    """The review of two analyzed revisions and their diff."""
    old_values, new_values = result_values(old.results), result_values(new.results)
    flags = review_flags(old_values, new_values)
    design_keys = {key for key, _, _ in DESIGN_VALUES}
    hidden = design_keys | {"warnings", "notices"}
    others = [c for c in diff.results if c.key not in hidden and not c.key.startswith("case.")]
    messages, kept = message_changes(old.results, new.results)
    return Review(
        old=old,
        new=new,
        diff=diff,
        inputs=tuple(_input_row(c, old.case, new.case) for c in diff.inputs),
        rewritten=tuple(_input_row(c, old.case, new.case, "rewritten") for c in diff.rewritten),
        design=_flagged(design_rows(old_values, new_values), flags),
        results=_flagged(tuple(_change_row(c) for c in others), flags),
        governing=tuple(governing(old_values, new_values, key) for key, _, _ in GOVERNED),
        flags=flags,
        messages=messages,
        kept_messages=kept,
    )


def result_values(results: Results) -> dict[str, Any]:
    """Every leaf of a results file, dotted key -> value (as ``diff`` compares them)."""
    return dict(leaves(results.to_dict()))


# --------------------------------------------------------------------------------------
# Rows
# --------------------------------------------------------------------------------------


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _input_row(change: Change, old: Case, new: Case, kind: str | None = None) -> InputRow:
    old_inputs = {v.key: v for v in old.inputs}
    new_inputs = {v.key: v for v in new.inputs}
    a, b = old_inputs.get(change.key), new_inputs.get(change.key)
    unit = (b or a).si_unit if (a or b) else ""
    return InputRow(
        key=change.key,
        old=None if change.kind == "added" else str(change.old),
        new=None if change.kind == "removed" else str(change.new),
        old_si=a.si if a else None,
        new_si=b.si if b else None,
        unit=unit,
        rel_change=change.rel_change,
        kind=kind or change.kind,
    )


def _value_row(key: str, label: str, unit: str, old: Any, new: Any, kind: str) -> ValueRow:
    numbers = _is_number(old) and _is_number(new)
    return ValueRow(
        key=key,
        label=label,
        unit=unit,
        old=old,
        new=new,
        change=float(new - old) if numbers and kind == "changed" else (0.0 if numbers else None),
        # equal to 1e-12 is no change: a rounding residue is not shown as one
        rel_change=(relative_change(old, new) if kind == "changed" else 0.0) if numbers else None,
        kind=kind,
    )


def design_rows(old: Mapping[str, Any], new: Mapping[str, Any]) -> tuple[ValueRow, ...]:
    """Every design value of :data:`DESIGN_VALUES` old beside new (the optional blocks
    only where either revision holds them)."""
    rows = []
    for key, label, unit in DESIGN_VALUES:
        if key.startswith(OPTIONAL_BLOCKS) and key not in old and key not in new:
            continue
        a, b = old.get(key), new.get(key)
        if key not in old:
            kind = "added"
        elif key not in new:
            kind = "removed"
        else:
            kind = "same" if same(a, b) else "changed"
        rows.append(_value_row(key, label, unit, a, b, kind))
    return tuple(rows)


def _change_row(change: Change) -> ValueRow:
    return _value_row(
        change.key, change.key, result_unit(change.key), change.old, change.new, change.kind
    )


def _flagged(rows: tuple[ValueRow, ...], flags: tuple[Flag, ...]) -> tuple[ValueRow, ...]:
    return tuple(
        dataclasses.replace(
            row, flags=tuple(i for i, f in enumerate(flags, start=1) if row.key in f.keys)
        )
        for row in rows
    )


# --------------------------------------------------------------------------------------
# Governing method and flags
# --------------------------------------------------------------------------------------


def governing_method(values: Mapping[str, Any], key: str) -> tuple[Method | None, float | None]:
    """The method giving the largest ``<block>.<key>`` and that value (None, None when no
    method holds one). A tie to 1e-12 keeps the earlier method of :data:`METHODS`.

    >>> m, v = governing_method({"design.delta_n": 2.09, "discrete.delta_n": 2.88}, "delta_n")
    >>> m.name, v
    ('discrete', 2.88)
    """
    best: tuple[Method | None, float | None] = (None, None)
    for method in METHODS:
        value = values.get(f"{method.block}.{key}")
        if not _is_number(value):
            continue
        if best[1] is None or (value > best[1] and not same(best[1], value)):
            best = (method, float(value))
    return best


def governing(old: Mapping[str, Any], new: Mapping[str, Any], key: str) -> Governing:
    symbol, unit = next((s, u) for k, s, u in GOVERNED if k == key)
    old_method, old_value = governing_method(old, key)
    new_method, new_value = governing_method(new, key)
    return Governing(key, symbol, unit, old_method, old_value, new_method, new_value)


def _show(x: Any, unit: str = "") -> str:
    text = _num(x) if _is_number(x) else str(x)
    return f"{text} {unit}" if unit and _is_number(x) else text


def review_flags(old: Mapping[str, Any], new: Mapping[str, Any]) -> tuple[Flag, ...]:
    """The flags of a change between two results (dotted key -> value mappings)."""
    flags: list[Flag] = []
    for key, _, _ in GOVERNED:
        flags += _governing_flags(governing(old, new, key), old, new)
    flags += _manoeuvre_flags(old, new)
    flags += _sign_flags(old, new)
    flags += _chart_range_flags(old, new)
    return tuple(flags)


def _governing_flags(g: Governing, old: Mapping[str, Any], new: Mapping[str, Any]) -> list[Flag]:
    if g.old_method is None or g.new_method is None:
        return []
    assert g.old_value is not None and g.new_value is not None
    flags = []
    keys = (f"{g.old_method.block}.{g.key}", f"{g.new_method.block}.{g.key}")
    if g.old_method != g.new_method:
        flags.append(
            Flag(
                "method",
                tuple(dict.fromkeys(keys)),
                f"{g.symbol} now governed by the {g.new_method.label}",
                f"The method that governs {g.symbol} changed from the {g.old_method.label}, "
                f"{_show(g.old_value, g.unit)}, in the old revision to the "
                f"{g.new_method.label}, {_show(g.new_value, g.unit)}, in the new one.",
            )
        )
    if g.new_value > g.old_value and not same(g.old_value, g.new_value):
        rel = relative_change(g.old_value, g.new_value)
        detail = f"{_show(g.old_value, g.unit)} → {_show(g.new_value, g.unit)}"
        if rel is not None:
            detail += f", {100 * rel:+.3g}%"
        if g.key == "delta_n":
            detail += "; limit load factors " + " → ".join(
                _limit_factors(values, method)
                for values, method in ((old, g.old_method), (new, g.new_method))
            )
        flags.append(
            Flag(
                "limit",
                tuple(dict.fromkeys(keys)),
                f"governing {g.symbol} above the old revision's",
                f"The governing {g.symbol} rose beyond the old revision's ({detail}): a "
                f"substantiation of the old limit loads does not cover the new ones.",
            )
        )
    return flags


def _limit_factors(values: Mapping[str, Any], method: Method) -> str:
    pos = values.get(f"{method.block}.n_limit_pos")
    neg = values.get(f"{method.block}.n_limit_neg")
    if not (_is_number(pos) and _is_number(neg)):
        return "n not given"
    return f"{pos:+.4g}/{neg:+.4g} g"


MANOEUVRE_LIMITS = (
    ("n_limit_pos", "positive", "n_1", 1.0),
    ("n_limit_neg", "negative", "n_2", -1.0),
)
"""(gust load factor suffix, flight_envelope.load_factors key, symbol, sign): a gust load
factor beyond the manoeuvring limit is one with sign·(n_gust − n_limit) > 0."""


def _manoeuvre_flags(old: Mapping[str, Any], new: Mapping[str, Any]) -> list[Flag]:
    """Gust load factors that crossed the limit manoeuvring load factor of their own
    revision (both revisions must give the V-n block)."""
    flags = []
    for method in METHODS:
        for suffix, limit, symbol, sign in MANOEUVRE_LIMITS:
            key, limit_key = f"{method.block}.{suffix}", f"flight_envelope.load_factors.{limit}"
            values = [(r.get(key), r.get(limit_key)) for r in (old, new)]
            if not all(_is_number(n) and _is_number(lim) for n, lim in values):
                continue
            beyond = [sign * (n - lim) > 0 and not same(n, lim) for n, lim in values]
            if beyond[0] == beyond[1]:
                continue
            (a, lim_a), (b, lim_b) = values
            now = "now exceeds" if beyond[1] else "no longer exceeds"
            sets = "the gust" if beyond[1] else "the manoeuvre"
            flags.append(
                Flag(
                    "manoeuvre",
                    (key, limit_key),
                    f"{method.name} gust n {now} {symbol}",
                    f"n of the {method.label}, {a:+.4g} → {b:+.4g} g, {now} the {limit} "
                    f"limit manoeuvring load factor {symbol} ({lim_a:+.4g} → {lim_b:+.4g} g, "
                    f"{limit_key}; 23.337 / 25.337): {sets} sets the {limit} limit load.",
                )
            )
    return flags


def _sign_flags(old: Mapping[str, Any], new: Mapping[str, Any]) -> list[Flag]:
    flags = []
    labels = {key: label for key, label, _ in DESIGN_VALUES}
    for key in labels:
        if not key.endswith(".n_limit_neg"):
            continue
        a, b = old.get(key), new.get(key)
        if not (_is_number(a) and _is_number(b)) or (a < 0) == (b < 0):
            continue
        now = "now reaches" if b < 0 else "no longer reaches"
        flags.append(
            Flag(
                "sign",
                (key,),
                f"{labels[key]} crosses 0 g",
                f"{labels[key]} crosses 0 g ({a:+.4g} → {b:+.4g} g): the negative gust "
                f"{now} a negative load factor.",
            )
        )
    return flags


def _chart_range_flags(old: Mapping[str, Any], new: Mapping[str, Any]) -> list[Flag]:
    flags = []
    for plane in ("longitudinal", "lateral"):
        for name, (lo, hi) in CHART_BOX.items():
            key = f"{plane}.{name}"
            a, b = old.get(key), new.get(key)
            if not (_is_number(a) and _is_number(b)):
                continue
            was, now = lo <= a <= hi, lo <= b <= hi
            if was == now:
                continue
            where = "inside" if now else "outside"
            flags.append(
                Flag(
                    "chart-range",
                    (key,),
                    f"{key} {where} the paper's charts",
                    f"{plane} {name} moved {where} the paper's charts ({lo:g} to {hi:g}): "
                    f"{a:.4g} → {b:.4g}. The integrals are exact either way; the paper's "
                    f"chart readings {'now apply' if now else 'no longer apply'}.",
                )
            )
    return flags


def message_changes(
    old: Results, new: Results
) -> tuple[tuple[MessageChange, ...], tuple[tuple[str, str], ...]]:
    """Warnings and notices present in one revision only, and those kept in both."""
    changes: list[MessageChange] = []
    kept: list[tuple[str, str]] = []
    kinds: tuple[tuple[Literal["warning", "notice"], tuple[str, ...], tuple[str, ...]], ...] = (
        ("warning", old.warnings, new.warnings),
        ("notice", old.notices, new.notices),
    )
    for kind, a, b in kinds:
        changes += [MessageChange(kind, "disappeared", t) for t in a if t not in b]
        changes += [MessageChange(kind, "appeared", t) for t in b if t not in a]
        kept += [(kind, t) for t in b if t in a]
    return tuple(changes), tuple(kept)


# --------------------------------------------------------------------------------------
# Curves to overlay
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class DesignBar:
    """One method's value of one load in each revision (None: not computed)."""

    key: str  # delta_n or Y_vt_N
    method: Method
    old: float | None
    new: float | None


@dataclass(frozen=True)
class OverlayCurves:
    """The curves of both revisions, drawn over each other: the response PSDs of both
    planes, N0 against β_max, and the design values of each method."""

    spectra: tuple[curves.SpectraCurves, curves.SpectraCurves]  # old, new
    n0: tuple[curves.N0Curves, curves.N0Curves]
    n0_at_beta_max: tuple[dict[str, float], dict[str, float]]  # plane -> N0 [1/s]
    design: tuple[DesignBar, ...]


def _n0(results: Results) -> dict[str, float]:
    return {plane: getattr(results, plane).N0_per_s for plane in curves.PLANES}


def overlay_curves(review: Review) -> OverlayCurves:
    """Everything the review's charts draw, for the old and the new revision."""
    old, new = review.old.results, review.new.results
    old_values, new_values = result_values(old), result_values(new)
    bars = []
    for key, _, _ in GOVERNED:
        for method in METHODS:
            name = f"{method.block}.{key}"
            a, b = old_values.get(name), new_values.get(name)
            if name in old_values or name in new_values:
                bars.append(
                    DesignBar(
                        key,
                        method,
                        float(a) if _is_number(a) else None,
                        float(b) if _is_number(b) else None,
                    )
                )
    return OverlayCurves(
        spectra=(curves.spectra_curves(old), curves.spectra_curves(new)),
        n0=(curves.n0_curves(old), curves.n0_curves(new)),
        n0_at_beta_max=(_n0(old), _n0(new)),
        design=tuple(bars),
    )
