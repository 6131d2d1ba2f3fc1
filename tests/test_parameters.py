"""Tests of the parameter names shared by the explorer and the atlas (rotorlib.parameters, issue #14 scope 5).

Applying a parameter is checked against the description's own plain form: the variant's ``to_dict()`` must differ
from the base's in exactly the one value the name says (an independent reading of what changed), and a value the
description refuses comes back as its one-line message. The speed rule is checked against the closed-form
critical speed of the Jeffcott rotor on rigid supports.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

import rotorlib as rl
from rotorlib.errors import InputError, RotorFileError, ValidityWarning
from rotorlib.modal import named_at_rest
from rotorlib.paper import loading_condition
from rotorlib.parameters import PAPER_SPEED_RANGE, aliases, apply, parameter, parameters, speed_range

JEFFCOTT_NAMES = ["speed", "unbalance[1].me", "unbalance[1].phase_deg",
                  "journal[A].clearance", "journal[A].viscosity", "journal[A].length",
                  "journal[B].clearance", "journal[B].viscosity", "journal[B].length"]
RIG_NAMES = ["speed", "unbalance[1].me", "unbalance[1].phase_deg", "unbalance[2].me", "unbalance[2].phase_deg",
             "journal[node5].clearance", "journal[node5].viscosity", "journal[node5].length"]


@pytest.fixture(scope="module")
def jeffcott():
    return rl.load_rotor("data/jeffcott_two_journals.toml")


def _leaves(d, path=()):
    """Every number of a rotor's plain form, by its path."""
    if isinstance(d, dict):
        for k, v in d.items():
            yield from _leaves(v, (*path, k))
    elif isinstance(d, list | tuple):
        for i, v in enumerate(d):
            yield from _leaves(v, (*path, i))
    else:
        yield path, d


def _changed(a: rl.Rotor, b: rl.Rotor) -> dict:
    la, lb = dict(_leaves(a.to_dict())), dict(_leaves(b.to_dict()))
    assert la.keys() == lb.keys()
    return {p: (la[p], lb[p]) for p in la if la[p] != lb[p]}


def one_line(msg: str) -> None:
    assert msg and "\n" not in msg and "Traceback" not in msg


def test_names_of_the_rig_and_the_jeffcott(rig, jeffcott):
    assert list(parameters(rig)) == RIG_NAMES
    assert list(parameters(jeffcott)) == JEFFCOTT_NAMES
    assert list(aliases(rig)) == ["me", "phase_deg", "clearance", "viscosity", "length"]
    assert list(aliases(jeffcott)) == ["me", "clearance", "viscosity", "length"]  # one unbalance: no disc-2 phase
    p = parameters(jeffcott)
    # units and values are the description's
    assert (p["unbalance[1].me"].units, p["unbalance[1].me"].value) == ("kg m", 2e-4)
    assert (p["journal[B].clearance"].units, p["journal[B].clearance"].value) == ("m", 50e-6)
    assert (p["journal[A].viscosity"].units, p["journal[A].viscosity"].value) == ("Pa s", 0.02)
    assert (p["journal[A].length"].units, p["journal[A].length"].value) == ("m", 0.025)
    assert p["speed"].units == "rev/min"
    # the ranges of the module's rule, exactly (factors of the described value)
    assert (p["unbalance[1].me"].low, p["unbalance[1].me"].high) == (0.0, 5 * 2e-4)
    assert (p["unbalance[1].phase_deg"].low, p["unbalance[1].phase_deg"].high) == (0.0, 360.0)
    assert (p["journal[A].clearance"].low, p["journal[A].clearance"].high) == (0.7 * 50e-6, 1.3 * 50e-6)
    assert (p["journal[A].viscosity"].low, p["journal[A].viscosity"].high) == (0.5 * 0.02, 1.5 * 0.02)
    # the rig's aliases: the paper's phase of disc 2 from disc 1, the common magnitude
    a = aliases(rig)
    assert (a["phase_deg"].value, a["me"].value, a["clearance"].value) == (0.0, 1.1838e-4, 0.3e-3)


