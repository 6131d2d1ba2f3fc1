"""Names of a rotor description's parameters, shared by the explorer's sliders and the atlas's axes.

A **parameter** is one number of a description that a study varies, named so that a person can read it and a
program can apply it (:func:`apply`, through :meth:`Rotor.with_unbalance` and :meth:`Rotor.with_journal`, so that
a value gets the checks a rotor file gets and a refusal is the description's one-line message):

==============================  ==========  ===============================================================
name                            units       what it sets
==============================  ==========  ===============================================================
``speed``                       rev/min     the shaft speed (not a description value: the run's)
``unbalance[i].me``             kg m        magnitude of the i-th ``[[unbalance]]`` (1-based, file order)
``unbalance[i].phase_deg``      degree      its angle from x at t = 0
``journal[X].clearance``        m           radial clearance of the oil film X
``journal[X].viscosity``        Pa s        its oil viscosity
``journal[X].length``           m           its axial length
==============================  ==========  ===============================================================

X is the film's ``label`` (``journal[A]``), or ``node<k>`` for a film without one (``journal[node5]``);
``bearing[X]`` is read as ``journal[X]``. :func:`parameters` lists them all for a rotor, each with its units, its
described value and a range.

**Aliases** (the paper's atlas and explorer named their axes so, and keep those names): ``me`` sets every
unbalance's magnitude to one value; ``phase_deg``, on a rotor with two unbalances, the phase of the second from the
first (unbalance[2].phase_deg = unbalance[1].phase_deg + value; the paper's loading conditions are 0 and 180);
``clearance``, ``viscosity`` and ``length`` set every film's (the same oil, say). :func:`aliases` lists those a
rotor has.

**Ranges** (a slider's ends, an atlas axis's sensible span; :attr:`Parameter.low`, :attr:`Parameter.high`):

* ``speed``: for a rotor of the paper's shape (one oil film, two unbalances) the paper's sweeps, 600-16,000
  rev/min; for any other, 0.1 to 3 times its first critical speed on rigid supports (the first natural frequency
  at rest with every oil film replaced by a rigid support: the films only lower it, and the oil-whirl threshold of
  a flexible rotor on plain bearings lies near twice the first critical speed, inside the range), rounded out to
  100 rev/min. The described value is that critical speed (rounded to 10 rev/min); for the paper's shape, 5,000.
  Where there is no bending mode, or the model cannot be built, the paper's range.
* ``me``: 0 to 5 times the reference magnitude: the described one, or where that is zero the largest of the rotor,
  or where all are zero the ISO 1940 balance quality G 2.5 at the top speed (total mass x 2.5 mm/s / top angular
  speed).
* ``phase_deg``: 0 to 360 degrees.
* ``clearance``: 0.7 to 1.3 times the described; ``viscosity``: 0.5 to 1.5 times; ``length``: 0.5 to 1.5 times
  (above L/D = 0.5 the short-bearing film warns).

Unknown names are refused with one line listing the names the rotor has.
"""

from __future__ import annotations

import functools
import math
import numbers
import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from .description import Rotor
from .errors import InputError, RotorlibError
from .units import rpm_to_rad_s

__all__ = ["PAPER_DEFAULT_SPEED_RPM", "PAPER_SPEED_RANGE", "Parameter", "aliases", "apply", "film_name",
           "is_paper_shape", "parameter", "parameters", "speed_range"]

PAPER_SPEED_RANGE = (600.0, 16000.0)
"""The speeds of the paper's sweeps (Sect. 4), rev/min: the range of a rotor of the paper's shape."""

PAPER_DEFAULT_SPEED_RPM = 5000.0
"""The explorer's start speed for the paper's shape: oil whip under the first loading condition (Table 5)."""

FILM_KEYS = ("clearance", "viscosity", "length")
_FILM_UNITS = {"clearance": "m", "viscosity": "Pa s", "length": "m"}
_FILM_RANGE = {"clearance": (0.7, 1.3), "viscosity": (0.5, 1.5), "length": (0.5, 1.5)}
_FILM_LONG = {"clearance": "radial clearance", "viscosity": "oil viscosity", "length": "axial length"}
G25 = 2.5e-3  # m/s: ISO 1940 balance quality grade G 2.5 (e_per x omega), the fallback unbalance scale
_NAME = re.compile(r"^(unbalance|journal|bearing)\[([^\]]+)\]\.(\w+)$")


