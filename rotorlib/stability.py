"""Linearised stability of a rotor on its oil films: eigenvalues against speed, threshold speed, and the classic
stability chart of a rigid rotor on two short bearings. The films' linear coefficients are
:mod:`rotorlib.film_coefficients`.

Rotor stability
---------------
Every film's ``K`` and ``C`` (each with its own sigma, clearance and equilibrium) are added at its translation DOFs of
a model built with ``journal="oil"``, the linear bearings tabulated against speed at that speed
(:func:`rotorlib.film_coefficients.journal_matrices`), and the eigenvalues of
``M q'' + (Omega J + C_rotor + C) q' + (K_rotor + K) q = 0`` (:func:`rotorlib.modal.eigen`) decide the stability of
the equilibrium: it is lost where the largest real part crosses zero (the threshold speed, :func:`threshold_speed`).
This is the Hopf point of the equilibrium *without unbalance*; the static equilibrium does not depend on the unbalance,
so both of the paper's loading conditions share it. With unbalance the rotor does not sit at the equilibrium but on a
synchronous orbit whose own stability differs, which is why the transient onsets of the sweeps can lie far below
(notebook 09).

Rigid rotor on short bearings
-----------------------------
A symmetric rigid rotor of mass 2m on two identical bearings whirls cylindrically like a point mass m on one
bearing loaded by ``W = m g``. With ``s = omega p`` its linearised equation, divided by ``W / c``, is

``(c omega**2 / g) p**2 + (c~ / |f|) p + k / |f| = 0``,

so the threshold depends on the eccentricity ratio only, through the dimensionless speed
``omega_bar = omega sqrt(c / g)``: :func:`rigid_rotor_threshold` finds where the real part of ``p`` crosses zero by
root finding on the eigenvalues, :func:`lund_threshold` gives the closed form of Lund (1966), and
:func:`rigid_rotor_limit_eccentricity` the eccentricity ratio above which no threshold exists (about 0.756 for the
short bearing). :func:`rigid_rotor_model` builds that point-mass rotor as a :class:`~rotorlib.model.LinearModel`, so
that statics, modal analysis, :func:`threshold_speed` and the Newmark integrators apply to it unchanged.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from . import checks
from .bearings.short import _ocvirk_load, linear_coefficients, ocvirk_equilibrium
from .cache import memoize
from .description import JournalBearing, Point, Rotor, Section
from .errors import InputError
from .film_coefficients import RPM, journal_matrices
from .modal import ModalResult, _modes, _whirl_sense, eigen
from .model import LinearModel
from .statics import StaticEquilibrium, _model

__all__ = [
    "LinearStability",
    "RigidChart",
    "StabilityMap",
    "Threshold",
    "eigenvalues",
    "linear_stability",
    "lund_threshold",
    "rigid_rotor_chart",
    "rigid_rotor_limit_eccentricity",
    "rigid_rotor_model",
    "rigid_rotor_threshold",
    "rigid_speed_bar",
    "stability_map",
    "threshold_speed",
]


# ---------------------------------------------------------------------------------------------------------------
# 1. Linear stability of the whole rotor
# ---------------------------------------------------------------------------------------------------------------


def _linearised(m: LinearModel, speed_rpm: float):
    """Eigenvalues and displacement eigenvectors of the linearised rotor,
    :func:`rotorlib.film_coefficients.journal_matrices` and the equilibrium: ``(lam, vec, Kb, Cb, eq)``."""
    Kb, Cb, eq = journal_matrices(m, speed_rpm)
    lam, vec = eigen(m.M, speed_rpm * RPM * m.J + m.C + Cb, m.K + Kb)
    return lam, vec, Kb, Cb, eq


def eigenvalues(rotor: Rotor | LinearModel, speed_rpm: float, model: str = "lmm") -> np.ndarray:
    """Every eigenvalue (1/s) of the rotor linearised about its static equilibrium, largest real part first.

    Unlike :func:`rotorlib.modal.modal` nothing is filtered: overdamped (real) eigenvalues are kept, so the first
    entry is the least stable one whatever its kind. Conjugate pairs both appear.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> lam = eigenvalues(load_rotor("data/rig.toml"), 3000)
    >>> lam.shape, bool(lam[0].real < 0)      # 20 DOFs; the equilibrium is stable at 3,000 rev/min
    ((40,), True)
    """
    m = _model(rotor, model, "eigenvalues")
    speed_rpm = checks.speed_rpm(speed_rpm, "eigenvalues")
    lam = _linearised(m, speed_rpm)[0]
    order = np.lexsort((-lam.imag, -lam.real))
    return lam[order]


@dataclass
class LinearStability:
    """The rotor linearised about its static equilibrium at one speed.

    Attributes
    ----------
    speed_rpm : float
    modes : ModalResult
        Underdamped modes with the film coefficients in, ascending in frequency, with whirl senses
        (:func:`rotorlib.modal.modal`).
    least_stable : complex
        Eigenvalue of largest real part (imaginary part >= 0) among all, filtered or not (1/s).
    equilibrium : StaticEquilibrium
    """

    speed_rpm: float
    modes: ModalResult
    least_stable: complex
    equilibrium: StaticEquilibrium

    @property
    def growth_rate(self) -> float:
        """Real part of the least stable eigenvalue (1/s): > 0 means the equilibrium is unstable."""
        return float(self.least_stable.real)

    @property
    def stable(self) -> bool:
        """Whether every eigenvalue has a negative real part."""
        return self.growth_rate < 0

    @property
    def log_decrements(self) -> np.ndarray:
        """Logarithmic decrement ``-2 pi Re(lambda) / Im(lambda)`` of each mode (negative: growing)."""
        lam = self.modes.eigenvalues
        return -2 * np.pi * lam.real / lam.imag

    def branch(self, whirl: str, k: int) -> int:
        """Index into :attr:`modes` of the k-th (1-based) mode of a whirl sense, ``"FW"`` or ``"BW"``."""
        idx = [i for i, w in enumerate(self.modes.whirl) if w == whirl]
        if not 1 <= k <= len(idx):
            raise InputError(f"LinearStability.branch: {whirl} mode {k}: allowed: 1..{len(idx)} at "
                             f"{self.speed_rpm:g} rev/min")
        return idx[k - 1]

    @property
    def least_stable_mode(self) -> tuple[str, int]:
        """Whirl sense and number (within its sense) of the mode of :attr:`least_stable`."""
        i = int(np.argmin(np.abs(self.modes.eigenvalues - self.least_stable)))
        w = self.modes.whirl[i]
        return w, sum(1 for x in self.modes.whirl[: i + 1] if x == w)


def linear_stability(rotor: Rotor | LinearModel, speed_rpm: float, model: str = "lmm") -> LinearStability:
    """Modes, log decrements and the least stable eigenvalue of the rotor about its equilibrium at a speed.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> ls = linear_stability(load_rotor("data/rig.toml"), 12000)
    >>> ls.stable, ls.least_stable_mode, round(ls.least_stable.imag / (2 * np.pi), 1)   # first forward mode
    (False, ('FW', 1), 27.5)
    """
    m = _model(rotor, model, "linear_stability")
    speed_rpm = checks.speed_rpm(speed_rpm, "linear_stability")
    lam, _, Kb, Cb, eq = _linearised(m, speed_rpm)
    modes = _modes(m, speed_rpm, m.K + Kb, m.C + Cb)
    lam = lam[lam.imag >= 0]
    top = lam[np.argmax(lam.real)]
    return LinearStability(float(speed_rpm), modes, complex(top), eq)


@dataclass
class StabilityMap:
    """Eigenvalues of the linearised rotor against speed.

    The film makes the modes elliptical and their whirl sense can change along a branch, so modes are kept in
    ascending frequency at each speed (as :func:`rotorlib.modal.modal` returns them) with their whirl label, rather
    than tracked.

    Attributes
    ----------
    speeds_rpm : ndarray
    eigenvalues : ndarray
        ``(n_speeds, n_modes)`` complex eigenvalues (1/s) of the lowest ``n_modes`` underdamped modes, ascending in
        frequency; NaN where a speed has fewer.
    whirl : ndarray
        ``(n_speeds, n_modes)`` ``"FW"``, ``"BW"`` or ``"--"`` (empty string where NaN).
    growth_rate : ndarray
        Largest real part of all eigenvalues at each speed (1/s).
    eccentricities : ndarray
        ``(n_speeds, m)`` static eccentricity ratio of each film at each speed (:attr:`eccentricity`: of the only
        film of a one-film rotor).
    names : tuple of str
        The films' names.
    """

    speeds_rpm: np.ndarray
    eigenvalues: np.ndarray
    whirl: np.ndarray
    growth_rate: np.ndarray
    eccentricities: np.ndarray
    names: tuple[str, ...] = ()

    @property
    def eccentricity(self) -> np.ndarray:
        """Static eccentricity ratio of the only film at each speed (a rotor with several: :attr:`eccentricities`)."""
        if len(self.names) != 1:
            raise InputError(f"StabilityMap.eccentricity: the rotor has {len(self.names)} oil films "
                             f"({', '.join(self.names) or 'none'}): allowed on a one-film rotor only; use "
                             "eccentricities (one column per film, names)")
        return self.eccentricities[:, 0]

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Damped natural frequencies (Hz)."""
        return self.eigenvalues.imag / (2 * np.pi)

    @property
    def log_decrements(self) -> np.ndarray:
        """Logarithmic decrements ``-2 pi Re / Im`` (negative: growing)."""
        lam = self.eigenvalues
        return -2 * np.pi * lam.real / lam.imag


