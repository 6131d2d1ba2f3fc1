"""The schema of a rotor description's tables and the checker that reads them (one-line errors).

Below :mod:`rotorlib.description` (whose ``Rotor.with_journal`` and ``with_unbalance`` check a variant as a file is
checked) and :mod:`rotorlib.rotor_file` (which reads a whole file). Each table's keys map to (python types,
required?, (check, what is allowed)); a check sees the converted value.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Mapping
from typing import Any

from .errors import RotorFileError

__all__: list[str] = []  # package-internal: the readers of a description use it

_REAL = numbers.Real  # numpy floats and ints too (a dictionary built by a script); bool is refused below
_INT = numbers.Integral

_POS = (lambda v: v > 0, "a number > 0")
_NONNEG = (lambda v: v >= 0, "a number >= 0")
_ANY_REAL = (lambda v: math.isfinite(v), "a finite number")
_POS_INT = (lambda v: v >= 1, "an integer >= 1")
_TEXT = (lambda v: True, "a string")

# a bearing coefficient: one number, or one per speed of the bearing's speeds_rpm table
_COEF = "coefficient"
# the key kinds: a real number > 0, >= 0 or any finite one; required (_REQ) or not; an optional string
_R_POS, _R_POS_REQ = (_REAL, False, _POS), (_REAL, True, _POS)
_R_NONNEG, _R_NONNEG_REQ = (_REAL, False, _NONNEG), (_REAL, True, _NONNEG)
_R_ANY = (_REAL, False, _ANY_REAL)
_C_NONNEG, _C_NONNEG_REQ, _C_ANY = (_COEF, False, _NONNEG), (_COEF, True, _NONNEG), (_COEF, False, _ANY_REAL)
_STR = (str, False, _TEXT)
# where a station sits: a node number or an axial position (m from the left end of the first section); every
# table may name its source
_STATION = {"node": (_INT, False, _POS_INT), "z": _R_NONNEG}
_SOURCE = {"source": _STR}
_FILM = {**_STATION, "model": _STR, "label": _STR, "diameter": _R_POS_REQ, "length": _R_POS_REQ,
         "clearance": _R_POS_REQ, "viscosity": _R_POS_REQ,
         "spring": (dict, False, (lambda v: True, "a table {kxx, kyy, cxx, cyy, ...}")), **_SOURCE}
_LINEAR = {**_STATION, "model": _STR, "label": _STR, "kxx": _C_NONNEG_REQ, "kyy": _C_NONNEG_REQ, "kxy": _C_ANY,
           "kyx": _C_ANY, "cxx": _C_NONNEG, "cyy": _C_NONNEG, "cxy": _C_ANY, "cyx": _C_ANY,
           "speeds_rpm": (list, False, (lambda v: True, "a list")), **_SOURCE}

_SCHEMA: dict[str, dict[str, tuple]] = {
    "rotor": {"name": (str, True, _TEXT), "description": _STR, "gravity": _R_NONNEG, **_SOURCE},
    "sections": {"length": _R_POS_REQ, "outer_diameter": _R_POS_REQ, "inner_diameter": _R_NONNEG, "E": _R_POS_REQ,
                 "G": _R_POS_REQ, "density": _R_NONNEG_REQ, "elements": (_INT, False, _POS_INT),
                 "lmm": (bool, False, (lambda v: True, "true or false")), **_SOURCE},
    "points": {**_STATION, "label": _STR, "mass": _R_POS, "Jd": _R_NONNEG, "Jp": _R_NONNEG,
               "outer_diameter": _R_POS, "inner_diameter": _R_NONNEG, "width": _R_POS, "density": _R_POS,
               **_SOURCE},
    "bearings": _LINEAR,
    "film": _FILM,
    "journal": dict(_FILM),
    "spring": {k: v for k, v in _LINEAR.items() if k not in ("node", "z", "model", "label")},
    "unbalance": {**_STATION, "me": _R_NONNEG_REQ, "phase_deg": _R_ANY, **_SOURCE},
    "loads": {**_STATION, "label": _STR, "fx": _R_ANY, "fy": _R_ANY, **_SOURCE},
    "damping": {"ratios": (list, True, (lambda v: True, "two ratios in (0, 1)")),
                "modes": (list, False, (lambda v: True, "two distinct mode numbers >= 1")), **_SOURCE},
    "lmm": {"shaft_mass": (str, False, (lambda v: v in ("massless", "lumped"), '"massless" or "lumped"')),
            **_SOURCE},
}
_TOP = {"rotor": dict, "sections": list, "points": list, "bearings": list, "journal": dict, "unbalance": list,
        "loads": list, "damping": dict, "lmm": dict}
_REQUIRED_TOP = ("rotor", "sections")


class _Checker:
    """Reads tables of a description, raising one-line errors that name file, key, value and what is allowed."""

    def __init__(self, where: str):
        self.where = where

    def fail(self, key: str, value: Any, allowed: str) -> RotorFileError:
        shown = "(missing)" if value is _MISSING else repr(value)
        return RotorFileError(f"{self.where}: {key} = {shown}: allowed: {allowed}")

    def table(self, schema_name: str, data: Any, key: str) -> dict[str, Any]:
        if not isinstance(data, Mapping):
            raise self.fail(key, data, "a table")
        schema = _SCHEMA[schema_name]
        for k in data:
            if k not in schema:
                raise self.fail(f"{key}.{k}", data[k], f"one of the keys {', '.join(schema)}")
        out: dict[str, Any] = {}
        for k, (types, required, (check, allowed)) in schema.items():
            if k not in data:
                if required:
                    raise self.fail(f"{key}.{k}", _MISSING, f"{allowed} (this key is required)")
                continue
            v = data[k]
            if types is _COEF:
                out[k] = self.coefficient(f"{key}.{k}", v, check, allowed)
                continue
            # bool is an int in Python; a number field must not accept true/false
            ok_type = isinstance(v, types) and (types is bool or not isinstance(v, bool))
            if not ok_type:
                raise self.fail(f"{key}.{k}", v, allowed)
            if types is _REAL and not math.isfinite(v):
                raise self.fail(f"{key}.{k}", v, allowed)
            if not check(v):
                raise self.fail(f"{key}.{k}", v, allowed)
            out[k] = float(v) if types is _REAL else int(v) if types is _INT else v
        return out

    def coefficient(self, key: str, v: Any, check: Callable[[float], bool], allowed: str) -> float | tuple[float, ...]:
        """A bearing coefficient: one number, or a list of them (one per speed of the bearing's table)."""
        values = v if isinstance(v, list) else [v]
        for x in values:
            if not isinstance(x, _REAL) or isinstance(x, bool) or not math.isfinite(x) or not check(x):
                raise self.fail(key, v, f"{allowed}, or a list of them (one per speed of speeds_rpm)")
        if not isinstance(v, list):
            return float(v)
        if not values:
            raise self.fail(key, v, f"{allowed}, or a non-empty list of them (one per speed of speeds_rpm)")
        return tuple(float(x) for x in values)


_MISSING = object()


def _plain(value: Any) -> Any:
    """A numpy scalar as the Python number the checks expect (a bool stays a bool: refused)."""
    return value.item() if hasattr(value, "item") and not isinstance(value, bool) else value


def _check_clearance(ck: _Checker, t: dict[str, Any], key: str) -> None:
    """A radial clearance at least the journal's radius leaves no journal in the bore: refuse it."""
    radius = t["diameter"] / 2
    if t["clearance"] >= radius:
        raise ck.fail(f"{key}.clearance", t["clearance"], f"a radial clearance less than the journal radius "
                                                           f"diameter / 2 = {radius:g} m (about 1e-3 of it in "
                                                           "practice)")
