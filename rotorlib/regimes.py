"""Motion regimes of a speed sweep: periodic, quasi-periodic or chaotic; whirl or whip.

:func:`classify` labels the response at one speed from its Poincaré points **and** its spectrum;
:func:`whirl_or_whip` tells oil whirl (subsynchronous frequency tracking the speed) from oil whip
(locked near the first natural frequency) over a sweep. The rows of the paper's Table 5 and the turning points
are :mod:`rotorlib.regime_tables`.

Categories (:attr:`Regime.category`)
    With the paper's references (fn1, fn2 at rest; ``fn1_hz``, ``fn2_hz`` of :func:`classify`):
    ``"synchronous"``: period-1 motion (only harmonics of fr); ``"fn1"``: a component involving the
    first-mode whirl/whip frequency and none involving fn2; ``"fn2"``: the converse; ``"fn1+fn2"``:
    both; ``"other"``: motion that is not period-1 yet shows no component involving fn1 or fn2 (e.g.
    broadband chaos without a line in the mode bands). These are the paper's (Table 5); a decaying
    line keeps its name there, its rate is in :attr:`Regime.growth_rate`.

    With the rotor's own modes at the running speed (``modes`` of :func:`classify`, any number of
    them): ``"synchronous"``; the label of the mode each named line belongs to (``"mode 1 FW"``,
    ``"mode 1 FW+mode 2 FW"`` for two); ``"decaying"``: the strongest non-synchronous line dies away
    over the record (:data:`DECAY_FRACTION`; a transient, never a whirl); ``"other"`` as above.

**Naming by modes** in :func:`classify` (``modes``: the rotor's modes at this speed, any number of them, e.g.
:meth:`rotorlib.modal.ModeReferences.at`): the strongest non-synchronous line belongs to the
nearest mode (ratio of frequencies closest to 1) of its own whirl sense (forward when ``x + i y``
turns as ``exp(+i 2 pi f t)`` at it, from the Hann-windowed record; any mode if none has that
sense), an unstable mode (positive real part) within :data:`UNSTABLE_BAND` first: the mode it grew
out of; a second mode is the strongest other non-synchronous line that is no combination
``a fr + k f_1`` (``|a| + |k| <= 5``) of the first and belongs to another mode. The two lines are
the bases ``fn1`` (the lower mode) and ``fn2`` of the names (:func:`rotorlib.peaks.name_peaks`),
and :attr:`Regime.mode_labels` says which modes they are.

**Growth**: the rate of the strongest non-synchronous line over the record
(:func:`rotorlib.growth.line_growth_rate`) is :attr:`Regime.growth_rate`; with naming by modes a
line that keeps less than :data:`DECAY_FRACTION` of its amplitude from the first half of the
record to the second makes the category ``"decaying"``.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from . import checks
from .errors import InputError
from .modal import ModeLine
from .peaks import (
    Components,
    NamedPeak,
    _explained,
    _non_synchronous,
    broadband_fraction,
    component_coefficients,
    find_peaks,
    name_peaks,
    named_components,
)
from .signal import Spectrum, amplitude_spectrum, mask_runs, poincare_section

__all__ = [
    "CATEGORIES",
    "DECAY_FRACTION",
    "KINDS",
    "UNSTABLE_BAND",
    "Regime",
    "classify",
    "poincare_period",
    "whirl_or_whip",
]

KINDS = ("period-1", "period-n", "quasi-periodic", "chaotic")
CATEGORIES = ("synchronous", "fn1", "fn2", "fn1+fn2", "other")
"""The paper's categories (references at rest); naming by modes adds ``"decaying"`` and mode labels."""

