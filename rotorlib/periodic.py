"""Periodic orbits by shooting on the Newmark map, and their Floquet multipliers.

A constant-speed run of :mod:`rotorlib.newmark` is a map: ``N`` Newmark steps take the state ``z = [u, u']``
(displacements over the first film's clearance ``c``, velocities per ``tau = Omega t``) from the start of a period
to its end, ``z -> Phi(z)``. A periodic orbit is a fixed point, ``Phi(z) = z``, found here by Newton's method
(**shooting**). Its Jacobian, the **monodromy matrix** ``dPhi/dz``, is the exact derivative of the discrete map:
each step's sensitivity follows from differentiating the converged implicit step (the film forces taken at the
new step, as the integrator takes them), with the films' analytic Jacobians; no finite differences. Its
eigenvalues are the orbit's **Floquet multipliers**: the orbit is stable when all lie inside the unit circle.

Two kinds of orbit:

* **forced** (``autonomous=False``): the unbalance response, period a whole number of revolutions
  (``period_revs``, 1 for the synchronous orbit); the orbit starts at shaft angle 0.
* **self-excited** (``autonomous=True``): the whirl or whip limit cycle of a *balanced* rotor, of unknown period
  ``T`` (in tau); the unknowns are ``z`` and ``T``, with a phase condition fixing where on the cycle it starts
  (the first film's x velocity is zero there, an extremum of its x motion). One multiplier is then 1 (a shift
  along the cycle); :attr:`PeriodicOrbit.stable` leaves it out.

The integration is the constant-speed kernel itself (:func:`rotorlib.newmark._kernel`, one integration core), so a
converged orbit is the orbit a long run of :func:`rotorlib.newmark.integrate` settles on, step for step. The
multipliers are those of the discrete map, which approximate the continuous rotor's to ``O(dtau^2)`` (trapezoidal
rule; 128 steps per revolution by default, as every analysis of the paper's rig). The scheme is the paper's
``gamma = 0`` (the step then needs no acceleration, so the state is ``[u, u']``).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numba
import numpy as np

from . import checks
from .bearings.compiled import film_force_jac
from .description import Rotor
from .errors import ContactError, InputError, RotorlibError
from .filmstep import CONTACT_ECCENTRICITY, STATUS_OK, wall_limit
from .model import LinearModel, build_model
from .newmark import _kernel, step_failure, step_operators
from .settings import PROTOCOL
from .statics import _film_model, static_equilibrium
from .units import rpm_to_rad_s

__all__ = ["ConvergenceError", "PeriodicOrbit", "periodic_orbit"]

# Newton on the shooting equations stops when its step is below this (units of c and c per tau): the orbit is then
# a fixed point of the map to round-off (the convergence is quadratic: the monodromy is the map's exact Jacobian)
SHOOT_TOL = 1e-10
SHOOT_MAXITER = 25
# a residual (units of c) below which Newton counts as converged once it stops falling (by half an iteration):
# the round-off of the period map itself, amplified where the film is steep (a whip cycle near the wall) or a
# second multiplier is near 1 (near a fold); ten times below the acceptance's 1e-6 c
STALL_RESIDUAL = 1e-7
# relative step of the one-sided differences in the period and in a continuation parameter (the only derivatives
# not propagated exactly): ~sqrt(machine epsilon), the usual choice for a first difference
FD_STEP = 1e-7


class ConvergenceError(RotorlibError):
    """Newton's method on a periodic orbit (or a continuation step) did not converge."""