@dataclass(frozen=True)
class Parameter:
    """One named number of a description (or the speed), with what a slider or an atlas axis needs.

    Attributes
    ----------
    name : str
        ``"unbalance[1].me"``, ``"journal[A].clearance"``, ``"speed"``, or an alias (``"me"``, ``"phase_deg"``...).
    units : str
        SI (rev/min for the speed).
    long_name : str
        What it is, for an axis label or a dataset attribute.
    value : float
        The described value (the speed: see the module's rules).
    low, high : float
        The range (the module's rules).
    kind : {"speed", "me", "phase_deg", "relative_phase", "film"}
    index : int or None
        Unbalance or film index (0-based); None: every one (an alias).
    key : str or None
        The film's field (``"clearance"``...) for ``kind = "film"``.
    """

    name: str
    units: str
    long_name: str
    value: float
    low: float
    high: float
    kind: str
    index: int | None = None
    key: str | None = None

    @property
    def targets(self) -> frozenset[tuple[str, int]]:
        """The description values it sets or reads, as (field, index); index -1: every unbalance or film."""
        if self.kind == "speed":
            return frozenset({("speed", 0)})
        if self.kind == "relative_phase":  # reads the first unbalance's phase, sets the second's
            return frozenset({("phase_deg", 0), ("phase_deg", 1)})
        what = self.key if self.kind == "film" else self.kind
        return frozenset({(what, -1 if self.index is None else self.index)})

    def overlaps(self, other: Parameter) -> bool:
        """Whether ``other`` sets or reads a value this one sets: ``me`` and ``unbalance[1].me`` do.

        Examples
        --------
        >>> from rotorlib import load_rotor
        >>> rig = load_rotor("data/rig.toml")
        >>> parameter(rig, "me").overlaps(parameter(rig, "unbalance[2].me"))
        True
        >>> parameter(rig, "phase_deg").overlaps(parameter(rig, "unbalance[1].me"))
        False
        """
        return any((w == v and -1 in (i, j)) or (w, i) == (v, j) for w, i in self.targets for v, j in other.targets)

    def apply(self, rotor: Rotor, value: float) -> Rotor:
        """The variant of ``rotor`` with this parameter at ``value`` (the description's checks, one-line refusals).

        Examples
        --------
        >>> from rotorlib import load_rotor
        >>> j = load_rotor("data/jeffcott_two_journals.toml")
        >>> v = parameter(j, "journal[B].viscosity").apply(j, 0.03)
        >>> [f.viscosity for f in v.journals]
        [0.02, 0.03]
        """
        if self.kind == "speed":
            raise InputError(f"{rotor.name}: parameter 'speed' is not a description value: allowed: give it to the "
                             "analysis as its speed (speed_rpm)")
        if self.kind == "film":
            return rotor.with_journal(which=self.index, **{self.key: value})
        mes = [u.me for u in rotor.unbalances]
        phases = [u.phase_deg for u in rotor.unbalances]
        if self.kind == "me":
            mes = [value] * len(mes) if self.index is None else [*mes[:self.index], value, *mes[self.index + 1:]]
        elif self.kind == "phase_deg":
            phases[self.index] = value
        else:  # relative_phase: the second unbalance from the first; a NaN stays NaN for the description to refuse
            phases[1] = phases[0] + value if isinstance(value, numbers.Real) else value
        return rotor.with_unbalance(tuple(mes), tuple(phases))

    def grid(self, n: int) -> list[float]:
        """``n`` evenly spaced values over the range (a phase grid leaves out 360, which is 0).

        Examples
        --------
        >>> from rotorlib import load_rotor
        >>> parameter(load_rotor("data/rig.toml"), "phase_deg").grid(4)
        [0.0, 90.0, 180.0, 270.0]
        """
        if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < 1:
            raise InputError(f"Parameter.grid: n = {n!r}: allowed: a whole number >= 1")
        periodic = self.kind in ("phase_deg", "relative_phase")
        return [float(v) for v in np.linspace(self.low, self.high, int(n), endpoint=not periodic)]


def is_paper_shape(rotor: Rotor) -> bool:
    """One oil film and two unbalances: the rig's shape, whose explorer and atlas keep the paper's layout."""
    return len(rotor.journals) == 1 and len(rotor.unbalances) == 2


def film_name(rotor: Rotor, i: int) -> str:
    """``journal[X]`` of film ``i``: its label, or ``node<k>``."""
    j = rotor.journals[i]
    return f"journal[{j.label or f'node{j.node}'}]"


