"""Chart labels in the PDF shaped as whole strings (render/svg_text.py): one text
operation per label where WeasyPrint 70 makes one per letter, at the positions WeasyPrint
itself gives; text with per-glyph attributes (rotate) still drawn letter by letter.
WeasyPrint's own drawing runs in a fresh interpreter, since the test process may have
installed the whole-string drawing already."""

from __future__ import annotations

import re
import subprocess
import sys

SVG = (
    '<svg xmlns="http://www.w3.org/2000/svg" width="200" height="60" '
    'font-family="DejaVu Sans" font-size="10">'
    '<text x="100" y="20" text-anchor="middle">von Kármán AV</text>'
    '<text x="10" y="40">Y<tspan font-size="7" dy="2.5">VT</tspan>'
    '<tspan dy="-2.5"> [kN]</tspan></text>'
    '<text x="10" y="55" rotate="10">rot</text></svg>'
)

CODE = """
import sys
from gustreport.render import svg_text
from gustreport.render.pdf import weasyprint_module
wp = weasyprint_module()
if sys.argv[1] == "whole":
    svg_text.install(wp)
    svg_text.install(wp)  # a second time changes nothing
page = f"<html><body>{sys.argv[2]}</body></html>"
pdf = wp.HTML(string=page).write_pdf(uncompressed_pdf=True)
sys.stdout.write(pdf.decode("latin-1"))
"""


def _content(mode: str) -> str:
    done = subprocess.run(
        [sys.executable, "-c", CODE, mode, SVG], capture_output=True, text=True, encoding="latin-1"
    )
    assert done.returncode == 0, done.stderr
    return done.stdout


def _shows(content: str) -> int:
    return len(re.findall(r"\bT[jJ]\b", content))


def _positions(content: str) -> list[str]:
    return re.findall(r"([-\d. ]+) Tm", content)


def test_each_label_is_one_text_operation_at_weasyprints_position():
    letters, whole = _content("letters"), _content("whole")
    # letter by letter: 11 + 1 + 2 + 4 visible letters, and 3 rotated ones
    assert _shows(letters) == 21
    # whole strings: the three simple texts' four strings, and the 3 rotated letters
    assert _shows(whole) == 4 + 3
    # the label's start and its subscript's (after "Y", lowered by dy) are WeasyPrint's
    assert (
        _positions(whole)[:2]
        == _positions(letters)[:2]
        == [
            "1 0 0 -1 10 40",
            "1 0 0 -1 16.108398 42.5",
        ]
    )
