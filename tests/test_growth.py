"""Growth rates against the linearised rotor's eigenvalues; crossings; decay ratios of known envelopes."""

from __future__ import annotations

import numpy as np
import pytest

from rotorlib import build_model, load_rotor, modal, static_equilibrium, sweep
from rotorlib.bearings.short import capone_jacobian, sigma_of
from rotorlib.errors import InputError
from rotorlib.examples import example_sweep
from rotorlib.growth import DECAYING, crossings, decay_ratio, growing_categories, growth_rates, mode_growth_rates
from rotorlib.paper.rig import loading_condition


# ------------------------------------------------------------------------------------------------ growth_rates
def _synthetic(rates, amplitude=1e-6, whirl_hz=25.0):
    speeds = 3000.0 + 0.5 * np.arange(len(rates))
    s = example_sweep(speeds, revolutions=64, steps_per_rev=32, whip_from_rpm=1e9)
    for i, rate in enumerate(rates):
        t = s.time(i) - s.time(i)[0]
        s.q[i, :, 0] += amplitude * np.exp(rate * t) * np.cos(2 * np.pi * whirl_hz * t)
        s.q[i, :, 1] += amplitude * np.exp(rate * t) * np.sin(2 * np.pi * whirl_hz * t)
    return s


def test_growth_rate_of_an_exact_exponential():
    # the rate is the slope of ln r_n: exact for a pure exponential up to round-off
    rates = [-3.0, -0.2, 0.0, 0.4, 1.5]
    assert growth_rates(_synthetic(rates)) == pytest.approx(rates, abs=1e-9)


def test_growth_rate_does_not_depend_on_the_perturbation_size():
    a = growth_rates(_synthetic([0.3, -0.7], amplitude=1e-7))
    b = growth_rates(_synthetic([0.3, -0.7], amplitude=1e-5))
    assert a == pytest.approx(b, abs=1e-9)


def test_period_one_motion_has_no_rate_and_failed_speeds_give_nan():
    s = example_sweep((1000, 2000, 3000), whip_from_rpm=1e9, failed_rpm=(2000,))
    assert np.isnan(growth_rates(s)).all()  # a pure 1x orbit: r_n at round-off; the failed speed: NaN


def _linearised(rotor, speed_rpm):
    """Modes of the rotor linearised at its static equilibrium (``rotorlib.ModalResult``).

    An independent route to the same number: the film's stiffness and damping from the analytic Capone Jacobian
    at the equilibrium, added to the rotor's matrices, eigenvalues by ``rotorlib.modal``.
    """
    m = build_model(rotor, "lmm", "oil")
    eq = static_equilibrium(m, speed_rpm)
    j = rotor.journal
    c, omega = j.clearance, speed_rpm * np.pi / 30
    sig = sigma_of(j, omega)
    _, J = capone_jacobian(eq.x / c, eq.y / c, 0.0, 0.0)  # d(F/sigma)/d(x/c, y/c, x'/c, y'/c), ' = d/d(omega t)
    b = list(m.translation_dofs(j.node))
    K, C = np.zeros((m.n_dof, m.n_dof)), np.zeros((m.n_dof, m.n_dof))
    K[np.ix_(b, b)] = -sig / c * J[:, :2]
    C[np.ix_(b, b)] = -sig / (c * omega) * J[:, 2:]
    return modal(m, speed_rpm, extra_stiffness=K, extra_damping=C)


def _linear_growth(rotor, speed_rpm, band_hz=None):
    """Largest real part (1/s) of the linearised rotor's eigenvalues: all, or the forward ones in a band."""
    r = _linearised(rotor, speed_rpm)
    if band_hz is None:
        return float(r.eigenvalues.real.max())
    lo, hi = band_hz
    return max(float(lam.real) for lam, f, w in zip(r.eigenvalues, r.frequencies_hz, r.whirl, strict=True)
               if w == "FW" and lo <= f <= hi)


def test_growth_rate_of_a_small_perturbation_is_the_linearised_rotors_eigenvalue():
    # Case 2 without unbalance: the static equilibrium is a fixed point; a journal offset of 1e-3 c stays in the
    # linear range. Below, near and above the first-mode threshold (about 3,700 rev/min) the measured rate must
    # be the least-damped eigenvalue's real part. Tolerance 0.02 1/s: over the fitted 100 revolutions the next
    # mode (decaying faster by more than 1 1/s) leaves a bias well under that, and the rates themselves are
    # 0.2-1.7 1/s, so a sign or a mode mix-up would fail.
    rotor = load_rotor("data/case2_muszynska.toml").with_unbalance(0.0, 0.0)
    speeds = [3000.0, 4000.0, 6000.0]
    sw = sweep(rotor, speeds, revolutions=200, discard=20, initial_offset=(1e-3, 0.0), cache=False)
    measured = growth_rates(sw)
    expected = [_linear_growth(rotor, s) for s in speeds]
    assert expected[0] < 0 < expected[1] and expected[2] > 0
    assert measured == pytest.approx(expected, abs=0.02)


