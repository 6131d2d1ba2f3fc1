"""Argument checks shared by the public functions: one line per refusal, naming the function, the argument, the
value and what is allowed (:class:`~rotorlib.errors.InputError`).

Each check returns the value in the form the code below it needs (a Python float, an int, a float array), so a
public function starts with a few lines such as ``speed = checks.speed_rpm(speed_rpm, "modal", zero=True)``.
Numpy scalars, 0-d arrays and Python ints are numbers like any other; strings, None, booleans, complex numbers,
lists and dicts are not (``np.asarray("3000", dtype=float)`` would quietly accept a string, so the checks look at
the type first).
"""

from __future__ import annotations

import inspect
import math
import numbers
import os
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np

from .errors import InputError

__all__ = ["choice", "finite", "fits_in_memory", "keywords", "pair", "positive_int", "real_array", "rotor",
           "speed_mask", "speed_rpm", "speeds", "text_sequence"]


def _fail(where: str, name: str, value: Any, allowed: str) -> InputError:
    shown = repr(value)
    if len(shown) > 80:
        shown = shown[:77] + "..."
    return InputError(f"{where}: {name} = {shown}: allowed: {allowed}")


def _real(value: Any) -> float | None:
    """The value as a Python float if it is one real number (numpy scalars and 0-d arrays too), else None."""
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, bool | np.bool_) or not isinstance(value, numbers.Real):
        return None
    return float(value)


def finite(value: Any, where: str, name: str, *, low: float | None = None, high: float | None = None,
           low_open: bool = False, high_open: bool = False, allowed: str | None = None) -> float:
    """A finite real number within optional bounds, as a float.

    Examples
    --------
    >>> finite(np.float32(0.5), "f", "ratio", low=0, high=1)
    0.5
    >>> finite("0.5", "f", "ratio")
    Traceback (most recent call last):
    ...
    rotorlib.errors.InputError: f: ratio = '0.5': allowed: a finite number
    >>> finite(0.0, "f", "ratio", low=0, low_open=True, high=1)
    Traceback (most recent call last):
    ...
    rotorlib.errors.InputError: f: ratio = 0.0: allowed: a finite number > 0 and <= 1
    """
    v = _real(value)
    bounds = []
    if low is not None:
        bounds.append(f"{'>' if low_open else '>='} {low:g}")
    if high is not None:
        bounds.append(f"{'<' if high_open else '<='} {high:g}")
    what = allowed or "a finite number" + (" " + " and ".join(bounds) if bounds else "")
    if v is None or not math.isfinite(v):
        raise _fail(where, name, value, what)
    if low is not None and (v < low or (low_open and v == low)):
        raise _fail(where, name, value, what)
    if high is not None and (v > high or (high_open and v == high)):
        raise _fail(where, name, value, what)
    return v


def contact_eccentricity(value: Any, where: str) -> float:
    """The eccentricity ratio counted as contact with the bearing wall: 0 < value <= 1, as a float.

    Examples
    --------
    >>> contact_eccentricity(np.float64(0.99), "sweep")
    0.99
    >>> contact_eccentricity(1.5, "sweep")
    Traceback (most recent call last):
    ...
    rotorlib.errors.InputError: sweep: contact_eccentricity = 1.5: allowed: 0 < value <= 1
    """
    return finite(value, where, "contact_eccentricity", low=0, low_open=True, high=1, allowed="0 < value <= 1")


def speed_rpm(value: Any, where: str, *, name: str = "speed_rpm", zero: bool = False) -> float:
    """One shaft speed in rev/min: finite and > 0 (>= 0 with ``zero=True``), as a float.

    Examples
    --------
    >>> speed_rpm(np.int64(3000), "modal")
    3000.0
    >>> speed_rpm([3000], "modal")
    Traceback (most recent call last):
    ...
    rotorlib.errors.InputError: modal: speed_rpm = [3000]: allowed: a speed > 0 rev/min (one finite number)
    """
    allowed = f"a speed {'>=' if zero else '>'} 0 rev/min (one finite number)"
    return finite(value, where, name, low=0.0, low_open=not zero, allowed=allowed)


