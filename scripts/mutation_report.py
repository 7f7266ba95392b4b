"""Summary of the last ``mutmut run`` (``make mutation``): mutants per core file, killed,
survived, timed out and not covered by any selected test; the kill rate; the surviving
mutants sorted into the classes docs/testing.md argues equivalent, and the others.

    .venv/bin/python scripts/mutation_report.py [--survivors] [--diffs]

``--survivors`` lists the survivors that are in no equivalent class, by function, with
the lines mutmut changed (``.venv/bin/mutmut show NAME`` prints one's whole diff);
``--diffs`` lists every survivor with its lines, the equivalent ones too.

Reads mutmut's own records (``mutants/**/*.meta``, JSON) and the mutated sources in
``mutants/``; exit status 0.
"""

from __future__ import annotations

import io
import json
import re
import sys
import tokenize
from collections import Counter, defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
KILLED = {1, 3, 37}  # a failing test, a pytest error, mutmut's type check
TIMEOUT = {36, -24, 24, 152, 255}  # a mutant that makes the tests hang is caught too
SURVIVED = {0}
NO_TESTS = {5, 33}

# The classes of docs/testing.md, "Equivalent mutants": each a test on the removed (-) and
# added (+) lines of one mutant.
EQUIVALENT = {
    "errstate": "np.errstate arguments: only which floating-point warnings numpy prints",
    "dtype": "np.asarray without dtype=float: every caller passes floats already",
    "scalar path": "the scalar fast path switched off: the array path gives the same value",
}


