"""Rotor descriptions (rotorlib.description): refusals of bad files, the shipped files, round trips.

Every bad description is the paper rig (data/rig.toml) with one thing broken, written to a TOML file
in tmp_path, so the whole path (file -> tomllib -> checks) runs. The contract (CONTRIBUTING.md,
data/README.md): one line naming the file, the key, the value and what is allowed, as
``<file>: <key> = <value>: allowed: <what>``.
"""

from __future__ import annotations

import copy
import json
import math
import tomllib
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import rotorlib as rl
from rotorlib import RotorFileError, load_rotor, rotor_from_dict
from rotorlib.paths import DATA

SHIPPED = ["rig.toml", "case1_friswell.toml", "case2_muszynska.toml", "jeffcott_two_journals.toml", "compressor.toml"]
# shipped files whose short-bearing film is used beyond L/D = 0.5, with the ValidityWarning they load with
VALIDITY = {"case2_muszynska.toml": "L/D = 0.712 is above 0.5"}


def parsed(name: str = "rig.toml") -> dict[str, Any]:
    """A fresh parsed copy of a shipped description."""
    return tomllib.loads((DATA / name).read_text())


def to_toml(data: dict[str, Any]) -> str:
    """Write the parsed form back as TOML (enough for descriptions: scalars, arrays, tables,
    arrays of tables, nested tables inline). Top-level plain values come first, as TOML needs."""

    def value(v: Any) -> str:
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, int | float):
            return repr(v)  # repr gives TOML-valid floats, including nan and inf
        if isinstance(v, str):
            return json.dumps(v)  # JSON escapes are valid in TOML basic strings
        if isinstance(v, list):
            return "[" + ", ".join(value(x) for x in v) + "]"
        if isinstance(v, dict):
            return "{" + ", ".join(f"{k} = {value(x)}" for k, x in v.items()) + "}"
        raise TypeError(v)

    def body(t: dict[str, Any]) -> list[str]:
        return [f"{k} = {value(v)}" for k, v in t.items()]

    def is_array_of_tables(v: Any) -> bool:
        return isinstance(v, list) and bool(v) and all(isinstance(x, dict) for x in v)

    lines = [f"{k} = {value(v)}" for k, v in data.items()
             if not isinstance(v, dict) and not is_array_of_tables(v)]
    for k, v in data.items():
        if isinstance(v, dict):
            lines += [f"[{k}]", *body(v)]
        elif is_array_of_tables(v):
            for t in v:
                lines += [f"[[{k}]]", *body(t)]
    return "\n".join(lines) + "\n"


def write(tmp_path: Path, data: dict[str, Any], name: str = "rig.toml") -> Path:
    path = tmp_path / name
    path.write_text(to_toml(data))
    return path


def refusal(path: Path) -> str:
    with pytest.raises(RotorFileError) as err:
        load_rotor(path)
    msg = str(err.value)
    assert "\n" not in msg, msg
    assert msg.startswith(f"{path.name}: "), msg
    return msg


# -------------------------------------------------------------------------------------------------
# The writer round-trips, so the broken files below differ from the rig only where they say
# -------------------------------------------------------------------------------------------------

@pytest.mark.filterwarnings("ignore::rotorlib.errors.ValidityWarning")  # case 2's, asserted in its own test
@pytest.mark.parametrize("name", SHIPPED)
def test_round_trip_through_toml_text(tmp_path, name):
    original = load_rotor(DATA / name)
    again = load_rotor(write(tmp_path, parsed(name), name))
    assert again == original
    assert again.fingerprint() == original.fingerprint()
    assert rotor_from_dict(parsed(name)) == original


# -------------------------------------------------------------------------------------------------
# One thing broken
# -------------------------------------------------------------------------------------------------

def _set(*path_value):
    *path, v = path_value

    def mutate(d):
        for p in path[:-1]:
            d = d[p]
        d[path[-1]] = v
    return mutate


def _del(*path):
    def mutate(d):
        for p in path[:-1]:
            d = d[p]
        del d[path[-1]]
    return mutate


def _append(key, item):
    return lambda d: d[key].append(item)


