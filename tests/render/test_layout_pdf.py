"""The PDF's page layout, read back from the words' boxes (poppler's ``pdftotext -bbox``):
no text leaves the text block, the running header keeps one line per box with room
above the text, and no continuation page is left nearly empty (an orphan table row, a
figure alone on a page).

The page geometry is that of an A4 page with 17 mm side margins and a 24 mm top and
18 mm bottom margin, as a reviewer measures it on paper (not read from the stylesheet).
"""

from __future__ import annotations

import os
import re
import subprocess
from pathlib import Path

import pytest

from gustreport.case import load_case
from gustreport.commands.pipeline import run_case
from tests.conftest import need_tool

ROOT = Path(__file__).resolve().parents[2]
CASES = ("paper-sample", "utility-single-us")
MM = 72 / 25.4
PAGE_WIDTH = 210 * MM
SIDE, TOP, BOTTOM = 17 * MM, 24 * MM, 18 * MM
PAGE_HEIGHT = 297 * MM
TOLERANCE = 1.0  # [pt] a glyph's side bearing
WORD = re.compile(
    r'<word xMin="([\d.]+)" yMin="([\d.]+)" xMax="([\d.]+)" yMax="([\d.]+)">([^<]*)</word>'
)


BLOCK_TITLE = re.compile(r"<(h[2-4]|caption|figcaption)\b[^>]*>(.*?)</\1>", re.S)


def _block_titles(html: str) -> list[str]:
    """The first words of each heading and caption of the page: the start of a block."""
    texts = (re.sub(r"<[^>]+>", "", m.group(2)) for m in BLOCK_TITLE.finditer(html))
    return [" ".join(t.split()[:4]) for t in texts if t.split()]


@pytest.fixture(scope="module")
def pages(tmp_path_factory: pytest.TempPathFactory) -> dict[str, list[list[tuple]]]:
    """Each case's pages, each a list of words (x0, y0, x1, y1, text) in points; the first
    words of the report's headings and captions under ``(name, "titles")``."""
    exe = need_tool("pdftotext", "poppler-utils")
    saved = os.environ.get("SOURCE_DATE_EPOCH")
    os.environ["SOURCE_DATE_EPOCH"] = "1765000000"
    try:
        found = {}
        for name in CASES:
            out = tmp_path_factory.mktemp(f"layout-{name}")
            run = run_case(load_case(ROOT / "cases" / f"{name}.yaml"), out, pdf=True)
            boxes = subprocess.run(
                [exe, "-bbox", str(run.folder / "report.pdf"), "-"],
                check=True, capture_output=True, text=True,
            ).stdout  # fmt: skip
            found[name] = [
                [(*map(float, m.groups()[:4]), m.group(5)) for m in WORD.finditer(page)]
                for page in boxes.split("<page ")[1:]
            ]
            html = (run.folder / "report.html").read_text(encoding="utf-8")
            found[(name, "titles")] = _block_titles(html)
        return found
    finally:
        if saved is None:
            os.environ.pop("SOURCE_DATE_EPOCH", None)
        else:
            os.environ["SOURCE_DATE_EPOCH"] = saved


def _header(words: list[tuple]) -> list[tuple]:
    return [w for w in words if w[3] < TOP]


def _body(words: list[tuple]) -> list[tuple]:
    return [w for w in words if w[1] >= TOP and w[3] <= PAGE_HEIGHT - BOTTOM]


def _lines(words: list[tuple]) -> list[float]:
    """The distinct tops of the words' lines."""
    tops: list[float] = []
    for y in sorted(w[1] for w in words):
        if not tops or y - tops[-1] > 2:
            tops.append(y)
    return tops


def _words_where(pages: list[list[tuple]], keep) -> list[tuple[int, str]]:
    """(page number, text) of every word of the pages for which ``keep(word)`` holds."""
    return [(number, w[4]) for number, words in enumerate(pages, 1) for w in words if keep(w)]


@pytest.mark.parametrize("name", CASES)
def test_no_text_leaves_the_text_block(pages, name: str) -> None:
    outside = _words_where(
        pages[name], lambda w: w[2] > PAGE_WIDTH - SIDE + TOLERANCE or w[0] < SIDE - TOLERANCE
    )
    assert outside == []


@pytest.mark.parametrize("name", CASES)
def test_running_header_keeps_its_lines_and_room(pages, name: str) -> None:
    for number, words in enumerate(pages[name][1:], 2):
        header = _header(words)
        # the marking line and the document/section line, none wrapped
        assert len(_lines(header)) <= 2, (number, [w[4] for w in header])
        body_top = min(w[1] for w in _body(words))
        assert body_top - max(w[3] for w in header) >= 2.5 * MM, number


def _section(words: list[tuple]) -> str:
    """The running header's section title (right half of its lower line)."""
    header = _header(words)
    lower = max(w[1] for w in header)
    return " ".join(w[4] for w in header if w[1] > lower - 2 and w[0] > PAGE_WIDTH / 2)


@pytest.mark.parametrize("name", CASES)
def test_no_continuation_page_nearly_empty(pages, name: str) -> None:
    """A page that continues a section is at least a third full, unless it begins a block
    of its own (a heading or a table's or figure's caption: a short table kept whole):
    no page of a few orphan rows."""
    height = PAGE_HEIGHT - TOP - BOTTOM
    titles = pages[(name, "titles")]
    for number in range(3, len(pages[name]) + 1):
        words = pages[name][number - 1]
        if _section(words) != _section(pages[name][number - 2]):
            continue
        body = sorted(_body(words), key=lambda w: (round(w[1]), w[0]))
        first = " ".join(w[4] for w in body[:4])
        filled = (max(w[3] for w in body) - TOP) / height
        assert filled >= 1 / 3 or first in titles, (number, _section(words), round(filled, 2))


@pytest.mark.parametrize("name", CASES)
def test_units_are_never_split(pages, name: str) -> None:
    """A bracketed unit is kept whole: "[ft/s]", never "[ft/" and "s]" on two lines."""
    split = _words_where(pages[name], lambda w: w[4].startswith("[") and w[4].endswith("/"))
    assert split == []


def test_mission_table_names_its_time_fraction(pages) -> None:
    """The mission segments' t column says what it is, and the paragraph names the basis
    as the rest of the report does."""
    page = next(p for p in pages["utility-single-us"] if {"segment", "climb"} <= {w[4] for w in p})
    climb = next(w for w in page if w[4] == "climb")
    header = {w[4] for w in page if climb[1] - 40 < w[1] < climb[1]}
    assert {"time", "fraction", "t", "[–]"} <= header
    text = " ".join(w[4] for w in page)
    assert "14 CFR 25 App. G (c):" in text
    assert "Appendix G (c)" not in text