def test_speed_range_rule(rig, jeffcott):
    assert speed_range(rig) == (*PAPER_SPEED_RANGE, 5000.0)  # the paper's shape: the paper's sweeps
    lo, hi, start = speed_range(jeffcott)
    # closed form: a massless simply supported shaft with the disc at mid-span, k = 48 EI / L^3 (the translation
    # decouples from the disc's tilt at mid-span); within 0.1 %: the lumped-mass model's stiffness and the penalty
    # supports (measured: 4e-4 low)
    n1 = math.sqrt(48 * 211e9 * math.pi * 0.05**4 / 64 / 1.0**3 / 50.0) / (2 * math.pi) * 60
    assert start == pytest.approx(n1, rel=1e-3)
    assert (lo, hi) == (math.floor(0.1 * start / 100) * 100, math.ceil(3 * start / 100) * 100) == (200.0, 7200.0)
    # the Jeffcott's linear whirl threshold (about 4,370 rev/min, the issue) lies inside the range
    assert lo < 4370 < hi


@pytest.mark.parametrize("path", ["data/rig.toml", "data/jeffcott_two_journals.toml"])
def test_applying_a_parameter_changes_exactly_that_value(path):
    base = rl.load_rotor(path)
    for name, p in parameters(base).items():
        if name == "speed":
            continue
        new = p.value + 30.0 if p.units == "degree" else p.value * 1.1 + 1e-6
        if p.key == "length" and new / base.journals[p.index].diameter > 0.5:  # the Jeffcott's L/D 0.5 -> 0.55
            with pytest.warns(ValidityWarning, match=r"L/D = 0\.55 is above 0\.5"):
                variant = p.apply(base, new)
        else:
            variant = p.apply(base, new)
        changed = _changed(base, variant)
        if p.kind == "film":
            want = ("journals", p.index, p.key)
        else:
            want = ("unbalances", p.index, p.kind)
        assert changed == {want: (p.value, new)}, name


def test_aliases_set_every_value_they_stand_for(rig, jeffcott):
    assert _changed(jeffcott, apply(jeffcott, {"clearance": 60e-6})) == {
        ("journals", 0, "clearance"): (50e-6, 60e-6), ("journals", 1, "clearance"): (50e-6, 60e-6)}
    assert _changed(rig, apply(rig, {"me": 2e-4})) == {
        ("unbalances", 0, "me"): (1.1838e-4, 2e-4), ("unbalances", 1, "me"): (1.1838e-4, 2e-4)}
    # the phase of disc 2 from disc 1: relative to disc 1's angle, whatever it is
    turned = rig.with_unbalance(1.1838e-4, (30.0, 30.0))
    assert [u.phase_deg for u in apply(turned, {"phase_deg": 180.0}).unbalances] == [30.0, 210.0]
    assert apply(rig, {"phase_deg": 180.0}) == loading_condition(rig, 2)
    # the bearing[...] spelling is journal[...]
    assert apply(jeffcott, {"bearing[B].viscosity": 0.03}) == apply(jeffcott, {"journal[B].viscosity": 0.03})


@pytest.mark.parametrize("name, value, match", [
    # the description names the film refused (several films: journal['A']...)
    ("journal[A].clearance", 0.0, "with_journal: journal['A'].clearance = 0.0: allowed: a number > 0"),
    ("journal[B].viscosity", -0.02, "with_journal: journal['B'].viscosity = -0.02: allowed: a number > 0"),
    ("journal[B].viscosity", float("nan"), "with_journal: journal['B'].viscosity = nan"),
    ("viscosity", 0.0, "with_journal: journal['A'].viscosity = 0.0: allowed: a number > 0"),  # the first film
    ("unbalance[1].me", -1e-4, "with_unbalance: unbalance[1].me = -0.0001: allowed: a number >= 0"),
    ("unbalance[1].phase_deg", float("inf"), "with_unbalance: unbalance[1].phase_deg = inf"),
])
def test_the_description_refuses_bad_values_in_one_line(jeffcott, name, value, match):
    with pytest.raises(RotorFileError, match=match.replace("[", r"\[").replace("]", r"\]")) as err:
        apply(jeffcott, {name: value})
    one_line(str(err.value))