def _first_critical_rpm(rotor: Rotor) -> float | None:
    """First natural frequency at rest with every oil film a rigid support (rev/min); None if there is none."""
    from .modal import modal
    from .model import build_model

    m = build_model(rotor, "lmm", "oil")  # the films are left out of K and C: supports added below
    extra = np.zeros_like(m.K)
    rigid = 1e3 * float(np.max(np.abs(np.diag(m.K))))  # a penalty stiff enough to pin, small enough to solve
    for ix, iy in m.film_dofs():
        extra[ix, ix] += rigid
        extra[iy, iy] += rigid
    f = modal(m, 0.0, extra_stiffness=extra).frequencies_hz
    return float(f[0]) * 60.0 if f.size else None


def speed_range(rotor: Rotor) -> tuple[float, float, float]:
    """``(low, high, start)`` speeds of a rotor (rev/min), by the module's rule.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> speed_range(load_rotor("data/rig.toml"))
    (600.0, 16000.0, 5000.0)
    >>> speed_range(load_rotor("data/jeffcott_two_journals.toml"))   # first critical on rigid supports: 2,380
    (200.0, 7200.0, 2380.0)
    """
    if not isinstance(rotor, Rotor):
        raise InputError(f"speed_range: got {type(rotor).__name__}: allowed: a Rotor (rotorlib.load_rotor)")
    return _speed_range(rotor)


@functools.lru_cache(maxsize=32)  # a study applies parameters to one base rotor at every grid point
def _speed_range(rotor: Rotor) -> tuple[float, float, float]:
    if is_paper_shape(rotor):
        return (*PAPER_SPEED_RANGE, PAPER_DEFAULT_SPEED_RPM)
    try:
        n1 = _first_critical_rpm(rotor)
    except RotorlibError:  # a model the rule cannot build (its damping needs stand-ins): the paper's range
        n1 = None
    if n1 is None:  # no bending mode (a rigid rotor): the paper's range is as good a guess as any
        return (*PAPER_SPEED_RANGE, PAPER_DEFAULT_SPEED_RPM)
    low = max(100.0, float(math.floor(0.1 * n1 / 100) * 100))
    return low, float(math.ceil(3 * n1 / 100) * 100), float(round(n1, -1))


def _total_mass(rotor: Rotor) -> float:
    from .model import build_model

    m = build_model(rotor, "lmm", "oil")
    return float(np.trace(m.M[0:2 * m.n_nodes:2, 0:2 * m.n_nodes:2]))  # the x translations


def parameters(rotor: Rotor) -> dict[str, Parameter]:
    """Every parameter of ``rotor`` (the module's names), by name: the speed, each unbalance, each film.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> list(parameters(load_rotor("data/jeffcott_two_journals.toml")))  # doctest: +NORMALIZE_WHITESPACE
    ['speed', 'unbalance[1].me', 'unbalance[1].phase_deg', 'journal[A].clearance', 'journal[A].viscosity',
     'journal[A].length', 'journal[B].clearance', 'journal[B].viscosity', 'journal[B].length']
    >>> p = parameters(load_rotor("data/rig.toml"))["journal[node5].clearance"]
    >>> p.units, p.value, (p.low, p.high)
    ('m', 0.0003, (0.00021, 0.00039))
    """
    if not isinstance(rotor, Rotor):
        raise InputError(f"parameters: got {type(rotor).__name__}: allowed: a Rotor (rotorlib.load_rotor)")
    lo, hi, start = speed_range(rotor)
    out = {"speed": Parameter("speed", "rev/min", "shaft speed", start, lo, hi, "speed")}
    for i, u in enumerate(rotor.unbalances):
        at = f"unbalance[{i + 1}]"
        m = u.me if u.me > 0 else _me_reference(rotor, hi)
        out[f"{at}.me"] = Parameter(f"{at}.me", "kg m", f"unbalance {i + 1} (node {u.node}) magnitude", u.me,
                                    0.0, 5 * m, "me", i)
        out[f"{at}.phase_deg"] = Parameter(f"{at}.phase_deg", "degree", f"unbalance {i + 1} (node {u.node}) angle",
                                           u.phase_deg, 0.0, 360.0, "phase_deg", i)
    for i, j in enumerate(rotor.journals):
        for k in FILM_KEYS:
            v = getattr(j, k)
            a, b = _FILM_RANGE[k]
            name = f"{film_name(rotor, i)}.{k}"
            out[name] = Parameter(name, _FILM_UNITS[k], f"{j.name} (node {j.node}) {_FILM_LONG[k]}", v, a * v, b * v,
                                  "film", i, k)
    return out