@numba.njit(cache=True)
def _film_jac(U, V, k, fdofs, rho, kinds, Dp, Dv):
    """Every film's Jacobian at sample ``k`` of a trajectory, with respect to ``u`` and ``u'`` (over c, per tau):
    rows ``2j, 2j + 1`` of ``Dp`` and ``Dv`` (2 columns: the film's x and y DOF)."""
    for j in range(kinds.shape[0]):
        r = rho[j]
        jx = fdofs[j, 0]
        jy = fdofs[j, 1]
        _, _, j00, j01, j02, j03, j10, j11, j12, j13 = film_force_jac(
            kinds[j], r * U[k, jx], r * U[k, jy], r * V[k, jx], r * V[k, jy])
        Dp[2 * j, 0] = r * j00
        Dp[2 * j, 1] = r * j01
        Dp[2 * j + 1, 0] = r * j10
        Dp[2 * j + 1, 1] = r * j11
        Dv[2 * j, 0] = r * j02
        Dv[2 * j, 1] = r * j03
        Dv[2 * j + 1, 0] = r * j12
        Dv[2 * j + 1, 1] = r * j13


@numba.njit(cache=True)
def _monodromy(Pu, Pv, Q, U, V, fdofs, rho, kinds, a1, a3, a4, Phi):
    """The derivative of the end state of a trajectory ``U, V`` ``(N + 1, n)`` with respect to its start.

    One step (gamma = 0) is ``u1 = Pu u + Pv v + w + a3 Q f(u, v) + Q f(u1, v1)``, ``v1 = a1 (u1 - u) - a4 v``;
    differentiated at the converged step, with ``D = df/du``, ``E = df/dv`` at the new state and ``D0``, ``E0`` at
    the old: ``du1 = R + Q y`` with ``R = Pu du + Pv dv + Q (a3 (D0 du + E0 dv) - E (a1 du + a4 dv))`` and ``y``
    the film forces' change, ``(I - (D + a1 E) Q_f) y = (D + a1 E) R_f`` (``_f``: the rows of the film DOFs), a
    ``2m x 2m`` system. ``Phi`` ``(2n, 2n)`` receives ``d[u_N, v_N] / d[u_0, v_0]``.
    """
    n = Pu.shape[0]
    k2 = Q.shape[1]
    m = k2 // 2
    n2 = 2 * n
    Phu = np.zeros((n, n2))
    Phv = np.zeros((n, n2))
    for i in range(n):
        Phu[i, i] = 1.0
        Phv[i, n + i] = 1.0
    Dp0 = np.empty((k2, 2))
    Dv0 = np.empty((k2, 2))
    Dp1 = np.empty((k2, 2))
    Dv1 = np.empty((k2, 2))
    T0 = np.empty((k2, n2))
    A = np.empty((k2, k2))
    rhs = np.empty((k2, n2))
    _film_jac(U, V, 0, fdofs, rho, kinds, Dp0, Dv0)
    for k in range(1, U.shape[0]):
        _film_jac(U, V, k, fdofs, rho, kinds, Dp1, Dv1)
        for j in range(m):
            jx = fdofs[j, 0]
            jy = fdofs[j, 1]
            for a in range(2):
                r = 2 * j + a
                for col in range(n2):
                    T0[r, col] = (a3 * (Dp0[r, 0] * Phu[jx, col] + Dp0[r, 1] * Phu[jy, col]
                                        + Dv0[r, 0] * Phv[jx, col] + Dv0[r, 1] * Phv[jy, col])
                                  - Dv1[r, 0] * (a1 * Phu[jx, col] + a4 * Phv[jx, col])
                                  - Dv1[r, 1] * (a1 * Phu[jy, col] + a4 * Phv[jy, col]))
        R = Pu @ Phu + Pv @ Phv + Q @ T0
        for j in range(m):
            jx = fdofs[j, 0]
            jy = fdofs[j, 1]
            for a in range(2):
                r = 2 * j + a
                t0 = Dp1[r, 0] + a1 * Dv1[r, 0]
                t1 = Dp1[r, 1] + a1 * Dv1[r, 1]
                for c in range(k2):
                    A[r, c] = -(t0 * Q[jx, c] + t1 * Q[jy, c])
                A[r, r] += 1.0
                for col in range(n2):
                    rhs[r, col] = t0 * R[jx, col] + t1 * R[jy, col]
        y = np.linalg.solve(A, rhs)
        Phn = R + Q @ y
        for i in range(n):
            for col in range(n2):
                Phv[i, col] = a1 * (Phn[i, col] - Phu[i, col]) - a4 * Phv[i, col]
        Phu = Phn
        Dp0[:, :] = Dp1
        Dv0[:, :] = Dv1
    Phi[:n, :] = Phu
    Phi[n:, :] = Phv


