"""Figures of periodic orbits and branches (rotorlib.plots.bifurcation and .orbits, issue #16), as a reader reads them.

On two small real branches (coarse, 32 steps per revolution: the figures, not the numbers, are under test): the
rig's synchronous orbit under the first loading condition from 2,600 to 2,800 rev/min (it loses stability at a
period doubling near 2,660 rev/min at this resolution), and the balanced Jeffcott rotor's self-excited cycle from
its Hopf point, round its fold (unstable, then stable). What is checked: each stretch of a branch is drawn in the
line style of its stability and covers exactly the branch's points; each event is a marker of its kind at its
located speed and its orbit's amplitude; the legend names what is drawn and nothing else; units on the axes; the
multipliers drawn are the orbit's own, filled outside the unit circle; bad input is refused with one message.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from rotorlib import load_rotor
from rotorlib.continuation import continue_branch, self_excited_branch
from rotorlib.errors import InputError
from rotorlib.paper import loading_condition
from rotorlib.periodic import periodic_orbit
from rotorlib.plots import MODE_COLOURS, plot_branches, plot_deviation_growth, plot_multipliers, plot_periodic_orbits
from rotorlib.plots.bifurcation import EVENT_MARKERS, STABLE_STYLE, UNSTABLE_STYLE

STEPS = 32  # coarse: what is drawn is under test, not the orbits' accuracy


@pytest.fixture(scope="module")
def rig_branch():
    rig = loading_condition(load_rotor("data/rig.toml"), 1)
    return continue_branch(periodic_orbit(rig, 2600.0, steps_per_rev=STEPS), 2800.0, step=100.0)


@pytest.fixture(scope="module")
def jeff_branch():
    jeff = load_rotor("data/jeffcott_two_journals.toml").replace(unbalances=())
    return self_excited_branch(jeff, 5000.0, steps_per_rev=STEPS, max_points=12)


def _branch_lines(ax):
    return [ln for ln in ax.lines if ln.get_label().startswith("_branch")]


def _event_lines(ax):
    return [ln for ln in ax.lines if ln.get_label().startswith("_event")]


def test_the_small_branches_have_what_the_figures_must_show(rig_branch, jeff_branch):
    # the premise of the tests below: both stabilities on each branch, and events of two kinds
    assert set(rig_branch.stable) == {True, False} and set(jeff_branch.stable) == {True, False}
    assert [e.kind for e in rig_branch.events] == ["period-doubling"]
    assert [e.kind for e in jeff_branch.events] == ["fold"]


@pytest.mark.parametrize("name", ["rig", "jeff"])
def test_stretches_are_drawn_in_the_style_of_their_stability(name, rig_branch, jeff_branch):
    b = rig_branch if name == "rig" else jeff_branch
    ax = plot_branches({name: b}).axes[0]
    lines = _branch_lines(ax)
    assert len(lines) == len(b.segments())
    radius = b.radius()
    for ln, (first, stop, stable) in zip(lines, b.segments(), strict=True):
        assert ln.get_linestyle() == (STABLE_STYLE if stable else UNSTABLE_STYLE)
        # each stretch holds exactly its points (neighbours share the point where the stability changes)
        np.testing.assert_array_equal(ln.get_xdata(), b.values[first:stop])
        np.testing.assert_array_equal(ln.get_ydata(), radius[first:stop])
        assert np.all(b.stable[first:stop - 1] == stable) if stop - first > 1 else b.stable[first] == stable
    # together they cover every point once, in order
    xs = np.concatenate([ln.get_xdata()[(1 if k else 0):] for k, ln in enumerate(lines)])
    np.testing.assert_array_equal(xs, b.values)


def test_events_are_marked_by_kind_at_their_speed_and_amplitude(rig_branch, jeff_branch):
    ax = plot_branches({"rig": rig_branch, "Jeffcott": jeff_branch}).axes[0]
    marks = _event_lines(ax)
    events = list(rig_branch.events) + list(jeff_branch.events)
    assert len(marks) == len(events)
    for ln, e in zip(marks, events, strict=True):
        assert ln.get_marker() == EVENT_MARKERS[e.kind]
        assert ln.get_xdata()[0] == e.value and ln.get_ydata()[0] == pytest.approx(e.orbit.radius(), rel=1e-12)
    # each branch its own colour, its markers filled with it
    assert marks[0].get_markerfacecolor() != marks[-1].get_markerfacecolor()


def test_the_legend_names_what_is_drawn(rig_branch, jeff_branch):
    refs = {"paper, Table 5: 2,730 rev/min": 2730.0, "sweep onset": 2700.0}
    ax = plot_branches({"loading 1": rig_branch, "Jeffcott": jeff_branch}, references=refs).axes[0]
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    assert texts == ["loading 1", "Jeffcott", "stable", "unstable", "fold (multiplier +1)",
                     "period doubling (-1)", *refs]
    handles = ax.get_legend().legend_handles
    assert [h.get_linestyle() for h in handles[2:4]] == [STABLE_STYLE, UNSTABLE_STYLE]
    assert [h.get_marker() for h in handles[4:6]] == [EVENT_MARKERS["fold"], EVENT_MARKERS["period-doubling"]]
    # the reference lines are vertical at their values, in the style their legend entries show
    vlines = [ln for ln in ax.lines if ln.get_label().startswith("_reference")]
    assert [ln.get_xdata()[0] for ln in vlines] == list(refs.values())
    for ln, h in zip(vlines, handles[6:], strict=True):
        assert ln.get_linestyle() == h.get_linestyle() and ln.get_color() == h.get_color()
    # only the events given are marked, and only their kinds named
    ax3 = plot_branches({"loading 1": rig_branch, "Jeffcott": jeff_branch}, events=list(jeff_branch.events)).axes[0]
    assert [ln.get_marker() for ln in _event_lines(ax3)] == [EVENT_MARKERS["fold"]]
    assert "period doubling (-1)" not in [t.get_text() for t in ax3.get_legend().get_texts()]
    # without events no event markers and no kinds in the legend
    ax2 = plot_branches(rig_branch, events=False).axes[0]
    assert not _event_lines(ax2)
    assert [t.get_text() for t in ax2.get_legend().get_texts()] == ["branch 1", "stable", "unstable"]


def test_axes_state_their_units(rig_branch):
    ax = plot_branches(rig_branch, quantity="peak-to-peak", dof="y5").axes[0]
    assert ax.get_xlabel() == "speed (rev/min)" and ax.get_ylabel() == "P-P amplitude of y5 (µm)"
    # micrometres: one multiplication of the orbit's own peak-to-peak (m)
    ys = np.concatenate([ln.get_ydata()[(1 if k else 0):] for k, ln in enumerate(_branch_lines(ax))])
    np.testing.assert_allclose(ys, rig_branch.peak_to_peak("y5") * 1e6, rtol=1e-12)
    assert plot_branches(rig_branch, quantity="eccentricity").axes[0].get_ylabel() == \
        "largest eccentricity ratio e/c"


def test_frequency_ratio_separates_a_self_excited_branch_and_panels_can_share_a_legend(jeff_branch):
    _, (left, right) = plt.subplots(1, 2)
    plot_branches(jeff_branch, ax=left, legend=False)
    plot_branches(jeff_branch, quantity="frequency-ratio", ax=right)
    assert left.get_legend() is None and right.get_legend() is not None
    ys = np.concatenate([ln.get_ydata()[(1 if k else 0):] for k, ln in enumerate(_branch_lines(right))])
    np.testing.assert_allclose(ys, 1 / jeff_branch.periods_revs, rtol=1e-12)
    assert right.get_ylabel() == "orbit frequency / running frequency"
    # the Jeffcott rotor whirls at about half speed
    assert np.all(np.abs(ys - 0.5) < 0.05)


def test_multipliers_are_the_orbits_own_with_the_unit_circle(rig_branch, jeff_branch):
    speeds = [2600.0, 2800.0]
    fig = plot_multipliers(rig_branch, speeds)
    assert len(fig.axes) == 2
    for ax, s in zip(fig.axes, speeds, strict=True):
        o = rig_branch.orbits[int(np.argmin(np.abs(rig_branch.speeds_rpm - s)))]
        (circle,) = [ln for ln in ax.lines if ln.get_label() == "_unit circle"]
        np.testing.assert_allclose(np.hypot(circle.get_xdata(), circle.get_ydata()), 1.0, atol=1e-12)
        drawn = {ln.get_label(): np.asarray(ln.get_xdata()) + 1j * np.asarray(ln.get_ydata()) for ln in ax.lines
                 if ln.get_label().startswith("|mu|")}
        inside, outside = drawn["|mu| < 1"], drawn.get("|mu| > 1", np.array([]))
        assert np.all(np.abs(inside) < 1) and np.all(np.abs(outside) > 1)
        np.testing.assert_array_equal(np.sort_complex(np.concatenate([inside, outside])),
                                      np.sort_complex(o.multipliers))
        assert ("unstable" in ax.get_title()) == (not o.stable)
        assert f"{abs(o.largest_multiplier):.3f}" in ax.get_title()
    # the outside ones are filled, the inside ones open
    ax = fig.axes[1]
    by = {ln.get_label(): ln for ln in ax.lines}
    assert by["|mu| < 1"].get_markerfacecolor() == "none"
    assert matplotlib.colors.to_hex(by["|mu| > 1"].get_markerfacecolor()) == MODE_COLOURS[1]
    # a self-excited cycle: its shift multiplier is a cross and left out of the stability; it is 1 to O(dtau^2)
    # only (the Newmark map of a period is not exactly shift-invariant): 4e-6 at 32 steps per revolution
    o = jeff_branch.orbits[-1]
    ax = plot_multipliers({"Jeffcott": o}).axes[0]
    (cross,) = [ln for ln in ax.lines if ln.get_label() == "shift along the cycle"]
    assert cross.get_marker() == "x" and abs(cross.get_xdata()[0] + 1j * cross.get_ydata()[0] - 1) < 1e-4
    assert ax.get_title().startswith("Jeffcott, stable")


def test_orbits_are_drawn_over_the_clearance_in_their_stability(rig_branch):
    o_st, o_un = rig_branch.orbits[0], rig_branch.orbits[-1]
    assert o_st.stable and not o_un.stable
    ax = plot_periodic_orbits([o_st, o_un]).axes[0]
    curves = [ln for ln in ax.lines if not ln.get_label().startswith("_")]
    assert [ln.get_linestyle() for ln in curves] == [STABLE_STYLE, UNSTABLE_STYLE]
    ix, iy = o_st.film_dofs[0]
    np.testing.assert_allclose(curves[0].get_xdata(), o_st.q[:, ix] / o_st.clearance_m, rtol=1e-12)
    np.testing.assert_allclose(curves[0].get_ydata(), o_st.q[:, iy] / o_st.clearance_m, rtol=1e-12)
    assert curves[1].get_label() == "2,800 rev/min (unstable)"
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("x/c", "y/c")


def test_deviation_growth_draws_the_prediction_through_the_middle_point():
    n = np.arange(0.0, 21.0)
    dev = 1e-4 * 1.05**n
    dev[:3] *= 0.1  # a faster part at first, as the other multipliers give: the prediction ignores it
    ax = plot_deviation_growth({"grows": (n, dev, 1.05 + 0j)}).axes[0]
    measured, predicted = ax.lines[:2]
    assert measured.get_linestyle() == UNSTABLE_STYLE and predicted.get_linestyle() == ":"
    np.testing.assert_allclose(predicted.get_ydata(), 1e-4 * 1.05**n, rtol=1e-12)


def test_bad_input_is_refused_with_one_message(rig_branch):
    with pytest.raises(InputError, match="plot_branches: quantity = 'amplitude': allowed"):
        plot_branches(rig_branch, quantity="amplitude")
    with pytest.raises(InputError, match="needs dof"):
        plot_branches(rig_branch, quantity="peak-to-peak")
    with pytest.raises(InputError, match="DOF 'z9'"):
        plot_branches(rig_branch, quantity="peak-to-peak", dof="z9")
    with pytest.raises(InputError, match="plot_branches: branches"):
        plot_branches([])
    with pytest.raises(InputError, match="references: entry"):
        plot_branches(rig_branch, references=[("no value", None)])
    with pytest.raises(InputError, match="events = 'fold'"):
        plot_branches(rig_branch, events="fold")
    with pytest.raises(InputError, match="a Branch needs speeds_rpm"):
        plot_multipliers(rig_branch)
    with pytest.raises(InputError, match="plot_multipliers: orbits"):
        plot_multipliers([1.0])
    with pytest.raises(InputError, match="film = 3"):
        plot_periodic_orbits(rig_branch.orbits[0], film=3)
    with pytest.raises(InputError, match="plot_deviation_growth: curves"):
        plot_deviation_growth({})


def test_criticality_figure_draws_l1_the_switch_and_the_checks():
    """plot_criticality draws the l1 values given (not recomputed), one vertical line per switch at its value, the
    subcritical side shaded, and the second method's points on the curve (a cross where it disagrees)."""
    from rotorlib.hopf import rigid_rotor_criticality
    from rotorlib.plots import plot_criticality

    rc = rigid_rotor_criticality([0.1, 0.2, 0.4])
    fig = plot_criticality(rc, checks={0.1: "subcritical", 0.4: "supercritical", 0.2: "subcritical"})
    ax = fig.axes[0]
    curve = ax.lines[0]
    assert np.allclose(curve.get_ydata(), rc.l1[np.argsort(rc.eccentricity)])
    vertical = [ln for ln in ax.lines if np.allclose(np.diff(ln.get_xdata()), 0) and len(ln.get_xdata()) == 2]
    assert [float(ln.get_xdata()[0]) for ln in vertical] == pytest.approx(list(rc.switches))
    assert len(ax.patches) == 1  # the shaded subcritical side
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "shooting branch: the same criticality" in labels and "shooting branch: the other criticality" in labels
    assert "subcritical (l1 > 0)" in labels
    cross = next(ln for ln in ax.lines if ln.get_marker() == "x")
    assert list(cross.get_xdata()) == [0.2]
    plt.close(fig)
    with pytest.raises(InputError, match="RigidCriticality"):
        plot_criticality([0.1])
