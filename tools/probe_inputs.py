"""Probe rotorlib with bad input and faults, and classify what each probe gets back (issue #13, finding group 5).

Every probe is one call: a broken rotor description (each key of the rig with a wrong type, sign, NaN, inf, a huge
or tiny value, missing, or duplicated; a BOM, bad TOML), a bad argument to a public function (wrong type, NaN,
inf, negative, zero, empty, wrong shape, unknown name), a valid value in a form a user may pass (numpy scalars,
0-d arrays, arrays, Python ints), or a fault (contact with the bearing wall, an unusable cache). Each runs in this
process under a time limit (``signal.alarm``) with warnings recorded, and gets one outcome:

``fine``            it returned and nothing was due (for a valid input: a finite result);
``clear error``     a :class:`~rotorlib.errors.RotorlibError` in one line naming the offending key or argument;
``warned``          it returned with a warning naming the key, where the value looks like a unit slip;
``misleading``      a RotorlibError that does not name the key or argument (or spans lines), or a warning for a
                    valid input;
``refused valid``   a RotorlibError for a valid value;
``silent wrong``    it returned where an error or a warning was due, or returned NaN/inf for valid input;
``raw traceback``   any other exception (TypeError, AttributeError, ...);
``hang``            the time limit passed;
``data loss``       finished work thrown away (a computed sweep lost to an unusable cache).

Run ``python tools/probe_inputs.py`` (``--limit SECONDS``, ``--show OUTCOME`` lists the probes of an outcome,
``--all`` lists every probe); ``tests/test_bad_input.py`` runs the same list.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import math
import signal
import sys
import tempfile
import time
import tomllib
import warnings
from collections import Counter
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

import rotorlib as rl  # noqa: E402
from rotorlib import errors, paths  # noqa: E402
from rotorlib.bearings import short  # noqa: E402
from rotorlib.paper import rig as paper_rig  # noqa: E402

OUTCOMES = ("fine", "clear error", "warned", "misleading", "refused valid", "silent wrong", "raw traceback", "hang",
            "data loss")
BAD = ("silent wrong", "raw traceback", "hang", "data loss")


@dataclass
class Probe:
    """One call and what it is owed.

    ``expect``: ``"error"`` (an error is due), ``"warn"`` (a warning or an error is due: the value looks like a
    unit slip), ``"fine"`` (a valid input: must return a finite result), ``"either"`` (an error or a finite
    result), ``"keep"`` (a fault that must not throw finished work away). ``names``: what a clear message
    names (any one of them, case-insensitive). ``check``: a result test for valid input (default: finite).
    """

    category: str
    name: str
    call: Callable[[Fixtures], Any]
    expect: str
    names: tuple[str, ...] = ()
    check: Callable[[Any], bool] | None = None


@dataclass
class Outcome:
    probe: Probe
    outcome: str
    detail: str = ""
    seconds: float = 0.0


class Fixtures:
    """The rotors, models and small sweep that probes share (built once, on first use)."""

    def __init__(self, tmp: Path):
        self.tmp = tmp

    @cached_property
    def rig(self) -> rl.Rotor:
        return rl.load_rotor("data/rig.toml")

    @cached_property
    def case1(self) -> rl.Rotor:
        return rl.load_rotor("data/case1_friswell.toml")

    @cached_property
    def model(self) -> rl.LinearModel:
        return rl.build_model(self.rig, "lmm", "oil")

    @cached_property
    def orbit(self) -> rl.PeriodicOrbit:
        return rl.periodic_orbit(self.rig, 3000.0, steps_per_rev=32)

    @cached_property
    def small_sweep(self) -> rl.Sweep:
        return rl.sweep(self.rig, [3000, 4000], revolutions=16, discard=0, steps_per_rev=64, cache=False)

    def parsed(self, name: str = "rig.toml") -> dict[str, Any]:
        return tomllib.loads((paths.DATA / name).read_text(encoding="utf-8"))

    def file(self, name: str, content: bytes | str) -> Path:
        p = self.tmp / name
        p.write_bytes(content.encode() if isinstance(content, str) else content)
        return p


# ------------------------------------------------------------------------------------------------------------
# Result checks
# ------------------------------------------------------------------------------------------------------------

def finite(obj: Any, depth: int = 0) -> bool:
    """Whether every number in a result is finite (arrays, floats, tuples, dataclass fields one level down)."""
    if isinstance(obj, bool | str | type(None)):
        return True
    if isinstance(obj, int | float | complex | np.number):
        return bool(np.isfinite(obj))
    if isinstance(obj, np.ndarray):
        return obj.dtype.kind not in "fc" or bool(np.all(np.isfinite(obj)))
    if isinstance(obj, tuple | list) and depth < 2:
        return all(finite(v, depth + 1) for v in obj)
    if hasattr(obj, "__dataclass_fields__") and depth < 1:
        return all(finite(getattr(obj, k), depth + 1) for k in obj.__dataclass_fields__
                   if k not in ("model", "rotor", "inputs", "errors"))
    return True


def f1_hz(rotor: rl.Rotor) -> float:
    return float(rl.modal(rotor, 0.0).frequencies_hz[0])


# ------------------------------------------------------------------------------------------------------------
# The probes
# ------------------------------------------------------------------------------------------------------------

def _mutated(fx: Fixtures, mutate: Callable[[dict], None], name: str = "rig.toml") -> rl.Rotor:
    data = fx.parsed(name)
    mutate(data)
    return rl.rotor_from_dict(data, where=name)


def _loading(mutate: Callable[[dict], None]) -> Callable[[Fixtures], rl.Rotor]:
    return lambda fx: _mutated(fx, mutate)


def _setter(table: str, index: int | None, key: str, value: Any) -> Callable[[dict], None]:
    def mutate(d: dict) -> None:
        t = d[table] if index is None else d[table][index]
        if value is _DELETE:
            del t[key]
        else:
            t[key] = value
    return mutate


_DELETE = object()

# (table, index, key, plausible value, kind): kind "pos" (> 0), "nonneg" (>= 0), "int" (node/count), "any"
_FILE_KEYS = [
    ("rotor", None, "gravity", 9.81, "nonneg"),
    ("sections", 1, "length", 0.182514, "pos"),
    ("sections", 1, "outer_diameter", 0.010, "pos"),
    ("sections", 1, "E", 210e9, "pos"),
    ("sections", 1, "G", 80.769e9, "pos"),
    ("sections", 1, "density", 7800.0, "nonneg"),
    ("sections", 1, "elements", 7, "int"),
    ("points", 2, "mass", 0.5919, "pos"),
    ("points", 2, "Jd", 2.478e-4, "nonneg"),
    ("points", 2, "Jp", 4.735e-4, "nonneg"),
    ("points", 2, "node", 3, "int"),
    ("bearings", 0, "kxx", 2e8, "nonneg"),
    ("bearings", 0, "cyy", 2e3, "nonneg"),
    ("bearings", 0, "node", 2, "int"),
    ("journal", None, "diameter", 0.025, "pos"),
    ("journal", None, "length", 0.010, "pos"),
    ("journal", None, "clearance", 0.3e-3, "pos"),
    ("journal", None, "viscosity", 0.04, "pos"),
    ("journal", None, "node", 5, "int"),
    ("unbalance", 0, "me", 1.1838e-4, "nonneg"),
    ("unbalance", 0, "phase_deg", 0.0, "any"),
    ("unbalance", 0, "node", 3, "int"),
]
_REQUIRED = {"length", "outer_diameter", "E", "G", "density", "node", "kxx", "diameter", "clearance", "viscosity",
             "me"}
# Unit slips: the value a user might type in another unit (what the unit would have been), which must warn
_SLIPS = {
    "gravity": [(981.0, "cm/s^2")],
    "length": [(182.514, "mm")],
    "outer_diameter": [(10.0, "mm: the 10 m shaft of the issue"), (1e-5, "um")],
    "E": [(210.0, "GPa"), (210e3, "MPa")],
    "density": [(7.8, "g/cm^3"), (7.8e6, "g/m^3")],
    "mass": [(591.9, "g")],
    "Jd": [(247.8, "kg mm^2 ... as kg m^2")],
    "Jp": [(473.5, "kg mm^2 ... as kg m^2")],
    "kxx": [(2e14, "N/um as N/m")],
    "diameter": [(25.0, "mm")],
    "length.journal": [(10.0, "mm")],
    "clearance": [(0.3, "mm"), (0.3e-7, "um as mm")],
    "viscosity": [(40.0, "cP / mPa s")],
    "me": [(118.38, "g mm")],
}


def _key(table: str, index: int | None, key: str) -> str:
    return f"{table}.{key}" if index is None else f"{table}[{index + 1}].{key}"


def file_probes() -> Iterator[Probe]:
    """Each key of the rig broken in each way; duplicates; unit slips; whole-file faults."""
    for table, index, key, good, kind in _FILE_KEYS:
        k = _key(table, index, key)
        bad: list[tuple[str, Any]] = [("string", str(good)), ("bool", True), ("list", [good]), ("table", {"v": good})]
        if kind != "int":
            bad += [("NaN", math.nan), ("inf", math.inf), ("-inf", -math.inf)]
        if kind in ("pos", "nonneg", "int"):
            bad += [("negative", -abs(good) if good else -1.0)]
        if kind in ("pos", "int"):
            bad += [("zero", 0 if kind == "int" else 0.0)]
        if kind == "int":
            bad += [("float", float(good)), ("huge", 10**6)]
        if kind != "int" and good:
            bad += [("1e300", 1e300 * (1 if good > 0 else -1))]
        for what, v in bad:
            # absurd sizes (1e300, a million elements) are valid numbers: a warning is due, or an error
            due = "warn" if what == "1e300" or (key == "elements" and what == "huge") else "error"
            yield Probe("file", f"{k} {what}", _loading(_setter(table, index, key, v)),
                        due, (k,))
        if key in _REQUIRED:
            yield Probe("file", f"{k} missing", _loading(_setter(table, index, key, _DELETE)),
                        "error", (k,))
        slips = _SLIPS.get(f"{key}.journal" if table == "journal" and key == "length" else key, [])
        for v, unit in slips:
            yield Probe("file", f"{k} = {v:g} (a unit slip: {unit})",
                        _loading(_setter(table, index, key, v)), "warn", (k,))
    yield Probe("file", "sections[2].E = 1e30", lambda fx: _mutated(fx, _setter("sections", 1, "E", 1e30)),
                "error", ("sections[2].E",))
    yield Probe("file", "sections[2].E = 1e30 with G = E / 2.6",
                lambda fx: _mutated(fx, lambda d: d["sections"][1].update(E=1e30, G=1e30 / 2.6)),
                "warn", ("sections[2].E",))
    yield Probe("file", "sections[2].length tiny (1e-300)",
                lambda fx: _mutated(fx, _setter("sections", 1, "length", 1e-300)), "warn", ("sections[2].length",))
    yield Probe("file", "journal.clearance = 20 mm (> journal radius)",
                lambda fx: _mutated(fx, _setter("journal", None, "clearance", 0.02)), "error", ("journal.clearance",))
    yield Probe("file", "journal.clearance = journal radius",
                lambda fx: _mutated(fx, _setter("journal", None, "clearance", 0.0125)), "error",
                ("journal.clearance",))
    yield Probe("file", "journal.length = 1 m (L/D = 40)",
                lambda fx: _mutated(fx, _setter("journal", None, "length", 1.0)), "warn", ("journal.length",))
    # duplicates at one station: summed silently before (disc 1 twice: f1 28.36 -> 23.05 Hz)
    for table, i, key in (("points", 2, "points[6].node"), ("bearings", 0, "bearings[2].node"),
                          ("unbalance", 0, "unbalance[3].node")):
        yield Probe("file", f"{table}[{i + 1}] listed twice",
                    lambda fx, t=table, i=i: _mutated(fx, lambda d: d[t].append(dict(d[t][i]))), "error",
                    (key,))
    yield Probe("file", "two points at node 3, different masses",
                lambda fx: _mutated(fx, lambda d: d["points"].append({"node": 3, "mass": 0.1})), "error",
                ("points[6].node",))
    yield Probe("file", "two unbalances at node 4, different phases",
                lambda fx: _mutated(fx, lambda d: d["unbalance"].append({"node": 4, "me": 1e-5, "phase_deg": 90.0})),
                "error", ("unbalance[3].node",))
    yield Probe("file", "damping.ratios NaN", _loading(_setter("damping", None, "ratios", [math.nan, 0.04])),
                "error", ("damping.ratios",))
    yield Probe("file", "damping.modes [1, 40] (too few modes)",
                lambda fx: rl.build_model(_mutated(fx, _setter("damping", None, "modes", [1, 40]))), "error",
                ("damping.modes",))
    yield Probe("file", "lmm.shaft_mass 'Lumped'",
                lambda fx: _mutated(fx, _setter("lmm", None, "shaft_mass", "Lumped")), "error", ("lmm.shaft_mass",))
    yield Probe("file", "rotor.name missing", lambda fx: _mutated(fx, _setter("rotor", None, "name", _DELETE)),
                "error", ("rotor.name",))
    yield Probe("file", "rotor.name a number", lambda fx: _mutated(fx, _setter("rotor", None, "name", 3)),
                "error", ("rotor.name",))
    yield Probe("file", "sections empty", lambda fx: _mutated(fx, lambda d: d.update(sections=[])), "error",
                ("sections",))
    yield Probe("file", "no sections table", lambda fx: _mutated(fx, lambda d: d.pop("sections")), "error",
                ("sections",))
    yield Probe("file", "journal.spring.kxx NaN",
                lambda fx: _mutated(fx, lambda d: d["journal"]["spring"].update(kxx=math.nan)), "error",
                ("journal.spring.kxx",))
    yield Probe("file", "a section's G = E (Poisson ratio -0.5)",
                lambda fx: _mutated(fx, _setter("sections", 1, "G", 210e9)), "either", ("sections[2].G",))
    # numpy values from a script building the dictionary are valid
    yield Probe("file", "rotor_from_dict with np.float64 lengths",
                lambda fx: _mutated(fx, lambda d: [s.update(length=np.float64(s["length"])) for s in d["sections"]]),
                "fine", check=lambda r: abs(f1_hz(r) - 28.6) < 0.1)
    yield Probe("file", "rotor_from_dict with np.int64 nodes",
                lambda fx: _mutated(fx, lambda d: [p.update(node=np.int64(p["node"])) for p in d["points"]]),
                "fine", check=lambda r: abs(f1_hz(r) - 28.6) < 0.1)
    yield Probe("file", "rotor_from_dict with Python int moduli",
                lambda fx: _mutated(fx, lambda d: [s.update(E=210_000_000_000) for s in d["sections"]]), "fine",
                check=lambda r: abs(f1_hz(r) - 28.6) < 0.1)
    # whole files
    rig_text = (paths.DATA / "rig.toml").read_text(encoding="utf-8")
    marked = b"\xef\xbb\xbf" + rig_text.encode()  # the file name must not say "bom": the message has to
    yield Probe("file", "UTF-8 BOM", lambda fx: rl.load_rotor(fx.file("marked.toml", marked)), "error",
                ("BOM", "byte order mark"))
    yield Probe("file", "bad TOML (no '=')",
                lambda fx: rl.load_rotor(fx.file("bad.toml", rig_text.replace("clearance = 0.3e-3",
                                                                             "clearance 0.3e-3"))),
                "error", ("line",))
    yield Probe("file", "bad TOML (duplicate key)",
                lambda fx: rl.load_rotor(fx.file("dup.toml", rig_text.replace(
                    "clearance = 0.3e-3", "clearance = 0.3e-3\nclearance = 0.2e-3"))),
                "error", ("clearance",))
    yield Probe("file", "empty file", lambda fx: rl.load_rotor(fx.file("empty.toml", b"")), "error", ("rotor",))
    yield Probe("file", "binary file", lambda fx: rl.load_rotor(fx.file("bin.toml", bytes(range(256)))), "error",
                ("bin.toml",))
    latin = "[rotor]\nname = 'M\xfcller'\n".encode("latin-1")
    yield Probe("file", "Latin-1 file", lambda fx: rl.load_rotor(fx.file("latin.toml", latin)), "error",
                ("latin.toml",))
    yield Probe("file", "a directory", lambda fx: rl.load_rotor(fx.tmp), "error", ("cannot be read", "directory"))
    yield Probe("file", "no such file", lambda fx: rl.load_rotor(fx.tmp / "nope.toml"), "error", ("nope.toml",))
    yield Probe("file", "path None", lambda fx: rl.load_rotor(None), "error", ("path",))
    yield Probe("file", "path an int", lambda fx: rl.load_rotor(3), "error", ("path",))
    yield Probe("file", "path a list", lambda fx: rl.load_rotor(["data/rig.toml"]), "error", ("path",))
    yield Probe("file", "rotor_from_dict(None)", lambda fx: rl.rotor_from_dict(None), "error", ("top level",))
    yield Probe("file", "rotor_from_dict(a list)", lambda fx: rl.rotor_from_dict([1, 2]), "error", ("top level",))
    yield Probe("file", "rotor_from_dict(where=3)", lambda fx: rl.rotor_from_dict(fx.parsed(), where=3), "either",
                ("where",))
    yield from new_key_probes()


# --- the keys of issue #14 (bearings as elements, stations by z, loads), on the Jeffcott rotor ---------------

_JEFFCOTT = "jeffcott_two_journals.toml"


def _jeffcott_all(d: dict) -> None:
    """The Jeffcott rotor (films A at z = 0, B at z = 1 m) with every new key present: bearings[3] a tabulated,
    cross-coupled linear bearing at z = 0.5 m, loads[1] a load there."""
    d["bearings"].append({"z": 0.5, "model": "linear", "label": "seal", "speeds_rpm": [1000.0, 5000.0],
                          "kxx": [1e6, 2e6], "kyy": 1e6, "kxy": 3e5, "kyx": -3e5, "cxy": 10.0, "cyx": -10.0})
    d["loads"] = [{"z": 0.5, "fx": 150.0, "fy": -200.0, "label": "gear"}]


def _jeffcott(mutate: Callable[[dict], None] | None = None) -> Callable[[Fixtures], rl.Rotor]:
    def call(fx: Fixtures) -> rl.Rotor:
        data = fx.parsed(_JEFFCOTT)
        _jeffcott_all(data)
        if mutate is not None:
            mutate(data)
        return rl.rotor_from_dict(data, where=_JEFFCOTT)
    return call


# (table, index, key, valid value, kind)
_NEW_KEYS = [
    ("bearings", 0, "model", "short", "choice"),
    ("bearings", 2, "model", "linear", "choice"),
    ("bearings", 0, "label", "A", "text"),
    ("loads", 0, "label", "gear", "text"),
    ("bearings", 0, "z", 0.0, "z"),
    ("bearings", 2, "z", 0.5, "z"),
    ("points", 1, "z", 0.5, "z"),
    ("unbalance", 0, "z", 0.5, "z"),
    ("loads", 0, "z", 0.5, "z"),
    ("loads", 0, "fx", 150.0, "force"),
    ("loads", 0, "fy", -200.0, "force"),
    ("bearings", 2, "kxy", 3e5, "coefficient"),
    ("bearings", 2, "kyx", -3e5, "coefficient"),
    ("bearings", 2, "cxy", 10.0, "coefficient"),
    ("bearings", 2, "cyx", -10.0, "coefficient"),
    ("bearings", 2, "kxx", [1e6, 2e6], "table"),
    ("bearings", 2, "speeds_rpm", [1000.0, 5000.0], "speeds"),
]
_NEW_BAD: dict[str, list[tuple[str, Any]]] = {
    "choice": [("unknown", "long"), ("capitalised", "Short"), ("a number", 3), ("bool", True), ("list", ["short"]),
               ("empty", "")],
    "text": [("a number", 3), ("bool", True), ("list", ["A"]), ("table", {"v": "A"})],
    "z": [("string", "0.5"), ("bool", True), ("list", [0.5]), ("table", {"v": 0.5}), ("NaN", math.nan),
          ("inf", math.inf), ("-inf", -math.inf), ("before the shaft", -0.1), ("beyond the shaft", 1.5)],
    "force": [("string", "150"), ("bool", True), ("list", [150.0]), ("table", {"v": 150.0}), ("NaN", math.nan),
              ("inf", math.inf), ("-inf", -math.inf)],
    "coefficient": [("string", "1e5"), ("bool", True), ("table", {"v": 1.0}), ("NaN", math.nan), ("inf", math.inf),
                    ("-inf", -math.inf), ("list of one for two speeds", [1.0]), ("list of three", [1.0, 2.0, 3.0])],
    "table": [("too short", [1e6]), ("too long", [1e6, 2e6, 3e6]), ("a string inside", [1e6, "2e6"]),
              ("NaN inside", [1e6, math.nan]), ("negative inside", [1e6, -2e6]), ("empty", [])],
    "speeds": [("a number", 3000.0), ("empty", []), ("one speed", [1000.0]), ("decreasing", [5000.0, 1000.0]),
               ("repeated", [1000.0, 1000.0]), ("strings", ["1000", "5000"]), ("NaN inside", [math.nan, 5000.0]),
               ("negative inside", [-1.0, 5000.0]), ("a table", {"v": 1000.0})],
}


def new_key_probes() -> Iterator[Probe]:
    """Each new key broken in each way; two bearings at one station; the film's validity range; valid forms."""
    for table, index, key, _good, kind in _NEW_KEYS:
        k = _key(table, index, key)
        for what, v in _NEW_BAD[kind]:
            yield Probe("file", f"{_JEFFCOTT}: {k} {what}", _jeffcott(_setter(table, index, key, v)), "error", (k,))
    yield Probe("file", f"{_JEFFCOTT}: bearings[3].speeds_rpm missing (lists stay)",
                _jeffcott(_setter("bearings", 2, "speeds_rpm", _DELETE)), "error", ("bearings[3].kxx",))
    yield Probe("file", f"{_JEFFCOTT}: loads[1] with neither fx nor fy",
                _jeffcott(lambda d: d["loads"][0].pop("fx") and d["loads"][0].pop("fy")), "error", ("loads[1]",))
    yield Probe("file", f"{_JEFFCOTT}: a film with a linear bearing's key",
                _jeffcott(_setter("bearings", 0, "kxx", 1e6)), "error", ("bearings[1].kxx",))
    yield Probe("file", f"{_JEFFCOTT}: bearings[1] and bearings[2] labelled alike",
                _jeffcott(_setter("bearings", 1, "label", "A")), "error", ("bearings[2].label",))
    # two bearings at one station: by z and by node, film beside film and linear beside film
    yield Probe("file", f"{_JEFFCOTT}: two films at z = 0", _jeffcott(_setter("bearings", 1, "z", 0.0)), "error",
                ("bearings[2].z",))
    yield Probe("file", f"{_JEFFCOTT}: two films at node 1",
                _jeffcott(lambda d: d["bearings"][1].pop("z") and d["bearings"][1].update(node=1)), "error",
                ("bearings[2].node",))
    yield Probe("file", f"{_JEFFCOTT}: a linear bearing at a film's z", _jeffcott(_setter("bearings", 2, "z", 1.0)),
                "error", ("bearings[3].z",))
    yield Probe("file", f"{_JEFFCOTT}: a linear bearing at a film's node",
                _jeffcott(lambda d: d["bearings"][2].pop("z") and d["bearings"][2].update(node=1)), "error",
                ("bearings[3].node",))
    yield Probe("file", f"{_JEFFCOTT}: a point by node and by z",
                _jeffcott(_setter("points", 1, "node", 2)), "error", ("points[2].node",))
    yield Probe("file", "rig.toml: an unbalance on the FEM-only stub by z",
                lambda fx: _mutated(fx, lambda d: d["unbalance"][0].pop("node") and d["unbalance"][0].update(z=0.65)),
                "error", ("unbalance[1].z",))
    yield Probe("file", "rig.toml: [journal] model = 'linear'", _loading(_setter("journal", None, "model", "linear")),
                "error", ("journal.model",))
    # beyond the short-bearing film's range: a warning stating the expected error, not an error
    yield Probe("file", f"{_JEFFCOTT}: bearings[2].length = 0.03 (L/D = 0.6)",
                _jeffcott(_setter("bearings", 1, "length", 0.03)), "warn", ("bearings[2]",))
    # valid forms
    yield Probe("valid", f"{_JEFFCOTT}: every new key", _jeffcott(), "fine",
                check=lambda r: r.n_nodes == 3 and len(r.journals) == 2 and r.loads[0].fy == -200.0)
    yield Probe("valid", f"{_JEFFCOTT}: z as np.float64 and Python int",
                _jeffcott(lambda d: [d["points"][1].update(z=np.float64(0.5)), d["bearings"][1].update(z=1)]), "fine",
                check=lambda r: [j.node for j in r.journals] == [1, 3])
    yield Probe("valid", f"{_JEFFCOTT}: a station inside a section (split)",
                _jeffcott(lambda d: d["unbalance"][0].update(z=0.25)), "fine", check=lambda r: r.n_nodes == 4)
    yield Probe("valid", f"{_JEFFCOTT}: speeds_rpm from 0 rev/min",
                _jeffcott(_setter("bearings", 2, "speeds_rpm", [0, 5000])), "fine",
                check=lambda r: r.bearings[0].coefficients(0.0)[0][0, 0] == 1e6)


