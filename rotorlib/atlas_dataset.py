"""An atlas's chunks assembled into one labelled :class:`xarray.Dataset` (:meth:`rotorlib.atlas.Study.dataset`).

The codes of its integer variables have their legends in ``flag_values`` / ``flag_meanings`` (CF style); -1: no
regime (see ``status``). Categories are coded when the dataset is assembled (a rotor named by its modes has its
own legend: "Naming" in :mod:`rotorlib.atlas`); :class:`CategoryLegend` reads their legend back.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from .errors import InputError
from .parameters import film_name
from .regimes import CATEGORIES, DECAY_FRACTION, KINDS

__all__ = ["CategoryLegend"]  # the dataset itself: rotorlib.atlas.Study.dataset

KIND_CODES = {k: i for i, k in enumerate(KINDS)}
STATUS_MEANINGS = ("not-computed", "ok", "contact", "newton-failure", "non-finite")  # codes -1, 0, 1, 2, 3
STATUS_NOT_COMPUTED = -1
FEATURE_SEP = ", "


@dataclass(frozen=True)
class CategoryLegend:
    """The legend of an atlas's ``category`` codes: the category of each code, in code order (-1, ``"none"``: no
    regime, first).

    Attributes
    ----------
    codes : tuple of int
    names : tuple of str
        The category of each of ``codes`` (:attr:`rotorlib.regimes.Regime.category`, or ``"none"``).

    Examples
    --------
    >>> import xarray as xr
    >>> ds = xr.Dataset({"category": ("speed_rpm", [0, 1, 2], {"flag_values": [-1, 0, 1, 2, 3, 4],
    ...                  "flag_meanings": "none synchronous mode_1_FW mode_1_FW+mode_2_FW decaying other"})})
    >>> legend = CategoryLegend.of(ds["category"])
    >>> legend.name(2), legend.categories[:2]
    ('mode 1 FW+mode 2 FW', ('synchronous', 'mode 1 FW'))
    """

    codes: tuple[int, ...]
    names: tuple[str, ...]

    @classmethod
    def of(cls, category: Any) -> CategoryLegend:
        """The legend of an atlas's ``category`` variable, from its ``flag_values`` / ``flag_meanings``."""
        meanings, values = category.attrs.get("flag_meanings"), category.attrs.get("flag_values")
        if meanings is None or values is None:
            raise InputError("onsets: the category variable has no flag_values / flag_meanings: allowed: a dataset "
                             "of rotorlib.atlas.Study.dataset")
        # CF flag meanings are words: a category's blanks were written as underscores (no category holds one)
        pairs = sorted(zip((int(v) for v in values), (m.replace("_", " ") for m in meanings.split()), strict=True))
        return cls(tuple(c for c, _ in pairs), tuple(n for _, n in pairs))

    @property
    def categories(self) -> tuple[str, ...]:
        """The categories of codes 0, 1, ... (every one a point can take)."""
        return tuple(n for c, n in zip(self.codes, self.names, strict=True) if c >= 0)

    def name(self, code: int) -> str:
        """The category of one code."""
        return self.names[self.codes.index(code)]


@dataclass
class Gathered:
    """The completed chunks' per-point values on the study's grid (NaN, -1 or '' where not computed), the natural
    frequencies they were named by and the naming rules they followed."""

    ints: dict[str, np.ndarray]
    floats: dict[str, np.ndarray]
    strings: dict[str, np.ndarray]
    fn_ref_hz: tuple[float, float]
    rules: set[str]


def gather(study: Any, entries: dict[str, dict[str, Any]]) -> Gathered:
    """Place every completed chunk of ``study`` (a :class:`~rotorlib.atlas.Study`) on its grid."""
    shape = (study.speeds_rpm.size, *(len(study.values[a]) for a in study.dims[1:]))
    ints = {k: np.full(shape, -1 if k != "period" else 0, dtype=np.int8)
            for k in ("kind", "category", "period", "status")}
    floats = {k: np.full(shape, np.nan) for k in ("sub_hz", "sub_amplitude", "fn1_hz", "fn2_hz", "growth_rate",
                                                  "line_ratio", "peak_to_peak", "newton_mean")}
    strings = {k: np.full(shape, "", dtype=object) for k in ("category", "features", "error", "fn1_mode",
                                                             "fn2_mode")}
    fn_ref_hz = None
    rules: set[str] = set()
    for c in study.chunks:
        if c.key not in entries:
            continue
        z = entries[c.key]
        meta = z["meta"]
        at = (c.speeds, *c.index)
        for k in ("kind", "period", "status"):  # the category is coded below, from its name
            ints[k][at] = z[k]
        for k in floats:
            floats[k][at] = z[k]
        for k in strings:
            strings[k][at] = meta[k]
        fn_ref_hz = fn_ref_hz or meta["fn_ref_hz"]
        rules.add(meta["references"])
    return Gathered(ints, floats, strings, tuple(fn_ref_hz or (math.nan, math.nan)), rules)


