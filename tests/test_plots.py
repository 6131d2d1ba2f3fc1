"""Tests of the response figures of rotorlib.plots (issue #4).

The figures are checked for what an engineer reads off them: axes labelled with their units, the
plotted numbers equal to the library's results in µm (a factor 1e6, exact up to float rounding, so
compared to 1e-12 relative), reference lines where their formula puts them, failed speeds marked,
one colour per regime category, equal scales for orbits, and byte-identical PNGs from two
independent builds. Sweeps are real and small (a few speeds, 24 recorded revolutions at 64 steps
per revolution, ``cache=False``, so nothing is written to disk); one rotor with a 250-fold
unbalance makes the integration of one speed diverge, for the failed-speed marks.
"""

from __future__ import annotations

import ast
import importlib
import inspect
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.colors import LogNorm, to_hex
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from rotorlib import paths
from rotorlib import plots as P
from rotorlib.errors import InputError
from rotorlib.newmark import integrate
from rotorlib.paper import loading_condition
from rotorlib.paper.data import table5
from rotorlib.peaks import named_components
from rotorlib.regime_tables import RegimeRow
from rotorlib.response import unbalance_response
from rotorlib.signal import Cascade, amplitude_spectrum
from rotorlib.statics import equilibrium_locus
from rotorlib.sweeps import sweep

N = 64  # steps per revolution of the test sweeps
SPEEDS = [1500.0, 2800.0, 3000.0, 4400.0, 6000.0]
REL = 1e-12  # m -> µm is one multiplication: only float rounding separates plotted and library values



@pytest.fixture(scope="module")
def lc1(rig):
    return sweep(loading_condition(rig, 1), SPEEDS, revolutions=24, discard=100, steps_per_rev=N, cache=False)


@pytest.fixture(scope="module")
def lc2(rig):
    return sweep(loading_condition(rig, 2), SPEEDS, revolutions=24, discard=100, steps_per_rev=N, cache=False)


@pytest.fixture(scope="module")
def failed(rig):
    """A real failure: 3e-2 kg m on each disc drives the journal to the wall at 3000 rev/min (with the wall as the
    only limit: the default limit, a 3 um film, stops the other two speeds too)."""
    s = sweep(rig.with_unbalance((3e-2, 3e-2), (0.0, 0.0)), [1500, 3000, 6000], revolutions=24, discard=50,
              steps_per_rev=N, contact_eccentricity=1.0, cache=False)
    assert s.ok.tolist() == [True, False, True], s.errors  # the fixture is what the tests assume
    return s


@pytest.fixture(scope="module")
def run(rig):
    return integrate(rig, 3000, revolutions=20, steps_per_rev=N, discard=100)


def one_line(excinfo) -> str:
    msg = str(excinfo.value)
    assert "\n" not in msg and "allowed" in msg, msg
    return msg


def image_of(ax):
    """The colour-mapped artist of a cascade map (an image from pcolorfast)."""
    return ax.images[0] if ax.images else ax.collections[0]


def order_line(ax, k: float):
    """The Line2D drawn along f = k speed / 60, or None."""
    for line in ax.lines:
        x, y = (np.asarray(v, dtype=float) for v in line.get_data())
        if len(x) == 2 and np.allclose(y, k * x / 60, rtol=1e-12):
            return line
    return None


def failed_marks(ax) -> np.ndarray:
    """x positions of the cross markers."""
    xs = [np.asarray(line.get_xdata(), dtype=float) for line in ax.lines if line.get_marker() == "x"]
    return np.concatenate(xs) if xs else np.array([])


# ------------------------------------------------------------------------------------------ cascade map
def test_cascade_map_axes_units_colorbar_and_reference_lines(lc1):
    fig = P.plot_cascade_map(lc1, f_max_hz=150.0)
    assert isinstance(fig, Figure)
    ax, bar = fig.axes
    assert (ax.get_xlabel(), ax.get_ylabel(), bar.get_ylabel()) == ("speed (rev/min)", "frequency (Hz)",
                                                                     "amplitude, 0-peak (µm)")
    assert order_line(ax, 1.0) is not None and order_line(ax, 0.5) is not None
    fn1, fn2 = lc1.fn_ref_hz
    horizontals = [line.get_ydata()[0] for line in ax.lines if np.ptp(line.get_ydata()) == 0]
    assert any(abs(h - fn1) < 1e-12 for h in horizontals) and any(abs(h - fn2) < 1e-12 for h in horizontals)
    texts = [t.get_text() for t in ax.texts]
    assert {"0.5x", "1x (fr)", f"fn1 {fn1:.3g} Hz", f"fn2 {fn2:.3g} Hz"} <= set(texts)
    assert ax.get_ylim() == (0.0, pytest.approx(150.0, abs=lc1.speeds_rpm.min() / 60 / 24))
    assert isinstance(image_of(ax).norm, LogNorm)


