"""One speed's record with its analysis computed once, and a sweep's spectrum cascade with its failed speeds.

The figures (:mod:`rotorlib.plots`) only draw: what they show of one speed (spectrum, named lines, Poincaré
points, regime) and of a sweep (the cascade over a speed range, failed speeds kept) is computed here, by the
library's analyses (:mod:`rotorlib.signal`, :mod:`rotorlib.regimes`), once per record and kept.

Contents
--------
:class:`SpeedRecord`
    The time history of one speed (from :meth:`rotorlib.sweeps.Sweep.record` or
    :meth:`rotorlib.newmark.TimeResult.record`) with cached :meth:`~SpeedRecord.spectrum`,
    :meth:`~SpeedRecord.components`, :meth:`~SpeedRecord.poincare` and :meth:`~SpeedRecord.regime`.
:class:`CascadeRows`
    Spectra over a range of speeds on one grid, a failed speed a NaN row marked as such (from
    :meth:`rotorlib.sweeps.Sweep.cascade_rows`, or :meth:`CascadeRows.of_cascade` of a computed cascade).
:func:`default_dof`, :func:`reference_pair`, :func:`thin`
    The rules they share: the journal's y by default, (fn1, fn2) with None for an unknown one, evenly spread rows
    (the speeds of a ``speed_range``: :func:`rotorlib.checks.speed_mask`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, NamedTuple

import numpy as np

from . import checks
from .errors import InputError
from .peaks import Components, named_components
from .regimes import Regime, classify
from .signal import Cascade, Spectrum, amplitude_spectrum, cascade, poincare_points

__all__ = ["CascadeRows", "SpeedRecord", "default_dof", "reference_pair", "thin"]


def default_dof(dofs: Sequence[str], journal_node: int | None) -> str:
    """The journal's y (the paper's DOF throughout), else the first recorded y, else the first DOF.

    Examples
    --------
    >>> default_dof(("x5", "y5", "x4", "y4"), 5), default_dof(("x4", "y4"), None), default_dof(("x1",), None)
    ('y5', 'y4', 'x1')
    """
    if journal_node is not None and f"y{journal_node}" in dofs:
        return f"y{journal_node}"
    return next((d for d in dofs if d.startswith("y")), dofs[0])


def reference_pair(fn_ref_hz: Sequence[float | None] | None, where: str) -> tuple[float | None, float | None]:
    """``(fn1, fn2)`` in Hz with None for an unknown one (None or NaN given), each > 0.

    Examples
    --------
    >>> reference_pair((28.6, float("nan")), "here"), reference_pair(None, "here")
    ((28.6, None), (None, None))
    >>> reference_pair((28.6, -1), "here")
    Traceback (most recent call last):
    ...
    rotorlib.errors.InputError: here: fn_ref_hz = (28.6, -1): allowed: frequencies > 0 Hz or None
    """
    if fn_ref_hz is None:
        return None, None
    try:
        f1, f2 = fn_ref_hz
        out = tuple(None if v is None or not np.isfinite(v) else float(v) for v in (f1, f2))
    except (TypeError, ValueError):
        raise InputError(f"{where}: fn_ref_hz = {fn_ref_hz!r}: allowed: (fn1, fn2) in Hz, either may be None") from None
    if any(f is not None and f <= 0 for f in out):
        raise InputError(f"{where}: fn_ref_hz = {fn_ref_hz!r}: allowed: frequencies > 0 Hz or None")
    return out  # type: ignore[return-value]


def thin(n: int, max_rows: int | None) -> np.ndarray:
    """Indices of at most ``max_rows`` of ``n`` rows, evenly in index, the first and last kept.

    Examples
    --------
    >>> thin(5, 3).tolist(), thin(3, None).tolist()
    ([0, 2, 4], [0, 1, 2])
    """
    if max_rows is None or n <= max_rows:
        return np.arange(n)
    return np.unique(np.round(np.linspace(0, n - 1, max_rows)).astype(int))


@dataclass(frozen=True, eq=False)
class SpeedRecord:
    """The record of one speed and its analyses, each computed on first use and kept.

    Attributes
    ----------
    speed_rpm : float
    t : ndarray
        ``(n,)`` time (s); sample 0 at shaft angle 0, whole revolutions.
    q : ndarray
        ``(n, n_dofs)`` displacements (m).
    dofs : tuple of str
    steps_per_rev : int
    clearance : float or None
        Radial clearance (m) of the journal bearing (a sweep of a rotor with one oil film), else None.
    journal_node : int or None
        Description node of that film.
    fn_ref_hz : tuple
        ``(fn1, fn2)`` references in Hz for naming lines (None for an unknown one).

    Examples
    --------
    >>> from rotorlib.examples import example_sweep
    >>> rec = example_sweep().record(5000)
    >>> rec.speed_rpm, rec.default_dof, rec.revolutions, rec.fn_ref_hz
    (5000.0, 'y5', 24, (28.6, 105.0))
    >>> rec.spectrum() is rec.spectrum("y5")      # computed once
    True
    >>> [p.name for p in rec.components().peaks if p.name][:3], rec.regime().category
    (['fn1', 'fr', '2fr'], 'fn1')
    """

    speed_rpm: float
    t: np.ndarray
    q: np.ndarray
    dofs: tuple[str, ...]
    steps_per_rev: int
    clearance: float | None = None
    journal_node: int | None = None
    fn_ref_hz: tuple[float | None, float | None] = (None, None)
    _memo: dict = field(default_factory=dict, init=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "fn_ref_hz", reference_pair(self.fn_ref_hz, "SpeedRecord"))

    @property
    def fr_hz(self) -> float:
        """Rotation frequency (Hz)."""
        return self.speed_rpm / 60

    @property
    def revolutions(self) -> int:
        """Whole revolutions recorded."""
        return len(self.t) // self.steps_per_rev

    @property
    def default_dof(self) -> str:
        """The DOF an analysis takes when none is named (:func:`default_dof`)."""
        return default_dof(self.dofs, self.journal_node)

    def dof(self, dof: str | None, where: str = "SpeedRecord") -> str:
        """``dof`` if it was recorded (the default for None)."""
        if dof is None:
            return self.default_dof
        if dof not in self.dofs:
            raise InputError(f"{where}: DOF {dof!r} was not recorded: allowed: {', '.join(self.dofs)}")
        return dof

    def signal(self, dof: str | None = None, where: str = "SpeedRecord.signal") -> np.ndarray:
        """History (m) of one recorded DOF."""
        return self.q[:, self.dofs.index(self.dof(dof, where))]

    def xy(self, node: int | None = None, where: str = "SpeedRecord.xy") -> tuple[str, str, int]:
        """``("x<n>", "y<n>", n)`` of a node with both recorded; default the journal, else the first such node."""
        dofs = self.dofs
        if node is None:
            node = self.journal_node
            if node is None or f"x{node}" not in dofs:
                node = next((int(d[1:]) for d in dofs if d.startswith("x") and f"y{d[1:]}" in dofs), None)
            if node is None:
                raise InputError(f"{where}: no node has both x and y recorded: allowed: a record with x<n> and y<n>")
        nodes = sorted({int(d[1:]) for d in dofs if d[0] == "x" and f"y{d[1:]}" in dofs})
        if isinstance(node, bool) or not isinstance(node, int | np.integer) or f"x{node}" not in dofs \
                or f"y{node}" not in dofs:
            raise InputError(f"{where}: node {node!r} has no recorded x and y: allowed: {nodes}")
        return f"x{node}", f"y{node}", int(node)

    def last_revolutions(self, revolutions: int | None = None, where: str = "SpeedRecord") -> slice:
        """Samples of the last ``revolutions`` whole revolutions (all of them for None)."""
        R = self.revolutions
        if revolutions is None:
            n = R
        elif isinstance(revolutions, bool) or not isinstance(revolutions, int | np.integer) \
                or not 1 <= revolutions <= R:
            raise InputError(f"{where}: revolutions = {revolutions!r}: allowed: a whole number 1 to {R} (recorded)")
        else:
            n = int(revolutions)
        return slice((R - n) * self.steps_per_rev, R * self.steps_per_rev)

    def _kept(self, key: tuple, compute):
        if key not in self._memo:
            self._memo[key] = compute()
        return self._memo[key]

    def spectrum(self, dof: str | None = None) -> Spectrum:
        """Amplitude spectrum (0-peak, m) of the whole record of ``dof`` (:func:`rotorlib.signal.amplitude_spectrum`,
        Hann window); default the journal's y."""
        d = self.dof(dof, "SpeedRecord.spectrum")
        return self._kept(("spectrum", d),
                          lambda: amplitude_spectrum(self.signal(d), self.steps_per_rev * self.speed_rpm / 60))

    def components(self, dof: str | None = None, fn_ref_hz: Sequence[float | None] | None = None) -> Components:
        """Named lines of :meth:`spectrum` (:func:`rotorlib.peaks.named_components`), with ``fn_ref_hz``
        (default the record's) as the references."""
        d = self.dof(dof, "SpeedRecord.components")
        fn = self.fn_ref_hz if fn_ref_hz is None else reference_pair(fn_ref_hz, "SpeedRecord.components")
        return self._kept(("components", d, fn), lambda: named_components(self.spectrum(d), self.fr_hz, *fn))

    def poincare(self, node: int | None = None, revolutions: int | None = None) -> np.ndarray:
        """Poincaré points ``(R, 2)`` (m) of the orbit of ``node`` over the last ``revolutions``
        (:func:`rotorlib.signal.poincare_points`, shaft angle 0)."""
        xd, yd, n = self.xy(node, "SpeedRecord.poincare")
        w = self.last_revolutions(revolutions, "SpeedRecord.poincare")
        return self._kept(("poincare", n, w.start),
                          lambda: poincare_points(self.signal(xd)[w], self.signal(yd)[w], self.steps_per_rev))

    def regime(self, node: int | None = None, **kwargs: Any) -> Regime:
        """Motion regime of the orbit of ``node`` (:func:`rotorlib.regimes.classify` with the record's fn1 and fn2;
        keyword arguments go to it). For the speeds of a sweep, :meth:`rotorlib.sweeps.Sweep.regimes` is the one
        that follows the sweep's reference rule and is kept on disk."""
        xd, yd, n = self.xy(node, "SpeedRecord.regime")
        key = ("regime", n, repr(sorted(kwargs.items())))
        return self._kept(key, lambda: classify(self.signal(xd), self.signal(yd), self.steps_per_rev, self.fr_hz,
                                                *self.fn_ref_hz, **kwargs))


