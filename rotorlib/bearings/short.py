"""Capone's nonlinear oil-film force of the plain short journal bearing (paper Eqs. (6)-(12)).

Model
-----
Short-bearing (Ocvirk) Reynolds equation with a dynamic pi film (Capone 1991; Adiletta, Guido &
Rossi 1996, Nonlinear Dynamics 10). With ``x = x/c``, ``y = y/c``, velocities per
``tau = omega t`` and the journal spinning from x towards y, the film is
``H = 1 - x cos(theta) - y sin(theta)`` and the axially integrated pressure is proportional to
``(Y cos(theta) - X sin(theta)) / H**3`` with

``X = x - 2 y'``,  ``Y = y + 2 x'``  (the vector ``w = (X, Y)``).

Only its positive part acts (the film is cavitated elsewhere); it is positive on the half circle
that starts at the angle ``alpha`` of ``-w``. The force on the journal, in units of ``sigma``
(Eq. (7), ``sigma = eta omega R L**3 / (4 c**2)``), is

``f = -2 int_alpha^(alpha+pi) (Y cos(t) - X sin(t)) / H**3 (cos(t), sin(t)) dt``,

which integrates in closed form to Eqs. (8)-(11).

Corrections to the printed equations
------------------------------------
1. **Leading sign of Eq. (8).** As printed, Eq. (8) is the force the journal exerts on the film
   (the negative of the force on the journal): at rest at ``(e, 0)`` it gives
   ``(+4e**2/(1-e**2)**2, -pi e/(1-e**2)**1.5)``, a radial push outwards and a tangential drag
   against the rotation. Adiletta et al. write the leading minus; we return the force ON THE
   JOURNAL, so we carry it (tested against an independent quadrature and Ocvirk's closed form).
2. **alpha of Eq. (12).** ``alpha = atan(Y/X) - pi/2 sign(Y/X) - pi/2 sign(Y)`` is meant to be
   the angle of ``-w``. It is wrong where ``Y = 0`` and ``X > 0``: ``sign(0) = 0`` gives
   ``alpha = 0`` instead of ``pi``, so the formula evaluates the film of ``-w`` (the opposite
   half of the bearing); at rest at ``(e, 0)`` the tangential force comes out reversed (even
   with the leading minus restored). That is
   the journal at rest on the +x axis, and an orbit crosses ``Y = 0`` twice per turn. It also
   divides by zero at ``X = 0`` (harmless only with IEEE ``atan(inf)``) and is ``0/0`` at
   ``w = 0``.
   We never form ``alpha``: only ``|w| cos(alpha) = -X`` and ``|w| sin(alpha) = -Y`` enter. With
   ``a = X/|w|``, ``b = Y/|w|`` and ``D = 1 - x**2 - y**2`` the arguments of Eqs. (9)-(11) are
   ``u = y cos(alpha) - x sin(alpha) = x b - y a`` and
   ``s = x cos(alpha) + y sin(alpha) = -(x a + y b)``, and the force is ``f = |w| g(x, y, a, b)``,

   ``g = -(1/D) [3 x V + b G + 2 a S,  3 y V - a G + 2 b S]``,
   ``G = (2/sqrt(D)) (pi/2 + atan(u/sqrt(D)))``, ``S = s/(1 - s**2)``, ``V = (2 + u G)/D``.

   ``pi/2 + atan(u/sqrt(D))`` is evaluated as ``atan2(sqrt(D), -u)``: the same angle, without
   the cancellation as ``u/sqrt(D) -> -inf``.
3. **Half-speed whirl, w = 0.** There the printed prefactor ``|w|/D`` multiplies an ``alpha``
   that is ``0/0``. The pressure vanishes identically and ``|f| <= |w| max|g|``, so the force is
   continuous and we return exactly 0. ``f`` is positively homogeneous of degree one in ``w`` (a
   cone), so it has no derivative at ``w = 0``. The Jacobian returned there is the average of
   the directional Jacobians over all directions of ``w``, which is half the Jacobian of the
   uncavitated (2 pi) film:

   ``df/d(X, Y) = -(pi/D**1.5) [[-3xy/D, 1 + 3x**2/D], [-1 - 3y**2/D, 3xy/D]]``, and
   ``df/d(x, y) = 0`` at fixed ``(X, Y)``.

   It belongs to Clarke's generalised Jacobian, is finite everywhere inside the bearing, and at
   the bearing centre equals the ``e -> 0`` limit of the static linear coefficients
   (``k = [[0, pi], [-pi, 0]]``, ``c = 2 pi I``). A state whose ``X**2 + Y**2`` underflows to 0
   is treated as ``w = 0`` (the force dropped is |w| |g| with |w| < 1e-161).

Kernels
-------
:func:`capone_scalar` and :func:`capone_scalar_jac` are ``numba.njit`` kernels for the time
integrator; :func:`capone_force`, :func:`capone_jacobian` and :func:`linear_coefficients` loop over
the same kernels, so the formulas have one implementation. The kernels are compiled with
``fastmath=False`` and ``error_model="numpy"``: they never raise (a division by zero gives inf
instead of Python's ZeroDivisionError, and no zero checks are compiled in). They do not check their
input: the caller keeps ``x**2 + y**2 < 1`` (they return NaN or inf otherwise).
"""

