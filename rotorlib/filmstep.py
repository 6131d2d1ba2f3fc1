"""The nonlinear part of one implicit Newmark step: the Newton iteration on every film DOF (2 per oil-film bearing).

Every time-domain analysis (constant-speed runs and sweeps in :mod:`rotorlib.newmark`, run-up and run-down in
:mod:`rotorlib.runup`) integrates ``M u'' + C u' + K u = F_e + F_s + sum_j F_j`` with each film force ``F_j`` taken
at the new step (fully implicit, the paper's Eq. (19)). After its own linear solve, the caller has

``u_{n+1} = u_lin + Q f``,

where ``u_lin`` is the new displacement without the films and column ``2j + a`` of ``Q`` the response to a unit
force (times sigma_j) along axis ``a`` of film ``j``. :func:`films_step` finds the film forces ``f`` by Newton's
method on all film DOFs at once (the films couple through ``Q``: each journal's force moves every other journal) and
adds ``Q f`` to ``u_lin``; :func:`newmark_update` then carries the state to the new step (Eqs. (17)-(18)) and
:func:`record_stop` records a run that stopped. They are written once and inlined into both kernels (each compiles
them with its own flags).

Units: displacements over a reference clearance ``c_ref`` (the first film's); film ``j`` works in its own
dimensionless frame, ``z_j = rho_j u_j`` with ``rho_j = c_ref / c_j``, its force over its own ``sigma_j``.
Velocities per tau: the caller passes the Newmark velocity as ``v = avel z + h`` with ``h`` from the old state
(Eq. (18)); :func:`films_step` computes ``h = rho (-a1 u - a4 v - a5 a) / hdiv`` (``hdiv = 1`` in tau, ``Omega`` in
seconds). With one film and ``rho = 1`` every operation is the one of the one-journal kernels this replaces, in
the same order, so the paper's rig gets the same numbers bit for bit.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from .bearings import film_model
from .bearings.compiled import film_force_jac
from .errors import ContactError

__all__ = ["CONTACT_ECCENTRICITY", "NEWTON_MAXITER", "NEWTON_TOL", "STATUS_CONTACT", "STATUS_NEWTON",
           "STATUS_NONFINITE", "STATUS_OK", "film_arrays", "films_step", "newmark_update", "record_stop",
           "start_forces",
           "wall_limit"]

STATUS_OK, STATUS_CONTACT, STATUS_NEWTON, STATUS_NONFINITE = 0, 1, 2, 3
# Newton stops when its step on the journal position is below this (units of c); convergence is quadratic, so the
# error left after that step is of order its square: at round-off level.
NEWTON_TOL = 1e-10
NEWTON_MAXITER = 50
# The default contact limit of every integration (newmark, sweeps, runup, atlas, and the explorer and convergence
# studies through them): the journal touches the wall when its film is thinner than 1 % of the clearance, 3 um on
# the rig (c = 300 um). The film model never lets the journal reach e/c = 1 by itself, so with the wall as the only
# limit a run went on at films of a micrometre or less (issue #13: 0.1 kg m at 6,000 rev/min, e/c 0.997, 0.9 um).
# Measured maxima of e/c over whole runs (the transient too) from the static equilibrium, 200 discarded + 100
# recorded revolutions at 128 steps per revolution, 600-16,000 rev/min every 50 and every 5-10 around the peaks:
#   rig, loading condition 1: 0.9506 at 1,695 rev/min (the first critical speed); loading condition 2: 0.9390 at 6,290;
#   FEM: 0.9508 at 1,540 (loading condition 1), 0.9400 at 5,780 (loading condition 2);
#   Case 2 (data/case2_muszynska.toml, 600-12,000): 0.694 at 1,400; without unbalance, kicked by 0.01 c: 0.593.
# The notebooks' other runs stay below that too: 2,000 discarded revolutions 0.9504; 32-1,024 steps per revolution
# 0.9504; the run-ups of notebook 10 (600-16,000-600 rev/min at 50 and 200 rev/min/s, every step) 0.9502; the
# rigid-rotor and unbalance-free whip runs of notebook 09 0.70 and 0.94; the atlas of notebook 11 at up to three
# times the unbalance 0.970 (phase 0, 1,700 rev/min). The paper's largest, 0.951, is a 14.8 um film on the rig: the
# limit leaves it a margin of 0.039 c (its film five times the limit's), the atlas's 0.970 one of 0.020 c (9 um),
# while a film of 1 um (e/c = 0.9967) is contact.
CONTACT_ECCENTRICITY = 0.99


def film_arrays(model) -> tuple[float, np.ndarray, np.ndarray, np.ndarray]:
    """What every integrator hands the compiled step about a model's oil films (module docstring).

    Returns ``c_ref`` (the first film's clearance, 1.0 without films: displacements are over it), ``fdofs``
    ``(m, 2)`` each film's x and y DOF, ``rho`` ``(m,)`` = ``c_ref / c_j`` and ``kinds`` ``(m,)`` the film models'
    ``kernel_id``.

    Examples
    --------
    >>> from rotorlib import build_model, load_rotor
    >>> c, fdofs, rho, kinds = film_arrays(build_model(load_rotor("data/jeffcott_two_journals.toml")))
    >>> c, fdofs.tolist(), rho.tolist(), kinds.tolist()
    (5e-05, [[0, 6], [4, 10]], [1.0, 1.0], [0, 0])
    """
    films = model.films
    c = films[0].clearance if films else 1.0
    fdofs = np.array(model.film_dofs(), dtype=np.int64).reshape(len(films), 2)
    rho = np.array([c / j.clearance for j in films])
    kinds = np.array([film_model(j.model).kernel_id for j in films], dtype=np.int64)
    return c, fdofs, rho, kinds


def wall_limit(contact_eccentricity: float) -> float:
    """The e/c past which a Newton failure counts as contact: a film under twice the contact film (0.98 by default).

    The contact film is that of the limit, or of the default if the limit is higher. Twice it, because a failed
    iterate lags the journal: at 64 steps per revolution 1 kg m at 6,000 rev/min on the rig fails at e/c 0.9885, at
    128 steps at 0.998 (a 0.6 um film); the paper's runs never come above 0.951, so no genuine divergence of theirs
    is taken for contact.

    Examples
    --------
    >>> round(wall_limit(0.99), 12), round(wall_limit(0.95), 12)
    (0.98, 0.9)
    """
    return 1.0 - 2.0 * (1.0 - min(float(contact_eccentricity), CONTACT_ECCENTRICITY))


def start_forces(films, fdofs: np.ndarray, rho: np.ndarray, u0: np.ndarray, v0: np.ndarray, speeds_rpm,
                 contact_eccentricity: float, omega: np.ndarray | None = None) -> np.ndarray:
    """Each film's force over its sigma at the start of a run, ``(n_runs, 2m)``, from the state ``u0``, ``v0``
    ``(n_runs, n)`` over ``c_ref`` (``films``, ``fdofs``, ``rho`` as :func:`film_arrays`); velocities per tau, or
    per second divided here by ``omega`` ``(n_runs,)`` (rad/s).

    Raises :class:`~rotorlib.errors.ContactError` (the run's speed from ``speeds_rpm``, the film) where a journal
    starts at or past its wall: the film force is not defined there (a start past the limit stops at step 1).
    """
    g = np.zeros((u0.shape[0], 2 * len(films)))
    for j, jb in enumerate(films):
        jx, jy = fdofs[j]
        r = rho[j]
        e0 = np.hypot(u0[:, jx], u0[:, jy]) * r
        if np.any(e0 >= 1):
            i = int(np.argmax(e0 >= 1))
            raise ContactError(e0[i], speeds_rpm[i], 0.0, clearance_m=jb.clearance, node=jb.node,
                               limit=contact_eccentricity, bearing=jb.label if len(films) > 1 else None)
        dx, dy = r * v0[:, jx], r * v0[:, jy]
        if omega is not None:
            dx, dy = dx / omega, dy / omega
        g[:, 2 * j], g[:, 2 * j + 1] = film_model(jb.model).force(r * u0[:, jx], r * u0[:, jy], dx, dy)
    return g


@numba.njit(cache=True)
def _contact_flag(flag, e2, e_contact, e_wall):
    """The status of a journal step whose Newton iteration ended with ``flag`` at ``e2 = (e/c)^2``.

    A converged step at or past the contact limit is contact; so is a Newton failure with its iterate at or past
    ``e_wall`` (:func:`wall_limit`): that close to the wall the film force grows as ``(1 - (e/c)^2)^-2`` (Eq. (8))
    and its stiffness faster still; a shorter step may converge, but only to a film thinner than the limit (1 kg m
    at 6,000 rev/min on the rig: Newton fails at e/c 0.998 with 128 steps per revolution, 512 steps converge at
    0.9986, a 0.4 um film), so the failure says that the journal reached the wall.
    """
    if flag == STATUS_OK and e2 >= e_contact * e_contact:
        return STATUS_CONTACT
    if flag == STATUS_NEWTON and e2 >= e_wall * e_wall:
        return STATUS_CONTACT
    return flag


@numba.njit(cache=True)
def _journal_newton(kind, zl0, zl1, q00, q01, q10, q11, h0, h1, a1, z0, z1):
    """One film: solve ``z = z_lin + Q_b f(z, a1 z + h)`` for the journal position, starting from ``(z0, z1)``.

    Newton's method with the analytic Jacobian. Iterates stay inside the bearing (a step that would leave it is
    shortened: the root lies inside) and a step that increases the residual is halved, which keeps the iteration
    robust where the film force grows steeply near the wall. Returns position, force, iterations and status.
    """
    fx = fy = 0.0
    o0 = o1 = s0 = s1 = 0.0
    r_old = np.inf
    lam = 1.0
    for it in range(1, NEWTON_MAXITER + 1):
        fx, fy, j00, j01, j02, j03, j10, j11, j12, j13 = film_force_jac(kind, z0, z1, a1 * z0 + h0, a1 * z1 + h1)
        r0 = z0 - zl0 - (q00 * fx + q01 * fy)
        r1 = z1 - zl1 - (q10 * fx + q11 * fy)
        rn = abs(r0) + abs(r1)
        if not math.isfinite(rn):
            return z0, z1, fx, fy, it, STATUS_NONFINITE
        if rn > r_old and rn > NEWTON_TOL and lam > 1e-6:  # the last step overshot: go back, take half of it
            lam *= 0.5
            z0, z1 = o0 - lam * s0, o1 - lam * s1
            continue
        # d f / d z = J_pos + a1 J_vel (the velocity follows the position through Eq. (18))
        d00 = j00 + a1 * j02
        d01 = j01 + a1 * j03
        d10 = j10 + a1 * j12
        d11 = j11 + a1 * j13
        m00 = 1.0 - (q00 * d00 + q01 * d10)
        m01 = -(q00 * d01 + q01 * d11)
        m10 = -(q10 * d00 + q11 * d10)
        m11 = 1.0 - (q10 * d01 + q11 * d11)
        det = m00 * m11 - m01 * m10
        s0 = (m11 * r0 - m01 * r1) / det
        s1 = (m00 * r1 - m10 * r0) / det
        if abs(s0) + abs(s1) < NEWTON_TOL:
            # converged: the force at z stands for the force at z - s (they differ by J s, at round-off level)
            return z0 - s0, z1 - s1, fx, fy, it, STATUS_OK
        o0, o1, r_old = z0, z1, rn
        lam = 1.0
        n0, n1 = z0 - s0, z1 - s1
        while n0 * n0 + n1 * n1 >= 1.0 and lam > 1e-12:
            lam *= 0.5
            n0, n1 = z0 - lam * s0, z1 - lam * s1
        z0, z1 = n0, n1
    return z0, z1, fx, fy, NEWTON_MAXITER, STATUS_NEWTON


@numba.njit(cache=True)
def _block_solve(W, ar, m):
    """Solve ``A s = r`` (``A`` = rows ``ar..`` of ``W``, ``r`` row ``_R``, ``s`` into row ``_S``) for
    ``A = I - Qs D`` (``2m x 2m``) by Gaussian elimination in 2x2 blocks, without pivoting.

    The diagonal blocks are the one-film iteration's matrices (``I`` minus a film's own influence times its
    stiffness), which the one-film iteration inverts by Cramer's rule as well; the off-diagonal blocks (one film's
    force moving another journal) are smaller. ``A`` and ``r`` are overwritten.
    """
    n = 2 * m
    for kb in range(m):
        i0 = 2 * kb
        a00 = W[ar + i0, i0]
        a01 = W[ar + i0, i0 + 1]
        a10 = W[ar + i0 + 1, i0]
        a11 = W[ar + i0 + 1, i0 + 1]
        idet = 1.0 / (a00 * a11 - a01 * a10)  # one division per block (the step's slowest instruction)
        p00 = a11 * idet
        p01 = -a01 * idet
        p10 = -a10 * idet
        p11 = a00 * idet
        for j in range(i0, n):  # block row kb times the inverse of its diagonal block
            x0 = W[ar + i0, j]
            x1 = W[ar + i0 + 1, j]
            W[ar + i0, j] = p00 * x0 + p01 * x1
            W[ar + i0 + 1, j] = p10 * x0 + p11 * x1
        x0 = W[_R, i0]
        x1 = W[_R, i0 + 1]
        W[_R, i0] = p00 * x0 + p01 * x1
        W[_R, i0 + 1] = p10 * x0 + p11 * x1
        for row in range(i0 + 2, n):  # eliminate below
            l0 = W[ar + row, i0]
            l1 = W[ar + row, i0 + 1]
            for j in range(i0, n):
                W[ar + row, j] -= l0 * W[ar + i0, j] + l1 * W[ar + i0 + 1, j]
            W[_R, row] -= l0 * W[_R, i0] + l1 * W[_R, i0 + 1]
    for i in range(n - 1, -1, -1):  # back substitution: the diagonal blocks are the identity now
        acc = W[_R, i]
        for j in range(2 * (i // 2) + 2, n):
            acc -= W[ar + i, j] * W[_S, j]
        W[_S, i] = acc


# rows of the scratch array of the several-film iteration (one array, indexed in place: slicing it into views at
# every step would cost a reference count each, more than the 4x4 algebra itself)
_ZL, _H, _Z, _F, _R, _S, _O, _D = 0, 1, 2, 3, 4, 5, 6, 7


@numba.njit(cache=True)
def _films_newton(kinds, W, a1):
    """Several films: solve ``z = z_lin + Qs f(z, a1 z + h)`` on all ``2m`` film DOFs at once (as one film above).

    ``W`` is the scratch of :func:`films_step`: rows ``_ZL`` (``z_lin``), ``_H``, ``_Z`` (the start; receives the
    solution), ``_F`` (receives the forces there), ``_R``, ``_S``, ``_O``; then ``D`` (each film's ``df/dz``, 2m
    rows, 2 columns), ``Qs`` and ``A`` (2m x 2m each). Returns iterations and status.
    """
    m = kinds.shape[0]
    k2 = 2 * m
    qs = _D + k2  # first row of Qs
    ar = _D + 2 * k2  # first row of A
    r_old = np.inf
    lam = 1.0
    for it in range(1, NEWTON_MAXITER + 1):
        for j in range(m):
            x = W[_Z, 2 * j]
            y = W[_Z, 2 * j + 1]
            fx, fy, j00, j01, j02, j03, j10, j11, j12, j13 = film_force_jac(
                kinds[j], x, y, a1 * x + W[_H, 2 * j], a1 * y + W[_H, 2 * j + 1])
            W[_F, 2 * j] = fx
            W[_F, 2 * j + 1] = fy
            # d f / d z = J_pos + a1 J_vel (the velocity follows the position through Eq. (18))
            W[_D + 2 * j, 0] = j00 + a1 * j02
            W[_D + 2 * j, 1] = j01 + a1 * j03
            W[_D + 2 * j + 1, 0] = j10 + a1 * j12
            W[_D + 2 * j + 1, 1] = j11 + a1 * j13
        rn = 0.0
        for i in range(k2):
            acc = W[_Z, i] - W[_ZL, i]
            for c in range(k2):
                acc -= W[qs + i, c] * W[_F, c]
            W[_R, i] = acc
            rn += abs(acc)
        if not math.isfinite(rn):
            return it, STATUS_NONFINITE
        if rn > r_old and rn > NEWTON_TOL and lam > 1e-6:  # the last step overshot: go back, take half of it
            lam *= 0.5
            for i in range(k2):
                W[_Z, i] = W[_O, i] - lam * W[_S, i]
            continue
        # A = I - Qs diag(D_j): each film's force depends on its own journal only
        for i in range(k2):
            for c0 in range(0, k2, 2):
                q0 = W[qs + i, c0]
                q1 = W[qs + i, c0 + 1]
                W[ar + i, c0] = -(q0 * W[_D + c0, 0] + q1 * W[_D + c0 + 1, 0])
                W[ar + i, c0 + 1] = -(q0 * W[_D + c0, 1] + q1 * W[_D + c0 + 1, 1])
            W[ar + i, i] += 1.0
        _block_solve(W, ar, m)
        sn = 0.0
        for i in range(k2):
            sn += abs(W[_S, i])
        if sn < NEWTON_TOL:
            # converged: the forces at z stand for those at z - s (they differ by D s, at round-off level)
            for i in range(k2):
                W[_Z, i] -= W[_S, i]
            return it, STATUS_OK
        r_old = rn
        lam = 1.0
        for i in range(k2):
            W[_O, i] = W[_Z, i]
        while lam > 1e-12:  # keep every journal inside its bearing (the root lies inside)
            inside = True
            for j in range(m):
                x = W[_Z, 2 * j] - lam * W[_S, 2 * j]
                y = W[_Z, 2 * j + 1] - lam * W[_S, 2 * j + 1]
                if x * x + y * y >= 1.0:
                    inside = False
                    break
            if inside:
                break
            lam *= 0.5
        for i in range(k2):
            W[_Z, i] = W[_O, i] - lam * W[_S, i]
    return NEWTON_MAXITER, STATUS_NEWTON


def _films_step(un, Q, u, iu, v, iv, acc, ia, fdofs, rho, kinds, a1, a4, a5, hdiv, avel, dstep, g, p, e_contact,
                e_wall, W):
    """Add the implicit film forces to the linear part ``un`` of a Newmark step (module docstring).

    Parameters (all arrays are the caller's, preallocated; none is sliced here: a view per step costs more than
    the several-film algebra)
    ----------
    un : (n,) new displacement without the films, over ``c_ref``; receives ``un + Q f``.
    Q : (n, 2m) response to each film's unit force (times its sigma, over ``c_ref``).
    u, v, acc : the old displacement, velocity and acceleration (the caller's units), DOF ``d`` at ``u[iu + d]``,
        ``v[iv + d]``, ``acc[ia + d]`` (one state array with offsets, or three arrays).
    fdofs : (m, 2) int, each film's x and y DOF; rho : (m,) ``c_ref / c_j``; kinds : (m,) film model ids.
    a1, a4, a5, hdiv, avel : Newmark coefficients; ``h = rho (-a1 u - a4 v - a5 acc) / hdiv``, velocity ``avel z + h``.
    dstep : the step in the caller's time (the fallback start ``u + dstep v`` where the predictor leaves the bearing).
    g, p : (2m,) film forces over sigma at the last and the step before (predictor); updated.
    W : (7 + 6m, 2m) scratch of the several-film iteration (:func:`_films_newton`); unused for one film.

    Returns
    -------
    status, film, e, iterations : the step's status (:data:`STATUS_OK` ...), the film that failed (-1 if none), its
    eccentricity ratio, Newton iterations.
    """
    m = kinds.shape[0]
    if m == 1:
        jx = fdofs[0, 0]
        jy = fdofs[0, 1]
        r0 = rho[0]
        h0 = r0 * (-a1 * u[iu + jx] - a4 * v[iv + jx] - a5 * acc[ia + jx]) / hdiv
        h1 = r0 * (-a1 * u[iu + jy] - a4 * v[iv + jy] - a5 * acc[ia + jy]) / hdiv
        # start: the linear part plus the force extrapolated from the last two steps; where that lands outside the
        # bearing (steep film near the wall), the position carried on by its velocity
        e0 = 2.0 * g[0] - p[0]
        e1 = 2.0 * g[1] - p[1]
        p[0] = g[0]
        p[1] = g[1]
        q00 = r0 * Q[jx, 0]
        q01 = r0 * Q[jx, 1]
        q10 = r0 * Q[jy, 0]
        q11 = r0 * Q[jy, 1]
        zl0 = r0 * un[jx]
        zl1 = r0 * un[jy]
        z0 = zl0 + q00 * e0 + q01 * e1
        z1 = zl1 + q10 * e0 + q11 * e1
        if z0 * z0 + z1 * z1 >= 0.99:
            z0 = r0 * (u[iu + jx] + dstep * v[iv + jx])
            z1 = r0 * (u[iu + jy] + dstep * v[iv + jy])
            ez = z0 * z0 + z1 * z1
            if ez >= 0.999:
                z0 *= 0.999 / math.sqrt(ez)
                z1 *= 0.999 / math.sqrt(ez)
        z0, z1, g0, g1, it, flag = _journal_newton(kinds[0], zl0, zl1, q00, q01, q10, q11, h0, h1, avel, z0, z1)
        g[0] = g0
        g[1] = g1
        flag = _contact_flag(flag, z0 * z0 + z1 * z1, e_contact, e_wall)
        if flag != STATUS_OK:
            return flag, 0, math.sqrt(z0 * z0 + z1 * z1), it
        for i in range(un.shape[0]):
            un[i] += Q[i, 0] * g0 + Q[i, 1] * g1
        return STATUS_OK, -1, 0.0, it
    k2 = 2 * m
    qs = _D + k2
    for j in range(m):
        for a in range(2):
            d = fdofs[j, a]
            i = 2 * j + a
            W[_ZL, i] = rho[j] * un[d]
            W[_H, i] = rho[j] * (-a1 * u[iu + d] - a4 * v[iv + d] - a5 * acc[ia + d]) / hdiv
            for c in range(k2):
                W[qs + i, c] = rho[j] * Q[d, c]
    for i in range(k2):
        W[_O, i] = 2.0 * g[i] - p[i]
        p[i] = g[i]
    for i in range(k2):
        z = W[_ZL, i]
        for c in range(k2):
            z += W[qs + i, c] * W[_O, c]
        W[_Z, i] = z
    for j in range(m):
        x = W[_Z, 2 * j]
        y = W[_Z, 2 * j + 1]
        if x * x + y * y >= 0.99:
            dx = fdofs[j, 0]
            dy = fdofs[j, 1]
            x = rho[j] * (u[iu + dx] + dstep * v[iv + dx])
            y = rho[j] * (u[iu + dy] + dstep * v[iv + dy])
            ez = x * x + y * y
            if ez >= 0.999:
                x *= 0.999 / math.sqrt(ez)
                y *= 0.999 / math.sqrt(ez)
            W[_Z, 2 * j] = x
            W[_Z, 2 * j + 1] = y
    it, flag = _films_newton(kinds, W, avel)
    for i in range(k2):
        g[i] = W[_F, i]
    worst = 0
    e2max = -1.0
    for j in range(m):
        e2 = W[_Z, 2 * j] * W[_Z, 2 * j] + W[_Z, 2 * j + 1] * W[_Z, 2 * j + 1]
        if e2 > e2max:
            e2max = e2
            worst = j
    flag = _contact_flag(flag, e2max, e_contact, e_wall)
    if flag != STATUS_OK:
        return flag, worst, math.sqrt(e2max), it
    for i in range(un.shape[0]):
        add = 0.0
        for c in range(k2):
            add += Q[i, c] * g[c]
        un[i] += add
    return STATUS_OK, -1, 0.0, it

def _newmark_update(un, u, iu, v, iv, acc, ia, a0, a1, a2, a3, a4, a5, update_acc):
    """The Newmark update of Eqs. (17)-(18) at the end of a step: the new displacement ``un`` (the step's solution)
    into ``u``, the new velocity into ``v``, and, if ``update_acc``, the new acceleration into ``acc`` (each DOF
    ``d`` at ``u[iu + d]``, ``v[iv + d]``, ``acc[ia + d]``, as :func:`films_step`). Returns whether ``un`` is finite.

    The constant-speed kernel needs no acceleration with gamma = 0 (``a5 = 0``) and skips it; the run-up kernel
    imposes the equation at every step and carries it.
    """
    finite = True
    for i in range(un.shape[0]):
        du = un[i] - u[iu + i]
        vel = a1 * du - a4 * v[iv + i] - a5 * acc[ia + i]  # Eq. (18)
        if update_acc:
            acc[ia + i] = a0 * du - a2 * v[iv + i] - a3 * acc[ia + i]  # Eq. (17)
        v[iv + i] = vel
        u[iu + i] = un[i]
        if not math.isfinite(un[i]):
            finite = False
    return finite


def _record_stop(status, fail_at, fail_value, fail_film, r, flag, at, value, film):
    """Record that run ``r`` stopped with status ``flag`` at ``at`` (a step or a time), the film's eccentricity
    ratio ``value`` (NaN for a non-finite state) and the film ``film`` (-1: none)."""
    status[r] = flag
    fail_at[r] = at
    fail_value[r] = value
    fail_film[r] = film


# All three inlined into each caller at numba's IR level, so that they are compiled with the caller's flags: the
# constant-speed kernel's (reassociation and contraction: its state update is the hot loop) or the run-up kernel's
# (none). The one-film arithmetic is then exactly that of the kernels before this module. (Two dispatchers of one
# function with different flags would share one on-disk cache entry, numba's key holding no flags: a cold and a warm
# cache would then run different code.)
films_step = numba.njit(inline="always")(_films_step)
newmark_update = numba.njit(inline="always")(_newmark_update)
record_stop = numba.njit(inline="always")(_record_stop)
