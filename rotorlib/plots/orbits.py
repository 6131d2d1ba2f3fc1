"""Figures of periodic orbits (notebook 13): the orbits in their clearance, perturbations against ``|mu|^n``, and
the criticality of the rigid rotor's Hopf point. Journal motion over the clearance c.

Contents
--------
:func:`plot_periodic_orbits`
    Journal orbits over one period inside the clearance circle.
:func:`plot_deviation_growth`
    Deviation of perturbed integrations from their orbits per revolution, beside ``|mu|^n``.
:func:`plot_criticality`
    First Lyapunov coefficient of the rigid rotor's Hopf point against eccentricity ratio, sub- and supercritical
    sides and the switch marked (:class:`rotorlib.hopf.RigidCriticality`).
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence

import matplotlib.pyplot as plt  # noqa: F401 - the doctests close their figures with it
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle

from ..continuation import Branch
from ..errors import InputError
from ..hopf import RigidCriticality
from ..periodic import PeriodicOrbit
from .bifurcation import STABLE_STYLE, UNSTABLE_STYLE, orbits_by_label
from .house import MODE_COLOURS, subplots

__all__ = ["plot_criticality", "plot_deviation_growth", "plot_periodic_orbits"]


def plot_periodic_orbits(
    orbits: PeriodicOrbit | Sequence[PeriodicOrbit] | Mapping[str, PeriodicOrbit] | Branch,
    speeds_rpm: Sequence[float] | None = None,
    *,
    film: int = 0,
    ax: Axes | None = None,
    title: str | None = None,
) -> Figure:
    """Journal orbits over one period at film ``film``, over its clearance, inside the clearance circle.

    A stable orbit is drawn solid, an unstable one dashed; the dot marks each orbit's start (shaft angle 0 for a
    forced orbit, the phase condition's point for a self-excited cycle).

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> from rotorlib.periodic import periodic_orbit
    >>> rig = load_rotor("data/rig.toml")  # the rig file is loading condition 1
    >>> fig = plot_periodic_orbits([periodic_orbit(rig, 2000.0, steps_per_rev=32)])
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), [ln.get_linestyle() for ln in ax.lines][:1]
    ('x/c', ['-'])
    >>> plt.close(fig)
    """
    where = "plot_periodic_orbits"
    items = orbits_by_label(orbits, speeds_rpm, where)
    if ax is None:
        fig, ax = subplots(figsize=(5.6, 5.0))
    else:
        fig = ax.figure
    ax.add_patch(Circle((0, 0), 1.0, fill=False, color="0.3", lw=1.0))
    for k, (label, o) in enumerate(items.items()):
        if not 0 <= film < len(o.film_dofs):
            raise InputError(f"{where}: film = {film!r}: allowed: 0 to {len(o.film_dofs) - 1}")
        ix, iy = o.film_dofs[film]
        c = o.model.films[film].clearance if o.model is not None else o.clearance_m
        x, y = o.q[:, ix] / c, o.q[:, iy] / c
        colour = MODE_COLOURS[k % len(MODE_COLOURS)]
        ax.plot(x, y, STABLE_STYLE if o.stable else UNSTABLE_STYLE, color=colour, lw=1.3,
                label=f"{label} ({'stable' if o.stable else 'unstable'})")
        ax.plot([x[0]], [y[0]], "o", color=colour, ms=4, label="_start")
    ax.set_xlim(-1.05, 1.05)
    ax.set_ylim(-1.05, 1.05)
    ax.set_aspect("equal")
    ax.set_xlabel("x/c")
    ax.set_ylabel("y/c")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0, fontsize=8)
    if title:
        ax.set_title(title)
    return fig


def plot_deviation_growth(
    curves: Mapping[str, tuple[np.ndarray, np.ndarray, float]],
    *,
    ax: Axes | None = None,
    title: str | None = None,
) -> Figure:
    """Deviation of perturbed integrations from their periodic orbits against revolutions, beside ``|mu|^n``.

    Parameters
    ----------
    curves
        label -> ``(periods, deviation, mu)``: the deviation over c once per period of the orbit, and the
        modulus of the orbit's largest multiplier. The prediction ``|mu|^n`` is drawn dotted in the same colour
        through the middle sample (the first revolutions also carry the other multipliers' shares). A curve whose
        multiplier lies outside the circle is drawn dashed, as on a branch.

    Examples
    --------
    >>> n = np.arange(11.0)
    >>> fig = plot_deviation_growth({"a": (n, 1e-4 * 0.9**n, 0.9), "b": (n, 1e-4 * 1.1**n, 1.1)})
    >>> ax = fig.axes[0]
    >>> ax.get_yscale(), [ln.get_linestyle() for ln in ax.lines]
    ('log', ['-', ':', '--', ':'])
    >>> plt.close(fig)
    """
    where = "plot_deviation_growth"
    if not isinstance(curves, Mapping) or not curves:
        raise InputError(f"{where}: curves: allowed: a mapping label -> (revolutions, deviation, |mu|)")
    if ax is None:
        fig, ax = subplots(figsize=(8.0, 4.6))
    else:
        fig = ax.figure
    for k, (label, item) in enumerate(curves.items()):
        try:
            n, dev, mu = item
            n, dev, mu = np.asarray(n, dtype=float), np.asarray(dev, dtype=float), abs(complex(mu))
        except (TypeError, ValueError):
            raise InputError(f"{where}: curves[{label!r}]: allowed: (revolutions, deviation, |mu|)") from None
        if n.shape != dev.shape or n.ndim != 1 or len(n) < 2:
            raise InputError(f"{where}: curves[{label!r}]: revolutions {n.shape} and deviation {dev.shape}: "
                             "allowed: two 1-D arrays of one length >= 2")
        colour = MODE_COLOURS[k % len(MODE_COLOURS)]
        ax.plot(n, dev, STABLE_STYLE if mu < 1 else UNSTABLE_STYLE, color=colour, lw=1.3,
                label=f"{label}, |mu|max {mu:.3f}")
        # through the middle sample: by then the other multipliers' shares have died out (or nearly), so the
        # slopes compare where the largest multiplier rules
        m = len(n) // 2
        ax.plot(n, dev[m] * mu ** (n - n[m]), ":", color=colour, lw=1.1, label="_prediction")
    ax.set_yscale("log")
    ax.set_xlabel("periods after the perturbation")
    ax.set_ylabel("deviation from the orbit / c")
    handles = ax.get_legend_handles_labels()[0] + [
        Line2D([], [], color="k", ls=":", lw=1.1, label="|mu|max^n through the middle point")]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0, fontsize=8)
    if title:
        ax.set_title(title)
    return fig


def plot_criticality(rc: RigidCriticality, checks: Mapping[float, str] | None = None,
                     title: str | None = None) -> Figure:
    """First Lyapunov coefficient ``l1`` of the rigid rotor on short bearings against its static eccentricity ratio.

    ``l1 > 0`` is a subcritical Hopf point (unstable cycles below the threshold: hysteresis), ``l1 < 0``
    supercritical; the eccentricities on the subcritical side are shaded and each switch of
    :attr:`~rotorlib.hopf.RigidCriticality.switches` is marked with its value. ``checks`` maps eccentricities to
    the criticality a second method found there (e.g. the direction of
    :func:`rotorlib.continuation.self_excited_branch`): an open circle on the curve where it is the one ``l1``
    gives, a cross where it is not.

    Examples
    --------
    >>> from rotorlib.hopf import rigid_rotor_criticality
    >>> fig = plot_criticality(rigid_rotor_criticality([0.1, 0.2, 0.4]))
    >>> fig.axes[0].get_xlabel(), fig.axes[0].get_ylabel()
    ('static eccentricity ratio e/c at the threshold', 'first Lyapunov coefficient l1 (dimensionless)')
    >>> plt.close(fig)
    """
    if not isinstance(rc, RigidCriticality):
        raise InputError(f"plot_criticality: rc = {type(rc).__name__}: allowed: a RigidCriticality from "
                         "rotorlib.hopf.rigid_rotor_criticality")
    fig, ax = subplots(figsize=(7.0, 4.2))
    order = np.argsort(rc.eccentricity)
    e, l1 = rc.eccentricity[order], rc.l1[order]
    ax.plot(e, l1, "-", color=MODE_COLOURS[0], label="l1 (Kuznetsov's formula on the film's derivatives)")
    ax.axhline(0.0, color="0.3", lw=0.8)
    edges = [float(e[0]), *sorted(rc.switches), float(e[-1])]
    label = "subcritical (l1 > 0)"
    for lo, hi in itertools.pairwise(edges):
        if np.interp(0.5 * (lo + hi), e, l1) > 0:
            ax.axvspan(lo, hi, color="0.88", zorder=0, label=label)
            label = None  # the legend names the first span only
    for sw in rc.switches:
        ax.axvline(sw, color="k", ls=(0, (1, 1.5)), lw=1)
        ax.annotate(f"switch e/c = {sw:.3f}", (sw, 0.0), xytext=(6, 10), textcoords="offset points", fontsize=8)
    agree = {"open": [], "cross": []}
    for ec, crit in (checks or {}).items():
        y = float(np.interp(ec, e, l1))
        agree["open" if (crit == "subcritical") == (y > 0) else "cross"].append((ec, y))
    if agree["open"]:
        x, y = zip(*agree["open"], strict=True)
        ax.plot(x, y, "o", mfc="none", mec="k", ms=9, label="shooting branch: the same criticality")
    if agree["cross"]:
        x, y = zip(*agree["cross"], strict=True)
        ax.plot(x, y, "x", color="k", ms=9, label="shooting branch: the other criticality")
    ax.set_xlabel("static eccentricity ratio e/c at the threshold")
    ax.set_ylabel("first Lyapunov coefficient l1 (dimensionless)")
    ax.set_title(title or "Criticality of the Hopf point: rigid rotor on two short bearings")
    ax.legend(fontsize=8, loc="lower left")
    return fig