def stability_map(rotor: Rotor | LinearModel, speeds_rpm, model: str = "lmm", n_modes: int = 6, *,
                  cache: bool = True) -> StabilityMap:
    """Eigenvalues, log decrements and growth rate of the linearised rotor at each speed (every film linearised).

    For a description (not an assembled model) the map is kept on disk unless ``cache=False``
    (:func:`rotorlib.cache.memoize`, keyed by the inputs and the source of this module and what it imports).

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> sm = stability_map(load_rotor("data/rig.toml"), [3000, 8000, 12000], n_modes=4)
    >>> (sm.growth_rate > 0).tolist(), sm.whirl[2, :2].tolist()
    ([False, False, True], ['BW', 'FW'])
    >>> np.round(sm.log_decrements[2, :2], 2).tolist()     # the first forward mode grows at 12,000 rev/min
    [0.31, -0.11]
    """
    m = _model(rotor, model, "stability_map")
    speeds = checks.speeds(speeds_rpm, "stability_map")
    n_modes = checks.positive_int(n_modes, "stability_map", "n_modes")

    def compute() -> StabilityMap:
        lam = np.full((speeds.size, n_modes), np.nan + 0j)
        whirl = np.full((speeds.size, n_modes), "", dtype=object)
        growth = np.empty(speeds.size)
        ecc = np.empty((speeds.size, len(m.films)))
        for i, s in enumerate(speeds):
            ls = linear_stability(m, s)
            k = min(n_modes, len(ls.modes.eigenvalues))
            lam[i, :k] = ls.modes.eigenvalues[:k]
            whirl[i, :k] = ls.modes.whirl[:k]
            growth[i] = ls.growth_rate
            ecc[i] = ls.equilibrium.eccentricities
        return StabilityMap(speeds, lam, whirl, growth, ecc, tuple(j.name for j in m.films))

    # a map from a description is kept on disk (rotorlib.cache.memoize); an assembled model may have been edited
    key = {"rotor": m.rotor.to_dict(), "model": m.kind, "speeds_rpm": speeds.tolist(), "n_modes": n_modes}
    return memoize("stability_map", key, compute, depends=__name__, cache=cache and isinstance(rotor, Rotor))


