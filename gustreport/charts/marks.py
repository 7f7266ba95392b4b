"""Marks shared by the chart writer and the pages that hold its charts, without
matplotlib: the SVG namespace, and the invisible marks around a subscript."""

SVG_NAMESPACE = "http://www.w3.org/2000/svg"

SUB_OPEN, SUB_CLOSE = "\u2061", "\u2064"
"""Invisible, zero-width marks around a subscript in a chart's text; the SVG writer
(:mod:`gustreport.charts.svg`) sets the text between them as a lowered, smaller
``<tspan>``. matplotlib's mathtext would do it too, but its parser costs a tenth of a
second to build and it writes one element per glyph, which the PDF renderer then lays
out one by one."""
