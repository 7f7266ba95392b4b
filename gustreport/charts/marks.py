"""Marks shared by the chart writer and the pages that hold its charts, without
matplotlib: the SVG namespace (:func:`standalone_svg`), and the invisible marks around a
subscript."""

SVG_NAMESPACE = "http://www.w3.org/2000/svg"


def standalone_svg(svg: str) -> str:
    """An inline chart's SVG as a document of its own: the namespace declared (a name, not
    a fetch), as an ``.svg`` file or an image of the PDF needs it."""
    return svg.replace("<svg ", f'<svg xmlns="{SVG_NAMESPACE}" ', 1)


SUB_OPEN, SUB_CLOSE = "\u2061", "\u2064"
"""Invisible, zero-width marks around a subscript in a chart's text; the SVG writer
(:mod:`gustreport.charts.svg`) sets the text between them as a lowered, smaller
``<tspan>``. matplotlib's mathtext would do it too, but its parser costs a tenth of a
second to build and it writes one element per glyph, which the PDF renderer then lays
out one by one."""
