"""The run-up integrator (rotorlib.runup) against results that do not come from it.

* at constant speed it is the constant-speed Newmark integrator (a time scaling of the same scheme);
* the unbalance's Euler force: a free rotor's momentum with the unbalance mass is conserved while it spins up;
* a slow run-up of the linear rotor passes the critical speed with the frequency-domain steady-state peak;
* the speed profile's shaft angle is the integral of its speed, and the steps are uniform in that angle;
* spectrogram and whip detection on signals with known content, then the rig's whip hysteresis;
* contact: a run-up that takes the journal to the default limit stops there with speed, time and film, and a
  Newton failure next to the wall is contact.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import minimize_scalar

import rotorlib as rl
from rotorlib.errors import ContactError, DivergenceError, InputError
from rotorlib.filmstep import wall_limit as _wall_limit
from rotorlib.newmark import CONTACT_ECCENTRICITY, integrate
from rotorlib.paper.rig import loading_condition
from rotorlib.runup import integrate_profile, integrate_profiles
from rotorlib.runup_spectra import spectrogram, whip_speeds
from rotorlib.speed_profile import SpeedProfile
from rotorlib.stability import threshold_speed

C = 0.3e-3  # rig clearance (m)



# -------------------------------------------------------------------------------------------- the profile


def test_profile_angle_is_the_integral_of_speed():
    # exact quadratic pieces against adaptive quadrature of the speed: 1e-10 relative (quad's tolerance)
    p = SpeedProfile((0.0, 2.0, 2.5, 6.0), (600.0, 3000.0, 3000.0, 1000.0))
    for t in (0.3, 2.0, 2.2, 5.9, 6.0):
        ref = quad(lambda s: float(p.speed_rpm(s)) * np.pi / 30, 0.0, t, points=[2.0, 2.5], epsabs=0,
                   epsrel=1e-13)[0]
        assert float(p.angle(t)) == pytest.approx(ref, rel=1e-10)
    assert float(p.acceleration_rpm_s(1.0)) == pytest.approx(1200.0) and float(p.acceleration_rpm_s(2.2)) == 0.0


def test_steps_are_uniform_in_shaft_angle(rig):
    # recorded at every step: step k ends where the shaft has turned 2 pi k / N (1e-9 rad, rounding of t),
    # the last step ends with the profile
    p = SpeedProfile.ramp(2000, 3000, 2000.0)
    r = integrate_profile(rig, p, steps_per_rev=64, sample_rate_hz=None)
    theta = p.angle(r.t)
    np.testing.assert_allclose(theta[:-1], 2 * np.pi * np.arange(len(theta) - 1) / 64, rtol=0, atol=1e-9)
    assert r.t[-1] == pytest.approx(p.duration_s, abs=1e-12)


def test_bad_profiles_are_refused():
    with pytest.raises(InputError, match="speeds > 0"):
        SpeedProfile((0.0, 1.0), (0.0, 1000.0))
    with pytest.raises(InputError, match="strictly increasing"):
        SpeedProfile((0.0, 1.0, 1.0), (500.0, 1000.0, 900.0))
    with pytest.raises(InputError, match="rate"):
        SpeedProfile.ramp(1000, 2000, 0.0)


# ------------------------------------------------------------------------------------------ the integrator


@pytest.mark.parametrize("speed", [3000.0, 6000.0])
def test_constant_speed_reproduces_newmark_integrate(rig, speed):
    """At Omega' = 0 the dimensional scheme is the dimensionless one with dt = dtau / Omega: the journal
    trajectory of 20 revolutions under the first loading condition equals rotorlib.newmark.integrate within
    1e-9 c (issue's target). They differ in formulation only (the run-up kernel carries the acceleration, the other
    eliminates it with the equation of motion, which Newton satisfies to 1e-10 c): measured 2e-11 and 7e-11 c."""
    lc1 = loading_condition(rig, 1)
    a = integrate(lc1, speed, revolutions=20, steps_per_rev=128)
    b = integrate_profile(lc1, SpeedProfile.constant(speed, 20 * 60 / speed), steps_per_rev=128,
                          sample_rate_hz=None)
    n = len(a.q)
    assert len(b.q) == n + 1  # the run-up records the end of the last revolution too
    assert np.max(np.abs(a.q - b.q[:n])) / C < 1e-9
    np.testing.assert_allclose(b.t[:n], a.t, rtol=1e-12, atol=1e-15)


def test_sampled_output_equals_the_steps_where_they_coincide(rig):
    # with fs = N fr at constant speed every sample falls on a step end: the Hermite interpolant returns the step
    # value (1e-12 c: only the rounding of the sample time enters)
    speed, N = 4000.0, 64
    p = SpeedProfile.constant(speed, 0.3)
    steps, sampled = integrate_profiles(rig, [p, p], steps_per_rev=N, sample_rate_hz=None)[0], integrate_profiles(
        rig, [p], steps_per_rev=N, sample_rate_hz=N * speed / 60)[0]
    n = min(len(steps.q), len(sampled.q))
    assert n > 1000 and np.max(np.abs(steps.q[:n] - sampled.q[:n])) / C < 1e-12


def _free_rotor():
    return rl.rotor_from_dict({
        "rotor": {"name": "free shaft", "gravity": 0.0},
        "sections": [{"length": 0.3, "outer_diameter": 0.02, "E": 2e11, "G": 8e10, "density": 7800}],
        "points": [{"node": 1, "mass": 2.0, "Jd": 1e-3, "Jp": 2e-3}, {"node": 2, "mass": 1.0, "Jd": 1e-3}],
        "unbalance": [{"node": 1, "me": 1e-4, "phase_deg": 30.0}],
    })


def _momentum_error(m, p, N):
    r = integrate_profile(m, p, steps_per_rev=N, sample_rate_hz=None, initial="rest", dofs=("x1", "y1", "x2", "y2"))
    masses = (2.0, 1.0)
    me, phi = 1e-4, np.radians(30.0)
    th = p.angle(r.t) + phi
    w0 = float(p.speed_rpm(0.0)) * np.pi / 30
    Px = r["x1"] * masses[0] + r["x2"] * masses[1] + me * np.cos(th)
    Py = r["y1"] * masses[0] + r["y2"] * masses[1] + me * np.sin(th)
    Px_ref = me * np.cos(phi) - me * w0 * np.sin(phi) * r.t
    Py_ref = me * np.sin(phi) + me * w0 * np.cos(phi) * r.t
    return max(np.abs(Px - Px_ref).max(), np.abs(Py - Py_ref).max()) / me, r.t, th


def test_unbalance_euler_force_conserves_momentum():
    """The sign of the Omega' term, by momentum: a free rotor (no bearings, no damping, no gravity) spun up at
    6,000 rev/min per second from 300 to 3,300 rev/min, from rest. Nothing outside acts on rotor plus unbalance
    mass, so ``P = sum m_i r_i + me (cos, sin)(theta + phi)`` moves at its initial rate, ``P(t) = P(0) + P'(0) t``
    with ``P'(0) = me Omega_0 (-sin, cos)(phi)``.

    Newmark integrates the force by the trapezoidal rule, so P is kept to O(h^2) only: the error must shrink by 4
    when the step is halved (3.6 to 4.4; measured 4.00) and stay below 1e-2 me at 128 steps per revolution
    (measured 6.4e-3 me). With the Euler term's sign flipped it would not converge: the centre would move by twice
    the double integral of ``me Omega' (sin, -cos) / M``, which is computed below: over 1 me (measured 16 me).
    """
    m = rl.build_model(_free_rotor(), "lmm", "spring")
    p = SpeedProfile.ramp(300.0, 3300.0, 6000.0)  # Omega' / Omega^2 = 0.64 at the start
    e128, t, th = _momentum_error(m, p, 128)
    e256, _, _ = _momentum_error(m, p, 256)
    assert e128 < 1e-2 and 3.6 < e128 / e256 < 4.4, (e128, e256)
    alpha = float(p.acceleration_rpm_s(0.0)) * np.pi / 30
    euler_x = 2 * alpha * 1e-4 * np.sin(th) / 3.0
    dx = np.concatenate([[0.0], np.cumsum(0.5 * (euler_x[1:] + euler_x[:-1]) * np.diff(t))])
    shift = np.concatenate([[0.0], np.cumsum(0.5 * (dx[1:] + dx[:-1]) * np.diff(t))])
    assert np.abs(shift).max() * 3.0 / 1e-4 > 1.0


def _steady_peak(m, dof_x):
    Fc, Fs = m.unbalance_force()

    def amp(w):
        Q = np.linalg.solve(m.K - w**2 * m.M + 1j * w * (m.C + w * m.J), w**2 * (Fc - 1j * Fs))
        return abs(Q[dof_x])

    grid = np.linspace(1000, 2500, 1501) * np.pi / 30
    i = int(np.argmax([amp(w) for w in grid]))
    res = minimize_scalar(lambda w: -amp(w), bounds=(grid[i - 1], grid[i + 1]), method="bounded",
                          options={"xatol": 1e-9})
    return -res.fun, res.x * 30 / np.pi


def test_slow_run_up_of_the_linear_rotor_passes_the_critical_speed_with_the_steady_peak(rig):
    """The rig with the journal as its spring (linear, isotropic: the unbalance orbit is a circle), no gravity,
    first loading condition, through the first critical speed at 10 and 20 rev/min per second, up and down.

    Reference: the peak over speed of the steady-state (frequency-domain) amplitude of disc 2, 4.94 mm at
    1,725 rev/min. A slow passage follows it with a lag: the peak of the orbit radius is within 1 % of it
    (measured -0.1 % and -0.5 % at 10 rev/min/s, up and down), reached after the critical speed on the way up and
    before it on the way down, by a shift that grows in proportion to the acceleration at these slow rates
    (5.1 and 10.0 rev/min up; twice the acceleration, 1.8 to 2.2 times the shift).
    """
    lc1 = loading_condition(rig.replace(gravity=0.0), 1)
    m = rl.build_model(lc1, "lmm", "spring")
    A, speed_c = _steady_peak(m, m.dof("x4"))
    shifts = {}
    for rate in (10.0, 20.0):
        up, down = integrate_profiles(m, [SpeedProfile.ramp(1000, 2500, rate), SpeedProfile.ramp(2500, 1000, rate)],
                                      dofs=("x4", "y4"), sample_rate_hz=1000.0)
        for key, run in (("up", up), ("down", down)):
            radius = np.hypot(run["x4"], run["y4"])
            k = int(np.argmax(radius))
            if rate == 10.0:
                assert radius[k] == pytest.approx(A, rel=0.01)
            shifts[key, rate] = run.speed_rpm[k] - speed_c
    assert shifts["up", 10.0] > 0 > shifts["down", 10.0]
    for key in ("up", "down"):
        assert 1.8 < shifts[key, 20.0] / shifts[key, 10.0] < 2.2


# -------------------------------------------------------------------------------- spectrogram and whip


def test_spectrogram_reads_a_known_line_and_speed():
    # a 28 Hz line of amplitude 2e-5 in every window (on a bin: 1 s windows), window speeds = mean over the samples
    p = SpeedProfile.up_down(3000, 5000, 400)
    fs = 1000.0
    t = np.arange(int(p.duration_s * fs) + 1) / fs
    sg = spectrogram(2e-5 * np.cos(2 * np.pi * 28.0 * t) + 1e-5 * np.cos(p.angle(t)), fs, p, window_s=1.0,
                     hop_s=0.5)
    k = int(np.argmin(np.abs(sg.freq_hz - 28.0)))
    np.testing.assert_allclose(sg.amplitude[:, k], 2e-5, rtol=1e-3)  # the fr line's leakage stays below 1e-3
    i = 3
    lo, hi = i * 500 / fs, (i * 500 + 999) / fs
    assert sg.speed_rpm[i] == pytest.approx((p.angle(hi) - p.angle(lo)) / (hi - lo) * 30 / np.pi, rel=1e-12)
    assert set(sg.direction.tolist()) == {1, -1}


def test_whip_detection_finds_known_onset_and_offset_and_ignores_the_synchronous_line():
    """A line locked at fn1 = 28 Hz grows exponentially from 1e-6 from t = 12 s (on the way up), saturates at 1,
    and on the way down decays from t = 45 s; a strong synchronous line sweeps through the fn1 band at 1,680
    rev/min (fr = fn1) and must not count. The detected crossings of the threshold 0.01 must lie within one hop of
    the true crossing times' speeds (hop 0.25 s = 25 rev/min here)."""
    p = SpeedProfile.up_down(1200, 6000, 100)  # 48 s up, 48 s down
    fs = 500.0
    t = np.arange(int(p.duration_s * fs) + 1) / fs
    grow, decay = 3.0, 2.0  # 1/s
    env = np.minimum(1.0, 1e-6 * np.exp(grow * np.clip(t - 12.0, 0, None)))
    env = np.where(t > 60.0, env * np.exp(-decay * (t - 60.0)), env)
    x = env * np.cos(2 * np.pi * 28.0 * t) + 0.5 * np.cos(p.angle(t))
    sg = spectrogram(x, fs, p, window_s=1.0, hop_s=0.25)
    w = whip_speeds(sg, 28.0, threshold=0.01)
    t_on = 12.0 + np.log(0.01 / 1e-6) / grow
    t_off = 60.0 + np.log(1 / 0.01) / decay
    assert w.onset_rpm == pytest.approx(float(p.speed_rpm(t_on)), abs=25)
    assert w.offset_rpm == pytest.approx(float(p.speed_rpm(t_off)), abs=25)
    assert w.hysteresis_rpm == pytest.approx(w.onset_rpm - w.offset_rpm)
    # near fr = fn1 the synchronous line (0.5) is excluded from the band
    near = np.abs(sg.speed_rpm - 28.0 * 60) < 100
    assert near.any() and np.all(w.sub_amplitude[near & (sg.t_s < 12.0)] < 0.01)