def test_cascade_map_shows_the_library_cascade_in_micrometres(lc1):
    # one column per speed; the largest cell of the map is the largest amplitude of Sweep.cascade
    fig = P.plot_cascade_map(lc1, f_max_hz=150.0, scale="linear", max_rows=100000)
    arr = np.ma.asarray(image_of(fig.axes[0]).get_array())
    c = lc1.cascade(f_max_hz=150.0)
    assert arr.shape == (len(c.freq_hz), len(SPEEDS))
    np.testing.assert_allclose(arr.T, c.amplitude * 1e6, rtol=REL)


def test_cascade_map_from_a_cascade_equals_the_map_from_the_sweep(lc1):
    a = image_of(P.plot_cascade_map(lc1, f_max_hz=150.0).axes[0]).get_array()
    b = image_of(P.plot_cascade_map(lc1.cascade(f_max_hz=150.0), f_max_hz=150.0,
                                    fn_ref_hz=lc1.fn_ref_hz).axes[0]).get_array()
    np.testing.assert_array_equal(np.ma.getdata(a), np.ma.getdata(b))


def test_cascade_map_speed_range_draws_only_that_range(lc1):
    fig = P.plot_cascade_map(lc1, speed_range=(2700, 3300))
    ax = fig.axes[0]
    assert image_of(ax).get_array().shape[1] == 2  # 2800 and 3000
    lo, hi = ax.get_xlim()
    assert (lo, hi) == (2700.0, 3100.0)  # cell edges midway, ends half a step out
    # default top: 1.25 max(fr, fn2), fr = 50 Hz here, fn2 = 105 Hz
    assert ax.get_ylim()[1] == pytest.approx(1.25 * lc1.fn_ref_hz[1], abs=2800 / 60 / 24)  # within a grid step


def test_cascade_map_annotates_named_components(lc1):
    fig = P.plot_cascade_map(lc1, annotate_speeds=[6000], max_labels=3)
    ax = fig.axes[0]
    fr = 100.0
    spec = amplitude_spectrum(lc1.signal("y5")[-1], N * fr)
    names = [p.name for p in named_components(spec, fr, *lc1.fn_ref_hz).peaks if p.name][:3]
    texts = [t.get_text() for t in ax.texts]
    assert names and all(n in texts for n in names)


def test_max_pool_keeps_a_one_bin_line():
    # 20000 bins on 600 rows: nearest resampling would keep 1 bin in 34; the maximum of each block keeps the line
    amp = np.full((3, 20001), 1e-9)
    amp[1, 12345] = 7e-6
    c = Cascade(np.array([1000.0, 2000.0, 3000.0]), np.arange(20001) * 0.01, amp)
    fig = P.plot_cascade_map(c, f_max_hz=200.0, scale="linear", max_rows=600)
    arr = np.ma.asarray(image_of(fig.axes[0]).get_array())
    assert arr.shape[0] <= 600
    assert arr[:, 1].max() == pytest.approx(7.0, rel=REL)


def test_cascade_map_marks_failed_speeds(failed):
    fig = P.plot_cascade_map(failed)
    ax = fig.axes[0]
    arr = np.ma.asarray(image_of(ax).get_array())
    assert arr.mask[:, 1].all() and not arr.mask[:, [0, 2]].any()  # the failed column is empty, not interpolated
    assert failed_marks(ax).tolist() == [3000.0]
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [P.FAILED_LABEL]


def test_cascade_map_all_failed_in_range_is_an_error(failed):
    with pytest.raises(InputError, match="every speed in the range failed") as e:
        P.plot_cascade_map(failed, speed_range=(2900, 3100))
    one_line(e)


# ------------------------------------------------------------------------------------------- waterfall
def test_waterfall_axes_lines_and_subsampling(lc1):
    fig = P.plot_cascade_waterfall(lc1, max_lines=3)
    ax = fig.axes[0]
    assert ax.name == "3d"
    assert (ax.get_xlabel(), ax.get_ylabel(), ax.get_zlabel()) == ("frequency (Hz)", "speed (rev/min)",
                                                                   "amplitude, 0-peak (µm)")
    fig.canvas.draw()
    assert len(ax.collections[0].get_paths()) == 3
    texts = [t.get_text() for t in ax.texts]
    assert " 1x (fr)" in texts and " 0.5x" in texts
    one_x = [line for line in ax.lines if line.get_linestyle() == "--"]
    assert len(one_x) == 2
    x, y, z = one_x[1].get_data_3d()
    np.testing.assert_allclose(x, y / 60, rtol=1e-12)
    np.testing.assert_array_equal(z, 0)
    assert "3 spectra drawn of 5 speeds" in [t.get_text() for t in ax.texts]


