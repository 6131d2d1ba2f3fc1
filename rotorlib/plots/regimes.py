"""The paper's Table 5 as a chart: bands of speed coloured by regime category, one row per source."""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from typing import Any, NamedTuple

import matplotlib.pyplot as plt  # noqa: F401 - the doctests close their figures with it
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from ..errors import InputError
from ..regime_tables import RegimeRow
from ..regimes import CATEGORIES, Regime
from ..sweeps import Sweep
from .house import (
    FAILED_LABEL,
    FAILED_STYLE,
    SPEED_LABEL,
    category_colour,
    check_legend,
    place_legend,
    styled,
    subplots,
)

__all__ = ["plot_regime_bands"]


class _Band(NamedTuple):
    lo: float
    hi: float
    category: str


def _sweep_bands(sw: Sweep) -> list[_Band]:
    """Bands of a sweep from the category of each speed: cells end midway between swept speeds.

    Drawn from :meth:`~rotorlib.sweeps.Sweep.regimes` rather than ``regime_table()``, whose rows are
    grouped after the failed speeds are dropped and so run across them.
    """
    order = np.argsort(sw.speeds_rpm)
    grid = sw.speeds_rpm[order]
    regs = sw.regimes() if sw.ok.any() else [None] * len(grid)
    cats = [None if regs[i] is None else regs[i].category for i in order]
    edges = np.concatenate([[grid[0]], 0.5 * (grid[1:] + grid[:-1]), [grid[-1]]])
    bands, start = [], 0
    for i in range(1, len(grid) + 1):
        if i == len(grid) or cats[i] != cats[start]:
            if cats[start] is not None:
                lo, hi = float(edges[start]), float(edges[i])
                if lo == hi:  # a sweep of one speed
                    lo, hi = lo - max(0.005 * lo, 0.5), hi + max(0.005 * hi, 0.5)
                bands.append(_Band(lo, hi, cats[start]))
            start = i
    return bands


def _bands_of(value: Any, label: str, where: str) -> tuple[list[_Band], np.ndarray]:
    """Speed bands of one row of the chart, and the failed speeds (a Sweep's) to mark on it."""
    if isinstance(value, Sweep):
        return _sweep_bands(value), value.speeds_rpm[~value.ok]
    rows = list(value)
    if not rows:
        raise InputError(f"{where}: {label!r} has no rows: allowed: RegimeRow rows, Table 5 rows or a Sweep")
    # a Sweep's regime_table() gives failed stretches rows of their own: marked, not banded
    failed = [x for r in rows if isinstance(r, RegimeRow) and r.category == "failed"
              for x in dict.fromkeys((float(r.speed_from), float(r.speed_to)))]
    rows = [r for r in rows if not (isinstance(r, RegimeRow) and r.category == "failed")]
    bands = []
    table = [r for r in rows if isinstance(r, RegimeRow)]
    for k, r in enumerate(rows):
        if isinstance(r, RegimeRow):
            lo, hi, cat = float(r.speed_from), float(r.speed_to), r.category
        elif isinstance(r, Mapping):
            try:
                lo, hi, cat = float(r["speed_from_rpm"]), float(r["speed_to_rpm"]), r["category"]
            except (KeyError, TypeError, ValueError):
                raise InputError(f"{where}: {label!r} row {k} lacks speed_from_rpm, speed_to_rpm or category: "
                                 "allowed: rows of rotorlib.paper.data.table5") from None
        else:
            raise InputError(f"{where}: {label!r} row {k} is a {type(r).__name__}: allowed: RegimeRow or a Table 5 "
                             "dict")
        if not Regime.is_category(cat):
            raise InputError(f"{where}: {label!r} row {k} has category {cat!r}: allowed: one of {CATEGORIES}, "
                             "'decaying' or a mode label such as 'mode 1 FW'")
        if not (np.isfinite(lo) and np.isfinite(hi) and lo <= hi):
            raise InputError(f"{where}: {label!r} row {k} runs from {lo:g} to {hi:g} rev/min: allowed: from <= to")
        bands.append(_Band(lo, hi, cat))
    if table:  # computed rows end at computed speeds: the change lies within a step, drawn midway
        steps = [r.step_rpm for r in table if r.step_rpm]
        step = float(np.median(steps)) if steps else 0.01 * max(b.hi for b in bands)
        order = sorted(range(len(bands)), key=lambda k: bands[k].lo)
        lo = {k: bands[k].lo for k in order}
        hi = {k: bands[k].hi for k in order}
        for k, j in itertools.pairwise(order):
            gap = bands[j].lo - bands[k].hi
            if gap <= 1.5 * step:  # neighbouring computed speeds: meet midway
                hi[k] = lo[j] = bands[k].hi + 0.5 * gap
            else:  # a gap (failed or unswept speeds): half a step into it from each side
                hi[k], lo[j] = bands[k].hi + 0.5 * step, bands[j].lo - 0.5 * step
        for k in order:
            if lo[k] == hi[k]:  # a single speed at an end of the table
                lo[k], hi[k] = lo[k] - 0.5 * step, hi[k] + 0.5 * step
            if isinstance(rows[k], RegimeRow):
                bands[k] = _Band(lo[k], hi[k], bands[k].category)
    return bands, np.array(failed)


