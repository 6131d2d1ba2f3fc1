"""Continuation of periodic orbits (rotorlib.continuation), checked against independent results:

* every point of a branch is the orbit a fixed-speed shooting from the static equilibrium finds there;
* a located bifurcation is where the stability changes: orbits just either side have the expected multipliers;
* the Hopf switch: the cycles leave zero amplitude at the linear threshold (eigenvalues, stability module), with
  the criticality and the slope ``speed - speed_H ~ k2 a^2`` of the local normal form (first Lyapunov coefficient,
  rotorlib.hopf: a second, local method), on the Jeffcott, the rigid rotor on both sides of its switch, the rig;
* continuation in a description parameter ends on the orbit of the rotor described with that value.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import rotorlib as rl
from rotorlib.continuation import BranchStoppedWarning, ContinuationError, continue_branch, self_excited_branch
from rotorlib.errors import InputError
from rotorlib.hopf import hopf_point, rigid_hopf
from rotorlib.paper import loading_condition
from rotorlib.periodic import periodic_orbit

RIG = rl.load_rotor("data/rig.toml")
LC1 = loading_condition(RIG, 1)
LC2 = loading_condition(RIG, 2)
JEFF = rl.load_rotor("data/jeffcott_two_journals.toml").replace(unbalances=())


@pytest.fixture(scope="module")
def lc2_branch():
    """Loading condition 2 from 2,000 to 4,200 rev/min at 64 steps per revolution: the first losses of stability."""
    return continue_branch(periodic_orbit(LC2, 2000.0, steps_per_rev=64), 4200.0, step=100.0)


def test_branch_points_are_the_fixed_speed_orbits(lc2_branch):
    """Three points of the branch re-solved at their own speed from the static equilibrium (30 transient
    revolutions, then shooting): the same orbit to 1e-8 c (the shooting's tolerance 1e-10 c, times the condition of
    ``Phi - I``, up to 1e2 at these stable speeds)."""
    b = lc2_branch
    assert b.end == "range" and b.values[-1] == 4200.0
    stable = np.flatnonzero(b.stable)
    for i in stable[[1, len(stable) // 2, -1]]:
        orb = b.orbits[i]
        ref = periodic_orbit(LC2, orb.speed_rpm, steps_per_rev=64)
        assert np.max(np.abs(ref.state - orb.state)) < 1e-8, orb.speed_rpm


def test_located_bifurcations_change_the_stability(lc2_branch):
    """Each event lies where the count of multipliers outside the unit circle changes: 1 rev/min before and after
    it (orbits re-solved there from the event's orbit) the count differs by the event's multipliers (1 for a
    period doubling or a fold, 2 for a Neimark-Sacker pair), and the crossing multiplier there is on the circle to
    2e-3 (it moves by ~1e-3 per rev/min here)."""
    b = lc2_branch
    kinds = [e.kind for e in b.events]
    print("\n" + "; ".join(f"{e.kind} {e.value:.1f}" for e in b.events))
    assert "neimark-sacker" in kinds
    # two crossings 20 rev/min apart, inside one step of the branch: a real multiplier back inside near 2,930, a
    # complex pair out near 2,950 (128 steps per revolution: 2,931.5 and 2,951.8); both are listed
    near = [e.kind for e in b.events if 2900 < e.value < 2980]
    assert near == ["period-doubling", "neimark-sacker"], near
    for e in b.events:
        assert abs(abs(e.multiplier) - 1) < 2e-3
        lo = periodic_orbit(LC2, e.value - 1.0, steps_per_rev=64, guess=e.orbit)
        hi = periodic_orbit(LC2, e.value + 1.0, steps_per_rev=64, guess=e.orbit)
        n_lo = int(np.sum(np.abs(lo.floquet) > 1))
        n_hi = int(np.sum(np.abs(hi.floquet) > 1))
        assert abs(n_hi - n_lo) == (2 if e.kind == "neimark-sacker" else 1), (e.kind, e.value, n_lo, n_hi)
        if e.kind == "neimark-sacker":
            assert 0 < e.frequency_ratio <= 0.5


def test_first_instability_of_the_synchronous_orbit_against_a_perturbed_run(lc2_branch):
    """Second method for the first loss of stability: a run started on the orbit moved by 1e-5 c decays 30 rev/min
    below the first event and grows 30 rev/min above it (growth or decay over 60 revolutions)."""
    e = lc2_branch.events[0]
    for ds, grows in ((-30.0, False), (30.0, True)):
        orb = periodic_orbit(LC2, e.value + ds, steps_per_rev=64, guess=e.orbit)
        init = np.stack([orb.q[0], orb.qdot[0]])
        init[0, orb.film_dofs[0][0]] += 1e-5 * orb.clearance_m
        run = rl.integrate(LC2, e.value + ds, revolutions=60, steps_per_rev=64, initial=init, dofs=orb.dofs)
        dev = np.max(np.abs(run.q[::64] - orb.q[0]), axis=1)
        assert (dev[-1] > dev[1]) == grows, (e.value + ds, dev[1], dev[-1])


def test_hopf_switch_on_the_jeffcott():
    """Balanced Jeffcott on two films: the cycles leave zero amplitude at the linear threshold (the acceptance asks
    0.1 %; the extrapolation ``speed = intercept + k a^2`` through the first two cycles is exact to O(a^4): 1e-6
    relative here), subcritical as its first Lyapunov coefficient says, and the unstable branch turns at a fold
    just below the threshold into the stable whip cycle (a second multiplier near 1 at the fold)."""
    b = self_excited_branch(JEFF, 4500.0, steps_per_rev=32, step=50.0, max_points=40)
    th = rl.threshold_speed(JEFF)
    h = b.hopf
    print(f"\nthreshold {th.speed_rpm:.4f}, intercept {h['intercept_rpm']:.4f}, first cycles at {h['speeds_rpm']}")
    assert h["intercept_rpm"] == pytest.approx(th.speed_rpm, rel=1e-5)
    assert h["criticality"] == hopf_point(JEFF, threshold=th).criticality == "subcritical"
    assert b.orbits[0].radius() < 0.05 and not b.stable[0]
    fold = b.first("fold")
    assert fold is not None and fold.value < th.speed_rpm
    # every turning point is a fold of the cycle: a second multiplier at 1 (the first is the shift along the
    # cycle); a turning point without one would be the continuation retracing its own path
    for e in b.events:
        if e.kind == "fold":
            assert np.sort(np.abs(e.orbit.multipliers - 1))[1] < 0.02, e.value
    assert b.stable[-1] and b.radius()[-1] > 0.5


@pytest.mark.parametrize("e", [0.1, 0.3])
def test_hopf_switch_against_the_lyapunov_coefficient_on_the_rigid_rotor(e):
    """Rigid rotor on short bearings, either side of its criticality switch (e = 0.141, rotorlib.hopf): the branch
    leaves the threshold to lower speeds at e = 0.1 (subcritical) and to higher ones at e = 0.3 (supercritical),
    as l1 says, and the speed offset of its second cycle against the normal form's ``k2 a^2`` at that cycle's
    measured orbit radius agrees within 15 % (the normal form is the leading order in a; a = 0.02-0.03 here)."""
    hp, model = rigid_hopf(e)
    b = self_excited_branch(model, hp.speed_rpm * (1.05 if e > 0.2 else 0.95), steps_per_rev=64, amplitude=0.01,
                            max_points=2)
    h = b.hopf
    assert h["criticality"] == hp.criticality
    assert h["intercept_rpm"] == pytest.approx(hp.speed_rpm, rel=1e-4)
    orb = b.orbits[1]
    predicted = hp.speed_at(orb.radius()) - hp.speed_rpm
    measured = orb.speed_rpm - h["intercept_rpm"]
    print(f"\ne = {e}: {h['criticality']}, second cycle radius {orb.radius():.4f} c, offset {measured:.3f} rev/min, "
          f"normal form {predicted:.3f}")
    assert measured == pytest.approx(predicted, rel=0.15)


def test_rig_hopf_point_and_criticality():
    """The balanced rig: intercept against threshold_speed within 0.1 % (the acceptance; measured 5e-6), and
    subcritical as its l1 says."""
    balanced = RIG.replace(unbalances=())
    th = rl.threshold_speed(balanced)
    b = self_excited_branch(balanced, 8000.0, threshold=th, steps_per_rev=64, max_points=2)
    assert b.hopf["intercept_rpm"] == pytest.approx(th.speed_rpm, rel=1e-3)
    assert b.hopf["criticality"] == "subcritical" == hopf_point(balanced, threshold=th).criticality


def test_parameter_continuation_ends_on_the_described_orbit():
    """Continuation in the clearance (alias, every film) at 3,000 rev/min from the rig's value to 1.1 times it: the
    end orbit is the one shooting finds on the rotor described with that clearance (1e-8 c)."""
    c0 = RIG.journal.clearance
    b = continue_branch(periodic_orbit(LC1, 3000.0, steps_per_rev=64), 1.1 * c0, "clearance")
    assert b.end == "range" and b.units == "m" and b.parameter == "clearance"
    ref = periodic_orbit(LC1.with_journal(clearance=1.1 * c0), 3000.0, steps_per_rev=64)
    # both dimensionless over their own first clearance
    assert np.max(np.abs(ref.state - b.orbits[-1].state)) < 1e-8
    ds = b.to_xarray()
    assert ds.sizes["point"] == len(b.values) and "clearance" in ds.attrs["parameter"]


def test_branch_to_the_wall_is_reported_and_kept():
    """More unbalance at the first critical speed until the journal touches the wall: the branch ends with
    ``end == "wall"``, a warning naming the contact (speed and time), and its points kept; ``on_stop="raise"``
    raises with the branch attached."""
    start = periodic_orbit(LC1, 1700.0, steps_per_rev=64)
    me0 = LC1.unbalances[0].me
    with pytest.warns(BranchStoppedWarning, match="bearing wall"):
        b = continue_branch(start, 20 * me0, "me", step=me0)
    assert b.end == "wall" and len(b.orbits) > 2
    assert "rev/min" in b.message and " s" in b.message
    assert b.eccentricity()[-1] > 0.9
    with pytest.raises(ContinuationError) as info:
        continue_branch(start, 20 * me0, "me", step=me0, on_stop="raise")
    assert info.value.branch.end == "wall"


def test_a_step_that_cannot_converge_and_a_branch_that_turns_away():
    """The balanced Jeffcott's whip branch (32 steps per revolution) past its fold: towards 4,000 rev/min it turns up
    at the fold and grows until, near 4,520 rev/min with the journal at e/c ~ 0.92, no step converges (the film's
    steepness): ``end == "convergence"``, a warning naming the last point and its eccentricity, the points kept.
    Towards 4,200 rev/min it leaves the bounds (4,200 - 4,442 widened by the range, 121 rev/min) on its way up:
    ``end == "bounds"``, no warning."""
    with pytest.warns(BranchStoppedWarning, match="no step from .* rev/min .largest eccentricity ratio there"):
        b = self_excited_branch(JEFF, 4000.0, steps_per_rev=32, step=50.0)
    assert b.end == "convergence" and b.stable[-1] and b.eccentricity()[-1] > 0.85
    assert b.values[-1] > b.hopf["threshold_rpm"] and len(b.orbits) > 10
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        b = self_excited_branch(JEFF, 4200.0, steps_per_rev=32, step=50.0)
    assert b.end == "bounds" and b.values[-1] > b.hopf["threshold_rpm"] + (b.hopf["threshold_rpm"] - 4200.0)


def test_bad_input_one_line_each():
    start = periodic_orbit(LC1, 3000.0, steps_per_rev=32)
    with pytest.raises(InputError, match=r"parameter 'unbalance\[9\]\.me' is not one of"):
        continue_branch(start, 1.0, "unbalance[9].me")
    with pytest.raises(InputError, match="start's value"):
        continue_branch(start, 3000.0)
    with pytest.raises(InputError, match="PeriodicOrbit"):
        continue_branch("orbit", 4000.0)
    with pytest.raises(InputError, match="on_stop"):
        continue_branch(start, 4000.0, on_stop="ignore")
    with pytest.raises(InputError, match="unbalance"):
        self_excited_branch(LC1, 9000.0)
    with pytest.raises(InputError, match="no Hopf point"):
        self_excited_branch(RIG.replace(unbalances=()), 9000.0, search_rpm=(300.0, 2000.0))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        continue_branch(start, 3100.0, step=100.0)  # a branch that reaches its end warns nothing


def test_a_compressor_on_two_films_with_three_discs():
    """Any rotor: data/compressor.toml (three discs, two oil films DE and NDE, 44 DOFs), at 64 steps per revolution.

    * the synchronous orbit at 3,000 rev/min is where 2,000 revolutions from the static equilibrium settle (its
      |mu| is 0.993, so the transient is down to 0.993^2000 ~ 1e-6 of its start, ~0.04 c: 1e-6 c is left);
    * its branch up to 10,000 rev/min loses stability below the linear threshold (7,837 rev/min, whirl ratio
      0.507) by a period doubling, the half-speed whirl locked at exactly half the running speed, as the rig's;
    * the balanced compressor's cycle leaves zero amplitude at that threshold (0.1 % asked; 2e-7 measured) and, as
      its first Lyapunov coefficient says, subcritically.
    """
    comp = rl.load_rotor("data/compressor.toml")
    orb = periodic_orbit(comp, 3000.0, steps_per_rev=64)
    assert orb.film_names == ("DE", "NDE") and orb.stable
    run = rl.integrate(comp, 3000.0, revolutions=1, discard=2000, steps_per_rev=64, dofs=("x2", "y2", "x5", "y5"))
    ix = [orb.dofs.index(d) for d in run.dofs]
    assert np.max(np.abs(run.q[0] - orb.q[0, ix])) / orb.clearance_m < 1e-6
    th = rl.threshold_speed(comp)
    b = continue_branch(orb, 10000.0, step=200.0)
    first = b.events[0]
    print(f"\ncompressor: first instability {first.kind} at {first.value:.1f} rev/min, threshold {th.speed_rpm:.1f}")
    assert b.end == "range" and first.kind == "period-doubling" and 0.9 * th.speed_rpm < first.value < th.speed_rpm
    balanced = comp.replace(unbalances=())
    se = self_excited_branch(balanced, 6000.0, threshold=th, steps_per_rev=32, max_points=2)
    assert se.hopf["intercept_rpm"] == pytest.approx(th.speed_rpm, rel=1e-3)
    assert se.hopf["criticality"] == hopf_point(balanced, threshold=th).criticality
