"""Rotor descriptions held as plain data: the shaft's sections, points, bearings, oil films, unbalances and loads.

A description is the one source both discretisations (:mod:`rotorlib.lmm`, :mod:`rotorlib.fem`) read. It numbers
its nodes 1..N from the left: node i is the left end of section i, node N the right end of the last section. Every
value is SI. A file is read and checked by :mod:`rotorlib.rotor_file` (:func:`~rotorlib.rotor_file.load_rotor`,
schema in ``data/README.md``); a malformed one is refused with a one-line :class:`~rotorlib.errors.RotorFileError`
naming the file, the key, the value and what is allowed.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import numbers
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .bearings import film_model
from .errors import InputError, RotorFileError, ValidityWarning
from .rotor_schema import _check_clearance, _Checker, _plain

__all__ = [
    "COEFFICIENTS",
    "Damping",
    "JournalBearing",
    "LinearBearing",
    "Point",
    "Rotor",
    "Section",
    "StaticLoad",
    "Unbalance",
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


COEFFICIENTS = ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy")


@dataclass(frozen=True)
class LinearBearing:
    """A linear spring-damper bearing acting on the translations of one node: full 2x2 stiffness and damping.

    The force on the shaft is ``-K q - C q'`` with ``K = [[kxx, kxy], [kyx, kyy]]`` (N/m) and ``C`` alike (N s/m);
    cross-coupled terms (``kxy != kyx``) are what an oil film's linearisation has. With ``speeds_rpm`` given, every
    coefficient is a tuple of values at those speeds (strictly increasing), interpolated linearly between them
    (ROSS's convention for tabulated bearings); a speed outside the table is refused, not extrapolated.

    Examples
    --------
    >>> b = LinearBearing(node=2, kxx=(1e6, 2e6), kyy=(1e6, 2e6), speeds_rpm=(1000.0, 3000.0))
    >>> K, C = b.coefficients(2000.0)
    >>> K.tolist(), C.tolist()
    ([[1500000.0, 0.0], [0.0, 1500000.0]], [[0.0, 0.0], [0.0, 0.0]])
    """

    node: int
    kxx: float | tuple[float, ...]
    kyy: float | tuple[float, ...]
    cxx: float | tuple[float, ...] = 0.0
    cyy: float | tuple[float, ...] = 0.0
    label: str = ""
    kxy: float | tuple[float, ...] = 0.0
    kyx: float | tuple[float, ...] = 0.0
    cxy: float | tuple[float, ...] = 0.0
    cyx: float | tuple[float, ...] = 0.0
    speeds_rpm: tuple[float, ...] = ()

    @property
    def tabulated(self) -> bool:
        """True if the coefficients depend on speed (a table over :attr:`speeds_rpm`)."""
        return bool(self.speeds_rpm)

    def coefficients(self, speed_rpm: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Stiffness ``K`` (N/m) and damping ``C`` (N s/m), 2x2, at ``speed_rpm`` (needed only if tabulated)."""
        if not self.tabulated:
            v = [float(getattr(self, k)) for k in COEFFICIENTS]
        else:
            lo, hi = self.speeds_rpm[0], self.speeds_rpm[-1]
            if speed_rpm is None or not lo <= speed_rpm <= hi:
                name = self.label or f"the bearing at node {self.node}"
                raise InputError(f"{name}: speed {speed_rpm!r} rev/min: allowed: {lo:g}..{hi:g} rev/min, the range "
                                 "of its coefficient table (speeds_rpm); it is not extrapolated")
            # a coefficient may stay one number beside the tables (a file's loader makes it a table; a script may not)
            v = [float(np.interp(speed_rpm, self.speeds_rpm, x)) if isinstance(x, tuple) else float(x)
                 for x in (getattr(self, k) for k in COEFFICIENTS)]
        return np.array(v[:4]).reshape(2, 2), np.array(v[4:]).reshape(2, 2)


@dataclass(frozen=True)
class JournalBearing:
    """A plain journal bearing whose oil film is a nonlinear force element (a model of :mod:`rotorlib.bearings`).

    ``model`` names the film model (``"short"``: Capone's short-bearing force, the paper's). ``spring`` is an
    optional linear bearing that stands in for it where the paper replaces the oil film by a spring (natural
    frequencies at rest, Rayleigh fit, Fig. 10); no analysis needs one (the film is linearised where linear
    coefficients are needed).
    """

    node: int
    diameter: float
    length: float
    clearance: float
    viscosity: float
    spring: LinearBearing | None = None
    model: str = "short"
    label: str = ""

    @property
    def name(self) -> str:
        """The label, or a name made from the node."""
        return self.label or f"journal at node {self.node}"


@dataclass(frozen=True)
class StaticLoad:
    """A constant force (N) on the translations of a node besides gravity: a gear mesh, a process load."""

    node: int
    fx: float = 0.0
    fy: float = 0.0
    label: str = ""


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
    """A rotor description. Build one with :func:`~rotorlib.rotor_file.load_rotor` or
    :func:`~rotorlib.rotor_file.rotor_from_dict`.

    Use :meth:`replace`, :meth:`with_journal` and :meth:`with_unbalance` to derive variants; the object itself is
    immutable so that it can key caches.
    """

    name: str
    sections: tuple[Section, ...]
    points: tuple[Point, ...] = ()
    bearings: tuple[LinearBearing, ...] = ()
    journals: tuple[JournalBearing, ...] = ()
    unbalances: tuple[Unbalance, ...] = ()
    loads: tuple[StaticLoad, ...] = ()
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

    @property
    def journal(self) -> JournalBearing | None:
        """The oil-film bearing of a rotor with one (None without any); a rotor with several is refused.

        Code written for one film reads this; code for any rotor reads :attr:`journals`.
        """
        if len(self.journals) > 1:
            raise InputError(f"{self.name} has {len(self.journals)} oil-film bearings "
                             f"({', '.join(j.name for j in self.journals)}): allowed here: a rotor with one (this "
                             "use reads rotor.journal; rotor.journals holds them all)")
        return self.journals[0] if self.journals else None

    def journal_index(self, which: int | str) -> int:
        """Index in :attr:`journals` of a film named by index (0-based), label or ``"node<k>"``.

        Examples
        --------
        >>> from rotorlib import load_rotor
        >>> jeffcott = load_rotor("data/jeffcott_two_journals.toml")
        >>> jeffcott.journal_index("B"), jeffcott.journal_index("node1"), jeffcott.journal_index(1)
        (1, 0, 1)
        """
        if not self.journals:
            raise InputError(f"{self.name}: journal {which!r}: this rotor has no oil-film bearing: allowed: a rotor "
                             "with one ([[bearings]] with model = 'short', or [journal])")
        names = [j.label for j in self.journals]
        if isinstance(which, numbers.Integral) and not isinstance(which, bool) and 0 <= which < len(self.journals):
            return int(which)
        if isinstance(which, str):
            if which in names:
                return names.index(which)
            for i, j in enumerate(self.journals):
                if which == f"node{j.node}":
                    return i
        raise InputError(f"{self.name}: journal {which!r}: allowed: an index 0..{len(self.journals) - 1}, a label "
                         f"({', '.join(repr(n) for n in names if n) or 'none given'}) or 'node<k>' "
                         f"({', '.join(f'node{j.node}' for j in self.journals)})")

    def with_journal(self, which: int | str | None = None, **changes: float) -> Rotor:
        """Return a copy whose oil-film bearing(s) have some of ``clearance``, ``viscosity``, ... replaced.

        ``which`` names one film (:meth:`journal_index`); None changes every film (the same oil, say).

        Examples
        --------
        >>> from rotorlib import load_rotor
        >>> rotor = load_rotor("data/rig.toml")
        >>> rotor.with_journal(clearance=0.25e-3).journal.clearance
        0.00025
        """
        if not self.journals:
            raise RotorFileError(f"{self.name}: with_journal: this rotor has no oil-film bearing to change: allowed: "
                                 "a rotor with one ([[bearings]] with model = 'short', or [journal])")
        # A variant gets the checks a file gets: a zero clearance or a NaN viscosity would
        # otherwise reach the oil-film force. Node and spring stay (they need rotor_from_dict).
        ck = _Checker(f"{self.name}: with_journal")
        film = ("diameter", "length", "clearance", "viscosity")
        for k, v in changes.items():
            if k not in film:
                raise ck.fail(f"journal.{k}", v, f"one of {', '.join(film)}")
        targets = range(len(self.journals)) if which is None else [self.journal_index(which)]
        journals = list(self.journals)
        for i in targets:
            values = {k: getattr(journals[i], k) for k in film}
            values |= {k: _plain(v) for k, v in changes.items()}
            # one film: "journal", as in a file's [journal]; of several, each named as journal_index takes it
            key = "journal" if len(journals) == 1 else f"journal[{journals[i].label or f'node{journals[i].node}'!r}]"
            t = ck.table("journal", {"node": journals[i].node, **values}, key)
            _check_clearance(ck, t, key)
            journals[i] = dataclasses.replace(journals[i], **{k: t[k] for k in changes})
            if {"length", "diameter"} & changes.keys():  # L/D changed: the film's validity range, as for a file
                for note in film_model(journals[i].model).validity(journals[i]):
                    warnings.warn(f"{ck.where}: {key} ({journals[i].name}): {note}", ValidityWarning, stacklevel=2)
        return self.replace(journals=tuple(journals))

    def with_unbalance(self, me: float | tuple[float, ...], phase_deg: float | tuple[float, ...]) -> Rotor:
        """Return a copy with the magnitude and phase of every unbalance set (scalars apply to all).

        Examples
        --------
        >>> from rotorlib import load_rotor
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
        >>> from rotorlib import load_rotor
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



def rotor_from_plain(data: dict[str, Any]) -> Rotor:
    """Rebuild a :class:`~rotorlib.description.Rotor` from :meth:`Rotor.to_dict` (or its JSON round trip).

    This is the layout of ``Sweep.inputs["rotor"]`` and of the atlas's tasks and files, not the TOML layout that
    :func:`~rotorlib.rotor_file.rotor_from_dict` reads. Values are taken as they are (they came from a checked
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

    def linear(b: dict[str, Any], where: str) -> LinearBearing:
        b = dict(build(LinearBearing, b, where))
        for k in (*COEFFICIENTS, "speeds_rpm"):  # JSON turns the tables' tuples into lists
            if isinstance(b[k], list):
                b[k] = tuple(b[k])
        return LinearBearing(**b)

    journals = []
    for i, jd in enumerate(d["journals"], 1):
        j = dict(build(JournalBearing, jd, f"journals[{i}]"))
        if j["spring"] is not None:
            j["spring"] = linear(j["spring"], f"journals[{i}].spring")
        journals.append(JournalBearing(**j))
    damping = None
    if d["damping"] is not None:
        dm = build(Damping, d["damping"], "damping")
        damping = Damping(tuple(dm["ratios"]), tuple(dm["modes"]))
    return Rotor(
        name=d["name"],
        sections=tuple(Section(**build(Section, s, f"sections[{i}]")) for i, s in enumerate(d["sections"], 1)),
        points=tuple(Point(**build(Point, p, f"points[{i}]")) for i, p in enumerate(d["points"], 1)),
        bearings=tuple(linear(b, f"bearings[{i}]") for i, b in enumerate(d["bearings"], 1)),
        journals=tuple(journals),
        unbalances=tuple(Unbalance(**build(Unbalance, u, f"unbalances[{i}]"))
                         for i, u in enumerate(d["unbalances"], 1)),
        loads=tuple(StaticLoad(**build(StaticLoad, x, f"loads[{i}]")) for i, x in enumerate(d["loads"], 1)),
        damping=damping,
        lmm_shaft_mass=d["lmm_shaft_mass"],
        gravity=d["gravity"],
    )
