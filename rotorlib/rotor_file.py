"""Reading a rotor description: a TOML file (schema in ``data/README.md``) or its parsed form, checked and built.

Stations given by axial position split the section they fall in; every value is checked against the schema
(:mod:`rotorlib.rotor_schema`), and a valid value far outside what real machines have (a unit slip, most likely)
warns with a :class:`~rotorlib.errors.PlausibilityWarning`. A malformed description is refused with a one-line
:class:`~rotorlib.errors.RotorFileError` naming the file, the key, the value and what is allowed.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import re
import tomllib
import warnings
from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from .bearings import FILM_MODELS, film_model
from .description import (
    COEFFICIENTS,
    Damping,
    JournalBearing,
    LinearBearing,
    Point,
    Rotor,
    Section,
    StaticLoad,
    Unbalance,
)
from .errors import InputError, PlausibilityWarning, RotorFileError, ValidityWarning
from .rotor_schema import _FILM, _LINEAR, _MISSING, _REAL, _REQUIRED_TOP, _TOP, _check_clearance, _Checker

__all__ = ["load_rotor", "rotor_from_dict"]


# Plausible ranges (SI), each wide enough for every machine from a dental drill to a turbine-generator set, so that
# a value outside is most likely a unit slip (mm, GPa, g/cm^3, cP, g mm written as SI). A value outside only warns:
# a description may be a thought experiment. name -> (low, high, why)
_PLAUSIBLE: dict[str, tuple[float, float, str]] = {
    # shafts and journals of real machines: 0.5 mm (micro-turbines, drills) to 3 m (the largest generator rotors)
    "diameter": (5e-4, 3.0, "shaft, journal and disc diameters of real machines"),
    # a section is part of a shaft: 0.1 mm (a thin collar) to 20 m (a long generator rotor body)
    "length": (1e-4, 20.0, "shaft section lengths of real machines"),
    # polymers (~1e9) to diamond (1.2e12); 210 means GPa, 2.1e5 MPa
    "E": (1e8, 1.2e12, "Young's moduli of engineering materials"),
    # balsa (~100) to osmium (22,600); 7.8 means g/cm^3
    "density": (100.0, 25e3, "densities of solids"),
    # the FEM matrices are dense: memory grows with the square, eigenvalues with the cube (the paper uses 26)
    "elements": (1, 1000, "FEM elements per section (dense matrices)"),
    # Earth's 9.81; a value of 981 is cm/s^2
    "gravity": (0.0, 100.0, "gravitational accelerations"),
    # stiffest rolling-element bearings ~1e10 N/m; stiff springs standing for rigid supports stay below 1e13
    "k": (0.0, 1e13, "bearing stiffnesses (N/m)"),
    # squeeze-film and oil-film dampers ~1e3..1e7 N s/m
    "c": (0.0, 1e9, "bearing dampings (N s/m)"),
    # light oils at 100 C (~2e-3) to heavy oils cold (~1), water ~1e-3; 40 means cP (mPa s)
    "viscosity": (1e-4, 10.0, "viscosities of lubricants (Pa s)"),
    # radial clearance over journal radius: ~1e-3 in practice (the rig's 0.024 is large); Reynolds' thin film needs
    # c << R, and below 1e-4 the clearance is finer than a ground journal's surface finish
    "clearance/radius": (1e-4, 0.1, "radial clearance over journal radius of plain bearings"),
    # Capone's force is a short-bearing model (L/D up to about 1)
    "length/diameter": (0.0, 2.0, "L/D of the short-bearing oil-film model"),
}


def _implausible(rotor: Rotor, where: str, bearing_keys: list[str], journal_keys: list[str]) -> list[str]:
    """One note per value outside :data:`_PLAUSIBLE` (or out of proportion with the shaft), naming it and why.

    ``bearing_keys`` and ``journal_keys`` are the file's keys of :attr:`Rotor.bearings` and :attr:`Rotor.journals`
    (``bearings[2]``, ``journal``), so that a note names the key as written.
    """
    notes: list[str] = []

    def check(key: str, value: float, rule: str, ratio: float | None = None) -> None:
        lo, hi, why = _PLAUSIBLE[rule]
        x = value if ratio is None else ratio
        if not lo <= x <= hi:
            shown = "" if ratio is None else f" ({rule} {ratio:.3g})"
            notes.append(f"{where}: {key} = {value!r}{shown} is outside {lo:g}..{hi:g}, the range of {why}: a unit "
                         "slip? (the value is used as given)")

    for i, s in enumerate(rotor.sections, 1):
        check(f"sections[{i}].length", s.length, "length")
        check(f"sections[{i}].outer_diameter", s.outer_diameter, "diameter")
        check(f"sections[{i}].E", s.E, "E")
        if s.density > 0:  # 0: a massless shaft (the paper's assumption (a)), on purpose
            check(f"sections[{i}].density", s.density, "density")
        check(f"sections[{i}].elements", s.elements, "elements")
    check("rotor.gravity", rotor.gravity, "gravity")
    linear = list(zip(rotor.bearings, bearing_keys, strict=True))
    linear += [(j.spring, f"{key}.spring") for j, key in zip(rotor.journals, journal_keys, strict=True) if j.spring]
    for b, key in linear:
        for k in COEFFICIENTS:
            values = getattr(b, k)
            if isinstance(values, tuple):  # a table: name the entry
                for i, v in enumerate(values):
                    check(f"{key}.{k}[{i}]", abs(v), k[0])
            else:
                check(f"{key}.{k}", abs(values), k[0])
    for j, key in zip(rotor.journals, journal_keys, strict=True):
        check(f"{key}.diameter", j.diameter, "diameter")
        check(f"{key}.viscosity", j.viscosity, "viscosity")
        check(f"{key}.clearance", j.clearance, "clearance/radius", 2 * j.clearance / j.diameter)
        check(f"{key}.length", j.length, "length/diameter", j.length / j.diameter)
    # masses and inertias against the shaft: a point 300 times the whole shaft's mass (the rig's discs are 1.4
    # times it, Case 2's 4.5) or with a radius of gyration sqrt(J / m) longer than the shaft is kg for g, or
    # kg mm^2 for kg m^2
    total_length = sum(s.length for s in rotor.sections)
    with np.errstate(over="ignore", invalid="ignore"):  # a 1e300 m diameter has been noted above; no overflow here
        shaft_mass = float(sum(np.pi / 4 * (np.float64(s.outer_diameter) ** 2 - np.float64(s.inner_diameter) ** 2)
                               * s.density * s.length for s in rotor.sections))
    for i, p in enumerate(rotor.points, 1):
        if shaft_mass > 0 and p.mass > 300 * shaft_mass:
            notes.append(f"{where}: points[{i}].mass = {p.mass!r} is {p.mass / shaft_mass:.3g} times the mass of the "
                         f"whole shaft ({shaft_mass:.3g} kg; real discs are a few times it): a unit slip (g as kg)?")
        for k in ("Jd", "Jp"):
            r = math.sqrt(getattr(p, k) / p.mass)
            if r > total_length:
                notes.append(f"{where}: points[{i}].{k} = {getattr(p, k)!r} gives a radius of gyration sqrt({k} / mass)"
                             f" = {r:.3g} m, longer than the whole shaft ({total_length:.3g} m): a unit slip (kg mm^2 "
                             "as kg m^2)?")
    # an unbalance moves the mass centre of the rotor by me / M; it cannot move it beyond the rotor's largest radius
    mass = shaft_mass + sum(p.mass for p in rotor.points)
    # (a point's radius from Jp = m r^2 / 2, a solid disc's)
    radius = max([s.outer_diameter / 2 for s in rotor.sections] + [j.diameter / 2 for j in rotor.journals]
                 + [math.sqrt(2 * p.Jp / p.mass) for p in rotor.points])
    for i, u in enumerate(rotor.unbalances, 1):
        if mass > 0 and u.me > mass * radius:
            notes.append(f"{where}: unbalance[{i}].me = {u.me!r} kg m would put the mass centre of the whole rotor "
                         f"({mass:.3g} kg) {u.me / mass:.3g} m off its axis, beyond the largest radius "
                         f"({radius:.3g} m): a unit slip (g mm as kg m)?")
    return notes


def load_rotor(path: str | Path) -> Rotor:
    """Read and check a rotor description (TOML, schema in ``data/README.md``).

    Parameters
    ----------
    path
        The TOML file. A relative path that does not exist from the working directory is also looked up from the
        repository root, so notebooks and doctests can say ``"data/rig.toml"``.

    Returns
    -------
    Rotor

    Raises
    ------
    RotorFileError
        With one line naming the file, the key, the value and what is allowed.

    Examples
    --------
    >>> rotor = load_rotor("data/rig.toml")
    >>> rotor.n_nodes, rotor.journal.node, [p.mass for p in rotor.points][:2]
    (6, 5, [0.0439, 0.02343])
    """
    if not isinstance(path, str | Path):
        raise RotorFileError(f"load_rotor: path = {path!r}: allowed: a path to a rotor TOML file (str or Path)")
    p = Path(path)
    if not p.exists() and not p.is_absolute():
        alt = Path(__file__).resolve().parent.parent / p
        if alt.exists():
            p = alt
    if not p.exists():
        raise RotorFileError(f"{path}: no such file: allowed: a path to a rotor TOML file")
    try:
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:  # a directory, no permission, not UTF-8 (TOML is)
        raise RotorFileError(
            f"{p.name}: cannot be read ({exc}): allowed: a readable UTF-8 TOML file"
        ) from exc
    if text.startswith("\ufeff"):
        # some Windows editors write one; TOML forbids it and tomllib reports an "invalid statement" at line 1
        raise RotorFileError(f"{p.name}: starts with a UTF-8 byte order mark (BOM, bytes EF BB BF): allowed: "
                             "UTF-8 without BOM (save the file as plain UTF-8)")
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        # tomllib names the line; show its text too, so the key is in the message
        m = re.search(r"at line (\d+)", str(exc))
        lines = text.splitlines()
        shown = f": {lines[int(m[1]) - 1].strip()!r}" if m and 0 < int(m[1]) <= len(lines) else ""
        raise RotorFileError(f"{p.name}: not valid TOML ({exc}{shown}): allowed: a TOML file per data/README.md"
                             ) from exc
    rotor, notes = _build(data, p.name, str(p))
    for note, category in notes:
        warnings.warn(note, category, stacklevel=2)
    return rotor


def rotor_from_dict(data: Mapping[str, Any], where: str = "<dict>", source: str = "") -> Rotor:
    """Build a :class:`Rotor` from the parsed form of a description (same checks as :func:`load_rotor`).

    Examples
    --------
    >>> r = rotor_from_dict({"rotor": {"name": "beam"},
    ...                      "sections": [{"length": 1.0, "outer_diameter": 0.05, "E": 2e11, "G": 8e10,
    ...                                    "density": 7800}]})
    >>> r.n_nodes
    2
    >>> rotor_from_dict({"rotor": {"name": "x"}, "sections": [{"length": -1.0, "outer_diameter": 0.05,
    ...                  "E": 2e11, "G": 8e10, "density": 7800}]})
    Traceback (most recent call last):
    ...
    rotorlib.errors.RotorFileError: <dict>: sections[1].length = -1.0: allowed: a number > 0

    Values that are valid but far outside what real rotors have (a unit slip, most likely: a diameter in mm
    written as m) load with a :class:`~rotorlib.errors.PlausibilityWarning` naming the value and the range.
    """
    rotor, notes = _build(data, where, source)
    for note, category in notes:
        warnings.warn(note, category, stacklevel=2)
    return rotor


def _build(data: Mapping[str, Any], where: str, source: str) -> tuple[Rotor, list[tuple[str, type[Warning]]]]:
    """The checked rotor and the notes on it with their warning class (warned by the public callers)."""
    if not isinstance(where, str):
        raise InputError(f"rotor_from_dict: where = {where!r}: allowed: a string (the name shown in errors)")
    ck = _Checker(where)
    if not isinstance(data, Mapping):
        raise ck.fail("(top level)", data, "a table of tables")
    for k, v in data.items():
        if k not in _TOP:
            raise ck.fail(k, v, f"one of the top-level tables {', '.join(_TOP)}")
        if not isinstance(v, _TOP[k]):
            kind = "[[" + k + "]] (an array of tables)" if _TOP[k] is list else "[" + k + "] (a table)"
            raise ck.fail(k, v, kind)
    for k in _REQUIRED_TOP:
        if k not in data:
            raise ck.fail(k, _MISSING, f"[{k}] is required")

    head = ck.table("rotor", data["rotor"], "rotor")
    at = _Stations(ck, data, _sections(ck, data["sections"]))
    points = _points(ck, data, at)
    bearings, journals, bearing_keys, journal_keys = _bearings(ck, data, at)
    unbalances = [Unbalance(node, t["me"], t.get("phase_deg", 0.0)) for _, t, node in at.entries(
        data, "unbalance", "unbalance", "add the unbalances at a station as vectors into one")]
    loads = []
    for key, t, node in at.entries(data, "loads", "load", "add the loads at a station into one"):
        if "fx" not in t and "fy" not in t:
            raise ck.fail(f"{key}.fy", _MISSING, "a force in N (give fx, fy or both; a load of neither is none)")
        loads.append(StaticLoad(node, t.get("fx", 0.0), t.get("fy", 0.0), t.get("label", "")))

    damping = _damping(ck, data, journals, journal_keys) if "damping" in data else None
    shaft_mass = "massless"
    if "lmm" in data:
        shaft_mass = ck.table("lmm", data["lmm"], "lmm").get("shaft_mass", "massless")

    rotor = Rotor(
        name=head["name"],
        sections=tuple(at.sections),
        points=tuple(points),
        bearings=tuple(bearings),
        journals=tuple(journals),
        unbalances=tuple(unbalances),
        loads=tuple(loads),
        damping=damping,
        lmm_shaft_mass=shaft_mass,
        gravity=head.get("gravity", 9.81),
        source=source,
    )
    notes = [(n, PlausibilityWarning) for n in _implausible(rotor, where, bearing_keys, journal_keys)]
    notes += [(f"{where}: {key} ({j.name}, model = {j.model!r}): {n}", ValidityWarning)
              for j, key in zip(rotor.journals, journal_keys, strict=True) for n in film_model(j.model).validity(j)]
    return rotor, notes


def _sections(ck: _Checker, tables: list[Any]) -> list[Section]:
    """The checked sections as written (a station given by ``z`` splits them afterwards)."""
    if not tables:
        raise ck.fail("sections", tables, "at least one [[sections]] table")
    sections = []
    for i, s in enumerate(tables, 1):
        t = ck.table("sections", s, f"sections[{i}]")
        nu = t["E"] / (2 * t["G"]) - 1
        if not -1 < nu <= 0.5:
            lo, hi, _ = _PLAUSIBLE["E"]
            if not lo <= t["E"] <= hi:  # E itself is off (1e30): name it, not G
                raise ck.fail(f"sections[{i}].E", t["E"], f"a Young's modulus that makes G = {t['G']:g} Pa a shear "
                                                          f"modulus (E / (2 G) - 1, the Poisson ratio, here {nu:.3g}, "
                                                          f"in (-1, 0.5]); engineering materials have E in "
                                                          f"{lo:g}..{hi:g} Pa")
            raise ck.fail(f"sections[{i}].G", t["G"], f"a shear modulus with E / (2 G) - 1 (Poisson ratio, here "
                                                   f"{nu:.3g}) in (-1, 0.5], i.e. E/3 <= G < inf")
        di = t.get("inner_diameter", 0.0)
        if di >= t["outer_diameter"]:
            raise ck.fail(f"sections[{i}].inner_diameter", di, f"less than outer_diameter = {t['outer_diameter']}")
        sections.append(
            Section(
                length=t["length"],
                outer_diameter=t["outer_diameter"],
                inner_diameter=di,
                E=t["E"],
                G=t["G"],
                density=t["density"],
                elements=t.get("elements", 1),
                lmm=t.get("lmm", True),
            )
        )
    return sections


class _Stations:
    """Where the entries of a description sit: the sections split at every station given by ``z``, each entry's
    node (given by ``node`` as written, or by ``z``) checked to lie on the lumped-mass model, and one entry of a kind
    per station."""

    def __init__(self, ck: _Checker, data: Mapping[str, Any], sections: list[Section]):
        self.ck = ck
        # lmm = false only at the ends, checked on the sections as written (the keys name those)
        lmm_flags = [s.lmm for s in sections]
        if not any(lmm_flags):
            raise ck.fail("sections[*].lmm", False, "at least one section with lmm = true")
        first, last = lmm_flags.index(True), len(lmm_flags) - 1 - lmm_flags[::-1].index(True)
        for i in range(first, last + 1):
            if not lmm_flags[i]:
                raise ck.fail(f"sections[{i + 1}].lmm", False,
                              "false only for end stubs (sections outside the others)")
        self.written_lmm = f"{first + 1}..{last + 2}"
        # Stations given by axial position split the section they fall in, so the mesh and the lumped points follow
        # them; node numbers given in the file are those of the sections as written.
        entries = [(table, i, e) for table in ("points", "bearings", "unbalance", "loads")
                   for i, e in enumerate(data.get(table, []), 1)]
        if "journal" in data:
            entries.append(("journal", 0, data["journal"]))
        self.n_written = len(sections)
        self.sections, self.renumber = _split_at_stations(ck, sections, entries)
        lmm_flags = [s.lmm for s in self.sections]
        first, last = lmm_flags.index(True), len(lmm_flags) - 1 - lmm_flags[::-1].index(True)
        self.lmm_nodes = set(range(first + 1, last + 3))
        self.node_z = [0.0]
        for sec in self.sections:
            self.node_z.append(self.node_z[-1] + sec.length)
        self.lmm_range = f"z = {self.node_z[first]:g}..{self.node_z[last + 1]:g} m"

    def node(self, key: str, t: dict[str, Any]) -> int:
        """The node of an entry given by ``node`` (as written) or ``z`` (m), checked to lie on the LMM."""
        if ("node" in t) == ("z" in t):
            raise self.ck.fail(f"{key}.node", t.get("node", _MISSING),
                               "exactly one of node (a node number) or z (axial position, m) per entry")
        node = self.renumber(t["node"], f"{key}.node") if "node" in t else _node_at(t["z"], self.node_z)
        if node not in self.lmm_nodes:
            if "node" in t:
                raise self.ck.fail(f"{key}.node", t["node"], f"a node of the lumped-mass model {self.written_lmm} "
                                                             f"({self.lmm_range}; this one lies on an FEM-only end "
                                                             "stub)")
            raise self.ck.fail(f"{key}.z", t["z"], f"a station of the lumped-mass model, {self.lmm_range} (this one "
                                                   "lies on an FEM-only end stub)")
        return node

    def once(self, seen: dict[int, str], key: str, t: dict[str, Any], node: int, what: str, hint: str) -> None:
        """Refuse a second entry of one kind at a station: the matrix assembly would sum the two silently."""
        given = "node" if "node" in t else "z"
        if node in seen:
            # node numbers after a split are not those of the file: say where by z only then
            at = f"z = {self.node_z[node - 1]:g} m" if len(self.sections) != self.n_written else \
                f"node {node}, z = {self.node_z[node - 1]:g} m"
            raise self.ck.fail(f"{key}.{given}", t[given], f"one {what} per station ({seen[node]} is at {at} "
                                                           f"already; {hint})")
        seen[node] = key


    def entries(self, data: Mapping[str, Any], table: str, what: str, hint: str
                ) -> Iterator[tuple[str, dict[str, Any], int]]:
        """Each entry of the array of tables ``table``, checked against its schema, with its key and node; a second
        entry at a station is refused (``what``: the kind of entry, ``hint``: what to do instead)."""
        seen: dict[int, str] = {}
        for i, e in enumerate(data.get(table, []), 1):
            key = f"{table}[{i}]"
            t = self.ck.table(table, e, key)
            node = self.node(key, t)
            self.once(seen, key, t, node, what, hint)
            yield key, t, node

def _points(ck: _Checker, data: Mapping[str, Any], at: _Stations) -> list[Point]:
    """The checked points: mass and inertias as given, or those of a disc from its geometry."""
    points = []
    for key, t, node in at.entries(data, "points", "point",
                                   "give the mass and inertias of everything at a station in one entry"):
        given = {k for k in ("mass", "Jd", "Jp") if k in t}
        geom = {k for k in ("outer_diameter", "inner_diameter", "width", "density") if k in t}
        if given and geom:
            raise ck.fail(f"{key}.{sorted(geom)[0]}", t[sorted(geom)[0]],
                          "either mass, Jd, Jp or geometry (outer_diameter, width, density), not both")
        if given:
            if "mass" not in t:
                raise ck.fail(f"{key}.mass", _MISSING, "a number > 0 (required with Jd, Jp)")
            points.append(Point(node, t["mass"], t.get("Jd", 0.0), t.get("Jp", 0.0), t.get("label", "")))
        else:
            for k in ("outer_diameter", "width", "density"):
                if k not in t:
                    raise ck.fail(f"{key}.{k}", _MISSING, "a number > 0 (or give mass, Jd, Jp)")
            ro, ri, w = t["outer_diameter"] / 2, t.get("inner_diameter", 0.0) / 2, t["width"]
            if ri >= ro:
                raise ck.fail(f"{key}.inner_diameter", 2 * ri, f"less than outer_diameter = {2 * ro}")
            m = t["density"] * math.pi * (ro**2 - ri**2) * w
            jp = m * (ro**2 + ri**2) / 2
            jd = jp / 2 + m * w**2 / 12
            points.append(Point(node, m, jd, jp, t.get("label", "")))
    return points


def _bearings(ck: _Checker, data: Mapping[str, Any], at: _Stations
              ) -> tuple[list[LinearBearing], list[JournalBearing], list[str], list[str]]:
    """The checked linear bearings and oil films, with the file's key of each (for the notes on them)."""
    bearings: list[LinearBearing] = []
    journals: list[JournalBearing] = []
    bearing_at: dict[int, str] = {}
    bearing_keys: list[str] = []  # the file's key of each linear bearing and film, for the notes below
    journal_keys: list[str] = []
    film_labels: dict[str, str] = {}
    film_at: dict[int, bool] = {}
    films = [("bearings", i, b) for i, b in enumerate(data.get("bearings", []), 1)]
    if "journal" in data:
        films.append(("journal", 0, data["journal"]))
    for table, i, b in films:
        key = f"bearings[{i}]" if table == "bearings" else "journal"
        if not isinstance(b, Mapping):
            raise ck.fail(key, b, "a table")
        kind = b.get("model", "linear" if table == "bearings" else "short")
        allowed_models = ("linear", *FILM_MODELS) if table == "bearings" else FILM_MODELS
        if kind not in allowed_models:
            raise ck.fail(f"{key}.model", kind, f"one of {', '.join(repr(k) for k in allowed_models)} ("
                          + ("'linear': a spring-damper; " if table == "bearings" else "")
                          + "; ".join(f"{k!r}: {v}" for k, v in FILM_MODELS.items()) + ")")
        # a key of the other kind of bearing: most likely a forgotten (or wrong) model
        other = _FILM.keys() - _LINEAR.keys() if kind == "linear" else _LINEAR.keys() - _FILM.keys()
        for k in b:
            if k in other:
                hint = ("an oil film's key: give model = 'short' for a film" if kind == "linear" else
                        "a linear bearing's key: give model = 'linear' for one, or put a film's linear stand-in in "
                        "its spring table")
                keys = ", ".join(_LINEAR if kind == "linear" else _FILM)
                raise ck.fail(f"{key}.{k}", b[k], f"one of the keys {keys} for model = {kind!r} ({k} is {hint})")
        if kind == "linear":
            t = ck.table("bearings", b, key)
            node = at.node(key, t)
            at.once(bearing_at, key, t, node, "bearing (linear or oil film)", _ONE_BEARING[film_at.get(node, False)])
            bearings.append(_linear_bearing(ck, t, key, node))
            bearing_keys.append(key)
            continue
        t = ck.table("film", b, key)
        node = at.node(key, t)
        at.once(bearing_at, key, t, node, "bearing (linear or oil film)", _ONE_BEARING[True])
        film_at[node] = True
        _check_clearance(ck, t, key)
        spring = None
        if "spring" in t:
            st = ck.table("spring", t["spring"], f"{key}.spring")
            spring = _linear_bearing(ck, st, f"{key}.spring", node)
        label = t.get("label", "")
        # a film is named by its label or as "node<k>" (Rotor.journal_index): a label must name one film only
        if re.fullmatch(r"node\d+", label):
            raise ck.fail(f"{key}.label", label, "a label not of the form node<k> (that names a film by its node)")
        if label and label in film_labels:
            raise ck.fail(f"{key}.label", label, f"a different label for each oil-film bearing (they name them; "
                                                 f"{film_labels[label]} has this one)")
        if label:
            film_labels[label] = key
        journals.append(JournalBearing(node, t["diameter"], t["length"], t["clearance"], t["viscosity"], spring,
                                       kind, label))
        journal_keys.append(key)
    return bearings, journals, bearing_keys, journal_keys