@dataclass(frozen=True)
class Threshold:
    """Where the equilibrium loses stability.

    Attributes
    ----------
    speed_rpm : float
        Threshold speed (the real part crosses zero; root to 1e-3 rev/min).
    whirl_hz : float
        Damped frequency there of the eigenvalue whose real part crosses zero (the root of the growth rate searched:
        of all eigenvalues, or of those in ``band_hz``).
    whirl_ratio : float
        ``whirl_hz / (speed / 60)``.
    whirl : str
        Its whirl sense, ``"FW"`` or ``"BW"`` (``"--"`` for a real eigenvalue: a divergence, not a whirl).
    eccentricities, attitudes_deg, sommerfelds : tuple of float
        Each film's equilibrium there (:class:`~rotorlib.statics.StaticEquilibrium`), in the order of ``names``;
        :attr:`eccentricity`, :attr:`attitude_deg`, :attr:`sommerfeld` give the only film's of a one-film rotor.
    names : tuple of str
        The films' names.
    """

    speed_rpm: float
    whirl_hz: float
    whirl_ratio: float
    whirl: str
    eccentricities: tuple[float, ...]
    attitudes_deg: tuple[float, ...]
    sommerfelds: tuple[float, ...]
    names: tuple[str, ...]

    def _one(self, what: str, values: tuple[float, ...]) -> float:
        if len(self.names) != 1:
            raise InputError(f"Threshold.{what}: the rotor has {len(self.names)} oil films "
                             f"({', '.join(self.names) or 'none'}): allowed on a one-film rotor only; use "
                             "eccentricities, attitudes_deg, sommerfelds (in the order of names)")
        return values[0]

    @property
    def eccentricity(self) -> float:
        """Eccentricity ratio of the only film at the threshold."""
        return self._one("eccentricity", self.eccentricities)

    @property
    def attitude_deg(self) -> float:
        """Attitude angle of the only film at the threshold (deg)."""
        return self._one("attitude_deg", self.attitudes_deg)

    @property
    def sommerfeld(self) -> float:
        """Load number of the only film at the threshold."""
        return self._one("sommerfeld", self.sommerfelds)


