"""Tests of rotorlib.regimes on synthetic orbits whose motion kind is known by construction.

Orbits are sampled at N = 128 samples per revolution over R = 100 or 200 revolutions, sample 0 at
shaft angle 0, as the time integrator delivers them. Seeds are fixed.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.interpolate import CubicSpline

from rotorlib.errors import InputError
from rotorlib.regime_tables import Onset, RegimeRow, format_regime_table, onset_speeds, regime_table
from rotorlib.regimes import Regime, classify, poincare_period, whirl_or_whip

N = 128
FR = 50.0  # Hz, 3000 rev/min


def angle(revs: int) -> np.ndarray:
    """Shaft angle at each sample (rad)."""
    return 2 * np.pi * np.arange(N * revs) / N


def period1(revs):
    th = angle(revs)
    return np.cos(th) + 0.1 * np.cos(2 * th + 0.3), np.sin(th) + 0.05 * np.sin(2 * th)


def period2(revs):
    th = angle(revs)
    return np.cos(th) + 0.3 * np.cos(0.5 * th + 0.2), np.sin(th) + 0.3 * np.sin(0.5 * th + 0.2)


def quasi(revs):
    th = angle(revs)
    s = 0.4377  # incommensurate with 1 (no period up to n_max)
    return np.cos(th) + 0.3 * np.cos(s * th + 0.2), np.sin(th) + 0.3 * np.sin(s * th + 0.2)


def logistic(revs):
    """Once-per-revolution values follow the logistic map at r = 3.9, cubic-spline interpolated."""
    z = np.empty(revs + 3)
    z[0] = 0.3
    for i in range(revs + 2):
        z[i + 1] = 3.9 * z[i] * (1 - z[i])
    spline = CubicSpline(np.arange(revs + 3) - 1.0, z - z.mean())
    th = angle(revs)
    u = th / (2 * np.pi)  # revolutions
    return np.cos(th) + 0.5 * spline(u), np.sin(th) + 0.5 * spline(u - 0.25)


def lorenz(revs):
    """Lorenz (10, 28, 8/3) x and y, 0.25 time units per 'revolution', first 2000 samples cut."""

    def rhs(_t, u):
        return [10 * (u[1] - u[0]), u[0] * (28 - u[2]) - u[1], u[0] * u[1] - 8 / 3 * u[2]]

    t = np.arange(N * revs + 2000) * 0.25 / N
    sol = solve_ivp(rhs, (0, t[-1]), [1.0, 1.0, 1.0], t_eval=t, rtol=1e-10, atol=1e-10)
    return sol.y[0][2000:], sol.y[1][2000:]


CASES = {
    "period-1": period1,
    "period-2": period2,
    "quasi-periodic": quasi,
    "logistic": logistic,
    "lorenz": lorenz,
}
EXPECTED = {
    "period-1": ("period-1", 1),
    "period-2": ("period-n", 2),
    "quasi-periodic": ("quasi-periodic", None),
    "logistic": ("chaotic", None),
    "lorenz": ("chaotic", None),
}


@pytest.mark.parametrize("revs", [100, 200])
@pytest.mark.parametrize("case", sorted(CASES))
def test_classify_synthetic_orbits(case, revs):
    x, y = CASES[case](revs)
    r = classify(x, y, N, FR)
    assert (r.kind, r.period) == EXPECTED[case]
    # margins of the statistics from their thresholds, so that a verdict is not a near miss:
    spread = r.stats["poincare_spread"]
    bb = r.stats["broadband_fraction"]
    if r.period is not None:  # exact periodicity: spread at round-off, > 10 x tol for smaller n
        assert spread[r.period - 1] < 1e-10 and min(spread[: r.period - 1], default=1) > 2e-2
    else:
        assert min(spread) > 2e-2
        if r.kind == "quasi-periodic":  # two tones: Hann leakage only, ~1e-5
            assert bb < 1e-4
        else:  # chaotic: well above the 1e-3 threshold
            assert bb > 1e-2


@pytest.mark.parametrize("case", sorted(CASES))
def test_tiny_noise_does_not_flip_the_verdict(case):
    # Noise of 1e-6 of the orbit size moves the Poincaré points by ~4e-6 (4 sigma) of it, far below
    # the 2e-3 tolerance, and adds ~1e-12 to the broadband fraction: the kind must not change.
    x, y = CASES[case](100)
    size = max(np.ptp(x), np.ptp(y))
    for seed in range(3):
        rng = np.random.default_rng(seed)
        nx = x + 1e-6 * size * rng.standard_normal(x.size)
        ny = y + 1e-6 * size * rng.standard_normal(y.size)
        r = classify(nx, ny, N, FR)
        assert (r.kind, r.period) == EXPECTED[case]


def test_transient_residue_is_not_taken_for_motion():
    # A free vibration at 27.5 Hz decaying from 1e-3 of the orbit over the record: Poincaré spread
    # ~5e-4 < 2e-3, so period-1, and its line (if named at all) is left out of the features.
    th = angle(100)
    x = np.cos(th) + 1e-3 * np.exp(-th / (2 * np.pi * 20)) * np.cos(0.55 * th)
    r = classify(x, np.sin(th), N, FR, fn1_hz=28.6)
    assert r.kind == "period-1" and r.features == ("fr",) and r.sub_hz is None
    assert r.category == "synchronous"
    # ... while the same component kept at 10 % is motion: quasi-periodic with fn1
    x = np.cos(th) + 0.1 * np.cos(0.55 * th)
    r = classify(x, np.sin(th), N, FR, fn1_hz=28.6)
    assert r.kind == "quasi-periodic" and r.features == ("fn1", "fr") and r.category == "fn1"
    assert r.sub_ratio == pytest.approx(0.55, abs=1e-6)


def test_whip_regime_components_and_sub_frequency():
    # Quasi-periodic whip at fr = 100 Hz, fn1 = 27.3 Hz with combination tones: all named, sub = fn1
    # to 1e-4 of a bin (isolated-line refinement), category fn1.
    fr, fn1, revs = 100.0, 27.3, 100
    t = np.arange(N * revs) / (N * fr)

    def tone(a, f, p=0.0):
        return a * np.cos(2 * np.pi * f * t + p)

    x = (
        tone(1, fr)
        + tone(2, fn1, 1)
        + tone(0.1, fr - fn1)
        + tone(0.05, 2 * fn1)
        + tone(0.04, fr - 2 * fn1)
    )
    y = tone(1, fr, -np.pi / 2) + tone(2, fn1, 1 - np.pi / 2) + tone(0.03, fr + fn1)
    r = classify(x, y, N, fr, fn1_hz=28.6)
    assert r.kind == "quasi-periodic"
    assert r.features == tuple(sorted(["fr", "fn1", "fr-fn1", "2fn1", "fr-2fn1", "fr+fn1"]))
    assert abs(r.sub_hz - fn1) < 1e-4 * fr / revs
    assert r.sub_amplitude == pytest.approx(2.0, rel=1e-4)
    assert r.fn1_hz == r.sub_hz and r.fn2_hz is None


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (
            lambda: classify(np.zeros(N * 20), np.zeros(N * 20), N, FR),
            r"20 revolutions.*at least 3 n_max = 24",
        ),
        (
            lambda: classify(np.zeros(N * 30), np.zeros(N * 31), N, FR),
            r"x has 3840 samples but y has 3968",
        ),
        (lambda: classify(np.r_[np.zeros(N * 30), np.nan], None, N, FR), r"x\[3840\] = nan"),
        (
            lambda: classify(np.zeros(N * 30), None, 3, FR),
            r"samples_per_rev = 3: allowed: an integer >= 4",
        ),
        (lambda: classify(np.zeros(N * 30), None, N, -1.0), r"fr = -1.0"),
        (lambda: classify(np.zeros((2, N * 30)), None, N, FR), r"real 1-D array"),
    ],
)
def test_classify_input_errors(call, match):
    with pytest.raises(InputError, match=match):
        call()


def test_unnamed_subharmonic_is_still_the_sub_frequency():
    # Period-4 at fr = 100 Hz: fr / 4 = 25 Hz lies outside the fn1 band of fn1_hz = 60 Hz (30..90
    # Hz), so it has no name and no mode feature (category "other"), but it is the sub frequency.
    th = angle(100)
    r = classify(np.cos(th) + 0.3 * np.cos(th / 4), np.sin(th), N, 100.0, fn1_hz=60.0)
    assert (r.kind, r.period) == ("period-n", 4)
    assert r.features == ("fr",) and r.category == "other"
    assert r.sub_hz == pytest.approx(25.0, abs=1e-6) and r.sub_ratio == pytest.approx(
        0.25, abs=1e-8
    )


def test_constant_signal_is_period1_with_no_component():
    r = classify(np.full(N * 30, 1e-5), np.full(N * 30, -2e-5), N, FR)
    assert r.kind == "period-1" and r.components == [] and r.features == ()


def test_poincare_period_catches_slow_drift():
    # Successive points 1e-4 apart (below tolerance), but 100 of them drift by 1e-2 of the scale:
    # distances to the class mean see the drift, so no period.
    pts = np.c_[np.linspace(0, 1e-2, 100), np.zeros(100)]
    n, spread = poincare_period(pts, n_max=4, tol=2e-3, scale=1.0)
    assert n is None and spread[0] == pytest.approx(5e-3)
    pts3 = np.tile([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]], (10, 1))
    assert poincare_period(pts3, n_max=8)[0] == 3


# -----------------------------------------------------------------------------------------
# whirl/whip
def test_whirl_tracks_speed_whip_locks():
    fn1 = 28.6
    rpm = np.arange(2000.0, 3000.0, 25.0)
    assert whirl_or_whip(rpm, 0.46 * rpm / 60, fn1) == ["whirl"] * rpm.size
    rpm = np.arange(3500.0, 5000.0, 25.0)
    # 27 Hz at 3500 rev/min is 0.46 fr, inside the whirl band: only the slope tells it is locked
    assert whirl_or_whip(rpm, np.full(rpm.size, 27.0), fn1) == ["whip"] * rpm.size
    # ... and a frequency at 0.46 fr near fn1 (3600-3800 rev/min) is whirl when it keeps tracking
    rpm = np.arange(3000.0, 3800.0, 25.0)
    assert whirl_or_whip(rpm, 0.46 * rpm / 60, fn1) == ["whirl"] * rpm.size


def test_whirl_turning_into_whip_within_one_run():
    # sub = 0.47 fr until it reaches 27 Hz, then locked at 27 Hz (plus a tiny jitter). Speeds away
    # from the knee (> halfwidth = 2 steps) must get their label; the knee itself may go either way.
    fn1 = 28.6
    rpm = np.arange(2800.0, 4200.0, 20.0)
    sub = np.minimum(0.47 * rpm / 60, 27.0) + 1e-3 * np.random.default_rng(0).standard_normal(
        rpm.size
    )
    labels = whirl_or_whip(rpm, sub, fn1)
    knee = 27.0 / 0.47 * 60
    for s, lab in zip(rpm, labels, strict=True):
        if s < knee - 2.5 * 20:
            assert lab == "whirl", s
        elif s > knee + 2.5 * 20:
            assert lab == "whip", s


def test_whirl_or_whip_isolated_and_stable_speeds():
    fn1 = 28.6
    rpm = [2800.0, 3000.0, 3200.0, 6000.0]
    sub = [0.45 * 2800 / 60, None, np.nan, 28.0]  # isolated whirl, two stable speeds, isolated whip
    assert whirl_or_whip(rpm, sub, fn1) == ["whirl", None, None, "whip"]
    # an isolated sub frequency neither near fn1 nor in the whirl band: None
    assert whirl_or_whip([6000.0], [60.0], fn1) == [None]
    with pytest.raises(InputError, match=r"speeds_rpm\[1\] = 2000.0 <= speeds_rpm\[0\] = 3000.0"):
        whirl_or_whip([3000.0, 2000.0], [None, None], fn1)
    with pytest.raises(InputError, match="2 sub_hz values for 3 speeds"):
        whirl_or_whip([1.0, 2.0, 3.0], [None, None], fn1)


# ----------------------------------------------------------------------------------------- table
def reg(kind, features):
    period = {"period-1": 1, "period-n": 2}.get(kind)
    return Regime(kind, period, None, None, None, [], tuple(sorted(features)))


SYNC = reg("period-1", ["fr", "2fr"])
WHIRL = reg("quasi-periodic", ["fr", "fn1", "2fr"])
WHIP = reg("quasi-periodic", ["fr", "fn1", "fr-fn1", "2fn1"])
WHIP2 = reg("period-n", ["fr", "fn1", "fr+fn1"])
BOTH = reg("quasi-periodic", ["fr", "fn1", "fn2", "fn2-fn1"])
SECOND = reg("quasi-periodic", ["fr", "fn2"])
CHAOS = reg("chaotic", ["fr"])


def sweep():
    speeds = np.arange(2600.0, 3900.0, 100.0)  # 13 speeds, step 100
    regimes = [SYNC, SYNC, WHIRL, WHIP, WHIP2, SYNC, SYNC, SECOND, BOTH, BOTH, CHAOS, SYNC, SYNC]
    return speeds, regimes


def test_regime_table_rows():
    speeds, regimes = sweep()
    rows = regime_table(speeds, regimes)
    expected = [
        (2600, 2700, "synchronous", ("period-1",), ("fr", "2fr"), 2),
        (
            2800,
            3000,
            "fn1",
            ("period-n", "quasi-periodic"),
            ("fr", "fn1", "2fr", "2fn1", "fr+fn1", "fr-fn1"),
            3,
        ),
        (3100, 3200, "synchronous", ("period-1",), ("fr", "2fr"), 2),
        (3300, 3300, "fn2", ("quasi-periodic",), ("fr", "fn2"), 1),
        (3400, 3500, "fn1+fn2", ("quasi-periodic",), ("fr", "fn1", "fn2", "fn2-fn1"), 2),
        (3600, 3600, "other", ("chaotic",), ("fr",), 1),
        (3700, 3800, "synchronous", ("period-1",), ("fr", "2fr"), 2),
    ]
    assert [
        (r.speed_from, r.speed_to, r.category, r.kinds, r.features, r.n_speeds) for r in rows
    ] == expected
    assert all(r.step_rpm == 100.0 for r in rows)
    assert sum(r.n_speeds for r in rows) == len(speeds)


def test_format_regime_table_text():
    speeds, regimes = sweep()
    text = format_regime_table(regime_table(speeds, regimes))
    assert text == "\n".join(
        [
            "speed (rev/min)  category     kinds                     frequency features",
            "2600 - 2700      synchronous  period-1                  fr, 2fr",
            "2800 - 3000      fn1          period-n, quasi-periodic  "
            "fr, fn1, 2fr, 2fn1, fr+fn1, fr-fn1",
            "3100 - 3200      synchronous  period-1                  fr, 2fr",
            "3300 - 3300      fn2          quasi-periodic            fr, fn2",
            "3400 - 3500      fn1+fn2      quasi-periodic            fr, fn1, fn2, fn2-fn1",
            "3600 - 3600      other        chaotic                   fr",
            "3700 - 3800      synchronous  period-1                  fr, 2fr",
            "ranges run from the first to the last computed speed; grid step 100 rev/min",
        ]
    )
    # speeds are rounded to integer rev/min and right-aligned
    rows = [
        RegimeRow(599.6, 2725.4, "synchronous", ("period-1",), ("fr",), 3, 10.0),
        RegimeRow(2730.0, 3250.0, "fn1", ("quasi-periodic",), ("fr", "fn1"), 3, 10.0),
    ]
    lines = format_regime_table(rows).splitlines()
    assert lines[1].startswith(" 600 - 2725  ") and lines[2].startswith("2730 - 3250  ")


def test_onset_speeds():
    speeds, regimes = sweep()
    onsets = onset_speeds(speeds, regimes)
    assert [o.speed_rpm for o in onsets] == [2800.0, 3100.0, 3300.0, 3400.0, 3600.0, 3700.0]
    assert onsets[0] == Onset(2800.0, 2700.0, "synchronous", "fn1")
    assert onset_speeds(speeds[:2], regimes[:2]) == []
    with pytest.raises(InputError, match="12 regimes for 13 speeds"):
        onset_speeds(speeds, regimes[:-1])


def test_classified_sweep_end_to_end():
    # A sweep 2600..3200 rev/min, step 50: synchronous, then whirl at 0.46 fr, then whip locked at
    # 27.4 Hz. classify -> regime_table -> whirl_or_whip must recover the three ranges.
    speeds = np.arange(2600.0, 3250.0, 50.0)
    regimes = []
    for s in speeds:
        fr = s / 60
        th = angle(100)
        x, y = np.cos(th), np.sin(th)
        if s >= 2800:
            sub = 0.46 * fr if s < 3000 else 27.4
            x = x + 0.5 * np.cos(sub / fr * th)
            y = y + 0.5 * np.sin(sub / fr * th)
        regimes.append(classify(x, y, N, fr, fn1_hz=28.6))
    rows = regime_table(speeds, regimes)
    assert [(r.speed_from, r.speed_to, r.category) for r in rows] == [
        (2600.0, 2750.0, "synchronous"),
        (2800.0, 3200.0, "fn1"),
    ]
    assert onset_speeds(speeds, regimes)[0].speed_rpm == 2800.0
    labels = whirl_or_whip(speeds, [r.sub_hz for r in regimes], 28.6)
    # the frequency jumps from 0.46 fr = 22.6 Hz to 27.4 Hz between 2950 and 3000: one-sided fits
    # put the change exactly there
    assert labels == [None] * 4 + ["whirl"] * 4 + ["whip"] * 5
