"""Reproduction of the paper's Sect. 4 (issue #5): the acceptance items, on regime tables of real sweeps.

The rig (``data/rig.toml``) is swept under both loading conditions over 600-16,000 rev/min every 100 rev/min
with the paper's 200 discarded + 100 recorded revolutions of 128 steps: the notebooks 05 and 06 run the same at
50 rev/min (and 200 in CI's QUICK mode); 100 rev/min keeps this file to seconds while every boundary stays within
one step. The paper's values come from ``rotorlib.paper.data``; the tolerances are the issue's, and each test says
why it is the tolerance it is. The sweeps run uncached, so that the tests exercise the code, not a stored result.

What "ours" is where it differs from the paper (notebook 05 explains it): the whirl at 2,800 rev/min is exactly
period-2 here (locked at fr/2), the paper calls it quasi-periodic "similar to period-two". The tests assert our
verdict.
"""

from __future__ import annotations

import numpy as np
import pytest

from rotorlib import sweep
from rotorlib.landmarks import landmarks
from rotorlib.paper import loading_condition
from rotorlib.paper.comparison import agreement
from rotorlib.paper.data import paper_value, table5
from rotorlib.response import unbalance_response

SPEEDS = np.arange(600, 16000 + 1, 100)
STEP = 100.0  # rev/min: every boundary below is a computed speed, within one step of the true change
DISCARD, RECORD = 200, 100



def _run(rig, lc):
    sw = sweep(loading_condition(rig, lc), SPEEDS, revolutions=RECORD, discard=DISCARD, cache=False, progress=False)
    assert sw.ok.all(), sw.errors
    regs = sw.regimes()
    return sw, regs, landmarks(sw.speeds_rpm, regs)


@pytest.fixture(scope="module")
def lc1(rig):
    return _run(rig, 1)


@pytest.fixture(scope="module")
def lc2(rig):
    return _run(rig, 2)


def rel(ours, ref):
    return abs(ours / ref - 1)


def fn1_rows(lc):
    return [r for r in table5(lc, "simulation") if r["category"] == "fn1"]


# ------------------------------------------------------------------------------------------ Fig. 10
def test_fig10_linear_peaks(rig):
    """The linear peaks within 5 % of the paper's 1,750 and 6,350 rev/min ("about", read off a figure).

    Fig. 10 shows both conditions; the paper's pair is read as condition 1's first peak (the mode each
    in-phase unbalance excites strongly) and condition 2's second. 5 %: the paper's "about", and the rig's
    inferred shaft lengths (tuned to fn1 and fn2, not to these peaks).
    """
    speeds = np.arange(0.0, 10001.0, 10.0)
    p1 = unbalance_response(loading_condition(rig, 1), speeds, ["y4"]).peak_speeds("y4")
    p2 = unbalance_response(loading_condition(rig, 2), speeds, ["y4"]).peak_speeds("y4")
    assert rel(p1[0], paper_value("rig_linear", "first_amplitude_peak")) <= 0.05
    assert rel(p2[-1], paper_value("rig_linear", "second_amplitude_peak")) <= 0.05


# ------------------------------------------------------------------------------ first loading condition
def test_lc1_whirl_onset(lc1):
    """Subsynchronous (fn1) whirl starts within 10 % of Table 5's 2,730 rev/min.

    10 %: the issue's tolerance; the model's geometry is inferred and the onset moves with fn1 and the film.
    """
    _, _, lm = lc1
    assert rel(lm.whirl_onset_rpm, fn1_rows(1)[0]["speed_from_rpm"]) <= 0.10


def test_lc1_synchronous_window_follows_the_whirl(lc1):
    """Between the whirl and the whip lies a synchronous window (Table 5: 3,250-4,720 rev/min).

    It must be wider than one grid step (a real window, not one speed) and end before the whip.
    """
    _, _, lm = lc1
    window = max((w for w in lm.synchronous_after_whirl if w[1] < lm.whip_onset_rpm), key=lambda w: w[1] - w[0])
    assert window[1] - window[0] > STEP