DECAY_FRACTION = 0.95
"""A non-synchronous line whose amplitude over the second half of the record is below this fraction of that over
the first half (a growth rate below ``ln(0.95) / T_half``: -0.06 1/s for 100 revolutions at 3,000 rev/min) is a
decaying transient. Sustained lines measure above it: the Jeffcott rotor's whirl limit cycles (data/
jeffcott_two_journals.toml, 4,350-5,000 rev/min every 50, 200 + 100 revolutions) keep 0.987-1.82 of it, the rig's
whirl and whip (loading conditions 1 and 2, 200 rev/min grid) 0.96-1.8 (quasi-periodic and chaotic whip fluctuate
by a few per cent). Transients measure below: the Jeffcott's at 4,150-4,300 rev/min, just under its linear
threshold (4,321 rev/min), keep 0.34-0.90 (rates -1.5 to -0.15 1/s, tending to 0 at the threshold as the linear
growth rate does), the rig's second-mode lines of loading condition 2 at 12,000-13,000 rev/min 0.46-0.70
(tests/test_any_rotor_sweeps.py)."""

UNSTABLE_BAND = 1.25
"""How far (frequency ratio) a line may sit from an unstable mode and still be named by it before a nearer stable
mode: a whirl limit cycle's frequency drifts from the linear mode's as it grows (measured, 200 + 100 revolutions:
the Jeffcott rotor's by up to 6 % over 4,350-5,000 rev/min, data/compressor.toml's by up to 10 % over 7,700-9,400
rev/min, where its whirl stays locked at half the running speed while the mode's frequency rises more slowly); a
quarter keeps a margin over that."""

_MODE = r"mode \d+ (?:FW|BW|--)"
_MODE_CATEGORY = re.compile(rf"{_MODE}(?:\+{_MODE})?")


@dataclass(frozen=True)
class Regime:
    """Motion at one speed.

    Attributes
    ----------
    kind : str
        One of :data:`KINDS`.
    period : int or None
        n for period-n motion, 1 for period-1, None otherwise.
    sub_hz, sub_amplitude, sub_ratio : float or None
        Strongest non-synchronous line below fr, named or not, among those kept for the motion (see
        :attr:`features`): its frequency, amplitude and ``sub_hz / fr``; None when there is none.
    components : list of NamedPeak
        Every line found in the spectrum, strongest first (see
        :func:`rotorlib.peaks.named_components`).
    features : tuple of str
        Sorted names of the components that belong to the motion: all named ones, except that for
        period-n motion (n = 1 included) only lines at multiples of fr / n are kept, the others
        being residue below the Poincaré tolerance (a decaying transient, noise).
    fr_hz : float or None
        Rotating frequency (None in regimes made by hand).
    fn1_hz, fn2_hz : float or None
        Observed first/second-mode whirl/whip frequencies; with naming by modes, the lines of the
        modes of :attr:`mode_labels` (``fn1``, ``fn2`` in :attr:`features` stand for those).
    stats : dict
        ``poincare_spread`` (tuple, n = 1 .. n_max), ``broadband_fraction``, ``orbit_size``: the
        statistics the verdict rests on.
    mode_labels : tuple or None
        With naming by modes, the labels of the modes the ``fn1`` and ``fn2`` lines belong to (e.g.
        ``("mode 1 FW", None)``); None with the paper's references.
    growth_rate : float or None
        Growth rate (1/s, negative: decaying) of the strongest non-synchronous line over the record
        (:func:`rotorlib.growth.line_growth_rate`); None without such a line or where it cannot be
        measured.
    line_ratio : float or None
        That line's amplitude over the second half of the record relative to the first,
        ``exp(growth_rate T_half)``: below :data:`DECAY_FRACTION` it is a decaying transient.
    """

    kind: str
    period: int | None
    sub_hz: float | None
    sub_amplitude: float | None
    sub_ratio: float | None
    components: list[NamedPeak]
    features: tuple[str, ...]
    fr_hz: float | None = None
    fn1_hz: float | None = None
    fn2_hz: float | None = None
    stats: dict = field(default_factory=dict)
    mode_labels: tuple[str | None, str | None] | None = None
    growth_rate: float | None = None
    line_ratio: float | None = None

    @staticmethod
    def is_category(category: object) -> bool:
        """Whether ``category`` is one :attr:`category` can take (the paper's, ``"decaying"`` or mode labels).

        Examples
        --------
        >>> [Regime.is_category(c) for c in ("fn1", "decaying", "mode 1 FW", "mode 1 FW+mode 2 FW", "whirl")]
        [True, True, True, True, False]
        """
        return isinstance(category, str) and (category in CATEGORIES or category == "decaying"
                                              or _MODE_CATEGORY.fullmatch(category) is not None)

    @property
    def decaying(self) -> bool:
        """Whether the strongest non-synchronous line dies away over the record (:data:`DECAY_FRACTION`)."""
        return self.kind != "period-1" and self.line_ratio is not None and self.line_ratio < DECAY_FRACTION

    @property
    def category(self) -> str:
        """``"synchronous"``, ``"fn1"``, ``"fn2"``, ``"fn1+fn2"``, ``"other"``; by modes ``"mode 1 FW"``, ...,
        ``"decaying"`` (see module).

        Examples
        --------
        >>> r = Regime("quasi-periodic", None, 30.0, 1.0, 0.3, [], ("fn1", "fr"), mode_labels=("mode 1 FW", None),
        ...            growth_rate=0.5, line_ratio=1.6)
        >>> from dataclasses import replace
        >>> r.category, replace(r, growth_rate=-1.0, line_ratio=0.4).category
        ('mode 1 FW', 'decaying')
        """
        if self.kind == "period-1":
            return "synchronous"
        coef = [component_coefficients(f) for f in self.features]
        has1 = any(b != 0 for _, b, _ in coef)
        has2 = any(c != 0 for _, _, c in coef)
        if self.mode_labels is None:  # the paper's names, kept as they were (Table 5)
            return "fn1+fn2" if has1 and has2 else "fn1" if has1 else "fn2" if has2 else "other"
        if not (has1 or has2):
            return "other"
        if self.decaying:
            return "decaying"
        return "+".join(lab for lab, has in zip(self.mode_labels, (has1, has2), strict=True) if has and lab)