@functools.lru_cache(maxsize=32)  # the G 2.5 fallback builds the model
def _me_reference(rotor: Rotor, top_rpm: float) -> float:
    """The magnitude a zero unbalance's range is made from: the largest of the rotor, else G 2.5 at the top speed."""
    mes = [u.me for u in rotor.unbalances if u.me > 0]
    if mes:
        return max(mes)
    return _total_mass(rotor) * G25 / rpm_to_rad_s(top_rpm)


def aliases(rotor: Rotor) -> dict[str, Parameter]:
    """The aliases ``rotor`` has (module docstring), by name: value and range those of the first it stands for.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> list(aliases(load_rotor("data/rig.toml"))), list(aliases(load_rotor("data/jeffcott_two_journals.toml")))
    (['me', 'phase_deg', 'clearance', 'viscosity', 'length'], ['me', 'clearance', 'viscosity', 'length'])
    """
    full = parameters(rotor)
    out: dict[str, Parameter] = {}
    if rotor.unbalances:
        p = full["unbalance[1].me"]
        out["me"] = Parameter("me", "kg m", "unbalance of each disc" if len(rotor.unbalances) == 2 else
                              "magnitude of every unbalance", p.value, p.low, p.high, "me")
    if len(rotor.unbalances) == 2:
        u1, u2 = rotor.unbalances
        out["phase_deg"] = Parameter("phase_deg", "degree", "phase of the unbalance of disc 2 (disc 1 at 0 degrees)",
                                     u2.phase_deg - u1.phase_deg, 0.0, 360.0, "relative_phase")
    if rotor.journals:
        for k in FILM_KEYS:
            p = full[f"{film_name(rotor, 0)}.{k}"]
            long = {"clearance": "journal bearing radial clearance", "viscosity": "oil viscosity",
                    "length": "journal bearing length"}[k]
            out[k] = Parameter(k, p.units, long if len(rotor.journals) == 1 else f"{long} of every film", p.value,
                               p.low, p.high, "film", None, k)
    return out


def _canonical(name: str) -> str:
    m = _NAME.match(name)
    return f"journal[{m.group(2)}].{m.group(3)}" if m and m.group(1) == "bearing" else name


def parameter(rotor: Rotor, name: str, who: str = "parameter") -> Parameter:
    """The parameter (or alias) ``name`` of ``rotor``; an unknown name is refused with the allowed ones.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> j = load_rotor("data/jeffcott_two_journals.toml")
    >>> parameter(j, "bearing[A].clearance").name
    'journal[A].clearance'
    >>> try:
    ...     parameter(j, "unbalance[2].me", "Study")
    ... except InputError as e:
    ...     print(e)  # doctest: +ELLIPSIS
    Study: parameter 'unbalance[2].me' is not one of Jeffcott rotor ...: allowed: speed, unbalance[1].me, ..., or the
    aliases me, clearance, viscosity, length
    """
    if isinstance(name, str):
        full = parameters(rotor)
        key = _canonical(name)
        if key in full:
            return full[key]
        al = aliases(rotor)
        if key in al:
            return al[key]
    else:
        full, al = parameters(rotor), aliases(rotor)
    raise InputError(f"{who}: parameter {name!r} is not one of {rotor.name}: allowed: {', '.join(full)}, or the "
                     f"aliases {', '.join(al)}")


def apply(rotor: Rotor, values: Mapping[str, Any], who: str = "apply") -> Rotor:
    """The variant of ``rotor`` with each named parameter (or alias) at its value, in the mapping's order.

    The speed is not a description value and is refused; two names setting one value (``me`` and
    ``unbalance[1].me``) are refused too, since the result would depend on their order.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> rig = load_rotor("data/rig.toml")
    >>> v = apply(rig, {"phase_deg": 180.0, "unbalance[1].me": 2e-4, "viscosity": 0.05})
    >>> [(u.me, u.phase_deg) for u in v.unbalances], v.journal.viscosity
    ([(0.0002, 0.0), (0.00011838, 180.0)], 0.05)
    """
    if not isinstance(values, Mapping):
        raise InputError(f"{who}: values = {values!r}: allowed: a mapping of parameter names to numbers")
    ps = [parameter(rotor, n, who) for n in values]
    for a, p in enumerate(ps):
        for q in ps[:a]:
            if p.overlaps(q):
                raise InputError(f"{who}: parameters {q.name!r} and {p.name!r} set the same value of {rotor.name}: "
                                 "allowed: one of them")
    out = rotor
    for p, v in zip(ps, values.values(), strict=True):
        out = p.apply(out, v)
    return out