# id, mutation, key named, value shown, fragment of what is allowed
BROKEN = [
    ("unknown top-level table", _set("bearing", {"node": 2}), "bearing", "{'node': 2}",
     "one of the top-level tables rotor, sections, points"),
    ("unknown top-level value", _set("speed", 3000), "speed", "3000",
     "one of the top-level tables"),
    ("unknown key in a table", _set("sections", 1, "lenght", 0.18), "sections[2].lenght", "0.18",
     "one of the keys length, outer_diameter"),
    ("unknown key in [journal]", _set("journal", "clearence", 3e-4), "journal.clearence", "0.0003",
     "one of the keys node, z, model, label, diameter, length, clearance, viscosity, spring, source"),
    ("unknown key in a nested table", _set("journal", "spring", "kzz", 1e6), "journal.spring.kzz",
     "1000000.0", "one of the keys kxx, kyy, kxy, kyx, cxx, cyy, cxy, cyx, speeds_rpm"),
    ("missing [rotor]", _del("rotor"), "rotor", "(missing)", "[rotor] is required"),
    ("missing name", _del("rotor", "name"), "rotor.name", "(missing)", "this key is required"),
    ("missing section E", _del("sections", 2, "E"), "sections[3].E", "(missing)",
     "a number > 0 (this key is required)"),
    ("missing clearance", _del("journal", "clearance"), "journal.clearance", "(missing)",
     "a number > 0 (this key is required)"),
    ("missing bearing kyy", _del("bearings", 0, "kyy"), "bearings[1].kyy", "(missing)",
     "this key is required"),
    ("missing damping ratios", _del("damping", "ratios"), "damping.ratios", "(missing)",
     "this key is required"),
    ("string for a number", _set("sections", 0, "length", "0.076685"), "sections[1].length",
     "'0.076685'", "a number > 0"),
    ("string for an integer", _set("bearings", 0, "node", "2"), "bearings[1].node", "'2'",
     "an integer >= 1"),
    ("bool for a number", _set("points", 0, "mass", True), "points[1].mass", "True",
     "a number > 0"),
    ("bool for an integer", _set("sections", 0, "elements", True), "sections[1].elements", "True",
     "an integer >= 1"),
    ("float for an integer", _set("points", 2, "node", 3.0), "points[3].node", "3.0",
     "an integer >= 1"),
    ("table for an array (ratios)", _set("damping", "ratios", {"first": 0.02, "second": 0.04}),
     "damping.ratios", "{'first': 0.02, 'second': 0.04}", "two ratios in (0, 1)"),
    ("table for an array of tables", lambda d: d.update(bearings=d["bearings"][0]), "bearings",
     "{'node': 2,", "[[bearings]] (an array of tables)"),
    ("array of tables for a table", lambda d: d.update(journal=[d["journal"]]), "journal",
     "[{'node': 5,", "[journal] (a table)"),
    ("zero length", _set("sections", 1, "length", 0.0), "sections[2].length", "0.0",
     "a number > 0"),
    ("negative length", _set("sections", 1, "length", -0.18), "sections[2].length", "-0.18",
     "a number > 0"),
    ("nan length", _set("sections", 1, "length", math.nan), "sections[2].length", "nan",
     "a number > 0"),
    ("zero mass", _set("points", 2, "mass", 0.0), "points[3].mass", "0.0", "a number > 0"),
    ("negative mass", _set("points", 2, "mass", -0.5919), "points[3].mass", "-0.5919",
     "a number > 0"),
    ("negative inertia", _set("points", 2, "Jd", -2.478e-4), "points[3].Jd", "-0.0002478",
     "a number >= 0"),
    ("inner = outer diameter", _set("sections", 0, "inner_diameter", 0.010),
     "sections[1].inner_diameter", "0.01", "less than outer_diameter = 0.01"),
    ("inner > outer diameter", _set("sections", 0, "inner_diameter", 0.012),
     "sections[1].inner_diameter", "0.012", "less than outer_diameter = 0.01"),
    ("bearing on a node that does not exist", _set("bearings", 0, "node", 9), "bearings[1].node",
     "9", "an existing node 1..6"),
    ("bearing on node 0", _set("bearings", 0, "node", 0), "bearings[1].node", "0",
     "an integer >= 1"),
    ("bearing on the FEM-only stub", _set("bearings", 0, "node", 6), "bearings[1].node", "6",
     "a node of the lumped-mass model 1..5 (z = 0..0.63934 m; this one lies on an FEM-only end stub)"),
    ("unbalance on a node that does not exist", _set("unbalance", 1, "node", 7),
     "unbalance[2].node", "7", "an existing node 1..6"),
    ("journal on a node that does not exist", _set("journal", "node", 12), "journal.node", "12",
     "an existing node 1..6"),
    ("zero clearance", _set("journal", "clearance", 0.0), "journal.clearance", "0.0",
     "a number > 0"),
    ("zero clearance as an integer", _set("journal", "clearance", 0), "journal.clearance", "0",
     "a number > 0"),
    ("negative clearance", _set("journal", "clearance", -3e-4), "journal.clearance", "-0.0003",
     "a number > 0"),
    ("damping ratio 0", _set("damping", "ratios", [0.0, 0.04]), "damping.ratios", "[0.0, 0.04]",
     "two ratios in (0, 1)"),
    ("damping ratio 1", _set("damping", "ratios", [0.02, 1.0]), "damping.ratios", "[0.02, 1.0]",
     "two ratios in (0, 1)"),
    ("negative damping ratio", _set("damping", "ratios", [-0.02, 0.04]), "damping.ratios",
     "[-0.02, 0.04]", "two ratios in (0, 1)"),
    ("damping ratio above 1", _set("damping", "ratios", [0.02, 1.5]), "damping.ratios",
     "[0.02, 1.5]", "two ratios in (0, 1)"),
    ("one damping ratio", _set("damping", "ratios", [0.02]), "damping.ratios", "[0.02]",
     "two ratios in (0, 1)"),
    ("three damping ratios", _set("damping", "ratios", [0.02, 0.04, 0.06]), "damping.ratios",
     "[0.02, 0.04, 0.06]", "two ratios in (0, 1)"),
    ("damping ratio as a string", _set("damping", "ratios", ["0.02", 0.04]), "damping.ratios",
     "['0.02', 0.04]", "two ratios in (0, 1)"),
    ("duplicate damping modes", _set("damping", "modes", [1, 1]), "damping.modes", "[1, 1]",
     "two distinct mode numbers >= 1"),
    ("damping mode 0", _set("damping", "modes", [0, 2]), "damping.modes", "[0, 2]",
     "two distinct mode numbers >= 1"),
    ("fractional damping mode", _set("damping", "modes", [1, 2.5]), "damping.modes", "[1, 2.5]",
     "two distinct mode numbers >= 1"),
    ("three damping modes", _set("damping", "modes", [1, 2, 3]), "damping.modes", "[1, 2, 3]",
     "two distinct mode numbers >= 1"),
    ("damping modes not an array", _set("damping", "modes", 2), "damping.modes", "2",
     "two distinct mode numbers >= 1"),
    ("point with mass and geometry", _set("points", 2, "outer_diameter", 0.1),
     "points[3].outer_diameter", "0.1", "either mass, Jd, Jp or geometry"),
    ("point with inertias but no mass", _del("points", 2, "mass"), "points[3].mass", "(missing)",
     "required with Jd, Jp"),
    ("journal on a node with a linear bearing",
     _append("bearings", {"node": 5, "kxx": 2e8, "kyy": 2e8}), "journal.node", "5",
     "one bearing (linear or oil film) per station (bearings[2] is at node 5, z = 0.63934 m already"),
    ("unknown shaft-mass rule", _set("lmm", "shaft_mass", "distributed"), "lmm.shaft_mass",
     "'distributed'", '"massless" or "lumped"'),
    ("lmm = false between lumped sections", _set("sections", 2, "lmm", False), "sections[3].lmm",
     "False", "false only for end stubs"),
    ("negative gravity", _set("rotor", "gravity", -9.81), "rotor.gravity", "-9.81",
     "a number >= 0"),
    ("no sections", _set("sections", []), "sections", "[]", "at least one [[sections]] table"),
]


@pytest.mark.parametrize("mutate, key, shown, allowed",
                         [b[1:] for b in BROKEN], ids=[b[0] for b in BROKEN])
def test_one_broken_thing_gives_one_line_naming_file_key_value_and_allowed(
        tmp_path, mutate, key, shown, allowed):
    data = parsed()
    mutate(data)
    msg = refusal(write(tmp_path, data))
    assert f": {key} = {shown}" in msg, msg
    head, _, what = msg.partition(": allowed: ")
    assert what and allowed in what, msg
    assert key in head and shown in head


def test_the_same_checks_apply_to_dicts():
    data = parsed()
    data["journal"]["clearance"] = -3e-4
    with pytest.raises(RotorFileError) as err:
        rotor_from_dict(data)
    assert str(err.value) == "<dict>: journal.clearance = -0.0003: allowed: a number > 0"
    with pytest.raises(RotorFileError, match=r"^case: journal\.clearance"):
        rotor_from_dict(data, where="case")


def test_disc_geometry_inner_diameter_not_below_outer(tmp_path):
    data = parsed("case1_friswell.toml")
    data["points"][0]["inner_diameter"] = data["points"][0]["outer_diameter"]
    msg = refusal(write(tmp_path, data, "case1_friswell.toml"))
    assert "points[1].inner_diameter = 0.28: allowed: less than outer_diameter = 0.28" in msg


def test_disc_geometry_incomplete(tmp_path):
    data = parsed("case1_friswell.toml")
    del data["points"][1]["width"]
    msg = refusal(write(tmp_path, data, "case1_friswell.toml"))
    assert "points[2].width = (missing): allowed: a number > 0 (or give mass, Jd, Jp)" in msg


def test_invalid_toml_syntax(tmp_path):
    path = tmp_path / "broken.toml"
    text = (DATA / "rig.toml").read_text()
    assert "clearance = 0.3e-3" in text
    path.write_text(text.replace("clearance = 0.3e-3", "clearance 0.3e-3"))  # no "="
    msg = refusal(path)
    assert "not valid TOML" in msg and "line" in msg and "allowed: a TOML file" in msg


def test_missing_file(tmp_path):
    path = tmp_path / "no_such_rotor.toml"
    with pytest.raises(RotorFileError) as err:
        load_rotor(path)
    msg = str(err.value)
    assert "\n" not in msg and "no_such_rotor.toml" in msg and "no such file" in msg


@pytest.mark.parametrize("kind", ["directory", "not UTF-8"])
def test_unreadable_file(tmp_path, kind):
    if kind == "directory":
        path = tmp_path / "rotor.toml"
        path.mkdir()
    else:
        path = tmp_path / "latin1.toml"
        path.write_bytes('[rotor]\nname = "Müller"\n'.encode("latin-1"))
    msg = refusal(path)
    assert "cannot be read" in msg and "allowed: a readable UTF-8 TOML file" in msg


# -------------------------------------------------------------------------------------------------
# The shipped files
# -------------------------------------------------------------------------------------------------