@pytest.mark.parametrize("name", ["unbalance[2].me", "journal[C].clearance", "journal[A].diameter", "speed_rpm",
                                  "me1", "phase_deg", 3])
def test_unknown_names_list_the_allowed_ones(jeffcott, name):
    with pytest.raises(InputError) as err:
        parameter(jeffcott, name, "Study")
    msg = str(err.value)
    one_line(msg)
    assert msg.startswith(f"Study: parameter {name!r} is not one of Jeffcott rotor on two short journal bearings: "
                          "allowed: ")
    assert msg.endswith(", ".join(JEFFCOTT_NAMES) + ", or the aliases me, clearance, viscosity, length")


def test_apply_refuses_the_speed_and_two_names_for_one_value(rig, jeffcott):
    with pytest.raises(InputError, match=r"parameter 'speed' is not a description value: allowed: give it to the "
                                         r"analysis as its speed \(speed_rpm\)"):
        apply(jeffcott, {"speed": 3000.0})
    for a, b in (("me", "unbalance[2].me"), ("clearance", "journal[node5].clearance"),
                 ("phase_deg", "unbalance[1].phase_deg")):
        with pytest.raises(InputError, match=rf"apply: parameters '{re.escape(a)}' and '{re.escape(b)}' set the "
                                             "same value of Paper rig"):
            apply(rig, {a: 1.0, b: 1.0})
    # different values of one film, or of two films, are independent
    v = apply(jeffcott, {"journal[A].clearance": 40e-6, "journal[A].viscosity": 0.03, "journal[B].clearance": 60e-6})
    assert [(j.clearance, j.viscosity) for j in v.journals] == [(40e-6, 0.03), (60e-6, 0.02)]


def test_grid_spans_the_range(rig, jeffcott):
    c = parameter(jeffcott, "journal[A].clearance")
    g = c.grid(3)
    np.testing.assert_allclose(g, [35e-6, 50e-6, 65e-6], rtol=1e-12)
    assert parameter(rig, "unbalance[2].phase_deg").grid(4) == [0.0, 90.0, 180.0, 270.0]  # 360 is 0
    with pytest.raises(InputError, match=r"Parameter\.grid: n = 0: allowed: a whole number >= 1"):
        c.grid(0)


def test_a_zero_unbalance_ranges_from_the_others_or_the_balance_grade(rig, jeffcott):
    half = rig.with_unbalance((0.0, 1.1838e-4), (0.0, 0.0))
    assert parameter(half, "unbalance[1].me").high == 5 * 1.1838e-4  # the largest of the rotor
    none = jeffcott.with_unbalance(0.0, 0.0)
    # ISO 1940 G 2.5 at the top speed (7,200 rev/min): 54 kg x 2.5 mm/s / 754 rad/s, the Jeffcott's total mass
    # (point masses, massless shaft) read off the description
    mass = sum(p.mass for p in jeffcott.points)
    ref = mass * 2.5e-3 / (7200 * math.pi / 30)
    assert parameter(none, "unbalance[1].me").high == pytest.approx(5 * ref, rel=1e-12)


@pytest.mark.filterwarnings("ignore::rotorlib.errors.ValidityWarning")  # Case 2's L/D of 0.71: its own tests
@pytest.mark.parametrize("path", ["data/rig.toml", "data/case2_muszynska.toml", "data/jeffcott_two_journals.toml",
                                  "data/compressor.toml"])
def test_the_naming_rule_is_the_sweeps(path):
    # named_at_rest (what the explorer and the atlas name their regimes by) reads the description; a sweep's
    # references="auto" rule reads its record: they must agree (a tiny sweep: its numbers are not what is checked)
    rotor = rl.load_rotor(path)
    s = rl.sweep(rotor, [3000.0], revolutions=16, discard=0, steps_per_rev=32, cache=False, progress=False)
    assert named_at_rest(rotor) == (s.reference_rule() == "at-rest")