class _Map:
    """The period map of one model at one speed and one period: the integrator's operators and a run of them."""

    def __init__(self, model: LinearModel, speed_rpm: float, period_tau: float, steps: int,
                 contact_eccentricity: float):
        self.model, self.speed_rpm, self.period_tau, self.steps = model, float(speed_rpm), float(period_tau), steps
        self.op = step_operators(model, np.array([self.speed_rpm]), self.period_tau / steps)
        self.n = model.n_dof
        self.e_contact = float(contact_eccentricity)
        self.e_wall = wall_limit(contact_eccentricity)
        op = self.op
        self.Pu = np.ascontiguousarray(op.P[0, :, :self.n])
        self.Pv = np.ascontiguousarray(op.P[0, :, self.n:2 * self.n])

    def run(self, z: np.ndarray, tangent: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """Integrate one period from ``z = [u, u']``: the trajectory ``U, V`` ``(N + 1, n)`` and the monodromy."""
        op, n = self.op, self.n
        films = op.films
        try:
            state0, g = op.start(z[None, :n], z[None, n:], self.e_contact)
        except ContactError as err:
            raise _Stop(err) from None
        N = self.steps
        rec = np.arange(n, dtype=np.int64)
        U = np.empty((1, N + 1, n))
        V = np.empty((1, N + 1, n))
        status = np.zeros(1, dtype=np.int64)
        fail_step = np.zeros(1, dtype=np.int64)
        fail_value = np.full(1, np.nan)
        fail_film = np.full(1, -1, dtype=np.int64)
        newton = np.zeros(1, dtype=np.int64)
        # one orbit is one "speed" of the parallel kernel: its thread pool would only wait (and, with another
        # process on the other core, slow a branch down fourfold: 16 s against 4 s measured)
        threads = numba.get_num_threads()
        numba.set_num_threads(1)
        try:
            _kernel(op.P, op.wc, op.ws, op.wg, op.Q, state0, g, self.period_tau / N, op.coef, N, 0, rec, op.fdofs,
                    op.rho, op.kinds, self.e_contact, self.e_wall, U, V, status, fail_step, fail_value, fail_film,
                    newton)
        finally:
            numba.set_num_threads(threads)
        if status[0] != STATUS_OK:
            raise _Stop(step_failure(int(status[0]), float(fail_value[0]), self.speed_rpm,
                                     fail_step[0] * self.period_tau / N / op.omega[0], int(fail_film[0]),
                                     tuple(j.name for j in films), tuple(j.node for j in films),
                                     tuple(j.clearance for j in films), self.e_contact))
        Phi = None
        if tangent:
            Phi = np.empty((2 * n, 2 * n))
            a1, a3, a4 = op.coef[1], op.coef[3], op.coef[4]
            _monodromy(self.Pu, self.Pv, np.ascontiguousarray(op.Q[0]), U[0], V[0], op.fdofs, op.rho, op.kinds,
                       a1, a3, a4, Phi)
        return U[0], V[0], Phi


class _Stop(Exception):
    """Internal: an integration of the period map failed (the error to report rides along)."""

    def __init__(self, error: RotorlibError):
        super().__init__(str(error))
        self.error = error


@dataclass(frozen=True)
class PeriodicOrbit:
    """A periodic orbit of the rotor at one speed, with its Floquet multipliers.

    Attributes
    ----------
    speed_rpm : float
    period_revs : float
        The period in shaft revolutions (1 for the synchronous unbalance response; ``1 / whirl ratio`` for a
        self-excited cycle).
    autonomous : bool
        True for a self-excited cycle of a balanced rotor (the period is an unknown).
    dofs : tuple of str
        The model's DOF labels (the order of ``q``).
    t : ndarray
        ``(N + 1,)`` time of each sample over one period (s), from 0 to the period.
    q, qdot : ndarray
        ``(N + 1, n_dof)`` displacement (m) and velocity (m/s) over the period; the last sample equals the first.
    multipliers : ndarray of complex
        The monodromy's eigenvalues, largest modulus first.
    steps : int
        Newmark steps per period.
    iterations : int
        Newton iterations the shooting took.
    clearance_m : float
        ``c``, the first film's clearance (the unit of :attr:`state`).
    film_dofs : tuple of (int, int)
        Each film's x and y DOF index; :attr:`film_names` their names.
    state : ndarray
        ``(2 n_dof,)`` the dimensionless start ``[u, u']`` (over ``c``, per tau): what continuation carries on.
    """

    speed_rpm: float
    period_revs: float
    autonomous: bool
    dofs: tuple[str, ...]
    t: np.ndarray
    q: np.ndarray
    qdot: np.ndarray
    multipliers: np.ndarray
    steps: int
    iterations: int
    clearance_m: float
    film_dofs: tuple[tuple[int, int], ...]
    film_names: tuple[str, ...]
    state: np.ndarray = field(repr=False)

    @property
    def floquet(self) -> np.ndarray:
        """The multipliers that decide stability: all of them, or for a self-excited cycle all but the one
        nearest 1 (the shift along the cycle)."""
        mu = self.multipliers
        if self.autonomous:
            mu = np.delete(mu, int(np.argmin(np.abs(mu - 1.0))))
        return mu

    @property
    def stable(self) -> bool:
        """Whether every deciding multiplier lies inside the unit circle."""
        return bool(np.all(np.abs(self.floquet) < 1.0))

    @property
    def largest_multiplier(self) -> complex:
        """The deciding multiplier of largest modulus."""
        mu = self.floquet
        return complex(mu[int(np.argmax(np.abs(mu)))])

    def radius(self, film: int = 0) -> float:
        """Half the orbit's largest extent at a film's journal (half its largest peak-to-peak in any direction), over
        that film's clearance: a circle's radius, an ellipse's semi-major axis.

        (Not the largest distance from the orbit's time mean: a kidney-shaped whip cycle's mean lies far off its
        middle, 0.23 c on the rig's at its fold, where that distance reaches 1.07 c with e/c at most 0.89.)
        """
        ix, iy = self.film_dofs[film]
        p = self.q[:-1, [ix, iy]]
        d = np.max(np.hypot(p[:, None, 0] - p[None, :, 0], p[:, None, 1] - p[None, :, 1]))
        return float(d / 2 / self._clearance(film))

    def eccentricity(self, film: int = 0) -> float:
        """The largest eccentricity ratio the orbit reaches at a film."""
        ix, iy = self.film_dofs[film]
        return float(np.max(np.hypot(self.q[:, ix], self.q[:, iy])) / self._clearance(film))

    def peak_to_peak(self, dof: str) -> float:
        """Peak-to-peak displacement of one DOF over the orbit (m)."""
        return float(np.ptp(self.q[:, self._dof(dof)]))

    def __getitem__(self, dof: str) -> np.ndarray:
        """Displacement over the period (m) of one DOF, by label (``"x5"``)."""
        return self.q[:, self._dof(dof)]

    def _dof(self, dof: str) -> int:
        if dof not in self.dofs:
            raise InputError(f"PeriodicOrbit: DOF {dof!r}: allowed: one of {', '.join(self.dofs)}")
        return self.dofs.index(dof)

    def _clearance(self, film: int) -> float:
        return self.clearance_m / self._rho[film]

    _rho: tuple[float, ...] = field(default=(), repr=False)
    model: LinearModel | None = field(default=None, repr=False, compare=False)
    """The model the orbit belongs to (what :func:`rotorlib.continuation.continue_branch` carries on)."""


def _dof_labels(model: LinearModel) -> tuple[str, ...]:
    """Every DOF's label in the model's order (:meth:`LinearModel.dof`); an FEM interior node as ``x@mesh7``."""
    out = []
    for trans, rot in (("x", "thy"), ("y", "thx")):
        for k, node in enumerate(model.nodes):
            tag = str(node) if node is not None else f"@mesh{k + 1}"
            out += [trans + tag, rot + tag]
    return tuple(out)


def start_motion(orb: PeriodicOrbit) -> np.ndarray:
    """``d[u, u']/dtau`` at the start of a periodic orbit (over ``c``, per tau): ``u'`` itself, and ``u''`` by the
    central difference across the period's end (second order in the step)."""
    c, w = orb.clearance_m, rpm_to_rad_s(orb.speed_rpm)
    dtau = 2 * np.pi * orb.period_revs / orb.steps
    V = orb.qdot / (c * w)
    return np.concatenate([V[0], (V[1] - V[-2]) / (2 * dtau)])


def _orbit(mp: _Map, z: np.ndarray, autonomous: bool, iterations: int, names: tuple[str, ...],
           run: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None) -> PeriodicOrbit:
    """The result record of a converged orbit: its period ``run`` (``U, V, Phi`` at ``z``), or one more period
    with the monodromy at the solution."""
    U, V, Phi = run if run is not None else mp.run(z, tangent=True)
    mu = np.linalg.eigvals(Phi)
    mu = mu[np.argsort(-np.abs(mu), kind="stable")]
    op, model = mp.op, mp.model
    omega = float(op.omega[0])
    t = np.arange(mp.steps + 1) * (mp.period_tau / mp.steps) / omega
    return PeriodicOrbit(
        speed_rpm=mp.speed_rpm, period_revs=mp.period_tau / (2 * np.pi), autonomous=autonomous,
        dofs=_dof_labels(model), t=t, q=U * op.c, qdot=V * op.c * omega, multipliers=mu, steps=mp.steps,
        iterations=iterations, clearance_m=op.c, film_dofs=tuple((int(a), int(b)) for a, b in op.fdofs),
        film_names=names, state=z.copy(), _rho=tuple(float(r) for r in op.rho), model=model)


class _Family:
    """The shooting equations of a family of orbits of one rotor, along a parameter ``lam``.

    Unknowns ``x = [z (2n), T (self-excited only), lam]``; equations ``Phi(z) - z = 0`` and, for a self-excited
    cycle, a phase condition (:attr:`phase`). ``lam``
    is the speed (rev/min) when ``parameter`` is None, else that description parameter's value at the fixed
    ``speed_rpm``. :meth:`equations` gives the residual and its Jacobian: the monodromy for ``z`` (exact), one-sided
    differences (:data:`FD_STEP`) for ``T`` and ``lam``.
    """

    def __init__(self, model: LinearModel, autonomous: bool, steps: int, contact_eccentricity: float,
                 parameter=None, speed_rpm: float | None = None, period_revs: float = 1.0):
        self.model, self.autonomous, self.steps = model, autonomous, int(steps)
        self.period_revs = float(period_revs)  # a forced orbit's period (a self-excited cycle's is an unknown)
        self.e_contact, self.parameter, self.speed_rpm = float(contact_eccentricity), parameter, speed_rpm
        self.n2 = 2 * model.n_dof
        self.pin = model.film_dofs()[0][0] + model.n_dof
        self.names = tuple(j.name for j in model.films)
        # the phase condition of a self-excited cycle: None pins the first film's x velocity (an extremum of its x
        # motion: two per cycle, its maximum and its minimum), or (z_ref, zdot_ref) asks the start to lie on the
        # hyperplane through a neighbouring cycle's start normal to its motion there (continuation: one solution
        # near the reference, so that a step cannot jump to the other extremum)
        self.phase: tuple[np.ndarray, np.ndarray] | None = None
        self._models: dict[float, LinearModel] = {}
        self._maps: dict[tuple[float, float], _Map] = {}

    @property
    def n_eq(self) -> int:
        return self.n2 + (1 if self.autonomous else 0)

    def model_at(self, lam: float) -> LinearModel:
        if self.parameter is None:
            return self.model
        if lam not in self._models:
            if len(self._models) > 4:
                self._models.clear()
            rotor = self.parameter.apply(self.model.rotor, float(lam))
            self._models[lam] = build_model(rotor, self.model.kind, "oil")
        return self._models[lam]

    def speed_at(self, lam: float) -> float:
        return float(lam) if self.parameter is None else float(self.speed_rpm)

    def map(self, lam: float, T: float) -> _Map:
        key = (float(lam), float(T))
        if key not in self._maps:
            if len(self._maps) > 4:
                self._maps.clear()
            self._maps[key] = _Map(self.model_at(lam), self.speed_at(lam), T, self.steps, self.e_contact)
        return self._maps[key]

    def split(self, x: np.ndarray, lam: float | None = None) -> tuple[np.ndarray, float, float]:
        """``(z, T, lam)`` of an unknown vector (``lam`` given when it is not among the unknowns)."""
        z = x[:self.n2]
        T = float(x[self.n2]) if self.autonomous else 2 * np.pi * self.period_revs
        if lam is None:
            lam = float(x[-1])
        return z, T, lam

    def equations(self, x: np.ndarray, lam: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Residual ``(n_eq,)`` and Jacobian ``(n_eq, len(x))``; ``lam`` given: it is fixed (not in ``x``)."""
        z, T, lam_v = self.split(x, lam)
        n2 = self.n2
        mp = self.map(lam_v, T)
        U, V, Phi = mp.run(z, tangent=True)
        self._last = ((z.tobytes(), T, lam_v), (U, V, Phi))  # the orbit record at a solution reuses this period
        g = np.concatenate([U[-1], V[-1]]) - z
        J = np.zeros((self.n_eq, len(x)))
        J[:n2, :n2] = Phi - np.eye(n2)
        if self.autonomous:
            dT = FD_STEP * T
            U2, V2, _ = self.map(lam_v, T + dT).run(z, tangent=False)
            J[:n2, n2] = (np.concatenate([U2[-1], V2[-1]]) - z - g) / dT
            if self.phase is None:
                J[n2, self.pin] = 1.0
                g = np.concatenate([g, [z[self.pin]]])
            else:
                z_ref, zdot = self.phase
                J[n2, :n2] = zdot
                g = np.concatenate([g, [zdot @ (z - z_ref)]])
        if lam is None:
            dl = FD_STEP * max(abs(lam_v), 1e-3)
            U2, V2, _ = self.map(lam_v + dl, T).run(z, tangent=False)
            J[:n2, -1] = (np.concatenate([U2[-1], V2[-1]]) - z - g[:n2]) / dl
        return g, J

    def orbit(self, x: np.ndarray, iterations: int, lam: float | None = None) -> PeriodicOrbit:
        z, T, lam_v = self.split(x, lam)
        key, run = self._last
        return _orbit(self.map(lam_v, T), z, self.autonomous, iterations, self.names,
                      run if key == (z.tobytes(), T, lam_v) else None)

    _last: tuple = ((None, None, None), None)


def _newton(residual: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]], x0: np.ndarray,
            where: str, tol: float = SHOOT_TOL, maxiter: int = SHOOT_MAXITER, scale: np.ndarray | None = None
            ) -> tuple[np.ndarray, int, np.ndarray]:
    """Newton's method on ``residual(x) -> (r, dr/dx)``, halving a step that increases the residual; returns the
    solution, the iterations and the Jacobian there.

    Converged when the step, divided by ``scale`` (the unknowns' units: 1 for states over c), is below ``tol``, or
    the residual below ``tol / 100`` (a step in an unknown of large units, such as a speed in rev/min, can stay
    above ``tol`` at round-off), or below :data:`STALL_RESIDUAL` and no longer falling.

    Raises :class:`ConvergenceError` (``where`` says what was solved) after ``maxiter`` iterations, and passes an
    integration's :class:`_Stop` on.
    """
    x = x0.copy()
    r, J = residual(x)
    rn = float(np.max(np.abs(r)))
    for it in range(1, maxiter + 1):
        try:
            dx = np.linalg.solve(J, -r)
        except np.linalg.LinAlgError:
            raise ConvergenceError(f"{where}: the shooting Jacobian is singular at iteration {it} (a fold or a "
                                   "multiplier at 1: continue the branch instead of solving at a fixed value)") \
                from None
        lam = 1.0
        while True:
            xn = x + lam * dx
            try:
                rn_new_r, Jn = residual(xn)
                rn_new = float(np.max(np.abs(rn_new_r)))
            except _Stop:
                rn_new = np.inf
            if rn_new <= rn or rn_new < tol or lam < 1e-3:
                break
            lam *= 0.5
        if not math.isfinite(rn_new):
            raise ConvergenceError(f"{where}: every Newton step from iteration {it} on left the bearing or failed "
                                   f"(residual {rn:.3g} c)")
        stalled = rn_new < STALL_RESIDUAL and rn_new > 0.5 * rn
        x, r, J, rn = xn, rn_new_r, Jn, rn_new
        step = np.abs(lam * dx) if scale is None else np.abs(lam * dx) / scale
        if float(np.max(step)) < tol or rn < 0.01 * tol or stalled:
            return x, it, J
    raise ConvergenceError(f"{where}: Newton did not converge in {maxiter} iterations (last residual {rn:.3g} c, "
                           f"tolerance {tol:g}): a poorer start, or no orbit there")


def _model_for(rotor: Rotor | LinearModel, model: str, where: str) -> LinearModel:
    return _film_model(rotor, model, where, "shooting integrates the films as nonlinear forces")


def _start_guess(m: LinearModel, speed_rpm: float, period_tau: float, steps: int, transient: int,
                 e_contact: float, offset: tuple[float, float]) -> np.ndarray:
    """A start for Newton: ``transient`` periods of the map from the static equilibrium (plus an offset)."""
    eq = static_equilibrium(m, speed_rpm)
    c = m.films[0].clearance
    z = np.concatenate([eq.q / c, np.zeros(m.n_dof)])
    for j, (jx, jy) in zip(m.films, m.film_dofs(), strict=True):
        z[jx] += offset[0] * j.clearance / c
        z[jy] += offset[1] * j.clearance / c
    mp = _Map(m, speed_rpm, period_tau, steps, e_contact)
    for _ in range(transient):
        U, V, _ = mp.run(z, tangent=False)
        z = np.concatenate([U[-1], V[-1]])
    return z


def periodic_orbit(
    rotor: Rotor | LinearModel,
    speed_rpm: float,
    *,
    model: str = "lmm",
    autonomous: bool = False,
    period_revs: float = 1.0,
    steps_per_rev: int = PROTOCOL.steps_per_rev,
    guess: np.ndarray | PeriodicOrbit | None = None,
    transient: int = 30,
    initial_offset: tuple[float, float] = (0.0, 0.0),
    contact_eccentricity: float = CONTACT_ECCENTRICITY,
) -> PeriodicOrbit:
    """Find a periodic orbit of the rotor at one speed by shooting, with its Floquet multipliers.

    Parameters
    ----------
    rotor
        A description (built as ``model`` with its oil films) or a model built with ``journal="oil"``.
    speed_rpm
        Constant shaft speed (rev/min).
    autonomous
        False: the forced response to the unbalance, of period ``period_revs`` revolutions (whole). True: a
        self-excited cycle of a balanced rotor (no unbalance); ``period_revs`` is then the start guess of its
        period (e.g. ``1 / whirl ratio``) and is solved for.
    steps_per_rev
        Newmark steps per revolution (the self-excited cycle keeps their number per period fixed while its period
        converges).
    guess
        A start: a :class:`PeriodicOrbit` (e.g. the neighbouring speed's), or a state ``[u, u']`` ``(2 n_dof,)``
        over ``c`` and per tau. Default: ``transient`` periods integrated from the static equilibrium, moved by
        ``initial_offset`` (in units of each film's clearance; a self-excited cycle needs a push off the
        equilibrium).
    contact_eccentricity
        As in :func:`rotorlib.newmark.integrate`.

    Raises
    ------
    ConvergenceError
        Newton did not converge (no orbit near the start, or a start too poor).
    ContactError
        An iterate's orbit reached the bearing wall at every step tried.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> orb = periodic_orbit(load_rotor("data/rig.toml"), 2000.0, steps_per_rev=64)
    >>> orb.stable, round(orb.period_revs, 6), orb.q.shape
    (True, 1.0, (65, 20))
    """
    where = "periodic_orbit"
    speed = checks.speed_rpm(speed_rpm, where)
    steps_per_rev = checks.positive_int(steps_per_rev, where, "steps_per_rev", low=8)
    checks.contact_eccentricity(contact_eccentricity, where)
    offset = checks.pair(initial_offset, where, "initial_offset", allowed="(x, y) in units of the clearance")
    period_revs = checks.finite(period_revs, where, "period_revs", low=0, low_open=True,
                                allowed="a period > 0 revolutions")
    if not isinstance(autonomous, bool):
        raise InputError(f"{where}: autonomous = {autonomous!r}: allowed: True or False")
    m = _model_for(rotor, model, where)
    has_unbalance = any(u.me > 0 for u in m.rotor.unbalances)
    if autonomous and has_unbalance:
        raise InputError(f"{where}: autonomous=True asks for a self-excited cycle, but the rotor has an unbalance "
                         "(its motion is forced at the running speed): allowed: a balanced rotor, e.g. "
                         "rotor.replace(unbalances=())")
    if not autonomous and not float(period_revs).is_integer():
        raise InputError(f"{where}: period_revs = {period_revs!r}: allowed: a whole number of revolutions for a "
                         "forced orbit (1 for the synchronous response)")
    T = 2 * np.pi * period_revs
    if isinstance(guess, PeriodicOrbit):
        z0 = guess.state.copy()
        if guess.autonomous and autonomous:
            T = 2 * np.pi * guess.period_revs
    elif guess is not None:
        z0 = checks.real_array(guess, where, "guess")
        if z0.shape != (2 * m.n_dof,) or not np.all(np.isfinite(z0)):
            raise InputError(f"{where}: guess has shape {z0.shape}: allowed: a PeriodicOrbit or a finite state "
                             f"[u, u'] of shape ({2 * m.n_dof},)")
    else:
        checks.positive_int(transient, where, "transient", low=0)
        try:
            z0 = _start_guess(m, speed, T, max(8, round(steps_per_rev * period_revs)), transient,
                              contact_eccentricity, offset)
        except _Stop as stop:
            raise stop.error from None
    fam = _Family(m, autonomous, max(8, round(steps_per_rev * T / (2 * np.pi))), contact_eccentricity,
                  period_revs=period_revs)
    label = f"{where} at {speed:g} rev/min"
    try:
        if autonomous and not isinstance(guess, PeriodicOrbit):
            # slide the start along the motion to where the pinned velocity is zero (the phase condition)
            U, V, _ = fam.map(speed, T).run(z0, tangent=False)
            k = int(np.argmax(U[:-1, fam.pin - m.n_dof]))
            z0 = np.concatenate([U[k], V[k]])
        x0 = np.concatenate([z0, [T]]) if autonomous else z0
        x, it, _ = _newton(lambda x: fam.equations(x, speed), x0, label)
        if autonomous and not x[-1] > 0:
            raise ConvergenceError(f"{label}: the period converged to {x[-1]:.3g} (not positive): no self-excited "
                                   "cycle near the start")
        orb = fam.orbit(x, it, speed)
        if autonomous and orb.radius() < 1e-6:
            raise ConvergenceError(f"{label}: Newton converged to the static equilibrium (orbit radius "
                                   f"{orb.radius():.1e} c), not to a cycle: start nearer the cycle (a longer "
                                   "transient, a larger initial_offset, or a guess from a run that settled on it)")
        return orb
    except _Stop as stop:
        raise stop.error from None
