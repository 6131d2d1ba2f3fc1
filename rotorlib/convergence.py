"""Step-count convergence of what a sweep reports (issue #3: the default steps per revolution).

Two integrations of a whirling or whipping rotor drift apart point by point, whatever their accuracy: the motion
is not periodic, and near an unstable equilibrium any difference grows. What the paper's results are built from is
the steady state at each speed, as a sweep measures it over its recorded revolutions:

* the peak-to-peak amplitude of the journal in x and y (the amplitude-frequency curves, Figs. 12, 15a);
* the dominant subsynchronous line, its frequency and amplitude (the cascades, Figs. 7, 15b);
* the regime, its kind and category (Table 5).

:func:`step_study` runs the same sweep (same speeds, start, discarded and recorded revolutions) at each step count
and at a finer reference, and :class:`StepStudy` compares them speed by speed.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .cache import memoize
from .description import Rotor
from .errors import InputError
from .regimes import Regime
from .settings import PROTOCOL
from .sweeps import sweep
from .units import rpm_to_hz

__all__ = ["StepStudy", "step_study"]


@dataclass
class StepStudy:
    """Steady-state quantities of one set of speeds at several step counts and at a reference.

    Attributes
    ----------
    speeds_rpm : ndarray
    steps : tuple of int
        The step counts compared, ascending.
    reference_steps : int
        The finer step count everything is compared with.
    revolutions, discard : int
        Recorded and discarded revolutions of every run.
    dofs : tuple of str
        The journal's x and y DOFs.
    peak_to_peak : dict
        Step count -> ``(n_speeds, 2)`` peak-to-peak amplitudes in x and y (m); NaN where a speed failed.
    regimes : dict
        Step count -> list of :class:`~rotorlib.regimes.Regime` of the journal orbit (None where a speed failed).
    newton_mean : dict
        Step count -> mean Newton iterations per step at each speed.
    errors : dict
        Step count -> {speed: message} of the failed speeds.
    """

    speeds_rpm: np.ndarray
    steps: tuple[int, ...]
    reference_steps: int
    revolutions: int
    discard: int
    dofs: tuple[str, str]
    peak_to_peak: dict[int, np.ndarray]
    regimes: dict[int, list[Regime | None]]
    newton_mean: dict[int, np.ndarray]
    errors: dict[int, dict[float, str]]

    @property
    def resolution_hz(self) -> np.ndarray:
        """Bin spacing of each speed's spectrum, ``fr / revolutions`` (Hz): what a frequency can be told apart by."""
        return rpm_to_hz(self.speeds_rpm) / self.revolutions

    def _check(self, steps: int) -> None:
        if steps not in self.peak_to_peak:
            raise InputError(f"StepStudy: steps = {steps!r} was not run: allowed: one of "
                             f"{[*self.steps, self.reference_steps]}")

    def _sub(self, steps: int, what: str) -> np.ndarray:
        self._check(steps)
        return np.array([np.nan if r is None or getattr(r, what) is None else float(getattr(r, what))
                         for r in self.regimes[steps]])

    def pp_error(self, steps: int) -> np.ndarray:
        """Relative peak-to-peak error at each speed, the larger of x and y: ``|pp / pp_ref - 1|``."""
        self._check(steps)
        return np.max(np.abs(self.peak_to_peak[steps] / self.peak_to_peak[self.reference_steps] - 1), axis=1)

    def sub_hz_error(self, steps: int) -> np.ndarray:
        """``|sub_hz - sub_hz_ref|`` (Hz) where both runs have a subsynchronous line, NaN elsewhere."""
        return np.abs(self._sub(steps, "sub_hz") - self._sub(self.reference_steps, "sub_hz"))

    def sub_amplitude_error(self, steps: int) -> np.ndarray:
        """Relative error of the subsynchronous line's amplitude where both runs have one, NaN elsewhere."""
        ref = self._sub(self.reference_steps, "sub_amplitude")
        return np.abs(self._sub(steps, "sub_amplitude") / ref - 1)

    def categories(self, steps: int) -> list[str | None]:
        """Regime category at each speed (None where the speed failed)."""
        self._check(steps)
        return [None if r is None else r.category for r in self.regimes[steps]]

    def kinds(self, steps: int) -> list[str | None]:
        """Motion kind at each speed (None where the speed failed)."""
        self._check(steps)
        return [None if r is None else r.kind for r in self.regimes[steps]]

    def same_category(self, steps: int) -> np.ndarray:
        """True where the category equals the reference's (False where either run failed)."""
        a, b = self.categories(steps), self.categories(self.reference_steps)
        return np.array([x is not None and x == y for x, y in zip(a, b, strict=True)])

    def worst(self, steps: int, mask: np.ndarray | None = None) -> dict[str, float]:
        """Worst differences to the reference over the speeds in ``mask`` (default all).

        Returns a dict with ``pp`` (relative), ``sub_hz`` (Hz), ``sub_hz_bins`` (over the resolution),
        ``sub_amplitude`` (relative), ``categories_differing`` (count) and ``newton_mean`` (largest).
        Quantities no speed has (e.g. no subsynchronous line) are NaN.
        """
        keep = np.ones(self.speeds_rpm.size, bool) if mask is None else np.asarray(mask, bool)

        def top(a: np.ndarray) -> float:
            a = a[keep]
            a = a[np.isfinite(a)]
            return float(a.max()) if a.size else float("nan")

        return {
            "pp": top(self.pp_error(steps)),
            "sub_hz": top(self.sub_hz_error(steps)),
            "sub_hz_bins": top(self.sub_hz_error(steps) / self.resolution_hz),
            "sub_amplitude": top(self.sub_amplitude_error(steps)),
            "categories_differing": int(np.sum(~self.same_category(steps)[keep])),
            "newton_mean": top(self.newton_mean[steps]),
        }

    def format_table(self, clearance: float | None = None) -> str:
        """Plain-text table: one block per speed, one line per step count (the reference last).

        Amplitudes are in units of ``clearance`` when given (m otherwise); errors in % of the reference.

        Examples
        --------
        >>> s = StepStudy(np.array([2000.0]), (64,), 128, 100, 200, ("x5", "y5"),
        ...               {64: np.array([[1.0, 2.0]]), 128: np.array([[1.0, 2.02]])}, {64: [None], 128: [None]},
        ...               {64: np.array([3.0]), 128: np.array([2.5])}, {64: {}, 128: {}})
        >>> print(s.format_table())
        rev/min  steps  pp x       pp y       pp err %  category  kind  sub Hz  sub amp  Hz err  amp err %  Newton
           2000     64  1.000e+00  2.000e+00  0.990     failed    -     -       -        -       -          3.00
                   128  1.000e+00  2.020e+00  ref       failed    -     -       -        ref     ref        2.50
        """
        unit = 1.0 if clearance is None else clearance
        head = ("rev/min", "steps", "pp x", "pp y", "pp err %", "category", "kind", "sub Hz", "sub amp",
                "Hz err", "amp err %", "Newton")
        rows = []
        for i, s in enumerate(self.speeds_rpm):
            for k, n in enumerate((*self.steps, self.reference_steps)):
                ref = n == self.reference_steps
                r = self.regimes[n][i]
                pp = self.peak_to_peak[n][i] / unit
                sub = None if r is None else r.sub_hz
                amp = None if r is None else r.sub_amplitude
                e_hz, e_amp = self.sub_hz_error(n)[i], self.sub_amplitude_error(n)[i]
                rows.append((
                    f"{s:.0f}" if k == 0 else "",
                    f"{n}",
                    f"{pp[0]:.4f}" if clearance is not None else f"{pp[0]:.3e}",
                    f"{pp[1]:.4f}" if clearance is not None else f"{pp[1]:.3e}",
                    "ref" if ref else f"{100 * self.pp_error(n)[i]:.3f}",
                    "failed" if r is None else r.category,
                    "-" if r is None else r.kind,
                    "-" if sub is None else f"{sub:.3f}",
                    "-" if amp is None else (f"{amp / unit:.4f}" if clearance is not None else f"{amp:.3e}"),
                    "ref" if ref else ("-" if not np.isfinite(e_hz) else f"{e_hz:.1e}"),
                    "ref" if ref else ("-" if not np.isfinite(e_amp) else f"{100 * e_amp:.2f}"),
                    f"{self.newton_mean[n][i]:.2f}",
                ))
        widths = [max(len(head[j]), *(len(r[j]) for r in rows)) for j in range(len(head))]
        right = {0, 1}

        def line(cells: Sequence[str]) -> str:
            return "  ".join(c.rjust(w) if j in right else c.ljust(w)
                             for j, (c, w) in enumerate(zip(cells, widths, strict=True))).rstrip()

        return "\n".join([line(head)] + [line(r) for r in rows])


