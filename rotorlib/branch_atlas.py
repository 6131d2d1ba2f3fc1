"""Continuations as atlas tasks: the synchronous branch at each value of a parameter, on Dask.

Where the atlas (:mod:`rotorlib.atlas`) sweeps speed x parameters by brute force, :func:`branch_atlas` runs one
continuation of the synchronous orbit (:func:`rotorlib.continuation.continue_branch`, over speed) per value of one
description parameter named as in :mod:`rotorlib.parameters` (``phase_deg``, ``me``, ``journal[A].clearance``...).
Each continuation is one Dask task with plain data in and out (the rotor as :meth:`Rotor.to_dict`, lists of
numbers), on the atlas's schedulers (``None``/``"local"``, an address or a ``distributed.Client``,
``"synchronous"``), one thread per task (the shooting runs its period map on one thread). Each line is cached on
disk by the client (as :func:`rotorlib.cache.memoize` caches: keyed by every input and the code of this module and
what it imports, written atomically), so a study asked again reads its lines and computes only the missing ones.

A line holds the branch's speeds, stability, orbit radius at the chosen film and its bifurcations; the study gives
the first loss of stability against the parameter (:meth:`BranchAtlas.first_instability`): the whirl onset of the
synchronous orbit, computed rather than read off spectra.
"""

from __future__ import annotations

import os
import socket
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import checks
from .atlas_cluster import connect, default_scheduler, numba_follows_environment
from .cache import memo_lookup, memo_store
from .continuation import continue_branch
from .description import Rotor, rotor_from_plain
from .errors import InputError
from .parameters import parameter as _parameter
from .periodic import periodic_orbit
from .settings import PROTOCOL

__all__ = ["BranchAtlas", "BranchLine", "branch_atlas"]

KIND = "branch_atlas"  # the cache folder of its lines


def _run_branch(spec: dict[str, Any]) -> dict[str, Any]:
    """One continuation (plain data in, plain data out); the shooting runs on one numba thread by itself."""
    import warnings

    numba_follows_environment()  # before the shooting first asks for numba's thread pool
    t0 = time.perf_counter()
    rotor = rotor_from_plain(spec["rotor"])
    p = _parameter(rotor, spec["parameter"], "branch_atlas")
    rotor = p.apply(rotor, spec["value"])
    lo, hi = spec["speeds_rpm"]
    start = periodic_orbit(rotor, lo, model=spec["model"], steps_per_rev=spec["steps_per_rev"])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the end is returned as data
        b = continue_branch(start, hi, step=spec["step"], max_points=spec["max_points"])
    film = spec["film"]
    return {
        "value": spec["value"],
        "speeds_rpm": b.speeds_rpm.tolist(),
        "stable": b.stable.tolist(),
        "radius": b.radius(film).tolist(),
        "events": [(e.kind, float(e.value), float(e.frequency_ratio) if e.kind == "neimark-sacker" else np.nan)
                   for e in b.events],
        "end": b.end,
        "message": b.message,
        "worker": {"host": socket.gethostname(), "pid": os.getpid(), "seconds": time.perf_counter() - t0},
    }


@dataclass(frozen=True)
class BranchLine:
    """The synchronous branch at one value of the study's parameter.

    Attributes
    ----------
    value : float
    speeds_rpm, stable, radius : ndarray
        Each point's speed, stability and orbit radius at the film (over its clearance).
    events : tuple of (kind, speed_rpm, frequency_ratio)
        The branch's bifurcations in order; the ratio is a Neimark-Sacker point's new frequency over the running
        frequency (NaN for the other kinds).
    end, message : str
        Why the branch ended (``"range"`` when it covered the speeds).
    """

    value: float
    speeds_rpm: np.ndarray
    stable: np.ndarray
    radius: np.ndarray
    events: tuple[tuple[str, float, float], ...]
    end: str
    message: str

    @property
    def first_instability(self) -> tuple[str, float] | None:
        """``(kind, speed_rpm)`` of the first bifurcation that makes the orbit unstable (None if it stays stable)."""
        for k in range(1, len(self.stable)):
            if self.stable[k - 1] and not self.stable[k]:
                lo, hi = self.speeds_rpm[k - 1], self.speeds_rpm[k]
                for kind, s, _ in self.events:
                    if min(lo, hi) - 1e-6 <= s <= max(lo, hi) + 1e-6:
                        return kind, s
                return "unlocated", float(0.5 * (lo + hi))
        return None


@dataclass(frozen=True)
class BranchAtlas:
    """The lines of :func:`branch_atlas`, one per parameter value, in the order given."""

    parameter: str
    units: str
    lines: tuple[BranchLine, ...]
    seconds: float

    @property
    def values(self) -> np.ndarray:
        return np.array([ln.value for ln in self.lines])

    def first_instability(self) -> np.ndarray:
        """The first loss of stability of each line (rev/min; NaN where the orbit stays stable)."""
        out = [ln.first_instability for ln in self.lines]
        return np.array([np.nan if f is None else f[1] for f in out])

    def to_xarray(self):
        """One :class:`xarray.Dataset` along ``value``: the first instability and its kind, the count of events."""
        import xarray as xr

        first = [ln.first_instability for ln in self.lines]
        return xr.Dataset(
            {"first_instability_rpm": ("value", self.first_instability(), {"units": "rev/min"}),
             "first_kind": ("value", np.array(["" if f is None else f[0] for f in first])),
             "n_events": ("value", np.array([len(ln.events) for ln in self.lines]))},
            coords={"value": ("value", self.values, {"units": self.units, "long_name": self.parameter})},
            attrs={"parameter": self.parameter})