def test_waterfall_subsampling_keeps_the_ends_and_the_amplitude_scale(lc1):
    # evenly in index, first and last kept: 5 speeds, 3 lines -> indices 0, 2, 4
    data = lc1.cascade_rows(f_max_hz=150.0, max_lines=3)
    assert data.speeds_rpm.tolist() == [1500.0, 3000.0, 6000.0]
    np.testing.assert_allclose(data.amplitude, lc1.cascade(f_max_hz=150.0).amplitude[[0, 2, 4]], rtol=REL)
    fig = P.plot_cascade_waterfall(lc1, f_max_hz=150.0, clip_synchronous=False)
    top = 1.05 * lc1.cascade(f_max_hz=150.0).amplitude.max() * 1e6  # the z axis reads µm
    assert fig.axes[0].get_zlim()[1] == pytest.approx(top, rel=REL)


def test_waterfall_marks_failed_speeds_and_needs_3d_axes(failed):
    fig = P.plot_cascade_waterfall(failed)
    ax = fig.axes[0]
    crosses = [line for line in ax.lines if line.get_marker() == "x"]
    assert len(crosses) == 1 and np.all(crosses[0].get_data_3d()[1] == 3000.0)
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [P.FAILED_LABEL]
    _, flat = plt.subplots()
    with pytest.raises(InputError, match="projection='3d'") as e:
        P.plot_cascade_waterfall(failed, ax=flat)
    one_line(e)


# ----------------------------------------------------------------------------------- amplitude-frequency
def test_amplitude_frequency_overlays_sweeps_in_micrometres(lc1, lc2):
    fig = P.plot_amplitude_frequency([lc1, lc2], labels=["LC1", "LC2"])
    ax = fig.axes[0]
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("speed (rev/min)", "P-P amplitude (µm)")
    curves = [line for line in ax.lines if line.get_label() in ("LC1", "LC2")]
    assert [c.get_label() for c in curves] == ["LC1", "LC2"]
    np.testing.assert_allclose(curves[0].get_ydata(), lc1.peak_to_peak() * 1e6, rtol=REL)
    np.testing.assert_allclose(curves[1].get_ydata(), lc2.peak_to_peak() * 1e6, rtol=REL)
    assert to_hex(curves[0].get_color()) != to_hex(curves[1].get_color())


def test_amplitude_frequency_paper_points_sit_on_the_first_curve(lc1, lc2):
    fig = P.plot_amplitude_frequency([lc1, lc2], paper_points=[(1700, "A"), (3100, "C")])
    ax = fig.axes[0]
    assert [t.get_text() for t in ax.texts] == ["A", "C"]
    marks = [line for line in ax.lines if line.get_marker() == "o" and line.get_markerfacecolor() == "none"]
    want = np.interp([1700, 3100], SPEEDS, lc1.peak_to_peak()) * 1e6
    np.testing.assert_allclose([m.get_ydata()[0] for m in marks], want, rtol=REL)
    with pytest.raises(InputError, match="outside the speeds of curve 0") as e:
        P.plot_amplitude_frequency(lc1, paper_points=[(16000, "F")])
    one_line(e)
    fig = P.plot_amplitude_frequency([lc1, lc2], paper_points=[(1700, "A", 1)])  # on the second curve
    mark = next(line for line in fig.axes[0].lines if line.get_markerfacecolor() == "none")
    assert mark.get_ydata()[0] == pytest.approx(np.interp(1700, SPEEDS, lc2.peak_to_peak()) * 1e6, rel=REL)
    with pytest.raises(InputError, match="on curve 2: allowed: 0 to 1") as e:
        P.plot_amplitude_frequency([lc1, lc2], paper_points=[(1700, "A", 2)])
    one_line(e)


def test_amplitude_frequency_marks_failed_speeds(failed):
    fig = P.plot_amplitude_frequency(failed, labels=["big unbalance"])
    ax = fig.axes[0]
    assert failed_marks(ax).tolist() == [3000.0]
    assert "big unbalance: failed speed" in [t.get_text() for t in ax.get_legend().get_texts()]
    curve = ax.lines[0]
    assert np.isnan(curve.get_ydata()[1])  # no amplitude invented for the failed speed