# --- arguments --------------------------------------------------------------------------------------------

# wrong values for a speed in rev/min; each must be refused naming the argument
BAD_SPEEDS = [("string", "3000"), ("None", None), ("list", [3000.0]), ("dict", {"rpm": 3000}), ("NaN", math.nan),
              ("inf", math.inf), ("negative", -3000.0), ("complex", 3000 + 1j), ("bool", True)]
# valid speeds in the forms a user may pass
GOOD_SPEEDS = [("np.float64", np.float64(3000)), ("np.int64", np.int64(3000)), ("0-d array", np.array(3000.0)),
               ("Python int", 3000), ("np.float32", np.float32(3000))]
BAD_SPEED_LISTS = [("string", "3000"), ("None", None), ("empty", []), ("2-D", [[3000.0, 4000.0]]),
                   ("NaN inside", [3000.0, math.nan]), ("negative inside", [-1.0, 3000.0]), ("dict", {"a": 1}),
                   ("strings", ["3000", "4000"]), ("inf inside", [3000.0, math.inf])]
GOOD_SPEED_LISTS = [("array", np.array([3000.0, 4000.0])), ("int list", [3000, 4000]),
                    ("np.int64 array", np.array([3000, 4000], dtype=np.int64)), ("range", range(3000, 4001, 1000)),
                    ("tuple", (3000.0, 4000.0))]


