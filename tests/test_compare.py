"""Agreement scores of regime tables on hand-made cases whose answer is known exactly."""

from __future__ import annotations

import pytest

from rotorlib.errors import InputError
from rotorlib.paper.comparison import agreement, intervals
from rotorlib.regime_tables import RegimeRow


def row(a, b, cat):
    return {"speed_from_rpm": a, "speed_to_rpm": b, "category": cat}


def test_identical_tables_agree_fully():
    t = [row(600, 3000, "synchronous"), row(3000, 16000, "fn1")]
    a = agreement(t, t)
    assert a.score == 1.0 and a.stability_score == 1.0 and a.mismatches == []
    assert a.compared_rpm == pytest.approx(15400)


def test_shifted_onset_costs_its_width():
    ref = [row(600, 3000, "synchronous"), row(3000, 16000, "fn1")]
    ours = [row(600, 3400, "synchronous"), row(3400, 16000, "fn1")]
    a = agreement(ours, ref)
    assert a.score == pytest.approx(1 - 400 / 15400, abs=1e-12)
    assert a.mismatches == [(3000.0, 3400.0, "synchronous", "fn1")]


def test_wrong_mode_counts_against_the_category_score_not_the_stability_score():
    ref = [row(600, 16000, "fn1")]
    ours = [row(600, 8300, "fn1"), row(8300, 16000, "fn2")]
    a = agreement(ours, ref)
    assert a.score == pytest.approx(0.5, abs=1e-12) and a.stability_score == 1.0


def test_silent_speeds_are_left_out():
    # the paper's LC1 simulation stops at 15,000 rev/min: 15,000-16,000 is not compared
    ref = [row(600, 15000, "fn1")]
    ours = [row(600, 16000, "synchronous")]
    a = agreement(ours, ref)
    assert a.compared_rpm == pytest.approx(14400) and a.score == 0.0


def test_grid_rows_tile_the_axis():
    rows = [RegimeRow(600.0, 2600.0, "synchronous", (), (), 21, 100.0),
            RegimeRow(2700.0, 16000.0, "fn1", (), (), 134, 100.0)]
    assert intervals(rows) == [(550.0, 2650.0, "synchronous"), (2650.0, 16050.0, "fn1")]
    a = agreement(rows, [row(600, 2650, "synchronous"), row(2650, 16000, "fn1")])
    assert a.score == 1.0


def test_bad_inputs():
    with pytest.raises(InputError, match="speed_from_rpm"):
        intervals([{"from": 1}])
    with pytest.raises(InputError, match="0 <= low < high"):
        agreement([row(0, 1, "fn1")], [row(0, 1, "fn1")], span_rpm=(5, 1))
    with pytest.raises(InputError, match="share no speed"):
        agreement([row(600, 700, "fn1")], [row(800, 900, "fn1")])