from __future__ import annotations

import math

import numba
import numpy as np
from scipy.optimize import brentq

from .. import checks
from ..errors import ContactError, InputError
from .base import FilmModel

__all__ = [
    "capone_force",
    "capone_jacobian",
    "capone_scalar",
    "capone_scalar_jac",
    "linear_coefficients",
    "ocvirk_equilibrium",
    "sigma",
    "sigma_of",
]

_PI = math.pi


# -------------------------------------------------------------------------------------------------
# Scalar kernels: the one implementation of the formulas
# -------------------------------------------------------------------------------------------------


@numba.njit(cache=True, fastmath=False, error_model="numpy")
def _g_terms(x, y, a, b):
    """Intermediates of ``g(x, y, a, b)`` (force per ``|w|``) for the unit vector ``w/|w|``."""
    D = 1.0 - x * x - y * y
    iD = 1.0 / D
    q = math.sqrt(D)
    u = x * b - y * a
    s = -(x * a + y * b)
    G = 2.0 * math.atan2(q, -u) * q * iD  # (2/sqrt(D)) (pi/2 + atan(u/sqrt(D)))
    oms = 1.0 / ((1.0 - s) * (1.0 + s))  # 1/(1 - s^2); s^2 <= x^2 + y^2 < 1
    S = s * oms
    V = (2.0 + u * G) * iD
    h1 = 3.0 * x * V + b * G + 2.0 * a * S
    h2 = 3.0 * y * V - a * G + 2.0 * b * S
    return D, iD, u, s, G, oms, S, V, h1, h2


@numba.njit(cache=True, fastmath=False, error_model="numpy")
def capone_scalar(x, y, dx, dy):
    """Capone force on the journal over sigma at one state (numba kernel, no checks).

    Parameters
    ----------
    x, y : float
        Journal position over the clearance; the caller guarantees ``x**2 + y**2 < 1``.
    dx, dy : float
        Velocities per ``tau = omega t`` (over the clearance).

    Returns
    -------
    fx, fy : float
        Force on the journal divided by sigma; exactly ``(0, 0)`` at half-speed whirl.

    Examples
    --------
    At rest at ``(e, 0)`` (Ocvirk: ``-4e^2/(1-e^2)^2`` and ``pi e/(1-e^2)^1.5``):

    >>> fx, fy = capone_scalar(0.5, 0.0, 0.0, 0.0)
    >>> round(fx, 12), round(fy, 12)
    (-1.777777777778, 2.418399152312)
    """
    X = x - 2.0 * dy
    Y = y + 2.0 * dx
    r = math.sqrt(X * X + Y * Y)
    if r == 0.0:
        return 0.0, 0.0
    ir = 1.0 / r
    _, iD, _, _, _, _, _, _, h1, h2 = _g_terms(x, y, X * ir, Y * ir)
    # same operations, in the same order, as the force of capone_scalar_jac: bit-identical
    g1 = -h1 * iD
    g2 = -h2 * iD
    return r * g1, r * g2


