"""Linearised oil films: each film's stiffness and damping at the static equilibrium, and the speed-dependent
bearing matrices of the whole rotor.

About the static equilibrium of all journals (:func:`rotorlib.statics.static_equilibrium`) each film's force is, to
first order, ``F ~ F0 - K dq - C dq/dt`` with (its model's ``coefficients``; for Capone's short film
:func:`rotorlib.bearings.short.linear_coefficients`)

``K = (sigma / c) k``  and  ``C = (sigma / (c omega)) c~``,

``k = -df/d(x, y)``, ``c~ = -df/d(x', y')`` of the force over sigma, displacements over the clearance c and
velocities per ``tau = omega t``. Classic charts use the load ``W`` as the unit instead of sigma:
``K c / W = k / |f|`` and ``C c omega / W = c~ / |f|``, with ``|f| = W / sigma`` the dimensionless load; for the short
bearing those are closed forms of the eccentricity ratio alone (:func:`short_bearing_coefficients`).

:func:`bearing_coefficients` tabulates one film's against speed; :func:`journal_matrices` adds every film's and the
linear bearings' at one speed into full matrices, the linearisation :mod:`rotorlib.stability` and
:func:`rotorlib.modal.modal` build on.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import checks
from .bearings import film_model
from .description import Rotor
from .errors import InputError
from .model import LinearModel
from .statics import StaticEquilibrium, _model, static_equilibrium

__all__ = ["BearingCoefficients", "bearing_coefficients", "journal_matrices", "short_bearing_coefficients"]

# rad/s per rev/min, as one factor: the linearised analyses' omega = speed * RPM (units.rpm_to_rad_s computes
# speed * pi / 30, which rounds differently, and the thresholds and Hopf points are kept bit for bit)
RPM = math.pi / 30


def short_bearing_coefficients(eccentricity) -> tuple[np.ndarray, np.ndarray]:
    """Closed-form short-bearing (Ocvirk) stiffness and damping over the load, in the load frame.

    ``K = (W / c) a`` and ``C = (W / (c omega)) b`` (Friswell et al. 2010, *Dynamics of Rotating Machines*,
    Sect. 5.5; the same as Lund's and Childs' short-bearing tables). Frame ``(u, v)``: ``v`` points against the
    load (up, for gravity), ``u`` across it so that ``u -> v`` is the sense of rotation; for a gravity load along
    -y and a shaft spinning from x to y, ``(u, v) = (x, y)``. With ``h0 = (pi^2 (1 - e^2) + 16 e^2)^(-3/2)``:

    ``a_uu = 4 h0 (pi^2 (2 - e^2) + 16 e^2)``,
    ``a_uv = h0 pi (pi^2 (1 - e^2)^2 - 16 e^4) / (e sqrt(1 - e^2))``,
    ``a_vu = -h0 pi (pi^2 (1 - e^2)(1 + 2 e^2) + 32 e^2 (1 + e^2)) / (e sqrt(1 - e^2))``,
    ``a_vv = 4 h0 (pi^2 (1 + 2 e^2) + 32 e^2 (1 + e^2) / (1 - e^2))``,
    ``b_uu = 2 h0 pi sqrt(1 - e^2) (pi^2 (1 + 2 e^2) - 16 e^2) / e``,
    ``b_uv = b_vu = -8 h0 (pi^2 (1 + 2 e^2) - 16 e^2)``,
    ``b_vv = 2 h0 pi (pi^2 (1 - e^2)^2 + 48 e^2) / (e sqrt(1 - e^2))``.

    Parameters
    ----------
    eccentricity : float or array_like
        Static eccentricity ratio(s) in (0, 1).

    Returns
    -------
    a, b : ndarray, shape ``s + (2, 2)``
        Rows: force component (u, v); columns: displacement (velocity) component.

    Examples
    --------
    The cross-coupled stiffness ``a_uv`` changes sign near e = 0.66; the direct damping stays positive:

    >>> a, b = short_bearing_coefficients([0.3, 0.8])
    >>> bool(a[0, 0, 1] > 0 > a[1, 0, 1]), bool(np.all(b[:, [0, 1], [0, 1]] > 0))
    (True, True)
    """
    e = np.asarray(eccentricity, dtype=float)
    if not np.all((e > 0) & (e < 1)):
        raise InputError(f"short_bearing_coefficients: eccentricity = {eccentricity!r}: allowed: values in (0, 1)")
    e2 = e * e
    d = 1 - e2
    sq = np.sqrt(d)
    pi2 = math.pi**2
    h0 = (pi2 * d + 16 * e2) ** -1.5
    a = np.empty((*e.shape, 2, 2))
    b = np.empty((*e.shape, 2, 2))
    a[..., 0, 0] = 4 * h0 * (pi2 * (2 - e2) + 16 * e2)
    a[..., 0, 1] = h0 * math.pi * (pi2 * d**2 - 16 * e2**2) / (e * sq)
    a[..., 1, 0] = -h0 * math.pi * (pi2 * d * (1 + 2 * e2) + 32 * e2 * (1 + e2)) / (e * sq)
    a[..., 1, 1] = 4 * h0 * (pi2 * (1 + 2 * e2) + 32 * e2 * (1 + e2) / d)
    b[..., 0, 0] = 2 * h0 * math.pi * sq * (pi2 * (1 + 2 * e2) - 16 * e2) / e
    b[..., 0, 1] = b[..., 1, 0] = -8 * h0 * (pi2 * (1 + 2 * e2) - 16 * e2)
    b[..., 1, 1] = 2 * h0 * math.pi * (pi2 * d**2 + 48 * e2) / (e * sq)
    return a, b


@dataclass
class BearingCoefficients:
    """Linearised oil-film coefficients of one journal at its static equilibrium, against speed.

    Attributes
    ----------
    speeds_rpm : ndarray
        ``(n,)``.
    eccentricity, attitude_deg : ndarray
        Static eccentricity ratio and attitude angle of this film (:class:`~rotorlib.statics.StaticEquilibrium`).
    load_n : ndarray
        ``(n, 2)`` static load this film carries (N); the same at every speed on two supports.
    sommerfeld : ndarray
        Load number ``sigma / W`` (= ``1 / |f|``).
    k, c : ndarray
        ``(n, 2, 2)`` dimensionless stiffness and damping over sigma (the film model's ``coefficients``; for the
        short film :func:`rotorlib.bearings.short.linear_coefficients`):
        rows force (x, y), columns displacement (velocity) (x, y).
    K, C : ndarray
        ``(n, 2, 2)`` the same in N/m and N s/m: ``K = (sigma / c) k``, ``C = (sigma / (c omega)) c``.
    name : str
        The film's name (``JournalBearing.name``).
    """

    speeds_rpm: np.ndarray
    eccentricity: np.ndarray
    attitude_deg: np.ndarray
    load_n: np.ndarray
    sommerfeld: np.ndarray
    k: np.ndarray
    c: np.ndarray
    K: np.ndarray
    C: np.ndarray
    name: str = ""

    @property
    def k_load(self) -> np.ndarray:
        """Stiffness over the load, ``K c / W`` (the classic dimensionless coefficients), frame (x, y)."""
        return self.k * self.sommerfeld[:, None, None]

    @property
    def c_load(self) -> np.ndarray:
        """Damping over the load, ``C c omega / W``, frame (x, y)."""
        return self.c * self.sommerfeld[:, None, None]

    def closed_form(self) -> tuple[np.ndarray, np.ndarray]:
        """:func:`short_bearing_coefficients` at each eccentricity, turned from the load frame into (x, y)."""
        a, b = short_bearing_coefficients(self.eccentricity)
        ang = np.arctan2(self.load_n[:, 1], self.load_n[:, 0])
        v = -np.stack([np.cos(ang), np.sin(ang)], axis=1)  # against the load
        u = np.stack([v[:, 1], -v[:, 0]], axis=1)  # u -> v in the sense of rotation
        Q = np.stack([u, v], axis=2)  # columns u, v in (x, y)
        rot = np.einsum
        return rot("nij,njk,nlk->nil", Q, a, Q), rot("nij,njk,nlk->nil", Q, b, Q)


def _film_coefficients(m: LinearModel, eq: StaticEquilibrium, k: int, speed_rpm: float):
    """Film ``k``'s dimensionless ``(k, c)`` at the equilibrium and its ``(K, C)`` in SI units."""
    j = m.films[k]
    f = film_model(j.model)
    cl = j.clearance
    omega = speed_rpm * RPM
    sig = f.scale(j, omega)
    kk, cc = f.coefficients(eq.positions[k, 0] / cl, eq.positions[k, 1] / cl)
    return kk, cc, sig / cl * kk, sig / (cl * omega) * cc