def _speed_probes(fn: str, call: Callable[[Fixtures, Any], Any], zero_ok: bool,
                  check: Callable[[Any], bool] | None = None) -> Iterator[Probe]:
    for what, v in BAD_SPEEDS:
        yield Probe("args", f"{fn}: speed_rpm {what}", lambda fx, v=v: call(fx, v), "error", ("speed",))
    yield Probe("args", f"{fn}: speed_rpm 0", lambda fx: call(fx, 0.0), "fine" if zero_ok else "error", ("speed",),
                check)
    for what, v in GOOD_SPEEDS:
        yield Probe("valid", f"{fn}: speed_rpm {what}", lambda fx, v=v: call(fx, v), "fine", check=check)


def _speeds_probes(fn: str, call: Callable[[Fixtures, Any], Any], check=None) -> Iterator[Probe]:
    for what, v in BAD_SPEED_LISTS:
        yield Probe("args", f"{fn}: speeds_rpm {what}", lambda fx, v=v: call(fx, v), "error", ("speed",))
    for what, v in GOOD_SPEED_LISTS:
        yield Probe("valid", f"{fn}: speeds_rpm {what}", lambda fx, v=v: call(fx, v), "fine", check=check)


BAD_ROTORS = [("None", None), ("a path", "data/rig.toml"), ("a dict", {"rotor": {}}), ("an int", 3)]


