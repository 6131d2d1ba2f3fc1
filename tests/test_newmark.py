"""The Newmark integrator against results that do not come from it.

* linear rotor: the steady unbalance response equals the frequency-domain solution;
* undamped, gyroscopic, free: the trapezoidal rule conserves the energy exactly (a defining property);
* step halving: second order for gamma = 0 (the paper's), first order for gamma > 0;
* nonlinear rig: the journal trajectory equals scipy's DOP853 on the same equations;
* failures: contact and divergence stop a run with the speed, the time and the value; the default contact limit
  (a film of 1 % of c) stops the runs issue #13 found running on at a 0.9 um film, and a Newton failure next to
  the wall is contact, not divergence.
"""

from __future__ import annotations

import numpy as np
import pytest

import rotorlib as rl
from rotorlib.errors import ContactError, DivergenceError, InputError
from rotorlib.filmstep import _contact_flag
from rotorlib.filmstep import wall_limit as _wall_limit
from rotorlib.newmark import (
    CONTACT_ECCENTRICITY,
    STATUS_CONTACT,
    STATUS_NEWTON,
    STATUS_NONFINITE,
    STATUS_OK,
    BatchResult,
    NewmarkScheme,
    integrate,
    integrate_batch,
)
from rotorlib.reference import integrate_ivp

C = 0.3e-3  # rig clearance (m)



def _harmonic(q: np.ndarray, steps_per_rev: int) -> np.ndarray:
    """Complex amplitude Q with q = Re(Q e^{i tau}) over whole revolutions (exact for a sampled 1x sinusoid)."""
    tau = 2 * np.pi * np.arange(q.shape[0]) / steps_per_rev
    return 2 * np.mean(q * np.exp(-1j * tau)[:, None], axis=0)


@pytest.mark.parametrize("speed", [1000.0, 2500.0, 4000.0, 6350.0, 9000.0])
def test_linear_unbalance_response_matches_frequency_domain(rig, speed):
    # journal as its spring, no gravity: the steady state is the 1x solution of
    # (K - W^2 M + i W (C + W J)) Q = W^2 (Fc - i Fs). The transient (mode 1, zeta = 0.02) decays as
    # exp(-zeta w t); 60 / (zeta f1) s ... we discard 1,000 revolutions, which leaves < 1e-8 of it at 1,000 rev/min.
    m = rl.build_model(rig.replace(gravity=0.0), "lmm", "spring")
    dofs = ("x3", "y3", "x4", "y4", "x5", "y5")
    res = integrate_batch(m, np.array([speed]), revolutions=4, steps_per_rev=128, discard=1000, dofs=dofs)
    W = speed * np.pi / 30
    Fc, Fs = m.unbalance_force()
    Q = np.linalg.solve(m.K - W**2 * m.M + 1j * W * (m.C + W * m.J), W**2 * (Fc - 1j * Fs))
    exact = Q[[m.dof(d) for d in dofs]]
    got = _harmonic(res.q[0], 128)
    # 0.5 % (issue #3): the trapezoidal rule's frequency error is (w h)^2 / 12 = 2e-4 at 128 steps per revolution;
    # near a resonance it is amplified by about 1 / (2 zeta). These speeds keep clear of the first critical
    # (1,724 rev/min, zeta = 0.02), where 128 steps give 0.82 % and 256 steps 0.20 % (notebook 01 shows both).
    assert np.max(np.abs(got / exact - 1)) < 5e-3


