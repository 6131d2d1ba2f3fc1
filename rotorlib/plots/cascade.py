"""Spectrum cascades of a speed sweep: a colour map (speed across, frequency up) and a 3-D waterfall.

The spectra come from :meth:`rotorlib.sweeps.Sweep.cascade_rows` (failed speeds kept as marked rows) or from a
:class:`~rotorlib.signal.Cascade` already computed (:meth:`rotorlib.record.CascadeRows.of_cascade`); the named
lines of an annotated speed from :meth:`rotorlib.record.SpeedRecord.components`. Amplitudes are 0-peak, in µm.
"""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.colors import LogNorm, Normalize
from matplotlib.figure import Figure

from .. import checks
from ..errors import InputError
from ..record import CascadeRows, SpeedRecord
from ..signal import Cascade
from ..sweeps import Sweep
from ..units import DISPLACEMENT_UNIT, UM_PER_M
from .house import (
    DARK_HALO,
    FAILED_LABEL,
    FAILED_STYLE,
    FREQUENCY_LABEL,
    HALO,
    MODE_COLOURS,
    SPEED_LABEL,
    ZERO_PEAK_LABEL,
    cell_edges,
    component_colour,
    failed_on_axis,
    new_axes,
    styled,
)

__all__ = ["plot_cascade_map", "plot_cascade_waterfall"]


def _rows(source: Sweep | Cascade, dof: str | None, speed_range: Sequence[float] | None, f_max_hz: float | None,
          df_hz: float | None, fn_ref_hz: Sequence[float | None] | None, where: str,
          max_lines: int | None = None) -> CascadeRows:
    """The rows to draw, built by the library (a sweep's own method, or a computed cascade's selection)."""
    if isinstance(source, Sweep):
        return source.cascade_rows(dof, speed_range=speed_range, f_max_hz=f_max_hz, df_hz=df_hz,
                                   max_lines=max_lines, fn_ref_hz=fn_ref_hz)
    if isinstance(source, Cascade):
        return CascadeRows.of_cascade(source, speed_range=speed_range, f_max_hz=f_max_hz, max_lines=max_lines,
                                      fn_ref_hz=fn_ref_hz, dof=dof, where=where)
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


def _order_label(k: float) -> str:
    return f"{k:g}x"


def _annotated(source: Sweep | Cascade, rows: CascadeRows, speeds: Sequence[float], where: str) -> list[SpeedRecord]:
    """The records of the speeds whose components are named; each must be a drawn, successful speed."""
    if len(speeds) and not isinstance(source, Sweep):
        raise InputError(f"{where}: annotate_speeds needs the records: allowed: a Sweep (not a Cascade) as source")
    out = []
    for s in speeds:
        rec = source.record(s)
        if not rows.speeds_rpm.min() <= rec.speed_rpm <= rows.speeds_rpm.max():
            raise InputError(f"{where}: annotate speed {s:g} rev/min lies outside the drawn range "
                             f"{rows.speeds_rpm.min():g} to {rows.speeds_rpm.max():g} rev/min: allowed: a speed in it")
        out.append(rec)
    return out


def _title(title: str | None, rows: CascadeRows) -> str:
    return title if title is not None else (f"Spectrum cascade of {rows.dof}" if rows.dof else "")


