"""Parameter atlas: regime maps over speed x any parameters of the description (unbalances, films), on Dask.

The axes are named as :mod:`rotorlib.parameters` names them: ``unbalance[1].me``, ``unbalance[2].phase_deg``,
``journal[A].clearance``, ``journal[B].viscosity``, ``journal[A].length``..., and the rig's names, its aliases:
``phase_deg`` (disc 2 from disc 1), ``me`` (every unbalance), ``clearance``, ``viscosity`` (every film). The speed
is always the first axis (``speed_rpm``).

A :class:`Study` is a grid of parameters cut into **chunks**: one chunk is a batched :func:`rotorlib.sweeps.sweep`
over a slice of the speeds for one combination of the other parameters, reduced inside its task to a few numbers
per speed (regime, dominant subsynchronous line, peak-to-peak amplitude, status); the time series never leave the
worker. Chunks run as Dask tasks:

* ``scheduler=None`` (default): the address in ``ROTORLIB_DASK_SCHEDULER`` if set, else a local
  ``dask.distributed`` cluster with one single-threaded worker process per core, started and closed by the study;
* an address (``"tcp://host:8786"``) or a ``distributed.Client``: that cluster, unchanged;
* ``"synchronous"``: in this process, one chunk after the other (tests, doctests, debugging).

**Workers may be other machines.** A task gets only plain data (the rotor as :meth:`Rotor.to_dict`, rebuilt by
:func:`rotorlib.description.rotor_from_plain`; lists of numbers) and returns only plain data; the client, not the
worker, writes the results. So workers need neither the study folder nor a shared file system, and the on-disk sweep
cache is not used inside tasks (``cache=False``): it would hold the raw time series on the worker's disk, where the
client never looks, and the chunk files are this study's cache. Workers must import the same rotorlib as the client:
each task returns a hash of the rotorlib source it ran and the client refuses results from different code.

**Persistence.** The study folder holds ``manifest.json`` (the grid and every setting) and ``chunks/<key>.npz``,
one file per completed chunk, named by the hash of every input of that chunk (:func:`rotorlib.cache.input_key`: the
rotor variant, speeds, settings and :func:`rotorlib.cache.source_key` of this module, i.e. the code of the sweep,
the solver and the classifier it imports) and written atomically (temporary file + :func:`os.replace`) as soon as
its task finishes. :meth:`Study.run` skips the chunks whose file can be read and holds its key, so an interrupted
study resumes where it stopped, a killed run never leaves a half-written chunk (at most an ignored ``*.tmp``), a
damaged chunk file is recomputed and replaced (with a :class:`~rotorlib.errors.CacheWarning` naming it), and after
a change to the numerics every chunk is recomputed (the folder stays the study's: its key is the grid's, not the
code's). A folder that cannot be written warns once; the chunks are then kept in memory, for :meth:`Study.dataset`
of the same object. :meth:`Study.dataset` assembles one labelled :class:`xarray.Dataset`; :meth:`Study.to_netcdf`
writes it atomically.

**Naming.** Each point's regime is that of the chosen film's orbit, named as :meth:`rotorlib.sweeps.Sweep.regimes`
names it (``references="auto"``): by the paper's at-rest fn1 and fn2 for a rotor with one oil film and its spring
stand-in (the rig: categories ``synchronous``, ``fn1``, ``fn2``, ``fn1+fn2``, ``other``, coded 0-4 as always), by the
rotor's own modes at each speed otherwise (``synchronous``, the modes' labels such as ``mode 1 FW`` or
``mode 1 FW+mode 2 FW``, ``decaying``, ``other``: the legend lists the mode categories that occur in the study).
The ``category`` variable holds integer codes, its legend in ``flag_values`` / ``flag_meanings`` (CF: blanks
within a name become underscores, ``mode_1_FW``); :class:`rotorlib.atlas_dataset.CategoryLegend` reads it back.

**Reading it.** A line of the atlas is a run-up at one value of the other parameters. :func:`regime_table` gives
the paper's Table 5 rows of one line; :func:`onsets` the turning points (:func:`rotorlib.landmarks.landmarks`,
read off the per-speed categories) of every line along one axis, to draw the whip onset against the phase or the
magnitude.

**Threads and scripts**: :mod:`rotorlib.atlas_cluster`.
"""

from __future__ import annotations

import itertools
import json
import math
import os
import socket
import time
import uuid
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from . import checks, paths
from .atlas_cluster import WORKER_TIMEOUT_S, connect, default_scheduler, numba_follows_environment
from .atlas_dataset import FEATURE_SEP, KIND_CODES, STATUS_NOT_COMPUTED, CategoryLegend, gather, labelled
from .atlas_grid import Chunk, cut, resolve
from .cache import (
    atomic_save_npz,
    atomic_write,
    atomic_write_bytes,
    enabled,
    input_key,
    read_entry,
    source_hash,
    source_key,
    write_entry,
)
from .description import Rotor, rotor_from_plain
from .errors import InputError, RotorlibError
from .landmarks import involving, landmarks
from .modal import named_at_rest
from .newmark import CONTACT_ECCENTRICITY, NewmarkScheme
from .peaks import component_sort_key
from .regime_tables import RegimeRow
from .regimes import KINDS, Regime
from .settings import PROTOCOL
from .sweeps import MIN_REVOLUTIONS, Sweep, sweep

__all__ = ["RunReport", "Study", "onsets", "regime_table"]

