"""SVG text of a figure, fit to inline in an HTML page or to write as a file:
reproducible (no date, fixed hash salt, fixed ids), self-contained (no external
references), and pruned of the wrappers that cost the PDF renderer time."""

from __future__ import annotations

import io
import re
import xml.etree.ElementTree as ET
from typing import TYPE_CHECKING

from gustreport.charts.marks import SUB_CLOSE, SUB_OPEN, standalone_svg

if TYPE_CHECKING:
    from matplotlib.figure import Figure

_ID = re.compile(r'\bid="([^"]+)"')
_PROLOG = re.compile(r"^.*?(?=<svg\b)", re.S)
_COMMENT = re.compile(r"<!--.*?-->\s*", re.S)
_COORDS = re.compile(r'\b(?:d|x|y|transform)="[^"]*"')
_ROUND = re.compile(r"-?\d+\.\d{3,}")
_XMLNS = re.compile(r'\s+xmlns(?::xlink)?="[^"]*"')


def _round2(m: re.Match[str]) -> str:
    text = f"{float(m[0]):.2f}".rstrip("0").rstrip(".")
    return "0" if text == "-0" else text


def _prune(svg: str) -> str:
    """Unwrap matplotlib's bare ``<g id=…>`` groups and drop ids nothing refers to.

    About half the elements of a matplotlib SVG are such wrappers; every element costs the
    PDF renderer a style cascade, so the pruned SVG draws faster and reads the same.
    """
    referenced = set(re.findall(r'(?:href="#|url\(#)([^")]+)', svg))
    root = ET.fromstring(svg)

    def walk(element: ET.Element) -> None:
        kept: list[ET.Element] = []
        for child in list(element):
            walk(child)
            if (
                child.tag == "g"
                and set(child.attrib) <= {"id"}
                and (child.get("id") not in referenced)
            ):
                kept.extend(child)
            else:
                kept.append(child)
        element[:] = kept
        if element.tag not in ("text", "tspan", "style"):
            if element.text is not None and not element.text.strip():
                element.text = None
            for child in element:
                if child.tail is not None and not child.tail.strip():
                    child.tail = None

    walk(root)
    for element in root.iter():
        if element.get("id") is not None and element.get("id") not in referenced:
            del element.attrib["id"]
    return ET.tostring(root, encoding="unicode")


_STYLE = re.compile(r'\sstyle="([^"]*)"')
_NO_ROTATION = re.compile(r'\stransform="rotate\(-?0 [^)"]*\)"')
_DEFAULT_STYLE = re.compile(r"<defs>\s*<style[^>]*>\*\{([^}]*)\}</style>\s*</defs>")


def _attributes(declarations: str) -> str:
    pairs = (d.split(":", 1) for d in declarations.split(";") if ":" in d)
    return "".join(f' {k.strip()}="{v.strip().strip(chr(39))}"' for k, v in pairs)


def _presentation_attributes(svg: str) -> str:
    """Every ``style="a: b"`` as presentation attributes ``a="b"``, the global ``*{...}``
    style sheet as attributes of the root (inherited), no-op rotations dropped.

    The same drawing, but the PDF renderer no longer parses a CSS declaration list and
    matches a style sheet for each of the chart's elements (a third of its time there).
    """
    found = _DEFAULT_STYLE.search(svg)
    if found:
        svg = svg.replace(found[0], "", 1).replace("<svg ", f"<svg{_attributes(found[1])} ", 1)
    svg = _NO_ROTATION.sub("", svg)
    return _STYLE.sub(lambda m: _attributes(m[1]), svg)


_TEXT = re.compile(r'(<text\b[^>]*?font-size="([0-9.]+)px"[^>]*>)([^<]*)</text>')
_SUBSCRIPT = re.compile(f"{SUB_OPEN}([^{SUB_CLOSE}]*){SUB_CLOSE}")


def _subscripts(svg: str) -> str:
    """Text between :data:`~gustreport.charts.marks.SUB_OPEN` and ``SUB_CLOSE`` as a
    subscript: a ``<tspan>`` at 70 % of the size, lowered by a quarter of the size (the
    rest of the text raised back)."""

    def text(m: re.Match[str]) -> str:
        head, size, content = m[1], float(m[2]), m[3]
        if SUB_OPEN not in content:
            return m[0]
        drop = f"{0.25 * size:.2f}"
        small = f"{0.7 * size:.2f}"
        parts = _SUBSCRIPT.split(content)
        out = [parts[0]]
        for i in range(1, len(parts), 2):
            out.append(f'<tspan font-size="{small}px" dy="{drop}">{parts[i]}</tspan>')
            if parts[i + 1]:
                out.append(f'<tspan dy="-{drop}">{parts[i + 1]}</tspan>')
            else:
                out.append(f'<tspan dy="-{drop}"></tspan>')
        return f"{head}{''.join(out)}</text>"

    return _TEXT.sub(text, svg)


def figure_svg(fig: Figure, prefix: str, *, standalone: bool = True) -> str:
    """SVG text of ``fig``: reproducible and self-contained.

    No XML prolog or DOCTYPE, no metadata block, no comments, ``xlink:href`` written as
    SVG 2 ``href``, unreferenced ids dropped and the others prefixed with ``prefix`` so
    several figures can share a page. ``standalone=True`` (an ``.svg`` file) declares the
    SVG namespace; ``standalone=False`` (inline in HTML, where the parser puts ``<svg>``
    in that namespace itself) leaves it out, so the page holds no URL-like text at all.
    """
    from gustreport.charts.style import chart_style, finish  # matplotlib, as fig is drawn

    buf = io.StringIO()
    with chart_style():
        finish(fig).savefig(
            buf,
            format="svg",
            metadata={"Date": None, "Creator": None, "Format": None, "Type": None},
        )
    svg = _PROLOG.sub("", buf.getvalue(), count=1)
    svg = _COMMENT.sub("", svg)
    svg = _XMLNS.sub("", svg)
    svg = svg.replace("xlink:href=", "href=")
    svg = _prune(svg)
    svg = _presentation_attributes(svg)
    svg = _subscripts(svg)
    # 0.01 pt (3.5 µm) is far below what print or screen shows; matplotlib writes 1e-6.
    svg = _COORDS.sub(lambda m: _ROUND.sub(_round2, m[0]), svg)
    ids = sorted(set(_ID.findall(svg)), key=len, reverse=True)
    mapping = {i: f"{prefix}-{i}" for i in ids}
    svg = _ID.sub(lambda m: f'id="{mapping[m[1]]}"', svg)
    svg = re.sub(r'href="#([^"]+)"', lambda m: f'href="#{mapping.get(m[1], m[1])}"', svg)
    svg = re.sub(r"url\(#([^)]+)\)", lambda m: f"url(#{mapping.get(m[1], m[1])})", svg)
    if standalone:
        svg = standalone_svg(svg)
    else:
        svg = svg.replace(
            "<svg ", f'<svg class="chart" role="img" aria-labelledby="{prefix}-cap" ', 1
        )
    return svg.strip() + "\n"
