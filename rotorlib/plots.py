"""Figures: the project's only plotting module (the numerical modules never import matplotlib).

Every figure function takes a result object of an analysis, draws on a new figure (or on ``ax``)
in the house style and returns the :class:`~matplotlib.figure.Figure`; :func:`save_figure` writes it
to :data:`rotorlib.paths.FIGURES` as a deterministic PNG (fixed dpi, no software or date metadata),
so that regenerating an unchanged figure leaves the file byte for byte the same.

Conventions: speeds in rev/min, frequencies in Hz, times in s, axial positions in m, **every
displacement and amplitude in µm** (:data:`DISPLACEMENT_UNIT`; peak-to-peak values, spectral
amplitudes, orbits and waveforms alike, whatever their size: a whip orbit of 3500 µm p-p and a
synchronous one of 20 µm read on one scale), journal positions in the equilibrium locus over the
clearance c (dimensionless). Every axis is labelled with its unit. Forward whirl (FW) is drawn
solid, backward whirl (BW) dashed, one colour per mode; fn1 references take mode 1's colour and fn2
mode 2's, in every figure. Regime categories have one colour each (:data:`CATEGORY_COLOURS`). Speeds
of a sweep that failed (contact with the bearing wall, divergence) are never left as silent gaps:
they are marked with black crosses (:data:`FAILED_STYLE`) and named in the legend.

Inputs are the library's result objects: a :class:`~rotorlib.sweeps.Sweep` (or a
``(sweep, speed_rpm)`` pair for one of its speeds), a :class:`~rotorlib.newmark.TimeResult`, a
:class:`~rotorlib.signal.Cascade`, :class:`~rotorlib.signal.Spectrum` or
:class:`~rotorlib.signal.Components`, a list of :class:`~rotorlib.statics.StaticEquilibrium`,
:class:`~rotorlib.regimes.RegimeRow` rows or the paper's Table 5 rows, and for Fig. 10 the linear
:class:`~rotorlib.response.UnbalanceResponse`.

Contents
--------
Style and output
    :data:`STYLE`, :func:`use_style`, :func:`style`, :func:`subplots`, :func:`save_figure`,
    :func:`figure_name`
Modal analysis
    :func:`plot_campbell` (Campbell diagram, critical speeds), :func:`plot_mode_shapes`
Speed sweeps (Figs. 7, 8, 10, 12, 15, 19, 22)
    :func:`plot_cascade_waterfall` (3-D spectrum cascade), :func:`plot_cascade_map` (the same as a
    colour map), :func:`plot_amplitude_frequency` (P-P amplitude against speed)
One speed (Figs. 13, 14, 16, 17, 20, 21, 23, 24)
    :func:`plot_waveform`, :func:`plot_orbit`, :func:`plot_poincare`,
    :func:`plot_orbits_and_poincare`, :func:`plot_spectrum`
Statics and regimes (Table 5)
    :func:`plot_equilibrium_locus`, :func:`plot_regime_bands`
Examples
    :func:`example_sweep` (a synthetic sweep for the doctests, not a rotor response)
"""

from __future__ import annotations

import contextlib
import functools
import itertools
import re
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any, NamedTuple

import matplotlib.pyplot as plt
import numpy as np
from matplotlib import patheffects
from matplotlib.axes import Axes
from matplotlib.colors import LogNorm, Normalize, to_hex, to_rgb
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Arc, Circle, Patch

from . import paths
from .errors import InputError
from .modal import CampbellResult, ModalResult
from .newmark import TimeResult
from .regimes import CATEGORIES, Regime, RegimeRow, classify, is_category
from .response import UnbalanceResponse
from .signal import Cascade, Components, Spectrum, amplitude_spectrum, cascade, named_components, poincare_points
from .statics import StaticEquilibrium
from .sweeps import Sweep

__all__ = [
    "CATEGORY_COLOURS",
    "DECAYING_COLOUR",
    "DISPLACEMENT_UNIT",
    "DPI",
    "FAILED_STYLE",
    "STYLE",
    "category_colour",
    "example_sweep",
    "figure_name",
    "plot_amplitude_frequency",
    "plot_campbell",
    "plot_cascade_map",
    "plot_cascade_waterfall",
    "plot_equilibrium_locus",
    "plot_mode_shapes",
    "plot_orbit",
    "plot_orbits_and_poincare",
    "plot_poincare",
    "plot_regime_bands",
    "plot_spectrum",
    "plot_waveform",
    "save_figure",
    "style",
    "subplots",
    "use_style",
]

# ---------------------------------------------------------------------------------------------
# Style and output
# ---------------------------------------------------------------------------------------------

DPI = 150
"""Resolution of saved figures (dots per inch), fixed: a saved PNG depends on its content only."""

STYLE: dict[str, object] = {
    "figure.figsize": (6.4, 4.0),
    "figure.dpi": 100,
    "figure.constrained_layout.use": True,
    "font.size": 10,
    "axes.titlesize": 10,
    "axes.labelsize": 10,
    "xtick.labelsize": 9,
    "ytick.labelsize": 9,
    "legend.fontsize": 8.5,
    "legend.framealpha": 0.9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.6,
    "lines.linewidth": 1.5,
    "lines.markersize": 4.5,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "savefig.dpi": DPI,
}
"""Matplotlib rc settings of the house style (readable fonts, light grid, constrained layout)."""

MODE_COLOURS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b")
"""One colour per mode number, the same in every figure."""

DISPLACEMENT_UNIT = "µm"
"""Unit of every displacement and amplitude drawn (metres in the results are multiplied by 1e6)."""

_UM = 1e6  # m -> µm

CATEGORY_COLOURS: dict[str, str] = {
    "synchronous": "#b5d8a3",
    "fn1": MODE_COLOURS[0],
    "fn2": MODE_COLOURS[1],
    "fn1+fn2": MODE_COLOURS[3],
    "other": "#bdbdbd",
}
"""One colour per regime category (:attr:`rotorlib.regimes.Regime.category`): stable synchronous
motion light green, fn1 the colour of mode 1, fn2 that of mode 2, both purple, other grey."""

DECAYING_COLOUR = "#fdd0a2"
"""A decaying transient (naming by modes): light orange, between the synchronous green and a whirl's colour."""


def category_colour(category: str) -> str:
    """The colour of a regime category (:attr:`rotorlib.regimes.Regime.category`), as a hex string: the one rule of
    every figure (regime bands here, atlas maps in :mod:`rotorlib.plots_atlas`).

    The paper's categories take :data:`CATEGORY_COLOURS`; ``decaying`` :data:`DECAYING_COLOUR`; a mode its number's
    colour (:data:`MODE_COLOURS`: mode k FW the k-th), a backward mode that colour half-way to white, and two modes
    together the mean of their colours.

    Examples
    --------
    >>> category_colour("fn1"), category_colour("mode 1 FW"), category_colour("mode 1 BW")
    ('#1f77b4', '#1f77b4', '#8fbbda')
    """
    if not is_category(category):
        raise InputError(f"category_colour: {category!r}: allowed: a regime category (one of {CATEGORIES}, "
                         "'decaying' or a mode label such as 'mode 1 FW'; rotorlib.regimes.is_category)")
    if category in CATEGORY_COLOURS:
        return to_hex(CATEGORY_COLOURS[category])
    if category == "decaying":
        return DECAYING_COLOUR
    rgbs = []
    for mode in category.split("+"):
        _, k, sense = mode.split()
        rgb = np.array(to_rgb(MODE_COLOURS[(int(k) - 1) % len(MODE_COLOURS)]))
        rgbs.append(0.5 * (rgb + 1.0) if sense == "BW" else rgb)
    return to_hex(np.mean(rgbs, axis=0))


FAILED_STYLE: dict[str, object] = {"marker": "x", "color": "k", "ms": 6, "mew": 1.5, "ls": ""}
"""How a failed speed of a sweep (contact, divergence) is marked."""

FAILED_LABEL = "failed speed (contact/divergence)"


def use_style() -> None:
    """Apply :data:`STYLE` to matplotlib for the rest of the session (a notebook's first cell).

    Examples
    --------
    >>> use_style()
    >>> plt.rcParams["font.size"]
    10.0
    """
    plt.rcParams.update(STYLE)


@contextlib.contextmanager
def style() -> Iterator[None]:
    """Context manager applying :data:`STYLE` inside a ``with`` block only.

    Examples
    --------
    >>> with style():
    ...     fig, ax = plt.subplots()
    >>> fig.get_layout_engine() is not None   # constrained layout, from the style
    True
    >>> plt.close(fig)
    """
    # only the style's own keys are saved and restored: plt.rc_context restores every rcParam, "interactive" and
    # "backend" among them, so that a figure drawn inside it in a fresh Jupyter kernel (whose inline backend turns
    # interactive mode on when the first figure is made) turned interactive mode off again on the way out, and the
    # notebook showed no figure after its first one
    old = {k: plt.rcParams[k] for k in STYLE}
    plt.rcParams.update(STYLE)
    try:
        yield
    finally:
        plt.rcParams.update(old)


