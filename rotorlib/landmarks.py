"""The landmarks of a speed sweep: the turning points, ranges and peaks the paper reads off (Sects. 3.3, 4, 5).

The regime table (:func:`rotorlib.regime_tables.regime_table`) splits a sweep wherever the category changes; the paper's
text speaks of coarser things: "the first-mode whirl starts at 2,730 rev/min", "a synchronous window follows",
"the whip starts at 4,720 rev/min and persists", "fn2 appears at 11,700-13,800 rev/min", "point A, the first
critical speed". This module is the one place where such landmarks are read off a sweep, so that every notebook
and test states them the same way:

* :func:`landmarks`: the summary of a sweep's per-speed regimes (:meth:`rotorlib.sweeps.Sweep.regimes`), or of
  per-speed categories (a regime atlas, :func:`rotorlib.atlas.onsets`, keeps only those), a :class:`Landmarks`:
  whirl onset and end, the synchronous windows after the whirl, the first whip after the longest of them (the
  paper's second turning point; or the first instability itself where no synchronous speed follows it), the
  persisting whip and its frequency, the fn1 and fn2 ranges, each onset with the computed speed just below it;
* :func:`speed_ranges`: runs of consecutive swept speeds where a condition holds;
* :func:`involving`: whether a regime's motion (or a category) contains fn1 (categories ``fn1``, ``fn1+fn2``),
  fn2 (``fn2``, ``fn1+fn2``), or is synchronous;
* :func:`features_over`: the frequency features met over a speed range, optionally only those involving fn1/fn2;
* :func:`unstable_ranges`: the same reading on regime-table rows, ours or the paper's Table 5 (the only form in
  which the paper's results exist);
* :func:`response_peaks`: the peaks of an amplitude-frequency response (critical speeds, whirl and whip peaks,
  the paper's points A-E) by a prominence rule.

A range runs from its first to its last **computed** speed, as the rows of the regime table do; the true boundary
lies within a grid step of each end. Failed speeds (regime None) belong to no range and break every run. Whether a
whirl or whip line is sustained or a transient still dying away is :mod:`rotorlib.growth`'s question; its answer
can be passed to :func:`landmarks` (``transient``).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from . import checks
from .errors import InputError
from .peaks import component_coefficients, component_sort_key
from .regime_tables import RegimeRow
from .regimes import CATEGORIES, Regime
from .signal import mask_runs

__all__ = ["Landmarks", "features_over", "involving", "landmarks", "response_peaks", "speed_ranges",
           "unstable_ranges"]

_WHAT = ("fn1", "fn2", "synchronous")


def _category(regime: Regime | str | None, where: str) -> str | None:
    """The category of one speed: a Regime's, a category given as such (checked), None for a failed speed."""
    if regime is None or isinstance(regime, Regime):
        return None if regime is None else regime.category
    if Regime.is_category(regime):
        return regime
    what = repr(regime) if isinstance(regime, str) else f"a {type(regime).__name__}"
    raise InputError(f"{where} is {what}: allowed: a Regime, a category ({', '.join(CATEGORIES)}, 'decaying' or "
                     "mode labels such as 'mode 1 FW') or None (failed)")


def involving(regime: Regime | str | None, what: str) -> bool:
    """Whether the motion of one speed involves ``what``: ``"fn1"``, ``"fn2"``, ``"synchronous"`` or a mode.

    ``"fn1"`` holds for the categories ``fn1`` and ``fn1+fn2``, ``"fn2"`` for ``fn2`` and ``fn1+fn2``,
    ``"synchronous"`` for ``synchronous`` only (period-1 motion); a mode label (``"mode 1 FW"``, naming by modes)
    for the categories that contain it. ``regime`` is a :class:`~rotorlib.regimes.Regime` (its
    :attr:`~rotorlib.regimes.Regime.category` is read), or a category itself
    (:meth:`rotorlib.regimes.Regime.is_category`); a failed speed (None) and a ``"decaying"`` transient involve nothing.

    Examples
    --------
    >>> r = Regime("quasi-periodic", None, 28.0, 1.0, 0.3, [], ("fn1", "fn2", "fr"))
    >>> r.category, involving(r, "fn1"), involving(r, "fn2"), involving(r, "synchronous"), involving(None, "fn1")
    ('fn1+fn2', True, True, False, False)
    >>> involving("fn1+fn2", "fn2"), involving("other", "fn1"), involving("synchronous", "synchronous")
    (True, False, True)
    >>> involving("mode 1 FW+mode 2 FW", "mode 2 FW"), involving("decaying", "mode 1 FW")
    (True, False)
    """
    if what not in _WHAT and not (Regime.is_category(what) and what.startswith("mode ") and "+" not in what):
        raise InputError(f"involving: what = {what!r}: allowed: one of {', '.join(_WHAT)} or a mode label such as "
                         "'mode 1 FW'")
    cat = _category(regime, "involving: regime")
    if cat is None:
        return False
    if what == "synchronous":
        return cat == "synchronous"
    return what in cat.split("+")