def real_array(value: Any, where: str, name: str) -> np.ndarray:
    """A float array of any shape from numbers (not strings, booleans, None or ragged lists); values not checked.

    Examples
    --------
    >>> real_array([1, 2.5], "f", "x").tolist()
    [1.0, 2.5]
    >>> real_array(["1", "2"], "f", "x")
    Traceback (most recent call last):
    ...
    rotorlib.errors.InputError: f: x = ['1', '2']: allowed: real numbers (an array or a sequence of them)
    """
    allowed = "real numbers (an array or a sequence of them)"
    if isinstance(value, str | bytes | dict | set) or value is None:
        raise _fail(where, name, value, allowed)
    try:
        raw = np.asarray(value)
    except (TypeError, ValueError):  # ragged nested lists
        raise _fail(where, name, value, allowed) from None
    if raw.dtype.kind not in "iuf":  # b: booleans, U/S: strings, O: objects (None, ragged), c: complex
        raise _fail(where, name, value, allowed)
    return raw.astype(float)


def speeds(value: Any, where: str, *, name: str = "speeds_rpm", zero: bool = False, increasing: bool = False,
           min_size: int = 1) -> np.ndarray:
    """Speeds in rev/min: one number or a 1-D sequence (a ``range`` too), finite, > 0 (>= 0 with ``zero``).

    Examples
    --------
    >>> speeds(range(1000, 3001, 1000), "sweep").tolist()
    [1000.0, 2000.0, 3000.0]
    >>> speeds([1000, -5], "sweep")
    Traceback (most recent call last):
    ...
    rotorlib.errors.InputError: sweep: speeds_rpm[1] = -5.0: allowed: one or more finite speeds > 0 rev/min in a 1-D
    sequence
    """
    need = "one or more" if min_size <= 1 else f"{min_size} or more"
    allowed = (f"{need} finite speeds {'>=' if zero else '>'} 0 rev/min in a 1-D sequence"
               + (", strictly increasing" if increasing else ""))
    s = np.atleast_1d(real_array(list(value) if isinstance(value, range) else value, where, name))
    if s.ndim != 1 or s.size < min_size:
        raise InputError(f"{where}: {name} has shape {s.shape}: allowed: {allowed}")
    bad = ~np.isfinite(s) | ((s < 0) if zero else (s <= 0))
    if bad.any():
        i = int(np.argmax(bad))
        raise InputError(f"{where}: {name}[{i}] = {float(s[i])!r}: allowed: {allowed}")
    if increasing and s.size > 1 and np.any(np.diff(s) <= 0):
        i = int(np.argmax(np.diff(s) <= 0))
        raise InputError(f"{where}: {name}[{i + 1}] = {float(s[i + 1])!r} <= {name}[{i}] = {float(s[i])!r}: "
                         f"allowed: {allowed}")
    return s


