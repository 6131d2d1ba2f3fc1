"""Steady unbalance response of the linear rotor in the frequency domain.

For the linear rotor at a speed (the oil films as their linear stand-ins, the paper's Fig. 10 assumption, or every
film linearised at the static equilibrium of that speed; linear bearings tabulated against speed at their
coefficients there) the steady response to the unbalance of Eq. (4) is ``q(t) = Re(Q exp(i Omega t))`` with

``(K - Omega^2 M + i Omega (C + Omega J)) Q = Omega^2 (Fc - i Fs)``,

where ``F_e = Omega^2 (Fc cos(Omega t) + Fs sin(Omega t))`` (:meth:`rotorlib.model.LinearModel.unbalance_force`).
Gravity and the static loads only shift the static position (about which the films are linearised) and are left out
of ``Q``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from . import checks
from .description import Rotor
from .errors import InputError
from .modal import _resolve, speed_matrices
from .model import LinearModel
from .record import default_dof
from .units import rpm_to_rad_s

__all__ = ["UnbalanceResponse", "unbalance_response"]


@dataclass
class UnbalanceResponse:
    """Complex amplitudes of the steady unbalance response.

    Attributes
    ----------
    speeds_rpm : ndarray
    dofs : tuple of str
    Q : ndarray
        ``(n_speeds, n_dofs)`` complex amplitudes (m): ``q(t) = Re(Q exp(i Omega t))``.
    """

    speeds_rpm: np.ndarray
    dofs: tuple[str, ...]
    Q: np.ndarray

    @property
    def default_dof(self) -> str:
        """The DOF a figure takes when none is named: the first y, else the first DOF
        (:func:`rotorlib.record.default_dof`, no journal)."""
        return default_dof(self.dofs, None)

    def amplitude(self, dof: str) -> np.ndarray:
        """Amplitude |Q| (m) of one DOF against speed (half the peak-to-peak of that coordinate)."""
        if dof not in self.dofs:
            raise InputError(f"DOF {dof!r} is not in this response: allowed: {', '.join(self.dofs)}")
        return np.abs(self.Q[:, self.dofs.index(dof)])

    def peak_speeds(self, dof: str) -> np.ndarray:
        """Speeds (rev/min) of the local maxima of |Q| along the speed grid, refined by a parabola through the
        three grid points around each."""
        a = self.amplitude(dof)
        s = self.speeds_rpm
        out = []
        for i in range(1, len(a) - 1):
            if a[i] > a[i - 1] and a[i] >= a[i + 1]:
                y0, y1, y2 = np.log(a[i - 1 : i + 2])
                h = s[i + 1] - s[i]
                d = (y0 - y2) / (2 * (y0 - 2 * y1 + y2))  # vertex of the parabola, in grid steps
                out.append(s[i] + d * h)
        return np.array(out)


def unbalance_response(
    rotor: Rotor | LinearModel,
    speeds_rpm: Sequence[float] | np.ndarray,
    dofs: Sequence[str],
    model: str = "lmm",
    journal: str | None = None,
) -> UnbalanceResponse:
    """Steady response to the rotor's unbalances at each speed, from the frequency-domain equation above.

    Parameters
    ----------
    rotor
        A description or an assembled model.
    speeds_rpm
        Speeds (rev/min, >= 0; > 0 with the films linearised).
    dofs
        DOF labels to keep (``"x4"``, ``"y4"``, ...).
    model : {"lmm", "fem"}
    journal : {None, "linearised", "spring", "oil"}
        How oil films enter, as in :func:`rotorlib.modal.modal`: None takes their stand-ins if every film has one
        (the rig), else linearises every film at the static equilibrium of each speed.

    Examples
    --------
    >>> from rotorlib import load_rotor
    >>> r = unbalance_response(load_rotor("data/rig.toml"), np.arange(1000, 8001, 25.0), ["x4"])
    >>> [round(float(s), -1) for s in r.peak_speeds("x4")]   # in-phase unbalance: two balance resonances, rev/min
    [1730.0, 6590.0]
    >>> jeff = unbalance_response(load_rotor("data/jeffcott_two_journals.toml"), np.arange(1500, 3001, 10.0),
    ...                           ["x2"])   # both films linearised at each speed: the film splits FW and BW
    >>> [round(float(s), -1) for s in jeff.peak_speeds("x2")]
    [2290.0, 2390.0]
    """
    speeds = checks.speeds(speeds_rpm, "unbalance_response", zero=True)
    dofs = checks.text_sequence(dofs, "unbalance_response", "dofs", allowed="a list of DOF labels such as ['x4']")
    m, how = _resolve(rotor, model, journal, "unbalance_response")
    idx = [m.dof(d) for d in dofs]
    Fc, Fs = m.unbalance_force()
    F = Fc - 1j * Fs
    Q = np.empty((len(speeds), len(idx)), dtype=complex)
    for i, s in enumerate(speeds):
        W = rpm_to_rad_s(s)
        K, C = speed_matrices(m, how, s, "unbalance_response")
        Z = K - W**2 * m.M + 1j * W * (C + W * m.J)
        Q[i] = np.linalg.solve(Z, W**2 * F)[idx]
    return UnbalanceResponse(speeds, tuple(dofs), Q)
