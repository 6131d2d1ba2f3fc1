"""Run-up and run-down: Newmark integration with the shaft speed changing in time.

Equation
--------
In dimensional time t, with displacements over the journal clearance c (``u = q / c``),

``M u'' + (C + Omega(t) J) u' + K u = (F_e(t) + F_g + F_b) / c``.

The speed follows a :class:`~rotorlib.speed_profile.SpeedProfile` (piecewise constant angular acceleration); the
shaft angle is its integral, ``theta(t) = int Omega dt``, computed exactly (a quadratic in t on each piece), so the
unbalance turns with the shaft. An unbalance ``me`` at phase ``phi`` sits at
``r_u = r + e (cos(theta + phi), sin(theta + phi))``; the force it puts on the shaft is ``-m d^2/dt^2 [e (cos, sin)]``:

``F_e = me (Omega^2 cos(theta + phi) + Omega' sin(theta + phi),  Omega^2 sin(theta + phi) - Omega' cos(theta + phi))``,

the centrifugal part of Eq. (4) plus the tangential (Euler) part that accelerating the unbalance takes
(``tests/test_runup.py`` checks its sign by momentum: a free rotor's centre of mass with the unbalance stays put).
The film force is ``F_b = sigma(Omega) f(u_b, u_b' / Omega)``: sigma grows with the speed (Eq. (7)) and Capone's
velocities are per ``tau``, i.e. ``d/dtau = (1 / Omega) d/dt``.

Scheme
------
Newmark (Eqs. (15)-(23), default gamma = 0) in t, with the steps uniform in **shaft angle**: step k ends at
``theta_k = 2 pi k / N`` (N steps per revolution), at the time the profile reaches that angle. At constant speed this
is exactly :func:`rotorlib.newmark.integrate` (``dt = dtau / Omega``; the test asks for 1e-9 c and gets round-off);
while the speed changes, the step follows it so that every revolution has N steps. The equation is imposed at the
new step with everything at the new step's speed and time. ``K* = a0 M + a1 (C + Omega J) + K`` changes with the
speed and the step, so it is factorised at every step (LU with partial pivoting, compiled): exact, and for the
20-DOF LMM about 4 us per step against 0.5 us for the constant-speed kernel, which factorises once per speed
(measured on the project's shared 2-core machine; the full run-ups of notebook 10, 27 million steps, take about two
minutes on both cores). The film forces are implicit: after the linear solve, the journal positions solve the
Newton problem on every film DOF of :func:`rotorlib.filmstep.films_step`, the step the constant-speed kernel of
:mod:`rotorlib.newmark` uses, with the velocity coefficient divided by Omega.

Output is sampled at a constant rate (cubic Hermite interpolation between steps, from displacement and velocity at
both ends: fourth-order accurate, below the scheme's own second-order error), or at every step.

Modules
-------
The speed profile is :mod:`rotorlib.speed_profile`, the compiled kernel :mod:`rotorlib.runup_kernel`; the run's
spectrogram and whip speeds (:meth:`RunResult.spectrogram`, :func:`rotorlib.runup_spectra.whip_speeds`) are the
signal analysis of :mod:`rotorlib.runup_spectra`.
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from . import checks
from .bearings import film_model
from .cache import atomic_save_npz, cache_path, enabled, input_key, read_entry, source_key, write_entry
from .description import Rotor
from .errors import DivergenceError, InputError
from .filmstep import (
    CONTACT_ECCENTRICITY,
    NEWTON_MAXITER,
    STATUS_CONTACT,
    STATUS_NEWTON,
    STATUS_OK,
    film_arrays,
    start_forces,
    wall_limit,
)
from .model import LinearModel, build_model
from .newmark import OFFSET, NewmarkScheme, _contact_error, _default_dofs
from .runup_kernel import run_kernel
from .runup_spectra import Spectrogram, spectrogram
from .settings import PROTOCOL
from .speed_profile import RPM, SpeedProfile

__all__ = ["RunResult", "integrate_profile", "integrate_profiles"]


# ---------------------------------------------------------------------------------------------------------------
# Python driver
# ---------------------------------------------------------------------------------------------------------------


@dataclass
class RunResult:
    """Response along one speed profile.

    Attributes
    ----------
    profile : SpeedProfile
    dofs : tuple of str
    t : ndarray
        Sample times (s): ``k / sample_rate_hz``, or the step times when every step was recorded.
    q : ndarray
        ``(n_samples, n_dofs)`` displacements (m); a failed run stops early (:attr:`error` says why).
    sample_rate_hz : float or None
        None when every step was recorded.
    steps_per_rev : int
    newton_mean : float
        Mean Newton iterations per step (NaN without a journal).
    error : str or None
        One-line reason a run stopped before the end of its profile (:meth:`exception` gives the exception).
    status : int
        0 ok, 1 contact with the bearing wall, 2 Newton did not converge, 3 non-finite state.
    fail_time_s, fail_value : float
        When a failed run stopped and the eccentricity ratio then (NaN if it did not fail).
    inputs : dict
        Every input that affects the result (the cache key hashes it), the code among them: ``"code"`` is
        :func:`rotorlib.cache.source_key` of this module.
    """

    profile: SpeedProfile
    dofs: tuple[str, ...]
    t: np.ndarray
    q: np.ndarray
    sample_rate_hz: float | None
    steps_per_rev: int
    newton_mean: float
    error: str | None = None
    status: int = STATUS_OK
    fail_time_s: float = float("nan")
    fail_value: float = float("nan")
    inputs: dict[str, Any] = field(default_factory=dict, repr=False)
    from_cache: bool = False
    fail_film: int = -1

    def exception(self) -> Exception | None:
        """The exception a failed run stands for (None if it ran to the end)."""
        journals = self.inputs.get("rotor", {}).get("journals") or []  # the clearance and node, for a contact
        j = journals[self.fail_film] if 0 <= self.fail_film < len(journals) else {}
        return _exception(self.status, self.profile, self.fail_time_s, self.fail_value,
                          self.inputs.get("contact_eccentricity", CONTACT_ECCENTRICITY), j.get("clearance"),
                          j.get("node"), (j.get("label") or None) if len(journals) > 1 else None)

    @property
    def speed_rpm(self) -> np.ndarray:
        """Shaft speed at each sample (rev/min)."""
        return self.profile.speed_rpm(self.t)

    def __getitem__(self, dof: str) -> np.ndarray:
        """Displacement history (m) of one recorded DOF."""
        if dof not in self.dofs:
            raise InputError(f"DOF {dof!r} was not recorded: allowed: {', '.join(self.dofs)}")
        return self.q[:, self.dofs.index(dof)]

    def spectrogram(self, dof: str | None = None, window_s: float = 1.0, hop_s: float | None = None,
                    window: str = "hann") -> Spectrogram:
        """Short-time amplitude spectra of one DOF (default the journal's y, as the paper's cascades)."""
        if self.sample_rate_hz is None:
            raise InputError("spectrogram: this run recorded every step (uneven in time): allowed: a run with "
                             "sample_rate_hz set")
        if dof is None:
            dof = next((d for d in self.dofs if d.startswith("y")), self.dofs[0])
        return spectrogram(self[dof], self.sample_rate_hz, self.profile, window_s, hop_s, window)

    def save(self, path: str | Path) -> None:
        """Write to an ``.npz`` (atomically)."""
        meta = {"profile": self.profile.to_dict(), "dofs": list(self.dofs), "sample_rate_hz": self.sample_rate_hz,
                "steps_per_rev": self.steps_per_rev, "newton_mean": self.newton_mean, "error": self.error,
                "status": self.status, "fail": [repr(self.fail_time_s), repr(self.fail_value)],
                "fail_film": self.fail_film, "inputs": self.inputs}
        atomic_save_npz(Path(path), t=self.t, q=self.q, meta=np.array(json.dumps(meta)))

    @classmethod
    def load(cls, path: str | Path) -> RunResult:
        """Read a file written by :meth:`save`."""
        with np.load(Path(path), allow_pickle=False) as z:
            meta = json.loads(str(z["meta"]))
            p = meta["profile"]
            return cls(SpeedProfile(tuple(p["times_s"]), tuple(p["speeds_rpm"])), tuple(meta["dofs"]), z["t"],
                       z["q"], meta["sample_rate_hz"], int(meta["steps_per_rev"]), float(meta["newton_mean"]),
                       meta["error"], int(meta["status"]), float(meta["fail"][0]), float(meta["fail"][1]),
                       meta["inputs"], fail_film=int(meta["fail_film"]))


def _model_of(rotor: Rotor | LinearModel, model: str, journal: str) -> LinearModel:
    if isinstance(rotor, LinearModel):
        return rotor
    if isinstance(rotor, Rotor):
        return build_model(rotor, model, journal if rotor.journals else "oil")
    raise InputError(f"expected a Rotor or LinearModel, got {type(rotor).__name__}")


def _initial(m: LinearModel, speed_rpm: float, initial, offset) -> np.ndarray:
    from .newmark import _initial_states

    if isinstance(initial, str) and initial == "static" and m.journal != "oil":
        # linear bearings only: the static deflection K q = F_g (a free rotor, K singular, starts at rest)
        init = np.zeros((2, m.n_dof))
        if np.linalg.matrix_rank(m.K) == m.n_dof:
            init[0] = np.linalg.solve(m.K, m.static_force())
        return init + _initial_states(m, np.array([float(speed_rpm)]), "rest", offset)[0]
    return _initial_states(m, np.array([float(speed_rpm)]), initial, offset)[0]


def integrate_profiles(
    rotor: Rotor | LinearModel,
    profiles: Sequence[SpeedProfile],
    *,
    unbalanced: Sequence[Rotor | None] | None = None,
    model: str = "lmm",
    journal: str = "oil",
    steps_per_rev: int = PROTOCOL.steps_per_rev,
    sample_rate_hz: float | None = 2000.0,
    dofs: tuple[str, ...] | None = None,
    scheme: NewmarkScheme | None = None,
    initial: str | np.ndarray = "static",
    initial_offset: tuple[float, float] = (0.0, 0.0),
    contact_eccentricity: float = CONTACT_ECCENTRICITY,
    cache: bool = False,
) -> list[RunResult]:
    """Integrate several speed profiles at once (one compiled call, parallel over runs).

    Parameters
    ----------
    rotor
        A description (built as ``model`` with ``journal``) or an assembled model.
    profiles
        One :class:`SpeedProfile` per run.
    unbalanced
        Optional, one per run: a variant of the rotor whose unbalances replace the model's for that run (for
        instance :func:`rotorlib.paper.rig.loading_condition`); None keeps the model's. Only the unbalances are taken.
    model, journal
        Discretisation and journal representation when ``rotor`` is a description.
    steps_per_rev
        Newmark steps per shaft revolution (uniform in shaft angle; default the protocol's, as the sweeps:
        :data:`rotorlib.settings.PROTOCOL`).
    sample_rate_hz
        Output sampling (Hz); None records every step.
    dofs
        Recorded DOFs, default the journal's x and y.
    scheme
        Newmark parameters, default gamma = 0.
    initial
        ``"static"`` (static equilibrium at the starting speed), ``"rest"``, or a ``(2, n_dof)`` array (m, m/s).
    initial_offset
        Added to the journal's initial position, in units of c.
    contact_eccentricity
        Eccentricity ratio counted as contact with the wall (default
        :data:`rotorlib.newmark.CONTACT_ECCENTRICITY`; a Newton failure next to the wall is contact too).
    cache
        Reuse and store each run under ``rotorlib.paths.CACHE / "runup"``, keyed by every input and the code
        (:mod:`rotorlib.cache`: a damaged or stale entry is recomputed and replaced, an unusable folder warns once
        and is done without; ``ROTORLIB_NO_CACHE`` turns it off).

    Returns
    -------
    list of RunResult
        A run that fails (contact, divergence) keeps its samples up to the failure and says why in ``error``.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> runs = integrate_profiles(load_rotor("data/rig.toml"), [SpeedProfile.ramp(3000, 3100, 100),
    ...                           SpeedProfile.constant(3000, 0.5)], steps_per_rev=64, sample_rate_hz=1000)
    >>> [r.q.shape for r in runs], [r.error for r in runs]
    ([(1001, 2), (501, 2)], [None, None])
    """
    m = _model_of(rotor, model, journal)
    if isinstance(profiles, SpeedProfile | str) or not isinstance(profiles, Iterable):
        raise InputError(f"integrate_profiles: profiles = {profiles!r:.60}: allowed: a list of one or more "
                         "SpeedProfile (integrate_profile takes one)")
    if sample_rate_hz is not None:
        checks.finite(sample_rate_hz, "integrate_profiles", "sample_rate_hz", low=0, low_open=True,
                      allowed="a rate > 0 Hz, or None (every step)")
    contact_eccentricity = checks.contact_eccentricity(contact_eccentricity, "integrate_profiles")
    initial_offset = checks.pair(initial_offset, "integrate_profiles", "initial_offset", allowed=OFFSET)
    if dofs is not None:
        dofs = checks.text_sequence(dofs, "integrate_profiles", "dofs", allowed="DOF labels such as ('x5', 'y5')")
    profiles = list(profiles)
    if not profiles or not all(isinstance(p, SpeedProfile) for p in profiles):
        raise InputError("integrate_profiles: profiles: allowed: one or more SpeedProfile")
    if unbalanced is None:
        unbalanced = [None] * len(profiles)
    unbalanced = list(unbalanced)
    if len(unbalanced) != len(profiles):
        raise InputError(f"integrate_profiles: {len(unbalanced)} unbalanced rotors for {len(profiles)} profiles: "
                         "allowed: one per profile (or None)")
    steps_per_rev = checks.positive_int(steps_per_rev, "integrate_profiles", "steps_per_rev", low=8)
    samples = max(p.duration_s * sample_rate_hz if sample_rate_hz else p.revolutions * steps_per_rev
                  for p in profiles)  # the kernel's output array holds the longest run for every run
    checks.fits_in_memory(len(profiles) * samples * (len(dofs) if dofs else 2), "integrate_profiles",
                          f"{len(profiles)} profiles of up to {samples:.3g} samples")
    scheme = scheme or NewmarkScheme()
    dofs = tuple(dofs) if dofs is not None else _default_dofs(m)
    rec_idx = np.array([m.dof(d) for d in dofs], dtype=np.int64)
    models = [m if u is None else dataclasses.replace(m, rotor=m.rotor.replace(unbalances=u.unbalances))
              for u in unbalanced]
    if not isinstance(initial, str):
        initial = np.asarray(initial, dtype=float)
    def inputs_of(i: int) -> dict[str, Any]:
        return _inputs(m, models[i], profiles[i], steps_per_rev, sample_rate_hz, dofs, scheme, initial,
                       initial_offset, contact_eccentricity)

    results: list[RunResult | None] = [None] * len(profiles)
    paths = [None] * len(profiles)
    if enabled(cache):
        for i in range(len(profiles)):
            paths[i] = cache_path("runup", input_key(inputs_of(i)))
            # the file holds its inputs: a damaged file, or one holding other inputs, is recomputed and replaced
            results[i] = read_entry(paths[i], RunResult.load, lambda r: input_key(r.inputs))
            if results[i] is not None:
                results[i].from_cache = True
    todo = [i for i, r in enumerate(results) if r is None]
    if todo:
        fresh = _run(m, [models[i] for i in todo], [profiles[i] for i in todo], steps_per_rev, sample_rate_hz,
                     dofs, rec_idx, scheme, initial, initial_offset, float(contact_eccentricity))
        for i, res in zip(todo, fresh, strict=True):
            res.inputs = inputs_of(i)
            results[i] = res
            write_entry(paths[i], res.save)
    return results  # type: ignore[return-value]


def _inputs(m: LinearModel, mm: LinearModel, profile: SpeedProfile, steps_per_rev: int,
            sample_rate_hz: float | None, dofs: tuple[str, ...], scheme: NewmarkScheme, initial: str | np.ndarray,
            initial_offset: tuple[float, float], contact_eccentricity: float) -> dict[str, Any]:
    """Every input of one run (``mm``: the model with this run's unbalances), the code among them: its cache key."""
    inputs = {"code": source_key(__name__), "rotor": mm.rotor.to_dict(), "kind": m.kind,
              "journal": m.journal, "matrices": input_key({"M": m.M, "K": m.K, "C": m.C, "J": m.J}),
              "profile": profile.to_dict(), "steps_per_rev": int(steps_per_rev),
              "sample_rate_hz": sample_rate_hz, "dofs": list(dofs), "gamma": scheme.gamma,
              "initial": initial if isinstance(initial, str) else initial.tolist(),
              "initial_offset": [float(v) for v in initial_offset],
              "contact_eccentricity": float(contact_eccentricity)}
    # the JSON form, as a saved file holds it (tuples become lists): a computed and a loaded run compare equal
    return json.loads(json.dumps(inputs))


def _run(m, models, profiles, N, fs, dofs, rec_idx, scheme, initial, offset, e_contact) -> list[RunResult]:
    n = m.n_dof
    n_runs = len(profiles)
    films = m.films
    nf = len(films)
    c, fdofs, rho, kinds = film_arrays(m)  # u = q / c, c the first film's clearance
    # sigma per rad/s over c (a film's force scale grows with the spin speed: the bearing contract)
    sig_w = np.array([film_model(j.model).scale(j, 1.0) / c for j in films])
    tb_dofs, tb_w, tb_coef = _tabulated(m, profiles)
    Fc = np.zeros((n_runs, n))
    Fs = np.zeros((n_runs, n))
    for r, mm in enumerate(models):
        fc, fs_ = mm.unbalance_force()
        Fc[r], Fs[r] = fc / c, fs_ / c
    fg = m.static_force() / c
    P = max(len(p.times_s) for p in profiles)
    seg_t = np.zeros((n_runs, P))
    seg_w = np.zeros((n_runs, P))
    seg_th = np.zeros((n_runs, P))
    n_seg = np.zeros(n_runs, dtype=np.int64)
    dtheta = 2 * np.pi / N
    n_steps = np.zeros(n_runs, dtype=np.int64)
    state0 = np.zeros((n_runs, 3, n))
    g_init = np.zeros((n_runs, 2 * nf))
    n_alloc = np.zeros(n_runs, dtype=np.int64)
    for r, p in enumerate(profiles):
        k = len(p.times_s)
        seg_t[r, :k] = p.times_s
        seg_w[r, :k] = np.asarray(p.speeds_rpm) * RPM
        seg_th[r, :k] = p._breakpoint_angles()
        n_seg[r] = k
        # whole steps, and a shorter last one ending with the profile (none if it would be a sliver of rounding)
        n_steps[r] = math.ceil(seg_th[r, k - 1] / dtheta - 1e-9)
        n_alloc[r] = n_steps[r] + 1 if fs is None else math.floor(p.duration_s * fs * (1 + 1e-12)) + 1
        w0 = seg_w[r, 0]
        init = _initial(m, p.speeds_rpm[0], initial, offset)
        u0 = init[0] / c
        v0 = init[1] / c
        f = fg + w0**2 * Fc[r] + (seg_w[r, 1] - w0) / (seg_t[r, 1]) * (-Fs[r])  # F_e at theta = 0
        g_init[r] = start_forces(films, fdofs, rho, u0[None], v0[None], [p.speeds_rpm[0]], e_contact,
                                 np.array([w0]))[0]
        for jf in range(nf):
            jx, jy = fdofs[jf]
            f[jx] += sig_w[jf] * w0 * g_init[r, 2 * jf]
            f[jy] += sig_w[jf] * w0 * g_init[r, 2 * jf + 1]
        s0 = p.speeds_rpm[0]
        a0 = np.linalg.solve(m.M, f - (m.C_at(s0) + w0 * m.J) @ v0 - m.K_at(s0) @ u0)
        state0[r] = u0, v0, a0
    out_q = np.full((n_runs, int(n_alloc.max()), len(dofs)), np.nan)
    n_out = np.zeros(n_runs, dtype=np.int64)
    status = np.zeros(n_runs, dtype=np.int64)
    fail_t = np.full(n_runs, np.nan)
    fail_value = np.full(n_runs, np.nan)
    fail_film = np.full(n_runs, -1, dtype=np.int64)
    newton_total = np.zeros(n_runs, dtype=np.int64)
    run_kernel(np.ascontiguousarray(m.M), np.ascontiguousarray(m.C), np.ascontiguousarray(m.J),
               np.ascontiguousarray(m.K), fg, Fc, Fs, seg_t, seg_w, seg_th, n_seg, n_steps, dtheta, scheme.alpha,
               scheme.delta, sig_w, fdofs, rho, kinds, tb_dofs, tb_w, tb_coef, e_contact, wall_limit(e_contact), state0,
               g_init, rec_idx, 1.0 / fs if fs is not None else 0.0, fs is None, out_q, n_out, status, fail_t,
               fail_value, fail_film, newton_total)
    out = []
    for r, p in enumerate(profiles):
        k = int(n_out[r])
        if fs is None:
            # step times from the profile: theta_k = k dtheta (the kernel used the same formula)
            t = _times_at_angles(p, np.minimum(np.arange(k) * dtheta, seg_th[r, n_seg[r] - 1]))
        else:
            t = np.arange(k) / fs
        steps = max(int(n_steps[r]) if status[r] == STATUS_OK else 1, 1)
        jf = int(fail_film[r])
        film = films[jf] if jf >= 0 else None
        exc = _exception(int(status[r]), p, float(fail_t[r]), float(fail_value[r]), e_contact,
                         film.clearance if film else None, film.node if film else None,
                         film.label if film is not None and nf > 1 else None)
        newton = float(newton_total[r] / steps) if films else float("nan")
        out.append(RunResult(p, tuple(dofs), t, out_q[r, :k] * c, fs, N, newton, None if exc is None else str(exc),
                             int(status[r]), float(fail_t[r]), float(fail_value[r]), fail_film=jf))
    return out


def _tabulated(m: LinearModel, profiles: Sequence[SpeedProfile]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The tabulated linear bearings on one speed grid (rad/s; the union of their tables, where piecewise-linear
    interpolation gives each table's own values), refused if a profile leaves a table's range."""
    tab = m.tabulated
    if not tab:
        return np.zeros((0, 2), dtype=np.int64), np.zeros(1), np.zeros((0, 1, 8))
    lo = min(min(p.speeds_rpm) for p in profiles)
    hi = max(max(p.speeds_rpm) for p in profiles)
    for b in tab:  # the profiles' extreme speeds: coefficients() names the table's range if one is outside
        b.coefficients(lo)
        b.coefficients(hi)
    grid = np.unique(np.concatenate([b.speeds_rpm for b in tab]))
    coef = np.array([[np.concatenate([x.ravel() for x in b.coefficients(float(min(max(sp, b.speeds_rpm[0]),
                                                                                    b.speeds_rpm[-1])))])
                      for sp in grid] for b in tab])
    dofs = np.array([m.translation_dofs(b.node) for b in tab], dtype=np.int64)
    return dofs, grid * RPM, coef


def _times_at_angles(p: SpeedProfile, theta: np.ndarray) -> np.ndarray:
    T = np.asarray(p.times_s)
    w = np.asarray(p.speeds_rpm) * RPM
    th = p._breakpoint_angles()
    j = np.clip(np.searchsorted(th, theta, side="left") - 1, 0, len(T) - 2)
    a = (w[j + 1] - w[j]) / (T[j + 1] - T[j])
    d = theta - th[j]
    return T[j] + 2 * d / (w[j] + np.sqrt(np.maximum(w[j] ** 2 + 2 * a * d, 0.0)))


def _exception(status: int, p: SpeedProfile, t: float, value: float, e_contact: float, clearance_m: float | None,
               node: int | None, bearing: str | None = None) -> Exception | None:
    if status == STATUS_OK:
        return None
    spd = float(p.speed_rpm(t))
    if status == STATUS_CONTACT:
        return _contact_error(value, spd, t, e_contact, clearance_m, node, bearing)
    if status == STATUS_NEWTON:
        film = f"film {bearing}" if bearing else "the journal"
        return DivergenceError(spd, t, f"Newton iteration on {film} did not converge in {NEWTON_MAXITER} "
                                       f"iterations at eccentricity ratio {value:.4g}")
    return DivergenceError(spd, t, "the state became non-finite")


def integrate_profile(
    rotor: Rotor | LinearModel,
    profile: SpeedProfile,
    *,
    model: str = "lmm",
    journal: str = "oil",
    **kwargs: Any,
) -> RunResult:
    """Integrate one speed profile (see :func:`integrate_profiles` for the keywords); raise if it fails.

    Examples
    --------
    Ten revolutions at a constant 3,000 rev/min, recorded at every step:

    >>> from rotorlib import load_rotor
    >>> r = integrate_profile(load_rotor("data/rig.toml"), SpeedProfile.constant(3000, 0.2), steps_per_rev=64,
    ...                       sample_rate_hz=None)
    >>> r.q.shape, round(float(r.t[-1]), 12)
    ((641, 2), 0.2)
    """
    if not isinstance(profile, SpeedProfile):
        raise InputError(f"integrate_profile: profile = {profile!r:.60}: allowed: a SpeedProfile")
    checks.keywords(kwargs, integrate_profiles, "integrate_profile",
                    taken=("rotor", "profiles", "model", "journal"))
    res = integrate_profiles(rotor, [profile], model=model, journal=journal, **kwargs)[0]
    exc = res.exception()
    if exc is not None:
        raise exc
    return res
