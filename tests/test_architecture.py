"""The package is layered: each stage imports only the stages below it, the core imports
no edge library, and the test tree mirrors the package (docs/architecture.md)."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

import gustreport

PACKAGE = Path(gustreport.__file__).parent
TESTS = Path(__file__).parent

LAYERS = ("core", "regulations", "case", "analysis", "output", "charts", "render", "commands")
"""The stages, lowest first: a module may import its own stage and the ones before it."""

SHARED = {"errors", "version"}
"""Top-level modules every stage above the core may import."""

FORBIDDEN_IN_CORE = {"yaml", "pint", "jinja2", "matplotlib", "weasyprint", "pydantic", "pandas",
                     "ambiance", "pyarrow", "tqdm", "dask", "distributed"}  # fmt: skip


def imported_modules(path: Path) -> set[str]:
    """Every module named by an import statement of ``path`` (also inside functions)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    names = set()
    for n in ast.walk(tree):
        if isinstance(n, ast.Import):
            names |= {a.name for a in n.names}
        elif isinstance(n, ast.ImportFrom) and n.module and n.level == 0:
            names.add(n.module)
            names |= {f"{n.module}.{a.name}" for a in n.names}
    return names


def stage_of(module: str) -> str | None:
    """The stage a ``gustreport.*`` module belongs to (None for the package itself)."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else None


def package_modules() -> list[Path]:
    return sorted(p for p in PACKAGE.rglob("*.py") if "templates" not in p.parts)


def test_every_stage_is_a_known_layer():
    stages = {p.name for p in PACKAGE.iterdir() if p.is_dir() and (p / "__init__.py").exists()}
    assert stages - {"templates"} == set(LAYERS)
    top = {p.stem for p in PACKAGE.glob("*.py")}
    assert top == SHARED | {"__init__", "__main__"}


def upward_imports(path: Path, rel: Path) -> list[str]:
    """The imports of ``path`` (at ``rel`` in the package) that reach a later stage, or
    that a core module makes of anything outside the core."""
    problems = []
    own = LAYERS.index(rel.parts[0])
    for module in imported_modules(path):
        if not module.startswith("gustreport."):
            continue
        stage = stage_of(module)
        if stage in SHARED or stage == "templates":
            if own == 0:
                problems.append(f"{rel}: the core imports {module}")
            continue
        if stage in LAYERS and LAYERS.index(stage) > own:
            problems.append(f"{rel} ({rel.parts[0]}) imports {module} ({stage})")
    return problems


def test_no_stage_imports_a_later_stage():
    """Every stage, not only the core: each module of each stage against LAYERS."""
    problems = []
    checked = set()
    for path in package_modules():
        rel = path.relative_to(PACKAGE)
        if len(rel.parts) == 1:
            continue  # __init__ (lazy entry points), __main__, errors, version
        checked.add(rel.parts[0])
        problems += upward_imports(path, rel)
    assert not problems, "\n".join(problems)
    assert checked == set(LAYERS)


def test_no_relative_imports():
    """The layer check reads absolute imports; a relative one (``from ..render import``)
    would pass it unseen, so there are none."""
    relative = []
    for path in package_modules():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        relative += [f"{path.relative_to(PACKAGE)}:{n.lineno}" for n in ast.walk(tree)
                     if isinstance(n, ast.ImportFrom) and n.level > 0]  # fmt: skip
    assert not relative, relative


@pytest.mark.parametrize(
    ("stage", "line", "found"),
    [
        ("output", "from gustreport.render.pdf import render_archival_pdf", True),
        ("case", "import gustreport.analysis.single", True),
        ("charts", "def f():\n    from gustreport.commands import cli", True),
        ("core", "from gustreport.errors import CaseError", True),
        ("render", "from gustreport.charts.case import report_figures", False),
        ("analysis", "from gustreport.case.model import Case", False),
    ],
)
def test_the_layer_check_finds_an_upward_import(tmp_path, stage, line, found):
    """The check itself can fail: a module importing a later stage (at the top or inside
    a function) is reported, one importing an earlier stage is not."""
    module = tmp_path / "probe.py"
    module.write_text(line + "\n", encoding="utf-8")
    assert bool(upward_imports(module, Path(stage, "probe.py"))) is found


def module_of(path: Path) -> str:
    """``gustreport.render.pdf`` for ``gustreport/render/pdf.py`` (a package: its name)."""
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def import_graph() -> dict[str, set[str]]:
    """module -> the gustreport modules it imports, at module level or inside functions
    (``from a import b`` names the module ``a.b`` where b is one, else ``a``)."""
    modules = {module_of(p): p for p in package_modules()}
    graph: dict[str, set[str]] = {}
    for name, path in modules.items():
        targets = set()
        for n in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(n, ast.Import):
                targets |= {a.name for a in n.names if a.name in modules}
            elif isinstance(n, ast.ImportFrom) and n.module in modules and n.level == 0:
                subs = {f"{n.module}.{a.name}" for a in n.names} & modules.keys()
                targets |= subs
                if len(subs) < len(n.names):
                    targets.add(n.module)
        graph[name] = targets - {name, "gustreport"}  # the package's lazy re-exports
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The import cycles of ``graph`` (each once, as the path that closes it)."""
    found, state = [], dict.fromkeys(graph, 0)  # 0 new, 1 on the path, 2 done

    def visit(node: str, path: list[str]) -> None:
        state[node] = 1
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                found.append([*path[path.index(nxt) :], nxt])
            elif state.get(nxt) == 0:
                visit(nxt, [*path, nxt])
        state[node] = 2

    for node in sorted(graph):
        if state[node] == 0:
            visit(node, [node])
    return found