def _speeds(speeds_rpm: Sequence[float] | np.ndarray, n: int | None, where: str) -> np.ndarray:
    """Strictly increasing speeds (:func:`rotorlib.checks.speeds`), ``n`` of them when ``n`` is given (one per
    value read off them)."""
    s = checks.speeds(speeds_rpm, where, zero=True, increasing=True)
    if n is not None and n != s.size:
        raise InputError(f"{where}: {n} values for {s.size} speeds: allowed: one per speed")
    return s


def speed_ranges(speeds_rpm: Sequence[float] | np.ndarray, mask: Sequence[bool] | np.ndarray
                 ) -> list[tuple[float, float]]:
    """``(first, last)`` computed speed of each run of consecutive speeds where ``mask`` holds.

    Examples
    --------
    >>> speed_ranges([2600, 2700, 2800, 2900, 3000], [False, True, True, False, True])
    [(2700.0, 2800.0), (3000.0, 3000.0)]
    """
    m = np.asarray(mask, dtype=bool)
    s = _speeds(speeds_rpm, m.size, "speed_ranges")
    return [(float(s[i]), float(s[j])) for i, j in mask_runs(m)]


def features_over(speeds_rpm: Sequence[float] | np.ndarray, regimes: Sequence[Regime | None],
                  speed_range: tuple[float, float], of: str | None = None) -> tuple[str, ...]:
    """Frequency features (:attr:`Regime.features`) met at any speed of ``speed_range``, in the paper's order.

    Parameters
    ----------
    speeds_rpm, regimes
        A sweep's speeds and its per-speed regimes (None for a failed speed).
    speed_range
        ``(low, high)`` rev/min, both included.
    of : {None, "fn1", "fn2", "fn1+fn2"}
        Keep only the features whose combination uses fn1 (``"fn1"``), fn2 (``"fn2"``) or both at once
        (``"fn1+fn2"``, e.g. ``fn2-fn1``, ``fr-fn1-fn2``); None keeps all.

    Examples
    --------
    >>> a = Regime("quasi-periodic", None, 100.0, 1.0, 0.5, [], ("fn1", "fn2", "fn2-fn1", "fr"))
    >>> b = Regime("quasi-periodic", None, 100.0, 1.0, 0.5, [], ("fn2", "fr", "fr-fn1-fn2"))
    >>> features_over([12000, 12100], [a, b], (12000, 12100), of="fn1+fn2")
    ('fn2-fn1', 'fr-fn1-fn2')
    >>> features_over([12000, 12100], [a, b], (12100, 12100))
    ('fr', 'fn2', 'fr-fn1-fn2')
    """
    regimes = list(regimes)
    s = _speeds(speeds_rpm, len(regimes), "features_over")
    choices: dict[str | None, Callable[[tuple[int, int, int]], bool]] = {
        None: lambda c: True,
        "fn1": lambda c: c[1] != 0,
        "fn2": lambda c: c[2] != 0,
        "fn1+fn2": lambda c: c[1] != 0 and c[2] != 0,
    }
    if of not in choices:
        raise InputError(f"features_over: of = {of!r}: allowed: None, 'fn1', 'fn2' or 'fn1+fn2'")
    lo, hi = (float(v) for v in speed_range)
    keep = choices[of]
    found = {f for v, r in zip(s, regimes, strict=True) if r is not None and lo <= v <= hi for f in r.features
             if keep(component_coefficients(f))}
    return tuple(sorted(found, key=component_sort_key))