# Speeds per chunk when not given: sweep's own batch size; small enough for load balance and fine-grained resume,
# large enough that the per-task cost (model, static equilibria, reference modes, scheduling) stays below 2 %.
CHUNK_SPEEDS = 24

# the keyword parameters of Study (rotorlib.parameters aliases), in dataset order before those of `axes`
_KEYWORDS = ("phase_deg", "me", "clearance", "viscosity")


# --------------------------------------------------------------------------------------------------------------
# The task: one chunk, reduced inside the worker
# --------------------------------------------------------------------------------------------------------------
def _run_chunk(spec: dict[str, Any]) -> dict[str, Any]:
    """Sweep one chunk's speeds and reduce each to the per-point outputs (plain data in, plain data out)."""
    import numba

    numba_follows_environment()  # before get_num_threads() starts the pool
    t0, cpu0 = time.perf_counter(), time.thread_time()
    threads = numba.get_num_threads()
    numba.set_num_threads(1)  # one core per task: parallelism comes from the workers
    try:
        rotor = rotor_from_plain(spec["rotor"])
        node = int(spec["dofs"][1][1:])  # the chosen film's (x, y) are the chunk's DOFs
        s = sweep(rotor, spec["speeds_rpm"], model=spec["model"], revolutions=spec["revolutions"],
                  discard=spec["discard"], steps_per_rev=spec["steps_per_rev"], dofs=tuple(spec["dofs"]),
                  gamma=spec["gamma"], contact_eccentricity=spec["contact_eccentricity"], cache=False,
                  progress=False)
        regs = s.regimes(node)  # references="auto": the rig at rest, any other rotor by its modes at speed
        pp = s.peak_to_peak(f"y{node}")
        threads_in_task = numba.get_num_threads()
    finally:
        numba.set_num_threads(threads)

    def num(v):
        return np.nan if v is None else float(v)

    return {
        "key": spec["key"],
        "speeds_rpm": s.speeds_rpm.tolist(),
        "kind": [-1 if r is None else KIND_CODES[r.kind] for r in regs],
        "category": ["" if r is None else r.category for r in regs],
        "references": s.reference_rule(),
        "fn1_mode": ["" if r is None or not r.mode_labels else r.mode_labels[0] or "" for r in regs],
        "fn2_mode": ["" if r is None or not r.mode_labels else r.mode_labels[1] or "" for r in regs],
        "period": [0 if r is None or r.period is None else int(r.period) for r in regs],
        "features": ["" if r is None else FEATURE_SEP.join(sorted(r.features, key=component_sort_key))
                     for r in regs],
        "sub_hz": [np.nan if r is None else num(r.sub_hz) for r in regs],
        "sub_amplitude": [np.nan if r is None else num(r.sub_amplitude) for r in regs],
        "fn1_hz": [np.nan if r is None else num(r.fn1_hz) for r in regs],
        "fn2_hz": [np.nan if r is None else num(r.fn2_hz) for r in regs],
        "growth_rate": [np.nan if r is None else num(r.growth_rate) for r in regs],
        "line_ratio": [np.nan if r is None else num(r.line_ratio) for r in regs],
        "peak_to_peak": pp.tolist(),
        "status": s.status.astype(int).tolist(),
        "error": [s.errors.get(float(v), "") for v in s.speeds_rpm],
        "newton_mean": s.newton_mean.tolist(),
        "fn_ref_hz": list(s.fn_ref_hz),
        "worker": {"host": socket.gethostname(), "pid": os.getpid(), "rotorlib": str(Path(__file__).parent),
                   "source": source_hash(),
                   "numba_threads": threads_in_task, "numba_pool": numba.config.NUMBA_NUM_THREADS,
                   "seconds": time.perf_counter() - t0,
                   "cpu_seconds": time.thread_time() - cpu0},
    }


# --------------------------------------------------------------------------------------------------------------
# Study
# --------------------------------------------------------------------------------------------------------------
@dataclass
class RunReport:
    """What :meth:`Study.run` did.

    Attributes
    ----------
    computed, skipped : list of str
        Keys of the chunks computed by this run, and of those found on disk and not recomputed.
    seconds : float
        Wall time from the first submission to the last chunk written (cluster start-up excluded).
    startup_seconds : float
        Time to start (or connect to) the cluster.
    speed_steps : int
        Newmark steps integrated by this run, summed over the computed speeds (discarded ones included).
    workers : tuple of str
        ``host:pid`` of the processes that ran the computed chunks.
    scheduler : str
        What ran them: ``"synchronous"``, ``"local"`` (a cluster started by the study) or the address.
    token : str
        This run's part of the Dask task keys (``atlas-<chunk key[:16]>-<token>``).
    """

    computed: list[str]
    skipped: list[str]
    seconds: float
    startup_seconds: float
    speed_steps: int
    workers: tuple[str, ...]
    scheduler: str
    token: str

    @property
    def throughput(self) -> float:
        """Speed-steps per second of wall time (NaN when nothing was computed)."""
        return self.speed_steps / self.seconds if self.computed and self.seconds > 0 else float("nan")


