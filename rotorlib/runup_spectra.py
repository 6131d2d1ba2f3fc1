"""Signal analysis of a run-up or run-down: short-time spectra along the speed profile, whip onset and offset.

:func:`spectrogram` cuts a recorded signal into overlapping windows and takes the amplitude spectrum of each
(:func:`rotorlib.signal.amplitude_spectrum`), each window with its mean speed and direction from the
:class:`~rotorlib.speed_profile.SpeedProfile`; :func:`whip_speeds` tracks the largest subsynchronous line near the
first natural frequency and reports where it rises above a threshold on the way up and falls below it on the way
down. :meth:`rotorlib.runup.RunResult.spectrogram` applies the first to a run of :mod:`rotorlib.runup`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import checks
from .errors import InputError
from .signal import amplitude_spectrum, mask_runs
from .speed_profile import RPM, SpeedProfile
from .units import rpm_to_hz

__all__ = ["Spectrogram", "WhipSpeeds", "spectrogram", "whip_speeds"]


@dataclass(frozen=True)
class Spectrogram:
    """Short-time amplitude spectra along a transient (a cascade against time and speed).

    Attributes
    ----------
    t_s : ndarray
        ``(n_windows,)`` centre of each window (s).
    speed_rpm : ndarray
        Mean speed over each window (shaft angle swept over its duration).
    speed_span_rpm : ndarray
        Speed change across each window (signed): the smear of lines that follow the speed.
    direction : ndarray of int
        +1 while the speed rises (window centre), -1 while it falls, 0 where it is held.
    freq_hz : ndarray
        ``(n_freq,)``.
    amplitude : ndarray
        ``(n_windows, n_freq)`` in the signal's unit (:func:`rotorlib.signal.amplitude_spectrum` scaling).
    window_s, hop_s, resolution_hz : float
    """

    t_s: np.ndarray
    speed_rpm: np.ndarray
    speed_span_rpm: np.ndarray
    direction: np.ndarray
    freq_hz: np.ndarray
    amplitude: np.ndarray
    window_s: float
    hop_s: float
    resolution_hz: float


def spectrogram(x: np.ndarray, fs: float, profile: SpeedProfile, window_s: float = 1.0, hop_s: float | None = None,
                window: str = "hann") -> Spectrogram:
    """Amplitude spectra of overlapping windows of ``x`` (sampled at ``fs`` from t = 0 along ``profile``).

    Each window of ``round(window_s fs)`` samples, every ``round(hop_s fs)`` (default a quarter window), goes
    through :func:`rotorlib.signal.amplitude_spectrum` (mean removed, Hann by default): resolution
    ``1 / window_s``. Speeds and directions come from the profile.

    Examples
    --------
    >>> p = SpeedProfile.ramp(3000, 6000, 300)                # 10 s
    >>> t = np.arange(10_001) / 1000.0
    >>> sg = spectrogram(1e-5 * np.cos(2 * np.pi * 28.0 * t), 1000.0, p, window_s=1.0)
    >>> sg.amplitude.shape, sg.resolution_hz, float(sg.freq_hz[np.argmax(sg.amplitude[0])])
    ((37, 501), 1.0, 28.0)
    >>> round(float(sg.speed_rpm[0]), 6), int(sg.direction[0])      # over the samples at 0 .. 0.999 s
    (3149.85, 1)
    """
    x = checks.real_array(x, "spectrogram", "x")
    if x.ndim != 1:
        raise InputError(f"spectrogram: x of shape {x.shape}: allowed: one 1-D record")
    fs = checks.finite(fs, "spectrogram", "fs", low=0, low_open=True, allowed="a sample rate > 0 Hz")
    if not isinstance(profile, SpeedProfile):
        raise InputError(f"spectrogram: profile = {profile!r:.60}: allowed: the SpeedProfile of the record")
    window_s = checks.finite(window_s, "spectrogram", "window_s", low=0, low_open=True)
    if hop_s is not None:
        hop_s = checks.finite(hop_s, "spectrogram", "hop_s", low=0, low_open=True)
    nw = round(window_s * fs)
    hop = round((hop_s if hop_s is not None else window_s / 4) * fs)
    if nw < 8 or hop < 1 or x.ndim != 1 or x.size < nw:
        raise InputError(f"spectrogram: window {window_s!r} s, hop {hop_s!r} s at {fs:g} Hz on {x.size} samples: "
                         "allowed: a window of >= 8 samples, no longer than the record, a hop >= 1 sample")
    starts = np.arange(0, x.size - nw + 1, hop)
    view = np.lib.stride_tricks.sliding_window_view(x, nw)[starts]
    amps = []
    spec = None
    for k in range(0, len(starts), 256):  # chunks keep the windowed copies small
        spec = amplitude_spectrum(view[k : k + 256], fs, window)
        amps.append(spec.amplitude)
    t0 = starts / fs
    t1 = (starts + nw - 1) / fs
    dth = profile.angle(t1) - profile.angle(t0)
    speed = dth / (t1 - t0) / RPM
    span = profile.speed_rpm(t1) - profile.speed_rpm(t0)
    mid = 0.5 * (t0 + t1)
    direction = np.sign(np.round(profile.acceleration_rpm_s(mid), 12)).astype(int)
    return Spectrogram(mid, speed, span, direction, spec.freq_hz, np.concatenate(amps), nw / fs, hop / fs,
                       spec.resolution_hz)


@dataclass(frozen=True)
class WhipSpeeds:
    """Whip onset on a run-up and its disappearance on the run-down, from a spectrogram.

    Attributes
    ----------
    onset_rpm : float or None
        Run-up: the speed above which the subsynchronous line stays above the threshold up to the top speed (the
        start of the last run of whipping windows of the run-up, interpolated between windows in log amplitude);
        None if the rotor does not whip at the top.
    offset_rpm : float or None
        Run-down: the speed below which it has fallen under the threshold (end of the first run of whipping windows,
        interpolated likewise); None if it still whips at the end (or never whips on the way down).
    hysteresis_rpm : float or None
        ``onset_rpm - offset_rpm`` where both exist.
    threshold : float
        Amplitude (the signal's unit) a window's subsynchronous line must reach to count as whip.
    band_hz : tuple of float
        Frequency band searched for the line.
    sub_amplitude, sub_hz : ndarray
        ``(n_windows,)`` amplitude and frequency of the largest line in the band below the running speed.
    whipping : ndarray of bool
    intervals_up, intervals_down : tuple of (float, float)
        Every run of whipping windows on the way up (down), as (speed where it starts, speed where it ends),
        interpolated like the onset; an end at the first or last window is that window's speed. Earlier whirl or
        islands of whip show here besides the onset and offset.
    """

    onset_rpm: float | None
    offset_rpm: float | None
    hysteresis_rpm: float | None
    threshold: float
    band_hz: tuple[float, float]
    sub_amplitude: np.ndarray
    sub_hz: np.ndarray
    whipping: np.ndarray
    intervals_up: tuple[tuple[float, float], ...] = ()
    intervals_down: tuple[tuple[float, float], ...] = ()


def _runs(idx: np.ndarray, whip: np.ndarray, speed: np.ndarray, amp: np.ndarray, thr: float):
    """(start, end) speeds of each run of whipping windows among ``idx`` (in time order)."""
    out = []
    for i, j in mask_runs(whip[idx]):
        a = float(speed[idx[i]]) if i == 0 else _crossing(speed, amp, thr, idx[i - 1], idx[i])
        b = float(speed[idx[j]]) if j == idx.size - 1 else _crossing(speed, amp, thr, idx[j + 1], idx[j])
        out.append((a, b))
    return tuple(out)


def _crossing(speed: np.ndarray, amp: np.ndarray, thr: float, i_below: int, i_above: int) -> float:
    """Speed where log amplitude crosses log threshold between two neighbouring windows (linear in between)."""
    a, b = math.log(max(amp[i_below], 1e-300)), math.log(amp[i_above])
    w = (math.log(thr) - a) / (b - a) if b != a else 1.0
    return float(speed[i_below] + min(max(w, 0.0), 1.0) * (speed[i_above] - speed[i_below]))


def whip_speeds(spec: Spectrogram, fn1_hz: float, threshold: float, band: tuple[float, float] = (0.6, 1.4),
                sync_margin_bins: float = 3.0) -> WhipSpeeds:
    """Whip onset (run-up), offset (run-down) and the hysteresis between, from the subsynchronous line near fn1.

    In each window the largest amplitude is taken over the bins with ``band[0] fn1 <= f <= band[1] fn1`` that lie
    below the running frequency by more than ``sync_margin_bins`` bins plus the window's speed smear (so that the
    synchronous line and its window lobe, near the first critical speed, are not taken for whip). A window whips if
    that amplitude reaches ``threshold``. The run-up's onset is the start of its last whipping run if that run
    reaches the top (the end of the run-up); the run-down's offset the end of its first whipping run if that run
    starts at the top. Both are interpolated between the two windows around the crossing, in log amplitude (the
    whip grows and decays exponentially). Earlier whirl (e.g. the half-speed whirl near 2 fn1) is a separate run and
    is not taken for the whip.

    Examples
    --------
    A line at fn1 = 28 Hz of amplitude 1 between 4,500 and 5,500 rev/min on the way up and down to 4,000 on the
    way down, nothing elsewhere:

    >>> p = SpeedProfile.up_down(3000, 6000, 100)
    >>> fs = 500.0
    >>> t = np.arange(int(60 * fs) + 1) / fs
    >>> s = p.speed_rpm(t)
    >>> on = np.where(np.gradient(s) > 0, s >= 4500, s >= 4000)
    >>> sg = spectrogram(np.where(on, 1.0, 1e-4) * np.cos(2 * np.pi * 28.0 * t), fs, p, window_s=1.0, hop_s=0.5)
    >>> w = whip_speeds(sg, 28.0, threshold=0.1)
    >>> round(w.onset_rpm, -2), round(w.offset_rpm, -2), round(w.hysteresis_rpm, -2)   # within a window (100)
    (4500.0, 4000.0, 500.0)
    """
    if not isinstance(spec, Spectrogram):
        raise InputError(f"whip_speeds: spec = {spec!r:.60}: allowed: a Spectrogram (runup_spectra.spectrogram)")
    fn1_hz = checks.finite(fn1_hz, "whip_speeds", "fn1_hz", low=0, low_open=True)
    threshold = checks.finite(threshold, "whip_speeds", "threshold", low=0, low_open=True)
    band = checks.pair(band, "whip_speeds", "band", increasing=True, low=0)
    sync_margin_bins = checks.finite(sync_margin_bins, "whip_speeds", "sync_margin_bins", low=0)
    f = spec.freq_hz
    fr = rpm_to_hz(spec.speed_rpm)
    margin = sync_margin_bins * spec.resolution_hz + rpm_to_hz(np.abs(spec.speed_span_rpm))
    inband = (f[None, :] >= band[0] * fn1_hz) & (f[None, :] <= band[1] * fn1_hz)
    ok = inband & (f[None, :] < (fr - margin)[:, None])
    amp = np.where(ok, spec.amplitude, 0.0)
    k = np.argmax(amp, axis=1)
    sub = amp[np.arange(len(k)), k]
    sub_hz = np.where(sub > 0, f[k], np.nan)
    whip = sub >= threshold
    speed = spec.speed_rpm

    onset = None
    up = np.flatnonzero(spec.direction > 0)
    if up.size and whip[up[-1]]:
        i = up.size - 1
        while i > 0 and whip[up[i - 1]]:
            i -= 1
        onset = float(speed[up[0]]) if i == 0 else _crossing(speed, sub, threshold, up[i - 1], up[i])
    offset = None
    down = np.flatnonzero(spec.direction < 0)
    if down.size and whip[down[0]]:
        i = 0
        while i + 1 < down.size and whip[down[i + 1]]:
            i += 1
        if i + 1 < down.size:
            offset = _crossing(speed, sub, threshold, down[i + 1], down[i])
    hyst = onset - offset if onset is not None and offset is not None else None
    return WhipSpeeds(onset, offset, hyst, float(threshold), (band[0] * fn1_hz, band[1] * fn1_hz), sub, sub_hz, whip,
                      _runs(up, whip, speed, sub, threshold), _runs(down, whip, speed, sub, threshold))
