"""Continuations as atlas tasks (rotorlib.branch_atlas): each line is the continuation run directly, on any
scheduler, and a study asked again reads its lines from the cache."""

from __future__ import annotations

import numpy as np
import pytest

import rotorlib as rl
from rotorlib import branch_atlas as ba_mod
from rotorlib import paths
from rotorlib.branch_atlas import branch_atlas
from rotorlib.errors import InputError, RotorFileError
from rotorlib.paper import loading_condition

RIG = rl.load_rotor("data/rig.toml")
SPEEDS = (2500.0, 3000.0)
KW = {"steps_per_rev": 64, "step": 100.0}


def test_lines_are_the_direct_continuations_on_both_schedulers(tmp_path, monkeypatch):
    """Two phases on the synchronous scheduler and on a local cluster of two single-threaded workers: the same
    lines (same code, same machine: equal to 1e-9 rev/min), each equal to ``continue_branch`` run here; the
    in-phase unbalance (phase 0, the first loading condition) loses stability by a period doubling in this window
    (2,685 rev/min at 128 steps: within 30 rev/min at 64)."""
    monkeypatch.setattr(paths, "CACHE", tmp_path)
    sync = branch_atlas(RIG, "phase_deg", [0.0, 180.0], SPEEDS, scheduler="synchronous", cache=False, **KW)
    start = rl.periodic_orbit(loading_condition(RIG, 1), SPEEDS[0], steps_per_rev=64)
    direct = rl.continue_branch(start, SPEEDS[1], step=100.0)
    line = sync.lines[0]
    assert np.allclose(line.speeds_rpm, direct.speeds_rpm, rtol=0, atol=1e-9)
    assert [(k, round(s, 6)) for k, s, _ in line.events] == [(e.kind, round(e.value, 6)) for e in direct.events]
    kind, speed = line.first_instability
    assert kind == "period-doubling" and speed == pytest.approx(2685.0, abs=30.0)
    dask = branch_atlas(RIG, "phase_deg", [0.0, 180.0], SPEEDS, scheduler="local", n_workers=2, cache=False, **KW)
    assert np.allclose(dask.first_instability(), sync.first_instability(), rtol=0, atol=1e-9, equal_nan=True)
    ds = sync.to_xarray()
    assert ds.sizes["value"] == 2 and ds["first_kind"].values[0] == "period-doubling"


def test_a_study_asked_again_reads_its_lines(tmp_path, monkeypatch):
    monkeypatch.setattr(paths, "CACHE", tmp_path)
    first = branch_atlas(RIG, "me", [RIG.unbalances[0].me], SPEEDS, scheduler="synchronous", **KW)

    def refuse(spec):
        raise AssertionError("computed again")

    monkeypatch.setattr(ba_mod, "_run_branch", refuse)
    again = branch_atlas(RIG, "me", [RIG.unbalances[0].me], SPEEDS, scheduler="synchronous", **KW)
    assert np.array_equal(again.lines[0].speeds_rpm, first.lines[0].speeds_rpm)
    with pytest.raises(AssertionError, match="computed again"):  # a new value is computed
        branch_atlas(RIG, "me", [2 * RIG.unbalances[0].me], SPEEDS, scheduler="synchronous", **KW)


def test_bad_input_one_line_each():
    with pytest.raises(InputError, match="own axis"):
        branch_atlas(RIG, "speed", [1.0], scheduler="synchronous")
    with pytest.raises(InputError, match="is not one of"):
        branch_atlas(RIG, "stiffness", [1.0], scheduler="synchronous")
    with pytest.raises((InputError, RotorFileError), match="me"):
        branch_atlas(RIG, "me", [-1.0], scheduler="synchronous")
    with pytest.raises(InputError, match="film"):
        branch_atlas(RIG, "me", [1e-5], film=3, scheduler="synchronous")
    with pytest.raises(InputError, match="speeds_rpm"):
        branch_atlas(RIG, "me", [1e-5], (3000.0, 3000.0), scheduler="synchronous")