def test_amplitude_frequency_linear_response_and_kinds(rig, lc1):
    # Fig. 10: the rig with the journal as a spring, right disc; |Q| is 0-p, 2 |Q| p-p of a harmonic motion
    lin = unbalance_response(loading_condition(rig, 1), np.arange(600, 8001, 50.0), ["x4", "y4"])
    fig = P.plot_amplitude_frequency(lin, dof="y4", kind="0-p")
    ax = fig.axes[0]
    assert ax.get_ylabel() == "amplitude, 0-peak (µm)"
    np.testing.assert_allclose(ax.lines[0].get_ydata(), lin.amplitude("y4") * 1e6, rtol=REL)
    fig = P.plot_amplitude_frequency([lin, lc1], dof="y4", labels=["linear", "LC1 nonlinear"])
    ax = fig.axes[0]
    assert ax.get_ylabel() == "P-P amplitude (µm)"
    np.testing.assert_allclose(ax.lines[0].get_ydata(), 2 * lin.amplitude("y4") * 1e6, rtol=REL)
    peak = lin.speeds_rpm[np.argmax(lin.amplitude("y4"))]
    assert abs(peak - 1750) <= 100  # the paper's first peak of Fig. 10, about 1,750 rev/min
    with pytest.raises(InputError, match="'p-p'") as e:
        P.plot_amplitude_frequency(lc1, kind="0-p")
    one_line(e)
    with pytest.raises(InputError, match="2 labels for 1 responses") as e:
        P.plot_amplitude_frequency(lc1, labels=["a", "b"])
    one_line(e)
    with pytest.raises(InputError, match="DOF 'y5' was not recorded") as e:
        P.plot_amplitude_frequency(lin, dof="y5")
    one_line(e)


# ------------------------------------------------------------------------------------- one speed: time
def test_waveform_shows_the_last_revolutions(lc1, run):
    fig = P.plot_waveform((lc1, 3000), revolutions=5)
    ax = fig.axes[0]
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("time (s)", "displacement y5 (µm)")
    line = ax.lines[0]
    i = lc1.index(3000)
    np.testing.assert_allclose(line.get_xdata(), lc1.time(i)[-5 * N:], rtol=REL)
    np.testing.assert_allclose(line.get_ydata(), lc1.signal("y5")[i, -5 * N:] * 1e6, rtol=REL)
    keys = ax.lines[1]  # once-per-revolution samples: shaft angle 0
    assert len(keys.get_xdata()) == 5
    fig = P.plot_waveform(run, dof=["x5", "y5"], revolutions=None)
    assert [t.get_text() for t in fig.axes[0].get_legend().get_texts()] == ["x5", "y5", "once per revolution"]
    assert len(fig.axes[0].lines[0].get_xdata()) == len(run.t)


def test_waveform_bad_inputs(lc1, run):
    for kwargs, match in [({"dof": "y9"}, "DOF 'y9' was not recorded"), ({"revolutions": 25}, "1 to 24"),
                          ({"revolutions": 0}, "1 to 24")]:
        with pytest.raises(InputError, match=match) as e:
            P.plot_waveform((lc1, 3000), **kwargs)
        one_line(e)
    with pytest.raises(InputError, match="not in the sweep") as e:
        P.plot_waveform((lc1, 3100))
    one_line(e)
    with pytest.raises(InputError, match=r"\(sweep, speed_rpm\) pair") as e:
        P.plot_waveform(lc1)
    one_line(e)


def test_orbit_equal_aspect_clearance_and_poincare_points(lc1):
    fig = P.plot_orbit((lc1, 6000), clearance=True, revolutions=10)
    ax = fig.axes[0]
    assert ax.get_aspect() == 1.0
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("x5 (µm)", "y5 (µm)")
    circles = [p for p in ax.patches if isinstance(p, Circle)]
    assert len(circles) == 1 and circles[0].radius == pytest.approx(300.0, rel=REL)  # c = 0.3 mm
    i = lc1.index(6000)
    pts = next(line for line in ax.lines if line.get_label() == "once per revolution")
    np.testing.assert_allclose(pts.get_xdata(), lc1.signal("x5")[i, -10 * N::N] * 1e6, rtol=REL)
    start = next(line for line in ax.lines if line.get_label() == "start")
    assert start.get_xdata()[0] == pts.get_xdata()[0]  # the record shown starts at shaft angle 0


def test_orbit_bad_inputs(lc1, run):
    with pytest.raises(InputError, match="clearance=True needs the journal") as e:
        P.plot_orbit(run, clearance=True)
    one_line(e)
    with pytest.raises(InputError, match="node 2 has no recorded x and y") as e:
        P.plot_orbit((lc1, 3000), node=2)
    one_line(e)
    fig = P.plot_orbit(run, clearance=3e-4, node=3 if "x3" in run.dofs else None)
    assert fig.axes[0].get_aspect() == 1.0