@pytest.mark.filterwarnings("ignore::rotorlib.errors.ValidityWarning")  # case 2's, asserted in its own test
@pytest.mark.parametrize("name, n_nodes, journal_nodes, n_points, n_bearings", [
    ("rig.toml", 6, (5,), 5, 1),
    ("case1_friswell.toml", 7, (), 2, 2),
    ("case2_muszynska.toml", 4, (4,), 4, 1),
    ("jeffcott_two_journals.toml", 3, (1, 3), 3, 0),
    ("compressor.toml", 11, (3, 10), 3, 0),  # six sections, split at the bearings and impellers (by z)
])
def test_shipped_files_load(name, n_nodes, journal_nodes, n_points, n_bearings):
    rotor = load_rotor(f"data/{name}")  # relative to the repository root, whatever the cwd
    assert rotor.n_nodes == n_nodes
    assert tuple(j.node for j in rotor.journals) == journal_nodes
    assert (len(rotor.points), len(rotor.bearings)) == (n_points, n_bearings)
    assert rotor.source.endswith(name)
    assert math.isclose(rotor.node_z[-1], sum(s.length for s in rotor.sections), rel_tol=1e-15)


def test_rig_nodes_and_stub():
    rig = load_rotor("data/rig.toml")
    assert rig.lmm_nodes == (1, 2, 3, 4, 5)  # node 6 ends the FEM-only stub
    assert [s.elements for s in rig.sections] == [3, 7, 8, 7, 1]  # FEM nodes 1, 4, 11, 19, 26, 27


def annular_disc(rho, outer_d, inner_d, width):
    """Closed form for a uniform annular disc: mass, polar and diametral moments (centre)."""
    ro, ri = outer_d / 2, inner_d / 2
    m = rho * math.pi * (ro**2 - ri**2) * width
    jp = m * (ro**2 + ri**2) / 2
    jd = m * (3 * (ro**2 + ri**2) + width**2) / 12
    return m, jp, jd


def test_disc_geometry_gives_the_annular_disc_closed_form():
    rotor = load_rotor("data/case1_friswell.toml")
    # Friswell et al. Ex. 5.9.1: 70 mm wide, 50 mm bore, 280 and 350 mm outside, 7810 kg/m^3
    for point, outer in zip(rotor.points, (0.28, 0.35), strict=True):
        m, jp, jd = annular_disc(7810, outer, 0.05, 0.07)
        # 1e-12: the same algebra evaluated in a different order, rounding only
        assert math.isclose(point.mass, m, rel_tol=1e-12)
        assert math.isclose(point.Jp, jp, rel_tol=1e-12)
        assert math.isclose(point.Jd, jd, rel_tol=1e-12)
    # by hand: 7810 pi (0.14^2 - 0.025^2) 0.07 = 32.6 kg; 7810 pi (0.175^2 - 0.025^2) 0.07 = 51.5 kg
    assert 32.5 < rotor.points[0].mass < 32.7 and 51.4 < rotor.points[1].mass < 51.6


def _one_disc(**disc):
    return rotor_from_dict({
        "rotor": {"name": "disc"},
        "sections": [{"length": 0.5, "outer_diameter": 0.02, "E": 2e11, "G": 8e10, "density": 0}],
        "points": [{"node": 1, **disc}],
    })


def test_disc_geometry_limits():
    # a solid disc: Jp = m r^2 / 2
    (p,) = _one_disc(outer_diameter=0.2, width=0.01, density=7800).points
    assert math.isclose(p.Jp, p.mass * 0.1**2 / 2, rel_tol=1e-12)
    # a thin disc obeys the perpendicular-axis theorem, Jd -> Jp / 2 (to order w^2 / r^2)
    (p,) = _one_disc(outer_diameter=0.2, inner_diameter=0.05, width=1e-6, density=7800).points
    assert math.isclose(p.Jd, p.Jp / 2, rel_tol=1e-9)
    # a slender rod: Jd -> m L^2 / 12 (to order r^2 / L^2), and Jp / Jd = 6 r^2 / L^2
    (p,) = _one_disc(outer_diameter=1e-4, width=1.0, density=7800).points
    assert math.isclose(p.Jd, p.mass / 12, rel_tol=1e-7)
    assert math.isclose(p.Jp / p.Jd, 6 * 0.5e-4**2, rel_tol=1e-7)


# -------------------------------------------------------------------------------------------------
# fingerprint
# -------------------------------------------------------------------------------------------------

PROVENANCE = {"source", "description"}  # free text, not physics
NAMES = {"label", "name"}  # free text too, but part of the identity the fingerprint hashes


def _leaves(d, path=()):
    """Every (path, value) of the parsed form that is not provenance or a name."""
    if isinstance(d, dict):
        for k, v in d.items():
            if k not in PROVENANCE | NAMES:
                yield from _leaves(v, (*path, k))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            yield from _leaves(v, (*path, i))
    else:
        yield path, d


def _candidates(v):
    if isinstance(v, bool):
        return [not v]
    if isinstance(v, int):
        return [v + 1, v - 1, v + 2]
    if isinstance(v, float):  # a position at the right end (z) has no valid value above it
        return [v * 1.01, v * 0.99] if v else [1e-3]
    return {"massless": ["lumped"], "lumped": ["massless"]}.get(v, [])


def _swapped_node(data, path, new):
    """``path`` (a node) set to ``new``, and the entry of the same table at ``new`` moved to the old node.

    One entry per node is allowed, and the rig has a point at every node: moving a point means swapping two.
    """
    d = copy.deepcopy(data)
    table, i, _ = path
    old = d[table][i]["node"]
    for j, t in enumerate(d[table]):
        if j != i and t.get("node") == new:
            t["node"] = old
    d[table][i]["node"] = new
    return d


# leaves with no other valid value yet: "short" is the only film model (a second makes the model a leaf to vary)
UNVARIED = {"model"}


def _variants(name):
    """One rotor per physical leaf of the file, with that leaf changed to a value that is valid."""
    data = parsed(name)
    for path, v in _leaves(data):
        if path[-1] in UNVARIED:
            continue
        tries = []
        for new in _candidates(v):
            d = copy.deepcopy(data)
            _set(*path, new)(d)
            tries.append(d)
        if path[-1] == "node" and len(path) == 3:
            tries += [_swapped_node(data, path, new) for new in _candidates(v)]
        for d in tries:
            try:
                yield path, rotor_from_dict(d)
                break
            except RotorFileError:
                continue
        else:
            raise AssertionError(f"no valid change of {path} = {v!r}")


# the walk makes implausible values on purpose (a density of 0.001, L/D = 0.505): their warnings are due
@pytest.mark.filterwarnings("ignore::rotorlib.errors.RotorlibWarning")
@pytest.mark.parametrize("name", SHIPPED)
def test_fingerprint_changes_with_every_physical_value(name):
    base = load_rotor(DATA / name).fingerprint()
    seen = {}
    for path, rotor in _variants(name):
        fp = rotor.fingerprint()
        assert fp != base, f"{name}: changing {path} leaves the fingerprint unchanged"
        seen[path] = fp
    assert len(seen) > 20  # the walk did reach the leaves


def test_fingerprint_changes_with_gravity_and_defaults_are_explicit():
    data = parsed()
    base = rotor_from_dict(data).fingerprint()
    data["rotor"]["gravity"] = 9.81  # the default, now written out
    assert rotor_from_dict(data).fingerprint() == base
    data["rotor"]["gravity"] = 9.80
    assert rotor_from_dict(data).fingerprint() != base


