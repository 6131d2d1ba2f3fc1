"""Rotor descriptions: read a TOML file (schema in ``data/README.md``), check it, and hold it as plain data.

A description is the one source both discretisations (:mod:`rotorlib.lmm`, :mod:`rotorlib.fem`) read. It numbers
its nodes 1..N from the left: node i is the left end of section i, node N the right end of the last section. Every
value is SI. A malformed file is refused with a one-line :class:`~rotorlib.errors.RotorFileError` naming the file,
the key, the value and what is allowed.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import numbers
import re
import tomllib
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .errors import InputError, PlausibilityWarning, RotorFileError

__all__ = [
    "Damping",
    "JournalBearing",
    "LinearBearing",
    "Point",
    "Rotor",
    "Section",
    "Unbalance",
    "load_rotor",
    "rotor_from_dict",
    "rotor_from_plain",
]


@dataclass(frozen=True)
class Section:
    """A uniform shaft section between two consecutive nodes.

    ``elements`` is the number of Timoshenko elements the FEM cuts it into; ``lmm`` is False for an end stub that
    only the FEM models (the lumped-mass model carries its mass in the end point).
    """

    length: float
    outer_diameter: float
    inner_diameter: float
    E: float
    G: float
    density: float
    elements: int = 1
    lmm: bool = True

    @property
    def area(self) -> float:
        """Cross-section area (m^2)."""
        return math.pi / 4 * (self.outer_diameter**2 - self.inner_diameter**2)

    @property
    def I(self) -> float:  # noqa: E743 - the textbook symbol
        """Second moment of area about a diameter (m^4)."""
        return math.pi / 64 * (self.outer_diameter**4 - self.inner_diameter**4)

    @property
    def poisson(self) -> float:
        """Poisson ratio implied by E and G (isotropic material)."""
        return self.E / (2 * self.G) - 1

    @property
    def shear_coefficient(self) -> float:
        """Timoshenko shear coefficient of a (hollow) circular section, Cowper (1966)."""
        nu = self.poisson
        m2 = (self.inner_diameter / self.outer_diameter) ** 2
        return 6 * (1 + nu) * (1 + m2) ** 2 / ((7 + 6 * nu) * (1 + m2) ** 2 + (20 + 12 * nu) * m2)


@dataclass(frozen=True)
class Point:
    """A rigid lumped mass at a node: a disc, a journal sleeve, a coupling half."""

    node: int
    mass: float
    Jd: float
    Jp: float
    label: str = ""


@dataclass(frozen=True)
class LinearBearing:
    """A linear spring-damper bearing acting on the translations of one node."""

    node: int
    kxx: float
    kyy: float
    cxx: float = 0.0
    cyy: float = 0.0
    label: str = ""


@dataclass(frozen=True)
class JournalBearing:
    """The plain (short) journal bearing whose oil film is modelled by Capone's force.

    ``spring`` is the linear bearing that stands in for it where the paper replaces the oil film by a spring
    (natural frequencies, Rayleigh fit, Fig. 10); None if the description gives none.
    """

    node: int
    diameter: float
    length: float
    clearance: float
    viscosity: float
    spring: LinearBearing | None = None


@dataclass(frozen=True)
class Unbalance:
    """A mass unbalance ``me`` (kg m) at a node, at angle ``phase_deg`` from x at tau = 0 (Eq. (4))."""

    node: int
    me: float
    phase_deg: float = 0.0


@dataclass(frozen=True)
class Damping:
    """Rayleigh damping fitted to ``ratios`` at the undamped natural frequencies of ``modes`` (1-based)."""

    ratios: tuple[float, float]
    modes: tuple[int, int] = (1, 2)


@dataclass(frozen=True)
class Rotor:
    """A rotor description. Build one with :func:`load_rotor` or :func:`rotor_from_dict`.

    Use :meth:`replace`, :meth:`with_journal` and :meth:`with_unbalance` to derive variants; the object itself is
    immutable so that it can key caches.
    """

    name: str
    sections: tuple[Section, ...]
    points: tuple[Point, ...] = ()
    bearings: tuple[LinearBearing, ...] = ()
    journal: JournalBearing | None = None
    unbalances: tuple[Unbalance, ...] = ()
    damping: Damping | None = None
    lmm_shaft_mass: str = "massless"
    gravity: float = 9.81
    source: str = field(default="", compare=False)

    @property
    def n_nodes(self) -> int:
        """Number of description nodes (section ends)."""
        return len(self.sections) + 1

    @property
    def node_z(self) -> tuple[float, ...]:
        """Axial position of each node from the left end (m)."""
        z = [0.0]
        for s in self.sections:
            z.append(z[-1] + s.length)
        return tuple(z)

    @property
    def lmm_nodes(self) -> tuple[int, ...]:
        """Nodes the lumped-mass model keeps (ends of the sections with ``lmm = true``)."""
        nodes = {i + 1 for i, s in enumerate(self.sections) if s.lmm} | {
            i + 2 for i, s in enumerate(self.sections) if s.lmm
        }
        return tuple(sorted(nodes))

    def replace(self, **changes: Any) -> Rotor:
        """Return a copy with some fields replaced (``dataclasses.replace``)."""
        return dataclasses.replace(self, **changes)

    def with_journal(self, **changes: float) -> Rotor:
        """Return a copy whose journal bearing has some of ``clearance``, ``viscosity``, ... replaced.

        Examples
        --------
        >>> rotor = load_rotor("data/rig.toml")
        >>> rotor.with_journal(clearance=0.25e-3).journal.clearance
        0.00025
        """
        if self.journal is None:
            raise RotorFileError(f"{self.name}: [journal] is absent: this rotor has no journal bearing to change")
        # A variant gets the checks a file gets: a zero clearance or a NaN viscosity would
        # otherwise reach the oil-film force. Node and spring stay (they need rotor_from_dict).
        ck = _Checker(f"{self.name}: with_journal")
        film = ("diameter", "length", "clearance", "viscosity")
        for k, v in changes.items():
            if k not in film:
                raise ck.fail(f"journal.{k}", v, f"one of {', '.join(film)}")
        values = {k: getattr(self.journal, k) for k in film}
        values |= {k: _plain(v) for k, v in changes.items()}
        t = ck.table("journal", {"node": self.journal.node, **values}, "journal")
        _check_clearance(ck, t)
        return self.replace(journal=dataclasses.replace(self.journal, **{k: t[k] for k in changes}))

    def with_unbalance(self, me: float | tuple[float, ...], phase_deg: float | tuple[float, ...]) -> Rotor:
        """Return a copy with the magnitude and phase of every unbalance set (scalars apply to all).

        Examples
        --------
        >>> rotor = load_rotor("data/rig.toml")
        >>> [u.phase_deg for u in rotor.with_unbalance(1e-4, (0.0, 180.0)).unbalances]
        [0.0, 180.0]
        """
        n = len(self.unbalances)
        mes = _per_unbalance(self.name, "me", me, n)
        phases = _per_unbalance(self.name, "phase_deg", phase_deg, n)
        if len(mes) != n or len(phases) != n:
            raise RotorFileError(
                f"{self.name}: with_unbalance got {len(mes)} magnitudes and {len(phases)} phases for "
                f"{n} unbalances; give one value for all or one per unbalance"
            )
        ck = _Checker(f"{self.name}: with_unbalance")
        ub = []
        for i, (u, m, p) in enumerate(zip(self.unbalances, mes, phases, strict=True), 1):
            t = ck.table("unbalance", {"node": u.node, "me": _plain(m), "phase_deg": _plain(p)},
                         f"unbalance[{i}]")
            ub.append(dataclasses.replace(u, me=t["me"], phase_deg=t["phase_deg"]))
        return self.replace(unbalances=tuple(ub))

    def to_dict(self) -> dict[str, Any]:
        """Plain-data form (JSON-serialisable), the basis of :meth:`fingerprint`."""
        d = dataclasses.asdict(self)
        d.pop("source")
        return d

    def fingerprint(self) -> str:
        """SHA-256 of every physical input: equal fingerprints mean equal rotors.

        Examples
        --------
        >>> a = load_rotor("data/rig.toml")
        >>> a.fingerprint() == a.with_journal(viscosity=0.05).fingerprint()
        False
        """
        text = json.dumps(self.to_dict(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()


def _per_unbalance(name: str, key: str, value: Any, n: int) -> tuple[Any, ...]:
    """One value for all unbalances (a number, numpy scalar or 0-d array) or a sequence of them, as a tuple."""
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    # numbers.Real also takes numpy scalars (np.int64 is no int); the values get the file's checks afterwards
    if isinstance(value, numbers.Real):
        return (value,) * n
    if isinstance(value, str | bytes | Mapping) or not hasattr(value, "__iter__"):
        raise RotorFileError(f"{name}: with_unbalance: {key} = {value!r}: allowed: a number (for every "
                             f"unbalance) or a sequence of {n} numbers")
    return tuple(value)


# --------------------------------------------------------------------------------------------------------------
# Parsing and validation
# --------------------------------------------------------------------------------------------------------------

_REAL = numbers.Real  # numpy floats and ints too (a dictionary built by a script); bool is refused below
_INT = numbers.Integral

# key -> (python types, required?, check, what is allowed); checks see the converted value
_POS = (lambda v: v > 0, "a number > 0")
_NONNEG = (lambda v: v >= 0, "a number >= 0")
_ANY_REAL = (lambda v: math.isfinite(v), "a finite number")
_POS_INT = (lambda v: v >= 1, "an integer >= 1")
_TEXT = (lambda v: True, "a string")
_BOOL = (lambda v: True, "true or false")

_SCHEMA: dict[str, dict[str, tuple]] = {
    "rotor": {
        "name": (str, True, _TEXT),
        "description": (str, False, _TEXT),
        "gravity": (_REAL, False, _NONNEG),
        "source": (str, False, _TEXT),
    },
    "sections": {
        "length": (_REAL, True, _POS),
        "outer_diameter": (_REAL, True, _POS),
        "inner_diameter": (_REAL, False, _NONNEG),
        "E": (_REAL, True, _POS),
        "G": (_REAL, True, _POS),
        "density": (_REAL, True, _NONNEG),
        "elements": (_INT, False, _POS_INT),
        "lmm": (bool, False, _BOOL),
        "source": (str, False, _TEXT),
    },
    "points": {
        "node": (_INT, True, _POS_INT),
        "label": (str, False, _TEXT),
        "mass": (_REAL, False, _POS),
        "Jd": (_REAL, False, _NONNEG),
        "Jp": (_REAL, False, _NONNEG),
        "outer_diameter": (_REAL, False, _POS),
        "inner_diameter": (_REAL, False, _NONNEG),
        "width": (_REAL, False, _POS),
        "density": (_REAL, False, _POS),
        "source": (str, False, _TEXT),
    },
    "bearings": {
        "node": (_INT, True, _POS_INT),
        "label": (str, False, _TEXT),
        "kxx": (_REAL, True, _NONNEG),
        "kyy": (_REAL, True, _NONNEG),
        "cxx": (_REAL, False, _NONNEG),
        "cyy": (_REAL, False, _NONNEG),
        "source": (str, False, _TEXT),
    },
    "journal": {
        "node": (_INT, True, _POS_INT),
        "diameter": (_REAL, True, _POS),
        "length": (_REAL, True, _POS),
        "clearance": (_REAL, True, _POS),
        "viscosity": (_REAL, True, _POS),
        "spring": (dict, False, (lambda v: True, "a table {kxx, kyy, cxx, cyy}")),
        "source": (str, False, _TEXT),
    },
    "journal.spring": {
        "kxx": (_REAL, True, _NONNEG),
        "kyy": (_REAL, True, _NONNEG),
        "cxx": (_REAL, False, _NONNEG),
        "cyy": (_REAL, False, _NONNEG),
        "source": (str, False, _TEXT),
    },
    "unbalance": {
        "node": (_INT, True, _POS_INT),
        "me": (_REAL, True, _NONNEG),
        "phase_deg": (_REAL, False, _ANY_REAL),
        "source": (str, False, _TEXT),
    },
    "damping": {
        "ratios": (list, True, (lambda v: True, "two ratios in (0, 1)")),
        "modes": (list, False, (lambda v: True, "two distinct mode numbers >= 1")),
        "source": (str, False, _TEXT),
    },
    "lmm": {
        "shaft_mass": (str, False, (lambda v: v in ("massless", "lumped"), '"massless" or "lumped"')),
        "source": (str, False, _TEXT),
    },
}
_TOP = {
    "rotor": dict,
    "sections": list,
    "points": list,
    "bearings": list,
    "journal": dict,
    "unbalance": list,
    "damping": dict,
    "lmm": dict,
}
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


_MISSING = object()


def _plain(value: Any) -> Any:
    """A numpy scalar as the Python number the checks expect (a bool stays a bool: refused)."""
    return value.item() if hasattr(value, "item") and not isinstance(value, bool) else value


def _check_clearance(ck: _Checker, t: dict[str, Any]) -> None:
    """A radial clearance at least the journal's radius leaves no journal in the bore: refuse it."""
    radius = t["diameter"] / 2
    if t["clearance"] >= radius:
        raise ck.fail("journal.clearance", t["clearance"], f"a radial clearance less than the journal radius "
                                                           f"diameter / 2 = {radius:g} m (about 1e-3 of it in "
                                                           "practice)")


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


