"""Run-up and run-down: Newmark integration with the shaft speed changing in time, spectrograms, whip onset/offset.

Equation
--------
In dimensional time t, with displacements over the journal clearance c (``u = q / c``),

``M u'' + (C + Omega(t) J) u' + K u = (F_e(t) + F_g + F_b) / c``.

The speed follows a :class:`SpeedProfile` (piecewise constant angular acceleration); the shaft angle is its
integral, ``theta(t) = int Omega dt``, computed exactly (a quadratic in t on each piece), so the unbalance turns with
the shaft. An unbalance ``me`` at phase ``phi`` sits at ``r_u = r + e (cos(theta + phi), sin(theta + phi))``; the
force it puts on the shaft is ``-m d^2/dt^2 [e (cos, sin)]``:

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

Spectrogram and whip
--------------------
:meth:`RunResult.spectrogram` cuts the recorded signal into overlapping windows and takes the amplitude spectrum of
each (:func:`rotorlib.signal.amplitude_spectrum`); :func:`whip_speeds` tracks the largest subsynchronous line near
the first natural frequency and reports where it rises above a threshold on the way up and falls below it on the
way down.
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numba
import numpy as np

from . import checks
from .bearings import film_model
from .cache import atomic_save_npz, cache_path, enabled, input_key, read_entry, source_key, write_entry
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
    wall_limit,
)
from .model import LinearModel, build_model
from .newmark import OFFSET, NewmarkScheme, _contact_error, _default_dofs
from .signal import amplitude_spectrum, mask_runs

__all__ = [
    "RunResult",
    "Spectrogram",
    "SpeedProfile",
    "WhipSpeeds",
    "integrate_profile",
    "integrate_profiles",
    "spectrogram",
    "whip_speeds",
]

RPM = math.pi / 30


# ---------------------------------------------------------------------------------------------------------------
# Speed profile
# ---------------------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class SpeedProfile:
    """Shaft speed against time, piecewise linear (constant angular acceleration between breakpoints).

    Attributes
    ----------
    times_s : tuple of float
        Breakpoint times, strictly increasing, starting at 0.
    speeds_rpm : tuple of float
        Speed at each breakpoint (rev/min, > 0).

    Examples
    --------
    >>> p = SpeedProfile.up_down(600, 3600, 100)      # up at 100 rev/min/s, then down
    >>> p.duration_s, float(p.speed_rpm(15.0)), float(p.acceleration_rpm_s(45.0))
    (60.0, 2100.0, -100.0)
    >>> round(float(p.angle(30.0)) / (2 * np.pi), 6)  # revolutions to the top: mean 35 rev/s for 30 s
    1050.0
    """

    times_s: tuple[float, ...]
    speeds_rpm: tuple[float, ...]

    def __post_init__(self) -> None:
        t = checks.real_array(self.times_s, "SpeedProfile", "times_s")
        s = checks.real_array(self.speeds_rpm, "SpeedProfile", "speeds_rpm")
        if t.ndim != 1 or t.size < 2 or t.size != s.size:
            raise InputError("SpeedProfile: allowed: two or more breakpoints, as many times as speeds")
        if t[0] != 0 or not np.all(np.diff(t) > 0) or not np.all(np.isfinite(t)):
            raise InputError(f"SpeedProfile: times_s = {self.times_s!r}: allowed: strictly increasing from 0")
        if not np.all(np.isfinite(s)) or np.any(s <= 0):
            raise InputError(f"SpeedProfile: speeds_rpm = {self.speeds_rpm!r}: allowed: speeds > 0 rev/min "
                             "(the steps are uniform in shaft angle)")
        object.__setattr__(self, "times_s", tuple(float(v) for v in t))
        object.__setattr__(self, "speeds_rpm", tuple(float(v) for v in s))

    @classmethod
    def constant(cls, speed_rpm: float, duration_s: float) -> SpeedProfile:
        """A constant speed for ``duration_s``."""
        speed = checks.speed_rpm(speed_rpm, "SpeedProfile.constant")
        duration = checks.finite(duration_s, "SpeedProfile.constant", "duration_s", low=0, low_open=True)
        return cls((0.0, duration), (speed, speed))

    @classmethod
    def ramp(cls, start_rpm: float, stop_rpm: float, rate_rpm_s: float, hold_s: float = 0.0) -> SpeedProfile:
        """From ``start_rpm`` to ``stop_rpm`` at ``|rate_rpm_s|`` (rev/min per second), optionally held before."""
        start_rpm = checks.speed_rpm(start_rpm, "SpeedProfile.ramp", name="start_rpm")
        stop_rpm = checks.speed_rpm(stop_rpm, "SpeedProfile.ramp", name="stop_rpm")
        hold_s = checks.finite(hold_s, "SpeedProfile.ramp", "hold_s", low=0)
        if stop_rpm == start_rpm:
            raise InputError(f"SpeedProfile.ramp: stop_rpm = {stop_rpm!r} = start_rpm: allowed: a speed other than "
                             "start_rpm (SpeedProfile.constant holds one speed)")
        rate = _rate(rate_rpm_s)
        t1 = abs(stop_rpm - start_rpm) / rate
        if hold_s > 0:
            return cls((0.0, hold_s, hold_s + t1), (start_rpm, start_rpm, stop_rpm))
        return cls((0.0, t1), (start_rpm, stop_rpm))

    @classmethod
    def up_down(cls, low_rpm: float, high_rpm: float, rate_rpm_s: float, hold_s: float = 0.0) -> SpeedProfile:
        """Run-up from ``low_rpm`` to ``high_rpm`` and run-down back, at ``rate_rpm_s``, held ``hold_s`` at the top."""
        low_rpm = checks.speed_rpm(low_rpm, "SpeedProfile.up_down", name="low_rpm")
        high_rpm = checks.speed_rpm(high_rpm, "SpeedProfile.up_down", name="high_rpm")
        hold_s = checks.finite(hold_s, "SpeedProfile.up_down", "hold_s", low=0)
        rate = _rate(rate_rpm_s)
        if not 0 < low_rpm < high_rpm:
            raise InputError(f"SpeedProfile.up_down: low = {low_rpm!r}, high = {high_rpm!r}: allowed: 0 < low < high")
        t1 = (high_rpm - low_rpm) / rate
        if hold_s > 0:
            return cls((0.0, t1, t1 + hold_s, 2 * t1 + hold_s), (low_rpm, high_rpm, high_rpm, low_rpm))
        return cls((0.0, t1, 2 * t1), (low_rpm, high_rpm, low_rpm))

    @property
    def duration_s(self) -> float:
        """Length of the profile (s)."""
        return self.times_s[-1]

    def _pieces(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        T = np.asarray(self.times_s)
        j = np.clip(np.searchsorted(T, t, side="right") - 1, 0, len(T) - 2)
        w = np.asarray(self.speeds_rpm) * RPM
        a = np.diff(w) / np.diff(T)
        return j, t - T[j], a[j]

    def speed_rpm(self, t) -> np.ndarray:
        """Speed (rev/min) at times ``t`` (s)."""
        t = np.asarray(t, dtype=float)
        j, s, a = self._pieces(t)
        return (np.asarray(self.speeds_rpm)[j] * RPM + a * s) / RPM

    def acceleration_rpm_s(self, t) -> np.ndarray:
        """Angular acceleration (rev/min per second) at times ``t`` (the right-hand value at a breakpoint)."""
        t = np.asarray(t, dtype=float)
        return self._pieces(t)[2] / RPM

    def _breakpoint_angles(self) -> np.ndarray:
        T = np.asarray(self.times_s)
        w = np.asarray(self.speeds_rpm) * RPM
        return np.concatenate([[0.0], np.cumsum(0.5 * (w[1:] + w[:-1]) * np.diff(T))])

    def angle(self, t) -> np.ndarray:
        """Shaft angle ``theta(t) = int_0^t Omega dt`` (rad), exact."""
        t = np.asarray(t, dtype=float)
        j, s, a = self._pieces(t)
        w = np.asarray(self.speeds_rpm) * RPM
        return self._breakpoint_angles()[j] + w[j] * s + 0.5 * a * s * s

    @property
    def revolutions(self) -> float:
        """Shaft revolutions over the whole profile."""
        return float(self._breakpoint_angles()[-1] / (2 * np.pi))

    def to_dict(self) -> dict[str, Any]:
        """Plain data (for cache keys)."""
        return {"times_s": list(self.times_s), "speeds_rpm": list(self.speeds_rpm)}


def _rate(rate_rpm_s: float) -> float:
    r = abs(checks.finite(rate_rpm_s, "SpeedProfile", "rate_rpm_s",
                          allowed="a finite rate != 0 rev/min per second"))
    if not r > 0:
        raise InputError(f"SpeedProfile: rate_rpm_s = {rate_rpm_s!r}: allowed: a finite rate != 0 rev/min per second")
    return r


# ---------------------------------------------------------------------------------------------------------------
# Compiled kernel
# ---------------------------------------------------------------------------------------------------------------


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


@numba.njit(cache=True, parallel=True)
def _kernel(M, C, J, K, fg, Fc, Fs, seg_t, seg_w, seg_th, n_seg, n_steps, dtheta, beta, delta, sig_w, fdofs, rho,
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
            if tb_dofs.shape[0] > 0:  # tabulated bearings at this step's speed (linear interpolation)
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
            if not _lu_factor(Ks, piv):
                status[r] = STATUS_NONFINITE
                fail_t[r] = t1
                fail_value[r] = np.nan
                break
            _lu_solve(Ks, piv, x)
            if nf > 0:
                # the films' influence columns: K*^-1 times a unit force at each film DOF, times its sigma over c
                for jf in range(nf):
                    sg = sig_w[jf] * w1
                    for a in range(2):
                        for i in range(n):
                            col[i] = 0.0
                        col[fdofs[jf, a]] = sg
                        _lu_solve(Ks, piv, col)
                        for i in range(n):
                            Qf[i, 2 * jf + a] = col[i]
                # film velocity per tau: u_b' / Omega = (a1 z + h) / Omega with h from the Newmark velocity update
                flag, film, e, it = films_step(x, Qf, u, 0, v, 0, acc, 0, fdofs, rho, kinds, a1, a4, a5, w1, a1 / w1,
                                               h, g, gp, e_contact, e_wall, work)
                total += it
                if flag != STATUS_OK:
                    status[r] = flag
                    fail_t[r] = t1
                    fail_value[r] = e
                    fail_film[r] = film
                    break
            for m in range(n_rec):
                ur0[m] = u[rec_idx[m]]
                vr0[m] = v[rec_idx[m]]
            finite = True
            for i in range(n):
                du = x[i] - u[i]
                anew = a0 * du - a2 * v[i] - a3 * acc[i]
                v[i] = a1 * du - a4 * v[i] - a5 * acc[i]
                acc[i] = anew
                u[i] = x[i]
                if not math.isfinite(x[i]):
                    finite = False
            if not finite:
                status[r] = STATUS_NONFINITE
                fail_t[r] = t1
                fail_value[r] = np.nan
                break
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
            t_old = t1
        n_out[r] = m_out
        newton_total[r] = total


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
    steps_per_rev: int = 128,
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
        Newmark steps per shaft revolution (uniform in shaft angle; 128 as the sweeps).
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
    if not isinstance(steps_per_rev, int | np.integer) or steps_per_rev < 8:
        raise InputError(f"steps_per_rev = {steps_per_rev!r}: allowed: an integer >= 8")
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
        inputs = {"code": source_key(__name__), "rotor": models[i].rotor.to_dict(), "kind": m.kind,
                  "journal": m.journal, "matrices": input_key({"M": m.M, "K": m.K, "C": m.C, "J": m.J}),
                  "profile": profiles[i].to_dict(), "steps_per_rev": int(steps_per_rev),
                  "sample_rate_hz": sample_rate_hz, "dofs": list(dofs), "gamma": scheme.gamma,
                  "initial": initial if isinstance(initial, str) else initial.tolist(),
                  "initial_offset": [float(v) for v in initial_offset],
                  "contact_eccentricity": float(contact_eccentricity)}
        # the JSON form, as a saved file holds it (tuples become lists): a computed and a loaded run compare equal
        return json.loads(json.dumps(inputs))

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
        fresh = _run(m, [models[i] for i in todo], [profiles[i] for i in todo], int(steps_per_rev), sample_rate_hz,
                     dofs, rec_idx, scheme, initial, initial_offset, float(contact_eccentricity))
        for i, res in zip(todo, fresh, strict=True):
            res.inputs = inputs_of(i)
            results[i] = res
            write_entry(paths[i], res.save)
    return results  # type: ignore[return-value]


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
        f = f.copy()
        for jf, jb in enumerate(films):
            jx, jy = fdofs[jf]
            e0 = math.hypot(u0[jx], u0[jy]) * rho[jf]
            if e0 >= 1:
                raise ContactError(e0, p.speeds_rpm[0], 0.0, clearance_m=jb.clearance, node=jb.node,
                                   limit=e_contact, bearing=jb.label if nf > 1 else None)
            fx, fy = film_model(jb.model).force(rho[jf] * u0[jx], rho[jf] * u0[jy], rho[jf] * v0[jx] / w0,
                                                rho[jf] * v0[jy] / w0)
            g_init[r, 2 * jf:2 * jf + 2] = fx, fy
            f[jx] += sig_w[jf] * w0 * fx
            f[jy] += sig_w[jf] * w0 * fy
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
    _kernel(np.ascontiguousarray(m.M), np.ascontiguousarray(m.C), np.ascontiguousarray(m.J),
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


# ---------------------------------------------------------------------------------------------------------------
# Spectrogram and whip onset
# ---------------------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Spectrogram:
    """Short-time amplitude spectra along a transient (a cascade against time and speed).

    Attributes
    ----------
    t_s : ndarray
        ``(n_windows,)`` centre of each window (s).
    speed_rpm : ndarray
        Mean speed over each window (shaft angle swept over its duration).
    speed_span_rpm : ndarray
        Speed change across each window (signed): the smear of lines that follow the speed.
    direction : ndarray of int
        +1 while the speed rises (window centre), -1 while it falls, 0 where it is held.
    freq_hz : ndarray
        ``(n_freq,)``.
    amplitude : ndarray
        ``(n_windows, n_freq)`` in the signal's unit (:func:`rotorlib.signal.amplitude_spectrum` scaling).
    window_s, hop_s, resolution_hz : float
    """

    t_s: np.ndarray
    speed_rpm: np.ndarray
    speed_span_rpm: np.ndarray
    direction: np.ndarray
    freq_hz: np.ndarray
    amplitude: np.ndarray
    window_s: float
    hop_s: float
    resolution_hz: float


def spectrogram(x: np.ndarray, fs: float, profile: SpeedProfile, window_s: float = 1.0, hop_s: float | None = None,
                window: str = "hann") -> Spectrogram:
    """Amplitude spectra of overlapping windows of ``x`` (sampled at ``fs`` from t = 0 along ``profile``).

    Each window of ``round(window_s fs)`` samples, every ``round(hop_s fs)`` (default a quarter window), goes
    through :func:`rotorlib.signal.amplitude_spectrum` (mean removed, Hann by default): resolution
    ``1 / window_s``. Speeds and directions come from the profile.

    Examples
    --------
    >>> p = SpeedProfile.ramp(3000, 6000, 300)                # 10 s
    >>> t = np.arange(10_001) / 1000.0
    >>> sg = spectrogram(1e-5 * np.cos(2 * np.pi * 28.0 * t), 1000.0, p, window_s=1.0)
    >>> sg.amplitude.shape, sg.resolution_hz, float(sg.freq_hz[np.argmax(sg.amplitude[0])])
    ((37, 501), 1.0, 28.0)
    >>> round(float(sg.speed_rpm[0]), 6), int(sg.direction[0])      # over the samples at 0 .. 0.999 s
    (3149.85, 1)
    """
    x = checks.real_array(x, "spectrogram", "x")
    if x.ndim != 1:
        raise InputError(f"spectrogram: x of shape {x.shape}: allowed: one 1-D record")
    fs = checks.finite(fs, "spectrogram", "fs", low=0, low_open=True, allowed="a sample rate > 0 Hz")
    if not isinstance(profile, SpeedProfile):
        raise InputError(f"spectrogram: profile = {profile!r:.60}: allowed: the SpeedProfile of the record")
    window_s = checks.finite(window_s, "spectrogram", "window_s", low=0, low_open=True)
    if hop_s is not None:
        hop_s = checks.finite(hop_s, "spectrogram", "hop_s", low=0, low_open=True)
    nw = round(window_s * fs)
    hop = round((hop_s if hop_s is not None else window_s / 4) * fs)
    if nw < 8 or hop < 1 or x.ndim != 1 or x.size < nw:
        raise InputError(f"spectrogram: window {window_s!r} s, hop {hop_s!r} s at {fs:g} Hz on {x.size} samples: "
                         "allowed: a window of >= 8 samples, no longer than the record, a hop >= 1 sample")
    starts = np.arange(0, x.size - nw + 1, hop)
    view = np.lib.stride_tricks.sliding_window_view(x, nw)[starts]
    amps = []
    spec = None
    for k in range(0, len(starts), 256):  # chunks keep the windowed copies small
        spec = amplitude_spectrum(view[k : k + 256], fs, window)
        amps.append(spec.amplitude)
    t0 = starts / fs
    t1 = (starts + nw - 1) / fs
    dth = profile.angle(t1) - profile.angle(t0)
    speed = dth / (t1 - t0) / RPM
    span = profile.speed_rpm(t1) - profile.speed_rpm(t0)
    mid = 0.5 * (t0 + t1)
    direction = np.sign(np.round(profile.acceleration_rpm_s(mid), 12)).astype(int)
    return Spectrogram(mid, speed, span, direction, spec.freq_hz, np.concatenate(amps), nw / fs, hop / fs,
                       spec.resolution_hz)


@dataclass(frozen=True)
class WhipSpeeds:
    """Whip onset on a run-up and its disappearance on the run-down, from a spectrogram.

    Attributes
    ----------
    onset_rpm : float or None
        Run-up: the speed above which the subsynchronous line stays above the threshold up to the top speed (the
        start of the last run of whipping windows of the run-up, interpolated between windows in log amplitude);
        None if the rotor does not whip at the top.
    offset_rpm : float or None
        Run-down: the speed below which it has fallen under the threshold (end of the first run of whipping windows,
        interpolated likewise); None if it still whips at the end (or never whips on the way down).
    hysteresis_rpm : float or None
        ``onset_rpm - offset_rpm`` where both exist.
    threshold : float
        Amplitude (the signal's unit) a window's subsynchronous line must reach to count as whip.
    band_hz : tuple of float
        Frequency band searched for the line.
    sub_amplitude, sub_hz : ndarray
        ``(n_windows,)`` amplitude and frequency of the largest line in the band below the running speed.
    whipping : ndarray of bool
    intervals_up, intervals_down : tuple of (float, float)
        Every run of whipping windows on the way up (down), as (speed where it starts, speed where it ends),
        interpolated like the onset; an end at the first or last window is that window's speed. Earlier whirl or
        islands of whip show here besides the onset and offset.
    """

    onset_rpm: float | None
    offset_rpm: float | None
    hysteresis_rpm: float | None
    threshold: float
    band_hz: tuple[float, float]
    sub_amplitude: np.ndarray
    sub_hz: np.ndarray
    whipping: np.ndarray
    intervals_up: tuple[tuple[float, float], ...] = ()
    intervals_down: tuple[tuple[float, float], ...] = ()


def _runs(idx: np.ndarray, whip: np.ndarray, speed: np.ndarray, amp: np.ndarray, thr: float):
    """(start, end) speeds of each run of whipping windows among ``idx`` (in time order)."""
    out = []
    for i, j in mask_runs(whip[idx]):
        a = float(speed[idx[i]]) if i == 0 else _crossing(speed, amp, thr, idx[i - 1], idx[i])
        b = float(speed[idx[j]]) if j == idx.size - 1 else _crossing(speed, amp, thr, idx[j + 1], idx[j])
        out.append((a, b))
    return tuple(out)


def _crossing(speed: np.ndarray, amp: np.ndarray, thr: float, i_below: int, i_above: int) -> float:
    """Speed where log amplitude crosses log threshold between two neighbouring windows (linear in between)."""
    a, b = math.log(max(amp[i_below], 1e-300)), math.log(amp[i_above])
    w = (math.log(thr) - a) / (b - a) if b != a else 1.0
    return float(speed[i_below] + min(max(w, 0.0), 1.0) * (speed[i_above] - speed[i_below]))


def whip_speeds(spec: Spectrogram, fn1_hz: float, threshold: float, band: tuple[float, float] = (0.6, 1.4),
                sync_margin_bins: float = 3.0) -> WhipSpeeds:
    """Whip onset (run-up), offset (run-down) and the hysteresis between, from the subsynchronous line near fn1.

    In each window the largest amplitude is taken over the bins with ``band[0] fn1 <= f <= band[1] fn1`` that lie
    below the running frequency by more than ``sync_margin_bins`` bins plus the window's speed smear (so that the
    synchronous line and its window lobe, near the first critical speed, are not taken for whip). A window whips if
    that amplitude reaches ``threshold``. The run-up's onset is the start of its last whipping run if that run
    reaches the top (the end of the run-up); the run-down's offset the end of its first whipping run if that run
    starts at the top. Both are interpolated between the two windows around the crossing, in log amplitude (the
    whip grows and decays exponentially). Earlier whirl (e.g. the half-speed whirl near 2 fn1) is a separate run and
    is not taken for the whip.

    Examples
    --------
    A line at fn1 = 28 Hz of amplitude 1 between 4,500 and 5,500 rev/min on the way up and down to 4,000 on the
    way down, nothing elsewhere:

    >>> p = SpeedProfile.up_down(3000, 6000, 100)
    >>> fs = 500.0
    >>> t = np.arange(int(60 * fs) + 1) / fs
    >>> s = p.speed_rpm(t)
    >>> on = np.where(np.gradient(s) > 0, s >= 4500, s >= 4000)
    >>> sg = spectrogram(np.where(on, 1.0, 1e-4) * np.cos(2 * np.pi * 28.0 * t), fs, p, window_s=1.0, hop_s=0.5)
    >>> w = whip_speeds(sg, 28.0, threshold=0.1)
    >>> round(w.onset_rpm, -2), round(w.offset_rpm, -2), round(w.hysteresis_rpm, -2)   # within a window (100)
    (4500.0, 4000.0, 500.0)
    """
    if not isinstance(spec, Spectrogram):
        raise InputError(f"whip_speeds: spec = {spec!r:.60}: allowed: a Spectrogram (runup.spectrogram)")
    fn1_hz = checks.finite(fn1_hz, "whip_speeds", "fn1_hz", low=0, low_open=True)
    threshold = checks.finite(threshold, "whip_speeds", "threshold", low=0, low_open=True)
    band = checks.pair(band, "whip_speeds", "band", increasing=True, low=0)
    sync_margin_bins = checks.finite(sync_margin_bins, "whip_speeds", "sync_margin_bins", low=0)
    f = spec.freq_hz
    fr = spec.speed_rpm / 60
    margin = sync_margin_bins * spec.resolution_hz + np.abs(spec.speed_span_rpm) / 60
    inband = (f[None, :] >= band[0] * fn1_hz) & (f[None, :] <= band[1] * fn1_hz)
    ok = inband & (f[None, :] < (fr - margin)[:, None])
    amp = np.where(ok, spec.amplitude, 0.0)
    k = np.argmax(amp, axis=1)
    sub = amp[np.arange(len(k)), k]
    sub_hz = np.where(sub > 0, f[k], np.nan)
    whip = sub >= threshold
    speed = spec.speed_rpm

    onset = None
    up = np.flatnonzero(spec.direction > 0)
    if up.size and whip[up[-1]]:
        i = up.size - 1
        while i > 0 and whip[up[i - 1]]:
            i -= 1
        onset = float(speed[up[0]]) if i == 0 else _crossing(speed, sub, threshold, up[i - 1], up[i])
    offset = None
    down = np.flatnonzero(spec.direction < 0)
    if down.size and whip[down[0]]:
        i = 0
        while i + 1 < down.size and whip[down[i + 1]]:
            i += 1
        if i + 1 < down.size:
            offset = _crossing(speed, sub, threshold, down[i + 1], down[i])
    hyst = onset - offset if onset is not None and offset is not None else None
    return WhipSpeeds(onset, offset, hyst, float(threshold), (band[0] * fn1_hz, band[1] * fn1_hz), sub, sub_hz, whip,
                      _runs(up, whip, speed, sub, threshold), _runs(down, whip, speed, sub, threshold))