def test_rig_whip_hysteresis_on_run_up_and_run_down(rig):
    """First loading condition, 3,000 -> 11,500 -> 3,000 rev/min at 400 rev/min per second (21 s each way), from
    the static equilibrium at 3,000 rev/min.

    On the way up the rotor keeps to its synchronous orbit to far above the speed where, on the way down, the whip
    stops: the whip is an attractor of its own, coexisting with the synchronous orbit over a wide speed range
    (measured: onset 11,175, offset 3,335 rev/min). It persists on the way down far below the linear threshold of
    the equilibrium (8,893 rev/min), where the equilibrium itself is stable. Bounds with margins of about 15 %
    (a rate of 400 rev/min/s still delays the onset: the paper-like 50 rev/min/s gives ~7,600 in notebook 10):
    onset above 9,000, offset below 4,000, hysteresis above 5,000 rev/min, every interval reported consistent.
    """
    th = threshold_speed(rig).speed_rpm
    r = integrate_profile(loading_condition(rig, 1), SpeedProfile.up_down(3000, 11500, 400), sample_rate_hz=1000.0)
    w = whip_speeds(r.spectrogram(window_s=1.0, hop_s=0.25), 28.6, threshold=0.01 * C)
    assert 9000 < w.onset_rpm < 11500
    assert 3000 < w.offset_rpm < 4000 < th
    assert w.hysteresis_rpm > 5000
    assert w.intervals_up[-1][0] == pytest.approx(w.onset_rpm) and w.intervals_down[0][1] == pytest.approx(w.offset_rpm)


