"""Sweeps and regime names on any rotor (issue #14, scope item 5).

* naming by the rotor's own modes at the running speed: a gyroscopically stiffened disc's whirl, which sits at its
  forward mode at speed and far from its frequency at rest, is named by that mode (the paper's at-rest references
  name it "fn2": the issue's complaint); the modes come from the films linearised at each speed
  (:func:`rotorlib.modal.mode_references` equals :func:`rotorlib.stability.linear_stability`, a second path);
* a decaying transient is never named whirl: a 25 Hz line decaying at -1 1/s is ``"decaying"`` with its rate
  measured, the same line growing at +0.5 1/s is the mode's whirl;
* the rig is unchanged: its categories equal those of the base commit 5d3f1a8, and the rule that keeps it on the
  paper's at-rest references is shown to be needed (its modes at speed would rename speeds);
* several films: ``journal_nodes``, ``journal_node`` refused with a pointer to it, the loading conditions refused
  for other rotors.

Synthetic records are sums of sinusoids at 128 samples per revolution over 100 revolutions (exact, so the
tolerances below are those of the spectral estimates, stated where used).
"""

from __future__ import annotations

import dataclasses
import math
import types

import numpy as np
import pytest

import rotorlib.sweeps as sweeps_module
from rotorlib import load_rotor
from rotorlib.errors import InputError
from rotorlib.examples import example_sweep
from rotorlib.landmarks import involving, landmarks
from rotorlib.modal import ModeLine, ModeReferences, mode_references
from rotorlib.paper.rig import loading_condition
from rotorlib.regime_tables import format_regime_table
from rotorlib.regimes import DECAY_FRACTION, classify
from rotorlib.stability import linear_stability
from rotorlib.sweeps import Sweep, sweep

N, R = 128, 100


def _record(speeds_rpm, lines, films=None):
    """A Sweep of journal orbits: a 1x circle of 20 um plus forward ``lines`` [(amp m, freq Hz, rate 1/s)] per speed.

    ``films`` are the recorded rotor's oil films (``Rotor.to_dict`` form); default one film without a stand-in.
    """
    speeds = np.asarray(speeds_rpm, dtype=float)
    q = np.empty((len(speeds), N * R, 2))
    for i, s in enumerate(speeds):
        t = np.arange(N * R) / (N * s / 60)
        z = 20e-6 * np.exp(2j * np.pi * s / 60 * t)
        for amp, f, rate in lines[i]:
            z = z + amp * np.exp(rate * t) * np.exp(2j * np.pi * f * t)
        q[i, :, 0], q[i, :, 1] = z.real, z.imag - 40e-6
    films = films if films is not None else [{"node": 5, "clearance": 3e-4, "spring": None}]
    inputs = {"model": "synthetic", "rotor": {"journals": films}}
    return Sweep(speeds, ("x5", "y5"), q, N, R, 200, np.zeros(len(speeds), dtype=int), {}, np.ones(len(speeds)),
                 inputs, (float("nan"), float("nan")))


def _tilting_disc_modes(speeds_rpm, f0=20.0, jp_over_jd=0.3, f_translation=45.0):
    """Closed-form modes of a rigid disc tilting on a stiffness (at rest ``f0``) plus a translational mode.

    The gyroscopic moment splits the tilting mode: ``w^2 - (Jp/Jd) Omega w - w0^2 = 0`` gives the forward
    frequency ``((Jp/Jd) Omega + sqrt(((Jp/Jd) Omega)^2 + 4 w0^2)) / 2`` (rising with speed) and the backward one
    with the sign of the first term changed; the translational mode keeps ``f_translation`` both ways.
    """
    speeds = np.asarray(speeds_rpm, dtype=float)
    w0 = 2 * np.pi * f0
    g = jp_over_jd * speeds * np.pi / 30
    root = np.sqrt(g**2 + 4 * w0**2)
    fw, bw = (g + root) / 2 / (2 * np.pi), (-g + root) / 2 / (2 * np.pi)
    ft = np.full_like(speeds, f_translation)
    freqs = np.stack([bw, fw, ft, ft], axis=1)  # ascending at these speeds (bw < f0 < fw < f_translation)
    lam = -1.0 + 2j * np.pi * freqs
    whirl = np.array([["BW", "FW", "BW", "FW"]] * len(speeds), dtype=object)
    return ModeReferences(speeds, lam, whirl)