def _crossing(m: LinearModel, speed_rpm: float, band_hz: tuple[float, float] | None):
    """The eigenvalue (Im >= 0) of largest real part, among all or among the underdamped ones in the band, with its
    displacement eigenvector and the equilibrium: what the threshold search follows, and so what it reports.

    One eigen-decomposition per call (the root search calls it often).
    """
    lam, vec, _, _, eq = _linearised(m, speed_rpm)
    if band_hz is None:
        sel = lam.imag >= 0  # a real eigenvalue has Im exactly 0; a pair's members share their real part
    else:
        f = lam.imag / (2 * np.pi)
        zeta = -lam.real / np.abs(lam)
        sel = (f >= band_hz[0]) & (f <= band_hz[1]) & (zeta < 0.99)
        if not sel.any():
            raise InputError(f"threshold_speed: no mode between {band_hz[0]:g} and {band_hz[1]:g} Hz at "
                             f"{speed_rpm:g} rev/min: allowed: a band that holds a mode at every speed searched")
    idx = np.flatnonzero(sel)
    i = int(idx[np.argmax(lam[idx].real)])
    return complex(lam[i]), vec[:, i], eq


def threshold_speed(
    rotor: Rotor | LinearModel,
    speed_range_rpm: tuple[float, float] = (300.0, 20000.0),
    model: str = "lmm",
    band_hz: tuple[float, float] | None = None,
    n_grid: int = 40,
    *,
    cache: bool = True,
) -> Threshold | None:
    """First speed of a range where the linearised rotor becomes unstable (a real part crosses zero upwards).

    Every oil film is linearised at the static equilibrium of all journals at each speed searched
    (:func:`rotorlib.film_coefficients.journal_matrices`); a rotor on linear bearings only (cross-coupled or tabulated
    ones) works as well.

    Parameters
    ----------
    rotor
        A description, or a model built with ``journal="oil"``.
    speed_range_rpm
        Searched range (rev/min); scanned on ``n_grid`` geometrically spaced speeds, then the first sign change is
        refined by Brent's method.
    band_hz
        ``None``: the least stable eigenvalue of all (the equilibrium's threshold). ``(lo, hi)``: only the modes
        whose damped frequency lies in the band (e.g. around fn2 for the second-mode threshold).
    n_grid
        Scan points; a crossing and a re-crossing within one grid interval would be missed.
    cache
        Keep the result of a description on disk (:func:`rotorlib.cache.memoize`, keyed by the inputs and the
        source of this module and what it imports); False computes it and writes nothing.

    Returns
    -------
    Threshold or None
        None if the growth rate stays negative over the whole range. Its whirl frequency and sense are those of the
        eigenvalue whose real part is the root found. For a description (not an assembled model) the result is kept
        on disk unless ``cache=False``.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> th = threshold_speed(load_rotor("data/rig.toml"))
    >>> round(th.speed_rpm), th.whirl, round(th.whirl_hz, 2), round(th.whirl_ratio, 3)
    (8893, 'FW', 27.25, 0.184)
    """
    m = _model(rotor, model, "threshold_speed")
    lo, hi = checks.pair(speed_range_rpm, "threshold_speed", "speed_range_rpm",
                         allowed="(low, high) in rev/min, 0 < low < high, finite")
    if not 0 < lo < hi:
        raise InputError(f"threshold_speed: speed_range_rpm = {speed_range_rpm!r}: allowed: 0 < low < high")
    if band_hz is not None:
        band_hz = checks.pair(band_hz, "threshold_speed", "band_hz", increasing=True, low=0,
                              allowed="None or (low, high) Hz, 0 <= low < high")
    n_grid = checks.positive_int(n_grid, "threshold_speed", "n_grid", low=2)

    def compute() -> Threshold | None:
        def rate(s: float) -> float:
            return _crossing(m, s, band_hz)[0].real

        grid = np.geomspace(lo, hi, max(int(n_grid), 2))
        g = np.array([rate(s) for s in grid])
        # an undamped mode's real part is round-off (~1e-16 of the largest eigenvalue, of either sign): neither
        # stable nor unstable, so no threshold can be told from it
        scale = float(np.abs(eigenvalues(m, lo)).max())
        if abs(g[0]) <= 1e-12 * scale:
            raise InputError(f"threshold_speed: {m.rotor.name} is neutrally stable at {lo:g} rev/min (largest real "
                             f"part {g[0]:.3g} 1/s, round-off of eigenvalues up to {scale:.3g} 1/s: an undamped "
                             "mode): allowed: a rotor whose modes are damped (bearing dampers, [damping], oil films)")
        if g[0] >= 0:
            raise InputError(f"threshold_speed: {m.rotor.name} is already unstable at {lo:g} rev/min: "
                             "allowed: a range starting where the equilibrium is stable")
        up = np.flatnonzero((g[:-1] < 0) & (g[1:] >= 0))
        if up.size == 0:
            return None
        i = int(up[0])
        s = float(brentq(rate, grid[i], grid[i + 1], xtol=1e-3, rtol=1e-12))
        lam, v, eq = _crossing(m, s, band_hz)
        f = lam.imag / (2 * np.pi)
        whirl = _whirl_sense(v, m.n_nodes) if lam.imag > 0 else "--"
        return Threshold(s, f, f / (s / 60), whirl, tuple(float(e) for e in eq.eccentricities),
                         tuple(float(a) for a in eq.attitudes_deg), tuple(float(x) for x in eq.sommerfelds), eq.names)

    # kept on disk for a description, like stability_map (an assembled model may have been edited)
    key = {"rotor": m.rotor.to_dict(), "model": m.kind, "range": [lo, hi], "band_hz": band_hz,
           "n_grid": int(n_grid)}
    return memoize("threshold_speed", key, compute, depends=__name__, cache=cache and isinstance(rotor, Rotor))