def test_lc1_whip_onset_frequency_and_persistence(lc1):
    """Whip starts within 10 % of 4,720 rev/min, at a frequency within 5 % of fn1, and persists to 15,000.

    5 % on the frequency: the whip locks near, not at, the first natural frequency (the film stiffens the
    journal support; the paper: "close to the first critical speed"). Persisting: the last fn1 range runs to
    the end of the sweep (16,000 rev/min, beyond Table 5's 15,000).
    """
    sw, _, lm = lc1
    last = fn1_rows(1)[-1]
    assert lm.whip_range is not None  # the last fn1 range reaches the last swept speed
    assert rel(lm.whip_onset_rpm, last["speed_from_rpm"]) <= 0.10
    assert rel(lm.whip_hz, sw.fn_ref_hz[0]) <= 0.05
    assert lm.whip_range[1] == sw.speeds_rpm[-1] >= last["speed_to_rpm"]


def test_lc1_poincare_classification_at_the_constant_speeds(rig):
    """2,800, 4,400, 6,000 rev/min: period-2, period-1, quasi-periodic (ours; the paper: quasi, period-1, quasi).

    Run as in notebook 05: the paper's start and transient, 400 recorded revolutions (100 do not resolve the
    whip's dense combination lines, and the broadband statistic then sits at the chaotic threshold). At 2,800
    the whirl is locked at fr/2 to the spectrum's refinement accuracy (1e-6 of fr), the mark of period-2.
    """
    speeds = [paper_value("lc1_sim", f"constant_speed_{k}") for k in (1, 2, 3)]
    assert speeds == [2800, 4400, 6000]
    pts = sweep(loading_condition(rig, 1), speeds, revolutions=400, discard=DISCARD, cache=False, progress=False)
    r28, r44, r60 = pts.regimes()
    assert (r28.kind, r28.period, r28.category) == ("period-n", 2, "fn1")
    assert r28.sub_ratio == pytest.approx(0.5, abs=1e-6)
    assert (r44.kind, r44.category) == ("period-1", "synchronous")
    assert (r60.kind, r60.category) == ("quasi-periodic", "fn1")


def test_lc1_agreement_with_the_paper(lc1):
    """Our LC1 regime table agrees with Table 5's simulation over >= 80 % of the compared speeds.

    The lead measured 0.976 at this resolution; 0.8 leaves room for grid-step boundaries and the slow
    transients ('other' speeds) next to stability boundaries, and fails if a regime goes missing.
    """
    sw, regs, _ = lc1
    assert agreement(sw.regime_table(regimes=regs), table5(1, "simulation")).score >= 0.8


# ----------------------------------------------------------------------------- second loading condition
def test_lc2_whirl_onset(lc2):
    """First-mode whirl starts within 10 % of Table 5's 2,890 rev/min (the issue's tolerance)."""
    _, _, lm = lc2
    assert rel(lm.whirl_onset_rpm, fn1_rows(2)[0]["speed_from_rpm"]) <= 0.10


def test_lc2_long_synchronous_region(lc2):
    """A long synchronous region follows the first instability (Table 5: 4,300-9,280 rev/min).

    "Long": at least half the paper's length (ours is over 90 % of it), above the whirl onset; the paper's is
    its longest synchronous row above its own whirl onset.
    """
    _, _, lm = lc2
    onset = fn1_rows(2)[0]["speed_from_rpm"]
    ref = max((r for r in table5(2, "simulation") if r["synchronous"] and r["speed_from_rpm"] >= onset),
              key=lambda r: r["speed_to_rpm"] - r["speed_from_rpm"])
    lo, hi = lm.longest_synchronous_after_whirl
    assert hi - lo >= 0.5 * (ref["speed_to_rpm"] - ref["speed_from_rpm"])


def test_lc2_fn2_at_high_speed(lc2):
    """fn2 appears at high speed: from within 10 % of Table 5's 11,700 rev/min, and again from 14,100 up.

    Counted with the paper's 200 discarded revolutions: notebook 06 shows that much of this fn2 is a slow
    transient that a longer run lets decay, so the test pins the transient length with the speeds.
    """
    _, _, lm = lc2
    sync = lm.longest_synchronous_after_whirl
    high = [r for r in lm.fn2_ranges if r[0] > sync[1]]
    first_fn2 = next(r for r in table5(2, "simulation") if "fn2" in r["category"])
    assert high and rel(high[0][0], first_fn2["speed_from_rpm"]) <= 0.10
    assert any(b >= paper_value("lc2_sim", "fn2_sharp_increase") for _, b in high)