# ------------------------------------------------------------------------------------------------------------------
# naming by the modes at speed
# ------------------------------------------------------------------------------------------------------------------


def test_a_gyroscopically_stiffened_whirl_is_named_by_its_forward_mode_at_speed():
    speeds = [4000.0, 6000.0]
    refs = _tilting_disc_modes(speeds)
    fw = refs.frequencies_hz[:, 1]
    # closed form at 6,000 rev/min: 40.0 Hz forward (twice the 20 Hz at rest), 10.0 Hz backward
    assert fw[1] == pytest.approx(40.0, rel=1e-3) and refs.frequencies_hz[1, 0] == pytest.approx(10.0, rel=1e-3)
    # a whirl at the forward mode, 2 % above it (the film shifts it), 30 um, steady
    sw = dataclasses.replace(_record(speeds, [[(30e-6, 1.02 * f, 0.0)] for f in fw]), fn_ref_hz=(20.0, 45.0))
    regs = sw.regimes(references=refs, cache=False)
    assert [r.category for r in regs] == ["mode 1 FW", "mode 1 FW"]
    assert [r.mode_labels for r in regs] == [("mode 1 FW", None)] * 2
    # its line is the fn1 base of the names; bin 0.5 Hz (100 revolutions at 6,000 rev/min): within a tenth of it
    assert regs[1].fn1_hz == pytest.approx(1.02 * fw[1], abs=0.05)
    # the landmarks read by that mode: an instability from the first speed to the last, at the mode's line
    lm = landmarks(sw.speeds_rpm, regs, modes=("mode 1 FW", "mode 2 FW"))
    assert lm.whirl_range == (4000.0, 6000.0) and lm.fn2_ranges == []
    assert lm.whip_hz == pytest.approx(np.median(1.02 * fw), abs=0.05)
    # the paper's at-rest references (20 Hz, 45 Hz) leave the 33.0 Hz line of 4,000 rev/min between the fn1 band
    # (up to 1.5 x 20 Hz) and the fn2 band (from 0.75 x 45 Hz) and put the 40.8 Hz line of 6,000 rev/min in the fn2
    # band: "other" and "fn2", the complaint
    assert fw[0] * 1.02 == pytest.approx(33.0, abs=0.1)
    assert [r.category for r in sw.regimes(references="at-rest", cache=False)] == ["other", "fn2"]


def test_two_modes_are_named_each_by_its_own_and_a_backward_line_by_a_backward_mode():
    speeds = [6000.0]
    refs = _tilting_disc_modes(speeds)
    f_bw, f_fw = refs.frequencies_hz[0, :2]
    both = _record(speeds, [[(30e-6, f_fw, 0.0), (10e-6, 45.3, 0.0)]])
    r = both.regimes(references=refs, cache=False)[0]
    assert r.category == "mode 1 FW+mode 2 FW" and involving(r, "mode 2 FW") and not involving(r, "fn1")
    # a backward whirl (x + iy turning as exp(-i w t)) at 10.5 Hz: the backward tilting mode, not the 1.6x farther FW
    sw = _record(speeds, [[]])
    t = np.arange(N * R) / (N * 100.0)
    sw.q[0, :, 0] += 30e-6 * np.cos(2 * np.pi * 1.05 * f_bw * t)
    sw.q[0, :, 1] -= 30e-6 * np.sin(2 * np.pi * 1.05 * f_bw * t)
    assert sw.regimes(references=refs, cache=False)[0].category == "mode 1 BW"


def test_mode_references_are_the_linearised_modes_at_each_speed(rig):
    speeds = [3000.0, 12000.0]
    refs = mode_references(rig, speeds, n_modes=6)
    for i, s in enumerate(speeds):
        ls = linear_stability(rig, s)  # second path: the film linearised at this speed's equilibrium
        for m in refs.at(i):
            k = int(m.label.split()[1])
            j = ls.branch(m.whirl, k)
            # the same eigenproblem: equal to round-off (1e-9 relative)
            assert m.freq_hz == pytest.approx(ls.modes.frequencies_hz[j], rel=1e-9)
    # the first forward mode at 12,000 rev/min is the one that grows (the rig's threshold lies below it)
    assert next(m for m in refs.at(1) if m.label == "mode 1 FW").real > 0


