"""rotorlib.convergence: the step-count study compares what sweeps report, and only that.

* its numbers are the sweep's own (same inputs, same peak-to-peak and regimes, exactly);
* at a settled synchronous speed the peak-to-peak error falls at the integrator's second order;
* at a whip speed the subsynchronous frequency and the regime category do not depend on the step;
* the comparison helpers (errors, masks, failed speeds) on a hand-made study, and bad inputs.
"""

from __future__ import annotations

import numpy as np
import pytest

import rotorlib as rl
from rotorlib.convergence import StepStudy, step_study
from rotorlib.errors import InputError
from rotorlib.paper.rig import loading_condition
from rotorlib.regimes import Regime
from rotorlib.sweeps import sweep


@pytest.fixture(scope="module")
def study(rig):
    # 2,000 rev/min: synchronous (period-1); 6,000 rev/min: first-mode whip. Short records keep the test fast:
    # 48 discarded revolutions settle the synchronous orbit (its transient decays within ~50), 24 recorded are the
    # least the regime classifier takes.
    return step_study(loading_condition(rig, 1), [2000.0, 6000.0], steps=(32, 64, 128), reference_steps=256,
                      revolutions=24, discard=48)


def test_numbers_are_the_sweeps_own(rig, study):
    s = sweep(loading_condition(rig, 1), [2000.0, 6000.0], revolutions=24, discard=48, steps_per_rev=64,
              dofs=("x5", "y5"), cache=False, progress=False)
    np.testing.assert_array_equal(study.peak_to_peak[64][:, 0], s.peak_to_peak("x5"))
    np.testing.assert_array_equal(study.peak_to_peak[64][:, 1], s.peak_to_peak("y5"))
    assert [r.category for r in s.regimes()] == study.categories(64)
    assert [r.sub_hz for r in s.regimes()] == [r.sub_hz for r in study.regimes[64]]
    np.testing.assert_array_equal(study.newton_mean[64], s.newton_mean)


def test_synchronous_peak_to_peak_converges_at_second_order(study):
    # Against a 256-step reference a pure h^2 error would give ratios 4.2 (32/64) and 5.0 (64/128); higher-order
    # terms at 32 steps lower the first (measured 3.5 and 4.5, orders 1.8 and 2.2). Asked: observed orders in
    # (1.5, 2.5), which a first-order scheme (1) or a comparison of mismatched samples (no decrease) fails.
    e = np.array([study.pp_error(n)[0] for n in (32, 64, 128)])
    orders = np.log2(e[:-1] / e[1:])
    assert np.all((1.5 < orders) & (orders < 2.5)), orders
    assert study.categories(128)[0] == "synchronous" and study.kinds(128)[0] == "period-1"
    assert np.isnan(study.sub_hz_error(128)[0])  # no subsynchronous line to compare


def test_whip_frequency_and_category_do_not_depend_on_the_step(study):
    # 6,000 rev/min, first loading condition: the whip line sits near fn1 = 28.6 Hz at every step count; its
    # frequency moves by far less than the spectral resolution fr/24 = 4.2 Hz (measured 1.2e-3 of it at 32 steps,
    # 6e-5 at 128): 1 % of a bin is asked
    assert all(st == "fn1" for st in (*(study.categories(n)[1] for n in study.steps), study.categories(256)[1]))
    assert np.all(study.same_category(128))
    for n in study.steps:
        assert study.sub_hz_error(n)[1] / study.resolution_hz[1] < 0.01
    assert abs(study.regimes[256][1].sub_hz - 28.6) < 0.1 * 28.6
    w = study.worst(128)
    assert w["categories_differing"] == 0 and w["sub_hz_bins"] < 0.01 and w["pp"] < 0.01


def _regime(category_kind: str, sub_hz: float | None, amp: float | None) -> Regime:
    feats = {"sync": ("fr",), "whip": ("fn1", "fr")}[category_kind]
    kind = "period-1" if category_kind == "sync" else "quasi-periodic"
    return Regime(kind, 1 if kind == "period-1" else None, sub_hz, amp, None, [], feats)


def test_comparisons_on_a_hand_made_study():
    # three speeds: synchronous, whip, and one that failed (None) at the compared step count
    regs = {64: [_regime("sync", None, None), _regime("whip", 28.0, 1.1), None],
            128: [_regime("sync", None, None), _regime("whip", 28.5, 1.0), _regime("whip", 27.0, 2.0)]}
    pp = {64: np.array([[1.0, 2.0], [3.0, 3.0], [np.nan, np.nan]]), 128: np.array([[1.0, 1.6], [3.0, 2.0], [1.0, 1.0]])}
    newton = {64: np.array([3.0, 2.5, np.nan]), 128: np.array([2.0, 2.0, 2.0])}
    st = StepStudy(np.array([1200.0, 6000.0, 9000.0]), (64,), 128, 100, 200, ("x5", "y5"), pp, regs, newton,
                   {64: {9000.0: "contact"}, 128: {}})
    np.testing.assert_allclose(st.pp_error(64)[:2], [0.25, 0.5])  # the larger of x and y
    assert np.isnan(st.pp_error(64)[2])
    np.testing.assert_allclose(st.sub_hz_error(64), [np.nan, 0.5, np.nan])
    np.testing.assert_allclose(st.sub_amplitude_error(64), [np.nan, 0.1, np.nan])
    assert st.same_category(64).tolist() == [True, True, False]
    np.testing.assert_allclose(st.resolution_hz, [0.2, 1.0, 1.5])
    w = st.worst(64)
    assert w["pp"] == 0.5 and w["sub_hz_bins"] == 0.5 and w["categories_differing"] == 1 and w["newton_mean"] == 3.0
    w = st.worst(64, mask=[True, False, False])
    assert w["pp"] == 0.25 and np.isnan(w["sub_hz"]) and w["categories_differing"] == 0
    text = st.format_table(clearance=1.0)
    assert "failed" in text and "ref" in text and len(text.splitlines()) == 1 + 3 * 2
    with pytest.raises(InputError, match="steps = 32 was not run"):
        st.pp_error(32)


@pytest.mark.parametrize(
    "kwargs, text",
    [
        ({"steps": (64, 128), "reference_steps": 128}, "larger than every compared step count"),
        ({"steps": (), "reference_steps": 128}, "steps is empty"),
        ({"steps": (64, 64), "reference_steps": 128}, "repeats a step count"),
    ],
)
def test_bad_inputs_are_refused(rig, kwargs, text):
    with pytest.raises(InputError, match=text):
        step_study(rig, [3000.0], revolutions=24, discard=0, **kwargs)


def test_needs_a_journal():
    with pytest.raises(InputError, match="journal bearing"):
        step_study(rl.load_rotor("data/case1_friswell.toml"), [3000.0], steps=(32,), reference_steps=64)