def branch_atlas(
    rotor: Rotor,
    parameter: str,
    values: Sequence[float] | np.ndarray,
    speeds_rpm: tuple[float, float] = (600.0, 15000.0),
    *,
    model: str = "lmm",
    steps_per_rev: int = PROTOCOL.steps_per_rev,
    step: float = 100.0,
    max_points: int = 2000,
    film: int = 0,
    scheduler: Any = None,
    n_workers: int | None = None,
    cache: bool = True,
) -> BranchAtlas:
    """Continue the synchronous orbit over ``speeds_rpm`` at each value of ``parameter``, as Dask tasks.

    Parameters
    ----------
    rotor
        A description with at least one oil film.
    parameter, values
        A parameter name of :func:`rotorlib.parameters.parameters` (or an alias) and its values.
    speeds_rpm
        ``(start, end)`` of every branch.
    steps_per_rev, step, max_points
        As :func:`rotorlib.periodic.periodic_orbit` and :func:`rotorlib.continuation.continue_branch`.
    film
        Which film's orbit radius the lines keep.
    scheduler, n_workers
        As :meth:`rotorlib.atlas.Study.run` (``"synchronous"``: in this process).
    cache
        Reuse and store each line (:func:`rotorlib.cache.memo_lookup`, :func:`~rotorlib.cache.memo_store`: the
        client reads and writes them; the tasks only compute).

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> ba = branch_atlas(load_rotor("data/rig.toml"), "phase_deg", [0.0], (2500.0, 3000.0), steps_per_rev=64,
    ...                   scheduler="synchronous", cache=False)
    >>> kind, speed = ba.lines[0].first_instability
    >>> kind, 2600 < speed < 2800
    ('period-doubling', True)
    """
    where = "branch_atlas"
    if not isinstance(rotor, Rotor):
        raise InputError(f"{where}: rotor = {type(rotor).__name__}: allowed: a Rotor description (load_rotor)")
    p = _parameter(rotor, parameter, where)
    if p.kind == "speed":
        raise InputError(f"{where}: parameter 'speed' is the branches' own axis: allowed: a description parameter")
    vals = checks.real_array(values, where, "values")
    if vals.ndim != 1 or vals.size == 0:
        raise InputError(f"{where}: values of shape {vals.shape}: allowed: a 1-D sequence of {parameter} values")
    lo, hi = checks.pair(speeds_rpm, where, "speeds_rpm", low=0.0, allowed="(start, end) speeds > 0 rev/min")
    if not (lo > 0 and hi > 0 and lo != hi):
        raise InputError(f"{where}: speeds_rpm = {speeds_rpm!r}: allowed: two different speeds > 0 rev/min")
    steps_per_rev = checks.positive_int(steps_per_rev, where, "steps_per_rev", low=8)
    step = checks.finite(step, where, "step", low=0, low_open=True, allowed="a speed step > 0 rev/min")
    max_points = checks.positive_int(max_points, where, "max_points", low=2)
    n_films = len(rotor.journals)
    if not (isinstance(film, int) and 0 <= film < n_films):
        raise InputError(f"{where}: film = {film!r}: allowed: 0 to {n_films - 1} (the rotor's oil films)")
    for v in vals:  # refuse a bad value here, with the description's own message, not inside a worker
        p.apply(rotor, float(v))
    base = {"rotor": rotor.to_dict(), "parameter": parameter, "speeds_rpm": [lo, hi], "model": model,
            "steps_per_rev": steps_per_rev, "step": step, "max_points": max_points, "film": film}
    specs = [{**base, "value": float(v)} for v in vals]
    t0 = time.perf_counter()
    # the client reads and writes the cache; workers only compute (as the atlas's chunks: a remote worker's disk
    # is not the client's)
    found = [memo_lookup(KIND, s, __name__) if cache else None for s in specs]
    todo = [s for s, f in zip(specs, found, strict=True) if f is None]
    scheduler = default_scheduler(scheduler)
    if not todo:
        computed = []
    elif scheduler == "synchronous":
        computed = [_run_branch(s) for s in todo]
    else:
        with connect(scheduler, n_workers) as client:
            computed = client.gather(client.map(_run_branch, todo, pure=False))
    new = iter(computed)
    results = []
    for s, f in zip(specs, found, strict=True):
        if f is None:
            r = next(new)
            if cache:
                memo_store(KIND, s, r, __name__)
            results.append(r)
        else:
            results.append(f[0])
    lines = tuple(BranchLine(r["value"], np.array(r["speeds_rpm"]), np.array(r["stable"], dtype=bool),
                             np.array(r["radius"]), tuple((k, s, f) for k, s, f in r["events"]), r["end"],
                             r["message"]) for r in results)
    return BranchAtlas(p.name, p.units, lines, time.perf_counter() - t0)