# Survivors argued equivalent one by one (docs/testing.md, "Surviving mutants"): mutant
# name -> (a piece of the line mutmut added, the argument). The piece guards against a
# renumbering: when the function changes, mutmut numbers its mutants anew, a name then
# names another mutant, and it is no longer counted here until argued again.
ARGUED: dict[str, tuple[str, str]] = {
    "gustreport.core.design.x__interpolate_array__mutmut_16": (
        "j = np.searchsorted(alt, h, )",
        "numpy default",
    ),
    "gustreport.core.design.x__interpolate_array__mutmut_21": (
        "lo = np.clip(j - 1, None, len(alt) - 1)",
        "discarded value",
    ),
    "gustreport.core.design.x__interpolate_array__mutmut_22": (
        "lo = np.clip(j - 1, 0, None)",
        "discarded value",
    ),
    "gustreport.core.design.x__interpolate_array__mutmut_29": (
        "lo = np.clip(j - 1, 0, len(alt) + 1)",
        "discarded value",
    ),
    "gustreport.core.design.x__interpolate_array__mutmut_30": (
        "lo = np.clip(j - 1, 0, len(alt) - 2)",
        "discarded value",
    ),
    "gustreport.core.design.x__interpolate_array__mutmut_33": (
        "hi = np.clip(j, None, len(alt) - 1)",
        "discarded value",
    ),
    "gustreport.core.design.x__interpolate_array__mutmut_38": (
        "hi = np.clip(j, 1, len(alt) - 1)",
        "discarded value",
    ),
    "gustreport.core.design.x_flight_profile_factor__mutmut_73": (
        "return 1.0 if h > Z_mo else F_g",
        "branches agree",
    ),
    "gustreport.core.design.x_flight_profile_factor__mutmut_80": (
        "return np.where(h > Z_mo, 1.0, F_g)",
        "branches agree",
    ),
    "gustreport.core.discrete.x_derived_gust_velocity_array__mutmut_29": (
        "U_de = np.where(h < h_low, low, linear_between(low, high, fracti",
        "branches agree",
    ),
    "gustreport.core.discrete.x__first__mutmut_1": (
        "return value if (np.ndim(value) == 0) and False else float(np.as",
        "message text",
    ),
    "gustreport.core.vn.x_manoeuvre_envelope__mutmut_19": (
        "fraction = np.clip((V - VC) / (VD - VC), None, 1.0)",
        "discarded value",
    ),
    "gustreport.core.vn.x_manoeuvre_envelope__mutmut_30": (
        "None, n_negative, n_negative + fraction * (n_negative_at_VD - n_",
        "branches agree",
    ),
    "gustreport.core.vn.x_manoeuvre_envelope__mutmut_36": (
        "V < VC, n_negative, n_negative + fraction * (n_negative_at_VD - ",
        "branches agree",
    ),
    "gustreport.core.vn.x__factor_by_wing_loading__mutmut_5": (
        "if k_at_100psf is None or ws < 20.0:",
        "branches agree",
    ),
    "gustreport.core.mission.x_design_load_at_rate__mutmut_23": (
        "if log_amp.size == 0 or excess(0.0) < 0.0:",
        "branches agree",
    ),
    "gustreport.core.mission.x_design_load_at_rate__mutmut_35": (
        "while excess(upper) >= 0.0:",
        "root search",
    ),
    "gustreport.core.mission.x_design_load_at_rate__mutmut_38": (
        "upper = upper * (1 + 1e-6) - 1e-300",
        "root search",
    ),
    "gustreport.core.mission.x_design_load_at_rate__mutmut_41": (
        "upper = upper * (2 + 1e-6) + 1e-300",
        "root search",
    ),
    "gustreport.core.mission.x_design_load_at_rate__mutmut_42": (
        "upper = upper * (1 + 1.000001) + 1e-300",
        "root search",
    ),
    "gustreport.core.mission.x_design_load_at_rate__mutmut_43": (
        "upper = upper * (1 + 1e-6) + 1.0",
        "root search",
    ),
    "gustreport.core.mission.x_design_load_at_rate__mutmut_54": (
        "increment = brentq(excess, 0.0, upper, rtol=1e-14, maxiter=200)",
        "root search",
    ),
    "gustreport.core.mission.x_design_load_at_rate__mutmut_55": (
        "increment = brentq(excess, 0.0, upper, xtol=1e-14 * upper, maxit",
        "root search",
    ),
    "gustreport.core.mission.x_design_load_at_rate__mutmut_56": (
        "increment = brentq(excess, 0.0, upper, xtol=1e-14 * upper, rtol=",
        "root search",
    ),
    "gustreport.core.mission.x_design_load_at_rate__mutmut_58": (
        "increment = brentq(excess, 0.0, upper, xtol=1e-14 / upper, rtol=",
        "root search",
    ),
    "gustreport.core.mission.x_design_load_at_rate__mutmut_61": (
        "increment = brentq(excess, 0.0, upper, xtol=1e-14 * upper, rtol=",
        "root search",
    ),
    "gustreport.core.integrals.x__tail_power__mutmut_4": (
        "live = (x1 > x0) | np.isfinite(x0)",
        "empty work",
    ),
    "gustreport.core.integrals.x__tail_power__mutmut_5": (
        "live = (x1 >= x0) & np.isfinite(x0)",
        "empty work",
    ),
    "gustreport.core.integrals.x__tail_power__mutmut_41": (
        "g1 = np.where(np.isinf(y1), 0.0, _upper_gamma(s, np.where(None, ",
        "discarded value",
    ),
    "gustreport.core.integrals.x__tail_power__mutmut_48": (
        "g1 = np.where(np.isinf(y1), 0.0, _upper_gamma(s, np.where(np.isi",
        "discarded value",
    ),
    "gustreport.core.integrals.x__tail_power__mutmut_71": (
        "res[zero] = (np.where(None, 0.0, x1z**s) - x0z**s) / s",
        "discarded value",
    ),
    "gustreport.core.integrals.x__between__mutmut_1": (
        'def _between(a, sk0, zeta, x0, x1, spec: _Spectrum = _SPECTRA["v',
        "unread",
    ),
    "gustreport.core.integrals.x__between__mutmut_47": ("if np.all(None):", "empty work"),
    "gustreport.core.integrals.x__between__mutmut_48": ("if np.all(e1 < e0):", "empty work"),
    "gustreport.core.integrals.x_cumulative_response_integrals__mutmut_42": (
        "_validate(a, s, z, np.ones(2))",
        "discarded value",
    ),
    "gustreport.core.integrals.x_cumulative_response_integrals__mutmut_60": (
        "if bet.size >= 1 and np.any(np.diff(bet) < 0):",
        "branches agree",
    ),
    "gustreport.core.integrals.x_cumulative_response_integrals__mutmut_90": (
        "x0 = np.concatenate([[0.0], bet[:-1]]) if (n) or True else bet",
        "empty work",
    ),
    "gustreport.core.integrals.x_cumulative_response_integrals__mutmut_103": (
        "step = max(2, _CHUNK_ELEMENTS // 400)",
        "independent points",
    ),
    "gustreport.core.integrals.x_cumulative_response_integrals__mutmut_105": (
        "step = max(1, _CHUNK_ELEMENTS // 401)",
        "independent points",
    ),
    "gustreport.core.integrals.x_cumulative_response_integrals__mutmut_111": (
        "for i in range(0, n, ):",
        "independent points",
    ),
    "gustreport.core.integrals.x_cumulative_response_integrals__mutmut_114": (
        "sl = slice(None, min(n, i + step))",
        "independent points",
    ),
    "gustreport.core.integrals.x_cumulative_response_integrals__mutmut_115": (
        "sl = slice(i, None)",
        "independent points",
    ),
    "gustreport.core.integrals.x_cumulative_response_integrals__mutmut_116": (
        "sl = slice(min(n, i + step))",
        "independent points",
    ),
    "gustreport.core.integrals.x__segments_damped__mutmut_26": (
        "inv_a = np.where(a > 0, 1.0 / np.where(a >= 0, a, 1.0), np.inf)",
        "discarded value",
    ),
    "gustreport.core.integrals.x__segments_damped__mutmut_28": (
        "inv_a = np.where(a > 0, 1.0 / np.where(a > 0, a, 2.0), np.inf)",
        "discarded value",
    ),
    "gustreport.core.integrals.x__segments_damped__mutmut_48": (
        "d1 = np.clip(_D_FEATURE_SPAN * np.maximum(kappa, p_hi), None, b7",
        "discarded value",
    ),
    "gustreport.core.integrals.x__segments_damped__mutmut_72": (
        "segs = [(k, lo, hi, *rule, False) for (k, lo, hi), rule in zip(b",
        "equal lengths",
    ),
    "gustreport.core.integrals.x__segments_damped__mutmut_75": (
        "segs = [(k, lo, hi, *rule, False) for (k, lo, hi), rule in zip(b",
        "equal lengths",
    ),
    "gustreport.core.integrals.x__segments_damped__mutmut_76": (
        "segs = [(k, lo, hi, *rule, False) for (k, lo, hi), rule in zip(b",
        "equal lengths",
    ),
    "gustreport.core.dryden.x_e1_scaled__mutmut_3": ("w = np.asarray(w, dtype=None)", "input type"),
    "gustreport.core.dryden.x_e1_scaled__mutmut_5": ("w = np.asarray(w, )", "input type"),
    "gustreport.core.dryden.x_e1_scaled__mutmut_27": ("t = np.zeros_like(None)", "same value"),
    "gustreport.core.dryden.x__poles__mutmut_2": ("under = zeta <= 1.0", "branches agree"),
    "gustreport.core.dryden.x_closed_form_integrals__mutmut_76": (
        "kb = kinf if (np.all(np.isinf(b6))) and False else _pole_integra",
        "same value",
    ),
    "gustreport.core.dryden.x_closed_form_integrals__mutmut_78": (
        "kb = kinf if np.all(None) else _pole_integrals(a, q, under, ua, ",
        "same value",
    ),
    "gustreport.core.dryden.x_closed_form_integrals__mutmut_129": (
        "b2 = -2.0 / (-1.0) ** m * q2 ** (m + 2) / (qa * qb)",
        "same value",
    ),
    "gustreport.core.dryden.x__pole_integrals__mutmut_25": ("mk = np.zeros((5, n))", "unread"),
    "gustreport.core.dryden.x__pole_integrals__mutmut_44": (
        "bq = np.where(fin, big_b / (np.where(fin, big_b, 2.0) ** 2 + q2)",
        "discarded value",
    ),
    "gustreport.core.dryden.x__pole_integrals__mutmut_48": ("i = None", "same value"),
    "gustreport.core.dryden.x__pole_integrals__mutmut_71": (
        "bf = np.where(fi, bi, 1.0)",
        "discarded value",
    ),
    "gustreport.core.dryden.x__pole_integrals__mutmut_163": (
        "ebq = np.where(fi, np.exp(-ai * np.where(fi, bi, 1.0)) * bq[i], ",
        "discarded value",
    ),
    "gustreport.core.dryden.x__pole_integrals__mutmut_191": (
        "e0[i] = np.where(fi, -np.expm1(-ai * np.where(fi, bi, 1.0)), 1.0",
        "discarded value",
    ),
    "gustreport.core.dryden.x__pole_integrals__mutmut_224": ("if not np.all(None):", "empty work"),
    "gustreport.core.dryden.x__pole_integrals__mutmut_244": (
        "bf = np.where(fi, bi, 2.0)",
        "discarded value",
    ),
    "gustreport.core.tuned_gust.x__merge__mutmut_27": (
        'order = np.argsort(cat["H"], axis=1, kind=None)',
        "same value",
    ),
    "gustreport.core.tuned_gust.x__merge__mutmut_29": (
        'order = np.argsort(cat["H"], kind="stable")',
        "numpy default",
    ),
    "gustreport.core.tuned_gust.x__merge__mutmut_30": (
        'order = np.argsort(cat["H"], axis=1, )',
        "same value",
    ),
    "gustreport.core.tuned_gust.x__merge__mutmut_35": (
        'order = np.argsort(cat["H"], axis=1, kind="STABLE")',
        "same value",
    ),
    "gustreport.core.tuned_gust.x__merge__mutmut_36": ("width = None", "same value"),
    "gustreport.core.tuned_gust.x__merge__mutmut_38": (
        'width = int(np.isfinite(cat["H"]).sum(axis=None).max())',
        "same value",
    ),
    "gustreport.core.tuned_gust.x__merge__mutmut_49": (
        "cat = {name: np.take_along_axis(v, order, )[:, :width] for name,",
        "numpy default",
    ),
    "gustreport.core.tuned_gust.x__plane_response__mutmut_107": (
        "keep = np.zeros(all_H.shape, dtype=None)",
        "mask type",
    ),
    "gustreport.core.tuned_gust.x__plane_response__mutmut_109": (
        "keep = np.zeros(all_H.shape, )",
        "mask type",
    ),
    "gustreport.core.tuned_gust.x__plane_response__mutmut_149": (
        "first = slice(None, H.size)",
        "numpy default",
    ),
    "gustreport.core.tuned_gust.x__plane_response__mutmut_151": (
        "first = slice(H.size)",
        "numpy default",
    ),
    "gustreport.core.tuned_gust.x__plane_response__mutmut_179": (
        "for j, (Hh, Ud) in enumerate(zip(hist_H, hist_Uds, strict=None))",
        "equal lengths",
    ),
    "gustreport.core.tuned_gust.x__plane_response__mutmut_182": (
        "for j, (Hh, Ud) in enumerate(zip(hist_H, hist_Uds, ))",
        "equal lengths",
    ),
    "gustreport.core.tuned_gust.x__plane_response__mutmut_183": (
        "for j, (Hh, Ud) in enumerate(zip(hist_H, hist_Uds, strict=False)",
        "equal lengths",
    ),
    "gustreport.core.tuned_gust.xǁ_PlaneModelǁtake__mutmut_3": (
        "self.plane, None, self.unit, self.U[idx], self.rho[idx], self.c,",
        "unread",
    ),
    "gustreport.core.tuned_gust.xǁ_PlaneModelǁtake__mutmut_4": (
        "self.plane, self.quantity, None, self.U[idx], self.rho[idx], sel",
        "unread",
    ),
    "gustreport.core.tuned_gust.xǁ_PlaneModelǁtake__mutmut_10": ("None,", "unread"),
    "gustreport.core.tuned_gust.xǁ_PlaneModelǁtake__mutmut_12": (
        "self.sigma[idx], None, self.fastest[idx], self.tuned_H_m[idx],",
        "unread",
    ),
    "gustreport.core.tuned_gust.xǁ_PlaneModelǁtake__mutmut_14": (
        "self.sigma[idx], self.slowest_pole[idx], self.fastest[idx], None",
        "unread",
    ),
    "gustreport.core.tuned_gust.xǁ_PlaneModelǁtake__mutmut_31": (
        "StateSpace(None, s.B[idx], s.C[idx], s.D[idx]),",
        "unread",
    ),
    "gustreport.core.tuned_gust.xǁ_PlaneModelǁtake__mutmut_32": (
        "StateSpace(s.A[idx], None, s.C[idx], s.D[idx]),",
        "unread",
    ),
    "gustreport.core.tuned_gust.xǁ_PlaneModelǁtake__mutmut_33": (
        "StateSpace(s.A[idx], s.B[idx], None, s.D[idx]),",
        "unread",
    ),
    "gustreport.core.tuned_gust.xǁ_PlaneModelǁtake__mutmut_34": (
        "StateSpace(s.A[idx], s.B[idx], s.C[idx], None),",
        "unread",
    ),
    "gustreport.core.tuned_gust.x_tuned_gust_response__mutmut_98": (
        "hist = () if (histories) and False else history_H_m",
        "unread",
    ),
    "gustreport.core.tuned_gust.x_tuned_gust_response__mutmut_117": (
        "model, row, U_ds(row), method, hist, U_ds(hist) if (len(hist)) o",
        "unread",
    ),
}
ARGUMENTS = {
    "numpy default": "the argument given is numpy's default, or the same slice or axis",
    "discarded value": "a value that an enclosing np.where or np.clip replaces, or a clip "
    "bound no value reaches",
    "empty work": "an empty interval, segment or branch: computed or skipped, it adds nothing",
    "branches agree": "at the boundary moved the two branches give the same value exactly",
    "independent points": "each point is computed independently of the others in its chunk",
    "equal lengths": "zip(strict=...) over sequences of equal length by construction",
    "mask type": "a 0/1 float mask in place of a bool one, used only by any() and flatnonzero",
    "unread": "a value no code path reads (a default no caller uses, a field never read, "
    "work whose result is discarded)",
    "root search": "the bracket or tolerances of Brent's search: the root stays within 1e-13",
    "input type": "the inputs already have the dtype asked for (complex)",
    "same value": "the same value by an argument of its own (docs/testing.md, the table)",
}


