"""Static equilibrium of the rotor under its static loads (gravity and the described loads) and its oil films.

A rotor on oil films alone, or the paper's rig (one stiff linear bearing and one film), has a stiffness matrix that
is singular without the films (the rig's shaft can pivot about its left bearing), so the equilibrium cannot be found
by solving ``K q = F``. It is found by design on the ``2 m`` translations of the ``m`` films instead:

1. With every film's translations ``q_b`` held, the rest of the rotor is supported and ``K_rr`` is regular:
   ``q_r = K_rr^-1 (F_r - K_rb q_b)``. A rotor that the films alone would have to hold in some other direction
   (a free end that can tilt) is refused.
2. Force balance at the films then reads ``S q_b - P = F_film(q_b)``, where ``S = K_bb - K_br K_rr^-1 K_rb`` is the
   shaft's stiffness seen from the films (zero for the rig and for any rotor on two supports: a mechanism) and
   ``P`` the static load the rest of the rotor puts on the films while they are held. Film ``j`` pushes with
   ``sigma_j(Omega) f_j(q_bj / c_j, 0)``, its model's force (:func:`rotorlib.bearings.film_model`) at rest.
3. Those ``2 m`` equations are solved by Newton's method with each film's analytic Jacobian, started from each
   film's ``equilibrium_guess`` for its own share ``P_j`` of the load (exact when ``S = 0``), every iterate kept
   inside every film's clearance circle.

A rotor without oil films (linear bearings only) has ``K q = F`` solved directly. Stiffness is ``K_at(speed)`` (the
linear bearings tabulated against speed at that speed), loads ``static_force()`` (gravity and the static loads).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from . import checks
from .bearings import film_model
from .description import JournalBearing, Rotor
from .errors import ContactError, InputError
from .model import LinearModel, build_model
from .units import rpm_to_rad_s

__all__ = ["StaticEquilibrium", "equilibrium_locus", "static_equilibrium"]


@dataclass
class StaticEquilibrium:
    """Where the rotor sits at a speed under its static loads and its oil films.

    The per-film arrays hold every film, in the order of ``rotor.journals``. The scalar attributes
    (:attr:`eccentricity`, :attr:`attitude_deg`, :attr:`x`, :attr:`y`, :attr:`load_n`, :attr:`sommerfeld`) are those
    of the film of a one-film rotor (the paper's rig); on a rotor with several films (or none) they raise an
    :class:`~rotorlib.errors.InputError` that points to the arrays, rather than silently give one film's value.

    Attributes
    ----------
    speed_rpm : float
    q : ndarray
        Every DOF of the model (m, rad): the shaft's static deflection.
    names : tuple of str
        Each film's name (``JournalBearing.name``).
    nodes : tuple of int
        Each film's node (description numbering).
    positions : ndarray
        ``(m, 2)`` journal centres (x, y) in their bearings (m).
    eccentricities : ndarray
        ``(m,)`` eccentricity ratios e / c.
    attitudes_deg : ndarray
        ``(m,)`` angles from each film's load line to its journal centre's displacement, positive in the sense of
        rotation (deg).
    loads_n : ndarray
        ``(m, 2)`` static load each film carries (N): the load ``P_j`` the rotor puts on it with the films held,
        less the shaft's elastic reaction ``(S q_b)_j`` (none on two supports).
    sommerfelds : ndarray
        ``(m,)`` load numbers ``sigma_j / |load_j|`` (the inverse of the dimensionless load; inf if unloaded).
    iterations : int
        Newton iterations used (0 without films).
    """

    speed_rpm: float
    q: np.ndarray
    names: tuple[str, ...]
    nodes: tuple[int, ...]
    positions: np.ndarray
    eccentricities: np.ndarray
    attitudes_deg: np.ndarray
    loads_n: np.ndarray
    sommerfelds: np.ndarray
    iterations: int

    def _one(self, what: str) -> int:
        if len(self.names) != 1:
            films = ", ".join(self.names) or "none"
            raise InputError(f"StaticEquilibrium.{what}: the rotor has {len(self.names)} oil films ({films}): allowed "
                             "on a one-film rotor only; use the per-film arrays (eccentricities, attitudes_deg, "
                             "positions, loads_n, sommerfelds, names)")
        return 0

    @property
    def eccentricity(self) -> float:
        """Eccentricity ratio of the only film."""
        return float(self.eccentricities[self._one("eccentricity")])

    @property
    def attitude_deg(self) -> float:
        """Attitude angle of the only film (deg)."""
        return float(self.attitudes_deg[self._one("attitude_deg")])

    @property
    def x(self) -> float:
        """Journal centre x of the only film (m)."""
        return float(self.positions[self._one("x"), 0])

    @property
    def y(self) -> float:
        """Journal centre y of the only film (m)."""
        return float(self.positions[self._one("y"), 1])

    @property
    def load_n(self) -> np.ndarray:
        """Static load (x, y) the only film carries (N)."""
        return self.loads_n[self._one("load_n")]

    @property
    def sommerfeld(self) -> float:
        """Load number ``sigma / |load|`` of the only film."""
        return float(self.sommerfelds[self._one("sommerfeld")])


def _condense(model: LinearModel, K: np.ndarray, F: np.ndarray, b: np.ndarray):
    """Hold the film DOFs ``b``: returns S (2m x 2m), P (2m), the r-solution pieces and the r indices."""
    r = np.setdiff1d(np.arange(model.n_dof), b)
    Krr = K[np.ix_(r, r)]
    if np.linalg.cond(Krr) > 1e14:
        films = ", ".join(j.name for j in model.films)
        raise InputError(f"{model.rotor.name}: static equilibrium unsupported with the films held ({films}): the rest "
                         "of the rotor can still move freely: allowed: a rotor held in every direction by its films "
                         "and linear bearings (add a linear bearing, or a film where the shaft is free)")
    X = np.linalg.solve(Krr, np.column_stack([F[r], K[np.ix_(r, b)]]))
    qr_load, qr_b = X[:, 0], X[:, 1:]
    S = K[np.ix_(b, b)] - K[np.ix_(b, r)] @ qr_b
    P = F[b] - K[np.ix_(b, r)] @ qr_load
    return S, P, qr_load, qr_b, r


def _model(rotor: Rotor | LinearModel, model: str, where: str) -> LinearModel:
    checks.rotor(rotor, where)
    m = rotor if isinstance(rotor, LinearModel) else build_model(rotor, model, "oil")
    if m.journal == "spring":
        raise InputError(f"{m.rotor.name}: {where}: the model was built with journal='spring' (the films' linear "
                         "stand-ins): allowed: a description or a model built with journal='oil'")
    return m


def _film_model(rotor: Rotor | LinearModel, model: str, where: str, why: str) -> LinearModel:
    """:func:`_model`, refusing a rotor without an oil film (``why``: what a film is needed for)."""
    m = _model(rotor, checks.choice(model, ("lmm", "fem"), where, "model") if not isinstance(rotor, LinearModel)
               else model, where)
    if not m.films:
        raise InputError(f"{m.rotor.name}: {where}: the rotor has no oil film ({why}): allowed: a rotor with one or "
                         "more oil films ([[bearings]] entry with model = 'short', or [journal])")
    return m


def _newton(residual: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]], z: np.ndarray,
            films: Sequence[JournalBearing], speed_rpm: float, limit: float, name: str) -> tuple[np.ndarray, int]:
    """Newton's iteration on every film's dimensionless position from ``z``, each step halved until every journal
    stays inside its clearance; returns the solution and the iterations taken (a ContactError where a film is
    driven against the wall, an InputError where it does not converge otherwise)."""
    def inside(zz: np.ndarray) -> bool:
        return bool(np.all(np.hypot(zz[0::2], zz[1::2]) < 1))

    it = 0
    for it in range(1, 51):  # noqa: B007 - the count is reported
        R, D = residual(z)
        step = np.linalg.solve(D, R)
        lam = 1.0
        while not inside(z - lam * step) and lam > 1e-8:
            lam /= 2
        z = z - lam * step
        if np.max(np.abs(lam * step)) < 1e-14:
            break
    else:
        e = np.hypot(z[0::2], z[1::2])
        k = int(np.argmax(e))
        if e[k] > min(limit, 1 - 1e-6):  # driven against the wall: the film cannot carry its load
            raise ContactError(float(e[k]), speed_rpm, clearance_m=films[k].clearance, node=films[k].node,
                               limit=limit)
        raise InputError(f"{name}: static equilibrium at {speed_rpm} rev/min did not converge "
                         f"(residual {np.abs(residual(z)[0]).max():.3g} N)")
    return z, it


def static_equilibrium(rotor: Rotor | LinearModel, speed_rpm: float, model: str = "lmm", *,
                       contact_eccentricity: float = 1.0) -> StaticEquilibrium:
    """Static equilibrium of the rotor at a speed: every oil film at once, under gravity and the static loads.

    Parameters
    ----------
    rotor
        A description (built as ``model`` with its oil films) or an assembled model built with ``journal="oil"``.
        Any number of films; without films ``K q = F`` is solved.
    speed_rpm
        Shaft speed (rev/min, > 0: at rest a plain bearing has no film to carry the load).
    model : {"lmm", "fem"}
    contact_eccentricity
        Eccentricity ratio counted as contact (0 < value <= 1; default 1, the wall itself: the film carries any
        finite load at some e < 1, so only a load needing e to round to 1 fails). The integrators' limit
        (:data:`rotorlib.newmark.CONTACT_ECCENTRICITY`, 0.99) refuses equilibria they could not start from.

    Raises
    ------
    ContactError
        If a film's equilibrium reaches ``contact_eccentricity`` (the error names the film's node).
    InputError
        If the rotor is not held in every direction with its films held, or the Newton iteration fails.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> eq = static_equilibrium(load_rotor("data/rig.toml"), 3000)
    >>> 0 < eq.eccentricity < 1, 0 < eq.attitude_deg < 90
    (True, True)
    >>> two = static_equilibrium(load_rotor("data/jeffcott_two_journals.toml"), 3000)
    >>> two.names, bool(np.allclose(two.eccentricities[0], two.eccentricities[1], rtol=1e-9))
    (('A', 'B'), True)
    """
    speed_rpm = checks.speed_rpm(speed_rpm, "static_equilibrium")
    limit = checks.contact_eccentricity(contact_eccentricity, "static_equilibrium")
    m = _model(rotor, model, "static_equilibrium")
    K, F = m.K_at(speed_rpm), m.static_force()
    films = m.films
    if not films:
        try:
            q = np.linalg.solve(K, F) if np.linalg.cond(K) < 1e14 else None
        except np.linalg.LinAlgError:
            q = None
        if q is None:
            raise InputError(f"{m.rotor.name}: static equilibrium: the rotor is not held in every direction by its "
                             "bearings (K is singular): allowed: bearings that support every rigid motion")
        e2 = np.zeros((0, 2))
        return StaticEquilibrium(float(speed_rpm), q, (), (), e2, np.zeros(0), np.zeros(0), e2, np.zeros(0), 0)
    nf = len(films)
    omega = rpm_to_rad_s(speed_rpm)
    fm = [film_model(j.model) for j in films]
    cl = np.array([j.clearance for j in films])
    sig = np.array([f.scale(j, omega) for f, j in zip(fm, films, strict=True)])
    cvec = np.repeat(cl, 2)
    b = np.array([d for pair in m.film_dofs() for d in pair])
    S, P, qr_load, qr_b, r = _condense(m, K, F, b)
    Pj = P.reshape(nf, 2)
    W = np.hypot(Pj[:, 0], Pj[:, 1])
    angle = np.arctan2(Pj[:, 1], Pj[:, 0])
    z = np.zeros(2 * nf)
    for k, (f, j) in enumerate(zip(fm, films, strict=True)):
        if W[k] > 0:
            try:
                z[2 * k : 2 * k + 2] = f.equilibrium_guess(W[k] / sig[k], angle[k])
            except InputError:  # the load would need e/c = 1 even on a film alone: the journal is on the wall
                raise ContactError(1.0, speed_rpm, clearance_m=j.clearance, node=j.node, limit=limit) from None

    def residual(z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        R = S @ (z * cvec) - P
        D = S * cvec[None, :]
        for k, f in enumerate(fm):
            s = slice(2 * k, 2 * k + 2)
            fk, Jk = f.jacobian(z[2 * k], z[2 * k + 1], 0.0, 0.0)
            R[s] -= sig[k] * fk
            D[s, s] -= sig[k] * Jk[:, :2]
        return R, D

    z, it = _newton(residual, z, films, speed_rpm, limit, m.rotor.name)
    zz = z.reshape(nf, 2)
    e = np.hypot(zz[:, 0], zz[:, 1])
    for k, j in enumerate(films):
        if e[k] >= limit:
            raise ContactError(float(e[k]), speed_rpm, clearance_m=j.clearance, node=j.node, limit=limit)
    qb = z * cvec
    q = np.zeros(m.n_dof)
    q[b] = qb
    q[r] = qr_load - qr_b @ qb
    # the load each film carries: what the rotor puts on it, less the shaft's elastic reaction (S = 0 on two supports)
    carried = P - S @ qb if nf > 1 else P
    Lj = carried.reshape(nf, 2)
    Wc = np.hypot(Lj[:, 0], Lj[:, 1])
    load_angle = np.arctan2(Lj[:, 1], Lj[:, 0])
    # attitude: from the load direction to the displacement, counted in the sense of rotation (x to y)
    att = (np.degrees(np.arctan2(zz[:, 1], zz[:, 0]) - load_angle) + 180) % 360 - 180
    with np.errstate(divide="ignore"):
        som = np.where(Wc > 0, sig / np.where(Wc > 0, Wc, 1.0), np.inf)
    return StaticEquilibrium(
        speed_rpm=float(speed_rpm),
        q=q,
        names=tuple(j.name for j in films),
        nodes=tuple(j.node for j in films),
        positions=zz * cl[:, None],
        eccentricities=e,
        attitudes_deg=att,
        loads_n=Lj,
        sommerfelds=som,
        iterations=it,
    )


def equilibrium_locus(rotor: Rotor | LinearModel, speeds_rpm, model: str = "lmm") -> list[StaticEquilibrium]:
    """Static equilibria over a list of speeds (each journal's locus in its clearance circle).

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> locus = equilibrium_locus(load_rotor("data/rig.toml"), [1000, 4000, 16000])
    >>> bool(locus[0].eccentricity > locus[1].eccentricity > locus[2].eccentricity)
    True
    """
    speeds = checks.speeds(speeds_rpm, "equilibrium_locus")
    m = _model(rotor, model, "equilibrium_locus")
    return [static_equilibrium(m, s) for s in speeds]
