"""The command-line process defers what no command uses (commands/startup.py): numpy's
submodules that scipy's import touches load on first use, matplotlib comes without its
3D projection and without the property tables of its docstrings. Each check runs the
program's own entry point in a fresh interpreter."""

from __future__ import annotations

import subprocess
import sys

from tests.conftest import CASES


def test_a_run_leaves_numpys_unused_submodules_unloaded_and_they_load_when_used(tmp_path):
    code = (
        "import sys\n"
        f"sys.argv = ['gustreport', 'run', {str(CASES / 'paper-sample.yaml')!r}, '--no-pdf',"
        f" '--quiet', '--out', {str(tmp_path)!r}]\n"
        "from gustreport.commands.cli import main\n"
        "status = main()\n"
        "import matplotlib.figure\n"
        "ran = [m for m in ('numpy.f2py.crackfortran', 'numpy.testing._private.utils',"
        " 'mpl_toolkits.mplot3d.axes3d') if m in sys.modules]\n"
        "import matplotlib.artist, matplotlib.lines\n"
        "line = matplotlib.lines.Line2D([0, 1], [0, 1])\n"
        "line.set(linewidth=2.5, color='red')\n"
        "tables = (matplotlib.artist.kwdoc(line), line.get_linewidth())\n"
        "import numpy\n"
        "numpy.testing.assert_equal(numpy.polynomial.Polynomial([1, 2])(3.0), 7.0)\n"
        "print(status, 'scipy.special' in sys.modules, ran, tables,\n"
        "      'numpy.testing._private.utils' in sys.modules)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[-1] == "0 True [] ('', 2.5) True"
    assert done.stderr == ""  # no warning about the 3D projection
    assert (tmp_path / "paper-sample" / "results.yaml").is_file()
