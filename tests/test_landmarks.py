"""Landmarks of a sweep on hand-made regime sequences whose answer is known exactly; regime-table ranges; peaks.

The regimes are built directly (category from kind and features), so the landmark tests are exact: no tolerance.
The same rules read off per-speed categories (a regime atlas's: the checks of the former
``tests/test_atlas_onsets.py`` on category sequences shaped like the paper's two loading conditions, Table 5, and
their corner cases) must give the same landmarks as the regimes, less the whip frequency.
The response-peak tests use closed-form response curves whose peaks are known.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from rotorlib.errors import InputError
from rotorlib.examples import example_sweep
from rotorlib.landmarks import features_over, involving, landmarks, response_peaks, speed_ranges, unstable_ranges
from rotorlib.regime_tables import RegimeRow
from rotorlib.regimes import Regime


def reg(*features, fn1=None):
    """A regime with these features: period-1 if they are harmonics of fr only, else quasi-periodic."""
    periodic = all(f.endswith("fr") and "fn" not in f for f in features)
    return Regime("period-1" if periodic else "quasi-periodic", 1 if periodic else None, fn1, None, None, [],
                  tuple(features), fn1_hz=fn1)


SYNC = reg("fr", "2fr")
OTHER = Regime("quasi-periodic", None, None, None, None, [], ("fr", "2fr"))  # not period-1, no mode line
WHIRL = reg("fr", "fn1", fn1=23.0)
BOTH = reg("fr", "fn1", "fn2", "fn2-fn1", fn1=28.0)
FN2 = reg("fr", "fn2", "fr-fn2")


def test_involving_follows_the_category():
    assert OTHER.category == "other" and BOTH.category == "fn1+fn2" and FN2.category == "fn2"
    def row(r):
        return involving(r, "fn1"), involving(r, "fn2"), involving(r, "synchronous")

    assert row(SYNC) == (False, False, True)
    assert row(OTHER) == (False, False, False)  # a slow transient residue is neither stable nor a mode
    assert row(WHIRL) == (True, False, False)
    assert row(BOTH) == (True, True, False)
    assert row(FN2) == (False, True, False)
    assert row(None) == (False, False, False)  # a failed speed
    with pytest.raises(InputError, match="allowed: one of fn1, fn2, synchronous"):
        involving(SYNC, "whip")


def test_ranges_end_at_computed_speeds_and_failed_speeds_break_them():
    s = [1000, 1100, 1200, 1300, 1400]
    assert speed_ranges(s, [True, True, False, True, True]) == [(1000.0, 1100.0), (1300.0, 1400.0)]
    assert speed_ranges(s, [False] * 5) == []
    lm = landmarks(s, [WHIRL, WHIRL, None, WHIRL, WHIRL])
    assert lm.fn1_ranges == [(1000.0, 1100.0), (1300.0, 1400.0)]
    # the persisting whip is the run after the failed speed; the speed below it is the last computed one
    assert (lm.whip_range, lm.whip_previous_rpm, lm.whip_speeds) == ((1300.0, 1400.0), 1100.0, 2)
    with pytest.raises(InputError, match="one per speed"):
        speed_ranges(s, [True])
    with pytest.raises(InputError, match="strictly increasing"):
        speed_ranges([2, 1], [True, True])


def test_landmarks_of_the_first_loading_condition_pattern():
    # synchronous, whirl, synchronous window (with a transient residue in it), whip to the end with fn2 once
    s = [2600, 2700, 2800, 2900, 3000, 3100, 3200, 3300, 3400]
    regs = [SYNC, WHIRL, WHIRL, SYNC, OTHER, SYNC, reg("fr", "fn1", fn1=27.0), BOTH, reg("fr", "fn1", fn1=29.0)]
    lm = landmarks(s, regs)
    assert lm.whirl_onset_rpm == 2700 and lm.whirl_range == (2700, 2800) and lm.whirl_previous_rpm == 2600
    assert lm.synchronous_after_whirl == [(2900, 2900), (3100, 3100)]
    assert lm.whirl_end_rpm == 2800  # below the main window (the first of two equally long ones)
    assert lm.whip_onset_rpm == 3200 and lm.whip_range == (3200, 3400) and lm.whip_previous_rpm == 3100
    assert lm.first_whip_range == (3200, 3400) and lm.first_whip_previous_rpm == 3100  # the whip persists
    assert lm.whip_hz == 28.0  # median of 27, 28, 29: the observed fn1 line, also where fn2 is present
    assert lm.fn2_ranges == [(3300, 3300)]
    assert lm.last_speed_rpm == 3400


def test_no_whip_when_the_last_fn1_range_stops_before_the_end():
    s = [9000, 9100, 9200, 9300]
    lm = landmarks(s, [SYNC, WHIRL, WHIRL, FN2])
    assert lm.whip_range is None and lm.whip_onset_rpm is None and lm.whip_hz is None and lm.whip_speeds == 0
    assert lm.fn2_ranges == [(9300, 9300)] and lm.fn2_onset_rpm == 9300


def test_no_instability_at_all():
    lm = landmarks([1000, 2000], [SYNC, SYNC])
    assert lm.whirl_onset_rpm is None and lm.whirl_range is None and lm.whirl_previous_rpm is None
    assert lm.synchronous_after_whirl == [] and lm.longest_synchronous_after_whirl is None
    assert (lm.whirl_end_rpm, lm.first_whip_range, lm.first_whip_rpm, lm.fn2_onset_rpm) == (None,) * 4


def test_longest_synchronous_window_after_the_whirl():
    s = [1000, 1100, 1200, 1300, 1400, 1500, 1600, 1700]
    lm = landmarks(s, [SYNC, WHIRL, SYNC, WHIRL, SYNC, SYNC, SYNC, WHIRL])
    assert lm.synchronous_after_whirl == [(1200, 1200), (1400, 1600)]
    assert lm.longest_synchronous_after_whirl == (1400, 1600)


def test_features_over_filters_by_mode():
    s = [12000, 12100, 12200]
    regs = [BOTH, FN2, None]
    assert features_over(s, regs, (12000, 12200)) == ("fr", "fn1", "fn2", "fr-fn2", "fn2-fn1")
    assert features_over(s, regs, (12000, 12200), of="fn2") == ("fn2", "fr-fn2", "fn2-fn1")
    assert features_over(s, regs, (12000, 12200), of="fn1") == ("fn1", "fn2-fn1")
    assert features_over(s, regs, (12000, 12200), of="fn1+fn2") == ("fn2-fn1",)
    assert features_over(s, regs, (12150, 12200)) == ()  # only the failed speed
    with pytest.raises(InputError, match="allowed: None"):
        features_over(s, regs, (0, 1), of="fn3")


# ------------------------------------------------------------------------ whirl end, first and persisting whip
FEATURES = {
    "synchronous": ("fr", "2fr"),
    "fn1": ("fn1", "fr", "fr-fn1"),
    "fn1+fn2": ("fn1", "fn2", "fr"),
    "fn2": ("fn2", "fr"),
    "other": ("fr", "2fr"),
}


def by_category(cat: str, fn1: float | None = None) -> Regime:
    kind = "period-1" if cat == "synchronous" else "quasi-periodic"
    # the fn2 line of an fn1+fn2 speed is the strongest subsynchronous one: sub_hz is not the whip frequency there
    f2 = 90.0 if cat == "fn1+fn2" else None
    r = Regime(kind, 1 if kind == "period-1" else None, f2 or fn1, None, None, [], FEATURES[cat],
               fn1_hz=fn1 if "fn1" in cat else None, fn2_hz=f2)
    assert r.category == cat
    return r


def story(island: bool = False):
    """The paper's LC1 story on a 50 rev/min grid: whirl 2700-3200 with a synchronous gap, synchronous, whip from
    4700 (with an fn1+fn2 speed inside); ``island`` adds a whip island 4350-4400 inside the synchronous range."""
    speeds = np.arange(2500.0, 6001.0, 50.0)
    regs = []
    for s in speeds:
        if 2700 <= s <= 3200 and s not in (2800.0, 2850.0):
            regs.append(by_category("fn1", s / 120))
        elif s in (3250.0, 4600.0, 4650.0):
            regs.append(by_category("other"))  # a transient still decaying near a threshold
        elif island and 4350 <= s <= 4400:
            regs.append(by_category("fn1", 24.4))
        elif s >= 4700:
            regs.append(by_category("fn1+fn2" if s == 5500 else "fn1", 27.0 + s / 10000))
        else:
            regs.append(by_category("synchronous"))
    return speeds, regs


def test_paper_like_sequence():
    lm = landmarks(*story())
    # the short synchronous gap 2800-2850 ends the first fn1 range, not the whirl: the main window does
    assert (lm.whirl_onset_rpm, lm.whirl_previous_rpm, lm.whirl_range) == (2700.0, 2650.0, (2700.0, 2750.0))
    assert lm.longest_synchronous_after_whirl == (3300.0, 4550.0) and lm.whirl_end_rpm == 3200.0
    # "other" below the whip and an fn1+fn2 speed inside it neither start nor break the whip run
    assert (lm.first_whip_rpm, lm.first_whip_previous_rpm, lm.first_whip_end_rpm) == (4700.0, 4650.0, 6000.0)
    assert (lm.whip_onset_rpm, lm.whip_previous_rpm, lm.whip_speeds) == (4700.0, 4650.0, 27)
    assert lm.whip_hz == pytest.approx(np.median([27.0 + s / 10000 for s in np.arange(4700, 6001, 50)]))


def test_whip_island_below_the_persisting_whip():
    lm = landmarks(*story(island=True))
    assert (lm.first_whip_rpm, lm.first_whip_previous_rpm, lm.first_whip_end_rpm) == (4350.0, 4300.0, 4400.0)
    assert lm.whip_onset_rpm == 4700.0 and lm.whirl_end_rpm == 3200.0


def test_whip_must_persist_to_the_last_speed():
    speeds, regs = story()
    regs[-1] = by_category("synchronous")
    lm = landmarks(speeds, regs)
    assert lm.whip_onset_rpm is None and lm.whip_hz is None and lm.whip_speeds == 0
    assert (lm.whirl_onset_rpm, lm.first_whip_rpm, lm.first_whip_end_rpm) == (2700.0, 4700.0, 5950.0)


def test_the_paper_turning_points_from_table_5_rows():
    # Table 5, first loading condition (simulation), as computed speeds at both ends of each row, with a short
    # synchronous stretch 3260-3300 inside the whirl: whirl onset 2730, whip after the long window 4720
    ends = [(2720, "synchronous"), (2730, "fn1"), (3250, "fn1"), (3260, "synchronous"), (3300, "synchronous"),
            (3310, "fn1"), (3500, "fn1"), (3510, "synchronous"), (4710, "synchronous"), (4720, "fn1"), (9000, "fn1")]
    lm = landmarks([s for s, _ in ends], [by_category(c, 28.0 if c == "fn1" else None) for _, c in ends])
    assert (lm.whirl_onset_rpm, lm.whirl_end_rpm, lm.first_whip_rpm, lm.whip_onset_rpm) == (2730, 3500, 4720, 4720)
    assert lm.longest_synchronous_after_whirl == (3510, 4710)


def test_dying_transients_count_as_other():
    speeds, regs = story(island=True)
    transient = (speeds >= 4350) & (speeds <= 4400)  # the island dies away: a transient
    lm = landmarks(speeds, regs, transient)
    assert lm.first_whip_rpm == 4700.0 and (4350.0, 4400.0) not in lm.fn1_ranges
    assert lm.longest_synchronous_after_whirl == (3300.0, 4300.0)  # the flagged speeds are not synchronous either
    # a flagged synchronous speed stays synchronous; the decay ratio at its threshold counts as sustained
    assert landmarks(speeds, regs, speeds == 4000.0) == landmarks(speeds, regs)
    from rotorlib.growth import DECAYING

    decay = np.full(speeds.size, DECAYING)
    assert landmarks(speeds, regs, decay < DECAYING).first_whip_rpm == 4350.0
    with pytest.raises(InputError, match="transient"):
        landmarks(speeds, regs, transient[:-1])
    with pytest.raises(InputError, match="one bool per speed"):
        landmarks(speeds, regs, decay)


def test_whip_frequency_needs_an_observed_fn1_line():
    # fn1 named through a combination (fr-fn1) but no fn1 line identified: no whip frequency
    blind = Regime("quasi-periodic", None, 40.0, None, None, [], ("fr", "fr-fn1"))
    lm = landmarks([1000.0, 2000.0], [SYNC, blind])
    assert lm.whip_range == (2000.0, 2000.0) and lm.whip_hz is None and lm.whip_speeds == 1


def test_onsets_of_each_mode_and_failed_speeds():
    s = [2600, 2700, 2800, 3300, 3400, 4600, 4700, 5700, 5800]
    cats = ["synchronous", "fn1", "fn1", "synchronous", "synchronous", "other", "fn1", "fn1+fn2", "fn1"]
    lm = landmarks(s, [by_category(c, 27.0) for c in cats])
    assert (lm.whirl_onset_rpm, lm.first_whip_rpm, lm.fn2_onset_rpm) == (2700, 4700, 5700)  # "other": no fn1 yet
    assert lm.first_whip_previous_rpm == 4600
    # failed speeds are not stable: the whirl onset is the first fn1 speed, the speed below it the last computed
    sync, fn1 = by_category("synchronous"), by_category("fn1", 27.0)
    lm = landmarks([1, 2, 3, 4, 5], [sync, None, fn1, None, fn1])
    assert (lm.whirl_onset_rpm, lm.whirl_previous_rpm) == (3, 1)
    lm = landmarks([1, 2, 3, 4, 5], [None, fn1, fn1, None, fn1])
    assert (lm.whirl_onset_rpm, lm.whirl_previous_rpm) == (2, None)  # no computed speed below: not bracketed
    lm = landmarks([1000.0], [None])
    assert lm.whirl_range is None and lm.whip_range is None and lm.fn1_ranges == [] and lm.last_speed_rpm == 1000


def test_landmarks_of_a_sweeps_regimes():
    sw = example_sweep(whip_from_rpm=4500)  # synchronous to 4000, whip at 28.5 Hz from 5000 rev/min
    lm = landmarks(sw.speeds_rpm, sw.regimes())
    assert (lm.whirl_onset_rpm, lm.whirl_previous_rpm, lm.whip_range) == (5000, 4000, (5000, 6000))
    assert lm.whip_hz == pytest.approx(28.5, abs=0.1)


def test_landmarks_refuse_bad_input():
    with pytest.raises(InputError, match="one per speed"):
        landmarks([1000.0, 2000.0], [WHIRL])
    with pytest.raises(InputError, match="strictly increasing"):
        landmarks([2000.0, 1000.0], [WHIRL, WHIRL])
    with pytest.raises(InputError, match=r"regimes\[1\] is 'whip': allowed: a Regime, a category \(synchronous, "):
        landmarks([1000.0, 2000.0], ["fn1", "whip"])
    with pytest.raises(InputError, match=r"regimes\[0\] is a int: allowed: a Regime, a category"):
        landmarks([1000.0], [3])
    with pytest.raises(InputError, match="involving: regime is 'Fn1'"):
        involving("Fn1", "fn1")


# ------------------------------------------------------------------------------- from categories (an atlas's)
S, F1, F2, B, O = "synchronous", "fn1", "fn2", "fn1+fn2", "other"


def test_categories_give_the_landmarks_of_the_regimes_but_the_whip_frequency():
    for speeds, regs in (story(), story(island=True), ([1, 2, 3, 4, 5], [SYNC, None, WHIRL, None, BOTH])):
        lm = landmarks(speeds, regs)
        cats = [None if r is None else r.category for r in regs]
        assert landmarks(speeds, cats) == dataclasses.replace(lm, whip_hz=None)
        assert landmarks(speeds, cats, np.asarray(speeds) == 3) == dataclasses.replace(
            landmarks(speeds, regs, np.asarray(speeds) == 3), whip_hz=None)
    # mixed: the whip frequency comes from the speeds given as regimes
    speeds, regs = story()
    mixed = [r.category if s < 5000 else r for s, r in zip(speeds, regs, strict=True)]
    assert landmarks(speeds, mixed).whip_hz == pytest.approx(
        np.median([r.fn1_hz for s, r in zip(speeds, regs, strict=True) if s >= 5000]))


def test_first_loading_condition_shape_from_categories():
    # Table 5, condition 1: synchronous, whirl 2730-3250, synchronous to 4720, whip to the end
    speeds = np.arange(2400, 5601, 200)  # 2400 .. 5600
    lm = landmarks(speeds, [S, S, F1, F1, S, S, S, S, S, S, S, O, F1, F1, F1, F1, F1])
    assert (lm.whirl_onset_rpm, lm.whirl_end_rpm, lm.longest_synchronous_after_whirl) == (2800, 3000, (3200, 4400))
    # "other" at 4600 is not whip; the whip persists to the last speed
    assert (lm.whip_onset_any_rpm, lm.whip_end_any_rpm) == (lm.first_whip_rpm, lm.first_whip_end_rpm) == (4800, 5600)
    assert lm.whip_range == (4800, 5600) and lm.fn2_onset_after_window_rpm is None and lm.whip_hz is None


def test_second_loading_condition_shape_from_categories():
    # condition 2: whirl with a synchronous island, a long synchronous range, fn1 whip, then fn2 and both
    speeds = np.arange(1000, 13001, 1000)
    lm = landmarks(speeds, [S, S, F1, S, B, S, S, S, S, F1, F2, B, F1])
    # the island at 4000 is shorter than the range 6000-9000: the whirl ends at 5000, the whip starts at 10000
    assert (lm.whirl_onset_rpm, lm.whirl_end_rpm, lm.longest_synchronous_after_whirl) == (3000, 5000, (6000, 9000))
    assert lm.whip_any_range == lm.first_whip_range == (10000, 10000)  # fn2 at 11000 ends its run
    # the second-mode onset is above the window; fn2 inside the whirl (5000) is the first fn2 line, not it
    assert (lm.fn2_onset_after_window_rpm, lm.fn2_onset_rpm) == (11000, 5000)


def test_whip_without_a_synchronous_window_and_other_corners():
    sp = [1000.0, 2000.0, 3000.0, 4000.0, 5000.0, 6000.0]
    # two synchronous runs of equal length: the first is the main one
    lm = landmarks(sp, [F1, S, S, F1, S, S])
    assert lm.longest_synchronous_after_whirl == (2000, 3000) and lm.whip_onset_any_rpm == 4000
    assert lm.whirl_end_rpm == 1000
    # no synchronous motion after the first instability: whirl and whip are one, from its first speed to the end
    # of its run ("other" ends it); the paper's reading has no first whip, no whirl end and no window
    lm = landmarks(sp, [S, F1, F1, O, F1, F2])
    assert lm.whip_any_range == lm.whirl_range == (2000, 3000) and lm.synchronous_after_whirl == []
    assert (lm.first_whip_range, lm.whirl_end_rpm, lm.fn2_onset_after_window_rpm) == (None, None, None)
    assert lm.fn2_onset_rpm == 6000
    # but synchronous speeds after it, however short, make a window: a whip above it, or none
    assert landmarks(sp, [S, F1, F1, S, O, F2]).whip_any_range is None
    # synchronous before the whirl does not count; nothing after the window
    assert landmarks(sp, [S, S, F1, S, S, S]).whip_onset_any_rpm is None
    # no instability at all (fn2 alone is not one)
    lm = landmarks(sp, [S, S, F2, S, S, O])
    assert (lm.whirl_range, lm.whip_any_range, lm.whip_onset_any_rpm, lm.whip_end_any_rpm) == (None,) * 4
    assert lm.fn2_onset_after_window_rpm is None
    # a whip island: the whip that starts above the main window ends where synchronous motion returns
    lm = landmarks(sp, [F1, S, S, F1, S, F1])
    assert (lm.whip_onset_any_rpm, lm.whip_end_any_rpm, lm.whip_range) == (4000, 4000, (6000, 6000))
    # a failed speed (None) ends the whip run, as it ends every range of a sweep
    lm = landmarks(sp, [F1, S, S, F1, None, B])
    assert (lm.whip_end_any_rpm, lm.whip_range) == (4000, (6000, 6000))
    # the whip from the first instability persists: it is the persisting whip too
    lm = landmarks(sp, [S, S, F1, B, F1, F1])
    assert lm.whip_any_range == lm.whip_range == (3000, 6000)
    assert landmarks(sp, [None] * 6).whip_any_range is None


# -------------------------------------------------------------------------------------- regime-table ranges
def test_unstable_ranges_merge_neighbouring_unstable_rows():
    def rr(a, b, cat):
        return RegimeRow(float(a), float(b), cat, (), (), 1, 100.0)

    rows = [rr(600, 2600, "synchronous"), rr(2700, 3100, "fn1"), rr(3200, 3200, "fn1+fn2"),
            rr(3300, 4500, "synchronous"), rr(4600, 4600, "other"), rr(4700, 5000, "fn1"), rr(5100, 5200, "failed"),
            rr(5300, 6000, "fn1")]
    assert unstable_ranges(rows) == [(2700.0, 3200.0, ("fn1", "fn1+fn2")), (4600.0, 5000.0, ("other", "fn1")),
                                     (5300.0, 6000.0, ("fn1",))]
    paper = [{"speed_from_rpm": 600, "speed_to_rpm": 2730, "category": "synchronous"},
             {"speed_from_rpm": 2730, "speed_to_rpm": 3250, "category": "fn1"}]
    assert unstable_ranges(paper) == [(2730.0, 3250.0, ("fn1",))]
    with pytest.raises(InputError, match="unstable_ranges"):
        unstable_ranges([{"from": 1}])


# ------------------------------------------------------------------------------------------- response peaks
def test_peak_of_a_damped_resonance_is_its_largest_computed_speed():
    s = np.arange(600.0, 5001.0, 50.0)
    r = s / 1730
    a = r**2 / np.hypot(1 - r**2, 0.05 * r)  # unbalance response of a 1-DOF rotor, zeta = 0.025
    assert response_peaks(s, a).tolist() == [s[np.argmax(a)]] == [1750.0]


def test_small_peak_on_low_baseline_kept_ripple_on_whip_dropped():
    s = np.arange(600.0, 16001.0, 100.0)
    base = 10 / np.hypot(1 - (s / 1700) ** 2, 0.1)  # resonance at 1,700
    bump = 5 * np.exp(-(((s - 3100) / 150) ** 2))  # a whirl peak, half the baseline's height there
    whip = np.where(s >= 4700, 500 * (1 + 0.02 * np.sin(s / 37)), 0.0)  # a clearance-limited whip, 2 % ripple
    assert response_peaks(s, base + bump + whip).tolist() == [1700.0, 3100.0]


def test_peaks_are_not_found_across_failed_speeds():
    s = np.arange(1.0, 8.0)
    a = np.array([1.0, 2.0, 1.0, np.nan, 1.0, 3.0, 2.0])
    assert response_peaks(s, a).tolist() == [2.0, 6.0]
    assert response_peaks(s[:3], [np.nan, 2.0, np.nan]).tolist() == []  # no neighbours: no peak


def test_peaks_refuse_bad_input():
    with pytest.raises(InputError, match="rel_prominence"):
        response_peaks([1, 2, 3], [1, 2, 1], rel_prominence=0)
    with pytest.raises(InputError, match="amplitudes"):
        response_peaks([1, 2, 3], [1, 2])
    with pytest.raises(InputError, match="strictly increasing"):
        response_peaks([1, 3, 2], [1, 2, 1])