def _rotor_probes(fn: str, call: Callable[[Fixtures, Any], Any]) -> Iterator[Probe]:
    for what, v in BAD_ROTORS:
        yield Probe("args", f"{fn}: rotor {what}", lambda fx, v=v: call(fx, v), "error", ("rotor",))


def _choice_probes(fn: str, arg: str, call: Callable[[Fixtures, Any], Any], bad=("xyz", None, 1, "LMM")
                   ) -> Iterator[Probe]:
    for v in bad:
        yield Probe("args", f"{fn}: {arg} = {v!r}", lambda fx, v=v: call(fx, v), "error", (arg,))


def _int_probes(fn: str, arg: str, call: Callable[[Fixtures, Any], Any],
                bad=(0, -1, 2.5, "3", None, math.nan, True)) -> Iterator[Probe]:
    for v in bad:
        yield Probe("args", f"{fn}: {arg} = {v!r}", lambda fx, v=v: call(fx, v), "error", (arg,))


def _number_probes(fn: str, arg: str, call: Callable[[Fixtures, Any], Any],
                   bad=("1", None, math.nan, math.inf, -1.0, [1.0])) -> Iterator[Probe]:
    for v in bad:
        yield Probe("args", f"{fn}: {arg} = {v!r}", lambda fx, v=v: call(fx, v), "error", (arg,))


def _quick_integrate(fx: Fixtures, **kw: Any) -> Any:
    args = {"rotor": fx.rig, "speed_rpm": 3000.0, "revolutions": 2, "steps_per_rev": 64} | kw
    return rl.integrate(**args)


def _quick_sweep(fx: Fixtures, **kw: Any) -> Any:
    args = {"rotor": fx.rig, "speeds_rpm": [3000.0, 4000.0], "revolutions": 16, "discard": 0, "steps_per_rev": 64,
            "cache": False} | kw
    return rl.sweep(**args)


