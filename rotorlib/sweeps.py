"""Speed sweeps: many constant-speed runs integrated together, kept as one labelled, cached result.

Each speed starts from its own static equilibrium (our choice: the paper states no initial state), runs
``discard`` revolutions of transient and records ``revolutions`` more, so the speeds are independent of each other
and of their order. The result, a :class:`Sweep`, holds the journal and disc histories (speed x sample x DOF) with
every input as metadata; it is cached on disk under a hash of those inputs and of the code that computes it (this
module and the rotorlib modules it imports: :func:`rotorlib.cache.source_key`), so a changed input or a changed
solver never returns a stale result.

Naming the motion (:meth:`Sweep.regimes`) needs reference frequencies, chosen by ``references``:

* ``"modes"``: the rotor's own modes at each running speed (:func:`rotorlib.modal.mode_references`: the damped
  natural frequencies of the rotor with every oil film linearised at that speed's static equilibrium,
  forward/backward tagged, any number of them). Each non-synchronous line is named by the nearest mode of its
  whirl sense ("mode 1 FW"), and a line that decays over the record is a ``"decaying"`` transient, never a whirl
  (:func:`rotorlib.regimes.classify`).
* ``"at-rest"``: the paper's fn1 and fn2, the first two natural frequencies at rest with every film replaced by the
  linear stand-in its description gives (:func:`rotorlib.modal.reference_frequencies`), and the paper's
  categories ``fn1``, ``fn2``, ``fn1+fn2``, ``other`` (Table 5).
* ``"auto"`` (the default), an explicit rule: ``"at-rest"`` for a rotor with **one** oil film whose description
  gives its spring stand-in (``data/rig.toml`` and ``data/case2_muszynska.toml``: the paper's own convention, Sect.
  4, fn1 and fn2 of the rotor with the right bearing as a spring, so that every regime table, landmark and Table 5
  comparison of the notebooks keeps its categories); ``"modes"`` for every other rotor (several films, or a film
  without a stand-in). Either can be asked for explicitly (``references=``) on any rotor that allows it. On the rig
  the two disagree: with its film linearised, the first mode splits into two forward modes (25.5 and 27.5 Hz at
  6,000 rev/min) and the first loading condition's whip at 27.7 Hz is nearest the second; the second loading
  condition's second-mode lines at 12,000-13,000 rev/min keep only 0.46-0.70 of their amplitude from one half of
  the record to the other and are ``"decaying"`` where Table 5 names fn2 (tests/test_any_rotor_sweeps.py). That is
  why the rule keeps the paper's rotors on the paper's references.
"""

from __future__ import annotations

import dataclasses
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from . import checks
from .cache import atomic_save_npz, cache_path, enabled, input_key, memoize, read_entry, source_key, write_entry
from .description import Rotor
from .errors import InputError
from .modal import ModeReferences, mode_references, reference_frequencies
from .model import build_model
from .newmark import CONTACT_ECCENTRICITY, OFFSET, NewmarkScheme, _check_common, _initial_states, integrate_batch
from .record import CascadeRows, SpeedRecord, default_dof, reference_pair, sweep_cascade_rows
from .regime_tables import RegimeRow, regime_table
from .regimes import Regime, classify
from .settings import PROTOCOL
from .signal import Cascade, cascade, peak_to_peak
from .units import rpm_to_rad_s

__all__ = ["MIN_REVOLUTIONS", "REFERENCES", "Sweep", "sweep"]

# Spectra and Poincare sections need this many recorded revolutions: a resolution of fr/16 still separates
# half-speed whirl (0.42-0.5 fr) from fr by 8 bins, and 16 Poincare points test a period up to 5 (the classifier
# needs 3 points per class; Sweep.regimes lowers its n_max to revolutions // 3 when the record is short).
MIN_REVOLUTIONS = 16
# what Sweep.regimes names lines by (module docstring)
REFERENCES = ("auto", "modes", "at-rest")


