"""The parameter atlas (issue #9) against direct sweeps of the same points, on a real 2-worker Dask cluster.

* the atlas computed by a 2-worker local cluster equals, point by point, sweeps of the same rotors run here;
* its edges at 0 and 180 degrees give the regime tables of the paper's two loading conditions (what the
  loading-condition notebooks print);
* a study killed midway (SIGKILL of the client process) resumes and computes only the missing chunks: counted by
  the scheduler's task stream, and the chunk files written before the kill are left untouched;
* no half-written chunk or netCDF file is ever visible; other studies' folders and other code are refused;
* the onsets of its lines (:func:`rotorlib.atlas.onsets`) are :func:`rotorlib.landmarks.landmarks` of each line's
  categories on its computed speeds (the checks of the former ``tests/test_atlas_onsets.py`` on hand-made
  category lines, where the answer is known by inspection; the rules themselves are tested in
  ``tests/test_landmarks.py``), and on a real atlas those of a direct sweep's regimes.

Grids are tiny (3 speeds, 32 recorded + 16 discarded revolutions at 64 steps per revolution): the transients have
not died out, so the regimes are not the paper's; what is checked is that the atlas reproduces what a sweep says.
Equality is exact: a chunk runs the same ``sweep()`` on the same machine, and recording fewer DOFs does not change
the arithmetic (each speed is integrated independently of the others in its batch).
"""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import textwrap
import time
import warnings
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import rotorlib as rl
from rotorlib import atlas, atlas_cluster, cache
from rotorlib.atlas import Study, onsets, regime_table
from rotorlib.atlas_dataset import CategoryLegend
from rotorlib.description import rotor_from_plain
from rotorlib.errors import CacheWarning, InputError, RotorlibError
from rotorlib.landmarks import landmarks
from rotorlib.modal import mode_references
from rotorlib.paper.rig import loading_condition
from rotorlib.regimes import CATEGORIES, KINDS, Regime
from rotorlib.sweeps import sweep

SPEEDS = [2000.0, 3000.0, 5000.0]
TINY = {"revolutions": 32, "discard": 16, "steps_per_rev": 64}
ME = 1.1838e-4  # paper Sect. 4
REPO = Path(rl.__file__).resolve().parents[1]



@pytest.fixture(scope="module")
def cluster():
    cl = atlas_cluster.local_cluster(2)
    yield cl
    cl.close()


def _direct(rotor, phase, me=ME, **journal):
    variant = rotor.with_unbalance((me, me), (0.0, phase))
    if journal:
        variant = variant.with_journal(**journal)
    return sweep(variant, SPEEDS, **TINY, cache=False, progress=False)


def _assert_line_matches(line, s):
    """One speed line of the atlas against a sweep of the same rotor (exact, see module docstring)."""
    regs = s.regimes()
    assert line["status"].values.tolist() == s.status.tolist()
    assert line["kind"].values.tolist() == [KINDS.index(r.kind) for r in regs]
    assert line["category"].values.tolist() == [CATEGORIES.index(r.category) for r in regs]
    assert line["period"].values.tolist() == [r.period or 0 for r in regs]
    for name in ("sub_hz", "sub_amplitude", "fn1_hz", "fn2_hz"):
        want = [np.nan if getattr(r, name) is None else getattr(r, name) for r in regs]
        np.testing.assert_array_equal(line[name].values, want, err_msg=name)
    np.testing.assert_array_equal(line["peak_to_peak"].values, s.peak_to_peak())
    assert [tuple(sorted(f.split(", "))) for f in line["features"].values] == [r.features for r in regs]


# ------------------------------------------------------------------------------------------------ plain data
def test_rotor_from_plain_round_trips(rig):
    variant = rig.with_unbalance((ME, 2 * ME), (0.0, 90.0)).with_journal(clearance=0.25e-3)
    for r in (rig, variant, rig.replace(damping=None), rig.replace(journals=()),
              rl.load_rotor("data/jeffcott_two_journals.toml")):
        back = rotor_from_plain(json.loads(json.dumps(r.to_dict())))  # tuples come back as lists from JSON
        assert back == r and back.fingerprint() == r.fingerprint()
    bad = rig.to_dict()
    bad["sections"][0]["lenght"] = bad["sections"][0].pop("length")
    with pytest.raises(InputError, match=r"sections\[1\] has unknown keys \['lenght'\] and lacks \['length'\]"):
        rotor_from_plain(bad)


