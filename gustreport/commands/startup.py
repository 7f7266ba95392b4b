"""What the command-line process defers: parts of libraries that are imported with the
ones gustreport uses but that no command uses.

Only the program's own process does this (:func:`gustreport.commands.cli.main` without
arguments, as ``gustreport`` and ``python -m gustreport`` call it); a program that
imports gustreport as a library gets its libraries as they come.
"""

from __future__ import annotations

import importlib.util
import sys
import warnings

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
    and matplotlib without its 3D projection (the reports draw none)."""
    _numpy_submodules_on_first_use(NUMPY_SUBMODULES_ON_FIRST_USE)
    _without_3d_projection()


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