@dataclass
class Sweep:
    """Result of :func:`sweep`.

    Attributes
    ----------
    speeds_rpm : ndarray
    dofs : tuple of str
        Recorded DOF labels (description nodes), e.g. ``("x5", "y5", "x4", "y4")``.
    q : ndarray
        ``(n_speeds, n_samples, n_dofs)`` displacements (m). Rows of failed speeds hold NaN after the failure.
    steps_per_rev, revolutions, discard : int
        Sampling: sample r of speed i is at ``t = 2 pi (discard + r / steps_per_rev) / Omega_i``.
    status : ndarray of int
        0 ok, 1 contact, 2 Newton failure, 3 non-finite (see :attr:`errors`).
    errors : dict
        Speed (rev/min) -> one-line message, for each failed speed.
    newton_mean : ndarray
        Mean Newton iterations per step, per speed.
    inputs : dict
        Every input that affects the result (the cache key hashes it), the code among them: ``"code"`` is
        :func:`rotorlib.cache.source_key` of this module.
    fn_ref_hz : tuple of float
        First and second natural frequencies of the rotor with every film as its spring stand-in, at rest (the
        paper's fn1 and fn2, 28.6 and 105 Hz for the rig): the references of ``references="at-rest"`` naming
        (:meth:`regimes`); NaN when a film has no stand-in.
    from_cache, stored : bool
        Read from the sweep cache; kept in it (read from or written to it). The analyses of a stored sweep
        (:meth:`regimes`, :func:`rotorlib.growth.mode_growth_rates`) are kept on disk too
        (:func:`rotorlib.cache.memoize`, keyed by :meth:`memo_inputs` and the source of the analysis): a stored
        sweep's arrays are its record and must not be changed in place.
    """

    speeds_rpm: np.ndarray
    dofs: tuple[str, ...]
    q: np.ndarray
    steps_per_rev: int
    revolutions: int
    discard: int
    status: np.ndarray
    errors: dict[float, str]
    newton_mean: np.ndarray
    inputs: dict[str, Any] = field(repr=False)
    fn_ref_hz: tuple[float, float] = (float("nan"), float("nan"))
    from_cache: bool = False
    stored: bool = False

    @property
    def ok(self) -> np.ndarray:
        """Mask of the speeds that ran to the end."""
        return self.status == 0

    def signal(self, dof: str) -> np.ndarray:
        """``(n_speeds, n_samples)`` history of one DOF (m)."""
        if not isinstance(dof, str) or dof not in self.dofs:
            raise InputError(f"DOF {dof!r} was not recorded: allowed: {', '.join(self.dofs)}")
        return self.q[:, :, self.dofs.index(dof)]

    def time(self, i: int) -> np.ndarray:
        """Time of each sample of speed ``i`` (s)."""
        i = checks.positive_int(i, "Sweep.time", "i", low=0)
        if i >= len(self.speeds_rpm):
            raise InputError(f"Sweep.time: i = {i}: allowed: a speed index 0..{len(self.speeds_rpm) - 1}")
        omega = rpm_to_rad_s(self.speeds_rpm[i])
        return 2 * np.pi * (self.discard + np.arange(self.q.shape[1]) / self.steps_per_rev) / omega

    def index(self, speed_rpm: float) -> int:
        """Index of the swept speed nearest ``speed_rpm``."""
        speed_rpm = checks.speed_rpm(speed_rpm, "Sweep.index", zero=True)
        return int(np.argmin(np.abs(self.speeds_rpm - speed_rpm)))

    def _films(self) -> list[dict[str, Any]]:
        """The oil films of the recorded rotor (``Rotor.to_dict`` form; a record of the one-journal layout too)."""
        rotor = self.inputs.get("rotor", {})
        if "journals" in rotor:
            return list(rotor["journals"] or [])
        return [] if rotor.get("journal") is None else [rotor["journal"]]

    @property
    def journal_nodes(self) -> tuple[int, ...]:
        """Description nodes of every oil-film bearing, in the description's order.

        Examples
        --------
        >>> from rotorlib.examples import example_sweep
        >>> example_sweep().journal_nodes
        (5,)
        """
        return tuple(int(j["node"]) for j in self._films())

    @property
    def journal_node(self) -> int:
        """Description node of the journal bearing, for a rotor with one oil film (else see :attr:`journal_nodes`)."""
        nodes = self.journal_nodes
        if len(nodes) != 1:
            raise InputError(f"Sweep.journal_node: the rotor has {len(nodes)} oil films (nodes {list(nodes)}): "
                             "allowed: a rotor with one; use Sweep.journal_nodes and name the node")
        return nodes[0]

    @property
    def default_dof(self) -> str:
        """The DOF an analysis takes when none is named: the journal's y for a rotor with one oil film, else the
        first recorded y, else the first DOF (:func:`rotorlib.record.default_dof`).

        Examples
        --------
        >>> from rotorlib.examples import example_sweep
        >>> example_sweep().default_dof
        'y5'
        """
        nodes = self.journal_nodes
        return default_dof(self.dofs, nodes[0] if len(nodes) == 1 else None)

    def clearance_at(self, node: int | None = None) -> float:
        """Radial clearance (m) of the film at ``node`` (default: the only film); the smallest film's elsewhere.

        Displacements are compared with a clearance (contact, round-off floors); at a node without a film the
        tightest film is the scale.
        """
        films = self._films()
        if not films:
            raise InputError("Sweep.clearance_at: the recorded rotor has no oil film: allowed: a sweep of a rotor "
                             "with a journal bearing")
        n = self.journal_node if node is None else int(node)
        at = [float(j["clearance"]) for j in films if int(j["node"]) == n]
        return at[0] if at else min(float(j["clearance"]) for j in films)

    def _check_node(self, node: Any, where: str) -> None:
        """A node whose x and y were recorded, or None (the journal)."""
        recorded = sorted({int(d[1:]) for d in self.dofs if d[0] in "xy" and d[1:].isdigit()})
        if node is not None and (isinstance(node, bool) or not isinstance(node, int | np.integer)
                                 or f"x{node}" not in self.dofs or f"y{node}" not in self.dofs):
            raise InputError(f"{where}: node = {node!r}: allowed: None (the journal, for one oil film) or a node "
                             f"whose x and y were recorded: {recorded}")

    def _xy(self, node: int | None) -> tuple[str, str]:
        n = self.journal_node if node is None else node
        return f"x{n}", f"y{n}"

    def cascade(self, dof: str | None = None, **kwargs: Any) -> Cascade:
        """Amplitude spectra of one DOF at every speed on a common grid (:func:`rotorlib.signal.cascade`).

        Default DOF: the journal's y (the paper's Figs. 7, 8, 15). Failed speeds are left out.
        """
        checks.keywords(kwargs, cascade, "Sweep.cascade", taken=("signals", "speeds_rpm", "samples_per_rev"))
        dof = dof or self._xy(None)[1]
        ok = self.ok
        return cascade(self.signal(dof)[ok], self.speeds_rpm[ok], self.steps_per_rev, **kwargs)

    def peak_to_peak(self, dof: str | None = None) -> np.ndarray:
        """Peak-to-peak amplitude (m) of one DOF at each speed (the paper's P-P amplitude-frequency response).

        Failed speeds give NaN; :attr:`errors` says why.
        """
        dof = dof or self._xy(None)[1]
        return np.where(self.ok, peak_to_peak(np.nan_to_num(self.signal(dof))), np.nan)

    def record(self, speed_rpm: float) -> SpeedRecord:
        """One swept speed that ran to the end, as a :class:`~rotorlib.record.SpeedRecord` (its analyses cached).

        ``speed_rpm`` must be a swept speed (to 1e-6 relative). The record carries the journal and its clearance
        for a rotor with one oil film, and the sweep's ``fn_ref_hz``.

        Examples
        --------
        >>> from rotorlib.examples import example_sweep
        >>> rec = example_sweep().record(5000)
        >>> rec.speed_rpm, rec.q.shape, rec.journal_node, rec.clearance
        (5000.0, (768, 2), 5, 0.0003)
        >>> example_sweep().record(5100)  # doctest: +ELLIPSIS
        Traceback (most recent call last):
        ...
        rotorlib.errors.InputError: Sweep.record: speed 5100 rev/min is not in the sweep: allowed: one of its 6 ...
        """
        where = "Sweep.record"
        try:
            s = float(speed_rpm)
        except (TypeError, ValueError):
            s = float("nan")
        speeds = self.speeds_rpm
        if len(speeds) == 0:
            raise InputError(f"{where}: the sweep has no speeds: allowed: a sweep with at least one speed")
        i = int(np.argmin(np.abs(speeds - s))) if np.isfinite(s) else 0
        if not np.isfinite(s) or abs(speeds[i] - s) > 1e-6 * max(abs(s), 1.0):
            raise InputError(f"{where}: speed {speed_rpm!r} rev/min is not in the sweep: allowed: one of its "
                             f"{len(speeds)} speeds, {speeds.min():g} to {speeds.max():g} rev/min (nearest: "
                             f"{speeds[i]:g})")
        if not self.ok[i]:
            why = self.errors.get(float(speeds[i]), f"status {int(self.status[i])}")
            raise InputError(f"{where}: speed {speeds[i]:g} rev/min failed in the sweep ({why}): allowed: a speed "
                             "that ran to the end")
        nodes = self.journal_nodes
        node = nodes[0] if len(nodes) == 1 else None
        return SpeedRecord(float(speeds[i]), self.time(i), self.q[i], tuple(self.dofs), int(self.steps_per_rev),
                           None if node is None else self.clearance_at(node), node, self.fn_ref_hz)

    def cascade_rows(self, dof: str | None = None, *, speed_range: tuple[float, float] | None = None,
                     f_max_hz: float | None = None, df_hz: float | None = None, max_lines: int | None = None,
                     fn_ref_hz: tuple[float | None, float | None] | None = None) -> CascadeRows:
        """Spectra of one DOF over ``speed_range`` (rev/min, both ends included) on one grid, failed speeds kept as
        NaN rows (:class:`~rotorlib.record.CascadeRows`; the spectra are :func:`rotorlib.signal.cascade`'s).

        Default DOF the journal's y; ``f_max_hz`` default 1.25 times the larger of the highest fr and fn2, the
        lowest speed's Nyquist frequency at most; ``max_lines`` keeps at most that many successful speeds, evenly
        in index with the first and last (every failed speed stays, marked); ``fn_ref_hz`` default the sweep's.

        Examples
        --------
        >>> from rotorlib.examples import example_sweep
        >>> rows = example_sweep(failed_rpm=(3000,)).cascade_rows(max_lines=3)
        >>> rows.speeds_rpm.tolist(), rows.ok.tolist(), rows.n_speeds, rows.dof
        ([1000.0, 3000.0, 4000.0, 6000.0], [True, False, True, True], 6, 'y5')
        """
        where = "Sweep.cascade_rows"
        if dof is None:
            dof = self.default_dof
        elif dof not in self.dofs:
            raise InputError(f"{where}: DOF {dof!r} was not recorded: allowed: {', '.join(self.dofs)}")
        fn = reference_pair(self.fn_ref_hz if fn_ref_hz is None else fn_ref_hz, where)
        return sweep_cascade_rows(self.speeds_rpm, self.ok, self.signal(dof), self.steps_per_rev, dof, fn,
                                  speed_range=speed_range, f_max_hz=f_max_hz, df_hz=df_hz, max_lines=max_lines,
                                  where=where)

    def memo_inputs(self) -> dict[str, Any]:
        """What determines this sweep's record: its inputs and its speeds (a :meth:`select`-ed part has fewer)."""
        return {"inputs": self.inputs, "speeds_rpm": self.speeds_rpm.tolist()}

    def reference_rule(self) -> str:
        """What ``references="auto"`` means for this sweep: ``"at-rest"`` or ``"modes"`` (module docstring).

        ``"at-rest"`` for a rotor with one oil film whose description gives its spring stand-in (the paper's
        convention); ``"modes"`` otherwise.

        Examples
        --------
        >>> from rotorlib.examples import example_sweep
        >>> example_sweep().reference_rule()      # a rig-like record: one film, fn1 and fn2 at rest
        'at-rest'
        """
        films = self._films()
        # a record of the one-journal layout (no "spring" key) was always named at rest: keep it so
        paper = len(films) == 1 and films[0].get("spring", True) is not None
        return "at-rest" if paper and all(np.isfinite(self.fn_ref_hz)) else "modes"

    def mode_references(self, n_modes: int = 8, *, cache: bool = True) -> ModeReferences:
        """The recorded rotor's modes at each swept speed, films linearised there
        (:func:`rotorlib.modal.mode_references`)."""
        from .description import rotor_from_plain

        if self.inputs.get("model") not in ("lmm", "fem"):
            raise InputError(f"Sweep.mode_references: the sweep records no rotor model (model = "
                             f"{self.inputs.get('model')!r}): allowed: a sweep made by rotorlib.sweep, or pass "
                             "references=ModeReferences(...) to Sweep.regimes")
        return mode_references(rotor_from_plain(self.inputs["rotor"]), self.speeds_rpm, self.inputs["model"],
                               n_modes, cache=cache)

    def _references(self, references: Any) -> ModeReferences | None:
        """None for the paper's at-rest references, else the modes at each speed."""
        if isinstance(references, ModeReferences):
            if references.speeds_rpm.shape != self.speeds_rpm.shape or not np.allclose(
                    references.speeds_rpm, self.speeds_rpm, rtol=1e-9, atol=0):
                raise InputError(f"Sweep.regimes: references for {references.speeds_rpm.size} speeds "
                                 f"({references.speeds_rpm[:3].tolist()}...): allowed: ModeReferences of this "
                                 "sweep's speeds (Sweep.mode_references)")
            return references
        if not (isinstance(references, str) and references in REFERENCES):
            raise InputError(f"Sweep.regimes: references = {references!r:.60}: allowed: one of {', '.join(REFERENCES)} "
                             "or a ModeReferences (rotorlib.modal.mode_references)")
        rule = self.reference_rule() if references == "auto" else references
        if rule == "at-rest":
            if not all(np.isfinite(self.fn_ref_hz)):
                raise InputError("Sweep.regimes: references = 'at-rest' needs a spring stand-in for every oil film "
                                 "(fn_ref_hz is NaN): allowed: 'modes' or 'auto' for this rotor")
            return None
        return self.mode_references()

    def regimes(self, node: int | None = None, *, references: str | ModeReferences = "auto", cache: bool = True,
                **kwargs: Any) -> list[Regime | None]:
        """Motion regime at each speed from the orbit of ``node`` (default the journal); None for failed speeds.

        ``references`` says what lines are named by (module docstring): ``"auto"`` (default; the rule of
        :meth:`reference_rule`), ``"modes"`` (the rotor's modes at each speed, :meth:`mode_references`; a
        :class:`ModeReferences` may be given instead) or ``"at-rest"`` (the paper's fn1 and fn2, ``fn_ref_hz``).
        Keyword arguments go to :func:`rotorlib.regimes.classify`. The longest period tested, ``n_max``, defaults
        to 8, or to ``revolutions // 3`` for a shorter record (the classifier needs three Poincare points per
        class). For a stored sweep the result is memoized on disk unless ``cache=False``.
        """
        self._check_node(node, "Sweep.regimes")
        checks.keywords(kwargs, classify, "Sweep.regimes", taken=("x", "y", "samples_per_rev", "fr", "fn1_hz",
                                                                  "fn2_hz", "modes"))
        kwargs.setdefault("n_max", min(8, self.revolutions // 3))
        fn1, fn2 = self.fn_ref_hz
        refs = self._references(references)

        def compute() -> list[Regime | None]:
            x, y = (self.signal(d) for d in self._xy(node))
            out: list[Regime | None] = []
            for i, s in enumerate(self.speeds_rpm):
                if not self.ok[i]:
                    out.append(None)
                elif refs is None:
                    out.append(classify(x[i], y[i], self.steps_per_rev, s / 60, fn1, fn2, **kwargs))
                else:
                    out.append(classify(x[i], y[i], self.steps_per_rev, s / 60, modes=refs.at(i), **kwargs))
            return out

        key = {**self.memo_inputs(), "node": node, "kwargs": kwargs,
               "references": "at-rest" if refs is None else refs.to_plain()}
        return memoize("regimes", key, compute, depends=__name__, cache=cache and self.stored)

    def regime_table(self, node: int | None = None, regimes: list[Regime | None] | None = None,
                     **kwargs: Any) -> list[RegimeRow]:
        """Rows in the form of the paper's Table 5 (:func:`rotorlib.regime_tables.regime_table`).

        A stretch of failed speeds (contact, divergence) becomes its own row of category ``"failed"``, so that no
        row spans a speed that was not computed. Pass ``regimes`` (from :meth:`regimes`) to avoid classifying
        twice.
        """
        if regimes is not None and not all(r is None or isinstance(r, Regime) for r in regimes):
            raise InputError("Sweep.regime_table: regimes: allowed: None or the list of Sweep.regimes (Regime or None "
                             "per speed)")
        regs = self.regimes(node, **kwargs) if regimes is None else regimes
        if len(regs) != len(self.speeds_rpm):
            raise InputError(f"regime_table: {len(regs)} regimes for {len(self.speeds_rpm)} speeds: allowed: one "
                             "per speed (from Sweep.regimes)")
        step = float(np.median(np.diff(self.speeds_rpm))) if len(self.speeds_rpm) > 1 else None
        rows: list[RegimeRow] = []
        i = 0
        while i < len(regs):
            j = i
            failed = regs[i] is None
            while j + 1 < len(regs) and (regs[j + 1] is None) == failed:
                j += 1
            if failed:
                rows.append(RegimeRow(float(self.speeds_rpm[i]), float(self.speeds_rpm[j]), "failed", (), (),
                                      j - i + 1, step))
            else:
                block = regime_table(self.speeds_rpm[i : j + 1], regs[i : j + 1])
                rows.extend(r._replace(step_rpm=step) for r in block)
            i = j + 1
        return rows

    def select(self, speed_min: float, speed_max: float) -> Sweep:
        """The speeds within ``[speed_min, speed_max]`` (rev/min) as a Sweep of their own (arrays are views).

        Examples
        --------
        >>> from rotorlib import load_rotor
        >>> s = sweep(load_rotor("data/rig.toml"), [2000, 3000, 4000], revolutions=16, discard=2, cache=False)
        >>> s.select(2500, 4000).speeds_rpm.tolist()
        [3000.0, 4000.0]
        """
        speed_min = checks.finite(speed_min, "Sweep.select", "speed_min", allowed="a speed in rev/min")
        speed_max = checks.finite(speed_max, "Sweep.select", "speed_max", allowed="a speed in rev/min")
        keep = (self.speeds_rpm >= speed_min) & (self.speeds_rpm <= speed_max)
        if not keep.any():
            raise InputError(f"select: no swept speed in [{speed_min}, {speed_max}] rev/min: allowed: a range "
                             f"meeting {self.speeds_rpm.min():g}..{self.speeds_rpm.max():g}")
        idx = np.flatnonzero(keep)
        sl = slice(idx[0], idx[-1] + 1)
        return dataclasses.replace(
            self, speeds_rpm=self.speeds_rpm[sl], q=self.q[sl], status=self.status[sl],
            newton_mean=self.newton_mean[sl],
            errors={k: v for k, v in self.errors.items() if speed_min <= k <= speed_max},
        )

    @property
    def clearance(self) -> float:
        """Radial clearance of the journal bearing (m), for a rotor with one oil film (else :meth:`clearance_at`)."""
        return self.clearance_at(None)

    def harmonic_amplitude(self, dof: str | None = None, order: int = 1) -> np.ndarray:
        """Amplitude (m) of the ``order`` x fr component of one DOF at each speed (NaN where a speed failed).

        The projection on ``exp(-i order tau)`` under a Hann window (coherent gain divided out): exact for a
        harmonic, and a whirl line a few bins away leaks into it by less than the window's side lobes (-31 dB),
        where an unwindowed projection would let it in through sinc side lobes (-13 dB).
        """
        order = checks.positive_int(order, "Sweep.harmonic_amplitude", "order")
        dof = dof or self._xy(None)[1]
        x = self.signal(dof)
        n = x.shape[1]
        tau = 2 * np.pi * np.arange(n) / self.steps_per_rev
        w = 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(n) / n)  # periodic Hann: whole revolutions stay exact
        xc = x - x.mean(axis=1, keepdims=True)
        a = 2 * np.abs((xc * w) @ np.exp(-1j * order * tau)) / w.sum()
        return np.where(self.ok, a, np.nan)

    def save(self, path: str | Path) -> None:
        """Write to an ``.npz`` file (atomically)."""
        if not isinstance(path, str | Path):
            raise InputError(f"Sweep.save: path = {path!r}: allowed: a file path (str or Path)")
        meta = {"inputs": self.inputs, "errors": {repr(k): v for k, v in self.errors.items()},
                "dofs": list(self.dofs), "steps_per_rev": self.steps_per_rev, "revolutions": self.revolutions,
                "discard": self.discard, "fn_ref_hz": list(self.fn_ref_hz)}
        atomic_save_npz(Path(path), speeds_rpm=self.speeds_rpm, q=self.q, status=self.status,
                        newton_mean=self.newton_mean, meta=np.array(json.dumps(meta)))

    @classmethod
    def load(cls, path: str | Path) -> Sweep:
        """Read a file written by :meth:`save`."""
        if not Path(path).is_file():
            raise InputError(f"Sweep.load: path = {str(path)!r}: no such file: allowed: a file written by Sweep.save")
        with np.load(Path(path), allow_pickle=False) as z:
            meta = json.loads(str(z["meta"]))
            return cls(
                speeds_rpm=z["speeds_rpm"], dofs=tuple(meta["dofs"]), q=z["q"],
                steps_per_rev=int(meta["steps_per_rev"]), revolutions=int(meta["revolutions"]),
                discard=int(meta["discard"]), status=z["status"],
                errors={float(k): v for k, v in meta["errors"].items()}, newton_mean=z["newton_mean"],
                inputs=meta["inputs"], fn_ref_hz=tuple(meta["fn_ref_hz"]),
            )

    @classmethod
    def merge(cls, *sweeps: Sweep) -> Sweep:
        """Sweeps that differ only in their speeds, pooled into one, in speed order, each speed once.

        For a cascade and its elaborate (finer) cascades, so that an onset between two coarse speeds is read on
        the finest grid covering it. Every input but ``speeds_rpm`` must be equal (same rotor, model,
        revolutions, steps, DOFs...; :attr:`inputs` are held in their JSON form, so a sweep read from the cache
        compares equal to a fresh one). Each speed is integrated on its own from its own static equilibrium, so
        a speed computed in two sweeps has the same result in both; the first sweep given supplies it. The
        result is the Sweep that :func:`sweep` would return for the pooled speeds (its ``inputs`` list them).

        Examples
        --------
        >>> from rotorlib import load_rotor
        >>> rig = load_rotor("data/rig.toml")
        >>> a = sweep(rig, [2000, 4000], revolutions=16, discard=4, steps_per_rev=64, cache=False)
        >>> b = sweep(rig, [3000, 4000], revolutions=16, discard=4, steps_per_rev=64, cache=False)
        >>> Sweep.merge(a, b).speeds_rpm.tolist()
        [2000.0, 3000.0, 4000.0]
        """
        if not sweeps or not all(isinstance(s, Sweep) for s in sweeps):
            raise InputError("Sweep.merge: " + ("no sweep given" if not sweeps else "not all arguments are Sweeps")
                             + ": allowed: one or more Sweep objects")
        ref = {k: v for k, v in sweeps[0].inputs.items() if k != "speeds_rpm"}
        for k, sw in enumerate(sweeps[1:], start=1):
            other = {key: v for key, v in sw.inputs.items() if key != "speeds_rpm"}
            if other != ref:
                diff = sorted(key for key in set(ref) | set(other) if ref.get(key) != other.get(key))
                raise InputError(f"Sweep.merge: sweep {k} differs from sweep 0 in {', '.join(diff)}: allowed: "
                                 "sweeps that differ in their speeds only")
        source: dict[float, tuple[int, int]] = {}  # speed -> (sweep, index): the first sweep that has it
        for k, sw in enumerate(sweeps):
            for i, speed in enumerate(sw.speeds_rpm.tolist()):
                source.setdefault(float(speed), (k, i))
        speeds = sorted(source)
        pick = [source[v] for v in speeds]
        first = sweeps[0]
        errors = {v: sweeps[k].errors[v] for v, (k, _) in zip(speeds, pick, strict=True) if v in sweeps[k].errors}
        return cls(
            speeds_rpm=np.array(speeds), dofs=first.dofs,
            q=np.stack([sweeps[k].q[i] for k, i in pick]),
            steps_per_rev=first.steps_per_rev, revolutions=first.revolutions, discard=first.discard,
            status=np.array([sweeps[k].status[i] for k, i in pick], dtype=first.status.dtype), errors=errors,
            newton_mean=np.array([sweeps[k].newton_mean[i] for k, i in pick], dtype=first.newton_mean.dtype),
            inputs={**first.inputs, "speeds_rpm": speeds}, fn_ref_hz=first.fn_ref_hz,
        )


def sweep(
    rotor: Rotor,
    speeds_rpm,
    *,
    model: str = "lmm",
    revolutions: int = PROTOCOL.revolutions,
    discard: int = PROTOCOL.discard,
    steps_per_rev: int = PROTOCOL.steps_per_rev,
    dofs: tuple[str, ...] | None = None,
    gamma: float = 0.0,
    initial_offset: tuple[float, float] = (0.0, 0.0),
    contact_eccentricity: float = CONTACT_ECCENTRICITY,
    cache: bool = True,
    progress: bool | None = None,
) -> Sweep:
    """Integrate the rotor at every speed of a list (or range) and record the journal and disc responses.

    Parameters
    ----------
    rotor
        The description (its oil films are integrated with their nonlinear forces), its unbalances as given: the
        paper's loading conditions are :func:`rotorlib.paper.rig.loading_condition` (``sweep(loading_condition(rig,
        1), ...)``), another rotor's unbalances are set with ``rotor.with_unbalance``.
    speeds_rpm
        Speeds (rev/min), each > 0; a list, an array, or ``range(600, 15001, 50)``.
    model : {"lmm", "fem"}
    revolutions, discard
        Recorded revolutions (>= MIN_REVOLUTIONS) and discarded transient revolutions (whole numbers; defaults
        :data:`rotorlib.settings.PROTOCOL`'s).
    steps_per_rev
        Newmark steps per revolution (default :data:`rotorlib.settings.PROTOCOL`'s).
    dofs
        Recorded DOFs, default every film's and every unbalanced node's translations (``x5, y5, x3, y3, x4, y4``
        for the rig).
    gamma
        Newmark parameter of Eq. (23), default 0 (the paper's).
    initial_offset
        Journal offset from the static equilibrium at t = 0, in units of c (to trigger whirl without unbalance).
    contact_eccentricity
        Eccentricity ratio counted as contact with the bearing wall (default
        :data:`rotorlib.newmark.CONTACT_ECCENTRICITY`, a minimum film of 1 % of c; e.g. 0.95 asks for 5 %). A speed
        that reaches it, or whose Newton iteration fails next to the wall, stops there and is reported in ``errors``.
    cache
        Reuse and store results under ``rotorlib.paths.CACHE / "sweeps"`` (:mod:`rotorlib.cache`: a damaged or
        stale entry is recomputed and replaced, an unusable folder warns once and is done without). False, or
        ``ROTORLIB_NO_CACHE`` set: neither read nor write (and touch no folder).
    progress
        Show a progress bar (default: for 50 speeds or more when computing).

    Returns
    -------
    Sweep
        Failed speeds (contact, divergence) are reported in ``errors`` with speed and time; the others keep
        their results.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> s = sweep(load_rotor("data/rig.toml"), [2000, 3000], revolutions=16, discard=4, steps_per_rev=64,
    ...           cache=False)
    >>> s.q.shape, s.dofs
    ((2, 1024, 6), ('x5', 'y5', 'x3', 'y3', 'x4', 'y4'))
    """
    speeds, initial_offset, contact_eccentricity = _checked(rotor, speeds_rpm, model, revolutions, discard,
                                                            steps_per_rev, dofs, gamma, initial_offset,
                                                            contact_eccentricity)
    m = build_model(rotor, model, "oil")
    if dofs is None:
        nodes = [j.node for j in rotor.journals] + [u.node for u in rotor.unbalances]
        dofs = tuple(f"{d}{n}" for n in dict.fromkeys(nodes) for d in ("x", "y"))
    dofs = tuple(dofs)
    for d in dofs:
        m.dof(d)  # raises a clear error for a DOF that does not exist
    inputs = {
        "code": source_key(__name__),
        "rotor": rotor.to_dict(),
        "model": model,
        "speeds_rpm": speeds.tolist(),
        "revolutions": int(revolutions),
        "discard": int(discard),
        "steps_per_rev": int(steps_per_rev),
        "dofs": list(dofs),
        "gamma": float(gamma),
        "initial": "static",
        "initial_offset": [float(x) for x in initial_offset],
        "contact_eccentricity": float(contact_eccentricity),
    }
    # the JSON form, as a saved file holds it (tuples become lists): a computed and a loaded Sweep compare equal
    inputs = json.loads(json.dumps(inputs))
    key = input_key(inputs)
    path = cache_path("sweeps", key) if enabled(cache) else None  # no cache: no folder touched (read-only installs)
    # the file holds its inputs: a damaged file, or one holding other inputs, is recomputed and replaced
    out = read_entry(path, Sweep.load, lambda s: input_key(s.inputs))
    if out is not None:
        out.from_cache = out.stored = True
        return out

    init = _initial_states(m, speeds, "static", initial_offset)
    show = progress if progress is not None else len(speeds) >= 50
    q, status, newton, errors = _integrate(m, speeds, int(revolutions), int(steps_per_rev), discard, dofs,
                                           NewmarkScheme(gamma), init, contact_eccentricity, show)
    stand_ins = all(j.spring is not None and not j.spring.tabulated for j in rotor.journals)
    fn_ref_hz = reference_frequencies(rotor, model) if stand_ins else (float("nan"), float("nan"))
    out = Sweep(speeds, dofs, q, int(steps_per_rev), int(revolutions), int(discard), status, errors, newton,
                inputs, fn_ref_hz)
    out.stored = write_entry(path, out.save)
    return out


def _checked(rotor: Rotor, speeds_rpm: Any, model: str, revolutions: Any, discard: Any, steps_per_rev: Any,
             dofs: Any, gamma: Any, initial_offset: Any, contact_eccentricity: Any
             ) -> tuple[np.ndarray, tuple[float, float], float]:
    """:func:`sweep`'s arguments checked before any work (static equilibria, model): the speeds as an array, the
    offset and the contact eccentricity as numbers; an empty or bad list gets its own message, with the index."""
    checks.rotor(rotor, "sweep", model=False)
    if not rotor.journals:
        raise InputError(f"sweep: {rotor.name} has no journal bearing: allowed: a rotor with a [journal] table "
                         "(a sweep integrates the oil film; modal or rotorlib.response need none)")
    # numbers only here ("3000" would convert); _check_common says what is wrong with their values
    speeds = np.atleast_1d(checks.real_array(list(speeds_rpm) if isinstance(speeds_rpm, range) else speeds_rpm,
                                             "sweep", "speeds_rpm"))
    checks.choice(model, ("lmm", "fem"), "sweep", "model")
    checks.finite(gamma, "sweep", "gamma", allowed="gamma >= 0")
    contact_eccentricity = checks.contact_eccentricity(contact_eccentricity, "sweep")
    initial_offset = checks.pair(initial_offset, "sweep", "initial_offset", allowed=OFFSET)
    if dofs is not None:
        dofs = checks.text_sequence(dofs, "sweep", "dofs", allowed="DOF labels such as ('x5', 'y5')")
    if not isinstance(revolutions, int | np.integer) or revolutions < MIN_REVOLUTIONS:
        raise InputError(f"revolutions = {revolutions!r}: allowed: a whole number >= {MIN_REVOLUTIONS} "
                         "(the spectra and Poincare sections need them)")
    _check_common(speeds, steps_per_rev, revolutions, discard, "sweep")
    checks.fits_in_memory(len(speeds) * revolutions * steps_per_rev * (len(dofs) if dofs else 6), "sweep",
                          f"{len(speeds)} speeds x {revolutions!r} revolutions x {steps_per_rev!r} steps")
    return speeds, initial_offset, contact_eccentricity


def _integrate(m: Any, speeds: np.ndarray, revolutions: int, steps_per_rev: int, discard: int,
               dofs: tuple[str, ...], scheme: NewmarkScheme, init: Any, contact_eccentricity: float, show: bool
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict[float, str]]:
    """Integrate every speed in chunks (:func:`rotorlib.newmark.integrate_batch`): the record ``q`` (speed x
    sample x DOF), each speed's status and mean Newton iterations, and the one-line error of each failed speed."""
    bar = None
    if show:
        from tqdm import tqdm

        bar = tqdm(total=len(speeds), unit="speed", desc="sweep", leave=False)
    # one result array, written chunk by chunk by the kernel (no concatenation); velocities are not kept
    q = np.empty((len(speeds), revolutions * steps_per_rev, len(dofs)))
    parts = []
    for sl in _chunks(len(speeds)):
        parts.append(integrate_batch(m, speeds[sl], revolutions, steps_per_rev, discard, dofs, scheme, init[sl],
                                     contact_eccentricity, velocities=False, out=q[sl]))
        if bar is not None:
            bar.update(sl.stop - sl.start)
    if bar is not None:
        bar.close()
    errors = {}
    for p in parts:
        for i in range(len(p.speeds_rpm)):
            err = p.error(i)
            if err is not None:
                errors[float(p.speeds_rpm[i])] = str(err)
    return q, np.concatenate([p.status for p in parts]), np.concatenate([p.newton_mean for p in parts]), errors


def _chunks(n: int, target: int = 24) -> list[slice]:
    """Slices of about ``target`` speeds (a multiple of the thread count keeps both cores busy)."""
    import numba

    size = max(numba.get_num_threads(), target - target % max(numba.get_num_threads(), 1))
    return [slice(i, min(i + size, n)) for i in range(0, n, size)] or [slice(0, 0)]

