"""The house style of every figure and the file output: rc settings, colours, legends, labels, PNGs.

Conventions: speeds in rev/min, frequencies in Hz, times in s, axial positions in m, **every displacement and
amplitude in µm** (:data:`DISPLACEMENT_UNIT`: peak-to-peak values, spectral amplitudes, orbits and waveforms
alike), the journal's position in its bearing as e/c (dimensionless). Amplitude-frequency curves are
peak-to-peak (:data:`PP_LABEL`), spectra and cascades 0-peak (:data:`ZERO_PEAK_LABEL`). Forward whirl (FW) is
drawn solid, backward whirl (BW) dashed, one colour per mode (:data:`MODE_COLOURS`); fn1 takes mode 1's colour and
fn2 mode 2's. Regime categories have one colour each (:func:`category_colour`). Failed speeds (contact with the
bearing wall, divergence) are marked with black crosses (:data:`FAILED_STYLE`) and named in the legend. Titles are
in sentence case without a final period.
"""

from __future__ import annotations

import contextlib
import functools
import re
from collections.abc import Iterator
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from matplotlib import patheffects
from matplotlib.axes import Axes
from matplotlib.colors import to_hex, to_rgb
from matplotlib.figure import Figure

from .. import paths
from ..errors import InputError
from ..regimes import CATEGORIES, Regime
from ..units import DISPLACEMENT_UNIT

__all__ = [
    "CATEGORY_COLOURS",
    "DECAYING_COLOUR",
    "DISPLACEMENT_UNIT",
    "DPI",
    "FAILED_LABEL",
    "FAILED_STYLE",
    "FREQUENCY_LABEL",
    "MODE_COLOURS",
    "PP_LABEL",
    "SPEED_LABEL",
    "STYLE",
    "TIME_LABEL",
    "ZERO_PEAK_LABEL",
    "category_colour",
    "figure_name",
    "save_figure",
    "style",
    "subplots",
    "use_style",
]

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

SPEED_LABEL = "speed (rev/min)"
FREQUENCY_LABEL = "frequency (Hz)"
TIME_LABEL = "time (s)"
PP_LABEL = f"P-P amplitude ({DISPLACEMENT_UNIT})"
"""The amplitude axis of an amplitude-frequency curve (peak-to-peak)."""
ZERO_PEAK_LABEL = f"amplitude, 0-peak ({DISPLACEMENT_UNIT})"
"""The amplitude axis (or colour bar) of a spectrum or a cascade (0-peak)."""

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
    every figure (regime bands here, atlas maps in :mod:`rotorlib.plots.atlas`).

    The paper's categories take :data:`CATEGORY_COLOURS`; ``decaying`` :data:`DECAYING_COLOUR`; a mode its number's
    colour (:data:`MODE_COLOURS`: mode k FW the k-th), a backward mode that colour half-way to white, and two modes
    together the mean of their colours.

    Examples
    --------
    >>> category_colour("fn1"), category_colour("mode 1 FW"), category_colour("mode 1 BW")
    ('#1f77b4', '#1f77b4', '#8fbbda')
    """
    if not Regime.is_category(category):
        raise InputError(f"category_colour: {category!r}: allowed: a regime category (one of {CATEGORIES}, "
                         "'decaying' or a mode label such as 'mode 1 FW'; rotorlib.regimes.Regime.is_category)")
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
"""The legend entry of failed speeds."""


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


def new_axes(ax: Axes | None) -> tuple[Figure, Axes]:
    """``ax`` and its figure, or a new figure's axes in the house style."""
    if ax is not None:
        return ax.figure, ax
    fig, ax = subplots()
    return fig, ax


def mode_colour(mode: int) -> str:
    """The colour of mode ``mode`` (1-based), the same in every figure."""
    return MODE_COLOURS[(mode - 1) % len(MODE_COLOURS)]


LEGEND_PLACES = ("outside", "inside", None)


def check_legend(where: str | None) -> None:
    """Refuse a legend place other than ``"outside"``, ``"inside"`` or None."""
    if where not in LEGEND_PLACES:
        raise InputError(f"legend = {where!r}: allowed: one of {LEGEND_PLACES}")


