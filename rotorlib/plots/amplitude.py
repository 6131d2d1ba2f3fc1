"""Amplitude-frequency responses: P-P (or 0-peak) amplitude in µm against speed, several curves overlaid."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, NamedTuple

import matplotlib.pyplot as plt  # noqa: F401 - the doctests close their figures with it
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from .. import checks
from ..errors import InputError
from ..response import UnbalanceResponse
from ..sweeps import Sweep
from ..units import UM_PER_M
from .house import (
    HALO,
    PP_LABEL,
    SPEED_LABEL,
    ZERO_PEAK_LABEL,
    check_legend,
    failed_on_axis,
    mode_colour,
    new_axes,
    place_legend,
    styled,
)

__all__ = ["plot_amplitude_frequency"]

AMPLITUDE_KINDS = {"p-p": PP_LABEL, "0-p": ZERO_PEAK_LABEL}
"""The amplitude axis of each kind: peak-to-peak or 0-peak."""


def _dof(dofs: Sequence[str], dof: str, where: str) -> str:
    if dof not in dofs:
        raise InputError(f"{where}: DOF {dof!r} was not recorded: allowed: {', '.join(dofs)}")
    return dof


class _Curve(NamedTuple):
    speeds: np.ndarray
    amplitude: np.ndarray  # m, NaN at failed speeds
    failed: np.ndarray  # speeds
    label: str
    dof: str | None


def _curve(item: Any, dof: str | None, kind: str, k: int, where: str) -> _Curve:
    if isinstance(item, Sweep):
        if kind != "p-p":
            raise InputError(f"{where}: kind = {kind!r} for a Sweep: allowed: 'p-p' (Sweep.peak_to_peak)")
        d = _dof(item.dofs, dof, where) if dof is not None else item.default_dof
        model = str(item.inputs.get("model", "")).upper() if isinstance(item.inputs, Mapping) else ""
        return _Curve(np.asarray(item.speeds_rpm, dtype=float), item.peak_to_peak(d),
                      item.speeds_rpm[~item.ok], f"rotorlib {model}, {d}" if model else d, d)
    if isinstance(item, UnbalanceResponse):
        d = _dof(item.dofs, dof, where) if dof is not None else item.default_dof
        # q = Re(Q exp(i Omega t)): |Q| is the zero-to-peak amplitude of that coordinate, 2 |Q| its peak-to-peak
        amp = item.amplitude(d) * (2.0 if kind == "p-p" else 1.0)
        return _Curve(np.asarray(item.speeds_rpm, dtype=float), amp, np.array([]), f"linear response {d}", d)
    raise InputError(f"{where}: responses[{k}] is a {type(item).__name__}: allowed: a Sweep or an UnbalanceResponse")


@styled
def plot_amplitude_frequency(
    responses: Sweep | UnbalanceResponse | Sequence[Sweep | UnbalanceResponse],
    dof: str | None = None,
    kind: str = "p-p",
    labels: Sequence[str] | None = None,
    ax: Axes | None = None,
    paper_points: Sequence[tuple[float, str] | tuple[float, str, int]] | None = None,
    *,
    speed_range: Sequence[float] | None = None,
    logy: bool = False,
    markers: bool = True,
    title: str | None = None,
    legend: str | None = "inside",
) -> Figure:
    """Amplitude-frequency response: amplitude (µm) against speed (rev/min), several curves overlaid.

    The paper's Figs. 12, 15a, 19a, 22a (peak-to-peak of the journal's y from a sweep), and Fig. 10
    (the linear unbalance response, :func:`rotorlib.response.unbalance_response`); overlay loading
    conditions 1 and 2, or the LMM and the FEM, or linear and nonlinear, in the colours of modes 1,
    2, ...

    Parameters
    ----------
    responses
        One or several :class:`~rotorlib.sweeps.Sweep` (P-P from :meth:`~rotorlib.sweeps.Sweep.peak_to_peak`)
        or :class:`~rotorlib.response.UnbalanceResponse` (its amplitude ``|Q|`` is the zero-to-peak
        value of the harmonic motion of a coordinate, ``2 |Q|`` its peak-to-peak).
    dof
        DOF of every response (default a sweep's journal y; a response's only, or first y, DOF).
    kind : {"p-p", "0-p"}
        What is drawn; a sweep gives ``"p-p"`` only.
    labels
        Legend entries, one per response (default: model and DOF of a sweep, "linear response" and
        the DOF).
    ax, legend
        As in :func:`plot_campbell`.
    paper_points
        ``(speed_rpm, label)`` pairs, e.g. the paper's points A, B, C (``rotorlib.paper.data.paper_value``),
        or ``(speed_rpm, label, k)``: marked with an open circle on curve ``k`` (default 0, the first)
        at that speed (linear interpolation between its speeds) and labelled.
    speed_range
        ``(low, high)`` rev/min drawn.
    logy
        Logarithmic amplitude axis.
    markers
        Mark each computed speed with a dot.
    title
        Axes title.

    Notes
    -----
    Failed speeds of a sweep (contact, divergence) have no amplitude; they are marked by crosses in
    the curve's colour just above the speed axis and named in the legend.

    Examples
    --------
    >>> from rotorlib.examples import example_sweep
    >>> s = example_sweep(failed_rpm=(3000,))
    >>> fig = plot_amplitude_frequency(s, labels=["LC1"], paper_points=[(4000, "C")])
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), ax.get_ylabel()
    ('speed (rev/min)', 'P-P amplitude (µm)')
    >>> [t.get_text() for t in ax.get_legend().get_texts()], [t.get_text() for t in ax.texts]
    (['LC1', 'LC1: failed speed'], ['C'])
    >>> plt.close(fig)
    """
    where = "plot_amplitude_frequency"
    checks.choice(kind, tuple(AMPLITUDE_KINDS), where, "kind")
    check_legend(legend)
    items = [responses] if isinstance(responses, Sweep | UnbalanceResponse) else list(responses)
    if not items:
        raise InputError(f"{where}: no responses: allowed: one or more Sweep or UnbalanceResponse")
    curves = [_curve(item, dof, kind, k, where) for k, item in enumerate(items)]
    if labels is not None:
        labels = list(labels)
        if len(labels) != len(curves):
            raise InputError(f"{where}: {len(labels)} labels for {len(curves)} responses: allowed: one per response")
        curves = [c._replace(label=str(lab)) for c, lab in zip(curves, labels, strict=True)]
    if speed_range is not None:
        curves = _in_range(curves, speed_range, where)
    fig, ax = new_axes(ax)
    for k, c in enumerate(curves):
        colour = mode_colour(k + 1)
        ax.plot(c.speeds, c.amplitude * UM_PER_M, "-", marker="o" if markers else None, ms=2.5, color=colour,
                label=c.label)
        failed_on_axis(ax, c.failed, colour, f"{c.label}: failed speed")
    for point in paper_points or ():
        _mark_point(ax, curves, point, where)
    ax.set_xlabel(SPEED_LABEL)
    ax.set_ylabel(AMPLITUDE_KINDS[kind])
    # room above the highest point for the paper points' letters
    top = max([float(np.nanmax(c.amplitude)) * UM_PER_M for c in curves if np.isfinite(c.amplitude).any()] + [0.0])
    if logy:
        ax.set_yscale("log")
        if top > 0:
            ax.set_ylim(top=2.5 * top)
    else:
        ax.set_ylim(0, 1.1 * top if top > 0 else 1.0)
    handles, _ = ax.get_legend_handles_labels()
    place_legend(ax, handles, legend)
    if title:
        ax.set_title(title)
    return fig



def _in_range(curves: list[_Curve], speed_range: Sequence[float], where: str) -> list[_Curve]:
    """The curves' points in ``speed_range``; an error if no curve has one."""
    masks = []
    for c in curves:
        try:
            masks.append(checks.speed_mask(c.speeds, speed_range, where))
        except InputError:
            masks.append(np.zeros(len(c.speeds), dtype=bool))
    if not any(m.any() for m in masks):
        checks.speed_mask(np.concatenate([c.speeds for c in curves]), speed_range, where)  # raises, with the span
    lo, hi = (float(v) for v in speed_range)
    return [c._replace(speeds=c.speeds[m], amplitude=c.amplitude[m], failed=c.failed[(c.failed >= lo)
                                                                                       & (c.failed <= hi)])
            for c, m in zip(curves, masks, strict=True)]