def test_poincare_map_points_and_window(lc1):
    fig = P.plot_poincare((lc1, 4400))  # period-1: the points coincide
    ax = fig.axes[0]
    assert ax.get_aspect() == 1.0
    assert len(ax.lines[0].get_xdata()) == 24
    i = lc1.index(4400)
    size = max(np.ptp(lc1.signal("x5")[i]), np.ptp(lc1.signal("y5")[i])) * 1e6
    lo, hi = ax.get_xlim()
    assert hi - lo >= 0.05 * size * (1 - 1e-9)  # a window of sensible size, not round-off magnified


def test_orbits_and_poincare_layout_titles_and_errors(lc1, failed):
    fig = P.plot_orbits_and_poincare(lc1, [2800, 4400, 6000])
    assert len(fig.axes) == 6
    titles = [ax.get_title() for ax in fig.axes]
    regs = lc1.regimes()
    for j, s in enumerate([2800, 4400, 6000]):
        r = regs[lc1.index(s)]
        kind = f"period-{r.period}" if r.kind == "period-n" else r.kind
        assert titles[j] == f"{s:,} rev/min\n{kind}, {r.category}"
        assert titles[3 + j] == "Poincaré map"
    assert all(ax.get_aspect() == 1.0 for ax in fig.axes)
    with pytest.raises(InputError, match="not in the sweep") as e:
        P.plot_orbits_and_poincare(lc1, [2800, 2900])
    one_line(e)
    with pytest.raises(InputError, match="failed in the sweep") as e:
        P.plot_orbits_and_poincare(failed, [3000])
    one_line(e)
    with pytest.raises(InputError, match="no speeds") as e:
        P.plot_orbits_and_poincare(lc1, [])
    one_line(e)


# --------------------------------------------------------------------------------- one speed: spectrum
def test_spectrum_names_its_components(lc1):
    fig = P.plot_spectrum((lc1, 6000), max_labels=4)
    ax = fig.axes[0]
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("frequency (Hz)", "amplitude, 0-peak (µm)")
    spec = amplitude_spectrum(lc1.signal("y5")[lc1.index(6000)], N * 100.0)
    comps = named_components(spec, 100.0, *lc1.fn_ref_hz)
    want = [p.name for p in comps.peaks if p.name][:4]
    assert sorted(t.get_text() for t in ax.texts) == sorted(want)
    np.testing.assert_allclose(ax.lines[0].get_ydata(), spec.amplitude[: len(ax.lines[0].get_ydata())] * 1e6,
                               rtol=REL)
    # a harmonic is black, a line involving fn1 has mode 1's colour
    colour = {t.get_text(): to_hex(t.get_color()) for t in ax.texts}
    assert colour.get("fr", "#000000") == "#000000"
    assert colour.get("fn1", P.CATEGORY_COLOURS["fn1"]) == P.CATEGORY_COLOURS["fn1"]


def test_spectrum_from_spectrum_components_and_bad_inputs(lc1):
    x = lc1.signal("y5")[lc1.index(6000)]
    spec = amplitude_spectrum(x, N * 100.0)
    comps = named_components(spec, 100.0, *lc1.fn_ref_hz)
    fig = P.plot_spectrum(spec, fr_hz=100.0, components=comps)
    assert "fr" in [t.get_text() for t in fig.axes[0].texts]
    assert not P.plot_spectrum(spec, fr_hz=100.0).axes[0].texts  # a bare spectrum: nothing named in plotting
    fig = P.plot_spectrum(comps)
    assert len(fig.axes[0].collections[0].get_segments()) >= len([p for p in comps.peaks if p.freq_hz <= 250])
    stack = amplitude_spectrum(lc1.signal("y5"), N * 100.0)
    with pytest.raises(InputError, match=r"Spectrum.row\(i\)") as e:
        P.plot_spectrum(stack)
    one_line(e)
    with pytest.raises(InputError, match="DOF 'z5'") as e:
        P.plot_spectrum((lc1, 6000), dof="z5")
    one_line(e)


# ------------------------------------------------------------------------------------ statics, regimes
def test_equilibrium_locus_inside_the_circle_with_attitude(rig):
    locus = equilibrium_locus(rig, [500, 1000, 3000, 8000, 16000])
    fig = P.plot_equilibrium_locus(locus, attitude_at=3000)
    ax = fig.axes[0]
    assert (ax.get_xlabel(), ax.get_ylabel(), ax.get_aspect()) == ("x/c", "y/c", 1.0)
    curve = next(line for line in ax.lines if line.get_label() == "journal centre")
    x, y = curve.get_xdata(), curve.get_ydata()
    np.testing.assert_allclose(np.hypot(x, y), [e.eccentricity for e in locus], rtol=1e-9)
    assert np.all(y < 0)  # gravity along -y: the journal sits below the bearing centre
    assert f"φ = {locus[2].attitude_deg:.0f}° at 3,000 rev/min" in [t.get_text() for t in ax.texts]
    circle = next(p for p in ax.patches if isinstance(p, Circle))
    assert circle.radius == 1.0
    for bad, match in [([], "empty"), ([1, 2], "StaticEquilibrium")]:
        with pytest.raises(InputError, match=match) as e:
            P.plot_equilibrium_locus(bad)
        one_line(e)
    with pytest.raises(InputError, match="not in the locus") as e:
        P.plot_equilibrium_locus(locus, attitude_at=2000)
    one_line(e)


