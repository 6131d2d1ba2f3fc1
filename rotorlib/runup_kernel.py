"""The compiled run-up kernel: Newmark steps uniform in shaft angle along a speed profile, K* factorised per step.

Called by :func:`rotorlib.runup.integrate_profiles` (whose module docstring states the equation and the scheme).
The speed changes at every step, so ``K* = a0 M + a1 (C + Omega J) + K`` is assembled and factorised (LU with
partial pivoting, :func:`_lu_factor`) at every step; the films' step is :func:`rotorlib.filmstep.films_step` and the
state update :func:`rotorlib.filmstep.newmark_update`, both shared with the constant-speed kernel of
:mod:`rotorlib.newmark`. No fast-math: the helpers below are compiled with strict IEEE arithmetic, in the order the
one-function kernel had, so a run-up's numbers are the same bit for bit.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from .filmstep import STATUS_NONFINITE, STATUS_OK, films_step, newmark_update, record_stop

__all__ = ["run_kernel"]


@numba.njit(cache=True)
def _lu_factor(A, piv):
    """In-place LU factorisation with partial pivoting (LAPACK getrf layout); returns False if singular."""
    n = A.shape[0]
    for k in range(n):
        p = k
        big = abs(A[k, k])
        for i in range(k + 1, n):
            v = abs(A[i, k])
            if v > big:
                big = v
                p = i
        piv[k] = p
        if big == 0.0:
            return False
        if p != k:
            for j in range(n):
                tmp = A[k, j]
                A[k, j] = A[p, j]
                A[p, j] = tmp
        inv = 1.0 / A[k, k]
        for i in range(k + 1, n):
            f = A[i, k] * inv
            A[i, k] = f
            if f != 0.0:
                for j in range(k + 1, n):
                    A[i, j] -= f * A[k, j]
    return True


@numba.njit(cache=True)
def _lu_solve(A, piv, b):
    """Solve in place with the factors of :func:`_lu_factor`."""
    n = A.shape[0]
    for k in range(n):
        p = piv[k]
        if p != k:
            tmp = b[k]
            b[k] = b[p]
            b[p] = tmp
    for i in range(n):
        acc = b[i]
        for j in range(i):
            acc -= A[i, j] * b[j]
        b[i] = acc
    for i in range(n - 1, -1, -1):
        acc = b[i]
        for j in range(i + 1, n):
            acc -= A[i, j] * b[j]
        b[i] = acc / A[i, i]


@numba.njit(cache=True)
def _time_at_angle(theta, seg_t, seg_w, seg_th, n_seg, j):
    """Time, speed and acceleration where the profile reaches ``theta``, searching segments from ``j``."""
    while j < n_seg - 2 and theta > seg_th[j + 1]:
        j += 1
    w = seg_w[j]
    a = (seg_w[j + 1] - w) / (seg_t[j + 1] - seg_t[j])
    d = theta - seg_th[j]
    s = 2.0 * d / (w + math.sqrt(max(w * w + 2.0 * a * d, 0.0)))  # root of a s^2 / 2 + w s = d, no cancellation
    return seg_t[j] + s, w + a * s, a, j


@numba.njit(cache=True)
def _assemble(M, C, J, K, fg, Fc, Fs, r, u, v, acc, a0, a1, a2, a3, a4, a5, w1, al, th, Ks, x, s1, s2):
    """``K*`` into ``Ks`` and the step's right-hand side into ``x``, at the new step's speed ``w1``, angular
    acceleration ``al`` and shaft angle ``th`` (``s1``, ``s2``: the old state's Newmark combinations)."""
    n = M.shape[0]
    ct = math.cos(th)
    st = math.sin(th)
    w2 = w1 * w1
    for i in range(n):
        s1[i] = a0 * u[i] + a2 * v[i] + a3 * acc[i]
        s2[i] = a1 * u[i] + a4 * v[i] + a5 * acc[i]
    for i in range(n):
        rhs = fg[i] + w2 * (Fc[r, i] * ct + Fs[r, i] * st) + al * (Fc[r, i] * st - Fs[r, i] * ct)
        for jj in range(n):
            cij = C[i, jj] + w1 * J[i, jj]
            rhs += M[i, jj] * s1[jj] + cij * s2[jj]
            Ks[i, jj] = a0 * M[i, jj] + a1 * cij + K[i, jj]
        x[i] = rhs


@numba.njit(cache=True)
def _add_tabulated(tb_dofs, tb_w, tb_coef, w1, a1, s2, Ks, x):
    """The linear bearings tabulated against speed, interpolated linearly at this step's speed ``w1``."""
    it_ = 0
    while it_ < tb_w.shape[0] - 2 and w1 > tb_w[it_ + 1]:
        it_ += 1
    fr = (w1 - tb_w[it_]) / (tb_w[it_ + 1] - tb_w[it_]) if tb_w.shape[0] > 1 else 0.0
    for b in range(tb_dofs.shape[0]):
        for ia in range(2):
            for ib in range(2):
                lo = tb_coef[b, it_, 2 * ia + ib]
                kb = lo + fr * (tb_coef[b, min(it_ + 1, tb_w.shape[0] - 1), 2 * ia + ib] - lo)
                lo = tb_coef[b, it_, 4 + 2 * ia + ib]
                cb = lo + fr * (tb_coef[b, min(it_ + 1, tb_w.shape[0] - 1), 4 + 2 * ia + ib] - lo)
                da = tb_dofs[b, ia]
                db = tb_dofs[b, ib]
                Ks[da, db] += kb + a1 * cb
                x[da] += cb * s2[db]


@numba.njit(cache=True)
def _film_columns(Ks, piv, sig_w, fdofs, w1, col, Qf):
    """The films' influence columns into ``Qf``: ``K*^-1`` times a unit force at each film DOF, times its sigma
    over ``c`` at this step's speed."""
    n = Ks.shape[0]
    for jf in range(sig_w.shape[0]):
        sg = sig_w[jf] * w1
        for a in range(2):
            for i in range(n):
                col[i] = 0.0
            col[fdofs[jf, a]] = sg
            _lu_solve(Ks, piv, col)
            for i in range(n):
                Qf[i, 2 * jf + a] = col[i]


@numba.njit(cache=True)
def _record(out_q, r, m_out, limit, rec_idx, u, v, ur0, vr0, t_old, t1, h, out_dt, every_step):
    """Write the samples of run ``r`` that fall in the step from ``t_old`` to ``t1`` (every step, or at the output
    rate by cubic Hermite interpolation from the old (``ur0``, ``vr0``) and new recorded states); returns the next
    sample's index."""
    n_rec = rec_idx.shape[0]
    if every_step:
        if m_out < limit:
            for m in range(n_rec):
                out_q[r, m_out, m] = u[rec_idx[m]]
            m_out += 1
    else:
        while m_out < limit and m_out * out_dt <= t1:
            s = (m_out * out_dt - t_old) / h
            h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s)
            h10 = s * (1.0 - s) * (1.0 - s)
            h01 = s * s * (3.0 - 2.0 * s)
            h11 = s * s * (s - 1.0)
            for m in range(n_rec):
                i = rec_idx[m]
                out_q[r, m_out, m] = h00 * ur0[m] + h10 * h * vr0[m] + h01 * u[i] + h11 * h * v[i]
            m_out += 1
    return m_out


