"""The paper's wing (rotorlib.paper): the rig's loading conditions, and the wing's place in the import graph.

* loading_condition sets the phases of the rig's two disc unbalances (Sect. 4, Fig. 9), keeps their magnitudes
  (or takes a given me), and refuses another loading or a rotor of another shape in one line each;
* a sweep of ``loading_condition(rig, 1)`` is the sweep of the rig itself (its file's unbalances are in phase), so
  the cache key of a sweep did not change when ``sweep(loading=...)`` went;
* no module of the general library imports rotorlib.paper (the wing imports the library, never the other way);
  the package's ``__init__`` re-exports ``loading_condition`` at the top level until the API is regrouped.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from rotorlib import load_rotor
from rotorlib.errors import InputError
from rotorlib.paper.rig import LOADING_CONDITIONS, loading_condition, require_two_disc_rotor

ROTORLIB = Path(__file__).resolve().parent.parent / "rotorlib"


@pytest.mark.parametrize("loading, phases", [(1, [0.0, 0.0]), (2, [0.0, 180.0])])
def test_loading_sets_the_phases_and_keeps_the_magnitudes(rig, loading, phases):
    r = loading_condition(rig, loading)
    assert [u.phase_deg for u in r.unbalances] == phases == list(LOADING_CONDITIONS[loading])
    assert [u.me for u in r.unbalances] == [u.me for u in rig.unbalances]
    assert [u.node for u in r.unbalances] == [u.node for u in rig.unbalances]
    # a given me replaces both magnitudes (exact: it is stored as given)
    assert [u.me for u in loading_condition(rig, loading, me=2e-4).unbalances] == [2e-4, 2e-4]


def test_the_first_loading_condition_is_the_rig_file_itself(rig):
    # the sweep cache hashes rotor.to_dict(): equal dicts, equal keys
    assert loading_condition(rig, 1).to_dict() == rig.to_dict()


@pytest.mark.parametrize("bad", [3, 0, "1", 1.5, True, None])
def test_a_loading_other_than_1_or_2_is_refused(rig, bad):
    with pytest.raises(InputError, match=r"^loading_condition: loading = .*: allowed: one of \(1, 2\)$"):
        loading_condition(rig, bad)


def test_another_shape_is_refused_with_the_way_to_set_its_unbalances():
    jeffcott = load_rotor("data/jeffcott_two_journals.toml")
    with pytest.raises(InputError, match=r"^loading condition 1: .* has 1 unbalances and 2 oil films: allowed: the "
                                         r"paper's rig .*rotor\.with_unbalance\(me, phase_deg\)$"):
        loading_condition(jeffcott, 1)
    with pytest.raises(InputError, match="rotor"):
        loading_condition(None, 1)
    with pytest.raises(InputError, match=r"^Study: .* has 0 unbalances and no journal bearing"):
        require_two_disc_rotor(load_rotor("data/case1_friswell.toml"), "Study")


def _imports(path: Path) -> set[str]:
    """Absolute names of the rotorlib modules ``path`` imports, at any depth (lazy imports too)."""
    parts = path.relative_to(ROTORLIB.parent).with_suffix("").parts
    package = parts[:-1]  # a module's package, and an __init__'s own
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = ".".join(package[: len(package) - node.level + 1])
                mod = f"{base}.{node.module}" if node.module else base
                out.add(mod)
                out.update(f"{mod}.{a.name}" for a in node.names)
            elif node.module:
                out.add(node.module)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
    return out


def test_no_general_module_imports_the_paper():
    general = [p for p in ROTORLIB.rglob("*.py") if "paper" not in p.relative_to(ROTORLIB).parts]
    assert general
    offenders = {str(p.relative_to(ROTORLIB)): sorted(m for m in _imports(p) if m.startswith("rotorlib.paper"))
                 for p in general}
    assert {k: v for k, v in offenders.items() if v} == {}  # the top-level package included: its API is general
