"""WeasyPrint is imported without the library look-ups that cannot succeed: no
``ldconfig`` or ``gcc`` is spawned (checked in a fresh interpreter)."""

from __future__ import annotations

import subprocess
import sys

import pytest

from tests.conftest import missing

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


def test_the_variable_font_instancer_is_imported_when_weasyprint_first_calls_it():
    """WeasyPrint's ``from fontTools.varLib.instancer import instantiateVariableFont``
    takes a function that imports fontTools.varLib (a tenth of a second) on its first
    call, and then calls the real one (here on an empty font, which has no variation
    axes: fontTools' own refusal)."""
    code = (
        "import sys\n"
        "from gustreport.render.pdf import weasyprint_module\n"
        "weasyprint_module()\n"
        "import weasyprint.pdf.fonts as fonts\n"
        "before = [m for m in sys.modules if m.startswith('fontTools.varLib')]\n"
        "from fontTools.ttLib import TTFont\n"
        "try:\n"
        "    fonts.instantiateVariableFont(TTFont(), {})\n"
        "except ValueError as error:\n"
        "    raised = str(error)\n"
        "print(before, 'fontTools.varLib.instancer' in sys.modules, raised)\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], check=True, capture_output=True, text=True
    ).stdout.strip()
    assert out == "[] True Missing required table fvar"


def test_weasyprint_finds_harfbuzz_subset_to_subset_the_fonts():
    """WeasyPrint subsets the PDF's fonts with HarfBuzz-Subset (a tenth of the time of
    its fontTools fallback, which it warns a later version will drop); make test installs
    libharfbuzz-subset0 (scripts/system-packages.sh). The import under our library look-
    ups finds it by its soname."""
    from gustreport.render.pdf import weasyprint_module

    weasyprint_module()
    from weasyprint.text.ffi import harfbuzz_subset

    if harfbuzz_subset is None:
        missing("HarfBuzz-Subset", "apt-get install libharfbuzz-subset0")