@pytest.mark.filterwarnings("ignore::rotorlib.errors.ValidityWarning")  # case 2's, asserted in its own test
@pytest.mark.parametrize("name", SHIPPED)
def test_fingerprint_ignores_provenance_text(tmp_path, name):
    original = load_rotor(DATA / name)
    data = parsed(name)

    def reword(d):
        if isinstance(d, dict):
            for k in list(d):
                if k in PROVENANCE:
                    d[k] = "reworded provenance"
                else:
                    reword(d[k])
        elif isinstance(d, list):
            for x in d:
                reword(x)

    reword(data)
    data["rotor"]["description"] = "a new description"
    for table in ("sections", "points", "bearings", "unbalance"):
        for t in data.get(table, []):
            t["source"] = "added source"
    again = load_rotor(write(tmp_path, data, "elsewhere.toml"))
    assert again.source != original.source  # a different file ...
    assert again == original  # ... and text, but the same rotor
    assert again.fingerprint() == original.fingerprint()


# -------------------------------------------------------------------------------------------------
# Variants
# -------------------------------------------------------------------------------------------------

def test_with_unbalance_sets_magnitudes_and_phases():
    rig = load_rotor("data/rig.toml")
    lc2 = rig.with_unbalance(1.1838e-4, (0.0, 180.0))  # the second loading condition, Fig. 9b
    assert [(u.node, u.me, u.phase_deg) for u in lc2.unbalances] == [(3, 1.1838e-4, 0.0),
                                                                    (4, 1.1838e-4, 180.0)]
    assert [u.phase_deg for u in rig.unbalances] == [0.0, 0.0]  # the original is untouched
    assert lc2.fingerprint() != rig.fingerprint()
    assert lc2.replace(unbalances=rig.unbalances) == rig and lc2.points == rig.points
    same = rig.with_unbalance(tuple(u.me for u in rig.unbalances), 0.0)
    assert same == rig and same.fingerprint() == rig.fingerprint()
    per = rig.with_unbalance((1e-4, 2e-4), 90)
    assert [(u.me, u.phase_deg) for u in per.unbalances] == [(1e-4, 90.0), (2e-4, 90.0)]
    assert all(type(u.me) is float and type(u.phase_deg) is float for u in per.unbalances)


def test_with_unbalance_accepts_numpy_values():
    rig = load_rotor("data/rig.toml")
    a = rig.with_unbalance(np.float64(1e-4), np.array([0.0, 180.0]))
    b = rig.with_unbalance(np.int64(0), (np.int64(0), np.int64(180)))
    assert [u.me for u in a.unbalances] == [1e-4, 1e-4] and [u.me for u in b.unbalances] == [0, 0]
    assert [u.phase_deg for u in b.unbalances] == [0.0, 180.0]


@pytest.mark.parametrize("me, phase, text", [
    ((1e-4,), 0.0, "got 1 magnitudes and 2 phases for 2 unbalances"),
    (1e-4, (0.0, 90.0, 180.0), "got 2 magnitudes and 3 phases for 2 unbalances"),
    (-1e-4, 0.0, "with_unbalance: unbalance[1].me = -0.0001: allowed: a number >= 0"),
    ((1e-4, math.nan), 0.0, "with_unbalance: unbalance[2].me = nan: allowed: a number >= 0"),
    (1e-4, (0.0, math.inf), "unbalance[2].phase_deg = inf: allowed: a finite number"),
    (True, 0.0, "unbalance[1].me = True: allowed: a number >= 0"),
])
def test_with_unbalance_refuses_bad_values(me, phase, text):
    rig = load_rotor("data/rig.toml")
    with pytest.raises(RotorFileError) as err:
        rig.with_unbalance(me, phase)
    msg = str(err.value)
    assert "\n" not in msg and msg.startswith(rig.name) and text in msg, msg


def test_with_journal_changes_only_what_it_is_given():
    rig = load_rotor("data/rig.toml")
    tight = rig.with_journal(clearance=0.25e-3)
    assert tight.journal.clearance == 0.25e-3 and rig.journal.clearance == 0.3e-3
    for k in ("node", "diameter", "length", "viscosity", "spring"):
        assert getattr(tight.journal, k) == getattr(rig.journal, k), k
    assert tight.replace(journals=rig.journals) == rig
    assert tight.fingerprint() != rig.fingerprint()
    assert rig.with_journal(clearance=rig.journal.clearance).fingerprint() == rig.fingerprint()
    both = rig.with_journal(viscosity=np.float64(0.05), length=0.012)
    assert (both.journal.viscosity, both.journal.length, both.journal.clearance) == (0.05, 0.012,
                                                                                     0.3e-3)


@pytest.mark.parametrize("changes, text", [
    ({"clearance": 0.0}, "journal.clearance = 0.0: allowed: a number > 0"),
    ({"clearance": -1e-4}, "journal.clearance = -0.0001: allowed: a number > 0"),
    ({"viscosity": math.nan}, "journal.viscosity = nan: allowed: a number > 0"),
    ({"diameter": "25 mm"}, "journal.diameter = '25 mm': allowed: a number > 0"),
    ({"length": False}, "journal.length = False: allowed: a number > 0"),
    ({"clearence": 2e-4},
     "journal.clearence = 0.0002: allowed: one of diameter, length, clearance"),
    ({"node": 4}, "journal.node = 4: allowed: one of diameter, length, clearance, viscosity"),
])
def test_with_journal_refuses_bad_values(changes, text):
    rig = load_rotor("data/rig.toml")
    with pytest.raises(RotorFileError) as err:
        rig.with_journal(**changes)
    msg = str(err.value)
    assert "\n" not in msg and msg.startswith(f"{rig.name}: with_journal: ") and text in msg, msg


def test_with_journal_needs_a_journal():
    case1 = load_rotor("data/case1_friswell.toml")
    with pytest.raises(RotorFileError) as err:
        case1.with_journal(clearance=1e-4)
    assert str(err.value) == (f"{case1.name}: with_journal: this rotor has no oil-film bearing to change: allowed: "
                              "a rotor with one ([[bearings]] with model = 'short', or [journal])")


# -------------------------------------------------------------------------------------------------
# Issue #13, finding group 5: what loaded silently before
# -------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("table, index, key", [
    ("points", 2, "points[6].node"),        # disc 1 listed twice: f1 was 28.36 -> 23.05 Hz, summed silently
    ("bearings", 0, "bearings[2].node"),
    ("unbalance", 0, "unbalance[3].node"),
])
def test_two_entries_at_one_node_are_refused(tmp_path, table, index, key):
    data = parsed()
    data[table].append(dict(data[table][index]))
    node = data[table][index]["node"]
    z = load_rotor("data/rig.toml").node_z[node - 1]
    noun = {"points": "point", "bearings": "bearing (linear or oil film)", "unbalance": "unbalance"}[table]
    msg = refusal(write(tmp_path, data))
    assert f": {key} = {node}: allowed: one {noun} per station ({table}[{index + 1}] is at node {node}, " \
           f"z = {z:g} m already; " in msg, msg


def test_a_clearance_of_the_journal_radius_or_more_is_refused(tmp_path):
    data = parsed()
    data["journal"]["clearance"] = 0.02  # 20 mm on a 25 mm journal: orbits of 20 mm were integrated before
    msg = refusal(write(tmp_path, data))
    assert ": journal.clearance = 0.02: allowed: a radial clearance less than the journal radius diameter / 2 = " \
           "0.0125 m" in msg, msg
    with pytest.raises(RotorFileError, match=r"with_journal: journal\.clearance = 0\.0125: allowed: a radial"):
        load_rotor("data/rig.toml").with_journal(clearance=0.0125)