def test_undamped_gyroscopic_energy_is_conserved(rig):
    # M' u'' + Omega G' u' + K u = 0 with G' skew: the average-acceleration rule is the Cayley transform of the
    # first-order system and keeps 1/2 (u'.M'u' + u.K u) to round-off. 1e-10 relative over 10^4 steps.
    rotor = rig.replace(gravity=0.0, damping=None, unbalances=())
    m = rl.build_model(rotor, "lmm", "spring")
    m.C[:] = 0.0  # the bearing dampers too
    speed = 5000.0
    rng = np.random.default_rng(1)
    q0 = np.zeros((1, 2, m.n_dof))
    q0[0, 0] = rng.normal(size=m.n_dof) * 1e-6
    q0[0, 1] = rng.normal(size=m.n_dof) * 1e-4
    labels = [f"{p}{n}" for n in range(1, 6) for p in ("x", "thy")] + [f"{p}{n}" for n in range(1, 6)
                                                                       for p in ("y", "thx")]
    res = integrate_batch(m, np.array([speed]), revolutions=10_000 / 100, steps_per_rev=100, dofs=tuple(labels),
                          initial=q0)
    order = [m.dof(d) for d in labels]
    q = np.zeros((res.q.shape[1], m.n_dof))
    v = np.zeros_like(q)
    q[:, order] = res.q[0]
    v[:, order] = res.qdot[0]
    energy = 0.5 * np.einsum("ti,ij,tj->t", v, m.M, v) + 0.5 * np.einsum("ti,ij,tj->t", q, m.K, q)
    assert res.q.shape[1] == 10_000
    assert np.max(np.abs(energy / energy[0] - 1)) < 1e-10


