"""Sweep's analysis accessors against the signal tools they stand for."""

from __future__ import annotations

import pytest

import rotorlib as rl
from rotorlib.errors import CacheWarning
from rotorlib.signal import amplitude_spectrum


@pytest.fixture(scope="module")
def sw():
    return rl.sweep(rl.load_rotor("data/rig.toml"), [2000.0, 6000.0], revolutions=32, discard=100, cache=False)


def test_harmonic_amplitude_is_the_1x_line_of_the_hann_spectrum(sw):
    # 32 whole revolutions: fr falls on bin 32 exactly, where the Hann spectrum is the windowed projection (1e-12)
    for i, s in enumerate(sw.speeds_rpm):
        sp = amplitude_spectrum(sw.signal("y5")[i], fs=sw.steps_per_rev * s / 60)
        k = round((s / 60) / sp.resolution_hz)
        assert sw.harmonic_amplitude("y5")[i] == pytest.approx(sp.amplitude[k], rel=1e-12)


def test_select_and_regime_rows(sw):
    sub = sw.select(5000, 7000)
    assert sub.speeds_rpm.tolist() == [6000.0] and sub.q.shape[0] == 1
    rows = sw.regime_table()
    assert rows[0].speed_from == 2000.0 and rows[-1].speed_to == 6000.0
    assert sw.clearance == pytest.approx(0.3e-3)


def test_inputs_are_the_same_fresh_or_cached(tmp_path, monkeypatch):
    from rotorlib import paths

    monkeypatch.setattr(paths, "CACHE", tmp_path)
    rig = rl.load_rotor("data/rig.toml")
    a = rl.sweep(rig, [3000.0], revolutions=16, discard=2, steps_per_rev=64)
    b = rl.sweep(rig, [3000.0], revolutions=16, discard=2, steps_per_rev=64)
    assert b.from_cache and not a.from_cache and a.inputs == b.inputs


def test_memoize_recomputes_when_inputs_change_and_survives_a_corrupt_file(tmp_path, monkeypatch):
    from rotorlib import cache, paths

    monkeypatch.setattr(paths, "CACHE", tmp_path)
    calls = []

    def work():
        calls.append(1)
        return [1.0, 2.0]

    assert cache.memoize("t", {"a": 1.0}, work) == [1.0, 2.0]
    assert cache.memoize("t", {"a": 1.0}, work) == [1.0, 2.0] and len(calls) == 1  # reused
    cache.memoize("t", {"a": 1.0000000000000002}, work)  # one bit different: recomputed
    assert len(calls) == 2
    key = cache.input_key({"kind": "t", "inputs": {"a": 1.0}, "code": cache.source_key()})
    (tmp_path / "t" / f"{key}.pkl").write_bytes(b"not a pickle")  # a damaged file is recomputed, not trusted
    with pytest.warns(CacheWarning, match=f"{key}.pkl is unreadable"):  # named, then recomputed and replaced
        assert cache.memoize("t", {"a": 1.0}, work) == [1.0, 2.0] and len(calls) == 3
    assert cache.memoize("t", {"a": 1.0}, work) == [1.0, 2.0] and len(calls) == 3
    assert not list((tmp_path / "t").glob("*.tmp"))
