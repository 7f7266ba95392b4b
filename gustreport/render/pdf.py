"""Archival PDF: tagged PDF/A-3a by WeasyPrint with the case file and data files
attached, fonts embedded, and a URL fetcher that serves only ``data:`` URIs and the
packaged templates (no network, no other ``file://``).

PDF/A-3a is PDF/A-3b (fonts embedded, colour defined, XMP metadata, embedded files with
their relationship) plus a logical structure: headings, paragraphs, lists and tables
tagged, every image a Figure with alternative text, the document language set
(``<html lang>``). WeasyPrint 70 builds the structure tree from the HTML
(``pdf_tags``); the alternative text of a chart is its ``<img alt>``.
"""

from __future__ import annotations

import base64
import contextlib
import datetime as dt
import hashlib
import importlib
import sys
from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from types import ModuleType
from typing import Any
from urllib.parse import unquote, urlsplit
from xml.sax.saxutils import escape

from gustreport.case import Case
from gustreport.charts.marks import standalone_svg
from gustreport.errors import CaseError
from gustreport.render import svg_text
from gustreport.render.document import CHART_URL, templates_folder

PDF_VARIANT = "pdf/a-3a"
YAML_MIME = "application/yaml"  # RFC 9512


def weasyprint_module() -> ModuleType:
    """WeasyPrint, imported without the library look-ups that cannot succeed.

    WeasyPrint tries several names for each shared library (Pango, HarfBuzz, fontconfig,
    …), the Linux soname among them. cffi hands every name that does not load at once to
    ``ctypes.util.find_library``, which runs ``ldconfig`` and ``gcc`` (a quarter of a
    second in all) only to find nothing, since the soname that follows loads directly.
    During the import those look-ups answer "not found"; should the import then fail (a
    system where only the look-up finds a library), it is repeated with them.

    WeasyPrint also imports fontTools' subsetter (a tenth of a second), which it uses only
    where HarfBuzz cannot subset a font, and its instancer of variable fonts (with
    ``fontTools.varLib``, as long again), which the report's fonts never need; each is
    imported when WeasyPrint first uses it.
    """
    if "weasyprint" in sys.modules:
        return sys.modules["weasyprint"]
    import ctypes.util

    look_up = ctypes.util.find_library
    ctypes.util.find_library = lambda name: None
    try:
        with (
            _imported_on_first_use("fontTools.subset"),
            _imported_on_first_use("fontTools.varLib.instancer", ("instantiateVariableFont",)),
        ):
            import weasyprint
    except OSError:
        ctypes.util.find_library = look_up
        for name in [m for m in sys.modules if m.split(".")[0] == "weasyprint"]:
            del sys.modules[name]
        import weasyprint
    finally:
        ctypes.util.find_library = look_up
    return weasyprint


class _ImportedOnFirstUse(ModuleType):
    """Stands in for a module until one of its attributes is used; each function named in
    ``functions`` (which ``from module import function`` takes at once) imports the
    module when it is first called."""

    def __init__(self, name: str, functions: tuple[str, ...] = ()) -> None:
        super().__init__(name)
        for function in functions:
            setattr(self, function, self._on_call(function))

    def _on_call(self, function: str) -> Callable[..., Any]:
        def call(*args: Any, **kwargs: Any) -> Any:
            return getattr(importlib.import_module(self.__name__), function)(*args, **kwargs)

        return call

    def __getattr__(self, attr: str) -> Any:
        if attr.startswith("__"):  # the import system's questions (``__path__``, …)
            raise AttributeError(attr)
        return getattr(importlib.import_module(self.__name__), attr)


@contextlib.contextmanager
def _imported_on_first_use(name: str, functions: tuple[str, ...] = ()) -> Iterator[None]:
    """While the block imports, ``import name`` gives a stand-in that imports the real
    module when one of its attributes (or of its ``functions``) is first used; afterwards
    ``name`` imports as ever (whoever holds the stand-in keeps it)."""
    if name in sys.modules:
        yield
        return
    stand_in = _ImportedOnFirstUse(name, functions)
    sys.modules[name] = stand_in
    parent, _, child = name.rpartition(".")
    try:
        yield
    finally:
        if sys.modules.get(name) is stand_in:
            del sys.modules[name]
        package = sys.modules.get(parent)
        if package is not None and package.__dict__.get(child) is stand_in:
            delattr(package, child)


class RefusedURLError(RuntimeError):
    """The report asked for a resource the URL fetcher must not serve."""


def weasyprint_version() -> str:
    """``WeasyPrint <version>``, as the documents' identification names the renderer."""
    return f"WeasyPrint {weasyprint_module().__version__}"


