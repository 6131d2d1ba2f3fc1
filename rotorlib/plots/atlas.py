"""Figures of a regime atlas (notebook 11, issue #9), in the house style of :mod:`rotorlib.plots.house`.

Each function takes a dataset of :meth:`rotorlib.atlas.Study.dataset` (or the onsets of
:func:`rotorlib.atlas.onsets`), draws on a new figure (or on the axes given) and returns the
:class:`~matplotlib.figure.Figure`; save it with :func:`rotorlib.plots.save_figure`. A map has the speed (rev/min)
on x and one other axis of the atlas on y (the disc-2 phase, the unbalance magnitude...); cells are centred on the
computed points and end midway between them. As in every figure of the project, categories take
:data:`rotorlib.plots.CATEGORY_COLOURS` (the categories of an atlas named by its modes at speed, ``mode 1 FW``...,
``decaying``: :func:`rotorlib.plots.category_colour`), displacements are in µm and failed points (contact,
divergence) are marked with black crosses and named in the legend, never left as silent gaps.

Contents
--------
:func:`plot_category_map`
    The regime category at every point.
:func:`plot_quantity_map`
    One numerical variable at every point: the dominant subsynchronous frequency, the peak-to-peak amplitude.
:func:`plot_onsets`
    Whirl, whip and second-mode onset speeds against a parameter.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.colors import BoundaryNorm, ListedColormap, LogNorm, Normalize
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from ..atlas_dataset import CategoryLegend
from ..errors import InputError
from ..regimes import CATEGORIES
from ..units import DISPLACEMENT_UNIT, UM_PER_M
from .house import (
    FAILED_LABEL,
    FAILED_STYLE,
    MODE_COLOURS,
    SPEED_LABEL,
    category_colour,
    cell_edges,
    place_legend,
    styled,
    subplots,
)

__all__ = ["plot_category_map", "plot_onsets", "plot_quantity_map"]

AXIS_LABELS = {
    "phase_deg": "phase of disc 2's unbalance (deg)",
    "me": "me of each disc (kg m)",
    "clearance": "journal clearance (m)",
    "viscosity": "oil viscosity (Pa s)",
}
"""Axis label of the rig's parameter axes (the :mod:`rotorlib.parameters` aliases); any other axis is labelled by
its parameter name and units (``journal[A].clearance (m)``)."""

QUANTITY_LABELS = {
    "sub_hz": "strongest subsynchronous line",
    "sub_amplitude": "its amplitude, 0-peak",
    "fn1_hz": "first-mode line",
    "fn2_hz": "second-mode line",
    "peak_to_peak": "journal y, P-P amplitude",
}
"""Colour-bar label of each variable of an atlas (its unit is added)."""

NO_VALUE_COLOUR = "#f2f2f2"
"""Cells without a value (no subsynchronous line, no regime)."""

ONSET_STYLES = {
    "whirl_onset_rpm": ("whirl onset", MODE_COLOURS[0], "--"),
    "whip_onset_rpm": ("whip onset", MODE_COLOURS[0], "-"),
    "fn2_onset_rpm": ("fn2 onset", MODE_COLOURS[1], "-"),
    "whirl_end_rpm": ("whirl end", MODE_COLOURS[0], ":"),
    "whip_end_rpm": ("whip end", MODE_COLOURS[0], "-."),
}
"""Label, colour and line style of each onset drawn by :func:`plot_onsets` (mode colours: fn1 blue, fn2 red)."""

_MARKERS = ("o", "s", "^", "D", "v")


def _categories(da: Any) -> list[str]:
    """The category of each code 0, 1, ... of an atlas's ``category`` variable (its
    :class:`~rotorlib.atlas_dataset.CategoryLegend`); the paper's when the variable has no legend (a dataset made by
    hand)."""
    if "flag_meanings" not in da.attrs:
        return list(CATEGORIES)
    return list(CategoryLegend.of(da).categories)


def _plane(ds: Any, var: str, y: str, sel: Mapping[str, float], where: str) -> tuple[Any, Any]:
    """``var`` and ``status`` of the atlas as (y, speed) arrays, after selecting one value of the other axes."""
    for name in (var, "status"):
        if name not in ds:
            raise InputError(f"{where}: the dataset has no variable {name!r}: allowed: a dataset of "
                             "rotorlib.atlas.Study.dataset")
    if y == "speed_rpm" or y not in ds.dims:
        raise InputError(f"{where}: y = {y!r}: allowed: one of the atlas's axes but speed_rpm "
                         f"({', '.join(d for d in ds.dims if d != 'speed_rpm')})")
    sub = ds.sel(**sel) if sel else ds
    if set(sub[var].dims) != {"speed_rpm", y}:
        raise InputError(f"{where}: the selection leaves dimensions {sub[var].dims}: allowed: one value of each "
                         f"dimension but speed_rpm and {y} (e.g. me=...)")
    return sub[var].transpose(y, "speed_rpm"), sub["status"].transpose(y, "speed_rpm")


def _y_axis(values: np.ndarray, y: str, y_ref: float | None, units: str) -> tuple[np.ndarray, str]:
    if y_ref is None:
        if units == "m" and y.endswith("clearance"):  # a clearance reads in micrometres, as every displacement
            label = AXIS_LABELS.get(y, f"{y} (m)").replace("(m)", f"({DISPLACEMENT_UNIT})")
            return values * UM_PER_M, label
        return values, AXIS_LABELS.get(y, f"{y} ({units})")
    if not (np.isfinite(y_ref) and y_ref > 0):
        raise InputError(f"y_ref = {y_ref!r}: allowed: a finite number > 0 (the unit of the y axis)")
    name = AXIS_LABELS.get(y, y).split(" (")[0]
    return values / y_ref, f"{name} / {y_ref:.5g} {units}".rstrip()


def _mesh_axes(ax: Axes, speeds: np.ndarray, yv: np.ndarray, y: str, y_label: str) -> None:
    ax.set_xlabel(SPEED_LABEL)
    ax.set_ylabel(y_label)
    ax.set_xlim(*cell_edges(speeds, 1e-12)[[0, -1]])
    ax.set_ylim(*cell_edges(yv, 1e-12)[[0, -1]])
    ax.grid(False)
    if y.endswith("phase_deg") and yv.size > 1 and np.ptp(yv) >= 90:  # any unbalance's phase: 30-degree ticks
        ax.set_yticks(np.arange(np.ceil(yv.min() / 30) * 30, yv.max() + 1e-9, 30))


def _failed(ax: Axes, speeds: np.ndarray, yv: np.ndarray, status: np.ndarray) -> list:
    """Crosses at the failed points; the legend handle when there are any."""
    iy, ix = np.nonzero(status > 0)
    if not iy.size:
        return []
    ax.plot(speeds[ix], yv[iy], zorder=5, **{**FAILED_STYLE, "ms": 4.5, "mew": 1.1})
    return [Line2D([], [], label=FAILED_LABEL, **FAILED_STYLE)]


@styled
def plot_category_map(ds: Any, y: str, ax: Axes | None = None, *, y_ref: float | None = None,
                      title: str | None = None, legend: str | None = "outside", **sel: float) -> Figure:
    """The regime category at every point of an atlas: speed on x, one parameter on y.

    Parameters
    ----------
    ds
        :meth:`rotorlib.atlas.Study.dataset`.
    y
        The axis drawn on y (``"phase_deg"``, ``"me"``...).
    ax
        Axes to draw on (default: a new figure).
    y_ref
        Draw ``y / y_ref`` (e.g. the magnitude over the paper's 1.1838e-4 kg m).
    title, legend
        Axes title; legend ``"outside"`` (right of the axes), ``"inside"`` or None.
    sel
        One value of every other axis (``me=...``).

    Notes
    -----
    Cells are coloured by :func:`category_colour` (the paper's categories: :data:`rotorlib.plots.CATEGORY_COLOURS`),
    the categories read off the dataset's legend (:class:`rotorlib.atlas_dataset.CategoryLegend`: the paper's for
    the rig, the modes' names for a rotor named by its modes); a point without a regime (failed, or not computed in a
    partial dataset) is left blank, and a failed one carries a cross.

    Examples
    --------
    >>> from rotorlib.examples import example_atlas
    >>> fig = plot_category_map(example_atlas(), "phase_deg")
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), ax.get_ylabel()
    ('speed (rev/min)', "phase of disc 2's unbalance (deg)")
    >>> [t.get_text() for t in ax.get_legend().get_texts()]
    ['synchronous', 'fn1', 'fn2', 'fn1+fn2', 'failed speed (contact/divergence)']
    >>> plt.close(fig)
    """
    cat, status = _plane(ds, "category", y, sel, "plot_category_map")
    speeds, yv_raw = cat["speed_rpm"].values, cat[y].values
    yv, y_label = _y_axis(yv_raw.astype(float), y, y_ref, cat[y].attrs.get("units", ""))
    codes = cat.values.astype(int)
    names = _categories(ds["category"])
    fig, ax = (subplots(figsize=(7.5, 3.8)) if ax is None else (ax.figure, ax))
    cmap = ListedColormap([category_colour(c) for c in names])
    norm = BoundaryNorm(np.arange(-0.5, len(names)), cmap.N)
    ax.pcolormesh(cell_edges(speeds, 1e-12), cell_edges(yv, 1e-12), np.ma.masked_less(codes, 0), cmap=cmap, norm=norm,
                  rasterized=True)
    _mesh_axes(ax, speeds, yv, y, y_label)
    handles: list = [Patch(facecolor=category_colour(c), label=c) for k, c in enumerate(names) if (codes == k).any()]
    handles += _failed(ax, speeds, yv, status.values)
    place_legend(ax, handles, legend)
    if title:
        ax.set_title(title)
    return fig


@styled
def plot_quantity_map(ds: Any, var: str, y: str, ax: Axes | None = None, *, y_ref: float | None = None,
                      log: bool | None = None, cmap: str = "viridis", vmin: float | None = None,
                      vmax: float | None = None, mark_modes: bool = True, label: str | None = None,
                      no_value: str = "no value", title: str | None = None, legend: str | None = "outside",
                      **sel: float) -> Figure:
    """One numerical variable of an atlas at every point: speed on x, one parameter on y, value in colour.

    Parameters
    ----------
    ds, y, ax, y_ref, title, legend, sel
        As in :func:`plot_category_map`.
    var
        A variable of the dataset: ``"sub_hz"`` (the strongest subsynchronous line), ``"peak_to_peak"``,
        ``"fn1_hz"``... A variable in metres is drawn in µm.
    log
        Logarithmic colour scale (default: for variables in metres).
    cmap, vmin, vmax
        Colour map and its limits (default: the finite values' range).
    mark_modes
        For a frequency (Hz), mark the reference natural frequencies ``fn1_ref_hz``, ``fn2_ref_hz`` of the
        dataset's attributes on the colour bar (an atlas named by its modes at speed has none: NaN, nothing is
        marked, its references change with the speed).
    label
        Colour-bar label, before the unit (default: :data:`QUANTITY_LABELS`, else the variable's name).
    no_value
        Legend label of the points without a value (e.g. ``"no subsynchronous line"``).

    Notes
    -----
    Points without a value (NaN: no subsynchronous line, or failed) are drawn light grey; failed ones carry a
    cross. The legend (those two) goes below the axes, the colour bar taking their right.

    Examples
    --------
    >>> from rotorlib.examples import example_atlas
    >>> fig = plot_quantity_map(example_atlas(), "peak_to_peak", "phase_deg")
    >>> fig.axes[1].get_ylabel()   # the colour bar
    'journal y, P-P amplitude (µm)'
    >>> plt.close(fig)
    """
    da, status = _plane(ds, var, y, sel, "plot_quantity_map")
    speeds = da["speed_rpm"].values
    yv, y_label = _y_axis(da[y].values.astype(float), y, y_ref, da[y].attrs.get("units", ""))
    units = da.attrs.get("units", "")
    values = np.asarray(da.values, dtype=float)
    if units == "m":
        values, units = values * UM_PER_M, DISPLACEMENT_UNIT
    log = (da.attrs.get("units") == "m") if log is None else bool(log)
    finite = values[np.isfinite(values)]
    if log:
        finite = finite[finite > 0]
    lo = vmin if vmin is not None else (float(finite.min()) if finite.size else 1.0)
    hi = vmax if vmax is not None else (float(finite.max()) if finite.size else 10.0)
    if not lo < hi:
        lo, hi = (lo / 2, lo * 2) if log else (lo - 0.5, lo + 0.5)
    norm = LogNorm(lo, hi) if log else Normalize(lo, hi)
    cm = plt.get_cmap(cmap).with_extremes(bad=NO_VALUE_COLOUR)
    fig, ax = (subplots(figsize=(7.5, 3.8)) if ax is None else (ax.figure, ax))
    shown = np.ma.masked_invalid(np.where(values > 0, values, np.nan) if log else values)
    mesh = ax.pcolormesh(cell_edges(speeds, 1e-12), cell_edges(yv, 1e-12), shown, cmap=cm, norm=norm, rasterized=True)
    _mesh_axes(ax, speeds, yv, y, y_label)
    text = label or QUANTITY_LABELS.get(var, var)
    cbar = fig.colorbar(mesh, ax=ax, label=f"{text} ({units})" if units else text, pad=0.02)
    if mark_modes and units == "Hz":
        for k, name in enumerate(("fn1", "fn2")):
            f = float(ds.attrs.get(f"{name}_ref_hz", np.nan))
            if np.isfinite(f) and lo <= f <= hi:
                cbar.ax.axhline(f, color=MODE_COLOURS[k], lw=2)
                cbar.ax.text(-0.15, f, name, transform=cbar.ax.get_yaxis_transform(), ha="right", va="center",
                             color=MODE_COLOURS[k], fontsize=8)
    handles: list = []
    if np.isnan(values).any():
        handles.append(Patch(facecolor=NO_VALUE_COLOUR, edgecolor="0.6", label=no_value))
    handles += _failed(ax, speeds, yv, status.values)
    if handles:
        place_legend(ax, handles, legend, below=True)
    if title:
        ax.set_title(title)
    return fig


@styled
def plot_onsets(items: Mapping[str, Any], along: str, ax: Axes | None = None, *, y_ref: float | None = None,
                quantities: Sequence[str] = ("whirl_onset_rpm", "whip_onset_rpm", "fn2_onset_rpm"),
                title: str | None = None, legend: str | None = "outside") -> Figure:
    """Onset speeds (:func:`rotorlib.atlas.onsets`) against a parameter, one marker per item.

    Parameters
    ----------
    items
        Label -> onsets dataset along ``along`` (e.g. ``{"0 deg": onsets(ds, "me", phase_deg=0), ...}``).
    along
        The parameter on x.
    ax, y_ref, title, legend
        As in :func:`plot_category_map` (``y_ref`` scales x here).
    quantities
        Variables drawn (:data:`ONSET_STYLES`); a missing onset (NaN) is a gap.

    Examples
    --------
    >>> from rotorlib.atlas import onsets
    >>> from rotorlib.examples import example_atlas
    >>> fig = plot_onsets({"example": onsets(example_atlas(), "phase_deg")}, "phase_deg")
    >>> fig.axes[0].get_ylabel(), [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    ('speed (rev/min)', ['whirl onset', 'whip onset', 'fn2 onset'])
    >>> plt.close(fig)
    """
    if not isinstance(items, Mapping) or not items:
        raise InputError("plot_onsets: items must be a non-empty mapping label -> onsets dataset")
    bad = [q for q in quantities if q not in ONSET_STYLES]
    if bad:
        raise InputError(f"plot_onsets: quantity {bad[0]!r}: allowed: {', '.join(ONSET_STYLES)}")
    fig, ax = (subplots(figsize=(7.0, 3.8)) if ax is None else (ax.figure, ax))
    handles = []
    x_label = AXIS_LABELS.get(along, along)
    for k, (label, o) in enumerate(items.items()):
        if along not in o.dims:
            raise InputError(f"plot_onsets: {label!r} is not along {along!r} (dims {tuple(o.dims)})")
        x, x_label = _y_axis(o[along].values.astype(float), along, y_ref, o[along].attrs.get("units", ""))
        marker = _MARKERS[k % len(_MARKERS)]
        second = str(o.attrs.get("modes", "fn1, fn2")).split(", ")[-1]  # an atlas named by its modes: its name
        for q in quantities:
            name, colour, ls = ONSET_STYLES[q]
            if q == "fn2_onset_rpm" and second != "fn2":
                name = f"{second} onset"
            text = name if len(items) == 1 else f"{name}, {label}"
            (line,) = ax.plot(x, o[q].values, color=colour, ls=ls, marker=marker, label=text,
                              mfc="white" if ls != "-" else colour)
            handles.append(line)
    ax.set_xlabel(x_label)
    ax.set_ylabel(SPEED_LABEL)
    if along.endswith("phase_deg") and y_ref is None:
        ax.set_xticks(np.arange(0, max(180.0, float(np.max(x))) + 1, 30))
    place_legend(ax, handles, legend)
    if title:
        ax.set_title(title)
    return fig
