"""Bad arguments get a one-line InputError, valid numpy values are accepted (issue #13, finding group 5).

``test_probe_harness_*`` run the whole probe list of ``tools/probe_inputs.py`` (over 900 probes: every key of the
rig's file and every key issue #14 added, on the Jeffcott rotor, broken in every way, bad arguments to every public
function, valid numpy forms, faults; under a minute on this machine, integrations kept to 2-16 revolutions of 64
steps at one or two speeds) and assert no raw traceback, no silent wrong result and no hang. The tests after them
pin the findings one by one, with the message they give. The description findings (duplicates, clearance, unit
slips, E, BOM, the new keys, stations by z) are pinned in ``tests/test_description.py``.
"""

from __future__ import annotations

import importlib.util
import math
import sys
from collections import Counter

import numpy as np
import pytest

import rotorlib as rl
from rotorlib import InputError, checks, paths, runup, runup_spectra, speed_profile, stability
from rotorlib.response import unbalance_response

_spec = importlib.util.spec_from_file_location("probe_inputs", paths.REPO / "tools" / "probe_inputs.py")
probe_inputs = importlib.util.module_from_spec(_spec)
sys.modules["probe_inputs"] = probe_inputs  # dataclasses look their module up by name
_spec.loader.exec_module(probe_inputs)


@pytest.fixture(scope="module")
def results():
    # the hang limit is generous (probes take well under a second each): it detects hangs, it does not time work
    return probe_inputs.run_all(limit=120.0)



def test_probe_list_covers_the_categories():
    probes = probe_inputs.probes()
    count = Counter(p.category for p in probes)
    assert len(probes) >= 300, count
    assert count["file"] >= 200 and count["args"] >= 300 and count["valid"] >= 50 and count["fault"] >= 4, count
    assert len({(p.category, p.name) for p in probes}) == len(probes)  # each probe named once


@pytest.mark.parametrize("outcome", ["raw traceback", "silent wrong", "hang"])
def test_probe_harness_finds_none(results, outcome):
    bad = [f"{r.probe.category}: {r.probe.name}: {r.detail}" for r in results if r.outcome == outcome]
    print(probe_inputs.table(results))
    assert bad == [], "\n".join(bad)


def test_probe_harness_valid_values_are_accepted(results):
    refused = [f"{r.probe.name}: {r.detail}" for r in results
               if r.probe.category == "valid" and r.outcome != "fine"]
    assert refused == [], "\n".join(refused)


def test_the_classifier_tells_outcomes_apart(tmp_path):
    """The harness itself: each outcome from a probe made to produce it (so a broken classifier fails here)."""
    P = probe_inputs.Probe
    fx = probe_inputs.Fixtures(tmp_path)

    def hang(fx):
        while True:
            pass

    cases = [
        (P("t", "raw", lambda fx: [][1], "error"), "raw traceback"),
        (P("t", "silent", lambda fx: 1.0, "error"), "silent wrong"),
        (P("t", "nan", lambda fx: np.array([1.0, math.nan]), "fine"), "silent wrong"),
        (P("t", "clear", lambda fx: checks.positive_int(0, "f", "n"), "error", ("n",)), "clear error"),
        (P("t", "misleading", lambda fx: checks.positive_int(0, "f", "n"), "error", ("speed",)), "misleading"),
        (P("t", "refused", lambda fx: checks.positive_int(0, "f", "n"), "fine"), "refused valid"),
        (P("t", "fine", lambda fx: 2.0, "fine"), "fine"),
        (P("t", "hang", hang, "fine"), "hang"),
    ]
    for probe, expected in cases:
        assert probe_inputs.run(probe, fx, limit=0.5).outcome == expected, probe.name


# ----------------------------------------------------------------------------------------------------------------
# Wrong argument types: InputError in one line naming function, argument, value and what is allowed
# ----------------------------------------------------------------------------------------------------------------

def _one_line(err: pytest.ExceptionInfo, *words: str) -> str:
    msg = str(err.value)
    assert "\n" not in msg and "allowed:" in msg, msg
    for w in words:
        assert w in msg, msg
    return msg


@pytest.mark.parametrize("value", ["3000", None, [3000.0], {"rpm": 3000}, True, 3000 + 1j])
def test_a_speed_of_the_wrong_type_is_refused_by_every_function(rig, value):
    for fn, name in ((lambda v: rl.modal(rig, v), "modal"), (lambda v: rl.static_equilibrium(rig, v),
                                                             "static_equilibrium"),
                     (lambda v: stability.linear_stability(rig, v), "linear_stability"),
                     (lambda v: rl.integrate(rig, v, revolutions=1, steps_per_rev=64), "integrate")):
        with pytest.raises(InputError) as err:
            fn(value)
        _one_line(err, f"{name}: speed_rpm = {value!r}")


