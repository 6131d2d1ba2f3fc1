"""Signal processing of sampled responses: spectra, cascades, Poincaré sections, named peaks.

Everything here works on plain numpy arrays with time along the **last axis**; it knows nothing of
rotors except the names it gives to spectral lines. The response of a rotor at one shaft speed is
expected sampled at a constant ``samples_per_rev`` (N) samples per revolution, so ``fs = N * fr``
with ``fr = speed_rpm / 60``, over R whole revolutions, sample 0 at shaft angle 0. Then the bin
spacing is ``fs / (N R) = fr / R`` and every harmonic ``k fr`` falls exactly on bin ``k R``.

Spectra
    :func:`amplitude_spectrum` -- one-sided, mean removed, windowed (Hann by default, periodic),
    scaled by the window's coherent gain so that a sinusoid of amplitude A on a bin reads A.
    :func:`cascade` -- many such spectra on one common frequency grid for waterfall plots.
Time domain
    :func:`peak_to_peak`, :func:`poincare_section`, :func:`poincare_points`.
Peaks and their names
    :func:`find_peaks` finds lines that stand out of a local median noise floor and above a fraction
    of the largest line; :func:`observed_modes` picks the observed first/second-mode whirl/whip
    frequencies ``fn1`` and ``fn2``; :func:`name_peaks` names every line as the simplest
    small-integer combination ``a fr + b fn1 + c fn2`` matching it (``"fr"``, ``"2fr"``, ``"fn1"``,
    ``"fr-fn1"``, ``"fn1+fn2"``, ``"fr-2fn1"``, ``"fn2-fn1"``, ...); :func:`named_components` does
    the three in one call. :func:`broadband_fraction` measures how much of a spectrum's energy lies
    outside its sharp lines (used to tell quasi-periodic from chaotic motion in
    :mod:`rotorlib.regimes`).
"""

from __future__ import annotations

import functools
import re
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np
import scipy.fft as sp_fft
import scipy.signal as sps
from scipy.interpolate import CubicSpline
from scipy.ndimage import median_filter

from . import checks
from .errors import InputError

__all__ = [
    "WINDOWS",
    "Cascade",
    "Components",
    "NamedPeak",
    "Peak",
    "Spectrum",
    "amplitude_spectrum",
    "broadband_fraction",
    "cascade",
    "component_coefficients",
    "component_name",
    "component_sort_key",
    "find_peaks",
    "mask_runs",
    "name_peaks",
    "named_components",
    "observed_modes",
    "peak_to_peak",
    "poincare_points",
    "poincare_section",
]

#: Windows accepted by name, with the half-width of their main lobe in bins (a line's energy lies
#: within it).
WINDOWS: dict[str, int] = {
    "hann": 2,
    "hamming": 2,
    "blackman": 3,
    "blackmanharris": 4,
    "flattop": 5,
    "boxcar": 1,
}
_WINDOW_ALIASES = {"hanning": "hann", "rect": "boxcar", "rectangular": "boxcar", "none": "boxcar"}

MIN_SAMPLES = 8  # shortest record a spectrum is computed of: below this a window has no meaning


# -------------------------------------------------------------------------------------- validation
def _window_name(window: str, where: str) -> str:
    if not isinstance(window, str):
        raise InputError(f"{where}: window = {window!r}: allowed: one of {sorted(WINDOWS)}")
    name = _WINDOW_ALIASES.get(window.lower(), window.lower())
    if name not in WINDOWS:
        raise InputError(
            f"{where}: window = {window!r} is unknown: allowed: one of {sorted(WINDOWS)}"
        )
    return name


def _samples(x: object, where: str, name: str = "x", min_samples: int = 1) -> np.ndarray:
    """``x`` as floats, finite, at least ``min_samples`` long along the last axis."""
    if np.iscomplexobj(x):
        raise InputError(f"{where}: {name} is complex: allowed: real samples")
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError(
            f"{where}: {name} is not an array of numbers ({exc}): allowed: real samples"
        ) from None
    if a.ndim == 0:
        raise InputError(
            f"{where}: {name} is a scalar: allowed: an array with time along the last axis"
        )
    if a.shape[-1] < min_samples:
        raise InputError(
            f"{where}: {name} has {a.shape[-1]} samples along its last axis: "
            f"allowed: at least {min_samples}"
        )
    bad = ~np.isfinite(a)
    if bad.any():
        idx = np.unravel_index(int(np.argmax(bad)), a.shape)
        where_idx = idx[0] if a.ndim == 1 else tuple(int(i) for i in idx)
        raise InputError(f"{where}: {name}[{where_idx}] = {a[idx]}: allowed: finite samples only")
    return a


def _samples_per_rev(n: object, where: str) -> int:
    if isinstance(n, bool) or not isinstance(n, int | np.integer) or int(n) < 4:
        raise InputError(f"{where}: samples_per_rev = {n!r}: allowed: an integer >= 4")
    return int(n)


def _offset(offset: object, samples_per_rev: int, where: str) -> int:
    if (
        isinstance(offset, bool)
        or not isinstance(offset, int | np.integer)
        or not 0 <= offset < samples_per_rev
    ):
        raise InputError(
            f"{where}: offset = {offset!r}: allowed: an integer sample index "
            f"0 <= offset < samples_per_rev = {samples_per_rev}"
        )
    return int(offset)