def _implausible(rotor: Rotor, where: str) -> list[str]:
    """One note per value outside :data:`_PLAUSIBLE` (or out of proportion with the shaft), naming it and why."""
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
    for i, b in enumerate(rotor.bearings, 1):
        for k in ("kxx", "kyy"):
            check(f"bearings[{i}].{k}", getattr(b, k), "k")
        for k in ("cxx", "cyy"):
            check(f"bearings[{i}].{k}", getattr(b, k), "c")
    j = rotor.journal
    if j is not None:
        check("journal.diameter", j.diameter, "diameter")
        check("journal.viscosity", j.viscosity, "viscosity")
        check("journal.clearance", j.clearance, "clearance/radius", 2 * j.clearance / j.diameter)
        check("journal.length", j.length, "length/diameter", j.length / j.diameter)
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
    radius = max([s.outer_diameter / 2 for s in rotor.sections] + ([j.diameter / 2] if j else [])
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
    for note in notes:
        warnings.warn(note, PlausibilityWarning, stacklevel=2)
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
    for note in notes:
        warnings.warn(note, PlausibilityWarning, stacklevel=2)
    return rotor


def _build(data: Mapping[str, Any], where: str, source: str) -> tuple[Rotor, list[str]]:
    """The checked rotor and the plausibility notes on it (warned by the public callers)."""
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

    if not data["sections"]:
        raise ck.fail("sections", data["sections"], "at least one [[sections]] table")
    sections = []
    for i, s in enumerate(data["sections"], 1):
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
    n_nodes = len(sections) + 1
    lmm_flags = [s.lmm for s in sections]
    if not any(lmm_flags):
        raise ck.fail("sections[*].lmm", False, "at least one section with lmm = true")
    first, last = lmm_flags.index(True), len(lmm_flags) - 1 - lmm_flags[::-1].index(True)
    for i in range(first, last + 1):
        if not lmm_flags[i]:
            raise ck.fail(f"sections[{i + 1}].lmm", False, "false only for end stubs (sections outside the others)")
    lmm_nodes = set(range(first + 1, last + 3))

    def check_node(key: str, node: int) -> int:
        if not 1 <= node <= n_nodes:
            raise ck.fail(key, node, f"an existing node 1..{n_nodes}")
        if node not in lmm_nodes:
            raise ck.fail(key, node, f"a node of the lumped-mass model {min(lmm_nodes)}..{max(lmm_nodes)} "
                                     "(this one lies on an FEM-only end stub)")
        return node

    def once(seen: dict[int, int], table: str, i: int, node: int, what: str) -> None:
        # two entries at one node would be summed silently by the matrix assembly
        if node in seen:
            raise ck.fail(f"{table}[{i}].node", node, f"one [[{table}]] entry per node ({table}[{seen[node]}] is at "
                                                      f"node {node} already): {what}")
        seen[node] = i

    points = []
    point_at: dict[int, int] = {}
    for i, p in enumerate(data.get("points", []), 1):
        key = f"points[{i}]"
        t = ck.table("points", p, key)
        node = check_node(f"{key}.node", t["node"])
        once(point_at, "points", i, node, "give the mass and inertias of everything at a node in one entry")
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

    def bearing(t: dict[str, Any], node: int) -> LinearBearing:
        return LinearBearing(node, t["kxx"], t["kyy"], t.get("cxx", 0.0), t.get("cyy", 0.0), t.get("label", ""))

    bearings = []
    bearing_at: dict[int, int] = {}
    for i, b in enumerate(data.get("bearings", []), 1):
        t = ck.table("bearings", b, f"bearings[{i}]")
        bearings.append(bearing(t, check_node(f"bearings[{i}].node", t["node"])))
        once(bearing_at, "bearings", i, t["node"], "add the stiffnesses and dampings of springs in parallel into one")

    journal = None
    if "journal" in data:
        t = ck.table("journal", data["journal"], "journal")
        node = check_node("journal.node", t["node"])
        spring = None
        if "spring" in t:
            spring = bearing(ck.table("journal.spring", t["spring"], "journal.spring"), node)
        _check_clearance(ck, t)
        journal = JournalBearing(node, t["diameter"], t["length"], t["clearance"], t["viscosity"], spring)
        if any(b.node == node for b in bearings):
            raise ck.fail("journal.node", node, "a node without a linear bearing (put its spring in journal.spring)")

    unbalances = []
    unbalance_at: dict[int, int] = {}
    for i, u in enumerate(data.get("unbalance", []), 1):
        t = ck.table("unbalance", u, f"unbalance[{i}]")
        unbalances.append(Unbalance(check_node(f"unbalance[{i}].node", t["node"]), t["me"], t.get("phase_deg", 0.0)))
        once(unbalance_at, "unbalance", i, t["node"], "add the unbalances at a node as vectors into one")

    damping = None
    if "damping" in data:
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

    shaft_mass = "massless"
    if "lmm" in data:
        shaft_mass = ck.table("lmm", data["lmm"], "lmm").get("shaft_mass", "massless")

    rotor = Rotor(
        name=head["name"],
        sections=tuple(sections),
        points=tuple(points),
        bearings=tuple(bearings),
        journal=journal,
        unbalances=tuple(unbalances),
        damping=damping,
        lmm_shaft_mass=shaft_mass,
        gravity=head.get("gravity", 9.81),
        source=source,
    )
    return rotor, _implausible(rotor, where)


def rotor_from_plain(data: dict[str, Any]) -> Rotor:
    """Rebuild a :class:`~rotorlib.description.Rotor` from :meth:`Rotor.to_dict` (or its JSON round trip).

    This is the layout of ``Sweep.inputs["rotor"]`` and of the atlas's tasks and files, not the TOML layout that
    :func:`~rotorlib.description.rotor_from_dict` reads. Values are taken as they are (they came from a checked
    rotor); unknown or missing keys raise :class:`~rotorlib.errors.InputError`.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> rig = load_rotor("data/rig.toml")
    >>> rotor_from_plain(json.loads(json.dumps(rig.to_dict()))) == rig
    True
    """
    def build(cls, d, where):
        if not isinstance(d, dict):
            raise InputError(f"rotor_from_plain: {where} = {d!r}: allowed: a table of {cls.__name__} fields")
        names = {f.name for f in dataclasses.fields(cls) if f.name != "source"}
        if set(d) != names:
            extra, missing = sorted(set(d) - names), sorted(names - set(d))
            raise InputError(f"rotor_from_plain: {where} has unknown keys {extra} and lacks {missing}: allowed: "
                             f"the fields of {cls.__name__} (Rotor.to_dict)")
        return d

    d = build(Rotor, data, "rotor")
    journal = None
    if d["journal"] is not None:
        j = dict(build(JournalBearing, d["journal"], "journal"))
        if j["spring"] is not None:
            j["spring"] = LinearBearing(**build(LinearBearing, j["spring"], "journal.spring"))
        journal = JournalBearing(**j)
    damping = None
    if d["damping"] is not None:
        dm = build(Damping, d["damping"], "damping")
        damping = Damping(tuple(dm["ratios"]), tuple(dm["modes"]))
    return Rotor(
        name=d["name"],
        sections=tuple(Section(**build(Section, s, f"sections[{i}]")) for i, s in enumerate(d["sections"], 1)),
        points=tuple(Point(**build(Point, p, f"points[{i}]")) for i, p in enumerate(d["points"], 1)),
        bearings=tuple(LinearBearing(**build(LinearBearing, b, f"bearings[{i}]"))
                       for i, b in enumerate(d["bearings"], 1)),
        journal=journal,
        unbalances=tuple(Unbalance(**build(Unbalance, u, f"unbalances[{i}]"))
                         for i, u in enumerate(d["unbalances"], 1)),
        damping=damping,
        lmm_shaft_mass=d["lmm_shaft_mass"],
        gravity=d["gravity"],
    )
