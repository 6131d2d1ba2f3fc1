"""Where things live: one module for every path the library, notebooks and tools use.

Environment variables, read once when this module is imported:

- ``ROTORLIB_CACHE``: the cache folder (default ``<repo>/.cache``; :mod:`rotorlib.cache`). If it cannot be created or
  written, rotorlib warns once (:class:`rotorlib.errors.CacheWarning`) and computes without it.
- ``ROTORLIB_NO_CACHE``: any value but empty or ``0`` turns the cache off: nothing is read from it or written to it,
  as if every cached function were called with ``cache=False`` (:data:`NO_CACHE`).
- ``ROTORLIB_FIGURES``: the figure folder (default ``<repo>/figures``).
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["CACHE", "DATA", "FIGURES", "NOTEBOOKS", "NO_CACHE", "PAPER_DATA", "REPO"]

REPO = Path(__file__).resolve().parent.parent
DATA = REPO / "data"
PAPER_DATA = DATA / "paper"
NOTEBOOKS = REPO / "notebooks"
FIGURES = Path(os.environ.get("ROTORLIB_FIGURES", REPO / "figures"))
CACHE = Path(os.environ.get("ROTORLIB_CACHE", REPO / ".cache"))
NO_CACHE = os.environ.get("ROTORLIB_NO_CACHE", "") not in ("", "0")
