"""pydantic's validation errors translated into messages a loads engineer can act on:
the key path, the value, what was expected, and "did you mean" for a misspelt key."""

from __future__ import annotations

import datetime as dt
import difflib
from collections.abc import Mapping, Sequence
from typing import Any

import pydantic

from gustreport.case.schema import known_keys
from gustreport.errors import CaseError


def validation_error(exc: pydantic.ValidationError) -> CaseError:
    """One CaseError for all of pydantic's findings: the first as the message, the others
    as ``also`` lines."""
    # Unknown keys first: a misspelt key also makes the intended key "missing".
    errors = sorted(exc.errors(include_url=False), key=lambda e: e["type"] != "extra_forbidden")
    return combined([_one_error(e) for e in errors])


def combined(errors: Sequence[CaseError]) -> CaseError:
    """The first error, with the others as its ``also`` lines (all problems of a file
    are listed at once)."""
    first, *others = errors
    return CaseError(
        first.message,
        key=first.key,
        value=first.value,
        expected=first.expected,
        also=tuple(str(o) for o in others),
    )


def _one_error(error: Mapping[str, Any]) -> CaseError:
    loc = tuple(error["loc"])
    key = ".".join(str(p) for p in loc)
    kind = error["type"]
    if kind == "extra_forbidden":
        known = known_keys(loc[:-1])
        close = difflib.get_close_matches(str(loc[-1]), known, n=1, cutoff=0.6)
        hint = f"; did you mean '{close[0]}'?" if close else ""
        return CaseError(f"unknown key{hint}", key=key, expected="one of: " + ", ".join(known))
    if kind == "missing":
        return CaseError("required key is missing", key=key)
    message = error["msg"].removeprefix("Value error, ")
    if kind == "literal_error":
        return CaseError(
            "not an accepted value",
            key=key,
            value=error["input"],
            expected=message.removeprefix("Input should be "),
        )
    if kind in ("model_type", "dict_type"):
        message = "expected a mapping of keys"
    if kind == "string_type" and isinstance(error.get("input"), (int, float, dt.date)):
        # YAML typed a plain scalar (a date, a number, true/false): the text was meant
        value = error["input"]
        text = str(value).lower() if isinstance(value, bool) else value
        read_as = (
            "a true/false value" if isinstance(value, bool)
            else "a date and time" if isinstance(value, dt.datetime)
            else "a date" if isinstance(value, dt.date)
            else "a number"
        )  # fmt: skip
        return CaseError(
            f"a text was expected, and YAML read this unquoted value as {read_as}",
            key=key,
            value=str(text),
            expected=f'the text in quotes, e.g. {key.rsplit(".", 1)[-1]}: "{text}"',
        )
    return CaseError(message, key=key, value=error.get("input"))