def test_no_import_cycle():
    """docs/architecture.md says so: no module needs, even inside a function, a module
    that needs it back (render/document and render/pdf once did)."""
    assert cycles(import_graph()) == []


def test_the_cycle_check_finds_a_cycle():
    graph = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}
    assert cycles(graph) == [["a", "b", "c", "a"]]
    assert cycles({"a": {"b"}, "b": set()}) == []


def test_shared_modules_import_no_stage():
    for name in SHARED:
        inner = {m for m in imported_modules(PACKAGE / f"{name}.py") if m.startswith("gustreport")}
        assert inner <= {f"gustreport.{s}" for s in SHARED} | set(), (name, inner)


def test_core_modules_import_only_numerics():
    for path in sorted((PACKAGE / "core").rglob("*.py")):
        roots = {m.split(".")[0] for m in imported_modules(path)}
        assert not roots & FORBIDDEN_IN_CORE, (path.name, roots & FORBIDDEN_IN_CORE)
        inner = {m for m in imported_modules(path) if m.startswith("gustreport")}
        assert all(m.startswith("gustreport.core") for m in inner), (path.name, inner)


def test_importing_the_core_loads_no_edge_library():
    code = (
        "import sys, gustreport.core.responses, gustreport.core.discrete, "
        "gustreport.core.design, gustreport.core.mission, gustreport.core.spectra, "
        "gustreport.core.verification;"
        f"print(sorted(set(m.split('.')[0] for m in sys.modules) & {FORBIDDEN_IN_CORE!r}))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout
    assert out.strip() == "[]"


def test_the_test_tree_mirrors_the_package():
    """Tests of a stage live in tests/<stage>/; only cross-cutting tests stay at the top."""
    folders = {p.name for p in TESTS.iterdir() if p.is_dir() and (p / "__init__.py").exists()}
    assert set(LAYERS) <= folders
    top = {p.name for p in TESTS.glob("test_*.py")}
    assert top <= {"test_architecture.py", "test_packaging.py", "test_readme.py"}, top


def test_public_entry_points():
    assert callable(gustreport.load_case) and callable(gustreport.analyze)
    assert gustreport.response_integrals(0.03, 20.0, 0.3, 10.0).shape == (4,)
    assert issubclass(gustreport.CaseError, ValueError)


def test_the_tree_passes_ruff():
    """`make lint` as part of the suite: CI runs `make test` only."""
    for args in (["check", "."], ["format", "--check", "."]):
        done = subprocess.run([sys.executable, "-m", "ruff", *args], cwd=PACKAGE.parent,
                              capture_output=True, text=True, check=False)  # fmt: skip
        assert done.returncode == 0, done.stdout + done.stderr
