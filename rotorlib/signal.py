"""Signal processing of sampled responses: spectra, cascades, Poincaré sections.

Everything here works on plain numpy arrays with time along the **last axis**; it knows nothing of
rotors. The response of a rotor at one shaft speed is
expected sampled at a constant ``samples_per_rev`` (N) samples per revolution, so ``fs = N * fr``
with ``fr = speed_rpm / 60``, over R whole revolutions, sample 0 at shaft angle 0. Then the bin
spacing is ``fs / (N R) = fr / R`` and every harmonic ``k fr`` falls exactly on bin ``k R``.

Spectra
    :func:`amplitude_spectrum` -- one-sided, mean removed, windowed (Hann by default, periodic),
    scaled by the window's coherent gain so that a sinusoid of amplitude A on a bin reads A.
    :func:`cascade` -- many such spectra on one common frequency grid for waterfall plots.
Time domain
    :func:`peak_to_peak`, :func:`poincare_section`, :func:`poincare_points`, :func:`mask_runs`.

The lines of a spectrum, found and named, are :mod:`rotorlib.peaks`.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np
import scipy.fft as sp_fft
import scipy.signal as sps

from . import checks
from .errors import InputError

__all__ = [
    "WINDOWS",
    "Cascade",
    "Spectrum",
    "amplitude_spectrum",
    "cascade",
    "mask_runs",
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
    N = checks.positive_int(samples_per_rev, where, "samples_per_rev", low=4)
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
    N = checks.positive_int(samples_per_rev, where, "samples_per_rev", low=4)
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
