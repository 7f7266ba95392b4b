"""A normal (non-editable) install works: the sdist and the wheel carry the templates, the
style sheet and the regulation data, and the installed command writes a report (HTML and
PDF) and an envelope from a folder that is not the checkout.

The fresh virtual environment gets gustreport from the wheel only; its dependencies come
from the test environment through a path entry (no download), and the test checks that
``gustreport`` itself is imported from the fresh environment, not from the checkout.
"""

from __future__ import annotations

import os
import subprocess
import sys
import sysconfig
import tarfile
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PACKAGED = (
    "gustreport/templates/report.html.j2",
    "gustreport/templates/base.html.j2",
    "gustreport/templates/envelope.html.j2",
    "gustreport/templates/index.html.j2",
    "gustreport/templates/report.css",
    "gustreport/charts/gustreport.mplstyle",
    "gustreport/regulations/far23.yaml",
    "gustreport/regulations/far25-appendix-g.yaml",
)


@pytest.fixture(scope="module")
def dist(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """sdist and wheel built the standard way (the wheel from the sdist)."""
    out = tmp_path_factory.mktemp("dist")
    subprocess.run(
        [sys.executable, "-m", "build", "--outdir", str(out), str(ROOT)],
        check=True,
        capture_output=True,
        text=True,
    )
    (sdist,) = out.glob("*.tar.gz")
    (wheel,) = out.glob("*.whl")
    return {"sdist": sdist, "wheel": wheel}


def test_the_wheel_carries_templates_style_and_data(dist: dict[str, Path]) -> None:
    names = set(zipfile.ZipFile(dist["wheel"]).namelist())
    missing = [p for p in PACKAGED if p not in names]
    assert not missing, missing
    assert not any(n.startswith(("tests/", "cases/", "templates/")) for n in names)


def test_the_sdist_carries_the_templates(dist: dict[str, Path]) -> None:
    with tarfile.open(dist["sdist"]) as sdist:
        names = {n.split("/", 1)[1] for n in sdist.getnames() if "/" in n}
    for path in ("templates/report.html.j2", "templates/report.css", "templates/index.html.j2",
                 "gustreport/charts/gustreport.mplstyle", "LICENSE", "README.md"):  # fmt: skip
        assert path in names, path


def test_the_wheel_requires_every_library_the_package_imports(dist: dict[str, Path]) -> None:
    """The installed-command test borrows the test environment's libraries, so it cannot
    see a missing dependency: every third-party module gustreport imports must be a
    Requires-Dist of the wheel (the Dask scheduler's under its extra)."""
    import ast
    import importlib.metadata
    import re

    with zipfile.ZipFile(dist["wheel"]) as wheel:
        (name,) = [n for n in wheel.namelist() if n.endswith(".dist-info/METADATA")]
        metadata = wheel.read(name).decode()

    def normal(project: str) -> str:
        return re.sub(r"[-_.]+", "-", project).lower()

    required, extras = set(), set()
    for line in metadata.splitlines():
        if line.startswith("Requires-Dist:"):
            project = normal(re.split(r"[\s;<>=!~\[(]", line.split(":", 1)[1].strip())[0])
            (extras if "extra ==" in line else required).add(project)
    roots = set()
    for path in (ROOT / "gustreport").rglob("*.py"):
        for n in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(n, ast.Import):
                roots |= {a.name.split(".")[0] for a in n.names}
            elif isinstance(n, ast.ImportFrom) and n.module and n.level == 0:
                roots.add(n.module.split(".")[0])
    roots -= set(sys.stdlib_module_names) | {"gustreport"}
    providers = importlib.metadata.packages_distributions()
    undeclared = {
        root: providers.get(root)
        for root in sorted(roots)
        if not {normal(d) for d in providers.get(root, [])} & (required | extras)
    }
    assert undeclared == {}
    assert "distributed" in extras and "distributed" not in required  # optional: --scheduler


def test_pyproject_names_every_package() -> None:
    import tomllib

    listed = set(
        tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"]
    )
    found = {
        ".".join(p.parent.relative_to(ROOT).parts)
        for p in (ROOT / "gustreport").rglob("__init__.py")
    }
    assert listed == found | {"gustreport.templates"}


@pytest.fixture(scope="module")
def installed(dist: dict[str, Path], tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A fresh venv with the wheel installed (not editable); returns its bin folder."""
    venv = tmp_path_factory.mktemp("venv")
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    bin_dir = venv / "bin"
    subprocess.run(
        [str(bin_dir / "python"), "-m", "pip", "install", "--quiet", "--no-deps", "--no-index",
         str(dist["wheel"])],
        check=True,
    )  # fmt: skip
    code = "import sysconfig; print(sysconfig.get_paths()['purelib'])"
    purelib = subprocess.run(
        [str(bin_dir / "python"), "-c", code], check=True, capture_output=True, text=True
    ).stdout.strip()
    # The test environment's libraries after the fresh ones (its editable gustreport is
    # a .pth hook of its own site folder, which a plain path entry does not run).
    Path(purelib, "test-dependencies.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    return bin_dir


def _run(bin_dir: Path, cwd: Path, *args: str) -> subprocess.CompletedProcess[str]:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    env["SOURCE_DATE_EPOCH"] = "1765000000"
    return subprocess.run(
        [str(bin_dir / "gustreport"), *args], cwd=cwd, env=env, capture_output=True, text=True
    )


def test_installed_command_writes_reports_from_another_folder(
    installed: Path, tmp_path: Path
) -> None:
    clean = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    where = subprocess.run(
        [str(installed / "python"), "-c", "import gustreport; print(gustreport.__file__)"],
        cwd=tmp_path, env=clean, check=True, capture_output=True, text=True,
    ).stdout  # fmt: skip
    assert str(installed.parent) in where and str(ROOT) not in where, where
    case = tmp_path / "case.yaml"
    case.write_bytes((ROOT / "cases" / "light-twin-dive.yaml").read_bytes())
    proc = _run(installed, tmp_path, "run", "case.yaml", "--out", "reports")
    assert proc.returncode == 0, proc.stderr
    folder = tmp_path / "reports" / "light-twin-dive"
    assert (folder / "report.pdf").read_bytes().startswith(b"%PDF")
    assert "<svg" in (folder / "report.html").read_text(encoding="utf-8")
    proc = _run(installed, tmp_path, "envelope", "case.yaml", "--out", "reports")
    assert proc.returncode == 0, proc.stderr
    assert (folder / "envelope.pdf").read_bytes().startswith(b"%PDF")
    assert (folder / "envelope.csv").read_text().count("\n") == 378 + 1


# --------------------------------------------------------------------------------------
# The system packages `make test` needs: Debian's poppler-utils, chromium and
# libharfbuzz-subset0 (found through a stand-in ldconfig here). The README
# says so, and scripts/system-packages.sh (run by `make test`) installs them or says how.
# --------------------------------------------------------------------------------------

SCRIPT = ROOT / "scripts" / "system-packages.sh"


def _run_without_tools(tmp_path: Path, **env: str) -> subprocess.CompletedProcess[str]:
    """The script on a PATH without pdftotext, chromium, sudo or apt-get, as a non-root
    user (a stand-in ``id`` prints 1000), where ldconfig knows no HarfBuzz-Subset."""
    fake = tmp_path / "bin"
    fake.mkdir()
    (fake / "id").write_text("#!/bin/bash\necho 1000\n")
    (fake / "ldconfig").write_text("#!/bin/bash\necho 'libc.so.6 => /lib/libc.so.6'\n")
    (fake / "ldconfig").chmod(0o755)
    (fake / "id").chmod(0o755)
    bash = "/bin/bash"
    return subprocess.run([bash, str(SCRIPT)], capture_output=True, text=True, check=False,
                          env={"PATH": str(fake), **env})  # fmt: skip


def test_readme_names_the_system_packages_next_to_make_test():
    text = (ROOT / "README.md").read_text()
    head = text[: text.index("## What it computes")]
    assert "make test" in head and "`poppler-utils`" in head and "`chromium`" in head
    assert "`libharfbuzz-subset0`" in head
    assert "apt-get install poppler-utils chromium libharfbuzz-subset0" in head


def test_make_test_runs_the_script():
    makefile = (ROOT / "Makefile").read_text()
    assert "test: $(VENV)/.installed-test system-packages" in makefile
    assert "scripts/system-packages.sh" in makefile
    assert os.access(SCRIPT, os.X_OK)


def test_missing_packages_are_named_with_the_command_to_install_them(tmp_path):
    done = _run_without_tools(tmp_path)
    assert done.returncode == 0  # a developer can still run the rest of the suite
    missing = "poppler-utils chromium libharfbuzz-subset0"
    assert f"missing Debian packages for the tests: {missing}" in done.stderr
    assert f"sudo apt-get install {missing}" in done.stderr


def test_missing_packages_fail_under_ci(tmp_path):
    done = _run_without_tools(tmp_path, CI="true")
    assert done.returncode == 1
    assert "poppler-utils chromium" in done.stderr


def test_nothing_to_do_when_the_tools_are_there(tmp_path):
    fake = tmp_path / "bin"
    fake.mkdir()
    for tool in ("pdftotext", "chromium"):
        (fake / tool).write_text("#!/bin/bash\n")
        (fake / tool).chmod(0o755)
    library = "libharfbuzz-subset.so.0 (libc6,x86-64) => /lib/libharfbuzz-subset.so.0"
    (fake / "ldconfig").write_text(f"#!/bin/bash\necho '{library}'\n")
    (fake / "ldconfig").chmod(0o755)
    done = subprocess.run(["/bin/bash", str(SCRIPT)], capture_output=True, text=True,
                          check=False, env={"PATH": str(fake)})  # fmt: skip
    assert (done.returncode, done.stdout, done.stderr) == (0, "", "")


# --------------------------------------------------------------------------------------
# A green CI means every test ran: a skip for a missing tool fails under CI=true
# --------------------------------------------------------------------------------------


def test_a_missing_tool_skips_here_and_fails_under_ci(monkeypatch):
    from tests import conftest

    monkeypatch.setenv("PATH", "/nonexistent")
    monkeypatch.delenv("CI", raising=False)
    with pytest.raises(pytest.skip.Exception, match="pdftotext is not installed"):
        conftest.need_tool("pdftotext", "poppler-utils")
    with pytest.raises(pytest.skip.Exception):
        conftest.need_chromium()
    with pytest.raises(pytest.skip.Exception, match="no_such_package"):
        conftest.need_module("no_such_package.sub")
    monkeypatch.setenv("CI", "true")
    calls = (
        lambda: conftest.need_tool("pdftotext", "poppler-utils"),
        conftest.need_chromium,
        lambda: conftest.need_module("no_such_package"),
    )
    for call in calls:
        with pytest.raises(pytest.fail.Exception, match="CI=true"):
            call()


def test_every_skip_for_a_missing_tool_goes_through_the_conftest_helpers():
    """No test skips on its own (``pytest.skip``, ``pytest.importorskip``,
    ``pytest.xfail``, ``@pytest.mark.skip``): each goes through ``tests/conftest.py``'s
    ``missing``, which fails under CI=true. A ``skipif`` on the platform (not a missing
    tool) is allowed."""
    import ast

    banned = {"skip", "importorskip", "xfail"}
    offenders = []
    for path in sorted((ROOT / "tests").rglob("*.py")):
        if path.name == "conftest.py":
            continue
        tree = ast.parse(path.read_text(encoding="utf-8"))
        exceptions = {id(n.value) for n in ast.walk(tree)
                      if isinstance(n, ast.Attribute) and n.attr == "Exception"}  # fmt: skip
        for node in ast.walk(tree):
            if not isinstance(node, ast.Attribute) or node.attr not in banned:
                continue
            if id(node) in exceptions:  # pytest.skip.Exception: catching, not skipping
                continue
            base = node.value
            named = isinstance(base, ast.Name) and base.id == "pytest"
            marked = isinstance(base, ast.Attribute) and base.attr == "mark"
            if named or (marked and node.attr == "skip"):
                offenders.append(f"{path.relative_to(ROOT)}:{node.lineno}")
    assert not offenders, offenders
