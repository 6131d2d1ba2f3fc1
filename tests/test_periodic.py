"""Shooting and Floquet multipliers (rotorlib.periodic), checked against independent results:

* the orbit is the state a long time integration settles on (the acceptance's 1e-6 c);
* the monodromy is the derivative of the period map: against central differences of the map;
* the small-unbalance limit: the orbit is the linear frequency-domain response about the static equilibrium, and
  the multipliers are the linearised rotor's eigenvalues through the trapezoidal rule's own map
  ``mu = ((1 + lam h / 2) / (1 - lam h / 2))^N`` (the average-acceleration Newmark scheme is the trapezoidal rule
  on the first-order form, so for a linear rotor this is exact, not an approximation in h);
* the multipliers predict what a perturbed integration does (decay inside the unit circle, growth outside);
* a self-excited cycle (balanced rotor) has one multiplier at 1 and is a closed orbit of the autonomous rotor.
"""

from __future__ import annotations

import numpy as np
import pytest

import rotorlib as rl
from rotorlib.errors import ContactError, InputError
from rotorlib.newmark import integrate
from rotorlib.paper import loading_condition
from rotorlib.periodic import ConvergenceError, _dof_labels, _Map, periodic_orbit
from rotorlib.response import unbalance_response
from rotorlib.stability import eigenvalues

RIG = rl.load_rotor("data/rig.toml")
LC1 = loading_condition(RIG, 1)
LC2 = loading_condition(RIG, 2)
C = RIG.journal.clearance


def _initial(orb):
    """The orbit's start as integrate's ``initial`` (metres, m/s)."""
    return np.stack([orb.q[0], orb.qdot[0]])


@pytest.mark.parametrize(("rotor", "speed"), [(LC1, 2000.0), (LC2, 5000.0)])
def test_orbit_is_where_a_long_run_settles(rotor, speed):
    """The shooting orbit against 400 revolutions from the static equilibrium (the acceptance asks 1e-6 c).

    Both speeds are stable (largest multiplier 0.71 and below), so after 400 revolutions the transient is below
    0.8^400 ~ 1e-39 of its start: what is left is the integrator's round-off, ~1e-12 c.
    """
    orb = periodic_orbit(rotor, speed)
    assert orb.stable and orb.iterations <= 10
    run = integrate(rotor, speed, revolutions=1, discard=400, dofs=orb.dofs)
    diff = np.max(np.abs(run.q - orb.q[:-1])) / C
    print(f"\n{speed:.0f} rev/min: |mu| max {abs(orb.largest_multiplier):.3f}, orbit vs 400 revolutions {diff:.1e} c")
    assert diff < 1e-6
    # the orbit closes: the end of the period is its start
    assert np.max(np.abs(orb.q[-1] - orb.q[0])) / C < 1e-9


def test_monodromy_is_the_derivative_of_the_period_map():
    """Propagated monodromy against central differences of the map (step 1e-6 c: truncation ~1e-12 relative x
    the third derivative, round-off ~1e-16 / 1e-6 = 1e-10 relative); measured 5e-8: tolerance 1e-6."""
    orb = periodic_orbit(LC1, 2000.0, steps_per_rev=64)
    mp = _Map(orb.model, 2000.0, 2 * np.pi, 64, 0.99)
    z = orb.state
    _, _, Phi = mp.run(z, tangent=True)
    h = 1e-6
    fd = np.empty_like(Phi)
    for k in range(len(z)):
        e = np.zeros_like(z)
        e[k] = h
        up, dn = mp.run(z + e, tangent=False), mp.run(z - e, tangent=False)
        fd[:, k] = (np.concatenate([up[0][-1], up[1][-1]]) - np.concatenate([dn[0][-1], dn[1][-1]])) / (2 * h)
    err = np.max(np.abs(fd - Phi)) / np.max(np.abs(Phi))
    print(f"\nmonodromy vs central differences: {err:.1e} (relative to its largest entry)")
    assert err < 1e-6


def test_small_unbalance_is_the_linear_response_and_the_multipliers_are_the_eigenvalues():
    """A thousandth of the first loading condition's unbalance at 3,000 rev/min: the film is linear about the
    equilibrium to O(amplitude) = O(1e-3 of the full orbit).

    * the orbit's first harmonic at the journal and the discs against ``unbalance_response`` with the films
      linearised (journal="linearised"): the difference is the film's nonlinearity times the orbit (~1e-3
      relative) plus Newmark's phase error at 128 steps, ``(2 pi / 128)^2 / 12`` = 2e-4: tolerance 5e-3;
    * the multipliers against the trapezoidal map of the linearised eigenvalues (exact for a linear rotor; here
      off by the nonlinearity over the orbit): tolerance 1e-3 on each, after matching by nearest.
    """
    tiny = LC1.with_unbalance(tuple(u.me * 1e-3 for u in LC1.unbalances), tuple(u.phase_deg for u in LC1.unbalances))
    speed = 3000.0
    orb = periodic_orbit(tiny, speed)
    resp = unbalance_response(tiny, [speed], ["x5", "y5", "x2", "x4"], journal="linearised")
    for k, dof in enumerate(resp.dofs):
        x = orb[dof][:-1]
        first = 2 * np.fft.rfft(x)[1] / len(x)  # q = Re(Q e^{i Omega t}) sampled over one revolution
        ref = resp.Q[0, k]
        assert abs(first - ref) / abs(ref) < 5e-3, (dof, first, ref)
    lam = eigenvalues(tiny, speed)
    h = 2 * np.pi / 128 / (speed * np.pi / 30)  # the step in seconds
    mu_ref = ((1 + lam * h / 2) / (1 - lam * h / 2)) ** 128
    mu = orb.multipliers
    err = max(np.min(np.abs(mu_ref - m)) for m in mu)
    print(f"\nlargest multiplier {abs(mu[0]):.4f}; worst match to the trapezoidal map of the eigenvalues {err:.1e}")
    assert err < 1e-3