# ---------------------------------------------------------------------------------------- classify
def poincare_period(
    points: np.ndarray, n_max: int = 8, tol: float = 2e-3, scale: float | None = None
) -> tuple[int | None, np.ndarray]:
    """Smallest n <= n_max for which once-per-revolution points revisit n points; spreads per n.

    The points are split into n classes, ``points[c::n]``; the spread for n is the largest distance
    of a point from its class mean, over ``scale`` (default: the largest coordinate range of the
    points, but pass the orbit's size, e.g. the largest peak-to-peak value of the signals). Taking
    distances to the class mean over the whole record (not between successive points) also catches
    slow drift. Period n when spread <= tol.

    Parameters
    ----------
    points : array_like
        ``(R, d)`` (or ``(R,)``) Poincaré points.
    n_max : int
        Largest period looked for; needs ``R >= 3 n_max``.
    tol : float
        Relative tolerance (> 0).
    scale : float, optional
        Size the spreads are relative to.

    Returns
    -------
    (period, spreads) : int or None, ndarray of shape (n_max,)

    Examples
    --------
    >>> p = np.array([[1.0, 0.0], [-1.0, 0.0]] * 20)        # alternates between two points
    >>> n, spread = poincare_period(p, n_max=4)
    >>> n, spread.round(6).tolist()
    (2, [0.5, 0.0, 0.5, 0.0])
    """
    where = "poincare_period"
    n_max = checks.positive_int(n_max, where, "n_max", low=1)
    P = np.asarray(points, dtype=float)
    if P.ndim == 1:
        P = P[:, None]
    if P.ndim != 2 or not np.all(np.isfinite(P)):
        raise InputError(f"{where}: points of shape {P.shape}: allowed: finite (R, d) points")
    if P.shape[0] < 3 * n_max:
        raise InputError(
            f"{where}: {P.shape[0]} points for n_max = {n_max}: "
            f"allowed: at least 3 n_max = {3 * n_max} "
            "(three revisits of each of n points)"
        )
    if not tol > 0:
        raise InputError(f"{where}: tol = {tol}: allowed: tol > 0")
    S = float(np.ptp(P, axis=0).max()) if scale is None else float(scale)
    if not S >= 0 or not np.isfinite(S):
        raise InputError(f"{where}: scale = {scale}: allowed: a finite size >= 0")
    spreads = np.zeros(n_max)
    if S > 0:
        for n in range(1, n_max + 1):
            worst = 0.0
            for c in range(n):
                cls = P[c::n]
                worst = max(
                    worst, float(np.sqrt(((cls - cls.mean(axis=0)) ** 2).sum(axis=1)).max())
                )
            spreads[n - 1] = worst / S
    hit = np.flatnonzero(spreads <= tol)
    return (int(hit[0]) + 1 if hit.size else None), spreads