def subplots(nrows: int = 1, ncols: int = 1, **kwargs) -> tuple[Figure, Axes | np.ndarray]:
    """``matplotlib.pyplot.subplots`` in the house style, for panels the figure functions fill.

    Examples
    --------
    >>> fig, (left, right) = subplots(1, 2, figsize=(10, 4), sharey=True)
    >>> len(fig.axes), fig.get_layout_engine() is not None
    (2, True)
    >>> plt.close(fig)
    """
    with style():
        return plt.subplots(nrows, ncols, **kwargs)


def _new_axes(ax: Axes | None) -> tuple[Figure, Axes]:
    if ax is not None:
        return ax.figure, ax
    fig, ax = subplots()
    return fig, ax


def _colour(mode: int) -> str:
    return MODE_COLOURS[(mode - 1) % len(MODE_COLOURS)]


LEGEND_PLACES = ("outside", "inside", None)


def _check_legend(where: str | None) -> None:
    if where not in LEGEND_PLACES:
        raise InputError(f"legend = {where!r}: allowed: one of {LEGEND_PLACES}")


def _legend(ax: Axes, handles: list, where: str | None) -> None:
    """Legend right of the axes (``"outside"``), at matplotlib's best place inside, or none."""
    _check_legend(where)
    if where == "outside":
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    elif where == "inside":
        ax.legend(handles=handles, loc="best")


def save_figure(fig: Figure, name: str, folder: str | Path | None = None) -> Path:
    """Write ``fig`` as ``<folder>/<name>.png`` deterministically and return the path.

    Parameters
    ----------
    fig
        The figure.
    name
        File name, with or without ``.png``, without folders (e.g. ``"fig03_campbell_case1"``).
    folder
        Default :data:`rotorlib.paths.FIGURES` (``ROTORLIB_FIGURES`` overrides it); created if
        missing.

    Notes
    -----
    The dpi is fixed (:data:`DPI`) and the PNG carries no ``Software`` entry (matplotlib writes no
    date into PNGs), so saving the same figure twice gives the same bytes.

    Examples
    --------
    >>> import tempfile
    >>> fig, ax = plt.subplots()
    >>> _ = ax.plot([0, 1], [0, 1])
    >>> folder = Path(tempfile.mkdtemp())
    >>> first = save_figure(fig, "line", folder).read_bytes()
    >>> save_figure(fig, "line.png", folder).read_bytes() == first, (folder / "line.png").exists()
    (True, True)
    >>> save_figure(fig, "sub/line", folder)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    rotorlib.errors.InputError: save_figure: name = 'sub/line': allowed: a file name without ...
    >>> plt.close(fig)
    """
    stem = name[:-4] if name.endswith(".png") else name
    if not stem or "/" in stem or "\\" in stem or "." in stem:
        raise InputError(
            f"save_figure: name = {name!r}: allowed: a file name without folders, "
            "ending in .png or without suffix"
        )
    out_dir = Path(paths.FIGURES if folder is None else folder)
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / f"{stem}.png"
    fig.savefig(path, format="png", dpi=DPI, metadata={"Software": None})
    return path


_FIGURE = re.compile(r"(?:fig(?:ure)?\.?\s*)?0*(\d{1,2})([a-z]?)", re.IGNORECASE)


def figure_name(paper_figure: str | int, what: str) -> str:
    """Deterministic file stem for a figure reproducing one of the paper's: ``fig07a_cascade_lmm``.

    Parameters
    ----------
    paper_figure
        The paper's figure and panel: ``"7a"``, ``"Fig. 15b"``, ``12``.
    what
        A few words saying what is drawn; lower-cased, every run of other characters than letters
        and digits becomes one ``_``.

    Examples
    --------
    >>> figure_name("7a", "cascade LMM"), figure_name("Fig. 15d", "elaborate cascade, LC2"), figure_name(12, "p-p")
    ('fig07a_cascade_lmm', 'fig15d_elaborate_cascade_lc2', 'fig12_p_p')
    >>> figure_name("7.1", "x")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    rotorlib.errors.InputError: figure_name: paper_figure = '7.1': allowed: a figure number and ... e.g. '7a'
    """
    m = _FIGURE.fullmatch(str(paper_figure).strip())
    if m is None:
        raise InputError(
            f"figure_name: paper_figure = {paper_figure!r}: allowed: a figure number and optional panel letter, "
            "e.g. '7a'"
        )
    slug = re.sub(r"[^a-z0-9]+", "_", str(what).lower()).strip("_")
    if not slug:
        raise InputError(f"figure_name: what = {what!r}: allowed: a description with letters or digits")
    return f"fig{int(m.group(1)):02d}{m.group(2).lower()}_{slug}"


# ---------------------------------------------------------------------------------------------
# Modal analysis
# ---------------------------------------------------------------------------------------------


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
    ('Speed (rev/min)', 'Frequency (Hz)')
    >>> plt.close(fig)
    """
    _check_legend(legend)
    fig, ax = _new_axes(ax)
    speeds = np.asarray(result.speeds_rpm)
    k = result.forward_hz.shape[1] if n_modes is None else min(n_modes, result.forward_hz.shape[1])
    for j in range(k):
        c = _colour(j + 1)
        ax.plot(speeds, result.forward_hz[:, j], "-", color=c)
        ax.plot(speeds, result.backward_hz[:, j], "--", color=c)
    top = max_hz if max_hz is not None else 1.05 * float(np.max(result.forward_hz[:, :k]))
    ax.plot(speeds, speeds / 60, ":", color="0.35", lw=1.2)
    if critical_speeds:
        for whirl, face in (("FW", "k"), ("BW", "white")):
            for s in result.critical_speeds_rpm.get(whirl, []):
                if s / 60 > top:
                    continue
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
    ax.set_xlabel("Speed (rev/min)")
    ax.set_ylabel("Frequency (Hz)")
    handles = [Line2D([], [], color=_colour(j + 1), label=f"mode {j + 1}") for j in range(k)]
    handles += [
        Line2D([], [], color="k", ls="-", label="FW"),
        Line2D([], [], color="k", ls="--", label="BW"),
        Line2D([], [], color="0.35", ls=":", label="1x (speed / 60)"),
    ]
    if critical_speeds:
        handles += [
            Line2D([], [], ls="", marker="o", mfc="k", mec="k", label="FW critical speed"),
            Line2D([], [], ls="", marker="o", mfc="white", mec="k", label="BW critical speed"),
        ]
    _legend(ax, handles, legend)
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
    ('Axial position z (m)', 'Normalised translation (-)')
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
    _check_legend(legend)
    fig, ax = _new_axes(ax)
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
        ax.plot(z, u, "-", color=_colour(k), label=label)
        ax.plot(z, u, ".", color=_colour(k), ms=5)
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
    ax.set_xlabel("Axial position z (m)")
    ax.set_ylabel("Normalised translation (-)")
    handles, _ = ax.get_legend_handles_labels()
    handles.append(Line2D([], [], ls="", marker="^", color="k", ms=7, label="bearing"))
    _legend(ax, handles, legend)
    ax.set_title(title or f"{model.kind.upper()}, {modal_result.speed_rpm:,.0f} rev/min")
    return fig


# ---------------------------------------------------------------------------------------------
# Inputs of the response figures: checked once, here
# ---------------------------------------------------------------------------------------------


def _styled(func):
    """Run a figure function inside :func:`style`, so that its look does not depend on the session's rcParams."""

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        with style():
            return func(*args, **kwargs)

    return wrapper


class _Run(NamedTuple):
    """One speed's record, from a TimeResult or a (Sweep, speed) pair."""

    speed_rpm: float
    t: np.ndarray  # (n,) s, sample 0 at shaft angle 0
    q: np.ndarray  # (n, n_dofs) m
    dofs: tuple[str, ...]
    steps_per_rev: int
    clearance: float | None  # m
    journal_node: int | None
    fn_ref_hz: tuple[float | None, float | None]

    @property
    def revolutions(self) -> int:
        return len(self.t) // self.steps_per_rev

    def signal(self, dof: str) -> np.ndarray:
        return self.q[:, self.dofs.index(dof)]


def _finite_or_none(v: Any) -> float | None:
    return None if v is None or not np.isfinite(v) else float(v)


def _fn_pair(fn_ref_hz: Sequence[float | None] | None, where: str) -> tuple[float | None, float | None]:
    if fn_ref_hz is None:
        return None, None
    try:
        f1, f2 = fn_ref_hz
        out = (_finite_or_none(f1), _finite_or_none(f2))
    except (TypeError, ValueError):
        raise InputError(f"{where}: fn_ref_hz = {fn_ref_hz!r}: allowed: (fn1, fn2) in Hz, either may be None") from None
    if any(f is not None and f <= 0 for f in out):
        raise InputError(f"{where}: fn_ref_hz = {fn_ref_hz!r}: allowed: frequencies > 0 Hz or None")
    return out