def _damping(ck: _Checker, data: Mapping[str, Any], journals: list[JournalBearing], journal_keys: list[str]
             ) -> Damping:
    """The checked Rayleigh damping (its fit needs every oil film's spring table)."""
    t = ck.table("damping", data["damping"], "damping")
    ratios = t["ratios"]
    if len(ratios) != 2 or not all(isinstance(r, _REAL) and not isinstance(r, bool) and 0 < r < 1
                                   for r in ratios):
        raise ck.fail("damping.ratios", ratios, "two ratios in (0, 1), e.g. [0.02, 0.04]")
    modes = t.get("modes", [1, 2])
    if len(modes) != 2 or not all(isinstance(m, int) and not isinstance(m, bool) and m >= 1 for m in modes) \
            or modes[0] == modes[1]:
        raise ck.fail("damping.modes", modes, "two distinct mode numbers >= 1, e.g. [1, 2]")
    damping = Damping((float(ratios[0]), float(ratios[1])), (modes[0], modes[1]))
    # the fit is made at rest, where a plain bearing has no film: each film stands there as its spring table
    for j, key in zip(journals, journal_keys, strict=True):
        if j.spring is None or j.spring.tabulated:
            raise ck.fail(f"{key}.spring", _MISSING if j.spring is None else "(a table over speeds_rpm)",
                          "a spring table of constant coefficients on every oil film when [damping] is given "
                          "(the Rayleigh fit holds at the undamped modes at rest, each film as its spring), "
                          "or no [damping]")
    return damping