# ----------------------------------------------------------------------------------------------------- grid
def test_grid_axes_chunks_and_keys(rig, tmp_path):
    s = Study(rig, range(1000, 2001, 100), phase_deg=[0, 90, 180], me=[ME, 2 * ME], **TINY, chunk_speeds=4,
              folder=tmp_path)
    assert s.dims == ("speed_rpm", "phase_deg", "me")
    # 11 speeds in even slices of at most 4: 4 + 3 + 4 (rounded linspace), 3 phases x 2 magnitudes
    assert [sl.stop - sl.start for sl in s._slices] == [4, 3, 4]
    assert len(s.chunks) == 3 * 2 * 3 == len({c.key for c in s.chunks})
    # a chunk's key covers every input: the same study gives the same keys, another setting others
    assert [c.key for c in Study(rig, range(1000, 2001, 100), phase_deg=[0, 90, 180], me=[ME, 2 * ME], **TINY,
                                 chunk_speeds=4, folder=tmp_path).chunks] == [c.key for c in s.chunks]
    other = Study(rig, range(1000, 2001, 100), phase_deg=[0, 90, 180], me=[ME, 2 * ME], **{**TINY, "discard": 17},
                  chunk_speeds=4)
    assert not {c.key for c in other.chunks} & {c.key for c in s.chunks}
    assert other.folder.parent == rl.paths.CACHE / "atlas" and other.folder.name == other.key[:16]
    # a change to the classifier's or the solver's code changes every chunk key (their verdicts and numbers are in
    # the chunk files), not the study's (its folder stays)
    for module in ("regimes", "bearings.short"):
        with pytest.MonkeyPatch.context() as mp:
            mp.setattr(cache, "_module_code", lambda m, module=module, real=cache._module_code:
                       real(m) + ("edited" if m == module else ""))
            edited = Study(rig, range(1000, 2001, 100), phase_deg=[0, 90, 180], me=[ME, 2 * ME], **TINY,
                           chunk_speeds=4, folder=tmp_path)
        assert not {c.key for c in edited.chunks} & {c.key for c in s.chunks}, module
        assert edited.key == s.key and edited.folder == s.folder, module
    # scalars fix a parameter; defaults are the two loading conditions and the rotor's own journal and unbalance
    d = Study(rig, [1000.0], **TINY)
    assert d.dims == ("speed_rpm", "phase_deg") and d.values["phase_deg"] == [0.0, 180.0]
    assert d.values["me"] == [ME] and d.values["clearance"] == [0.3e-3] and d.values["viscosity"] == [0.04]


@pytest.mark.parametrize("kwargs, match", [
    ({"speeds_rpm": [2000.0, 1000.0]}, "strictly increasing"),
    ({"speeds_rpm": [0.0, 1000.0]}, "strictly increasing"),
    ({"revolutions": 15}, r"revolutions = 15: allowed: an integer >= 16"),
    ({"contact_eccentricity": 1.5}, "contact_eccentricity = 1.5"),
    ({"phase_deg": [0.0, 0.0]}, "distinct values"),
    ({"me": [0.0, -1e-4]}, r"me holds -0.0001: allowed: finite numbers >= 0"),
    ({"clearance": [0.0]}, r"finite numbers > 0"),
    ({"viscosity": [[0.04]]}, "1-D sequence"),
    ({"chunk_speeds": 0}, "chunk_speeds = 0"),
    ({"model": "beam"}, "model = 'beam'"),
    ({"gamma": -0.1}, "gamma = -0.1"),
])
def test_bad_grid_is_refused(rig, kwargs, match):
    args = {"speeds_rpm": [1000.0, 2000.0], **TINY, **kwargs}
    with pytest.raises(InputError, match=match):
        Study(rig, args.pop("speeds_rpm"), **args)


def test_rotor_needs_an_oil_film(rig):
    with pytest.raises(InputError, match=r"^Study: Paper rig \(Table 1\) has no oil-film bearing: allowed: a rotor "
                                         r"with at least one \(the atlas classifies a film's orbit\)$"):
        Study(rig.replace(journals=()), [1000.0], **TINY)
    with pytest.raises(InputError, match=r"Study: got LinearModel: allowed: a Rotor \(rotorlib.load_rotor\)"):
        Study(rl.build_model(rig, "lmm", "oil"), [1000.0], **TINY)
    # one unbalance: no phase of disc 2 to default to, and asking for it names what the rotor has
    one = Study(rig.replace(unbalances=rig.unbalances[:1]), [1000.0], **TINY)
    assert one.dims == ("speed_rpm",) and list(one.values) == ["me", "clearance", "viscosity"]
    with pytest.raises(InputError, match=r"^Study: parameter 'phase_deg' is not one of Paper rig \(Table 1\): "
                                         r"allowed: speed, unbalance\[1\].me, .*, or the aliases me, clearance, "
                                         r"viscosity, length$"):
        Study(rig.replace(unbalances=rig.unbalances[:1]), [1000.0], phase_deg=[0.0, 90.0], **TINY)