def argued(name: str, added: list[str]) -> str | None:
    """The argument of a survivor argued equivalent one by one, or None."""
    entry = ARGUED.get(name)
    if entry is None or not any(entry[0] in line for line in added):
        return None
    return entry[1]


def kind(code: int | None) -> str:
    if code in KILLED:
        return "killed"
    if code in TIMEOUT:
        return "timeout"
    if code in SURVIVED:
        return "survived"
    if code in NO_TESTS:
        return "no tests"
    return "not run" if code is None else f"other ({code})"


def changed_lines(mutant: str) -> tuple[list[str], list[str]]:
    """The removed and the added lines of one mutant (mutmut's own diff of its function)."""
    from mutmut.mutation.diff_apply import get_diff_for_mutant  # the `mutation` extra

    module = mutant.rpartition("__mutmut_")[0].rpartition(".")[0]
    path = Path(*module.split(".")).with_suffix(".py")
    diff = get_diff_for_mutant(mutant, path=path).splitlines()[2:]  # without ---/+++
    return ([line[1:] for line in diff if line.startswith("-")],
            [line[1:] for line in diff if line.startswith("+")])  # fmt: skip


def _code_tokens(lines: list[str]) -> list[str] | None:
    """The tokens of ``lines`` other than strings and comments (None: not tokenizable)."""
    try:
        tokens = tokenize.generate_tokens(io.StringIO("\n".join(lines).strip() + "\n").readline)
        skip = {tokenize.STRING, tokenize.COMMENT, tokenize.NL, tokenize.NEWLINE}
        fstring = ("FSTRING_START", "FSTRING_MIDDLE", "FSTRING_END")  # Python 3.12
        skip |= {getattr(tokenize, n) for n in fstring if hasattr(tokenize, n)}
        return [t.string for t in tokens if t.type not in skip and t.string.strip()]
    except (tokenize.TokenError, IndentationError, SyntaxError):
        return None