def _position_tolerance(total_length: float) -> float:
    """Two positions closer than this (m) are one station: a micrometre per kilometre of shaft, far below any
    physical feature and far above the round-off of summed section lengths."""
    return 1e-9 * total_length


def _split_at_stations(ck: _Checker, sections: list[Section], entries: list[tuple[str, int, Any]]
                       ) -> tuple[list[Section], Callable[[int, str], int]]:
    """Split sections at every station given by ``z`` that is not a section end yet.

    Returns the sections and a function mapping a node number as written (of the unsplit sections) to its new
    number. A piece of a split section keeps its properties and a share of its FEM elements (at least one).
    """
    ends = [0.0]
    for sec in sections:
        ends.append(ends[-1] + sec.length)
    total = ends[-1]
    tol = _position_tolerance(total)
    cuts: set[float] = set()
    for table, i, e in entries:
        if not isinstance(e, Mapping) or "z" not in e:
            continue
        key = f"{table}[{i}].z" if table != "journal" else "journal.z"
        z = e["z"]
        if not isinstance(z, _REAL) or isinstance(z, bool) or not math.isfinite(z):
            raise ck.fail(key, z, f"an axial position on the shaft, 0..{total:g} m (a number)")
        if not -tol <= z <= total + tol:
            raise ck.fail(key, z, f"an axial position on the shaft, 0..{total:g} m (measured from the left end of "
                                  "the first section): this station is off the shaft")
        if min(abs(z - x) for x in ends) > tol:
            cuts.add(float(z))
    out: list[Section] = []
    new_of_old = [1]
    for k, sec in enumerate(sections):
        inner = sorted(z for z in cuts if ends[k] < z < ends[k + 1])
        bounds = [ends[k], *inner, ends[k + 1]]
        pieces = list(itertools.pairwise(bounds))
        shares = _share_elements(sec.elements, [(b - a) / sec.length for a, b in pieces])
        out += [dataclasses.replace(sec, length=b - a, elements=n) for (a, b), n in zip(pieces, shares, strict=True)]
        new_of_old.append(len(out) + 1)

    def renumber(node: int, key: str) -> int:
        if not 1 <= node <= len(sections) + 1:
            raise ck.fail(key, node, f"an existing node 1..{len(sections) + 1}")
        return new_of_old[node - 1]

    return out, renumber


