"""What the figures draw from: the one-speed record (rotorlib.record.SpeedRecord) and a sweep's cascade rows
(Sweep.cascade_rows), issue #15, and the figure rules that go with them (the waterfall's cut of the synchronous
lines, legends naming only what is in sight).

The record's analyses are the library's own functions called once: compared with calling rotorlib.signal and
rotorlib.regimes directly, they must be equal exactly (the same function on the same arrays). Sweeps are the
synthetic ``example_sweep`` (sums of sinusoids) and one real rig sweep of three speeds (24 revolutions at 64 steps,
``cache=False``).
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from rotorlib import plots as P
from rotorlib.errors import InputError
from rotorlib.examples import example_sweep
from rotorlib.newmark import integrate
from rotorlib.peaks import named_components
from rotorlib.record import CascadeRows, SpeedRecord
from rotorlib.regimes import classify
from rotorlib.signal import amplitude_spectrum, cascade, poincare_points
from rotorlib.sweeps import sweep

N = 64


@pytest.fixture(scope="module")
def lc1(rig):
    return sweep(rig, [1500.0, 3000.0, 6000.0], revolutions=24, discard=100, steps_per_rev=N,
                 cache=False)


def one_line(excinfo) -> str:
    msg = str(excinfo.value)
    assert "\n" not in msg and "allowed" in msg, msg
    return msg


# ------------------------------------------------------------------------------------------- SpeedRecord
def test_record_of_a_sweep_speed_carries_its_arrays_and_context(lc1):
    rec = lc1.record(3000)
    i = lc1.index(3000)
    assert isinstance(rec, SpeedRecord) and rec.speed_rpm == 3000.0
    np.testing.assert_array_equal(rec.q, lc1.q[i])
    np.testing.assert_array_equal(rec.t, lc1.time(i))
    assert rec.dofs == lc1.dofs and rec.steps_per_rev == N and rec.revolutions == 24
    assert rec.journal_node == 5 and rec.clearance == lc1.clearance and rec.fn_ref_hz == tuple(lc1.fn_ref_hz)
    assert rec.default_dof == "y5"


def test_record_analyses_are_cached_and_equal_the_library_functions(lc1):
    rec = lc1.record(6000)
    y, x = lc1.signal("y5")[lc1.index(6000)], lc1.signal("x5")[lc1.index(6000)]
    spec = rec.spectrum()
    assert spec is rec.spectrum("y5")  # computed once, the default DOF resolved first
    direct = amplitude_spectrum(y, N * 6000.0 / 60)
    np.testing.assert_array_equal(spec.amplitude, direct.amplitude)
    np.testing.assert_array_equal(spec.freq_hz, direct.freq_hz)
    comps = rec.components()
    assert comps is rec.components("y5")
    assert comps.peaks == named_components(direct, 100.0, *lc1.fn_ref_hz).peaks
    assert rec.components(fn_ref_hz=(30.0, None)) is not comps  # other references, another entry
    pts = rec.poincare(revolutions=10)
    assert pts is rec.poincare(5, 10)
    np.testing.assert_array_equal(pts, poincare_points(x[-10 * N:], y[-10 * N:], N))
    reg = rec.regime()
    assert reg is rec.regime(5)
    want = classify(x, y, N, 100.0, *lc1.fn_ref_hz)
    assert (reg.kind, reg.category, reg.period) == (want.kind, want.category, want.period)


def test_record_refusals_are_one_line(lc1, rig):
    failed = sweep(rig.with_unbalance((3e-2, 3e-2), (0.0, 0.0)), [1500, 3000], revolutions=24, discard=50,
                   steps_per_rev=N, contact_eccentricity=1.0, cache=False)
    for call, match in [(lambda: lc1.record(3100), "not in the sweep"), (lambda: lc1.record("x"), "not in the sweep"),
                        (lambda: failed.record(3000), "failed in the sweep"),
                        (lambda: lc1.record(3000).spectrum("q5"), "DOF 'q5' was not recorded"),
                        (lambda: lc1.record(3000).poincare(2), "node 2 has no recorded x and y"),
                        (lambda: lc1.record(3000).poincare(revolutions=30), "1 to 24")]:
        with pytest.raises(InputError, match=match) as e:
            call()
        one_line(e)


def test_time_result_record_has_no_sweep_context(rig):
    run = integrate(rig, 3000, revolutions=12, steps_per_rev=N, discard=20)
    rec = run.record()
    assert rec.clearance is None and rec.journal_node is None and rec.fn_ref_hz == (None, None)
    np.testing.assert_array_equal(rec.spectrum("y5").amplitude, amplitude_spectrum(run["y5"], N * 50.0).amplitude)
    assert P.plot_spectrum(rec).axes[0].lines  # a figure draws a record as it draws the TimeResult


# ------------------------------------------------------------------------------------------- cascade rows
def test_cascade_rows_keep_a_failed_speed_as_a_marked_nan_row():
    s = example_sweep(failed_rpm=(3000,))
    rows = s.cascade_rows()
    assert rows.speeds_rpm.tolist() == s.speeds_rpm.tolist() and rows.ok.tolist() == s.ok.tolist()
    assert np.isnan(rows.amplitude[2]).all() and np.isfinite(rows.amplitude[s.ok]).all()
    ok = s.ok
    want = cascade(s.signal("y5")[ok], s.speeds_rpm[ok], s.steps_per_rev, f_max_hz=float(rows.freq_hz[-1]))
    np.testing.assert_array_equal(rows.amplitude[ok], want.amplitude)
    # default top: 1.25 max(fr, fn2) = 1.25 x 105 Hz, the lowest speed's Nyquist (1000 rev/min x 32 / 60 / 2) at most
    assert rows.freq_hz[-1] <= min(1.25 * 105.0, 1000 / 60 * 32 / 2) + 1e-9
    assert rows.n_speeds == 6 and rows.dof == "y5"


def test_cascade_rows_thinning_keeps_the_ends_and_every_failed_row():
    s = example_sweep(speeds_rpm=np.arange(1000, 6001, 500), failed_rpm=(2500, 4500))
    rows = s.cascade_rows(max_lines=4)
    assert int(rows.ok.sum()) == 4
    # the 9 successful speeds, indices round(linspace(0, 8, 4)) = 0, 3, 5, 8: evenly in index, the ends kept
    assert rows.speeds_rpm[rows.ok].tolist() == [1000.0, 3000.0, 4000.0, 6000.0]
    assert rows.speeds_rpm[~rows.ok].tolist() == [2500.0, 4500.0]  # thinning never drops a failure
    assert rows.n_speeds == 11
    with pytest.raises(InputError, match="max_lines") as e:
        s.cascade_rows(max_lines=1)
    one_line(e)
    with pytest.raises(InputError, match="every speed in the range failed") as e:
        s.cascade_rows(speed_range=(2400, 2600))
    one_line(e)


def test_cascade_rows_of_a_computed_cascade():
    s = example_sweep()
    c = s.cascade(f_max_hz=100.0)
    rows = CascadeRows.of_cascade(c, speed_range=(2000, 5000), f_max_hz=80.0, max_lines=3)
    # 4 speeds in range, 3 kept: indices round(0, 1.5, 3) = 0, 2, 3 (numpy rounds half to even)
    assert rows.speeds_rpm.tolist() == [2000.0, 4000.0, 5000.0] and rows.ok.all() and rows.n_speeds == 4
    assert rows.freq_hz[-1] <= 80.0 and rows.amplitude.shape == (3, len(rows.freq_hz))


# ------------------------------------------------------------------------------------------- figure rules
def test_waterfall_cuts_the_synchronous_lines_so_the_whirl_shows():
    s = example_sweep(whip_from_rpm=1e9)  # no whip: the largest non-synchronous content is window leakage only
    s.q[-1] *= 50.0  # one speed's 1x far above the rest
    clipped = P.plot_cascade_waterfall(s).axes[0]
    full = P.plot_cascade_waterfall(s, clip_synchronous=False).axes[0]
    # the 1x line of the last speed (20 um x 50, 0-peak; a grid between bins reads it within Hann's scalloping)
    assert 0.84 * 1000.0 <= full.get_zlim()[1] / 1.05 <= 1000.0 * (1 + 1e-9)
    # no whirl to show: the cut is the floor, a tenth of the largest amplitude (one rule, exact)
    assert clipped.get_zlim()[1] == pytest.approx(0.1 * full.get_zlim()[1], rel=1e-12)
    assert any("synchronous lines cut at" in t.get_text() for t in clipped.texts)
    whip = example_sweep()  # the whip line is 5 times the 1x: nothing to cut
    ax = P.plot_cascade_waterfall(whip).axes[0]
    assert not any("cut at" in t.get_text() for t in ax.texts)


def test_regime_band_legend_names_only_what_is_in_sight():
    from rotorlib.regime_tables import RegimeRow

    rows = [RegimeRow(1000.0, 2000.0, "synchronous", ("period-1",), ("fr",), 3, 500.0),
            RegimeRow(2500.0, 4000.0, "fn1", ("quasi-periodic",), ("fr", "fn1"), 4, 500.0),
            RegimeRow(4500.0, 6000.0, "fn1+fn2", ("quasi-periodic",), ("fr", "fn1", "fn2"), 4, 500.0)]
    ax = P.plot_regime_bands({"a": rows}, speed_range=(1000, 3000)).axes[0]
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["synchronous", "fn1"]
