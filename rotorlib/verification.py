"""Checks of the lumped-mass stiffness and of the Newmark integrator (``rotorlib.newmark``) against closed forms,
properties they must have and other methods.

* The shaft's stiffness matrix against the cantilever's closed form (:func:`cantilever_error`).
* The linear rotor's steady unbalance response against the frequency-domain solution
  (:func:`linear_response_errors`, via :func:`rotorlib.response.unbalance_response`): the trapezoidal rule's
  frequency error is ``(omega h)^2 / 12``, so the error falls as the square of the step.
* Undamped free vibration keeps its energy ``(u'.M'u' + u.K u) / 2`` exactly (:func:`undamped_energy_drift`): the
  gyroscopic term does no work (J is skew), and the average-acceleration rule conserves the energy of a linear system.
* Step halving on the nonlinear rotor shows the order of the scheme (:func:`step_halving_errors`): second for the
  paper's ``gamma = 0``, first with numerical damping.
* The nonlinear rotor against scipy's DOP853 from the same start (:func:`dop853_comparison`, via
  :func:`rotorlib.reference.integrate_ivp`).

Also the light proportional damping that puts the peaks of an unbalance response on the critical speeds
(:func:`lightly_damped`) and the period-2 amplitude of a record (:func:`period_two_amplitude`).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from . import checks
from .cache import memoize
from .description import Rotor
from .errors import InputError
from .lmm import lmm_shaft
from .model import LinearModel, build_model, rayleigh_coefficients, undamped_frequencies
from .newmark import NewmarkScheme, TimeResult, integrate, integrate_batch
from .reference import integrate_ivp
from .response import unbalance_response
from .signal import poincare_section

__all__ = [
    "Dop853Comparison",
    "LinearResponseCheck",
    "cantilever_error",
    "dop853_comparison",
    "harmonic_amplitudes",
    "lightly_damped",
    "linear_response_errors",
    "period_two_amplitude",
    "step_halving_errors",
    "undamped_energy_drift",
]


def _model(m: object, where: str) -> LinearModel:
    if not isinstance(m, LinearModel):
        raise InputError(f"{where}: model is a {type(m).__name__}: allowed: a LinearModel (build_model)")
    return m


def _steps(steps: Sequence[int], where: str) -> tuple[int, ...]:
    out = tuple(checks.positive_int(n, where, "steps", low=8) for n in steps)
    if not out or list(out) != sorted(set(out)):
        raise InputError(f"{where}: steps = {steps!r}: allowed: ascending distinct step counts (>= 8)")
    return out


def lightly_damped(model: LinearModel, ratio: float = 1e-3) -> LinearModel:
    """A copy of a linear model whose damping is only Rayleigh damping of ``ratio`` at its first two modes.

    The modes are the undamped ones of the x-plane block at rest (the planes decouple there); every other damping
    (bearing dampers included) is replaced. With a light ratio the peaks of the unbalance response sit on the
    critical speeds.

    Examples
    --------
    >>> from rotorlib import build_model, load_rotor
    >>> m = lightly_damped(build_model(load_rotor("data/rig.toml"), "lmm", "spring"))
    >>> bool(np.allclose(m.C, m.alpha * m.M + m.beta * m.K))
    True
    """
    m = _model(model, "lightly_damped")
    if not 0 < ratio < 1:
        raise InputError(f"lightly_damped: ratio = {ratio!r}: allowed: 0 < ratio < 1")
    h = m.n_dof // 2
    w = undamped_frequencies(m.M[:h, :h], m.K[:h, :h])[:2]
    alpha, beta = rayleigh_coefficients(w[0], w[1], ratio, ratio)
    return dataclasses.replace(m, C=alpha * m.M + beta * m.K, alpha=alpha, beta=beta)


def cantilever_error(rotor: Rotor, load: float = 10.0) -> float:
    """Relative error of the LMM shaft, clamped at its first node, under a tip load at its last: the deflection and
    slope against ``P L^3 / (3 EI)`` and ``P L^2 / (2 EI)``.

    Only the shaft's stiffness (:func:`rotorlib.lmm.lmm_shaft`, bearings left out); the shaft must be uniform (one
    ``E I`` for every lumped-mass section).

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> cantilever_error(load_rotor("data/rig.toml")) < 1e-10
    True
    """
    checks.rotor(rotor, "cantilever_error", model=False)
    secs = [s for s in rotor.sections if s.lmm]
    ei = {s.E * s.I for s in secs}
    if len(ei) != 1:
        raise InputError(f"{rotor.name}: cantilever_error: {len(ei)} different EI along the shaft: allowed: a uniform "
                         "shaft")
    EI = ei.pop()
    L = sum(s.length for s in secs)
    _, _, Kx, _, _ = lmm_shaft(rotor)
    n = Kx.shape[0]
    free = np.arange(2, n)
    u = np.linalg.solve(Kx[np.ix_(free, free)], np.eye(n)[free, n - 2] * load)
    tip, slope = u[-2], u[-1]
    return float(max(abs(tip / (load * L**3 / (3 * EI)) - 1), abs(slope / (load * L**2 / (2 * EI)) - 1)))


def harmonic_amplitudes(q: np.ndarray, steps_per_rev: int) -> np.ndarray:
    """Complex amplitudes ``Q`` with ``q = Re(Q exp(i tau))`` of records over whole revolutions.

    ``q`` is ``(samples, n)``, sample ``r`` at ``tau = 2 pi r / steps_per_rev``. The plain projection, without the
    window of :meth:`rotorlib.sweeps.Sweep.harmonic_amplitude`: it keeps the phase, and over whole revolutions of a
    steady periodic response it is exact.

    Examples
    --------
    >>> tau = 2 * np.pi * np.arange(64) / 16
    >>> Q = harmonic_amplitudes(np.cos(tau - 0.5)[:, None], 16)
    >>> bool(np.isclose(Q[0], np.exp(-0.5j)))
    True
    """
    n = checks.positive_int(steps_per_rev, "harmonic_amplitudes", "steps_per_rev")
    q = np.asarray(q, dtype=float)
    if q.ndim != 2 or q.shape[0] % n:
        raise InputError(f"harmonic_amplitudes: q of shape {q.shape}: allowed: (samples, n) over whole revolutions "
                         f"of {n} samples")
    tau = 2 * np.pi * np.arange(q.shape[0]) / n
    return 2 * np.mean(q * np.exp(-1j * tau)[:, None], axis=0)


@dataclass
class LinearResponseCheck:
    """Newmark's steady unbalance response of a linear rotor against the frequency-domain solution.

    Attributes
    ----------
    speeds_rpm : ndarray
    steps : tuple of int
    dofs : tuple of str
    errors : dict
        Step count -> ``(n_speeds,)`` largest ``|Q_newmark / Q_exact - 1|`` over the DOFs (amplitude and phase).
    """

    speeds_rpm: np.ndarray
    steps: tuple[int, ...]
    dofs: tuple[str, ...]
    errors: dict[int, np.ndarray]


def linear_response_errors(model: LinearModel, speeds_rpm, steps: Sequence[int], dofs: Sequence[str], *,
                           revolutions: int = 4, discard: int = 1000) -> LinearResponseCheck:
    """Integrate a linear model at each speed and step count and compare its 1x amplitudes with the exact ones.

    Parameters
    ----------
    model
        A linear model (oil films as their stand-ins: ``journal="spring"``), gravity-free for a steady state about 0.
    speeds_rpm
        Speeds (rev/min).
    steps
        Step counts per revolution, ascending.
    dofs
        DOFs compared.
    revolutions, discard
        Recorded revolutions (whole), after ``discard`` revolutions of transient.

    Examples
    --------
    >>> from rotorlib import build_model, load_rotor
    >>> lin = build_model(load_rotor("data/rig.toml").replace(gravity=0.0), "lmm", "spring")
    >>> chk = linear_response_errors(lin, [4000.0], (64, 128), ("x4",), discard=300)
    >>> round(float(chk.errors[64][0] / chk.errors[128][0]), 1)    # second order: a quarter per halving
    4.0
    """
    m = _model(model, "linear_response_errors")
    speeds = checks.speeds(speeds_rpm, "linear_response_errors")
    steps = _steps(steps, "linear_response_errors")
    dofs = tuple(checks.text_sequence(dofs, "linear_response_errors", "dofs", allowed="DOF labels such as ['x4']"))
    exact = unbalance_response(m, speeds, dofs).Q
    errors = {}
    for n in steps:
        res = integrate_batch(m, speeds, revolutions=revolutions, steps_per_rev=n, discard=discard, dofs=dofs)
        errors[n] = np.array([np.max(np.abs(harmonic_amplitudes(res.q[i], n) / exact[i] - 1))
                              for i in range(speeds.size)])
    return LinearResponseCheck(speeds, steps, dofs, errors)


def undamped_energy_drift(rotor: Rotor, speed_rpm: float, revolutions: int, steps_per_rev: int,
                          seed: int = 1) -> np.ndarray:
    """``|E / E0 - 1|`` at every step of the rotor's undamped free vibration from a random state.

    The rotor without gravity, unbalance and damping of any kind (Rayleigh and bearing dampers), its oil films as
    their stand-ins; the start is random (numpy ``default_rng(seed)``: displacements ~1e-6 m, velocities ~1e-4 m/s).

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> drift = undamped_energy_drift(load_rotor("data/rig.toml"), 5000.0, revolutions=5, steps_per_rev=64)
    >>> drift.shape, bool(drift.max() < 1e-10)
    ((320,), True)
    """
    where = "undamped_energy_drift"
    checks.rotor(rotor, where, model=False)
    free = build_model(rotor.replace(gravity=0.0, damping=None, unbalances=()), "lmm", "spring")
    free = dataclasses.replace(free, C=np.zeros_like(free.C))  # the bearing dampers too
    rng = np.random.default_rng(seed)
    q0 = np.zeros((1, 2, free.n_dof))
    q0[0, 0] = rng.normal(size=free.n_dof) * 1e-6
    q0[0, 1] = rng.normal(size=free.n_dof) * 1e-4
    labels = tuple(f"{d}{n}" for plane in (("x", "thy"), ("y", "thx")) for n in free.nodes if n is not None
                   for d in plane)
    res = integrate_batch(free, np.array([checks.speed_rpm(speed_rpm, where)]), revolutions=revolutions,
                          steps_per_rev=steps_per_rev, dofs=labels, initial=q0)
    order = np.argsort([free.dof(d) for d in labels])  # back into DOF order
    qq, vv = res.q[0][:, order], res.qdot[0][:, order]
    energy = 0.5 * np.einsum("ti,ij,tj->t", vv, free.M, vv) + 0.5 * np.einsum("ti,ij,tj->t", qq, free.K, qq)
    return np.abs(energy / energy[0] - 1)


def step_halving_errors(rotor: Rotor, speed_rpm: float, steps: Sequence[int], gamma: float = 0.0, *,
                        revolutions: int = 2, reference_steps: int = 2048) -> np.ndarray:
    """Largest ``|q - q_ref| / c`` over the first revolutions from the static equilibrium, at each step count.

    ``q_ref`` is the same integration at ``reference_steps`` (a multiple of every step count), ``c`` the first
    film's clearance, the scheme :class:`~rotorlib.newmark.NewmarkScheme` ``(gamma)``. The observed order between
    successive counts is ``log2(e[k] / e[k + 1])``.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> e = step_halving_errors(load_rotor("data/rig.toml"), 4000.0, (128, 256), revolutions=1, reference_steps=1024)
    >>> round(float(np.log2(e[0] / e[1])))     # second order
    2
    """
    where = "step_halving_errors"
    checks.rotor(rotor, where, model=False)
    steps = _steps(steps, where)
    ref_n = checks.positive_int(reference_steps, where, "reference_steps")
    if any(ref_n % n for n in steps):
        raise InputError(f"{where}: reference_steps = {ref_n}: allowed: a multiple of every step count {steps}")
    c = rotor.journals[0].clearance
    scheme = NewmarkScheme(gamma)
    ref = integrate(rotor, speed_rpm, revolutions=revolutions, steps_per_rev=ref_n, scheme=scheme).q
    return np.array([np.abs(integrate(rotor, speed_rpm, revolutions=revolutions, steps_per_rev=n,
                                      scheme=scheme).q - ref[:: ref_n // n]).max() / c for n in steps])


@dataclass
class Dop853Comparison:
    """The Newmark integration against DOP853, revolution by revolution.

    Attributes
    ----------
    speeds_rpm : tuple of float
    steps : tuple of int
    revolutions : int
    per_revolution : dict
        ``(speed, steps)`` -> ``(revolutions,)`` largest ``|q - q_DOP853| / c`` over the recorded DOFs within each
        revolution.
    newton_mean : dict
        ``(speed, steps)`` -> mean Newton iterations per step.
    """

    speeds_rpm: tuple[float, ...]
    steps: tuple[int, ...]
    revolutions: int
    per_revolution: dict[tuple[float, int], np.ndarray]
    newton_mean: dict[tuple[float, int], float]

    def worst(self, speed_rpm: float, steps: int) -> float:
        """Largest difference over all revolutions (over the clearance)."""
        return float(self.per_revolution[float(speed_rpm), steps].max())


def dop853_comparison(rotor: Rotor, speeds_rpm: Sequence[float], steps: Sequence[int], revolutions: int, *,
                      samples_per_rev: int = 128, cache: bool = True) -> Dop853Comparison:
    """Integrate each speed from the static equilibrium by Newmark and by DOP853 and compare the records.

    DOP853 runs at ``rtol = 1e-10``, ``atol = 1e-12`` c with twice ``samples_per_rev`` output samples (its runs take
    seconds each: with ``cache`` they are kept on disk, keyed by their inputs and rotorlib's source); both are
    compared at ``samples_per_rev`` samples per revolution, which divides every step count.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> d = dop853_comparison(load_rotor("data/rig.toml"), [6000.0], (256,), revolutions=2, cache=False)
    >>> d.per_revolution[6000.0, 256].shape, d.worst(6000.0, 256) < 1e-3
    ((2,), True)
    """
    where = "dop853_comparison"
    checks.rotor(rotor, where, model=False)
    steps = _steps(steps, where)
    spr = checks.positive_int(samples_per_rev, where, "samples_per_rev")
    revs = checks.positive_int(revolutions, where, "revolutions")
    if any(n % spr for n in steps):
        raise InputError(f"{where}: samples_per_rev = {spr}: allowed: a divisor of every step count {steps}")
    c = rotor.journals[0].clearance
    speeds = tuple(float(s) for s in speeds_rpm)
    per_rev, newton = {}, {}
    for s in speeds:
        ref = memoize("dop853", {"rotor": rotor.fingerprint(), "speed": s, "revolutions": revs, "samples": 2 * spr},
                      lambda s=s: integrate_ivp(rotor, s, revolutions=revs, samples_per_rev=2 * spr, rtol=1e-10,
                                                atol=1e-12), cache=cache).q[::2]
        for n in steps:
            a = integrate(rotor, s, revolutions=revs, steps_per_rev=n)
            dist = np.abs(a.q[:: n // spr] - ref).max(axis=1) / c
            per_rev[s, n] = dist.reshape(revs, spr).max(axis=1)
            newton[s, n] = a.newton_mean
    return Dop853Comparison(speeds, steps, revs, per_rev, newton)


def period_two_amplitude(result: TimeResult, clearance: float) -> np.ndarray:
    """Half the distance between successive once-per-revolution points of a journal's record, over ``clearance``.

    For a period-2 motion this is its amplitude at the section; for a period-1 motion it tends to 0. ``result``
    records the journal's x and y only (the default of :func:`rotorlib.newmark.integrate`).

    Examples
    --------
    >>> t = np.arange(64)
    >>> q = np.stack([np.cos(np.pi * t / 8), np.zeros(64)], axis=1)     # period 2: one turn in 16 samples
    >>> r = TimeResult(1000.0, t / 1.0, ("x5", "y5"), q, q, 8, 1.0)
    >>> period_two_amplitude(r, 1.0).tolist()
    [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
    """
    if not isinstance(result, TimeResult) or result.q.shape[1] != 2:
        raise InputError("period_two_amplitude: result: allowed: a TimeResult of the journal's x and y")
    pts = poincare_section(result.q.T, result.steps_per_rev).T
    return np.hypot(*(pts[1:] - pts[:-1]).T) / 2 / clearance

