"""Figures of branches of periodic orbits and their multipliers (notebook 13), in the house style of
:mod:`rotorlib.plots.house`.

Each function takes result objects of :mod:`rotorlib.periodic` and :mod:`rotorlib.continuation` (it computes
nothing), draws on a new figure (or on the axes given) and returns the :class:`~matplotlib.figure.Figure`; save it
with :func:`rotorlib.plots.save_figure`. Speeds in rev/min, journal motion over the clearance c, peak-to-peak
displacements in micrometres.

Contents
--------
:func:`plot_branches`
    Bifurcation diagram: an orbit amplitude against the branch parameter, stable parts solid, unstable dashed,
    each bifurcation marked by its kind (:data:`EVENT_MARKERS`), optional labelled reference speeds.
:func:`plot_multipliers`
    Floquet multipliers in the complex plane with the unit circle, one panel per orbit.

The orbits themselves, their perturbations and the Hopf point's criticality: :mod:`rotorlib.plots.orbits`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import matplotlib.pyplot as plt  # noqa: F401 - the doctests close their figures with it
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ..continuation import Bifurcation, Branch
from ..errors import InputError
from ..periodic import PeriodicOrbit
from ..units import DISPLACEMENT_UNIT, UM_PER_M
from .house import MODE_COLOURS, SPEED_LABEL, subplots

__all__ = [
    "EVENT_MARKERS",
    "QUANTITIES",
    "STABLE_STYLE",
    "UNSTABLE_STYLE",
    "plot_branches",
    "plot_multipliers",
]

STABLE_STYLE = "-"
"""Line style of the stable parts of a branch (and of a stable orbit)."""
UNSTABLE_STYLE = "--"
"""Line style of the unstable parts."""

EVENT_MARKERS: dict[str, str] = {"fold": "o", "period-doubling": "s", "neimark-sacker": "D"}
"""The marker of each kind of bifurcation (:data:`rotorlib.continuation.KINDS`)."""

_EVENT_NAMES = {"fold": "fold (multiplier +1)", "period-doubling": "period doubling (-1)",
                "neimark-sacker": "Neimark-Sacker (complex pair)"}

QUANTITIES = ("radius", "eccentricity", "peak-to-peak", "frequency-ratio")
"""What :func:`plot_branches` draws against the parameter."""

# reference lines: grey shades and dash patterns, so that they read apart from the branches' colours
_REF_STYLES = (("0.25", (0, (1, 1.5))), ("0.45", (0, (5, 2, 1, 2))), ("0.6", (0, (8, 3))), ("0.1", (0, (2, 3))))


def _branches(branches: Branch | Sequence[Branch] | Mapping[str, Branch], where: str) -> dict[str, Branch]:
    """The branches by label (a mapping as given; a sequence labelled by position)."""
    if isinstance(branches, Branch):
        branches = [branches]
    if isinstance(branches, Mapping):
        items = dict(branches)
    elif isinstance(branches, Sequence) and not isinstance(branches, str):
        items = {f"branch {i + 1}": b for i, b in enumerate(branches)}
    else:
        raise InputError(f"{where}: branches = {branches!r:.60}: allowed: a Branch, a list of them, or a mapping "
                         "label -> Branch")
    if not items or not all(isinstance(b, Branch) and len(b.orbits) > 0 for b in items.values()):
        raise InputError(f"{where}: branches: allowed: one or more Branch from rotorlib.continuation, each with at "
                         "least one orbit")
    return items


def _quantity(quantity: str, film: int, dof: str | None, where: str):
    """``(label, f(orbit) -> value)`` of the quantity drawn."""
    if quantity not in QUANTITIES:
        raise InputError(f"{where}: quantity = {quantity!r}: allowed: one of {QUANTITIES}")
    if quantity == "peak-to-peak":
        if dof is None:
            raise InputError(f"{where}: quantity = 'peak-to-peak' needs dof: allowed: a DOF label such as 'x5'")
        return f"P-P amplitude of {dof} ({DISPLACEMENT_UNIT})", lambda o: o.peak_to_peak(dof) * UM_PER_M
    if quantity == "radius":
        return "orbit radius (half its largest extent) / c", lambda o: o.radius(film)
    if quantity == "frequency-ratio":
        return "orbit frequency / running frequency", lambda o: 1.0 / o.period_revs
    return "largest eccentricity ratio e/c", lambda o: o.eccentricity(film)


def _axis_label(b: Branch) -> str:
    return SPEED_LABEL if b.parameter == "speed" else f"{b.parameter} ({b.units})"


def plot_branches(
    branches: Branch | Sequence[Branch] | Mapping[str, Branch],
    *,
    quantity: str = "radius",
    film: int = 0,
    dof: str | None = None,
    references: Mapping[str, float] | Sequence[tuple[str, float]] = (),
    events: bool | Sequence[Bifurcation] = True,
    log: bool = False,
    legend: bool = True,
    ax: Axes | None = None,
    title: str | None = None,
) -> Figure:
    """Bifurcation diagram: an amplitude of each orbit of one or more branches against the branch parameter.

    Stable parts are drawn solid (:data:`STABLE_STYLE`), unstable dashed (:data:`UNSTABLE_STYLE`), each branch in
    its own colour; a bifurcation (:attr:`~rotorlib.continuation.Branch.events`) is marked at its located value
    with the amplitude of its nearer orbit, by kind (:data:`EVENT_MARKERS`). The legend names the branches, the two
    line styles, the kinds of event drawn and the reference lines, and nothing else.

    Parameters
    ----------
    branches
        A :class:`~rotorlib.continuation.Branch`, a list of them, or a mapping label -> branch (the legend's
        labels).
    quantity : {"radius", "eccentricity", "peak-to-peak", "frequency-ratio"}
        The orbit's radius at film ``film`` (half its largest extent,
        :meth:`~rotorlib.periodic.PeriodicOrbit.radius`), over that film's clearance (the journal's whirl
        amplitude); its largest eccentricity ratio; the peak-to-peak displacement of DOF ``dof`` in um; or its
        frequency over the running frequency, ``1 / period_revs`` (the whirl ratio of a self-excited cycle: it
        separates the passes of a branch that folds back and forth over close amplitudes).
    references
        Vertical reference lines, label -> parameter value (e.g. ``{"paper, Table 5: 2,730": 2730.0}``), drawn
        in grey and named in the legend.
    events
        Mark every branch's bifurcations (True), none (False), or only those given (events of the branches
        drawn, e.g. leaving out a fold whose multiplier is not near +1).
    log
        Logarithmic amplitude axis.
    legend
        Draw the legend (right of the axes); False, e.g., on all but one of several panels.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> from rotorlib.continuation import continue_branch
    >>> from rotorlib.periodic import periodic_orbit
    >>> rig = load_rotor("data/rig.toml")  # the rig file is loading condition 1
    >>> b = continue_branch(periodic_orbit(rig, 2500.0, steps_per_rev=32), 2800.0, step=100.0)
    >>> fig = plot_branches({"loading 1": b}, references={"paper": 2730.0})
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), ax.get_ylabel()
    ('speed (rev/min)', 'orbit radius (half its largest extent) / c')
    >>> sorted({ln.get_linestyle() for ln in ax.lines if ln.get_label().startswith("_branch")})
    ['-', '--']
    >>> [t.get_text() for t in ax.get_legend().get_texts()][:3]
    ['loading 1', 'stable', 'unstable']
    >>> plt.close(fig)
    """
    where = "plot_branches"
    items = _branches(branches, where)
    if not isinstance(events, bool) and not (isinstance(events, Sequence)
                                             and all(isinstance(e, Bifurcation) for e in events)):
        raise InputError(f"{where}: events = {events!r:.60}: allowed: True, False or a list of Bifurcation")
    ylabel, value = _quantity(quantity, film, dof, where)
    refs = list(references.items()) if isinstance(references, Mapping) else list(references)
    for ref in refs:
        if not (isinstance(ref, tuple) and len(ref) == 2 and isinstance(ref[0], str)
                and np.isfinite(np.asarray(ref[1], dtype=float))):
            raise InputError(f"{where}: references: entry {ref!r}: allowed: label -> finite parameter value")
    if ax is None:
        fig, ax = subplots(figsize=(9.0, 4.6))
    else:
        fig = ax.figure
    kinds: list[str] = []
    handles: list[Line2D] = []
    for i, (label, b) in enumerate(items.items()):
        colour = MODE_COLOURS[i % len(MODE_COLOURS)]
        x = np.asarray(b.values, dtype=float)
        y = np.array([value(o) for o in b.orbits])
        for first, stop, stable in b.segments():
            ax.plot(x[first:stop], y[first:stop], STABLE_STYLE if stable else UNSTABLE_STYLE, color=colour,
                    lw=1.4, label=f"_branch {label} {'stable' if stable else 'unstable'}")
        handles.append(Line2D([], [], color=colour, lw=1.4, label=label))
        if events is not False:
            for e in (b.events if events is True else [e for e in b.events if any(e is g for g in events)]):
                ax.plot([e.value], [value(e.orbit)], ls="", marker=EVENT_MARKERS[e.kind], ms=7, mfc=colour,
                        mec="k", mew=0.9, zorder=5, label=f"_event {e.kind}")
                if e.kind not in kinds:
                    kinds.append(e.kind)
    handles += [Line2D([], [], color="k", ls=STABLE_STYLE, lw=1.4, label="stable"),
                Line2D([], [], color="k", ls=UNSTABLE_STYLE, lw=1.4, label="unstable")]
    handles += [Line2D([], [], ls="", marker=EVENT_MARKERS[k], ms=7, mfc="w", mec="k", mew=0.9,
                       label=_EVENT_NAMES[k]) for k in sorted(kinds, key=list(EVENT_MARKERS).index)]
    for k, (label, v) in enumerate(refs):
        grey, dash = _REF_STYLES[k % len(_REF_STYLES)]
        ax.axvline(float(v), color=grey, ls=dash, lw=1.1, label=f"_reference {label}")
        handles.append(Line2D([], [], color=grey, ls=dash, lw=1.1, label=label))
    if log:
        ax.set_yscale("log")
    first = next(iter(items.values()))
    ax.set_xlabel(_axis_label(first))
    ax.set_ylabel(ylabel)
    if legend:
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0, fontsize=8)
    if title:
        ax.set_title(title)
    return fig


def orbits_by_label(orbits, speeds_rpm: Sequence[float] | None, where: str) -> dict[str, PeriodicOrbit]:
    """The orbits by label: a mapping as given, a list labelled by speed, or a branch's orbits nearest speeds."""
    if isinstance(orbits, Branch):
        if speeds_rpm is None or len(speeds_rpm) == 0:
            raise InputError(f"{where}: a Branch needs speeds_rpm: allowed: the speeds (rev/min) whose nearest "
                             "orbits to draw")
        s = orbits.speeds_rpm
        picked = [orbits.orbits[int(np.argmin(np.abs(s - float(v))))] for v in speeds_rpm]
        orbits = picked
    elif speeds_rpm is not None:
        raise InputError(f"{where}: speeds_rpm is for a Branch: allowed: None with orbits given one by one")
    if isinstance(orbits, PeriodicOrbit):
        orbits = [orbits]
    if isinstance(orbits, Mapping):
        items = dict(orbits)
    elif isinstance(orbits, Sequence) and not isinstance(orbits, str):
        items = {f"{o.speed_rpm:,.0f} rev/min" if isinstance(o, PeriodicOrbit) else str(i): o
                 for i, o in enumerate(orbits)}
    else:
        items = {}
    if not items or not all(isinstance(o, PeriodicOrbit) for o in items.values()):
        raise InputError(f"{where}: orbits = {orbits!r:.60}: allowed: one or more PeriodicOrbit (a list, a mapping "
                         "label -> orbit, or a Branch with speeds_rpm)")
    return items