def _share_elements(elements: int, fractions: list[float]) -> list[int]:
    """Split a section's FEM elements among its pieces in proportion to their lengths, at least one each.

    The shares add up to ``elements`` (largest remainders get the rounding), so a section's element count keeps its
    meaning after a split; only a section cut into more pieces than it has elements gets more (one per piece).

    Examples
    --------
    >>> _share_elements(12, [0.25, 0.5, 0.25]), _share_elements(10, [0.5, 0.5]), _share_elements(1, [0.3, 0.7])
    ([3, 6, 3], [5, 5], [1, 1])
    """
    ideal = [elements * f for f in fractions]
    shares = [max(1, math.floor(x)) for x in ideal]
    while sum(shares) < elements:
        i = max(range(len(shares)), key=lambda i: ideal[i] - shares[i])
        shares[i] += 1
    while sum(shares) > elements and max(shares) > 1:
        i = min((i for i in range(len(shares)) if shares[i] > 1), key=lambda i: ideal[i] - shares[i])
        shares[i] -= 1
    return shares


def _node_at(z: float, node_z: list[float]) -> int:
    """The node (1-based) at axial position ``z`` (a section end after :func:`_split_at_stations`)."""
    k = int(np.argmin([abs(z - x) for x in node_z]))
    return k + 1