def argument_probes() -> Iterator[Probe]:
    from rotorlib import film_coefficients, runup, runup_spectra, speed_profile, stability
    from rotorlib.regime_tables import RegimeRow
    from rotorlib.response import unbalance_response

    # build_model
    yield from _rotor_probes("build_model", lambda fx, v: rl.build_model(v))
    yield from _choice_probes("build_model", "model", lambda fx, v: rl.build_model(fx.rig, v))
    yield from _choice_probes("build_model", "journal", lambda fx, v: rl.build_model(fx.rig, "lmm", v))
    yield Probe("args", "build_model: journal='spring' without [journal.spring]",
                lambda fx: rl.build_model(fx.rig.replace(journals=tuple(dataclasses.replace(j, spring=None)
                                                                        for j in fx.rig.journals), damping=None),
                                          "lmm", "spring"),
                "error", ("spring",))

    # modal
    yield from _rotor_probes("modal", lambda fx, v: rl.modal(v, 3000))
    yield from _speed_probes("modal", lambda fx, v: rl.modal(fx.rig, v), zero_ok=True)
    yield from _choice_probes("modal", "model", lambda fx, v: rl.modal(fx.rig, 3000, model=v))
    yield from _choice_probes("modal", "journal", lambda fx, v: rl.modal(fx.rig, 3000, journal=v),
                              bad=("xyz", 1, "LMM"))  # None: the default (stand-ins or films linearised)
    for what, v in (("wrong shape", np.eye(3)), ("a string", "K"), ("NaN", np.full((20, 20), np.nan))):
        yield Probe("args", f"modal: extra_stiffness {what}", lambda fx, v=v: rl.modal(fx.rig, 3000, extra_stiffness=v),
                    "error", ("extra_stiffness",))
    yield Probe("args", "modal: extra_damping wrong shape",
                lambda fx: rl.modal(fx.rig, 3000, extra_damping=np.eye(2)), "error", ("extra_damping",))

    # campbell
    yield from _rotor_probes("campbell", lambda fx, v: rl.campbell(v, [0, 1000]))
    yield from _speeds_probes("campbell", lambda fx, v: rl.campbell(fx.case1, v, model="fem"))
    yield Probe("args", "campbell: one speed", lambda fx: rl.campbell(fx.case1, [1000.0]), "error", ("speed",))
    yield Probe("args", "campbell: decreasing speeds", lambda fx: rl.campbell(fx.case1, [2000.0, 1000.0]), "error",
                ("speed",))
    yield from _int_probes("campbell", "n_modes", lambda fx, v: rl.campbell(fx.case1, [0, 1000], n_modes=v))
    yield Probe("args", "campbell: n_modes = 100", lambda fx: rl.campbell(fx.case1, [0, 1000], n_modes=100), "error",
                ("n_modes",))

    # capone
    for fn in (rl.capone_force, short.capone_jacobian):
        name = fn.__name__
        for what, args in (("string x", ("0.1", 0, 0, 0)), ("None y", (0, None, 0, 0)), ("NaN dx", (0, 0, math.nan, 0)),
                           ("inf dy", (0, 0, 0, math.inf)), ("dict", ({}, 0, 0, 0)),
                           ("shapes", (np.zeros(3), np.zeros(2), 0, 0)), ("ragged", ([[0.1], [0.1, 0.2]], 0, 0, 0))):
            names = ({"string x": "x", "None y": "y", "NaN dx": "dx", "inf dy": "dy", "dict": "x", "ragged": "x"}
                     .get(what, "shape"),)
            yield Probe("args", f"{name}: {what}", lambda fx, fn=fn, a=args: fn(*a), "error", names)
        yield Probe("args", f"{name}: e = 1 (contact)", lambda fx, fn=fn: fn(1.0, 0.0, 0.0, 0.0), "error",
                    ("eccentricity",))
        yield Probe("args", f"{name}: e = 1.5", lambda fx, fn=fn: fn(0.0, -1.5, 0.0, 0.0), "error", ("eccentricity",))
        yield Probe("valid", f"{name}: np.float32 scalars",
                    lambda fx, fn=fn: fn(np.float32(0.1), np.float32(0.2), 0, 0), "fine")
        yield Probe("valid", f"{name}: Python ints", lambda fx, fn=fn: fn(0, 0, 0, 0), "fine")
        yield Probe("valid", f"{name}: 0-d arrays", lambda fx, fn=fn: fn(np.array(0.1), np.array(0.0), 0.0, 0.0),
                    "fine")
        yield Probe("valid", f"{name}: empty arrays", lambda fx, fn=fn: fn(np.zeros(0), np.zeros(0), 0.0, 0.0), "fine")

    # static_equilibrium
    yield from _rotor_probes("static_equilibrium", lambda fx, v: rl.static_equilibrium(v, 3000))
    yield from _speed_probes("static_equilibrium", lambda fx, v: rl.static_equilibrium(fx.rig, v), zero_ok=False)
    yield from _choice_probes("static_equilibrium", "model", lambda fx, v: rl.static_equilibrium(fx.rig, 3000, v))
    yield Probe("args", "static_equilibrium: rotor on no bearing",
                lambda fx: rl.static_equilibrium(fx.case1.replace(bearings=()), 3000), "error", ("bearings",))

    # integrate
    yield from _rotor_probes("integrate", lambda fx, v: _quick_integrate(fx, rotor=v))
    yield from _speed_probes("integrate", lambda fx, v: _quick_integrate(fx, speed_rpm=v), zero_ok=False)
    yield from _number_probes("integrate", "revolutions", lambda fx, v: _quick_integrate(fx, revolutions=v),
                              bad=("2", None, math.nan, math.inf, -1.0, 0.0, [2]))
    yield from _int_probes("integrate", "steps_per_rev", lambda fx, v: _quick_integrate(fx, steps_per_rev=v),
                           bad=(0, 4, 64.0, "64", None, True))
    yield from _number_probes("integrate", "discard", lambda fx, v: _quick_integrate(fx, discard=v),
                              bad=("1", None, math.nan, -1.0, 0.5))
    for v in ("x9", "z5", 5, ["x5", None], "x5"):
        yield Probe("args", f"integrate: dofs = {v!r}", lambda fx, v=v: _quick_integrate(fx, dofs=v), "error",
                    ("dof",))
    yield from _choice_probes("integrate", "model", lambda fx, v: _quick_integrate(fx, model=v))
    yield from _choice_probes("integrate", "initial", lambda fx, v: _quick_integrate(fx, initial=v),
                              bad=("still", None, 3, np.zeros(5)))
    for v in ((0.1,), "ab", None, (math.nan, 0.0), (2.0, 0.0)):
        yield Probe("args", f"integrate: initial_offset = {v!r}",
                    lambda fx, v=v: _quick_integrate(fx, initial_offset=v), "error", ("initial_offset", "eccentricity"))
    yield from _number_probes("integrate", "contact_eccentricity",
                              lambda fx, v: _quick_integrate(fx, contact_eccentricity=v),
                              bad=("1", None, math.nan, 0.0, 1.5, -0.5))
    yield Probe("args", "integrate: revolutions = 1e9 (a record larger than memory)",
                lambda fx: _quick_integrate(fx, revolutions=1e9), "error", ("revolutions",))
    yield Probe("args", "sweep: revolutions = 10**9", lambda fx: _quick_sweep(fx, revolutions=10**9), "error",
                ("revolutions",))
    yield Probe("args", "runup.integrate_profile: a ramp at 1e-9 rev/min/s (1e12 s long)",
                lambda fx: runup.integrate_profile(fx.rig, speed_profile.SpeedProfile.ramp(1000.0, 2000.0, 1e-9),
                                                   steps_per_rev=64), "error", ("samples", "profile"))
    yield Probe("args", "integrate: scheme a string", lambda fx: _quick_integrate(fx, scheme="newmark"), "error",
                ("scheme",))
    yield Probe("args", "integrate: rotor without a journal",
                lambda fx: _quick_integrate(fx, rotor=fx.case1), "either", ("journal",))
    yield Probe("valid", "integrate: np.int64 revolutions and steps",
                lambda fx: _quick_integrate(fx, revolutions=np.int64(2), steps_per_rev=np.int64(64)), "fine")

    # sweep
    yield from _rotor_probes("sweep", lambda fx, v: _quick_sweep(fx, rotor=v))
    yield from _speeds_probes("sweep", lambda fx, v: _quick_sweep(fx, speeds_rpm=v),
                              check=lambda s: bool(np.all(s.ok)))
    yield Probe("valid", "sweep: one np.float64 speed", lambda fx: _quick_sweep(fx, speeds_rpm=np.float64(3000)),
                "fine", check=lambda s: bool(np.all(s.ok)))
    yield Probe("args", "sweep: rotor without a journal", lambda fx: _quick_sweep(fx, rotor=fx.case1), "error",
                ("journal",))
    yield from _choice_probes("sweep", "model", lambda fx, v: _quick_sweep(fx, model=v))
    yield from _int_probes("sweep", "revolutions", lambda fx, v: _quick_sweep(fx, revolutions=v),
                           bad=(8, 16.0, "16", None))
    yield from _int_probes("sweep", "discard", lambda fx, v: _quick_sweep(fx, discard=v), bad=(-1, 0.5, "0", None))
    yield from _int_probes("sweep", "steps_per_rev", lambda fx, v: _quick_sweep(fx, steps_per_rev=v),
                           bad=(4, 64.5, "64", None))
    for v in ("x9", 5, ["x5", 3]):
        yield Probe("args", f"sweep: dofs = {v!r}", lambda fx, v=v: _quick_sweep(fx, dofs=v), "error", ("dof",))
    yield from _number_probes("sweep", "gamma", lambda fx, v: _quick_sweep(fx, gamma=v),
                              bad=("0", None, math.nan, -5.0))
    yield from _number_probes("sweep", "contact_eccentricity", lambda fx, v: _quick_sweep(fx, contact_eccentricity=v),
                              bad=("1", None, math.nan, 0.0, 2.0))
    for v in ("ab", None, (math.nan, 0.0), (0.1,)):
        yield Probe("args", f"sweep: initial_offset = {v!r}", lambda fx, v=v: _quick_sweep(fx, initial_offset=v),
                    "error", ("initial_offset",))
    yield Probe("valid", "sweep: np.int64 revolutions", lambda fx: _quick_sweep(fx, revolutions=np.int64(16)), "fine",
                check=lambda s: bool(np.all(s.ok)))
    yield Probe("args", "sweep: unbalanced rotor that reaches the wall (contact reported per speed)",
                lambda fx: _quick_sweep(fx, rotor=fx.rig.with_unbalance(0.1, 0.0), speeds_rpm=[6000.0]),
                "either", ("contact", "wall"), check=lambda s: not bool(np.all(s.ok)))

    # Sweep methods
    for what, call, names in (
        ("signal('z9')", lambda s: s.signal("z9"), ("z9",)),
        ("signal(5)", lambda s: s.signal(5), ("dof", "5")),
        ("index('a')", lambda s: s.index("a"), ("speed",)),
        ("index(nan)", lambda s: s.index(math.nan), ("speed",)),
        ("index(None)", lambda s: s.index(None), ("speed",)),
        ("regimes(node=99)", lambda s: s.regimes(node=99), ("node",)),
        ("regimes(node='x')", lambda s: s.regimes(node="x"), ("node",)),
        ("regimes(bogus=1)", lambda s: s.regimes(bogus=1), ("bogus",)),
        ("cascade(bogus=1)", lambda s: s.cascade(bogus=1), ("bogus",)),
        ("regimes(n_max='a')", lambda s: s.regimes(n_max="a"), ("n_max",)),
        ("regime_table(node=99)", lambda s: s.regime_table(node=99), ("node",)),
        ("regime_table(regimes=[1])", lambda s: s.regime_table(regimes=[1]), ("regimes",)),
        ("select('a', 5000)", lambda s: s.select("a", 5000), ("speed_min",)),
        ("select(5000, 1000)", lambda s: s.select(5000, 1000), ("speed",)),
        ("select(nan, nan)", lambda s: s.select(math.nan, math.nan), ("speed",)),
        ("harmonic_amplitude(order=0)", lambda s: s.harmonic_amplitude(order=0), ("order",)),
        ("harmonic_amplitude(order='1')", lambda s: s.harmonic_amplitude(order="1"), ("order",)),
        ("harmonic_amplitude(order=nan)", lambda s: s.harmonic_amplitude(order=math.nan), ("order",)),
        ("harmonic_amplitude('q')", lambda s: s.harmonic_amplitude("q"), ("q",)),
        ("cascade('q')", lambda s: s.cascade("q"), ("q",)),
        ("peak_to_peak('q')", lambda s: s.peak_to_peak("q"), ("q",)),
        ("peak_to_peak(3)", lambda s: s.peak_to_peak(3), ("dof", "3")),
        ("time(5)", lambda s: s.time(5), ("i", "index")),
        ("time('a')", lambda s: s.time("a"), ("i", "index")),
        ("save(None)", lambda s: s.save(None), ("path",)),
    ):
        yield Probe("args", f"Sweep.{what}", lambda fx, c=call: c(fx.small_sweep), "error", names)
    yield Probe("valid", "Sweep.index(np.int64(3000))", lambda fx: fx.small_sweep.index(np.int64(3000)), "fine",
                check=lambda i: i == 0)
    yield Probe("valid", "Sweep.select(np.float64, np.int64)",
                lambda fx: fx.small_sweep.select(np.float64(2500), np.int64(3500)), "fine",
                check=lambda s: s.speeds_rpm.tolist() == [3000.0])
    yield Probe("valid", "Sweep.harmonic_amplitude(order=np.int64(2))",
                lambda fx: fx.small_sweep.harmonic_amplitude(order=np.int64(2)), "fine")
    yield Probe("args", "Sweep.load(no such file)", lambda fx: rl.Sweep.load(fx.tmp / "none.npz"), "error",
                ("none.npz",))
    yield Probe("args", "Sweep.merge(1, 2)", lambda fx: rl.Sweep.merge(1, 2), "error", ("Sweep",))

    # loading_condition, variants
    yield from _choice_probes("loading_condition", "loading", lambda fx, v: paper_rig.loading_condition(fx.rig, v),
                              bad=(3, "1", None, 1.5))
    yield Probe("args", "loading_condition: rotor None", lambda fx: paper_rig.loading_condition(None, 1), "error",
                ("rotor",))
    for what, me, ph in (("me a string", "1e-4", 0.0), ("me None", None, 0.0), ("phase a dict", 1e-4, {"a": 1}),
                         ("me a list of strings", ["a", "b"], 0.0), ("me NaN", math.nan, 0.0),
                         ("phase inf", 1e-4, math.inf), ("me negative", -1e-4, 0.0)):
        yield Probe("args", f"Rotor.with_unbalance: {what}", lambda fx, me=me, ph=ph: fx.rig.with_unbalance(me, ph),
                    "error", ("me", "phase"))
    for what, v in (("np.float64", np.float64(1e-4)), ("0-d array", np.array(1e-4)), ("array", np.array([1e-4, 2e-4])),
                    ("Python int", 0)):
        yield Probe("valid", f"Rotor.with_unbalance: me {what}", lambda fx, v=v: fx.rig.with_unbalance(v, 0.0), "fine")
    for what, kw in (("clearance a string", {"clearance": "0.3 mm"}), ("clearance None", {"clearance": None}),
                     ("clearance > radius", {"clearance": 0.02}), ("viscosity NaN", {"viscosity": math.nan}),
                     ("clearance a list", {"clearance": [1e-4]}), ("unknown key", {"clearence": 1e-4})):
        yield Probe("args", f"Rotor.with_journal: {what}", lambda fx, kw=kw: fx.rig.with_journal(**kw), "error",
                    tuple(kw))
    for what, v in (("np.float64", np.float64(2e-4)), ("0-d array", np.array(2e-4))):
        yield Probe("valid", f"Rotor.with_journal: clearance {what}",
                    lambda fx, v=v: fx.rig.with_journal(clearance=v), "fine")

    # response
    yield from _speeds_probes("unbalance_response", lambda fx, v: unbalance_response(fx.rig, v, ["x4"]))
    for v in (None, "x4", ["x99"], [4], "q"):
        yield Probe("args", f"unbalance_response: dofs = {v!r}",
                    lambda fx, v=v: unbalance_response(fx.rig, [1000.0, 2000.0], v), "either", ("dof",))
    yield from _rotor_probes("unbalance_response", lambda fx, v: unbalance_response(v, [1000.0], ["x4"]))
    yield from _choice_probes("unbalance_response", "journal",
                              lambda fx, v: unbalance_response(fx.rig, [1000.0], ["x4"], journal=v),
                              bad=("xyz", 1, "LMM"))  # None: the default (stand-ins or films linearised)

    # stability
    yield from _rotor_probes("threshold_speed", lambda fx, v: stability.threshold_speed(v))
    for v in ((1.0,), "abc", (0.0, 100.0), (500.0, 100.0), (math.nan, 1e4), None, (300.0, math.inf), 5000.0):
        yield Probe("args", f"threshold_speed: speed_range_rpm = {v!r}",
                    lambda fx, v=v: stability.threshold_speed(fx.rig, v, n_grid=4), "error", ("speed_range_rpm",))
    for v in ((50.0,), "abc", (100.0, 10.0), (math.nan, 1.0), (-5.0, 10.0)):
        yield Probe("args", f"threshold_speed: band_hz = {v!r}",
                    lambda fx, v=v: stability.threshold_speed(fx.rig, (300, 20000), band_hz=v, n_grid=4), "error",
                    ("band_hz",))
    yield from _int_probes("threshold_speed", "n_grid",
                           lambda fx, v: stability.threshold_speed(fx.rig, (300.0, 20000.0), n_grid=v),
                           bad=(0, -3, "40", None, 4.5))
    yield Probe("args", "threshold_speed: undamped rotor", lambda fx: stability.threshold_speed(fx.case1),
                "error", ("damped",))
    yield Probe("valid", "threshold_speed: numpy range", lambda fx: stability.threshold_speed(
        fx.rig, np.array([300, 20000]), n_grid=np.int64(12)), "fine")
    yield from _speeds_probes("stability_map", lambda fx, v: stability.stability_map(fx.rig, v, n_modes=2))
    yield from _int_probes("stability_map", "n_modes",
                           lambda fx, v: stability.stability_map(fx.rig, [3000.0], n_modes=v))
    yield from _speeds_probes("bearing_coefficients", lambda fx, v: film_coefficients.bearing_coefficients(fx.rig, v))
    yield from _speed_probes("linear_stability", lambda fx, v: stability.linear_stability(fx.rig, v), zero_ok=False)
    yield from _speed_probes("eigenvalues", lambda fx, v: stability.eigenvalues(fx.rig, v), zero_ok=False)
    yield Probe("args", "journal_matrices: model a Rotor", lambda fx: film_coefficients.journal_matrices(fx.rig, 3000),
                "either", ("model",))
    yield Probe("args", "journal_matrices: speed_rpm '3000'",
                lambda fx: film_coefficients.journal_matrices(fx.model, "3000"), "error", ("speed",))
    for v in (0.0, 1.0, "0.5", None, math.nan, -0.2):
        yield Probe("args", f"rigid_rotor_threshold: eccentricity = {v!r}",
                    lambda fx, v=v: stability.rigid_rotor_threshold(v), "error", ("eccentricity",))
    for v in (None, "abc", [0.2, 1.2], [[0.2]], []):
        yield Probe("args", f"rigid_rotor_chart: eccentricities = {v!r}",
                    lambda fx, v=v: stability.rigid_rotor_chart(v), "either", ("eccentricit",))
    for what, kw in (("journal None", {"journal": None, "mass": 1.0}), ("mass a string", {"mass": "1"}),
                     ("mass NaN", {"mass": math.nan}), ("mass 0", {"mass": 0.0}), ("me None", {"me": None}),
                     ("gravity NaN", {"gravity": math.nan})):
        yield Probe("args", f"rigid_rotor_model: {what}",
                    lambda fx, kw=kw: stability.rigid_rotor_model(**({"journal": fx.rig.journal, "mass": 1.0} | kw)),
                    "error", tuple(k for k in kw if k != "mass" or "mass" in what))

    # periodic orbits and continuation (issue #16)
    from rotorlib.branch_atlas import branch_atlas
    from rotorlib.hopf import hopf_point

    def orbit(fx, **kw):
        return rl.periodic_orbit(**({"rotor": fx.rig, "speed_rpm": 3000.0, "steps_per_rev": 32} | kw))

    yield from _rotor_probes("periodic_orbit", lambda fx, v: orbit(fx, rotor=v))
    yield from _speed_probes("periodic_orbit", lambda fx, v: orbit(fx, speed_rpm=v), zero_ok=False,
                             check=lambda o: bool(np.all(np.isfinite(o.multipliers))))
    yield from _int_probes("periodic_orbit", "steps_per_rev", lambda fx, v: orbit(fx, steps_per_rev=v),
                           bad=(0, -1, 4, 2.5, "3", None, math.nan, True))
    yield from _int_probes("periodic_orbit", "transient", lambda fx, v: orbit(fx, transient=v),
                           bad=(-1, 2.5, "3", None, math.nan))
    yield from _choice_probes("periodic_orbit", "model", lambda fx, v: orbit(fx, model=v))
    yield from _number_probes("periodic_orbit", "period_revs", lambda fx, v: orbit(fx, period_revs=v))
    for v in ("yes", 1, None):
        yield Probe("args", f"periodic_orbit: autonomous = {v!r}", lambda fx, v=v: orbit(fx, autonomous=v), "error",
                    ("autonomous",))
    for what, v in (("NaN", (math.nan, 0.0)), ("one number", 0.1), ("a string", "x")):
        yield Probe("args", f"periodic_orbit: initial_offset {what}", lambda fx, v=v: orbit(fx, initial_offset=v),
                    "error", ("initial_offset",))
    for what, v in (("wrong shape", np.zeros(3)), ("NaN", np.full(40, math.nan)), ("a string", "orbit")):
        yield Probe("args", f"periodic_orbit: guess {what}", lambda fx, v=v: orbit(fx, guess=v), "error", ("guess",))
    yield Probe("args", "periodic_orbit: autonomous on an unbalanced rotor", lambda fx: orbit(fx, autonomous=True),
                "error", ("autonomous", "unbalance"))

    def branch(fx, **kw):
        return rl.continue_branch(**({"start": fx.orbit, "to": 3200.0, "step": 100.0} | kw))

    for what, v in (("None", None), ("a rotor", "rig"), ("an int", 3)):
        yield Probe("args", f"continue_branch: start {what}", lambda fx, v=v: branch(fx, start=fx.rig if v == "rig"
                                                                                       else v), "error", ("start",))
    for v in ("3200", None, math.nan, math.inf, -5.0, 3000.0):
        yield Probe("args", f"continue_branch: to = {v!r}", lambda fx, v=v: branch(fx, to=v), "error", ("to",))
    yield from _number_probes("continue_branch", "step", lambda fx, v: branch(fx, step=v),
                              bad=("1", math.nan, math.inf, -1.0, [1.0]))  # None: the default step
    yield from _int_probes("continue_branch", "max_points", lambda fx, v: branch(fx, max_points=v),
                           bad=(0, 1, 2.5, "3", None))
    yield from _choice_probes("continue_branch", "on_stop", lambda fx, v: branch(fx, on_stop=v),
                              bad=("ignore", None, 1))
    for v in ("stiffness", "unbalance[7].me", 3, None):
        yield Probe("args", f"continue_branch: parameter = {v!r}", lambda fx, v=v: branch(fx, parameter=v), "error",
                    ("parameter",))
    yield Probe("valid", "continue_branch: np.float64 end", lambda fx: branch(fx, to=np.float64(3100.0)), "fine")
    yield Probe("args", "self_excited_branch: an unbalanced rotor",
                lambda fx: rl.self_excited_branch(fx.rig, 8000.0), "error", ("unbalance",))
    yield from _number_probes("self_excited_branch", "amplitude",
                              lambda fx, v: rl.self_excited_branch(fx.rig.replace(unbalances=()), 8000.0, amplitude=v),
                              bad=("1", None, math.nan, -0.1, 0.0, 0.5))
    yield Probe("args", "self_excited_branch: threshold a number",
                lambda fx: rl.self_excited_branch(fx.rig.replace(unbalances=()), 8000.0, threshold=8893.0),
                "error", ("threshold",))
    yield Probe("args", "hopf_point: a rotor without film",
                lambda fx: hopf_point(rl.build_model(fx.rig, "lmm", "spring")), "error", ("film",))
    yield Probe("args", "branch_atlas: parameter speed",
                lambda fx: branch_atlas(fx.rig, "speed", [1.0], scheduler="synchronous"), "error", ("speed",))
    yield Probe("args", "branch_atlas: values empty",
                lambda fx: branch_atlas(fx.rig, "me", [], scheduler="synchronous"), "error", ("values",))
    yield Probe("args", "branch_atlas: film 5",
                lambda fx: branch_atlas(fx.rig, "me", [1e-5], film=5, scheduler="synchronous"), "error", ("film",))

    # runup
    SP = speed_profile.SpeedProfile
    for what, call, names in (
        ("SpeedProfile times a string", lambda: SP("ab", (1.0, 2.0)), ("times_s",)),
        ("SpeedProfile None", lambda: SP(None, None), ("times_s",)),
        ("SpeedProfile speeds with NaN", lambda: SP((0.0, 1.0), (1000.0, math.nan)), ("speeds_rpm",)),
        ("SpeedProfile speeds 0", lambda: SP((0.0, 1.0), (0.0, 1000.0)), ("speeds_rpm",)),
        ("SpeedProfile decreasing times", lambda: SP((0.0, 2.0, 1.0), (1e3, 2e3, 3e3)), ("times_s",)),
        ("SpeedProfile.constant('a', 1)", lambda: SP.constant("a", 1.0), ("speed_rpm",)),
        ("SpeedProfile.constant(3000, -1)", lambda: SP.constant(3000.0, -1.0), ("duration_s",)),
        ("SpeedProfile.constant(3000, None)", lambda: SP.constant(3000.0, None), ("duration_s",)),
        ("SpeedProfile.ramp(None, 2, 1)", lambda: SP.ramp(None, 2000.0, 100.0), ("start_rpm",)),
        ("SpeedProfile.ramp(1000, 2000, 0)", lambda: SP.ramp(1000.0, 2000.0, 0.0), ("rate_rpm_s",)),
        ("SpeedProfile.ramp(1000, 2000, '5')", lambda: SP.ramp(1000.0, 2000.0, "5"), ("rate_rpm_s",)),
        ("SpeedProfile.ramp(1000, 1000, 5)", lambda: SP.ramp(1000.0, 1000.0, 5.0), ("stop_rpm", "start_rpm")),
        ("SpeedProfile.ramp hold NaN", lambda: SP.ramp(1000.0, 2000.0, 5.0, hold_s=math.nan), ("hold_s",)),
        ("SpeedProfile.up_down('a', 2, 1)", lambda: SP.up_down("a", 2000.0, 100.0), ("low_rpm",)),
        ("SpeedProfile.up_down(2000, 1000, 1)", lambda: SP.up_down(2000.0, 1000.0, 100.0), ("low", "high")),
        ("SpeedProfile.up_down hold '1'", lambda: SP.up_down(1000.0, 2000.0, 100.0, hold_s="1"), ("hold_s",)),
    ):
        yield Probe("args", f"runup.{what}", lambda fx, c=call: c(), "error", names)
    yield Probe("valid", "speed_profile.SpeedProfile.ramp with numpy values",
                lambda fx: SP.ramp(np.int64(1000), np.float64(2000), np.float32(100)), "fine",
                check=lambda p: p.duration_s == 10.0)
    prof = SP.constant(3000.0, 0.05)
    for what, kw, names in (
        ("profiles None", {"profiles": None}, ("profiles",)),
        ("profiles a SpeedProfile (not a list)", {"profiles": prof}, ("profiles",)),
        ("profiles empty", {"profiles": []}, ("profiles",)),
        ("steps_per_rev 4", {"steps_per_rev": 4}, ("steps_per_rev",)),
        ("steps_per_rev '64'", {"steps_per_rev": "64"}, ("steps_per_rev",)),
        ("sample_rate_hz 'a'", {"sample_rate_hz": "a"}, ("sample_rate_hz",)),
        ("sample_rate_hz 0", {"sample_rate_hz": 0.0}, ("sample_rate_hz",)),
        ("contact_eccentricity '1'", {"contact_eccentricity": "1"}, ("contact_eccentricity",)),
        ("contact_eccentricity NaN", {"contact_eccentricity": math.nan}, ("contact_eccentricity",)),
        ("model 'x'", {"model": "x"}, ("model",)),
        ("journal 'x'", {"journal": "x"}, ("journal",)),
        ("unbalanced wrong length", {"unbalanced": [None, None]}, ("unbalanced",)),
        ("initial 'still'", {"initial": "still"}, ("initial",)),
        ("dofs 'x9'", {"dofs": ("x9",)}, ("x9",)),
        ("rotor None", {"rotor": None}, ("rotor",)),
    ):
        def call(fx: Fixtures, kw=kw) -> Any:
            args = {"rotor": fx.rig, "profiles": [prof], "steps_per_rev": 64, "sample_rate_hz": 1000.0} | kw
            return runup.integrate_profiles(**args)
        yield Probe("args", f"runup.integrate_profiles: {what}", call, "error", names)
    yield Probe("args", "runup.integrate_profile: an unknown keyword",
                lambda fx: runup.integrate_profile(fx.rig, prof, step_per_rev=64), "error", ("step_per_rev",))
    yield Probe("args", "runup.integrate_profile: profile None",
                lambda fx: runup.integrate_profile(fx.rig, None, steps_per_rev=64), "error", ("profile",))
    yield Probe("valid", "runup.integrate_profile: np.int64 steps",
                lambda fx: runup.integrate_profile(fx.rig, prof, steps_per_rev=np.int64(64), sample_rate_hz=None),
                "fine", check=lambda r: r.error is None and bool(np.all(np.isfinite(r.q))))
    x = np.zeros(2000)
    p10 = SP.ramp(3000.0, 6000.0, 300.0)
    for what, call, names in (
        ("x a string", lambda: runup_spectra.spectrogram("abc", 100.0, p10), ("x",)),
        ("x 2-D", lambda: runup_spectra.spectrogram(np.zeros((10, 10)), 100.0, p10), ("x",)),
        ("fs 'a'", lambda: runup_spectra.spectrogram(x, "a", p10), ("fs",)),
        ("fs NaN", lambda: runup_spectra.spectrogram(x, math.nan, p10), ("fs",)),
        ("fs 0", lambda: runup_spectra.spectrogram(x, 0.0, p10), ("fs",)),
        ("profile None", lambda: runup_spectra.spectrogram(x, 100.0, None), ("profile",)),
        ("window_s None", lambda: runup_spectra.spectrogram(x, 100.0, p10, window_s=None), ("window",)),
        ("window_s NaN", lambda: runup_spectra.spectrogram(x, 100.0, p10, window_s=math.nan), ("window",)),
        ("hop_s -1", lambda: runup_spectra.spectrogram(x, 100.0, p10, hop_s=-1.0), ("hop",)),
        ("window 'box'", lambda: runup_spectra.spectrogram(x, 100.0, p10, window="box"), ("window",)),
    ):
        yield Probe("args", f"runup_spectra.spectrogram: {what}", lambda fx, c=call: c(), "error", names)
    sg = None

    def spec() -> Any:
        nonlocal sg
        if sg is None:
            t = np.arange(10_001) / 1000.0
            sg = runup_spectra.spectrogram(1e-5 * np.cos(2 * np.pi * 28.0 * t), 1000.0, p10, window_s=1.0)
        return sg
    for what, call, names in (
        ("fn1_hz 'a'", lambda: runup_spectra.whip_speeds(spec(), "a", 1e-6), ("fn1_hz",)),
        ("fn1_hz None", lambda: runup_spectra.whip_speeds(spec(), None, 1e-6), ("fn1_hz",)),
        ("threshold NaN", lambda: runup_spectra.whip_speeds(spec(), 28.0, math.nan), ("threshold",)),
        ("band (1.4, 0.6)", lambda: runup_spectra.whip_speeds(spec(), 28.0, 1e-6, band=(1.4, 0.6)), ("band",)),
        ("band 'a'", lambda: runup_spectra.whip_speeds(spec(), 28.0, 1e-6, band="a"), ("band",)),
        ("spec None", lambda: runup_spectra.whip_speeds(None, 28.0, 1e-6), ("spec",)),
        ("sync_margin_bins NaN", lambda: runup_spectra.whip_speeds(spec(), 28.0, 1e-6, sync_margin_bins=math.nan),
         ("sync_margin_bins",)),
    ):
        yield Probe("args", f"runup_spectra.whip_speeds: {what}", lambda fx, c=call: c(), "error", names)

    # format_regime_table
    row = RegimeRow(600.0, 2720.0, "synchronous", ("period-1",), ("fr", "2fr"), 213, 10.0)
    for what, v in (("None", None), ("a string", "abc"), ("a list of ints", [1, 2]), ("a dict", {"a": row}),
                    ("a bare row", row)):
        yield Probe("args", f"format_regime_table: rows {what}", lambda fx, v=v: rl.format_regime_table(v), "error",
                    ("rows",))
    yield Probe("valid", "format_regime_table: a tuple of rows", lambda fx: rl.format_regime_table((row,)), "fine")
    yield Probe("valid", "format_regime_table: no rows", lambda fx: rl.format_regime_table([]), "fine")