class Study:
    """A regime atlas of a rotor over speed x any of its parameters (:mod:`rotorlib.parameters`).

    Parameters
    ----------
    rotor
        The description; it needs an oil-film bearing (the regime is that of a film's orbit). Every grid point is
        :func:`rotorlib.parameters.apply` of its parameter values to it (the description's checks).
    speeds_rpm
        Strictly increasing speeds (rev/min), each > 0 (or ``axes["speed"]``).
    phase_deg, me, clearance, viscosity
        The rig's parameters, by their alias names: the phase of the second unbalance from the first (a rotor with
        two), every unbalance's magnitude, every film's clearance and viscosity. A sequence makes the parameter an
        axis of the atlas; a single number fixes it (a scalar coordinate of the dataset). Defaults, unless a name
        of ``axes`` sets the same value: phases 0 and 180 on a rotor with two unbalances (the paper's two loading
        conditions), else none; the magnitude that every unbalance shares, the clearance and the viscosity that
        every film shares (as scalar coordinates: nothing changes), else none (each keeps its own).
    axes
        More parameters by name (``{"journal[A].clearance": [40e-6, 50e-6], "unbalance[1].me": 2e-4}``), scalars
        or sequences as above, in dataset order after the keyword ones; ``"speed"`` gives the speeds. Two names
        that set one value (``me`` and ``unbalance[1].me``) are refused.
    film
        The film whose orbit is classified and whose y gives ``peak_to_peak`` (index, label or ``"node<k>"``);
        default the first.
    revolutions, discard, steps_per_rev, model, gamma, contact_eccentricity
        As for :func:`rotorlib.sweeps.sweep` (``revolutions >= 16``).
    chunk_speeds
        Speeds per chunk (task); default: the speed axis cut into even slices of at most 24.
    folder
        Study folder; default ``rotorlib.paths.CACHE / "atlas" / <first 16 digits of the study key>``, so that the
        same study resumes by itself. A folder holds one study.
    cache
        With the default folder: False (or ``ROTORLIB_NO_CACHE`` set) keeps the chunks in memory only, nothing read
        from or written to the cache. A folder given is always used.

    Examples
    --------
    >>> import tempfile
    >>> from rotorlib import load_rotor
    >>> tmp = tempfile.TemporaryDirectory()
    >>> study = Study(load_rotor("data/rig.toml"), [2000, 4000], phase_deg=[0, 180], revolutions=24, discard=8,
    ...               steps_per_rev=32, folder=tmp.name)
    >>> report = study.run(scheduler="synchronous")
    >>> len(report.computed), len(study.run(scheduler="synchronous").skipped)
    (2, 2)
    >>> ds = study.dataset()
    >>> dict(ds.sizes), float(ds.me)
    ({'speed_rpm': 2, 'phase_deg': 2}, 0.00011838)
    >>> ds.category.attrs["flag_meanings"]
    'none synchronous fn1 fn2 fn1+fn2 other'
    >>> tmp.cleanup()

    Any rotor's parameters by name (no computation here: the grid and its chunks):

    >>> j = Study(load_rotor("data/jeffcott_two_journals.toml"), [2000, 3000], axes={
    ...     "journal[A].clearance": [40e-6, 50e-6], "unbalance[1].phase_deg": 90.0}, cache=False)
    >>> j.dims, j.values["me"], j.values["unbalance[1].phase_deg"], len(j.chunks)
    (('speed_rpm', 'journal[A].clearance'), [0.0002], [90.0], 2)
    """

    def __init__(
        self,
        rotor: Rotor,
        speeds_rpm: Sequence[float] | np.ndarray | None = None,
        phase_deg: float | Sequence[float] | None = None,
        me: float | Sequence[float] | None = None,
        clearance: float | Sequence[float] | None = None,
        viscosity: float | Sequence[float] | None = None,
        *,
        axes: Mapping[str, float | Sequence[float]] | None = None,
        film: int | str | None = None,
        revolutions: int = PROTOCOL.revolutions,
        discard: int = PROTOCOL.discard,
        steps_per_rev: int = PROTOCOL.steps_per_rev,
        model: str = "lmm",
        gamma: float = 0.0,
        contact_eccentricity: float = CONTACT_ECCENTRICITY,
        chunk_speeds: int | None = None,
        folder: str | Path | None = None,
        cache: bool = True,
    ):
        if not isinstance(rotor, Rotor):
            raise InputError(f"Study: got {type(rotor).__name__}: allowed: a Rotor (rotorlib.load_rotor)")
        if not rotor.journals:
            raise InputError(f"Study: {rotor.name} has no oil-film bearing: allowed: a rotor with at least one (the "
                             "atlas classifies a film's orbit)")
        if axes is None:
            axes = {}
        if not isinstance(axes, Mapping) or not all(isinstance(k, str) for k in axes):
            raise InputError(f"Study: axes = {axes!r}: allowed: a mapping of parameter names to numbers or sequences")
        axes = dict(axes)
        if "speed" in axes:
            if speeds_rpm is not None:
                raise InputError("Study: speeds given twice (speeds_rpm and axes['speed']): allowed: one of them")
            speeds_rpm = axes.pop("speed")
        if speeds_rpm is None:
            raise InputError("Study: no speeds: allowed: speeds_rpm (or axes['speed']), a strictly increasing "
                             "sequence of speeds > 0 rev/min")
        speeds = checks.speeds(speeds_rpm, "Study", increasing=True)
        for name, v, low in (("revolutions", revolutions, MIN_REVOLUTIONS), ("discard", discard, 0),
                             ("steps_per_rev", steps_per_rev, 8)):
            checks.positive_int(v, "Study", name, low=low)
        checks.choice(model, ("lmm", "fem"), "Study", "model")
        NewmarkScheme(gamma)  # refuses a bad gamma here rather than in every task
        checks.contact_eccentricity(contact_eccentricity, "Study")
        keywords = {"phase_deg": phase_deg, "me": me, "clearance": clearance, "viscosity": viscosity}
        params, self.values, grid_axes = resolve(rotor, keywords, axes)
        self.rotor = rotor
        self.speeds_rpm = speeds
        #: the parameters of the grid by name (rotorlib.parameters), in dataset order
        self.parameters = params
        #: dimension names of the dataset's variables: speed first, then the parameters given as sequences
        self.dims: tuple[str, ...] = ("speed_rpm", *grid_axes)
        self.settings = {"revolutions": int(revolutions), "discard": int(discard),
                         "steps_per_rev": int(steps_per_rev), "model": model, "gamma": float(gamma),
                         "contact_eccentricity": float(contact_eccentricity)}
        self.film = 0 if film is None else rotor.journal_index(film)
        node = rotor.journals[self.film].node
        self.dofs = (f"x{node}", f"y{node}")
        n = speeds.size
        if chunk_speeds is None:
            pieces = math.ceil(n / CHUNK_SPEEDS)
        elif isinstance(chunk_speeds, bool) or not isinstance(chunk_speeds, int | np.integer) or chunk_speeds < 1:
            raise InputError(f"Study: chunk_speeds = {chunk_speeds!r}: allowed: a whole number >= 1, or None")
        else:
            pieces = math.ceil(n / int(chunk_speeds))
        bounds = np.linspace(0, n, pieces + 1).round().astype(int)  # even slices
        self._slices = [slice(int(a), int(b)) for a, b in itertools.pairwise(bounds)]
        self.chunk_speeds = chunk_speeds
        code = source_key(__name__)  # the sweep, the solver and the classifier: a chunk's numbers depend on them
        self._specs, self.chunks = cut(rotor, speeds, self.values, grid_axes, self._slices,
                                       {"code": code, "dofs": self.dofs}, self.settings)
        self._by_key = {c.key: c for c in self.chunks}
        if len(self._specs) != len(self.chunks):  # two grid points giving one rotor: cannot happen with distinct values
            raise InputError("Study: two chunks have the same inputs: allowed: distinct grid values")
        # the grid's key, not the code's: after an edit of the numerics the study keeps its folder, and its chunks,
        # whose keys hold the code, are recomputed
        self.key = input_key({"rotor": rotor.to_dict(), "speeds_rpm": speeds.tolist(), "dims": list(self.dims),
                              "values": self.values, "slices": [[sl.start, sl.stop] for sl in self._slices],
                              **self.settings, **({"film": self.film} if self.film else {})})
        self.folder = Path(folder) if folder is not None else paths.CACHE / "atlas" / self.key[:16]
        # chunk files are read and written unless the study lives in the cache and the cache is off
        self._files = folder is not None or enabled(cache)
        self._held: dict[str, dict[str, Any]] = {}  # chunks computed but not written (folder off or unwritable)
        # the folder a write failure is warned about (once): the cache's own when the study lives in it
        self._warn_folder = None if folder is None else self.folder

    # ---------------------------------------------------------------------------------------------- files
    def chunk_path(self, chunk: Chunk | str) -> Path:
        """File of a completed chunk (it may not exist yet)."""
        key = chunk.key if isinstance(chunk, Chunk) else chunk
        return self.folder / "chunks" / f"{key}.npz"

    def _read_chunk(self, path: Path) -> dict[str, Any]:
        """Every array and the metadata of a chunk file (all read: a damaged member fails its zip checksum)."""
        with np.load(path, allow_pickle=False) as z:
            entry = {k: z[k] for k in z.files}
        entry["meta"] = json.loads(str(entry["meta"]))
        return entry

    def _chunk_key(self, entry: dict[str, Any]) -> str:
        """The key a chunk entry holds (another key if its speeds are not that chunk's)."""
        key = entry["meta"]["key"]
        chunk = self._by_key.get(key)
        if chunk is None or not np.array_equal(entry["speeds_rpm"], self.speeds_rpm[chunk.speeds]):
            return f"other speeds than chunk {str(key)[:16]}"
        return key

    def _entries(self) -> dict[str, dict[str, Any]]:
        """The completed chunks, by key: those held in memory, and the chunk files that can be read and hold their
        key (a damaged or foreign file is named in a CacheWarning and left to be recomputed)."""
        found = dict(self._held)
        if self._files:
            for c in self.chunks:
                if c.key not in found:
                    entry = read_entry(self.chunk_path(c), self._read_chunk, self._chunk_key)
                    if entry is not None:
                        found[c.key] = entry
        return found

    def missing(self) -> list[Chunk]:
        """The chunks not computed yet: no file (or a damaged one, warned about), and not held in memory."""
        done = self._entries()
        return [c for c in self.chunks if c.key not in done]

    def _manifest(self) -> dict[str, Any]:
        return {"code": source_key(__name__), "study_key": self.key,
                "rotor": self.rotor.to_dict(), "dims": list(self.dims), "speeds_rpm": self.speeds_rpm.tolist(),
                "values": self.values, "settings": self.settings, "dofs": list(self.dofs), "film": self.film,
                "chunk_speeds": self.chunk_speeds,
                "chunks": [{"key": c.key, "index": list(c.index), "params": c.params,
                            "speeds": [c.speeds.start, c.speeds.stop]} for c in self.chunks]}

    def _write_manifest(self) -> None:
        path = self.folder / "manifest.json"
        manifest = self._manifest()
        if path.is_file():
            try:
                old = json.loads(path.read_text(encoding="utf-8"))
                other = old.get("study_key")
            except (OSError, ValueError, AttributeError):
                old = other = None
            if other != self.key:
                raise InputError(f"Study: {self.folder} holds another study (key {str(other)[:16]}, this one "
                                 f"{self.key[:16]}): allowed: a new or empty folder, or this study's own folder")
            if old == manifest:
                return  # rewritten when the code, hence the chunk keys, changed
        write_entry(path, lambda p: atomic_write_bytes(p, json.dumps(manifest, indent=1).encode()), self._warn_folder)

    def _store(self, chunk: Chunk, res: dict[str, Any]) -> None:
        if res["key"] != chunk.key or not np.array_equal(res["speeds_rpm"], self.speeds_rpm[chunk.speeds]):
            raise RotorlibError(f"atlas: the result for chunk {chunk.key[:16]} is not that chunk's")
        w = res["worker"]
        if w["source"] != source_hash():
            raise RotorlibError(
                f"atlas: worker {w['host']}:{w['pid']} runs rotorlib from {w['rotorlib']} (source "
                f"{w['source'][:12]}), the client {Path(__file__).parent} (source {source_hash()[:12]}): "
                "allowed: workers that import the same rotorlib as the client (install it there, or set PYTHONPATH)")
        meta = {k: res[k] for k in ("key", "category", "features", "error", "fn_ref_hz", "references", "fn1_mode",
                                    "fn2_mode", "worker")}
        meta["params"] = chunk.params
        arrays = {"speeds_rpm": np.asarray(res["speeds_rpm"], dtype=float),
                  **{k: np.asarray(res[k], dtype=np.int8) for k in ("kind", "period", "status")},
                  **{k: np.asarray(res[k], dtype=float) for k in ("sub_hz", "sub_amplitude", "fn1_hz", "fn2_hz",
                                                                  "growth_rate", "line_ratio", "peak_to_peak",
                                                                  "newton_mean")}}
        written = self._files and write_entry(
            self.chunk_path(chunk), lambda p: atomic_save_npz(p, **arrays, meta=np.array(json.dumps(meta))),
            self._warn_folder)
        if not written:  # the cache is off or the folder cannot be written: keep it for dataset() (warned once)
            self._held[chunk.key] = {**arrays, "meta": meta}

    # ------------------------------------------------------------------------------------------------ run
    def run(
        self,
        scheduler: Any = None,
        *,
        n_workers: int | None = None,
        progress: bool | None = None,
        on_chunk: Callable[[int, int, str], None] | None = None,
        worker_timeout_s: float = WORKER_TIMEOUT_S,
    ) -> RunReport:
        """Compute the chunks that are not done yet (:meth:`missing`), writing each as soon as it finishes.

        Parameters
        ----------
        scheduler
            ``None``: ``$ROTORLIB_DASK_SCHEDULER`` if set, else ``"local"``. ``"local"``: a ``LocalCluster`` of
            ``n_workers`` single-threaded worker processes, started here and closed at the end. An address
            (``"tcp://..."``) or a ``distributed.Client``: that cluster (a client given is left open).
            ``"synchronous"``: in this process, no Dask. The environment variable takes the same strings.
        n_workers
            Workers of a local cluster; default one per usable core.
        progress
            Show a progress bar over chunks (default: when 8 chunks or more are to be computed).
        on_chunk
            Called as ``on_chunk(done, total, key)`` after each chunk file is written.
        worker_timeout_s
            A Dask cluster with no worker after this many seconds is refused with a RotorlibError (default 30).

        Returns
        -------
        RunReport

        Notes
        -----
        From a script, call it under ``if __name__ == "__main__":`` when it starts a local cluster (the workers
        are spawned processes that import the script first). Importing rotorlib at the top of the script is fine;
        it used to stop every task at its first numba compilation ("Scripts" in :mod:`rotorlib.atlas_cluster` says
        why and what the task does about it).
        """
        if not (isinstance(worker_timeout_s, int | float) and 0 < worker_timeout_s < math.inf):
            raise InputError(f"Study.run: worker_timeout_s = {worker_timeout_s!r}: allowed: a number of seconds > 0")
        if self._files:
            self._write_manifest()
        todo = self.missing()
        skipped = [c.key for c in self.chunks if c not in todo]
        token = uuid.uuid4().hex[:8]
        scheduler = default_scheduler(scheduler)
        label = scheduler if isinstance(scheduler, str) else \
            str(getattr(getattr(scheduler, "scheduler", None), "address", scheduler))  # a Client: its address
        if not todo:
            return RunReport([], skipped, 0.0, 0.0, 0, (), label, token)
        bar = None
        if progress if progress is not None else len(todo) >= 8:
            from tqdm import tqdm

            bar = tqdm(total=len(todo), unit="chunk", desc="atlas", leave=False)
        computed: list[str] = []
        workers: set[str] = set()
        by_key = {c.key: c for c in todo}

        def done(res: dict[str, Any]) -> None:
            chunk = by_key[res["key"]]
            self._store(chunk, res)
            computed.append(chunk.key)
            workers.add(f"{res['worker']['host']}:{res['worker']['pid']}")
            if bar is not None:
                bar.update(1)
            if on_chunk is not None:
                on_chunk(len(computed), len(todo), chunk.key)

        t_start = time.perf_counter()
        try:
            if scheduler == "synchronous":
                t0 = time.perf_counter()
                for c in todo:
                    done(_run_chunk(self._specs[c.key]))
            else:
                with connect(scheduler, n_workers, worker_timeout_s) as client:
                    from distributed import as_completed

                    t0 = time.perf_counter()
                    futures = [client.submit(_run_chunk, self._specs[c.key], key=f"atlas-{c.key[:16]}-{token}",
                                             pure=False) for c in todo]
                    try:
                        for fut in as_completed(futures, loop=client.loop):
                            res = fut.result()
                            fut.release()
                            done(res)
                    except BaseException:
                        client.cancel(futures)
                        raise
        finally:
            if bar is not None:
                bar.close()
        t_end = time.perf_counter()
        steps = (self.settings["discard"] + self.settings["revolutions"]) * self.settings["steps_per_rev"]
        n_speeds = sum(by_key[k].speeds.stop - by_key[k].speeds.start for k in computed)
        return RunReport(computed, skipped, t_end - t0, t0 - t_start, n_speeds * steps, tuple(sorted(workers)),
                         label, token)

    # -------------------------------------------------------------------------------------------- dataset
    def dataset(self, partial: bool = False):
        """The atlas as one :class:`xarray.Dataset` assembled from the chunk files.

        Dimensions are :attr:`dims` (``speed_rpm`` first, then the parameters given as sequences, named as given:
        ``phase_deg``, ``me``, ``clearance``, ``viscosity``, then those of ``axes``); fixed parameters are scalar
        coordinates; each has its units and long name (:mod:`rotorlib.parameters`). Variables: ``category``
        and ``kind`` (integer codes, legends in ``flag_values`` / ``flag_meanings``), ``period``, ``features``,
        ``sub_hz``, ``sub_amplitude``, ``fn1_hz``, ``fn2_hz``, ``peak_to_peak`` (journal y), ``status``,
        ``error``, ``newton_mean``; for a rotor named by its modes (``references = "modes"`` in the attributes)
        also ``growth_rate`` and ``line_ratio`` of the strongest non-synchronous line (what ``decaying`` is read
        from), and ``fn1_mode``, ``fn2_mode``, the labels of the modes whose lines ``fn1_hz`` and ``fn2_hz`` are (the
        paper's ``fn1_ref_hz``, ``fn2_ref_hz`` are then NaN: the references are the modes at each speed). Every
        input is in the attributes.

        Parameters
        ----------
        partial
            Assemble what is computed, marking the rest ``status = -1`` (default: refuse an unfinished study). A
            damaged chunk file counts as not computed (a CacheWarning names it; :meth:`run` recomputes it).
        """
        entries = self._entries()
        missing = [c for c in self.chunks if c.key not in entries]
        if missing and not partial:
            raise InputError(f"Study.dataset: {len(missing)} of {len(self.chunks)} chunks are not computed in "
                             f"{self.folder}: allowed: after run(), or with partial=True")
        found = gather(self, entries)
        # one rule for the whole study (its variants differ in values the rule does not read); none computed yet:
        # the rule a sweep of the rotor itself follows
        by_modes = "modes" in found.rules if found.rules else not named_at_rest(self.rotor)
        return labelled(self, found, by_modes, code=source_key(__name__), complete=not missing)

    def to_netcdf(self, path: str | Path, partial: bool = False, engine: str | None = None) -> Path:
        """Write :meth:`dataset` to a netCDF file atomically: ``path`` is whole or absent (or still the old file).

        ``engine`` (xarray's): default ``"h5netcdf"`` (netCDF-4) when h5py is installed, else ``"scipy"``
        (netCDF-3, which holds every variable here: int8 codes, strings as characters). Read it back with
        ``xarray.open_dataset(path)``.
        """
        path = Path(path)
        ds = self.dataset(partial=partial)
        if engine is None:
            import importlib.util

            engine = "h5netcdf" if importlib.util.find_spec("h5py") is not None else "scipy"
        return atomic_write(path, lambda tmp: ds.to_netcdf(tmp, engine=engine))


