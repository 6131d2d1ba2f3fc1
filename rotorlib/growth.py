"""Transient or sustained: how the motion that is not period-1 grows or decays during a sweep's record.

Two measures, for two situations (each function's docstring states its rule):

* **Growth rates**, for small departures from a periodic state. :func:`growth_rates` fits the exponential rate
  (1/s) of the departure from period-1 motion, :func:`mode_growth_rates` the rate of the first- or second-mode
  line alone. Near the static equilibrium (no unbalance) or the synchronous orbit (with unbalance) the departure
  evolves linearly, so the rate is an eigenvalue's real part (a Floquet exponent with unbalance): checked against
  the linearised rotor in the tests. Its sign locates a threshold of instability to a fraction of the grid step,
  whatever the initial perturbation and the run length (Case 2, notebook 03): :func:`crossings` interpolates
  where it changes sign, and :func:`growing_categories` reads a small-perturbation sweep's regimes through it.
* **The decay ratio**, for finite motion. :func:`decay_ratio` compares the spread of the once-per-revolution
  points at the end of the record with that at its start: about 1 for sustained motion of any kind (a saturated
  whirl, quasi-periodic or chaotic whip), towards 0 for a transient dying away onto synchronous motion. It tells
  whether a whirl or whip line that a speed shows is still there to stay (notebook 04, passed to
  :func:`rotorlib.landmarks.landmarks` as ``transient``).

Why both: an exponential fit is the right model only while the departure is small. Once a whirl has saturated,
or a whip is chaotic, ``ln r_n`` fluctuates without a trend and the slope fitted over the record's tail says
little: on the rig's first loading condition at 4,680 rev/min (chaotic whip, 200 + 100 revolutions) the fitted
rate, extrapolated over the record, is a decay of almost two decades, while the once-per-revolution points keep
a third of their spread (decay ratio 0.31) and the whip persists. Conversely the decay ratio only compares two
windows of the record and gives no rate: it cannot locate a threshold between grid speeds. A rate tells growth
from decay near a fixed point or an orbit; the ratio tells a sustained motion from a dying one.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from . import checks
from .cache import memoize
from .errors import InputError
from .regimes import Regime
from .signal import amplitude_spectrum
from .sweeps import Sweep

__all__ = ["DECAYING", "crossings", "decay_ratio", "growing_categories", "growth_rates", "line_growth_rate",
           "mode_growth_rates"]

DECAYING = 0.1
"""Decay ratio below which non-synchronous motion counts as a dying transient (a decade over the record). On the
rig's sweeps (200 discarded + 100 recorded revolutions) sustained whirl and whip keep ratios of 0.29 or more
(chaotic whip fluctuates about 1), while transients dying near a threshold measure 0.03-0.05. (Over the sweeps of
notebooks 03-10 at QUICK resolution and of notebook 07's sensitivity study, the lowest ratio at a speed involving
fn1 is 0.22 on the rig, with the clearance at 0.8 times its value, 4,600 rev/min, and 0.16 for Case 2: none is
flagged.)"""

_NOISE = 1e-6  # relative spread of Poincaré points that is rounding noise, not motion (decay_ratio)


def _category(c, where: str, i: int) -> str | None:
    if c is None or isinstance(c, str):
        return c
    if isinstance(c, Regime):
        return c.category
    raise InputError(f"{where}: categories[{i}] is a {type(c).__name__}: allowed: a category string, a Regime "
                     "or None (a failed speed)")


def growth_rates(sweep: Sweep, node: int | None = None, *, band_hz=None, tail: float = 0.5,
                 floor: float = 1e-7, cache: bool = True) -> np.ndarray:
    """Exponential growth rate (1/s) of the departure from period-1 motion at each speed of a sweep.

    Period-1 motion repeats every revolution, so the difference between the orbit of ``node`` (default: the
    journal) over revolution n + 1 and over revolution n, ``r_n = ||q_(n+1) - q_n||`` (x and y, every sample of the
    revolution), is zero for it and measures whatever is not period-1: a decaying transient, a growing whirl.
    Near a periodic orbit (the static equilibrium without unbalance, the synchronous orbit with it) a small
    departure evolves linearly, ``r_n ~ exp(sigma t_n)`` with ``sigma`` the largest real part of the linearised
    system's eigenvalues (its Floquet exponent with unbalance). ``sigma`` is the least-squares slope of
    ``ln r_n`` against time over the last ``tail`` of the recorded revolutions, where the slowest mode has
    outlived the others (unless it was barely excited: :func:`mode_growth_rates` follows each mode), using only
    the revolutions with ``r_n > floor * c`` (above the round-off level of the integration; c the clearance).

    With ``band_hz = (low, high)`` the rate is that of one line of the departure, the one strongest at the end
    of the record among the frequencies in the band (e.g. around fn2, to follow the second mode while the first
    is unstable too). The departure ``d(t) = q(t + T) - q(t)`` (T one revolution; it keeps every component but
    the harmonics of fr, each scaled by a constant factor) over the tail is cut into two halves of equal length;
    their amplitude spectra (Hann window, x and y combined as ``sqrt(Ax^2 + Ay^2)``) are compared at that line's
    bin: ``sigma = ln(A_2 / A_1) / (time between the halves' starts)``, exact for an exponentially growing line
    because both halves see the same window.

    The sign says whether the motion is stable; it does not depend on the size of the initial perturbation as
    long as that stays small, nor on the length of the run. Once a whirl has grown to its limit cycle, ``r_n``
    stops growing and ``sigma`` is about 0: a saturated whirl is told apart by its regime
    (:meth:`~rotorlib.sweeps.Sweep.regimes`), not by this rate. A perturbation turning at an exact multiple of the
    rotating frequency repeats every revolution and is invisible to the rule.

    Parameters
    ----------
    sweep
        A :class:`~rotorlib.sweeps.Sweep` (recording the x and y of ``node``).
    node
        Description node whose orbit is used; default the journal.
    band_hz
        ``(low, high)`` in Hz: the rate of the strongest line in this band instead of the whole departure's; or
        one such pair (or None: no rate) per speed, as :func:`mode_growth_rates` passes.
    tail
        Fraction (0, 1] of the recorded revolutions used for the fit, taken from the end.
    floor
        Smallest ``r_n`` used, in units of the clearance c (> 0).
    cache
        Keep the rates of a stored sweep on disk (:func:`rotorlib.cache.memoize`); False computes and writes nothing.

    Returns
    -------
    ndarray
        One rate per speed (1/s); NaN for a failed speed and where fewer than 8 revolutions of the tail lie above
        the floor (nothing left to measure: the motion is period-1 to round-off); with ``band_hz``, NaN where
        the line's amplitude at the end is below the floor, or the band holds no frequency of the spectrum.

    Examples
    --------
    A synthetic journal record: a 1x orbit plus a 25 Hz whirl growing at 0.5 1/s at the first speed and
    decaying at 2 1/s at the second.

    >>> from rotorlib.examples import example_sweep
    >>> s = example_sweep((3000, 3000.5), revolutions=64, steps_per_rev=32, whip_from_rpm=1e9)
    >>> t = np.stack([s.time(i) - s.time(i)[0] for i in range(2)])
    >>> for i, rate in enumerate((0.5, -2.0)):
    ...     s.q[i, :, 0] += 1e-6 * np.exp(rate * t[i]) * np.cos(2 * np.pi * 25 * t[i])
    >>> growth_rates(s).round(3).tolist()
    [0.5, -2.0]

    A second line, at 80 Hz and growing at 1 1/s, is followed on its own in a band around it:

    >>> for i in range(2):
    ...     s.q[i, :, 1] += 1e-7 * np.exp(1.0 * t[i]) * np.sin(2 * np.pi * 80 * t[i])
    >>> growth_rates(s, band_hz=(60, 100)).round(2).tolist()
    [1.0, 1.0]
    """
    where = "growth_rates"
    if not isinstance(sweep, Sweep):
        raise InputError(f"{where}: sweep is a {type(sweep).__name__}: allowed: a rotorlib Sweep")
    if not (isinstance(tail, int | float) and 0 < tail <= 1):
        raise InputError(f"{where}: tail = {tail!r}: allowed: a fraction in (0, 1]")
    if not (isinstance(floor, int | float) and floor > 0):
        raise InputError(f"{where}: floor = {floor!r}: allowed: a number > 0 (units of the clearance)")
    bands = None if band_hz is None else _bands(band_hz, len(sweep.speeds_rpm), where)
    n = sweep.journal_node if node is None else node

    def compute() -> np.ndarray:
        x, y = sweep.signal(f"x{n}"), sweep.signal(f"y{n}")
        N = sweep.steps_per_rev
        R = x.shape[1] // N
        if R < 3:
            raise InputError(f"{where}: {R} recorded revolutions: allowed: at least 3")
        revs = np.concatenate([x[:, : R * N].reshape(-1, R, N), y[:, : R * N].reshape(-1, R, N)], axis=2)
        with np.errstate(invalid="ignore"):
            r = np.sqrt(np.sum(np.diff(revs, axis=1) ** 2, axis=2))  # (speeds, R - 1)
        first = int(np.floor((R - 1) * (1 - tail)))
        out = np.full(len(sweep.speeds_rpm), np.nan)
        level = floor * sweep.clearance_at(n)
        if bands is not None:
            return _band_rates(sweep, x, y, first, bands, level, f"{where}: {R} recorded revolutions and tail = {tail}")
        for i, speed in enumerate(sweep.speeds_rpm):
            if not sweep.ok[i]:
                continue
            ri = r[i, first:]
            use = np.isfinite(ri) & (ri > level)
            if use.sum() < 8:
                continue
            t = (first + np.flatnonzero(use)) * 60.0 / speed  # time of revolution n (s)
            out[i] = np.polyfit(t, np.log(ri[use]), 1)[0]
        return out

    # a stored sweep's analyses are kept on disk (rotorlib.cache.memoize; Sweep docstring)
    key = {**sweep.memo_inputs(), "node": n, "tail": tail, "floor": floor,
           "band_hz": None if bands is None else [None if b is None else list(b) for b in bands]}
    return memoize("growth_rates", key, compute, depends=__name__, cache=cache and sweep.stored)


def _band_rates(sweep: Sweep, x: np.ndarray, y: np.ndarray, first: int, bands: list[tuple[float, float] | None],
                level: float, what: str) -> np.ndarray:
    """:func:`growth_rates` with ``band_hz``: per speed, the rate of the strongest line in its band between the two
    halves of the departure's tail from revolution ``first`` (NaN: no band, a failed speed, or below ``level``)."""
    N = sweep.steps_per_rev
    R = x.shape[1] // N
    out = np.full(len(sweep.speeds_rpm), np.nan)
    half = (R - 1 - first) // 2  # revolutions per half of the tail
    if half < 4:
        raise InputError(f"{what}: allowed: a tail of at least 9 revolutions with band_hz (two halves of 4 or more)")
    xy = np.stack([x[:, : R * N], y[:, : R * N]], axis=1)  # (speeds, 2, samples)
    with np.errstate(invalid="ignore"):
        d = xy[:, :, N:] - xy[:, :, :-N]  # departure from period-1 motion
    a0 = first * N
    parts = [d[:, :, a0 : a0 + half * N], d[:, :, a0 + half * N : a0 + 2 * half * N]]
    for i, speed in enumerate(sweep.speeds_rpm):
        if bands[i] is None or not sweep.ok[i] or not all(np.isfinite(p[i]).all() for p in parts):
            continue
        out[i] = _halves_rate(parts[0][i], parts[1][i], N * speed / 60, bands[i], half * 60.0 / speed, level)
    return out


def _halves_rate(first: np.ndarray, second: np.ndarray, fs_hz: float, band_hz: tuple[float, float],
                 span_s: float, level: float) -> float:
    """``ln(A_2 / A_1) / span_s`` at the bin of the band strongest in the second half; NaN if nothing to measure.

    ``first`` and ``second`` are ``(2, n)`` x/y records of equal length ``span_s`` apart; ``A`` is
    ``sqrt(Ax^2 + Ay^2)`` of their Hann amplitude spectra (both halves see the same window, so an exponentially
    growing line gives its rate exactly). NaN where the band holds no bin or the line is at or below ``level``.
    """
    spec = [amplitude_spectrum(p, fs_hz) for p in (first, second)]
    amp = [np.sqrt(np.sum(sp.amplitude**2, axis=0)) for sp in spec]
    band = (spec[0].freq_hz >= band_hz[0]) & (spec[0].freq_hz <= band_hz[1])
    if not band.any():
        return float("nan")
    k = np.flatnonzero(band)[np.argmax(amp[1][band])]
    if amp[1][k] > level and amp[0][k] > 0:
        return float(np.log(amp[1][k] / amp[0][k]) / span_s)
    return float("nan")


def line_growth_rate(x: np.ndarray, y: np.ndarray | None, samples_per_rev: int, fr: float, freq_hz: float, *,
                     halfwidth_bins: float = 2.0) -> tuple[float, float]:
    """Growth rate (1/s) of one spectral line of one record, and the time over which it was measured (s).

    The rule of :func:`growth_rates` with ``band_hz`` on a single record (all of it, ``tail = 1``): the departure
    from period-1 motion ``d(t) = q(t + T) - q(t)`` is cut into two halves of R' revolutions (R' = (R - 1) // 2,
    R the record's revolutions); the rate is ``ln(A_2 / A_1) / (R' T)`` at the strongest bin within
    ``halfwidth_bins`` bins of the halves' spectra around ``freq_hz``. :func:`rotorlib.regimes.classify` uses it to
    tell a decaying transient from a sustained whirl. NaN (and the span) where the line is not above round-off
    (1e-12 of the record's size) or a half has fewer than 4 revolutions.

    Examples
    --------
    >>> N, fr = 32, 50.0
    >>> t = np.arange(N * 64) / (N * fr)
    >>> x = np.cos(2 * np.pi * fr * t) + 0.1 * np.exp(-1.0 * t) * np.cos(2 * np.pi * 25 * t)
    >>> rate, span = line_growth_rate(x, None, N, fr, 25.0)
    >>> round(rate, 3), round(span, 2)
    (-1.0, 0.62)
    """
    rows = [np.asarray(x, dtype=float)] + ([] if y is None else [np.asarray(y, dtype=float)])
    N = int(samples_per_rev)
    R = rows[0].size // N
    half = (R - 1) // 2
    span = half / fr
    if half < 4:
        return float("nan"), span
    xy = np.stack([r[: R * N] for r in rows])
    d = xy[:, N:] - xy[:, :-N]
    w = halfwidth_bins * fr / half  # bins of a half-record of `half` revolutions
    level = 1e-12 * float(np.ptp(xy, axis=1).max())
    rate = _halves_rate(d[:, : half * N], d[:, half * N : 2 * half * N], N * fr, (max(freq_hz - w, 0.0), freq_hz + w),
                        span, level)
    return rate, span


def growing_categories(categories: Sequence[str | Regime | None],
                       rates: Sequence[float] | np.ndarray) -> list[str | None]:
    """Categories of a small-perturbation sweep with every decaying departure counted as stable ("synchronous").

    Without unbalance the static equilibrium is a fixed point and the recorded motion is only the departure from
    it: a decaying transient at fn1 is classified ``"fn1"`` by :func:`rotorlib.regimes.classify`, whose thresholds
    are relative to the motion itself, however small it has become. Read through its growth rate
    (:func:`growth_rates`), a speed is unstable only where the departure grows (rate > 0), and then its category
    says which mode grows. Rule: ``"synchronous"`` where the rate is <= 0 or NaN (nothing left above round-off),
    the regime's category where it is > 0, None (failed) kept. Meant for sweeps started a small offset away from
    a fixed point, before any whirl saturates (a saturated whirl has a rate near 0).

    Examples
    --------
    >>> growing_categories(["fn1", "fn1", "fn1+fn2", None], [-0.4, 0.2, float("nan"), 1.0])
    ['synchronous', 'fn1', 'synchronous', None]
    """
    where = "growing_categories"
    cats = [_category(c, where, i) for i, c in enumerate(categories)]
    g = np.asarray(rates, dtype=float)
    if g.shape != (len(cats),):
        raise InputError(f"{where}: {g.size} rates for {len(cats)} categories: allowed: one per speed")
    return [None if c is None else c if r > 0 else "synchronous" for c, r in zip(cats, g, strict=True)]


def _bands(band_hz, n: int, where: str) -> list[tuple[float, float] | None]:
    def pair(b):
        try:
            lo, hi = (float(v) for v in b)
        except (TypeError, ValueError):
            raise InputError(f"{where}: band_hz = {band_hz!r}: allowed: (low, high) in Hz, or one pair (or None) "
                             "per speed") from None
        if not 0 <= lo < hi:
            raise InputError(f"{where}: band ({lo:g}, {hi:g}) Hz: allowed: 0 <= low < high")
        return lo, hi

    try:
        return [pair(band_hz)] * n
    except InputError:
        pass
    items = list(band_hz)
    if len(items) != n:
        raise InputError(f"{where}: {len(items)} bands for {n} speeds: allowed: one (low, high) pair, or one per speed")
    return [None if b is None else pair(b) for b in items]


def mode_growth_rates(sweep: Sweep, mode: str, regimes: Sequence[Regime | None] | None = None,
                      node: int | None = None, *, halfwidth_bins: float = 2.0, tail: float = 0.5,
                      floor: float = 1e-7, cache: bool = True) -> np.ndarray:
    """Growth rate (1/s) of the first- or second-mode line of the departure from period-1 motion, at each speed.

    The line is the one :func:`rotorlib.regimes.classify` identifies as the mode (:attr:`Regime.fn1_hz` or
    :attr:`Regime.fn2_hz`, :func:`rotorlib.peaks.observed_modes`, which does not take a combination tone such
    as ``3 fn1`` for a second mode); its rate is :func:`growth_rates` in a band of ``halfwidth_bins`` bins of
    the tail's half-records on each side of it. NaN where the regime shows no such line. With both modes
    unstable, each is followed on its own, where the rate of the whole departure would follow the faster.

    Parameters
    ----------
    sweep
    mode : {"fn1", "fn2"}
    regimes
        :meth:`~rotorlib.sweeps.Sweep.regimes` of the sweep (computed if not given).
    node, tail, floor, cache
        As in :func:`growth_rates`.
    halfwidth_bins
        Half-width of the band, in bins of the half-records (> 0).

    Examples
    --------
    >>> from rotorlib.examples import example_sweep
    >>> s = example_sweep((3000, 3000.5), revolutions=64, steps_per_rev=32, whip_from_rpm=1e9)
    >>> for i in range(2):
    ...     t = s.time(i) - s.time(i)[0]
    ...     s.q[i, :, 0] += 1e-6 * np.exp(0.5 * t) * np.cos(2 * np.pi * 24 * t)    # first mode, growing
    ...     s.q[i, :, 1] += 2e-6 * np.exp(-1.0 * t) * np.sin(2 * np.pi * 97 * t)   # second mode, decaying
    >>> mode_growth_rates(s, "fn1").round(2).tolist(), mode_growth_rates(s, "fn2").round(2).tolist()
    ([0.5, 0.5], [-1.0, -1.0])
    """
    where = "mode_growth_rates"
    if mode not in ("fn1", "fn2"):
        raise InputError(f"{where}: mode = {mode!r}: allowed: 'fn1' or 'fn2'")
    if not isinstance(sweep, Sweep):
        raise InputError(f"{where}: sweep is a {type(sweep).__name__}: allowed: a rotorlib Sweep")
    if not (isinstance(halfwidth_bins, int | float) and halfwidth_bins > 0):
        raise InputError(f"{where}: halfwidth_bins = {halfwidth_bins!r}: allowed: a number > 0")
    regs = sweep.regimes(node, cache=cache) if regimes is None else list(regimes)
    if len(regs) != len(sweep.speeds_rpm):
        raise InputError(f"{where}: {len(regs)} regimes for {len(sweep.speeds_rpm)} speeds: allowed: one per speed")
    R = sweep.q.shape[1] // sweep.steps_per_rev
    half = (R - 1 - int(np.floor((R - 1) * (1 - tail)))) // 2
    bands = []
    for r, speed in zip(regs, sweep.speeds_rpm, strict=True):
        f = None if r is None else getattr(r, f"{mode}_hz")
        w = halfwidth_bins * speed / 60 / max(half, 1)  # bins of a half-record of `half` revolutions
        bands.append(None if f is None else (max(f - w, 0.0), f + w))
    return growth_rates(sweep, node, band_hz=bands, tail=tail, floor=floor, cache=cache)


def decay_ratio(sweep: Sweep, node: int | None = None, window: int | None = None) -> np.ndarray:
    """How much of the non-synchronous motion of each speed is left at the end of the record.

    The once-per-revolution (Poincaré) points of ``node``'s orbit (default the journal) are taken over the first
    and over the last ``window`` recorded revolutions; in each window the spread is the largest distance of a
    point from the window's mean. The ratio last / first is about 1 for sustained motion (synchronous, period-n,
    quasi-periodic or chaotic whirl and whip: the points keep their spread), and falls towards 0 for a transient
    dying away onto synchronous motion. 1 where the first spread is below 1e-6 of the orbit's size (largest
    peak-to-peak of x and y: rounding noise of period-1 motion, far below the classifier's Poincaré tolerance of
    2e-3); NaN for failed speeds.

    Parameters
    ----------
    sweep
        A :class:`~rotorlib.sweeps.Sweep` (several sweeps of one rotor pooled by
        :meth:`~rotorlib.sweeps.Sweep.merge` are one).
    node
        Description node (default the journal).
    window
        Revolutions per window, default a quarter of the recorded ones (at least 4).

    Examples
    --------
    >>> from rotorlib.examples import example_sweep
    >>> s = example_sweep()                    # synchronous, plus an undamped whip from 4500 rev/min
    >>> decay_ratio(s).round(2).tolist()
    [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
    >>> N = s.steps_per_rev
    >>> t = np.arange(s.q.shape[1]) / N         # revolutions
    >>> s.q[1, :, 0] += 1e-5 * np.exp(-t / 3) * np.cos(2 * np.pi * 0.43 * t)   # a dying whirl at 2000 rev/min
    >>> bool(decay_ratio(s)[1] < 0.01)
    True
    """
    if not isinstance(sweep, Sweep):
        raise InputError(f"decay_ratio: sweep is a {type(sweep).__name__}: allowed: a rotorlib Sweep")
    n = sweep.journal_node if node is None else int(node)
    N = sweep.steps_per_rev
    revs = sweep.q.shape[1] // N
    w = max(revs // 4, 4) if window is None else int(window)
    if not 1 <= w <= revs // 2:
        raise InputError(f"decay_ratio: window = {window!r} revolutions of {revs} recorded: allowed: 1 to {revs // 2}")
    x, y = sweep.signal(f"x{n}"), sweep.signal(f"y{n}")
    out = np.full(len(sweep.speeds_rpm), np.nan)
    for i in np.flatnonzero(sweep.ok):
        P = np.stack([x[i, : revs * N : N], y[i, : revs * N : N]], axis=1)
        first, last = P[:w], P[-w:]
        a = float(np.sqrt(((first - first.mean(axis=0)) ** 2).sum(axis=1)).max())
        b = float(np.sqrt(((last - last.mean(axis=0)) ** 2).sum(axis=1)).max())
        size = max(float(np.ptp(x[i])), float(np.ptp(y[i])))
        # no non-synchronous motion at the start (rounding noise only): nothing to decay
        out[i] = 1.0 if a <= _NOISE * size else b / a
    return out


def crossings(speeds_rpm: Sequence[float] | np.ndarray, values: Sequence[float] | np.ndarray,
              direction: str = "up") -> list[float]:
    """Speeds where ``values`` change sign, by linear interpolation between neighbouring computed speeds.

    ``direction="up"`` lists the crossings from negative to positive (a growth rate turning positive: an onset of
    instability), ``"down"`` the others, ``"both"`` all, in order of speed. NaN values are skipped (the crossing
    is then interpolated between the nearest finite neighbours). A value of exactly 0 counts as positive.

    Examples
    --------
    >>> crossings([3000, 3500, 4000, 6500, 7000], [-1.7, -0.25, 0.5, 0.1, -0.1])
    [3666.6666666666665]
    >>> crossings([3000, 3500, 4000, 6500, 7000], [-1.7, -0.25, 0.5, 0.1, -0.1], "down")
    [6750.0]
    """
    where = "crossings"
    s = checks.speeds(speeds_rpm, where, zero=True, increasing=True)
    v = np.asarray(values, dtype=float)
    if v.shape != s.shape:
        raise InputError(f"{where}: {v.size} values for {s.size} speeds: allowed: one per speed")
    checks.choice(direction, ("up", "down", "both"), where, "direction")
    keep = np.isfinite(v)
    s, v = s[keep], v[keep]
    out = []
    for k in range(len(s) - 1):
        a, b = v[k], v[k + 1]
        up, down = a < 0 <= b, b < 0 <= a
        if (up and direction in ("up", "both")) or (down and direction in ("down", "both")):
            out.append(float(s[k] + (s[k + 1] - s[k]) * a / (a - b)))
    return out