# ---------------------------------------------------------------------------------------------------------------
# 2. Rigid rotor on two short bearings
# ---------------------------------------------------------------------------------------------------------------


def lund_threshold(k: np.ndarray, c: np.ndarray) -> tuple[float, float]:
    """Closed-form threshold of a point mass on a 2x2 linearised bearing (Lund 1966): ``(K_eq, nu^2)``.

    For ``Omega_bar^2 p^2 + c p + k = 0`` (coefficients over the load, ``p`` per ``tau``), a root ``p = i nu`` makes
    the imaginary part of the determinant vanish when
    ``K_eq = (k_xx c_yy + k_yy c_xx - k_xy c_yx - k_yx c_xy) / (c_xx + c_yy)`` (``K_eq = Omega_bar^2 nu^2``, the
    effective stiffness) and the real part when
    ``nu^2 = ((k_xx - K_eq)(k_yy - K_eq) - k_xy k_yx) / (c_xx c_yy - c_xy c_yx)``. The threshold is then
    ``Omega_bar_th = sqrt(K_eq) / nu`` with whirl ratio ``nu``; ``nu^2 <= 0`` means stable at every speed.

    Examples
    --------
    Centred bearing (``k = [[0, pi], [-pi, 0]]``, ``c = 2 pi I`` over sigma): half-speed whirl, ``nu = 1/2``.

    >>> keq, nu2 = lund_threshold(np.array([[0, np.pi], [-np.pi, 0]]), 2 * np.pi * np.eye(2))
    >>> round(keq, 12) + 0.0, round(nu2, 12)
    (0.0, 0.25)
    """
    k = np.asarray(k, dtype=float)
    c = np.asarray(c, dtype=float)
    keq = (k[0, 0] * c[1, 1] + k[1, 1] * c[0, 0] - k[0, 1] * c[1, 0] - k[1, 0] * c[0, 1]) / (c[0, 0] + c[1, 1])
    nu2 = ((k[0, 0] - keq) * (k[1, 1] - keq) - k[0, 1] * k[1, 0]) / (c[0, 0] * c[1, 1] - c[0, 1] * c[1, 0])
    return float(keq), float(nu2)