def test_an_absurd_young_modulus_is_named_as_such(tmp_path):
    data = parsed()
    data["sections"][1]["E"] = 1e30  # refused before, but as a bad G
    msg = refusal(write(tmp_path, data))
    assert ": sections[2].E = 1e+30: allowed: a Young's modulus" in msg and "1e+08..1.2e+12 Pa" in msg, msg


def test_a_byte_order_mark_is_named(tmp_path):
    path = tmp_path / "bom.toml"
    path.write_bytes(b"\xef\xbb\xbf" + (DATA / "rig.toml").read_bytes())
    msg = refusal(path)
    assert "byte order mark (BOM" in msg and "allowed: UTF-8 without BOM" in msg, msg


def test_a_toml_error_shows_the_line(tmp_path):
    path = tmp_path / "dup.toml"
    path.write_text((DATA / "rig.toml").read_text().replace("clearance = 0.3e-3",
                                                            "clearance = 0.3e-3\nclearance = 0.2e-3"))
    msg = refusal(path)
    assert "not valid TOML" in msg and "'clearance = 0.2e-3'" in msg, msg


@pytest.mark.parametrize("name", sorted(p.name for p in DATA.glob("*.toml")))
def test_shipped_files_load_without_any_warning(name):
    """No shipped file has a unit slip; a film beyond its model's range warns, and only where listed."""
    import warnings

    from rotorlib.errors import ValidityWarning

    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        load_rotor(DATA / name)
    msgs = [f"{w.category.__name__}: {w.message}" for w in record]
    if name in VALIDITY:  # one warning, a ValidityWarning that states the expected error
        assert len(record) == 1 and record[0].category is ValidityWarning, msgs
        assert VALIDITY[name] in msgs[0] and "2-80 % off" in msgs[0] and "3-13 % too high" in msgs[0], msgs
    else:
        assert msgs == []
    assert sorted(SHIPPED) == sorted(p.name for p in DATA.glob("*.toml"))  # and this list is the shipped list


# (table, index, key, slipped value, the key the warning names): each a unit slip a user may make
SLIPS = [
    ("sections", 1, "outer_diameter", 10.0, "sections[2].outer_diameter"),  # 10 mm as m: f1 = 6.9e7 Hz before
    ("sections", 1, "length", 182.514, "sections[2].length"),              # mm as m
    ("sections", 1, "E", 210.0, "sections[2].E"),                          # GPa as Pa
    ("sections", 1, "density", 7.8, "sections[2].density"),                # g/cm^3 as kg/m^3
    ("points", 2, "mass", 591.9, "points[3].mass"),                        # g as kg
    ("points", 2, "Jd", 247.8, "points[3].Jd"),                            # kg mm^2 as kg m^2
    ("journal", None, "viscosity", 40.0, "journal.viscosity"),              # cP as Pa s
    ("journal", None, "clearance", 0.3e-6, "journal.clearance"),            # um as mm
    ("journal", None, "length", 0.1, "journal.length"),                     # L/D = 4, beyond the short bearing
    ("unbalance", 0, "me", 118.38, "unbalance[1].me"),                      # g mm as kg m
    ("rotor", None, "gravity", 981.0, "rotor.gravity"),                     # cm/s^2
    ("bearings", 0, "kxx", 2e14, "bearings[1].kxx"),                       # N/um as N/m
]


@pytest.mark.filterwarnings("ignore::rotorlib.errors.ValidityWarning")  # the L/D = 4 slip is beyond 0.5 as well
@pytest.mark.parametrize("table, index, key, value, named", SLIPS, ids=[s[4] for s in SLIPS])
def test_a_unit_slip_loads_with_a_plausibility_warning_naming_the_value(table, index, key, value, named):
    from rotorlib.errors import PlausibilityWarning, RotorlibWarning

    data = parsed()
    (data[table] if index is None else data[table][index])[key] = value
    with pytest.warns(PlausibilityWarning) as record:
        rotor = rotor_from_dict(data, where="rig.toml")
    msgs = [str(w.message) for w in record]
    assert any(m.startswith(f"rig.toml: {named} = {value!r}") and "a unit slip" in m for m in msgs), msgs
    assert all("\n" not in m for m in msgs) and issubclass(PlausibilityWarning, RotorlibWarning)
    assert isinstance(rotor, rl.Rotor)  # a warning, not an error: the value is used as given


def test_numpy_values_in_a_dictionary_are_accepted():
    data = parsed()
    for p in data["points"]:
        p["node"] = np.int64(p["node"])  # refused before: np.int64 is no int
    for s in data["sections"]:
        s["length"] = np.float32(s["length"])
    rotor = rotor_from_dict(data)
    assert [p.node for p in rotor.points] == [1, 2, 3, 4, 5] and all(type(p.node) is int for p in rotor.points)
    assert all(type(s.length) is float for s in rotor.sections)


def test_an_overflowing_value_is_refused_when_the_model_is_built():
    data = parsed()
    data["sections"][1]["outer_diameter"] = 1e300
    with pytest.warns(rl.errors.PlausibilityWarning, match=r"sections\[2\]\.outer_diameter = 1e\+300"):
        rotor = rotor_from_dict(data)
    with pytest.raises(rl.InputError, match="overflow"):
        rl.build_model(rotor)


# -------------------------------------------------------------------------------------------------
# Issue #14: the new keys (bearings as elements, stations by z, loads), each refused in one line
# -------------------------------------------------------------------------------------------------

JEFFCOTT = "jeffcott_two_journals.toml"  # two films "A" (z = 0) and "B" (z = 1 m), a disc at z = 0.5 m
LINEAR = {"z": 0.5, "model": "linear", "kxx": 1e6, "kyy": 1e6}  # a linear bearing added at the disc


def _linear(**changes):
    """A linear bearing (at the disc, z = 0.5 m) appended to the Jeffcott rotor's [[bearings]], as bearings[3]."""
    return lambda d: d["bearings"].append({**LINEAR, **changes})


def _drop(table, index, key):
    def mutate(d):
        del d[table][index][key]
    return mutate


