"""Summary of the last ``mutmut run`` (``make mutation``): mutants per core file, killed,
survived, timed out and not covered by any selected test; the kill rate; the surviving
mutants sorted into the classes docs/testing.md argues equivalent, and the others.

    .venv/bin/python scripts/mutation_report.py [--survivors] [--diffs]

``--survivors`` lists the survivors that are in no equivalent class, by function, with
the lines mutmut changed (``.venv/bin/mutmut show NAME`` prints one's whole diff);
``--diffs`` lists every survivor with its lines, the equivalent ones too. ``--rekey``
finds the argued entries whose mutant was numbered anew (its function changed): the one
unclaimed survivor of that function whose added line holds the entry's piece; with
``--write`` it renames the entries in scripts/argued_mutants/.

Reads mutmut's own records (``mutants/**/*.meta``, JSON) and the mutated sources in
``mutants/``; exit status 0.
"""

from __future__ import annotations

import io
import json
import re
import sys
import tokenize
import tomllib
from collections import Counter, defaultdict
from functools import partial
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

# Survivors that are not equivalent but that no test at the method's accuracy can tell
# from the code, each listed with what it changes, as measured (docs/mutants-left.md):
# counted apart, never as equivalent.
NOT_EQUIVALENT = {
    "message text": "only the text of a message changes, no number",
    "tie": "the code's branch changes only where a value equals a threshold exactly (a set "
    "of measure zero); the two branches agree there to the method's accuracy",
    "below accuracy": "values change, but by less than the method's accuracy (each "
    "measured: the note)",
}

# Survivors argued equivalent one by one (docs/testing.md, "Surviving mutants"), in files
# per core module: scripts/argued_mutants/<module>.toml or <module>.<part>.toml. Each
# mutant's entry gives a piece of the line mutmut added, which guards against a
# renumbering (when the function changes, mutmut numbers its mutants anew, a name then
# names another mutant, and it is no longer counted here until argued again), and its
# argument; a file may add arguments of its own in [arguments]. An entry may also be
# one of NOT_EQUIVALENT.
ARGUED_FOLDER = ROOT / "scripts" / "argued_mutants"


def load_argued(folder: Path = ARGUED_FOLDER) -> dict[str, tuple[str, str]]:
    """Mutant name -> (a piece of its added line, its argument), from every module's file;
    the arguments a file adds are added to ARGUMENTS."""
    argued: dict[str, tuple[str, str]] = {}
    for path in sorted(folder.glob("*.toml")):
        data = tomllib.loads(path.read_text(encoding="utf-8"))
        ARGUMENTS.update(data.get("arguments", {}))
        for key, entry in data.get("mutants", {}).items():
            if entry["argument"] not in {*ARGUMENTS, *NOT_EQUIVALENT}:
                raise SystemExit(f"{path}: {key}: unknown argument {entry['argument']!r}")
            module = path.name.split(".")[0]
            argued[f"gustreport.core.{module}.{key}"] = (entry["added"], entry["argument"])
    return argued


ARGUED = load_argued()


def _renamed(mapping: dict[str, str], match: re.Match[str]) -> str:
    return f"[mutants.{mapping.get(match[1], match[1])}]"


def rekey(survivors: dict[str, list[str]], write: bool) -> None:
    """Print (and with ``write`` apply) the new names of argued entries whose mutant was
    numbered anew; ``survivors``: name -> added lines."""
    stale = {n for n, (piece, _) in ARGUED.items()
             if not any(piece in line for line in survivors.get(n, []))}  # fmt: skip
    claimed = set(ARGUED) - stale
    renames: dict[str, str] = {}
    for old in sorted(stale):
        function, piece = old.rpartition("__mutmut_")[0], ARGUED[old][0]
        found = [n for n, lines in survivors.items()
                 if n.startswith(function + "__mutmut_") and n not in claimed
                 and any(piece in line for line in lines)]  # fmt: skip
        if len(found) == 1:
            renames[old] = found[0]
            claimed.add(found[0])
        print(f"{old}: " + (f"now {found[0]}" if len(found) == 1 else
                            f"{len(found)} candidates (killed, gone or ambiguous)"))  # fmt: skip
    if not write or not renames:
        return
    for path in sorted(ARGUED_FOLDER.glob("*.toml")):
        module = f"gustreport.core.{path.name.split('.')[0]}."
        text = path.read_text(encoding="utf-8")
        mapping = {o.removeprefix(module): n.removeprefix(module)
                   for o, n in renames.items() if o.startswith(module)}  # fmt: skip
        new = re.sub(r"^\[mutants\.(\w+)\]$", partial(_renamed, mapping), text, flags=re.M)
        if new != text:
            path.write_text(new, encoding="utf-8")
            print(f"rewrote {path.relative_to(ROOT)}")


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
    lines = {name: changed_lines(name) for name in survivors}
    if "--rekey" in argv:
        rekey({n: added for n, (_, added) in lines.items()}, "--write" in argv)
        return 0
    for name in survivors:
        removed, added = lines[name]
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
    for cls, why in NOT_EQUIVALENT.items():
        print(f"  not equivalent, {cls}: {classes[cls]} ({why})")
    print(f"  left: {classes['left']}")
    print(
        f"killed {killed} of the {mutants - equivalent} mutants not argued equivalent "
        f"({killed / (mutants - equivalent):.1%})"
    )
    listed = killed + sum(classes[c] for c in NOT_EQUIVALENT)
    print(
        f"killed, or not equivalent and listed with what they change: {listed} of "
        f"{mutants - equivalent} ({listed / (mutants - equivalent):.1%})"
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