def classify(
    x: np.ndarray,
    y: np.ndarray | None,
    samples_per_rev: int,
    fr: float,
    fn1_hz: float | None = None,
    fn2_hz: float | None = None,
    *,
    offset: int = 0,
    n_max: int = 8,
    poincare_tol: float = 2e-3,
    broadband_max: float = 1e-3,
    window: str = "hann",
    rel_threshold: float = 0.01,
    noise_factor: float = 10.0,
    tol_bins: float = 1.0,
    max_order: int = 4,
    modes: Sequence[ModeLine] | None = None,
) -> Regime:
    """Classify the motion at one speed as period-1, period-n, quasi-periodic or chaotic.

    1. **Poincaré points** (one per revolution at ``offset``) of the orbit ``(x, y)``: period n, the
       smallest ``n <= n_max`` whose spread (:func:`poincare_period`) relative to the orbit size
       (largest peak-to-peak of x, y) is at most ``poincare_tol``. The default 2e-3 tolerates a
       transient residue or noise of up to ~0.2 % of the orbit, and is below half the spectrum's
       ``rel_threshold``: a non-harmonic line large enough to be named (>= 1 % of the largest
       amplitude, so >= 0.5 % of the orbit's peak-to-peak size) spreads the points by about its
       amplitude, so it cannot hide in a period-1 verdict (unless it lies within ~fr / R of a
       multiple of fr / n, i.e. within a bin of a subharmonic).
    2. Otherwise the **spectrum** decides: quasi-periodic when it is discrete, chaotic when
       broadband. The statistic is :func:`rotorlib.peaks.broadband_fraction`, the part of the
       energy (x and y together) lying outside the bins of sharp lines. Sums of sinusoids leave only
       window leakage (below 2e-5 for Hann, at any frequencies, with any number of combination
       tones); a transient residue decaying from 1 % of the orbit leaves ~1e-9. The chaotic test
       orbits measured 1.4e-2 (logistic-map chaos of amplitude 0.3 beside a unit synchronous
       orbit), 3.5e-2 (amplitude 0.5) and 0.75 to 1 (Lorenz). The threshold
       ``broadband_max = 1e-3`` sits between, a decade from each side. The shape of the Poincaré
       points is not used for this split: a 1-D chaotic map puts them on a curve too, and a hundred
       points do not give a dimension.

    Components are found and named by :func:`rotorlib.peaks.named_components` on the larger of the
    x and y amplitude spectra at each bin, with the paper's references ``fn1_hz``, ``fn2_hz``.

    **Naming by modes** and **growth**: the module docstring.

    Parameters
    ----------
    x, y : array_like
        Displacements, 1-D, equal lengths, ``samples_per_rev`` samples per revolution, sample 0 at
        shaft angle 0, at least ``3 n_max`` revolutions. ``y`` may be None (one channel).
    samples_per_rev : int
        N >= 4; the sampling frequency is ``N fr``.
    fr : float
        Rotating frequency (Hz).
    fn1_hz, fn2_hz : float, optional
        Reference natural frequencies (Hz) for :func:`rotorlib.peaks.observed_modes` (the paper's).
    modes : sequence of ModeLine, optional
        The rotor's modes at this speed, instead of ``fn1_hz`` and ``fn2_hz``.
    offset : int
        Sample of the revolution where the Poincaré section is taken.
    n_max, poincare_tol, broadband_max
        See above.
    window, rel_threshold, noise_factor, tol_bins, max_order
        Passed to the spectrum and the peak naming.

    Returns
    -------
    Regime

    Examples
    --------
    >>> N, R, fr = 128, 100, 50.0
    >>> th = 2 * np.pi * np.arange(N * R) / N                     # shaft angle
    >>> r = classify(np.cos(th) + 0.3 * np.cos(0.5 * th), np.sin(th), N, fr)
    >>> r.kind, r.period, r.features, r.sub_hz
    ('period-n', 2, ('fn1', 'fr'), 25.0)
    >>> classify(np.cos(th) + 0.3 * np.cos(0.4377 * th), np.sin(th), N, fr).kind
    'quasi-periodic'

    Named by the modes at speed, a forward whirl at 0.44 fr (22 Hz) belongs to the forward mode:

    >>> z = np.exp(1j * th) + 0.3 * np.exp(0.44j * th)
    >>> modes = [ModeLine("mode 1 BW", 21.0, "BW"), ModeLine("mode 1 FW", 24.0, "FW")]
    >>> r = classify(z.real, z.imag, N, fr, modes=modes)
    >>> r.category, r.mode_labels, round(r.growth_rate, 6)
    ('mode 1 FW', ('mode 1 FW', None), 0.0)
    """
    where = "classify"
    sig, N, fr, n_max = _record(x, y, samples_per_rev, fr, n_max, where)
    if not broadband_max > 0:
        raise InputError(f"{where}: broadband_max = {broadband_max}: allowed: > 0")
    modes = _mode_lines(modes, fn1_hz, fn2_hz, where)
    period, spreads, size = _poincare(sig, N, offset, n_max, poincare_tol)
    # 2. spectrum: lines from the larger of the channel spectra, energy statistic from both
    spec = amplitude_spectrum(sig, N * fr, window)
    bb = broadband_fraction(spec, noise_factor)
    top = replace(spec, amplitude=spec.amplitude.max(axis=0))
    naming = {"rel_threshold": rel_threshold, "noise_factor": noise_factor, "tol_bins": tol_bins,
              "max_order": max_order}
    if modes is None:
        comp, labels = named_components(top, fr, fn1_hz, fn2_hz, **naming), None
    else:
        comp, labels = _mode_components(top, sig, N, fr, modes, **naming)
    if period is not None:
        kind = "period-1" if period == 1 else "period-n"
    else:
        kind = "quasi-periodic" if bb <= broadband_max else "chaotic"
    features, best = _motion_lines(comp, period, fr)
    rate, ratio = _line_growth(sig, N, fr, comp)
    return Regime(
        kind=kind, period=period, sub_hz=None if best is None else best.freq_hz,
        sub_amplitude=None if best is None else best.amplitude, sub_ratio=None if best is None else best.freq_hz / fr,
        components=comp.peaks, features=features, fr_hz=fr, fn1_hz=comp.fn1_hz, fn2_hz=comp.fn2_hz,
        stats={"poincare_spread": tuple(float(s) for s in spreads), "broadband_fraction": bb, "orbit_size": size},
        mode_labels=labels, growth_rate=rate, line_ratio=ratio)