def speed_mask(speeds: np.ndarray, speed_range: Sequence[float] | None, where: str) -> np.ndarray:
    """Which ``speeds`` lie in ``speed_range = (low, high)`` rev/min, both ends included (all for None): the
    ``speed_range`` argument checked against the speeds it selects from (at least one of them).

    Examples
    --------
    >>> speed_mask(np.array([1000.0, 2000.0, 3000.0]), (1500, 3000), "here").tolist()
    [False, True, True]
    >>> speed_mask(np.array([1000.0, 2000.0]), (5000, 6000), "here")
    Traceback (most recent call last):
    ...
    rotorlib.errors.InputError: here: speed_range = (5000, 6000) rev/min holds no speed: allowed: a range meeting the
    speeds (1000 to 2000 rev/min)
    """
    if speed_range is None:
        if len(speeds) == 0:
            raise InputError(f"{where}: no speeds: allowed: at least one speed")
        return np.ones(len(speeds), dtype=bool)
    try:
        lo, hi = (float(v) for v in speed_range)
    except (TypeError, ValueError):
        raise InputError(f"{where}: speed_range = {speed_range!r}: allowed: (low, high) in rev/min") from None
    if not (np.isfinite(lo) and np.isfinite(hi) and lo <= hi):
        raise InputError(f"{where}: speed_range = {speed_range!r}: allowed: finite (low, high) with low <= high")
    tol = 1e-9 * max(abs(hi), 1.0)
    mask = (speeds >= lo - tol) & (speeds <= hi + tol)
    if not mask.any():
        span = f"{speeds.min():g} to {speeds.max():g}" if len(speeds) else "none"
        raise InputError(f"{where}: speed_range = ({lo:g}, {hi:g}) rev/min holds no speed: allowed: a range meeting "
                         f"the speeds ({span} rev/min)")
    return mask


def positive_int(value: Any, where: str, name: str, *, low: int = 1) -> int:
    """A whole number >= ``low`` (numpy integers too; not a float, a string or a boolean), as an int.

    Examples
    --------
    >>> positive_int(np.int64(64), "integrate", "steps_per_rev", low=8)
    64
    >>> positive_int(64.0, "integrate", "steps_per_rev", low=8)
    Traceback (most recent call last):
    ...
    rotorlib.errors.InputError: integrate: steps_per_rev = 64.0: allowed: an integer >= 8
    """
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, bool | np.bool_) or not isinstance(value, numbers.Integral) or int(value) < low:
        raise _fail(where, name, value, f"an integer >= {low}")
    return int(value)


def choice(value: Any, allowed: Sequence[Any], where: str, name: str) -> Any:
    """``value`` if it is one of ``allowed`` (a string equals a string; other values must match in type too:
    ``1.0`` is not ``1``, ``True`` is not ``1``).

    Examples
    --------
    >>> choice("fem", ("lmm", "fem"), "build_model", "model")
    'fem'
    >>> choice("FEM", ("lmm", "fem"), "build_model", "model")
    Traceback (most recent call last):
    ...
    rotorlib.errors.InputError: build_model: model = 'FEM': allowed: one of ('lmm', 'fem')
    """
    for a in allowed:
        same_kind = isinstance(value, str) if isinstance(a, str) else type(value) is type(a)
        if same_kind and value == a:
            return value
    raise _fail(where, name, value, f"one of {tuple(allowed)}")


def pair(value: Any, where: str, name: str, *, increasing: bool = False, low: float | None = None,
         allowed: str | None = None) -> tuple[float, float]:
    """Two finite numbers (a tuple, list or array of two), optionally ``first < second`` and both >= ``low``.

    Examples
    --------
    >>> pair(np.array([300, 20000]), "threshold_speed", "speed_range_rpm", increasing=True, low=0)
    (300.0, 20000.0)
    >>> pair((1.0,), "threshold_speed", "band_hz")
    Traceback (most recent call last):
    ...
    rotorlib.errors.InputError: threshold_speed: band_hz = (1.0,): allowed: two finite numbers
    """
    what = allowed or "two finite numbers" + (", low < high" if increasing else "") + (
        f", both >= {low:g}" if low is not None else "")
    if isinstance(value, str | bytes | dict | set) or value is None:
        raise _fail(where, name, value, what)
    try:
        a = np.asarray(value)
    except (TypeError, ValueError):
        raise _fail(where, name, value, what) from None
    if a.shape != (2,) or a.dtype.kind not in "iuf" or not np.all(np.isfinite(a)):
        raise _fail(where, name, value, what)
    lo, hi = float(a[0]), float(a[1])
    if (increasing and not lo < hi) or (low is not None and min(lo, hi) < low):
        raise _fail(where, name, value, what)
    return lo, hi