def _order(rotor, speed, gamma):
    ref = integrate(rotor, speed, revolutions=2, steps_per_rev=2048, scheme=NewmarkScheme(gamma)).q
    errs = []
    for n in (128, 256, 512):
        q = integrate(rotor, speed, revolutions=2, steps_per_rev=n, scheme=NewmarkScheme(gamma)).q
        errs.append(np.max(np.abs(q - ref[:: 2048 // n])))
    return np.log2(np.array(errs[:-1]) / np.array(errs[1:]))


def test_step_halving_gives_second_order(rig):
    # nonlinear rig, first loading condition, first two revolutions: order 2 +- 0.1 (issue #3)
    p = _order(rig, 4000.0, 0.0)
    assert np.all(np.abs(p - 2) < 0.1), p


def test_numerical_damping_lowers_the_order(rig):
    # gamma > 0 trades accuracy for high-frequency damping: the scheme is first order. At these steps the
    # h^2 term still competes with the gamma h term (measured orders 1.1-1.2 for gamma = 0.3), so the test asks for
    # "clearly not second order": between 0.8 and 1.5.
    p = _order(rig, 4000.0, 0.3)
    assert np.all((0.8 < p) & (p < 1.5)), p


@pytest.mark.parametrize("speed,tol", [(3000.0, 4e-3), (6000.0, 1e-3)])
def test_nonlinear_rig_matches_dop853(rig, speed, tol):
    # Same equations, same start (static equilibrium), 20 revolutions at 256 steps per revolution against DOP853
    # at rtol 1e-11. At 6,000 rev/min the difference stays below the issue's 1e-3 c (measured 4.3e-4 c). At
    # 3,000 rev/min it reaches 3.2e-3 c: the equilibrium is linearly stable there (notebook 01), but the unbalance
    # throws the journal into a large half-speed (period-2) motion that is still building up over the 20
    # revolutions compared, and its phase error grows with it. The tolerance there is that measurement plus 25 %;
    # the test below shows the difference is truncation error (order 2) and that 512 steps meet 1e-3 c.
    a = integrate(rig, speed, revolutions=20, steps_per_rev=256)
    b = integrate_ivp(rig, speed, revolutions=20, samples_per_rev=256, rtol=1e-11, atol=1e-13)
    assert np.max(np.abs(a.q - b.q)) / C < tol
    assert a.newton_mean <= 4  # issue #3 target


def test_difference_to_dop853_is_second_order(rig):
    b = integrate_ivp(rig, 3000.0, revolutions=20, samples_per_rev=128, rtol=1e-11, atol=1e-13).q
    e = [np.max(np.abs(integrate(rig, 3000.0, revolutions=20, steps_per_rev=n).q[:: n // 128] - b))
         for n in (256, 512)]
    assert abs(np.log2(e[0] / e[1]) - 2) < 0.1
    assert e[1] / C < 1e-3


def test_contact_stops_the_run_with_speed_time_and_value(rig):
    # ten times the paper's unbalance near the first critical speed drives the journal to 98 % of the clearance;
    # with contact counted from a minimum film of 5 % of c the run stops there and says where and when
    heavy = rig.with_unbalance(1.2e-3, 0.0)
    with pytest.raises(ContactError) as info:
        integrate(heavy, 1750.0, revolutions=50, steps_per_rev=128, contact_eccentricity=0.95)
    err = info.value
    assert err.speed_rpm == 1750.0 and 0 < err.time_s < 50 * 60 / 1750 and err.eccentricity >= 0.95
    assert err.limit == 0.95 and not err.newton
    text = str(err)
    assert "1750 rev/min" in text and "t = " in text and "e/c = " in text and "contact limit 15 um (e/c = 0.95)" in text


def _assert_contact_reported(err: ContactError, speed: float) -> None:
    """Every field of a contact from a time integration of the rig, and all of them in the one-line message."""
    assert err.speed_rpm == speed and err.time_s > 0 and err.node == 5
    # the film is (1 - e/c) c, to round-off; it is at or below the default's 1 % of c (3 um)
    assert err.film_m == pytest.approx((1 - err.eccentricity) * C, rel=1e-12)
    assert err.film_m <= (1 - CONTACT_ECCENTRICITY) * C * (1 + 1e-12)
    text = str(err)
    assert "\n" not in text
    for part in (f"at {speed:g} rev/min", f"t = {err.time_s:.6g} s", f"{err.film_m * 1e6:.3g} um",
                 f"e/c = {err.eccentricity:.6g}", "bearing at node 5", f"{(1 - err.limit) * C * 1e6:.3g} um"):
        assert part in text


def test_default_limit_reports_the_contact_of_issue_13(rig):
    # issue #13, finding 4: 0.1 kg m at 6,000 rev/min ran on with the wall as the only limit (e/c 0.997, a 0.9 um
    # film). With the default limit it stops in the first revolution as contact
    heavy = rig.with_unbalance(0.1, 0.0)
    with pytest.raises(ContactError) as info:
        integrate(heavy, 6000.0, revolutions=2)
    err = info.value
    _assert_contact_reported(err, 6000.0)
    assert err.limit == CONTACT_ECCENTRICITY and err.eccentricity >= CONTACT_ECCENTRICITY and not err.newton
    assert err.time_s < 2 * 60 / 6000
    # the finding as reported: with the wall as the only limit the same run goes on below the default film
    loose = integrate(heavy, 6000.0, revolutions=2, contact_eccentricity=1.0)
    e = np.hypot(loose.q[:, 0], loose.q[:, 1]) / C
    assert CONTACT_ECCENTRICITY < e.max() < 1


def test_newton_failure_next_to_the_wall_is_contact_not_divergence(rig):
    # issue #13: a larger unbalance (1 kg m) fails in Newton's iteration at e/c 0.998 within the first
    # revolution; that used to be a DivergenceError saying more steps may help. With the default limit a converged
    # step reaches the limit first; with the wall as the only limit the Newton failure itself is reported as contact
    heavier = rig.with_unbalance(1.0, 0.0)
    with pytest.raises(ContactError) as info:
        integrate(heavier, 6000.0, revolutions=2)
    _assert_contact_reported(info.value, 6000.0)
    with pytest.raises(ContactError) as info:
        integrate(heavier, 6000.0, revolutions=2, contact_eccentricity=1.0)
    err = info.value
    assert not isinstance(err, DivergenceError)
    assert err.newton and err.limit == _wall_limit(1.0) and err.eccentricity >= CONTACT_ECCENTRICITY
    _assert_contact_reported(err, 6000.0)
    assert "Newton iteration" in str(err) and "more steps" not in str(err)
    # four times shorter steps converge, and what they resolve is the journal at e/c 0.9986 (a 0.4 um film): contact
    # either way, which is why the failure is reported as contact rather than as a step too long
    fine = integrate(heavier, 6000.0, revolutions=2, steps_per_rev=512, contact_eccentricity=1.0)
    assert np.hypot(fine.q[:, 0], fine.q[:, 1]).max() / C > 0.998


@pytest.mark.parametrize(
    "flag, e, e_contact, e_wall, expected",
    [
        (STATUS_OK, 0.95, 0.99, 0.99, STATUS_OK),
        (STATUS_OK, 0.99, 0.99, 0.99, STATUS_CONTACT),  # at the limit is contact
        (STATUS_OK, 0.995, 1.0, 0.99, STATUS_OK),  # a converged step obeys the user's limit alone
        (STATUS_NEWTON, 0.995, 1.0, 0.99, STATUS_CONTACT),  # a Newton failure next to the wall: contact
        (STATUS_NEWTON, 0.975, 1.0, 0.98, STATUS_NEWTON),  # away from it: divergence, as before
        (STATUS_NEWTON, 0.985, 1.0, 0.98, STATUS_CONTACT),  # within twice the contact film: contact
        (STATUS_NEWTON, 0.5, 0.99, 0.99, STATUS_NEWTON),
        (STATUS_NONFINITE, 0.995, 0.99, 0.99, STATUS_NONFINITE),
    ],
)
def test_contact_rule_of_the_kernels(flag, e, e_contact, e_wall, expected):
    assert _contact_flag(flag, e * e, e_contact, e_wall) == expected


def test_default_contact_limit_is_one_percent_of_the_clearance():
    # 0.99: a 3 um film on the rig (c = 300 um); a film of about 1 um (e/c 0.9967) is contact
    assert CONTACT_ECCENTRICITY == 0.99
    assert (1 - CONTACT_ECCENTRICITY) * C == pytest.approx(3e-6, rel=1e-9)
    assert 1 - 1e-6 / C > CONTACT_ECCENTRICITY
    # a Newton failure counts as contact under twice that film: 0.98, whatever a higher user limit (1 = the wall)
    assert _wall_limit(CONTACT_ECCENTRICITY) == pytest.approx(0.98, abs=1e-12)
    assert _wall_limit(1.0) == pytest.approx(0.98, abs=1e-12)
    assert _wall_limit(0.9) == pytest.approx(0.8, abs=1e-12)


def test_batch_reports_failure_per_speed(rig):
    heavy = rig.with_unbalance(1.2e-3, 0.0)
    m = rl.build_model(heavy, "lmm", "oil")
    from rotorlib.newmark import _initial_states

    speeds = np.array([1750.0, 9000.0])
    res = integrate_batch(m, speeds, 50, 128, 0, initial=_initial_states(m, speeds, "static", (0, 0)),
                          contact_eccentricity=0.97)
    assert res.status.tolist()[0] == 1 and isinstance(res.error(0), ContactError)
    assert res.status[1] == 0 and np.all(np.isfinite(res.q[1]))


def test_divergence_error_names_speed_and_time():
    res = BatchResult(np.array([3000.0]), ("x5",), np.zeros(1), np.zeros((1, 1, 1)), np.zeros((1, 1, 1)),
                      np.array([2]), np.array([0.125]), np.array([0.5]), np.zeros(1))
    err = res.error(0)
    assert isinstance(err, DivergenceError)
    assert "3000 rev/min" in str(err) and "t = 0.125 s" in str(err) and "did not converge" in str(err)
    # away from the wall (e/c 0.5 here) the hint about the step stays: there it is the remedy
    assert "more steps per revolution may help" in str(err)


def test_batch_equals_single_speed_runs(rig):
    # speeds integrated together do not interact: equal to one-at-a-time runs (1e-9 c, issue #4)
    speeds = [2000.0, 4700.0, 9000.0]
    m = rl.build_model(rig, "lmm", "oil")
    from rotorlib.newmark import _initial_states

    init = _initial_states(m, np.array(speeds), "static", (0, 0))
    batch = integrate_batch(m, np.array(speeds), 10, 128, 5, initial=init)
    for i, s in enumerate(speeds):
        single = integrate(rig, s, revolutions=10, steps_per_rev=128, discard=5)
        assert np.max(np.abs(batch.q[i] - single.q)) / C < 1e-9


@pytest.mark.parametrize(
    "kwargs, text",
    [
        ({"speed_rpm": -100.0}, "allowed: speeds > 0"),
        ({"speed_rpm": float("nan")}, "allowed: speeds > 0"),
        ({"steps_per_rev": 4}, "steps_per_rev"),
        ({"revolutions": 0}, "revolutions"),
        ({"discard": 1.5}, "whole number"),
        ({"dofs": ("x9",)}, "node 9 does not exist"),
    ],
)
def test_bad_inputs_get_clear_errors(rig, kwargs, text):
    args = {"speed_rpm": 3000.0, "revolutions": 1, "steps_per_rev": 64} | kwargs
    with pytest.raises(InputError, match=text):
        integrate(rig, **args)


def test_gamma_must_be_non_negative():
    with pytest.raises(InputError, match="gamma >= 0"):
        NewmarkScheme(-0.1)
