"""The Hopf normal form of a vector field at a pair of eigenvalues ``+-i omega``: the first Lyapunov coefficient.

For ``xi' = A xi + B(xi, xi)/2 + C(xi, xi, xi)/6 + ...`` with ``A q = i omega q``, ``A^T p = -i omega p``,
``<p, q> = 1`` and ``<q, q> = 1`` (``<u, v> = conj(u) . v``), the restriction to the centre manifold,
``xi = z q + conj(z q) + ...``, has the normal form ``z' = (alpha + i omega) z + c1 |z|^2 z + ...`` with

``c1 = <p, C(q, q, conj q) + B(conj q, h20) + 2 B(q, h11)> / 2``, ``h11 = -A^-1 B(q, conj q)``,
``h20 = (2 i omega - A)^-1 B(q, q)``,

and ``l1 = Re(c1) / omega`` (Kuznetsov, *Elements of Applied Bifurcation Theory*, 3rd ed., Sect. 5.4): ``l1 < 0``
supercritical, ``l1 > 0`` subcritical (:func:`first_lyapunov`, generic: it knows nothing of rotors; tested on closed
forms). :mod:`rotorlib.hopf` applies it to the balanced rotor's field.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from .errors import InputError

__all__ = ["NormalForm", "first_lyapunov"]


@dataclass(frozen=True)
class NormalForm:
    """The Hopf normal form of ``xi' = A xi + B(xi, xi)/2 + C(xi, xi, xi)/6`` at a pair ``+-i omega``.

    Attributes
    ----------
    eigenvalue : complex
        The critical eigenvalue of ``A`` (imaginary part > 0; real part ~0 at a Hopf point).
    omega : float
        Its imaginary part (per unit of time of the system).
    q, p : ndarray
        Right and left eigenvectors, ``A q = lambda q``, ``A^T p = conj(lambda) p``, ``<p, q> = 1``, ``<q, q> = 1``
        (``<u, v> = conj(u) . v``); ``q`` has its largest entry real and positive.
    c1 : complex
        Cubic coefficient of ``z' = lambda z + c1 |z|^2 z`` (per unit of time).
    l1 : float
        First Lyapunov coefficient ``Re(c1) / omega``.
    h11, h20 : ndarray
        Second-order terms of the centre manifold, ``xi = z q + conj(z q) + h11 |z|^2 + (h20 z^2 + c.c.)/2 + ...``.
    """

    eigenvalue: complex
    omega: float
    q: np.ndarray
    p: np.ndarray
    c1: complex
    l1: float
    h11: np.ndarray
    h20: np.ndarray


def first_lyapunov(A: np.ndarray, B: Callable, C: Callable, eigenvalue: complex | None = None) -> NormalForm:
    """First Lyapunov coefficient of a Hopf point by Kuznetsov's invariant formula (module docstring).

    Parameters
    ----------
    A
        ``(n, n)`` real Jacobian at the equilibrium.
    B, C
        ``B(u, v)`` and ``C(u, v, w)``: the second and third derivatives of the field at the equilibrium as
        symmetric multilinear maps, accepting complex vectors.
    eigenvalue
        The critical eigenvalue (the one of ``A`` nearest to it is taken); None: of the eigenvalues with positive
        imaginary part, the one with the largest real part.

    Returns
    -------
    NormalForm

    Examples
    --------
    ``x' = -w y + s (x^2 + y^2) x``, ``y' = w x + s (x^2 + y^2) y``: with ``<q, q> = 1`` the complex coordinate is
    ``x + i y = sqrt(2) z``, so ``c1 = 2 s`` and ``l1 = 2 s / w``:

    >>> w, s = 2.0, -0.3
    >>> A = np.array([[0.0, -w], [w, 0.0]])
    >>> B = lambda u, v: np.zeros(2, dtype=complex)
    >>> C = lambda u, v, x: 2 * s * ((u @ v) * x + (u @ x) * v + (v @ x) * u)
    >>> nf = first_lyapunov(A, B, C)
    >>> round(nf.l1, 12), round(2 * s / w, 12)
    (-0.3, -0.3)
    """
    A = np.asarray(A, dtype=float)
    if A.ndim != 2 or A.shape[0] != A.shape[1] or not np.all(np.isfinite(A)):
        raise InputError(f"first_lyapunov: A of shape {A.shape}: allowed: a finite square real matrix")
    n = A.shape[0]
    lam, vl, vr = sla.eig(A, left=True, right=True)
    if eigenvalue is None:
        upper = np.flatnonzero(lam.imag > 0)
        if upper.size == 0:
            raise InputError("first_lyapunov: A has no complex eigenvalue: allowed: a Jacobian with a pair +-i omega")
        i = int(upper[np.argmax(lam[upper].real)])
    else:
        i = int(np.argmin(np.abs(lam - eigenvalue)))
        if not lam[i].imag > 0:
            raise InputError(f"first_lyapunov: eigenvalue = {eigenvalue!r}: the nearest eigenvalue of A, {lam[i]}, "
                             "is real: allowed: a pair +-i omega")
    lam_c = complex(lam[i])
    omega = lam_c.imag
    q = vr[:, i].astype(complex)
    q = q / np.linalg.norm(q)
    k = int(np.argmax(np.abs(q)))
    q = q * (abs(q[k]) / q[k])  # a phase that makes the largest entry real: q is then reproducible
    p = vl[:, i].astype(complex)  # p^H A = lambda p^H, i.e. A^T p = conj(lambda) p
    p = p / np.conj(np.vdot(p, q))  # <p, q> = p^H q = 1
    qb = np.conj(q)
    h11 = -np.linalg.solve(A, B(q, qb))
    h20 = np.linalg.solve(2j * omega * np.eye(n) - A, B(q, q))
    c1 = 0.5 * np.vdot(p, C(q, q, qb) + B(qb, h20) + 2 * B(q, h11))
    return NormalForm(lam_c, float(omega), q, p, complex(c1), float(c1.real / omega), h11, h20)