def _sweep_clearance(sw: Sweep) -> float | None:
    try:
        return sw.clearance  # the only film's (several films: None, as for a record without one)
    except (KeyError, TypeError, ValueError):
        return None


def _sweep_journal(sw: Sweep) -> int | None:
    try:
        return sw.journal_node
    except (KeyError, TypeError, ValueError):
        return None


def _speed_index(sw: Sweep, speed_rpm: Any, where: str, ok: bool = True) -> int:
    """Index of a swept speed given exactly (to 1e-6 relative); with ``ok``, one that ran to the end."""
    try:
        s = float(speed_rpm)
    except (TypeError, ValueError):
        s = float("nan")
    speeds = sw.speeds_rpm
    if len(speeds) == 0:
        raise InputError(f"{where}: the sweep has no speeds: allowed: a sweep with at least one speed")
    i = int(np.argmin(np.abs(speeds - s))) if np.isfinite(s) else 0
    if not np.isfinite(s) or abs(speeds[i] - s) > 1e-6 * max(abs(s), 1.0):
        raise InputError(
            f"{where}: speed {speed_rpm!r} rev/min is not in the sweep: allowed: one of its {len(speeds)} speeds, "
            f"{speeds.min():g} to {speeds.max():g} rev/min (nearest: {speeds[i]:g})"
        )
    if ok and not sw.ok[i]:
        why = sw.errors.get(float(speeds[i]), f"status {int(sw.status[i])}")
        raise InputError(f"{where}: speed {speeds[i]:g} rev/min failed in the sweep ({why}): allowed: a speed that "
                         "ran to the end")
    return i


def _run(source: Any, where: str) -> _Run:
    if isinstance(source, TimeResult):
        return _Run(float(source.speed_rpm), np.asarray(source.t), np.asarray(source.q), tuple(source.dofs),
                    int(source.steps_per_rev), None, None, (None, None))
    if isinstance(source, tuple | list) and len(source) == 2 and isinstance(source[0], Sweep):
        sw = source[0]
        i = _speed_index(sw, source[1], where)
        return _Run(float(sw.speeds_rpm[i]), sw.time(i), sw.q[i], tuple(sw.dofs), int(sw.steps_per_rev),
                    _sweep_clearance(sw), _sweep_journal(sw), _fn_pair(sw.fn_ref_hz, where))
    if isinstance(source, Sweep):
        raise InputError(f"{where}: got a whole Sweep: allowed: a (sweep, speed_rpm) pair or a TimeResult")
    raise InputError(f"{where}: got {type(source).__name__}: allowed: a TimeResult or a (Sweep, speed_rpm) pair")


def _check_dof(dofs: Sequence[str], dof: Any, where: str) -> str:
    if dof not in dofs:
        raise InputError(f"{where}: DOF {dof!r} was not recorded: allowed: {', '.join(dofs)}")
    return dof


def _default_dof(dofs: Sequence[str], journal_node: int | None) -> str:
    """The journal's y (the paper's DOF throughout), else the first recorded y, else the first DOF."""
    if journal_node is not None and f"y{journal_node}" in dofs:
        return f"y{journal_node}"
    return next((d for d in dofs if d.startswith("y")), dofs[0])


def _xy_dofs(dofs: Sequence[str], node: Any, journal_node: int | None, where: str) -> tuple[str, str, int]:
    if node is None:
        node = journal_node
        if node is None or f"x{node}" not in dofs:
            node = next((int(d[1:]) for d in dofs if d.startswith("x") and f"y{d[1:]}" in dofs), None)
        if node is None:
            raise InputError(f"{where}: no node has both x and y recorded: allowed: a record with x<n> and y<n>")
    nodes = sorted({int(d[1:]) for d in dofs if d[0] == "x" and f"y{d[1:]}" in dofs})
    if isinstance(node, bool) or not isinstance(node, int | np.integer) or f"x{node}" not in dofs \
            or f"y{node}" not in dofs:
        raise InputError(f"{where}: node {node!r} has no recorded x and y: allowed: {nodes}")
    return f"x{node}", f"y{node}", int(node)


def _speed_mask(speeds: np.ndarray, speed_range: Sequence[float] | None, where: str) -> np.ndarray:
    if speed_range is None:
        if len(speeds) == 0:
            raise InputError(f"{where}: no speeds: allowed: at least one speed")
        return np.ones(len(speeds), dtype=bool)
    try:
        lo, hi = (float(v) for v in speed_range)
    except (TypeError, ValueError):
        raise InputError(f"{where}: speed_range = {speed_range!r}: allowed: (low, high) in rev/min") from None
    if not (np.isfinite(lo) and np.isfinite(hi) and lo <= hi):
        raise InputError(f"{where}: speed_range = {speed_range!r}: allowed: finite (low, high) with low <= high")
    tol = 1e-9 * max(abs(hi), 1.0)
    mask = (speeds >= lo - tol) & (speeds <= hi + tol)
    if not mask.any():
        span = f"{speeds.min():g} to {speeds.max():g}" if len(speeds) else "none"
        raise InputError(f"{where}: speed_range = ({lo:g}, {hi:g}) rev/min holds no speed: allowed: a range meeting "
                         f"the speeds ({span} rev/min)")
    return mask


def _edges(centres: np.ndarray) -> np.ndarray:
    """Cell edges midway between centres (ends half a step out), for pcolormesh."""
    c = np.asarray(centres, dtype=float)
    if c.size == 1:
        half = max(abs(c[0]) * 0.01, 0.5)
        return np.array([c[0] - half, c[0] + half])
    mid = 0.5 * (c[1:] + c[:-1])
    return np.concatenate([[c[0] - (mid[0] - c[0])], mid, [c[-1] + (c[-1] - mid[-1])]])


_HALO = [patheffects.withStroke(linewidth=2.2, foreground="white")]
_DARK_HALO = [patheffects.withStroke(linewidth=2.0, foreground="black")]


def _failed_on_axis(ax: Axes, speeds: np.ndarray, colour: str = "k", label: str = FAILED_LABEL) -> None:
    """Crosses just above the speed axis at failed speeds (whatever the y scale)."""
    if len(speeds):
        style_ = {**FAILED_STYLE, "color": colour}
        ax.plot(speeds, np.full(len(speeds), 0.03), transform=ax.get_xaxis_transform(), clip_on=False,
                label=label, zorder=6, **style_)


def _component_colour(coefficients: tuple[int, int, int] | None) -> str:
    if coefficients is None:
        return "0.5"
    _, b, c = coefficients
    if b and c:
        return CATEGORY_COLOURS["fn1+fn2"]
    return CATEGORY_COLOURS["fn1"] if b else CATEGORY_COLOURS["fn2"] if c else "k"


def _speed_components(sw: Sweep, i: int, dof: str, fn_ref: tuple[float | None, float | None]) -> Components:
    """Named lines of one speed's record (the library's spectrum and naming, nothing computed here)."""
    fr = float(sw.speeds_rpm[i]) / 60
    spec = amplitude_spectrum(sw.signal(dof)[i], sw.steps_per_rev * fr)
    return named_components(spec, fr, *fn_ref)


# ---------------------------------------------------------------------------------------------
# Speed sweeps: spectrum cascades
# ---------------------------------------------------------------------------------------------


class _CascadeData(NamedTuple):
    speeds_rpm: np.ndarray  # every selected speed, failed ones included
    freq_hz: np.ndarray
    amplitude: np.ndarray  # (n_speeds, n_freq) m, NaN rows at failed speeds
    ok: np.ndarray  # which rows have a spectrum
    fn_ref_hz: tuple[float | None, float | None]
    dof: str | None
    sweep: Sweep | None


def _default_f_max(fr_max: float, fn_ref: tuple[float | None, float | None]) -> float:
    return 1.25 * max([fr_max, *(f for f in fn_ref if f is not None)])


