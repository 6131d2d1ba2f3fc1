"""The static equilibrium locus of a journal in its clearance circle (positions over c, dimensionless)."""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib.pyplot as plt  # noqa: F401 - the doctests close their figures with it
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Arc, Circle

from ..errors import InputError
from ..statics import StaticEquilibrium
from .house import HALO, MODE_COLOURS, check_legend, new_axes, place_legend, styled

__all__ = ["plot_equilibrium_locus"]


@styled
def plot_equilibrium_locus(
    locus: Sequence[StaticEquilibrium],
    ax: Axes | None = None,
    *,
    annotate_speeds: Sequence[float] | None = None,
    attitude_at: float | None = None,
    title: str | None = "Static equilibrium of the journal",
    legend: str | None = "outside",
) -> Figure:
    """Journal-centre positions (x/c, y/c) in the clearance circle over speed, attitude angle drawn.

    Gravity acts along -y: at low speed the journal sits low, near the wall, and it climbs towards the
    centre as the speed rises, off the load line by the attitude angle.

    Parameters
    ----------
    locus
        From :func:`rotorlib.statics.equilibrium_locus` (any order; drawn in order of speed).
    ax, legend
        As in :func:`plot_campbell`.
    annotate_speeds
        Speeds of the locus written beside their points; default up to five, spread along it.
    attitude_at
        Speed of the locus whose attitude angle (load line to journal centre, in the sense of rotation)
        is drawn as an arc; default the lowest speed.
    title
        Axes title.

    Notes
    -----
    The clearance c is each equilibrium's own, ``|(x, y)| / eccentricity``; all must agree (one
    bearing).

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> from rotorlib.statics import equilibrium_locus
    >>> fig = plot_equilibrium_locus(equilibrium_locus(load_rotor("data/rig.toml"), [1000, 4000, 16000]))
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), ax.get_ylabel(), ax.get_aspect()
    ('x/c', 'y/c', 1.0)
    >>> [t.get_text() for t in ax.texts][-1]
    'φ = 25° at 1,000 rev/min'
    >>> plt.close(fig)
    """
    where = "plot_equilibrium_locus"
    check_legend(legend)
    eqs = list(locus)
    if not eqs:
        raise InputError(f"{where}: the locus is empty: allowed: StaticEquilibrium results (equilibrium_locus)")
    for k, e in enumerate(eqs):
        if not isinstance(e, StaticEquilibrium):
            raise InputError(f"{where}: locus[{k}] is a {type(e).__name__}: allowed: StaticEquilibrium")
    eqs.sort(key=lambda e: e.speed_rpm)
    cs = np.array([np.hypot(e.x, e.y) / e.eccentricity for e in eqs if e.eccentricity > 0])
    if cs.size == 0:
        raise InputError(f"{where}: every journal sits at the centre: allowed: equilibria with eccentricity > 0")
    if np.ptp(cs) > 1e-6 * cs.max():
        raise InputError(f"{where}: the equilibria have clearances {cs.min():.6g} to {cs.max():.6g} m: allowed: "
                         "one bearing")
    c = float(cs.mean())
    speeds = np.array([e.speed_rpm for e in eqs])
    X, Y = np.array([e.x for e in eqs]) / c, np.array([e.y for e in eqs]) / c
    fig, ax = new_axes(ax)
    ax.add_patch(Circle((0, 0), 1.0, fill=False, color="0.3", lw=1.2, label="clearance circle"))
    ax.plot([0], [0], "+", color="0.3", ms=9)
    ax.plot(X, Y, "-o", ms=3.5, color=MODE_COLOURS[0], label="journal centre")
    if annotate_speeds is None:
        picks = sorted(set(np.round(np.linspace(0, len(eqs) - 1, min(5, len(eqs)))).astype(int)))
    else:
        picks = [int(np.argmin(np.abs(speeds - float(s)))) for s in annotate_speeds]
        for s, i in zip(annotate_speeds, picks, strict=True):
            if abs(speeds[i] - float(s)) > 1e-6 * max(abs(float(s)), 1.0):
                raise InputError(f"{where}: speed {s!r} rev/min is not in the locus: allowed: one of "
                                 f"{speeds.min():g} to {speeds.max():g} rev/min")
    for i in picks:
        ax.annotate(f"{speeds[i]:,.0f} rev/min", (X[i], Y[i]), xytext=(6, -2), textcoords="offset points",
                    fontsize=7.5, path_effects=HALO)
    if attitude_at is None:
        a = 0
    else:
        a = int(np.argmin(np.abs(speeds - float(attitude_at))))
        if abs(speeds[a] - float(attitude_at)) > 1e-6 * max(abs(float(attitude_at)), 1.0):
            raise InputError(f"{where}: attitude_at = {attitude_at!r} rev/min is not in the locus: allowed: one of "
                             f"{speeds.min():g} to {speeds.max():g} rev/min")
    e = eqs[a]
    load = np.asarray(e.load_n, dtype=float)
    if np.hypot(*load) > 0:
        u = load / np.hypot(*load)
        ax.plot([0, u[0]], [0, u[1]], "--", color="0.45", lw=1.0, label="load line")
        ax.plot([0, X[a]], [0, Y[a]], "-", color="k", lw=0.9)
        th0 = float(np.degrees(np.arctan2(u[1], u[0])))
        th1 = th0 + e.attitude_deg
        r = 0.45 * max(e.eccentricity, 0.3)
        ax.add_patch(Arc((0, 0), 2 * r, 2 * r, theta1=min(th0, th1), theta2=max(th0, th1), color="k", lw=1.0))
        mid = np.radians(0.5 * (th0 + th1))
        ax.annotate(f"φ = {e.attitude_deg:.0f}° at {e.speed_rpm:,.0f} rev/min", (r * np.cos(mid), r * np.sin(mid)),
                    xytext=(-8, 0), textcoords="offset points", ha="right", va="center", fontsize=8,
                    path_effects=HALO)
    ax.set_xlim(-1.1, 1.1)
    ax.set_ylim(-1.1, 1.1)
    ax.set_aspect("equal")
    ax.set_xlabel("x/c")
    ax.set_ylabel("y/c")
    handles, _ = ax.get_legend_handles_labels()
    place_legend(ax, handles, legend)
    if title:
        ax.set_title(title)
    return fig

