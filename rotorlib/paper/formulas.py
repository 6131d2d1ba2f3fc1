"""The paper's printed formulas of Sect. 2 and Appendix A, transcribed as printed, defects included.

rotorlib builds its model from the physics, not from these (``rotorlib.lmm``, ``rotorlib.bearings.short``,
``rotorlib.model.rayleigh_coefficients``). They are here so that notebook 01 can set each printed formula beside the
implementation and show where the print is wrong:

* the stiffness matrices (A.5) and (A.6) as printed, token by token, and where their rows are garbled
  (:func:`diagonal_defects`); the coefficient formulas ``k_ij`` under (A.6), which are right
  (:func:`stiffness_from_coefficients`);
* the gyroscopic matrix (A.3) with its printed sign (:func:`with_printed_gyroscopic_sign`);
* the Rayleigh coefficients of Eq. (A.10) as printed, with the factors of alpha and beta swapped
  (:func:`printed_rayleigh_coefficients`), and corrected (:func:`rayleigh_coefficients_rpm`);
* the force vector of Eq. (5) as printed (:data:`PRINTED_EQ5`);
* Capone's oil-film force, Eqs. (8)-(12), as printed: no leading minus, the angle of Eq. (12) with ``sign()``
  (:func:`printed_capone`);
* the inertias Table 1 prints as ``J_n``, read back as the solid cylinder and the bored disc they are
  (:func:`solid_cylinder_from_inertia`, :func:`bored_disc_from_inertia`).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import numpy as np

from ..errors import InputError
from ..model import LinearModel

__all__ = [
    "PRINTED_A5",
    "PRINTED_A6",
    "PRINTED_EQ5",
    "bored_disc_from_inertia",
    "diagonal_defects",
    "printed_capone",
    "printed_rayleigh_coefficients",
    "rayleigh_coefficients_rpm",
    "rayleigh_ratios",
    "solid_cylinder_from_inertia",
    "stiffness_from_coefficients",
    "with_printed_gyroscopic_sign",
]

#: Eq. (A.5) as printed, row by row ("kb" = k33 + k_blx): rows 1 and 8 have 11 entries, row 6 nine.
PRINTED_A5: tuple[str, ...] = (
    "k11 k12 k13 k14 0 0 0 0 0 0 0", "k12 k22 k23 k24 0 0 0 0 0 0", "k13 k23 kb k34 k35 k36 0 0 0 0",
    "k14 k24 k34 k44 k45 k46 0 0 0 0", "0 0 k35 k45 k55 k56 k57 k58 0 0", "0 0 k36 k46 k56 k67 k68 0 0",
    "0 0 0 0 k57 k67 k77 k78 k79 k7,10", "0 0 0 0 0 k58 k68 k78 k88 k89 k8,10",
    "0 0 0 0 0 0 k79 k89 k99 k9,10", "0 0 0 0 0 0 k7,10 k8,10 k9,10 k10,10",
)

#: Eq. (A.6) as printed ("kb" = k33 + k_bly): nine rows, row 8 missing.
PRINTED_A6: tuple[str, ...] = (
    "k11 -k12 k13 -k14 0 0 0 0 0 0", "-k12 k22 -k23 k24 0 0 0 0 0 0", "k13 -k23 kb -k34 k35 -k36 0 0 0 0",
    "-k14 k24 -k34 k44 -k45 k46 0 0 0 0", "0 0 k35 -k45 k55 -k56 k57 -k58 0 0",
    "0 0 -k36 k46 -k56 k66 -k67 k68 0 0", "0 0 0 0 k57 -k67 k77 -k78 k79 -k7,10",
    "0 0 0 0 0 0 k79 -k89 k89 -k9,10", "0 0 0 0 0 0 -k7,10 k8,10 -k9,10 k10,10",
)

#: Eq. (5) as printed, entry by entry: 21 entries for 20 DOFs.
PRINTED_EQ5: tuple[str, ...] = tuple("0 0 0 0 0 0 0 0 F_bx5 0 0 0 0 0 0 0 0 0 0 F_by5 0".split())


def diagonal_defects(rows: Sequence[str]) -> list[str]:
    """Where a printed 10x10 stiffness matrix has a row of the wrong length or a diagonal entry missing or misplaced.

    Parameters
    ----------
    rows
        The matrix as printed, one string of space-separated tokens per row (``"k11 -k12 0 ..."``); row 3's diagonal
        is ``"kb"`` (``k33`` plus the left bearing's stiffness), row 10's ``"k10,10"``.

    Returns
    -------
    list of str
        One phrase per defect, in row order; empty for a well-formed matrix.

    Examples
    --------
    >>> diagonal_defects(PRINTED_A6)
    ['9 rows', 'row 8 has no k88', 'row 9 has no k99']
    """
    if isinstance(rows, str) or not all(isinstance(r, str) for r in rows):
        raise InputError(f"diagonal_defects: rows = {rows!r}: allowed: a sequence of strings, one per row")
    out = [f"{len(rows)} rows"] if len(rows) != 10 else []
    for i, row in enumerate(rows, 1):
        tok = [t.lstrip("-") for t in row.split()]
        diag = "kb" if i == 3 else (f"k{i}{i}" if i < 10 else "k10,10")
        if len(tok) != 10:
            out.append(f"row {i} has {len(tok)} entries")
        if diag not in tok:
            out.append(f"row {i} has no {diag}")
        elif tok.index(diag) != i - 1:
            out.append(f"row {i}: {diag} in column {tok.index(diag) + 1}")
    return out


def stiffness_from_coefficients(lengths: Sequence[float], EI: float, k_bearing: float = 0.0) -> np.ndarray:
    """The x-plane stiffness matrix filled from Appendix A's coefficient formulas, entry ``(i, j) = k_ij``.

    The ``k_ij`` listed under Eq. (A.6) (``k11 = a11``, ..., ``k10,10 = l4 a24 - a34``) with the ``a_ri`` of
    Eq. (A.7): ``a1i = 12 EI / li^3``, ``a2i = li a1i / 2``, ``a3i = li^2 a1i / 6``; the left bearing's stiffness is
    added at ``k33`` (the printed ``k33 + k_blx``).

    Parameters
    ----------
    lengths
        The four section lengths l1..l4 (m) of the five-point rotor.
    EI
        Bending stiffness of the (uniform) shaft (N m^2).
    k_bearing
        Left bearing's stiffness at point 2 (N/m).

    Returns
    -------
    ndarray
        ``(10, 10)`` symmetric, DOF order ``[x1, thy1, ..., x5, thy5]``.

    Examples
    --------
    A free beam has the rigid-body motions in its null space: translation and rotation.

    >>> K = stiffness_from_coefficients([0.1, 0.2, 0.2, 0.1], 20.0)
    >>> z = np.array([0.0, 0.1, 0.3, 0.5, 0.6])
    >>> trans, rot = np.zeros(10), np.zeros(10)
    >>> trans[::2] = 1.0
    >>> rot[::2], rot[1::2] = z, 1.0
    >>> float(np.abs(K @ trans).max()) < 1e-9, float(np.abs(K @ rot).max()) < 1e-9
    (True, True)
    """
    l = [float(v) for v in lengths]
    if len(l) != 4 or not all(v > 0 for v in l) or not EI > 0:
        raise InputError(f"stiffness_from_coefficients: lengths = {lengths!r}, EI = {EI!r}: allowed: four positive "
                         "lengths (m) and EI > 0 (N m^2)")
    a1 = [12 * EI / li**3 for li in l]
    a = {(1, i + 1): a1[i] for i in range(4)}
    a |= {(2, i + 1): l[i] * a1[i] / 2 for i in range(4)}
    a |= {(3, i + 1): l[i] ** 2 * a1[i] / 6 for i in range(4)}
    l1, l2, l3, l4 = l
    k = {  # Appendix A, the k_ij below Eq. (A.6), transcribed
        (1, 1): a[1, 1], (1, 2): a[2, 1], (1, 3): -a[1, 1], (1, 4): a[2, 1],
        (2, 2): l1 * a[2, 1] - a[3, 1], (2, 3): -a[2, 1], (2, 4): a[3, 1],
        (3, 3): a[1, 1] + a[1, 2], (3, 4): -a[2, 1] + a[2, 2], (3, 5): -a[1, 2], (3, 6): a[2, 2],
        (4, 4): l1 * a[2, 1] - a[3, 1] + l2 * a[2, 2] - a[3, 2], (4, 5): -a[2, 2], (4, 6): a[3, 2],
        (5, 5): a[1, 2] + a[1, 3], (5, 6): -a[2, 2] + a[2, 3], (5, 7): -a[1, 3], (5, 8): a[2, 3],
        (6, 6): l2 * a[2, 2] - a[3, 2] + l3 * a[2, 3] - a[3, 3], (6, 7): -a[2, 3], (6, 8): a[3, 3],
        (7, 7): a[1, 3] + a[1, 4], (7, 8): -a[2, 3] + a[2, 4], (7, 9): -a[1, 4], (7, 10): a[2, 4],
        (8, 8): l3 * a[2, 3] - a[3, 3] + l4 * a[2, 4] - a[3, 4], (8, 9): -a[2, 4], (8, 10): a[3, 4],
        (9, 9): a[1, 4], (9, 10): -a[2, 4], (10, 10): l4 * a[2, 4] - a[3, 4],
    }
    K = np.zeros((10, 10))
    for (i, j), v in k.items():
        K[i - 1, j - 1] = K[j - 1, i - 1] = v
    K[2, 2] += float(k_bearing)  # k33 + k_blx
    return K


def with_printed_gyroscopic_sign(model: LinearModel) -> LinearModel:
    """A copy of the model with Eq. (A.3)'s printed gyroscopic matrix, ``J`` of the opposite sign.

    Examples
    --------
    >>> from rotorlib import build_model, load_rotor
    >>> m = build_model(load_rotor("data/rig.toml"), "lmm", "spring")
    >>> bool(np.array_equal(with_printed_gyroscopic_sign(m).J, -m.J))
    True
    """
    if not isinstance(model, LinearModel):
        raise InputError(f"with_printed_gyroscopic_sign: model is a {type(model).__name__}: allowed: a LinearModel "
                         "(build_model)")
    return dataclasses.replace(model, J=-model.J)


def _rpm_pair(n1: float, n2: float, where: str) -> None:
    if not (n1 > 0 and n2 > 0 and n1 != n2):
        raise InputError(f"{where}: n1 = {n1!r}, n2 = {n2!r}: allowed: two distinct positive speeds (rev/min)")


def printed_rayleigh_coefficients(n1: float, n2: float, xi1: float, xi2: float) -> tuple[float, float]:
    """Eq. (A.10) as printed: Rayleigh alpha (1/s) and beta (s) from the natural frequencies in rev/min.

    The print has ``alpha = 60 (n2 xi1 - n1 xi2) n1 n2 / (pi (n2^2 - n1^2))`` and
    ``beta = pi (n2 xi2 - n1 xi1) / (15 (n2^2 - n1^2))``: the factors ``60/pi`` and ``pi/15`` belong the other way
    round (:func:`rayleigh_coefficients_rpm`).

    Examples
    --------
    The printed pair does not give back the ratios it was asked for:

    >>> from rotorlib.units import rpm_to_rad_s
    >>> a, b = printed_rayleigh_coefficients(1716.0, 6300.0, 0.02, 0.04)
    >>> [round(r, 3) for r in rayleigh_ratios(a, b, rpm_to_rad_s(np.array([1716.0, 6300.0])))]
    [0.897, 0.245]
    """
    _rpm_pair(n1, n2, "printed_rayleigh_coefficients")
    den = n2**2 - n1**2
    return 60 * (n2 * xi1 - n1 * xi2) * n1 * n2 / (np.pi * den), np.pi * (n2 * xi2 - n1 * xi1) / (15 * den)


def rayleigh_coefficients_rpm(n1: float, n2: float, xi1: float, xi2: float) -> tuple[float, float]:
    """Eq. (A.10) with its factors swapped back: alpha with ``pi/15``, beta with ``60/pi`` (frequencies in rev/min).

    The same as :func:`rotorlib.model.rayleigh_coefficients` at ``omega = pi n / 30``.

    Examples
    --------
    >>> from rotorlib import rayleigh_coefficients
    >>> from rotorlib.units import rpm_to_rad_s
    >>> a, b = rayleigh_coefficients_rpm(1716.0, 6300.0, 0.02, 0.04)
    >>> ar, br = rayleigh_coefficients(rpm_to_rad_s(1716.0), rpm_to_rad_s(6300.0), 0.02, 0.04)
    >>> bool(np.isclose(a, ar, rtol=1e-12)), bool(np.isclose(b, br, rtol=1e-12))
    (True, True)
    """
    _rpm_pair(n1, n2, "rayleigh_coefficients_rpm")
    den = n2**2 - n1**2
    return np.pi * (n2 * xi1 - n1 * xi2) * n1 * n2 / (15 * den), 60 * (n2 * xi2 - n1 * xi1) / (np.pi * den)


def rayleigh_ratios(alpha: float, beta: float, omegas: Sequence[float] | np.ndarray) -> list[float]:
    """Modal damping ratios ``xi = alpha / (2 omega) + beta omega / 2`` that ``alpha M + beta K`` gives at ``omegas``.

    Examples
    --------
    >>> rayleigh_ratios(0.0, 0.002, [10.0, 20.0])
    [0.01, 0.02]
    """
    w = np.asarray(omegas, dtype=float)
    if w.ndim != 1 or not np.all(w > 0):
        raise InputError(f"rayleigh_ratios: omegas = {omegas!r}: allowed: positive angular frequencies (rad/s)")
    return [float(alpha / (2 * v) + beta * v / 2) for v in w]


def printed_capone(x, y, dx, dy) -> np.ndarray:
    """Eqs. (8)-(12) exactly as printed, over sigma: no leading minus, the alpha of Eq. (12) with ``sign()``.

    Dimensionless journal position ``(x, y)`` (over the clearance) and velocity per ``tau = Omega t``; arrays
    broadcast. Returns ``[fx, fy]`` (shape ``(2,) + broadcast shape``), NaN where the print divides 0 by 0 (the
    half-speed whirl ``x - 2 y' = y + 2 x' = 0``). The force on the journal is
    :func:`rotorlib.bearings.short.capone_force`; this is minus it wherever ``Y = y + 2 x' != 0``.

    Examples
    --------
    The journal at rest below the centre: the printed force pushes it down, against the film.

    >>> [round(float(v), 4) for v in printed_capone(0.0, -0.5, 0.0, 0.0)]
    [-2.4184, -1.7778]
    """
    x, y, dx, dy = (np.asarray(v, dtype=float) for v in (x, y, dx, dy))
    X, Y = x - 2 * dy, y + 2 * dx
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = Y / X
        alpha = np.arctan(ratio) - np.pi / 2 * np.sign(ratio) - np.pi / 2 * np.sign(Y)
        D = 1 - x**2 - y**2
        uu = y * np.cos(alpha) - x * np.sin(alpha)
        G = 2 / np.sqrt(D) * (np.pi / 2 + np.arctan(uu / np.sqrt(D)))
        V = (2 + uu * G) / D
        s = x * np.cos(alpha) + y * np.sin(alpha)
        S = s / (1 - s**2)
        pref = np.sqrt(X**2 + Y**2) / D
        return np.array([pref * (3 * x * V - np.sin(alpha) * G - 2 * np.cos(alpha) * S),
                         pref * (3 * y * V + np.cos(alpha) * G - 2 * np.sin(alpha) * S)])


def solid_cylinder_from_inertia(mass: float, Jp: float, Jd: float) -> tuple[float, float]:
    """Diameter and length (m) of the solid cylinder with these inertias: ``Jp = m d^2 / 8``,
    ``Jd = m (d^2 / 16 + w^2 / 12)``.

    Examples
    --------
    >>> d, w = solid_cylinder_from_inertia(1.0, 0.02**2 / 8, 0.02**2 / 16 + 0.03**2 / 12)
    >>> round(d, 6), round(w, 6)
    (0.02, 0.03)
    """
    if not (mass > 0 and Jp > 0 and Jd > Jp / 2):
        raise InputError(f"solid_cylinder_from_inertia: mass = {mass!r}, Jp = {Jp!r}, Jd = {Jd!r}: allowed: "
                         "mass > 0, Jp > 0 and Jd > Jp / 2")
    d = math.sqrt(8 * Jp / mass)
    return d, math.sqrt(12 * (Jd / mass - d**2 / 16))


def bored_disc_from_inertia(mass: float, Jp: float, Jd: float, bore: float) -> tuple[float, float]:
    """Outer diameter and width (m) of the disc bored for a shaft of diameter ``bore`` with these inertias:
    ``Jp = m (ro^2 + ri^2) / 2``, ``Jd = Jp / 2 + m w^2 / 12``.

    Examples
    --------
    >>> ro, ri, w, m = 0.04, 0.005, 0.015, 0.6
    >>> Jp = m * (ro**2 + ri**2) / 2
    >>> [round(v, 6) for v in bored_disc_from_inertia(m, Jp, Jp / 2 + m * w**2 / 12, 2 * ri)]
    [0.08, 0.015]
    """
    ri = bore / 2
    if not (mass > 0 and bore > 0 and 2 * Jp / mass > ri**2 and Jd > Jp / 2):
        raise InputError(f"bored_disc_from_inertia: mass = {mass!r}, Jp = {Jp!r}, Jd = {Jd!r}, bore = {bore!r}: "
                         "allowed: mass > 0, bore > 0, Jp > m bore^2 / 8 and Jd > Jp / 2")
    ro = math.sqrt(2 * Jp / mass - ri**2)
    return 2 * ro, math.sqrt(12 * (Jd - Jp / 2) / mass)
