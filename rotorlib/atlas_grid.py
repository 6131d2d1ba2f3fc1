"""An atlas's grid: its parameters resolved by name, their values (a sequence makes an axis), and its chunks.

:class:`rotorlib.atlas.Study` builds its grid here: the keyword parameters (the rig's aliases) and those of
``axes`` resolved to :mod:`rotorlib.parameters` names, each one's values checked, and the grid cut into chunks, each
keyed by every input of its task.
"""

from __future__ import annotations

import itertools
import math
import numbers
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from .cache import input_key
from .description import Rotor
from .errors import InputError
from .parameters import Parameter, apply, parameter

__all__: list[str] = []  # rotorlib.atlas's: Study


@dataclass(frozen=True)
class Chunk:
    """One task of a study: the speeds ``speeds`` (a slice of the speed axis) at one point of the other axes."""

    key: str
    index: tuple[int, ...]  # position on the varying axes (Study.dims[1:])
    params: dict[str, float]  # every grid parameter's value at this chunk, by name (Study.values' names)
    speeds: slice


def _default(rotor: Rotor, name: str) -> Any:
    """What a keyword parameter of :class:`Study` left at None stands for (None: not a parameter of the grid)."""
    if name == "phase_deg":
        return (0.0, 180.0) if len(rotor.unbalances) == 2 else None
    if name == "me":
        shared = {u.me for u in rotor.unbalances}
    else:
        shared = {getattr(j, name) for j in rotor.journals}
    return shared.pop() if len(shared) == 1 else None


def _values(name: str, v: Any, low: str) -> tuple[list[float], bool]:
    """A scalar fixes a parameter (scalar coordinate); a sequence makes it an axis. Returns (values, is_axis)."""
    is_axis = not isinstance(v, numbers.Real)
    try:
        vals = [float(x) for x in np.atleast_1d(np.asarray(v, dtype=float)).ravel()] if is_axis else [float(v)]
    except (TypeError, ValueError):
        raise InputError(f"Study: {name} = {v!r}: allowed: a number or a sequence of numbers") from None
    if isinstance(v, bool) or not vals or (is_axis and np.ndim(v) != 1):
        raise InputError(f"Study: {name} = {v!r}: allowed: a number or a non-empty 1-D sequence of numbers")
    ok = {"any": lambda x: True, ">= 0": lambda x: x >= 0, "> 0": lambda x: x > 0}[low]
    bad = [x for x in vals if not (math.isfinite(x) and ok(x))]
    if bad:
        raise InputError(f"Study: {name} holds {bad[0]!r}: allowed: finite numbers" + ("" if low == "any" else
                                                                                         f" {low}"))
    if len(set(vals)) != len(vals):
        raise InputError(f"Study: {name} = {vals}: allowed: distinct values (each labels a row of the atlas)")
    return vals, is_axis


def resolve(rotor: Rotor, keywords: Mapping[str, Any], axes: Mapping[str, Any]
            ) -> tuple[dict[str, Parameter], dict[str, list[float]], list[str]]:
    """The grid's parameters by canonical name in dataset order, the values of each, and the names that are axes.

    ``keywords`` are :class:`~rotorlib.atlas.Study`'s keyword parameters (None: the default), ``axes`` the
    parameters given by name (the speed taken out).
    """
    named = {n: parameter(rotor, n, "Study") for n in axes}
    given: dict[str, Any] = {}
    for name, v in keywords.items():
        if name in axes:
            if v is not None:
                raise InputError(f"Study: {name} given twice (as a keyword and in axes): allowed: one of them")
            continue  # the axes' place in the dataset order
        if v is None:  # the default, unless a name of `axes` sets the same value
            v = _default(rotor, name)
            if v is None or any(parameter(rotor, name, "Study").overlaps(p) for p in named.values()):
                continue
        given[name] = v
    given.update(axes)
    # by canonical name (bearing[B].viscosity is journal[B].viscosity): the dataset's coordinate names
    resolved = [(n, named.get(n) or parameter(rotor, n, "Study")) for n in given]
    for i, (a, pa) in enumerate(resolved):
        for b, pb in resolved[:i]:
            if pa.overlaps(pb):
                raise InputError(f"Study: parameters {b!r} and {a!r} set the same value of {rotor.name}: "
                                 "allowed: one of them")
    params = {p.name: p for _, p in resolved}
    given = {p.name: given[n] for n, p in resolved}
    values: dict[str, list[float]] = {}
    grid_axes = []
    for name, p in params.items():
        low = {"phase_deg": "any", "relative_phase": "any", "me": ">= 0"}.get(p.kind, "> 0")
        vals, is_axis = _values(name, given[name], low)
        values[name] = vals
        if is_axis:
            grid_axes.append(name)
    return params, values, grid_axes


def cut(rotor: Rotor, speeds: np.ndarray, values: Mapping[str, list[float]], grid_axes: list[str],
        slices: list[slice], head: Mapping[str, Any], settings: Mapping[str, Any]
        ) -> tuple[dict[str, dict[str, Any]], list[Chunk]]:
    """The chunks of the grid, one per slice of the speeds at every point of the axes, and each one's task (its
    inputs and key); ``head`` holds the code and the DOFs, ``settings`` the run's."""
    specs: dict[str, dict[str, Any]] = {}
    chunks: list[Chunk] = []
    for idx in itertools.product(*(range(len(values[a])) for a in grid_axes)):
        at = dict(zip(grid_axes, idx, strict=True))
        p = {name: values[name][at.get(name, 0)] for name in values}
        variant = apply(rotor, p, "Study")
        for sl in slices:
            # the variant holds every value of the description, those of the grid's parameters included: the
            # key covers every parameter, the speeds and the settings
            spec = {"code": head["code"], "rotor": variant.to_dict(),
                    "speeds_rpm": speeds[sl].tolist(), "dofs": list(head["dofs"]), **settings}
            key = input_key(spec)
            specs[key] = {**spec, "key": key}
            chunks.append(Chunk(key, idx, p, sl))
    return specs, chunks