ON_SHAFT = "an axial position on the shaft, 0..1 m (a number)"
# id, mutation of the Jeffcott file, key named, value shown, fragment of what is allowed
BROKEN_NEW = [
    # model
    ("unknown film model", _set("bearings", 0, "model", "long"), "bearings[1].model", "'long'",
     "one of 'linear', 'short' ('linear': a spring-damper; 'short': Capone's short-bearing oil film"),
    ("model not a string", _set("bearings", 0, "model", 3), "bearings[1].model", "3", "one of 'linear', 'short'"),
    ("model case", _set("bearings", 0, "model", "Short"), "bearings[1].model", "'Short'", "one of 'linear', 'short'"),
    ("film key on a linear bearing", _set("bearings", 0, "model", "linear"), "bearings[1].diameter", "0.05",
     "for model = 'linear' (diameter is an oil film's key: give model = 'short' for a film)"),
    ("linear key on a film", _set("bearings", 0, "kxy", 1e6), "bearings[1].kxy", "1000000.0",
     "for model = 'short' (kxy is a linear bearing's key: give model = 'linear' for one, or put a film's linear "
     "stand-in in its spring table)"),
    ("legacy [journal] as a linear bearing",
     lambda d: d.update(journal={**d["bearings"].pop(1), "model": "linear"}), "journal.model", "'linear'",
     "one of 'short' ('short': Capone's"),
    # z
    ("z as a string", _set("points", 1, "z", "0.5"), "points[2].z", "'0.5'", ON_SHAFT),
    ("z as a bool", _set("unbalance", 0, "z", True), "unbalance[1].z", "True", ON_SHAFT),
    ("z NaN", _set("bearings", 1, "z", math.nan), "bearings[2].z", "nan", ON_SHAFT),
    ("z before the shaft", _set("points", 0, "z", -0.01), "points[1].z", "-0.01",
     "an axial position on the shaft, 0..1 m (measured from the left end of the first section): this station is "
     "off the shaft"),
    ("z beyond the shaft", _set("bearings", 1, "z", 1.2), "bearings[2].z", "1.2", "this station is off the shaft"),
    ("unbalance off the shaft", _set("unbalance", 0, "z", 1.5), "unbalance[1].z", "1.5", "off the shaft"),
    ("node and z", _set("points", 1, "node", 2), "points[2].node", "2",
     "exactly one of node (a node number) or z (axial position, m) per entry"),
    ("neither node nor z", _drop("points", 1, "z"), "points[2].node", "(missing)", "exactly one of node"),
    # the linear bearing's full 2x2 matrices
    ("kxy as a string", _linear(kxy="1e5"), "bearings[3].kxy", "'1e5'",
     "a finite number, or a list of them (one per speed of speeds_rpm)"),
    ("kyx NaN", _linear(kyx=math.nan), "bearings[3].kyx", "nan", "a finite number"),
    ("cxy inf", _linear(cxy=math.inf), "bearings[3].cxy", "inf", "a finite number"),
    ("cyx a bool", _linear(cyx=False), "bearings[3].cyx", "False", "a finite number"),
    ("negative direct stiffness", _linear(kyy=-1e6), "bearings[3].kyy", "-1000000.0", "a number >= 0"),
    ("a table for a coefficient", _linear(cxx={"v": 1.0}), "bearings[3].cxx", "{'v': 1.0}", "a number >= 0"),
    # speeds_rpm
    ("speeds_rpm a number", _linear(speeds_rpm=3000.0), "bearings[3].speeds_rpm", "3000.0", "a list"),
    ("speeds_rpm not increasing", _linear(speeds_rpm=[1000.0, 3000.0, 2000.0], kxx=[1e6, 2e6, 3e6]),
     "bearings[3].speeds_rpm", "[1000.0, 3000.0, 2000.0]", "strictly increasing speeds (rev/min), one per entry of "
     "each coefficient's list (2000 follows 3000)"),
    ("speeds_rpm repeated", _linear(speeds_rpm=[1000.0, 1000.0], kxx=[1e6, 2e6]), "bearings[3].speeds_rpm",
     "[1000.0, 1000.0]", "(1000 follows 1000)"),
    ("speeds_rpm of one speed", _linear(speeds_rpm=[1000.0], kxx=[1e6]), "bearings[3].speeds_rpm", "[1000.0]",
     "a list of two or more speeds >= 0 (rev/min), strictly increasing (coefficients that do not vary are single "
     "numbers)"),
    ("speeds_rpm negative", _linear(speeds_rpm=[-1000.0, 1000.0], kxx=[1e6, 2e6]), "bearings[3].speeds_rpm",
     "[-1000.0, 1000.0]", "a list of two or more speeds >= 0"),
    ("speeds_rpm as strings", _linear(speeds_rpm=["1000", "2000"], kxx=[1e6, 2e6]), "bearings[3].speeds_rpm",
     "['1000', '2000']", "a list of two or more speeds >= 0"),
    ("coefficient list longer than speeds_rpm", _linear(speeds_rpm=[1000.0, 2000.0], kxx=[1e6, 2e6, 3e6]),
     "bearings[3].kxx", "[1000000.0, 2000000.0, 3000000.0]",
     "one value per speed of speeds_rpm (2 values, not 3), or one number for all speeds"),
    ("coefficient list shorter than speeds_rpm", _linear(speeds_rpm=[1000.0, 2000.0, 3000.0], cxy=[1.0, 2.0]),
     "bearings[3].cxy", "[1.0, 2.0]", "one value per speed of speeds_rpm (3 values, not 2)"),
    ("coefficient list without speeds_rpm", _linear(kxx=[1e6, 2e6]), "bearings[3].kxx", "[1000000.0, 2000000.0]",
     "one number (a list needs speeds_rpm, the speeds it holds at)"),
    ("empty coefficient list", _linear(speeds_rpm=[1000.0, 2000.0], kyx=[]), "bearings[3].kyx", "[]",
     "a non-empty list of them"),
    ("NaN inside a coefficient list", _linear(speeds_rpm=[1000.0, 2000.0], kxx=[1e6, math.nan]), "bearings[3].kxx",
     "[1000000.0, nan]", "a number >= 0, or a list of them"),
    # loads
    ("load fx as a string", _set("loads", [{"z": 0.5, "fx": "100"}]), "loads[1].fx", "'100'", "a finite number"),
    ("load fy NaN", _set("loads", [{"z": 0.5, "fy": math.nan}]), "loads[1].fy", "nan", "a finite number"),
    ("load fy inf", _set("loads", [{"z": 0.5, "fy": -math.inf}]), "loads[1].fy", "-inf", "a finite number"),
    ("load of neither fx nor fy", _set("loads", [{"z": 0.5, "label": "gear"}]), "loads[1].fy", "(missing)",
     "a force in N (give fx, fy or both; a load of neither is none)"),
    ("load key misspelt", _set("loads", [{"z": 0.5, "Fy": -100.0}]), "loads[1].Fy", "-100.0",
     "one of the keys node, z, label, fx, fy, source"),
    ("load off the shaft", _set("loads", [{"z": 2.0, "fy": -100.0}]), "loads[1].z", "2.0", "off the shaft"),
    ("load label a number", _set("loads", [{"z": 0.5, "fy": -100.0, "label": 7}]), "loads[1].label", "7",
     "a string"),
    ("two loads at one station", _set("loads", [{"z": 0.5, "fy": -100.0}, {"node": 2, "fx": 50.0}]),
     "loads[2].node", "2", "one load per station (loads[1] is at node 2, z = 0.5 m already; add the loads at a "
     "station into one)"),
    ("loads a table", _set("loads", {"z": 0.5, "fy": -100.0}), "loads", "{'z': 0.5, 'fy': -100.0}",
     "[[loads]] (an array of tables)"),
    # labels
    ("film label a number", _set("bearings", 0, "label", 1), "bearings[1].label", "1", "a string"),
    ("duplicate film labels", _set("bearings", 1, "label", "A"), "bearings[2].label", "'A'",
     "a different label for each oil-film bearing (they name them; bearings[1] has this one)"),
    ("film label like a node name", _set("bearings", 1, "label", "node1"), "bearings[2].label", "'node1'",
     "a label not of the form node<k> (that names a film by its node)"),
    # two bearings at one position
    ("two films at one z", _set("bearings", 1, "z", 0.0), "bearings[2].z", "0.0",
     "one bearing (linear or oil film) per station (bearings[1] is at node 1, z = 0 m already; an oil film is "
     "the only bearing at its station; a linear stand-in for it goes in its spring table)"),
    ("two films at one node", lambda d: d["bearings"][1].update(node=1, z=None) or d["bearings"][1].pop("z"),
     "bearings[2].node", "1", "one bearing (linear or oil film) per station (bearings[1] is at node 1"),
    ("a linear bearing where a film is, by z", _linear(z=1.0), "bearings[3].z", "1.0",
     "one bearing (linear or oil film) per station (bearings[2] is at node 3, z = 1 m already; an oil film is "
     "the only bearing at its station"),
    ("a linear bearing where a film is, by node", lambda d: d["bearings"].append(
        {"node": 1, "kxx": 1e6, "kyy": 1e6}), "bearings[3].node", "1",
     "one bearing (linear or oil film) per station (bearings[1] is at node 1, z = 0 m already; an oil film is the "
     "only bearing"),
    ("two linear bearings at one z", lambda d: d["bearings"].extend([dict(LINEAR), dict(LINEAR)]), "bearings[4].z",
     "0.5", "one bearing (linear or oil film) per station (bearings[3] is at node 2, z = 0.5 m already; add the "
     "stiffnesses and dampings of springs in parallel into one)"),
    ("a film where a linear bearing is, after a split",
     lambda d: d["bearings"].insert(0, {**LINEAR, "z": 0.25}) or d["bearings"][2].update(z=0.25),
     "bearings[3].z", "0.25", "one bearing (linear or oil film) per station (bearings[1] is at z = 0.25 m "
     "already"),
]


