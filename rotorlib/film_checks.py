"""Independent references for the short-bearing oil-film force, and the checks of the implementation against them.

* Ocvirk's closed-form static force (:func:`ocvirk_force`): at zero velocity Capone's dynamic pi film is Ocvirk's
  static one, so :func:`rotorlib.bearings.short.capone_force` must equal it at every position
  (:func:`ocvirk_comparison`).
* The force as the integral of the short-bearing pi-film pressure, derived from the Reynolds equation rather than
  from the paper's Eqs. (8)-(11) (:func:`pi_film_force`), at random states (:func:`random_film_states`,
  :func:`quadrature_difference`).

For the short bearing ``h^3 p_zz = 6 eta (Omega dh/dtheta + 2 dh/dt)`` with ``h = c (1 - x cos(theta) - y sin(theta))``
and ``p(+-L/2) = 0`` give the axially integrated pressure ``~ (Y cos(theta) - X sin(theta)) / H^3`` with
``X = x - 2 y'``, ``Y = y + 2 x'``; only its positive half acts (the film cavitates elsewhere), and the force on the
journal over sigma is ``f = -2 int [(Y cos(theta) - X sin(theta)) / H^3]_+ (cos(theta), sin(theta)) dtheta``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache

import numpy as np

from . import checks
from .bearings.short import capone_force
from .errors import InputError

__all__ = [
    "OcvirkComparison",
    "ocvirk_comparison",
    "ocvirk_force",
    "ocvirk_locus",
    "pi_film_force",
    "quadrature_difference",
    "random_film_states",
]


def ocvirk_force(x: float, y: float) -> np.ndarray:
    """Ocvirk's static short-bearing force over sigma on a journal at rest at ``(x, y)`` (over the clearance).

    Radial ``4 e^2 / (1 - e^2)^2`` inwards, tangential ``pi e / (1 - e^2)^1.5`` in the sense of rotation (the
    classical closed form, e.g. Friswell et al. 2010, *Dynamics of Rotating Machines*, Sect. 5.5).

    Examples
    --------
    >>> [round(float(v), 4) for v in ocvirk_force(0.0, -0.5)]    # below the centre: pushed up and along +x
    [2.4184, 1.7778]
    """
    e = math.hypot(x, y)
    if not 0 < e < 1:
        raise InputError(f"ocvirk_force: (x, y) = ({x!r}, {y!r}): allowed: 0 < eccentricity < 1")
    er, et = np.array([x, y]) / e, np.array([-y, x]) / e
    return -4 * e**2 / (1 - e**2) ** 2 * er + np.pi * e / (1 - e**2) ** 1.5 * et


def ocvirk_locus(eccentricities) -> tuple[np.ndarray, np.ndarray]:
    """The short bearing's static equilibrium locus ``(x, y)`` (over the clearance) under a load along -y.

    The attitude angle from the load line is ``atan(pi sqrt(1 - e^2) / (4 e))`` in the sense of rotation, so the
    journal sits at ``(e sin(phi), -e cos(phi))``: a semicircle-like curve from the bottom of the bearing (e -> 1)
    to its centre (e -> 0).

    Examples
    --------
    >>> x, y = ocvirk_locus([0.5])
    >>> bool(np.allclose(ocvirk_force(x[0], y[0]), [0.0, np.hypot(*ocvirk_force(x[0], y[0]))]))   # along +y
    True
    """
    e = np.asarray(eccentricities, dtype=float)
    if not np.all((e > 0) & (e < 1)):
        raise InputError(f"ocvirk_locus: eccentricities = {eccentricities!r}: allowed: values in (0, 1)")
    att = np.arctan2(np.pi * np.sqrt(1 - e**2), 4 * e)
    return e * np.sin(att), -e * np.cos(att)


@cache
def _gauss(n: int) -> tuple[np.ndarray, np.ndarray]:
    return np.polynomial.legendre.leggauss(n)


def pi_film_force(x: float, y: float, dx: float, dy: float, points: int = 400) -> np.ndarray:
    """The short-bearing force over sigma by Gauss-Legendre quadrature of the positive pressure (module docstring).

    ``Y cos(theta) - X sin(theta) = |w| sin(beta - theta)`` is positive on ``(beta - pi, beta)``, ``beta`` the angle
    of ``(X, Y)``: the quadrature runs over that half only, so the integrand is smooth and 400 points converge to
    rounding for eccentricities below 0.9.

    Examples
    --------
    At rest the quadrature is Ocvirk's closed form:

    >>> bool(np.allclose(pi_film_force(0.3, -0.4, 0.0, 0.0), ocvirk_force(0.3, -0.4), rtol=1e-12))
    True
    """
    points = checks.positive_int(points, "pi_film_force", "points")
    if not math.hypot(x, y) < 1:
        raise InputError(f"pi_film_force: (x, y) = ({x!r}, {y!r}): allowed: eccentricity < 1")
    X, Y = x - 2 * dy, y + 2 * dx
    beta = math.atan2(Y, X)
    lo, hi = beta - np.pi, beta
    nodes, weights = _gauss(points)
    th = 0.5 * (hi - lo) * nodes + 0.5 * (hi + lo)
    wq = 0.5 * (hi - lo) * weights
    c, s = np.cos(th), np.sin(th)
    p = (Y * c - X * s) / (1 - x * c - y * s) ** 3
    return np.array([-2 * np.sum(wq * p * c), -2 * np.sum(wq * p * s)])


def random_film_states(n: int, seed: int = 2024, e_max: float = 0.9) -> tuple[np.ndarray, ...]:
    """Random journal states ``(x, y, dx, dy)`` (over the clearance, velocities per tau), three kinds in equal odds.

    Positions uniform over the disc ``e < e_max``; then one of: velocities from 1e-3 to 10 in random directions;
    states near half-speed whirl (``|w| = |(x - 2 y', y + 2 x')|`` from 1e-8 to 1e-2); strong radial squeeze (1 to 20,
    either sign). The generator is numpy's ``default_rng(seed)``: the same seed gives the same states.

    Examples
    --------
    >>> x, y, dx, dy = random_film_states(1000)
    >>> x.shape, bool(np.all(np.hypot(x, y) < 0.9))
    ((1000,), True)
    """
    n = checks.positive_int(n, "random_film_states", "n")
    if not 0 < e_max < 1:
        raise InputError(f"random_film_states: e_max = {e_max!r}: allowed: 0 < e_max < 1")
    rng = np.random.default_rng(seed)
    e_r = e_max * np.sqrt(rng.uniform(size=n))
    psi = rng.uniform(0, 2 * np.pi, n)
    xs, ys = e_r * np.cos(psi), e_r * np.sin(psi)
    kind = rng.integers(0, 3, n)
    vel = rng.normal(size=(2, n)) * 10.0 ** rng.uniform(-3, 1, n)
    tiny = 10.0 ** rng.uniform(-8, -2, n)
    ang = rng.uniform(0, 2 * np.pi, n)
    squeeze = rng.choice([-1, 1], n) * 10.0 ** rng.uniform(0, 1.3, n)
    dxs = np.select([kind == 1, kind == 2], [-ys / 2 + tiny * np.sin(ang) / 2, squeeze * np.cos(psi)], vel[0])
    dys = np.select([kind == 1, kind == 2], [xs / 2 - tiny * np.cos(ang) / 2, squeeze * np.sin(psi)], vel[1])
    return xs, ys, dxs, dys


def quadrature_difference(x, y, dx, dy, points: int = 400) -> float:
    """Largest ``|f - f_quadrature| / |f_quadrature|`` of :func:`~rotorlib.bearings.short.capone_force` over states.

    Examples
    --------
    >>> quadrature_difference(*random_film_states(50)) < 1e-8
    True
    """
    xs, ys, dxs, dys = (np.atleast_1d(np.asarray(v, dtype=float)) for v in (x, y, dx, dy))
    fx, fy = capone_force(xs, ys, dxs, dys)
    worst = 0.0
    for i, s in enumerate(zip(xs, ys, dxs, dys, strict=True)):
        q = pi_film_force(*s, points=points)
        worst = max(worst, float(np.hypot(fx[i] - q[0], fy[i] - q[1]) / np.hypot(*q)))
    return worst


@dataclass
class OcvirkComparison:
    """Capone's force at rest against Ocvirk's closed form, over eccentricities and angular positions.

    Attributes
    ----------
    eccentricity : ndarray
        ``(n,)`` eccentricity ratios.
    angles : ndarray
        Angular positions psi (rad) of the journal centre, from +x.
    relative_difference : ndarray
        ``(n,)`` worst over the angles of ``max |f - f_Ocvirk| / max |f_Ocvirk|`` (components).
    radial, tangential : ndarray
        ``(n,)`` rotorlib's force (over sigma) inwards and in the sense of rotation, at psi = 0 (the +x axis).
    radial_ocvirk, tangential_ocvirk : ndarray
        ``(n,)`` the closed form's, ``4 e^2 / (1 - e^2)^2`` and ``pi e / (1 - e^2)^1.5``.
    """

    eccentricity: np.ndarray
    angles: np.ndarray
    relative_difference: np.ndarray
    radial: np.ndarray
    tangential: np.ndarray
    radial_ocvirk: np.ndarray
    tangential_ocvirk: np.ndarray

    @property
    def worst(self) -> float:
        """Largest relative difference over every eccentricity and angle."""
        return float(self.relative_difference.max())


def ocvirk_comparison(eccentricities, angles=None) -> OcvirkComparison:
    """Compare :func:`~rotorlib.bearings.short.capone_force` at rest with :func:`ocvirk_force`.

    Parameters
    ----------
    eccentricities
        Eccentricity ratios in (0, 1).
    angles
        Angular positions (rad); default psi = 0 and pi/2 (where the printed Eq. (12) breaks: ``Y = 0``, ``X = 0``)
        and seven between 0.3 and 2 pi - 0.3. psi = 0 is added if missing (the radial and tangential parts are
        taken there).

    Examples
    --------
    >>> c = ocvirk_comparison([0.1, 0.5, 0.9])
    >>> c.angles.size, c.worst < 1e-10
    (9, True)
    """
    ecc = np.asarray(eccentricities, dtype=float)
    if ecc.ndim != 1 or ecc.size == 0 or not np.all((ecc > 0) & (ecc < 1)):
        raise InputError(f"ocvirk_comparison: eccentricities = {eccentricities!r}: allowed: values in (0, 1)")
    psis = np.r_[0.0, np.pi / 2, np.linspace(0.3, 2 * np.pi - 0.3, 7)] if angles is None else np.asarray(
        angles, dtype=float)
    if not np.any(psis == 0.0):
        psis = np.r_[0.0, psis]
    rad, tan, err = np.empty_like(ecc), np.empty_like(ecc), np.zeros_like(ecc)
    for i, ev in enumerate(ecc):
        for psi in psis:
            er, et = np.array([np.cos(psi), np.sin(psi)]), np.array([-np.sin(psi), np.cos(psi)])
            f = np.array(capone_force(ev * er[0], ev * er[1], 0.0, 0.0))
            ref = ocvirk_force(ev * er[0], ev * er[1])
            err[i] = max(err[i], np.abs(f - ref).max() / np.abs(ref).max())
            if psi == 0.0:
                rad[i], tan[i] = -f @ er, f @ et
    return OcvirkComparison(ecc, psis, err, rad, tan, 4 * ecc**2 / (1 - ecc**2) ** 2,
                            np.pi * ecc / (1 - ecc**2) ** 1.5)
