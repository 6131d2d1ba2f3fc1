"""Local criticality of the Hopf point of a balanced rotor on oil films: the first Lyapunov coefficient.

The balanced rotor's static equilibrium loses stability at the linear threshold speed
(:func:`rotorlib.stability.threshold_speed`) through a pair of eigenvalues ``+-i omega`` crossing the imaginary axis:
a Hopf point. Whether the limit cycle born there exists above the threshold and is stable (supercritical: the whirl
grows gently from zero as the speed rises) or exists below it and is unstable (subcritical: a jump to a large orbit
at the threshold, and a hysteresis on the way down) is decided locally by the sign of the first Lyapunov coefficient
``l1`` (Kuznetsov, *Elements of Applied Bifurcation Theory*, 3rd ed., Sects. 3.5 and 5.4). This module computes it,
independently of any time integration or continuation, for any rotor a file describes (any number of oil films).

The vector field
----------------
A balanced rotor at speed Omega, state ``X = (q, dq/dt)`` in SI units (m, rad; m/s, rad/s), time in seconds:

``M q'' + (C + Omega J) q' + K q = F_static + sum_j F_j``,

``F_j = sigma_j(Omega) f_j(x/c_j, y/c_j, x'/(c_j Omega), y'/(c_j Omega))`` on film j's x and y DOFs
(:meth:`~rotorlib.model.LinearModel.film_dofs`), ``f_j`` its model's force over sigma
(:func:`rotorlib.bearings.film_model`), ``K``, ``C`` the model's at that speed (linear bearings tabulated against
speed included: ``K_at``, ``C_at``). This is the field :mod:`rotorlib.newmark` integrates (there in ``tau = Omega t``
and over the clearance) and :func:`rotorlib.film_coefficients.journal_matrices` linearises (``K_j = -(sigma_j / c_j)
df/d(x, y)``, ``C_j = -(sigma_j / (c_j Omega)) df/d(x', y')``): :class:`BalancedField` builds it,
:meth:`BalancedField.jacobian` has the eigenvalues of :func:`rotorlib.stability.eigenvalues` (tested).

The first Lyapunov coefficient
------------------------------
The field's normal form ``z' = (alpha + i omega) z + c1 |z|^2 z + ...`` at the critical pair, with
``l1 = Re(c1) / omega`` (``l1 < 0`` supercritical, ``l1 > 0`` subcritical), is computed by Kuznetsov's invariant
formula (Sect. 5.4; :func:`rotorlib.normal_form.first_lyapunov`, generic). A limit cycle ``|z| = r`` exists where
``alpha + Re(c1) r^2 = 0``, i.e. near the Hopf speed ``speed - speed_H ~= -omega l1 r^2 / (d alpha / d speed)``;
it whirls at ``omega + (d omega / d speed)(speed - speed_H) + Im(c1) r^2``. (With ``l1 = Re(c1) / omega`` the
cycle condition reads ``alpha = -omega l1 r^2``; ``alpha = -l1 r^2`` holds for ``Re(c1)`` in place of ``l1``.)

Units. Time is in seconds (``omega`` in rad/s, ``c1`` in 1/s); ``l1`` does not depend on the unit of time (``Re c1``
and ``omega`` scale alike) but, through ``<q, q> = 1``, on the scale of the state. It is computed in the coordinates
``xi = (q / c, (dq/dt) / (c omega_H))``, ``c`` the first film's clearance (m) and ``omega_H`` the critical whirl
(rad/s): every translation in units of ``c``, so ``r`` is in units of ``c`` and ``l1`` is a pure number when the
critical mode moves translations only (the rigid rotor, whose ``l1`` then depends on the static eccentricity ratio
alone: :func:`rigid_rotor_criticality`). A rotation (rad) enters ``xi`` as ``theta / c`` (per metre of clearance),
so for a flexible rotor the size of ``l1`` is tied to that choice; its sign, the branch and the orbits are not.
:meth:`HopfPoint.orbit_radius` turns ``r`` into the orbit at each film over its own clearance, :attr:`HopfPoint.k2`
into the slope of the branch ``speed ~= speed_H + k2 a^2`` against the largest journal orbit radius ``a`` over its
clearance: measurable quantities, independent of the scaling. The description's unbalance is ignored: the field is
that of the balanced rotor (integrate ``rotor.replace(unbalances=())`` to compare).

Only the films are nonlinear, so ``B`` and ``C`` act on each film's four inputs ``(x, y, x', y')``; they are the
derivatives of the film model's analytic Jacobian (``FilmModel.jacobian``) by centred finite differences in the
film's dimensionless frame (``B``: one difference, ``C``: two), with the step ``step * min(e, 1 - e)`` (``e`` the
film's static eccentricity ratio: the distance to the bearing wall, and to the centre, where Capone's force has a
cone, ``w = 0``); complex arguments enter by multilinearity of the symmetrised tensors. The truncation error is
``O(step^2)`` and is measured by halving the step (:attr:`HopfPoint.l1_step_change`).

The literature on the rigid rotor on short bearings
----------------------------------------------------
(What was found and read for this module, 2026-12-20: the abstracts on the ASME Digital Collection's article pages,
an ISI record of Deepak & Noah (acnpsearch.unibo.it) and the reference list of Wang & Khonsari 2006b; the papers
themselves were not available here.)

* Myers, C. J., 1984, "Bifurcation Theory Applied to Oil Whirl in Plain Cylindrical Journal Bearings", ASME J. Appl.
  Mech. 51, 244-250 (title and pages from the reference list of Wang & Khonsari 2006b): the abstract (ASME digital
  collection) says that Hopf bifurcation theory describes the small-amplitude periodic solutions near the speed at
  which the equilibrium becomes unstable, supported by a numerical investigation; it does not state the criticality
  against eccentricity.
* Hollis, P. and Taylor, D. L., 1986, "Hopf Bifurcation to Limit Cycles in Fluid Film Bearings", ASME J. Tribol. 108,
  184-189 (reference list of Wang & Khonsari 2006b); no abstract found.
* Deepak, J. C. and Noah, S. T., 1998, "Experimental Verification of Subcritical Whirl Bifurcation of a Rotor
  Supported on a Fluid Film Bearing", ASME J. Tribol. 120(3), 605-609 (abstract, ISI record): experiments on a short
  fluid-film bearing with a single-disc rotor verified that the bearing can lose stability through either a
  subcritical or a supercritical bifurcation (a gradual growth of the cycle, or a sudden jump to a large one, with
  instability below the threshold after a perturbation), depending on load, speed and imbalance.
* Wang, J. and Khonsari, M., 2006a, "On the Hysteresis Phenomenon Associated With Instability of Rotor-Bearing
  Systems", ASME J. Tribol. 128(1), 188 (abstract): the hysteresis is predicted with Hopf bifurcation theory, its
  existence depends on the operating parameters (oil viscosity studied), confirmed by experiments.
* Wang & Khonsari, 2006b, "Bifurcation Analysis of a Flexible Rotor Supported by Two Fluid-Film Journal Bearings",
  ASME J. Tribol. 128(3), 594 (abstract): for short bearings two bifurcation regions exist if the dimensionless rotor
  stiffness is at least 4.3 and three below it.

None of the abstracts found states at which eccentricity ratio (or Sommerfeld number) the criticality of the rigid
rotor on short bearings changes. Unverified (a recollection, confirmed by no source found here, and not precise
enough to give a number): that it is subcritical at light loads (small eccentricity, large Sommerfeld number) and
supercritical at heavier ones.

Computed here (:func:`rigid_rotor_criticality`, Capone's short film with its pi film): subcritical below the static
eccentricity ratio 0.1411 (``S (L/D)^2`` above about 0.68), supercritical from there up to the limit of stability
(0.756); checked by time integration on either side (``tests/test_hopf.py``). The rig (flexible, e = 0.603 at its
threshold) is subcritical.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq

from . import checks
from .bearings import film_model
from .bearings.short import _ocvirk_load, sigma_of
from .description import JournalBearing, Rotor
from .errors import InputError
from .film_coefficients import RPM
from .model import LinearModel
from .normal_form import NormalForm, first_lyapunov
from .stability import (
    Threshold,
    _eccentricities,
    rigid_rotor_model,
    rigid_rotor_threshold,
    rigid_speed_bar,
    threshold_speed,
)
from .statics import _film_model, static_equilibrium

__all__ = [
    "BalancedField",
    "HopfPoint",
    "RigidCriticality",
    "balanced_field",
    "hopf_point",
    "rigid_hopf",
    "rigid_rotor_criticality",
]

#: default finite-difference step of the film's second and third derivatives, relative to min(e, 1 - e)
FD_STEP = 1e-3
#: relative step (of the speed) of the centred differences of the eigenvalue against speed
SPEED_STEP = 1e-4


# ---------------------------------------------------------------------------------------------------------------
# 1. The balanced rotor's vector field
# ---------------------------------------------------------------------------------------------------------------


def _sym2(T: np.ndarray) -> np.ndarray:
    """Symmetrise ``T[i, k, l]`` over ``(k, l)``."""
    return 0.5 * (T + T.transpose(0, 2, 1))


def _sym3(T: np.ndarray) -> np.ndarray:
    """Symmetrise ``T[i, k, l, m]`` over ``(k, l, m)``."""
    perms = ((1, 2, 3), (1, 3, 2), (2, 1, 3), (2, 3, 1), (3, 1, 2), (3, 2, 1))
    return sum(T.transpose(0, *p) for p in perms) / 6.0


def _film_derivatives(model_name: str, z0: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    """Second and third derivatives of a film model's force over sigma at ``z0 = (x, y, x', y')`` (dimensionless).

    ``f2[i, k, l] = d^2 f_i / dz_k dz_l`` by one centred difference of the analytic Jacobian (step ``h``),
    ``f3[i, k, l, m]`` by a second one (``J(z + h e_l) - 2 J(z) + J(z - h e_l)`` on the diagonal, the four-point
    mixed difference off it), both symmetrised; truncation ``O(h^2)``.
    """
    fm = film_model(model_name)
    eye = np.eye(4)
    pts = [z0]
    for a in range(4):
        pts += [z0 + h * eye[a], z0 - h * eye[a]]
    pairs = [(a, b) for a in range(4) for b in range(a + 1, 4)]
    for a, b in pairs:
        pts += [z0 + h * (eye[a] + eye[b]), z0 + h * (eye[a] - eye[b]), z0 - h * (eye[a] - eye[b]),
                z0 - h * (eye[a] + eye[b])]
    P = np.array(pts)
    _, Jac = fm.jacobian(P[:, 0], P[:, 1], P[:, 2], P[:, 3])  # (npts, 2, 4)
    J0 = Jac[0]
    f2 = np.empty((2, 4, 4))
    f3 = np.empty((2, 4, 4, 4))
    for a in range(4):
        Jp, Jm = Jac[1 + 2 * a], Jac[2 + 2 * a]
        f2[:, :, a] = (Jp - Jm) / (2 * h)
        f3[:, :, a, a] = (Jp - 2 * J0 + Jm) / h**2
    for n_pair, (a, b) in enumerate(pairs):
        j = 9 + 4 * n_pair
        d = (Jac[j] - Jac[j + 1] - Jac[j + 2] + Jac[j + 3]) / (4 * h**2)
        f3[:, :, a, b] = f3[:, :, b, a] = d
    return _sym2(f2), _sym3(f3)


@dataclass
class BalancedField:
    """The vector field of a balanced rotor on its oil films at one speed (module docstring), state ``(q, q')`` in
    SI units, time in seconds.

    Attributes
    ----------
    model : LinearModel
        Built with ``journal="oil"``.
    speed_rpm, omega : float
        Speed (rev/min) and spin (rad/s).
    equilibrium : ndarray
        ``(2 n_dof,)`` the static equilibrium ``(q0, 0)`` (:func:`rotorlib.statics.static_equilibrium`).
    eccentricities : ndarray
        Each film's static eccentricity ratio.
    step : float
        Finite-difference step of the film derivatives relative to ``min(e, 1 - e)`` of each film.
    """

    model: LinearModel
    speed_rpm: float
    omega: float
    equilibrium: np.ndarray
    eccentricities: np.ndarray
    step: float
    # the linear part (K_at, C_at + Omega J), the static force, each film's sigma, DOFs and force derivatives
    _K: np.ndarray = field(repr=False)
    _D: np.ndarray = field(repr=False)
    _F: np.ndarray = field(repr=False)
    _sig: np.ndarray = field(repr=False)
    _dofs: list = field(repr=False)
    _f2: list = field(repr=False)
    _f3: list = field(repr=False)

    @property
    def n(self) -> int:
        """Number of DOFs (the state has ``2 n``)."""
        return self.model.n_dof

    def _film_inputs(self, X: np.ndarray, j: int) -> np.ndarray:
        """Film ``j``'s ``(x, y, x', y')`` in its dimensionless frame (velocities per ``tau``) from a state."""
        ix, iy = self._dofs[j]
        c = self.model.films[j].clearance
        n = self.n
        return np.array([X[ix] / c, X[iy] / c, X[n + ix] / (c * self.omega), X[n + iy] / (c * self.omega)])

    def _scales(self, j: int) -> np.ndarray:
        """``d z / d (x, y, x', y')`` of film ``j`` (physical to dimensionless inputs)."""
        c = self.model.films[j].clearance
        return np.array([1 / c, 1 / c, 1 / (c * self.omega), 1 / (c * self.omega)])

    def _film_rows(self, X) -> list[np.ndarray]:
        """Each film's 4 state entries (x, y, x', y') in SI units (any dtype)."""
        n = self.n
        return [np.array([X[ix], X[iy], X[n + ix], X[n + iy]]) for ix, iy in self._dofs]

    def rhs(self, t: float, X: np.ndarray) -> np.ndarray:
        """``dX/dt`` (``t`` is unused: the balanced rotor is autonomous), for ``scipy.integrate.solve_ivp``."""
        n = self.n
        X = np.asarray(X, dtype=float)
        F = self._F - self._K @ X[:n] - self._D @ X[n:]
        for j, jb in enumerate(self.model.films):
            z = self._film_inputs(X, j)
            fx, fy = film_model(jb.model).force(*z)
            ix, iy = self._dofs[j]
            F[ix] += self._sig[j] * float(fx)
            F[iy] += self._sig[j] * float(fy)
        return np.concatenate([X[n:], np.linalg.solve(self.model.M, F)])

    def jacobian(self, X: np.ndarray | None = None) -> np.ndarray:
        """``d(dX/dt)/dX`` (``(2n, 2n)``, 1/s) at a state, by default at the equilibrium."""
        n = self.n
        X = self.equilibrium if X is None else np.asarray(X, dtype=float)
        dF = np.zeros((n, 2 * n))
        dF[:, :n] = -self._K
        dF[:, n:] = -self._D
        for j, jb in enumerate(self.model.films):
            z = self._film_inputs(X, j)
            _, Jz = film_model(jb.model).jacobian(*z)
            Js = self._sig[j] * Jz * self._scales(j)[None, :]  # (2, 4): d F / d (x, y, x', y')
            ix, iy = self._dofs[j]
            cols = [ix, iy, n + ix, n + iy]
            dF[np.ix_([ix, iy], cols)] += Js
        A = np.zeros((2 * n, 2 * n))
        A[:n, n:] = np.eye(n)
        A[n:] = np.linalg.solve(self.model.M, dF)
        return A

    def second(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``B(u, v)``: the second derivative of the field at the equilibrium (complex arguments allowed)."""
        n = self.n
        F = np.zeros(n, dtype=complex)
        for j, (U, V) in enumerate(zip(self._film_rows(u), self._film_rows(v), strict=True)):
            s = self._scales(j)
            out = self._sig[j] * np.einsum("ikl,k,l->i", self._f2[j], s * U, s * V)
            ix, iy = self._dofs[j]
            F[ix] += out[0]
            F[iy] += out[1]
        return np.concatenate([np.zeros(n, dtype=complex), np.linalg.solve(self.model.M, F)])

    def third(self, u: np.ndarray, v: np.ndarray, w: np.ndarray) -> np.ndarray:
        """``C(u, v, w)``: the third derivative of the field at the equilibrium (complex arguments allowed)."""
        n = self.n
        F = np.zeros(n, dtype=complex)
        rows = zip(self._film_rows(u), self._film_rows(v), self._film_rows(w), strict=True)
        for j, (U, V, W) in enumerate(rows):
            s = self._scales(j)
            out = self._sig[j] * np.einsum("iklm,k,l,m->i", self._f3[j], s * U, s * V, s * W)
            ix, iy = self._dofs[j]
            F[ix] += out[0]
            F[iy] += out[1]
        return np.concatenate([np.zeros(n, dtype=complex), np.linalg.solve(self.model.M, F)])


def _oil_model(rotor: Rotor | LinearModel, model: str, where: str) -> LinearModel:
    return _film_model(rotor, model, where, "so its field is linear and has no Hopf normal form")


def balanced_field(rotor: Rotor | LinearModel, speed_rpm: float, model: str = "lmm",
                   step: float = FD_STEP) -> BalancedField:
    """The balanced rotor's vector field at a speed, about its static equilibrium (module docstring).

    Parameters
    ----------
    rotor, model
        A description with oil films, built as ``model`` (``"lmm"`` or ``"fem"``) with them, or a model built with
        ``journal="oil"``.
    speed_rpm
        Speed (rev/min, > 0).
    step
        Finite-difference step of the film's second and third derivatives, relative to ``min(e, 1 - e)``.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> f = balanced_field(load_rotor("data/rig.toml"), 3000)
    >>> f.jacobian().shape, float(np.abs(f.rhs(0.0, f.equilibrium)).max()) < 1e-8 * 9.81   # at rest (m/s^2)
    ((40, 40), True)
    """
    m = _oil_model(rotor, model, "balanced_field")
    speed_rpm = checks.speed_rpm(speed_rpm, "balanced_field")
    step = checks.finite(step, "balanced_field", "step", low=0, high=0.1, low_open=True,
                         allowed="a relative finite-difference step in (0, 0.1]")
    omega = speed_rpm * RPM
    eq = static_equilibrium(m, speed_rpm)
    n = m.n_dof
    X0 = np.concatenate([eq.q, np.zeros(n)])
    sig = np.array([film_model(j.model).scale(j, omega) for j in m.films])
    f2, f3 = [], []
    for k, jb in enumerate(m.films):
        e = float(eq.eccentricities[k])
        z0 = np.array([eq.positions[k, 0] / jb.clearance, eq.positions[k, 1] / jb.clearance, 0.0, 0.0])
        a, b = _film_derivatives(jb.model, z0, step * min(e, 1 - e))
        f2.append(a)
        f3.append(b)
    return BalancedField(m, float(speed_rpm), omega, X0, np.asarray(eq.eccentricities, dtype=float), float(step),
                         m.K_at(speed_rpm), m.C_at(speed_rpm) + omega * m.J, m.static_force(), sig,
                         m.film_dofs(), f2, f3)


# ---------------------------------------------------------------------------------------------------------------
# 2. The Hopf point of a rotor
# ---------------------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class HopfPoint:
    """The Hopf point of a balanced rotor's static equilibrium and its local limit-cycle branch.

    Attributes
    ----------
    speed_rpm : float
        Hopf speed (the threshold refined by Newton's method on the real part of the critical eigenvalue).
    threshold_rpm : float
        The linear threshold it started from (:func:`rotorlib.stability.threshold_speed` or the one given).
    eigenvalue : complex
        Critical eigenvalue there (1/s; real part ~0).
    whirl_hz : float
        ``Im(eigenvalue) / 2 pi``.
    growth_slope : float
        Transversality ``d Re(lambda) / d speed`` (1/s per rev/min), a centred difference with :attr:`slope_step_rpm`.
    frequency_slope : float
        ``d Im(lambda) / d speed`` (rad/s per rev/min), the same difference.
    slope_step_rpm : float
        Half-width of the centred differences (rev/min).
    normal_form : NormalForm
        In the coordinates ``xi = (q / c, q' / (c omega_H))`` (``c`` = :attr:`clearance_m`), time in seconds:
        ``q``, ``p`` are the state-space eigenvectors there, ``c1`` in 1/s, ``l1`` dimensionless.
    l1 : float
        First Lyapunov coefficient (dimensionless, as above).
    l1_step_change : float
        ``l1`` with the finite-difference step halved, less ``l1``: the truncation error (the error of ``l1`` is
        about a third of it for an ``O(h^2)`` difference).
    step : float
        The finite-difference step (relative to ``min(e, 1 - e)`` of each film).
    clearance_m : float
        ``c``: the first film's clearance, the unit of ``r``.
    film_names : tuple of str
    film_clearances_m : tuple of float
    film_dofs : tuple of (int, int)
    eccentricities : tuple of float
        Each film's static eccentricity ratio at the Hopf speed.
    other_unstable : int
        Eigenvalues other than the critical pair with a positive real part there (0 for the loss of stability of
        a stable equilibrium).
    """

    speed_rpm: float
    threshold_rpm: float
    eigenvalue: complex
    whirl_hz: float
    growth_slope: float
    frequency_slope: float
    slope_step_rpm: float
    normal_form: NormalForm
    l1: float
    l1_step_change: float
    step: float
    clearance_m: float
    film_names: tuple[str, ...]
    film_clearances_m: tuple[float, ...]
    film_dofs: tuple[tuple[int, int], ...]
    eccentricities: tuple[float, ...]
    other_unstable: int

    @property
    def omega(self) -> float:
        """Critical whirl (rad/s)."""
        return self.normal_form.omega

    @property
    def c1(self) -> complex:
        """Cubic normal-form coefficient (1/s; ``r`` in units of :attr:`clearance_m`)."""
        return self.normal_form.c1

    @property
    def criticality(self) -> str:
        """``"subcritical"`` (l1 > 0: an unstable cycle below the Hopf speed when ``growth_slope > 0``) or
        ``"supercritical"`` (l1 < 0: a stable cycle above it)."""
        return "subcritical" if self.l1 > 0 else "supercritical"

    def orbit_radius(self, r) -> np.ndarray:
        """Largest radius of each film's orbit over its own clearance for a cycle of amplitude ``r`` (leading order).

        At film j the journal moves by ``2 Re(z q_j)``, ``q_j`` its ``(x, y)`` entries of ``q`` (in units of
        ``c``), an ellipse of semi-major axis ``r sqrt(2 (|q_j|^2 + |q_j . q_j|))``.

        Returns
        -------
        ndarray
            ``shape(r) + (n_films,)``.
        """
        return np.multiply.outer(np.asarray(r, dtype=float), self._radius_factors())

    def peak_to_peak(self, r) -> np.ndarray:
        """Peak-to-peak x and y of each film's orbit over its own clearance, ``shape(r) + (n_films, 2)``."""
        q = self.normal_form.q
        f = np.array([[4 * abs(q[ix]), 4 * abs(q[iy])] for ix, iy in self.film_dofs])
        f *= (self.clearance_m / np.array(self.film_clearances_m))[:, None]
        return np.multiply.outer(np.asarray(r, dtype=float), f)

    def _radius_factors(self) -> np.ndarray:
        q = self.normal_form.q
        out = []
        for (ix, iy), c in zip(self.film_dofs, self.film_clearances_m, strict=True):
            qj = np.array([q[ix], q[iy]])
            out.append(math.sqrt(2 * (np.vdot(qj, qj).real + abs(qj @ qj))) * self.clearance_m / c)
        return np.array(out)

    @property
    def k2(self) -> float:
        """Slope of the branch ``speed ~= speed_H + k2 a^2`` (rev/min), ``a`` the largest journal orbit radius over
        its clearance (:meth:`orbit_radius`, the largest of the films): positive supercritical, negative
        subcritical (for ``growth_slope > 0``)."""
        kappa = float(self._radius_factors().max())
        return -self.c1.real / (self.growth_slope * kappa**2)

    def speed_at(self, a) -> np.ndarray:
        """Speed (rev/min) of the cycle whose largest journal orbit radius is ``a`` (over its clearance)."""
        return self.speed_rpm + self.k2 * np.asarray(a, dtype=float) ** 2

    def amplitude(self, speed_rpm) -> np.ndarray:
        """Largest journal orbit radius over its clearance of the cycle at a speed (leading order), on the side of
        the Hopf speed where the cycle branches off (below it when subcritical, above when supercritical)."""
        ds = np.asarray(speed_rpm, dtype=float) - self.speed_rpm
        a2 = ds / self.k2
        if np.any(a2 < 0):
            side = "below" if self.k2 < 0 else "above"
            bad = float(np.atleast_1d(np.asarray(speed_rpm, dtype=float))[np.atleast_1d(a2) < 0][0])
            raise InputError(f"HopfPoint.amplitude: speed {bad:g} rev/min: the {self.criticality} cycle branches off "
                             f"{side} the Hopf speed {self.speed_rpm:.6g} rev/min: allowed: speeds {side} it")
        return np.sqrt(a2)

    def whirl_hz_at(self, a) -> np.ndarray:
        """Whirl frequency (Hz) on the cycle of largest orbit radius ``a``: ``omega + omega' ds + Im(c1) r^2``."""
        a = np.asarray(a, dtype=float)
        r2 = (a / float(self._radius_factors().max())) ** 2
        ds = self.k2 * a**2
        return (self.omega + self.frequency_slope * ds + self.c1.imag * r2) / (2 * np.pi)

    def cycle_state(self, r: float, phase: float = 0.0) -> np.ndarray:
        """State ``(q, q')`` (SI) on the leading-order cycle ``x0 + 2 Re(r e^(i phase) q)`` *relative to the
        equilibrium*: add it to the equilibrium state to start an integration on the predicted cycle (of the rotor
        without its unbalance)."""
        xi = 2 * (r * np.exp(1j * phase) * self.normal_form.q).real
        n = xi.size // 2
        return np.concatenate([xi[:n] * self.clearance_m, xi[n:] * self.clearance_m * self.omega])


def _critical(f: BalancedField, near: complex | None) -> tuple[complex, np.ndarray]:
    lam = np.linalg.eigvals(f.jacobian())
    if near is None:
        upper = np.flatnonzero(lam.imag > 0)
        i = int(upper[np.argmax(lam[upper].real)])
    else:
        i = int(np.argmin(np.abs(lam - near)))
    return complex(lam[i]), lam


def _scaled(f: BalancedField, c: float, w: float):
    """``A``, ``B``, ``C`` of the field in ``xi = (q / c, q' / (c w))``."""
    n = f.n
    s = np.concatenate([np.full(n, c), np.full(n, c * w)])
    A = f.jacobian() * s[None, :] / s[:, None]

    def B(u, v):
        return f.second(s * u, s * v) / s

    def C(u, v, x):
        return f.third(s * u, s * v, s * x) / s

    return A, B, C


def _hopf_at(m: LinearModel, speed_rpm: float, near_hz: float | None, step: float, threshold_rpm: float,
             where: str) -> HopfPoint:
    """Refine the Hopf speed from ``speed_rpm`` and compute the normal form there."""
    near = None if near_hz is None else 2j * np.pi * near_hz
    s = float(speed_rpm)
    ds = SPEED_STEP * s
    for _ in range(4):  # Newton on Re(lambda): the threshold's root is within 1e-3 rev/min, one step converges
        lam, _ = _critical(balanced_field(m, s, step=step), near)
        lp, _ = _critical(balanced_field(m, s + ds, step=step), lam)
        lm, _ = _critical(balanced_field(m, s - ds, step=step), lam)
        slope = (lp - lm) / (2 * ds)
        if not slope.real > 0:
            raise InputError(f"{m.rotor.name}: {where}: the critical eigenvalue at {s:.6g} rev/min does not cross "
                             f"the imaginary axis upwards (d Re / d speed = {slope.real:.3g} 1/s per rev/min): "
                             "allowed: a threshold where the equilibrium loses stability as the speed rises")
        s_new = s - lam.real / slope.real
        near = lam
        done = abs(s_new - s) < 1e-9 * s
        s = s_new
        if done:
            break
    else:
        raise InputError(f"{m.rotor.name}: {where}: Newton's method on the real part of the critical eigenvalue did "
                         f"not settle from {speed_rpm:.6g} rev/min (last step to {s:.6g}): allowed: a threshold where "
                         "one pair of eigenvalues crosses the imaginary axis")
    f = balanced_field(m, s, step=step)
    lam, all_lam = _critical(f, near)
    c = m.films[0].clearance
    w = lam.imag
    nf = first_lyapunov(*_scaled(f, c, w), eigenvalue=lam)
    half = balanced_field(m, s, step=step / 2)
    nf2 = first_lyapunov(*_scaled(half, c, w), eigenvalue=lam)
    others = int(np.sum(all_lam.real > 0)) - int(lam.real > 0) * 2
    return HopfPoint(
        speed_rpm=s, threshold_rpm=float(threshold_rpm), eigenvalue=lam, whirl_hz=w / (2 * np.pi),
        growth_slope=float(slope.real), frequency_slope=float(slope.imag), slope_step_rpm=ds, normal_form=nf,
        l1=nf.l1, l1_step_change=nf2.l1 - nf.l1, step=step, clearance_m=c,
        film_names=tuple(j.name for j in m.films), film_clearances_m=tuple(j.clearance for j in m.films),
        film_dofs=tuple(tuple(d) for d in m.film_dofs()), eccentricities=tuple(float(e) for e in f.eccentricities),
        other_unstable=max(others, 0))


def hopf_point(rotor: Rotor | LinearModel, threshold: Threshold | None = None, model: str = "lmm",
               speed_range_rpm: tuple[float, float] = (300.0, 20000.0), band_hz: tuple[float, float] | None = None,
               step: float = FD_STEP) -> HopfPoint:
    """The Hopf point of the balanced rotor's equilibrium: critical eigenvalue, eigenvectors, transversality, ``l1``,
    criticality and the predicted local limit-cycle branch (module docstring).

    Parameters
    ----------
    rotor
        A description with oil films or a model built with ``journal="oil"``.
    threshold
        The linear threshold (:func:`rotorlib.stability.threshold_speed` of this rotor); None finds it in
        ``speed_range_rpm`` (and ``band_hz``).
    model : {"lmm", "fem"}
    speed_range_rpm, band_hz
        As :func:`rotorlib.stability.threshold_speed`, when ``threshold`` is None.
    step
        Finite-difference step of the films' second and third derivatives, relative to ``min(e, 1 - e)``.

    Raises
    ------
    InputError
        The rotor has no oil film; no threshold in the range; a threshold that is not this rotor's.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> h = hopf_point(load_rotor("data/rig.toml"))
    >>> round(h.speed_rpm), round(h.whirl_hz, 2), h.criticality
    (8893, 27.25, 'subcritical')
    """
    m = _oil_model(rotor, model, "hopf_point")
    step = checks.finite(step, "hopf_point", "step", low=0, high=0.1, low_open=True,
                         allowed="a relative finite-difference step in (0, 0.1]")
    if threshold is None:
        threshold = threshold_speed(m if isinstance(rotor, LinearModel) else rotor, speed_range_rpm, model, band_hz)
        if threshold is None:
            lo, hi = speed_range_rpm
            raise InputError(f"{m.rotor.name}: hopf_point: the equilibrium stays stable from {lo:g} to {hi:g} rev/min "
                             "(no threshold): allowed: a speed_range_rpm that holds the threshold speed")
    elif not isinstance(threshold, Threshold):
        raise InputError(f"hopf_point: threshold = {threshold!r}: allowed: None or a rotorlib.stability.Threshold")
    else:
        _check_threshold(m, threshold)
    return _hopf_at(m, threshold.speed_rpm, threshold.whirl_hz, step, threshold.speed_rpm, "hopf_point")


def _check_threshold(m: LinearModel, th: Threshold) -> None:
    """Refuse a threshold of another rotor: its films, equilibrium and crossing must be this rotor's there."""
    names = tuple(j.name for j in m.films)
    bad = None
    if th.names != names:
        bad = f"its films {th.names} are not the rotor's {names}"
    else:
        eq = static_equilibrium(m, th.speed_rpm)
        if not np.allclose(eq.eccentricities, th.eccentricities, rtol=1e-6, atol=1e-9):
            bad = (f"its eccentricities {tuple(round(e, 6) for e in th.eccentricities)} are not the rotor's "
                   f"{tuple(round(float(e), 6) for e in eq.eccentricities)} at {th.speed_rpm:.6g} rev/min")
        else:
            lam, _ = _critical(balanced_field(m, th.speed_rpm), 2j * np.pi * th.whirl_hz)
            if abs(lam.real) > 1e-4 * abs(lam) or abs(lam.imag / (2 * np.pi) - th.whirl_hz) > 1e-6 * th.whirl_hz:
                bad = (f"the rotor's eigenvalue nearest its whirl ({th.whirl_hz:.6g} Hz) is {lam:.6g} 1/s there, "
                       "not on the imaginary axis")
    if bad is not None:
        raise InputError(f"{m.rotor.name}: hopf_point: threshold at {th.speed_rpm:.6g} rev/min is not this rotor's "
                         f"({bad}): allowed: threshold_speed of the same rotor and model")


# ---------------------------------------------------------------------------------------------------------------
# 3. The rigid rotor on two short bearings
# ---------------------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class RigidCriticality:
    """Criticality of the Hopf point of a rigid symmetric rotor on two short bearings against eccentricity ratio.

    Attributes
    ----------
    eccentricity : ndarray
        Static eccentricity ratio at the Hopf speed (the load matched to it, as in
        :func:`rotorlib.stability.rigid_rotor_threshold`).
    speed_bar : ndarray
        Hopf speed ``omega_H sqrt(c / g)``.
    whirl_ratio : ndarray
        Whirl frequency over spin frequency there.
    l1 : ndarray
        First Lyapunov coefficient in ``xi = (q / c, q' / (c omega_H))`` (dimensionless, a function of ``e`` alone).
    k2_bar : ndarray
        ``speed_bar ~= speed_bar_H + k2_bar a^2``, ``a`` the journal orbit radius over c.
    l1_step_change : ndarray
        Change of ``l1`` when the finite-difference step is halved.
    switches : tuple of float
        Eccentricity ratios where ``l1`` changes sign between the given ones (Brent's method, to 1e-10).
    """

    eccentricity: np.ndarray
    speed_bar: np.ndarray
    whirl_ratio: np.ndarray
    l1: np.ndarray
    k2_bar: np.ndarray
    l1_step_change: np.ndarray
    switches: tuple[float, ...]

    @property
    def criticality(self) -> list[str]:
        """``"subcritical"`` or ``"supercritical"`` at each eccentricity."""
        return ["subcritical" if v > 0 else "supercritical" for v in self.l1]


def rigid_hopf(eccentricity: float, journal: JournalBearing | None = None, gravity: float = 9.81,
               step: float = FD_STEP) -> tuple[HopfPoint, LinearModel]:
    """The Hopf point of a rigid rotor on short bearings whose static eccentricity ratio there is ``eccentricity``.

    The mass per bearing is matched so that the load ``m g`` puts the journal at that eccentricity at the threshold
    speed ``omega_bar sqrt(g / c)`` of :func:`rotorlib.stability.rigid_rotor_threshold` (``m g = sigma |f(e)|``);
    the model is :func:`rotorlib.stability.rigid_rotor_model`. ``journal`` defaults to the rig's bearing (the result
    in dimensionless form does not depend on it).

    Returns
    -------
    HopfPoint, LinearModel
        The Hopf point and the point-mass model it was computed on.

    Examples
    --------
    >>> h, m = rigid_hopf(0.3)
    >>> round(h.eccentricities[0], 9), h.criticality, round(h.whirl_hz / (h.speed_rpm / 60), 3)
    (0.3, 'supercritical', 0.519)
    """
    e = checks.finite(eccentricity, "rigid_hopf", "eccentricity", low=0, high=1, low_open=True, high_open=True)
    if journal is None:
        from .paths import DATA
        from .rotor_file import load_rotor

        journal = load_rotor(DATA / "rig.toml").journal
    sbar, _ = rigid_rotor_threshold(e)
    if not math.isfinite(sbar):
        raise InputError(f"rigid_hopf: eccentricity = {e!r}: the rigid rotor on short bearings is stable at every "
                         "speed there: allowed: eccentricity ratios below about 0.756 "
                         "(rotorlib.stability.rigid_rotor_limit_eccentricity)")
    omega = sbar * math.sqrt(gravity / journal.clearance)
    mass = sigma_of(journal, omega) * _ocvirk_load(e) / gravity
    m = rigid_rotor_model(journal, mass, gravity=gravity)
    return _hopf_at(m, omega / RPM, None, step, omega / RPM, "rigid_hopf"), m


def rigid_rotor_criticality(eccentricities: Sequence[float] | np.ndarray, step: float = FD_STEP) -> RigidCriticality:
    """``l1`` and criticality of the rigid rotor on two short bearings against the static eccentricity ratio.

    Each eccentricity is set up as :func:`rigid_hopf` (the rig's bearing, any other gives the same dimensionless
    result); where ``l1`` changes sign between neighbouring eccentricities the switch is found by Brent's method.

    Examples
    --------
    >>> rc = rigid_rotor_criticality([0.1, 0.5])
    >>> rc.criticality
    ['subcritical', 'supercritical']
    """
    e = _eccentricities(eccentricities, "rigid_rotor_criticality", "(0, 0.756)")
    hs = [rigid_hopf(float(v), step=step) for v in e]
    h = [x[0] for x in hs]
    journal = hs[0][1].films[0]
    sb = rigid_speed_bar(journal, [x.speed_rpm for x in h])
    ratio = np.array([x.whirl_hz / (x.speed_rpm / 60) for x in h])
    l1 = np.array([x.l1 for x in h])
    k2b = rigid_speed_bar(journal, [x.k2 for x in h])  # rev/min per (a/c)^2, made dimensionless as a speed
    change = np.array([x.l1_step_change for x in h])
    order = np.argsort(e)
    switches = []
    for i, j in itertools.pairwise(order):
        if np.sign(l1[i]) != np.sign(l1[j]):
            switches.append(float(brentq(lambda v: rigid_hopf(v, step=step)[0].l1, e[i], e[j], xtol=1e-10)))
    return RigidCriticality(e, sb, ratio, l1, k2b, change, tuple(switches))