def _band_colours(ax) -> dict[float, list[tuple[float, float, str]]]:
    """Row y centre -> [(start, end, colour)] of the broken_barh bands."""
    out: dict[float, list] = {}
    for coll in ax.collections:
        colour = to_hex(coll.get_facecolor()[0])
        for path in coll.get_paths():
            v = path.vertices
            centre = round(float(v[:, 1].min() + v[:, 1].max()) / 2, 6)
            out.setdefault(centre, []).append((v[:, 0].min(), v[:, 0].max(), colour))
    return {k: sorted(v) for k, v in out.items()}


def test_regime_bands_one_row_per_label_and_consistent_colours(lc1):
    rows = {"LC1 experiment": table5(1, "experiment"), "LC1 paper sim.": table5(1, "simulation"),
            "LC1 rotorlib": lc1.regime_table()}
    fig = P.plot_regime_bands(rows)
    ax = fig.axes[0]
    assert ax.get_xlabel() == "speed (rev/min)"
    assert [t.get_text() for t in ax.get_yticklabels()] == list(rows)
    bands = _band_colours(ax)
    assert sorted(bands) == [0.0, 1.0, 2.0]
    # paper rows: printed ends, category colours
    sim = table5(1, "simulation")
    assert [(a, b) for a, b, _ in bands[1.0]] == [(r["speed_from_rpm"], r["speed_to_rpm"]) for r in sim]
    assert [c for _, _, c in bands[1.0]] == [P.CATEGORY_COLOURS[r["category"]] for r in sim]
    # our rows: colours by the same table, neighbouring rows meet midway between computed speeds
    ours = sorted(lc1.regime_table(), key=lambda r: r.speed_from)
    assert [c for _, _, c in bands[2.0]] == [P.CATEGORY_COLOURS[r.category] for r in ours]
    for (_, end, _), (start, _, _) in zip(bands[2.0][:-1], bands[2.0][1:], strict=True):
        assert end == pytest.approx(start)
    assert bands[2.0][0][0] == SPEEDS[0] and bands[2.0][-1][1] == SPEEDS[-1]
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert legend == [c for c in P.CATEGORY_COLOURS if c in {r["category"] for r in sim} | {r.category for r in ours}
                      | {r["category"] for r in table5(1, "experiment")}]


def test_regime_bands_sweep_value_marks_failed_speeds(failed):
    fig = P.plot_regime_bands({"big unbalance": failed})
    ax = fig.axes[0]
    assert failed_marks(ax).tolist() == [3000.0]
    assert P.FAILED_LABEL in [t.get_text() for t in ax.get_legend().get_texts()]
    (row,) = _band_colours(ax).values()
    # the failed speed keeps its own blank cell, midway to its neighbours
    assert [(a, b) for a, b, _ in row] == [(1500.0, 2250.0), (4500.0, 6000.0)]


def test_regime_bands_of_a_sweep_do_not_bridge_a_failed_speed(rig):
    # 1250 rev/min fails between two synchronous speeds: Sweep.regime_table() gives it a row of its own and the
    # chart of the sweep itself keeps the failed cell blank
    s = sweep(rig.with_unbalance((3e-2, 3e-2), (0.0, 0.0)), [1000, 1250, 1500], revolutions=24, discard=50,
              steps_per_rev=N, contact_eccentricity=1.0, cache=False)  # the wall as the only limit (see failed)
    assert s.ok.tolist() == [True, False, True], s.errors
    assert [(r.speed_from, r.speed_to, r.category) for r in s.regime_table()] == [
        (1000.0, 1000.0, "synchronous"), (1250.0, 1250.0, "failed"), (1500.0, 1500.0, "synchronous")]
    fig = P.plot_regime_bands({"rows": s.regime_table()})
    assert len(fig.axes[0].lines) == 1  # the failed row is a cross, not a band
    (row,) = _band_colours(P.plot_regime_bands({"s": s}).axes[0]).values()
    colour = P.CATEGORY_COLOURS["synchronous"]
    assert row == [(1000.0, 1125.0, colour), (1375.0, 1500.0, colour)]