def test_a_sweep_of_the_rig_gives_its_modes_and_the_rule():
    sw = sweep(load_rotor("data/rig.toml"), [3000.0], revolutions=16, discard=2, steps_per_rev=64, cache=False)
    assert sw.reference_rule() == "at-rest" and sw.journal_nodes == (5,) and sw.journal_node == 5
    assert sw.clearance == sw.clearance_at(5) == 3e-4
    assert [m.label for m in sw.mode_references(n_modes=4).at(0)][:2] == ["mode 1 FW", "mode 1 BW"]
    # the rig records its film and both disc nodes by default
    assert sw.dofs == ("x5", "y5", "x3", "y3", "x4", "y4")


# ------------------------------------------------------------------------------------------------------------------
# decaying transients
# ------------------------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("rate, category", [(-1.0, "decaying"), (0.5, "mode 1 FW")])
def test_a_decaying_25_hz_line_is_not_whirl_a_growing_one_is(rate, category):
    refs = ModeReferences(np.array([3000.0]), np.array([[-2 + 2j * np.pi * 23.0, -1 + 2j * np.pi * 24.0]]),
                          np.array([["BW", "FW"]], dtype=object))
    sw = _record([3000.0], [[(10e-6, 25.0, rate)]])
    r = sw.regimes(references=refs, cache=False)[0]
    assert r.category == category
    # the rate of an exact exponential line, from the Hann spectra of the record's two halves: exact up to the
    # leakage of the 1x line (0.5 % here, measured -1.0000 and 0.5000 to 1e-4)
    assert r.growth_rate == pytest.approx(rate, abs=5e-3)
    span = (R - 1) // 2 / 50.0  # s between the halves
    assert r.line_ratio == pytest.approx(math.exp(rate * span), rel=1e-2)
    assert r.decaying == (r.line_ratio < DECAY_FRACTION) == (rate < 0)
    assert not involving(r, "mode 1 FW") if rate < 0 else involving(r, "mode 1 FW")


def test_a_decaying_row_of_the_regime_table_shows_its_rate():
    speeds = [3000.0, 3100.0]
    lam = np.array([[-2 + 2j * np.pi * 23.0, -1 + 2j * np.pi * 24.0]] * 2)
    refs = ModeReferences(np.array(speeds), lam, np.array([["BW", "FW"]] * 2, dtype=object))
    sw = _record(speeds, [[(10e-6, 25.0, -1.0)], [(10e-6, 25.5, -2.0)]])
    (row,) = sw.regime_table(references=refs, cache=False)
    assert row.category == "decaying" and row.n_speeds == 2
    # the same exact-exponential estimate as above (5e-3 1/s)
    assert row.growth_range == pytest.approx((-2.0, -1.0), abs=5e-3)
    assert "decaying at -2 to -1 1/s" in format_regime_table([row])


def test_the_paper_naming_keeps_its_name_and_shows_the_rate():
    """With the paper's references a decaying line keeps its Table 5 name; its rate is measured all the same."""
    s = example_sweep((3000.0,), revolutions=R, steps_per_rev=N, whip_from_rpm=1e9)
    t = s.time(0) - s.time(0)[0]
    s.q[0, :, 0] += 10e-6 * np.exp(-t) * np.cos(2 * np.pi * 25 * t)
    s.q[0, :, 1] += 10e-6 * np.exp(-t) * np.sin(2 * np.pi * 25 * t)
    r = s.regimes(cache=False)[0]
    assert s.reference_rule() == "at-rest" and r.category == "fn1" and r.decaying
    assert r.growth_rate == pytest.approx(-1.0, abs=5e-3)


# ------------------------------------------------------------------------------------------------------------------
# the rig unchanged
# ------------------------------------------------------------------------------------------------------------------

# Provenance: categories of `Sweep.regimes(5)` at the base commit 5d3f1a8 (its `Sweep.regimes()` raised KeyError
# 'journal' on a fresh sweep: Rotor.to_dict holds "journals"; node 5 given explicitly classifies the same orbit),
# on `sweep(loading_condition(rig, lc), np.arange(600, 16001, 200), revolutions=100, discard=200)`, notebooks 05/06 at
# QUICK resolution, run on 2026-12-19. Each speed starts from its own equilibrium, so these speeds alone give the
# same records. At this commit the whole 78-speed sweeps of both conditions give the base's categories and
# features at every speed.
BASE = {
    1: {2800.0: "fn1", 3600.0: "synchronous", 4600.0: "other", 6000.0: "fn1"},
    2: {3200.0: "fn1+fn2", 12000.0: "fn1+fn2", 12600.0: "fn2", 13000.0: "fn2"},
}


