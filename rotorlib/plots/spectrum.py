"""One amplitude spectrum (0-peak, µm against Hz) with its named lines written at their peaks."""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib.pyplot as plt  # noqa: F401 - the doctests close their figures with it
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from .. import checks
from ..errors import InputError
from ..peaks import Components
from ..signal import Spectrum
from ..units import UM_PER_M
from .house import FREQUENCY_LABEL, HALO, ZERO_PEAK_LABEL, component_colour, new_axes, styled
from .onespeed import Source, as_record

__all__ = ["plot_spectrum"]


@styled
def plot_spectrum(
    source: Spectrum | Components | Source,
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
    """One amplitude spectrum (0-peak, µm against Hz) with its named components written at their lines.

    The paper's Figs. 20b, 23b and the explorer's spectrum panel. Names are those of a
    :class:`~rotorlib.peaks.Components` (``fr``, ``fn1``, ``fr-fn1``, ``fn1+fn2``, ...); a line's
    marker and name are black for harmonics of fr, in mode 1's colour when they involve fn1, mode 2's
    for fn2, purple for both.

    Parameters
    ----------
    source
        A 1-D :class:`~rotorlib.signal.Spectrum`; a :class:`~rotorlib.peaks.Components` alone (its
        lines drawn as stems); a :class:`~rotorlib.record.SpeedRecord`, a
        :class:`~rotorlib.newmark.TimeResult` or a ``(sweep, speed_rpm)`` pair, whose
        :meth:`~rotorlib.record.SpeedRecord.spectrum` of ``dof`` is drawn.
    ax
        As in :func:`~rotorlib.plots.plot_campbell`.
    dof
        DOF of a record (default the journal's y, or the first y recorded).
    components
        Named lines to annotate; default a record's :meth:`~rotorlib.record.SpeedRecord.components` (with
        ``fn_ref_hz``, default the record's, as references); a bare Spectrum has none unless given.
    fr_hz
        Rotation frequency of a bare Spectrum or Components (for the default ``f_max_hz``).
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
    >>> from rotorlib.examples import example_sweep
    >>> fig = plot_spectrum((example_sweep(), 5000))
    >>> ax = fig.axes[0]
    >>> ax.get_xlabel(), ax.get_ylabel()
    ('frequency (Hz)', 'amplitude, 0-peak (µm)')
    >>> [t.get_text() for t in ax.texts]
    ['fn1', 'fr', '2fr']
    >>> plt.close(fig)
    """
    where = "plot_spectrum"
    max_labels = checks.positive_int(max_labels, where, "max_labels", low=0)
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
    else:
        rec = as_record(source, where)
        d = rec.dof(dof, where)
        spectrum, fr = rec.spectrum(d), rec.fr_hz
        if comps is None:
            comps = rec.components(d, fn_ref_hz)
        label = title if title is not None else f"{rec.speed_rpm:,.0f} rev/min, {d}"
    if comps is not None and not isinstance(comps, Components):
        raise InputError(f"{where}: components is a {type(comps).__name__}: allowed: Components "
                         "(rotorlib.peaks.named_components)")
    named = [p for p in (comps.peaks if comps is not None else []) if p.name is not None]
    shown = named[:max_labels] if annotate else []
    f_top = _top(f_max_hz, shown, fr, spectrum, where)
    shown = [p for p in shown if p.freq_hz <= f_top]
    fig, ax = new_axes(ax)
    if spectrum is not None:
        keep = spectrum.freq_hz <= f_top * (1 + 1e-12)
        ax.plot(spectrum.freq_hz[keep], np.asarray(spectrum.amplitude)[keep] * UM_PER_M, "-", lw=1.0, color="0.25")
        peak = float(np.max(np.asarray(spectrum.amplitude)[keep])) * UM_PER_M
    else:
        lines = [p for p in comps.peaks if p.freq_hz <= f_top]
        ax.vlines([p.freq_hz for p in lines], 0, [p.amplitude * UM_PER_M for p in lines],
                  colors=[component_colour(p.coefficients) for p in lines], lw=1.5)
        peak = max([p.amplitude * UM_PER_M for p in lines] + [0.0])
    _write_names(ax, shown, f_top)
    ax.set_xlim(0, f_top)
    if logy:
        ax.set_yscale("log")
        if peak > 0:
            ax.set_ylim(peak * 1e-4, peak * 3)
    else:
        ax.set_ylim(0, 1.25 * peak if peak > 0 else 1.0)
    ax.set_xlabel(FREQUENCY_LABEL)
    ax.set_ylabel(ZERO_PEAK_LABEL)
    if label:
        ax.set_title(label)
    return fig



def _top(f_max_hz: float | None, shown: list, fr: float | None, spectrum: Spectrum | None, where: str) -> float:
    """Top of the frequency axis: ``f_max_hz``, or 1.2 times the highest line named, at least 2.5 fr, within the
    spectrum."""
    if f_max_hz is not None:
        f_top = float(f_max_hz)
        if not f_top > 0:
            raise InputError(f"{where}: f_max_hz = {f_max_hz!r}: allowed: a frequency > 0 Hz")
        return f_top
    f_top = max([1.2 * p.freq_hz for p in shown] + ([2.5 * fr] if fr else []) + [0.0])
    if spectrum is not None:
        f_top = min(f_top, float(spectrum.freq_hz[-1])) if f_top > 0 else float(spectrum.freq_hz[-1])
    if not f_top > 0:
        raise InputError(f"{where}: nothing to draw: allowed: a Spectrum, or Components with named lines")
    return f_top


def _write_names(ax: Axes, shown: list, f_top: float) -> None:
    """A marker and the name at each named line, names of close lines staggered upwards."""
    level, last = 0, -np.inf
    for p in sorted(shown, key=lambda p: p.freq_hz):
        level = level + 1 if p.freq_hz - last < 0.05 * f_top else 0
        last = p.freq_hz
        colour = component_colour(p.coefficients)
        ax.plot([p.freq_hz], [p.amplitude * UM_PER_M], "v", ms=4, color=colour, zorder=5)
        ax.annotate(p.name, (p.freq_hz, p.amplitude * UM_PER_M), xytext=(0, 5 + 9 * level), textcoords="offset points",
                    ha="center", va="bottom", fontsize=7.5, color=colour, path_effects=HALO)