def test_jeffcott_atlas_matches_direct_sweeps():
    # the film shown is B (node 3): each line is a sweep recording B's orbit, classified at B's node, named by the
    # rotor's modes at each speed (no stand-ins: Sweep.regimes' "auto" rule)
    j = rl.load_rotor("data/jeffcott_two_journals.toml")
    study = Study(j, SPEEDS, axes={"journal[A].clearance": [45e-6, 50e-6]}, film="B", **TINY, cache=False)
    study.run(scheduler="synchronous")
    ds = study.dataset()
    assert ds.attrs["journal_node"] == 3 and ds.attrs["film"] == "journal[B]" and ds.peak_to_peak.attrs["dof"] == "y3"
    legend = CategoryLegend.of(ds.category)
    for c in (45e-6, 50e-6):
        s = sweep(j.with_journal("A", clearance=c), SPEEDS, dofs=("x3", "y3"), cache=False, progress=False, **TINY)
        line = ds.sel({"journal[A].clearance": c})
        np.testing.assert_array_equal(line.peak_to_peak.values, s.peak_to_peak("y3"))
        regs = s.regimes(3)
        assert s.reference_rule() == "modes"
        assert [legend.name(int(k)) for k in line.category.values] == [r.category for r in regs]
        assert line.kind.values.tolist() == [KINDS.index(r.kind) for r in regs]
        for name in ("sub_hz", "fn1_hz", "fn2_hz", "growth_rate", "line_ratio"):
            want = [np.nan if getattr(r, name) is None else getattr(r, name) for r in regs]
            np.testing.assert_array_equal(line[name].values, want, err_msg=name)
        assert [(a or None, b or None) for a, b in zip(line.fn1_mode.values, line.fn2_mode.values, strict=True)] \
            == [r.mode_labels for r in regs]
        assert regime_table(ds, **{"journal[A].clearance": c}) == s.regime_table(3, regimes=regs)


def test_jeffcott_atlas_categories_are_its_modes_names(tmp_path):
    # speed x journal[A].clearance on the rotor without stand-ins: its categories are the names of its modes at
    # speed; above the linear threshold (about 4,320 rev/min at 50 um) the whirl is the mode that grows there
    j = rl.load_rotor("data/jeffcott_two_journals.toml")
    clearances = [45e-6, 50e-6, 55e-6]
    study = Study(j, SPEEDS, axes={"journal[A].clearance": clearances}, **TINY, cache=False)
    assert study.dims == ("speed_rpm", "journal[A].clearance")
    study.run(scheduler="synchronous")
    ds = xr.open_dataset(study.to_netcdf(tmp_path / "jeffcott.nc"))  # the legend as a file holds it
    assert ds.attrs["references"] == "modes" and np.isnan(ds.attrs["fn1_ref_hz"])
    codes = CategoryLegend.of(ds.category)
    legend = list(codes.names)
    present = {codes.name(int(k)) for k in np.unique(ds.category.values)}
    # the fixed categories of naming by modes, and between them exactly the mode categories that occur
    assert legend[:2] == ["none", "synchronous"] and legend[-2:] == ["decaying", "other"]
    modal = [c for c in legend if c.startswith("mode ")]
    assert modal and set(modal) <= present and all(Regime.is_category(c) for c in modal)
    assert not present & set(CATEGORIES[1:4])  # no paper name (fn1, fn2, fn1+fn2)
    for c in clearances:
        growing = [m.label for m in mode_references(j.with_journal("A", clearance=c), [5000.0]).at(0) if m.real > 0]
        assert codes.name(int(ds.category.sel({"speed_rpm": 5000.0, "journal[A].clearance": c}))) == growing[0]
    # onsets read the modes: by default the whirl mode is the one involved at the most points
    o = onsets(ds, "journal[A].clearance")
    assert o.attrs["modes"].startswith("mode 1 FW, ")
    assert o.whirl_onset_rpm.values.tolist() == [5000.0] * 3 and o.fn1_speeds.values.tolist() == [1] * 3
    other = onsets(ds, "journal[A].clearance", modes=("mode 2 FW", "mode 1 FW"))  # as asked: no whirl in mode 2
    assert other.attrs["modes"] == "mode 2 FW, mode 1 FW" and other.whirl_onset_rpm.isnull().all()
    assert other.fn2_speeds.values.tolist() == [1] * 3


# ------------------------------------------------------------------------------ the 2-worker local cluster
def test_local_cluster_atlas_matches_direct_sweeps_and_loading_conditions(rig, tmp_path, monkeypatch):
    monkeypatch.delenv(atlas_cluster.ENV_SCHEDULER, raising=False)
    study = Study(rig, SPEEDS, phase_deg=[0.0, 180.0], me=ME, **TINY, chunk_speeds=2, folder=tmp_path)
    assert len(study.chunks) == 4  # 2 phases x speed slices [2000, 3000] and [5000]
    env_before = dict(os.environ)
    report = study.run(n_workers=2)  # no scheduler given, none in the environment: the study's own cluster
    # the workers' NUMBA_NUM_THREADS=1 stays theirs: numba here would refuse to compile had it leaked into ours
    assert os.environ.get("NUMBA_NUM_THREADS") == env_before.get("NUMBA_NUM_THREADS")
    assert report.scheduler == "local" and sorted(report.computed) == sorted(c.key for c in study.chunks)
    # the tasks ran in other processes, single-threaded, on this worktree's rotorlib (PYTHONPATH inherited)
    for c in study.chunks:
        with np.load(study.chunk_path(c)) as z:
            worker = json.loads(str(z["meta"]))["worker"]
        assert worker["pid"] != os.getpid() and worker["numba_threads"] == 1 and worker["numba_pool"] == 1
        assert Path(worker["rotorlib"]) == REPO / "rotorlib"
    ds = study.dataset()
    assert ds.attrs["complete"] == 1 and (ds.status.values == 0).all()
    for phase, loading in ((0.0, 1), (180.0, 2)):
        line = ds.sel(phase_deg=phase)
        _assert_line_matches(line, _direct(rig, phase))
        # the edges are the paper's loading conditions: the tables of notebooks 05 and 06
        lc = sweep(loading_condition(rig, loading), SPEEDS, **TINY, cache=False, progress=False)
        assert regime_table(ds, phase_deg=phase) == lc.regime_table()
        # and their onsets are the sweep's landmarks (its regimes: no failed speed here)
        assert atlas._line_categories(line) == [r.category for r in lc.regimes()]
        lm, o = landmarks(SPEEDS, lc.regimes()), onsets(ds, "phase_deg").sel(phase_deg=phase)
        for var, value in (("whirl_onset_rpm", lm.whirl_onset_rpm), ("whip_onset_rpm", lm.whip_onset_any_rpm),
                           ("whip_end_rpm", lm.whip_end_any_rpm)):
            assert o[var].item() == pytest.approx(np.nan if value is None else value, nan_ok=True), var


