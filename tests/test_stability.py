"""Linearised stability (rotorlib.stability) against results that do not come from it.

* bearing coefficients at the rig's static equilibria: the closed-form short-bearing (Ocvirk) coefficients;
* the rig's eigenvalues: growth and decay rates of the nonlinear Newmark integration without unbalance;
* the rigid-rotor threshold: Lund's closed form with the closed-form coefficients, its limit eccentricity, the same
  threshold found on a rotor model by the general machinery, and time integrations just below and above it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import rotorlib as rl
from rotorlib.errors import InputError
from rotorlib.film_coefficients import bearing_coefficients, short_bearing_coefficients
from rotorlib.newmark import integrate
from rotorlib.stability import (
    eigenvalues,
    linear_stability,
    lund_threshold,
    rigid_rotor_chart,
    rigid_rotor_limit_eccentricity,
    rigid_rotor_model,
    rigid_rotor_threshold,
    rigid_speed_bar,
    stability_map,
    threshold_speed,
)
from rotorlib.statics import static_equilibrium

# ------------------------------------------------------------------------------------------ 1. coefficients


@pytest.mark.parametrize("model", ["lmm", "fem"])
def test_coefficients_equal_closed_form_short_bearing(rig, model):
    """Acceptance: the eight coefficients equal the closed-form short-bearing values within 1e-6 relative.

    Relative to the largest entry of each matrix (a_uv changes sign near e = 0.66, so entry-wise ratios are not
    used), over the rig's equilibria from 300 to 16,000 rev/min (e = 0.93 .. 0.49 for the LMM, .. 0.54 for the
    FEM). Both sides are closed forms of the same linearisation evaluated at the same Newton-converged eccentricity,
    so the measured error is rounding (~1e-14). Checked in the classic units (over the load) and in N/m, N s/m,
    where ``K = (W / c) a`` and ``C = (W / (c omega)) b`` with the load W from the shaft's statics.
    """
    speeds = np.geomspace(300, 16000, 12)
    bc = bearing_coefficients(rig, speeds, model=model)
    k_cf, c_cf = bc.closed_form()
    W = np.hypot(*bc.load_n.T)
    cl = rig.journal.clearance
    omega = speeds * np.pi / 30
    worst = 0.0
    for i in range(speeds.size):
        for got, ref in ((bc.k_load[i], k_cf[i]), (bc.c_load[i], c_cf[i]), (bc.K[i], W[i] / cl * k_cf[i]),
                         (bc.C[i], W[i] / (cl * omega[i]) * c_cf[i])):
            worst = max(worst, np.abs(got - ref).max() / np.abs(ref).max())
    assert worst < 1e-6, worst
    assert np.all(np.diff(bc.eccentricity) < 0) and bc.eccentricity[0] > 0.9 > 0.6 > bc.eccentricity[-1]


def test_coefficient_check_can_fail(rig):
    # the comparison above is sensitive: the closed form one hundredth off in eccentricity misses by far more
    # than its tolerance (> 1e-3), and so does the frame with u and v swapped
    bc = bearing_coefficients(rig, [4000.0])
    a, _ = short_bearing_coefficients(bc.eccentricity + 0.01)
    assert np.abs(bc.k_load[0] - a[0]).max() / np.abs(a[0]).max() > 1e-3
    k_cf, _ = bc.closed_form()
    assert np.abs(bc.k_load[0] - k_cf[0].T).max() / np.abs(k_cf[0]).max() > 1e-3


def test_dimensional_coefficients_scale_with_speed_and_clearance(rig):
    # K = (sigma / c) k and sigma ~ omega: at one eccentricity (the same load number sigma / W) K is fixed by W / c;
    # the damping C = (sigma / (c omega)) c~ does not depend on omega at all for fixed k, c~. 1e-12 relative.
    bc = bearing_coefficients(rig, [2000.0, 8000.0])
    sig = bc.sommerfeld * np.hypot(*bc.load_n.T)
    cl = rig.journal.clearance
    np.testing.assert_allclose(bc.K, (sig / cl)[:, None, None] * bc.k, rtol=1e-12)
    np.testing.assert_allclose(bc.C, (sig / (cl * np.array([2000.0, 8000.0]) * np.pi / 30))[:, None, None] * bc.c,
                               rtol=1e-12)


# ---------------------------------------------------------------------------------------- 2. rig stability


def test_least_stable_eigenvalue_is_first_and_in_the_mode_list(rig):
    # eigenvalues() keeps every root; linear_stability()'s least stable one is its first and is one of modal()'s
    # underdamped modes with the film coefficients in (1e-9 relative: the same eigen-decomposition)
    for s in (3000.0, 12000.0):
        lam = eigenvalues(rig, s)
        ls = linear_stability(rig, s)
        assert lam[0].real == pytest.approx(ls.growth_rate, rel=1e-9)
        assert np.min(np.abs(ls.modes.eigenvalues - ls.least_stable)) < 1e-9 * abs(ls.least_stable)
        assert np.all(lam.real[1:] <= lam.real[0])


@pytest.mark.parametrize("speed", [7000.0, 11000.0])
def test_growth_rate_equals_the_nonlinear_integration(rig, speed):
    """The linearised growth rate against the Newmark integration of the full nonlinear rig without unbalance.

    Started 1e-3 c off the static equilibrium, the journal's deviation decays (7,000 rev/min) or grows
    (11,000 rev/min) as exp(growth_rate t) once the other modes have died out: the rate fitted to the per-whirl-
    period maxima over the last two thirds of 3 s agrees within 3 % (measured 0.2 % and 0.6 %; the residue is the
    envelope's ripple from the next mode and the film's nonlinearity at up to 1.5e-2 c).
    """
    bare = rig.with_unbalance(0.0, 0.0)
    ls = linear_stability(bare, speed)
    eq = ls.equilibrium
    c = rig.journal.clearance
    r = integrate(bare, speed, revolutions=int(speed / 60 * 3), steps_per_rev=64, initial_offset=(1e-3, 0.0))
    dev = np.hypot(r.q[:, 0] - eq.x, r.q[:, 1] - eq.y) / c
    nwin = int(64 * speed / 60 / 27.0) + 1  # samples per whirl period (27 Hz)
    k = len(dev) // nwin
    env = dev[: k * nwin].reshape(k, nwin).max(axis=1)
    tt = r.t[: k * nwin].reshape(k, nwin).mean(axis=1)
    rate = np.polyfit(tt[k // 3 :], np.log(env[k // 3 :]), 1)[0]
    assert rate == pytest.approx(ls.growth_rate, rel=0.03)
    assert (rate > 0) == (speed > 9000)


def test_threshold_is_where_the_growth_rate_changes_sign(rig):
    th = threshold_speed(rig)
    # the root is refined to 1e-3 rev/min; the growth rate's slope is ~1e-3 (1/s) per rev/min
    assert abs(linear_stability(rig, th.speed_rpm).growth_rate) < 1e-5
    below, above = (linear_stability(rig, th.speed_rpm + d).growth_rate for d in (-50.0, 50.0))
    assert below < 0 < above
    assert th.whirl == "FW" and th.whirl_ratio == pytest.approx(th.whirl_hz * 60 / th.speed_rpm, rel=1e-12)
    # a flexible rotor whips near its first natural frequency, far below half speed at the threshold
    assert 0.1 < th.whirl_ratio < 0.3 and abs(th.whirl_hz - 28.6) < 3
    # the second forward mode (near fn2 = 105 Hz) has its own, higher threshold
    th2 = threshold_speed(rig, band_hz=(60.0, 150.0))
    assert th2.speed_rpm > th.speed_rpm and 60 < th2.whirl_hz < 150


@pytest.mark.parametrize("band", [None, (60.0, 150.0)])
def test_threshold_whirl_is_the_eigenvalue_crossing_zero(rig, band):
    """The reported whirl frequency is that of the eigenvalue whose real part crosses zero at the threshold.

    2 rev/min on either side of the root, the eigenvalue nearest to i 2 pi whirl_hz has a real part of the sign
    the crossing says, and its frequency is whirl_hz within 1e-3 (an eigenvalue moves ~1e-4 Hz per rev/min here).
    With a band, the crossing mode lies in it. A mode of another frequency would fail: the next forward mode of the
    rig is 40 % away at the first threshold.
    """
    th = threshold_speed(rig, band_hz=band)
    target = 2j * np.pi * th.whirl_hz
    for ds, sign in ((-2.0, -1), (2.0, 1)):
        lam = eigenvalues(rig, th.speed_rpm + ds)
        i = int(np.argmin(np.abs(lam - target)))
        assert np.sign(lam[i].real) == sign
        assert lam[i].imag / (2 * np.pi) == pytest.approx(th.whirl_hz, rel=1e-3)
    if band is not None:
        assert band[0] < th.whirl_hz < band[1]


def test_threshold_none_when_stable_and_refused_when_unstable(rig):
    assert threshold_speed(rig, (300.0, 5000.0), n_grid=8) is None
    with pytest.raises(InputError, match="already unstable"):
        threshold_speed(rig, (12000.0, 16000.0), n_grid=4)


def test_undamped_rotor_has_no_threshold_to_find():
    """Case 1 has no damping: its real parts are round-off (~1e-12 1/s against eigenvalues of ~1e4 1/s) of either
    sign, so threshold_speed refuses it with a line that says so rather than calling it "already unstable"; its
    eigenvalues are still given (a rotor on linear bearings only)."""
    case1 = rl.load_rotor("data/case1_friswell.toml")
    with pytest.raises(InputError, match=r"neutrally stable.*undamped") as e:
        threshold_speed(case1, cache=False)
    assert "\n" not in str(e.value)
    lam = eigenvalues(case1, 3000.0)
    assert np.abs(lam.real).max() < 1e-12 * np.abs(lam).max()


def test_stability_map_agrees_with_single_speeds(rig):
    sm = stability_map(rig, [3000.0, 12000.0], n_modes=4)
    for i, s in enumerate((3000.0, 12000.0)):
        ls = linear_stability(rig, s)
        np.testing.assert_allclose(sm.eigenvalues[i], ls.modes.eigenvalues[:4], rtol=1e-12)
        assert sm.growth_rate[i] == ls.growth_rate
    assert np.all(np.isfinite(sm.log_decrements))


# ------------------------------------------------------------------------------------------ 3. rigid rotor


@pytest.mark.parametrize("e", [0.05, 0.2, 0.4, 0.6, 0.7, 0.75])
def test_rigid_threshold_equals_lund_closed_form(e):
    """Root finding on the eigenvalues with capone's coefficients against Lund's closed form with the closed-form
    short-bearing coefficients: 1e-9 relative (root found to 1e-13; coefficients agree to ~1e-14)."""
    a, b = short_bearing_coefficients(e)
    keq, nu2 = lund_threshold(a, b)
    speed, ratio = rigid_rotor_threshold(e)
    assert speed == pytest.approx(math.sqrt(keq / nu2), rel=1e-9)
    assert ratio == pytest.approx(math.sqrt(nu2), rel=1e-9)


def test_rigid_chart_rises_without_bound_at_the_limit_eccentricity():
    """Acceptance: the limit lies between 0.74 and 0.77 (the classic short-bearing value is 0.756); the threshold
    rises without bound as e approaches it, as 1 / sqrt(e_lim - e) (nu^2 has a simple root there), and is
    infinite above."""
    lim = rigid_rotor_limit_eccentricity()
    assert 0.74 < lim < 0.77
    d = np.array([1e-2, 1e-3, 1e-4, 1e-5])
    ch = rigid_rotor_chart(lim - d)
    assert np.all(np.diff(ch.speed_bar) > 0) and ch.speed_bar[-1] > 200
    scaled = ch.speed_bar * np.sqrt(d)  # tends to a constant; within 10 % over the last three decades
    assert np.ptp(scaled[1:]) / scaled[-1] < 0.1
    assert np.all(np.diff(ch.whirl_ratio) < 0) and ch.whirl_ratio[-1] < 0.01
    above = rigid_rotor_chart([lim + 1e-4, 0.8, 0.9])
    assert np.all(np.isinf(above.speed_bar)) and np.all(np.isnan(above.whirl_ratio))


def test_rigid_rotor_model_threshold_is_the_chart(rig):
    """The general machinery (static equilibrium, eigenvalues of the assembled model, threshold search) on the
    one-node rigid-rotor model lands on the chart: omega_th sqrt(c/g) equals the chart's threshold at the
    eccentricity found there (1e-6: the speed root is refined to 1e-3 rev/min of ~5,600)."""
    for mass in (0.2, 0.68):
        rr = rigid_rotor_model(rig.journal, mass)
        th = threshold_speed(rr, (100.0, 50000.0))
        speed_bar, ratio = rigid_rotor_threshold(th.eccentricity)
        assert float(rigid_speed_bar(rig.journal, th.speed_rpm)) == pytest.approx(speed_bar, rel=1e-6)
        assert th.whirl_ratio == pytest.approx(ratio, rel=1e-5)


def _deviation_envelope(rr, speed, revolutions, per=1):
    """Largest deviation of the journal from its equilibrium (units of c) over each ``per`` revolutions."""
    eq = static_equilibrium(rr, speed)
    r = integrate(rr, speed, revolutions=revolutions, steps_per_rev=128, initial_offset=(0.02, 0.0))
    c = rr.rotor.journal.clearance
    dev = np.hypot(r.q[:, 0] - eq.x, r.q[:, 1] - eq.y) / c
    return r.t.reshape(-1, 128 * per).mean(axis=1), dev.reshape(-1, 128 * per).max(axis=1)


def test_rigid_rotor_decays_below_and_grows_to_a_limit_cycle_above(rig):
    """Acceptance: time integrations 5 % below and above the predicted threshold (rigid rotor carrying the rig's
    journal load on the rig's journal, threshold 5,579 rev/min at e = 0.68), started 0.02 c off the equilibrium.

    Below, the deviation decays at the linear rate (fitted over revolutions 20-200, within 5 %: the other,
    faster-decaying eigenvalue pair has gone by revolution 20). Above, it first grows at the linear rate (fitted
    over revolutions 20-60 while it is below 0.05 c, within 15 %: by then the film's nonlinearity already bends it)
    and then settles on a limit cycle: over the last 100 of 600 revolutions the maximum of each 10 revolutions
    (about four whirl periods, whirl ratio 0.39) stays within 1 % of its mean, at 0.05-0.5 c (a small cycle: the
    Hopf bifurcation is supercritical here).
    """
    rr = rigid_rotor_model(rig.journal, 0.6825)
    th = threshold_speed(rr, (100.0, 50000.0))
    below, above = 0.95 * th.speed_rpm, 1.05 * th.speed_rpm
    t, env = _deviation_envelope(rr, below, 300)
    rate = np.polyfit(t[20:200], np.log(env[20:200]), 1)[0]
    assert rate < 0 and rate == pytest.approx(linear_stability(rr, below).growth_rate, rel=0.05)
    assert env[-1] < 0.01 * env[0]
    t, env = _deviation_envelope(rr, above, 600)
    rate = np.polyfit(t[20:60], np.log(env[20:60]), 1)[0]
    assert rate > 0 and rate == pytest.approx(linear_stability(rr, above).growth_rate, rel=0.15)
    assert env[-1] > 3 * env[0]
    _, env10 = _deviation_envelope(rr, above, 600, per=10)
    last = env10[-10:]
    assert np.ptp(last) < 0.01 * last.mean() and 0.05 < last.mean() < 0.5


def test_rigid_inputs_are_checked(rig):
    with pytest.raises(InputError, match="eccentricity"):
        rigid_rotor_threshold(1.0)
    with pytest.raises(InputError, match="mass"):
        rigid_rotor_model(rig.journal, -1.0)
    with pytest.raises(InputError, match="no oil film"):
        bearing_coefficients(rl.load_rotor("data/case1_friswell.toml"), [3000.0])
    with pytest.raises(InputError, match="journal='spring'"):
        linear_stability(rl.build_model(rig, "lmm", "spring"), 3000.0)