# --- faults -------------------------------------------------------------------------------------------------

@contextlib.contextmanager
def _cache_at(path: Path) -> Iterator[None]:
    old = paths.CACHE
    paths.CACHE = path
    try:
        yield
    finally:
        paths.CACHE = old


def fault_probes() -> Iterator[Probe]:
    yield Probe("fault", "integrate: unbalance 0.1 kg m at 6000 rev/min (contact, default limit)",
                lambda fx: _quick_integrate(fx, rotor=fx.rig.with_unbalance(0.1, 0.0), speed_rpm=6000.0,
                                            revolutions=8),
                "error", ("wall", "contact"))
    yield Probe("fault", "integrate: unbalance 1 kg m at 6000 rev/min",
                lambda fx: _quick_integrate(fx, rotor=fx.rig.with_unbalance(1.0, 0.0), speed_rpm=6000.0,
                                            revolutions=8),
                "error", ("wall", "contact"))
    yield Probe("fault", "static_equilibrium: a heavy rotor on a thin film (contact)",
                lambda fx: rl.static_equilibrium(fx.rig.replace(gravity=9.81e4), 300.0), "either",
                ("wall", "contact", "eccentricity"))

    def sweep_into(fx: Fixtures, where: Path) -> Any:
        with _cache_at(where):
            return _quick_sweep(fx, cache=True, speeds_rpm=[3500.0])

    def cache_is_a_file(fx: Fixtures) -> Any:
        return sweep_into(fx, fx.file("cache-is-a-file", b"not a folder"))

    def cache_read_only(fx: Fixtures) -> Any:
        folder = fx.tmp / "ro-cache"
        folder.mkdir(exist_ok=True)
        (folder / "sweeps").mkdir(exist_ok=True)
        (folder / "sweeps").chmod(0o500)
        try:
            return sweep_into(fx, folder)
        finally:
            (folder / "sweeps").chmod(0o700)
    yield Probe("fault", "sweep: ROTORLIB_CACHE is a file", cache_is_a_file, "keep")
    yield Probe("fault", "sweep: read-only cache folder", cache_read_only, "keep")


