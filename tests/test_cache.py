"""The on-disk caches (issue #13, findings 1-3): damaged entries heal, keys follow the code, no cache is no failure.

* damage: an entry truncated, emptied, with one byte flipped in its middle, or holding another key's entry (a file
  copied over it) is recomputed (equal to a fresh computation, bit for bit: the same code on the same machine),
  replaced (readable at the next call, which warns no more), and named in a CacheWarning; for every kind of entry
  (sweeps, run-ups, memoized results; atlas chunks in ``tests/test_atlas.py``);
* code: every key hashes the code of the module computing it and of what it imports (read from the imports);
  editing that code recomputes, editing a docstring, a comment or a plotting module does not;
* no cache: a cache folder that cannot be made or written warns once and the results are returned all the same;
  ``cache=False`` on every cached function, and ``ROTORLIB_NO_CACHE``, write nothing.

Runs are tiny (one or two speeds, 16 recorded revolutions, 64 steps per revolution): what is checked does not
depend on their length. Tests run as root here, where a chmod does not stop writes: an unwritable cache is a
``ROTORLIB_CACHE`` that is a regular file, or a folder below one, or a write that fails (patched).
"""

from __future__ import annotations

import contextlib
import dataclasses
import os
import re
import shutil
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

import rotorlib as rl
import rotorlib.sweeps as sw
from rotorlib import cache, paths
from rotorlib.atlas import Study
from rotorlib.cache import cache_path, input_key, memoize
from rotorlib.convergence import step_study
from rotorlib.errors import CacheWarning, RotorlibWarning
from rotorlib.growth import growth_rates
from rotorlib.runup import RunResult, integrate_profiles
from rotorlib.speed_profile import SpeedProfile
from rotorlib.stability import stability_map, threshold_speed
from rotorlib.sweeps import Sweep, sweep

TINY = {"revolutions": 16, "discard": 2, "steps_per_rev": 64}
SPEEDS = [2000.0, 3000.0]
REPO = Path(rl.__file__).resolve().parents[1]



@pytest.fixture
def cache_dir(tmp_path, monkeypatch):
    """A fresh cache folder, the cache on, and no folder warned about yet in this process."""
    folder = tmp_path / "cache"
    monkeypatch.setattr(paths, "CACHE", folder)
    monkeypatch.setattr(paths, "NO_CACHE", False)
    monkeypatch.setattr(cache, "_UNUSABLE", set())
    return folder


def _files(folder: Path) -> list[str]:
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*") if p.is_file()) if folder.exists() else []


def _same_sweep(a: Sweep, b: Sweep) -> None:
    for f in dataclasses.fields(Sweep):
        if f.name not in ("from_cache", "stored"):
            x, y = getattr(a, f.name), getattr(b, f.name)
            assert np.array_equal(x, y, equal_nan=True) if isinstance(x, np.ndarray) else x == y, f.name


# --------------------------------------------------------------------------------------------------- damage
def _truncate(path: Path) -> None:
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])


def _empty(path: Path) -> None:
    path.write_bytes(b"")