def test_each_modes_rate_is_its_own_eigenvalue():
    # Case 2 without unbalance at 10,000 and 11,000 rev/min: both modes stable, the second decaying faster (by
    # 1.6-6.5 1/s). The rate of each line must be its own mode's eigenvalue (the rate of the whole departure
    # follows whichever mode dominates the record, the second one at 11,000 rev/min, where the first is barely
    # excited by the journal offset). Tolerance 0.05 1/s: the half-records are 50 revolutions, over which the
    # Hann-windowed line of the neighbouring first mode leaks below 1e-3 of its amplitude into the fn2 bins.
    rotor = load_rotor("data/case2_muszynska.toml").with_unbalance(0.0, 0.0)
    speeds = [10000.0, 11000.0]
    sw = sweep(rotor, speeds, revolutions=200, discard=20, initial_offset=(1e-3, 0.0), cache=False)
    regs = sw.regimes()
    assert all(r.fn1_hz is not None and r.fn2_hz is not None for r in regs)
    first = [_linear_growth(rotor, s, (20, 35)) for s in speeds]
    second = [_linear_growth(rotor, s, (70, 95)) for s in speeds]
    assert all(b < a < 0 for a, b in zip(first, second, strict=True))
    assert mode_growth_rates(sw, "fn1", regs) == pytest.approx(first, abs=0.05)
    assert mode_growth_rates(sw, "fn2", regs) == pytest.approx(second, abs=0.05)
    with pytest.raises(InputError, match="mode"):
        mode_growth_rates(sw, "fn3", regs)


def test_growth_rates_refuse_bad_input():
    s = example_sweep()
    with pytest.raises(InputError, match="tail"):
        growth_rates(s, tail=0)
    with pytest.raises(InputError, match="floor"):
        growth_rates(s, floor=-1.0)
    with pytest.raises(InputError, match="Sweep"):
        growth_rates(s.q)
    with pytest.raises(InputError, match="band"):
        growth_rates(s, band_hz=(50, 10))
    with pytest.raises(InputError, match="bands for"):
        growth_rates(s, band_hz=[(10, 50), None])


# --------------------------------------------------------------------------------------------------- crossings
def test_crossings_interpolate_linearly_and_skip_nan():
    s = [1000, 2000, 3000, 4000, 5000]
    v = [-1.0, np.nan, 1.0, -3.0, 0.0]
    assert crossings(s, v) == [2000.0, 5000.0]  # -1 at 1000 and +1 at 3000 meet at 2000; 0 counts as positive
    assert crossings(s, v, "down") == [3250.0]
    assert crossings(s, v, "both") == [2000.0, 3250.0, 5000.0]
    with pytest.raises(InputError, match="direction"):
        crossings(s, v, "sideways")


# ------------------------------------------------------------------------------------------ growing_categories
def test_decaying_departures_count_as_stable():
    cats = growing_categories(["fn1", "fn2", "fn1", None, "fn1+fn2"], [-1e-3, 0.3, np.nan, 0.5, 0.0])
    assert cats == ["synchronous", "fn2", "synchronous", None, "synchronous"]
    with pytest.raises(InputError, match="rates"):
        growing_categories(["fn1"], [1.0, 2.0])


# ------------------------------------------------------------------------------------------------ decay_ratio
def test_decay_ratio_measures_the_envelope():
    s = example_sweep(failed_rpm=(3000,))  # 24 revolutions: windows of 6
    t = np.arange(s.q.shape[1]) / s.steps_per_rev  # revolutions
    tau = 4.0  # revolutions: the first and last windows' spreads are in ratio exp(-18 / 4) at their starts
    s.q[0, :, 1] += 1e-6 * np.exp(-t / tau) * np.sin(2 * np.pi * 0.43 * t)
    s.q[1, :, 1] += 1e-6 * np.sin(2 * np.pi * 0.43 * t)  # sustained quasi-periodic whirl
    d = decay_ratio(s)
    # the windows start 18 revolutions apart: the spread ratio follows the envelope, exp(-18 / tau), to within the
    # envelope's change over one window (6 revolutions) either way (each spread is a distance from the window's
    # mean, taken at whichever revolution the sampled phase makes largest)
    assert np.exp(-24 / tau) < d[0] < np.exp(-12 / tau)
    assert d[1] == pytest.approx(1.0, abs=0.1)
    assert np.isnan(d[2]) and d[3] == 1.0  # failed; period-1 throughout
    assert d[0] < DECAYING < d[1]


def test_decay_ratio_refuses_bad_input():
    with pytest.raises(InputError, match="window"):
        decay_ratio(example_sweep(), window=13)
    with pytest.raises(InputError, match="allowed: a rotorlib Sweep"):
        decay_ratio(example_sweep().q)


def test_a_chaotic_whip_keeps_its_spread_while_its_fitted_rate_is_negative():
    # Why the module keeps both measures (its docstring): the rig, first loading condition, 4,680 rev/min, run as
    # notebooks 04 and 09 do (static start, 200 discarded + 100 recorded revolutions). The motion is a chaotic
    # whip that persists (the speeds above it whip too), and its once-per-revolution points keep a third of their
    # spread: decay ratio 0.31, above DECAYING by a factor 3. The exponential fit over the record's second half
    # has no trend to find in chaotic motion; its slope, -3.5 1/s, extrapolated over the 1.28 s record, is a decay
    # of almost two decades. Bounds: a factor 2 on either side of the measured values, so that only a change of
    # verdict fails.
    sw = sweep(loading_condition(load_rotor("data/rig.toml"), 1), [4680.0], cache=False, progress=False)
    (regime,) = sw.regimes()
    assert regime.category == "fn1" and regime.kind == "chaotic"
    ratio = decay_ratio(sw)[0]
    decades = growth_rates(sw)[0] * sw.revolutions * 60 / 4680.0 / np.log(10)
    assert 2 * DECAYING < ratio < 0.6
    assert -4 < decades < -1