@numba.njit(cache=True, fastmath=False, error_model="numpy")
def capone_scalar_jac(x, y, dx, dy):
    """Capone force over sigma and its analytic Jacobian at one state (numba kernel, no checks).

    Forward-mode chain rule through ``f = |w| g(x, y, a, b)``. With ``T = b dg/da - a dg/db``
    (the derivative along the circle of directions), ``df/dX = a g + b T`` and
    ``df/dY = b g - a T``; ``X = x - 2 dy`` and ``Y = y + 2 dx`` then give the four columns. At
    ``w = 0`` the Jacobian is the average over the directions of ``w`` (module docstring).

    Parameters
    ----------
    x, y, dx, dy : float
        State as in :func:`capone_scalar` (the caller guarantees ``x**2 + y**2 < 1``).

    Returns
    -------
    fx, fy, j00, j01, j02, j03, j10, j11, j12, j13 : float
        Force and ``J[i, k] = d f_i / d q_k``, ``q = (x, y, dx, dy)``.

    Examples
    --------
    At the centre, at rest: ``k = -J[:, :2] = [[0, pi], [-pi, 0]]``, ``c = -J[:, 2:] = 2 pi I``.

    >>> out = capone_scalar_jac(0.0, 0.0, 0.0, 0.0)
    >>> [round(v / np.pi, 12) + 0.0 for v in out]
    [0.0, 0.0, 0.0, -1.0, -2.0, 0.0, 1.0, 0.0, 0.0, -2.0]
    """
    X = x - 2.0 * dy
    Y = y + 2.0 * dx
    r = math.sqrt(X * X + Y * Y)
    if r == 0.0:
        # average over the directions of w of d f / d (X, Y): half the 2 pi film's Jacobian
        D = 1.0 - x * x - y * y
        iD = 1.0 / D
        c = _PI * iD / math.sqrt(D)
        fXx = 3.0 * c * x * y * iD
        fXy = c * (1.0 + 3.0 * y * y * iD)
        fYx = -c * (1.0 + 3.0 * x * x * iD)
        fYy = -3.0 * c * x * y * iD
        return 0.0, 0.0, fXx, fYx, 2.0 * fYx, -2.0 * fXx, fXy, fYy, 2.0 * fYy, -2.0 * fXy
    ir = 1.0 / r
    a = X * ir
    b = Y * ir
    D, iD, u, s, G, oms, S, V, h1, h2 = _g_terms(x, y, a, b)
    g1 = -h1 * iD
    g2 = -h2 * iD
    # partials of G, S, V with respect to u, s, D
    K = 1.0 / (D + u * u)
    G_u = 2.0 * K
    G_D = -(0.5 * G + u * K) * iD
    S_s = (1.0 + s * s) * oms * oms
    V_u = (G + u * G_u) * iD
    V_D = (u * G_D - V) * iD
    # d/dx at fixed (a, b): du = b, ds = -a, dD = -2x
    G_x = G_u * b - 2.0 * x * G_D
    V_x = V_u * b - 2.0 * x * V_D
    S_x = -a * S_s
    h1_x = 3.0 * V + 3.0 * x * V_x + b * G_x + 2.0 * a * S_x
    h2_x = 3.0 * y * V_x - a * G_x + 2.0 * b * S_x
    g1_x = (2.0 * x * g1 - h1_x) * iD
    g2_x = (2.0 * x * g2 - h2_x) * iD
    # d/dy at fixed (a, b): du = -a, ds = -b, dD = -2y
    G_y = -G_u * a - 2.0 * y * G_D
    V_y = -V_u * a - 2.0 * y * V_D
    S_y = -b * S_s
    h1_y = 3.0 * x * V_y + b * G_y + 2.0 * a * S_y
    h2_y = 3.0 * V + 3.0 * y * V_y - a * G_y + 2.0 * b * S_y
    g1_y = (2.0 * y * g1 - h1_y) * iD
    g2_y = (2.0 * y * g2 - h2_y) * iD
    # along the circle of directions: d(a, b) = (b, -a), du = s, ds = -u, D fixed
    Gt = G_u * s
    Vt = V_u * s
    St = -S_s * u
    T1 = -(3.0 * x * Vt - a * G + b * Gt + 2.0 * b * S + 2.0 * a * St) * iD
    T2 = -(3.0 * y * Vt - b * G - a * Gt - 2.0 * a * S + 2.0 * b * St) * iD
    fXx = a * g1 + b * T1
    fXy = a * g2 + b * T2
    fYx = b * g1 - a * T1
    fYy = b * g2 - a * T2
    return (
        r * g1,
        r * g2,
        r * g1_x + fXx,
        r * g1_y + fYx,
        2.0 * fYx,
        -2.0 * fXx,
        r * g2_x + fXy,
        r * g2_y + fYy,
        2.0 * fYy,
        -2.0 * fXy,
    )