def place_legend(ax: Axes, handles: list, where: str | None, below: bool = False) -> None:
    """Legend right of the axes (``"outside"``; under them with ``below``, when a colour bar takes the right),
    at matplotlib's best place inside (``"inside"``), or none; only the ``handles`` given, i.e. what is drawn."""
    check_legend(where)
    if where == "outside" and below:
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(0.0, -0.16), ncol=len(handles),
                  borderaxespad=0)
    elif where == "outside":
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
    # its layout pass is also the one constrained layout needs to converge: saved after one pass only, a legend
    # placed outside the axes is cut at the figure's edge (sec2_equilibrium_locus was)
    _fit_titles(fig)
    fig.savefig(path, format="png", dpi=DPI, metadata={"Software": None})
    return path


def _wrapped(text: str) -> str | None:
    """``text`` broken in two at the ``", "`` nearest its middle (of its longest line); None if it has none."""
    lines = text.split("\n")
    i = max(range(len(lines)), key=lambda k: len(lines[k]))
    line = lines[i]
    cuts = [k for k in range(len(line)) if line.startswith(", ", k)]
    if not cuts:
        return None
    k = min(cuts, key=lambda c: abs(c - len(line) / 2))
    lines[i:i + 1] = [line[:k + 1], line[k + 2:]]
    return "\n".join(lines)


def _fit_titles(fig: Figure) -> None:
    r"""Break every axes title that would run off the figure at its commas, so that no title is cut at the edge.

    A title says what is shown and the case (house style), and a long case does not fit above a narrow panel; the
    break goes at the comma nearest the middle of the longest line, as often as needed (at most three times).

    Examples
    --------
    >>> fig, ax = plt.subplots(figsize=(3, 2))
    >>> _ = ax.set_title("Spectrum cascade of the journal y, Case 2, me = 0, rotorlib LMM")
    >>> _fit_titles(fig)
    >>> ax.get_title().count("\n") >= 1
    True
    >>> plt.close(fig)
    """
    width = fig.bbox.width
    for _ in range(3):  # a break can make the layout shrink the axes again: lay out, look, break, three times
        fig.draw_without_rendering()
        changed = False
        for ax in fig.axes:
            for loc, text in (("center", ax.title), ("left", ax._left_title), ("right", ax._right_title)):
                title = text.get_text()
                box = text.get_window_extent()  # the figure's own renderer, whatever canvas it has
                if not title or (box.x0 >= 0 and box.x1 <= width and box.width <= 1.15 * ax.bbox.width):
                    continue
                shorter = _wrapped(title)
                if shorter is not None:
                    ax.set_title(shorter, loc=loc)
                    changed = True
        if not changed:
            return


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


def styled(func):
    """Run a figure function inside :func:`style`, so that its look does not depend on the session's rcParams."""

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        with style():
            return func(*args, **kwargs)

    return wrapper


def cell_edges(centres: np.ndarray, min_half: float = 0.5) -> np.ndarray:
    """Cell edges midway between centres (ends half a step out), for pcolormesh; one centre: +-1 %, at least
    ``min_half``."""
    c = np.asarray(centres, dtype=float)
    if c.size == 1:
        half = max(abs(c[0]) * 0.01, min_half)
        return np.array([c[0] - half, c[0] + half])
    mid = 0.5 * (c[1:] + c[:-1])
    return np.concatenate([[c[0] - (mid[0] - c[0])], mid, [c[-1] + (c[-1] - mid[-1])]])


HALO = [patheffects.withStroke(linewidth=2.2, foreground="white")]
"""A white outline behind text on lines (labels stay readable wherever they fall)."""
DARK_HALO = [patheffects.withStroke(linewidth=2.0, foreground="black")]
"""A black outline behind white text on a colour map."""


def failed_on_axis(ax: Axes, speeds: np.ndarray, colour: str = "k", label: str = FAILED_LABEL) -> None:
    """Crosses just above the speed axis at failed speeds (whatever the y scale)."""
    if len(speeds):
        style_ = {**FAILED_STYLE, "color": colour}
        ax.plot(speeds, np.full(len(speeds), 0.03), transform=ax.get_xaxis_transform(), clip_on=False,
                label=label, zorder=6, **style_)


def component_colour(coefficients: tuple[int, int, int] | None) -> str:
    """Colour of a named line ``a fr + b fn1 + c fn2``: black for harmonics, mode 1's for fn1, mode 2's for fn2,
    purple for both, grey for an unnamed line."""
    if coefficients is None:
        return "0.5"
    _, b, c = coefficients
    if b and c:
        return CATEGORY_COLOURS["fn1+fn2"]
    return CATEGORY_COLOURS["fn1"] if b else CATEGORY_COLOURS["fn2"] if c else "k"

