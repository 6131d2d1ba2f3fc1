"""A second integrator for the same equations: scipy's adaptive ``solve_ivp`` on the first-order form.

It integrates exactly the dimensionless equation the Newmark solver integrates (Eq. (14), ``tau = Omega t``,
``u = q / c`` with ``c`` the first film's clearance), written as
``s' = [u', M'^-1 (F'(tau) + sum_j (sigma_j / c) B_j f_j(rho_j u_j, rho_j u_j') - C' u' - K u)]`` with
``rho_j = c / c_j`` for every oil film j, each through the compiled form of its model
(:func:`rotorlib.bearings.compiled.film_force_jac`). It serves as the
accuracy reference in the tests and as the plain baseline of the benchmarks; it is far too slow for sweeps.
"""

from __future__ import annotations

import numba
import numpy as np
from scipy.integrate import solve_ivp

from .bearings import film_model
from .bearings.compiled import film_force_jac
from .description import Rotor
from .errors import ContactError, DivergenceError
from .filmstep import film_arrays
from .model import LinearModel, build_model
from .newmark import TimeResult, _check_common, _default_dofs, _initial_states
from .settings import PROTOCOL
from .units import rpm_to_rad_s

__all__ = ["integrate_ivp"]


@numba.njit(cache=True)
def _rhs(tau, s, A_K, A_C, fc, fs, fg, qb, fdofs, rho, kinds, out_e):
    n = A_K.shape[0]
    ds = np.empty(2 * n)
    ct, st = np.cos(tau), np.sin(tau)
    m = kinds.shape[0]
    f = np.zeros(2 * m)
    for j in range(m):
        jx, jy = fdofs[j, 0], fdofs[j, 1]
        x, y, dx, dy = rho[j] * s[jx], rho[j] * s[jy], rho[j] * s[n + jx], rho[j] * s[n + jy]
        out_e[0] = max(out_e[0], np.sqrt(x * x + y * y))
        if x * x + y * y < 1.0:
            r = film_force_jac(kinds[j], x, y, dx, dy)
            f[2 * j] = r[0]
            f[2 * j + 1] = r[1]
    for i in range(n):
        ds[i] = s[n + i]
        acc = fc[i] * ct + fs[i] * st + fg[i]
        for c in range(2 * m):
            acc += qb[i, c] * f[c]
        for j in range(n):
            acc -= A_K[i, j] * s[j] + A_C[i, j] * s[n + j]
        ds[n + i] = acc
    return ds


def integrate_ivp(
    rotor: Rotor | LinearModel,
    speed_rpm: float,
    revolutions: float,
    samples_per_rev: int = PROTOCOL.steps_per_rev,
    discard: float = 0.0,
    dofs: tuple[str, ...] | None = None,
    model: str = "lmm",
    method: str = "DOP853",
    rtol: float = 1e-10,
    atol: float = 1e-12,
    initial: str | np.ndarray = "static",
    initial_offset: tuple[float, float] = (0.0, 0.0),
) -> TimeResult:
    """Integrate one speed with ``scipy.integrate.solve_ivp`` (same equations and start as :func:`integrate`).

    ``atol`` applies to the dimensionless state (displacements over the clearance), so 1e-12 means 1e-12 c.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> r = integrate_ivp(load_rotor("data/rig.toml"), 3000, revolutions=1, samples_per_rev=16, rtol=1e-6,
    ...                   atol=1e-9)
    >>> r.q.shape
    (16, 2)
    """
    speeds = np.array([float(speed_rpm)])
    _check_common(speeds, samples_per_rev, revolutions, discard)
    m = rotor if isinstance(rotor, LinearModel) else build_model(rotor, model, "oil")
    dofs = tuple(dofs) if dofs is not None else _default_dofs(m)
    idx = np.array([m.dof(d) for d in dofs])
    n = m.n_dof
    omega = rpm_to_rad_s(speeds[0])
    films = m.films
    c, fdofs, rho, kinds = film_arrays(m)
    speed = float(speeds[0])
    Mp = omega**2 * m.M
    Cp = omega * (omega * m.J + m.C_at(speed))
    Fc, Fs = m.unbalance_force()
    Minv = np.linalg.inv(Mp)
    A_K, A_C = Minv @ m.K_at(speed), Minv @ Cp
    fc, fs = Minv @ (omega**2 * Fc / c), Minv @ (omega**2 * Fs / c)
    fg = Minv @ (m.static_force() / c)
    qb = np.zeros((n, 2 * len(films)))
    for j, jb in enumerate(films):
        qb[:, 2 * j:2 * j + 2] = Minv[:, list(fdofs[j])] * film_model(jb.model).scale(jb, omega) / c
    init = _initial_states(m, speeds, initial, initial_offset)[0]
    s0 = np.concatenate([init[0] / c, init[1] / (c * omega)])
    n_rec = round(revolutions * samples_per_rev)
    tau_eval = 2 * np.pi * (discard + np.arange(n_rec) / samples_per_rev)
    emax = np.zeros(1)

    def contact(tau, s, *args):  # event: a journal reaches the wall
        if not films:
            return 1.0
        return 1.0 - max((rho[j] ** 2) * (s[fdofs[j, 0]] ** 2 + s[fdofs[j, 1]] ** 2) for j in range(len(films)))

    contact.terminal = True
    args = (A_K, A_C, fc, fs, fg, qb, fdofs, rho, kinds, emax)
    sol = solve_ivp(_rhs, (0.0, tau_eval[-1]), s0, method=method, t_eval=tau_eval, rtol=rtol, atol=atol,
                    args=args, events=contact)
    if sol.status == 1:
        tau_c = float(sol.t_events[0][0])
        s_c = sol.y_events[0][0]
        j = int(np.argmax([rho[j] ** 2 * (s_c[fdofs[j, 0]] ** 2 + s_c[fdofs[j, 1]] ** 2) for j in range(len(films))]))
        raise ContactError(1.0, speeds[0], tau_c / omega, clearance_m=films[j].clearance, node=films[j].node,
                           bearing=films[j].label if len(films) > 1 else None)
    if sol.status != 0:
        raise DivergenceError(speeds[0], float(sol.t[-1]) / omega, f"solve_ivp: {sol.message}")
    u = sol.y[:n].T
    v = sol.y[n:].T
    return TimeResult(float(speeds[0]), tau_eval / omega, dofs, u[:, idx] * c, v[:, idx] * c * omega,
                      int(samples_per_rev), float("nan"))
