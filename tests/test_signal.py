"""Tests of rotorlib.signal and rotorlib.peaks against closed forms (window kernels, noise statistics) and a second
method.

Signals are built here at N = 128 samples per revolution over R = 100 revolutions unless stated, so
that fs = N fr, the resolution is fr / R and every harmonic of fr falls on a bin.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from rotorlib.errors import InputError
from rotorlib.peaks import (
    Peak,
    broadband_fraction,
    component_coefficients,
    component_name,
    component_sort_key,
    find_peaks,
    name_peaks,
    named_components,
    observed_modes,
)
from rotorlib.signal import (
    WINDOWS,
    Spectrum,
    amplitude_spectrum,
    cascade,
    peak_to_peak,
    poincare_points,
    poincare_section,
)

N, R = 128, 100


def record(fr: float, revs: int = R) -> np.ndarray:
    """Sample times of ``revs`` revolutions at ``N`` samples per revolution."""
    return np.arange(N * revs) / (N * fr)


def hann_kernel(d: np.ndarray) -> np.ndarray:
    """Continuous Hann main lobe |W(d)| / W(0), d in bins: sinc(d) / (1 - d^2) (Harris 1978)."""
    return np.abs(np.sinc(d) / (1 - d**2))


# ------------------------------------------------------------------------------ amplitude spectrum
@pytest.mark.parametrize("window", sorted(WINDOWS))
def test_on_bin_sinusoid_reads_its_amplitude(window):
    # On a bin a periodic window's DFT is exactly its coherent gain; what is left is FFT round-off
    # (~1e-15 relative for n = 12800), so 1e-12 can only fail if the scaling is wrong.
    fr, A = 50.0, 3.7e-5
    t = record(fr)
    s = amplitude_spectrum(A * np.cos(2 * np.pi * 3 * fr * t + 0.7) + 1e-3, N * fr, window)
    k = 3 * R
    assert s.freq_hz[k] == pytest.approx(3 * fr, rel=1e-15)
    assert s.amplitude[k] == pytest.approx(A, rel=1e-12)
    assert np.argmax(s.amplitude) == k


def test_off_bin_hann_follows_the_kernel_and_the_scalloping_bound():
    # A tone d bins from bin k reads A |W(d)| at k. The continuous Hann kernel differs from the
    # length-n periodic one by O((pi d / n)^2) ~ 1e-8 and the negative-frequency image adds ~K(2000
    # bins) ~ 1e-11, so 1e-6 relative. Worst case d = 1/2: the scalloping bound 0.8488 A (1.42 dB).
    fs, n, A, k = 6400.0, 12800, 2.0, 1000
    t = np.arange(n) / fs
    readings = []
    for d in np.linspace(0.0, 0.5, 11):
        f = (k + d) * fs / n
        s = amplitude_spectrum(A * np.sin(2 * np.pi * f * t), fs)
        assert s.amplitude[k] == pytest.approx(A * hann_kernel(np.array(d)), rel=1e-6)
        readings.append(s.amplitude[k])
    # sinc(1/2) / (3/4) = 8 / (3 pi)
    assert min(readings) == pytest.approx(A * 8 / (3 * np.pi), rel=1e-6)
    assert min(readings) / A > 0.8488


def test_flattop_off_bin_is_within_its_scalloping_loss():
    # scipy's flat-top window's main lobe is flat to 0.0113 dB (1.3e-3): half-way between bins it
    # reads 0.99887 A; 2e-3 relative is that bound plus margin, and a Hann spectrum (15 % low) would
    # fail it.
    fs, n = 6400.0, 12800
    t = np.arange(n) / fs
    for d in (0.0, 0.25, 0.5):
        s = amplitude_spectrum(np.cos(2 * np.pi * (700 + d) * fs / n * t), fs, "flattop")
        assert s.amplitude.max() == pytest.approx(1.0, abs=2e-3)


def test_resolution_and_enbw_closed_forms():
    # Bin spacing fs / n; ENBW of the periodic Hann window is exactly 1.5 bins, of the boxcar 1 bin.
    fs, n = 1000.0, 4000
    x = np.random.default_rng(0).standard_normal(n)
    hann = amplitude_spectrum(x, fs)
    box = amplitude_spectrum(x, fs, "rect")
    assert hann.resolution_hz == fs / n
    assert hann.freq_hz[1] - hann.freq_hz[0] == pytest.approx(fs / n, rel=1e-14)
    assert hann.freq_hz[-1] == fs / 2
    assert hann.enbw_hz == pytest.approx(1.5 * fs / n, rel=1e-12)
    assert box.enbw_hz == pytest.approx(fs / n, rel=1e-12)
    assert hann.window == "hann" and box.window == "boxcar"


def test_white_noise_bins_have_the_enbw_mean_square():
    # White noise of variance s2: E[A_k^2] = 4 s2 enbw_hz / fs (= 2 S enbw with S = 2 s2 / fs one-
    # sided). The mean over ~6400 (pairwise correlated) bins has a relative standard deviation ~1.5
    # %: 6 % is 4 sigma.
    fs, n, s2 = 2000.0, 12800, 0.09
    x = np.sqrt(s2) * np.random.default_rng(42).standard_normal(n)
    s = amplitude_spectrum(x, fs)
    inner = s.amplitude[5:-5] ** 2
    assert inner.mean() == pytest.approx(4 * s2 * s.enbw_hz / fs, rel=0.06)


def test_vectorised_equals_loop():
    # Same FFT per row: the stacked call must give the per-row results to round-off (1e-15 of the
    # maximum).
    x = np.random.default_rng(3).standard_normal((3, 4, 1000))
    s = amplitude_spectrum(x, 500.0)
    assert s.amplitude.shape == (3, 4, 501)
    for i, j in itertools.product(range(3), range(4)):
        one = amplitude_spectrum(x[i, j], 500.0)
        np.testing.assert_allclose(
            s.amplitude[i, j], one.amplitude, rtol=0, atol=1e-15 * one.amplitude.max()
        )
        np.testing.assert_array_equal(s.row((i, j)).amplitude, s.amplitude[i, j])


def test_mean_is_removed():
    # A constant offset leaves nothing: the DC bin of a demeaned record is the windowed residue,
    # ~1e-16.
    s = amplitude_spectrum(np.full(256, 5.0), 100.0)
    assert np.abs(s.amplitude).max() < 1e-13


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        (
            {"x": np.ones(100), "fs": 100.0, "resolution_hz": 0.5},
            r"resolution of 1 Hz.*at least 200",
        ),
        ({"x": np.r_[np.ones(20), np.nan, np.ones(20)], "fs": 100.0}, r"x\[20\] = nan"),
        ({"x": np.ones((2, 30)) * [[1], [np.inf]], "fs": 100.0}, r"x\[\(1, 0\)\] = inf"),
        ({"x": np.ones(4), "fs": 100.0}, r"4 samples.*at least 8"),
        ({"x": np.ones(20), "fs": 0.0}, r"fs = 0.0"),
        ({"x": np.ones(20), "fs": 10.0, "window": "kaiser"}, r"unknown.*hann"),
        ({"x": np.ones(20) * 1j, "fs": 10.0}, r"complex"),
    ],
)
def test_spectrum_input_errors(kwargs, match):
    with pytest.raises(InputError, match=match):
        amplitude_spectrum(**kwargs)


# ----------------------------------------------------------------------------------------- cascade
def test_cascade_equals_spectra_on_native_bins_and_finds_each_fr():
    # At a speed's own bins the chirp-z evaluation is the same DFT: agreement to FFT round-off,
    # 1e-11 of the peak (observed 2e-13) over the whole band, Nyquist bin included, on broadband
    # records. Each speed's synchronous line (on-bin) must read exactly its amplitude there.
    speeds = np.array([1200.0, 2400.0, 3600.0])
    rng = np.random.default_rng(5)
    tau = np.arange(N * R) / N
    sig = np.array([(10 + i) * np.cos(2 * np.pi * tau) for i in range(3)])
    sig += rng.standard_normal(sig.shape)
    _, f, A = cascade(sig, speeds, N)
    res0 = speeds[0] / 60 / R
    assert f[1] == pytest.approx(res0) and f[-1] == pytest.approx(N * speeds[0] / 60 / 2)
    for i, sp in enumerate(speeds):
        native = amplitude_spectrum(sig[i], N * sp / 60)
        step = round(native.resolution_hz / res0)  # 1, 2, 3: native bins are grid points
        k = min(A[i, ::step].size, native.amplitude.size)
        np.testing.assert_allclose(
            A[i, ::step][:k], native.amplitude[:k], rtol=0, atol=1e-11 * native.amplitude.max()
        )
        assert f[np.argmax(A[i])] == pytest.approx(sp / 60)
        assert A[i].max() == pytest.approx(native.amplitude[R], rel=1e-12)


def test_cascade_matches_a_direct_fourier_sum_between_bins():
    # Second method: the windowed DTFT summed directly at off-bin grid frequencies (df = 0.37 Hz
    # does not divide the native 0.4 Hz resolution). Agreement to 1e-11 of the largest value.
    speeds = np.array([2400.0, 3000.0])
    x = np.random.default_rng(9).standard_normal((2, N * 20))
    _, f, A = cascade(x, speeds, N, df_hz=0.37, f_max_hz=300.0)
    w = np.hanning(N * 20 + 1)[:-1]  # periodic Hann
    for i, sp in enumerate(speeds):
        t = np.arange(N * 20) / (N * sp / 60)
        xw = (x[i] - x[i].mean()) * w
        j = np.array([1, 17, 400, f.size - 1])
        direct = 2 * np.abs(np.exp(-2j * np.pi * np.outer(f[j], t)) @ xw) / w.sum()
        np.testing.assert_allclose(A[i, j], direct, rtol=0, atol=1e-11 * A[i].max())


def test_cascade_off_grid_line_stays_within_scalloping():
    # A line between grid points reads between the Hann scalloping bound (0.8488) and 1 on a grid at
    # the native resolution, and closer to 1 on a grid 4 times finer (at most 1/8 bin off: K(1/8) =
    # 0.9745).
    speeds = np.array([3000.0])
    tau = np.arange(N * R) / N
    sig = np.cos(2 * np.pi * 0.4377 * tau)[None, :]
    coarse = cascade(sig, speeds, N).amplitude.max()
    fine = cascade(sig, speeds, N, df_hz=0.125).amplitude.max()
    assert 0.8488 <= coarse <= 1.0
    assert 0.9745 <= fine <= 1.0


def test_cascade_input_errors():
    sig = np.zeros((2, N * 10))
    with pytest.raises(InputError, match="one speed per row"):
        cascade(sig, [1000.0], N)
    with pytest.raises(InputError, match="Nyquist"):
        cascade(sig, [1000.0, 2000.0], N, f_max_hz=2000.0)
    with pytest.raises(InputError, match=r"speeds_rpm\[1\] = -5"):
        cascade(sig, [1000.0, -5.0], N)
    with pytest.raises(InputError, match="samples_per_rev = 3"):
        cascade(sig, [1000.0, 2000.0], 3)


# -------------------------------------------------------------------------------------------- time
# domain
def test_peak_to_peak_and_poincare():
    tau = np.arange(N * 5) / N
    x = 2.0 * np.cos(2 * np.pi * tau) + tau  # a drift of one per revolution
    assert peak_to_peak(np.cos(2 * np.pi * tau)) == pytest.approx(2.0, abs=1e-12)
    np.testing.assert_allclose(poincare_section(x, N), 2.0 + np.arange(5), atol=1e-12)
    np.testing.assert_allclose(
        poincare_section(x, N, offset=N // 2), -2.0 + 0.5 + np.arange(5), atol=1e-12
    )
    stacked = np.stack([x, -x])
    assert poincare_section(stacked, N).shape == (2, 5)
    np.testing.assert_array_equal(peak_to_peak(stacked), [peak_to_peak(x), peak_to_peak(-x)])
    pts = poincare_points(np.cos(2 * np.pi * tau), np.sin(2 * np.pi * tau), N, offset=N // 4)
    assert pts.shape == (5, 2)
    np.testing.assert_allclose(pts, [[0.0, 1.0]] * 5, atol=1e-12)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (
            lambda: poincare_section(np.zeros(100), 3),
            "samples_per_rev = 3: allowed: an integer >= 4",
        ),
        (lambda: poincare_section(np.zeros(100), 8.0), "samples_per_rev = 8.0"),
        (lambda: poincare_section(np.zeros(100), 8, offset=8), "offset = 8"),
        (lambda: poincare_section(np.zeros(5), 8), "5 samples.*at least 8"),
        (lambda: poincare_points(np.zeros(64), np.zeros(32), 8), r"\(64,\) but y has \(32,\)"),
        (lambda: peak_to_peak(np.array([1.0, np.nan])), r"x\[1\] = nan"),
    ],
)
def test_time_domain_input_errors(call, match):
    with pytest.raises(InputError, match=match):
        call()


# ------------------------------------------------------------------------------------------- peaks
@pytest.mark.parametrize("window", ["hann", "blackman", "blackmanharris"])
def test_peak_refinement_is_exact_for_an_isolated_tone(window):
    # Inverting the tabulated main lobe (1/64-bin cubic spline) is exact up to the table's error and
    # the negative-frequency image (~1e-6 bin, 1e-6 of A observed for these windows): 1e-4 bin and
    # 1e-5 of A.
    fr = 60.0
    t = record(fr)
    res = fr / R
    for f in 27.3 + np.linspace(0, 1, 7) * res:
        p = find_peaks(amplitude_spectrum(0.37 * np.cos(2 * np.pi * f * t + 1.1), N * fr, window))
        assert len(p) == 1
        assert abs(p[0].freq_hz - f) < 1e-4 * res
        assert p[0].amplitude == pytest.approx(0.37, rel=1e-5)


def test_pure_noise_gives_no_peak():
    # Rayleigh bins exceed 10 x their local median with probability 2**-100: no peak in any seed,
    # even with no relative threshold. A noise factor of 3 (probability 2**-9 per bin) does find
    # some: the test can fail.
    for seed in range(6):
        x = np.random.default_rng(seed).standard_normal(N * R)
        s = amplitude_spectrum(x, N * 50.0)
        assert find_peaks(s) == []
        assert find_peaks(s, rel_threshold=0.0) == []
        assert named_components(s, 50.0, fn1_hz=28.6, fn2_hz=105.0).peaks == []
        assert len(find_peaks(s, rel_threshold=0.0, noise_factor=3.0)) > 0


def synthetic_whip(fr: float, fn1: float, fn2: float | None = None, revs: int = R) -> np.ndarray:
    t = record(fr, revs)
    x = (
        np.cos(2 * np.pi * fr * t)
        + 0.1 * np.cos(2 * np.pi * 2 * fr * t + 0.4)
        + 0.6 * np.cos(2 * np.pi * fn1 * t + 1.0)
        + 0.05 * np.cos(2 * np.pi * (fr - fn1) * t + 2.0)
    )
    if fn2 is not None:
        x += (
            0.3 * np.cos(2 * np.pi * fn2 * t + 0.3)
            + 0.04 * np.cos(2 * np.pi * (fn1 + fn2) * t)
            + 0.03 * np.cos(2 * np.pi * (fn2 - fn1) * t + 0.2)
        )
    return x


@pytest.mark.parametrize("fn1_hz", [None, 28.6])
def test_naming_fr_2fr_fn1_and_fr_minus_fn1(fn1_hz):
    # fr = 60 Hz, fn1 = 27.3 Hz (off-bin), resolution 0.6 Hz. Observed fn1 to 1e-4 bin (isolated-
    # line refinement, the neighbours being > 5 bins away), names exact.
    fr, fn1 = 60.0, 27.3
    c = named_components(amplitude_spectrum(synthetic_whip(fr, fn1), N * fr), fr, fn1_hz=fn1_hz)
    assert sorted(c.names) == sorted(["fr", "2fr", "fn1", "fr-fn1"])
    assert c.names == ["fr", "fn1", "2fr", "fr-fn1"]  # strongest first
    assert abs(c.fn1_hz - fn1) < 1e-4 * fr / R
    assert c.fn2_hz is None
    for p in c.peaks:
        assert abs(p.freq_hz - p.expected_hz) <= c.tol_hz


def test_naming_with_a_second_mode():
    # Adding fn2 = 103.7 Hz with fn1+fn2 and fn2-fn1: each gets its name, fn2 observed to 1e-3 bin
    # (nearest other line fr + fn1 = 87.3 Hz, 27 bins away).
    fr, fn1, fn2 = 60.0, 27.3, 103.7
    s = amplitude_spectrum(synthetic_whip(fr, fn1, fn2), N * fr)
    c = named_components(s, fr, fn1_hz=28.6, fn2_hz=105.0)
    assert set(c.names) == {"fr", "2fr", "fn1", "fr-fn1", "fn2", "fn1+fn2", "fn2-fn1"}
    assert abs(c.fn2_hz - fn2) < 1e-3 * fr / R
    # without fn2_hz the second mode is not detected, and its lines cannot all be named
    c1 = named_components(s, fr, fn1_hz=28.6)
    assert c1.fn2_hz is None and "fn2" not in c1.names


def test_observed_modes_rejects_combination_tones_in_the_other_band():
    # Whip: fr - fn1 = 102 Hz lies in the fn2 band (105 +- 25 %) and must not be called fn2.
    res = 0.5
    whip = [Peak(130.0, 1.0, 0), Peak(28.0, 2.0, 0), Peak(102.0, 0.3, 0)]
    assert observed_modes(whip, 130.0, 28.6, 105.0, resolution_hz=res) == (28.0, None)
    # Second-mode only: fr - fn2 = 40 Hz lies in the fn1 band (0.5..1.5 x 28.6, <= 0.55 fr) and is
    # not fn1.
    second = [Peak(140.0, 1.0, 0), Peak(100.0, 0.8, 0), Peak(40.0, 0.2, 0)]
    assert observed_modes(second, 140.0, 28.6, 105.0, resolution_hz=res) == (None, 100.0)
    # ... but a genuine fn1 beside it is kept.
    both = [*second, Peak(27.0, 0.1, 0)]
    assert observed_modes(both, 140.0, 28.6, 105.0, resolution_hz=res) == (27.0, 100.0)
    # A subharmonic exactly at 2 fr / 3 is not synchronous; a line at 2 fr is.
    assert observed_modes([Peak(100.0, 1.0, 0)], 50.0, resolution_hz=res) == (None, None)
    # Higher-order tones of the rig's first-mode whip (the sweep at 11,000 and 5,200 rev/min):
    # fr - 3 fn1 (order 4) and 2 fr - 3 fn1 (order 5) fall in the fn2 band and are not fn2.
    for fr, order4 in ((183.33, True), (86.67, False)):
        tone = fr - 3 * 28.43 if order4 else 2 * fr - 3 * 28.43
        whip = [Peak(28.43, 1.0, 0), Peak(fr, 0.2, 0), Peak(tone, 0.14, 0)]
        assert observed_modes(whip, fr, 28.6, 105.0, resolution_hz=1.8) == (28.43, None)


def test_name_rules():
    pk = [Peak(60.0, 1.0, 0), Peak(20.0, 0.5, 0), Peak(40.0, 0.1, 0), Peak(180.0, 0.1, 0)]
    named = name_peaks(pk, 60.0, 20.0, resolution_hz=0.5)
    # fr = 3 fn1 here: 40 Hz is both fr-fn1 and 2fn1; the rule prefers less use of fn1. 180 Hz is
    # 3fr.
    assert [p.name for p in named] == ["fr", "fn1", "fr-fn1", "3fr"]
    # tolerance: one bin
    assert name_peaks([Peak(60.0 + 0.49, 1.0, 0)], 60.0, resolution_hz=0.5)[0].name == "fr"
    assert name_peaks([Peak(60.0 + 0.51, 1.0, 0)], 60.0, resolution_hz=0.5)[0].name is None


def test_component_names_round_trip_and_order():
    for a, b, c in itertools.product(range(-4, 5), repeat=3):
        if a > 0 or b > 0 or c > 0:
            name = component_name(a, b, c)
            assert component_coefficients(name) == (a, b, c)
    assert component_name(1, -1) == "fr-fn1" and component_name(0, 1, 1) == "fn1+fn2"
    assert component_name(1, -2) == "fr-2fn1" and component_name(0, 2) == "2fn1"
    assert component_name(0, -1, 1) == "fn2-fn1" and component_name(2) == "2fr"
    names = ["fr-fn1", "2fr", "fn1", "fr", "fr-3fn1", "2fn1"]
    assert sorted(names, key=component_sort_key) == [
        "fr",
        "fn1",
        "2fr",
        "2fn1",
        "fr-fn1",
        "fr-3fn1",
    ]
    for bad in ("fr+", "fnx", "-fr", "frfn1", "fr-fr", "", "fn1+fr", "1fr", "-fn1+fr"):
        with pytest.raises(InputError, match="not a component name"):
            component_coefficients(bad)


def test_find_peaks_needs_one_spectrum():
    s = amplitude_spectrum(np.zeros((2, 64)) + np.arange(64), 10.0)
    with pytest.raises(InputError, match=r"stack of shape \(2, 33\).*row"):
        find_peaks(s)
    assert isinstance(s.row(0), Spectrum)


# --------------------------------------------------------------------------------------- broadband
def test_broadband_fraction_separates_lines_from_noise():
    # Tones: only Hann leakage beyond +-3 bins remains (~2e-5 of a line's energy): < 1e-4. Noise: no
    # line, 1.
    fr = 50.0
    t = record(fr)
    tones = np.cos(2 * np.pi * fr * t) + 0.3 * np.cos(2 * np.pi * 0.4377 * fr * t)
    assert broadband_fraction(amplitude_spectrum(tones, N * fr)) < 1e-4
    noise = np.random.default_rng(7).standard_normal(N * R)
    assert broadband_fraction(amplitude_spectrum(noise, N * fr)) == 1.0
    # tones + noise with 10 % of the energy: the fraction measures it (within 5 % of 0.1, sampling
    # spread)
    mixed = tones + np.sqrt(0.1 / 0.9 * np.mean(tones**2)) * noise
    assert broadband_fraction(amplitude_spectrum(mixed, N * fr)) == pytest.approx(0.1, rel=0.05)
    assert broadband_fraction(amplitude_spectrum(np.ones(256), 10.0)) == 0.0