def equivalent_class(removed: list[str], added: list[str]) -> str | None:
    """The equivalent class of a mutant from its lines, or None."""
    old, new = " ".join(removed), " ".join(added)
    if "np.errstate(" in old and "np.errstate(" in new:
        return "errstate"
    if "dtype=float" in old:

        def strip(s: str) -> str:
            return re.sub(r",\s*\)", ")", re.sub(r",?\s*dtype=(float|None)", "", s))

        if strip(old) == strip(new):
            return "dtype"
    if re.search(r"\bscalar\b", old) and re.sub(r"\((\w+)\) and False", r"\1", new) == old:
        return "scalar path"
    return None


def _message_made_none(removed: list[str], added: list[str]) -> bool:
    """One string with a space (a message) replaced by None, nothing else changed."""

    def tokens(lines: list[str]) -> list[tuple[int, str]] | None:
        try:
            text = "\n".join(lines).strip() + "\n"
            toks = tokenize.generate_tokens(io.StringIO(text).readline)
            skip = {tokenize.COMMENT, tokenize.NL, tokenize.NEWLINE}
            return [(t.type, t.string) for t in toks if t.type not in skip and t.string.strip()]
        except (tokenize.TokenError, IndentationError, SyntaxError):
            return None

    old, new = tokens(removed), tokens(added)
    if old is None or new is None or len(old) != len(new):
        return False
    diff = [(a, b) for a, b in zip(old, new, strict=True) if a != b]
    return (len(diff) == 1 and diff[0][0][0] == tokenize.STRING and " " in diff[0][0][1]
            and diff[0][1][1] == "None")  # fmt: skip