# --------------------------------------------------------------------------------------------------------------
# Reading the atlas
# --------------------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class _SpeedLine:
    """What :meth:`Sweep.regime_table` reads of a sweep when given its regimes: the speeds."""

    speeds_rpm: np.ndarray


def regime_table(ds: Any, **sel: float) -> list[RegimeRow]:
    """Rows of the paper's Table 5 along the speed axis of one line of an atlas.

    ``sel`` picks one value of every dimension but speed (``phase_deg=180``...). The rows are those of
    :meth:`rotorlib.sweeps.Sweep.regime_table` for a sweep of the same rotor and settings (the same code makes
    them): a stretch of failed speeds is a row of category ``"failed"``.

    Examples
    --------
    >>> import xarray as xr
    >>> ds = xr.Dataset({"kind": ("speed_rpm", [0, 2, -1]), "period": ("speed_rpm", [1, 0, 0]),
    ...                  "features": ("speed_rpm", ["fr, 2fr", "fr, fn1", ""]), "status": ("speed_rpm", [0, 0, 1])},
    ...                 coords={"speed_rpm": [2000.0, 3000.0, 4000.0]})
    >>> [(r.speed_from, r.category) for r in regime_table(ds)]
    [(2000.0, 'synchronous'), (3000.0, 'fn1'), (4000.0, 'failed')]
    """
    line = ds.sel(**sel) if sel else ds
    if line["kind"].dims != ("speed_rpm",):
        raise InputError(f"regime_table: the selection leaves dimensions {line['kind'].dims}: allowed: one value "
                         f"of each dimension but speed_rpm (e.g. phase_deg=180)")
    status = line["status"].values
    if (status == STATUS_NOT_COMPUTED).any():
        raise InputError(f"regime_table: {int((status == STATUS_NOT_COMPUTED).sum())} speeds of this line are not "
                         "computed: allowed: a line of a finished study (run it)")
    regs: list[Regime | None] = []
    by_modes = "fn1_mode" in line  # named by the modes at speed: what the category is read from is kept too
    for i, (st, k, n, f) in enumerate(zip(status, line["kind"].values, line["period"].values,
                                          line["features"].values, strict=True)):
        feats = tuple(sorted(x for x in str(f).split(FEATURE_SEP) if x))
        extra: dict[str, Any] = {}
        if by_modes:
            g, q = (float(line[v].values[i]) for v in ("growth_rate", "line_ratio"))
            extra = {"mode_labels": tuple(str(line[v].values[i]) or None for v in ("fn1_mode", "fn2_mode")),
                     "growth_rate": g if math.isfinite(g) else None, "line_ratio": q if math.isfinite(q) else None}
        regs.append(Regime(KINDS[int(k)], int(n) or None, None, None, None, [], feats, **extra) if st == 0 else None)
    return Sweep.regime_table(_SpeedLine(line["speed_rpm"].values), regimes=regs)


