"""Regimes over a speed sweep as the paper's Table 5: rows of one category, their printout, the turning points.

:func:`regime_table` groups consecutive speeds of one category (:attr:`rotorlib.regimes.Regime.category`) into rows
like the paper's Table 5, :func:`format_regime_table` prints them and :func:`onset_speeds` lists where the category
changes (the paper's turning points, e.g. 2,730 and 4,720 rev/min).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import NamedTuple

import numpy as np

from . import checks
from .errors import InputError
from .peaks import component_sort_key
from .regimes import KINDS, Regime

__all__ = ["Onset", "RegimeRow", "format_regime_table", "onset_speeds", "regime_table"]

class RegimeRow(NamedTuple):
    """One row of a regime table (the paper's Table 5).

    Attributes
    ----------
    speed_from, speed_to : float
        First and last **computed** speeds of the range (rev/min); the true boundary lies within a
        grid step.
    category : str
        See :attr:`Regime.category`.
    kinds : tuple of str
        Motion kinds met in the range, in the order of :data:`KINDS`.
    features : tuple of str
        Union of the regimes' features, ordered as in the paper
        (:func:`rotorlib.peaks.component_sort_key`).
    n_speeds : int
        Number of computed speeds in the range.
    step_rpm : float or None
        Grid step of the sweep (median spacing), the uncertainty of every boundary; None for one
        speed.
    growth_range : tuple of float or None
        For a ``"decaying"`` row, the lowest and highest growth rate (1/s) of its lines
        (:attr:`Regime.growth_rate`); None for the other rows.
    """

    speed_from: float
    speed_to: float
    category: str
    kinds: tuple[str, ...]
    features: tuple[str, ...]
    n_speeds: int
    step_rpm: float | None
    growth_range: tuple[float, float] | None = None


class Onset(NamedTuple):
    """A change of category between two consecutive computed speeds (a turning point)."""

    speed_rpm: float
    previous_rpm: float
    before: str
    after: str


def _checked(
    speeds_rpm: Sequence[float] | np.ndarray, regimes: Sequence[Regime], where: str
) -> tuple[np.ndarray, list[Regime]]:
    s = checks.speeds(speeds_rpm, where, increasing=True)
    regimes = list(regimes)
    if len(regimes) != s.size:
        raise InputError(
            f"{where}: {len(regimes)} regimes for {s.size} speeds: allowed: one per speed"
        )
    for i, r in enumerate(regimes):
        if not isinstance(r, Regime):
            raise InputError(
                f"{where}: regimes[{i}] is a {type(r).__name__}: allowed: Regime (classify)"
            )
    return s, regimes


def regime_table(
    speeds_rpm: Sequence[float] | np.ndarray, regimes: Sequence[Regime]
) -> list[RegimeRow]:
    """Group consecutive speeds of the same category into rows, as in the paper's Table 5.

    A row runs from the first to the last computed speed of its category (not midway to the next
    speed); the grid step, carried in :attr:`RegimeRow.step_rpm`, bounds where the change really
    happens.

    Examples
    --------
    >>> def reg(kind, feats):
    ...     return Regime(kind, 1 if kind == "period-1" else None, None, None, None, [], feats)
    >>> sync, whip = reg("period-1", ("2fr", "fr")), reg("quasi-periodic", ("fn1", "fr", "fr-fn1"))
    >>> for row in regime_table([2600, 2700, 2800, 2900], [sync, sync, whip, whip]):
    ...     print(row.speed_from, row.speed_to, row.category, row.features)
    2600.0 2700.0 synchronous ('fr', '2fr')
    2800.0 2900.0 fn1 ('fr', 'fn1', 'fr-fn1')
    """
    s, regs = _checked(speeds_rpm, regimes, "regime_table")
    step = float(np.median(np.diff(s))) if s.size > 1 else None
    rows: list[RegimeRow] = []
    start = 0
    cats = [r.category for r in regs]
    for i in range(1, s.size + 1):
        if i == s.size or cats[i] != cats[start]:
            group = regs[start:i]
            kinds = tuple(k for k in KINDS if any(r.kind == k for r in group))
            feats = tuple(sorted({f for r in group for f in r.features}, key=component_sort_key))
            rates = [r.growth_rate for r in group if r.growth_rate is not None]
            growth = (min(rates), max(rates)) if cats[start] == "decaying" and rates else None
            rows.append(
                RegimeRow(
                    float(s[start]), float(s[i - 1]), cats[start], kinds, feats, i - start, step,
                    growth,
                )
            )
            start = i
    return rows


def onset_speeds(
    speeds_rpm: Sequence[float] | np.ndarray, regimes: Sequence[Regime]
) -> list[Onset]:
    """Speeds where the category changes: the first computed speed of each new category.

    Examples
    --------
    >>> def reg(kind, feats):
    ...     return Regime(kind, None, None, None, None, [], feats)
    >>> sync, whip = reg("period-1", ("fr",)), reg("quasi-periodic", ("fn1", "fr"))
    >>> onset_speeds([2700, 2730, 3250, 3260], [sync, whip, whip, sync])
    [Onset(speed_rpm=2730.0, previous_rpm=2700.0, before='synchronous', after='fn1'),
     Onset(speed_rpm=3260.0, previous_rpm=3250.0, before='fn1', after='synchronous')]
    """
    s, regs = _checked(speeds_rpm, regimes, "onset_speeds")
    cats = [r.category for r in regs]
    return [
        Onset(float(s[i]), float(s[i - 1]), cats[i - 1], cats[i])
        for i in range(1, s.size)
        if cats[i] != cats[i - 1]
    ]


def format_regime_table(rows: Sequence[RegimeRow]) -> str:
    """Aligned plain-text table of :func:`regime_table` rows, speeds rounded to integer rev/min.

    Features are listed as in the paper (``fr, fn1, 2fr, fr-fn1``), followed for a ``"decaying"``
    row by its lines' growth rates; the last line states the boundary convention and the grid step.

    Examples
    --------
    >>> whip = ("fr", "fn1", "2fr", "fr-fn1")
    >>> rows = [RegimeRow(600.0, 2720.0, "synchronous", ("period-1",), ("fr", "2fr"), 213, 10.0),
    ...         RegimeRow(2730.0, 3250.0, "fn1", ("quasi-periodic",), whip, 53, 10.0)]
    >>> print(format_regime_table(rows))
    speed (rev/min)  category     kinds           frequency features
     600 - 2720      synchronous  period-1        fr, 2fr
    2730 - 3250      fn1          quasi-periodic  fr, fn1, 2fr, fr-fn1
    ranges run from the first to the last computed speed; grid step 10 rev/min
    >>> dying = RegimeRow(3300.0, 3400.0, "decaying", ("quasi-periodic",), ("fr", "fn1"), 2, 100.0, (-1.2, -0.9))
    >>> print(format_regime_table([dying]).splitlines()[1])
    3300 - 3400      decaying  quasi-periodic  fr, fn1; decaying at -1.2 to -0.9 1/s
    """
    if isinstance(rows, RegimeRow | str | Mapping) or not isinstance(rows, Iterable):
        raise InputError(f"format_regime_table: rows = {rows!r:.60}: allowed: a list of RegimeRow "
                         "(Sweep.regime_table)")
    rows = list(rows)
    for i, r in enumerate(rows):
        if not isinstance(r, RegimeRow):
            raise InputError(
                f"format_regime_table: rows[{i}] is a {type(r).__name__}: allowed: RegimeRow"
            )
    lo = [str(round(r.speed_from)) for r in rows]
    hi = [str(round(r.speed_to)) for r in rows]
    w_lo = max([0] + [len(v) for v in lo])
    w_hi = max([0] + [len(v) for v in hi])
    def feats(r: RegimeRow) -> str:
        text = ", ".join(r.features)
        if r.growth_range is not None:
            low, high = r.growth_range
            text += f"; decaying at {low:.2g} 1/s" if low == high else f"; decaying at {low:.2g} to {high:.2g} 1/s"
        return text

    cells = [
        (f"{a:>{w_lo}} - {b:>{w_hi}}", r.category, ", ".join(r.kinds), feats(r))
        for a, b, r in zip(lo, hi, rows, strict=True)
    ]
    head = ("speed (rev/min)", "category", "kinds", "frequency features")
    widths = [max([len(head[k])] + [len(c[k]) for c in cells]) for k in range(3)]

    def line(c: tuple[str, str, str, str]) -> str:
        return "  ".join([c[k].ljust(widths[k]) for k in range(3)] + [c[3]]).rstrip()

    out = [line(head)] + [line(c) for c in cells]
    steps = {r.step_rpm for r in rows if r.step_rpm is not None}
    if steps:
        step = steps.pop()
        out.append(
            f"ranges run from the first to the last computed speed; grid step {step:g} rev/min"
        )
    else:
        out.append("ranges run from the first to the last computed speed")
    return "\n".join(out)