def _rigid_coefficients(e: float) -> tuple[np.ndarray, np.ndarray, float]:
    """Capone coefficients over the load at the static equilibrium of eccentricity ``e`` (gravity load)."""
    if not 0 < e < 1:
        raise InputError(f"rigid rotor: eccentricity = {e!r}: allowed: 0 < e < 1")
    w = _ocvirk_load(e)  # |f| at rest at e: the dimensionless load that puts the journal there
    x, y = ocvirk_equilibrium(w)
    k, c = linear_coefficients(x, y)
    return k / w, c / w, w


def _rigid_growth(speed_bar: float, k: np.ndarray, c: np.ndarray) -> float:
    lam, _ = eigen(speed_bar**2 * np.eye(2), c, k)
    return float(lam.real.max())


@dataclass(frozen=True)
class RigidChart:
    """Stability chart of a rigid rotor on short bearings (arrays over eccentricity ratio).

    Attributes
    ----------
    eccentricity : ndarray
    speed_bar : ndarray
        Threshold speed ``omega_th sqrt(c / g)``; ``inf`` where the rotor is stable at every speed.
    whirl_ratio : ndarray
        Whirl frequency over spin frequency at the threshold; NaN where there is no threshold (``inf`` speed).
    load_number : ndarray
        ``sigma / W = 1 / |f|``.
    sommerfeld_ld2 : ndarray
        ``S (L/D)^2`` with the Sommerfeld number ``S = eta N L D (R / c)^2 / W`` (N in rev/s), which for the short
        bearing is ``load_number / pi``, independent of L/D.
    """

    eccentricity: np.ndarray
    speed_bar: np.ndarray
    whirl_ratio: np.ndarray
    load_number: np.ndarray
    sommerfeld_ld2: np.ndarray