# -------------------------------------------------------------------------------------------- contact


def test_run_up_through_the_critical_speed_stops_at_the_default_contact_limit(rig):
    # 100 times the paper's unbalance, 1,000 -> 2,500 rev/min at 500 rev/min/s: the journal reaches the default
    # limit (a 3 um film) on the way up to the first critical speed; with the wall as the only limit the same run
    # goes through, its film thinner than the limit (e/c 0.994 near 1,830 rev/min)
    p = SpeedProfile.ramp(1000.0, 2500.0, 500.0)
    heavy = rig.with_unbalance(100 * rig.unbalances[0].me, 0.0)
    run = integrate_profiles(heavy, [p], sample_rate_hz=None)[0]
    assert run.status == 1 and run.error is not None
    err = run.exception()
    assert isinstance(err, ContactError) and str(err) == run.error
    assert err.limit == CONTACT_ECCENTRICITY and err.eccentricity >= CONTACT_ECCENTRICITY and not err.newton
    assert 0 < err.time_s < p.duration_s and err.speed_rpm == pytest.approx(float(p.speed_rpm(err.time_s)), rel=1e-12)
    assert 1000.0 < err.speed_rpm < 1800.0 and err.node == 5
    assert err.film_m == pytest.approx((1 - err.eccentricity) * C, rel=1e-12)
    for part in (f"at {err.speed_rpm:.6g} rev/min", f"t = {err.time_s:.6g} s", f"{err.film_m * 1e6:.3g} um",
                 f"e/c = {err.eccentricity:.6g}", "bearing at node 5"):
        assert part in run.error
    # the samples up to the contact are kept (every step recorded: the last one is the step before it)
    assert run.t[-1] < err.time_s and np.all(np.isfinite(run.q))
    with pytest.raises(ContactError):
        integrate_profile(heavy, p, sample_rate_hz=None)
    loose = integrate_profiles(heavy, [p], sample_rate_hz=None, contact_eccentricity=1.0)[0]
    assert loose.error is None
    assert CONTACT_ECCENTRICITY < np.hypot(loose.q[:, 0], loose.q[:, 1]).max() / C < 1


def test_run_up_newton_failure_next_to_the_wall_is_contact(rig):
    # 250 times the paper's unbalance, wall as the only limit: Newton's iteration fails at e/c 0.996 near
    # 1,750 rev/min; reported as contact (it used to be a DivergenceError), against the default limit it passed
    p = SpeedProfile.ramp(1000.0, 2500.0, 500.0)
    heavy = rig.with_unbalance(250 * rig.unbalances[0].me, 0.0)
    run = integrate_profiles(heavy, [p], sample_rate_hz=None, contact_eccentricity=1.0)[0]
    err = run.exception()
    assert isinstance(err, ContactError) and not isinstance(err, DivergenceError) and run.status == 1
    assert err.newton and err.limit == _wall_limit(1.0) and CONTACT_ECCENTRICITY <= err.eccentricity < 1
    assert "Newton iteration" in run.error and "more steps" not in run.error