def test_a_script_importing_rotorlib_at_its_top_runs_on_the_local_cluster(tmp_path):
    # The reported bug: a worker spawned for a script imports the script (so numba) before its nanny sets
    # NUMBA_NUM_THREADS=1; numba kept the pool size it read at import (the number of cores), and the first
    # compilation in a task refused the changed variable. Now the task re-reads numba's configuration before its
    # pool starts: the pool has the one thread local_cluster asks for. An empty numba cache makes the worker
    # compile (from a warm cache it loads the kernels and never re-reads the variable: the bug hid). On a one-core
    # machine the default is already 1 and this cannot fail; "python -c" has no main module to import: the script
    # must be a file.
    script = tmp_path / "atlas_script.py"
    script.write_text(textwrap.dedent("""
        import json
        import sys

        import numpy as np

        import rotorlib as rl
        from rotorlib.atlas import Study

        if __name__ == "__main__":  # Python's rule for spawned processes; the imports above are the point
            study = Study(rl.load_rotor("data/rig.toml"), [2000.0], phase_deg=0.0, revolutions=16, discard=0,
                          steps_per_rev=32, folder=sys.argv[1])
            study.run(n_workers=1)
            with np.load(study.chunk_path(study.chunks[0])) as z:
                print(json.dumps(json.loads(str(z["meta"]))["worker"]))
    """))
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_NUM_THREADS", atlas_cluster.ENV_SCHEDULER)}
    env.update(PYTHONPATH=str(REPO), NUMBA_CACHE_DIR=str(tmp_path / "numba-cache"))
    proc = subprocess.run([sys.executable, str(script), str(tmp_path / "study")], env=env, cwd=REPO,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    worker = json.loads(proc.stdout.strip().splitlines()[-1])
    assert worker["numba_pool"] == 1 and worker["numba_threads"] == 1


def test_numba_pool_already_running_keeps_compiling(monkeypatch):
    # the other branch of the reconciliation: the pool of this process has started; a changed NUMBA_NUM_THREADS
    # is set back to the pool's size, and numba compiles again (it would raise on the changed value)
    import numba

    pool = numba.get_num_threads() and numba.config.NUMBA_NUM_THREADS  # get_num_threads() starts the pool
    monkeypatch.setenv("NUMBA_NUM_THREADS", str(pool + 1))
    atlas_cluster.numba_follows_environment()
    assert os.environ["NUMBA_NUM_THREADS"] == str(pool) and numba.config.NUMBA_NUM_THREADS == pool
    assert numba.njit(lambda x: x + 1)(1) == 2  # a new compilation


def test_killed_study_resumes_computing_only_the_missing_chunks(rig, tmp_path, cluster):
    from distributed import Client, get_task_stream

    args = {"phase_deg": [0.0, 180.0], **TINY, "chunk_speeds": 1, "folder": str(tmp_path / "study")}
    script = textwrap.dedent(f"""
        import json, os, signal
        import rotorlib as rl
        from rotorlib.atlas import Study

        def stop(done, total, key):
            if done == 2:  # two chunk files written, four tasks submitted or running: kill without cleanup
                os.kill(os.getpid(), signal.SIGKILL)

        if __name__ == "__main__":  # the scheduler comes from the environment
            Study(rl.load_rotor("data/rig.toml"), {SPEEDS!r}, **json.loads({json.dumps(args)!r})).run(on_chunk=stop)
    """)
    env = {**os.environ, "PYTHONPATH": str(REPO), atlas_cluster.ENV_SCHEDULER: cluster.scheduler_address}
    proc = subprocess.run([sys.executable, "-c", script], env=env, cwd=REPO, capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == -signal.SIGKILL, proc.stderr
    study = Study(rig, SPEEDS, **args)
    folder = study.folder
    done = [c for c in study.chunks if study.chunk_path(c).exists()]
    assert len(done) == 2 and len(study.missing()) == 4
    assert sorted(p.name for p in (folder / "chunks").iterdir()) == sorted(f"{c.key}.npz" for c in done)
    with pytest.raises(InputError, match="4 of 6 chunks are not computed"):
        study.dataset()
    part = study.dataset(partial=True)
    assert (part.status.values == -1).sum() == 4  # one speed per chunk
    with pytest.raises(InputError, match="speeds of this line are not computed"):
        regime_table(part, phase_deg=180.0)
    before = {c.key: os.stat(study.chunk_path(c)) for c in done}

    with Client(cluster, set_as_default=False) as client, get_task_stream(client) as stream:
        report = study.run(scheduler=client)
    assert report.scheduler == cluster.scheduler_address
    ran = [t["key"] for t in stream.data if str(t["key"]).endswith(report.token)]
    missing = {c.key for c in study.chunks} - set(before)
    assert sorted(report.computed) == sorted(missing) and sorted(report.skipped) == sorted(before)
    assert sorted(k.split("-")[1] for k in ran) == sorted(k[:16] for k in missing)  # each missing chunk ran once
    for key, st in before.items():  # the chunks done before the kill were neither rewritten nor touched
        now = os.stat(study.chunk_path(key))
        assert (now.st_ino, now.st_mtime_ns) == (st.st_ino, st.st_mtime_ns)
    assert study.run(scheduler="synchronous").computed == []  # nothing left to compute
    ds = study.dataset()
    for phase in (0.0, 180.0):
        _assert_line_matches(ds.sel(phase_deg=phase), _direct(rig, phase))


# ------------------------------------------------------------------------------------------- in process
def test_interior_phase_and_parameter_axes(rig, tmp_path):
    study = Study(rig, SPEEDS, phase_deg=[0.0, 90.0], me=[0.5 * ME, ME], clearance=[0.25e-3, 0.3e-3], **TINY,
                  folder=tmp_path)
    assert study.run(scheduler="synchronous").scheduler == "synchronous"
    ds = study.dataset()
    assert ds.category.dims == ("speed_rpm", "phase_deg", "me", "clearance")
    assert ds.viscosity.dims == () and float(ds.viscosity) == 0.04
    assert ds.phase_deg.attrs["units"] == "degree" and ds.me.attrs["units"] == "kg m"
    _assert_line_matches(ds.sel(phase_deg=90.0, me=0.5 * ME, clearance=0.25e-3),
                         _direct(rig, 90.0, 0.5 * ME, clearance=0.25e-3))
    _assert_line_matches(ds.sel(phase_deg=90.0, me=ME, clearance=0.3e-3), _direct(rig, 90.0))
    with pytest.raises(InputError, match="one value of each dimension but speed_rpm"):
        regime_table(ds, phase_deg=90.0)
    # the legends say what the codes are
    assert ds.kind.attrs["flag_meanings"].split() == ["none", *KINDS]
    assert ds.kind.attrs["flag_values"].tolist() == list(range(-1, len(KINDS)))
    assert ds.status.attrs["flag_meanings"].split()[:2] == ["not-computed", "ok"]
    assert rotor_from_plain(json.loads(ds.attrs["rotor"])) == rig


def test_failed_points_carry_their_status_message_and_table_rows(rig, tmp_path):
    # a contact limit of 0.9 c: the whirl at 3,000 rev/min reaches it, the whip above 8,000 does not (phase 0)
    speeds = [3000.0, 8000.0, 9000.0]
    study = Study(rig, speeds, phase_deg=[0.0, 90.0], **TINY, contact_eccentricity=0.9, folder=tmp_path)
    study.run(scheduler="synchronous")
    ds = study.dataset()
    for phase in (0.0, 90.0):
        s = sweep(rig.with_unbalance((ME, ME), (0.0, phase)), speeds, **TINY, contact_eccentricity=0.9,
                  cache=False, progress=False)
        line = ds.sel(phase_deg=phase)
        assert line.status.values.tolist() == s.status.tolist()
        assert line.error.values.tolist() == [s.errors.get(v, "") for v in speeds]
        failed = s.status != 0
        assert failed.any() and np.isnan(line.peak_to_peak.values[failed]).all()
        assert (line.category.values[failed] == -1).all() and (line.kind.values[failed] == -1).all()
        assert regime_table(ds, phase_deg=phase) == s.regime_table()  # a failed stretch is a row of its own
    assert regime_table(ds, phase_deg=0.0)[0].category == "failed"


def test_environment_variable_chooses_the_scheduler(rig, tmp_path, monkeypatch):
    import dask

    monkeypatch.setenv(atlas_cluster.ENV_SCHEDULER, "synchronous")
    study = Study(rig, SPEEDS[:1], phase_deg=0.0, **TINY, folder=tmp_path)
    assert study.run().scheduler == "synchronous"
    monkeypatch.setenv(atlas_cluster.ENV_SCHEDULER, "tcp://127.0.0.1:9")  # nothing listens on the discard port
    with dask.config.set({"distributed.comm.timeouts.connect": "1s"}), \
            pytest.raises(RotorlibError, match=r"cannot reach the Dask scheduler at 'tcp://127\.0\.0\.1:9'"):
        Study(rig, SPEEDS[1:2], phase_deg=0.0, **TINY, folder=tmp_path / "other").run()


def test_netcdf_round_trip_and_atomic_write(rig, tmp_path, monkeypatch):
    import xarray as xr

    study = Study(rig, SPEEDS[:2], phase_deg=[0.0, 180.0], **TINY, folder=tmp_path / "s")
    study.run(scheduler="synchronous")
    path = study.to_netcdf(tmp_path / "atlas.nc")
    with xr.open_dataset(path) as back:
        xr.testing.assert_equal(back.load(), study.dataset())
        assert back.category.dtype == np.int8 and back.attrs["study_key"] == study.key

    def crash(self, tmp, **kw):  # a writer that dies midway
        Path(tmp).write_bytes(b"half a file")
        raise KeyboardInterrupt

    monkeypatch.setattr(xr.Dataset, "to_netcdf", crash)
    with pytest.raises(KeyboardInterrupt):
        study.to_netcdf(tmp_path / "new.nc")
    before = path.read_bytes()
    with pytest.raises(KeyboardInterrupt):
        study.to_netcdf(path)
    assert not (tmp_path / "new.nc").exists() and path.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["atlas.nc", "s"]  # no temporary file left


def test_a_chunk_is_whole_or_absent(rig, tmp_path, monkeypatch):
    study = Study(rig, SPEEDS[:1], phase_deg=[0.0, 180.0], **TINY, folder=tmp_path)
    real = np.savez
    calls = []

    def dies_on_second(fh, **arrays):
        calls.append(1)
        if len(calls) == 2:
            fh.write(b"PK partial")
            raise KeyboardInterrupt  # the writer is stopped halfway
        real(fh, **arrays)

    monkeypatch.setattr(np, "savez", dies_on_second)
    with pytest.raises(KeyboardInterrupt):
        study.run(scheduler="synchronous")
    monkeypatch.setattr(np, "savez", real)
    assert len(study.missing()) == 1
    assert len(list((tmp_path / "chunks").iterdir())) == 1  # the complete one; no temporary file
    (tmp_path / "chunks" / f"{study.missing()[0].key}.npz.abc.tmp").write_bytes(b"left by a killed writer")
    assert len(study.missing()) == 1  # a temporary file is no chunk
    assert len(study.run(scheduler="synchronous").computed) == 1 and not study.missing()


def test_a_chunk_that_cannot_be_written_is_kept_in_memory(rig, tmp_path, monkeypatch):
    # a full disk (any OSError of the write): one CacheWarning naming the folder; the run finishes and this study's
    # dataset is whole; the chunk is not on disk, so another Study of that folder computes it again
    monkeypatch.setattr(cache, "_UNUSABLE", set())
    study = Study(rig, SPEEDS[:1], phase_deg=[0.0, 180.0], **TINY, folder=tmp_path)
    real = np.savez
    calls = []

    def full_on_second(fh, **arrays):
        calls.append(1)
        if len(calls) == 2:
            raise OSError(28, "No space left on device")
        real(fh, **arrays)

    monkeypatch.setattr(np, "savez", full_on_second)
    with pytest.warns(CacheWarning, match=re.escape(str(tmp_path)) + r" cannot be used \(OSError"):
        report = study.run(scheduler="synchronous")
    monkeypatch.setattr(np, "savez", real)
    assert len(report.computed) == 2 and study.missing() == [] and study.dataset().attrs["complete"] == 1
    again = Study(rig, SPEEDS[:1], phase_deg=[0.0, 180.0], **TINY, folder=tmp_path)
    assert len(again.missing()) == 1 and len(again.run(scheduler="synchronous").computed) == 1
    xr.testing.assert_identical(again.dataset(), study.dataset())


DAMAGES = {
    "truncated": lambda p, other: p.write_bytes(p.read_bytes()[: p.stat().st_size // 2]),
    "empty": lambda p, other: p.write_bytes(b""),
    "one byte flipped": lambda p, other: p.write_bytes(
        (lambda d: d[: len(d) // 2] + bytes([d[len(d) // 2] ^ 0xFF]) + d[len(d) // 2 + 1 :])(p.read_bytes())),
    "another chunk's file": lambda p, other: p.write_bytes(other.read_bytes()),
}


@pytest.mark.parametrize("how", DAMAGES)
def test_a_damaged_chunk_is_named_recomputed_and_replaced(rig, tmp_path, how):
    study = Study(rig, SPEEDS[:2], phase_deg=[0.0, 180.0], **TINY, chunk_speeds=1, folder=tmp_path)
    study.run(scheduler="synchronous")
    before = study.dataset()
    hit, other = study.chunks[1], study.chunks[2]
    path = study.chunk_path(hit)
    DAMAGES[how](path, study.chunk_path(other))
    fresh = Study(rig, SPEEDS[:2], phase_deg=[0.0, 180.0], **TINY, chunk_speeds=1, folder=tmp_path)
    # dataset() does not take it for a chunk: named, counted as not computed
    with pytest.warns(CacheWarning, match=re.escape(str(path))), \
            pytest.raises(InputError, match="1 of 4 chunks are not computed"):
        fresh.dataset()
    # run() recomputes that chunk only and replaces its file; the atlas is the one computed before, bit for bit
    with pytest.warns(CacheWarning, match=re.escape(str(path)) + ".* recomputing it"):
        report = fresh.run(scheduler="synchronous")
    assert report.computed == [hit.key] and len(report.skipped) == 3
    with warnings.catch_warnings():
        warnings.simplefilter("error", CacheWarning)
        after = Study(rig, SPEEDS[:2], phase_deg=[0.0, 180.0], **TINY, chunk_speeds=1, folder=tmp_path).dataset()
    xr.testing.assert_identical(after, before)


def test_a_change_to_the_numerics_recomputes_the_atlas_in_its_folder(rig, tmp_path, monkeypatch):
    # finding 2: the atlas returned the data of the code before an edit of capone.py (it keyed on a hand-bumped
    # version); now the chunk keys hold the code's key: the same study, in the same folder, recomputes every chunk
    def study():
        return Study(rig, SPEEDS[:1], phase_deg=[0.0, 180.0], **TINY, folder=tmp_path)

    old = study()
    old.run(scheduler="synchronous")
    code = old.dataset().attrs["code"]
    assert code == cache.source_key("rotorlib.atlas")
    with monkeypatch.context() as mp:
        mp.setattr(cache, "_module_code",
                   lambda m, real=cache._module_code: real(m) + ("#" if m == "bearings.short" else ""))
        new = study()
        assert new.folder == old.folder and new.missing() == new.chunks
        assert sorted(new.run(scheduler="synchronous").computed) == sorted(c.key for c in new.chunks)
        assert new.dataset().attrs["code"] == cache.source_key("rotorlib.atlas") != code
    assert study().missing() == []  # the entries of the unedited code are still there, still valid


def test_a_cluster_without_workers_is_refused_after_the_timeout(rig, tmp_path):
    # finding 6: tasks sent to a cluster with no worker wait for one forever; now run() waits worker_timeout_s for
    # the first worker, then refuses in one line naming the scheduler and what to do (time printed, not asserted)
    from distributed import Client, LocalCluster

    study = Study(rig, SPEEDS[:1], phase_deg=0.0, **TINY, folder=tmp_path)
    with LocalCluster(n_workers=0, processes=False, dashboard_address=":0") as empty:
        address = empty.scheduler_address
        for scheduler in (address, "client"):
            t0 = time.perf_counter()
            with pytest.raises(RotorlibError, match=rf"^atlas: the Dask cluster at {re.escape(address)} has no "
                               rf"worker after 1 s: allowed: .*dask worker {re.escape(address)} "):
                if scheduler == "client":
                    with Client(empty, set_as_default=False) as client:
                        study.run(scheduler=client, worker_timeout_s=1)
                else:
                    study.run(scheduler=scheduler, worker_timeout_s=1)
            print(f"refused ({scheduler}) after {time.perf_counter() - t0:.2f} s")
    assert study.missing() == study.chunks
    with pytest.raises(InputError, match=r"worker_timeout_s = 0: allowed: a number of seconds > 0"):
        study.run(scheduler=address, worker_timeout_s=0)


def test_folder_holds_one_study_and_workers_run_the_same_code(rig, tmp_path):
    a = Study(rig, SPEEDS[:1], phase_deg=0.0, **TINY, folder=tmp_path)
    a.run(scheduler="synchronous")
    with pytest.raises(InputError, match="holds another study"):
        Study(rig, SPEEDS[:2], phase_deg=0.0, **TINY, folder=tmp_path).run(scheduler="synchronous")
    res = atlas._run_chunk(a._specs[a.chunks[0].key])
    res["worker"]["source"] = "0" * 64  # a worker importing another rotorlib
    with pytest.raises(RotorlibError, match="import the same rotorlib"):
        a._store(a.chunks[0], res)

    class Cluster:  # stands for a distributed.Client whose second worker runs other code
        scheduler = type("S", (), {"address": "tcp://elsewhere:8786"})

        def run_on_scheduler(self, f):
            return f()

        def run(self, f):
            return {"tcp://a:1": f(), "tcp://b:1": "0" * 64}

    with pytest.raises(RotorlibError, match=r"source on tcp://b:1 \(000000000000\) differs from the client's"):
        atlas_cluster.check_cluster(Cluster())


# ------------------------------------------------------------------------------ onsets along the lines
S, F1, F2, B, O = "synchronous", "fn1", "fn2", "fn1+fn2", "other"
LEGEND = {"flag_values": np.arange(-1, len(CATEGORIES)), "flag_meanings": " ".join(("none", *CATEGORIES))}
ONSETS = ("whirl_onset_rpm", "whirl_end_rpm", "synchronous_from_rpm", "synchronous_to_rpm", "whip_onset_rpm",
          "whip_end_rpm", "fn2_onset_rpm")


def _dataset(codes, status=None):
    codes = np.asarray(codes)
    status = np.zeros_like(codes) if status is None else np.asarray(status)
    dims = ("speed_rpm", "phase_deg", "me")
    return xr.Dataset({"category": (dims, codes, LEGEND), "status": (dims, status)},
                      coords={"speed_rpm": 1000.0 * (1 + np.arange(codes.shape[0])),
                              "phase_deg": [0.0, 180.0][: codes.shape[1]], "me": [1e-4, 2e-4][: codes.shape[2]]})


def _line(cats, speeds=None):
    """The onsets of one hand-made line (None: a failed speed) as a tuple of 7 speeds (None: NaN) and 3 counts."""
    codes = np.array([-1 if c is None else CATEGORIES.index(c) for c in cats])[:, None, None]
    ds = _dataset(codes, np.where(codes < 0, 1, 0))
    if speeds is not None:
        ds = ds.assign_coords(speed_rpm=np.asarray(speeds, dtype=float))
    o = onsets(ds, "phase_deg", me=1e-4).isel(phase_deg=0)
    return (*(None if np.isnan(o[k].item()) else o[k].item() for k in ONSETS),
            *(int(o[k]) for k in ("fn1_speeds", "fn2_speeds", "failed_speeds")))


def test_onsets_of_lines_shaped_like_the_loading_conditions():
    # Table 5, loading condition 1: synchronous, whirl 2730-3250, synchronous to 4720, whip to the end ("other" is not)
    assert _line([S, S, F1, F1, S, S, S, S, S, S, S, O, F1, F1, F1, F1, F1], np.arange(2400, 5601, 200)) == (
        2800.0, 3000.0, 3200.0, 4400.0, 4800.0, 5600.0, None, 7, 0, 0)
    # loading condition 2: whirl with a synchronous island, a long synchronous range, fn1 whip, then fn2 and both;
    # fn1+fn2 counts for both modes
    assert _line([S, S, F1, S, B, S, S, S, S, F1, F2, B, F1]) == (
        3000.0, 5000.0, 6000.0, 9000.0, 10000.0, 10000.0, 11000.0, 5, 3, 0)
    # no synchronous motion after the first instability: whirl and whip are one, from its first speed
    assert _line([S, F1, F1, O, F1, F2]) == (2000.0, None, None, None, 2000.0, 3000.0, None, 3, 1, 0)
    assert _line([S, S, F2, S, S, O]) == (None,) * 7 + (0, 1, 0)  # no instability (fn2 alone is not one)


def test_onsets_read_a_line_on_its_computed_speeds():
    # a failed speed is left out: it neither ends the synchronous range nor starts an instability
    assert _line([F1, S, None, S, S, F1]) == (1000.0, 1000.0, 2000.0, 5000.0, 6000.0, 6000.0, None, 2, 0, 1)
    # failed speeds inside the whip do not end it (in a sweep's landmarks they would: tests/test_landmarks.py)
    assert _line([F1, S, S, F1, None, B])[5] == 6000.0
    assert _line([None] * 6) == (None,) * 7 + (0, 0, 6)


def test_onsets_of_every_line_along_an_axis():
    c = {k: CATEGORIES.index(k) for k in CATEGORIES}
    lines = {(0, 0): [S, F1, S, S, F1], (1, 0): [S, F1, S, F1, B], (0, 1): [F1, F1, F1, F1, F1],
             (1, 1): [S, S, S, S, S]}
    codes = np.zeros((5, 2, 2), dtype=int)
    for (i, j), cats in lines.items():
        codes[:, i, j] = [c[x] for x in cats]
    status = np.zeros_like(codes)
    codes[2, 1, 1], status[2, 1, 1] = -1, 2  # one failed point (Newton failure)
    ds = _dataset(codes, status)
    for j, me in enumerate((1e-4, 2e-4)):
        o = onsets(ds, "phase_deg", me=me)
        assert o.phase_deg.values.tolist() == [0.0, 180.0] and float(o.me) == me
        for i in range(2):
            cats = [None if k == -1 else CATEGORIES[k] for k in codes[:, i, j]]
            ok = [x is not None for x in cats]
            want = landmarks(ds.speed_rpm.values[ok], [x for x in cats if x is not None])
            got = o.isel(phase_deg=i)
            assert got.whip_onset_rpm.item() == pytest.approx(want.whip_onset_any_rpm or np.nan, nan_ok=True)
            assert got.whirl_onset_rpm.item() == pytest.approx(want.whirl_onset_rpm or np.nan, nan_ok=True)
            assert int(got.failed_speeds) == len(cats) - sum(ok)
    assert onsets(ds, "me", phase_deg=0.0).whip_onset_rpm.values.tolist()[0] == 5000.0
    o = onsets(ds, "phase_deg", me=1e-4)
    assert o.attrs["speed_step_rpm"] == 1000.0 and all(o[k].attrs["units"] == "rev/min" for k in ONSETS)


def test_onsets_refuse_what_is_not_a_finished_line():
    ds = _dataset(np.zeros((3, 2, 2), dtype=int))
    with pytest.raises(InputError, match="along = 'speed_rpm'"):
        onsets(ds, "speed_rpm")
    with pytest.raises(InputError, match="one value of each dimension but speed_rpm and phase_deg"):
        onsets(ds, "phase_deg")
    part = _dataset(np.zeros((3, 2, 2), dtype=int), status=np.full((3, 2, 2), -1))
    with pytest.raises(InputError, match="not computed"):
        onsets(part, "phase_deg", me=1e-4)
    with pytest.raises(InputError, match="no flag_values / flag_meanings"):
        onsets(ds.drop_attrs(), "phase_deg", me=1e-4)