Range = tuple[float, float]


@dataclass(frozen=True)
class Landmarks:
    """The paper's landmarks of one sweep (:func:`landmarks`); speeds in rev/min, ranges ``(first, last)``.

    Definitions. A speed **involves fn1** when its category is ``fn1`` or ``fn1+fn2`` (:func:`involving`: the whirl
    and whip of this rotor are first-mode lines; an fn2 line beside them does not end them) and it is not flagged
    as a dying transient (``transient`` of :func:`landmarks`). ``other`` (non-periodic without a named mode line:
    typically a transient still decaying near a threshold), ``fn2``, ``synchronous`` and failed speeds do not
    involve fn1. The **main synchronous window** is the longest synchronous range above the whirl range
    (:attr:`longest_synchronous_after_whirl`; the paper's 3,250-4,720 rev/min for the first loading condition,
    4,300-9,280 for the second). Each onset comes with the highest computed speed below it (``*_previous_rpm``,
    None at the lowest computed speed): the change lies in ``(previous, onset]``. Everything here is read off
    the per-speed categories alone, except :attr:`whip_hz` (it needs the regimes' fn1 line).

    Attributes
    ----------
    whirl_range : tuple or None
        The first fn1 range; it starts at :attr:`whirl_onset_rpm`, the first speed involving fn1 (the first
        instability, the paper's 2,730 / 2,890 rev/min).
    whirl_previous_rpm : float or None
        The computed speed just below the whirl onset.
    whirl_end_rpm : float or None
        Last speed involving fn1 below the main synchronous window: the end of the first instability, over any
        short synchronous or ``other`` stretches inside it (the paper's 3,250 rev/min; ours for the second loading
        condition runs 2,800-3,800 rev/min with a synchronous island at 3,400 and an ``other`` speed at 3,600 on a
        200 rev/min grid). None without a window after the whirl. It is ``whirl_range[1]`` unless the whirl is
        interrupted.
    synchronous_after_whirl : list of tuple
        The synchronous ranges above the whirl range.
    first_whip_range : tuple or None
        The first fn1 range above the main synchronous window: it starts at :attr:`first_whip_rpm`, the paper's
        second turning point, "the onset of the second instability" (Table 5: 4,720 rev/min for the first loading
        condition; 9,280, "the first-mode whip appears", for the second). Where synchronous motion returns before
        the whip settles for good, this range is a whip **island** (our FEM, notebook 04) and ends before the
        persisting :attr:`whip_range`; otherwise the two are the same. None without a window or a later fn1 range.
    first_whip_previous_rpm : float or None
        The computed speed just below the first whip onset.
    whip_range : tuple or None
        The last fn1 range **if** it runs to the last swept speed (a whip that persists), else None.
        (:attr:`whip_any_range` adds the case without a window; see there.)
    whip_previous_rpm : float or None
        The computed speed just below the persisting whip.
    whip_hz : float or None
        Median observed first-mode frequency (:attr:`Regime.fn1_hz`) over ``whip_range``: the whip
        frequency. (Not :attr:`Regime.sub_hz`, the strongest subsynchronous line, which at a speed
        with both modes may be the fn2 line.) None without a persisting whip or without an fn1 line in it, and
        None when :func:`landmarks` was given categories instead of regimes there.
    whip_speeds : int
        Number of computed speeds in ``whip_range`` (0 without one).
    fn1_ranges, fn2_ranges : list of tuple
        Every range whose motion involves fn1 (fn2; a speed flagged as a dying transient involves neither).
    last_speed_rpm : float
        The last swept speed.
    """

    whirl_range: Range | None
    whirl_previous_rpm: float | None
    whirl_end_rpm: float | None
    synchronous_after_whirl: list[Range]
    first_whip_range: Range | None
    first_whip_previous_rpm: float | None
    whip_range: Range | None
    whip_previous_rpm: float | None
    whip_hz: float | None
    whip_speeds: int
    fn1_ranges: list[Range]
    fn2_ranges: list[Range]
    last_speed_rpm: float

    @property
    def whirl_onset_rpm(self) -> float | None:
        """First speed involving fn1 (None without one)."""
        return None if self.whirl_range is None else self.whirl_range[0]

    @property
    def longest_synchronous_after_whirl(self) -> Range | None:
        """The main synchronous window: the longest (in rev/min) synchronous range above the whirl range (the
        first of equal ones); None without one."""
        rs = self.synchronous_after_whirl
        return max(rs, key=lambda r: r[1] - r[0]) if rs else None

    @property
    def first_whip_rpm(self) -> float | None:
        """First speed involving fn1 above the main synchronous window (see :attr:`first_whip_range`)."""
        return None if self.first_whip_range is None else self.first_whip_range[0]

    @property
    def first_whip_end_rpm(self) -> float | None:
        """Last speed of :attr:`first_whip_range`: the top speed if the first whip persists."""
        return None if self.first_whip_range is None else self.first_whip_range[1]

    @property
    def whip_onset_rpm(self) -> float | None:
        """First speed of the persisting whip (None without one)."""
        return None if self.whip_range is None else self.whip_range[0]

    @property
    def whip_any_range(self) -> Range | None:
        """The first whip of a sweep whether or not a synchronous window separates it from a whirl.

        * Some synchronous speed follows the whirl range (:attr:`synchronous_after_whirl` not empty): it is
          :attr:`first_whip_range`, the first fn1 range above the main synchronous window (None if there is none:
          however short the synchronous stretch, it makes a window, and the instability below it is a whirl).
        * No synchronous speed follows the first instability: the whirl range itself. Whirl and whip are then
          one instability: at a small unbalance there is no half-speed whirl, and the motion goes from
          synchronous straight to whip, which the paper's two-turning-point reading (:attr:`first_whip_range`)
          leaves undefined. This keeps the whip onset defined across a family of run-ups (an atlas line,
          :func:`rotorlib.atlas.onsets`) where the whirl disappears.
        * None without any speed involving fn1.

        It starts at :attr:`whip_onset_any_rpm` and ends at :attr:`whip_end_any_rpm`: the last speed of the run
        of consecutive fn1 speeds starting there (the top speed when the whip persists; lower for a whip island,
        which synchronous or ``other`` motion or a failed speed ends).
        """
        if self.whirl_range is None:
            return None
        return self.first_whip_range if self.synchronous_after_whirl else self.whirl_range

    @property
    def whip_onset_any_rpm(self) -> float | None:
        """First speed of :attr:`whip_any_range`: :attr:`first_whip_rpm`, or the whirl onset where no synchronous
        speed follows the first instability."""
        r = self.whip_any_range
        return None if r is None else r[0]

    @property
    def whip_end_any_rpm(self) -> float | None:
        """Last speed of :attr:`whip_any_range`: :attr:`first_whip_end_rpm`, or the end of the whirl range where no
        synchronous speed follows the first instability."""
        r = self.whip_any_range
        return None if r is None else r[1]

    @property
    def fn2_onset_rpm(self) -> float | None:
        """First speed whose motion involves fn2 (None without one)."""
        return self.fn2_ranges[0][0] if self.fn2_ranges else None

    @property
    def fn2_onset_after_window_rpm(self) -> float | None:
        """First speed above the main synchronous window whose motion involves fn2: the second-mode instability
        (the paper's from 11,700 rev/min under the second loading condition), not an fn2 line met inside the
        first instability. None without a window or without fn2 above it."""
        window = self.longest_synchronous_after_whirl
        if window is None:
            return None
        return next((a for a, _ in self.fn2_ranges if a > window[1]), None)


