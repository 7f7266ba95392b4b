"""The software version, in one place (pyproject reads it; results and reports record it)."""

__version__ = "0.2.0"