@numba.njit(cache=True, fastmath=False, error_model="numpy")
def _force_loop(x, y, dx, dy, fx, fy):
    for i in range(x.size):
        fx[i], fy[i] = capone_scalar(x[i], y[i], dx[i], dy[i])


@numba.njit(cache=True, fastmath=False, error_model="numpy")
def _jac_loop(x, y, dx, dy, f, J):
    for i in range(x.size):
        out = capone_scalar_jac(x[i], y[i], dx[i], dy[i])
        f[i, 0] = out[0]
        f[i, 1] = out[1]
        for k in range(4):
            J[i, 0, k] = out[2 + k]
            J[i, 1, k] = out[6 + k]


# -------------------------------------------------------------------------------------------------
# Vectorised public API
# -------------------------------------------------------------------------------------------------


def _states(x, y, dx, dy) -> tuple[tuple[int, ...], list[np.ndarray]]:
    """Broadcast and check a state; return its shape and four flat contiguous float64 arrays."""
    arrs = []
    for name, v in (("x", x), ("y", y), ("dx", dx), ("dy", dy)):
        a = checks.real_array(v, "capone", name)  # a string "0.1" would convert silently
        if not np.all(np.isfinite(a)):
            bad = a[~np.isfinite(a)].ravel()[0]
            raise InputError(
                f"capone: {name} contains a non-finite value ({bad}): allowed: finite numbers"
            )
        arrs.append(a)
    try:
        b = np.broadcast_arrays(*arrs)
    except ValueError as exc:
        shapes = [a.shape for a in arrs]
        raise InputError(
            f"capone: shapes of x, y, dx, dy {shapes} do not broadcast together"
        ) from exc
    shape = b[0].shape
    flat = [np.ascontiguousarray(a).ravel() for a in b]
    # the kernels' own expression for D, so that the check is exactly the condition they need
    D = 1.0 - flat[0] * flat[0] - flat[1] * flat[1]
    if flat[0].size and D.min() <= 0.0:
        raise ContactError(float(np.max(np.hypot(flat[0], flat[1]))))
    return shape, flat


def _out(a: np.ndarray, shape: tuple[int, ...]):
    a = a.reshape(shape)
    return a[()] if a.ndim == 0 else a