def _line_of(regime: Regime | str | None, mode: str) -> float | None:
    """Observed frequency of ``mode``'s line at one speed (None: no line, or a category only)."""
    if not isinstance(regime, Regime):
        return None
    if regime.mode_labels is None:
        return regime.fn1_hz if mode == "fn1" else regime.fn2_hz if mode == "fn2" else None
    if mode not in regime.mode_labels:
        return None
    return regime.fn1_hz if regime.mode_labels.index(mode) == 0 else regime.fn2_hz


def landmarks(speeds_rpm: Sequence[float] | np.ndarray, regimes: Sequence[Regime | str | None],
              transient: Sequence[bool] | np.ndarray | None = None, *,
              modes: tuple[str, str] = ("fn1", "fn2")) -> Landmarks:
    """Read the paper's landmarks off a sweep's per-speed regimes or categories (definitions: :class:`Landmarks`).

    Parameters
    ----------
    speeds_rpm
        Strictly increasing speeds (rev/min), e.g. ``Sweep.speeds_rpm`` (of several sweeps pooled with
        :meth:`rotorlib.sweeps.Sweep.merge`, so that an onset is placed on the finest grid covering it).
    regimes
        One :class:`~rotorlib.regimes.Regime` per speed, None where a speed failed
        (:meth:`rotorlib.sweeps.Sweep.regimes`). A category (one of :data:`rotorlib.regimes.CATEGORIES`, e.g. a
        regime atlas's) may stand for a Regime: the landmarks are the same, but there is no :attr:`whip_hz`
        from such speeds.
    transient
        Optional, one flag per speed: True where the speed's non-synchronous motion is a transient still dying
        away at the end of the record (e.g. ``rotorlib.growth.decay_ratio(sw) < rotorlib.growth.DECAYING``).
        A flagged speed involves neither fn1 nor fn2 (it counts as ``other``); synchronous speeds stay
        synchronous.
    modes
        The whirl/whip mode and the second mode: ``("fn1", "fn2")``, the paper's names; for a sweep named by
        its modes at speed (:meth:`rotorlib.sweeps.Sweep.regimes`) their labels, e.g.
        ``("mode 1 FW", "mode 2 FW")``. Every "fn1" and "fn2" of :class:`Landmarks` then reads as those.

    Returns
    -------
    Landmarks

    Examples
    --------
    The first loading condition's story: a whirl, a synchronous window, whip to the end.

    >>> def reg(feats, fn1=None):
    ...     kind = "period-1" if feats == ("fr",) else "quasi-periodic"
    ...     return Regime(kind, 1 if kind == "period-1" else None, fn1, None, None, [], feats, fn1_hz=fn1)
    >>> sync, whirl, whip = reg(("fr",)), reg(("fn1", "fr"), 23.0), reg(("fn1", "fr", "fr-fn1"), 28.0)
    >>> lm = landmarks([2600, 2700, 2800, 2900, 3000, 3100], [sync, whirl, sync, sync, whip, whip])
    >>> lm.whirl_onset_rpm, lm.whirl_previous_rpm, lm.whirl_range, lm.synchronous_after_whirl
    (2700.0, 2600.0, (2700.0, 2700.0), [(2800.0, 2900.0)])
    >>> lm.first_whip_rpm, lm.whip_onset_rpm, lm.whip_previous_rpm, lm.whip_range, lm.whip_hz
    (3000.0, 3000.0, 2900.0, (3000.0, 3100.0), 28.0)

    A whip island inside the long synchronous region: the first whip ends, the persisting one starts later.

    >>> lm = landmarks([2600, 2700, 2800, 2900, 3000, 3100, 3200, 3300, 3400],
    ...                [sync, whirl, sync, sync, sync, whip, sync, whip, whip])
    >>> lm.longest_synchronous_after_whirl, lm.first_whip_range, lm.whip_range
    ((2800.0, 3000.0), (3100.0, 3100.0), (3300.0, 3400.0))

    From categories; no synchronous speed after the first instability (no half-speed whirl, straight to whip):
    no first whip by the paper's reading, but a whip onset all the same.

    >>> lm = landmarks([2600, 2700, 2800, 2900], ["synchronous", "fn1", "fn1+fn2", "other"])
    >>> lm.whirl_range, lm.synchronous_after_whirl, lm.first_whip_range, lm.whip_any_range, lm.whip_hz
    ((2700.0, 2800.0), [], None, (2700.0, 2800.0), None)

    Named by modes at speed (a decaying transient involves no mode):

    >>> lm = landmarks([2600, 2700, 2800, 2900], ["synchronous", "decaying", "mode 1 FW", "mode 1 FW+mode 2 FW"],
    ...                modes=("mode 1 FW", "mode 2 FW"))
    >>> lm.whirl_range, lm.fn2_ranges
    ((2800.0, 2900.0), [(2900.0, 2900.0)])
    """
    regimes = list(regimes)
    s = _speeds(speeds_rpm, len(regimes), "landmarks")
    if (not isinstance(modes, tuple) or len(modes) != 2 or modes[0] == modes[1]
            or not all(m in ("fn1", "fn2") or (Regime.is_category(m) and m.startswith("mode ") and "+" not in m)
                       for m in modes)):
        raise InputError(f"landmarks: modes = {modes!r}: allowed: two different mode names, ('fn1', 'fn2') or "
                         "labels such as ('mode 1 FW', 'mode 2 FW')")
    first, second = modes
    cats = [_category(r, f"landmarks: regimes[{i}]") for i, r in enumerate(regimes)]
    if transient is None:
        dying = np.zeros(s.size, dtype=bool)
    else:
        dying = np.asarray(transient)
        if dying.shape != s.shape or dying.dtype != bool:
            raise InputError(f"landmarks: transient of shape {dying.shape} ({dying.dtype}): allowed: one bool per "
                             f"speed ({s.size}), or None")
    fn1 = speed_ranges(s, [involving(c, first) and not d for c, d in zip(cats, dying, strict=True)])
    fn2 = speed_ranges(s, [involving(c, second) and not d for c, d in zip(cats, dying, strict=True)])
    sync = speed_ranges(s, [involving(c, "synchronous") for c in cats])
    computed = s[[c is not None for c in cats]]

    def previous(onset: float | None) -> float | None:
        below = computed[computed < onset] if onset is not None else computed[:0]
        return float(below[-1]) if below.size else None

    whirl = fn1[0] if fn1 else None
    after = [r for r in sync if whirl is not None and r[0] > whirl[1]]
    window = max(after, key=lambda r: r[1] - r[0]) if after else None  # max() keeps the first of equal lengths
    whirl_end = first_whip = None
    if window is not None:
        whirl_end = max(b for _, b in fn1 if b < window[0])  # the whirl range itself lies below the window
        first_whip = next((r for r in fn1 if r[0] > window[1]), None)
    whip = fn1[-1] if fn1 and fn1[-1][1] == s[-1] else None
    whip_hz, whip_speeds = None, 0
    if whip is not None:
        inside = [r for v, r in zip(s, regimes, strict=True) if whip[0] <= v <= whip[1]]
        whip_speeds = len(inside)
        f = [f for f in (_line_of(r, first) for r in inside) if f is not None]
        whip_hz = float(np.median(f)) if f else None
    return Landmarks(
        whirl_range=whirl,
        whirl_previous_rpm=previous(None if whirl is None else whirl[0]),
        whirl_end_rpm=whirl_end,
        synchronous_after_whirl=after,
        first_whip_range=first_whip,
        first_whip_previous_rpm=previous(None if first_whip is None else first_whip[0]),
        whip_range=whip,
        whip_previous_rpm=previous(None if whip is None else whip[0]),
        whip_hz=whip_hz,
        whip_speeds=whip_speeds,
        fn1_ranges=fn1,
        fn2_ranges=fn2,
        last_speed_rpm=float(s[-1]),
    )