def labelled(study: Any, found: Gathered, by_modes: bool, code: str, complete: bool):
    """The dataset of :meth:`~rotorlib.atlas.Study.dataset`: ``found`` coded and labelled, the study's inputs in
    its attributes (``code``: the source key of the atlas's numerics; ``by_modes``: named by the modes at speed)."""
    import xarray as xr

    ints, floats, strings = dict(found.ints), dict(found.floats), dict(found.strings)
    legend = category_legend(strings["category"], by_modes)
    ints["category"] = np.vectorize(lambda c: legend.index(c) - 1 if c else -1, otypes=[np.int8])(
        strings.pop("category"))
    if not by_modes:  # the rig's dataset keeps its variables
        del strings["fn1_mode"], strings["fn2_mode"], floats["growth_rate"], floats["line_ratio"]

    def flags(codes: Sequence[str], low: int = -1) -> dict[str, Any]:
        return {"flag_values": np.arange(low, low + len(codes), dtype=np.int8), "flag_meanings": " ".join(codes)}

    dims = study.dims
    data = {
        "category": (dims, ints["category"], {"long_name": "regime category (rotorlib.regimes.Regime.category)",
                                              **flags([c.replace(" ", "_") for c in legend])}),
        "kind": (dims, ints["kind"], {"long_name": "kind of motion (rotorlib.regimes.KINDS)",
                                      **flags(("none", *KINDS))}),
        "period": (dims, ints["period"], {"long_name": "Poincare period n (0: not periodic, or failed)"}),
        "features": (dims, strings["features"].astype(str),
                     {"long_name": "named spectral components of the motion, paper order, ', '-separated"}),
        "sub_hz": (dims, floats["sub_hz"], {"units": "Hz", "long_name": "strongest subsynchronous line "
                                            "(NaN: none, or failed)"}),
        "sub_amplitude": (dims, floats["sub_amplitude"], {"units": "m", "long_name": "its amplitude (larger "
                                                          "of the journal x and y spectra)"}),
        "fn1_hz": (dims, floats["fn1_hz"], {"units": "Hz", "long_name": "line of the mode fn1_mode names (NaN: "
                                            "none)" if by_modes else "observed first-mode whirl/whip frequency "
                                            "(NaN: none)"}),
        "fn2_hz": (dims, floats["fn2_hz"], {"units": "Hz", "long_name": "line of the mode fn2_mode names (NaN: "
                                            "none)" if by_modes else "observed second-mode whirl/whip frequency "
                                            "(NaN: none)"}),
        "peak_to_peak": (dims, floats["peak_to_peak"], {"units": "m", "dof": study.dofs[1],
                                                        "long_name": "peak-to-peak of the journal y"}),
        "status": (dims, ints["status"], {"long_name": "integration status (rotorlib.newmark)",
                                          **flags(STATUS_MEANINGS)}),
        "error": (dims, strings["error"].astype(str), {"long_name": "why a failed point failed"}),
        "newton_mean": (dims, floats["newton_mean"], {"long_name": "mean Newton iterations per step"}),
    }
    if by_modes:
        for k in ("fn1_mode", "fn2_mode"):
            data[k] = (dims, strings[k].astype(str), {"long_name": f"the mode whose line {k[:3]}_hz is ('': "
                                                                   "none)"})
        data["growth_rate"] = (dims, floats["growth_rate"], {"units": "1/s", "long_name": "growth rate of the "
                                                             "strongest non-synchronous line (NaN: none)"})
        data["line_ratio"] = (dims, floats["line_ratio"], {"long_name": "its amplitude over the record's second "
                                                           "half relative to the first (below "
                                                           f"{DECAY_FRACTION}: decaying)"})
    coords: dict[str, Any] = {"speed_rpm": ("speed_rpm", study.speeds_rpm, {"units": "rev/min",
                                                                           "long_name": "shaft speed"})}
    for name, p in study.parameters.items():
        v, meta = study.values[name], {"units": p.units, "long_name": p.long_name}
        coords[name] = ((name,), np.array(v), meta) if name in dims else ((), v[0], meta)
    film = study.rotor.journals[study.film]
    attrs = {
        "title": f"rotorlib regime atlas of {study.rotor.name}",
        "rotor_name": study.rotor.name,
        "rotor": json.dumps(study.rotor.to_dict()),
        "rotor_fingerprint": study.rotor.fingerprint(),
        "parameters": "rotorlib.parameters names: " + ", ".join(study.parameters),
        **({"unbalance_convention": "me: every unbalance; phase_deg: the angle of unbalance 2 from unbalance 1's "
                                    "(paper: loading condition 1 = 0 deg, 2 = 180 deg)"}
           if {"me", "phase_deg"} & set(study.parameters) else {}),
        "film": film_name(study.rotor, study.film),
        "journal_node": film.node,
        "references": "modes" if by_modes else "at-rest",
        "fn1_ref_hz": float(found.fn_ref_hz[0]),
        "fn2_ref_hz": float(found.fn_ref_hz[1]),
        "code": code,
        "study_key": study.key,
        "complete": int(complete),
        **{k: v for k, v in study.settings.items()},
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)


def _mode_key(category: str) -> tuple:
    """Sort key of a category by modes: by the modes' numbers, forward before backward (``mode 2 FW`` before
    ``mode 10 FW``), single modes before pairs."""
    parts = [m.split() for m in category.split("+")]
    return len(parts), [(int(n), {"FW": 0, "BW": 1}.get(w, 2)) for _, n, w in parts]


def category_legend(categories: np.ndarray, by_modes: bool) -> list[str]:
    """Category names in code order, code -1 first (``"none"``): the paper's five, or for naming by modes
    ``synchronous``, the mode categories present, ``decaying``, ``other``."""
    if not by_modes:
        return ["none", *CATEGORIES]
    fixed = ("synchronous", "decaying", "other")
    present = {str(c) for c in np.ravel(categories) if c and c not in fixed}
    return ["none", "synchronous", *sorted(present, key=_mode_key), "decaying", "other"]
