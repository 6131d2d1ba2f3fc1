"""Time integration of any rotor: several oil films, cross-coupled and tabulated linear bearings, static loads.

The one integration core (:mod:`rotorlib.filmstep`) serves constant-speed runs, sweeps and run-ups; these tests check
it on the Jeffcott rotor of issue #14 (``data/jeffcott_two_journals.toml``: two identical short films A and B at the
ends, a 50 kg disc in the middle), against a second method (``solve_ivp``), against symmetry, and the run-up kernel
against the constant-speed one. The rig's own numbers are checked elsewhere (test_newmark, test_runup, notebooks).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import rotorlib as rl
from rotorlib.description import LinearBearing, StaticLoad
from rotorlib.errors import ContactError
from rotorlib.newmark import integrate_batch
from rotorlib.reference import integrate_ivp
from rotorlib.runup import integrate_profile
from rotorlib.speed_profile import SpeedProfile

C = 50e-6  # both films' radial clearance (m)


@pytest.fixture(scope="module")
def jeffcott() -> rl.Rotor:
    return rl.load_rotor("data/jeffcott_two_journals.toml")


def test_symmetric_unbalance_gives_identical_orbits_at_both_journals(jeffcott):
    # The rotor is symmetric about the disc and so is its load (the weight, the disc's unbalance): the two journals
    # move alike. Started at rest at the bearing centres (a start the symmetry keeps), over 30 revolutions with the
    # transient, at speeds below and above the threshold (about 4,400 rev/min). The orbits differ only by
    # round-off: measured 3e-8 c below the threshold and 2e-6 c in the whirl (which amplifies it); tolerance 1e-5 c.
    res = integrate_batch(rl.build_model(jeffcott), np.array([2000.0, 3000.0, 5000.0]), 30, 128)
    assert np.all(res.status == 0)
    assert res.dofs == ("x1", "y1", "x3", "y3")
    for q in res.q:
        assert np.max(np.abs(q[:, :2] - q[:, 2:])) / C < 1e-5
        assert np.ptp(q[:, 1]) / C > 1e-3  # and they move (a vacuous equality would pass too)


@pytest.mark.parametrize("speed", [3000.0, 6000.0])
def test_two_films_match_dop853_as_one_film_does(jeffcott, speed):
    # The rig's test (test_newmark.test_nonlinear_rig_matches_dop853) asks 1e-3 c at 6,000 rev/min over 20
    # revolutions at 256 steps per revolution; the same here with both films, at a stable speed and in the whirl.
    # Measured: 3,000 rev/min 9e-5 c, 6,000 rev/min 2e-4 c.
    a = rl.integrate(jeffcott, speed, revolutions=20, steps_per_rev=256, initial="rest")
    b = integrate_ivp(jeffcott, speed, revolutions=20, samples_per_rev=256, rtol=1e-11, atol=1e-13, initial="rest")
    assert np.max(np.abs(a.q - b.q)) / C < 1e-3


def test_difference_to_dop853_is_second_order_with_two_films(jeffcott):
    # Halving the step quarters the difference (the scheme is second order), so it is truncation, not a modelling
    # difference between the two integrators: slope 2 within 0.15.
    b = integrate_ivp(jeffcott, 3000.0, revolutions=5, samples_per_rev=128, rtol=1e-11, atol=1e-13,
                      initial="rest").q
    e = [np.max(np.abs(rl.integrate(jeffcott, 3000.0, revolutions=5, steps_per_rev=n, initial="rest").q[:: n // 128]
                       - b)) for n in (256, 512)]
    assert abs(np.log2(e[0] / e[1]) - 2) < 0.15


def test_run_up_kernel_at_constant_speed_equals_integrate_with_two_films(jeffcott):
    # As test_runup.test_constant_speed_reproduces_newmark_integrate for the rig (1e-9 c): same step, same films.
    a = rl.integrate(jeffcott, 3000.0, revolutions=20, steps_per_rev=128, initial="rest")
    b = integrate_profile(jeffcott, SpeedProfile.constant(3000.0, 20 * 60 / 3000.0), steps_per_rev=128,
                          sample_rate_hz=None, initial="rest", cache=False)
    n = len(a.q)
    assert b.dofs == a.dofs
    assert np.max(np.abs(a.q - b.q[:n])) / C < 1e-9


def test_contact_names_the_bearing_that_touched(jeffcott):
    # Film B with a third of A's clearance and a large unbalance on its journal: B reaches e/c 0.86 within 20
    # revolutions at 3,000 rev/min (A stays below 0.43, measured), so with the contact limit at 0.8 B touches, and
    # the error says which bearing, where (node), at what speed and when.
    tight = jeffcott.with_journal("B", clearance=C / 3).replace(
        unbalances=(rl.description.Unbalance(node=3, me=1.0),))
    with pytest.raises(ContactError) as err:
        rl.integrate(tight, 3000.0, revolutions=20, steps_per_rev=128, initial="rest", contact_eccentricity=0.8)
    e = err.value
    assert e.bearing == "B" and e.node == 3 and e.speed_rpm == 3000.0 and e.time_s > 0
    assert "bearing B at node 3" in str(e) and "3000 rev/min" in str(e)
    assert e.film_m == pytest.approx((1 - e.eccentricity) * C / 3)


def test_tabulated_bearing_equals_the_constant_one_at_that_speed():
    # A rotor on a cross-coupled linear bearing tabulated against speed integrates, at each speed, exactly as the
    # same rotor with that speed's interpolated coefficients given as constants (the same matrices: round-off).
    base = rl.rotor_from_dict({
        "rotor": {"name": "tabulated"},
        "sections": [{"length": 0.5, "outer_diameter": 0.03, "E": 2.1e11, "G": 8.1e10, "density": 7800.0}] * 2,
        "lmm": {"shaft_mass": "lumped"},
        "points": [{"z": 0.5, "mass": 10.0, "Jd": 0.05, "Jp": 0.1}],
        "bearings": [{"z": 0.0, "kxx": 1e7, "kyy": 1e7, "cxx": 1e3, "cyy": 1e3},
                     {"z": 1.0, "speeds_rpm": [1000.0, 5000.0], "kxx": [1e7, 3e7], "kyy": [1e7, 2e7],
                      "kxy": [0.0, 4e6], "kyx": [0.0, -4e6], "cxx": [2e3, 1e3], "cyy": [2e3, 1e3]}],
        "unbalance": [{"z": 0.5, "me": 1e-4}],
    })
    for speed in (1000.0, 2500.0, 5000.0):
        K, Cb = base.bearings[1].coefficients(speed)
        const = dataclasses.replace(base, bearings=(base.bearings[0], LinearBearing(
            node=3, kxx=K[0, 0], kxy=K[0, 1], kyx=K[1, 0], kyy=K[1, 1], cxx=Cb[0, 0], cxy=Cb[0, 1], cyx=Cb[1, 0],
            cyy=Cb[1, 1])))
        a = rl.integrate(base, speed, revolutions=5, steps_per_rev=64, initial="rest", dofs=("x2", "y2"))
        b = rl.integrate(const, speed, revolutions=5, steps_per_rev=64, initial="rest", dofs=("x2", "y2"))
        np.testing.assert_allclose(a.q, b.q, rtol=1e-9, atol=1e-15)
    with pytest.raises(rl.InputError, match=r"1000\.\.5000 rev/min"):
        rl.integrate(base, 6000.0, revolutions=1, steps_per_rev=64, initial="rest")


def test_run_up_with_a_tabulated_bearing_at_constant_speed_equals_integrate():
    # The run-up kernel interpolates the table at every step's speed; at constant speed it must be the
    # constant-speed run (1e-9 of the motion, as for the rig).
    rotor = rl.rotor_from_dict({
        "rotor": {"name": "tabulated"},
        "sections": [{"length": 1.0, "outer_diameter": 0.03, "E": 2.1e11, "G": 8.1e10, "density": 7800.0}],
        "lmm": {"shaft_mass": "lumped"},
        "bearings": [{"node": 1, "kxx": 1e7, "kyy": 1e7, "cxx": 1e3, "cyy": 1e3},
                     {"node": 2, "speeds_rpm": [1000.0, 5000.0], "kxx": [1e7, 3e7], "kyy": [1e7, 2e7],
                      "kxy": [0.0, 4e6], "kyx": [0.0, -4e6], "cxx": [2e3, 1e3], "cyy": [2e3, 1e3]}],
        "unbalance": [{"node": 2, "me": 1e-4}],
    })
    a = rl.integrate(rotor, 3000.0, revolutions=10, steps_per_rev=128, initial="rest", dofs=("x2", "y2"))
    b = integrate_profile(rotor, SpeedProfile.constant(3000.0, 10 * 60 / 3000.0), steps_per_rev=128,
                          sample_rate_hz=None, initial="rest", dofs=("x2", "y2"), cache=False)
    scale = np.max(np.abs(a.q))
    assert np.max(np.abs(a.q - b.q[:len(a.q)])) / scale < 1e-9


def test_static_load_enters_the_time_integration(jeffcott):
    # A static load that cancels the weight at every station leaves a balanced rotor at rest at the bearing centres
    # (no force anywhere: the state stays zero to round-off); without the load it falls into the films.
    m = rl.build_model(jeffcott)
    loads = tuple(StaticLoad(node=p.node, fy=9.81 * p.mass) for p in jeffcott.points)
    lifted = jeffcott.replace(loads=loads, unbalances=())
    a = rl.integrate(lifted, 3000.0, revolutions=5, steps_per_rev=64, initial="rest")
    assert np.max(np.abs(a.q)) < 1e-15
    assert np.allclose(rl.build_model(lifted).static_force(), 0.0, atol=1e-12)
    b = rl.integrate(jeffcott.replace(unbalances=()), 3000.0, revolutions=5, steps_per_rev=64, initial="rest")
    assert np.max(np.abs(b.q)) / C > 0.1
    assert m.static_force().sum() == pytest.approx(-9.81 * 54.0)
