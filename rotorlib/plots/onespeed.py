"""One speed of a sweep or a time history: waveform, orbit, Poincaré map, and orbits over Poincaré maps.

Every function takes a :class:`~rotorlib.record.SpeedRecord` (:meth:`rotorlib.sweeps.Sweep.record`), a
:class:`~rotorlib.newmark.TimeResult` or a ``(sweep, speed_rpm)`` pair naming a swept speed; displacements in µm.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import matplotlib.pyplot as plt  # noqa: F401 - the doctests close their figures with it
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from ..errors import InputError
from ..newmark import TimeResult
from ..record import SpeedRecord
from ..regimes import Regime
from ..sweeps import Sweep
from ..units import DISPLACEMENT_UNIT, UM_PER_M
from .house import MODE_COLOURS, TIME_LABEL, check_legend, mode_colour, new_axes, place_legend, styled, subplots

__all__ = ["as_record", "plot_orbit", "plot_orbits_and_poincare", "plot_poincare", "plot_waveform"]

Source = SpeedRecord | TimeResult | tuple[Sweep, float]


def as_record(source: Source, where: str) -> SpeedRecord:
    """The record a one-speed figure draws: a SpeedRecord as it is, a TimeResult's or a swept speed's."""
    if isinstance(source, SpeedRecord):
        return source
    if isinstance(source, TimeResult):
        return source.record()
    if isinstance(source, tuple | list) and len(source) == 2 and isinstance(source[0], Sweep):
        return source[0].record(source[1])
    if isinstance(source, Sweep):
        raise InputError(f"{where}: got a whole Sweep: allowed: a SpeedRecord (sweep.record(speed_rpm)), a "
                         "(sweep, speed_rpm) pair or a TimeResult")
    raise InputError(f"{where}: got {type(source).__name__}: allowed: a SpeedRecord, a TimeResult or a "
                     "(sweep, speed_rpm) pair")


@styled
def plot_waveform(
    source: Source,
    dof: str | Sequence[str] | None = None,
    revolutions: int | None = 10,
    ax: Axes | None = None,
    *,
    keyphasor: bool = True,
    title: str | None = None,
    legend: str | None = "inside",
) -> Figure:
    """Vibration waveform: displacement (µm) against time (s) over the last revolutions recorded.

    The paper's Figs. 13, 16, 20a, 23a.

    Parameters
    ----------
    source
        A :class:`~rotorlib.newmark.TimeResult`, or a ``(sweep, speed_rpm)`` pair naming a swept speed.
    dof
        A recorded DOF or several (overlaid); default the journal's y for a sweep, the first y
        recorded for a TimeResult.
    revolutions
        How many of the last recorded revolutions (steady state) to draw; None: all.
    ax, legend
        As in :func:`plot_campbell`.
    keyphasor
        Mark the once-per-revolution samples (shaft angle 0: the Poincaré samples).
    title
        Default: the speed.

    Examples
    --------
    >>> from rotorlib.examples import example_sweep
    >>> fig = plot_waveform((example_sweep(), 5000), revolutions=5)
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), ax.get_ylabel(), ax.get_title()
    ('time (s)', 'displacement y5 (µm)', '5,000 rev/min, last 5 revolutions')
    >>> plt.close(fig)
    """
    where = "plot_waveform"
    check_legend(legend)
    run = as_record(source, where)
    if dof is None:
        dofs = [run.default_dof]
    elif isinstance(dof, str):
        dofs = [dof]
    else:
        dofs = list(dof)
        if not dofs:
            raise InputError(f"{where}: dof = []: allowed: a recorded DOF or several ({', '.join(run.dofs)})")
    for d in dofs:
        run.dof(d, where)
    window = run.last_revolutions(revolutions, where)
    n_rev = (window.stop - window.start) // run.steps_per_rev
    fig, ax = new_axes(ax)
    t = run.t[window]
    for k, d in enumerate(dofs):
        y = run.signal(d)[window] * UM_PER_M
        ax.plot(t, y, "-", lw=1.0, color=mode_colour(k + 1), label=d)
        if keyphasor:
            ax.plot(t[:: run.steps_per_rev], y[:: run.steps_per_rev], "o", ms=3, color="k", zorder=4,
                    label="once per revolution" if k == len(dofs) - 1 else None)
    ax.set_xlim(t[0], t[-1])
    ax.set_xlabel(TIME_LABEL)
    ax.set_ylabel(f"displacement {dofs[0]} ({DISPLACEMENT_UNIT})" if len(dofs) == 1
                  else f"displacement ({DISPLACEMENT_UNIT})")
    if len(dofs) > 1 or keyphasor:
        handles, _ = ax.get_legend_handles_labels()
        place_legend(ax, handles if len(dofs) > 1 else handles[1:], legend)
    ax.set_title(title if title is not None else f"{run.speed_rpm:,.0f} rev/min, last {n_rev} revolutions")
    return fig


def _clearance_radius(run: SpeedRecord, node: int, clearance: bool | float, where: str) -> float | None:
    if clearance is False or clearance is None:
        return None
    if clearance is True:
        if run.clearance is None or run.journal_node != node:
            raise InputError(f"{where}: clearance=True needs the journal of a sweep (node {run.journal_node}): "
                             "allowed: False, or the clearance in m")
        return run.clearance
    try:
        c = float(clearance)
    except (TypeError, ValueError):
        c = float("nan")
    if not (np.isfinite(c) and c > 0):
        raise InputError(f"{where}: clearance = {clearance!r}: allowed: True, False or a radius in m > 0")
    return c


@styled
def plot_orbit(
    source: Source,
    node: int | None = None,
    revolutions: int | None = None,
    ax: Axes | None = None,
    *,
    clearance: bool | float = False,
    poincare: bool = True,
    start: bool = True,
    title: str | None = None,
    legend: str | None = "inside",
) -> Figure:
    """Orbit of one node: y against x (µm), equal scales, over the last revolutions recorded.

    The paper's Figs. 14a, 17a, 21, 24. Displacements are absolute (static sag included), so a
    journal orbit sits where it does in its bearing.

    Parameters
    ----------
    source
        A :class:`~rotorlib.newmark.TimeResult`, or a ``(sweep, speed_rpm)`` pair.
    node
        Node whose ``x<node>`` and ``y<node>`` were recorded; default the journal.
    revolutions
        The last revolutions drawn; None: all recorded.
    ax, legend
        As in :func:`plot_campbell`.
    clearance
        Draw the clearance circle around the bearing centre: True for the journal of a sweep (its
        clearance), a radius in m, or False.
    poincare
        Mark the once-per-revolution points (shaft angle 0).
    start
        Mark the first point drawn.
    title
        Default: the speed.

    Examples
    --------
    >>> from rotorlib.examples import example_sweep
    >>> fig = plot_orbit((example_sweep(), 5000), clearance=True)
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), ax.get_ylabel(), ax.get_aspect()
    ('x5 (µm)', 'y5 (µm)', 1.0)
    >>> [t.get_text() for t in ax.get_legend().get_texts()]
    ['once per revolution', 'start', 'clearance circle, c = 300 µm']
    >>> plt.close(fig)
    """
    where = "plot_orbit"
    check_legend(legend)
    run = as_record(source, where)
    xd, yd, node = run.xy(node, where)
    radius = _clearance_radius(run, node, clearance, where)
    window = run.last_revolutions(revolutions, where)
    x, y = run.signal(xd)[window] * UM_PER_M, run.signal(yd)[window] * UM_PER_M
    fig, ax = new_axes(ax)
    ax.plot(x, y, "-", lw=0.8, color=MODE_COLOURS[0])
    if poincare:
        p = run.poincare(node, revolutions) * UM_PER_M
        ax.plot(p[:, 0], p[:, 1], "o", ms=3, color=MODE_COLOURS[1], zorder=4, label="once per revolution")
    if start:
        ax.plot([x[0]], [y[0]], "s", ms=6, mfc="none", mec="k", mew=1.2, zorder=5, label="start")
    if radius is not None:
        r = radius * UM_PER_M
        ax.add_patch(Circle((0, 0), r, fill=False, ls="--", lw=1.0, color="0.4",
                            label=f"clearance circle, c = {r:.3g} {DISPLACEMENT_UNIT}"))
        ax.plot([0], [0], "+", color="0.4", ms=8)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(f"{xd} ({DISPLACEMENT_UNIT})")
    ax.set_ylabel(f"{yd} ({DISPLACEMENT_UNIT})")
    handles, _ = ax.get_legend_handles_labels()
    if handles:
        place_legend(ax, handles, legend)
    ax.set_title(title if title is not None else f"{run.speed_rpm:,.0f} rev/min")
    return fig


@styled
def plot_poincare(
    source: Source,
    node: int | None = None,
    revolutions: int | None = None,
    ax: Axes | None = None,
    *,
    min_span: float = 0.05,
    title: str | None = None,
) -> Figure:
    """Poincaré map: the once-per-revolution points (shaft angle 0) of an orbit, equal scales (µm).

    The paper's Figs. 14b, 17b: one point for period-1 motion, n for period-n, a closed curve for
    quasi-periodic motion, a cloud for chaos.

    Parameters
    ----------
    source, node, revolutions, ax
        As in :func:`plot_orbit`.
    min_span
        The axes span at least this fraction of the orbit's size (its larger peak-to-peak value), so
        that the point of period-1 motion is shown in a window of sensible size, not magnified to
        round-off.
    title
        Default: the speed and the number of points.

    Examples
    --------
    >>> from rotorlib.examples import example_sweep
    >>> fig = plot_poincare((example_sweep(), 2000))
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), ax.get_ylabel(), ax.get_aspect(), ax.get_title()
    ('x5 (µm)', 'y5 (µm)', 1.0, '2,000 rev/min, 24 points')
    >>> plt.close(fig)
    """
    where = "plot_poincare"
    run = as_record(source, where)
    xd, yd, node = run.xy(node, where)
    window = run.last_revolutions(revolutions, where)
    x, y = run.signal(xd)[window] * UM_PER_M, run.signal(yd)[window] * UM_PER_M
    if not min_span >= 0:
        raise InputError(f"{where}: min_span = {min_span!r}: allowed: a fraction >= 0")
    p = run.poincare(node, revolutions) * UM_PER_M
    fig, ax = new_axes(ax)
    ax.plot(p[:, 0], p[:, 1], "o", ms=3.5, color=MODE_COLOURS[1])
    size = max(float(np.ptp(x)), float(np.ptp(y)))
    half = max(0.55 * float(np.ptp(p, axis=0).max()), 0.5 * min_span * size, 1e-9)
    cx, cy = 0.5 * (p.min(axis=0) + p.max(axis=0))
    ax.set_xlim(cx - half, cx + half)
    ax.set_ylim(cy - half, cy + half)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel(f"{xd} ({DISPLACEMENT_UNIT})")
    ax.set_ylabel(f"{yd} ({DISPLACEMENT_UNIT})")
    ax.set_title(title if title is not None else f"{run.speed_rpm:,.0f} rev/min, {len(p)} points")
    return fig


def _regime_text(r: Regime) -> str:
    kind = f"period-{r.period}" if r.kind == "period-n" and r.period else r.kind
    return f"{kind}, {r.category}"


@styled
def plot_orbits_and_poincare(
    sweep: Sweep,
    speeds: Sequence[float],
    node: int | None = None,
    revolutions: int | None = None,
    *,
    clearance: bool | float = False,
    classify_kwargs: Mapping[str, Any] | None = None,
) -> Figure:
    """A row of orbits over a row of Poincaré maps, one column per speed of a sweep (Figs. 14, 17).

    Each column is titled with its speed and the regime of the orbit (kind and category, e.g.
    "quasi-periodic, fn1") from :meth:`~rotorlib.sweeps.Sweep.regimes` (memoized for a stored sweep).

    Parameters
    ----------
    sweep
        The sweep.
    speeds
        Swept speeds (rev/min), each one that ran to the end.
    node, revolutions, clearance
        As in :func:`plot_orbit` (the Poincaré maps use the same revolutions).
    classify_kwargs
        Keyword arguments for :meth:`~rotorlib.sweeps.Sweep.regimes` (and through it
        :func:`~rotorlib.regimes.classify`).

    Examples
    --------
    >>> from rotorlib.examples import example_sweep
    >>> fig = plot_orbits_and_poincare(example_sweep(), [2000, 5000])
    >>> [ax.get_title() for ax in fig.axes]
    ['2,000 rev/min\\nperiod-1, synchronous', '5,000 rev/min\\nquasi-periodic, fn1', 'Poincaré map', 'Poincaré map']
    >>> plt.close(fig)
    """
    where = "plot_orbits_and_poincare"
    if not isinstance(sweep, Sweep):
        raise InputError(f"{where}: got {type(sweep).__name__}: allowed: a Sweep")
    speeds = list(speeds)
    if not speeds:
        raise InputError(f"{where}: no speeds: allowed: one or more swept speeds")
    recs = [sweep.record(s) for s in speeds]
    node = recs[0].xy(node, where)[2]
    regimes = sweep.regimes(node if node != recs[0].journal_node else None, **dict(classify_kwargs or {}))
    n = len(recs)
    fig, axes = subplots(2, n, figsize=(2.7 * n + 0.8, 5.8), squeeze=False)
    for j, rec in enumerate(recs):
        reg = regimes[sweep.index(rec.speed_rpm)]
        plot_orbit(rec, node, revolutions, axes[0, j], clearance=clearance, legend=None,
                   title=f"{rec.speed_rpm:,.0f} rev/min\n{_regime_text(reg)}")
        plot_poincare(rec, node, revolutions, axes[1, j], title="Poincaré map")
    handles, _ = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles=handles, loc="outside lower center", ncol=len(handles))
    return fig