def text_sequence(value: Any, where: str, name: str, *, allowed: str | None = None) -> tuple[str, ...]:
    """A sequence of strings (a list or tuple of DOF labels, say; a bare string is refused), as a tuple.

    Examples
    --------
    >>> text_sequence(["x4", "y4"], "unbalance_response", "dofs")
    ('x4', 'y4')
    >>> text_sequence("x4", "unbalance_response", "dofs")
    Traceback (most recent call last):
    ...
    rotorlib.errors.InputError: unbalance_response: dofs = 'x4': allowed: a list or tuple of strings
    """
    what = allowed or "a list or tuple of strings"
    if isinstance(value, str) or not isinstance(value, Sequence | np.ndarray):
        raise _fail(where, name, value, what)
    items = tuple(value)
    if not all(isinstance(v, str) for v in items):
        raise _fail(where, name, value, what)
    return items


def rotor(value: Any, where: str, *, model: bool = True) -> Any:
    """``value`` if it is a :class:`~rotorlib.description.Rotor` or (unless ``model=False``) a LinearModel.

    Examples
    --------
    >>> try:
    ...     rotor("data/rig.toml", "modal")
    ... except InputError as err:
    ...     print(str(err).split(" or ")[0])
    modal: rotor = 'data/rig.toml': allowed: a Rotor (rotorlib.load_rotor)
    """
    from .description import Rotor
    from .model import LinearModel

    if isinstance(value, Rotor) or (model and isinstance(value, LinearModel)):
        return value
    raise _fail(where, "rotor", value, "a Rotor (rotorlib.load_rotor)"
                + (" or a LinearModel (rotorlib.build_model)" if model else ""))


def _physical_memory() -> float:
    try:
        return float(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (AttributeError, ValueError, OSError):  # no sysconf (Windows): numpy's own MemoryError will do
        return math.inf


def fits_in_memory(n_floats: float, where: str, what: str) -> None:
    """Refuse a result of ``n_floats`` float64 values larger than this machine's memory, before computing it.

    Without this, ``revolutions=1e9`` reaches numpy as a bare MemoryError, or, a little smaller, swaps for hours.

    Examples
    --------
    >>> fits_in_memory(1e3, "integrate", "revolutions = 10")
    >>> try:
    ...     fits_in_memory(1e20, "integrate", "revolutions = 1e18")
    ... except InputError as err:
    ...     print(str(err).split(": allowed")[0])
    integrate: revolutions = 1e18 needs 8e+20 bytes for its record
    """
    need = 8.0 * n_floats
    have = _physical_memory()
    if need > have:
        raise InputError(f"{where}: {what} needs {need:.3g} bytes for its record: allowed: a record that fits in "
                         f"this machine's memory ({have:.3g} bytes; fewer revolutions, speeds or samples)")


def keywords(kwargs: Mapping[str, Any], fn: Callable[..., Any], where: str, taken: Sequence[str] = ()) -> None:
    """Refuse keyword arguments that ``fn`` (which they are passed on to) does not take, or that the caller
    passes itself (``taken``).

    Examples
    --------
    >>> def f(x, window="hann", *, n_max=8): ...
    >>> keywords({"n_max": 4, "window": "boxcar"}, f, "g", taken=("x",))
    >>> keywords({"nmax": 4}, f, "g", taken=("x",))
    Traceback (most recent call last):
    ...
    rotorlib.errors.InputError: g: unknown keyword 'nmax': allowed: the keywords of f: window, n_max
    """
    kinds = (inspect.Parameter.POSITIONAL_OR_KEYWORD, inspect.Parameter.KEYWORD_ONLY)
    known = [k for k, p in inspect.signature(fn).parameters.items() if p.kind in kinds and k not in taken]
    unknown = sorted(set(kwargs) - set(known))
    if unknown:
        raise InputError(f"{where}: unknown keyword {unknown[0]!r}: allowed: the keywords of {fn.__name__}: "
                         f"{', '.join(known)}")
