"""Figures of the stability and run-up analyses (notebooks 09 and 10), in the house style of :mod:`rotorlib.plots`.

Each function takes result objects of :mod:`rotorlib.stability` or :mod:`rotorlib.runup`, draws on a new figure (or
on the axes given) and returns the :class:`~matplotlib.figure.Figure`; save it with
:func:`rotorlib.plots.save_figure`. Speeds in rev/min, frequencies in Hz, displacements and amplitudes in µm (the
eccentricity e/c and the deviations of a decay over c).

Contents
--------
Bearing and rotor stability
    :func:`plot_bearing_coefficients`, :func:`plot_stability_map`, :func:`plot_rigid_chart`,
    :func:`plot_decay_and_growth`
Run-up and run-down
    :func:`plot_critical_passage`, :func:`plot_spectrogram`, :func:`plot_whip_hysteresis`
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import matplotlib.pyplot as plt  # noqa: F401 - the doctests close their figures with it
import numpy as np
from matplotlib.axes import Axes
from matplotlib.colors import LogNorm
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ..film_coefficients import BearingCoefficients
from ..runup_spectra import Spectrogram, WhipSpeeds
from ..stability import RigidChart, StabilityMap, Threshold
from ..units import DISPLACEMENT_UNIT, UM_PER_M
from .house import FREQUENCY_LABEL, MODE_COLOURS, SPEED_LABEL, TIME_LABEL, ZERO_PEAK_LABEL, subplots

__all__ = [
    "plot_bearing_coefficients",
    "plot_critical_passage",
    "plot_decay_and_growth",
    "plot_rigid_chart",
    "plot_spectrogram",
    "plot_stability_map",
    "plot_whip_hysteresis",
]

_ENTRIES = (("xx", 0, 0), ("xy", 0, 1), ("yx", 1, 0), ("yy", 1, 1))


def plot_bearing_coefficients(bc: BearingCoefficients, closed_form: bool = True, every: int = 4) -> Figure:
    """The eight film coefficients: over the load against eccentricity (top), in SI units against speed (bottom).

    Parameters
    ----------
    bc
        From :func:`rotorlib.film_coefficients.bearing_coefficients`.
    closed_form
        Mark the closed-form short-bearing values (:meth:`~rotorlib.film_coefficients.BearingCoefficients.closed_form`)
        on the top panels, at every ``every``-th speed.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> from rotorlib.film_coefficients import bearing_coefficients
    >>> fig = plot_bearing_coefficients(bearing_coefficients(load_rotor("data/rig.toml"), [1000, 4000, 16000]))
    >>> len(fig.axes), fig.axes[2].get_xlabel()
    (4, 'speed (rev/min)')
    >>> plt.close(fig)
    """
    fig, ax = subplots(2, 2, figsize=(10.5, 7.0))
    e = bc.eccentricity
    kc, cc = bc.closed_form() if closed_form else (None, None)
    for col, (dimless, cf, dim, unit, scale, name) in enumerate(
        ((bc.k_load, kc, bc.K, "MN/m", 1e-6, "k"), (bc.c_load, cc, bc.C, "kN s/m", 1e-3, "c"))
    ):
        top, bottom = ax[0, col], ax[1, col]
        for j, (lab, r, s) in enumerate(_ENTRIES):
            colour = MODE_COLOURS[j]
            top.plot(e, dimless[:, r, s], "-", color=colour, label=f"${name}_{{{lab}}}$")
            if cf is not None:
                top.plot(e[::every], cf[::every, r, s], "o", mfc="none", color=colour, ms=5)
            bottom.plot(bc.speeds_rpm, dim[:, r, s] * scale, "-", color=colour, label=f"${name.upper()}_{{{lab}}}$")
        top.axhline(0, color="0.5", lw=0.8)
        bottom.axhline(0, color="0.5", lw=0.8)
        top.set_xlabel("eccentricity ratio e/c")
        top.set_ylabel("stiffness K c / W" if name == "k" else "damping C c omega / W")
        bottom.set_xlabel(SPEED_LABEL)
        bottom.set_ylabel(f"{'stiffness' if name == 'k' else 'damping'} ({unit})")
        bottom.set_xscale("log")
        handles = top.get_legend_handles_labels()[0]
        if cf is not None:
            handles = [*handles, Line2D([], [], ls="", marker="o", mfc="none", color="k",
                                        label="closed form (Ocvirk)")]
        top.legend(handles=handles, loc="best")
        bottom.legend(loc="best")
    ax[0, 0].set_title("Over the load, against eccentricity")
    ax[0, 1].set_title("Over the load, against eccentricity")
    ax[1, 0].set_title("In SI units, against speed")
    ax[1, 1].set_title("In SI units, against speed")
    return fig


def plot_stability_map(sm: StabilityMap, thresholds: Sequence[Threshold] = (), max_hz: float | None = None,
                       min_logdec: float | None = None) -> Figure:
    """Damped frequencies (left) and log decrements (right) of the linearised rotor against speed.

    Forward-whirl modes are filled dots, backward open; thresholds (:func:`rotorlib.stability.threshold_speed`)
    are vertical lines. The log decrement axis is cut at ``min_logdec`` below and at 1.5 above (heavily damped
    modes do not matter for stability).

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> from rotorlib.stability import stability_map
    >>> fig = plot_stability_map(stability_map(load_rotor("data/rig.toml"), [3000, 9000, 15000]))
    >>> [a.get_ylabel() for a in fig.axes]
    ['frequency (Hz)', 'log decrement']
    >>> plt.close(fig)
    """
    fig, (af, ad) = subplots(1, 2, figsize=(11, 4.3))
    s = np.repeat(sm.speeds_rpm[:, None], sm.eigenvalues.shape[1], axis=1)
    f = sm.frequencies_hz
    d = sm.log_decrements
    for whirl, face in (("FW", None), ("BW", "none")):
        sel = sm.whirl == whirl
        if not sel.any():  # the legend names only what is drawn
            continue
        kw = {"ls": "", "marker": "o", "ms": 3.5, "color": MODE_COLOURS[0] if whirl == "FW" else MODE_COLOURS[1]}
        if face:
            kw["mfc"] = face
        af.plot(s[sel], f[sel], label=whirl, **kw)
        ad.plot(s[sel], d[sel], label=whirl, **kw)
    top = max_hz if max_hz is not None else float(np.nanmax(f)) * 1.05
    af.plot(sm.speeds_rpm, sm.speeds_rpm / 60, ":", color="0.35", label="1x")
    af.plot(sm.speeds_rpm, sm.speeds_rpm / 120, "--", color="0.6", lw=1, label="0.5x")
    af.set_ylim(0, top)
    ad.axhline(0, color="k", lw=0.8)
    lo = min_logdec if min_logdec is not None else min(-0.3, float(np.nanmin(d)) * 1.1)
    ad.set_ylim(lo, 1.5)
    for i, th in enumerate(thresholds):
        for a in (af, ad):
            a.axvline(th.speed_rpm, color=MODE_COLOURS[2 + i], ls="--", lw=1.2,
                      label=f"threshold {th.speed_rpm:,.0f} rev/min" if a is af else None)
        ad.annotate(f"{th.speed_rpm:.0f} rev/min\n{th.whirl_hz:.1f} Hz", (th.speed_rpm, lo), xytext=(4, 6),
                    textcoords="offset points", fontsize=7.5, color=MODE_COLOURS[2 + i])
    for a in (af, ad):
        a.set_xlabel(SPEED_LABEL)
        a.set_xlim(sm.speeds_rpm[0], sm.speeds_rpm[-1])
    af.set_ylabel(FREQUENCY_LABEL)
    ad.set_ylabel("log decrement")
    af.legend(loc="upper left")
    ad.legend(loc="upper right")
    return fig


def plot_rigid_chart(chart: RigidChart, limit: float | None = None,
                     points: Mapping[str, tuple[float, float]] | None = None) -> Figure:
    """Threshold speed ``omega_th sqrt(c / g)`` of a rigid rotor on short bearings against eccentricity ratio (left)
    and against the Sommerfeld number ``S (L/D)^2`` (right); below the curve the rotor is stable.

    ``points`` marks labelled ``(eccentricity, speed_bar)`` pairs (e.g. a rotor's threshold).

    Examples
    --------
    >>> from rotorlib.stability import rigid_rotor_chart
    >>> fig = plot_rigid_chart(rigid_rotor_chart(np.linspace(0.05, 0.75, 15)), limit=0.756)
    >>> fig.axes[1].get_xscale()
    'log'
    >>> plt.close(fig)
    """
    fig, (ae, asf) = subplots(1, 2, figsize=(11, 4.3))
    ok = np.isfinite(chart.speed_bar)
    top = min(12.0, float(np.max(chart.speed_bar[ok])) * 1.1) if ok.any() else 12.0
    for a, x in ((ae, chart.eccentricity), (asf, chart.sommerfeld_ld2)):
        a.plot(x[ok], chart.speed_bar[ok], "-", color=MODE_COLOURS[0], label="threshold (stable below)")
        a.fill_between(x[ok], chart.speed_bar[ok], top, color=MODE_COLOURS[1], alpha=0.12, label="unstable")
        a.set_ylim(0, top)
        a.set_ylabel("threshold speed omega sqrt(c / g)")
    if limit is not None:
        ae.axvline(limit, color=MODE_COLOURS[1], ls="--", lw=1.2, label=f"e = {limit:.3f}: stable above")
    for i, (label, (e, sb)) in enumerate((points or {}).items()):
        ae.plot([e], [sb], "s", color=MODE_COLOURS[2 + i], label=label)
    ae.set_xlabel("eccentricity ratio e/c")
    ae.set_xlim(0, 1)
    asf.set_xscale("log")
    asf.set_xlabel("Sommerfeld number S (L/D)^2")
    ae.legend(loc="upper left")
    asf.legend(loc="upper right")
    return fig


def plot_decay_and_growth(curves: Mapping[str, tuple[np.ndarray, np.ndarray]],
                          orbits: Mapping[str, tuple[np.ndarray, np.ndarray]] | None = None,
                          rates: Mapping[str, float] | None = None) -> Figure:
    """Deviation from the equilibrium against time (log scale, left) and journal orbits (right).

    Parameters
    ----------
    curves
        Label -> ``(t, deviation)``, deviation in units of c.
    orbits
        Label -> ``(x, y)`` over c, drawn inside the clearance circle.
    rates
        Label -> linear growth rate (1/s): drawn as ``deviation(t0) exp(rate (t - t0))`` from the first sample.

    Examples
    --------
    >>> t = np.linspace(0, 1, 50)
    >>> fig = plot_decay_and_growth({"below": (t, 0.02 * np.exp(-t))}, rates={"below": -1.0})
    >>> fig.axes[0].get_yscale()
    'log'
    >>> plt.close(fig)
    """
    n = 2 if orbits else 1
    fig, axes = subplots(1, n, figsize=(11 if n == 2 else 6.4, 4.3))
    ax = axes[0] if n == 2 else axes
    for i, (label, (t, dev)) in enumerate(curves.items()):
        colour = MODE_COLOURS[i]
        ax.plot(t, dev, "-", color=colour, lw=1.0, label=label)
        if rates and label in rates:
            ax.plot(t, dev[0] * np.exp(rates[label] * (t - t[0])), ":", color=colour, lw=1.5,
                    label=f"linear, {rates[label]:+.2f} 1/s")
    ax.set_yscale("log")
    lo = min(float(np.min(dev[dev > 0])) for _, dev in curves.values())
    hi = max(float(np.max(dev)) for _, dev in curves.values())
    ax.set_ylim(lo / 3, hi * 3)  # the linear extrapolations would run off the data
    ax.set_xlabel(TIME_LABEL)
    ax.set_ylabel("journal deviation from equilibrium / c")
    ax.legend(loc="best")
    if orbits:
        ao = axes[1]
        th = np.linspace(0, 2 * np.pi, 361)
        ao.plot(np.cos(th), np.sin(th), "-", color="0.3", lw=1, label="clearance")
        for i, (label, (x, y)) in enumerate(orbits.items()):
            ao.plot(x, y, "-", color=MODE_COLOURS[i], lw=0.8, label=label)
        ao.set_aspect("equal")
        ao.set_xlabel("x/c")
        ao.set_ylabel("y/c")
        ao.legend(loc="upper left", fontsize=7.5)
    return fig


def plot_critical_passage(runs: Mapping[str, tuple[np.ndarray, np.ndarray]], steady: tuple[np.ndarray, np.ndarray],
                          ax: Axes | None = None) -> Figure:
    """Orbit radius against speed through a critical speed, beside the steady-state (frequency-domain) amplitude.

    ``runs``: label -> ``(speed_rpm, radius_m)``; ``steady``: ``(speed_rpm, amplitude_m)``. Shown in µm.

    Examples
    --------
    >>> s = np.linspace(1000, 2500, 50)
    >>> fig = plot_critical_passage({"up": (s, 1e-3 * np.ones(50))}, (s, 1e-3 * np.ones(50)))
    >>> fig.axes[0].get_ylabel()
    'disc orbit radius (µm)'
    >>> plt.close(fig)
    """
    if ax is None:
        fig, ax = subplots()
    else:
        fig = ax.figure
    ax.plot(steady[0], steady[1] * UM_PER_M, "-", color="k", lw=2.2, alpha=0.35,
            label="steady state (frequency domain)")
    for i, (label, (s, r)) in enumerate(runs.items()):
        ax.plot(s, r * UM_PER_M, "-", color=MODE_COLOURS[i], lw=1.0, label=label)
    ax.set_xlabel(SPEED_LABEL)
    ax.set_ylabel(f"disc orbit radius ({DISPLACEMENT_UNIT})")
    ax.legend(loc="upper left")
    return fig


def plot_spectrogram(sg: Spectrogram, clearance: float, max_hz: float = 150.0, fn_ref_hz: Sequence[float] = (),
                     floor: float = 1e-4, title: str | None = None) -> Figure:
    """Cascade of a run-up (left, speed rising) and run-down (right, speed falling) as amplitude maps (0-peak, µm).

    The 1x and 0.5x lines follow the running speed; ``fn_ref_hz`` (e.g. fn1, fn2) are drawn as horizontal lines.
    Amplitudes below ``floor`` times the ``clearance`` (m) are clipped; the colour scale is logarithmic.

    Examples
    --------
    >>> from rotorlib.runup_spectra import spectrogram
    >>> from rotorlib.speed_profile import SpeedProfile
    >>> p = SpeedProfile.up_down(3000, 6000, 300)
    >>> t = np.arange(20_001) / 1000
    >>> sg = spectrogram(1e-5 * np.cos(2 * np.pi * 28 * t) + 1e-6 * np.cos(p.angle(t)), 1000.0, p)
    >>> fig = plot_spectrogram(sg, 3e-4, fn_ref_hz=(28.6,))
    >>> [a.get_xlabel() for a in fig.axes[:2]]
    ['speed (rev/min), run-up', 'speed (rev/min), run-down']
    >>> plt.close(fig)
    """
    fig, axes = subplots(1, 2, figsize=(12, 4.6), sharey=True)
    keep = sg.freq_hz <= max_hz
    f = sg.freq_hz[keep]
    low = floor * clearance * UM_PER_M
    amp = np.clip(sg.amplitude[:, keep] * UM_PER_M, low, None)
    norm = LogNorm(vmin=low, vmax=max(float(amp.max()), low * 10))
    mesh = None
    for ax, sense, label in ((axes[0], 1, "run-up"), (axes[1], -1, "run-down")):
        sel = np.flatnonzero(sg.direction == sense)
        if sel.size < 2:
            ax.set_xlabel(f"{SPEED_LABEL}, {label}")
            continue
        s = sg.speed_rpm[sel]
        order = np.argsort(s)
        mesh = ax.pcolormesh(s[order], f, amp[sel][order].T, norm=norm, shading="nearest", cmap="viridis",
                             rasterized=True)
        first = ax is axes[0]  # one legend, on the run-up panel
        ax.plot(s[order], s[order] / 60, ":", color="w", lw=1, label="1x" if first else None)
        ax.plot(s[order], s[order] / 120, "--", color="w", lw=0.8, label="0.5x" if first else None)
        for k, fn in enumerate(fn_ref_hz, 1):
            ax.axhline(fn, color="orange", lw=0.8, ls="-.", label=(f"fn{k}" if len(fn_ref_hz) > 1 else "fn")
                       if first and k <= 2 else None)
        ax.set_xlim(s.min(), s.max())
        ax.set_ylim(0, max_hz)
        ax.set_xlabel(f"{SPEED_LABEL}, {label}")
        ax.grid(False)
    axes[1].invert_xaxis()
    axes[0].set_ylabel(FREQUENCY_LABEL)
    if mesh is not None:
        fig.colorbar(mesh, ax=axes, label=ZERO_PEAK_LABEL, shrink=0.9)
    if axes[0].get_legend_handles_labels()[0]:
        axes[0].legend(loc="upper left", fontsize=7.5)
    if title:
        fig.suptitle(title)
    return fig


def plot_whip_hysteresis(items: Mapping[str, tuple[Spectrogram, WhipSpeeds]], clearance: float,
                         ax: Axes | None = None) -> Figure:
    """Amplitude of the subsynchronous line near fn1 against speed, up (solid) and down (dashed), with onsets
    (triangles up) and offsets (triangles down) and each run's threshold (dotted); 0-peak, in µm, clipped below
    1e-6 times the ``clearance`` (m).

    Examples
    --------
    >>> from rotorlib.runup_spectra import spectrogram, whip_speeds
    >>> from rotorlib.speed_profile import SpeedProfile
    >>> p = SpeedProfile.up_down(3000, 6000, 300)
    >>> t = np.arange(20_001) / 1000
    >>> sg = spectrogram(1e-5 * np.cos(2 * np.pi * 28 * t), 1000.0, p)
    >>> fig = plot_whip_hysteresis({"demo": (sg, whip_speeds(sg, 28.0, 1e-6))}, 3e-4)
    >>> fig.axes[0].get_yscale()
    'log'
    >>> plt.close(fig)

    The legend names only what is drawn: a run-down that whips throughout has no run-up line and no onset or
    offset marker.

    >>> down = spectrogram(1e-5 * np.cos(2 * np.pi * 28 * t), 1000.0, SpeedProfile.ramp(6000, 3000, 150))
    >>> fig = plot_whip_hysteresis({"down": (down, whip_speeds(down, 28.0, 1e-6))}, 3e-4)
    >>> [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    ['down', 'run-down', 'whip threshold']
    >>> plt.close(fig)
    """
    if ax is None:
        fig, ax = subplots(figsize=(8, 4.5))
    else:
        fig = ax.figure
    drawn = set()  # the kinds of line and marker drawn: the legend names only those
    for i, (label, (sg, w)) in enumerate(items.items()):
        colour = MODE_COLOURS[i % len(MODE_COLOURS)]
        a = np.clip(w.sub_amplitude * UM_PER_M, 1e-6 * clearance * UM_PER_M, None)
        for sense, ls in ((1, "-"), (-1, "--")):
            sel = sg.direction == sense
            if sel.any():
                ax.plot(sg.speed_rpm[sel], a[sel], ls, color=colour, lw=1.0, label=label)
                label = None
                drawn.add(sense)
        for v, marker in ((w.onset_rpm, "^"), (w.offset_rpm, "v")):
            if v is not None:
                ax.plot([v], [w.threshold * UM_PER_M], marker, color=colour, ms=8, mec="k", zorder=5)
                drawn.add(marker)
        ax.axhline(w.threshold * UM_PER_M, color=colour, ls=":", lw=0.8)
        drawn.add("threshold")
    ax.set_yscale("log")
    ax.set_xlabel(SPEED_LABEL)
    ax.set_ylabel(f"subsynchronous amplitude near fn1, 0-peak ({DISPLACEMENT_UNIT})")
    keys = [(1, Line2D([], [], color="k", ls="-", label="run-up")),
            (-1, Line2D([], [], color="k", ls="--", label="run-down")),
            ("^", Line2D([], [], ls="", marker="^", color="k", label="onset (up)")),
            ("v", Line2D([], [], ls="", marker="v", color="k", label="offset (down)")),
            ("threshold", Line2D([], [], color="k", ls=":", lw=0.8, label="whip threshold"))]
    handles = ax.get_legend_handles_labels()[0] + [h for k, h in keys if k in drawn]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    return fig
