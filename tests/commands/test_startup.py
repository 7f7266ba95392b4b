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


def _forks_of(tmp_path, *options: str) -> list[str]:
    """The last line printed by ``gustreport run`` of the sample with ``options``, run as
    the program (``main()``) in a fresh interpreter that records each fork of
    render/beside.py, each plan handed to a child and each figure received from it."""
    code = (
        "import os, sys\n"
        f"sys.argv = ['gustreport', 'run', {str(CASES / 'paper-sample.yaml')!r}, *{options!r},"
        f" '--quiet', '--out', {str(tmp_path)!r}]\n"
        "from gustreport.render import beside\n"
        "forks, handed, received = [], [], []\n"
        "fork, hand_over, receive = os.fork, beside.Drawings._hand_over, beside.Drawings._receive\n"
        "def forked():\n"
        "    pid = fork()\n"
        "    if pid:\n"
        "        mods = sys.modules\n"
        "        forks.append(('matplotlib' in mods, 'gustreport.analysis' in mods))\n"
        "    return pid\n"
        "def hand(self, *args):\n"
        "    handed.append(args[0])\n"
        "    hand_over(self, *args)\n"
        "def got(self):\n"
        "    receive(self)\n"
        "    received.append(len(self.drawn))\n"
        "beside.os.fork = forked\n"
        "beside.Drawings._hand_over, beside.Drawings._receive = hand, got\n"
        "from gustreport.commands.cli import main\n"
        "status = main()\n"
        "print(status, forks, len(handed), max(received, default=0), 'matplotlib' in sys.modules)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done.stdout.splitlines()[-1]


def test_a_report_run_draws_its_charts_in_a_child_and_never_imports_matplotlib(tmp_path):
    """``gustreport run`` of one case (HTML and PDF) forks one child at its start, before
    it imports matplotlib or the analysis (render/beside.py, ``start``); it hands the
    child the plan of the report's six charts, which the child sends back, while the
    main process lays out the PDF; the main process itself never imports matplotlib."""
    assert _forks_of(tmp_path) == "0 [(False, False)] 1 6 False"
    assert (tmp_path / "paper-sample" / "report.pdf").read_bytes().startswith(b"%PDF")


def test_a_results_only_run_forks_no_child(tmp_path):
    """``--no-pdf`` draws no chart: no child is forked for them."""
    assert _forks_of(tmp_path, "--no-pdf") == "0 [] 0 0 False"
    assert (tmp_path / "paper-sample" / "results.yaml").is_file()


def test_a_report_drawn_on_two_cores_is_byte_for_byte_the_one_drawn_on_one(tmp_path, monkeypatch):
    """The files of ``gustreport run`` (charts drawn in a child) are those of a run in
    this process (``main(argv)``: no child, each chart drawn when the page needs it),
    with the same SOURCE_DATE_EPOCH; a case with the tuned gust and a V-n diagram too."""
    import os

    from gustreport.commands.cli import main

    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1765000000")
    for case in ("paper-sample.yaml", "utility-single-us.yaml"):
        one, two = tmp_path / f"one-{case}", tmp_path / f"two-{case}"
        assert main(["run", str(CASES / case), "--quiet", "--out", str(one)]) == 0
        done = subprocess.run(
            [sys.executable, "-m", "gustreport", "run", str(CASES / case), "--quiet",
             "--out", str(two)],
            capture_output=True, text=True, env={**os.environ},
        )  # fmt: skip
        assert done.returncode == 0, done.stderr
        (folder,) = [p.name for p in one.iterdir() if p.is_dir()]
        for name in ("report.pdf", "report.html", "results.yaml"):
            assert (one / folder / name).read_bytes() == (two / folder / name).read_bytes(), name