@pytest.mark.parametrize("call, words", [
    (lambda rig: rl.build_model(None), ("build_model: rotor = None", "a Rotor")),
    (lambda rig: rl.modal("data/rig.toml", 3000), ("modal: rotor = 'data/rig.toml'",)),
    (lambda rig: rl.campbell(rig, [0, 1000], n_modes=2.5), ("campbell: n_modes = 2.5", "an integer >= 1")),
    (lambda rig: rl.capone_force("0.1", 0, 0, 0), ("capone: x = '0.1'", "real numbers")),
    (lambda rig: rl.integrate(rig, 3000, revolutions="2"), ("integrate: revolutions = '2'",)),
    (lambda rig: rl.integrate(rig, 3000, revolutions=1, scheme="newmark"), ("integrate: scheme = 'newmark'",)),
    (lambda rig: rl.integrate(rig, 3000, revolutions=1, dofs=5), ("integrate: dofs = 5",)),
    (lambda rig: rl.integrate(rig, 3000, revolutions=1, initial_offset=None), ("integrate: initial_offset = None",)),
    (lambda rig: rl.sweep(rig, ["3000", "4000"], cache=False), ("sweep: speeds_rpm = ['3000', '4000']",)),
    (lambda rig: rl.sweep(rig, [3000], gamma="0", cache=False), ("sweep: gamma = '0'",)),
    (lambda rig: rl.sweep(rig, [3000], contact_eccentricity=None, cache=False),
     ("sweep: contact_eccentricity = None",)),
    (lambda rig: stability.threshold_speed(rig, (1.0,)), ("threshold_speed: speed_range_rpm = (1.0,)",)),
    (lambda rig: stability.threshold_speed(rig, n_grid=0), ("threshold_speed: n_grid = 0", "an integer >= 2")),
    (lambda rig: stability.stability_map(rig, [3000], n_modes="3"), ("stability_map: n_modes = '3'",)),
    (lambda rig: unbalance_response(rig, [1000], "x4"), ("unbalance_response: dofs = 'x4'",)),
    (lambda rig: speed_profile.SpeedProfile.ramp(1000, 2000, "5"), ("rate_rpm_s = '5'",)),
    (lambda rig: runup.integrate_profiles(rig, speed_profile.SpeedProfile.constant(3000, 0.1)),
     ("integrate_profiles: profiles =", "a list")),
    (lambda rig: runup_spectra.whip_speeds(None, 28.0, 1e-6), ("whip_speeds: spec = None",)),
    (lambda rig: rl.format_regime_table(None), ("format_regime_table: rows = None",)),
    (lambda rig: rig.with_unbalance(None, 0.0), ("with_unbalance: me = None",)),
    (lambda rig: rl.load_rotor(None), ("load_rotor: path = None",)),
])
def test_wrong_types_raise_one_line_input_errors(rig, call, words):
    with pytest.raises(rl.RotorlibError) as err:
        call(rig)
    _one_line(err, *words)


def test_sweep_of_a_rotor_without_a_journal_says_so():
    case1 = rl.load_rotor("data/case1_friswell.toml")  # linear bearings only
    with pytest.raises(InputError) as err:
        rl.sweep(case1, [3000.0], revolutions=16, discard=0, steps_per_rev=64, cache=False)
    _one_line(err, "sweep: Case 1", "has no journal bearing", "a [journal] table")


def test_sweep_methods_refuse_bad_arguments(rig):
    s = rl.sweep(rig, [3000, 4000], revolutions=16, discard=0, steps_per_rev=64, cache=False)
    for call, words in ((lambda: s.regimes(node=99), ("Sweep.regimes: node = 99", "[3, 4, 5]")),
                        (lambda: s.regimes(bogus=1), ("unknown keyword 'bogus'", "n_max")),
                        (lambda: s.index(math.nan), ("Sweep.index: speed_rpm = nan",)),
                        (lambda: s.select("a", 5000), ("Sweep.select: speed_min = 'a'",)),
                        (lambda: s.harmonic_amplitude(order=0), ("order = 0", "an integer >= 1")),
                        (lambda: s.time(5), ("Sweep.time: i = 5", "0..1"))):
        with pytest.raises(InputError) as err:
            call()
        _one_line(err, *words)


# ----------------------------------------------------------------------------------------------------------------
# Valid numpy values give the same results as Python floats
# ----------------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("speed", [np.float64(3000), np.int64(3000), np.array(3000.0), 3000, np.float32(3000)])
def test_numpy_speeds_give_the_float_result(rig, speed):
    ref = rl.modal(rig, 3000.0).frequencies_hz
    # exact: the speed is converted to the same float 3000.0 before anything is computed
    np.testing.assert_array_equal(rl.modal(rig, speed).frequencies_hz, ref)
    assert rl.static_equilibrium(rig, speed).eccentricity == rl.static_equilibrium(rig, 3000.0).eccentricity


def test_numpy_arguments_elsewhere(rig):
    th = stability.threshold_speed(rig, np.array([300, 20000]), n_grid=np.int64(12))
    assert th is not None and 8000 < th.speed_rpm < 10000  # the rig's threshold (8,893 rev/min on 40 points)
    s = rl.sweep(rig, np.float64(3000), revolutions=np.int64(16), discard=0, steps_per_rev=64, cache=False)
    assert s.speeds_rpm.tolist() == [3000.0] and s.index(np.int64(3000)) == 0
    assert [u.me for u in rig.with_unbalance(np.array(1e-4), 0.0).unbalances] == [1e-4, 1e-4]
    assert speed_profile.SpeedProfile.ramp(np.int64(1000), np.float64(2000), np.float32(100)).duration_s == 10.0
