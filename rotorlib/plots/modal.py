"""Figures of the modal analysis: the Campbell diagram with its critical speeds, and mode shapes along the shaft."""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib.pyplot as plt  # noqa: F401 - the doctests close their figures with it
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ..errors import InputError
from ..modal import CampbellResult, ModalResult
from .house import FREQUENCY_LABEL, SPEED_LABEL, check_legend, mode_colour, new_axes, place_legend

__all__ = ["plot_campbell", "plot_mode_shapes"]


def plot_campbell(
    result: CampbellResult,
    ax: Axes | None = None,
    n_modes: int | None = None,
    critical_speeds: bool = True,
    annotate: bool = True,
    max_hz: float | None = None,
    title: str | None = None,
    legend: str | None = "outside",
) -> Figure:
    """Campbell diagram: FW (solid) and BW (dashed) branches against speed, the 1x line, criticals.

    Parameters
    ----------
    result
        From :func:`rotorlib.campbell`.
    ax
        Draw on these axes instead of a new figure.
    n_modes
        How many modes to draw (default: all in ``result``).
    critical_speeds
        Mark the crossings with the 1x line (filled: FW, open: BW).
    annotate
        Write each critical speed (rev/min) next to its marker.
    max_hz
        Upper frequency limit (default: the highest frequency drawn, plus 5 %).
    title
        Axes title.
    legend : {"outside", "inside", None}
        Legend right of the axes, inside them, or none.

    Returns
    -------
    Figure

    Examples
    --------
    >>> from rotorlib import campbell, load_rotor
    >>> c = campbell(load_rotor("data/case1_friswell.toml"), np.linspace(0, 6000, 7), model="fem")
    >>> fig = plot_campbell(c)
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), ax.get_ylabel()
    ('speed (rev/min)', 'frequency (Hz)')
    >>> plt.close(fig)
    """
    check_legend(legend)
    fig, ax = new_axes(ax)
    speeds = np.asarray(result.speeds_rpm)
    k = result.forward_hz.shape[1] if n_modes is None else min(n_modes, result.forward_hz.shape[1])
    for j in range(k):
        c = mode_colour(j + 1)
        ax.plot(speeds, result.forward_hz[:, j], "-", color=c)
        ax.plot(speeds, result.backward_hz[:, j], "--", color=c)
    top = max_hz if max_hz is not None else 1.05 * float(np.max(result.forward_hz[:, :k]))
    ax.plot(speeds, speeds / 60, ":", color="0.35", lw=1.2)
    marked = set()  # the kinds of critical speed drawn: the legend names only those
    if critical_speeds:
        for whirl, face in (("FW", "k"), ("BW", "white")):
            for s in result.critical_speeds_rpm.get(whirl, []):
                if s / 60 > top:
                    continue
                marked.add(whirl)
                ax.plot([s], [s / 60], "o", mfc=face, mec="k", ms=6, zorder=5)
                if annotate:  # FW above left, BW below right: a close FW/BW pair stays readable
                    fw = whirl == "FW"
                    ax.annotate(
                        f"{s:.0f}",
                        (s, s / 60),
                        xytext=(-5, 5) if fw else (6, -9),
                        textcoords="offset points",
                        ha="right" if fw else "left",
                        fontsize=7.5,
                    )
    ax.set_xlim(speeds[0], speeds[-1])
    ax.set_ylim(0, top)
    ax.set_xlabel(SPEED_LABEL)
    ax.set_ylabel(FREQUENCY_LABEL)
    handles = [Line2D([], [], color=mode_colour(j + 1), label=f"mode {j + 1}") for j in range(k)]
    handles += [
        Line2D([], [], color="k", ls="-", label="FW"),
        Line2D([], [], color="k", ls="--", label="BW"),
        Line2D([], [], color="0.35", ls=":", label="1x (speed / 60)"),
    ]
    handles += [Line2D([], [], ls="", marker="o", mfc=face, mec="k", label=f"{whirl} critical speed")
                for whirl, face in (("FW", "k"), ("BW", "white")) if whirl in marked]
    place_legend(ax, handles, legend)
    if title:
        ax.set_title(title)
    return fig


def _planar_shape(v_x: np.ndarray, v_y: np.ndarray) -> tuple[np.ndarray, str]:
    """Signed, normalised shape of one mode: the plane with more motion, its largest entry = 1.

    An undamped isotropic rotor's modes are real in each plane up to one complex factor (the
    y-plane a quarter period apart for whirl), so dividing by the largest entry leaves a real,
    signed shape; damping leaves a small imaginary part, which is dropped.
    """
    plane, v = ("x", v_x) if np.linalg.norm(v_x) >= np.linalg.norm(v_y) else ("y", v_y)
    return np.real(v / v[np.argmax(np.abs(v))]), plane


