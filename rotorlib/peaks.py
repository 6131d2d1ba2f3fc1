"""The lines of a spectrum: found, attributed to the first and second modes, and named.

:func:`find_peaks` finds lines that stand out of a local median noise floor and above a fraction
of the largest line; :func:`observed_modes` picks the observed first/second-mode whirl/whip
frequencies ``fn1`` and ``fn2``; :func:`name_peaks` names every line as the simplest
small-integer combination ``a fr + b fn1 + c fn2`` matching it (``"fr"``, ``"2fr"``, ``"fn1"``,
``"fr-fn1"``, ``"fn1+fn2"``, ``"fr-2fn1"``, ``"fn2-fn1"``, ...); :func:`named_components` does
the three in one call. :func:`broadband_fraction` measures how much of a spectrum's energy lies
outside its sharp lines (used to tell quasi-periodic from chaotic motion in
:mod:`rotorlib.regimes`). Spectra come from :func:`rotorlib.signal.amplitude_spectrum`.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.ndimage import median_filter

from . import checks
from .errors import InputError
from .signal import WINDOWS, Spectrum, _window

__all__ = [
    "Components",
    "NamedPeak",
    "Peak",
    "broadband_fraction",
    "component_coefficients",
    "component_name",
    "component_sort_key",
    "find_peaks",
    "name_peaks",
    "named_components",
    "observed_modes",
]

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
    >>> from rotorlib.signal import amplitude_spectrum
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
    floor_halfwidth_bins = checks.positive_int(floor_halfwidth_bins, where, "floor_halfwidth_bins", low=2)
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
    >>> from rotorlib.signal import amplitude_spectrum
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


def _non_synchronous(peaks: list, fr: float, tol: float) -> list:
    """The lines farther than ``tol`` from 0 and from every multiple of fr."""
    return [p for p in peaks if p.freq_hz > tol and abs(p.freq_hz - round(p.freq_hz / fr) * fr) > tol]


def _explained(f: float, f0: float, fr: float, tol: float, order: int) -> bool:
    """Whether ``f`` is within ``tol`` of a combination ``a fr + k f0`` (``k != 0``, ``|a| + |k| <= order``)."""
    return any(abs(f - (a * fr + k * f0)) <= tol for k in range(-order, order + 1) if k
               for a in range(-(order - abs(k)), order - abs(k) + 1))


def observed_modes(
    peaks: list[Peak],
    fr: float,
    fn1_hz: float | None = None,
    fn2_hz: float | None = None,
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
      since it starts at twice the first critical speed), intersected, when ``fn1_hz`` is given,
      with ``fn1_band[0] fn1_hz <= f <= fn1_band[1] fn1_hz`` (wide: the oil film shifts the
      observed frequency, and whirl below the whip threshold runs well under fn1).
    * fn2 band (only when ``fn2_hz`` is given; without it fn2 is never detected):
      ``fn2_band[0] fn2_hz <= f <= fn2_band[1] fn2_hz``.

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
    fn1_hz, fn2_hz : float, optional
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
    >>> observed_modes(pk, 50.0, fn1_hz=28.6, resolution_hz=0.5)
    (27.3, None)
    >>> observed_modes(pk, 50.0, fn1_hz=28.6, fn2_hz=105.0, resolution_hz=0.5)  # 100 Hz is 2 fr
    (27.3, None)
    """
    where = "observed_modes"
    fr = checks.finite(fr, where, "fr", low=0, low_open=True)
    tol = _tolerance(resolution_hz, tol_bins, where)
    ref1 = None if fn1_hz is None else checks.finite(fn1_hz, where, "fn1_hz", low=0, low_open=True)
    ref2 = None if fn2_hz is None else checks.finite(fn2_hz, where, "fn2_hz", low=0, low_open=True)
    for name, band in (("fn1_band", fn1_band), ("fn2_band", fn2_band)):
        if len(band) != 2 or not 0 < band[0] < band[1]:
            raise InputError(
                f"{where}: {name} = {band!r}: allowed: (low, high) factors with 0 < low < high"
            )
    cand = _non_synchronous(peaks, fr, tol)

    def band1(f: float) -> bool:
        ok = f <= sub_max_ratio * fr
        if ref1 is not None:
            ok = ok and fn1_band[0] * ref1 <= f <= fn1_band[1] * ref1
        return ok

    def band2(f: float) -> bool:
        return ref2 is not None and fn2_band[0] * ref2 <= f <= fn2_band[1] * ref2

    def mode_of(f: float) -> int:
        b1, b2 = band1(f), band2(f)
        if b1 and b2:
            assert ref2 is not None
            if ref1 is None or abs(np.log(f / ref1)) <= abs(np.log(f / ref2)):
                return 1
            return 2
        return 1 if b1 else 2 if b2 else 0

    tagged = [(p, mode_of(p.freq_hz)) for p in cand]
    tagged = [(p, m) for p, m in tagged if m]
    if not tagged:
        return None, None
    primary, pm = max(tagged, key=lambda t: t[0].amplitude)
    f0 = primary.freq_hz

    others = [p for p, m in tagged if m != pm and not _explained(p.freq_hz, f0, fr, tol, explain_order)]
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
    max_order = checks.positive_int(max_order, where, "max_order")
    max_harmonic = checks.positive_int(max_harmonic, where, "max_harmonic")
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
    fn1_hz: float | None = None,
    fn2_hz: float | None = None,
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
    >>> from rotorlib.signal import amplitude_spectrum
    >>> c = named_components(amplitude_spectrum(x, fs), fr, fn1_hz=28.6)
    >>> c.names, round(c.fn1_hz, 6)
    (['fr', 'fn1', '2fr', 'fr-fn1'], 27.3)
    """
    peaks = find_peaks(spectrum, rel_threshold, noise_factor)
    res = spectrum.resolution_hz
    fn1, fn2 = observed_modes(peaks, fr, fn1_hz, fn2_hz, resolution_hz=res, tol_bins=tol_bins)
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