def unstable_ranges(rows) -> list[tuple[float, float, tuple[str, ...]]]:
    """Speed ranges where a regime table is not synchronous: consecutive unstable rows merged.

    Works on our rows (:class:`rotorlib.regime_tables.RegimeRow`, from their first to their last computed speed) and on
    the paper's (``rotorlib.paper.data.table5``, as printed). Rows of failed speeds (category ``"failed"``) end a
    range without starting one.

    Returns
    -------
    list of (from_rpm, to_rpm, categories)
        ``categories``: the distinct categories met in the range, in order of appearance.

    Examples
    --------
    >>> from rotorlib.paper.data import table5
    >>> [(a, b) for a, b, _ in unstable_ranges(table5(1, "experiment"))]
    [(2800.0, 4453.0), (6914.0, 7615.0), (11952.0, 14064.0)]
    """
    out: list[tuple[float, float, tuple[str, ...]]] = []
    open_: list | None = None
    for k, r in enumerate(rows):
        if isinstance(r, RegimeRow):
            lo, hi, cat = float(r.speed_from), float(r.speed_to), r.category
        else:
            try:
                lo, hi, cat = float(r["speed_from_rpm"]), float(r["speed_to_rpm"]), str(r["category"])
            except (KeyError, TypeError, ValueError):
                raise InputError(f"unstable_ranges: row {k} lacks speed_from_rpm, speed_to_rpm or category: "
                                 "allowed: RegimeRow rows or rows of rotorlib.paper.data.table5") from None
        if cat in ("synchronous", "failed"):
            if open_ is not None:
                out.append((open_[0], open_[1], tuple(open_[2])))
                open_ = None
            continue
        if open_ is None:
            open_ = [lo, hi, [cat]]
        else:
            open_[1] = hi
            if cat not in open_[2]:
                open_[2].append(cat)
    if open_ is not None:
        out.append((open_[0], open_[1], tuple(open_[2])))
    return out