# ----------------------------------------------------------------------------------------- spectra
@dataclass(frozen=True)
class Spectrum:
    """One-sided amplitude spectrum (or a stack of them sharing one frequency axis).

    Attributes
    ----------
    freq_hz : ndarray
        ``(n_bins,)`` bin frequencies ``k * resolution_hz``, ``k = 0 .. n // 2``.
    amplitude : ndarray
        ``(..., n_bins)`` amplitudes in the signal's unit: a sinusoid of amplitude A centred on a
        bin reads A there (off-bin it reads less, down to the window's scalloping bound: 0.8488 A
        for Hann).
    resolution_hz : float
        Bin spacing ``fs / n``.
    window : str
        Window name (see :data:`WINDOWS`).
    enbw_hz : float
        Equivalent noise bandwidth ``fs * sum(w**2) / sum(w)**2`` (Hann: 1.5 bins). With this
        sinusoid scaling, white noise of one-sided power density S (unit**2/Hz) gives bins of mean
        square ``2 S enbw_hz``.
    fs_hz : float
        Sampling frequency.
    n_samples : int
        Record length ``n``.
    """

    freq_hz: np.ndarray
    amplitude: np.ndarray
    resolution_hz: float
    window: str
    enbw_hz: float
    fs_hz: float
    n_samples: int

    def row(self, index: int | tuple[int, ...]) -> Spectrum:
        """The spectrum of one signal of a stack (``amplitude[index]``), as a :class:`Spectrum`."""
        amp = np.asarray(self.amplitude[index])
        if amp.shape != self.freq_hz.shape:
            raise InputError(
                f"Spectrum.row: index {index!r} selects shape {amp.shape}: allowed: an index "
                f"selecting one spectrum of {self.freq_hz.shape[0]} bins from amplitude of shape "
                f"{self.amplitude.shape}"
            )
        return replace(self, amplitude=amp)


@functools.lru_cache(maxsize=32)
def _window(name: str, n: int) -> np.ndarray:
    # periodic ("DFT-even") windows: a harmonic on a bin then has exactly the window's coherent gain
    w = sps.get_window(name, n, fftbins=True)
    w.setflags(write=False)
    return w