def _record(x: np.ndarray, y: np.ndarray | None, samples_per_rev: int, fr: float, n_max: int,
            where: str) -> tuple[np.ndarray, int, float, int]:
    """The checked record of :func:`classify`: ``(sig, N, fr, n_max)``, ``sig`` the channels as rows."""
    N = checks.positive_int(samples_per_rev, where, "samples_per_rev", low=4)
    n_max = checks.positive_int(n_max, where, "n_max", low=1)
    fr = checks.finite(fr, where, "fr", low=0, low_open=True, allowed="a rotating frequency > 0 Hz")
    arrays = []
    for name, v in [("x", x)] + ([] if y is None else [("y", y)]):
        try:
            a = None if np.iscomplexobj(v) else np.asarray(v, dtype=float)
        except (TypeError, ValueError):
            a = None
        if a is None or a.ndim != 1:
            raise InputError(f"{where}: {name} must be a real 1-D array: allowed: samples of one speed")
        if not np.all(np.isfinite(a)):
            i = int(np.argmax(~np.isfinite(a)))
            raise InputError(f"{where}: {name}[{i}] = {a[i]}: allowed: finite samples only")
        arrays.append(a)
    if len(arrays) == 2 and arrays[0].shape != arrays[1].shape:
        raise InputError(f"{where}: x has {arrays[0].size} samples but y has {arrays[1].size}: "
                         "allowed: equal lengths")
    sig = np.stack(arrays)
    revs = sig.shape[1] // N
    if revs < 3 * n_max:
        raise InputError(f"{where}: {sig.shape[1]} samples = {revs} revolutions of {N} samples: "
                         f"allowed: at least 3 n_max = {3 * n_max} revolutions (three Poincaré revisits)")
    return sig, N, fr, n_max