@numba.njit(cache=True, parallel=True)
def run_kernel(M, C, J, K, fg, Fc, Fs, seg_t, seg_w, seg_th, n_seg, n_steps, dtheta, beta, delta, sig_w, fdofs, rho,
               kinds, tb_dofs, tb_w, tb_coef, e_contact, e_wall, state0, g_init, rec_idx, out_dt, every_step, out_q,
               n_out, status, fail_t, fail_value, fail_film, newton_total):
    """Integrate run r from state0[r] = [u, u', u''] (units of c, per second) along its speed profile.

    The films (``fdofs``, ``rho``, ``kinds``, ``sig_w`` = each film's sigma per rad/s over ``c_ref``) enter through
    :func:`rotorlib.filmstep.films_step`, as in the constant-speed kernel. Linear bearings tabulated against
    speed (``tb_dofs``; coefficients ``kxx kxy kyx kyy cxx cxy cyx cyy`` at the speeds ``tb_w``, rad/s) are
    interpolated at each step's speed and added to ``K`` and ``C`` there.
    """
    n_runs = Fc.shape[0]
    n = M.shape[0]
    n_rec = rec_idx.shape[0]
    for r in numba.prange(n_runs):
        u = state0[r, 0].copy()
        v = state0[r, 1].copy()
        acc = state0[r, 2].copy()
        Ks = np.empty((n, n))
        piv = np.empty(n, dtype=np.int64)
        x = np.empty(n)
        s1 = np.empty(n)
        s2 = np.empty(n)
        ur0 = np.empty(n_rec)
        vr0 = np.empty(n_rec)
        nf = kinds.shape[0]
        Qf = np.empty((n, 2 * nf))
        col = np.empty(n)
        work = np.empty((7 + 6 * nf, 2 * nf))
        g = g_init[r].copy()
        gp = g_init[r].copy()
        status[r] = STATUS_OK
        fail_film[r] = -1
        total = 0
        for m in range(n_rec):
            out_q[r, 0, m] = u[rec_idx[m]]
        m_out = 1
        t_old = 0.0
        j = 0
        limit = out_q.shape[1]
        th_end = seg_th[r, n_seg[r] - 1]
        for k in range(1, n_steps[r] + 1):
            th = min(k * dtheta, th_end)  # the last step may be shorter: it ends with the profile
            t1, w1, al, j = _time_at_angle(th, seg_t[r], seg_w[r], seg_th[r], n_seg[r], j)
            h = t1 - t_old
            a0 = 1.0 / (beta * h * h)
            a1 = delta / (beta * h)
            a2 = 1.0 / (beta * h)
            a3 = 1.0 / (2.0 * beta) - 1.0
            a4 = delta / beta - 1.0
            a5 = h * (delta / (2.0 * beta) - 1.0)
            _assemble(M, C, J, K, fg, Fc, Fs, r, u, v, acc, a0, a1, a2, a3, a4, a5, w1, al, th, Ks, x, s1, s2)
            if tb_dofs.shape[0] > 0:
                _add_tabulated(tb_dofs, tb_w, tb_coef, w1, a1, s2, Ks, x)
            if not _lu_factor(Ks, piv):
                record_stop(status, fail_t, fail_value, fail_film, r, STATUS_NONFINITE, t1, np.nan, -1)
                break
            _lu_solve(Ks, piv, x)
            if nf > 0:
                _film_columns(Ks, piv, sig_w, fdofs, w1, col, Qf)
                # film velocity per tau: u_b' / Omega = (a1 z + h) / Omega with h from the Newmark velocity update
                flag, film, e, it = films_step(x, Qf, u, 0, v, 0, acc, 0, fdofs, rho, kinds, a1, a4, a5, w1, a1 / w1,
                                               h, g, gp, e_contact, e_wall, work)
                total += it
                if flag != STATUS_OK:
                    record_stop(status, fail_t, fail_value, fail_film, r, flag, t1, e, film)
                    break
            for m in range(n_rec):
                ur0[m] = u[rec_idx[m]]
                vr0[m] = v[rec_idx[m]]
            if not newmark_update(x, u, 0, v, 0, acc, 0, a0, a1, a2, a3, a4, a5, True):
                record_stop(status, fail_t, fail_value, fail_film, r, STATUS_NONFINITE, t1, np.nan, -1)
                break
            m_out = _record(out_q, r, m_out, limit, rec_idx, u, v, ur0, vr0, t_old, t1, h, out_dt, every_step)
            t_old = t1
        n_out[r] = m_out
        newton_total[r] = total