def make_url_fetcher() -> Any:
    """A WeasyPrint URL fetcher that serves ``data:`` URIs and packaged templates only."""
    weasyprint = weasyprint_module()
    from weasyprint.urls import URLFetcherResponse

    root = templates_folder()

    class ReportURLFetcher(weasyprint.URLFetcher):
        refused: list[str]

        def __init__(self) -> None:
            super().__init__(
                timeout=1,
                allowed_protocols=("data", "file"),
                allow_redirects=False,
                fail_on_errors=False,
            )
            self.refused = []

        def fetch(self, url: str, headers: Any = None) -> Any:
            scheme = url.split(":", 1)[0].lower()
            if scheme == "data":
                return super().fetch(url, headers)
            if scheme == "file":
                parts = urlsplit(url)
                path = Path(unquote(parts.path)).resolve()
                if (
                    parts.netloc in ("", "localhost")
                    and path.is_relative_to(root)
                    and path.is_file()
                ):
                    return URLFetcherResponse(url, body=path.read_bytes())
            self.refused.append(url)
            raise RefusedURLError(f"the report may not load {url!r}")

    return ReportURLFetcher()


def render_archival_pdf(
    html: str,
    case: Case,
    case_bytes: bytes,
    data_files: list[tuple[bytes, str, str, str]],
    when: dt.datetime,
    *,
    revision: str | None = None,
    charts: Mapping[str, Callable[[], str]] | None = None,
    chart_sizes: Mapping[str, tuple[str, str]] | None = None,
) -> bytes:
    """Tagged PDF/A-3a of a page from the packaged templates: the case file attached as
    its source, each ``(bytes, name, description, MIME type)`` of ``data_files`` as data.

    ``charts``: ``{name: draw}`` of the page's drawn-on-demand charts (``<img src=
    "gustreport-chart:NAME">``, :func:`gustreport.render.document.chart`), each drawn when
    the layout first needs its size, or, for a chart whose size ``chart_sizes`` gives
    (``{name: (width, height)}``, the attributes of its SVG's root,
    :func:`gustreport.charts.sizes.svg_size`), when the pages are painted: so they can be
    drawn beside the layout (:mod:`gustreport.render.beside`).

    Title, author, subject and keywords come from the page's ``<title>`` and ``<meta>``
    elements; ``revision`` (the document's revision, when it has document control) is
    written to the XMP metadata as ``xmpMM:VersionID``.
    """
    weasyprint = weasyprint_module()
    svg_text.install(weasyprint)  # the charts' labels shaped as whole strings

    fetcher = make_url_fetcher()
    naive = when.astimezone(dt.UTC).replace(tzinfo=None)
    source = Path(case.source).name or f"{case.id}.yaml"
    attachments = [
        _attachment(
            case_bytes,
            source,
            f"Case file {case.id} (sha256 {case.sha256})",
            "Source",
            naive,
            fetcher,
            YAML_MIME,
        ),
        *(
            _attachment(data, name, description, "Data", naive, fetcher, mime)
            for data, name, description, mime in data_files
        ),
    ]
    # WeasyPrint looks an image up in its cache before it fetches it: the charts wait there.
    _install_chart_images(weasyprint)
    sizes = chart_sizes or {}
    cache = {
        f"{CHART_URL}{name}": _Chart(draw, sizes.get(name)) for name, draw in (charts or {}).items()
    }
    document = weasyprint.HTML(
        string=html, base_url=templates_folder().as_uri() + "/", url_fetcher=fetcher
    ).render(cache=cache)

    def finish(document: Any, pdf: Any) -> None:
        _unique_associated_files(document, pdf)
        if revision is not None:
            _xmp_version(pdf, revision)

    pdf = document.write_pdf(pdf_variant=PDF_VARIANT, attachments=attachments, finisher=finish)
    if fetcher.refused:
        raise RefusedURLError(f"the report asked for refused resources: {fetcher.refused}")
    return pdf


class _Chart:
    """A drawn-on-demand chart waiting in WeasyPrint's image cache: made an SVG image
    (:class:`_ChartImage`) by :func:`_install_chart_images` when the page names it."""

    def __init__(self, draw: Callable[[], str], size: tuple[str, str] | None = None) -> None:
        self.draw, self.size = draw, size