def _cascade_data(source: Any, dof: str | None, speed_range: Sequence[float] | None, f_max_hz: float | None,
                  df_hz: float | None, fn_ref_hz: Sequence[float | None] | None, where: str,
                  max_lines: int | None = None) -> _CascadeData:
    if isinstance(source, Sweep):
        sw = source
        dof = _check_dof(sw.dofs, dof, where) if dof is not None else _default_dof(sw.dofs, _sweep_journal(sw))
        fn_ref = _fn_pair(sw.fn_ref_hz if fn_ref_hz is None else fn_ref_hz, where)
        sel = np.flatnonzero(_speed_mask(sw.speeds_rpm, speed_range, where))
        ok = sw.ok[sel]
        if not ok.any():
            raise InputError(f"{where}: every speed in the range failed ({len(sel)} speeds, see sweep.errors): "
                             "allowed: a range with at least one speed that ran to the end")
        if max_lines is not None and ok.sum() > max_lines:  # keep the failed ones: they are marked, not drawn
            keep = np.flatnonzero(ok)[np.unique(np.round(np.linspace(0, ok.sum() - 1, max_lines)).astype(int))]
            sel = np.sort(np.concatenate([sel[keep], sel[~ok]]))
            ok = sw.ok[sel]
        good = sel[ok]
        speeds_ok = sw.speeds_rpm[good]
        nyquist = sw.steps_per_rev * speeds_ok.min() / 60 / 2
        f_max = min(_default_f_max(speeds_ok.max() / 60, fn_ref), nyquist) if f_max_hz is None else f_max_hz
        c = cascade(sw.signal(dof)[good], speeds_ok, sw.steps_per_rev, f_max_hz=f_max, df_hz=df_hz)
        amp = np.full((len(sel), len(c.freq_hz)), np.nan)
        amp[ok] = c.amplitude
        return _CascadeData(sw.speeds_rpm[sel], c.freq_hz, amp, ok, fn_ref, dof, sw)
    if isinstance(source, Cascade):
        fn_ref = _fn_pair(fn_ref_hz, where)
        speeds = np.asarray(source.speeds_rpm, dtype=float)
        mask = _speed_mask(speeds, speed_range, where)
        freq = np.asarray(source.freq_hz, dtype=float)
        f_max = _default_f_max(speeds[mask].max() / 60, fn_ref) if f_max_hz is None else float(f_max_hz)
        if not f_max > 0:
            raise InputError(f"{where}: f_max_hz = {f_max_hz!r}: allowed: a frequency > 0 Hz")
        keep = freq <= f_max * (1 + 1e-12)
        amp = np.asarray(source.amplitude, dtype=float)[mask][:, keep]
        rows = np.flatnonzero(mask)
        if max_lines is not None and len(rows) > max_lines:
            pick = np.unique(np.round(np.linspace(0, len(rows) - 1, max_lines)).astype(int))
            rows, amp = rows[pick], amp[pick]
        return _CascadeData(speeds[rows], freq[keep], amp, np.ones(len(rows), dtype=bool), fn_ref, dof, None)
    raise InputError(f"{where}: got {type(source).__name__}: allowed: a Sweep or a Cascade")


_SCALES = ("log", "linear")