@pytest.mark.parametrize("mutate, key, shown, allowed",
                         [b[1:] for b in BROKEN_NEW], ids=[b[0] for b in BROKEN_NEW])
def test_each_new_key_broken_gives_one_line_naming_file_key_value_and_allowed(
        tmp_path, mutate, key, shown, allowed):
    data = parsed(JEFFCOTT)
    mutate(data)
    msg = refusal(write(tmp_path, data, JEFFCOTT))
    assert f": {key} = {shown}: allowed: " in msg, msg
    assert allowed in msg.partition(": allowed: ")[2], msg


def test_a_station_on_an_fem_only_stub_given_by_z_is_refused(tmp_path):
    data = parsed()
    data["unbalance"][0] = {"z": 0.65, "me": 1e-4}  # the rig's stub runs from 0.63934 m to its end
    msg = refusal(write(tmp_path, data))
    assert ": unbalance[1].z = 0.65: allowed: a station of the lumped-mass model, z = 0..0.63934 m (this one lies " \
           "on an FEM-only end stub)" in msg, msg


def test_a_short_film_beyond_ld_one_half_warns_stating_the_expected_error(tmp_path):
    from rotorlib.errors import ValidityWarning

    data = parsed(JEFFCOTT)
    data["bearings"][1]["length"] = 0.030  # L/D = 0.6
    with pytest.warns(ValidityWarning) as record:
        rotor = load_rotor(write(tmp_path, data, JEFFCOTT))
    (w,) = record  # one film beyond the range, one warning
    msg = str(w.message)
    assert "\n" not in msg, msg
    assert msg.startswith(f"{JEFFCOTT}: bearings[2] (B, model = 'short'): L/D = 0.6 is above 0.5"), msg
    # the expected error, as measured against Lund & Thomsen's finite-length tables at L/D = 0.5 (issue #14)
    assert "stiffness and damping terms are 2-80 % off" in msg and "rigid-rotor threshold 3-13 % too high" in msg, msg
    assert rotor.journals[1].length == 0.030  # a warning, not an error: computed as asked
    # a variant made beyond the range warns the same way; L/D = 0.5 itself is inside it
    with pytest.warns(ValidityWarning, match=r"with_journal: journal\['A'\] \(A\): L/D = 0.8 is above 0.5"):
        load_rotor("data/jeffcott_two_journals.toml").with_journal("A", length=0.040)
    data["bearings"][1]["length"] = 0.025
    data["bearings"][0]["length"] = 0.025
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        load_rotor(write(tmp_path, data, JEFFCOTT)).with_journal(length=0.025)


# -------------------------------------------------------------------------------------------------
# Stations by z: a z inside a section splits it; FEM elements are shared; node numbers are those written
# -------------------------------------------------------------------------------------------------

def test_a_station_inside_a_section_splits_it_and_the_fem_shares_its_elements():
    data = parsed("case1_friswell.toml")
    data["sections"][2]["elements"] = 4  # section 3: z = 0.5 .. 0.75 m
    whole = rotor_from_dict(data)
    data["unbalance"] = [{"z": 0.5625, "me": 0.0}]  # a quarter of the way in: nothing physical added
    split = rotor_from_dict(data)
    assert split.n_nodes == whole.n_nodes + 1
    assert [s.length for s in split.sections[2:4]] == [0.0625, 0.1875]
    assert [s.elements for s in split.sections[2:4]] == [1, 3]  # the 4 elements, in proportion to length
    assert sum(s.elements for s in split.sections) == sum(s.elements for s in whole.sections)
    # node numbers given in the file are those of the sections as written: the disc at node 5 stays at 1.0 m
    assert [split.node_z[p.node - 1] for p in split.points] == [0.5, 1.0] == [whole.node_z[p.node - 1]
                                                                             for p in whole.points]
    assert split.unbalances[0].node == 4 and split.node_z[3] == 0.5625
    # the same mesh, so the same FEM: frequencies equal to round-off (1e-9 relative, summed lengths)
    a = rl.modal(whole, 3000.0, model="fem").frequencies_hz[:8]
    b = rl.modal(split, 3000.0, model="fem").frequencies_hz[:8]
    np.testing.assert_allclose(b, a, rtol=1e-9)


def test_elements_are_shared_so_that_they_add_up():
    from rotorlib.rotor_file import _share_elements

    for n, fractions in ((12, [0.25, 0.5, 0.25]), (10, [0.15, 0.3, 0.55]), (3, [0.01, 0.01, 0.98]), (7, [1.0])):
        shares = _share_elements(n, fractions)
        assert sum(shares) == n and min(shares) >= 1, (n, fractions, shares)
        assert all(abs(s - n * f) < 1 for s, f in zip(shares, fractions, strict=True)) or min(fractions) * n < 1
    assert _share_elements(2, [0.2, 0.3, 0.5]) == [1, 1, 1]  # more pieces than elements: one each


def test_the_compressor_stations_by_z():
    comp = load_rotor("data/compressor.toml")
    z = {p.label: comp.node_z[p.node - 1] for p in comp.points} | {j.label: comp.node_z[j.node - 1]
                                                                   for j in comp.journals}
    assert z == pytest.approx({"coupling hub": 0.0, "impeller 1": 0.55, "impeller 2": 0.85, "DE": 0.18,
                               "NDE": 1.22}, abs=1e-12)
    assert [u.node for u in comp.unbalances] == [p.node for p in comp.points[1:]]
    assert sum(s.elements for s in comp.sections) == 2 + 2 + 3 + 12 + 3 + 2  # as written, shared by the splits
    assert all(j.length / j.diameter <= 0.5 for j in comp.journals)


# -------------------------------------------------------------------------------------------------
# Tabulated linear bearings, loads, films: read, interpolated, and round-tripped
# -------------------------------------------------------------------------------------------------

def _everything():
    """The Jeffcott rotor with each new kind of entry: a tabulated cross-coupled linear bearing, a load, a spring."""
    data = parsed(JEFFCOTT)
    data["bearings"].append({"z": 0.25, "model": "linear", "label": "seal", "speeds_rpm": [0.0, 3000.0, 6000.0],
                             "kxx": [1e6, 2e6, 4e6], "kyy": 1.5e6, "kxy": [0.0, 3e5, 9e5], "kyx": [0.0, -3e5, -9e5],
                             "cxx": 200.0, "cyy": [100.0, 200.0, 300.0], "cxy": 10.0, "cyx": -10.0})
    data["bearings"][0]["spring"] = {"kxx": 1e8, "kyy": 1e8, "kxy": 2e7, "cxx": 1e3, "cyy": 1e3}
    data["loads"] = [{"z": 0.5, "fx": 150.0, "fy": -200.0, "label": "gear mesh"}]
    return data