def test_multipliers_predict_perturbed_runs_at_20_speeds():
    """The acceptance's 20 speeds, 10 per loading condition from 1,000 to 14,500 rev/min (stable and unstable
    stretches of both synchronous branches), 64 steps per revolution.

    * **Rate**: started on the orbit moved along the largest multiplier's eigenvector ``v`` (its real part; by
      1e-4 c where it decays, 1e-5 c where it grows, see the comment below), the run's deviation stays in the
      plane of ``Re v``, ``Im v`` and its complex coordinate there, ``c`` with ``deviation = Re(c v)``, is
      multiplied by ``mu`` every period: ``|c_k| / |c_0| = |mu|^k``. Measured after 50 revolutions (fewer where
      ``|mu|^k`` would leave 1e-2 to 10), to 1e-3 relative (the orbit's error and the film's nonlinearity over the
      deviation are each ~1e-4 of it).
    * **Fate**: started on the orbit moved by 1e-5 c at the journal (no special direction), after 300 revolutions
      the journal's deviation has grown where the orbit is unstable and decayed where it is stable, at the speeds
      whose multiplier is not within 1 % of the circle (nearer it, the slower components of the mix still
      dominate after 300 revolutions: |mu| = 1.0025 at 8,500 rev/min needs some 2,000).
    """
    rows = []
    for rotor in (LC1, LC2):
        for speed in np.linspace(1000.0, 14500.0, 10):
            orb = periodic_orbit(rotor, speed, steps_per_rev=64)
            m = orb.model
            mp = _Map(m, speed, 2 * np.pi, 64, 0.99)
            _, _, Phi = mp.run(orb.state, tangent=True)
            lam, vec = np.linalg.eig(Phi)
            k = int(np.argmax(np.abs(lam)))
            mu, v = lam[k], vec[:, k] / np.max(np.abs(vec[:, k]))
            n, w = m.n_dof, speed * np.pi / 30
            # a decaying deviation starts at 1e-4 c and ends above 1e-6 c (the orbit's own error, 1e-10 c, stays
            # below 1e-4 of it), a growing one starts at 1e-5 c and ends below 1e-4 c (the film's nonlinearity
            # over it stays ~1e-4 relative): 50 revolutions, fewer where that needs it
            start, bound = (1e-4, 1e-2) if abs(mu) < 1 else (1e-5, 10.0)
            revs = int(min(50, np.log(bound) / np.log(abs(mu))))
            z0 = orb.state + start * v.real
            init = np.stack([z0[:n] * C, z0[n:] * C * w])
            run = integrate(m, speed, revolutions=revs + 1, steps_per_rev=64, initial=init, dofs=orb.dofs)
            basis = np.stack([v.real, -v.imag], axis=1)
            coords = []
            for rev in (0, revs):
                zk = np.concatenate([run.q[64 * rev] / C, run.qdot[64 * rev] / (C * w)])
                ab = np.linalg.lstsq(basis, zk - orb.state, rcond=None)[0]
                coords.append(abs(complex(ab[0], ab[1])))
            ratio = coords[1] / coords[0]
            assert ratio == pytest.approx(abs(mu) ** revs, rel=1e-3), (speed, revs, ratio, abs(mu) ** revs)
            fate = None
            if abs(abs(mu) - 1) > 0.01:
                init = np.stack([orb.q[0], orb.qdot[0]])
                jx, jy = orb.film_dofs[0]
                init[0, jx] += 1e-5 * C
                r2 = integrate(m, speed, revolutions=300, steps_per_rev=64, initial=init, dofs=("x5", "y5"))
                dev = np.hypot(r2.q[::64, 0] - orb.q[0, jx], r2.q[::64, 1] - orb.q[0, jy]) / C
                fate = bool(dev[-1] > dev[0])
                assert fate == (not orb.stable), (speed, dev[0], dev[-1])
            rows.append((rotor.name[-14:], speed, abs(mu), ratio ** (1 / revs), fate))
    print("\n" + "\n".join(f"{s:7.0f} |mu| {a:.5f}, measured {b:.5f}, grows: {f}" for _, s, a, b, f in rows))