def _line_categories(line: Any) -> list[str | None]:
    """Category names of one atlas line from its integer codes (legend in the variable's attributes); None where
    the point failed."""
    codes = line["category"]
    legend = CategoryLegend.of(codes)
    status = line["status"].values
    if (status == STATUS_NOT_COMPUTED).any():
        raise InputError(f"onsets: {int((status == STATUS_NOT_COMPUTED).sum())} speeds of a line are not computed: "
                         "allowed: a finished study (run it)")
    return [legend.name(int(c)) if st == 0 else None for c, st in zip(codes.values, status, strict=True)]


# onset variable of :func:`onsets` -> (Landmarks attribute, long name)
_ONSETS = {
    "whirl_onset_rpm": ("whirl_onset_rpm", "first speed involving fn1: the first instability"),
    "whirl_end_rpm": ("whirl_end_rpm", "last speed involving fn1 below the main synchronous window"),
    "synchronous_from_rpm": (None, "first speed of the main synchronous window"),
    "synchronous_to_rpm": (None, "last speed of the main synchronous window"),
    "whip_onset_rpm": ("whip_onset_any_rpm", "first speed involving fn1 above the main synchronous window, or the "
                       "first instability's where no synchronous speed follows it"),
    "whip_end_rpm": ("whip_end_any_rpm", "last speed of the run of fn1 speeds from the whip onset"),
    "fn2_onset_rpm": ("fn2_onset_after_window_rpm", "first speed involving fn2 above the main synchronous window"),
}


