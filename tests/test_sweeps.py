"""Sweeps (issue #4): the cache, the file format, batched = single-speed runs, refusals and per-speed failures.

* cache: every input that affects the result changes the key and forces a recompute; an unchanged input (however
  it is spelled) returns the stored result bit for bit;
* file: a save/load round trip keeps every field; a write that crashes midway leaves nothing behind;
* batching: speeds integrated together equal one-at-a-time runs of the solver core, whatever the chunking;
* refusals: bad speeds, too few revolutions, a DOF that does not exist, a bad contact limit: one-line InputErrors;
* failures: a speed whose journal reaches the wall is reported with speed and time, the others keep their results;
  the default contact limit stops such a speed and never the paper's rig at the notebooks' settings.

Sweeps here are tiny (2-5 speeds, 16 recorded revolutions, 2-4 discarded, 64 steps per revolution): the properties
tested do not depend on the length of the run, and the file stays fast. The cache folder is a temporary one:
``rotorlib.cache.cache_path`` reads ``rotorlib.paths.CACHE`` at each call (``ROTORLIB_CACHE`` is read once, when
``rotorlib.paths`` is imported, so setting the environment variable inside a test would have no effect).
"""

from __future__ import annotations

import dataclasses
import io
import math

import numpy as np
import pytest

import rotorlib.sweeps as sw
from rotorlib import paths
from rotorlib.cache import cache_path, input_key
from rotorlib.errors import InputError
from rotorlib.newmark import CONTACT_ECCENTRICITY, integrate
from rotorlib.paper.rig import loading_condition
from rotorlib.sweeps import MIN_REVOLUTIONS, Sweep, sweep

C = 0.3e-3  # rig clearance (m)
TINY = {"revolutions": 16, "discard": 2, "steps_per_rev": 64}
HEAVY_ME = 1.2e-3  # ten times the paper's disc unbalance (1.1838e-4 kg m)



@pytest.fixture
def cache_dir(tmp_path, monkeypatch):
    folder = tmp_path / "cache"
    monkeypatch.setattr(paths, "CACHE", folder)
    return folder / "sweeps"


def _files(folder) -> list[str]:
    return sorted(p.name for p in folder.iterdir()) if folder.exists() else []


def _assert_same_sweep(a: Sweep, b: Sweep) -> None:
    """Every stored field equal, arrays bit for bit with the same dtype (from_cache and stored are flags, not data)."""
    for f in dataclasses.fields(Sweep):
        if f.name in ("from_cache", "stored"):
            continue
        x, y = getattr(a, f.name), getattr(b, f.name)
        if isinstance(x, np.ndarray):
            assert isinstance(y, np.ndarray) and x.dtype == y.dtype and x.shape == y.shape, f.name
            assert np.array_equal(x, y, equal_nan=True), f.name
        else:
            assert type(x) is type(y) and x == y, f.name


# ------------------------------------------------------------------------------------------------------------------
# cache
# ------------------------------------------------------------------------------------------------------------------

BASE_SPEEDS = [2000.0, 3000.0]


def _variants(rig):
    """(name, rotor, speeds, keyword changes): each changes one input that affects the result."""
    me = rig.unbalances[0].me
    return [
        ("speed value", rig, [2000.0, 3050.0], {}),
        ("speed value, last bit", rig, [2000.0, math.nextafter(3000.0, 4000.0)], {}),
        ("speed order", rig, [3000.0, 2000.0], {}),
        ("one speed added", rig, [2000.0, 3000.0, 4000.0], {}),
        ("unbalance magnitude", rig.with_unbalance(2 * me, 0.0), BASE_SPEEDS, {}),
        ("unbalance phase", rig.with_unbalance(me, (0.0, 90.0)), BASE_SPEEDS, {}),
        ("loading condition 2", loading_condition(rig, 2), BASE_SPEEDS, {}),
        ("journal clearance", rig.with_journal(clearance=0.25e-3), BASE_SPEEDS, {}),
        ("journal viscosity", rig.with_journal(viscosity=0.05), BASE_SPEEDS, {}),
        ("steps per revolution", rig, BASE_SPEEDS, {"steps_per_rev": 96}),
        ("discard", rig, BASE_SPEEDS, {"discard": 3}),
        ("revolutions", rig, BASE_SPEEDS, {"revolutions": 17}),
        ("recorded DOFs", rig, BASE_SPEEDS, {"dofs": ("x5", "y5")}),
        ("recorded DOFs, order", rig, BASE_SPEEDS, {"dofs": ("y5", "x5", "x3", "y3", "x4", "y4")}),
        ("model fem", rig, BASE_SPEEDS, {"model": "fem"}),
        ("gamma", rig, BASE_SPEEDS, {"gamma": 0.1}),
        ("initial offset", rig, BASE_SPEEDS, {"initial_offset": (0.1, 0.0)}),
        ("contact eccentricity", rig, BASE_SPEEDS, {"contact_eccentricity": 0.97}),  # not the default
    ]


