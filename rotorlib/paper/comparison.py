"""Score the agreement of two regime tables over a speed range (ours against the paper's Table 5).

A regime table is a list of speed ranges, each with a category (``"synchronous"``, ``"fn1"``, ``"fn2"``,
``"fn1+fn2"``, ``"other"``). Our rows (:class:`rotorlib.regime_tables.RegimeRow`) run from the first to the last
computed speed of a category; each is taken to cover half a grid step beyond its ends, so that consecutive rows tile the
speed axis. The paper's rows (``rotorlib.paper.data.table5``) are intervals as printed.

The score is the fraction of the speed range, in rev/min, where both tables state a category and the categories
are equal; speeds where either table is silent (the paper's LC1 simulation stops at 15,000 rev/min) are left out
of the denominator and reported as such. A second, coarser score only asks whether both tables agree on *stable*
(synchronous) or not.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..regime_tables import RegimeRow

__all__ = ["Agreement", "agreement", "intervals"]


def intervals(rows: Iterable[RegimeRow | Mapping]) -> list[tuple[float, float, str]]:
    """``(from_rpm, to_rpm, category)`` of each row, ours (grid rows, widened by half a step) or the paper's.

    Examples
    --------
    >>> intervals([{"speed_from_rpm": 600, "speed_to_rpm": 2730, "category": "synchronous"}])
    [(600.0, 2730.0, 'synchronous')]
    >>> intervals([RegimeRow(600.0, 2600.0, "synchronous", ("period-1",), ("fr",), 21, 100.0)])
    [(550.0, 2650.0, 'synchronous')]
    """
    out = []
    for r in rows:
        if isinstance(r, RegimeRow):
            half = (r.step_rpm or 0.0) / 2
            out.append((float(r.speed_from) - half, float(r.speed_to) + half, r.category))
        elif isinstance(r, Mapping) and {"speed_from_rpm", "speed_to_rpm", "category"} <= set(r):
            out.append((float(r["speed_from_rpm"]), float(r["speed_to_rpm"]), str(r["category"])))
        else:
            raise InputError(f"intervals: row {r!r}: allowed: a RegimeRow or a mapping with speed_from_rpm, "
                             "speed_to_rpm and category")
    return out


@dataclass
class Agreement:
    """Result of :func:`agreement`.

    Attributes
    ----------
    score : float
        Matching fraction of the compared speeds (categories equal).
    stability_score : float
        Matching fraction when only "synchronous" or not is compared.
    compared_rpm : float
        Extent of the speed range where both tables state a category.
    span_rpm : tuple of float
        The range asked for.
    mismatches : list of tuple
        ``(from_rpm, to_rpm, ours, reference)`` for each contiguous stretch where the categories differ.
    """

    score: float
    stability_score: float
    compared_rpm: float
    span_rpm: tuple[float, float]
    mismatches: list[tuple[float, float, str, str]]


def _labels(iv: list[tuple[float, float, str]], grid: np.ndarray) -> np.ndarray:
    lab = np.full(grid.shape, "", dtype=object)
    for lo, hi, cat in iv:
        lab[(grid >= lo) & (grid <= hi)] = cat
    return lab


def agreement(ours: Iterable[RegimeRow | Mapping], reference: Iterable[RegimeRow | Mapping],
              span_rpm: tuple[float, float] = (600.0, 16000.0), resolution_rpm: float = 1.0) -> Agreement:
    """Fraction of ``span_rpm`` where two regime tables give the same category.

    The tables are sampled every ``resolution_rpm`` (1 rev/min: far finer than any table's rows), at the midpoints
    of those cells.

    Examples
    --------
    >>> ref = [{"speed_from_rpm": 600, "speed_to_rpm": 2700, "category": "synchronous"},
    ...        {"speed_from_rpm": 2700, "speed_to_rpm": 4000, "category": "fn1"}]
    >>> ours = [{"speed_from_rpm": 600, "speed_to_rpm": 3000, "category": "synchronous"},
    ...         {"speed_from_rpm": 3000, "speed_to_rpm": 4000, "category": "fn1"}]
    >>> a = agreement(ours, ref, span_rpm=(600, 4000))
    >>> round(a.score, 4), a.mismatches
    (0.9118, [(2700.0, 3000.0, 'synchronous', 'fn1')])
    """
    lo, hi = map(float, span_rpm)
    if not (np.isfinite(lo) and np.isfinite(hi) and 0 <= lo < hi) or not resolution_rpm > 0:
        raise InputError(f"agreement: span_rpm = {span_rpm!r}, resolution_rpm = {resolution_rpm!r}: allowed: "
                         "0 <= low < high and a resolution > 0")
    edges = np.arange(lo, hi + resolution_rpm / 2, resolution_rpm)
    grid = 0.5 * (edges[:-1] + edges[1:])
    a, b = _labels(intervals(ours), grid), _labels(intervals(reference), grid)
    both = (a != "") & (b != "")
    if not both.any():
        raise InputError(f"agreement: the two tables share no speed in {span_rpm}: allowed: overlapping tables")
    same = both & (a == b)
    stable_same = both & ((a == "synchronous") == (b == "synchronous"))
    mismatches = []
    diff = both & ~same
    i = 0
    while i < len(grid):
        if diff[i]:
            j = i
            while j + 1 < len(grid) and diff[j + 1] and a[j + 1] == a[i] and b[j + 1] == b[i]:
                j += 1
            mismatches.append((float(edges[i]), float(edges[j + 1]), str(a[i]), str(b[i])))
            i = j + 1
        else:
            i += 1
    n = int(both.sum())
    return Agreement(
        score=float(same.sum()) / n,
        stability_score=float(stable_same.sum()) / n,
        compared_rpm=n * resolution_rpm,
        span_rpm=(lo, hi),
        mismatches=mismatches,
    )