def _eccentricities(value, where: str, interval: str) -> np.ndarray:
    """Eccentricity ratios as a non-empty 1-D float array (each value is checked where it is used)."""
    e = checks.real_array(value, where, "eccentricities")
    if e.ndim != 1 or e.size == 0:
        raise InputError(f"{where}: eccentricities of shape {e.shape}: allowed: a 1-D sequence of eccentricity ratios "
                         f"in {interval}")
    return e


def rigid_rotor_threshold(eccentricity: float, speed_bar_max: float = 1e4) -> tuple[float, float]:
    """Threshold ``omega_th sqrt(c / g)`` and whirl ratio of a rigid rotor on short bearings at an eccentricity.

    The coefficients are capone's (:func:`rotorlib.bearings.short.linear_coefficients` at Ocvirk's equilibrium of that
    eccentricity), over the load; the threshold is the root in ``omega_bar`` of the largest real part of the
    eigenvalues of ``omega_bar^2 p^2 + c p + k = 0`` (:func:`rotorlib.modal.eigen`), bracketed on a geometric grid
    up to ``speed_bar_max``. Returns ``(inf, nan)`` if the rotor is stable up to there.

    Examples
    --------
    Lightly loaded (e -> 0) the rotor whirls at half speed from omega_bar ~ 2.76; past e ~ 0.756 it never does:

    >>> [round(v, 3) for v in rigid_rotor_threshold(0.05)]
    [2.758, 0.501]
    >>> rigid_rotor_threshold(0.8)[0]
    inf
    """
    e = checks.finite(eccentricity, "rigid_rotor_threshold", "eccentricity", low=0, high=1, low_open=True,
                      high_open=True)
    speed_bar_max = checks.finite(speed_bar_max, "rigid_rotor_threshold", "speed_bar_max", low=1e-3, low_open=True)
    k, c, _ = _rigid_coefficients(e)
    grid = np.geomspace(1e-3, speed_bar_max, 60)
    g = np.array([_rigid_growth(s, k, c) for s in grid])
    up = np.flatnonzero((g[:-1] < 0) & (g[1:] >= 0))
    if up.size == 0:
        return math.inf, math.nan
    i = int(up[0])
    s = float(brentq(_rigid_growth, grid[i], grid[i + 1], args=(k, c), xtol=1e-14, rtol=1e-13))
    lam, _ = eigen(s**2 * np.eye(2), c, k)
    top = lam[np.argmax(lam.real + 1e-9 * np.sign(lam.imag))]  # of the conjugate pair, the one with Im > 0
    return s, abs(float(top.imag))


def rigid_rotor_chart(eccentricities: Sequence[float] | np.ndarray) -> RigidChart:
    """The classic chart: threshold speed against eccentricity ratio (and Sommerfeld number), short bearings.

    Examples
    --------
    >>> ch = rigid_rotor_chart([0.2, 0.5, 0.7, 0.8])
    >>> np.round(ch.speed_bar, 2).tolist()
    [2.68, 2.54, 3.63, inf]
    """
    e = _eccentricities(eccentricities, "rigid_rotor_chart", "(0, 1)")
    th = np.array([rigid_rotor_threshold(v) for v in e]).reshape(-1, 2)
    w = np.array([_ocvirk_load(v) for v in e])
    return RigidChart(e, th[:, 0], th[:, 1], 1 / w, 1 / (np.pi * w))


def rigid_rotor_limit_eccentricity() -> float:
    """Eccentricity ratio above which a rigid rotor on short bearings is stable at every speed.

    The root of Lund's ``nu^2`` (:func:`lund_threshold`) with capone's coefficients: as ``e`` approaches it the
    whirl ratio at the threshold goes to zero and the threshold speed ``sqrt(K_eq) / nu`` grows without bound.

    Examples
    --------
    >>> round(rigid_rotor_limit_eccentricity(), 4)
    0.7561
    """
    def nu2(e: float) -> float:
        k, c, _ = _rigid_coefficients(e)
        return lund_threshold(k, c)[1]

    return float(brentq(nu2, 0.5, 0.95, xtol=1e-14, rtol=1e-14))


