"""Reports on step-count studies (rotorlib.step_report): the table's columns, the choice of the step count by its
criteria, the record window's own spread and the grid report, on a short study of the rig."""

from __future__ import annotations

import numpy as np
import pytest

from rotorlib.convergence import StepStudy, step_study
from rotorlib.errors import InputError
from rotorlib.step_report import choose_steps, format_grid_study, format_step_table, record_window_change


@pytest.fixture(scope="module")
def study(rig):
    # synchronous (2,000 rev/min) and the period-n whirl (2,900): a short record (24 revolutions) keeps it cheap
    return step_study(rig, [2000.0, 2900.0], (64, 128), 256, revolutions=24, discard=100)


def _synthetic(pp_err: float, newton: float) -> StepStudy:
    return StepStudy(np.array([2000.0]), (64,), 128, 100, 200, ("x5", "y5"),
                     {64: np.array([[1.0, 1.0 + pp_err]]), 128: np.array([[1.0, 1.0]])}, {64: [None], 128: [None]},
                     {64: np.array([newton]), 128: np.array([2.5])}, {64: {}, 128: {}})


def test_table_has_a_block_per_speed_and_a_line_per_step(rig, study):
    text = format_step_table(study, rig.journal.clearance, [0.0, 2e-3])
    lines = text.splitlines()
    assert len(lines) == 1 + 2 * 2
    assert lines[1].split()[:3] == ["2000", "synchronous,", "period-1"]
    assert lines[3].split()[:3] == ["2900", "fn1,", "period-n,"]
    assert "<0.01" in lines[1] and " 0.20 |" in lines[3]  # window column, in %
    # the pp error column is StepStudy.pp_error in %, two decimals
    assert lines[1].split("|")[1].split()[1] == f"{100 * study.pp_error(64)[0]:.2f}"
    with pytest.raises(InputError):
        format_step_table("study", 1.0)


def test_choice_by_the_criteria(study):
    c = choose_steps([study])
    assert c.steps == (64, 128)
    assert c.worst[64]["pp"] > c.worst[128]["pp"]  # second order: finer is better
    assert 2.5 < c.worst[64]["pp"] / c.worst[128]["pp"] < 6.5  # about 4 (short records: wide band)
    assert c.passes == {64: c.worst[64]["pp"] < 0.01 and c.worst[64]["newton_mean"] <= 4, 128: True}
    assert c.chosen == (64 if c.passes[64] else 128)
    # a stricter criterion refuses both
    assert choose_steps([study], pp=1e-6).chosen is None
    assert len(c.format().splitlines()) == 2 and c.format().splitlines()[1].endswith("meets")


def test_choice_takes_the_worst_over_studies():
    c = choose_steps([_synthetic(0.001, 3.0), _synthetic(0.02, 5.0)])
    assert np.isclose(c.worst[64]["pp"], 0.02) and c.worst[64]["newton_mean"] == 5.0
    assert c.passes[64] is False  # no regime to agree with, and 2 %
    with pytest.raises(InputError):
        choose_steps([])


def test_record_window_change_of_a_settled_speed_is_small(rig):
    st = step_study(rig, [4000.0], (64,), 128, revolutions=24)
    w = record_window_change(rig, st, later=50)
    assert w.shape == (1,) and w[0] < 1e-3  # period-1 after 200 revolutions: the window does not move it
    with pytest.raises(InputError):
        record_window_change(rig, st, later=0)


def test_grid_report(rig, study):
    text = format_grid_study(rig, study)
    lines = text.splitlines()
    assert lines[0] == "0 chaotic speeds at 256 steps"
    assert len(lines) == 3 and all("category differs at 0 of 2" in s for s in lines[1:])