def bearing_coefficients(rotor: Rotor | LinearModel, speeds_rpm, model: str = "lmm",
                         which: int | str | None = None) -> BearingCoefficients:
    """The eight stiffness and damping coefficients of one journal at the static equilibrium, at each speed.

    Parameters
    ----------
    rotor
        A description with oil films (built as ``model`` with them) or a model built with ``journal="oil"``.
    speeds_rpm
        Speeds (rev/min, > 0).
    model : {"lmm", "fem"}
    which
        The film (:meth:`rotorlib.description.Rotor.journal_index`: index, label or ``"node<k>"``); None for the
        only film of a one-film rotor. The equilibrium is that of all films at once.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> bc = bearing_coefficients(load_rotor("data/rig.toml"), [3000, 12000])
    >>> bc.K.shape, bool(np.all(np.diff(bc.eccentricity) < 0))
    ((2, 2, 2), True)
    >>> k_cf, c_cf = bc.closed_form()
    >>> bool(np.allclose(bc.k_load, k_cf, rtol=0, atol=1e-9)), bool(np.allclose(bc.c_load, c_cf, rtol=0, atol=1e-9))
    (True, True)
    >>> bearing_coefficients(load_rotor("data/jeffcott_two_journals.toml"), [3000], which="B").name
    'B'
    """
    m = _model(rotor, model, "bearing_coefficients")
    speeds = checks.speeds(speeds_rpm, "bearing_coefficients")
    if not m.films:
        raise InputError(f"{m.rotor.name}: bearing_coefficients: the rotor has no oil film: allowed: a rotor with "
                         "one ([[bearings]] entry with model = 'short', or [journal])")
    if which is None:
        if len(m.films) > 1:
            raise InputError(f"{m.rotor.name}: bearing_coefficients: which = None with {len(m.films)} oil films "
                             f"({', '.join(j.name for j in m.films)}): allowed: which = an index, a label or "
                             "'node<k>' (Rotor.journal_index)")
        idx = 0
    else:
        idx = m.rotor.journal_index(which)
    n = speeds.size
    out = {name: np.empty(n) for name in ("e", "att", "som")}
    load = np.empty((n, 2))
    k = np.empty((n, 2, 2))
    c = np.empty((n, 2, 2))
    K = np.empty((n, 2, 2))
    C = np.empty((n, 2, 2))
    for i, s in enumerate(speeds):
        eq = static_equilibrium(m, s)
        k[i], c[i], K[i], C[i] = _film_coefficients(m, eq, idx, s)
        out["e"][i], out["att"][i], out["som"][i] = eq.eccentricities[idx], eq.attitudes_deg[idx], eq.sommerfelds[idx]
        load[i] = eq.loads_n[idx]
    return BearingCoefficients(speeds, out["e"], out["att"], load, out["som"], k, c, K, C, m.films[idx].name)


