"""What a run does not load: scipy.optimize (ambiance imports it at its top; a case with
an altitude never needs it), and pint builds its registry from its cache folder.
Each check runs in a fresh interpreter, since the test process has loaded everything."""

from __future__ import annotations

import subprocess
import sys

from tests.conftest import CASES


def _python(code: str) -> str:
    return subprocess.run(
        [sys.executable, "-c", code], check=True, capture_output=True, text=True
    ).stdout.strip()


def test_a_case_with_an_altitude_runs_without_scipy_optimize():
    out = _python(
        "import sys\n"
        "from gustreport import analyze, load_case\n"
        f"r = analyze(load_case({str(CASES / 'paper-sample.yaml')!r}))\n"
        "print('scipy.optimize' in sys.modules, round(r.longitudinal.A_bar_g_per_mps, 5))\n"
    )
    assert out == "False 0.0808"


def test_an_altitude_from_a_density_still_uses_ambiances_newton_iteration():
    """The stand-in loads scipy.optimize when ambiance needs it: ISA at 0.675 kg/m³ is
    5792.9 m (as the density of ISA at that altitude shows)."""
    out = _python(
        "import sys\n"
        "from gustreport.case.atmosphere import isa_density, isa_pressure_altitude\n"
        "h = isa_pressure_altitude(0.675)\n"
        "print('scipy.optimize' in sys.modules, round(h, 1), round(isa_density(h), 6))\n"
    )
    assert out == "True 5792.9 0.675"


def test_a_case_in_the_usual_unit_texts_is_read_without_pint():
    out = _python(
        "import sys\n"
        "from gustreport import analyze, load_case\n"
        f"r = analyze(load_case({str(CASES / 'utility-single-us.yaml')!r}))\n"
        f"r = analyze(load_case({str(CASES / 'paper-sample.yaml')!r}))\n"
        "print('pint' in sys.modules, round(r.longitudinal.A_bar_g_per_mps, 5))\n"
    )
    assert out == "False 0.0808"


def test_a_unit_text_outside_the_table_is_read_by_pint():
    out = _python(
        "import sys\n"
        "from gustreport.case.units import LENGTH, parse_quantity\n"
        "print(parse_quantity('36 inch', LENGTH), 'pint' in sys.modules)\n"
    )
    assert out == "0.9144 True"
