"""Assembled linear matrices of a rotor: one object that every analysis reads, from either discretisation.

:func:`build_model` turns a :class:`~rotorlib.description.Rotor` into a :class:`LinearModel` holding

``M q'' + (Omega J + C) q' + K q = F``

in the DOF order of the paper's Eq. (A.1) generalised to n nodes: ``[x_1, thy_1, ..., x_n, thy_n, y_1, thx_1, ...,
y_n, thx_n]``. Rotations are right-handed (``thy = dx/dz``, ``thx = -dy/dz``), so the y-plane matrices are the
x-plane ones with the translation-rotation couplings negated (the sign pattern of Eq. (A.6)). The shaft spins about
+z, from x to y, like the unbalance of Eq. (4). Angular momentum balance of a spinning rigid disc then gives
``Jd thx'' + Omega Jp thy' = Mx`` and ``Jd thy'' - Omega Jp thx' = My``: the printed Eq. (A.3) has the opposite
sign, which would make the unbalance excite the backward branch (tested in ``tests/test_modal.py``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import checks
from .description import Rotor
from .errors import InputError
from .fem import fem_shaft
from .lmm import lmm_shaft

__all__ = ["LinearModel", "build_model", "plane_to_full", "rayleigh_coefficients"]

MODELS = ("lmm", "fem")
JOURNAL_MODES = ("oil", "spring")


def plane_to_full(Px: np.ndarray) -> np.ndarray:
    """Both-plane matrix ``diag(P, T P T)`` from an x-plane matrix, ``T = diag(1, -1, 1, -1, ...)``.

    ``T`` maps the y-plane DOFs ``(y, thx)`` to the beam's ``(y, dy/dz)``.

    Examples
    --------
    >>> plane_to_full(np.array([[1.0, 2.0], [2.0, 3.0]])).astype(int).tolist()
    [[1, 2, 0, 0], [2, 3, 0, 0], [0, 0, 1, -2], [0, 0, -2, 3]]
    """
    t = np.tile([1.0, -1.0], Px.shape[0] // 2)
    n = Px.shape[0]
    out = np.zeros((2 * n, 2 * n))
    out[:n, :n] = Px
    out[n:, n:] = t[:, None] * Px * t[None, :]
    return out


def rayleigh_coefficients(omega1: float, omega2: float, xi1: float, xi2: float) -> tuple[float, float]:
    """Rayleigh ``alpha`` (1/s) and ``beta`` (s) giving ``C = alpha M + beta K`` ratios xi1, xi2 at omega1, omega2.

    The modal ratio of proportional damping is ``xi = alpha / (2 omega) + beta omega / 2``; solving it at two
    frequencies (rad/s) gives the formulas below. The paper's Eq. (A.10), written for rev/min, has the factors of
    alpha and beta swapped: alpha needs ``pi/15`` and beta ``60/pi``.

    Examples
    --------
    >>> a, b = rayleigh_coefficients(10.0, 30.0, 0.02, 0.04)
    >>> round(a / 20 + b * 10 / 2, 12), round(a / 60 + b * 30 / 2, 12)
    (0.02, 0.04)
    """
    if not 0 < omega1 < omega2 and not 0 < omega2 < omega1:
        raise InputError(
            f"rayleigh_coefficients: omega1 = {omega1}, omega2 = {omega2}: allowed: two distinct positive frequencies"
        )
    den = omega2**2 - omega1**2
    alpha = 2 * omega1 * omega2 * (xi1 * omega2 - xi2 * omega1) / den
    beta = 2 * (xi2 * omega2 - xi1 * omega1) / den
    return alpha, beta


@dataclass
class LinearModel:
    """Linear matrices of a rotor, in SI units, DOF order of Eq. (A.1).

    Attributes
    ----------
    rotor : Rotor
        The description it was built from.
    kind : {"lmm", "fem"}
    journal : {"oil", "spring", None}
        How the oil-film bearings are represented: ``"oil"`` leaves them out of K and C (their nonlinear forces act
        there: :attr:`films`), ``"spring"`` puts their linear stand-ins (each film's ``spring``) in; None if the
        rotor has no oil-film bearing.
    z : ndarray
        Axial position of each model node (m).
    nodes : list of int
        Description node of each model node that is one (None for FEM interior mesh nodes).
    M, K, J, C : ndarray
        Mass, stiffness, gyroscopic-per-unit-spin (``G = Omega J``) and damping (Rayleigh plus bearing dampers).
        Linear bearings tabulated against speed are not in K and C: :meth:`K_at` and :meth:`C_at` add them.
    alpha, beta : float
        Rayleigh coefficients in ``C``.
    """

    rotor: Rotor
    kind: str
    journal: str | None
    z: np.ndarray
    nodes: list[int | None]
    M: np.ndarray
    K: np.ndarray
    J: np.ndarray
    C: np.ndarray
    alpha: float = 0.0
    beta: float = 0.0
    _index: dict[int, int] = field(default_factory=dict, repr=False)

    @property
    def films(self) -> tuple:
        """The oil-film bearings acting as nonlinear forces (every journal with ``journal="oil"``, else none)."""
        return self.rotor.journals if self.journal == "oil" else ()

    def film_dofs(self) -> list[tuple[int, int]]:
        """``(x, y)`` DOF indices of each film of :attr:`films`, in order."""
        return [self.translation_dofs(j.node) for j in self.films]

    @property
    def tabulated(self) -> tuple:
        """The linear bearings whose coefficients depend on speed (added by :meth:`K_at`, :meth:`C_at`)."""
        return tuple(b for b in self.rotor.bearings if b.tabulated)

    def K_at(self, speed_rpm: float) -> np.ndarray:
        """Stiffness at a speed: :attr:`K` plus the tabulated bearings' stiffness there."""
        return self._with_tabulated(self.K, speed_rpm, 0)

    def C_at(self, speed_rpm: float) -> np.ndarray:
        """Damping at a speed: :attr:`C` plus the tabulated bearings' damping there."""
        return self._with_tabulated(self.C, speed_rpm, 1)

    def _with_tabulated(self, A: np.ndarray, speed_rpm: float, which: int) -> np.ndarray:
        if not self.tabulated:
            return A
        A = A.copy()
        for b in self.tabulated:
            ix, iy = self.translation_dofs(b.node)
            A[np.ix_([ix, iy], [ix, iy])] += b.coefficients(speed_rpm)[which]
        return A

    @property
    def n_nodes(self) -> int:
        """Number of model (mesh) nodes."""
        return len(self.z)

    @property
    def n_dof(self) -> int:
        """Number of degrees of freedom (4 per node)."""
        return 4 * self.n_nodes

    def mesh_node(self, node: int) -> int:
        """1-based model node of description node ``node`` (the paper's FEM numbering for the FEM).

        Examples
        --------
        >>> from rotorlib import load_rotor
        >>> build_model(load_rotor("data/rig.toml"), "fem").mesh_node(5)
        26
        """
        if node not in self._index:
            allowed = sorted(self._index)
            raise InputError(f"{self.kind} model of {self.rotor.name}: node {node} does not exist: "
                             f"allowed: description nodes {allowed}")
        return self._index[node] + 1

    def dof(self, label: str) -> int:
        """Index of a DOF named by direction and description node: ``"x5"``, ``"y3"``, ``"thx2"``, ``"thy2"``.

        Examples
        --------
        >>> from rotorlib import load_rotor
        >>> m = build_model(load_rotor("data/rig.toml"), "lmm")
        >>> [m.dof(s) for s in ("x1", "thy1", "x5", "y1", "thx1", "y5")]   # Eq. (A.1), 0-based
        [0, 1, 8, 10, 11, 18]
        """
        for prefix, plane, offset in (("thx", 1, 1), ("thy", 0, 1), ("x", 0, 0), ("y", 1, 0)):
            if isinstance(label, str) and label.startswith(prefix) and label[len(prefix):].isdigit():
                node = int(label[len(prefix):])
                if node not in self._index:
                    raise InputError(f"{self.kind} model of {self.rotor.name}: DOF {label!r}: node {node} does not "
                                     f"exist: allowed: description nodes {sorted(self._index)}")
                k = self.mesh_node(node) - 1
                return plane * 2 * self.n_nodes + 2 * k + offset
        raise InputError(f"DOF label {label!r} is not understood: allowed: x<node>, y<node>, thx<node>, thy<node>")

    def translation_dofs(self, node: int) -> tuple[int, int]:
        """Indices of ``x`` and ``y`` of a description node."""
        return self.dof(f"x{node}"), self.dof(f"y{node}")

    def gravity_force(self) -> np.ndarray:
        """Weight as a nodal force vector (N), acting along -y: consistent with M (Eq. (13) for the LMM).

        Examples
        --------
        >>> from rotorlib import load_rotor
        >>> m = build_model(load_rotor("data/rig.toml"), "lmm")
        >>> round(-float(m.gravity_force().sum()) / 9.81, 5)   # total mass, kg
        1.34746
        """
        r = np.zeros(self.n_dof)
        r[2 * self.n_nodes :: 2] = 1.0  # rigid translation along y (every y, no rotation)
        return -self.rotor.gravity * (self.M @ r)

    def static_force(self) -> np.ndarray:
        """Every constant force (N): the weight (:meth:`gravity_force`) and the static loads of the description.

        Examples
        --------
        >>> from rotorlib import load_rotor
        >>> rig = load_rotor("data/rig.toml")
        >>> m = build_model(rig, "lmm")
        >>> bool(np.array_equal(m.static_force(), m.gravity_force()))   # the rig has no other load
        True
        """
        F = self.gravity_force()
        for ld in self.rotor.loads:
            ix, iy = self.translation_dofs(ld.node)
            F[ix] += ld.fx
            F[iy] += ld.fy
        return F

    def unbalance_force(self) -> tuple[np.ndarray, np.ndarray]:
        """Unbalance force per ``Omega^2``, split into the parts multiplying ``cos(tau)`` and ``sin(tau)``.

        ``F_e(tau) = Omega^2 (Fc cos(tau) + Fs sin(tau))``, which is Eq. (4): ``me Omega^2 cos(tau + phi)`` along x
        and ``me Omega^2 sin(tau + phi)`` along y at each unbalanced node.
        """
        Fc = np.zeros(self.n_dof)
        Fs = np.zeros(self.n_dof)
        for u in self.rotor.unbalances:
            ix, iy = self.translation_dofs(u.node)
            ph = np.deg2rad(u.phase_deg)
            Fc[ix] += u.me * np.cos(ph)
            Fs[ix] -= u.me * np.sin(ph)
            Fc[iy] += u.me * np.sin(ph)
            Fs[iy] += u.me * np.cos(ph)
        return Fc, Fs


def _structure(rotor: Rotor, kind: str):
    if kind == "lmm":
        z, nodes, Kx, Mx, Px = lmm_shaft(rotor)
        index = {n: i for i, n in enumerate(nodes)}
        mesh_nodes: list[int | None] = list(nodes)
    elif kind == "fem":
        z, mesh_of_node, Kx, Mx, Px = fem_shaft(rotor)
        index = {n + 1: m for n, m in enumerate(mesh_of_node)}
        mesh_nodes = [None] * len(z)
        for n, m in index.items():
            mesh_nodes[m] = n
    else:
        raise InputError(f"model = {kind!r}: allowed: one of {MODELS}")
    for p in rotor.points:
        k = index[p.node]
        Mx[2 * k, 2 * k] += p.mass
        Mx[2 * k + 1, 2 * k + 1] += p.Jd
        Px[2 * k + 1, 2 * k + 1] += p.Jp
    _check_mass(rotor, kind, Mx, mesh_nodes)
    return z, mesh_nodes, index, Kx, Mx, Px


def _check_mass(rotor: Rotor, kind: str, Mx: np.ndarray, mesh_nodes: list[int | None]) -> None:
    # A DOF with nothing on the mass diagonal makes M singular (the LMM's M is diagonal; the FEM's
    # is a sum of positive definite element blocks plus the points, so its diagonal tells as well).
    # Every analysis inverts M, and numpy would fail later with a bare "Singular matrix" (or eigh
    # with "leading minor not positive definite"): name the node and the fix instead.
    for k in range(Mx.shape[0] // 2):
        for dof, what in ((2 * k, "mass"), (2 * k + 1, "Jd")):
            if Mx[dof, dof] > 0:
                continue
            node = mesh_nodes[k]
            where = f"node {node}" if node is not None else f"mesh node {k + 1}"
            if kind == "lmm":
                allowed = ("a [[points]] entry with mass > 0 and Jd > 0 at every LMM node, "
                           'or [lmm] shaft_mass = "lumped" (a shaft with density > 0)')
            else:
                allowed = ("sections with density > 0, "
                           "or a [[points]] entry with mass > 0 and Jd > 0 there")
            raise InputError(f"{kind} model of {rotor.name}: {where} has zero {what}, "
                             f"so the mass matrix is singular: allowed: {allowed}")


def _add_bearing(K: np.ndarray, C: np.ndarray, n_nodes: int, k: int, b, speed_rpm: float | None = None) -> None:
    """Add a linear bearing's 2x2 stiffness and damping at mesh node ``k`` (a tabulated one at ``speed_rpm``)."""
    ix, iy = 2 * k, 2 * n_nodes + 2 * k
    Kb, Cb = b.coefficients(speed_rpm)
    K[np.ix_([ix, iy], [ix, iy])] += Kb
    C[np.ix_([ix, iy], [ix, iy])] += Cb


def build_model(rotor: Rotor, model: str = "lmm", journal: str = "oil") -> LinearModel:
    """Assemble the linear matrices of a rotor.

    Parameters
    ----------
    rotor
        The description.
    model : {"lmm", "fem"}
        The paper's lumped-mass model or the Timoshenko FEM.
    journal : {"oil", "spring"}
        ``"oil"``: every oil-film bearing is left to its nonlinear force (nothing in K, C). ``"spring"``: their
        linear stand-ins (each film's ``spring``) are added (the paper's assumption for the natural frequencies and
        Fig. 10). Ignored for a rotor without an oil-film bearing.

    Notes
    -----
    Rayleigh damping ``alpha M + beta K`` is fitted to ``[damping].ratios`` at the undamped natural frequencies of
    ``[damping].modes`` of the same discretisation *with the journal as a spring* (the configuration in which the
    paper quotes 28.6 and 105 Hz); ``K`` in ``beta K`` is this model's own stiffness, as Eq. (A.9) reads, so it
    includes the linear bearings' springs (for the rig ``beta k_blx`` adds 2.3e4 N s/m at point 2, 11 times its own
    damper) but not the oil film. Bearing dampers add on top.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> m = build_model(load_rotor("data/rig.toml"), "lmm")
    >>> m.n_dof, m.kind, m.journal
    (20, 'lmm', 'oil')
    """
    checks.rotor(rotor, "build_model", model=False)
    checks.choice(model, MODELS, "build_model", "model")
    checks.choice(journal, JOURNAL_MODES, "build_model", "journal")
    try:
        z, mesh_nodes, index, Kx, Mx, Px = _structure(rotor, model)
    except OverflowError:  # a 1e300 m diameter: the plausibility warning of the description named it
        raise InputError(f"build_model: {rotor.name}: a section's matrices overflow: allowed: descriptions with "
                         "values in the ranges of data/README.md") from None
    n = len(z)
    M = plane_to_full(Mx)
    K = plane_to_full(Kx)
    t = np.tile([1.0, -1.0], n)
    J = np.zeros_like(M)
    # thy-equations get -Jp thx', thx-equations +Jp thy' (module docstring); T turns thx into -dy/dz
    J[:2 * n, 2 * n:] = Px * t[None, :]
    J[2 * n:, :2 * n] = -t[:, None] * Px
    C = np.zeros_like(M)
    for b in rotor.bearings:
        if not b.tabulated:  # a table's coefficients depend on speed: K_at and C_at add them
            _add_bearing(K, C, n, index[b.node], b)
    jmode: str | None = None
    if rotor.journals:
        jmode = journal
        if journal == "spring":
            for j in rotor.journals:
                _add_bearing(K, C, n, index[j.node], _stand_in(rotor, j, "journal = 'spring'"))
    alpha = beta = 0.0
    if rotor.damping is not None:
        alpha, beta = _rayleigh_fit(rotor, model, M, K, C, index, n, jmode)
        C = C + alpha * M + beta * K
    for name, a in (("M", M), ("K", K), ("J", J), ("C", C)):
        if not np.all(np.isfinite(a)):  # an absurd value (1e300 m) overflowed: the plausibility warning named it
            raise InputError(f"build_model: {rotor.name}: {name} has non-finite entries (overflow): allowed: "
                             "descriptions with values in the ranges of data/README.md")
    return LinearModel(rotor, model, jmode, z, mesh_nodes, M, K, J, C, alpha, beta, index)


def _rayleigh_fit(rotor, model, M, K, C, index, n, jmode) -> tuple[float, float]:
    Kref = K
    if jmode == "oil":
        Kref = K.copy()
        for j in rotor.journals:
            _add_bearing(Kref, np.zeros_like(C), n, index[j.node], _stand_in(rotor, j, "[damping] (Rayleigh fit)"))
    # at rest the planes decouple; number the modes of the x-plane (the same as the y-plane's for isotropic bearings)
    h = 2 * n
    w = undamped_frequencies(M[:h, :h], Kref[:h, :h])
    w = w[w > 1e-6 * w.max()]
    m1, m2 = rotor.damping.modes
    if max(m1, m2) > len(w):
        raise InputError(f"{rotor.name}: damping.modes = {rotor.damping.modes}: allowed: modes 1..{len(w)}")
    return rayleigh_coefficients(w[m1 - 1], w[m2 - 1], *rotor.damping.ratios)


def _stand_in(rotor: Rotor, journal, use: str):
    """The linear stand-in of an oil film, refused with what to do if the description gives none."""
    if journal.spring is None:
        raise InputError(f"{rotor.name}: {use} takes each oil film's linear stand-in, and {journal.name} has none: "
                         "allowed: a spring table on that bearing ({kxx, kyy, ...}); analyses that need linear "
                         "coefficients otherwise linearise the film at its static equilibrium")
    if journal.spring.tabulated:
        raise InputError(f"{rotor.name}: {use}: the stand-in of {journal.name} is tabulated against speed: allowed: "
                         "constant coefficients for a stand-in (it stands for the film at rest)")
    return journal.spring


def undamped_frequencies(M: np.ndarray, K: np.ndarray) -> np.ndarray:
    """Undamped natural frequencies (rad/s, ascending) of ``K - w^2 M``, rigid-body zeros included."""
    from scipy.linalg import eigh

    w2 = eigh(K, M, eigvals_only=True)
    return np.sqrt(np.clip(w2, 0.0, None))