def journal_matrices(model: LinearModel, speed_rpm: float) -> tuple[np.ndarray, np.ndarray, StaticEquilibrium]:
    """The speed-dependent stiffness and damping as full ``(n_dof, n_dof)`` matrices, and the static equilibrium.

    Every oil film linearised at the static equilibrium of all journals at this speed, at its own translation DOFs
    (``K_j = (sigma_j / c_j) k_j``, ``C_j = (sigma_j / (c_j Omega)) c_j``), plus the linear bearings tabulated
    against speed at their coefficients there. ``model.K`` + these is the stiffness of the linearised rotor (pass
    them to :func:`rotorlib.modal.modal` as ``extra_stiffness`` and ``extra_damping``).

    Examples
    --------
    >>> from rotorlib import build_model, load_rotor
    >>> m = build_model(load_rotor("data/rig.toml"), "lmm", "oil")
    >>> Kb, Cb, eq = journal_matrices(m, 3000)
    >>> Kb.shape, int(np.count_nonzero(Kb)), int(np.count_nonzero(Cb))
    ((20, 20), 4, 4)
    >>> two = build_model(load_rotor("data/jeffcott_two_journals.toml"), "lmm", "oil")
    >>> int(np.count_nonzero(journal_matrices(two, 3000)[0]))   # two films, 2x2 each
    8
    """
    m = _model(model, "lmm", "journal_matrices")
    speed_rpm = checks.speed_rpm(speed_rpm, "journal_matrices")
    eq = static_equilibrium(m, speed_rpm)
    Kb = np.zeros((m.n_dof, m.n_dof))
    Cb = np.zeros((m.n_dof, m.n_dof))
    for b in m.tabulated:
        d = list(m.translation_dofs(b.node))
        Kt, Ct = b.coefficients(speed_rpm)
        Kb[np.ix_(d, d)] += Kt
        Cb[np.ix_(d, d)] += Ct
    for i, dofs in enumerate(m.film_dofs()):
        d = list(dofs)
        _, _, Kj, Cj = _film_coefficients(m, eq, i, speed_rpm)
        Kb[np.ix_(d, d)] += Kj
        Cb[np.ix_(d, d)] += Cj
    return Kb, Cb, eq