def capone_force(x, y, dx, dy) -> tuple[np.ndarray, np.ndarray]:
    """Capone oil-film force on the journal over sigma (Eqs. (8)-(12), corrected as above).

    Parameters
    ----------
    x, y : array_like
        Journal position over the radial clearance (the paper's ``x~5``, ``y~5``), with
        ``x**2 + y**2 < 1``.
    dx, dy : array_like
        Velocities per dimensionless time ``tau = omega t``. All four broadcast together.

    Returns
    -------
    fx, fy : ndarray or float
        Force on the journal over :func:`sigma`, of the broadcast shape (floats for scalars).

    Raises
    ------
    ContactError
        If an eccentricity ratio ``sqrt(x**2 + y**2)`` is >= 1 (the largest one is reported).
    InputError
        If an input is not finite or the shapes do not broadcast.

    Examples
    --------
    Journal at rest at ``(0, -0.5)``: pushed back up (radial, ``4e^2/(1-e^2)^2``) and along +x
    (tangential, ``pi e/(1-e^2)^1.5``, in the sense of rotation):

    >>> fx, fy = capone_force(0.0, -0.5, 0.0, 0.0)
    >>> round(float(fx), 12), round(float(fy), 12)
    (2.418399152312, 1.777777777778)
    >>> capone_force(np.zeros(3), 0.2, 0.1, [0.0, 0.05, 0.1])[0].shape
    (3,)
    """
    shape, (xf, yf, dxf, dyf) = _states(x, y, dx, dy)
    fx = np.empty(xf.size)
    fy = np.empty(xf.size)
    _force_loop(xf, yf, dxf, dyf, fx, fy)
    return _out(fx, shape), _out(fy, shape)


def capone_jacobian(x, y, dx, dy) -> tuple[np.ndarray, np.ndarray]:
    """Capone force over sigma and its analytic Jacobian with respect to ``(x, y, dx, dy)``.

    Parameters
    ----------
    x, y, dx, dy : array_like
        State as in :func:`capone_force`; broadcast together to a shape ``s``.

    Returns
    -------
    f : ndarray, shape ``s + (2,)``
        ``(fx, fy)``, identical to :func:`capone_force`.
    J : ndarray, shape ``s + (2, 4)``
        ``J[..., i, k] = d f_i / d q_k`` with ``q = (x, y, dx, dy)``. At half-speed whirl
        (``w = 0``, where the force is not differentiable) it is the average of the directional
        Jacobians over all directions of ``w`` (module docstring). Finite inside the bearing.

    Raises
    ------
    ContactError, InputError
        As :func:`capone_force`.

    Examples
    --------
    Turning the resting journal about the centre turns the force with it, so at ``(e, 0)``
    ``d fx / d y = -f_tangential / e = -pi/(1-e^2)^1.5``:

    >>> f, J = capone_jacobian([0.1, 0.2], 0.0, 0.0, 0.0)
    >>> f.shape, J.shape
    ((2, 2), (2, 2, 4))
    >>> round(float(J[0, 0, 1]), 12), round(-np.pi / 0.99**1.5, 12)
    (-3.189312542423, -3.189312542423)
    """
    shape, (xf, yf, dxf, dyf) = _states(x, y, dx, dy)
    f = np.empty((xf.size, 2))
    J = np.empty((xf.size, 2, 4))
    _jac_loop(xf, yf, dxf, dyf, f, J)
    return f.reshape((*shape, 2)), J.reshape((*shape, 2, 4))


def linear_coefficients(x, y) -> tuple[np.ndarray, np.ndarray]:
    """Dimensionless stiffness and damping of the oil film linearised about a static position.

    ``k = -df/d(x, y)`` and ``c = -df/d(dx, dy)`` at zero velocity, so that the force on the
    journal is ``f ~ f0 - k dq - c dq'`` (``q`` over the clearance, ``'`` per tau). In SI units
    the bearing force ``F ~ F0 - K dq - C dq/dt`` has

    ``K = (sigma / c) k``  and  ``C = (sigma / (c omega)) c``,

    with ``c`` the radial clearance (m), ``omega`` the spin speed (rad/s), ``sigma`` from
    :func:`sigma`.

    Parameters
    ----------
    x, y : array_like
        Static position over the clearance (``x**2 + y**2 < 1``), broadcast to a shape ``s``.

    Returns
    -------
    k, c : ndarray, shape ``s + (2, 2)``
        Rows: force component (x, y); columns: displacement (velocity) component (x, y).

    Raises
    ------
    ContactError, InputError
        As :func:`capone_force`: a position at or past the wall, a non-finite position or shapes that do not
        broadcast.

    Examples
    --------
    At the bearing centre the film only cross-couples the stiffness and damps isotropically:

    >>> k, c = linear_coefficients(0.0, 0.0)
    >>> (k / np.pi).round(12).tolist(), (c / np.pi).round(12).tolist()
    ([[0.0, 1.0], [-1.0, 0.0]], [[2.0, 0.0], [0.0, 2.0]])
    """
    return ShortBearing().coefficients(x, y)  # the contract's linearisation (FilmModel.coefficients)