def onsets(ds: Any, along: str, *, modes: tuple[str, str] | None = None, **sel: float):
    """The landmarks (:func:`rotorlib.landmarks.landmarks`) of every line of an atlas along one of its axes.

    Each line is read off its per-speed categories (the atlas keeps categories, not regimes) by
    :func:`~rotorlib.landmarks.landmarks`, whose :class:`~rotorlib.landmarks.Landmarks` defines every variable:

    ============================================  ===============================================================
    variable                                      :class:`~rotorlib.landmarks.Landmarks` attribute
    ============================================  ===============================================================
    ``whirl_onset_rpm``, ``whirl_end_rpm``        ``whirl_onset_rpm``, ``whirl_end_rpm``
    ``synchronous_from_rpm``, ``_to_rpm``         ``longest_synchronous_after_whirl`` (the main window)
    ``whip_onset_rpm``, ``whip_end_rpm``          ``whip_onset_any_rpm``, ``whip_end_any_rpm``: the first whip
                                                  above the main window, or, where no synchronous speed follows
                                                  the first instability, that instability (no half-speed whirl:
                                                  straight to whip); a whip end below the top speed is a whip
                                                  island
    ``fn2_onset_rpm``                             ``fn2_onset_after_window_rpm``
    ``fn1_speeds``, ``fn2_speeds``                speeds whose motion involves fn1 (fn2), anywhere on the line
                                                  (:func:`~rotorlib.landmarks.involving`)
    ============================================  ===============================================================

    **Modes.** ``fn1`` and ``fn2`` are the paper's for an atlas named so; for one named by its modes at speed they
    read as the two modes ``modes`` names (:func:`~rotorlib.landmarks.landmarks`' ``modes``), by default the two
    single modes involved at the most points of the selection (ties: the lower mode first), the whirl mode first.
    The attribute ``modes`` says which.

    **Failed points** (``status > 0``: contact, divergence) are left out of their line, which is read on its
    computed speeds only: a failed point neither ends a range nor starts one (in a sweep's landmarks, where the
    failed speed is given as None, it ends every range), so that a contact failure inside a persisting whip or the
    synchronous window does not split it; they are counted in ``failed_speeds`` and drawn on the maps.

    Parameters
    ----------
    ds
        :meth:`Study.dataset`.
    along
        The axis the lines are taken along (``"phase_deg"``, ``"me"``...).
    modes
        For an atlas named by its modes: the whirl/whip mode and the second mode (``("mode 1 FW", "mode 2 FW")``);
        default as above. Ignored for the paper's names.
    sel
        One value of every other axis but speed (``phase_deg=180``...).

    Returns
    -------
    xarray.Dataset
        On the ``along`` axis: the speeds above (rev/min, NaN: none) and the counts ``fn1_speeds``,
        ``fn2_speeds``, ``failed_speeds``; the fixed parameters as scalar coordinates, the speed step in the
        attributes.

    Examples
    --------
    >>> import xarray as xr
    >>> legend = {"flag_values": [-1, 0, 1, 2, 3, 4], "flag_meanings": "none synchronous fn1 fn2 fn1+fn2 other"}
    >>> codes = [[0, 0], [1, 1], [0, 0], [0, 1], [1, 3]]  # speeds x phases
    >>> ds = xr.Dataset({"category": (("speed_rpm", "phase_deg"), codes, legend),
    ...                  "status": (("speed_rpm", "phase_deg"), [[0, 0]] * 5)},
    ...                 coords={"speed_rpm": [2000.0, 3000.0, 4000.0, 5000.0, 6000.0], "phase_deg": [0.0, 180.0]})
    >>> o = onsets(ds, "phase_deg")
    >>> o.whip_onset_rpm.values.tolist(), o.fn2_onset_rpm.values.tolist()
    ([6000.0, 5000.0], [nan, 6000.0])
    """
    if along not in ds.dims or along == "speed_rpm":
        raise InputError(f"onsets: along = {along!r}: allowed: one of the atlas's axes but speed_rpm "
                         f"({', '.join(d for d in ds.dims if d != 'speed_rpm')})")
    import xarray as xr

    sub = ds.sel(**sel) if sel else ds
    if set(sub["category"].dims) != {"speed_rpm", along}:
        raise InputError(f"onsets: the selection leaves dimensions {sub['category'].dims}: allowed: one value of "
                         f"each dimension but speed_rpm and {along}")
    speeds = sub["speed_rpm"].values
    lines = [_line_categories(sub.sel({along: v})) for v in sub[along].values]
    pair = _onset_modes(lines, CategoryLegend.of(sub["category"]).names, modes)
    cols: dict[str, list[float]] = {k: [] for k in (*_ONSETS, "fn1_speeds", "fn2_speeds", "failed_speeds")}
    for cats in lines:
        ok = [c is not None for c in cats]
        if any(ok):
            lm = landmarks(speeds[ok], [c for c in cats if c is not None], modes=pair)
            found = {k: getattr(lm, a) for k, (a, _) in _ONSETS.items() if a}
            found["synchronous_from_rpm"], found["synchronous_to_rpm"] = lm.longest_synchronous_after_whirl or (None,
                                                                                                              None)
        else:  # nothing computed on this line
            found = dict.fromkeys(_ONSETS)
        for k, x in found.items():
            cols[k].append(np.nan if x is None else float(x))
        cols["fn1_speeds"].append(sum(involving(c, pair[0]) for c in cats))
        cols["fn2_speeds"].append(sum(involving(c, pair[1]) for c in cats))
        cols["failed_speeds"].append(len(cats) - sum(ok))
    data = {k: ((along,), np.array(cols[k]), {"units": "rev/min", "long_name": long})
            for k, (_, long) in _ONSETS.items()}
    for k in ("fn1_speeds", "fn2_speeds", "failed_speeds"):
        data[k] = ((along,), np.array(cols[k], dtype=int), {})
    step = float(np.median(np.diff(speeds))) if speeds.size > 1 else np.nan
    coords = {along: sub[along]}
    coords.update({k: c for k, c in sub.coords.items() if c.ndim == 0})  # the fixed parameters
    return xr.Dataset(data, coords=coords, attrs={"speed_step_rpm": step, "rules": "rotorlib.landmarks",
                                                  "modes": ", ".join(pair)})


def _onset_modes(lines: list[list[str | None]], names: Sequence[str],
                 modes: tuple[str, str] | None) -> tuple[str, str]:
    """What fn1 and fn2 read as (:func:`onsets`): the paper's, the given pair, or the two single modes involved at
    the most points (ties: in the legend's order, the lower mode first)."""
    # every single mode of the legend, also those met only in a pair ("mode 1 FW+mode 2 FW")
    labels = list(dict.fromkeys(m for c in names if c.startswith("mode ") for m in c.split("+")))
    if not any(m.startswith("mode ") for m in names) and "decaying" not in names:
        return ("fn1", "fn2")  # the paper's names
    if modes is not None:
        return modes  # landmarks refuses a bad pair in its own words
    count = {m: sum(involving(c, m) for line in lines for c in line) for m in labels}
    order = sorted(labels, key=lambda m: -count[m])  # stable: the legend's order breaks ties
    # a second mode that never occurs, where the atlas has fewer than two
    spare = (f"mode {k} FW" for k in range(1, len(order) + 3))
    while len(order) < 2:
        order.append(next(m for m in spare if m not in order))
    first, second = order[:2]
    return first, second