def _max_pool(A: np.ndarray, f_edges: np.ndarray, max_rows: int) -> tuple[np.ndarray, np.ndarray]:
    """Merge frequency bins in blocks of k, keeping each block's largest amplitude, to at most ``max_rows``.

    A display step, not an analysis: a cascade on its finest grid has thousands of bins, more than the
    axes have pixel rows, and an image resampled to the screen either drops bins (a line one bin wide
    then comes and goes from speed to speed) or averages them (lines fade). The maximum of each block
    keeps every line at its height; the frequency of a line is then known to a block (``k df``).
    """
    n = A.shape[1]
    k = -(-n // max_rows)
    if k <= 1:
        return A, f_edges
    m = -(-n // k)
    pad = np.full((A.shape[0], m * k - n), -np.inf)
    with np.errstate(invalid="ignore"):
        pooled = np.concatenate([A, pad], axis=1).reshape(A.shape[0], m, k).max(axis=2)
    edges = np.append(f_edges[::k][:m], f_edges[-1])
    return pooled, edges


def _check_choice(value: Any, allowed: Sequence, where: str, name: str) -> None:
    if value not in allowed:
        raise InputError(f"{where}: {name} = {value!r}: allowed: one of {tuple(allowed)}")


def _order_label(k: float) -> str:
    return f"{k:g}x"


def _annotation_speeds(data: _CascadeData, speeds: Sequence[float], where: str) -> list[int]:
    """Sweep indices of the speeds whose components are named; each must be a drawn, successful speed."""
    if len(speeds) and data.sweep is None:
        raise InputError(f"{where}: annotate_speeds needs the records: allowed: a Sweep (not a Cascade) as source")
    out = []
    for s in speeds:
        i = _speed_index(data.sweep, s, where)
        if not data.speeds_rpm.min() <= data.sweep.speeds_rpm[i] <= data.speeds_rpm.max():
            raise InputError(f"{where}: annotate speed {s:g} rev/min lies outside the drawn range "
                             f"{data.speeds_rpm.min():g} to {data.speeds_rpm.max():g} rev/min: allowed: a speed in it")
        out.append(i)
    return out


@_styled
def plot_cascade_map(
    source: Sweep | Cascade,
    dof: str | None = None,
    f_max_hz: float | None = None,
    speed_range: Sequence[float] | None = None,
    ax: Axes | None = None,
    *,
    scale: str = "log",
    decades: float = 3.0,
    vmax_um: float | None = None,
    cmap: str = "viridis",
    orders: Sequence[float] = (0.5, 1.0),
    fn_ref_hz: Sequence[float | None] | None = None,
    annotate_speeds: Sequence[float] = (),
    max_labels: int = 6,
    df_hz: float | None = None,
    max_rows: int = 600,
    colorbar: bool = True,
    title: str | None = None,
) -> Figure:
    """Spectrum cascade as a colour map: speed across, frequency up, amplitude in colour (µm).

    The 2-D companion of :func:`plot_cascade_waterfall` (the paper's Figs. 7, 8, 15, 19b, 22b): every
    swept speed is one column, so transitions (whirl onset, whip lock-in at fn1) read as where a
    horizontal or sloped ridge starts. Lines of the orders ``k x`` (``f = k speed / 60``; 1x is fr, 0.5x
    half-speed whirl) are dashed and labelled, the references fn1 and fn2 dotted in the colours of
    modes 1 and 2.

    Parameters
    ----------
    source
        A sweep (the spectra of ``dof`` are computed by :func:`rotorlib.signal.cascade` over the
        speeds in ``speed_range`` only), or a :class:`~rotorlib.signal.Cascade` already computed.
    dof
        Recorded DOF of a sweep; default the journal's y (the paper's). With a Cascade, a label only.
    f_max_hz
        Top of the frequency axis; default 1.25 times the larger of the highest fr and fn2 (the lowest
        drawn speed's Nyquist frequency at most).
    speed_range
        ``(low, high)`` rev/min, both included: an "elaborate cascade" (Figs. 7b, 7c, 15c, 15d).
    ax
        Draw on these axes instead of a new figure.
    scale : {"log", "linear"}
        Colour scale; ``"log"`` spans ``decades`` decades below ``vmax_um`` (lower amplitudes take the
        lowest colour).
    decades, vmax_um
        Log range and the top of the colour scale in µm (default: the largest amplitude drawn).
    cmap
        Matplotlib colour map.
    orders
        The ``k x`` lines drawn.
    fn_ref_hz
        ``(fn1, fn2)`` references in Hz (either may be None); default a sweep's ``fn_ref_hz``.
    annotate_speeds
        Swept speeds (rev/min) whose named components (:func:`rotorlib.signal.named_components` of
        that speed's spectrum) are marked and written on the map, the ``max_labels`` strongest each.
    df_hz
        Frequency grid step of :func:`~rotorlib.signal.cascade` (default its finest native resolution).
    max_rows
        At most this many frequency cells are drawn: finer grids are merged in blocks, each showing
        its largest amplitude, so that no line is lost between the screen's pixel rows (``_max_pool``).
    colorbar
        Draw a colour bar labelled in µm.
    title
        Axes title (default: the DOF).

    Notes
    -----
    The map is one image (:meth:`~matplotlib.axes.Axes.pcolorfast`, cell edges midway between
    speeds), so 300 speeds draw about as fast as 10. A failed speed (contact, divergence) keeps an empty, cross-hatched
    column with a cross under it, named in the legend.

    Examples
    --------
    >>> fig = plot_cascade_map(example_sweep(failed_rpm=(3000,)), annotate_speeds=[5000])
    >>> ax, bar = fig.axes
    >>> ax.get_xlabel(), ax.get_ylabel(), bar.get_ylabel()
    ('Speed (rev/min)', 'Frequency (Hz)', 'Amplitude (µm)')
    >>> [t.get_text() for t in ax.texts][:4]
    ['0.5x', '1x (fr)', 'fn1 28.6 Hz', 'fn2 105 Hz']
    >>> [t.get_text() for t in ax.get_legend().get_texts()]
    ['failed speed (contact/divergence)']
    >>> plt.close(fig)
    """
    where = "plot_cascade_map"
    _check_choice(scale, _SCALES, where, "scale")
    data = _cascade_data(source, dof, speed_range, f_max_hz, df_hz, fn_ref_hz, where)
    picks = _annotation_speeds(data, annotate_speeds, where)
    fig, ax = _new_axes(ax)
    A = data.amplitude * _UM
    top = float(np.nanmax(A)) if vmax_um is None else float(vmax_um)
    if not top > 0:
        raise InputError(f"{where}: the largest amplitude is {top:g} µm: allowed: a response with motion "
                         "(or vmax_um > 0)")
    if scale == "log":
        if not decades > 0:
            raise InputError(f"{where}: decades = {decades!r}: allowed: a number > 0")
        norm = LogNorm(top / 10**decades, top)
        A = np.where(np.isnan(A), np.nan, np.clip(A, top / 10**decades, None))
    else:
        norm = Normalize(0.0, top)
    x_edges, f_edges = _edges(data.speeds_rpm), _edges(data.freq_hz)
    f_top = float(data.freq_hz[-1])
    A, f_edges = _max_pool(A, f_edges, int(max_rows))
    # one image (pcolorfast: an AxesImage on a uniform grid, a PcolorImage on a rectilinear one), not a mesh of
    # a million quads: drawing time does not grow with the number of speeds
    mesh = ax.pcolorfast(x_edges, f_edges, np.ma.masked_invalid(A.T), norm=norm, cmap=cmap)
    s0, s1 = float(x_edges[0]), float(x_edges[-1])
    for k in orders:
        end = min(s1, 0.97 * f_top * 60 / k)
        ax.plot([s0, s1], [k * s0 / 60, k * s1 / 60], "--", color="white", lw=0.8, alpha=0.6)
        ax.annotate(_order_label(k) + (" (fr)" if k == 1 else ""), (end, k * end / 60), xytext=(-3, 3),
                    textcoords="offset points", ha="right", va="bottom", fontsize=8, color="white",
                    path_effects=_DARK_HALO)
    for j, f in enumerate(data.fn_ref_hz):
        if f is not None and f <= f_top:
            ax.axhline(f, ls=":", lw=1.1, color=MODE_COLOURS[j], alpha=0.9)
            ax.annotate(f"fn{j + 1} {f:.3g} Hz", (s0, f), xytext=(3, 2), textcoords="offset points", fontsize=8,
                        color=MODE_COLOURS[j], va="bottom", path_effects=_HALO)
    failed = data.speeds_rpm[~data.ok]
    for s in failed:
        i = int(np.flatnonzero(data.speeds_rpm == s)[0])
        ax.axvspan(x_edges[i], x_edges[i + 1], facecolor="white", edgecolor="0.3", hatch="xxx", lw=0, zorder=1.5)
    _failed_on_axis(ax, failed)
    for i in picks:
        s = float(data.sweep.speeds_rpm[i])
        comps = _speed_components(data.sweep, i, data.dof, data.fn_ref_hz)
        named = [p for p in comps.peaks if p.name is not None and p.freq_hz <= f_top][:max_labels]
        ax.axvline(s, color="white", lw=0.6, alpha=0.6)
        for p in named:
            ax.plot([s], [p.freq_hz], "o", mfc="none", mec="white", ms=4, mew=1)
            ax.annotate(p.name, (s, p.freq_hz), xytext=(4, 0), textcoords="offset points", fontsize=7,
                        va="center", color="white", path_effects=_DARK_HALO)
    if colorbar:
        fig.colorbar(mesh, ax=ax, label=f"Amplitude ({DISPLACEMENT_UNIT})")
    ax.set_xlim(s0, s1)
    ax.set_ylim(0, f_top)
    ax.set_xlabel("Speed (rev/min)")
    ax.set_ylabel("Frequency (Hz)")
    ax.grid(False)
    if len(failed):
        ax.legend(loc="upper left", framealpha=0.9)
    ax.set_title(title if title is not None else (f"Spectrum cascade of {data.dof}" if data.dof else ""))
    return fig


@_styled
def plot_cascade_waterfall(
    source: Sweep | Cascade,
    dof: str | None = None,
    f_max_hz: float | None = None,
    speed_range: Sequence[float] | None = None,
    ax: Axes | None = None,
    *,
    max_lines: int = 50,
    hidden: bool = True,
    orders: Sequence[float] = (0.5, 1.0),
    fn_ref_hz: Sequence[float | None] | None = None,
    annotate_speeds: Sequence[float] = (),
    max_labels: int = 4,
    df_hz: float | None = None,
    view: tuple[float, float] = (28.0, -58.0),
    colour: str = "#1f3d7a",
    title: str | None = None,
) -> Figure:
    """Spectrum cascade as a 3-D waterfall: frequency (Hz) x speed (rev/min) x amplitude (µm).

    The paper's Figs. 7a, 8a, 15b, 19b, 22b: one amplitude spectrum per speed, stacked in depth. The
    lines of the orders ``k x`` (1x = fr) and the references fn1, fn2 are drawn on the base plane
    (amplitude 0), dashed and dotted, labelled.

    Parameters
    ----------
    source, dof, f_max_hz, speed_range, orders, fn_ref_hz, df_hz
        As in :func:`plot_cascade_map`.
    ax
        A 3-D axes (``projection="3d"``) to draw on, instead of a new figure.
    max_lines
        At most this many spectra are drawn: when the range holds more successful speeds, every
        ``n``-th is taken, evenly in index with the first and last kept (for an evenly spaced sweep,
        evenly in speed), and only those are transformed. Narrow ``speed_range`` to see every speed of
        a transition.
    hidden
        Fill each spectrum white down to the base, so that nearer spectra hide farther ones (the
        classic waterfall); False draws bare lines.
    annotate_speeds, max_labels
        Drawn speeds whose named components are written at their peaks.
    view
        ``(elevation, azimuth)`` in degrees.
    colour
        Colour of the spectra.
    title
        Axes title (default: the DOF).

    Notes
    -----
    Failed speeds in the range are drawn as a row of crosses across the base plane, named in the
    legend.

    Examples
    --------
    >>> fig = plot_cascade_waterfall(example_sweep(), max_lines=4)
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), ax.get_ylabel(), ax.get_zlabel()
    ('Frequency (Hz)', 'Speed (rev/min)', 'Amplitude (µm)')
    >>> fig.canvas.draw(); len(ax.collections[0].get_paths())          # 4 of the 6 speeds drawn
    4
    >>> plt.close(fig)
    """
    where = "plot_cascade_waterfall"
    if isinstance(max_lines, bool) or not isinstance(max_lines, int | np.integer) or max_lines < 2:
        raise InputError(f"{where}: max_lines = {max_lines!r}: allowed: an integer >= 2")
    if ax is not None and getattr(ax, "name", "") != "3d":
        raise InputError(f"{where}: ax is a 2-D axes: allowed: None or an axes made with projection='3d'")
    data = _cascade_data(source, dof, speed_range, f_max_hz, df_hz, fn_ref_hz, where, max_lines=int(max_lines))
    picks = _annotation_speeds(data, annotate_speeds, where)
    if ax is None:
        fig = plt.figure(figsize=(7.2, 5.4))
        ax = fig.add_subplot(projection="3d")
    fig = ax.figure
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # the 3-D toolkit only when drawn

    f = data.freq_hz
    f_top = float(f[-1])
    A = data.amplitude * _UM
    speeds = data.speeds_rpm
    verts = []
    for s, a in zip(speeds[data.ok], A[data.ok], strict=True):
        # closed down to the base at both ends, so the white fill hides what lies behind
        verts.append(np.column_stack([np.r_[f[0], f, f_top], np.full(len(f) + 2, s), np.r_[0.0, a, 0.0]]))
    poly = Poly3DCollection(verts, facecolors="white" if hidden else "none", edgecolors=colour, linewidths=0.7,
                            zorder=1)
    ax.add_collection3d(poly)
    # the reference lines lie on the base plane, behind most spectra: drawn last, so that they stay visible
    ax.computed_zorder = False
    on_top = {"zorder": 4}
    s0, s1 = float(speeds.min()), float(speeds.max())
    for k in orders:
        end = min(s1, f_top * 60 / k)
        if end > s0:
            ax.plot([k * s0 / 60, k * end / 60], [s0, end], [0, 0], "--", color="k", lw=1.0, **on_top)
            ax.text(k * end / 60, end, 0, " " + _order_label(k) + (" (fr)" if k == 1 else ""), fontsize=8,
                    path_effects=_HALO, **on_top)
    for j, fn in enumerate(data.fn_ref_hz):
        if fn is not None and fn <= f_top:
            ax.plot([fn, fn], [s0, s1], [0, 0], ":", color=MODE_COLOURS[j], lw=1.6, **on_top)
            # at the near end: the order labels sit at the far end, where 0.5x meets fn1
            ax.text(fn, s0, 0, f"fn{j + 1} ", color=MODE_COLOURS[j], fontsize=8, ha="right", va="top",
                    path_effects=_HALO, **on_top)
    failed = speeds[~data.ok]
    for n, s in enumerate(failed):
        ax.plot(np.linspace(0, f_top, 15), np.full(15, s), np.zeros(15), label=FAILED_LABEL if n == 0 else None,
                **FAILED_STYLE, **on_top)
    for i in picks:
        s = float(data.sweep.speeds_rpm[i])
        comps = _speed_components(data.sweep, i, data.dof, data.fn_ref_hz)
        for p in [p for p in comps.peaks if p.name is not None and p.freq_hz <= f_top][:max_labels]:
            ax.text(p.freq_hz, s, p.amplitude * _UM, p.name, fontsize=7, color=_component_colour(p.coefficients),
                    path_effects=_HALO, **on_top)
    ax.set_xlim(0, f_top)
    ax.set_ylim(s0, s1)
    ax.set_zlim(0, 1.05 * float(np.nanmax(A)))
    ax.set_xlabel("Frequency (Hz)")
    ax.set_ylabel("Speed (rev/min)")
    ax.set_zlabel(f"Amplitude ({DISPLACEMENT_UNIT})")
    ax.view_init(*view)
    ax.set_box_aspect((1.0, 1.25, 0.6), zoom=1.08)
    total = len(data.sweep.speeds_rpm[_speed_mask(data.sweep.speeds_rpm, speed_range, where)]) \
        if data.sweep is not None else len(speeds)
    ax.text2D(0.02, 0.97, f"{int(data.ok.sum())} spectra drawn of {total} speeds" if data.ok.sum() < total
              else f"{total} speeds", transform=ax.transAxes, fontsize=8, va="top")
    if len(failed):
        ax.legend(loc="upper left")
    ax.set_title(title if title is not None else (f"Spectrum cascade of {data.dof}" if data.dof else ""))
    return fig


# ---------------------------------------------------------------------------------------------
# Speed sweeps: amplitude against speed
# ---------------------------------------------------------------------------------------------


AMPLITUDE_KINDS = {"p-p": "P-P amplitude", "0-p": "Amplitude (0-p)"}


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
        d = _check_dof(item.dofs, dof, where) if dof is not None else _default_dof(item.dofs, _sweep_journal(item))
        model = str(item.inputs.get("model", "")).upper() if isinstance(item.inputs, Mapping) else ""
        return _Curve(np.asarray(item.speeds_rpm, dtype=float), item.peak_to_peak(d),
                      item.speeds_rpm[~item.ok], f"{model} {d}".strip(), d)
    if isinstance(item, UnbalanceResponse):
        d = _check_dof(item.dofs, dof, where) if dof is not None else _default_dof(item.dofs, None)
        # q = Re(Q exp(i Omega t)): |Q| is the zero-to-peak amplitude of that coordinate, 2 |Q| its peak-to-peak
        amp = item.amplitude(d) * (2.0 if kind == "p-p" else 1.0)
        return _Curve(np.asarray(item.speeds_rpm, dtype=float), amp, np.array([]), f"linear response {d}", d)
    raise InputError(f"{where}: responses[{k}] is a {type(item).__name__}: allowed: a Sweep or an UnbalanceResponse")

@_styled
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
        ``(speed_rpm, label)`` pairs, e.g. the paper's points A, B, C (``rotorlib.paperdata.paper_value``),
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
    >>> s = example_sweep(failed_rpm=(3000,))
    >>> fig = plot_amplitude_frequency(s, labels=["LC1"], paper_points=[(4000, "C")])
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), ax.get_ylabel()
    ('Speed (rev/min)', 'P-P amplitude of y5 (µm)')
    >>> [t.get_text() for t in ax.get_legend().get_texts()], [t.get_text() for t in ax.texts]
    (['LC1', 'LC1: failed speed'], ['C'])
    >>> plt.close(fig)
    """
    where = "plot_amplitude_frequency"
    _check_choice(kind, tuple(AMPLITUDE_KINDS), where, "kind")
    _check_legend(legend)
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
        masks = []
        for c in curves:
            try:
                masks.append(_speed_mask(c.speeds, speed_range, where))
            except InputError:
                masks.append(np.zeros(len(c.speeds), dtype=bool))
        if not any(m.any() for m in masks):
            _speed_mask(np.concatenate([c.speeds for c in curves]), speed_range, where)  # raises, with the span
        lo, hi = (float(v) for v in speed_range)
        curves = [c._replace(speeds=c.speeds[m], amplitude=c.amplitude[m],
                             failed=c.failed[(c.failed >= lo) & (c.failed <= hi)]) for c, m in zip(curves, masks,
                                                                                                  strict=True)]
    fig, ax = _new_axes(ax)
    for k, c in enumerate(curves):
        colour = _colour(k + 1)
        ax.plot(c.speeds, c.amplitude * _UM, "-", marker="o" if markers else None, ms=2.5, color=colour,
                label=c.label)
        _failed_on_axis(ax, c.failed, colour, f"{c.label}: failed speed")
    if paper_points:
        for point in paper_points:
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
            a = float(np.interp(s, c.speeds[good], c.amplitude[good])) * _UM
            ax.plot([s], [a], "o", mfc="none", mec="k", ms=7, mew=1.2, zorder=5)
            ax.annotate(name, (s, a), xytext=(0, 7), textcoords="offset points", ha="center", fontsize=9,
                        fontweight="bold", path_effects=_HALO)
    dofs = {c.dof for c in curves}
    of = f" of {dofs.pop()}" if len(dofs) == 1 and None not in dofs else ""
    ax.set_xlabel("Speed (rev/min)")
    ax.set_ylabel(f"{AMPLITUDE_KINDS[kind]}{of} ({DISPLACEMENT_UNIT})")
    # room above the highest point for the paper points' letters
    top = max([float(np.nanmax(c.amplitude)) * _UM for c in curves if np.isfinite(c.amplitude).any()] + [0.0])
    if logy:
        ax.set_yscale("log")
        if top > 0:
            ax.set_ylim(top=2.5 * top)
    else:
        ax.set_ylim(0, 1.1 * top if top > 0 else 1.0)
    handles, _ = ax.get_legend_handles_labels()
    _legend(ax, handles, legend)
    if title:
        ax.set_title(title)
    return fig


# ---------------------------------------------------------------------------------------------
# One speed: waveform, orbit, Poincaré map, spectrum
# ---------------------------------------------------------------------------------------------


def _last_revolutions(run: _Run, revolutions: int | None, where: str) -> slice:
    """Samples of the last ``revolutions`` whole revolutions (all of them for None)."""
    R = run.revolutions
    if revolutions is None:
        n = R
    elif isinstance(revolutions, bool) or not isinstance(revolutions, int | np.integer) or not 1 <= revolutions <= R:
        raise InputError(f"{where}: revolutions = {revolutions!r}: allowed: a whole number 1 to {R} (recorded)")
    else:
        n = int(revolutions)
    N = run.steps_per_rev
    return slice((R - n) * N, R * N)


@_styled
def plot_waveform(
    source: TimeResult | tuple[Sweep, float],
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
    >>> fig = plot_waveform((example_sweep(), 5000), revolutions=5)
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), ax.get_ylabel(), ax.get_title()
    ('Time (s)', 'Displacement y5 (µm)', '5,000 rev/min, last 5 revolutions')
    >>> plt.close(fig)
    """
    where = "plot_waveform"
    _check_legend(legend)
    run = _run(source, where)
    if dof is None:
        dofs = [_default_dof(run.dofs, run.journal_node)]
    elif isinstance(dof, str):
        dofs = [dof]
    else:
        dofs = list(dof)
        if not dofs:
            raise InputError(f"{where}: dof = []: allowed: a recorded DOF or several ({', '.join(run.dofs)})")
    for d in dofs:
        _check_dof(run.dofs, d, where)
    window = _last_revolutions(run, revolutions, where)
    n_rev = (window.stop - window.start) // run.steps_per_rev
    fig, ax = _new_axes(ax)
    t = run.t[window]
    for k, d in enumerate(dofs):
        y = run.signal(d)[window] * _UM
        ax.plot(t, y, "-", lw=1.0, color=_colour(k + 1), label=d)
        if keyphasor:
            ax.plot(t[:: run.steps_per_rev], y[:: run.steps_per_rev], "o", ms=3, color="k", zorder=4,
                    label="once per revolution" if k == len(dofs) - 1 else None)
    ax.set_xlim(t[0], t[-1])
    ax.set_xlabel("Time (s)")
    ax.set_ylabel(f"Displacement {dofs[0]} ({DISPLACEMENT_UNIT})" if len(dofs) == 1
                  else f"Displacement ({DISPLACEMENT_UNIT})")
    if len(dofs) > 1 or keyphasor:
        handles, _ = ax.get_legend_handles_labels()
        _legend(ax, handles if len(dofs) > 1 else handles[1:], legend)
    ax.set_title(title if title is not None else f"{run.speed_rpm:,.0f} rev/min, last {n_rev} revolutions")
    return fig


def _clearance_radius(run: _Run, node: int, clearance: bool | float, where: str) -> float | None:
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


@_styled
def plot_orbit(
    source: TimeResult | tuple[Sweep, float],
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
    >>> fig = plot_orbit((example_sweep(), 5000), clearance=True)
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), ax.get_ylabel(), ax.get_aspect()
    ('x5 (µm)', 'y5 (µm)', 1.0)
    >>> [t.get_text() for t in ax.get_legend().get_texts()]
    ['once per revolution', 'start', 'clearance circle, c = 300 µm']
    >>> plt.close(fig)
    """
    where = "plot_orbit"
    _check_legend(legend)
    run = _run(source, where)
    xd, yd, node = _xy_dofs(run.dofs, node, run.journal_node, where)
    radius = _clearance_radius(run, node, clearance, where)
    window = _last_revolutions(run, revolutions, where)
    x, y = run.signal(xd)[window] * _UM, run.signal(yd)[window] * _UM
    fig, ax = _new_axes(ax)
    ax.plot(x, y, "-", lw=0.8, color=MODE_COLOURS[0])
    if poincare:
        p = poincare_points(x, y, run.steps_per_rev)
        ax.plot(p[:, 0], p[:, 1], "o", ms=3, color=MODE_COLOURS[1], zorder=4, label="once per revolution")
    if start:
        ax.plot([x[0]], [y[0]], "s", ms=6, mfc="none", mec="k", mew=1.2, zorder=5, label="start")
    if radius is not None:
        r = radius * _UM
        ax.add_patch(Circle((0, 0), r, fill=False, ls="--", lw=1.0, color="0.4",
                            label=f"clearance circle, c = {r:.3g} {DISPLACEMENT_UNIT}"))
        ax.plot([0], [0], "+", color="0.4", ms=8)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(f"{xd} ({DISPLACEMENT_UNIT})")
    ax.set_ylabel(f"{yd} ({DISPLACEMENT_UNIT})")
    handles, _ = ax.get_legend_handles_labels()
    if handles:
        _legend(ax, handles, legend)
    ax.set_title(title if title is not None else f"{run.speed_rpm:,.0f} rev/min")
    return fig


@_styled
def plot_poincare(
    source: TimeResult | tuple[Sweep, float],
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
    >>> fig = plot_poincare((example_sweep(), 2000))
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), ax.get_ylabel(), ax.get_aspect(), ax.get_title()
    ('x5 (µm)', 'y5 (µm)', 1.0, '2,000 rev/min, 24 points')
    >>> plt.close(fig)
    """
    where = "plot_poincare"
    run = _run(source, where)
    xd, yd, node = _xy_dofs(run.dofs, node, run.journal_node, where)
    window = _last_revolutions(run, revolutions, where)
    x, y = run.signal(xd)[window] * _UM, run.signal(yd)[window] * _UM
    if not min_span >= 0:
        raise InputError(f"{where}: min_span = {min_span!r}: allowed: a fraction >= 0")
    p = poincare_points(x, y, run.steps_per_rev)
    fig, ax = _new_axes(ax)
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


@_styled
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

    Each column is titled with its speed and the regime :func:`rotorlib.regimes.classify` gives the
    orbit (kind and category, e.g. "quasi-periodic, fn1"), computed as
    :meth:`~rotorlib.sweeps.Sweep.regimes` does, for these speeds only.

    Parameters
    ----------
    sweep
        The sweep.
    speeds
        Swept speeds (rev/min), each one that ran to the end.
    node, revolutions, clearance
        As in :func:`plot_orbit` (the Poincaré maps use the same revolutions).
    classify_kwargs
        Keyword arguments for :func:`~rotorlib.regimes.classify`.

    Examples
    --------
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
    idx = [_speed_index(sweep, s, where) for s in speeds]
    xd, yd, node = _xy_dofs(sweep.dofs, node, _sweep_journal(sweep), where)
    fn1, fn2 = _fn_pair(sweep.fn_ref_hz, where)
    n = len(idx)
    fig, axes = subplots(2, n, figsize=(2.7 * n + 0.8, 5.8), squeeze=False)
    for j, i in enumerate(idx):
        s = float(sweep.speeds_rpm[i])
        reg = classify(sweep.signal(xd)[i], sweep.signal(yd)[i], sweep.steps_per_rev, s / 60, fn1, fn2,
                       **dict(classify_kwargs or {}))
        plot_orbit((sweep, s), node, revolutions, axes[0, j], clearance=clearance, legend=None,
                   title=f"{s:,.0f} rev/min\n{_regime_text(reg)}")
        plot_poincare((sweep, s), node, revolutions, axes[1, j], title="Poincaré map")
    handles, _ = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles=handles, loc="outside lower center", ncol=len(handles))
    return fig