def test_every_input_changes_the_key_and_forces_a_recompute(rig, cache_dir):
    base = sweep(rig, BASE_SPEEDS, **TINY)
    assert not base.from_cache and _files(cache_dir) == [input_key(base.inputs) + ".npz"]
    keys = {input_key(base.inputs): "base"}
    for name, rotor, speeds, kw in _variants(rig):
        before = set(_files(cache_dir))
        s = sweep(rotor, speeds, **(TINY | kw))
        key = input_key(s.inputs)
        assert not s.from_cache, name
        assert key not in keys, f"{name} has the key of {keys.get(key)}"
        keys[key] = name
        # recomputed and stored under its own key, next to the others (none overwritten)
        assert set(_files(cache_dir)) == before | {key + ".npz"}, name
        assert cache_path("sweeps", key).exists(), name
        # and it is the result for these inputs, not a stale one: a second call hits, a run without cache agrees
        again = sweep(rotor, speeds, **(TINY | kw))
        assert again.from_cache, name
        _assert_same_sweep(again, s)
    # the base result is still the one returned for the base inputs
    again = sweep(rig, BASE_SPEEDS, **TINY)
    assert again.from_cache
    _assert_same_sweep(again, base)


def test_changed_inputs_give_the_results_of_those_inputs(rig, cache_dir):
    # a key that changes is not enough: the result stored under it must be the one computed for it
    base = sweep(rig, BASE_SPEEDS, **TINY)
    swapped = sweep(rig, BASE_SPEEDS[::-1], **TINY)  # speeds are independent: the rows swap, bit for bit
    assert np.array_equal(swapped.q, base.q[::-1])
    added = sweep(rig, [*BASE_SPEEDS, 4000.0], **TINY)
    assert np.array_equal(added.q[:2], base.q)
    for name, rotor, speeds, kw in _variants(rig):
        if name in ("speed order", "one speed added", "speed value, last bit", "contact eccentricity"):
            continue  # same physics for the base speeds (checked above) or no contact at all: same numbers
        s = sweep(rotor, speeds, **(TINY | kw))
        fresh = sweep(rotor, speeds, cache=False, **(TINY | kw))
        _assert_same_sweep(s, fresh)
        assert s.q.shape != base.q.shape or not np.array_equal(s.q, base.q), name


def test_unchanged_inputs_hit_the_cache_bit_identical(rig, cache_dir):
    first = sweep(rig, range(2000, 3001, 1000), **TINY)
    assert not first.from_cache
    # the same inputs, spelled differently: a list, an array, ints; the first loading condition is the rig's own
    # unbalance (in phase), so loading_condition(rig, 1) is the same rotor
    for rotor, speeds in [(rig, [2000.0, 3000.0]), (rig, np.array([2000, 3000])),
                          (loading_condition(rig, 1), [2000, 3000])]:
        s = sweep(rotor, speeds, **TINY)
        assert s.from_cache, speeds
        _assert_same_sweep(s, first)
    assert len(_files(cache_dir)) == 1
    # cache=False recomputes and writes nothing; the numbers are the same
    fresh = sweep(rig, [2000.0, 3000.0], cache=False, **TINY)
    assert not fresh.from_cache
    _assert_same_sweep(fresh, first)
    assert len(_files(cache_dir)) == 1


# ------------------------------------------------------------------------------------------------------------------
# file
# ------------------------------------------------------------------------------------------------------------------


