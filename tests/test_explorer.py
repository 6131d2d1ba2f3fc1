"""Tests of the explorer of notebook 08 (rotorlib.explorer, issue #7).

The numerics are checked against the library calls they stand for: one explorer state must be exactly what
``integrate`` + ``classify`` + ``named_components`` give for the same rotor variant (same code path, so equal to
the last bit), and the same numbers as the sweep row of that speed (the sweep integrates several speeds in one
batched call; the per-speed arithmetic is the same, so the records agree to round-off, 1e-9 of the clearance).
Refused slider values and failed integrations must come back as the library's one-line message, never raise. The
figure and the widgets are checked for what a user sees: five panels, the speed marked on the cascade, the cascade
redrawn only when the configuration changes, messages instead of plots after a failure. Runs are short (30
recorded revolutions after 20, 64 steps per revolution, a few cascade speeds, ``cache=False``): the regime at these
settings is not the settled one of the notebook, which is not what is tested here. No wall-clock assertions.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

from dataclasses import replace

import numpy as np
import pytest

from rotorlib import integrate
from rotorlib.errors import InputError
from rotorlib.explorer import CASCADE_SPEEDS, ExplorerSettings, compute_cascade, compute_state
from rotorlib.explorer_view import ExplorerFigure, explorer_figure
from rotorlib.modal import mode_references, reference_frequencies
from rotorlib.paper.rig import loading_condition
from rotorlib.peaks import named_components
from rotorlib.regimes import classify
from rotorlib.signal import amplitude_spectrum
from rotorlib.sweeps import sweep

RUN = {"revolutions": 30, "discard": 20, "steps_per_rev": 64}
DOFS = ("x5", "y5", "x3", "y3", "x4", "y4")
GRID = [2000.0, 3000.0, 6000.0]



@pytest.fixture(scope="module")
def lc2_state(rig):
    return compute_state(rig, replace(ExplorerSettings.default(rig, 3000.0), phase_deg=180.0), **RUN)


@pytest.fixture(scope="module")
def lc2_cascade(rig):
    return compute_cascade(rig, replace(ExplorerSettings.default(rig), phase_deg=180.0), GRID, cache=False, **RUN)


def one_line(msg: str) -> None:
    assert msg and "\n" not in msg and "Traceback" not in msg


# ------------------------------------------------------------------------------------------------ numerics
def test_default_settings_are_the_description(rig):
    s = ExplorerSettings.default(rig)
    assert s.speed_rpm == 5000.0
    assert s.me == (rig.unbalances[0].me, rig.unbalances[1].me) == (1.1838e-4, 1.1838e-4)
    assert (s.phase_deg, s.clearance, s.viscosity) == (0.0, 0.3e-3, 0.04)
    assert s.rotor(rig) == rig  # nothing changed: the variant is the description itself


def test_variant_is_the_loading_condition(rig):
    s = replace(ExplorerSettings.default(rig), phase_deg=180.0)
    assert s.rotor(rig) == loading_condition(rig, 2)
    v = replace(s, me=(2e-4, 3e-4), clearance=0.33e-3, viscosity=0.048).rotor(rig)
    assert [(u.node, u.me, u.phase_deg) for u in v.unbalances] == [(3, 2e-4, 0.0), (4, 3e-4, 180.0)]
    assert (v.journal.clearance, v.journal.viscosity) == (0.33e-3, 0.048)
    assert v.journal.diameter == rig.journal.diameter and v.journal.node == rig.journal.node


def test_explorer_needs_an_oil_film(rig):
    with pytest.raises(InputError, match=r"^explorer: Paper rig \(Table 1\) has no oil-film bearing: allowed: a rotor "
                                         r"with at least one \(the explorer shows a journal's orbit\)$"):
        ExplorerSettings.default(rig.replace(journals=()))
    # no unbalance is a configuration like any other: speed and film sliders only
    bare = ExplorerSettings.default(rig.replace(unbalances=()))
    assert (bare.me, bare.phase_deg, bare.clearance) == ((), (), 0.3e-3)
    with pytest.raises(InputError, match="explorer: got str: allowed: a Rotor"):
        ExplorerSettings.default(rig).rotor("data/rig.toml")


def test_state_is_what_the_library_calls_give(rig, lc2_state):
    st = lc2_state
    v = loading_condition(rig, 2)
    run = integrate(v, 3000.0, RUN["revolutions"], RUN["steps_per_rev"], RUN["discard"], dofs=DOFS)
    fn = reference_frequencies(v)
    reg = classify(run["x5"], run["y5"], RUN["steps_per_rev"], 50.0, *fn)
    spec = amplitude_spectrum(run["y5"], RUN["steps_per_rev"] * 50.0)
    comps = named_components(spec, 50.0, *fn)
    assert st.ok and st.error is None
    assert st.run.dofs == DOFS
    np.testing.assert_array_equal(st.run.q, run.q)  # the same calls: equal to the last bit
    np.testing.assert_array_equal(st.run.t, run.t)
    assert st.fn_ref_hz == fn
    assert st.regime == reg
    assert st.components == comps
    np.testing.assert_array_equal(st.spectrum.amplitude, spec.amplitude)
    e = np.max(np.hypot(run["x5"], run["y5"])) / v.journal.clearance
    assert st.max_eccentricity == pytest.approx(e, rel=1e-15)
    assert 0 < st.max_eccentricity < 1
    assert set(st.seconds) == {"integrate", "classify"}


def test_state_agrees_with_the_cascade_row_of_its_speed(rig, lc2_state, lc2_cascade):
    c = lc2_cascade
    assert c.error is None and c.sweep.dofs == ("y5",) and c.sweep.ok.all()
    assert c.configuration == lc2_state.settings.configuration
    row = c.sweep.signal("y5")[c.sweep.index(3000.0)]
    # same equations and start; the sweep solves the linear parts of its speeds in one batched call
    np.testing.assert_allclose(row, lc2_state.run["y5"], rtol=0, atol=1e-9 * 0.3e-3)


def test_summary_names_regime_components_and_configuration(lc2_state):
    text = lc2_state.summary()
    assert text.startswith("Speed 3,000 rev/min (fr = 50 Hz)")
    r = lc2_state.regime
    assert f"category {r.category}" in text
    for p in [p for p in lc2_state.components.peaks if p.name is not None][:6]:
        assert f"  {p.name:<10s}" in text
    assert "phase of disc 2: 180 deg" in text and "c = 300 µm" in text and "fn1 = 28.6 Hz" in text
    assert max(len(line) for line in text.splitlines()) <= 46  # the width of the text panel


@pytest.mark.parametrize("change, match", [
    ({"viscosity": -0.04}, "journal.viscosity = -0.04: allowed: a number > 0"),
    ({"viscosity": 0.0}, "journal.viscosity = 0.0: allowed: a number > 0"),
    ({"clearance": 0.0}, "journal.clearance = 0.0: allowed: a number > 0"),
    ({"me": (-1e-4, 1e-4)}, "unbalance[1].me = -0.0001: allowed: a number >= 0"),
    ({"speed_rpm": 0.0}, "allowed: speeds > 0"),
])
def test_refused_values_come_back_as_the_library_message(rig, change, match):
    s = replace(ExplorerSettings.default(rig), **change)
    st = compute_state(rig, s, **RUN)  # must not raise
    assert not st.ok and st.run is None and st.regime is None and st.components is None
    assert match in st.error
    one_line(st.error)
    assert st.regime_line() == f"not computed: {st.error}"
    assert st.error in st.summary()
    if "speed_rpm" not in change:  # the cascade ignores the speed
        c = compute_cascade(rig, s, GRID, cache=False, **RUN)
        assert c.sweep is None and match in c.error


def test_contact_comes_back_as_the_library_message(rig):
    # 42 times the paper's unbalance on both discs: at the first critical speed the journal reaches the default
    # contact limit (a 3 um film) in the transient, at 1,000 and 6,000 rev/min it does not (as in test_sweeps).
    # The state carries the library's one-line message (issue #13: speed, time, film, e/c, bearing), no exception
    s = replace(ExplorerSettings.default(rig, 1750.0), me=(5e-3, 5e-3))
    kw = {"revolutions": 24, "discard": 50, "steps_per_rev": 64}
    st = compute_state(rig, s, **kw)
    assert not st.ok and st.run is None
    assert st.error.startswith("journal touches the bearing wall at 1750 rev/min, t = ")
    assert "um (e/c = " in st.error and "bearing at node 5" in st.error
    one_line(st.error)
    assert st.regime_line() == f"not computed: {st.error}"
    f = ExplorerFigure()
    f.show_state(st)  # drawn as the message in the figure, not raised
    assert any("journal touches the bearing wall" in t.get_text().replace("\n", " ")
               for ax in f.axes.values() for t in ax.texts)
    c = compute_cascade(rig, s, [1000, 1750, 6000], cache=False, **kw)
    assert c.error is None and c.sweep.ok.tolist() == [True, False, True]
    assert c.sweep.errors[1750.0] == st.error  # the same message the sweep keeps for that speed
    everywhere = compute_cascade(rig, s, [1750], cache=False, **kw)
    assert everywhere.sweep is not None and everywhere.error.startswith("every speed of the cascade failed")


def test_cascade_grid_is_the_coarse_paper_range():
    assert CASCADE_SPEEDS[0] == 600.0 and CASCADE_SPEEDS[-1] == 16000.0
    assert np.all(np.diff(CASCADE_SPEEDS) == 100.0)


# ------------------------------------------------------------------------------------------------ figure
def _titles(f: ExplorerFigure) -> dict[str, str]:
    return {k: ax.get_title() for k, ax in f.axes.items()}


def test_figure_has_five_panels_and_marks_the_speed(lc2_state, lc2_cascade):
    f = explorer_figure(lc2_state, lc2_cascade)
    assert isinstance(f, ExplorerFigure)
    assert set(f.axes) == {"wave", "orbit", "poincare", "spectrum", "cascade"}
    assert len(f.fig.axes) == 6  # and the cascade's colour bar
    t = _titles(f)
    assert t["wave"].startswith("Waveform of y5") and t["orbit"].startswith("Journal orbit (node 5)")
    assert t["poincare"] == "Poincaré map, 30 revolutions" and t["spectrum"].startswith("Spectrum of y5")
    assert t["cascade"].startswith("Cascade of y5, this configuration (3 speeds)")
    # the spectrum panel names the library's components
    names = [p.name for p in lc2_state.components.peaks if p.name is not None][:8]
    assert sorted(x.get_text() for x in f.axes["spectrum"].texts) == sorted(names)
    # the orbit is the journal's, in µm, with the clearance circle
    xo, yo = f.axes["orbit"].lines[0].get_data()
    np.testing.assert_allclose(xo, lc2_state.run["x5"] * 1e6, rtol=1e-12)
    np.testing.assert_allclose(yo, lc2_state.run["y5"] * 1e6, rtol=1e-12)
    assert f.axes["orbit"].patches[0].get_radius() == pytest.approx(300.0)
    marker = f._marker
    assert list(marker.get_xdata()) == [3000.0, 3000.0]
    assert lc2_state.regime_line() in f.fig.get_suptitle().replace("\n", " ")
    png = f.png()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    assert f.png()[:8] == png[:8] and f.fig.get_layout_engine() is None  # rendering twice keeps the fixed layout


def test_speed_change_moves_the_marker_without_redrawing_the_cascade(rig, lc2_state, lc2_cascade):
    f = explorer_figure(lc2_state, lc2_cascade)
    cascade_artists = list(f.axes["cascade"].get_children())
    colorbar = f._colorbar
    other = compute_state(rig, replace(lc2_state.settings, speed_rpm=6000.0), **RUN)
    f.show_state(other)
    assert list(f._marker.get_xdata()) == [6000.0, 6000.0]
    assert f._colorbar is colorbar and list(f.axes["cascade"].get_children()) == cascade_artists
    assert f.fig.get_suptitle().startswith("6,000 rev/min")
    # a new configuration: the cascade is redrawn, one colour bar still
    f.show_cascade(lc2_cascade.sweep)
    f.show_state(other)
    assert len(f.fig.axes) == 6 and f._colorbar is not colorbar


def test_failed_state_shows_the_message_not_a_blank_plot(rig, lc2_cascade):
    bad = compute_state(rig, replace(ExplorerSettings.default(rig), viscosity=-0.04), **RUN)
    f = explorer_figure(bad, lc2_cascade)
    texts = [t.get_text().replace("\n", " ") for t in f.axes["orbit"].texts]
    assert texts and texts[0].startswith("Not computed: Paper rig (Table 1): with_journal: journal.viscosity")
    assert all(not ax.lines for k, ax in f.axes.items() if k != "cascade")
    f.show_cascade(None, "no sweep")
    assert f.axes["cascade"].texts[0].get_text() == "Cascade not available: no sweep"
    assert len(f.fig.axes) == 5  # the colour bar went with the map
    assert f.png()[:4] == b"\x89PNG"


# ------------------------------------------------------------------------------------------------ widgets
@pytest.fixture
def explorer(rig):
    pytest.importorskip("ipywidgets")
    from rotorlib.explorer_view import Explorer

    return Explorer(rig, 3000.0, cascade_speeds=GRID, cache=False, **RUN)


def test_explorer_builds_its_widgets_and_renders_once(explorer):
    e = explorer
    s = e.sliders
    # keyed by parameter name (rotorlib.parameters); the labels are the rig's as before (the browser test finds
    # the sliders by them)
    assert list(s) == ["speed", "unbalance[1].me", "unbalance[2].me", "phase_deg", "clearance", "viscosity"]
    assert [w.description for w in s.values()] == ["Speed (rev/min)", "Disc 1 unbalance (×)", "Disc 2 unbalance (×)",
                                                   "Phase disc 2 (deg)", "Clearance c (µm)", "Viscosity (mPa s)"]
    assert all(w.continuous_update is False for w in s.values())
    assert (s["speed"].min, s["speed"].max, s["speed"].value) == (600, 16000, 3000)
    assert (s["phase_deg"].min, s["phase_deg"].max, s["phase_deg"].step) == (0, 360, 5)
    assert (s["unbalance[1].me"].min, s["unbalance[1].me"].max, s["unbalance[1].me"].value) == (0.0, 5.0, 1.0)
    assert s["clearance"].min <= 240 and s["clearance"].max >= 360 and s["clearance"].value == 300
    assert s["viscosity"].min <= 32 and s["viscosity"].max >= 48 and s["viscosity"].value == 40
    assert e.settings == ExplorerSettings.default(e.base, 3000.0)
    assert e.state.ok and e.cascade.error is None and e.cascade_computations == 1
    assert "Speed 3,000 rev/min" in e.text.value and "Updated in" in e.status.value
    notes = [c.value for c in e.widget.children[0].children[1].children if isinstance(getattr(c, "value", 0), str)]
    assert any("a few seconds" in n for n in notes)  # the note on configuration changes


def test_explorer_recomputes_the_cascade_on_configuration_changes_only(explorer):
    e = explorer
    first = e.cascade
    e.sliders["speed"].value = 6000
    assert e.state.settings.speed_rpm == 6000.0 and e.cascade is first and e.cascade_computations == 1
    e.sliders["viscosity"].value = 48
    assert e.cascade_computations == 2 and e.cascade.configuration == e.settings.configuration
    assert e.state.settings.viscosity == pytest.approx(0.048)
    e.sliders["viscosity"].value = 40  # back to a configuration seen before: from memory
    assert e.cascade_computations == 2 and e.cascade.sweep is first.sweep
    e._lc_buttons[1].click()  # loading condition 2
    assert e.settings.phase_deg == 180.0 and e.cascade_computations == 3
    e.reset()
    assert e.settings == e.defaults and e.cascade.sweep is first.sweep


def test_explorer_shows_a_failed_speed_as_its_message(rig):
    pytest.importorskip("ipywidgets")
    from rotorlib.explorer_view import Explorer

    # 42 times the paper's unbalance: contact at the first critical speed only (test_contact_comes_back_as_...)
    heavy = rig.with_unbalance((5e-3, 5e-3), (0.0, 0.0))
    e = Explorer(heavy, 1750.0, cascade_speeds=[1000, 1750, 6000], cache=False, revolutions=24, discard=50,
                 steps_per_rev=64)
    assert not e.state.ok
    assert "color:#b30000" in e.text.value and "journal touches the bearing wall at 1750 rev/min" in e.text.value
    assert "Update failed" not in e.status.value and "1 of its speeds failed" in e.status.value
    e.sliders["speed"].value = 6000
    assert e.state.ok and "Update failed" not in e.status.value


# ------------------------------------------------------------------------------------------- any rotor
@pytest.fixture(scope="module")
def jeffcott():
    from rotorlib import load_rotor

    return load_rotor("data/jeffcott_two_journals.toml")


def test_jeffcott_settings_are_its_parameters(jeffcott):
    s = ExplorerSettings.default(jeffcott)
    assert s.speed_rpm == 2380.0  # its first critical speed on rigid supports (rotorlib.parameters.speed_range)
    assert s.values(jeffcott) == {"unbalance[1].me": 2e-4, "unbalance[1].phase_deg": 0.0,
                                  "journal[A].clearance": 50e-6, "journal[A].viscosity": 0.02,
                                  "journal[B].clearance": 50e-6, "journal[B].viscosity": 0.02}
    assert s.rotor(jeffcott) == jeffcott
    assert ExplorerSettings.from_values(jeffcott, s.speed_rpm, s.values(jeffcott)) == s
    v = replace(s, clearance=(50e-6, 60e-6), phase_deg=(90.0,)).rotor(jeffcott)
    assert [j.clearance for j in v.journals] == [50e-6, 60e-6] and v.unbalances[0].phase_deg == 90.0
    lines = compute_state(jeffcott, replace(s, viscosity=(0.02, -0.02)), **RUN)
    assert not lines.ok and "with_journal: journal['B'].viscosity = -0.02: allowed: a number > 0" in lines.error
    text = lines.summary()
    assert "  me1 = 2.000e-04 kg m at 0 deg" in text and "  journal[B]: c = 50 µm, η = -0.02 Pa s" in text
    assert max(len(line) for line in text.splitlines() if "not computed" not in line) <= 46
    with pytest.raises(InputError, match=r"^explorer: me = \(0\.0001, 0\.0002\): allowed: a tuple of 1 values "
                                         r"\(one per unbalance\)$"):
        replace(s, me=(1e-4, 2e-4)).rotor(jeffcott)


def test_jeffcott_explorer_has_sliders_from_its_description(jeffcott):
    pytest.importorskip("ipywidgets")
    from rotorlib.explorer_view import Explorer

    # built without integrating: until two films integrate the states carry the library's message
    e = Explorer(jeffcott, cascade_speeds=[2000.0, 3000.0], cache=False, **RUN)
    s = e.sliders
    assert list(s) == ["speed", "unbalance[1].me", "unbalance[1].phase_deg", "journal[A].clearance",
                       "journal[A].viscosity", "journal[B].clearance", "journal[B].viscosity"]
    assert [w.description for w in s.values()] == ["Speed (rev/min)", "Disc unbalance (×)", "Phase disc (deg)",
                                                   "Clearance A (µm)", "Viscosity A (mPa s)", "Clearance B (µm)",
                                                   "Viscosity B (mPa s)"]
    assert all(w.continuous_update is False for w in s.values())
    # the parameter ranges (rotorlib.parameters): speed 0.1-3 x the rigid-support critical, me 0-5 x,
    # clearance 0.7-1.3 x 50 µm, viscosity 0.5-1.5 x 20 mPa s
    assert (s["speed"].min, s["speed"].max, s["speed"].value) == (200, 7200, 2380)
    assert (s["unbalance[1].me"].min, s["unbalance[1].me"].max, s["unbalance[1].me"].value) == (0.0, 5.0, 1.0)
    assert (s["unbalance[1].phase_deg"].min, s["unbalance[1].phase_deg"].max) == (0, 360)
    assert (s["journal[B].clearance"].min, s["journal[B].clearance"].max, s["journal[B].clearance"].value) == \
        (35, 65, 50)
    assert (s["journal[A].viscosity"].min, s["journal[A].viscosity"].max, s["journal[A].viscosity"].value) == \
        (10, 30, 20)
    assert e.settings == e.defaults == ExplorerSettings.default(jeffcott)
    notes = [c.value for c in e.widget.children[0].children[1].children if isinstance(getattr(c, "value", 0), str)]
    assert any("Unbalance as a multiple of each one's described magnitude." in n for n in notes)
    # no loading-condition buttons: those are the paper's two discs
    assert all(getattr(c, "description", "") not in ("LC1: phase 0", "LC2: phase 180")
               for box in e.widget.children[0].children for c in box.children)
    # a film's slider changes that film only, and is a new configuration
    n = e.cascade_computations
    s["journal[B].clearance"].value = 60
    assert e.settings.clearance == (50e-6, 60e-6) and e.cascade_computations == n + 1
    assert [j.clearance for j in e.settings.rotor(jeffcott).journals] == [50e-6, 60e-6]
    s["unbalance[1].me"].value = 2.0
    assert e.settings.me == (4e-4,)
    e.reset()
    assert e.settings == e.defaults
    assert "Update failed" not in e.status.value  # a library message, if any, is shown, not an exception
    # the film shown: by label, or from the menu (another film: another cascade, its y)
    other = Explorer(jeffcott, film="B", cascade_speeds=[2000.0], cache=False, **RUN)
    assert other.film == 1 and other.film_choice.value == 1 and other.state.film == 1
    assert [label for label, _ in other.film_choice.options] == ["journal[A]", "journal[B]"]
    n = other.cascade_computations
    other.film_choice.value = 0
    assert other.film == 0 and other.state.film == 0 and other.cascade_computations == n + 1


def test_a_rotor_without_unbalance_has_speed_and_film_sliders(rig):
    pytest.importorskip("ipywidgets")
    from rotorlib.explorer_view import Explorer

    e = Explorer(rig.replace(unbalances=()), 3000.0, cascade_speeds=GRID[:1], cache=False, **RUN)
    assert list(e.sliders) == ["speed", "clearance", "viscosity"] and e.film_choice is None
    assert e.state.ok  # no unbalance: the journal sits at its static equilibrium


def test_jeffcott_state_shows_the_chosen_film(jeffcott):
    s = ExplorerSettings.default(jeffcott, 3000.0)
    st = compute_state(jeffcott, s, film="B", **RUN)
    assert st.ok, st.error
    assert st.journal_node == 3 and st.run.dofs[:2] == ("x3", "y3")
    run = integrate(jeffcott, 3000.0, RUN["revolutions"], RUN["steps_per_rev"], RUN["discard"], dofs=st.run.dofs)
    np.testing.assert_array_equal(st.run.q, run.q)
    # no spring stand-ins: named by its own modes at this speed, as a sweep's references="auto" names it (the same
    # calls, so equal to the last bit)
    modes = tuple(mode_references(jeffcott, [3000.0], cache=False).at(0))
    assert st.fn_ref_hz is None and st.modes == modes
    assert st.regime == classify(run["x3"], run["y3"], RUN["steps_per_rev"], 50.0, modes=modes)
    c = compute_cascade(jeffcott, s, [2000.0, 3000.0], film="B", cache=False, **RUN)
    assert c.sweep.dofs == ("y3",)


def test_jeffcott_above_its_threshold_whirls_in_a_forward_mode(jeffcott):
    # the linear threshold of the Jeffcott rotor is about 4,320 rev/min (both films linearised); at 5,000 its first
    # forward mode grows (real part > 0) and the journal whirls in it: the state names that mode, as a sweep of the
    # same speed named by its modes does (Sweep.regimes, references="auto"), and the text says which line it is
    st = compute_state(jeffcott, ExplorerSettings.default(jeffcott, 5000.0), **RUN)
    assert st.ok, st.error
    growing = [m for m in st.modes if m.real > 0]
    assert [m.label for m in growing] == ["mode 1 FW"]
    assert st.regime.category == "mode 1 FW" and st.regime.mode_labels[0] == "mode 1 FW"
    # the whirl line is at the growing mode's frequency (to the record's resolution, fr / 30 = 2.8 Hz)
    assert abs(st.regime.fn1_hz - growing[0].freq_hz) <= 5000 / 60 / RUN["revolutions"]
    assert st.components.fn1_hz == st.regime.fn1_hz and "fn1" in [p.name for p in st.components.peaks]
    sw = sweep(jeffcott, [5000.0], dofs=("x1", "y1"), cache=False, progress=False, **RUN)
    assert sw.reference_rule() == "modes" and sw.regimes(1)[0].category == st.regime.category
    text = st.summary()
    assert "category mode 1 FW" in text and "  fn1: line of mode 1 FW" in text and "fn2 =" not in text
    assert max(len(line) for line in text.splitlines()) <= 46
    f = explorer_figure(st, None)
    assert "mode 1 FW" in f.fig.get_suptitle()