@pytest.fixture(scope="module")
def rig_sweeps():
    rig = load_rotor("data/rig.toml")
    return {lc: sweep(loading_condition(rig, lc), sorted(BASE[lc]), revolutions=100, discard=200, cache=False)
            for lc in BASE}


@pytest.mark.parametrize("lc", sorted(BASE))
def test_the_rig_keeps_its_categories(rig_sweeps, lc):
    sw = rig_sweeps[lc]
    assert sw.reference_rule() == "at-rest"
    assert dict(zip(sw.speeds_rpm.tolist(), (r.category for r in sw.regimes(cache=False)), strict=True)) == BASE[lc]


def test_the_rule_is_needed_the_rigs_modes_at_speed_would_rename_it(rig_sweeps):
    """Named by its linearised modes the rig would change: the reason for the at-rest rule (sweeps module)."""
    lc1 = dict(zip(rig_sweeps[1].speeds_rpm.tolist(), rig_sweeps[1].regimes(references="modes", cache=False),
                   strict=True))
    lc2 = dict(zip(rig_sweeps[2].speeds_rpm.tolist(), rig_sweeps[2].regimes(references="modes", cache=False),
                   strict=True))
    # 6,000 rev/min (whip at 27.7 Hz): the film splits the first mode into two forward modes 25.5 and 27.5 Hz at
    # this speed, and the whip is nearest the second of them
    assert lc1[6000.0].category == "mode 2 FW"
    # the second-mode lines of the second condition die away over the record (keep 0.61-0.70 of their amplitude
    # from one half to the other, measured): a transient, where Table 5 names fn2
    for s in (12600.0, 13000.0):
        assert lc2[s].category == "decaying" and lc2[s].line_ratio < DECAY_FRACTION and lc2[s].growth_rate < -1


# ------------------------------------------------------------------------------------------------------------------
# several films, the rig's loading conditions
# ------------------------------------------------------------------------------------------------------------------


def test_several_films_have_journal_nodes_and_refuse_a_single_journal_node():
    films = [{"node": 1, "clearance": 5e-5, "spring": None}, {"node": 3, "clearance": 4e-5, "spring": None}]
    sw = _record([3000.0], [[]], films)
    assert sw.journal_nodes == (1, 3) and sw.reference_rule() == "modes"
    with pytest.raises(InputError, match=r"2 oil films \(nodes \[1, 3\]\).*Sweep.journal_nodes"):
        _ = sw.journal_node
    assert sw.clearance_at(3) == 4e-5 and sw.clearance_at(2) == 4e-5  # no film at 2: the tightest film's
    with pytest.raises(InputError, match="references = 'at-rest' needs a spring stand-in"):
        sw.regimes(5, references="at-rest")


def test_loading_conditions_are_the_rigs_only():
    jeffcott = load_rotor("data/jeffcott_two_journals.toml")
    with pytest.raises(InputError, match=r"1 unbalances and 2 oil films: allowed: the paper's rig .*with_unbalance"):
        loading_condition(jeffcott, 1)


def test_a_sweep_of_several_films_records_every_film_by_default(monkeypatch):
    """The DOFs a sweep records: every film's x and y, then the unbalanced nodes (the integration itself is the
    lead's compiled core for several films; here it is replaced by a stub that records what it was asked for)."""
    asked = {}

    def fake_batch(m, speeds, revolutions, steps_per_rev, discard, dofs, scheme, init, contact, velocities, out):
        asked["dofs"] = dofs
        out[:] = 0.0
        return types.SimpleNamespace(status=np.zeros(len(speeds), dtype=int), newton_mean=np.ones(len(speeds)),
                                     speeds_rpm=np.asarray(speeds), error=lambda i: None)

    monkeypatch.setattr(sweeps_module, "_initial_states", lambda m, speeds, how, offset: np.zeros((len(speeds), 2)))
    monkeypatch.setattr(sweeps_module, "integrate_batch", fake_batch)
    jeffcott = load_rotor("data/jeffcott_two_journals.toml")
    sw = sweep(jeffcott, [3000.0], revolutions=16, discard=2, steps_per_rev=64, cache=False)
    assert asked["dofs"] == sw.dofs == ("x1", "y1", "x3", "y3", "x2", "y2")
    assert sw.journal_nodes == (1, 3) and sw.reference_rule() == "modes"
    assert all(math.isnan(f) for f in sw.fn_ref_hz)  # no stand-in: no at-rest references