def step_study(
    rotor: Rotor,
    speeds_rpm: Sequence[float] | np.ndarray,
    steps: Sequence[int] = (32, 64, 128, 256, 512),
    reference_steps: int = 1024,
    *,
    model: str = "lmm",
    revolutions: int = PROTOCOL.revolutions,
    discard: int = PROTOCOL.discard,
    node: int | None = None,
    cache: bool = False,
) -> StepStudy:
    """Run one sweep per step count and a reference sweep, and keep the steady-state quantities of each.

    Every run is :func:`rotorlib.sweeps.sweep` with the same inputs but ``steps_per_rev`` (each speed starts from
    its static equilibrium, discards ``discard`` revolutions and records ``revolutions``). Only the x and y of one
    journal are recorded.

    Parameters
    ----------
    rotor
        The description (its journal is the oil film), its unbalances as given (the paper's loading conditions:
        :func:`rotorlib.paper.rig.loading_condition`).
    speeds_rpm
        The speeds (rev/min).
    steps
        Step counts per revolution to judge.
    reference_steps
        The finer step count they are compared with (larger than every one of ``steps``).
    model, revolutions, discard
        As in :func:`rotorlib.sweeps.sweep` (``revolutions`` >= 24: the regime classifier needs them).
    node
        The journal whose orbit is judged: the node of one of the rotor's oil films (default: the only one).
    cache
        Keep the study (its reduced results, not the records) on disk with :func:`rotorlib.cache.memoize`, keyed
        by every argument and the source of this module and what it imports; the sweeps themselves are never
        cached (their records are large and used once).

    Returns
    -------
    StepStudy

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> st = step_study(load_rotor("data/rig.toml"), [2000.0], steps=(32,), reference_steps=64, revolutions=24,
    ...                 discard=48)
    >>> st.categories(32), st.categories(64), bool(st.pp_error(32)[0] < 0.05)
    (['synchronous'], ['synchronous'], True)
    """
    steps = tuple(sorted(int(n) for n in steps))
    if not steps:
        raise InputError("step_study: steps is empty: allowed: one or more step counts per revolution")
    if len(set(steps)) != len(steps):
        raise InputError(f"step_study: steps = {steps} repeats a step count: allowed: distinct step counts")
    if not isinstance(reference_steps, int | np.integer) or reference_steps <= steps[-1]:
        raise InputError(f"step_study: reference_steps = {reference_steps!r}: allowed: an integer larger than "
                         f"every compared step count (here > {steps[-1]})")
    speeds = np.atleast_1d(np.asarray(speeds_rpm, dtype=float))
    films = [b.node for b in rotor.journals]
    if not films:
        raise InputError(f"{rotor.name}: step_study needs a rotor with a journal bearing")
    if node is None and len(films) > 1:
        raise InputError(f"step_study: {rotor.name} has {len(films)} oil films (nodes {films}): allowed: node = one "
                         "of them")
    if node is not None and node not in films:
        raise InputError(f"step_study: node = {node!r}: allowed: the node of an oil film, one of {films}")
    j = films[0] if node is None else int(node)
    dofs = (f"x{j}", f"y{j}")

    def run() -> StepStudy:
        pp, regs, newton, errors = {}, {}, {}, {}
        for n in (*steps, int(reference_steps)):
            s = sweep(rotor, speeds, model=model, revolutions=revolutions, discard=discard,
                      steps_per_rev=n, dofs=dofs, cache=False, progress=False)
            pp[n] = np.stack([s.peak_to_peak(d) for d in dofs], axis=1)
            regs[n] = s.regimes(j)
            newton[n] = s.newton_mean
            errors[n] = dict(s.errors)
        return StepStudy(speeds, steps, int(reference_steps), int(revolutions), int(discard), dofs, pp, regs,
                         newton, errors)

    inputs = {"rotor": rotor.to_dict(), "speeds_rpm": speeds.tolist(), "steps": list(steps),
              "reference_steps": int(reference_steps), "model": model,
              "revolutions": int(revolutions), "discard": int(discard), "node": j}
    return memoize("step_study", inputs, run, depends=__name__, cache=cache)
