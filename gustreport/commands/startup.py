"""What the command-line process defers: parts of libraries that are imported with the
ones gustreport uses but that no command uses.

Only the program's own process does this (:func:`gustreport.commands.cli.main` without
arguments, as ``gustreport`` and ``python -m gustreport`` call it); a program that
imports gustreport as a library gets its libraries as they come.
"""

from __future__ import annotations

import importlib.abc
import importlib.util
import sys
import warnings
from collections.abc import Callable
from types import ModuleType
from typing import Any

NUMPY_SUBMODULES_ON_FIRST_USE = (
    "f2py",
    "testing",
    "ma",
    "random",
    "polynomial",
    "fft",
    "ctypeslib",
)
"""numpy's submodules that scipy's array-API layer touches when any of scipy's
subpackages is imported (``from numpy import *`` loads every submodule numpy lists):
a tenth of a second, numpy.f2py alone half of it. Each is loaded when one of its
attributes is first used (matplotlib uses numpy.ma, for example); until then it is a
module that has not run yet."""


def defer_unused_imports() -> None:
    """numpy's submodules of :data:`NUMPY_SUBMODULES_ON_FIRST_USE` loaded on first use,
    matplotlib without its 3D projection (the reports draw none) and without the
    property tables of its ``set()`` docstrings."""
    _numpy_submodules_on_first_use(NUMPY_SUBMODULES_ON_FIRST_USE)
    _without_3d_projection()
    _after_import("matplotlib.artist", _without_property_tables)


def _numpy_submodules_on_first_use(names: tuple[str, ...]) -> None:
    import numpy

    for name in names:
        full = f"numpy.{name}"
        if full in sys.modules:
            continue
        spec = importlib.util.find_spec(full)
        if spec is None or spec.loader is None:
            continue
        spec.loader = importlib.util.LazyLoader(spec.loader)
        module = importlib.util.module_from_spec(spec)
        sys.modules[full] = module
        spec.loader.exec_module(module)
        # as the import system does: the parent holds it (numpy's own __getattr__,
        # which imports it, is then not asked)
        setattr(numpy, name, module)


def _without_3d_projection() -> None:
    """matplotlib registers its 3D axes when it imports its projections (mpl_toolkits'
    mplot3d, 0.03 s); with the module marked absent it warns and goes on without them."""
    if "matplotlib.projections" in sys.modules or "mpl_toolkits.mplot3d" in sys.modules:
        return
    sys.modules["mpl_toolkits.mplot3d"] = None  # type: ignore[assignment]
    warnings.filterwarnings("ignore", message="Unable to import Axes3D", category=UserWarning)


def _without_property_tables(artist: ModuleType) -> None:
    """matplotlib writes, for every class of artist it defines, a table of all its
    properties into the docstring of its ``set()`` (a quarter of matplotlib's import
    time): help texts, which a command never shows. The tables are left empty."""
    artist.kwdoc = lambda artist: ""  # type: ignore[attr-defined]


class _AfterImport(importlib.abc.MetaPathFinder):
    """Runs ``then(module)`` once the module ``name`` has been executed (imported)."""

    def __init__(self, name: str, then: Callable[[ModuleType], None]) -> None:
        self.name, self.then = name, then

    def find_spec(self, fullname: str, path: Any, target: Any = None) -> Any:
        if fullname != self.name:
            return None
        sys.meta_path.remove(self)  # once; and the real finders find the module
        spec = importlib.util.find_spec(fullname)
        if spec is None or spec.loader is None:
            return spec
        loader, then = spec.loader, self.then

        class _Then(importlib.abc.Loader):
            def create_module(self, spec: Any) -> Any:
                return loader.create_module(spec)

            def exec_module(self, module: ModuleType) -> None:
                # the module's own loader again (source, reloads), then the change
                module.__loader__ = module.__spec__.loader = loader
                loader.exec_module(module)
                then(module)

        spec.loader = _Then()
        return spec


def _after_import(name: str, then: Callable[[ModuleType], None]) -> None:
    if name in sys.modules:
        return
    sys.meta_path.insert(0, _AfterImport(name, then))