def _stability_text(o: PeriodicOrbit) -> str:
    return f"{'stable' if o.stable else 'unstable'}, |mu|max {abs(o.largest_multiplier):.3f}"


def plot_multipliers(
    orbits: PeriodicOrbit | Sequence[PeriodicOrbit] | Mapping[str, PeriodicOrbit] | Branch,
    speeds_rpm: Sequence[float] | None = None,
    *,
    ncols: int | None = None,
    zoom: bool = False,
) -> Figure:
    """Floquet multipliers of each orbit in the complex plane, with the unit circle: one panel per orbit.

    Multipliers inside the circle are open circles, those outside filled (the orbit is unstable); for a
    self-excited cycle the multiplier of the shift along the cycle (at 1) is a cross. Each panel's title gives the
    speed, the stability and the modulus of the largest deciding multiplier.

    Parameters
    ----------
    orbits
        :class:`~rotorlib.periodic.PeriodicOrbit` objects (a list: panels titled by speed; a mapping: by label), or
        a :class:`~rotorlib.continuation.Branch` with ``speeds_rpm``: its orbits nearest those speeds.
    ncols
        Panels per row (default: all in one row up to 4).
    zoom
        Frame the multipliers near the circle (modulus above 0.5) instead of the whole circle. The many heavily
        damped multipliers near 0 (stiff modes of the shaft) carry no stability information.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> from rotorlib.periodic import periodic_orbit
    >>> rig = load_rotor("data/rig.toml")  # the rig file is loading condition 1
    >>> fig = plot_multipliers([periodic_orbit(rig, s, steps_per_rev=32) for s in (2000.0, 2800.0)])
    >>> [a.get_title().split(", ")[:2] for a in fig.axes]
    [['2,000 rev/min', 'stable'], ['2,800 rev/min', 'unstable']]
    >>> plt.close(fig)
    """
    where = "plot_multipliers"
    items = orbits_by_label(orbits, speeds_rpm, where)
    n = len(items)
    if ncols is None:
        ncols = min(n, 4)
    if not isinstance(ncols, int | np.integer) or ncols < 1:
        raise InputError(f"{where}: ncols = {ncols!r}: allowed: a whole number >= 1")
    nrows = -(-n // ncols)
    fig, axes = subplots(nrows, ncols, figsize=(3.3 * ncols, 3.4 * nrows), squeeze=False)
    theta = np.linspace(0, 2 * np.pi, 361)
    for k, (label, o) in enumerate(items.items()):
        ax = axes.flat[k]
        ax.plot(np.cos(theta), np.sin(theta), "-", color="0.4", lw=0.9, label="_unit circle")
        mu = o.multipliers
        shift = int(np.argmin(np.abs(mu - 1.0))) if o.autonomous else -1
        keep = np.ones(len(mu), dtype=bool)
        if shift >= 0:
            keep[shift] = False
            ax.plot([mu[shift].real], [mu[shift].imag], ls="", marker="x", color="k", ms=7, mew=1.4,
                    label="shift along the cycle")
        inside = keep & (np.abs(mu) < 1.0)
        outside = keep & ~inside
        ax.plot(mu[inside].real, mu[inside].imag, ls="", marker="o", mfc="none", color=MODE_COLOURS[0], ms=5,
                label="|mu| < 1")
        if outside.any():
            ax.plot(mu[outside].real, mu[outside].imag, ls="", marker="o", color=MODE_COLOURS[1], ms=6,
                    label="|mu| > 1")
        r = max(1.15, 1.05 * float(np.max(np.abs(mu[keep])))) if keep.any() else 1.15
        if zoom:
            near = keep & (np.abs(mu) > 0.5)
            pts = mu[near] if near.any() else np.array([1.0 + 0j])
            pad = 0.15
            ax.set_xlim(min(pts.real.min(), 0.0) - pad, max(pts.real.max(), 0.0) + pad)
            ax.set_ylim(min(pts.imag.min(), 0.0) - pad, max(pts.imag.max(), 0.0) + pad)
        else:
            ax.set_xlim(-r, r)
            ax.set_ylim(-r, r)
        ax.set_aspect("equal")
        ax.axhline(0, color="0.8", lw=0.6, zorder=0)
        ax.axvline(0, color="0.8", lw=0.6, zorder=0)
        ax.set_title(f"{label}, {_stability_text(o)}", fontsize=9)
        ax.set_xlabel("Re mu")
        if k % ncols == 0:
            ax.set_ylabel("Im mu")
        ax.legend(loc="lower left", fontsize=7)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig
