"""The nonlinear part of one implicit Newmark step: the Newton iteration on every film DOF (2 per oil-film bearing).

Every time-domain analysis (constant-speed runs and sweeps in :mod:`rotorlib.newmark`, run-up and run-down in
:mod:`rotorlib.runup`) integrates ``M u'' + C u' + K u = F_e + F_s + sum_j F_j`` with each film force ``F_j`` taken
at the new step (fully implicit, the paper's Eq. (19)). After its own linear solve, the caller has

``u_{n+1} = u_lin + Q f``,

where ``u_lin`` is the new displacement without the films and column ``2j + a`` of ``Q`` the response to a unit
force (times sigma_j) along axis ``a`` of film ``j``. :func:`films_step` finds the film forces ``f`` by Newton's
method on all film DOFs at once (the films couple through ``Q``: each journal's force moves every other journal) and
adds ``Q f`` to ``u_lin``. It is written once and inlined into both kernels (each compiles it with its own flags).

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

from .bearings.compiled import film_force_jac

__all__ = ["CONTACT_ECCENTRICITY", "NEWTON_MAXITER", "NEWTON_TOL", "STATUS_CONTACT", "STATUS_NEWTON",
           "STATUS_NONFINITE", "STATUS_OK", "films_step", "wall_limit"]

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
#   rig, loading condition 1: 0.9506 at 1,695 rev/min (the first critical speed); condition 2: 0.9390 at 6,290;
#   FEM: 0.9508 at 1,540 (condition 1), 0.9400 at 5,780 (condition 2);
#   Case 2 (data/case2_muszynska.toml, 600-12,000): 0.694 at 1,400; without unbalance, kicked by 0.01 c: 0.593.
# The notebooks' other runs stay below that too: 2,000 discarded revolutions 0.9504; 32-1,024 steps per revolution
# 0.9504; the run-ups of notebook 10 (600-16,000-600 rev/min at 50 and 200 rev/min/s, every step) 0.9502; the
# rigid-rotor and unbalance-free whip runs of notebook 09 0.70 and 0.94; the atlas of notebook 11 at up to three
# times the unbalance 0.970 (phase 0, 1,700 rev/min). The paper's largest, 0.951, is a 14.8 um film on the rig: the
# limit leaves it a margin of 0.039 c (its film five times the limit's), the atlas's 0.970 one of 0.020 c (9 um),
# while a film of 1 um (e/c = 0.9967) is contact.
CONTACT_ECCENTRICITY = 0.99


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
def _solve_small(A, b, x):
    """Solve ``A x = b`` (a few unknowns) by Gaussian elimination with partial pivoting; A and b are overwritten."""
    n = A.shape[0]
    for k in range(n):
        p = k
        big = abs(A[k, k])
        for i in range(k + 1, n):
            if abs(A[i, k]) > big:
                big = abs(A[i, k])
                p = i
        if p != k:
            for j in range(n):
                A[k, j], A[p, j] = A[p, j], A[k, j]
            b[k], b[p] = b[p], b[k]
        for i in range(k + 1, n):
            f = A[i, k] / A[k, k]
            for j in range(k, n):
                A[i, j] -= f * A[k, j]
            b[i] -= f * b[k]
    for i in range(n - 1, -1, -1):
        acc = b[i]
        for j in range(i + 1, n):
            acc -= A[i, j] * x[j]
        x[i] = acc / A[i, i]


@numba.njit(cache=True)
def _inside(z, m):
    """True if every film's iterate lies inside its clearance circle."""
    for j in range(m):
        if z[2 * j] * z[2 * j] + z[2 * j + 1] * z[2 * j + 1] >= 1.0:
            return False
    return True


@numba.njit(cache=True)
def _films_newton(kinds, zl, Qs, h, a1, z, f, D, A, r, s, o, t):
    """Several films: solve ``z = z_lin + Qs f(z, a1 z + h)`` on all ``2m`` film DOFs at once (as one film above).

    ``z`` holds the start and receives the solution, ``f`` the forces there. Returns iterations and status.
    """
    m = kinds.shape[0]
    k2 = 2 * m
    r_old = np.inf
    lam = 1.0
    for it in range(1, NEWTON_MAXITER + 1):
        for j in range(m):
            x = z[2 * j]
            y = z[2 * j + 1]
            fx, fy, j00, j01, j02, j03, j10, j11, j12, j13 = film_force_jac(
                kinds[j], x, y, a1 * x + h[2 * j], a1 * y + h[2 * j + 1])
            f[2 * j] = fx
            f[2 * j + 1] = fy
            D[2 * j, 0] = j00 + a1 * j02
            D[2 * j, 1] = j01 + a1 * j03
            D[2 * j + 1, 0] = j10 + a1 * j12
            D[2 * j + 1, 1] = j11 + a1 * j13
        rn = 0.0
        for i in range(k2):
            acc = z[i] - zl[i]
            for c in range(k2):
                acc -= Qs[i, c] * f[c]
            r[i] = acc
            rn += abs(acc)
        if not math.isfinite(rn):
            return it, STATUS_NONFINITE
        if rn > r_old and rn > NEWTON_TOL and lam > 1e-6:  # the last step overshot: go back, take half of it
            lam *= 0.5
            for i in range(k2):
                z[i] = o[i] - lam * s[i]
            continue
        # A = I - Qs diag(D_j): the films' Jacobians are block-diagonal (each force depends on its own journal)
        for i in range(k2):
            for jb in range(m):
                for b in range(2):
                    A[i, 2 * jb + b] = (1.0 if i == 2 * jb + b else 0.0) - (
                        Qs[i, 2 * jb] * D[2 * jb, b] + Qs[i, 2 * jb + 1] * D[2 * jb + 1, b])
        _solve_small(A, r, s)
        sn = 0.0
        for i in range(k2):
            sn += abs(s[i])
        if sn < NEWTON_TOL:
            for i in range(k2):
                z[i] -= s[i]
            return it, STATUS_OK
        r_old = rn
        lam = 1.0
        for i in range(k2):
            o[i] = z[i]
            t[i] = z[i] - s[i]
        while not _inside(t, m) and lam > 1e-12:
            lam *= 0.5
            for i in range(k2):
                t[i] = z[i] - lam * s[i]
        for i in range(k2):
            z[i] = t[i]
    return NEWTON_MAXITER, STATUS_NEWTON


def _films_step(un, Q, u, v, acc, fdofs, rho, kinds, a1, a4, a5, hdiv, avel, dstep, g, p, e_contact, e_wall, work):
    """Add the implicit film forces to the linear part ``un`` of a Newmark step (module docstring).

    Parameters (all arrays are the caller's, preallocated)
    ----------
    un : (n,) new displacement without the films, over ``c_ref``; receives ``un + Q f``.
    Q : (n, 2m) response to each film's unit force (times its sigma, over ``c_ref``).
    u, v, acc : (n,) old displacement, velocity and acceleration (the caller's units).
    fdofs : (m, 2) int, each film's x and y DOF; rho : (m,) ``c_ref / c_j``; kinds : (m,) film model ids.
    a1, a4, a5, hdiv, avel : Newmark coefficients; ``h = rho (-a1 u - a4 v - a5 acc) / hdiv``, velocity ``avel z + h``.
    dstep : the step in the caller's time (the fallback start ``u + dstep v`` where the predictor leaves the bearing).
    g, p : (2m,) film forces over sigma at the last and the step before (predictor); updated.
    work : (2m, 8 + 4m) scratch.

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
        h0 = r0 * (-a1 * u[jx] - a4 * v[jx] - a5 * acc[jx]) / hdiv
        h1 = r0 * (-a1 * u[jy] - a4 * v[jy] - a5 * acc[jy]) / hdiv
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
            z0 = r0 * (u[jx] + dstep * v[jx])
            z1 = r0 * (u[jy] + dstep * v[jy])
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
    zl = work[:, 0]
    h = work[:, 1]
    z = work[:, 2]
    f = work[:, 3]
    r = work[:, 4]
    s = work[:, 5]
    o = work[:, 6]
    t = work[:, 7]
    D = work[:, 8:10]
    Qs = work[:, 10:10 + k2]
    A = work[:, 10 + k2:10 + 2 * k2]
    for j in range(m):
        for a in range(2):
            d = fdofs[j, a]
            i = 2 * j + a
            zl[i] = rho[j] * un[d]
            h[i] = rho[j] * (-a1 * u[d] - a4 * v[d] - a5 * acc[d]) / hdiv
            for c in range(k2):
                Qs[i, c] = rho[j] * Q[d, c]
    for i in range(k2):
        e = 2.0 * g[i] - p[i]
        p[i] = g[i]
        o[i] = e
    for i in range(k2):
        acc_i = zl[i]
        for c in range(k2):
            acc_i += Qs[i, c] * o[c]
        z[i] = acc_i
    for j in range(m):
        x = z[2 * j]
        y = z[2 * j + 1]
        if x * x + y * y >= 0.99:
            x = rho[j] * (u[fdofs[j, 0]] + dstep * v[fdofs[j, 0]])
            y = rho[j] * (u[fdofs[j, 1]] + dstep * v[fdofs[j, 1]])
            ez = x * x + y * y
            if ez >= 0.999:
                x *= 0.999 / math.sqrt(ez)
                y *= 0.999 / math.sqrt(ez)
            z[2 * j] = x
            z[2 * j + 1] = y
    it, flag = _films_newton(kinds, zl, Qs, h, avel, z, f, D, A, r, s, o, t)
    for i in range(k2):
        g[i] = f[i]
    worst = 0
    e2max = -1.0
    for j in range(m):
        e2 = z[2 * j] * z[2 * j] + z[2 * j + 1] * z[2 * j + 1]
        if e2 > e2max:
            e2max = e2
            worst = j
    flag = _contact_flag(flag, e2max, e_contact, e_wall)
    if flag != STATUS_OK:
        return flag, worst, math.sqrt(e2max), it
    for i in range(un.shape[0]):
        add = 0.0
        for c in range(k2):
            add += Q[i, c] * f[c]
        un[i] += add
    return STATUS_OK, -1, 0.0, it


# Inlined into each caller at numba's IR level, so that it is compiled with the caller's flags: the constant-speed
# kernel's (reassociation and contraction: its state update is the hot loop) or the run-up kernel's (none). The
# one-film arithmetic is then exactly that of the kernels before this module. (Two dispatchers of one function with
# different flags would share one on-disk cache entry, numba's key holding no flags: a cold and a warm cache would
# then run different code.)
films_step = numba.njit(inline="always")(_films_step)
