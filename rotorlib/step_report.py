"""Reports on step-count studies (:mod:`rotorlib.convergence`): tables, the record window's own spread, the choice.

:func:`rotorlib.convergence.step_study` runs a sweep at several step counts and at a finer reference. Here:

* :func:`record_window_change`: how much the reference's own peak-to-peak moves when the record starts later, the
  size below which a step-count error cannot change what a figure shows;
* :func:`format_step_table`: one block per speed, one line per step count, errors against the reference;
* :func:`choose_steps`: the worst errors per step count over several studies and the smallest count meeting the
  criteria (peak-to-peak within 1 %, dominant subsynchronous frequency within one spectral bin, same regime
  category, at most 4 Newton iterations per step);
* :func:`format_grid_study`: the category comparison over a speed grid, settled speeds apart from chaotic ones, and
  the speeds whose category differs run again with a longer transient.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from . import checks
from .convergence import StepStudy, step_study
from .description import Rotor
from .errors import InputError
from .sweeps import sweep

__all__ = ["StepChoice", "choose_steps", "format_grid_study", "format_step_table", "record_window_change"]


def _bins(v: float) -> str:
    """An error in spectral bins: ``-`` where there is none, ``<0.01`` below the printed digits."""
    return "-" if not np.isfinite(v) else ("<0.01" if v < 0.01 else f"{v:.2f}")


def _pct(v: float, digits: int = 2) -> str:
    """A percentage to ``digits`` decimals: ``-`` where there is none, ``<0.01`` (etc.) below the printed digits."""
    if not np.isfinite(v):
        return "-"
    return f"<{10.0**-digits:.{digits}f}" if v < 10.0**-digits else f"{v:.{digits}f}"


def _study(study: object, where: str) -> StepStudy:
    if not isinstance(study, StepStudy):
        raise InputError(f"{where}: study is a {type(study).__name__}: allowed: a StepStudy (step_study)")
    return study


def record_window_change(rotor: Rotor, study: StepStudy, *, later: int = 100, model: str = "lmm") -> np.ndarray:
    """Relative change of the reference's peak-to-peak (larger of x, y) when the record starts ``later`` revolutions
    later, at each speed of the study.

    The sweep is the study's reference run (its steps, recorded revolutions, DOFs) with ``discard + later``
    discarded revolutions; ``rotor`` and ``model`` must be the study's.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> from rotorlib.convergence import step_study
    >>> rig = load_rotor("data/rig.toml")  # the rig file is loading condition 1
    >>> st = step_study(rig, [4000.0], (64,), 128, revolutions=24)
    >>> float(record_window_change(rig, st, later=50)[0]) < 1e-3   # settled: the window does not matter
    True
    """
    where = "record_window_change"
    st = _study(study, where)
    later = checks.positive_int(later, where, "later")
    sw = sweep(rotor, st.speeds_rpm, model=model, revolutions=st.revolutions,
               discard=st.discard + later, steps_per_rev=st.reference_steps, dofs=st.dofs, cache=False,
               progress=False)
    pp = np.stack([sw.peak_to_peak(d) for d in st.dofs], axis=1)
    return np.max(np.abs(pp / st.peak_to_peak[st.reference_steps] - 1), axis=1)


def format_step_table(study: StepStudy, clearance: float, window: Sequence[float] | np.ndarray | None = None) -> str:
    """The study as a table: per speed the reference's regime, peak-to-peak (over ``clearance``) and window change;
    per step count the peak-to-peak error, the subsynchronous line's frequency error in bins and amplitude error,
    whether the category agrees, and the mean Newton iterations.

    ``window`` is :func:`record_window_change` (relative, printed in %); None prints ``-``.

    Examples
    --------
    >>> st = StepStudy(np.array([2000.0]), (64,), 128, 100, 200, ("x5", "y5"),
    ...                {64: np.array([[1.0, 2.0]]), 128: np.array([[1.0, 2.02]])}, {64: [None], 128: [None]},
    ...                {64: np.array([3.0]), 128: np.array([2.5])}, {64: {}, 128: {}})
    >>> print(format_step_table(st, 1.0).splitlines()[1].split())
    ['2000', 'failed', '2.02', '-', '|', '64', '0.99', '-', '-', 'NO', '3.0']
    """
    st = _study(study, "format_step_table")
    ref = st.reference_steps
    win = np.full(st.speeds_rpm.size, np.nan) if window is None else np.asarray(window, dtype=float)
    lines = [f"{'rev/min':>7s}  {'reference regime':<36s} {'pp/c':>5s} {'window %':>8s} | {'steps':>5s} "
             f"{'pp err %':>8s} {'sub Hz err/bin':>14s} {'sub amp err %':>13s} {'same cat.':>9s} {'Newton':>6s}"]
    for i, spd in enumerate(st.speeds_rpm):
        r = st.regimes[ref][i]
        desc = "failed" if r is None else (f"{r.category}, {r.kind}"
                                           + (f", sub {r.sub_hz:.2f} Hz" if r.sub_hz is not None else ""))
        for k, n in enumerate(st.steps):
            head = (f"{spd:7.0f}  {desc:<36s} {st.peak_to_peak[ref][i].max() / clearance:5.2f} "
                    f"{_pct(100 * win[i]):>8s}") if k == 0 else " " * 61
            lines.append(f"{head} | {n:5d} {_pct(100 * st.pp_error(n)[i]):>8s} "
                         f"{_bins(st.sub_hz_error(n)[i] / st.resolution_hz[i]):>14s} "
                         f"{_pct(100 * st.sub_amplitude_error(n)[i], 1):>13s} "
                         f"{'yes' if st.same_category(n)[i] else 'NO':>9s} {st.newton_mean[n][i]:6.1f}")
    return "\n".join(lines)


@dataclass
class StepChoice:
    """The worst errors of each step count over several studies, and which counts meet the criteria.

    Attributes
    ----------
    steps : tuple of int
    worst : dict
        Step count -> the largest of :meth:`StepStudy.worst` over the studies, per key (``pp``, ``sub_hz_bins``,
        ``sub_amplitude``, ``newton_mean``, ...).
    passes : dict
        Step count -> whether it meets every criterion at every speed of every study.
    """

    steps: tuple[int, ...]
    worst: dict[int, dict[str, float]]
    passes: dict[int, bool]

    @property
    def chosen(self) -> int | None:
        """The smallest step count meeting every criterion (None if none does)."""
        ok = [n for n in self.steps if self.passes[n]]
        return min(ok) if ok else None

    def format(self) -> str:
        """One line per step count: its worst errors and whether it meets the criteria."""
        return "\n".join(
            f"{n:4d} steps: worst pp {100 * w['pp']:5.2f} %, sub frequency {_bins(w['sub_hz_bins']):>5s} bins, "
            f"sub amplitude {100 * w['sub_amplitude']:4.1f} %, Newton {w['newton_mean']:3.1f} -> "
            f"{'meets' if self.passes[n] else 'fails'}" for n, w in self.worst.items())


def choose_steps(studies: Sequence[StepStudy], *, pp: float = 0.01, sub_hz_bins: float = 1.0,
                 newton_mean: float = 4.0) -> StepChoice:
    """Judge the step counts the studies share: relative peak-to-peak error below ``pp``, subsynchronous frequency
    error below ``sub_hz_bins`` spectral bins, mean Newton iterations at most ``newton_mean``, same category as the
    reference at every speed.

    Examples
    --------
    >>> def study(e):
    ...     return StepStudy(np.array([2000.0]), (64,), 128, 100, 200, ("x5", "y5"),
    ...                      {64: np.array([[1.0, 1.0 + e]]), 128: np.array([[1.0, 1.0]])}, {64: [None], 128: [None]},
    ...                      {64: np.array([3.0]), 128: np.array([2.5])}, {64: {}, 128: {}})
    >>> c = choose_steps([study(0.001), study(0.02)])
    >>> round(c.worst[64]["pp"], 6), c.passes[64], c.chosen     # 2 % off, and no category to agree with
    (0.02, False, None)
    """
    sts = [_study(s, "choose_steps") for s in studies]
    if not sts:
        raise InputError("choose_steps: no study: allowed: one or more StepStudy (step_study)")
    steps = tuple(n for n in sts[0].steps if all(n in s.steps for s in sts))
    worst, passes = {}, {}
    for n in steps:
        ws = [s.worst(n) for s in sts]
        worst[n] = {k: max(w[k] for w in ws) for k in ws[0]}
        passes[n] = bool(worst[n]["pp"] < pp and worst[n]["sub_hz_bins"] < sub_hz_bins
                         and worst[n]["newton_mean"] <= newton_mean and all(s.same_category(n).all() for s in sts))
    return StepChoice(steps, worst, passes)


def format_grid_study(rotor: Rotor, study: StepStudy, *, rerun_discard: int = 1000) -> str:
    """The category comparison of a study over a speed grid, settled speeds apart from chaotic ones.

    Per step count: the worst errors at the settled speeds (not chaotic at the reference), the speeds whose category
    differs there, and how many of those agree when run again with ``rerun_discard`` discarded revolutions (near a
    bifurcation a transient decays slowly and a classification made before it has died out can flip).
    ``rotor`` must be the study's.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> from rotorlib.convergence import step_study
    >>> rig = load_rotor("data/rig.toml")  # the rig file is loading condition 1
    >>> st = step_study(rig, [4000.0], (64,), 128, revolutions=24)
    >>> head, line = format_grid_study(rig, st).splitlines()
    >>> head, line.split("; ")[1:]
    ('0 chaotic speeds at 128 steps', ['category differs at 0 of 1', 'at 0 of 0 chaotic speeds'])
    """
    st = _study(study, "format_grid_study")
    ref = st.reference_steps
    chaotic = np.array([k == "chaotic" for k in st.kinds(ref)])
    lines = [f"{chaotic.sum()} chaotic speeds at {ref} steps"]
    for n in st.steps:
        w = st.worst(n, ~chaotic)
        same = st.same_category(n)
        diff = st.speeds_rpm[~same & ~chaotic]
        lines.append(f"  {n:4d} steps, settled speeds: worst pp {_pct(100 * w['pp'])} %, sub frequency "
                     f"{_bins(w['sub_hz_bins'])} bins, sub amplitude {_pct(100 * w['sub_amplitude'], 1)} %; "
                     f"category differs at {diff.size} of {(~chaotic).sum()}"
                     + (f" ({', '.join(f'{s:.0f}' for s in diff)} rev/min)" if diff.size else "")
                     + f"; at {np.sum(~same & chaotic)} of {chaotic.sum()} chaotic speeds")
        if diff.size:
            again = step_study(rotor, diff, (n,), ref, revolutions=st.revolutions,
                               discard=rerun_discard)
            lines.append(f"        with {rerun_discard} discarded revolutions the categories agree at "
                         f"{again.same_category(n).sum()} of {diff.size}")
    return "\n".join(lines)
