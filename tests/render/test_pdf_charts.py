"""Charts in the PDF's image cache (render/pdf.py): a chart whose size is known is
placed by that size, exactly as WeasyPrint would place its drawn SVG, and drawn only
when painted; a drawing that declares another size is refused."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest

from gustreport.render.pdf import _Chart, _ChartImage

SVG = '<svg width="482.4pt" height="172.8pt" viewBox="0 0 482.4 172.8"><path d="M0 0"/></svg>'


def _svg_image(svg: str):
    from weasyprint.images import SVGImage

    return SVGImage(ET.fromstring(svg.encode()), "gustreport-chart:x", None, None)


def test_a_chart_of_known_size_is_placed_as_its_svg_without_being_drawn():
    drawn = []
    chart = _Chart(lambda: drawn.append(1) or SVG, ("482.4pt", "172.8pt"))
    image = _ChartImage(chart, "gustreport-chart:x", None, None)
    for font_size in (12.0, 9.5):
        expected = _svg_image(SVG).get_intrinsic_size(96, font_size)
        assert image.get_intrinsic_size(96, font_size) == expected
    assert expected[:2] == (482.4 * 4 / 3, 172.8 * 4 / 3)  # 1 pt = 4/3 CSS px
    assert drawn == []  # placed, not drawn


def test_a_chart_of_unknown_size_is_drawn_for_its_size():
    drawn = []
    image = _ChartImage(_Chart(lambda: drawn.append(1) or SVG), "gustreport-chart:x", None, None)
    assert image.get_intrinsic_size(96, 12.0) == _svg_image(SVG).get_intrinsic_size(96, 12.0)
    assert drawn == [1]


def test_a_drawing_of_another_size_than_its_place_is_refused():
    chart = _Chart(lambda: SVG, ("482.4pt", "200pt"))
    image = _ChartImage(chart, "gustreport-chart:x", None, None)
    image.get_intrinsic_size(96, 12.0)
    with pytest.raises(RuntimeError, match=r"drawn at .*172\.8pt.* laid out at .*200pt"):
        image.draw(None, 1.0, 1.0, None)