def probes() -> list[Probe]:
    """Every probe, in a fixed order."""
    return [*file_probes(), *argument_probes(), *fault_probes()]


# ------------------------------------------------------------------------------------------------------------
# Running and classifying
# ------------------------------------------------------------------------------------------------------------

class _TimeLimit(BaseException):
    """Raised by the alarm; a BaseException so that no ``except Exception`` in the library swallows it."""


def _alarm(signum: int, frame: Any) -> None:
    raise _TimeLimit


def _names(text: str, names: tuple[str, ...]) -> bool:
    low = text.lower()
    return not names or any(n.lower() in low for n in names)


def run(probe: Probe, fx: Fixtures, limit: float = 120.0) -> Outcome:
    """Run one probe under a time limit of ``limit`` seconds and classify what it got."""
    warning_cls = getattr(errors, "RotorlibWarning", UserWarning)
    old = signal.signal(signal.SIGALRM, _alarm)
    t0 = time.perf_counter()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        signal.setitimer(signal.ITIMER_REAL, limit)
        try:
            result = probe.call(fx)
            ok_result = probe.check(result) if probe.check is not None else finite(result)
        except _TimeLimit:
            return Outcome(probe, "hang", f"no answer within {limit:g} s", time.perf_counter() - t0)
        except errors.RotorlibError as exc:
            dt = time.perf_counter() - t0
            msg = str(exc)
            if probe.expect == "keep":
                return Outcome(probe, "data loss", f"{type(exc).__name__}: {msg}", dt)
            if probe.expect == "fine":
                return Outcome(probe, "refused valid", msg, dt)
            if "\n" in msg or not _names(msg, probe.names):
                return Outcome(probe, "misleading", msg, dt)
            return Outcome(probe, "clear error", msg, dt)
        except Exception as exc:
            dt = time.perf_counter() - t0
            kind = "data loss" if probe.expect == "keep" else "raw traceback"
            return Outcome(probe, kind, f"{type(exc).__name__}: {exc}".splitlines()[0][:300], dt)
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, old)
    dt = time.perf_counter() - t0
    ours = [w for w in caught if issubclass(w.category, warning_cls)]
    named = [w for w in ours if _names(str(w.message), probe.names)]
    if probe.expect == "error":
        return Outcome(probe, "silent wrong", f"returned {_short(result)}", dt)
    if probe.expect == "warn":
        if named:
            return Outcome(probe, "warned", str(named[0].message), dt)
        return Outcome(probe, "silent wrong", f"returned {_short(result)} without a warning", dt)
    if not ok_result:
        return Outcome(probe, "silent wrong", f"returned {_short(result)}", dt)
    if probe.expect == "fine" and ours:
        return Outcome(probe, "misleading", f"warned for a valid input: {ours[0].message}", dt)
    return Outcome(probe, "fine", "", dt)