def _mode_lines(modes: Sequence[ModeLine] | None, fn1_hz: float | None, fn2_hz: float | None,
                where: str) -> list[ModeLine] | None:
    """The modes of :func:`classify` as a list (None: the paper's references), refused beside ``fn1_hz``/``fn2_hz``."""
    if modes is None:
        return None
    if fn1_hz is not None or fn2_hz is not None:
        raise InputError(f"{where}: both modes and fn1_hz/fn2_hz given: allowed: one kind of reference")
    modes = list(modes)
    if not all(isinstance(m, ModeLine) and np.isfinite(m.freq_hz) and m.freq_hz > 0 for m in modes):
        raise InputError(f"{where}: modes = {modes!r:.80}: allowed: ModeLine entries with frequencies > 0 Hz "
                         "(rotorlib.modal.ModeReferences.at)")
    return modes


def _poincare(sig: np.ndarray, N: int, offset: int, n_max: int,
              tol: float) -> tuple[int | None, np.ndarray, float]:
    """Stage 1 of :func:`classify`: the period of the orbit's Poincaré points, their spreads and the orbit size."""
    points = np.stack([poincare_section(s, N, offset) for s in sig], axis=-1)
    size = float(np.ptp(sig, axis=1).max())
    period, spreads = poincare_period(points, n_max, tol, scale=size)
    return period, spreads, size


def _motion_lines(comp: Components, period: int | None, fr: float) -> tuple[tuple[str, ...], NamedPeak | None]:
    """The names of the lines that belong to the motion (for period-n motion, those at multiples of fr / n) and the
    strongest non-synchronous one below fr among them (None: none)."""
    kept = list(comp.peaks)
    if period is not None:
        base = fr / period
        kept = [p for p in kept if abs(p.freq_hz - round(p.freq_hz / base) * base) <= comp.tol_hz]
    features = tuple(sorted({p.name for p in kept if p.name is not None}))
    sub = [p for p in _non_synchronous(kept, fr, comp.tol_hz) if p.freq_hz < fr - comp.tol_hz]
    return features, max(sub, key=lambda p: p.amplitude) if sub else None


def _line_growth(sig: np.ndarray, N: int, fr: float, comp: Components) -> tuple[float | None, float | None]:
    """Growth rate and half-to-half amplitude ratio of the strongest non-synchronous line (None: none, or NaN)."""
    # imported here: rotorlib.growth reads Sweeps, whose module imports this one
    from .growth import line_growth_rate

    lines = _non_synchronous(comp.peaks, fr, comp.tol_hz)
    if not lines:
        return None, None
    f = max(lines, key=lambda p: p.amplitude).freq_hz
    rate, span = line_growth_rate(sig[0], sig[1] if len(sig) > 1 else None, N, fr, f)
    return (None, None) if not np.isfinite(rate) else (rate, float(np.exp(rate * span)))