def rigid_rotor_model(journal: JournalBearing, mass: float, gravity: float = 9.81, me: float = 0.0,
                      name: str = "rigid rotor on short bearings") -> LinearModel:
    """A point mass on one journal bearing: half of a symmetric rigid rotor on two identical bearings.

    The model has one node (the journal) with the usual four DOFs. The translations carry ``mass`` and nothing
    else (no shaft, no linear bearing, no damping): all their stiffness and damping come from the oil film. The two
    rotations, which a cylindrically whirling symmetric rotor does not use, are held by an overdamped spring
    (natural frequency 1e4 rad/s, damping ratio 2; no gyroscopic coupling) so that the matrices are regular; they
    stay exactly at rest and their eigenvalues (about -2.7e3 and -3.7e4 1/s) are far from the stability boundary.
    Works with :func:`rotorlib.statics.static_equilibrium`, :func:`linear_stability`, :func:`threshold_speed`,
    :func:`rotorlib.newmark.integrate` and :mod:`rotorlib.runup`.

    Parameters
    ----------
    journal
        The bearing (D, L, c, viscosity); its node number is replaced by 1.
    mass
        Mass per bearing m (kg); the bearing load is ``m g``.
    gravity
        m/s^2, along -y.
    me
        Unbalance per bearing (kg m) at phase 0 (none by default).

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> rr = rigid_rotor_model(load_rotor("data/rig.toml").journal, 1.0)
    >>> rr.n_dof, round(-float(rr.gravity_force()[2]), 2)
    (4, 9.81)
    """
    if not isinstance(journal, JournalBearing):
        raise InputError(f"rigid_rotor_model: journal = {journal!r}: allowed: a JournalBearing (rotor.journal)")
    mass = checks.finite(mass, "rigid_rotor_model", "mass", low=0, low_open=True, allowed="a mass > 0 kg")
    me = checks.finite(me, "rigid_rotor_model", "me", low=0, allowed=">= 0 kg m")
    gravity = checks.finite(gravity, "rigid_rotor_model", "gravity", low=0, allowed="a finite number >= 0 m/s^2")
    import dataclasses

    from .description import Unbalance

    jb = dataclasses.replace(journal, node=1, spring=None)
    jd = mass * journal.clearance  # any positive inertia: the rotations are decoupled and stay at rest
    # a nominal section keeps the Rotor well formed; the model below uses node 1 only
    sec = Section(length=journal.length, outer_diameter=journal.diameter, inner_diameter=0.0, E=2e11, G=8e10,
                  density=0.0, elements=1, lmm=True)
    unb = (Unbalance(1, float(me), 0.0),) if me > 0 else ()
    rotor = Rotor(name=name, sections=(sec,), points=(Point(1, float(mass), jd, 0.0, "rigid rotor"),),
                  journals=(jb,), unbalances=unb, gravity=float(gravity))
    w_rot, zeta_rot = 1e4, 2.0
    M = np.diag([mass, jd, mass, jd])
    K = np.diag([0.0, jd * w_rot**2, 0.0, jd * w_rot**2])
    C = np.diag([0.0, 2 * zeta_rot * jd * w_rot, 0.0, 2 * zeta_rot * jd * w_rot])
    J = np.zeros((4, 4))
    return LinearModel(rotor, "lmm", "oil", np.zeros(1), [1], M, K, J, C, 0.0, 0.0, {1: 0})


def rigid_speed_bar(journal: JournalBearing, speed_rpm, gravity: float = 9.81) -> np.ndarray:
    """Dimensionless speed ``omega sqrt(c / g)`` of the chart, for a bearing's clearance."""
    return np.asarray(speed_rpm, dtype=float) * RPM * math.sqrt(journal.clearance / gravity)