def test_bad_references_are_refused_in_one_line():
    sw = _record([3000.0], [[]])
    refs = _tilting_disc_modes([4000.0])
    cases = [
        (lambda: sw.regimes(references="mode"), "references = 'mode': allowed: one of auto, modes, at-rest or a "
                                                "ModeReferences"),
        (lambda: sw.regimes(references=refs), r"references for 1 speeds \(\[4000.0\]...\): allowed: ModeReferences "
                                              "of this sweep's speeds"),
        (lambda: sw.regimes(), "records no rotor model"),  # the synthetic record names no model to linearise
        (lambda: classify(sw.q[0, :, 0], sw.q[0, :, 1], N, 50.0, 28.6, modes=[ModeLine("mode 1 FW", 25.0, "FW")]),
         "both modes and fn1_hz/fn2_hz given"),
        (lambda: classify(sw.q[0, :, 0], None, N, 50.0, modes=[("mode 1 FW", 25.0)]), "allowed: ModeLine entries"),
    ]
    for call, text in cases:
        with pytest.raises(InputError, match=text) as e:
            call()
        assert "\n" not in str(e.value)


@pytest.fixture(scope="module")
def jeffcott_sweep():
    """The issue's Jeffcott rotor swept at 50 rev/min steps across its linear threshold (4,321 rev/min), from the
    static equilibrium, 200 discarded + 100 recorded revolutions, both films nonlinear (the default DOFs: every
    film's x and y, then the disc's)."""
    rotor = load_rotor("data/jeffcott_two_journals.toml")
    speeds = np.arange(4000.0, 4601.0, 50.0)
    return rotor, sweep(rotor, speeds, discard=200, revolutions=100, cache=False, progress=False)


def test_jeffcott_sweep_onset_agrees_with_its_linear_threshold(jeffcott_sweep):
    # The acceptance: the linear threshold (both films linearised at each speed's equilibrium) and the
    # transient onset of a sweep in 50 rev/min steps agree within 3 %. Measured: threshold 4,320.9 rev/min; the
    # first speed the sweep names whirl (a mode's line, not decaying) 4,350, +0.7 %; the measured growth rate of
    # the whirl line crosses zero between 4,300 (-0.15 1/s) and 4,350 (+0.24 1/s), at 4,319 by linear
    # interpolation: -0.05 %. Below it the line decays and is named so, its rate tending to zero at the threshold
    # as the linear growth rate does (-1.5, -1.1, -0.6, -0.15 1/s at 4,150-4,300).
    from rotorlib.growth import crossings
    from rotorlib.stability import threshold_speed

    rotor, sw = jeffcott_sweep
    th = threshold_speed(rotor, (1000.0, 10000.0))
    assert th.speed_rpm == pytest.approx(4320.9, abs=0.5)
    assert sw.ok.all(), sw.errors
    regimes = sw.regimes(node=1)
    whirl = [s for s, r in zip(sw.speeds_rpm, regimes, strict=True)
             if r is not None and r.category.startswith("mode") and not r.decaying]
    first = whirl[0]
    assert abs(first - th.speed_rpm) / th.speed_rpm < 0.03
    assert all(s in whirl for s in sw.speeds_rpm if s > first)  # it stays whirling above the onset
    # ... in the mode that turned unstable, though the limit cycle's frequency drifts towards the (heavily damped)
    # second forward mode's: 38.3 Hz at 4,600 rev/min, mode 1 FW 37.0 Hz, mode 2 FW 39.4 Hz (regimes.UNSTABLE_BAND)
    assert {r.category for s, r in zip(sw.speeds_rpm, regimes, strict=True) if s in whirl} == {"mode 1 FW"}
    below = [r for s, r in zip(sw.speeds_rpm, regimes, strict=True) if 4100 < s < th.speed_rpm]
    assert below and all(r.category == "decaying" and r.growth_rate < 0 for r in below)
    rates = [r.growth_rate for s, r in zip(sw.speeds_rpm, regimes, strict=True) if 4100 < s < 4450]
    cross = crossings([s for s in sw.speeds_rpm if 4100 < s < 4450], rates, "up")
    assert len(cross) == 1 and abs(cross[0] - th.speed_rpm) / th.speed_rpm < 0.005  # measured 0.05 %
    # and below the threshold the measured decay is the linear mode's: at 4,300 rev/min -0.15 1/s against its real
    # part -0.18 1/s (the whole record's rate: the transient still holds other components early on)

    i = sw.index(4300.0)
    (m1,) = [m for m in mode_references(rotor, [4300.0]).at(0) if m.label == "mode 1 FW"]
    assert regimes[i].growth_rate == pytest.approx(m1.real, abs=0.1)