def _spectrum_of_run(run: _Run, dof: str | None, where: str) -> tuple[Spectrum, str]:
    d = _check_dof(run.dofs, dof, where) if dof is not None else _default_dof(run.dofs, run.journal_node)
    return amplitude_spectrum(run.signal(d), run.steps_per_rev * run.speed_rpm / 60), d


@_styled
def plot_spectrum(
    source: Spectrum | Components | TimeResult | tuple[Sweep, float],
    ax: Axes | None = None,
    *,
    dof: str | None = None,
    components: Components | None = None,
    fr_hz: float | None = None,
    fn_ref_hz: Sequence[float | None] | None = None,
    f_max_hz: float | None = None,
    annotate: bool = True,
    max_labels: int = 8,
    logy: bool = False,
    title: str | None = None,
) -> Figure:
    """One amplitude spectrum (µm against Hz) with its named components written at their lines.

    The paper's Figs. 20b, 23b and the explorer's spectrum panel. Names come from
    :func:`rotorlib.signal.named_components` (``fr``, ``fn1``, ``fr-fn1``, ``fn1+fn2``, ...); a line's
    marker and name are black for harmonics of fr, in mode 1's colour when they involve fn1, mode 2's
    for fn2, purple for both.

    Parameters
    ----------
    source
        A 1-D :class:`~rotorlib.signal.Spectrum`; a :class:`~rotorlib.signal.Components` alone (its
        lines drawn as stems); a :class:`~rotorlib.newmark.TimeResult` or a ``(sweep, speed_rpm)``
        pair, whose record of ``dof`` is transformed by :func:`~rotorlib.signal.amplitude_spectrum`
        (whole record, Hann window).
    ax
        As in :func:`plot_campbell`.
    dof
        DOF of a TimeResult or sweep (default the journal's y, or the first y recorded).
    components
        Named lines to annotate; default: named here from the spectrum when fr is known (``fr_hz``, or
        the speed of a record), with ``fn_ref_hz`` (default a sweep's) as references.
    f_max_hz
        Top of the frequency axis; default 1.2 times the highest line labelled, at least 2.5 fr.
    annotate, max_labels
        Write the names of the ``max_labels`` strongest named lines.
    logy
        Logarithmic amplitude axis (four decades below the largest line).
    title
        Default: speed and DOF when known.

    Examples
    --------
    >>> fig = plot_spectrum((example_sweep(), 5000))
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), ax.get_ylabel()
    ('Frequency (Hz)', 'Amplitude (µm)')
    >>> [t.get_text() for t in ax.texts]
    ['fn1', 'fr', '2fr']
    >>> plt.close(fig)
    """
    where = "plot_spectrum"
    if isinstance(max_labels, bool) or not isinstance(max_labels, int | np.integer) or max_labels < 0:
        raise InputError(f"{where}: max_labels = {max_labels!r}: allowed: an integer >= 0")
    spectrum, comps, label = None, components, title
    fr = None if fr_hz is None else float(fr_hz)
    if isinstance(source, Components):
        comps = source if comps is None else comps
        fr = comps.fr_hz if fr is None else fr
    elif isinstance(source, Spectrum):
        spectrum = source
        if np.ndim(spectrum.amplitude) != 1:
            raise InputError(f"{where}: the Spectrum holds a stack of shape {np.shape(spectrum.amplitude)}: "
                             "allowed: one spectrum (Spectrum.row(i))")
        if comps is None and fr is not None:
            comps = named_components(spectrum, fr, *_fn_pair(fn_ref_hz, where))
    else:
        run = _run(source, where)
        spectrum, d = _spectrum_of_run(run, dof, where)
        fr = run.speed_rpm / 60
        if comps is None:
            fn = _fn_pair(fn_ref_hz, where) if fn_ref_hz is not None else run.fn_ref_hz
            comps = named_components(spectrum, fr, *fn)
        label = title if title is not None else f"{run.speed_rpm:,.0f} rev/min, {d}"
    if comps is not None and not isinstance(comps, Components):
        raise InputError(f"{where}: components is a {type(comps).__name__}: allowed: Components "
                         "(rotorlib.signal.named_components)")
    named = [p for p in (comps.peaks if comps is not None else []) if p.name is not None]
    shown = named[:max_labels] if annotate else []
    if f_max_hz is not None:
        f_top = float(f_max_hz)
        if not f_top > 0:
            raise InputError(f"{where}: f_max_hz = {f_max_hz!r}: allowed: a frequency > 0 Hz")
    else:
        f_top = max([1.2 * p.freq_hz for p in shown] + ([2.5 * fr] if fr else []) + [0.0])
        if spectrum is not None:
            f_top = min(f_top, float(spectrum.freq_hz[-1])) if f_top > 0 else float(spectrum.freq_hz[-1])
        if not f_top > 0:
            raise InputError(f"{where}: nothing to draw: allowed: a Spectrum, or Components with named lines")
    shown = [p for p in shown if p.freq_hz <= f_top]
    fig, ax = _new_axes(ax)
    if spectrum is not None:
        keep = spectrum.freq_hz <= f_top * (1 + 1e-12)
        ax.plot(spectrum.freq_hz[keep], np.asarray(spectrum.amplitude)[keep] * _UM, "-", lw=1.0, color="0.25")
        peak = float(np.max(np.asarray(spectrum.amplitude)[keep])) * _UM
    else:
        lines = [p for p in comps.peaks if p.freq_hz <= f_top]
        ax.vlines([p.freq_hz for p in lines], 0, [p.amplitude * _UM for p in lines],
                  colors=[_component_colour(p.coefficients) for p in lines], lw=1.5)
        peak = max([p.amplitude * _UM for p in lines] + [0.0])
    level, last = 0, -np.inf
    for p in sorted(shown, key=lambda p: p.freq_hz):
        level = level + 1 if p.freq_hz - last < 0.05 * f_top else 0  # stagger names of close lines
        last = p.freq_hz
        colour = _component_colour(p.coefficients)
        ax.plot([p.freq_hz], [p.amplitude * _UM], "v", ms=4, color=colour, zorder=5)
        ax.annotate(p.name, (p.freq_hz, p.amplitude * _UM), xytext=(0, 5 + 9 * level), textcoords="offset points",
                    ha="center", va="bottom", fontsize=7.5, color=colour, path_effects=_HALO)
    ax.set_xlim(0, f_top)
    if logy:
        ax.set_yscale("log")
        if peak > 0:
            ax.set_ylim(peak * 1e-4, peak * 3)
    else:
        ax.set_ylim(0, 1.25 * peak if peak > 0 else 1.0)
    ax.set_xlabel("Frequency (Hz)")
    ax.set_ylabel(f"Amplitude ({DISPLACEMENT_UNIT})")
    if label:
        ax.set_title(label)
    return fig