def test_regime_bands_of_categories_named_by_modes():
    # naming by modes (any rotor): "decaying" and mode labels are drawn, each sense of a mode number in its own
    # colour, the paper's categories first in the legend
    rows = [RegimeRow(5000.0, 7400.0, "synchronous", ("period-1",), ("fr",), 7, 400.0),
            RegimeRow(7800.0, 7800.0, "decaying", ("period-1",), ("fr", "fn1"), 1, 400.0),
            RegimeRow(8200.0, 8600.0, "mode 1 FW", ("quasi-periodic",), ("fr", "fn1"), 2, 400.0),
            RegimeRow(9000.0, 9800.0, "mode 1 BW", ("quasi-periodic",), ("fn1",), 3, 400.0)]
    ax = P.plot_regime_bands({"two films": rows}).axes[0]
    (row,) = _band_colours(ax).values()
    colours = [c for _, _, c in row]
    assert colours == [P.CATEGORY_COLOURS["synchronous"], P.DECAYING_COLOUR, P.MODE_COLOURS[0],
                       P.category_colour("mode 1 BW")]
    assert len(set(colours)) == 4
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["synchronous", "decaying", "mode 1 BW",
                                                                   "mode 1 FW"]
    with pytest.raises(InputError, match="category_colour: 'whirl'") as e:
        P.category_colour("whirl")
    one_line(e)


def test_regime_bands_bad_inputs():
    row = RegimeRow(600.0, 1000.0, "whirl", ("period-1",), ("fr",), 3, 200.0)
    for bad, match in [({}, "non-empty mapping"), ({"x": [row]}, "category 'whirl'"), ({"x": []}, "has no rows"),
                       ({"x": [{"speed_from_rpm": 1}]}, "lacks speed_from_rpm"), ({"x": [3]}, "row 0 is a int")]:
        with pytest.raises(InputError, match=match) as e:
            P.plot_regime_bands(bad)
        one_line(e)


# ------------------------------------------------------------------------------------ common behaviour
@pytest.mark.parametrize("build", [
    lambda s: P.plot_cascade_map(s, annotate_speeds=[6000]),
    lambda s: P.plot_cascade_waterfall(s),
    lambda s: P.plot_amplitude_frequency(s, paper_points=[(3000, "C")]),
    lambda s: P.plot_orbits_and_poincare(s, [2800, 6000]),
    lambda s: P.plot_spectrum((s, 3000)),
    lambda s: P.plot_regime_bands({"LC1": s, "paper": table5(1, "simulation")}),
], ids=["map", "waterfall", "p-p", "orbits", "spectrum", "bands"])
def test_saved_png_is_byte_identical_across_two_builds(lc1, tmp_path, build):
    first = P.save_figure(build(lc1), "a", tmp_path).read_bytes()
    plt.close("all")
    assert P.save_figure(build(lc1), "b", tmp_path).read_bytes() == first


_BUILD = """
import sys
from rotorlib import plots as P
from rotorlib.examples import example_sweep
from rotorlib.paper.data import table5
s = example_sweep(failed_rpm=(3000,))
for name, fig in [("map", P.plot_cascade_map(s, annotate_speeds=[5000])), ("wf", P.plot_cascade_waterfall(s)),
                  ("pp", P.plot_amplitude_frequency(s)), ("orbits", P.plot_orbits_and_poincare(s, [2000, 5000])),
                  ("bands", P.plot_regime_bands({"a": s, "b": table5(2, "experiment")}))]:
    P.save_figure(fig, name, sys.argv[1])
"""


def test_saved_png_is_byte_identical_across_processes(tmp_path):
    # a fresh interpreter with another hash seed: nothing may depend on set or dict order of one session
    import os
    import subprocess
    import sys

    for seed in ("1", "2"):
        env = {**os.environ, "PYTHONHASHSEED": seed, "MPLBACKEND": "Agg"}
        subprocess.run([sys.executable, "-c", _BUILD, str(tmp_path / seed)], check=True, env=env, cwd=paths.REPO)
    for name in ("map", "wf", "pp", "orbits", "bands"):
        assert (tmp_path / "1" / f"{name}.png").read_bytes() == (tmp_path / "2" / f"{name}.png").read_bytes(), name


def test_figures_do_not_depend_on_the_session_rcparams(lc1):
    with plt.rc_context({"legend.fontsize": 20, "axes.labelsize": 20}):
        fig = P.plot_amplitude_frequency(lc1, labels=["LC1"])
    ax = fig.axes[0]
    assert ax.xaxis.label.get_size() == P.STYLE["axes.labelsize"]
    assert ax.get_legend().get_texts()[0].get_size() == P.STYLE["legend.fontsize"]