# -------------------------------------------------------------------------------------------------
# Force scale and static equilibrium
# -------------------------------------------------------------------------------------------------


def sigma(
    viscosity: float, omega: float, diameter: float, length: float, clearance: float
) -> float:
    """Force scale of Eq. (7), ``eta omega (D/2) L (D/(2c))**2 (L/D)**2`` (N).

    It equals ``eta omega R L**3 / (4 c**2)`` with ``R = D/2``.

    Parameters
    ----------
    viscosity : float
        Lubricant dynamic viscosity ``eta`` (Pa s), > 0.
    omega : float
        Spin speed (rad/s), >= 0 (the model assumes the journal spins from x towards y).
    diameter, length, clearance : float
        Bearing diameter ``D``, length ``L`` and radial clearance ``c`` (m), > 0.

    Raises
    ------
    InputError
        If an argument is not finite or out of its range.

    Examples
    --------
    The paper's bearing (Table 1: eta = 0.04 Pa s, D = 25 mm, L = 10 mm, c = 0.3 mm) at
    3000 rev/min:

    >>> from rotorlib.units import rpm_to_rad_s
    >>> round(sigma(0.04, rpm_to_rad_s(3000), 0.025, 0.010, 0.3e-3), 6)
    0.436332
    """
    for name, v, strict in (
        ("viscosity", viscosity, True),
        ("omega", omega, False),
        ("diameter", diameter, True),
        ("length", length, True),
        ("clearance", clearance, True),
    ):
        if not (math.isfinite(v) and (v > 0 if strict else v >= 0)):
            allowed = "> 0" if strict else ">= 0"
            raise InputError(f"sigma: {name} = {v!r}: allowed: a finite number {allowed}")
    return viscosity * omega * (diameter / 2) * length**3 / (4 * clearance**2)


def sigma_of(journal, omega: float) -> float:
    """:func:`sigma` of a :class:`~rotorlib.description.JournalBearing` (its geometry and oil) at ``omega`` (rad/s).

    Examples
    --------
    >>> from rotorlib.description import JournalBearing
    >>> jb = JournalBearing(node=5, diameter=0.025, length=0.010, clearance=0.3e-3,
    ...                     viscosity=0.04)
    >>> round(sigma_of(jb, 100 * np.pi), 6)
    0.436332
    """
    return sigma(journal.viscosity, omega, journal.diameter, journal.length, journal.clearance)


def _ocvirk_load(e: float) -> float:
    """``|f|`` at rest at eccentricity ``e``: ``e/(1-e^2)^2 sqrt(16 e^2 + pi^2 (1-e^2))``."""
    d = (1.0 - e) * (1.0 + e)
    return e / (d * d) * math.sqrt(16.0 * e * e + _PI * _PI * d)


