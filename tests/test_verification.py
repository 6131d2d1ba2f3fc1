"""The integrator and stiffness checks of rotorlib.verification (notebook 01, Sects. 3 and 7), each shown able to
fail and to pass on the rig."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from rotorlib import build_model, modal
from rotorlib.errors import InputError
from rotorlib.newmark import TimeResult
from rotorlib.verification import (
    cantilever_error,
    dop853_comparison,
    harmonic_amplitudes,
    lightly_damped,
    linear_response_errors,
    period_two_amplitude,
    step_halving_errors,
    undamped_energy_drift,
)


def test_harmonic_amplitudes_keep_amplitude_and_phase():
    tau = 2 * np.pi * np.arange(96) / 32
    q = np.stack([2.0 * np.cos(tau + 0.3), np.sin(tau) + 0.5 * np.cos(2 * tau)], axis=1)
    Q = harmonic_amplitudes(q, 32)
    assert np.allclose(Q, [2.0 * np.exp(0.3j), -1j], atol=1e-13)  # the 2x part and the mean do not leak in
    with pytest.raises(InputError):
        harmonic_amplitudes(q[:40], 32)


def test_lightly_damped_has_the_ratio_at_the_first_two_modes(rig):
    # the damped modes at rest of the rig with the journal as a spring: ratio 1e-3 (1e-6: the modes are computed from
    # the damped eigenproblem, whose frequencies differ from the undamped ones by O(xi^2))
    m = lightly_damped(build_model(rig, "lmm", "spring"), 1e-3)
    zeta = modal(m, 0).damping_ratios
    assert np.allclose(zeta[[0, 2]], 1e-3, atol=1e-6)
    with pytest.raises(InputError):
        lightly_damped(m, 0.0)


def test_linear_response_is_second_order_and_meets_issue3(rig):
    lin = build_model(rig.replace(gravity=0.0), "lmm", "spring")
    chk = linear_response_errors(lin, [4000.0], (64, 128), ("x4", "y4", "x5"), discard=400)
    ratio = chk.errors[64][0] / chk.errors[128][0]
    assert 3.6 < ratio < 4.4  # (omega h)^2 / 12: a quarter per halving
    assert chk.errors[128][0] < 5e-3  # issue #3: 0.5 % at 128 steps
    with pytest.raises(InputError):
        linear_response_errors(lin, [4000.0], (128, 64), ("x4",))


def test_linear_response_sees_an_unsettled_transient(rig):
    # the check can fail: with no transient discarded the free vibration is still in the record
    lin = build_model(rig.replace(gravity=0.0), "lmm", "spring")
    chk = linear_response_errors(lin, [4000.0], (128,), ("x4",), discard=0)
    assert chk.errors[128][0] > 5e-3


def test_undamped_energy_is_kept(rig):
    drift = undamped_energy_drift(rig, 5000.0, revolutions=10, steps_per_rev=100)
    assert drift.size == 1000 and drift.max() < 1e-10  # issue #3's tolerance
    with pytest.raises(InputError):
        undamped_energy_drift(build_model(rig), 5000.0, revolutions=10, steps_per_rev=100)


def test_step_halving_orders(rig):
    steps = (64, 128, 256)
    for gamma, lo, hi in ((0.0, 1.9, 2.2), (0.3, 0.8, 1.5)):  # second order; first with numerical damping
        e = step_halving_errors(rig, 4000.0, steps, gamma, revolutions=1, reference_steps=1024)
        order = np.log2(e[-2] / e[-1])
        assert lo < order < hi, (gamma, order)
    with pytest.raises(InputError):
        step_halving_errors(rig, 4000.0, (96,), reference_steps=1024)


def test_dop853_agrees_at_second_order(rig):
    d = dop853_comparison(rig, [6000.0], (128, 256), revolutions=3, cache=False)
    assert d.per_revolution[6000.0, 128].shape == (3,)
    assert d.worst(6000.0, 256) < 1e-3  # issue #3
    assert 3.5 < d.worst(6000.0, 128) / d.worst(6000.0, 256) < 4.5  # truncation error, a quarter per halving
    assert all(v <= 4 for v in d.newton_mean.values())
    with pytest.raises(InputError):
        dop853_comparison(rig, [6000.0], (96,), revolutions=3, cache=False)


def test_period_two_amplitude():
    n = 8
    t = np.arange(8 * n)
    period1 = np.stack([np.cos(2 * np.pi * t / n), np.sin(2 * np.pi * t / n)], axis=1)
    period2 = period1 + np.stack([0.5 * np.cos(np.pi * t / n), np.zeros(t.size)], axis=1)

    def mk(q):
        return TimeResult(1000.0, t * 1.0, ("x5", "y5"), q, q, n, 1.0)

    assert np.allclose(period_two_amplitude(mk(period1), 1.0), 0.0, atol=1e-12)
    assert np.allclose(period_two_amplitude(mk(period2), 2.0), 0.25, atol=1e-12)  # half of 1.0 between points, over c
    with pytest.raises(InputError):
        period_two_amplitude(period1, 1.0)


def test_cantilever(rig):
    assert cantilever_error(rig) < 1e-10
    # the check can fail: a shaft whose sections differ is refused, a wrong EI would show
    secs = list(rig.sections)
    secs[1] = dataclasses.replace(secs[1], E=1.1 * secs[1].E)
    with pytest.raises(InputError):
        cantilever_error(rig.replace(sections=tuple(secs)))
