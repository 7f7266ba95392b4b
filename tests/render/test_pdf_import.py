"""WeasyPrint is imported without the library look-ups that cannot succeed: no
``ldconfig`` or ``gcc`` is spawned (checked in a fresh interpreter)."""

from __future__ import annotations

import subprocess
import sys

import pytest

CODE = """
import subprocess
spawned = []
class Recording(subprocess.Popen):
    def __init__(self, args, *a, **k):
        spawned.append(args)
        super().__init__(args, *a, **k)
subprocess.Popen = Recording
from gustreport.render.pdf import weasyprint_module
weasyprint = weasyprint_module()
print(len(spawned), weasyprint.__version__.split(".")[0])
"""


def test_weasyprint_import_spawns_no_process():
    out = subprocess.run(
        [sys.executable, "-c", CODE], check=True, capture_output=True, text=True
    ).stdout.strip()
    assert out == "0 70"


@pytest.mark.skipif(sys.platform != "linux", reason="ctypes spawns ldconfig/gcc on Linux")
def test_a_plain_import_would_spawn_the_look_ups():
    """The check can fail: WeasyPrint's own import runs ldconfig (or gcc) on Linux."""
    plain = CODE.replace(
        "from gustreport.render.pdf import weasyprint_module\nweasyprint = weasyprint_module()",
        "import weasyprint",
    )
    out = subprocess.run(
        [sys.executable, "-c", plain], check=True, capture_output=True, text=True
    ).stdout.strip()
    assert int(out.split()[0]) > 0


def test_fonttools_subsetter_is_imported_when_weasyprint_first_uses_it():
    """WeasyPrint subsets with HarfBuzz; fontTools' subsetter (its fall-back) is loaded
    only when used, and then it is the real one."""
    code = (
        "import sys\n"
        "from gustreport.render.pdf import weasyprint_module\n"
        "weasyprint_module()\n"
        "import weasyprint.pdf.fonts as fonts\n"
        "before = 'fontTools.subset' in sys.modules\n"
        "options = fonts.subset.Options(hinting=False)\n"
        "import fontTools.subset\n"
        "print(before, type(options) is fontTools.subset.Options, options.hinting)\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], check=True, capture_output=True, text=True
    ).stdout.strip()
    assert out == "False True False"
