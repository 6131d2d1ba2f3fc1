"""Figures of a regime atlas (rotorlib.plots.atlas, issue #9), on the synthetic atlas ``example_atlas()``.

Checked as a reader uses them: each cell of a category map has its category's house colour, at the right speed and
phase; failed points carry a cross where they are; values are drawn in µm (one multiplication: compared to 1e-12
relative); axes are labelled with their units; onset curves plot the onsets' numbers; bad input is refused.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
from matplotlib.collections import QuadMesh
from matplotlib.colors import LogNorm, to_hex, to_rgb

from rotorlib.atlas import onsets
from rotorlib.errors import InputError
from rotorlib.examples import example_atlas
from rotorlib.plots import (
    CATEGORY_COLOURS,
    FAILED_LABEL,
    MODE_COLOURS,
    category_colour,
    plot_category_map,
    plot_onsets,
    plot_quantity_map,
)
from rotorlib.regimes import CATEGORIES


def _mesh(ax):
    (mesh,) = [c for c in ax.collections if isinstance(c, QuadMesh)]
    return mesh


def _crosses(ax):
    return [ln for ln in ax.lines if ln.get_marker() == "x"]


def test_category_map_colours_every_cell_and_marks_failed_points():
    ds = example_atlas()
    ax = plot_category_map(ds, "phase_deg", title="t").axes[0]
    mesh = _mesh(ax)
    codes = ds.category.transpose("phase_deg", "speed_rpm").values
    colours = mesh.cmap(mesh.norm(np.ma.masked_less(codes, 0)))  # what each cell is painted
    shown = mesh.get_array()
    for (i, j), code in np.ndenumerate(codes):
        if code < 0:
            assert shown.mask[i, j]  # a point without a regime is blank
        else:
            assert to_hex(colours[i, j]) == to_hex(CATEGORY_COLOURS[CATEGORIES[code]])
    # cells centred on the points: speed edges midway (2000, 3000... -> 1500, 2500 ...), phase edges midway
    coords = mesh.get_coordinates()
    assert coords[0, :, 0].tolist() == [1500.0, 2500.0, 3500.0, 4500.0, 5500.0, 6500.0, 7500.0]
    assert coords[:, 0, 1].tolist() == [-45.0, 45.0, 135.0, 225.0]
    (cross,) = _crosses(ax)
    assert list(zip(cross.get_xdata(), cross.get_ydata(), strict=True)) == [(5000.0, 180.0)]
    assert ax.get_xlabel() == "speed (rev/min)" and ax.get_ylabel() == "phase of disc 2's unbalance (deg)"
    assert [t.get_text() for t in ax.get_legend().get_texts()][-1] == FAILED_LABEL
    assert ax.get_title() == "t"


def test_magnitude_axis_scaled_by_a_reference():
    ds = example_atlas().rename(phase_deg="me_axis")
    ds = ds.assign_coords(me_axis=("me_axis", [0.5e-4, 1e-4, 2e-4], {"units": "kg m"})).drop_vars("me")
    ds = ds.rename(me_axis="me")
    ax = plot_category_map(ds, "me", y_ref=1e-4).axes[0]
    assert ax.get_ylabel() == "me of each disc / 0.0001 kg m"
    assert _mesh(ax).get_coordinates()[:, 0, 1].tolist() == pytest.approx([0.25, 0.75, 1.5, 2.5])


def test_quantity_map_draws_metres_in_micrometres_on_a_log_scale():
    ds = example_atlas()
    fig = plot_quantity_map(ds, "peak_to_peak", "phase_deg")
    mesh = _mesh(fig.axes[0])
    want = ds.peak_to_peak.transpose("phase_deg", "speed_rpm").values * 1e6
    got = mesh.get_array()
    np.testing.assert_allclose(got.filled(np.nan), want, rtol=1e-12)
    assert np.ma.getmaskarray(got)[np.isnan(want)].all()  # the failed point: no value, and a cross
    assert isinstance(mesh.norm, LogNorm) and fig.axes[1].get_ylabel() == "journal y, P-P amplitude (µm)"
    assert len(_crosses(fig.axes[0])) == 1
    assert [t.get_text() for t in fig.axes[0].get_legend().get_texts()] == ["no value", FAILED_LABEL]


def test_frequency_map_marks_the_natural_frequencies_on_the_colour_bar():
    ds = example_atlas()
    fig = plot_quantity_map(ds, "sub_hz", "phase_deg", no_value="no subsynchronous line")
    cbar = fig.axes[1]
    assert cbar.get_ylabel() == "strongest subsynchronous line (Hz)"
    assert [ln.get_ydata()[0] for ln in cbar.lines] == [28.5]  # fn2_ref_hz 102 Hz is above the largest value
    assert not isinstance(_mesh(fig.axes[0]).norm, LogNorm)
    fig = plot_quantity_map(ds, "sub_hz", "phase_deg", vmax=110.0)
    assert sorted(ln.get_ydata()[0] for ln in fig.axes[1].lines) == [28.5, 102.0]


def test_onset_curves_plot_the_onsets():
    o = onsets(example_atlas(), "phase_deg")
    ax = plot_onsets({"a": o, "b": o}, "phase_deg", quantities=("whip_onset_rpm",)).axes[0]
    assert [ln.get_label() for ln in ax.lines] == ["whip onset, a", "whip onset, b"]
    np.testing.assert_array_equal(ax.lines[0].get_ydata(), o.whip_onset_rpm.values)
    assert ax.lines[0].get_marker() != ax.lines[1].get_marker()
    assert ax.get_xlabel() == "phase of disc 2's unbalance (deg)"


@pytest.mark.parametrize("call, match", [
    (lambda ds: plot_category_map(ds, "speed_rpm"), "y = 'speed_rpm'"),
    (lambda ds: plot_category_map(ds.expand_dims(viscosity=[0.04, 0.05]), "phase_deg"), "one value of each"),
    (lambda ds: plot_quantity_map(ds, "nothing", "phase_deg"), "no variable 'nothing'"),
    (lambda ds: plot_category_map(ds, "phase_deg", y_ref=0.0), "y_ref = 0.0"),
    (lambda ds: plot_category_map(ds, "phase_deg", legend="left"), "legend = 'left'"),
    (lambda ds: plot_onsets({}, "phase_deg"), "non-empty mapping"),
    (lambda ds: plot_onsets({"a": onsets(ds, "phase_deg")}, "phase_deg", quantities=("x",)), "quantity 'x'"),
])
def test_bad_input_is_refused(call, match):
    with pytest.raises(InputError, match=match):
        call(example_atlas())


def test_any_parameter_axis_is_labelled_by_its_name_and_units():
    # an atlas over a named parameter (rotorlib.parameters): the coordinate carries the name and units
    ds = example_atlas().rename({"phase_deg": "unbalance[2].phase_deg"})
    ds["unbalance[2].phase_deg"] = ds["unbalance[2].phase_deg"] * 2  # 0, 180, 360: a whole turn
    ds["unbalance[2].phase_deg"].attrs["units"] = "degree"
    ax = plot_category_map(ds, "unbalance[2].phase_deg").axes[0]
    assert ax.get_ylabel() == "unbalance[2].phase_deg (degree)"
    assert ax.get_yticks().tolist() == list(range(0, 361, 30))  # a phase: 30-degree ticks, as the rig's
    ax = plot_onsets({"x": onsets(ds, "unbalance[2].phase_deg")}, "unbalance[2].phase_deg").axes[0]
    assert ax.get_xlabel() == "unbalance[2].phase_deg (degree)" and ax.get_xticks().tolist()[-1] == 360


def test_a_map_named_by_modes_draws_the_modes_categories():
    # an atlas of a rotor named by its modes at speed (rotorlib.atlas: its legend lists the mode categories that
    # occur, blanks written as underscores): every cell has its category's colour, the legend the modes' names
    ds = example_atlas()
    names = ["synchronous", "mode 1 FW", "mode 1 BW", "mode 1 FW+mode 2 FW", "decaying", "other"]
    ds.category.attrs.update(flag_values=np.arange(-1, len(names), dtype=np.int8),
                             flag_meanings=" ".join(["none", *(n.replace(" ", "_") for n in names)]))
    ax = plot_category_map(ds, "phase_deg").axes[0]
    mesh = _mesh(ax)
    codes = ds.category.transpose("phase_deg", "speed_rpm").values
    colours = mesh.cmap(mesh.norm(np.ma.masked_less(codes, 0)))
    for (i, j), code in np.ndenumerate(codes):
        if code >= 0:
            assert to_hex(colours[i, j]) == category_colour(names[code])
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [*names[:4], FAILED_LABEL]
    # the colours: a mode's number's, a backward mode half-way to white, two modes their mean
    assert category_colour("mode 2 FW") == to_hex(MODE_COLOURS[1])
    assert category_colour("mode 1 BW") == to_hex([(c + 1) / 2 for c in to_rgb(MODE_COLOURS[0])])
    mean = [(a + b) / 2 for a, b in zip(to_rgb(MODE_COLOURS[0]), to_rgb(MODE_COLOURS[1]), strict=True)]
    assert category_colour("mode 1 FW+mode 2 FW") == to_hex(mean)
    assert len({category_colour(n) for n in names}) == len(names)
    with pytest.raises(InputError, match=r"^category_colour: 'whirl': allowed: a regime category"):
        category_colour("whirl")
    # the onsets of such an atlas name its second mode
    o = onsets(ds, "phase_deg")
    assert o.attrs["modes"] == "mode 1 FW, mode 2 FW"
    ax = plot_onsets({"a": o}, "phase_deg").axes[0]
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["whirl onset", "whip onset", "mode 2 FW onset"]


def test_a_clearance_axis_reads_in_micrometres():
    # an engineer reads a clearance in um, as every displacement of the figures, not as 5e-5 m with an offset
    ds = example_atlas().rename({"phase_deg": "clearance"})
    ds = ds.assign_coords(clearance=("clearance", [50e-6, 60e-6, 70e-6], {"units": "m"}))
    ax = plot_category_map(ds, y="clearance").axes[0]
    assert ax.get_ylabel() == "journal clearance (µm)"
    lo, hi = ax.get_ylim()
    assert 40 < lo < 50 and 70 < hi < 80