def amplitude_spectrum(
    x: np.ndarray, fs: float, window: str = "hann", *, resolution_hz: float | None = None
) -> Spectrum:
    """One-sided amplitude spectrum, mean removed, windowed, coherent-gain corrected.

    ``A_k = c_k |sum_n w_n (x_n - mean x) exp(-2 pi i k n / n_samples)| / sum_n w_n``, with
    ``c_k = 2`` except ``c_k = 1`` at ``k = 0`` and at the Nyquist bin of an even-length record. The
    window is periodic (``scipy.signal.get_window(..., fftbins=True)``), Hann by default: main lobe
    +-2 bins, highest side lobe -31.5 dB, scalloping loss at most 1.42 dB (a sinusoid half-way
    between bins reads 0.8488 A), ENBW 1.5 bins. The resolution (bin spacing) is ``fs / n_samples``.

    Parameters
    ----------
    x : array_like
        Samples along the last axis; leading axes (speeds, channels, ...) are transformed in one
        vectorised call.
    fs : float
        Sampling frequency (Hz, > 0).
    window : str
        One of :data:`WINDOWS` (``"rect"`` is an alias of ``"boxcar"``).
    resolution_hz : float, optional
        Bin spacing the caller needs; raises :class:`~rotorlib.errors.InputError` if the record is
        too short to reach it (``fs / n_samples > resolution_hz``).

    Returns
    -------
    Spectrum

    Examples
    --------
    >>> fs = 128 * 50.0                       # 128 samples per revolution at 3000 rev/min
    >>> t = np.arange(128 * 100) / fs         # 100 revolutions
    >>> s = amplitude_spectrum(0.2 + 3e-5 * np.cos(2 * np.pi * 50.0 * t), fs)
    >>> s.resolution_hz, s.enbw_hz
    (0.5, 0.75)
    >>> k = int(np.argmax(s.amplitude)); float(s.freq_hz[k]), round(float(s.amplitude[k]) * 1e5, 10)
    (50.0, 3.0)
    """
    where = "amplitude_spectrum"
    fs = checks.finite(fs, where, "fs", low=0, low_open=True)
    name = _window_name(window, where)
    a = _samples(x, where, min_samples=MIN_SAMPLES)
    n = a.shape[-1]
    res = fs / n
    if resolution_hz is not None:
        want = checks.finite(resolution_hz, where, "resolution_hz", low=0, low_open=True)
        if res > want * (1 + 1e-12):
            raise InputError(
                f"{where}: {n} samples at fs = {fs:.6g} Hz give a resolution of {res:.6g} Hz, "
                f"coarser than the asked {want:.6g} Hz: "
                f"allowed: at least {int(np.ceil(fs / want - 1e-9))} samples"
            )
    w = _window(name, n)
    gain = float(w.sum())
    X = np.fft.rfft((a - a.mean(axis=-1, keepdims=True)) * w, axis=-1)
    amp = np.abs(X) * (2.0 / gain)
    amp[..., 0] *= 0.5
    if n % 2 == 0:
        amp[..., -1] *= 0.5
    return Spectrum(
        freq_hz=np.arange(n // 2 + 1) * res,
        amplitude=amp,
        resolution_hz=res,
        window=name,
        enbw_hz=float(fs * np.sum(w * w) / gain**2),
        fs_hz=fs,
        n_samples=n,
    )


def _dtft_magnitude(xw: np.ndarray, ratio: np.ndarray, m: int, block: int = 16) -> np.ndarray:
    """``|sum_n xw[i, n] exp(-2 pi i j n ratio[i])|`` for ``j = 0 .. m-1``, each row its own ratio.

    Bluestein's chirp-z algorithm (``j n = (j^2 + n^2 - (j - n)^2) / 2``: a convolution done by
    FFT), batched over blocks of rows. The chirp phase ``pi ratio k^2`` is reduced modulo 2 pi
    before the exponential, which keeps the result at FFT round-off (1e-12 of the peak against a
    direct sum) where ``scipy.signal.czt`` loses 1e-9 to the unreduced phase, and runs ~5 times
    faster.
    """
    rows, n = xw.shape
    L = sp_fft.next_fast_len(n + m - 1)
    k2 = np.arange(max(n, m), dtype=float) ** 2
    out = np.empty((rows, m))
    for s in range(0, rows, block):
        r = ratio[s : s + block, None]
        chirp = np.exp(-1j * np.pi * np.mod(r * k2, 2.0))  # exp(-i pi ratio k^2)
        a = np.zeros((r.shape[0], L), dtype=complex)
        a[:, :n] = xw[s : s + block] * chirp[:, :n]
        b = np.zeros((r.shape[0], L), dtype=complex)
        b[:, :m] = np.conj(chirp[:, :m])
        b[:, L - n + 1 :] = np.conj(chirp[:, 1:n][:, ::-1])
        conv = sp_fft.ifft(sp_fft.fft(a, axis=1) * sp_fft.fft(b, axis=1), axis=1)
        out[s : s + block] = np.abs(conv[:, :m])  # |chirp| = 1: the output chirp drops out
    return out


class Cascade(NamedTuple):
    """Spectra of a speed sweep on one frequency grid: unpacks as ``speeds, freq, amplitude``.

    Attributes
    ----------
    speeds_rpm : ndarray
        ``(n_speeds,)``.
    freq_hz : ndarray
        ``(n_freq,)`` common grid ``0, df, 2 df, ...``.
    amplitude : ndarray
        ``(n_speeds, n_freq)``, same scaling as :func:`amplitude_spectrum`.
    """

    speeds_rpm: np.ndarray
    freq_hz: np.ndarray
    amplitude: np.ndarray


def cascade(
    signals: np.ndarray,
    speeds_rpm: np.ndarray,
    samples_per_rev: int,
    window: str = "hann",
    *,
    df_hz: float | None = None,
    f_max_hz: float | None = None,
) -> Cascade:
    """Amplitude spectra of a speed sweep on one common frequency grid, for waterfall plots.

    With ``fs = N fr`` each speed's native bins ``k fr / R`` differ. Rather than interpolating
    amplitudes between those bins (which clips peaks), each spectrum is **evaluated exactly** on the
    common grid: the discrete-time Fourier transform of the windowed, mean-removed record is
    computed at ``f_j = j df`` by a chirp-z (Bluestein) transform, batched over speeds, and scaled
    as :func:`amplitude_spectrum` (factor 2, except 1 at 0 Hz and at a speed's Nyquist frequency,
    when on the grid). At a speed's own bin frequencies the
    values equal :func:`amplitude_spectrum`'s to round-off; between them they follow the window's
    main lobe, so a line reads between A and the window's scalloping bound (0.8488 A for Hann), the
    closer to A the finer ``df`` is compared with ``fr / R``. The resolution (line width) stays the
    native ``fr / R`` of each speed.

    Parameters
    ----------
    signals : array_like
        ``(n_speeds, n_samples)``, one record per speed, ``samples_per_rev`` samples per revolution.
    speeds_rpm : array_like
        ``(n_speeds,)`` shaft speeds (rev/min, > 0).
    samples_per_rev : int
        N (>= 4).
    window : str
        See :func:`amplitude_spectrum`.
    df_hz : float, optional
        Grid spacing; default the finest native resolution ``min(fr) * N / n_samples``.
    f_max_hz : float, optional
        Top of the grid; default and largest allowed: the lowest speed's Nyquist frequency
        ``N min(fr) / 2``.

    Returns
    -------
    Cascade
        ``(speeds_rpm, freq_hz, amplitude)``.

    Notes
    -----
    On an order axis (frequency / fr) all speeds share the native grid ``k / R``: for an order
    cascade call ``amplitude_spectrum(signals, fs=samples_per_rev)``, whose ``freq_hz`` then reads
    in orders.

    Examples
    --------
    >>> N, R = 128, 100
    >>> speeds = np.array([3000.0, 3600.0])
    >>> tau = np.arange(N * R) / N                                     # time in revolutions
    >>> sig = np.array([1e-5 * np.cos(2 * np.pi * tau) for _ in speeds])  # synchronous response
    >>> s, f, A = cascade(sig, speeds, N)
    >>> A.shape, float(f[1])
    ((2, 6401), 0.5)
    >>> [float(f[np.argmax(a)]) for a in A], [round(float(a.max()) * 1e5, 6) for a in A]
    ([50.0, 60.0], [1.0, 1.0])
    """
    where = "cascade"
    N = _samples_per_rev(samples_per_rev, where)
    name = _window_name(window, where)
    a = _samples(signals, where, "signals", min_samples=max(MIN_SAMPLES, N))
    if a.ndim != 2:
        raise InputError(f"{where}: signals has shape {a.shape}: allowed: (n_speeds, n_samples)")
    sp = _samples(speeds_rpm, where, "speeds_rpm")
    if sp.shape != (a.shape[0],):
        raise InputError(
            f"{where}: speeds_rpm has shape {sp.shape} but signals has {a.shape[0]} rows: "
            "allowed: one speed per row"
        )
    if np.any(sp <= 0):
        i = int(np.argmax(sp <= 0))
        raise InputError(f"{where}: speeds_rpm[{i}] = {sp[i]}: allowed: speeds > 0 rev/min")
    n = a.shape[1]
    fr = sp / 60.0
    fs = N * fr
    nyq = float(fs.min() / 2)
    df = float(fs.min() / n) if df_hz is None else checks.finite(df_hz, where, "df_hz", low=0, low_open=True)
    fmax = nyq if f_max_hz is None else checks.finite(f_max_hz, where, "f_max_hz", low=0, low_open=True)
    if fmax > nyq * (1 + 1e-12):
        raise InputError(
            f"{where}: f_max_hz = {fmax:.6g} Hz is above the lowest speed's Nyquist frequency "
            f"{nyq:.6g} Hz: allowed: f_max_hz <= {nyq:.6g}"
        )
    m = int(np.floor(fmax / df * (1 + 1e-12))) + 1
    w = _window(name, n)
    gain = float(w.sum())
    xw = (a - a.mean(axis=1, keepdims=True)) * w
    amp = _dtft_magnitude(xw, df / fs, m) * (2.0 / gain)
    amp[:, 0] *= 0.5
    # a row's Nyquist frequency on the grid is one-sided, as in amplitude_spectrum
    j_nyq = fs / 2 / df
    on_grid = (
        (np.abs(j_nyq - np.round(j_nyq)) < 1e-9 * j_nyq) & (np.round(j_nyq) < m) & (n % 2 == 0)
    )
    amp[on_grid, np.round(j_nyq[on_grid]).astype(int)] *= 0.5
    return Cascade(sp, np.arange(m) * df, amp)


def peak_to_peak(x: np.ndarray) -> np.ndarray | float:
    """Peak-to-peak value ``max - min`` along the last axis (a float for a 1-D signal).

    Examples
    --------
    >>> peak_to_peak([0.0, 2.0, -1.0])
    3.0
    >>> peak_to_peak(np.array([[0.0, 1.0], [5.0, 2.0]]))
    array([1., 3.])
    """
    a = _samples(x, "peak_to_peak")
    p = np.ptp(a, axis=-1)
    return float(p) if a.ndim == 1 else p


def mask_runs(mask: Sequence[bool] | np.ndarray) -> list[tuple[int, int]]:
    """``(first, last)`` index of each run of consecutive True values of a 1-D mask, in order.

    Examples
    --------
    >>> mask_runs([False, True, True, False, True])
    [(1, 2), (4, 4)]
    >>> mask_runs([])
    []
    """
    m = np.asarray(mask, dtype=bool).ravel()
    edges = np.flatnonzero(np.diff(np.concatenate(([0], m.astype(np.int8), [0]))))
    return [(int(a), int(b) - 1) for a, b in zip(edges[::2], edges[1::2], strict=True)]


def poincare_section(x: np.ndarray, samples_per_rev: int, offset: int = 0) -> np.ndarray:
    """Once-per-revolution samples ``x[..., offset::samples_per_rev]`` (angle ``2 pi offset / N``).

    Sample 0 is taken at shaft angle 0, so ``offset`` picks the angle of the section. A record of R
    whole revolutions gives R points; a trailing partial revolution gives one more when it reaches
    ``offset``.

    Examples
    --------
    >>> poincare_section(np.arange(12.0), 4, offset=1)
    array([1., 5., 9.])
    >>> poincare_section(np.arange(16.0).reshape(2, 8), 4).tolist()
    [[0.0, 4.0], [8.0, 12.0]]
    """
    where = "poincare_section"
    N = _samples_per_rev(samples_per_rev, where)
    off = _offset(offset, N, where)
    a = _samples(x, where, min_samples=N)
    return a[..., off::N]


def poincare_points(
    x: np.ndarray, y: np.ndarray, samples_per_rev: int, offset: int = 0
) -> np.ndarray:
    """Poincaré points of an orbit ``(x, y)``: shape ``(..., R, 2)`` (``(R, 2)`` for 1-D signals).

    Examples
    --------
    >>> tau = np.arange(8 * 3) / 8                    # 3 revolutions, 8 samples each
    >>> poincare_points(np.cos(2 * np.pi * tau), np.sin(2 * np.pi * tau), 8, offset=2).round(12)
    array([[0., 1.],
           [0., 1.],
           [0., 1.]])
    """
    where = "poincare_points"
    ax = _samples(x, where, "x")
    ay = _samples(y, where, "y")
    if ax.shape != ay.shape:
        raise InputError(
            f"{where}: x has shape {ax.shape} but y has {ay.shape}: allowed: equal shapes"
        )
    return np.stack(
        [
            poincare_section(ax, samples_per_rev, offset),
            poincare_section(ay, samples_per_rev, offset),
        ],
        axis=-1,
    )


# ------------------------------------------------------------------------------------------- peaks
@dataclass(frozen=True)
class Peak:
    """A spectral line.

    Attributes
    ----------
    freq_hz, amplitude : float
        Frequency and amplitude refined between bins from the window's own main-lobe shape (exact
        for an isolated sinusoid: see :func:`find_peaks`).
    index : int
        Bin of the local maximum.
    """

    freq_hz: float
    amplitude: float
    index: int


@dataclass(frozen=True)
class NamedPeak:
    """A spectral line and its name.

    Attributes
    ----------
    freq_hz, amplitude : float
        As in :class:`Peak`.
    name : str or None
        ``"fr"``, ``"2fr"``, ``"fn1"``, ``"fr-fn1"``, ... or None when no combination matches.
    coefficients : tuple of int or None
        ``(a, b, c)`` of ``a fr + b fn1 + c fn2``.
    expected_hz : float or None
        ``a fr + b fn1 + c fn2`` with the observed fn1, fn2.
    """

    freq_hz: float
    amplitude: float
    name: str | None
    coefficients: tuple[int, int, int] | None
    expected_hz: float | None


@dataclass(frozen=True)
class Components:
    """Named lines of one spectrum (the result of :func:`named_components`).

    Attributes
    ----------
    peaks : list of NamedPeak
        Strongest first.
    fr_hz : float
    fn1_hz, fn2_hz : float or None
        Observed first/second-mode whirl/whip frequencies (None when not detected).
    tol_hz : float
        Matching tolerance used.
    """

    peaks: list[NamedPeak]
    fr_hz: float
    fn1_hz: float | None
    fn2_hz: float | None
    tol_hz: float

    @property
    def names(self) -> list[str]:
        """Names of the named lines, strongest first."""
        return [p.name for p in self.peaks if p.name is not None]


@functools.lru_cache(maxsize=32)
def _lobe(name: str, n: int) -> tuple[CubicSpline, CubicSpline, float]:
    """Main-lobe magnitude ``K(d)`` (d in bins, ``K(0) = 1``) and the inverse of ``K(1-d) / K(d)``.

    A sinusoid ``d`` bins (``0 <= d <= 1/2``) from bin k reads ``A K(d)`` at k and ``A K(1 - d)`` at
    its nearer neighbour, so the neighbour ratio gives d and then A, whatever the window. ``K`` is
    sampled at 1/64 bin from a zero-padded FFT of the window itself (lengths above 4096 use 4096:
    the kernel has converged to 1e-7).
    """
    m = min(n, 4096)
    w = _window(name, m)
    pad = 64
    K = np.abs(np.fft.fft(w, m * pad)[: pad + 1]) / w.sum()
    d = np.arange(pad + 1) / pad
    half = pad // 2 + 1
    # r(d) = K(1 - d) / K(d) for d = 0 .. 1/2: increasing for every window of WINDOWS
    ratio = K[::-1][:half] / K[:half]
    return CubicSpline(d, K), CubicSpline(ratio, d[:half]), float(ratio[0])


def _local_floor(amp: np.ndarray, halfwidth: int) -> np.ndarray:
    return median_filter(amp, size=2 * halfwidth + 1, mode="nearest", axes=(-1,))


def _local_maxima(amp: np.ndarray) -> np.ndarray:
    """Bins 1 .. n-2 above the left neighbour and not below the right one (a plateau's left end)."""
    k = np.arange(1, amp.shape[-1] - 1)
    return k[(amp[k] > amp[k - 1]) & (amp[k] >= amp[k + 1])]


def find_peaks(
    spectrum: Spectrum,
    rel_threshold: float = 0.01,
    noise_factor: float = 10.0,
    *,
    floor_halfwidth_bins: int = 32,
    f_min_hz: float | None = None,
) -> list[Peak]:
    """Spectral lines of one spectrum, strongest first.

    A local maximum at bin k (0 < k < n_bins - 1) is a line when both

    * ``A_k >= noise_factor * floor_k``, where ``floor_k`` is the median of the amplitudes in the
      ``2 floor_halfwidth_bins + 1`` bins centred on k (a local, median-based noise floor: lines
      occupy a few bins and do not move it, a coloured floor is followed). For Gaussian noise the
      amplitude of a bin is Rayleigh distributed, ``P(A > q median) = 2**(-q**2)``: at q = 10 a
      noise bin passes with probability 1e-30, so noise yields no line;
    * ``A_k >= rel_threshold * max A`` (ignores round-off ripple and the leakage skirts of strong
      lines in clean records).

    Each line's frequency and amplitude are refined from the ratio of the peak bin to its larger
    neighbour, inverted through the window's main-lobe shape ``K(d)``: ``f = (k +- d) resolution``,
    ``A = A_k / K(d)``. For an isolated sinusoid this is exact up to the tabulated kernel and the
    line's own negative-frequency image: ~1e-6 of a bin and of A with Hann, Blackman and
    Blackman-Harris, ~1e-3 with the slowly decaying side lobes of boxcar and Hamming. It is biased
    when another line lies within a few bins, or for lines within a few bins of 0 Hz.

    Parameters
    ----------
    spectrum : Spectrum
        One spectrum (1-D amplitude); take one of a stack with :meth:`Spectrum.row`.
    rel_threshold : float
        Fraction (0 <= . < 1) of the largest amplitude a line must reach.
    noise_factor : float
        Multiple (>= 1) of the local median floor a line must reach.
    floor_halfwidth_bins : int
        Half-width of the median window (>= 2).
    f_min_hz : float, optional
        Ignore lines below this frequency (default: the main-lobe half-width, 2 bins for Hann, where
        the DC residue of the mean removal and slow drift live).

    Returns
    -------
    list of Peak

    Examples
    --------
    >>> fs, n = 6400.0, 12800
    >>> t = np.arange(n) / fs
    >>> x = 1e-5 * np.cos(2 * np.pi * 50 * t) + 2e-6 * np.cos(2 * np.pi * 27.3 * t)
    >>> peaks = find_peaks(amplitude_spectrum(x, fs))
    >>> [(round(p.freq_hz, 6), round(p.amplitude * 1e6, 4)) for p in peaks]
    [(50.0, 10.0), (27.3, 2.0)]
    """
    where = "find_peaks"
    if not isinstance(spectrum, Spectrum):
        raise InputError(
            f"{where}: got {type(spectrum).__name__}: allowed: a Spectrum from amplitude_spectrum"
        )
    amp = np.asarray(spectrum.amplitude)
    if amp.ndim != 1:
        raise InputError(
            f"{where}: spectrum holds a stack of shape {amp.shape}: "
            "allowed: one spectrum (use spectrum.row(i))"
        )
    if not 0 <= rel_threshold < 1:
        raise InputError(
            f"{where}: rel_threshold = {rel_threshold}: allowed: 0 <= rel_threshold < 1"
        )
    if not noise_factor >= 1:
        raise InputError(f"{where}: noise_factor = {noise_factor}: allowed: noise_factor >= 1")
    if (
        isinstance(floor_halfwidth_bins, bool)
        or not isinstance(floor_halfwidth_bins, int | np.integer)
        or (floor_halfwidth_bins < 2)
    ):
        raise InputError(
            f"{where}: floor_halfwidth_bins = {floor_halfwidth_bins!r}: allowed: an integer >= 2"
        )
    res = spectrum.resolution_hz
    lobe = WINDOWS[spectrum.window]
    fmin = lobe * res if f_min_hz is None else float(f_min_hz)
    if amp.size < 3 or not np.any(amp[1:] > 0):
        return []
    floor = _local_floor(amp, int(floor_halfwidth_bins))
    top = float(amp[1:].max())
    k = _local_maxima(amp)
    k = k[(amp[k] >= noise_factor * floor[k]) & (amp[k] >= rel_threshold * top) & (amp[k] > 0)]
    k = k[k * res >= fmin * (1 - 1e-12)]
    K, inverse, r0 = _lobe(spectrum.window, spectrum.n_samples)
    peaks = []
    for i in k:
        side = 1 if amp[i + 1] >= amp[i - 1] else -1
        r = float(np.clip(amp[i + side] / amp[i], r0, 1.0))
        d = float(np.clip(inverse(r), 0.0, 0.5))
        peaks.append(Peak(float((i + side * d) * res), float(amp[i] / K(d)), int(i)))
    peaks.sort(key=lambda p: -p.amplitude)
    return peaks


def broadband_fraction(
    spectrum: Spectrum, noise_factor: float = 10.0, *, floor_halfwidth_bins: int = 32
) -> float:
    """Fraction of a spectrum's energy outside its sharp lines (0: discrete, 1: no line at all).

    Lines are the local maxima standing ``noise_factor`` above the local median floor (as in
    :func:`find_peaks`, with no relative threshold: small lines count as lines). Each line owns the
    bins within the window's main-lobe half-width + 1 of its peak (3 bins for Hann); the energy is
    the sum of squared amplitudes over bins > 0, summed over a stack's leading axes (channels x, y
    of one orbit). For a sum of sinusoids only the leakage beyond the owned bins remains: ~2e-5 for
    Hann, whatever the frequencies; broadband (chaotic, random) records put a sizeable part of their
    energy between lines.

    Examples
    --------
    >>> fs, n = 6400.0, 12800
    >>> t = np.arange(n) / fs
    >>> tones = np.cos(2 * np.pi * 50 * t) + 0.3 * np.cos(2 * np.pi * 21.885 * t)
    >>> broadband_fraction(amplitude_spectrum(tones, fs)) < 1e-4
    True
    >>> noise = np.random.default_rng(0).standard_normal(n)
    >>> broadband_fraction(amplitude_spectrum(noise, fs))
    1.0
    """
    where = "broadband_fraction"
    if not isinstance(spectrum, Spectrum):
        raise InputError(
            f"{where}: got {type(spectrum).__name__}: allowed: a Spectrum from amplitude_spectrum"
        )
    if not noise_factor >= 1:
        raise InputError(f"{where}: noise_factor = {noise_factor}: allowed: noise_factor >= 1")
    amp = np.asarray(spectrum.amplitude)
    power = np.sum(amp.reshape(-1, amp.shape[-1]) ** 2, axis=0)
    total = float(power[1:].sum())
    if total == 0.0:
        return 0.0  # a constant record: no energy anywhere, nothing broadband about it
    a = np.sqrt(power)
    floor = _local_floor(a, int(floor_halfwidth_bins))
    k = _local_maxima(a)
    k = k[(a[k] >= noise_factor * floor[k]) & (a[k] > 1e-12 * a[1:].max())]
    own = WINDOWS[spectrum.window] + 1
    line = np.zeros(a.size, dtype=bool)
    for i in k:
        line[max(i - own, 0) : i + own + 1] = True
    line[0] = True  # the DC bin is not energy of the motion
    return float(power[~line].sum() / total)


# ------------------------------------------------------------------------------------------- names
_BASES = ("fr", "fn1", "fn2")
_TERM = re.compile(r"([+-]?)(\d*)(fr|fn1|fn2)")


def component_name(a: int, b: int = 0, c: int = 0) -> str:
    """Name of ``a fr + b fn1 + c fn2``: positive terms first (order fr, fn1, fn2), then negative.

    Examples
    --------
    >>> component_name(1), component_name(2), component_name(1, -2), component_name(0, -1, 1)
    ('fr', '2fr', 'fr-2fn1', 'fn2-fn1')
    >>> component_name(0, 1, 1), component_name(1, -1, -1)
    ('fn1+fn2', 'fr-fn1-fn2')
    """
    coef = (int(a), int(b), int(c))
    pos = [f"{'' if k == 1 else k}{s}" for k, s in zip(coef, _BASES, strict=True) if k > 0]
    neg = [f"{'' if k == -1 else -k}{s}" for k, s in zip(coef, _BASES, strict=True) if k < 0]
    if not pos:
        raise InputError(
            f"component_name: {coef} has no positive term: allowed: a positive combination"
        )
    return "+".join(pos) + "".join("-" + t for t in neg)


def component_coefficients(name: str) -> tuple[int, int, int]:
    """``(a, b, c)`` of a component name: the inverse of :func:`component_name` (its spelling only).

    Examples
    --------
    >>> [component_coefficients(name) for name in ("fr-2fn1", "fn2-fn1", "3fr")]
    [(1, -2, 0), (0, -1, 1), (3, 0, 0)]
    """
    if not isinstance(name, str):
        raise InputError(f"component_coefficients: {name!r}: allowed: a name such as 'fr-fn1'")
    coef = dict.fromkeys(_BASES, 0)
    pos = 0
    for m in _TERM.finditer(name):
        if m.start() != pos or (pos > 0 and not m.group(1)) or coef[m.group(3)] != 0:
            break
        k = int(m.group(2)) if m.group(2) else 1
        coef[m.group(3)] = -k if m.group(1) == "-" else k
        pos = m.end()
    canonical = pos == len(name) and pos > 0 and any(v > 0 for v in coef.values())
    if canonical:
        canonical = component_name(coef["fr"], coef["fn1"], coef["fn2"]) == name
    if not canonical:
        raise InputError(
            f"component_coefficients: {name!r} is not a component name: allowed: e.g. 'fr-2fn1'"
        )
    return coef["fr"], coef["fn1"], coef["fn2"]


def _complexity(coef: tuple[int, int, int]) -> tuple[int, int, int]:
    a, b, c = coef
    harmonic = b == 0 and c == 0
    # harmonics of fr first (forced, always present), then by total order, then by how much of
    # fn1/fn2 a name uses
    return (0 if harmonic else 1, abs(a) + abs(b) + abs(c), abs(b) + abs(c))


def component_sort_key(name: str) -> tuple[int, ...]:
    """Order of names in tables, paper style: by total order, fewer terms first, fn1 before fn2.

    Examples
    --------
    >>> sorted(["fr-fn1", "2fr", "fn1", "fr", "fn2-fn1", "fr+fn1"], key=component_sort_key)
    ['fr', 'fn1', '2fr', 'fr+fn1', 'fr-fn1', 'fn2-fn1']
    """
    a, b, c = component_coefficients(name)
    terms = (a != 0) + (b != 0) + (c != 0)
    return (abs(a) + abs(b) + abs(c), terms, abs(c), -a, -b, -c)


def _tolerance(resolution_hz: float, tol_bins: float, where: str) -> float:
    res = checks.finite(resolution_hz, where, "resolution_hz", low=0, low_open=True)
    return checks.finite(tol_bins, where, "tol_bins", low=0, low_open=True) * res


def _is_synchronous(f: float, fr: float, tol: float) -> bool:
    """Within ``tol`` of 0 or of an integer multiple of fr."""
    k = round(f / fr)
    return abs(f - k * fr) <= tol


def observed_modes(
    peaks: list[Peak],
    fr: float,
    fn1_ref: float | None = None,
    fn2_ref: float | None = None,
    *,
    resolution_hz: float,
    tol_bins: float = 1.0,
    sub_max_ratio: float = 0.55,
    fn1_band: tuple[float, float] = (0.5, 1.5),
    fn2_band: tuple[float, float] = (0.75, 1.25),
    explain_order: int = 5,
) -> tuple[float | None, float | None]:
    """Observed first- and second-mode whirl/whip frequencies ``(fn1, fn2)`` among spectral lines.

    Candidates are the **non-synchronous** lines: farther than ``tol = tol_bins * resolution_hz``
    from 0 and from every multiple of fr.

    * fn1 band: ``0 < f <= sub_max_ratio * fr`` (whirl runs at 0.42-0.5 fr, whip at fn1 < fr / 2
      since it starts at twice the first critical speed), intersected, when ``fn1_ref`` is given,
      with ``fn1_band[0] fn1_ref <= f <= fn1_band[1] fn1_ref`` (wide: the oil film shifts the
      observed frequency, and whirl below the whip threshold runs well under fn1).
    * fn2 band (only when ``fn2_ref`` is given; without it fn2 is never detected):
      ``fn2_band[0] fn2_ref <= f <= fn2_band[1] fn2_ref``.

    The strongest candidate of either band is taken first (the *primary* mode); the other mode is
    then the strongest candidate of its band that is **not** within tol of ``a fr + k primary`` (``k
    != 0``, ``|a| + |k| <= explain_order``): in a whip regime combination tones fall in the fn2 band
    (the rig's first-mode whip puts ``fr - 3 fn1``, order 4, and ``2 fr - 3 fn1``, order 5, there, at up
    to 14 % of the whip amplitude; the paper's Table 5 lists ``fr - 3 fn1``), and ``fr - fn2`` in the
    fn1 band in a second-mode one; they must not be taken for the other mode. A line lying in both
    bands belongs to the one whose reference is relatively closer.

    Parameters
    ----------
    peaks : list of Peak
    fr : float
        Rotating frequency (Hz).
    fn1_ref, fn2_ref : float, optional
        Reference natural frequencies (Hz), e.g. from :func:`rotorlib.modal`.
    resolution_hz : float
        Bin spacing of the spectrum the peaks come from.
    tol_bins, sub_max_ratio, fn1_band, fn2_band, explain_order
        As above.

    Returns
    -------
    (fn1, fn2) : float or None each

    Examples
    --------
    >>> pk = [Peak(50.0, 1.0, 100), Peak(27.3, 0.5, 55), Peak(22.7, 0.1, 45), Peak(100.0, 0.2, 200)]
    >>> observed_modes(pk, 50.0, fn1_ref=28.6, resolution_hz=0.5)
    (27.3, None)
    >>> observed_modes(pk, 50.0, fn1_ref=28.6, fn2_ref=105.0, resolution_hz=0.5)  # 100 Hz is 2 fr
    (27.3, None)
    """
    where = "observed_modes"
    fr = checks.finite(fr, where, "fr", low=0, low_open=True)
    tol = _tolerance(resolution_hz, tol_bins, where)
    fn1_ref = None if fn1_ref is None else checks.finite(fn1_ref, where, "fn1_ref", low=0, low_open=True)
    fn2_ref = None if fn2_ref is None else checks.finite(fn2_ref, where, "fn2_ref", low=0, low_open=True)
    for name, band in (("fn1_band", fn1_band), ("fn2_band", fn2_band)):
        if len(band) != 2 or not 0 < band[0] < band[1]:
            raise InputError(
                f"{where}: {name} = {band!r}: allowed: (low, high) factors with 0 < low < high"
            )
    cand = [p for p in peaks if p.freq_hz > tol and not _is_synchronous(p.freq_hz, fr, tol)]

    def band1(f: float) -> bool:
        ok = f <= sub_max_ratio * fr
        if fn1_ref is not None:
            ok = ok and fn1_band[0] * fn1_ref <= f <= fn1_band[1] * fn1_ref
        return ok

    def band2(f: float) -> bool:
        return fn2_ref is not None and fn2_band[0] * fn2_ref <= f <= fn2_band[1] * fn2_ref

    def mode_of(f: float) -> int:
        b1, b2 = band1(f), band2(f)
        if b1 and b2:
            assert fn2_ref is not None
            if fn1_ref is None or abs(np.log(f / fn1_ref)) <= abs(np.log(f / fn2_ref)):
                return 1
            return 2
        return 1 if b1 else 2 if b2 else 0

    tagged = [(p, mode_of(p.freq_hz)) for p in cand]
    tagged = [(p, m) for p, m in tagged if m]
    if not tagged:
        return None, None
    primary, pm = max(tagged, key=lambda t: t[0].amplitude)
    f0 = primary.freq_hz

    def explained(f: float) -> bool:
        for k in range(-explain_order, explain_order + 1):
            if k == 0:
                continue
            for a in range(-(explain_order - abs(k)), explain_order - abs(k) + 1):
                if abs(f - (a * fr + k * f0)) <= tol:
                    return True
        return False

    others = [p for p, m in tagged if m != pm and not explained(p.freq_hz)]
    other = max(others, key=lambda p: p.amplitude).freq_hz if others else None
    return (f0, other) if pm == 1 else (other, f0)


def _combinations(
    max_order: int, max_harmonic: int, use1: bool, use2: bool
) -> list[tuple[int, int, int]]:
    combos = [(a, 0, 0) for a in range(1, max_harmonic + 1)]
    rb = range(-max_order, max_order + 1) if use1 else range(1)
    rc = range(-max_order, max_order + 1) if use2 else range(1)
    for b in rb:
        for c in rc:
            if b == 0 and c == 0:
                continue
            left = max_order - abs(b) - abs(c)
            combos.extend((a, b, c) for a in range(-left, left + 1))
    combos.sort(key=_complexity)
    return combos


def name_peaks(
    peaks: list[Peak],
    fr: float,
    fn1: float | None = None,
    fn2: float | None = None,
    *,
    resolution_hz: float,
    tol_bins: float = 1.0,
    max_order: int = 4,
    max_harmonic: int = 10,
) -> list[NamedPeak]:
    """Name each line as the simplest combination ``a fr + b fn1 + c fn2`` within tolerance.

    Allowed combinations: harmonics ``a fr`` (``1 <= a <= max_harmonic``) and combinations involving
    fn1 and/or fn2 with ``|a| + |b| + |c| <= max_order`` and a positive frequency. A line matches a
    combination when ``|f - (a fr + b fn1 + c fn2)| <= tol_bins * resolution_hz``: one bin by
    default, half the Hann main lobe (lines closer than that are not resolved anyway), well above
    the refinement error of isolated lines (~1e-6 bin, :func:`find_peaks`) even multiplied by ``|b|
    + |c| <= 4``. Among matches the simplest wins: harmonics of fr first, then smaller ``|a| + |b| +
    |c|``, then less use of fn1/fn2 (``fr-fn1`` before ``2fn1`` when ``fr = 3 fn1``), then the
    closest. Lines are named strongest first and a name is given once: a weaker line matching only
    taken names gets its next match, or None.

    Parameters
    ----------
    peaks : list of Peak
    fr : float
        Rotating frequency (Hz).
    fn1, fn2 : float, optional
        Observed mode frequencies (Hz), e.g. from :func:`observed_modes`; combinations use only the
        given ones.
    resolution_hz : float
        Bin spacing of the spectrum.
    tol_bins, max_order, max_harmonic
        As above.

    Returns
    -------
    list of NamedPeak
        In the order of ``peaks``.

    Examples
    --------
    >>> freqs, amps = [60.0, 27.3, 32.7, 120.0, 41.0], [1.0, 0.4, 0.1, 0.05, 0.01]
    >>> pk = [Peak(f, a, 0) for f, a in zip(freqs, amps)]
    >>> [p.name for p in name_peaks(pk, 60.0, 27.3, resolution_hz=0.6)]
    ['fr', 'fn1', 'fr-fn1', '2fr', None]
    """
    where = "name_peaks"
    fr = checks.finite(fr, where, "fr", low=0, low_open=True)
    tol = _tolerance(resolution_hz, tol_bins, where)
    if isinstance(max_order, bool) or not isinstance(max_order, int | np.integer) or max_order < 1:
        raise InputError(f"{where}: max_order = {max_order!r}: allowed: an integer >= 1")
    if (
        isinstance(max_harmonic, bool)
        or not isinstance(max_harmonic, int | np.integer)
        or max_harmonic < 1
    ):
        raise InputError(f"{where}: max_harmonic = {max_harmonic!r}: allowed: an integer >= 1")
    f1 = None if fn1 is None else checks.finite(fn1, where, "fn1", low=0, low_open=True)
    f2 = None if fn2 is None else checks.finite(fn2, where, "fn2", low=0, low_open=True)
    combos = _combinations(int(max_order), int(max_harmonic), f1 is not None, f2 is not None)
    coef = np.array(combos, dtype=float)
    freq = coef @ np.array([fr, f1 or 0.0, f2 or 0.0])
    keys = [_complexity(c) for c in combos]
    taken: set[int] = set()
    named: dict[int, NamedPeak] = {}
    for i in sorted(range(len(peaks)), key=lambda j: -peaks[j].amplitude):
        p = peaks[i]
        dist = np.abs(freq - p.freq_hz)
        match = [j for j in np.flatnonzero((dist <= tol) & (freq > 0)) if j not in taken]
        if match:
            j = min(match, key=lambda j: (keys[j], dist[j]))
            taken.add(j)
            named[i] = NamedPeak(
                p.freq_hz, p.amplitude, component_name(*combos[j]), combos[j], float(freq[j])
            )
        else:
            named[i] = NamedPeak(p.freq_hz, p.amplitude, None, None, None)
    return [named[i] for i in range(len(peaks))]


def named_components(
    spectrum: Spectrum,
    fr: float,
    fn1_ref: float | None = None,
    fn2_ref: float | None = None,
    *,
    rel_threshold: float = 0.01,
    noise_factor: float = 10.0,
    tol_bins: float = 1.0,
    max_order: int = 4,
    max_harmonic: int = 10,
) -> Components:
    """Find, attribute and name the lines of one spectrum.

    :func:`find_peaks`, :func:`observed_modes` and :func:`name_peaks` in a row (see them for the
    rules and thresholds).

    Examples
    --------
    >>> fr, fn1, fs = 60.0, 27.3, 128 * 60.0
    >>> t = np.arange(128 * 100) / fs
    >>> x = (np.cos(2*np.pi*fr*t) + 0.1*np.cos(4*np.pi*fr*t) + 0.5*np.cos(2*np.pi*fn1*t)
    ...      + 0.05*np.cos(2*np.pi*(fr - fn1)*t))
    >>> c = named_components(amplitude_spectrum(x, fs), fr, fn1_ref=28.6)
    >>> c.names, round(c.fn1_hz, 6)
    (['fr', 'fn1', '2fr', 'fr-fn1'], 27.3)
    """
    peaks = find_peaks(spectrum, rel_threshold, noise_factor)
    res = spectrum.resolution_hz
    fn1, fn2 = observed_modes(peaks, fr, fn1_ref, fn2_ref, resolution_hz=res, tol_bins=tol_bins)
    named = name_peaks(
        peaks,
        fr,
        fn1,
        fn2,
        resolution_hz=res,
        tol_bins=tol_bins,
        max_order=max_order,
        max_harmonic=max_harmonic,
    )
    return Components(named, float(fr), fn1, fn2, tol_bins * res)