@styled
def plot_regime_bands(
    rows_by_label: Mapping[str, Sweep | Sequence[RegimeRow | Mapping[str, Any]]],
    ax: Axes | None = None,
    *,
    speed_range: Sequence[float] | None = None,
    height: float = 0.7,
    title: str | None = None,
    legend: str | None = "outside",
) -> Figure:
    """The paper's Table 5 as a chart: one band of speed ranges per label, coloured by category.

    Parameters
    ----------
    rows_by_label
        Label -> rows, drawn top to bottom in the mapping's order, e.g. ``{"LC1 experiment":
        table5(1, "experiment"), "LC1 paper simulation": table5(1, "simulation"), "LC1 rotorlib LMM":
        sweep.regime_table()}``. Rows are :class:`~rotorlib.regime_tables.RegimeRow` or dicts with
        ``speed_from_rpm``, ``speed_to_rpm``, ``category`` (:func:`rotorlib.paper.data.table5`); a
        :class:`~rotorlib.sweeps.Sweep` stands for its ``regime_table()`` and has its failed speeds
        marked.
    ax, legend
        As in :func:`plot_campbell`.
    speed_range
        ``(low, high)`` rev/min shown (default: everything).
    height
        Band height (rows are 1 apart).
    title
        Axes title.

    Notes
    -----
    A Table 5 row spans its printed speeds. A RegimeRow runs from its first to its last *computed*
    speed; the change to the next row lies somewhere between two computed speeds, so neighbouring rows
    meet midway between their end speeds (across a gap wider than 1.5 grid steps each reaches half a
    step into it). A Sweep is drawn from the category of each of its speeds
    (:meth:`~rotorlib.sweeps.Sweep.regimes`), cells ending midway between swept speeds, so that a failed
    speed keeps a blank cell of its own (its ``regime_table()`` rows run across failed speeds).
    Speeds no row covers (the paper's loading condition 1 above 15,000 rev/min, a failed speed) stay blank;
    failed speeds carry a cross. The legend names the categories (and failed speeds) in sight within
    ``speed_range`` only.

    Examples
    --------
    >>> from rotorlib.paper.data import table5
    >>> rows = {"LC1 experiment": table5(1, "experiment"), "LC1 paper simulation": table5(1, "simulation")}
    >>> fig = plot_regime_bands(rows)
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), [t.get_text() for t in ax.get_yticklabels()]
    ('speed (rev/min)', ['LC1 experiment', 'LC1 paper simulation'])
    >>> [t.get_text() for t in ax.get_legend().get_texts()]
    ['synchronous', 'fn1']
    >>> plt.close(fig)
    """
    where = "plot_regime_bands"
    check_legend(legend)
    if not isinstance(rows_by_label, Mapping) or not rows_by_label:
        raise InputError(f"{where}: rows_by_label must be a non-empty mapping label -> rows: allowed: e.g. "
                         "{'LC1 paper simulation': table5(1, 'simulation')}")
    charts = [(str(label), *_bands_of(value, str(label), where)) for label, value in rows_by_label.items()]
    lo, hi = _shown(speed_range, where)
    n = len(charts)
    if ax is None:
        fig, ax = subplots(figsize=(7.5, 0.5 * n + 1.4))
    else:
        fig = ax.figure
    used: set[str] = set()
    any_failed = False
    # the paper's categories in their order, then "decaying" and the mode labels of naming by modes
    named = sorted({b.category for _, bands, _ in charts for b in bands} - {*CATEGORIES, "decaying"})
    categories = [*CATEGORIES, "decaying", *named]
    for r, (_, bands, failed) in enumerate(charts):
        for cat in categories:
            spans = [(b.lo, b.hi - b.lo) for b in bands if b.category == cat]
            if spans:
                ax.broken_barh(spans, (r - height / 2, height), facecolors=category_colour(cat), edgecolor="white",
                               linewidth=0.6)
                if any(a + w > lo and a < hi for a, w in spans):  # the legend names what is in sight only
                    used.add(cat)
        if len(failed):
            any_failed = any_failed or bool(((failed >= lo) & (failed <= hi)).any())
            ax.plot(failed, np.full(len(failed), r), zorder=5, **FAILED_STYLE)
    ax.set_axisbelow(True)
    ax.set_yticks(range(n), [label for label, _, _ in charts])
    ax.set_ylim(n - 0.5, -0.5)
    ax.grid(axis="y", visible=False)
    ax.tick_params(axis="y", length=0)
    if speed_range is not None:
        ax.set_xlim(lo, hi)
    ax.set_xlabel(SPEED_LABEL)
    handles = [Patch(facecolor=category_colour(c), label=c) for c in categories if c in used]
    if any_failed:
        handles.append(Line2D([], [], label=FAILED_LABEL, **FAILED_STYLE))
    place_legend(ax, handles, legend)
    if title:
        ax.set_title(title)
    return fig



def _shown(speed_range: Sequence[float] | None, where: str) -> tuple[float, float]:
    """The speeds in sight: ``speed_range`` checked, or everything."""
    if speed_range is None:
        return -np.inf, np.inf
    try:
        lo, hi = (float(v) for v in speed_range)
    except (TypeError, ValueError):
        raise InputError(f"{where}: speed_range = {speed_range!r}: allowed: (low, high) in rev/min") from None
    if not lo < hi:
        raise InputError(f"{where}: speed_range = {speed_range!r}: allowed: low < high")
    return lo, hi
