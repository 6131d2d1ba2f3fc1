"""The contract every oil-film model meets (as scipy's ``OdeSolver`` is for its solvers).

A film model works in the journal's dimensionless frame: position ``(x, y)`` over the radial clearance, velocities
per ``tau = Omega t`` (over the clearance), force over a scale ``sigma(Omega)`` (N) that the model defines. Every
analysis reaches a film only through this contract:

* :meth:`FilmModel.force` and :meth:`FilmModel.jacobian`: the force and its derivatives with respect to
  ``(x, y, x', y')``, vectorised (the static solve, the linearisation, the reference ``solve_ivp`` integrator);
* :meth:`FilmModel.coefficients`: the linearised stiffness and damping at a static position;
* :meth:`FilmModel.scale`: ``sigma`` of a bearing (its geometry and oil) at a spin speed;
* :meth:`FilmModel.equilibrium_guess`: a start for the static solve under a load;
* :attr:`FilmModel.kernel_id`: the branch of :func:`rotorlib.bearings.compiled.film_force_jac` that the compiled
  integrator calls (force and Jacobian of one state, scalar, no checks);
* :meth:`FilmModel.validity`: warnings for a bearing outside the range where the model holds.

To add a model: subclass :class:`FilmModel`, give it a new ``kernel_id`` and its branch in
:func:`rotorlib.bearings.compiled.film_force_jac`, and register it in :data:`rotorlib.bearings.FILM_MODELS`; a rotor
file then names it with ``model = "<name>"`` in its ``[[bearings]]`` entry.
"""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np

__all__ = ["FilmModel"]


class FilmModel(ABC):
    """An oil-film force model (stateless: the bearing's geometry and oil come with each call that needs them)."""

    #: the name a rotor file uses (``model = "short"``)
    name: str = ""
    #: one line on what the model is
    summary: str = ""
    #: the branch of :func:`rotorlib.bearings.compiled.film_force_jac`
    kernel_id: int = -1

    @abstractmethod
    def force(self, x, y, dx, dy) -> tuple[np.ndarray, np.ndarray]:
        """Force on the journal over ``sigma``, ``(fx, fy)``, at positions and velocities (broadcast)."""

    @abstractmethod
    def jacobian(self, x, y, dx, dy) -> tuple[np.ndarray, np.ndarray]:
        """Force ``(..., 2)`` and its Jacobian ``(..., 2, 4)`` with respect to ``(x, y, x', y')``."""

    @abstractmethod
    def scale(self, journal, omega: float) -> float:
        """``sigma`` (N) of a bearing (a :class:`~rotorlib.description.JournalBearing`) at spin ``omega`` (rad/s)."""

    @abstractmethod
    def equilibrium_guess(self, load_over_sigma: float, load_angle: float) -> tuple[float, float]:
        """A static position where the film carries a load of this size over sigma along ``load_angle`` (rad)."""

    def coefficients(self, x, y) -> tuple[np.ndarray, np.ndarray]:
        """Dimensionless stiffness ``k = -df/d(x, y)`` and damping ``c = -df/d(x', y')`` at rest at ``(x, y)``.

        In SI units ``K = (sigma / c) k`` and ``C = (sigma / (c Omega)) c``.
        """
        _, J = self.jacobian(x, y, 0.0, 0.0)
        return -J[..., :2] + 0.0, -J[..., 2:] + 0.0

    def validity(self, journal) -> list[str]:
        """Why this bearing lies outside the range where the model holds (empty if it does not)."""
        return []