def _mark_point(ax: Axes, curves: list[_Curve], point: Any, where: str) -> None:
    """An open circle with its letter on curve k at a speed (linear interpolation between computed speeds)."""
    try:
        s, name = float(point[0]), str(point[1])
        k = int(point[2]) if len(point) > 2 else 0
    except (TypeError, ValueError, IndexError):
        raise InputError(f"{where}: paper point {point!r}: allowed: (speed_rpm, label) or (speed_rpm, label, "
                         "curve index)") from None
    if not 0 <= k < len(curves):
        raise InputError(f"{where}: paper point {name} on curve {k}: allowed: 0 to {len(curves) - 1}")
    c = curves[k]
    good = np.isfinite(c.amplitude)
    if not good.any() or not c.speeds[good].min() <= s <= c.speeds[good].max():
        raise InputError(f"{where}: paper point {name} at {s:g} rev/min lies outside the speeds of curve {k}: "
                         "allowed: a speed within them")
    a = float(np.interp(s, c.speeds[good], c.amplitude[good])) * UM_PER_M
    ax.plot([s], [a], "o", mfc="none", mec="k", ms=7, mew=1.2, zorder=5)
    ax.annotate(name, (s, a), xytext=(0, 7), textcoords="offset points", ha="center", fontsize=9,
                fontweight="bold", path_effects=HALO)