class CascadeRows(NamedTuple):
    """Spectra of one DOF over a range of speeds on one frequency grid; a failed speed is a row of NaN.

    Attributes
    ----------
    speeds_rpm : ndarray
        ``(n_rows,)`` every speed kept, failed ones included.
    freq_hz : ndarray
        ``(n_freq,)`` grid.
    amplitude : ndarray
        ``(n_rows, n_freq)`` 0-peak amplitude (m), NaN rows at failed speeds.
    ok : ndarray of bool
        Which rows have a spectrum.
    fn_ref_hz : tuple
        ``(fn1, fn2)`` in Hz, None for an unknown one.
    dof : str or None
        The DOF (None: unknown, a cascade given without it).
    n_speeds : int
        Speeds in the range before thinning to ``max_lines``.
    """

    speeds_rpm: np.ndarray
    freq_hz: np.ndarray
    amplitude: np.ndarray
    ok: np.ndarray
    fn_ref_hz: tuple[float | None, float | None]
    dof: str | None
    n_speeds: int

    @classmethod
    def of_cascade(cls, source: Cascade, *, speed_range: Sequence[float] | None = None,
                   f_max_hz: float | None = None, max_lines: int | None = None,
                   fn_ref_hz: Sequence[float | None] | None = None, dof: str | None = None,
                   where: str = "CascadeRows.of_cascade") -> CascadeRows:
        """The rows of a computed :class:`~rotorlib.signal.Cascade` in ``speed_range``, cut at ``f_max_hz``
        (default 1.25 times the larger of the highest fr and fn2), at most ``max_lines`` of them.

        Examples
        --------
        >>> c = Cascade(np.array([1000.0, 2000.0, 3000.0]), np.arange(101.0), np.ones((3, 101)))
        >>> rows = CascadeRows.of_cascade(c, speed_range=(1500, 3000), fn_ref_hz=(28.6, None))
        >>> rows.speeds_rpm.tolist(), float(rows.freq_hz[-1]), rows.ok.tolist()
        ([2000.0, 3000.0], 62.0, [True, True])
        """
        fn = reference_pair(fn_ref_hz, where)
        speeds = np.asarray(source.speeds_rpm, dtype=float)
        mask = checks.speed_mask(speeds, speed_range, where)
        freq = np.asarray(source.freq_hz, dtype=float)
        f_max = _default_f_max(speeds[mask].max() / 60, fn) if f_max_hz is None else float(f_max_hz)
        if not f_max > 0:
            raise InputError(f"{where}: f_max_hz = {f_max_hz!r}: allowed: a frequency > 0 Hz")
        keep = freq <= f_max * (1 + 1e-12)
        rows = np.flatnonzero(mask)
        pick = thin(len(rows), max_lines)
        amp = np.asarray(source.amplitude, dtype=float)[rows[pick]][:, keep]
        return cls(speeds[rows[pick]], freq[keep], amp, np.ones(len(pick), dtype=bool), fn, dof, int(mask.sum()))


