"""YAML 1.2, strictly: every plain scalar that YAML 1.1 (PyYAML) reads differently is
refused naming the key and what to write instead; tags, impossible dates and files that
are not regular files are input errors (exit 2, nothing written), never tracebacks."""

from __future__ import annotations

import os
import threading

import pytest

from gustreport.case import load_case
from gustreport.errors import CaseError
from tests.conftest import SAMPLE, files_under, write_case

BETA_MAX = "  beta_max: 10\n"
CM_Q = "  Cm_q: -6.8\n"
TITLE = "title: Executive jet of the paper's sample calculations (Table 1)\n"


def edited(old: str, new: str) -> str:
    text = SAMPLE.read_text()
    assert old in text
    return text.replace(old, new)


# (text edit, key named, what the message must say): each of these ran silently with
# YAML 1.1's value before (beta_max 010 -> 8, 1:30 -> 90, Cm_q -010 -> -8, ...).
YAML11_FORMS = {
    "leading-zero": (BETA_MAX, "  beta_max: 010\n", "turbulence.beta_max", ["8 (octal)", "10"]),
    "negative-leading-zero": (CM_Q, "  Cm_q: -010\n", "derivatives.Cm_q", ["-8", "-10"]),
    "leading-zero-9": (BETA_MAX, "  beta_max: 09\n", "turbulence.beta_max", ["9 (without"]),
    "sexagesimal": (BETA_MAX, "  beta_max: 1:30\n", "turbulence.beta_max", ["base-60", "(90)"]),
    "sexagesimal-float": (CM_Q, "  Cm_q: -1:30.5\n", "derivatives.Cm_q", ["base-60"]),
    "hexadecimal": (BETA_MAX, "  beta_max: 0x1F\n", "turbulence.beta_max", ["decimal 31"]),
    "octal-12": (BETA_MAX, "  beta_max: 0o17\n", "turbulence.beta_max", ["decimal 15"]),
    "binary": (BETA_MAX, "  beta_max: 0b11\n", "turbulence.beta_max", ["decimal 3"]),
    "digit-separator": (BETA_MAX, "  beta_max: 1_0\n", "turbulence.beta_max", ["10 without"]),
    "yes": (BETA_MAX, "  beta_max: yes\n", "turbulence.beta_max", ["boolean true"]),
    "off-title": (TITLE, "title: Off\n", "title", ["boolean false", "'Off' in quotes"]),
    "on-key": (CM_Q, CM_Q + "  on: 1\n", "derivatives.on", ["boolean true"]),
    "merge-key": (CM_Q, CM_Q + "  <<: {Cm_alpha: -2}\n", "derivatives.<<", ["merge"]),
}


@pytest.mark.parametrize("name", sorted(YAML11_FORMS))
def test_yaml11_forms_are_refused_naming_key_and_advice(name, tmp_path, run_cli):
    old, new, key, fragments = YAML11_FORMS[name]
    path = write_case(tmp_path, edited(old, new))
    out = tmp_path / "out"
    status, _, stderr = run_cli("run", path, "--out", out, "--no-pdf")
    assert status == 2, stderr
    assert f"{path}: {key}: line " in stderr, stderr
    assert "YAML 1.2" in stderr and "expected" in stderr
    for fragment in fragments:
        assert fragment in stderr, (fragment, stderr)
    assert "Traceback" not in stderr
    assert not out.exists() or files_under(out) == []


@pytest.mark.parametrize(
    "text",
    ["  beta_max: 10.0\n", "  beta_max: 1e1\n", "  beta_max: 010.0\n", "  beta_max: +10\n"],
)
def test_yaml12_numbers_still_read(text, tmp_path):
    case = load_case(write_case(tmp_path, edited(BETA_MAX, text)))
    assert case.turbulence.beta_max == 10.0


def test_quoted_text_is_not_a_yaml11_form(tmp_path):
    case = load_case(write_case(tmp_path, edited(TITLE, "title: 'Off'\n")))
    assert case.title == "Off"


@pytest.mark.parametrize(
    ("title", "read_as"),
    [("2024-02-28", "a date"), ("1234", "a number"), ("true", "a true/false value")],
)
def test_an_unquoted_title_that_yaml_types_says_quote_it(title, read_as, tmp_path):
    path = write_case(tmp_path, edited(TITLE, f"title: {title}\n"))
    with pytest.raises(CaseError) as info:
        load_case(path)
    assert str(info.value) == (
        f"{path}: title: a text was expected, and YAML read this unquoted value as "
        f"{read_as} (got '{title}'); expected the text in quotes, e.g. title: \"{title}\""
    )


# Values on which PyYAML's constructors raised a plain Python error (a traceback, exit 1).
UNREADABLE = {
    "impossible-date": (TITLE, "title: 2024-02-30\n", "title", "not one (day is out of range"),
    "int-tag": (CM_Q, "  Cm_q: !!int abc\n", "derivatives.Cm_q", "!!int"),
    "float-tag": (CM_Q, "  Cm_q: !!float abc\n", "derivatives.Cm_q", "!!float"),
    "bool-tag": (CM_Q, "  Cm_q: !!bool maybe\n", "derivatives.Cm_q", "!!bool"),
    "timestamp-tag": (CM_Q, "  Cm_q: !!timestamp x\n", "derivatives.Cm_q", "!!timestamp"),
    "set-tag": (CM_Q, "  Cm_q: !!set [1]\n", "derivatives.Cm_q", "!!set"),
    "octal-in-int-tag": (CM_Q, "  Cm_q: !!int 010\n", "derivatives.Cm_q", "!!int"),
    "local-tag": (CM_Q, "  Cm_q: !custom 1\n", "derivatives.Cm_q", "!custom"),
}


@pytest.mark.parametrize("name", sorted(UNREADABLE))
def test_unreadable_values_are_input_errors(name, tmp_path, run_cli):
    old, new, key, fragment = UNREADABLE[name]
    path = write_case(tmp_path, edited(old, new))
    status, _, stderr = run_cli("run", path, "--out", tmp_path / "out", "--no-pdf")
    assert status == 2, stderr
    assert f"{path}: {key}: line " in stderr and fragment in stderr, stderr
    assert "Traceback" not in stderr


def test_a_named_pipe_is_refused_without_waiting_for_a_writer(tmp_path):
    fifo = tmp_path / "case.yaml"
    os.mkfifo(fifo)
    result: list[BaseException] = []

    def read() -> None:
        try:
            load_case(fifo)
        except BaseException as exc:  # the thread hands it over
            result.append(exc)

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    reader.join(timeout=10)
    if reader.is_alive():  # unblock the reader before failing
        with open(fifo, "wb"):
            pass
        pytest.fail("reading a named pipe waited for a writer")
    assert isinstance(result[0], CaseError), result
    assert "not a regular file: a named pipe" in str(result[0])


def test_a_folder_is_refused_as_a_case_file(tmp_path, run_cli):
    status, _, stderr = run_cli("run", tmp_path, "--out", tmp_path / "out")
    assert status == 2 and "not a regular file: a folder" in stderr


def test_results_written_by_the_program_read_back_strictly(tmp_path):
    """results.yaml is read by the same strict reader (diff): its text has no YAML 1.1
    form (the serializer quotes what would be ambiguous)."""
    from gustreport.case import read_yaml_document
    from gustreport.commands.pipeline import run_file

    run = run_file(SAMPLE, tmp_path)
    doc, _ = read_yaml_document(run.folder / "results.yaml", "results file")
    assert doc["case"]["id"] == "paper-sample"