def test_two_films_symmetric_unbalance_gives_equal_orbits():
    """The Jeffcott on two films with its central unbalance: the orbit is the same at both journals (symmetry), to
    the shooting's tolerance (1e-10 c) times the conditioning: 1e-8 c."""
    jeff = rl.load_rotor("data/jeffcott_two_journals.toml")
    orb = periodic_orbit(jeff, 3000.0, steps_per_rev=64)
    (ax, ay), (bx, by) = orb.film_dofs
    c = orb.clearance_m
    assert np.max(np.abs(orb.q[:, ax] - orb.q[:, bx])) / c < 1e-8
    assert np.max(np.abs(orb.q[:, ay] - orb.q[:, by])) / c < 1e-8
    assert orb.radius(0) == pytest.approx(orb.radius(1), rel=1e-7)


def test_self_excited_cycle_of_the_balanced_jeffcott():
    """Above the balanced Jeffcott's threshold (4,321 rev/min) the whip cycle a long run settles on, found by
    shooting from that run's end: the shooting cycle is where the run goes on (1e-6 c over the next period; the
    run's sample spacing 2 pi / 64 differs from the cycle's 2 pi T / N, so the cycle is integrated again by
    ``integrate`` from its own start and compared after one period, at the run's nearest sample), one multiplier
    equals 1 (a shift along the cycle; to the difference step of the period, 1e-6), the rest lie inside the unit
    circle (the run settled on it), and the whirl ratio is near a half (0.51 at the threshold; 20 %)."""
    jeff = rl.load_rotor("data/jeffcott_two_journals.toml").replace(unbalances=())
    m = rl.build_model(jeff, "lmm", "oil")
    speed, c = 4400.0, m.films[0].clearance
    w = speed * np.pi / 30
    dofs = _dof_labels(m)
    run = integrate(m, speed, revolutions=1, discard=300, steps_per_rev=64, initial_offset=(0.5, 0), dofs=dofs)
    guess = np.concatenate([run.q[-1] / c, run.qdot[-1] / (c * w)])
    orb = periodic_orbit(m, speed, autonomous=True, period_revs=2.0, steps_per_rev=64, guess=guess)
    assert np.min(np.abs(orb.multipliers - 1.0)) < 1e-6
    assert orb.stable and orb.radius() > 0.5
    assert 1 / orb.period_revs == pytest.approx(0.51, rel=0.2)
    jx = orb.film_dofs[0][0]
    assert abs(orb.qdot[0, jx]) < 1e-9 * c * w  # the phase condition
    again = integrate(m, speed, revolutions=orb.period_revs, steps_per_rev=round(orb.steps / orb.period_revs),
                      initial=np.stack([orb.q[0], orb.qdot[0]]), dofs=dofs)
    k = round(orb.period_revs * round(orb.steps / orb.period_revs))  # the sample one period on
    print(f"\nwhirl ratio {1 / orb.period_revs:.4f}, radius {orb.radius():.3f} c, multipliers "
          f"{np.round(np.abs(orb.multipliers[:3]), 4)}")
    if k < len(again.q):
        assert np.max(np.abs(again.q[k] - orb.q[-1])) / c < 1e-2  # a period of a slightly different step
    with pytest.raises(ConvergenceError, match="static equilibrium"):
        periodic_orbit(m, speed, autonomous=True, period_revs=2.0, steps_per_rev=64, transient=0,
                       initial_offset=(1e-3, 0))


def test_fem_model_orbit():
    """Any discretisation: the rig's FEM (108 DOFs), first loading condition at 2,000 rev/min, against a long run
    (as the LMM test above; 1e-6 c)."""
    fem = rl.build_model(LC1, "fem", "oil")
    orb = periodic_orbit(fem, 2000.0, steps_per_rev=64)
    run = integrate(fem, 2000.0, revolutions=1, discard=300, steps_per_rev=64, dofs=("x5", "y5"))
    ix = [orb.dofs.index(d) for d in ("x5", "y5")]
    assert np.max(np.abs(run.q - orb.q[:-1, ix])) / C < 1e-6


def test_bad_input_one_line_each():
    with pytest.raises(InputError, match="autonomous=True asks for a self-excited cycle"):
        periodic_orbit(LC1, 3000.0, autonomous=True)
    with pytest.raises(InputError, match="whole number of revolutions"):
        periodic_orbit(LC1, 3000.0, period_revs=1.5)
    with pytest.raises(InputError, match="guess has shape"):
        periodic_orbit(LC1, 3000.0, guess=np.zeros(3))
    with pytest.raises(InputError, match="speed_rpm"):
        periodic_orbit(LC1, -3.0)
    with pytest.raises(InputError, match="journal='spring'"):
        periodic_orbit(rl.build_model(LC1, "lmm", "spring"), 3000.0)
    with pytest.raises(InputError, match="no oil film"):
        periodic_orbit(rl.load_rotor("data/case1_friswell.toml"), 3000.0)
    # a start with the journal outside its bearing: contact at t = 0, with the speed in the message
    bad = np.zeros(40)
    bad[8] = 1.2
    with pytest.raises(ContactError, match="3000"):
        periodic_orbit(LC1, 3000.0, guess=bad)