def _flip(path: Path) -> None:
    data = bytearray(path.read_bytes())
    data[len(data) // 2] ^= 0xFF
    path.write_bytes(bytes(data))


DAMAGES = {"truncated": _truncate, "empty": _empty, "one byte flipped": _flip, "another key's entry": None}


def _damage(how: str, path: Path, other: Path) -> None:
    """Damage ``path``; "another key's entry": a readable entry of other inputs copied over it."""
    if DAMAGES[how] is None:
        shutil.copyfile(other, path)
    else:
        DAMAGES[how](path)


@contextlib.contextmanager
def no_cache_warning():
    """Any CacheWarning inside is an error (the entry was replaced: read back silently)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", CacheWarning)
        yield


@pytest.mark.parametrize("how", DAMAGES)
def test_a_damaged_sweep_is_recomputed_replaced_and_named(rig, cache_dir, how):
    first = sweep(rig, SPEEDS, **TINY)
    other = sweep(rig, [2500.0], **TINY)
    path = cache_path("sweeps", input_key(first.inputs))
    _damage(how, path, cache_path("sweeps", input_key(other.inputs)))
    with pytest.warns(CacheWarning, match=re.escape(str(path)) + ".* recomputing it"):
        again = sweep(rig, SPEEDS, **TINY)
    assert not again.from_cache and again.stored
    _same_sweep(again, first)
    _same_sweep(again, sweep(rig, SPEEDS, **TINY, cache=False))  # and a run without the cache agrees
    with no_cache_warning():
        third = sweep(rig, SPEEDS, **TINY)
    assert third.from_cache
    _same_sweep(third, first)
    assert len(_files(cache_dir / "sweeps")) == 2 and not list(cache_dir.rglob("*.tmp"))


@pytest.mark.parametrize("how", DAMAGES)
def test_a_damaged_run_up_is_recomputed_replaced_and_named(rig, cache_dir, how):
    kw = {"steps_per_rev": 64, "sample_rate_hz": 1000.0, "cache": True}
    up, hold = SpeedProfile.ramp(3000, 3100, 1000), SpeedProfile.constant(3000, 0.1)
    first, other = integrate_profiles(rig, [up, hold], **kw)
    path = cache_path("runup", input_key(first.inputs))
    _damage(how, path, cache_path("runup", input_key(other.inputs)))
    with pytest.warns(CacheWarning, match=re.escape(str(path))):
        again = integrate_profiles(rig, [up], **kw)[0]
    fresh = integrate_profiles(rig, [up], **{**kw, "cache": False})[0]
    assert not again.from_cache
    for r in (again, RunResult.load(path)):  # the result, and the file that replaced the damaged one
        assert np.array_equal(r.q, fresh.q) and np.array_equal(r.t, fresh.t) and r.inputs == fresh.inputs
    with no_cache_warning():
        assert integrate_profiles(rig, [up], **kw)[0].from_cache


@pytest.mark.parametrize("how", DAMAGES)
def test_a_damaged_memoized_result_is_recomputed_replaced_and_named(cache_dir, how):
    calls = []

    def work(x):
        calls.append(x)
        return {"x": x, "values": np.arange(40.0) * x}

    memoize("t", {"a": 1}, lambda: work(1.0))
    memoize("t", {"a": 2}, lambda: work(2.0))
    one, two = sorted((cache_dir / "t").iterdir(), key=lambda p: cache._memo_read(p)[1]["x"])
    _damage(how, one, two)
    with pytest.warns(CacheWarning, match=re.escape(str(one))):
        got = memoize("t", {"a": 1}, lambda: work(1.0))
    assert got["x"] == 1.0 and np.array_equal(got["values"], np.arange(40.0)) and len(calls) == 3
    with no_cache_warning():
        memoize("t", {"a": 1}, lambda: work(1.0))
    assert len(calls) == 3  # replaced: read back


def test_no_flipped_byte_of_an_entry_returns_another_result(rig, tmp_path):
    # Every byte of a memoized entry is covered (header, key, SHA-256, pickle); the .npz entries by the zip's CRC-32
    # of every member and their key: a flipped byte is an error, or (in a zip header field that is not content)
    # leaves the entry equal. Sampled: every byte of the memo entry, 400 evenly spread bytes of a sweep file.
    def flips(path, positions, load):
        data = path.read_bytes()
        outcomes = set()
        for i in positions:
            bad = bytearray(data)
            bad[i] ^= 0x55
            path.write_bytes(bytes(bad))
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", CacheWarning)
                outcomes.add(load(path))
        path.write_bytes(data)
        return outcomes

    key = "a" * 64
    memo = tmp_path / f"{key}.pkl"
    result = {"x": np.linspace(0.0, 1.0, 16), "name": "entry"}
    memo.write_bytes(cache._memo_bytes(key, result))
    read = cache.read_entry(memo, cache._memo_read, lambda e: e[0])
    assert np.array_equal(read[1]["x"], result["x"])

    def memo_outcome(p):
        e = cache.read_entry(p, cache._memo_read, lambda e: e[0])
        return "refused" if e is None else ("same" if np.array_equal(e[1]["x"], result["x"]) and e[1]["name"] ==
                                            "entry" else "DIFFERENT")

    assert flips(memo, range(memo.stat().st_size), memo_outcome) == {"refused"}

    s = sweep(rig, [3000.0], **TINY, cache=False)
    path = tmp_path / f"{input_key(s.inputs)}.npz"
    s.save(path)

    def sweep_outcome(p):
        e = cache.read_entry(p, Sweep.load, lambda t: input_key(t.inputs))
        if e is None:
            return "refused"
        same = all(np.array_equal(getattr(e, f), getattr(s, f)) for f in ("q", "speeds_rpm", "status", "newton_mean"))
        return "same" if same and e.errors == s.errors and e.fn_ref_hz == s.fn_ref_hz else "DIFFERENT"

    n = path.stat().st_size
    assert "DIFFERENT" not in flips(path, np.linspace(0, n - 1, 400).astype(int), sweep_outcome)


# ----------------------------------------------------------------------------------------------------- code
def test_keys_cover_the_numerics_they_depend_on_and_not_the_plots():
    numerics = {"bearings.short", "newmark", "model", "lmm", "fem", "description", "statics"}
    for root, own in (("rotorlib.sweeps", {"sweeps", "modal", "regimes", "signal"}),
                      ("rotorlib.runup", {"runup", "runup_kernel", "speed_profile", "sweeps"}),
                      ("rotorlib.atlas", {"atlas", "sweeps", "regimes", "landmarks"}),
                      ("rotorlib.convergence", {"convergence", "sweeps"}),
                      ("rotorlib.growth", {"growth", "sweeps"})):
        mods = set(cache.source_modules(root))
        assert numerics | own <= mods, (root, sorted(numerics | own - mods))
        assert not {m for m in mods if m.startswith("plots") or m in ("explorer", "explorer_view")}, root
    assert {"bearings.short", "modal", "statics", "stability"} <= set(cache.source_modules("rotorlib.stability"))
    assert "newmark" not in cache.source_modules("rotorlib.stability")  # the linear analysis does not integrate
    # the keys in use are those: a sweep's inputs hold the key of its module's code
    assert sweep(rl.load_rotor("data/rig.toml"), [3000.0], **TINY, cache=False).inputs["code"] == \
        cache.source_key("rotorlib.sweeps")


def test_the_key_reads_the_code_not_its_documentation(monkeypatch):
    # the sources as read at import, edited: a docstring and a comment (same key), a plotting module's code (same
    # sweep key), the numerics (sigma doubled: another key)
    capone = cache._SOURCES["bearings.short"].decode()
    assert "def sigma_of(" in capone
    edits = [
        ("bearings.short", capone.replace('"""', '"""An edited docstring. ', 1) + "\n# a comment\n", False),
        ("plots", cache._SOURCES["plots"].decode() + "\nEDITED_PLOT = 1\n", False),
        ("bearings.short", capone.replace("def sigma_of(", "def _sigma_once(") + "\n\ndef sigma_of(*args):\n"
         "    return 2 * _sigma_once(*args)\n", True),
    ]
    base = cache.source_key("sweeps")
    try:
        for name, text, changes in edits:
            with monkeypatch.context() as mp:
                mp.setitem(cache._SOURCES, name, text.encode())
                cache._analysed.cache_clear()
                assert (cache.source_key("sweeps") != base) == changes, name
    finally:
        cache._analysed.cache_clear()
    assert cache.source_key("sweeps") == base


def _edit(monkeypatch, module: str) -> None:
    """Simulate an edit of ``module``'s code: what the source key hashes for it changes."""
    real = cache._module_code
    monkeypatch.setattr(cache, "_module_code", lambda m: real(m) + ("#edited" if m == module else ""))


def test_a_change_to_the_numerics_recomputes_every_cached_kind(rig, cache_dir, monkeypatch):
    s = sweep(rig, SPEEDS, **TINY)
    s.regimes()
    growth_rates(s)
    threshold_speed(rig, n_grid=8)
    stability_map(rig, [3000.0], n_modes=2)
    integrate_profiles(rig, [SpeedProfile.constant(3000, 0.1)], steps_per_rev=64, cache=True)
    kinds = ("sweeps", "regimes", "growth_rates", "threshold_speed", "stability_map", "runup")
    assert [len(_files(cache_dir / k)) for k in kinds] == [1] * len(kinds)
    with monkeypatch.context() as mp:
        _edit(mp, "bearings.short")  # e.g. sigma_of doubled: everything here depends on the film force
        s2 = sweep(rig, SPEEDS, **TINY)
        assert not s2.from_cache and s2.inputs["code"] != s.inputs["code"]
        s2.regimes()
        growth_rates(s2)
        threshold_speed(rig, n_grid=8)
        stability_map(rig, [3000.0], n_modes=2)
        assert not integrate_profiles(rig, [SpeedProfile.constant(3000, 0.1)], steps_per_rev=64,
                                      cache=True)[0].from_cache
    assert [len(_files(cache_dir / k)) for k in kinds] == [2] * len(kinds)  # a new entry each, the old one kept
    assert sweep(rig, SPEEDS, **TINY).from_cache  # back to the original code: its entries are still valid
    with monkeypatch.context() as mp:
        _edit(mp, "plots")  # not numerics: nothing recomputed
        assert sweep(rig, SPEEDS, **TINY).from_cache
        threshold_speed(rig, n_grid=8)
    assert len(_files(cache_dir / "threshold_speed")) == 2


# -------------------------------------------------------------------------------------------------- no cache
def _cache_warnings(record) -> list[str]:
    return [str(w.message) for w in record if issubclass(w.category, CacheWarning)]


@pytest.mark.parametrize("where", ["a regular file", "a folder below a regular file"])
def test_an_unusable_cache_warns_once_and_every_result_is_returned(rig, cache_dir, where, tmp_path, monkeypatch):
    afile = tmp_path / "not-a-folder"
    afile.write_text("")
    folder = afile if where == "a regular file" else afile / "cache"
    monkeypatch.setattr(paths, "CACHE", folder)
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        s = sweep(rig, SPEEDS, **TINY)
        again = sweep(rig, SPEEDS, **TINY)
        regs = s.regimes()
        th = threshold_speed(rig, n_grid=8)
        run = integrate_profiles(rig, [SpeedProfile.constant(3000, 0.1)], steps_per_rev=64, cache=True)[0]
        study = Study(rig, [2000.0], phase_deg=0.0, revolutions=16, discard=2, steps_per_rev=32)
        study.run(scheduler="synchronous")
        ds = study.dataset()
    found = _cache_warnings(record)
    assert len(found) == 1 and str(folder) in found[0] and "cannot be used" in found[0], found
    assert issubclass(CacheWarning, RotorlibWarning) and issubclass(CacheWarning, UserWarning)
    fresh = sweep(rig, SPEEDS, **TINY, cache=False)
    assert not s.from_cache and not again.from_cache and not s.stored
    _same_sweep(s, fresh)
    assert [r.kind for r in regs] == [r.kind for r in fresh.regimes()]
    assert th == threshold_speed(rig, n_grid=8, cache=False)
    hold = integrate_profiles(rig, [SpeedProfile.constant(3000, 0.1)], steps_per_rev=64, cache=False)[0]
    assert not run.from_cache and np.array_equal(run.q, hold.q)
    assert ds.attrs["complete"] == 1 and (ds.status.values == 0).all()
    assert afile.read_text() == ""  # untouched


def test_a_failing_write_keeps_the_finished_sweep(rig, cache_dir, monkeypatch):
    # finding 3 as reported: a sweep computed everything, then its write raised PermissionError
    def refuse(path, **arrays):
        raise PermissionError(13, "Permission denied", str(path))

    monkeypatch.setattr(sw, "atomic_save_npz", refuse)
    with pytest.warns(CacheWarning, match=re.escape(str(cache_dir)) + r" cannot be used \(PermissionError"):
        s = sweep(rig, SPEEDS, **TINY)
    _same_sweep(s, sweep(rig, SPEEDS, **TINY, cache=False))
    assert not s.stored and _files(cache_dir) == []
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        sweep(rig, [2500.0], **TINY)  # once per folder: the second failure is silent
    assert _cache_warnings(record) == []


def test_cache_false_everywhere_writes_nothing(rig, cache_dir):
    s = sweep(rig, SPEEDS, **TINY)  # stored: its analyses would be memoized
    assert _files(cache_dir) == [f"sweeps/{input_key(s.inputs)}.npz"]
    sweep(rig, [2500.0], **TINY, cache=False)
    s.regimes(cache=False)
    growth_rates(s, cache=False)
    threshold_speed(rig, n_grid=8, cache=False)
    stability_map(rig, [3000.0], n_modes=2, cache=False)
    integrate_profiles(rig, [SpeedProfile.constant(3000, 0.1)], steps_per_rev=64, cache=False)
    step_study(rig, [2000.0], steps=(32,), reference_steps=64, revolutions=24, discard=4, cache=False)
    memoize("t", {"a": 1}, lambda: 1, cache=False)
    study = Study(rig, [2000.0], phase_deg=0.0, revolutions=16, discard=2, steps_per_rev=32, cache=False)
    study.run(scheduler="synchronous")
    assert study.dataset().attrs["complete"] == 1 and study.missing() == []
    assert _files(cache_dir) == [f"sweeps/{input_key(s.inputs)}.npz"]


def test_no_cache_switch_turns_every_cache_off(rig, cache_dir, monkeypatch):
    monkeypatch.setattr(paths, "NO_CACHE", True)
    s = sweep(rig, SPEEDS, **TINY)
    s.regimes()
    threshold_speed(rig, n_grid=8)
    integrate_profiles(rig, [SpeedProfile.constant(3000, 0.1)], steps_per_rev=64, cache=True)
    memoize("t", {"a": 1}, lambda: 1)
    study = Study(rig, [2000.0], phase_deg=0.0, revolutions=16, discard=2, steps_per_rev=32)
    study.run(scheduler="synchronous")
    study.dataset()
    assert not s.stored and not cache_dir.exists()
    # the variable as paths reads it at import: any value but empty or 0 turns the cache off
    for value, off in (("1", True), ("yes", True), ("0", False), ("", False)):
        env = {**os.environ, "ROTORLIB_NO_CACHE": value, "PYTHONPATH": str(REPO)}
        out = subprocess.run([sys.executable, "-c", "from rotorlib import paths; print(paths.NO_CACHE)"], env=env,
                             capture_output=True, text=True, check=True).stdout.strip()
        assert out == str(off), value
