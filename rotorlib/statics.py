"""Static equilibrium of the rotor under gravity and the oil film at a speed.

The paper's rig has one stiff linear bearing and the journal: without the oil film its stiffness matrix is singular
(the shaft can pivot about the left bearing), so the equilibrium cannot be found by solving ``K q = F``. It is
found by design on the two journal DOFs instead:

1. With the journal translations ``q_b`` held, the rest of the rotor is supported and ``K_rr`` is regular:
   ``q_r = K_rr^-1 (F_r - K_rb q_b)``.
2. Force balance at the journal then reads ``S q_b - P = sigma f(q_b / c, 0)``, where
   ``S = K_bb - K_br K_rr^-1 K_rb`` is the shaft's stiffness seen from the journal (zero for the rig: a
   mechanism) and ``P`` the static load the rest of the rotor puts on the journal.
3. That 2-unknown equation is solved by Newton's method with the analytic Capone Jacobian, started from Ocvirk's
   closed-form equilibrium for the load ``P`` (exact when ``S = 0``), and kept inside the clearance circle.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import checks
from .bearings.short import capone_jacobian, ocvirk_equilibrium, sigma_of
from .description import Rotor
from .errors import ContactError, InputError
from .model import LinearModel, build_model

__all__ = ["StaticEquilibrium", "equilibrium_locus", "static_equilibrium"]


@dataclass
class StaticEquilibrium:
    """Where the rotor sits at a speed under gravity and the oil film.

    Attributes
    ----------
    speed_rpm : float
    eccentricity : float
        Journal eccentricity ratio e / c.
    attitude_deg : float
        Angle from the load line to the journal centre's displacement, positive in the sense of rotation (deg).
    x, y : float
        Journal centre (m).
    q : ndarray
        Every DOF of the model (m, rad): the shaft's static deflection.
    load_n : ndarray
        Static load (x, y) the rotor puts on the journal bearing (N).
    sommerfeld : float
        Short-bearing load number ``sigma / |load|`` (the inverse of the dimensionless load).
    iterations : int
        Newton iterations used.
    """

    speed_rpm: float
    eccentricity: float
    attitude_deg: float
    x: float
    y: float
    q: np.ndarray
    load_n: np.ndarray
    sommerfeld: float
    iterations: int


def _journal_load(model: LinearModel) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Condense onto the journal: returns S (2x2), P (2), the r-solution pieces and index arrays."""
    jx, jy = model.translation_dofs(model.rotor.journal.node)
    b = np.array([jx, jy])
    r = np.setdiff1d(np.arange(model.n_dof), b)
    K, F = model.K, model.gravity_force()
    Krr = K[np.ix_(r, r)]
    if np.linalg.cond(Krr) > 1e14:
        raise InputError(f"{model.rotor.name}: with the journal held, the rest of the rotor is unsupported: "
                         "allowed: at least one linear bearing besides the journal")
    X = np.linalg.solve(Krr, np.column_stack([F[r], K[np.ix_(r, b)]]))
    qr_grav, qr_b = X[:, 0], X[:, 1:]
    S = K[np.ix_(b, b)] - K[np.ix_(b, r)] @ qr_b
    P = F[b] - K[np.ix_(b, r)] @ qr_grav
    return S, P, qr_grav, qr_b, r


def static_equilibrium(rotor: Rotor | LinearModel, speed_rpm: float, model: str = "lmm") -> StaticEquilibrium:
    """Static equilibrium of the rotor at a speed (gravity along -y, oil film at the journal).

    Parameters
    ----------
    rotor
        A description with a ``[journal]`` (built as ``model`` with the oil film) or an assembled model built with
        ``journal="oil"``.
    speed_rpm
        Shaft speed (rev/min, > 0: at rest a plain bearing has no film to carry the load).
    model : {"lmm", "fem"}

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> eq = static_equilibrium(load_rotor("data/rig.toml"), 3000)
    >>> 0 < eq.eccentricity < 1, 0 < eq.attitude_deg < 90
    (True, True)
    """
    speed_rpm = checks.speed_rpm(speed_rpm, "static_equilibrium")
    checks.rotor(rotor, "static_equilibrium")
    m = rotor if isinstance(rotor, LinearModel) else build_model(rotor, model, "oil")
    if m.rotor.journal is None or m.journal != "oil":
        raise InputError(f"{m.rotor.name}: static_equilibrium needs a journal bearing with its oil film "
                         "(a [journal] table, model built with journal='oil')")
    j = m.rotor.journal
    c = j.clearance
    omega = speed_rpm * np.pi / 30
    sig = sigma_of(j, omega)
    S, P, qr_grav, qr_b, r = _journal_load(m)
    W = float(np.hypot(*P))
    load_angle = float(np.arctan2(P[1], P[0]))
    z = np.array(ocvirk_equilibrium(W / sig, load_angle)) if W > 0 else np.zeros(2)

    def residual(z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        f, J = capone_jacobian(z[0], z[1], 0.0, 0.0)
        return S @ z * c - P - sig * f, S * c - sig * J[:, :2]

    it = 0
    for it in range(1, 51):  # noqa: B007 - the count is reported
        R, D = residual(z)
        step = np.linalg.solve(D, R)
        lam = 1.0
        while np.hypot(*(z - lam * step)) >= 1 and lam > 1e-8:
            lam /= 2
        z = z - lam * step
        if np.max(np.abs(lam * step)) < 1e-14:
            break
    else:
        raise InputError(f"{m.rotor.name}: static equilibrium at {speed_rpm} rev/min did not converge "
                         f"(residual {np.abs(residual(z)[0]).max():.3g} N)")
    e = float(np.hypot(*z))
    if e >= 1:
        raise ContactError(e, speed_rpm)
    q = np.zeros(m.n_dof)
    b = np.array(m.translation_dofs(j.node))
    q[b] = z * c
    q[r] = qr_grav - qr_b @ (z * c)
    # attitude: from the load direction to the displacement, counted in the sense of rotation (x to y)
    att = (np.degrees(np.arctan2(z[1], z[0]) - load_angle) + 180) % 360 - 180
    return StaticEquilibrium(
        speed_rpm=float(speed_rpm),
        eccentricity=e,
        attitude_deg=float(att),
        x=float(z[0] * c),
        y=float(z[1] * c),
        q=q,
        load_n=P,
        sommerfeld=sig / W if W > 0 else np.inf,
        iterations=it,
    )


def equilibrium_locus(rotor: Rotor | LinearModel, speeds_rpm, model: str = "lmm") -> list[StaticEquilibrium]:
    """Static equilibria over a list of speeds (the journal's locus in its clearance circle).

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> locus = equilibrium_locus(load_rotor("data/rig.toml"), [1000, 4000, 16000])
    >>> bool(locus[0].eccentricity > locus[1].eccentricity > locus[2].eccentricity)
    True
    """
    speeds = checks.speeds(speeds_rpm, "equilibrium_locus")
    checks.rotor(rotor, "equilibrium_locus")
    m = rotor if isinstance(rotor, LinearModel) else build_model(rotor, model, "oil")
    return [static_equilibrium(m, s) for s in speeds]
