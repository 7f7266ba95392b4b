"""The charts' text in the PDF shaped as whole strings, not letter by letter.

WeasyPrint 70 draws SVG text one code point at a time (Pango lays out every letter on
its own, because SVG allows a position per glyph), a third of the time it spends on the
report's charts. A chart's labels carry one position each (matplotlib writes one ``x``
and ``y`` per ``<text>``, a ``dy`` per subscript ``<tspan>``), so each is laid out and
drawn as one string here: the same font, size, colour and position, shaped with its
kerning as the browser shapes it (WeasyPrint's maintainers name this as the way out in
their issue #2249). Any text with per-glyph positions, rotations, spacing, a
``textLength`` or a baseline alignment goes to WeasyPrint's own drawing unchanged.

Installed once per process, for WeasyPrint 70 only (the version pinned in
pyproject.toml, whose drawing this follows step by step); another version draws as it
does.
"""

from __future__ import annotations

from math import inf
from types import ModuleType
from typing import Any

_OWN_LAYOUT = ("rotate", "letter-spacing", "textLength", "lengthAdjust", "direction",
               "display-anchor", "dominant-baseline", "alignment-baseline")  # fmt: skip
"""Attributes whose meaning needs WeasyPrint's letter-by-letter drawing."""


def install(weasyprint: ModuleType) -> None:
    """Draw simple SVG text nodes as whole strings in this process (WeasyPrint 70)."""
    import weasyprint.svg as svg_module

    if not weasyprint.__version__.startswith("70."):
        return
    letter_by_letter = svg_module.text
    if getattr(letter_by_letter, "whole_strings", False):
        return

    def text(svg: Any, node: Any, font_size: float) -> None:
        if not _draw_whole(svg, node, font_size):
            letter_by_letter(svg, node, font_size)

    text.whole_strings = True  # type: ignore[attr-defined]
    # draw_node compares a node's drawing function with the module's ``text`` to merge
    # the bounding boxes of a text and its spans (for text-anchor): both are replaced.
    for tag, draw in list(svg_module.TAGS.items()):
        if draw is letter_by_letter:
            svg_module.TAGS[tag] = text
    svg_module.text = text


def _single(node: Any, name: str, font_size: float, extent: float) -> tuple[bool, Any]:
    """``(simple, value)`` of a position attribute: absent (None) or one length."""
    from weasyprint.svg.utils import normalize, size

    if name not in node.attrib:
        return True, None
    values = normalize(node.attrib[name]).strip().split(" ")
    if len(values) != 1:
        return False, None
    return True, size(values[0], font_size, extent)


def _draw_whole(svg: Any, node: Any, font_size: float) -> bool:
    """Draw ``node``'s text as one string, as WeasyPrint 70 places its first letter and
    moves the text cursor; False (nothing drawn) where it needs its own drawing."""
    if node.tag not in ("text", "tspan") or not node.text:
        return False
    if any(name in node.attrib for name in _OWN_LAYOUT):
        return False
    positions = []
    for name, extent in (("x", svg.inner_width), ("y", svg.inner_height),
                         ("dx", svg.inner_width), ("dy", svg.inner_height)):  # fmt: skip
        simple, value = _single(node, name, font_size, extent)
        if not simple:
            return False
        positions.append(value)
    x, y, dx, dy = positions

    from weasyprint.draw.text import draw_emojis, draw_first_line
    from weasyprint.matrix import Matrix
    from weasyprint.svg.bounding_box import extend_bounding_box
    from weasyprint.svg.text import TextBox
    from weasyprint.text.line_break import split_first_line

    style = _style(svg, node, font_size)
    layout, _, _, width, height, baseline = split_first_line(node.text, style, svg.context, inf, 0)
    # The text cursor as WeasyPrint moves it for the first letter, then by the width of
    # the whole string instead of letter after letter.
    if x:
        svg.cursor_d_position[0] = 0
    if y:
        svg.cursor_d_position[1] = 0
    svg.cursor_d_position[0] += dx or 0
    svg.cursor_d_position[1] += dy or 0
    x = svg.cursor_position[0] if x is None else x
    y = svg.cursor_position[1] if y is None else y
    svg.cursor_position = x + width, y
    x_position = x + svg.cursor_d_position[0]
    y_position = y + svg.cursor_d_position[1]
    node.text_bounding_box = extend_bounding_box(
        node.text_bounding_box,
        ((x_position, y_position - baseline), (x_position + width, y_position - baseline + height)),
    )

    svg.stream.push_state()
    fill, stroke = svg.set_graphical_state(node, font_size)
    svg.stream.begin_text()
    layout.reactivate(style)
    svg.fill_stroke(fill, stroke, text=True)
    box = TextBox(layout, style)
    box.baseline = baseline
    emojis = draw_first_line(
        svg.stream, box, "none", "none", Matrix(a=1, d=-1, e=x_position, f=y_position)
    )
    svg.stream.end_text()
    svg.stream.pop_state()
    draw_emojis(svg.stream, style, x, y, emojis)
    return True


def _style(svg: Any, node: Any, font_size: float) -> Any:
    """The text style WeasyPrint 70 gives an SVG text node (its initial values with the
    node's font family, style, weight and size)."""
    from weasyprint.css.properties import INITIAL_VALUES
    from weasyprint.svg.text import Style

    style = Style()
    style.update(INITIAL_VALUES)
    style.font_config = svg.font_config
    style["font_family"] = [
        font.strip("\"'") for font in node.get("font-family", "sans-serif").split(",")
    ]
    style["font_style"] = node.get("font-style", "normal")
    weight = node.get("font-weight", 400)
    named = {"normal": 400, "bold": 700}
    if weight in named:
        style["font_weight"] = named[weight]
    else:
        try:
            style["font_weight"] = int(weight)
        except ValueError:
            style["font_weight"] = 400
    style["font_size"] = font_size
    return style