def test_a_tabulated_bearing_is_read_and_interpolated_not_extrapolated():
    rotor = rotor_from_dict(_everything())
    (seal,) = rotor.bearings
    assert seal.tabulated and seal.speeds_rpm == (0.0, 3000.0, 6000.0) and seal.kyy == (1.5e6,) * 3
    K, C = seal.coefficients(4500.0)  # halfway between 3000 and 6000: the mean, exactly (linear interpolation)
    np.testing.assert_array_equal(K, [[3e6, 6e5], [-6e5, 1.5e6]])
    np.testing.assert_array_equal(C, [[200.0, 10.0], [-10.0, 250.0]])
    K0, _ = seal.coefficients(0.0)
    assert K0[0, 0] == 1e6 and K0[0, 1] == 0.0
    with pytest.raises(rl.InputError) as err:
        seal.coefficients(6000.1)
    msg = str(err.value)
    assert msg == ("seal: speed 6000.1 rev/min: allowed: 0..6000 rev/min, the range of its coefficient table "
                   "(speeds_rpm); it is not extrapolated"), msg
    (load,) = rotor.loads
    assert (rotor.node_z[load.node - 1], load.fx, load.fy, load.label) == (0.5, 150.0, -200.0, "gear mesh")
    assert rotor.journals[0].spring.kxy == 2e7 and [j.model for j in rotor.journals] == ["short", "short"]


def test_new_fields_round_trip_through_to_dict_and_json():
    from rotorlib.description import rotor_from_plain

    rotor = rotor_from_dict(_everything())
    again = rotor_from_plain(json.loads(json.dumps(rotor.to_dict())))
    assert again == rotor and again.fingerprint() == rotor.fingerprint()
    assert again.bearings[0].kxx == (1e6, 2e6, 4e6) and isinstance(again.bearings[0].speeds_rpm, tuple)
    assert [j.label for j in again.journals] == ["A", "B"] and again.loads[0].label == "gear mesh"
    for name in SHIPPED:
        import warnings
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", rl.errors.ValidityWarning)  # case 2's, asserted above
            r = load_rotor(DATA / name)
        assert rotor_from_plain(json.loads(json.dumps(r.to_dict()))) == r, name
    # each new field is part of the identity
    for changed in (rotor.replace(loads=()), rotor.replace(journals=(rotor.journals[0].__class__(
            **{**rotor.journals[0].__dict__, "label": "C"}), rotor.journals[1]))):
        assert changed.fingerprint() != rotor.fingerprint()


# -------------------------------------------------------------------------------------------------
# Variants of a rotor with several films
# -------------------------------------------------------------------------------------------------

def test_with_journal_names_one_film_or_changes_all():
    jeff = load_rotor("data/jeffcott_two_journals.toml")
    b = jeff.with_journal("B", clearance=60e-6)
    assert [j.clearance for j in b.journals] == [50e-6, 60e-6]
    assert jeff.with_journal("node1", viscosity=0.03).journals[0].viscosity == 0.03
    assert [j.viscosity for j in jeff.with_journal(viscosity=0.01).journals] == [0.01, 0.01]
    with pytest.raises(RotorFileError) as err:
        jeff.with_journal("B", clearance=0.0)
    assert str(err.value) == (f"{jeff.name}: with_journal: journal['B'].clearance = 0.0: allowed: a number > 0")
    with pytest.raises(rl.InputError) as err:
        jeff.with_journal("C", clearance=60e-6)
    assert str(err.value) == (f"{jeff.name}: journal 'C': allowed: an index 0..1, a label ('A', 'B') or 'node<k>' "
                              "(node1, node3)")
    with pytest.raises(rl.InputError, match=r"has 2 oil-film bearings \(A, B\): allowed here: a rotor with one"):
        jeff.journal  # noqa: B018 - the property is what is tested


def test_rayleigh_damping_needs_each_film_s_spring_stand_in(tmp_path):
    data = parsed(JEFFCOTT)
    data["damping"] = {"ratios": [0.01, 0.02]}
    msg = refusal(write(tmp_path, data, JEFFCOTT))
    assert ": bearings[1].spring = (missing): allowed: a spring table of constant coefficients on every oil film " \
           "when [damping] is given" in msg, msg
    for b in data["bearings"]:
        b["spring"] = {"kxx": 1e8, "kyy": 1e8}
    assert load_rotor(write(tmp_path, data, JEFFCOTT)).damping.ratios == (0.01, 0.02)


def test_the_guide_s_worked_example_is_the_shipped_jeffcott_file_and_its_table_example_loads():
    import re

    text = (DATA / "README.md").read_text()
    jeffcott_block, seal_block = re.findall(r"```toml\n(.*?)```", text, flags=re.S)
    assert rotor_from_dict(tomllib.loads(jeffcott_block)) == load_rotor(DATA / JEFFCOTT)  # the guide cannot drift
    data = parsed(JEFFCOTT)
    data["bearings"] += tomllib.loads(seal_block)["bearings"]
    (seal,) = rotor_from_dict(data).bearings
    assert seal.label == "seal" and seal.coefficients(1500.0)[0][0, 0] == 1.5e6


def test_the_compressor_file_s_calculated_values_hold():
    """Each [CALC] value in data/compressor.toml's comments, re-derived here from the file's other values."""
    comp = load_rotor("data/compressor.toml")
    z = comp.node_z
    shaft = [(s.density * s.area * s.length, z[i] + s.length / 2) for i, s in enumerate(comp.sections)]
    masses = shaft + [(p.mass, z[p.node - 1]) for p in comp.points]
    total = sum(m for m, _ in masses)
    assert round(sum(m for m, _ in shaft), 1) == 60.2 and round(total, 1) == 156.2
    # two supports: moments about the DE journal give the NDE reaction (lever rule), independent of the films
    z_de, z_nde = (z[j.node - 1] for j in comp.journals)
    nde = sum(m * (zm - z_de) for m, zm in masses) / (z_nde - z_de) * comp.gravity
    de = total * comp.gravity - nde
    assert (round(de), round(nde)) == (825, 708)
    # API 617: U = 4 W / N oz-in = 6350 W / N g mm (W kg, N rev/min; 4 oz-in/lb in g mm/kg, to 0.01 %)
    assert abs(4 * 28.349523125 * 25.4 / 0.45359237 / 6350 - 1) < 1e-4
    w = [f / comp.gravity for f in (de, nde)]
    assert [round(6350 * x / 10_000) for x in w] == [53, 46]
    assert all(u.me == 5e-4 for u in comp.unbalances) and 9 < 5e-4 / (53e-6) < 10  # "about ten times"
    # tip speed of the 380 mm impellers at 10,000 rev/min; the impellers' Jd = Jp / 2 + m w^2 / 12 (w = 80 mm)
    assert round(math.pi * 0.38 * 10_000 / 60) == 199
    for p in comp.points[1:]:
        assert round(p.Jp / 2 + p.mass * 0.08**2 / 12, 2) == p.Jd and round(math.sqrt(p.Jp / p.mass), 3) == 0.120
    # ISO VG 32 at 50 C by ASTM D341 (Walther: log log (nu + 0.7) linear in log T) from 32 at 40 C, 5.4 at 100 C
    a, b = (math.log10(math.log10(nu + 0.7)) for nu in (32.0, 5.4))
    slope = (a - b) / (math.log10(373.15) - math.log10(313.15))
    nu50 = 10 ** 10 ** (a - slope * (math.log10(323.15) - math.log10(313.15))) - 0.7
    assert round(nu50, 1) == 21.5 and all(round(nu50 * 1e-6 * 860, 4) == j.viscosity for j in comp.journals)
    assert all(round(2 * j.clearance / j.diameter, 6) == 1.5e-3 for j in comp.journals)