def response_peaks(speeds_rpm: Sequence[float] | np.ndarray, amplitude: Sequence[float] | np.ndarray,
                   rel_prominence: float = 0.1) -> np.ndarray:
    """Speeds of the peaks of an amplitude-frequency response (critical speeds, whirl and whip peaks).

    The rule: a computed speed is a peak when its amplitude is a local maximum whose *prominence* is at least
    ``rel_prominence`` times its own amplitude. The prominence (``scipy.signal.find_peaks``) is how far the peak
    rises above the higher of the two lowest points separating it from higher ground on either side; a
    relative threshold keeps a small resonance on a low baseline and drops the ripple on a large whip response
    (a chaotic whip varies by a few per cent from speed to speed). The default 0.1 keeps a peak that stands 10 %
    above its surroundings. A peak at the first or last speed is not one (its other side is not computed). NaN
    amplitudes (failed speeds) split the curve: no peak is found across them.

    Parameters
    ----------
    speeds_rpm
        Strictly increasing speeds (rev/min).
    amplitude
        One amplitude per speed (any unit), e.g. :meth:`rotorlib.sweeps.Sweep.peak_to_peak`.
    rel_prominence
        Threshold in (0, 1].

    Returns
    -------
    ndarray
        The peak speeds (rev/min), ascending.

    Examples
    --------
    A damped resonance at 1,700 rev/min with a 3 % ripple on a growing baseline beyond 4,000 rev/min:

    >>> s = np.arange(600.0, 8001.0, 100.0)
    >>> r = s / 1700
    >>> a = r**2 / np.hypot(1 - r**2, 0.1 * r) + np.where(s > 4000, 0.001 * s * (1 + 0.03 * np.sin(s)), 0)
    >>> response_peaks(s, a).tolist()
    [1700.0]
    """
    from scipy.signal import find_peaks

    where = "response_peaks"
    s = _speeds(speeds_rpm, None, where)
    a = np.asarray(amplitude, dtype=float)
    if a.shape != s.shape:
        raise InputError(f"{where}: {a.size} amplitudes for {s.size} speeds: allowed: one per speed")
    if not (isinstance(rel_prominence, int | float) and 0 < rel_prominence <= 1):
        raise InputError(f"{where}: rel_prominence = {rel_prominence!r}: allowed: a fraction in (0, 1]")
    peaks: list[float] = []
    finite = np.isfinite(a)
    k = 0
    while k < len(a):  # each run of finite amplitudes separately
        if not finite[k]:
            k += 1
            continue
        j = k
        while j + 1 < len(a) and finite[j + 1]:
            j += 1
        seg = a[k : j + 1]
        idx, props = find_peaks(seg, prominence=0)
        peaks += [float(s[k + i]) for i, p in zip(idx, props["prominences"], strict=True)
                  if p >= rel_prominence * abs(seg[i])]
        k = j + 1
    return np.array(peaks)
