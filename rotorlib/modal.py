"""Modal analysis: damped eigenvalues at a speed, forward/backward whirl, mode shapes, Campbell diagram.

The eigenvalues are those of the first-order form of ``M q'' + (Omega J + C) q' + K q = 0``. Each underdamped
mode comes as a conjugate pair; the one with positive imaginary part is kept. Its whirl sense is read from the orbit
its eigenvector traces at every node: splitting ``x + i y`` into a part turning with ``exp(+i w t)`` (from x to y,
the sense of rotation: forward, FW) and one turning with ``exp(-i w t)`` (backward, BW), the larger part names the
mode. At rest an isotropic rotor's pairs are degenerate and have no whirl sense (``"--"``).

What is not reported as a mode, and why (each test is relative, so it holds in any units and on any CPU):

* **Overdamped roots** (damping ratio >= 0.99). A double real root (the x and y members of an overdamped pair
  of an isotropic rotor) can leave the eigen-solver as a complex pair whose imaginary part is round-off
  (~1e-15 of its size; ~1e-8 if the pair is nearly defective); its damping ratio is 1 to that accuracy.
* **Rigid-body motions** of a rotor with too few supports (none: 4, one bearing: 2): the null space of K. Their
  eigenvalues are zero, but round-off spreads a zero double root to ~sqrt(eps) of the largest eigenvalue, in any
  direction of the complex plane, so no test on the eigenvalue alone separates them from slow genuine modes.
  They are told by their shapes: a mode whose shape lies mostly (more than half of its kinetic norm
  ``v^H M v``) in the span of the rigid motions is one; at speed that includes the free rotor's gyroscopic
  nutation, the rigid tilt at ``Omega Jp / Jd``. :attr:`ModalResult.rigid_body_motions` gives their number.

Oil films
---------
An oil-film bearing has no stiffness of its own: its linear coefficients depend on where the journal sits, that is
on the speed. ``journal`` says how the films enter the linear matrices (:func:`modal`, :func:`campbell`,
:func:`damped_critical_speeds`, :func:`rotorlib.response.unbalance_response`):

* ``"linearised"``: every film linearised at the static equilibrium of each speed
  (:func:`rotorlib.film_coefficients.journal_matrices`; needs a speed > 0);
* ``"spring"``: each film's linear stand-in (its ``spring`` table), as the paper does for its natural frequencies
  at rest (28.6 and 105 Hz for the rig);
* ``"oil"``: the films left out (they act only as nonlinear forces in that model): warned with
  :class:`FilmsLeftOutWarning`, since the rotor then loses those supports (the rig, pinned at its left bearing only,
  comes out with a first bending mode of 49 Hz instead of 28.6; its two rigid tilts are left out of the modes);
* ``None`` (the default): ``"spring"`` when every film of the rotor has a stand-in (the rig), else ``"linearised"``
  (the Jeffcott rotor of ``data/jeffcott_two_journals.toml``: no hidden need for a stand-in). An assembled model
  built with ``journal="oil"`` gets its films linearised, unless ``extra_stiffness`` or ``extra_damping`` are given:
  those are then taken as the films' linear representation (the caller's own linearisation).

Linear bearings tabulated against speed enter at each speed's coefficients (:meth:`LinearModel.K_at`).
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np
import scipy.linalg as sla
from scipy.optimize import brentq

from . import checks
from .description import Rotor
from .errors import InputError, RotorlibWarning
from .model import LinearModel, build_model
from .units import rpm_to_rad_s

__all__ = [
    "JOURNALS",
    "CampbellResult",
    "CriticalSpeed",
    "FilmsLeftOutWarning",
    "ModalResult",
    "ModeLine",
    "ModeReferences",
    "campbell",
    "damped_critical_speeds",
    "eigen",
    "modal",
    "mode_references",
    "named_at_rest",
    "reference_frequencies",
    "rigid_body_motions",
]

#: how oil films enter the linear matrices (module docstring); None picks one per rotor
JOURNALS = ("linearised", "spring", "oil")


class FilmsLeftOutWarning(RotorlibWarning):
    """A linear analysis was asked to leave the rotor's oil films out (``journal="oil"``): the message names them and
    the consequence (the modes are those of the rotor without those supports)."""


def _resolve(rotor_or_model: Rotor | LinearModel, model: str, journal: str | None, where: str,
             extras: bool = False) -> tuple[LinearModel, str]:
    """The model, and how its films enter: ``"as built"`` (no film to add, or the caller's extras stand for them),
    ``"linearised"`` or ``"oil"`` (left out: warned here)."""
    checks.rotor(rotor_or_model, where)
    if journal is not None:
        checks.choice(journal, JOURNALS, where, "journal")
    if isinstance(rotor_or_model, Rotor):
        rotor = rotor_or_model
        if not rotor.journals:
            return build_model(rotor, model, "oil"), "as built"
        if journal is None:
            journal = "spring" if all(j.spring is not None for j in rotor.journals) else "linearised"
        m = build_model(rotor, model, "spring" if journal == "spring" else "oil")
        how = "as built" if journal == "spring" else journal
    else:
        m = rotor_or_model
        if m.journal == "spring" and journal in ("linearised", "oil"):
            raise InputError(f"{where}: journal = {journal!r} with a model built with journal='spring' (the films' "
                             "stand-ins are in it): allowed: a model built with journal='oil', or the description")
        if m.films and journal == "spring":
            raise InputError(f"{where}: journal = 'spring' with a model built with journal='oil': allowed: a model "
                             "built with journal='spring', or the description")
        if not m.films:
            how = "as built"
        elif journal is None:
            how = "as built" if extras else "linearised"
        else:
            how = journal
    if how == "oil" and not extras:
        names = ", ".join(j.name for j in m.films)
        warnings.warn(f"{where}: journal='oil' leaves the oil films out of the linear matrices ({names}; they act "
                      "only as nonlinear forces in that model): the modes are those of the rotor without those "
                      "supports (pseudo-modes where they held it); journal='linearised' linearises every film at "
                      "the static equilibrium of each speed, 'spring' takes their stand-ins", FilmsLeftOutWarning,
                      stacklevel=3)
    return m, how


def speed_matrices(m: LinearModel, how: str, speed_rpm: float, where: str = "modal") -> tuple[np.ndarray, np.ndarray]:
    """Stiffness and damping ``(K, C)`` of a model at a speed, the films entering as ``how`` says
    (``"linearised"``: :func:`rotorlib.film_coefficients.journal_matrices`; otherwise the tabulated bearings only)."""
    if how != "linearised":
        return m.K_at(speed_rpm), m.C_at(speed_rpm)
    if speed_rpm <= 0:
        names = ", ".join(j.name for j in m.films)
        raise InputError(f"{where}: speed {speed_rpm:g} rev/min with the oil films linearised ({names}): allowed: "
                         "speeds > 0 (at rest a plain bearing carries no load); journal='spring' takes the films' "
                         "stand-ins at rest")
    from .film_coefficients import journal_matrices  # a later layer: it builds on statics

    Kb, Cb, _ = journal_matrices(m, speed_rpm)
    return m.K + Kb, m.C + Cb


def eigen(M: np.ndarray, D: np.ndarray, K: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues (1/s) and displacement eigenvectors of ``M q'' + D q' + K q = 0``, unsorted."""
    n = M.shape[0]
    Minv_K = np.linalg.solve(M, K)
    Minv_D = np.linalg.solve(M, D)
    A = np.zeros((2 * n, 2 * n))
    A[:n, n:] = np.eye(n)
    A[n:, :n] = -Minv_K
    A[n:, n:] = -Minv_D
    lam, vec = sla.eig(A)
    return lam, vec[:n]


@dataclass
class ModalResult:
    """Modes of a rotor at one speed, ascending in frequency (underdamped lateral modes only).

    Attributes
    ----------
    speed_rpm : float
    frequencies_hz : ndarray
        Damped natural frequencies ``Im(lambda) / 2 pi``.
    whirl : list of str
        ``"FW"``, ``"BW"`` or ``"--"`` (no sense: degenerate pair at rest, or planar motion).
    damping_ratios : ndarray
        ``-Re(lambda) / |lambda|``.
    eigenvalues : ndarray
    shapes : ndarray
        Complex displacement eigenvectors, one column per mode, each scaled so that its largest translation is 1.
    model : LinearModel
    rigid_body_motions : int
        Dimension of the null space of K: the rigid motions the supports leave free (0 for a supported rotor,
        4 for a free-free one). Their eigenvalues are left out of the modes (see the module's docstring).
    """

    speed_rpm: float
    frequencies_hz: np.ndarray
    whirl: list[str]
    damping_ratios: np.ndarray
    eigenvalues: np.ndarray
    shapes: np.ndarray
    model: LinearModel
    rigid_body_motions: int = 0

    def shape(self, mode: int) -> dict[str, np.ndarray]:
        """Translations of mode ``mode`` (1-based) along the shaft: ``z`` (m) and complex ``x``, ``y``."""
        v = self.shapes[:, mode - 1]
        n = self.model.n_nodes
        return {"z": self.model.z, "x": v[0 : 2 * n : 2], "y": v[2 * n :: 2]}

    def table(self, n: int | None = None) -> list[tuple[int, float, str, float]]:
        """``(mode, frequency Hz, whirl, damping ratio)`` rows of the first ``n`` modes."""
        k = len(self.frequencies_hz) if n is None else n
        return [
            (i + 1, float(self.frequencies_hz[i]), self.whirl[i], float(self.damping_ratios[i])) for i in range(k)
        ]


def rigid_body_motions(K: np.ndarray, rtol: float = 1e-12) -> np.ndarray:
    """Orthonormal basis (columns) of the null space of K: the rigid motions that the supports leave free.

    A singular value below ``rtol`` of the largest counts as zero. An assembled K's round-off zeros are ~1e-16 of
    its largest singular value, while the softest elastic one of a free-free shaft is ~1e-6 of it on the coarse
    meshes and ~1e-8 at 100 elements to a section (it falls as the cube of the element length): 1e-12 sits
    between them with four orders to spare on either side.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> from rotorlib.model import build_model
    >>> rig = build_model(load_rotor("data/rig.toml"), "lmm", "spring")
    >>> rigid_body_motions(rig.K).shape[1], rigid_body_motions(rig.K - rig.K).shape[1]  # supported; no K at all
    (0, 20)
    """
    # K need not be symmetric (linearised film coefficients), hence the SVD rather than eigh
    _, sv, vt = np.linalg.svd(K)
    return vt[sv <= rtol * sv[0]].T if sv[0] > 0 else np.eye(K.shape[0])


def _rigid_fraction(vec: np.ndarray, R: np.ndarray, M: np.ndarray) -> np.ndarray:
    """Share of each column's kinetic norm ``v^H M v`` that lies in the span of R (M-orthogonal projection)."""
    MR = M @ R
    coef = np.linalg.solve(R.T @ MR, MR.T @ vec)  # R coef is the M-orthogonal projection of each column
    return np.real(np.sum(np.conj(coef) * ((R.T @ MR) @ coef), axis=0)) / np.real(np.sum(np.conj(vec) * (M @ vec),
                                                                                            axis=0))


def _whirl_sense(v: np.ndarray, n_nodes: int, rtol: float = 1e-6) -> str:
    X = v[0 : 2 * n_nodes : 2]
    Y = v[2 * n_nodes :: 2]
    fw = float(np.sum(np.abs(X + 1j * Y) ** 2))  # part of x + iy turning as exp(+iwt): from x to y
    bw = float(np.sum(np.abs(X - 1j * Y) ** 2))
    if abs(fw - bw) <= rtol * (fw + bw):
        return "--"
    return "FW" if fw > bw else "BW"


def modal(
    rotor_or_model: Rotor | LinearModel,
    speed_rpm: float,
    model: str = "lmm",
    journal: str | None = None,
    extra_stiffness: np.ndarray | None = None,
    extra_damping: np.ndarray | None = None,
) -> ModalResult:
    """Damped modes of a rotor at a speed (underdamped ones, damping ratio < 0.99).

    Parameters
    ----------
    rotor_or_model
        A description (built with ``model``) or an assembled :class:`LinearModel`.
    speed_rpm
        Shaft speed (rev/min, >= 0; > 0 with the films linearised).
    model : {"lmm", "fem"}
    journal : {None, "linearised", "spring", "oil"}
        How the oil films enter (module docstring). None: their stand-ins if every film has one (the rig, as the
        paper quotes its natural frequencies), else every film linearised at the static equilibrium of this speed.
        ``"oil"`` leaves them out with a :class:`FilmsLeftOutWarning`.
    extra_stiffness, extra_damping
        Added to K and C (for instance the caller's own linearised film coefficients; given with a model built with
        ``journal="oil"`` and ``journal=None`` they stand for the films, which are then not linearised again).

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> r = modal(load_rotor("data/case1_friswell.toml"), 4000, model="fem")
    >>> [round(float(f), 2) for f in r.frequencies_hz[:4]], r.whirl[:4]
    ([13.59, 13.97, 40.07, 46.91], ['BW', 'FW', 'BW', 'FW'])
    >>> jeff = modal(load_rotor("data/jeffcott_two_journals.toml"), 3000)   # no stand-ins: films linearised
    >>> [(round(float(f), 1), w) for f, w in zip(jeff.frequencies_hz[:4], jeff.whirl[:4])]   # journals, then disc
    [(26.4, 'FW'), (28.2, 'FW'), (37.7, 'FW'), (39.5, 'BW')]
    """
    speed_rpm = checks.speed_rpm(speed_rpm, "modal", zero=True)
    extras = extra_stiffness is not None or extra_damping is not None
    m, how = _resolve(rotor_or_model, model, journal, "modal", extras)
    for name, extra in (("extra_stiffness", extra_stiffness), ("extra_damping", extra_damping)):
        if extra is not None:
            a = checks.real_array(extra, "modal", name)
            if a.shape != m.M.shape or not np.all(np.isfinite(a)):
                raise InputError(f"modal: {name} of shape {a.shape}: allowed: a finite {m.M.shape} array (n_dof)")
    K, C = speed_matrices(m, how, speed_rpm)
    K = K if extra_stiffness is None else K + extra_stiffness
    C = C if extra_damping is None else C + extra_damping
    return _modes(m, speed_rpm, K, C)


def _modes(m: LinearModel, speed_rpm: float, K: np.ndarray, C: np.ndarray) -> ModalResult:
    """The modes of ``M q'' + (Omega J + C) q' + K q = 0`` (no checks: the matrices are the caller's)."""
    omega = rpm_to_rad_s(speed_rpm)
    lam, vec = eigen(m.M, omega * m.J + C, K)
    # Rayleigh's beta K overdamps the stiff local modes (real eigenvalue pairs); spin couples their x and y
    # members into complex pairs with zeta within 1e-4 of 1. They are not vibration modes: keep zeta < 0.99.
    # That also drops a double real root split by round-off into a pair with an imaginary part of ~1e-15 of it
    # (zeta = 1 to that accuracy), and the conjugates (Im < 0) go by their sign: an underdamped root's imaginary
    # part is at least 0.14 of its modulus, so no round-off can flip it.
    zeta = -lam.real / np.abs(lam)
    keep = (lam.imag > 0) & (zeta < 0.99)
    R = rigid_body_motions(K)
    if R.shape[1]:
        keep &= _rigid_fraction(vec, R, m.M) <= 0.5
    lam, vec = lam[keep], vec[:, keep]
    order = np.argsort(lam.imag)
    lam, vec = lam[order], vec[:, order]
    n = m.n_nodes
    trans = np.r_[np.arange(0, 2 * n, 2), np.arange(2 * n, 4 * n, 2)]
    shapes = vec.copy()
    for j in range(shapes.shape[1]):
        k = trans[np.argmax(np.abs(shapes[trans, j]))]
        shapes[:, j] /= shapes[k, j]
    # at rest the x/y pairs are degenerate and any combination is an eigenvector: no whirl sense to report
    whirl = [_whirl_sense(shapes[:, j], n) if omega > 0 else "--" for j in range(shapes.shape[1])]
    return ModalResult(
        speed_rpm=float(speed_rpm),
        frequencies_hz=lam.imag / (2 * np.pi),
        whirl=whirl,
        damping_ratios=-lam.real / np.abs(lam),
        eigenvalues=lam,
        shapes=shapes,
        model=m,
        rigid_body_motions=R.shape[1],
    )


@dataclass
class CampbellResult:
    """Natural frequencies against speed, split into forward and backward branches.

    Attributes
    ----------
    speeds_rpm : ndarray
    forward_hz, backward_hz : ndarray
        ``(len(speeds), n_modes)``: the k-th forward (backward) frequency at each speed.
    critical_speeds_rpm : dict
        ``{"FW": [...], "BW": [...]}``: where each branch crosses the 1x line ``f = speed / 60`` (NaN-free: a
        branch that does not cross inside the speed range is left out).
    """

    speeds_rpm: np.ndarray
    forward_hz: np.ndarray
    backward_hz: np.ndarray
    critical_speeds_rpm: dict[str, list[float]]


def _branches(r: ModalResult, n_modes: int) -> tuple[np.ndarray, np.ndarray]:
    fw: list[float] = []
    bw: list[float] = []
    for f, w in zip(r.frequencies_hz, r.whirl, strict=True):
        if w == "FW":
            fw.append(f)
        elif w == "BW":
            bw.append(f)
        else:  # degenerate pair at rest: the lower member continues the BW branch, the upper the FW branch
            (bw if len(bw) <= len(fw) else fw).append(f)
    if len(fw) < n_modes or len(bw) < n_modes:
        raise InputError(f"campbell: only {min(len(fw), len(bw))} modes per branch: allowed: n_modes <= that")
    return np.array(fw[:n_modes]), np.array(bw[:n_modes])


def _modal_at(m: LinearModel, how: str, speed_rpm: float, where: str) -> ModalResult:
    K, C = speed_matrices(m, how, speed_rpm, where)
    return _modes(m, speed_rpm, K, C)


def campbell(
    rotor_or_model: Rotor | LinearModel,
    speeds_rpm: Sequence[float] | np.ndarray,
    model: str = "lmm",
    journal: str | None = None,
    n_modes: int = 3,
) -> CampbellResult:
    """Campbell diagram and critical speeds (crossings of each branch with the 1x line).

    ``journal`` says how oil films enter, as in :func:`modal` (default: their stand-ins if every film has one, else
    every film linearised at each speed's static equilibrium, which needs speeds > 0). With the films linearised
    the forward crossings are the damped critical speeds (:func:`damped_critical_speeds` names their modes).

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> c = campbell(load_rotor("data/case1_friswell.toml"), np.linspace(0, 4000, 5), model="fem")
    >>> bool(np.all(np.diff(c.forward_hz[:, 0]) > 0)), bool(np.all(np.diff(c.backward_hz[:, 0]) < 0))
    (True, True)
    """
    speeds = checks.speeds(speeds_rpm, "campbell", zero=True, increasing=True, min_size=2)
    n_modes = checks.positive_int(n_modes, "campbell", "n_modes")
    m, how = _resolve(rotor_or_model, model, journal, "campbell")
    fw = np.zeros((len(speeds), n_modes))
    bw = np.zeros((len(speeds), n_modes))
    for i, s in enumerate(speeds):
        fw[i], bw[i] = _branches(_modal_at(m, how, s, "campbell"), n_modes)

    def branch(s: float, k: int, which: int) -> float:
        return _branches(_modal_at(m, how, s, "campbell"), n_modes)[which][k] - s / 60

    crit: dict[str, list[float]] = {"FW": [], "BW": []}
    for which, name, table in ((0, "FW", fw), (1, "BW", bw)):
        for k in range(n_modes):
            g = table[:, k] - speeds / 60
            for i in np.nonzero(np.sign(g[:-1]) * np.sign(g[1:]) < 0)[0]:
                crit[name].append(float(brentq(branch, speeds[i], speeds[i + 1], args=(k, which), xtol=1e-6)))
    return CampbellResult(speeds, fw, bw, crit)


@dataclass(frozen=True)
class CriticalSpeed:
    """A damped critical speed: a forward mode's damped natural frequency equals the running speed there.

    Attributes
    ----------
    speed_rpm : float
        Where (rev/min; the frequency is ``speed_rpm / 60`` Hz).
    mode : str
        ``"FW1"``, ``"FW2"``, ...: the k-th forward mode in ascending frequency at that speed.
    damping_ratio : float
        That mode's damping ratio there (a heavily damped crossing shows little or no resonance peak).
    """

    speed_rpm: float
    mode: str
    damping_ratio: float

    @property
    def frequency_hz(self) -> float:
        """The mode's damped natural frequency there, equal to the running speed (Hz)."""
        return self.speed_rpm / 60


def damped_critical_speeds(
    rotor_or_model: Rotor | LinearModel,
    speed_range_rpm: tuple[float, float],
    model: str = "lmm",
    journal: str | None = None,
    n_grid: int = 60,
) -> list[CriticalSpeed]:
    """Speeds where a forward mode's damped natural frequency equals the running speed (the 1x crossings).

    Modes are not tracked by number (with oil films, heavily damped journal modes overtake the others): the number
    of forward modes below the 1x line is counted on ``n_grid`` geometrically spaced speeds of the range, and each
    change is bisected to 1e-6 rev/min; the crossing mode is the forward one whose frequency is then within 1e-6 of
    the running speed (a mode that only appears, its damping ratio falling below modal's 0.99, is not a crossing).
    Oil films enter as ``journal`` says (:func:`modal`; for a rotor without stand-ins, every film linearised at each
    speed's static equilibrium). Two crossings within one grid interval would be missed.

    Returns
    -------
    list of CriticalSpeed
        In ascending speed; empty if no forward mode crosses the 1x line in the range. ``mode`` is the rank of the
        crossing mode among the forward modes at that speed (``"FW3"``: the third forward mode listed by
        :func:`modal` there).

    Examples
    --------
    The Jeffcott rotor on its two films: the disc's forward mode crosses 1x near 2,310 rev/min (listed after the two
    heavily damped journal modes):

    >>> from rotorlib import load_rotor
    >>> cs = damped_critical_speeds(load_rotor("data/jeffcott_two_journals.toml"), (500, 6000))
    >>> [(round(c.speed_rpm), c.mode, round(c.damping_ratio, 3)) for c in cs]
    [(2310, 'FW3', 0.044)]
    """
    lo, hi = checks.pair(speed_range_rpm, "damped_critical_speeds", "speed_range_rpm", increasing=True, low=0,
                         allowed="(low, high) in rev/min, 0 < low < high, finite")
    if lo <= 0:
        raise InputError(f"damped_critical_speeds: speed_range_rpm = {speed_range_rpm!r}: allowed: 0 < low < high")
    n_grid = checks.positive_int(n_grid, "damped_critical_speeds", "n_grid", low=2)
    m, how = _resolve(rotor_or_model, model, journal, "damped_critical_speeds")

    def forward(s: float) -> tuple[np.ndarray, np.ndarray]:
        r = _modal_at(m, how, s, "damped_critical_speeds")
        fw = np.array([w == "FW" for w in r.whirl], dtype=bool)
        return r.frequencies_hz[fw], r.damping_ratios[fw]

    def below(s: float) -> int:
        return int(np.sum(forward(s)[0] < s / 60))

    grid = np.geomspace(lo, hi, n_grid)
    counts = [below(s) for s in grid]
    out = []
    for i in np.flatnonzero(np.diff(counts) != 0):
        a, b, na = grid[i], grid[i + 1], counts[i]
        while b - a > 1e-6:
            mid = 0.5 * (a + b)
            if below(mid) == na:
                a = mid
            else:
                b = mid
        s = 0.5 * (a + b)
        f, zeta = forward(s)
        k = int(np.argmin(np.abs(f - s / 60))) if f.size else -1
        if k >= 0 and abs(f[k] - s / 60) <= 1e-6 * s / 60:
            out.append(CriticalSpeed(float(s), f"FW{k + 1}", float(zeta[k])))
    return out


# ---------------------------------------------------------------------------------------------------------------
# The references a sweep names its lines by (rotorlib.sweeps.Sweep.regimes)
# ---------------------------------------------------------------------------------------------------------------


def named_at_rest(rotor: Rotor) -> bool:
    """Whether a sweep of ``rotor`` names its motion by the paper's fn1 and fn2 at rest (``references="auto"``).

    The rule of :meth:`rotorlib.sweeps.Sweep.reference_rule`, read off the description instead of a sweep's
    record: one oil film with a constant spring stand-in (:func:`rotorlib.sweeps.sweep` records fn1 and fn2 at rest
    for it); any other rotor is named by its own modes at each speed. The explorer and the atlas name their regimes
    so.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> named_at_rest(load_rotor("data/rig.toml")), named_at_rest(load_rotor("data/jeffcott_two_journals.toml"))
    (True, False)
    """
    films = rotor.journals
    return len(films) == 1 and films[0].spring is not None and not films[0].spring.tabulated


def reference_frequencies(rotor: Rotor, model: str = "lmm") -> tuple[float, float]:
    """``fn_ref_hz``, the paper's (fn1, fn2): the first two natural frequencies at rest, films as stand-ins (Hz).

    Needs the stand-in (``spring``) of every film in the description; the rotor's own modes at speed, which need
    none, are :func:`mode_references`.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> [round(f, 1) for f in reference_frequencies(load_rotor("data/rig.toml"))]
    [28.6, 104.9]
    """
    f = modal(rotor, 0.0, model=model, journal="spring").frequencies_hz
    # at rest each lateral mode is an x/y pair: modes 1 and 2 are entries 0 and 2
    return float(f[0]), float(f[2])


class ModeLine(NamedTuple):
    """One mode of the rotor at a speed, as ``modes`` naming reads it (:func:`mode_references`)."""

    label: str  # "mode 1 FW": number within its whirl sense, ascending in frequency
    freq_hz: float  # damped natural frequency
    whirl: str  # "FW", "BW" or "--"
    real: float = float("nan")  # real part of the eigenvalue (1/s)


@dataclass(frozen=True)
class ModeReferences:
    """The rotor's modes at each speed of a sweep (:func:`mode_references`): what ``"modes"`` naming reads.

    Attributes
    ----------
    speeds_rpm : ndarray
    eigenvalues : ndarray
        ``(n_speeds, n_modes)`` complex eigenvalues (1/s) of the lowest underdamped modes, ascending in frequency;
        NaN where a speed has fewer.
    whirl : ndarray
        ``(n_speeds, n_modes)`` whirl sense of each, ``"FW"``, ``"BW"``, ``"--"`` (``""`` where NaN).
    """

    speeds_rpm: np.ndarray
    eigenvalues: np.ndarray
    whirl: np.ndarray

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Damped natural frequencies (Hz)."""
        return self.eigenvalues.imag / (2 * np.pi)

    def at(self, i: int) -> list[ModeLine]:
        """The modes at speed ``i``, each labelled by its number within its whirl sense: ``"mode 1 FW"``, ...

        Examples
        --------
        >>> refs = ModeReferences(np.array([3000.0]), np.array([[-1 + 150j, -2 + 160j, -1 + 600j]]),
        ...                       np.array([["BW", "FW", "FW"]], dtype=object))
        >>> [(m.label, round(m.freq_hz, 1)) for m in refs.at(0)]
        [('mode 1 BW', 23.9), ('mode 1 FW', 25.5), ('mode 2 FW', 95.5)]
        """
        seen: dict[str, int] = {}
        out = []
        for lam, w in zip(self.eigenvalues[i], self.whirl[i], strict=True):
            if not np.isfinite(lam) or not w:
                continue
            seen[w] = seen.get(w, 0) + 1
            out.append(ModeLine(f"mode {seen[w]} {w}", float(lam.imag / (2 * np.pi)), str(w), float(lam.real)))
        return out

    def to_plain(self) -> dict[str, Any]:
        """JSON form (a memo key)."""
        return {"speeds_rpm": self.speeds_rpm.tolist(), "re": np.real(self.eigenvalues).tolist(),
                "im": np.imag(self.eigenvalues).tolist(), "whirl": [list(map(str, w)) for w in self.whirl]}


def mode_references(rotor: Rotor, speeds_rpm, model: str = "lmm", n_modes: int = 8, *,
                    cache: bool = True) -> ModeReferences:
    """The rotor's own damped modes at each speed, every oil film linearised at that speed's static equilibrium.

    The references of ``"modes"`` naming (:meth:`rotorlib.sweeps.Sweep.regimes`):
    :func:`rotorlib.stability.stability_map`'s lowest ``n_modes`` underdamped modes, ascending in frequency,
    forward/backward tagged. No stand-in is used.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> refs = mode_references(load_rotor("data/rig.toml"), [12000], n_modes=4)
    >>> [(m.label, round(m.freq_hz, 1)) for m in refs.at(0)][:2]
    [('mode 1 BW', 26.1), ('mode 1 FW', 27.5)]
    """
    from .stability import stability_map  # stability builds on this module

    sm = stability_map(rotor, speeds_rpm, model, n_modes, cache=cache)
    return ModeReferences(np.asarray(sm.speeds_rpm, dtype=float), sm.eigenvalues, sm.whirl)