def _short(obj: Any) -> str:
    if isinstance(obj, rl.Rotor):
        try:
            return f"a rotor with f1 = {f1_hz(obj):.4g} Hz"
        except Exception as exc:
            return f"a rotor ({type(exc).__name__} in modal)"
    text = repr(obj).replace("\n", " ")
    return text[:120]


def run_all(selected: list[Probe] | None = None, limit: float = 120.0) -> list[Outcome]:
    """Run probes (default: all) in a throw-away cache and temporary folder."""
    selected = probes() if selected is None else selected
    with tempfile.TemporaryDirectory() as tmp, _cache_at(Path(tmp) / "cache"):
        fx = Fixtures(Path(tmp))
        return [run(p, fx, limit) for p in selected]


def table(results: list[Outcome]) -> str:
    """Counts per category and outcome, as text."""
    cats = list(dict.fromkeys(r.probe.category for r in results))
    count = Counter((r.probe.category, r.outcome) for r in results)
    used = [o for o in OUTCOMES if any(count[c, o] for c in cats)]
    width = max(len(o) for o in used)
    head = f"{'outcome':<{width}}  " + "  ".join(f"{c:>6}" for c in cats) + "   total"
    lines = [head]
    for o in used:
        lines.append(f"{o:<{width}}  " + "  ".join(f"{count[c, o]:>6}" for c in cats)
                     + f"  {sum(count[c, o] for c in cats):>6}")
    lines.append(f"{'total':<{width}}  " + "  ".join(f"{sum(count[c, o] for o in OUTCOMES):>6}" for c in cats)
                 + f"  {len(results):>6}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--limit", type=float, default=120.0, help="seconds per probe before it counts as a hang")
    ap.add_argument("--show", action="append", default=[], help="list the probes of this outcome (repeatable)")
    ap.add_argument("--all", action="store_true", help="list every probe with its outcome")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    results = run_all(limit=args.limit)
    for r in results:
        if args.all or r.outcome in args.show:
            print(f"[{r.outcome}] {r.probe.category}: {r.probe.name}: {r.detail}")
    print(table(results))
    print(f"{len(results)} probes in {time.perf_counter() - t0:.1f} s")
    return 1 if any(r.outcome in BAD for r in results) else 0


if __name__ == "__main__":
    raise SystemExit(main())