# the checks whose first argument is only the name their message gives the value
NAMING_CHECKS = r"\b(require_non_negative|_require_positive|_check_fraction|_check_positive)\("


def message_only(removed: list[str], added: list[str]) -> bool:
    """Only the text of a message changed: a string with a space (or that string made
    None), the name a check's message gives its value, or the message None."""
    old, new = " ".join(removed), " ".join(added)
    if re.search(r"(Error|Warning)\(None\)", new) and not re.search(r"\(None\)", old):
        return True
    if re.search(NAMING_CHECKS + r"(None|\"[^\"]*\"), ", new) and re.sub(
        NAMING_CHECKS + r"(None|\"[^\"]*\"), ", "", new
    ) == re.sub(NAMING_CHECKS + r"(None|\"[^\"]*\"), ", "", old):
        return True
    strings = re.findall(r"\"[^\"]*\"", old)
    if _message_made_none(removed, added):
        return True
    return (_code_tokens(removed) == _code_tokens(added) is not None
            and any(" " in s for s in strings))  # fmt: skip


def main(argv: list[str]) -> int:
    metas = sorted((ROOT / "mutants").rglob("*.py.meta"))
    if not metas:
        print("no mutmut results: run `make mutation` first")
        return 0
    total: Counter[str] = Counter()
    survivors: list[str] = []
    header = ("mutants", "killed", "timeout", "survived", "no tests")
    print(f"{'file':40} " + " ".join(f"{h:>8}" for h in header))
    for meta in metas:
        codes = json.loads(meta.read_text())["exit_code_by_key"]
        if not codes:
            continue
        counts = Counter(kind(c) for c in codes.values())
        total.update(counts)
        survivors += sorted(n for n, c in codes.items() if kind(c) in ("survived", "no tests"))
        name = str(meta.relative_to(ROOT / "mutants")).removesuffix(".meta")
        row = (len(codes), counts["killed"], counts["timeout"], counts["survived"],
               counts["no tests"])  # fmt: skip
        print(f"{name:40} " + " ".join(f"{n:8}" for n in row))
    row = (sum(total.values()), total["killed"], total["timeout"], total["survived"],
           total["no tests"])  # fmt: skip
    print(f"{'all':40} " + " ".join(f"{n:8}" for n in row))
    others = {k: v for k, v in total.items() if k not in {"killed", "timeout", "survived",
                                                          "no tests"}}  # fmt: skip
    if others:
        print(f"also: {others}")

    classes: Counter[str] = Counter()
    left: dict[str, list[tuple[str, list[str], list[str]]]] = defaultdict(list)
    for name in survivors:
        removed, added = changed_lines(name)
        cls = equivalent_class(removed, added) or argued(name, added)
        if cls is None and message_only(removed, added):
            cls = "message text"
        classes[cls or "left"] += 1
        if "--diffs" in argv or (cls is None and "--survivors" in argv):
            left[name.rpartition("__mutmut_")[0]].append((f"{cls or 'left'}: {name}", removed,
                                                         added))  # fmt: skip
    killed = total["killed"] + total["timeout"]
    mutants = sum(total.values())
    equivalent = sum(classes[c] for c in EQUIVALENT) + sum(classes[c] for c in ARGUMENTS)
    print(
        f"\nkilled {killed} of {mutants} ({killed / mutants:.1%}); survived "
        f"{mutants - killed} ({total['no tests']} of them reached by no selected test)"
    )
    for cls, why in EQUIVALENT.items():
        print(f"  equivalent, {cls}: {classes[cls]} ({why})")
    for cls, why in ARGUMENTS.items():
        print(f"  equivalent, argued one by one ({cls}): {classes[cls]} ({why})")
    print(f"  message text only (not equivalent, no number changes): {classes['message text']}")
    print(f"  left: {classes['left']}")
    print(
        f"killed {killed} of the {mutants - equivalent} mutants not argued equivalent "
        f"({killed / (mutants - equivalent):.1%})"
    )
    for function, items in sorted(left.items(), key=lambda kv: -len(kv[1])):
        print(f"\n{function}: {len(items)}")
        for title, removed, added in items:
            print(f"  {title}")
            print("\n".join([f"    - {line.strip()}" for line in removed] +
                            [f"    + {line.strip()}" for line in added]))  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