def _failing_sweep(rig, cache=False) -> Sweep:
    # ten times the paper's unbalance: near the first critical speed the journal reaches 97 % of the clearance in
    # the transient; at 6,000 rev/min it does not
    heavy = rig.with_unbalance(HEAVY_ME, 0.0)
    return sweep(heavy, [1500.0, 1750.0, 6000.0], contact_eccentricity=0.97, cache=cache, **TINY)


def test_save_load_round_trip_keeps_every_field(rig, tmp_path):
    s = _failing_sweep(rig)  # with an error and NaN rows: the awkward fields are exercised too
    assert s.errors and np.isnan(s.q).any()
    s.save(tmp_path / "s.npz")
    t = Sweep.load(tmp_path / "s.npz")
    _assert_same_sweep(t, s)
    assert set(vars(t)) == {f.name for f in dataclasses.fields(Sweep)}
    # the loaded object works like the computed one
    assert np.array_equal(t.peak_to_peak(), s.peak_to_peak(), equal_nan=True)
    assert np.array_equal(t.time(2), s.time(2))


class _Crash(Exception):
    pass


def _crashing_savez(monkeypatch):
    """np.savez that writes half of its file, then fails (a full disk, a killed writer)."""
    real = np.savez

    def half_then_fail(file, *args, **kwds):
        buf = io.BytesIO()
        real(buf, *args, **kwds)
        data = buf.getvalue()
        file.write(data[: len(data) // 2])
        file.flush()
        raise _Crash("simulated crash halfway through the write")

    monkeypatch.setattr(np, "savez", half_then_fail)


@pytest.mark.parametrize("exc", [_Crash, KeyboardInterrupt])
def test_a_crashed_write_leaves_nothing_behind(rig, tmp_path, monkeypatch, exc):
    s = sweep(rig, BASE_SPEEDS, cache=False, **TINY)
    _crashing_savez(monkeypatch)
    if exc is KeyboardInterrupt:  # Ctrl-C arrives as a BaseException, not an Exception
        def interrupted(file, *a, **k):
            file.write(b"PK\x03\x04 partial")
            raise KeyboardInterrupt

        monkeypatch.setattr(np, "savez", interrupted)
    with pytest.raises(exc):
        s.save(tmp_path / "s.npz")
    assert _files(tmp_path) == []  # no file at the final path and no stray temporary file


def test_a_crashed_overwrite_keeps_the_old_file(rig, tmp_path, monkeypatch):
    old = sweep(rig, BASE_SPEEDS, cache=False, **TINY)
    old.save(tmp_path / "s.npz")
    new = sweep(rig, [4000.0, 5000.0], cache=False, **TINY)
    _crashing_savez(monkeypatch)
    with pytest.raises(_Crash):
        new.save(tmp_path / "s.npz")
    assert _files(tmp_path) == ["s.npz"]
    _assert_same_sweep(Sweep.load(tmp_path / "s.npz"), old)


def test_a_crashed_cache_write_is_recomputed_next_time(rig, cache_dir, monkeypatch):
    with monkeypatch.context() as mp:
        _crashing_savez(mp)
        with pytest.raises(_Crash):
            sweep(rig, BASE_SPEEDS, **TINY)
    assert _files(cache_dir) == []
    s = sweep(rig, BASE_SPEEDS, **TINY)
    assert not s.from_cache and len(_files(cache_dir)) == 1
    assert sweep(rig, BASE_SPEEDS, **TINY).from_cache


# ------------------------------------------------------------------------------------------------------------------
# batching
# ------------------------------------------------------------------------------------------------------------------

# below the first critical speed, oil whirl (~3,000), whip (6,000: fr past twice fn1 = 57 Hz), far in whip
BATCH_SPEEDS = [1000.0, 3000.0, 6000.0, 6050.0, 12000.0]


def test_batched_sweep_equals_single_speed_runs(rig):
    # speeds integrated together do not interact: each row equals integrate() at that speed alone, from the same
    # static equilibrium, to 1e-9 c (issue #4). The whip speeds are the sensitive ones: any coupling or ordering
    # effect would be amplified by the instability's growth there.
    s = sweep(rig, BATCH_SPEEDS, cache=False, **TINY)
    assert s.ok.all()
    for i, speed in enumerate(BATCH_SPEEDS):
        one = integrate(rig, speed, revolutions=TINY["revolutions"], steps_per_rev=TINY["steps_per_rev"],
                        discard=TINY["discard"], dofs=s.dofs)
        assert np.max(np.abs(s.q[i] - one.q)) / C < 1e-9, speed
        assert s.newton_mean[i] == pytest.approx(one.newton_mean, rel=1e-12)
        assert np.array_equal(s.time(i), one.t)


def test_chunking_does_not_change_the_result(rig, monkeypatch):
    default = sweep(rig, BATCH_SPEEDS, cache=False, **TINY)
    monkeypatch.setattr(sw, "_chunks", lambda n: [slice(0, 1), slice(1, 4), slice(4, n)])
    uneven = sweep(rig, BATCH_SPEEDS, cache=False, **TINY)
    assert np.max(np.abs(uneven.q - default.q)) / C < 1e-9


# ------------------------------------------------------------------------------------------------------------------
# refusals
# ------------------------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "speeds, kwargs, text",
    [
        ([2000.0, -100.0], {}, r"speed -100.0 rev/min \(index 1\): allowed: speeds > 0"),
        ([0.0, 2000.0], {}, r"speed 0.0 rev/min \(index 0\): allowed: speeds > 0"),
        ([2000.0, float("nan")], {}, r"speed nan rev/min \(index 1\): allowed: speeds > 0"),
        ([float("inf")], {}, r"speed inf rev/min \(index 0\): allowed: speeds > 0"),
        ([], {}, r"speeds_rpm: allowed: one speed or a 1-D sequence"),
        ([[2000.0, 3000.0]], {}, r"speeds_rpm: allowed: one speed or a 1-D sequence"),
        ([2000.0], {"revolutions": MIN_REVOLUTIONS - 1},
         rf"revolutions = {MIN_REVOLUTIONS - 1}: allowed: a whole number >= {MIN_REVOLUTIONS} \(the spectra"),
        ([2000.0], {"revolutions": 16.5}, rf"revolutions = 16.5: allowed: a whole number >= {MIN_REVOLUTIONS}"),
        ([2000.0], {"dofs": ("x5", "x9")}, r"lmm model of .*: node 9 does not exist: allowed: description nodes "
                                           r"\[1, 2, 3, 4, 5\]"),
        ([2000.0], {"dofs": ("x6",)}, r"lmm model of .*: node 6 does not exist"),  # the FEM's end stub
        ([2000.0], {"dofs": ("z5",)}, r"DOF label 'z5' is not understood: allowed: x<node>, y<node>"),
        ([2000.0], {"discard": 1.5}, r"discard = 1.5: allowed: a whole number"),
        ([2000.0], {"steps_per_rev": 4}, r"steps_per_rev = 4: allowed: an integer >= 8"),
        ([2000.0], {"contact_eccentricity": 0.0}, r"contact_eccentricity = 0.0: allowed: 0 < value <= 1"),
        ([2000.0], {"contact_eccentricity": 1.5}, r"contact_eccentricity = 1.5: allowed: 0 < value <= 1"),
        ([2000.0], {"gamma": -0.1}, r"gamma = -0.1: allowed: gamma >= 0"),
        ([2000.0], {"model": "beam"}, r"model = 'beam': allowed: one of"),
    ],
)
def test_bad_inputs_get_clear_errors(rig, cache_dir, speeds, kwargs, text):
    with pytest.raises(InputError, match=text) as info:
        sweep(rig, speeds, **(TINY | kwargs))
    assert "\n" not in str(info.value)  # one line: what, where, allowed
    assert _files(cache_dir) == []  # refused before anything was computed or stored


# ------------------------------------------------------------------------------------------------------------------
# per-speed failures
# ------------------------------------------------------------------------------------------------------------------


def test_contact_at_one_speed_keeps_the_other_speeds(rig):
    s = _failing_sweep(rig)
    assert s.status.tolist() == [0, 1, 0]
    assert list(s.errors) == [1750.0]
    text = s.errors[1750.0]
    assert "journal touches the bearing wall at 1750 rev/min" in text and "t = " in text
    t_fail = float(text.split("t = ")[1].split(" s")[0])
    assert 0 < t_fail < (TINY["discard"] + TINY["revolutions"]) * 60 / 1750
    p2p = s.peak_to_peak()
    assert np.isnan(p2p[1]) and np.all(np.isfinite(p2p[[0, 2]]))
    assert np.all(np.isfinite(s.q[[0, 2]]))
    # the other speeds are exactly what they are without the failing one
    heavy = rig.with_unbalance(HEAVY_ME, 0.0)
    alone = sweep(heavy, [1500.0, 6000.0], contact_eccentricity=0.97, cache=False, **TINY)
    assert np.array_equal(s.q[[0, 2]], alone.q)
    # the spectra and regimes leave the failed speed out rather than failing
    assert s.cascade().speeds_rpm.tolist() == [1500.0, 6000.0]
    # (Sweep.regimes lowers classify's n_max to revolutions // 3 for a record this short)
    regimes = s.regimes()
    assert regimes[1] is None and regimes[0] is not None and regimes[2] is not None


def test_contact_limit_is_part_of_the_result_and_the_key(rig, cache_dir):
    # the same rotor with the default limit (a film of 1 % of c; it reaches 98 %) runs through at 1750 rev/min
    heavy = rig.with_unbalance(HEAVY_ME, 0.0)
    loose = sweep(heavy, [1500.0, 1750.0, 6000.0], **TINY)
    strict = _failing_sweep(rig, cache=True)
    assert loose.ok.all() and not strict.from_cache and strict.status[1] == 1
    assert len(_files(cache_dir)) == 2
    assert _failing_sweep(rig, cache=True).from_cache


def test_default_limit_stops_one_speed_and_keeps_the_others(rig):
    # 42 times the paper's unbalance: at the first critical speed the journal reaches the default limit (a 3 um
    # film) in the transient; at 1,000 and 6,000 rev/min it stays below it (e/c 0.976 and 0.983 in the record)
    s = sweep(rig.with_unbalance(5e-3, 0.0), [1000.0, 1750.0, 6000.0], cache=False, **TINY)
    assert s.status.tolist() == [0, 1, 0] and list(s.errors) == [1750.0]
    text = s.errors[1750.0]
    assert text.startswith("journal touches the bearing wall at 1750 rev/min, t = ") and "bearing at node 5" in text
    assert f"contact limit {(1 - CONTACT_ECCENTRICITY) * C * 1e6:.3g} um (e/c = {CONTACT_ECCENTRICITY:g})" in text
    assert np.all(np.isfinite(s.q[[0, 2]]))
    # the other speeds are exactly what they are with the wall as the only limit
    loose = sweep(rig.with_unbalance(5e-3, 0.0), [1000.0, 6000.0], cache=False, contact_eccentricity=1.0, **TINY)
    assert np.array_equal(s.q[[0, 2]], loose.q)


@pytest.mark.parametrize("loading, speed, e_max", [(1, 1695.0, 0.95059), (2, 6290.0, 0.93903)])
def test_default_limit_never_trips_on_the_rig_at_the_notebooks_settings(rig, loading, speed, e_max):
    # the speeds where the rig's journal comes closest to the wall in the notebooks' sweeps (200 discarded + 100
    # recorded revolutions at 128 steps, 600-16,000 rev/min, measured every 5 rev/min around the peaks; the comment
    # at rotorlib.newmark.CONTACT_ECCENTRICITY): the default sweep runs through...
    s = sweep(loading_condition(rig, loading), [speed], cache=False)
    assert s.ok.all() and not s.errors
    # ...and its largest e/c over the whole run (the transient too) is the measured one, 0.04 of c below the limit.
    # 1e-4: a transient peak of a settled, non-chaotic run; round-off moves it by far less
    whole = integrate(loading_condition(rig, loading), speed, revolutions=300)
    e = np.hypot(whole["x5"], whole["y5"]) / C
    assert e.max() == pytest.approx(e_max, abs=1e-4)
    assert CONTACT_ECCENTRICITY - e.max() > 0.039


def test_a_failed_speed_keeps_its_samples_up_to_the_failure(rig):
    # no discard: the journal reaches 97 % of c at 1750 rev/min during the recorded revolutions. Samples before that
    # are the trajectory (equal, bit for bit, to the same run with the wall as the only limit), the rest NaN
    heavy = rig.with_unbalance(HEAVY_ME, 0.0)
    kw = TINY | {"discard": 0}
    strict = sweep(heavy, [1750.0, 6000.0], contact_eccentricity=0.97, cache=False, **kw)
    loose = sweep(heavy, [1750.0, 6000.0], cache=False, **kw)
    assert strict.status.tolist() == [1, 0] and loose.ok.all()
    t_fail = float(strict.errors[1750.0].split("t = ")[1].split(" s")[0])
    q = strict.q[0]
    finite = np.isfinite(q).all(axis=1)
    n_ok = int(finite.sum())
    assert 0 < n_ok < q.shape[0] and finite[:n_ok].all() and np.isnan(q[n_ok:]).all()
    # the last sample kept is the step before the failure (sample r is at r steps, printed time to 6 digits)
    dt = 60 / 1750 / kw["steps_per_rev"]
    assert t_fail == pytest.approx(n_ok * dt, rel=1e-5)
    assert np.array_equal(q[:n_ok], loose.q[0, :n_ok])
    assert np.array_equal(strict.q[1], loose.q[1])


# ------------------------------------------------------------------------------------------------------------------
# Sweep.merge
# ------------------------------------------------------------------------------------------------------------------


def test_merge_pools_sweeps_in_speed_order_as_one_sweep_of_those_speeds(rig):
    from rotorlib.growth import decay_ratio

    a = sweep(rig, [2000.0, 5000.0], cache=False, **TINY)
    b = sweep(rig, [3000.0, 5000.0], cache=False, **TINY)
    pooled = Sweep.merge(a, b)
    # 5000 rev/min computed in both sweeps: each speed is integrated on its own, so the two agree exactly
    assert np.array_equal(a.q[1], b.q[1])
    # the pooled sweep is, bit for bit, the sweep of the pooled speeds (its inputs list them)
    _assert_same_sweep(pooled, sweep(rig, [2000.0, 3000.0, 5000.0], cache=False, **TINY))
    ra, rb = a.regimes(), b.regimes()
    assert pooled.regimes() == [ra[0], rb[0], ra[1]]
    assert decay_ratio(pooled).tolist() == [decay_ratio(a)[0], decay_ratio(b)[0], decay_ratio(a)[1]]
    assert Sweep.merge(a).speeds_rpm.tolist() == [2000.0, 5000.0]


def test_merge_keeps_the_errors_of_failed_speeds():
    from rotorlib.examples import example_sweep

    a = example_sweep((1000.0, 3000.0), failed_rpm=(3000.0,))
    pooled = Sweep.merge(a, example_sweep((2000.0, 3000.0)))  # the first sweep given supplies 3000 rev/min
    assert pooled.ok.tolist() == [True, True, False] and list(pooled.errors) == [3000.0]
    assert np.isnan(pooled.signal("y5")[2, -1])


def test_merge_pools_a_cached_sweep_with_a_fresh_one(rig, tmp_path):
    # a sweep read back from its file holds its inputs as JSON gives them: the same inputs as a fresh one's
    a = sweep(rig, [2000.0, 5000.0], cache=False, **TINY)
    a.save(tmp_path / "a.npz")
    pooled = Sweep.merge(Sweep.load(tmp_path / "a.npz"), sweep(rig, [3000.0], cache=False, **TINY))
    assert pooled.speeds_rpm.tolist() == [2000.0, 3000.0, 5000.0]
    assert pooled.regimes()[2] == a.regimes()[1]


def test_merge_refuses_sweeps_that_differ_in_more_than_their_speeds(rig):
    a = sweep(rig, [2000.0], cache=False, **TINY)
    with pytest.raises(InputError, match="differs from sweep 0 in revolutions"):
        Sweep.merge(a, sweep(rig, [3000.0], cache=False, **{**TINY, "revolutions": 17}))
    with pytest.raises(InputError, match="differs from sweep 0 in rotor"):
        Sweep.merge(a, sweep(loading_condition(rig, 2), [3000.0], cache=False, **TINY))
    with pytest.raises(InputError, match="no sweep given"):
        Sweep.merge()
    with pytest.raises(InputError, match="not all arguments are Sweeps"):
        Sweep.merge(a, a.q)