@styled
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
        Swept speeds (rev/min) whose named components (:func:`rotorlib.peaks.named_components` of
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
    >>> from rotorlib.examples import example_sweep
    >>> fig = plot_cascade_map(example_sweep(failed_rpm=(3000,)), annotate_speeds=[5000])
    >>> ax, bar = fig.axes
    >>> ax.get_xlabel(), ax.get_ylabel(), bar.get_ylabel()
    ('speed (rev/min)', 'frequency (Hz)', 'amplitude, 0-peak (µm)')
    >>> [t.get_text() for t in ax.texts][:4]
    ['0.5x', '1x (fr)', 'fn1 28.6 Hz', 'fn2 105 Hz']
    >>> [t.get_text() for t in ax.get_legend().get_texts()]
    ['failed speed (contact/divergence)']
    >>> plt.close(fig)
    """
    where = "plot_cascade_map"
    checks.choice(scale, _SCALES, where, "scale")
    data = _rows(source, dof, speed_range, f_max_hz, df_hz, fn_ref_hz, where)
    picks = _annotated(source, data, annotate_speeds, where)
    fig, ax = new_axes(ax)
    A, norm = _scaled(data.amplitude * UM_PER_M, scale, decades, vmax_um, where)
    x_edges, f_edges = cell_edges(data.speeds_rpm), cell_edges(data.freq_hz)
    f_top = float(data.freq_hz[-1])
    A, f_edges = _max_pool(A, f_edges, int(max_rows))
    # one image (pcolorfast: an AxesImage on a uniform grid, a PcolorImage on a rectilinear one), not a mesh of
    # a million quads: drawing time does not grow with the number of speeds
    mesh = ax.pcolorfast(x_edges, f_edges, np.ma.masked_invalid(A.T), norm=norm, cmap=cmap)
    s0, s1 = float(x_edges[0]), float(x_edges[-1])
    _map_lines(ax, data, orders, (s0, s1), f_top)
    failed = data.speeds_rpm[~data.ok]
    for i in np.flatnonzero(~data.ok):  # an empty, cross-hatched column
        ax.axvspan(x_edges[i], x_edges[i + 1], facecolor="white", edgecolor="0.3", hatch="xxx", lw=0, zorder=1.5)
    failed_on_axis(ax, failed)
    for rec in picks:
        _map_names(ax, rec, data, f_top, max_labels)
    if colorbar:
        fig.colorbar(mesh, ax=ax, label=ZERO_PEAK_LABEL)
    ax.set_xlim(s0, s1)
    ax.set_ylim(0, f_top)
    ax.set_xlabel(SPEED_LABEL)
    ax.set_ylabel(FREQUENCY_LABEL)
    ax.grid(False)
    if len(failed):
        ax.legend(loc="upper left", framealpha=0.9)
    ax.set_title(_title(title, data))
    return fig


def _scaled(A: np.ndarray, scale: str, decades: float, vmax_um: float | None, where: str):
    """Amplitudes (µm) and the colour norm of the map: log over ``decades`` below the top (lower values take the
    lowest colour), or linear from 0."""
    top = float(np.nanmax(A)) if vmax_um is None else float(vmax_um)
    if not top > 0:
        raise InputError(f"{where}: the largest amplitude is {top:g} µm: allowed: a response with motion "
                         "(or vmax_um > 0)")
    if scale == "linear":
        return A, Normalize(0.0, top)
    if not decades > 0:
        raise InputError(f"{where}: decades = {decades!r}: allowed: a number > 0")
    return np.where(np.isnan(A), np.nan, np.clip(A, top / 10**decades, None)), LogNorm(top / 10**decades, top)


def _map_lines(ax: Axes, data: CascadeRows, orders: Sequence[float], span: tuple[float, float], f_top: float) -> None:
    """The ``k x`` lines (dashed, white) and fn1, fn2 (dotted, in their modes' colours) on the map, labelled."""
    s0, s1 = span
    for k in orders:
        end = min(s1, 0.97 * f_top * 60 / k)
        ax.plot([s0, s1], [k * s0 / 60, k * s1 / 60], "--", color="white", lw=0.8, alpha=0.6)
        ax.annotate(_order_label(k) + (" (fr)" if k == 1 else ""), (end, k * end / 60), xytext=(-3, 3),
                    textcoords="offset points", ha="right", va="bottom", fontsize=8, color="white",
                    path_effects=DARK_HALO)
    for j, f in enumerate(data.fn_ref_hz):
        if f is not None and f <= f_top:
            ax.axhline(f, ls=":", lw=1.1, color=MODE_COLOURS[j], alpha=0.9)
            ax.annotate(f"fn{j + 1} {f:.3g} Hz", (s0, f), xytext=(3, 2), textcoords="offset points", fontsize=8,
                        color=MODE_COLOURS[j], va="bottom", path_effects=HALO)


def _map_names(ax: Axes, rec: SpeedRecord, data: CascadeRows, f_top: float, max_labels: int) -> None:
    """The ``max_labels`` strongest named lines of one speed, circled and written on the map."""
    s = rec.speed_rpm
    named = [p for p in rec.components(data.dof, data.fn_ref_hz).peaks
             if p.name is not None and p.freq_hz <= f_top][:max_labels]
    ax.axvline(s, color="white", lw=0.6, alpha=0.6)
    for p in named:
        ax.plot([s], [p.freq_hz], "o", mfc="none", mec="white", ms=4, mew=1)
        ax.annotate(p.name, (s, p.freq_hz), xytext=(4, 0), textcoords="offset points", fontsize=7,
                    va="center", color="white", path_effects=DARK_HALO)


@styled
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
    clip_synchronous: bool = True,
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
    clip_synchronous
        Cut the spectra at 1.5 times the non-synchronous amplitude reached at 90 % of the speeds (at least a tenth
        of the largest amplitude), so that the 1x line and its harmonics do not flatten the whirl lines
        (``_synchronous_clip``); the cut and the largest amplitude are written in the corner. False: one scale up to
        the largest amplitude.
    title
        Axes title (default: the DOF).

    Notes
    -----
    Failed speeds in the range are drawn as a row of crosses across the base plane, named in the
    legend. Amplitudes are 0-peak; the 2-D :func:`plot_cascade_map` shows the same spectra uncut on a log scale.

    Examples
    --------
    >>> from rotorlib.examples import example_sweep
    >>> fig = plot_cascade_waterfall(example_sweep(), max_lines=4)
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), ax.get_ylabel(), ax.get_zlabel()
    ('frequency (Hz)', 'speed (rev/min)', 'amplitude, 0-peak (µm)')
    >>> fig.canvas.draw(); len(ax.collections[0].get_paths())          # 4 of the 6 speeds drawn
    4
    >>> plt.close(fig)
    """
    where = "plot_cascade_waterfall"
    if ax is not None and getattr(ax, "name", "") != "3d":
        raise InputError(f"{where}: ax is a 2-D axes: allowed: None or an axes made with projection='3d'")
    data = _rows(source, dof, speed_range, f_max_hz, df_hz, fn_ref_hz, where,
                 max_lines=checks.positive_int(max_lines, where, "max_lines", low=2))
    picks = _annotated(source, data, annotate_speeds, where)
    if ax is None:
        fig = plt.figure(figsize=(7.2, 5.4))
        ax = fig.add_subplot(projection="3d")
    fig = ax.figure
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # the 3-D toolkit only when drawn

    f = data.freq_hz
    f_top = float(f[-1])
    A = data.amplitude * UM_PER_M
    full = float(np.nanmax(A))
    top = _synchronous_clip(data, A) if clip_synchronous else full
    speeds = data.speeds_rpm
    verts = []
    for s, a in zip(speeds[data.ok], np.minimum(A[data.ok], top), strict=True):
        # closed down to the base at both ends, so the white fill hides what lies behind
        verts.append(np.column_stack([np.r_[f[0], f, f_top], np.full(len(f) + 2, s), np.r_[0.0, a, 0.0]]))
    poly = Poly3DCollection(verts, facecolors="white" if hidden else "none", edgecolors=colour, linewidths=0.7,
                            zorder=1)
    ax.add_collection3d(poly)
    # the reference lines lie on the base plane, behind most spectra: drawn last, so that they stay visible
    ax.computed_zorder = False
    _base_lines(ax, data, orders, f_top)
    for rec in picks:
        for p in [p for p in rec.components(data.dof, data.fn_ref_hz).peaks
                  if p.name is not None and p.freq_hz <= f_top][:max_labels]:
            ax.text(p.freq_hz, rec.speed_rpm, min(p.amplitude * UM_PER_M, top), p.name, fontsize=7,
                    color=component_colour(p.coefficients), path_effects=HALO, zorder=4)
    ax.set_xlim(0, f_top)
    ax.set_ylim(float(speeds.min()), float(speeds.max()))
    ax.set_zlim(0, 1.05 * top)
    ax.set_xlabel(FREQUENCY_LABEL)
    ax.set_ylabel(SPEED_LABEL)
    ax.set_zlabel(ZERO_PEAK_LABEL)
    ax.view_init(*view)
    ax.set_box_aspect((1.0, 1.25, 0.6), zoom=1.08)
    drawn, total = int(data.ok.sum()), data.n_speeds
    note = f"{drawn} spectra drawn of {total} speeds" if drawn < total else f"{total} speeds"
    if top < full:
        note += f"\nsynchronous lines cut at {top:.3g} {DISPLACEMENT_UNIT} (largest {full:.3g})"
    ax.text2D(0.02, 0.97, note, transform=ax.transAxes, fontsize=8, va="top")
    if not data.ok.all():
        ax.legend(loc="upper left", bbox_to_anchor=(0.0, 0.9))
    ax.set_title(_title(title, data))
    return fig


SYNCHRONOUS_WIDTH = 0.08
"""Half-width of a synchronous line (fr and its harmonics) in :func:`plot_cascade_waterfall`'s clipping, as a
fraction of fr: wider than a line's main lobe for 24 or more recorded revolutions (Hann: 2 fr / R)."""


def _synchronous_clip(data: CascadeRows, A: np.ndarray) -> float:
    """Height at which the waterfall cuts its spectra: 1.5 times the 90th percentile over the drawn speeds of each
    one's largest non-synchronous amplitude (bins farther than :data:`SYNCHRONOUS_WIDTH` fr from every harmonic of
    fr; a percentile, so that one speed's transient does not set the scale), at least a tenth of the largest
    amplitude, at most the largest. A display rule, like the colour scale of a map: the 1x line of a rotor near a
    critical speed is tens of times its whirl lines, and on a common scale they would be flat."""
    fr = data.speeds_rpm[data.ok, None] / 60
    f = data.freq_hz[None, :]
    sync = np.abs(f - np.maximum(np.round(f / fr), 1) * fr) <= SYNCHRONOUS_WIDTH * fr
    rest = np.where(sync, 0.0, A[data.ok])
    full = float(np.nanmax(A))
    other = float(np.percentile(rest.max(axis=1), 90)) if rest.size else 0.0
    return min(full, max(1.5 * other, 0.1 * full))


def _base_lines(ax, data: CascadeRows, orders: Sequence[float], f_top: float) -> None:
    """The ``k x`` lines, fn1 and fn2 and the failed speeds' crosses on the waterfall's base plane (drawn on top)."""
    speeds = data.speeds_rpm
    s0, s1 = float(speeds.min()), float(speeds.max())
    for k in orders:
        end = min(s1, f_top * 60 / k)
        if end > s0:
            ax.plot([k * s0 / 60, k * end / 60], [s0, end], [0, 0], "--", color="k", lw=1.0, zorder=4)
            ax.text(k * end / 60, end, 0, " " + _order_label(k) + (" (fr)" if k == 1 else ""), fontsize=8,
                    path_effects=HALO, zorder=4)
    for j, fn in enumerate(data.fn_ref_hz):
        if fn is not None and fn <= f_top:
            ax.plot([fn, fn], [s0, s1], [0, 0], ":", color=MODE_COLOURS[j], lw=1.6, zorder=4)
            # at the near end: the order labels sit at the far end, where 0.5x meets fn1
            ax.text(fn, s0, 0, f"fn{j + 1} ", color=MODE_COLOURS[j], fontsize=8, ha="right", va="top",
                    path_effects=HALO, zorder=4)
    for n, s in enumerate(speeds[~data.ok]):
        ax.plot(np.linspace(0, f_top, 15), np.full(15, s), np.zeros(15), label=FAILED_LABEL if n == 0 else None,
                **FAILED_STYLE, zorder=4)