def plot_mode_shapes(
    modal_result: ModalResult,
    modes: Sequence[int] = (1, 2, 3),
    whirl: str | None = None,
    ax: Axes | None = None,
    title: str | None = None,
    legend: str | None = "outside",
) -> Figure:
    """Mode shapes along the shaft: normalised translation against axial position z.

    Parameters
    ----------
    modal_result
        From :func:`rotorlib.modal`.
    modes
        1-based mode numbers, counted in ascending frequency among all modes (a degenerate pair,
        such as the x and y members of a mode at rest, counts once) or, with ``whirl``, among the
        modes of that whirl sense only (``whirl="FW", modes=(1, 2, 3)``: the first three forward
        modes, as in the paper's Fig. 4).
    whirl : {None, "FW", "BW"}
    ax, legend
        As in :func:`plot_campbell`.
    title
        Default: the model and the speed.

    Notes
    -----
    Each shape is the translation of the plane with more motion, scaled so that its largest entry is
    1 (see ``_planar_shape``). Model nodes are dotted; lumped points (discs, couplings, journal
    sleeves) are marked by grey bars with their labels, bearings by triangles on the axis.

    Examples
    --------
    >>> from rotorlib import load_rotor, modal
    >>> r = modal(load_rotor("data/case1_friswell.toml"), 4000, model="lmm")
    >>> fig = plot_mode_shapes(r, modes=(1, 2, 3), whirl="FW")
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), ax.get_ylabel()
    ('axial position z (m)', 'normalised translation (-)')
    >>> [t.get_text() for t in ax.get_legend().get_texts()][:3]
    ['mode 1 FW, 13.99 Hz', 'mode 2 FW, 46.77 Hz', 'mode 3 FW, 120.73 Hz']
    >>> plt.close(fig)
    """
    if whirl not in (None, "FW", "BW"):
        raise InputError(f"plot_mode_shapes: whirl = {whirl!r}: allowed: None, 'FW' or 'BW'")
    f_all = modal_result.frequencies_hz
    if whirl is None:  # count a degenerate pair (same frequency to 1e-6) once
        pool = [i for i in range(len(f_all)) if i == 0 or f_all[i] > f_all[i - 1] * (1 + 1e-6)]
    else:
        pool = [i for i, w in enumerate(modal_result.whirl) if w == whirl]
    for k in modes:
        if not 1 <= k <= len(pool):
            raise InputError(
                f"plot_mode_shapes: mode {k}: allowed: 1..{len(pool)} "
                f"({'all' if whirl is None else whirl} modes at {modal_result.speed_rpm:g} rev/min)"
            )
    check_legend(legend)
    fig, ax = new_axes(ax)
    model = modal_result.model
    rotor = model.rotor
    z = np.asarray(model.z)
    for k in modes:
        i = pool[k - 1]
        shape = modal_result.shape(i + 1)
        u, _ = _planar_shape(shape["x"], shape["y"])
        f = modal_result.frequencies_hz[i]
        sense = modal_result.whirl[i]
        label = f"mode {k} {sense}, {f:.2f} Hz" if sense != "--" else f"mode {k}, {f:.2f} Hz"
        ax.plot(z, u, "-", color=mode_colour(k), label=label)
        ax.plot(z, u, ".", color=mode_colour(k), ms=5)
    ax.axhline(0, color="0.5", lw=0.8)
    node_z = rotor.node_z
    span = node_z[-1] - node_z[0]
    last_z, low = -np.inf, False
    for p in sorted(rotor.points, key=lambda p: p.node):
        zp = node_z[p.node - 1]
        ax.axvline(zp, color="0.6", lw=3, alpha=0.35, zorder=0)
        if p.label:
            low = (not low) and zp - last_z < 0.15 * span  # stagger labels of close points
            last_z = zp
            ax.annotate(
                p.label,
                (zp, 1.0),
                xycoords=("data", "axes fraction"),
                xytext=(0, -11 if low else -2),
                textcoords="offset points",
                ha="center",
                va="top",
                fontsize=7.5,
                color="0.3",
            )
    supports = [b.node for b in rotor.bearings] + [j.node for j in rotor.journals]
    for node in supports:
        ax.plot([node_z[node - 1]], [0], "^", color="k", ms=8, zorder=4, clip_on=False)
    ax.set_ylim(-1.15, 1.3)
    ax.set_xlabel("axial position z (m)")
    ax.set_ylabel("normalised translation (-)")
    handles, _ = ax.get_legend_handles_labels()
    if supports:
        handles.append(Line2D([], [], ls="", marker="^", color="k", ms=7, label="bearing"))
    place_legend(ax, handles, legend)
    ax.set_title(title or f"{model.kind.upper()}, {modal_result.speed_rpm:,.0f} rev/min")
    return fig