@pytest.mark.parametrize("call, match", [
    (lambda s: P.plot_cascade_map(s, dof="y7"), "DOF 'y7' was not recorded"),
    (lambda s: P.plot_cascade_waterfall(s, dof="q5"), "DOF 'q5' was not recorded"),
    (lambda s: P.plot_amplitude_frequency(s, dof="y1"), "DOF 'y1' was not recorded"),
    (lambda s: P.plot_cascade_map(s, speed_range=(7000, 8000)), "holds no speed"),
    (lambda s: P.plot_cascade_waterfall(s, speed_range=(3300, 2700)), "low <= high"),
    (lambda s: P.plot_amplitude_frequency(s, speed_range=(100, 200)), "holds no speed"),
    (lambda s: P.plot_cascade_map(s, annotate_speeds=[3100]), "not in the sweep"),
    (lambda s: P.plot_cascade_map(s, speed_range=(2700, 3300), annotate_speeds=[6000]), "outside the drawn range"),
    (lambda s: P.plot_cascade_map(s.cascade(), annotate_speeds=[3000]), "needs the records"),
    (lambda s: P.plot_cascade_map(s, scale="dB"), "scale = 'dB'"),
    (lambda s: P.plot_cascade_map(s, f_max_hz=1e4), "Nyquist"),
    (lambda s: P.plot_cascade_waterfall(s, max_lines=1), "max_lines = 1"),
    (lambda s: P.plot_spectrum((s, 2000)), "not in the sweep"),
    (lambda s: P.plot_amplitude_frequency([]), "no responses"),
    (lambda s: P.plot_amplitude_frequency([s, 3]), r"responses\[1\] is a int"),
])
def test_bad_inputs_raise_one_line_input_errors(lc1, call, match):
    with pytest.raises(InputError, match=match) as e:
        call(lc1)
    one_line(e)


def test_figure_name():
    assert P.figure_name("7a", "cascade LMM") == "fig07a_cascade_lmm"
    assert P.figure_name("Fig. 17", "orbits + Poincaré, LC2") == "fig17_orbits_poincar_lc2"
    name = P.figure_name(15, "c")
    assert name == "fig15_c"
    for bad in ("7.1", "a7", "123"):
        with pytest.raises(InputError) as e:
            P.figure_name(bad, "x")
        one_line(e)
    with pytest.raises(InputError) as e:
        P.figure_name("7", "--")
    one_line(e)


def test_plotting_imports_no_computing_function():
    # the figures only draw: from the rest of rotorlib they take result types (their methods and properties carry
    # the analysis), constants, and the modules of argument checks, units, paths and errors; never a function
    allowed_modules = {"checks", "units", "paths", "errors"}
    found = {}
    for path in sorted((Path(P.__file__).parent).glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):  # lazy imports inside functions too
            if isinstance(node, ast.Import):
                assert not any(a.name.startswith("rotorlib") for a in node.names), path.name
            elif isinstance(node, ast.ImportFrom) and (node.level >= 2 or (node.module or "").startswith("rotorlib")):
                module = importlib.import_module(f"rotorlib.{node.module}" if node.level else node.module) \
                    if node.module else importlib.import_module("rotorlib")
                for a in node.names:
                    obj = getattr(module, a.name)
                    if inspect.ismodule(obj):
                        ok = a.name in allowed_modules
                    else:
                        ok = inspect.isclass(obj) or not callable(obj)
                    found[f"{path.name}: {a.name}"] = ok
    assert "amplitude.py: Sweep" in found  # the walk sees the imports
    assert [k for k, ok in found.items() if not ok] == []


def test_save_figure_breaks_a_title_that_runs_off_the_figure_whatever_its_canvas(tmp_path):
    # a bare Figure (the explorer's: no pyplot canvas) and a pyplot one: the long title is broken at a comma and the
    # short one left alone, so no title is cut at the figure's edge
    from matplotlib.figure import Figure

    long = "Spectrum cascade of the journal y, Case 2, me = 0 (offset 1e-2 c, 1,000 + 100 revolutions), rotorlib LMM"
    for fig in (Figure(figsize=(9, 3)), plt.figure(figsize=(9, 3))):
        a, b = fig.subplots(1, 2)
        a.set_title(long)
        b.set_title("short")
        P.save_figure(fig, "t", tmp_path)
        assert a.get_title().replace(",\n", ", ") == long  # only broken, not reworded
        assert "\n" in a.get_title() and b.get_title() == "short"
        fig.draw_without_rendering()  # at the figure's own dpi again (savefig drew it at DPI)
        box = a.title.get_window_extent()
        assert box.x0 >= 0 and box.x1 <= fig.bbox.width
    plt.close("all")