class _ChartImage:
    """The SVG image WeasyPrint would have made of the chart's ``data:`` URI, made when
    the layout first asks for the chart's size, or, with its ``size`` known (the
    ``width`` and ``height`` of its SVG), when it is painted."""

    def __init__(self, chart: _Chart, url: str, fetcher: Any, context: Any):
        self._draw, self._size = chart.draw, chart.size
        self._url, self._fetcher, self._context = url, fetcher, context
        self._image: Any = None

    def _svg_image(self) -> Any:
        if self._image is None:
            from xml.etree import ElementTree

            from weasyprint.images import SVGImage

            tree = ElementTree.fromstring(standalone_svg(self._draw()).encode("utf-8"))
            drawn = (tree.get("width"), tree.get("height"))
            if self._size is not None and drawn != self._size:  # laid out at another size
                raise RuntimeError(f"{self._url} drawn at {drawn}, laid out at {self._size}")
            self._image = SVGImage(tree, self._url, self._fetcher, self._context)
        return self._image

    def get_intrinsic_size(self, image_resolution: float, font_size: float) -> Any:
        if self._size is None:
            return self._svg_image().get_intrinsic_size(image_resolution, font_size)
        from weasyprint.svg.utils import size

        # as WeasyPrint's SVGImage computes it from the root's width and height
        width, height = (size(length, font_size) for length in self._size)
        return width, height, width / height

    def draw(self, stream: Any, width: float, height: float, style: Any) -> None:
        self._svg_image().draw(stream, width, height, style)


def _install_chart_images(weasyprint: ModuleType) -> None:
    """Let WeasyPrint's image look-up turn a :class:`_Chart` of its cache into an SVG
    image with the layout's context, as it makes one of a fetched SVG (once per process;
    any other image is looked up as ever)."""
    import weasyprint.document as document_module

    look_up = document_module.original_get_image_from_uri
    if getattr(look_up, "charts", False):
        return

    def get_image_from_uri(cache: Any, url_fetcher: Any, options: Any, url: str,
                           forced_mime_type: Any = None, context: Any = None,
                           orientation: Any = "from-image") -> Any:  # fmt: skip
        waiting = cache.get(url) if isinstance(cache, dict) else None
        if isinstance(waiting, _Chart):
            cache[url] = _ChartImage(waiting, url, url_fetcher, context)
        return look_up(cache, url_fetcher, options, url, forced_mime_type, context, orientation)

    get_image_from_uri.charts = True  # type: ignore[attr-defined]
    document_module.original_get_image_from_uri = get_image_from_uri


def _xmp_version(pdf: Any, revision: str) -> None:
    """Add ``xmpMM:VersionID`` (the document's revision) to the XMP packet, the one
    property of the standard XMP media-management schema PDF/A accepts for it."""
    reference = pdf.catalog.get("Metadata")
    if reference is None:
        return
    stream = pdf.objects[int(reference.split()[0])]
    packet = b"".join(stream.stream)
    entry = (
        '<rdf:Description rdf:about="" xmlns:xmpMM="http://ns.adobe.com/xap/1.0/mm/">'
        f"<xmpMM:VersionID>{escape(revision)}</xmpMM:VersionID></rdf:Description>"
    ).encode()
    stream.stream = [packet.replace(b"</rdf:RDF>", entry + b"</rdf:RDF>", 1)]


def _attachment(
    data: bytes,
    name: str,
    description: str,
    relationship: str,
    when: dt.datetime,
    fetcher: Any,
    mime: str,
) -> Any:
    """A PDF/A-3 embedded file with its MIME type (given through a ``data:`` URI)."""
    weasyprint = weasyprint_module()

    url = f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}"
    return weasyprint.Attachment(
        url=url,
        name=name,
        description=description,
        created=when,
        modified=when,
        relationship=relationship,
        url_fetcher=fetcher,
    )


def _unique_associated_files(document: Any, pdf: Any) -> None:
    """WeasyPrint 70 lists each attachment twice in the catalog's /AF; keep one of each."""
    af = pdf.catalog.get("AF")
    if af:
        seen: list[Any] = []
        for ref in af:
            if ref not in seen:
                seen.append(ref)
        af[:] = seen


def case_file_bytes(case: Case) -> bytes:
    """The case file's bytes, checked against the sha256 the results carry.

    Raises
    ------
    CaseError
        The file is gone or changed since it was read (the user's doing: run again).
    """
    try:
        data = Path(case.source).read_bytes()
    except OSError as exc:
        raise CaseError(
            f"cannot attach the case file to the PDF: {exc.strerror}", file=case.source
        ) from None
    if hashlib.sha256(data).hexdigest() != case.sha256:
        raise CaseError(
            "the case file changed while it was being run (its sha256 differs from the one "
            "read); run the case again",
            file=case.source,
        )
    return data