# what to do instead of a second bearing at a station: linear beside linear, or either beside an oil film
_ONE_BEARING = {False: "add the stiffnesses and dampings of springs in parallel into one",
                True: "an oil film is the only bearing at its station; a linear stand-in for it goes in its spring "
                      "table"}


def _linear_bearing(ck: _Checker, t: dict[str, Any], key: str, node: int) -> LinearBearing:
    """A checked :class:`LinearBearing` from its table: constant coefficients, or a table over ``speeds_rpm``."""
    coef = {k: t.get(k, 0.0) for k in COEFFICIENTS}
    speeds: tuple[float, ...] = ()
    if "speeds_rpm" in t:
        raw = t["speeds_rpm"]
        if len(raw) < 2 or not all(isinstance(v, _REAL) and not isinstance(v, bool) and math.isfinite(v) and v >= 0
                                   for v in raw):
            raise ck.fail(f"{key}.speeds_rpm", raw, "a list of two or more speeds >= 0 (rev/min), strictly "
                                                    "increasing (coefficients that do not vary are single numbers)")
        speeds = tuple(float(v) for v in raw)
        bad = next(((a, b) for a, b in itertools.pairwise(speeds) if b <= a), None)
        if bad:
            raise ck.fail(f"{key}.speeds_rpm", raw, f"strictly increasing speeds (rev/min), one per entry of each "
                                                    f"coefficient's list ({bad[1]:g} follows {bad[0]:g})")
        for k, v in coef.items():
            if isinstance(v, tuple) and len(v) != len(speeds):
                raise ck.fail(f"{key}.{k}", list(v), f"one value per speed of speeds_rpm ({len(speeds)} values, "
                                                     f"not {len(v)}), or one number for all speeds")
        # a constant given beside a table holds at every speed
        coef = {k: v if isinstance(v, tuple) else (v,) * len(speeds) for k, v in coef.items()}
    else:
        for k, v in coef.items():
            if isinstance(v, tuple):
                raise ck.fail(f"{key}.{k}", list(v), "one number (a list needs speeds_rpm, the speeds it holds at)")
    return LinearBearing(node=node, label=t.get("label", ""), speeds_rpm=speeds, **coef)

