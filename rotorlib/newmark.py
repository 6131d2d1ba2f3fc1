"""Implicit Newmark integration of the rotor with the nonlinear oil film (paper Eqs. (14)-(23)).

The equation integrated is the dimensionless Eq. (14), ``M' u'' + C' u' + K' u = F'`` with ``tau = Omega t``,
``u = q / c`` and ``M' = Omega^2 M``, ``C' = Omega (Omega J + C)``, ``K' = K``, ``F' = (F_e + F_g + F_b) / c``. The
bearing force ``F_b = sigma(Omega) f(u_b, u_b')`` is taken at the new step (fully implicit, as Eq. (19) states) and
iterated to convergence inside each step by Newton's method on the two journal DOFs:

* the linear part is factorised once per speed. Eq. (22) with ``M' u''_n`` taken from the equation of motion at
  step n gives ``u_{n+1} = P [u_n; u'_n; u''_n] + w(tau_{n+1}) + a3 w(tau_n) + Q (f_{n+1} + a3 f_n)`` with
  ``P = K*^-1 [a0 M' + a1 C' - a3 K, a2 M' + (a4 - a3) C', a5 C']`` and ``Q = K*^-1 B sigma / c``; for the
  paper's gamma = 0, ``a5 = 0`` and the acceleration drops out (two matrix products per step instead of three);
* the journal position ``z`` then solves ``z - z_lin - Q_b f(z, a1 z + h) = 0`` (``h`` from Eq. (18)), a 2x2
  Newton iteration with the analytic Capone Jacobian.

Many speeds are integrated together by one compiled kernel (numba, parallel over speeds). The paper's Eq. (22)
writes the bracket before the matrix (``[...] M'``); it means ``M' [...]``. Its Eq. (5) prints 21 entries with
``F_by5`` in position 20; in the 20-DOF order of Eq. (A.1) the journal's y is entry 19 (index 18), as in Eq. (4).
The paper states no step size, record length, initial state or treatment of the implicit film force: those are ours
(128 steps per revolution from the convergence study of notebook 01; static equilibrium start; Newton per step).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

from . import checks
from .bearings import film_model
from .description import Rotor
from .errors import ContactError, DivergenceError, InputError
from .filmstep import (
    CONTACT_ECCENTRICITY,
    NEWTON_MAXITER,
    STATUS_CONTACT,
    STATUS_NEWTON,
    STATUS_NONFINITE,
    STATUS_OK,
    film_arrays,
    films_step,
    newmark_update,
    record_stop,
    start_forces,
    wall_limit,
)
from .model import LinearModel, build_model
from .record import SpeedRecord
from .settings import PROTOCOL
from .units import rpm_to_rad_s

__all__ = ["CONTACT_ECCENTRICITY", "BatchResult", "NewmarkScheme", "TimeResult", "integrate", "integrate_batch"]

@dataclass(frozen=True)
class NewmarkScheme:
    """Newmark parameters of Eq. (23): ``alpha = (1 + gamma)^2 / 4``, ``delta = 1/2 + gamma`` (gamma >= 0).

    ``gamma = 0`` (the paper's choice) is the average-acceleration (trapezoidal) rule: second order, no numerical
    damping, energy-conserving for linear undamped systems. ``gamma > 0`` damps high frequencies, first order.

    Examples
    --------
    >>> s = NewmarkScheme()
    >>> s.alpha, s.delta
    (0.25, 0.5)
    """

    gamma: float = 0.0

    def __post_init__(self) -> None:
        if not (math.isfinite(self.gamma) and self.gamma >= 0):
            raise InputError(f"Newmark gamma = {self.gamma}: allowed: gamma >= 0 (Eq. (23), unconditional stability)")

    @property
    def alpha(self) -> float:
        return (1 + self.gamma) ** 2 / 4

    @property
    def delta(self) -> float:
        return 0.5 + self.gamma


@numba.njit(cache=True, parallel=True, fastmath={"reassoc", "contract"})
def _kernel(P, wc, ws, wg, Q, state0, g_init, dtau, coef, n_steps, n_skip, rec_idx, fdofs, rho, kinds,
            e_contact, e_wall, out_u, out_v, status, fail_step, fail_value, fail_film, newton_total):
    """Integrate every speed s of the batch from state0[s] = [u, u', u''] at tau = 0 (dimensionless).

    ``P[s] = [P_u, P_v, P_a]`` (module docstring); coef = (a0, ..., a5) of Eqs. (17)-(18). The films (``fdofs``,
    ``rho``, ``kinds``; none for a linear rotor) enter through :func:`rotorlib.filmstep.films_step`, with
    ``Q[s]`` their influence columns. Steps n_skip .. n_steps are recorded (u and u' at rec_idx), so that sample 0
    falls on a revolution boundary; u' only if ``out_v`` has room for it (an ``out_v`` with 0 samples records
    none). Contact stops a speed as :func:`rotorlib.filmstep._contact_flag` says, ``fail_film`` naming the film.
    The outputs need no filling beforehand: the rows a failed speed did not reach are set to NaN here (so the first
    touch of a large output is parallel).
    """
    n_speeds = P.shape[0]
    n = P.shape[1]
    a0, a1, a2, a3, a4, a5 = coef[0], coef[1], coef[2], coef[3], coef[4], coef[5]
    use_acc = a5 != 0.0  # with gamma = 0 (a5 = 0) the step needs no acceleration: two matrix products, not three
    n_out = rec_idx.shape[0]
    rec_v = out_v.shape[1] > 0
    m = kinds.shape[0]
    k2 = 2 * m
    for s in numba.prange(n_speeds):
        st = state0[s].copy()
        un = np.empty(n)
        g = g_init[s].copy()
        gp = g_init[s].copy()  # force at the step before (for the predictor)
        work = np.empty((7 + 3 * k2, k2))
        Qloc = Q[s].copy()  # this speed's film columns, one array for the whole run (no view per step)
        total = 0
        status[s] = STATUS_OK
        fail_film[s] = -1
        if n_skip == 0:
            for mm in range(n_out):
                out_u[s, 0, mm] = st[rec_idx[mm]]
                if rec_v:
                    out_v[s, 0, mm] = st[n + rec_idx[mm]]
        c_old = 1.0
        s_old = 0.0
        for k in range(1, n_steps + 1):
            tau = k * dtau
            c_t = math.cos(tau)
            s_t = math.sin(tau)
            cc = c_t + a3 * c_old
            ss = s_t + a3 * s_old
            c_old = c_t
            s_old = s_t
            # one film: its force in locals for the loop (from the array, every row would reload it: the compiler
            # cannot tell that un does not alias g)
            g0 = g[0] if m == 1 else 0.0
            g1 = g[1] if m == 1 else 0.0
            for i in range(n):
                acc = wc[s, i] * cc + ws[s, i] * ss + (1.0 + a3) * wg[s, i]
                if m == 1:
                    acc += a3 * (Q[s, i, 0] * g0 + Q[s, i, 1] * g1)
                else:
                    for c in range(k2):
                        acc += a3 * Q[s, i, c] * g[c]
                for j in range(2 * n):
                    acc += P[s, i, j] * st[j]
                if use_acc:
                    for j in range(n):
                        acc += P[s, i, 2 * n + j] * st[2 * n + j]
                un[i] = acc
            if m > 0:
                flag, film, e, it = films_step(un, Qloc, st, 0, st, n, st, 2 * n, fdofs, rho, kinds, a1, a4, a5,
                                               1.0, a1, dtau, g, gp, e_contact, e_wall, work)
                total += it
                if flag != STATUS_OK:
                    record_stop(status, fail_step, fail_value, fail_film, s, flag, k, e, film)
                    break
            if not newmark_update(un, st, 0, st, n, st, 2 * n, a0, a1, a2, a3, a4, a5, use_acc):
                record_stop(status, fail_step, fail_value, fail_film, s, STATUS_NONFINITE, k, np.nan, -1)
                break
            if k >= n_skip:
                r = k - n_skip
                for mm in range(n_out):
                    out_u[s, r, mm] = st[rec_idx[mm]]
                    if rec_v:
                        out_v[s, r, mm] = st[n + rec_idx[mm]]
        if status[s] != STATUS_OK:  # the samples from the failed step on were never written
            for r in range(max(fail_step[s] - n_skip, 0), out_u.shape[1]):
                for mm in range(n_out):
                    out_u[s, r, mm] = np.nan
                    if rec_v:
                        out_v[s, r, mm] = np.nan
        newton_total[s] = total


@dataclass
class BatchResult:
    """Raw output of :func:`integrate_batch` (no exceptions: each speed has its own status).

    Attributes
    ----------
    speeds_rpm : ndarray
    dofs : tuple of str
    tau : ndarray
        Dimensionless time of each recorded sample (shaft angle, rad).
    q, qdot : ndarray
        ``(n_speeds, n_samples, n_dofs)`` displacements (m) and velocities (m/s); NaN after a failure. ``qdot`` is
        None when velocities were not asked for.
    status : ndarray of int
        0 ok, 1 contact with the bearing wall (including a Newton failure next to it), 2 Newton did not converge
        away from the wall, 3 non-finite state.
    fail_time_s, fail_value : ndarray
        When a failed speed failed and the eccentricity ratio then (NaN where fine).
    newton_mean : ndarray
        Mean Newton iterations per step.
    contact_eccentricity : float
        The contact limit the run used.
    clearance_m : float or None
        The reference clearance ``c_ref`` of the dimensionless integration: the first oil film's (None without one).
    node : int or None
        The node of a rotor's only oil film (None with none or several: :attr:`film_nodes` has them all).
    fail_film : ndarray of int
        Index (into :attr:`film_names`) of the film that touched or failed, -1 where none did.
    film_names, film_nodes, film_clearances_m : tuple
        Each oil film's name, node and radial clearance (m), in the rotor's order.
    """

    speeds_rpm: np.ndarray
    dofs: tuple[str, ...]
    tau: np.ndarray
    q: np.ndarray
    qdot: np.ndarray | None
    status: np.ndarray
    fail_time_s: np.ndarray
    fail_value: np.ndarray
    newton_mean: np.ndarray
    contact_eccentricity: float = CONTACT_ECCENTRICITY
    clearance_m: float | None = None
    node: int | None = None
    fail_film: np.ndarray | None = None
    film_names: tuple[str, ...] = ()
    film_nodes: tuple[int, ...] = ()
    film_clearances_m: tuple[float, ...] = ()

    def error(self, i: int) -> Exception | None:
        """The exception speed ``i`` would have raised alone (None if it ran to the end)."""
        st, spd = int(self.status[i]), float(self.speeds_rpm[i])
        if st == STATUS_OK:
            return None
        j = int(self.fail_film[i]) if self.fail_film is not None else -1
        return step_failure(st, float(self.fail_value[i]), spd, float(self.fail_time_s[i]), j, self.film_names,
                            self.film_nodes, self.film_clearances_m, self.contact_eccentricity)


def step_failure(status: int, value: float, speed_rpm: float, time_s: float, film: int, names: tuple[str, ...],
                 nodes: tuple[int, ...], clearances_m: tuple[float, ...],
                 contact_eccentricity: float) -> ContactError | DivergenceError:
    """The exception of a kernel run that stopped with ``status`` (not :data:`STATUS_OK`) at ``value`` (e/c), at
    ``speed_rpm`` and ``time_s``, ``film`` the index of the film that failed (-1: none), the films' names, nodes
    and clearances in the rotor's order."""
    j = film
    several = len(names) > 1
    if status == STATUS_CONTACT:
        return _contact_error(value, speed_rpm, time_s, contact_eccentricity, clearances_m[j] if j >= 0 else None,
                              nodes[j] if j >= 0 else None, names[j] if j >= 0 and several else None)
    if status == STATUS_NEWTON:
        which = f"film {names[j]}" if j >= 0 and several else "the journal"
        detail = (f"Newton iteration on {which} did not converge in {NEWTON_MAXITER} iterations at "
                  f"eccentricity ratio {value:.4g} (the film is too steep there for this step: "
                  "more steps per revolution may help)")
    else:
        detail = "the state became non-finite"
    return DivergenceError(speed_rpm, time_s, detail)


def _contact_error(e: float, speed_rpm: float, time_s: float, contact_eccentricity: float,
                   clearance_m: float | None, node: int | None, bearing: str | None = None) -> ContactError:
    """The :class:`ContactError` of a run stopped with status contact at eccentricity ratio ``e``.

    A converged step stops at ``e >= contact_eccentricity``; a contact below that limit can only be a Newton
    failure next to the wall (:func:`rotorlib.filmstep._contact_flag`), reported against the limit it passed.
    """
    newton = e < contact_eccentricity
    limit = wall_limit(contact_eccentricity) if newton else contact_eccentricity
    return ContactError(e, speed_rpm, time_s, clearance_m=clearance_m, node=node, limit=limit, newton=newton,
                        bearing=bearing)


def _coefficients(scheme: NewmarkScheme, dtau: float) -> np.ndarray:
    a, d = scheme.alpha, scheme.delta
    return np.array([1 / (a * dtau**2), d / (a * dtau), 1 / (a * dtau), 1 / (2 * a) - 1, d / a - 1,
                     dtau * (d / (2 * a) - 1)])


@dataclass(frozen=True)
class StepOperators:
    """The linear part of the Newmark map at each speed of a batch (module docstring), in tau and units of ``c``.

    ``P`` ``(n_speeds, n, 3n)``, ``wc``/``ws``/``wg`` ``(n_speeds, n)`` the cosine, sine and static forcing
    columns, ``Q`` ``(n_speeds, n, 2m)`` the films' influence columns (times ``sigma_j / c``); ``c``, ``fdofs``,
    ``rho``, ``kinds`` from :func:`rotorlib.filmstep.film_arrays`; ``omega`` (rad/s), ``forcing`` ``(n_speeds, n,
    3)``, ``Mp``, ``Cp``, ``K`` the dimensionless matrices of Eq. (14) and ``sig`` ``(n_speeds, m)`` each film's
    sigma. Built by :func:`step_operators` for the integrators and the shooting of :mod:`rotorlib.periodic`.
    """

    P: np.ndarray
    wc: np.ndarray
    ws: np.ndarray
    wg: np.ndarray
    Q: np.ndarray
    coef: np.ndarray
    films: tuple
    c: float
    fdofs: np.ndarray
    rho: np.ndarray
    kinds: np.ndarray
    omega: np.ndarray
    forcing: np.ndarray
    Mp: np.ndarray
    Cp: np.ndarray
    K: np.ndarray
    sig: np.ndarray
    speeds_rpm: np.ndarray

    def start(self, u0: np.ndarray, v0: np.ndarray, contact_eccentricity: float) -> tuple[np.ndarray, np.ndarray]:
        """The kernel's start at ``tau = 0`` from ``u0``, ``v0`` ``(n_speeds, n)`` (over ``c``, per tau): the state
        ``[u, u', u'']`` with ``u''`` from the equation of motion, and each film's force over its sigma there.

        Raises :class:`ContactError` (speed, film) where a journal starts at or past its wall (the film force is
        not defined there).
        """
        n_s, n = u0.shape
        g_init = start_forces(self.films, self.fdofs, self.rho, u0, v0, self.speeds_rpm, contact_eccentricity)
        f0 = self.forcing[:, :, 0] + self.forcing[:, :, 2]  # cos(0) = 1, sin(0) = 0
        for j in range(len(self.films)):
            jx, jy = self.fdofs[j]
            fb = np.zeros((n_s, n))
            fb[:, jx] = self.sig[:, j] / self.c * g_init[:, 2 * j]
            fb[:, jy] = self.sig[:, j] / self.c * g_init[:, 2 * j + 1]
            f0 = f0 + fb
        acc0 = np.linalg.solve(self.Mp, f0[..., None] - (self.Cp @ v0[..., None]) - (self.K @ u0[..., None]))[..., 0]
        return np.ascontiguousarray(np.concatenate([u0, v0, acc0], axis=1)), np.ascontiguousarray(g_init)


def step_operators(model: LinearModel, speeds: np.ndarray, dtau: float,
                   scheme: NewmarkScheme | None = None) -> StepOperators:
    """Factorise the linear part of the Newmark step at each speed (Eq. (22); :class:`StepOperators`).

    Examples
    --------
    >>> import numpy as np
    >>> from rotorlib import build_model, load_rotor
    >>> op = step_operators(build_model(load_rotor("data/rig.toml"), "lmm", "oil"), np.array([3000.0]), np.pi / 64)
    >>> op.P.shape, op.Q.shape, op.fdofs.tolist()
    ((1, 20, 60), (1, 20, 2), [[8, 18]])
    """
    scheme = scheme or NewmarkScheme()
    coef = _coefficients(scheme, dtau)
    a0, a1, a2, a3, a4, a5 = coef
    n, n_s = model.n_dof, len(speeds)
    films = model.films
    m_f = len(films)
    c, fdofs, rho, kinds = film_arrays(model)  # u = q / c, c the first film's clearance
    omega = rpm_to_rad_s(speeds)
    Fc, Fs = model.unbalance_force()
    Fg = model.static_force()
    M, J = model.M, model.J
    Mp = omega[:, None, None] ** 2 * M[None]
    if model.tabulated:  # linear bearings tabulated against speed: their coefficients at each speed
        K = np.stack([model.K_at(sp) for sp in speeds])
        Cp = omega[:, None, None] * (omega[:, None, None] * J[None] + np.stack([model.C_at(sp) for sp in speeds]))
    else:
        K = model.K[None]
        Cp = omega[:, None, None] * (omega[:, None, None] * J[None] + model.C[None])
    Kstar = a0 * Mp + a1 * Cp + K
    # Eq. (22) with M' u''_n replaced by the equation of motion at step n (it holds exactly after each step):
    # F* = F'_{n+1} + a3 F'_n + (a0 M' + a1 C' - a3 K) u + (a2 M' + (a4 - a3) C') u' + a5 C' u''
    rhs = np.concatenate([a0 * Mp + a1 * Cp - a3 * K, a2 * Mp + (a4 - a3) * Cp, a5 * Cp], axis=2)
    P = np.linalg.solve(Kstar, rhs)
    forcing = np.stack([
        omega[:, None] ** 2 * Fc[None] / c,
        omega[:, None] ** 2 * Fs[None] / c,
        np.broadcast_to(Fg / c, (n_s, n)),
    ], axis=2)
    W = np.linalg.solve(Kstar, forcing)
    wc, ws, wg = (np.ascontiguousarray(W[:, :, i]) for i in range(3))
    Q = np.zeros((n_s, n, 2 * m_f))
    if films:
        B = np.zeros((n, 2 * m_f))
        for j in range(m_f):
            B[fdofs[j, 0], 2 * j] = B[fdofs[j, 1], 2 * j + 1] = 1.0
        # sigma_j / c_ref: film j's force over its sigma, in the units of u
        sig = np.array([[film_model(j.model).scale(j, w) for j in films] for w in omega])
        Q = np.linalg.solve(Kstar, np.broadcast_to(B, (n_s, n, 2 * m_f))) * np.repeat(sig / c, 2, axis=1)[:, None, :]
    else:
        sig = np.zeros((n_s, 0))
    return StepOperators(np.ascontiguousarray(P), wc, ws, wg, np.ascontiguousarray(Q), coef, films, c, fdofs, rho,
                         kinds, omega, forcing, Mp, Cp, K, sig, np.asarray(speeds, dtype=float))


# what initial_offset allows (integrate, sweep, run-ups)
OFFSET = "(x, y): two finite numbers, the journal's offset in units of the clearance"


def _check_common(speeds: np.ndarray, steps_per_rev: int, revolutions: float, discard: float,
                  where: str = "integrate") -> None:
    if speeds.ndim != 1 or speeds.size == 0:
        raise InputError(f"{where}: speeds_rpm: allowed: one speed or a 1-D sequence of speeds (rev/min)")
    bad = ~np.isfinite(speeds) | (speeds <= 0)
    if bad.any():
        raise InputError(f"{where}: speed {float(speeds[bad][0])!r} rev/min (index {int(np.argmax(bad))}): allowed: "
                         "speeds > 0")
    checks.positive_int(steps_per_rev, where, "steps_per_rev", low=8)
    checks.finite(revolutions, where, "revolutions", low=0, low_open=True,
                  allowed="a number of recorded revolutions > 0")
    whole = "a whole number of discarded revolutions >= 0 (recording starts at shaft angle 0)"
    if not checks.finite(discard, where, "discard", low=0, allowed=whole).is_integer():
        raise InputError(f"{where}: discard = {discard!r}: allowed: {whole}")


def integrate_batch(
    model: LinearModel,
    speeds_rpm: np.ndarray,
    revolutions: float,
    steps_per_rev: int,
    discard: float = 0.0,
    dofs: tuple[str, ...] | None = None,
    scheme: NewmarkScheme | None = None,
    initial: np.ndarray | None = None,
    contact_eccentricity: float = CONTACT_ECCENTRICITY,
    velocities: bool = True,
    out: np.ndarray | None = None,
) -> BatchResult:
    """Integrate ``model`` at each speed from its initial state; the engine behind :func:`integrate` and sweeps.

    Parameters
    ----------
    model
        Built with ``journal="oil"`` for the nonlinear bearing (or any linear configuration).
    speeds_rpm
        Shaft speeds, each integrated independently.
    revolutions, discard
        Recorded and discarded (transient) revolutions; ``discard`` is whole, so recording starts at shaft angle 0.
        Sample ``r`` is at ``tau = 2 pi (discard + r / steps_per_rev)``.
    steps_per_rev
        Newmark steps per revolution, ``dtau = 2 pi / steps_per_rev``.
    dofs
        Labels of the recorded DOFs (``"x5"``, ``"y4"``...), default the journal's (or every node's) x and y.
    scheme
        Newmark parameters (default gamma = 0, the paper's).
    initial
        ``(n_speeds, 2, n_dof)`` displacement (m) and velocity (m/s) at t = 0; default: at rest at the origin. Use
        :func:`rotorlib.statics.static_equilibrium` states (our start; the paper states none).
    contact_eccentricity
        Eccentricity ratio counted as contact with the wall: default :data:`CONTACT_ECCENTRICITY` = 0.99, a
        minimum film of 1 % of the clearance (3 um on the rig); 0.95 asks for 5 %, 1 lets the film run to
        the wall (a Newton failure past 0.98 is contact still). A speed that reaches it stops with status 1.
    velocities
        Record the velocities too (``qdot``); False saves their memory and time (``qdot`` is then None).
    out
        Optional C-contiguous float64 array ``(n_speeds, n_samples, n_dofs)`` that receives the displacements and
        is returned as ``q`` (a sweep writes its chunks straight into one result this way, with no copy).
    """
    contact_eccentricity = checks.contact_eccentricity(contact_eccentricity, "integrate_batch")
    speeds = np.atleast_1d(np.asarray(speeds_rpm, dtype=float))
    _check_common(speeds, steps_per_rev, revolutions, discard)
    scheme = scheme or NewmarkScheme()
    dofs = tuple(dofs) if dofs is not None else _default_dofs(model)
    rec_idx = np.array([model.dof(d) for d in dofs], dtype=np.int64)
    n = model.n_dof
    n_s = len(speeds)
    steps_per_rev = int(steps_per_rev)
    n_skip = round(discard * steps_per_rev)
    n_rec = round(revolutions * steps_per_rev)
    dtau = 2 * np.pi / steps_per_rev
    op = step_operators(model, speeds, dtau, scheme)
    coef = op.coef
    films, m_f, c, fdofs, rho, kinds, omega = op.films, len(op.films), op.c, op.fdofs, op.rho, op.kinds, op.omega
    # initial state in tau units: u = q / c, u' = qdot / (c Omega); u'' from the equation of motion at tau = 0
    if initial is None:
        initial = np.zeros((n_s, 2, n))
    initial = np.asarray(initial, dtype=float)
    if initial.shape != (n_s, 2, n):
        raise InputError(f"initial has shape {initial.shape}: allowed: (n_speeds, 2, n_dof) = {(n_s, 2, n)}")
    u0 = initial[:, 0] / c
    v0 = initial[:, 1] / (c * omega[:, None])
    state0, g_init = op.start(u0, v0, contact_eccentricity)

    shape = (n_s, n_rec, len(dofs))
    if out is None:
        out_u = np.empty(shape)
    elif out.shape != shape or out.dtype != np.float64 or not out.flags.c_contiguous or not out.flags.writeable:
        raise InputError(f"out: {out.shape} {out.dtype} array: allowed: a writeable C-contiguous float64 array "
                         f"of shape {shape}")
    else:
        out_u = out
    out_v = np.empty(shape if velocities else (n_s, 0, len(dofs)))
    status = np.zeros(n_s, dtype=np.int64)
    fail_step = np.zeros(n_s, dtype=np.int64)
    fail_value = np.full(n_s, np.nan)
    fail_film = np.full(n_s, -1, dtype=np.int64)
    newton_total = np.zeros(n_s, dtype=np.int64)
    _kernel(op.P, op.wc, op.ws, op.wg, op.Q, state0, g_init,
            dtau, coef, n_skip + n_rec - 1, n_skip, rec_idx, fdofs, rho, kinds, float(contact_eccentricity),
            wall_limit(contact_eccentricity), out_u, out_v, status, fail_step, fail_value, fail_film, newton_total)
    tau = (n_skip + np.arange(n_rec)) * dtau
    fail_time = np.where(status != STATUS_OK, fail_step * dtau / omega, np.nan)
    steps_done = np.where(status == STATUS_OK, n_skip + n_rec - 1, np.maximum(fail_step, 1))
    # to metres and m/s in place (the same products as out_u * c and out_v * c * omega, without new arrays)
    out_u *= c
    if velocities:
        out_v *= c
        out_v *= omega[:, None, None]
    return BatchResult(
        speeds_rpm=speeds,
        dofs=dofs,
        tau=tau,
        q=out_u,
        qdot=out_v if velocities else None,
        status=status,
        fail_time_s=fail_time,
        fail_value=fail_value,
        newton_mean=newton_total / steps_done,
        contact_eccentricity=float(contact_eccentricity),
        clearance_m=c if films else None,
        node=films[0].node if m_f == 1 else None,
        fail_film=fail_film,
        film_names=tuple(j.name for j in films),
        film_nodes=tuple(j.node for j in films),
        film_clearances_m=tuple(j.clearance for j in films),
    )


def _default_dofs(model: LinearModel) -> tuple[str, ...]:
    if model.rotor.journals:  # every film's x and y
        return tuple(f"{d}{j.node}" for j in model.rotor.journals for d in ("x", "y"))
    return tuple(f"{d}{n}" for n in range(1, model.rotor.n_nodes + 1) for d in ("x", "y")
                 if n in model._index)


@dataclass
class TimeResult:
    """Time history of one speed.

    Attributes
    ----------
    speed_rpm : float
    t : ndarray
        Time of each sample (s); sample 0 is at a whole revolution (shaft angle 0).
    dofs : tuple of str
    q, qdot : ndarray
        ``(n_samples, n_dofs)`` in m and m/s.
    steps_per_rev : int
    newton_mean : float
        Mean Newton iterations per step.
    """

    speed_rpm: float
    t: np.ndarray
    dofs: tuple[str, ...]
    q: np.ndarray
    qdot: np.ndarray
    steps_per_rev: int
    newton_mean: float

    def __getitem__(self, dof: str) -> np.ndarray:
        """Displacement history (m) of one recorded DOF."""
        if dof not in self.dofs:
            raise InputError(f"DOF {dof!r} was not recorded: allowed: {', '.join(self.dofs)}")
        return self.q[:, self.dofs.index(dof)]

    def record(self) -> SpeedRecord:
        """This history as a :class:`~rotorlib.record.SpeedRecord` (its analyses cached; no journal, clearance or
        references: a TimeResult does not carry them)."""
        return SpeedRecord(float(self.speed_rpm), np.asarray(self.t), np.asarray(self.q), tuple(self.dofs),
                           int(self.steps_per_rev))


def integrate(
    rotor: Rotor | LinearModel,
    speed_rpm: float,
    revolutions: float,
    steps_per_rev: int = PROTOCOL.steps_per_rev,
    discard: float = 0.0,
    dofs: tuple[str, ...] | None = None,
    model: str = "lmm",
    scheme: NewmarkScheme | None = None,
    initial: str | np.ndarray = "static",
    initial_offset: tuple[float, float] = (0.0, 0.0),
    contact_eccentricity: float = CONTACT_ECCENTRICITY,
) -> TimeResult:
    """Integrate the rotor at one constant speed with the nonlinear oil film (Newmark, Eqs. (14)-(23)).

    Parameters
    ----------
    rotor
        A description (built as ``model`` with the journal as oil film) or an assembled model.
    speed_rpm
        Constant shaft speed (rev/min).
    revolutions, discard
        Recorded revolutions, after ``discard`` revolutions of transient.
    steps_per_rev
        Newmark steps per revolution (default the protocol's, :data:`rotorlib.settings.PROTOCOL`; see notebook 01
        for the convergence study).
    dofs
        Recorded DOFs, default the journal's x and y.
    model : {"lmm", "fem"}
    scheme
        Newmark parameters, default gamma = 0 (the paper's).
    initial : "static", "rest" or array
        ``"static"``: the static equilibrium at this speed (our assumption: the paper gives no initial
        condition); ``"rest"``: all zero; or a
        ``(2, n_dof)`` array of displacements (m) and velocities (m/s).
    initial_offset
        Added to every journal's initial x and y, in units of its clearance (a perturbation to trigger whirl in a
        rotor without unbalance).
    contact_eccentricity
        Eccentricity ratio reported as contact with the bearing wall (default :data:`CONTACT_ECCENTRICITY` = 0.99,
        a minimum film of 1 % of c: 3 um on the rig).

    Raises
    ------
    ContactError
        The journal reached the contact limit, or the Newton iteration failed next to the wall (speed, time, film
        thickness, e/c and bearing node in the message and the attributes).
    DivergenceError
        The Newton iteration failed away from the wall, or the state became non-finite.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> r = integrate(load_rotor("data/rig.toml"), 3000, revolutions=2, steps_per_rev=64)
    >>> r.q.shape, r.dofs, bool(r.newton_mean < 4)
    ((128, 2), ('x5', 'y5'), True)
    """
    speed_rpm = checks.finite(speed_rpm, "integrate", "speed_rpm", allowed="speeds > 0 rev/min (one number)")
    _check_common(np.array([speed_rpm]), steps_per_rev, revolutions, discard)
    checks.contact_eccentricity(contact_eccentricity, "integrate")
    initial_offset = checks.pair(initial_offset, "integrate", "initial_offset", allowed=OFFSET)
    if scheme is not None and not isinstance(scheme, NewmarkScheme):
        raise InputError(f"integrate: scheme = {scheme!r}: allowed: None or a NewmarkScheme")
    if dofs is not None:
        dofs = checks.text_sequence(dofs, "integrate", "dofs", allowed="DOF labels such as ('x5', 'y5')")
    checks.fits_in_memory(2 * revolutions * steps_per_rev * (len(dofs) if dofs else 2), "integrate",
                          f"revolutions = {revolutions!r} at steps_per_rev = {steps_per_rev!r}")  # q and qdot
    m = rotor if isinstance(checks.rotor(rotor, "integrate"), LinearModel) else build_model(rotor, model, "oil")
    init = _initial_states(m, np.array([float(speed_rpm)]), initial, initial_offset)
    res = integrate_batch(m, np.array([float(speed_rpm)]), revolutions, steps_per_rev, discard, dofs, scheme, init,
                          contact_eccentricity)
    err = res.error(0)
    if err is not None:
        raise err
    t = res.tau / rpm_to_rad_s(float(speed_rpm))
    return TimeResult(float(speed_rpm), t, res.dofs, res.q[0], res.qdot[0], int(steps_per_rev),
                      float(res.newton_mean[0]))


def _initial_states(model: LinearModel, speeds: np.ndarray, initial, offset) -> np.ndarray:
    n = model.n_dof
    if isinstance(initial, str):
        if initial == "rest":
            init = np.zeros((len(speeds), 2, n))
        elif initial == "static":
            from .statics import static_equilibrium

            init = np.zeros((len(speeds), 2, n))
            for i, s in enumerate(speeds):
                init[i, 0] = static_equilibrium(model, s).q
        else:
            raise InputError(f"initial = {initial!r}: allowed: 'static', 'rest' or an array (2, n_dof)")
    else:
        arr = np.asarray(initial, dtype=float)
        if arr.shape == (2, n):
            arr = np.broadcast_to(arr, (len(speeds), 2, n))
        if arr.shape != (len(speeds), 2, n):
            raise InputError(f"initial has shape {arr.shape}: allowed: (2, n_dof) = {(2, n)}")
        init = arr.copy()
    if any(offset):
        if model.journal != "oil":
            raise InputError("initial_offset moves the journal: allowed only for a model with the oil film")
        for j, (jx, jy) in zip(model.films, model.film_dofs(), strict=True):  # every film, in its own clearance
            init[:, 0, jx] += offset[0] * j.clearance
            init[:, 0, jy] += offset[1] * j.clearance
    return init
