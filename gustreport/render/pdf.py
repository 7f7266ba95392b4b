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
from collections.abc import Iterator
from pathlib import Path
from types import ModuleType
from typing import Any
from urllib.parse import unquote, urlsplit
from xml.sax.saxutils import escape

from gustreport.case import Case
from gustreport.errors import CaseError
from gustreport.render import svg_text
from gustreport.render.document import templates_folder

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
    where HarfBuzz cannot subset a font; it is imported when WeasyPrint first uses it.
    """
    if "weasyprint" in sys.modules:
        return sys.modules["weasyprint"]
    import ctypes.util

    look_up = ctypes.util.find_library
    ctypes.util.find_library = lambda name: None
    try:
        with _imported_on_first_use("fontTools.subset"):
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
    """Stands in for a module until one of its attributes is used."""

    def __getattr__(self, attr: str) -> Any:
        return getattr(importlib.import_module(self.__name__), attr)


@contextlib.contextmanager
def _imported_on_first_use(name: str) -> Iterator[None]:
    """While the block imports, ``import name`` gives a stand-in that imports the real
    module when one of its attributes is first used; afterwards ``name`` imports as ever
    (whoever holds the stand-in keeps it)."""
    if name in sys.modules:
        yield
        return
    stand_in = _ImportedOnFirstUse(name)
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
) -> bytes:
    """Tagged PDF/A-3a of a page from the packaged templates: the case file attached as
    its source, each ``(bytes, name, description, MIME type)`` of ``data_files`` as data.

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
    document = weasyprint.HTML(
        string=html, base_url=templates_folder().as_uri() + "/", url_fetcher=fetcher
    ).render()

    def finish(document: Any, pdf: Any) -> None:
        _unique_associated_files(document, pdf)
        if revision is not None:
            _xmp_version(pdf, revision)

    pdf = document.write_pdf(pdf_variant=PDF_VARIANT, attachments=attachments, finisher=finish)
    if fetcher.refused:
        raise RefusedURLError(f"the report asked for refused resources: {fetcher.refused}")
    return pdf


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