def _default_f_max(fr_max: float, fn_ref_hz: tuple[float | None, float | None]) -> float:
    """1.25 times the larger of the highest rotation frequency and the references: every line of interest shown."""
    return 1.25 * max([fr_max, *(f for f in fn_ref_hz if f is not None)])


def sweep_cascade_rows(speeds_rpm: np.ndarray, ok: np.ndarray, signals: np.ndarray, steps_per_rev: int,
                       dof: str, fn_ref_hz: tuple[float | None, float | None], *,
                       speed_range: Sequence[float] | None, f_max_hz: float | None, df_hz: float | None,
                       max_lines: int | None, where: str) -> CascadeRows:
    """The rows of :meth:`rotorlib.sweeps.Sweep.cascade_rows` from a sweep's arrays (``signals``: ``(n_speeds,
    n_samples)`` of ``dof``); see there."""
    if max_lines is not None:
        max_lines = checks.positive_int(max_lines, where, "max_lines", low=2)
    sel = np.flatnonzero(checks.speed_mask(speeds_rpm, speed_range, where))
    good = ok[sel]
    if not good.any():
        raise InputError(f"{where}: every speed in the range failed ({len(sel)} speeds, see sweep.errors): "
                         "allowed: a range with at least one speed that ran to the end")
    n_speeds = len(sel)
    if max_lines is not None and good.sum() > max_lines:  # keep the failed ones: they are marked, not drawn
        keep = np.flatnonzero(good)[thin(int(good.sum()), max_lines)]
        sel = np.sort(np.concatenate([sel[keep], sel[~good]]))
        good = ok[sel]
    rows = sel[good]
    speeds_ok = speeds_rpm[rows]
    nyquist = steps_per_rev * speeds_ok.min() / 60 / 2
    f_max = min(_default_f_max(speeds_ok.max() / 60, fn_ref_hz), nyquist) if f_max_hz is None else f_max_hz
    c = cascade(signals[rows], speeds_ok, steps_per_rev, f_max_hz=f_max, df_hz=df_hz)
    amp = np.full((len(sel), len(c.freq_hz)), np.nan)
    amp[good] = c.amplitude
    return CascadeRows(speeds_rpm[sel], c.freq_hz, amp, good, fn_ref_hz, dof, n_speeds)