def test_jeffcott_whirl_is_the_threshold_mode_and_both_journals_move_alike(jeffcott_sweep):
    # Above the threshold the whirl line sits at the frequency of the mode that crossed zero (36.9 Hz at the
    # threshold, forward; within 5 %: the limit cycle's frequency moves with its amplitude), and the symmetric
    # rotor's two journals have the same regime.
    from rotorlib.stability import threshold_speed

    rotor, sw = jeffcott_sweep
    th = threshold_speed(rotor, (1000.0, 10000.0))
    i = sw.index(4350.0)
    a, b = sw.regimes(node=1)[i], sw.regimes(node=3)[i]
    assert a.category == b.category and a.category.endswith("FW")
    assert a.sub_hz == pytest.approx(th.whirl_hz, rel=0.05)
    assert a.sub_hz == pytest.approx(b.sub_hz, rel=1e-6)


def test_three_discs_on_two_films_through_the_whole_chain():
    # Neither the rig nor the Jeffcott: a stepped shaft with its own mass, three discs placed by z (their
    # unbalances at 0, 120 and 240 degrees), two short films L and R. The films carry the weight between them (the
    # static solve of both at once, to round-off); the linear threshold (6,492 rev/min here, whirl ratio 0.51)
    # and the sweep agree: 125 rev/min below it the motion is not named whirl (measured: "other", a transient too
    # weak to name), 125 rev/min above it and on it is named by the mode that crossed (measured: mode 1 FW at every
    # speed up to +1,375). The 125 rev/min offset keeps the grid off the threshold itself, where the growth rate
    # is zero and round-off could decide.
    from rotorlib import rotor_from_dict, static_equilibrium, threshold_speed
    from rotorlib.model import build_model

    sec = {"outer_diameter": 0.06, "E": 2.1e11, "G": 8.08e10, "density": 7850.0, "elements": 4}
    disc = {"outer_diameter": 0.30, "width": 0.04, "density": 7850.0}
    film = {"model": "short", "diameter": 0.05, "length": 0.02, "clearance": 60e-6, "viscosity": 0.02}
    rotor = rotor_from_dict({
        "rotor": {"name": "three discs, two films"}, "lmm": {"shaft_mass": "lumped"},
        "sections": [sec | {"length": 0.15, "outer_diameter": 0.05}, sec | {"length": 0.6},
                     sec | {"length": 0.15, "outer_diameter": 0.05}],
        "points": [disc | {"z": z, "label": f"disc {i}"} for i, z in enumerate((0.30, 0.45, 0.60), 1)],
        "bearings": [film | {"z": 0.05, "label": "L"}, film | {"z": 0.85, "label": "R"}],
        "unbalance": [{"z": z, "me": 1e-4, "phase_deg": p} for z, p in ((0.30, 0.0), (0.45, 120.0), (0.60, 240.0))],
    })
    eq = static_equilibrium(rotor, 3000.0)
    weight = build_model(rotor).static_force().sum()  # along -y: the rotor's weight
    assert eq.loads_n.sum(axis=0)[1] == pytest.approx(weight, rel=1e-9)
    th = threshold_speed(rotor, (500.0, 30000.0))
    assert th.whirl == "FW" and 0.45 < th.whirl_ratio < 0.55
    speeds = th.speed_rpm + np.arange(-625.0, 1376.0, 250.0)
    sw = sweep(rotor, speeds, cache=False, progress=False)
    assert sw.ok.all(), sw.errors
    cats = [r.category for r in sw.regimes(node=rotor.journals[0].node)]
    below = [c for s, c in zip(speeds, cats, strict=True) if s < th.speed_rpm]
    above = [c for s, c in zip(speeds, cats, strict=True) if s > th.speed_rpm]
    assert not any(c.startswith("mode") for c in below), below
    assert set(above) == {"mode 1 FW"}, above
