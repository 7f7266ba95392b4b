"""The documents' Jinja2 environment (render/document.py): templates compiled once and
kept in the user's cache directory, checked against their source, and a cache that
cannot be read or written never fails a page."""

from __future__ import annotations

import jinja2
import pytest

from gustreport.render import document

CONTEXT = {"x": "<b>"}


@pytest.fixture
def cache_home(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    return tmp_path / "cache" / "gustreport"


def _compile_refused(monkeypatch) -> None:
    def refuse(self, *args, **kwargs):
        raise AssertionError("compiled although the cache holds it")

    monkeypatch.setattr(jinja2.Environment, "compile", refuse)


def test_templates_are_compiled_once_and_then_read_from_the_cache(cache_home, monkeypatch):
    assert document.template_cache_folder().parent == cache_home
    first = document.environment().get_template("report.html.j2")
    cached = sorted(document.template_cache_folder().iterdir())
    assert cached, "nothing was kept"
    _compile_refused(monkeypatch)
    again = document.environment().get_template("report.html.j2")  # no compile
    assert again.filename == first.filename


def test_a_changed_template_is_compiled_afresh(cache_home, tmp_path, monkeypatch):
    folder = tmp_path / "templates"
    folder.mkdir()
    (folder / "t.j2").write_text("one {{ x }}", encoding="utf-8")
    monkeypatch.setattr(document, "templates_folder", lambda: folder)
    assert document.environment().get_template("t.j2").render(CONTEXT) == "one &lt;b&gt;"
    (folder / "t.j2").write_text("two {{ x }}", encoding="utf-8")
    assert document.environment().get_template("t.j2").render(CONTEXT) == "two &lt;b&gt;"


def test_a_damaged_cache_file_is_compiled_over(cache_home):
    expected = document.environment().get_template("report.html.j2").filename
    for path in document.template_cache_folder().iterdir():
        path.write_bytes(b"j2\x00 damaged")
    assert document.environment().get_template("report.html.j2").filename == expected


def test_a_cache_that_cannot_be_written_is_left_alone(cache_home):
    cache_home.parent.mkdir(parents=True)
    cache_home.write_text("a file where the cache folder would be", encoding="utf-8")
    template = document.environment().get_template("report.html.j2")
    assert template.filename.endswith("report.html.j2")
    assert cache_home.is_file()