# ---------------------------------------------------------------------------------------------
# Statics and regimes
# ---------------------------------------------------------------------------------------------


@_styled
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
    ('x / c (-)', 'y / c (-)', 1.0)
    >>> [t.get_text() for t in ax.texts][-1]
    'φ = 25° at 1,000 rev/min'
    >>> plt.close(fig)
    """
    where = "plot_equilibrium_locus"
    _check_legend(legend)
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
    fig, ax = _new_axes(ax)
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
                    fontsize=7.5, path_effects=_HALO)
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
                    path_effects=_HALO)
    ax.set_xlim(-1.1, 1.1)
    ax.set_ylim(-1.1, 1.1)
    ax.set_aspect("equal")
    ax.set_xlabel("x / c (-)")
    ax.set_ylabel("y / c (-)")
    handles, _ = ax.get_legend_handles_labels()
    _legend(ax, handles, legend)
    if title:
        ax.set_title(title)
    return fig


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
                                 "allowed: rows of rotorlib.paperdata.table5") from None
        else:
            raise InputError(f"{where}: {label!r} row {k} is a {type(r).__name__}: allowed: RegimeRow or a Table 5 "
                             "dict")
        if not is_category(cat):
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


@_styled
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
        table5(1, "experiment"), "LC1 paper sim.": table5(1, "simulation"), "LC1 rotorlib":
        sweep.regime_table()}``. Rows are :class:`~rotorlib.regimes.RegimeRow` or dicts with
        ``speed_from_rpm``, ``speed_to_rpm``, ``category`` (:func:`rotorlib.paperdata.table5`); a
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
    Speeds no row covers (the paper's condition 1 above 15,000 rev/min, a failed speed) stay blank;
    failed speeds carry a cross.

    Examples
    --------
    >>> from rotorlib.paper.data import table5
    >>> rows = {"LC1 experiment": table5(1, "experiment"), "LC1 paper sim.": table5(1, "simulation")}
    >>> fig = plot_regime_bands(rows)
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), [t.get_text() for t in ax.get_yticklabels()]
    ('Speed (rev/min)', ['LC1 experiment', 'LC1 paper sim.'])
    >>> [t.get_text() for t in ax.get_legend().get_texts()]
    ['synchronous', 'fn1']
    >>> plt.close(fig)
    """
    where = "plot_regime_bands"
    _check_legend(legend)
    if not isinstance(rows_by_label, Mapping) or not rows_by_label:
        raise InputError(f"{where}: rows_by_label must be a non-empty mapping label -> rows: allowed: e.g. "
                         "{'LC1 paper sim.': table5(1, 'simulation')}")
    charts = [(str(label), *_bands_of(value, str(label), where)) for label, value in rows_by_label.items()]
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
                used.add(cat)
        if len(failed):
            any_failed = True
            ax.plot(failed, np.full(len(failed), r), zorder=5, **FAILED_STYLE)
    ax.set_axisbelow(True)
    ax.set_yticks(range(n), [label for label, _, _ in charts])
    ax.set_ylim(n - 0.5, -0.5)
    ax.grid(axis="y", visible=False)
    ax.tick_params(axis="y", length=0)
    if speed_range is not None:
        try:
            lo, hi = (float(v) for v in speed_range)
        except (TypeError, ValueError):
            raise InputError(f"{where}: speed_range = {speed_range!r}: allowed: (low, high) in rev/min") from None
        if not lo < hi:
            raise InputError(f"{where}: speed_range = {speed_range!r}: allowed: low < high")
        ax.set_xlim(lo, hi)
    ax.set_xlabel("Speed (rev/min)")
    handles = [Patch(facecolor=category_colour(c), label=c) for c in categories if c in used]
    if any_failed:
        handles.append(Line2D([], [], label=FAILED_LABEL, **FAILED_STYLE))
    _legend(ax, handles, legend)
    if title:
        ax.set_title(title)
    return fig