def _whirl_sense(sig: np.ndarray, N: int, fr: float, f: float) -> str | None:
    """``"FW"`` if ``x + i y`` turns forward (``exp(+i 2 pi f t)``) at ``f`` more than backward, else ``"BW"``."""
    if len(sig) < 2:
        return None
    n = sig.shape[1]
    t = np.arange(n) / (N * fr)
    w = 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(n) / n)
    z = (sig[0] - sig[0].mean()) + 1j * (sig[1] - sig[1].mean())
    fw, bw = (abs(np.sum(w * z * np.exp(-s * 2j * np.pi * f * t))) for s in (1, -1))
    return "FW" if fw >= bw else "BW"


def _mode_components(top: Spectrum, sig: np.ndarray, N: int, fr: float, modes: list[ModeLine],
                     rel_threshold: float, noise_factor: float, tol_bins: float,
                     max_order: int) -> tuple[Components, tuple[str | None, str | None] | None]:
    """Lines of one spectrum named by the rotor's modes at this speed (rule: module docstring)."""
    peaks = find_peaks(top, rel_threshold, noise_factor)
    res = top.resolution_hz
    tol = tol_bins * res

    def mode_of(p) -> ModeLine | None:
        sense = _whirl_sense(sig, N, fr, p.freq_hz)
        same = [m for m in modes if sense is None or m.whirl in (sense, "--")] or modes
        # a self-excited line grows out of a mode that is unstable at this speed, and its limit cycle's frequency
        # drifts from that mode's with the amplitude (the Jeffcott rotor's whirl: 36.9 Hz at the threshold, 38.3 Hz
        # 280 rev/min above it, nearer its heavily damped second forward mode at 39.4 Hz): an unstable mode within
        # UNSTABLE_BAND names the line before a nearer stable one
        near_unstable = [m for m in same if m.real > 0 and abs(np.log(p.freq_hz / m.freq_hz)) <= np.log(UNSTABLE_BAND)]
        pool = near_unstable or same
        return min(pool, key=lambda m: abs(np.log(p.freq_hz / m.freq_hz))) if pool else None

    lines = sorted(_non_synchronous(peaks, fr, tol), key=lambda p: -p.amplitude)
    bases: list[tuple[ModeLine, float]] = []
    if lines and modes:
        first = lines[0]
        m1 = mode_of(first)
        bases.append((m1, first.freq_hz))
        for p in lines[1:]:
            m2 = mode_of(p)
            if m2 is not None and m2.label != m1.label and not _explained(p.freq_hz, first.freq_hz, fr, tol, 5):
                bases.append((m2, p.freq_hz))
                break
    bases.sort(key=lambda b: b[0].freq_hz)
    f1 = bases[0][1] if bases else None
    f2 = bases[1][1] if len(bases) > 1 else None
    named = name_peaks(peaks, fr, f1, f2, resolution_hz=res, tol_bins=tol_bins, max_order=max_order)
    labels = (bases[0][0].label if bases else None, bases[1][0].label if len(bases) > 1 else None)
    return Components(named, float(fr), f1, f2, tol), labels