def ocvirk_equilibrium(
    load_over_sigma: float, load_angle: float = -math.pi / 2
) -> tuple[float, float]:
    """Static position where the Capone (= Ocvirk, at rest) force balances an external load.

    At rest at eccentricity ``e`` the film pushes with
    ``|f| = e/(1-e^2)^2 sqrt(16 e^2 + pi^2 (1-e^2))``, monotone in ``e``; ``e`` is its root
    (``brentq``, to ~1e-16). The journal sits at the attitude angle
    ``phi = atan2(pi sqrt(1-e^2), 4 e)`` from the load line, turned from it in the sense of
    rotation (from x towards y): its position angle is ``load_angle + phi``. For the default
    gravity load (along -y) a light load moves the journal towards +x, perpendicular to the
    load; a heavy one sinks it along -y.

    Parameters
    ----------
    load_over_sigma : float
        Magnitude of the external load on the journal over sigma, >= 0.
    load_angle : float, optional
        Direction of the external load (rad from +x); default ``-pi/2`` (gravity, along -y).

    Returns
    -------
    x, y : float
        Position over the clearance, where ``capone_force(x, y, 0, 0)`` is minus the load.

    Raises
    ------
    InputError
        If the load is negative, not finite, or so large that ``e`` would round to 1.

    Examples
    --------
    >>> x, y = ocvirk_equilibrium(3.0)
    >>> fx, fy = capone_force(x, y, 0.0, 0.0)
    >>> round(float(fx), 12) + 0.0, round(float(fy), 12)
    (0.0, 3.0)
    """
    if not (math.isfinite(load_over_sigma) and load_over_sigma >= 0.0):
        raise InputError(
            f"ocvirk_equilibrium: load_over_sigma = {load_over_sigma!r}: "
            "allowed: a finite number >= 0"
        )
    if not math.isfinite(load_angle):
        raise InputError(
            f"ocvirk_equilibrium: load_angle = {load_angle!r}: allowed: a finite angle (rad)"
        )
    if load_over_sigma == 0.0:
        return 0.0, 0.0
    e_max = math.nextafter(1.0, 0.0)
    if _ocvirk_load(e_max) <= load_over_sigma:
        raise InputError(
            f"ocvirk_equilibrium: load_over_sigma = {load_over_sigma!r} needs an eccentricity "
            f"ratio that rounds to 1: allowed: < {_ocvirk_load(e_max):.3g}"
        )
    e = brentq(
        lambda t: _ocvirk_load(t) - load_over_sigma,
        0.0,
        e_max,
        xtol=1e-17,
        rtol=4 * np.finfo(float).eps,
        maxiter=400,
    )
    phi = math.atan2(_PI * math.sqrt((1.0 - e) * (1.0 + e)), 4.0 * e)
    psi = load_angle + phi
    return e * math.cos(psi), e * math.sin(psi)


class ShortBearing(FilmModel):
    """Capone's short-bearing film (the paper's, Eqs. (6)-(12)): the first member of the bearing contract.

    Exact as L/D goes to 0; :meth:`validity` warns above L/D = 0.5.

    Examples
    --------
    >>> m = ShortBearing()
    >>> k, c = m.coefficients(0.0, 0.0)
    >>> (k / np.pi).round(12).tolist()
    [[0.0, 1.0], [-1.0, 0.0]]
    """

    name = "short"
    summary = "Capone's short-bearing oil film (Ocvirk with a dynamic pi film; the paper's Eqs. (6)-(12))"
    kernel_id = 0

    def force(self, x, y, dx, dy):
        return capone_force(x, y, dx, dy)

    def jacobian(self, x, y, dx, dy):
        return capone_jacobian(x, y, dx, dy)

    def scale(self, journal, omega: float) -> float:
        return sigma_of(journal, omega)

    def equilibrium_guess(self, load_over_sigma: float, load_angle: float) -> tuple[float, float]:
        return ocvirk_equilibrium(load_over_sigma, load_angle)

    def validity(self, journal) -> list[str]:
        ratio = journal.length / journal.diameter
        if ratio <= SHORT_BEARING_LD_LIMIT:
            return []
        return [f"L/D = {ratio:.3g} is above {SHORT_BEARING_LD_LIMIT}, where the short-bearing film (model = "
                f"'short') is a fair approximation: measured against Lund & Thomsen's finite-length tables at "
                f"L/D = 0.5 its stiffness and damping terms are 2-80 % off and the rigid-rotor threshold 3-13 % too "
                "high (issue #14's survey), and the error grows with L/D; the results are computed as asked"]


# Capone's film is the short-bearing (Ocvirk) solution: it neglects the circumferential pressure flow, a fair
# approximation up to about L/D = 0.5 (the rig's bearing has 0.4)
SHORT_BEARING_LD_LIMIT = 0.5