# ---------------------------------------------------------------------------------------------
# Examples
# ---------------------------------------------------------------------------------------------


def example_sweep(
    speeds_rpm: Sequence[float] = (1000, 2000, 3000, 4000, 5000, 6000),
    *,
    revolutions: int = 24,
    steps_per_rev: int = 32,
    whip_from_rpm: float = 4500.0,
    whip_hz: float = 28.5,
    failed_rpm: Sequence[float] = (),
) -> Sweep:
    """A synthetic :class:`~rotorlib.sweeps.Sweep` for examples and tests: sums of sinusoids, **not** a rotor response.

    The journal (node 5, clearance 300 µm, fn1 = 28.6 Hz, fn2 = 105 Hz) runs a circular 1x orbit of
    20 µm radius with a 2 µm 2x line, 40 µm below the bearing centre; from ``whip_from_rpm`` on, a
    circular whip orbit of 100 µm at ``whip_hz`` is added. Speeds in ``failed_rpm`` get status 1
    (contact) and NaN from the middle of their record, as a failed sweep speed does.

    Examples
    --------
    >>> s = example_sweep(failed_rpm=(3000,))
    >>> s.q.shape, s.dofs, s.ok.tolist()
    ((6, 768, 2), ('x5', 'y5'), [True, True, False, True, True, True])
    """
    speeds = np.asarray(speeds_rpm, dtype=float)
    N, R = int(steps_per_rev), int(revolutions)
    rev = np.arange(N * R) / N  # time in revolutions
    q = np.empty((len(speeds), N * R, 2))
    for i, s in enumerate(speeds):
        th = 2 * np.pi * rev
        x = 20e-6 * np.cos(th) + 2e-6 * np.cos(2 * th)
        y = -40e-6 + 20e-6 * np.sin(th) + 2e-6 * np.sin(2 * th)
        if s >= whip_from_rpm:
            ph = 2 * np.pi * whip_hz * rev / (s / 60)
            x, y = x + 100e-6 * np.cos(ph), y + 100e-6 * np.sin(ph)
        q[i, :, 0], q[i, :, 1] = x, y
    status = np.zeros(len(speeds), dtype=int)
    errors = {}
    for s in failed_rpm:
        i = int(np.argmin(np.abs(speeds - s)))
        status[i] = 1
        q[i, N * R // 2 :] = np.nan
        errors[float(speeds[i])] = f"journal touches the bearing wall at {speeds[i]:g} rev/min (synthetic)"
    inputs = {"model": "example", "rotor": {"journal": {"node": 5, "clearance": 3e-4}}}
    return Sweep(speeds, ("x5", "y5"), q, N, R, 10, status, errors, np.ones(len(speeds)), inputs, (28.6, 105.0))