# -------------------------------------------------------------------------------------- whirl/whip
def whirl_or_whip(
    speeds_rpm: Sequence[float] | np.ndarray,
    sub_hz: Sequence[float | None] | np.ndarray,
    fn1_hz: float,
    *,
    lock_tol: float = 0.15,
    whirl_band: tuple[float, float] = (0.38, 0.55),
    elasticity_max: float = 0.5,
    halfwidth: int = 2,
) -> list[str | None]:
    """Label each unstable speed of a sweep ``"whirl"`` or ``"whip"`` (None: stable or neither).

    Whirl: the subsynchronous frequency tracks the speed, ``sub ~ (0.42..0.5) fr``. Whip: it locks
    near the first natural frequency, ``sub ~ fn1_hz`` while fr grows. Speeds with ``sub_hz`` None
    or NaN are stable; the others form runs of consecutive speeds.

    **Run rule** (a speed with at least one unstable neighbour in its run): the local elasticity
    ``e = d ln(sub) / d ln(fr)`` is 1 for a frequency proportional to speed and 0 for a locked one.
    It is measured on each side of the speed, as the least-squares slope ``d sub / d fr`` over the
    speed and up to ``halfwidth`` run neighbours before it (after it), divided by ``sub / fr``:
    one-sided fits keep the jump at a whirl-to-whip transition out of the fit on the side where it
    is not. ``"whip"`` if ``e <= elasticity_max`` on either side and ``|sub - fn1_hz| <= lock_tol
    fn1_hz``; ``"whirl"`` if ``e > elasticity_max`` on every side measured and ``whirl_band[0] <=
    sub / fr <= whirl_band[1]``; otherwise the per-speed rule decides.

    **Per-speed rule** (isolated speed, or undecided): ``"whip"`` if ``|sub - fn1_hz| <= lock_tol
    fn1_hz`` (a whirl that reaches fn1 becomes whip, so closeness to fn1 wins), else ``"whirl"`` if
    ``sub / fr`` lies in ``whirl_band``, else None.

    Parameters
    ----------
    speeds_rpm : array_like
        Strictly increasing speeds (rev/min).
    sub_hz : array_like
        Subsynchronous frequency at each speed (:attr:`Regime.sub_hz`), None or NaN where stable.
    fn1_hz : float
        First natural frequency (Hz).
    lock_tol, whirl_band, elasticity_max, halfwidth
        As above.

    Returns
    -------
    list of str or None

    Examples
    --------
    >>> rpm = np.arange(2700.0, 3400.0, 100.0)
    >>> sub = [0.46 * s / 60 for s in rpm[:4]] + [None, 28.1, 28.2]
    >>> whirl_or_whip(rpm, sub, fn1_hz=28.6)
    ['whirl', 'whirl', 'whirl', 'whirl', None, 'whip', 'whip']
    """
    where = "whirl_or_whip"
    s = checks.speeds(speeds_rpm, where, increasing=True)
    raw = list(sub_hz)
    if len(raw) != s.size:
        raise InputError(
            f"{where}: {len(raw)} sub_hz values for {s.size} speeds: allowed: one per speed"
        )
    try:
        sub = np.array([np.nan if v is None else float(v) for v in raw])
    except (TypeError, ValueError):
        raise InputError(f"{where}: sub_hz holds a non-number: allowed: Hz, or None/NaN") from None
    if np.any(np.isinf(sub)) or np.any(sub[np.isfinite(sub)] <= 0):
        i = int(np.argmax(np.isinf(sub) | (np.nan_to_num(sub, nan=1.0) <= 0)))
        raise InputError(
            f"{where}: sub_hz[{i}] = {raw[i]}: allowed: a frequency > 0 Hz, or None/NaN"
        )
    fn1_hz = checks.finite(fn1_hz, where, "fn1_hz", low=0, low_open=True, allowed="a frequency > 0 Hz")
    halfwidth = checks.positive_int(halfwidth, where, "halfwidth", low=1)
    fr = s / 60.0
    unstable = np.isfinite(sub)
    labels: list[str | None] = [None] * s.size

    def per_speed(i: int) -> str | None:
        if abs(sub[i] - fn1_hz) <= lock_tol * fn1_hz:
            return "whip"
        return "whirl" if whirl_band[0] <= sub[i] / fr[i] <= whirl_band[1] else None

    for i, j in mask_runs(unstable):
        for k in range(i, j + 1):
            sides = [(max(i, k - halfwidth), k), (k, min(j, k + halfwidth))]
            elasticity = [
                np.polyfit(fr[lo : hi + 1], sub[lo : hi + 1], 1)[0] / (sub[k] / fr[k])
                for lo, hi in sides
                if hi > lo
            ]
            near = abs(sub[k] - fn1_hz) <= lock_tol * fn1_hz
            label = None
            if elasticity and near and min(elasticity) <= elasticity_max:
                label = "whip"
            elif (
                elasticity
                and min(elasticity) > elasticity_max
                and (whirl_band[0] <= sub[k] / fr[k] <= whirl_band[1])
            ):
                label = "whirl"
            labels[k] = label if label is not None else per_speed(k)
    return labels
